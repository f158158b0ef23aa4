/* bench/bench_cycles.c -- cycle continuation (vesflow/cycles.h) against
 * finding the same periods by direct integration and classification
 * (classify.h), in one run on the same parameters:
 *   swinging  V* 0.78, shear 10, eta_in* from the Hopf point to the
 *             tumbling-to-swinging connection;
 *   tumbling  V* 0.78, eta_in* 6, shear 0.1 .. 10.
 * Continuation: cycles per CPU second over the whole branch (Hopf search
 * or start integration included, and without it), median of R runs.  Integration: every
 * k-th row's parameter classified from the rest shape (vf_classify,
 * defaults), periods compared with the branch's.  Charts: the branch in
 * the regular chart (the default, ntst 120) against the s chart (ntst 60,
 * as it ran before the regular chart), both to the same end (alpha_end
 * 1e-4, the s chart's smallest), cycles per CPU second and the CPU time of
 * the whole branch.  Usage: bench_cycles [repeats (3)] [k (10)]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_timing.h"
#include "vesflow/classify.h"
#include "vesflow/cycles.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

typedef struct {
  const char *name;
  double vstar, eta_in, shear;
  int vary;
  double from, to;
  int kind;
} bench_case;

static vf_params case_params(const bench_case *c) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = c->vstar, p.eta_in = c->eta_in, p.eta_mb = 0.0, p.shear = c->shear;
  return p;
}

/* Process CPU time in seconds: the machine is shared, so the ratios are
 * taken on CPU time (wall time is printed beside it). */
static double cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One continuation run (CPU seconds; *t_start the part spent in
 * vf_cycles_set: Hopf search or start integration); *w left allocated. */
static double time_branch(const vf_shape_table *t, const bench_case *c, int chart,
                          vf_cycles **w, double *t_start) {
  vf_params p = case_params(c);
  vf_cycles_params cp;
  vf_cycles_params_default(&cp);
  cp.chart = chart;
  if (chart == VF_CYC_CHART_S) cp.po.ntst = 60;
  int st;
  char msg[256];
  double t0 = cpu_now();
  *w = vf_cycles_alloc(t, &p, c->vary, c->from, c->to, c->kind, &cp, &st, msg, sizeof msg);
  if (*w) st = vf_cycles_set(*w);
  *t_start = cpu_now() - t0;
  while (*w && st == VF_SUCCESS && (st = vf_cycles_test(*w)) == VF_CONTINUE)
    st = vf_cycles_iterate(*w);
  double dt = cpu_now() - t0;
  if (!*w || st != VF_SUCCESS) {
    fprintf(stderr, "%s: %s %s\n", c->name, vf_strerror(st), *w ? vf_cycles_message(*w) : msg);
    return NAN;
  }
  return dt;
}

/* Classify at every k-th row's parameter; returns the wall time, the
 * number of classifications and the largest relative period difference. */
static double time_integration(const vf_shape_table *t, const bench_case *c,
                               const vf_cycles *w, int k, int *n, double *dmax) {
  vf_params p = case_params(c);
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, &st);
  *n = 0, *dmax = 0;
  double t0 = cpu_now();
  for (size_t i = 0; i < vf_cycles_nrows(w); i += (size_t)k) {
    const vf_cycles_row *r = vf_cycles_get_row(w, i);
    vf_model_set_param(m, c->vary, r->param);
    double a0, th0;
    vf_attractor a;
    vf_coexist_initial(m, 0, &a0, &th0);
    if (vf_classify(cw, a0, th0, &a) == VF_SUCCESS && a.period > 0)
      *dmax = fmax(*dmax, fabs(a.period / r->period - 1));
    (*n)++;
  }
  double dt = cpu_now() - t0;
  vf_classify_free(cw);
  vf_model_free(m);
  return dt;
}

/* The same branch in the s chart; the regular chart's rows and CPU time
 * (median) given. */
static void compare_charts(const vf_shape_table *t, const bench_case *c, int repeats,
                           size_t nrows, double tc) {
  double times[BENCH_MAX_REPEATS], starts[BENCH_MAX_REPEATS];
  vf_cycles *w = NULL;
  for (int r = 0; r < repeats; r++) {
    vf_cycles_free(w);
    times[r] = time_branch(t, c, VF_CYC_CHART_S, &w, &starts[r]);
    if (!isfinite(times[r])) break;
  }
  double ts_chart = bench_median(times, repeats);
  size_t ns = vf_cycles_nrows(w);
  printf("%s: s chart %zu cycles in %.3f s CPU: %.0f cycles per CPU s; regular chart %zu "
         "in %.3f s: %.0f per CPU s; ratio regular : s per cycle %.2fx, per branch %.2fx\n",
         c->name, ns, ts_chart, ns / ts_chart, nrows, tc, nrows / tc,
         (nrows / tc) / (ns / ts_chart), ts_chart / tc);
  vf_cycles_free(w);
}

int main(int argc, char **argv) {
  int repeats = argc > 1 ? atoi(argv[1]) : 3, k = argc > 2 ? atoi(argv[2]) : 10;
  if (repeats < 1 || repeats > BENCH_MAX_REPEATS || k < 1) {
    fprintf(stderr, "usage: bench_cycles [repeats 1..%d] [k >= 1]\n", BENCH_MAX_REPEATS);
    return 2;
  }
  const bench_case cases[] = {
      {"swinging", 0.78, 1.0, 10.0, VF_PAR_ETA_IN, 3.0, 5.0, VF_CYC_SWINGING},
      {"tumbling", 0.78, 6.0, 1.0, VF_PAR_SHEAR, 0.1, 10.0, VF_CYC_TUMBLING}};
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  if (!t) return 1;
  for (size_t ic = 0; ic < sizeof cases / sizeof cases[0]; ic++) {
    const bench_case *c = &cases[ic];
    double times[BENCH_MAX_REPEATS], starts[BENCH_MAX_REPEATS];
    vf_cycles *w = NULL;
    double wall0 = bench_now();
    for (int r = 0; r < repeats; r++) {
      vf_cycles_free(w);
      times[r] = time_branch(t, c, VF_CYC_CHART_REGULAR, &w, &starts[r]);
      if (!isfinite(times[r])) { vf_cycles_free(w); vf_shape_table_free(t); return 1; }
    }
    double wall = (bench_now() - wall0) / repeats;
    double tc = bench_median(times, repeats), ts = bench_median(starts, repeats);
    size_t nrows = vf_cycles_nrows(w);
    int n;
    double dmax;
    double wall1 = bench_now();
    double ti = time_integration(t, c, w, k, &n, &dmax);
    wall1 = bench_now() - wall1;
    printf("%s: continuation %zu cycles in %.3f s CPU (median of %d; start %.3f s; wall "
           "%.3f s): %.0f cycles per CPU s\n", c->name, nrows, tc, repeats, ts, wall,
           nrows / tc);
    printf("%s: integration + classification of %d of them in %.3f s CPU (wall %.3f s): "
           "%.1f cycles per CPU s; period max rel. difference %.2e\n", c->name, n, ti, wall1,
           n / ti, dmax);
    printf("%s: ratio continuation : integration, per cycle: %.1fx (branch without its "
           "start: %.1fx)\n", c->name, (nrows / tc) / (n / ti),
           (nrows / (tc - ts)) / (n / ti));
    compare_charts(t, c, repeats, nrows, tc);
    vf_cycles_free(w);
  }
  vf_shape_table_free(t);
  return 0;
}
