/* src/model_qs_internal.h -- private: the quasi-spherical geometry and
 * energy of the l = 2 constraint circle (docs/model_levels.md), used by the
 * model levels of model.c. */
#ifndef VESFLOW_MODEL_QS_INTERNAL_H
#define VESFLOW_MODEL_QS_INTERNAL_H

/* alpha_D = K r + O(r^2), K = sqrt(15/2pi)/2 (the paper, before Eq. (6)). */
#define VF_QS_K 0.7725484040463791 /* sqrt(15 / (2 pi)) / 2 */

/* Cubic coefficient of F on the circle, F = 8 pi + 6 Delta_S
 * - C3 Delta_S^(3/2) sin 3chi + O(Delta_S^2): the limit V* -> 1 of
 * (F_oblate - F_prolate) / (2 Delta_S^(3/2)) of the exact ellipsoid energies
 * (tests/vf/test_model_qs.c extrapolates it to 0.509750, equal to
 * (2/7) sqrt(10/pi) within 1e-7). */
#define VF_QS_C3 0.5097497474722203  /* (2/7) sqrt(10 / pi) */

/* Delta_S = 4 pi (V*^(-2/3) - 1), from V* = (1 + Delta_S / 4 pi)^(-3/2). */
double vf__qs_delta_s(double vstar);

/* The circle's end alpha_max = K r_max = K sqrt(Delta_S) / 2 (u20 = 0). */
double vf__qs_alpha_max(double vstar);

/* Bending energy of the qs-cubic level at s (alpha = am - s^2, chi the
 * angle on the circle with cos chi = alpha / am): F and, if non-NULL,
 * dF/ds and d2F/ds2.  amp = C3 Delta_S^(3/2).  |s| < sqrt(2 am). */
void vf__qs_cubic_energy(double am, double delta_s, double s, double *F,
                         double *Fs, double *Fss);

#endif
