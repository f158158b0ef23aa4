/* cont_problem.c -- evaluation of f, J, f_p, B, C with finite-difference
 * fallbacks (formulas documented in cont/cont_problem.h). */
#include "cont/cont_problem.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"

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
  double *d1, *d2, *d3;       /* n: stencil values at h, h/2; best value */
  double fmag;                /* largest |f| (or |J v|) of the last stencil */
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

int cont_problem_check(const cont_problem *P) {
  if (!P || P->n < 1 || P->np < 1 || !P->f) return CONT_EINVAL;
  if (P->jac_sparse && P->nnz < 1) return CONT_EINVAL;
  for (int k = 0; k < P->np && (P->p_lo || P->p_hi); k++) {
    double lo = bound_lo(P, k), hi = bound_hi(P, k);
    if (isnan(lo) || isnan(hi) || !(lo < hi)) return CONT_EINVAL;
  }
  return CONT_SUCCESS;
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

static int fd_params_ok(const cont_fd_params *fd, const cont_problem *P) {
  return fd->jac_step > 0 && fd->fp_step > 0 && fd->B_step > 0 &&
         fd->C_step > 0 && isfinite(fd->jac_step + fd->fp_step + fd->B_step +
                                    fd->C_step) &&
         typ_ok(P->n, fd->x_typ) && typ_ok(P->np, fd->p_typ);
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

cont_eval *cont_eval_alloc(const cont_problem *P, const cont_fd_params *fd) {
  if (cont_problem_check(P) != CONT_SUCCESS) return NULL;
  cont_eval *E = calloc(1, sizeof *E);
  if (!E) return NULL;
  E->P = *P;
  if (fd) E->fd = *fd; else cont_fd_params_default(&E->fd);
  if (!fd_params_ok(&E->fd, P)) {
    free(E);
    return NULL;
  }
  size_t n = (size_t)P->n;
  double *block = calloc(13 * n + (size_t)P->np, sizeof(double));
  if (!block) {
    free(E);
    return NULL;
  }
  E->jv = block + 9 * n + P->np;
  if (P->jac) E->Jd = malloc(sizeof(double) * n * n);
  if (P->jac_sparse) E->Jsp = alloc_own_csc(P->n, P->nnz);
  if ((P->jac && !E->Jd) || (P->jac_sparse && !E->Jsp)) {
    free(block);
    free(E->Jd);
    free_own_csc(E->Jsp);
    free(E);
    return NULL;
  }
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
  E->d1 = block + 10 * n + P->np;
  E->d2 = block + 11 * n + P->np;
  E->d3 = block + 12 * n + P->np;
  return E;
}

void cont_eval_free(cont_eval *E) {
  if (!E) return;
  free(E->xt); /* the block */
  free_own_csc(E->Jsp);
  free(E->Jd);
  free(E);
}

const cont_problem *cont_eval_problem(const cont_eval *E) { return &E->P; }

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

int cont_eval_f(cont_eval *E, const double *x, const double *p, double *f) {
  int st = cb_status(E->P.f(x, p, f, E->P.user));
  if (st) return st;
  return all_finite(E->P.n, f) ? CONT_SUCCESS : CONT_ENAN;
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

static int jac_from_sparse(cont_eval *E, const double *x, const double *p,
                           double *J) {
  int n = E->P.n;
  int st = cont_eval_jac_sparse(E, x, p, E->Jsp);
  if (st) return st;
  memset(J, 0, sizeof(double) * (size_t)n * n);
  const cont_csc *A = E->Jsp;
  for (int j = 0; j < n; j++)
    for (int k = A->colptr[j]; k < A->colptr[j + 1]; k++)
      J[A->rowind[k] + (size_t)j * n] += A->val[k];
  return CONT_SUCCESS;
}

/* Central difference of f in coordinate j with step h into col (n). */
static int jac_column_central(cont_eval *E, const double *x, const double *p,
                              int j, double h, double *col) {
  int n = E->P.n, st;
  E->xt[j] = x[j] + h;
  if ((st = cont_eval_f(E, E->xt, p, E->f1))) return st;
  E->xt[j] = x[j] - h;
  if ((st = cont_eval_f(E, E->xt, p, E->f2))) return st;
  E->xt[j] = x[j];
  for (int i = 0; i < n; i++) col[i] = (E->f1[i] - E->f2[i]) / (2 * h);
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

/* Column j of J, central, with step control (d1, d2 scratch). */
static int jac_column_controlled(cont_eval *E, const double *x,
                                 const double *p, int j, double *col) {
  int n = E->P.n, st;
  double h0 = E->fd.jac_step * scale_x(E, x, j), h = h0, best = 0.0;
  for (int it = 0; it <= FD_SHRINK_MAX; it++) {
    if ((st = jac_column_central(E, x, p, j, 2 * h, E->d1))) return st;
    double fmag = max_abs2(n, E->f1, E->f2);
    if ((st = jac_column_central(E, x, p, j, h, E->d2))) return st;
    fmag = fmax(fmag, max_abs2(n, E->f1, E->f2));
    /* rounding of f(x+h) - f(x-h) over 2h, at 2h and h */
    double noise = 4 * DBL_EPSILON * fmag / h;
    double hn = fd_control_step(E, noise, h, h0, it, &best);
    if (hn == 0.0) break;
    h = hn;
  }
  memcpy(col, E->d3, sizeof(double) * n);
  return CONT_SUCCESS;
}

/* Column j of J by central (or forward) differences of f. */
static int jac_fd(cont_eval *E, const double *x, const double *p, double *J) {
  int n = E->P.n, st;
  memcpy(E->xt, x, sizeof(double) * n);
  if (E->fd.jac_central && fd_controlled(E)) {
    for (int j = 0; j < n; j++)
      if ((st = jac_column_controlled(E, x, p, j, J + (size_t)j * n)))
        return st;
    return CONT_SUCCESS;
  }
  if (!E->fd.jac_central && (st = cont_eval_f(E, x, p, E->f2))) return st;
  for (int j = 0; j < n; j++) {
    double h = E->fd.jac_step * scale_x(E, x, j);
    E->xt[j] = x[j] + h;
    if ((st = cont_eval_f(E, E->xt, p, E->f1))) return st;
    double denom = h;
    if (E->fd.jac_central) {
      E->xt[j] = x[j] - h;
      if ((st = cont_eval_f(E, E->xt, p, E->f2))) return st;
      denom = 2 * h;
    }
    E->xt[j] = x[j];
    for (int i = 0; i < n; i++)
      J[i + (size_t)j * n] = (E->f1[i] - E->f2[i]) / denom;
  }
  return CONT_SUCCESS;
}

int cont_eval_jac(cont_eval *E, const double *x, const double *p, double *J) {
  int n = E->P.n;
  if (E->P.jac) {
    int st = cb_status(E->P.jac(x, p, J, E->P.user));
    if (st) return st;
    return all_finite(n * n, J) ? CONT_SUCCESS : CONT_ENAN;
  }
  if (E->P.jac_sparse) return jac_from_sparse(E, x, p, J);
  return jac_fd(E, x, p, J);
}

int cont_eval_jac_sparse(cont_eval *E, const double *x, const double *p,
                         cont_csc *J) {
  if (!E->P.jac_sparse || !J || J->n != E->P.n || J->nnz < E->P.nnz)
    return CONT_EINVAL;
  int st = cb_status(E->P.jac_sparse(x, p, J, E->P.user));
  if (st) return st;
  return all_finite(J->colptr[J->n], J->val) ? CONT_SUCCESS : CONT_ENAN;
}

/* df/dp_k at a parameter-domain edge (cont_problem.h p_lo / p_hi):
 * s [-3 f(p) + 4 f(p + s h) - f(p + 2 s h)] / (2h), error O(h^2).  E->pt
 * holds p on entry. */
static int fp_one_sided(cont_eval *E, const double *x, int k, double h,
                        int side, double *fp) {
  int n = E->P.n, st;
  double pk = E->pt[k], sh = side * h;
  if ((st = cont_eval_f(E, x, E->pt, E->acc))) return st;
  E->pt[k] = pk + sh;
  if ((st = cont_eval_f(E, x, E->pt, E->f1))) return st;
  E->pt[k] = pk + 2 * sh;
  if ((st = cont_eval_f(E, x, E->pt, E->f2))) return st;
  E->pt[k] = pk;
  for (int i = 0; i < n; i++)
    fp[i] = (-3 * E->acc[i] + 4 * E->f1[i] - E->f2[i]) / (2 * sh);
  return CONT_SUCCESS;
}

int cont_eval_fp(cont_eval *E, const double *x, const double *p, int k,
                 double *fp) {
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
  if ((st = cont_eval_f(E, x, E->pt, E->f1))) return st;
  E->pt[k] = p[k] - h;
  if ((st = cont_eval_f(E, x, E->pt, E->f2))) return st;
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
  int st = cont_eval_f(E, E->xt, p, E->f1);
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
  if ((st = cont_eval_jac_sparse(E, x, p, E->Jsp))) return st;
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

int cont_eval_C(cont_eval *E, const double *x, const double *p,
                const double *q1, const double *q2, const double *q3,
                double *out) {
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
