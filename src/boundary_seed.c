/* boundary_seed.c -- layer 1 of the boundary module (boundary_internal.h):
 * seeds of the curves on one seed line (vesflow/boundary.h "Seeds"), from
 * the closed-form fixed-point manifold at fixed shear, or from the
 * all-fixed-points finder scanned in viscosity. */
#include <string.h>

#include "boundary_internal.h"

/* What a seed search of one line reads and writes. */
typedef struct {
  bd_eval *e;
  const vf_bd_params *par;
  int line;
  double u;          /* ln shear of the line */
  bd_seed_list *out;
} line_ctx;

static int add_seed(const line_ctx *L, vf_bd_kind kind, double s, double th,
                    double v) {
  if (L->out->n >= L->out->cap) return VF_ENOMEM;
  bd_seed *sd = &L->out->v[L->out->n++];
  sd->kind = kind;
  sd->line = L->line;
  sd->y[Y_S] = s;
  sd->y[Y_TH] = th;
  sd->y[Y_V] = v;
  sd->y[Y_U] = L->u;
  sd->traced = 0;
  return VF_SUCCESS;
}

/* A change of the fixed-point count between vlo (count nlo) and vhi:
 * bisect on the count, then seed at the closest pair on the side with more
 * fixed points (the two that merge). */
static int seed_fold(const line_ctx *L, double vlo, size_t nlo, double vhi) {
  double u = L->u;
  size_t n;
  int st;
  vf_fixed_point flo[VF_FP_MAX_POINTS], fhi[VF_FP_MAX_POINTS];
  while (vhi - vlo > L->par->bisect_tol * fmax(1.0, fabs(vhi))) {
    double vm = 0.5 * (vlo + vhi);
    if ((st = bd_eval_find_all(L->e, vm, u, fhi, &n))) return st;
    if (n == nlo)
      vlo = vm;
    else
      vhi = vm;
  }
  size_t nh;
  if ((st = bd_eval_find_all(L->e, vlo, u, flo, &n)) ||
      (st = bd_eval_find_all(L->e, vhi, u, fhi, &nh)))
    return st;
  const vf_fixed_point *f = n > nh ? flo : fhi;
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
  return add_seed(L, VF_BD_FOLD, 0.5 * (f[bi].s + f[bi + 1].s),
                  0.5 * (f[bi].theta + f[bi + 1].theta), v);
}

/* Fixed point k changes trace sign between vlo and vhi with det > 0:
 * bisect on the trace sign, following the fixed point by Newton. */
static int seed_hopf(const line_ctx *L, double vlo, double vhi,
                     const vf_fixed_point *flo) {
  double u = L->u, y[2] = {flo->s, flo->theta};
  double tlo = flo->trace;
  vf_fixed_point fp;
  int st;
  while (vhi - vlo > L->par->bisect_tol * fmax(1.0, fabs(vhi))) {
    double vm = 0.5 * (vlo + vhi);
    if ((st = bd_eval_at(L->e, vm, u))) return st;
    if ((st = vf_fp_polish(L->e->fpw, L->e->model, y, &fp))) return VF_SUCCESS;
    y[0] = fp.s;
    y[1] = fp.theta;
    if ((fp.trace > 0) == (tlo > 0))
      vlo = vm;
    else
      vhi = vm;
  }
  return add_seed(L, VF_BD_HOPF, y[0], y[1], 0.5 * (vlo + vhi));
}

/* Match fixed points of two neighbouring samples by order in alpha (same
 * count): a trace sign change with det > 0 at both is a Hopf bracket. */
static int scan_finder(const line_ctx *L) {
  const vf_bd_params *par = L->par;
  size_t M = par->seed_samples, nprev = 0, n;
  double vprev = 0;
  vf_fixed_point prev[VF_FP_MAX_POINTS];
  int st;
  for (size_t j = 0; j < M; j++) {
    double v = par->visc_lo +
               (par->visc_hi - par->visc_lo) * (double)j / (double)(M - 1);
    vf_fixed_point cur[VF_FP_MAX_POINTS];
    if ((st = bd_eval_find_all(L->e, v, L->u, cur, &n))) return st;
    if (j > 0 && n != nprev) {
      if ((st = seed_fold(L, vprev, nprev, v))) return st;
    } else if (j > 0) {
      for (size_t k = 0; k < n; k++)
        if (prev[k].det > 0 && cur[k].det > 0 &&
            (prev[k].trace > 0) != (cur[k].trace > 0))
          if ((st = seed_hopf(L, vprev, v, &prev[k]))) return st;
    }
    memcpy(prev, cur, n * sizeof *cur);
    nprev = n;
    vprev = v;
  }
  return VF_SUCCESS;
}

/* The sample's fixed point (s, th) at viscosity v: its J there, or ok = 2
 * if the model refuses v. */
static void sample_at(bd_eval *e, double s, double th, double v, double u,
                      bd_msample *m) {
  m->th = th;
  m->v = v;
  m->ok = 2;
  double J[4], x[2] = {s, th};
  if (bd_eval_at(e, v, u) || vf_model_jac(e->model, x, J)) return;
  m->tr = J[0] + J[3];
  m->det = vf_bdi_det2(J);
  m->ok = 1;
}

/* The fixed point at shape s on the shear line u, if any (docs/model.md section
 * 5): sin 2theta = c F'(alpha) / shear with c = 3 / (16 pi V*) and
 * F' = -(dF/ds) / (2s) (the model level's dF/ds, model.h) does not involve
 * the viscosities, and cos 2theta = 1/B fixes the plane's viscosity
 * (vf_model_visc_for_B: B = b1 + b2 / D solved for D = 1 + f2 (eta_in - 1)
 * + f2 f3 eta_mb on the ellipsoid, docs/model.md section 4). */
static void manifold_sample(bd_eval *e, double s, double u, bd_msample *m) {
  const vf_model *md = e->model;
  memset(m, 0, sizeof *m);
  m->s = s;
  double c = 3.0 / (16.0 * BD_PI * e->base.vstar), a = vf_model_alpha_of_s(md, s), v;
  double sin2t = c * (-0.5 * vf_model_bending_ds(md, s) / s) / exp(u);
  if (!(fabs(sin2t) < 1.0) || !(a > 0) || !(s > 0)) return;
  double th = 0.5 * asin(sin2t);
  if (vf_model_visc_for_B(md, s, 1.0 / cos(2.0 * th), e->vid, &v)) return;
  sample_at(e, s, th, v, u, m);
}

/* Is the change between two neighbouring samples too large to resolve a
 * fold or Hopf point between them? */
static int needs_refine(const vf_bd_params *par, const bd_msample *a,
                        const bd_msample *b) {
  if (a->ok != b->ok) return 1; /* edge of the manifold or of the domain */
  if (a->ok == 0) return 0;
  double range = par->visc_hi - par->visc_lo;
  double lo = par->visc_lo - range, hi = par->visc_hi + range;
  int near = (a->v >= lo && a->v <= hi) || (b->v >= lo && b->v <= hi);
  if (fabs(a->th - b->th) > par->manifold_dtheta) return 1;
  return near && fabs(a->v - b->v) > par->manifold_dvisc * range;
}

/* Append samples strictly between a and b (bisection where needed), then
 * b itself.  Depth-limited: BD_MANIFOLD_DEPTH bisections, intervals not
 * narrower than BD_MANIFOLD_DS s_max. */
static void refine(const line_ctx *L, bd_manifold *ms, const bd_msample *a,
                   const bd_msample *b, int depth) {
  if (depth < BD_MANIFOLD_DEPTH && b->s - a->s > BD_MANIFOLD_DS * L->e->s_max &&
      needs_refine(L->par, a, b) && ms->n + 2 < ms->cap) {
    bd_msample m;
    manifold_sample(L->e, 0.5 * (a->s + b->s), L->u, &m);
    refine(L, ms, a, &m, depth + 1);
    bd_msample mm = ms->v[ms->n - 1]; /* == m (copied: ms may be reused) */
    refine(L, ms, &mm, b, depth + 1);
    return;
  }
  if (ms->n < ms->cap) ms->v[ms->n++] = *b;
}

static int in_box(const vf_bd_params *par, double v) {
  return v >= par->visc_lo && v <= par->visc_hi;
}

/* Seeds of one shear line from the manifold: folds at the extrema of the
 * viscosity along s (det J = 0 there: J x'(s) = -f_visc visc'(s)), Hopf
 * points at sign changes of tr J with det J > 0. */
static void sample_manifold(const line_ctx *L, bd_manifold *ms) {
  double s_hi = L->par->s_edge_frac * L->e->s_max;
  size_t N = L->par->seed_samples;
  bd_msample prev, cur;
  ms->n = 0;
  manifold_sample(L->e, BD_MANIFOLD_S0 * L->e->s_max, L->u, &prev);
  ms->v[ms->n++] = prev;
  for (size_t k = 1; k <= N; k++) {
    manifold_sample(L->e, s_hi * (double)k / (double)N, L->u, &cur);
    bd_msample a = ms->v[ms->n - 1];
    refine(L, ms, &a, &cur, 0);
  }
}

static int scan_manifold(const line_ctx *L, bd_manifold *ms) {
  sample_manifold(L, ms);
  int st;
  for (size_t i = 1; i < ms->n; i++) {
    const bd_msample *a = &ms->v[i - 1], *b = &ms->v[i];
    if (a->ok != 1 || b->ok != 1) continue;
    if (i + 1 < ms->n && ms->v[i + 1].ok == 1) {
      const bd_msample *c = &ms->v[i + 1];
      if ((b->v - a->v) * (c->v - b->v) < 0 && in_box(L->par, b->v))
        if ((st = add_seed(L, VF_BD_FOLD, b->s, b->th, b->v))) return st;
    }
    if ((a->tr > 0) != (b->tr > 0) && a->det > 0 && b->det > 0) {
      double f = a->tr / (a->tr - b->tr);
      double v = a->v + f * (b->v - a->v);
      if (in_box(L->par, v) &&
          (st = add_seed(L, VF_BD_HOPF, a->s + f * (b->s - a->s),
                         a->th + f * (b->th - a->th), v)))
        return st;
    }
  }
  return VF_SUCCESS;
}

int bd_seed_line(bd_eval *e, const vf_bd_params *par, int line, double u,
                 bd_manifold *ms, bd_seed_list *out) {
  line_ctx L = {e, par, line, u, out};
  return par->seed_method == VF_BD_SEED_FINDER ? scan_finder(&L)
                                               : scan_manifold(&L, ms);
}
