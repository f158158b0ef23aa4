/* bench/bench_timing.h -- the timing helpers shared by the model-side
 * benchmarks (bench_model.c, bench_dynamics.c, bench_fixed_points.c).
 * Header-only (static functions, no state): a benchmark is one executable
 * per bench/bench_*.c file, so there is no library to put them in. */
#ifndef VESFLOW_BENCH_TIMING_H
#define VESFLOW_BENCH_TIMING_H

#include <stdlib.h>
#include <time.h>

/* Most timed repeats a benchmark takes (size of its rate arrays). */
#define BENCH_MAX_REPEATS 64

/* Monotonic wall clock in seconds. */
static inline double bench_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int bench_compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Median of v[0..n-1] (n >= 1); sorts v in place. */
static inline double bench_median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, bench_compare_doubles);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

#endif
