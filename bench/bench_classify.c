/* bench/bench_classify.c -- speed of the attractor classification and of
 * sweeps (classifications per second).
 *
 * Prints:
 *   - classifications per second (one initial condition, the prolate rest
 *     shape at pi/4) at representative points of V* = 0.78, eta_in* = 1:
 *     tank-treading, tumbling, smooth swinging (Fig. 1b shear 1.8 and 10),
 *     a point 1e-4 below the tumbling-to-swinging line (eta_mb* 2.9, where
 *     the orbit passes within ~1e-9 of alpha_D = 0), the bistable point
 *     (eta_mb* 1.6, shear 53.359), and the fixed-shape limit;
 *     each the median over BENCH_REPEATS timed runs of at least
 *     BENCH_MIN_SECONDS, with the reduced time integrated per
 *     classification;
 *   - the wall time of a small sweep (8 x 8 cells, 4 initial conditions
 *     each, eta_mb* 0..4.1 x shear 0.5..20 log) with 1 and 2 threads, and
 *     whether the two tables are bit-identical.
 * Usage: bench_classify [--quick]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vesflow/classify.h"
#include "vesflow/status.h"
#include "vesflow/sweep.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

typedef struct {
  const char *name;
  double eta_mb, shear;
  int fixed_shape;
} bench_point;

/* Median classifications per second at one point. */
static void bench_point_rate(const vf_shape_table *t, const bench_point *bp,
                             int repeats, double min_s) {
  vf_params p;
  int st;
  vf_params_default(&p);
  p.eta_mb = bp->eta_mb;
  p.shear = bp->shear;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.fixed_shape = bp->fixed_shape;
  vf_classify_workspace *w = vf_classify_alloc(m, &cp, &st);
  double a0, th0, rates[16];
  vf_coexist_initial(m, 0, &a0, &th0);
  vf_attractor a;
  st = vf_classify(w, a0, th0, &a);
  for (int r = 0; r < repeats; r++) {
    long n = 0;
    double t0 = now(), t1;
    do {
      vf_classify(w, a0, th0, &a);
      n++;
      t1 = now();
    } while (t1 - t0 < min_s);
    rates[r] = n / (t1 - t0);
  }
  qsort(rates, repeats, sizeof rates[0], cmp_double);
  printf("  %-34s %-16s %9.1f /s   (t_used %7.2f tau, period %.6g)\n",
         bp->name, vf_attractor_name(a.kind), rates[repeats / 2], a.t_used,
         a.period);
  vf_classify_free(w);
  vf_model_free(m);
}

static double bench_sweep(const vf_shape_table *t, int threads,
                          vf_sweep_cell *cells, int *status) {
  vf_params base;
  vf_params_default(&base);
  vf_sweep_grid g;
  vf_sweep_grid_default(&g);
  g.x_param = VF_PAR_ETA_MB;
  g.x_min = 0.0;
  g.x_max = 4.1;
  g.nx = 8;
  g.y_min = 0.5;
  g.y_max = 20.0;
  g.ny = 8;
  g.log_y = 1;
  g.n_threads = threads;
  double t0 = now();
  *status = vf_sweep_run(t, &base, &g, NULL, cells, NULL, NULL);
  return now() - t0;
}

int main(int argc, char **argv) {
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  int repeats = quick ? 1 : 5;
  double min_s = quick ? 0.05 : 0.3;
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  if (!t) return 1;
  printf("bench_classify: V* 0.78, eta_in* 1, one initial condition, "
         "median of %d runs >= %.2f s\n", repeats, min_s);
  const bench_point pts[] = {
      {"tank-treading (eta_mb 0.5, 1.8)", 0.5, 1.8, 0},
      {"tumbling (eta_mb 2.9, 1.8)", 2.9, 1.8, 0},
      {"swinging (eta_mb 2.9, 10)", 2.9, 10.0, 0},
      {"near the line (eta_mb 2.9, 3.0563)", 2.9, 3.0563, 0},
      {"bistable (eta_mb 1.6, 53.359)", 1.6, 53.359, 0},
      {"fixed shape (eta_mb 2.9, 1.8)", 2.9, 1.8, 1},
  };
  for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++)
    bench_point_rate(t, &pts[i], repeats, min_s);
  vf_sweep_cell *c1 = calloc(64, sizeof *c1), *c2 = calloc(64, sizeof *c2);
  int s1, s2;
  double w1 = bench_sweep(t, 1, c1, &s1);
  double w2 = bench_sweep(t, 2, c2, &s2);
  printf("sweep 8 x 8 cells x 4 initial conditions (eta_mb 0..4.1, shear "
         "0.5..20 log):\n");
  printf("  1 thread  %.3f s   (%s)\n", w1, vf_strerror(s1));
  printf("  2 threads %.3f s   (%s), speed-up %.2f, tables %s\n", w2,
         vf_strerror(s2), w1 / w2,
         memcmp(c1, c2, 64 * sizeof *c1) == 0 ? "bit-identical" : "DIFFER");
  free(c1);
  free(c2);
  vf_shape_table_free(t);
  return 0;
}
