/* vesflow/boundary.h -- the curves that bound the tank-treading region in a
 * parameter plane, by two-parameter continuation (docs/model.md
 * sections 5-6; the paper's "linear stability analysis" paragraph, Fig. 4).
 *
 * Planes.  VF_BD_PLANE_ETA_IN: (eta_in*, shear) at the base eta_mb*;
 * VF_BD_PLANE_ETA_MB: (eta_mb*, shear) at the base eta_in*.  Below, "visc"
 * is the plane's viscosity and u = ln(shear) is the second coordinate (the
 * curves are traced in ln shear, the paper's log axis).
 *
 * Curves (state x = (s, theta), s = sqrt(alpha_max - alpha_D), the regular
 * coordinate of model.h).  The fold (det J = 0) and Hopf (tr J = 0) curves
 * are the engine's two-parameter curves, cont/cont_codim2.h (minimally
 * augmented systems, the engine's corrector, step control and location of
 * codim-2 points), in the free parameters (ln shear, visc) of the model's
 * cont_problem (vesflow/problem.h, shear logarithmic: the paper's log
 * axis), with two changes made by src/boundary_problem.c:
 *   - the field is divided by the shear (f / shear; the curves are
 *     unchanged, but residuals and J are O(1) up to shear 1e6, so the
 *     engine's absolute Newton tolerance means the same along a curve);
 *   - the model's domain visc >= 0 is the engine's parameter domain
 *     (cont_problem p_lo): the engine's differences in the viscosity turn
 *     one-sided next to visc = 0 (the eta_mb plane starts there), so the
 *     model is never evaluated at a negative viscosity.
 * Hopf curves are continued through BT (stop_at_bt = 0): the part with
 * det J < 0 is neutral saddles (real eigenvalues +-k), labelled
 * VF_BD_LABEL_NEUTRAL, never Hopf.
 *
 * Codim-2 points are the engine's located points (test functions of
 * cont_codim2.h): BT (on both curves), cusp (fold curve; its normalised
 * normal-form coefficient w^T B(v,v) / (|w| |v|^2) of f / shear is the `a`
 * column), GH (l1 = 0 where det J > 0; l1 is the engine's first Lyapunov
 * coefficient, invariant under the division by the shear).  The engine's
 * TURN points are not stored.
 *
 * Box edges and seed lines.  The engine ends a curve ON the box edge (its
 * tracer's box_on_edge: the last step is corrected with the leaving
 * coordinate held at the edge value), and the model is never evaluated at
 * a negative viscosity (the engine's parameter domain visc >= 0 makes its
 * parameter derivatives one-sided there).  The point on each seed line a
 * curve crosses (for the dedup of seeds) is corrected onto the curve by the
 * engine's corrector (cont_curve2_correct) with ln shear held at the line,
 * from the chord between the neighbouring points; the same corrector
 * polishes seeds onto their seed line and, in the hyperplane normal to the
 * tangent, the TS bisection points.  cross_tol and cross_maxit apply to the
 * crossing system below only.
 *
 * Crossings: two curves (or two branches of one curve) that cross in the
 * parameter plane at two DIFFERENT fixed points are located as a polyline
 * intersection and polished by Newton on the 6x6 system
 *   f(x1) = 0, T_A(x1) = 0, f(x2) = 0, T_B(x2) = 0   in (x1, x2, visc, u)
 * (T = det J / shear^2 or tr J / shear: for n = 2 these are the fold and
 * Hopf test functions in closed form; the engine has no crossing system).
 *
 * Seeds.  Curves are started from codim-1 points found independently of the
 * continuation on seed_lines shear values (log-spaced over the range, both
 * ends included), by one of two methods:
 *   VF_BD_SEED_MANIFOLD (default): at fixed shear, the fixed points form a
 *     curve that is a graph over the shape s: sin 2theta = c F'/shear
 *     (c = 3/(16 pi V*)) does not involve the viscosities, and then
 *     cos 2theta = 1/B(visc) is solved for the viscosity in closed form
 *     (docs/model.md sections 4-5).  The graph visc(s) is sampled on
 *     seed_samples points of (0, s_edge_frac s_max] and bisected wherever
 *     theta or visc jump (manifold_dtheta, manifold_dvisc), so steep parts
 *     (small shear, where theta(s) is nearly vertical at the prolate shape)
 *     are resolved.  Folds are the extrema of visc(s) (there det J = 0),
 *     Hopf points the sign changes of tr J with det J > 0.
 *   VF_BD_SEED_FINDER: the viscosity range is sampled at seed_samples
 *     points with the all-fixed-points finder (fixed_points.h); a change of
 *     the number of fixed points brackets a fold, a change of the trace sign
 *     of a fixed point with det J > 0 a Hopf point; each is bisected to
 *     bisect_tol.  About 10x slower; kept as an independent check.
 * Every curve is also started at the BT points found on the curves of the
 * other kind.  Each seed is Newton-corrected onto its curve at fixed shear
 * and continued in both directions until it leaves the box (it is then
 * ended exactly on the box edge), closes, or fails.  A seed lying on a
 * curve already traced (it is met as a located crossing of that seed line)
 * is not traced again.  A closed curve that crosses none of the seed lines and
 * lies wholly between two of them is not found: the number of seed lines is a
 * parameter.
 *
 * Classification.  Each curve is cut at its codim-2 points and crossings
 * into segments; on each segment the all-fixed-points finder is called at
 * one interior point to count the OTHER stable fixed points (those farther
 * than own_tol from the bifurcating one).  A segment bounds the
 * tank-treading region (boundary = 1) when the bifurcating fixed point is
 * stable on one side (fold: tr J < 0, a stable node merges with a saddle;
 * Hopf: det J > 0) and no other stable fixed point exists; it bounds the
 * region of two (or more) coexisting stable fixed points (bistable_edge =
 * 1) when the bifurcating fixed point is stable on one side and at least
 * one other stable fixed point exists.  Fold segments on the boundary are
 * labelled by the inclination of the merging pair (the paper's wording):
 * theta >= -theta0_tol "theta ~ 0", theta < -theta0_tol "theta < 0".  What lies
 * beyond a fold is decided by dynamics, not by theta: with classify_outside
 * the attractor just outside each fold point of the boundary is found by
 * direct integration (classify.h, from the fold point, at the viscosity
 * offset by outside_dvisc to the side with fewer fixed points), and where it
 * changes between tumbling and swinging a VF_BD_SP_TS point is located by
 * bisection along the curve (in this model the saddle-node leads to
 * tumbling at small shear and to swinging above the TS point, at nearly the
 * same theta).  The TS point is recorded where its class was read: visc
 * and shear are those of the integration (the fold's viscosity offset by
 * outside_dvisc), alpha and theta those of the fold point it starts from
 * (status VF_EUNDECIDED if the outside side could not be told there).  A
 * special point at which the boundary flag of a curve changes is marked
 * as a boundary switch.
 *
 * TS line.  With ts_curve the tumbling-to-swinging line of the exact flow
 * (vesflow/tsconnect.h: the connection W^u(S+) = W^s(S-) at alpha_D = 0,
 * no reset level) is seeded by vf_tsc_seed (41 viscosities from visc_hi
 * down, 40 shears each, as `vesflow tsline`) and continued by
 * vf_tsc_curve in both directions in the box (vf_tsc_curve_params
 * defaults for the steps) after the fold and Hopf curves, and stored as
 * one more curve: kind VF_BD_TSLINE, label VF_BD_LABEL_TSLINE, its points
 * (visc, shear) on the line; no fixed point of the tank-treading family
 * lies on it, so alpha = 0, s = s_max (the saddles' alpha_D = 0), theta,
 * trace, det, the eigenvalues, boundary, bistable_edge are 0, l1 and a
 * NAN (not defined), n_other_stable and outside -1.  Its ends are VF_BD_SP_END points (stop
 * VF_BD_STOP_BOX on the box edge, VF_BD_STOP_UNDEFINED where it meets the
 * tank-treading boundary); it takes no part in crossings and
 * classification.  No line in the box: no curve.
 *
 * Failures.  A curve whose continuation fails keeps its points; its stop
 * reason is VF_BD_STOP_FAILED with the engine's status (mapped by
 * vf_status_from_cont) and message, and vf_bd_curve_failure gives the
 * engine's record (status, stop reason, residual, step) with the last good
 * point, the curve's point at that end.  Nothing non-finite is stored.
 *
 * Ownership and threads.  The workspace borrows the shape table (which must
 * outlive it), owns its model, finder, problem adapter and tracers (with
 * ts_curve also the TS line's workspaces, vf_tsc_alloc on its model), and
 * allocates everything in vf_bd_alloc (the engine's curve workspaces
 * allocate nothing afterwards).  One thread per workspace. */
#ifndef VESFLOW_BOUNDARY_H
#define VESFLOW_BOUNDARY_H

#include <stddef.h>

#include "cont/cont_curve.h"
#include "cont/cont_problem.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  VF_BD_PLANE_ETA_IN = 0, /* (eta_in*, shear) at fixed eta_mb* */
  VF_BD_PLANE_ETA_MB = 1  /* (eta_mb*, shear) at fixed eta_in* */
} vf_bd_plane;

typedef enum {
  VF_BD_FOLD = 1,  /* det J = 0 */
  VF_BD_HOPF = 2,  /* tr J = 0 */
  VF_BD_TSLINE = 3 /* the exact tumbling-to-swinging line (ts_curve) */
} vf_bd_kind;

/* How the seeds are found (see "Seeds"). */
typedef enum {
  VF_BD_SEED_MANIFOLD = 0,
  VF_BD_SEED_FINDER = 1
} vf_bd_seed_method;

/* Segment labels of curve points. */
typedef enum {
  VF_BD_LABEL_SN_THETA0 = 1,   /* fold on the TT boundary, theta ~ 0 */
  VF_BD_LABEL_SN_THETANEG = 2, /* fold on the TT boundary, theta < 0 */
  VF_BD_LABEL_SN_INNER = 3,    /* fold not bounding the TT region */
  VF_BD_LABEL_HOPF_SUPER = 4,  /* Hopf on the TT boundary, l1 < 0 */
  VF_BD_LABEL_HOPF_SUB = 5,    /* Hopf on the TT boundary, l1 > 0 */
  VF_BD_LABEL_HOPF_INNER = 6,  /* Hopf not bounding the TT region */
  VF_BD_LABEL_NEUTRAL = 7,     /* tr J = 0 with det J < 0: neutral saddle */
  VF_BD_LABEL_TSLINE = 8       /* a point of the tumbling-to-swinging line */
} vf_bd_label;

/* "sn-theta0", "sn-theta-neg", "sn-inner", "hopf-super", "hopf-sub",
 * "hopf-inner", "neutral-saddle", "ts-line"; "?" otherwise.  Never NULL. */
const char *vf_bd_label_name(int label);

typedef enum {
  VF_BD_SP_BT = 1,    /* Bogdanov-Takens (fold curve meets Hopf curve) */
  VF_BD_SP_CUSP = 2,  /* cusp of a fold curve */
  VF_BD_SP_GH = 3,    /* generalised Hopf (l1 = 0) */
  VF_BD_SP_CROSS = 4, /* two curves cross at different fixed points */
  VF_BD_SP_END = 5,   /* end of a curve (box edge, closed, or failure) */
  VF_BD_SP_TS = 6     /* on a fold segment of the boundary, the attractor
                         just outside changes between tumbling and swinging
                         (classify_outside only; located to ts_tol) */
} vf_bd_sp_type;

/* "BT", "CP", "GH", "X", "END", "TS"; "?" otherwise. */
const char *vf_bd_sp_name(int type);

typedef enum {
  VF_BD_STOP_BOX = 1,    /* left the box (last point on its edge) */
  VF_BD_STOP_CLOSED = 2, /* returned to its start */
  VF_BD_STOP_MAXPTS = 3, /* max_curve_points reached */
  VF_BD_STOP_FAILED = 4, /* continuation failed (status, message) */
  VF_BD_STOP_UNDEFINED = 5 /* TS line: the connection is undefined beyond
                              (it has met the tank-treading boundary,
                              VF_TSC_STOP_UNDEFINED of tsconnect.h) */
} vf_bd_stop;

/* Text of a vf_bd_stop ("box edge", "closed", "max points", "FAILED", ...);
 * "?" for any other value.  Static storage, never NULL. */
const char *vf_bd_curve_stop_name(int stop);

/* Every tolerance, count and step of the computation.  Defaults
 * (vf_bd_params_default) in brackets. */
typedef struct {
  double shear_lo, shear_hi;   /* shear range, 0 < lo < hi [0.1, 100] */
  double visc_lo, visc_hi;     /* viscosity range, 0 <= lo < hi [0, 10] */
  size_t seed_lines;           /* shear lines searched for seeds, >= 2 [7] */
  int seed_method;             /* VF_BD_SEED_MANIFOLD [default] or
                                  VF_BD_SEED_FINDER (see "Seeds") */
  size_t seed_samples;         /* finder: viscosity samples per line;
                                  manifold: initial s samples per line
                                  (then refined); >= 3 [60] */
  double manifold_dtheta;      /* manifold: refine where theta changes by more
                                  than this between samples [0.02] */
  double manifold_dvisc;       /* manifold: ... or the viscosity by more than
                                  this times the range [0.01] */
  size_t manifold_max_samples; /* manifold: samples per line [20000] */
  double bisect_tol;           /* seed bracket width in visc, relative to
                                  max(1, visc) [1e-6] (the tracer corrects) */
  double own_tol;              /* fixed points within this distance in
                                  (s, theta) of the bifurcating one are it
                                  [1e-4] */
  double theta0_tol;           /* fold on the boundary with theta >=
                                  -theta0_tol is "theta ~ 0" [0.05] */
  double s_edge_frac;          /* curves stop at s = s_edge_frac s_max (the
                                  oblate end alpha_D -> 0, where B diverges)
                                  [0.98] */
  double jac_step;             /* relative difference step of the
                                  engine's parameter derivatives of J
                                  (cont_curve2_params.jp_step; central, or
                                  one-sided near visc = 0) [1e-6] */
  double cross_tol;            /* Newton tolerance of crossings ("Box
                                  edges": not of the edge / seed-line
                                  points, which use the engine's
                                  corrector tolerances) [1e-12] */
  int cross_maxit;             /* [30] */
  double cross_fd_step;        /* relative central-difference step of the
                                  crossing Jacobian [1e-7] */
  double same_point_tol;       /* polyline intersections whose two fixed
                                  points are closer than this in (s, theta)
                                  are the same point (a tangency, BT), not a
                                  crossing [1e-3] */
  double dedup_tol;            /* a seed within this (visc relative to
                                  max(1, visc); s, theta absolute) of a
                                  located crossing of its seed line lies on a
                                  traced curve [1e-5] */
  double hyperbolic_tol;       /* det J <= this |J|_F^2 counts as zero: no l1
                                  there (the BT point, l1 ~ 1/omega); also
                                  vf_fp_classify's tolerance [1e-12] */
  size_t max_curves;           /* [32] */
  size_t max_curve_points;     /* per curve, both directions together [4000] */
  size_t max_special;          /* [256] */
  int classify_outside;        /* 1: on fold segments of the boundary, find
                                  the attractor just outside by direct
                                  integration (classify.h) and locate where
                                  it changes between tumbling and swinging
                                  (VF_BD_SP_TS points); slow (~0.3 s per
                                  integration) [0] */
  double outside_dvisc;        /* "just outside": visc offset relative to
                                  max(1, visc) [5e-3] */
  size_t outside_stride;       /* integrate at every this-th boundary point,
                                  then bisect between differing ones [8] */
  double ts_tol;               /* TS location tolerance in ln shear [1e-3] */
  int ts_curve;                /* 1: also continue the exact
                                  tumbling-to-swinging line of the plane
                                  (see "TS line") and store it as a curve of
                                  kind VF_BD_TSLINE [0] */
  cont_curve_params curve;     /* the engine's tracer (cont_curve2_params
                                  .curve); defaults of
                                  cont_curve_params_default except h0 =
                                  0.02, hmax = 0.08, tol_res = 1e-12,
                                  tol_step = 1e-10, max_points = 2000 per
                                  direction */
} vf_bd_params;

void vf_bd_params_default(vf_bd_params *p);
/* The defaults of a plane: vf_bd_params_default with the viscosity range
 * of the paper's Fig. 4 in that plane, eta_in* in [1, 10] (visc_lo = 1)
 * for VF_BD_PLANE_ETA_IN, eta_mb* in [0, 10] for VF_BD_PLANE_ETA_MB.
 * vf_bd_alloc with p = NULL uses these. */
void vf_bd_params_plane_default(vf_bd_params *p, vf_bd_plane plane);
/* VF_SUCCESS or VF_EINVAL (msg names the field). */
int vf_bd_params_check(const vf_bd_params *p, char *msg, size_t msglen);

/* One point of a curve. */
typedef struct {
  int curve; /* curve index */
  vf_bd_kind kind;
  int label;          /* vf_bd_label */
  int boundary;       /* 1 if this segment bounds the tank-treading region */
  int bistable_edge;  /* 1 if it bounds the region of two stable fixed pts */
  int n_other_stable; /* stable fixed points other than the bifurcating one */
  int special;        /* the special point at this point (the last one
                         listed there, crossings and ends excepted: those
                         lie between points or are the ends), -1 for
                         regular; filled by vf_bd_finish */
  double visc, shear; /* plane coordinates */
  double alpha, theta, s;      /* the bifurcating fixed point */
  double trace, det;           /* of J (unscaled, reduced time units) */
  double eig_re[2], eig_im[2]; /* eigenvalues (eig_im[0] >= 0) */
  double l1;   /* Hopf (det > 0): first Lyapunov coefficient (0 is a
                  value: GH); NAN where not defined (fold points, det J
                  <= hyperbolic_tol |J|_F^2: BT, neutral saddles) or not
                  computable */
  double a;    /* fold: normal-form coefficient (normalised); NAN on Hopf
                  points and where not computable (at BT) */
  int outside; /* fold on the boundary with classify_outside: the
                  attractor just outside (vf_attractor_kind of
                  classify.h: 2 tumbling, 3 swinging with resets,
                  4 smooth swinging, 0 undecided); -1 not computed */
} vf_bd_point;

/* One special point.  For a crossing, curve2 and (alpha2, theta2) describe
 * the other curve's fixed point; otherwise curve2 = -1 and alpha2 = alpha,
 * theta2 = theta. */
typedef struct {
  int type; /* vf_bd_sp_type */
  int curve, curve2;
  int point;           /* index of the point on `curve` */
  int status;          /* VF_SUCCESS, or why location / polish failed */
  int boundary_switch; /* 1 if the TT boundary passes from one curve (or
                          segment kind) to another here */
  double visc, shear;
  double alpha, theta, alpha2, theta2;
} vf_bd_special;

/* Summary of one curve. */
typedef struct {
  vf_bd_kind kind;
  size_t first, npoints; /* its points: vf_bd_point(w, c, 0..npoints-1) */
  int stop[2];           /* vf_bd_stop at the two ends (backward, forward) */
  int status[2];         /* VF_SUCCESS or the failure status at each end
                            (the engine's, by vf_status_from_cont; the full
                            record: vf_bd_curve_failure) */
  char message[2][96];   /* failure reason ("" if none) */
} vf_bd_curve;

typedef struct vf_bd_workspace vf_bd_workspace;

/* Allocate for a table (borrowed) with base parameters *base (vstar, f3 and
 * the viscosity that is fixed in the plane are used; validated with
 * vf_params_check), the plane, and params p (NULL = the plane's defaults,
 * vf_bd_params_plane_default).  NULL and
 * *status = VF_EINVAL / VF_ENOMEM on failure (msg, if non-NULL, says why). */
vf_bd_workspace *vf_bd_alloc(const vf_shape_table *table, const vf_params *base,
                             vf_bd_plane plane, const vf_bd_params *p,
                             int *status, char *msg, size_t msglen);
void vf_bd_free(vf_bd_workspace *w);

/* set / iterate / test.  vf_bd_set clears previous results and finds the
 * seeds; vf_bd_iterate traces the next untraced seed (both directions);
 * vf_bd_test returns VF_CONTINUE while seeds remain, VF_SUCCESS when
 * every seed is traced.
 * vf_bd_finish locates crossings and classifies the segments.
 * Each returns VF_SUCCESS or a status (VF_ENOMEM if a capacity was hit:
 * VF_EFAILED with the message in vf_bd_message).  A failing curve is not an
 * error of vf_bd_iterate: it is recorded in the curve's stop reason. */
int vf_bd_set(vf_bd_workspace *w);
int vf_bd_iterate(vf_bd_workspace *w);
int vf_bd_test(const vf_bd_workspace *w);
int vf_bd_finish(vf_bd_workspace *w);
/* Driver: set, iterate while test, finish. */
int vf_bd_run(vf_bd_workspace *w);

/* Results (valid until the next vf_bd_set). */
size_t vf_bd_nseeds(const vf_bd_workspace *w);
/* Seeds that could not be Newton-corrected onto their curve (not traced;
 * a curve met only by such seeds is missing: the command warns). */
size_t vf_bd_nseed_failures(const vf_bd_workspace *w);
size_t vf_bd_ncurves(const vf_bd_workspace *w);
const vf_bd_curve *vf_bd_get_curve(const vf_bd_workspace *w, size_t c);
/* Point i of curve c (NULL if out of range). */
const vf_bd_point *vf_bd_get_point(const vf_bd_workspace *w, size_t c,
                                   size_t i);
/* The failure record of end `end` (0 first point, 1 last) of curve c:
 * status VF_SUCCESS if that end did not fail; else the engine's status,
 * stop reason, residual and step at the failure (vesflow/status.h), and
 * the last good point (param = visc, shear; alpha, theta, s), the curve's
 * point at that end.  NULL if out of range. */
const vf_failure *vf_bd_curve_failure(const vf_bd_workspace *w, size_t c,
                                      int end);
size_t vf_bd_nspecial(const vf_bd_workspace *w);
const vf_bd_special *vf_bd_get_special(const vf_bd_workspace *w, size_t k);
/* Last error message ("" if none). */
const char *vf_bd_message(const vf_bd_workspace *w);
const vf_bd_params *vf_bd_get_params(const vf_bd_workspace *w);
/* Counters of the engine summed over the workspace's fold and Hopf curves
 * (cont_curve2_get_stats of each) since vf_bd_alloc, as SUNDIALS'
 * CVodeGetNum*: *curve the tracers' Newton iterations, corrector failures,
 * step rejections and accepted steps (cont_curve_stats), *eval the
 * evaluations of f and Jacobians (cont_eval_stats).  Either pointer may be
 * NULL.  Seeds, classification and the TS line are not counted.
 * VF_SUCCESS, or VF_EINVAL for w NULL (nothing written). */
int vf_bd_get_stats(const vf_bd_workspace *w, cont_curve_stats *curve,
                    cont_eval_stats *eval);

/* The plane's viscosity parameter id (VF_PAR_ETA_IN or VF_PAR_ETA_MB). */
vf_param_id vf_bd_visc_param(vf_bd_plane plane);

/* Classify the bifurcating fixed point (s, theta) of a curve of the given
 * kind at (visc, shear): n_other_stable, boundary and bistable_edge as
 * above (the other fields of *pt are untouched).  Exposed for tests. */
int vf_bd_classify_point(vf_bd_workspace *w, vf_bd_kind kind, double visc,
                         double shear, double s, double theta, vf_bd_point *pt);

#ifdef __cplusplus
}
#endif
#endif
