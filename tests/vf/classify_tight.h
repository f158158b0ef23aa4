/* tests/vf/classify_tight.h -- the attractor of a model from the first of
 * the documented starts (vf_coexist_initial 0), classified with tolerances
 * tight enough (rtol 1e-12, period 1e-11) for its period to be compared
 * with a continued cycle's.  Header-only, no state. */
#ifndef VESFLOW_TESTS_CLASSIFY_TIGHT_H
#define VESFLOW_TESTS_CLASSIFY_TIGHT_H

#include "vesflow/classify.h"
#include "vesflow/status.h"

/* VF_SUCCESS and *a; the start in *a0, *th0. */
static inline int classify_tight(vf_model *m, vf_attractor *a, double *a0, double *th0) {
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.int_rtol = 1e-12, cp.int_atol = 1e-14, cp.period_rtol = 1e-11;
  int st;
  vf_classify_workspace *cw = vf_classify_alloc(m, &cp, &st);
  if (!cw) return st;
  vf_coexist_initial(m, 0, a0, th0);
  st = vf_classify(cw, *a0, *th0, a);
  vf_classify_free(cw);
  return st;
}

#endif
