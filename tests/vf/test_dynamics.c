/* test_dynamics.c -- vesicle trajectories (vesflow/dynamics.h).
 *
 * - fixed-shape limit: exact Keller-Skalak tumbling period
 *   2 pi/(shear sqrt(1 - B^2)) to 1e-9 (rk4 and adaptive);
 * - Fig. 1b parameters (V* = 0.78, eta_in = 1, eta_mb = 2.9): rk4 and
 *   adaptive agree to 1e-8 at shear 1.8 and 10 over t in [0, 30], and at
 *   shear 3 up to the first close approach to alpha_D = 0; shear 1.8 and 3
 *   tumble (theta decreases without bound), shear 10 swings (bounded);
 * - the alpha_D = 0 reset: located at alpha_D = VF_DYN_EVENT_FRACTION *
 *   reset_alpha to 1e-12, theta set to the
 *   pi/4 + k pi of the paper's branch (an upward jump), counter consistent, result insensitive to the
 *   restart offset reset_alpha;
 * - Heun with the model's noise: same seed bit-identical, different seeds
 *   differ, alpha_D stays in [0, alpha_max] (reflection);
 * - bad input. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "vesflow/classify.h"
#include "vesflow/dynamics.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

typedef struct {
  double th_min, th_max, a_min, a_max;
  double th_at_half, t_half;
  int n, bad;
} stats;

static int collect(const vf_dyn_sample *s, void *p) {
  stats *q = p;
  if (q->n == 0) { q->th_min = q->th_max = s->theta; q->a_min = q->a_max = s->alpha; }
  if (s->theta < q->th_min) q->th_min = s->theta;
  if (s->theta > q->th_max) q->th_max = s->theta;
  if (s->alpha < q->a_min) q->a_min = s->alpha;
  if (s->alpha > q->a_max) q->a_max = s->alpha;
  if (fabs(s->t - q->t_half) < 1e-9) q->th_at_half = s->theta;
  if (!isfinite(s->alpha) || !isfinite(s->theta)) q->bad++;
  q->n++;
  return 0;
}

static vf_model *make_model(const vf_shape_table *tab, double shear, double kT) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  p.eta_mb = 2.9;
  p.shear = shear;
  p.kT = kT;
  return vf_model_alloc(tab, &p, NULL);
}

static void base_params(vf_dyn_params *dp, vf_ode_method meth, double h, double t_end) {
  vf_dyn_params_default(dp);
  dp->method = meth;
  dp->ode.h = h;
  dp->ode.rtol = 1e-12;
  dp->ode.atol = 1e-14;
  dp->t_end = t_end;
  dp->dt_out = 0.01;
}

/* Fixed shape: from theta0 = -pi/2 theta decreases by N pi in N periods.
 * The period is measured from the end state by one Newton correction,
 * T = (t_end - (theta(t_end) - theta0 + N pi) / theta') / N, with
 * theta' = -(shear/2)(1 + B) at theta = -pi/2 (mod pi). */
static void test_fixed_shape_period(check_tally *T, const vf_shape_table *tab) {
  double shear = 2.385, alpha0 = 0.4721;
  vf_model *m = make_model(tab, shear, 0.0);
  double B = vf_model_B(m, alpha0);
  check_true(T, B > 0 && B < 1, "fixed shape: B(alpha0 = %g) = %.6f in (0, 1) (tumbling)", alpha0, B);
  double period = 2.0 * PI / (shear * sqrt(1.0 - B * B)); /* Keller-Skalak */
  int N = 3;
  vf_ode_method meths[2] = {VF_ODE_RK4, VF_ODE_ADAPTIVE};
  for (int i = 0; i < 2; ++i) {
    vf_dyn_params dp;
    base_params(&dp, meths[i], 1e-3, N * period);
    dp.fixed_shape = 1;
    dp.dt_out = dp.t_end;
    vf_dyn *d = vf_dyn_alloc(m, &dp, NULL);
    vf_dyn_set(d, alpha0, -0.5 * PI);
    stats q = {0};
    int st = vf_dyn_run(d, collect, &q);
    vf_dyn_sample s;
    vf_dyn_get(d, &s);
    double dth = -0.5 * shear * (1.0 + B);
    double t_cross = s.t - (s.theta - (-0.5 * PI - N * PI)) / dth;
    const char *name = vf_ode_method_name(meths[i]);
    check_true(T, st == VF_SUCCESS, "fixed shape %s: run succeeds", name);
    check_close(T, t_cross / N, period, 1e-9, 0.0, "fixed shape %s: period 2 pi/(shear sqrt(1-B^2))", name);
    check_close(T, s.alpha, alpha0, 1e-12, 0.0, "fixed shape %s: alpha frozen", name);
    vf_dyn_free(d);
  }
  vf_model_free(m);
}

/* Run one method, final state into *out, statistics into *q. */
static int run_one(const vf_model *m, vf_ode_method meth, double h, double t_end, double a0, double th0,
                   vf_dyn_sample *out, stats *q) {
  vf_dyn_params dp;
  base_params(&dp, meth, h, t_end);
  vf_dyn *d = vf_dyn_alloc(m, &dp, NULL);
  int st = vf_dyn_set(d, a0, th0);
  memset(q, 0, sizeof *q);
  q->t_half = 0.5 * t_end;
  if (st == VF_SUCCESS) st = vf_dyn_run(d, collect, q);
  vf_dyn_get(d, out);
  vf_dyn_free(d);
  return st;
}

static void test_fig1b(check_tally *T, const vf_shape_table *tab) {
  double shears[3] = {1.8, 3.0, 10.0};
  double a0 = vf_shape_table_alpha_prolate(tab), th0 = 0.0;
  for (int i = 0; i < 3; ++i) {
    vf_model *m = make_model(tab, shears[i], 0.0);
    /* Shear 3 passes within ~1.6e-4 of alpha_D = 0 at t ~ 2.587: compare up to t = 2.5. */
    double t_cmp = shears[i] == 3.0 ? 2.5 : 30.0;
    vf_dyn_sample r, a;
    stats qr, qa;
    int st1 = run_one(m, VF_ODE_RK4, 1e-4, t_cmp, a0, th0, &r, &qr);
    int st2 = run_one(m, VF_ODE_ADAPTIVE, 1e-3, t_cmp, a0, th0, &a, &qa);
    check_true(T, st1 == VF_SUCCESS && st2 == VF_SUCCESS, "shear %g: rk4 and adaptive runs succeed", shears[i]);
    check_close(T, r.alpha, a.alpha, 0.0, 1e-8, "shear %g: alpha_D(t = %g) rk4 (h = 1e-4) vs adaptive (tol 1e-12)",
                shears[i], t_cmp);
    check_close(T, r.theta, a.theta, 0.0, 1e-8, "shear %g: theta(t = %g) rk4 vs adaptive", shears[i], t_cmp);
    check_true(T, qr.bad == 0 && qa.bad == 0, "shear %g: no NaN in the samples", shears[i]);
    /* Long run (adaptive) for the regime. */
    double t_long = 60.0;
    st2 = run_one(m, VF_ODE_ADAPTIVE, 1e-3, t_long, a0, th0, &a, &qa);
    check_true(T, st2 == VF_SUCCESS, "shear %g: adaptive t = %g succeeds", shears[i], t_long);
    check_true(T, qa.a_min >= 0 && qa.a_max <= vf_shape_table_alpha_max(tab),
               "shear %g: alpha_D in [0, alpha_max] (got [%g, %g])", shears[i], qa.a_min, qa.a_max);
    if (shears[i] < 5) {
      check_true(T, qa.th_at_half < -2.0 * PI && a.theta < qa.th_at_half - 2.0 * PI,
                 "shear %g tumbles: theta(30) = %.3f < -2 pi, theta(60) = %.3f < theta(30) - 2 pi", shears[i],
                 qa.th_at_half, a.theta);
    } else {
      check_true(T, qa.th_max < 0.5 * PI && qa.th_min > -0.5 * PI && qa.th_max > 0.1 && qa.th_min < -0.1,
                 "shear %g swings: theta stays in (-pi/2, pi/2), range [%.3f, %.3f]", shears[i], qa.th_min,
                 qa.th_max);
    }
    vf_model_free(m);
  }
}

typedef struct {
  vf_dyn_reset_info first;
  double alpha_event; /* where the event is located: VF_DYN_EVENT_FRACTION * reset_alpha */
  double max_alpha, max_s_dev, max_jump, min_jump;
  int n, bad_theta;
} reset_log;

static void on_reset(const vf_dyn_reset_info *r, void *p) {
  reset_log *l = p;
  if (l->n == 0) l->first = *r;
  double dev = fabs(r->alpha_located - l->alpha_event);
  if (dev > l->max_alpha) l->max_alpha = dev;
  double k = (r->theta_after - 0.25 * PI) / PI;
  if (fabs(k - nearbyint(k)) > 1e-12) l->bad_theta++;
  double jump = r->theta_after - r->theta_before; /* signed: must be upward */
  if (l->n == 0 || jump > l->max_jump) l->max_jump = jump;
  if (l->n == 0 || jump < l->min_jump) l->min_jump = jump;
  l->n++;
}

static int run_reset_rule(const vf_model *m, vf_ode_method meth, double h, double t_end, double reset_alpha,
                          double ttol, int rule, reset_log *log, vf_dyn_sample *out,
                          unsigned long *counter_resets) {
  vf_dyn_params dp;
  base_params(&dp, meth, h, t_end);
  dp.reset_rule = rule;
  dp.reset_alpha = reset_alpha;
  dp.ode.event_ttol = ttol;
  dp.seed = 777;
  vf_dyn *d = vf_dyn_alloc(m, &dp, NULL);
  memset(log, 0, sizeof *log);
  log->alpha_event = VF_DYN_EVENT_FRACTION * reset_alpha;
  vf_dyn_set_reset_hook(d, on_reset, log);
  int st = vf_dyn_set(d, 0.4978, 0.0);
  if (st == VF_SUCCESS) st = vf_dyn_run(d, NULL, NULL);
  vf_dyn_get(d, out);
  *counter_resets = vf_ode_solver_nevents(vf_dyn_solver(d));
  vf_dyn_free(d);
  return st;
}

static int run_reset(const vf_model *m, vf_ode_method meth, double h, double t_end, double reset_alpha,
                     double ttol, reset_log *log, vf_dyn_sample *out, unsigned long *counter_resets) {
  return run_reset_rule(m, meth, h, t_end, reset_alpha, ttol, VF_RESET_NEAREST, log, out,
                        counter_resets);
}

/* RK4 at h = 1e-3 steps past alpha_D = 0 at shear 3 (the exact flow passes
 * at alpha_D ~ 1.6e-4): the paper's reset rule applies. */
static void test_reset(check_tally *T, const vf_shape_table *tab) {
  vf_model *m = make_model(tab, 3.0, 0.0);
  reset_log l1, l2, l3;
  vf_dyn_sample s1, s2, s3;
  unsigned long n1, n2, n3;
  int st = run_reset(m, VF_ODE_RK4, 1e-3, 10.0, 1e-10, 1e-13, &l1, &s1, &n1);
  check_true(T, st == VF_SUCCESS, "reset: rk4 run succeeds");
  check_true(T, l1.n >= 1, "reset: rk4 h = 1e-3 at shear 3 triggers resets (%d)", l1.n);
  check_true(T, (unsigned long)l1.n == s1.resets && n1 == s1.resets,
             "reset: counter = hook calls = solver events (%lu)", s1.resets);
  check_le(T, l1.max_alpha, 1e-12, "reset: located at alpha_D = %g reset_alpha to 1e-12", VF_DYN_EVENT_FRACTION);
  check_true(T, l1.bad_theta == 0, "reset: theta set to pi/4 + k pi");
  /* Default rule: the nearest representative, a jump of at most pi/2. */
  check_le(T, fmax(fabs(l1.min_jump), fabs(l1.max_jump)), 0.5 * PI + 1e-12,
           "reset: nearest rule moves theta by at most pi/2");
  /* Paper rule: alpha_D falls only where sin 2theta < 0, so the event meets
   * theta in (-pi/2, 0) + k pi and theta = pi/4 of the branch [-pi/2, pi/2)
   * is an upward jump of (pi/4, 3pi/4). */
  {
    reset_log lp;
    vf_dyn_sample sp;
    unsigned long np;
    int stp = run_reset_rule(m, VF_ODE_RK4, 1e-3, 10.0, 1e-10, 1e-13, VF_RESET_PAPER, &lp, &sp, &np);
    check_true(T, stp == VF_SUCCESS && lp.n >= 1, "reset: paper rule run resets (%d)", lp.n);
    check_true(T, lp.min_jump > 0.25 * PI - 1e-9, "reset: paper rule jumps upward, > pi/4 (min %.6f)",
               lp.min_jump);
    check_le(T, lp.max_jump, 0.75 * PI + 1e-9, "reset: paper rule jumps at most 3pi/4");
    check_true(T, vf_reset_theta(VF_RESET_PAPER, -0.8123) == 0.25 * PI &&
                      vf_reset_theta(VF_RESET_NEAREST, -0.8123) == -0.75 * PI &&
                      vf_reset_theta(VF_RESET_NEAREST, -0.7523) == 0.25 * PI,
               "reset: vf_reset_theta reads both rules (theta -0.8123, -0.7523)");
  }
  check_true(T, l1.first.t > 2.5 && l1.first.t < 2.7,
             "reset: first reset near the exact close approach t ~ 2.587 (got %.9f)", l1.first.t);
  /* A coarse event tolerance moves the located time by at most that
   * tolerance (same interpolant, same root). */
  st = run_reset(m, VF_ODE_RK4, 1e-3, 10.0, 1e-10, 1e-8, &l2, &s2, &n2);
  check_true(T, st == VF_SUCCESS && l2.n == l1.n, "reset: event_ttol 1e-8 gives the same number of resets");
  check_le(T, fabs(l2.first.t - l1.first.t), 1e-8, "reset: located time converges with event_ttol");
  /* The restart offset: reset_alpha 1e-12 instead of 1e-10 changes nothing
   * measurable (the flow contracts onto cos 2theta = 1/B near alpha = 0). */
  vf_dyn_sample s4;
  st = run_reset(m, VF_ODE_RK4, 1e-3, 3.0, 1e-10, 1e-13, &l1, &s4, &n1);
  st = st || run_reset(m, VF_ODE_RK4, 1e-3, 3.0, 1e-12, 1e-13, &l3, &s3, &n3);
  check_true(T, st == VF_SUCCESS && l3.n == 1 && l1.n == 1, "reset: one reset by t = 3 for reset_alpha 1e-10 and 1e-12");
  check_close(T, s3.alpha, s4.alpha, 0.0, 1e-8, "reset: alpha_D(3) independent of reset_alpha (1e-10 vs 1e-12)");
  check_close(T, s3.theta, s4.theta, 0.0, 1e-8, "reset: theta(3) independent of reset_alpha (1e-10 vs 1e-12)");
  vf_model_free(m);
}

typedef struct { double buf[3 * 2001]; int n; double a_min, a_max; int bad, status; } trace;
static int record(const vf_dyn_sample *s, void *p) {
  trace *tr = p;
  if (tr->n < 2001) {
    tr->buf[3 * tr->n] = s->alpha;
    tr->buf[3 * tr->n + 1] = s->theta;
    tr->buf[3 * tr->n + 2] = (double)s->resets;
  }
  if (tr->n == 0 || s->alpha < tr->a_min) tr->a_min = s->alpha;
  if (tr->n == 0 || s->alpha > tr->a_max) tr->a_max = s->alpha;
  if (!isfinite(s->alpha) || !isfinite(s->theta)) tr->bad++;
  tr->n++;
  return 0;
}

typedef struct { int located, unlocated_alpha_neg; } heun_resets;
/* default reset_alpha 1e-10: the event level is VF_DYN_EVENT_FRACTION of it */
static void on_heun_reset(const vf_dyn_reset_info *r, void *p) {
  heun_resets *h = p;
  double alpha_event = VF_DYN_EVENT_FRACTION * 1e-10;
  if (fabs(r->alpha_located - alpha_event) <= 1e-12) h->located++;
  else if (r->alpha_located < alpha_event) h->unlocated_alpha_neg++;
}

static void heun_run(const vf_model *m, unsigned long seed, trace *tr, heun_resets *hr,
                     unsigned long *nev, unsigned long *nunloc) {
  vf_dyn_params dp;
  base_params(&dp, VF_ODE_HEUN, 1e-3, 20.0);
  dp.seed = seed;
  vf_dyn *d = vf_dyn_alloc(m, &dp, NULL);
  memset(tr, 0, sizeof *tr);
  memset(hr, 0, sizeof *hr);
  vf_dyn_set_reset_hook(d, on_heun_reset, hr);
  vf_dyn_set(d, 0.4978, 0.0);
  tr->status = vf_dyn_run(d, record, tr);
  *nev = vf_ode_solver_nevents(vf_dyn_solver(d));
  *nunloc = vf_ode_solver_nevents_unlocated(vf_dyn_solver(d));
  vf_dyn_free(d);
}

static void test_heun(check_tally *T, const vf_shape_table *tab) {
  double shear = 3.0;
  vf_model *m = make_model(tab, shear, shear / 36.8); /* the paper's k_BT/kappa */
  static trace a, b, c;
  heun_resets ra, rb, rc;
  unsigned long nev, nun, nev2, nun2;
  heun_run(m, 20070328UL, &a, &ra, &nev, &nun);
  heun_run(m, 20070328UL, &b, &rb, &nev2, &nun2);
  heun_run(m, 20070329UL, &c, &rc, &nev2, &nun2);
  check_true(T, a.status == VF_SUCCESS && b.status == VF_SUCCESS && c.status == VF_SUCCESS, "heun: runs succeed");
  check_true(T, a.n == 2001 && b.n == 2001 && c.n == 2001, "heun: 2001 samples");
  check_true(T, nev > 0 && (unsigned long)ra.located == nev - nun,
             "heun: %lu resets, the %lu located ones at the event level to 1e-12", nev, nev - nun);
  check_true(T, (unsigned long)ra.unlocated_alpha_neg == nun,
             "heun: %lu step-end resets (re-hit in the same step), all past the event level", nun);
  check_true(T, memcmp(a.buf, b.buf, sizeof a.buf) == 0, "heun: same seed, bit-identical trajectory");
  check_true(T, memcmp(a.buf, c.buf, sizeof a.buf) != 0, "heun: different seed, different trajectory");
  check_true(T, a.bad == 0 && c.bad == 0, "heun: no NaN");
  check_true(T, a.a_min >= 0 && a.a_max <= vf_shape_table_alpha_max(tab) && c.a_min >= 0 &&
                    c.a_max <= vf_shape_table_alpha_max(tab),
             "heun: alpha_D within [0, alpha_max] (reflection at alpha_max)");
  vf_model_free(m);
  /* Strong noise near alpha_max: the reflection must keep alpha_D <= alpha_max. */
  m = make_model(tab, 0.3, 0.5);
  static trace e;
  heun_resets re;
  heun_run(m, 99UL, &e, &re, &nev, &nun);
  check_true(T, e.bad == 0 && e.a_max <= vf_shape_table_alpha_max(tab) && e.a_min >= 0,
             "heun kT = 0.5: alpha_D within [0, alpha_max], max %.6f", e.a_max);
  vf_model_free(m);
}

static void test_bad_input(check_tally *T, const vf_shape_table *tab) {
  vf_model *m = make_model(tab, 3.0, 0.0);
  vf_dyn_params dp;
  int st = 0;
  vf_dyn_params_default(&dp);
  dp.t_end = -1.0;
  check_true(T, vf_dyn_alloc(m, &dp, &st) == NULL && st == VF_EINVAL, "bad input: t_end < 0 rejected");
  vf_dyn_params_default(&dp);
  dp.reset_alpha = 0.0;
  check_true(T, vf_dyn_alloc(m, &dp, &st) == NULL && st == VF_EINVAL, "bad input: reset_alpha 0 rejected");
  check_true(T, vf_dyn_alloc(NULL, NULL, &st) == NULL && st == VF_EINVAL, "bad input: NULL model rejected");
  vf_dyn *d = vf_dyn_alloc(m, NULL, &st);
  check_true(T, d != NULL && st == VF_SUCCESS, "bad input: defaults accepted");
  check_true(T, vf_dyn_set(d, 0.0, 0.1) == VF_EINVAL, "bad input: alpha0 = 0 rejected");
  check_true(T, vf_dyn_set(d, 0.6, 0.1) == VF_EINVAL, "bad input: alpha0 > alpha_max rejected");
  check_true(T, vf_dyn_set(d, NAN, 0.1) == VF_EINVAL, "bad input: NaN alpha0 rejected");
  check_true(T, vf_dyn_set(d, 0.3, INFINITY) == VF_EINVAL, "bad input: infinite theta0 rejected");
  check_true(T, vf_dyn_set(d, vf_shape_table_alpha_max(tab), 0.1) == VF_SUCCESS,
             "bad input: alpha0 = alpha_max accepted");
  vf_dyn_free(d);
  vf_model_free(m);
}

/* ---- orbits that pass within ~1e-12 of alpha_D = 0 -------------------------
 * V* 0.78, eta_in 1, eta_mb 10, shear 8 .. 12: the tumbling / swinging orbit
 * passes so close to alpha_D = 0 that the flow's own pi/2 turn of theta
 * there was shorter than any step could resolve (the adaptive run failed
 * with "step size below its minimum" at alpha_D ~ 6e-12).  The run (default
 * adaptive settings of `vesflow run`) must reach t_end and agree with the
 * classifier, which integrates its own copy of the flow with its own reset
 * level (classify.h, alpha_reset 1e-9): the same kind (theta falls by pi
 * between successive resets for tumbling, returns for swinging) and the
 * same period, the interval between the last two resets, to 1e-6. */
typedef struct { double t[2], th[2]; int n; } last_resets;

static void on_last_reset(const vf_dyn_reset_info *r, void *p) {
  last_resets *l = p;
  l->t[0] = l->t[1];
  l->th[0] = l->th[1];
  l->t[1] = r->t;
  l->th[1] = r->theta_after;
  l->n++;
}

static void check_near_zero_orbit(check_tally *T, const vf_shape_table *tab, double shear,
                                  vf_f3_reading f3) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  p.eta_mb = 10.0;
  p.shear = shear;
  p.f3 = f3;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  dp.method = VF_ODE_ADAPTIVE;
  dp.t_end = 40.0;
  vf_dyn *d = vf_dyn_alloc(m, &dp, NULL);
  last_resets lr;
  memset(&lr, 0, sizeof lr);
  vf_dyn_set_reset_hook(d, on_last_reset, &lr);
  double alpha0 = vf_shape_table_alpha_prolate(tab);
  int st = vf_dyn_set(d, alpha0, 0.25 * PI);
  if (st == VF_SUCCESS) st = vf_dyn_run(d, NULL, NULL);
  const char *tag = f3 == VF_F3_FULL ? "full" : "deviatoric";
  check_true(T, st == VF_SUCCESS, "near alpha_D = 0, shear %g f3 %s: adaptive run to t = 40 (%s)",
             shear, tag, vf_strerror(st));
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, NULL);
  vf_attractor a;
  int cst = vf_classify(cw, alpha0, 0.25 * PI, &a);
  check_true(T, cst == VF_SUCCESS && a.resets_per_period == 1 && lr.n >= 3,
             "near alpha_D = 0, shear %g f3 %s: classified (%s, %d reset/period), run resets %d",
             shear, tag, vf_attractor_name(a.kind), a.resets_per_period, lr.n);
  double dth = lr.th[1] - lr.th[0];
  int run_tumbles = fabs(dth + PI) < 1e-9, run_swings = fabs(dth) < 1e-9;
  check_true(T, (a.kind == VF_ATTR_TUMBLING && run_tumbles) ||
                    (a.kind == VF_ATTR_SWINGING_RESET && run_swings),
             "near alpha_D = 0, shear %g f3 %s: run theta change per period %.6f matches %s",
             shear, tag, dth, vf_attractor_name(a.kind));
  check_close(T, lr.t[1] - lr.t[0], a.period, 1e-6, 0.0,
              "near alpha_D = 0, shear %g f3 %s: period between resets = classifier period",
              shear, tag);
  vf_classify_free(cw);
  vf_dyn_free(d);
  vf_model_free(m);
}

static void test_near_zero_orbits(check_tally *T, const vf_shape_table *tab) {
  check_near_zero_orbit(T, tab, 8.0, VF_F3_DEVIATORIC);
  check_near_zero_orbit(T, tab, 10.0, VF_F3_DEVIATORIC);
  check_near_zero_orbit(T, tab, 12.0, VF_F3_DEVIATORIC);
  check_near_zero_orbit(T, tab, 10.0, VF_F3_FULL);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, &st);
  check_true(&T, tab != NULL, "shape table V* = 0.78 builds");
  if (!tab) return check_done(&T);
  test_fixed_shape_period(&T, tab);
  test_fig1b(&T, tab);
  test_reset(&T, tab);
  test_heun(&T, tab);
  test_near_zero_orbits(&T, tab);
  test_bad_input(&T, tab);
  vf_shape_table_free(tab);
  return check_done(&T);
}
