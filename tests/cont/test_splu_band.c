/* test_splu_band.c -- the band path of cont_splu (cont/cont_sparse.h):
 * banded and banded-bordered matrices solved by dgbtrf/dgbtrs and block
 * elimination with refinement must agree with UMFPACK (band_max = 0) and
 * with dense dgesv, also when the banded block A is nearly singular (a fold)
 * or singular; singular bordered matrices are refused as before; patterns
 * that are not banded go to UMFPACK. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "check.h"
#include "cont/cont_sparse.h"
#include "vec_helpers.h"
#include "cont/cont_status.h"


/* Banded n x n (kl = 2, ku = 1), nonsymmetric, not diagonally dominant
 * (so dgbtrf pivots), high-entropy entries; shift added to the diagonal. */
static cont_csc *band_matrix(int n, double shift) {
  int cap = 4 * n, t = 0;
  int *r = malloc(cap * sizeof *r), *c = malloc(cap * sizeof *c);
  double *v = malloc(cap * sizeof *v);
  for (int j = 0; j < n; j++) {
    r[t] = j; c[t] = j; v[t++] = 1.913 + 0.8 * sin(2.385 * j) + shift;
    if (j + 1 < n) { r[t] = j + 1; c[t] = j; v[t++] = -1.283 + 0.11 * cos(j); }
    if (j + 2 < n) { r[t] = j + 2; c[t] = j; v[t++] = 0.417 * sin(0.7 * j + 1); }
    if (j > 0) { r[t] = j - 1; c[t] = j; v[t++] = 0.7219 * cos(1.7 * j); }
  }
  cont_csc *A = cont_csc_from_triplets(n, t, r, c, v);
  free(r); free(c); free(v);
  return A;
}

/* 1-D Laplacian tridiag(1, -2, 1) + s I: eigenvalues s - 4 sin^2(k pi /
 * (2 (n + 1))), so s = 4 sin^2(pi / (2 (n + 1))) + eps0 puts one at eps0. */
static cont_csc *laplacian(int n, double s) {
  int t = 0, *r = malloc(3 * n * sizeof *r), *c = malloc(3 * n * sizeof *c);
  double *v = malloc(3 * n * sizeof *v);
  for (int j = 0; j < n; j++) {
    if (j > 0) { r[t] = j - 1; c[t] = j; v[t++] = 1.0; }
    r[t] = j; c[t] = j; v[t++] = -2.0 + s;
    if (j + 1 < n) { r[t] = j + 1; c[t] = j; v[t++] = 1.0; }
  }
  cont_csc *A = cont_csc_from_triplets(n, t, r, c, v);
  free(r); free(c); free(v);
  return A;
}

static cont_splu *umf_only(void) {
  cont_splu_params p;
  cont_splu_params_default(&p);
  p.band_max = 0;
  return cont_splu_alloc_params(&p);
}

/* x from dense dgesv of M (trans: M^T). */
static int dense_solve(const cont_csc *M, int trans, const double *h,
                       double *x) {
  int m = M->n;
  double *D = malloc((size_t)m * m * sizeof *D), *Dt = NULL;
  lapack_int *ip = malloc(m * sizeof *ip);
  cont_csc_to_dense(M, D);
  if (trans) {
    Dt = malloc((size_t)m * m * sizeof *Dt);
    for (int i = 0; i < m; i++)
      for (int j = 0; j < m; j++) Dt[j + (size_t)i * m] = D[i + (size_t)j * m];
  }
  memcpy(x, h, m * sizeof *x);
  int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, m, 1, trans ? Dt : D, m, ip, x, m);
  free(D); free(Dt); free(ip);
  return info;
}

/* Bordered banded system: band path vs UMFPACK vs dgesv (solve, transposed
 * solve, determinant). */
static void bordered_vs_umfpack(check_tally *T, const char *tag, cont_csc *A,
                                double rtol, int want_path) {
  int n = A->n, m = n + 1;
  double *B = malloc(n * sizeof *B), *C = malloc(n * sizeof *C), D = 0.2718;
  double *h = malloc(m * sizeof *h), *x1 = malloc(m * sizeof *x1),
         *x2 = malloc(m * sizeof *x2), *xd = malloc(m * sizeof *xd);
  for (int i = 0; i < n; i++) {
    B[i] = 0.31 + sin(0.37 * i); /* generic: not orthogonal to null vectors */
    C[i] = 0.57 - cos(0.23 * i + 0.4);
  }
  for (int i = 0; i < m; i++) h[i] = cos(0.7 * i) - 0.2;
  cont_csc *M = NULL;
  cont_csc_border(A, 1, B, C, &D, &M);
  cont_splu *lb = cont_splu_alloc(), *lu = umf_only();
  int s1 = cont_splu_factor(lb, M), s2 = cont_splu_factor(lu, M);
  check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS,
             "%s: both paths factor (%d, %d)", tag, s1, s2);
  check_true(T, cont_splu_path(lb) == want_path && cont_splu_path(lu) ==
             CONT_SPLU_UMFPACK, "%s: paths %d (want %d) and UMFPACK", tag,
             cont_splu_path(lb), want_path);
  for (int trans = 0; trans <= 1; trans++) {
    s1 = cont_splu_solve(lb, trans, h, x1);
    s2 = cont_splu_solve(lu, trans, h, x2);
    int info = dense_solve(M, trans, h, xd);
    check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS && info == 0,
               "%s%s: solves", tag, trans ? " (transposed)" : "");
    double sc = max_abs(m, xd);
    check_le(T, max_abs_diff(m, x1, xd) / sc, rtol,
             "%s%s: band path vs dgesv, relative", tag,
             trans ? " (transposed)" : "");
    check_le(T, max_abs_diff(m, x2, xd) / sc, rtol,
             "%s%s: UMFPACK vs dgesv, relative", tag,
             trans ? " (transposed)" : "");
  }
  /* in place (x == b) gives the same numbers */
  cont_splu_solve(lb, 0, h, x2);
  memcpy(x1, h, m * sizeof *x1);
  s1 = cont_splu_solve(lb, 0, x1, x1);
  check_true(T, s1 == CONT_SUCCESS && max_abs_diff(m, x1, x2) == 0.0,
             "%s: in-place solve identical", tag);
  double ma, ea, mb, eb;
  s1 = cont_splu_det(lb, &ma, &ea);
  s2 = cont_splu_det(lu, &mb, &eb);
  double la = log10(fabs(ma)) + ea, lb10 = log10(fabs(mb)) + eb;
  check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS && (ma > 0) == (mb > 0),
             "%s: determinant sign agrees (%+.3f e%g, %+.3f e%g)", tag, ma, ea,
             mb, eb);
  check_close(T, la, lb10, 0, 1e-9, "%s: log10 |det| agrees", tag);
  check_true(T, cont_splu_rcond(lb) > 0, "%s: rcond %.3g > 0", tag,
             cont_splu_rcond(lb));
  cont_splu_free(lb);
  cont_splu_free(lu);
  cont_csc_free(M);
  free(B); free(C); free(h); free(x1); free(x2); free(xd);
}

static void banded_k0(check_tally *T) {
  const int n = 257;
  cont_csc *A = band_matrix(n, 0.0);
  cont_splu *lb = cont_splu_alloc(), *lu = umf_only();
  double h[257], x1[257], x2[257];
  for (int i = 0; i < n; i++) h[i] = 1.0 + 0.01 * i * sin(i);
  int s1 = cont_splu_factor(lb, A), s2 = cont_splu_factor(lu, A);
  check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS &&
                    cont_splu_path(lb) == CONT_SPLU_BAND,
             "banded A (kl 2, ku 1): band path (path %d)", cont_splu_path(lb));
  for (int trans = 0; trans <= 1; trans++) {
    cont_splu_solve(lb, trans, h, x1);
    cont_splu_solve(lu, trans, h, x2);
    check_le(T, max_abs_diff(n, x1, x2) / max_abs(n, x2), 1e-12,
             "banded A%s: band vs UMFPACK, relative",
             trans ? " (transposed)" : "");
  }
  double ma, ea, mb, eb;
  cont_splu_det(lb, &ma, &ea);
  cont_splu_det(lu, &mb, &eb);
  check_true(T, (ma > 0) == (mb > 0) && ea == eb, "banded A: det sign and "
             "exponent agree");
  check_close(T, ma, mb, 1e-10, 0, "banded A: det mantissa agrees");
  cont_splu_free(lb);
  cont_splu_free(lu);
  cont_csc_free(A);
}

static void singular_cases(check_tally *T) {
  const int n = 90, m = n + 1;
  /* A with zero row and column 0 (exactly singular, a zero pivot for
   * dgbtrf): the bordered matrix is regular and goes to UMFPACK */
  cont_csc *A = band_matrix(n, 0.0);
  for (int j = 0; j < n; j++)
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
      if (j == 0 || A->rowind[p] == 0) A->val[p] = 0.0;
  double B[90] = {0}, C[90] = {0}, D = 0.0, h[91], x[91], xd[91];
  B[0] = C[0] = 1.0;
  cont_csc *M = NULL;
  cont_csc_border(A, 1, B, C, &D, &M);
  cont_splu *lb = cont_splu_alloc();
  int st = cont_splu_factor(lb, M);
  for (int i = 0; i < m; i++) h[i] = sin(1.3 * i) + 0.4;
  if (st == CONT_SUCCESS) st = cont_splu_solve(lb, 0, h, x);
  int info = dense_solve(M, 0, h, xd);
  check_true(T, st == CONT_SUCCESS && cont_splu_path(lb) == CONT_SPLU_UMFPACK,
             "singular A, regular M: solved via UMFPACK (status %d, path %d)",
             st, cont_splu_path(lb));
  check_le(T, info == 0 ? max_abs_diff(m, x, xd) / max_abs(m, xd) : 1, 1e-12,
           "singular A, regular M: vs dgesv");
  check_true(T, cont_splu_factor(lb, A) == CONT_ESING &&
                    cont_splu_solve(lb, 0, h, x) == CONT_ESING,
             "singular banded A itself: CONT_ESING, solve refused");
  cont_csc_free(M);
  M = NULL;
  cont_csc_free(A);
  /* M singular: last row = row 3 of [A b] (d = b_3), A regular */
  A = band_matrix(n, 0.0);
  double Bv[90], Cv[90], Dv;
  for (int i = 0; i < n; i++) Bv[i] = 0.3 + 0.1 * cos(i);
  memset(Cv, 0, sizeof Cv);
  for (int j = 0; j < n; j++)
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
      if (A->rowind[p] == 3) Cv[j] = A->val[p];
  Dv = Bv[3];
  cont_csc_border(A, 1, Bv, Cv, &Dv, &M);
  st = cont_splu_factor(lb, M);
  check_true(T, st == CONT_ESING, "bordered M with a repeated row: CONT_ESING "
             "(status %d)", st);
  cont_csc_free(M);
  cont_csc_free(A);
  cont_splu_free(lb);
}

static void not_banded(check_tally *T) {
  const int n = 200;
  int t = 0, r[600], c[600];
  double v[600];
  for (int j = 0; j < n; j++) {
    r[t] = j; c[t] = j; v[t++] = 2.2 + sin(j);
    if (j + 1 < n) { r[t] = j + 1; c[t] = j; v[t++] = -0.9; }
    if (j + 60 < n) { r[t] = j + 60; c[t] = j; v[t++] = 0.31; } /* bw 60 */
  }
  cont_csc *A = cont_csc_from_triplets(n, t, r, c, v);
  cont_splu *lb = cont_splu_alloc();
  int st = cont_splu_factor(lb, A);
  check_true(T, st == CONT_SUCCESS && cont_splu_path(lb) == CONT_SPLU_UMFPACK,
             "bandwidth 60 > band_max 32: UMFPACK (path %d)",
             cont_splu_path(lb));
  cont_splu_params p;
  cont_splu_params_default(&p);
  p.band_max = -1;
  check_true(T, cont_splu_alloc_params(&p) == NULL, "band_max < 0 -> NULL");
  p.band_max = 32;
  p.band_rcond_min = NAN;
  check_true(T, cont_splu_alloc_params(&p) == NULL,
             "band_rcond_min = NaN -> NULL");
  check_true(T, cont_splu_path(NULL) == -1, "path of NULL: -1");
  cont_splu_free(lb);
  cont_csc_free(A);
}

int main(void) {
  check_tally T = {0, 0};
  banded_k0(&T);
  cont_csc *A = band_matrix(300, 0.0);
  bordered_vs_umfpack(&T, "bordered banded", A, 1e-12, CONT_SPLU_BAND_BORDERED);
  cont_csc_free(A);
  /* Laplacian shifted to within 2.9e-11 of singular (a fold of A), n = 200:
   * M = [A b; c^T d] regular; the band path must still be accurate */
  const int n = 200;
  double s0 = 4 * pow(sin(acos(-1.0) / (2.0 * (n + 1))), 2);
  A = laplacian(n, s0 + 2.9e-11);
  bordered_vs_umfpack(&T, "nearly singular A", A, 1e-12,
                      CONT_SPLU_BAND_BORDERED);
  cont_csc_free(A);
  singular_cases(&T);
  not_banded(&T);
  return check_done(&T);
}
