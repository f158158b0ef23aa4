/* src/cli/cli_figplot.h -- styled gnuplot figures for the paper commands
 * (`vesflow phase-diagram`, `vesflow paper`).
 *
 * cli_plot.h draws plain solid lines on linear axes; the paper's figures
 * need logarithmic axes (Fig. 4: gamma_dot* from 0.1 to 100), dashed versus
 * solid lines in one colour per V* (Fig. 4), error bars (Fig. 2, noise
 * ensembles) and points.  Same conventions as cli_plot.h: the script is
 * written next to the PNG (<stem>.gp, kept so the figure can be redrawn with
 * `cd <dir> && gnuplot <stem>.gp`), gnuplot runs in the PNG's directory so
 * data files there are referred to by base name, script and image are
 * written through cli_output.h (no partial image or script), pngcairo when
 * available.  Text is UTF-8 in gnuplot's enhanced syntax ("η_{in}").
 * Labels and arrows (region names, annotations): cli_figplot_png_labelled. */
#ifndef VESFLOW_CLI_FIGPLOT_H
#define VESFLOW_CLI_FIGPLOT_H

#include <stddef.h>

/* One plotted item. */
typedef struct {
  const char *data_path; /* TSV in the PNG's directory, or absolute */
  const char *using;     /* gnuplot `using` spec, e.g. "1:($2/$3)"; for
                            yerrorbars three columns x:y:dy */
  const char *style;     /* "lines", "linespoints", "points", "yerrorbars",
                            "filledcurves closed" (a polygon, filled 45 %
                            opaque without border) */
  const char *color;     /* "#rrggbb" or NULL (gnuplot's sequence) */
  int dash;              /* gnuplot dashtype: 1 solid, 2 dashed, ... 0 = 1 */
  double width;          /* line width; 0 = 2 (style "points": the point
                            size; 0 = 0.8) */
  int point;             /* point type; 0 = 7 (filled circle) */
  const char *title;     /* legend entry; NULL or "" = not in the legend */
} cli_figplot_series;

/* A text label in data coordinates, optionally with an arrow from the
 * text to (to_x, to_y) (arrow when to_x > 0). */
typedef struct {
  const char *text;      /* UTF-8, enhanced syntax */
  double x, y;
  double rotate;         /* degrees */
  const char *color;     /* "#rrggbb" or NULL (black) */
  double to_x, to_y;
  int font_size;         /* points; 0 = the terminal's default */
  const char *justify;   /* "left", "center", "right"; NULL = center */
} cli_figplot_label;

typedef struct {
  const char *png_path;
  const char *title;        /* may be NULL */
  const char *xlabel, *ylabel;
  int logx, logy;           /* 1: logarithmic axis */
  double xmin, xmax;        /* range used when xmin < xmax, else auto */
  double ymin, ymax;
  const char *key;          /* gnuplot key position ("top left"); NULL =
                               "top right" */
  int width, height;        /* pixels; 0 = 900 x 600 */
} cli_figplot_spec;

/* Returns 0, or -1 with a one-line reason in err (gnuplot missing, a
 * relative data path outside the PNG's directory, gnuplot failed). */
int cli_figplot_png(const cli_figplot_spec *spec,
                    const cli_figplot_series *series, size_t nseries,
                    char *err, size_t errlen);

/* A magnified copy of the plot (same series, no labels, no key) over the
 * data range [xmin, xmax] x [ymin, ymax], drawn in the screen rectangle
 * (ox, oy) .. (ox + w, oy + h) (fractions of the image). */
typedef struct {
  double xmin, xmax, ymin, ymax;
  double ox, oy, w, h;
  const char *title;
} cli_figplot_inset;

/* The same with nlabels labels drawn above the data and an inset (NULL:
 * none). */
int cli_figplot_png_labelled(const cli_figplot_spec *spec,
                             const cli_figplot_label *labels, size_t nlabels,
                             const cli_figplot_inset *inset,
                             const cli_figplot_series *series, size_t nseries,
                             char *err, size_t errlen);

/* The paper's Fig. 2 from its tables (`vesflow paper`, fig2_etamb*.tsv;
 * n in 1..4, eta_mb[k] the membrane viscosity of tables[k]): per table the
 * tumbling cycle branch (ratio_cycle where cycle = 1) as the line, the
 * integrations (ratio_exact, ratio_rk4, ratio_noise +- ratio_noise_se) as
 * symbols, one colour per table.  Columns found by name.  0 or -1. */
int cli_figplot_fig2(const char *png, const char *const *tables, const double *eta_mb,
                     size_t n, const char *title, char *err, size_t errlen);

/* The paper's Fig. 3 from fig3.tsv: alpha_amp_cycle (tumbling dashed,
 * swinging solid), theta_amp_cycle / pi (swinging) and frequency_cycle
 * (right axis, logarithmic) of the cycle branches (cycle = 1) as lines,
 * the integrations (alpha_amp, theta_amp / pi, frequency) as symbols. */
int cli_figplot_fig3(const char *png, const char *table, const char *title, char *err,
                     size_t errlen);

#endif
