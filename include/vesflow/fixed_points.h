/* vesflow/fixed_points.h -- ALL tank-treading fixed points of the model.
 *
 * Method (docs/model.md section 5).  A fixed point satisfies
 *     cos 2theta = 1/B(alpha),   sin 2theta = c F'(alpha),
 *     c = 3 / (16 pi V* gamma_dot*)      (A0/A1 = 3/(16 pi)).
 * Eliminating theta and multiplying by s^2 (s = sqrt(alpha_max - alpha_D),
 * so that s F'(alpha) = -(1/2) dF/ds stays finite at alpha_max) gives the
 * scalar equation
 *     h(s) = (c g(s))^2 + s^2 (1/B(s)^2 - 1) = 0,   g(s) = s F'(alpha(s)),
 * smooth on the whole closed family s in [0, s_max].  Each root in
 * (0, s_max) gives theta uniquely mod pi by
 *     theta = (1/2) atan2(c g, s / B).
 * (Where |B| < 1, h > 0: such shapes can never be roots, so the |B| >= 1
 * condition is automatic; it is still checked.)
 *
 * Root finding.  h is interpolated by a Chebyshev series in s on
 * [0, s_max] (first-kind nodes, sample count doubled until the tail is below
 * cheb_tail_tol).  The real zeros of the DERIVATIVE series, from the
 * eigenvalues of its colleague matrix (LAPACK dgebal + dhseqr), split
 * [0, s_max] into pieces on which h is monotone; every piece holds at most
 * one root, found by bracketing (Illinois regula falsi safeguarded by
 * bisection) on the true h when h changes sign
 * across the piece.  Why a near-tangent pair cannot be missed: two roots
 * about to merge straddle a minimum (or maximum) of h, which is a SIMPLE,
 * well-conditioned zero of h'; the colleague matrix locates it to ~1e-13,
 * far better than the pair's separation, so the two roots lie on two
 * different monotone pieces, each with its own sign change (a sampled
 * sign-change scan misses them: see tests/vf/test_fixed_points.c, a pair
 * 1e-6 apart).  Spurious or complex-but-nearly-real eigenvalues only add
 * split points, which cannot hide a root.  Limits: a pair is resolved while
 * the depth of h between the roots, ~h'' d^2 / 8 for separation d, is above
 * the roundoff of h (~1e-16 of its scale), i.e. d above ~1e-8; a critical
 * point with |h| below double_root_tol is reported as a (double) root.
 * Three roots merging at once (a cusp) give two nearly coincident critical
 * points and may be resolved as one.
 *
 * Each root is polished by 2-D Newton on the full vector field
 * (vf_model_rhs / vf_model_jac in y = (s, theta)) until a Newton step is at
 * rounding size in the regular coordinate (newton_tol), checked by the
 * residual scaled by the size of each component (vf_fp_scaled_residual:
 * d theta/dt ~ shear, so an absolute residual means nothing at shear 1e-12),
 * merged with any polished point within dedup_tol in (s, theta), and
 * classified from the closed-form 2x2 eigenvalues.
 *
 * Tested range: V* in [0.6, 0.95] (and 0.78, 0.85, 0.90 in detail), shear in
 * [1e-3, 1e3], eta_in*, eta_mb* in [0, 100]: every call succeeds and every
 * point has residual < 1e-12 for shear <= 100 (at shear 1e3 near the oblate
 * end the roundoff floor of the field, ~1e-16 shear B, is reached); and the
 * edges of the accepted shear range, 1e-12 .. 1e8 (V* 0.78, eta_in* 1,
 * eta_mb* 0 and 10): the count equals an independent sign scan of the field
 * and every point has scaled residual < 1e-13.  At small shear the pair of
 * fixed points near the rest shape is ~shear apart in s (and unresolved by
 * h below shear ~1e-8) but at theta = +-(1/2) acos(1/B), far apart in theta:
 * the 2-D polish separates them from whatever candidate s the scalar
 * equation gives.  A failed polish returns a status, never a wrong point.
 *
 * Thread safety: a workspace is used by one thread at a time; the model is
 * only read. */
#ifndef VESFLOW_FIXED_POINTS_H
#define VESFLOW_FIXED_POINTS_H

#include <stddef.h>

#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Linear type of a fixed point, from trace and determinant of J. */
typedef enum {
  VF_FP_STABLE_NODE = 0,
  VF_FP_UNSTABLE_NODE = 1,
  VF_FP_STABLE_FOCUS = 2,
  VF_FP_UNSTABLE_FOCUS = 3,
  VF_FP_SADDLE = 4,
  VF_FP_NONHYPERBOLIC = 5 /* det or trace zero within roundoff */
} vf_fp_type;

/* Lowercase identifier, also the word printed in the CLI tables:
 * "stable_node", "unstable_node", "stable_focus", "unstable_focus", "saddle",
 * "nonhyperbolic"; "unknown" for a value outside the enum.  Never NULL;
 * static storage, not to be freed. */
const char *vf_fp_type_name(vf_fp_type type);

/* One fixed point.  Angles in radians. */
typedef struct {
  double alpha;      /* alpha_D in (0, alpha_max) */
  double theta;      /* inclination, representative in (-pi/2, pi/2] */
  double s;          /* regular coordinate sqrt(alpha_max - alpha_D) */
  double residual;   /* max |dy/dt| at the polished point (reduced units) */
  double trace;      /* tr J (J = Jacobian in y; eigenvalues are coordinate free) */
  double det;        /* det J */
  double eig_re[2];  /* eigenvalues, eig_re[0] + i eig_im[0] has the larger */
  double eig_im[2];  /*   real part (complex pair: eig_im[0] > 0) */
  double B;          /* Keller-Skalak B at alpha (>= 1 at every fixed point) */
  int stable;        /* 1 if both eigenvalues have negative real part */
  vf_fp_type type;
} vf_fixed_point;

/* Tolerances of the finder.  Defaults (vf_fp_params_default):
 *   pieces           2      [0, s_max] is cut into this many equal pieces,
 *                           each with its own series (smaller colleague
 *                           matrices: the eigenvalue cost is cubic); in [1, 64]
 *   cheb_min_points  16     first Chebyshev sample count per piece
 *   cheb_max_points  512    cap (the series is refined by doubling)
 *   cheb_tail_tol    1e-14  stop when the last 3 coefficients are below this
 *                           times the largest one
 *   crit_imag_tol    1e-3   eigenvalues of the derivative colleague matrix
 *                           with |Im| below this (on [-1,1]) are taken as
 *                           split points (extra ones are harmless)
 *   root_xtol        1e-15  final bracket width of a root, relative to s_max
 *   root_maxiter     200    bracketing iterations per root
 *   double_root_tol  1e-13  |h| at a critical point below this (relative to
 *                           max |h|) is reported as a double root
 *   newton_tol       1e-12  the polish ends after a Newton step below this in
 *                           the regular coordinate (s relative to |s|, theta
 *                           relative to max(1, |theta|)); the point is then at
 *                           rounding distance from the root.  A step size,
 *                           not a residual: d theta/dt ~ shear, so an absolute
 *                           residual of 1e-13 would leave theta ~1e-13/shear
 *                           off (1e-1 at shear 1e-12)
 *   newton_maxiter   50
 *   scaled_tol       1e-13  the polished point must have a scaled residual
 *                           (vf_fp_scaled_residual) below this, else the
 *                           polish fails (VF_EMAXITER)
 *   polish_jump_tol  1e-6   the polished s may differ from the scalar root by
 *                           at most this times s_max (else VF_EFAILED: Newton
 *                           jumped to another root, which is never hidden)
 *   dedup_tol        1e-9   polished points closer than this in both s
 *                           (relative to s_max) and theta are one (the
 *                           distance in the regular coordinate after a
 *                           step-converged polish does not depend on how the
 *                           equations are scaled)
 *   hyperbolic_tol   1e-12  vf_fp_classify's tol_rel
 *   b_tol            1e-9   a root is kept if B >= 1 - b_tol (B = 1 exactly
 *                           where a fixed point crosses theta = 0) */
typedef struct {
  size_t pieces;
  size_t cheb_min_points;
  size_t cheb_max_points;
  double cheb_tail_tol;
  double crit_imag_tol;
  double root_xtol;
  size_t root_maxiter;
  double double_root_tol;
  double newton_tol;
  size_t newton_maxiter;
  double scaled_tol;
  double polish_jump_tol;
  double dedup_tol;
  double hyperbolic_tol;
  double b_tol;
} vf_fp_params;

void vf_fp_params_default(vf_fp_params *p);

typedef struct vf_fp_workspace vf_fp_workspace;

/* A convenient out[] size for vf_fp_find (the model has at most a handful of
 * fixed points; up to 5 are seen in the paper's parameter ranges). */
#define VF_FP_MAX_POINTS 16

/* Allocate a workspace (params copied; NULL = defaults).  All memory the
 * finder needs is allocated here; vf_fp_find allocates nothing.  Returns
 * NULL on bad params or out of memory. */
vf_fp_workspace *vf_fp_alloc(const vf_fp_params *params);
void vf_fp_free(vf_fp_workspace *w);

/* Find every tank-treading fixed point of m (shear must be > 0), sorted by
 * increasing alpha_D.  *n_found receives the number found; the first
 * min(*n_found, max_out) of them are written to out (caller-owned; out may
 * be NULL when max_out = 0, to count only).  VF_FP_MAX_POINTS is always
 * enough in practice (the count is bounded by the series degree).
 * Every candidate (a sign change of h, or a critical point with small |h|)
 * is polished from theta = (1/2) atan2(u, v) and from the mirrored theta
 * (the other root of cos 2theta = 1/B); a polish that fails at a sign
 * change is an error, one that fails at a critical point means there is no
 * (double) root there (e.g. the rest shape at small shear with B < 1, where
 * |h| is small only against the global scale of h ~ c^2), and a mirrored
 * polish counts only if it converges to a root.
 * Returns VF_SUCCESS, VF_EINVAL (shear <= 0, NULL arguments),
 * VF_EMAXITER (the Chebyshev series did not converge within
 * cheb_max_points, or a root at a sign change of h failed to polish),
 * VF_EFAILED (LAPACK failure, or Newton jumped away from a sign change), or
 * a model status. */
int vf_fp_find(vf_fp_workspace *w, const vf_model *m, vf_fixed_point *out,
               size_t max_out, size_t *n_found);

/* The scalar equation h(s) above (exported for tests and diagnostics).
 * s in [0, s_max]. */
int vf_fp_scalar(const vf_model *m, double s, double *h);

/* Residual of the vector field at y scaled by the size of each component,
 * row by row: max(|ds/dt| / sigma_s, |dtheta/dt| / sigma_theta) with
 *   sigma_theta = (shear/2)(1 + B) + |J10| |s| + |J11| max(1, |theta|),
 *   sigma_s = |bending part of ds/dt| + shear A1 P / (2 s)
 *             + |J00| |s| + |J01| max(1, |theta|)
 * (docs/model.md section 5; the Jacobian terms are what a relative change of
 * the state moves the component by): dimensionless, ~ the relative distance
 * to the root in (s, theta), ~1e-16 at a root for any shear, where
 * max|dy/dt| scales with the shear.  Needs shear > 0 (VF_EINVAL) and
 * s in (0, s_max) (VF_EDOM). */
int vf_fp_scaled_residual(const vf_model *m, const double y[2], double *r);

/* Largest degree of the Chebyshev series of the last vf_fp_find (diagnostics). */
size_t vf_fp_last_degree(const vf_fp_workspace *w);

/* Classify a point from its Jacobian J (row-major 2x2): fills trace, det,
 * eigenvalues, stable, type of *fp; other fields untouched.  tol_rel
 * decides NONHYPERBOLIC: |det| <= tol_rel * |row 0| |row 1| (max norms of the
 * rows) or, det > 0, |tr| <= tol_rel * (|J00| + |J11|); both are invariant to
 * scaling one equation of the field. */
void vf_fp_classify(const double J[4], double tol_rel, vf_fixed_point *fp);

/* ---- 2-D Newton on the full vector field (set / iterate / test) -------- */
/* The polish used by vf_fp_find, exposed for callers that have their own
 * initial guess.  State lives in the workspace. */
int vf_fp_newton_set(vf_fp_workspace *w, const vf_model *m, const double y0[2]);
/* One Newton step, damped on the residual scaled by the row sizes
 * (vf_fp_scaled_residual).  VF_ESING for a singular Jacobian, VF_ESTEP if
 * no damped step decreases the scaled residual (rounding level reached, or
 * a poor start). */
int vf_fp_newton_iterate(vf_fp_workspace *w);
/* VF_SUCCESS when the last step taken was below tol (size in the regular
 * coordinate: |ds|/|s| and |dtheta|/max(1, |theta|)), else VF_CONTINUE
 * (also before the first step). */
int vf_fp_newton_test(const vf_fp_workspace *w, double tol);
/* Current iterate and residual. */
void vf_fp_newton_state(const vf_fp_workspace *w, double y[2], double *residual);
/* Driver: set, iterate until test(newton_tol) passes, no step decreases the
 * scaled residual, or newton_maxiter (VF_EMAXITER); then the scaled
 * residual must be below scaled_tol (else VF_EMAXITER). */
int vf_fp_polish(vf_fp_workspace *w, const vf_model *m, const double y0[2],
                 vf_fixed_point *fp);

/* Counters since the start of the last vf_fp_find (or since _alloc, before
 * the first), as SUNDIALS' CVodeGetNum*; polishes and Newton steps called
 * directly are counted as well.  Any pointer may be NULL.
 *   newton_iters      vf_fp_newton_iterate calls (every polish's steps,
 *                     including the last, rejected one)
 *   polishes          vf_fp_polish calls (two per candidate root in the
 *                     find: from theta and from its mirror)
 *   polishes_ok       of those, the ones that converged (VF_SUCCESS); a
 *                     find's n_found <= polishes_ok (duplicates and points
 *                     outside the family are dropped)
 * VF_SUCCESS, or VF_EINVAL for w NULL (nothing written). */
int vf_fp_get_stats(const vf_fp_workspace *w, long *newton_iters,
                    long *polishes, long *polishes_ok);

#ifdef __cplusplus
}
#endif
#endif
