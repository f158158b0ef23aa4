/* boundary_classify.c -- crossings of the boundary curves, classification
 * of their segments, special points and the attractor just outside the
 * saddle-node boundary (vesflow/boundary.h "Crossings", "Classification"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "cont/cont_status.h"
#include "vesflow/status.h"

/* ---- crossings ---------------------------------------------------------- */
/* Residual of the crossing system (boundary.h "Crossings") at z = (s1, th1,
 * s2, th2, visc, u). */
static int cross_F(vf_bd_workspace *w, vf_bd_kind ka, vf_bd_kind kb,
                   const double *z, double *F) {
  int st = vf_bdi_set_vu(w, z[4], z[5]);
  if (st) return st;
  double g = exp(z[5]), f[2];
  for (int c = 0; c < 2; c++) {
    const double *x = z + 2 * c;
    if ((st = vf_model_rhs(w->model, x, f))) return st;
    F[3 * c] = f[0] / g;
    F[3 * c + 1] = f[1] / g;
    if ((st = vf_bdi_test_value(w, c == 0 ? ka : kb, x, &F[3 * c + 2])))
      return st;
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
  double F[BD_CROSS_N], Fp[BD_CROSS_N], Fm[BD_CROSS_N],
      A[BD_CROSS_N * BD_CROSS_N];
  for (int it = 0; it < w->par.cross_maxit; it++) {
    int st = cross_F(w, ka, kb, z, F);
    if (st) return st;
    double res = 0;
    for (int i = 0; i < n; i++) res = fmax(res, fabs(F[i]));
    if (res <= w->par.cross_tol) return VF_SUCCESS;
    for (int j = 0; j < n; j++) {
      double h = w->par.cross_fd_step * fmax(1.0, fabs(z[j])), zj = z[j];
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
    if (dz < 1e-14 * (1.0 + fabs(z[4]) + fabs(z[5])) &&
        res < 1e3 * w->par.cross_tol)
      return VF_SUCCESS;
  }
  return VF_EMAXITER;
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
      const vf_bd_point *p0 = vf_bdi_cpt(w, a, i),
                        *p1 = vf_bdi_cpt(w, a, i + 1);
      const vf_bd_point *q0 = vf_bdi_cpt(w, b, j),
                        *q1 = vf_bdi_cpt(w, b, j + 1);
      double ta, tb;
      if (!seg_cross(p0, p1, q0, q1, &ta, &tb)) continue;
      double z[BD_CROSS_N] = {p0->s + ta * (p1->s - p0->s),
                              p0->theta + ta * (p1->theta - p0->theta),
                              q0->s + tb * (q1->s - q0->s),
                              q0->theta + tb * (q1->theta - q0->theta),
                              p0->visc + ta * (p1->visc - p0->visc),
                              log(p0->shear) +
                                  ta * (log(p1->shear) - log(p0->shear))};
      /* the same fixed point on both: a tangency (BT) or a revisit, not a
       * crossing of two different fixed points */
      double same = w->par.same_point_tol;
      if (fabs(z[0] - z[2]) < same && vf_bdi_theta_dist(z[1], z[3]) < same)
        continue;
      bd_special s;
      memset(&s, 0, sizeof s);
      s.sp.status = cross_polish(w, ca->kind, cb->kind, z);
      if (fabs(z[0] - z[2]) < 1e-3 * same &&
          vf_bdi_theta_dist(z[1], z[3]) < 1e-3 * same)
        continue; /* Newton merged the two fixed points: not a crossing */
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
  int st = vf_bdi_find_all(w, visc, log(shear), w->fp2, &n);
  if (st) return st;
  int others = 0;
  for (size_t k = 0; k < n; k++) {
    const vf_fixed_point *f = &w->fp2[k];
    if (hypot(f->s - s, vf_bdi_theta_dist(f->theta, theta)) <= w->par.own_tol)
      continue;
    if (f->stable) others++;
  }
  double J[4], x[2] = {s, theta};
  if ((st = vf_model_jac(w->model, x, J))) return st;
  /* the bifurcating point is stable on one side: a stable node meets a
   * saddle (fold with tr J < 0), or a focus changes stability (det > 0) */
  int stable_side =
      kind == VF_BD_FOLD ? (J[0] + J[3] < 0) : (vf_bdi_det2(J) > 0);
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
      const vf_bd_point *p = vf_bdi_cpt(w, c, (size_t)ir);
      s = p->s;
      th = p->theta;
      v = p->visc;
      g = p->shear;
    } else {
      if (i0 < 0) i0 = 0;
      if (i1 >= (long)cv->npoints) i1 = (long)cv->npoints - 1;
      const vf_bd_point *p0 = vf_bdi_cpt(w, c, (size_t)i0),
                        *p1 = vf_bdi_cpt(w, c, (size_t)i1);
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
               "classification of curve %zu at visc %g, shear %g: %s", c, v, g,
               vf_strerror(st));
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
  return vf_bdi_cpt(w, (size_t)c, (size_t)ib)->boundary !=
         vf_bdi_cpt(w, (size_t)c, (size_t)ia)->boundary;
}

static int codim2_specials(vf_bd_workspace *w) {
  for (size_t c = 0; c < w->ncurves; c++) {
    const vf_bd_curve *cv = &w->curves[c];
    for (size_t i = 0; i < cv->npoints; i++) {
      int tag = w->tags[cv->first + i];
      if (tag == TAG_REGULAR) continue;
      const vf_bd_point *p = vf_bdi_cpt(w, c, i);
      bd_special s;
      memset(&s, 0, sizeof s);
      s.sp.type = tag == TAG_BT     ? VF_BD_SP_BT
                  : tag == TAG_CUSP ? VF_BD_SP_CUSP
                                    : VF_BD_SP_GH;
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
      const vf_bd_point *p = vf_bdi_cpt(w, c, i);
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
  if (kind == VF_ATTR_SWINGING_RESET || kind == VF_ATTR_SWINGING_SMOOTH)
    return 2;
  return 0;
}

/* Integrate from the fold point (the ghost of the vanished pair) at the
 * viscosity just outside: the side where the finder sees fewer fixed
 * points.  Returns the attractor kind (VF_ATTR_UNDECIDED on failure). */
static int outside_kind(vf_bd_workspace *w, double v, double g, double s,
                        double th) {
  double dv = w->par.outside_dvisc * fmax(1.0, fabs(v));
  size_t np, nm;
  if (vf_bdi_find_all(w, v + dv, log(g), w->fp2, &np) ||
      vf_bdi_find_all(w, fmax(v - dv, 0.0), log(g), w->fp2, &nm) || np == nm)
    return VF_ATTR_UNDECIDED;
  double vout = np < nm ? v + dv : fmax(v - dv, 0.0);
  if (vf_bdi_set_vu(w, vout, log(g))) return VF_ATTR_UNDECIDED;
  vf_attractor a;
  if (vf_classify(w->cw, vf_model_alpha_of_s(w->model, s), th, &a) !=
      VF_SUCCESS)
    return VF_ATTR_UNDECIDED;
  return a.kind;
}

static int point_outside(vf_bd_workspace *w, size_t c, size_t i) {
  vf_bd_point *p = &w->pts[w->curves[c].first + i];
  if (p->outside < 0)
    p->outside = outside_kind(w, p->visc, p->shear, p->s, p->theta);
  return p->outside;
}

/* Between neighbouring points i, i+1 whose outside classes differ: bisect
 * along the chord (points corrected onto the fold curve by the engine) to ts_tol in
 * ln shear and record a TS point. */
static int locate_ts(vf_bd_workspace *w, size_t c, size_t i) {
  const vf_bd_point *p0 = vf_bdi_cpt(w, c, i), *p1 = vf_bdi_cpt(w, c, i + 1);
  double y0[BD_M] = {p0->s, p0->theta, p0->visc, log(p0->shear)};
  double y1[BD_M] = {p1->s, p1->theta, p1->visc, log(p1->shear)};
  int c0 = ts_class(p0->outside);
  double flo = 0, fhi = 1, y[BD_M];
  memcpy(y, y0, sizeof y);
  while (fabs(y1[Y_U] - y0[Y_U]) * (fhi - flo) > w->par.ts_tol) {
    double fm = 0.5 * (flo + fhi), ym[BD_M];
    cont_curve2_record r;
    for (int k = 0; k < BD_M; k++) ym[k] = y0[k] + fm * (y1[k] - y0[k]);
    if (vf_bdi_correct(w, VF_BD_FOLD, ym, &r)) break;
    int cm =
        ts_class(outside_kind(w, ym[Y_V], exp(ym[Y_U]), ym[Y_S], ym[Y_TH]));
    if (cm == 0) break; /* undecided: keep the bracket found so far */
    if (cm == c0)
      flo = fm;
    else
      fhi = fm;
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
  int ka = ts_class(point_outside(w, c, ia)),
      kb = ts_class(point_outside(w, c, ib));
  if (ib <= ia) return VF_SUCCESS;
  if (ka == kb && ka != 0) { /* same class at both ends: fill in */
    for (size_t i = ia + 1; i < ib; i++)
      w->pts[w->curves[c].first + i].outside =
          w->pts[w->curves[c].first + ia].outside;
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
    if (!vf_bdi_cpt(w, c, i)->boundary) {
      i++;
      continue;
    }
    size_t j = i;
    while (j + 1 < n && vf_bdi_cpt(w, c, j + 1)->boundary) j++;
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
