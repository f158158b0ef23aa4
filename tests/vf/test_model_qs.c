/* test_model_qs.c -- the quasi-spherical levels against their closed forms
 * (docs/model_levels.md).
 *
 * qs-harmonic: the first integral along trajectories of the library's
 * integrator, the tank-treading condition A1 >= am, the centre (am - A1
 * shape, theta 0) and the small-orbit period 2 pi/(shear sqrt(1 - (A1/am)^2))
 * from the Jacobian and from integration.
 * qs-cubic: in the scaled pair (Lambda, S) the Hopf curve chi = pi/4,
 * Lambda^-2 = 1/2 + S^2, omega = shear sqrt(1/2 - 2 S^2), the fold curve
 * S^2(chi), the Bogdanov-Takens point (Lambda, S) = (2/sqrt 3, 1/2) and the
 * cusp, at two V*; the finder's fixed points and stability against a
 * brute-force scan of the field. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vesflow/boundary.h"
#include "vesflow/classify.h"
#include "vesflow/dynamics.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846
#define QS_K 0.7725484040463791 /* sqrt(15/2pi)/2 */
#define QS_C3 0.5097497474722203

static vf_model *make(const vf_shape_table *tab, vf_model_level level, double eta_in,
                      double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.level = level;
  p.eta_in = eta_in;
  p.shear = shear;
  return vf_model_alloc(tab, &p, NULL);
}

static double A1_of(const vf_model *m) {
  double A0, A1;
  vf_model_coefficients(m, &A0, &A1);
  return A1;
}

/* ---- qs-harmonic --------------------------------------------------------- */

typedef struct {
  const vf_model *m;
  double I0, worst;    /* first integral at the start, worst relative drift */
  double t_up[64];     /* upward theta = 0 crossings */
  int n_up;
  double prev_theta, prev_t;
} harm_run;

static int harm_sample(const vf_dyn_sample *smp, void *params) {
  harm_run *r = params;
  double I;
  if (vf_model_first_integral(r->m, smp->alpha, smp->theta, &I) == VF_SUCCESS) {
    if (smp->t == 0) r->I0 = I;
    r->worst = fmax(r->worst, fabs(I - r->I0) / fabs(r->I0));
  }
  if (smp->t > 0 && r->prev_theta < 0 && smp->theta >= 0 && r->n_up < 64) {
    double f = -r->prev_theta / (smp->theta - r->prev_theta); /* linear: dt_out tiny */
    r->t_up[r->n_up++] = r->prev_t + f * (smp->t - r->prev_t);
  }
  r->prev_theta = smp->theta;
  r->prev_t = smp->t;
  return 0;
}

static harm_run harm_integrate(const vf_model *m, double alpha0, double theta0, double t_end,
                               double dt_out) {
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  dp.method = VF_ODE_ADAPTIVE;
  dp.ode.rtol = 1e-12;
  dp.ode.atol = 1e-14;
  dp.t_end = t_end;
  dp.dt_out = dt_out;
  harm_run r;
  memset(&r, 0, sizeof r);
  r.m = m;
  r.prev_theta = theta0;
  vf_dyn *d = vf_dyn_alloc(m, &dp, NULL);
  vf_dyn_set(d, alpha0, theta0);
  vf_dyn_run(d, harm_sample, &r);
  vf_dyn_free(d);
  return r;
}

static void check_harmonic(check_tally *t, const vf_shape_table *tab) {
  const double shear = 2.385;
  /* eta_in above the tank-treading limit: A1 < am, a centre inside */
  vf_model *m = make(tab, VF_MODEL_QS_HARMONIC, 3.17, shear);
  double am = vf_model_alpha_max(m), A1 = A1_of(m);
  double eta_c = (30.0 / am - 32.0) / 23.0, visc;
  vf_model_visc_for_B(m, 0.0, 1.0, VF_PAR_ETA_IN, &visc);
  check_close(t, visc, eta_c, 1e-13, 0, "harmonic: tank-treading limit A1 = am at eta_in = (30/am - 32)/23");
  double yc[2] = {sqrt(am - A1), 0.0}, f[2], J[4];
  vf_model_rhs(m, yc, f);
  vf_model_jac(m, yc, J);
  check_le(t, fmax(fabs(f[0]), fabs(f[1])), 1e-15 * shear, "harmonic: centre (alpha = A1, theta = 0) is a fixed point");
  double omega = shear * sqrt(1.0 - (A1 / am) * (A1 / am));
  check_le(t, fabs(J[0] + J[3]), 1e-14 * shear, "harmonic: tr J = 0 at the centre");
  check_close(t, sqrt(J[0] * J[3] - J[1] * J[2]), omega, 1e-13, 0,
              "harmonic: omega = shear sqrt(1 - (A1/am)^2) from the Jacobian");
  /* a small orbit: period from the integrator */
  harm_run r = harm_integrate(m, A1 * (1.0 + 1e-3), 0.0, 6.2 * 2 * PI / omega, 1e-3);
  double T = r.n_up >= 5 ? (r.t_up[r.n_up - 1] - r.t_up[0]) / (r.n_up - 1) : NAN;
  check_close(t, T, 2 * PI / omega, 2e-6, 0, "harmonic: small-orbit period (integrated, %d crossings)", r.n_up);
  check_le(t, r.worst, 1e-10, "harmonic: first integral along the small orbit (rtol 1e-12)");
  /* a large vacillating-breathing orbit and a tumbling orbit */
  r = harm_integrate(m, 0.5 * A1, 0.0, 40.0, 1e-2);
  check_le(t, r.worst, 1e-9, "harmonic: first integral along a large orbit (alpha0 = A1/2)");
  check_true(t, r.n_up >= 3, "harmonic: the large orbit returns (%d upward crossings)", r.n_up);
  r = harm_integrate(m, 0.95 * am, -0.7, 40.0, 1e-2);
  check_le(t, r.worst, 1e-9, "harmonic: first integral along a tumbling orbit");
  /* the integral distinguishes neighbouring orbits: a continuum, no attractor */
  double I1, I2;
  vf_model_first_integral(m, 0.5 * A1, 0.0, &I1);
  vf_model_first_integral(m, 0.51 * A1, 0.0, &I2);
  check_true(t, fabs(I1 - I2) > 1e-4 * fabs(I1), "harmonic: neighbouring orbits keep distinct integrals");
  /* the classifier: a closed orbit here is one of a continuum */
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, NULL);
  const double a0[2] = {0.5 * A1, 0.95 * am}, th0[2] = {0.0, -0.7};
  for (int k = 0; k < 2; k++) {
    vf_attractor at;
    int st = vf_classify(cw, a0[k], th0[k], &at);
    check_true(t, st == VF_SUCCESS && at.kind == VF_ATTR_NOT_LIMIT_CYCLE,
               "harmonic: classifier says %s from (%.4f, %.2f) (status %d)",
               vf_attractor_name(at.kind), a0[k], th0[k], st);
  }
  vf_classify_free(cw);
  vf_model_free(m);

  /* below the limit: tank-treading at the circle's end s = 0 */
  m = make(tab, VF_MODEL_QS_HARMONIC, 1.3, shear);
  am = vf_model_alpha_max(m);
  A1 = A1_of(m);
  check_true(t, A1 > am, "harmonic: eta_in 1.3 below the limit (A1 %.4f > am %.4f)", A1, am);
  double ytt[2] = {0.0, 0.5 * acos(am / A1)};
  vf_model_rhs(m, ytt, f);
  vf_model_jac(m, ytt, J);
  check_le(t, fmax(fabs(f[0]), fabs(f[1])), 1e-15 * shear, "harmonic: tank-treading at s = 0, cos 2theta = am/A1");
  check_true(t, J[0] < 0 && J[3] < 0 && J[1] == 0.0, "harmonic: it is a stable node (J triangular, both < 0)");
  cw = vf_classify_alloc(m, NULL, NULL);
  vf_attractor at;
  int st = vf_classify(cw, 0.5 * am, 0.3, &at);
  check_true(t, st == VF_SUCCESS && at.kind == VF_ATTR_TANK_TREADING,
             "harmonic below the limit: classifier says %s", vf_attractor_name(at.kind));
  vf_classify_free(cw);
  vf_model_free(m);
}

/* ---- qs-cubic: closed forms in (Lambda, S) ------------------------------- */

/* Fold curve: S^2(chi) where det J = 0 (docs/model_levels.md). */
static double fold_S2(double c) {
  return -pow(sin(c), 4) * cos(c) /
         (cos(3 * c) * (3 * sin(3 * c) * sin(c) + cos(3 * c) * cos(c)));
}
/* 1/Lambda^2 = a^2 at a fixed point at chi with S. */
static double a2_of(double c, double S) {
  return cos(c) * cos(c) + S * S * cos(3 * c) * cos(3 * c) / (sin(c) * sin(c));
}

/* Model at (a = 1/Lambda, S) for V*: eta_in from A1 = a am, shear from S. */
static vf_model *make_scaled(const vf_shape_table *tab, double a, double S) {
  double V = vf_shape_table_vstar(tab), dl = 4 * PI * (pow(V, -2.0 / 3.0) - 1);
  double am = QS_K * sqrt(dl) / 2, A1 = a * am, eta = (30.0 / A1 - 32.0) / 23.0;
  double shear = 0.6 * QS_K * QS_C3 * dl * a / (V * S);
  vf_model *m = make(tab, VF_MODEL_QS_CUBIC, eta, shear);
  double L, Sm;
  vf_model_qs_scaled(m, &L, &Sm);
  if (!(fabs(L * a - 1) < 1e-12 && fabs(Sm / S - 1) < 1e-12)) {
    vf_model_free(m);
    return NULL;
  }
  return m;
}

/* The fixed point at chi (theta from a cos 2theta = cos chi, a sin 2theta = S cos3chi/sin chi). */
static void point_at(const vf_model *m, double c, double a, double S, double y[2]) {
  double am = vf_model_alpha_max(m);
  y[0] = sqrt(am * (1 - cos(c)));
  y[1] = 0.5 * atan2(S * cos(3 * c) / (a * sin(c)), cos(c) / a);
}

static void check_cubic_point(check_tally *t, const vf_shape_table *tab, const char *what,
                              double c, double a, double S, int want_tr0, int want_det0) {
  vf_model *m = make_scaled(tab, a, S);
  double V = vf_shape_table_vstar(tab);
  if (!check_true(t, m != NULL, "%s V* %.2f: model at (Lambda, S) = (%.6f, %.6f), pair round trip", what, V, 1 / a, S))
    return;
  double y[2], f[2], J[4], g = vf_model_params(m)->shear;
  point_at(m, c, a, S, y);
  vf_model_rhs(m, y, f);
  vf_model_jac(m, y, J);
  double scale = g * (fabs(J[0]) + fabs(J[1]) + fabs(J[2]) + fabs(J[3]));
  check_le(t, fmax(fabs(f[0]), fabs(f[1])) / g, 1e-13, "%s V* %.2f: closed-form point is a fixed point", what, V);
  double tr = J[0] + J[3], det = J[0] * J[3] - J[1] * J[2];
  if (want_tr0) check_le(t, fabs(tr) / (fabs(J[0]) + fabs(J[3])), 1e-12, "%s V* %.2f: tr J = 0", what, V);
  if (want_det0) check_le(t, fabs(det) / (scale * scale / (g * g)), 1e-12, "%s V* %.2f: det J = 0", what, V);
  if (want_tr0 && !want_det0)
    check_close(t, sqrt(det), g * sqrt(0.5 - 2 * S * S), 1e-11, 0,
                "%s V* %.2f: Hopf frequency = shear sqrt(1/2 - 2 S^2) vs eigenvalues", what, V);
  vf_model_free(m);
}

/* Cusp: S^2(chi) of the fold curve is stationary (bisection on a centred difference). */
static double cusp_chi(void) {
  double lo = 0.6, hi = 0.75;
  for (int k = 0; k < 60; k++) {
    double mid = 0.5 * (lo + hi), h = 1e-6;
    double d = fold_S2(mid + h) - fold_S2(mid - h);
    if (d < 0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void check_cubic_closed_forms(check_tally *t, const vf_shape_table *tab) {
  double cH = PI / 4;
  check_close(t, fold_S2(cH), 0.25, 1e-14, 0, "cubic: fold and Hopf meet at chi = pi/4, S = 1/2 (BT)");
  check_close(t, sqrt(a2_of(cH, 0.5)), sqrt(3.0) / 2, 1e-15, 0, "cubic: BT at 1/Lambda = sqrt(3)/2");
  check_cubic_point(t, tab, "BT", cH, sqrt(3.0) / 2, 0.5, 1, 1);
  check_cubic_point(t, tab, "Hopf S 0.3", cH, sqrt(0.5 + 0.09), 0.3, 1, 0);
  check_cubic_point(t, tab, "Hopf S 0.4712", cH, sqrt(0.5 + 0.4712 * 0.4712), 0.4712, 1, 0);
  const double cf[3] = {0.5731, 0.7311, 0.8713};
  for (int i = 0; i < 3; i++) {
    double S = sqrt(fold_S2(cf[i]));
    char what[32];
    snprintf(what, sizeof what, "fold chi %.4f", cf[i]);
    check_cubic_point(t, tab, what, cf[i], sqrt(a2_of(cf[i], S)), S, 0, 1);
  }
  double cc = cusp_chi(), Sc = sqrt(fold_S2(cc)), ac = sqrt(a2_of(cc, Sc));
  printf("# cusp: chi %.10f, S %.10f, 1/Lambda %.10f\n", cc, Sc, ac);
  /* at the cusp the parametrised fold curve stops: d(a^2)/dchi = 0 as well */
  double h = 1e-5;
  double da = (a2_of(cc + h, sqrt(fold_S2(cc + h))) - a2_of(cc - h, sqrt(fold_S2(cc - h)))) / (2 * h);
  check_le(t, fabs(da), 1e-8, "cubic cusp: d(1/Lambda^2)/dchi = 0 where dS^2/dchi = 0");
  check_cubic_point(t, tab, "cusp", cc, ac, Sc, 0, 1);
}

/* Triple root at the cusp: 3 fixed points close by just inside, 1 outside. */
static void check_cusp_count(check_tally *t, const vf_shape_table *tab, vf_fp_workspace *w) {
  double cc = cusp_chi(), Sc = sqrt(fold_S2(cc)), ac = sqrt(a2_of(cc, Sc));
  int n_in = 0, n_out = 0;
  /* inside the wedge: the midpoint of two fold points chi_C -+ 0.02; outside:
   * its mirror through the cusp */
  double d = 0.02, Sp = sqrt(fold_S2(cc + d)), Sm = sqrt(fold_S2(cc - d));
  double am_ = 0.5 * (sqrt(a2_of(cc + d, Sp)) + sqrt(a2_of(cc - d, Sm))), Sm_ = 0.5 * (Sp + Sm);
  for (int side = 0; side < 2; side++) {
    double a = side ? 2 * ac - am_ : am_, S = side ? 2 * Sc - Sm_ : Sm_;
    vf_model *m = make_scaled(tab, a, S);
    vf_fixed_point fp[VF_FP_MAX_POINTS];
    size_t n = 0;
    vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
    int near = 0;
    for (size_t k = 0; k < n; k++) {
      double chi = acos(fp[k].alpha / vf_model_alpha_max(m));
      if (fabs(chi - cc) < 0.1) near++;
    }
    if (side) n_out = near; else n_in = near;
    vf_model_free(m);
  }
  check_true(t, n_in == 3 && n_out == 1, "cubic V* %.2f: 3 fixed points near the cusp inside its wedge, 1 outside (got %d, %d)",
             vf_shape_table_vstar(tab), n_in, n_out);
}

/* Brute force: on a fine s grid the two theta(s) with ds/dt = 0, sign changes of d theta/dt. */
static int brute_force(const vf_model *m, double s_roots[8], int stable[8]) {
  const int N = 20000;
  double sm = vf_model_s_max(m), prev[2] = {NAN, NAN}, sprev = 0;
  int n = 0;
  for (int k = 1; k < N; k++) {
    double s = sm * k / N, th[2], g[2];
    double A0, A1, gsh = vf_model_params(m)->shear;
    vf_model_coefficients(m, &A0, &A1);
    double sig = -(A0 / vf_model_params(m)->vstar) * vf_model_bending_ds(m, s) / (2 * gsh * A1 * s);
    if (fabs(sig) > 1) { prev[0] = prev[1] = NAN; continue; }
    th[0] = 0.5 * asin(sig);
    th[1] = 0.5 * (PI - asin(sig)) - PI;
    for (int j = 0; j < 2; j++) {
      double y[2] = {s, th[j]}, f[2];
      vf_model_rhs(m, y, f);
      g[j] = f[1];
      if (isfinite(prev[j]) && (prev[j] > 0) != (g[j] > 0) && n < 8) {
        double yr[2] = {0.5 * (s + sprev), th[j]}, J[4];
        vf_model_jac(m, yr, J);
        s_roots[n] = yr[0];
        stable[n++] = J[0] + J[3] < 0 && J[0] * J[3] - J[1] * J[2] > 0;
      }
      prev[j] = g[j];
    }
    sprev = s;
  }
  return n;
}

static void check_fixed_points(check_tally *t, const vf_shape_table *tab, vf_fp_workspace *w) {
  const double etas[3] = {0.7, 2.385, 4.1}, shears[4] = {0.0731, 0.4129, 1.7, 23.9};
  int agree = 0, total = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 4; j++) {
      vf_model *m = make(tab, VF_MODEL_QS_CUBIC, etas[i], shears[j]);
      double sb[8];
      int stb[8], nb = brute_force(m, sb, stb);
      vf_fixed_point fp[VF_FP_MAX_POINTS];
      size_t n = 0;
      vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
      int ok = (int)n == nb;
      for (int k = 0; ok && k < nb; k++) {
        int hit = 0;
        for (size_t q = 0; q < n; q++)
          if (fabs(fp[q].s - sb[k]) < 2e-4 * vf_model_s_max(m) && fp[q].stable == stb[k]) hit = 1;
        ok = hit;
      }
      if (!ok) printf("# mismatch eta_in %g shear %g: finder %zu, scan %d\n", etas[i], shears[j], n, nb);
      agree += ok;
      total++;
      vf_model_free(m);
    }
  check_true(t, agree == total, "cubic V* %.2f: finder = brute-force scan (count, place, stability) in %d/%d cases",
             vf_shape_table_vstar(tab), agree, total);
}

/* The engine's boundary (two-parameter continuation) on the qs-cubic level:
 * its BT and cusp, mapped to (Lambda, S), against the closed forms. */
static void check_engine_points(check_tally *t, const vf_shape_table *tab) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.level = VF_MODEL_QS_CUBIC;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  int st;
  char msg[256];
  vf_bd_workspace *w = vf_bd_alloc(tab, &p, VF_BD_PLANE_ETA_IN, &bp, &st, msg, sizeof msg);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(t, st == VF_SUCCESS, "cubic V* %.2f: boundary runs on the level (%s)", p.vstar, w ? "" : msg);
  double cc = cusp_chi(), Sc = sqrt(fold_S2(cc)), want[2][2] = {{2 / sqrt(3.0), 0.5}, {1 / sqrt(a2_of(cc, Sc)), Sc}};
  int types[2] = {VF_BD_SP_BT, VF_BD_SP_CUSP}, found[2] = {0, 0};
  for (size_t k = 0; w && k < vf_bd_nspecial(w); k++) {
    const vf_bd_special *sp = vf_bd_get_special(w, k);
    for (int j = 0; j < 2; j++) {
      if (sp->type != types[j]) continue;
      vf_params q = p;
      q.eta_in = sp->visc;
      q.shear = sp->shear;
      vf_model *m = vf_model_alloc(tab, &q, NULL);
      double L, S;
      vf_model_qs_scaled(m, &L, &S);
      vf_model_free(m);
      check_close(t, L, want[j][0], 1e-8, 0, "cubic V* %.2f: engine %s Lambda vs closed form", p.vstar, vf_bd_sp_name(types[j]));
      check_close(t, S, want[j][1], 1e-8, 0, "cubic V* %.2f: engine %s S vs closed form", p.vstar, vf_bd_sp_name(types[j]));
      found[j]++;
    }
  }
  check_true(t, found[0] == 1 && found[1] == 1, "cubic V* %.2f: one BT and one cusp located (%d, %d)", p.vstar,
             found[0], found[1]);
  vf_bd_free(w);
}

int main(void) {
  check_tally t = {0, 0};
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  const double vs[2] = {0.9, 0.95};
  for (int i = 0; i < 2; i++) {
    vf_shape_table *tab = vf_shape_table_alloc(vs[i], NULL, NULL);
    if (i == 0) check_harmonic(&t, tab);
    check_cubic_closed_forms(&t, tab);
    check_cusp_count(&t, tab, w);
    check_fixed_points(&t, tab, w);
    check_engine_points(&t, tab);
    vf_shape_table_free(tab);
  }
  vf_fp_free(w);
  return check_done(&t);
}
