/* test_tsconnect.c -- the tumbling-to-swinging connection (tsconnect.h):
 * the local expansion at alpha_D = 0 against the model's own field (the
 * invariance residual falls with the expansion's order), the located shear
 * independent of the section, converging with the cut-off alpha_start at
 * the predicted order 3 + nu (2 + nu with one term) and with the integrator
 * tolerance, the sign of G against the classifier on both sides, agreement
 * with the bisection (vf_tsline) in both planes, the reset-level reading
 * against the classifier with the paper's rule, the traced curve (on the
 * line at every point, agreeing with an independent locate, ending at the
 * tank-treading boundary), bad input. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "model_setup.h"
#include "vesflow/classify.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

#define PI 3.14159265358979323846

/* |m'(alpha) X - Y| at theta = m(alpha) on the manifold expansion
 * (X = alpha dalpha/dt, Y = alpha dtheta/dt from vf_model_rhs_alpha, an
 * implementation independent of the module's (E1)-(E2)). */
static double invariance_residual(const vf_model *m, double theta0, double a1,
                                  double a2, double alpha) {
  double th = theta0 + a1 * alpha + a2 * alpha * alpha, da, dth;
  vf_model_rhs_alpha(m, alpha, th, &da, &dth);
  return fabs((a1 + 2 * a2 * alpha) * alpha * da - alpha * dth);
}

static void check_expansion(check_tally *T, vf_model *m) {
  vf_tsc_local L;
  check_true(T, vf_tsc_local_expansion(m, &L) == VF_SUCCESS, "local expansion");
  check_le(T, fabs(L.dF0), 1e-9, "F'(0) = 0 (F even in alpha_D)");
  double a = 1e-9;
  check_close(T, a * vf_model_B(m, a), L.beta0, 1e-7, 0,
              "alpha B(alpha) -> beta0 = 1/(2 D0) at alpha 1e-9");
  for (int k = 0; k < 2; k++) {
    double th0 = k ? -0.25 * PI : 0.25 * PI;
    double a1 = k ? L.a1_in : L.a1_out, a2 = k ? L.a2_in : L.a2_out;
    double r1a = invariance_residual(m, th0, a1, 0, 1e-3);
    double r1b = invariance_residual(m, th0, a1, 0, 1e-4);
    double r2a = invariance_residual(m, th0, a1, a2, 1e-3);
    double r2b = invariance_residual(m, th0, a1, a2, 1e-4);
    check_close(T, log10(r1a / r1b), 2.0, 0.03, 0,
                "%s: one-term residual falls like alpha^2 (%.3g -> %.3g)",
                k ? "W^s(S-)" : "W^u(S+)", r1a, r1b);
    check_close(T, log10(r2a / r2b), 3.0, 0.05, 0,
                "%s: two-term residual falls like alpha^3 (%.3g -> %.3g)",
                k ? "W^s(S-)" : "W^u(S+)", r2a, r2b);
  }
}

static double locate(vf_tsc_workspace *w, const vf_tsc_params *tp, double lo,
                     double hi, double reset) {
  vf_tsc_locate_result r;
  char msg[200];
  vf_tsc_set_params(w, tp);
  int st = vf_tsc_locate(w, lo, hi, reset, &r, msg, sizeof msg);
  if (st) printf("# locate failed: %s\n", msg);
  return st ? NAN : r.shear;
}

/* Section independence, cut-off and tolerance convergence at one point. */
static void check_convergence(check_tally *T, vf_tsc_workspace *w, double g,
                              const char *where) {
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  double lo = 0.99 * g, hi = 1.01 * g, ref = locate(w, &tp, lo, hi, 0);
  double secs[2] = {0.01, 0.05};
  for (int i = 0; i < 2; i++) {
    vf_tsc_params q = tp;
    q.alpha_sec = secs[i];
    q.alpha_switch = 2 * secs[i];
    check_close(T, locate(w, &q, lo, hi, 0), ref, 2e-12, 0,
                "%s: section alpha_sec %.2f alpha_max gives the same shear", where,
                secs[i]);
  }
  vf_tsc_params q = tp;
  q.rtol = 1e-13;
  q.atol = 1e-15;
  check_close(T, locate(w, &q, lo, hi, 0), ref, 2e-12, 0,
              "%s: rtol 1e-13 gives the same shear", where);
  vf_tsc_local L;
  vf_tsc_local_expansion(vf_tsc_model(w), &L);
  for (int order = 1; order <= 2; order++) {
    double e[2];
    for (int i = 0; i < 2; i++) {
      q = tp;
      q.expansion_order = order;
      q.alpha_start = i ? 1e-3 : 1e-2;
      e[i] = fabs(locate(w, &q, lo, hi, 0) - ref) / ref;
    }
    check_close(T, log10(e[0] / e[1]), order + 1 + L.nu, 0.1, 0,
                "%s: %d-term start, error %.2e -> %.2e at alpha_start 1e-2 -> "
                "1e-3: order %d + nu", where, order, e[0], e[1], order + 1);
  }
  q = tp;
  q.alpha_start = 1e-8;
  check_close(T, locate(w, &q, lo, hi, 0), ref, 1e-12, 0,
              "%s: alpha_start 1e-8 gives the same shear", where);
}

/* The sign of G against the classifier at 0.97 and 1.03 x the line. */
static void check_sides(check_tally *T, vf_tsc_workspace *w,
                        vf_classify_workspace *cw, double g) {
  vf_model *m = vf_tsc_model(w);
  for (int k = 0; k < 2; k++) {
    double x = g * (k ? 1.03 : 0.97);
    vf_model_set_param(m, VF_PAR_SHEAR, x);
    vf_tsc_eval_info info;
    int st = vf_tsc_eval(w, &info);
    double a0, th0;
    vf_attractor at;
    vf_coexist_initial(m, 0, &a0, &th0);
    vf_classify(cw, a0, th0, &at);
    int swings = at.kind == VF_ATTR_SWINGING_SMOOTH ||
                 at.kind == VF_ATTR_SWINGING_RESET;
    check_true(T, (st == VF_SUCCESS || st == VF_EUNDECIDED) &&
                      (info.G > 0) == (k == 1) && swings == (k == 1),
               "shear %.4f: G = %.3g, classifier: %s", x, info.G,
               vf_attractor_name(at.kind));
  }
}

static void check_bisection(check_tally *T, vf_classify_workspace *cw,
                            double g, const char *where) {
  vf_tsline_result tr;
  char msg[200];
  vf_tsline_params tp;
  vf_tsline_params_default(&tp);
  int st = vf_tsline(cw, 0.93 * g, 1.05 * g, &tp, &tr, msg, sizeof msg);
  double tol = tp.rel_tol * g; /* the bisection's own tolerance */
  check_true(T, st == VF_SUCCESS && tr.verified && tr.shear_lo - tol <= g &&
                    g <= tr.shear_hi + tol,
             "%s: connection %.12g agrees with the bisection [%.10g, %.10g] "
             "to its tolerance %.0e (status %d, verified %d)", where, g,
             tr.shear_lo, tr.shear_hi, tp.rel_tol, st, tr.verified);
}

/* The reading at alpha_reset 1e-7 against vf_tsline with the paper's rule
 * at the same level (the classifier follows the converged cycle, the
 * reading the first return of W^u(S+): equal to the cycle's to O(alpha)). */
static void check_reading(check_tally *T, vf_tsc_workspace *w,
                          vf_classify_workspace *cw, double g) {
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  double r7 = locate(w, &tp, 0.3 * g, 0.999 * g, 1e-7);
  double r9 = locate(w, &tp, 0.3 * g, 0.999 * g, 1e-9);
  check_true(T, r7 < r9 && r9 < g, "reading below the line, rising as the "
                                   "level falls: %.6g (1e-7) < %.6g (1e-9) < %.6g",
             r7, r9, g);
  vf_model_set_param(vf_tsc_model(w), VF_PAR_SHEAR, r7 * 1.001);
  vf_tsc_eval_info info;
  vf_tsc_eval_reset(w, 1e-7, &info);
  check_close(T, info.alpha_min, 1e-7, 0, 0.5e-7,
              "at the reading, alpha_min of the returning orbit ~ the level (%.3g)",
              info.alpha_min);
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.reset_rule = VF_RESET_PAPER;
  cp.alpha_reset = 1e-7;
  vf_classify_set_params(cw, &cp);
  vf_tsline_params sp;
  vf_tsline_params_default(&sp);
  sp.reset_factor = 1;
  sp.rel_tol = 1e-3;
  vf_tsline_result tr;
  char msg[200];
  int st = vf_tsline(cw, 0.9 * r7, 1.1 * r7, &sp, &tr, msg, sizeof msg);
  check_close(T, tr.shear, r7, 0.01, 0,
              "paper-rule bisection at 1e-7 (%s) agrees with the reading to 1%%",
              st ? msg : "ok");
  vf_classify_params_default(&cp);
  vf_classify_set_params(cw, &cp);
}

static void check_end_on_fold(check_tally *T, vf_tsc_workspace *w,
                              vf_fp_workspace *fw, double ve, double ge);

static void check_curve(check_tally *T, vf_tsc_workspace *w, double g10) {
  vf_tsc_curve_params cp;
  vf_tsc_curve_params_default(&cp);
  cp.which = VF_PAR_ETA_MB;
  cp.visc_lo = 0;
  int st;
  vf_tsc_curve *c = vf_tsc_curve_alloc(w, &cp, &st);
  st = vf_tsc_curve_run(c, 10.0, g10, -1);
  size_t n = vf_tsc_curve_npoints(c);
  const vf_tsc_point *q = vf_tsc_curve_points(c);
  check_true(T, st == VF_SUCCESS && vf_tsc_curve_stop(c) == VF_TSC_STOP_UNDEFINED
                    && n > 5,
             "eta_mb line traced down to where G ends (%zu points, %s)", n,
             vf_tsc_stop_name(vf_tsc_curve_stop(c)));
  vf_model *m = vf_tsc_model(w);
  double gmax = 0;
  for (size_t i = 0; i + 1 < n; i++) { /* the last point: the end (G_f = 0) */
    vf_model_set_param(m, VF_PAR_ETA_MB, q[i].visc);
    vf_model_set_param(m, VF_PAR_SHEAR, q[i].shear);
    vf_tsc_eval_info info;
    vf_tsc_eval(w, &info);
    gmax = fmax(gmax, fabs(info.G));
  }
  check_le(T, gmax, 1e-10, "|G| at every traced curve point");
  vf_tsc_end_result e;
  vf_tsc_eval_info info;
  int se = vf_tsc_curve_end(c, &e);
  if (!se) se = vf_tsc_eval_fold(w, VF_PAR_ETA_MB, &e.fold, &info);
  check_true(T, se == VF_SUCCESS && fabs(info.G) <= 1e-10,
             "last point: the located end, G_f = %.3g there", se ? NAN : info.G);
  size_t mid = n / 2;
  vf_model_set_param(m, VF_PAR_ETA_MB, q[mid].visc);
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  check_close(T, locate(w, &tp, 0.98 * q[mid].shear, 1.02 * q[mid].shear, 0),
              q[mid].shear, 1e-9, 0, "curve point %zu (eta_mb %.4f) = locate", mid,
              q[mid].visc);
  /* the end: a stable tank-treading state just left of it, none just right */
  double ve = q[n - 1].visc, ge = q[n - 1].shear;
  vf_fp_workspace *fw = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  int nst[2];
  for (int k = 0; k < 2; k++) {
    vf_model_set_param(m, VF_PAR_ETA_MB, ve + (k ? 2e-3 : -2e-3));
    vf_model_set_param(m, VF_PAR_SHEAR, ge);
    size_t nf = 0;
    vf_fp_find(fw, m, fp, VF_FP_MAX_POINTS, &nf);
    nst[k] = 0;
    for (size_t i = 0; i < nf && i < VF_FP_MAX_POINTS; i++) nst[k] += fp[i].stable;
  }
  check_true(T, nst[0] >= 1 && nst[1] == 0,
             "end (%.5f, %.5f) on the tank-treading boundary: stable states "
             "%d left, %d right", ve, ge, nst[0], nst[1]);
  check_end_on_fold(T, w, fw, ve, ge);
  vf_fp_free(fw);
  vf_tsc_curve_free(c);
}

/* Stable tank-treading states at (eta_mb, shear). */
static int n_stable_at(vf_model *m, vf_fp_workspace *fw, double visc, double shear) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t nf = 0;
  int n = 0;
  vf_model_set_param(m, VF_PAR_ETA_MB, visc);
  vf_model_set_param(m, VF_PAR_SHEAR, shear);
  vf_fp_find(fw, m, fp, VF_FP_MAX_POINTS, &nf);
  for (size_t i = 0; i < nf && i < VF_FP_MAX_POINTS; i++) n += fp[i].stable;
  return n;
}

/* The curve's last point (ve, ge), the located end, against the fold found
 * here by bisection on the number of stable states at ge, and against the
 * line continued (cap_strain raised past the ghost passage time ~ (visc -
 * visc_fold)^(-1/2)) to 2e-6 outside that fold. */
static void check_end_on_fold(check_tally *T, vf_tsc_workspace *w,
                              vf_fp_workspace *fw, double ve, double ge) {
  vf_model *m = vf_tsc_model(w);
  double in = ve - 2e-3, out = ve + 2e-3;
  while (out - in > 1e-9 * ve) {
    double mid = 0.5 * (in + out);
    if (n_stable_at(m, fw, mid, ge) > 0) in = mid;
    else out = mid;
  }
  check_close(T, ve, out, 2e-9, 0,
              "curve's end eta_mb %.10f on the fold (bisected on stable states) %.10f",
              ve, out);
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  tp.cap_strain = 5e4; /* the ghost passage at 2e-6 outside: ~1e4 strain */
  vf_model_set_param(m, VF_PAR_ETA_MB, out * (1 + 2e-6));
  double g_fold = locate(w, &tp, 0.99 * ge, 1.01 * ge, 0);
  check_close(T, g_fold, ge, 1e-5, 0,
              "line 2e-6 outside the fold (eta_mb %.7f, cap 5e4 strain) = the end", out);
  vf_tsc_params_default(&tp);
  vf_tsc_set_params(w, &tp);
}

static void check_bad_input(check_tally *T, vf_tsc_workspace *w) {
  vf_params p = *vf_model_params(vf_tsc_model(w));
  p.eta_in = 1;
  p.eta_mb = 10; /* tumbling at shear 2 and 2.5 */
  vf_model_set_params(vf_tsc_model(w), &p);
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  check_true(T, vf_tsc_params_check(&tp, NULL, 0) == VF_SUCCESS, "defaults valid");
  tp.alpha_start = 0.5;
  check_true(T, vf_tsc_params_check(&tp, NULL, 0) == VF_EINVAL, "alpha_start 0.5 refused");
  vf_tsc_params_default(&tp);
  tp.alpha_switch = tp.alpha_sec;
  check_true(T, vf_tsc_set_params(w, &tp) == VF_EINVAL, "alpha_switch = alpha_sec refused");
  vf_tsc_locate_result r;
  char msg[200] = "";
  check_true(T, vf_tsc_locate(w, 2.0, 1.0, 0, &r, msg, sizeof msg) == VF_EINVAL &&
                    msg[0], "reversed bracket refused: %s", msg);
  check_true(T, vf_tsc_locate(w, 2.0, 2.5, 0, &r, msg, sizeof msg) == VF_EINVAL,
             "bracket without a sign change refused: %s", msg);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t;
  vf_params p;
  vf_model *m = setup_model(0.78, 10.0, 11.0, &t, &p);
  vf_tsc_workspace *w = vf_tsc_alloc(m, NULL, &st);
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, &st);
  check_expansion(&T, m);
  vf_tsc_locate_result r;
  char msg[200];
  st = vf_tsc_find(w, 2.0, 40.0, 30, 0, &r, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS, "eta_mb 10: line at %.13g", r.shear);
  double g_mb = r.shear;
  check_convergence(&T, w, g_mb, "eta_mb 10");
  check_sides(&T, w, cw, g_mb);
  check_bisection(&T, cw, g_mb, "eta_mb 10");
  check_reading(&T, w, cw, g_mb);
  /* the eta_in plane, at a viscosity not representable exactly */
  p.eta_mb = 0;
  p.eta_in = 4.385;
  vf_model_set_params(m, &p);
  st = vf_tsc_find(w, 2.0, 40.0, 60, 0, &r, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS, "eta_in 4.385: line at %.13g (%s)", r.shear,
             st ? msg : "ok");
  check_convergence(&T, w, r.shear, "eta_in 4.385");
  check_sides(&T, w, cw, r.shear);
  check_bisection(&T, cw, r.shear, "eta_in 4.385");
  p.eta_in = 1;
  p.eta_mb = 10;
  vf_model_set_params(m, &p);
  check_curve(&T, w, g_mb);
  check_bad_input(&T, w);
  vf_classify_free(cw);
  vf_tsc_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
