/* test_po_orbit.c -- periodic orbits at fixed parameters: collocation
 * (cont_po.h) and multiple shooting (cont_po_shoot.h) against the Bautin
 * closed forms (radii r^2 = (l +- sqrt(l^2 + 4 mu))/2, period 2 pi,
 * nontrivial multiplier exp(4 pi s (l - 2 s))) and against each other on
 * the Brusselator; the trivial multiplier; the collocation orders (h^{2m}
 * for the period and at mesh points, h^{m+1} inside the intervals); mesh
 * adaptation on a relaxation-like Brusselator cycle. */
#include <math.h>
#include <stdio.h>

#include "../check.h"
#include "po_problems.h"

static cont_po *colloc(cont_eval *E, int N, int m) {
  cont_po_params par;
  cont_po_params_default(&par);
  par.ntst = N, par.ncol = m;
  return cont_po_alloc(E, &par);
}

/* nontrivial multiplier of a planar orbit */
static double other_multiplier(const double *re, int itriv) { return re[1 - itriv]; }

/* Error against the exact cycle r (cos(2 pi s + ph), sin(2 pi s + ph)),
 * the phase ph from x(0): max over the mesh points and over the points a
 * third into each interval. */
static void radius_errors(const cont_po *w, double r, double *emesh, double *emid) {
  cont_po_orbit o;
  cont_po_get_orbit(w, &o);
  double x[2], ph;
  cont_po_orbit_eval(&o, 0.0, x);
  ph = atan2(x[1], x[0]);
  *emesh = *emid = 0.0;
  for (int j = 0; j < o.ntst; j++)
    for (int q = 0; q < 2; q++) {
      double s = o.mesh[j] + (q ? (o.mesh[j + 1] - o.mesh[j]) / 3.0 : 0.0);
      cont_po_orbit_eval(&o, s, x);
      double e = hypot(x[0] - r * cos(2 * PO_PI * s + ph), x[1] - r * sin(2 * PO_PI * s + ph));
      if (q) *emid = fmax(*emid, e);
      else *emesh = fmax(*emesh, e);
    }
}

static void bautin_cycle(check_tally *T, cont_eval *E, int sign) {
  double mu = -0.2137, l = 1.3, p[2] = {mu, l}, s = bautin_s(mu, l, sign), r = sqrt(s);
  const char *tag = sign > 0 ? "outer" : "inner";
  cont_po *w = colloc(E, 40, 4);
  circle_guess g = {1.04 * r, 0.0};
  int it, st = cont_po_init(w, guess_circle, &g, 6.1, p);
  st = st ? st : cont_po_solve(w, &it);
  check_true(T, st == CONT_SUCCESS, "bautin %s: collocation converges (%s, %d it)", tag,
             cont_strerror(st), it);
  check_close(T, cont_po_period(w), 2 * PO_PI, 1e-11, 0, "bautin %s: period 2 pi", tag);
  double em, ei;
  radius_errors(w, r, &em, &ei);
  check_le(T, em, 1e-10, "bautin %s: x(s_j) on the circle r = %.6f at the mesh points", tag, r);
  check_le(T, ei, 1e-8, "bautin %s: x(s) on the circle inside the intervals (h^5)", tag);
  double re[2], im[2];
  int itr;
  st = cont_po_floquet(w, re, im, &itr, NULL);
  check_close(T, re[itr], 1.0, 0, 1e-9, "bautin %s: trivial multiplier", tag);
  double mu_want = bautin_multiplier(s, l), mu_col = other_multiplier(re, itr);
  check_close(T, mu_col, mu_want, 1e-8, 0, "bautin %s: multiplier exp(4 pi s(l-2s))", tag);
  cont_po_shoot_params sp;
  cont_po_shoot_params_default(&sp);
  sp.nseg = sign > 0 ? 3 : 5; /* the inner cycle is unstable: more segments */
  cont_po_shoot *sh = cont_po_shoot_alloc(E, &sp);
  double x0[2] = {1.03 * r, 0.02};
  st = cont_po_shoot_solve(sh, x0, 6.0, p, &it);
  check_true(T, st == CONT_SUCCESS, "bautin %s: shooting converges (%s, %d it)", tag,
             cont_strerror(st), it);
  check_close(T, cont_po_shoot_period(sh), cont_po_period(w), 1e-8, 0,
              "bautin %s: shooting period = collocation period", tag);
  double rs[2], is[2];
  int its;
  cont_po_shoot_floquet(sh, rs, is, &its, NULL);
  check_close(T, rs[its], 1.0, 0, 1e-9, "bautin %s: shooting trivial multiplier", tag);
  check_close(T, other_multiplier(rs, its), mu_col, 1e-8, 0,
              "bautin %s: shooting multiplier = collocation multiplier", tag);
  cont_po_shoot_free(sh);
  cont_po_free(w);
}

/* Brusselator cycle found by integration and polished by shooting; then
 * collocation on N = 60 intervals from the shooting orbit, with adapt_n
 * mesh adaptations.  Returns the collocation period minus the shooting
 * period; checks agreement to 1e-8 when check = 1. */
static double brusselator(check_tally *T, double dB, int adapt_n, int check) {
  double A = 1.17, B = 1 + A * A + dB, p[2] = {A, B};
  cont_problem P = {2, 2, bru_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_ode *ode = cont_ode_alloc(E, NULL);
  double x0[2] = {A + 0.1, B / A}, Tg = 2 * PO_PI / A * (1 + 0.1 * dB);
  cont_ode_flow(ode, x0, p, 300.0, NULL); /* onto the attracting cycle */
  cont_po_shoot *sh = cont_po_shoot_alloc(E, NULL);
  int it, st = cont_po_shoot_solve(sh, x0, Tg, p, &it);
  double Ts = cont_po_shoot_period(sh), rs[2], is[2], re[2], im[2];
  int its, itr;
  cont_po_shoot_floquet(sh, rs, is, &its, NULL);
  cont_po *w = colloc(E, 60, 4);
  int stc = cont_po_init_flow(w, ode, cont_po_shoot_x0(sh), Ts, p);
  stc = stc ? stc : cont_po_solve(w, &it);
  for (int a = 0; a < adapt_n && !stc; a++) stc = cont_po_adapt(w) || cont_po_solve(w, &it);
  cont_po_floquet(w, re, im, &itr, NULL);
  double dT = cont_po_period(w) - Ts;
  if (check) {
    check_true(T, st == CONT_SUCCESS, "brusselator dB=%g: shooting converges (%s)", dB,
               cont_strerror(st));
    check_close(T, rs[its], 1.0, 0, 1e-9, "brusselator dB=%g: shooting trivial multiplier", dB);
    check_true(T, stc == CONT_SUCCESS, "brusselator dB=%g, %d adaptations: collocation "
               "converges (%s)", dB, adapt_n, cont_strerror(stc));
    check_close(T, cont_po_period(w), Ts, 1e-8, 0,
                "brusselator dB=%g: collocation period = shooting period", dB);
    check_close(T, re[itr], 1.0, 0, 1e-8, "brusselator dB=%g: collocation trivial "
                "multiplier", dB);
    check_close(T, other_multiplier(re, itr), other_multiplier(rs, its), 1e-8, 1e-12,
                "brusselator dB=%g: multipliers agree", dB);
    check_true(T, other_multiplier(re, itr) < 1 && other_multiplier(re, itr) > 0,
               "brusselator dB=%g: the cycle is stable (multiplier %.3g)", dB,
               other_multiplier(re, itr));
  }
  cont_po_free(w);
  cont_po_shoot_free(sh);
  cont_ode_free(ode);
  cont_eval_free(E);
  return dT;
}

/* Orders on the Bautin outer cycle with m Gauss points: period and mesh
 * points O(h^{2m}), inside the intervals O(h^{m+1}); N = 8, 16, 32. */
static void orders(check_tally *T, cont_eval *E, int m) {
  double mu = -0.2137, l = 1.3, p[2] = {mu, l}, r = sqrt(bautin_s(mu, l, 1));
  double eT[3], em[3], ei[3];
  for (int k = 0; k < 3; k++) {
    cont_po *w = colloc(E, 8 << k, m);
    circle_guess g = {r, 0.0};
    cont_po_init(w, guess_circle, &g, 6.2, p);
    cont_po_solve(w, NULL);
    eT[k] = fabs(cont_po_period(w) - 2 * PO_PI);
    radius_errors(w, r, &em[k], &ei[k]);
    cont_po_free(w);
  }
  double oT = log2(eT[1] / eT[2]), om = log2(em[1] / em[2]), oi = log2(ei[1] / ei[2]);
  printf("# m=%d errors N=8,16,32: period %.3g %.3g %.3g; mesh %.3g %.3g %.3g; "
         "interior %.3g %.3g %.3g\n", m, eT[0], eT[1], eT[2], em[0], em[1], em[2],
         ei[0], ei[1], ei[2]);
  check_close(T, oT, 2.0 * m, 0, 0.3, "order of the period error, m = %d (2m)", m);
  check_close(T, om, 2.0 * m, 0, 0.3, "order at the mesh points, m = %d (2m)", m);
  check_close(T, oi, m + 1.0, 0, 0.3, "order inside the intervals, m = %d (m+1)", m);
}

int main(void) {
  check_tally T = {0, 0};
  cont_problem P = {2, 2, bautin_f, bautin_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  bautin_cycle(&T, E, +1);
  bautin_cycle(&T, E, -1);
  orders(&T, E, 2);
  orders(&T, E, 3);
  cont_eval_free(E);
  brusselator(&T, 0.213, 0, 1);
  /* a relaxation-like cycle: the uniform mesh is far off, the adapted one
   * agrees with shooting */
  double e_uni = fabs(brusselator(&T, 2.385, 0, 0));
  double e_ada = fabs(brusselator(&T, 2.385, 2, 1));
  check_le(&T, e_ada / e_uni, 1e-3, "brusselator dB=2.385: adapted mesh period error "
           "%.3g vs uniform %.3g", e_ada, e_uni);
  return check_done(&T);
}
