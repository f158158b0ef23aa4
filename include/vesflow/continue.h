/* vesflow/continue.h -- equilibrium branches of the vesicle model in one
 * parameter (shear, eta_in* or eta_mb*), from every fixed point at the
 * start value, with folds (LP), Hopf points (HB: omega, first Lyapunov
 * coefficient l1) and branch points (BP) located.
 *
 * Method.  The fixed points at `from` and at `to` are found by the
 * all-fixed-points finder (fixed_points.h); each is continued into the
 * range (from `from` towards `to`, from `to` towards `from`; first those
 * at `from`) by the engine's one-parameter
 * equilibrium continuation (cont/cont_equilibrium.h) of the model's
 * cont_problem (vesflow/problem.h) in (s, theta, parameter), with two
 * choices of the model's problem (vf_problem_params):
 *   per_shear = 1      the field in the time unit 1/shear (f / shear), so
 *                      residuals and J are O(1) from shear 1e-3 to 1e6 and
 *                      the engine's absolute Newton tolerances apply at
 *                      every shear;
 *   physical_only = 1  the branch stays on the physical shape family
 *                      s >= 0 (alpha_D <= alpha_max): the callbacks refuse
 *                      s < 0, and s = 0 is a box edge of the tracer, so a
 *                      branch that reaches alpha_max ends exactly there
 *                      (VF_CONT_STOP_PROLATE).  The analytic continuation
 *                      s < 0 is never entered, so no row and no special
 *                      point lies there.
 * The tracer ends a branch ON the edge of the parameter range (its
 * box_on_edge: the last step is corrected with the parameter held at the
 * end value), so no evaluation lies outside [from, to], and the model is
 * never evaluated at a negative viscosity.  A branch that ends at `from` or
 * `to` at a start fixed point not yet continued has been traced from both
 * of its ends: that fixed point is not continued again
 * (vf_continue_start_branch says which branch holds it).  So every branch
 * that meets either end of the range is traced exactly once, whichever of
 * from, to is the larger; a closed branch lying wholly inside the range
 * (an isola meeting neither end) is not found.
 *
 * Reported values are physical: the parameter value (not its log),
 * alpha_D, theta (radians, continuous along a branch, so mod pi), s; the
 * rows' trace, det, eigenvalues and type are those of the model's Jacobian
 * (vf_problem_classify, reduced time units); at special points omega and
 * the eigenvalues are recomputed from that Jacobian, l1 is the engine's
 * (invariant under the time unit), the fold coefficient a is rescaled to
 * reduced time units (a of the engine times the shear).
 *
 * API (set / iterate / test): vf_continue_set finds the start fixed points
 * and clears earlier results; vf_continue_iterate traces the next start
 * fixed point's branch (a failure of that branch is recorded in its stop
 * reason, not returned); vf_continue_test returns VF_SUCCESS when every
 * start fixed point is on a traced branch, VF_CONTINUE while one is left,
 * VF_EINVAL before a successful set.  vf_continue_run does all three.
 *
 * Ownership and threads.  The workspace borrows the shape table (which
 * must outlive it) and owns its problem, finder and engine workspaces; the
 * result arrays grow by doubling inside vf_continue_iterate.  One thread
 * per workspace. */
#ifndef VESFLOW_CONTINUE_H
#define VESFLOW_CONTINUE_H

#include <stddef.h>

#include "cont/cont_equilibrium.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Row labels and special-point types. */
typedef enum {
  VF_CONT_REGULAR = 0,
  VF_CONT_LP = 1, /* fold */
  VF_CONT_BP = 2, /* branch point */
  VF_CONT_HB = 3, /* Hopf point */
  VF_CONT_EP = 4  /* first or last point of a branch */
} vf_continue_label;

/* "-", "LP", "BP", "HB", "EP"; "?" otherwise.  Never NULL. */
const char *vf_continue_label_name(int label);

/* Why a branch ended. */
typedef enum {
  VF_CONT_STOP_RANGE = 1,     /* the parameter reached from or to (last point
                                 on that value) */
  VF_CONT_STOP_JOINED = 2,    /* ended at from or to on a start fixed
                                 point (branch.joined) */
  VF_CONT_STOP_PROLATE = 3,   /* reached s = 0, alpha_D = alpha_max: the end
                                 of the physical shape family */
  VF_CONT_STOP_OBLATE = 4,    /* reached s = s_hi_frac s_max (alpha_D -> 0,
                                 where B diverges) */
  VF_CONT_STOP_CLOSED = 5,    /* returned to its start: a closed branch */
  VF_CONT_STOP_MAXPOINTS = 6, /* eq.curve.max_points reached */
  VF_CONT_STOP_FAILED = 7     /* the continuation failed (status, message) */
} vf_continue_stop;

/* Short description ("end of the range", ...); "?" otherwise. */
const char *vf_continue_stop_name(int stop);

/* Every tolerance and step.  Defaults (vf_continue_params_default):
 *   eq        cont_eq_params_default, except
 *             curve.h0 = 0.01, curve.hmax = 0.02 (arclength in (s, theta,
 *             parameter or its log); a fold pair 0.02 apart in eta_in at
 *             V* 0.78 is the measured case behind it), curve.max_angle =
 *             0.2, curve.tol_res = 1e-12 (of f / shear), curve.box_on_edge
 *             = 1 (required: see the header comment), curve.max_points =
 *             20000; the step cap is the engine's default for
 *             equilibrium branches, hmax max(1, |parameter|)
 *             (curve.hmax_rel_index), except with log_scale, where it is
 *             hmax in ln of the parameter (hmax_rel_index = -1 is set);
 *   problem   vf_problem_params_default with physical_only = 1 and
 *             per_shear = 1;
 *   fp        vf_fp_params_default (the start fixed points);
 *   s_hi_frac 1 - 1e-6: the oblate end of the family is the box edge
 *             s = s_hi_frac s_max;
 *   join_tol  1e-7: a branch ending at from within this distance of a
 *             start fixed point (s absolute, theta mod pi) joins it. */
typedef struct {
  cont_eq_params eq;
  vf_problem_params problem;
  vf_fp_params fp;
  double s_hi_frac;
  double join_tol;
} vf_continue_params;

void vf_continue_params_default(vf_continue_params *p);
/* The largest step eq.curve.hmax = hmax, and the first step h0 no larger
 * (the tracer refuses h0 > hmax). */
void vf_continue_params_set_step_max(vf_continue_params *p, double hmax);
/* VF_SUCCESS or VF_EINVAL (msg names the field). */
int vf_continue_params_check(const vf_continue_params *p, char *msg, size_t msglen);

/* One row of a branch. */
typedef struct {
  double param;        /* the varied parameter's value */
  vf_fixed_point fp;   /* alpha, theta (as continued), s, residual, trace,
                          det, eigenvalues, stable, type */
  int n_unstable;      /* engine's count of eigenvalues with Re > 0 */
  int label;           /* vf_continue_label */
} vf_continue_row;

/* One special point. */
typedef struct {
  int type;            /* VF_CONT_LP, VF_CONT_BP, VF_CONT_HB */
  int status;          /* 0: located and polished; else the cont_ status of
                          the first engine stage that failed (cont_strerror)
                          and the missing coefficients are NaN */
  size_t row;          /* its row in the branch */
  double param, alpha, theta, s;
  double omega;        /* HB: |Im| of the critical pair; NAN at LP, BP */
  double coef;         /* HB: l1 (0 is a value); LP: fold coefficient a;
                          NAN at BP (no coefficient defined) */
  double ev_re[2], ev_im[2]; /* eigenvalues of J (reduced time units) */
} vf_continue_special;

/* Summary of one branch. */
typedef struct {
  size_t start;        /* index of its start fixed point */
  size_t nrows, nspecial;
  int stop;            /* vf_continue_stop */
  int joined;          /* VF_CONT_STOP_JOINED: the start fixed point it
                          ended at; else -1 */
  int status;          /* VF_CONT_STOP_FAILED: the engine's cont_ status
                          (cont_strerror); else 0 */
  char message[160];   /* failure: what the engine says; else "" */
} vf_continue_branch;

typedef struct vf_continue vf_continue;

/* Allocate for a table (borrowed) with base parameters *base (validated
 * with vf_params_check, vstar must be the table's; the value of `vary` in
 * *base is ignored), the varied parameter, the range from != to (both > 0
 * for the shear or with log_scale: the engine then works in ln of the
 * parameter; both values must be accepted by vf_params_check), and params
 * (NULL = defaults).  NULL and *status = VF_EINVAL / VF_ENOMEM on failure
 * (msg, if non-NULL, says why). */
vf_continue *vf_continue_alloc(const vf_shape_table *table, const vf_params *base,
                               vf_param_id vary, double from, double to,
                               int log_scale, const vf_continue_params *params,
                               int *status, char *msg, size_t msglen);
void vf_continue_free(vf_continue *w);

/* set / iterate / test (see the header comment).  vf_continue_set returns
 * VF_SUCCESS or the finder's status at from (a failure of the finder at to
 * is not returned: the branches from `from` are traced, and
 * vf_continue_end_status(w, 1) reports it); vf_continue_iterate VF_SUCCESS,
 * VF_ENOMEM, VF_EINVAL (not set or nothing left), or a model status when a
 * row could not be classified (then the branch is kept up to that row). */
int vf_continue_set(vf_continue *w);
int vf_continue_iterate(vf_continue *w);
int vf_continue_test(const vf_continue *w);
/* Driver: set, iterate while test says VF_CONTINUE. */
int vf_continue_run(vf_continue *w);

/* Results (valid until the next vf_continue_set).  Start fixed points:
 * 0 .. nstart_from - 1 at from (sorted by alpha_D), then those at to. */
size_t vf_continue_nstart(const vf_continue *w);
size_t vf_continue_nstart_from(const vf_continue *w);
/* The finder's status at from (end 0) or to (end 1) in the last
 * vf_continue_set; VF_EINVAL if not set.  With a failure at to, branches
 * that meet only `to` are missing. */
int vf_continue_end_status(const vf_continue *w, int end);
/* Start fixed point k (NULL if out of range). */
const vf_fixed_point *vf_continue_get_start(const vf_continue *w, size_t k);
/* The branch that holds start fixed point k (traced from it, or joined at
 * it), -1 if not traced yet. */
int vf_continue_start_branch(const vf_continue *w, size_t k);
size_t vf_continue_nbranches(const vf_continue *w);
const vf_continue_branch *vf_continue_get_branch(const vf_continue *w, size_t b);
/* The failure record of branch b (vesflow/status.h): status VF_SUCCESS
 * unless the branch stopped with VF_CONT_STOP_FAILED; then the model
 * status (vf_status_from_cont), the engine's status, stop reason,
 * residual and step at the failure, and the last good point, the
 * branch's last row (param[0] its parameter value, param[1] NaN; alpha,
 * theta, s).  NULL if b is out of range. */
const vf_failure *vf_continue_branch_failure(const vf_continue *w, size_t b);
/* Row i / special point k of branch b (NULL if out of range). */
const vf_continue_row *vf_continue_get_row(const vf_continue *w, size_t b, size_t i);
const vf_continue_special *vf_continue_get_special(const vf_continue *w, size_t b,
                                                   size_t k);
const vf_continue_params *vf_continue_get_params(const vf_continue *w);

#ifdef __cplusplus
}
#endif
#endif
