/* boundary_problem.c -- the model as the engine problem the boundary curves
 * are traced on (vesflow/boundary.h "Defining systems"): the adapter of
 * vesflow/problem.h (ln shear as the engine's shear parameter) with
 *   (a) the vector field divided by the shear, f/g: the curves (f = 0 and
 *       J singular / tr J = 0) are unchanged, but residuals, J, B, C are
 *       O(1) up to shear 1e6, so the engine's absolute Newton tolerances
 *       mean the same thing along the whole curve; kappa, omega scale by
 *       1/g^2, 1/g, l1 = Re c1 / omega is unchanged (time rescaling);
 *   (b) an odd extension through the model's domain edge visc = 0 of the
 *       plane's viscosity q:  F(q) = 2 F(0) - F(-q) for q < 0, for
 *       F = f, J, B, C (all linear in f).  The engine's central differences
 *       in q (parameter derivatives of J) then exist at q = 0, and a curve
 *       leaving the box at visc_lo = 0 is stopped one step outside and its
 *       edge point located AT q = 0, where F is the model's own.  The
 *       extension is C^1 in q at 0, so the engine's Newton converges; no
 *       point with q < 0 is ever stored (the box stops the run there). */
#include <math.h>
#include <string.h>

#include "boundary_internal.h"

/* The wrapped problem's user data is the workspace. */

/* Engine parameter vector of the inner problem with q replaced. */
static void with_q(const vf_bd_workspace *w, const double *p, double q,
                   double *pq) {
  memcpy(pq, p, sizeof(double) * VF_PROBLEM_NP);
  pq[w->vid] = q;
}

/* One inner evaluation of kind `op` (0 f, 1 J, 2 B, 3 C, 4 df/dp_k) at
 * engine parameters p; size of the output: n or n^2. */
enum { OP_F = 0, OP_J = 1, OP_B = 2, OP_C = 3, OP_FP = 4 };

typedef struct {
  int op, k;
  const double *q1, *q2, *q3;
} bd_op;

static int inner_eval(const vf_bd_workspace *w, const bd_op *o,
                      const double *x, const double *p, double *out) {
  const cont_problem *P = vf_problem_cont(w->prob);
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

/* The operation on the odd extension in q (header comment (b)), size m. */
static int extended_eval(const vf_bd_workspace *w, const bd_op *o,
                         const double *x, const double *p, double *out,
                         int m) {
  double q = p[w->vid];
  if (q >= 0) return inner_eval(w, o, x, p, out);
  double pq[VF_PROBLEM_NP], a[4], b[4];
  with_q(w, p, -q, pq);
  int st = inner_eval(w, o, x, pq, b);
  if (st) return st;
  if (o->op == OP_FP && o->k == (int)w->vid) { /* d/dq [-F(-q)] = F'(-q) */
    memcpy(out, b, sizeof(double) * (size_t)m);
    return 0;
  }
  with_q(w, p, 0.0, pq);
  if ((st = inner_eval(w, o, x, pq, a))) return st;
  for (int i = 0; i < m; i++) out[i] = 2.0 * a[i] - b[i];
  return 0;
}

/* Divide by the shear g = exp(p[shear]) (header comment (a)). */
static void scale(double *out, int m, const double *p) {
  double g = exp(p[VF_PAR_SHEAR]);
  for (int i = 0; i < m; i++) out[i] /= g;
}

static int w_f(const double *x, const double *p, double *f, void *user) {
  bd_op o = {OP_F, 0, NULL, NULL, NULL};
  int st = extended_eval(user, &o, x, p, f, 2);
  if (!st) scale(f, 2, p);
  return st;
}

static int w_jac(const double *x, const double *p, double *J, void *user) {
  bd_op o = {OP_J, 0, NULL, NULL, NULL};
  int st = extended_eval(user, &o, x, p, J, 4);
  if (!st) scale(J, 4, p);
  return st;
}

static int w_B(const double *x, const double *p, const double *q1,
               const double *q2, double *out, void *user) {
  bd_op o = {OP_B, 0, q1, q2, NULL};
  int st = extended_eval(user, &o, x, p, out, 2);
  if (!st) scale(out, 2, p);
  return st;
}

static int w_C(const double *x, const double *p, const double *q1,
               const double *q2, const double *q3, double *out, void *user) {
  bd_op o = {OP_C, 0, q1, q2, q3};
  int st = extended_eval(user, &o, x, p, out, 2);
  if (!st) scale(out, 2, p);
  return st;
}

/* d(f/g)/dp_k; for k = shear (u = ln g): (df/du)/g - f/g. */
static int w_fp(const double *x, const double *p, int k, double *fp,
                void *user) {
  bd_op o = {OP_FP, k, NULL, NULL, NULL};
  int st = extended_eval(user, &o, x, p, fp, 2);
  if (st) return st;
  if (k == VF_PAR_SHEAR) {
    double f[2];
    bd_op of = {OP_F, 0, NULL, NULL, NULL};
    if ((st = extended_eval(user, &of, x, p, f, 2))) return st;
    for (int i = 0; i < 2; i++) fp[i] -= f[i];
  }
  scale(fp, 2, p);
  return 0;
}

void vf_bdi_wrap_problem(vf_bd_workspace *w, cont_problem *P) {
  *P = *vf_problem_cont(w->prob);
  P->f = w_f;
  P->jac = w_jac;
  P->fp = w_fp;
  P->B = w_B;
  P->C = w_C;
  P->user = w;
}
