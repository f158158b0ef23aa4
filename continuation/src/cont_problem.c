/* cont_problem.c -- evaluation of f, J, f_p, B, C with finite-difference
 * fallbacks (formulas documented in cont/cont_problem.h). */
#include "cont/cont_problem.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_refuse.h"
#include "cont_problem_impl.h"

struct cont_eval {
  cont_problem P;
  cont_fd_params fd;
  double *xt, *f1, *f2, *acc; /* n: shifted point, two values, accumulator */
  double *u, *v, *w;          /* n: normalised directions */
  double *t1, *t2;            /* n: complex-combination scratch */
  double *pt;                 /* np: shifted parameters */
  cont_csc *Jsp;              /* sparse Jacobian scratch (owned) */
  double *Jd;                 /* dense Jacobian scratch (n*n, with jac) */
  double *jv;                 /* n: J v */
  double *Bcols;              /* 2 n*n + 2 n (with jac): the stencils of
                                 cont_eval_B_unit_columns and their |J e_z| */
  double *d1, *d2, *d3;       /* n: stencil values at h, h/2; best value */
  double fmag;                /* largest |f| (or |J v|) of the last stencil */
  /* Accepted Jacobian steps (cont_fd_params step_control): per column j
   * the ratio of the accepted step to the default step and the length
   * over which the balance holds; the point where they were balanced and
   * the Jacobians taken since. */
  double *jac_ratio, *jac_len; /* n */
  double *jac_err, *jac_h;     /* n: error estimate and step accepted */
  double *jac_xref;            /* n */
  double *jac_pref;            /* 2 np: p of the balance, reach per p_k */
  int jac_age;                 /* -1: nothing accepted yet */
  long n_f, n_jac, n_f_fd, n_balance; /* counters (cont_eval_get_*) */
};

void cont_fd_params_default(cont_fd_params *fd) {
  fd->jac_step = 6.0e-6;
  fd->jac_central = 1;
  fd->fp_step = 6.0e-6;
  fd->B_step = 1.0e-4;
  fd->C_step = 3.0e-3;
  fd->BC_from_jac = 1;
  fd->x_typ = NULL;
  fd->p_typ = NULL;
  fd->step_control = 1;
}

static double bound_lo(const cont_problem *P, int k) {
  return P->p_lo ? P->p_lo[k] : -INFINITY;
}

static double bound_hi(const cont_problem *P, int k) {
  return P->p_hi ? P->p_hi[k] : INFINITY;
}

const char *cont_problem_why(const cont_problem *P) {
  if (!P) return "problem: NULL";
  if (P->n < 1) return "problem: n (state dimension) must be >= 1";
  if (P->np < 1) return "problem: np (number of parameters) must be >= 1";
  if (!P->f) return "problem: f (the vector field) is required";
  if (P->jac_sparse && P->nnz < 1)
    return "problem: nnz must be >= 1 with jac_sparse";
  for (int k = 0; k < P->np && (P->p_lo || P->p_hi); k++) {
    double lo = bound_lo(P, k), hi = bound_hi(P, k);
    if (isnan(lo) || isnan(hi) || !(lo < hi))
      return "problem: parameter bounds need p_lo[k] < p_hi[k], no NaN";
  }
  return NULL;
}

int cont_problem_check(const cont_problem *P) {
  return cont_problem_why(P) ? CONT_EINVAL : CONT_SUCCESS;
}

int cont_problem_param_side(const cont_problem *P, int k, double pk,
                            double h) {
  if (!P || k < 0 || k >= P->np) return 0;
  double lo = bound_lo(P, k), hi = bound_hi(P, k);
  if (pk - h >= lo && pk + h <= hi) return 0;
  if (pk + 2 * h <= hi && pk - h < lo) return 1;
  if (pk - 2 * h >= lo && pk + h > hi) return -1;
  return hi - pk >= pk - lo ? 1 : -1;
}

static int typ_ok(int n, const double *typ) {
  for (int j = 0; typ && j < n; j++)
    if (!(typ[j] > 0) || !isfinite(typ[j])) return 0;
  return 1;
}

const char *cont_fd_params_check(const cont_fd_params *fd,
                                 const cont_problem *P) {
  if (!fd) return "fd: NULL";
  if (!P) return "problem: NULL";
  if (!(fd->jac_step > 0 && fd->fp_step > 0 && fd->B_step > 0 &&
        fd->C_step > 0) ||
      !isfinite(fd->jac_step + fd->fp_step + fd->B_step + fd->C_step))
    return "fd: jac_step, fp_step, B_step and C_step must be finite and > 0";
  if (!typ_ok(P->n, fd->x_typ)) return "fd: x_typ entries must be finite "
                                       "and > 0";
  if (!typ_ok(P->np, fd->p_typ)) return "fd: p_typ entries must be finite "
                                        "and > 0";
  return NULL;
}

static void free_own_csc(cont_csc *A) {
  if (!A) return;
  free(A->colptr);
  free(A->rowind);
  free(A->val);
  free(A);
}

static cont_csc *alloc_own_csc(int n, int nnz) {
  cont_csc *A = calloc(1, sizeof *A);
  if (!A) return NULL;
  A->n = n;
  A->nnz = nnz;
  A->colptr = calloc((size_t)n + 1, sizeof(int));
  A->rowind = calloc((size_t)nnz, sizeof(int));
  A->val = calloc((size_t)nnz, sizeof(double));
  if (!A->colptr || !A->rowind || !A->val) {
    free_own_csc(A);
    return NULL;
  }
  return A;
}

/* The scratch arrays inside the one block (sizes counted in _alloc). */
static void carve(cont_eval *E, double *block, size_t n, size_t np) {
  E->xt = block;
  E->f1 = block + n;
  E->f2 = block + 2 * n;
  E->acc = block + 3 * n;
  E->u = block + 4 * n;
  E->v = block + 5 * n;
  E->w = block + 6 * n;
  E->t1 = block + 7 * n;
  E->t2 = block + 8 * n;
  E->pt = block + 9 * n;
  E->jv = block + 9 * n + np;
  E->d1 = block + 10 * n + np;
  E->d2 = block + 11 * n + np;
  E->d3 = block + 12 * n + np;
  E->jac_ratio = block + 13 * n + np;
  E->jac_len = block + 14 * n + np;
  E->jac_xref = block + 15 * n + np;
  E->jac_pref = block + 16 * n + np;
  E->jac_err = block + 16 * n + 3 * np;
  E->jac_h = block + 17 * n + 3 * np;
}

cont_eval *cont_eval_alloc(const cont_problem *P, const cont_fd_params *fd) {
  return cont_eval_alloc_status(P, fd, NULL, NULL);
}

cont_eval *cont_eval_alloc_status(const cont_problem *P,
                                  const cont_fd_params *fd, int *status,
                                  const char **why) {
  cont_fd_params fdd;
  if (fd) fdd = *fd; else cont_fd_params_default(&fdd);
  const char *bad = cont_problem_why(P);
  if (!bad) bad = cont_fd_params_check(&fdd, P);
  if (bad) {
    cont_report_status(status, why, CONT_EINVAL, bad);
    return NULL;
  }
  cont_report_status(status, why, CONT_ENOMEM, "out of memory");
  cont_eval *E = calloc(1, sizeof *E);
  if (!E) return NULL;
  E->P = *P;
  E->fd = fdd;
  size_t n = (size_t)P->n, np = (size_t)P->np;
  double *block = calloc(18 * n + 3 * np, sizeof(double));
  if (!block) {
    free(E);
    return NULL;
  }
  carve(E, block, n, np);
  if (P->jac) E->Jd = malloc(sizeof(double) * n * n);
  if (P->jac) E->Bcols = malloc(sizeof(double) * 2 * n * (n + 1));
  if (P->jac_sparse) E->Jsp = alloc_own_csc(P->n, P->nnz);
  if ((P->jac && (!E->Jd || !E->Bcols)) || (P->jac_sparse && !E->Jsp)) {
    cont_eval_free(E);
    return NULL;
  }
  E->jac_age = -1;
  cont_report_status(status, why, CONT_SUCCESS, "");
  return E;
}

void cont_eval_free(cont_eval *E) {
  if (!E) return;
  free(E->xt); /* the block */
  free_own_csc(E->Jsp);
  free(E->Jd);
  free(E->Bcols);
  free(E);
}

const cont_problem *cont_eval_problem(const cont_eval *E) {
  return E ? &E->P : NULL;
}

int cont_eval_get_num_f_evals(const cont_eval *E, long *n) {
  if (!E || !n) return CONT_EINVAL;
  *n = E->n_f;
  return CONT_SUCCESS;
}

int cont_eval_get_num_jac_evals(const cont_eval *E, long *n) {
  if (!E || !n) return CONT_EINVAL;
  *n = E->n_jac;
  return CONT_SUCCESS;
}

int cont_eval_get_num_fd_f_evals(const cont_eval *E, long *n) {
  if (!E || !n) return CONT_EINVAL;
  *n = E->n_f_fd;
  return CONT_SUCCESS;
}

int cont_eval_get_num_jac_balances(const cont_eval *E, long *n) {
  if (!E || !n) return CONT_EINVAL;
  *n = E->n_balance;
  return CONT_SUCCESS;
}

int cont_eval_get_stats(const cont_eval *E, cont_eval_stats *st) {
  if (!E || !st) return CONT_EINVAL;
  st->f_evals = E->n_f;
  st->jac_evals = E->n_jac;
  st->fd_f_evals = E->n_f_fd;
  st->jac_balances = E->n_balance;
  return CONT_SUCCESS;
}

void cont_eval_forget_steps(cont_eval *E) {
  if (E) E->jac_age = -1;
}

/* Map a callback return to a status. */
static int cb_status(int rc) {
  if (rc == 0) return CONT_SUCCESS;
  return rc > 0 ? CONT_ERECOVER : CONT_ECALLBACK;
}

static int all_finite(int n, const double *v) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* f(x, p), counted; the arguments are known to be valid. */
static inline int eval_f(cont_eval *E, const double *x, const double *p,
                         double *f) {
  E->n_f++;
  int st = cb_status(E->P.f(x, p, f, E->P.user));
  if (st) return st;
  return all_finite(E->P.n, f) ? CONT_SUCCESS : CONT_ENAN;
}

int cont_eval_f(cont_eval *E, const double *x, const double *p, double *f) {
  if (!E || !x || !p || !f) return CONT_EINVAL;
  return eval_f(E, x, p, f);
}

/* f at a shifted point of a finite-difference formula (counted apart). */
static inline int fd_f(cont_eval *E, const double *x, const double *p,
                       double *f) {
  E->n_f_fd++;
  return eval_f(E, x, p, f);
}

/* Step scales (cont_fd_params): max(|a|, typical size), typical size 1
 * unless x_typ / p_typ give it. */
static double scale_typ(double a, double typ) {
  return fabs(a) > typ ? fabs(a) : typ;
}
static double scale_x(const cont_eval *E, const double *x, int j) {
  return scale_typ(x[j], E->fd.x_typ ? E->fd.x_typ[j] : 1.0);
}
/* Directional differences: max(|x|_inf, largest typical size). */
static double scale_dir(const cont_eval *E, const double *x) {
  double typ = 1.0;
  if (E->fd.x_typ) {
    typ = 0.0;
    for (int j = 0; j < E->P.n; j++) typ = fmax(typ, E->fd.x_typ[j]);
  }
  return scale_typ(cont_norm_inf(E->P.n, x), typ);
}

/* Step control applies to the default scales only: typical sizes given by
 * the user fix the steps. */
static int fd_controlled(const cont_eval *E) {
  return E->fd.step_control && !E->fd.x_typ;
}

static int jac_sparse_raw(cont_eval *E, const double *x, const double *p,
                          cont_csc *J);

static int jac_from_sparse(cont_eval *E, const double *x, const double *p,
                           double *J) {
  int n = E->P.n;
  int st = jac_sparse_raw(E, x, p, E->Jsp);
  if (st) return st;
  memset(J, 0, sizeof(double) * (size_t)n * n);
  const cont_csc *A = E->Jsp;
  for (int j = 0; j < n; j++)
    for (int k = A->colptr[j]; k < A->colptr[j + 1]; k++)
      J[A->rowind[k] + (size_t)j * n] += A->val[k];
  return CONT_SUCCESS;
}

/* Central difference of f in coordinate j with step h into col (n);
 * *size (may be NULL) = |col|_inf. */
static int jac_column_central(cont_eval *E, const double *x, const double *p,
                              int j, double h, double *col, double *size) {
  int n = E->P.n, st;
  E->xt[j] = x[j] + h;
  if ((st = fd_f(E, E->xt, p, E->f1))) return st;
  E->xt[j] = x[j] - h;
  if ((st = fd_f(E, E->xt, p, E->f2))) return st;
  E->xt[j] = x[j];
  double big = 0.0;
  for (int i = 0; i < n; i++) {
    col[i] = (E->f1[i] - E->f2[i]) / (2 * h);
    big = fmax(big, fabs(col[i]));
  }
  if (size) *size = big;
  return CONT_SUCCESS;
}

/* Step control by error balancing (cont_fd_params step_control): D(2h) and
 * D(h) of a stencil of order 2 differ by 3 times the truncation error of
 * D(h).  Accept when |D(2h) - D(h)|_inf <= FD_TRUNC_REL |D(h)|_inf + noise
 * (noise: the rounding of the stencil, scaled by the caller), returning
 * D(h) (at the first h: the fixed-step value); else shrink h by
 * sqrt(tolerance / error) (truncation ~ h^2), at most FD_SHRINK_MAX times
 * and at most by FD_SHRINK_FLOOR overall (a truncation estimate that does
 * not fall with h is rounding). */
#define FD_TRUNC_REL 1e-6
#define FD_SHRINK_MAX 6
#define FD_SHRINK_FLOOR 1e-6

/* New step after a rejected pair, or 0 when the pair is to be accepted. */
static double fd_next_step(int n, const double *Dh, const double *Dh2,
                           double noise, double h, double h0, double *errp) {
  double err = 0.0, size = 0.0;
  for (int i = 0; i < n; i++) {
    err = fmax(err, fabs(Dh[i] - Dh2[i]));
    size = fmax(size, fabs(Dh2[i]));
  }
  double tol = FD_TRUNC_REL * size + noise;
  *errp = err;
  if (err <= tol || h <= FD_SHRINK_FLOOR * h0) return 0.0;
  double shrink = 0.5 * sqrt(tol / err);
  shrink = fmin(0.5, fmax(shrink, 1e-3));
  return fmax(h * shrink, FD_SHRINK_FLOOR * h0);
}

/* One step of the control loop on the pair E->d1, E->d2: keeps D(h) of
 * the pair with the smallest error estimate in E->d3
 * (*best).  Returns the next step, or 0 to stop: accepted, or the estimate
 * did not fall with h (rounding dominates, a smaller h only adds to it). */
static double fd_control_step(cont_eval *E, double noise, double h,
                              double h0, int it, double *best) {
  int n = E->P.n;
  double err;
  double hn = fd_next_step(n, E->d1, E->d2, noise, h, h0, &err);
  if (it > 0 && !(err < *best)) return 0.0;
  *best = err;
  memcpy(E->d3, E->d2, sizeof(double) * n);
  return it == FD_SHRINK_MAX ? 0.0 : hn;
}

static double max_abs2(int n, const double *a, const double *b) {
  return fmax(cont_norm_inf(n, a), cont_norm_inf(n, b));
}

/* Column j of J, central, balanced from the default step h0 (d1, d2
 * scratch).  *ratio = accepted step / h0; *len = the length L over which
 * the derivative of column j changes by O(1) at the accepted pair: with
 * D(h) = D + c h^2, c ~ |D| / (2 L^2), the estimate |D(2h) - D(h)| = 3 c h^2
 * gives L = h sqrt(3 |D| / (2 |D(2h) - D(h)|)) (infinite for an exact
 * stencil; an estimate at the rounding floor gives a lower bound). */
static int jac_column_balance(cont_eval *E, const double *x, const double *p,
                              int j, double *col) {
  int n = E->P.n, st;
  double h0 = E->fd.jac_step * scale_x(E, x, j), h = h0, best = 0.0;
  double hbest = h0;
  for (int it = 0; it <= FD_SHRINK_MAX; it++) {
    if ((st = jac_column_central(E, x, p, j, 2 * h, E->d1, NULL))) return st;
    double fmag = max_abs2(n, E->f1, E->f2);
    if ((st = jac_column_central(E, x, p, j, h, E->d2, NULL))) return st;
    fmag = fmax(fmag, max_abs2(n, E->f1, E->f2));
    /* rounding of f(x+h) - f(x-h) over 2h, at 2h and h */
    double noise = 4 * DBL_EPSILON * fmag / h, prev = best;
    double hn = fd_control_step(E, noise, h, h0, it, &best);
    if (it == 0 || best != prev) hbest = h; /* E->d3 now holds D(h) */
    if (hn == 0.0) break;
    h = hn;
  }
  memcpy(col, E->d3, sizeof(double) * n);
  double size = cont_norm_inf(n, col);
  E->jac_ratio[j] = hbest / h0;
  E->jac_len[j] = best > 0 ? hbest * sqrt(1.5 * size / best) : INFINITY;
  E->jac_err[j] = best;
  E->jac_h[j] = hbest;
  return CONT_SUCCESS;
}

/* Column j at the kept step ratio; balanced afresh when the error the
 * kept step predicts here (the balance's estimate scaled by (h/h_bal)^2)
 * exceeds this column's tolerance (the column became smaller, e.g. near
 * a singular Jacobian, so that its relative tolerance tightened). */
static int jac_column_kept(cont_eval *E, const double *x, const double *p,
                           int j, double *col) {
  int n = E->P.n, st;
  double h = E->jac_ratio[j] * (E->fd.jac_step * scale_x(E, x, j)), size;
  if ((st = jac_column_central(E, x, p, j, h, col, &size))) return st;
  double q = h / E->jac_h[j], predicted = E->jac_err[j] * q * q;
  double tol = FD_TRUNC_REL * size;
  if (predicted <= tol) return CONT_SUCCESS;
  /* the rounding part of the tolerance only when the rest falls short */
  if (predicted <= tol + 4 * DBL_EPSILON * max_abs2(n, E->f1, E->f2) / h)
    return CONT_SUCCESS;
  return jac_column_balance(E, x, p, j, col);
}

/* Reuse of the accepted steps (cont_fd_params step_control): a balance
 * holds while every x_i stays within FD_REUSE_FRAC of its length L_i
 * (jac_column_balance) and every p_k within FD_REUSE_FRAC of its step
 * scale, for at most FD_REUSE_MAX Jacobians; then the steps are balanced
 * again. */
#define FD_REUSE_FRAC 0.25
#define FD_REUSE_MAX 16

static int jac_balance_holds(const cont_eval *E, const double *x,
                             const double *p) {
  if (E->jac_age < 0 || E->jac_age >= FD_REUSE_MAX) return 0;
  for (int i = 0; i < E->P.n; i++)
    if (!(fabs(x[i] - E->jac_xref[i]) <= FD_REUSE_FRAC * E->jac_len[i]))
      return 0;
  for (int k = 0; k < E->P.np; k++)
    if (!(fabs(p[k] - E->jac_pref[k]) <= E->jac_pref[E->P.np + k]))
      return 0;
  return 1;
}

/* The parameters of a balance and how far each may move. */
static void jac_balance_keep(cont_eval *E, const double *x, const double *p) {
  int np = E->P.np;
  memcpy(E->jac_xref, x, sizeof(double) * E->P.n);
  for (int k = 0; k < np; k++) {
    double typ = E->fd.p_typ ? E->fd.p_typ[k] : 1.0;
    E->jac_pref[k] = p[k];
    E->jac_pref[np + k] = FD_REUSE_FRAC * scale_typ(p[k], typ);
  }
}

/* Central Jacobian with step control: every column balanced (and the
 * accepted steps kept), or, while the balance holds, one central stencil
 * per column at the kept step ratio (the fixed-step value when the ratio
 * is 1). */
static int jac_fd_controlled(cont_eval *E, const double *x, const double *p,
                             double *J) {
  int n = E->P.n, st;
  if (jac_balance_holds(E, x, p)) {
    E->jac_age++;
    for (int j = 0; j < n; j++)
      if ((st = jac_column_kept(E, x, p, j, J + (size_t)j * n))) {
        E->jac_age = -1;
        return st;
      }
    return CONT_SUCCESS;
  }
  E->jac_age = -1; /* a failed balance leaves nothing to reuse */
  for (int j = 0; j < n; j++)
    if ((st = jac_column_balance(E, x, p, j, J + (size_t)j * n))) return st;
  jac_balance_keep(E, x, p);
  E->jac_age = 1;
  E->n_balance++;
  return CONT_SUCCESS;
}

/* Column j of J by central (or forward) differences of f. */
static int jac_fd(cont_eval *E, const double *x, const double *p, double *J) {
  int n = E->P.n, st;
  memcpy(E->xt, x, sizeof(double) * n);
  if (E->fd.jac_central && fd_controlled(E))
    return jac_fd_controlled(E, x, p, J);
  if (!E->fd.jac_central && (st = fd_f(E, x, p, E->f2))) return st;
  for (int j = 0; j < n; j++) {
    double h = E->fd.jac_step * scale_x(E, x, j);
    E->xt[j] = x[j] + h;
    if ((st = fd_f(E, E->xt, p, E->f1))) return st;
    double denom = h;
    if (E->fd.jac_central) {
      E->xt[j] = x[j] - h;
      if ((st = fd_f(E, E->xt, p, E->f2))) return st;
      denom = 2 * h;
    }
    E->xt[j] = x[j];
    for (int i = 0; i < n; i++)
      J[i + (size_t)j * n] = (E->f1[i] - E->f2[i]) / denom;
  }
  return CONT_SUCCESS;
}

int cont_eval_jac(cont_eval *E, const double *x, const double *p, double *J) {
  if (!E || !x || !p || !J) return CONT_EINVAL;
  int n = E->P.n;
  E->n_jac++;
  if (E->P.jac) {
    int st = cb_status(E->P.jac(x, p, J, E->P.user));
    if (st) return st;
    return all_finite(n * n, J) ? CONT_SUCCESS : CONT_ENAN;
  }
  if (E->P.jac_sparse) return jac_from_sparse(E, x, p, J);
  return jac_fd(E, x, p, J);
}

/* The sparse Jacobian callback (not counted: its callers count). */
static int jac_sparse_raw(cont_eval *E, const double *x, const double *p,
                          cont_csc *J) {
  int st = cb_status(E->P.jac_sparse(x, p, J, E->P.user));
  if (st) return st;
  return all_finite(J->colptr[J->n], J->val) ? CONT_SUCCESS : CONT_ENAN;
}

int cont_eval_jac_sparse(cont_eval *E, const double *x, const double *p,
                         cont_csc *J) {
  if (!E || !x || !p || !E->P.jac_sparse || !J || J->n != E->P.n ||
      J->nnz < E->P.nnz)
    return CONT_EINVAL;
  E->n_jac++;
  return jac_sparse_raw(E, x, p, J);
}

/* df/dp_k at a parameter-domain edge (cont_problem.h p_lo / p_hi):
 * s [-3 f(p) + 4 f(p + s h) - f(p + 2 s h)] / (2h), error O(h^2).  E->pt
 * holds p on entry. */
static int fp_one_sided(cont_eval *E, const double *x, int k, double h,
                        int side, double *fp) {
  int n = E->P.n, st;
  double pk = E->pt[k], sh = side * h;
  if ((st = fd_f(E, x, E->pt, E->acc))) return st;
  E->pt[k] = pk + sh;
  if ((st = fd_f(E, x, E->pt, E->f1))) return st;
  E->pt[k] = pk + 2 * sh;
  if ((st = fd_f(E, x, E->pt, E->f2))) return st;
  E->pt[k] = pk;
  for (int i = 0; i < n; i++)
    fp[i] = (-3 * E->acc[i] + 4 * E->f1[i] - E->f2[i]) / (2 * sh);
  return CONT_SUCCESS;
}

int cont_eval_fp(cont_eval *E, const double *x, const double *p, int k,
                 double *fp) {
  if (!E || !x || !p || !fp) return CONT_EINVAL;
  int n = E->P.n, np = E->P.np, st;
  if (k < 0 || k >= np) return CONT_EINVAL;
  if (E->P.fp) {
    st = cb_status(E->P.fp(x, p, k, fp, E->P.user));
    if (st) return st;
    return all_finite(n, fp) ? CONT_SUCCESS : CONT_ENAN;
  }
  double h = E->fd.fp_step * scale_typ(p[k], E->fd.p_typ ? E->fd.p_typ[k] : 1.0);
  int side = cont_problem_param_side(&E->P, k, p[k], h);
  memcpy(E->pt, p, sizeof(double) * np);
  if (side) return fp_one_sided(E, x, k, h, side, fp);
  E->pt[k] = p[k] + h;
  if ((st = fd_f(E, x, E->pt, E->f1))) return st;
  E->pt[k] = p[k] - h;
  if ((st = fd_f(E, x, E->pt, E->f2))) return st;
  for (int i = 0; i < n; i++) fp[i] = (E->f1[i] - E->f2[i]) / (2 * h);
  return CONT_SUCCESS;
}

/* dst = src / |src|; returns |src|. */
static double normalise(int n, const double *src, double *dst) {
  double nr = cont_norm2(n, src);
  for (int i = 0; i < n; i++) dst[i] = nr > 0 ? src[i] / nr : 0.0;
  return nr;
}

/* acc += sign * f(x + h * sum_k c_k dir_k) */
static int add_shifted(cont_eval *E, const double *x, const double *p,
                       int ndir, const double *const *dir, const double *c,
                       double h, double sign) {
  int n = E->P.n;
  for (int i = 0; i < n; i++) {
    double s = x[i];
    for (int k = 0; k < ndir; k++) s += h * c[k] * dir[k][i];
    E->xt[i] = s;
  }
  int st = fd_f(E, E->xt, p, E->f1);
  if (st) return st;
  E->fmag = fmax(E->fmag, cont_norm_inf(n, E->f1));
  for (int i = 0; i < n; i++) E->acc[i] += sign * E->f1[i];
  return CONT_SUCCESS;
}

/* out = J(x, p) v with the problem's exact Jacobian (dense or sparse). */
static int jac_times(cont_eval *E, const double *x, const double *p,
                     const double *v, double *out) {
  int n = E->P.n, st;
  if (E->P.jac) {
    if ((st = cont_eval_jac(E, x, p, E->Jd))) return st;
    for (int i = 0; i < n; i++) out[i] = 0.0;
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) out[i] += E->Jd[i + (size_t)j * n] * v[j];
    return CONT_SUCCESS;
  }
  E->n_jac++;
  if ((st = jac_sparse_raw(E, x, p, E->Jsp))) return st;
  const cont_csc *A = E->Jsp;
  for (int i = 0; i < n; i++) out[i] = 0.0;
  for (int j = 0; j < n; j++)
    for (int k = A->colptr[j]; k < A->colptr[j + 1]; k++)
      out[A->rowind[k]] += A->val[k] * v[j];
  return CONT_SUCCESS;
}

static int BC_via_jac(const cont_eval *E) {
  return E->fd.BC_from_jac && (E->P.jac || E->P.jac_sparse);
}

/* acc += sign * J(x + h sum_k c_k dir_k) vlast */
static int add_shifted_jv(cont_eval *E, const double *x, const double *p,
                          int ndir, const double *const *dir, const double *c,
                          double h, const double *vlast, double sign) {
  int n = E->P.n;
  for (int i = 0; i < n; i++) {
    double s = x[i];
    for (int k = 0; k < ndir; k++) s += h * c[k] * dir[k][i];
    E->xt[i] = s;
  }
  int st = jac_times(E, E->xt, p, vlast, E->jv);
  if (st) return st;
  E->fmag = fmax(E->fmag, cont_norm_inf(n, E->jv));
  for (int i = 0; i < n; i++) E->acc[i] += sign * E->jv[i];
  return CONT_SUCCESS;
}

/* B(u, v) of unit directions at step h into E->acc (unscaled): from the
 * exact Jacobian, [J(x+hu) - J(x-hu)] v / 2h, error O(h^2), or from f,
 * [f(x+hu+hv) - f(x+hu-hv) - f(x-hu+hv) + f(x-hu-hv)] / (4h^2), exact for
 * quadratic f, error O(h^2).  Returns in *noise the rounding estimate. */
static int B_stencil(cont_eval *E, const double *x, const double *p,
                     double h, double *noise) {
  int n = E->P.n, st;
  memset(E->acc, 0, sizeof(double) * n);
  E->fmag = 0.0;
  if (BC_via_jac(E)) {
    const double *dir[1] = {E->u};
    for (int s1 = -1; s1 <= 1; s1 += 2) {
      double c[1] = {s1};
      if ((st = add_shifted_jv(E, x, p, 1, dir, c, h, E->v, s1))) return st;
    }
    for (int i = 0; i < n; i++) E->acc[i] /= 2 * h;
    *noise = 4 * DBL_EPSILON * E->fmag / h;
    return CONT_SUCCESS;
  }
  const double *dir[2] = {E->u, E->v};
  for (int s1 = -1; s1 <= 1; s1 += 2)
    for (int s2 = -1; s2 <= 1; s2 += 2) {
      double c[2] = {s1, s2};
      if ((st = add_shifted(E, x, p, 2, dir, c, h, s1 * s2))) return st;
    }
  for (int i = 0; i < n; i++) E->acc[i] /= 4 * h * h;
  *noise = 8 * DBL_EPSILON * E->fmag / (h * h);
  return CONT_SUCCESS;
}

/* B with the step control of fd_next_step (stencils at 2h and h,
 * D(h) of the accepted pair) into E->acc. */
static int B_controlled(cont_eval *E, const double *x, const double *p,
                        double h0) {
  int n = E->P.n, st;
  double h = h0, noise1, noise2, best = 0.0;
  for (int it = 0; it <= FD_SHRINK_MAX; it++) {
    if ((st = B_stencil(E, x, p, 2 * h, &noise1))) return st;
    memcpy(E->d1, E->acc, sizeof(double) * n);
    if ((st = B_stencil(E, x, p, h, &noise2))) return st;
    memcpy(E->d2, E->acc, sizeof(double) * n);
    double hn = fd_control_step(E, noise1 + noise2, h, h0, it, &best);
    if (hn == 0.0) break;
    h = hn;
  }
  memcpy(E->acc, E->d3, sizeof(double) * n);
  return CONT_SUCCESS;
}

int cont_eval_B(cont_eval *E, const double *x, const double *p,
                const double *q1, const double *q2, double *out) {
  if (!E || !x || !p || !q1 || !q2 || !out) return CONT_EINVAL;
  int n = E->P.n, st;
  if (E->P.B) {
    st = cb_status(E->P.B(x, p, q1, q2, out, E->P.user));
    if (st) return st;
    return all_finite(n, out) ? CONT_SUCCESS : CONT_ENAN;
  }
  double n1 = normalise(n, q1, E->u), n2 = normalise(n, q2, E->v);
  memset(E->acc, 0, sizeof(double) * n);
  if (n1 > 0 && n2 > 0) {
    double h = E->fd.B_step * scale_dir(E, x), noise;
    st = fd_controlled(E) ? B_controlled(E, x, p, h)
                          : B_stencil(E, x, p, h, &noise);
    if (st) return st;
    for (int i = 0; i < n; i++) E->acc[i] *= n1 * n2;
  }
  memcpy(out, E->acc, sizeof(double) * n);
  return CONT_SUCCESS;
}

/* One stencil of B_stencil (from the exact dense Jacobian, step hs) for
 * every v = e_z at once: D[:, z] = [J(x + hs u) e_z - J(x - hs u) e_z] / 2hs
 * with the sums of B_stencil (J e_z as jac_times forms it, 0 + J[i][z])
 * and fmag[z] the largest |J e_z|_inf of the two shifts. */
static int B_stencil_unit_columns(cont_eval *E, const double *x,
                                  const double *p, double hs, double *D,
                                  double *fmag) {
  int n = E->P.n, st;
  memset(D, 0, sizeof(double) * n * n);
  memset(fmag, 0, sizeof(double) * n);
  for (int s1 = -1; s1 <= 1; s1 += 2) {
    double c = s1;
    for (int i = 0; i < n; i++) {
      double s = x[i];
      s += hs * c * E->u[i];
      E->xt[i] = s;
    }
    if ((st = cont_eval_jac(E, E->xt, p, E->Jd))) return st;
    for (int z = 0; z < n; z++) {
      double *col = D + (size_t)z * n, m = 0.0;
      const double *Jz = E->Jd + (size_t)z * n;
      for (int i = 0; i < n; i++) {
        double jv = 0.0 + Jz[i];
        if (fabs(jv) > m) m = fabs(jv);
        col[i] += c * jv;
      }
      fmag[z] = fmax(fmag[z], m);
    }
  }
  for (size_t k = 0; k < (size_t)n * n; k++) D[k] /= 2 * hs;
  return CONT_SUCCESS;
}

int cont_eval_B_unit_columns(cont_eval *E, const double *x, const double *p,
                             const double *q, double *out) {
  if (!E || !x || !p || !q || !out) return CONT_EINVAL;
  int n = E->P.n, st;
  double *e = E->t1;
  if (E->P.B || !E->P.jac || !BC_via_jac(E) || !fd_controlled(E)) {
    for (int z = 0; z < n; z++) {
      memset(e, 0, sizeof(double) * n);
      e[z] = 1.0;
      if ((st = cont_eval_B(E, x, p, q, e, out + (size_t)z * n))) return st;
    }
    return CONT_SUCCESS;
  }
  /* B_controlled's first pair (2h, h) for all columns from four
   * Jacobians; a column whose pair is not accepted at once goes the
   * whole way through cont_eval_B */
  double n1 = normalise(n, q, E->u);
  if (!(n1 > 0)) {
    memset(out, 0, sizeof(double) * n * n);
    return CONT_SUCCESS;
  }
  double h = E->fd.B_step * scale_dir(E, x);
  double *D2 = E->Bcols, *D1 = D2 + (size_t)n * n, *m2 = D1 + (size_t)n * n,
         *m1 = m2 + n;
  if ((st = B_stencil_unit_columns(E, x, p, 2 * h, D2, m2))) return st;
  if ((st = B_stencil_unit_columns(E, x, p, h, D1, m1))) return st;
  for (int z = 0; z < n; z++) {
    double best = 0.0, *o = out + (size_t)z * n;
    double noise = 4 * DBL_EPSILON * m2[z] / (2 * h) +
                   4 * DBL_EPSILON * m1[z] / h;
    memcpy(E->d1, D2 + (size_t)z * n, sizeof(double) * n);
    memcpy(E->d2, D1 + (size_t)z * n, sizeof(double) * n);
    if (fd_control_step(E, noise, h, h, 0, &best) == 0.0) {
      for (int i = 0; i < n; i++) o[i] = E->d3[i] * n1; /* |e_z| = 1 */
      continue;
    }
    memset(e, 0, sizeof(double) * n);
    e[z] = 1.0;
    if ((st = cont_eval_B(E, x, p, q, e, o))) return st; /* E->u as here */
  }
  return CONT_SUCCESS;
}

int cont_eval_C(cont_eval *E, const double *x, const double *p,
                const double *q1, const double *q2, const double *q3,
                double *out) {
  if (!E || !x || !p || !q1 || !q2 || !q3 || !out) return CONT_EINVAL;
  int n = E->P.n, st;
  if (E->P.C) {
    st = cb_status(E->P.C(x, p, q1, q2, q3, out, E->P.user));
    if (st) return st;
    return all_finite(n, out) ? CONT_SUCCESS : CONT_ENAN;
  }
  double n1 = normalise(n, q1, E->u), n2 = normalise(n, q2, E->v),
         n3 = normalise(n, q3, E->w);
  memset(E->acc, 0, sizeof(double) * n);
  if (n1 > 0 && n2 > 0 && n3 > 0 && BC_via_jac(E)) {
    /* C_h(u,v,w) = [J(x+hu+hv) - J(x+hu-hv) - J(x-hu+hv) + J(x-hu-hv)] w
     * / 4h^2, error O(h^2); Richardson (4 C_h - C_2h)/3, error O(h^4) */
    double h = E->fd.C_step * scale_dir(E, x);
    const double *dir[2] = {E->u, E->v};
    for (int level = 0; level < 2; level++) {
      double hl = level ? 2 * h : h;
      double wgt = (level ? -1.0 : 4.0) / (3.0 * 4 * hl * hl);
      for (int s1 = -1; s1 <= 1; s1 += 2)
        for (int s2 = -1; s2 <= 1; s2 += 2) {
          double c[2] = {s1, s2};
          if ((st = add_shifted_jv(E, x, p, 2, dir, c, hl, E->w,
                                   wgt * s1 * s2)))
            return st;
        }
    }
    for (int i = 0; i < n; i++) E->acc[i] *= n1 * n2 * n3;
  } else if (n1 > 0 && n2 > 0 && n3 > 0) {
    /* C_h(u,v,w) = sum_{s in {+-1}^3} s1 s2 s3 f(x + h(s1 u + s2 v + s3 w))
     *              / (8 h^3): exact for cubic f, error O(h^2); then
     * Richardson: C = (4 C_h - C_2h) / 3, error O(h^4). */
    double h = E->fd.C_step * scale_dir(E, x);
    const double *dir[3] = {E->u, E->v, E->w};
    for (int level = 0; level < 2; level++) {
      double hl = level ? 2 * h : h;
      double wgt = (level ? -1.0 : 4.0) / (3.0 * 8 * hl * hl * hl);
      for (int s1 = -1; s1 <= 1; s1 += 2)
        for (int s2 = -1; s2 <= 1; s2 += 2)
          for (int s3 = -1; s3 <= 1; s3 += 2) {
            double c[3] = {s1, s2, s3};
            if ((st = add_shifted(E, x, p, 3, dir, c, hl,
                                  wgt * s1 * s2 * s3)))
              return st;
          }
    }
    for (int i = 0; i < n; i++) E->acc[i] *= n1 * n2 * n3;
  }
  memcpy(out, E->acc, sizeof(double) * n);
  return CONT_SUCCESS;
}

static void axpy(int n, double a, const double *x, double *y) {
  for (int i = 0; i < n; i++) y[i] += a * x[i];
}

int cont_eval_B_complex(cont_eval *E, const double *x, const double *p,
                        const double *q1r, const double *q1i,
                        const double *q2r, const double *q2i, double *outr,
                        double *outi) {
  /* B(a+ib, c+id) = B(a,c) - B(b,d) + i (B(a,d) + B(b,c)) */
  if (!E || !outr || !outi) return CONT_EINVAL;
  int n = E->P.n, st;
  double *t = E->t1;
  memset(outr, 0, sizeof(double) * n);
  memset(outi, 0, sizeof(double) * n);
  const double *A[2] = {q1r, q1i}, *Bv[2] = {q2r, q2i};
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) {
      if ((st = cont_eval_B(E, x, p, A[a], Bv[b], t))) return st;
      int nimag = a + b;
      if (nimag == 0) axpy(n, 1.0, t, outr);
      else if (nimag == 1) axpy(n, 1.0, t, outi);
      else axpy(n, -1.0, t, outr);
    }
  return CONT_SUCCESS;
}

int cont_eval_C_complex(cont_eval *E, const double *x, const double *p,
                        const double *q1r, const double *q1i,
                        const double *q2r, const double *q2i,
                        const double *q3r, const double *q3i, double *outr,
                        double *outi) {
  /* Expand prod_k (r_k + i m_k): a term with m imaginary factors carries
   * i^m = 1, i, -1, -i for m = 0..3. */
  if (!E || !outr || !outi) return CONT_EINVAL;
  int n = E->P.n, st;
  double *t = E->t2;
  memset(outr, 0, sizeof(double) * n);
  memset(outi, 0, sizeof(double) * n);
  const double *Q[3][2] = {{q1r, q1i}, {q2r, q2i}, {q3r, q3i}};
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++)
      for (int c = 0; c < 2; c++) {
        if ((st = cont_eval_C(E, x, p, Q[0][a], Q[1][b], Q[2][c], t)))
          return st;
        switch (a + b + c) {
        case 0: axpy(n, 1.0, t, outr); break;
        case 1: axpy(n, 1.0, t, outi); break;
        case 2: axpy(n, -1.0, t, outr); break;
        default: axpy(n, -1.0, t, outi); break;
        }
      }
  return CONT_SUCCESS;
}
