/* tests/cont/ab_problem.h -- the A->B reaction in a stirred tank (Uppal,
 * Ray & Poore 1974; docs/benchmarks.md), shared by the engine's tests and
 * benchmarks so that the problem is written once:
 *     u1' = -u1 + Da (1 - u1) e^{u2}
 *     u2' = -u2 + Da B (1 - u1) e^{u2} - beta u2
 * p = (Da, B, beta) (AB_DA, AB_B, AB_BETA).  Header-only (static inline). */
#ifndef VESFLOW_TESTS_AB_PROBLEM_H
#define VESFLOW_TESTS_AB_PROBLEM_H

#include <math.h>

enum { AB_DA = 0, AB_B = 1, AB_BETA = 2, AB_NP = 3 };

static inline int ab_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  double E = exp(x[1]), g = p[AB_DA] * (1 - x[0]) * E;
  f[0] = -x[0] + g;
  f[1] = -x[1] + p[AB_B] * g - p[AB_BETA] * x[1];
  return 0;
}

/* Column-major J: J[0] = df0/du1, J[1] = df1/du1, J[2] = df0/du2, J[3] = df1/du2. */
static inline int ab_jac(const double *x, const double *p, double *J, void *u) {
  (void)u;
  double E = exp(x[1]), Da = p[AB_DA], B = p[AB_B];
  J[0] = -1 - Da * E;
  J[1] = -Da * B * E;
  J[2] = Da * (1 - x[0]) * E;
  J[3] = -1 + Da * B * (1 - x[0]) * E - p[AB_BETA];
  return 0;
}

/* g = Da (1-u1) e^{u2}: g_11 = 0, g_12 = -Da E, g_22 = Da (1-u1) E,
 * g_112 = 0, g_122 = -Da E, g_222 = Da (1-u1) E; f = (g, B g) + linear. */
static inline int ab_B(const double *x, const double *p, const double *q,
                       const double *r, double *out, void *u) {
  (void)u;
  double E = exp(x[1]), g12 = -p[AB_DA] * E, g22 = p[AB_DA] * (1 - x[0]) * E;
  double s = g12 * (q[0] * r[1] + q[1] * r[0]) + g22 * q[1] * r[1];
  out[0] = s;
  out[1] = p[AB_B] * s;
  return 0;
}

static inline int ab_C(const double *x, const double *p, const double *q,
                       const double *r, const double *t, double *out, void *u) {
  (void)u;
  double E = exp(x[1]), g122 = -p[AB_DA] * E, g222 = p[AB_DA] * (1 - x[0]) * E;
  double s = g122 * (q[0] * r[1] * t[1] + q[1] * r[0] * t[1] +
                     q[1] * r[1] * t[0]) + g222 * q[1] * r[1] * t[1];
  out[0] = s;
  out[1] = p[AB_B] * s;
  return 0;
}

#endif
