/* cont/cont_equilibrium.h -- one-parameter continuation of equilibria
 * f(x, p) = 0 in (x, p_k), with stability, detection and location of folds
 * (LP), branch points (BP) and Hopf points (HB), and branch switching.
 *
 * Built on the generic tracer (cont_curve.h) with H(y) = f(y_0..n-1, p),
 * p_k = y_n, DH = [f_x | f_p_k].  Test functions at every point:
 *   tf[0] fold   t_n, the parameter component of the unit tangent;
 *   tf[1] BP     det [DH; t^T] (scaled by its value at the start point);
 *   tf[2] Hopf   det(2J (.) I) (scaled likewise; for n = 2 it is tr J and a
 *                sign change is only located where det J > 0); n = 1 and
 *                sparse problems: no Hopf test (tf[2] = NAN).
 * A located Hopf zero whose eigenvalue pair with lambda_i + lambda_j ~ 0 is
 * real (lambda, -lambda) is a neutral saddle: it is discarded, not reported.
 * Located folds are polished on the minimally augmented system, Hopf points
 * on (f, det(2J (.) I)), branch points (dense) on the (2n+2) system
 * f + mu psi = 0, DH^T psi = 0, |psi| = 1 (cont_codim1.h), then eigenvalues,
 * omega, l1 and the fold coefficient a are computed.
 *
 * Every accepted point and every special point is kept (rows of the branch
 * table, in order of arclength; the row storage grows by doubling); when the
 * run fails the rows so far stay and cont_eq_failure() says why (cont_io.h
 * writes both).
 *
 * Limits: on the sparse path (problem with jac_sparse) folds and branch
 * points are detected and folds polished, but there is no Hopf test, no
 * l1 and no branch switching (all need dense eigenvectors or an SVD);
 * stability counts only the nev eigenvalues ARPACK returns nearest sigma;
 * branch points are located (bordered determinant) but not polished.
 * Arclength is the plain Euclidean norm in (x, p_k); the maximum step is
 * relative to the parameter, curve.hmax * max(1, |p_k|) (curve.hmax_rel_index
 * = n by default here; -1 = absolute), so a branch over many decades of p_k
 * is traced in a few hundred steps; residuals are tested relative to the size of the terms of
 * f (cont_curve.h tol_res). */
#ifndef CONT_EQUILIBRIUM_H
#define CONT_EQUILIBRIUM_H

#include <stdio.h>

#include "cont/cont_codim1.h"
#include "cont/cont_curve.h"
#include "cont/cont_eig.h"
#include "cont/cont_newton.h"
#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Special-point types (also the row labels of the branch table). */
enum {
  CONT_SP_NONE = 0,
  CONT_SP_FOLD = 1,   /* "LP" */
  CONT_SP_BP = 2,     /* "BP" */
  CONT_SP_HOPF = 3,   /* "HB" */
  CONT_SP_START = 4,  /* "EP" first point */
  CONT_SP_END = 5,    /* "EP" last point (after the run ended) */
  CONT_SP_USER = 6    /* "UZ" zero of a user test function */
};
/* Two-letter label of a type ("", "LP", "BP", "HB", "EP", "UZ"). */
const char *cont_sp_label(int type);

enum { CONT_EQ_NTF = 3 }; /* number of test functions per row */

typedef struct {
  cont_curve_params curve;     /* tracer (cont_curve_params_default) */
  cont_newton_params newton;   /* initial fixed point at p0 */
  cont_eig_params eig;         /* stability count */
  cont_codim1_params codim1;   /* polishing, l1 */
  int detect_fold;             /* [1] */
  int detect_bp;               /* [1] */
  int detect_hopf;             /* [1] */
  int stability;               /* eigenvalues at every row [1] */
  int polish;                  /* polish located LP / HB / BP (dense) [1] */
} cont_eq_params;

void cont_eq_params_default(cont_eq_params *par);

/* One row of the branch table (pointers owned by the branch, valid until
 * the next cont_eq_iterate / _set / _set_along / _free: the row storage
 * grows by reallocation). */
typedef struct {
  const double *x;   /* n */
  const double *p;   /* np */
  int nunstable;     /* -1 if not computed */
  double tf[CONT_EQ_NTF];
  int type;          /* CONT_SP_* (NONE for regular points) */
  int special;       /* index into the special points, -1 if none */
} cont_eq_row;

/* One special point.  x, p, t, ev_re, ev_im are owned by the branch and
 * stay valid until the next cont_eq_set / cont_eq_set_along /
 * cont_eq_set_user_functions / cont_eq_free (each special point has its own
 * storage; later iterates do not move it). */
typedef struct {
  int type;          /* CONT_SP_FOLD / BP / HOPF */
  int status;        /* CONT_SUCCESS, or the status of the first stage that
                        failed: location, polish, then l1 (HB) or a (LP);
                        the point is then the best approximation so far and
                        the missing coefficients are NAN */
  int row;           /* its row in the branch table */
  const double *x;   /* n */
  const double *p;   /* np */
  const double *t;   /* n + 1: branch tangent at the point */
  int neig;          /* eigenvalues stored (n dense, nev sparse) */
  const double *ev_re, *ev_im;
  double omega;      /* HB: imaginary part; else NAN */
  double l1;         /* HB: first Lyapunov coefficient; else NAN */
  double a;          /* LP: fold coefficient; else NAN */
  int polish_iters;  /* -1 if not polished */
  int user_index;    /* UZ: which user test function (0-based); else -1 */
} cont_eq_special;

typedef struct cont_eq cont_eq;

/* Continue in parameter k (0 <= k < np).  E borrowed; par copied (NULL =
 * defaults; on the sparse path eig.nev is reduced to n - 2 if larger, and
 * n >= 3 is needed).  NULL on bad input. */
cont_eq *cont_eq_alloc(cont_eval *E, int k, const cont_eq_params *par);
/* The same, saying why it refused: *status (may be NULL) = CONT_SUCCESS,
 * CONT_EINVAL or CONT_ENOMEM; *why (may be NULL) = a static text naming
 * the offending argument or field (e.g. "hmax (maximum step) is below h0
 * (initial step)"), "" on success. */
cont_eq *cont_eq_alloc_status(cont_eval *E, int k, const cont_eq_params *par,
                              int *status, const char **why);
void cont_eq_free(cont_eq *b);

/* Stop when p_k leaves [lo, hi]. */
int cont_eq_set_pbox(cont_eq *b, double lo, double hi);

/* User test functions (like AUTO's user functions / UZ points): g(x, p)
 * writes nuser values g[0..nuser-1]; return 0, > 0 (recoverable: the step
 * is retried shorter) or < 0 (fatal).  A sign change of g[i] between two
 * accepted points is located on the branch (regula falsi, as the built-in
 * test functions) and reported as a special point of type CONT_SP_USER
 * ("UZ") with user_index = i, status 0 when located (no polish: the point
 * is the located one, to the tracer's loc_tol).  Rebuilds the tracer (the
 * box and parameters are kept), so it clears the branch; nuser = 0 removes
 * the functions.  The values are not stored in the rows. */
typedef int (*cont_eq_user_fn)(const double *x, const double *p, double *g,
                               void *data);
int cont_eq_set_user_functions(cont_eq *b, int nuser, cont_eq_user_fn fn,
                               void *data);

/* Start: damped Newton (cont_newton.h) at fixed p0 from the guess x0, then
 * travel so that p_k increases (dir = +1) or decreases (dir = -1); the
 * start must not be a fold (there the tangent has no p_k component: use
 * cont_eq_set_along).  Clears previous rows and special points. */
int cont_eq_set(cont_eq *b, const double *x0, const double *p0, double dir);
/* Start on the curve through (x0, p0) travelling along the vector d (n+1,
 * in (x, p_k)), from the point (x0, p0) + offset d (corrected onto the curve
 * with d . (y - y_start) = 0).  This is how branch switching starts:
 * d from cont_eq_switch_direction. */
int cont_eq_set_along(cont_eq *b, const double *x0, const double *p0,
                      const double *d, double offset);
/* The other branch's direction at special point s (a BP of this branch). */
int cont_eq_switch_direction(cont_eq *b, int s, double *d);

int cont_eq_iterate(cont_eq *b);
int cont_eq_test(cont_eq *b);    /* CONT_CONTINUE go on, CONT_SUCCESS stop */
/* Driver: set + iterate until a stop condition or an error. */
int cont_eq_run(cont_eq *b, const double *x0, const double *p0, double dir);

int cont_eq_nrows(const cont_eq *b);
int cont_eq_get_row(const cont_eq *b, int i, cont_eq_row *row);
int cont_eq_nspecial(const cont_eq *b);
int cont_eq_get_special(const cont_eq *b, int s, cont_eq_special *sp);
/* Neutral saddles found and discarded (diagnostics). */
int cont_eq_nneutral(const cont_eq *b);

int cont_eq_dim(const cont_eq *b);        /* n */
/* 1 if test function j (0 fold, 1 BP, 2 Hopf) is computed on this branch,
 * 0 if it does not apply (Hopf: n = 1, sparse problems, detect_hopf = 0);
 * there the row value is NAN and the TSV writers print "-". */
int cont_eq_tf_defined(const cont_eq *b, int j);
int cont_eq_nparams(const cont_eq *b);    /* np */
int cont_eq_param_index(const cont_eq *b);/* k */
/* Why the last run stopped (CONT_CURVE_* of cont_curve.h) and diagnostics. */
int cont_eq_stop_reason(const cont_eq *b);
const cont_curve_failure_info *cont_eq_failure(const cont_eq *b);
/* Text of a stop reason: the branch's reasons are the tracer's, so this is
 * cont_curve_stop_name.  Static storage, never NULL. */
const char *cont_eq_stop_name(int reason);
/* Counters (cont_curve_get_stats of the tracer since the branch's last
 * tracer was built, cont_eval_get_stats of E since its _alloc: E may be
 * shared with other users); either pointer may be NULL, not both.
 * CONT_EINVAL for b NULL. */
int cont_eq_get_stats(const cont_eq *b, cont_curve_stats *curve,
                      cont_eval_stats *eval);
/* The underlying tracer (e.g. to change its step or set arclength weights
 * with cont_curve_set_weights; cont_eq_set_user_functions builds a new
 * tracer, which starts with no weights). */
cont_curve *cont_eq_curve(cont_eq *b);

#ifdef __cplusplus
}
#endif
#endif
