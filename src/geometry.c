/* geometry.c -- ellipsoid geometry and the fixed-V* family (docs/model.md 1-2). */
#include "vesflow/geometry.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#include <gsl/gsl_sf_ellint.h>

#include "geometry_internal.h"
#include "vesflow/status.h"

static int finite_positive(double x) { return isfinite(x) && x > 0.0; }

/* Sort three values so that z receives the median (docs/model.md section 1: with
 * z between x and y, -(x-z)(y-z) >= 0 and no term of 2 R_G cancels). */
static void median_last(double *x, double *y, double *z) {
  double t;
  if (*x > *y) { t = *x; *x = *y; *y = t; }  /* x <= y */
  if (*z < *x) { t = *z; *z = *x; *x = t; }  /* now x is the minimum */
  if (*z > *y) { t = *z; *z = *y; *y = t; }  /* now z is the median */
}

int vf_carlson_rg(double x, double y, double z, double *rg) {
  if (!(isfinite(x) && isfinite(y) && isfinite(z)) || x < 0 || y < 0 || z < 0)
    return VF_EINVAL;
  if ((x == 0) + (y == 0) + (z == 0) > 1) return VF_EINVAL;
  double big = fmax(x, fmax(y, z));
  if (big > 1e150 || big < 1e-150) return VF_EINVAL;
  median_last(&x, &y, &z); /* z > 0 now (at most one zero, and it is minimal) */
  /* 2 R_G = z R_F - (x-z)(y-z) R_D / 3 + sqrt(xy/z)   (docs/model.md section 1) */
  double rf = gsl_sf_ellint_RF(x, y, z, GSL_PREC_DOUBLE);
  double rd = gsl_sf_ellint_RD(x, y, z, GSL_PREC_DOUBLE);
  *rg = 0.5 * (z * rf - (x - z) * (y - z) * rd / 3.0 + sqrt(x * y / z));
  return VF_SUCCESS;
}

static int axes_ok(double a1, double a2, double a3) {
  if (!finite_positive(a1) || !finite_positive(a2) || !finite_positive(a3))
    return 0;
  double mx = fmax(a1, fmax(a2, a3)), mn = fmin(a1, fmin(a2, a3));
  return mn >= 1e-8 * mx && mx < 1e100 && mn > 1e-100;
}

int vf_ellipsoid_eval(double a1, double a2, double a3, vf_ellipsoid *g) {
  if (!g || !axes_ok(a1, a2, a3)) return VF_EINVAL;
  /* Work on axes scaled by the largest so the Carlson arguments are O(1). */
  double L = fmax(a1, fmax(a2, a3));
  double b1 = a1 / L, b2 = a2 / L, b3 = a3 / L, rg;
  int st = vf_carlson_rg(1.0 / (b1 * b1), 1.0 / (b2 * b2), 1.0 / (b3 * b3), &rg);
  if (st) return st;
  double area_unit = 4.0 * VF_PI * b1 * b2 * b3 * rg; /* docs/model.md section 1 */
  g->volume = 4.0 * VF_PI * a1 * a2 * a3 / 3.0;
  g->area = area_unit * L * L;
  g->r_v = cbrt(a1 * a2 * a3);
  g->r_s = sqrt(g->area / (4.0 * VF_PI));
  double rv_u = cbrt(b1 * b2 * b3), rs_u = sqrt(area_unit / (4.0 * VF_PI));
  double ratio = rv_u / rs_u;
  g->vstar = ratio * ratio * ratio;
  g->delta_s = area_unit / (rv_u * rv_u) - 4.0 * VF_PI;
  g->alpha_d = (a1 - a2) / (a1 + a2);
  return VF_SUCCESS;
}

/* sigma = S / (4 pi) at (1, p, q) and its partial derivatives, from
 * dR_G/dz = (R_F(x,y,z) - z R_D(x,y,z)/3) / 4 (verified against finite
 * differences in tests/vf/test_geometry.c). */
static int sigma_and_grad(double p, double q, double *sig, double *sp,
                          double *sq) {
  if (!axes_ok(1.0, p, q) || p > 1e4 || q > 1e4) return VF_EINVAL;
  double x = 1.0, y = 1.0 / (p * p), z = 1.0 / (q * q), rg;
  int st = vf_carlson_rg(x, y, z, &rg);
  if (st) return st;
  *sig = p * q * rg;
  if (sp) {
    double rf = gsl_sf_ellint_RF(x, y, z, GSL_PREC_DOUBLE);
    double rdz = gsl_sf_ellint_RD(x, y, z, GSL_PREC_DOUBLE); /* z singled out */
    double rdy = gsl_sf_ellint_RD(x, z, y, GSL_PREC_DOUBLE); /* y singled out */
    double drg_dz = 0.25 * (rf - z * rdz / 3.0);
    double drg_dy = 0.25 * (rf - y * rdy / 3.0);
    /* d/dq [p q R_G(1, p^-2, q^-2)] = p R_G + p q dR_G/dz (-2 q^-3) */
    *sq = p * rg - 2.0 * p * drg_dz / (q * q);
    *sp = q * rg - 2.0 * q * drg_dy / (p * p);
  }
  return VF_SUCCESS;
}

int vf__log_vstar(double p, double q, double *lnv) {
  double sig;
  int st = sigma_and_grad(p, q, &sig, NULL, NULL);
  if (st) return st;
  *lnv = log(p * q) - 1.5 * log(sig); /* V* = pq / sigma^(3/2) */
  return VF_SUCCESS;
}

int vf_vstar_log_grad(double p, double q, double *dlnv_dp, double *dlnv_dq) {
  double sig, sp, sq;
  int st = sigma_and_grad(p, q, &sig, &sp, &sq);
  if (st) return st;
  *dlnv_dp = 1.0 / p - 1.5 * sp / sig;
  *dlnv_dq = 1.0 / q - 1.5 * sq / sig;
  return VF_SUCCESS;
}

/* ---- Brent's bracketed root solver -------------------------------------- */

int vf__root_brent(vf__scalar_fn f, void *data, double lo, double hi,
                   double tol, int maxiter, double *root) {
  double a = lo, b = hi, fa, fb;
  int st = f(a, data, &fa);
  if (st) return st;
  if ((st = f(b, data, &fb))) return st;
  if (fa == 0) { *root = a; return VF_SUCCESS; }
  if (fb == 0) { *root = b; return VF_SUCCESS; }
  if ((fa > 0) == (fb > 0)) return VF_EINVAL;
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < maxiter; it++) {
    if ((fb > 0) == (fc > 0)) { c = a; fc = fa; d = e = b - a; }
    if (fabs(fc) < fabs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
    double t = 2.0 * DBL_EPSILON * fabs(b) + 0.5 * tol * fabs(b) + 1e-300;
    double m = 0.5 * (c - b);
    if (fabs(m) <= t || fb == 0) { *root = b; return VF_SUCCESS; }
    if (fabs(e) >= t && fabs(fa) > fabs(fb)) {
      double s = fb / fa, pp, qq;
      if (a == c) { pp = 2 * m * s; qq = 1 - s; }            /* secant */
      else {                                               /* inverse quadratic */
        double r = fb / fc, u = fa / fc;
        pp = s * (2 * m * u * (u - r) - (b - a) * (r - 1));
        qq = (u - 1) * (r - 1) * (s - 1);
      }
      if (pp > 0) qq = -qq; else pp = -pp;
      if (2 * pp < fmin(3 * m * qq - fabs(t * qq), fabs(e * qq))) { e = d; d = pp / qq; }
      else { d = m; e = m; }
    } else { d = m; e = m; }
    a = b; fa = fb;
    b += fabs(d) > t ? d : (m > 0 ? t : -t);
    if ((st = f(b, data, &fb))) return st;
  }
  return VF_EMAXITER;
}

/* ---- the family --------------------------------------------------------- */

typedef struct { double p, target; } fam_ctx;

/* q d(ln V*)/dq at fixed p as a function of ln q: zero at the fold q_f(p). */
static int fold_fn(double lnq, void *data, double *fx) {
  fam_ctx *c = data;
  double gp = 0, gq = 0;
  int st = vf_vstar_log_grad(c->p, exp(lnq), &gp, &gq);
  *fx = gq * exp(lnq);
  return st;
}

/* The q maximising V*(1, p, q) at fixed p (the two roots merge there). */
static int q_of_max(double p, const vf_family *f, double *qf) {
  fam_ctx c = {p, 0};
  double lnq;
  int st = vf__root_brent(fold_fn, &c, log(1e-3), log(1e3), f->tol, f->maxiter, &lnq);
  if (st == VF_SUCCESS) *qf = exp(lnq);
  return st;
}

/* max_q ln V*(1, p, q) - ln V*: zero at p = p_min. */
static int pmin_fn(double p, void *data, double *fx) {
  const vf_family *f = data;
  double qf = 0, lnv = 0;
  int st = q_of_max(p, f, &qf);
  if (st) return st;
  if ((st = vf__log_vstar(p, qf, &lnv))) return st;
  *fx = lnv - log(f->vstar);
  return VF_SUCCESS;
}

/* ln V*(1, p, q) - ln V* at fixed p as a function of q. */
static int vstar_q_fn(double q, void *data, double *fx) {
  fam_ctx *c = data;
  double lnv = 0;
  int st = vf__log_vstar(c->p, q, &lnv);
  *fx = lnv - c->target;
  return st;
}

/* Prolate spheroids (1, p, p): ln V* - target, increasing in p. */
static int prolate_fn(double p, void *data, double *fx) {
  fam_ctx *c = data;
  double lnv = 0;
  int st = vf__log_vstar(p, p, &lnv);
  *fx = lnv - c->target;
  return st;
}

int vf_family_init(vf_family *fam, double vstar, double tol, int maxiter) {
  if (!fam || !isfinite(vstar) || vstar < 0.3 || vstar > 0.995) return VF_EINVAL;
  if (!(tol >= 1e-16 && tol <= 1e-6) || maxiter < 10) return VF_EINVAL;
  fam->vstar = vstar;
  fam->tol = tol;
  fam->maxiter = maxiter;
  /* p_min: the p at which max_q V*(1,p,q) drops to V* (docs/model.md section 2). */
  int st = vf__root_brent(pmin_fn, fam, 1e-3, 1.0 - 1e-12, tol, maxiter, &fam->p_min);
  if (st) return st == VF_EINVAL ? VF_EFAILED : st;
  if ((st = q_of_max(fam->p_min, fam, &fam->q_fold))) return st;
  fam->alpha_max = (1.0 - fam->p_min) / (1.0 + fam->p_min);
  fam->s_max = sqrt(fam->alpha_max);
  fam_ctx c = {0, log(vstar)};
  st = vf__root_brent(prolate_fn, &c, 1e-3, 1.0, tol, maxiter, &fam->p_prolate);
  if (st) return st == VF_EINVAL ? VF_EFAILED : st;
  fam->alpha_prolate = (1.0 - fam->p_prolate) / (1.0 + fam->p_prolate);
  return VF_SUCCESS;
}

int vf_family_axes(const vf_family *fam, double s, double *p, double *q) {
  if (!fam || !isfinite(s) || fabs(s) > fam->s_max) return VF_EDOM;
  return vf__family_axes_ext(fam, s, p, q);
}

/* The root q of V*(1, pp, q) = V* below (upper = 0) or above (upper = 1) the
 * maximum q_f(pp); q_f itself when the maximum is at V* to rounding. */
static int root_at_p(const vf_family *fam, double pp, int upper, double *q) {
  double qf;
  int st = q_of_max(pp, fam, &qf);
  if (st) return st;
  fam_ctx c = {pp, log(fam->vstar)};
  double root = 0, f_at_qf = 0;
  if ((st = vstar_q_fn(qf, &c, &f_at_qf))) return st;
  if (f_at_qf <= 0) { *q = qf; return VF_SUCCESS; } /* at the fold to rounding */
  if (!upper) st = vf__root_brent(vstar_q_fn, &c, 1e-6, qf, fam->tol, fam->maxiter, &root);
  else st = vf__root_brent(vstar_q_fn, &c, qf, 1e3, fam->tol, fam->maxiter, &root);
  if (st) return st == VF_EINVAL ? VF_EFAILED : st;
  *q = root;
  return VF_SUCCESS;
}

int vf__family_axes_ext(const vf_family *fam, double s, double *p, double *q) {
  if (!fam || !isfinite(s) || s * s > 2.0 * fam->alpha_max) return VF_EDOM;
  if (s == 0) { *p = fam->p_min; *q = fam->q_fold; return VF_SUCCESS; }
  double alpha = fam->alpha_max - s * s;
  double pp = (1.0 - alpha) / (1.0 + alpha);
  int st = root_at_p(fam, pp, s < 0, q);
  if (st == VF_SUCCESS) *p = pp;
  return st;
}

int vf_family_q_roots(const vf_family *fam, double p, double *q_lo, double *q_hi) {
  if (!fam || !q_lo || !q_hi || !isfinite(p) || p < fam->p_min || p > 1.0) return VF_EDOM;
  if (p == fam->p_min) { *q_lo = *q_hi = fam->q_fold; return VF_SUCCESS; }
  int st = root_at_p(fam, p, 0, q_lo);
  if (st == VF_SUCCESS) st = root_at_p(fam, p, 1, q_hi);
  return st;
}

int vf_family_dq_dp(double p, double q, double *dq_dp) {
  double gp = 0, gq = 0;
  if (!dq_dp) return VF_EINVAL;
  int st = vf_vstar_log_grad(p, q, &gp, &gq);
  if (st) return st;
  if (gq == 0) return VF_EDOM; /* the fold: dq/dp is infinite there */
  *dq_dp = -gp / gq; /* implicit function theorem on ln V*(1, p, q) = const */
  return VF_SUCCESS;
}

/* ln V*(1, p, 1) - ln V*: the a3 = a1 member, increasing in p. */
static int oblate_upper_fn(double p, void *data, double *fx) {
  fam_ctx *c = data;
  double lnv = 0;
  int st = vf__log_vstar(p, 1.0, &lnv);
  *fx = lnv - c->target;
  return st;
}

int vf_family_p_oblate_upper(const vf_family *fam, double *p) {
  if (!fam || !p) return VF_EINVAL;
  fam_ctx c = {0, log(fam->vstar)};
  int st = vf__root_brent(oblate_upper_fn, &c, 1e-3, 1.0, fam->tol, fam->maxiter, p);
  return st == VF_EINVAL ? VF_EFAILED : st;
}

int vf_family_axes_of_alpha(const vf_family *fam, double alpha, double axes[3]) {
  if (!fam || !isfinite(alpha) || alpha < 0 || alpha > fam->alpha_max) return VF_EDOM;
  axes[0] = 1.0;
  return vf_family_axes(fam, sqrt(fam->alpha_max - alpha), &axes[1], &axes[2]);
}
