/* src/cli/cli_plot.h -- line plots of TSV tables through gnuplot.
 *
 * cli_plot_png writes a gnuplot script next to the PNG (same name, ".gp"),
 * runs `gnuplot <script>` and checks that the PNG was produced.  The script
 * is kept so that the figure can be restyled by hand and re-run.  Terminal:
 * pngcairo if this gnuplot has it (anti-aliased, UTF-8 labels), else png.
 * Fails with a clear message (and status -1) if gnuplot is not installed or
 * reports an error.  Script and image go through cli_output.h: a regular
 * file is replaced atomically (a failed plot or a full disk leaves no
 * partial or empty image or script), a link's target is replaced, a FIFO or
 * device is written straight into.  gnuplot reads the script on its
 * standard input and writes the image to its standard output.
 *
 * Text (title, labels, legend) is UTF-8 in gnuplot's enhanced syntax:
 * "η_{in}" is a subscript, "x^{2}" a superscript; a literal _ or ^ must be
 * written \\_ or \\^. */
#ifndef VESFLOW_CLI_PLOT_H
#define VESFLOW_CLI_PLOT_H

#include <stddef.h>

/* One curve: columns of a TSV given as gnuplot `using` expressions, e.g.
 * x_expr "($1*1.8)", y_expr "($3/pi)". */
typedef struct {
  const char *data_path;
  const char *x_expr;
  const char *y_expr;
  const char *title; /* legend entry (UTF-8) */
} cli_plot_series;

typedef struct {
  const char *png_path; /* output image; the script goes to <stem>.gp */
  const char *title;    /* may be NULL */
  const char *xlabel;   /* UTF-8, e.g. "γ̇* t" */
  const char *ylabel;
  int width, height;    /* pixels; 0 = 900 x 600 */
} cli_plot_spec;

/* Returns 0, or -1 with a one-line reason in err. */
int cli_plot_png(const cli_plot_spec *spec, const cli_plot_series *series,
                 size_t nseries, char *err, size_t errlen);

/* ---- the machinery shared with cli_figplot.c ----------------------------- */
#include <stdio.h>

/* Writes the body of a gnuplot script for png_path: fp is the open script,
 * dlen the length of the PNG's directory part, cairo 1 if pngcairo exists. */
typedef void (*cli_plot_script_fn)(FILE *fp, size_t dlen, int cairo,
                                   const void *ctx);

/* The whole round trip: checks gnuplot is installed, opens the PNG's output
 * (refused before anything is written if it cannot be), builds the script
 * with write (it must start with cli_plot_preamble, which selects the
 * output), runs gnuplot in the PNG's directory with outfile = '-' (the
 * image on its standard output, into the PNG's output), and only when
 * gnuplot succeeded commits the script to <stem>.gp and then the image: a
 * failed run writes neither.  0, or -1 with a reason in err. */
int cli_plot_render(const char *png_path, cli_plot_script_fn write,
                    const void *ctx, char *err, size_t errlen);

/* The common script head: terminal (pngcairo or png, width x height),
 * outfile defaulting to the PNG's name, TSV data conventions. */
void cli_plot_preamble(FILE *fp, const char *png_path, size_t dlen,
                       int cairo, int width, int height);

/* set title (if non-NULL), xlabel and ylabel (NULL = empty). */
void cli_plot_labels(FILE *fp, const char *title, const char *xlabel,
                     const char *ylabel);

/* s as a gnuplot single-quoted string ('' stands for '). */
void cli_plot_gp_string(FILE *fp, const char *s);

/* Length of the directory part of path, including the trailing '/'. */
size_t cli_plot_dir_len(const char *path);

/* path as seen from the PNG's directory (dlen characters of png): the base
 * name if it lives there, the path itself if absolute, else NULL. */
const char *cli_plot_seen_from(const char *path, const char *png, size_t dlen);

/* 1-based position of column name on the "# columns:" line of the TSV at
 * path (tsv.h layout); 0 if absent or the file cannot be read. */
int cli_plot_tsv_column(const char *path, const char *name);

/* On the logarithmic axis 'x' or 'y', labelled tics at 2
 * and 5 times every power of ten from 1e-3 to 1e5 besides gnuplot's
 * decades: an axis spanning a decade or less has one label otherwise. */
void cli_plot_log_tics(FILE *fp, char axis);

#endif
