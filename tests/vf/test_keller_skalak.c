/* test_keller_skalak.c -- f0..f3 and B (docs/model.md section 4). */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_integration.h>

#include "check.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/status.h"

/* Independent reference for g3': adaptive quadrature of the defining
 * integral (GSL QAGIU), no Carlson functions involved. */
typedef struct { double x, y, z; } axes2;
static double g3_integrand(double s, void *data) {
  const axes2 *a = data;
  double d = sqrt((a->x + s) * (a->y + s) * (a->z + s));
  return 1.0 / ((a->x + s) * (a->y + s) * d);
}
static double g3_reference(gsl_integration_workspace *ws, double a1, double a2, double a3) {
  axes2 a = {a1 * a1, a2 * a2, a3 * a3};
  gsl_function f = {g3_integrand, &a};
  double r, err;
  gsl_integration_qagiu(&f, 0.0, 0.0, 1e-13, 1000, ws, &r, &err);
  return r;
}

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_surface_quad *w = vf_surface_quad_alloc(64, 64, &st);
  /* the table of docs/model.md section 4, 5 digits */
  const double ax[4][3] = {{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {2, 1, 2}};
  const double ref[4][5] = {{1, 0, 0.40000, 1.20000, 1.40000},
                            {0.80000, 0.75000, 0.39942, 1.58086, 1.71761},
                            {0.60000, 1.33333, 0.42117, 1.88295, 1.98147},
                            {0.80000, 0.75000, 0.48467, 0.92346, 1.15692}};
  const char *name[5] = {"f0", "f1", "f2", "f3 dev", "f3 full"};
  for (int i = 0; i < 4; i++) {
    vf_ks_coeffs c;
    vf_ks_coeffs_eval(w, ax[i][0], ax[i][1], ax[i][2], &c);
    double got[5] = {c.f0, c.f1, c.f2, c.f3dev, c.f3full};
    for (int k = 0; k < 5; k++)
      check_close(&t, got[k], ref[i][k], 0, 5e-6, "%g:%g:%g %s (docs/model.md 4)", ax[i][0],
                  ax[i][1], ax[i][2], name[k]);
  }
  /* exact sphere limits */
  vf_ks_coeffs c;
  vf_ks_coeffs_eval(w, 1.37, 1.37, 1.37, &c);
  check_close(&t, c.f2, 0.4, 1e-15, 0, "sphere f2 = 2/5");
  check_close(&t, c.f3dev, 1.2, 1e-14, 0, "sphere f3 dev = 6/5");
  check_close(&t, c.f3full, 1.4, 1e-14, 0, "sphere f3 full = 7/5");
  /* f2 against the independent quadrature of g3', including a1 ~ a2 (the
   * partial-fraction cancellation region) and near-sphere shapes */
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
  const double cases[][3] = {{1, 0.4127, 0.6173}, {1, 0.9, 2.385},   {1, 1, 0.5},
                             {1, 1 - 3e-6, 0.5},  {1, 1 - 4.9e-4, 0.5}, {1, 1 - 5.1e-4, 0.5},
                             {1, 1 - 4.9e-5, 0.5}, {1, 1 - 2e-5, 3.0},   {1, 1 - 2e-5, 1 - 3e-5},
                             {1, 1, 1 + 1e-3},   {2.385, 0.3, 0.3}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    double g, r = g3_reference(ws, cases[i][0], cases[i][1], cases[i][2]);
    vf_ks_g3prime(cases[i][0], cases[i][1], cases[i][2], &g);
    check_close(&t, g, r, 1e-12, 0, "g3' vs QAGIU at %g:%.8g:%.8g", cases[i][0], cases[i][1],
                cases[i][2]);
  }
  gsl_integration_workspace_free(ws);
  /* no jump where the a1 ~ a2 branch switches (|a1^2 - a2^2| = 1e-3 mean):
   * (a2^2 = (1-x)/(1+x) gives |a1^2 - a2^2|/mean = 2x); a 1e-15 step in x
   * moves f2 by ~1e-16, so a difference above 1e-12 would be a jump */
  double below, above;
  vf_ks_f2(1, sqrt((1 - 5e-4 * (1 - 1e-12)) / (1 + 5e-4 * (1 - 1e-12))), 0.6173, &below);
  vf_ks_f2(1, sqrt((1 - 5e-4 * (1 + 1e-12)) / (1 + 5e-4 * (1 + 1e-12))), 0.6173, &above);
  check_le(&t, fabs(above - below), 1e-12 * below, "f2 continuous across the a1 ~ a2 switch");
  /* exact identity B = (1 + alpha^2)/(2 alpha) at eta_in = 1, eta_mb = 0 */
  const double shapes[3][3] = {{1, 0.4127, 0.6173}, {1, 0.7, 2.385}, {1, 0.55, 0.3}};
  for (int i = 0; i < 3; i++) {
    vf_ks_coeffs_eval(w, shapes[i][0], shapes[i][1], shapes[i][2], &c);
    double alpha = (shapes[i][0] - shapes[i][1]) / (shapes[i][0] + shapes[i][1]), B;
    vf_ks_B(alpha, c.f2, c.f3dev, 1.0, 0.0, &B);
    check_close(&t, B, (1 + alpha * alpha) / (2 * alpha), 1e-15, 0,
                "B = (1+a^2)/(2a) at eta_in 1, eta_mb 0, a3 = %g", shapes[i][2]);
    /* B against the textbook form f0 (f1 + 1/[f1 (1 + f2(eta_in-1) + f2 f3 eta_mb)]) */
    double ei = 2.385, em = 0.731;
    vf_ks_B(alpha, c.f2, c.f3full, ei, em, &B);
    double textbook = c.f0 * (c.f1 + 1.0 / (c.f1 * (1 + c.f2 * (ei - 1) + c.f2 * c.f3full * em)));
    check_close(&t, B, textbook, 1e-14, 0, "B = f0 (f1 + 1/(f1 D)) at eta_in 2.385, eta_mb 0.731");
  }
  double B, g;
  check_true(&t, vf_ks_B(0.0, 0.4, 1.2, 1, 0, &B) == VF_EDOM, "B at alpha = 0 -> EDOM");
  check_true(&t, vf_ks_B(0.3, 0.4, 1.2, -1, 0, &B) == VF_EINVAL, "B eta_in < 0 -> EINVAL");
  check_true(&t, vf_ks_B(0.3, 0.4, 1.2, 1, NAN, &B) == VF_EINVAL, "B eta_mb NaN -> EINVAL");
  check_true(&t, vf_ks_g3prime(1, 0, 1, &g) == VF_EINVAL, "g3' zero axis -> EINVAL");
  check_true(&t, vf_ks_coeffs_eval(w, 1, -0.5, 1, &c) == VF_EINVAL, "coeffs negative axis -> EINVAL");
  vf_surface_quad_free(w);
  return check_done(&t);
}
