/* vesflow/classify.h -- which attractor a vesicle trajectory settles on
 * (tank-treading, tumbling, swinging with resets, smooth swinging), decided
 * by convergence of Poincare returns, plus coexistence from several initial
 * conditions.  (docs/model.md sections 5-6.)
 *
 * Method.  The trajectory is integrated with the adaptive integrator of
 * ode.h (rk8pd) with the reset rule of docs/model.md section 5 located as an
 * event, and sampled densely.  A sign change between samples (of theta -
 * level, of d alpha_D/dt, of d theta/dt, all from the exact vector field)
 * is located exactly by re-integrating that sample interval with the
 * event machinery of ode.h (to 1e-13 in t), so every return time and
 * extreme is as accurate as the integration itself.
 * Two Poincare sections are watched at once:
 *   (R) the rotation section theta = pi/2 (mod pi), crossed downward: it is
 *       transversal for every shape (d theta/dt = -(shear/2)(1 + B) < 0
 *       there), so it is the natural section of tumbling, including the
 *       fixed-shape limit where alpha_D does not move;
 *   (A) the shape section d alpha_D/dt = 0 at a maximum of alpha_D: crossed
 *       once per period by every orbit that oscillates in shape (tumbling,
 *       swinging with or without resets), and independent of the reset
 *       times.
 * A section sequence has CONVERGED when, for some p in 1..max_period_returns
 * (period-p return maps are allowed), the last n_confirm return intervals
 * t_k - t_{k-p} agree with the preceding ones to period_rtol relative and
 * the section values (alpha_D at the return) to section_atol.  Independently,
 * every check interval the nearest fixed point is polished by Newton; a
 * stable one within fp_capture of the state, with the distance shrinking,
 * means tank-treading.  The run stops at the first of these; if neither
 * happens before the cap
 *     t_cap = max(cap_strain / shear, cap_bending * tau_b),
 *     tau_b = V* (32 + 23 eta_in*) / 45 = V* / (8 pi A0)   (docs/model.md sec. 5)
 * the result is VF_ATTR_UNDECIDED and the status VF_EUNDECIDED.  tau_b is
 * the bending (shape relaxation) time, which sets the transients at large
 * shear where the strain count alone would stop too early.
 *
 * Naming of a converged periodic orbit (over its last converged period):
 *   net rotation != 0          -> VF_ATTR_TUMBLING (theta rotates; a reset
 *                                 on the way keeps it rotating, see below)
 *   else resets > 0            -> VF_ATTR_SWINGING_RESET (reaches alpha = 0)
 *   else                       -> VF_ATTR_SWINGING_SMOOTH (libration)
 *
 * Reset resolution.  Near alpha_D = 0, B ~ 1/alpha_D and theta is slaved to
 * cos 2theta = 1/B: the branch theta ~ +pi/4 attracts (alpha_D grows
 * again), the branch theta ~ -pi/4 repels with rate ~ shear * B.  An orbit
 * arriving above it flips up to +pi/4 (swinging), one arriving below flips
 * down through -pi/2 to -3pi/4 (tumbling on); only the orbit exactly on it
 * reaches alpha_D = 0.  Near the tumbling-to-swinging transition orbits
 * therefore come arbitrarily close to alpha_D = 0, where the flip is too
 * stiff and ill-conditioned for an explicit integrator (an event at exactly
 * alpha_D = 0 ends in step underflow).  The classification applies the
 * reset rule when alpha_D falls to alpha_reset (default 1e-9) and restarts
 * at (alpha_reset, pi/4 + k pi).  At alpha_D ~ 0 the cross-section is a
 * circle, and theta + pi/4 and theta - 3pi/4 are the same physical state:
 * the two readings of the rule (vf_reset_rule) give the same orbit mod pi
 * and differ only in whether the flip counts as a rotation.  With the
 * paper's rule (as dynamics.h) an orbit that reaches alpha_reset swings, so
 * the tumbling-to-swinging line is where the tumbling orbit's minimum
 * alpha_D equals alpha_reset: it depends on the resolution (V* 0.78,
 * eta_mb* 2.9: 3.0183 at alpha_reset 1e-7, 3.0465 at 1e-9, shift ~
 * alpha_reset^0.27) and tends to the exact-flow line as alpha_reset -> 0.
 * With VF_RESET_NEAREST (default) the line is the exact flow's, independent
 * of alpha_reset (3.0567 at both 1e-7 and 1e-9), and a window of
 * "swinging with resets" remains only on the swinging side of it.
 *
 * Threads.  A workspace is used by one thread at a time; any number of
 * workspaces may share one vf_shape_table (through their models). */
#ifndef VESFLOW_CLASSIFY_H
#define VESFLOW_CLASSIFY_H

#include <stddef.h>
#include "vesflow/dynamics.h"
#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  VF_ATTR_UNDECIDED = 0,       /* cap reached before any test passed */
  VF_ATTR_TANK_TREADING = 1,   /* stable fixed point reached */
  VF_ATTR_TUMBLING = 2,        /* theta rotates by pi per period (alpha_D
                                  may touch 0 on the way: resets_per_period) */
  VF_ATTR_SWINGING_RESET = 3,  /* periodic, reaches alpha_D = 0 (resets) */
  VF_ATTR_SWINGING_SMOOTH = 4, /* libration that never reaches alpha_D = 0 */
  VF_ATTR_NOT_LIMIT_CYCLE = 5  /* periodic, but one of a continuum of neutral
                                  orbits (a level with a first integral,
                                  vf_model_first_integral: qs-harmonic) */
} vf_attractor_kind;

/* "undecided", "tank-treading", "tumbling", "swinging-reset",
 * "swinging-smooth", "not-a-limit-cycle"; "unknown" for anything else.
 * Never NULL. */
const char *vf_attractor_name(int kind);

/* The reset rule (vf_reset_rule: VF_RESET_NEAREST / VF_RESET_PAPER) and
 * vf_reset_theta are dynamics.h's; see "Reset resolution" above. */

/* Work limit of one classification run: 4e6 accepted rk8pd steps, a few
 * seconds on one core.  The cost of a run scales like t_cap / (time step):
 * at shear <~ 1e-3 the inclination relaxes on a time ~ 1/shear and at
 * shear >~ 1e3 the steps are ~ 1/shear long while the cap is ~ 500 tau_b,
 * so without this limit a cell at shear 1e-12 or 1e7 runs for hours.
 * Decided runs at shear 1e-3 .. 1e3 take ~1e3 .. 2e5 steps. */
#define VF_CLASSIFY_MAX_STEPS_DEFAULT 4000000UL

/* Every tolerance, step factor and cap of the classification. */
typedef struct {
  double int_rtol;        /* integrator relative tolerance; default 1e-10 */
  double int_atol;        /* integrator absolute tolerance; default 1e-12 */
  double sample_strain;   /* sample spacing in strain units (shear * dt),
                             capped by sample_strain * tau_b at low shear;
                             events are detected by sign changes between
                             samples, so no two events of one kind may fall
                             in one interval; default 0.2 (0.05 gives the same
                             periods to 12 digits, 2.5-4x slower) */
  double check_strain;    /* integration chunk between tests, strain units
                             (same cap); default 5 */
  double period_rtol;     /* successive return intervals agree to this,
                             relative; default 1e-8 */
  double section_atol;    /* successive section values of alpha_D agree to
                             this, and their net drift rate over the last
                             n_confirm periods times tau_b is below it too
                             (a drift below it per period is not convergence
                             where tau_b spans many periods, large shear);
                             default 1e-8 */
  int n_confirm;          /* agreeing successive periods required; 3 */
  int max_period_returns; /* largest p of a period-p return map; 3, in
                             [1, 4], n_confirm + 2p <= 15 */
  double amp_min;         /* an alpha_D oscillation (or its Aitken-
                             extrapolated limit over three periods) below
                             this is a focus spiralling in, not a cycle:
                             the fixed-point test decides; default 1e-6 */
  double fp_capture;      /* distance |y - y*| in (s, theta) below which a
                             stable fixed point y* captures; default 1e-4 */
  double newton_tol;      /* Newton step (max norm in s, theta) that ends
                             the fixed-point polish; default 1e-12 */
  int newton_maxiter;     /* default 30 */
  double cap_strain;      /* cap in strain units; default 10000 */
  double cap_bending;     /* cap in bending times tau_b; default 500 */
  int fixed_shape;        /* 1: alpha_D frozen at alpha0 (dynamics.h
                             fixed-shape mode, the Keller-Skalak limit);
                             default 0 */
  double alpha_reset;     /* the reset rule (docs/model.md section 5) is applied
                             when alpha_D falls to alpha_reset, and the
                             integration restarts there at theta = pi/4 +
                             k pi; default 1e-9, in [1e-10, 1e-6] (below
                             1e-10 the flip is too stiff: step underflow).  See
                             "Reset resolution" above. */
  int reset_rule;         /* vf_reset_rule; default VF_RESET_NEAREST */
  unsigned long max_steps;/* work limit: integrator steps of one
                             classification run (the trajectory's and the
                             event location's), >= 1000; default
                             VF_CLASSIFY_MAX_STEPS_DEFAULT.  One more ends
                             the run with VF_EWORK (the time cap t_cap
                             ends it with VF_EUNDECIDED) */
} vf_classify_params;

/* Fill with the defaults documented above. */
void vf_classify_params_default(vf_classify_params *p);
/* VF_SUCCESS or VF_EINVAL (msg, if non-NULL, names the bad field). */
int vf_classify_params_check(const vf_classify_params *p, char *msg,
                             size_t msglen);

/* The attractor reached, with the measures over one converged period. */
typedef struct {
  int kind;            /* vf_attractor_kind */
  int branch;          /* tank-treading: +1 if theta* > 0, -1 if theta* <= 0
                          (theta* reduced to (-pi/2, pi/2]); 0 otherwise */
  double alpha_min, alpha_max; /* alpha_D range over the converged period;
                                  tank-treading: both alpha_D* */
  double theta_min, theta_max; /* theta range over the period, shifted by a
                                  multiple of pi so that the midpoint lies in
                                  (-pi/2, pi/2]; tumbling: [-pi/2, pi/2];
                                  tank-treading: both theta* */
  double period;       /* reduced time of one period; 0 for tank-treading */
  double frequency;    /* 1 / period (reduced); 0 for tank-treading */
  double tumble_frequency; /* net rotations of theta by pi per unit time
                              (= frequency for tumbling, 0 for librations) */
  int rotations;       /* net rotations by pi per period (>= 0) */
  int resets_per_period; /* resets in one period */
  int returns_per_period;/* p of the period-p return map that converged */
  double t_used;       /* reduced time integrated */
  double t_cap;        /* the cap that applied */
  long resets_total;   /* resets during the whole run */
  unsigned long steps; /* integrator steps of the run, trajectory and
                          event location (the work counted against
                          max_steps) */
} vf_attractor;

typedef struct vf_classify_workspace vf_classify_workspace;

/* Allocate for a model (borrowed: it must outlive the workspace; its
 * parameters may change between runs with vf_model_set_params).  p may be
 * NULL (defaults).  NULL and *status = VF_EINVAL / VF_ENOMEM on failure. */
vf_classify_workspace *vf_classify_alloc(vf_model *model,
                                         const vf_classify_params *p,
                                         int *status);
void vf_classify_free(vf_classify_workspace *w);

/* The parameters in use (owned by the workspace). */
const vf_classify_params *vf_classify_get_params(
    const vf_classify_workspace *w);

/* The bending (shape relaxation) time tau_b = V* (32 + 23 eta_in*) / 45 =
 * V* / (8 pi A0) (A0 of docs/model.md section 5), in reduced time units: the
 * scale of the shape transients that sets the cap at large shear. */
double vf_bending_time(const vf_params *p);

/* Replace the parameters (VF_EINVAL if they fail vf_classify_params_check). */
int vf_classify_set_params(vf_classify_workspace *w,
                           const vf_classify_params *p);

/* Start a classification from (alpha_D, theta), alpha_D in
 * (alpha_reset, alpha_max],
 * theta any finite angle, with the model's current parameters (shear must
 * be > 0).  VF_EINVAL otherwise. */
int vf_classify_set(vf_classify_workspace *w, double alpha0, double theta0);

/* Integrate one check interval and update the section histories.
 * VF_SUCCESS, VF_EWORK (params.max_steps spent: the work limit), or the
 * integrator's failure status. */
int vf_classify_iterate(vf_classify_workspace *w);

/* VF_SUCCESS when decided, VF_EUNDECIDED when the cap has been reached
 * without a decision, VF_CONTINUE otherwise. */
int vf_classify_test(const vf_classify_workspace *w);

/* The current result (kind VF_ATTR_UNDECIDED until decided). */
const vf_attractor *vf_classify_result(const vf_classify_workspace *w);

/* Why the run stands where it does (vf_classify_stop_reason). */
enum {
  VF_CLASSIFY_RUNNING = 0,    /* set, not yet decided, capped or failed
                                 (also before the first vf_classify_set) */
  VF_CLASSIFY_DECIDED = 1,    /* an attractor was decided */
  VF_CLASSIFY_CAPPED = 2,     /* the time cap t_cap passed undecided */
  VF_CLASSIFY_WORK_LIMIT = 3, /* params.max_steps spent (VF_EWORK) */
  VF_CLASSIFY_INTEGRATOR = 4  /* the integrator failed (another status) */
};
/* The stop reason of the current run (a VF_CLASSIFY_* value); w NULL
 * gives VF_CLASSIFY_RUNNING (0).  vf_classify_set sets it back to running;
 * it does not change what vf_classify_test returns. */
int vf_classify_stop_reason(const vf_classify_workspace *w);
/* Text for a VF_CLASSIFY_* reason ("attractor decided", ...); "unknown"
 * for any other value.  Static storage, never NULL. */
const char *vf_classify_stop_name(int reason);
/* Counters of the current run (since the last successful vf_classify_set;
 * all 0 before the first), as SUNDIALS'
 * CVodeGetNum*: any pointer may be NULL (that counter is not written).
 *   steps       accepted steps of the trajectory integrator
 *   fine_steps  steps re-integrating sample intervals to locate section
 *               events (steps + fine_steps is the work of params.max_steps
 *               and vf_attractor.steps)
 *   checks      check intervals begun (vf_classify_iterate calls that
 *               integrated)
 *   resets      applications of the reset rule (vf_attractor.resets_total)
 * VF_SUCCESS, or VF_EINVAL for w NULL (nothing written). */
int vf_classify_get_stats(const vf_classify_workspace *w, long *steps,
                          long *fine_steps, long *checks, long *resets);

/* Driver: set, then iterate until test says stop.  Fills *out (also when
 * undecided).  VF_SUCCESS, VF_EUNDECIDED, VF_EINVAL, VF_EWORK (the work
 * limit params.max_steps; *out holds the state of the run so far) or an
 * integrator failure. */
int vf_classify(vf_classify_workspace *w, double alpha0, double theta0,
                vf_attractor *out);

/* ---- coexistence ----
 * The documented initial-condition set, in this order (alpha_pro is the
 * prolate rest shape of the table, alpha_max its end):
 *   0: (alpha_pro,          +pi/4)   the rest shape at the spherical angle
 *   1: (0.98 alpha_max,      0)      stretched, aligned with the flow
 *   2: (0.1 alpha_max,      -pi/8)   nearly oblate, compressional quadrant
 *   3: (0.6 alpha_max,     -3pi/8)   intermediate, close to the gradient axis
 * Two attractors are the same if their kinds and branches agree and, for
 * tank-treading, alpha_D* and theta* agree to same_atol, for periodic
 * orbits the periods agree to same_rtol relative. */
#define VF_COEXIST_NIC 4

typedef struct {
  int n_ic;            /* how many of the set to use, 1..VF_COEXIST_NIC;
                          default VF_COEXIST_NIC */
  double same_atol;    /* default 1e-5 */
  double same_rtol;    /* default 1e-4 */
} vf_coexist_params;

void vf_coexist_params_default(vf_coexist_params *p);

/* Initial condition i of the set (VF_EINVAL for i out of range). */
int vf_coexist_initial(const vf_model *m, int i, double *alpha0,
                       double *theta0);

typedef struct {
  vf_attractor attr[VF_COEXIST_NIC]; /* result from initial condition i */
  int status[VF_COEXIST_NIC];        /* vf_classify status for each */
  int n_used;        /* initial conditions used */
  int n_distinct;    /* distinct decided attractors among them */
  int bistable;      /* 1 if n_distinct >= 2 */
  int n_undecided;   /* runs that hit the cap */
  int primary;       /* index of the attractor reported first: that of
                        initial condition 0 if decided, else the first
                        decided one, else 0 */
} vf_coexist_result;

/* Classify from the first cp->n_ic initial conditions (cp may be NULL:
 * defaults).  VF_SUCCESS when every run decided, VF_EUNDECIDED when some
 * did not (the others are still reported), VF_EINVAL, or an integrator
 * failure (fatal: the result is then incomplete). */
int vf_coexist(vf_classify_workspace *w, const vf_coexist_params *cp,
               vf_coexist_result *out);

/* ---- the tumbling-to-swinging line ----
 * For the model's viscosities, the shear at which the attractor reached
 * from initial condition `ic` of the set above stops being tumbling and
 * becomes swinging (with resets or smooth), by bisection in shear between
 * a bracket [shear_lo, shear_hi] that must show tumbling at shear_lo and
 * swinging at shear_hi, to (hi - lo) <= rel_tol * hi.  Convergence check:
 * the final bracket is classified again with the integrator tolerances
 * multiplied by tight_factor, and with alpha_reset multiplied by
 * reset_factor; if the bracket still shows tumbling below and swinging
 * above, the line under either change lies inside the same bracket, i.e.
 * moved by less than rel_tol. */
typedef struct {
  double rel_tol;      /* default 1e-4 */
  double tight_factor; /* default 0.01 */
  double reset_factor; /* the check also re-classifies with alpha_reset
                          times this (capped at 1e-6); 1 skips that part;
                          default 10 */
  int ic;              /* initial condition of the set; default 0 */
  int max_bisect;      /* default 60 */
} vf_tsline_params;

void vf_tsline_params_default(vf_tsline_params *p);

typedef struct {
  double shear;        /* midpoint of the final bracket */
  double shear_lo, shear_hi; /* final bracket: tumbling / swinging */
  int kind_hi;         /* what the swinging side is (reset or smooth) */
  int verified;        /* verified_tol && verified_reset */
  int verified_tol;    /* the bracket holds under tight_factor tolerances */
  int verified_reset;  /* ... and under reset_factor * alpha_reset */
  int n_classify;      /* classifications spent */
} vf_tsline_result;

/* The model's shear is changed during the search and restored at the end.
 * VF_SUCCESS; VF_EINVAL (bad bracket: shear_lo >= shear_hi, or the ends
 * do not show tumbling / swinging: msg says which); VF_EFAILED when a
 * midpoint is neither tumbling nor swinging (e.g. tank-treading: the
 * line is not a single tumbling/swinging interface there) or the tight
 * check fails; VF_EUNDECIDED when a classification hit its cap. */
int vf_tsline(vf_classify_workspace *w, double shear_lo, double shear_hi,
              const vf_tsline_params *tp, vf_tsline_result *out, char *msg,
              size_t msglen);

/* The bracket search alone: classify from initial condition ic at n_scan
 * shears lo (hi/lo)^(i/(n_scan-1)) over [shear_min, shear_max] (the end
 * point exact), upward, and stop at the first adjacent pair tumbling ->
 * swinging: *found = 1 and [*lo, *hi] that pair; *found = 0 if the scan has
 * none.  A classification that hits its cap counts as undecided (it breaks
 * a pair) and the scan goes on.  VF_SUCCESS; VF_EINVAL (n_scan outside
 * [2, 1e5], not 0 < shear_min < shear_max, ic outside the set); or a
 * classification's failure, with *lo the last shear classified before it.
 * The model's shear is restored.  *n_classify (may be NULL): the
 * classifications spent. */
int vf_tsline_bracket(vf_classify_workspace *w, double shear_min,
                      double shear_max, int n_scan, int ic, double *lo,
                      double *hi, int *found, int *n_classify);

/* Bracket search + vf_tsline: classify at n_scan shears spaced
 * logarithmically over [shear_min, shear_max] (n_scan >= 2), take the first
 * adjacent pair tumbling -> swinging (smallest shear) and bisect it.
 * VF_SUCCESS; VF_EFAILED (msg: no tumbling-to-swinging step on the scan,
 * e.g. the range is tank-treading or all one state); VF_EINVAL; or the
 * statuses of vf_tsline.  out->n_classify includes the scan. */
int vf_tsline_find(vf_classify_workspace *w, double shear_min,
                   double shear_max, int n_scan, const vf_tsline_params *tp,
                   vf_tsline_result *out, char *msg, size_t msglen);

#ifdef __cplusplus
}
#endif
#endif
