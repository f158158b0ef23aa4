/* src/cli/cli_figplot.c -- styled gnuplot figures (cli_figplot.h).  The
 * round trip (script, gnuplot run, image; cli_output.h) is
 * cli_plot.h's cli_plot_render; this file only writes the styled script. */
#include "cli_figplot.h"

#include <math.h>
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

/* Labels (front) and their arrows; text and colours quoted by
 * cli_plot_gp_string. */
static void write_labels(FILE *fp, const cli_figplot_label *labels, size_t n) {
  for (size_t i = 0; i < n; i++) {
    const cli_figplot_label *l = &labels[i];
    const char *color = l->color ? l->color : "#000000";
    fprintf(fp, "set label %zu ", i + 1);
    cli_plot_gp_string(fp, l->text);
    fprintf(fp, " at %.17g,%.17g %s rotate by %g front tc rgb ", l->x, l->y,
            l->justify ? l->justify : "center", l->rotate);
    cli_plot_gp_string(fp, color);
    if (l->font_size > 0) fprintf(fp, " font ',%d'", l->font_size);
    fputc('\n', fp);
    if (l->to_x > 0)
      fprintf(fp, "set arrow %zu from %.17g,%.17g to %.17g,%.17g front lw 1.2 "
                  "lc rgb '#333333'\n", i + 1, l->x, l->y, l->to_x, l->to_y);
  }
}

static void write_series(FILE *fp, const cli_figplot_series *s,
                         const char *data) {
  cli_plot_gp_string(fp, data);
  fprintf(fp, " using %s with %s", s->using, s->style);
  if (s->color) fprintf(fp, " lc rgb '%s'", s->color);
  fprintf(fp, " dt %d lw %g", s->dash > 0 ? s->dash : 1,
          s->width > 0 ? s->width : 2.0);
  if (strncmp(s->style, "filledcurves", 12) == 0)
    fprintf(fp, " fs transparent solid 0.45 noborder");
  else if (strcmp(s->style, "points") == 0)
    fprintf(fp, " pt %d ps %g", s->point > 0 ? s->point : 7,
            s->width > 0 ? s->width : 0.8);
  else if (strcmp(s->style, "lines") != 0)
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
  const cli_figplot_label *labels;
  size_t nlabels;
  const cli_figplot_inset *inset;
} fig_plot;

/* Four tics spread geometrically over [lo, hi] (a log axis shorter than
 * a decade has no labelled tic otherwise), two significant digits. */
static void write_log_tics(FILE *fp, char axis, double lo, double hi) {
  fprintf(fp, "set %ctics (", axis);
  for (int k = 0; k < 4; k++) {
    double v = lo * pow(hi / lo, (k + 0.5) / 4.0), e = pow(10, floor(log10(v)) - 1);
    fprintf(fp, "%s%.3g", k ? ", " : "", round(v / e) * e);
  }
  fprintf(fp, ")\n");
}

/* A linear axis of [lo, hi] with 3 to 6 tics, steps 1, 2 or 5 times a
 * power of ten (a small inset has room for no more). */
static void write_lin_tics(FILE *fp, char axis, double lo, double hi) {
  double raw = (hi - lo) / 3, e = pow(10, floor(log10(raw))), step = e;
  if (step < raw) step = 2 * e;
  if (step < raw) step = 5 * e;
  if (step < raw) step = 10 * e;
  fprintf(fp, "set %ctics %.17g\n", axis, step);
}

/* The inset: the last plot again, magnified, in its own rectangle. */
static void write_inset(FILE *fp, const cli_figplot_spec *sp,
                        const cli_figplot_inset *in) {
  fprintf(fp, "unset label\nunset arrow\nunset key\nunset xlabel\nunset ylabel\n"
              "set lmargin\nset rmargin\nset origin %g,%g\nset size %g,%g\n"
              "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\nset title ",
          in->ox, in->oy, in->w, in->h, in->xmin, in->xmax, in->ymin, in->ymax);
  cli_plot_gp_string(fp, in->title ? in->title : "");
  fputc('\n', fp);
  if (sp->logy) write_log_tics(fp, 'y', in->ymin, in->ymax);
  if (!sp->logx) write_lin_tics(fp, 'x', in->xmin, in->xmax);
  fprintf(fp, "replot\nunset multiplot\n");
}

static void write_script(FILE *fp, size_t dlen, int cairo, const void *ctx) {
  const fig_plot *fp_ = ctx;
  const cli_figplot_spec *sp = fp_->sp;
  cli_plot_preamble(fp, sp->png_path, dlen, cairo, sp->width, sp->height);
  write_axes(fp, sp);
  write_labels(fp, fp_->labels, fp_->nlabels);
  /* with an inset the main plot leaves the right part of the image to the
   * key (top) and the inset (below it) */
  if (fp_->inset)
    fprintf(fp, "set multiplot\nset rmargin at screen %g\n", fp_->inset->ox - 0.07);
  fprintf(fp, "plot ");
  for (size_t i = 0; i < fp_->n; i++) {
    const cli_figplot_series *s = &fp_->series[i];
    write_series(fp, s, cli_plot_seen_from(s->data_path, sp->png_path, dlen));
    fprintf(fp, "%s", i + 1 < fp_->n ? ", \\\n     " : "\n");
  }
  if (fp_->inset) write_inset(fp, sp, fp_->inset);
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
        (s->color && strchr(s->color, '\'')) || strchr(s->style, '\'') ||
        strchr(s->using, '\'')) {
      snprintf(err, errlen, "plot series %zu of '%s': data must be in the "
                            "PNG's directory or absolute", i, sp->png_path);
      return -1;
    }
  }
  return 0;
}

int cli_figplot_png_labelled(const cli_figplot_spec *sp,
                             const cli_figplot_label *labels, size_t nlabels,
                             const cli_figplot_inset *inset,
                             const cli_figplot_series *series, size_t n,
                             char *err, size_t errlen) {
  if (check_request(sp, series, n, err, errlen) != 0) return -1;
  for (size_t i = 0; i < nlabels; i++)
    if (!labels[i].text || (labels[i].justify && strchr(labels[i].justify, '\''))) {
      snprintf(err, errlen, "plot label %zu: no text or a bad justification", i);
      return -1;
    }
  if (inset && !(inset->xmin < inset->xmax && inset->ymin < inset->ymax &&
                 inset->w > 0 && inset->h > 0)) {
    snprintf(err, errlen, "plot inset: empty range or rectangle");
    return -1;
  }
  fig_plot fp_ = {sp, series, n, labels, nlabels, inset};
  return cli_plot_render(sp->png_path, write_script, &fp_, err, errlen);
}

int cli_figplot_png(const cli_figplot_spec *sp,
                    const cli_figplot_series *series, size_t n, char *err,
                    size_t errlen) {
  return cli_figplot_png_labelled(sp, NULL, 0, NULL, series, n, err, errlen);
}
