/* boundary_problem.c -- the model as the engine problem the boundary curves
 * are traced on (vesflow/boundary.h "Curves"; layer 1, boundary_internal.h): the adapter of
 * vesflow/problem.h (ln shear as the engine's shear parameter) with
 *   (a) the vector field divided by the shear, f/g: the curves (f = 0 and
 *       J singular / tr J = 0) are unchanged, but residuals, J, B, C are
 *       O(1) up to shear 1e6, so the engine's absolute Newton tolerances
 *       mean the same thing along the whole curve; kappa, omega scale by
 *       1/g^2, 1/g, l1 = Re c1 / omega is unchanged (time rescaling);
 *   (b) the model's domain visc >= 0 declared as the engine parameter
 *       domain (cont_problem p_lo): the engine's parameter derivatives of J
 *       become one-sided near visc = 0, so the model is never evaluated at a
 *       negative viscosity; a curve reaching visc_lo = 0 ends on that edge
 *       (the curves use the tracer's box_on_edge). */
#include <math.h>
#include <string.h>

#include "boundary_internal.h"

/* The wrapped problem's user data is the inner problem (vesflow/problem.h). */

/* One evaluation of kind `op` (0 f, 1 J, 2 B, 3 C, 4 df/dp_k) of the
 * model's problem at engine parameters p. */
enum { OP_F = 0, OP_J = 1, OP_B = 2, OP_C = 3, OP_FP = 4 };

typedef struct {
  int op, k;
  const double *q1, *q2, *q3;
} bd_op;

static int inner_eval(const vf_problem *prob, const bd_op *o,
                      const double *x, const double *p, double *out) {
  const cont_problem *P = vf_problem_cont(prob);
  switch (o->op) {
  case OP_F:
    return P->f(x, p, out, P->user);
  case OP_J:
    return P->jac(x, p, out, P->user);
  case OP_B:
    return P->B(x, p, o->q1, o->q2, out, P->user);
  case OP_C:
    return P->C(x, p, o->q1, o->q2, o->q3, out, P->user);
  default:
    return P->fp(x, p, o->k, out, P->user);
  }
}

/* Divide by the shear g = exp(p[shear]) (header comment (a)). */
static void scale(double *out, int m, const double *p) {
  double g = exp(p[VF_PAR_SHEAR]);
  for (int i = 0; i < m; i++) out[i] /= g;
}

static int w_f(const double *x, const double *p, double *f, void *user) {
  bd_op o = {OP_F, 0, NULL, NULL, NULL};
  int st = inner_eval(user, &o, x, p, f);
  if (!st) scale(f, 2, p);
  return st;
}

static int w_jac(const double *x, const double *p, double *J, void *user) {
  bd_op o = {OP_J, 0, NULL, NULL, NULL};
  int st = inner_eval(user, &o, x, p, J);
  if (!st) scale(J, 4, p);
  return st;
}

static int w_B(const double *x, const double *p, const double *q1,
               const double *q2, double *out, void *user) {
  bd_op o = {OP_B, 0, q1, q2, NULL};
  int st = inner_eval(user, &o, x, p, out);
  if (!st) scale(out, 2, p);
  return st;
}

static int w_C(const double *x, const double *p, const double *q1,
               const double *q2, const double *q3, double *out, void *user) {
  bd_op o = {OP_C, 0, q1, q2, q3};
  int st = inner_eval(user, &o, x, p, out);
  if (!st) scale(out, 2, p);
  return st;
}

/* d(f/g)/dp_k; for k = shear (u = ln g): (df/du)/g - f/g. */
static int w_fp(const double *x, const double *p, int k, double *fp,
                void *user) {
  bd_op o = {OP_FP, k, NULL, NULL, NULL};
  int st = inner_eval(user, &o, x, p, fp);
  if (st) return st;
  if (k == VF_PAR_SHEAR) {
    double f[2];
    bd_op of = {OP_F, 0, NULL, NULL, NULL};
    if ((st = inner_eval(user, &of, x, p, f))) return st;
    for (int i = 0; i < 2; i++) fp[i] -= f[i];
  }
  scale(fp, 2, p);
  return 0;
}

void bd_problem_wrap(vf_problem *prob, vf_param_id vid,
                     double p_lo[VF_PROBLEM_NP], cont_problem *P) {
  *P = *vf_problem_cont(prob);
  P->f = w_f;
  P->jac = w_jac;
  P->fp = w_fp;
  P->B = w_B;
  P->C = w_C;
  P->user = prob;
  /* (b): the viscosity is >= 0 (docs/model.md), the other parameters unbounded */
  for (int k = 0; k < VF_PROBLEM_NP; k++) p_lo[k] = -INFINITY;
  p_lo[vid] = 0.0;
  P->p_lo = p_lo;
  P->p_hi = NULL;
}
