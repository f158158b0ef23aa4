/* tests/vf/model_rk4.h -- a classical RK4 step of the model's (s, theta)
 * field written out here, independent of the library's integrators
 * (src/ode.c), for tests that cross-check fixed points and cycles by direct
 * integration.  Header-only, no state. */
#ifndef VESFLOW_TESTS_MODEL_RK4_H
#define VESFLOW_TESTS_MODEL_RK4_H

#include "vesflow/model.h"
#include "vesflow/status.h"

/* One step of size dt in place; returns the first non-success status of
 * vf_model_rhs (y is then left at the step start). */
static inline int model_rk4_step(const vf_model *m, double y[2], double dt) {
  double k1[2], k2[2], k3[2], k4[2], t[2];
  int st = vf_model_rhs(m, y, k1);
  for (int i = 0; i < 2; i++) t[i] = y[i] + 0.5 * dt * k1[i];
  if (st == VF_SUCCESS) st = vf_model_rhs(m, t, k2);
  for (int i = 0; i < 2 && st == VF_SUCCESS; i++) t[i] = y[i] + 0.5 * dt * k2[i];
  if (st == VF_SUCCESS) st = vf_model_rhs(m, t, k3);
  for (int i = 0; i < 2 && st == VF_SUCCESS; i++) t[i] = y[i] + dt * k3[i];
  if (st == VF_SUCCESS) st = vf_model_rhs(m, t, k4);
  if (st != VF_SUCCESS) return st;
  for (int i = 0; i < 2; i++) y[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return VF_SUCCESS;
}

#endif
