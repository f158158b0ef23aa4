/* boundary_trace.c -- layer 1 of the boundary module (boundary_internal.h):
 * the fold and Hopf curves traced by the engine's two-parameter curves
 * (cont/cont_codim2.h) on the problem of boundary_problem.c, the engine's
 * corrector for single points, and the points of one run in the model's
 * terms (vesflow/boundary.h "Curves", "Box edges"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "cont/cont_status.h"

static cont_curve2 *engine_curve(const bd_tracer *t, vf_bd_kind kind) {
  return t->c2[kind == VF_BD_FOLD ? 0 : 1];
}

/* The engine's start (x, p) of the curve point y (the engine's order). */
static void engine_start(const bd_tracer *t, const double *y, double *x,
                         double *p) {
  x[0] = y[Y_S];
  x[1] = y[Y_TH];
  vf_problem_param_vector(t->prob, p);
  p[VF_PAR_SHEAR] = y[Y_U];
  p[t->vid] = y[Y_V];
}

static void record_y(const cont_curve2_record *r, double *y) {
  y[Y_S] = r->x[0];
  y[Y_TH] = r->x[1];
  y[Y_U] = r->p1;
  y[Y_V] = r->p2;
}

static cont_curve2 *make_curve(bd_tracer *t, int kind,
                               const vf_bd_params *par) {
  cont_curve2_params cp;
  cont_curve2_params_default(&cp);
  cp.curve = par->curve;
  cp.jp_step = par->jac_step;
  cp.stop_at_bt = 0; /* Hopf curves go on into the neutral saddles */
  cp.max_special = (int)par->max_special;
  cp.curve.box_on_edge = 1; /* a run ends ON the box edge (visc >= 0 there) */
  cont_curve2 *W =
      cont_curve2_alloc(&t->wrapped, kind, VF_PAR_SHEAR, (int)t->vid, &cp);
  if (!W) return NULL;
  for (int k = 0; k < BD_M; k++)
    if (k != Y_TH) cont_curve2_set_box(W, k, t->box.lo[k], t->box.hi[k]);
  return W;
}

int bd_tracer_init(bd_tracer *t, const vf_shape_table *table,
                   const vf_params *base, vf_param_id vid,
                   const vf_bd_params *par, const bd_box *box) {
  int st;
  memset(t, 0, sizeof *t);
  t->vid = vid;
  t->box = *box;
  t->prob = vf_problem_alloc(table, base, NULL, &st);
  if (!t->prob) return st;
  if ((st = vf_problem_set_log(t->prob, VF_PAR_SHEAR, 1))) return st;
  bd_problem_wrap(t->prob, vid, t->p_lo, &t->wrapped);
  t->c2[0] = make_curve(t, CONT_CURVE2_FOLD, par);
  t->c2[1] = make_curve(t, CONT_CURVE2_HOPF, par);
  return t->c2[0] && t->c2[1] ? VF_SUCCESS : VF_ENOMEM;
}

void bd_tracer_free(bd_tracer *t) {
  for (int d = 0; d < 2; d++) cont_curve2_free(t->c2[d]);
  vf_problem_free(t->prob);
  memset(t, 0, sizeof *t);
}

int bd_trace_correct(bd_tracer *t, vf_bd_kind kind, double *y, int fix_k,
                     double target, cont_curve2_record *r) {
  cont_curve2 *W = engine_curve(t, kind);
  double x[2], p[VF_PROBLEM_NP], ye[BD_M];
  engine_start(t, y, x, p);
  memcpy(ye, y, sizeof ye);
  int st = cont_curve2_set_fixed(W, p);
  if (!st) st = cont_curve2_correct(W, ye, fix_k, target, r, NULL);
  if (st) return vf_status_from_cont(st);
  record_y(r, y);
  return VF_SUCCESS;
}

int bd_trace_locate(bd_tracer *t, vf_bd_kind kind, const double *ya,
                    const double *yb, int k, double target, double *y,
                    cont_curve2_record *r) {
  double ra = ya[k] - target, rb = yb[k] - target;
  if (!(fabs(rb - ra) > 0)) return VF_EFAILED;
  double f = ra / (ra - rb);
  for (int j = 0; j < BD_M; j++) y[j] = ya[j] + f * (yb[j] - ya[j]);
  int st = bd_trace_correct(t, kind, y, k, target, r);
  if (st) return st;
  y[k] = target;
  return VF_SUCCESS;
}

/* Within BD_EDGE_SNAP of a box edge (rounding): exactly the edge. */
static double snap(double x, double lo, double hi, double tol) {
  return fabs(x - lo) <= tol ? lo : fabs(x - hi) <= tol ? hi : x;
}

/* The plane point of y, box edges exact (the requested ends). */
static void plane_point(const vf_bd_params *par, const bd_box *box,
                        const double *y, vf_bd_point *pt) {
  double etol = BD_EDGE_SNAP * (1.0 + fabs(y[Y_U]));
  pt->shear = fabs(y[Y_U] - box->lo[Y_U]) <= etol   ? par->shear_lo
              : fabs(y[Y_U] - box->hi[Y_U]) <= etol ? par->shear_hi
                                                    : exp(y[Y_U]);
  pt->visc = snap(y[Y_V], par->visc_lo, par->visc_hi,
                  BD_EDGE_SNAP * (1.0 + y[Y_V]));
}

/* A curve point from the engine's record r (eigenvalues from the model's
 * analytic J; l1 and the fold coefficient from the engine, which works on
 * f / shear, so a is that of the shear-free field). */
static int fill_point(const bd_tracer *t, bd_eval *e, const vf_bd_params *par,
                      vf_bd_kind kind, const cont_curve2_record *r,
                      vf_bd_point *pt) {
  double y[BD_M], J[4];
  record_y(r, y);
  int st = bd_eval_at(e, y[Y_V], y[Y_U]);
  if (st) return st;
  if ((st = vf_model_jac(e->model, y, J))) return st;
  memset(pt, 0, sizeof *pt);
  pt->outside = -1;
  pt->kind = kind;
  pt->special = -1;
  pt->s = y[Y_S];
  pt->theta = y[Y_TH];
  pt->alpha = vf_model_alpha_of_s(e->model, y[Y_S]);
  plane_point(par, &t->box, y, pt);
  vf_fixed_point fp;
  vf_fp_classify(J, par->hyperbolic_tol, &fp);
  pt->trace = fp.trace;
  pt->det = fp.det;
  for (int i = 0; i < 2; i++) {
    pt->eig_re[i] = fp.eig_re[i];
    pt->eig_im[i] = fp.eig_im[i];
  }
  double J2 = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
  pt->l1 = pt->a = NAN; /* not defined here (boundary.h) */
  if (kind == VF_BD_FOLD) {
    pt->a = r->tf[1];
  } else if (pt->det > par->hyperbolic_tol * J2) {
    /* l1 ~ 1/omega diverges at BT (det = omega^2 -> 0): only where omega
     * is resolved */
    pt->l1 = r->l1;
  }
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

/* Is y outside the box on the way from yin (inside)? */
static int left_box(const bd_box *box, const double *yin, const double *y) {
  for (int k = 0; k < BD_M; k++)
    if ((y[k] > box->hi[k] || y[k] < box->lo[k]) && fabs(y[k] - yin[k]) > 0)
      return 1;
  return 0;
}

/* Copy the engine's run into *run (without its first point if skip_seed),
 * up to the first point outside the box.  1 if the run left the box, 0 if
 * not, < 0 if the store is full. */
static int copy_run(const bd_tracer *t, bd_eval *e, const vf_bd_params *par,
                    vf_bd_kind kind, int skip_seed, bd_run *run) {
  cont_curve2 *W = engine_curve(t, kind);
  int n = cont_curve2_npoints(W);
  double yin[BD_M] = {0}, y[BD_M];
  for (int i = 0; i < n; i++) {
    cont_curve2_record r;
    cont_curve2_point(W, i, &r);
    if (r.label == CONT_CD2_TURN1 || r.label == CONT_CD2_TURN2) continue;
    if (r.status != CONT_SUCCESS) continue; /* failed location */
    record_y(&r, y);
    if (i > 0 && left_box(&t->box, yin, y)) return 1;
    memcpy(yin, y, sizeof yin);
    if (skip_seed && i == 0) continue;
    if (run->n >= run->cap) return -1;
    if (fill_point(t, e, par, kind, &r, &run->pts[run->n])) return -1;
    run->tags[run->n++] = tag_of(r.label);
  }
  return 0;
}

static void end_failed(bd_end *end, int status, const char *what) {
  end->stop = VF_BD_STOP_FAILED;
  end->status = status;
  snprintf(end->message, sizeof end->message, "%s", what);
  if (end->fail.status == VF_SUCCESS) vf_failure_set(&end->fail, status, what);
}

void bd_trace_run(bd_tracer *t, bd_eval *e, const vf_bd_params *par,
                  const bd_seed *sd, int sgn, int skip_seed, bd_run *run,
                  bd_end *end) {
  cont_curve2 *W = engine_curve(t, sd->kind);
  run->n = 0;
  end->started = 0;
  end->stop = VF_BD_STOP_FAILED;
  end->status = VF_SUCCESS;
  end->message[0] = 0;
  vf_failure_clear(&end->fail);
  double x[2], p[VF_PROBLEM_NP];
  engine_start(t, sd->y, x, p);
  int st = cont_curve2_set(W, x, p, NULL, sgn), run_st = CONT_SUCCESS;
  char m[96];
  if (st) {
    vf_failure_from_cont(&end->fail, st, cont_curve2_stop_reason(W),
                         cont_curve2_failure(W));
    snprintf(m, sizeof m, "start: %s (%s)", cont_strerror(st),
             cont_curve2_failure(W)->what);
    end_failed(end, end->fail.status, m);
    return;
  }
  end->started = 1;
  while (cont_curve2_test(W) == CONT_CONTINUE)
    if ((run_st = cont_curve2_iterate(W))) break;
  int reason = cont_curve2_stop_reason(W);
  if (run_st) {
    vf_failure_from_cont(&end->fail, run_st, reason, cont_curve2_failure(W));
    snprintf(m, sizeof m, "%s: %s", cont_strerror(run_st),
             cont_curve2_failure(W)->what);
  }
  int left = copy_run(t, e, par, sd->kind, skip_seed, run);
  if (left < 0) {
    end_failed(end, VF_ENOMEM, "point store full");
    end->stop = VF_BD_STOP_MAXPTS;
  } else if (left) { /* cannot happen with box_on_edge: ends on the edge */
    end_failed(end, VF_EFAILED, "curve left the box without an edge point");
  } else if (run_st) {
    end_failed(end, end->fail.status, m);
  } else {
    end->stop = reason == CONT_CURVE_CLOSED ? VF_BD_STOP_CLOSED
                : reason == CONT_CURVE_BOX  ? VF_BD_STOP_BOX
                                            : VF_BD_STOP_MAXPTS;
  }
}
