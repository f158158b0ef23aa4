/* bench/bench_boundary.c -- speed of the tank-treading boundary (target:
 * the full boundary of one V* in one plane in < 0.1 s on one core).
 *
 * For each V* (0.78, 0.85, 0.9, 0.95) and plane (eta-in:shear at eta_mb* =
 * 0, eta-mb:shear at eta_in* = 1) with the default parameters of
 * vf_bd_params_plane_default (the ones `vesflow boundary` uses), prints the wall
 * time of vf_bd_run split into seed search (vf_bd_set: all-fixed-points
 * finder on the seed lines), continuation (vf_bd_iterate) and
 * classification (vf_bd_finish), the number of curves, curve points and
 * special points.  The shape table is built once per V*, outside the timing
 * (it is shared by every command).  Each time is the minimum of
 * BENCH_REPEATS runs.  Usage: bench_boundary [--quick] (one repeat). */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "vesflow/boundary.h"
#include "vesflow/model.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#define BENCH_REPEATS 5

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
  double seed, trace, finish, total;
  size_t curves, points, special;
  int status;
} bench_result;

static bench_result run_once(const vf_shape_table *table, const vf_params *p,
                             vf_bd_plane plane) {
  bench_result r;
  memset(&r, 0, sizeof r);
  vf_bd_params bp;
  vf_bd_params_plane_default(&bp, plane); /* as the command */
  int st;
  vf_bd_workspace *w = vf_bd_alloc(table, p, plane, &bp, &st, NULL, 0);
  if (!w) {
    r.status = st;
    return r;
  }
  double t0 = now();
  st = vf_bd_set(w);
  double t1 = now();
  while (st == VF_SUCCESS && vf_bd_test(w) == VF_CONTINUE) st = vf_bd_iterate(w);
  double t2 = now();
  if (st == VF_SUCCESS) st = vf_bd_finish(w);
  double t3 = now();
  r.seed = t1 - t0;
  r.trace = t2 - t1;
  r.finish = t3 - t2;
  r.total = t3 - t0;
  r.status = st;
  r.curves = vf_bd_ncurves(w);
  for (size_t c = 0; c < r.curves; c++)
    r.points += vf_bd_get_curve(w, c)->npoints;
  r.special = vf_bd_nspecial(w);
  vf_bd_free(w);
  return r;
}

int main(int argc, char **argv) {
  int repeats =
      (argc > 1 && strcmp(argv[1], "--quick") == 0) ? 1 : BENCH_REPEATS;
  const double vstars[] = {0.78, 0.85, 0.9, 0.95};
  printf("# bench_boundary: vf_bd_run, default parameters, min of %d runs, "
         "one thread\n",
         repeats);
  printf("# vstar\tplane\tstatus\tcurves\tpoints\tspecial\tseed_s\ttrace_s\t"
         "finish_s\ttotal_s\n");
  for (size_t k = 0; k < sizeof vstars / sizeof vstars[0]; k++) {
    int st;
    vf_shape_table *table = vf_shape_table_alloc(vstars[k], NULL, &st);
    if (!table) {
      printf("%g\ttable failed: %s\n", vstars[k], vf_strerror(st));
      continue;
    }
    for (int plane = 0; plane < 2; plane++) {
      vf_params p;
      vf_params_default(&p);
      p.vstar = vstars[k];
      p.eta_in = 1.0;
      p.eta_mb = 0.0;
      bench_result best;
      memset(&best, 0, sizeof best);
      best.total = 1e300;
      for (int rep = 0; rep < repeats; rep++) {
        bench_result r = run_once(table, &p, (vf_bd_plane)plane);
        if (r.total < best.total) best = r;
      }
      printf("%g\t%s\t%d\t%zu\t%zu\t%zu\t%.4f\t%.4f\t%.4f\t%.4f\n", vstars[k],
             plane == 0 ? "eta-in:shear" : "eta-mb:shear", best.status,
             best.curves, best.points, best.special, best.seed, best.trace,
             best.finish, best.total);
    }
    vf_shape_table_free(table);
  }
  return 0;
}
