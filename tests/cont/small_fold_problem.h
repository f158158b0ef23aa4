/* tests/cont/small_fold_problem.h -- a fold whose curvature scale is
 * L = LS = 1e-5, at x0 = 2L, p = P0:
 *     x0' = (p - P0) - L (exp(u / L) - 1 - u / L),  u = x0 - 2L,
 *     x1' = -1.7 x1 + 0.2 u,
 * fold at u = 0 (np = 1), with its exact Jacobian (fl_jac, column-major)
 * and second derivative B (fl_B).  Shared by the tests of scaling and of
 * difference-step reuse.  Header-only (static inline). */
#ifndef VESFLOW_TESTS_SMALL_FOLD_PROBLEM_H
#define VESFLOW_TESTS_SMALL_FOLD_PROBLEM_H

#include <math.h>

#define LS 1e-5
#define P0 0.5317

static inline int fl_f(const double *x, const double *p, double *f, void *ud) {
  (void)ud;
  double u = x[0] - 2 * LS;
  f[0] = (p[0] - P0) - LS * (expm1(u / LS) - u / LS);
  f[1] = -1.7 * x[1] + 0.2 * u;
  return 0;
}

static inline int fl_jac(const double *x, const double *p, double *J, void *ud) {
  (void)p; (void)ud;
  double u = x[0] - 2 * LS;
  J[0] = -expm1(u / LS);
  J[1] = 0.2;
  J[2] = 0.0;
  J[3] = -1.7;
  return 0;
}

static inline int fl_B(const double *x, const double *p, const double *q1,
                       const double *q2, double *out, void *ud) {
  (void)p; (void)ud;
  double u = x[0] - 2 * LS;
  out[0] = -exp(u / LS) / LS * q1[0] * q2[0];
  out[1] = 0.0;
  return 0;
}

#endif
