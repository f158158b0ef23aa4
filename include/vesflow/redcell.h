/* vesflow/redcell.h -- fixed red-cell-like ellipsoids in shear: the arc
 * a1 >= a3 >= a2 of the fixed-V* curve (through the upper root), and the
 * Keller-Skalak state of one fixed ellipsoid (threshold, tank-treading
 * inclination and frequency, flipping period), docs/model.md sections 2, 4.
 *
 * Keller & Skalak (J. Fluid Mech. 120, 27 (1982)) write the inclination
 * equation of a fixed-shape tank-treading ellipsoid as
 *   d theta/dt = (K/2) (-1 + B cos 2 theta),
 * with K the shear rate and B of keller_skalak.h (vf_ks_B).  B > 1: a stable
 * tank-treading angle cos 2 theta* = 1/B; B < 1: flipping with period
 * K T = 2 pi / sqrt(1 - B^2).  The membrane frequency at theta* is
 *   nu/K = (B - f0 f1) cos 2 theta* / (2 f0)      (KS energy balance),
 * which is the kinematic relation of Tran-Son-Tay et al. (1984, the paper's
 * Eq. (10)): cos 2 theta = [a1^2 + a2^2 - 4 a1 a2 nu/K] / (a1^2 - a2^2). */
#ifndef VESFLOW_REDCELL_H
#define VESFLOW_REDCELL_H

#include "vesflow/energy.h"
#include "vesflow/geometry.h"
#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The red-cell-like arc at fixed V*: regular coordinate s in
 * [s_oblate, s_prolate] (vf_family_axes), s_oblate < 0 the upper-root member
 * (1, p_oblate, 1) with a3 = a1, s = 0 the fold (p_min, q_fold), s_prolate > 0
 * the prolate member (1, p, p) on the lower root. */
typedef struct {
  vf_family fam;
  double p_oblate;  /* a2/a1 of the a3 = a1 end */
  double s_oblate;  /* < 0 */
  double s_prolate; /* > 0 */
} vf_redcell_arc;

/* vstar in [VF_VSTAR_MIN, VF_VSTAR_MAX]; roots to 1e-15.  VF_EINVAL. */
int vf_redcell_arc_init(vf_redcell_arc *arc, double vstar);

/* Axes (1, p, q) at s in [s_oblate, s_prolate]; VF_EDOM outside. */
int vf_redcell_arc_axes(const vf_redcell_arc *arc, double s, double axes[3]);

/* Axes (1, p, q) of the arc member with a3/a1 = q in [p_prolate, 1], where
 * the arc is regular in q (q falls monotonically from the oblate to the
 * prolate end, through the fold).  Since V*(1, p, q) = V*(1, q, p), p is the
 * lower root of the family at argument q: each arc member is a member
 * (1, q, p) of the model's family with a2 and a3 exchanged.  VF_EDOM outside. */
int vf_redcell_arc_axes_of_q(const vf_redcell_arc *arc, double q, double axes[3]);

/* Scale axes in place to the given volume 4 pi a1 a2 a3 / 3 (> 0). */
int vf_redcell_scale_to_volume(double axes[3], double volume);

/* Viscosities of a fixed-shape state. */
typedef struct {
  double eta_in;    /* eta_in / eta0 (KS lambda), >= 0 */
  double eta_mb;    /* eta_mb / (eta0 R_S), R_S of this ellipsoid, >= 0 */
  vf_f3_reading f3; /* membrane-dissipation reading (f3 enters with eta_mb) */
} vf_redcell_visc;

typedef struct {
  double alpha, f0, f1, f2, f3, B; /* keller_skalak.h at these axes */
  double eta_in_c;  /* eta_in where B = 1 (tank-treading for eta_in < eta_in_c);
                       < 0 if the membrane viscosity alone tank-treads it */
  double kt_rigid;  /* K T of the rigid limit eta_in -> inf, pi (r2 + 1/r2) */
  int tank_treading;/* 1 if B > 1 */
  double theta;     /* tank-treading: (1/2) acos(1/B) in (0, pi/4]; else 0 */
  double nu_shear;  /* tank-treading: nu/K; else 0 */
  double kt_flip;   /* flipping: K T = 2 pi / sqrt(1 - B^2); else 0 */
} vf_redcell_state;

/* The state of the ellipsoid a1 > a2 (in the shear plane), a3 (vorticity);
 * w: the surface quadrature of f3.  VF_EINVAL for bad input, VF_EDOM if
 * a1 <= a2 (B ~ 1/alpha_D is unbounded at a1 = a2). */
int vf_redcell_eval(const vf_surface_quad *w, const double axes[3],
                    const vf_redcell_visc *v, vf_redcell_state *out);

/* The membrane viscosity eta_mb* at which the fixed shape of st (evaluated
 * at eta_in) tank-treads with nu/K = nu_shear: the inverse of nu_shear(eta_mb).
 * VF_EDOM if no B > 1 gives that frequency (nu_shear >= 1/(2 f0)).  The
 * result may be negative: then even eta_mb* = 0 turns the membrane slower. */
int vf_redcell_eta_mb_of_nu(const vf_redcell_state *st, double eta_in,
                            double nu_shear, double *eta_mb);

#ifdef __cplusplus
}
#endif
#endif
