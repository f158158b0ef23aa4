/* bench/bench_model.c -- speed of the model core.
 *
 * Prints, on one core:
 *   - shape-table build time per V* (0.78, 0.85, 0.9, 0.95), median of
 *     BENCH_TABLE_REPEATS builds;
 *   - vector-field (vf_model_rhs) and Jacobian (vf_model_jac) evaluations
 *     per second over states spread across the whole family;
 *   - RK4 steps per second on the model (m2's integrator);
 *   - two baselines measured in the same run, so ratios can be quoted:
 *     a plain libm loop (sin + cos + sqrt per point: the transcendental work
 *     an rhs evaluation cannot avoid), and the bending energy by direct
 *     surface quadrature (what the table replaces).
 * Every rate is the median of BENCH_RATE_REPEATS timed runs of at least
 * BENCH_MIN_SECONDS each.  Usage: bench_model [--quick]  (--quick: fewer
 * repeats, for smoke tests). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_timing.h"
#include "vesflow/energy.h"
#include "vesflow/model.h"
#include "vesflow/ode.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"
#include "vesflow/version.h"

typedef struct {
  int table_repeats; /* builds per V* (median reported) */
  int rate_repeats;  /* timed runs per rate (median reported) */
  double min_seconds;/* minimum duration of one timed run */
} bench_params;

static void bench_params_default(bench_params *bp) {
  bp->table_repeats = 9;
  bp->rate_repeats = 5;
  bp->min_seconds = 0.2;
}

/* Number of distinct states cycled through by the rate loops: enough to
 * cover the family, small enough to stay in L1. */
#define BENCH_NSTATES 1024

/* A kernel runs `count` evaluations and returns a checksum (printed, so the
 * compiler cannot drop the work). */
typedef double (*bench_kernel)(void *ctx, long count);

/* Evaluations per second: double the count until one run lasts
 * min_seconds, then take the median rate of rate_repeats runs. */
static double measure_rate(const bench_params *bp, bench_kernel kernel,
                           void *ctx, double *checksum) {
  long count = 1024;
  double rates[BENCH_MAX_REPEATS];
  for (;;) {
    double t0 = bench_now();
    *checksum += kernel(ctx, count);
    if (bench_now() - t0 >= bp->min_seconds) break;
    count *= 2;
  }
  for (int r = 0; r < bp->rate_repeats; r++) {
    double t0 = bench_now();
    *checksum += kernel(ctx, count);
    rates[r] = (double)count / (bench_now() - t0);
  }
  return bench_median(rates, bp->rate_repeats);
}

/* States (s, theta) spread over s in (0, s_max) and theta in [-pi, pi]. */
typedef struct {
  const vf_model *model;
  const vf_surface_quad *quad;
  const vf_shape_table *table;
  double y[BENCH_NSTATES][2];
} bench_ctx;

static void fill_states(bench_ctx *c, double s_max) {
  for (int i = 0; i < BENCH_NSTATES; i++) {
    double u = (i + 0.5) / BENCH_NSTATES;
    c->y[i][0] = s_max * (0.001 + 0.998 * u);
    c->y[i][1] = 3.14159265358979 * (2.0 * fmod(u * 7.31, 1.0) - 1.0);
  }
}

static double kernel_rhs(void *ctx, long count) {
  bench_ctx *c = ctx;
  double dydt[2], sum = 0.0;
  for (long k = 0; k < count; k++) {
    vf_model_rhs(c->model, c->y[k % BENCH_NSTATES], dydt);
    sum += dydt[0] + dydt[1];
  }
  return sum;
}

static double kernel_jac(void *ctx, long count) {
  bench_ctx *c = ctx;
  double J[4], sum = 0.0;
  for (long k = 0; k < count; k++) {
    vf_model_jac(c->model, c->y[k % BENCH_NSTATES], J);
    sum += J[0] + J[3];
  }
  return sum;
}

/* Baseline 1: the transcendental core of one rhs (sin 2theta, cos 2theta
 * and a square root) in a plain loop. */
static double kernel_libm(void *ctx, long count) {
  bench_ctx *c = ctx;
  double sum = 0.0;
  for (long k = 0; k < count; k++) {
    const double *y = c->y[k % BENCH_NSTATES];
    sum += sin(2.0 * y[1]) + cos(2.0 * y[1]) + sqrt(y[0]);
  }
  return sum;
}

/* Baseline 2: F and the f3 integrals by direct quadrature on the table's
 * default rule, at the family's axes. */
static double kernel_quadrature(void *ctx, long count) {
  bench_ctx *c = ctx;
  vf_shape_point pt;
  vf_surface_integrals si;
  double sum = 0.0;
  for (long k = 0; k < count; k++) {
    vf_shape_table_eval(c->table, c->y[k % BENCH_NSTATES][0], &pt);
    vf_surface_quad_eval(c->quad, 1.0, pt.p, pt.q, &si);
    sum += si.F;
  }
  return sum;
}

static double kernel_table_point(void *ctx, long count) {
  bench_ctx *c = ctx;
  vf_shape_point pt;
  double sum = 0.0;
  for (long k = 0; k < count; k++) {
    vf_shape_table_eval(c->table, c->y[k % BENCH_NSTATES][0], &pt);
    sum += pt.F;
  }
  return sum;
}

/* The model as a vf_ode system (time does not enter the model). */
static int ode_rhs(double t, const double y[], double dydt[], void *params) {
  (void)t;
  return vf_model_rhs(params, y, dydt) == VF_SUCCESS ? 0 : 1;
}

/* RK4 steps per second on the model through the generic solver, at a
 * tank-treading parameter set (eta_in* = 1, eta_mb* = 0: the orbit stays
 * away from alpha_D = 0, so no reset enters the count). */
static int bench_rk4(const bench_params *bp, const vf_shape_table *table) {
  vf_params p;
  vf_ode_params op;
  int status;
  double rates[BENCH_MAX_REPEATS];
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(table);
  p.shear = 3.7;
  vf_ode_params_default(&op);
  op.h = 1e-3;
  vf_model *m = vf_model_alloc(table, &p, &status);
  vf_ode_solver *s = m ? vf_ode_solver_alloc(VF_ODE_RK4, 2, &op, 1, &status)
                       : NULL;
  if (!s) {
    printf("rk4 set-up failed: %s\n", vf_strerror(status));
    vf_model_free(m);
    return 1;
  }
  vf_ode_system sys = {ode_rhs, NULL, NULL, 2, m};
  double y0[2] = {vf_shape_table_s_prolate(table), 0.6};
  long steps = 1000;
  status = VF_SUCCESS;
  for (int r = -1; r < bp->rate_repeats; r++) {
    double t0;
    vf_ode_solver_set(s, &sys, NULL, 0.0, y0);
    t0 = bench_now();
    for (long k = 0; k < steps && status == VF_SUCCESS; k++)
      status = vf_ode_solver_step(s, 1e300);
    double dt = bench_now() - t0;
    if (status != VF_SUCCESS) {
      printf("rk4 step failed: %s\n", vf_strerror(status));
      break;
    }
    if (r < 0) { /* calibration run: choose the count for min_seconds */
      steps = (long)(steps * bp->min_seconds / (dt > 1e-9 ? dt : 1e-9)) + 1;
      continue;
    }
    rates[r] = (double)steps / dt;
  }
  if (status == VF_SUCCESS)
    printf("%-34s %12.4g /s   (h = %g, %ld steps, final s = %.6g)\n",
           "rk4_steps_model", bench_median(rates, bp->rate_repeats), op.h, steps,
           vf_ode_solver_y(s)[0]);
  vf_ode_solver_free(s);
  vf_model_free(m);
  return status == VF_SUCCESS ? 0 : 1;
}

static int bench_tables(const bench_params *bp) {
  const double vstars[] = {0.78, 0.85, 0.9, 0.95};
  double times[BENCH_MAX_REPEATS];
  printf("# shape-table build (vf_shape_table_alloc, default parameters), "
         "median of %d\n", bp->table_repeats);
  printf("%-34s %10s %12s\n", "quantity", "V*", "value");
  for (size_t i = 0; i < sizeof vstars / sizeof vstars[0]; i++) {
    for (int r = 0; r < bp->table_repeats; r++) {
      int status;
      double t0 = bench_now();
      vf_shape_table *t = vf_shape_table_alloc(vstars[i], NULL, &status);
      times[r] = bench_now() - t0;
      if (!t) {
        printf("table build failed at V* = %g: %s\n", vstars[i],
               vf_strerror(status));
        return 1;
      }
      vf_shape_table_free(t);
    }
    printf("%-34s %10.2f %12.4g s\n", "table_build_time", vstars[i],
           bench_median(times, bp->table_repeats));
  }
  return 0;
}

static void print_rate(const char *name, double rate, double baseline,
                       const char *baseline_name) {
  printf("%-34s %12.4g /s", name, rate);
  if (baseline > 0) printf("   (%.3g x %s)", rate / baseline, baseline_name);
  printf("\n");
}

static int bench_rates(const bench_params *bp, bench_ctx *c) {
  double checksum = 0.0;
  double libm = measure_rate(bp, kernel_libm, c, &checksum);
  double rhs = measure_rate(bp, kernel_rhs, c, &checksum);
  double jac = measure_rate(bp, kernel_jac, c, &checksum);
  double point = measure_rate(bp, kernel_table_point, c, &checksum);
  double quad = measure_rate(bp, kernel_quadrature, c, &checksum);
  printf("\n# evaluation rates at V* = 0.78, eta_in* = 2.385, eta_mb* = 2.9, "
         "shear 3.7 (median of %d runs >= %g s)\n",
         bp->rate_repeats, bp->min_seconds);
  print_rate("baseline_libm_sin_cos_sqrt", libm, 0, "");
  print_rate("rhs_evals", rhs, libm, "libm baseline");
  print_rate("jacobian_evals", jac, libm, "libm baseline");
  print_rate("table_point_evals", point, quad, "direct quadrature");
  print_rate("baseline_F_direct_quadrature", quad, 0, "");
  printf("# checksum %.6g\n", checksum);
  return 0;
}

int main(int argc, char **argv) {
  bench_params bp;
  vf_params p;
  int status;
  bench_ctx *c = calloc(1, sizeof *c);
  bench_params_default(&bp);
  if (argc > 1 && strcmp(argv[1], "--quick") == 0) {
    bp.table_repeats = 3;
    bp.rate_repeats = 3;
    bp.min_seconds = 0.02;
  }
  printf("# bench_model (vesflow %s), one thread\n", VESFLOW_VERSION);
  if (!c || bench_tables(&bp) != 0) return 1;

  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 2.385;
  p.eta_mb = 2.9;
  p.shear = 3.7;
  vf_shape_table *table = vf_shape_table_alloc(p.vstar, NULL, &status);
  vf_model *model = table ? vf_model_alloc(table, &p, &status) : NULL;
  vf_surface_quad *quad = vf_surface_quad_alloc(64, 64, &status);
  if (!table || !model || !quad) {
    printf("set-up failed: %s\n", vf_strerror(status));
    return 1;
  }
  c->model = model;
  c->table = table;
  c->quad = quad;
  fill_states(c, vf_shape_table_s_max(table));
  bench_rates(&bp, c);
  printf("\n# RK4 on the model, V* = 0.78, eta_in* = 1, eta_mb* = 0, shear 3.7"
         " (median of %d)\n", bp.rate_repeats);
  int bad = bench_rk4(&bp, table);
  vf_surface_quad_free(quad);
  vf_model_free(model);
  vf_shape_table_free(table);
  free(c);
  return bad;
}
