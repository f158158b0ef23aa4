/* test_classify.c -- attractor classification (classify.h) on cases with
 * known answers:
 *  - the fixed-shape (Keller-Skalak) limit: tumbling exactly when B < 1,
 *    frequency shear sqrt(1 - B^2) / (2 pi); tank-treading at
 *    theta* = acos(1/B) / 2 when B > 1 (docs/model.md section 5);
 *  - a point where the fixed-point finder (fixed_points.h) sees one stable
 *    fixed point: every initial condition tank-treads onto it;
 *  - a point with two stable fixed points: the coexistence set finds both;
 *  - Fig. 1b of the paper (V* 0.78, eta_in 1, eta_mb 2.9): shear 1.8 and 3
 *    tumble, 10 swings; the tumbling period agrees with an independent
 *    measurement on a fixed-step RK4 trajectory of dynamics.h;
 *  - refinement: the period moves by less than 1e-8 under 100x tighter
 *    integration tolerances;
 *  - the cap (undecided) and bad input;
 *  - large shear with slow shape relaxation: one tumbling state from every
 *    start (the drift of the returns must be resolved, not only small). */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vesflow/classify.h"
#include "vesflow/dynamics.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

static vf_model *make_model(const vf_shape_table *t, double vstar,
                            double eta_in, double eta_mb, double shear) {
  vf_params p;
  int st;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  p.shear = shear;
  return vf_model_alloc(t, &p, &st);
}

/* alpha_D where B = 1 (B decreases along the family toward alpha_max), by
 * bisection on vf_model_B. */
static double alpha_b_one(const vf_model *m) {
  double lo = 1e-3, hi = vf_model_alpha_max(m) * (1 - 1e-9);
  for (int i = 0; i < 200; i++) {
    double mid = 0.5 * (lo + hi);
    if (vf_model_B(m, mid) > 1) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void test_fixed_shape(check_tally *T) {
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.85, NULL, &st);
  vf_model *m = make_model(t, 0.85, 2.385, 3.71, 1.937);
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.fixed_shape = 1;
  vf_classify_workspace *w = vf_classify_alloc(m, &cp, &st);
  double ac = alpha_b_one(m);
  check_true(T, ac > 0.01 && ac < vf_model_alpha_max(m) - 0.01,
             "fixed shape: B = 1 inside the family (alpha_c = %.6f)", ac);
  /* tumbling side, one generic point and one just past the threshold */
  double a_tum[2] = {ac + 0.5 * (vf_model_alpha_max(m) - ac), ac + 2.7e-3};
  for (int k = 0; k < 2; k++) {
    double B = vf_model_B(m, a_tum[k]);
    vf_attractor a;
    st = vf_classify(w, a_tum[k], 0.3917, &a);
    double f_exact = 1.937 * sqrt(1 - B * B) / (2 * PI);
    check_true(T, st == VF_SUCCESS && B < 1 && a.kind == VF_ATTR_TUMBLING,
               "fixed shape alpha %.5f (B = %.6f < 1): tumbling (%s)",
               a_tum[k], B, vf_attractor_name(a.kind));
    check_close(T, a.tumble_frequency, f_exact, 1e-9, 0,
                "fixed shape alpha %.5f: f = shear sqrt(1-B^2)/(2 pi)",
                a_tum[k]);
    check_close(T, a.period, 1 / f_exact, 1e-9, 0,
                "fixed shape alpha %.5f: period 2 pi/(shear sqrt(1-B^2))",
                a_tum[k]);
    check_true(T, a.rotations == 1 && a.resets_per_period == 0 &&
                      a.alpha_min == a.alpha_max,
               "fixed shape: one rotation per period, no reset, alpha frozen");
  }
  /* tank-treading side */
  double a_tt[2] = {0.5 * ac, ac - 2.7e-3};
  for (int k = 0; k < 2; k++) {
    double B = vf_model_B(m, a_tt[k]);
    vf_attractor a;
    st = vf_classify(w, a_tt[k], -0.6113, &a);
    check_true(T, st == VF_SUCCESS && B > 1 &&
                      a.kind == VF_ATTR_TANK_TREADING && a.branch == 1,
               "fixed shape alpha %.5f (B = %.6f > 1): tank-treading, "
               "theta > 0 branch (%s)", a_tt[k], B,
               vf_attractor_name(a.kind));
    check_close(T, a.theta_min, 0.5 * acos(1 / B), 0, 1e-9,
                "fixed shape alpha %.5f: theta* = acos(1/B)/2", a_tt[k]);
  }
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
}

/* Every stable fixed point of the finder, into st_pts; returns the count. */
static size_t stable_points(const vf_model *m, vf_fixed_point *st_pts) {
  vf_fp_workspace *fw = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0, ns = 0;
  if (vf_fp_find(fw, m, fp, VF_FP_MAX_POINTS, &n) == VF_SUCCESS)
    for (size_t i = 0; i < n; i++)
      if (fp[i].stable) st_pts[ns++] = fp[i];
  vf_fp_free(fw);
  return ns;
}

static void test_tank_treading(check_tally *T) {
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  vf_model *m = make_model(t, 0.78, 1.23, 1.137, 2.385);
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  vf_fixed_point sp[VF_FP_MAX_POINTS];
  size_t ns = stable_points(m, sp);
  check_true(T, ns == 1, "TT point: the finder sees exactly one stable "
             "fixed point (%zu)", ns);
  vf_coexist_result r;
  st = vf_coexist(w, NULL, &r);
  check_true(T, st == VF_SUCCESS && r.n_used == VF_COEXIST_NIC,
             "TT point: all %d initial conditions decided", VF_COEXIST_NIC);
  for (int i = 0; i < r.n_used && ns == 1; i++) {
    check_true(T, r.attr[i].kind == VF_ATTR_TANK_TREADING &&
                      r.attr[i].branch == (sp[0].theta > 0 ? 1 : -1),
               "TT point, initial condition %d: tank-treading on the "
               "finder's branch (%s)", i, vf_attractor_name(r.attr[i].kind));
    check_close(T, r.attr[i].alpha_min, sp[0].alpha, 0, 1e-10,
                "TT point, ic %d: alpha_D* equals the finder's", i);
    check_close(T, r.attr[i].theta_min, sp[0].theta, 0, 1e-10,
                "TT point, ic %d: theta* equals the finder's", i);
  }
  check_true(T, r.n_distinct == 1 && !r.bistable,
             "TT point: one attractor, not bistable");
  /* two stable fixed points (theta > 0 node, theta < 0 focus) */
  vf_model_set_param(m, VF_PAR_ETA_IN, 1.0);
  vf_model_set_param(m, VF_PAR_ETA_MB, 1.6);
  vf_model_set_param(m, VF_PAR_SHEAR, 53.359);
  ns = stable_points(m, sp);
  check_true(T, ns == 2, "bistable point: the finder sees two stable fixed "
             "points (%zu)", ns);
  st = vf_coexist(w, NULL, &r);
  check_true(T, st == VF_SUCCESS && r.bistable && r.n_distinct == 2,
             "bistable point: coexistence found (%d distinct)", r.n_distinct);
  for (int i = 0; i < r.n_used && ns == 2; i++) {
    double d0 = fabs(r.attr[i].alpha_min - sp[0].alpha) +
                fabs(r.attr[i].theta_min - sp[0].theta);
    double d1 = fabs(r.attr[i].alpha_min - sp[1].alpha) +
                fabs(r.attr[i].theta_min - sp[1].theta);
    check_le(T, fmin(d0, d1), 1e-10,
             "bistable point, ic %d: lands on one of the stable points", i);
  }
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
}

/* Period of tumbling measured on a fixed-step RK4 trajectory of dynamics.h:
 * downward crossings of theta = -pi/2 - k pi by linear interpolation of the
 * samples, averaged over the crossings after t_skip. */
typedef struct {
  double t_skip, t_prev, th_prev, t_first, t_last;
  int n;
} rk4_period;

static int rk4_sample(const vf_dyn_sample *s, void *params) {
  rk4_period *c = params;
  if (s->t > c->t_skip && c->t_prev > 0) {
    double L0 = floor((c->th_prev - PI / 2) / PI);
    double L1 = floor((s->theta - PI / 2) / PI);
    if (L1 < L0) {
      double level = PI / 2 + L0 * PI;
      double tc = c->t_prev + (c->th_prev - level) / (c->th_prev - s->theta) *
                                  (s->t - c->t_prev);
      if (c->n == 0) c->t_first = tc;
      c->t_last = tc;
      c->n++;
    }
  }
  c->t_prev = s->t;
  c->th_prev = s->theta;
  return 0;
}

static void test_fig1b(check_tally *T) {
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  vf_model *m = make_model(t, 0.78, 1.0, 2.9, 1.8);
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  double a0, th0;
  vf_coexist_initial(m, 0, &a0, &th0);
  const double shears[3] = {1.8, 3.0, 10.0};
  const int want[3] = {VF_ATTR_TUMBLING, VF_ATTR_TUMBLING,
                       VF_ATTR_SWINGING_SMOOTH};
  vf_attractor a[3];
  for (int k = 0; k < 3; k++) {
    vf_model_set_param(m, VF_PAR_SHEAR, shears[k]);
    st = vf_classify(w, a0, th0, &a[k]);
    check_true(T, st == VF_SUCCESS && a[k].kind == want[k],
               "Fig. 1b shear %g: %s (got %s)", shears[k],
               vf_attractor_name(want[k]), vf_attractor_name(a[k].kind));
  }
  check_true(T, a[0].rotations == 1 && a[1].rotations == 1,
             "Fig. 1b: the tumbling orbits rotate by pi per period");
  check_true(T, a[2].theta_min > -PI / 4 && a[2].theta_max < PI / 4 &&
                    a[2].theta_min < 0 && a[2].theta_max > 0 &&
                    a[2].alpha_min > 0.01,
             "Fig. 1b shear 10: theta swings about 0 within (-pi/4, pi/4) "
             "[%.4f, %.4f], alpha_D stays > 0.01", a[2].theta_min,
             a[2].theta_max);
  /* independent method: RK4 trajectory (exact-zero reset event) */
  vf_model_set_param(m, VF_PAR_SHEAR, 1.8);
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  dp.method = VF_ODE_RK4;
  dp.ode.h = 1e-3;
  dp.t_end = 300.0;
  dp.dt_out = 2e-3;
  vf_dyn *d = vf_dyn_alloc(m, &dp, &st);
  rk4_period c = {100.0, 0, 0, 0, 0, 0};
  vf_dyn_set(d, a0, th0);
  st = vf_dyn_run(d, rk4_sample, &c);
  double T_rk4 = c.n > 1 ? (c.t_last - c.t_first) / (c.n - 1) : 0;
  check_close(T, a[0].period, T_rk4, 1e-8, 0,
              "Fig. 1b shear 1.8: period equals RK4 crossings (%d)", c.n);
  vf_dyn_free(d);
  /* refinement of the integration: tighter tolerances move the period of
   * the swinging orbit (shear 10) by less than 1e-8 relative */
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.int_rtol *= 0.01;
  cp.int_atol *= 0.01;
  vf_classify_set_params(w, &cp);
  vf_model_set_param(m, VF_PAR_SHEAR, 10.0);
  vf_attractor tight;
  st = vf_classify(w, a0, th0, &tight);
  check_close(T, tight.period, a[2].period, 1e-8, 0,
              "Fig. 1b shear 10: period converged under 100x tolerances");
  check_close(T, tight.alpha_min, a[2].alpha_min, 0, 1e-8,
              "Fig. 1b shear 10: alpha_D amplitude converged");
  /* the set / iterate / test loop gives the driver's answer */
  vf_classify_params_default(&cp);
  vf_classify_set_params(w, &cp);
  st = vf_classify_set(w, a0, th0);
  int iters = 0;
  while (st == VF_SUCCESS && vf_classify_test(w) == VF_CONTINUE) {
    st = vf_classify_iterate(w);
    iters++;
  }
  const vf_attractor *r = vf_classify_result(w);
  check_true(T, st == VF_SUCCESS && vf_classify_test(w) == VF_SUCCESS &&
                    r->kind == a[2].kind && r->period == a[2].period,
             "set/iterate/test reproduces the driver (%d iterations)", iters);
  /* the cap: a budget of 2 strain units cannot decide */
  cp.cap_strain = 2.0;
  cp.cap_bending = 1e-3;
  vf_classify_set_params(w, &cp);
  vf_attractor u;
  st = vf_classify(w, a0, th0, &u);
  check_true(T, st == VF_EUNDECIDED && u.kind == VF_ATTR_UNDECIDED &&
                    u.t_used <= u.t_cap * (1 + 1e-12) && u.t_cap > 0,
             "cap of 2 strain units: VF_EUNDECIDED, kind undecided");
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
}

static void test_bad_input(check_tally *T) {
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  vf_model *m = make_model(t, 0.78, 1.0, 2.9, 1.8);
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  check_true(T, vf_classify_params_check(&cp, NULL, 0) == VF_SUCCESS,
             "default params pass their check");
  cp.n_confirm = 0;
  vf_classify_workspace *w = vf_classify_alloc(m, &cp, &st);
  check_true(T, !w && st == VF_EINVAL, "n_confirm = 0: alloc refuses, EINVAL");
  vf_classify_params_default(&cp);
  cp.int_rtol = NAN;
  check_true(T, vf_classify_params_check(&cp, NULL, 0) == VF_EINVAL,
             "int_rtol = NaN: EINVAL");
  w = vf_classify_alloc(NULL, NULL, &st);
  check_true(T, !w && st == VF_EINVAL, "NULL model: EINVAL");
  w = vf_classify_alloc(m, NULL, &st);
  check_true(T, vf_classify(w, 0.0, 0.3, NULL) == VF_EINVAL,
             "alpha0 = 0: EINVAL");
  check_true(T, vf_classify(w, 0.9, 0.3, NULL) == VF_EINVAL,
             "alpha0 > alpha_max: EINVAL");
  check_true(T, vf_classify(w, 0.3, NAN, NULL) == VF_EINVAL,
             "theta0 = NaN: EINVAL");
  check_true(T, vf_classify_iterate(w) == VF_EINVAL,
             "iterate before a successful set: EINVAL");
  vf_model_set_param(m, VF_PAR_SHEAR, 0.0);
  check_true(T, vf_classify(w, 0.3, 0.3, NULL) == VF_EINVAL,
             "shear = 0: EINVAL");
  double a0, th0;
  check_true(T, vf_coexist_initial(m, VF_COEXIST_NIC, &a0, &th0) == VF_EINVAL,
             "initial condition index out of range: EINVAL");
  vf_coexist_params xp;
  vf_coexist_params_default(&xp);
  xp.n_ic = 0;
  vf_coexist_result r;
  check_true(T, vf_coexist(w, &xp, &r) == VF_EINVAL, "n_ic = 0: EINVAL");
  check_true(T, vf_attractor_name(17)[0] == 'u', "unknown kind is named");
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
}

/* Large shear, slow shape relaxation: one tumbling state (V* 0.78,
 * eta_in* 20 > the fixed-shape threshold 3.978, eta_mb* 0).  The shape
 * relaxes over the bending time tau_b ~ 8.5 while a period is ~12/shear, so
 * a transient drifts by less than section_atol per period long before it
 * has converged.  Every initial condition of the coexistence set must reach
 * the same orbit: one attractor, not bistable, alpha_D extremes within a few
 * section_atol of each other (they approach from both sides, each within
 * ~section_atol).  Before the drift test the four starts ended 5e-7
 * (shear 100) and 6e-6 (shear 1e3) apart. */
static void test_slow_relaxation(check_tally *T) {
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  const double shears[2] = {100.0, 1e3};
  for (int k = 0; k < 2; k++) {
    vf_model *m = make_model(t, 0.78, 20.0, 0.0, shears[k]);
    vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
    vf_coexist_result r;
    st = vf_coexist(w, NULL, &r);
    check_true(T, st == VF_SUCCESS && r.n_distinct == 1 && !r.bistable,
               "slow relaxation, shear %g: one attractor (status %d, %d distinct)",
               shears[k], st, r.n_distinct);
    double lo_min = INFINITY, hi_min = -INFINITY, lo_max = INFINITY, hi_max = -INFINITY;
    int tumbling = 0;
    for (int i = 0; i < r.n_used; i++) {
      tumbling += r.attr[i].kind == VF_ATTR_TUMBLING;
      lo_min = fmin(lo_min, r.attr[i].alpha_min);
      hi_min = fmax(hi_min, r.attr[i].alpha_min);
      lo_max = fmin(lo_max, r.attr[i].alpha_max);
      hi_max = fmax(hi_max, r.attr[i].alpha_max);
    }
    double tol = 3.0 * vf_classify_get_params(w)->section_atol;
    check_true(T, tumbling == r.n_used, "slow relaxation, shear %g: %d of %d starts tumble",
               shears[k], tumbling, r.n_used);
    check_le(T, hi_min - lo_min, tol, "slow relaxation, shear %g: spread of alpha_min over the starts",
             shears[k]);
    check_le(T, hi_max - lo_max, tol, "slow relaxation, shear %g: spread of alpha_max over the starts",
             shears[k]);
    vf_classify_free(w);
    vf_model_free(m);
  }
  vf_shape_table_free(t);
}

int main(void) {
  check_tally T = {0, 0};
  test_fixed_shape(&T);
  test_tank_treading(&T);
  test_fig1b(&T);
  test_bad_input(&T);
  test_slow_relaxation(&T);
  return check_done(&T);
}
