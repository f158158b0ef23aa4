/* boundary_classify.c -- layer 2 of the boundary module
 * (boundary_internal.h): the segments of the traced curves between their
 * special points, each classified at one interior point
 * (vesflow/boundary.h "Classification"). */
#include <stdio.h>
#include <stdlib.h>

#include "boundary_internal.h"

int bd_classify_point(bd_eval *e, double own_tol, vf_bd_kind kind,
                      double visc, double shear, double s, double theta,
                      vf_bd_point *pt) {
  if (!pt || !(shear > 0)) return VF_EINVAL;
  size_t n;
  vf_fixed_point all[VF_FP_MAX_POINTS];
  int st = bd_eval_find_all(e, visc, log(shear), all, &n);
  if (st) return st;
  int others = 0;
  for (size_t k = 0; k < n; k++) {
    const vf_fixed_point *f = &all[k];
    if (hypot(f->s - s, vf_bdi_theta_dist(f->theta, theta)) <= own_tol)
      continue;
    if (f->stable) others++;
  }
  double J[4], x[2] = {s, theta};
  if ((st = vf_model_jac(e->model, x, J))) return st;
  /* the bifurcating point is stable on one side: a stable node meets a
   * saddle (fold with tr J < 0), or a focus changes stability (det > 0) */
  int stable_side =
      kind == VF_BD_FOLD ? (J[0] + J[3] < 0) : (vf_bdi_det2(J) > 0);
  pt->n_other_stable = others;
  pt->boundary = stable_side && others == 0;
  pt->bistable_edge = stable_side && others >= 1;
  return VF_SUCCESS;
}

static int point_label(const vf_bd_params *par, const vf_bd_point *p) {
  if (p->kind == VF_BD_FOLD) {
    if (!p->boundary) return VF_BD_LABEL_SN_INNER;
    return p->theta >= -par->theta0_tol ? VF_BD_LABEL_SN_THETA0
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

/* The positions at which curve c is cut (its special points other than
 * its ends, between -0.5 and npoints - 0.5), sorted; their count. */
static size_t curve_cuts(const bd_curves *cs, const bd_specials *sps,
                         size_t c, double *cuts) {
  size_t nc = 0;
  cuts[nc++] = -0.5;
  for (size_t k = 0; k < sps->n; k++) {
    const bd_special *s = &sps->v[k];
    if (s->sp.type == VF_BD_SP_END) continue;
    if (s->sp.curve == (int)c) cuts[nc++] = s->pos;
    if (s->sp.curve2 == (int)c) cuts[nc++] = s->pos2;
  }
  cuts[nc++] = (double)cs->v[c].npoints - 0.5;
  qsort(cuts, nc, sizeof(double), cmp_double);
  return nc;
}

/* The representative of the segment (pa, pb) of curve c: a stored point
 * strictly inside, nearest the middle, else the chord midpoint. */
static void segment_rep(const bd_curves *cs, size_t c, double pa, double pb,
                        vf_bd_point *rep) {
  long n = (long)cs->v[c].npoints;
  double mid = 0.5 * (pa + pb);
  long i0 = (long)floor(mid), i1 = i0 + 1, ir = (long)floor(mid + 0.5);
  if ((double)ir > pa && (double)ir < pb && ir >= 0 && ir < n) {
    *rep = *bd_pt(cs, c, (size_t)ir);
    return;
  }
  if (i0 < 0) i0 = 0;
  if (i1 >= n) i1 = n - 1;
  const vf_bd_point *p0 = bd_pt(cs, c, (size_t)i0),
                    *p1 = bd_pt(cs, c, (size_t)i1);
  double f = mid - (double)i0;
  rep->s = p0->s + f * (p1->s - p0->s);
  rep->theta = p0->theta + f * (p1->theta - p0->theta);
  rep->visc = p0->visc + f * (p1->visc - p0->visc);
  rep->shear = exp(log(p0->shear) + f * (log(p1->shear) - log(p0->shear)));
}

/* The classification of rep on the points of curve c in (pa, pb]. */
static void apply_segment(const vf_bd_params *par, bd_curves *cs, size_t c,
                          double pa, double pb, const vf_bd_point *rep) {
  for (size_t i = 0; i < cs->v[c].npoints; i++) {
    if (!((double)i > pa && (double)i <= pb)) continue;
    vf_bd_point *p = bd_pt(cs, c, i);
    p->n_other_stable = rep->n_other_stable;
    p->boundary = rep->boundary;
    p->bistable_edge = rep->bistable_edge;
    if (p->kind == VF_BD_HOPF && !(p->det > 0))
      p->boundary = p->bistable_edge = 0; /* neutral saddle */
    if (p->kind == VF_BD_FOLD && !(p->trace < 0))
      p->boundary = p->bistable_edge = 0; /* unstable node */
    p->label = point_label(par, p);
  }
}

int bd_classify_curves(bd_eval *e, const vf_bd_params *par, bd_curves *cs,
                       const bd_specials *sps, double *cuts, char *msg,
                       size_t msglen) {
  for (size_t c = 0; c < cs->n; c++) {
    if (cs->v[c].kind == VF_BD_TSLINE) continue; /* not a fixed-point curve */
    size_t nc = curve_cuts(cs, sps, c, cuts);
    for (size_t q = 0; q + 1 < nc; q++) {
      double pa = cuts[q], pb = cuts[q + 1];
      if (pb - pa < BD_POS_EPS) continue;
      vf_bd_point rep;
      segment_rep(cs, c, pa, pb, &rep);
      int st = bd_classify_point(e, par->own_tol, cs->v[c].kind, rep.visc,
                                 rep.shear, rep.s, rep.theta, &rep);
      if (st) {
        snprintf(msg, msglen,
                 "classification of curve %zu at visc %g, shear %g: %s", c,
                 rep.visc, rep.shear, vf_strerror(st));
        return st;
      }
      apply_segment(par, cs, c, pa, pb, &rep);
    }
  }
  return VF_SUCCESS;
}
