/* shape_table.c -- Chebyshev tables of the fixed-V* family in s
 * (docs/model.md sections 2-4; layout documented in shape_table.h). */
#include "vesflow/shape_table.h"

#include <math.h>
#include <stdlib.h>

#include "chebyshev_internal.h"
#include "geometry_internal.h"
#include "vesflow/geometry.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/status.h"

/* Series of the full evaluation, interleaved [k * NS + i]. */
enum { S_F, S_Q, S_F2, S_F3D, S_F3F, S_FS, S_FSS, S_F2S, S_F3DS, S_F3FS, NS };
/* Fast blocks: value block (dF/ds, f2, f3) and derivative block. */
enum { FAST_VAL = 4, FAST_ALL = 8 };

/* The interpolation interval is [-s_hi, s_hi], s_hi = sqrt(1 + EXT) s_max,
 * i.e. alpha down to -EXT alpha_max (a1 and a2 swapped, still a smooth
 * ellipsoid family): the physical ends s = +-s_max are then interior points
 * where differentiated Chebyshev series keep their accuracy (at an interval
 * end the error of the derivative grows like nodes^2). */
#define EXT 0.25

struct vf_shape_table {
  vf_family fam;
  double s_hi;       /* half-width of the interpolation interval */
  size_t n;          /* number of nodes = series length */
  double tail;       /* truncation estimate of the F series */
  double s_prolate;
  size_t quad_u, quad_v; /* surface rule used for the samples */
  double *all;       /* n * NS */
  double *fast[2];   /* per reading (0 dev, 1 full): n * FAST_ALL, the even-
                        coefficient rows then the odd ones; lanes dF/ds, f2,
                        f3, d2F/ds2, df2/ds, df3/ds, 0, 0 */
};

void vf_table_params_default(vf_table_params *tp) {
  tp->nodes = 0;
  tp->tail_tol = 1e-14;
  tp->quad_u = 96;
  tp->quad_v = 96;
  tp->quad_tol = 1e-13;
  tp->root_tol = 1e-15;
  tp->root_maxiter = 200;
}

static int params_ok(const vf_table_params *tp) {
  int auto_ok = tp->nodes == 0 && tp->tail_tol >= 1e-16 && tp->tail_tol <= 1e-4;
  int fixed_ok = tp->nodes >= 8 && tp->nodes <= 512 && tp->nodes % 2 == 0;
  return (auto_ok || fixed_ok) &&
         tp->quad_u >= 8 && tp->quad_u <= VF_TABLE_QUAD_MAX && tp->quad_v >= 8 &&
         tp->quad_v <= VF_TABLE_QUAD_MAX && tp->quad_tol >= 0.0 && tp->quad_tol <= 1e-6 && tp->root_tol >= 1e-16 && tp->root_tol <= 1e-6 &&
         tp->root_maxiter >= 10 && tp->root_maxiter <= 100000;
}

void vf_shape_table_free(vf_shape_table *t) {
  if (!t) return;
  free(t->all);
  free(t->fast[0]);
  free(t->fast[1]);
  free(t);
}

/* The five primary quantities F, q, f2, f3dev, f3full at s (docs/model.md
 * sections 3-4) with the quadrature w. */
static int sample_point(const vf_family *fam, const vf_surface_quad *w, double s,
                        double out[5]) {
  double p, q;
  vf_surface_integrals si;
  vf_ks_coeffs ks;
  int st = vf__family_axes_ext(fam, s, &p, &q);
  if (!st) st = vf_surface_quad_eval(w, 1.0, p, q, &si);
  if (!st) st = vf_ks_coeffs_from_integrals(1.0, p, q, &si, &ks);
  if (st) return st;
  out[0] = si.F;
  out[1] = q;
  out[2] = ks.f2;
  out[3] = ks.f3dev;
  out[4] = ks.f3full;
  return VF_SUCCESS;
}

/* Largest relative difference of the primary quantities at both ends of
 * the interpolation interval (the most deformed shapes of the table: the
 * flattest at s = +s_hi, the needle of the upper root at s = -s_hi) between
 * the rules wa and wb. */
static int quad_difference(const vf_family *fam, double s_hi, const vf_surface_quad *wa,
                           const vf_surface_quad *wb, double *diff) {
  *diff = 0.0;
  for (int end = -1; end <= 1; end += 2) {
    double a[5], b[5];
    int st = sample_point(fam, wa, end * s_hi, a);
    if (!st) st = sample_point(fam, wb, end * s_hi, b);
    if (st) return st;
    for (int i = 0; i < 5; i++) *diff = fmax(*diff, fabs(a[i] - b[i]) / fmax(1.0, fabs(b[i])));
  }
  return VF_SUCCESS;
}

/* The quadrature order actually used (vf_table_params quad_tol): from
 * (quad_u, quad_v), raised by QUAD_GROWTH until one more raise changes no
 * primary quantity at the interval ends by more than quad_tol.  Small V*
 * need it: the needles of the upper root near s = -s_hi are under-resolved
 * by the default 96 x 96 rule below V* ~ 0.5. */
#define QUAD_GROWTH 1.5
static int choose_quadrature(const vf_family *fam, double s_hi, const vf_table_params *tp,
                             size_t *nu, size_t *nv) {
  *nu = tp->quad_u;
  *nv = tp->quad_v;
  if (tp->quad_tol == 0.0) return VF_SUCCESS;
  for (;;) {
    size_t mu = (size_t)(QUAD_GROWTH * (double)*nu), mv = (size_t)(QUAD_GROWTH * (double)*nv);
    if (mu > VF_TABLE_QUAD_MAX || mv > VF_TABLE_QUAD_MAX) return VF_EFAILED;
    int st;
    double diff = 0.0;
    vf_surface_quad *wa = vf_surface_quad_alloc(*nu, *nv, &st);
    vf_surface_quad *wb = wa ? vf_surface_quad_alloc(mu, mv, &st) : NULL;
    if (wb) st = quad_difference(fam, s_hi, wa, wb, &diff);
    vf_surface_quad_free(wa);
    vf_surface_quad_free(wb);
    if (st) return st;
    if (diff <= tp->quad_tol) return VF_SUCCESS;
    *nu = mu;
    *nv = mv;
  }
}

/* Sample the five primary quantities at the Chebyshev nodes (columns of vals,
 * vals[i * n + j] = quantity i at node j). */
static int sample_nodes(vf_shape_table *t, double *vals) {
  int st;
  size_t n = t->n;
  vf_surface_quad *w = vf_surface_quad_alloc(t->quad_u, t->quad_v, &st);
  if (!w) return st;
  double *x = malloc(n * sizeof(double));
  if (!x) { vf_surface_quad_free(w); return VF_ENOMEM; }
  vf__cheb_nodes(n, x);
  for (size_t j = 0; j < n && st == VF_SUCCESS; j++) {
    double v[5];
    st = sample_point(&t->fam, w, t->s_hi * x[j], v);
    for (int i = 0; i < 5 && st == VF_SUCCESS; i++) vals[(size_t)i * n + j] = v[i];
  }
  free(x);
  vf_surface_quad_free(w);
  return st;
}

/* Coefficients from samples, derivative series, and the interleaved blocks. */
static void build_series(vf_shape_table *t, const double *vals, double *work) {
  size_t n = t->n;
  double *a = work, *da = work + n, inv = 1.0 / t->s_hi;
  const int prim[5] = {S_F, S_Q, S_F2, S_F3D, S_F3F};
  for (int i = 0; i < 5; i++) {
    vf__cheb_coeffs(n, vals + (size_t)i * n, a);
    for (size_t k = 0; k < n; k++) t->all[k * NS + prim[i]] = a[k];
  }
  /* d/ds of F, F_s, f2, f3d, f3f (d/ds = (1/s_hi) d/dx) */
  const int from[5] = {S_F, S_FS, S_F2, S_F3D, S_F3F};
  const int to[5] = {S_FS, S_FSS, S_F2S, S_F3DS, S_F3FS};
  for (int i = 0; i < 5; i++) {
    for (size_t k = 0; k < n; k++) a[k] = t->all[k * NS + from[i]];
    vf__cheb_deriv(n, a, inv, da);
    for (size_t k = 0; k < n; k++) t->all[k * NS + to[i]] = da[k];
  }
  /* Fast blocks split by parity (n is even): row j of the even block holds
   * a_{2j}, row j of the odd block a_{2j+1}, see eval_split(). */
  size_t half = n / 2;
  for (int r = 0; r < 2; r++) {
    int f3 = r ? S_F3F : S_F3D, f3s = r ? S_F3FS : S_F3DS;
    const int src[6] = {S_FS, S_F2, f3, S_FSS, S_F2S, f3s};
    double *even = t->fast[r], *odd = t->fast[r] + half * FAST_ALL;
    for (size_t j = 0; j < half; j++) {
      for (int i = 0; i < 6; i++) {
        even[j * FAST_ALL + i] = t->all[(2 * j) * NS + src[i]];
        odd[j * FAST_ALL + i] = t->all[(2 * j + 1) * NS + src[i]];
      }
      even[j * FAST_ALL + 6] = even[j * FAST_ALL + 7] = 0;
      odd[j * FAST_ALL + 6] = odd[j * FAST_ALL + 7] = 0;
    }
  }
  double c0 = fabs(t->all[S_F]), tail = 0;
  for (size_t k = n - 4; k < n; k++) tail = fmax(tail, fabs(t->all[k * NS + S_F]));
  t->tail = tail / c0;
}

/* The half-width of the interpolation interval (see EXT). */
static double interval_half_width(const vf_family *fam) { return sqrt(1.0 + EXT) * fam->s_max; }

/* Build a table with n nodes on an initialised family, sampled with the
 * nu x nv surface rule. */
static vf_shape_table *build_with_nodes(const vf_family *fam, size_t n, size_t nu, size_t nv,
                                        int *status) {
  vf_shape_table *t = calloc(1, sizeof *t);
  if (!t) { *status = VF_ENOMEM; return NULL; }
  t->n = n;
  t->fam = *fam;
  t->s_hi = interval_half_width(fam);
  t->quad_u = nu;
  t->quad_v = nv;
  t->s_prolate = sqrt(fam->alpha_max - fam->alpha_prolate);
  t->all = malloc(n * NS * sizeof(double));
  t->fast[0] = malloc(n * FAST_ALL * sizeof(double));
  t->fast[1] = malloc(n * FAST_ALL * sizeof(double));
  double *vals = malloc((5 + 2) * n * sizeof(double));
  if (!t->all || !t->fast[0] || !t->fast[1] || !vals) {
    free(vals);
    vf_shape_table_free(t);
    *status = VF_ENOMEM;
    return NULL;
  }
  int st = sample_nodes(t, vals);
  if (st == VF_SUCCESS) build_series(t, vals, vals + 5 * n);
  free(vals);
  if (st) { vf_shape_table_free(t); *status = st; return NULL; }
  *status = VF_SUCCESS;
  return t;
}

vf_shape_table *vf_shape_table_alloc(double vstar, const vf_table_params *tp,
                                     int *status) {
  int dummy;
  vf_table_params def;
  vf_family fam;
  if (!status) status = &dummy;
  if (!tp) { vf_table_params_default(&def); tp = &def; }
  if (!params_ok(tp) || !isfinite(vstar) || vstar < VF_VSTAR_MIN || vstar > VF_VSTAR_MAX) {
    *status = VF_EINVAL;
    return NULL;
  }
  *status = vf_family_init(&fam, vstar, tp->root_tol, (int)tp->root_maxiter);
  if (*status) return NULL;
  size_t nu, nv;
  *status = choose_quadrature(&fam, interval_half_width(&fam), tp, &nu, &nv);
  if (*status) return NULL;
  if (tp->nodes) return build_with_nodes(&fam, tp->nodes, nu, nv, status);
  /* automatic degree: the first order whose trailing coefficients are small */
  static const size_t orders[] = {32, 40, 48, 64, 80, 96, 128};
  for (size_t i = 0; i < sizeof orders / sizeof orders[0]; i++) {
    vf_shape_table *t = build_with_nodes(&fam, orders[i], nu, nv, status);
    if (!t || t->tail <= tp->tail_tol) return t;
    vf_shape_table_free(t);
  }
  *status = VF_EFAILED;
  return NULL;
}

double vf_shape_table_vstar(const vf_shape_table *t) { return t->fam.vstar; }
double vf_shape_table_alpha_max(const vf_shape_table *t) { return t->fam.alpha_max; }
double vf_shape_table_p_min(const vf_shape_table *t) { return t->fam.p_min; }
double vf_shape_table_q_fold(const vf_shape_table *t) { return t->fam.q_fold; }
double vf_shape_table_s_max(const vf_shape_table *t) { return t->fam.s_max; }
double vf_shape_table_alpha_prolate(const vf_shape_table *t) { return t->fam.alpha_prolate; }
double vf_shape_table_s_prolate(const vf_shape_table *t) { return t->s_prolate; }
size_t vf_shape_table_nodes(const vf_shape_table *t) { return t->n; }
double vf_shape_table_tail(const vf_shape_table *t) { return t->tail; }
void vf_shape_table_quad(const vf_shape_table *t, size_t *nu, size_t *nv) {
  *nu = t->quad_u;
  *nv = t->quad_v;
}

int vf_shape_table_eval(const vf_shape_table *t, double s, vf_shape_point *o) {
  if (!t || !o || !isfinite(s) || fabs(s) > t->fam.s_max) return VF_EDOM;
  double v[NS], am = t->fam.alpha_max;
  vf__cheb_eval_multi(t->n, NS, t->all, s / t->s_hi, v);
  double alpha = am - s * s;
  o->s = s;
  o->alpha = alpha;
  o->p = (1.0 - alpha) / (1.0 + alpha); /* alpha = (a1-a2)/(a1+a2), a1 = 1 */
  o->q = v[S_Q];
  o->F = v[S_F];
  o->dF_ds = v[S_FS];
  o->d2F_ds2 = v[S_FSS];
  /* F' = dF/dalpha = (dF/ds)/(d alpha/ds) = -(dF/ds)/(2s): infinite at s = 0 */
  o->dF_dalpha = -v[S_FS] / (2.0 * s);
  /* P = 1 - (alpha/am)^2 = s^2 (am + alpha)/am^2 (docs/model.md section 5) */
  o->P = s * s * (am + alpha) / (am * am);
  o->PdF = -s * (am + alpha) * v[S_FS] / (2.0 * am * am);
  o->f0 = (1.0 - alpha * alpha) / (1.0 + alpha * alpha);
  o->f1 = 2.0 * alpha / (1.0 - alpha * alpha);
  o->f2 = v[S_F2];
  o->df2_ds = v[S_F2S];
  o->f3dev = v[S_F3D];
  o->df3dev_ds = v[S_F3DS];
  o->f3full = v[S_F3F];
  o->df3full_ds = v[S_F3FS];
  return VF_SUCCESS;
}

int vf_shape_table_eval_alpha(const vf_shape_table *t, double alpha, vf_shape_point *o) {
  if (!t || !o || !isfinite(alpha) || alpha < 0 || alpha > t->fam.alpha_max) return VF_EDOM;
  return vf_shape_table_eval(t, sqrt(t->fam.alpha_max - alpha), o);
}

/* Parity-split Clenshaw: with y = 2x^2 - 1, T_{2j}(x) = T_j(y) and
 * T_{2j+1}(x) = x V_j(y) (Chebyshev polynomial of the third kind, same
 * recurrence, V_0 = 1, V_1 = 2y - 1), so f = E(y) + x O(y) is two
 * independent recurrences of half the length (half the latency chain).
 * b = (a - b2) + 2y b1 keeps the dependent chain at one multiply-add. */
static inline void eval_split(const double *even, const double *odd, size_t half,
                              int lanes, double x, double *out) {
  double e1[FAST_ALL] = {0}, e2[FAST_ALL] = {0}, o1[FAST_ALL] = {0}, o2[FAST_ALL] = {0};
  double y = 2.0 * x * x - 1.0, y2 = 2.0 * y;
  for (size_t j = half - 1; j >= 1; j--) {
    const double *ej = even + j * FAST_ALL, *oj = odd + j * FAST_ALL;
    for (int i = 0; i < lanes; i++) {
      double be = (ej[i] - e2[i]) + y2 * e1[i];
      double bo = (oj[i] - o2[i]) + y2 * o1[i];
      e2[i] = e1[i];
      e1[i] = be;
      o2[i] = o1[i];
      o1[i] = bo;
    }
  }
  for (int i = 0; i < lanes; i++) {
    double E = (even[i] - e2[i]) + y * e1[i];
    double O = (odd[i] - o2[i]) + (2.0 * y - 1.0) * o1[i];
    out[i] = E + x * O;
  }
}

void vf_shape_table_eval_fast(const vf_shape_table *t, double s, int full,
                              double val[3], double deriv[3]) {
  const double *even = t->fast[full ? 1 : 0];
  size_t half = t->n / 2;
  const double *odd = even + half * FAST_ALL;
  double x = s / t->s_hi, out[FAST_ALL];
  if (!deriv) {
    eval_split(even, odd, half, FAST_VAL, x, out);
    for (int i = 0; i < 3; i++) val[i] = out[i];
    return;
  }
  eval_split(even, odd, half, FAST_ALL, x, out);
  for (int i = 0; i < 3; i++) { val[i] = out[i]; deriv[i] = out[3 + i]; }
}
