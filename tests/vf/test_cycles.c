/* tests/vf/test_cycles.c -- vesflow/cycles.h: swinging and tumbling cycles
 * as continued periodic orbits, against closed forms and independent
 * integration:
 *  (a) small shear: the tumbling period tends to the fixed-shape
 *      (Keller-Skalak / Jeffery) period 2 pi / (shear sqrt(1 - B^2)) of
 *      the rest shape, with an error O(shear^2);
 *  (b) period and nontrivial multiplier at three parameter points against
 *      direct integration: the period of vf_classify (classify.h) and an
 *      RK4 integration written here (model_rk4.h), multiplier from
 *      Liouville's formula mu = exp(int_0^T tr J dt) along it;
 *  (c) near the Hopf point amplitude^2 / (p - p_H) -> -2 beta' / (omega l1)
 *      (Hopf normal form, Kuznetsov normalisation, beta' = d Re lambda/dp);
 *  (d) the end at alpha_D -> 0 against vf_tsc_locate's connection, from
 *      the tumbling and the swinging side;
 *  Figs. 2 and 3 (figures.h): the cycle columns against the integration
 *  columns of the same rows. */
#include <math.h>
#include <stdio.h>

#include "../check.h"
#include "classify_tight.h"
#include "model_rk4.h"
#include "vesflow/classify.h"
#include "vesflow/cycles.h"
#include "vesflow/figures.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static vf_params point(double vstar, double eta_in, double eta_mb, double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar, p.eta_in = eta_in, p.eta_mb = eta_mb, p.shear = shear;
  return p;
}

static vf_cycles *run(check_tally *T, const vf_shape_table *t, vf_params p, int vary,
                      double from, double to, int kind, const char *what) {
  int st;
  char msg[256] = "";
  vf_cycles *w = vf_cycles_alloc(t, &p, vary, from, to, kind, NULL, &st, msg, sizeof msg);
  if (w) st = vf_cycles_run(w);
  check_true(T, w && st == VF_SUCCESS && vf_cycles_nrows(w) > 2,
             "%s: branch computed (%s %s, %zu rows)", what, vf_strerror(st),
             w ? vf_cycles_message(w) : msg, w ? vf_cycles_nrows(w) : 0);
  return w;
}

/* (a) */
static void small_shear(check_tally *T, const vf_shape_table *t) {
  vf_params p = point(0.78, 6.2173, 0.0, 1.0);
  vf_cycles *w = run(T, t, p, VF_PAR_SHEAR, 2.385e-3, 0.05, VF_CYC_TUMBLING,
                     "tumbling, small shear");
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  /* |T / T_KS - 1| at the first and the last row: the correction is
   * O(shear^2) (the shape deviates by O(shear), the period is even in it) */
  double e[2] = {NAN, NAN}, g[2] = {NAN, NAN};
  size_t n = w ? vf_cycles_nrows(w) : 0;
  for (int k = 0; k < 2 && m && n > 0; k++) {
    const vf_cycles_row *r = vf_cycles_get_row(w, k ? n - 1 : 0);
    vf_model_set_param(m, VF_PAR_SHEAR, r->param);
    double B = vf_model_B(m, vf_shape_table_alpha_prolate(t));
    double tks = 2 * M_PI / (r->param * sqrt(1 - B * B)); /* docs/model.md sec. 5 */
    e[k] = fabs(r->period / tks - 1), g[k] = r->param;
  }
  check_le(T, e[0], 1e-8, "tumbling at shear %g: period = Keller-Skalak period of the "
           "rest shape (relative)", g[0]);
  check_le(T, e[1], 1e-5, "tumbling at shear %g: period = Keller-Skalak period (relative)",
           g[1]);
  check_close(T, log(e[1] / e[0]) / log(g[1] / g[0]), 2.0, 0, 0.05,
              "tumbling: T/T_KS - 1 = O(shear^2) (observed order)");
  const vf_cycles_row *r0 = w ? vf_cycles_get_row(w, 0) : NULL;
  check_true(T, r0 && r0->winding == 1 && r0->stable && r0->theta_max - r0->theta_min > 3.14,
             "tumbling: winding 1, stable, theta covers pi");
  vf_model_free(m);
  vf_cycles_free(w);
}

/* One RK4 period of the cycle through y (on the cycle, returned there):
 * the section theta = level crossed in direction dir (+1 up, -1 down),
 * crossings by Newton on the step length; *mu = exp(int tr J dt). */
typedef struct { double s, th, q; } aug;

static int aug_rhs(const vf_model *m, const double y[3], double f[3]) {
  double J[4];
  int st = vf_model_rhs(m, y, f);
  if (st == VF_SUCCESS) st = vf_model_jac(m, y, J);
  f[2] = J[0] + J[3];
  return st;
}

static void aug_step(const vf_model *m, double y[3], double h) {
  double k[4][3], t[3];
  aug_rhs(m, y, k[0]);
  for (int i = 0; i < 3; i++) t[i] = y[i] + 0.5 * h * k[0][i];
  aug_rhs(m, t, k[1]);
  for (int i = 0; i < 3; i++) t[i] = y[i] + 0.5 * h * k[1][i];
  aug_rhs(m, t, k[2]);
  for (int i = 0; i < 3; i++) t[i] = y[i] + h * k[2][i];
  aug_rhs(m, t, k[3]);
  for (int i = 0; i < 3; i++) y[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
}

/* Integrate from y until the crossing of theta = level in direction dir
 * (downward: theta first moved into (level, level + pi], the same state of
 * the vesicle); returns the time, y at the crossing. */
static double to_crossing(const vf_model *m, double y[3], double h, double level, int dir,
                          long max_steps) {
  double t = 0;
  if (dir < 0) y[1] -= M_PI * floor((y[1] - level) / M_PI) - M_PI; /* in (level, level + pi] */
  for (long k = 0; k < max_steps; k++) {
    double y0[3] = {y[0], y[1], y[2]};
    aug_step(m, y, h);
    double g0 = dir * (y0[1] - level), g1 = dir * (y[1] - level);
    if (k > 0 && g0 < 0 && g1 >= 0) {
      double dt = h * g0 / (g0 - g1), f[3];
      for (int it = 0; it < 8; it++) { /* Newton: theta(t0 + dt) = level */
        double z[3] = {y0[0], y0[1], y0[2]};
        aug_step(m, z, dt);
        aug_rhs(m, z, f);
        dt -= (z[1] - level) / f[1];
      }
      for (int i = 0; i < 3; i++) y[i] = y0[i];
      aug_step(m, y, dt);
      return t + dt;
    }
    t += h;
  }
  return NAN;
}

/* Period and multiplier by RK4 with N steps per period (period_guess). */
static void rk4_cycle(const vf_model *m, double alpha0, double theta0, double t_pre,
                      double level, int tumbling, double period_guess, int N,
                      double *period, double *mu) {
  double y[3] = {vf_model_s_of_alpha(m, alpha0), theta0, 0.0}, h = period_guess / N;
  int dir = tumbling ? -1 : +1;
  for (double t = 0; t < t_pre; t += 100 * h) aug_step(m, y, 100 * h); /* the transient */
  for (int k = 0; k < 40; k++) /* then 40 returns */
    to_crossing(m, y, h, level, dir, 10L * N);
  y[2] = 0;
  *period = to_crossing(m, y, h, level, dir, 10L * N);
  *mu = exp(y[2]);
}

static void against_integration(check_tally *T, const vf_shape_table *t, vf_params p,
                                int vary, double from, double to, int kind, double level,
                                const char *what) {
  vf_cycles *w = run(T, t, p, vary, from, to, kind, what);
  if (!w) return;
  /* the row at exactly `to` (branch ends on the box edge) or `from` */
  const vf_cycles_row *r = NULL;
  for (size_t i = 0; i < vf_cycles_nrows(w); i++) {
    const vf_cycles_row *q = vf_cycles_get_row(w, i);
    if (q->param == (kind == VF_CYC_TUMBLING ? from : to)) r = q;
  }
  check_true(T, r != NULL, "%s: a row at exactly %g", what,
             kind == VF_CYC_TUMBLING ? from : to);
  if (!r) { vf_cycles_free(w); return; }
  if (vary == VF_PAR_SHEAR) p.shear = r->param;
  else if (vary == VF_PAR_ETA_IN) p.eta_in = r->param;
  else p.eta_mb = r->param;
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_attractor a;
  double a0, th0;
  st = classify_tight(m, &a, &a0, &th0);
  check_true(T, st == VF_SUCCESS && a.kind == (kind == VF_CYC_TUMBLING ? VF_ATTR_TUMBLING
                                                                       : VF_ATTR_SWINGING_SMOOTH),
             "%s: integration settles on a %s cycle (%s)", what, vf_cycles_kind_name(kind),
             vf_attractor_name(a.kind));
  check_close(T, r->period, a.period, 1e-6, 0, "%s: period = vf_classify's period", what);
  double Trk, murk;
  rk4_cycle(m, a0, th0, a.t_used, level, kind == VF_CYC_TUMBLING, r->period, 40000, &Trk,
            &murk);
  check_close(T, r->period, Trk, 1e-6, 0, "%s: period = RK4 return time", what);
  check_close(T, r->mu, murk, 1e-6, 1e-9, "%s: multiplier = exp(int tr J dt) along RK4", what);
  vf_model_free(m);
  vf_cycles_free(w);
}

/* (c) Equilibrium at p (Newton from y) and Re lambda = tr J / 2 there. */
static double hopf_beta(vf_model *m, double y[2]) {
  for (int it = 0; it < 30; it++) {
    double f[2], J[4];
    vf_model_rhs(m, y, f);
    vf_model_jac(m, y, J);
    double det = J[0] * J[3] - J[1] * J[2];
    y[0] -= (J[3] * f[0] - J[1] * f[1]) / det;
    y[1] -= (-J[2] * f[0] + J[0] * f[1]) / det;
  }
  double J[4];
  vf_model_jac(m, y, J);
  return 0.5 * (J[0] + J[3]);
}

static void hopf_amplitude(check_tally *T, const vf_shape_table *t) {
  vf_params p = point(0.78, 1.0, 0.0, 10.0);
  vf_cycles *w = run(T, t, p, VF_PAR_ETA_IN, 3.0, 4.4, VF_CYC_SWINGING, "swinging from HB");
  if (!w) return;
  const vf_cycles_special *h = vf_cycles_get_special(w, 0);
  check_true(T, h->type == VF_CYC_SP_HOPF && isfinite(h->l1) && h->omega > 0,
             "swinging: first special point is the Hopf start (l1 %g, omega %g)", h->l1,
             h->omega);
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  const vf_cycles_row *r0 = vf_cycles_get_row(w, 0);
  double d = 1e-5, y[2] = {vf_model_s_of_alpha(m, 0.5 * (r0->alpha_min + r0->alpha_max)),
                           0.5 * (r0->theta_min + r0->theta_max)};
  vf_model_set_param(m, VF_PAR_ETA_IN, h->param + d);
  double bp = hopf_beta(m, y);
  vf_model_set_param(m, VF_PAR_ETA_IN, h->param - d);
  double bm = hopf_beta(m, y);
  double slope_nf = -2 * ((bp - bm) / (2 * d)) / (h->omega * h->l1);
  /* ratio amplitude^2 / (p - p_H) on the rows with p - p_H < 1e-4, fitted
   * linear in p - p_H: its intercept is the normal form's slope */
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (size_t i = 0; i < vf_cycles_nrows(w); i++) {
    const vf_cycles_row *r = vf_cycles_get_row(w, i);
    double dp = r->param - h->param;
    if (!(dp > 0 && dp < 1e-4)) continue;
    double q = r->amplitude * r->amplitude / dp;
    sx += dp, sy += q, sxx += dp * dp, sxy += dp * q, n++;
  }
  double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
  check_true(T, n >= 5, "Hopf: %d rows within 1e-4 of the Hopf point", n);
  check_close(T, a, slope_nf, 1e-6, 0,
              "Hopf: amplitude^2/(eta_in - eta_H) -> -2 beta'/(omega l1) (l1 %.6g)", h->l1);
  const vf_cycles_row *r1 = vf_cycles_get_row(w, 1);
  check_true(T, r1->stable && h->l1 < 0, "Hopf: supercritical (l1 < 0), stable cycles");
  vf_model_free(m);
  vf_cycles_free(w);
}

/* (d) */
static void connection(check_tally *T, const vf_shape_table *t) {
  vf_params p = point(0.78, 4.6, 0.0, 1.0);
  vf_cycles *w = run(T, t, p, VF_PAR_SHEAR, 5.0, 50.0, VF_CYC_TUMBLING,
                     "tumbling towards the connection");
  if (!w) return;
  const vf_cycles_branch *b = vf_cycles_get_branch(w, 0);
  check_true(T, b->stop == VF_CYC_STOP_CONNECTION, "tumbling: stopped at alpha_D -> 0 (%s)",
             vf_cycles_stop_name(b->stop));
  const vf_cycles_special *sp = vf_cycles_get_special(w, vf_cycles_nspecial(w) - 1);
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_tsc_workspace *tw = vf_tsc_alloc(m, NULL, &st);
  vf_tsc_locate_result res;
  char msg[160] = "";
  st = vf_tsc_locate(tw, 5.0, 50.0, 0.0, &res, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS, "vf_tsc_locate in [5, 50] (%s)", msg);
  check_close(T, sp->p_star, res.shear, 1e-4, 0,
              "tumbling: extrapolated end p* = located connection shear");
  check_close(T, sp->param, res.shear, 1e-3, 0,
              "tumbling: last row (alpha_D min %.3g) near the connection", sp->alpha_min);
  check_true(T, sp->param < res.shear, "tumbling: the branch stops before the connection");
  vf_tsc_free(tw);
  vf_model_free(m);
  vf_cycles_free(w);
  /* swinging side: eta_in from the Hopf point, at shear 10 */
  p = point(0.78, 1.0, 0.0, 10.0);
  w = run(T, t, p, VF_PAR_ETA_IN, 3.0, 5.0, VF_CYC_SWINGING, "swinging towards the connection");
  if (!w) return;
  b = vf_cycles_get_branch(w, 0);
  sp = vf_cycles_get_special(w, vf_cycles_nspecial(w) - 1);
  check_true(T, b->stop == VF_CYC_STOP_CONNECTION && sp->type == VF_CYC_SP_CONNECTION,
             "swinging: stopped at alpha_D -> 0 (%s)", vf_cycles_stop_name(b->stop));
  check_close(T, sp->shear_conn, 10.0, 1e-4, 0,
              "swinging: vf_tsc_locate at eta_in = p* = %.10g gives the branch's shear",
              sp->p_star);
  vf_cycles_free(w);
}

/* Fig. 2: f_cycle = f_exact where the tumbling branch reaches; none past
 * the connection (V* 0.78, eta_mb* 2.9: line at shear ~3.06). */
static void fig2_cycles(check_tally *T, const vf_shape_table *t) {
  vf_fig2_params p;
  vf_fig2_params_default(&p);
  p.shear_lo = 0.5, p.shear_hi = 4.385, p.n_shear = 3, p.with_noise = 0;
  p.rk4_strain_measure = 20;
  vf_fig_table *ft = NULL;
  char msg[256] = "";
  int st = vf_fig2_compute(t, &p, &ft, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && vf_fig_table_nrow(ft) == 3, "fig2: computed (%s)", msg);
  for (size_t i = 0; st == VF_SUCCESS && i < 3; i++) {
    double g = vf_fig_table_get(ft, i, 0), fe = vf_fig_table_get(ft, i, 4);
    double fc = vf_fig_table_get(ft, i, 17), cyc = vf_fig_table_get(ft, i, 19);
    int tumbles = vf_fig_table_get(ft, i, 3) == VF_ATTR_TUMBLING;
    if (tumbles)
      check_close(T, fc, fe, 1e-8, 0, "fig2 shear %g: f_cycle = f_exact (integration)", g);
    check_true(T, cyc == (tumbles ? 1 : 0), "fig2 shear %g: cycle column %g (%s)", g, cyc,
               vf_attractor_name((int)vf_fig_table_get(ft, i, 3)));
  }
  vf_fig_table_free(ft);
}

/* Fig. 3: the cycles' amplitudes and frequencies = the classified ones, both
 * kinds (V* 0.9, eta_in* 6: tumbling at low shear, swinging born at the
 * connection near shear 1.166, no Hopf point).  Tolerances are those of the
 * classification at its defaults (period_rtol 1e-8 per period; at shear 30
 * the swinging multiplier is 0.96 and the classified orbit is 2e-7 off in
 * frequency; with int_rtol 1e-12, period_rtol 1e-11 it agrees with the
 * cycle's period to 2.3e-10). */
static void fig3_cycles(check_tally *T, const vf_shape_table *t) {
  vf_fig3_params p;
  vf_fig3_params_default(&p);
  p.shear_lo = 0.3, p.shear_hi = 30.0, p.n_shear = 3, p.n_ic = 1;
  vf_fig_table *ft = NULL;
  char msg[256] = "";
  int st = vf_fig3_compute(t, &p, &ft, NULL, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && vf_fig_table_nrow(ft) == 3, "fig3: computed (%s)", msg);
  for (size_t i = 0; st == VF_SUCCESS && i < vf_fig_table_nrow(ft); i++) {
    double g = vf_fig_table_get(ft, i, 0);
    const char *kind = vf_attractor_name((int)vf_fig_table_get(ft, i, 1));
    check_true(T, vf_fig_table_get(ft, i, 15) == 1, "fig3 shear %g (%s): a cycle row", g, kind);
    check_close(T, vf_fig_table_get(ft, i, 12), vf_fig_table_get(ft, i, 6), 0, 2e-6,
                "fig3 shear %g (%s): alpha amplitude of the cycle = classified", g, kind);
    check_close(T, vf_fig_table_get(ft, i, 13), vf_fig_table_get(ft, i, 9), 0, 2e-6,
                "fig3 shear %g (%s): theta amplitude of the cycle = classified", g, kind);
    check_close(T, vf_fig_table_get(ft, i, 14), vf_fig_table_get(ft, i, 10), 2e-6, 0,
                "fig3 shear %g (%s): frequency of the cycle = classified", g, kind);
  }
  /* the last row (swinging, shear 30) against a tight classification */
  size_t last = ft ? vf_fig_table_nrow(ft) - 1 : 0;
  vf_params q = point(0.9, 6.0, 0.0, 30.0);
  vf_model *m = vf_model_alloc(t, &q, &st);
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.int_rtol = 1e-12, cp.int_atol = 1e-14, cp.period_rtol = 1e-11;
  vf_classify_workspace *cw = m ? vf_classify_alloc(m, &cp, &st) : NULL;
  vf_attractor a;
  double a0, th0;
  vf_coexist_initial(m, 0, &a0, &th0);
  st = cw ? vf_classify(cw, a0, th0, &a) : st;
  check_close(T, ft ? vf_fig_table_get(ft, last, 14) : NAN, st == VF_SUCCESS ? 1 / a.period : NAN,
              1e-8, 0, "fig3 shear 30: frequency of the cycle = tight classification");
  vf_classify_free(cw);
  vf_model_free(m);
  vf_fig_table_free(ft);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t78 = vf_shape_table_alloc(0.78, NULL, &st);
  vf_shape_table *t90 = vf_shape_table_alloc(0.9, NULL, &st);
  small_shear(&T, t78);
  against_integration(&T, t78, point(0.78, 1.0, 0.0, 10.0), VF_PAR_ETA_IN, 3.0, 4.3127,
                      VF_CYC_SWINGING, 0.0, "swinging V* 0.78 eta_in 4.3127 shear 10");
  against_integration(&T, t78, point(0.78, 6.2173, 0.0, 1.0), VF_PAR_SHEAR, 2.385, 1.0,
                      VF_CYC_TUMBLING, M_PI / 2, "tumbling V* 0.78 eta_in 6.2173 shear 2.385");
  against_integration(&T, t90, point(0.9, 7.391, 0.0, 4.5), VF_PAR_ETA_IN, 7.391, 6.0,
                      VF_CYC_TUMBLING, M_PI / 2, "tumbling V* 0.9 eta_in 7.391 shear 4.5");
  hopf_amplitude(&T, t78);
  connection(&T, t78);
  fig2_cycles(&T, t78);
  fig3_cycles(&T, t90);
  vf_shape_table_free(t78);
  vf_shape_table_free(t90);
  return check_done(&T);
}
