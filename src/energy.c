/* energy.c -- bending energy and membrane integrals on an ellipsoid
 * (docs/model.md sections 3 and 4). */
#include "vesflow/energy.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_integration.h>

#include "geometry_internal.h"
#include "vesflow/status.h"

struct vf_surface_quad {
  size_t nu, nv;
  double *t, *wt;      /* Gauss-Legendre nodes/weights in t = cos u on [0, 1] */
  double *c2v, *s2v;   /* cos^2 v, sin^2 v at the midpoint nodes of [0, pi/2] */
  double wv;           /* midpoint weight (pi/2)/nv */
};

/* GSL's glfixed nodes are exact only for its precomputed orders (32, 64, 96,
 * 128, ...); for other n they carry errors ~1e-11.  Two Newton steps on the
 * Legendre three-term recurrence make every order accurate to rounding, and
 * the weight follows from w = 2 / ((1 - x^2) P_n'(x)^2). */
static void polish_gl_node(size_t n, double *x, double *w) {
  double xi = *x, dp = 1.0;
  for (int it = 0; it < 3; it++) {
    double p0 = 1.0, p1 = xi;
    for (size_t k = 2; k <= n; k++) {
      double p2 = ((2.0 * (double)k - 1.0) * xi * p1 - ((double)k - 1.0) * p0) / (double)k;
      p0 = p1;
      p1 = p2;
    }
    dp = (double)n * (xi * p1 - p0) / (xi * xi - 1.0); /* P_n'(x) */
    if (it < 2) xi -= p1 / dp;
  }
  *x = xi;
  *w = 2.0 / ((1.0 - xi * xi) * dp * dp);
}

vf_surface_quad *vf_surface_quad_alloc(size_t nu, size_t nv, int *status) {
  int dummy;
  if (!status) status = &dummy;
  if (nu < 4 || nu > 2048 || nv < 4 || nv > 2048) { *status = VF_EINVAL; return NULL; }
  vf_surface_quad *w = calloc(1, sizeof *w);
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(nu);
  if (w) {
    w->t = malloc(nu * sizeof(double));
    w->wt = malloc(nu * sizeof(double));
    w->c2v = malloc(nv * sizeof(double));
    w->s2v = malloc(nv * sizeof(double));
  }
  if (!w || !gl || !w->t || !w->wt || !w->c2v || !w->s2v) {
    gsl_integration_glfixed_table_free(gl);
    vf_surface_quad_free(w);
    *status = VF_ENOMEM;
    return NULL;
  }
  w->nu = nu;
  w->nv = nv;
  for (size_t i = 0; i < nu; i++) {
    double x, wx;
    gsl_integration_glfixed_point(-1.0, 1.0, i, &x, &wx, gl);
    polish_gl_node(nu, &x, &wx);
    w->t[i] = 0.5 * (x + 1.0); /* map [-1, 1] -> [0, 1] */
    w->wt[i] = 0.5 * wx;
  }
  gsl_integration_glfixed_table_free(gl);
  w->wv = 0.5 * VF_PI / (double)nv;
  for (size_t j = 0; j < nv; j++) {
    double v = ((double)j + 0.5) * w->wv, c = cos(v), s = sin(v);
    w->c2v[j] = c * c;
    w->s2v[j] = s * s;
  }
  *status = VF_SUCCESS;
  return w;
}

void vf_surface_quad_free(vf_surface_quad *w) {
  if (!w) return;
  free(w->t);
  free(w->wt);
  free(w->c2v);
  free(w->s2v);
  free(w);
}

int vf_surface_quad_eval(const vf_surface_quad *w, double a1, double a2,
                         double a3, vf_surface_integrals *out) {
  if (!w || !out) return VF_EINVAL;
  if (!(isfinite(a1) && isfinite(a2) && isfinite(a3)) || a1 <= 0 || a2 <= 0 || a3 <= 0)
    return VF_EINVAL;
  double mx = fmax(a1, fmax(a2, a3)), mn = fmin(a1, fmin(a2, a3));
  if (mn < 1e-3 * mx) return VF_EINVAL;
  /* Scale-free: integrate on axes scaled to max 1, rescale the area. */
  double b1 = a1 / mx, b2 = a2 / mx, b3 = a3 / mx;
  double q1 = b1 * b1, q2 = b2 * b2, q3 = b3 * b3, sumsq = q1 + q2 + q3;
  double abc = b1 * b2 * b3, abc3 = abc * abc * abc;
  double sF = 0, sA = 0, sDev = 0, sFull = 0;
  for (size_t i = 0; i < w->nu; i++) {
    double t = w->t[i], t2 = t * t, s2u = 1.0 - t2;
    double fi = 0, ai = 0, di = 0, gi = 0;
    for (size_t j = 0; j < w->nv; j++) {
      /* x = a1 sin u cos v, y = a2 sin u sin v, z = a3 cos u (docs/model.md 3) */
      double x2 = q1 * s2u * w->c2v[j], y2 = q2 * s2u * w->s2v[j], z2 = q3 * t2;
      double ex = x2 / (q1 * q1), ey = y2 / (q2 * q2), ez = z2 / (q3 * q3);
      double h2 = ex + ey + ez, h = sqrt(h2);
      double num = x2 + y2 + z2 - sumsq;
      /* integrand (x^2+y^2+z^2-a1^2-a2^2-a3^2)^2 / (a1^3 a2^3 a3^3 h^5) */
      fi += num * num / (abc3 * h2 * h2 * h);
      /* dS = a1 a2 a3 h sin u du dv; n1^2 = ex/h^2, n2^2 = ey/h^2 */
      double n1 = ex / h2, n2 = ey / h2, n12 = n1 * n2;
      double base = 2.0 - 2.0 * (n1 + n2);
      ai += h;
      di += h * 2.0 * (base + 2.0 * n12);
      gi += h * 2.0 * (base + 4.0 * n12);
    }
    sF += w->wt[i] * fi;
    sA += w->wt[i] * ai;
    sDev += w->wt[i] * di;
    sFull += w->wt[i] * gi;
  }
  /* factor 8: t in [-1,1] -> 2 x [0,1], v in [0,2 pi) -> 4 x [0, pi/2] */
  double fac = 8.0 * w->wv;
  out->F = 0.5 * fac * sF;
  out->area = fac * abc * sA * mx * mx;
  out->phi_dev = fac * abc * sDev * mx * mx;
  out->phi_full = fac * abc * sFull * mx * mx;
  return VF_SUCCESS;
}

int vf_bending_energy(double a1, double a2, double a3, double *F) {
  int st;
  vf_surface_quad *w = vf_surface_quad_alloc(96, 96, &st);
  if (!w) return st;
  vf_surface_integrals si;
  st = vf_surface_quad_eval(w, a1, a2, a3, &si);
  if (st == VF_SUCCESS) *F = si.F;
  vf_surface_quad_free(w);
  return st;
}
