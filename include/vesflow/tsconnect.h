/* vesflow/tsconnect.h -- the tumbling-to-swinging transition of the exact
 * flow as a heteroclinic connection, located at fixed viscosity and
 * continued in a (viscosity, shear) plane (docs/model.md section 5).
 *
 * Local picture at alpha_D = 0.  With A0, A1 of docs/model.md section 5,
 * k = A0/V*, P = 1 - (alpha/alpha_max)^2 and B the Keller-Skalak factor,
 *   d alpha/dt = P [ -k F'(alpha) + shear A1 sin 2theta ]
 *   d theta/dt = (shear/2) [ -1 + B(alpha) cos 2theta ],
 * where F is even in alpha (F'(0) = 0) and alpha B(alpha) = beta(alpha) is
 * analytic with beta(0) = beta0 = 1/(2 D0), D0 = 1 + f2(0)(eta_in - 1) +
 * f2(0) f3(0) eta_mb.  In the time tau with dt = alpha dtau and the
 * coordinate u = ln alpha the field is regular down to alpha = 0:
 *   du/dtau     = P [ -k F'(alpha) + shear A1 sin 2theta ]           (E1)
 *   dtheta/dtau = (shear/2) [ -alpha + beta(alpha) cos 2theta ]     (E2)
 * On alpha = 0 (u = -inf) it has two saddles, S+ = (0, pi/4) and
 * S- = (0, -pi/4) (mod pi), with eigenvalues in (alpha, theta)
 *   S+: +shear A1 (alpha), -shear beta0 (theta)
 *   S-: -shear A1 (alpha), +shear beta0 (theta).
 * The unstable manifold of S+ is the orbit that leaves alpha_D = 0, the
 * stable manifold of S- the only orbit that arrives there; the line
 * alpha = 0 itself carries the flip S- -> S+ (up: swinging) or S- ->
 * S+ - pi (down: tumbling).  Both manifolds are graphs
 *   theta = theta0 + a1 alpha + a2 alpha^2 + O(alpha^3),  sigma = sin 2theta0
 *   a1 = -sigma / (2 (A1 + beta0)),
 *   a2 = -a1 (sigma x1 / shear + beta1) / (2 A1 + beta0),
 *   x1 = -k F''(0),  beta1 = beta'(0) = -D'(0) / (2 D0^2)
 * (invariance m'(alpha) X = Y of (E1)-(E2) solved order by order; sigma = +1
 * for S+, -1 for S-).
 *
 * Defining function.  The transition is the connection W^u(S+) = W^s(S-):
 *   G = theta_u(alpha_sec) - theta_s(alpha_sec) - j pi,
 * theta_u: W^u(S+) started at alpha_start from the expansion, integrated
 * forward to its first descending crossing of alpha_sec; theta_s: W^s(S-)
 * started at alpha_start, integrated backward (alpha increasing) to
 * alpha_sec; j = round((theta_u - theta_s)/pi) (j = 0 for the connection
 * without an intermediate rotation).  G > 0: the orbit leaving alpha_D = 0
 * returns above the incoming separatrix and flips up (swinging side); G < 0
 * below (tumbling side).  The zero of G does not depend on alpha_sec (both
 * curves are orbits) and converges as alpha_start -> 0 like
 * alpha_start^(3 + nu), nu = beta0/A1 (expansion error O(alpha_start^3),
 * contracted by (alpha_start/alpha_sec)^nu): no reset level enters.
 * Integration: (E1)-(E2) below alpha_switch (tau time, ln alpha: resolves
 * any approach to alpha = 0), the regular (s, theta) field of model.h in t
 * above it; the adaptive rk8pd of ode.h, its events for the crossings.
 *
 * The paper's finite-resolution reading.  A classifier (or the paper's RK4)
 * that resets every orbit reaching alpha_D = alpha_reset with an upward jump
 * (VF_RESET_PAPER) puts the line where the tumbling orbit's minimum of
 * alpha_D equals alpha_reset.  vf_tsc_eval_reset gives, on the tumbling
 * side of the connection (G < 0),
 *   G_reset = ln(alpha_reset) - ln(alpha_min)
 * with alpha_min the minimum of alpha_D along W^u(S+) after its return
 * (computed in u = ln alpha, so 1e-300 is resolved), and on the swinging
 * side (G >= 0), which the reading counts as swinging whatever alpha_min,
 * |ln(alpha_min / alpha_reset)| + 1 > 0.  Negative means tumbling, as for G;
 * the reading's line is G_reset = 0, on the tumbling side.
 *
 * Threads.  A workspace is used by one thread at a time; it borrows its
 * model (whose parameters the locate and curve functions change and
 * restore). */
#ifndef VESFLOW_TSCONNECT_H
#define VESFLOW_TSCONNECT_H

#include <stddef.h>

#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double alpha_start;  /* manifold starts, alpha_D; default 1e-6, in
                          [1e-14, 1e-2] */
  double alpha_sec;    /* section alpha_D = alpha_sec, as a fraction of
                          alpha_max; default 0.02, in (0, 0.5] */
  double alpha_switch; /* chart switch (ln alpha below, s above), fraction
                          of alpha_max, > alpha_sec; default 0.04 */
  double rtol;         /* integrator relative tolerance; default 1e-12 */
  double atol;         /* integrator absolute tolerance; default 1e-14 */
  double cap_strain;   /* give up a return after this many strain units
                          (shear t); default 2000 */
  double shear_rtol;   /* locate: bracket in ln shear below this; default
                          1e-12 */
  int max_iter;        /* locate: root-finder iterations; default 100 */
  int expansion_order; /* 1 or 2 terms of the manifold expansion; 2 */
  double fold_eps;     /* end: start of E's exit centre manifold, distance
                          along its unit null vector in (s, theta); default
                          1e-3, in [1e-7, 1e-3] */
} vf_tsc_params;

/* The connection needs B ~ 1/alpha_D as alpha_D -> 0 and alpha_D a
 * dynamic variable: the ellipsoid level (model.h) only.  The qs levels
 * are regular at alpha_D = 0 (no saddles there), the fixed-shape level has
 * no alpha_D dynamics.  1 for VF_MODEL_ELLIPSOID; else 0 and *why (may be
 * NULL) a static one-line reason.  On a model of another level every
 * evaluation below returns VF_EINVAL (so vf_tsc_find / vf_tsc_seed find no
 * line). */
int vf_tsc_level_has_connection(vf_model_level level, const char **why);

void vf_tsc_params_default(vf_tsc_params *p);
/* VF_SUCCESS or VF_EINVAL (msg names the field). */
int vf_tsc_params_check(const vf_tsc_params *p, char *msg, size_t msglen);

/* Coefficients of the local expansion at alpha_D = 0 (above), for the
 * model's current parameters. */
typedef struct {
  double A1, beta0, beta1, x1, nu; /* nu = beta0 / A1 */
  double a1_out, a2_out;           /* W^u(S+): theta0 = +pi/4 */
  double a1_in, a2_in;             /* W^s(S-): theta0 = -pi/4 */
  double dF0;                      /* F'(0), 0 up to the table's accuracy */
} vf_tsc_local;

int vf_tsc_local_expansion(const vf_model *m, vf_tsc_local *out);

/* What one evaluation found. */
typedef struct {
  double G;            /* the defining function (rad) */
  double theta_u, theta_s; /* the two crossings of alpha_sec (unwrapped) */
  int rotations;       /* j above */
  double t_return;     /* reduced time from alpha_start to the return */
  double alpha_min;    /* vf_tsc_eval_reset only: min alpha_D after it */
  unsigned long nsteps;/* integrator steps used */
} vf_tsc_eval_info;

typedef struct vf_tsc_workspace vf_tsc_workspace;

/* p may be NULL (defaults).  NULL and *status = VF_EINVAL / VF_ENOMEM. */
vf_tsc_workspace *vf_tsc_alloc(vf_model *model, const vf_tsc_params *p,
                               int *status);
void vf_tsc_free(vf_tsc_workspace *w);
int vf_tsc_set_params(vf_tsc_workspace *w, const vf_tsc_params *p);
const vf_tsc_params *vf_tsc_get_params(const vf_tsc_workspace *w);
vf_model *vf_tsc_model(vf_tsc_workspace *w);

/* G at the model's current parameters (shear > 0).  VF_SUCCESS;
 * VF_EUNDECIDED if W^u(S+) does not come back to alpha_sec in its first
 * pass: it rotated past theta_s - pi (tumbling side, info->G = -pi/2), or
 * turned back up (d theta/dt > 0 at theta < 0) above alpha_sec (swinging
 * side, +pi/2), or neither within cap_strain (e.g. captured by a stable
 * tank-treading state, +pi/2); VF_EFAILED if W^s(S-) does not rise
 * monotonically to alpha_sec (lower alpha_sec); integrator statuses
 * otherwise. */
int vf_tsc_eval(vf_tsc_workspace *w, vf_tsc_eval_info *info);

/* G_reset (above) in info->G, alpha_min in info->alpha_min (the
 * connection's G is info->theta_u - info->theta_s - rotations pi).  Same
 * statuses; for an orbit that does not return below alpha_sec, G_reset =
 * -+ ln(alpha_sec alpha_max / alpha_reset) by its side. */
int vf_tsc_eval_reset(vf_tsc_workspace *w, double alpha_reset,
                      vf_tsc_eval_info *info);

/* ---- locating the transition at fixed viscosity ----
 * Brent's method (GSL) on G(ln shear) in [shear_lo, shear_hi], which must
 * bracket a sign change (G defined at both ends).  alpha_reset = 0: the
 * exact connection G = 0; alpha_reset > 0: the reset-level reading
 * G_reset = 0 (the bracket must then lie on the tumbling side).  The model's
 * shear is restored. */
typedef struct {
  double shear;        /* the located shear */
  double G_lo, G_hi;   /* G at the ends of the initial bracket */
  double bracket;      /* final bracket width in ln shear */
  int n_eval;          /* evaluations of G */
} vf_tsc_locate_result;

int vf_tsc_locate(vf_tsc_workspace *w, double shear_lo, double shear_hi,
                  double alpha_reset, vf_tsc_locate_result *out, char *msg,
                  size_t msglen);

/* Scan n_scan >= 2 shears log-spaced over [shear_min, shear_max] for the
 * first adjacent pair where G (defined at both) changes sign, then
 * vf_tsc_locate.  VF_EFAILED (msg) when there is none. */
int vf_tsc_find(vf_tsc_workspace *w, double shear_min, double shear_max,
                int n_scan, double alpha_reset, vf_tsc_locate_result *out,
                char *msg, size_t msglen);

/* A start for the curve: from visc_hi leftwards, n_visc >= 2 viscosities
 * equally spaced down to visc_lo, at each vf_tsc_find over [shear_lo,
 * shear_hi] with n_scan shears; the first viscosity with a located line.
 * The model's viscosity and shear are restored.  VF_SUCCESS (*visc,
 * *shear), VF_EFAILED (no line in the box at those samples), VF_EINVAL. */
int vf_tsc_seed(vf_tsc_workspace *w, int which, double visc_lo,
                double visc_hi, double shear_lo, double shear_hi, int n_visc,
                int n_scan, double alpha_reset, double *visc, double *shear);

/* ---- the end of the line on a saddle-node curve ----
 * Inside the tank-treading region W^u(S+) is captured by the stable node,
 * so G is defined only outside.  On a saddle-node curve (det J = 0 at the
 * equilibrium E = (s_E, theta_E), one zero and one negative eigenvalue)
 * the centre flow is xi' = a xi^2 (per strain, xi along the unit null
 * vector q of J, a the fold coefficient of cont/cont_codim1.h); orbits
 * leave E along its one-sided centre manifold towards sign(a) q, and that
 * half-orbit is unique.  Just outside the fold (distance mu in the
 * viscosity) W^u(S+) passes E's ghost in a strain ~ pi/sqrt(a c mu) and
 * leaves along the slow manifold of the perturbed field, which is smooth
 * in mu; its offset from that manifold is contracted by exp(-lambda T) with
 * T ~ mu^(-1/2), beyond every power.  Hence, as visc -> visc_fold from
 * outside at fixed shear,
 *   G(visc) = G_f + G_1 (visc - visc_fold) + O((visc - visc_fold)^2),
 *   G_f = theta_cm(alpha_sec) - theta_s(alpha_sec) - j pi,
 * theta_cm the first descending crossing of alpha_sec by E's exit centre
 * manifold (the orbit "W^u(S+) into E, then out of E along its centre
 * manifold"; where W^u(S+) does enter E, i.e. where it is captured by the
 * node just inside).  The line G = 0 meets the saddle-node curve
 * transversally at the zero of G_f along it: the end.
 * Computed: E by the engine's fold polish (cont_fold_polish on f / shear,
 * vesflow/problem.h per_shear) at fixed shear in (s, theta, visc), seeded
 * by the nearest stable-node / saddle pair of vf_fp_find stepped inside;
 * the exit manifold started at E + fold_eps q (off the manifold by
 * O(fold_eps^2) in the stable direction, contracted by exp(-lambda / (a
 * fold_eps)) before it leaves), followed unchecked (cap_strain + 4 / (a
 * fold_eps)) to 1e-2 from E, then by the return leg of vf_tsc_eval;
 * G_f = 0 by Brent's method in shear (shear_rtol), the fold re-polished at
 * every shear.  Measured (test_tsconnect_end, V* 0.78): G - G_f falls with
 * order 1.0000 in the distance; the end is independent of fold_eps,
 * alpha_sec, alpha_start and rtol to 3e-13. */
typedef struct {
  double visc, shear;  /* the fold point in the plane */
  double s, theta;     /* E (theta in [-pi/2, pi/2]) */
  double alpha;        /* alpha_D of E */
  double a;            /* |fold coefficient| of the field per strain */
  double q[2];         /* unit null vector of J in (s, theta), towards the
                          exit side of E */
} vf_tsc_fold;

/* The saddle-node point on the line `shear` next to visc: from visc in
 * the direction dir (+-1, then the other), steps 1e-4, 2e-4, ... 0.1 times
 * max(1, visc) until vf_fp_find sees a stable-node / saddle pair, polished
 * from its midpoint.  The model's parameters are restored.  VF_SUCCESS,
 * VF_EFAILED (no fold within 0.1 max(1, visc)), VF_EINVAL, engine
 * statuses (vf_status_from_cont). */
int vf_tsc_fold_find(vf_tsc_workspace *w, int which, double visc,
                     double shear, int dir, vf_tsc_fold *fold);

/* G_f at the fold point (info->G, theta_u = theta_cm, theta_s, rotations;
 * the model's viscosity `which` and shear are left at the fold's).
 * Statuses as vf_tsc_eval (VF_EUNDECIDED with the side as info->G). */
int vf_tsc_eval_fold(vf_tsc_workspace *w, int which, const vf_tsc_fold *f,
                     vf_tsc_eval_info *info);

typedef struct {
  vf_tsc_fold fold;    /* the end: the fold point where G_f = 0 */
  double G_lo, G_hi;   /* G_f at the ends of the bracket in shear */
  double bracket;      /* final bracket width in shear, relative */
  int n_eval;          /* evaluations of G_f */
} vf_tsc_end_result;

/* The end of the line near (visc, shear) (e.g. its last traced point,
 * outside the fold; dir the side of the fold in visc): the fold there
 * (vf_tsc_fold_find), a bracket of a sign change of G_f in shear from 1e-3
 * relative widened 4x up to 2x, Brent.  alpha_reset plays no part (the
 * exact connection).  The model's parameters are restored.  VF_SUCCESS;
 * VF_EFAILED (msg) when no fold is there (e.g. the boundary is a Hopf
 * curve) or G_f does not change sign. */
int vf_tsc_end_locate(vf_tsc_workspace *w, int which, double visc,
                      double shear, int dir, vf_tsc_end_result *out,
                      char *msg, size_t msglen);

/* ---- the transition line in a (viscosity, shear) plane ----
 * The curve G(visc, ln shear) = 0 (or G_reset = 0) traced by the engine's
 * pseudo-arclength tracer (cont/cont_curve.h; DH by central differences of
 * G), so turning points in either coordinate are passed.  It stops on the
 * box edge (located exactly on it), after max_points, or where G stops
 * being defined (VF_EUNDECIDED from vf_tsc_eval: the line has met the
 * tank-treading boundary; the tracer then refines its step down to h_min
 * against that edge).  Where that boundary is a saddle-node curve the line
 * ends on it, but G stops a little outside: inside, the leaving orbit is
 * captured by the stable node; just outside, it passes the ghost of the
 * vanished pair in a strain ~ (visc - visc_fold)^(-1/2), which exceeds
 * cap_strain within ~1e-4 of the fold, or (eta_in plane, where G grows
 * steeply towards the fold) G rises past the value at which the returning
 * orbit turns back above alpha_sec (V* 0.78, eta_mb plane: the last traced
 * point 1.5e-4 outside the fold, its shear 4e-5 above the end).  With
 * locate_end the end itself (vf_tsc_end_locate, "the end of the line"
 * above) is then appended as the last point. */
typedef struct {
  int which;           /* VF_PAR_ETA_IN or VF_PAR_ETA_MB */
  double visc_lo, visc_hi, shear_lo, shear_hi; /* the box */
  double alpha_reset;  /* 0: exact connection (default); > 0: the reading */
  double h0, h_min, h_max; /* arclength steps in (visc, ln shear); 0.1,
                              1e-4, 1.0 */
  int max_points;      /* default 400 */
  int locate_end;      /* 1 (default): where G stops being defined, the
                          end on the saddle-node curve is located
                          (vf_tsc_end_locate) and appended as the last
                          point; 0: not */
} vf_tsc_curve_params;

void vf_tsc_curve_params_default(vf_tsc_curve_params *p);

enum {
  VF_TSC_STOP_RUNNING = 0,
  VF_TSC_STOP_BOX = 1,       /* ended on the box edge */
  VF_TSC_STOP_UNDEFINED = 2, /* ended on the tank-treading boundary: G
                                undefined beyond; the last point is the
                                located end where vf_tsc_curve_end says
                                so, else the last traced point */
  VF_TSC_STOP_MAXPOINTS = 3,
  VF_TSC_STOP_FAILED = 4
};
const char *vf_tsc_stop_name(int reason);

typedef struct {
  double visc, shear;  /* the point */
  double dvisc, dlnshear; /* unit tangent in (visc, ln shear) */
  int turning;         /* 1 at a located turning point in visc (dvisc = 0) */
} vf_tsc_point;

typedef struct vf_tsc_curve vf_tsc_curve;

vf_tsc_curve *vf_tsc_curve_alloc(vf_tsc_workspace *w,
                                 const vf_tsc_curve_params *p, int *status);
void vf_tsc_curve_free(vf_tsc_curve *c);
/* Start at (visc, shear), corrected onto the line at fixed visc (e.g. a
 * vf_tsc_locate result), travelling towards increasing (dir = +1) or
 * decreasing (-1) viscosity.  The model's parameters are restored when the
 * run stops. */
int vf_tsc_curve_set(vf_tsc_curve *c, double visc, double shear, int dir);
int vf_tsc_curve_iterate(vf_tsc_curve *c);
/* VF_SUCCESS when stopped (reason in vf_tsc_curve_stop), VF_CONTINUE
 * to go on, VF_EINVAL for NULL. */
int vf_tsc_curve_test(const vf_tsc_curve *c);
int vf_tsc_curve_stop(const vf_tsc_curve *c);
/* Driver: set + iterate/test.  VF_SUCCESS when a stop condition ended the
 * run (box, undefined edge, max points), else the failure. */
int vf_tsc_curve_run(vf_tsc_curve *c, double visc, double shear, int dir);
/* After a stop VF_TSC_STOP_UNDEFINED: VF_SUCCESS when the last point is
 * the end located on the saddle-node curve (*end, may be NULL, receives
 * it; the point's tangent is the unit chord from the traced point before
 * it), else why not: VF_EFAILED (not attempted: locate_end 0, the reset
 * reading, another stop; or no fold there, e.g. a Hopf boundary; or an end
 * outside the box or farther than 1e-2 in (visc, ln shear) from the last
 * traced point) or the locate's status. */
int vf_tsc_curve_end(const vf_tsc_curve *c, vf_tsc_end_result *end);
size_t vf_tsc_curve_npoints(const vf_tsc_curve *c);
const vf_tsc_point *vf_tsc_curve_points(const vf_tsc_curve *c);

#ifdef __cplusplus
}
#endif
#endif
