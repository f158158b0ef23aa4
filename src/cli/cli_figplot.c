/* src/cli/cli_figplot.c -- styled gnuplot figures (cli_figplot.h).  The
 * round trip (script, gnuplot run, image; cli_output.h) is
 * cli_plot.h's cli_plot_render; this file only writes the styled script. */
#include "cli_figplot.h"

#include <stdio.h>
#include <string.h>

#include "cli_plot.h"

static void write_axes(FILE *fp, const cli_figplot_spec *sp) {
  cli_plot_labels(fp, sp->title, sp->xlabel, sp->ylabel);
  if (sp->logx) fprintf(fp, "set logscale x\n");
  if (sp->logy) fprintf(fp, "set logscale y\n");
  if (sp->xmin < sp->xmax)
    fprintf(fp, "set xrange [%.17g:%.17g]\n", sp->xmin, sp->xmax);
  if (sp->ymin < sp->ymax)
    fprintf(fp, "set yrange [%.17g:%.17g]\n", sp->ymin, sp->ymax);
  fprintf(fp, "set key %s box opaque\nset grid\n",
          sp->key ? sp->key : "top right");
}

static void write_series(FILE *fp, const cli_figplot_series *s,
                         const char *data) {
  cli_plot_gp_string(fp, data);
  fprintf(fp, " using %s with %s", s->using, s->style);
  if (s->color) fprintf(fp, " lc rgb '%s'", s->color);
  fprintf(fp, " dt %d lw %g", s->dash > 0 ? s->dash : 1,
          s->width > 0 ? s->width : 2.0);
  if (strcmp(s->style, "lines") != 0)
    fprintf(fp, " pt %d ps 0.8", s->point > 0 ? s->point : 7);
  if (s->title && s->title[0]) {
    fprintf(fp, " title ");
    cli_plot_gp_string(fp, s->title);
  } else {
    fprintf(fp, " notitle");
  }
}

typedef struct {
  const cli_figplot_spec *sp;
  const cli_figplot_series *series;
  size_t n;
} fig_plot;

static void write_script(FILE *fp, size_t dlen, int cairo, const void *ctx) {
  const fig_plot *fp_ = ctx;
  const cli_figplot_spec *sp = fp_->sp;
  cli_plot_preamble(fp, sp->png_path, dlen, cairo, sp->width, sp->height);
  write_axes(fp, sp);
  fprintf(fp, "plot ");
  for (size_t i = 0; i < fp_->n; i++) {
    const cli_figplot_series *s = &fp_->series[i];
    write_series(fp, s, cli_plot_seen_from(s->data_path, sp->png_path, dlen));
    fprintf(fp, "%s", i + 1 < fp_->n ? ", \\\n     " : "\n");
  }
  fprintf(fp, "set output\n");
}

static int check_request(const cli_figplot_spec *sp,
                         const cli_figplot_series *series, size_t n,
                         char *err, size_t errlen) {
  if (!sp || !sp->png_path || n == 0) {
    snprintf(err, errlen, "bad plot request");
    return -1;
  }
  size_t dlen = cli_plot_dir_len(sp->png_path);
  for (size_t i = 0; i < n; i++) {
    const cli_figplot_series *s = &series[i];
    if (!s->data_path || !s->using || !s->style ||
        !cli_plot_seen_from(s->data_path, sp->png_path, dlen) ||
        (s->color && strchr(s->color, '\''))) {
      snprintf(err, errlen, "plot series %zu of '%s': data must be in the "
                            "PNG's directory or absolute", i, sp->png_path);
      return -1;
    }
  }
  return 0;
}

int cli_figplot_png(const cli_figplot_spec *sp,
                    const cli_figplot_series *series, size_t n, char *err,
                    size_t errlen) {
  if (check_request(sp, series, n, err, errlen) != 0) return -1;
  fig_plot fp_ = {sp, series, n};
  return cli_plot_render(sp->png_path, write_script, &fp_, err, errlen);
}
