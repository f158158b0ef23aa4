/* boundary_outside.c -- layer 2 of the boundary module
 * (boundary_internal.h): the attractor just outside the saddle-node part of
 * the tank-treading boundary by direct integration (classify.h), and the
 * TS points where it changes between tumbling and swinging
 * (vesflow/boundary.h "Classification", classify_outside). */
#include <string.h>

#include "boundary_internal.h"

/* Tumbling (1), swinging (2) or anything else (0). */
static int ts_class(int kind) {
  if (kind == VF_ATTR_TUMBLING) return 1;
  if (kind == VF_ATTR_SWINGING_RESET || kind == VF_ATTR_SWINGING_SMOOTH)
    return 2;
  return 0;
}

/* The viscosity just outside the fold at (v, u): offset by outside_dvisc
 * (relative to max(1, visc)) to the side where the finder sees fewer fixed
 * points.  VF_EUNDECIDED if both sides have as many. */
static int outside_visc(const bd_outside *o, double v, double u,
                        double *vout) {
  double dv = o->par->outside_dvisc * fmax(1.0, fabs(v));
  vf_fixed_point scratch[VF_FP_MAX_POINTS];
  size_t np, nm;
  if (bd_eval_find_all(o->e, v + dv, u, scratch, &np) ||
      bd_eval_find_all(o->e, fmax(v - dv, 0.0), u, scratch, &nm) || np == nm)
    return VF_EUNDECIDED;
  *vout = np < nm ? v + dv : fmax(v - dv, 0.0);
  return VF_SUCCESS;
}

/* Integrate from the fold point (the ghost of the vanished pair) at the
 * viscosity just outside.  Returns the attractor kind (VF_ATTR_UNDECIDED
 * on failure). */
static int outside_kind(const bd_outside *o, double v, double g, double s,
                        double th) {
  double vout;
  if (outside_visc(o, v, log(g), &vout) || bd_eval_at(o->e, vout, log(g)))
    return VF_ATTR_UNDECIDED;
  vf_attractor a;
  if (vf_classify(o->cw, vf_model_alpha_of_s(o->e->model, s), th, &a) !=
      VF_SUCCESS)
    return VF_ATTR_UNDECIDED;
  return a.kind;
}

static int point_outside(const bd_outside *o, bd_curves *cs, size_t c,
                         size_t i) {
  vf_bd_point *p = bd_pt(cs, c, i);
  if (p->outside < 0)
    p->outside = outside_kind(o, p->visc, p->shear, p->s, p->theta);
  return p->outside;
}

/* The TS special point between points i, i + 1 of curve c at fraction f
 * of the chord: the chord point corrected onto the fold curve (alpha,
 * theta: the fold point, from which the classified orbit starts), at the
 * viscosity just outside where its class was read (visc, shear). */
static void ts_point(const bd_outside *o, const bd_curves *cs, size_t c,
                     size_t i, double f, bd_special *sp) {
  const vf_bd_point *p0 = bd_pt(cs, c, i), *p1 = bd_pt(cs, c, i + 1);
  double y0[BD_M] = {p0->s, p0->theta, log(p0->shear), p0->visc};
  double y1[BD_M] = {p1->s, p1->theta, log(p1->shear), p1->visc}, y[BD_M];
  for (int k = 0; k < BD_M; k++) y[k] = y0[k] + f * (y1[k] - y0[k]);
  cont_curve2_record r;
  memset(sp, 0, sizeof *sp);
  sp->sp.status = bd_trace_correct(o->t, VF_BD_FOLD, y, -1, 0.0, &r);
  double vout = y[Y_V];
  if (!sp->sp.status) sp->sp.status = outside_visc(o, y[Y_V], y[Y_U], &vout);
  sp->sp.type = VF_BD_SP_TS;
  sp->sp.curve = (int)c;
  sp->sp.curve2 = -1;
  sp->sp.point = (int)i;
  sp->sp.visc = vout;
  sp->sp.shear = exp(y[Y_U]);
  sp->sp.alpha = sp->sp.alpha2 = vf_model_alpha_of_s(o->e->model, y[Y_S]);
  sp->sp.theta = sp->sp.theta2 = y[Y_TH];
  sp->pos = sp->pos2 = (double)i + f;
}

/* Between neighbouring points i, i + 1 whose outside classes differ:
 * bisect along the chord (points corrected onto the fold curve by the
 * engine) to ts_tol in ln shear and record a TS point. */
static int locate_ts(const bd_outside *o, const bd_curves *cs, size_t c,
                     size_t i, bd_specials *sps) {
  const vf_bd_point *p0 = bd_pt(cs, c, i), *p1 = bd_pt(cs, c, i + 1);
  double y0[BD_M] = {p0->s, p0->theta, log(p0->shear), p0->visc};
  double y1[BD_M] = {p1->s, p1->theta, log(p1->shear), p1->visc};
  int c0 = ts_class(p0->outside);
  double flo = 0, fhi = 1;
  while (fabs(y1[Y_U] - y0[Y_U]) * (fhi - flo) > o->par->ts_tol) {
    double fm = 0.5 * (flo + fhi), ym[BD_M];
    cont_curve2_record r;
    for (int k = 0; k < BD_M; k++) ym[k] = y0[k] + fm * (y1[k] - y0[k]);
    if (bd_trace_correct(o->t, VF_BD_FOLD, ym, -1, 0.0, &r)) break;
    int cm = ts_class(
        outside_kind(o, ym[Y_V], exp(ym[Y_U]), ym[Y_S], ym[Y_TH]));
    if (cm == 0) break; /* undecided: keep the bracket found so far */
    if (cm == c0)
      flo = fm;
    else
      fhi = fm;
  }
  bd_special sp;
  ts_point(o, cs, c, i, 0.5 * (flo + fhi), &sp);
  return bd_specials_add(sps, &sp);
}

/* Outside classes on [ia, ib] (boundary fold points), by integration at
 * the ends and bisection in the index where they differ. */
static int outside_range(const bd_outside *o, bd_curves *cs, size_t c,
                         size_t ia, size_t ib, bd_specials *sps) {
  int ka = ts_class(point_outside(o, cs, c, ia)),
      kb = ts_class(point_outside(o, cs, c, ib));
  if (ib <= ia) return VF_SUCCESS;
  if (ka == kb && ka != 0) { /* same class at both ends: fill in */
    for (size_t i = ia + 1; i < ib; i++)
      bd_pt(cs, c, i)->outside = bd_pt(cs, c, ia)->outside;
    return VF_SUCCESS;
  }
  if (ib == ia + 1)
    return (ka && kb) ? locate_ts(o, cs, c, ia, sps) : VF_SUCCESS;
  size_t im = (ia + ib) / 2;
  int st = outside_range(o, cs, c, ia, im, sps);
  if (st) return st;
  return outside_range(o, cs, c, im, ib, sps);
}

static int outside_curve(const bd_outside *o, bd_curves *cs, size_t c,
                         bd_specials *sps) {
  const vf_bd_curve *cv = &cs->v[c];
  if (cv->kind != VF_BD_FOLD) return VF_SUCCESS;
  size_t i = 0, n = cv->npoints, stride = o->par->outside_stride;
  while (i < n) {
    if (!bd_pt(cs, c, i)->boundary) {
      i++;
      continue;
    }
    size_t j = i;
    while (j + 1 < n && bd_pt(cs, c, j + 1)->boundary) j++;
    /* run [i, j] of boundary points: samples every stride, bisection
     * between samples of different class */
    for (size_t a = i; a < j; a += stride) {
      size_t b = a + stride < j ? a + stride : j;
      int st = outside_range(o, cs, c, a, b, sps);
      if (st) return st;
    }
    if (i == j) point_outside(o, cs, c, i);
    i = j + 1;
  }
  return VF_SUCCESS;
}

int bd_classify_outside(const bd_outside *o, bd_curves *cs,
                        bd_specials *sps) {
  for (size_t c = 0; c < cs->n; c++) {
    int st = outside_curve(o, cs, c, sps);
    if (st) return st;
  }
  return VF_SUCCESS;
}

