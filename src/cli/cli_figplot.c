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
  size_t y2_from;          /* series from this one on use the right axis */
  const char *y2label;     /* NULL: no right axis */
  int logy2;
  int pad_x;               /* 1: x range the data's, widened by 2 % */
} fig_plot;

/* The right-hand axis (its own label, tics and scale). */
static void write_y2(FILE *fp, const fig_plot *f) {
  if (!f->y2label) return;
  fprintf(fp, "set ytics nomirror\nset y2tics\nset y2label ");
  cli_plot_gp_string(fp, f->y2label);
  fprintf(fp, "\n%s", f->logy2 ? "set logscale y2\nset format y2 '10^{%L}'\n" : "");
}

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
  write_y2(fp, fp_);
  /* symbols at the ends of the range are drawn whole */
  if (fp_->pad_x) fprintf(fp, "set autoscale xfix\nset offsets graph 0.02, graph 0.02, 0, 0\n");
  if (fp_->pad_x && sp->logx) cli_plot_log_tics(fp, 'x');
  write_labels(fp, fp_->labels, fp_->nlabels);
  /* with an inset the main plot leaves the right part of the image to the
   * key (top) and the inset (below it) */
  if (fp_->inset)
    fprintf(fp, "set multiplot\nset rmargin at screen %g\n", fp_->inset->ox - 0.07);
  fprintf(fp, "plot ");
  for (size_t i = 0; i < fp_->n; i++) {
    const cli_figplot_series *s = &fp_->series[i];
    write_series(fp, s, cli_plot_seen_from(s->data_path, sp->png_path, dlen));
    if (fp_->y2label && i >= fp_->y2_from) fprintf(fp, " axes x1y2");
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
  fig_plot fp_ = {sp, series, n, labels, nlabels, inset, n, NULL, 0, 0};
  return cli_plot_render(sp->png_path, write_script, &fp_, err, errlen);
}

int cli_figplot_png(const cli_figplot_spec *sp,
                    const cli_figplot_series *series, size_t n, char *err,
                    size_t errlen) {
  return cli_figplot_png_labelled(sp, NULL, 0, NULL, series, n, err, errlen);
}

/* ---- the paper's Fig. 2 and Fig. 3 ------------------------------------------ */

/* "X:(cond ? $Y : 1/0)" with the columns of table path found by name; an
 * empty condition draws every row.  0 if a column is missing. */
static int using_cols(char *buf, size_t len, const char *path, const char *x,
                      const char *y, const char *scale, const char *cond) {
  int cx = cli_plot_tsv_column(path, x), cy = cli_plot_tsv_column(path, y);
  if (!cx || !cy) return 0;
  snprintf(buf, len, "%d:((%s) ? $%d%s : 1/0)", cx, cond[0] ? cond : "1", cy, scale);
  return 1;
}

/* cond with $<name> replaced by the column of table path ("state" and
 * "cycle" are the only names the figures test). */
static void cond_cols(char *buf, size_t len, const char *path, const char *fmt,
                      const char *name) {
  snprintf(buf, len, fmt, cli_plot_tsv_column(path, name),
           cli_plot_tsv_column(path, name), cli_plot_tsv_column(path, name));
}

/* The four items of one Fig. 2 table: the tumbling cycle branch as the
 * line (ratio_cycle where cycle = 1), the integrations as symbols. */
static int fig2_items(const char *path, double eta_mb, const char *color,
                      cli_figplot_series *s, char (*use)[160], char (*ttl)[96]) {
  char on_branch[48];
  cond_cols(on_branch, sizeof on_branch, path, "$%d == 1", "cycle");
  int ok = using_cols(use[0], 160, path, "shear", "ratio_cycle", "", on_branch) &&
           using_cols(use[1], 160, path, "shear", "ratio_exact", "", "") &&
           using_cols(use[2], 160, path, "shear", "ratio_rk4", "", "");
  int cs = cli_plot_tsv_column(path, "shear"), cn = cli_plot_tsv_column(path, "ratio_noise");
  int ce = cli_plot_tsv_column(path, "ratio_noise_se");
  snprintf(use[3], 160, "%d:%d:%d", cs, cn, ce);
  snprintf(ttl[0], 96, "η_{mb}* = %g: tumbling cycle branch (continued)", eta_mb);
  snprintf(ttl[1], 96, "η_{mb}* = %g: integration, exact flow", eta_mb);
  snprintf(ttl[2], 96, "η_{mb}* = %g: integration, RK4 with reset", eta_mb);
  snprintf(ttl[3], 96, "η_{mb}* = %g: thermal noise (±1 s.e.)", eta_mb);
  s[0] = (cli_figplot_series){path, use[0], "lines", color, 1, 2.5, 0, ttl[0]};
  s[1] = (cli_figplot_series){path, use[1], "points", color, 1, 1.6, 6, ttl[1]};
  s[2] = (cli_figplot_series){path, use[2], "points", color, 1, 1.2, 2, ttl[2]};
  s[3] = (cli_figplot_series){path, use[3], "yerrorbars", color, 1, 1.0, 9, ttl[3]};
  return ok && cs && cn && ce;
}

int cli_figplot_fig2(const char *png, const char *const *tables, const double *eta_mb,
                     size_t n, const char *title, char *err, size_t errlen) {
  static const char *const color[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7"};
  cli_figplot_series s[16];
  char use[16][160], ttl[16][96];
  if (n == 0 || n > 4) {
    snprintf(err, errlen, "Fig. 2: 1 to 4 tables, not %zu", n);
    return -1;
  }
  for (size_t k = 0; k < n; k++)
    if (!fig2_items(tables[k], eta_mb[k], color[k], s + 4 * k, use + 4 * k, ttl + 4 * k)) {
      snprintf(err, errlen, "Fig. 2: '%s' lacks a column of shear, ratio_cycle, cycle, "
               "ratio_exact, ratio_rk4, ratio_noise, ratio_noise_se", tables[k]);
      return -1;
    }
  cli_figplot_spec spec = {png, title, "γ̇*", "f_{tum} / f_{tum}^{KS}", 1, 0, 0, 0, -0.05,
                           1.3, "bottom left font ',10'", 950, 680};
  if (check_request(&spec, s, 4 * n, err, errlen) != 0) return -1;
  fig_plot f = {&spec, s, 4 * n, NULL, 0, NULL, 4 * n, NULL, 0, 1};
  return cli_plot_render(png, write_script, &f, err, errlen);
}

/* Fig. 3's items: the cycle branches (cycle = 1) as lines, tumbling
 * dashed and swinging solid, the integrations as symbols; the frequency
 * (items from 5 on) against the right axis. */
static int fig3_items(const char *path, cli_figplot_series *s, char (*use)[160]) {
  char tum[48], swi[64], tum_c[64], swi_c[96];
  cond_cols(tum, sizeof tum, path, "$%d == 2", "state");
  cond_cols(swi, sizeof swi, path, "$%d == 3 || $%d == 4", "state");
  int cc = cli_plot_tsv_column(path, "cycle");
  snprintf(tum_c, sizeof tum_c, "%s && $%d == 1", tum, cc);
  snprintf(swi_c, sizeof swi_c, "(%s) && $%d == 1", swi, cc);
  static const char *const ttl[] = {
      "α_D: cycle branch, tumbling", "α_D: cycle branch, swinging",
      "θ / π: cycle branch, swinging", "α_D: integration", "θ / π: integration",
      "frequency: cycle branch (right axis)", "", "frequency: integration"};
  int ok = cc && using_cols(use[0], 160, path, "shear", "alpha_amp_cycle", "", tum_c) &&
           using_cols(use[1], 160, path, "shear", "alpha_amp_cycle", "", swi_c) &&
           using_cols(use[2], 160, path, "shear", "theta_amp_cycle", "/pi", swi_c) &&
           using_cols(use[3], 160, path, "shear", "alpha_amp", "", "") &&
           using_cols(use[4], 160, path, "shear", "theta_amp", "/pi", swi) &&
           using_cols(use[5], 160, path, "shear", "frequency_cycle", "", tum_c) &&
           using_cols(use[6], 160, path, "shear", "frequency_cycle", "", swi_c) &&
           using_cols(use[7], 160, path, "shear", "frequency", "", "");
  static const char *const color[] = {"#0072b2", "#0072b2", "#d55e00", "#0072b2",
                                      "#d55e00", "#009e73", "#009e73", "#009e73"};
  for (int k = 0; k < 8; k++) {
    int sym = k == 3 || k == 4 || k == 7;
    s[k] = (cli_figplot_series){path, use[k], sym ? "points" : "lines", color[k],
                                k == 0 || k == 5 ? 2 : 1, sym ? 1.5 : 2.5,
                                k == 7 ? 8 : 6, ttl[k]};
  }
  return ok;
}

int cli_figplot_fig3(const char *png, const char *table, const char *title, char *err,
                     size_t errlen) {
  cli_figplot_series s[8];
  char use[8][160];
  if (!fig3_items(table, s, use)) {
    snprintf(err, errlen, "Fig. 3: '%s' lacks a column of shear, state, alpha_amp, theta_amp, "
             "frequency, alpha_amp_cycle, theta_amp_cycle, frequency_cycle, cycle", table);
    return -1;
  }
  cli_figplot_spec spec = {png, title, "γ̇*", "oscillation amplitude (half peak-to-peak)",
                           1, 0, 0, 0, 0, 0.3, "top left font ',10'", 950, 650};
  if (check_request(&spec, s, 8, err, errlen) != 0) return -1;
  fig_plot f = {&spec, s, 8, NULL, 0, NULL, 5, "frequency (1/τ)", 1, 1};
  return cli_plot_render(png, write_script, &f, err, errlen);
}
