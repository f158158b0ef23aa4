/* problem.c -- the model of docs/model.md section 5 as a cont_problem
 * (see include/vesflow/problem.h). */
#include "vesflow/problem.h"

#include <math.h>
#include <stdlib.h>

#include "cont/cont_status.h"
#include "vesflow/status.h"

struct vf_problem {
  vf_problem_params pp;
  vf_model *model;
  double pcur[VF_PROBLEM_NP]; /* parameters currently set in model */
  double pbase[VF_PROBLEM_NP]; /* physical base values */
  int is_log[VF_PROBLEM_NP];
  cont_problem cp;
  cont_eval *stencil; /* B and C from the analytic Jacobian */
};

void vf_problem_params_default(vf_problem_params *pp) {
  pp->B_step = 6.0e-6;
  pp->C_step = 1.0e-4;
  pp->classify_tol = 1.0e-12;
  pp->physical_only = 0;
  pp->per_shear = 0;
}

/* Map a vf_ status to the SUNDIALS callback convention. */
static int callback_status(int vf_status) {
  if (vf_status == VF_SUCCESS) return 0;
  if (vf_status == VF_EDOM || vf_status == VF_EINVAL) return 1;
  return -1;
}

static double physical_value(const vf_problem *pr, const double *p, int k) {
  return pr->is_log[k] ? exp(p[k]) : p[k];
}

/* The time unit of the callbacks (header, per_shear): 1 / shear or 1. */
static double time_factor(const vf_problem *pr) {
  return pr->pp.per_shear ? 1.0 / physical_value(pr, pr->pcur, VF_PAR_SHEAR) : 1.0;
}

static void scale_by(double *v, int m, double c) {
  for (int i = 0; i < m; i++) v[i] *= c;
}

/* physical_only: the analytic continuation s < 0 is outside the domain. */
static int outside_family(const vf_problem *pr, const double *x) {
  return pr->pp.physical_only && x[0] < 0.0;
}

/* Bring the private model to the engine vector p (only what changed). */
static int set_params(vf_problem *pr, const double *p) {
  for (int k = 0; k < VF_PROBLEM_NP; k++) {
    if (p[k] == pr->pcur[k]) continue;
    if (!isfinite(p[k])) return VF_EINVAL;
    int st = vf_model_set_param(pr->model, (vf_param_id)k, physical_value(pr, p, k));
    if (st != VF_SUCCESS) return st;
    pr->pcur[k] = p[k];
  }
  return VF_SUCCESS;
}

/* Parameters set and x on the family: the common entry of every callback. */
static int enter(vf_problem *pr, const double *x, const double *p) {
  if (outside_family(pr, x)) return VF_EDOM;
  return set_params(pr, p);
}

static int cb_f(const double *x, const double *p, double *f, void *user) {
  vf_problem *pr = user;
  int st = enter(pr, x, p);
  if (st == VF_SUCCESS) st = vf_model_rhs(pr->model, x, f);
  if (st == VF_SUCCESS) scale_by(f, 2, time_factor(pr));
  return callback_status(st);
}

/* Analytic Jacobian in the engine's column-major layout. */
static int jac_colmajor(vf_problem *pr, const double *x, double *J) {
  double Jr[4];
  int st = vf_model_jac(pr->model, x, Jr);
  if (st != VF_SUCCESS) return st;
  J[0] = Jr[0];
  J[1] = Jr[2];
  J[2] = Jr[1];
  J[3] = Jr[3];
  return VF_SUCCESS;
}

static int cb_jac(const double *x, const double *p, double *J, void *user) {
  vf_problem *pr = user;
  int st = enter(pr, x, p);
  if (st == VF_SUCCESS) st = jac_colmajor(pr, x, J);
  if (st == VF_SUCCESS) scale_by(J, 4, time_factor(pr));
  return callback_status(st);
}

static int cb_fp(const double *x, const double *p, int k, double *fp,
                 void *user) {
  vf_problem *pr = user;
  if (k < 0 || k >= VF_PROBLEM_NP) return -1;
  int st = enter(pr, x, p);
  if (st == VF_SUCCESS) st = vf_model_dparam(pr->model, x, (vf_param_id)k, fp);
  if (st == VF_SUCCESS && pr->is_log[k]) { /* d/d ln v = v d/dv */
    double v = exp(p[k]);
    fp[0] *= v;
    fp[1] *= v;
  }
  if (st == VF_SUCCESS && pr->pp.per_shear && k == VF_PAR_SHEAR) {
    /* d(f/g)/dp = (df/dp)/g - (f/g) (dg/dp)/g, dg/dp / g = 1 (log) or 1/g */
    double f[2], g = physical_value(pr, pr->pcur, VF_PAR_SHEAR);
    st = vf_model_rhs(pr->model, x, f);
    double dlng = pr->is_log[k] ? 1.0 : 1.0 / g;
    for (int i = 0; i < 2 && st == VF_SUCCESS; i++) fp[i] -= f[i] * dlng;
  }
  if (st == VF_SUCCESS) scale_by(fp, 2, time_factor(pr));
  return callback_status(st);
}

/* The Jacobian for the stencils of B and C: as cb_jac, but also at s < 0
 * (a stencil centred on the physical family may reach past s = 0, where
 * the field is smooth; see problem.h). */
static int cb_jac_stencil(const double *x, const double *p, double *J,
                          void *user) {
  vf_problem *pr = user;
  int st = set_params(pr, p);
  if (st == VF_SUCCESS) st = jac_colmajor(pr, x, J);
  if (st == VF_SUCCESS) scale_by(J, 4, time_factor(pr));
  return callback_status(st);
}

/* A cont_ status of the stencil workspace as a callback status. */
static int engine_status(int cont_status) {
  if (cont_status == CONT_SUCCESS) return 0;
  return cont_status == CONT_ERECOVER ? 1 : -1;
}

/* B(q1, q2) = D^2 f(x)[q1, q2] and C(q1, q2, q3) = D^3 f(x)[q1, q2, q3]:
 * the engine's differences of the analytic Jacobian (cont_problem.h,
 * BC_from_jac) at the fixed steps B_step, C_step of vf_problem_params. */
static int cb_B(const double *x, const double *p, const double *q1,
                const double *q2, double *out, void *user) {
  vf_problem *pr = user;
  if (outside_family(pr, x)) return callback_status(VF_EDOM);
  return engine_status(cont_eval_B(pr->stencil, x, p, q1, q2, out));
}

static int cb_C(const double *x, const double *p, const double *q1,
                const double *q2, const double *q3, double *out, void *user) {
  vf_problem *pr = user;
  if (outside_family(pr, x)) return callback_status(VF_EDOM);
  return engine_status(cont_eval_C(pr->stencil, x, p, q1, q2, q3, out));
}

/* The workspace of the B and C stencils: the problem's f and Jacobian,
 * no B, C callbacks (so the engine differences J), fixed steps. */
static cont_eval *stencil_alloc(vf_problem *pr) {
  cont_problem sp = {.n = 2, .np = VF_PROBLEM_NP, .f = cb_f,
                     .jac = cb_jac_stencil, .user = pr};
  cont_fd_params fd;
  cont_fd_params_default(&fd);
  fd.B_step = pr->pp.B_step;
  fd.C_step = pr->pp.C_step;
  fd.BC_from_jac = 1;
  fd.step_control = 0;
  return cont_eval_alloc(&sp, &fd);
}

vf_problem *vf_problem_alloc(const vf_shape_table *table, const vf_params *p,
                             const vf_problem_params *pp, int *status) {
  int st_local;
  int *st = status ? status : &st_local;
  if (!table || !p) {
    *st = VF_EINVAL;
    return NULL;
  }
  vf_problem_params par;
  if (pp) par = *pp; else vf_problem_params_default(&par);
  if (!(par.B_step > 0.0 && par.B_step < 1.0 && par.C_step > 0.0 &&
        par.C_step < 1.0 && par.classify_tol >= 0.0 &&
        (par.physical_only == 0 || par.physical_only == 1) &&
        (par.per_shear == 0 || par.per_shear == 1))) {
    *st = VF_EINVAL;
    return NULL;
  }
  vf_problem *pr = calloc(1, sizeof *pr);
  if (!pr) {
    *st = VF_ENOMEM;
    return NULL;
  }
  pr->pp = par;
  pr->model = vf_model_alloc(table, p, st);
  if (!pr->model) {
    free(pr);
    return NULL;
  }
  pr->pbase[VF_PAR_SHEAR] = pr->pcur[VF_PAR_SHEAR] = p->shear;
  pr->pbase[VF_PAR_ETA_IN] = pr->pcur[VF_PAR_ETA_IN] = p->eta_in;
  pr->pbase[VF_PAR_ETA_MB] = pr->pcur[VF_PAR_ETA_MB] = p->eta_mb;
  pr->cp.n = 2;
  pr->cp.np = VF_PROBLEM_NP;
  pr->cp.f = cb_f;
  pr->cp.jac = cb_jac;
  pr->cp.fp = cb_fp;
  pr->cp.jac_sparse = NULL;
  pr->cp.nnz = 0;
  pr->cp.B = cb_B;
  pr->cp.C = cb_C;
  pr->cp.user = pr;
  pr->stencil = stencil_alloc(pr);
  if (!pr->stencil) {
    vf_problem_free(pr);
    *st = VF_ENOMEM;
    return NULL;
  }
  *st = VF_SUCCESS;
  return pr;
}

void vf_problem_free(vf_problem *pr) {
  if (!pr) return;
  cont_eval_free(pr->stencil);
  vf_model_free(pr->model);
  free(pr);
}

const cont_problem *vf_problem_cont(const vf_problem *pr) { return &pr->cp; }

int vf_problem_set_log(vf_problem *pr, vf_param_id which, int on) {
  if (!pr || which < 0 || which >= VF_PROBLEM_NP) return VF_EINVAL;
  if (on && !(pr->pbase[which] > 0.0)) return VF_EINVAL;
  if ((on != 0) == (pr->is_log[which] != 0)) return VF_SUCCESS;
  /* the model keeps its value; only the engine coordinate changes */
  double value = physical_value(pr, pr->pcur, which);
  pr->is_log[which] = on != 0;
  pr->pcur[which] = on ? log(value) : value;
  return VF_SUCCESS;
}

int vf_problem_is_log(const vf_problem *pr, vf_param_id which) {
  return pr && which >= 0 && which < VF_PROBLEM_NP && pr->is_log[which];
}

double vf_problem_param_coord(const vf_problem *pr, double value, vf_param_id which) {
  if (!pr->is_log[which]) return value;
  return value > 0.0 ? log(value) : -INFINITY;
}

double vf_problem_param_value(const vf_problem *pr, const double *p, vf_param_id which) {
  return physical_value(pr, p, which);
}

void vf_problem_param_vector(const vf_problem *pr, double p[VF_PROBLEM_NP]) {
  for (int k = 0; k < VF_PROBLEM_NP; k++)
    p[k] = vf_problem_param_coord(pr, pr->pbase[k], (vf_param_id)k);
}

int vf_problem_model_at(vf_problem *pr, const double p[VF_PROBLEM_NP],
                        const vf_model **m) {
  double saved[VF_PROBLEM_NP];
  for (int k = 0; k < VF_PROBLEM_NP; k++) saved[k] = pr->pcur[k];
  int st = set_params(pr, p);
  if (st != VF_SUCCESS) {
    set_params(pr, saved);
    return st;
  }
  if (m) *m = pr->model;
  return VF_SUCCESS;
}

void vf_problem_physical(const vf_problem *pr, const double x[2],
                         double *alpha, double *theta) {
  if (alpha) *alpha = vf_model_alpha_of_s(pr->model, x[0]);
  if (theta) *theta = x[1];
}

int vf_problem_classify(vf_problem *pr, const double x[2], const double *p,
                        vf_fixed_point *out) {
  if (!pr || !x || !p || !out) return VF_EINVAL;
  const vf_model *m;
  int st = vf_problem_model_at(pr, p, &m);
  if (st != VF_SUCCESS) return st;
  double f[2], J[4];
  if ((st = vf_model_rhs(m, x, f)) != VF_SUCCESS) return st;
  if ((st = vf_model_jac(m, x, J)) != VF_SUCCESS) return st;
  out->s = x[0];
  out->alpha = vf_model_alpha_of_s(m, x[0]);
  out->theta = x[1];
  out->residual = fmax(fabs(f[0]), fabs(f[1]));
  out->B = vf_model_B(m, out->alpha);
  vf_fp_classify(J, pr->pp.classify_tol, out);
  return VF_SUCCESS;
}
