/* tests/vf/fig_table_check.h -- reading a vf_fig_table in tests: a cell by
 * column name, and whether every cell is finite.  Header-only, no state. */
#ifndef VESFLOW_TESTS_FIG_TABLE_CHECK_H
#define VESFLOW_TESTS_FIG_TABLE_CHECK_H

#include <math.h>
#include <stddef.h>

#include "vesflow/figures.h"

/* NaN for a column the table does not have (so a check on it fails). */
static inline double col(const vf_fig_table *t, size_t i, const char *name) {
  long j = vf_fig_table_col(t, name);
  return j < 0 ? NAN : vf_fig_table_get(t, i, (size_t)j);
}

static inline int all_finite(const vf_fig_table *t) {
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++)
    for (size_t j = 0; j < vf_fig_table_ncol(t); j++)
      if (!isfinite(vf_fig_table_get(t, i, j))) return 0;
  return 1;
}

#endif
