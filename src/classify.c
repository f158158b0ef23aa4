/* classify.c -- attractor classification by convergence of Poincare returns
 * (classify.h; docs/model.md sections 5-6). */
#include "vesflow/classify.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/ode.h"
#include "vesflow/status.h"
#include "status_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define HIST 16 /* >= n_confirm + 2 * max_period_returns + 1 (checked) */

/* One return to a Poincare section, with what happened since the previous
 * return of the same section. */
typedef struct {
  double t;      /* time of the return */
  double value;  /* alpha_D at the return */
  double theta;  /* unwrapped theta at the return */
  long resets;   /* reset count at the return */
  double amin, amax, thmin, thmax; /* extremes since the previous return */
} ret_rec;

typedef struct {
  ret_rec hist[HIST];
  long count;                  /* returns recorded (ring of HIST) */
  double amin, amax, thmin, thmax; /* running extremes since the last return */
  int seeded;                  /* running extremes initialised */
} section;

/* A sample: time, state y = (s, theta), alpha_D and the exact rates. */
typedef struct {
  double t, y[2], alpha, dalpha, dtheta;
  long resets;
  int deriv_ok;
} sample;

struct vf_classify_workspace {
  vf_model *model;
  vf_classify_params p;
  vf_ode_solver *main;   /* the trajectory, with the reset event */
  unsigned long fine_steps; /* steps of `fine` since vf_classify_set (work) */
  vf_ode_solver *fine;   /* re-integrates one sample interval to locate a
                            section event */
  vf_ode_system sys;
  int ev_kind;           /* event being located (EV_*) */
  double ev_level;
  double shear, B_fixed; /* at vf_classify_set (fixed-shape field) */
  double s_reset;        /* s at alpha_reset */
  long resets;
  /* run state */
  double tau_b, t_cap, dt_sample, dt_check;
  sample prev;
  int have_prev;
  section rot;   /* theta = pi/2 (mod pi) downward */
  section shp;   /* maxima of alpha_D */
  double fp_dist_prev;
  int decided, capped, started;
  int fail_status;        /* status of the failed iterate, 0 if none */
  long checks;            /* check intervals begun since vf_classify_set */
  vf_attractor res;
};

/* ---------------------------------------------------------------- names */

const char *vf_attractor_name(int kind) {
  switch (kind) {
  case VF_ATTR_UNDECIDED: return "undecided";
  case VF_ATTR_TANK_TREADING: return "tank-treading";
  case VF_ATTR_TUMBLING: return "tumbling";
  case VF_ATTR_SWINGING_RESET: return "swinging-reset";
  case VF_ATTR_SWINGING_SMOOTH: return "swinging-smooth";
  case VF_ATTR_NOT_LIMIT_CYCLE: return "not-a-limit-cycle";
  default: return "unknown";
  }
}

/* ---------------------------------------------------------------- params */

void vf_classify_params_default(vf_classify_params *p) {
  p->int_rtol = 1e-10;
  p->int_atol = 1e-12;
  p->sample_strain = 0.2;
  p->check_strain = 5.0;
  p->period_rtol = 1e-8;
  p->section_atol = 1e-8;
  p->n_confirm = 3;
  p->max_period_returns = 3;
  p->amp_min = 1e-6;
  p->fp_capture = 1e-4;
  p->newton_tol = 1e-12;
  p->newton_maxiter = 30;
  p->cap_strain = 10000.0;
  p->cap_bending = 500.0;
  p->fixed_shape = 0;
  p->alpha_reset = 1e-9;
  p->reset_rule = VF_RESET_NEAREST;
  p->max_steps = VF_CLASSIFY_MAX_STEPS_DEFAULT;
}

int vf_classify_params_check(const vf_classify_params *p, char *msg,
                             size_t len) {
  if (!p) return vf__invalid(msg, len, "classify: params is NULL");
  if (!(p->int_rtol > 0 && p->int_rtol < 1)) return vf__invalid(msg, len, "classify: int_rtol must be in (0,1)");
  if (!(p->int_atol > 0 && p->int_atol < 1)) return vf__invalid(msg, len, "classify: int_atol must be in (0,1)");
  if (!(p->sample_strain > 0 && p->sample_strain <= 1)) return vf__invalid(msg, len, "classify: sample_strain must be in (0,1]");
  if (!(p->check_strain >= p->sample_strain && p->check_strain <= 1e3))
    return vf__invalid(msg, len, "classify: check_strain must be in [sample_strain, 1e3]");
  if (!(p->period_rtol > 0 && p->period_rtol < 1)) return vf__invalid(msg, len, "classify: period_rtol must be in (0,1)");
  if (!(p->section_atol > 0 && p->section_atol < 1)) return vf__invalid(msg, len, "classify: section_atol must be in (0,1)");
  if (p->n_confirm < 1 || p->max_period_returns < 1 ||
      p->max_period_returns > 4 ||
      p->n_confirm + 2 * p->max_period_returns + 1 > HIST)
    return vf__invalid(msg, len, "classify: need n_confirm >= 1, 1 <= max_period_returns <= 4, n_confirm + 2*max_period_returns <= 15");
  if (!(p->amp_min >= 0 && p->amp_min < 1)) return vf__invalid(msg, len, "classify: amp_min must be in [0,1)");
  if (!(p->fp_capture > 0 && p->fp_capture < 1)) return vf__invalid(msg, len, "classify: fp_capture must be in (0,1)");
  if (!(p->newton_tol > 0 && p->newton_tol < 1e-3)) return vf__invalid(msg, len, "classify: newton_tol must be in (0,1e-3)");
  if (p->newton_maxiter < 1) return vf__invalid(msg, len, "classify: newton_maxiter must be >= 1");
  if (!(p->cap_strain > 0 && isfinite(p->cap_strain))) return vf__invalid(msg, len, "classify: cap_strain must be > 0");
  if (!(p->cap_bending > 0 && isfinite(p->cap_bending))) return vf__invalid(msg, len, "classify: cap_bending must be > 0");
  if (p->fixed_shape != 0 && p->fixed_shape != 1) return vf__invalid(msg, len, "classify: fixed_shape must be 0 or 1");
  if (!(p->alpha_reset >= 1e-10 && p->alpha_reset <= 1e-6)) return vf__invalid(msg, len, "classify: alpha_reset must be in [1e-10, 1e-6]");
  if (p->reset_rule != VF_RESET_PAPER && p->reset_rule != VF_RESET_NEAREST) return vf__invalid(msg, len, "classify: reset_rule must be VF_RESET_PAPER or VF_RESET_NEAREST");
  if (p->max_steps < 1000) return vf__invalid(msg, len, "classify: max_steps must be >= 1000");
  return VF_SUCCESS;
}

/* ---------------------------------------------------------- sections */

static void section_clear(section *sec) {
  sec->count = 0;
  sec->seeded = 0;
}

static const ret_rec *section_back(const section *sec, long j) {
  return &sec->hist[(sec->count - 1 - j) % HIST];
}

static void section_extend_point(section *sec, double a, double th) {
  if (!sec->seeded) {
    sec->amin = sec->amax = a;
    sec->thmin = sec->thmax = th;
    sec->seeded = 1;
    return;
  }
  if (a < sec->amin) sec->amin = a;
  if (a > sec->amax) sec->amax = a;
  if (th < sec->thmin) sec->thmin = th;
  if (th > sec->thmax) sec->thmax = th;
}

static void section_push(section *sec, double t, double alpha, double theta,
                         long resets) {
  ret_rec *r = &sec->hist[sec->count % HIST];
  r->t = t;
  r->value = alpha;
  r->theta = theta;
  r->resets = resets;
  section_extend_point(sec, alpha, theta);
  r->amin = sec->amin; r->amax = sec->amax;
  r->thmin = sec->thmin; r->thmax = sec->thmax;
  sec->count++;
  /* the next segment starts at this return */
  sec->amin = sec->amax = alpha;
  sec->thmin = sec->thmax = theta;
}

/* Is the drift of the section values resolved?  Below section_atol per
 * period is not enough: where the shape relaxes over many periods (large
 * shear: tau_b / period ~ shear) a transient drifts by less than that per
 * period for many more periods, and different starts would be taken as
 * different orbits (V* 0.78, eta_in* 20: alpha_D 5e-6 apart at shear 1e3,
 * four "attractors" at 1e8).  The net drift rate over the last n_confirm
 * periods (as many returns as the history holds), times the bending time
 * tau_b on which the shape relaxes, must be below section_atol: the drift
 * left over one relaxation time is then below the tolerance.  A rate of
 * rounding noise makes no difference where tau_b <= period (low shear). */
static int section_drift_resolved(const section *sec, int p,
                                  const vf_classify_params *cp, double tau_b) {
  long span = (long)p * cp->n_confirm;
  long avail = sec->count - 1 < HIST - 1 ? sec->count - 1 : HIST - 1;
  if (span > avail) span = avail - avail % p;
  if (span < p) return 1;
  const ret_rec *r0 = section_back(sec, 0), *rs = section_back(sec, span);
  double dt = r0->t - rs->t;
  if (!(dt > 0)) return 0;
  return fabs(r0->value - rs->value) / dt * tau_b <= cp->section_atol;
}

/* Has the return sequence converged with period p (p returns per period)?
 * Intervals t_k - t_{k-p} agree with the previous ones to period_rtol and
 * the section values v_k with v_{k-p} to section_atol, for n_confirm
 * successive k, and the drift of the section values is resolved
 * (section_drift_resolved). */
static int section_converged(const section *sec, int p,
                             const vf_classify_params *cp, double tau_b) {
  long need = cp->n_confirm + 2 * p;
  if (need < 3 * p) need = 3 * p; /* three periods for the amplitude test */
  if (sec->count < need) return 0;
  for (int j = 0; j < cp->n_confirm; j++) {
    const ret_rec *r0 = section_back(sec, j);
    const ret_rec *r1 = section_back(sec, j + p);
    const ret_rec *r2 = section_back(sec, j + 2 * p);
    double T1 = r0->t - r1->t, T0 = r1->t - r2->t;
    if (!(T1 > 0 && T0 > 0)) return 0;
    if (fabs(T1 - T0) > cp->period_rtol * T1) return 0;
    if (fabs(r0->value - r1->value) > cp->section_atol) return 0;
    if (r0->resets - r1->resets != r1->resets - r2->resets) return 0;
  }
  return section_drift_resolved(sec, p, cp, tau_b);
}

/* Shift a libration's theta range by a multiple of pi so that its midpoint
 * lies in (-pi/2, pi/2] (theta is an angle mod pi, docs/model.md section 5). */
static void theta_range_reduce(double *lo, double *hi) {
  double mid = 0.5 * (*lo + *hi);
  double n = ceil((mid - M_PI / 2) / M_PI);
  *lo -= n * M_PI;
  *hi -= n * M_PI;
}

/* Reduce an angle to (-pi/2, pi/2]. */
static double theta_reduce(double th) {
  return th - M_PI * ceil((th - M_PI / 2) / M_PI);
}

/* Fill the result from the last converged period of sec (p returns). */
static void result_from_section(vf_classify_workspace *w, const section *sec,
                                int p) {
  vf_attractor *r = &w->res;
  const ret_rec *last = section_back(sec, 0), *first = section_back(sec, p);
  r->period = last->t - first->t;
  r->frequency = 1.0 / r->period;
  r->returns_per_period = p;
  r->resets_per_period = (int)(last->resets - first->resets);
  double turns = -(last->theta - first->theta) / M_PI;
  r->rotations = (int)lround(turns);
  r->alpha_min = last->amin; r->alpha_max = last->amax;
  r->theta_min = last->thmin; r->theta_max = last->thmax;
  for (int j = 1; j < p; j++) {
    const ret_rec *q = section_back(sec, j);
    if (q->amin < r->alpha_min) r->alpha_min = q->amin;
    if (q->amax > r->alpha_max) r->alpha_max = q->amax;
    if (q->thmin < r->theta_min) r->theta_min = q->thmin;
    if (q->thmax > r->theta_max) r->theta_max = q->thmax;
  }
  if (r->rotations != 0) {
    r->theta_min = -M_PI / 2;
    r->theta_max = M_PI / 2;
  } else {
    theta_range_reduce(&r->theta_min, &r->theta_max);
  }
  r->tumble_frequency = r->rotations > 0 ? r->rotations / r->period : 0.0;
  r->branch = 0;
  /* theta rotating is tumbling whether or not alpha_D touched 0 on the way
   * (the reset puts theta on the pi/4 representative nearest to it, which
   * keeps a rotating orbit rotating); a libration is swinging, with resets
   * or smooth. */
  if (r->rotations != 0) r->kind = VF_ATTR_TUMBLING;
  else if (r->resets_per_period > 0) r->kind = VF_ATTR_SWINGING_RESET;
  else r->kind = VF_ATTR_SWINGING_SMOOTH;
  /* a level with a first integral (qs-harmonic, model.h) has a continuum of
   * closed orbits, each neutral: the orbit found is not a limit cycle */
  double first_integral;
  if (vf_model_first_integral(w->model, 0.5 * vf_model_alpha_max(w->model), 0.0,
                              &first_integral) == VF_SUCCESS)
    r->kind = VF_ATTR_NOT_LIMIT_CYCLE;
}

/* ------------------------------------------------- samples and events */

/* The vector field the refinement integrates: the model's (docs/model.md
 * section 5, in y = (s, theta)), or in the fixed-shape mode only the theta
 * equation with B frozen at B(alpha0) (as dynamics.h does). */
static int refine_rhs(double t, const double y[], double f[], void *params) {
  (void)t;
  const vf_classify_workspace *w = params;
  if (w->p.fixed_shape) {
    f[0] = 0.0;
    f[1] = 0.5 * w->shear * (-1.0 + w->B_fixed * cos(2.0 * y[1]));
    return 0;
  }
  return vf_model_rhs(w->model, y, f) == VF_SUCCESS ? 0 : 1;
}

/* Event functions of the refinement: theta - level (rotation section),
 * d alpha_D/dt = -2 s ds/dt (shape extremes), d theta/dt (theta extremes). */
enum { EV_ROT = 0, EV_ALPHA = 1, EV_THETA = 2 };

static double refine_event(double t, const double y[], void *params) {
  const vf_classify_workspace *w = params;
  double f[2];
  if (w->ev_kind == EV_ROT) return y[1] - w->ev_level;
  if (refine_rhs(t, y, f, params) != 0) return 0.0;
  return w->ev_kind == EV_ALPHA ? -2.0 * y[0] * f[0] : f[1];
}

static void sample_fill(const vf_classify_workspace *w, double t,
                        const double y[2], long resets, sample *out) {
  double f[2];
  out->t = t;
  out->y[0] = y[0];
  out->y[1] = y[1];
  out->alpha = vf_model_alpha_of_s(w->model, y[0]);
  out->resets = resets;
  out->deriv_ok = refine_rhs(t, y, f, (void *)w) == 0 && isfinite(f[0]) &&
                  isfinite(f[1]);
  out->dalpha = out->deriv_ok ? -2.0 * y[0] * f[0] : 0.0;
  out->dtheta = out->deriv_ok ? f[1] : 0.0;
}

/* Locate the event (kind, level, direction) inside [a->t, t_b] by
 * integrating from the state *from (a sample or an earlier event of the
 * same interval) with the refinement solver, which locates the crossing to
 * event_ttol in t on rk8pd re-steps.  Fills *ev and returns 1, or 0 if the
 * crossing is not confirmed by the integration. */
static int refine(vf_classify_workspace *w, const sample *from, double t_b,
                  int kind, double level, int dir, sample *ev) {
  vf_ode_event e = {refine_event, NULL, dir, w};
  w->ev_kind = kind;
  w->ev_level = level;
  if (vf_ode_solver_set(w->fine, &w->sys, &e, from->t, from->y) !=
      VF_SUCCESS)
    return 0;
  for (;;) {
    int st = vf_ode_solver_step(w->fine, t_b);
    double t = vf_ode_solver_t(w->fine);
    w->fine_steps++; /* counted against the work limit */
    if (st == VF_ODE_STOPPED) {
      sample_fill(w, t, vf_ode_solver_y(w->fine), from->resets, ev);
      return 1;
    }
    if (st != VF_SUCCESS || t >= t_b) return 0;
  }
}

/* Level index of the rotation section: theta in
 * [pi/2 + L pi, pi/2 + (L+1) pi). */
static double rot_level(double theta) {
  return floor((theta - M_PI / 2) / M_PI);
}

static void extend_both(vf_classify_workspace *w, const sample *s) {
  section_extend_point(&w->rot, s->alpha, s->y[1]);
  section_extend_point(&w->shp, s->alpha, s->y[1]);
}

/* Extremes of alpha_D and theta inside the interval (sign changes of their
 * exact rates at the samples), located and added to the running extremes.
 * A maximum of alpha_D is also a return to the shape section. */
static void interval_extremes(vf_classify_workspace *w, const sample *a,
                              const sample *b) {
  sample ev;
  if (!w->p.fixed_shape && (a->dalpha > 0) != (b->dalpha > 0)) {
    int is_max = a->dalpha > 0;
    if (refine(w, a, b->t, EV_ALPHA, 0.0, is_max ? -1 : 1, &ev)) {
      extend_both(w, &ev);
      if (is_max) section_push(&w->shp, ev.t, ev.alpha, ev.y[1], ev.resets);
    }
  }
  if ((a->dtheta > 0) != (b->dtheta > 0) &&
      refine(w, a, b->t, EV_THETA, 0.0, a->dtheta > 0 ? -1 : 1, &ev))
    extend_both(w, &ev);
}

/* Downward crossings of theta = pi/2 (mod pi) inside the interval. */
static void interval_rotations(vf_classify_workspace *w, const sample *a,
                               const sample *b) {
  double L0 = rot_level(a->y[1]), L1 = rot_level(b->y[1]);
  if (L1 > L0) { section_clear(&w->rot); return; } /* went back up */
  sample from = *a, ev;
  for (double L = L0; L > L1; L -= 1.0) {
    double level = M_PI / 2 + L * M_PI;
    if (!refine(w, &from, b->t, EV_ROT, level, -1, &ev)) return;
    extend_both(w, &ev);
    section_push(&w->rot, ev.t, ev.alpha, level, ev.resets);
    from = ev;
  }
}

/* Process one sample interval a -> b.  Returns to the two sections and the
 * running extremes are exact points located by the refinement solver; an
 * interval containing a reset only contributes its end points (the jump
 * itself is added by the reset hook). */
static void process_interval(vf_classify_workspace *w, const sample *a,
                             const sample *b) {
  if (!(b->t > a->t)) return;
  if (a->resets == b->resets && a->deriv_ok && b->deriv_ok) {
    /* both event kinds lie in (a, b]; their order matters only for the
     * extremes, which are points of the same interval either way */
    interval_rotations(w, a, b);
    interval_extremes(w, a, b);
  }
  extend_both(w, b);
}

static void consume_sample(vf_classify_workspace *w, double t,
                           const double y[2], long resets) {
  sample cur;
  sample_fill(w, t, y, resets, &cur);
  if (w->have_prev) process_interval(w, &w->prev, &cur);
  else extend_both(w, &cur);
  w->prev = cur;
  w->have_prev = 1;
}

/* ------------------------------------------------------ fixed points */

/* Newton on the vector field in y = (s, theta) from y (in place); in the
 * fixed-shape mode on theta alone (s frozen).  Returns 1 if it converged
 * (step below newton_tol) inside the domain, with *stable set from the
 * Jacobian there (2-D: trace < 0 < det; fixed shape: d theta'/d theta < 0),
 * 0 otherwise. */
static int newton_fixed_point(const vf_classify_workspace *w, double y[2],
                              int *stable) {
  const vf_classify_params *p = &w->p;
  double smax = vf_model_s_max(w->model), f[2], J[4];
  for (int it = 0; it <= p->newton_maxiter; it++) {
    if (vf_model_rhs(w->model, y, f) != VF_SUCCESS) return 0;
    if (vf_model_jac(w->model, y, J) != VF_SUCCESS) return 0;
    double d0 = 0.0, d1;
    if (p->fixed_shape) {
      if (!(fabs(J[3]) > 0)) return 0;
      d1 = f[1] / J[3];
    } else {
      double det = J[0] * J[3] - J[1] * J[2];
      if (!(fabs(det) > 0) || !isfinite(det)) return 0;
      d0 = (J[3] * f[0] - J[1] * f[1]) / det;
      d1 = (-J[2] * f[0] + J[0] * f[1]) / det;
    }
    if (fabs(d0) + fabs(d1) <= p->newton_tol) {
      *stable = p->fixed_shape
                    ? J[3] < 0
                    : (J[0] + J[3] < 0 && J[0] * J[3] - J[1] * J[2] > 0);
      return 1;
    }
    if (it == p->newton_maxiter) break;
    y[0] -= d0;
    y[1] -= d1;
    if (!(fabs(y[0]) < smax) || !isfinite(y[1])) return 0;
  }
  return 0;
}

/* Tank-treading test at the current state: the fixed point that Newton
 * reaches from the state is stable, lies within fp_capture of the state,
 * and the distance did not grow since the last check (or is at round-off
 * level). */
static int fixed_point_test(vf_classify_workspace *w, const double y[2]) {
  double ys[2] = {y[0], y[1]};
  int stable = 0;
  if (!newton_fixed_point(w, ys, &stable)) {
    w->fp_dist_prev = INFINITY;
    return 0;
  }
  double dth = theta_reduce(y[1] - ys[1]);
  double dist = fabs(y[0] - ys[0]) + fabs(dth);
  double prev = w->fp_dist_prev;
  w->fp_dist_prev = dist;
  if (!stable || !(dist < w->p.fp_capture)) return 0;
  if (!(dist < prev || dist <= 100 * w->p.newton_tol)) return 0;
  vf_attractor *r = &w->res;
  double th = theta_reduce(ys[1]);
  r->kind = VF_ATTR_TANK_TREADING;
  r->branch = th > 0 ? 1 : -1;
  r->alpha_min = r->alpha_max = vf_model_alpha_of_s(w->model, ys[0]);
  r->theta_min = r->theta_max = th;
  r->period = r->frequency = r->tumble_frequency = 0.0;
  r->rotations = r->resets_per_period = r->returns_per_period = 0;
  return 1;
}

/* --------------------------------------------------- the trajectory */

/* The reset event of docs/model.md section 5, at the resolution alpha_reset:
 * g = s_reset - s > 0 while alpha_D > alpha_reset (s grows toward s_max as
 * alpha_D falls to 0). */
static double reset_event(double t, const double y[], void *params) {
  (void)t;
  const vf_classify_workspace *w = params;
  return w->s_reset - y[0];
}

/* The reset rule of docs/model.md section 5, theta <- pi/4 + k pi:
 * VF_RESET_PAPER: k = floor((theta + pi/2) / pi), pi/4 in the paper's
 *   branch [-pi/2, pi/2) shifted by the turns made (as dynamics.h): the
 *   event is met with theta in (-pi/2, 0) + k pi, so the jump is upward;
 * VF_RESET_NEAREST: the representative nearest to theta (the side the
 *   flow's own flip takes, up to O(alpha_reset)).
 * alpha_D restarts at alpha_reset (the O(alpha_reset) offset of the limit
 * trajectory from alpha_D = 0, where the field is singular).  The jump's end
 * points (alpha_D ~ 0) join the period's extremes. */
static int reset_apply(double t, double y[], void *params) {
  (void)t;
  vf_classify_workspace *w = params;
  double theta_new = vf_reset_theta(w->p.reset_rule, y[1]);
  section_extend_point(&w->rot, 0.0, y[1]);
  section_extend_point(&w->shp, 0.0, y[1]);
  y[1] = theta_new;
  y[0] = w->s_reset;
  section_extend_point(&w->rot, 0.0, y[1]);
  section_extend_point(&w->shp, 0.0, y[1]);
  w->resets++;
  return VF_ODE_CONTINUE;
}

static double now_t(const vf_classify_workspace *w) {
  return vf_ode_solver_t(w->main);
}

static void consume_current(vf_classify_workspace *w) {
  consume_sample(w, now_t(w), vf_ode_solver_y(w->main), w->resets);
}

/* (Re)build both solvers for the current tolerances. */
static int make_solvers(vf_classify_workspace *w) {
  vf_ode_params op;
  int st;
  vf_ode_params_default(&op);
  op.rtol = w->p.int_rtol;
  op.atol = w->p.int_atol;
  vf_ode_solver *fine = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 2, &op, 0, &st);
  if (!fine) return st ? st : VF_ENOMEM;
  vf_ode_solver *main = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 2, &op, 0, &st);
  if (!main) { vf_ode_solver_free(fine); return st ? st : VF_ENOMEM; }
  vf_ode_solver_free(w->fine);
  vf_ode_solver_free(w->main);
  w->fine = fine;
  w->main = main;
  w->sys.rhs = refine_rhs;
  w->sys.noise = NULL;
  w->sys.project = NULL;
  w->sys.dim = 2;
  w->sys.params = w;
  return VF_SUCCESS;
}

vf_classify_workspace *vf_classify_alloc(vf_model *model,
                                         const vf_classify_params *p,
                                         int *status) {
  int st = VF_SUCCESS;
  vf_classify_workspace *w = NULL;
  vf_classify_params def;
  if (!p) { vf_classify_params_default(&def); p = &def; }
  if (!model || vf_classify_params_check(p, NULL, 0) != VF_SUCCESS) {
    st = VF_EINVAL;
    goto out;
  }
  w = calloc(1, sizeof *w);
  if (!w) { st = VF_ENOMEM; goto out; }
  w->model = model;
  w->p = *p;
  st = make_solvers(w);
  if (st != VF_SUCCESS) { vf_classify_free(w); w = NULL; }
out:
  if (status) *status = st;
  return w;
}

void vf_classify_free(vf_classify_workspace *w) {
  if (!w) return;
  vf_ode_solver_free(w->main);
  vf_ode_solver_free(w->fine);
  free(w);
}

int vf_classify_set_params(vf_classify_workspace *w,
                           const vf_classify_params *p) {
  if (!w || vf_classify_params_check(p, NULL, 0) != VF_SUCCESS)
    return VF_EINVAL;
  w->p = *p;
  w->started = 0;
  return make_solvers(w);
}

const vf_classify_params *vf_classify_get_params(
    const vf_classify_workspace *w) {
  return &w->p;
}

/* The bending (shape relaxation) time tau_b = V* / (8 pi A0) =
 * V* (32 + 23 eta_in*) / 45 with A0 of docs/model.md section 5. */
double vf_bending_time(const vf_params *p) {
  return p->vstar * (32.0 + 23.0 * p->eta_in) / 45.0;
}

int vf_classify_set(vf_classify_workspace *w, double alpha0, double theta0) {
  if (!w) return VF_EINVAL;
  w->started = 0;
  const vf_params *mp = vf_model_params(w->model);
  double amax = vf_model_alpha_max(w->model);
  if (!(mp->shear > 0) || !isfinite(mp->shear)) return VF_EINVAL;
  if (!(alpha0 > w->p.alpha_reset && alpha0 <= amax) || !isfinite(theta0))
    return VF_EINVAL;
  w->shear = mp->shear;
  w->B_fixed = vf_model_B(w->model, alpha0);
  if (w->p.fixed_shape && !isfinite(w->B_fixed)) return VF_EDOM;
  w->s_reset = vf_model_s_of_alpha(w->model, w->p.alpha_reset);
  w->resets = 0;
  w->fine_steps = 0;
  double y0[2] = {vf_model_s_of_alpha(w->model, alpha0), theta0};
  vf_ode_event ev = {reset_event, reset_apply, -1, w};
  int st = vf_ode_solver_set(w->main, &w->sys, w->p.fixed_shape ? NULL : &ev,
                             0.0, y0);
  if (st != VF_SUCCESS) return st;
  w->tau_b = vf_bending_time(mp);
  double rate = fmax(mp->shear, 1.0 / w->tau_b);
  w->dt_sample = w->p.sample_strain / rate;
  w->dt_check = w->p.check_strain / rate;
  w->t_cap = fmax(w->p.cap_strain / mp->shear, w->p.cap_bending * w->tau_b);
  section_clear(&w->rot);
  section_clear(&w->shp);
  w->have_prev = 0;
  w->fp_dist_prev = INFINITY;
  w->decided = w->capped = 0;
  w->fail_status = 0;
  w->checks = 0;
  w->started = 1;
  memset(&w->res, 0, sizeof w->res);
  w->res.kind = VF_ATTR_UNDECIDED;
  w->res.t_cap = w->t_cap;
  consume_current(w);
  return VF_SUCCESS;
}

/* Steps of both solvers since vf_classify_set: the work of the run. */
static unsigned long work_done(const vf_classify_workspace *w) {
  return vf_ode_solver_nsteps(w->main) + w->fine_steps;
}

/* Advance to t_target, sampling at every accepted step and on the grid
 * k * dt_sample (the grid keeps every sample interval short, so that a
 * sign change at the samples brackets one event). */
static int advance(vf_classify_workspace *w, double t_target) {
  double t = now_t(w);
  while (t < t_target) {
    double t_next = w->dt_sample * (floor(t / w->dt_sample + 1e-9) + 1.0);
    if (t_next > t_target) t_next = t_target;
    while (t < t_next) {
      /* the work limit: a run must not go on for hours (classify.h) */
      if (work_done(w) >= w->p.max_steps) return VF_EWORK;
      int st = vf_ode_solver_step(w->main, t_next);
      if (st != VF_SUCCESS) return st;
      consume_current(w);
      t = now_t(w);
    }
  }
  return VF_SUCCESS;
}

/* Oscillation amplitude of alpha_D over the p returns ending j periods
 * back. */
static double period_amplitude(const section *sec, int p, int j) {
  double lo = INFINITY, hi = -INFINITY;
  for (int q = 0; q < p; q++) {
    const ret_rec *r = section_back(sec, j * p + q);
    if (r->amin < lo) lo = r->amin;
    if (r->amax > hi) hi = r->amax;
  }
  return hi - lo;
}

/* Is the converged shape-section sequence a genuine cycle rather than a
 * focus spiralling in too slowly for the return test to notice?  The
 * amplitude must exceed amp_min, and so must its limit extrapolated from
 * the last three periods by Aitken's delta^2 (a geometric decay A r^k
 * extrapolates to 0; a cycle approached geometrically to its amplitude).
 * The extrapolation is used only when the decrements are clearly above
 * round-off and contracting. */
static int shape_cycle_genuine(const section *sec, int p, double amp_min) {
  double a0 = period_amplitude(sec, p, 0), a1 = period_amplitude(sec, p, 1),
         a2 = period_amplitude(sec, p, 2);
  if (!(a0 >= amp_min)) return 0;
  double d1 = a0 - a1, d0 = a1 - a2;
  if (fabs(d1) > 1e-13 && d0 * d1 > 0 && fabs(d1) < fabs(d0)) {
    double limit = a0 - d1 * d1 / (d1 - d0);
    if (!(limit >= amp_min)) return 0;
  }
  return 1;
}

static int try_sections(vf_classify_workspace *w) {
  for (int p = 1; p <= w->p.max_period_returns; p++) {
    if (section_converged(&w->rot, p, &w->p, w->tau_b)) {
      result_from_section(w, &w->rot, p);
      return 1;
    }
    if (section_converged(&w->shp, p, &w->p, w->tau_b) &&
        shape_cycle_genuine(&w->shp, p, w->p.amp_min)) {
      result_from_section(w, &w->shp, p);
      return 1;
    }
  }
  return 0;
}

int vf_classify_iterate(vf_classify_workspace *w) {
  if (!w || !w->started) return VF_EINVAL;
  if (w->decided || w->capped) return VF_SUCCESS;
  double t_target = fmin(now_t(w) + w->dt_check, w->t_cap);
  w->checks++;
  int st = advance(w, t_target);
  w->res.steps = work_done(w);
  if (st != VF_SUCCESS) { w->fail_status = st; return st; }
  const double *y = vf_ode_solver_y(w->main);
  w->res.t_used = t_target;
  w->res.resets_total = w->resets;
  if (fixed_point_test(w, y) || try_sections(w)) {
    w->decided = 1;
  } else if (t_target >= w->t_cap) {
    w->capped = 1;
  }
  return VF_SUCCESS;
}

int vf_classify_test(const vf_classify_workspace *w) {
  if (!w || !w->started) return VF_EINVAL;
  if (w->decided) return VF_SUCCESS;
  if (w->capped) return VF_EUNDECIDED;
  return VF_CONTINUE;
}

const vf_attractor *vf_classify_result(const vf_classify_workspace *w) {
  return &w->res;
}

int vf_classify_stop_reason(const vf_classify_workspace *w) {
  if (!w || !w->started) return VF_CLASSIFY_RUNNING;
  if (w->decided) return VF_CLASSIFY_DECIDED;
  if (w->capped) return VF_CLASSIFY_CAPPED;
  if (w->fail_status == VF_EWORK) return VF_CLASSIFY_WORK_LIMIT;
  if (w->fail_status != 0) return VF_CLASSIFY_INTEGRATOR;
  return VF_CLASSIFY_RUNNING;
}

const char *vf_classify_stop_name(int reason) {
  switch (reason) {
  case VF_CLASSIFY_RUNNING: return "running";
  case VF_CLASSIFY_DECIDED: return "attractor decided";
  case VF_CLASSIFY_CAPPED: return "time cap reached undecided";
  case VF_CLASSIFY_WORK_LIMIT: return "work limit (max_steps) reached";
  case VF_CLASSIFY_INTEGRATOR: return "integrator failed";
  default: return "unknown";
  }
}

int vf_classify_get_stats(const vf_classify_workspace *w, long *steps,
                          long *fine_steps, long *checks, long *resets) {
  if (!w) return VF_EINVAL;
  if (steps) *steps = (long)vf_ode_solver_nsteps(w->main);
  if (fine_steps) *fine_steps = (long)w->fine_steps;
  if (checks) *checks = w->checks;
  if (resets) *resets = w->resets;
  return VF_SUCCESS;
}

int vf_classify(vf_classify_workspace *w, double alpha0, double theta0,
                vf_attractor *out) {
  int st = vf_classify_set(w, alpha0, theta0);
  if (st != VF_SUCCESS) return st;
  while ((st = vf_classify_test(w)) == VF_CONTINUE) {
    st = vf_classify_iterate(w);
    if (st != VF_SUCCESS) break;
  }
  if (out) *out = w->res;
  return st;
}

/* ----------------------------------------------------- coexistence */

void vf_coexist_params_default(vf_coexist_params *p) {
  p->n_ic = VF_COEXIST_NIC;
  p->same_atol = 1e-5;
  p->same_rtol = 1e-4;
}

int vf_coexist_initial(const vf_model *m, int i, double *alpha0,
                       double *theta0) {
  double amax = vf_model_alpha_max(m);
  switch (i) {
  case 0:
    *alpha0 = vf_shape_table_alpha_prolate(vf_model_table(m));
    *theta0 = M_PI / 4;
    return VF_SUCCESS;
  case 1: *alpha0 = 0.98 * amax; *theta0 = 0.0; return VF_SUCCESS;
  case 2: *alpha0 = 0.1 * amax; *theta0 = -M_PI / 8; return VF_SUCCESS;
  case 3: *alpha0 = 0.6 * amax; *theta0 = -3 * M_PI / 8; return VF_SUCCESS;
  default: return VF_EINVAL;
  }
}

static int same_attractor(const vf_attractor *a, const vf_attractor *b,
                          const vf_coexist_params *cp) {
  if (a->kind != b->kind || a->branch != b->branch) return 0;
  if (a->kind == VF_ATTR_TANK_TREADING)
    return fabs(a->alpha_min - b->alpha_min) <= cp->same_atol &&
           fabs(theta_reduce(a->theta_min - b->theta_min)) <= cp->same_atol;
  return fabs(a->period - b->period) <= cp->same_rtol * a->period;
}

int vf_coexist(vf_classify_workspace *w, const vf_coexist_params *cp,
               vf_coexist_result *out) {
  vf_coexist_params def;
  if (!cp) { vf_coexist_params_default(&def); cp = &def; }
  if (!w || !out || cp->n_ic < 1 || cp->n_ic > VF_COEXIST_NIC ||
      !(cp->same_atol > 0) || !(cp->same_rtol > 0))
    return VF_EINVAL;
  memset(out, 0, sizeof *out);
  int overall = VF_SUCCESS;
  for (int i = 0; i < cp->n_ic; i++) {
    double a0 = 0.0, th0 = 0.0;
    vf_coexist_initial(w->model, i, &a0, &th0);
    int st = vf_classify(w, a0, th0, &out->attr[i]);
    out->status[i] = st;
    out->n_used = i + 1;
    if (st == VF_EUNDECIDED) { out->n_undecided++; overall = VF_EUNDECIDED; }
    else if (st != VF_SUCCESS) return st;
  }
  /* count distinct decided attractors; primary = IC 0 if decided */
  out->primary = -1;
  for (int i = 0; i < out->n_used; i++) {
    if (out->status[i] != VF_SUCCESS) continue;
    if (out->primary < 0) out->primary = i;
    int seen = 0;
    for (int j = 0; j < i && !seen; j++)
      if (out->status[j] == VF_SUCCESS &&
          same_attractor(&out->attr[i], &out->attr[j], cp))
        seen = 1;
    if (!seen) out->n_distinct++;
  }
  if (out->primary < 0) out->primary = 0;
  out->bistable = out->n_distinct >= 2;
  return overall;
}

/* ------------------------------------- the tumbling-to-swinging line */

void vf_tsline_params_default(vf_tsline_params *p) {
  p->rel_tol = 1e-4;
  p->tight_factor = 0.01;
  p->reset_factor = 10.0;
  p->ic = 0;
  p->max_bisect = 60;
}

static int is_swinging(int kind) {
  return kind == VF_ATTR_SWINGING_RESET || kind == VF_ATTR_SWINGING_SMOOTH;
}

/* Classify from initial condition ic at the given shear. */
static int classify_at(vf_classify_workspace *w, int ic, double shear,
                       vf_attractor *a) {
  double a0 = 0.0, th0 = 0.0;
  int st = vf_model_set_param(w->model, VF_PAR_SHEAR, shear);
  if (st != VF_SUCCESS) return st;
  vf_coexist_initial(w->model, ic, &a0, &th0);
  return vf_classify(w, a0, th0, a);
}

static int tsline_fail(char *msg, size_t len, int st, const char *fmt,
                       double x, const char *kind) {
  if (msg && len) snprintf(msg, len, fmt, x, kind);
  return st;
}

/* Bisection on the predicate "tumbling" (below) / "swinging" (above). */
static int tsline_bisect(vf_classify_workspace *w, const vf_tsline_params *tp,
                         vf_tsline_result *out, char *msg, size_t len) {
  vf_attractor a;
  double lo = out->shear_lo, hi = out->shear_hi;
  for (int it = 0; it < tp->max_bisect && hi - lo > tp->rel_tol * hi; it++) {
    double mid = 0.5 * (lo + hi);
    int st = classify_at(w, tp->ic, mid, &a);
    out->n_classify++;
    if (st != VF_SUCCESS)
      return tsline_fail(msg, len, st, "tsline: shear %.10g: %s", mid,
                         vf_strerror(st));
    if (a.kind == VF_ATTR_TUMBLING) lo = mid;
    else if (is_swinging(a.kind)) { hi = mid; out->kind_hi = a.kind; }
    else
      return tsline_fail(msg, len, VF_EFAILED,
                         "tsline: shear %.10g is %s, not tumbling/swinging",
                         mid, vf_attractor_name(a.kind));
  }
  out->shear_lo = lo;
  out->shear_hi = hi;
  out->shear = 0.5 * (lo + hi);
  return hi - lo <= tp->rel_tol * hi ? VF_SUCCESS : VF_EMAXITER;
}

/* Classify both bracket ends with the parameters q; 1 if the bracket still
 * shows tumbling below and swinging above. */
static int bracket_holds(vf_classify_workspace *w, const vf_classify_params *q,
                         const vf_tsline_params *tp, vf_tsline_result *out,
                         int *status) {
  vf_attractor a, b;
  int st = vf_classify_set_params(w, q);
  if (st == VF_SUCCESS) st = classify_at(w, tp->ic, out->shear_lo, &a);
  if (st == VF_SUCCESS) st = classify_at(w, tp->ic, out->shear_hi, &b);
  out->n_classify += 2;
  *status = st;
  return st == VF_SUCCESS && a.kind == VF_ATTR_TUMBLING && is_swinging(b.kind);
}

/* Re-classify the final bracket (1) with the integrator tolerances times
 * tight_factor and (2) with alpha_reset times reset_factor: if it still
 * holds, the line under either change lies in the same bracket, i.e. moved
 * by less than rel_tol. */
static int tsline_verify(vf_classify_workspace *w, const vf_tsline_params *tp,
                         vf_tsline_result *out) {
  vf_classify_params saved = w->p, tight = w->p, coarse = w->p;
  tight.int_rtol *= tp->tight_factor;
  tight.int_atol *= tp->tight_factor;
  coarse.alpha_reset = fmin(1e-6, coarse.alpha_reset * tp->reset_factor);
  int st = VF_SUCCESS, st2;
  out->verified_tol = bracket_holds(w, &tight, tp, out, &st);
  out->verified_reset = 1;
  if (st == VF_SUCCESS && tp->reset_factor != 1.0)
    out->verified_reset = bracket_holds(w, &coarse, tp, out, &st);
  st2 = vf_classify_set_params(w, &saved);
  out->verified = out->verified_tol && out->verified_reset;
  return st != VF_SUCCESS ? st : st2;
}

int vf_tsline(vf_classify_workspace *w, double shear_lo, double shear_hi,
              const vf_tsline_params *tp, vf_tsline_result *out, char *msg,
              size_t len) {
  vf_tsline_params def;
  vf_attractor a;
  if (!tp) { vf_tsline_params_default(&def); tp = &def; }
  if (msg && len) msg[0] = '\0';
  if (!w || !out || !(tp->rel_tol > 0 && tp->rel_tol < 1) ||
      !(tp->tight_factor > 0 && tp->tight_factor < 1) ||
      !(tp->reset_factor >= 1 && tp->reset_factor <= 1e4) || tp->ic < 0 ||
      tp->ic >= VF_COEXIST_NIC || tp->max_bisect < 1)
    return tsline_fail(msg, len, VF_EINVAL, "tsline: bad parameters%.0g%s", 0,
                       "");
  if (!(shear_lo > 0 && shear_hi > shear_lo && isfinite(shear_hi)))
    return tsline_fail(msg, len, VF_EINVAL,
                       "tsline: need 0 < shear_lo < shear_hi, got hi %.10g%s",
                       shear_hi, "");
  memset(out, 0, sizeof *out);
  double shear0 = vf_model_params(w->model)->shear;
  out->shear_lo = shear_lo;
  out->shear_hi = shear_hi;
  int st = classify_at(w, tp->ic, shear_lo, &a);
  out->n_classify++;
  if (st == VF_SUCCESS && a.kind != VF_ATTR_TUMBLING)
    st = tsline_fail(msg, len, VF_EINVAL,
                     "tsline: shear_lo %.10g is %s, not tumbling", shear_lo,
                     vf_attractor_name(a.kind));
  if (st == VF_SUCCESS) {
    st = classify_at(w, tp->ic, shear_hi, &a);
    out->n_classify++;
    out->kind_hi = a.kind;
    if (st == VF_SUCCESS && !is_swinging(a.kind))
      st = tsline_fail(msg, len, VF_EINVAL,
                       "tsline: shear_hi %.10g is %s, not swinging", shear_hi,
                       vf_attractor_name(a.kind));
  }
  if (st == VF_SUCCESS) st = tsline_bisect(w, tp, out, msg, len);
  if (st == VF_SUCCESS) st = tsline_verify(w, tp, out);
  if (st == VF_SUCCESS && !out->verified)
    st = tsline_fail(msg, len, VF_EFAILED,
                     "tsline: the bracket at %.10g changes class under %s",
                     out->shear, !out->verified_tol
                                     ? "tighter integration tolerances"
                                     : "a coarser reset resolution "
                                       "alpha_reset");
  vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
  return st;
}

int vf_tsline_bracket(vf_classify_workspace *w, double shear_min,
                      double shear_max, int n_scan, int ic, double *lo,
                      double *hi, int *found, int *n_classify) {
  if (!w || !lo || !hi || !found || n_scan < 2 || n_scan > 100000 ||
      !(shear_min > 0) || !(shear_max > shear_min) || !isfinite(shear_max) ||
      ic < 0 || ic >= VF_COEXIST_NIC)
    return VF_EINVAL;
  double shear0 = vf_model_params(w->model)->shear;
  int prev_kind = VF_ATTR_UNDECIDED, st = VF_SUCCESS, scans = 0;
  *found = 0;
  *lo = *hi = 0.0;
  for (int i = 0; i < n_scan && !*found; i++) {
    /* point i of n_scan log-spaced shears; the end point exact */
    double g = i == n_scan - 1
                   ? shear_max
                   : shear_min * pow(shear_max / shear_min,
                                     (double)i / (double)(n_scan - 1));
    vf_attractor a;
    st = classify_at(w, ic, g, &a);
    scans++;
    if (st != VF_SUCCESS && st != VF_EUNDECIDED) break;
    st = VF_SUCCESS;
    if (prev_kind == VF_ATTR_TUMBLING && is_swinging(a.kind)) {
      *hi = g;
      *found = 1;
    } else {
      prev_kind = a.kind;
      *lo = g;
    }
  }
  vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
  if (n_classify) *n_classify = scans;
  return st;
}

int vf_tsline_find(vf_classify_workspace *w, double shear_min,
                   double shear_max, int n_scan, const vf_tsline_params *tp,
                   vf_tsline_result *out, char *msg, size_t len) {
  vf_tsline_params def;
  if (!tp) { vf_tsline_params_default(&def); tp = &def; }
  if (msg && len) msg[0] = '\0';
  double lo, hi;
  int found = 0, scans = 0;
  int st = out ? vf_tsline_bracket(w, shear_min, shear_max, n_scan, tp->ic,
                                   &lo, &hi, &found, &scans)
               : VF_EINVAL;
  if (st == VF_EINVAL)
    return tsline_fail(msg, len, VF_EINVAL,
                       "tsline: need 0 < shear_min < shear_max, n_scan >= 2 "
                       "(shear_max %.10g)%s", shear_max, "");
  if (st != VF_SUCCESS)
    return tsline_fail(msg, len, st, "tsline: scan at shear %.10g: %s", lo,
                       vf_strerror(st));
  if (!found) {
    memset(out, 0, sizeof *out);
    out->n_classify = scans;
    return tsline_fail(msg, len, VF_EFAILED,
                       "tsline: no tumbling-to-swinging step below shear "
                       "%.10g%s", shear_max, "");
  }
  st = vf_tsline(w, lo, hi, tp, out, msg, len);
  out->n_classify += scans;
  return st;
}
