/* test_curve_state.c -- closed-curve detection and state after a failed
 * start.
 *  - A thin ellipse (y0/A)^2 + (y1/B)^2 = 1, A = 1.3, B = 0.0137: the
 *    returning leg passes the start point at distance 2B = 0.027, less than
 *    half a step of 0.1, in the opposite direction.  The run must go all the
 *    way round (arclength = the perimeter, Ramanujan's formula, to 1 %) and
 *    stop as closed past the start, with the default maximum step and with
 *    hmax = 2 (the closing threshold must not grow with the step).
 *  - After a failed cont_eq_set (no equilibrium at the new p) or a failed
 *    cont_curve_set, iterate fails and appends nothing from the previous
 *    curve. */
#include <math.h>
#include <string.h>

#include "eq_helpers.h"

#define EA 1.3
#define EB 0.0137
#define M_PI_VALUE 3.14159265358979323846

static int ell_H(const double *y, double *h, void *u) {
  (void)u;
  h[0] = (y[0] / EA) * (y[0] / EA) + (y[1] / EB) * (y[1] / EB) - 1.0;
  return 0;
}

static int ell_DH(const double *y, double *DH, void *u) {
  (void)u;
  DH[0] = 2 * y[0] / (EA * EA);
  DH[1] = 2 * y[1] / (EB * EB);
  return 0;
}

static void ellipse(check_tally *T, double hmax) {
  cont_curve_fns F = {1, ell_H, ell_DH, NULL, 0, 0, NULL, NULL, NULL};
  cont_curve_params par;
  cont_curve_params_default(&par);
  par.hmax = hmax;
  par.max_points = 20000;
  cont_curve *c = cont_curve_alloc(&F, &par);
  double x0 = 0.3127, y0[2] = {x0, -EB * sqrt(1 - (x0 / EA) * (x0 / EA))};
  double dir[2] = {1.0, 0.0}, prev[2], arc = 0.0;
  int st = cont_curve_set(c, y0, dir);
  memcpy(prev, cont_curve_y(c), sizeof prev);
  while (st == CONT_SUCCESS && cont_curve_test(c) == CONT_CONTINUE) {
    st = cont_curve_iterate(c);
    const double *y = cont_curve_y(c);
    arc += hypot(y[0] - prev[0], y[1] - prev[1]);
    memcpy(prev, y, sizeof prev);
  }
  /* Ramanujan's second approximation (relative error < 1e-3 for any
   * eccentricity); the arclength counted up to the start point */
  double hr = (EA - EB) * (EA - EB) / ((EA + EB) * (EA + EB));
  double per = M_PI_VALUE * (EA + EB) * (1 + 3 * hr / (10 + sqrt(4 - 3 * hr)));
  const double *ye = cont_curve_y(c);
  arc -= hypot(ye[0] - y0[0], ye[1] - y0[1]);
  check_true(T, st == CONT_SUCCESS && cont_curve_stop_reason(c) ==
                    CONT_CURVE_CLOSED,
             "ellipse, hmax %g: stops as a closed curve (%s, reason %d)", hmax,
             cont_strerror(st), cont_curve_stop_reason(c));
  check_close(T, arc, per, 0.01, 0, "ellipse, hmax %g: arclength to the start = perimeter "
              "(%d points)", hmax, cont_curve_npoints(c));
  const double *y = cont_curve_y(c);
  check_le(T, hypot(y[0] - y0[0], y[1] - y0[1]), 2 * hmax,
           "ellipse, hmax %g: last point next to the start", hmax);
  cont_curve_free(c);
}

static int sq_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = x[0] * x[0] + (p[0] - 1.0);
  f[1] = x[1] - 0.5 * x[0];
  return 0;
}

static void stale_eq(check_tally *T) {
  cont_problem P = {2, 1, sq_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -3.0, 0.99);
  double x0[2] = {0.8, 0.4}, p0[1] = {0.3};
  int st = cont_eq_set(b, x0, p0, -1.0);
  for (int k = 0; k < 5 && st == CONT_SUCCESS; k++) st = cont_eq_iterate(b);
  check_true(T, st == CONT_SUCCESS && cont_eq_nrows(b) == 6,
             "first curve: start and 5 points (%d rows)", cont_eq_nrows(b));
  double p1[1] = {1.7}; /* x0^2 = -0.7: no equilibrium */
  st = cont_eq_set(b, x0, p1, -1.0);
  check_true(T, st != CONT_SUCCESS, "set at p without equilibrium fails (%s)",
             cont_strerror(st));
  int it = cont_eq_iterate(b);
  check_true(T, it != CONT_SUCCESS && cont_eq_nrows(b) == 0,
             "iterate after the failed set fails (%s) and adds no row (%d)",
             cont_strerror(it), cont_eq_nrows(b));
  check_true(T, cont_eq_test(b) != CONT_CONTINUE,
             "test after the failed set does not say go on");
  cont_eq_free(b);
  cont_eval_free(E);
}

static void stale_curve(check_tally *T) {
  cont_curve_fns F = {1, ell_H, ell_DH, NULL, 0, 0, NULL, NULL, NULL};
  cont_curve *c = cont_curve_alloc(&F, NULL);
  double y0[2] = {0.0, -EB}, dir[2] = {1.0, 0.0};
  int st = cont_curve_set(c, y0, dir);
  if (!st) st = cont_curve_iterate(c);
  double bad[2] = {NAN, 0.0};
  int s2 = cont_curve_set(c, bad, dir);
  int it = cont_curve_iterate(c);
  check_true(T, st == CONT_SUCCESS && s2 != CONT_SUCCESS && it != CONT_SUCCESS
                    && cont_curve_npoints(c) == 0,
             "curve: iterate after a failed set fails (%s), no points (%d)",
             cont_strerror(it), cont_curve_npoints(c));
  cont_curve_free(c);
}

int main(void) {
  check_tally T = {0, 0};
  ellipse(&T, 0.1);
  ellipse(&T, 2.0);
  stale_eq(&T);
  stale_curve(&T);
  return check_done(&T);
}
