/* test_po_floquet.c -- Floquet multipliers of long-period cycles with a
 * multiplier far from the unit circle (cont_po.h).
 *
 * Planar system with a sheared circular cycle r = 1 (polar form)
 *   r' = a r (r^2 - 1),   theta' = omega + b (r^2 - 1),
 * period T = 2 pi / omega, nontrivial multiplier exp(T d(r')/dr |_{r=1}) =
 * exp(2 a T) (closed form), trivial multiplier 1.  The shear b makes the
 * monodromy non-normal.  A second, independent value: for a planar cycle
 * the product of the multipliers is exp(int_0^T div f dt) (Liouville), with
 * div f = 2 a (2 r^2 - 1), integrated by Gauss-Legendre quadrature along the
 * collocated orbit.  Periods 6.1 to 61.7, a of both signs, so that the
 * nontrivial multiplier spans 1e-13 .. 1e13. */
#include <math.h>
#include <stdio.h>

#include "../check.h"
#include "po_problems.h"

/* p = (a, omega, b) */
static int shear_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  double g = p[0] * (x[0] * x[0] + x[1] * x[1] - 1.0);
  double w = p[1] + p[2] * (x[0] * x[0] + x[1] * x[1] - 1.0);
  f[0] = x[0] * g - x[1] * w;
  f[1] = x[1] * g + x[0] * w;
  return 0;
}

static int shear_jac(const double *x, const double *p, double *J, void *u) {
  (void)u;
  double a = p[0], b = p[2], r2 = x[0] * x[0] + x[1] * x[1];
  double g = a * (r2 - 1.0), w = p[1] + b * (r2 - 1.0);
  J[0] = g + 2 * a * x[0] * x[0] - 2 * b * x[0] * x[1];
  J[1] = 2 * a * x[0] * x[1] + w + 2 * b * x[0] * x[0];
  J[2] = 2 * a * x[0] * x[1] - w - 2 * b * x[1] * x[1];
  J[3] = g + 2 * a * x[1] * x[1] + 2 * b * x[0] * x[1];
  return 0;
}

/* T int_0^1 div f(x(s)) ds along the collocated orbit, 5-point
 * Gauss-Legendre on every mesh interval. */
static double divergence_integral(const cont_po *w, double a) {
  static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                               0.5384693101056831, 0.9061798459386640};
  static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  cont_po_orbit o;
  cont_po_get_orbit(w, &o);
  double sum = 0.0, x[2];
  for (int j = 0; j < o.ntst; j++) {
    double h = o.mesh[j + 1] - o.mesh[j];
    for (int q = 0; q < 5; q++) {
      cont_po_orbit_eval(&o, o.mesh[j] + 0.5 * h * (1.0 + gx[q]), x);
      sum += 0.5 * h * gw[q] * 2 * a * (2 * (x[0] * x[0] + x[1] * x[1]) - 1.0);
    }
  }
  return cont_po_period(w) * sum;
}

static void shear_cycle(check_tally *T, double a, double period, int ntst) {
  double p[3] = {a, 2 * PO_PI / period, 0.731};
  cont_problem P = {2, 3, shear_f, shear_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po_params par;
  cont_po_params_default(&par);
  par.ntst = ntst, par.ncol = 4;
  cont_po *w = cont_po_alloc(E, &par);
  circle_guess g = {1.03, 0.0};
  int it, st = cont_po_init(w, guess_circle, &g, 1.02 * period, p);
  st = st ? st : cont_po_solve(w, &it);
  check_true(T, st == CONT_SUCCESS, "a=%g T=%g: collocation converges (%s)", a, period,
             cont_strerror(st));
  check_close(T, cont_po_period(w), period, 1e-10, 0, "a=%g T=%g: period 2 pi/omega", a,
              period);
  double re[2], im[2];
  int itr = 0;
  st = cont_po_floquet(w, re, im, &itr, NULL);
  check_true(T, st == CONT_SUCCESS && im[0] == 0.0 && im[1] == 0.0,
             "a=%g T=%g: multipliers real (%s)", a, period, cont_strerror(st));
  check_close(T, re[itr], 1.0, 0, 1e-6, "a=%g T=%g: trivial multiplier", a, period);
  check_le(T, cont_po_floquet_error(w), 1e-6, "a=%g T=%g: reported |mu_triv - 1|", a,
           period);
  double mu = re[1 - itr];
  check_close(T, mu, exp(2 * a * period), 1e-6, 0, "a=%g T=%g: multiplier exp(2 a T)", a,
              period);
  check_close(T, mu * re[itr], exp(divergence_integral(w, a)), 1e-6, 0,
              "a=%g T=%g: product of multipliers = exp(int div f) by quadrature", a, period);
  cont_po_free(w);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  shear_cycle(&T, 0.2385, 6.1, 40);
  shear_cycle(&T, -0.2385, 6.1, 40);
  shear_cycle(&T, 0.2385, 61.7, 80);   /* multiplier 6e12 */
  shear_cycle(&T, -0.2385, 61.7, 80);  /* multiplier 2e-13 */
  shear_cycle(&T, 0.4173, 43.9, 80);   /* multiplier 8e15 */
  return check_done(&T);
}
