/* src/cli/cli_plot.h -- line plots of TSV tables through gnuplot.
 *
 * cli_plot_png writes a gnuplot script next to the PNG (same name, ".gp"),
 * runs `gnuplot <script>` and checks that the PNG was produced.  The script
 * is kept so that the figure can be restyled by hand and re-run.  Terminal:
 * pngcairo if this gnuplot has it (anti-aliased, UTF-8 labels), else png.
 * Fails with a clear message (and status -1) if gnuplot is not installed or
 * reports an error; the PNG is written to a temporary name and renamed, so
 * a failed plot leaves no partial image.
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

#endif
