/* tests/cont/vec_helpers.h -- small vector norms shared by the sparse tests.
 * Header-only (static inline). */
#ifndef VESFLOW_TESTS_VEC_HELPERS_H
#define VESFLOW_TESTS_VEC_HELPERS_H

#include <math.h>

/* max_i |a_i - b_i| */
static inline double max_abs_diff(int n, const double *a, const double *b) {
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

/* max_i |a_i| */
static inline double max_abs(int n, const double *a) {
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

#endif
