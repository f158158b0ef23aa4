/* tsconnect.c -- the tumbling-to-swinging connection W^u(S+) = W^s(S-) of
 * the exact flow (tsconnect.h: local expansion, defining function, locate,
 * continuation in a parameter plane). */
#include "vesflow/tsconnect.h"
#include "tsconnect_internal.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_curve.h"
#include "cont/cont_status.h"
#include "geometry_internal.h"
#include "vesflow/ode.h"
#include "vesflow/status.h"
#include "status_internal.h"

struct vf_tsc_workspace {
  vf_model *model;
  vf_tsc_params p;
  vf_ode_solver *ode;
  /* per-evaluation constants */
  double am, smax, k0, A1, shear, sign; /* sign: +1 forward, -1 backward */
  double u_sec, u_switch, s_sec, dir_u;  /* dir_u: required sign of du/dtau */
  double e_leave[2], r_leave; /* vf__tsc_leave: centre and radius */
  int full;
};

/* ------------------------------------------------------------ params */

int vf_tsc_level_has_connection(vf_model_level level, const char **why) {
  const char *reason = NULL;
  switch (level) {
  case VF_MODEL_ELLIPSOID: break;
  case VF_MODEL_QS_HARMONIC:
    reason = "qs-harmonic has a first integral: closed orbits, no tumbling or "
             "swinging attractor to separate";
    break;
  case VF_MODEL_QS_CUBIC:
    reason = "on the qs circle alpha_D = 0 is the regular point u22 = 0 that a "
             "cycle passes smoothly (docs/model_levels.md), not the ellipsoid's "
             "saddles whose connection tsconnect.h continues";
    break;
  case VF_MODEL_FIXED_SHAPE:
    reason = "the frozen shape never reaches alpha_D = 0: outside tank-treading "
             "every orbit tumbles";
    break;
  default: reason = "unknown model level"; break;
  }
  if (why) *why = reason;
  return reason == NULL;
}

void vf_tsc_params_default(vf_tsc_params *p) {
  p->alpha_start = 1e-6;
  p->alpha_sec = 0.02;
  p->alpha_switch = 0.04;
  p->rtol = 1e-12;
  p->atol = 1e-14;
  p->cap_strain = 2000;
  p->shear_rtol = 1e-12;
  p->max_iter = 100;
  p->expansion_order = 2;
  p->fold_eps = 1e-3;
}


int vf_tsc_params_check(const vf_tsc_params *p, char *msg, size_t msglen) {
  if (!p) return vf__invalid(msg, msglen, "tsconnect parameters: NULL pointer");
  if (!(p->alpha_start >= 1e-14 && p->alpha_start <= 1e-2))
    return vf__invalid(msg, msglen, "alpha_start must lie in [1e-14, 1e-2]");
  if (!(p->alpha_sec > 0 && p->alpha_sec <= 0.5))
    return vf__invalid(msg, msglen, "alpha_sec must lie in (0, 0.5]");
  if (!(p->alpha_switch > p->alpha_sec && p->alpha_switch <= 0.9))
    return vf__invalid(msg, msglen, "alpha_switch must lie in (alpha_sec, 0.9]");
  if (!(p->rtol >= 1e-15 && p->rtol <= 1e-3) || !(p->atol >= 0 && p->atol <= 1e-3))
    return vf__invalid(msg, msglen, "rtol must lie in [1e-15, 1e-3], atol in [0, 1e-3]");
  if (!(p->cap_strain >= 10 && p->cap_strain <= 1e7))
    return vf__invalid(msg, msglen, "cap_strain must lie in [10, 1e7]");
  if (!(p->shear_rtol >= 1e-15 && p->shear_rtol <= 1e-2) || p->max_iter < 1)
    return vf__invalid(msg, msglen, "shear_rtol must lie in [1e-15, 1e-2], max_iter >= 1");
  if (p->expansion_order != 1 && p->expansion_order != 2)
    return vf__invalid(msg, msglen, "expansion_order must be 1 or 2");
  if (!(p->fold_eps >= 1e-7 && p->fold_eps <= 1e-3))
    return vf__invalid(msg, msglen, "fold_eps must lie in [1e-7, 1e-3]");
  return VF_SUCCESS;
}

/* ------------------------------------------------------------ local field */

/* D(alpha) = 1 + f2 (eta_in - 1) + f2 f3 eta_mb (docs/model.md section 4) and
 * dD/ds, from the table at s. */
static void d_of(const vf_model *m, double s, double v[3], double d[3],
                 double *D, double *dD_ds) {
  const vf_params *p = vf_model_params(m);
  vf_shape_table_eval_fast(vf_model_table(m), s, p->f3 == VF_F3_FULL, v, d);
  *D = 1.0 + v[1] * (p->eta_in - 1.0) + v[1] * v[2] * p->eta_mb;
  if (dD_ds)
    *dD_ds = d[1] * (p->eta_in - 1.0) + p->eta_mb * (d[1] * v[2] + v[1] * d[2]);
}

int vf_tsc_local_expansion(const vf_model *m, vf_tsc_local *out) {
  if (!m || !out) return VF_EINVAL;
  const vf_params *p = vf_model_params(m);
  if (!(p->shear > 0) || p->level != VF_MODEL_ELLIPSOID) return VF_EINVAL;
  double A0, A1, v[3], d[3], D0, dD_ds, s = vf_model_s_max(m);
  vf_model_coefficients(m, &A0, &A1);
  d_of(m, s, v, d, &D0, &dD_ds);
  /* F' = -F_s/(2s), F'' = (s F_ss - F_s)/(4 s^3), d/dalpha = -d/ds /(2s) */
  out->dF0 = -v[0] / (2.0 * s);
  double F2 = (s * d[0] - v[0]) / (4.0 * s * s * s);
  out->A1 = A1;
  out->beta0 = 1.0 / (2.0 * D0);
  out->beta1 = -(-dD_ds / (2.0 * s)) / (2.0 * D0 * D0);
  out->x1 = -(A0 / p->vstar) * F2;
  out->nu = out->beta0 / A1;
  for (int k = 0; k < 2; k++) { /* k = 0: S+ (sigma = +1), 1: S- (-1) */
    double sigma = k == 0 ? 1.0 : -1.0;
    double a1 = -sigma / (2.0 * (A1 + out->beta0));
    double a2 = -a1 * (sigma * out->x1 / p->shear + out->beta1) /
                (2.0 * A1 + out->beta0);
    if (k == 0) { out->a1_out = a1; out->a2_out = a2; }
    else { out->a1_in = a1; out->a2_in = a2; }
  }
  return VF_SUCCESS;
}

/* (E1)-(E2) of tsconnect.h in z = (u = ln alpha, theta), time tau, times
 * w->sign.  beta = alpha B = alpha b1 + (1 - a^2)^2 / (2 (1 + a^2) D)
 * (docs/model.md section 4), finite at alpha = 0. */
static int rhs_log(double t, const double z[], double dz[], void *params) {
  (void)t;
  vf_tsc_workspace *w = params;
  double alpha = exp(z[0]);
  if (!(alpha < w->am) || !isfinite(z[1])) return 1;
  double s = sqrt(w->am - alpha), v[3], D;
  d_of(w->model, s, v, NULL, &D, NULL);
  if (!(D > 0)) return 1;
  double a2 = alpha * alpha, beta = 2.0 * a2 / (1.0 + a2) +
                                    (1.0 - a2) * (1.0 - a2) / (2.0 * (1.0 + a2) * D);
  double P = 1.0 - a2 / (w->am * w->am), dF = -v[0] / (2.0 * s);
  dz[0] = w->sign * P * (-w->k0 * dF + w->shear * w->A1 * sin(2.0 * z[1]));
  dz[1] = w->sign * 0.5 * w->shear * (-alpha + beta * cos(2.0 * z[1]));
  return 0;
}

/* The regular field of model.h in y = (s, theta), time t (forward only). */
static int rhs_reg(double t, const double y[], double dy[], void *params) {
  (void)t;
  vf_tsc_workspace *w = params;
  return vf_model_rhs(w->model, y, dy) == VF_SUCCESS ? 0 : 1;
}

static double ev_u_switch(double t, const double z[], void *params) {
  (void)t;
  return z[0] - ((vf_tsc_workspace *)params)->u_switch;
}
static double ev_u_sec(double t, const double z[], void *params) {
  (void)t;
  return z[0] - ((vf_tsc_workspace *)params)->u_sec;
}
static double ev_s_sec(double t, const double y[], void *params) {
  (void)t;
  return y[0] - ((vf_tsc_workspace *)params)->s_sec;
}
/* Distance from e_leave in (s, theta), minus r_leave. */
static double ev_leave(double t, const double y[], void *params) {
  (void)t;
  const vf_tsc_workspace *w = params;
  return hypot(y[0] - w->e_leave[0], y[1] - w->e_leave[1]) - w->r_leave;
}
/* du/dtau = d alpha/dt: from < 0 to >= 0 at a minimum of alpha_D. */
static double ev_umin(double t, const double z[], void *params) {
  double dz[2];
  if (rhs_log(t, z, dz, params)) return 1.0;
  return dz[0];
}

/* ------------------------------------------------------------ workspace */

vf_tsc_workspace *vf_tsc_alloc(vf_model *model, const vf_tsc_params *p,
                               int *status) {
  int dummy;
  if (!status) status = &dummy;
  vf_tsc_params def;
  vf_tsc_params_default(&def);
  if (!p) p = &def;
  if (!model || vf_tsc_params_check(p, NULL, 0)) { *status = VF_EINVAL; return NULL; }
  vf_tsc_workspace *w = calloc(1, sizeof *w);
  if (!w) { *status = VF_ENOMEM; return NULL; }
  w->model = model;
  w->p = *p;
  vf_ode_params op;
  vf_ode_params_default(&op);
  op.rtol = p->rtol;
  op.atol = p->atol;
  w->ode = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 2, &op, 0, status);
  if (!w->ode) { free(w); return NULL; }
  *status = VF_SUCCESS;
  return w;
}

void vf_tsc_free(vf_tsc_workspace *w) {
  if (!w) return;
  vf_ode_solver_free(w->ode);
  free(w);
}

int vf_tsc_set_params(vf_tsc_workspace *w, const vf_tsc_params *p) {
  if (!w || vf_tsc_params_check(p, NULL, 0)) return VF_EINVAL;
  vf_ode_params op;
  vf_ode_params_default(&op);
  op.rtol = p->rtol;
  op.atol = p->atol;
  int st;
  vf_ode_solver *ode = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 2, &op, 0, &st);
  if (!ode) return st;
  vf_ode_solver_free(w->ode);
  w->ode = ode;
  w->p = *p;
  return VF_SUCCESS;
}

const vf_tsc_params *vf_tsc_get_params(const vf_tsc_workspace *w) { return &w->p; }
vf_model *vf_tsc_model(vf_tsc_workspace *w) { return w->model; }

/* ------------------------------------------------------------ evaluation */

/* What run_to_event checks after every accepted step. */
enum {
  CHECK_NONE = 0,
  CHECK_MONOTONE = 1, /* (E1) leg: du/dtau keeps the sign w->dir_u */
  CHECK_RETURN = 2    /* (s, theta) leg: stop once the orbit has rotated
                         past theta_s - pi without returning (tumbling
                         side), or turned back (dtheta/dt > 0 at theta < 0:
                         a libration above alpha_sec, swinging side) */
};

/* VF_SUCCESS to go on; VF_EFAILED (monotone leg turned); VF_EUNDECIDED with
 * *side = -1 / +1 (the return leg decided its side without returning). */
static int step_check(vf_tsc_workspace *w, int check, const double *y,
                      int *side) {
  double dz[2];
  if (check == CHECK_MONOTONE)
    return rhs_log(0, y, dz, w) || dz[0] * w->dir_u <= 0 ? VF_EFAILED
                                                         : VF_SUCCESS;
  if (check != CHECK_RETURN) return VF_SUCCESS;
  if (y[1] < -1.25 * VF_PI) { *side = -1; return VF_EUNDECIDED; }
  if (y[1] < 0 && vf_model_rhs(w->model, y, dz) == VF_SUCCESS && dz[1] > 0) {
    *side = +1;
    return VF_EUNDECIDED;
  }
  return VF_SUCCESS;
}

/* Integrate rhs from (0, y) until the event g stops it (VF_SUCCESS, y and
 * *t at the event) or t reaches t_cap (VF_EUNDECIDED, *side = +1: bounded
 * at the cap, e.g. captured by a tank-treading state), or step_check stops
 * it. */
static int run_to_event(vf_tsc_workspace *w, vf_ode_rhs_fn rhs,
                        vf_ode_event_fn g, double t_cap, int check,
                        double y[2], double *t, int *side,
                        unsigned long *nsteps) {
  vf_ode_system sys = {rhs, NULL, NULL, 2, w};
  vf_ode_event ev = {g, NULL, +1, w};
  int st = vf_ode_solver_set(w->ode, &sys, &ev, 0.0, y);
  *side = +1;
  while (st == VF_SUCCESS) {
    st = vf_ode_solver_step(w->ode, t_cap);
    if (st == VF_SUCCESS)
      st = step_check(w, check, vf_ode_solver_y(w->ode), side);
    if (st == VF_SUCCESS && vf_ode_solver_t(w->ode) >= t_cap) st = VF_EUNDECIDED;
  }
  *nsteps += vf_ode_solver_nsteps(w->ode);
  y[0] = vf_ode_solver_y(w->ode)[0];
  y[1] = vf_ode_solver_y(w->ode)[1];
  *t = vf_ode_solver_t(w->ode);
  return st == VF_ODE_STOPPED ? VF_SUCCESS : st;
}

int vf__tsc_prepare(vf_tsc_workspace *w, vf_tsc_local *loc) {
  const vf_params *par = vf_model_params(w->model);
  if (!(par->shear > 0) || par->level != VF_MODEL_ELLIPSOID) return VF_EINVAL;
  int st = vf_tsc_local_expansion(w->model, loc);
  if (st) return st;
  double A0;
  vf_model_coefficients(w->model, &A0, &w->A1);
  w->am = vf_model_alpha_max(w->model);
  w->smax = vf_model_s_max(w->model);
  w->k0 = A0 / par->vstar;
  w->shear = par->shear;
  w->u_sec = log(w->p.alpha_sec * w->am);
  w->u_switch = log(w->p.alpha_switch * w->am);
  w->s_sec = sqrt(w->am - w->p.alpha_sec * w->am);
  return VF_SUCCESS;
}

/* tau cap for a chart-(E1) leg: cap_strain / (shear min(A1, beta0)). */
static double tau_cap(const vf_tsc_workspace *w, const vf_tsc_local *loc) {
  return w->p.cap_strain / (w->shear * fmin(loc->A1, loc->beta0));
}

static double manifold_theta(const vf_tsc_workspace *w, double theta0,
                             double a1, double a2) {
  double a = w->p.alpha_start;
  return theta0 + a1 * a + (w->p.expansion_order == 2 ? a2 * a * a : 0.0);
}

int vf__tsc_incoming(vf_tsc_workspace *w, const vf_tsc_local *loc,
                     vf_tsc_eval_info *info) {
  double z[2] = {log(w->p.alpha_start),
                 manifold_theta(w, -0.25 * VF_PI, loc->a1_in, loc->a2_in)}, t;
  w->sign = -1.0;
  w->dir_u = +1.0;
  int side, st = run_to_event(w, rhs_log, ev_u_sec, tau_cap(w, loc),
                              CHECK_MONOTONE, z, &t, &side, &info->nsteps);
  info->theta_s = z[1];
  return st == VF_EUNDECIDED ? VF_EFAILED : st;
}

int vf__tsc_return(vf_tsc_workspace *w, double y[2], double cap_strain,
                   vf_tsc_eval_info *info) {
  double t;
  int side, st = run_to_event(w, rhs_reg, ev_s_sec, cap_strain / w->shear,
                              CHECK_RETURN, y, &t, &side, &info->nsteps);
  info->t_return += t;
  info->theta_u = y[1];
  if (st == VF_EUNDECIDED) info->G = side * 0.5 * VF_PI;
  return st;
}

int vf__tsc_leave(vf_tsc_workspace *w, const double e[2], double radius,
                  double cap_strain, double y[2], vf_tsc_eval_info *info) {
  double t;
  int side;
  w->e_leave[0] = e[0];
  w->e_leave[1] = e[1];
  w->r_leave = radius;
  int st = run_to_event(w, rhs_reg, ev_leave, cap_strain / w->shear, CHECK_NONE,
                        y, &t, &side, &info->nsteps);
  info->t_return += t;
  return st;
}

void vf__tsc_finish(vf_tsc_eval_info *info) {
  double d = info->theta_u - info->theta_s;
  info->rotations = (int)lround(d / VF_PI);
  info->G = d - info->rotations * VF_PI;
}

/* W^u(S+) forward to its first descending crossing of alpha_sec; y ends
 * there in (s, theta). */
static int outgoing(vf_tsc_workspace *w, const vf_tsc_local *loc,
                    vf_tsc_eval_info *info, double y[2]) {
  double z[2] = {log(w->p.alpha_start),
                 manifold_theta(w, 0.25 * VF_PI, loc->a1_out, loc->a2_out)}, tau;
  w->sign = 1.0;
  w->dir_u = +1.0;
  int side, st = run_to_event(w, rhs_log, ev_u_switch, tau_cap(w, loc),
                              CHECK_MONOTONE, z, &tau, &side, &info->nsteps);
  if (st) return st == VF_EUNDECIDED ? VF_EFAILED : st;
  y[0] = sqrt(w->am - exp(z[0]));
  y[1] = z[1];
  return vf__tsc_return(w, y, w->p.cap_strain, info);
}

int vf_tsc_eval(vf_tsc_workspace *w, vf_tsc_eval_info *info) {
  if (!w || !info) return VF_EINVAL;
  memset(info, 0, sizeof *info);
  vf_tsc_local loc;
  int st = vf__tsc_prepare(w, &loc);
  if (st) return st;
  double y[2];
  if ((st = vf__tsc_incoming(w, &loc, info))) return st;
  if ((st = outgoing(w, &loc, info, y))) return st;
  vf__tsc_finish(info);
  return VF_SUCCESS;
}

int vf_tsc_eval_reset(vf_tsc_workspace *w, double alpha_reset,
                      vf_tsc_eval_info *info) {
  if (!w || !info || !(alpha_reset > 0 && alpha_reset < 1)) return VF_EINVAL;
  int st = vf_tsc_eval(w, info);
  double level = log(alpha_reset);
  if (st == VF_EUNDECIDED) { /* alpha_min > alpha_sec: tumbling kept if
                                tumbling, smooth swinging if swinging */
    info->G = (info->G < 0 ? -1.0 : 1.0) * (w->u_sec - level);
    return st;
  }
  if (st) return st;
  vf_tsc_local loc;
  if ((st = vf__tsc_prepare(w, &loc))) return st;
  /* from the return at alpha_sec on in (E1)-(E2) to the minimum of alpha */
  double z[2] = {w->u_sec, info->theta_u}, tau, g_conn = info->G;
  int side;
  w->sign = 1.0;
  st = run_to_event(w, rhs_log, ev_umin, tau_cap(w, &loc), CHECK_NONE, z, &tau,
                    &side, &info->nsteps);
  if (st) return st;
  info->alpha_min = exp(z[0]);
  /* the reading counts every orbit on the swinging side of the connection
   * as swinging: there G_reset > 0 whatever alpha_min is */
  info->G = g_conn < 0 ? level - z[0] : fabs(z[0] - level) + 1.0;
  return VF_SUCCESS;
}

/* ------------------------------------------------------------ locate */

typedef struct {
  vf_tsc_workspace *w;
  double alpha_reset;
  int n_eval;
} root_ctx;

/* G (or G_reset) at shear x, with the side of a non-returning orbit as its
 * sign (vf_tsc_eval), so that the bracket keeps a sign change. */
static int g_of_shear(double x, void *data, double *fx) {
  root_ctx *c = data;
  vf_tsc_eval_info info;
  int st = vf_model_set_param(c->w->model, VF_PAR_SHEAR, x);
  if (st) return st;
  st = c->alpha_reset > 0 ? vf_tsc_eval_reset(c->w, c->alpha_reset, &info)
                          : vf_tsc_eval(c->w, &info);
  c->n_eval++;
  if (st && st != VF_EUNDECIDED) return st;
  *fx = info.G;
  return VF_SUCCESS;
}

int vf_tsc_locate(vf_tsc_workspace *w, double shear_lo, double shear_hi,
                  double alpha_reset, vf_tsc_locate_result *out, char *msg,
                  size_t msglen) {
  if (!w || !out || !(shear_lo > 0) || !(shear_hi > shear_lo) ||
      !(alpha_reset >= 0 && alpha_reset < 1))
    return vf__invalid(msg, msglen, "locate: need 0 < shear_lo < shear_hi, "
                            "alpha_reset in [0, 1)");
  memset(out, 0, sizeof *out);
  double shear0 = vf_model_params(w->model)->shear;
  root_ctx c = {w, alpha_reset, 0};
  int st = g_of_shear(shear_lo, &c, &out->G_lo);
  if (!st) st = g_of_shear(shear_hi, &c, &out->G_hi);
  if (!st && (out->G_lo > 0) == (out->G_hi > 0)) {
    vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
    return vf__invalid(msg, msglen, "locate: no sign change on [%g, %g] (G %g, %g)",
               shear_lo, shear_hi, out->G_lo, out->G_hi);
  }
  if (!st)
    st = vf__root_brent(g_of_shear, &c, shear_lo, shear_hi, w->p.shear_rtol,
                        w->p.max_iter, &out->shear);
  out->n_eval = c.n_eval;
  out->bracket = w->p.shear_rtol * out->shear;
  vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
  if (st && msg && msglen)
    snprintf(msg, msglen, "locate: %s after %d evaluations", vf_strerror(st),
             c.n_eval);
  return st;
}

int vf_tsc_find(vf_tsc_workspace *w, double shear_min, double shear_max,
                int n_scan, double alpha_reset, vf_tsc_locate_result *out,
                char *msg, size_t msglen) {
  if (!w || !out || n_scan < 2 || !(shear_min > 0) || !(shear_max > shear_min))
    return vf__invalid(msg, msglen, "find: need n_scan >= 2, 0 < shear_min < shear_max");
  double shear0 = vf_model_params(w->model)->shear, g_prev = 0, x_prev = 0;
  root_ctx c = {w, alpha_reset, 0};
  for (int i = 0; i < n_scan; i++) {
    double x = shear_min * pow(shear_max / shear_min, (double)i / (n_scan - 1)), g;
    int st = g_of_shear(x, &c, &g);
    if (st) {
      vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
      return st;
    }
    if (i > 0 && g_prev < 0 && g > 0) {
      vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
      st = vf_tsc_locate(w, x_prev, x, alpha_reset, out, msg, msglen);
      out->n_eval += c.n_eval;
      return st;
    }
    g_prev = g;
    x_prev = x;
  }
  vf_model_set_param(w->model, VF_PAR_SHEAR, shear0);
  if (msg && msglen)
    snprintf(msg, msglen, "find: no tumbling-to-swinging sign change of G on "
                          "[%g, %g] with %d shears", shear_min, shear_max, n_scan);
  return VF_EFAILED;
}

int vf_tsc_seed(vf_tsc_workspace *w, int which, double visc_lo,
                double visc_hi, double shear_lo, double shear_hi, int n_visc,
                int n_scan, double alpha_reset, double *visc, double *shear) {
  if (!w || !visc || !shear || (which != VF_PAR_ETA_IN && which != VF_PAR_ETA_MB) ||
      !(visc_lo >= 0 && visc_hi > visc_lo) || n_visc < 2)
    return VF_EINVAL;
  const vf_params *par = vf_model_params(w->model);
  double v0 = which == VF_PAR_ETA_IN ? par->eta_in : par->eta_mb;
  int st = VF_EFAILED;
  for (int i = 0; i < n_visc && st != VF_SUCCESS; i++) {
    double v = visc_hi - (visc_hi - visc_lo) * i / (n_visc - 1);
    if (vf_model_set_param(w->model, which, v)) return VF_EINVAL;
    vf_tsc_locate_result r;
    st = vf_tsc_find(w, shear_lo, shear_hi, n_scan, alpha_reset, &r, NULL, 0);
    if (st == VF_SUCCESS) {
      *visc = v;
      *shear = r.shear;
    } else if (st != VF_EFAILED && st != VF_EINVAL) {
      break; /* an integrator failure: report it */
    } else {
      st = VF_EFAILED;
    }
  }
  vf_model_set_param(w->model, which, v0);
  return st;
}

/* ------------------------------------------------------------ the curve */

struct vf_tsc_curve {
  vf_tsc_workspace *w;
  vf_tsc_curve_params p;
  cont_curve *tracer;
  vf_tsc_point *pts;
  size_t npts, cap;
  int stop, undefined_seen, fatal_status;
  double visc0, shear0; /* the model's values, restored at the end */
  double y_last[2], h_last; /* the last H evaluation (reused by DH) */
  int have_last;
  double tprev;          /* visc component of the previous tangent */
  vf_tsc_end_result end; /* the located end (end_status VF_SUCCESS) */
  int end_status;
};

void vf_tsc_curve_params_default(vf_tsc_curve_params *p) {
  p->which = VF_PAR_ETA_IN;
  p->visc_lo = 1.0;
  p->visc_hi = 10.0;
  p->shear_lo = 0.1;
  p->shear_hi = 100.0;
  p->alpha_reset = 0.0;
  p->h0 = 0.1;
  p->h_min = 1e-4;
  p->h_max = 1.0;
  p->max_points = 400;
  p->locate_end = 1;
}

const char *vf_tsc_stop_name(int reason) {
  switch (reason) {
  case VF_TSC_STOP_RUNNING: return "running";
  case VF_TSC_STOP_BOX: return "box edge";
  case VF_TSC_STOP_UNDEFINED: return "ended on the tank-treading boundary";
  case VF_TSC_STOP_MAXPOINTS: return "max points";
  case VF_TSC_STOP_FAILED: return "failed";
  default: return "unknown";
  }
}

/* H(visc, ln shear) = G (or G_reset).  A point where G is undefined is a
 * recoverable failure: the tracer shortens its step towards that edge. */
static int curve_H(const double *y, double *h, void *user) {
  vf_tsc_curve *c = user;
  vf_model *m = c->w->model;
  if (vf_model_set_param(m, c->p.which, y[0]) ||
      vf_model_set_param(m, VF_PAR_SHEAR, exp(y[1])))
    return 1;
  vf_tsc_eval_info info;
  int st = c->p.alpha_reset > 0 ? vf_tsc_eval_reset(c->w, c->p.alpha_reset, &info)
                                : vf_tsc_eval(c->w, &info);
  if (st == VF_EUNDECIDED) { c->undefined_seen = 1; return 1; }
  if (st) { c->fatal_status = st; return -1; }
  h[0] = info.G;
  c->y_last[0] = y[0];
  c->y_last[1] = y[1];
  c->h_last = h[0];
  c->have_last = 1;
  return 0;
}

/* DH by forward differences, step 1e-6 max(1, |y_j|): G carries ~1e-12
 * (integration tolerance), so truncation and rounding errors are both
 * ~1e-6 relative, ample for the corrector (whose converged point does not
 * depend on DH) and the tangent.  Reuses H(y) when it was the last
 * evaluation, so a Jacobian costs two integrations instead of four. */
static int curve_DH(const double *y, double *DH, void *user) {
  vf_tsc_curve *c = user;
  double h0;
  int st;
  if (c->have_last && c->y_last[0] == y[0] && c->y_last[1] == y[1]) h0 = c->h_last;
  else if ((st = curve_H(y, &h0, user))) return st;
  for (int j = 0; j < 2; j++) {
    double yj[2] = {y[0], y[1]}, hj, step = 1e-6 * fmax(1.0, fabs(y[j]));
    yj[j] += step;
    if ((st = curve_H(yj, &hj, user))) return st;
    DH[j] = (hj - h0) / step;
  }
  c->y_last[0] = y[0]; /* H(y) is still the last value at y */
  c->y_last[1] = y[1];
  c->h_last = h0;
  return 0;
}

/* Below this |d visc / d arclength| the tangent's sign is rounding (the
 * line tends to a vertical asymptote at large shear, where the component
 * is ~1e-10 of either sign): no turning point is located there. */
#define TURN_MIN 1e-6

/* Test function: the visc component of the tangent (turning points). */
static int curve_monitor(const cont_curve_point *pt, double *tf, int *want,
                         void *user) {
  vf_tsc_curve *c = user;
  tf[0] = pt->t[0];
  if (pt->index >= 0) {
    if (fabs(pt->t[0]) < TURN_MIN || fabs(c->tprev) < TURN_MIN) want[0] = 0;
    c->tprev = pt->t[0];
  }
  return 0;
}

static int push_point(vf_tsc_curve *c, const double *y, const double *t,
                      int turning) {
  if (c->npts == c->cap) return VF_ENOMEM;
  vf_tsc_point *q = &c->pts[c->npts++];
  q->visc = y[0];
  q->shear = exp(y[1]);
  q->dvisc = t[0];
  q->dlnshear = t[1];
  q->turning = turning;
  return VF_SUCCESS;
}

static int curve_event(const cont_curve_point *pt, int which, int status,
                       const double *tf, void *user) {
  (void)which;
  (void)tf;
  if (status != CONT_SUCCESS) return 0; /* not located: the points remain */
  return push_point(user, pt->y, pt->t, 1) ? -1 : 0;
}

vf_tsc_curve *vf_tsc_curve_alloc(vf_tsc_workspace *w,
                                 const vf_tsc_curve_params *p, int *status) {
  int dummy;
  if (!status) status = &dummy;
  if (!w || !p || (p->which != VF_PAR_ETA_IN && p->which != VF_PAR_ETA_MB) ||
      !(p->visc_lo >= 0 && p->visc_hi > p->visc_lo) ||
      !(p->shear_lo > 0 && p->shear_hi > p->shear_lo) || p->max_points < 2 ||
      !(p->h_min > 0 && p->h0 >= p->h_min && p->h_max >= p->h0) ||
      !(p->alpha_reset >= 0 && p->alpha_reset < 1)) {
    *status = VF_EINVAL;
    return NULL;
  }
  vf_tsc_curve *c = calloc(1, sizeof *c);
  if (!c) { *status = VF_ENOMEM; return NULL; }
  c->w = w;
  c->p = *p;
  c->end_status = VF_EFAILED;
  c->cap = 2 * (size_t)p->max_points + 2; /* points + located turning points */
  c->pts = malloc(c->cap * sizeof *c->pts);
  cont_curve_fns fns = {1, curve_H, curve_DH, NULL, 0, 1, curve_monitor,
                        curve_event, c};
  cont_curve_params cp;
  cont_curve_params_default(&cp);
  cp.h0 = p->h0;
  cp.hmin = p->h_min;
  cp.hmax = p->h_max;
  cp.max_points = p->max_points;
  cp.tol_res = 1e-11;
  cp.tol_step = 1e-10;
  cp.box_on_edge = 1;
  c->tracer = c->pts ? cont_curve_alloc(&fns, &cp) : NULL;
  if (!c->tracer) { vf_tsc_curve_free(c); *status = VF_ENOMEM; return NULL; }
  cont_curve_set_box(c->tracer, 0, p->visc_lo, p->visc_hi);
  cont_curve_set_box(c->tracer, 1, log(p->shear_lo), log(p->shear_hi));
  *status = VF_SUCCESS;
  return c;
}

void vf_tsc_curve_free(vf_tsc_curve *c) {
  if (!c) return;
  cont_curve_free(c->tracer);
  free(c->pts);
  free(c);
}

static void restore_model(vf_tsc_curve *c) {
  vf_model_set_param(c->w->model, c->p.which, c->visc0);
  vf_model_set_param(c->w->model, VF_PAR_SHEAR, c->shear0);
}

int vf_tsc_curve_set(vf_tsc_curve *c, double visc, double shear, int dir) {
  if (!c || !(shear > 0) || !(visc >= 0) || (dir != 1 && dir != -1))
    return VF_EINVAL;
  const vf_params *par = vf_model_params(c->w->model);
  c->visc0 = c->p.which == VF_PAR_ETA_IN ? par->eta_in : par->eta_mb;
  c->shear0 = par->shear;
  c->npts = 0;
  c->stop = VF_TSC_STOP_RUNNING;
  c->undefined_seen = 0;
  c->fatal_status = 0;
  c->end_status = VF_EFAILED;
  c->have_last = 0;
  c->tprev = 1.0;
  double y0[2] = {visc, log(shear)}, d[2] = {(double)dir, 0.0};
  int st = cont_curve_set(c->tracer, y0, d);
  if (st) {
    c->stop = VF_TSC_STOP_FAILED;
    restore_model(c);
    return c->fatal_status ? c->fatal_status : VF_EFAILED;
  }
  return push_point(c, cont_curve_y(c->tracer), cont_curve_tangent(c->tracer), 0);
}

/* A point accepted beyond the box (the tracer's own edge stop does not
 * apply to a run that starts on the edge) is moved onto the edge: corrected
 * onto the curve with the leaving coordinate held at the edge value.
 * 0: inside; 1: moved onto the edge; -1: the correction failed. */
static int clip_to_box(vf_tsc_curve *c, double y[2]) {
  double lo[2] = {c->p.visc_lo, log(c->p.shear_lo)};
  double hi[2] = {c->p.visc_hi, log(c->p.shear_hi)};
  for (int k = 0; k < 2; k++) {
    if (y[k] >= lo[k] && y[k] <= hi[k]) continue;
    double anchor[2] = {y[0], y[1]}, v[2] = {0, 0};
    anchor[k] = y[k] < lo[k] ? lo[k] : hi[k];
    v[k] = 1.0;
    double z[2] = {anchor[0], anchor[1]};
    int iters;
    if (cont_curve_correct(c->tracer, z, anchor, v, 0.0, &iters)) return -1;
    y[0] = z[0];
    y[1] = z[1];
    return 1;
  }
  return 0;
}

/* The end on the saddle-node curve next to the last point (the exact
 * connection only), appended when it lies in the box and within END_REACH
 * of that point in (visc, ln shear); its tangent is the unit chord from
 * the last point.  Not located: end_status says why, nothing appended. */
#define END_REACH 1e-2
static int append_end(vf_tsc_curve *c) {
  const vf_tsc_point *last = &c->pts[c->npts - 1];
  if (!c->p.locate_end || c->p.alpha_reset > 0) return VF_SUCCESS;
  int st = vf_tsc_end_locate(c->w, c->p.which, last->visc, last->shear,
                             last->dvisc > 0 ? 1 : -1, &c->end, NULL, 0);
  if ((c->end_status = st)) return VF_SUCCESS;
  const vf_tsc_fold *e = &c->end.fold;
  double y[2] = {e->visc, log(e->shear)};
  double d[2] = {y[0] - last->visc, y[1] - log(last->shear)}, len = hypot(d[0], d[1]);
  if (len > END_REACH || !(len > 0) || y[0] < c->p.visc_lo || y[0] > c->p.visc_hi ||
      e->shear < c->p.shear_lo || e->shear > c->p.shear_hi) {
    c->end_status = VF_EFAILED;
    return VF_SUCCESS;
  }
  d[0] /= len;
  d[1] /= len;
  st = push_point(c, y, d, 0);
  if (!st) c->pts[c->npts - 1].shear = e->shear; /* not exp(ln shear) */
  return st;
}

int vf_tsc_curve_iterate(vf_tsc_curve *c) {
  if (!c || c->stop != VF_TSC_STOP_RUNNING) return VF_EINVAL;
  c->undefined_seen = 0;
  int st = cont_curve_iterate(c->tracer);
  if (st != CONT_SUCCESS) {
    restore_model(c);
    if (c->undefined_seen && !c->fatal_status) {
      c->stop = VF_TSC_STOP_UNDEFINED;
      st = append_end(c);
      restore_model(c);
      return st;
    }
    c->stop = VF_TSC_STOP_FAILED;
    return c->fatal_status ? c->fatal_status : VF_EFAILED;
  }
  double y[2] = {cont_curve_y(c->tracer)[0], cont_curve_y(c->tracer)[1]};
  int out = clip_to_box(c, y);
  if (out < 0) {
    c->stop = VF_TSC_STOP_FAILED;
    restore_model(c);
    return c->fatal_status ? c->fatal_status : VF_EFAILED;
  }
  /* a run that started on the edge and left it at once: moved back onto
   * its start, which is stored already */
  const vf_tsc_point *last = &c->pts[c->npts - 1];
  int repeat = out && fabs(y[0] - last->visc) <= 1e-12 * (1 + fabs(y[0])) &&
               fabs(y[1] - log(last->shear)) <= 1e-12 * (1 + fabs(y[1]));
  if (!repeat && push_point(c, y, cont_curve_tangent(c->tracer), 0)) {
    c->stop = VF_TSC_STOP_FAILED;
    return VF_ENOMEM;
  }
  if (out) {
    c->stop = VF_TSC_STOP_BOX;
    restore_model(c);
  } else if (cont_curve_test(c->tracer) == CONT_SUCCESS) {
    int why = cont_curve_stop_reason(c->tracer);
    c->stop = why == CONT_CURVE_BOX ? VF_TSC_STOP_BOX : VF_TSC_STOP_MAXPOINTS;
    restore_model(c);
  }
  return VF_SUCCESS;
}

int vf_tsc_curve_test(const vf_tsc_curve *c) {
  if (!c) return VF_EINVAL;
  return c->stop == VF_TSC_STOP_RUNNING ? VF_CONTINUE : VF_SUCCESS;
}
int vf_tsc_curve_stop(const vf_tsc_curve *c) { return c->stop; }
int vf_tsc_curve_end(const vf_tsc_curve *c, vf_tsc_end_result *end) {
  if (!c) return VF_EINVAL;
  if (c->end_status == VF_SUCCESS && end) *end = c->end;
  return c->end_status;
}
size_t vf_tsc_curve_npoints(const vf_tsc_curve *c) { return c->npts; }
const vf_tsc_point *vf_tsc_curve_points(const vf_tsc_curve *c) { return c->pts; }

int vf_tsc_curve_run(vf_tsc_curve *c, double visc, double shear, int dir) {
  int st = vf_tsc_curve_set(c, visc, shear, dir);
  while (st == VF_SUCCESS && vf_tsc_curve_test(c) == VF_CONTINUE)
    st = vf_tsc_curve_iterate(c);
  return st;
}
