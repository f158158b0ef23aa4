/* test_tsconnect_end.c -- the end of the tumbling-to-swinging line on the
 * saddle-node curve (tsconnect.h, "the end of the line"), V* 0.78 in both
 * planes: the traced curve ends on the located end with its earlier
 * points unchanged; the end is a fold point (f = 0, det J = 0, a stable
 * node / saddle pair just inside, none outside); G_f vanishes there and is
 * continuous across it; G(visc) -> G_f from outside at order 1 in the
 * distance, W^u(S+) captured just inside; the end against an independent
 * estimate (the connection located by Brent at visc_fold + d, d = 8e-4 ...
 * 1e-4, extrapolated to d = 0) and against the traced line's last points;
 * convergence under the tolerances; bad input and the model levels. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model_setup.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

typedef struct {
  const char *name;
  int which;
  double eta_in, eta_mb; /* the fixed viscosity of the plane */
  double seed_visc;      /* a viscosity where the line exists */
} plane_case;

/* The line traced from its seed at seed_visc towards lower viscosity. */
static vf_tsc_curve *trace(check_tally *T, vf_tsc_workspace *w,
                           const plane_case *pc, int locate_end) {
  vf_tsc_curve_params cp;
  vf_tsc_curve_params_default(&cp);
  cp.which = pc->which;
  cp.visc_lo = pc->which == VF_PAR_ETA_IN ? 1.0 : 0.0;
  cp.locate_end = locate_end;
  int st;
  vf_tsc_curve *c = vf_tsc_curve_alloc(w, &cp, &st);
  vf_model_set_param(vf_tsc_model(w), pc->which, pc->seed_visc);
  vf_tsc_locate_result r;
  char msg[200];
  st = vf_tsc_find(w, 1.0, 40.0, 40, 0, &r, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS, "%s: seed at visc %.4g, shear %.10g (%s)", pc->name,
             pc->seed_visc, r.shear, st ? msg : "ok");
  st = vf_tsc_curve_run(c, pc->seed_visc, r.shear, -1);
  check_true(T, st == VF_SUCCESS && vf_tsc_curve_stop(c) == VF_TSC_STOP_UNDEFINED,
             "%s: traced to the tank-treading boundary (locate_end %d: %s)", pc->name,
             locate_end, vf_tsc_stop_name(vf_tsc_curve_stop(c)));
  return c;
}

/* The run with the end: the traced points are those of the run without,
 * bit for bit, followed by the located end. */
static void check_points(check_tally *T, const plane_case *pc, vf_tsc_curve *with,
                         vf_tsc_curve *without, vf_tsc_end_result *end) {
  size_t n1 = vf_tsc_curve_npoints(with), n0 = vf_tsc_curve_npoints(without);
  const vf_tsc_point *a = vf_tsc_curve_points(with), *b = vf_tsc_curve_points(without);
  int same = n1 == n0 + 1;
  for (size_t i = 0; same && i < n0; i++)
    same = a[i].visc == b[i].visc && a[i].shear == b[i].shear &&
           a[i].dvisc == b[i].dvisc && a[i].dlnshear == b[i].dlnshear;
  check_true(T, same, "%s: %zu traced points unchanged, then the end (%zu points)",
             pc->name, n0, n1);
  int st = vf_tsc_curve_end(with, end);
  check_true(T, st == VF_SUCCESS && a[n1 - 1].visc == end->fold.visc &&
                    a[n1 - 1].shear == end->fold.shear,
             "%s: last point = located end (%.13g, %.13g)", pc->name, end->fold.visc,
             end->fold.shear);
  check_true(T, vf_tsc_curve_end(without, NULL) != VF_SUCCESS,
             "%s: locate_end 0 appends no end", pc->name);
}

/* Fixed points within 1e-2 of E in (s, theta): (stable, saddles). */
static void count_near(vf_model *m, vf_fp_workspace *fw, const vf_tsc_fold *e,
                       int which, double visc, int *stable, int *saddle) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  vf_model_set_param(m, which, visc);
  vf_model_set_param(m, VF_PAR_SHEAR, e->shear);
  vf_fp_find(fw, m, fp, VF_FP_MAX_POINTS, &n);
  *stable = *saddle = 0;
  for (size_t i = 0; i < n && i < VF_FP_MAX_POINTS; i++) {
    if (hypot(fp[i].s - e->s, fp[i].theta - e->theta) > 1e-2) continue;
    *stable += fp[i].stable;
    *saddle += fp[i].type == VF_FP_SADDLE;
  }
}

/* E is a saddle-node point of the tank-treading family at the end. */
static void check_fold(check_tally *T, vf_tsc_workspace *w, const plane_case *pc,
                       const vf_tsc_fold *e, int dir_in) {
  vf_model *m = vf_tsc_model(w);
  vf_model_set_param(m, pc->which, e->visc);
  vf_model_set_param(m, VF_PAR_SHEAR, e->shear);
  double y[2] = {e->s, e->theta}, J[4], r;
  vf_model_jac(m, y, J);
  vf_fp_scaled_residual(m, y, &r);
  double det = J[0] * J[3] - J[1] * J[2], nrm = J[0] * J[0] + J[1] * J[1] +
                                                J[2] * J[2] + J[3] * J[3];
  check_le(T, r, 1e-12, "%s: E = (alpha %.6f, theta %.6f) is a fixed point "
           "(scaled residual)", pc->name, e->alpha, e->theta);
  check_le(T, fabs(det) / nrm, 1e-9, "%s: det J / |J|^2 at E", pc->name);
  check_true(T, fabs(J[0] + J[3]) > 1e-3 * sqrt(nrm), "%s: tr J = %.4g != 0 "
             "(a fold, not BT)", pc->name, J[0] + J[3]);
  vf_fp_workspace *fw = vf_fp_alloc(NULL);
  int in_st, in_sad, out_st, out_sad;
  double dv = 1e-6 * fmax(1.0, e->visc);
  count_near(m, fw, e, pc->which, e->visc + dir_in * dv, &in_st, &in_sad);
  count_near(m, fw, e, pc->which, e->visc - dir_in * dv, &out_st, &out_sad);
  check_true(T, in_st == 1 && in_sad == 1 && out_st == 0 && out_sad == 0,
             "%s: 1e-6 inside a stable node and a saddle near E (%d, %d), "
             "outside none (%d, %d)", pc->name, in_st, in_sad, out_st, out_sad);
  vf_fp_free(fw);
}

/* G_f zero at the end, small and of both signs next to it (a root, not
 * the jump to an undecided side). */
static void check_gf_root(check_tally *T, vf_tsc_workspace *w, const plane_case *pc,
                          const vf_tsc_fold *e, int dir_in) {
  vf_tsc_eval_info info;
  int st = vf_tsc_eval_fold(w, pc->which, e, &info);
  check_true(T, st == VF_SUCCESS && fabs(info.G) <= 1e-10,
             "%s: G_f at the end = %.3g (status %d)", pc->name, info.G, st);
  double g[2];
  for (int k = 0; k < 2; k++) {
    vf_tsc_fold f;
    st = vf_tsc_fold_find(w, pc->which, e->visc, e->shear * (k ? 1 + 1e-6 : 1 - 1e-6),
                          dir_in, &f);
    if (!st) st = vf_tsc_eval_fold(w, pc->which, &f, &info);
    g[k] = st ? NAN : info.G;
  }
  check_true(T, g[0] < 0 && g[1] > 0 && fabs(g[0] + g[1]) <= 1e-2 * (g[1] - g[0]) &&
                    g[1] - g[0] < 1e-3,
             "%s: G_f at shear x (1 -+ 1e-6): %.4g, %.4g (linear through the root)",
             pc->name, g[0], g[1]);
}

/* G at visc_fold + d outside, shear of the end, cap raised. */
static int g_outside(vf_tsc_workspace *w, const plane_case *pc, const vf_tsc_fold *e,
                     int dir_in, double d, double *G) {
  vf_model *m = vf_tsc_model(w);
  vf_model_set_param(m, pc->which, e->visc - dir_in * d);
  vf_model_set_param(m, VF_PAR_SHEAR, e->shear);
  vf_tsc_eval_info info;
  int st = vf_tsc_eval(w, &info);
  *G = info.G;
  return st;
}

/* G(visc_fold + d) - G_f = G_1 d + O(d^2) (tsconnect.h), at a shear 1e-3
 * off the end so that G_f is not 0; W^u(S+) captured just inside. */
static void check_limit(check_tally *T, vf_tsc_workspace *w, const plane_case *pc,
                        const vf_tsc_fold *end, int dir_in) {
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  tp.cap_strain = 2e5;
  vf_tsc_set_params(w, &tp);
  vf_tsc_fold e;
  vf_tsc_eval_info info;
  int st = vf_tsc_fold_find(w, pc->which, end->visc, end->shear * (1 - 1e-3), dir_in, &e);
  if (!st) st = vf_tsc_eval_fold(w, pc->which, &e, &info);
  double gf = info.G, dG[3], d[3] = {4e-6, 2e-6, 1e-6};
  check_true(T, st == VF_SUCCESS, "%s: G_f = %.6g at shear %.8g", pc->name, gf, e.shear);
  for (int k = 0; k < 3; k++) {
    double G;
    int s2 = g_outside(w, pc, &e, dir_in, d[k] * fmax(1, e.visc), &G);
    dG[k] = s2 ? NAN : G - gf;
  }
  double p1 = log2(dG[0] / dG[1]), p2 = log2(dG[1] / dG[2]);
  check_close(T, p2, 1.0, 0.02, 0, "%s: G - G_f = %.4g, %.4g, %.4g at d = 4e-6, 2e-6, "
              "1e-6: order %.4f, %.4f", pc->name, dG[0], dG[1], dG[2], p1, p2);
  double G;
  st = g_outside(w, pc, &e, dir_in, -1e-6 * fmax(1, e.visc), &G);
  check_true(T, st == VF_EUNDECIDED && G > 0, "%s: 1e-6 inside, W^u(S+) is captured "
             "(status %d, side %+g)", pc->name, st, G);
  vf_tsc_params_default(&tp);
  vf_tsc_set_params(w, &tp);
}

/* Neville: the polynomial through (x[i], y[i]) at 0. */
static double extrapolate0(const double *x, const double *y, int n) {
  double p[8];
  for (int i = 0; i < n; i++) p[i] = y[i];
  for (int k = 1; k < n; k++)
    for (int i = 0; i + k < n; i++)
      p[i] = (x[i + k] * p[i] - x[i] * p[i + 1]) / (x[i + k] - x[i]);
  return p[0];
}

/* The connection at visc_fold + d (Brent, cap raised), d = 8e-4 .. 1e-4,
 * extrapolated to d = 0: the end's shear. */
static void check_independent(check_tally *T, vf_tsc_workspace *w, const plane_case *pc,
                              const vf_tsc_fold *e, int dir_in) {
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  tp.cap_strain = 5e4;
  vf_tsc_set_params(w, &tp);
  vf_model *m = vf_tsc_model(w);
  double d[4] = {8e-4, 4e-4, 2e-4, 1e-4}, lg[4];
  int ok = 1;
  for (int k = 0; k < 4; k++) {
    vf_model_set_param(m, pc->which, e->visc - dir_in * d[k]);
    vf_tsc_locate_result r;
    char msg[200];
    int st = vf_tsc_locate(w, e->shear * 0.98, e->shear * 1.02, 0, &r, msg, sizeof msg);
    if (st) printf("# %s: locate at d %.0e: %s\n", pc->name, d[k], msg);
    ok &= st == VF_SUCCESS;
    lg[k] = log(r.shear);
  }
  double g3 = exp(extrapolate0(d + 1, lg + 1, 3)), g4 = exp(extrapolate0(d, lg, 4));
  check_true(T, ok, "%s: connection located at visc_fold + d for 4 d", pc->name);
  check_close(T, g4, e->shear, 1e-9, 0, "%s: connection extrapolated (4 d) to the fold "
              "= the end's shear (3 d: %.3g off)", pc->name,
              fabs(g3 - e->shear) / e->shear);
  vf_tsc_params_default(&tp);
  vf_tsc_set_params(w, &tp);
}

/* The last 3 traced points, ln shear quadratic in visc, at the end's visc. */
static void check_extrapolated_line(check_tally *T, const plane_case *pc,
                                    const vf_tsc_curve *c, const vf_tsc_fold *e) {
  size_t n = vf_tsc_curve_npoints(c);
  const vf_tsc_point *q = vf_tsc_curve_points(c) + n - 4;
  double x[3], y[3];
  for (int i = 0; i < 3; i++) {
    x[i] = q[i].visc - e->visc;
    y[i] = log(q[i].shear);
  }
  double u = extrapolate0(x, y, 3);
  check_close(T, u, log(e->shear), 2e-7, 0, "%s: the last 3 traced points "
              "extrapolate to the end (ln shear %.10f vs %.10f; last point %.2g "
              "from the fold in visc)", pc->name, u, log(e->shear), fabs(x[2]));
}

/* The end under changed tolerances and sections: the same to 1e-10. */
static void check_tolerances(check_tally *T, vf_tsc_workspace *w, const plane_case *pc,
                             const vf_tsc_end_result *ref, double visc, double shear,
                             int dir_in) {
  const char *what[5] = {"rtol 1e-13, atol 1e-15", "fold_eps 1e-4", "fold_eps 1e-6",
                         "alpha_sec 0.01", "alpha_start 1e-8"};
  for (int k = 0; k < 5; k++) {
    vf_tsc_params tp;
    vf_tsc_params_default(&tp);
    if (k == 0) { tp.rtol = 1e-13; tp.atol = 1e-15; }
    if (k == 1) tp.fold_eps = 1e-4;
    if (k == 2) tp.fold_eps = 1e-6;
    if (k == 3) { tp.alpha_sec = 0.01; tp.alpha_switch = 0.02; }
    if (k == 4) tp.alpha_start = 1e-8;
    vf_tsc_set_params(w, &tp);
    vf_tsc_end_result r;
    char msg[200];
    int st = vf_tsc_end_locate(w, pc->which, visc, shear, dir_in, &r, msg, sizeof msg);
    check_true(T, st == VF_SUCCESS &&
                      fabs(r.fold.shear - ref->fold.shear) <= 1e-10 * ref->fold.shear &&
                      fabs(r.fold.visc - ref->fold.visc) <= 1e-10 * ref->fold.visc,
               "%s: %s: end (%.13g, %.13g), rel. change %.2g, %.2g (%s)", pc->name,
               what[k], r.fold.visc, r.fold.shear,
               fabs(r.fold.visc - ref->fold.visc) / ref->fold.visc,
               fabs(r.fold.shear - ref->fold.shear) / ref->fold.shear, st ? msg : "ok");
  }
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  vf_tsc_set_params(w, &tp);
}

static void check_plane(check_tally *T, vf_model *m, const plane_case *pc) {
  vf_params p = *vf_model_params(m);
  p.eta_in = pc->eta_in;
  p.eta_mb = pc->eta_mb;
  vf_model_set_params(m, &p);
  int st;
  vf_tsc_workspace *w = vf_tsc_alloc(m, NULL, &st);
  vf_tsc_curve *c1 = trace(T, w, pc, 1), *c0 = trace(T, w, pc, 0);
  vf_tsc_end_result end;
  memset(&end, 0, sizeof end);
  check_points(T, pc, c1, c0, &end);
  size_t n0 = vf_tsc_curve_npoints(c0);
  const vf_tsc_point *last = vf_tsc_curve_points(c0) + n0 - 1;
  int dir_in = last->dvisc > 0 ? 1 : -1;
  check_true(T, (end.fold.visc - last->visc) * dir_in > 0,
             "%s: the last traced point lies outside the fold by %.3g in visc, "
             "%.3g in ln shear", pc->name, fabs(end.fold.visc - last->visc),
             fabs(log(end.fold.shear / last->shear)));
  check_fold(T, w, pc, &end.fold, dir_in);
  check_gf_root(T, w, pc, &end.fold, dir_in);
  check_limit(T, w, pc, &end.fold, dir_in);
  check_independent(T, w, pc, &end.fold, dir_in);
  check_extrapolated_line(T, pc, c1, &end.fold);
  check_tolerances(T, w, pc, &end, last->visc, last->shear, dir_in);
  vf_tsc_curve_free(c0);
  vf_tsc_curve_free(c1);
  vf_tsc_free(w);
}

static void check_bad_input(check_tally *T, vf_model *m) {
  int st;
  vf_tsc_workspace *w = vf_tsc_alloc(m, NULL, &st);
  vf_tsc_end_result r;
  char msg[200] = "";
  check_true(T, vf_tsc_end_locate(w, VF_PAR_ETA_MB, 1.6, 2.3, 0, &r, msg, sizeof msg) ==
                    VF_EINVAL && msg[0], "dir 0 refused: %s", msg);
  check_true(T, vf_tsc_end_locate(w, VF_PAR_SHEAR, 1.6, 2.3, 1, &r, NULL, 0) == VF_EINVAL,
             "which = shear refused");
  vf_params p = *vf_model_params(m);
  p.eta_in = 1;
  p.eta_mb = 0;
  vf_model_set_params(m, &p);
  st = vf_tsc_end_locate(w, VF_PAR_ETA_MB, 10.0, 11.06, 1, &r, msg, sizeof msg);
  check_true(T, st == VF_EFAILED && strstr(msg, "saddle-node"),
             "no fold near (eta_mb 10, shear 11.06): %s", msg);
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  tp.fold_eps = 1e-2;
  check_true(T, vf_tsc_params_check(&tp, msg, sizeof msg) == VF_EINVAL,
             "fold_eps 1e-2 refused: %s", msg);
  const char *why = "";
  int has = vf_tsc_level_has_connection(VF_MODEL_ELLIPSOID, &why);
  check_true(T, has && !why, "ellipsoid level has the connection");
  for (int lv = 1; lv <= 3; lv++) {
    why = NULL;
    has = vf_tsc_level_has_connection((vf_model_level)lv, &why);
    check_true(T, !has && why, "%s level: none (%s)",
               vf_model_level_name((vf_model_level)lv), why ? why : "-");
  }
  vf_tsc_free(w);
}

int main(void) {
  check_tally T = {0, 0};
  vf_shape_table *t;
  vf_params p;
  vf_model *m = setup_model(0.78, 0.0, 1.0, &t, &p);
  const plane_case cases[2] = {{"V* 0.78 eta_mb plane", VF_PAR_ETA_MB, 1.0, 0.0, 3.0},
                               {"V* 0.78 eta_in plane", VF_PAR_ETA_IN, 1.0, 0.0, 4.4}};
  for (int k = 0; k < 2; k++) check_plane(&T, m, &cases[k]);
  check_bad_input(&T, m);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
