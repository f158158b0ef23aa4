/* problem.c -- the model of docs/model.md section 5 as a cont_problem
 * (see include/vesflow/problem.h). */
#include "vesflow/problem.h"

#include <math.h>
#include <stdlib.h>

#include "vesflow/status.h"

struct vf_problem {
  vf_problem_params pp;
  vf_model *model;
  double pcur[VF_PROBLEM_NP]; /* parameters currently set in model */
  double pbase[VF_PROBLEM_NP]; /* physical base values */
  int is_log[VF_PROBLEM_NP];
  cont_problem cp;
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

static double norm2(const double v[2]) { return hypot(v[0], v[1]); }

static double scale_of(const double *x) {
  double a = fmax(fabs(x[0]), fabs(x[1]));
  return a > 1.0 ? a : 1.0;
}

/* out += c * J(x + d) q, J evaluated analytically. */
static int add_jac_times(vf_problem *pr, const double *x, const double d[2],
                         const double *q, double c, double out[2]) {
  double xt[2] = {x[0] + d[0], x[1] + d[1]}, J[4];
  int st = vf_model_jac(pr->model, xt, J);
  if (st != VF_SUCCESS) return st;
  out[0] += c * (J[0] * q[0] + J[1] * q[1]);
  out[1] += c * (J[2] * q[0] + J[3] * q[1]);
  return VF_SUCCESS;
}

/* B(q1, q2) = D^2 f(x)[q1, q2] = |q2| [J(x + h u) - J(x - h u)] q1 / (2h),
 * u = q2 / |q2|: the directional derivative of the analytic Jacobian. */
static int cb_B(const double *x, const double *p, const double *q1,
                const double *q2, double *out, void *user) {
  vf_problem *pr = user;
  out[0] = out[1] = 0.0;
  int st = enter(pr, x, p);
  if (st != VF_SUCCESS) return callback_status(st);
  double n2 = norm2(q2);
  if (n2 == 0.0) return 0;
  double h = pr->pp.B_step * scale_of(x);
  double d[2] = {h * q2[0] / n2, h * q2[1] / n2};
  double md[2] = {-d[0], -d[1]};
  double c = n2 / (2.0 * h) * time_factor(pr);
  if ((st = add_jac_times(pr, x, d, q1, c, out)) != VF_SUCCESS ||
      (st = add_jac_times(pr, x, md, q1, -c, out)) != VF_SUCCESS)
    return callback_status(st);
  return 0;
}

/* C(q1, q2, q3) = D^3 f(x)[q1, q2, q3] = |q2||q3| / (4h^2) *
 *   [J(x+h(u+v)) - J(x+h(u-v)) - J(x-h(u-v)) + J(x-h(u+v))] q1,
 * u = q2/|q2|, v = q3/|q3| (the mixed second difference of J). */
static int cb_C(const double *x, const double *p, const double *q1,
                const double *q2, const double *q3, double *out, void *user) {
  vf_problem *pr = user;
  out[0] = out[1] = 0.0;
  int st = enter(pr, x, p);
  if (st != VF_SUCCESS) return callback_status(st);
  double n2 = norm2(q2), n3 = norm2(q3);
  if (n2 == 0.0 || n3 == 0.0) return 0;
  double h = pr->pp.C_step * scale_of(x);
  double u[2] = {q2[0] / n2, q2[1] / n2}, v[2] = {q3[0] / n3, q3[1] / n3};
  double c = n2 * n3 / (4.0 * h * h) * time_factor(pr);
  const double sgn[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  /* rows: (sign of u, sign of v, weight) */
  for (int k = 0; k < 4; k++) {
    double d[2] = {h * (sgn[k][0] * u[0] + sgn[k][1] * v[0]),
                   h * (sgn[k][0] * u[1] + sgn[k][1] * v[1])};
    st = add_jac_times(pr, x, d, q1, sgn[k][2] * c, out);
    if (st != VF_SUCCESS) return callback_status(st);
  }
  return 0;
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
  *st = VF_SUCCESS;
  return pr;
}

void vf_problem_free(vf_problem *pr) {
  if (!pr) return;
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
