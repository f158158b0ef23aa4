/* cont_dense.c -- private dense linear-algebra helpers (LAPACK wrappers). */
#include "cont_dense.h"

#include <lapacke.h>
#include <math.h>

#include "cont/cont_status.h"

int cont_dense_lu(int n, double *A, int *ipiv) {
  lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, A, n, ipiv);
  if (info > 0) return CONT_ESING;
  return info == 0 ? CONT_SUCCESS : CONT_ELAPACK;
}

int cont_dense_lu_solve(int n, const double *LU, const int *ipiv, int trans,
                        int nrhs, double *b) {
  lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, trans ? 'T' : 'N', n,
                                   nrhs, LU, n, ipiv, b, n);
  return info == 0 ? CONT_SUCCESS : CONT_ELAPACK;
}

void cont_dense_lu_det(int n, const double *LU, const int *ipiv, double *sign,
                       double *logabs) {
  double s = 1.0, l = 0.0;
  for (int i = 0; i < n; i++) {
    double u = LU[i + (size_t)i * n];
    if (u == 0.0) {
      *sign = 0.0;
      *logabs = -INFINITY;
      return;
    }
    if (u < 0) s = -s;
    if (ipiv[i] != i + 1) s = -s; /* LAPACK pivots are 1-based */
    l += log(fabs(u));
  }
  *sign = s;
  *logabs = l;
}

double cont_norm_inf(int n, const double *v) {
  double m = 0.0;
  for (int i = 0; i < n; i++) {
    double a = fabs(v[i]);
    if (a > m || isnan(a)) m = a;
  }
  return m;
}

double cont_dot(int n, const double *a, const double *b) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += a[i] * b[i];
  return s;
}

double cont_norm2(int n, const double *v) { return sqrt(cont_dot(n, v, v)); }

void cont_dense_row_scale(int n, int m, const double *A, const double *y,
                          double *r) {
  for (int i = 0; i < n; i++) r[i] = 0.0;
  for (int j = 0; j < m; j++) {
    double yj = fabs(y[j]);
    const double *col = &A[(size_t)j * n];
    for (int i = 0; i < n; i++) r[i] += fabs(col[i]) * yj;
  }
}

void cont_csc_row_scale(const cont_csc *A, const double *b, const double *y,
                        double *r) {
  int n = A->n;
  for (int i = 0; i < n; i++) r[i] = b ? fabs(b[i]) * fabs(y[n]) : 0.0;
  for (int j = 0; j < n; j++)
    for (int k = A->colptr[j]; k < A->colptr[j + 1]; k++)
      r[A->rowind[k]] += fabs(A->val[k]) * fabs(y[j]);
}

/* max_i |f_i| / (1 + r_i): <= tol is the weighted residual test. */
double cont_res_scaled(int n, const double *f, const double *r) {
  double m = 0.0;
  for (int i = 0; i < n; i++) {
    double e = fabs(f[i]) / (1.0 + r[i]);
    if (!(e <= m)) m = e;
  }
  return m;
}
