/* geometry_internal.h -- helpers shared inside the vf_ library (not installed). */
#ifndef VESFLOW_GEOMETRY_INTERNAL_H
#define VESFLOW_GEOMETRY_INTERNAL_H

/* pi to double precision (M_PI is not part of strict C11). */
#define VF_PI 3.14159265358979323846

/* Scalar function for the bracketed root solver; returns 0 on success. */
typedef int (*vf__scalar_fn)(double x, void *data, double *fx);

/* Brent's method (inverse quadratic / secant / bisection) on [lo, hi] with
 * f(lo) f(hi) <= 0.  Stops when the bracket is below tol*|x| + 1e-300 or
 * f(x) == 0.  VF_SUCCESS, VF_EINVAL (no sign change), VF_EMAXITER, or the
 * callback's status. */
int vf__root_brent(vf__scalar_fn f, void *data, double lo, double hi,
                   double tol, int maxiter, double *root);

/* ln V*(1, p, q) (docs/model.md section 1). */
int vf__log_vstar(double p, double q, double *lnv);

/* vf_family_axes continued past the oblate end: |s| <= sqrt(2 alpha_max),
 * alpha = alpha_max - s^2 down to -alpha_max (a2 > a1, the same shapes with
 * a1 and a2 swapped).  Used to place the table's interval ends beyond
 * s_max so that derivatives at alpha = 0 are interior. */
#include "vesflow/geometry.h"
int vf__family_axes_ext(const vf_family *fam, double s, double *p, double *q);

#endif
