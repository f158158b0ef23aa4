/* bench/bench_dynamics.c -- speed of the trajectory integrators on the model
 * (vf_dyn, include/vesflow/dynamics.h), at V* = 0.78, eta_in* = 1,
 * eta_mb* = 2.9, shear 1.8 (the first Fig. 1b curve: tumbling, with
 * alpha_D = 0 resets located by the event machinery).
 *
 * Prints, on one core, the median of rate_repeats timed runs of at least
 * min_seconds each:
 *   - the baseline: vector-field evaluations (vf_model_rhs) per second on
 *     the states of the same trajectory;
 *   - steps per second of fixed-step RK4 (h = 1e-3), the adaptive embedded
 *     pair (rtol 1e-10, atol 1e-12: the `vesflow run` defaults) and the
 *     stochastic Heun scheme (kT = 0.01, h = 1e-3);
 *   - the overhead ratio  steps/s x (rhs calls per step) / (rhs/s): 1 means
 *     the integrator costs nothing beyond its vector-field calls.  The rhs
 *     calls per step are the method's nominal stage counts (RK4 4, Heun 2
 *     plus two noise evaluations, GSL's rk8pd 13 per accepted step), so
 *     rejected adaptive steps, event location and resets show up as
 *     overhead > 1.
 * Asserts nothing (correctness: tests/vf/test_ode.c, test_heun.c,
 * test_dynamics.c).  Usage: bench_dynamics [--quick]. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench_timing.h"
#include "vesflow/dynamics.h"
#include "vesflow/model.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"
#include "vesflow/version.h"

typedef struct {
  int rate_repeats;   /* timed runs per figure (median reported) */
  double min_seconds; /* minimum duration of one timed run */
} bench_params;

static void bench_params_default(bench_params *bp) {
  bp->rate_repeats = 5;
  bp->min_seconds = 0.3;
}

/* States for the rhs baseline, recorded along the benchmarked trajectory. */
#define BENCH_NSTATES 1024

typedef struct {
  const vf_model *model;
  double y[BENCH_NSTATES][2]; /* (s, theta) */
  size_t n;
} state_set;

static int record_state(const vf_dyn_sample *smp, void *params) {
  state_set *S = params;
  if (S->n >= BENCH_NSTATES) return 1;
  S->y[S->n][0] = vf_model_s_of_alpha(S->model, smp->alpha);
  S->y[S->n][1] = smp->theta;
  S->n++;
  return 0;
}

/* rhs evaluations per second over the recorded states. */
static double rhs_rate(const bench_params *bp, const state_set *S, double *checksum) {
  double rates[BENCH_MAX_REPEATS];
  long count = 4096;
  for (int r = -1; r < bp->rate_repeats; r++) {
    double dydt[2], sum = 0.0, t0 = bench_now();
    for (long k = 0; k < count; k++) {
      vf_model_rhs(S->model, S->y[k % (long)S->n], dydt);
      sum += dydt[0] + dydt[1];
    }
    double dt = bench_now() - t0;
    *checksum += sum;
    if (r < 0) { /* calibration run */
      count = (long)((double)count * bp->min_seconds / fmax(dt, 1e-9)) + 1;
      continue;
    }
    rates[r] = (double)count / dt;
  }
  return bench_median(rates, bp->rate_repeats);
}

typedef struct {
  double steps_per_s;
  double steps_per_unit_t; /* accepted steps per unit of reduced time */
  unsigned long resets;
} step_figures;

/* Steps per second of one method: integrate from the default start for a
 * calibrated time span, vf_dyn_step until then. */
static int step_rate(const bench_params *bp, const vf_model *m, const vf_dyn_params *dp,
                     step_figures *out) {
  double rates[BENCH_MAX_REPEATS], span = 1.0;
  int status;
  vf_dyn *d = vf_dyn_alloc(m, dp, &status);
  if (!d) return status;
  double alpha0 = vf_shape_table_alpha_prolate(vf_model_table(m));
  for (int r = -1; r < bp->rate_repeats && status == VF_SUCCESS; r++) {
    status = vf_dyn_set(d, alpha0, 0.785398163397448309616); /* pi/4 */
    double t0 = bench_now();
    while (status == VF_SUCCESS && vf_ode_solver_t(vf_dyn_solver(d)) < span)
      status = vf_dyn_step(d, span);
    double dt = bench_now() - t0;
    double steps = (double)vf_ode_solver_nsteps(vf_dyn_solver(d));
    if (r < 0) { /* calibration run: choose the span for min_seconds */
      span *= bp->min_seconds / fmax(dt, 1e-9);
      continue;
    }
    rates[r] = steps / dt;
    out->steps_per_unit_t = steps / span;
    out->resets = vf_ode_solver_nevents(vf_dyn_solver(d));
  }
  if (status == VF_SUCCESS) out->steps_per_s = bench_median(rates, bp->rate_repeats);
  vf_dyn_free(d);
  return status;
}

static void print_method(const char *name, const step_figures *f, double rhs_per_step,
                         double rhs_per_s) {
  printf("%-24s %12.4g steps/s  %8.4g steps/tau  %6lu resets  overhead %.3g "
         "(%g rhs/step)\n",
         name, f->steps_per_s, f->steps_per_unit_t, f->resets,
         f->steps_per_s * rhs_per_step / rhs_per_s, rhs_per_step);
}

/* models[0] deterministic, models[1] with thermal noise (Heun) */
static int bench_methods(const bench_params *bp, vf_model *const models[2], double rhs_per_s) {
  static const struct {
    const char *name;
    vf_ode_method method;
    double rhs_per_step;
    int noisy;
  } runs[] = {{"rk4 (h = 1e-3)", VF_ODE_RK4, 4, 0},
              {"adaptive (rtol 1e-10)", VF_ODE_ADAPTIVE, 13, 0},
              {"heun (h = 1e-3, kT 0.01)", VF_ODE_HEUN, 2, 1}};
  for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
    vf_dyn_params dp;
    step_figures f = {0, 0, 0};
    vf_dyn_params_default(&dp);
    dp.method = runs[i].method;
    int st = step_rate(bp, models[runs[i].noisy], &dp, &f);
    if (st != VF_SUCCESS) {
      printf("%s failed: %s\n", runs[i].name, vf_strerror(st));
      return 1;
    }
    print_method(runs[i].name, &f, runs[i].rhs_per_step, rhs_per_s);
  }
  return 0;
}

/* The baseline states: one deterministic RK4 run of the same trajectory,
 * sampled BENCH_NSTATES times. */
static int record_trajectory(vf_model *m, state_set *S) {
  vf_dyn_params dp;
  int status;
  vf_dyn_params_default(&dp);
  dp.t_end = 40.0;
  dp.dt_out = dp.t_end / BENCH_NSTATES;
  vf_dyn *d = vf_dyn_alloc(m, &dp, &status);
  if (!d) return status;
  S->model = m;
  S->n = 0;
  status = vf_dyn_set(d, vf_shape_table_alpha_prolate(vf_model_table(m)), 0.785398163397448309616);
  if (status == VF_SUCCESS) status = vf_dyn_run(d, record_state, S);
  vf_dyn_free(d);
  return status == VF_SUCCESS && S->n > 0 ? VF_SUCCESS : VF_EFAILED;
}

int main(int argc, char **argv) {
  bench_params bp;
  vf_params p;
  int status;
  bench_params_default(&bp);
  if (argc > 1 && strcmp(argv[1], "--quick") == 0) {
    bp.rate_repeats = 3;
    bp.min_seconds = 0.03;
  }
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  p.eta_mb = 2.9;
  p.shear = 1.8;
  vf_shape_table *table = vf_shape_table_alloc(p.vstar, NULL, &status);
  vf_model *models[2] = {NULL, NULL};
  static state_set S;
  if (table) models[0] = vf_model_alloc(table, &p, &status);
  p.kT = 0.01;
  if (models[0]) models[1] = vf_model_alloc(table, &p, &status);
  if (models[1]) status = record_trajectory(models[0], &S);
  if (!models[1] || status != VF_SUCCESS) {
    printf("set-up failed: %s\n", vf_strerror(status));
    vf_model_free(models[0]);
    vf_model_free(models[1]);
    vf_shape_table_free(table);
    return 1;
  }
  double checksum = 0.0;
  printf("# bench_dynamics (vesflow %s), one thread; V* 0.78, eta_in* 1, eta_mb* 2.9, "
         "shear 1.8; median of %d runs >= %g s\n", VESFLOW_VERSION, bp.rate_repeats,
         bp.min_seconds);
  double rhs = rhs_rate(&bp, &S, &checksum);
  printf("%-24s %12.4g /s  (baseline, %zu states of the trajectory)\n", "rhs_evals", rhs, S.n);
  int bad = bench_methods(&bp, models, rhs);
  printf("# checksum %.6g\n", checksum);
  vf_model_free(models[0]);
  vf_model_free(models[1]);
  vf_shape_table_free(table);
  return bad;
}
