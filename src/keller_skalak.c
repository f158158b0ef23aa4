/* keller_skalak.c -- Keller-Skalak coefficients (docs/model.md section 4). */
#include "vesflow/keller_skalak.h"

#include <math.h>

#include <gsl/gsl_sf_ellint.h>

#include "vesflow/geometry.h"
#include "vesflow/status.h"

/* Relative spreads below which a partial fraction cancels too much: all three
 * axes (near-sphere expansion, error O(spread^3)) and a1^2 vs a2^2. */
#define KS_NEAR 1e-4
#define KS_NEAR_PAIR 1e-3

double vf_ks_f0(double alpha) { return (1.0 - alpha * alpha) / (1.0 + alpha * alpha); }
double vf_ks_f1(double alpha) { return 2.0 * alpha / (1.0 - alpha * alpha); }

static double rd(double x, double y, double z) {
  return gsl_sf_ellint_RD(x, y, z, GSL_PREC_DOUBLE);
}

/* A_i = int ds / ((x_i + s) Delta) = (2/3) R_D(x_j, x_k, x_i). */
static double A_single(double xi, double xj, double xk) { return 2.0 / 3.0 * rd(xj, xk, xi); }

/* A_ij = -(A_i - A_j)/(x_i - x_j), the partial fraction (i != j). */
static double A_pair(double xi, double xj, double xk) {
  return -(A_single(xi, xj, xk) - A_single(xj, xi, xk)) / (xi - xj);
}

/* Second-order expansion of int (x+s)^-3/2 (y+s)^-3/2 (z+s)^-1/2 ds about the
 * sphere M = mean: with x_i = M(1+e_i), exponents c = (3/2, 3/2, 1/2),
 * int (M+s)^(-7/2-k) ds = M^(-5/2-k)/(5/2+k). */
static double g_near_sphere(double x, double y, double z) {
  double M = (x + y + z) / 3.0;
  double e[3] = {x / M - 1.0, y / M - 1.0, z / M - 1.0}, c[3] = {1.5, 1.5, 0.5};
  double s1 = 0, s2 = 0;
  for (int i = 0; i < 3; i++) {
    s1 += c[i] * e[i];
    s2 += 0.5 * c[i] * (c[i] + 1.0) * e[i] * e[i];
    for (int j = i + 1; j < 3; j++) s2 += c[i] * c[j] * e[i] * e[j];
  }
  return pow(M, -2.5) * (0.4 - s1 / 3.5 + s2 / 4.5);
}

/* The a1 = a2 limit at x = y = m: 4 A_11 + A_13 = 2/(m sqrt(m^2 z))
 * (from integrating d/ds[1/((m+s) Delta)]). */
static double g_equal(double m, double z) {
  double a13 = A_pair(m, z, m);
  return (2.0 / (m * m * sqrt(z)) - a13) / 4.0;
}

int vf_ks_g3prime(double a1, double a2, double a3, double *g3p) {
  if (!g3p || !(isfinite(a1) && isfinite(a2) && isfinite(a3))) return VF_EINVAL;
  if (a1 <= 0 || a2 <= 0 || a3 <= 0) return VF_EINVAL;
  double mx = fmax(a1, fmax(a2, a3)), mn = fmin(a1, fmin(a2, a3));
  if (mn < 1e-6 * mx) return VF_EINVAL;
  /* scale to max axis 1: g3' scales as L^-5 */
  double x = (a1 / mx) * (a1 / mx), y = (a2 / mx) * (a2 / mx), z = (a3 / mx) * (a3 / mx);
  double m = 0.5 * (x + y), d = y - x, g;
  double spread = (fmax(x, fmax(y, z)) - fmin(x, fmin(y, z))) / fmax(x, fmax(y, z));
  if (spread < KS_NEAR) {
    g = g_near_sphere(x, y, z);
  } else if (fabs(d) >= KS_NEAR_PAIR * m) {
    g = A_pair(x, y, z);
  } else {
    /* g is even and analytic in d at fixed m: interpolate quadratically in
     * u = d^2 through u = 0 (the a1 = a2 limit) and the partial fractions at
     * d = h, 2h with h = 10 KS_NEAR_PAIR m, where they are well conditioned;
     * the interpolation error is O(u (u - h^2)(u - 4h^2)) ~ 1e-15. */
    double h = 10.0 * KS_NEAR_PAIR * m, u = d * d, u1 = h * h, u2 = 4.0 * h * h;
    double g0 = g_equal(m, z);
    double g1 = A_pair(m - 0.5 * h, m + 0.5 * h, z);
    double g2 = A_pair(m - h, m + h, z);
    g = g0 * (u - u1) * (u - u2) / (u1 * u2) + g1 * u * (u - u2) / (u1 * (u1 - u2)) +
        g2 * u * (u - u1) / (u2 * (u2 - u1));
  }
  *g3p = g / pow(mx, 5.0);
  return VF_SUCCESS;
}

int vf_ks_f2(double a1, double a2, double a3, double *f2) {
  double g;
  int st = vf_ks_g3prime(a1, a2, a3, &g);
  if (st) return st;
  *f2 = 0.5 * a1 * a2 * a3 * (a1 * a1 + a2 * a2) * g; /* docs/model.md section 4 */
  return VF_SUCCESS;
}

int vf_ks_coeffs_from_integrals(double a1, double a2, double a3,
                                const vf_surface_integrals *si, vf_ks_coeffs *c) {
  if (!si || !c) return VF_EINVAL;
  vf_ellipsoid geo;
  int st = vf_ellipsoid_eval(a1, a2, a3, &geo);
  if (st) return st;
  double f2;
  if ((st = vf_ks_f2(a1, a2, a3, &f2))) return st;
  double alpha = geo.alpha_d;
  c->f0 = vf_ks_f0(alpha);
  c->f1 = vf_ks_f1(alpha);
  c->f2 = f2;
  /* f3 = (R_S / 4V) oint phi dS (docs/model.md section 4) */
  c->f3dev = geo.r_s / (4.0 * geo.volume) * si->phi_dev;
  c->f3full = geo.r_s / (4.0 * geo.volume) * si->phi_full;
  return VF_SUCCESS;
}

int vf_ks_coeffs_eval(const vf_surface_quad *w, double a1, double a2,
                      double a3, vf_ks_coeffs *c) {
  if (!w || !c) return VF_EINVAL;
  vf_surface_integrals si;
  int st = vf_surface_quad_eval(w, a1, a2, a3, &si);
  if (st) return st;
  return vf_ks_coeffs_from_integrals(a1, a2, a3, &si, c);
}

int vf_ks_B(double alpha, double f2, double f3, double eta_in, double eta_mb,
            double *B) {
  if (!B || !(isfinite(alpha) && isfinite(f2) && isfinite(f3) && isfinite(eta_in) &&
              isfinite(eta_mb)))
    return VF_EINVAL;
  if (eta_in < 0 || eta_mb < 0 || f2 <= 0 || f3 <= 0 || alpha >= 1) return VF_EINVAL;
  if (alpha <= 0) return VF_EDOM;
  double D = 1.0 + f2 * (eta_in - 1.0) + f2 * f3 * eta_mb;
  if (!(D > 0)) return VF_EDOM;
  double a2 = alpha * alpha;
  *B = 2.0 * alpha / (1.0 + a2) + (1.0 - a2) * (1.0 - a2) / (2.0 * alpha * (1.0 + a2) * D);
  return VF_SUCCESS;
}
