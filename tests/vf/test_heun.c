/* test_heun.c -- stochastic Heun of vesflow/ode.h on geometric Brownian
 * motion in Stratonovich form, dX = a X dt + b X o dW, exact solution
 * X(t) = X0 exp(a t + b W(t)).
 *
 * Strong error E|X_h(T) - X(T)| and weak error E[X_h(T)] - E[X(T)] at four
 * step sizes on coupled paths (the coarse increments are sums of the fine
 * ones, so every level sees the same Brownian path).  For scalar (hence
 * commutative) noise the Heun scheme is strong order 1 (its general strong
 * order is 1/2) and weak order 1.  The weak error is estimated by the mean
 * of the pathwise error X_h(T) - X(T) (the exact solution as a control
 * variate: its Monte Carlo error is ~ strong error / sqrt(N), far below the
 * bias), and the plain Monte Carlo mean is compared with the closed form
 *   E[X_h(T)] = X0 (1 + a h + (a^2 h^2 + b^2 h)/2)^(T/h)
 * which follows from the Heun step X1 = X (1 + z + z^2/2), z = a h + b dW.
 *
 * Non-commutative noise (dX1 = sig o dW1, dX2 = c X1 o dW2): strong order
 * 1/2 against a fine-step reference on the same path.
 *
 * Reproducibility: same seed -> bit-identical trajectory; different seeds
 * differ; reseed restarts the stream. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "check.h"
#include "vesflow/ode.h"
#include "vesflow/status.h"

typedef struct { double a, b; } gbm_par;

static int gbm_rhs(double t, const double y[], double f[], void *p) {
  (void)t;
  const gbm_par *q = p;
  for (int i = 0; i < 2; ++i) f[i] = q->a * y[i];
  return 0;
}
static int gbm_noise(double t, const double y[], double g[], void *p) {
  (void)t;
  const gbm_par *q = p;
  for (int i = 0; i < 2; ++i) g[i] = q->b * y[i];
  return 0;
}
static int gbm_rhs1(double t, const double y[], double f[], void *p) {
  (void)t;
  f[0] = ((const gbm_par *)p)->a * y[0];
  return 0;
}
static int gbm_noise1(double t, const double y[], double g[], void *p) {
  (void)t;
  g[0] = ((const gbm_par *)p)->b * y[0];
  return 0;
}

#define NLEV 4
#define NFINE 64 /* fine steps per path (level 0 uses all, level k sums 2^k) */

typedef struct { double strong[NLEV], weak[NLEV], weak_sd[NLEV], mean[NLEV], mean_sd[NLEV]; } conv_result;

/* Levels: h = T/64, T/32, T/16, T/8. */
static void convergence(const gbm_par *q, double x0, double T, int npaths, conv_result *r) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 20071237UL);
  vf_ode_system sys = {gbm_rhs1, gbm_noise1, NULL, 1, (void *)q};
  vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_HEUN, 1, NULL, 1, NULL);
  double sum_abs[NLEV] = {0}, sum_e[NLEV] = {0}, sum_e2[NLEV] = {0}, sum_x[NLEV] = {0},
         sum_x2[NLEV] = {0};
  double dwf[NFINE], hf = T / NFINE;
  for (int path = 0; path < npaths; ++path) {
    double W = 0.0;
    for (int i = 0; i < NFINE; ++i) {
      dwf[i] = gsl_ran_gaussian_ziggurat(rng, sqrt(hf));
      W += dwf[i];
    }
    double x_exact = x0 * exp(q->a * T + q->b * W);
    for (int lev = 0; lev < NLEV; ++lev) {
      int m = 1 << lev, n = NFINE / m;
      vf_ode_solver_set(s, &sys, NULL, 0.0, &x0);
      for (int j = 0; j < n; ++j) {
        double dw = 0.0;
        for (int i = 0; i < m; ++i) dw += dwf[j * m + i];
        vf_ode_solver_step_dw(s, hf * m, &dw);
      }
      double x = vf_ode_solver_y(s)[0], e = x - x_exact;
      sum_abs[lev] += fabs(e);
      sum_e[lev] += e;
      sum_e2[lev] += e * e;
      sum_x[lev] += x;
      sum_x2[lev] += x * x;
    }
  }
  for (int lev = 0; lev < NLEV; ++lev) {
    double N = npaths;
    r->strong[lev] = sum_abs[lev] / N;
    r->weak[lev] = sum_e[lev] / N;
    r->weak_sd[lev] = sqrt((sum_e2[lev] / N - r->weak[lev] * r->weak[lev]) / N);
    r->mean[lev] = sum_x[lev] / N;
    r->mean_sd[lev] = sqrt((sum_x2[lev] / N - r->mean[lev] * r->mean[lev]) / N);
  }
  vf_ode_solver_free(s);
  gsl_rng_free(rng);
}

/* Least-squares slope of log(err) against log(h) over the levels. */
static double fit_order(const double err[NLEV]) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int lev = 0; lev < NLEV; ++lev) {
    double x = log((double)(1 << lev)), y = log(fabs(err[lev]));
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (NLEV * sxy - sx * sy) / (NLEV * sxx - sx * sx);
}

static void test_orders(check_tally *T) {
  gbm_par q = {0.731, 0.583};
  double x0 = 1.37, tend = 1.0;
  conv_result r;
  convergence(&q, x0, tend, 40000, &r);
  double ps = fit_order(r.strong), pw = fit_order(r.weak);
  check_close(T, ps, 1.0, 0.0, 0.1, "heun strong order on scalar GBM (commutative noise: 1; >= 1/2 in general)");
  check_close(T, pw, 1.0, 0.0, 0.15, "heun weak order on GBM");
  for (int lev = 0; lev < NLEV; ++lev) {
    double h = tend / (NFINE >> lev);
    check_le(T, 5.0 * r.weak_sd[lev], fabs(r.weak[lev]), "h = 1/%d: weak bias resolved (5 sd < |bias|)",
             NFINE >> lev);
    double mean_h = x0 * pow(1.0 + q.a * h + 0.5 * (q.a * q.a * h * h + q.b * q.b * h), tend / h);
    check_close(T, r.mean[lev], mean_h, 0.0, 4.0 * r.mean_sd[lev],
                "h = 1/%d: Monte Carlo mean matches the closed-form Heun mean (4 sd)", NFINE >> lev);
  }
  /* The exact Stratonovich mean differs from the Heun mean by the weak bias. */
  double mean_exact = x0 * exp((q.a + 0.5 * q.b * q.b) * tend);
  double h0 = tend / NFINE;
  double mean_h0 = x0 * pow(1.0 + q.a * h0 + 0.5 * (q.a * q.a * h0 * h0 + q.b * q.b * h0), tend / h0);
  check_close(T, r.weak[0], mean_h0 - mean_exact, 0.0, 4.0 * r.weak_sd[0],
              "h = 1/64: measured weak error equals closed-form bias (4 sd)");
}

/* Non-commutative diagonal noise: dX1 = sig o dW1, dX2 = c X1 o dW2 (the
 * noise of X2 depends on X1, so L^1 g2 != L^2 g1).  X2(T) contains the Levy
 * area of (W1, W2), which no increment-only scheme resolves: Heun is strong
 * order 1/2 here.  Reference: Heun on the same path with h = T/2048. */
typedef struct { double sig, c; } lev_par;
static int lev_rhs(double t, const double y[], double f[], void *p) {
  (void)p; (void)t; (void)y;
  f[0] = f[1] = 0.0;
  return 0;
}
static int lev_noise(double t, const double y[], double g[], void *p) {
  (void)t;
  const lev_par *q = p;
  g[0] = q->sig;
  g[1] = q->c * y[0];
  return 0;
}
#define LFINE 2048
static void test_noncommutative(check_tally *T) {
  lev_par q = {0.917, 1.283};
  vf_ode_system sys = {lev_rhs, lev_noise, NULL, 2, &q};
  vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_HEUN, 2, NULL, 1, NULL);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 31415UL);
  static double dw[LFINE][2];
  double y0[2] = {0.613, -0.27}, tend = 1.0, hf = tend / LFINE, err[NLEV] = {0};
  int npaths = 1500, coarse[NLEV] = {128, 64, 32, 16};
  for (int path = 0; path < npaths; ++path) {
    for (int i = 0; i < LFINE; ++i)
      for (int c = 0; c < 2; ++c) dw[i][c] = gsl_ran_gaussian_ziggurat(rng, sqrt(hf));
    vf_ode_solver_set(s, &sys, NULL, 0.0, y0);
    for (int i = 0; i < LFINE; ++i) vf_ode_solver_step_dw(s, hf, dw[i]);
    double ref = vf_ode_solver_y(s)[1];
    for (int lev = 0; lev < NLEV; ++lev) {
      int n = coarse[lev], m = LFINE / n;
      vf_ode_solver_set(s, &sys, NULL, 0.0, y0);
      for (int j = 0; j < n; ++j) {
        double inc[2] = {0.0, 0.0};
        for (int i = 0; i < m; ++i) { inc[0] += dw[j * m + i][0]; inc[1] += dw[j * m + i][1]; }
        vf_ode_solver_step_dw(s, hf * m, inc);
      }
      err[lev] += fabs(vf_ode_solver_y(s)[1] - ref) / npaths;
    }
  }
  check_close(T, fit_order(err), 0.5, 0.0, 0.08, "heun strong order on non-commutative noise (Levy area): 1/2");
  vf_ode_solver_free(s);
  gsl_rng_free(rng);
}

typedef struct { double buf[2 * 201]; int n; } traj;
static int rec(double t, const double y[], void *p) {
  (void)t;
  traj *tr = p;
  if (tr->n < 201) { tr->buf[2 * tr->n] = y[0]; tr->buf[2 * tr->n + 1] = y[1]; }
  tr->n++;
  return 0;
}

static void run_traj(vf_ode_solver *s, const vf_ode_system *sys, traj *tr) {
  double y0[2] = {1.37, 0.842};
  memset(tr, 0, sizeof *tr);
  vf_ode_solver_set(s, sys, NULL, 0.0, y0);
  vf_ode_solver_evolve(s, 2.0, 0.01, rec, tr);
}

static void test_reproducible(check_tally *T) {
  gbm_par q = {0.731, 0.583};
  vf_ode_system sys = {gbm_rhs, gbm_noise, NULL, 2, &q};
  vf_ode_params p;
  vf_ode_params_default(&p);
  p.h = 2.5e-3;
  vf_ode_solver *s1 = vf_ode_solver_alloc(VF_ODE_HEUN, 2, &p, 4242UL, NULL);
  vf_ode_solver *s2 = vf_ode_solver_alloc(VF_ODE_HEUN, 2, &p, 4242UL, NULL);
  vf_ode_solver *s3 = vf_ode_solver_alloc(VF_ODE_HEUN, 2, &p, 4243UL, NULL);
  static traj a, b, c, d;
  run_traj(s1, &sys, &a);
  run_traj(s2, &sys, &b);
  run_traj(s3, &sys, &c);
  check_true(T, a.n == 201 && b.n == 201, "heun: 201 samples");
  check_true(T, memcmp(a.buf, b.buf, sizeof a.buf) == 0, "heun: same seed, bit-identical trajectory");
  check_true(T, memcmp(a.buf, c.buf, sizeof a.buf) != 0 && a.buf[400] != c.buf[400],
             "heun: different seed, different trajectory");
  check_true(T, a.buf[400] != a.buf[401], "heun: the two components get independent noise");
  vf_ode_solver_reseed(s1, 4242UL);
  run_traj(s1, &sys, &d);
  check_true(T, memcmp(a.buf, d.buf, sizeof a.buf) == 0, "heun: reseed restarts the stream");
  vf_ode_solver_free(s1);
  vf_ode_solver_free(s2);
  vf_ode_solver_free(s3);
}

/* Without noise Heun is the explicit trapezoidal rule: global order 2. */
static int lin_rhs(double t, const double y[], double f[], void *p) {
  (void)p;
  f[0] = -2.385 * y[0] + sin(1.37 * t);
  return 0;
}
static double heun_det_error(int n) {
  double lam = 2.385, om = 1.37, y0 = 0.713, tend = 2.15, d = lam * lam + om * om;
  double exact = (y0 + om / d) * exp(-lam * tend) + (lam * sin(om * tend) - om * cos(om * tend)) / d;
  vf_ode_params p;
  vf_ode_params_default(&p);
  p.h = tend / n;
  vf_ode_system sys = {lin_rhs, NULL, NULL, 1, NULL};
  vf_ode_solver *s = vf_ode_solver_alloc(VF_ODE_HEUN, 1, &p, 7, NULL);
  vf_ode_solver_set(s, &sys, NULL, 0.0, &y0);
  vf_ode_solver_evolve(s, tend, tend, NULL, NULL);
  double e = fabs(vf_ode_solver_y(s)[0] - exact);
  vf_ode_solver_free(s);
  return e;
}
static void test_deterministic_order(check_tally *T) {
  double e1 = heun_det_error(100), e2 = heun_det_error(200);
  check_close(T, log2(e1 / e2), 2.0, 0.0, 0.05, "heun without noise: order 2 (trapezoidal RK2)");
}

int main(void) {
  check_tally T = {0, 0};
  test_orders(&T);
  test_noncommutative(&T);
  test_reproducible(&T);
  test_deterministic_order(&T);
  return check_done(&T);
}
