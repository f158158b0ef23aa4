/* cont/cont_eig.h -- eigenvalues of the Jacobian and the stability count.
 *
 * Dense path: LAPACK dgeev on a copy of J (all n eigenvalues; right and/or
 * left eigenvectors on request).  Sparse path (problem with jac_sparse):
 * the nev eigenvalues nearest a real shift sigma by ARPACK shift-invert
 * (cont_eigs_shift_invert of cont_sparse.h).  cont_eig_point dispatches.
 *
 * Stability: an eigenvalue counts as unstable when Re lambda > tol_real *
 * max(1, |lambda|) for a real eigenvalue, or Re lambda > tol_complex *
 * max(1, |lambda|) for a complex one; lambda is complex when |Im lambda| >
 * tol_imag * max(1, |lambda|).  On the sparse path only the computed nev
 * eigenvalues are counted (choose sigma and nev so the rightmost are among
 * them). */
#ifndef CONT_EIG_H
#define CONT_EIG_H

#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double tol_real;     /* [1e-8] */
  double tol_complex;  /* [1e-8] */
  double tol_imag;     /* [1e-10] */
  int nev;             /* sparse path: eigenvalues wanted [6] */
  double sigma;        /* sparse path: shift [0] */
  double sigma_retry;  /* sparse path: if A - sigma I is singular, retry at
                          sigma + sigma_retry [1e-3] */
  int sparse_band_max; /* sparse path: band LU of J - sigma I when J has
                          bandwidth <= this (cont_eigs_params.band_max)
                          [32]; 0 = UMFPACK */
} cont_eig_params;

void cont_eig_params_default(cont_eig_params *par);

/* Bits for cont_eig_alloc. */
enum { CONT_EIG_RIGHT = 1, CONT_EIG_LEFT = 2 };

typedef struct cont_eig cont_eig;

/* Dense workspace for n x n matrices; vectors = CONT_EIG_RIGHT | _LEFT or 0. */
cont_eig *cont_eig_alloc(int n, int vectors);
void cont_eig_free(cont_eig *w);

/* All n eigenvalues of the column-major n x n matrix J (not modified) into
 * re[n], im[n] (LAPACK order: complex pairs adjacent, positive imaginary part
 * first).  Eigenvectors (if requested at alloc) in LAPACK dgeev format: for
 * a real eigenvalue j column j; for a pair (j, j+1) the vector of lambda_j
 * is col j + i col j+1.  Left vectors u satisfy u^H J = lambda u^H.
 * CONT_ELAPACK if dgeev failed, CONT_EINVAL for a non-finite J. */
int cont_eig_dense(cont_eig *w, const double *J, double *re, double *im);
const double *cont_eig_right(const cont_eig *w);  /* n x n or NULL */
const double *cont_eig_left(const cont_eig *w);   /* n x n or NULL */

/* Number of unstable eigenvalues among the m given. */
int cont_eig_count_unstable(int m, const double *re, const double *im,
                            const cont_eig_params *par);

/* ---- dispatch at a point (x, p) of a problem ---------------------------- */
typedef struct cont_eig_solver cont_eig_solver;

/* Dense problems: all n eigenvalues.  Sparse problems: par->nev nearest
 * par->sigma (par copied; NULL = defaults).  E is borrowed. */
cont_eig_solver *cont_eig_solver_alloc(cont_eval *E, const cont_eig_params *par);
void cont_eig_solver_free(cont_eig_solver *S);
/* How many eigenvalues cont_eig_point writes (n dense, nev sparse). */
int cont_eig_solver_count(const cont_eig_solver *S);
int cont_eig_solver_is_sparse(const cont_eig_solver *S);
/* Eigenvalues of J(x, p) into re[], im[] (cont_eig_solver_count entries)
 * and the unstable count into *nunstable (may be NULL). */
int cont_eig_point(cont_eig_solver *S, const double *x, const double *p,
                   double *re, double *im, int *nunstable);

#ifdef __cplusplus
}
#endif
#endif
