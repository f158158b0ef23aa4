/* dynamics.c -- vesicle trajectories with the alpha_D = 0 reset rule (see
 * include/vesflow/dynamics.h for the rules and their justification). */
#include "vesflow/dynamics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vesflow/status.h"
#include "status_internal.h"

#define VF_DYN_PI 3.14159265358979323846

struct vf_dyn {
  const vf_model *m;
  vf_dyn_params par;
  vf_ode_solver *solver;
  vf_ode_system sys;
  vf_ode_event ev;
  double am, smax;       /* alpha_max, s_max */
  double delta;          /* alpha_max - s_max^2 (rounding of s_max) */
  double u_reset;        /* u of reset_alpha (restart point) */
  double u_event;        /* u of reset_alpha / 2 (where the reset applies) */
  double B_fixed;        /* fixed-shape mode: B(alpha0) */
  double shear;          /* fixed-shape mode: shear at vf_dyn_set */
  double g_theta_fixed;  /* fixed-shape mode: theta noise amplitude */
  unsigned long resets;
  vf_dyn_reset_fn hook;
  void *hook_params;
};

void vf_dyn_params_default(vf_dyn_params *p) {
  p->method = VF_ODE_RK4;
  vf_ode_params_default(&p->ode);
  p->ode.h = 1e-3;
  p->ode.rtol = 1e-10;
  p->ode.atol = 1e-12;
  p->ode.max_events_per_step = 1; /* one located reset per step (dynamics.h) */
  p->ode.max_steps = VF_DYN_MAX_STEPS_DEFAULT; /* work limit of vf_dyn_run */
  p->t_end = 100.0;
  p->dt_out = 0.05;
  p->reset_alpha = 1e-10;
  p->fixed_shape = 0;
  p->reset_rule = VF_RESET_NEAREST;
  p->seed = 1;
}

double vf_reset_theta(int rule, double theta) {
  double k = rule == VF_RESET_PAPER
                 ? floor((theta + 0.5 * VF_DYN_PI) / VF_DYN_PI)
                 : nearbyint((theta - 0.25 * VF_DYN_PI) / VF_DYN_PI);
  return 0.25 * VF_DYN_PI + k * VF_DYN_PI;
}

int vf_dyn_params_check(const vf_dyn_params *p, char *msg, size_t n) {
  if (!p) return vf__invalid(msg, n, "dynamics params: NULL");
  if (p->method != VF_ODE_RK4 && p->method != VF_ODE_ADAPTIVE && p->method != VF_ODE_HEUN)
    return vf__invalid(msg, n, "method must be rk4, adaptive or heun");
  if (!isfinite(p->t_end) || !(p->t_end > 0)) return vf__invalid(msg, n, "t_end must be finite and > 0");
  if (!isfinite(p->dt_out) || !(p->dt_out > 0)) return vf__invalid(msg, n, "dt_out must be finite and > 0");
  if (!(p->reset_alpha >= 1e-14 && p->reset_alpha <= 1e-4))
    return vf__invalid(msg, n, "reset_alpha must lie in [1e-14, 1e-4]");
  if (p->fixed_shape != 0 && p->fixed_shape != 1) return vf__invalid(msg, n, "fixed_shape must be 0 or 1");
  if (p->reset_rule != VF_RESET_PAPER && p->reset_rule != VF_RESET_NEAREST)
    return vf__invalid(msg, n, "reset_rule must be VF_RESET_PAPER or VF_RESET_NEAREST");
  return vf_ode_params_check(&p->ode, msg, n);
}

/* ---- the integration coordinate ---------------------------------------
 * The state is y = (u, theta), u = s_max - s (s = sqrt(alpha_max - alpha_D),
 * model.h): alpha_D = u (2 s_max - u) + delta.  Near the oblate end
 * alpha_D ~ 2 s_max u is then resolved to its own relative precision, where
 * s ~ s_max would resolve it only to ~1e-16 absolute: at alpha_D ~ 1e-12 the
 * theta rate (shear/2) B cos 2theta, B ~ 1/alpha_D ~ 1e12, would carry a
 * rounding noise of 1e-4 relative and no error-controlled step would be
 * accepted ("step size below its minimum" as the flow turns theta by pi/2
 * within O(alpha_D / shear)).  Near alpha_max (u ~ s_max) s is resolved to
 * ~1e-16 absolute, enough there: the field is smooth in s.  u = s_max - s is
 * an affine change of s, so fixed-step methods take the same steps. */

static double alpha_of_u(const vf_dyn *d, double u) {
  return u * (2.0 * d->smax - u) + d->delta;
}

/* u of alpha_D in [0, alpha_max], without the cancellation of s_max - s:
 * s_max - sqrt(am - a) = (a - delta) / (s_max + sqrt(am - a)). */
static double u_of_alpha(const vf_dyn *d, double alpha) {
  double r = d->am - alpha;
  return (alpha - d->delta) / (d->smax + sqrt(r > 0 ? r : 0.0));
}

/* Below this alpha_D the theta rate is evaluated from the accurate alpha_D
 * (vf_model_rhs_alpha) rather than from s inside vf_model_rhs: the two
 * agree to rounding above it (alpha_D's relative rounding in s is
 * 1e-16 / alpha_D). */
#define VF_DYN_ALPHA_ACCURATE 1e-4

/* The field in (u, theta) at alpha_D > 0 (u in (0, 2 s_max)). */
static int field_u(const vf_dyn *d, double u, double theta, double f[2]) {
  double y[2] = {d->smax - u, theta}, fs[2];
  if (vf_model_rhs(d->m, y, fs) != VF_SUCCESS) return 1;
  f[0] = -fs[0];
  f[1] = fs[1];
  double alpha = alpha_of_u(d, u), da;
  if (y[0] > 0.0 && alpha < VF_DYN_ALPHA_ACCURATE &&
      vf_model_rhs_alpha(d->m, alpha, theta, &da, &f[1]) != VF_SUCCESS)
    return 1;
  return 0;
}

/* Beyond the oblate end (u < 0, i.e. alpha_D < 0) the state is the
 * ellipsoid (-alpha_D, theta + pi/2) (axes a1, a2 exchanged): its mirror
 * point u' = u_of_alpha(-alpha_D) in (0, s_max].  Returns 0 and the mirror
 * point, or 1 (recoverable) at alpha_D = 0 or beyond alpha_D = -alpha_max. */
static int mirror(const vf_dyn *d, const double y[2], double ym[2]) {
  double alpha_m = -alpha_of_u(d, y[0]);
  if (!(alpha_m > 0.0 && alpha_m < d->am)) return 1;
  ym[0] = u_of_alpha(d, alpha_m);
  ym[1] = y[1] + 0.5 * VF_DYN_PI;
  return ym[0] > 0.0 ? 0 : 1;
}

static int dyn_rhs(double t, const double y[], double f[], void *p) {
  (void)t;
  const vf_dyn *d = p;
  if (!isfinite(y[0]) || !isfinite(y[1])) return 1;
  if (d->par.fixed_shape) {
    f[0] = 0.0; /* alpha_D frozen */
    f[1] = 0.5 * d->shear * (-1.0 + d->B_fixed * cos(2.0 * y[1])); /* docs/model.md 5 */
    return 0;
  }
  if (y[0] > 0.0) return field_u(d, y[0], y[1], f);
  double ym[2], fm[2];
  if (mirror(d, y, ym) || field_u(d, ym[0], ym[1], fm)) return 1;
  /* alpha = -alpha' => -2 s ds/dt = 2 s' ds'/dt, and du = -ds */
  f[0] = -((d->smax - ym[0]) / (d->smax - y[0])) * fm[0];
  f[1] = fm[1];
  return 0;
}

static int dyn_noise(double t, const double y[], double g[], void *p) {
  (void)t;
  const vf_dyn *d = p;
  if (!isfinite(y[0]) || !isfinite(y[1])) return 1;
  if (d->par.fixed_shape) {
    g[0] = 0.0;
    g[1] = d->g_theta_fixed;
    return 0;
  }
  if (y[0] > 0.0) {
    double ys[2] = {d->smax - y[0], y[1]};
    return vf_model_noise(d->m, ys, g) == VF_SUCCESS ? 0 : 1; /* |g_u| = |g_s| */
  }
  double ym[2], gm[2];
  if (mirror(d, y, ym)) return 1;
  double ysm[2] = {d->smax - ym[0], ym[1]};
  if (vf_model_noise(d->m, ysm, gm) != VF_SUCCESS) return 1;
  g[0] = ((d->smax - ym[0]) / (d->smax - y[0])) * gm[0];
  g[1] = gm[1];
  return 0;
}

/* alpha_D = alpha_max is a reflecting boundary for the noise. */
static int dyn_project(double t, double y[], void *p) {
  const vf_dyn *d = p;
  (void)t;
  if (y[0] <= d->smax) return 0; /* s = s_max - u >= 0 */
  y[0] = 2.0 * d->smax - y[0];     /* s -> -s */
  return 1;
}

/* ---- the reset event --------------------------------------------------- */

/* The event: alpha_D falls to VF_DYN_EVENT_FRACTION * reset_alpha
 * (dynamics.h). */
static double dyn_event(double t, const double y[], void *p) {
  (void)t;
  const vf_dyn *d = p;
  return y[0] - d->u_event; /* > 0 while alpha_D > reset_alpha / 2 */
}

static int dyn_reset(double t, double y[], void *p) {
  vf_dyn *d = p;
  vf_dyn_reset_info info;
  info.t = t;
  info.s_located = d->smax - y[0];
  info.alpha_located = alpha_of_u(d, y[0]);
  info.theta_before = y[1];
  y[1] = vf_reset_theta(d->par.reset_rule, y[1]); /* docs/model.md 5 */
  y[0] = d->u_reset;
  info.theta_after = y[1];
  info.index = ++d->resets;
  if (d->hook) d->hook(&info, d->hook_params);
  return VF_ODE_CONTINUE;
}

/* ---- workspace ---------------------------------------------------------- */

vf_dyn *vf_dyn_alloc(const vf_model *m, const vf_dyn_params *p, int *status) {
  int dummy;
  if (!status) status = &dummy;
  vf_dyn_params par;
  if (p) par = *p; else vf_dyn_params_default(&par);
  if (!m || vf_dyn_params_check(&par, NULL, 0) != VF_SUCCESS) {
    *status = VF_EINVAL;
    return NULL;
  }
  vf_dyn *d = calloc(1, sizeof *d);
  if (!d) { *status = VF_ENOMEM; return NULL; }
  d->m = m;
  d->par = par;
  d->solver = vf_ode_solver_alloc(par.method, 2, &par.ode, par.seed, status);
  if (!d->solver) {
    free(d);
    return NULL;
  }
  d->sys.rhs = dyn_rhs;
  d->sys.noise = par.method == VF_ODE_HEUN ? dyn_noise : NULL;
  d->sys.project = par.fixed_shape ? NULL : dyn_project;
  d->sys.dim = 2;
  d->sys.params = d;
  d->ev.g = dyn_event;
  d->ev.apply = dyn_reset;
  d->ev.direction = -1;
  d->ev.params = d;
  *status = VF_SUCCESS;
  return d;
}

void vf_dyn_free(vf_dyn *d) {
  if (!d) return;
  vf_ode_solver_free(d->solver);
  free(d);
}

void vf_dyn_set_reset_hook(vf_dyn *d, vf_dyn_reset_fn fn, void *params) {
  if (!d) return;
  d->hook = fn;
  d->hook_params = params;
}

int vf_dyn_set(vf_dyn *d, double alpha0, double theta0) {
  if (!d) return VF_EINVAL;
  d->am = vf_model_alpha_max(d->m);
  d->smax = vf_model_s_max(d->m);
  d->delta = fma(-d->smax, d->smax, d->am);
  if (!isfinite(alpha0) || !(alpha0 > 0) || alpha0 > d->am || !isfinite(theta0)) return VF_EINVAL;
  d->u_reset = u_of_alpha(d, d->par.reset_alpha);
  d->u_event = u_of_alpha(d, VF_DYN_EVENT_FRACTION * d->par.reset_alpha);
  d->resets = 0;
  double y0[2] = {u_of_alpha(d, alpha0), theta0};
  if (d->par.fixed_shape) {
    const vf_params *mp = vf_model_params(d->m);
    d->B_fixed = vf_model_B(d->m, alpha0);
    d->shear = mp->shear;
    d->g_theta_fixed = sqrt(mp->kT / (4.0 * VF_DYN_PI)); /* docs/model.md 5 */
    if (!isfinite(d->B_fixed)) return VF_EDOM;
  }
  vf_ode_solver_reseed(d->solver, d->par.seed);
  return vf_ode_solver_set(d->solver, &d->sys, d->par.fixed_shape ? NULL : &d->ev, 0.0, y0);
}

int vf_dyn_step(vf_dyn *d, double t_limit) {
  if (!d) return VF_EINVAL;
  return vf_ode_solver_step(d->solver, t_limit);
}

void vf_dyn_get(const vf_dyn *d, vf_dyn_sample *out) {
  if (!d || !out) return;
  const double *y = vf_ode_solver_y(d->solver);
  out->t = vf_ode_solver_t(d->solver);
  out->alpha = alpha_of_u(d, y[0]);
  out->theta = y[1];
  out->resets = d->resets;
}

typedef struct {
  vf_dyn *d;
  vf_dyn_sample_fn fn;
  void *params;
} run_ctx;

static int run_sample(double t, const double y[], void *p) {
  (void)t; (void)y;
  run_ctx *c = p;
  vf_dyn_sample smp;
  vf_dyn_get(c->d, &smp);
  return c->fn(&smp, c->params);
}

int vf_dyn_run(vf_dyn *d, vf_dyn_sample_fn fn, void *params) {
  if (!d) return VF_EINVAL;
  run_ctx ctx = {d, fn, params};
  int st = vf_ode_solver_evolve(d->solver, d->par.t_end, d->par.dt_out, fn ? run_sample : NULL, &ctx);
  return st == VF_ODE_STOPPED ? VF_SUCCESS : st;
}

const vf_ode_solver *vf_dyn_solver(const vf_dyn *d) { return d ? d->solver : NULL; }
