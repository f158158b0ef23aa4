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
} vf_params;

/* Identifiers of the free parameters (continuation, parameter derivatives). */
typedef enum {
  VF_PAR_SHEAR = 0,
  VF_PAR_ETA_IN = 1,
  VF_PAR_ETA_MB = 2
} vf_param_id;

/* V* = 0.78, eta_in* = 1, eta_mb* = 0, gamma_dot* = 1, kT = 0, deviatoric. */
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
 * A0 = 45/[8 pi (32 + 23 eta_in)], A1 = 30/(32 + 23 eta_in). */
void vf_model_coefficients(const vf_model *m, double *A0, double *A1);

#ifdef __cplusplus
}
#endif
#endif
