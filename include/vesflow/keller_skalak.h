/* vesflow/keller_skalak.h -- the Keller-Skalak coefficients f0..f3 and B
 * (docs/model.md section 4).
 *
 * f0, f1 depend on alpha_D only; f2 is the ellipsoidal integral
 * f2 = (1/2) a1 a2 a3 (a1^2 + a2^2) g3', evaluated with Carlson's R_D;
 * f3 = (R_S / 4V) oint phi dS is a surface integral (energy.h).  Both f3
 * readings are computed; the model selects one with vf_f3_reading. */
#ifndef VESFLOW_KELLER_SKALAK_H
#define VESFLOW_KELLER_SKALAK_H

#include "vesflow/energy.h"

#ifdef __cplusplus
extern "C" {
#endif

/* f0 = (1 - alpha^2)/(1 + alpha^2), alpha in (-1, 1). */
double vf_ks_f0(double alpha);
/* f1 = 2 alpha/(1 - alpha^2), alpha in (-1, 1) ("f1^-1" of the paper is 1/f1). */
double vf_ks_f1(double alpha);

/* g3' = int_0^inf ds / [(a1^2+s)(a2^2+s) Delta(s)] by partial fractions in
 * Carlson R_D.  For |a1^2 - a2^2| < 1e-3 (a1^2 + a2^2)/2 the partial fraction
 * cancels, so g3' is interpolated quadratically in (a1^2 - a2^2)^2 between
 * the a1 = a2 limit (Chandrasekhar's identity 4 A11 + A13 = 2/(a1^2 Delta(0)))
 * and well-conditioned partial fractions; near the sphere (all three squared
 * axes within 1e-4) a second-order expansion about the sphere is used.
 * Relative accuracy ~1e-13 (checked against adaptive quadrature in
 * tests/vf/test_keller_skalak.c).
 * Axes positive finite with min/max >= 1e-6 (VF_EINVAL otherwise). */
int vf_ks_g3prime(double a1, double a2, double a3, double *g3p);
/* f2 = (1/2) a1 a2 a3 (a1^2 + a2^2) g3' (sphere: 2/5). */
int vf_ks_f2(double a1, double a2, double a3, double *f2);

/* Everything at one ellipsoid; w supplies the surface quadrature for f3. */
typedef struct {
  double f0, f1, f2;
  double f3dev;  /* deviatoric reading (docs/model.md section 4 default); sphere 6/5 */
  double f3full; /* full reading; sphere 7/5 */
} vf_ks_coeffs;

int vf_ks_coeffs_eval(const vf_surface_quad *w, double a1, double a2,
                      double a3, vf_ks_coeffs *c);

/* Same from surface integrals already computed at these axes (saves the
 * second quadrature when F is needed too). */
int vf_ks_coeffs_from_integrals(double a1, double a2, double a3,
                                const vf_surface_integrals *si, vf_ks_coeffs *c);

/* B = f0 { f1 + 1/[f1 (1 + f2 (eta_in - 1) + f2 f3 eta_mb)] } written as
 * B = 2a/(1+a^2) + (1-a^2)^2 / [2a (1+a^2) D], D = 1 + f2(eta_in-1) + f2 f3 eta_mb
 * (docs/model.md section 4).  alpha in (0, 1), eta_in >= 0, eta_mb >= 0, f2 > 0,
 * f3 > 0; VF_EDOM if alpha <= 0 (B ~ 1/alpha) or D <= 0, VF_EINVAL for other
 * bad input. */
int vf_ks_B(double alpha, double f2, double f3, double eta_in, double eta_mb,
            double *B);

#ifdef __cplusplus
}
#endif
#endif
