/* chebyshev_internal.h -- Chebyshev interpolation on [-1, 1] (internal).
 *
 * Convention: f(x) = sum_{k=0}^{n-1} a_k T_k(x) (a_0 already halved). */
#ifndef VESFLOW_CHEBYSHEV_INTERNAL_H
#define VESFLOW_CHEBYSHEV_INTERNAL_H

#include <stddef.h>

/* Nodes of the first kind x_j = cos(pi (j + 1/2) / n), j = 0..n-1. */
void vf__cheb_nodes(size_t n, double *x);

/* Interpolation coefficients a[0..n-1] from values f[j] = f(x_j) (discrete
 * cosine transform, O(n^2); n <= 512). */
void vf__cheb_coeffs(size_t n, const double *f, double *a);

/* Coefficients of d/dx of the series a (length n) into da (length n, the
 * last entry 0); scale multiplies the result (1/half-width of the interval). */
void vf__cheb_deriv(size_t n, const double *a, double scale, double *da);

/* Clenshaw evaluation of one series at x. */
double vf__cheb_eval(size_t n, const double *a, double x);

/* Clenshaw evaluation of m interleaved series: a[k*m + i] is coefficient k of
 * series i; out[i] receives series i at x.  m <= 16. */
void vf__cheb_eval_multi(size_t n, size_t m, const double *a, double x, double *out);

#endif
