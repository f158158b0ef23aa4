/* cont/cont_curve.h -- generic pseudo-arclength tracer of a curve
 *     H(y) = 0,   H: R^{N+1} -> R^N,
 * given by callbacks.  Everything above it (equilibrium branches, fold and
 * Hopf curves) is a choice of H.
 *
 * Method (Keller pseudo-arclength; Kuznetsov, Elements of Applied
 * Bifurcation Theory, ch. 10):
 *   predictor   y~ = y_k + h t_k
 *   corrector   Newton on  H(y) = 0,  t_k . (y - y_k) - h = 0, solving the
 *               bordered (N+1)x(N+1) system [DH; t_k^T] with LAPACK dgetrf/
 *               dgetrs, or with a sparse LU (cont_sparse.h) when a sparse
 *               Jacobian hook is given;
 *   tangent     [DH(y_{k+1}); t_k^T] tau = e_{N+1}, t_{k+1} = tau/|tau|
 *               (orientation kept: t_{k+1} . t_k > 0);
 *   step        grown after fast Newton convergence, shrunk after slow
 *               convergence; a step that fails (no convergence, callback
 *               recoverable failure, angle between tangents too large) is
 *               halved and retried from the last accepted point, down to
 *               hmin (then CONT_ESTEP with the residual history kept);
 *               the next step is also capped by the curvature: h
 *               angle_target / alpha, alpha the angle between the last two
 *               tangents.
 *   step control near special points: an accepted trial step is refined
 *               (shrunk and retried) when the test functions (those the
 *               monitor wants at either end of the step) show that it
 *               may have crossed zeros that a sign test at its ends cannot
 *               see: (a) two or more test functions change sign within it
 *               (e.g. a fold and a Hopf test: each is then located in a
 *               step of its own), or (b) for a test function with the same
 *               sign at both ends, the parabola through its values at the
 *               last two accepted points and the trial point has its
 *               extremum inside the step with the opposite sign (an even
 *               number of zeros, e.g. a fold pair narrower than the step).
 *               Down to refine_hmin; a pair of zeros that coincide (a fold
 *               test and a branch-point test at a pitchfork) is accepted
 *               there.
 *
 * Test functions: a user monitor, called at every accepted point and at each
 * location iterate, writes ntf test-function values.  When tf[i] changes sign
 * between two consecutive accepted points (and the monitor left want[i] = 1)
 * the zero is located along the curve by the Illinois variant of regula
 * falsi in the arclength s measured from the previous point: each iterate is
 * corrected onto the curve with Newton at fixed t_k . (y - y_k) = s and every
 * test function is recomputed there.  Located points are handed to the user
 * event callback in order of s and kept for cont_curve_event().
 *
 * API: cont_curve_alloc / _set / _iterate / _test / _free, plus the driver
 * cont_curve_run.  Dense path: no allocation after _alloc; sparse path: only
 * what cont_sparse.h does (bordered pattern once; for a banded DH the band
 * LU with block elimination allocates nothing per factorisation, otherwise
 * UMFPACK's numeric factors; par.sparse_band_max).
 * No global state. */
#ifndef CONT_CURVE_H
#define CONT_CURVE_H

#include "cont/cont_sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One point handed to the monitor / event callbacks.  All pointers are owned
 * by the tracer and valid only during the callback. */
typedef struct {
  int N;               /* number of equations; y and t have N+1 entries */
  const double *y;     /* the point, H(y) = 0 to the Newton tolerance */
  const double *t;     /* unit tangent, oriented along the direction of travel */
  int index;           /* accepted point number (0 = start), -1 while locating */
  double s;            /* arclength from the previous accepted point (0 at start) */
  int newton_iters;    /* corrector iterations used for this point */
  /* Sign and log|.| of det [DH(y); t^T] (branch-point test), from the LU
   * (dense: LAPACK; sparse: cont_splu_det).  det_sign = 0 and log_abs_det =
   * NAN if unavailable. */
  double det_sign;
  double log_abs_det;
  const double *DH;    /* dense path: DH(y), N x (N+1) column-major; else NULL */
  const cont_csc *DHA; /* sparse path: the N x N left block of DH(y); else NULL */
  const double *DHb;   /* sparse path: last column of DH(y) (N); else NULL */
} cont_curve_point;

/* H(y) -> h[N]. */
typedef int (*cont_curve_H_fn)(const double *y, double *h, void *user);
/* Dense DH(y): N x (N+1), column-major, leading dimension N. */
typedef int (*cont_curve_DH_fn)(const double *y, double *DH, void *user);
/* Sparse DH(y) = [A | b]: A is N x N (cont_csc with room for nnz entries,
 * pattern fixed across calls), b = last column (dense, N). */
typedef int (*cont_curve_DHsp_fn)(const double *y, cont_csc *A, double *b,
                                  void *user);
/* Monitor: write tf[0..ntf-1] at pt.  want[] arrives set to 1; set want[i]
 * = 0 to forbid locating a sign change of tf[i] that ends at this point
 * (e.g. a Hopf test changing sign at a neutral saddle).  Return 0 / >0
 * (recoverable: treated as a failed step) / <0 (fatal). */
typedef int (*cont_curve_monitor_fn)(const cont_curve_point *pt, double *tf,
                                     int *want, void *user);
/* Event: the zero of tf[which] was located at pt (status = CONT_SUCCESS),
 * or location failed (status != 0; pt = the corrected location iterate with
 * the smallest |tf[which]| if there was one, else the accepted end of the
 * step: a start point for polishing on an augmented system).
 * tf = all test functions at pt.  Return 0 or <0 (fatal, stops the run). */
typedef int (*cont_curve_event_fn)(const cont_curve_point *pt, int which,
                                   int status, const double *tf, void *user);

typedef struct {
  int N;                       /* >= 1 */
  cont_curve_H_fn H;           /* required */
  cont_curve_DH_fn DH;         /* optional: NULL = central differences of H */
  cont_curve_DHsp_fn DH_sparse;/* optional: selects the sparse path */
  int nnz;                     /* entries of A for DH_sparse */
  int ntf;                     /* number of test functions (>= 0) */
  cont_curve_monitor_fn monitor; /* optional (required if ntf > 0) */
  cont_curve_event_fn event;   /* optional */
  void *user;
} cont_curve_fns;

/* Tolerances and step factors.  Defaults from cont_curve_params_default()
 * in brackets. */
typedef struct {
  double h0;          /* initial step, arclength [1e-2] */
  double hmin;        /* minimum step [1e-9] */
  double hmax;        /* maximum step [0.1]; with hmax_rel_index = k the
                         cap is hmax * max(1, |y_k|) */
  double grow;        /* step factor after a fast corrector [1.5] */
  double shrink;      /* step factor after a slow / failed corrector [0.5] */
  int nit_fast;       /* corrector iterations <= this: grow [3] */
  int nit_slow;       /* corrector iterations >= this: shrink [6] */
  int newton_maxit;   /* corrector iteration limit [10] */
  double tol_res;     /* |H_i(y)| <= tol_res (1 + r_i) for all i, r_i =
                         sum_j |DH_ij| |y_j| the size of the terms of H_i
                         (DH from the latest corrector iterate; r = 0 before
                         any DH is known), ... [1e-10] */
  double tol_step;    /* ... and |dy|_inf <= tol_step (1 + |y|_inf) [1e-10] */
  double max_angle;   /* max angle between consecutive tangents, rad [0.35] */
  int max_points;     /* stop after this many accepted points [2000] */
  double fd_step;     /* central-difference step for DH: h_j = fd_step *
                         max(1, |y_j|) [6e-6] */
  double loc_tol;     /* location: bracket width <= loc_tol * step [1e-13] */
  int loc_maxit;      /* location iteration limit [60] */
  double closed_frac; /* closed curve: the start point lies within
                         closed_frac * len * max(alpha, 0.02) of the last
                         segment (len its length, alpha the angle between
                         its end tangents: the chord of such an arc is at
                         most len alpha / 8 from it, whatever the step
                         size), the curve passes it in the direction it
                         left it (tangents . start tangent > 0), and went
                         at least 3 len away before [0.5] */
  int sparse_band_max; /* sparse path: band LU + block elimination for a
                         DH whose N x N block has bandwidth <= this
                         (cont_splu_params.band_max, cont_sparse.h) [32];
                         0 = always UMFPACK */
  int box_on_edge;    /* 1: a step whose predictor would leave the box
                         (cont_curve_set_box) is replaced by a step onto the
                         edge: the point is corrected with the leaving
                         component held at the edge value (no evaluation
                         beyond the edge in that component), accepted as the
                         last point, and the run stops (CONT_CURVE_BOX); a
                         run starting on an edge and heading out stops at
                         once.  0: stop at the first accepted point outside
                         [0] */
  /* Step control against stepping over special points (see "Step
   * control" above).  A trial step is refined (step times shrink, retried
   * from the last point) while it is suspect and h * shrink >= refine_hmin,
   * at most refine_max times per step; then it is accepted as it is. */
  int hmax_rel_index; /* k >= 0: the maximum step grows with component k,
                         hmax * max(1, |y_k|), so that a branch over many
                         decades of y_k (a parameter from 1e-3 to 1e9) is
                         traced in a few hundred steps; CONT_CURVE_REL_LAST
                         (-2): k = N, the last component (the parameter of
                         an equilibrium branch: the equilibrium tracer's
                         default, cont_equilibrium.h); -1: hmax absolute
                         [-1] */
  int refine;         /* 1: refine suspect steps, 0: never [1] */
  double refine_hmin; /* no refinement below this step [1e-4] */
  int refine_max;     /* refinements per step [24] */
  double angle_target; /* the next step is at most h * angle_target / alpha,
                          alpha the angle between the last two tangents
                          (curvature control of the predictor); 0 = off
                          [0.5 * max_angle = 0.175] */
} cont_curve_params;

void cont_curve_params_default(cont_curve_params *par);

enum { CONT_CURVE_REL_LAST = -2 }; /* hmax_rel_index: the last component */

/* Why a run stopped (cont_curve_stop_reason). */
enum {
  CONT_CURVE_RUNNING = 0,
  CONT_CURVE_MAXPOINTS = 1,
  CONT_CURVE_BOX = 2,       /* a component left its box (cont_curve_set_box) */
  CONT_CURVE_CLOSED = 3,    /* returned to the start point */
  CONT_CURVE_FAILED = 4     /* iterate returned an error (see cont_curve_failure) */
};

/* Diagnostics of the last failure (residual history of the last attempted
 * corrector). Owned by the tracer. */
typedef struct {
  int status;              /* CONT_ status of the failure (0 if none) */
  double h_last;           /* step of the last attempt */
  int nres;                /* number of entries in res[] */
  const double *res;       /* |H|_inf at each corrector iterate of the last attempt */
  const char *what;        /* short text: "step below minimum", ... */
} cont_curve_failure_info;

typedef struct cont_curve cont_curve;

/* fns and par are copied (par may be NULL: defaults).  NULL on bad input. */
cont_curve *cont_curve_alloc(const cont_curve_fns *fns,
                             const cont_curve_params *par);
/* The same, saying why it refused: *status (may be NULL) = CONT_SUCCESS,
 * CONT_EINVAL (bad fns or par) or CONT_ENOMEM; *why (may be NULL) = a
 * static text naming the offending field, "" on success. */
cont_curve *cont_curve_alloc_status(const cont_curve_fns *fns,
                                    const cont_curve_params *par, int *status,
                                    const char **why);
/* NULL if par is acceptable, else a static text naming the field that is
 * not (e.g. "hmax (maximum step) is below h0 (initial step)"). */
const char *cont_curve_params_check(const cont_curve_params *par);
void cont_curve_free(cont_curve *c);

/* Restrict component k of y to [lo, hi]; the run stops (CONT_CURVE_BOX) at
 * the first accepted point outside, or, with par.box_on_edge, at a last
 * point exactly on the edge.  Default: no box. */
int cont_curve_set_box(cont_curve *c, int k, double lo, double hi);

/* Start at y0 (N+1), travelling along dir (N+1, need not be unit or exact).
 * y0 is first corrected onto the curve with dir . (y - y0) = 0 fixed, then
 * the tangent is computed and oriented so that t . dir > 0, the step is
 * reset to h0 and the monitor is called at the start point. */
int cont_curve_set(cont_curve *c, const double *y0, const double *dir);

/* Forget the current curve: _iterate and _test return CONT_EINVAL (and
 * npoints is 0) until the next successful cont_curve_set.  A failed
 * cont_curve_set does this itself, so a failed start never continues the
 * previous curve. */
void cont_curve_reset(cont_curve *c);

/* Compute one accepted point (with step retries), then call the monitor,
 * locate sign changes and call the event callback.  Returns CONT_SUCCESS,
 * or an error (CONT_ESTEP, CONT_ECALLBACK, ...) leaving the last accepted
 * point in place. */
int cont_curve_iterate(cont_curve *c);

/* CONT_CONTINUE to go on, CONT_SUCCESS when a stop condition holds
 * (max points, box, closed curve, failure; reason in
 * cont_curve_stop_reason), CONT_EINVAL before a successful set. */
int cont_curve_test(cont_curve *c);

/* Driver: set, then iterate while test says go on.  Returns CONT_SUCCESS
 * when a stop condition ended the run, else the iterate error. */
int cont_curve_run(cont_curve *c, const double *y0, const double *dir);

/* Accessors (pointers owned by the tracer, valid until the next call). */
const double *cont_curve_y(const cont_curve *c);
const double *cont_curve_tangent(const cont_curve *c);
const double *cont_curve_tf(const cont_curve *c);  /* test functions at y */
int cont_curve_npoints(const cont_curve *c);       /* accepted, incl. start */
double cont_curve_step(const cont_curve *c);
void cont_curve_set_step(cont_curve *c, double h);
int cont_curve_stop_reason(const cont_curve *c);
/* Text for a CONT_CURVE_* stop reason ("maximum number of points", ...);
 * "unknown" for any other value, so curve types that add their own reasons
 * name those first and fall back to this one. Static storage. */
const char *cont_curve_stop_name(int reason);
const cont_curve_failure_info *cont_curve_failure(const cont_curve *c);

/* Arclength weights: w (N+1 entries, each finite and > 0, copied) makes
 * the tracer measure arclength in the norm |v|_W = sqrt(sum_j w_j v_j^2):
 * the pseudo-arclength equation becomes <t_k, y - y_k>_W = h, the tangent
 * is unit in |.|_W (cont_curve_tangent), and the step h, hmax, the angle
 * between tangents, the location's arclength s and the closed-curve test
 * are all in that norm, so consecutive points lie about h apart in |.|_W.
 * Give w_j ~ 1 / (typical size of y_j)^2 for components whose scales
 * differ by decades.  w = NULL (the default) is all 1: the plain Euclidean
 * norm, bit for bit the unweighted tracer.  Takes effect at the next step
 * (call it before cont_curve_set).  CONT_EINVAL for c NULL or an entry not
 * finite and > 0 (the weights are then unchanged). */
int cont_curve_set_weights(cont_curve *c, const double *w);
/* The weights in use (N+1, owned by the tracer), NULL when all 1. */
const double *cont_curve_weights(const cont_curve *c);

/* Counters since _alloc (as SUNDIALS' CVodeGetNum*): each getter writes
 * *n and returns CONT_SUCCESS, or CONT_EINVAL for c or n NULL.
 *   newton_iters     corrector iterations (bordered solves) of every
 *                    corrector run: steps, start, location, _correct
 *   corrector_fails  corrector runs that did not converge (or whose
 *                    evaluation failed)
 *   step_rejections  trial steps not accepted: failed (corrector, angle,
 *                    monitor) or refined near special points, retried
 *                    shorter
 *   steps            accepted steps (cont_curve_iterate successes) */
int cont_curve_get_num_newton_iters(const cont_curve *c, long *n);
int cont_curve_get_num_corrector_fails(const cont_curve *c, long *n);
int cont_curve_get_num_step_rejections(const cont_curve *c, long *n);
int cont_curve_get_num_steps(const cont_curve *c, long *n);
typedef struct {
  long newton_iters, corrector_fails, step_rejections, steps;
} cont_curve_stats;
/* All four at once; CONT_EINVAL for c or st NULL. */
int cont_curve_get_stats(const cont_curve *c, cont_curve_stats *st);

/* Events located during the last iterate (in order of arclength). */
int cont_curve_nevents(const cont_curve *c);
/* Event k: which test function, its status, the located point and tangent
 * (N+1 each, owned by the tracer) and the test functions there. */
int cont_curve_event(const cont_curve *c, int k, int *which, int *status,
                     const double **y, const double **t, const double **tf);

/* Newton-correct an arbitrary y (N+1) onto the curve with the constraint
 * v . (y - anchor) = s; y is overwritten.  For users (e.g. c3's codim-2
 * location) that need a point of the curve at a given position. */
int cont_curve_correct(cont_curve *c, double *y, const double *anchor,
                       const double *v, double s, int *iters);

#ifdef __cplusplus
}
#endif
#endif
