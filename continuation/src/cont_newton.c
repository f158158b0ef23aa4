/* cont_newton.c -- damped Newton for f(x, p) = 0 (see cont/cont_newton.h). */
#include "cont/cont_newton.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_refuse.h"

struct cont_newton {
  cont_eval *E;
  cont_newton_params par;
  int n, np, iters, set;
  double *x, *p, *f, *dx, *xt, *ft, *J;
  double *rscale; /* n: term sizes of f from the latest J (cont_dense.h) */
  int *ipiv;
  double fnorm, dxnorm;
  int last_status; /* status of the last cont_newton_iterate */
  cont_csc *A;
  cont_splu *lu;
};

void cont_newton_params_default(cont_newton_params *par) {
  par->tol_res = 1e-10;
  par->tol_step = 1e-10;
  par->maxit = 50;
  par->min_damp = 1e-4;
  par->armijo = 1e-4;
  par->sparse_band_max = 32;
}

void cont_newton_free(cont_newton *s) {
  if (!s) return;
  free(s->x);
  free(s->ipiv);
  if (s->A) cont_csc_free(s->A);
  if (s->lu) cont_splu_free(s->lu);
  free(s);
}

/* NULL if par is acceptable, else a static text naming the field. */
static const char *newton_params_why(const cont_newton_params *p) {
  if (!(p->tol_res > 0 && p->tol_step > 0))
    return "tol_res and tol_step must be > 0";
  if (!(p->maxit >= 1)) return "maxit must be >= 1";
  if (!(p->min_damp > 0 && p->min_damp <= 1))
    return "min_damp must be in (0, 1]";
  if (!(p->armijo >= 0 && p->armijo < 0.5))
    return "armijo must be in [0, 0.5)";
  if (!(p->sparse_band_max >= 0)) return "sparse_band_max must be >= 0";
  return NULL;
}

cont_newton *cont_newton_alloc(cont_eval *E, const cont_newton_params *par) {
  return cont_newton_alloc_status(E, par, NULL, NULL);
}

cont_newton *cont_newton_alloc_status(cont_eval *E,
                                      const cont_newton_params *par,
                                      int *status, const char **why) {
  cont_newton_params pd;
  if (par) pd = *par; else cont_newton_params_default(&pd);
  const char *bad = E ? newton_params_why(&pd) : "evaluation workspace: NULL";
  if (bad) {
    cont_report_status(status, why, CONT_EINVAL, bad);
    return NULL;
  }
  cont_report_status(status, why, CONT_ENOMEM, "out of memory");
  const cont_problem *P = cont_eval_problem(E);
  cont_newton *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->E = E;
  s->par = pd;
  size_t n = (size_t)P->n;
  s->n = P->n;
  s->np = P->np;
  int sparse = P->jac_sparse != NULL;
  double *b = calloc(6 * n + (size_t)P->np + (sparse ? 0 : n * n), sizeof(double));
  s->ipiv = calloc(n, sizeof(int));
  if (!b || !s->ipiv) {
    free(b);
    cont_newton_free(s);
    return NULL;
  }
  s->x = b;
  s->f = b + n;
  s->dx = b + 2 * n;
  s->xt = b + 3 * n;
  s->ft = b + 4 * n;
  s->p = b + 5 * n;
  if (sparse) {
    s->A = cont_csc_alloc(P->n, P->nnz);
    cont_splu_params lp;
    cont_splu_params_default(&lp);
    lp.band_max = s->par.sparse_band_max;
    s->lu = cont_splu_alloc_params(&lp);
    if (!s->A || !s->lu) {
      cont_newton_free(s);
      return NULL;
    }
  } else {
    s->J = b + 5 * n + P->np;
  }
  s->rscale = b + 5 * n + P->np + (sparse ? 0 : n * n);
  cont_report_status(status, why, CONT_SUCCESS, "");
  return s;
}

int cont_newton_set(cont_newton *s, const double *x0, const double *p) {
  if (!s || !x0 || !p) return CONT_EINVAL;
  for (int i = 0; i < s->n; i++)
    if (!isfinite(x0[i])) return CONT_EINVAL;
  for (int k = 0; k < s->np; k++)
    if (!isfinite(p[k])) return CONT_EINVAL;
  memcpy(s->x, x0, sizeof(double) * s->n);
  memcpy(s->p, p, sizeof(double) * s->np);
  s->iters = 0;
  s->dxnorm = INFINITY;
  s->set = 0;
  s->last_status = CONT_SUCCESS;
  memset(s->rscale, 0, sizeof(double) * s->n); /* absolute until J is known */
  int st = cont_eval_f(s->E, s->x, s->p, s->f);
  if (st) return st;
  s->fnorm = cont_norm_inf(s->n, s->f);
  s->set = 1;
  return CONT_SUCCESS;
}

/* dx = -J^{-1} f */
static int newton_direction(cont_newton *s) {
  int n = s->n, st;
  for (int i = 0; i < n; i++) s->ft[i] = -s->f[i];
  if (s->A) {
    if ((st = cont_eval_jac_sparse(s->E, s->x, s->p, s->A))) return st;
    cont_csc_row_scale(s->A, NULL, s->x, s->rscale);
    if ((st = cont_splu_factor(s->lu, s->A))) return st;
    return cont_splu_solve(s->lu, 0, s->ft, s->dx);
  }
  if ((st = cont_eval_jac(s->E, s->x, s->p, s->J))) return st;
  cont_dense_row_scale(n, n, s->J, s->x, s->rscale);
  if ((st = cont_dense_lu(n, s->J, s->ipiv))) return st;
  memcpy(s->dx, s->ft, sizeof(double) * n);
  return cont_dense_lu_solve(n, s->J, s->ipiv, 0, 1, s->dx);
}

static int newton_step(cont_newton *s);

int cont_newton_iterate(cont_newton *s) {
  if (!s || !s->set) return CONT_EINVAL;
  s->last_status = newton_step(s);
  return s->last_status;
}

static int newton_step(cont_newton *s) {
  int n = s->n, st;
  if ((st = newton_direction(s))) return st;
  double f2 = cont_dot(n, s->f, s->f);
  /* A full step already below the step tolerance means x is a root to
   * rounding: the residual cannot decrease further, so the Armijo test
   * would fail spuriously (e.g. when started at an exact equilibrium). */
  int at_root = cont_norm_inf(n, s->dx) <=
                s->par.tol_step * (1 + cont_norm_inf(n, s->x));
  for (double lam = 1.0; lam >= s->par.min_damp; lam *= 0.5) {
    for (int i = 0; i < n; i++) s->xt[i] = s->x[i] + lam * s->dx[i];
    st = cont_eval_f(s->E, s->xt, s->p, s->ft);
    if (st == CONT_ECALLBACK) return st;
    if (st) continue; /* recoverable or non-finite: shorter step */
    /* Armijo condition on phi = |f|^2 / 2 along the Newton direction */
    /* (or the trial residual already meets the tolerance: near the root
     * rounding can defeat the decrease test) */
    if (cont_dot(n, s->ft, s->ft) <= (1 - 2 * s->par.armijo * lam) * f2 ||
        f2 == 0.0 || cont_res_scaled(n, s->ft, s->rscale) <= s->par.tol_res ||
        at_root) {
      memcpy(s->x, s->xt, sizeof(double) * n);
      memcpy(s->f, s->ft, sizeof(double) * n);
      s->fnorm = cont_norm_inf(n, s->f);
      s->dxnorm = lam * cont_norm_inf(n, s->dx);
      s->iters++;
      return CONT_SUCCESS;
    }
  }
  return CONT_EMAXITER;
}

int cont_newton_test(const cont_newton *s) {
  if (!s || !s->set) return CONT_EINVAL;
  int converged = cont_res_scaled(s->n, s->f, s->rscale) <= s->par.tol_res &&
                  s->dxnorm <= s->par.tol_step * (1 + cont_norm_inf(s->n, s->x));
  return converged ? CONT_SUCCESS : CONT_CONTINUE;
}

const double *cont_newton_x(const cont_newton *s) { return s ? s->x : NULL; }
double cont_newton_residual(const cont_newton *s) {
  return s ? s->fnorm : NAN;
}
int cont_newton_iters(const cont_newton *s) { return s ? s->iters : 0; }

int cont_newton_stop_reason(const cont_newton *s) {
  if (!s) return CONT_NEWTON_FAILED;
  if (!s->set) return CONT_NEWTON_RUNNING;
  switch (s->last_status) {
  case CONT_SUCCESS: break;
  case CONT_EMAXITER: return CONT_NEWTON_NODECREASE;
  case CONT_ESING: return CONT_NEWTON_SINGULAR;
  default: return CONT_NEWTON_FAILED;
  }
  if (cont_newton_test(s) == CONT_SUCCESS) return CONT_NEWTON_CONVERGED;
  return s->iters >= s->par.maxit ? CONT_NEWTON_MAXITER : CONT_NEWTON_RUNNING;
}

const char *cont_newton_stop_name(int reason) {
  switch (reason) {
  case CONT_NEWTON_RUNNING: return "still running (not stopped)";
  case CONT_NEWTON_CONVERGED: return "converged";
  case CONT_NEWTON_MAXITER: return "iteration limit (maxit) reached";
  case CONT_NEWTON_NODECREASE: return "no decrease of |f| down to min_damp";
  case CONT_NEWTON_SINGULAR: return "singular Jacobian";
  case CONT_NEWTON_FAILED: return "FAILED (evaluation of f or J)";
  default: return "unknown";
  }
}

int cont_newton_solve(cont_eval *E, double *x, const double *p,
                      const cont_newton_params *par, int *iters) {
  cont_newton *s = cont_newton_alloc(E, par);
  if (!s) return E ? CONT_EINVAL : CONT_EINVAL;
  int st = cont_newton_set(s, x, p);
  while (st == CONT_SUCCESS && cont_newton_test(s) == CONT_CONTINUE) {
    if (s->iters >= s->par.maxit) {
      st = CONT_EMAXITER;
      break;
    }
    st = cont_newton_iterate(s);
  }
  if (st == CONT_SUCCESS) memcpy(x, s->x, sizeof(double) * s->n);
  if (iters) *iters = s->iters;
  cont_newton_free(s);
  return st;
}
