/* test_eigs.c -- ARPACK shift-invert eigenvalues of cont/cont_sparse.h:
 * closed forms (discrete Laplacian, block upper-triangular matrices with
 * known complex pairs), agreement with dense LAPACK dgeev, determinism,
 * non-convergence reporting and bad input. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "check.h"
#include "cont/cont_sparse.h"
#include "cont/cont_status.h"

#define MAXEV 16
static const double PI = 3.14159265358979323846;

/* ---- test matrices ------------------------------------------------------ */

/* Finite-difference Bratu Jacobian on N interior points, h = 1/(N+1):
 * J = D2/h^2 + lambda diag(e^{u_i}), u_i = amp x_i (1 - x_i)
 * (docs/benchmarks.md, Bratu: second-order differences of u'' + lambda e^u). */
static cont_csc *bratu_jacobian(int N, double lambda, double amp) {
  double inv_h2 = (double)(N + 1) * (N + 1); /* exact for N < 2^26 */
  int *r = malloc(3 * N * sizeof *r), *c = malloc(3 * N * sizeof *c);
  double *v = malloc(3 * N * sizeof *v);
  int t = 0;
  for (int i = 0; i < N; i++) {
    double x = (i + 1.0) / (N + 1.0), u = amp * x * (1.0 - x);
    r[t] = i; c[t] = i; v[t++] = -2.0 * inv_h2 + lambda * exp(u);
    if (i > 0) { r[t] = i; c[t] = i - 1; v[t++] = inv_h2; }
    if (i + 1 < N) { r[t] = i; c[t] = i + 1; v[t++] = inv_h2; }
  }
  cont_csc *J = cont_csc_from_triplets(N, t, r, c, v);
  free(r); free(c); free(v);
  return J;
}

/* Block upper-triangular matrix, then permuted (P M P^T), with exactly known
 * eigenvalues: every 5th block is 1 x 1 (real eigenvalue), the others are
 * [a  b; -c  a] with b c > 0 (eigenvalues a +- i sqrt(b c)).  Blocks with
 * a = 0 leave their diagonal unstored (exercises the shifted-copy assembly).
 * Each block column is coupled to one earlier block (upper triangular in
 * block order, so the spectrum is that of the diagonal blocks).  Writes the
 * exact eigenvalues to ere/eim (N each).  N must be coprime to 137. */
static cont_csc *block_matrix(int N, double *ere, double *eim) {
  int cap = 8 * N, t = 0, nb = 0;
  int *r = malloc(cap * sizeof *r), *c = malloc(cap * sizeof *c);
  double *v = malloc(cap * sizeof *v);
  int *start = malloc((N + 1) * sizeof *start);
  int i = 0, e = 0;
  while (i < N) {
    double g1 = fmod(0.6180339887 * nb + 0.137, 1.0);
    double g2 = fmod(0.7548776662 * nb + 0.291, 1.0);
    double g3 = fmod(0.5698402910 * nb + 0.443, 1.0);
    start[nb++] = i;
    if ((nb % 5 == 0 && i < N) || i == N - 1) {
      double a = -2.0 + 4.0 * fmod(0.4142135624 * nb + 0.05, 1.0);
      r[t] = i; c[t] = i; v[t++] = a;
      ere[e] = a; eim[e++] = 0.0;
      i += 1;
    } else {
      double a = (nb % 7 == 3) ? 0.0 : -2.0 + 4.0 * g1;
      double b = 0.03 + 0.4 * g2, cc = 0.02 + 0.3 * g3;
      if (a != 0.0) { r[t] = i; c[t] = i; v[t++] = a; r[t] = i + 1; c[t] = i + 1; v[t++] = a; }
      r[t] = i; c[t] = i + 1; v[t++] = b;
      r[t] = i + 1; c[t] = i; v[t++] = -cc;
      ere[e] = a; eim[e++] = sqrt(b * cc);
      ere[e] = a; eim[e++] = -sqrt(b * cc);
      i += 2;
    }
  }
  start[nb] = N;
  /* Coupling: column start[k] gets an entry in the first row of block k/2. */
  for (int k = 1; k < nb; k++) {
    int target = start[k / 2];
    if (k / 2 == k) continue;
    r[t] = target; c[t] = start[k]; v[t++] = 0.05 * (1.0 + fmod(0.37 * k, 1.0));
  }
  /* Permutation similarity p(i) = (137 i + 11) mod N. */
  for (int s = 0; s < t; s++) {
    r[s] = (int)((137L * r[s] + 11) % N);
    c[s] = (int)((137L * c[s] + 11) % N);
  }
  cont_csc *A = cont_csc_from_triplets(N, t, r, c, v);
  free(r); free(c); free(v); free(start);
  return A;
}

/* ---- reference orderings ------------------------------------------------- */

/* The nev values of (re, im)[0..m) nearest sigma, selection-sorted by
 * distance (ties: positive imaginary part first) -- written independently
 * of the library's sort. */
static void nearest(int m, const double *re, const double *im, double sigma, int nev,
                    double *out_re, double *out_im) {
  char *used = calloc(m, 1);
  for (int k = 0; k < nev; k++) {
    int best = -1;
    double bd = INFINITY;
    for (int j = 0; j < m; j++) {
      if (used[j]) continue;
      double d = hypot(re[j] - sigma, im[j]);
      if (d < bd || (d == bd && best >= 0 && im[j] > im[best])) { bd = d; best = j; }
    }
    used[best] = 1;
    out_re[k] = re[best];
    out_im[k] = im[best];
  }
  free(used);
}

/* All eigenvalues of a small CSC matrix by dense dgeev. */
static int dense_eigs(const cont_csc *A, double *wr, double *wi) {
  int n = A->n;
  double *d = malloc((size_t)n * n * sizeof *d);
  cont_csc_to_dense(A, d);
  int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n, d, n, wr, wi, NULL, 1, NULL, 1);
  free(d);
  return info;
}

/* Compare nev computed values with references: one line per value and
 * part, relative to |lambda|. */
static void compare(check_tally *T, const char *what, int nev, const double *re, const double *im,
                    const double *wre, const double *wim, double rtol) {
  for (int k = 0; k < nev; k++) {
    double scale = hypot(wre[k], wim[k]);
    check_close(T, re[k], wre[k], 0, rtol * scale, "%s: Re lambda_%d", what, k);
    check_close(T, im[k], wim[k], 0, rtol * scale, "%s: Im lambda_%d", what, k);
  }
}

/* ---- tests ---------------------------------------------------------------- */

/* Bratu at u = 0, lambda = 0: lambda_k = -4/h^2 sin^2(k pi h / 2). */
static void test_laplacian(check_tally *T, int N, double sigma, int nev, int refine) {
  cont_csc *J = bratu_jacobian(N, 0.0, 0.0);
  double *ere = malloc(N * sizeof *ere), *eim = calloc(N, sizeof *eim);
  double inv_h2 = (double)(N + 1) * (N + 1), h = 1.0 / (N + 1);
  for (int k = 1; k <= N; k++) {
    double s = sin(k * PI * h / 2.0);
    ere[k - 1] = -4.0 * inv_h2 * s * s;
  }
  double wre[MAXEV], wim[MAXEV], re[MAXEV], im[MAXEV];
  nearest(N, ere, eim, sigma, nev, wre, wim);
  cont_eigs_params p;
  cont_eigs_params_default(&p);
  p.refine_steps = refine;
  cont_eigs *w = cont_eigs_alloc(N, nev, &p);
  int nconv = -1;
  int st = w ? cont_eigs_shift_invert(w, J, sigma, re, im, &nconv) : -1;
  check_true(T, st == CONT_SUCCESS && nconv == nev, "Laplacian N=%d sigma=%g refine=%d: %d converged (status %d)",
             N, sigma, refine, nconv, st);
  char what[64];
  snprintf(what, sizeof what, "Laplacian N=%d sigma=%g refine=%d", N, sigma, refine);
  compare(T, what, nev, re, im, wre, wim, 1e-9);
  cont_eigs_free(w);
  cont_csc_free(J);
  free(ere); free(eim);
}

static void test_complex_pairs(check_tally *T, int N, double sigma, int nev) {
  double *ere = malloc(N * sizeof *ere), *eim = malloc(N * sizeof *eim);
  cont_csc *A = block_matrix(N, ere, eim);
  double wre[MAXEV], wim[MAXEV], re[MAXEV], im[MAXEV];
  nearest(N, ere, eim, sigma, nev, wre, wim);
  cont_eigs *w = cont_eigs_alloc(N, nev, NULL);
  int nconv = -1;
  int st = cont_eigs_shift_invert(w, A, sigma, re, im, &nconv);
  check_true(T, st == CONT_SUCCESS && nconv == nev, "blocks N=%d sigma=%g: %d converged (status %d)", N, sigma,
             nconv, st);
  int pairs = 0;
  for (int k = 0; k < nev; k++) pairs += wim[k] > 0;
  check_true(T, pairs >= 2, "blocks N=%d sigma=%g: reference has %d complex pairs among the nearest", N, sigma,
             pairs);
  char what[64];
  snprintf(what, sizeof what, "blocks N=%d sigma=%g vs exact", N, sigma);
  compare(T, what, nev, re, im, wre, wim, 1e-10);
  /* Conjugate pairs adjacent, upper member first, exactly conjugate. */
  int adjacent = 1;
  for (int k = 0; k < nev; k++)
    if (im[k] > 0 && k + 1 < nev) adjacent &= (re[k + 1] == re[k] && im[k + 1] == -im[k]);
  check_true(T, adjacent, "blocks N=%d sigma=%g: pairs adjacent, +Im first", N, sigma);

  if (N <= 400) { /* dense cross-check */
    double *wr = malloc(N * sizeof *wr), *wi = malloc(N * sizeof *wi);
    int info = dense_eigs(A, wr, wi);
    check_true(T, info == 0, "blocks N=%d: dgeev succeeds", N);
    nearest(N, wr, wi, sigma, nev, wre, wim);
    snprintf(what, sizeof what, "blocks N=%d sigma=%g vs dgeev", N, sigma);
    compare(T, what, nev, re, im, wre, wim, 1e-10);
    free(wr); free(wi);
  }
  cont_eigs_free(w);
  cont_csc_free(A);
  free(ere); free(eim);
}

/* Shift-invert Arnoldi (default parameters) at sigma against the nev
 * reference eigenvalues (wre, wim) nearest sigma, to rtol: "TAG: k
 * converged", then compare as "TAG vs REF". */
static void check_against(check_tally *T, const cont_csc *J, int N, double sigma, int nev,
                          const double *wre, const double *wim, double rtol,
                          const char *tag, const char *ref) {
  double re[MAXEV], im[MAXEV];
  cont_eigs *w = cont_eigs_alloc(N, nev, NULL);
  int nconv = -1;
  int st = cont_eigs_shift_invert(w, J, sigma, re, im, &nconv);
  check_true(T, st == CONT_SUCCESS && nconv == nev, "%s: %d converged", tag, nconv);
  char what[96];
  snprintf(what, sizeof what, "%s vs %s", tag, ref);
  compare(T, what, nev, re, im, wre, wim, rtol);
  cont_eigs_free(w);
}

/* Dense dgeev vs ARPACK on the Bratu Jacobian at a nontrivial state. */
static void test_bratu_vs_dense(check_tally *T, int N, double sigma, int nev) {
  cont_csc *J = bratu_jacobian(N, 2.385, 1.37);
  double *wr = malloc(N * sizeof *wr), *wi = malloc(N * sizeof *wi);
  double wre[MAXEV], wim[MAXEV];
  int info = dense_eigs(J, wr, wi);
  check_true(T, info == 0, "Bratu N=%d lambda=2.385: dgeev succeeds", N);
  nearest(N, wr, wi, sigma, nev, wre, wim);
  char tag[64];
  snprintf(tag, sizeof tag, "Bratu N=%d sigma=%g", N, sigma);
  check_against(T, J, N, sigma, nev, wre, wim, 1e-10, tag, "dgeev");
  cont_csc_free(J);
  free(wr); free(wi);
}

/* Large N: the Bratu Jacobian is symmetric tridiagonal, so LAPACK dstev
 * (implicit QL/QR on the tridiagonal, O(N^2), independent of ARPACK and
 * UMFPACK) gives all its eigenvalues even at N = 8000. */
static void test_bratu_vs_tridiagonal(check_tally *T, int N, double sigma, int nev) {
  cont_csc *J = bratu_jacobian(N, 2.385, 1.37);
  double *d = malloc(N * sizeof *d), *e = malloc(N * sizeof *e), *zero = calloc(N, sizeof *zero);
  for (int j = 0; j < N; j++)
    for (int p = J->colptr[j]; p < J->colptr[j + 1]; p++) {
      if (J->rowind[p] == j) d[j] = J->val[p];
      if (J->rowind[p] == j + 1) e[j] = J->val[p];
    }
  int info = LAPACKE_dstev(LAPACK_COL_MAJOR, 'N', N, d, e, NULL, 1);
  check_true(T, info == 0, "Bratu N=%d: dstev succeeds", N);
  double wre[MAXEV], wim[MAXEV];
  nearest(N, d, zero, sigma, nev, wre, wim);
  char tag[64];
  snprintf(tag, sizeof tag, "Bratu N=%d sigma=%g", N, sigma);
  check_against(T, J, N, sigma, nev, wre, wim, 1e-9, tag, "dstev");
  cont_csc_free(J);
  free(d); free(e); free(zero);
}

/* 2-D 5-point Laplacian on an m x m grid plus lambda I: eigenvalues
 * lambda - 4/h^2 (sin^2(k pi h/2) + sin^2(l pi h/2)), with the double
 * eigenvalues (k, l) = (1, 2), (2, 1) etc.: shift-invert Arnoldi must return
 * both copies. */
static void test_laplacian_2d(check_tally *T, int m, double lambda, double sigma, int nev) {
  int N = m * m, t = 0;
  double inv_h2 = (double)(m + 1) * (m + 1), h = 1.0 / (m + 1);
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
  double ere[64], eim[64] = {0}, wre[MAXEV], wim[MAXEV];
  int e = 0;
  for (int k = 1; k <= 8; k++)
    for (int l = 1; l <= 8; l++) {
      double sk = sin(k * PI * h / 2), sl = sin(l * PI * h / 2);
      ere[e++] = lambda - 4.0 * inv_h2 * (sk * sk + sl * sl);
    }
  nearest(64, ere, eim, sigma, nev, wre, wim);
  check_true(T, wre[1] == wre[2], "2-D m=%d: reference has a double eigenvalue (%.10g)", m, wre[1]);
  char tag[64];
  snprintf(tag, sizeof tag, "2-D Laplacian m=%d sigma=%g", m, sigma);
  check_against(T, J, N, sigma, nev, wre, wim, 1e-10, tag, "exact");
  cont_csc_free(J);
  free(r); free(c); free(v);
}

static void test_determinism(check_tally *T) {
  const int N = 500, nev = 6;
  double *ere = malloc(N * sizeof *ere), *eim = malloc(N * sizeof *eim);
  cont_csc *A = block_matrix(N - 1, ere, eim); /* 499 coprime to 137 */
  double re1[MAXEV], im1[MAXEV], re2[MAXEV], im2[MAXEV], re3[MAXEV], im3[MAXEV];
  cont_eigs_params p;
  cont_eigs_params_default(&p);
  p.seed = 2385;
  cont_eigs *w1 = cont_eigs_alloc(N - 1, nev, &p);
  cont_eigs *w2 = cont_eigs_alloc(N - 1, nev, &p);
  int s1 = cont_eigs_shift_invert(w1, A, -0.41, re1, im1, NULL);
  int s2 = cont_eigs_shift_invert(w2, A, -0.41, re2, im2, NULL);
  check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS, "determinism: both runs converge");
  check_true(T, memcmp(re1, re2, nev * sizeof *re1) == 0 && memcmp(im1, im2, nev * sizeof *im1) == 0,
             "same seed, fresh workspaces: bit-identical output");
  s2 = cont_eigs_shift_invert(w1, A, -0.41, re2, im2, NULL);
  check_true(T, s2 == CONT_SUCCESS && memcmp(re1, re2, nev * sizeof *re1) == 0 &&
                    memcmp(im1, im2, nev * sizeof *im1) == 0,
             "same seed, reused workspace: bit-identical output");
  p.seed = 77;
  cont_eigs *w3 = cont_eigs_alloc(N - 1, nev, &p);
  int s3 = cont_eigs_shift_invert(w3, A, -0.41, re3, im3, NULL);
  double diff = 0.0;
  for (int k = 0; k < nev; k++) diff = fmax(diff, hypot(re3[k] - re1[k], im3[k] - im1[k]));
  check_le(T, s3 == CONT_SUCCESS ? diff : 1.0, 1e-11, "other seed: same eigenvalues to rounding");
  cont_eigs_free(w1); cont_eigs_free(w2); cont_eigs_free(w3);
  cont_csc_free(A);
  free(ere); free(eim);
}

/* Too few restarts: CONT_EARPACK, the unconverged tail NaN, what converged
 * correct. */
static void test_nonconvergence(check_tally *T) {
  const int N = 2000, nev = 6;
  cont_csc *J = bratu_jacobian(N, 0.0, 0.0);
  cont_eigs_params p;
  cont_eigs_params_default(&p);
  p.maxiter = 1;
  p.ncv = nev + 2;
  cont_eigs *w = cont_eigs_alloc(N, nev, &p);
  double re[MAXEV], im[MAXEV];
  int nconv = -1;
  int st = cont_eigs_shift_invert(w, J, 0.0, re, im, &nconv);
  check_true(T, st == CONT_EARPACK, "maxiter = 1, ncv = nev + 2: CONT_EARPACK (status %d)", st);
  check_true(T, nconv >= 0 && nconv < nev, "fewer than nev converged (%d)", nconv);
  int tail_nan = 1;
  for (int k = nconv > 0 ? nconv : 0; k < nev; k++) tail_nan &= isnan(re[k]) && isnan(im[k]);
  check_true(T, tail_nan, "unconverged entries are NaN");
  double inv_h2 = (double)(N + 1) * (N + 1), h = 1.0 / (N + 1);
  double worst = 0.0;
  for (int k = 0; k < nconv; k++) {
    double best = INFINITY; /* converged value must be an exact eigenvalue */
    for (int j = 1; j <= 40; j++) {
      double s = sin(j * PI * h / 2.0), ex = -4.0 * inv_h2 * s * s;
      best = fmin(best, fabs(re[k] - ex) / fabs(ex));
    }
    worst = fmax(worst, best);
  }
  check_le(T, worst, 1e-9, "the %d converged values are eigenvalues (relative)", nconv);
  cont_eigs_free(w);
  cont_csc_free(J);
}

/* Smallest sizes ARPACK accepts (ncv = n): dense 7 x 7 nonsymmetric with
 * no zero entry, vs dgeev. */
static void test_tiny(check_tally *T) {
  const int n = 7, nev = 3;
  int r[49], c[49];
  double v[49], wr[7], wi[7], wre[MAXEV], wim[MAXEV], re[MAXEV], im[MAXEV];
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      r[i + n * j] = i; c[i + n * j] = j;
      v[i + n * j] = sin(2.385 * i + 0.917 * j * j + 0.3) + (i == j ? 0.5 * i : 0.0);
    }
  cont_csc *A = cont_csc_from_triplets(n, n * n, r, c, v);
  int info = dense_eigs(A, wr, wi);
  nearest(n, wr, wi, 0.1, nev, wre, wim);
  cont_eigs *w = cont_eigs_alloc(n, nev, NULL);
  int nconv = -1;
  int st = w ? cont_eigs_shift_invert(w, A, 0.1, re, im, &nconv) : -1;
  check_true(T, info == 0 && st == CONT_SUCCESS && nconv == nev, "dense 7x7, nev 3, ncv = n: converged (status %d)", st);
  compare(T, "dense 7x7 sigma=0.1 vs dgeev", nev, re, im, wre, wim, 1e-12);
  cont_eigs_free(w);
  cont_csc_free(A);
}

static void test_bad_input(check_tally *T) {
  cont_eigs_params p;
  cont_eigs_params_default(&p);
  check_true(T, cont_eigs_alloc(10, 9, NULL) == NULL, "alloc: nev > n - 2 -> NULL");
  check_true(T, cont_eigs_alloc(10, 0, NULL) == NULL, "alloc: nev = 0 -> NULL");
  check_true(T, cont_eigs_alloc(2, 1, NULL) == NULL, "alloc: n = 2 -> NULL");
  p.ncv = 5;
  check_true(T, cont_eigs_alloc(100, 4, &p) == NULL, "alloc: ncv < nev + 2 -> NULL");
  cont_eigs_params_default(&p);
  p.tol = NAN;
  check_true(T, cont_eigs_alloc(100, 4, &p) == NULL, "alloc: tol = NaN -> NULL");
  cont_eigs_params_default(&p);
  p.maxiter = 0;
  check_true(T, cont_eigs_alloc(100, 4, &p) == NULL, "alloc: maxiter = 0 -> NULL");
  cont_eigs_params_default(&p);
  p.refine_steps = -1;
  check_true(T, cont_eigs_alloc(100, 4, &p) == NULL, "alloc: refine_steps < 0 -> NULL");

  cont_csc *J = bratu_jacobian(50, 1.0, 0.0);
  cont_eigs *w = cont_eigs_alloc(60, 4, NULL);
  double re[4], im[4];
  check_true(T, cont_eigs_shift_invert(w, J, 0.0, re, im, NULL) == CONT_EINVAL, "A->n != workspace n -> CONT_EINVAL");
  cont_eigs_free(w);
  w = cont_eigs_alloc(50, 4, NULL);
  check_true(T, cont_eigs_shift_invert(w, J, NAN, re, im, NULL) == CONT_EINVAL, "sigma = NaN -> CONT_EINVAL");
  check_true(T, cont_eigs_shift_invert(w, NULL, 0.0, re, im, NULL) == CONT_EINVAL, "A = NULL -> CONT_EINVAL");
  J->val[3] = NAN;
  check_true(T, cont_eigs_shift_invert(w, J, 0.0, re, im, NULL) == CONT_EINVAL, "NaN entry -> CONT_EINVAL");
  cont_eigs_free(w);
  cont_csc_free(J);

  /* sigma exactly an eigenvalue of a diagonal matrix: A - sigma I has an
   * exact zero pivot. */
  int idx[12];
  double d[12];
  for (int i = 0; i < 12; i++) { idx[i] = i; d[i] = 0.5 + 0.731 * i; }
  cont_csc *D = cont_csc_from_triplets(12, 12, idx, idx, d);
  w = cont_eigs_alloc(12, 3, NULL);
  int st = cont_eigs_shift_invert(w, D, d[4], re, im, NULL);
  check_true(T, st == CONT_ESING, "sigma equal to an eigenvalue -> CONT_ESING (status %d)", st);
  st = cont_eigs_shift_invert(w, D, d[4] + 0.01, re, im, NULL);
  check_true(T, st == CONT_SUCCESS, "sigma moved by 0.01 -> success");
  check_close(T, re[0], d[4], 1e-13, 0, "diagonal matrix: nearest eigenvalue");
  check_close(T, re[1], d[5], 1e-13, 0, "diagonal matrix: second nearest");
  check_close(T, re[2], d[3], 1e-13, 0, "diagonal matrix: third nearest");
  cont_eigs_free(w);
  cont_csc_free(D);
}

int main(void) {
  check_tally T = {0, 0};
  test_laplacian(&T, 2000, 0.0, 6, 0);
  test_laplacian(&T, 2000, -1000.0, 6, 0); /* sigma != 0: lambda = sigma + 1/nu */
  test_laplacian(&T, 2000, -1000.0, 6, 2); /* with iterative refinement */
  test_complex_pairs(&T, 400 - 1, 0.3, 8);
  test_complex_pairs(&T, 200 + 1, -0.85, 7);
  test_complex_pairs(&T, 3001, 0.0, 10);
  test_bratu_vs_dense(&T, 200, 0.0, 6);
  test_bratu_vs_dense(&T, 200, -2500.0, 6);
  test_bratu_vs_tridiagonal(&T, 2000, 0.0, 6);
  test_bratu_vs_tridiagonal(&T, 8000, -3000.0, 6);
  test_laplacian_2d(&T, 40, 2.385, 0.0, 6);
  test_determinism(&T);
  test_nonconvergence(&T);
  test_tiny(&T);
  test_bad_input(&T);
  return check_done(&T);
}
