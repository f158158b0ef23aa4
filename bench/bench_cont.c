/* bench_cont.c -- speed of the cont_ engine (engine API only).
 *
 * Prints continuation points per second on the ab problem (docs/benchmarks.md),
 * B = 17, Da in [0.01, 0.6]: the full branch (two folds, two Hopf points,
 * located and polished, eigenvalues at every point), repeated for at least
 * one second; with analytic and with finite-difference Jacobian, and with
 * detection off (bare tracer + stability).  Then the sparse path: Bratu
 * with N = 2000 (tridiagonal, UMFPACK), from lambda = 0.5 through the fold,
 * with and without ARPACK stability at every point, each first with UMFPACK
 * for every factorisation (the in-run baseline) and then with the default
 * band LU + block elimination of the bordered systems (cont_sparse.h), with
 * the speed-up and the difference of the located fold parameter.
 *
 * Usage: bench_cont [min_seconds]   (default 1.0) */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>
#include <time.h>

#include "cont/cont_equilibrium.h"
#include "cont/cont_status.h"
#include "../tests/cont/ab_problem.h"


typedef struct {
  int N;
} bratu;
static int br_f(const double *u, const double *p, double *f, void *v) {
  int N = ((const bratu *)v)->N;
  double ih2 = (N + 1.0) * (N + 1.0);
  for (int i = 0; i < N; i++) {
    double ul = i > 0 ? u[i - 1] : 0.0, ur = i < N - 1 ? u[i + 1] : 0.0;
    f[i] = (ul - 2 * u[i] + ur) * ih2 + p[0] * exp(u[i]);
  }
  return 0;
}
static int br_fp(const double *u, const double *p, int k, double *fp, void *v) {
  (void)k; (void)p;
  for (int i = 0; i < ((const bratu *)v)->N; i++) fp[i] = exp(u[i]);
  return 0;
}
static int br_jac(const double *u, const double *p, cont_csc *J, void *v) {
  int N = ((const bratu *)v)->N, k = 0;
  double ih2 = (N + 1.0) * (N + 1.0);
  for (int j = 0; j < N; j++) {
    J->colptr[j] = k;
    if (j > 0) { J->rowind[k] = j - 1; J->val[k++] = ih2; }
    J->rowind[k] = j; J->val[k++] = -2 * ih2 + p[0] * exp(u[j]);
    if (j < N - 1) { J->rowind[k] = j + 1; J->val[k++] = ih2; }
  }
  J->colptr[N] = k;
  return 0;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void bench_branch(const char *what, int analytic, int detect,
                         double min_sec) {
  cont_problem P = {2, 3, ab_f, analytic ? ab_jac : NULL, NULL, NULL, 0, NULL,
                    NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.curve.hmax = 0.05;
  par.detect_fold = par.detect_bp = par.detect_hopf = detect;
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  cont_eq_set_pbox(b, 0.01, 0.6);
  double u1 = 0.0523, u2 = 17 * u1 / 4, x0[2] = {u1, u2},
         p0[3] = {u1 * exp(-u2) / (1 - u1), 17, 3};
  long points = 0, runs = 0;
  int nsp = 0, st = 0;
  double t0 = now(), t = 0;
  do {
    st = cont_eq_run(b, x0, p0, 1.0);
    if (st) break;
    points += cont_eq_nrows(b);
    nsp = cont_eq_nspecial(b);
    runs++;
    t = now() - t0;
  } while (t < min_sec);
  if (st)
    printf("%-44s FAILED: %s\n", what, cont_strerror(st));
  else
    printf("%-44s %9.0f points/s  (%ld runs, %ld points, %d special points"
           " per run, %.3f ms per run)\n",
           what, points / t, runs, points, nsp, 1e3 * t / runs);
  cont_eq_free(b);
  cont_eval_free(E);
}

/* Bratu N, from lambda = 0.5 through the fold; band = 1: the default sparse
 * LU (band LU + block elimination for the bordered tridiagonal systems),
 * band = 0: UMFPACK for every factorisation (the path before the band LU:
 * the in-run baseline).  Returns points per second (0 on failure) and the
 * fold's lambda in *lam_fold. */
static double bench_bratu(int N, int stability, int band, double min_sec,
                          double *lam_fold) {
  bratu B = {N};
  cont_problem P = {N, 1, br_f, NULL, br_fp, br_jac, 3 * N - 2, NULL, NULL, &B, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  double ih2 = (N + 1.0) * (N + 1.0);
  par.curve.h0 = 0.5;
  par.curve.hmax = 0.05 * sqrt((double)N);
  par.curve.max_points = 60;
  par.curve.tol_res = par.newton.tol_res = par.codim1.polish_tol_res =
      1e-13 * ih2;
  par.stability = stability;
  if (!band)
    par.curve.sparse_band_max = par.codim1.sparse_band_max =
        par.newton.sparse_band_max = par.eig.sparse_band_max = 0;
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  cont_eq_set_pbox(b, 0.0, 4.0);
  double *u0 = calloc(N, sizeof(double)), p0[1] = {0.5};
  long points = 0, runs = 0;
  int st = 0, nsp = 0;
  double t0 = now(), t = 0;
  do {
    st = cont_eq_run(b, u0, p0, 1.0);
    if (st) break;
    points += cont_eq_nrows(b);
    nsp = cont_eq_nspecial(b);
    runs++;
    t = now() - t0;
  } while (t < min_sec);
  char what[96];
  snprintf(what, sizeof what, "Bratu N=%d sparse, %s, %s", N,
           stability ? "ARPACK stab." : "no stability",
           band ? "band LU" : "UMFPACK only");
  *lam_fold = NAN;
  for (int k = 0; k < cont_eq_nspecial(b); k++) {
    cont_eq_special sp;
    cont_eq_get_special(b, k, &sp);
    if (sp.type == CONT_SP_FOLD && sp.status == CONT_SUCCESS) *lam_fold = sp.p[0];
  }
  double rate = 0.0;
  if (st || runs == 0) {
    printf("%-44s FAILED: %s\n", what, cont_strerror(st));
  } else {
    rate = points / t;
    printf("%-44s %9.0f points/s  (%ld runs of %ld points, %d special "
           "points, %.1f ms per run, fold lambda %.15g)\n", what, rate, runs,
           points / runs, nsp, 1e3 * t / runs, *lam_fold);
  }
  free(u0);
  cont_eq_free(b);
  cont_eval_free(E);
  return rate;
}

/* before/after in one run: UMFPACK-only baseline, then the band LU */
static void bench_bratu_pair(int N, int stability, double min_sec) {
  double lf0, lf1;
  double r0 = bench_bratu(N, stability, 0, min_sec, &lf0);
  double r1 = bench_bratu(N, stability, 1, min_sec, &lf1);
  if (r0 > 0 && r1 > 0)
    printf("%-44s %9.1f x  (fold lambda differs by %.2g)\n",
           "  speed-up band LU / UMFPACK only", r1 / r0, fabs(lf1 - lf0));
}

int main(int argc, char **argv) {
  /* argument: minimum seconds per measurement (default 1); --quick = 0.1 */
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  double min_sec = quick ? 0.1 : argc > 1 ? atof(argv[1]) : 1.0;
  if (!(min_sec > 0) || min_sec > 600) {
    fprintf(stderr, "usage: bench_cont [min_seconds in (0, 600]]\n");
    return 2;
  }
  printf("# bench_cont: ab problem, B = 17, Da in [0.01, 0.6], tolerances "
         "1e-10 (defaults)\n");
  bench_branch("ab one-parameter, exact J, LP/BP/HB on", 1, 1, min_sec);
  bench_branch("ab one-parameter, FD J, LP/BP/HB on", 0, 1, min_sec);
  bench_branch("ab one-parameter, exact J, detection off", 1, 0, min_sec);
  bench_bratu_pair(2000, 0, min_sec);
  bench_bratu_pair(2000, 1, min_sec);
  /* ---- two-parameter timings (fold and Hopf curves in (Da, B)): c3 ------ */
  /* (c3 adds them here, or in bench/bench_cont2.c) */
  return 0;
}
