/* chebyshev.c -- Chebyshev interpolation helpers (Clenshaw, derivative
 * recurrence); see chebyshev_internal.h. */
#include <math.h>

#include "chebyshev_internal.h"
#include "geometry_internal.h"

void vf__cheb_nodes(size_t n, double *x) {
  for (size_t j = 0; j < n; j++) x[j] = cos(VF_PI * ((double)j + 0.5) / (double)n);
}

void vf__cheb_coeffs(size_t n, const double *f, double *a) {
  /* a_k = (2/n) sum_j f_j cos(pi k (j+1/2)/n), a_0 halved (discrete
   * orthogonality of T_k at the first-kind nodes). */
  for (size_t k = 0; k < n; k++) {
    double sum = 0;
    for (size_t j = 0; j < n; j++)
      sum += f[j] * cos(VF_PI * (double)k * ((double)j + 0.5) / (double)n);
    a[k] = 2.0 * sum / (double)n;
  }
  a[0] *= 0.5;
}

void vf__cheb_deriv(size_t n, const double *a, double scale, double *da) {
  /* With c_0 = 2 a_0: c'_{k-1} = c'_{k+1} + 2 k c_k, c'_n = c'_{n-1} = 0. */
  double next = 0, next2 = 0; /* c'_{k}, c'_{k+1} */
  da[n - 1] = 0;
  for (size_t k = n - 1; k >= 1; k--) {
    double ck = a[k];
    double cur = next2 + 2.0 * (double)k * ck; /* c'_{k-1} */
    da[k - 1] = cur;
    next2 = next;
    next = cur;
  }
  da[0] *= 0.5;
  for (size_t k = 0; k < n; k++) da[k] *= scale;
}

double vf__cheb_eval(size_t n, const double *a, double x) {
  double b1 = 0, b2 = 0, x2 = 2.0 * x;
  for (size_t k = n - 1; k >= 1; k--) {
    double b0 = a[k] + x2 * b1 - b2;
    b2 = b1;
    b1 = b0;
  }
  return a[0] + x * b1 - b2;
}

void vf__cheb_eval_multi(size_t n, size_t m, const double *a, double x, double *out) {
  double b1[16] = {0}, b2[16] = {0}, x2 = 2.0 * x;
  for (size_t k = n - 1; k >= 1; k--) {
    const double *ak = a + k * m;
    for (size_t i = 0; i < m; i++) {
      double b0 = ak[i] + x2 * b1[i] - b2[i];
      b2[i] = b1[i];
      b1[i] = b0;
    }
  }
  for (size_t i = 0; i < m; i++) out[i] = a[i] + x * b1[i] - b2[i];
}
