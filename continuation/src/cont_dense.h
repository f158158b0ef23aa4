/* cont_dense.h -- private dense linear-algebra helpers of the cont_ engine
 * (not installed, not part of the public API).  Thin wrappers over LAPACK
 * (column-major). */
#ifndef CONT_DENSE_PRIVATE_H
#define CONT_DENSE_PRIVATE_H

/* LU factorisation in place (dgetrf).  Returns CONT_SUCCESS, CONT_ESING
 * (exactly zero pivot) or CONT_ELAPACK. */
int cont_dense_lu(int n, double *A, int *ipiv);
/* Solve with the factors (dgetrs); trans = 0: A x = b, 1: A^T x = b.
 * b (n x nrhs) is overwritten by x. */
int cont_dense_lu_solve(int n, const double *LU, const int *ipiv, int trans,
                        int nrhs, double *b);
/* Sign (+1/-1, 0 if singular) and log|det| from the LU factors. */
void cont_dense_lu_det(int n, const double *LU, const int *ipiv, double *sign,
                       double *logabs);
/* Max-norm of a vector. */
double cont_norm_inf(int n, const double *v);
double cont_dot(int n, const double *a, const double *b);
double cont_norm2(int n, const double *v);
#endif
