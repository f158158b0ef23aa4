/* test_sparse.c -- CSC utilities, UMFPACK LU and bordered assembly of
 * cont/cont_sparse.h, checked against dense LAPACK (dgesv, dgetrf). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "check.h"
#include "cont/cont_sparse.h"
#include "vec_helpers.h"
#include "cont/cont_status.h"

/* ---- helpers ------------------------------------------------------------ */


/* A nonsymmetric sparse test matrix of order n with high-entropy entries:
 * an unsymmetric tridiagonal band plus one far entry per column, not
 * diagonally dominant everywhere (so UMFPACK really pivots), scaled by s. */
static cont_csc *test_matrix(int n, double s) {
  int cap = 4 * n, t = 0;
  int *r = malloc(cap * sizeof *r), *c = malloc(cap * sizeof *c);
  double *v = malloc(cap * sizeof *v);
  for (int i = 0; i < n; i++) {
    r[t] = i; c[t] = i; v[t++] = s * (1.137 + 0.8 * sin(2.385 * i));
    if (i + 1 < n) { r[t] = i + 1; c[t] = i; v[t++] = s * (-1.283 + 0.11 * cos(i)); }
    if (i + 1 < n) { r[t] = i; c[t] = i + 1; v[t++] = s * 0.7219 * cos(1.7 * i); }
    int far = (7 * i + 3) % n;
    if (abs(far - i) > 1) { r[t] = far; c[t] = i; v[t++] = s * 0.173 * (1 + i % 5); }
  }
  cont_csc *A = cont_csc_from_triplets(n, t, r, c, v);
  free(r); free(c); free(v);
  return A;
}

/* ---- (a) CSC basics ----------------------------------------------------- */

static void test_triplets(check_tally *T) {
  /* 4 x 4, unsorted input, two duplicates (2,1) and (0,3), an empty column. */
  int row[] = {3, 2, 0, 2, 1, 0, 3, 0};
  int col[] = {0, 1, 3, 1, 1, 0, 3, 3};
  double val[] = {2.385, -1.25, 0.75, 3.5, 0.4375, 1.61803, -7.1, 0.125};
  cont_csc *A = cont_csc_from_triplets(4, 8, row, col, val);
  check_true(T, A != NULL, "from_triplets builds a 4x4 matrix");
  if (!A) return;
  check_true(T, A->colptr[4] == 6, "duplicates merged: 6 entries (got %d)", A->colptr[4]);
  check_true(T, cont_csc_check(A) == CONT_SUCCESS, "result passes cont_csc_check (rows sorted)");
  int want_colptr[] = {0, 2, 4, 4, 6};
  int want_rowind[] = {0, 3, 1, 2, 0, 3};
  check_true(T, memcmp(A->colptr, want_colptr, sizeof want_colptr) == 0, "colptr = {0,2,4,4,6}");
  check_true(T, memcmp(A->rowind, want_rowind, sizeof want_rowind) == 0, "rowind = {0,3,1,2,0,3}");
  check_close(T, A->val[3], -1.25 + 3.5, 0, 0, "duplicate (2,1) summed");
  check_close(T, A->val[4], 0.75 + 0.125, 0, 0, "duplicate (0,3) summed");

  double dense[16], x[4] = {0.731, -1.9, 2.2, 0.05}, y[4], yd[4];
  cont_csc_to_dense(A, dense);
  /* Dense reference written out by hand from the triplets. */
  double ref[16] = {0};
  for (int t = 0; t < 8; t++) ref[row[t] + 4 * col[t]] += val[t];
  check_close(T, max_abs_diff(16, dense, ref), 0, 0, 0, "to_dense equals the summed triplets");
  cont_csc_matvec(A, x, y);
  for (int i = 0; i < 4; i++) {
    yd[i] = 0;
    for (int j = 0; j < 4; j++) yd[i] += ref[i + 4 * j] * x[j];
  }
  check_le(T, max_abs_diff(4, y, yd), 1e-15 * max_abs(4, yd), "matvec equals dense product");
  cont_csc_free(A);

  int bad_row[] = {0, 4};
  int ok_col[] = {0, 1};
  double two[] = {1.5, 2.5};
  check_true(T, cont_csc_from_triplets(4, 2, bad_row, ok_col, two) == NULL,
             "from_triplets: row index out of range -> NULL");
  check_true(T, cont_csc_from_triplets(0, 0, NULL, NULL, NULL) == NULL, "from_triplets: n = 0 -> NULL");
  check_true(T, cont_csc_from_triplets(3, 2, NULL, ok_col, two) == NULL, "from_triplets: NULL row -> NULL");

  cont_csc *E = cont_csc_from_triplets(3, 0, NULL, NULL, NULL);
  check_true(T, E && E->colptr[3] == 0 && cont_csc_check(E) == CONT_SUCCESS,
             "from_triplets with no entries gives a valid empty matrix");
  cont_csc_free(E);

  cont_csc *U = cont_csc_alloc(3, 3); /* hand-built, rows unsorted in col 0 */
  U->colptr[0] = 0; U->colptr[1] = 2; U->colptr[2] = 2; U->colptr[3] = 3;
  U->rowind[0] = 2; U->rowind[1] = 1; U->rowind[2] = 0;
  U->val[0] = U->val[1] = U->val[2] = 1.0;
  check_true(T, cont_csc_check(U) == CONT_EINVAL, "cont_csc_check rejects unsorted rows");
  cont_splu *lu = cont_splu_alloc();
  check_true(T, cont_splu_factor(lu, U) == CONT_EINVAL, "factor rejects an invalid CSC matrix");
  cont_splu_free(lu);
  cont_csc_free(U);
}

/* ---- (b) LU ------------------------------------------------------------- */

static void test_lu_solve(check_tally *T) {
  const int n = 347;
  cont_csc *A = test_matrix(n, 1.0);
  double *xt = malloc(n * sizeof *xt), *b = malloc(n * sizeof *b);
  double *x = malloc(n * sizeof *x), *r = malloc(n * sizeof *r);
  double *dense = malloc((size_t)n * n * sizeof *dense);
  for (int i = 0; i < n; i++) xt[i] = cos(0.3719 * i) + 0.25 * sin(2.385 * i * i);
  cont_csc_matvec(A, xt, b);

  cont_splu *lu = cont_splu_alloc();
  check_true(T, cont_splu_solve(lu, 0, b, x) == CONT_EINVAL, "solve before any factor -> CONT_EINVAL");
  int st = cont_splu_factor(lu, A);
  check_true(T, st == CONT_SUCCESS, "factor nonsymmetric n=%d (status %d)", n, st);
  check_true(T, cont_splu_rcond(lu) > 1e-6, "rcond estimate sensible (%.3g)", cont_splu_rcond(lu));
  st = cont_splu_solve(lu, 0, b, x);
  check_true(T, st == CONT_SUCCESS, "solve A x = b");
  cont_csc_matvec(A, x, r);
  check_le(T, max_abs_diff(n, r, b) / max_abs(n, b), 1e-15, "relative residual |Ax-b|/|b|");
  check_le(T, max_abs_diff(n, x, xt) / max_abs(n, xt), 1e-13, "solution error vs known x");

  /* Transpose: b = A^T xt from the dense copy (independent of the CSC). */
  cont_csc_to_dense(A, dense);
  for (int j = 0; j < n; j++) {
    b[j] = 0;
    for (int i = 0; i < n; i++) b[j] += dense[i + (size_t)j * n] * xt[i];
  }
  st = cont_splu_solve(lu, 1, b, x);
  check_true(T, st == CONT_SUCCESS, "solve A^T x = b");
  check_le(T, max_abs_diff(n, x, xt) / max_abs(n, xt), 1e-13, "transpose solution error vs known x");
  memcpy(x, b, n * sizeof *x);
  st = cont_splu_solve(lu, 1, x, x);
  check_le(T, st == CONT_SUCCESS ? max_abs_diff(n, x, xt) / max_abs(n, xt) : 1.0, 1e-13,
           "in-place transpose solve (b and x aliased)");
  check_true(T, cont_splu_solve(lu, 2, b, x) == CONT_EINVAL, "trans = 2 -> CONT_EINVAL");
  b[5] = NAN;
  check_true(T, cont_splu_solve(lu, 0, b, x) == CONT_EINVAL, "NaN right-hand side -> CONT_EINVAL");

  /* Refactor with new values on the same pattern (symbolic reused), then
   * free the matrix: the factors must not depend on the caller's arrays. */
  cont_csc *A2 = test_matrix(n, -2.385);
  st = cont_splu_factor(lu, A2);
  check_true(T, st == CONT_SUCCESS, "refactor same pattern, new values");
  cont_csc_matvec(A2, xt, b);
  for (int p = 0; p < A2->colptr[n]; p++) A2->val[p] = 1e300; /* caller scribbles */
  st = cont_splu_solve(lu, 0, b, x);
  check_le(T, st == CONT_SUCCESS ? max_abs_diff(n, x, xt) / max_abs(n, xt) : 1.0, 1e-13,
           "solve after refactor uses the new values, not the caller's array");

  /* Pattern change (different order): re-analysed transparently. */
  cont_csc *A3 = test_matrix(n - 40, 0.917);
  st = cont_splu_factor(lu, A3);
  cont_csc_matvec(A3, xt, b);
  if (st == CONT_SUCCESS) st = cont_splu_solve(lu, 0, b, x);
  check_le(T, st == CONT_SUCCESS ? max_abs_diff(n - 40, x, xt) / max_abs(n - 40, xt) : 1.0, 1e-13,
           "new pattern (n=%d) re-analysed and solved", n - 40);

  A3->val[7] = INFINITY;
  check_true(T, cont_splu_factor(lu, A3) == CONT_EINVAL, "infinite entry -> CONT_EINVAL");
  check_true(T, cont_splu_factor(lu, NULL) == CONT_EINVAL, "NULL matrix -> CONT_EINVAL");

  cont_splu_params bad;
  cont_splu_params_default(&bad);
  bad.rcond_min = -1.0;
  check_true(T, cont_splu_alloc_params(&bad) == NULL, "negative rcond_min -> alloc NULL");
  cont_splu_free(lu);
  cont_csc_free(A); cont_csc_free(A2); cont_csc_free(A3);
  free(xt); free(b); free(x); free(r); free(dense);
}

static void test_lu_singular(check_tally *T) {
  const int n = 60;
  cont_splu *lu = cont_splu_alloc();
  double b[60], x[60];
  for (int i = 0; i < n; i++) b[i] = 1.0 + 0.01 * i;

  /* Structurally singular: column 17 empty. */
  cont_csc *A = test_matrix(n, 1.0);
  for (int p = A->colptr[17]; p < A->colptr[18]; p++) A->val[p] = 0.0;
  int st = cont_splu_factor(lu, A);
  check_true(T, st == CONT_ESING, "zero column -> CONT_ESING (status %d)", st);
  check_true(T, cont_splu_solve(lu, 0, b, x) == CONT_ESING, "solve after singular factor -> CONT_ESING");
  double mant = 1, expo = 1;
  st = cont_splu_det(lu, &mant, &expo);
  check_true(T, st == CONT_SUCCESS && mant == 0.0, "determinant of zero-column matrix is 0");
  cont_csc_free(A);

  /* Numerically singular with no zero entry: dense 5 x 5 whose row 4 is
   * 1.37 row 1 - 0.58 row 2 (rounded), so only rounding keeps pivots != 0. */
  int r[25], c[25];
  double v[25];
  for (int j = 0; j < 5; j++) {
    for (int i = 0; i < 4; i++) {
      r[5 * j + i] = i; c[5 * j + i] = j;
      v[5 * j + i] = sin(1.3 * i + 2.385 * j + 0.1) + (i == j ? 2.0 : 0.0);
    }
    r[5 * j + 4] = 4; c[5 * j + 4] = j;
    v[5 * j + 4] = 1.37 * v[5 * j + 1] - 0.58 * v[5 * j + 2];
  }
  A = cont_csc_from_triplets(5, 25, r, c, v);
  st = cont_splu_factor(lu, A);
  check_true(T, st == CONT_ESING, "rank-deficient dense 5x5 -> CONT_ESING (status %d, rcond %.3g)", st,
             cont_splu_rcond(lu));
  /* The same matrix with row 4 perturbed by 1e-6 is fine again. */
  for (int j = 0; j < 5; j++) A->val[5 * j + 4] += 1e-6 * cos(j);
  st = cont_splu_factor(lu, A);
  check_true(T, st == CONT_SUCCESS, "perturbed by 1e-6 -> factors (status %d)", st);
  cont_csc_free(A);
  cont_splu_free(lu);
}

/* Determinant sign and magnitude vs dense dgetrf. */
static void test_det(check_tally *T, int n, double s) {
  cont_csc *A = test_matrix(n, s);
  double *dense = malloc((size_t)n * n * sizeof *dense);
  lapack_int *ipiv = malloc(n * sizeof *ipiv);
  cont_csc_to_dense(A, dense);
  int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, dense, n, ipiv);
  double log10det = 0.0;
  int sign = 1;
  for (int i = 0; i < n; i++) {
    double d = dense[i + (size_t)i * n];
    log10det += log10(fabs(d));
    if (d < 0) sign = -sign;
    if (ipiv[i] != i + 1) sign = -sign;
  }
  cont_splu *lu = cont_splu_alloc();
  double mant = 0, expo = 0;
  int st = cont_splu_factor(lu, A);
  if (st == CONT_SUCCESS) st = cont_splu_det(lu, &mant, &expo);
  check_true(T, info == 0 && st == CONT_SUCCESS, "det n=%d s=%g: dgetrf and cont_splu_det succeed", n, s);
  check_true(T, (mant > 0 ? 1 : -1) == sign, "det n=%d s=%g: sign agrees with dgetrf (%d)", n, s, sign);
  check_close(T, log10(fabs(mant)) + expo, log10det, 1e-12, 1e-12, "det n=%d s=%g: log10|det| agrees with dgetrf",
              n, s);
  cont_splu_free(lu);
  cont_csc_free(A);
  free(dense); free(ipiv);
}

/* ---- bordered system vs dense dgesv ------------------------------------- */

static void fill_borders(int n, int k, double s, double *B, double *C, double *D) {
  for (int i = 0; i < k; i++) {
    for (int r = 0; r < n; r++) {
      B[r + i * n] = s * sin(0.0137 * (r + 1) * (i + 2.385));
      C[r + i * n] = s * cos(0.0291 * (r + 3) * (i + 1.618)) / (1 + i);
    }
    for (int r = 0; r < k; r++) D[r + i * k] = s * (r == i ? 0.4142 : 0.0) + 0.1 * (r - i);
  }
}

static int bordered_case(check_tally *T, int n, int k, double s, cont_csc **M, cont_splu *lu) {
  cont_csc *A = test_matrix(n, s);
  int m = n + k;
  double *B = malloc(n * k * sizeof *B), *C = malloc(n * k * sizeof *C);
  double *D = malloc(k * k * sizeof *D), *full = malloc((size_t)m * m * sizeof *full);
  double *Ad = malloc((size_t)n * n * sizeof *Ad), *rhs = malloc(m * sizeof *rhs);
  double *x = malloc(m * sizeof *x);
  lapack_int *ipiv = malloc(m * sizeof *ipiv);
  fill_borders(n, k, s, B, C, D);
  int st = cont_csc_border(A, k, B, C, D, M);
  /* Dense [A B; C^T D] assembled independently of cont_csc_border. */
  cont_csc_to_dense(A, Ad);
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) {
      double e;
      if (i < n && j < n) e = Ad[i + (size_t)j * n];
      else if (i < n) e = B[i + (j - n) * n];
      else if (j < n) e = C[j + (i - n) * n];
      else e = D[(i - n) + (j - n) * k];
      full[i + (size_t)j * m] = e;
    }
  for (int i = 0; i < m; i++) rhs[i] = 0.5 + sin(1.1 * i);
  if (st == CONT_SUCCESS) st = cont_splu_factor(lu, *M);
  if (st == CONT_SUCCESS) st = cont_splu_solve(lu, 0, rhs, x);
  int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, m, 1, full, m, ipiv, rhs, m);
  check_true(T, st == CONT_SUCCESS && info == 0, "bordered n=%d k=%d s=%g: sparse and dgesv solve", n, k, s);
  check_le(T, max_abs_diff(m, x, rhs) / max_abs(m, rhs), 1e-12,
           "bordered n=%d k=%d s=%g: sparse vs dgesv, relative", n, k, s);
  cont_csc_free(A);
  free(B); free(C); free(D); free(full); free(Ad); free(rhs); free(x); free(ipiv);
  return st;
}

/* The pseudo-arclength situation at a fold: A singular (a zero row and
 * column), [A e0; e0^T 0] regular.  The LU must refuse A and solve the
 * bordered matrix to dgesv accuracy. */
static void test_border_singular_block(check_tally *T) {
  const int n = 120, m = n + 1;
  cont_csc *A = test_matrix(n, 1.0);
  for (int j = 0; j < n; j++) /* zero row 0 and column 0 */
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
      if (j == 0 || A->rowind[p] == 0) A->val[p] = 0.0;
  double B[120] = {0}, C[120] = {0}, D = 0.0, rhs[121], x[121];
  B[0] = 1.0;
  C[0] = 1.0;
  cont_splu *lu = cont_splu_alloc();
  check_true(T, cont_splu_factor(lu, A) == CONT_ESING, "fold-like A (zero row/column) -> CONT_ESING");
  cont_csc *M = NULL;
  int st = cont_csc_border(A, 1, B, C, &D, &M);
  if (st == CONT_SUCCESS) st = cont_splu_factor(lu, M);
  for (int i = 0; i < m; i++) rhs[i] = cos(0.7 * i) - 0.2;
  if (st == CONT_SUCCESS) st = cont_splu_solve(lu, 0, rhs, x);
  check_true(T, st == CONT_SUCCESS, "its bordered matrix factors and solves");
  double *full = malloc((size_t)m * m * sizeof *full), *Ad = malloc((size_t)n * n * sizeof *Ad);
  lapack_int ipiv[121];
  cont_csc_to_dense(A, Ad);
  memset(full, 0, (size_t)m * m * sizeof *full);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) full[i + (size_t)j * m] = Ad[i + (size_t)j * n];
  full[0 + (size_t)n * m] = 1.0; /* B = e0 */
  full[n + 0] = 1.0;             /* C^T = e0^T */
  int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, m, 1, full, m, ipiv, rhs, m);
  check_le(T, info == 0 ? max_abs_diff(m, x, rhs) / max_abs(m, rhs) : 1.0, 1e-12,
           "bordered singular-block system vs dgesv, relative");
  cont_csc_free(M);
  cont_csc_free(A);
  cont_splu_free(lu);
  free(full); free(Ad);
}

static void test_border(check_tally *T) {
  cont_csc *M = NULL;
  cont_splu *lu = cont_splu_alloc();
  bordered_case(T, 211, 1, 1.0, &M, lu);
  cont_csc *first = M;
  int *first_rowind = M ? M->rowind : NULL;
  bordered_case(T, 211, 1, -0.7183, &M, lu);
  check_true(T, M == first && M->rowind == first_rowind,
             "second border call reuses the matrix (no reallocation)");
  check_true(T, M && M->n == 212 && cont_csc_check(M) == CONT_SUCCESS, "bordered matrix is valid CSC, n = 212");
  bordered_case(T, 150, 2, 1.3, &M, lu); /* size change: reallocated */
  check_true(T, M && M->n == 152, "size change handled (n = 152)");
  cont_csc_free(M);

  M = NULL;
  cont_csc *A = test_matrix(10, 1.0);
  check_true(T, cont_csc_border(A, 1, NULL, NULL, NULL, &M) == CONT_EINVAL && M == NULL,
             "border with k = 1 and NULL blocks -> CONT_EINVAL");
  check_true(T, cont_csc_border(A, -1, NULL, NULL, NULL, &M) == CONT_EINVAL, "border with k < 0 -> CONT_EINVAL");
  int st = cont_csc_border(A, 0, NULL, NULL, NULL, &M);
  double d1[100], d2[100];
  if (st == CONT_SUCCESS) { cont_csc_to_dense(A, d1); cont_csc_to_dense(M, d2); }
  check_true(T, st == CONT_SUCCESS && memcmp(d1, d2, sizeof d1) == 0, "border with k = 0 copies A");
  cont_csc_free(M);
  cont_csc_free(A);
  cont_splu_free(lu);
}

int main(void) {
  check_tally T = {0, 0};
  test_triplets(&T);
  test_lu_solve(&T);
  test_lu_singular(&T);
  test_det(&T, 80, 1.0);
  test_det(&T, 81, 1.0); /* odd order: scaling by -1.3 flips the sign */
  test_det(&T, 81, -1.3);
  test_border(&T);
  test_border_singular_block(&T);
  return check_done(&T);
}
