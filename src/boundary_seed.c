/* boundary_seed.c -- seeds of the boundary curves on the seed lines
 * (vesflow/boundary.h "Seeds"): the closed-form fixed-point manifold at
 * fixed shear, or the all-fixed-points finder scanned in viscosity. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "cont/cont_status.h"
#include "vesflow/status.h"

/* ---- seeds ------------------------------------------------------------- */
/* All fixed points at (v, shear) into out (sorted by alpha); count in *n. */
int vf_bdi_find_all(vf_bd_workspace *w, double v, double u, vf_fixed_point *out,
                    size_t *n) {
  int st = vf_bdi_set_vu(w, v, u);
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
    if ((st = vf_bdi_find_all(w, vm, u, w->fp2, &n))) return st;
    if (n == nlo)
      vlo = vm;
    else
      vhi = vm;
  }
  size_t nh;
  if ((st = vf_bdi_find_all(w, vlo, u, w->fp, &n)) ||
      (st = vf_bdi_find_all(w, vhi, u, w->fp2, &nh)))
    return st;
  const vf_fixed_point *f = n > nh ? w->fp : w->fp2;
  size_t nf = n > nh ? n : nh;
  double v = n > nh ? vlo : vhi, best = INFINITY;
  size_t bi = 0;
  for (size_t i = 0; i + 1 < nf; i++) {
    double d = hypot(f[i].s - f[i + 1].s, f[i].theta - f[i + 1].theta);
    if (d < best) {
      best = d;
      bi = i;
    }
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
    if ((st = vf_bdi_set_vu(w, vm, u))) return st;
    if ((st = vf_fp_polish(w->fpw, w->model, y, &fp))) return VF_SUCCESS;
    y[0] = fp.s;
    y[1] = fp.theta;
    if ((fp.trace > 0) == (tlo > 0))
      vlo = vm;
    else
      vhi = vm;
  }
  return add_seed(w, VF_BD_HOPF, line, y[0], y[1], 0.5 * (vlo + vhi));
}

/* Match fixed points of two neighbouring samples by order in alpha (same
 * count): a trace sign change with det > 0 at both is a Hopf bracket. */
int vf_bdi_scan_finder(vf_bd_workspace *w, int line) {
  size_t M = w->par.seed_samples, nprev = 0, n;
  double u = w->lines[line], vprev = 0;
  vf_fixed_point prev[VF_FP_MAX_POINTS];
  int st;
  for (size_t j = 0; j < M; j++) {
    double v = w->par.visc_lo +
               (w->par.visc_hi - w->par.visc_lo) * (double)j / (double)(M - 1);
    if ((st = vf_bdi_find_all(w, v, u, w->fp, &n))) return st;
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

/* The fixed point at shape s on the shear line u, if any (docs/model.md section
 * 5): sin 2theta = c F'(alpha) / shear with c = 3 / (16 pi V*) does not
 * involve the viscosities, and cos 2theta = 1/B with B = b1 + b2 / D
 * (docs/model.md section 4, b1 = f0 f1, b2 = f0 / f1) fixes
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
  if (vf_bdi_set_vu(w, v, u) || vf_model_jac(w->model, x, J)) return;
  m->tr = J[0] + J[3];
  m->det = vf_bdi_det2(J);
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
int vf_bdi_scan_manifold(vf_bd_workspace *w, int line) {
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
