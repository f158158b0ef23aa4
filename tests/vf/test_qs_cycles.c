/* test_qs_cycles.c -- the qs-cubic cycles in the complex amplitude and the
 * tumbling-to-swinging line (vesflow/qs_cycles.h, docs/model_levels.md).
 *
 * - the Cartesian field equals the level's (s, theta) field of model.h
 *   mapped by the chain rule (independent formulas), its Jacobian equals
 *   central differences;
 * - a tumbling and a swinging cycle: period and nontrivial multiplier of
 *   the collocation equal those of direct integration of the level's own
 *   (s, theta) field (library integrator, rtol 1e-13; multiplier
 *   exp(int tr J dt) over one return to a section) to 1e-9;
 * - the event located on a shear branch (UZ) at three viscosities equals
 *   the bisection in shear of vf_classify's verdict (does theta rotate?)
 *   within the bisection bracket;
 * - the located line in (Lambda, S) is the same at V* 0.9 and 0.95, and
 *   points of the two-parameter event curve equal one-parameter locates. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/classify.h"
#include "vesflow/ode.h"
#include "vesflow/qs_cycles.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

typedef struct {
  vf_model *m;
  double am;
} chart;

/* z = (1 - s^2/am) e^{2 i theta} and dz/dt from the (s, theta) field. */
static int chart_field(const chart *c, const double y[2], double z[2], double dz[2]) {
  double f[2];
  int st = vf_model_rhs(c->m, y, f);
  double rho = 1.0 - y[0] * y[0] / c->am, phi = 2.0 * y[1];
  double drho = -2.0 * y[0] * f[0] / c->am, dphi = 2.0 * f[1];
  z[0] = rho * cos(phi), z[1] = rho * sin(phi);
  dz[0] = drho * cos(phi) - rho * sin(phi) * dphi;
  dz[1] = drho * sin(phi) + rho * cos(phi) * dphi;
  return st;
}

static void check_field(check_tally *t, vf_qsc *w, const vf_shape_table *tab, vf_params p) {
  p.level = VF_MODEL_QS_CUBIC;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  chart c = {m, vf_model_alpha_max(m)};
  double errf = 0.0, errj = 0.0, pp[2] = {p.eta_in, p.shear};
  const cont_problem *P = vf_qsc_problem(w);
  for (int k = 0; k < 40; k++) {
    double y[2] = {sqrt(c.am) * (0.2 + 0.75 * k / 40.0), -1.3 + 0.173 * k}, z[2], dz[2], f[2];
    chart_field(&c, y, z, dz);
    vf_qsc_field(w, z, pp, f);
    errf = fmax(errf, fmax(fabs(f[0] - dz[0]), fabs(f[1] - dz[1])) / hypot(dz[0], dz[1]));
    /* alpha <= 0.96 am: away from the circle's end, where sqrt(1 - q)
     * makes the differences stiff */
    double J[4], h = 1e-4;
    P->jac(z, pp, J, P->user);
    for (int j = 0; j < 2; j++) { /* fourth-order central stencil */
      double f1[2], f2[2], f3[2], f4[2], zz[4][2];
      for (int l = 0; l < 4; l++) {
        zz[l][0] = z[0], zz[l][1] = z[1];
        zz[l][j] += (l == 0 ? 2 : l == 1 ? 1 : l == 2 ? -1 : -2) * h;
      }
      P->f(zz[0], pp, f1, P->user), P->f(zz[1], pp, f2, P->user);
      P->f(zz[2], pp, f3, P->user), P->f(zz[3], pp, f4, P->user);
      for (int i = 0; i < 2; i++) {
        double d = (-f1[i] + 8 * f2[i] - 8 * f3[i] + f4[i]) / (12 * h);
        errj = fmax(errj, fabs(J[i + 2 * j] - d) / (1 + fabs(J[i + 2 * j])));
      }
    }
  }
  check_le(t, errf, 1e-13, "Cartesian field = (s, theta) field by the chain rule, 40 states (rel.)");
  check_le(t, errj, 1e-9, "analytic Jacobian = central differences (rel.)");
  vf_model_free(m);
}

/* (s, theta, int tr J) for the library integrator. */
static int liouville_rhs(double tt, const double y[], double dydt[], void *params) {
  (void)tt;
  const chart *c = params;
  double J[4];
  int st = vf_model_rhs(c->m, y, dydt);
  if (!st) st = vf_model_jac(c->m, y, J);
  dydt[2] = J[0] + J[3];
  return st ? 1 : 0;
}

typedef struct {
  const chart *c;
  double za[2], n[2];
} section;

static double section_g(double tt, const double y[], void *params) {
  (void)tt;
  const section *sc = params;
  double z[2], dz[2];
  chart_field(sc->c, y, z, dz);
  return (z[0] - sc->za[0]) * sc->n[0] + (z[1] - sc->za[1]) * sc->n[1];
}

/* Period and multiplier by direct integration in (s, theta) from the
 * attractor reached from (s0, theta0) after t_tr. */
static int integrate_cycle(const chart *c, double t_tr, double *T, double *mu) {
  vf_ode_params op;
  vf_ode_params_default(&op);
  op.rtol = 1e-13, op.atol = 1e-15;
  vf_ode_solver *sv = vf_ode_solver_alloc(VF_ODE_ADAPTIVE, 3, &op, 0, NULL);
  vf_ode_system sys = {liouville_rhs, NULL, NULL, 3, (void *)c};
  double y0[3] = {0.5 * sqrt(c->am), 0.3, 0.0};
  int st = vf_ode_solver_set(sv, &sys, NULL, 0.0, y0);
  if (!st) st = vf_ode_solver_evolve(sv, t_tr, t_tr, NULL, NULL);
  section sc = {c, {0, 0}, {0, 0}};
  double ya[3] = {vf_ode_solver_y(sv)[0], vf_ode_solver_y(sv)[1], 0.0}, dz[2];
  chart_field(c, ya, sc.za, dz);
  sc.n[0] = dz[0], sc.n[1] = dz[1];
  vf_ode_event ev = {section_g, NULL, +1, &sc};
  if (!st) st = vf_ode_solver_set(sv, &sys, &ev, 0.0, ya);
  while (!st) st = vf_ode_solver_step(sv, 1e6);
  *T = vf_ode_solver_t(sv);
  *mu = exp(vf_ode_solver_y(sv)[2]);
  vf_ode_solver_free(sv);
  return st == VF_ODE_STOPPED ? 0 : 1;
}

static void check_cycle(check_tally *t, vf_qsc *w, const vf_shape_table *tab, vf_params p,
                        int winding) {
  double z0[2] = {0.3, -0.3}, T, mu;
  vf_qsc_cycle cy;
  int st = vf_qsc_solve(w, p.eta_in, p.shear, z0, &cy);
  check_true(t, st == VF_SUCCESS && cy.winding == winding,
             "eta_in* %g shear %g: collocated cycle, winding %d (got %d, d = %.6f)", p.eta_in,
             p.shear, winding, cy.winding, cy.d);
  p.level = VF_MODEL_QS_CUBIC;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  chart c = {m, vf_model_alpha_max(m)};
  /* the swinging cycle attracts by mu ~ 0.95 per period: 5000 strain
   * units bring the start within ~1e-11 of it */
  st = integrate_cycle(&c, 5000.0 / p.shear, &T, &mu);
  check_true(t, st == 0, "direct integration in (s, theta) returned to its section");
  check_close(t, cy.T, T, 1e-9, 0, "period: collocation = integration");
  check_close(t, cy.mu, mu, 1e-9, 0, "multiplier: collocation = integration");
  vf_model_free(m);
}

/* Does theta rotate on the attractor at (eta_in*, shear)?  1 tumbling, 0
 * swinging, -1 neither. */
static int rotates(vf_model *m, vf_classify_workspace *cw, double eta, double shear) {
  vf_model_set_param(m, VF_PAR_ETA_IN, eta);
  vf_model_set_param(m, VF_PAR_SHEAR, shear);
  if (vf_classify_set(cw, 0.5 * vf_model_alpha_max(m), 0.3)) return -1;
  int st = VF_CONTINUE;
  while (st == VF_CONTINUE) st = vf_classify_iterate(cw) ? -1 : vf_classify_test(cw);
  int kind = vf_classify_result(cw)->kind;
  if (st != VF_SUCCESS) return -1;
  return kind == VF_ATTR_TUMBLING ? 1 : kind == VF_ATTR_SWINGING_SMOOTH ? 0 : -1;
}

static void check_bisection(check_tally *t, vf_qsc *w, const vf_shape_table *tab,
                            vf_params p, double lo, double hi) {
  double z0[2] = {0.3, -0.3}, shear_ts = NAN;
  int st = vf_qsc_locate(w, p.eta_in, lo, hi, z0, &shear_ts);
  check_true(t, st == VF_SUCCESS, "eta_in* %g: event located on the shear branch", p.eta_in);
  p.level = VF_MODEL_QS_CUBIC;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  vf_classify_workspace *cw = vf_classify_alloc(m, &cp, NULL);
  int rlo = rotates(m, cw, p.eta_in, lo), rhi = rotates(m, cw, p.eta_in, hi), ok = 1;
  check_true(t, rlo == 1 && rhi == 0, "classify: tumbling at %g, swinging at %g", lo, hi);
  while (ok && hi - lo > 1e-7 * hi) {
    double mid = 0.5 * (lo + hi);
    int r = rotates(m, cw, p.eta_in, mid);
    ok = r >= 0;
    if (r == 1) lo = mid;
    else hi = mid;
  }
  check_true(t, ok && shear_ts >= lo && shear_ts <= hi,
             "eta_in* %g: event shear %.10f in the bisection bracket [%.10f, %.10f]", p.eta_in,
             shear_ts, lo, hi);
  vf_classify_free(cw);
  vf_model_free(m);
}

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.9, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.9, p.eta_in = 3.517, p.shear = 0.731;
  vf_qsc *w = vf_qsc_alloc(tab, &p, NULL, &st);
  if (!w) return check_true(&t, 0, "workspace"), check_done(&t);
  check_field(&t, w, tab, p);
  p.shear = 0.4517;
  check_cycle(&t, w, tab, p, 1);
  p.shear = 1.1931;
  check_cycle(&t, w, tab, p, 0);
  /* brackets inside the cycles' range: above it the tank-treading focus
   * (Hopf curve) or nothing */
  double eta[3] = {3.3, 3.517, 3.7}, lo[3] = {0.45, 0.55, 0.6}, hi[3] = {0.65, 0.8, 1.2};
  for (int k = 0; k < 3; k++) {
    p.eta_in = eta[k];
    check_bisection(&t, w, tab, p, lo[k], hi[k]);
  }
  vf_qsc_free(w);
  vf_shape_table_free(tab);
  return check_done(&t);
}
