/* tsconnect_end.c -- the end of the tumbling-to-swinging line on a
 * saddle-node curve of the tank-treading boundary (tsconnect.h, "the end
 * of the line"): the fold point E by the engine's fold polish, the value
 * G_f of its exit centre manifold, and the zero of G_f along the fold
 * curve. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cont/cont_codim1.h"
#include "cont/cont_status.h"
#include "geometry_internal.h"
#include "status_internal.h"
#include "tsconnect_internal.h"
#include "vesflow/fixed_points.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

/* The engine's view of the model for fold points: the field in strain
 * time (per_shear, so |f| and the fold coefficient are O(1) at any shear)
 * on the physical family s >= 0. */
typedef struct {
  vf_tsc_workspace *w;
  int which;
  vf_problem *pr;
  cont_eval *E;
  cont_codim1 *cd;
  vf_fp_workspace *fw;
  vf_tsc_fold ref; /* the fold the shear line search starts from */
  int n_eval;
} fold_ctx;

static void fold_ctx_free(fold_ctx *c) {
  cont_codim1_free(c->cd);
  cont_eval_free(c->E);
  vf_problem_free(c->pr);
  vf_fp_free(c->fw);
}

static int fold_ctx_init(fold_ctx *c, vf_tsc_workspace *w, int which) {
  memset(c, 0, sizeof *c);
  c->w = w;
  c->which = which;
  vf_model *m = vf_tsc_model(w);
  vf_problem_params pp;
  vf_problem_params_default(&pp);
  pp.per_shear = 1;
  pp.physical_only = 1;
  int st;
  c->pr = vf_problem_alloc(vf_model_table(m), vf_model_params(m), &pp, &st);
  if (!c->pr) return st;
  c->E = cont_eval_alloc(vf_problem_cont(c->pr), NULL);
  c->cd = c->E ? cont_codim1_alloc(c->E, NULL) : NULL;
  c->fw = vf_fp_alloc(NULL);
  if (!c->cd || !c->fw) {
    fold_ctx_free(c);
    return VF_ENOMEM;
  }
  return VF_SUCCESS;
}

/* Fold polish (Kuznetsov sec. 10.2.1: f = 0 and the bordered g = 0 in
 * (s, theta, visc), the engine's cont_fold_polish) at fixed shear from
 * the state x, viscosity visc and null-vector guess v0; then the fold
 * coefficient a and the unit null vector q (cont_fold_coefficient), q
 * turned to the exit side: xi' = a xi^2 along q, so orbits leave E
 * towards sign(a) q. */
static int fold_polish(fold_ctx *c, const double x0[2], double visc,
                       double shear, const double v0[2], vf_tsc_fold *f) {
  double p[VF_PROBLEM_NP], x[2] = {x0[0], x0[1]}, q[2], a;
  vf_problem_param_vector(c->pr, p);
  p[VF_PAR_SHEAR] = vf_problem_param_coord(c->pr, shear, VF_PAR_SHEAR);
  p[c->which] = visc;
  int st = cont_fold_polish(c->cd, c->which, x, p, v0, NULL);
  if (!st) st = cont_fold_coefficient(c->cd, x, p, v0, &a, q, NULL);
  if (st) return vf_status_from_cont(st);
  if (!(x[0] > 0 && p[c->which] >= 0 && isfinite(a) && a != 0)) return VF_EFAILED;
  double sgn = a > 0 ? 1.0 : -1.0, nq = hypot(q[0], q[1]);
  f->visc = p[c->which];
  f->shear = shear;
  f->s = x[0];
  f->theta = remainder(x[1], VF_PI); /* theta is an angle mod pi */
  f->alpha = vf_model_alpha_of_s(vf_tsc_model(c->w), x[0]);
  f->a = fabs(a);
  f->q[0] = sgn * q[0] / nq;
  f->q[1] = sgn * q[1] / nq;
  return VF_SUCCESS;
}

/* The nearest (stable, saddle) pair of fixed points at (visc, shear):
 * their midpoint and unit difference.  VF_EFAILED if there is none. */
static int merging_pair(fold_ctx *c, double visc, double shear, double x[2],
                        double v[2]) {
  vf_model *m = vf_tsc_model(c->w);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  if (vf_model_set_param(m, c->which, visc) ||
      vf_model_set_param(m, VF_PAR_SHEAR, shear))
    return VF_EINVAL;
  int st = vf_fp_find(c->fw, m, fp, VF_FP_MAX_POINTS, &n);
  if (st) return st;
  double best = INFINITY;
  for (size_t i = 0; i < n && i < VF_FP_MAX_POINTS; i++)
    for (size_t j = 0; j < n && j < VF_FP_MAX_POINTS; j++) {
      if (!(fp[i].type == VF_FP_STABLE_NODE && fp[j].type == VF_FP_SADDLE)) continue;
      double ds = fp[j].s - fp[i].s, dt = remainder(fp[j].theta - fp[i].theta, VF_PI);
      double d = hypot(ds, dt);
      if (d >= best) continue;
      best = d;
      x[0] = fp[i].s + 0.5 * ds;
      x[1] = fp[i].theta + 0.5 * dt;
      v[0] = ds / d;
      v[1] = dt / d;
    }
  return isfinite(best) ? VF_SUCCESS : VF_EFAILED;
}

/* Step from visc at fixed shear towards dir (then the other way) by
 * 1e-4, 2e-4, ... max(1, visc) until a merging pair exists, and polish
 * the fold from it; the fold must lie between visc and that step. */
static int fold_seed(fold_ctx *c, double visc, double shear, int dir,
                     vf_tsc_fold *f) {
  double scale = fmax(1.0, fabs(visc));
  for (int side = 0; side < 2; side++) {
    double sgn = side ? -dir : dir;
    for (double d = 1e-4; d <= 0.1; d *= 2) {
      double vi = visc + sgn * d * scale, x[2], v[2];
      if (vi < 0) break;
      if (merging_pair(c, vi, shear, x, v)) continue;
      int st = fold_polish(c, x, vi, shear, v, f);
      if (st == VF_SUCCESS && fabs(f->visc - visc) <= 2.0 * d * scale) return st;
      break;
    }
  }
  return VF_EFAILED;
}

int vf_tsc_fold_find(vf_tsc_workspace *w, int which, double visc,
                     double shear, int dir, vf_tsc_fold *fold) {
  if (!w || !fold || (which != VF_PAR_ETA_IN && which != VF_PAR_ETA_MB) ||
      !(visc >= 0) || !(shear > 0) || (dir != 1 && dir != -1))
    return VF_EINVAL;
  vf_model *m = vf_tsc_model(w);
  vf_params saved = *vf_model_params(m);
  fold_ctx c;
  int st = fold_ctx_init(&c, w, which);
  if (!st) st = fold_seed(&c, visc, shear, dir, fold);
  fold_ctx_free(&c);
  vf_model_set_params(m, &saved);
  return st;
}

/* Distance from E in (s, theta) beyond which the exit leg is checked as
 * the return of W^u(S+) is (> the largest fold_eps, 1e-3). */
#define LEAVE_RADIUS 1e-2

int vf_tsc_eval_fold(vf_tsc_workspace *w, int which, const vf_tsc_fold *f,
                     vf_tsc_eval_info *info) {
  if (!w || !f || !info || (which != VF_PAR_ETA_IN && which != VF_PAR_ETA_MB))
    return VF_EINVAL;
  memset(info, 0, sizeof *info);
  vf_model *m = vf_tsc_model(w);
  if (vf_model_set_param(m, which, f->visc) ||
      vf_model_set_param(m, VF_PAR_SHEAR, f->shear))
    return VF_EINVAL;
  vf_tsc_local loc;
  int st = vf__tsc_prepare(w, &loc);
  if (!st) st = vf__tsc_incoming(w, &loc, info);
  if (st) return st;
  /* on the exit centre manifold at xi = eps: it leaves E in a strain
   * ~ 1/(a eps).  Unchecked out to LEAVE_RADIUS, where the offset from the
   * manifold (O(eps^2) at the start, with a velocity of the same order as
   * the centre flow a eps^2 there, which the return leg's side test would
   * misread) has decayed and the centre flow dominates. */
  const vf_tsc_params *p = vf_tsc_get_params(w);
  double eps = p->fold_eps, e[2] = {f->s, f->theta};
  double y[2] = {f->s + eps * f->q[0], f->theta + eps * f->q[1]};
  st = vf__tsc_leave(w, e, LEAVE_RADIUS, p->cap_strain + 4.0 / (f->a * eps), y, info);
  if (!st) st = vf__tsc_return(w, y, p->cap_strain, info);
  if (st) return st;
  vf__tsc_finish(info);
  return VF_SUCCESS;
}

/* G_f at shear x on the fold curve, polished from the reference fold; the
 * side of an orbit that does not return as its sign (as g_of_shear). */
static int gf_of_shear(double x, void *data, double *gf) {
  fold_ctx *c = data;
  vf_tsc_fold f;
  double x0[2] = {c->ref.s, c->ref.theta};
  int st = fold_polish(c, x0, c->ref.visc, x, c->ref.q, &f);
  if (st) return st;
  vf_tsc_eval_info info;
  st = vf_tsc_eval_fold(c->w, c->which, &f, &info);
  c->n_eval++;
  if (st && st != VF_EUNDECIDED) return st;
  *gf = info.G;
  return VF_SUCCESS;
}

/* A bracket [lo, hi] of a sign change of G_f around shear, widened from
 * 1e-3 relative by 4x up to a factor 2. */
static int gf_bracket(fold_ctx *c, double shear, vf_tsc_end_result *out,
                      double *lo, double *hi) {
  for (double d = 1e-3; d <= 1.0; d *= 4) {
    *lo = shear / (1.0 + d);
    *hi = shear * (1.0 + d);
    int st = gf_of_shear(*lo, c, &out->G_lo);
    if (!st) st = gf_of_shear(*hi, c, &out->G_hi);
    if (st) return st;
    if ((out->G_lo > 0) != (out->G_hi > 0)) return VF_SUCCESS;
  }
  return VF_EFAILED;
}

static int end_search(fold_ctx *c, double visc, double shear, int dir,
                      vf_tsc_end_result *out, char *msg, size_t msglen) {
  const vf_tsc_params *p = vf_tsc_get_params(c->w);
  double lo, hi, g;
  int st = fold_seed(c, visc, shear, dir, &c->ref);
  if (st) {
    snprintf(msg, msglen, "end: no saddle-node point near (%.10g, %.10g)", visc, shear);
    return st;
  }
  if ((st = gf_bracket(c, shear, out, &lo, &hi))) {
    snprintf(msg, msglen, "end: G_f has no sign change near shear %.10g on the "
                          "saddle-node curve (%s)", shear, vf_strerror(st));
    return st;
  }
  st = vf__root_brent(gf_of_shear, c, lo, hi, p->shear_rtol, p->max_iter, &g);
  double x0[2] = {c->ref.s, c->ref.theta};
  if (!st) st = fold_polish(c, x0, c->ref.visc, g, c->ref.q, &out->fold);
  if (st) snprintf(msg, msglen, "end: %s locating the zero of G_f", vf_strerror(st));
  out->bracket = p->shear_rtol * g;
  return st;
}

int vf_tsc_end_locate(vf_tsc_workspace *w, int which, double visc,
                      double shear, int dir, vf_tsc_end_result *out,
                      char *msg, size_t msglen) {
  char dummy[8];
  if (!msg || !msglen) { msg = dummy; msglen = sizeof dummy; }
  msg[0] = '\0';
  if (!w || !out || (which != VF_PAR_ETA_IN && which != VF_PAR_ETA_MB) ||
      !(visc >= 0) || !(shear > 0) || (dir != 1 && dir != -1))
    return vf__invalid(msg, msglen, "end: need which eta_in or eta_mb, visc >= 0, "
                                    "shear > 0, dir +-1");
  memset(out, 0, sizeof *out);
  vf_model *m = vf_tsc_model(w);
  vf_params saved = *vf_model_params(m);
  fold_ctx c;
  int st = fold_ctx_init(&c, w, which);
  if (!st) st = end_search(&c, visc, shear, dir, out, msg, msglen);
  out->n_eval = c.n_eval;
  fold_ctx_free(&c);
  vf_model_set_params(m, &saved);
  return st;
}
