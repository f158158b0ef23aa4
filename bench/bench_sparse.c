/* bench_sparse.c -- timings of the sparse path of the cont_ engine on the
 * finite-difference Bratu Jacobian J = D2/h^2 + lambda diag(e^u),
 * u = 1.37 x (1 - x), lambda = 2.385 (docs/benchmarks.md, Bratu):
 *   - UMFPACK factor + one solve (pattern analysed once, then refactored),
 *   - factor + solve of the bordered matrix [J b; c^T d] (k = 1),
 *     both with the default LU (band path for these patterns) and with
 *     UMFPACK only (band_max = 0) in the same run,
 *   - ARPACK shift-invert, 6 eigenvalues nearest sigma = 0,
 * for N = 500, 2000, 8000, and dense LAPACK dgeev at N = 500 as the in-run
 * baseline.  Also prints the largest relative difference between the ARPACK
 * and dgeev eigenvalues at N = 500 so a fast but wrong run is visible.
 * A second table does the same for the 2-D Bratu problem (5-point Laplacian
 * on an m x m grid, u = 0, lambda = 2.385), where the LU has fill-in, and
 * prints the largest relative error of the 6 eigenvalues against the closed
 * form lambda - 4/h^2 (sin^2(k pi h/2) + sin^2(l pi h/2)).
 * Usage: bench_sparse [min_seconds_per_measurement]  (default 0.2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <lapacke.h>

#include "cont/cont_sparse.h"
#include "cont/cont_status.h"

#define NEV 6

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static cont_csc *bratu_jacobian(int N) {
  double inv_h2 = (double)(N + 1) * (N + 1), lambda = 2.385;
  int *r = malloc(3 * N * sizeof *r), *c = malloc(3 * N * sizeof *c);
  double *v = malloc(3 * N * sizeof *v);
  int t = 0;
  for (int i = 0; i < N; i++) {
    double x = (i + 1.0) / (N + 1.0), u = 1.37 * x * (1.0 - x);
    r[t] = i; c[t] = i; v[t++] = -2.0 * inv_h2 + lambda * exp(u);
    if (i > 0) { r[t] = i; c[t] = i - 1; v[t++] = inv_h2; }
    if (i + 1 < N) { r[t] = i; c[t] = i + 1; v[t++] = inv_h2; }
  }
  cont_csc *J = cont_csc_from_triplets(N, t, r, c, v);
  free(r); free(c); free(v);
  return J;
}

/* 2-D: J = L_5pt / h^2 + lambda I on m x m interior points, h = 1/(m+1). */
static cont_csc *bratu2d_jacobian(int m, double lambda) {
  int N = m * m, t = 0;
  double inv_h2 = (double)(m + 1) * (m + 1);
  int *r = malloc(5 * N * sizeof *r), *c = malloc(5 * N * sizeof *c);
  double *v = malloc(5 * N * sizeof *v);
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) {
      int k = i + m * j;
      r[t] = k; c[t] = k; v[t++] = -4.0 * inv_h2 + lambda;
      if (i > 0) { r[t] = k; c[t] = k - 1; v[t++] = inv_h2; }
      if (i + 1 < m) { r[t] = k; c[t] = k + 1; v[t++] = inv_h2; }
      if (j > 0) { r[t] = k; c[t] = k - m; v[t++] = inv_h2; }
      if (j + 1 < m) { r[t] = k; c[t] = k + m; v[t++] = inv_h2; }
    }
  cont_csc *J = cont_csc_from_triplets(N, t, r, c, v);
  free(r); free(c); free(v);
  return J;
}

/* The NEV exact eigenvalues of bratu2d_jacobian nearest 0 (all negative
 * here, so nearest 0 = largest): sorted by modulus. */
static void bratu2d_exact(int m, double lambda, double *out) {
  double inv_h2 = (double)(m + 1) * (m + 1), h = 1.0 / (m + 1);
  const double pi = 3.14159265358979323846;
  for (int q = 0; q < NEV; q++) out[q] = -INFINITY;
  for (int k = 1; k <= 4; k++)
    for (int l = 1; l <= 4; l++) {
      double sk = sin(k * pi * h / 2), sl = sin(l * pi * h / 2);
      double ev = lambda - 4.0 * inv_h2 * (sk * sk + sl * sl);
      for (int q = 0; q < NEV; q++) /* insert into the sorted list */
        if (fabs(ev) < fabs(out[q])) {
          for (int z = NEV - 1; z > q; z--) out[z] = out[z - 1];
          out[q] = ev;
          break;
        }
    }
}

/* Seconds per call of factor + solve, repeated for at least min_s. */
static double time_lu(cont_splu *lu, const cont_csc *A, const double *b, double *x, double min_s, int *status) {
  int reps = 0;
  double t0 = now(), t;
  *status = 0;
  do {
    *status |= cont_splu_factor(lu, A);
    *status |= cont_splu_solve(lu, 0, b, x);
    reps++;
  } while ((t = now() - t0) < min_s);
  return t / reps;
}

static double time_eigs(cont_eigs *w, const cont_csc *A, double *re, double *im, double min_s, int *status) {
  int reps = 0;
  double t0 = now(), t;
  *status = 0;
  do {
    *status |= cont_eigs_shift_invert(w, A, 0.0, re, im, NULL);
    reps++;
  } while ((t = now() - t0) < min_s);
  return t / reps;
}

/* Dense dgeev at N = 500 (all eigenvalues); returns seconds per call and
 * the NEV eigenvalues nearest 0 (all real: J is symmetric). */
static double time_dgeev(const cont_csc *A, double *nearest_re, double min_s, int *status) {
  int n = A->n, reps = 0;
  double *d = malloc((size_t)n * n * sizeof *d), *wr = malloc(n * sizeof *wr), *wi = malloc(n * sizeof *wi);
  double t0 = now(), t;
  *status = 0;
  do {
    cont_csc_to_dense(A, d);
    *status |= LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n, d, n, wr, wi, NULL, 1, NULL, 1);
    reps++;
  } while ((t = now() - t0) < min_s);
  for (int k = 0; k < NEV; k++) { /* selection of the nearest to sigma = 0 */
    int best = 0;
    for (int j = 1; j < n; j++)
      if (hypot(wr[j], wi[j]) < hypot(wr[best], wi[best])) best = j;
    nearest_re[k] = wr[best];
    wr[best] = INFINITY;
  }
  free(d); free(wr); free(wi);
  return t / reps;
}

int main(int argc, char **argv) {
  double min_s = argc > 1 ? atof(argv[1]) : 0.2;
  if (!(min_s > 0.0)) min_s = 0.2;
  const int sizes[] = {500, 2000, 8000};
  double eigs500 = 0.0, dense_near[NEV], arpack500[NEV];

  printf("# bench_sparse: Bratu Jacobian, lambda = 2.385, u = 1.37 x(1-x); nev = %d, sigma = 0\n", NEV);
  printf("# LU columns: default cont_splu (band LU / block elimination for these banded\n"
         "# patterns) and, in the same run, UMFPACK only (band_max = 0: the earlier path)\n");
  printf("# %6s %14s %18s %14s %18s %12s %14s\n", "N", "LU+solve_ms", "bordered_LU_ms",
         "umf_LU_ms", "umf_bordered_ms", "eigs_ms", "lambda_1");
  for (int s = 0; s < 3; s++) {
    int N = sizes[s], st_lu = 0, st_b = 0, st_e = CONT_ENOMEM;
    cont_csc *J = bratu_jacobian(N);
    double *b = malloc((N + 1) * sizeof *b), *x = malloc((N + 1) * sizeof *x);
    double *B = malloc(N * sizeof *B), *C = malloc(N * sizeof *C), D = 0.0;
    for (int i = 0; i < N; i++) {
      b[i] = sin(0.37 * i);
      B[i] = cos(0.011 * i);
      C[i] = 1.0 / N;
    }
    b[N] = 0.5;
    cont_splu *lu = cont_splu_alloc();
    cont_csc *M = NULL;
    double t_lu = time_lu(lu, J, b, x, min_s, &st_lu);
    st_b = cont_csc_border(J, 1, B, C, &D, &M);
    double t_b = st_b ? NAN : time_lu(lu, M, b, x, min_s, &st_b);
    cont_splu_params up;
    cont_splu_params_default(&up);
    up.band_max = 0;
    cont_splu *lu0 = cont_splu_alloc_params(&up);
    int st_u = 0, st_ub = 0;
    double t_u = time_lu(lu0, J, b, x, min_s, &st_u);
    double t_ub = st_b ? NAN : time_lu(lu0, M, b, x, min_s, &st_ub);
    cont_splu_free(lu0);
    cont_eigs *w = cont_eigs_alloc(N, NEV, NULL);
    double re[NEV], im[NEV];
    double t_e = w ? time_eigs(w, J, re, im, min_s, &st_e) : NAN;
    if (N == 500) {
      eigs500 = t_e;
      for (int k = 0; k < NEV; k++) arpack500[k] = re[k];
    }
    printf("  %6d %14.4f %18.4f %14.4f %18.4f %12.4f %14.8f%s\n", N, 1e3 * t_lu, 1e3 * t_b,
           1e3 * t_u, 1e3 * t_ub, 1e3 * t_e, re[0],
           (st_lu || st_b || st_e || st_u || st_ub) ? "   (a call FAILED)" : "");
    cont_eigs_free(w);
    cont_splu_free(lu);
    cont_csc_free(M);
    cont_csc_free(J);
    free(b); free(x); free(B); free(C);
  }

  printf("# 2-D Bratu, 5-point, u = 0, lambda = 2.385 (LU with fill-in)\n");
  printf("# %6s %6s %14s %12s %14s %16s\n", "m", "N", "LU+solve_ms", "eigs_ms", "lambda_1", "max_rel_err_6");
  const int grids[] = {30, 60, 90};
  for (int g = 0; g < 3; g++) {
    int m = grids[g], N = m * m, st_lu = 0, st_e = CONT_ENOMEM;
    cont_csc *J = bratu2d_jacobian(m, 2.385);
    double *b = malloc(N * sizeof *b), *x = malloc(N * sizeof *x), re[NEV], im[NEV], ex[NEV];
    for (int i = 0; i < N; i++) b[i] = sin(0.37 * i);
    cont_splu *lu = cont_splu_alloc();
    double t_lu = time_lu(lu, J, b, x, min_s, &st_lu);
    cont_eigs *w = cont_eigs_alloc(N, NEV, NULL);
    double t_e = w ? time_eigs(w, J, re, im, min_s, &st_e) : NAN;
    bratu2d_exact(m, 2.385, ex);
    double err = 0.0;
    for (int k = 0; k < NEV; k++) err = fmax(err, fabs(re[k] - ex[k]) / fabs(ex[k]));
    printf("  %6d %6d %14.4f %12.4f %14.8f %16.3g%s\n", m, N, 1e3 * t_lu, 1e3 * t_e, re[0], err,
           (st_lu || st_e) ? "   (a call FAILED)" : "");
    cont_eigs_free(w);
    cont_splu_free(lu);
    cont_csc_free(J);
    free(b); free(x);
  }

  int st_d;
  cont_csc *J500 = bratu_jacobian(500);
  double t_d = time_dgeev(J500, dense_near, min_s, &st_d);
  double worst = 0.0;
  for (int k = 0; k < NEV; k++) /* both lists sorted by |lambda| */
    worst = fmax(worst, fabs(arpack500[k] - dense_near[k]) / fabs(dense_near[k]));
  printf("# dense dgeev N=500 (all eigenvalues): %.4f ms%s\n", 1e3 * t_d, st_d ? " (FAILED)" : "");
  printf("# ratio dgeev(500) / ARPACK eigs(500): %.1f\n", t_d / eigs500);
  printf("# max relative difference ARPACK vs dgeev, 6 nearest 0 at N=500: %.3g\n", worst);
  cont_csc_free(J500);
  return 0;
}
