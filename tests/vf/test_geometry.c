/* test_geometry.c -- ellipsoid geometry and the fixed-V* family
 * (docs/model.md sections 1-2). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/geometry.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

/* Prolate spheroid a > b = c, closed form S = 2 pi b^2 (1 + a asin(e)/(b e)). */
static double prolate_area(double a, double b) {
  double e = sqrt(1.0 - b * b / (a * a));
  return 2.0 * PI * b * b * (1.0 + a * asin(e) / (b * e));
}
/* Oblate spheroid a = b > c: S = 2 pi a^2 (1 + (1-e^2)/e atanh(e)). */
static double oblate_area(double a, double c) {
  double e = sqrt(1.0 - c * c / (a * a));
  return 2.0 * PI * a * a * (1.0 + (1.0 - e * e) / e * atanh(e));
}

static void carlson(check_tally *t) {
  double rg;
  vf_carlson_rg(2.385, 2.385, 2.385, &rg);
  check_close(t, rg, sqrt(2.385), 1e-15, 0, "R_G(x,x,x) = sqrt(x)");
  vf_carlson_rg(0.0, 1.37, 1.37, &rg);
  check_close(t, rg, PI * sqrt(1.37) / 4.0, 1e-15, 0, "R_G(0,y,y) = pi sqrt(y)/4");
  double r1, r2, r3;
  vf_carlson_rg(0.31, 2.7, 1.1, &r1);
  vf_carlson_rg(2.7, 1.1, 0.31, &r2);
  vf_carlson_rg(1.1, 0.31, 2.7, &r3);
  check_close(t, r2, r1, 1e-15, 0, "R_G symmetric under permutation (1)");
  check_close(t, r3, r1, 1e-15, 0, "R_G symmetric under permutation (2)");
  /* homogeneity of degree 1/2 */
  vf_carlson_rg(0.31 * 7.3, 2.7 * 7.3, 1.1 * 7.3, &r2);
  check_close(t, r2, sqrt(7.3) * r1, 1e-15, 0, "R_G homogeneous of degree 1/2");
  check_true(t, vf_carlson_rg(-1, 1, 1, &rg) == VF_EINVAL, "R_G negative argument -> EINVAL");
  check_true(t, vf_carlson_rg(0, 0, 1, &rg) == VF_EINVAL, "R_G two zeros -> EINVAL");
  check_true(t, vf_carlson_rg(NAN, 1, 1, &rg) == VF_EINVAL, "R_G NaN -> EINVAL");
}

static void ellipsoids(check_tally *t) {
  vf_ellipsoid g;
  vf_ellipsoid_eval(1.37, 1.37, 1.37, &g);
  check_close(t, g.area, 4 * PI * 1.37 * 1.37, 1e-15, 0, "sphere area");
  check_close(t, g.vstar, 1.0, 1e-15, 0, "sphere V* = 1");
  check_close(t, g.delta_s, 0.0, 0, 1e-13, "sphere Delta_S = 0");
  vf_ellipsoid_eval(2.385, 0.917, 0.917, &g);
  check_close(t, g.area, prolate_area(2.385, 0.917), 1e-14, 0, "prolate spheroid area vs closed form");
  vf_ellipsoid_eval(0.917, 2.385, 2.385, &g);
  check_close(t, g.area, oblate_area(2.385, 0.917), 1e-14, 0, "oblate spheroid area vs closed form");
  vf_ellipsoid_eval(3, 2, 1, &g);
  check_close(t, g.area, 48.882146, 0, 5e-7, "3:2:1 area (docs/model.md 3)");
  check_close(t, g.vstar, 0.7820610, 0, 5e-8, "3:2:1 V* (docs/model.md 3)");
  check_close(t, g.volume, 8 * PI, 1e-15, 0, "3:2:1 volume");
  check_close(t, g.delta_s, 4 * PI * (pow(g.vstar, -2.0 / 3.0) - 1.0), 1e-13, 0,
              "Delta_S = 4 pi (V*^-2/3 - 1)");
  check_close(t, g.alpha_d, 0.2, 1e-15, 0, "3:2:1 alpha_D = 1/5");
  vf_ellipsoid h;
  vf_ellipsoid_eval(3e-3, 2e-3, 1e-3, &h);
  check_close(t, h.vstar, g.vstar, 1e-14, 0, "V* scale invariant");
  check_true(t, vf_ellipsoid_eval(1, -1, 1, &g) == VF_EINVAL, "negative axis -> EINVAL");
  check_true(t, vf_ellipsoid_eval(1, INFINITY, 1, &g) == VF_EINVAL, "infinite axis -> EINVAL");
  check_true(t, vf_ellipsoid_eval(1, 1e-9, 1, &g) == VF_EINVAL, "degenerate axis -> EINVAL");
}

static void log_grad(check_tally *t) {
  double p = 0.4127, q = 0.5379, gp, gq, h = 1e-5;
  vf_vstar_log_grad(p, q, &gp, &gq);
  vf_ellipsoid e1, e2;
  vf_ellipsoid_eval(1, p + h, q, &e1);
  vf_ellipsoid_eval(1, p - h, q, &e2);
  check_close(t, gp, (log(e1.vstar) - log(e2.vstar)) / (2 * h), 1e-8, 0, "d lnV*/dp vs central difference");
  vf_ellipsoid_eval(1, p, q + h, &e1);
  vf_ellipsoid_eval(1, p, q - h, &e2);
  check_close(t, gq, (log(e1.vstar) - log(e2.vstar)) / (2 * h), 1e-8, 0, "d lnV*/dq vs central difference");
}

static void family(check_tally *t) {
  /* docs/model.md section 2 table: V*, alpha_max, p_min, prolate alpha_D */
  const double ref[3][4] = {{0.78, 0.531402, 0.305993, 0.497853},
                            {0.85, 0.437340, 0.391460, 0.403940},
                            {0.90, 0.356040, 0.474883, 0.324821}};
  for (int i = 0; i < 3; i++) {
    vf_family f;
    int st = vf_family_init(&f, ref[i][0], 1e-15, 200);
    check_true(t, st == VF_SUCCESS, "V* %.2f family init", ref[i][0]);
    check_close(t, f.alpha_max, ref[i][1], 0, 5e-7, "V* %.2f alpha_max", ref[i][0]);
    check_close(t, f.p_min, ref[i][2], 0, 5e-7, "V* %.2f p_min", ref[i][0]);
    check_close(t, f.alpha_prolate, ref[i][3], 0, 5e-7, "V* %.2f prolate alpha_D", ref[i][0]);
    /* the fold equations themselves */
    vf_ellipsoid g;
    double gp, gq;
    vf_ellipsoid_eval(1, f.p_min, f.q_fold, &g);
    vf_vstar_log_grad(f.p_min, f.q_fold, &gp, &gq);
    check_close(t, g.vstar, ref[i][0], 2e-15, 0, "V* %.2f fold: V*(1,p_min,q_fold) = V*", ref[i][0]);
    check_le(t, fabs(gq), 1e-14, "V* %.2f fold: d lnV*/dq = 0", ref[i][0]);
    check_close(t, f.s_max, sqrt(f.alpha_max), 1e-16, 0, "V* %.2f s_max = sqrt(alpha_max)", ref[i][0]);
    /* members: V* constant, alpha_D = alpha_max - s^2, lower/upper root order */
    double worst_v = 0, worst_a = 0;
    int order_ok = 1;
    for (int k = -10; k <= 10; k++) {
      double s = f.s_max * k / 10.3, p, q, p2, q2;
      vf_family_axes(&f, s, &p, &q);
      vf_ellipsoid_eval(1, p, q, &g);
      worst_v = fmax(worst_v, fabs(g.vstar - ref[i][0]));
      worst_a = fmax(worst_a, fabs(g.alpha_d - (f.alpha_max - s * s)));
      vf_family_axes(&f, -s, &p2, &q2);
      if (k > 0 && !(q < f.q_fold * 1.0000001 && q2 > q && p2 == p)) order_ok = 0;
    }
    check_le(t, worst_v, 2e-15, "V* %.2f family members have V* = V*", ref[i][0]);
    check_le(t, worst_a, 1e-15, "V* %.2f family members have alpha = alpha_max - s^2", ref[i][0]);
    check_true(t, order_ok, "V* %.2f s > 0 lower root, s < 0 upper root, same p", ref[i][0]);
    double axes[3];
    vf_family_axes_of_alpha(&f, 0.0, axes);
    check_close(t, axes[1], 1.0, 1e-15, 0, "V* %.2f alpha = 0 is oblate a1 = a2", ref[i][0]);
    check_true(t, axes[2] < 1.0, "V* %.2f oblate a3 < a1", ref[i][0]);
    vf_family_axes_of_alpha(&f, f.alpha_prolate, axes);
    check_close(t, axes[2], axes[1], 1e-12, 0, "V* %.2f prolate member a2 = a3 on the lower root", ref[i][0]);
    vf_family_axes_of_alpha(&f, 0.2385, axes);
    vf_ellipsoid_eval(axes[0], axes[1], axes[2], &g);
    check_close(t, g.alpha_d, 0.2385, 1e-14, 0, "V* %.2f inverse map alpha -> axes round trip", ref[i][0]);
  }
  vf_family f;
  double p, q, axes[3];
  check_true(t, vf_family_init(&f, 1.2, 1e-15, 200) == VF_EINVAL, "V* = 1.2 -> EINVAL");
  check_true(t, vf_family_init(&f, NAN, 1e-15, 200) == VF_EINVAL, "V* = NaN -> EINVAL");
  vf_family_init(&f, 0.78, 1e-15, 200);
  check_true(t, vf_family_axes(&f, 1.01 * f.s_max, &p, &q) == VF_EDOM, "s > s_max -> EDOM");
  check_true(t, vf_family_axes_of_alpha(&f, -0.01, axes) == VF_EDOM, "alpha < 0 -> EDOM");
  check_true(t, vf_family_axes_of_alpha(&f, 0.6, axes) == VF_EDOM, "alpha > alpha_max -> EDOM");
}

int main(void) {
  check_tally t = {0, 0};
  carlson(&t);
  ellipsoids(&t);
  log_grad(&t);
  family(&t);
  return check_done(&t);
}
