/* test_model.c -- the vector field in (s, theta): analytic Jacobian and
 * parameter derivatives vs central differences, chain rule to (alpha,
 * theta), fixed-point relations and the fixed-shape threshold (docs/model.md 5). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model_fd.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

typedef struct {
  double vstar, eta_in, eta_mb, shear;
  vf_f3_reading f3;
} case_t;

static vf_model *make(const vf_shape_table *tab, const case_t *c) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = c->vstar;
  p.eta_in = c->eta_in;
  p.eta_mb = c->eta_mb;
  p.shear = c->shear;
  p.kT = 0.0123;
  p.f3 = c->f3;
  int st;
  return vf_model_alloc(tab, &p, &st);
}

/* Parameter derivative by differences (one-sided third order at 0). */
static double dparam_error(vf_model *m, const double y[2], vf_param_id which) {
  const vf_params *p = vf_model_params(m);
  double p0 = which == VF_PAR_SHEAR ? p->shear : which == VF_PAR_ETA_IN ? p->eta_in : p->eta_mb;
  double an[2], fa[2], fb[2], fc[2], fd[2], h = 1e-4 * fmax(1.0, p0);
  vf_model_dparam(m, y, which, an);
  if (p0 - h >= 0) {
    vf_model_set_param(m, which, p0 + h);
    vf_model_rhs(m, y, fa);
    vf_model_set_param(m, which, p0 - h);
    vf_model_rhs(m, y, fb);
    vf_model_set_param(m, which, p0 + h / 2);
    vf_model_rhs(m, y, fc);
    vf_model_set_param(m, which, p0 - h / 2);
    vf_model_rhs(m, y, fd);
    for (int i = 0; i < 2; i++)
      fa[i] = (4 * (fc[i] - fd[i]) / h - (fa[i] - fb[i]) / (2 * h)) / 3;
  } else {
    /* third-order forward difference (parameter at its lower bound 0) */
    double fe[2];
    vf_model_set_param(m, which, p0);
    vf_model_rhs(m, y, fb);
    vf_model_set_param(m, which, p0 + h);
    vf_model_rhs(m, y, fc);
    vf_model_set_param(m, which, p0 + 2 * h);
    vf_model_rhs(m, y, fd);
    vf_model_set_param(m, which, p0 + 3 * h);
    vf_model_rhs(m, y, fe);
    for (int i = 0; i < 2; i++) fa[i] = (-11 * fb[i] + 18 * fc[i] - 9 * fd[i] + 2 * fe[i]) / (6 * h);
  }
  vf_model_set_param(m, which, p0);
  double scale = fmax(fabs(fa[0]), fabs(fa[1])) + 1e-12;
  return fmax(fabs(an[0] - fa[0]), fabs(an[1] - fa[1])) / scale;
}

static void derivatives(check_tally *t, const vf_shape_table *tab, const case_t *c) {
  vf_model *m = make(tab, c);
  double sm = vf_model_s_max(m);
  const double sf[] = {-0.3, -1e-3, 0.0, 1e-6, 1e-3, 0.05, 0.3, 0.6, 0.9, 0.99, 0.999};
  const double th[] = {-0.7, 0.1234, 0.9, 2.385};
  const char *pname[3] = {"shear", "eta_in", "eta_mb"};
  for (size_t k = 0; k < sizeof sf / sizeof sf[0]; k++) {
    for (int l = 0; l < 4; l += 3 - (int)(k % 2)) {
      double y[2] = {sf[k] * sm, th[l]};
      check_le(t, model_jac_error(m, y, 1e-5 * sm), 2e-8, "V* %.2f eta_in %g: J vs differences at s/s_max %+g, theta %g",
               c->vstar, c->eta_in, sf[k], th[l]);
      for (int q = 0; q < 3; q++)
        check_le(t, dparam_error(m, y, (vf_param_id)q), 2e-8,
                 "V* %.2f eta_in %g: d f/d %s vs differences at s/s_max %+g, theta %g", c->vstar,
                 c->eta_in, pname[q], sf[k], th[l]);
    }
  }
  /* at the fold s = 0 the flow points into s > 0 for every theta (so s < 0 is
   * reached only by a numerical overshoot) */
  int inward = 1;
  for (int k = 0; k < 16; k++) {
    double y0[2] = {0.0, -1.5 + 0.2385 * k}, f0[2];
    vf_model_rhs(m, y0, f0);
    inward &= f0[0] > 0;
  }
  check_true(t, inward, "V* %.2f: ds/dt > 0 at s = 0 for 16 angles", c->vstar);
  /* chain rule: d alpha/dt = -2 s ds/dt, theta equation identical */
  double worst = 0;
  for (int k = 1; k <= 9; k++) {
    double y[2] = {sm * k / 9.7, 0.2385 * k}, f[2], da, dt;
    vf_model_rhs(m, y, f);
    vf_model_rhs_alpha(m, vf_model_alpha_of_s(m, y[0]), y[1], &da, &dt);
    worst = fmax(worst, fabs(da + 2 * y[0] * f[0]) / (fabs(da) + 1e-12));
    worst = fmax(worst, fabs(dt - f[1]) / (fabs(dt) + 1e-12));
  }
  check_le(t, worst, 1e-12, "V* %.2f: rhs_alpha = chain rule of rhs", c->vstar);
  double da, dt;
  vf_model_rhs_alpha(m, vf_model_alpha_max(m), 0.4, &da, &dt);
  check_close(t, da, 0.0, 0, 1e-300, "V* %.2f: d alpha/dt = 0 at alpha_max (P = 0)", c->vstar);
  /* noise: |g_s| 2 s = sqrt(2 kT A0 P / V*), g_theta = sqrt(kT/(4 pi)) */
  double y[2] = {0.4127 * sm, 0.3}, g[2], A0, A1;
  vf_model_noise(m, y, g);
  vf_model_coefficients(m, &A0, &A1);
  double alpha = vf_model_alpha_of_s(m, y[0]), am = vf_model_alpha_max(m);
  double P = 1 - (alpha / am) * (alpha / am);
  check_close(t, g[0] * 2 * y[0], sqrt(2 * 0.0123 * A0 * P / c->vstar), 1e-13, 0, "V* %.2f: alpha noise amplitude", c->vstar);
  check_close(t, g[1], sqrt(0.0123 / (4 * PI)), 1e-15, 0, "V* %.2f: theta noise amplitude", c->vstar);
  check_close(t, A0 / A1, 3 / (16 * PI), 1e-15, 0, "V* %.2f: A0/A1 = 3/(16 pi)", c->vstar);
  vf_model_free(m);
}

/* Newton on rhs = 0 with the analytic Jacobian. */
static int newton(const vf_model *m, double y[2]) {
  for (int it = 0; it < 50; it++) {
    double f[2], J[4];
    if (vf_model_rhs(m, y, f) || vf_model_jac(m, y, J)) return 0;
    double det = J[0] * J[3] - J[1] * J[2];
    double dy0 = (J[3] * f[0] - J[1] * f[1]) / det, dy1 = (-J[2] * f[0] + J[0] * f[1]) / det;
    y[0] -= dy0;
    y[1] -= dy1;
    if (fabs(dy0) + fabs(dy1) < 1e-15) return 1;
  }
  return 0;
}

static void fixed_points(check_tally *t, const vf_shape_table *tab, const case_t *c) {
  vf_model *m = make(tab, c);
  double y[2] = {vf_shape_table_s_prolate(tab), 0.3}, f[2];
  int ok = newton(m, y);
  check_true(t, ok, "V* %.2f eta_in %g shear %g: Newton converges to a tank-treading fixed point", c->vstar,
             c->eta_in, c->shear);
  vf_model_rhs(m, y, f);
  check_le(t, fmax(fabs(f[0]), fabs(f[1])), 1e-13, "V* %.2f: residual at the fixed point", c->vstar);
  vf_shape_point pt;
  vf_shape_table_eval(tab, y[0], &pt);
  double B = vf_model_B(m, pt.alpha);
  check_close(t, cos(2 * y[1]), 1 / B, 1e-12, 0, "V* %.2f: cos 2theta = 1/B (docs/model.md 5)", c->vstar);
  check_close(t, sin(2 * y[1]), 3 * pt.dF_dalpha / (16 * PI * c->vstar * c->shear), 1e-10, 1e-12,
              "V* %.2f: sin 2theta = 3 F'/(16 pi V* shear) (docs/model.md 5)", c->vstar);
  check_true(t, y[1] > 0 && y[1] < PI / 4, "V* %.2f: 0 < theta < pi/4 on the usual branch", c->vstar);
  vf_model_free(m);
}

static void threshold(check_tally *t, double vstar, double ref) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(vstar, NULL, &st);
  case_t c = {vstar, 1.0, 0.0, 1.0, VF_F3_DEVIATORIC};
  vf_model *m = make(tab, &c);
  double ap = vf_shape_table_alpha_prolate(tab), lo = 1.0, hi = 50.0;
  /* B(prolate) decreases with eta_in; bisection for B = 1 */
  for (int it = 0; it < 200 && hi - lo > 1e-13; it++) {
    double mid = 0.5 * (lo + hi);
    vf_model_set_param(m, VF_PAR_ETA_IN, mid);
    if (vf_model_B(m, ap) > 1) lo = mid; else hi = mid;
  }
  double eta_c = 0.5 * (lo + hi);
  check_close(t, eta_c, ref, 0, 5e-4, "V* %.2f: fixed-shape threshold eta_in^c (docs/model.md 6)", vstar);
  /* closed-form inversion with f2 from the direct formula (no table) */
  double p = (1 - ap) / (1 + ap), f2, a2 = ap * ap;
  vf_ks_f2(1.0, p, p, &f2);
  double b1 = 2 * ap / (1 + a2), b2 = (1 - a2) * (1 - a2) / (2 * ap * (1 + a2));
  check_close(t, eta_c, 1 + (b2 / (1 - b1) - 1) / f2, 1e-10, 0, "V* %.2f: threshold = closed-form inversion", vstar);
  vf_model_free(m);
  vf_shape_table_free(tab);
}

static void bad_input(check_tally *t, const vf_shape_table *tab) {
  vf_params p;
  char msg[128];
  vf_params_default(&p);
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_SUCCESS, "default parameters valid");
  p.vstar = 1.2;
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_EINVAL && strstr(msg, "vstar"), "vstar 1.2 rejected: %s", msg);
  /* the range is the shape table's: both limits accepted, the doubles just
   * outside rejected, and the message states the limits */
  char want[64];
  snprintf(want, sizeof want, "[%g, %g]", VF_VSTAR_MIN, VF_VSTAR_MAX);
  check_true(t, strstr(msg, want) != NULL, "vstar message names the range %s", want);
  p.vstar = VF_VSTAR_MIN;
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_SUCCESS, "vstar = VF_VSTAR_MIN accepted");
  p.vstar = VF_VSTAR_MAX;
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_SUCCESS, "vstar = VF_VSTAR_MAX accepted");
  p.vstar = nextafter(VF_VSTAR_MIN, 0.0);
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_EINVAL, "vstar just below VF_VSTAR_MIN rejected");
  p.vstar = nextafter(VF_VSTAR_MAX, 1.0);
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_EINVAL, "vstar just above VF_VSTAR_MAX rejected");
  vf_params_default(&p);
  p.eta_in = -0.5;
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_EINVAL && strstr(msg, "eta_in"), "eta_in < 0 rejected: %s", msg);
  vf_params_default(&p);
  p.shear = NAN;
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_EINVAL && strstr(msg, "shear"), "shear NaN rejected: %s", msg);
  vf_params_default(&p);
  p.eta_mb = -1;
  check_true(t, vf_params_check(&p, msg, sizeof msg) == VF_EINVAL && strstr(msg, "eta_mb"), "eta_mb < 0 rejected: %s", msg);
  int st;
  vf_params_default(&p);
  p.vstar = 0.85; /* table is 0.78 */
  check_true(t, vf_model_alloc(tab, &p, &st) == NULL && st == VF_EINVAL, "V* mismatch with table -> EINVAL");
  vf_params_default(&p);
  vf_model *m = vf_model_alloc(tab, &p, &st);
  check_true(t, vf_model_set_param(m, VF_PAR_ETA_IN, -1) == VF_EINVAL && vf_model_params(m)->eta_in == 1.0,
             "set_param eta_in -1 -> EINVAL, parameters unchanged");
  double sm = vf_model_s_max(m), f[2] = {7, 7}, J[4], g[2];
  double y1[2] = {sm, 0.1}, y2[2] = {-sm, 0.1}, y3[2] = {NAN, 0.1}, y4[2] = {0.1, INFINITY};
  check_true(t, vf_model_rhs(m, y1, f) == VF_EDOM && f[0] == 7, "rhs at s = s_max -> EDOM, output untouched");
  check_true(t, vf_model_rhs(m, y2, f) == VF_EDOM, "rhs at s = -s_max -> EDOM");
  check_true(t, vf_model_rhs(m, y3, f) == VF_EDOM, "rhs at s = NaN -> EDOM");
  check_true(t, vf_model_rhs(m, y4, f) == VF_EDOM, "rhs at theta = inf -> EDOM");
  check_true(t, vf_model_jac(m, y1, J) == VF_EDOM, "jac at s = s_max -> EDOM");
  check_true(t, vf_model_noise(m, y3, g) == VF_EDOM, "noise at s = NaN -> EDOM");
  double da, dt;
  check_true(t, vf_model_rhs_alpha(m, 0.0, 0.1, &da, &dt) == VF_EDOM, "rhs_alpha at alpha = 0 -> EDOM");
  check_true(t, isinf(vf_model_B(m, 0.0)), "B(alpha = 0) = +inf");
  double y5[2] = {0.999999 * sm, 0.1};
  check_true(t, vf_model_rhs(m, y5, f) == VF_SUCCESS && isfinite(f[0]) && isfinite(f[1]), "rhs finite just below s_max");
  vf_model_free(m);
}

int main(void) {
  check_tally t = {0, 0};
  const case_t cases[3] = {{0.78, 1.0, 2.9, 1.8, VF_F3_DEVIATORIC},
                           {0.85, 2.385, 0.37, 3.1, VF_F3_FULL},
                           {0.90, 6.0, 0.0, 17.0, VF_F3_DEVIATORIC}};
  for (int i = 0; i < 3; i++) {
    int st;
    vf_shape_table *tab = vf_shape_table_alloc(cases[i].vstar, NULL, &st);
    check_true(&t, tab != NULL, "V* %.2f table", cases[i].vstar);
    derivatives(&t, tab, &cases[i]);
    vf_shape_table_free(tab);
  }
  const case_t tt[2] = {{0.78, 2.385, 0.0, 3.7, VF_F3_DEVIATORIC}, {0.90, 1.0, 0.731, 2.385, VF_F3_FULL}};
  for (int i = 0; i < 2; i++) {
    int st;
    vf_shape_table *tab = vf_shape_table_alloc(tt[i].vstar, NULL, &st);
    fixed_points(&t, tab, &tt[i]);
    vf_shape_table_free(tab);
  }
  threshold(&t, 0.78, 3.978);
  threshold(&t, 0.85, 4.535);
  threshold(&t, 0.90, 5.269);
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, &st);
  bad_input(&t, tab);
  vf_shape_table_free(tab);
  return check_done(&t);
}
