/* figures_phase.c -- the dynamic phase diagram of the paper's Fig. 4
 * (figures.h vf_pd_compute; docs/model.md section 6): the tank-treading
 * boundary of boundary.h, the tumbling-to-swinging line of the exact flow
 * continued as the connection of tsconnect.h, its reset-level reading,
 * the bistable windows (figures_phase_window.c) and the bisection check
 * (figures_phase_bisect.c); lines 1 and 4 on every model level, 2, 3, 5
 * on the ellipsoid (vf_tsc_level_has_connection). */
#include "vesflow/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/status.h"

#include "figures_internal.h"

void vf_pd_params_default(vf_pd_params *p) {
  p->plane = VF_BD_PLANE_ETA_IN;
  p->fixed_visc = 0.0;
  p->visc_lo = 1.0;
  p->visc_hi = 10.0;
  p->shear_lo = 0.1;
  p->shear_hi = 100.0;
  p->n_visc = 10;
  p->scan_shear = 13;
  p->refine_rounds = 3;
  p->refine_dln = 0.35;
  vf_tsline_params_default(&p->ts);
  p->n_threads = 0;
  p->f3 = VF_F3_DEVIATORIC;
  vf_tsc_curve_params_default(&p->tsc);
  p->tsc_seed_visc = 41; /* as `vesflow tsline` */
  p->tsc_seed_scan = 40;
  p->alpha_reset = 1e-7;
  p->reading_dln = 1e-3;
  p->window_shears = 41;
  p->window_tol = 1e-10;
  p->with_bisection = 0;
  p->level = VF_MODEL_ELLIPSOID;
  p->friction = VF_FRICTION_KS;
  p->alpha_fixed = 0.0;
}

/* The model level of p (model.h), checked against the other lines. */
static int check_level(const vf_pd_params *p, char *msg, size_t len) {
  if (p->level < VF_MODEL_ELLIPSOID || p->level > VF_MODEL_FIXED_SHAPE)
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: unknown model level");
  if (p->friction != VF_FRICTION_KS && p->friction != VF_FRICTION_QS_MB)
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: unknown friction");
  if (!(p->alpha_fixed >= 0 && p->alpha_fixed < 1))
    return vf__fig_fail(msg, len, VF_EINVAL,
                        "phase diagram: alpha_fixed must be 0 or in (0, alpha_max)");
  if (p->with_bisection && !vf_tsc_level_has_connection(p->level, NULL))
    return vf__fig_fail(msg, len, VF_EINVAL,
                        "phase diagram: with_bisection checks the tumbling-to-swinging "
                        "line, computed on the ellipsoid level only");
  return VF_SUCCESS;
}

static int check_lines(const vf_pd_params *p, char *msg, size_t len) {
  if (p->f3 != VF_F3_DEVIATORIC && p->f3 != VF_F3_FULL)
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: unknown f3 reading");
  if (p->tsc_seed_visc < 2 || p->tsc_seed_visc > 10000 || p->tsc_seed_scan < 2 ||
      p->tsc_seed_scan > 10000)
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: tsc_seed_visc and tsc_seed_scan in [2, 1e4]");
  if (!(p->alpha_reset >= 0 && p->alpha_reset <= 1e-2) ||
      (p->alpha_reset > 0 && p->alpha_reset < 1e-300))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: alpha_reset must be 0 or in [1e-300, 1e-2]");
  if (!(p->reading_dln > 0 && isfinite(p->reading_dln)))
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: reading_dln > 0");
  if (p->window_shears < 2 || p->window_shears > 10000 ||
      !(p->window_tol >= 1e-15 && p->window_tol <= 1e-2))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: window_shears in [2, 1e4], window_tol in "
                "[1e-15, 1e-2]");
  return VF_SUCCESS;
}

int vf_pd_params_check(const vf_pd_params *p, char *msg, size_t len) {
  if (!p) return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: params is NULL");
  if (p->plane != VF_BD_PLANE_ETA_IN && p->plane != VF_BD_PLANE_ETA_MB)
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: unknown plane");
  if (!(p->fixed_visc >= 0 && p->fixed_visc <= 1e6))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: fixed viscosity must be in [0, 1e6]");
  if (!(p->visc_lo >= 0 && p->visc_hi > p->visc_lo && p->visc_hi <= 1e6))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: need 0 <= visc_lo < visc_hi <= 1e6");
  if (!(p->shear_lo > 0 && p->shear_hi > p->shear_lo && p->shear_hi <= 1e6))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: need 0 < shear_lo < shear_hi <= 1e6");
  if (p->n_visc < 2 || p->n_visc > 10000 || p->scan_shear < 2 ||
      p->scan_shear > 10000)
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: n_visc and scan_shear must be in [2, 1e4]");
  if (p->refine_rounds < 0 || p->refine_rounds > 20 ||
      !(p->refine_dln > 0 && isfinite(p->refine_dln)))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "phase diagram: refine_rounds in [0, 20], refine_dln > 0");
  int st = check_lines(p, msg, len);
  if (st == VF_SUCCESS) st = check_level(p, msg, len);
  return st != VF_SUCCESS ? st : vf__fig_check_threads(p->n_threads, msg, len);
}

static const char *const pd_names[VF__PD_NCOL] = {
    "vstar", "line", "series", "visc", "shear", "label", "flag", "ref_shear"};

static int append_row(vf_fig_table *t, double vstar, int line, int series,
                      double visc, double shear, double label, double flag,
                      double ref) {
  double row[VF__PD_NCOL] = {vstar, line, series, visc, shear, label, flag, ref};
  return vf_fig_table_append(t, row);
}

/* Line 1: the runs of boundary points of every curve of the traced
 * workspace bd. */
static int pd_boundary_rows(const vf_bd_workspace *bd, double vstar,
                            vf_fig_table *t, int *series) {
  int st = VF_SUCCESS;
  for (size_t c = 0; c < vf_bd_ncurves(bd) && st == VF_SUCCESS; c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bd, c);
    int open = 0;
    if (cv->kind != VF_BD_FOLD && cv->kind != VF_BD_HOPF) continue;
    for (size_t i = 0; i < cv->npoints && st == VF_SUCCESS; i++) {
      const vf_bd_point *pt = vf_bd_get_point(bd, c, i);
      if (!pt->boundary) {
        if (open) (*series)++;
        open = 0;
        continue;
      }
      open = 1;
      st = append_row(t, vstar, 1, *series, pt->visc, pt->shear, pt->label,
                      (double)c, 0);
    }
    if (open) (*series)++;
  }
  return st;
}

/* The model point at the lower-left corner of the diagram's box. */
static void pd_base_params(const vf_shape_table *table, const vf_pd_params *p,
                           vf_params *base) {
  vf_params_default(base);
  base->vstar = vf_shape_table_vstar(table);
  base->eta_in = p->plane == VF_BD_PLANE_ETA_MB ? p->fixed_visc : p->visc_lo;
  base->eta_mb = p->plane == VF_BD_PLANE_ETA_IN ? p->fixed_visc : p->visc_lo;
  base->shear = p->shear_lo;
  base->f3 = p->f3;
  base->level = p->level;
  base->friction = p->friction;
  base->alpha_fixed = p->alpha_fixed;
}

int vf_pd_harmonic_limit(const vf_shape_table *table, const vf_pd_params *p,
                         double *visc) {
  if (!table || !p || !visc) return VF_EINVAL;
  vf_params base;
  pd_base_params(table, p, &base);
  base.level = VF_MODEL_QS_HARMONIC;
  int st;
  vf_model *m = vf_model_alloc(table, &base, &st);
  if (!m) return st;
  /* tank-treading iff B = A1/alpha >= 1 at the circle's end s = 0 */
  st = vf_model_visc_for_B(m, 0.0, 1.0, vf_bd_visc_param(p->plane), visc);
  vf_model_free(m);
  if (st == VF_SUCCESS && !(*visc >= 0)) st = VF_EDOM;
  return st;
}

/* Line 1 of the qs-harmonic level: its limit across the box, where it
 * lies inside the box's viscosity range (else no rows). */
static int pd_harmonic_rows(const vf_shape_table *table, const vf_pd_params *p,
                            vf_fig_table *t, int *series) {
  double visc;
  if (vf_pd_harmonic_limit(table, p, &visc) != VF_SUCCESS ||
      !(visc >= p->visc_lo && visc <= p->visc_hi))
    return VF_SUCCESS;
  double vstar = vf_shape_table_vstar(table);
  int st = append_row(t, vstar, 1, *series, visc, p->shear_lo, 0, -1, 0);
  if (st == VF_SUCCESS) st = append_row(t, vstar, 1, *series, visc, p->shear_hi, 0, -1, 0);
  (*series)++;
  return st;
}

/* The boundary tracer over the diagram's box, run. */
static vf_bd_workspace *pd_boundary(const vf_shape_table *table,
                                    const vf_params *base,
                                    const vf_pd_params *p, int *st, char *msg,
                                    size_t len) {
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.shear_lo = p->shear_lo;
  bp.shear_hi = p->shear_hi;
  bp.visc_lo = p->visc_lo;
  bp.visc_hi = p->visc_hi;
  vf_bd_workspace *w = vf_bd_alloc(table, base, p->plane, &bp, st, msg, len);
  if (!w) return NULL;
  *st = vf_bd_run(w);
  if (*st != VF_SUCCESS)
    vf__fig_fail(msg, len, *st, "boundary: %s", vf_bd_message(w));
  return w;
}

/* ------------------------------------------------ lines 2 and 3 */

/* A continued line: its points by increasing viscosity and the stop
 * reasons at the low- and high-viscosity ends. */
typedef struct {
  vf_tsc_point *pts;
  size_t n;
  int stop_lo, stop_hi;
} pd_tsc_line;

/* Append the run's points (half 0 reversed, half 1 from its second). */
static int tsc_take(pd_tsc_line *L, const vf_tsc_curve *c, int half) {
  size_t n = vf_tsc_curve_npoints(c), from = half ? 1 : 0;
  const vf_tsc_point *q = vf_tsc_curve_points(c);
  if (n <= from) return VF_SUCCESS;
  vf_tsc_point *grown = realloc(L->pts, (L->n + n - from) * sizeof *grown);
  if (!grown) return VF_ENOMEM;
  L->pts = grown;
  for (size_t i = from; i < n; i++)
    L->pts[L->n++] = q[half ? i : n - 1 - i];
  if (half) L->stop_hi = vf_tsc_curve_stop(c);
  else L->stop_lo = vf_tsc_curve_stop(c);
  return VF_SUCCESS;
}

/* The line G = 0 (alpha_reset = 0) or G_reset = 0 in the box, seeded and
 * continued both ways as `vesflow tsline` does.  No line in the box: n = 0
 * and VF_SUCCESS. */
static int tsc_line(vf_tsc_workspace *tw, const vf_pd_params *p,
                    double alpha_reset, pd_tsc_line *L, char *msg, size_t len) {
  vf_tsc_curve_params cp = p->tsc;
  cp.which = vf_bd_visc_param(p->plane);
  cp.visc_lo = p->visc_lo;
  cp.visc_hi = p->visc_hi;
  cp.shear_lo = p->shear_lo;
  cp.shear_hi = p->shear_hi;
  cp.alpha_reset = alpha_reset;
  memset(L, 0, sizeof *L);
  double v0 = 0, g0 = 0;
  int st = vf_tsc_seed(tw, cp.which, cp.visc_lo, cp.visc_hi, cp.shear_lo,
                       cp.shear_hi, p->tsc_seed_visc, p->tsc_seed_scan,
                       alpha_reset, &v0, &g0);
  if (st == VF_EFAILED) return VF_SUCCESS;
  if (st != VF_SUCCESS)
    return vf__fig_fail(msg, len, st, "tumbling-to-swinging line: seed: %s",
                        vf_strerror(st));
  vf_tsc_curve *c = vf_tsc_curve_alloc(tw, &cp, &st);
  for (int half = 0; half < 2 && c && st == VF_SUCCESS; half++) {
    st = vf_tsc_curve_run(c, v0, g0, half ? 1 : -1);
    int st2 = tsc_take(L, c, half);
    if (st != VF_SUCCESS)
      vf__fig_fail(msg, len, st, "tumbling-to-swinging line%s: continuation "
                   "from (%.10g, %.10g): %s", alpha_reset > 0 ? " (reading)" : "",
                   v0, g0, vf_strerror(st));
    if (st == VF_SUCCESS) st = st2;
  }
  vf_tsc_curve_free(c);
  return st;
}

/* The exact line's shear at viscosity v: vf_tsc_locate bracketed around
 * line L's interpolated (visc, ln shear) value, widened up to e^4.  0 when
 * L does not reach v or no bracket is found. */
static double tsc_ref_shear(vf_tsc_workspace *tw, const vf_pd_params *p,
                            const pd_tsc_line *L, double v) {
  size_t i = 0;
  while (i + 1 < L->n && !(L->pts[i].visc <= v && v <= L->pts[i + 1].visc)) i++;
  if (i + 1 >= L->n) return 0;
  const vf_tsc_point *a = &L->pts[i], *b = &L->pts[i + 1];
  double f = b->visc > a->visc ? (v - a->visc) / (b->visc - a->visc) : 0;
  double u = log(a->shear) + f * (log(b->shear) - log(a->shear));
  vf_model *m = vf_tsc_model(tw);
  vf_param_id id = vf_bd_visc_param(p->plane);
  double v_saved = id == VF_PAR_ETA_IN ? vf_model_params(m)->eta_in
                                       : vf_model_params(m)->eta_mb;
  double ref = 0;
  if (vf_model_set_param(m, id, v) != VF_SUCCESS) return 0;
  for (double w = 0.0625; w <= 4.0 && ref == 0; w *= 4) {
    double lo = fmax(exp(u - w), p->shear_lo), hi = fmin(exp(u + w), p->shear_hi);
    vf_tsc_locate_result r;
    if (vf_tsc_locate(tw, lo, hi, 0.0, &r, NULL, 0) == VF_SUCCESS) ref = r.shear;
  }
  vf_model_set_param(m, id, v_saved);
  return ref;
}

/* Line 2 (exact = NULL) or 3 rows of a continued line; for line 3 the
 * reference from the exact line `exact` (0 where it has no point: near
 * the tank-treading boundary the two lines end at slightly different
 * viscosities). */
static int tsc_rows(vf_tsc_workspace *tw, const vf_pd_params *p, double vstar,
                    const pd_tsc_line *L, const pd_tsc_line *exact,
                    vf_fig_table *t, int *series) {
  int st = VF_SUCCESS, line = exact ? 3 : 2;
  for (size_t i = 0; i < L->n && st == VF_SUCCESS; i++) {
    double label = i == 0 ? L->stop_lo : i + 1 == L->n ? L->stop_hi : 0;
    double ref = 0, flag = 3;
    if (exact) {
      ref = tsc_ref_shear(tw, p, exact, L->pts[i].visc);
      flag = ref > 0 && fabs(log(L->pts[i].shear / ref)) > p->reading_dln;
    }
    st = append_row(t, vstar, line, *series, L->pts[i].visc, L->pts[i].shear,
                    label, flag, ref);
  }
  if (L->n > 0) (*series)++;
  return st;
}

/* Line 5 rows: the bisection check, each with the exact line's shear. */
static int bisect_rows(const vf_shape_table *table, const vf_params *base,
                       const vf_pd_params *p, vf_tsc_workspace *tw,
                       const pd_tsc_line *exact, vf_fig_table *t, size_t first,
                       int *series, size_t *n_failed, char *msg, size_t len) {
  vf__pd_bpoint *b = NULL;
  size_t nb = 0;
  int st = vf__pd_bisect_points(table, base, p, t, first, &b, &nb, n_failed,
                                msg, len);
  for (size_t i = 0; i < nb && st == VF_SUCCESS; i++)
    st = append_row(t, base->vstar, 5, *series, b[i].visc, b[i].shear,
                    b[i].kind, b[i].method,
                    tsc_ref_shear(tw, p, exact, b[i].visc));
  if (nb > 0) (*series)++;
  free(b);
  return st;
}

/* Lines 2, 3 and 5 at the model point base. */
static int pd_ts_lines(const vf_shape_table *table, const vf_params *base,
                       const vf_pd_params *p, vf_fig_table *t, size_t first,
                       int *series, size_t *n_failed, char *msg, size_t len) {
  int st;
  vf_model *m = vf_model_alloc(table, base, &st);
  vf_tsc_workspace *tw = m ? vf_tsc_alloc(m, NULL, &st) : NULL;
  pd_tsc_line exact = {0}, reading = {0};
  if (tw) st = tsc_line(tw, p, 0.0, &exact, msg, len);
  if (tw && exact.n > 0) {
    int st2 = tsc_rows(tw, p, base->vstar, &exact, NULL, t, series);
    if (st == VF_SUCCESS) st = st2;
  }
  if (st == VF_SUCCESS && p->alpha_reset > 0) {
    st = tsc_line(tw, p, p->alpha_reset, &reading, msg, len);
    int st2 = tsc_rows(tw, p, base->vstar, &reading, &exact, t, series);
    if (st == VF_SUCCESS) st = st2;
  }
  if (st == VF_SUCCESS && p->with_bisection)
    st = bisect_rows(table, base, p, tw, &exact, t, first, series, n_failed,
                     msg, len);
  free(exact.pts);
  free(reading.pts);
  vf_tsc_free(tw);
  vf_model_free(m);
  return st;
}

/* ------------------------------------------------------- driver */

/* The model of base can be built on table (e.g. alpha_fixed below this
 * V*'s alpha_max): VF_SUCCESS or VF_EINVAL with the reason. */
static int pd_level_check(const vf_shape_table *table, const vf_params *base,
                          char *msg, size_t len) {
  int st = vf_params_check(base, msg, len);
  if (st != VF_SUCCESS) return st;
  vf_model *m = vf_model_alloc(table, base, &st);
  if (!m)
    return vf__fig_fail(msg, len, st, "phase diagram: model %s at V* %g: %s",
                        vf_model_level_name(base->level), base->vstar,
                        st == VF_EINVAL ? "alpha_fixed beyond this V*'s alpha_max"
                                        : vf_strerror(st));
  vf_model_free(m);
  return VF_SUCCESS;
}

int vf_pd_compute(const vf_shape_table *table, const vf_pd_params *p,
                  int series_base, int *series_next, vf_fig_table **out,
                  size_t *n_failed, char *msg, size_t len) {
  if (msg && len) msg[0] = '\0';
  if (n_failed) *n_failed = 0;
  if (!table || !out || !series_next)
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: NULL argument");
  int st = vf_pd_params_check(p, msg, len);
  if (st != VF_SUCCESS) return st;
  vf_params base;
  pd_base_params(table, p, &base);
  if ((st = pd_level_check(table, &base, msg, len)) != VF_SUCCESS) return st;
  if (!*out) *out = vf_fig_table_alloc(VF__PD_NCOL, pd_names);
  if (!*out) return VF_ENOMEM;
  if (vf_fig_table_ncol(*out) != VF__PD_NCOL)
    return vf__fig_fail(msg, len, VF_EINVAL, "phase diagram: table of other columns");
  int series = series_base;
  size_t first = vf_fig_table_nrow(*out);
  vf_bd_workspace *bd = pd_boundary(table, &base, p, &st, msg, len);
  if (st == VF_SUCCESS) st = pd_boundary_rows(bd, base.vstar, *out, &series);
  if (st == VF_SUCCESS && p->level == VF_MODEL_QS_HARMONIC)
    st = pd_harmonic_rows(table, p, *out, &series);
  if (st == VF_SUCCESS && vf_tsc_level_has_connection(p->level, NULL))
    st = pd_ts_lines(table, &base, p, *out, first, &series, n_failed, msg, len);
  if (st == VF_SUCCESS)
    st = vf__pd_window_rows(table, &base, p, bd, *out, &series, msg, len);
  vf_bd_free(bd);
  *series_next = series;
  return st;
}
