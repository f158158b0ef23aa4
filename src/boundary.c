/* boundary.c -- fold and Hopf curves bounding the tank-treading region, by
 * two-parameter continuation (see vesflow/boundary.h): parameters, the
 * defining systems and their test functions, tracing, the driver.  Seeds
 * are in boundary_seed.c, crossings and classification in
 * boundary_classify.c. */
#include "vesflow/boundary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "cont/cont_status.h"
#include "vesflow/status.h"

/* ---------------------------------------------------------------------- */
const char *vf_bd_label_name(int label) {
  switch (label) {
  case VF_BD_LABEL_SN_THETA0:
    return "sn-theta0";
  case VF_BD_LABEL_SN_THETANEG:
    return "sn-theta-neg";
  case VF_BD_LABEL_SN_INNER:
    return "sn-inner";
  case VF_BD_LABEL_HOPF_SUPER:
    return "hopf-super";
  case VF_BD_LABEL_HOPF_SUB:
    return "hopf-sub";
  case VF_BD_LABEL_HOPF_INNER:
    return "hopf-inner";
  case VF_BD_LABEL_NEUTRAL:
    return "neutral-saddle";
  default:
    return "?";
  }
}

const char *vf_bd_sp_name(int type) {
  switch (type) {
  case VF_BD_SP_BT:
    return "BT";
  case VF_BD_SP_CUSP:
    return "CP";
  case VF_BD_SP_GH:
    return "GH";
  case VF_BD_SP_CROSS:
    return "X";
  case VF_BD_SP_END:
    return "END";
  case VF_BD_SP_TS:
    return "TS";
  default:
    return "?";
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
  p->cross_fd_step = 1e-7;
  p->same_point_tol = 1e-3;
  p->dedup_tol = 1e-5;
  p->hyperbolic_tol = 1e-12;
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
  if (p->seed_method != VF_BD_SEED_MANIFOLD &&
      p->seed_method != VF_BD_SEED_FINDER)
    return bad_param(msg, len, "seed_method must be manifold or finder");
  if (!(p->manifold_dtheta > 0) || !(p->manifold_dvisc > 0) ||
      p->manifold_max_samples < p->seed_samples + 2)
    return bad_param(msg, len,
                     "manifold_dtheta, manifold_dvisc must be > 0 "
                     "and manifold_max_samples > seed_samples + 1");
  if (!(p->bisect_tol > 0) || !(p->own_tol > 0) || !(p->theta0_tol >= 0) ||
      !(p->jac_step > 0) || !(p->cross_tol > 0) || p->cross_maxit < 1 ||
      !(p->cross_fd_step > 0) || !(p->same_point_tol > 0) ||
      !(p->dedup_tol > 0) || !(p->hyperbolic_tol > 0))
    return bad_param(msg, len, "tolerances must be positive");
  if (!(p->outside_dvisc > 0) || p->outside_dvisc > 0.5 ||
      p->outside_stride < 1 || !(p->ts_tol > 0))
    return bad_param(msg, len,
                     "outside_dvisc must lie in (0, 0.5], "
                     "outside_stride >= 1, ts_tol > 0");
  if (!(p->s_edge_frac > 0.5 && p->s_edge_frac < 1.0))
    return bad_param(msg, len, "s_edge_frac must lie in (0.5, 1)");
  if (p->max_curves < 1 || p->max_curve_points < 8 || p->max_special < 4)
    return bad_param(msg, len, "capacities too small");
  if (p->curve.max_points < 2 ||
      (size_t)p->curve.max_points * 2 > p->max_curve_points + 2)
    return bad_param(msg, len,
                     "curve.max_points must be >= 2 and at most "
                     "max_curve_points/2");
  return VF_SUCCESS;
}

/* ---- the model at a point y = (s, theta, visc, u) ------------------------ */
int vf_bdi_set_vu(vf_bd_workspace *w, double v, double u) {
  if (!isfinite(v) || !isfinite(u)) return VF_EDOM;
  int st = vf_model_set_param(w->model, w->vid, v);
  if (st) return st;
  return vf_model_set_param(w->model, VF_PAR_SHEAR, exp(u));
}

/* The test function of a curve kind at the model's parameters, scaled to be
 * shear-free (boundary.h "Defining systems"). */
int vf_bdi_test_value(vf_bd_workspace *w, vf_bd_kind kind, const double x[2],
                      double *T) {
  double J[4];
  int st = vf_model_jac(w->model, x, J);
  if (st) return st;
  double g = vf_model_params(w->model)->shear;
  *T = kind == VF_BD_FOLD ? vf_bdi_det2(J) / (g * g) : (J[0] + J[3]) / g;
  return isfinite(*T) ? VF_SUCCESS : VF_EDOM;
}

static int test_at(vf_bd_workspace *w, vf_bd_kind kind, const double *y,
                   double *T) {
  int st = vf_bdi_set_vu(w, y[Y_V], y[Y_U]);
  if (st) return st;
  return vf_bdi_test_value(w, kind, y, T);
}

/* SUNDIALS-style mapping for the tracer: domain problems are recoverable. */
static int cb_code(int st) {
  if (st == VF_SUCCESS) return 0;
  return (st == VF_EDOM || st == VF_EINVAL) ? 1 : -1;
}

static int bd_H(const double *y, double *h, void *user) {
  bd_tracer_user *tu = user;
  vf_bd_workspace *w = tu->w;
  int st = vf_bdi_set_vu(w, y[Y_V], y[Y_U]);
  if (st) return cb_code(st);
  double f[2];
  if ((st = vf_model_rhs(w->model, y, f))) return cb_code(st);
  double g = exp(y[Y_U]);
  h[0] = f[0] / g;
  h[1] = f[1] / g;
  return cb_code(vf_bdi_test_value(w, tu->kind, y, &h[2]));
}

/* DH = [f_x/g, f_v/g, d(f/g)/du ; grad T], 3 x 4 column-major.  The f rows
 * are analytic (vf_model_jac, vf_model_dparam); the T row is by central
 * differences of the analytic Jacobian. */
static int bd_DH(const double *y, double *DH, void *user) {
  bd_tracer_user *tu = user;
  vf_bd_workspace *w = tu->w;
  int st = vf_bdi_set_vu(w, y[Y_V], y[Y_U]);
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
  if (r0 >= r1) {
    v[0] = -J[1];
    v[1] = J[0];
  } else {
    v[0] = -J[3];
    v[1] = J[2];
  }
  double c0 = hypot(J[0], J[2]), c1 = hypot(J[1], J[3]);
  if (c0 >= c1) {
    wv[0] = -J[2];
    wv[1] = J[0];
  } else {
    wv[0] = -J[3];
    wv[1] = J[1];
  }
  double nv = hypot(v[0], v[1]), nw = hypot(wv[0], wv[1]);
  if (nv > 0) {
    v[0] /= nv;
    v[1] /= nv;
  }
  if (nw > 0) {
    wv[0] /= nw;
    wv[1] /= nw;
  }
}

/* Fold normal-form coefficient a = w^T B(v,v) / (|w||v|^2) (Kuznetsov
 * sec. 10.2.1 with unit vectors), B(v,v) = d/de [J(x + e v)] v by central
 * differences; the sign of w follows *wref (orientation along a curve). */
static int fold_coefficient(vf_bd_workspace *w, const double x[2], double *wref,
                            int *have_ref, double *a) {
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
             (Jp[2 * i + 1] - Jm[2 * i + 1]) * v[1]) /
            (2.0 * h);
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
  int st = vf_bdi_set_vu(w, y[Y_V], y[Y_U]);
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
    double det = vf_bdi_det2(J);
    tf[0] = det / (g * g);
    if (det > 0) {
      double l1;
      if (lyapunov(w, y, &l1) == VF_SUCCESS)
        tf[1] = l1;
      else {
        tf[1] = tu->last_l1;
        want[1] = 0;
      }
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

vf_bd_workspace *vf_bd_alloc(const vf_shape_table *table, const vf_params *base,
                             vf_bd_plane plane, const vf_bd_params *p,
                             int *status, char *msg, size_t msglen) {
  int dummy;
  if (!status) status = &dummy;
  *status = VF_EINVAL;
  vf_bd_params par;
  if (p)
    par = *p;
  else
    vf_bd_params_default(&par);
  if (!table || !base) {
    bad_param(msg, msglen, "boundary: NULL table or parameters");
    return NULL;
  }
  if (plane != VF_BD_PLANE_ETA_IN && plane != VF_BD_PLANE_ETA_MB) {
    bad_param(msg, msglen, "boundary: unknown plane");
    return NULL;
  }
  if (vf_params_check(base, msg, msglen) ||
      vf_bd_params_check(&par, msg, msglen))
    return NULL;
  vf_bd_workspace *w = calloc(1, sizeof *w);
  if (!w) {
    *status = VF_ENOMEM;
    return NULL;
  }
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

int vf_bd_set(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  w->nseeds = w->next_seed = w->nhits = w->ncurves = w->npts = w->nsp = 0;
  w->nseed_failed = 0;
  w->msg[0] = 0;
  for (size_t i = 0; i < w->par.seed_lines; i++) {
    int st = w->par.seed_method == VF_BD_SEED_FINDER
                 ? vf_bdi_scan_finder(w, (int)i)
                 : vf_bdi_scan_manifold(w, (int)i);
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
    double tol = w->par.dedup_tol;
    if (fabs(h->y[Y_V] - sd->y[Y_V]) <= tol * fmax(1.0, fabs(sd->y[Y_V])) &&
        fabs(h->y[Y_S] - sd->y[Y_S]) <= tol &&
        vf_bdi_theta_dist(h->y[Y_TH], sd->y[Y_TH]) <= tol)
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
  int st = vf_bdi_set_vu(w, y[Y_V], y[Y_U]);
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
  pt->shear = y[Y_U] == w->u_lo   ? w->par.shear_lo
              : y[Y_U] == w->u_hi ? w->par.shear_hi
                                  : exp(y[Y_U]);
  vf_fixed_point fp;
  vf_fp_classify(J, w->par.hyperbolic_tol, &fp);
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
  } else if (pt->det > w->par.hyperbolic_tol * (J[0] * J[0] + J[1] * J[1] +
                                                J[2] * J[2] + J[3] * J[3])) {
    /* l1 ~ 1/omega diverges at BT (det = omega^2 -> 0): only computed
     * where omega is resolved; at the BT point itself it is left at 0 */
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
static int edge_stop(vf_bd_workspace *w, cont_curve *c, int d, vf_bd_kind kind,
                     bd_tracer_user *tu, int force) {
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
    if (sk >= 0 && sk < sbest) {
      sbest = sk;
      kbest = k;
      edge = e;
    }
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
                    : r == CONT_CURVE_BOX  ? VF_BD_STOP_BOX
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
      } else if (store_dir(w, d, sd->kind, ye, event_tag(which, sd->kind),
                           tu)) {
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
  while (w->next_seed < w->nseeds) {
    bd_seed *cand = &w->seeds[w->next_seed];
    if (!cand->traced && !polish_seed(w, cand)) {
      w->nseed_failed++; /* counted, reported by the caller */
      cand->traced = 1;
    }
    if (!cand->traced && !seed_is_known(w, cand)) break;
    cand->traced = 1;
    w->next_seed++;
  }
  if (w->next_seed >= w->nseeds) return VF_SUCCESS;
  bd_seed *sd = &w->seeds[w->next_seed++];
  sd->traced = 1;
  if (w->ncurves >= w->par.max_curves) {
    snprintf(w->msg, sizeof w->msg, "more than %zu curves", w->par.max_curves);
    return VF_ENOMEM;
  }
  vf_bd_curve *cv = &w->curves[w->ncurves];
  memset(cv, 0, sizeof *cv);
  cv->kind = sd->kind;
  trace_dir(w, sd, 0, +1.0, cv); /* forward: dirbuf[0] starts at the seed */
  if (cv->stop[0] != VF_BD_STOP_CLOSED)
    trace_dir(w, sd, 1, -1.0, cv);
  else {
    w->ndir[1] = 0;
    cv->stop[1] = VF_BD_STOP_CLOSED;
  }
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
  for (size_t i = 0; i < need; i++)
    w->pts[cv->first + i].curve = (int)w->ncurves;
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

int vf_bd_run(vf_bd_workspace *w) {
  int st = vf_bd_set(w);
  if (st) return st;
  while (vf_bd_test(w) == VF_SUCCESS)
    if ((st = vf_bd_iterate(w))) return st;
  return vf_bd_finish(w);
}

/* ---- accessors ----------------------------------------------------------- */
size_t vf_bd_nseeds(const vf_bd_workspace *w) { return w ? w->nseeds : 0; }
size_t vf_bd_nseed_failures(const vf_bd_workspace *w) {
  return w ? w->nseed_failed : 0;
}
size_t vf_bd_ncurves(const vf_bd_workspace *w) { return w ? w->ncurves : 0; }
const vf_bd_curve *vf_bd_get_curve(const vf_bd_workspace *w, size_t c) {
  return w && c < w->ncurves ? &w->curves[c] : NULL;
}
const vf_bd_point *vf_bd_get_point(const vf_bd_workspace *w, size_t c,
                                   size_t i) {
  if (!w || c >= w->ncurves || i >= w->curves[c].npoints) return NULL;
  return vf_bdi_cpt(w, c, i);
}
size_t vf_bd_nspecial(const vf_bd_workspace *w) { return w ? w->nsp : 0; }
const vf_bd_special *vf_bd_get_special(const vf_bd_workspace *w, size_t k) {
  return w && k < w->nsp ? &w->sps[k].sp : NULL;
}
const char *vf_bd_message(const vf_bd_workspace *w) { return w ? w->msg : ""; }
const vf_bd_params *vf_bd_get_params(const vf_bd_workspace *w) {
  return w ? &w->par : NULL;
}
