/* vesflow/dynamics.h -- trajectories of the vesicle model (docs/model.md
 * section 5) with the alpha_D = 0 reset rule.
 *
 * State and coordinate.  The integrators work in y = (u, theta),
 * u = s_max - s with s = sqrt(alpha_max - alpha_D) (model.h), i.e.
 * alpha_D = u (2 s_max - u) (+ the rounding of s_max^2): an affine change of
 * s that resolves alpha_D near 0 to its own relative precision (in s it is
 * resolved to ~1e-16 absolute only, and B ~ 1/alpha_D makes the theta rate
 * there that noisy: an error-controlled step then fails at alpha_D ~ 1e-12).
 * Below alpha_D = 1e-4 the theta rate is evaluated from that accurate
 * alpha_D.  Every output reports alpha_D and theta.  theta is UNWRAPPED: it is integrated as a real number and never
 * reduced mod pi, so tumbling shows as theta decreasing without bound (by pi
 * per period) and swinging as a bounded theta.
 *
 * Reset rule (docs/model.md section 5, the paper's "when alpha_D becomes zero we
 * set (alpha_D, theta) = (0, pi/4)").  alpha_D = 0 is resolved to
 * VF_DYN_EVENT_FRACTION * reset_alpha: the event is alpha_D falling to that
 * level, located inside the step (ode.h: RK4 dense output, Heun straight line,
 * adaptive re-stepping) to params.ode.event_ttol (default 1e-13) in t; it is
 * not a clamp of the step end.  At the located event
 *   theta <- vf_reset_theta(params.reset_rule, theta)
 * (pi/4 + k pi; the two readings of k are documented at vf_reset_rule) and
 * the reset counter increases by one.
 *   alpha_D = 0 itself cannot be integrated from: B ~ 1/alpha_D there, and at
 * theta = pi/4 the product B cos 2theta is 0 * inf.  Its limit along the
 * flow is finite (theta relaxes onto cos 2theta = 1/B, i.e. theta ~ pi/4 -
 * O(alpha_D)), so the integration restarts at alpha_D = params.reset_alpha
 * (default 1e-10), theta = pi/4 + k pi: the trajectory of the limit, offset
 * by O(reset_alpha).  test_dynamics checks that the result does not depend on
 * this offset.  Why the event is not at alpha_D = 0 itself: the exact flow
 * turns theta by +-pi/2 within O(alpha_D / shear) of its closest approach
 * (the turn the nearest reset rule reproduces); for an orbit passing within
 * ~1e-14 t shear of alpha_D = 0 that turn is shorter than the time
 * resolution of t, and no step can resolve it (V* 0.78, eta_mb* 10,
 * shear 8 .. 12 failed so).  Meeting the event at half the restart level is
 * within the O(reset_alpha) the restart already accepts, and the margin keeps
 * a noise-driven re-hit right after a restart a crossing.
 *
 * Beyond alpha_D = 0.  A step can overshoot s_max before the event is seen
 * (that is how the paper's RK4 met the rule).  Stages beyond s_max are
 * evaluated with the exact symmetry of the ellipsoid: alpha_D < 0 is the
 * shape |alpha_D| with a1 and a2 exchanged, i.e. (alpha_D, theta) ~
 * (-alpha_D, theta + pi/2) (docs/model.md section 1; F is even and B odd in
 * alpha_D).  In s: s' = sqrt(2 alpha_max - s^2), ds/dt = -(s'/s) ds'/dt,
 * dtheta/dt = dtheta'/dt.  A stage exactly at s_max (or beyond sqrt(2) s_max)
 * is a recoverable failure and the step is split (ode.h).
 *
 * Noise at alpha_D = 0.  The alpha noise makes alpha_D = 0 a point the
 * diffusion can hit again right after a reset (the restart point is 1e-10
 * from it), so a fixed step allows one located reset
 * (params.ode.max_events_per_step = 1 by default); a second crossing within
 * the same step is reset at the step end (the paper's step-granular rule,
 * counted by vf_ode_solver_nevents_unlocated).  Deterministic runs never
 * need this.
 *
 * Reflection at alpha_max.  The deterministic flow never reaches s = 0
 * (ds/dt > 0 there: the bending force pushes back), but the alpha noise can
 * push s below 0.  alpha_D = alpha_max is a reflecting boundary: after every
 * accepted step s < 0 is replaced by -s (same alpha_D, the model's
 * lower-root shape family).
 *
 * Fixed-shape mode (params.fixed_shape = 1): alpha_D frozen at alpha0, only
 * dtheta/dt = (shear/2)(-1 + B cos 2theta) with B = vf_model_B(alpha0)
 * (Keller-Skalak); the tumbling period is 2 pi/(shear sqrt(1 - B^2)).
 *
 * Noise (method VF_ODE_HEUN): vf_model_noise with the model's kT; the seed
 * is params.seed (same seed, same trajectory bit for bit).
 *
 * Ownership.  A vf_dyn borrows its model (which must outlive it and must
 * not be modified while vf_dyn_step / vf_dyn_run run); parameter changes of
 * the model take effect at the next vf_dyn_set.  One thread per vf_dyn. */
#ifndef VESFLOW_DYNAMICS_H
#define VESFLOW_DYNAMICS_H

#include <stddef.h>

#include "vesflow/model.h"
#include "vesflow/ode.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The two readings of the reset rule theta <- pi/4 + k pi (docs/model.md
 * section 5).  At alpha_D = 0 the cross-section is a circle, so both give
 * the same orbit mod pi; they differ in whether the flip counts as a
 * rotation (tumbling) or a jump back (swinging).
 *   VF_RESET_NEAREST (default): the pi/4 + k pi nearest to theta.  Near
 *     alpha_D = 0 the exact flow itself flips theta by -pi/2 or +pi/2
 *     within O(alpha_D / shear); the nearest representative is the side that
 *     flip takes (up to O(reset_alpha)), so results converge as the reset
 *     resolution is refined: the exact flow's limit.
 *   VF_RESET_PAPER: k = floor((theta + pi/2)/pi), the paper's literal
 *     "set theta = pi/4" in its branch [-pi/2, pi/2): the event is met with
 *     theta in (-pi/2, 0) + k pi, so the jump is always upward.  Orbits that
 *     the flow would flip downward are then counted as swinging whenever the
 *     integrator resolves alpha_D = 0 coarsely enough to meet the event:
 *     results depend on the step / reset resolution (see results/README.md). */
typedef enum {
  VF_RESET_PAPER = 0,
  VF_RESET_NEAREST = 1
} vf_reset_rule;

/* The reset event is met where alpha_D falls to this fraction of
 * params.reset_alpha (the restart level). */
#define VF_DYN_EVENT_FRACTION 0.5

/* theta after a reset at unwrapped theta under rule (VF_RESET_*). */
double vf_reset_theta(int rule, double theta);

/* Work limit of one vf_dyn_run (params.ode.max_steps): 1e7 steps, about
 * 5 s of rk4 and 15 s of adaptive rk8pd on one core (2e6 rk4 and 7e5
 * rk8pd steps/s measured with `vesflow run`).  Beyond it vf_dyn_run returns
 * VF_EWORK with the samples so far delivered, instead of running for hours
 * (e.g. t_end = 1e9 adaptive). */
#define VF_DYN_MAX_STEPS_DEFAULT 10000000UL

typedef struct {
  vf_ode_method method; /* VF_ODE_RK4 (default), VF_ODE_ADAPTIVE, VF_ODE_HEUN */
  vf_ode_params ode;    /* step, tolerances, event tolerance (ode.h defaults,
                           except h = 1e-3, rtol = 1e-10, atol = 1e-12,
                           max_events_per_step = 1, and the work limit
                           max_steps = VF_DYN_MAX_STEPS_DEFAULT) */
  double t_end;         /* end time (reduced, t/tau), > 0; default 100 */
  double dt_out;        /* output interval, > 0; default 0.05 */
  double reset_alpha;   /* alpha_D restarted from after a reset, in
                           [1e-14, 1e-4]; default 1e-10 */
  int fixed_shape;      /* 0 (default): full model; 1: alpha_D frozen */
  int reset_rule;       /* vf_reset_rule; default VF_RESET_NEAREST */
  unsigned long seed;   /* Heun RNG seed; default 1 */
} vf_dyn_params;

/* Fill *p with the defaults documented above. */
void vf_dyn_params_default(vf_dyn_params *p);
/* VF_SUCCESS or VF_EINVAL with a one-line reason in msg (if non-NULL). */
int vf_dyn_params_check(const vf_dyn_params *p, char *msg, size_t msglen);

/* One output sample. */
typedef struct {
  double t;              /* reduced time */
  double alpha;          /* alpha_D in [0, alpha_max] */
  double theta;          /* unwrapped inclination angle (radians) */
  unsigned long resets;  /* resets so far */
} vf_dyn_sample;

/* Called at t = t_start, t_start + k dt_out and t_end.  Return 0 to
 * continue, > 0 to stop (vf_dyn_run returns VF_SUCCESS early), < 0 fatal
 * (VF_ECALLBACK). */
typedef int (*vf_dyn_sample_fn)(const vf_dyn_sample *smp, void *params);

/* Record of one reset, passed to the optional reset hook. */
typedef struct {
  double t;             /* located event time */
  double s_located;     /* s at the event */
  double alpha_located; /* alpha_D at the event: VF_DYN_EVENT_FRACTION *
                           reset_alpha to ~1e-12 when located; below it for
                           a step-end reset (see Noise above) */
  double theta_before;  /* unwrapped theta at the event */
  double theta_after;   /* pi/4 + k pi */
  unsigned long index;  /* 1 for the first reset */
} vf_dyn_reset_info;

typedef void (*vf_dyn_reset_fn)(const vf_dyn_reset_info *info, void *params);

typedef struct vf_dyn vf_dyn;

/* Allocate a trajectory workspace for model m (borrowed).  p may be NULL
 * (defaults).  NULL and *status = VF_EINVAL / VF_ENOMEM on failure. */
vf_dyn *vf_dyn_alloc(const vf_model *m, const vf_dyn_params *p, int *status);
void vf_dyn_free(vf_dyn *d);

/* Optional hook called at every reset (NULL to remove). */
void vf_dyn_set_reset_hook(vf_dyn *d, vf_dyn_reset_fn fn, void *params);

/* Start at t = 0 from alpha0 in (0, alpha_max] and finite theta0; resets the
 * counter and reseeds the RNG with params.seed.  VF_EINVAL otherwise. */
int vf_dyn_set(vf_dyn *d, double alpha0, double theta0);

/* One step of the integrator, not beyond t_limit (> current t).  Status as
 * vf_ode_solver_step (VF_SUCCESS, VF_ESTEP, VF_ECALLBACK, ...). */
int vf_dyn_step(vf_dyn *d, double t_limit);

/* The current state. */
void vf_dyn_get(const vf_dyn *d, vf_dyn_sample *out);

/* Convenience driver: from the current state to params.t_end, sampling every
 * params.dt_out through fn (may be NULL).  Allocates nothing.  VF_EWORK when
 * params.ode.max_steps steps did not reach t_end (the work limit). */
int vf_dyn_run(vf_dyn *d, vf_dyn_sample_fn fn, void *params);

/* The underlying solver (statistics: steps, events, splits). */
const vf_ode_solver *vf_dyn_solver(const vf_dyn *d);

#ifdef __cplusplus
}
#endif
#endif
