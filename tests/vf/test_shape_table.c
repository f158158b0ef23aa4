/* test_shape_table.c -- the Chebyshev shape table against direct
 * computation (docs/model.md sections 2-4).
 *
 * The reference for F' = dF/dalpha is independent of the table: the
 * partial derivatives of F(1, p, q) are taken by complex-step
 * differentiation of a separate surface quadrature written here (full
 * Gauss-Legendre on [-1, 1] x trapezoid on [0, 2 pi)), combined with the
 * family tangent dq/dalpha = -(dlnV/dp)(dp/dalpha)/(dlnV/dq), V = V*(1,p,q). */
#include <complex.h>
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_integration.h>

#include "check.h"
#include "vesflow/energy.h"
#include "vesflow/geometry.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846
#define NU 128
#define NV 256

typedef struct { double x[NU], w[NU]; } gl_rule;

/* F / kappa at complex axes (1, p, q): docs/model.md section 3 integrand. */
static double complex F_complex(const gl_rule *gl, double complex p, double complex q) {
  double complex a1 = 1, q1 = 1, q2 = p * p, q3 = q * q, sumsq = q1 + q2 + q3;
  double complex abc3 = cpow(a1 * p * q, 3);
  double complex total = 0;
  for (int i = 0; i < NU; i++) {
    double t = gl->x[i], s2u = 1 - t * t;
    double complex row = 0;
    for (int j = 0; j < NV; j++) {
      double v = 2 * PI * j / NV, c2 = cos(v) * cos(v), s2 = sin(v) * sin(v);
      double complex x2 = q1 * s2u * c2, y2 = q2 * s2u * s2, z2 = q3 * t * t;
      double complex h2 = x2 / (q1 * q1) + y2 / (q2 * q2) + z2 / (q3 * q3);
      double complex num = x2 + y2 + z2 - sumsq;
      row += num * num / (abc3 * h2 * h2 * csqrt(h2));
    }
    total += gl->w[i] * row;
  }
  return 0.5 * total * (2 * PI / NV);
}

/* dF/dalpha along the family at axes (1, p, q), alpha = (1-p)/(1+p). */
static double dF_dalpha_reference(const gl_rule *gl, double p, double q) {
  const double h = 1e-30;
  double Fp = cimag(F_complex(gl, p + I * h, q)) / h;
  double Fq = cimag(F_complex(gl, p, q + I * h)) / h;
  double lp, lq;
  vf_vstar_log_grad(p, q, &lp, &lq);
  double alpha = (1 - p) / (1 + p), dp = -2.0 / ((1 + alpha) * (1 + alpha));
  double dq = -lp * dp / lq;
  return Fp * dp + Fq * dq;
}

static void reference_values(check_tally *t) {
  /* docs/model.md section 2: V*, alpha_max, p_min, prolate alpha, F/8pi at
   * prolate, oblate, alpha_max */
  const double ref[3][7] = {{0.78, 0.531402, 0.305993, 0.497853, 1.574800, 1.728938, 1.618830},
                            {0.85, 0.437340, 0.391460, 0.403940, 1.349799, 1.424866, 1.373996},
                            {0.90, 0.356040, 0.474883, 0.324821, 1.217308, 1.254424, 1.230470}};
  for (int i = 0; i < 3; i++) {
    int st;
    vf_shape_table *tab = vf_shape_table_alloc(ref[i][0], NULL, &st);
    check_true(t, tab && st == VF_SUCCESS, "V* %.2f table built", ref[i][0]);
    if (!tab) continue;
    vf_shape_point pt;
    check_close(t, vf_shape_table_alpha_max(tab), ref[i][1], 0, 5e-7, "V* %.2f alpha_max", ref[i][0]);
    check_close(t, vf_shape_table_p_min(tab), ref[i][2], 0, 5e-7, "V* %.2f p_min", ref[i][0]);
    check_close(t, vf_shape_table_alpha_prolate(tab), ref[i][3], 0, 5e-7, "V* %.2f prolate alpha", ref[i][0]);
    vf_shape_table_eval_alpha(tab, ref[i][3], &pt);
    vf_shape_table_eval(tab, vf_shape_table_s_prolate(tab), &pt);
    check_close(t, pt.F / (8 * PI), ref[i][4], 0, 5e-7, "V* %.2f F/8pi at prolate", ref[i][0]);
    check_le(t, fabs(pt.dF_ds), 1e-9, "V* %.2f dF/ds = 0 at the prolate minimum", ref[i][0]);
    vf_shape_table_eval_alpha(tab, 0.0, &pt);
    check_close(t, pt.F / (8 * PI), ref[i][5], 0, 5e-7, "V* %.2f F/8pi at oblate", ref[i][0]);
    vf_shape_table_eval_alpha(tab, vf_shape_table_alpha_max(tab), &pt);
    check_close(t, pt.F / (8 * PI), ref[i][6], 0, 5e-7, "V* %.2f F/8pi at alpha_max", ref[i][0]);
    check_le(t, vf_shape_table_tail(tab), 1e-14, "V* %.2f Chebyshev tail below 1e-14", ref[i][0]);
    vf_shape_table_free(tab);
  }
}

static void accuracy(check_tally *t, const gl_rule *gl, double vstar) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(vstar, NULL, &st);
  vf_surface_quad *w = vf_surface_quad_alloc(128, 128, &st);
  vf_family fam;
  vf_family_init(&fam, vstar, 1e-15, 200);
  double sm = fam.s_max;
  /* Within alpha_max - alpha < ~1e-5 (|s| < 3e-3 s_max) the relative value of
   * F' ~ 1/s is conditioned by the double-precision position of the fold
   * itself (relative error ~1e-16/s^2 in any double computation, the
   * reference included), so there only the finite P F' is compared. */
  const double frac[] = {1.0, 0.9999, 0.999, 0.99, 0.9, 0.7385, 0.5, 0.3, 0.1,
                         0.03, 0.01, 3e-3, 1e-3, 1e-4, -1e-4, -1e-3, -3e-3, -0.2385, -0.7,
                         -0.99, -1.0};
  for (size_t k = 0; k < sizeof frac / sizeof frac[0]; k++) {
    double s = frac[k] * sm, p, q;
    vf_shape_point pt;
    vf_family_axes(&fam, s, &p, &q);
    vf_shape_table_eval(tab, s, &pt);
    vf_surface_integrals si;
    vf_ks_coeffs ks;
    vf_surface_quad_eval(w, 1, p, q, &si);
    vf_ks_coeffs_eval(w, 1, p, q, &ks);
    double dFa = dF_dalpha_reference(gl, p, q);
    double alpha = fam.alpha_max - s * s, P = 1 - (alpha / fam.alpha_max) * (alpha / fam.alpha_max);
    if (fabs(frac[k]) >= 1e-3) /* the direct root itself has error ~1e-16/|s| */
      check_close(t, pt.q, q, 1e-12, 0, "V* %.2f s/s_max %+g: q", vstar, frac[k]);
    check_close(t, pt.F, si.F, 1e-10, 1e-10, "V* %.2f s/s_max %+g: F", vstar, frac[k]);
    if (fabs(frac[k]) >= 3e-3)
      check_close(t, pt.dF_dalpha, dFa, 1e-10, 1e-10, "V* %.2f s/s_max %+g: F' = dF/dalpha", vstar, frac[k]);
    check_close(t, pt.PdF, P * dFa, 1e-10, 1e-10, "V* %.2f s/s_max %+g: P F'", vstar, frac[k]);
    check_close(t, pt.f2, ks.f2, 1e-10, 1e-10, "V* %.2f s/s_max %+g: f2", vstar, frac[k]);
    check_close(t, pt.f3dev, ks.f3dev, 1e-10, 1e-10, "V* %.2f s/s_max %+g: f3 dev", vstar, frac[k]);
    check_close(t, pt.f3full, ks.f3full, 1e-10, 1e-10, "V* %.2f s/s_max %+g: f3 full", vstar, frac[k]);
  }
  /* the fold itself: F' infinite (documented), P F' = 0, all else finite */
  vf_shape_point pt;
  vf_shape_table_eval(tab, 0.0, &pt);
  check_true(t, isinf(pt.dF_dalpha) && pt.dF_dalpha > 0, "V* %.2f F'(alpha_max) = +inf", vstar);
  check_close(t, pt.PdF, 0.0, 0, 1e-300, "V* %.2f P F' = 0 at alpha_max", vstar);
  check_close(t, pt.q, fam.q_fold, 1e-13, 0, "V* %.2f q(0) = q_fold", vstar);
  /* dense scan: nothing non-finite except F' at s = 0 */
  int finite = 1;
  for (int k = -2000; k <= 2000; k++) {
    vf_shape_table_eval(tab, sm * k / 2000.0, &pt);
    double v[] = {pt.F, pt.dF_ds, pt.d2F_ds2, pt.PdF, pt.f2, pt.df2_ds, pt.f3dev,
                  pt.df3dev_ds, pt.f3full, pt.df3full_ds, pt.q, pt.P};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) finite &= isfinite(v[i]);
    if (k != 0) finite &= isfinite(pt.dF_dalpha);
  }
  check_true(t, finite, "V* %.2f 4001-point scan of [-s_max, s_max] all finite", vstar);
  /* derivative series vs differences of the table itself */
  double s0 = 0.4127 * sm, h = 1e-5;
  vf_shape_point a, b, c;
  vf_shape_table_eval(tab, s0 + h, &a);
  vf_shape_table_eval(tab, s0 - h, &b);
  vf_shape_table_eval(tab, s0, &c);
  check_close(t, c.d2F_ds2, (a.dF_ds - b.dF_ds) / (2 * h), 1e-8, 1e-8, "V* %.2f d2F/ds2 vs difference", vstar);
  check_close(t, c.df2_ds, (a.f2 - b.f2) / (2 * h), 1e-8, 1e-8, "V* %.2f df2/ds vs difference", vstar);
  check_close(t, c.df3full_ds, (a.f3full - b.f3full) / (2 * h), 1e-8, 1e-8,
              "V* %.2f df3full/ds vs difference", vstar);
  /* fast path (parity-split Clenshaw) = full evaluation (plain Clenshaw) */
  double val[3], der[3], worst = 0;
  for (int k = -20; k <= 20; k++) {
    double sk = sm * k / 20.0;
    vf_shape_table_eval(tab, sk, &c);
    vf_shape_table_eval_fast(tab, sk, 1, val, der);
    double want[6] = {c.dF_ds, c.f2, c.f3full, c.d2F_ds2, c.df2_ds, c.df3full_ds};
    double got[6] = {val[0], val[1], val[2], der[0], der[1], der[2]};
    for (int i = 0; i < 6; i++) worst = fmax(worst, fabs(got[i] - want[i]) / (1 + fabs(want[i])));
    vf_shape_table_eval_fast(tab, sk, 0, val, NULL);
    worst = fmax(worst, fabs(val[2] - c.f3dev) / (1 + c.f3dev));
  }
  check_le(t, worst, 1e-13, "V* %.2f fast path = full evaluation (41 points, both readings)", vstar);
  vf_surface_quad_free(w);
  vf_shape_table_free(tab);
}

/* The adaptive surface rule (vf_table_params quad_tol): the default 96 x 96
 * is kept where it is converged (V* 0.78), raised at the lower V* limit,
 * and the raised table differs from the fixed 96 x 96 one by no more than
 * the accuracy claimed for it (both are accurate there; this checks the
 * raise changes nothing but the last digits). */
static void adaptive_quadrature(check_tally *t) {
  int st;
  size_t nu, nv, nu0, nv0;
  vf_shape_table *a = vf_shape_table_alloc(0.78, NULL, &st);
  vf_shape_table_quad(a, &nu, &nv);
  check_true(t, nu == 96 && nv == 96, "V* 0.78: default 96 x 96 rule kept (%zu x %zu)", nu, nv);
  vf_shape_table_free(a);
  vf_table_params tp;
  vf_table_params_default(&tp);
  tp.quad_tol = 0.0;
  a = vf_shape_table_alloc(VF_VSTAR_MIN, NULL, &st);
  vf_shape_table *b = vf_shape_table_alloc(VF_VSTAR_MIN, &tp, &st);
  vf_shape_table_quad(a, &nu, &nv);
  vf_shape_table_quad(b, &nu0, &nv0);
  check_true(t, nu > 96 && nv > 96 && nu0 == 96 && nv0 == 96,
             "V* %.3g: rule raised to %zu x %zu (quad_tol 0: %zu x %zu)", VF_VSTAR_MIN, nu, nv, nu0, nv0);
  double worst = 0, sm = vf_shape_table_s_max(a);
  for (int k = -10; k <= 10; k++) {
    vf_shape_point pa, pb;
    vf_shape_table_eval(a, sm * k / 10.0 * 0.9973, &pa);
    vf_shape_table_eval(b, sm * k / 10.0 * 0.9973, &pb);
    worst = fmax(worst, fabs(pa.F - pb.F) / pa.F);
  }
  check_le(t, worst, 1e-10, "V* %.3g: F of the raised and the 96 x 96 table agree (21 points)", VF_VSTAR_MIN);
  vf_shape_table_free(a);
  vf_shape_table_free(b);
}

static void bad_input(check_tally *t) {
  int st;
  check_true(t, vf_shape_table_alloc(1.0, NULL, &st) == NULL && st == VF_EINVAL, "V* = 1 -> EINVAL");
  check_true(t, vf_shape_table_alloc(0.3, NULL, &st) == NULL && st == VF_EINVAL, "V* = 0.3 -> EINVAL");
  check_true(t, vf_shape_table_alloc(nextafter(VF_VSTAR_MIN, 0), NULL, &st) == NULL && st == VF_EINVAL,
             "V* just below VF_VSTAR_MIN -> EINVAL");
  check_true(t, vf_shape_table_alloc(nextafter(VF_VSTAR_MAX, 1), NULL, &st) == NULL && st == VF_EINVAL,
             "V* just above VF_VSTAR_MAX -> EINVAL");
  check_true(t, vf_shape_table_alloc(NAN, NULL, &st) == NULL && st == VF_EINVAL, "V* = NaN -> EINVAL");
  vf_table_params tp;
  vf_table_params_default(&tp);
  tp.nodes = 7;
  check_true(t, vf_shape_table_alloc(0.78, &tp, &st) == NULL && st == VF_EINVAL, "odd node count -> EINVAL");
  vf_table_params_default(&tp);
  tp.quad_tol = NAN;
  check_true(t, vf_shape_table_alloc(0.78, &tp, &st) == NULL && st == VF_EINVAL, "quad_tol NaN -> EINVAL");
  tp.quad_tol = -1e-13;
  check_true(t, vf_shape_table_alloc(0.78, &tp, &st) == NULL && st == VF_EINVAL, "quad_tol < 0 -> EINVAL");
  vf_table_params_default(&tp);
  tp.nodes = 32; /* fixed order: coarser but still valid */
  vf_shape_table *tab = vf_shape_table_alloc(0.85, &tp, &st);
  check_true(t, tab && vf_shape_table_nodes(tab) == 32, "fixed 32-node table builds");
  vf_shape_point pt;
  double sm = vf_shape_table_s_max(tab);
  check_true(t, vf_shape_table_eval(tab, 1.0001 * sm, &pt) == VF_EDOM, "s > s_max -> EDOM");
  check_true(t, vf_shape_table_eval(tab, NAN, &pt) == VF_EDOM, "s = NaN -> EDOM");
  check_true(t, vf_shape_table_eval_alpha(tab, -1e-9, &pt) == VF_EDOM, "alpha < 0 -> EDOM");
  vf_shape_table_free(tab);
}

int main(void) {
  check_tally t = {0, 0};
  static gl_rule gl;
  gsl_integration_glfixed_table *tb = gsl_integration_glfixed_table_alloc(NU);
  for (int i = 0; i < NU; i++) gsl_integration_glfixed_point(-1, 1, i, &gl.x[i], &gl.w[i], tb);
  gsl_integration_glfixed_table_free(tb);
  reference_values(&t);
  accuracy(&t, &gl, VF_VSTAR_MIN); /* the lower limit of the accepted range */
  accuracy(&t, &gl, 0.78);
  accuracy(&t, &gl, 0.90);
  adaptive_quadrature(&t);
  bad_input(&t);
  return check_done(&t);
}
