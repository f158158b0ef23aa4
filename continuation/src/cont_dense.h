/* cont_dense.h -- private dense linear-algebra helpers of the cont_ engine
 * (not installed, not part of the public API).  Thin wrappers over LAPACK
 * (column-major). */
#ifndef CONT_DENSE_PRIVATE_H
#define CONT_DENSE_PRIVATE_H

#include "cont/cont_sparse.h"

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
/* Size of the terms of each equation, for residual tests relative to the
 * size of f: r_i = sum_j |A_ij| |y_j| over the n x m column-major A (dense)
 * or over the n x n CSC block plus the extra column b (sparse; b may be
 * NULL), r_i = 0 where nothing is known.  |f_i| <= tol (1 + r_i) is the
 * weighted residual test of the engine's Newton iterations: rounding in f_i
 * is about eps r_i. */
void cont_dense_row_scale(int n, int m, const double *A, const double *y,
                          double *r);
void cont_csc_row_scale(const cont_csc *A, const double *b, const double *y,
                        double *r);
/* max_i |f_i| / (1 + r_i). */
double cont_res_scaled(int n, const double *f, const double *r);
#endif
