/* bench_fixed_points.c -- speed of the all-roots fixed-point finder
 * (vf_fp_find) and of one-parameter continuation of the model (vf_problem +
 * cont_eq).  Prints figures; asserts nothing (correctness is in
 * tests/vf/test_fixed_points.c and test_continue.c).
 *
 *   finder:  calls per second over a sweep of 1000 parameter sets (V* 0.78,
 *            eta_in in [0, 8], shear in [0.1, 100] log), median of 5 repeats,
 *            with the mean Chebyshev degree, and as a baseline the cost of
 *            one evaluation of the scalar equation h(s) (a call samples h
 *            at ~100 Chebyshev nodes);
 *   continue: every branch from the fixed points at shear 0.1 to 100 (log),
 *            V* 0.78, eta_in 2.385: accepted points, special points, wall
 *            time, points per second (median of 5). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_timing.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_status.h"
#include "vesflow/fixed_points.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

static double median5(double *t) { return bench_median(t, 5); }

int main(void) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  vf_model *m = vf_model_alloc(tab, &p, &st);
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  const int nsets = 1000;
  double t[5], degsum = 0, found = 0, sink = 0;
  for (int r = 0; r < 5; r++) {
    double t0 = bench_now();
    for (int i = 0; i < nsets; i++) {
      size_t n;
      vf_model_set_param(m, VF_PAR_ETA_IN, 8.0 * (i % 40) / 39.0);
      vf_model_set_param(m, VF_PAR_SHEAR, 0.1 * pow(1000.0, (i / 40) / 24.0));
      vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
      if (r == 0) {
        degsum += (double)vf_fp_last_degree(w);
        found += (double)n;
      }
    }
    t[r] = bench_now() - t0;
  }
  double tf = median5(t);
  /* baseline: one evaluation of h(s) */
  for (int r = 0; r < 5; r++) {
    double t0 = bench_now();
    for (int i = 0; i < nsets; i++)
      for (int j = 0; j < 100; j++) {
        double h;
        vf_fp_scalar(m, 0.7 * (j + 0.5) / 100.0, &h);
        sink += h;
      }
    t[r] = bench_now() - t0;
  }
  double tb = median5(t);
  printf("fixed points: %d parameter sets in %.4f s = %.0f calls/s (%.1f us/call), "
         "mean series degree %.1f, mean %.2f points\n",
         nsets, tf, nsets / tf, 1e6 * tf / nsets, degsum / nsets, found / nsets);
  printf("baseline: one evaluation of h(s): %.0f ns (100 of them = %.0f%% of a call)%s\n",
         1e9 * tb / (100.0 * nsets), 100.0 * tb / tf, sink == 12345.678 ? " " : "");

  p.eta_in = 2.385;
  p.shear = 0.1;
  vf_problem *pr = vf_problem_alloc(tab, &p, NULL, &st);
  vf_problem_set_log(pr, VF_PAR_SHEAR, 1);
  cont_eval *E = cont_eval_alloc(vf_problem_cont(pr), NULL);
  cont_eq *b = cont_eq_alloc(E, VF_PAR_SHEAR, NULL);
  cont_eq_set_pbox(b, log(0.1), log(100.0));
  int points = 0, special = 0;
  for (int r = 0; r < 5; r++) {
    double t0 = bench_now();
    double p0[VF_PROBLEM_NP];
    const vf_model *pm;
    size_t n;
    vf_problem_param_vector(pr, p0);
    vf_problem_model_at(pr, p0, &pm);
    vf_fp_find(w, pm, fp, VF_FP_MAX_POINTS, &n);
    points = special = 0;
    for (size_t i = 0; i < n; i++) {
      double x0[2] = {fp[i].s, fp[i].theta}, d[3] = {0, 0, 1};
      st = cont_eq_set_along(b, x0, p0, d, 0.0);
      while (st == CONT_SUCCESS && cont_eq_test(b) == CONT_CONTINUE) st = cont_eq_iterate(b);
      points += cont_eq_nrows(b);
      special += cont_eq_nspecial(b);
    }
    t[r] = bench_now() - t0;
  }
  double tc = median5(t);
  printf("continue: shear 0.1 -> 100 (log), V* 0.78, eta_in 2.385: %d rows (%d special) "
         "in %.4f s = %.0f rows/s\n", points, special, tc, points / tc);
  cont_eq_free(b);
  cont_eval_free(E);
  vf_problem_free(pr);
  vf_fp_free(w);
  vf_model_free(m);
  vf_shape_table_free(tab);
  return 0;
}
