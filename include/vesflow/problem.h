/* vesflow/problem.h -- the vesicle model as a cont_ engine problem.
 *
 * The adapter exposes the vector field of docs/model.md section 5 as a
 * cont_problem (continuation/include/cont/cont_problem.h):
 *   state      x = (s, theta), n = 2, s = sqrt(alpha_max - alpha_D) (the
 *              regular coordinate of model.h; smooth through alpha_max, so a
 *              branch running to high shear, s -> 0, is fine);
 *   parameters p[VF_PAR_SHEAR], p[VF_PAR_ETA_IN], p[VF_PAR_ETA_MB]
 *              (np = VF_PROBLEM_NP = 3, index = vf_param_id), reduced units;
 *   fixed      V* (that of the shape table), the f3 reading, kT (unused).
 * Callbacks: f = vf_model_rhs, Jacobian = vf_model_jac (transposed to the
 * engine's column-major layout), df/dp_k = vf_model_dparam, and the second
 * and third directional derivatives B, C by the engine's differences of the
 * ANALYTIC Jacobian (cont_eval_B / cont_eval_C with BC_from_jac, fixed
 * steps B_step, C_step below: B central, error O(h^2); C the mixed
 * difference at h and 2h with Richardson; one derivative order less lost to
 * roundoff than differences of f: ~1e-10 for B, ~1e-8 for C).
 * Callback status: 0 ok; +1 (recoverable: the engine shrinks its step) when
 * x leaves the model's domain (s outside [-s_max, s_max), or s < 0 with
 * physical_only) or a parameter is out of range (e.g. a negative
 * viscosity); -1 for anything else.
 *
 * The physical family is s >= 0 (alpha_D <= alpha_max, docs/model.md section 2);
 * s < 0 is the analytic continuation of the field through the fold of the
 * shape family (alpha_D(-s) = alpha_D(s), but the field is not even in s),
 * where fixed points are not fixed points of the vesicle.  With
 * physical_only = 1 the callbacks refuse it (+1), so a tracer halves its
 * step instead of crossing to s < 0; the stencils of B and C may still
 * reach s < 0 by their step (the field is smooth through s = 0).
 *
 * Every output reports alpha_D and theta: vf_problem_physical() converts.
 * theta is an angle mod pi; the engine sees it as a real number, so a
 * branch is continuous in theta (it may leave (-pi/2, pi/2]).
 *
 * Continuing from a fixed point of vf_fp_find (already exact to ~1e-16):
 * start with cont_eq_set_along(b, x0, p0, d, 0) and d = (0, 0, +-1) (the
 * parameter axis; the tracer corrects at fixed parameter and orients its
 * tangent along d).  An exact root is accepted as such: the engine's damped
 * Newton takes a full step already below its step tolerance without the
 * Armijo decrease test, which rounding could not meet there
 * (continuation/src/cont_newton.c).
 *
 * Ownership and threads.  The adapter borrows the table (which must outlive
 * it) and owns a private vf_model whose parameters the callbacks set, so one
 * vf_problem serves one thread at a time; use one per thread. */
#ifndef VESFLOW_PROBLEM_H
#define VESFLOW_PROBLEM_H

#include "cont/cont_problem.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VF_PROBLEM_NP 3 /* shear, eta_in, eta_mb (vf_param_id order) */

/* Finite-difference steps of the B and C callbacks (relative to
 * max(1, |x|_inf); directions are normalised first), the tolerance of
 * vf_problem_classify, and two choices of the engine view.  Defaults
 * (vf_problem_params_default): B_step 6e-6 ~ eps^(1/3), C_step 1e-4 ~
 * eps^(1/4), classify_tol 1e-12 (as vf_fp_params.hyperbolic_tol),
 * physical_only 0, per_shear 0.
 *   physical_only  1: s < 0 is refused by every callback (+1, see above).
 *   per_shear      1: the callbacks return the field in the time unit
 *                  1/shear, f / shear, and its derivatives (f_x, B, C
 *                  divided by the shear; f_p chain-ruled through the shear,
 *                  also when it is logarithmic).  The equilibria, folds and
 *                  Hopf points are unchanged, residuals and J are O(1) from
 *                  shear 1e-3 to 1e6, so absolute Newton tolerances mean
 *                  the same along a branch; eigenvalues, omega and the fold
 *                  coefficient a of the engine scale by 1/shear, l1 is
 *                  unchanged (a time rescaling).  vf_problem_classify always
 *                  reports the unscaled Jacobian. */
typedef struct {
  double B_step;
  double C_step;
  double classify_tol;
  int physical_only;
  int per_shear;
} vf_problem_params;

void vf_problem_params_default(vf_problem_params *pp);

typedef struct vf_problem vf_problem;

/* Allocate on a shared table with base parameters *p (validated with
 * vf_params_check; p->vstar must be the table's).  pp may be NULL
 * (defaults).  NULL and *status = VF_EINVAL / VF_ENOMEM on failure. */
vf_problem *vf_problem_alloc(const vf_shape_table *table, const vf_params *p,
                             const vf_problem_params *pp, int *status);
void vf_problem_free(vf_problem *pr);

/* The engine view (n = 2, np = 3, f, jac, fp, B, C set; user = pr).
 * Owned by pr. */
const cont_problem *vf_problem_cont(const vf_problem *pr);

/* Logarithmic parameter: with on = 1 the engine's p[which] is ln(value)
 * (value > 0) in every callback, so a continuation takes steps uniform in
 * decades (shear from 0.1 to 100); df/dp is chain-ruled (x value).  Default
 * off for all three.  VF_EINVAL if the base value is not > 0. */
int vf_problem_set_log(vf_problem *pr, vf_param_id which, int on);
int vf_problem_is_log(const vf_problem *pr, vf_param_id which);

/* The base parameters as the engine's vector: p[k] for k = vf_param_id
 * (ln of the value for a logarithmic parameter). */
void vf_problem_param_vector(const vf_problem *pr, double p[VF_PROBLEM_NP]);

/* Physical value of parameter which from an engine vector p (undoes the
 * log), and the engine coordinate of a physical value (ln if log; -inf
 * for value <= 0 under log). */
double vf_problem_param_value(const vf_problem *pr, const double *p,
                              vf_param_id which);
double vf_problem_param_coord(const vf_problem *pr, double value,
                              vf_param_id which);

/* The adapter's model, its parameters set to the ENGINE vector p (all
 * three; ln of the value for a logarithmic parameter);
 * for fixed-point searches and classification at a continuation point.
 * VF_EINVAL if p is out of range (the model is then unchanged). */
int vf_problem_model_at(vf_problem *pr, const double p[VF_PROBLEM_NP],
                        const vf_model **m);

/* Describe the state x at the engine parameters p as a vf_fixed_point
 * (alpha_D, theta as given, s, residual max|f|, trace, det, eigenvalues,
 * stability, type from the analytic Jacobian; vf_fp_classify with
 * tol_rel = classify_tol): for the rows of a continuation.  VF_EINVAL for p out of
 * range, VF_EDOM for x outside the domain. */
int vf_problem_classify(vf_problem *pr, const double x[2], const double *p,
                        vf_fixed_point *out);

/* x = (s, theta) -> (alpha_D, theta). */
void vf_problem_physical(const vf_problem *pr, const double x[2],
                         double *alpha, double *theta);

#ifdef __cplusplus
}
#endif
#endif
