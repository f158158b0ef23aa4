/* vesflow/model.h -- the two-variable vesicle model (docs/model.md section 5).
 *
 * The integrator, the classification, the CLI and the continuation adapter
 * are all built on these signatures: functions may be added, but changing
 * one means changing every caller with it.
 *
 * State.  Internally the model lives in the regular coordinate
 *     y = (s, theta),   s = sqrt(alpha_max - alpha_D)      (docs/model.md section 2)
 * s = 0 is the maximal extension alpha_D = alpha_max (where dF/dalpha_D
 * diverges but every right-hand side in s is smooth), s = s_max =
 * sqrt(alpha_max) is the oblate end alpha_D = 0 (where B ~ 1/alpha_D and the
 * reset rule applies).  Every public output reports alpha_D and theta; s is
 * what integrators and Newton iterate on.
 *
 * Time is reduced, t / tau with tau = eta0 R_S^3 / kappa; energies in kappa.
 *
 * Ownership.  A vf_shape_table (shape_table.h) is built once per V* and
 * shared read-only by any number of models (and threads).  A vf_model borrows
 * its table (the table must outlive it) and holds the parameters; evaluating
 * it allocates nothing and touches no global state. */
#ifndef VESFLOW_MODEL_H
#define VESFLOW_MODEL_H

#include "vesflow/shape_table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The two readings of the membrane dissipation in f3 (docs/model.md section 4). */
typedef enum {
  VF_F3_DEVIATORIC = 0, /* phi = 2[2 - 2(n1^2+n2^2) + 2 n1^2 n2^2], default */
  VF_F3_FULL = 1        /* phi = 2[2 - 2(n1^2+n2^2) + 4 n1^2 n2^2] */
} vf_f3_reading;

/* Model levels (docs/model_levels.md): the same two-variable state
 * (amplitude alpha_D, inclination theta) with the shape energy, the
 * constraint circle and the theta equation of one level of the paper. */
typedef enum {
  VF_MODEL_ELLIPSOID = 0,   /* Eqs. (6)-(7): exact ellipsoid F, Keller-Skalak B (default) */
  VF_MODEL_QS_HARMONIC = 1, /* Eqs. (2)-(5), harmonic F: d F/d r at fixed Delta_S = 0 */
  VF_MODEL_QS_CUBIC = 2,    /* Eqs. (2)-(5), F to third order in the l = 2 amplitudes */
  VF_MODEL_FIXED_SHAPE = 3  /* Keller-Skalak: shape frozen at alpha_fixed (rest prolate) */
} vf_model_level;

/* The shape friction of A0, A1 (docs/model_levels.md): the paper's
 * 32 + 23 eta_in* (default) or the quasi-spherical one with membrane
 * viscosity, 32 + 23 eta_in* + 16 eta_mb*. */
typedef enum {
  VF_FRICTION_KS = 0,   /* A0, A1 ~ 1/(32 + 23 eta_in*) (Eq. (6)) */
  VF_FRICTION_QS_MB = 1 /* A0, A1 ~ 1/(32 + 23 eta_in* + 16 eta_mb*) */
} vf_friction;

/* Upper limits of vf_params_check (closed; the lower limits are 0):
 * viscosities eta_in*, eta_mb* <= VF_ETA_MAX, shear and kT <= VF_SHEAR_MAX,
 * VF_KT_MAX.  They bound the input to finite, representable scales; they
 * are not claims of accuracy (those are documented per command). */
#define VF_ETA_MAX 1e6
#define VF_SHEAR_MAX 1e8
#define VF_KT_MAX 1e8

/* Physical parameters, all reduced (docs/model.md section 1). */
typedef struct {
  double vstar;       /* reduced volume V* in [VF_VSTAR_MIN, VF_VSTAR_MAX]; must equal the table's */
  double eta_in;      /* eta_in* = eta_in / eta0, >= 0 */
  double eta_mb;      /* eta_mb* = eta_mb / (eta0 R_S), >= 0 */
  double shear;       /* gamma_dot* = gamma_dot tau, >= 0 */
  double kT;          /* k_B T / kappa, >= 0 (used by the stochastic integrator only) */
  vf_f3_reading f3;   /* f3 convention */
  vf_model_level level; /* model level, default VF_MODEL_ELLIPSOID (0) */
  vf_friction friction; /* default VF_FRICTION_KS (0) */
  double alpha_fixed; /* VF_MODEL_FIXED_SHAPE: the frozen alpha_D in (0, alpha_max);
                         0 (default) = the rest prolate of the table */
} vf_params;

/* Identifiers of the free parameters (continuation, parameter derivatives). */
typedef enum {
  VF_PAR_SHEAR = 0,
  VF_PAR_ETA_IN = 1,
  VF_PAR_ETA_MB = 2
} vf_param_id;

/* V* = 0.78, eta_in* = 1, eta_mb* = 0, gamma_dot* = 1, kT = 0, deviatoric,
 * ellipsoid level, Keller-Skalak friction, alpha_fixed = 0.  Every new field
 * defaults to 0, so a zero-initialised struct selects today's model. */
void vf_params_default(vf_params *p);

/* VF_SUCCESS or VF_EINVAL; on VF_EINVAL, msg (if non-NULL) receives a
 * one-line reason naming the parameter and its allowed range. */
int vf_params_check(const vf_params *p, char *msg, size_t msglen);

typedef struct vf_model vf_model;

/* Allocate a model on a shared table; p->vstar must match the table's V*.
 * Returns NULL (and *status = VF_EINVAL / VF_ENOMEM) on failure. */
vf_model *vf_model_alloc(const vf_shape_table *table, const vf_params *p,
                         int *status);
void vf_model_free(vf_model *m);

/* Change eta_in, eta_mb, shear, kT, f3 (V* must stay that of the table). */
int vf_model_set_params(vf_model *m, const vf_params *p);
/* Set one free parameter (fast path for continuation and sweeps). */
int vf_model_set_param(vf_model *m, vf_param_id which, double value);
const vf_params *vf_model_params(const vf_model *m);
const vf_shape_table *vf_model_table(const vf_model *m);

/* Geometry of the coordinate: alpha_max and s_max = sqrt(alpha_max). */
double vf_model_alpha_max(const vf_model *m);
double vf_model_s_max(const vf_model *m);
double vf_model_alpha_of_s(const vf_model *m, double s);   /* alpha_max - s^2 */
double vf_model_s_of_alpha(const vf_model *m, double alpha);

/* Vector field in y = (s, theta): dydt = dy/dt (docs/model.md section 5, eq. for
 * d alpha_D/dt and d theta/dt transformed by ds = -d alpha / (2 s)).
 * Defined and smooth for s in [0, s_max); returns VF_EDOM for s outside
 * [-s_max, s_max) or non-finite input (dydt then untouched). */
int vf_model_rhs(const vf_model *m, const double y[2], double dydt[2]);

/* Jacobian in y, row-major: J[2*i + j] = d(dy_i/dt)/dy_j.  Same domain. */
int vf_model_jac(const vf_model *m, const double y[2], double J[4]);

/* d(dy/dt)/d(parameter) at fixed y. */
int vf_model_dparam(const vf_model *m, const double y[2], vf_param_id which,
                    double dfdp[2]);

/* Vector field in the physical coordinates (alpha_D, theta), for output and
 * cross-checks: d alpha_D/dt and d theta/dt (finite for alpha_D in
 * (0, alpha_max]; at alpha_max d alpha/dt = 0 by the P factor). */
int vf_model_rhs_alpha(const vf_model *m, double alpha, double theta,
                       double *dalpha_dt, double *dtheta_dt);

/* Keller-Skalak B at shape alpha_D (docs/model.md section 4) for the model's
 * viscosities and f3 reading. */
double vf_model_B(const vf_model *m, double alpha);

/* Noise intensities of docs/model.md section 5 at state y (reduced units):
 * the Stratonovich SDE is dy = f dt + G dW with diagonal G = (g_s, g_theta);
 * g_s is the alpha noise amplitude sqrt(2 kT A0 P / V*) mapped through
 * ds = -d alpha / (2 s) (finite at s = 0), g_theta = sqrt(kT / (4 pi)). */
int vf_model_noise(const vf_model *m, const double y[2], double g[2]);

/* ---- Notes added by the implementation (src/model.c) --------------------
 *
 * Domain.  vf_model_rhs, _jac, _dparam and _noise accept |s| < s_max; both
 * s = s_max and s = -s_max are alpha_D = 0, where B ~ 1/alpha_D diverges,
 * so both return VF_EDOM (as does any non-finite y).  s in (-s_max, 0) is the
 * upper-root continuation of the family (shape_table.h): same alpha_D,
 * smooth field, reached only by a step overshooting alpha_max (at s = 0
 * ds/dt = -(A0/V*) F_s(0) / (2 alpha_max) > 0 points back into s > 0).
 *
 * vf_model_B returns +inf at alpha = 0 and NaN only for alpha outside
 * [0, alpha_max] or non-finite (invalid input).
 *
 * vf_model_s_of_alpha returns sqrt(max(0, alpha_max - alpha)) (an alpha a
 * rounding error above alpha_max maps to the fold s = 0), NaN only for a
 * non-finite alpha.
 *
 * vf_model_noise returns |g_s| (the sign of the mapped amplitude is
 * immaterial for symmetric dW).
 *
 * vf_params_check accepts vstar in [VF_VSTAR_MIN, VF_VSTAR_MAX] (shape_table.h,
 * the range of vf_shape_table_alloc), viscosities, shear and kT in
 * [0, 1e6 / 1e8]. */

/* Coefficients of docs/model.md section 5 for the model's eta_in:
 * A0 = 45/[8 pi (32 + 23 eta_in)], A1 = 30/(32 + 23 eta_in)
 * (32 + 23 eta_in + 16 eta_mb with VF_FRICTION_QS_MB). */
void vf_model_coefficients(const vf_model *m, double *A0, double *A1);

/* ---- Model levels (docs/model_levels.md) --------------------------------
 *
 * Every level has the form of docs/model.md section 5,
 *   d alpha/dt = P [ -(A0/V*) F_L'(alpha) + shear A1 sin 2theta ],
 *   d theta/dt = (shear/2) [ -1 + B_L(alpha) cos 2theta ],
 * P = 1 - (alpha/alpha_max,L)^2, with the level's energy F_L, circle end
 * alpha_max,L and B_L; the regular coordinate is s = sqrt(alpha_max,L - alpha)
 * for each level (vf_model_alpha_max / _s_max return the level's).  The
 * fixed-shape level replaces the alpha equation by a relaxation of s to the
 * frozen shape (no shear forcing) and uses B of the frozen shape. */

vf_model_level vf_model_level_of(const vf_model *m);
/* s_max of the level of p on table t, before any model exists (the
 * table's for the ellipsoid and fixed-shape levels, sqrt(am) of the circle
 * for the qs levels); NaN for an invalid level. */
double vf_model_level_s_max(const vf_shape_table *t, const vf_params *p);
/* "ellipsoid", "qs-harmonic", "qs-cubic", "fixed-shape" (NULL if invalid). */
const char *vf_model_level_name(vf_model_level level);

/* dF_L/ds of the level at s (kappa; the ellipsoid's is the table's; 0 for
 * qs-harmonic).  For the fixed-shape level: the ellipsoid's. */
double vf_model_bending_ds(const vf_model *m, double s);

/* The level's rest shape (bending minimum) alpha_D: the table's prolate,
 * am sqrt(3)/2 for qs-cubic (chi = pi/6), alpha_fixed (or the prolate) for
 * fixed-shape; NaN for qs-harmonic (no energy minimum on the circle). */
double vf_model_alpha_rest(const vf_model *m);

/* First integral of the qs-harmonic level (docs/model_levels.md):
 *   I = (am^2 - A1 alpha cos 2theta) / sqrt(am^2 - alpha^2),
 * constant along every trajectory.  VF_EINVAL on any other level (they have
 * none), VF_EDOM for alpha outside (0, am). */
int vf_model_first_integral(const vf_model *m, double alpha, double theta,
                            double *I);

/* The viscosity `which` (VF_PAR_ETA_IN or VF_PAR_ETA_MB) at which B_L at
 * shape s equals B, the other parameters held (used to seed boundaries:
 * the fixed-point angle fixes B = 1/cos 2theta).  VF_EDOM if no finite
 * viscosity gives B (e.g. B_L does not depend on it). */
int vf_model_visc_for_B(const vf_model *m, double s, double B,
                        vf_param_id which, double *visc);

/* The scaled pair of the qs-cubic level in which its bifurcation set does
 * not depend on V* (docs/model_levels.md): Lambda = alpha_max,L / A1 and
 * S = 0.6 k C3 Delta_S / (V* Lambda shear), k = sqrt(15/2pi)/2.  Any level
 * (the formula uses the qs geometry); VF_EINVAL for shear = 0. */
int vf_model_qs_scaled(const vf_model *m, double *Lambda, double *S);

#ifdef __cplusplus
}
#endif
#endif
