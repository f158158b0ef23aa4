/* cont/cont_newton.h -- fixed points f(x, p) = 0 at fixed p by damped Newton.
 *
 * Each iteration solves J dx = -f (dense LAPACK dgetrf/dgetrs, or the sparse
 * LU of cont_sparse.h when the problem has jac_sparse) and backtracks
 * x + lambda dx, lambda = 1, 1/2, 1/4, ..., until the Armijo condition
 * |f(x + lambda dx)|^2 <= (1 - 2 c lambda) |f(x)|^2 holds (a callback's
 * recoverable failure at a trial point also halves lambda).
 *
 * set / iterate / test like gsl_multiroot_fdfsolver, plus cont_newton_solve.
 * No allocation after _alloc. */
#ifndef CONT_NEWTON_H
#define CONT_NEWTON_H

#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double tol_res;   /* converged when |f_i| <= tol_res (1 + r_i) for all
                       i, r_i = sum_j |J_ij| |x_j| the size of the terms of
                       f_i (J from the latest iteration; r = 0 before the
                       first), ... [1e-10] */
  double tol_step;  /* ... and |dx|_inf <= tol_step (1 + |x|_inf) [1e-10] */
  int maxit;        /* iteration limit of cont_newton_solve [50] */
  double min_damp;  /* smallest lambda tried before CONT_EMAXITER [1e-4] */
  double armijo;    /* sufficient-decrease constant c [1e-4] */
  int sparse_band_max; /* sparse problems: band path of the LU for banded
                          J (cont_splu_params.band_max) [32]; 0 = UMFPACK */
} cont_newton_params;

void cont_newton_params_default(cont_newton_params *par);

typedef struct cont_newton cont_newton;

/* E is borrowed (must outlive the solver); par copied (NULL = defaults). */
cont_newton *cont_newton_alloc(cont_eval *E, const cont_newton_params *par);
/* The same, saying why it refused: *status (may be NULL) = CONT_SUCCESS,
 * CONT_EINVAL (E NULL or par not acceptable) or CONT_ENOMEM; *why (may be
 * NULL) = a static one-line text naming the field, "" on success. */
cont_newton *cont_newton_alloc_status(cont_eval *E,
                                      const cont_newton_params *par,
                                      int *status, const char **why);
void cont_newton_free(cont_newton *s);

/* Start from x0 (n) at parameters p (np, copied). Evaluates f(x0). */
int cont_newton_set(cont_newton *s, const double *x0, const double *p);
/* One damped Newton step.  CONT_SUCCESS, CONT_ESING (singular Jacobian),
 * CONT_EMAXITER (no decrease even at min_damp), or an evaluation status. */
int cont_newton_iterate(cont_newton *s);
/* CONT_SUCCESS if converged (both tolerances), CONT_CONTINUE if not,
 * CONT_EINVAL before a successful set. */
int cont_newton_test(const cont_newton *s);

/* Accessors; for s = NULL they return NULL, NAN and 0. */
const double *cont_newton_x(const cont_newton *s);   /* current iterate */
double cont_newton_residual(const cont_newton *s);   /* |f(x)|_inf */
int cont_newton_iters(const cont_newton *s);

/* Where the iteration stands (cont_newton_stop_reason). */
enum {
  CONT_NEWTON_RUNNING = 0,    /* not set yet, or set and not converged */
  CONT_NEWTON_CONVERGED = 1,  /* cont_newton_test says converged */
  CONT_NEWTON_MAXITER = 2,    /* maxit iterations done, not converged */
  CONT_NEWTON_NODECREASE = 3, /* the last iterate found no decrease down to
                                 min_damp (CONT_EMAXITER) */
  CONT_NEWTON_SINGULAR = 4,   /* the last iterate met a singular J */
  CONT_NEWTON_FAILED = 5      /* the last iterate's evaluation failed (or
                                 s = NULL) */
};
int cont_newton_stop_reason(const cont_newton *s);
/* Text of a CONT_NEWTON_* reason; "unknown" for any other value.  Static
 * storage. */
const char *cont_newton_stop_name(int reason);

/* Driver: x (n) in = guess, out = solution.  Returns CONT_SUCCESS,
 * CONT_EMAXITER (no convergence in maxit), CONT_ESING, or an evaluation
 * status.  iters (may be NULL) receives the iteration count. */
int cont_newton_solve(cont_eval *E, double *x, const double *p,
                      const cont_newton_params *par, int *iters);

#ifdef __cplusplus
}
#endif
#endif
