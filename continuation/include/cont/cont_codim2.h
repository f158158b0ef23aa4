/* cont/cont_codim2.h -- two-parameter continuation of fold and Hopf curves of
 * equilibria, and the codimension-2 points on them.
 *
 * A curve lives in y = (x, p[ip1], p[ip2]) in R^{n+2}; the other parameters
 * stay at the values given to cont_curve2_set.  It is traced by the generic
 * pseudo-arclength tracer (cont/cont_curve.h) on a minimally augmented
 * system (Govaerts 2000, ch. 4; Kuznetsov, Elements of Applied Bifurcation
 * Theory, 3rd ed., sec. 10.2.2):
 *
 *   fold curve:  f(x, p) = 0,  g(x, p) = 0,  [J b; c^T 0][v; g] = [0; 1],
 *                J = f_x (n x n);
 *   Hopf curve:  the same with J replaced by the bialternate product
 *                L = 2 J (.) I  (size n(n-1)/2; det L = prod_{i<j}
 *                (lambda_i + lambda_j), so L is singular at a Hopf point and
 *                at a neutral saddle).
 *
 * The borders b, c are reset to the current left/right null vectors after
 * every accepted point (this changes g off the curve, never the curve).
 * Derivatives of g by the adjoint formula g_z = -w^T L_z v, where
 * [L^T c; b^T 0][w; g] = [0; 1]; the x-derivatives use the problem's second
 * derivative B (finite differences of f if not given), the parameter
 * derivatives central differences of J (or of f, if J is not given), made
 * one-sided within one step of an edge of the problem's parameter domain
 * (cont_problem p_lo / p_hi).  With par.curve.box_on_edge a run that
 * reaches the box ends with a point exactly on its edge.
 *
 * Along a Hopf curve kappa = det(Q^T J Q), Q an orthonormal basis of the
 * invariant plane of the pair lambda_i + lambda_j = 0 (read off the null
 * vector of L): kappa = omega^2 > 0 at Hopf points, kappa = -k^2 < 0 at
 * neutral saddles (real pair +-k), so those points are labelled
 * CONT_CD2_NS, never Hopf.  omega = sqrt(kappa) and the first Lyapunov
 * coefficient l1 (Kuznetsov normalisation <q,q> = 1, <p,q> = 1,
 * l1 = Re c1 / omega) are recomputed at every Hopf point.
 *
 * Codim-2 test functions (zeros located along the curve by the tracer):
 *   fold curve:  BT    psi = <w, v> / (|w||v|)        (double zero eigenvalue)
 *                cusp  psi = w^T B(v, v) / (|w||v|^2)  (normal-form a = 0)
 *   Hopf curve:  BT    psi = kappa                     (omega -> 0)
 *                GH    psi = l1                        (only where kappa > 0)
 *   both:        TURN1 / TURN2: the tangent component of p[ip1] / p[ip2]
 *                (extremum of that parameter along the curve).
 * A Hopf curve reaching BT stops there (default, stop reason
 * CONT_CURVE2_STOP_BT) so that the fold curve can be started at the BT
 * point with cont_curve2_handover; with stop_at_bt = 0 it goes on, and its
 * points past BT are labelled neutral saddles.
 *
 * Dense linear algebra (LAPACK) only: every evaluation factors (m+1)^2
 * matrices and the Hopf derivatives cost O(n^2) B evaluations, so this is
 * meant for small n (tens).  No global state; one workspace per thread.
 * Nothing allocates after cont_curve2_alloc. */
#ifndef CONT_CODIM2_H
#define CONT_CODIM2_H

#include <stdio.h>

#include "cont/cont_curve.h"
#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Kind of curve. */
enum { CONT_CURVE2_FOLD = 1, CONT_CURVE2_HOPF = 2 };

/* Point labels.  Regular points of a curve are LP (fold curve), H (Hopf
 * point, kappa > 0) or NS (neutral saddle, kappa <= 0, on a Hopf curve);
 * located special points carry one of the other labels. */
enum {
  CONT_CD2_LP = 1,    /* fold point */
  CONT_CD2_H = 2,     /* Hopf point */
  CONT_CD2_NS = 3,    /* neutral saddle (on the Hopf defining system) */
  CONT_CD2_BT = 4,    /* Bogdanov-Takens */
  CONT_CD2_CUSP = 5,  /* cusp */
  CONT_CD2_GH = 6,    /* generalised Hopf (Bautin), l1 = 0 */
  CONT_CD2_TURN1 = 7, /* extremum of p[ip1] along the curve */
  CONT_CD2_TURN2 = 8  /* extremum of p[ip2] along the curve */
};

/* Short name of a label ("LP", "H", "NS", "BT", "CP", "GH", "TURN1",
 * "TURN2"); "?" for anything else.  Never NULL. */
const char *cont_curve2_label_name(int label);

/* Extra stop reason (besides CONT_CURVE_* of cont_curve.h). */
enum { CONT_CURVE2_STOP_BT = 10, /* Hopf curve reached BT: hand over */
       CONT_CURVE2_STOP_FULL = 11 /* point store full (max_special hit) */ };

typedef struct {
  cont_curve_params curve; /* tracer steps and Newton tolerances
                              [cont_curve_params_default: tol_res 1e-10,
                              h0 1e-2, hmax 0.1, max_points 2000] */
  cont_fd_params fd;       /* finite-difference steps for J, f_p, B, C
                              [cont_fd_params_default] */
  double jp_step;          /* relative difference step for the parameter
                              derivatives of J: h = jp_step * max(1,
                              |p_k|), central, or one-sided O(h^2) where
                              p_k -+ h leaves the problem's parameter
                              domain [1e-4] */
  int stop_at_bt;          /* Hopf curve: 1 = stop at a BT point (hand over
                              to the fold curve) [1]; 0 = continue into
                              the neutral saddles */
  double zero_tol;         /* a test function with |psi| <= zero_tol at the
                              start point (a curve started at a codim-2
                              point) is not located on the first step
                              [1e-7] */
  int max_special;         /* capacity for located points per run [64] */
  double bt_same_tol;      /* cont_curve2_chain: a BT point counts as already
                              followed when a traced fold curve located a BT
                              with |dp1| + |dp2| <= bt_same_tol (1 + |p1| +
                              |p2|) [1e-6] */
} cont_curve2_params;

void cont_curve2_params_default(cont_curve2_params *par);

/* One stored point of a curve (accessor copy; x owned by the workspace,
 * valid until the next cont_curve2_set).  NaN marks "not defined here". */
typedef struct {
  int label;       /* CONT_CD2_* */
  int status;      /* located points: CONT_SUCCESS, or the error of a failed
                      location (point = accepted end of the step) */
  double p1, p2;   /* p[ip1], p[ip2] */
  const double *x; /* state, n entries */
  double tf[4];    /* test functions: fold (bt, cusp, t_p1, t_p2);
                      Hopf (kappa, l1, t_p1, t_p2) */
  double kappa;    /* Hopf curve: omega^2 (Hopf) or -k^2 (neutral saddle) */
  double omega;    /* Hopf curve, kappa > 0: sqrt(kappa) */
  double l1;       /* Hopf curve, kappa > 0: first Lyapunov coefficient */
  double a;        /* fold curve: fold normal-form coefficient <p,B(q,q)>/2,
                      |q| = 1, <p,q> = 1 (diverges at BT) */
  double nf1, nf2; /* BT: normal-form a and b (Kuznetsov sec. 8.4, |q0| = 1,
                      only sign(a b) and a/b are invariant); cusp: nf1 = c =
                      <p, C(q,q,q) + 3 B(q,h2)>/6; else NaN */
} cont_curve2_record;

typedef struct cont_curve2 cont_curve2;

/* Workspace for one curve of the given kind of problem P in the free
 * parameters ip1 != ip2 (0 <= ip < P->np).  The problem is copied; its
 * user data must outlive the workspace.  Hopf curves need n >= 2.  par may
 * be NULL (defaults).  NULL on bad input or no memory. */
cont_curve2 *cont_curve2_alloc(const cont_problem *P, int kind, int ip1,
                               int ip2, const cont_curve2_params *par);
/* The same, saying why it refused: *status (may be NULL) = CONT_SUCCESS,
 * CONT_EINVAL or CONT_ENOMEM; *why (may be NULL) = a static one-line text
 * naming the offending argument or field, "" on success. */
cont_curve2 *cont_curve2_alloc_status(const cont_problem *P, int kind,
                                      int ip1, int ip2,
                                      const cont_curve2_params *par,
                                      int *status, const char **why);
/* NULL if P, the free parameters ip1, ip2 and par (not NULL) are
 * acceptable for a curve of either kind, else a static text naming the
 * first that is not (the problem, par.fd, par.curve included). */
const char *cont_curve2_params_check(const cont_problem *P, int ip1, int ip2,
                                     const cont_curve2_params *par);
void cont_curve2_free(cont_curve2 *W);

/* Stop the run when component k of y = (x, p1, p2) (k = n: p[ip1],
 * k = n+1: p[ip2]) leaves [lo, hi]. */
int cont_curve2_set_box(cont_curve2 *W, int k, double lo, double hi);

/* Start at an approximate fold / Hopf point (x, p) (p: all np parameters).
 * vec (optional, may be NULL) is the right null vector of J (fold, n) or the
 * real and imaginary parts (q_r, q_i) of the Hopf eigenvector (2n); it is
 * used as the initial right border; otherwise both borders come from the
 * singular vectors of L.  The point is first Newton-corrected onto the curve
 * (in the hyperplane through it normal to the estimated tangent), so a
 * point near the curve suffices.  direction = +1 / -1: initially p[ip1]
 * increases / decreases (p[ip2] where the curve is vertical in p[ip1],
 * |t_p1| < 1e-3).  Stored points and located points are cleared. */
int cont_curve2_set(cont_curve2 *W, const double *x, const double *p,
                    const double *vec, int direction);

/* Start a fold curve at the last BT point located on the Hopf curve hopf
 * (same problem, same ip1, ip2).  CONT_EINVAL if there is none. */
int cont_curve2_handover(cont_curve2 *fold, const cont_curve2 *hopf,
                         int direction);

/* One accepted point (with the located special points before it). */
int cont_curve2_iterate(cont_curve2 *W);
/* CONT_CONTINUE to go on, CONT_SUCCESS when a stop condition holds. */
int cont_curve2_test(cont_curve2 *W);
/* set + iterate while test; returns CONT_SUCCESS when a stop condition
 * ended the run, else the error (points computed so far are kept). */
int cont_curve2_run(cont_curve2 *W, const double *x, const double *p,
                    const double *vec, int direction);

/* ---- single points: the curve's corrector, outside a run ---------------
 * The parameters that are not free (all np of them; entries ip1, ip2 are
 * ignored) used by cont_curve2_correct.  cont_curve2_set also sets them. */
int cont_curve2_set_fixed(cont_curve2 *W, const double *p);

/* Newton-correct y = (x, p[ip1], p[ip2]) (n+2 entries, overwritten) onto
 * the curve with the tracer's corrector and tolerances
 * (cont_curve_params tol_res / tol_step / newton_maxit):
 *   fix_k in 0..n+1: with component k held at `value` (y[fix_k] is set to
 *                    value first): e.g. the point of the curve on a box
 *                    edge or on a line p[ip1] = const;
 *   fix_k = -1:      in the hyperplane through y normal to the estimated
 *                    tangent at y (value ignored) -- exactly the
 *                    correction cont_curve2_set applies to a start point.
 * The borders are taken from the singular vectors of L at y for the solve
 * and restored afterwards, and no stored point, special point or run state
 * is touched, so this may be called between iterates or after a run.
 * rec (may be NULL) receives the record of the corrected point, as the
 * stored points have it (label, test functions, kappa/omega/l1 or a;
 * tf[2], tf[3] = tangent components, oriented like cont_curve2_set with
 * direction +1); rec->x points into the workspace, valid until the next
 * cont_curve2_correct.  iters (may be NULL): Newton iterations used.
 * Returns CONT_SUCCESS, CONT_EINVAL (bad argument, non-finite y or value),
 * or the corrector's error (CONT_EMAXITER, CONT_ESING, CONT_ERECOVER, ...;
 * residual history in cont_curve2_failure). */
int cont_curve2_correct(cont_curve2 *W, double *y, int fix_k, double value,
                        cont_curve2_record *rec, int *iters);

/* CONT_CURVE_* or CONT_CURVE2_STOP_*; and the tracer's failure record. */
int cont_curve2_stop_reason(const cont_curve2 *W);
/* Text of a stop reason: CONT_CURVE2_STOP_* here, else the tracer's
 * (cont_curve_stop_name).  Static storage, never NULL. */
const char *cont_curve2_stop_name(int reason);
/* Counters since _alloc of the curve's tracer (cont_curve_get_stats) and
 * of its evaluation workspace (cont_eval_get_stats: f, Jacobians, f calls
 * of differences); either pointer may be NULL, not both.  CONT_EINVAL for
 * W NULL. */
int cont_curve2_get_stats(const cont_curve2 *W, cont_curve_stats *curve,
                          cont_eval_stats *eval);
const cont_curve_failure_info *cont_curve2_failure(const cont_curve2 *W);

/* Stored points in order along the curve: every accepted point and every
 * located special point (in the position where it was found). */
int cont_curve2_npoints(const cont_curve2 *W);
int cont_curve2_point(const cont_curve2 *W, int i, cont_curve2_record *pt);
/* Located special points only (BT, CUSP, GH, TURN1, TURN2). */
int cont_curve2_nspecial(const cont_curve2 *W);
int cont_curve2_special(const cont_curve2 *W, int i, cont_curve2_record *pt);

/* TSV tables in the conventions of cont_io.h ('#' lines naming the format
 * and the columns, one column-header line, %.15g, never nan/inf: "-" for a
 * value that does not apply -- omega and l1 where kappa <= 0 or at BT, the
 * fold coefficient a at BT (it diverges there), kappa/omega/l1 on a fold
 * curve and a on a Hopf curve in the special table, nf1 off BT/CP, nf2 off
 * BT -- and also "-" for a value that applies but is non-finite, named in a
 * "# warning: row R column C: ..." line after the rows; then '#' lines
 * saying why the run stopped and, on failure, the corrector residual
 * history).  Formats "cont-curve2 2" (every stored point) and
 * "cont-special2 2" (located points); layout in cont_io.h.  xnames (n) and
 * pnames (np) may be NULL ("x0".., "p0"..).  CONT_EIO on a write error. */
int cont_curve2_write_tsv(FILE *fp, const cont_curve2 *W,
                          const char *const *xnames, const char *const *pnames);
int cont_curve2_write_special_tsv(FILE *fp, const cont_curve2 *W,
                                  const char *const *xnames,
                                  const char *const *pnames);

/* ---- driver: a curve and every BT hand-over from it ----------------------
 *
 * cont_curve2_chain traces a fold or Hopf curve and, each time a Hopf curve
 * stops at a Bogdanov-Takens point (stop_at_bt = 1, stop reason
 * CONT_CURVE2_STOP_BT), hands over to the fold curve there
 * (cont_curve2_handover) and traces it in both directions away from BT.
 * Fold curves pass through BT points (located, not stopped) and are not
 * handed over to Hopf curves: a Hopf curve cannot start at BT (omega = 0
 * there); start it from a Hopf point.  A BT point already located on a
 * fold curve of the chain (within bt_same_tol) is not handed over again, so
 * a fold curve joining two BT points is traced once.  Curves are kept in
 * the order they were started (breadth first): curve 0 is the start curve
 * (direction +1 or -1), or curves 0 and 1 its two directions (direction 0).
 *
 * Ownership: every curve is a cont_curve2 owned by the chain (read it with
 * the cont_curve2_* accessors and writers above; valid until the next run
 * or _free).  The run allocates the curve workspaces it needs (the chain's
 * only allocations).  No global state. */
typedef struct cont_curve2_chain cont_curve2_chain;

/* Chain for problem P (copied; its user data must outlive the chain) in the
 * free parameters ip1 != ip2, at most max_curves >= 1 curves per run.  par
 * (NULL = defaults) is used for every curve.  NULL on bad input. */
cont_curve2_chain *cont_curve2_chain_alloc(const cont_problem *P, int ip1,
                                           int ip2,
                                           const cont_curve2_params *par,
                                           int max_curves);
/* The same, saying why it refused (as cont_curve2_alloc_status). */
cont_curve2_chain *cont_curve2_chain_alloc_status(
    const cont_problem *P, int ip1, int ip2, const cont_curve2_params *par,
    int max_curves, int *status, const char **why);
void cont_curve2_chain_free(cont_curve2_chain *C);

/* Box for component k of (x, p[ip1], p[ip2]) (as cont_curve2_set_box),
 * applied to every curve of the chain. */
int cont_curve2_chain_set_box(cont_curve2_chain *C, int k, double lo,
                              double hi);

/* Trace the start curve of the given kind (CONT_CURVE2_FOLD / _HOPF) from
 * (x, p, vec) as cont_curve2_run (direction +1 / -1; 0 = both directions)
 * and every hand-over that follows.  Returns CONT_SUCCESS when every curve
 * ended by a stop condition, else the status of the first curve that failed
 * (the other curves are still traced and every point is kept; per-curve
 * statuses from cont_curve2_chain_status). */
int cont_curve2_chain_run(cont_curve2_chain *C, int kind, const double *x,
                          const double *p, const double *vec, int direction);

/* Curves of the last run: count, curve i (NULL if out of range), its kind,
 * the curve it was handed over from (-1 for a start curve), the direction
 * it was started in, and the status its run returned. */
int cont_curve2_chain_ncurves(const cont_curve2_chain *C);
const cont_curve2 *cont_curve2_chain_curve(const cont_curve2_chain *C, int i);
int cont_curve2_chain_kind(const cont_curve2_chain *C, int i);
int cont_curve2_chain_parent(const cont_curve2_chain *C, int i);
int cont_curve2_chain_direction(const cont_curve2_chain *C, int i);
int cont_curve2_chain_status(const cont_curve2_chain *C, int i);
/* 1 if a hand-over was skipped because max_curves curves were traced. */
int cont_curve2_chain_truncated(const cont_curve2_chain *C);

#ifdef __cplusplus
}
#endif
#endif
