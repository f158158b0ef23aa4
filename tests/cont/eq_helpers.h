/* eq_helpers.h -- shared helpers of the equilibrium-continuation tests
 * (header-only, included by tests/cont/test_eq_*.c; not a test itself). */
#ifndef TESTS_CONT_EQ_HELPERS_H
#define TESTS_CONT_EQ_HELPERS_H

#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_io.h"
#include "cont/cont_status.h"

/* Index of the special point of this type whose free parameter is nearest
 * pk, or -1. */
static inline int find_special(const cont_eq *b, int type, double pk) {
  int best = -1, k = cont_eq_param_index(b);
  double dbest = INFINITY;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_special sp;
    cont_eq_get_special(b, s, &sp);
    if (sp.type != type) continue;
    double d = fabs(sp.p[k] - pk);
    if (d < dbest) {
      dbest = d;
      best = s;
    }
  }
  return best;
}

static inline int count_special(const cont_eq *b, int type) {
  int c = 0;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_special sp;
    cont_eq_get_special(b, s, &sp);
    c += sp.type == type;
  }
  return c;
}

#endif
