/* tests/vf/test_cycles_chart.c -- vesflow/cycles.h in the regular chart
 * (xi = ln(s_max - s), dtau = dt / alpha_D) against the s chart and against
 * independent integration, and its end next to the connection:
 *  (a) far from alpha_D = 0 both charts give the same period, multiplier
 *      and (swinging) amplitude;
 *  (b) a tumbling cycle with alpha_min ~ 1e-8 (beyond the s chart's
 *      1e-4): period = vf_classify's at rtol 1e-12; multiplier = Liouville's
 *      exp(int tr J dt) along an adaptive (Dormand-Prince) integration of
 *      the model's own (s, theta) field over one period; the s chart's
 *      multiplier at its smallest alpha_end is off by far more;
 *  (c) p* (alpha_min^nu linear in p) against vf_tsc_locate: tumbling in
 *      shear at eta_in* 4.6, swinging in eta_in* at shear 10 (alpha_end
 *      1e-12), tumbling in shear at eta_mb* 10 (nu = 0.11: alpha_end
 *      1e-100). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../check.h"
#include "classify_tight.h"
#include "cont/cont_po_shoot.h"
#include "vesflow/classify.h"
#include "vesflow/cycles.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

static vf_params point(double eta_in, double eta_mb, double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78, p.eta_in = eta_in, p.eta_mb = eta_mb, p.shear = shear;
  return p;
}

static vf_cycles *run(check_tally *T, const vf_shape_table *t, vf_params p, int vary,
                      double from, double to, int kind, int chart, double alpha_end,
                      const char *what) {
  int st;
  char msg[256] = "";
  vf_cycles_params cp;
  vf_cycles_params_default(&cp);
  cp.chart = chart, cp.alpha_end = alpha_end;
  if (chart == VF_CYC_CHART_S) cp.po.ntst = 60; /* as the s chart always ran */
  vf_cycles *w = vf_cycles_alloc(t, &p, vary, from, to, kind, &cp, &st, msg, sizeof msg);
  if (w) st = vf_cycles_run(w);
  check_true(T, w && st == VF_SUCCESS && vf_cycles_nrows(w) > 2,
             "%s: branch computed (%s %s, %zu rows)", what, vf_strerror(st),
             w ? vf_cycles_message(w) : msg, w ? vf_cycles_nrows(w) : 0);
  return w;
}

static const vf_cycles_row *row_at(const vf_cycles *w, double value) {
  for (size_t i = 0; w && i < vf_cycles_nrows(w); i++)
    if (vf_cycles_get_row(w, i)->param == value) return vf_cycles_get_row(w, i);
  return NULL;
}

static const vf_cycles_row *last_row(const vf_cycles *w) {
  return w && vf_cycles_nrows(w) ? vf_cycles_get_row(w, vf_cycles_nrows(w) - 1) : NULL;
}

/* (a) the row at exactly `at` in both charts */
static void charts_agree(check_tally *T, const vf_shape_table *t, vf_params p, int vary,
                         double from, double to, double at, int kind, const char *what) {
  vf_cycles *ws = run(T, t, p, vary, from, to, kind, VF_CYC_CHART_S, 1e-4, what);
  vf_cycles *wr = run(T, t, p, vary, from, to, kind, VF_CYC_CHART_REGULAR, 1e-4, what);
  const vf_cycles_row *rs = row_at(ws, at), *rr = row_at(wr, at);
  check_true(T, rs && rr, "%s: a row at exactly %g in both charts", what, at);
  if (rs && rr) {
    check_close(T, rr->period, rs->period, 1e-9, 0, "%s: period, regular = s chart", what);
    check_close(T, rr->mu, rs->mu, 1e-9, 1e-10, "%s: multiplier, regular = s chart", what);
    /* an extremum between mesh points: the orbit there converges like
     * h^(m+1), not superconvergent as the period (s chart: 60 intervals) */
    check_close(T, rr->alpha_min, rs->alpha_min, 1e-6, 0, "%s: alpha_min", what);
    if (kind == VF_CYC_SWINGING)
      check_close(T, rr->amplitude, rs->amplitude, 1e-8, 0,
                  "%s: amplitude (rms of (s, theta) over time)", what);
  }
  vf_cycles_free(ws);
  vf_cycles_free(wr);
}

/* The model's field with q' = tr J: Liouville's integrand, for cont_ode. */
static int liouville_f(const double *x, const double *p, double *f, void *user) {
  (void)p;
  double J[4];
  int st = vf_model_rhs(user, x, f);
  if (st == VF_SUCCESS) st = vf_model_jac(user, x, J);
  f[2] = J[0] + J[3];
  return st == VF_SUCCESS ? 0 : 1;
}

/* mu = exp(int_0^T tr J dt) over one period T from a point of the cycle
 * (the attractor after 60 periods from the classification's start). */
static double liouville_mu(vf_model *m, double alpha0, double theta0, double period) {
  double p[1] = {0.0};
  cont_problem P = {.n = 3, .np = 1, .f = liouville_f, .user = m};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_ode_params op;
  cont_ode_params_default(&op);
  op.rtol = 1e-12, op.atol = 1e-15, op.max_steps = 10000000;
  cont_ode *o = E ? cont_ode_alloc(E, &op) : NULL;
  double x[3] = {vf_model_s_of_alpha(m, alpha0), theta0, 0.0};
  int st = o ? cont_ode_flow(o, x, p, 60 * period, NULL) : -1;
  x[2] = 0.0;
  if (st == 0) st = cont_ode_flow(o, x, p, period, NULL);
  cont_ode_free(o);
  cont_eval_free(E);
  return st == 0 ? exp(x[2]) : NAN;
}

/* (b) */
static void near_the_end(check_tally *T, const vf_shape_table *t) {
  vf_params p = point(4.6, 0.0, 1.0);
  double am = vf_shape_table_alpha_max(t);
  vf_cycles *w = run(T, t, p, VF_PAR_SHEAR, 5.0, 50.0, VF_CYC_TUMBLING,
                     VF_CYC_CHART_REGULAR, 1.9e-8 / am, "tumbling to alpha_min 1.9e-8");
  vf_cycles *ws = run(T, t, p, VF_PAR_SHEAR, 5.0, 50.0, VF_CYC_TUMBLING, VF_CYC_CHART_S,
                      VF_CYC_ALPHA_END_MIN_S, "s chart to its alpha_end");
  const vf_cycles_row *r = last_row(w), *rs = last_row(ws);
  if (!r || !rs) { vf_cycles_free(w); vf_cycles_free(ws); return; }
  check_close(T, r->alpha_min, 1.9e-8, 1e-9, 0, "the last row ends on alpha_min (TS)");
  p.shear = r->param;
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_attractor a;
  double a0, th0;
  st = classify_tight(m, &a, &a0, &th0);
  check_true(T, st == VF_SUCCESS && a.kind == VF_ATTR_TUMBLING,
             "shear %.12g: integration tumbles (%s)", r->param, vf_attractor_name(a.kind));
  check_close(T, r->period, a.period, 1e-9, 0, "alpha_min 1.9e-8: period = vf_classify's");
  double mu = liouville_mu(m, a0, th0, r->period);
  check_close(T, r->mu, mu, 1e-7, 0, "alpha_min 1.9e-8: multiplier = exp(int tr J dt) "
              "along a Dormand-Prince integration");
  /* the s chart's last row, against the same integration at its shear */
  vf_model_set_param(m, VF_PAR_SHEAR, rs->param);
  double mus = liouville_mu(m, a0, th0, rs->period);
  check_true(T, fabs(rs->mu - mus) > 1e-3 && fabs(r->mu - mu) < 1e-3 * fabs(rs->mu - mus),
             "the s chart's multiplier at alpha_min %.2g is off by %.3g (regular: %.2g at "
             "1.9e-8)", rs->alpha_min, rs->mu - mus, r->mu - mu);
  vf_model_free(m);
  vf_cycles_free(w);
  vf_cycles_free(ws);
}

/* The connection's shear at p (vf_tsc_locate in [shear/1.05, shear 1.05]). */
static double tsc_shear(const vf_shape_table *t, vf_params p) {
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_tsc_workspace *tw = m ? vf_tsc_alloc(m, NULL, &st) : NULL;
  vf_tsc_locate_result res;
  char msg[160];
  st = tw ? vf_tsc_locate(tw, p.shear / 1.05, p.shear * 1.05, 0.0, &res, msg, sizeof msg) : st;
  vf_tsc_free(tw);
  vf_model_free(m);
  return st == VF_SUCCESS ? res.shear : NAN;
}

/* (c) */
static void pstar_shear(check_tally *T, const vf_shape_table *t, vf_params p, double from,
                        double alpha_end, double rtol, const char *what) {
  vf_cycles *w = run(T, t, p, VF_PAR_SHEAR, from, 50.0, VF_CYC_TUMBLING,
                     VF_CYC_CHART_REGULAR, alpha_end, what);
  size_t n = w ? vf_cycles_nspecial(w) : 0;
  const vf_cycles_special *sp = n ? vf_cycles_get_special(w, n - 1) : NULL;
  check_true(T, sp && sp->type == VF_CYC_SP_CONNECTION, "%s: ends at TS", what);
  if (sp) {
    p.shear = sp->p_star;
    double ref = tsc_shear(t, p);
    check_close(T, sp->p_star, ref, rtol, 0, "%s: p* = vf_tsc_locate's %.12g", what, ref);
    check_close(T, sp->shear_conn, ref, 1e-12, 0, "%s: shear_conn = vf_tsc_locate", what);
  }
  vf_cycles_free(w);
}

/* G of the connection at eta_in (shear 10): its zero by the secant method. */
static double g_at(vf_tsc_workspace *tw, vf_model *m, double eta_in) {
  vf_tsc_eval_info info;
  vf_model_set_param(m, VF_PAR_ETA_IN, eta_in);
  return vf_tsc_eval(tw, &info) == VF_SUCCESS ? info.G : NAN;
}

static void pstar_eta_in(check_tally *T, const vf_shape_table *t) {
  vf_params p = point(1.0, 0.0, 10.0);
  vf_cycles *w = run(T, t, p, VF_PAR_ETA_IN, 3.0, 5.0, VF_CYC_SWINGING,
                     VF_CYC_CHART_REGULAR, 1e-12, "swinging in eta_in to 1e-12");
  size_t n = w ? vf_cycles_nspecial(w) : 0;
  const vf_cycles_special *sp = n ? vf_cycles_get_special(w, n - 1) : NULL;
  check_true(T, sp && sp->type == VF_CYC_SP_CONNECTION, "swinging in eta_in: ends at TS");
  int st;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_tsc_workspace *tw = vf_tsc_alloc(m, NULL, &st);
  double x0 = 4.5845, x1 = 4.5847, g0 = g_at(tw, m, x0), g1 = g_at(tw, m, x1);
  for (int it = 0; it < 30 && fabs(x1 - x0) > 1e-14 * x1 && g1 != g0; it++) {
    double x2 = x1 - g1 * (x1 - x0) / (g1 - g0);
    x0 = x1, g0 = g1, x1 = x2, g1 = g_at(tw, m, x1);
  }
  if (sp)
    check_close(T, sp->p_star, x1, 1e-8, 0,
                "swinging: p* = eta_in of the connection at shear 10 (G = 0: %.12g)", x1);
  vf_tsc_free(tw);
  vf_model_free(m);
  vf_cycles_free(w);
}

/* Other model levels keep the s chart: alpha_end below its limit refused. */
static void other_levels(check_tally *T, const vf_shape_table *t) {
  vf_params p = point(4.6, 0.0, 1.0);
  p.level = VF_MODEL_QS_CUBIC;
  vf_cycles_params cp;
  vf_cycles_params_default(&cp);
  cp.alpha_end = 1e-12;
  int st;
  char msg[256] = "";
  vf_cycles *w = vf_cycles_alloc(t, &p, VF_PAR_SHEAR, 5.0, 50.0, VF_CYC_TUMBLING, &cp, &st,
                                 msg, sizeof msg);
  check_true(T, !w && st == VF_EINVAL && strstr(msg, "alpha_end"),
             "qs-cubic level, alpha_end 1e-12: refused (%s)", msg);
  vf_cycles_free(w);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  charts_agree(&T, t, point(1.0, 0.0, 10.0), VF_PAR_ETA_IN, 3.0, 4.3127, 4.3127,
               VF_CYC_SWINGING, "swinging eta_in 4.3127 shear 10");
  charts_agree(&T, t, point(6.2173, 0.0, 1.0), VF_PAR_SHEAR, 2.385, 1.0, 2.385,
               VF_CYC_TUMBLING, "tumbling eta_in 6.2173 shear 2.385");
  other_levels(&T, t);
  near_the_end(&T, t);
  pstar_shear(&T, t, point(4.6, 0.0, 1.0), 5.0, 1e-12, 1e-8, "tumbling in shear, eta_in 4.6");
  pstar_eta_in(&T, t);
  pstar_shear(&T, t, point(1.0, 10.0, 1.0), 2.0, 1e-100, 1e-8,
              "tumbling in shear, eta_mb 10 (alpha_end 1e-100)");
  vf_shape_table_free(t);
  return check_done(&T);
}
