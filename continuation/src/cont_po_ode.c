/* cont_po_ode.c -- Dormand-Prince 5(4) with optional variational equations
 * (cont/cont_po_shoot.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_po_shoot.h"
#include "cont/cont_status.h"
#include "cont_po_impl.h"

void cont_ode_params_default(cont_ode_params *par) {
  par->rtol = 1e-11;
  par->atol = 1e-12;
  par->h0 = 0.0;
  par->hmin = 1e-14;
  par->max_steps = 1000000;
}

struct cont_ode {
  cont_eval *E;
  cont_ode_params par;
  int n, dim;       /* dim = n (no variational) or n + n^2 */
  double *y, *yn, *ytmp, *k[7], *J;
  long nsteps;
};

cont_ode *cont_ode_alloc(cont_eval *E, const cont_ode_params *par) {
  if (!E) return NULL;
  cont_ode *o = calloc(1, sizeof *o);
  if (!o) return NULL;
  cont_ode_params_default(&o->par);
  if (par) o->par = *par;
  if (!(o->par.rtol > 0) || !(o->par.atol > 0) || !(o->par.hmin > 0) ||
      o->par.max_steps < 1 || o->par.h0 < 0) {
    free(o);
    return NULL;
  }
  o->E = E;
  o->n = cont_eval_problem(E)->n;
  size_t d = (size_t)o->n + (size_t)o->n * o->n;
  int ok = 1;
  double **bufs[] = {&o->y, &o->yn, &o->ytmp, &o->k[0], &o->k[1], &o->k[2],
                     &o->k[3], &o->k[4], &o->k[5], &o->k[6], &o->J};
  for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++)
    ok &= (*bufs[i] = calloc(d, sizeof(double))) != NULL;
  if (!ok) {
    cont_ode_free(o);
    return NULL;
  }
  return o;
}

void cont_ode_free(cont_ode *o) {
  if (!o) return;
  free(o->y), free(o->yn), free(o->ytmp), free(o->J);
  for (int i = 0; i < 7; i++) free(o->k[i]);
  free(o);
}

long cont_ode_nsteps(const cont_ode *o) { return o->nsteps; }

/* (x, Phi)' = (f(x), J(x) Phi). */
static int rhs(cont_ode *o, const double *y, const double *p, double *dy) {
  int n = o->n, st;
  if ((st = cont_eval_f(o->E, y, p, dy))) return st;
  if (o->dim == n) return CONT_SUCCESS;
  if ((st = cont_eval_jac(o->E, y, p, o->J))) return st;
  cont_po_matmul(n, o->J, y + n, dy + n);
  return CONT_SUCCESS;
}

/* Dormand-Prince tableau (Hairer-Norsett-Wanner table II.5.2). */
static const double A[7][6] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
/* error weights b5 - b4 */
static const double Ebw[7] = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920,
                              -17253.0 / 339200, 22.0 / 525, -1.0 / 40};

/* One trial step of size h from o->y (k[0] = f(y) given); yn = 5th-order
 * result, *err = scaled RMS error.  FSAL: k[6] = f(yn). */
static int dp_step(cont_ode *o, const double *p, double h, double *err) {
  int d = o->dim, st;
  for (int s = 1; s < 7; s++) {
    for (int i = 0; i < d; i++) {
      double acc = o->y[i];
      for (int q = 0; q < s; q++) acc += h * A[s][q] * o->k[q][i];
      o->ytmp[i] = acc;
    }
    if ((st = rhs(o, o->ytmp, p, o->k[s]))) return st;
  }
  memcpy(o->yn, o->ytmp, sizeof(double) * (size_t)d); /* stage 7 = y + h b5 k */
  double e2 = 0.0;
  for (int i = 0; i < d; i++) {
    double e = 0.0;
    for (int q = 0; q < 7; q++) e += Ebw[q] * o->k[q][i];
    double sc = o->par.atol + o->par.rtol * fmax(fabs(o->y[i]), fabs(o->yn[i]));
    e2 += (h * e / sc) * (h * e / sc);
  }
  *err = sqrt(e2 / d);
  return isfinite(*err) ? CONT_SUCCESS : CONT_ERECOVER;
}

static void init_state(cont_ode *o, const double *x, int var) {
  int n = o->n;
  o->dim = var ? n + n * n : n;
  memcpy(o->y, x, sizeof(double) * (size_t)n);
  if (var)
    for (int k = 0; k < n * n; k++) o->y[n + k] = (k % (n + 1)) == 0 ? 1.0 : 0.0;
}

/* Step-size controller of the file comment. */
static double next_step(double h, double err) {
  double fac = err > 0 ? 0.9 * pow(err, -0.2) : 5.0;
  return h * fmin(5.0, fmax(0.2, fac));
}

int cont_ode_flow(cont_ode *o, double *x, const double *p, double t,
                  double *Phi) {
  if (!o || !x || !p || !isfinite(t)) return CONT_EINVAL;
  init_state(o, x, Phi != NULL);
  o->nsteps = 0;
  double span = fabs(t), dir = t >= 0 ? 1.0 : -1.0, done = 0.0, err;
  if (span == 0.0) goto out;
  double h = o->par.h0 > 0 ? fmin(o->par.h0, span) : 1e-3 * span;
  int st = rhs(o, o->y, p, o->k[0]);
  if (st) return st;
  for (long it = 0; done < span; it++) {
    if (it >= o->par.max_steps) return CONT_EMAXITER;
    if (h < o->par.hmin * span) return CONT_ESTEP;
    double hs = fmin(h, span - done);
    st = dp_step(o, p, dir * hs, &err);
    if (st == CONT_ERECOVER || (st == CONT_SUCCESS && err > 1.0)) {
      h = st ? 0.25 * hs : next_step(hs, err);
      continue;
    }
    if (st) return st;
    done = (hs == span - done) ? span : done + hs;
    memcpy(o->y, o->yn, sizeof(double) * (size_t)o->dim);
    memcpy(o->k[0], o->k[6], sizeof(double) * (size_t)o->dim);
    o->nsteps++;
    h = next_step(hs, err);
  }
out:
  memcpy(x, o->y, sizeof(double) * (size_t)o->n);
  if (Phi) memcpy(Phi, o->y + o->n, sizeof(double) * (size_t)o->n * o->n);
  return CONT_SUCCESS;
}
