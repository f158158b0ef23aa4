/* cont_po_law.c -- the law of the period near an infinite-period end of a
 * cycle branch (cont/cont_po_branch.h): T = C/sqrt|p - p*| (saddle-node on
 * an invariant circle) or T = a - b ln|p - p*| (homoclinic orbit). */
#include <math.h>

#include "cont_po_branch_impl.h"

/* Least squares v = a + b u over k points; returns the coefficients. */
static void linfit(int k, const double *u, const double *v, double *a, double *b) {
  double su = 0, sv = 0, suu = 0, suv = 0;
  for (int i = 0; i < k; i++) su += u[i], sv += v[i], suu += u[i] * u[i], suv += u[i] * v[i];
  double det = k * suu - su * su;
  *b = det != 0 ? (k * suv - su * sv) / det : 0.0;
  *a = (sv - *b * su) / k;
}

/* SNIC: 1/T^2 = a + b p is linear in p; relative RMS residual in T. */
static double fit_snic(int k, const double *p, const double *T, double *pstar,
                       double *C) {
  double v[64], a, bb, rms = 0.0;
  for (int i = 0; i < k; i++) v[i] = 1.0 / (T[i] * T[i]);
  linfit(k, p, v, &a, &bb);
  if (bb == 0) return INFINITY;
  *pstar = -a / bb;
  *C = 1.0 / sqrt(fabs(bb));
  for (int i = 0; i < k; i++) {
    double q = a + bb * p[i];
    if (!(q > 0)) return INFINITY;
    double e = (1.0 / sqrt(q) - T[i]) / T[i];
    rms += e * e;
  }
  return sqrt(rms / k);
}

/* Homoclinic at a given p*: T = a - b ln|p - p*| by least squares. */
static double rms_hom_at(int k, const double *p, const double *T, double ps, double *bcoef) {
  double u[64], a, bb, rms = 0.0;
  for (int i = 0; i < k; i++) {
    double d = fabs(p[i] - ps);
    if (!(d > 0)) return INFINITY;
    u[i] = -log(d);
  }
  linfit(k, u, T, &a, &bb);
  for (int i = 0; i < k; i++) {
    double e = (a + bb * u[i] - T[i]) / T[i];
    rms += e * e;
  }
  if (bcoef) *bcoef = bb;
  return sqrt(rms / k);
}

/* p* = p_last + sg delta, golden section in ln delta between 1e-15 (1 +
 * |p_last|) and the span of the data. */
static double fit_hom(int k, const double *p, const double *T, double *pstar, double *bcoef) {
  double sg = p[k - 1] >= p[0] ? 1.0 : -1.0, span = fabs(p[k - 1] - p[0]);
  double lo = log(1e-15 * (1 + fabs(p[k - 1]))), hi = log(fmax(span, 1e-300)) + 1.0;
  if (!(hi > lo)) return INFINITY;
  double g = 0.5 * (sqrt(5.0) - 1), x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = rms_hom_at(k, p, T, p[k - 1] + sg * exp(x1), NULL);
  double f2 = rms_hom_at(k, p, T, p[k - 1] + sg * exp(x2), NULL);
  for (int it = 0; it < 120; it++) {
    if (f1 < f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo),
                 f1 = rms_hom_at(k, p, T, p[k - 1] + sg * exp(x1), NULL);
    else lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo),
         f2 = rms_hom_at(k, p, T, p[k - 1] + sg * exp(x2), NULL);
  }
  *pstar = p[k - 1] + sg * exp(0.5 * (lo + hi));
  return rms_hom_at(k, p, T, *pstar, bcoef);
}

void cont_po_branch_fit_law(cont_po_branch *b) {
  int k = b->par.law_points < b->nrows ? b->par.law_points : b->nrows;
  if (k > 64) k = 64;
  double p[64], T[64], ps1 = NAN, C = NAN, ps2 = NAN, bc = NAN;
  for (int i = 0; i < k; i++) {
    int r = b->nrows - k + i;
    p[i] = b->r_p[(size_t)b->np * r + b->k];
    T[i] = b->r_T[r];
  }
  cont_po_law *L = &b->law;
  L->npoints = k;
  L->kind = 0;
  if (k < 4) return;
  L->rms_snic = fit_snic(k, p, T, &ps1, &C);
  L->rms_hom = fit_hom(k, p, T, &ps2, &bc);
  if (!isfinite(L->rms_snic) && !isfinite(L->rms_hom)) return;
  int snic = L->rms_snic <= L->rms_hom;
  L->kind = snic ? 1 : 2;
  L->pstar = snic ? ps1 : ps2;
  L->coef = snic ? C : bc;
}
