/* src/cli/cmd_phase_diagram_plot.c -- the drawing of `vesflow
 * phase-diagram` (cmd_phase_diagram.h): one colour per V*; tank-treading
 * boundaries dashed, the exact tumbling-to-swinging lines solid, the reset
 * reading dash-dotted where it differs from the exact line, bistable
 * windows shaded, bisection points as open circles, the observations as
 * black symbols, the three regions named.  Only layout is decided here
 * (where a label goes, from the rows of the table); every number drawn is
 * a row of the table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_figplot.h"
#include "cmd_phase_diagram.h"
#include "vesflow/classify.h"

/* one colour per V* (colour-blind safe palette) */
static const char *const pd_colors[PD_MAX_VSTAR] = {
    "#0072b2", "#d55e00", "#009e73", "#cc79a7",
    "#e69f00", "#56b4e9", "#000000", "#999999"};

enum { C_VSTAR, C_LINE, C_SERIES, C_VISC, C_SHEAR, C_LABEL, C_FLAG };
#define PD_MAX_LABELS 16

static double cell(const vf_fig_table *t, size_t i, int c) {
  return vf_fig_table_get(t, i, (size_t)c);
}

static size_t vstar_index(const pd_options *o, double v) {
  for (size_t k = 0; k < o->nv; k++)
    if (o->vstar[k] == v) return k;
  return 0;
}

/* What series s is: its line, V* index, and whether a row has flag 1. */
typedef struct {
  int line, any_flag, present;
  size_t vi;
} pd_series_info;

static void series_infos(const pd_options *o, const vf_fig_table *t,
                         pd_series_info *info, int nseries) {
  memset(info, 0, (size_t)nseries * sizeof *info);
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) {
    int s = (int)cell(t, i, C_SERIES);
    if (s < 0 || s >= nseries) continue;
    if (!info[s].present) {
      info[s] = (pd_series_info){(int)cell(t, i, C_LINE), 0, 1,
                                 vstar_index(o, cell(t, i, C_VSTAR))};
    }
    if (cell(t, i, C_FLAG) == 1) info[s].any_flag = 1;
  }
}

/* The crossings of ln shear = u by the polylines of `line` for V* v: the
 * largest viscosity in *visc; 0 if none. */
static int visc_at_shear(const vf_fig_table *t, int line, double v, double u,
                         double *visc) {
  int found = 0;
  for (size_t i = 0; i + 1 < vf_fig_table_nrow(t); i++) {
    if (cell(t, i, C_LINE) != line || cell(t, i + 1, C_LINE) != line ||
        cell(t, i, C_VSTAR) != v || cell(t, i, C_SERIES) != cell(t, i + 1, C_SERIES))
      continue;
    double ua = log(cell(t, i, C_SHEAR)), ub = log(cell(t, i + 1, C_SHEAR));
    if ((u - ua) * (u - ub) > 0 || ua == ub) continue;
    double x = cell(t, i, C_VISC) +
               (cell(t, i + 1, C_VISC) - cell(t, i, C_VISC)) * (u - ua) / (ub - ua);
    if (!found || x > *visc) *visc = x;
    found = 1;
  }
  return found;
}

/* Whether (x, y) lies on the swinging side of V* v's exact line: within
 * its viscosity span and above it (the line rises with the viscosity). */
static int swinging_side(const vf_fig_table *t, double v, double x, double y) {
  for (size_t i = 0; i + 1 < vf_fig_table_nrow(t); i++) {
    if (cell(t, i, C_LINE) != 2 || cell(t, i + 1, C_LINE) != 2 ||
        cell(t, i, C_VSTAR) != v)
      continue;
    double xa = cell(t, i, C_VISC), xb = cell(t, i + 1, C_VISC);
    if (x < xa || x > xb || xb == xa) continue;
    double ua = log(cell(t, i, C_SHEAR)), ub = log(cell(t, i + 1, C_SHEAR));
    return log(y) > ua + (ub - ua) * (x - xa) / (xb - xa);
  }
  return 0;
}

/* A point inside window series s: its rows' mean. */
static void window_centre(const vf_fig_table *t, int s, double *x, double *y) {
  double sx = 0, su = 0;
  size_t n = 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++)
    if (cell(t, i, C_SERIES) == s) {
      sx += cell(t, i, C_VISC);
      su += log(cell(t, i, C_SHEAR));
      n++;
    }
  *x = n ? sx / (double)n : 0;
  *y = n ? exp(su / (double)n) : 0;
}

static double shear_frac(const pd_options *o, double f) {
  return o->pd.shear_lo * pow(o->pd.shear_hi / o->pd.shear_lo, f);
}

/* "swinging" in each V*'s strip between boundary and line (where the
 * strip is narrow), or once in the open swinging region. */
static size_t swinging_labels(const pd_options *o, const vf_fig_table *t,
                              cli_figplot_label *lab, size_t n) {
  double x = o->pd.visc_lo + 0.75 * (o->pd.visc_hi - o->pd.visc_lo);
  double y = shear_frac(o, 0.85);
  int open = 1;
  for (size_t k = 0; k < o->nv; k++) open &= swinging_side(t, o->vstar[k], x, y);
  if (open) {
    lab[n++] = (cli_figplot_label){"swinging", x, y, 0, NULL, 0, 0, 16, NULL};
    return n;
  }
  double u = log(shear_frac(o, 0.8));
  for (size_t k = 0; k < o->nv && n < PD_MAX_LABELS; k++) {
    double xb, xl;
    if (visc_at_shear(t, 1, o->vstar[k], u, &xb) &&
        visc_at_shear(t, 2, o->vstar[k], u, &xl) && xl > xb)
      lab[n++] = (cli_figplot_label){"swinging", 0.5 * (xb + xl), exp(u), 90,
                                     pd_colors[k], 0, 0, 9, NULL};
  }
  return n;
}

/* Region names and the pointer to the first bistable window. */
static size_t region_labels(const pd_options *o, const vf_fig_table *t,
                            const pd_series_info *info, int nseries,
                            cli_figplot_label *lab) {
  double range = o->pd.visc_hi - o->pd.visc_lo, bmin = INFINITY;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++)
    if (cell(t, i, C_LINE) == 1) bmin = fmin(bmin, cell(t, i, C_VISC));
  size_t n = 0;
  /* the name fits across the region when it spans a third of the axis,
   * else it stands upright in it; no boundary in the box, no region */
  int seen = bmin < o->pd.visc_hi;
  if (seen && bmin - o->pd.visc_lo > 0.33 * range)
    lab[n++] = (cli_figplot_label){"tank-treading", 0.5 * (o->pd.visc_lo + bmin),
                                   shear_frac(o, 0.5), 0, NULL, 0, 0, 16, NULL};
  else if (seen && bmin - o->pd.visc_lo > 0.06 * range)
    lab[n++] = (cli_figplot_label){"tank-treading", 0.5 * (o->pd.visc_lo + bmin),
                                   shear_frac(o, 0.45), 90, NULL, 0, 0, 14, NULL};
  lab[n++] = (cli_figplot_label){"tumbling", o->pd.visc_lo + 0.8 * range,
                                 shear_frac(o, 0.12), 0, NULL, 0, 0, 16, NULL};
  n = swinging_labels(o, t, lab, n);
  for (int s = 0; s < nseries && n < PD_MAX_LABELS; s++)
    if (info[s].present && info[s].line == 4) {
      double x, y;
      window_centre(t, s, &x, &y);
      /* left of the window, or right of it when the axis ends there */
      int left = x - 0.14 * range > o->pd.visc_lo;
      lab[n++] = (cli_figplot_label){"bistable", x + (left ? -0.12 : 0.12) * range,
                                     y * 2.2, 0, NULL, x, y, 11, left ? "right" : "left"};
      break;
    }
  return n;
}

/* Legend text of a series, or "" when its kind was already named. */
static void series_title(const pd_options *o, const pd_series_info *in,
                         int titled[PD_MAX_VSTAR][7], char *buf, size_t len) {
  static const char *const what[7] = {
      "", "tank-treading boundary", "tumbling → swinging",
      "reset reading", "bistable window", "bisection check", ""};
  buf[0] = '\0';
  int shared = in->line == 4; /* one legend entry for all V* */
  size_t vi = shared ? 0 : in->vi;
  if (in->line < 1 || in->line > 5 || titled[vi][in->line]++) return;
  if (shared) snprintf(buf, len, "two stable tank-treading states");
  else if (in->line == 3) {
    double e = round(log10(o->pd.alpha_reset));
    if (pow(10, e) == o->pd.alpha_reset)
      snprintf(buf, len, "V* = %g %s (α_{reset} = 10^{%g})", o->vstar[vi],
               what[3], e);
    else
      snprintf(buf, len, "V* = %g %s (α_{reset} = %g)", o->vstar[vi], what[3],
               o->pd.alpha_reset);
  } else snprintf(buf, len, "V* = %g %s", o->vstar[vi], what[in->line]);
}

/* A magnified view of the first V*'s bistable windows when they are too
 * narrow to see (under 3 % of the viscosity axis); 0 if none is needed. */
static int window_inset(const pd_options *o, const vf_fig_table *t,
                        cli_figplot_inset *in, char *title, size_t len) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, v = -1;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) {
    if (cell(t, i, C_LINE) != 4) continue;
    if (v < 0) v = cell(t, i, C_VSTAR);
    if (cell(t, i, C_VSTAR) != v) continue;
    x0 = fmin(x0, cell(t, i, C_VISC));
    x1 = fmax(x1, cell(t, i, C_VISC));
    y0 = fmin(y0, cell(t, i, C_SHEAR));
    y1 = fmax(y1, cell(t, i, C_SHEAR));
  }
  double range = o->pd.visc_hi - o->pd.visc_lo;
  if (v < 0 || x1 - x0 >= 0.03 * range) return 0;
  double pad = fmax(2 * (x1 - x0), 0.01 * range);
  snprintf(title, len, "magnified: bistable window, V* = %g", v);
  *in = (cli_figplot_inset){fmax(x0 - pad, o->pd.visc_lo), fmin(x1 + pad, o->pd.visc_hi),
                            fmax(y0 / 1.35, o->pd.shear_lo), fmin(y1 * 1.35, o->pd.shear_hi),
                            0.7, 0.08, 0.29, 0.5, title};
  return 1;
}

typedef struct {
  cli_figplot_series *ser;
  char (*using)[96];
  char (*title)[112];
  size_t n;
} pd_series_list;

/* The series of one line, in series order. */
static void add_line(const pd_options *o, const char *tsv,
                     const pd_series_info *info, int nseries, int line,
                     int titled[PD_MAX_VSTAR][7], pd_series_list *L) {
  for (int s = 0; s < nseries; s++) {
    const pd_series_info *in = &info[s];
    if (!in->present || in->line != line || (line == 3 && !in->any_flag)) continue;
    size_t k = L->n++;
    /* the reset reading only where it differs from the exact line (flag 1) */
    snprintf(L->using[k], sizeof L->using[k], line == 3 ? "4:($3==%d && $7==1 ? $5 : 1/0)"
             : "4:($3==%d ? $5 : 1/0)", s);
    series_title(o, in, titled, L->title[k], sizeof L->title[k]);
    const char *color = pd_colors[in->vi];
    cli_figplot_series *c = &L->ser[k];
    *c = (cli_figplot_series){tsv, L->using[k], "lines", color, 1, 2.5, 0, L->title[k]};
    if (line == 1) c->dash = 2, c->width = 2.0;
    if (line == 3) c->dash = 4, c->width = 1.5;
    if (line == 4) c->style = "filledcurves closed", c->color = "#7f7f7f";
    if (line == 5) c->style = "points", c->point = 6, c->width = 1.8;
  }
}

/* The observations: swinging and tumbling symbols. */
static void add_observed(const char *tsv, const pd_series_info *info, int nseries,
                         pd_series_list *L) {
  int s = 0;
  while (s < nseries && !(info[s].present && info[s].line == PD_LINE_OBSERVED)) s++;
  if (s == nseries) return;
  for (int sw = 1; sw >= 0; sw--) {
    size_t k = L->n++;
    snprintf(L->using[k], sizeof L->using[k], "4:($3==%d && $6==%d ? $5 : 1/0)", s,
             sw ? VF_ATTR_SWINGING_RESET : VF_ATTR_TUMBLING);
    snprintf(L->title[k], sizeof L->title[k], "%s (Kantsler–Steinberg 2006)",
             sw ? "swinging" : "tumbling");
    L->ser[k] = (cli_figplot_series){tsv, L->using[k], "points", "#000000", 1,
                                     1.8, sw ? 9 : 4, L->title[k]};
  }
}

int pd_plot(const cli_command *cmd, const pd_options *o, const vf_fig_table *t,
            const char *tsv, const char *png) {
  int nseries = 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++)
    if ((int)cell(t, i, C_SERIES) + 1 > nseries) nseries = (int)cell(t, i, C_SERIES) + 1;
  if (nseries == 0) {
    cli_error(cmd, "nothing to plot");
    return CLI_EXIT_NUMERIC;
  }
  size_t cap = (size_t)nseries + 2;
  pd_series_info *info = calloc((size_t)nseries, sizeof *info);
  pd_series_list L = {calloc(cap, sizeof *L.ser), calloc(cap, sizeof *L.using),
                      calloc(cap, sizeof *L.title), 0};
  int code = CLI_EXIT_OK;
  if (!info || !L.ser || !L.using || !L.title) {
    cli_error(cmd, "out of memory");
    code = CLI_EXIT_NUMERIC;
  } else {
    int titled[PD_MAX_VSTAR][7] = {{0}};
    series_infos(o, t, info, nseries);
    static const int order[] = {4, 1, 2, 3, 5};
    for (size_t k = 0; k < sizeof order / sizeof order[0]; k++)
      add_line(o, tsv, info, nseries, order[k], titled, &L);
    add_observed(tsv, info, nseries, &L);
    cli_figplot_label lab[PD_MAX_LABELS];
    size_t nlab = region_labels(o, t, info, nseries, lab);
    char ttl[320], err[512];
    char obs[96] = "";
    if (o->plane == 0 && o->nobs)
      snprintf(obs, sizeof obs, "; symbols: observations at V* ≈ %g, η_{mb}* ≈ %g",
               o->obs[0].vstar, o->obs[0].eta_mb);
    snprintf(ttl, sizeof ttl, "Dynamic phase diagram (cf. Fig. 4%s), %s = %g, "
             "f_3 %s%s", o->plane == 0 ? "b" : "a",
             o->plane == 0 ? "η_{mb}*" : "η_{in}*", o->pd.fixed_visc,
             o->pd.f3 == VF_F3_FULL ? "full" : "deviatoric", obs);
    cli_figplot_spec spec = {png, ttl, o->plane == 0 ? "η_{in}*" : "η_{mb}*",
                             "γ̇* = γ̇ η_0 R_S^3 / κ", 0, 1, o->pd.visc_lo,
                             o->pd.visc_hi, o->pd.shear_lo, o->pd.shear_hi,
                             "outside right top font ',11'", 1400, 700};
    cli_figplot_inset inset;
    char inset_title[96];
    int has_inset = window_inset(o, t, &inset, inset_title, sizeof inset_title);
    if (cli_figplot_png_labelled(&spec, lab, nlab, has_inset ? &inset : NULL, L.ser,
                                 L.n, err, sizeof err) != 0) {
      cli_error(cmd, "plot: %s", err);
      code = CLI_EXIT_NUMERIC;
    }
  }
  free(info);
  free(L.ser);
  free(L.using);
  free(L.title);
  return code;
}
