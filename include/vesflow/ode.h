/* vesflow/ode.h -- generic initial-value integrators with event location.
 *
 * Three methods behind one workspace (vf_ode_solver):
 *   VF_ODE_RK4       classical fixed-step 4th-order Runge-Kutta (the paper's
 *                    deterministic method);
 *   VF_ODE_ADAPTIVE  GSL odeiv2 rk8pd (Prince-Dormand 8(9) embedded pair)
 *                    with gsl_odeiv2_control_standard (a_y = 1, a_dydt = 0)
 *                    and gsl_odeiv2_evolve;
 *   VF_ODE_HEUN      stochastic Heun (explicit trapezoidal predictor-corrector,
 *                    Stratonovich) for dy = f dt + diag(g) o dW, with a
 *                    gsl_rng (mt19937) owned by the workspace and seeded by
 *                    the caller: same seed, same trajectory bit for bit.
 *                    Strong order 1/2 in general; for diagonal noise with
 *                    g_i = g_i(y_i) (commutative noise) it is strong order 1.
 *                    Weak order 1.
 *
 * Events.  An optional scalar event function g(t, y).  When g changes sign
 * over an accepted step (in the requested direction) the crossing is located
 * by a bracketing root finder (Illinois regula falsi) to a bracket width of
 * params.event_ttol in t, on
 *   RK4:      the step's own 3rd-order continuous extension (the stages of the
 *             step, no new right-hand-side evaluations);
 *   Heun:     the straight line between the step's end points (the Wong-Zakai
 *             picture of the step);
 *   adaptive: re-integration from the step start by one rk8pd step of the
 *             trial length (as accurate as the accepted step).
 * The solver then moves to the located (t*, y*), on the crossed side of the
 * bracket, and calls the event's apply callback, which may change y in
 * place (a reset); the rest of the step is integrated from there.
 *
 * Fixed steps (RK4, Heun) run on the grid t0 + n h: a step that must stop at
 * an output time in between is shortened and the next one completes the grid
 * interval, so output times never shift the grid.  A recoverable callback
 * failure (> 0) splits the failed interval into halves (recursively, at most
 * params.max_halvings times); for Heun the Brownian increment is split with
 * the Brownian bridge, so the path stays the same.
 *
 * Callbacks follow the SUNDIALS convention: 0 success, > 0 recoverable (the
 * solver retries with a smaller step), < 0 fatal (the solver returns
 * VF_ECALLBACK).  A right-hand side that returns 0 with a non-finite value is
 * treated as recoverable.
 *
 * Threads.  A solver is used by one thread at a time; solvers are
 * independent (no global or static mutable state, the RNG is per solver). */
#ifndef VESFLOW_ODE_H
#define VESFLOW_ODE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* dydt = f(t, y); y and dydt have length dim. */
typedef int (*vf_ode_rhs_fn)(double t, const double y[], double dydt[],
                             void *params);
/* Diagonal Stratonovich noise amplitudes g[i] (length dim): the SDE is
 * dy_i = f_i dt + g_i(t, y) o dW_i with independent Wiener processes W_i. */
typedef int (*vf_ode_noise_fn)(double t, const double y[], double g[],
                               void *params);
/* Optional projection applied to the state after every accepted (sub)step
 * (e.g. a reflecting boundary).  Return 0 if y is unchanged, 1 if y was
 * changed, < 0 for a fatal error. */
typedef int (*vf_ode_project_fn)(double t, double y[], void *params);

typedef struct {
  vf_ode_rhs_fn rhs;         /* required */
  vf_ode_noise_fn noise;     /* NULL: no noise (Heun is then deterministic RK2) */
  vf_ode_project_fn project; /* NULL: none */
  size_t dim;                /* >= 1 */
  void *params;              /* passed to every callback */
} vf_ode_system;

/* Scalar event function; must be finite. */
typedef double (*vf_ode_event_fn)(double t, const double y[], void *params);
/* Called at the located event with the state on the crossed side; may modify
 * y in place.  Return VF_ODE_CONTINUE (0), VF_ODE_STOP (1: stop the
 * integration at the event), or < 0 (fatal). */
typedef int (*vf_ode_apply_fn)(double t, double y[], void *params);

enum { VF_ODE_CONTINUE = 0, VF_ODE_STOP = 1 };

/* Informational return of vf_ode_solver_step / vf_ode_solver_evolve: the
 * integration was stopped on request (event apply or sample callback); not
 * an error.  Distinct from every VF_* code of status.h. */
enum { VF_ODE_STOPPED = 64 };

typedef struct {
  vf_ode_event_fn g;       /* required */
  vf_ode_apply_fn apply;   /* NULL: locate and stop (as if it returned STOP) */
  int direction;           /* -1: g from > 0 to <= 0; +1: from < 0 to >= 0;
                              0: either */
  void *params;
} vf_ode_event;

typedef enum { VF_ODE_RK4 = 0, VF_ODE_ADAPTIVE = 1, VF_ODE_HEUN = 2 } vf_ode_method;

/* Method name ("rk4", "adaptive", "heun"); never NULL. */
const char *vf_ode_method_name(vf_ode_method m);

typedef struct {
  double h;                 /* fixed step (rk4, heun) or initial step
                               (adaptive); > 0; default 1e-3 */
  double rtol;              /* adaptive relative tolerance, default 1e-10 */
  double atol;              /* adaptive absolute tolerance, default 1e-12 */
  double h_max;             /* adaptive largest step, 0 = unlimited (default) */
  int max_halvings;         /* fixed step: splits of one interval after
                               recoverable failures, [0, 60], default 30 */
  double event_ttol;        /* event bracket width in t, > 0, default 1e-13 */
  int event_maxiter;        /* root-finder iterations per event, default 200 */
  int max_events_per_step;  /* fixed step: located events per grid step,
                               [1, 1000], default 16; a further crossing in
                               the same step (chattering, e.g. noise pushing
                               straight back after a reset) is applied at the
                               step end without location (counted by
                               vf_ode_solver_nevents_unlocated) */
  unsigned long max_steps;  /* work limit: steps per vf_ode_solver_evolve
                               call, >= 1, default 1e9; one more returns
                               VF_EWORK with the state at the last step
                               (the samples so far delivered) */
} vf_ode_params;

/* Fill *p with the defaults documented above. */
void vf_ode_params_default(vf_ode_params *p);
/* VF_SUCCESS or VF_EINVAL (msg, if non-NULL, names the bad field). */
int vf_ode_params_check(const vf_ode_params *p, char *msg, size_t msglen);

typedef struct vf_ode_solver vf_ode_solver;

/* Allocate a solver for systems of dimension dim.  p may be NULL
 * (defaults); it is copied.  seed initialises the Heun RNG (ignored by the
 * deterministic methods).  Returns NULL and *status = VF_EINVAL / VF_ENOMEM
 * on failure (status may be NULL). */
vf_ode_solver *vf_ode_solver_alloc(vf_ode_method method, size_t dim,
                                   const vf_ode_params *p, unsigned long seed,
                                   int *status);
void vf_ode_solver_free(vf_ode_solver *s);

/* Start an integration of sys (borrowed; must outlive the integration) at
 * (t0, y0), with an optional event (copied; NULL for none).  sys->dim must
 * equal the solver's dimension.  Counters are reset, the RNG is not (see
 * vf_ode_solver_reseed).  VF_EINVAL on bad input. */
int vf_ode_solver_set(vf_ode_solver *s, const vf_ode_system *sys,
                      const vf_ode_event *ev, double t0, const double y0[]);

/* Reseed the Heun RNG (the stream restarts as after alloc with this seed). */
void vf_ode_solver_reseed(vf_ode_solver *s, unsigned long seed);

/* Advance by one step, never beyond t_limit (> current t).  Fixed step:
 * to the next grid point or t_limit, whichever comes first (a t_limit
 * within 1e-9 h below a grid point counts as that grid point, so output
 * times computed as t0 + k dt_out do not leave 1e-16-long steps).  Adaptive: one
 * accepted step.  Returns VF_SUCCESS, VF_ODE_STOPPED (an event stopped the
 * integration; the state is at the event), VF_ESTEP (step halving exhausted
 * or GSL step underflow), VF_ECALLBACK (a callback failed fatally),
 * VF_EMAXITER (event location did not converge), VF_EFAILED, VF_EINVAL. */
int vf_ode_solver_step(vf_ode_solver *s, double t_limit);

/* One Heun step of length h with caller-supplied Wiener increments dw[dim]
 * (for convergence studies with coupled paths); events, halving and
 * projection as in vf_ode_solver_step.  VF_EINVAL unless the method is Heun. */
int vf_ode_solver_step_dw(vf_ode_solver *s, double h, const double dw[]);

/* Sample callback: called at every output time with the current state.
 * Return 0 to continue, > 0 to stop (the driver returns VF_ODE_STOPPED),
 * < 0 fatal (VF_ECALLBACK). */
typedef int (*vf_ode_sample_fn)(double t, const double y[], void *params);

/* Convenience driver: integrate from the current time to t_end, calling
 * sample at the current time, then at t_start + k dt_out (k = 1, 2, ...)
 * and at t_end.  dt_out > 0.  sample may be NULL.  Allocates nothing. */
int vf_ode_solver_evolve(vf_ode_solver *s, double t_end, double dt_out,
                         vf_ode_sample_fn sample, void *sample_params);

/* Current time and state (length dim, owned by the solver). */
double vf_ode_solver_t(const vf_ode_solver *s);
const double *vf_ode_solver_y(const vf_ode_solver *s);
size_t vf_ode_solver_dim(const vf_ode_solver *s);
vf_ode_method vf_ode_solver_method(const vf_ode_solver *s);
/* Statistics since the last vf_ode_solver_set. */
unsigned long vf_ode_solver_nsteps(const vf_ode_solver *s);  /* accepted (sub)steps */
unsigned long vf_ode_solver_nevents(const vf_ode_solver *s); /* located events */
unsigned long vf_ode_solver_nsplits(const vf_ode_solver *s); /* fixed-step halvings */
/* Events applied at a step end because the per-step budget was spent
 * (included in nevents). */
unsigned long vf_ode_solver_nevents_unlocated(const vf_ode_solver *s);
/* Time of the last located event (NAN if none). */
double vf_ode_solver_last_event_t(const vf_ode_solver *s);

#ifdef __cplusplus
}
#endif
#endif
