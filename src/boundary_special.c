/* boundary_special.c -- layer 2 of the boundary module (boundary_internal.h):
 * the special points of the traced curves: their codim-2 points, their
 * crossings at different fixed points (vesflow/boundary.h "Crossings"),
 * their ends, and the point -> special point index. */
#include <string.h>

#include "boundary_internal.h"

int bd_specials_add(bd_specials *out, const bd_special *s) {
  if (out->n >= out->cap) return VF_ENOMEM;
  out->v[out->n++] = *s;
  return VF_SUCCESS;
}

/* A special point at point i of curve c (not a crossing). */
static void special_at(const bd_curves *cs, int type, size_t c, size_t i,
                       bd_special *s) {
  const vf_bd_point *p = bd_pt(cs, c, i);
  memset(s, 0, sizeof *s);
  s->sp.type = type;
  s->sp.curve = (int)c;
  s->sp.curve2 = -1;
  s->sp.point = (int)i;
  s->sp.visc = p->visc;
  s->sp.shear = p->shear;
  s->sp.alpha = s->sp.alpha2 = p->alpha;
  s->sp.theta = s->sp.theta2 = p->theta;
  s->pos = s->pos2 = (double)i;
}

/* Residual of the crossing system (boundary.h "Crossings") at z = (s1, th1,
 * s2, th2, visc, u). */
static int cross_F(bd_eval *e, vf_bd_kind ka, vf_bd_kind kb,
                   const double *z, double *F) {
  int st = bd_eval_at(e, z[4], z[5]);
  if (st) return st;
  double g = exp(z[5]), f[2];
  for (int c = 0; c < 2; c++) {
    const double *x = z + 2 * c;
    if ((st = vf_model_rhs(e->model, x, f))) return st;
    F[3 * c] = f[0] / g;
    F[3 * c + 1] = f[1] / g;
    if ((st = bd_eval_test_value(e, c == 0 ? ka : kb, x, &F[3 * c + 2])))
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
static int cross_polish(bd_eval *e, const vf_bd_params *par, vf_bd_kind ka,
                        vf_bd_kind kb, double *z) {
  const int n = BD_CROSS_N;
  double F[BD_CROSS_N], Fp[BD_CROSS_N], Fm[BD_CROSS_N],
      A[BD_CROSS_N * BD_CROSS_N];
  for (int it = 0; it < par->cross_maxit; it++) {
    int st = cross_F(e, ka, kb, z, F);
    if (st) return st;
    double res = 0;
    for (int i = 0; i < n; i++) res = fmax(res, fabs(F[i]));
    if (res <= par->cross_tol) return VF_SUCCESS;
    for (int j = 0; j < n; j++) {
      double h = par->cross_fd_step * fmax(1.0, fabs(z[j])), zj = z[j];
      z[j] = zj + h;
      st = cross_F(e, ka, kb, z, Fp);
      z[j] = zj - h;
      if (!st) st = cross_F(e, ka, kb, z, Fm);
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
    if (dz < BD_CROSS_DZ * (1.0 + fabs(z[4]) + fabs(z[5])) &&
        res < BD_CROSS_RES_FACTOR * par->cross_tol)
      return VF_SUCCESS;
  }
  return VF_EMAXITER;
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

static int crossings_pair(bd_eval *e, const vf_bd_params *par,
                          const bd_curves *cs, size_t a, size_t b,
                          bd_specials *out) {
  const vf_bd_curve *ca = &cs->v[a], *cb = &cs->v[b];
  for (size_t i = 0; i + 1 < ca->npoints; i++) {
    size_t j0 = a == b ? i + 3 : 0;
    for (size_t j = j0; j + 1 < cb->npoints; j++) {
      const vf_bd_point *p0 = bd_pt(cs, a, i), *p1 = bd_pt(cs, a, i + 1);
      const vf_bd_point *q0 = bd_pt(cs, b, j), *q1 = bd_pt(cs, b, j + 1);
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
      double same = par->same_point_tol;
      if (fabs(z[0] - z[2]) < same && vf_bdi_theta_dist(z[1], z[3]) < same)
        continue;
      bd_special s;
      memset(&s, 0, sizeof s);
      s.sp.status = cross_polish(e, par, ca->kind, cb->kind, z);
      if (fabs(z[0] - z[2]) < BD_CROSS_MERGED * same &&
          vf_bdi_theta_dist(z[1], z[3]) < BD_CROSS_MERGED * same)
        continue; /* Newton merged the two fixed points: not a crossing */
      s.sp.type = VF_BD_SP_CROSS;
      s.sp.curve = (int)a;
      s.sp.curve2 = (int)b;
      s.sp.point = (int)i;
      s.sp.visc = z[4];
      s.sp.shear = exp(z[5]);
      s.sp.alpha = vf_model_alpha_of_s(e->model, z[0]);
      s.sp.theta = z[1];
      s.sp.alpha2 = vf_model_alpha_of_s(e->model, z[2]);
      s.sp.theta2 = z[3];
      s.pos = (double)i + ta;
      s.pos2 = (double)j + tb;
      int st = bd_specials_add(out, &s);
      if (st) return st;
    }
  }
  return VF_SUCCESS;
}

int bd_find_crossings(bd_eval *e, const vf_bd_params *par,
                      const bd_curves *cs, bd_specials *out) {
  for (size_t a = 0; a < cs->n; a++)
    for (size_t b = a; b < cs->n; b++) {
      if (cs->v[a].kind == VF_BD_TSLINE || cs->v[b].kind == VF_BD_TSLINE)
        continue; /* the crossing system is that of fixed-point curves */
      int st = crossings_pair(e, par, cs, a, b, out);
      if (st) return st;
    }
  return VF_SUCCESS;
}

/* boundary flag just before / after position pos on curve c */
static int flag_changes(const bd_curves *cs, int c, double pos) {
  if (c < 0) return 0;
  const vf_bd_curve *cv = &cs->v[c];
  long ib = (long)floor(pos + BD_POS_FLOOR_EPS), ia = ib + 1;
  if (ib < 0 || ia >= (long)cv->npoints) return 0;
  return bd_pt(cs, (size_t)c, (size_t)ib)->boundary !=
         bd_pt(cs, (size_t)c, (size_t)ia)->boundary;
}

void bd_mark_switches(const bd_curves *cs, bd_specials *sps) {
  for (size_t k = 0; k < sps->n; k++) {
    bd_special *s = &sps->v[k];
    s->sp.boundary_switch = flag_changes(cs, s->sp.curve, s->pos) ||
                            flag_changes(cs, s->sp.curve2, s->pos2);
  }
}

/* The BT point already listed for a curve of the other kind at p, or NULL. */
static bd_special *listed_bt(const bd_curves *cs, bd_specials *out,
                             vf_bd_kind kind, const vf_bd_point *p) {
  for (size_t k = 0; k < out->n; k++) {
    bd_special *o = &out->v[k];
    if (o->sp.type != VF_BD_SP_BT || o->sp.curve2 >= 0 ||
        cs->v[o->sp.curve].kind == kind)
      continue;
    if (fabs(o->sp.visc - p->visc) < BD_BT_SAME * fmax(1.0, fabs(p->visc)) &&
        fabs(log(o->sp.shear / p->shear)) < BD_BT_SAME)
      return o;
  }
  return NULL;
}

int bd_find_codim2(const bd_curves *cs, bd_specials *out) {
  for (size_t c = 0; c < cs->n; c++) {
    const vf_bd_curve *cv = &cs->v[c];
    for (size_t i = 0; i < cv->npoints; i++) {
      int tag = bd_tag(cs, c, i);
      if (tag == TAG_REGULAR) continue;
      /* a BT point is met on a fold and on a Hopf curve: list it once */
      bd_special *o =
          tag == TAG_BT ? listed_bt(cs, out, cv->kind, bd_pt(cs, c, i)) : NULL;
      if (o) {
        o->sp.curve2 = (int)c;
        o->pos2 = (double)i;
        continue;
      }
      bd_special s;
      special_at(cs, tag == TAG_BT     ? VF_BD_SP_BT
                     : tag == TAG_CUSP ? VF_BD_SP_CUSP
                                       : VF_BD_SP_GH,
                 c, i, &s);
      int st = bd_specials_add(out, &s);
      if (st) return st;
    }
  }
  return VF_SUCCESS;
}

int bd_find_ends(const bd_curves *cs, bd_specials *out) {
  for (size_t c = 0; c < cs->n; c++) {
    const vf_bd_curve *cv = &cs->v[c];
    for (int e = 0; e < 2; e++) {
      bd_special s;
      special_at(cs, VF_BD_SP_END, c, e == 0 ? 0 : cv->npoints - 1, &s);
      s.sp.status = cv->status[e];
      int st = bd_specials_add(out, &s);
      if (st) return st;
    }
  }
  return VF_SUCCESS;
}

void bd_mark_points(bd_curves *cs, const bd_specials *sps) {
  for (size_t i = 0; i < cs->npts; i++) cs->pts[i].special = -1;
  for (size_t k = 0; k < sps->n; k++) {
    const vf_bd_special *s = &sps->v[k].sp;
    if (s->type == VF_BD_SP_CROSS || s->type == VF_BD_SP_END) continue;
    if (s->point >= 0 && (size_t)s->point < cs->v[s->curve].npoints)
      bd_pt(cs, (size_t)s->curve, (size_t)s->point)->special = (int)k;
  }
}
