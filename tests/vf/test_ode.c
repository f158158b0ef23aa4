/* test_ode.c -- deterministic integrators of vesflow/ode.h on problems with
 * known solutions: RK4 global order 4, adaptive rk8pd meets its tolerance,
 * event location (harmonic oscillator crossing, bouncing ball resets),
 * step halving on recoverable failures, bad input. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "vesflow/ode.h"
#include "vesflow/status.h"

/* ---- y' = -lam y + sin(om t): exact solution in closed form ---- */
typedef struct { double lam, om; } lin_par;

static int lin_rhs(double t, const double y[], double f[], void *p) {
  const lin_par *q = p;
  f[0] = -q->lam * y[0] + sin(q->om * t);
  return 0;
}

static double lin_exact(const lin_par *q, double y0, double t) {
  double d = q->lam * q->lam + q->om * q->om;
  double c = y0 + q->om / d;
  return c * exp(-q->lam * t) + (q->lam * sin(q->om * t) - q->om * cos(q->om * t)) / d;
}

/* ---- harmonic oscillator y'' = -om^2 y ---- */
static int osc_rhs(double t, const double y[], double f[], void *p) {
  (void)t;
  double om = *(const double *)p;
  f[0] = y[1];
  f[1] = -om * om * y[0];
  return 0;
}
static double osc_event(double t, const double y[], void *p) {
  (void)p; (void)t;
  return y[0] - 0.4; }

/* ---- bouncing ball: y'' = -g, reset v -> -e v at y = 0 ---- */
typedef struct { double grav, e; } ball_par;
static int ball_rhs(double t, const double y[], double f[], void *p) {
  (void)t;
  const ball_par *b = p;
  f[0] = y[1];
  f[1] = -b->grav;
  return 0;
}
static double ball_event(double t, const double y[], void *p) {
  (void)p; (void)t;
  return y[0]; }
typedef struct { const ball_par *b; double times[8]; int n; } ball_log;
static int ball_apply(double t, double y[], void *p) {
  ball_log *log = p;
  if (log->n < 8) log->times[log->n] = t;
  log->n++;
  y[0] = 0.0; /* the located state is on the crossed side, |y| ~ 1e-13 */
  y[1] = -log->b->e * y[1];
  return VF_ODE_CONTINUE;
}

/* ---- relaxation with a hard wall: y' = lam (1 - y), rhs refuses y > 1 ---- */
static int wall_rhs(double t, const double y[], double f[], void *p) {
  (void)t;
  double lam = *(const double *)p;
  if (y[0] > 1.0) return 1; /* recoverable: outside the domain */
  f[0] = lam * (1.0 - y[0]);
  return 0;
}
static int fatal_rhs(double t, const double y[], double f[], void *p) {
  (void)p; (void)y;
  f[0] = 0.0;
  return t > 0.3 ? -1 : 0;
}

static double rk4_error(const lin_par *q, double y0, double T, int nsteps) {
  vf_ode_params p;
  vf_ode_params_default(&p);
  p.h = T / nsteps;
  vf_ode_system sys = {lin_rhs, NULL, NULL, 1, (void *)q};
  vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_RK4, 1, &p, 0, NULL);
  vf_ode_solver_set(s, &sys, NULL, 0.0, &y0);
  int st = vf_ode_solver_evolve(s, T, T, NULL, NULL);
  double err = st == VF_SUCCESS ? fabs(vf_ode_solver_y(s)[0] - lin_exact(q, y0, T)) : NAN;
  vf_ode_solver_free(s);
  return err;
}

typedef struct { double tmax_dev; int n; double t0, dt; } sample_log;
static int log_sample(double t, const double y[], void *p) {
  (void)y;
  sample_log *l = p;
  double want = l->t0 + l->n * l->dt;
  double dev = fabs(t - want);
  if (dev > l->tmax_dev) l->tmax_dev = dev;
  l->n++;
  return 0;
}

static void test_rk4_order(check_tally *T) {
  lin_par q = {2.385, 1.37};
  double y0 = 0.713, tend = 2.15;
  double e1 = rk4_error(&q, y0, tend, 40), e2 = rk4_error(&q, y0, tend, 80),
         e3 = rk4_error(&q, y0, tend, 160);
  double p12 = log2(e1 / e2), p23 = log2(e2 / e3);
  check_close(T, p12, 4.0, 0.0, 0.15, "rk4 observed order, h = T/40 -> T/80");
  check_close(T, p23, 4.0, 0.0, 0.1, "rk4 observed order, h = T/80 -> T/160");
  check_le(T, e3, 2e-9, "rk4 global error at h = T/160");
}

static void test_adaptive_tol(check_tally *T) {
  lin_par q = {2.385, 1.37};
  double y0 = 0.713, tend = 3.7, errs[2];
  double rtols[2] = {1e-6, 1e-10};
  for (int i = 0; i < 2; ++i) {
    vf_ode_params p;
    vf_ode_params_default(&p);
    p.rtol = rtols[i];
    p.atol = rtols[i] * 1e-2;
    vf_ode_system sys = {lin_rhs, NULL, NULL, 1, &q};
    vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 1, &p, 0, NULL);
    vf_ode_solver_set(s, &sys, NULL, 0.0, &y0);
    sample_log log = {0.0, 0, 0.0, 0.37};
    int st = vf_ode_solver_evolve(s, tend, 0.37, log_sample, &log);
    check_true(T, st == VF_SUCCESS, "adaptive rtol %g: evolve succeeds", rtols[i]);
    errs[i] = fabs(vf_ode_solver_y(s)[0] - lin_exact(&q, y0, tend));
    /* Local tolerance rtol*|y| + atol with |y| <= 1 here; the problem is
     * contractive, so the global error stays of the order of the local one. */
    check_le(T, errs[i], 10.0 * (rtols[i] + p.atol), "adaptive rtol %g: global error within 10x tolerance",
             rtols[i]);
    check_true(T, log.n == 11, "adaptive rtol %g: 11 samples (t = 0, 0.37, ..., 3.33, 3.7), got %d",
               rtols[i], log.n);
    check_le(T, log.tmax_dev, 1e-15 * tend, "adaptive rtol %g: samples land on t0 + k dt_out", rtols[i]);
    vf_ode_solver_free(s);
  }
  check_true(T, errs[1] < errs[0] * 1e-2, "adaptive: tighter tolerance gives a smaller error");
}

/* Crossing y = 0.4 (falling) of y = A cos(om t - phi), located exactly. */
static void test_event_oscillator(check_tally *T) {
  double om = 1.713, y0[2] = {1.2, 0.37};
  double A = hypot(y0[0], y0[1] / om), phi = atan2(y0[1] / om, y0[0]);
  double t_star = (phi + acos(0.4 / A)) / om;
  vf_ode_system sys = {osc_rhs, NULL, NULL, 2, &om};
  vf_ode_event ev = {osc_event, NULL, -1, NULL};
  vf_ode_method methods[2] = {VF_ODE_ADAPTIVE, VF_ODE_RK4};
  double tol[2] = {1e-12, 5e-12};
  for (int i = 0; i < 2; ++i) {
    vf_ode_params p;
    vf_ode_params_default(&p);
    p.rtol = 1e-13;
    p.atol = 1e-15;
    p.h = methods[i] == VF_ODE_RK4 ? 2.5e-4 : 1e-2;
    vf_ode_solver *s = vf_ode_solver_alloc(methods[i], 2, &p, 0, NULL);
    vf_ode_solver_set(s, &sys, &ev, 0.0, y0);
    int st = vf_ode_solver_evolve(s, 5.0, 0.5, NULL, NULL);
    const char *name = vf_ode_method_name(methods[i]);
    check_true(T, st == VF_ODE_STOPPED, "%s: event without apply stops the integration", name);
    check_close(T, vf_ode_solver_t(s), t_star, 0.0, tol[i], "%s: crossing time of y = 0.4", name);
    check_close(T, vf_ode_solver_last_event_t(s), t_star, 0.0, tol[i], "%s: recorded event time", name);
    check_close(T, vf_ode_solver_y(s)[0], 0.4, 0.0, 2.0 * tol[i], "%s: state at the event", name);
    check_true(T, vf_ode_solver_nevents(s) == 1, "%s: one event", name);
    vf_ode_solver_free(s);
  }
}

/* Bouncing ball: impact times t1 = (v0 + u)/g, u = sqrt(v0^2 + 2 g h0),
 * t_{k+1} = t_k + 2 e^k u / g.  RK4 and its cubic dense output are exact
 * on this quadratic motion, so both methods must hit them to rounding. */
static void test_event_reset(check_tally *T) {
  ball_par b = {3.71, 0.83};
  double y0[2] = {1.3, 0.6};
  double u = sqrt(y0[1] * y0[1] + 2.0 * b.grav * y0[0]);
  double t_want[4];
  t_want[0] = (y0[1] + u) / b.grav;
  for (int k = 1; k < 4; ++k) t_want[k] = t_want[k - 1] + 2.0 * pow(b.e, k) * u / b.grav;
  vf_ode_method methods[2] = {VF_ODE_RK4, VF_ODE_ADAPTIVE};
  for (int i = 0; i < 2; ++i) {
    ball_log log = {&b, {0}, 0};
    vf_ode_system sys = {ball_rhs, NULL, NULL, 2, &b};
    vf_ode_event ev = {ball_event, ball_apply, -1, &log};
    vf_ode_params p;
    vf_ode_params_default(&p);
    p.h = 0.0137;
    vf_ode_solver *s = vf_ode_solver_alloc(methods[i], 2, &p, 0, NULL);
    vf_ode_solver_set(s, &sys, &ev, 0.0, y0);
    double tend = 0.5 * (t_want[3] + t_want[3] + 2.0 * pow(b.e, 4) * u / b.grav);
    int st = vf_ode_solver_evolve(s, tend, 0.1, NULL, NULL);
    const char *name = vf_ode_method_name(methods[i]);
    check_true(T, st == VF_SUCCESS, "%s ball: evolve succeeds", name);
    check_true(T, log.n == 4 && vf_ode_solver_nevents(s) == 4, "%s ball: 4 resets, got %d", name, log.n);
    for (int k = 0; k < 4 && k < log.n; ++k)
      check_close(T, log.times[k], t_want[k], 0.0, 1e-12, "%s ball: impact %d time", name, k + 1);
    vf_ode_solver_free(s);
  }
}

/* A step whose stages leave the domain is split until they do not, and the
 * result is still the RK4 solution (error of the sub-steps it took). */
static void test_halving(check_tally *T) {
  double lam = 2.385, y0 = 0.0, tend = 2.7;
  vf_ode_params p;
  vf_ode_params_default(&p);
  p.h = 0.9; /* stage 2 at y0 + h/2 lam = 1.07 > 1: refused */
  vf_ode_system sys = {wall_rhs, NULL, NULL, 1, &lam};
  vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_RK4, 1, &p, 0, NULL);
  vf_ode_solver_set(s, &sys, NULL, 0.0, &y0);
  int st = vf_ode_solver_evolve(s, tend, 0.9, NULL, NULL);
  check_true(T, st == VF_SUCCESS, "halving: evolve succeeds");
  check_true(T, vf_ode_solver_nsplits(s) > 0, "halving: recoverable failures split the step (%lu splits)",
             vf_ode_solver_nsplits(s));
  check_close(T, vf_ode_solver_y(s)[0], 1.0 - exp(-lam * tend), 0.0, 2e-3,
              "halving: result close to the exact 1 - exp(-lam t)");
  check_true(T, fabs(vf_ode_solver_t(s) - tend) == 0.0, "halving: ends exactly at t_end");
  vf_ode_solver_free(s);
  /* Adaptive: GSL retries a refused step with a smaller one. */
  p.rtol = 1e-10;
  p.atol = 1e-12;
  s = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 1, &p, 0, NULL);
  vf_ode_solver_set(s, &sys, NULL, 0.0, &y0);
  st = vf_ode_solver_evolve(s, tend, 0.9, NULL, NULL);
  check_true(T, st == VF_SUCCESS, "adaptive with refused stages: evolve succeeds");
  check_close(T, vf_ode_solver_y(s)[0], 1.0 - exp(-lam * tend), 0.0, 1e-9,
              "adaptive with refused stages: result matches 1 - exp(-lam t)");
  vf_ode_solver_free(s);
}

static void test_bad_input(check_tally *T) {
  int st = 0;
  vf_ode_params p;
  vf_ode_params_default(&p);
  check_true(T, vf_ode_solver_alloc(VF_ODE_RK4, 0, &p, 0, &st) == NULL && st == VF_EINVAL,
             "bad input: dim 0 rejected");
  p.h = -0.1;
  check_true(T, vf_ode_solver_alloc(VF_ODE_RK4, 1, &p, 0, &st) == NULL && st == VF_EINVAL,
             "bad input: negative h rejected");
  check_true(T, vf_ode_solver_alloc((vf_ode_method)7, 1, NULL, 0, &st) == NULL && st == VF_EINVAL,
             "bad input: unknown method rejected");
  lin_par q = {2.385, 1.37};
  vf_ode_system sys1 = {lin_rhs, NULL, NULL, 1, &q}, sys2 = {lin_rhs, NULL, NULL, 2, &q};
  vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_RK4, 1, NULL, 0, &st);
  double y0 = 0.5, ynan = NAN;
  check_true(T, vf_ode_solver_set(s, &sys2, NULL, 0.0, &y0) == VF_EINVAL, "bad input: dimension mismatch");
  check_true(T, vf_ode_solver_set(s, &sys1, NULL, 0.0, &ynan) == VF_EINVAL, "bad input: NaN initial state");
  check_true(T, vf_ode_solver_set(s, &sys1, NULL, 0.0, &y0) == VF_SUCCESS, "bad input: valid set accepted");
  check_true(T, vf_ode_solver_step(s, -1.0) == VF_EINVAL, "bad input: t_limit before t");
  check_true(T, vf_ode_solver_evolve(s, 1.0, 0.0, NULL, NULL) == VF_EINVAL, "bad input: dt_out = 0");
  check_true(T, vf_ode_solver_step_dw(s, 0.1, &y0) == VF_EINVAL, "bad input: step_dw on rk4");
  vf_ode_system sysf = {fatal_rhs, NULL, NULL, 1, NULL};
  vf_ode_solver_set(s, &sysf, NULL, 0.0, &y0);
  check_true(T, vf_ode_solver_evolve(s, 1.0, 0.1, NULL, NULL) == VF_ECALLBACK,
             "bad input: fatal rhs gives VF_ECALLBACK (rk4)");
  vf_ode_solver_free(s);
  s = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 1, NULL, 0, &st);
  vf_ode_solver_set(s, &sysf, NULL, 0.0, &y0);
  check_true(T, vf_ode_solver_evolve(s, 1.0, 0.1, NULL, NULL) == VF_ECALLBACK,
             "bad input: fatal rhs gives VF_ECALLBACK (adaptive)");
  vf_ode_solver_free(s);
  vf_ode_solver_free(NULL);
}

int main(void) {
  check_tally T = {0, 0};
  test_rk4_order(&T);
  test_adaptive_tol(&T);
  test_event_oscillator(&T);
  test_event_reset(&T);
  test_halving(&T);
  test_bad_input(&T);
  return check_done(&T);
}
