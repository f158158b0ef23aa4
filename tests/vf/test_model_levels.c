/* test_model_levels.c -- the model levels of model.h (docs/model_levels.md):
 * defaults select today's model, Jacobian and parameter derivatives of every
 * level and friction against central differences, the level geometry, the
 * qs-mb friction, the fixed-shape thresholds against the Keller-Skalak
 * module, and the cubic coefficient C3 as the V* -> 1 limit of the exact
 * ellipsoid energies. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model_fd.h"
#include "vesflow/energy.h"
#include "vesflow/geometry.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

static vf_model *make(const vf_shape_table *tab, vf_model_level level, vf_friction fr,
                      double eta_in, double eta_mb, double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.level = level;
  p.friction = fr;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  p.shear = shear;
  int st;
  return vf_model_alloc(tab, &p, &st);
}

/* Worst error of d f/d p against a central difference in the parameter. */
static double dparam_error(vf_model *m, const double y[2]) {
  static const vf_param_id ids[3] = {VF_PAR_SHEAR, VF_PAR_ETA_IN, VF_PAR_ETA_MB};
  double worst = 0;
  for (int k = 0; k < 3; k++) {
    vf_params p = *vf_model_params(m);
    double *v = ids[k] == VF_PAR_SHEAR ? &p.shear : ids[k] == VF_PAR_ETA_IN ? &p.eta_in : &p.eta_mb;
    double v0 = *v, h = 1e-5 * fmax(1.0, v0), df[2], fp[2], fm[2];
    if (vf_model_dparam(m, y, ids[k], df) != VF_SUCCESS) return INFINITY;
    *v = v0 + h;
    vf_model_set_params(m, &p);
    vf_model_rhs(m, y, fp);
    *v = v0 - h;
    vf_model_set_params(m, &p);
    vf_model_rhs(m, y, fm);
    *v = v0;
    vf_model_set_params(m, &p);
    for (int i = 0; i < 2; i++) {
      double fd = (fp[i] - fm[i]) / (2 * h), scale = fabs(fd) + fabs(df[i]) + 1e-9;
      worst = fmax(worst, fabs(fd - df[i]) / scale);
    }
  }
  return worst;
}

static void check_defaults(check_tally *t, const vf_shape_table *tab) {
  vf_params p, z;
  vf_params_default(&p);
  memset(&z, 0, sizeof z);
  check_true(t, p.level == VF_MODEL_ELLIPSOID && p.friction == VF_FRICTION_KS &&
                    p.alpha_fixed == 0.0 && VF_MODEL_ELLIPSOID == 0 && VF_FRICTION_KS == 0,
             "defaults: ellipsoid level, Keller-Skalak friction, alpha_fixed 0 (all zero)");
  p.vstar = 0.9;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  check_close(t, vf_model_alpha_max(m), vf_shape_table_alpha_max(tab), 0, 0,
              "ellipsoid: alpha_max is the table's");
  vf_model_free(m);
  p.level = (vf_model_level)7;
  check_true(t, vf_params_check(&p, NULL, 0) == VF_EINVAL, "level 7 refused");
  p.level = VF_MODEL_QS_CUBIC;
  p.friction = (vf_friction)2;
  check_true(t, vf_params_check(&p, NULL, 0) == VF_EINVAL, "friction 2 refused");
  p.friction = VF_FRICTION_KS;
  p.level = VF_MODEL_FIXED_SHAPE;
  p.alpha_fixed = 0.999 * vf_shape_table_alpha_max(tab) + 0.01;
  check_true(t, vf_model_alloc(tab, &p, NULL) == NULL,
             "fixed-shape: alpha_fixed beyond alpha_max refused at alloc");
  check_true(t, strcmp(vf_model_level_name(VF_MODEL_QS_HARMONIC), "qs-harmonic") == 0 &&
                    vf_model_level_name((vf_model_level)9) == NULL,
             "level names");
}

static void check_derivatives(check_tally *t, const vf_shape_table *tab) {
  static const char *names[4] = {"ellipsoid", "qs-harmonic", "qs-cubic", "fixed-shape"};
  for (int lv = 0; lv < 4; lv++)
    for (int fr = 0; fr < 2; fr++) {
      vf_model *m = make(tab, (vf_model_level)lv, (vf_friction)fr, 2.385, 0.77, 3.7);
      double sm = vf_model_s_max(m), worst_j = 0, worst_p = 0;
      const double fr_s[4] = {0.013, 0.37, 0.71, 0.93}, th[3] = {-0.61, 0.083, 0.47};
      for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++) {
          double y[2] = {fr_s[i] * sm, th[k]};
          worst_j = fmax(worst_j, model_jac_error(m, y, 1e-4));
          worst_p = fmax(worst_p, dparam_error(m, y));
        }
      check_le(t, worst_j, 1e-7, "%s, friction %s: Jacobian vs differences", names[lv],
               fr ? "qs-mb" : "ks");
      check_le(t, worst_p, 1e-7, "%s, friction %s: d f/d (shear, eta_in, eta_mb) vs differences",
               names[lv], fr ? "qs-mb" : "ks");
      vf_model_free(m);
    }
}

/* qs-mb friction: A0, A1 with 32 + 23 eta_in + 16 eta_mb. */
static void check_friction(check_tally *t, const vf_shape_table *tab) {
  vf_model *m = make(tab, VF_MODEL_ELLIPSOID, VF_FRICTION_QS_MB, 2.385, 0.77, 1.0);
  double A0, A1, den = 32.0 + 23.0 * 2.385 + 16.0 * 0.77;
  vf_model_coefficients(m, &A0, &A1);
  check_close(t, A1, 30.0 / den, 1e-15, 0, "qs-mb friction: A1 = 30/(32 + 23 eta_in + 16 eta_mb)");
  check_close(t, A0, 45.0 / (8.0 * PI * den), 1e-15, 0, "qs-mb friction: A0 = 45/[8 pi (...)]");
  /* the same A0, A1 as the paper's friction at eta_in + 16 eta_mb / 23 */
  vf_model *k = make(tab, VF_MODEL_ELLIPSOID, VF_FRICTION_KS, 2.385 + 16.0 * 0.77 / 23.0, 0.77, 1.0);
  double K0, K1;
  vf_model_coefficients(k, &K0, &K1);
  check_close(t, A1, K1, 1e-14, 0, "qs-mb friction = paper's at eta_in + 16 eta_mb/23 (A1)");
  vf_model_free(k);
  vf_model_free(m);
}

/* Fixed-shape thresholds: B of the rest prolate = 1 (docs/model.md 6). */
static void check_fixed_shape(check_tally *t) {
  const double vs[3] = {0.78, 0.85, 0.90}, want[3] = {3.978, 4.535, 5.269};
  for (int i = 0; i < 3; i++) {
    vf_shape_table *tab = vf_shape_table_alloc(vs[i], NULL, NULL);
    vf_model *m = make(tab, VF_MODEL_FIXED_SHAPE, VF_FRICTION_KS, 1.0, 0.0, 2.385);
    double s0 = sqrt(vf_model_alpha_max(m) - vf_model_alpha_rest(m)), eta_c = NAN;
    vf_model_visc_for_B(m, s0, 1.0, VF_PAR_ETA_IN, &eta_c);
    /* independent: bisection on the Keller-Skalak module's B */
    vf_shape_point sp;
    vf_shape_table_eval(tab, vf_shape_table_s_prolate(tab), &sp);
    double lo = 0, hi = 20, B;
    for (int k = 0; k < 200; k++) {
      double mid = 0.5 * (lo + hi);
      vf_ks_B(sp.alpha, sp.f2, sp.f3dev, mid, 0.0, &B);
      if (B > 1.0) lo = mid; else hi = mid;
    }
    check_close(t, eta_c, 0.5 * (lo + hi), 1e-12, 0, "fixed-shape V* %.2f: eta_in^c vs vf_ks_B = 1", vs[i]);
    check_close(t, eta_c, want[i], 0, 6e-4, "fixed-shape V* %.2f: eta_in^c vs docs/model.md", vs[i]);
    /* the level's field: a tank-treading point exists just below, none just above */
    int found[2] = {0, 0};
    for (int side = 0; side < 2; side++) {
      vf_params p = *vf_model_params(m);
      p.eta_in = eta_c * (side ? 1.0 + 1e-6 : 1.0 - 1e-6);
      vf_model_set_params(m, &p);
      for (int k = 0; k <= 2000; k++) {
        double y[2] = {s0, -PI / 4 + PI / 2 * k / 2000.0}, f[2];
        vf_model_rhs(m, y, f);
        if (f[1] >= 0) found[side] = 1;
        if (fabs(f[0]) > 1e-14) found[side] = -1;
      }
    }
    check_true(t, found[0] == 1 && found[1] == 0,
               "fixed-shape V* %.2f: d theta/dt = 0 reachable below eta_in^c, not above, ds/dt = 0 at s0",
               vs[i]);
    vf_model_free(m);
    vf_shape_table_free(tab);
  }
}

/* C3 = lim (F_oblate - F_prolate) / (2 Delta_S^1.5) of the exact energies. */
static double vstar_of(double a1, double a2, double a3) {
  vf_ellipsoid g;
  vf_ellipsoid_eval(a1, a2, a3, &g);
  return g.vstar;
}

static double c3_estimate(const vf_surface_quad *w, double V, double *delta) {
  double lo = 0.05, hi = 1, qo, pp;
  for (int k = 0; k < 200; k++) { double m = 0.5 * (lo + hi); if (vstar_of(1, 1, m) < V) lo = m; else hi = m; }
  qo = 0.5 * (lo + hi);
  lo = 0.05, hi = 1;
  for (int k = 0; k < 200; k++) { double m = 0.5 * (lo + hi); if (vstar_of(1, m, m) < V) lo = m; else hi = m; }
  pp = 0.5 * (lo + hi);
  vf_surface_integrals ob, pr;
  vf_surface_quad_eval(w, 1, 1, qo, &ob);
  vf_surface_quad_eval(w, 1, pp, pp, &pr);
  *delta = 4 * PI * (pow(V, -2.0 / 3.0) - 1);
  return (ob.F - pr.F) / (2 * pow(*delta, 1.5));
}

static void check_c3_limit(check_tally *t) {
  vf_surface_quad *w = vf_surface_quad_alloc(128, 128, NULL);
  const double vs[4] = {0.999, 0.9995, 0.9998, 0.9999};
  double c[4], d[4];
  for (int i = 0; i < 4; i++) c[i] = c3_estimate(w, vs[i], &d[i]);
  /* the error is O(Delta_S): linear extrapolation to Delta_S = 0 from two pairs */
  double e1 = (c[0] * d[1] - c[1] * d[0]) / (d[1] - d[0]);
  double e2 = (c[2] * d[3] - c[3] * d[2]) / (d[3] - d[2]);
  printf("# C3 estimates: V* 0.999 %.9f, 0.9999 %.9f; extrapolated %.9f, %.9f\n", c[0], c[3], e1, e2);
  check_close(t, e2, e1, 0, 2e-8, "C3 extrapolation converges (two pairs of V*)");
  check_close(t, e2, 2.0 / 7.0 * sqrt(10.0 / PI), 0, 1e-8, "C3 limit = (2/7) sqrt(10/pi) = 0.5097497");
  check_le(t, fabs(c[3] - e2), 3e-5, "C3 at V* 0.9999 within O(Delta_S) of the limit");
  /* the qs-cubic energy uses it: F_oblate - F_prolate = 2 C3 Delta^1.5 on the circle */
  vf_shape_table *tab = vf_shape_table_alloc(0.95, NULL, NULL);
  vf_model *m = make(tab, VF_MODEL_QS_CUBIC, VF_FRICTION_KS, 1, 0, 1);
  double am = vf_model_alpha_max(m), dl = 4 * PI * (pow(0.95, -2.0 / 3.0) - 1);
  check_close(t, am, 0.25 * sqrt(15.0 / (2 * PI)) * sqrt(dl), 1e-15, 0,
              "qs levels: alpha_max = sqrt(15/2pi)/2 sqrt(Delta_S)/2");
  check_close(t, vf_model_bending_ds(m, sqrt(am - vf_model_alpha_rest(m))), 0, 0, 1e-13,
              "qs-cubic: dF/ds = 0 at the rest shape alpha = am cos(pi/6)");
  vf_model_free(m);
  vf_shape_table_free(tab);
  vf_surface_quad_free(w);
}

int main(void) {
  check_tally t = {0, 0};
  vf_shape_table *tab = vf_shape_table_alloc(0.9, NULL, NULL);
  check_defaults(&t, tab);
  check_derivatives(&t, tab);
  check_friction(&t, tab);
  vf_shape_table_free(tab);
  check_fixed_shape(&t);
  check_c3_limit(&t);
  return check_done(&t);
}
