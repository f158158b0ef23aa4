/* tests/vf/model_fd.h -- the model's Jacobian checked against differences
 * of its right-hand side, for the tests of every model level.  Header-only,
 * no state. */
#ifndef VESFLOW_TESTS_MODEL_FD_H
#define VESFLOW_TESTS_MODEL_FD_H

#include <math.h>

#include "vesflow/model.h"
#include "vesflow/status.h"

/* Richardson-extrapolated central difference of the rhs along y_j:
 * (4 D(h/2) - D(h)) / 3, error O(h^4). */
static inline void model_fd_column(const vf_model *m, const double y[2], int j, double h,
                                   double col[2]) {
  double d[2][2];
  for (int r = 0; r < 2; r++) {
    double hh = r ? h / 2 : h, yp[2] = {y[0], y[1]}, ym[2] = {y[0], y[1]}, f1[2], f2[2];
    yp[j] += hh;
    ym[j] -= hh;
    vf_model_rhs(m, yp, f1);
    vf_model_rhs(m, ym, f2);
    for (int i = 0; i < 2; i++) d[r][i] = (f1[i] - f2[i]) / (2 * hh);
  }
  for (int i = 0; i < 2; i++) col[i] = (4 * d[1][i] - d[0][i]) / 3;
}

/* Worst error of vf_model_jac at y against model_fd_column (step h),
 * relative to the size of each row; INFINITY if the Jacobian fails. */
static inline double model_jac_error(const vf_model *m, const double y[2], double h) {
  double J[4], c0[2], c1[2];
  if (vf_model_jac(m, y, J) != VF_SUCCESS) return INFINITY;
  model_fd_column(m, y, 0, h, c0);
  model_fd_column(m, y, 1, h, c1);
  double fd[4] = {c0[0], c1[0], c0[1], c1[1]}, worst = 0;
  for (int i = 0; i < 2; i++) {
    double scale = fmax(fabs(fd[2 * i]), fabs(fd[2 * i + 1])) + 1e-12;
    for (int j = 0; j < 2; j++) worst = fmax(worst, fabs(J[2 * i + j] - fd[2 * i + j]) / scale);
  }
  return worst;
}

#endif
