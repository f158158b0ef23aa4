/* ode.c -- RK4, adaptive GSL rk8pd and stochastic Heun with event location
 * (see include/vesflow/ode.h for the contract). */
#include "vesflow/ode.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "vesflow/status.h"
#include "status_internal.h"

/* Relative slack (in units of h) below which an output time is taken to
 * coincide with a grid point of the fixed-step methods: output times are
 * computed as t0 + k dt_out, grid points as t0 + n h, and the two differ by
 * rounding only. */
#define VF_ODE_GRID_SLACK 1e-9

struct vf_ode_solver {
  vf_ode_method method;
  size_t dim;
  vf_ode_params par;
  const vf_ode_system *sys; /* borrowed */
  vf_ode_event ev;
  int have_event;

  double t;
  double *y;
  double t_grid0;          /* fixed step: grid origin */
  unsigned long grid_n;    /* fixed step: index of the last grid point reached */

  /* Scratch. */
  double *y1;    /* trial end state */
  double *ytmp;  /* stage / dense-output state */
  double *k[4];  /* RK4 stages; Heun: f0, f1, g0, g1 */
  double *dwbuf; /* Heun: frames of 2*dim Wiener increments */
  int nframes, frame;
  gsl_rng *rng;

  /* Adaptive (GSL odeiv2). */
  gsl_odeiv2_step *gstep;
  gsl_odeiv2_step *gloc; /* second stepper used only to re-step for events */
  gsl_odeiv2_control *gctl;
  gsl_odeiv2_evolve *gevo;
  gsl_odeiv2_system gsys;
  double h_adapt;
  double *y0;   /* adaptive: step start */
  double *yerr;
  int cb_status; /* last non-zero user status seen through GSL */

  double g_prev; /* event function at the current state */
  int events_this_step;
  unsigned long nsteps, nevents, nsplits, nevents_unlocated;
  double last_event_t;
};

const char *vf_ode_method_name(vf_ode_method m) {
  switch (m) {
  case VF_ODE_RK4: return "rk4";
  case VF_ODE_ADAPTIVE: return "adaptive";
  case VF_ODE_HEUN: return "heun";
  default: return "unknown";
  }
}

void vf_ode_params_default(vf_ode_params *p) {
  p->h = 1e-3;
  p->rtol = 1e-10;
  p->atol = 1e-12;
  p->h_max = 0.0;
  p->max_halvings = 30;
  p->event_ttol = 1e-13;
  p->event_maxiter = 200;
  p->max_events_per_step = 16;
  p->max_steps = 1000000000UL;
}

int vf_ode_params_check(const vf_ode_params *p, char *msg, size_t n) {
  if (!p) return vf__invalid(msg, n, "ode params: NULL");
  if (!(p->h > 0) || !isfinite(p->h)) return vf__invalid(msg, n, "ode h must be finite and > 0");
  if (!(p->rtol >= 0) || !(p->atol >= 0) || !(p->rtol + p->atol > 0) ||
      !isfinite(p->rtol) || !isfinite(p->atol))
    return vf__invalid(msg, n, "ode rtol, atol must be >= 0, finite, not both 0");
  if (!(p->h_max >= 0) || !isfinite(p->h_max)) return vf__invalid(msg, n, "ode h_max must be >= 0 (0 = unlimited)");
  if (p->max_halvings < 0 || p->max_halvings > 60) return vf__invalid(msg, n, "ode max_halvings must be in [0, 60]");
  if (!(p->event_ttol > 0) || !isfinite(p->event_ttol)) return vf__invalid(msg, n, "ode event_ttol must be > 0");
  if (p->event_maxiter < 1) return vf__invalid(msg, n, "ode event_maxiter must be >= 1");
  if (p->max_events_per_step < 1 || p->max_events_per_step > 1000)
    return vf__invalid(msg, n, "ode max_events_per_step must be in [1, 1000]");
  if (p->max_steps < 1) return vf__invalid(msg, n, "ode max_steps must be >= 1");
  return VF_SUCCESS;
}

static int all_finite(const double *v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* ---- GSL trampolines: map the SUNDIALS convention onto odeiv2's (any
 * non-success except GSL_EBADFUNC makes evolve retry with a smaller step). */
static int gsl_rhs_tramp(double t, const double y[], double f[], void *p) {
  vf_ode_solver *s = p;
  int st = s->sys->rhs(t, y, f, s->sys->params);
  if (st == 0 && !all_finite(f, s->dim)) st = 1;
  if (st == 0) return GSL_SUCCESS;
  s->cb_status = st;
  return st > 0 ? GSL_EDOM : GSL_EBADFUNC;
}

void vf_ode_solver_free(vf_ode_solver *s) {
  if (!s) return;
  free(s->y);
  free(s->y1);
  free(s->ytmp);
  for (int i = 0; i < 4; ++i) free(s->k[i]);
  free(s->dwbuf);
  free(s->y0);
  free(s->yerr);
  if (s->rng) gsl_rng_free(s->rng);
  if (s->gevo) gsl_odeiv2_evolve_free(s->gevo);
  if (s->gctl) gsl_odeiv2_control_free(s->gctl);
  if (s->gstep) gsl_odeiv2_step_free(s->gstep);
  if (s->gloc) gsl_odeiv2_step_free(s->gloc);
  free(s);
}

static int alloc_adaptive(vf_ode_solver *s) {
  s->gstep = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, s->dim);
  s->gloc = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, s->dim);
  s->gctl = gsl_odeiv2_control_standard_new(s->par.atol, s->par.rtol, 1.0, 0.0);
  s->gevo = gsl_odeiv2_evolve_alloc(s->dim);
  s->y0 = malloc(s->dim * sizeof(double));
  s->yerr = malloc(s->dim * sizeof(double));
  return s->gstep && s->gloc && s->gctl && s->gevo && s->y0 && s->yerr;
}

vf_ode_solver *vf_ode_solver_alloc(vf_ode_method method, size_t dim,
                                   const vf_ode_params *p, unsigned long seed,
                                   int *status) {
  int dummy;
  if (!status) status = &dummy;
  vf_ode_params par;
  if (p) par = *p; else vf_ode_params_default(&par);
  if (dim < 1 || dim > (1u << 24) ||
      (method != VF_ODE_RK4 && method != VF_ODE_ADAPTIVE && method != VF_ODE_HEUN) ||
      vf_ode_params_check(&par, NULL, 0) != VF_SUCCESS) {
    *status = VF_EINVAL;
    return NULL;
  }
  vf_ode_solver *s = calloc(1, sizeof *s);
  if (!s) { *status = VF_ENOMEM; return NULL; }
  s->method = method;
  s->dim = dim;
  s->par = par;
  int ok = 1;
  s->y = malloc(dim * sizeof(double));
  s->y1 = malloc(dim * sizeof(double));
  s->ytmp = malloc(dim * sizeof(double));
  for (int i = 0; i < 4; ++i) ok = ok && (s->k[i] = malloc(dim * sizeof(double)));
  ok = ok && s->y && s->y1 && s->ytmp;
  if (ok && method == VF_ODE_HEUN) {
    /* One frame per nesting level of fixed_advance: halvings, event
     * remainders and the top-level step. */
    s->nframes = par.max_halvings + par.max_events_per_step + 2;
    s->dwbuf = malloc((size_t)s->nframes * 2 * dim * sizeof(double));
    s->rng = gsl_rng_alloc(gsl_rng_mt19937);
    ok = s->dwbuf && s->rng;
    if (ok) gsl_rng_set(s->rng, seed);
  }
  if (ok && method == VF_ODE_ADAPTIVE) ok = alloc_adaptive(s);
  if (!ok) {
    vf_ode_solver_free(s);
    *status = VF_ENOMEM;
    return NULL;
  }
  s->gsys.function = gsl_rhs_tramp;
  s->gsys.jacobian = NULL;
  s->gsys.dimension = dim;
  s->gsys.params = s;
  s->last_event_t = NAN;
  *status = VF_SUCCESS;
  return s;
}

void vf_ode_solver_reseed(vf_ode_solver *s, unsigned long seed) {
  if (s && s->rng) gsl_rng_set(s->rng, seed);
}

static int event_value(vf_ode_solver *s, double t, const double *y, double *g) {
  *g = s->ev.g(t, y, s->ev.params);
  return isfinite(*g) ? VF_SUCCESS : VF_EFAILED;
}

int vf_ode_solver_set(vf_ode_solver *s, const vf_ode_system *sys,
                      const vf_ode_event *ev, double t0, const double y0[]) {
  if (!s || !sys || !sys->rhs || sys->dim != s->dim || !y0 || !isfinite(t0) ||
      !all_finite(y0, s->dim))
    return VF_EINVAL;
  if (ev && (!ev->g || ev->direction < -1 || ev->direction > 1)) return VF_EINVAL;
  s->sys = sys;
  s->have_event = ev != NULL;
  if (ev) s->ev = *ev;
  s->t = t0;
  memcpy(s->y, y0, s->dim * sizeof(double));
  s->t_grid0 = t0;
  s->grid_n = 0;
  s->nsteps = s->nevents = s->nsplits = s->nevents_unlocated = 0;
  s->last_event_t = NAN;
  if (s->method == VF_ODE_ADAPTIVE) {
    gsl_odeiv2_evolve_reset(s->gevo);
    gsl_odeiv2_step_reset(s->gstep);
    s->h_adapt = s->par.h;
  }
  if (s->have_event) return event_value(s, t0, s->y, &s->g_prev);
  return VF_SUCCESS;
}

/* ---- event location ---------------------------------------------------- */

/* Has g moved from g0 to the other side (direction permitting)? */
static int crossed(int direction, double g0, double g1) {
  if (g0 > 0 && g1 <= 0) return direction <= 0;
  if (g0 < 0 && g1 >= 0) return direction >= 0;
  return 0;
}

/* State at the fraction sigma of the current trial step, written to ytmp. */
typedef int (*dense_fn)(vf_ode_solver *s, double t_a, double H, double sigma);

/* RK4 continuous extension of order 3 (Hairer-Norsett-Wanner, Solving ODE I,
 * sec. II.6): b1 = sig - 3/2 sig^2 + 2/3 sig^3, b2 = b3 = sig^2 - 2/3 sig^3,
 * b4 = -1/2 sig^2 + 2/3 sig^3; it equals the RK4 step at sig = 1. */
static int dense_rk4(vf_ode_solver *s, double t_a, double H, double sig) {
  (void)t_a;
  double s2 = sig * sig, s3 = s2 * sig;
  double b1 = sig - 1.5 * s2 + s3 * (2.0 / 3.0);
  double b23 = s2 - s3 * (2.0 / 3.0);
  double b4 = -0.5 * s2 + s3 * (2.0 / 3.0);
  for (size_t i = 0; i < s->dim; ++i)
    s->ytmp[i] = s->y[i] + H * (b1 * s->k[0][i] + b23 * (s->k[1][i] + s->k[2][i]) +
                                b4 * s->k[3][i]);
  return VF_SUCCESS;
}

/* Heun: the straight line between the step's end points. */
static int dense_linear(vf_ode_solver *s, double t_a, double H, double sig) {
  (void)H; (void)t_a;
  for (size_t i = 0; i < s->dim; ++i)
    s->ytmp[i] = s->y[i] + sig * (s->y1[i] - s->y[i]);
  return VF_SUCCESS;
}

/* Adaptive: one rk8pd step of length sig*H from the saved step start. */
static int dense_restep(vf_ode_solver *s, double t_a, double H, double sig) {
  memcpy(s->ytmp, s->y0, s->dim * sizeof(double));
  if (sig <= 0) return VF_SUCCESS;
  gsl_odeiv2_step_reset(s->gloc);
  s->cb_status = 0;
  int st = gsl_odeiv2_step_apply(s->gloc, t_a, sig * H, s->ytmp, s->yerr, NULL,
                                 NULL, &s->gsys);
  if (st == GSL_SUCCESS) return VF_SUCCESS;
  return s->cb_status < 0 ? VF_ECALLBACK : VF_EFAILED;
}

/* Locate the crossing of g on the step [t_a, t_a + H] (g0 at sigma = 0, g1
 * at sigma = 1, opposite sides) by the Illinois variant of regula falsi,
 * until the bracket is narrower than event_ttol in t.  On return ytmp holds
 * the state at *sig_out, the end of the bracket on the crossed side. */
static int locate_event(vf_ode_solver *s, dense_fn dense, double t_a, double H,
                        double g0, double g1, double *sig_out) {
  double a = 0.0, fa = g0, b = 1.0, fb = g1;
  int side = 0, st;
  for (int it = 0; it < s->par.event_maxiter; ++it) {
    if ((b - a) * H <= s->par.event_ttol || fb == 0.0) {
      *sig_out = b;
      return dense(s, t_a, H, b);
    }
    double c = (a * fb - b * fa) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if ((st = dense(s, t_a, H, c)) != VF_SUCCESS) return st;
    double fc;
    if ((st = event_value(s, t_a + c * H, s->ytmp, &fc)) != VF_SUCCESS) return st;
    if (crossed(0, g0, fc) || fc == 0.0) {
      b = c; fb = fc;
      if (side == +1) fa *= 0.5; /* Illinois: the other end was kept twice */
      side = +1;
    } else {
      a = c; fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    }
  }
  return VF_EMAXITER;
}

/* Apply the event at (t*, ystar): move the state there and call apply. */
static int fire_event(vf_ode_solver *s, double t_star, const double *ystar) {
  memcpy(s->y, ystar, s->dim * sizeof(double));
  s->t = t_star;
  s->nevents++;
  s->last_event_t = t_star;
  s->events_this_step++;
  int st = s->ev.apply ? s->ev.apply(t_star, s->y, s->ev.params) : VF_ODE_STOP;
  if (st < 0) return VF_ECALLBACK;
  if (!all_finite(s->y, s->dim)) return VF_EFAILED;
  int est = event_value(s, s->t, s->y, &s->g_prev);
  if (est != VF_SUCCESS) return est;
  return st > 0 ? VF_ODE_STOPPED : VF_SUCCESS;
}

static int project_state(vf_ode_solver *s, int *changed) {
  *changed = 0;
  if (!s->sys->project) return VF_SUCCESS;
  int r = s->sys->project(s->t, s->y, s->sys->params);
  if (r < 0) return VF_ECALLBACK;
  *changed = r > 0;
  return all_finite(s->y, s->dim) ? VF_SUCCESS : VF_EFAILED;
}

/* ---- fixed-step methods ----------------------------------------------- */

static int eval_rhs(vf_ode_solver *s, double t, const double *y, double *f) {
  int st = s->sys->rhs(t, y, f, s->sys->params);
  if (st == 0 && !all_finite(f, s->dim)) st = 1;
  return st;
}

static int eval_noise(vf_ode_solver *s, double t, const double *y, double *g) {
  if (!s->sys->noise) {
    memset(g, 0, s->dim * sizeof(double));
    return 0;
  }
  int st = s->sys->noise(t, y, g, s->sys->params);
  if (st == 0 && !all_finite(g, s->dim)) st = 1;
  return st;
}

/* Classical RK4 step of length H from (s->t, s->y) into y1 (stages kept). */
static int trial_rk4(vf_ode_solver *s, double H) {
  const size_t n = s->dim;
  double t = s->t, *y = s->y, *tmp = s->ytmp, **k = s->k;
  int st;
  if ((st = eval_rhs(s, t, y, k[0]))) return st;
  for (size_t i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * H * k[0][i];
  if ((st = eval_rhs(s, t + 0.5 * H, tmp, k[1]))) return st;
  for (size_t i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * H * k[1][i];
  if ((st = eval_rhs(s, t + 0.5 * H, tmp, k[2]))) return st;
  for (size_t i = 0; i < n; ++i) tmp[i] = y[i] + H * k[2][i];
  if ((st = eval_rhs(s, t + H, tmp, k[3]))) return st;
  for (size_t i = 0; i < n; ++i)
    s->y1[i] = y[i] + H / 6.0 * (k[0][i] + 2.0 * (k[1][i] + k[2][i]) + k[3][i]);
  return all_finite(s->y1, n) ? 0 : 1;
}

/* Stochastic Heun step (Stratonovich, diagonal noise):
 *   predictor  yp = y + f(y) H + g(y) dW
 *   corrector  y1 = y + (f(y) + f(yp)) H/2 + (g(y) + g(yp)) dW/2. */
static int trial_heun(vf_ode_solver *s, double H, const double *dw) {
  const size_t n = s->dim;
  double t = s->t, *y = s->y, *yp = s->ytmp;
  double *f0 = s->k[0], *f1 = s->k[1], *g0 = s->k[2], *g1 = s->k[3];
  int st;
  if ((st = eval_rhs(s, t, y, f0))) return st;
  if ((st = eval_noise(s, t, y, g0))) return st;
  for (size_t i = 0; i < n; ++i) yp[i] = y[i] + f0[i] * H + g0[i] * dw[i];
  if ((st = eval_rhs(s, t + H, yp, f1))) return st;
  if ((st = eval_noise(s, t + H, yp, g1))) return st;
  for (size_t i = 0; i < n; ++i)
    s->y1[i] = y[i] + 0.5 * (f0[i] + f1[i]) * H + 0.5 * (g0[i] + g1[i]) * dw[i];
  return all_finite(s->y1, n) ? 0 : 1;
}

static double *frame_push(vf_ode_solver *s) {
  if (s->frame >= s->nframes) return NULL;
  return s->dwbuf + (size_t)(s->frame++) * 2 * s->dim;
}

static void draw_dw(vf_ode_solver *s, double H, double *dw) {
  double sd = sqrt(H);
  for (size_t i = 0; i < s->dim; ++i) dw[i] = sd * gsl_ran_gaussian_ziggurat(s->rng, 1.0);
}

static int fixed_advance(vf_ode_solver *s, double t_b, const double *dw, int depth);

/* Recoverable failure on [t, t_b]: integrate the two halves.  The Brownian
 * increment is split with the bridge: W(mid) - W(t) ~ N(dw/2, H/4). */
static int fixed_split(vf_ode_solver *s, double t_b, const double *dw, int depth) {
  if (depth >= s->par.max_halvings) return VF_ESTEP;
  double H = t_b - s->t, mid = s->t + 0.5 * H;
  const double *dw1 = NULL, *dw2 = NULL;
  s->nsplits++;
  if (dw) {
    double *buf = frame_push(s);
    if (!buf) return VF_EFAILED;
    double sd = sqrt(0.25 * H);
    for (size_t i = 0; i < s->dim; ++i) {
      buf[i] = 0.5 * dw[i] + sd * gsl_ran_gaussian_ziggurat(s->rng, 1.0);
      buf[s->dim + i] = dw[i] - buf[i];
    }
    dw1 = buf;
    dw2 = buf + s->dim;
  }
  int st = fixed_advance(s, mid, dw1, depth + 1);
  if (st == VF_SUCCESS) st = fixed_advance(s, t_b, dw2, depth + 1);
  if (dw) s->frame--;
  return st;
}

/* The trial step to t_b succeeded: look for an event, else accept y1. */
static int fixed_accept(vf_ode_solver *s, double t_b, const double *dw, int depth) {
  double H = t_b - s->t, t_a = s->t, g1 = 0.0;
  int st, changed;
  if (s->have_event) {
    if ((st = event_value(s, t_b, s->y1, &g1)) != VF_SUCCESS) return st;
    if (crossed(s->ev.direction, s->g_prev, g1) &&
        s->events_this_step >= s->par.max_events_per_step) {
      /* Budget of located events in this grid step spent (e.g. noise pushing
       * straight back across after a reset): apply the event at the step
       * end, the step-granular rule. */
      s->nsteps++;
      s->nevents_unlocated++;
      return fire_event(s, t_b, s->y1);
    }
    if (crossed(s->ev.direction, s->g_prev, g1)) {
      dense_fn dense = s->method == VF_ODE_RK4 ? dense_rk4 : dense_linear;
      double sig;
      if ((st = locate_event(s, dense, t_a, H, s->g_prev, g1, &sig)) != VF_SUCCESS) return st;
      s->nsteps++;
      if ((st = fire_event(s, t_a + sig * H, s->ytmp)) != VF_SUCCESS) return st;
      if (!(t_b > s->t)) { s->t = t_b; return VF_SUCCESS; }
      const double *dw_rem = NULL;
      if (dw) {
        /* Remainder increment W(t_b) - W(t*): the bridge gives
         * W(t*) - W(t_a) ~ N(sig dw, sig (1 - sig) H). */
        double *buf = frame_push(s);
        if (!buf) return VF_EFAILED;
        double sd = sqrt(sig * (1.0 - sig) * H);
        for (size_t i = 0; i < s->dim; ++i)
          buf[i] = dw[i] - (sig * dw[i] + sd * gsl_ran_gaussian_ziggurat(s->rng, 1.0));
        dw_rem = buf;
      }
      st = fixed_advance(s, t_b, dw_rem, depth);
      if (dw) s->frame--;
      return st;
    }
  }
  memcpy(s->y, s->y1, s->dim * sizeof(double));
  s->t = t_b;
  s->nsteps++;
  if ((st = project_state(s, &changed)) != VF_SUCCESS) return st;
  s->g_prev = g1;
  if (s->have_event && changed) return event_value(s, s->t, s->y, &s->g_prev);
  return VF_SUCCESS;
}

/* Advance the fixed-step state from s->t to t_b (dw: Heun increment over
 * the interval, NULL for RK4). */
static int fixed_advance(vf_ode_solver *s, double t_b, const double *dw, int depth) {
  double H = t_b - s->t;
  if (!(H > 0)) return VF_SUCCESS;
  int st = s->method == VF_ODE_RK4 ? trial_rk4(s, H) : trial_heun(s, H, dw);
  if (st > 0) return fixed_split(s, t_b, dw, depth);
  if (st < 0) return VF_ECALLBACK;
  return fixed_accept(s, t_b, dw, depth);
}

static int fixed_run(vf_ode_solver *s, double t_b) {
  s->events_this_step = 0;
  s->frame = 0;
  if (s->method == VF_ODE_RK4) return fixed_advance(s, t_b, NULL, 0);
  double *dw = frame_push(s);
  if (!dw) return VF_EFAILED;
  draw_dw(s, t_b - s->t, dw);
  return fixed_advance(s, t_b, dw, 0);
}

static int fixed_step(vf_ode_solver *s, double t_limit) {
  double h = s->par.h;
  double t_next = s->t_grid0 + (double)(s->grid_n + 1) * h;
  if (t_next <= s->t) { /* grid re-anchoring after step_dw or rounding */
    s->t_grid0 = s->t;
    s->grid_n = 0;
    t_next = s->t + h;
  }
  if (t_limit >= t_next - VF_ODE_GRID_SLACK * h) {
    int st = fixed_run(s, t_next);
    if (st == VF_SUCCESS) s->grid_n++;
    else if (st == VF_ODE_STOPPED) { s->t_grid0 = s->t; s->grid_n = 0; }
    return st;
  }
  return fixed_run(s, t_limit);
}

int vf_ode_solver_step_dw(vf_ode_solver *s, double h, const double dw[]) {
  if (!s || !s->sys || s->method != VF_ODE_HEUN || !(h > 0) || !isfinite(h) || !dw ||
      !all_finite(dw, s->dim))
    return VF_EINVAL;
  s->events_this_step = 0;
  s->frame = 0;
  int st = fixed_advance(s, s->t + h, dw, 0);
  s->t_grid0 = s->t;
  s->grid_n = 0;
  return st;
}

/* ---- adaptive --------------------------------------------------------- */

static int adaptive_step(vf_ode_solver *s, double t_limit) {
  double t_a = s->t;
  int st, changed;
  memcpy(s->y0, s->y, s->dim * sizeof(double));
  if (s->par.h_max > 0 && s->h_adapt > s->par.h_max) s->h_adapt = s->par.h_max;
  s->cb_status = 0;
  int gst = gsl_odeiv2_evolve_apply(s->gevo, s->gctl, s->gstep, &s->gsys, &s->t, t_limit,
                                    &s->h_adapt, s->y);
  if (gst != GSL_SUCCESS) {
    gsl_odeiv2_evolve_reset(s->gevo);
    gsl_odeiv2_step_reset(s->gstep);
    if (s->cb_status < 0) return VF_ECALLBACK;
    return gst == GSL_FAILURE ? VF_ESTEP : VF_EFAILED;
  }
  s->nsteps++;
  s->events_this_step = 0;
  if (s->have_event) {
    double g1, H = s->t - t_a, sig;
    if ((st = event_value(s, s->t, s->y, &g1)) != VF_SUCCESS) return st;
    if (crossed(s->ev.direction, s->g_prev, g1)) {
      if ((st = locate_event(s, dense_restep, t_a, H, s->g_prev, g1, &sig)) != VF_SUCCESS)
        return st;
      st = fire_event(s, t_a + sig * H, s->ytmp);
      /* The state jumped: restart GSL's history and its step size. */
      gsl_odeiv2_evolve_reset(s->gevo);
      gsl_odeiv2_step_reset(s->gstep);
      if (s->h_adapt > s->par.h) s->h_adapt = s->par.h;
      return st;
    }
    s->g_prev = g1;
  }
  if ((st = project_state(s, &changed)) != VF_SUCCESS) return st;
  if (changed) {
    gsl_odeiv2_evolve_reset(s->gevo);
    gsl_odeiv2_step_reset(s->gstep);
    if (s->have_event) return event_value(s, s->t, s->y, &s->g_prev);
  }
  return VF_SUCCESS;
}

int vf_ode_solver_step(vf_ode_solver *s, double t_limit) {
  if (!s || !s->sys || !isfinite(t_limit) || !(t_limit > s->t)) return VF_EINVAL;
  if (s->method == VF_ODE_ADAPTIVE) return adaptive_step(s, t_limit);
  return fixed_step(s, t_limit);
}

int vf_ode_solver_evolve(vf_ode_solver *s, double t_end, double dt_out,
                         vf_ode_sample_fn sample, void *sample_params) {
  if (!s || !s->sys || !isfinite(t_end) || !(t_end >= s->t) || !(dt_out > 0) ||
      !isfinite(dt_out))
    return VF_EINVAL;
  double t_start = s->t;
  /* Fixed-step output times that fall within rounding of the grid count as
   * reached (see VF_ODE_GRID_SLACK); adaptive steps land exactly. */
  double slack = s->method == VF_ODE_ADAPTIVE ? 0.0 : VF_ODE_GRID_SLACK * s->par.h;
  unsigned long steps = 0;
  int st;
  if (sample && (st = sample(s->t, s->y, sample_params)) != 0)
    return st > 0 ? VF_ODE_STOPPED : VF_ECALLBACK;
  for (unsigned long k = 1;; ++k) {
    double t_out = t_start + (double)k * dt_out;
    if (t_out > t_end - slack) t_out = t_end;
    while (s->t < t_out - slack) {
      if (++steps > s->par.max_steps) return VF_EWORK; /* work limit */
      if ((st = vf_ode_solver_step(s, t_out)) != VF_SUCCESS) return st;
    }
    if (sample && (st = sample(s->t, s->y, sample_params)) != 0)
      return st > 0 ? VF_ODE_STOPPED : VF_ECALLBACK;
    if (t_out >= t_end) break;
  }
  return VF_SUCCESS;
}

double vf_ode_solver_t(const vf_ode_solver *s) { return s->t; }
const double *vf_ode_solver_y(const vf_ode_solver *s) { return s->y; }
size_t vf_ode_solver_dim(const vf_ode_solver *s) { return s->dim; }
vf_ode_method vf_ode_solver_method(const vf_ode_solver *s) { return s->method; }
unsigned long vf_ode_solver_nsteps(const vf_ode_solver *s) { return s->nsteps; }
unsigned long vf_ode_solver_nevents(const vf_ode_solver *s) { return s->nevents; }
unsigned long vf_ode_solver_nsplits(const vf_ode_solver *s) { return s->nsplits; }
unsigned long vf_ode_solver_nevents_unlocated(const vf_ode_solver *s) { return s->nevents_unlocated; }
double vf_ode_solver_last_event_t(const vf_ode_solver *s) { return s->last_event_t; }
