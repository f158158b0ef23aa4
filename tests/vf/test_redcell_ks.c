/* test_redcell_ks.c -- Keller-Skalak state of a fixed red-cell-like
 * ellipsoid (redcell.h): threshold, rigid flipping period, tank-treading
 * angle and frequency, against closed forms and Keller & Skalak (1982). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/redcell.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

static int state(const vf_surface_quad *w, double a1, double a2, double a3,
                 double eta_in, double eta_mb, vf_redcell_state *o) {
  double ax[3] = {a1, a2, a3};
  vf_redcell_visc v = {eta_in, eta_mb, VF_F3_DEVIATORIC};
  return vf_redcell_eval(w, ax, &v, o);
}

/* KS's oblate r3 = 1, r2 = 0.245 case: lambda_c = 2.78, K T = 13.59. */
static void ks_oblate(check_tally *t, const vf_surface_quad *w) {
  vf_redcell_state o;
  int st = state(w, 1.0, 0.245, 1.0, 1.0, 0.0, &o);
  check_true(t, st == VF_SUCCESS, "KS oblate case evaluates (status %d)", st);
  check_close(t, o.eta_in_c, 2.78, 0, 0.005, "KS oblate r2 0.245: threshold (KS: 2.78)");
  check_close(t, o.kt_rigid, PI * (0.245 + 1 / 0.245), 1e-14, 0, "KS oblate: K T rigid = pi (r2 + 1/r2)");
  check_close(t, o.kt_rigid, 13.59, 0, 0.005, "KS oblate: K T rigid (KS: 13.59)");
}

/* The closed-form threshold against bisection of vf_ks_B = 1 (two methods),
 * with and without membrane viscosity, on a general ellipsoid. */
static void threshold_two_ways(check_tally *t, const vf_surface_quad *w, double eta_mb) {
  vf_redcell_state o;
  state(w, 1.0, 0.2385, 0.5173, 1.0, eta_mb, &o);
  double lo = 0, hi = 1e3, B;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
    double mid = 0.5 * (lo + hi);
    vf_ks_B(o.alpha, o.f2, o.f3, mid, eta_mb, &B);
    if (B > 1.0) lo = mid; else hi = mid;
  }
  check_close(t, o.eta_in_c, 0.5 * (lo + hi), 1e-12, 0, "threshold closed form = bisection of B = 1 (eta_mb %.4f)", eta_mb);
  vf_redcell_state below, above;
  state(w, 1.0, 0.2385, 0.5173, o.eta_in_c * (1 - 1e-9), eta_mb, &below);
  state(w, 1.0, 0.2385, 0.5173, o.eta_in_c * (1 + 1e-9), eta_mb, &above);
  check_true(t, below.tank_treading && !above.tank_treading, "tank-treads just below the threshold, flips just above");
  check_true(t, above.kt_flip > 1e3 && isfinite(above.kt_flip), "flipping period diverges at the threshold (%.3g)", above.kt_flip);
  check_close(t, below.theta, 0, 0, 1e-4, "theta -> 0 at the threshold");
}

/* The prolate rest shapes of docs/model.md section 6: 3.978, 4.535, 5.269. */
static void rest_thresholds(check_tally *t, const vf_surface_quad *w) {
  const double vs[3] = {0.78, 0.85, 0.90}, want[3] = {3.978, 4.535, 5.269};
  for (int i = 0; i < 3; i++) {
    vf_family f;
    vf_family_init(&f, vs[i], 1e-15, 200);
    vf_redcell_state o;
    state(w, 1.0, f.p_prolate, f.p_prolate, 1.0, 0.0, &o);
    check_close(t, o.eta_in_c, want[i], 0, 6e-4, "V* %.2f rest prolate threshold (docs/model.md 6)", vs[i]);
  }
}

/* Rigid limit eta_in -> inf: K T -> pi (r2 + 1/r2) for any a3. */
static void rigid_limit(check_tally *t, const vf_surface_quad *w) {
  vf_redcell_state o;
  state(w, 2.385, 0.917, 1.53, 1e12, 0.0, &o);
  double r2 = 0.917 / 2.385;
  check_close(t, o.kt_rigid, PI * (r2 + 1 / r2), 1e-14, 0, "K T rigid closed form, a1:a2:a3 = 2.385:0.917:1.53");
  check_close(t, o.kt_flip, o.kt_rigid, 1e-10, 0, "flipping period at eta_in 1e12 -> rigid limit");
}

/* eta_in = 1, eta_mb = 0: B = (1 + a^2)/(2a), so cos 2 theta = 2a/(1 + a^2) and
 * nu/K = a1 a2 / (a1^2 + a2^2), whatever a3 and f2. */
static void unit_ratio(check_tally *t, const vf_surface_quad *w, double a2, double a3) {
  vf_redcell_state o;
  state(w, 1.0, a2, a3, 1.0, 0.0, &o);
  double a = (1 - a2) / (1 + a2);
  check_close(t, o.theta, 0.5 * acos(2 * a / (1 + a * a)), 1e-14, 0, "lambda 1: theta closed form (a2 %.4f a3 %.4f)", a2, a3);
  check_close(t, o.nu_shear, a2 / (1 + a2 * a2), 1e-14, 0, "lambda 1: nu/K = a1 a2/(a1^2 + a2^2) (a2 %.4f a3 %.4f)", a2, a3);
}

/* Tran-Son-Tay's kinematic relation (the paper's Eq. (10)) holds for the
 * energy-balance frequency at every viscosity. */
static void eq10(check_tally *t, const vf_surface_quad *w, double eta_in, double eta_mb) {
  vf_redcell_state o;
  double a = 5.6, b = 1.5, c = 3.2;
  state(w, a, b, c, eta_in, eta_mb, &o);
  double rhs = (a * a + b * b - 4 * a * b * o.nu_shear) / (a * a - b * b);
  check_close(t, cos(2 * o.theta), rhs, 1e-14, 0, "Eq. (10) kinematics, eta_in %.4f eta_mb %.4f", eta_in, eta_mb);
  /* Keller-Skalak's frequency nu/K = cos 2 theta* / (2 f1 D), D = 1 + f2 (eta_in - 1) + f2 f3 eta_mb */
  double D = 1 + o.f2 * (eta_in - 1) + o.f2 * o.f3 * eta_mb;
  check_close(t, o.nu_shear, cos(2 * o.theta) / (2 * o.f1 * D), 1e-13, 0,
              "nu/K = cos 2theta/(2 f1 D), eta_in %.4f eta_mb %.4f", eta_in, eta_mb);
}

/* a1 -> a2: theta -> pi/4, nu/K -> 1/2 (a sphere turns with the vorticity). */
static void near_circular(check_tally *t, const vf_surface_quad *w) {
  for (int k = 3; k <= 7; k += 2) {
    double eps = pow(10.0, -k);
    vf_redcell_state o;
    state(w, 1.0, 1.0 - eps, 0.6173, 0.2857, 0.7385, &o);
    check_close(t, o.theta, PI / 4, 0, 2 * eps, "a2 = 1 - 1e-%d: theta -> pi/4", k);
    check_close(t, o.nu_shear, 0.5, 0, 2 * eps, "a2 = 1 - 1e-%d: nu/K -> 1/2", k);
  }
}

/* The fitted membrane viscosity inverts nu/K(eta_mb). */
static void eta_mb_inverse(check_tally *t, const vf_surface_quad *w) {
  const double mbs[3] = {0.0, 0.7385, 1.385};
  for (int i = 0; i < 3; i++) {
    vf_redcell_state o;
    state(w, 7.1, 1.7, 2.2, 10.0 / 35.0, mbs[i], &o);
    check_true(t, o.tank_treading, "eta_mb %.4f tank-treads", mbs[i]);
    double back = -1;
    int st = vf_redcell_eta_mb_of_nu(&o, 10.0 / 35.0, o.nu_shear, &back);
    check_close(t, back, mbs[i], 1e-11, 1e-12, "eta_mb from nu/K round trip (status %d)", st);
  }
  vf_redcell_state o;
  state(w, 7.1, 1.7, 2.2, 10.0 / 35.0, 0.0, &o);
  double back;
  vf_redcell_eta_mb_of_nu(&o, 10.0 / 35.0, 1.01 * o.nu_shear, &back);
  check_true(t, back < 0, "faster than eta_mb = 0 allows: negative eta_mb (%.4g)", back);
  check_true(t, vf_redcell_eta_mb_of_nu(&o, 0.3, 0.5001 / o.f0, &back) == VF_EDOM, "nu/K above 1/(2 f0) unreachable -> EDOM");
}

/* The threshold is continuous across the fold of the arc (s = 0). */
static void across_fold(check_tally *t, const vf_surface_quad *w) {
  vf_redcell_arc arc;
  vf_redcell_arc_init(&arc, 0.6443);
  double ax[3], lam[2];
  for (int i = 0; i < 2; i++) {
    vf_redcell_arc_axes(&arc, i ? 1e-7 : -1e-7, ax);
    vf_redcell_state o;
    state(w, ax[0], ax[1], ax[2], 1.0, 0.0, &o);
    lam[i] = o.eta_in_c;
  }
  check_close(t, lam[1], lam[0], 1e-5, 0, "threshold continuous across the fold");
}

static void bad_input(check_tally *t, const vf_surface_quad *w) {
  vf_redcell_state o;
  check_true(t, state(w, 1.0, 1.0, 0.5, 1.0, 0.0, &o) == VF_EDOM, "a1 = a2 -> VF_EDOM");
  check_true(t, state(w, 1.0, 0.5, 0.5, -1e-300, 0.0, &o) == VF_EINVAL, "eta_in < 0 -> VF_EINVAL");
  check_true(t, state(w, 1.0, 0.5, 0.5, 1.0, NAN, &o) == VF_EINVAL, "eta_mb NaN -> VF_EINVAL");
}

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_surface_quad *w = vf_surface_quad_alloc(96, 96, &st);
  if (!w) return 1;
  ks_oblate(&t, w);
  threshold_two_ways(&t, w, 0.0);
  threshold_two_ways(&t, w, 0.7385);
  rest_thresholds(&t, w);
  rigid_limit(&t, w);
  unit_ratio(&t, w, 0.2385, 0.6173);
  unit_ratio(&t, w, 0.2385, 1.0);
  eq10(&t, w, 10.0 / 35.0, 0.0);
  eq10(&t, w, 10.0 / 35.0, 0.82);
  eq10(&t, w, 2.0, 0.0);
  near_circular(&t, w);
  eta_mb_inverse(&t, w);
  across_fold(&t, w);
  bad_input(&t, w);
  vf_surface_quad_free(w);
  return check_done(&t);
}
