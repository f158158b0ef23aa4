/* po_problems.h -- the periodic-orbit test problems of docs/benchmarks.md, shared
 * by the test_po_*.c programs and bench_po.c (static functions only). */
#ifndef VESFLOW_TESTS_PO_PROBLEMS_H
#define VESFLOW_TESTS_PO_PROBLEMS_H

#include <math.h>

#include "cont/cont_po.h"
#include "cont/cont_po_shoot.h"
#include "cont/cont_problem.h"
#include "cont/cont_status.h"

#define PO_PI 3.14159265358979323846

/* Bautin, Cartesian: p = (mu, l). */
static inline int bautin_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  double r2 = x[0] * x[0] + x[1] * x[1], g = p[0] + p[1] * r2 - r2 * r2;
  f[0] = x[0] * g - x[1];
  f[1] = x[1] * g + x[0];
  return 0;
}

static inline int bautin_jac(const double *x, const double *p, double *J, void *u) {
  (void)u;
  double r2 = x[0] * x[0] + x[1] * x[1], g = p[0] + p[1] * r2 - r2 * r2;
  double dg = p[1] - 2 * r2; /* dg/d(r2) */
  J[0] = g + x[0] * dg * 2 * x[0];
  J[1] = x[1] * dg * 2 * x[0] + 1;
  J[2] = x[0] * dg * 2 * x[1] - 1;
  J[3] = g + x[1] * dg * 2 * x[1];
  return 0;
}

/* Bautin cycle radius^2 s = r^2 (sign +1 outer, -1 inner). */
static inline double bautin_s(double mu, double l, int sign) {
  return 0.5 * (l + sign * sqrt(l * l + 4 * mu));
}

/* Nontrivial multiplier exp(4 pi s (l - 2 s)). */
static inline double bautin_multiplier(double s, double l) {
  return exp(4 * PO_PI * s * (l - 2 * s));
}

/* Brusselator: p = (A, B). */
static inline int bru_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - (p[1] + 1) * x[0] + x[0] * x[0] * x[1];
  f[1] = p[1] * x[0] - x[0] * x[0] * x[1];
  return 0;
}

static inline int bru_jac(const double *x, const double *p, double *J, void *u) {
  (void)u;
  J[0] = -(p[1] + 1) + 2 * x[0] * x[1];
  J[1] = p[1] - 2 * x[0] * x[1];
  J[2] = x[0] * x[0];
  J[3] = -x[0] * x[0];
  return 0;
}

/* Circle phi' = omega - sin phi padded with y' = -gam y: p = (omega, gam). */
static inline int circle_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - sin(x[0]);
  f[1] = -p[1] * x[1];
  return 0;
}

typedef struct {
  double r, T;
} circle_guess;

/* x(s) = r (cos 2 pi s, sin 2 pi s). */
static inline int guess_circle(double s, double *x, void *user) {
  const circle_guess *g = user;
  x[0] = g->r * cos(2 * PO_PI * s);
  x[1] = g->r * sin(2 * PO_PI * s);
  return 0;
}

#endif
