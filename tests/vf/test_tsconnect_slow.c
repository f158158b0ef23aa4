/* test_tsconnect_slow.c -- the continued tumbling-to-swinging line
 * (tsconnect.h) against the bisection of classify.h (vf_tsline_find, the
 * phase diagram's method) at every viscosity sample where the bisection
 * finds a line, for V* 0.78, 0.85, 0.9 in both planes (the boxes of
 * `vesflow phase-diagram`: eta_in* 1..10 at eta_mb* 0, eta_mb* 0..10 at
 * eta_in* 1, shear 0.1..100).  Per plane: the curve is traced from a seed
 * in both directions; it must end on the box edge at one end and where the
 * connection stops being defined (the tank-treading boundary) at the other,
 * be monotone (no turning point inside the box), and at 8 viscosities
 * spread over its range the located connection must lie inside the
 * bisection's bracket widened by its tolerance (1e-4), and within 0.02 of
 * the traced polyline in (visc, ln shear) (its chords).  The low end is the
 * end located on the saddle-node curve: a fold point, and the limit of the
 * connection located just outside it. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/classify.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

typedef struct {
  double vstar;
  int which;
} plane_case;

/* Distance in (visc, ln shear) from (v, u) to the polyline q[0..n-1]. */
static double polyline_distance(const vf_tsc_point *q, size_t n, double v,
                                double u) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < n; i++) {
    double ax = q[i].visc, ay = log(q[i].shear);
    double dx = q[i + 1].visc - ax, dy = log(q[i + 1].shear) - ay;
    double f = ((v - ax) * dx + (u - ay) * dy) / (dx * dx + dy * dy);
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    best = fmin(best, hypot(v - ax - f * dx, u - ay - f * dy));
  }
  return best;
}

/* The located end of the low half (c): on a fold (det J / |J|^2 at E), and
 * the connection located by Brent at visc_fold + d outside, d = 8e-4,
 * 4e-4, 2e-4 (cap raised past the ghost passage), extrapolated to d = 0 by
 * Richardson for an error c1 d + c2 d^2: the end's shear. */
static void check_end(check_tally *T, const plane_case *pc, vf_tsc_workspace *w,
                      const vf_tsc_curve *c, const char *pl) {
  vf_tsc_end_result e;
  int st = vf_tsc_curve_end(c, &e);
  size_t n = vf_tsc_curve_npoints(c);
  check_true(T, st == VF_SUCCESS && n >= 2, "V* %.2f %s: end located (%.12f, %.12f)",
             pc->vstar, pl, e.fold.visc, e.fold.shear);
  if (st || n < 2) return;
  vf_model *m = vf_tsc_model(w);
  int out = vf_tsc_curve_points(c)[n - 2].visc > e.fold.visc ? 1 : -1;
  vf_model_set_param(m, pc->which, e.fold.visc);
  vf_model_set_param(m, VF_PAR_SHEAR, e.fold.shear);
  double y[2] = {e.fold.s, e.fold.theta}, J[4];
  vf_model_jac(m, y, J);
  double nrm = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
  check_le(T, fabs(J[0] * J[3] - J[1] * J[2]) / nrm, 1e-9,
           "V* %.2f %s: det J / |J|^2 at the end's equilibrium", pc->vstar, pl);
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  tp.cap_strain = 5e4;
  vf_tsc_set_params(w, &tp);
  double g[3];
  for (int k = 0; k < 3 && !st; k++) {
    vf_model_set_param(m, pc->which, e.fold.visc + out * 8e-4 / (1 << k));
    vf_tsc_locate_result r;
    st = vf_tsc_locate(w, 0.98 * e.fold.shear, 1.02 * e.fold.shear, 0, &r, NULL, 0);
    g[k] = log(r.shear);
  }
  double g0 = exp((8 * g[2] - 6 * g[1] + g[0]) / 3);
  check_true(T, st == VF_SUCCESS && fabs(g0 - e.fold.shear) <= 1e-9 * e.fold.shear,
             "V* %.2f %s: the connection 8e-4, 4e-4, 2e-4 outside, extrapolated, "
             "%.12f = the end's shear (%.2g)", pc->vstar, pl, g0,
             fabs(g0 - e.fold.shear) / e.fold.shear);
  vf_tsc_params_default(&tp);
  vf_tsc_set_params(w, &tp);
}

static void check_plane(check_tally *T, const plane_case *pc) {
  int st;
  const char *pl = pc->which == VF_PAR_ETA_IN ? "eta_in" : "eta_mb";
  vf_shape_table *t = vf_shape_table_alloc(pc->vstar, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.vstar = pc->vstar;
  p.eta_in = 1.0;
  p.eta_mb = 0.0;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_tsc_workspace *w = vf_tsc_alloc(m, NULL, &st);
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, &st);
  vf_tsc_curve_params cp;
  vf_tsc_curve_params_default(&cp);
  cp.which = pc->which;
  cp.visc_lo = pc->which == VF_PAR_ETA_IN ? 1.0 : 0.0;
  vf_tsc_curve *c[2] = {vf_tsc_curve_alloc(w, &cp, &st), vf_tsc_curve_alloc(w, &cp, &st)};
  double v0 = 0, g0 = 0;
  st = vf_tsc_seed(w, pc->which, cp.visc_lo, cp.visc_hi, 0.1, 100.0, 41, 40, 0,
                   &v0, &g0);
  check_true(T, st == VF_SUCCESS, "V* %.2f %s: seed (%.4f, %.6f)", pc->vstar, pl, v0, g0);
  int stops[2];
  for (int k = 0; k < 2; k++) {
    vf_tsc_curve_run(c[k], v0, g0, k ? 1 : -1);
    stops[k] = vf_tsc_curve_stop(c[k]);
  }
  check_true(T, stops[0] == VF_TSC_STOP_UNDEFINED && stops[1] == VF_TSC_STOP_BOX,
             "V* %.2f %s: low end at the tank-treading boundary (%s), high end "
             "on the box (%s)", pc->vstar, pl, vf_tsc_stop_name(stops[0]),
             vf_tsc_stop_name(stops[1]));
  check_end(T, pc, w, c[0], pl);
  /* one polyline, low end first */
  size_t n0 = vf_tsc_curve_npoints(c[0]), n1 = vf_tsc_curve_npoints(c[1]), n = 0;
  vf_tsc_point q[2 * 802];
  for (size_t i = n0; i-- > 0;) q[n++] = vf_tsc_curve_points(c[0])[i];
  for (size_t i = 1; i < n1; i++) q[n++] = vf_tsc_curve_points(c[1])[i];
  int mono = 1, turns = 0;
  for (size_t i = 0; i < n; i++) {
    turns += q[i].turning;
    if (i && (q[i].visc < q[i - 1].visc || q[i].shear < q[i - 1].shear)) mono = 0;
  }
  check_true(T, mono && turns == 0, "V* %.2f %s: %zu points, visc and shear "
             "increasing along it, %d turning points; ends (%.5f, %.5f) and "
             "(%.5f, %.5f)", pc->vstar, pl, n, turns, q[0].visc, q[0].shear,
             q[n - 1].visc, q[n - 1].shear);
  double vhi = cp.visc_hi, ghi = cp.shear_hi;
  check_true(T, fabs(q[n - 1].visc - vhi) <= 1e-9 * vhi ||
                    fabs(q[n - 1].shear - ghi) <= 1e-9 * ghi,
             "V* %.2f %s: high end exactly on the box edge (%.12g, %.12g)",
             pc->vstar, pl, q[n - 1].visc, q[n - 1].shear);
  for (int i = 1; i <= 8; i++) {
    double v = q[0].visc + (q[n - 1].visc - q[0].visc) * (i - 0.5) / 8.0;
    vf_model_set_param(m, pc->which, v);
    vf_tsline_params tp;
    vf_tsline_params_default(&tp);
    vf_tsline_result tr;
    char msg[200];
    st = vf_tsline_find(cw, 0.1, 100.0, 13, &tp, &tr, msg, sizeof msg);
    if (st) {
      printf("# V* %.2f %s %.4f: no bisection point (%s)\n", pc->vstar, pl, v, msg);
      continue;
    }
    vf_tsc_locate_result lr;
    int sl = vf_tsc_locate(w, 0.97 * tr.shear, 1.03 * tr.shear, 0, &lr, msg, sizeof msg);
    double tol = tp.rel_tol * tr.shear;
    check_true(T, sl == VF_SUCCESS && tr.shear_lo - tol <= lr.shear &&
                      lr.shear <= tr.shear_hi + tol,
               "V* %.2f %s %.4f: connection %.10f, bisection [%.6f, %.6f] (%s)",
               pc->vstar, pl, v, lr.shear, tr.shear_lo, tr.shear_hi,
               sl ? msg : "ok");
    check_le(T, polyline_distance(q, n, v, log(lr.shear)), 0.02,
             "V* %.2f %s %.4f: on the traced polyline (distance in visc, ln shear)",
             pc->vstar, pl, v);
  }
  vf_tsc_curve_free(c[0]);
  vf_tsc_curve_free(c[1]);
  vf_classify_free(cw);
  vf_tsc_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
}

int main(void) {
  check_tally T = {0, 0};
  const plane_case cases[] = {{0.78, VF_PAR_ETA_MB}, {0.78, VF_PAR_ETA_IN},
                              {0.85, VF_PAR_ETA_MB}, {0.85, VF_PAR_ETA_IN},
                              {0.9, VF_PAR_ETA_MB},  {0.9, VF_PAR_ETA_IN}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) check_plane(&T, &cases[k]);
  return check_done(&T);
}
