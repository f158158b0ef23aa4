/* cont/cont_problem.h -- the problem an engine user hands to the cont_ engine:
 * a vector field  x' = f(x, p),  x in R^n,  p in R^np,  given by callbacks,
 * plus helpers that evaluate f, its Jacobian, parameter derivatives and the
 * second/third directional derivatives, falling back to finite differences
 * when a callback is not supplied.
 *
 * Callback convention (SUNDIALS): return 0 on success, > 0 for a recoverable
 * failure (e.g. x outside the domain of f: the continuation shrinks its step
 * and retries), < 0 for a fatal failure (the engine stops, keeping what it
 * has computed).  Callbacks must not keep pointers to their arguments.
 *
 * Matrices are dense column-major (entry (i,j) at [i + j*n]) unless stated.
 * Nothing here holds global state; a cont_eval workspace must not be shared
 * by two threads at once (the problem itself may be, if its callbacks are
 * thread-safe). */
#ifndef CONT_PROBLEM_H
#define CONT_PROBLEM_H

#include "cont/cont_sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

/* f(x, p) -> f[n]. */
typedef int (*cont_f_fn)(const double *x, const double *p, double *f,
                         void *user);
/* Dense Jacobian J = df/dx, n x n column-major. */
typedef int (*cont_jac_fn)(const double *x, const double *p, double *J,
                           void *user);
/* Derivative df/dp_k (k = 0..np-1) -> fp[n]. */
typedef int (*cont_fp_fn)(const double *x, const double *p, int k, double *fp,
                          void *user);
/* Sparse Jacobian: write J->colptr, J->rowind, J->val.  J has n = problem n
 * and room for problem.nnz entries.  The pattern must be the same at every
 * call (only the values change). */
typedef int (*cont_jac_sparse_fn)(const double *x, const double *p,
                                  cont_csc *J, void *user);
/* Second directional derivative B(q1,q2) = sum_jk d2f/dx_j dx_k q1_j q2_k
 * (symmetric bilinear form) -> out[n]. */
typedef int (*cont_B_fn)(const double *x, const double *p, const double *q1,
                         const double *q2, double *out, void *user);
/* Third directional derivative C(q1,q2,q3) (symmetric trilinear) -> out[n]. */
typedef int (*cont_C_fn)(const double *x, const double *p, const double *q1,
                         const double *q2, const double *q3, double *out,
                         void *user);

typedef struct {
  int n;                  /* state dimension, >= 1 */
  int np;                 /* number of parameters, >= 1 */
  cont_f_fn f;            /* required */
  cont_jac_fn jac;        /* optional (NULL: finite differences, or the
                             dense copy of jac_sparse if that is given) */
  cont_fp_fn fp;          /* optional (NULL: finite differences) */
  cont_jac_sparse_fn jac_sparse; /* optional; selects the sparse path */
  int nnz;                /* entries of the sparse pattern (with jac_sparse) */
  cont_B_fn B;            /* optional (NULL: finite differences) */
  cont_C_fn C;            /* optional (NULL: finite differences) */
  void *user;             /* passed to every callback */
  /* Optional parameter domain (NULL: unbounded; zero-initialised problems
   * keep central differences everywhere).  p_lo[k] <= p_k <= p_hi[k],
   * k = 0..np-1, -INFINITY / +INFINITY = no bound on that side.  The arrays
   * are not copied: they must outlive every workspace made from P.  Every
   * finite difference in a parameter (f_p without an fp callback, J_p of
   * cont_codim2) switches from the central stencil to the second-order
   * one-sided stencil  F'(p) ~ s [-3 F(p) + 4 F(p + s h) - F(p + 2 s h)]
   * / (2h), s = +1 / -1, when p - h or p + h would leave the domain, so f
   * is never evaluated outside it (cont_problem_param_side). */
  const double *p_lo;
  const double *p_hi;
} cont_problem;

/* Finite-difference steps.  A step for direction/coordinate v at point z is
 * h = step * max(1, |z|_inf) (for the Jacobian, per coordinate:
 * h_j = step * max(1, |x_j|); 1 replaced by x_typ / p_typ if given); directions are normalised to unit length
 * before differencing and the result is rescaled (multilinearity). */
typedef struct {
  double jac_step;   /* Jacobian columns; default 6.0e-6 ~ eps^(1/3) */
  int jac_central;   /* 1 = central differences (error O(h^2), default),
                        0 = forward (O(h), half the f calls) */
  double fp_step;    /* df/dp, central; default 6.0e-6 */
  double B_step;     /* B(q1,q2) by a 4-point central formula on f;
                        default 1.0e-4 ~ eps^(1/4), error ~1e-8 */
  double C_step;     /* C(q1,q2,q3) by an 8-point central formula on f at
                        steps h and 2h, combined by Richardson extrapolation
                        (16 f calls, error O(h^4) + rounding eps/h^3);
                        default 3.0e-3 ~ eps^(1/7), error ~1e-9 relative */
  int BC_from_jac;   /* 1 (default): when the problem has an exact Jacobian
                        (jac or jac_sparse) and no B / C callback, B(q1,q2) =
                        [J(x+h q1) - J(x-h q1)] q2 / 2h (step B_step) and C by
                        the 4-point mixed difference of J q3 at h and 2h with
                        Richardson (step C_step): far less rounding than
                        differences of f when f has large linear terms (e.g.
                        1/h^2 of a discretised Laplacian).  0: always from f. */
  /* Typical sizes (NULL = all 1): the scale of a step is max(|x_j|,
   * x_typ[j]) for Jacobian column j, max(|p_k|, p_typ[k]) for df/dp_k and
   * max(|x|_inf, max_j x_typ[j]) for B and C, instead of max(1, .).  Give
   * them for variables whose features are far below 1 (a fold of width
   * 1e-5 near x = 0): a step of 6e-6 would not resolve it.  Entries > 0;
   * not copied (must outlive the workspace). */
  const double *x_typ;  /* n entries */
  const double *p_typ;  /* np entries */
  /* Step control (default 1; applies when x_typ is NULL, to the central
   * Jacobian columns and to B, the stencils of Jacobians and fold
   * coefficients): the stencil D is evaluated at 2h and h (h the step
   * above); truncation ~ h^2, so |D(2h) - D(h)| estimates it.  If it
   * exceeds 1e-6 |D(h)|_inf + the rounding estimate (~eps max|f| / h, and
   * / h^2 for B from f), h shrinks by 0.5 sqrt(tolerance / estimate),
   * clamped to [1e-3, 0.5], at most 6 times, to no less than 1e-6 of the
   * first h, and only while the estimate falls (else rounding dominates and
   * the best pair is kept); the result is D(h) of the accepted pair, so a
   * stencil accepted at the first h gives the fixed-step value.  The steps thus adapt to features far below the typical size
   * 1 (a fold of curvature scale 1e-5 is located to 1e-6 relative and its
   * fold coefficient to 1e-5 with defaults) at 2x the f calls of the fixed
   * stencil where a balance is made (every B; a Jacobian only now and
   * then, below), more where steps shrink.  0: fixed steps as above.  C and df/dp keep fixed
   * steps.
   * Jacobians reuse their balance: the workspace keeps the accepted step
   * of each column (as a ratio to the default step) and the length L_j
   * over which column j's derivative changes by O(1), estimated from the
   * accepted pair (D(2h) - D(h) ~ 3 h^2 |D| / (2 L^2)).  The next
   * Jacobians take one central stencil per column at the kept ratio (the
   * fixed-step value and f calls where the ratio is 1) while every x_i
   * stays within 0.25 L_i and every p_k within 0.25 max(|p_k|, p_typ[k] or
   * 1) of the point of the balance, for at most 16 Jacobians; then every
   * column is balanced again (cont_eval_get_num_jac_balances counts the
   * balances).  A column whose kept step would now miss its tolerance
   * (the balance's error estimate, scaled by (h / h_balance)^2, above
   * 1e-6 |D(h)|_inf + rounding: its entries shrank, as next to a singular
   * Jacobian) is balanced at once.  A Jacobian may thus depend on the points evaluated before
   * it, within the accuracy of the balance; cont_eval_forget_steps makes
   * the next one balance afresh. */
  int step_control;
} cont_fd_params;

void cont_fd_params_default(cont_fd_params *fd);

/* Returns CONT_SUCCESS if P is well formed (n, np >= 1, f set, nnz >= 1
 * when jac_sparse is set, no NaN bound and p_lo[k] < p_hi[k] where both are
 * given), else CONT_EINVAL. */
int cont_problem_check(const cont_problem *P);
/* NULL if P is well formed, else a static one-line text naming what is not
 * (e.g. "problem: np (number of parameters) must be >= 1"). */
const char *cont_problem_why(const cont_problem *P);
/* NULL if fd suits P (steps finite and > 0, typical sizes finite and > 0),
 * else a static one-line text naming the field. */
const char *cont_fd_params_check(const cont_fd_params *fd,
                                 const cont_problem *P);

/* Which stencil a difference of step h > 0 in parameter k at value pk uses
 * inside P's parameter domain: 0 = central (p +- h inside, or no bounds),
 * +1 = forward one-sided (p, p+h, p+2h), -1 = backward (p, p-h, p-2h).
 * When neither one-sided stencil fits (domain narrower than 2h) the side
 * with more room is returned. */
int cont_problem_param_side(const cont_problem *P, int k, double pk,
                            double h);

/* ---- evaluation workspace ------------------------------------------------ */
typedef struct cont_eval cont_eval;

/* The workspace copies *P and *fd (fd may be NULL: defaults).  It holds the
 * scratch of the finite-difference formulas (n*n doubles for a dense jac,
 * a CSC copy for jac_sparse), so no evaluation below allocates.  NULL on
 * bad input. */
cont_eval *cont_eval_alloc(const cont_problem *P, const cont_fd_params *fd);
/* The same, saying why it refused: *status (may be NULL) = CONT_SUCCESS,
 * CONT_EINVAL (P or fd not acceptable) or CONT_ENOMEM; *why (may be NULL)
 * = a static one-line text naming the offending field (e.g. "problem: f
 * (the vector field) is required"), "" on success. */
cont_eval *cont_eval_alloc_status(const cont_problem *P,
                                  const cont_fd_params *fd, int *status,
                                  const char **why);
void cont_eval_free(cont_eval *E);
/* The workspace's copy of the problem (NULL for E = NULL). */
const cont_problem *cont_eval_problem(const cont_eval *E);

/* Counters since _alloc (as SUNDIALS' CVodeGetNum*): each getter writes
 * *n and returns CONT_SUCCESS, or CONT_EINVAL for E or n NULL.
 *   f_evals      calls of P->f made through E (direct and for differences)
 *   jac_evals    Jacobians formed: cont_eval_jac and cont_eval_jac_sparse
 *                calls, and the Jacobians that B and C from the exact
 *                Jacobian form (one per user jac / jac_sparse call when
 *                the problem has one)
 *   fd_f_evals   the calls of P->f among f_evals that serve a finite
 *                difference (J, df/dp, B, C)
 *   jac_balances difference Jacobians whose steps were balanced afresh
 *                (cont_fd_params step_control) */
int cont_eval_get_num_f_evals(const cont_eval *E, long *n);
int cont_eval_get_num_jac_evals(const cont_eval *E, long *n);
int cont_eval_get_num_fd_f_evals(const cont_eval *E, long *n);
int cont_eval_get_num_jac_balances(const cont_eval *E, long *n);
typedef struct {
  long f_evals, jac_evals, fd_f_evals, jac_balances;
} cont_eval_stats;
/* All four at once; CONT_EINVAL for E or st NULL. */
int cont_eval_get_stats(const cont_eval *E, cont_eval_stats *st);
/* Forget the kept Jacobian steps: the next difference Jacobian balances
 * every column afresh (nothing for E = NULL). */
void cont_eval_forget_steps(cont_eval *E);

/* Each returns CONT_SUCCESS, CONT_ERECOVER (callback > 0), CONT_ECALLBACK
 * (callback < 0), CONT_ENAN (a callback returned 0 with a NaN or Inf in
 * its output) or CONT_EINVAL (E or an array NULL). */
int cont_eval_f(cont_eval *E, const double *x, const double *p, double *f);
/* Dense n x n Jacobian (column-major). */
int cont_eval_jac(cont_eval *E, const double *x, const double *p, double *J);
/* Sparse Jacobian (only with P->jac_sparse; else CONT_EINVAL).  J must have
 * been allocated with cont_csc_alloc(n, P->nnz). */
int cont_eval_jac_sparse(cont_eval *E, const double *x, const double *p,
                         cont_csc *J);
/* df/dp_k. */
int cont_eval_fp(cont_eval *E, const double *x, const double *p, int k,
                 double *fp);
/* B(q1,q2) and C(q1,q2,q3), real arguments. */
int cont_eval_B(cont_eval *E, const double *x, const double *p,
                const double *q1, const double *q2, double *out);
int cont_eval_C(cont_eval *E, const double *x, const double *p,
                const double *q1, const double *q2, const double *q3,
                double *out);
/* Complex arguments by multilinearity: q = qr + i qi; out = outr + i outi.
 * Used for the first Lyapunov coefficient. */
int cont_eval_B_complex(cont_eval *E, const double *x, const double *p,
                        const double *q1r, const double *q1i,
                        const double *q2r, const double *q2i, double *outr,
                        double *outi);
int cont_eval_C_complex(cont_eval *E, const double *x, const double *p,
                        const double *q1r, const double *q1i,
                        const double *q2r, const double *q2i,
                        const double *q3r, const double *q3i, double *outr,
                        double *outi);

#ifdef __cplusplus
}
#endif
#endif
