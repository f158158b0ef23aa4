/* test_continue.c -- equilibrium continuation of the model (vf_problem +
 * the engine's cont_eq), cross-checked against the all-roots finder.
 *
 *  - fold in shear (V* 0.78, eta_in 2.385): the LP located by continuation
 *    equals, to 1e-8, the shear where two fixed points of vf_fp_find merge
 *    (bisection on the count); found on both branches through it (the two
 *    traversal directions), in log and linear parameter;
 *  - Hopf in eta_mb (V* 0.78, eta_in 1, shear 10): the HB equals, to 1e-8,
 *    the root of tr J of the finder's fixed point (bisection), det J > 0 and
 *    omega = sqrt(det) there; found from eta_mb = 0 upwards and from 3
 *    downwards; l1 with the adapter's derivatives = l1 with the engine's
 *    f-based finite differences; its sign checked by direct integration:
 *    on the unstable side the orbit settles on a small cycle whose
 *    amplitude grows like sqrt(distance) (supercritical, l1 < 0);
 *  - the high-shear end: the stable branch from shear 0.37 to 1e4 (fixed
 *    points approaching alpha_max, s -> 0) ends in the box, every row finite
 *    with residual < 1e-9 and s > 0. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "model_rk4.h"
#include "cont/cont_codim1.h"
#include "cont/cont_curve.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_status.h"
#include "vesflow/fixed_points.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

typedef struct {
  vf_shape_table *tab;
  vf_problem *pr;
  cont_eval *E;
  cont_eq *b;
  vf_fp_workspace *w;
  vf_model *m; /* a separate model for the finder */
} ctx;

static void ctx_init(ctx *c, double vstar, double eta_in, double eta_mb, double shear,
                     int which, int log_param) {
  int st;
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  p.shear = shear;
  c->tab = vf_shape_table_alloc(vstar, NULL, &st);
  c->pr = vf_problem_alloc(c->tab, &p, NULL, &st);
  if (log_param) vf_problem_set_log(c->pr, (vf_param_id)which, 1);
  c->E = cont_eval_alloc(vf_problem_cont(c->pr), NULL);
  c->b = cont_eq_alloc(c->E, which, NULL);
  c->w = vf_fp_alloc(NULL);
  c->m = vf_model_alloc(c->tab, &p, &st);
}

static void ctx_free(ctx *c) {
  cont_eq_free(c->b);
  cont_eval_free(c->E);
  vf_problem_free(c->pr);
  vf_fp_free(c->w);
  vf_model_free(c->m);
  vf_shape_table_free(c->tab);
}

/* Trace from x0 at the base parameters, parameter increasing (dir +1) or
 * decreasing, inside the engine-coordinate box [lo, hi]. */
static int trace(ctx *c, const double x0[2], double dir, double lo, double hi) {
  double p0[VF_PROBLEM_NP], d[3] = {0, 0, dir};
  vf_problem_param_vector(c->pr, p0);
  cont_eq_set_pbox(c->b, lo, hi);
  int st = cont_eq_set_along(c->b, x0, p0, d, 0.0);
  while (st == CONT_SUCCESS && cont_eq_test(c->b) == CONT_CONTINUE) st = cont_eq_iterate(c->b);
  return st;
}

/* First special point of a type, or -1. */
static int find_special(const cont_eq *b, int type, cont_eq_special *sp) {
  for (int k = 0; k < cont_eq_nspecial(b); k++) {
    cont_eq_get_special(b, k, sp);
    if (sp->type == type) return k;
  }
  return -1;
}

static size_t count_at(ctx *c, vf_param_id which, double v, vf_fixed_point *fp) {
  size_t n = 0;
  vf_model_set_param(c->m, which, v);
  if (vf_fp_find(c->w, c->m, fp, VF_FP_MAX_POINTS, &n) != VF_SUCCESS) return 0;
  return n;
}

static void check_fold(check_tally *T, int log_param) {
  const char *mode = log_param ? "log shear" : "linear shear";
  ctx c;
  ctx_init(&c, 0.78, 2.385, 0.0, 0.37, VF_PAR_SHEAR, log_param);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = count_at(&c, VF_PAR_SHEAR, 0.37, fp);
  check_true(T, n == 3, "%s: 3 fixed points at shear 0.37", mode);
  double lo = vf_problem_param_coord(c.pr, 0.37, VF_PAR_SHEAR);
  double hi = vf_problem_param_coord(c.pr, 50.0, VF_PAR_SHEAR);
  /* fold by the finder: bisection on the count 3 -> 1 */
  double a = 0.37, bnd = 50.0;
  while (bnd - a > 1e-14 * bnd) {
    double mid = 0.5 * (a + bnd);
    if (count_at(&c, VF_PAR_SHEAR, mid, fp) == 3) a = mid; else bnd = mid;
  }
  double fold_count = 0.5 * (a + bnd);
  count_at(&c, VF_PAR_SHEAR, 0.37, fp);
  int found = 0;
  double sfold[3];
  for (size_t i = 0; i < n; i++) {
    double x0[2] = {fp[i].s, fp[i].theta};
    int st = trace(&c, x0, 1.0, lo, hi);
    check_true(T, st == CONT_SUCCESS && cont_eq_stop_reason(c.b) == CONT_CURVE_BOX,
               "%s: branch from fixed point %zu (%s) ends in the box", mode, i,
               vf_fp_type_name(fp[i].type));
    cont_eq_special sp;
    if (find_special(c.b, CONT_SP_FOLD, &sp) >= 0) {
      double shear = vf_problem_param_value(c.pr, sp.p, VF_PAR_SHEAR);
      check_close(T, shear, fold_count, 0, 1e-8,
                  "%s: LP on branch %zu = merge of two finder roots (bisection on the count)", mode, i);
      check_true(T, sp.status == CONT_SUCCESS, "%s: LP located and polished", mode);
      sfold[found++] = shear;
    }
  }
  check_true(T, found == 2, "%s: the fold is found on both branches through it (%d)", mode, found);
  if (found == 2)
    check_close(T, sfold[0], sfold[1], 0, 1e-10, "%s: both traversal directions agree", mode);
  ctx_free(&c);
}

/* trace of the finder's fixed point nearest (s, theta) at eta_mb = v. */
static double finder_trace(ctx *c, double v, double s, double th, double *det) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = count_at(c, VF_PAR_ETA_MB, v, fp), best = 0;
  for (size_t i = 1; i < n; i++)
    if (hypot(fp[i].s - s, fp[i].theta - th) < hypot(fp[best].s - s, fp[best].theta - th)) best = i;
  if (n == 0) return NAN;
  if (det) *det = fp[best].det;
  return fp[best].trace;
}

/* RK4 from (s, theta) + small offset; returns the theta oscillation
 * amplitude (max - min)/2 over the last t_window. */
static double cycle_amplitude(const vf_model *m, double s, double th, double t_end,
                              double t_window) {
  double y[2] = {s + 2e-4, th}, dt = 0.01;
  double tmin = INFINITY, tmax = -INFINITY;
  long steps = (long)(t_end / dt);
  for (long k = 0; k < steps; k++) {
    if (model_rk4_step(m, y, dt) != VF_SUCCESS) return NAN;
    if ((k + 1) * dt > t_end - t_window) {
      tmin = fmin(tmin, y[1]);
      tmax = fmax(tmax, y[1]);
    }
  }
  return 0.5 * (tmax - tmin);
}

static void check_hopf(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 1.0, 0.0, 10.0, VF_PAR_ETA_MB, 0);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = count_at(&c, VF_PAR_ETA_MB, 0.0, fp);
  /* from eta_mb = 0 upwards: every branch, collect the HB */
  cont_eq_special up;
  int have_up = 0;
  for (size_t i = 0; i < n && !have_up; i++) {
    double x0[2] = {fp[i].s, fp[i].theta};
    trace(&c, x0, 1.0, 0.0, 3.0);
    have_up = find_special(c.b, CONT_SP_HOPF, &up) >= 0;
  }
  check_true(T, have_up, "Hopf: an HB is found continuing eta_mb upwards from 0");
  if (!have_up) {
    ctx_free(&c);
    return;
  }
  double eta_up = up.p[VF_PAR_ETA_MB], s_h = up.x[0], th_h = up.x[1];
  double omega_up = up.omega, l1_up = up.l1;
  printf("     HB at eta_mb = %.15g, alpha_D = %.10g, theta = %.10g, omega = %.10g, l1 = %.10g\n",
         eta_up, 0.0 + vf_shape_table_alpha_max(c.tab) - s_h * s_h, th_h, omega_up, l1_up);
  check_true(T, up.status == CONT_SUCCESS && isfinite(l1_up), "Hopf: located, polished, l1 finite");
  /* the finder: bisection on tr J of the nearest fixed point */
  double a = eta_up - 0.05, b = eta_up + 0.05;
  double ta = finder_trace(&c, a, s_h, th_h, NULL), tb = finder_trace(&c, b, s_h, th_h, NULL);
  check_true(T, ta * tb < 0, "Hopf: tr J of the finder's point changes sign across (%.3g, %.3g)", ta, tb);
  for (int it = 0; it < 200 && b - a > 1e-14; it++) {
    double mid = 0.5 * (a + b), tm = finder_trace(&c, mid, s_h, th_h, NULL);
    if ((tm > 0) == (ta > 0)) a = mid; else b = mid;
  }
  double det = NAN;
  finder_trace(&c, 0.5 * (a + b), s_h, th_h, &det);
  check_close(T, eta_up, 0.5 * (a + b), 0, 1e-8, "Hopf: HB = root of tr J of the finder's fixed point");
  check_true(T, det > 0, "Hopf: det J > 0 there (a Hopf, not a neutral saddle)");
  check_close(T, omega_up, sqrt(det), 1e-7, 0, "Hopf: omega = sqrt(det J)");
  /* from eta_mb = 3 downwards */
  ctx d;
  ctx_init(&d, 0.78, 1.0, 3.0, 10.0, VF_PAR_ETA_MB, 0);
  n = count_at(&d, VF_PAR_ETA_MB, 3.0, fp);
  cont_eq_special down;
  int have_down = 0;
  for (size_t i = 0; i < n && !have_down; i++) {
    double x0[2] = {fp[i].s, fp[i].theta};
    trace(&d, x0, -1.0, 0.0, 3.0);
    have_down = find_special(d.b, CONT_SP_HOPF, &down) >= 0;
  }
  check_true(T, have_down, "Hopf: found continuing eta_mb downwards from 3");
  if (have_down) {
    check_close(T, down.p[VF_PAR_ETA_MB], eta_up, 0, 1e-10, "Hopf: both directions give the same eta_mb");
    check_close(T, down.l1, l1_up, 1e-6, 0, "Hopf: both directions give the same l1");
  }
  ctx_free(&d);
  /* l1 with the engine's f-based finite differences (no adapter B, C) */
  cont_problem bare = *vf_problem_cont(c.pr);
  bare.B = NULL;
  bare.C = NULL;
  cont_eval *Eb = cont_eval_alloc(&bare, NULL);
  cont_codim1 *cd = cont_codim1_alloc(Eb, NULL);
  double om2, l1b;
  int st = cont_hopf_l1(cd, up.x, up.p, omega_up, &om2, &l1b);
  check_true(T, st == CONT_SUCCESS, "Hopf: l1 from f-based differences computed");
  check_close(T, l1b, l1_up, 1e-3, 0, "Hopf: l1 (adapter B, C) = l1 (engine FD of f)");
  cont_codim1_free(cd);
  cont_eval_free(Eb);
  /* the sign of l1 by integration: on the unstable side a small stable cycle */
  double side = finder_trace(&c, eta_up + 0.01, s_h, th_h, NULL) > 0 ? 1.0 : -1.0;
  double amp1, amp4;
  vf_model_set_param(c.m, VF_PAR_ETA_MB, eta_up + side * 0.004);
  amp1 = cycle_amplitude(c.m, s_h, th_h, 600.0, 20.0);
  vf_model_set_param(c.m, VF_PAR_ETA_MB, eta_up + side * 0.016);
  amp4 = cycle_amplitude(c.m, s_h, th_h, 600.0, 20.0);
  printf("     cycle amplitudes in theta: %.4g at distance 0.004, %.4g at 0.016\n", amp1, amp4);
  check_true(T, l1_up < 0, "Hopf: l1 < 0 (supercritical)");
  check_true(T, amp1 > 0 && amp4 < 0.1, "Hopf: small cycles on the unstable side (%.3g, %.3g)", amp1, amp4);
  check_close(T, amp4 / amp1, 2.0, 0.15, 0, "Hopf: amplitude ~ sqrt(distance) (ratio at 4x distance)");
  ctx_free(&c);
}

static void check_high_shear(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 1.0, 0.0, 0.37, VF_PAR_SHEAR, 1);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = count_at(&c, VF_PAR_SHEAR, 0.37, fp), k = n;
  for (size_t i = 0; i < n; i++)
    if (fp[i].stable) k = i;
  check_true(T, k < n, "high shear: a stable fixed point at shear 0.37");
  if (k == n) {
    ctx_free(&c);
    return;
  }
  double x0[2] = {fp[k].s, fp[k].theta};
  int st = trace(&c, x0, 1.0, log(0.37), log(1e4));
  check_true(T, st == CONT_SUCCESS && cont_eq_stop_reason(c.b) == CONT_CURVE_BOX,
             "high shear: branch reaches shear 1e4 (status %d, stop %d)", st, cont_eq_stop_reason(c.b));
  int rows = cont_eq_nrows(c.b), finite = 1, spos = 1;
  double worst = 0, s_last = NAN, shear_last = NAN;
  for (int i = 0; i < rows; i++) {
    cont_eq_row row;
    vf_fixed_point q;
    cont_eq_get_row(c.b, i, &row);
    if (vf_problem_classify(c.pr, row.x, row.p, &q) != VF_SUCCESS) finite = 0;
    finite &= isfinite(q.alpha) && isfinite(q.theta) && isfinite(q.trace) && isfinite(q.det);
    spos &= q.s > 0;
    worst = fmax(worst, q.residual);
    s_last = q.s;
    shear_last = vf_problem_param_value(c.pr, row.p, VF_PAR_SHEAR);
  }
  check_true(T, finite, "high shear: all %d rows finite", rows);
  check_true(T, spos, "high shear: s > 0 on every row (alpha_D < alpha_max)");
  check_le(T, worst, 1e-9, "high shear: max residual over the rows");
  check_true(T, shear_last >= 1e4 && s_last < 0.01, "high shear: last row shear %.4g, s %.3g", shear_last, s_last);
  /* the last row is a fixed point of the finder at that shear */
  vf_fixed_point q[VF_FP_MAX_POINTS];
  size_t m = count_at(&c, VF_PAR_SHEAR, shear_last, q);
  double dmin = INFINITY;
  for (size_t i = 0; i < m; i++) dmin = fmin(dmin, fabs(q[i].s - s_last));
  check_le(T, dmin, 1e-9, "high shear: last row = a finder root at that shear (|ds|)");
  ctx_free(&c);
}

int main(void) {
  check_tally T = {0, 0};
  check_fold(&T, 1);
  check_fold(&T, 0);
  check_hopf(&T);
  check_high_shear(&T);
  return check_done(&T);
}
