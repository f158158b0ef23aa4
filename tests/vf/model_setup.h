/* tests/vf/model_setup.h -- the shape table of V* and a model (default
 * level and viscosity eta_in* 1) at eta_mb*, shear: the start of tests
 * that work at one parameter point.  Header-only, no state. */
#ifndef VESFLOW_TESTS_MODEL_SETUP_H
#define VESFLOW_TESTS_MODEL_SETUP_H

#include <stddef.h>

#include "vesflow/model.h"
#include "vesflow/shape_table.h"

/* *tab (to free with vf_shape_table_free) and the model (vf_model_free)
 * with parameters *p; NULL when either allocation fails. */
static inline vf_model *setup_model(double vstar, double eta_mb, double shear,
                                    vf_shape_table **tab, vf_params *p) {
  int st;
  *tab = vf_shape_table_alloc(vstar, NULL, &st);
  vf_params_default(p);
  p->vstar = vstar;
  p->eta_mb = eta_mb;
  p->shear = shear;
  return *tab ? vf_model_alloc(*tab, p, &st) : NULL;
}

#endif
