/* boundary.c -- layer 3 of the boundary module (boundary_internal.h):
 * names, parameters, the workspace, the driver that hands each stage what
 * it reads (seeds -> tracing -> classification -> results), and the
 * accessors (vesflow/boundary.h). */
#include "vesflow/boundary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "cont/cont_status.h"
#include "status_internal.h"

/* A located crossing of a traced curve with a seed line (seed dedup). */
typedef struct {
  vf_bd_kind kind;
  int line;
  double y[BD_M];
} bd_hit;

typedef struct {
  bd_hit *v;
  size_t n, cap;
} bd_hit_list;

struct vf_bd_workspace {
  vf_bd_params par;
  bd_eval eval;              /* layer 0 */
  bd_box box;
  bd_tracer tracer;          /* layer 1 */
  vf_classify_workspace *cw; /* classify_outside only */
  double *lines;             /* u of the seed lines */
  bd_seed_list seeds;
  size_t next_seed, nseed_failed;
  bd_manifold ms;            /* manifold samples of one seed line */
  bd_hit_list hits;
  bd_curves curves;
  vf_failure (*fail)[2];     /* per curve and end */
  bd_run run[2];             /* the two directions of the curve in hand */
  bd_tsline ts;              /* ts_curve only */
  int ts_added;              /* the TS line is in curves */
  bd_specials sps;
  double *cuts;              /* classification scratch */
  char msg[256];
};

/* ---------------------------------------------------------------------- */
const char *vf_bd_curve_stop_name(int stop) {
  switch (stop) {
  case VF_BD_STOP_BOX:
    return "box edge";
  case VF_BD_STOP_CLOSED:
    return "closed";
  case VF_BD_STOP_MAXPTS:
    return "max points";
  case VF_BD_STOP_FAILED:
    return "FAILED";
  case VF_BD_STOP_UNDEFINED:
    return "connection undefined beyond (tank-treading boundary)";
  default:
    return "?";
  }
}

/* Sum of the engine counters of the two traced curve types. */
int vf_bd_get_stats(const vf_bd_workspace *w, cont_curve_stats *curve,
                    cont_eval_stats *eval) {
  if (!w) return VF_EINVAL;
  cont_curve_stats cs = {0, 0, 0, 0};
  cont_eval_stats es = {0, 0, 0, 0};
  for (int d = 0; d < 2; d++) {
    cont_curve_stats c1;
    cont_eval_stats e1;
    if (!w->tracer.c2[d] ||
        cont_curve2_get_stats(w->tracer.c2[d], &c1, &e1) != CONT_SUCCESS)
      continue;
    cs.newton_iters += c1.newton_iters;
    cs.corrector_fails += c1.corrector_fails;
    cs.step_rejections += c1.step_rejections;
    cs.steps += c1.steps;
    es.f_evals += e1.f_evals;
    es.jac_evals += e1.jac_evals;
    es.fd_f_evals += e1.fd_f_evals;
    es.jac_balances += e1.jac_balances;
  }
  if (curve) *curve = cs;
  if (eval) *eval = es;
  return VF_SUCCESS;
}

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
  case VF_BD_LABEL_TSLINE:
    return "ts-line";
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
  p->ts_curve = 0;
  cont_curve_params_default(&p->curve);
  p->curve.h0 = 0.02;
  p->curve.hmax = 0.08;
  p->curve.tol_res = 1e-12;
  p->curve.tol_step = 1e-10;
  p->curve.max_points = 2000;
}

void vf_bd_params_plane_default(vf_bd_params *p, vf_bd_plane plane) {
  vf_bd_params_default(p);
  if (plane == VF_BD_PLANE_ETA_IN) p->visc_lo = 1.0;
}

int vf_bd_params_check(const vf_bd_params *p, char *msg, size_t len) {
  if (!p) return vf__invalid(msg, len, "boundary parameters: NULL");
  if (!(p->shear_lo > 0) || !(p->shear_hi > p->shear_lo) ||
      !isfinite(p->shear_hi) || p->shear_hi > 1e8)
    return vf__invalid(msg, len, "shear range must satisfy 0 < lo < hi <= 1e8");
  if (!(p->visc_lo >= 0) || !(p->visc_hi > p->visc_lo) ||
      !isfinite(p->visc_hi) || p->visc_hi > 1e6)
    return vf__invalid(msg, len,
                     "viscosity range must satisfy 0 <= lo < hi <= 1e6");
  if (p->seed_lines < 2 || p->seed_lines > 1000)
    return vf__invalid(msg, len, "seed_lines must lie in [2, 1000]");
  if (p->seed_samples < 3 || p->seed_samples > 100000)
    return vf__invalid(msg, len, "seed_samples must lie in [3, 100000]");
  if (p->seed_method != VF_BD_SEED_MANIFOLD &&
      p->seed_method != VF_BD_SEED_FINDER)
    return vf__invalid(msg, len, "seed_method must be manifold or finder");
  if (!(p->manifold_dtheta > 0) || !(p->manifold_dvisc > 0) ||
      p->manifold_max_samples < p->seed_samples + 2)
    return vf__invalid(msg, len,
                     "manifold_dtheta, manifold_dvisc must be > 0 "
                     "and manifold_max_samples > seed_samples + 1");
  if (!(p->bisect_tol > 0) || !(p->own_tol > 0) || !(p->theta0_tol >= 0) ||
      !(p->jac_step > 0) || !(p->cross_tol > 0) || p->cross_maxit < 1 ||
      !(p->cross_fd_step > 0) || !(p->same_point_tol > 0) ||
      !(p->dedup_tol > 0) || !(p->hyperbolic_tol > 0))
    return vf__invalid(msg, len, "tolerances must be positive");
  if (!(p->outside_dvisc > 0) || p->outside_dvisc > 0.5 ||
      p->outside_stride < 1 || !(p->ts_tol > 0))
    return vf__invalid(msg, len,
                     "outside_dvisc must lie in (0, 0.5], "
                     "outside_stride >= 1, ts_tol > 0");
  if (p->ts_curve != 0 && p->ts_curve != 1)
    return vf__invalid(msg, len, "ts_curve must be 0 or 1");
  if (!(p->s_edge_frac > 0.5 && p->s_edge_frac < 1.0))
    return vf__invalid(msg, len, "s_edge_frac must lie in (0.5, 1)");
  if (p->max_curves < 1 || p->max_curve_points < 8 || p->max_special < 4)
    return vf__invalid(msg, len, "capacities too small");
  if (p->curve.max_points < 2 ||
      (size_t)p->curve.max_points * 2 > p->max_curve_points + 2)
    return vf__invalid(msg, len,
                     "curve.max_points must be >= 2 and at most "
                     "max_curve_points/2");
  return VF_SUCCESS;
}

/* ---- allocation ---------------------------------------------------------- */
static int alloc_arrays(vf_bd_workspace *w) {
  const vf_bd_params *par = &w->par;
  w->lines = calloc(par->seed_lines, sizeof(double));
  w->seeds.cap = par->seed_lines * (par->seed_samples + BD_SEEDS_REFINED) * 2 +
                 BD_SEEDS_BT;
  w->seeds.v = calloc(w->seeds.cap, sizeof(bd_seed));
  w->hits.cap = (par->max_curves * par->seed_lines + 1) * BD_HITS_PER_LINE;
  w->hits.v = calloc(w->hits.cap, sizeof(bd_hit));
  w->curves.cap = par->max_curves;
  w->curves.v = calloc(par->max_curves, sizeof(vf_bd_curve));
  w->fail = calloc(par->max_curves, sizeof *w->fail);
  w->curves.cap_pts = par->max_curves * par->max_curve_points;
  w->curves.pts = calloc(w->curves.cap_pts, sizeof(vf_bd_point));
  w->curves.tags = calloc(w->curves.cap_pts, sizeof(int));
  int ok = w->lines && w->seeds.v && w->hits.v && w->curves.v && w->fail &&
           w->curves.pts && w->curves.tags;
  for (int d = 0; d < 2; d++) {
    w->run[d].cap = par->max_curve_points / 2;
    w->run[d].pts = calloc(w->run[d].cap, sizeof(vf_bd_point));
    w->run[d].tags = calloc(w->run[d].cap, sizeof(int));
    ok = ok && w->run[d].pts && w->run[d].tags;
  }
  w->sps.cap = par->max_special;
  w->sps.v = calloc(w->sps.cap, sizeof(bd_special));
  w->cuts = calloc(2 * w->sps.cap + 2, sizeof(double));
  w->ms.cap = par->manifold_max_samples;
  w->ms.v = calloc(w->ms.cap, sizeof(bd_msample));
  return ok && w->sps.v && w->cuts && w->ms.v ? VF_SUCCESS : VF_ENOMEM;
}

static int alloc_parts(vf_bd_workspace *w, const vf_shape_table *table,
                       const vf_params *base, vf_bd_plane plane) {
  bd_eval *e = &w->eval;
  e->table = table;
  e->base = *base;
  e->base.shear = w->par.shear_lo;
  e->plane = plane;
  e->vid = vf_bd_visc_param(plane);
  e->s_max = vf_model_level_s_max(table, base); /* the model level's circle */
  bd_box_of(&w->par, e->s_max, &w->box);
  int st;
  e->model = vf_model_alloc(table, &e->base, &st);
  e->fpw = vf_fp_alloc(NULL);
  if (!e->model || !e->fpw) return VF_ENOMEM;
  if (w->par.classify_outside &&
      !(w->cw = vf_classify_alloc(e->model, NULL, &st)))
    return VF_ENOMEM;
  if ((st = alloc_arrays(w))) return st;
  if (w->par.ts_curve) {
    vf_tsc_curve_params cp;
    bd_tsline_params(&w->par, e->vid, &cp);
    w->ts = (bd_tsline){vf_tsc_alloc(e->model, NULL, &st), NULL, &w->par,
                        e->vid, e->s_max};
    if (w->ts.tw) w->ts.curve = vf_tsc_curve_alloc(w->ts.tw, &cp, &st);
    if (!w->ts.curve) return VF_ENOMEM;
  }
  if ((st = bd_tracer_init(&w->tracer, table, &e->base, e->vid, &w->par,
                           &w->box)))
    return VF_ENOMEM;
  for (size_t i = 0; i < w->par.seed_lines; i++)
    w->lines[i] = w->box.lo[Y_U] + (w->box.hi[Y_U] - w->box.lo[Y_U]) *
                                       (double)i /
                                       (double)(w->par.seed_lines - 1);
  return VF_SUCCESS;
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
    vf_bd_params_plane_default(&par, plane);
  if (!table || !base) {
    vf__invalid(msg, msglen, "boundary: NULL table or parameters");
    return NULL;
  }
  if (plane != VF_BD_PLANE_ETA_IN && plane != VF_BD_PLANE_ETA_MB) {
    vf__invalid(msg, msglen, "boundary: unknown plane");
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
  w->par = par;
  if (alloc_parts(w, table, base, plane)) {
    vf_bd_free(w);
    *status = VF_ENOMEM;
    if (msg && msglen) snprintf(msg, msglen, "boundary: out of memory");
    return NULL;
  }
  *status = VF_SUCCESS;
  return w;
}

void vf_bd_free(vf_bd_workspace *w) {
  if (!w) return;
  bd_tracer_free(&w->tracer);
  vf_tsc_curve_free(w->ts.curve);
  vf_tsc_free(w->ts.tw);
  for (int d = 0; d < 2; d++) {
    free(w->run[d].pts);
    free(w->run[d].tags);
  }
  vf_classify_free(w->cw);
  vf_fp_free(w->eval.fpw);
  vf_model_free(w->eval.model);
  free(w->lines);
  free(w->seeds.v);
  free(w->hits.v);
  free(w->curves.v);
  free(w->fail);
  free(w->curves.pts);
  free(w->curves.tags);
  free(w->sps.v);
  free(w->cuts);
  free(w->ms.v);
  free(w);
}

/* ---- stage 1: seeds ------------------------------------------------------ */
int vf_bd_set(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  w->seeds.n = w->next_seed = w->hits.n = w->curves.n = w->curves.npts = 0;
  w->sps.n = w->nseed_failed = 0;
  w->ts_added = 0;
  w->msg[0] = 0;
  for (size_t i = 0; i < w->par.seed_lines; i++) {
    int st = bd_seed_line(&w->eval, &w->par, (int)i, w->lines[i], &w->ms,
                          &w->seeds);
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
  for (size_t i = w->next_seed; i < w->seeds.n; i++)
    if (!w->seeds.v[i].traced) return VF_CONTINUE;
  return VF_SUCCESS;
}

/* ---- stage 2: tracing ---------------------------------------------------- */
/* A seed at a BT point (line -1) is known if a curve of its kind already
 * has a BT point there. */
static int bt_seed_is_known(const bd_curves *cs, const bd_seed *sd) {
  for (size_t c = 0; c < cs->n; c++) {
    if (cs->v[c].kind != sd->kind) continue;
    for (size_t i = 0; i < cs->v[c].npoints; i++) {
      const vf_bd_point *p = bd_pt(cs, c, i);
      if (bd_tag(cs, c, i) != TAG_BT) continue;
      if (fabs(p->visc - sd->y[Y_V]) <= BD_BT_SAME * fmax(1.0, fabs(p->visc)) &&
          fabs(log(p->shear) - sd->y[Y_U]) <= BD_BT_SAME)
        return 1;
    }
  }
  return 0;
}

static int seed_is_known(const vf_bd_workspace *w, const bd_seed *sd) {
  if (sd->line < 0) return bt_seed_is_known(&w->curves, sd);
  double tol = w->par.dedup_tol;
  for (size_t k = 0; k < w->hits.n; k++) {
    const bd_hit *h = &w->hits.v[k];
    if (h->kind != sd->kind || h->line != sd->line) continue;
    if (fabs(h->y[Y_V] - sd->y[Y_V]) <= tol * fmax(1.0, fabs(sd->y[Y_V])) &&
        fabs(h->y[Y_S] - sd->y[Y_S]) <= tol &&
        vf_bdi_theta_dist(h->y[Y_TH], sd->y[Y_TH]) <= tol)
      return 1;
  }
  return 0;
}

static void add_hit(bd_hit_list *hits, vf_bd_kind kind, int line,
                    const double *y) {
  if (hits->n >= hits->cap) return; /* dedup is an optimisation only */
  bd_hit *h = &hits->v[hits->n++];
  h->kind = kind;
  h->line = line;
  memcpy(h->y, y, sizeof h->y);
}

static void point_y(const vf_bd_point *p, double *y) {
  y[Y_S] = p->s;
  y[Y_TH] = p->theta;
  y[Y_U] = log(p->shear);
  y[Y_V] = p->visc;
}

/* Seed lines crossed by a run (and its points on a line): recorded as
 * hits, so that seeds on a traced curve are not traced again. */
static void record_hits(vf_bd_workspace *w, const bd_run *run,
                        vf_bd_kind kind) {
  for (size_t i = 0; i < run->n; i++) {
    double y1[BD_M];
    point_y(&run->pts[i], y1);
    for (size_t l = 0; l < w->par.seed_lines; l++) {
      double line = w->lines[l];
      if (fabs(y1[Y_U] - line) <= BD_LINE_SNAP * (1.0 + fabs(line))) {
        add_hit(&w->hits, kind, (int)l, y1);
        continue;
      }
      if (i == 0) continue;
      double y0[BD_M], y[BD_M];
      point_y(&run->pts[i - 1], y0);
      if ((y0[Y_U] - line) * (y1[Y_U] - line) >= 0) continue;
      cont_curve2_record r;
      if (bd_trace_locate(&w->tracer, kind, y0, y1, Y_U, line, y, &r) ==
          VF_SUCCESS)
        add_hit(&w->hits, kind, (int)l, y);
    }
  }
}

/* Newton-correct a seed onto its curve (the seed methods give approximate
 * points) and, for a seed of a seed line, onto that line: the curve points
 * corrected from the seed and from the seed shifted by BD_SEED_DU in ln
 * shear bracket the line.  0 if that fails. */
static int polish_seed(vf_bd_workspace *w, bd_seed *sd) {
  double ya[BD_M], yb[BD_M], y[BD_M];
  cont_curve2_record r;
  memcpy(ya, sd->y, sizeof ya);
  if (bd_trace_correct(&w->tracer, sd->kind, ya, -1, 0.0, &r)) return 0;
  if (sd->line < 0) {
    memcpy(sd->y, ya, sizeof ya);
    return 1;
  }
  double line = w->lines[sd->line];
  memcpy(yb, sd->y, sizeof yb);
  yb[Y_U] += line > w->box.lo[Y_U] ? -BD_SEED_DU : BD_SEED_DU;
  if (bd_trace_correct(&w->tracer, sd->kind, yb, -1, 0.0, &r) ||
      bd_trace_locate(&w->tracer, sd->kind, ya, yb, Y_U, line, y, &r))
    return 0;
  memcpy(sd->y, y, sizeof y);
  return 1;
}

/* The next seed to trace (polished, not on a traced curve), or NULL. */
static bd_seed *next_seed(vf_bd_workspace *w) {
  while (w->next_seed < w->seeds.n) {
    bd_seed *cand = &w->seeds.v[w->next_seed];
    if (!cand->traced && !polish_seed(w, cand)) {
      w->nseed_failed++; /* counted, reported by the caller */
      cand->traced = 1;
    }
    if (!cand->traced && !seed_is_known(w, cand)) break;
    cand->traced = 1;
    w->next_seed++;
  }
  if (w->next_seed >= w->seeds.n) return NULL;
  bd_seed *sd = &w->seeds.v[w->next_seed++];
  sd->traced = 1;
  return sd;
}

/* End e of curve c from the run's end: stop, status, message, and the
 * failure record with the curve's point at that end as the last good one. */
static void set_end(vf_bd_workspace *w, size_t c, int e, const bd_end *end) {
  vf_bd_curve *cv = &w->curves.v[c];
  cv->stop[e] = end->stop;
  cv->status[e] = end->status;
  memcpy(cv->message[e], end->message, sizeof cv->message[e]);
  w->fail[c][e] = end->fail;
  const vf_bd_point *p = bd_pt(&w->curves, c, e == 0 ? 0 : cv->npoints - 1);
  if (end->status != VF_SUCCESS)
    vf_failure_set_point(&w->fail[c][e], p->visc, p->shear, p->alpha,
                         p->theta, p->s);
}

/* The backward run reversed, then the forward run: one ordered curve, so
 * that end 0 is the backward run's end. */
static int store_curve(vf_bd_workspace *w, vf_bd_kind kind, const bd_end *end) {
  bd_curves *cs = &w->curves;
  size_t need = w->run[0].n + w->run[1].n, c = cs->n;
  if (cs->npts + need > cs->cap_pts) {
    snprintf(w->msg, sizeof w->msg, "point store full");
    return VF_ENOMEM;
  }
  vf_bd_curve *cv = &cs->v[c];
  memset(cv, 0, sizeof *cv);
  cv->kind = kind;
  cv->first = cs->npts;
  cv->npoints = need;
  for (size_t i = w->run[1].n; i-- > 0;) {
    cs->pts[cs->npts] = w->run[1].pts[i];
    cs->tags[cs->npts++] = w->run[1].tags[i];
  }
  for (size_t i = 0; i < w->run[0].n; i++) {
    cs->pts[cs->npts] = w->run[0].pts[i];
    cs->tags[cs->npts++] = w->run[0].tags[i];
  }
  for (size_t i = 0; i < need; i++) bd_pt(cs, c, i)->curve = (int)c;
  cs->n++;
  set_end(w, c, 0, &end[1]);
  set_end(w, c, 1, &end[0]);
  return VF_SUCCESS;
}

/* Hand over at every BT point of curve c: the curve of the other kind
 * starts there. */
static void add_bt_seeds(vf_bd_workspace *w, size_t c) {
  const vf_bd_curve *cv = &w->curves.v[c];
  for (size_t i = 0; i < cv->npoints; i++) {
    if (bd_tag(&w->curves, c, i) != TAG_BT || w->seeds.n >= w->seeds.cap)
      continue;
    bd_seed *ns = &w->seeds.v[w->seeds.n++];
    ns->kind = cv->kind == VF_BD_FOLD ? VF_BD_HOPF : VF_BD_FOLD;
    ns->line = -1;
    point_y(bd_pt(&w->curves, c, i), ns->y);
    ns->traced = 0;
  }
}

int vf_bd_iterate(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  bd_seed *sd = next_seed(w);
  if (!sd) return VF_SUCCESS;
  if (w->curves.n >= w->par.max_curves) {
    snprintf(w->msg, sizeof w->msg, "more than %zu curves", w->par.max_curves);
    return VF_ENOMEM;
  }
  bd_end end[2];
  /* forward (shear increasing) from the seed, then backward without it */
  bd_trace_run(&w->tracer, &w->eval, &w->par, sd, +1, 0, &w->run[0], &end[0]);
  if (end[0].started && sd->line >= 0)
    add_hit(&w->hits, sd->kind, sd->line, sd->y);
  record_hits(w, &w->run[0], sd->kind);
  if (end[0].stop != VF_BD_STOP_CLOSED) {
    bd_trace_run(&w->tracer, &w->eval, &w->par, sd, -1, 1, &w->run[1],
                 &end[1]);
    record_hits(w, &w->run[1], sd->kind);
  } else {
    w->run[1].n = 0;
    memset(&end[1], 0, sizeof end[1]);
    end[1].stop = VF_BD_STOP_CLOSED;
    vf_failure_clear(&end[1].fail);
  }
  if (w->run[0].n + w->run[1].n == 0) return VF_SUCCESS; /* not continued */
  int st = store_curve(w, sd->kind, end);
  if (st) return st;
  add_bt_seeds(w, w->curves.n - 1);
  return VF_SUCCESS;
}

/* ---- stage 3: classification, special points ----------------------------- */
static int finish_status(vf_bd_workspace *w, int st) {
  if (st == VF_ENOMEM && w->sps.n >= w->sps.cap)
    snprintf(w->msg, sizeof w->msg, "more than %zu special points",
             w->par.max_special);
  return st;
}

int vf_bd_finish(vf_bd_workspace *w) {
  if (!w) return VF_EINVAL;
  int st;
  w->sps.n = 0;
  if (w->par.ts_curve && !w->ts_added) {
    if ((st = bd_add_tsline(&w->ts, &w->curves, w->fail, w->msg,
                            sizeof w->msg)))
      return st;
    w->ts_added = 1;
  }
  if ((st = bd_find_codim2(&w->curves, &w->sps)) ||
      (st = bd_find_crossings(&w->eval, &w->par, &w->curves, &w->sps)))
    return finish_status(w, st);
  if ((st = bd_classify_curves(&w->eval, &w->par, &w->curves, &w->sps,
                               w->cuts, w->msg, sizeof w->msg)))
    return st;
  bd_mark_switches(&w->curves, &w->sps);
  bd_outside out = {&w->eval, &w->tracer, w->cw, &w->par};
  if (w->par.classify_outside &&
      (st = bd_classify_outside(&out, &w->curves, &w->sps)))
    return finish_status(w, st);
  if ((st = bd_find_ends(&w->curves, &w->sps))) return finish_status(w, st);
  bd_mark_points(&w->curves, &w->sps);
  return VF_SUCCESS;
}

int vf_bd_run(vf_bd_workspace *w) {
  int st = vf_bd_set(w);
  if (st) return st;
  while (vf_bd_test(w) == VF_CONTINUE)
    if ((st = vf_bd_iterate(w))) return st;
  return vf_bd_finish(w);
}

int vf_bd_classify_point(vf_bd_workspace *w, vf_bd_kind kind, double visc,
                         double shear, double s, double theta,
                         vf_bd_point *pt) {
  if (!w) return VF_EINVAL;
  return bd_classify_point(&w->eval, w->par.own_tol, kind, visc, shear, s,
                           theta, pt);
}

/* ---- accessors ----------------------------------------------------------- */
size_t vf_bd_nseeds(const vf_bd_workspace *w) { return w ? w->seeds.n : 0; }
size_t vf_bd_nseed_failures(const vf_bd_workspace *w) {
  return w ? w->nseed_failed : 0;
}
size_t vf_bd_ncurves(const vf_bd_workspace *w) { return w ? w->curves.n : 0; }
const vf_bd_curve *vf_bd_get_curve(const vf_bd_workspace *w, size_t c) {
  return w && c < w->curves.n ? &w->curves.v[c] : NULL;
}
const vf_bd_point *vf_bd_get_point(const vf_bd_workspace *w, size_t c,
                                   size_t i) {
  if (!w || c >= w->curves.n || i >= w->curves.v[c].npoints) return NULL;
  return bd_pt(&w->curves, c, i);
}
const vf_failure *vf_bd_curve_failure(const vf_bd_workspace *w, size_t c,
                                      int end) {
  if (!w || c >= w->curves.n || end < 0 || end > 1) return NULL;
  return &w->fail[c][end];
}
size_t vf_bd_nspecial(const vf_bd_workspace *w) { return w ? w->sps.n : 0; }
const vf_bd_special *vf_bd_get_special(const vf_bd_workspace *w, size_t k) {
  return w && k < w->sps.n ? &w->sps.v[k].sp : NULL;
}
const char *vf_bd_message(const vf_bd_workspace *w) { return w ? w->msg : ""; }
const vf_bd_params *vf_bd_get_params(const vf_bd_workspace *w) {
  return w ? &w->par : NULL;
}
