/* boundary.c -- fold and Hopf curves bounding the tank-treading region, by
 * two-parameter continuation (see vesflow/boundary.h). */
#include "vesflow/boundary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_codim1.h"
#include "cont/cont_problem.h"
#include "cont/cont_status.h"
#include "vesflow/classify.h"
#include "vesflow/fixed_points.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

#define BD_PI 3.14159265358979323846
#define BD_N 3   /* equations: f_s, f_theta, test function */
#define BD_M 4   /* unknowns: s, theta, visc, u = ln shear */
#define BD_NCD2 2 /* codim-2 test functions per curve (before seed lines) */
#define BD_CROSS_N 6

enum { Y_S = 0, Y_TH = 1, Y_V = 2, Y_U = 3 };

/* Internal tag of a stored point: regular, or the codim-2 event it is. */
enum { TAG_REGULAR = 0, TAG_BT = 1, TAG_CUSP = 2, TAG_GH = 3 };

typedef struct {
  vf_bd_kind kind;
  int line;      /* seed line */
  double y[BD_M];
  int traced;
} bd_seed;

/* A located crossing of a traced curve with a seed line (for dedup). */
typedef struct {
  vf_bd_kind kind;
  int line;
  double y[BD_M];
} bd_hit;

/* A special point with its position on the curve(s): pos = i + frac
 * between points i and i + 1. */
typedef struct {
  vf_bd_special sp;
  double pos, pos2;
} bd_special;

/* One sample of the fixed-point manifold of a seed line (seed_method
 * VF_BD_SEED_MANIFOLD): the fixed point at shape s and its viscosity. */
typedef struct {
  double s, th, v, tr, det;
  int ok; /* 0 no fixed point at this s; 1 fixed point with J; 2 fixed
             point at a viscosity outside the model's domain (no J) */
} bd_msample;

typedef struct {
  vf_bd_workspace *w;
  vf_bd_kind kind;
  double wprev[2]; /* left null vector at the last point (orientation) */
  int have_wprev;
  double last_l1;
  double prev_det; /* det at the last accepted point (Hopf curve) */
} bd_tracer_user;

struct vf_bd_workspace {
  const vf_shape_table *table;
  vf_params base;
  vf_bd_plane plane;
  vf_param_id vid;
  vf_bd_params par;
  double s_max, u_lo, u_hi;
  vf_model *model;
  vf_fp_workspace *fpw;
  vf_classify_workspace *cw; /* classify_outside only */
  vf_fixed_point fp[VF_FP_MAX_POINTS], fp2[VF_FP_MAX_POINTS];
  vf_problem *prob;
  cont_eval *E;
  cont_codim1 *cd1;
  cont_curve *tracer[2];
  bd_tracer_user tu[2];
  double *lines; /* u of the seed lines */
  bd_seed *seeds;
  size_t nseeds, cap_seeds, next_seed;
  bd_hit *hits;
  size_t nhits, cap_hits;
  vf_bd_curve *curves;
  size_t ncurves;
  vf_bd_point *pts;
  int *tags;
  size_t npts, cap_pts;
  vf_bd_point *dirbuf[2];
  int *dirtag[2];
  size_t ndir[2];
  bd_special *sps;
  size_t nsp;
  bd_msample *ms; /* manifold samples of one seed line */
  size_t nms, cap_ms;
  char msg[256];
};

/* ---------------------------------------------------------------------- */
const char *vf_bd_label_name(int label) {
  switch (label) {
  case VF_BD_LABEL_SN_THETA0: return "sn-theta0";
  case VF_BD_LABEL_SN_THETANEG: return "sn-theta-neg";
  case VF_BD_LABEL_SN_INNER: return "sn-inner";
  case VF_BD_LABEL_HOPF_SUPER: return "hopf-super";
  case VF_BD_LABEL_HOPF_SUB: return "hopf-sub";
  case VF_BD_LABEL_HOPF_INNER: return "hopf-inner";
  case VF_BD_LABEL_NEUTRAL: return "neutral-saddle";
  default: return "?";
  }
}

const char *vf_bd_sp_name(int type) {
  switch (type) {
  case VF_BD_SP_BT: return "BT";
  case VF_BD_SP_CUSP: return "CP";
  case VF_BD_SP_GH: return "GH";
  case VF_BD_SP_CROSS: return "X";
  case VF_BD_SP_END: return "END";
  case VF_BD_SP_TS: return "TS";
  default: return "?";
  }
}

vf_param_id vf_bd_visc_param(vf_bd_plane plane) {
  return plane == VF_BD_PLANE_ETA_MB ? VF_PAR_ETA_MB : VF_PAR_ETA_IN;
}

void vf_bd_params_default(vf_bd_params *p) {
  p->shear_lo = 0.1;
  p->shear_hi = 100.0;
  p->visc_lo = 0.0;
  p->visc_hi = 10.0;
  p->seed_lines = 7;
  p->seed_samples = 60;
  p->seed_method = VF_BD_SEED_MANIFOLD;
  p->manifold_dtheta = 0.02;
  p->manifold_dvisc = 0.01;
  p->manifold_max_samples = 20000;
  p->bisect_tol = 1e-6;
  p->own_tol = 1e-4;
  p->theta0_tol = 0.05;
  p->s_edge_frac = 0.98;
  p->jac_step = 1e-6;
  p->cross_tol = 1e-12;
  p->cross_maxit = 30;
  p->max_curves = 32;
  p->max_curve_points = 4000;
  p->max_special = 256;
  p->classify_outside = 0;
  p->outside_dvisc = 5e-3;
  p->outside_stride = 8;
  p->ts_tol = 1e-3;
  cont_curve_params_default(&p->curve);
  p->curve.h0 = 0.02;
  p->curve.hmax = 0.08;
  p->curve.tol_res = 1e-12;
  p->curve.tol_step = 1e-10;
  p->curve.max_points = 2000;
}

static int bad_param(char *msg, size_t len, const char *text) {
  if (msg && len) snprintf(msg, len, "%s", text);
  return VF_EINVAL;
}

int vf_bd_params_check(const vf_bd_params *p, char *msg, size_t len) {
  if (!p) return bad_param(msg, len, "boundary parameters: NULL");
  if (!(p->shear_lo > 0) || !(p->shear_hi > p->shear_lo) ||
      !isfinite(p->shear_hi) || p->shear_hi > 1e8)
    return bad_param(msg, len, "shear range must satisfy 0 < lo < hi <= 1e8");
  if (!(p->visc_lo >= 0) || !(p->visc_hi > p->visc_lo) ||
      !isfinite(p->visc_hi) || p->visc_hi > 1e6)
    return bad_param(msg, len,
                     "viscosity range must satisfy 0 <= lo < hi <= 1e6");
  if (p->seed_lines < 2 || p->seed_lines > 1000)
    return bad_param(msg, len, "seed_lines must lie in [2, 1000]");
  if (p->seed_samples < 3 || p->seed_samples > 100000)
    return bad_param(msg, len, "seed_samples must lie in [3, 100000]");
  if (p->seed_method != VF_BD_SEED_MANIFOLD && p->seed_method != VF_BD_SEED_FINDER)
    return bad_param(msg, len, "seed_method must be manifold or finder");
  if (!(p->manifold_dtheta > 0) || !(p->manifold_dvisc > 0) ||
      p->manifold_max_samples < p->seed_samples + 2)
    return bad_param(msg, len, "manifold_dtheta, manifold_dvisc must be > 0 "
                               "and manifold_max_samples > seed_samples + 1");
  if (!(p->bisect_tol > 0) || !(p->own_tol > 0) || !(p->theta0_tol >= 0) ||
      !(p->jac_step > 0) || !(p->cross_tol > 0) || p->cross_maxit < 1)
    return bad_param(msg, len, "tolerances must be positive");
  if (!(p->outside_dvisc > 0) || p->outside_dvisc > 0.5 ||
      p->outside_stride < 1 || !(p->ts_tol > 0))
    return bad_param(msg, len, "outside_dvisc must lie in (0, 0.5], "
                               "outside_stride >= 1, ts_tol > 0");
  if (!(p->s_edge_frac > 0.5 && p->s_edge_frac < 1.0))
    return bad_param(msg, len, "s_edge_frac must lie in (0.5, 1)");
  if (p->max_curves < 1 || p->max_curve_points < 8 || p->max_special < 4)
    return bad_param(msg, len, "capacities too small");
  if (p->curve.max_points < 2 ||
      (size_t)p->curve.max_points * 2 > p->max_curve_points + 2)
    return bad_param(msg, len, "curve.max_points must be >= 2 and at most "
                               "max_curve_points/2");
  return VF_SUCCESS;
}

/* ---- the model at a point y = (s, theta, visc, u) ------------------------ */
static int set_vu(vf_bd_workspace *w, double v, double u) {
  if (!isfinite(v) || !isfinite(u)) return VF_EDOM;
  int st = vf_model_set_param(w->model, w->vid, v);
  if (st) return st;
  return vf_model_set_param(w->model, VF_PAR_SHEAR, exp(u));
}

static double det2(const double J[4]) { return J[0] * J[3] - J[1] * J[2]; }

/* The test function of a curve kind at the model's parameters, scaled to be
 * shear-free (boundary.h "Defining systems"). */
static int test_value(vf_bd_workspace *w, vf_bd_kind kind, const double x[2],
                      double *T) {
  double J[4];
  int st = vf_model_jac(w->model, x, J);
  if (st) return st;
  double g = vf_model_params(w->model)->shear;
  *T = kind == VF_BD_FOLD ? det2(J) / (g * g) : (J[0] + J[3]) / g;
  return isfinite(*T) ? VF_SUCCESS : VF_EDOM;
}

static int test_at(vf_bd_workspace *w, vf_bd_kind kind, const double *y,
                   double *T) {
  int st = set_vu(w, y[Y_V], y[Y_U]);
  if (st) return st;
  return test_value(w, kind, y, T);
}

/* SUNDIALS-style mapping for the tracer: domain problems are recoverable. */
static int cb_code(int st) {
  if (st == VF_SUCCESS) return 0;
  return (st == VF_EDOM || st == VF_EINVAL) ? 1 : -1;
}

static int bd_H(const double *y, double *h, void *user) {
  bd_tracer_user *tu = user;
  vf_bd_workspace *w = tu->w;
  int st = set_vu(w, y[Y_V], y[Y_U]);
  if (st) return cb_code(st);
  double f[2];
  if ((st = vf_model_rhs(w->model, y, f))) return cb_code(st);
  double g = exp(y[Y_U]);
  h[0] = f[0] / g;
  h[1] = f[1] / g;
  return cb_code(test_value(w, tu->kind, y, &h[2]));
}

/* DH = [f_x/g, f_v/g, d(f/g)/du ; grad T], 3 x 4 column-major.  The f rows
 * are analytic (vf_model_jac, vf_model_dparam); the T row is by central
 * differences of the analytic Jacobian. */
static int bd_DH(const double *y, double *DH, void *user) {
  bd_tracer_user *tu = user;
  vf_bd_workspace *w = tu->w;
  int st = set_vu(w, y[Y_V], y[Y_U]);
  if (st) return cb_code(st);
  double J[4], fv[2], fg[2], f[2], g = exp(y[Y_U]);
  if ((st = vf_model_jac(w->model, y, J)) ||
      (st = vf_model_rhs(w->model, y, f)) ||
      (st = vf_model_dparam(w->model, y, w->vid, fv)) ||
      (st = vf_model_dparam(w->model, y, VF_PAR_SHEAR, fg)))
    return cb_code(st);
  for (int i = 0; i < 2; i++) {
    DH[i + 0 * BD_N] = J[2 * i + 0] / g;
    DH[i + 1 * BD_N] = J[2 * i + 1] / g;
    DH[i + 2 * BD_N] = fv[i] / g;
    /* d/du (f/g) with g = e^u: df/dg - f/g */
    DH[i + 3 * BD_N] = fg[i] - f[i] / g;
  }
  double yy[BD_M];
  for (int j = 0; j < BD_M; j++) {
    double hj = w->par.jac_step * fmax(1.0, fabs(y[j])), Tp, Tm;
    memcpy(yy, y, sizeof yy);
    yy[j] = y[j] + hj;
    if ((st = test_at(w, tu->kind, yy, &Tp))) return cb_code(st);
    if (j == Y_V && y[j] - hj < 0.0) {
      /* at the edge visc = 0 (negative viscosities are rejected by the
       * model): second-order one-sided difference */
      double T0, T2;
      yy[j] = y[j];
      if ((st = test_at(w, tu->kind, yy, &T0))) return cb_code(st);
      yy[j] = y[j] + 2.0 * hj;
      if ((st = test_at(w, tu->kind, yy, &T2))) return cb_code(st);
      DH[2 + j * BD_N] = (-3.0 * T0 + 4.0 * Tp - T2) / (2.0 * hj);
      continue;
    }
    yy[j] = y[j] - hj;
    if ((st = test_at(w, tu->kind, yy, &Tm))) return cb_code(st);
    DH[2 + j * BD_N] = (Tp - Tm) / (2.0 * hj);
  }
  return 0;
}

/* Right / left null vectors of a (nearly) singular 2x2 J, unit length:
 * J v = 0 from the row of larger norm, w^T J = 0 from the larger column. */
static void null_vectors(const double J[4], double v[2], double wv[2]) {
  double r0 = hypot(J[0], J[1]), r1 = hypot(J[2], J[3]);
  if (r0 >= r1) { v[0] = -J[1]; v[1] = J[0]; }
  else { v[0] = -J[3]; v[1] = J[2]; }
  double c0 = hypot(J[0], J[2]), c1 = hypot(J[1], J[3]);
  if (c0 >= c1) { wv[0] = -J[2]; wv[1] = J[0]; }
  else { wv[0] = -J[3]; wv[1] = J[1]; }
  double nv = hypot(v[0], v[1]), nw = hypot(wv[0], wv[1]);
  if (nv > 0) { v[0] /= nv; v[1] /= nv; }
  if (nw > 0) { wv[0] /= nw; wv[1] /= nw; }
}

/* Fold normal-form coefficient a = w^T B(v,v) / (|w||v|^2) (Kuznetsov
 * sec. 10.2.1 with unit vectors), B(v,v) = d/de [J(x + e v)] v by central
 * differences; the sign of w follows *wref (orientation along a curve). */
static int fold_coefficient(vf_bd_workspace *w, const double x[2],
                            double *wref, int *have_ref, double *a) {
  double J[4], Jp[4], Jm[4], v[2], wv[2], xp[2], xm[2];
  int st = vf_model_jac(w->model, x, J);
  if (st) return st;
  null_vectors(J, v, wv);
  if (*have_ref && wv[0] * wref[0] + wv[1] * wref[1] < 0) {
    wv[0] = -wv[0];
    wv[1] = -wv[1];
  }
  double h = w->par.jac_step * fmax(1.0, fabs(x[0]) + fabs(x[1])) * 10.0;
  for (int i = 0; i < 2; i++) {
    xp[i] = x[i] + h * v[i];
    xm[i] = x[i] - h * v[i];
  }
  if ((st = vf_model_jac(w->model, xp, Jp)) ||
      (st = vf_model_jac(w->model, xm, Jm)))
    return st;
  double Bv[2], g = vf_model_params(w->model)->shear;
  for (int i = 0; i < 2; i++)
    Bv[i] = ((Jp[2 * i] - Jm[2 * i]) * v[0] +
             (Jp[2 * i + 1] - Jm[2 * i + 1]) * v[1]) / (2.0 * h);
  *a = (wv[0] * Bv[0] + wv[1] * Bv[1]) / g;
  wref[0] = wv[0];
  wref[1] = wv[1];
  *have_ref = 1;
  return isfinite(*a) ? VF_SUCCESS : VF_EDOM;
}

/* First Lyapunov coefficient at a Hopf point of the model (problem.h
 * adapter, c1's cont_hopf_l1); the model's parameters must be set. */
static int lyapunov(vf_bd_workspace *w, const double x[2], double *l1) {
  const vf_params *mp = vf_model_params(w->model);
  double p[VF_PROBLEM_NP] = {mp->shear, mp->eta_in, mp->eta_mb}, omega;
  int st = cont_hopf_l1(w->cd1, x, p, 0.0, &omega, l1);
  if (st) return VF_EFAILED;
  return isfinite(*l1) ? VF_SUCCESS : VF_EFAILED;
}

/* Monitor: tf[0] BT test, tf[1] cusp (fold) or GH (Hopf), tf[2 + i] = u -
 * u_i (crossing of seed line i, for deduplication of seeds). */
static int bd_monitor(const cont_curve_point *pt, double *tf, int *want,
                      void *user) {
  bd_tracer_user *tu = user;
  vf_bd_workspace *w = tu->w;
  const double *y = pt->y;
  int st = set_vu(w, y[Y_V], y[Y_U]);
  if (st) return cb_code(st);
  double J[4], g = exp(y[Y_U]);
  if ((st = vf_model_jac(w->model, y, J))) return cb_code(st);
  if (tu->kind == VF_BD_FOLD) {
    double wref[2] = {tu->wprev[0], tu->wprev[1]};
    int have = tu->have_wprev;
    tf[0] = (J[0] + J[3]) / g;
    if ((st = fold_coefficient(w, y, wref, &have, &tf[1]))) return cb_code(st);
    if (pt->index >= 0) { /* accepted point: new orientation reference */
      tu->wprev[0] = wref[0];
      tu->wprev[1] = wref[1];
      tu->have_wprev = 1;
    }
  } else {
    double det = det2(J);
    tf[0] = det / (g * g);
    if (det > 0) {
      double l1;
      if (lyapunov(w, y, &l1) == VF_SUCCESS) tf[1] = l1;
      else { tf[1] = tu->last_l1; want[1] = 0; }
    } else {
      tf[1] = tu->last_l1;
      want[1] = 0;
    }
    if (!(tu->prev_det > 0)) want[1] = 0;
    if (pt->index >= 0) {
      tu->last_l1 = tf[1];
      tu->prev_det = det;
    }
  }
  for (size_t i = 0; i < w->par.seed_lines; i++)
    tf[BD_NCD2 + i] = y[Y_U] - w->lines[i];
  return 0;
}

/* ---- allocation -------------------------------------------------------- */
static cont_curve *make_tracer(vf_bd_workspace *w, vf_bd_kind kind) {
  bd_tracer_user *tu = &w->tu[kind == VF_BD_FOLD ? 0 : 1];
  tu->w = w;
  tu->kind = kind;
  cont_curve_fns fns;
  memset(&fns, 0, sizeof fns);
  fns.N = BD_N;
  fns.H = bd_H;
  fns.DH = bd_DH;
  fns.ntf = BD_NCD2 + (int)w->par.seed_lines;
  fns.monitor = bd_monitor;
  fns.user = tu;
  return cont_curve_alloc(&fns, &w->par.curve);
}

vf_bd_workspace *vf_bd_alloc(const vf_shape_table *table,
                             const vf_params *base, vf_bd_plane plane,
                             const vf_bd_params *p, int *status, char *msg,
                             size_t msglen) {
  int dummy;
  if (!status) status = &dummy;
  *status = VF_EINVAL;
  vf_bd_params par;
  if (p) par = *p;
  else vf_bd_params_default(&par);
  if (!table || !base) {
    bad_param(msg, msglen, "boundary: NULL table or parameters");
    return NULL;
  }
  if (plane != VF_BD_PLANE_ETA_IN && plane != VF_BD_PLANE_ETA_MB) {
    bad_param(msg, msglen, "boundary: unknown plane");
    return NULL;
  }
  if (vf_params_check(base, msg, msglen) || vf_bd_params_check(&par, msg, msglen))
    return NULL;
  vf_bd_workspace *w = calloc(1, sizeof *w);
  if (!w) { *status = VF_ENOMEM; return NULL; }
  w->table = table;
  w->base = *base;
  w->base.shear = par.shear_lo;
  w->plane = plane;
  w->vid = vf_bd_visc_param(plane);
  w->par = par;
  w->s_max = vf_shape_table_s_max(table);
  w->u_lo = log(par.shear_lo);
  w->u_hi = log(par.shear_hi);
  int st;
  w->model = vf_model_alloc(table, &w->base, &st);
  w->fpw = vf_fp_alloc(NULL);
  if (w->model && par.classify_outside)
    w->cw = vf_classify_alloc(w->model, NULL, &st);
  w->prob = vf_problem_alloc(table, &w->base, NULL, &st);
  if (w->prob) w->E = cont_eval_alloc(vf_problem_cont(w->prob), NULL);
  if (w->E) w->cd1 = cont_codim1_alloc(w->E, NULL);
  w->lines = calloc(par.seed_lines, sizeof(double));
  w->cap_seeds = par.seed_lines * (par.seed_samples + 64) * 2 + 16;
  w->seeds = calloc(w->cap_seeds, sizeof(bd_seed));
  w->cap_hits = par.max_curves * par.seed_lines * 16 + 16;
  w->hits = calloc(w->cap_hits, sizeof(bd_hit));
  w->curves = calloc(par.max_curves, sizeof(vf_bd_curve));
  w->cap_pts = par.max_curves * par.max_curve_points;
  w->pts = calloc(w->cap_pts, sizeof(vf_bd_point));
  w->tags = calloc(w->cap_pts, sizeof(int));
  for (int d = 0; d < 2; d++) {
    w->dirbuf[d] = calloc(par.max_curve_points, sizeof(vf_bd_point));
    w->dirtag[d] = calloc(par.max_curve_points, sizeof(int));
  }
  w->sps = calloc(par.max_special, sizeof(bd_special));
  w->cap_ms = par.manifold_max_samples;
  w->ms = calloc(w->cap_ms, sizeof(bd_msample));
  if (w->model && w->fpw && w->cd1 && w->lines && w->seeds && w->hits &&
      w->curves && w->pts && w->tags && w->dirbuf[0] && w->dirbuf[1] &&
      w->dirtag[0] && w->dirtag[1] && w->sps && w->ms &&
      (w->cw || !par.classify_outside)) {
    w->tracer[0] = make_tracer(w, VF_BD_FOLD);
    w->tracer[1] = make_tracer(w, VF_BD_HOPF);
  }
  if (!w->tracer[0] || !w->tracer[1]) {
    vf_bd_free(w);
    *status = VF_ENOMEM;
    if (msg && msglen) snprintf(msg, msglen, "boundary: out of memory");
    return NULL;
  }
  for (size_t i = 0; i < par.seed_lines; i++)
    w->lines[i] = w->u_lo + (w->u_hi - w->u_lo) * (double)i /
                                (double)(par.seed_lines - 1);
  *status = VF_SUCCESS;
  return w;
}

void vf_bd_free(vf_bd_workspace *w) {
  if (!w) return;
  for (int d = 0; d < 2; d++) {
    cont_curve_free(w->tracer[d]);
    free(w->dirbuf[d]);
    free(w->dirtag[d]);
  }
  cont_codim1_free(w->cd1);
  cont_eval_free(w->E);
  vf_problem_free(w->prob);
  vf_classify_free(w->cw);
  vf_fp_free(w->fpw);
  vf_model_free(w->model);
  free(w->lines);
  free(w->seeds);
  free(w->hits);
  free(w->curves);
  free(w->pts);
  free(w->tags);
  free(w->sps);
  free(w->ms);
  free(w);
}

/* ---- seeds ------------------------------------------------------------- */
/* All fixed points at (v, shear) into out (sorted by alpha); count in *n. */
static int find_all(vf_bd_workspace *w, double v, double u,
                    vf_fixed_point *out, size_t *n) {
  int st = set_vu(w, v, u);
  if (st) return st;
  st = vf_fp_find(w->fpw, w->model, out, VF_FP_MAX_POINTS, n);
  if (*n > VF_FP_MAX_POINTS) *n = VF_FP_MAX_POINTS;
  return st;
}

static int add_seed(vf_bd_workspace *w, vf_bd_kind kind, int line, double s,
                    double th, double v) {
  if (w->nseeds >= w->cap_seeds) return VF_ENOMEM;
  bd_seed *sd = &w->seeds[w->nseeds++];
  sd->kind = kind;
  sd->line = line;
  sd->y[Y_S] = s;
  sd->y[Y_TH] = th;
  sd->y[Y_V] = v;
  sd->y[Y_U] = w->lines[line];
  sd->traced = 0;
  return VF_SUCCESS;
}

/* A change of the fixed-point count between vlo (count nlo) and vhi:
 * bisect on the count, then seed at the closest pair on the side with more
 * fixed points (the two that merge). */
static int seed_fold(vf_bd_workspace *w, int line, double vlo, size_t nlo,
                     double vhi) {
  double u = w->lines[line];
  size_t n;
  int st;
  while (vhi - vlo > w->par.bisect_tol * fmax(1.0, fabs(vhi))) {
    double vm = 0.5 * (vlo + vhi);
    if ((st = find_all(w, vm, u, w->fp2, &n))) return st;
    if (n == nlo) vlo = vm;
    else vhi = vm;
  }
  size_t nh;
  if ((st = find_all(w, vlo, u, w->fp, &n)) ||
      (st = find_all(w, vhi, u, w->fp2, &nh)))
    return st;
  const vf_fixed_point *f = n > nh ? w->fp : w->fp2;
  size_t nf = n > nh ? n : nh;
  double v = n > nh ? vlo : vhi, best = INFINITY;
  size_t bi = 0;
  for (size_t i = 0; i + 1 < nf; i++) {
    double d = hypot(f[i].s - f[i + 1].s, f[i].theta - f[i + 1].theta);
    if (d < best) { best = d; bi = i; }
  }
  if (nf < 2) return VF_SUCCESS; /* count change without a pair: skip */
  return add_seed(w, VF_BD_FOLD, line, 0.5 * (f[bi].s + f[bi + 1].s),
                  0.5 * (f[bi].theta + f[bi + 1].theta), v);
}

/* Fixed point k changes trace sign between vlo and vhi with det > 0:
 * bisect on the trace sign, following the fixed point by Newton. */
static int seed_hopf(vf_bd_workspace *w, int line, double vlo, double vhi,
                     const vf_fixed_point *flo) {
  double u = w->lines[line], y[2] = {flo->s, flo->theta};
  double tlo = flo->trace;
  vf_fixed_point fp;
  int st;
  while (vhi - vlo > w->par.bisect_tol * fmax(1.0, fabs(vhi))) {
    double vm = 0.5 * (vlo + vhi);
    if ((st = set_vu(w, vm, u))) return st;
    if ((st = vf_fp_polish(w->fpw, w->model, y, &fp))) return VF_SUCCESS;
    y[0] = fp.s;
    y[1] = fp.theta;
    if ((fp.trace > 0) == (tlo > 0)) vlo = vm;
    else vhi = vm;
  }
  return add_seed(w, VF_BD_HOPF, line, y[0], y[1], 0.5 * (vlo + vhi));
}

/* Match fixed points of two neighbouring samples by order in alpha (same
 * count): a trace sign change with det > 0 at both is a Hopf bracket. */
static int scan_line(vf_bd_workspace *w, int line) {
  size_t M = w->par.seed_samples, nprev = 0, n;
  double u = w->lines[line], vprev = 0;
  vf_fixed_point prev[VF_FP_MAX_POINTS];
  int st;
  for (size_t j = 0; j < M; j++) {
    double v = w->par.visc_lo +
               (w->par.visc_hi - w->par.visc_lo) * (double)j / (double)(M - 1);
    if ((st = find_all(w, v, u, w->fp, &n))) return st;
    vf_fixed_point cur[VF_FP_MAX_POINTS];
    memcpy(cur, w->fp, n * sizeof *cur);
    if (j > 0 && n != nprev) {
      if ((st = seed_fold(w, line, vprev, nprev, v))) return st;
    } else if (j > 0) {
      for (size_t k = 0; k < n; k++)
        if (prev[k].det > 0 && cur[k].det > 0 &&
            (prev[k].trace > 0) != (cur[k].trace > 0))
          if ((st = seed_hopf(w, line, vprev, v, &prev[k]))) return st;
    }
    memcpy(prev, cur, n * sizeof *cur);
    nprev = n;
    vprev = v;
  }
  return VF_SUCCESS;
}

/* The fixed point at shape s on the shear line u, if any (model.md section
 * 5): sin 2theta = c F'(alpha) / shear with c = 3 / (16 pi V*) does not
 * involve the viscosities, and cos 2theta = 1/B with B = b1 + b2 / D
 * (model.md section 4, b1 = f0 f1, b2 = f0 / f1) fixes
 * D = 1 + f2 (eta_in - 1) + f2 f3 eta_mb, hence the plane's viscosity. */
static void manifold_sample(vf_bd_workspace *w, double s, double u,
                            bd_msample *m) {
  vf_shape_point sp;
  memset(m, 0, sizeof *m);
  m->s = s;
  if (vf_shape_table_eval(w->table, s, &sp)) return;
  double c = 3.0 / (16.0 * BD_PI * w->base.vstar);
  double sin2t = c * sp.dF_dalpha / exp(u);
  double a = sp.alpha;
  if (!(fabs(sin2t) < 1.0) || !(a > 0)) return;
  double th = 0.5 * asin(sin2t), B = 1.0 / cos(2.0 * th);
  double b1 = 2.0 * a / (1.0 + a * a);
  double b2 = (1.0 - a * a) * (1.0 - a * a) / (2.0 * a * (1.0 + a * a));
  if (!(B > b1)) return;
  double D = b2 / (B - b1);
  double f3 = w->base.f3 == VF_F3_FULL ? sp.f3full : sp.f3dev;
  double v = w->plane == VF_BD_PLANE_ETA_IN
                 ? 1.0 + (D - 1.0 - sp.f2 * f3 * w->base.eta_mb) / sp.f2
                 : (D - 1.0 - sp.f2 * (w->base.eta_in - 1.0)) / (sp.f2 * f3);
  if (!isfinite(v)) return;
  m->th = th;
  m->v = v;
  m->ok = 2;
  double J[4], x[2] = {s, th};
  if (set_vu(w, v, u) || vf_model_jac(w->model, x, J)) return;
  m->tr = J[0] + J[3];
  m->det = det2(J);
  m->ok = 1;
}

/* Is the change between two neighbouring samples too large to resolve a
 * fold or Hopf point between them? */
static int needs_refine(const vf_bd_workspace *w, const bd_msample *a,
                        const bd_msample *b) {
  if (a->ok != b->ok) return 1; /* edge of the manifold or of the domain */
  if (a->ok == 0) return 0;
  double range = w->par.visc_hi - w->par.visc_lo;
  double lo = w->par.visc_lo - range, hi = w->par.visc_hi + range;
  int near = (a->v >= lo && a->v <= hi) || (b->v >= lo && b->v <= hi);
  if (fabs(a->th - b->th) > w->par.manifold_dtheta) return 1;
  return near && fabs(a->v - b->v) > w->par.manifold_dvisc * range;
}

/* Append samples strictly between a and b (bisection where needed), then
 * b itself.  Depth-limited: intervals narrower than 1e-12 s_max stop. */
static void refine(vf_bd_workspace *w, double u, const bd_msample *a,
                   const bd_msample *b, int depth) {
  if (depth < 48 && b->s - a->s > 1e-12 * w->s_max && needs_refine(w, a, b) &&
      w->nms + 2 < w->cap_ms) {
    bd_msample m;
    manifold_sample(w, 0.5 * (a->s + b->s), u, &m);
    refine(w, u, a, &m, depth + 1);
    bd_msample mm = w->ms[w->nms - 1]; /* == m (copied: ms may be reused) */
    refine(w, u, &mm, b, depth + 1);
    return;
  }
  if (w->nms < w->cap_ms) w->ms[w->nms++] = *b;
}

static int in_box(const vf_bd_workspace *w, double v) {
  return v >= w->par.visc_lo && v <= w->par.visc_hi;
}

/* Seeds of one shear line from the manifold: folds at the extrema of the
 * viscosity along s (det J = 0 there: J x'(s) = -f_visc visc'(s)), Hopf
 * points at sign changes of tr J with det J > 0. */
static int scan_line_manifold(vf_bd_workspace *w, int line) {
  double u = w->lines[line], s_hi = w->par.s_edge_frac * w->s_max;
  size_t N = w->par.seed_samples;
  bd_msample prev, cur;
  w->nms = 0;
  manifold_sample(w, 1e-9 * w->s_max, u, &prev);
  w->ms[w->nms++] = prev;
  for (size_t k = 1; k <= N; k++) {
    manifold_sample(w, s_hi * (double)k / (double)N, u, &cur);
    bd_msample a = w->ms[w->nms - 1];
    refine(w, u, &a, &cur, 0);
  }
  int st;
  for (size_t i = 1; i < w->nms; i++) {
    const bd_msample *a = &w->ms[i - 1], *b = &w->ms[i];
    if (a->ok != 1 || b->ok != 1) continue;
    if (i + 1 < w->nms && w->ms[i + 1].ok == 1) {
      const bd_msample *c = &w->ms[i + 1];
      if ((b->v - a->v) * (c->v - b->v) < 0 && in_box(w, b->v))
        if ((st = add_seed(w, VF_BD_FOLD, line, b->s, b->th, b->v))) return st;
    }
    if ((a->tr > 0) != (b->tr > 0) && a->det > 0 && b->det > 0) {
      double f = a->tr / (a->tr - b->tr);
      double v = a->v + f * (b->v - a->v);
      if (in_box(w, v) &&
          (st = add_seed(w, VF_BD_HOPF, line, a->s + f * (b->s - a->s),
                         a->th + f * (b->th - a->th), v)))
        return st;
    }
  }
  return VF_SUCCESS;
}

int vf_bd_set(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  w->nseeds = w->next_seed = w->nhits = w->ncurves = w->npts = w->nsp = 0;
  w->msg[0] = 0;
  for (size_t i = 0; i < w->par.seed_lines; i++) {
    int st = w->par.seed_method == VF_BD_SEED_FINDER
                 ? scan_line(w, (int)i)
                 : scan_line_manifold(w, (int)i);
    if (st) {
      snprintf(w->msg, sizeof w->msg, "seed search on shear line %g: %s",
               exp(w->lines[i]), vf_strerror(st));
      return st;
    }
  }
  return VF_SUCCESS;
}

int vf_bd_test(const vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  for (size_t i = w->next_seed; i < w->nseeds; i++)
    if (!w->seeds[i].traced) return VF_SUCCESS;
  return -1;
}

/* ---- tracing ----------------------------------------------------------- */
static double theta_dist(double a, double b) {
  double d = fmod(fabs(a - b), BD_PI);
  return fmin(d, BD_PI - d);
}

/* A seed at a BT point (line -1) is known if a curve of its kind already
 * has a BT point there. */
static int bt_seed_is_known(const vf_bd_workspace *w, const bd_seed *sd) {
  for (size_t c = 0; c < w->ncurves; c++) {
    const vf_bd_curve *cv = &w->curves[c];
    if (cv->kind != sd->kind) continue;
    for (size_t i = 0; i < cv->npoints; i++) {
      const vf_bd_point *p = &w->pts[cv->first + i];
      if (w->tags[cv->first + i] != TAG_BT) continue;
      if (fabs(p->visc - sd->y[Y_V]) <= 1e-6 * fmax(1.0, fabs(p->visc)) &&
          fabs(log(p->shear) - sd->y[Y_U]) <= 1e-6)
        return 1;
    }
  }
  return 0;
}

static int seed_is_known(const vf_bd_workspace *w, const bd_seed *sd) {
  if (sd->line < 0) return bt_seed_is_known(w, sd);
  for (size_t k = 0; k < w->nhits; k++) {
    const bd_hit *h = &w->hits[k];
    if (h->kind != sd->kind || h->line != sd->line) continue;
    if (fabs(h->y[Y_V] - sd->y[Y_V]) <= 1e-5 * fmax(1.0, fabs(sd->y[Y_V])) &&
        fabs(h->y[Y_S] - sd->y[Y_S]) <= 1e-4 &&
        theta_dist(h->y[Y_TH], sd->y[Y_TH]) <= 1e-4)
      return 1;
  }
  return 0;
}

static void add_hit(vf_bd_workspace *w, vf_bd_kind kind, int line,
                    const double *y) {
  if (w->nhits >= w->cap_hits) return; /* dedup is an optimisation only */
  bd_hit *h = &w->hits[w->nhits++];
  h->kind = kind;
  h->line = line;
  memcpy(h->y, y, sizeof h->y);
}

static void add_hit(vf_bd_workspace *w, vf_bd_kind kind, int line,
                    const double *y);

/* Fill the derived fields of a curve point at y (eigenvalues, l1, a). */
static int fill_point(vf_bd_workspace *w, vf_bd_kind kind, const double *y,
                      bd_tracer_user *tu, vf_bd_point *pt) {
  int st = set_vu(w, y[Y_V], y[Y_U]);
  if (st) return st;
  double J[4];
  if ((st = vf_model_jac(w->model, y, J))) return st;
  memset(pt, 0, sizeof *pt);
  pt->outside = -1;
  pt->kind = kind;
  pt->special = -1;
  pt->s = y[Y_S];
  pt->theta = y[Y_TH];
  pt->alpha = vf_model_alpha_of_s(w->model, y[Y_S]);
  pt->visc = y[Y_V];
  pt->shear = y[Y_U] == w->u_lo ? w->par.shear_lo
              : y[Y_U] == w->u_hi ? w->par.shear_hi : exp(y[Y_U]);
  vf_fixed_point fp;
  vf_fp_classify(J, 1e-12, &fp);
  pt->trace = fp.trace;
  pt->det = fp.det;
  for (int i = 0; i < 2; i++) {
    pt->eig_re[i] = fp.eig_re[i];
    pt->eig_im[i] = fp.eig_im[i];
  }
  if (kind == VF_BD_FOLD) {
    double wref[2] = {tu->wprev[0], tu->wprev[1]};
    int have = tu->have_wprev;
    if ((st = fold_coefficient(w, y, wref, &have, &pt->a))) return st;
  } else if (pt->det > 0) {
    if (lyapunov(w, y, &pt->l1)) pt->l1 = 0;
  }
  return VF_SUCCESS;
}

static int store_dir(vf_bd_workspace *w, int d, vf_bd_kind kind,
                     const double *y, int tag, bd_tracer_user *tu) {
  if (w->ndir[d] >= w->par.max_curve_points / 2) return VF_ENOMEM;
  int st = fill_point(w, kind, y, tu, &w->dirbuf[d][w->ndir[d]]);
  if (st) return st;
  w->dirtag[d][w->ndir[d]] = tag;
  w->ndir[d]++;
  /* a point ending exactly on a seed line (box edge) counts as a hit */
  for (size_t i = 0; i < w->par.seed_lines; i++)
    if (fabs(y[Y_U] - w->lines[i]) <= 1e-12 * (1.0 + fabs(y[Y_U])))
      add_hit(w, kind, (int)i, y);
  return VF_SUCCESS;
}

/* If the next step would leave the box, correct onto the edge and return 1
 * (point stored).  Components checked: visc, u, s. */
static int edge_stop(vf_bd_workspace *w, cont_curve *c, int d,
                     vf_bd_kind kind, bd_tracer_user *tu, int force) {
  const double *y = cont_curve_y(c), *t = cont_curve_tangent(c);
  double h = fmin(cont_curve_step(c) * w->par.curve.grow, w->par.curve.hmax);
  double lo[BD_M] = {0.0, -INFINITY, w->par.visc_lo, w->u_lo};
  double hi[BD_M] = {w->par.s_edge_frac * w->s_max, INFINITY, w->par.visc_hi,
                     w->u_hi};
  int kbest = -1;
  double sbest = INFINITY, edge = 0;
  for (int k = 0; k < BD_M; k++) {
    if (!isfinite(lo[k])) continue;
    double e = t[k] > 0 ? hi[k] : lo[k];
    if (t[k] == 0) continue;
    double sk = (e - y[k]) / t[k]; /* arclength to the edge */
    if (sk >= 0 && sk < sbest) { sbest = sk; kbest = k; edge = e; }
  }
  if (kbest < 0 || (!force && sbest > h)) return 0;
  if (force && sbest > 10.0 * h + 1e-3) return 0;
  /* already on the edge and heading out (a seed on the box edge): the
   * point is stored, nothing to add */
  if (sbest <= 1e-12 * (1.0 + fabs(edge))) return 1;
  double ye[BD_M], anchor[BD_M] = {0, 0, 0, 0}, ek[BD_M] = {0, 0, 0, 0};
  for (int k = 0; k < BD_M; k++) ye[k] = y[k] + sbest * t[k];
  ek[kbest] = 1.0;
  int iters;
  if (cont_curve_correct(c, ye, anchor, ek, edge, &iters)) return 0;
  double dist = 0;
  for (int k = 0; k < BD_M; k++) dist += (ye[k] - y[k]) * (ye[k] - y[k]);
  if (sqrt(dist) > 2.0 * sbest + 1e-6) return 0; /* jumped elsewhere */
  if (store_dir(w, d, kind, ye, TAG_REGULAR, tu)) return 0;
  if (kbest == Y_U) /* exactly the requested end, not exp(log(.)) */
    w->dirbuf[d][w->ndir[d] - 1].shear =
        t[Y_U] > 0 ? w->par.shear_hi : w->par.shear_lo;
  /* seed lines crossed on the way to the edge: record them (dedup) */
  double eu[BD_M] = {0, 0, 0, 1.0};
  for (size_t i = 0; i < w->par.seed_lines; i++) {
    double l = w->lines[i];
    if ((y[Y_U] - l) * (ye[Y_U] - l) >= 0) continue;
    double f = (l - y[Y_U]) / (ye[Y_U] - y[Y_U]), yl[BD_M];
    for (int k = 0; k < BD_M; k++) yl[k] = y[k] + f * (ye[k] - y[k]);
    if (cont_curve_correct(c, yl, anchor, eu, l, &iters) == CONT_SUCCESS)
      add_hit(w, kind, (int)i, yl);
  }
  return 1;
}

static int event_tag(int which, vf_bd_kind kind) {
  if (which == 0) return TAG_BT;
  return kind == VF_BD_FOLD ? TAG_CUSP : TAG_GH;
}

/* Trace from the seed in direction sgn (+1: shear increasing) into dirbuf[d].
 * Records the stop reason and status in the curve summary. */
static void trace_dir(vf_bd_workspace *w, const bd_seed *sd, int d, double sgn,
                      vf_bd_curve *cv) {
  int ti = sd->kind == VF_BD_FOLD ? 0 : 1;
  cont_curve *c = w->tracer[ti];
  bd_tracer_user *tu = &w->tu[ti];
  tu->have_wprev = 0;
  tu->last_l1 = 0;
  tu->prev_det = 0;
  w->ndir[d] = 0;
  cv->stop[d] = VF_BD_STOP_FAILED;
  cv->status[d] = VF_SUCCESS;
  cv->message[d][0] = 0;
  double dir[BD_M] = {0, 0, 0, sgn};
  int st = cont_curve_set(c, sd->y, dir);
  if (st) {
    cv->status[d] = VF_EFAILED;
    snprintf(cv->message[d], sizeof cv->message[d], "start: %s (%s)",
             cont_strerror(st), cont_curve_failure(c)->what);
    return;
  }
  tu->prev_det = sd->kind == VF_BD_HOPF ? 1.0 : 0.0;
  if (d == 0 && store_dir(w, d, sd->kind, cont_curve_y(c), TAG_REGULAR, tu)) {
    cv->status[d] = VF_EFAILED;
    snprintf(cv->message[d], sizeof cv->message[d], "start point invalid");
    return;
  }
  add_hit(w, sd->kind, sd->line, cont_curve_y(c));
  for (;;) {
    if (edge_stop(w, c, d, sd->kind, tu, 0)) {
      cv->stop[d] = VF_BD_STOP_BOX;
      return;
    }
    if (cont_curve_test(c) != CONT_SUCCESS) {
      int r = cont_curve_stop_reason(c);
      cv->stop[d] = r == CONT_CURVE_CLOSED ? VF_BD_STOP_CLOSED
                    : r == CONT_CURVE_BOX   ? VF_BD_STOP_BOX
                                            : VF_BD_STOP_MAXPTS;
      return;
    }
    st = cont_curve_iterate(c);
    if (st) {
      if (edge_stop(w, c, d, sd->kind, tu, 1)) {
        cv->stop[d] = VF_BD_STOP_BOX;
        return;
      }
      cv->status[d] = VF_EFAILED;
      snprintf(cv->message[d], sizeof cv->message[d], "%s: %s",
               cont_strerror(st), cont_curve_failure(c)->what);
      return;
    }
    for (int k = 0; k < cont_curve_nevents(c); k++) {
      int which, est;
      const double *ye, *te, *tfe;
      cont_curve_event(c, k, &which, &est, &ye, &te, &tfe);
      if (est != CONT_SUCCESS) continue;
      if (which >= BD_NCD2) {
        add_hit(w, sd->kind, which - BD_NCD2, ye);
      } else if (store_dir(w, d, sd->kind, ye, event_tag(which, sd->kind), tu)) {
        cv->status[d] = VF_ENOMEM;
        snprintf(cv->message[d], sizeof cv->message[d], "point store full");
        return;
      }
    }
    if (store_dir(w, d, sd->kind, cont_curve_y(c), TAG_REGULAR, tu)) {
      cv->status[d] = VF_ENOMEM;
      cv->stop[d] = VF_BD_STOP_MAXPTS;
      snprintf(cv->message[d], sizeof cv->message[d], "point store full");
      return;
    }
  }
}

/* Newton-correct a seed onto its curve at fixed ln shear (the seed
 * methods give approximate points); 0 if that fails. */
static int polish_seed(vf_bd_workspace *w, bd_seed *sd) {
  cont_curve *c = w->tracer[sd->kind == VF_BD_FOLD ? 0 : 1];
  double eu[BD_M] = {0, 0, 0, 1.0}, y[BD_M];
  memcpy(y, sd->y, sizeof y);
  int iters;
  if (cont_curve_correct(c, y, sd->y, eu, 0.0, &iters) != CONT_SUCCESS)
    return 0;
  memcpy(sd->y, y, sizeof y);
  return 1;
}

int vf_bd_iterate(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  while (w->next_seed < w->nseeds &&
         (w->seeds[w->next_seed].traced ||
          !polish_seed(w, &w->seeds[w->next_seed]) ||
          seed_is_known(w, &w->seeds[w->next_seed])))
    w->seeds[w->next_seed++].traced = 1;
  if (w->next_seed >= w->nseeds) return VF_SUCCESS;
  bd_seed *sd = &w->seeds[w->next_seed++];
  sd->traced = 1;
  if (w->ncurves >= w->par.max_curves) {
    snprintf(w->msg, sizeof w->msg, "more than %zu curves",
             w->par.max_curves);
    return VF_ENOMEM;
  }
  vf_bd_curve *cv = &w->curves[w->ncurves];
  memset(cv, 0, sizeof *cv);
  cv->kind = sd->kind;
  trace_dir(w, sd, 0, +1.0, cv); /* forward: dirbuf[0] starts at the seed */
  if (cv->stop[0] != VF_BD_STOP_CLOSED) trace_dir(w, sd, 1, -1.0, cv);
  else { w->ndir[1] = 0; cv->stop[1] = VF_BD_STOP_CLOSED; }
  size_t need = w->ndir[0] + w->ndir[1];
  if (need == 0) return VF_SUCCESS; /* seed could not be continued */
  if (w->npts + need > w->cap_pts) {
    snprintf(w->msg, sizeof w->msg, "point store full");
    return VF_ENOMEM;
  }
  /* backward run reversed, then the forward run: one ordered curve; the
   * ends are swapped so that stop[0] is the first point's end */
  cv->first = w->npts;
  for (size_t i = w->ndir[1]; i-- > 0;) {
    w->pts[w->npts] = w->dirbuf[1][i];
    w->tags[w->npts++] = w->dirtag[1][i];
  }
  for (size_t i = 0; i < w->ndir[0]; i++) {
    w->pts[w->npts] = w->dirbuf[0][i];
    w->tags[w->npts++] = w->dirtag[0][i];
  }
  cv->npoints = need;
  int s0 = cv->stop[0], t0 = cv->status[0];
  char m0[96];
  memcpy(m0, cv->message[0], sizeof m0);
  cv->stop[0] = cv->stop[1];
  cv->status[0] = cv->status[1];
  memcpy(cv->message[0], cv->message[1], sizeof m0);
  cv->stop[1] = s0;
  cv->status[1] = t0;
  memcpy(cv->message[1], m0, sizeof m0);
  for (size_t i = 0; i < need; i++) w->pts[cv->first + i].curve = (int)w->ncurves;
  w->ncurves++;
  /* hand over at every BT point: the curve of the other kind starts there */
  for (size_t i = 0; i < need; i++) {
    if (w->tags[cv->first + i] != TAG_BT || w->nseeds >= w->cap_seeds) continue;
    const vf_bd_point *p = &w->pts[cv->first + i];
    bd_seed *ns = &w->seeds[w->nseeds++];
    ns->kind = cv->kind == VF_BD_FOLD ? VF_BD_HOPF : VF_BD_FOLD;
    ns->line = -1;
    ns->y[Y_S] = p->s;
    ns->y[Y_TH] = p->theta;
    ns->y[Y_V] = p->visc;
    ns->y[Y_U] = log(p->shear);
    ns->traced = 0;
  }
  return VF_SUCCESS;
}

/* ---- crossings ---------------------------------------------------------- */
/* Residual of the crossing system (boundary.h "Crossings") at z = (s1, th1,
 * s2, th2, visc, u). */
static int cross_F(vf_bd_workspace *w, vf_bd_kind ka, vf_bd_kind kb,
                   const double *z, double *F) {
  int st = set_vu(w, z[4], z[5]);
  if (st) return st;
  double g = exp(z[5]), f[2];
  for (int c = 0; c < 2; c++) {
    const double *x = z + 2 * c;
    if ((st = vf_model_rhs(w->model, x, f))) return st;
    F[3 * c] = f[0] / g;
    F[3 * c + 1] = f[1] / g;
    if ((st = test_value(w, c == 0 ? ka : kb, x, &F[3 * c + 2]))) return st;
  }
  return VF_SUCCESS;
}

/* Solve A x = b (n x n row-major, overwritten) by Gaussian elimination
 * with partial pivoting.  VF_ESING if a pivot vanishes. */
static int small_solve(int n, double *A, double *b) {
  for (int k = 0; k < n; k++) {
    int piv = k;
    for (int i = k + 1; i < n; i++)
      if (fabs(A[i * n + k]) > fabs(A[piv * n + k])) piv = i;
    if (!(fabs(A[piv * n + k]) > 0)) return VF_ESING;
    if (piv != k) {
      for (int j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[piv * n + j];
        A[piv * n + j] = t;
      }
      double t = b[k];
      b[k] = b[piv];
      b[piv] = t;
    }
    for (int i = k + 1; i < n; i++) {
      double m = A[i * n + k] / A[k * n + k];
      for (int j = k; j < n; j++) A[i * n + j] -= m * A[k * n + j];
      b[i] -= m * b[k];
    }
  }
  for (int k = n - 1; k >= 0; k--) {
    double s = b[k];
    for (int j = k + 1; j < n; j++) s -= A[k * n + j] * b[j];
    b[k] = s / A[k * n + k];
  }
  return VF_SUCCESS;
}

/* Newton on the crossing system with a central-difference Jacobian. */
static int cross_polish(vf_bd_workspace *w, vf_bd_kind ka, vf_bd_kind kb,
                        double *z) {
  const int n = BD_CROSS_N;
  double F[BD_CROSS_N], Fp[BD_CROSS_N], Fm[BD_CROSS_N], A[BD_CROSS_N * BD_CROSS_N];
  for (int it = 0; it < w->par.cross_maxit; it++) {
    int st = cross_F(w, ka, kb, z, F);
    if (st) return st;
    double res = 0;
    for (int i = 0; i < n; i++) res = fmax(res, fabs(F[i]));
    if (res <= w->par.cross_tol) return VF_SUCCESS;
    for (int j = 0; j < n; j++) {
      double h = 1e-7 * fmax(1.0, fabs(z[j])), zj = z[j];
      z[j] = zj + h;
      st = cross_F(w, ka, kb, z, Fp);
      z[j] = zj - h;
      if (!st) st = cross_F(w, ka, kb, z, Fm);
      z[j] = zj;
      if (st) return st;
      for (int i = 0; i < n; i++) A[i * n + j] = (Fp[i] - Fm[i]) / (2.0 * h);
    }
    for (int i = 0; i < n; i++) F[i] = -F[i];
    if ((st = small_solve(n, A, F))) return st;
    double dz = 0;
    for (int i = 0; i < n; i++) {
      z[i] += F[i];
      dz = fmax(dz, fabs(F[i]));
    }
    if (dz < 1e-14 * (1.0 + fabs(z[4]) + fabs(z[5])) && res < 1e3 * w->par.cross_tol)
      return VF_SUCCESS;
  }
  return VF_EMAXITER;
}

static const vf_bd_point *cpt(const vf_bd_workspace *w, size_t c, size_t i) {
  return &w->pts[w->curves[c].first + i];
}

static int add_special(vf_bd_workspace *w, const bd_special *s) {
  if (w->nsp >= w->par.max_special) {
    snprintf(w->msg, sizeof w->msg, "more than %zu special points",
             w->par.max_special);
    return VF_ENOMEM;
  }
  w->sps[w->nsp++] = *s;
  return VF_SUCCESS;
}

/* Intersection of segments p0p1 and q0q1 in the plane (visc, ln shear):
 * 1 and the fractions (ta, tb) in [0, 1) if they cross. */
static int seg_cross(const vf_bd_point *p0, const vf_bd_point *p1,
                     const vf_bd_point *q0, const vf_bd_point *q1, double *ta,
                     double *tb) {
  double ax = p0->visc, ay = log(p0->shear), bx = p1->visc - ax,
         by = log(p1->shear) - ay;
  double cx = q0->visc, cy = log(q0->shear), dx = q1->visc - cx,
         dy = log(q1->shear) - cy;
  double den = bx * dy - by * dx;
  if (den == 0) return 0;
  double ex = cx - ax, ey = cy - ay;
  *ta = (ex * dy - ey * dx) / den;
  *tb = (ex * by - ey * bx) / den;
  return *ta >= 0 && *ta < 1 && *tb >= 0 && *tb < 1;
}

static int find_crossings_pair(vf_bd_workspace *w, size_t a, size_t b) {
  const vf_bd_curve *ca = &w->curves[a], *cb = &w->curves[b];
  for (size_t i = 0; i + 1 < ca->npoints; i++) {
    size_t j0 = a == b ? i + 3 : 0;
    for (size_t j = j0; j + 1 < cb->npoints; j++) {
      const vf_bd_point *p0 = cpt(w, a, i), *p1 = cpt(w, a, i + 1);
      const vf_bd_point *q0 = cpt(w, b, j), *q1 = cpt(w, b, j + 1);
      double ta, tb;
      if (!seg_cross(p0, p1, q0, q1, &ta, &tb)) continue;
      double z[BD_CROSS_N] = {
          p0->s + ta * (p1->s - p0->s), p0->theta + ta * (p1->theta - p0->theta),
          q0->s + tb * (q1->s - q0->s), q0->theta + tb * (q1->theta - q0->theta),
          p0->visc + ta * (p1->visc - p0->visc),
          log(p0->shear) + ta * (log(p1->shear) - log(p0->shear))};
      /* the same fixed point on both: a tangency (BT) or a revisit, not a
       * crossing of two different fixed points */
      if (fabs(z[0] - z[2]) < 1e-3 && theta_dist(z[1], z[3]) < 1e-3) continue;
      bd_special s;
      memset(&s, 0, sizeof s);
      s.sp.status = cross_polish(w, ca->kind, cb->kind, z);
      if (fabs(z[0] - z[2]) < 1e-6 && theta_dist(z[1], z[3]) < 1e-6) continue;
      s.sp.type = VF_BD_SP_CROSS;
      s.sp.curve = (int)a;
      s.sp.curve2 = (int)b;
      s.sp.point = (int)i;
      s.sp.visc = z[4];
      s.sp.shear = exp(z[5]);
      s.sp.alpha = vf_model_alpha_of_s(w->model, z[0]);
      s.sp.theta = z[1];
      s.sp.alpha2 = vf_model_alpha_of_s(w->model, z[2]);
      s.sp.theta2 = z[3];
      s.pos = (double)i + ta;
      s.pos2 = (double)j + tb;
      int st = add_special(w, &s);
      if (st) return st;
    }
  }
  return VF_SUCCESS;
}

/* ---- classification ---------------------------------------------------- */
int vf_bd_classify_point(vf_bd_workspace *w, vf_bd_kind kind, double visc,
                         double shear, double s, double theta,
                         vf_bd_point *pt) {
  if (!w || !pt || !(shear > 0)) return VF_EINVAL;
  size_t n;
  int st = find_all(w, visc, log(shear), w->fp2, &n);
  if (st) return st;
  int others = 0;
  for (size_t k = 0; k < n; k++) {
    const vf_fixed_point *f = &w->fp2[k];
    if (hypot(f->s - s, theta_dist(f->theta, theta)) <= w->par.own_tol)
      continue;
    if (f->stable) others++;
  }
  double J[4], x[2] = {s, theta};
  if ((st = vf_model_jac(w->model, x, J))) return st;
  /* the bifurcating point is stable on one side: a stable node meets a
   * saddle (fold with tr J < 0), or a focus changes stability (det > 0) */
  int stable_side = kind == VF_BD_FOLD ? (J[0] + J[3] < 0) : (det2(J) > 0);
  pt->n_other_stable = others;
  pt->boundary = stable_side && others == 0;
  pt->bistable_edge = stable_side && others >= 1;
  return VF_SUCCESS;
}

static int point_label(const vf_bd_workspace *w, const vf_bd_point *p) {
  if (p->kind == VF_BD_FOLD) {
    if (!p->boundary) return VF_BD_LABEL_SN_INNER;
    return p->theta >= -w->par.theta0_tol ? VF_BD_LABEL_SN_THETA0
                                          : VF_BD_LABEL_SN_THETANEG;
  }
  if (!(p->det > 0)) return VF_BD_LABEL_NEUTRAL;
  if (!p->boundary) return VF_BD_LABEL_HOPF_INNER;
  return p->l1 < 0 ? VF_BD_LABEL_HOPF_SUPER : VF_BD_LABEL_HOPF_SUB;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Split curve c at its special points and classify every segment at one
 * interior point (boundary.h "Classification"). */
static int classify_curve(vf_bd_workspace *w, size_t c) {
  const vf_bd_curve *cv = &w->curves[c];
  double cuts[514];
  size_t nc = 0;
  cuts[nc++] = -0.5;
  for (size_t k = 0; k < w->nsp && nc < 512; k++) {
    const bd_special *s = &w->sps[k];
    if (s->sp.type == VF_BD_SP_END) continue;
    if (s->sp.curve == (int)c) cuts[nc++] = s->pos;
    if (s->sp.curve2 == (int)c && nc < 512) cuts[nc++] = s->pos2;
  }
  cuts[nc++] = (double)cv->npoints - 0.5;
  qsort(cuts, nc, sizeof(double), cmp_double);
  for (size_t q = 0; q + 1 < nc; q++) {
    double pa = cuts[q], pb = cuts[q + 1], mid = 0.5 * (pa + pb);
    if (pb - pa < 1e-12) continue;
    /* representative: a stored point strictly inside, nearest the middle,
     * else the chord midpoint */
    double s, th, v, g;
    long i0 = (long)floor(mid), i1 = i0 + 1;
    long ir = (long)floor(mid + 0.5);
    if ((double)ir > pa && (double)ir < pb && ir >= 0 &&
        ir < (long)cv->npoints) {
      const vf_bd_point *p = cpt(w, c, (size_t)ir);
      s = p->s; th = p->theta; v = p->visc; g = p->shear;
    } else {
      if (i0 < 0) i0 = 0;
      if (i1 >= (long)cv->npoints) i1 = (long)cv->npoints - 1;
      const vf_bd_point *p0 = cpt(w, c, (size_t)i0), *p1 = cpt(w, c, (size_t)i1);
      double f = mid - (double)i0;
      s = p0->s + f * (p1->s - p0->s);
      th = p0->theta + f * (p1->theta - p0->theta);
      v = p0->visc + f * (p1->visc - p0->visc);
      g = exp(log(p0->shear) + f * (log(p1->shear) - log(p0->shear)));
    }
    vf_bd_point rep;
    int st = vf_bd_classify_point(w, cv->kind, v, g, s, th, &rep);
    if (st) {
      snprintf(w->msg, sizeof w->msg,
               "classification of curve %zu at visc %g, shear %g: %s", c, v,
               g, vf_strerror(st));
      return st;
    }
    for (size_t i = 0; i < cv->npoints; i++) {
      if (!((double)i > pa && (double)i <= pb)) continue;
      vf_bd_point *p = &w->pts[cv->first + i];
      p->n_other_stable = rep.n_other_stable;
      p->boundary = rep.boundary;
      p->bistable_edge = rep.bistable_edge;
      if (p->kind == VF_BD_HOPF && !(p->det > 0))
        p->boundary = p->bistable_edge = 0; /* neutral saddle */
      if (p->kind == VF_BD_FOLD && !(p->trace < 0))
        p->boundary = p->bistable_edge = 0; /* unstable node */
      p->label = point_label(w, p);
    }
  }
  return VF_SUCCESS;
}

/* boundary flag just before / after position pos on curve c */
static int flag_changes(const vf_bd_workspace *w, int c, double pos) {
  if (c < 0) return 0;
  const vf_bd_curve *cv = &w->curves[c];
  long ib = (long)floor(pos + 1e-9), ia = ib + 1;
  if (ib < 0 || ia >= (long)cv->npoints) return 0;
  return cpt(w, (size_t)c, (size_t)ib)->boundary !=
         cpt(w, (size_t)c, (size_t)ia)->boundary;
}

static int codim2_specials(vf_bd_workspace *w) {
  for (size_t c = 0; c < w->ncurves; c++) {
    const vf_bd_curve *cv = &w->curves[c];
    for (size_t i = 0; i < cv->npoints; i++) {
      int tag = w->tags[cv->first + i];
      if (tag == TAG_REGULAR) continue;
      const vf_bd_point *p = cpt(w, c, i);
      bd_special s;
      memset(&s, 0, sizeof s);
      s.sp.type = tag == TAG_BT ? VF_BD_SP_BT
                  : tag == TAG_CUSP ? VF_BD_SP_CUSP : VF_BD_SP_GH;
      s.sp.curve = (int)c;
      s.sp.curve2 = -1;
      s.sp.point = (int)i;
      s.sp.visc = p->visc;
      s.sp.shear = p->shear;
      s.sp.alpha = s.sp.alpha2 = p->alpha;
      s.sp.theta = s.sp.theta2 = p->theta;
      s.pos = s.pos2 = (double)i;
      /* a BT point is met on a fold and on a Hopf curve: list it once */
      int merged = 0;
      for (size_t k = 0; k < w->nsp && tag == TAG_BT; k++) {
        bd_special *o = &w->sps[k];
        if (o->sp.type != VF_BD_SP_BT || o->sp.curve2 >= 0 ||
            w->curves[o->sp.curve].kind == cv->kind)
          continue;
        if (fabs(o->sp.visc - p->visc) < 1e-6 * fmax(1.0, fabs(p->visc)) &&
            fabs(log(o->sp.shear / p->shear)) < 1e-6) {
          o->sp.curve2 = (int)c;
          o->pos2 = (double)i;
          merged = 1;
          break;
        }
      }
      if (!merged) {
        int st = add_special(w, &s);
        if (st) return st;
      }
    }
  }
  return VF_SUCCESS;
}

static int end_specials(vf_bd_workspace *w) {
  for (size_t c = 0; c < w->ncurves; c++) {
    const vf_bd_curve *cv = &w->curves[c];
    for (int e = 0; e < 2; e++) {
      size_t i = e == 0 ? 0 : cv->npoints - 1;
      const vf_bd_point *p = cpt(w, c, i);
      bd_special s;
      memset(&s, 0, sizeof s);
      s.sp.type = VF_BD_SP_END;
      s.sp.curve = (int)c;
      s.sp.curve2 = -1;
      s.sp.point = (int)i;
      s.sp.status = cv->status[e];
      s.sp.visc = p->visc;
      s.sp.shear = p->shear;
      s.sp.alpha = s.sp.alpha2 = p->alpha;
      s.sp.theta = s.sp.theta2 = p->theta;
      s.pos = s.pos2 = (double)i;
      int st = add_special(w, &s);
      if (st) return st;
    }
  }
  return VF_SUCCESS;
}

/* ---- the attractor just outside a fold of the boundary ----------------- */
/* Tumbling (1), swinging (2) or anything else (0). */
static int ts_class(int kind) {
  if (kind == VF_ATTR_TUMBLING) return 1;
  if (kind == VF_ATTR_SWINGING_RESET || kind == VF_ATTR_SWINGING_SMOOTH) return 2;
  return 0;
}

/* Integrate from the fold point (the ghost of the vanished pair) at the
 * viscosity just outside: the side where the finder sees fewer fixed
 * points.  Returns the attractor kind (VF_ATTR_UNDECIDED on failure). */
static int outside_kind(vf_bd_workspace *w, double v, double g, double s,
                        double th) {
  double dv = w->par.outside_dvisc * fmax(1.0, fabs(v));
  size_t np, nm;
  if (find_all(w, v + dv, log(g), w->fp2, &np) ||
      find_all(w, fmax(v - dv, 0.0), log(g), w->fp2, &nm) || np == nm)
    return VF_ATTR_UNDECIDED;
  double vout = np < nm ? v + dv : fmax(v - dv, 0.0);
  if (set_vu(w, vout, log(g))) return VF_ATTR_UNDECIDED;
  vf_attractor a;
  if (vf_classify(w->cw, vf_model_alpha_of_s(w->model, s), th, &a) != VF_SUCCESS)
    return VF_ATTR_UNDECIDED;
  return a.kind;
}

static int point_outside(vf_bd_workspace *w, size_t c, size_t i) {
  vf_bd_point *p = &w->pts[w->curves[c].first + i];
  if (p->outside < 0) p->outside = outside_kind(w, p->visc, p->shear, p->s, p->theta);
  return p->outside;
}

/* Between neighbouring points i, i+1 whose outside classes differ: bisect
 * along the chord (points corrected onto the fold curve) to ts_tol in
 * ln shear and record a TS point. */
static int locate_ts(vf_bd_workspace *w, size_t c, size_t i) {
  const vf_bd_point *p0 = cpt(w, c, i), *p1 = cpt(w, c, i + 1);
  double y0[BD_M] = {p0->s, p0->theta, p0->visc, log(p0->shear)};
  double y1[BD_M] = {p1->s, p1->theta, p1->visc, log(p1->shear)};
  double d[BD_M], len = 0;
  for (int k = 0; k < BD_M; k++) { d[k] = y1[k] - y0[k]; len += d[k] * d[k]; }
  len = sqrt(len);
  if (!(len > 0)) return VF_SUCCESS;
  for (int k = 0; k < BD_M; k++) d[k] /= len;
  int c0 = ts_class(p0->outside);
  double flo = 0, fhi = 1, y[BD_M];
  memcpy(y, y0, sizeof y);
  while (fabs(y1[Y_U] - y0[Y_U]) * (fhi - flo) > w->par.ts_tol) {
    double fm = 0.5 * (flo + fhi), ym[BD_M];
    int iters;
    for (int k = 0; k < BD_M; k++) ym[k] = y0[k] + fm * (y1[k] - y0[k]);
    if (cont_curve_correct(w->tracer[0], ym, y0, d, fm * len, &iters)) break;
    int cm = ts_class(outside_kind(w, ym[Y_V], exp(ym[Y_U]), ym[Y_S], ym[Y_TH]));
    if (cm == 0) break; /* undecided: keep the bracket found so far */
    if (cm == c0) flo = fm;
    else fhi = fm;
    memcpy(y, ym, sizeof y);
  }
  double f = 0.5 * (flo + fhi);
  bd_special sp;
  memset(&sp, 0, sizeof sp);
  sp.sp.type = VF_BD_SP_TS;
  sp.sp.curve = (int)c;
  sp.sp.curve2 = -1;
  sp.sp.point = (int)i;
  sp.sp.visc = p0->visc + f * (p1->visc - p0->visc);
  sp.sp.shear = exp(log(p0->shear) + f * (log(p1->shear) - log(p0->shear)));
  sp.sp.alpha = sp.sp.alpha2 = p0->alpha + f * (p1->alpha - p0->alpha);
  sp.sp.theta = sp.sp.theta2 = p0->theta + f * (p1->theta - p0->theta);
  sp.pos = sp.pos2 = (double)i + f;
  return add_special(w, &sp);
}

/* Outside classes on [ia, ib] (boundary fold points), by integration at
 * the ends and bisection in the index where they differ. */
static int outside_range(vf_bd_workspace *w, size_t c, size_t ia, size_t ib) {
  int ka = ts_class(point_outside(w, c, ia)), kb = ts_class(point_outside(w, c, ib));
  if (ib <= ia) return VF_SUCCESS;
  if (ka == kb && ka != 0) { /* same class at both ends: fill in */
    for (size_t i = ia + 1; i < ib; i++)
      w->pts[w->curves[c].first + i].outside = w->pts[w->curves[c].first + ia].outside;
    return VF_SUCCESS;
  }
  if (ib == ia + 1) return (ka && kb) ? locate_ts(w, c, ia) : VF_SUCCESS;
  size_t im = (ia + ib) / 2;
  int st = outside_range(w, c, ia, im);
  if (st) return st;
  return outside_range(w, c, im, ib);
}

static int classify_outside_curve(vf_bd_workspace *w, size_t c) {
  const vf_bd_curve *cv = &w->curves[c];
  if (cv->kind != VF_BD_FOLD) return VF_SUCCESS;
  size_t i = 0, n = cv->npoints, stride = w->par.outside_stride;
  while (i < n) {
    if (!cpt(w, c, i)->boundary) { i++; continue; }
    size_t j = i;
    while (j + 1 < n && cpt(w, c, j + 1)->boundary) j++;
    /* run [i, j] of boundary points: samples every stride, bisection
     * between samples of different class */
    for (size_t a = i; a < j; a += stride) {
      size_t b = a + stride < j ? a + stride : j;
      int st = outside_range(w, c, a, b);
      if (st) return st;
    }
    if (i == j) point_outside(w, c, i);
    i = j + 1;
  }
  return VF_SUCCESS;
}

int vf_bd_finish(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  int st;
  w->nsp = 0;
  if ((st = codim2_specials(w))) return st;
  for (size_t a = 0; a < w->ncurves; a++)
    for (size_t b = a; b < w->ncurves; b++)
      if ((st = find_crossings_pair(w, a, b))) return st;
  for (size_t c = 0; c < w->ncurves; c++)
    if ((st = classify_curve(w, c))) return st;
  for (size_t k = 0; k < w->nsp; k++) {
    bd_special *s = &w->sps[k];
    s->sp.boundary_switch = flag_changes(w, s->sp.curve, s->pos) ||
                            flag_changes(w, s->sp.curve2, s->pos2);
  }
  if (w->par.classify_outside)
    for (size_t c = 0; c < w->ncurves; c++)
      if ((st = classify_outside_curve(w, c))) return st;
  if ((st = end_specials(w))) return st;
  return VF_SUCCESS;
}

int vf_bd_run(vf_bd_workspace *w) {
  int st = vf_bd_set(w);
  if (st) return st;
  while (vf_bd_test(w) == VF_SUCCESS)
    if ((st = vf_bd_iterate(w))) return st;
  return vf_bd_finish(w);
}

/* ---- accessors ----------------------------------------------------------- */
size_t vf_bd_nseeds(const vf_bd_workspace *w) { return w ? w->nseeds : 0; }
size_t vf_bd_ncurves(const vf_bd_workspace *w) { return w ? w->ncurves : 0; }
const vf_bd_curve *vf_bd_get_curve(const vf_bd_workspace *w, size_t c) {
  return w && c < w->ncurves ? &w->curves[c] : NULL;
}
const vf_bd_point *vf_bd_get_point(const vf_bd_workspace *w, size_t c,
                                   size_t i) {
  if (!w || c >= w->ncurves || i >= w->curves[c].npoints) return NULL;
  return cpt(w, c, i);
}
size_t vf_bd_nspecial(const vf_bd_workspace *w) { return w ? w->nsp : 0; }
const vf_bd_special *vf_bd_get_special(const vf_bd_workspace *w, size_t k) {
  return w && k < w->nsp ? &w->sps[k].sp : NULL;
}
const char *vf_bd_message(const vf_bd_workspace *w) { return w ? w->msg : ""; }
const vf_bd_params *vf_bd_get_params(const vf_bd_workspace *w) {
  return w ? &w->par : NULL;
}
