/* tests/cont/ab_counting.h -- the ab problem (ab_problem.h) with callbacks
 * that count their own calls, for tests that check the engine's evaluation
 * counters against them.  user is an ab_counts.  Header-only (static
 * inline). */
#ifndef VESFLOW_TESTS_AB_COUNTING_H
#define VESFLOW_TESTS_AB_COUNTING_H

#include "ab_problem.h"

typedef struct {
  long nf, njac; /* f and Jacobian calls */
} ab_counts;

static inline int cab_f(const double *x, const double *p, double *f, void *u) {
  ((ab_counts *)u)->nf++;
  return ab_f(x, p, f, NULL);
}

static inline int cab_jac(const double *x, const double *p, double *J, void *u) {
  ((ab_counts *)u)->njac++;
  return ab_jac(x, p, J, NULL);
}

#endif
