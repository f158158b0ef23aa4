/* tests/vf/test_figures.c -- the figure drivers (figures.h) give numbers
 * that would be wrong if the drivers were: analytic limits (f_tum/f_KS -> 1
 * where the shape is frozen at the prolate rest shape), agreement of two
 * independent integrations (RK4 level crossings vs the adaptive
 * classification), the reference energies of docs/model.md section 2, the
 * fixed-shape thresholds of docs/model.md section 6, direct re-classification
 * on both sides of every tumbling-to-swinging point, and the trends the
 * paper states (amplitudes decrease and saturate, gamma_os increases with
 * the viscosity).  The multi-V* phase diagram is in test_figures_slow.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "fig_table_check.h"
#include "vesflow/dynamics.h"
#include "vesflow/figures.h"
#include "vesflow/status.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void test_table(check_tally *T) {
  static const char *const names[] = {"a", "b"};
  vf_fig_table *t = vf_fig_table_alloc(2, names);
  double ok[2] = {2.385, -7.25}, bad[2] = {1.0, NAN};
  check_true(T, t != NULL, "table: alloc");
  check_true(T, vf_fig_table_append(t, ok) == VF_SUCCESS, "table: append");
  check_true(T, vf_fig_table_append(t, bad) == VF_EDOM,
             "table: a NaN row is refused with VF_EDOM");
  for (int i = 0; i < 200; i++) vf_fig_table_append(t, ok); /* growth */
  check_true(T, vf_fig_table_nrow(t) == 201, "table: 201 rows after growth");
  check_true(T, vf_fig_table_col(t, "b") == 1 && vf_fig_table_col(t, "c") == -1,
             "table: column lookup");
  check_true(T, vf_fig_table_get(t, 200, 1) == -7.25 &&
                    isnan(vf_fig_table_get(t, 201, 0)),
             "table: get in range / out of range is NaN");
  vf_fig_table_free(t);
  check_true(T, vf_fig_table_alloc(0, names) == NULL, "table: 0 columns refused");
  check_close(T, vf_fig_log_grid(0.1, 100, 1, 4), 1.0, 1e-14, 0,
              "log grid: 0.1..100 in 4 points, second = 1");
}

/* f_KS from its closed form, independently of noise.h. */
static double ks_closed_form(const vf_shape_table *tab, double eta_mb,
                             double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_mb = eta_mb;
  p.shear = shear;
  int st;
  vf_model *m = vf_model_alloc(tab, &p, &st);
  double B = vf_model_B(m, vf_shape_table_alpha_prolate(tab));
  vf_model_free(m);
  return shear * sqrt(1 - B * B) / (2 * M_PI); /* docs/model.md section 5 */
}

static void test_fig2(check_tally *T, const vf_shape_table *t78) {
  vf_fig2_params p;
  vf_fig2_params_default(&p);
  p.shear_lo = 0.05;
  p.shear_hi = 1.25;
  p.n_shear = 3; /* 0.05, 0.25, 1.25 */
  p.with_noise = 0;
  p.n_threads = 2;
  vf_fig_table *t = NULL;
  char msg[256];
  int st = vf_fig2_compute(t78, &p, &t, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t && vf_fig_table_nrow(t) == 3,
             "fig2: 3 rows (%s)", msg);
  if (!t) return;
  check_true(T, all_finite(t), "fig2: every value finite");
  for (size_t i = 0; i < 3; i++) {
    double g = col(t, i, "shear");
    check_close(T, col(t, i, "f_KS"), ks_closed_form(t78, 2.9, g), 1e-13, 0,
                "fig2: f_KS at shear %g = shear sqrt(1-B^2)/(2 pi)", g);
    check_true(T, col(t, i, "state_exact") == VF_ATTR_TUMBLING,
               "fig2: shear %g tumbles (exact flow)", g);
    /* RK4 level crossings vs the adaptive Poincare period: two methods */
    check_close(T, col(t, i, "f_rk4"), col(t, i, "f_exact"), 2e-6, 0,
                "fig2: shear %g RK4 frequency = adaptive classification", g);
    check_true(T, col(t, i, "resets_rk4") == 0,
               "fig2: shear %g RK4 run never resets", g);
  }
  /* frozen-shape limit: the alpha_D oscillation is O(shear), so the
   * tumbling period tends to the Keller-Skalak one of the rest shape */
  check_close(T, col(t, 0, "ratio_exact"), 1.0, 0, 2e-5,
              "fig2: f_tum/f_KS -> 1 at shear 0.05");
  check_le(T, fabs(col(t, 0, "ratio_exact") - 1),
           fabs(col(t, 2, "ratio_exact") - 1),
           "fig2: |f_tum/f_KS - 1| grows with shear (0.05 vs 1.25)");
  vf_fig_table_free(t);
  /* eta_mb* 2.9, shear 3.5232: the exact flow swings, RK4 with the reset
   * rule resets a few times in the window; its frequency is a mean rate,
   * never the inverse of the spacing of two bunched passages (1/h) */
  p.shear_lo = p.shear_hi = 3.5232327330299693;
  p.n_shear = 1;
  st = vf_fig2_compute(t78, &p, &t, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t && vf_fig_table_nrow(t) == 1,
             "fig2 at shear 3.5232: 1 row (%s)", msg);
  if (t) {
    check_true(T, col(t, 0, "state_exact") == VF_ATTR_SWINGING_SMOOTH,
               "fig2: shear 3.5232 swings (exact flow)");
    check_le(T, col(t, 0, "ratio_rk4"), 1.5,
             "fig2: shear 3.5232 RK4 f/f_KS at most 1.5 (resets %.3g per tau)",
             col(t, 0, "resets_rk4"));
    vf_fig_table_free(t);
  }
  p.shear_lo = p.shear_hi = 0.0;
  check_true(T, vf_fig2_compute(t78, &p, &t, msg, sizeof msg) == VF_EINVAL &&
                    t == NULL,
             "fig2: shear 0 refused with VF_EINVAL (%s)", msg);
  vf_fig2_params_default(&p);
  p.eta_in = 1;
  p.eta_mb = 0; /* B_rest > 1: the rest shape tank-treads, f_KS undefined */
  p.n_shear = 1;
  p.with_noise = 0;
  check_true(T, vf_fig2_compute(t78, &p, &t, msg, sizeof msg) == VF_EDOM,
             "fig2: B_rest > 1 gives VF_EDOM (%s)", msg);
}

/* The noise ensembles: reproducible (seeds), thread-count independent,
 * and the thermal noise lowers the frequency near the transition. */
static void test_fig2_noise(check_tally *T, const vf_shape_table *t78) {
  vf_fig2_params p;
  vf_fig2_params_default(&p);
  p.shear_lo = 0.5;
  p.shear_hi = 3.2;
  p.n_shear = 2;
  p.noise_runs = 24;
  p.rk4_strain_measure = 60;
  p.n_threads = 1;
  vf_fig_table *a = NULL, *b = NULL;
  char msg[256];
  int st = vf_fig2_compute(t78, &p, &a, msg, sizeof msg);
  p.n_threads = 2;
  if (st == VF_SUCCESS) st = vf_fig2_compute(t78, &p, &b, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS, "fig2 noise: computed (%s)", msg);
  if (st != VF_SUCCESS) return;
  int same = 1;
  for (size_t i = 0; i < 2; i++)
    for (size_t j = 0; j < vf_fig_table_ncol(a); j++)
      same &= vf_fig_table_get(a, i, j) == vf_fig_table_get(b, i, j);
  check_true(T, same, "fig2 noise: 1 and 2 threads give identical rows");
  check_true(T, col(a, 1, "seed_first") == p.base_seed + p.noise_runs,
             "fig2 noise: row 1 seeds start at base_seed + n_runs");
  check_close(T, col(a, 0, "kT"), 0.5 / 36.8, 1e-15, 0,
              "fig2 noise: kT = shear/36.8");
  double r0 = col(a, 0, "ratio_noise"), e0 = col(a, 0, "ratio_noise_se");
  double r1 = col(a, 1, "ratio_noise"), e1 = col(a, 1, "ratio_noise_se");
  check_true(T, e0 > 0 && e1 > 0, "fig2 noise: standard errors > 0");
  /* the paper's Fig. 2: the frequency decreases with shear (with noise) */
  check_le(T, r1 + 3 * sqrt(e0 * e0 + e1 * e1), r0,
           "fig2 noise: f/f_KS(3.2) + 3 s.e. < f/f_KS(0.5)");
  vf_fig_table_free(a);
  vf_fig_table_free(b);
  /* kT -> 0: the ensemble (Heun, stratified window phases) tends to the
   * deterministic frequency; the stratification over one period bounds
   * the count error by one half-turn over all members: |df/f| <= 1/(n f T) */
  p.kT_ratio = 1e12;
  p.noise_runs = 16;
  p.shear_lo = 0.5;
  p.shear_hi = 1.25;
  st = vf_fig2_compute(t78, &p, &a, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS, "fig2 kT->0: computed (%s)", msg);
  for (size_t i = 0; st == VF_SUCCESS && i < 2; i++) {
    double g = col(a, i, "shear"), fe = col(a, i, "f_exact");
    double bound = 1.0 / (16 * fe * p.noise_strain_measure / g);
    check_close(T, col(a, i, "f_noise"), fe, bound, 0,
                "fig2 kT->0: shear %g ensemble mean = exact frequency "
                "(rel. bound %.3g)", g, bound);
  }
  vf_fig_table_free(a);
}

/* alpha_D range of a long adaptive trajectory (dense samples), for an
 * independent check of the classification's amplitudes. */
static void trajectory_range(const vf_shape_table *tab, double shear,
                             double *amin, double *amax) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.9;
  p.eta_in = 6;
  p.shear = shear;
  int st;
  vf_model *m = vf_model_alloc(tab, &p, &st);
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  dp.method = VF_ODE_ADAPTIVE;
  dp.t_end = 400;
  dp.dt_out = 1e-4;
  vf_dyn *d = vf_dyn_alloc(m, &dp, &st);
  vf_dyn_set(d, vf_shape_table_alpha_prolate(tab), M_PI / 4);
  vf_dyn_step(d, 300); /* transient */
  vf_dyn_sample smp;
  *amin = 1, *amax = 0;
  for (double t = 300; t < 400; t += 1e-3) {
    while (vf_dyn_step(d, t) == VF_SUCCESS) {
      vf_dyn_get(d, &smp);
      if (smp.t >= t) break;
    }
    vf_dyn_get(d, &smp);
    if (smp.alpha < *amin) *amin = smp.alpha;
    if (smp.alpha > *amax) *amax = smp.alpha;
  }
  vf_dyn_free(d);
  vf_model_free(m);
}

static void test_fig3(check_tally *T, const vf_shape_table *t90) {
  vf_fig3_params p;
  vf_fig3_params_default(&p);
  p.shear_lo = 0.5;
  p.shear_hi = 62.5;
  p.n_shear = 4; /* 0.5, 2.5, 12.5, 62.5 */
  p.n_ic = 2;
  p.n_threads = 2;
  vf_fig_table *t = NULL;
  size_t nund = 0;
  char msg[256];
  int st = vf_fig3_compute(t90, &p, &t, &nund, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t, "fig3: computed (%s)", msg);
  if (!t) return;
  check_true(T, nund == 0, "fig3: no undecided classification");
  check_true(T, vf_fig_table_nrow(t) == 4, "fig3: one attractor per shear");
  check_true(T, all_finite(t), "fig3: every value finite");
  check_true(T, col(t, 0, "state") == VF_ATTR_TUMBLING,
             "fig3: shear 0.5 tumbles");
  for (size_t i = 1; i < 4; i++)
    check_true(T, col(t, i, "state") == VF_ATTR_SWINGING_SMOOTH,
               "fig3: shear %g swings", col(t, i, "shear"));
  check_close(T, col(t, 0, "theta_amp"), M_PI / 2, 1e-12, 0,
              "fig3: tumbling theta amplitude = pi/2");
  /* the paper: swinging amplitudes decrease and saturate with shear */
  double a1 = col(t, 1, "alpha_amp"), a2 = col(t, 2, "alpha_amp"),
         a3 = col(t, 3, "alpha_amp");
  double h1 = col(t, 1, "theta_amp"), h2 = col(t, 2, "theta_amp"),
         h3 = col(t, 3, "theta_amp");
  check_true(T, a1 > a2 && a2 > a3, "fig3: alpha amplitude decreases");
  check_true(T, h1 > h2 && h2 > h3, "fig3: theta amplitude decreases");
  check_le(T, (a2 - a3), 0.5 * (a1 - a2),
           "fig3: alpha amplitude saturates (last step < half the previous)");
  /* independent amplitude: a long adaptive trajectory at shear 12.5 */
  double amin, amax;
  trajectory_range(t90, col(t, 2, "shear"), &amin, &amax);
  check_close(T, col(t, 2, "alpha_min"), amin, 0, 1e-6,
              "fig3: alpha_min at 12.5 = min of a dense trajectory");
  check_close(T, col(t, 2, "alpha_max"), amax, 0, 1e-6,
              "fig3: alpha_max at 12.5 = max of a dense trajectory");
  vf_fig_table_free(t);
}

static void test_inset(check_tally *T) {
  /* docs/model.md section 2: F/8pi at the oblate end and at alpha_max */
  static const double vs[3] = {0.78, 0.85, 0.9};
  static const double F_obl[3] = {1.728938, 1.424866, 1.254424};
  static const double F_max[3] = {1.618830, 1.373996, 1.230470};
  static const double F_pro[3] = {1.574800, 1.349799, 1.217308};
  vf_fig_table *t = NULL;
  char msg[256];
  const size_t n = 201;
  int st = vf_fig3_inset(vs, 3, n, &t, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && vf_fig_table_nrow(t) == 3 * n,
             "inset: 3 x 201 rows (%s)", msg);
  if (!t) return;
  for (size_t k = 0; k < 3; k++) {
    double fmin = 1e9;
    for (size_t i = 0; i < n; i++) fmin = fmin < col(t, k * n + i, "F_8pi")
                                             ? fmin : col(t, k * n + i, "F_8pi");
    check_close(T, col(t, k * n, "F_8pi"), F_obl[k], 0, 1e-6,
                "inset: V* %g oblate end F/8pi", vs[k]);
    check_close(T, col(t, k * n + n - 1, "F_8pi"), F_max[k], 0, 1e-6,
                "inset: V* %g alpha_max end F/8pi", vs[k]);
    check_true(T, fmin >= F_pro[k] - 1e-6 && fmin <= F_pro[k] + 2e-4,
               "inset: V* %g grid minimum %.7f just above the prolate %.6f",
               vs[k], fmin, F_pro[k]);
  }
  vf_fig_table_free(t);
  check_true(T, vf_fig3_inset(vs, 3, 1, &t, msg, sizeof msg) == VF_EINVAL,
             "inset: 1 point refused");
}

static void test_thresholds(check_tally *T) {
  static const double vs[3] = {0.78, 0.85, 0.9};
  static const double ref[3] = {3.978, 4.535, 5.269}; /* docs/model.md sec. 6 */
  for (int k = 0; k < 3; k++) {
    int st;
    vf_shape_table *tab = vf_shape_table_alloc(vs[k], NULL, &st);
    double dev = 0, full = 0;
    vf_fig_threshold_eta_in(tab, 0.0, VF_F3_DEVIATORIC, &dev);
    st = vf_fig_threshold_eta_in(tab, 0.0, VF_F3_FULL, &full);
    check_close(T, dev, ref[k], 0, 5e-4,
                "threshold: V* %g eta_in^c (4 digits of docs/model.md)", vs[k]);
    check_close(T, full, dev, 0, 1e-10,
                "threshold: V* %g same for the full f3 reading at eta_mb 0",
                vs[k]);
    vf_shape_table_free(tab);
  }
}

/* Re-classify just below and above a tumbling-to-swinging point, in the
 * parameter the point was bisected in. */
static int kind_at(const vf_shape_table *tab, double visc, double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.eta_in = visc;
  p.eta_mb = 0;
  p.shear = shear;
  int st;
  vf_model *m = vf_model_alloc(tab, &p, &st);
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  double a0, th0;
  vf_attractor a;
  vf_coexist_initial(m, 0, &a0, &th0);
  st = vf_classify(w, a0, th0, &a);
  vf_classify_free(w);
  vf_model_free(m);
  return st == VF_SUCCESS ? a.kind : -1;
}

static int swinging(int k) {
  return k == VF_ATTR_SWINGING_RESET || k == VF_ATTR_SWINGING_SMOOTH;
}

static void test_phase_diagram(check_tally *T, const vf_shape_table *t90) {
  vf_pd_params p;
  vf_pd_params_default(&p);
  p.shear_lo = 0.01;
  p.shear_hi = 20;
  p.visc_lo = 5;
  p.visc_hi = 7;
  p.n_visc = 5;
  p.scan_shear = 7;
  p.refine_rounds = 1;
  p.n_threads = 2;
  vf_fig_table *t = NULL;
  int next = 0;
  size_t nfail = 0;
  char msg[256];
  int st = vf_pd_compute(t90, &p, 0, &next, &t, &nfail, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t, "pd: computed (%s)", msg);
  if (!t) return;
  check_true(T, all_finite(t), "pd: no NaN or inf in the table");
  /* the boundary at the smallest shear meets the fixed-shape threshold */
  double eta_c = 0, v_lo = 0, g_lo = 1e9;
  vf_fig_threshold_eta_in(t90, 0.0, VF_F3_DEVIATORIC, &eta_c);
  size_t n1 = 0, n2 = 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) {
    if (col(t, i, "line") != 1) { n2++; continue; }
    n1++;
    if (col(t, i, "shear") < g_lo) { g_lo = col(t, i, "shear"); v_lo = col(t, i, "visc"); }
  }
  check_true(T, n1 > 10 && n2 >= 3, "pd: %zu boundary and %zu line points", n1, n2);
  check_close(T, g_lo, 0.01, 1e-9, 0, "pd: boundary reaches shear_lo");
  /* the saddle-node at theta ~ 0 tends to B(rest) = 1 as shear -> 0 */
  /* the distance shrinks like shear^2 (6.7e-4 at shear 0.1) */
  check_close(T, v_lo, eta_c, 0, 2e-5,
              "pd: boundary at shear 0.01 = fixed-shape threshold %.6f", eta_c);
  /* line 2: each point separates tumbling from swinging (re-classified
   * at +-1e-3 relative in the bisected parameter) and gamma_os increases
   * with the viscosity along the line (the paper; it also means the two
   * parametrisations agree) */
  double prev_shear = 0;
  int monotone = 1, sides = 1;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) {
    if (col(t, i, "line") != 2) continue;
    double v = col(t, i, "visc"), g = col(t, i, "shear");
    int by_visc = col(t, i, "flag") == 2;
    int below = by_visc ? kind_at(t90, v * (1 - 1e-3), g)
                        : kind_at(t90, v, g * (1 - 1e-3));
    int above = by_visc ? kind_at(t90, v * (1 + 1e-3), g)
                        : kind_at(t90, v, g * (1 + 1e-3));
    sides &= by_visc ? (swinging(below) && above == VF_ATTR_TUMBLING)
                     : (below == VF_ATTR_TUMBLING && swinging(above));
    monotone &= g >= prev_shear;
    prev_shear = g;
  }
  check_true(T, sides, "pd: every line point has tumbling / swinging on its "
                       "two sides");
  check_true(T, monotone, "pd: gamma_os non-decreasing with eta_in along the line");
  /* thread count: every sample is independent, so the table is identical */
  vf_fig_table *t1 = NULL;
  int next1 = 0;
  p.n_threads = 1;
  st = vf_pd_compute(t90, &p, 0, &next1, &t1, NULL, msg, sizeof msg);
  int same = st == VF_SUCCESS && next1 == next &&
             vf_fig_table_nrow(t1) == vf_fig_table_nrow(t);
  for (size_t i = 0; same && i < vf_fig_table_nrow(t); i++)
    for (size_t j = 0; j < vf_fig_table_ncol(t); j++)
      same &= vf_fig_table_get(t, i, j) == vf_fig_table_get(t1, i, j);
  check_true(T, same, "pd: 1 and 2 threads give identical tables");
  vf_fig_table_free(t1);
  vf_fig_table_free(t);
  p.visc_hi = p.visc_lo;
  t = NULL;
  check_true(T, vf_pd_compute(t90, &p, 0, &next, &t, NULL, msg, sizeof msg) ==
                    VF_EINVAL,
             "pd: empty viscosity range refused (%s)", msg);
  vf_fig_table_free(t);
}

static void test_states(check_tally *T) {
  vf_params pt[2];
  for (int k = 0; k < 2; k++) {
    vf_params_default(&pt[k]);
    pt[k].vstar = 0.9;
  }
  pt[0].eta_in = 6, pt[0].shear = 17;   /* Kantsler-Steinberg: swinging */
  pt[1].eta_in = 8.4, pt[1].shear = 4.5; /* Kantsler-Steinberg: tumbling */
  vf_fig_table *t = NULL;
  char msg[256];
  int st = vf_fig_states(pt, 2, &t, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t, "states: computed (%s)", msg);
  if (!t) return;
  check_true(T, swinging((int)col(t, 0, "state")),
             "states: V* 0.9, eta_in 6, shear 17 swings (as observed)");
  check_true(T, col(t, 1, "state") == VF_ATTR_TUMBLING,
             "states: V* 0.9, eta_in 8.4, shear 4.5 tumbles (as observed)");
  vf_fig_table_free(t);
  pt[0].shear = -1;
  check_true(T, vf_fig_states(pt, 1, &t, msg, sizeof msg) == VF_EINVAL,
             "states: negative shear refused (%s)", msg);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t78 = vf_shape_table_alloc(0.78, NULL, &st);
  vf_shape_table *t90 = vf_shape_table_alloc(0.9, NULL, &st);
  test_table(&T);
  test_fig2(&T, t78);
  test_fig2_noise(&T, t78);
  test_fig3(&T, t90);
  test_inset(&T);
  test_thresholds(&T);
  test_phase_diagram(&T, t90);
  test_states(&T);
  vf_shape_table_free(t78);
  vf_shape_table_free(t90);
  return check_done(&T);
}
