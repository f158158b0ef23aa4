/* boundary.c -- fold and Hopf curves bounding the tank-treading region (see
 * vesflow/boundary.h): parameters, tracing on the engine's two-parameter
 * curves (cont/cont_codim2.h) with the seed-line location on
 * top, the driver.  The engine problem is in boundary_problem.c, seeds in
 * boundary_seed.c, crossings and classification in boundary_classify.c. */
#include "vesflow/boundary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "cont/cont_codim2.h"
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

/* The curve's test function scaled to be shear-free (det J / shear^2 or
 * tr J / shear): used by the crossing system of boundary_classify.c. */
int vf_bdi_test_value(vf_bd_workspace *w, vf_bd_kind kind, const double x[2],
                      double *T) {
  double J[4];
  int st = vf_model_jac(w->model, x, J);
  if (st) return st;
  double g = vf_model_params(w->model)->shear;
  *T = kind == VF_BD_FOLD ? vf_bdi_det2(J) / (g * g) : (J[0] + J[3]) / g;
  return isfinite(*T) ? VF_SUCCESS : VF_EDOM;
}

/* ---- engine coordinates ---------------------------------------------------
 * The engine's curve lives in (s, theta, p[ip1] = ln shear, p[ip2] = visc);
 * ours in y = (s, theta, visc, u).  ip1 = shear, so the engine's direction
 * +1 is "shear increasing" (the seed lines are lines of constant shear). */
static void engine_start(const vf_bd_workspace *w, const double *y, double *x,
                         double *p) {
  x[0] = y[Y_S];
  x[1] = y[Y_TH];
  vf_problem_param_vector(w->prob, p);
  p[VF_PAR_SHEAR] = y[Y_U];
  p[w->vid] = y[Y_V];
}

static void record_y(const cont_curve2_record *r, double *y) {
  y[Y_S] = r->x[0];
  y[Y_TH] = r->x[1];
  y[Y_U] = r->p1;
  y[Y_V] = r->p2;
}

static cont_curve2 *engine_curve(vf_bd_workspace *w, vf_bd_kind kind) {
  return w->c2[kind == VF_BD_FOLD ? 0 : 1];
}

/* Engine index of the boundary coordinate k (engine y = (s, theta, ln shear,
 * visc), ours (s, theta, visc, u)). */
static int engine_index(int k) {
  return k == Y_U ? 2 : k == Y_V ? 3 : k;
}

/* Newton-correct y onto the curve of `kind` with the engine's corrector
 * (cont_curve2_correct): fix_k = -1 in the hyperplane through y normal to
 * the tangent, else with y[fix_k] = target.  *r is the engine's record of
 * the corrected point.  The engine's stored curve is left alone. */
static int correct_point(vf_bd_workspace *w, vf_bd_kind kind, double *y,
                         int fix_k, double target, cont_curve2_record *r) {
  cont_curve2 *W = engine_curve(w, kind);
  double x[2], p[VF_PROBLEM_NP], ye[BD_M];
  engine_start(w, y, x, p);
  ye[0] = x[0];
  ye[1] = x[1];
  ye[2] = p[VF_PAR_SHEAR];
  ye[3] = p[w->vid];
  int ke = fix_k < 0 ? -1 : engine_index(fix_k);
  if (cont_curve2_set_fixed(W, p) ||
      cont_curve2_correct(W, ye, ke, target, r, NULL))
    return VF_EFAILED;
  record_y(r, y);
  return VF_SUCCESS;
}

int vf_bdi_correct(vf_bd_workspace *w, vf_bd_kind kind, double *y,
                   cont_curve2_record *r) {
  return correct_point(w, kind, y, -1, 0.0, r);
}

/* The point of the curve through ya and yb (neighbours on the curve) with
 * y[k] = target: corrected by the engine with y[k] held at target, from the
 * point of the chord there.  ya[k] - target and yb[k] - target must differ
 * in sign (or one be zero). */
static int locate_on_curve(vf_bd_workspace *w, vf_bd_kind kind,
                           const double *ya, const double *yb, int k,
                           double target, double *y, cont_curve2_record *r) {
  double ra = ya[k] - target, rb = yb[k] - target;
  if (!(fabs(rb - ra) > 0)) return VF_EFAILED;
  double f = ra / (ra - rb);
  for (int j = 0; j < BD_M; j++) y[j] = ya[j] + f * (yb[j] - ya[j]);
  if (correct_point(w, kind, y, k, target, r)) return VF_EFAILED;
  y[k] = target;
  return VF_SUCCESS;
}

/* ---- allocation -------------------------------------------------------- */
static cont_curve2 *make_curve(vf_bd_workspace *w, int kind) {
  cont_curve2_params cp;
  cont_curve2_params_default(&cp);
  cp.curve = w->par.curve;
  cp.jp_step = w->par.jac_step;
  cp.stop_at_bt = 0; /* Hopf curves go on into the neutral saddles */
  cp.max_special = (int)w->par.max_special;
  cp.curve.box_on_edge = 1; /* a run ends ON the box edge (visc >= 0 there) */
  cont_curve2 *W =
      cont_curve2_alloc(&w->wrapped, kind, VF_PAR_SHEAR, (int)w->vid, &cp);
  if (!W) return NULL;
  /* the box (boundary.h): s in [0, s_edge s_max], ln shear, visc */
  cont_curve2_set_box(W, Y_S, 0.0, w->par.s_edge_frac * w->s_max);
  cont_curve2_set_box(W, 2, w->u_lo, w->u_hi);
  cont_curve2_set_box(W, 3, w->par.visc_lo, w->par.visc_hi);
  return W;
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
  if (w->prob && vf_problem_set_log(w->prob, VF_PAR_SHEAR, 1)) {
    vf_problem_free(w->prob);
    w->prob = NULL;
  }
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
  if (w->model && w->fpw && w->prob && w->lines && w->seeds && w->hits &&
      w->curves && w->pts && w->tags && w->dirbuf[0] && w->dirbuf[1] &&
      w->dirtag[0] && w->dirtag[1] && w->sps && w->ms &&
      (w->cw || !par.classify_outside)) {
    vf_bdi_wrap_problem(w, &w->wrapped);
    w->c2[0] = make_curve(w, CONT_CURVE2_FOLD);
    w->c2[1] = make_curve(w, CONT_CURVE2_HOPF);
  }
  if (!w->c2[0] || !w->c2[1]) {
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
    cont_curve2_free(w->c2[d]);
    free(w->dirbuf[d]);
    free(w->dirtag[d]);
  }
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
    if (!w->seeds[i].traced) return VF_CONTINUE;
  return VF_SUCCESS;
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

/* Fill a curve point from the engine's record r (eigenvalues from the
 * model's analytic J; l1 and the fold coefficient from the engine, which
 * works on f / shear, so a is that of the shear-free field). */
static int fill_point(vf_bd_workspace *w, vf_bd_kind kind,
                      const cont_curve2_record *r, vf_bd_point *pt) {
  double y[BD_M], J[4];
  record_y(r, y);
  int st = vf_bdi_set_vu(w, y[Y_V], y[Y_U]);
  if (st) return st;
  if ((st = vf_model_jac(w->model, y, J))) return st;
  memset(pt, 0, sizeof *pt);
  pt->outside = -1;
  pt->kind = kind;
  pt->special = -1;
  pt->s = y[Y_S];
  pt->theta = y[Y_TH];
  pt->alpha = vf_model_alpha_of_s(w->model, y[Y_S]);
  pt->visc = y[Y_V];
  /* on the box edge (to rounding): exactly the requested end */
  double etol = BD_EDGE_SNAP * (1.0 + fabs(y[Y_U]));
  pt->shear = fabs(y[Y_U] - w->u_lo) <= etol   ? w->par.shear_lo
              : fabs(y[Y_U] - w->u_hi) <= etol ? w->par.shear_hi
                                               : exp(y[Y_U]);
  if (fabs(pt->visc - w->par.visc_lo) <= BD_EDGE_SNAP * (1.0 + pt->visc))
    pt->visc = w->par.visc_lo;
  if (fabs(pt->visc - w->par.visc_hi) <= BD_EDGE_SNAP * (1.0 + pt->visc))
    pt->visc = w->par.visc_hi;
  vf_fixed_point fp;
  vf_fp_classify(J, w->par.hyperbolic_tol, &fp);
  pt->trace = fp.trace;
  pt->det = fp.det;
  for (int i = 0; i < 2; i++) {
    pt->eig_re[i] = fp.eig_re[i];
    pt->eig_im[i] = fp.eig_im[i];
  }
  double J2 = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
  if (kind == VF_BD_FOLD) {
    pt->a = isfinite(r->tf[1]) ? r->tf[1] : 0.0;
  } else if (pt->det > w->par.hyperbolic_tol * J2 && isfinite(r->l1)) {
    /* l1 ~ 1/omega diverges at BT (det = omega^2 -> 0): only where omega
     * is resolved; at the BT point itself it is left at 0 */
    pt->l1 = r->l1;
  }
  return VF_SUCCESS;
}

static int store_dir(vf_bd_workspace *w, int d, vf_bd_kind kind,
                     const cont_curve2_record *r, int tag) {
  if (w->ndir[d] >= w->par.max_curve_points / 2) return VF_ENOMEM;
  int st = fill_point(w, kind, r, &w->dirbuf[d][w->ndir[d]]);
  if (st) return st;
  w->dirtag[d][w->ndir[d]] = tag;
  w->ndir[d]++;
  return VF_SUCCESS;
}

static int tag_of(int label) {
  switch (label) {
  case CONT_CD2_BT:
    return TAG_BT;
  case CONT_CD2_CUSP:
    return TAG_CUSP;
  case CONT_CD2_GH:
    return TAG_GH;
  default:
    return TAG_REGULAR;
  }
}

static void point_y(const vf_bd_point *p, double *y) {
  y[Y_S] = p->s;
  y[Y_TH] = p->theta;
  y[Y_V] = p->visc;
  y[Y_U] = log(p->shear);
}

/* The box component k that y leaves first on the way from yin (inside),
 * and its edge value; -1 if y is inside. */
static int box_exit(const vf_bd_workspace *w, const double *yin,
                    const double *y, double *edge) {
  double lo[BD_M] = {0.0, -INFINITY, w->par.visc_lo, w->u_lo};
  double hi[BD_M] = {w->par.s_edge_frac * w->s_max, INFINITY, w->par.visc_hi,
                     w->u_hi};
  int kbest = -1;
  double fbest = INFINITY;
  for (int k = 0; k < BD_M; k++) {
    double e = y[k] > hi[k] ? hi[k] : y[k] < lo[k] ? lo[k] : NAN;
    if (isnan(e) || !(fabs(y[k] - yin[k]) > 0)) continue;
    double f = (e - yin[k]) / (y[k] - yin[k]);
    if (f < fbest) {
      fbest = f;
      kbest = k;
      *edge = e;
    }
  }
  return kbest;
}

/* Copy the engine's run into dirbuf[d] (without its first point for the
 * backward run: that is the seed, stored by the forward run), up to the
 * first point outside the box.  Returns 1 if the run left the box (yin,
 * yout: the last point inside and the first outside), 0 if not, <0 if the
 * store is full. */
static int copy_run(vf_bd_workspace *w, int d, vf_bd_kind kind, double *yin,
                    double *yout) {
  cont_curve2 *W = engine_curve(w, kind);
  int n = cont_curve2_npoints(W);
  for (int i = 0; i < n; i++) {
    cont_curve2_record r;
    double e;
    cont_curve2_point(W, i, &r);
    if (r.label == CONT_CD2_TURN1 || r.label == CONT_CD2_TURN2) continue;
    if (r.status != CONT_SUCCESS) continue; /* failed location */
    record_y(&r, yout);
    if (i > 0 && box_exit(w, yin, yout, &e) >= 0) return 1;
    memcpy(yin, yout, sizeof(double) * BD_M);
    if ((d == 0 || i > 0) && store_dir(w, d, kind, &r, tag_of(r.label)))
      return -1;
  }
  return 0;
}

/* Seed lines crossed by dirbuf[d] (and points on a line): record them as
 * hits, so that seeds on a traced curve are not traced again. */
static void record_hits(vf_bd_workspace *w, int d, vf_bd_kind kind) {
  const vf_bd_point *b = w->dirbuf[d];
  for (size_t i = 0; i < w->ndir[d]; i++) {
    double y1[BD_M];
    point_y(&b[i], y1);
    for (size_t l = 0; l < w->par.seed_lines; l++) {
      double line = w->lines[l];
      if (fabs(y1[Y_U] - line) <= 1e-12 * (1.0 + fabs(line))) {
        add_hit(w, kind, (int)l, y1);
        continue;
      }
      if (i == 0) continue;
      double y0[BD_M], y[BD_M];
      point_y(&b[i - 1], y0);
      if ((y0[Y_U] - line) * (y1[Y_U] - line) >= 0) continue;
      cont_curve2_record r;
      if (locate_on_curve(w, kind, y0, y1, Y_U, line, y, &r) == VF_SUCCESS)
        add_hit(w, kind, (int)l, y);
    }
  }
}

static void set_failure(vf_bd_curve *cv, int d, int st, const char *what) {
  cv->stop[d] = VF_BD_STOP_FAILED;
  cv->status[d] = st;
  snprintf(cv->message[d], sizeof cv->message[d], "%s", what);
}

/* Trace from the seed in direction sgn (+1: shear increasing) into dirbuf[d]
 * with the engine's curve of the seed's kind.  Records the stop reason and
 * status in the curve summary. */
static void trace_dir(vf_bd_workspace *w, const bd_seed *sd, int d, int sgn,
                      vf_bd_curve *cv) {
  cont_curve2 *W = engine_curve(w, sd->kind);
  w->ndir[d] = 0;
  cv->stop[d] = VF_BD_STOP_FAILED;
  cv->status[d] = VF_SUCCESS;
  cv->message[d][0] = 0;
  double x[2], p[VF_PROBLEM_NP], yout[BD_M];
  engine_start(w, sd->y, x, p);
  int st = cont_curve2_set(W, x, p, NULL, sgn), run = CONT_SUCCESS;
  if (st) {
    char m[96];
    snprintf(m, sizeof m, "start: %s (%s)", cont_strerror(st),
             cont_curve2_failure(W)->what);
    set_failure(cv, d, VF_EFAILED, m);
    return;
  }
  if (d == 0 && sd->line >= 0) add_hit(w, sd->kind, sd->line, sd->y);
  while (cont_curve2_test(W) == CONT_CONTINUE)
    if ((run = cont_curve2_iterate(W))) break;
  int reason = cont_curve2_stop_reason(W);
  char fail[96] = "";
  if (run)
    snprintf(fail, sizeof fail, "%s: %s", cont_strerror(run),
             cont_curve2_failure(W)->what);
  double yin[BD_M] = {0};
  int left = copy_run(w, d, sd->kind, yin, yout); /* W is reused below */
  if (left < 0) {
    set_failure(cv, d, VF_ENOMEM, "point store full");
    cv->stop[d] = VF_BD_STOP_MAXPTS;
    return;
  }
  if (left) { /* cannot happen with box_on_edge: the run ends on the edge */
    set_failure(cv, d, VF_EFAILED, "curve left the box without an edge point");
  } else if (run) {
    set_failure(cv, d, VF_EFAILED, fail);
  } else {
    cv->stop[d] = reason == CONT_CURVE_CLOSED ? VF_BD_STOP_CLOSED
                  : reason == CONT_CURVE_BOX  ? VF_BD_STOP_BOX
                                              : VF_BD_STOP_MAXPTS;
  }
  record_hits(w, d, sd->kind);
}

/* Newton-correct a seed onto its curve (the seed methods give approximate
 * points) and, for a seed of a seed line, onto that line: the curve points
 * corrected from the seed and from the seed shifted by seed_du in ln shear
 * bracket the line for locate_on_curve.  0 if that fails. */
static int polish_seed(vf_bd_workspace *w, bd_seed *sd) {
  double ya[BD_M], yb[BD_M], y[BD_M];
  cont_curve2_record r;
  memcpy(ya, sd->y, sizeof ya);
  if (vf_bdi_correct(w, sd->kind, ya, &r)) return 0;
  if (sd->line < 0) {
    memcpy(sd->y, ya, sizeof ya);
    return 1;
  }
  double line = w->lines[sd->line];
  memcpy(yb, sd->y, sizeof yb);
  yb[Y_U] += line > w->u_lo ? -BD_SEED_DU : BD_SEED_DU;
  if (vf_bdi_correct(w, sd->kind, yb, &r) ||
      locate_on_curve(w, sd->kind, ya, yb, Y_U, line, y, &r))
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
  trace_dir(w, sd, 0, +1, cv); /* forward: dirbuf[0] starts at the seed */
  if (cv->stop[0] != VF_BD_STOP_CLOSED)
    trace_dir(w, sd, 1, -1, cv);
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
  while (vf_bd_test(w) == VF_CONTINUE)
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
