/* vesflow/energy.h -- surface integrals over an ellipsoid: the bending
 * energy F (docs/model.md section 3) and the membrane-dissipation integrals of
 * the Keller-Skalak f3 (docs/model.md section 4).
 *
 * Quadrature: Gauss-Legendre in t = cos u on [0, 1] times the midpoint rule
 * in v on [0, pi/2] (the periodic trapezoid rule, shifted), using the
 * symmetry of the integrands under t -> -t, v -> -v, v -> pi - v.  Both rules
 * converge spectrally for the smooth periodic/analytic integrands.  The
 * Gauss-Legendre table is computed once in _alloc (GSL glfixed). */
#ifndef VESFLOW_ENERGY_H
#define VESFLOW_ENERGY_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vf_surface_quad vf_surface_quad;

/* nu Gauss-Legendre points in cos u, nv midpoint points in v, each in
 * [4, 2048].  NULL and *status = VF_EINVAL / VF_ENOMEM on failure. */
vf_surface_quad *vf_surface_quad_alloc(size_t nu, size_t nv, int *status);
void vf_surface_quad_free(vf_surface_quad *w);

typedef struct {
  double F;       /* bending energy F / kappa = (1/2) oint (C1+C2)^2 dS; sphere 8 pi */
  double area;    /* oint dS by the same quadrature (cross-check of the rule) */
  double phi_dev; /* oint phi dS, deviatoric phi = 2[2 - 2(n1^2+n2^2) + 2 n1^2 n2^2] */
  double phi_full;/* oint phi dS, full phi = 2[2 - 2(n1^2+n2^2) + 4 n1^2 n2^2] */
} vf_surface_integrals;

/* All integrals at semi-axes (a1, a2, a3): finite, positive, min/max >= 1e-3
 * (VF_EINVAL otherwise).  Allocates nothing; w is read-only (thread-safe). */
int vf_surface_quad_eval(const vf_surface_quad *w, double a1, double a2,
                         double a3, vf_surface_integrals *out);

/* Convenience: F / kappa with a 96 x 96 rule (allocates a workspace). */
int vf_bending_energy(double a1, double a2, double a3, double *F);

#ifdef __cplusplus
}
#endif
#endif
