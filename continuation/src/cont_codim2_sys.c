/* cont_codim2_sys.c -- the minimally augmented fold / Hopf defining system
 * shared by both curve kinds (see cont_codim2_impl.h): loading a point,
 * building L, the bordered solves for v, w, H, DH by the adjoint formula,
 * and SVD helpers for start points. */
#include "cont_codim2_impl.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_codim1.h"
#include "cont/cont_normal_form.h"
#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_problem_impl.h"

static double scale1(double a) { return fabs(a) > 1.0 ? fabs(a) : 1.0; }

int cont_cd2_sys_init(cont_cd2_sys *S, const cont_problem *P, const cont_fd_params *fd,
                 int kind, int ip1, int ip2, double jp_step) {
  memset(S, 0, sizeof *S);
  int n = P->n;
  S->kind = kind;
  S->n = n;
  S->np = P->np;
  S->m = kind == CONT_CURVE2_FOLD ? n : n * (n - 1) / 2;
  S->ip1 = ip1;
  S->ip2 = ip2;
  S->jp_step = jp_step;
  S->q = S->m > n + 2 ? S->m : n + 2;
  int m = S->m, q = S->q;
  size_t nn = (size_t)n * n, mm = (size_t)m * m, m1 = (size_t)(m + 1);
  S->E = cont_eval_alloc(P, fd);
  S->x = calloc(n, sizeof(double));
  S->p = calloc(P->np, sizeof(double));
  S->J = calloc(nn, sizeof(double));
  S->Jz = calloc(2 * nn, sizeof(double));
  S->L = calloc(mm, sizeof(double));
  S->LU = calloc(m1 * m1, sizeof(double));
  S->ipiv = calloc(m1, sizeof(int));
  S->b = calloc(m, sizeof(double));
  S->c = calloc(m, sizeof(double));
  S->v = calloc(m1, sizeof(double));
  S->w = calloc(m1, sizeof(double));
  S->Vm = calloc(nn, sizeof(double));
  S->Wm = calloc(nn, sizeof(double));
  S->s1 = calloc(6 * (size_t)n, sizeof(double));
  S->big = calloc(4 * nn, sizeof(double));
  S->ipiv2 = calloc(2 * (size_t)n, sizeof(int));
  S->rhs2 = calloc(2 * (size_t)n, sizeof(double));
  S->sv_a = calloc((size_t)q * q, sizeof(double));
  S->sv_u = calloc((size_t)q * q, sizeof(double));
  S->sv_vt = calloc((size_t)q * q, sizeof(double));
  S->sv_s = calloc(q, sizeof(double));
  S->nf = cont_nf_alloc(n);
  if (!S->nf || !S->E || !S->x || !S->p || !S->J || !S->Jz || !S->L || !S->LU ||
      !S->ipiv || !S->b || !S->c || !S->v || !S->w || !S->Vm || !S->Wm ||
      !S->s1 || !S->big || !S->ipiv2 || !S->rhs2 || !S->sv_a || !S->sv_u ||
      !S->sv_vt || !S->sv_s)
    return CONT_ENOMEM;
  S->s2 = S->s1 + n;
  S->s3 = S->s2 + n;
  S->s4 = S->s3 + n;
  S->s5 = S->s4 + n;
  S->s6 = S->s5 + n;
  /* dgesvd workspace: query for the largest shape used (q x q, all vectors) */
  double wq = 0.0;
  lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'A', 'A', q, q,
                                        S->sv_a, q, S->sv_s, S->sv_u, q,
                                        S->sv_vt, q, &wq, -1);
  if (info != 0) return CONT_ELAPACK;
  S->sv_lwork = (int)wq > 10 * q ? (int)wq : 10 * q;
  S->sv_work = calloc((size_t)S->sv_lwork, sizeof(double));
  if (!S->sv_work) return CONT_ENOMEM;
  return CONT_SUCCESS;
}

void cont_cd2_sys_free(cont_cd2_sys *S) {
  cont_eval_free(S->E);
  free(S->x); free(S->p); free(S->J); free(S->Jz); free(S->L); free(S->LU);
  free(S->ipiv); free(S->b); free(S->c); free(S->v); free(S->w);
  free(S->Vm); free(S->Wm); free(S->s1); free(S->big); free(S->ipiv2);
  free(S->rhs2); free(S->sv_a); free(S->sv_u); free(S->sv_vt); free(S->sv_s);
  free(S->sv_work);
  cont_nf_free(S->nf);
  memset(S, 0, sizeof *S);
}

void cont_cd2_load(cont_cd2_sys *S, const double *y) {
  memcpy(S->x, y, sizeof(double) * S->n);
  S->p[S->ip1] = y[S->n];
  S->p[S->ip2] = y[S->n + 1];
}

/* Index of the pair (r, s), r > s, in the bialternate basis: pairs ordered
 * (1,0), (2,0), (2,1), (3,0), ... */
static int pair_index(int r, int s) { return r * (r - 1) / 2 + s; }

/* Antisymmetric n x n matrix of the bialternate vector u. */
static void antisym(int n, const double *u, double *U) {
  memset(U, 0, sizeof(double) * (size_t)n * n);
  for (int r = 1; r < n; r++)
    for (int s = 0; s < r; s++) {
      double a = u[pair_index(r, s)];
      U[r + (size_t)s * n] = a;
      U[s + (size_t)r * n] = -a;
    }
}

static void build_L(cont_cd2_sys *S) {
  if (S->kind == CONT_CURVE2_FOLD)
    memcpy(S->L, S->J, sizeof(double) * (size_t)S->n * S->n);
  else
    cont_bialternate(S->n, S->J, S->L); /* L = 2 J (.) I (cont_codim1.h) */
}

int cont_cd2_factor(cont_cd2_sys *S, const double *y, int want_w) {
  int n = S->n, m = S->m, m1 = m + 1, st;
  cont_cd2_load(S, y);
  if ((st = cont_eval_jac(S->E, S->x, S->p, S->J))) return st;
  build_L(S);
  /* bordered matrix [L b; c^T 0] */
  for (int j = 0; j < m; j++) {
    memcpy(&S->LU[(size_t)j * m1], &S->L[(size_t)j * m], sizeof(double) * m);
    S->LU[m + (size_t)j * m1] = S->c[j];
  }
  memcpy(&S->LU[(size_t)m * m1], S->b, sizeof(double) * m);
  S->LU[m + (size_t)m * m1] = 0.0;
  if ((st = cont_dense_lu(m1, S->LU, S->ipiv))) return st;
  memset(S->v, 0, sizeof(double) * m1);
  S->v[m] = 1.0;
  if ((st = cont_dense_lu_solve(m1, S->LU, S->ipiv, 0, 1, S->v))) return st;
  if (want_w) {
    memset(S->w, 0, sizeof(double) * m1);
    S->w[m] = 1.0;
    if ((st = cont_dense_lu_solve(m1, S->LU, S->ipiv, 1, 1, S->w))) return st;
  }
  if (S->kind == CONT_CURVE2_HOPF) {
    antisym(n, S->v, S->Vm);
    if (want_w) antisym(n, S->w, S->Wm);
  }
  for (int i = 0; i <= m; i++)
    if (!isfinite(S->v[i]) || (want_w && !isfinite(S->w[i])))
      return CONT_ESING;
  return CONT_SUCCESS;
}

int cont_cd2_H(cont_cd2_sys *S, const double *y, double *h) {
  int st = cont_cd2_factor(S, y, 0);
  if (st) return st;
  if ((st = cont_eval_f(S->E, S->x, S->p, h))) return st;
  h[S->n] = S->v[S->m];
  return CONT_SUCCESS;
}

/* Stencil of a parameter difference (cont_problem.h, parameter domain):
 * dF/dp ~ sum_j wt[j] F(p0 + off[j] h) / (den h).  Central: off (-1, 1),
 * wt (-1, 1), den 2; one-sided (side s = +-1, the central stencil would
 * leave the domain): off (0, s, 2s), wt (-3, 4, -1), den 2s; both O(h^2). */
typedef struct {
  int npt;
  double off[3], wt[3], den;
} jp_stencil;

static jp_stencil param_stencil(const cont_problem *P, int ip, double p0,
                                double h) {
  int side = cont_problem_param_side(P, ip, p0, h);
  jp_stencil c = {2, {-1.0, 1.0, 0.0}, {-1.0, 1.0, 0.0}, 2.0};
  if (side) {
    jp_stencil o = {3, {0.0, side, 2.0 * side}, {-3.0, 4.0, -1.0},
                    2.0 * side};
    return o;
  }
  return c;
}

/* out = J_p U, J_p by the stencil on the problem's Jacobian. */
static int jp_from_jac(cont_cd2_sys *S, int ip, const jp_stencil *c,
                       double h, int ncol, const double *U, double *out) {
  int n = S->n, st = CONT_SUCCESS;
  size_t nn = (size_t)n * n;
  double *Jp = S->Jz, *Jt = S->Jz + nn, p0 = S->p[ip];
  memset(Jp, 0, sizeof(double) * nn);
  for (int j = 0; j < c->npt && !st; j++) {
    S->p[ip] = p0 + c->off[j] * h;
    st = cont_eval_jac(S->E, S->x, S->p, Jt);
    for (size_t k = 0; k < nn && !st; k++) Jp[k] += c->wt[j] * Jt[k];
  }
  S->p[ip] = p0;
  if (st) return st;
  for (size_t k = 0; k < nn; k++) Jp[k] /= c->den * h;
  for (int k = 0; k < ncol; k++) {
    const double *u = &U[(size_t)k * n];
    double *o = &out[(size_t)k * n];
    for (int i = 0; i < n; i++) {
      double s = 0.0;
      for (int j = 0; j < n; j++) s += Jp[i + (size_t)j * n] * u[j];
      o[i] = s;
    }
  }
  return CONT_SUCCESS;
}

/* No Jacobian: d2f/(dp du) = sum_j wt[j] [f(x+du, p_j) - f(x-du, p_j)]
 * / (2 d den h), u normalised, d = jp_step max(1, |x|_inf). */
static int jp_from_f(cont_cd2_sys *S, int ip, const jp_stencil *c, double h,
                     int ncol, const double *U, double *out) {
  int n = S->n, st;
  double *xt = S->s4, *f1 = S->s5, *acc = S->s3, p0 = S->p[ip];
  double d = S->jp_step * scale1(cont_norm_inf(n, S->x));
  for (int k = 0; k < ncol; k++) {
    const double *u = &U[(size_t)k * n];
    double *o = &out[(size_t)k * n], nu = cont_norm2(n, u);
    memset(acc, 0, sizeof(double) * n);
    for (int j = 0; j < c->npt && nu > 0; j++)
      for (int sx = -1; sx <= 1; sx += 2) {
        for (int i = 0; i < n; i++) xt[i] = S->x[i] + sx * d * u[i] / nu;
        S->p[ip] = p0 + c->off[j] * h;
        st = cont_eval_f(S->E, xt, S->p, f1);
        S->p[ip] = p0;
        if (st) return st;
        for (int i = 0; i < n; i++) acc[i] += c->wt[j] * sx * f1[i];
      }
    for (int i = 0; i < n; i++)
      o[i] = nu > 0 ? acc[i] * nu / (2 * d * c->den * h) : 0.0;
  }
  return CONT_SUCCESS;
}

/* J_z u: z < n by the second derivative B(u, e_z); z = n, n+1 (the free
 * parameters) by differences of J (analytic J) or mixed differences of f
 * (no J), step h = jp_step max(1, |p|), error O(h^2): central, or one-sided
 * at an edge of the problem's parameter domain (param_stencil). */
int cont_cd2_jz_apply(cont_cd2_sys *S, int z, int ncol, const double *U, double *out) {
  int n = S->n, st;
  const cont_problem *P = cont_eval_problem(S->E);
  if (z < n) {
    double *e = S->s6;
    memset(e, 0, sizeof(double) * n);
    e[z] = 1.0;
    for (int k = 0; k < ncol; k++)
      if ((st = cont_eval_B(S->E, S->x, S->p, &U[(size_t)k * n], e,
                            &out[(size_t)k * n])))
        return st;
    return CONT_SUCCESS;
  }
  int ip = z == n ? S->ip1 : S->ip2;
  double p0 = S->p[ip], h = S->jp_step * scale1(p0);
  jp_stencil c = param_stencil(P, ip, p0, h);
  if (P->jac || P->jac_sparse) return jp_from_jac(S, ip, &c, h, ncol, U, out);
  return jp_from_f(S, ip, &c, h, ncol, U, out);
}

/* g_derivative for every state z < n into row n of DH (leading dimension
 * n + 1), the same sums in the same order: J_z U_k = B(U_k, e_z) for all z
 * at once per column U_k (fold: U = v, W = w; Hopf: U = Vm, W = Wm), so
 * that the shifted Jacobians of B are shared by the n states. */
static int g_state_derivatives(cont_cd2_sys *S, double *DH) {
  int n = S->n, N = n + 1, st;
  int ncol = S->kind == CONT_CURVE2_FOLD ? 1 : n;
  const double *U = S->kind == CONT_CURVE2_FOLD ? S->v : S->Vm;
  const double *W = S->kind == CONT_CURVE2_FOLD ? S->w : S->Wm;
  double *Bk = S->big; /* n x n scratch (big is free here) */
  for (int z = 0; z < n; z++) DH[n + (size_t)z * N] = 0.0;
  for (int k = 0; k < ncol; k++) {
    const double *Uk = U + (size_t)k * n, *Wk = W + (size_t)k * n;
    if ((st = cont_eval_B_unit_columns(S->E, S->x, S->p, Uk, Bk))) return st;
    for (int z = 0; z < n; z++) {
      double s = DH[n + (size_t)z * N];
      for (int i = 0; i < n; i++) s += Wk[i] * Bk[i + (size_t)z * n];
      DH[n + (size_t)z * N] = s;
    }
  }
  for (int z = 0; z < n; z++) DH[n + (size_t)z * N] = -DH[n + (size_t)z * N];
  return CONT_SUCCESS;
}

/* -w^T L_z v: fold  -w^T J_z v;  Hopf  -<Wm, J_z Vm>_F, since for
 * antisymmetric V, W  W^T (2 A (.) I) V = <W, A V + V A^T>/2 = <W, A V>. */
static int g_derivative(cont_cd2_sys *S, int z, double *gz) {
  int n = S->n, st;
  double *tmp = S->big; /* n x n scratch (big is free here) */
  if (S->kind == CONT_CURVE2_FOLD) {
    if ((st = cont_cd2_jz_apply(S, z, 1, S->v, tmp))) return st;
    *gz = -cont_dot(n, S->w, tmp);
    return CONT_SUCCESS;
  }
  if ((st = cont_cd2_jz_apply(S, z, n, S->Vm, tmp))) return st;
  *gz = -cont_dot(n * n, S->Wm, tmp);
  return CONT_SUCCESS;
}

int cont_cd2_DH(cont_cd2_sys *S, const double *y, double *DH) {
  int n = S->n, N = n + 1, st;
  if ((st = cont_cd2_factor(S, y, 1))) return st;
  for (int j = 0; j < n; j++) {
    memcpy(&DH[(size_t)j * N], &S->J[(size_t)j * n], sizeof(double) * n);
  }
  if ((st = cont_eval_fp(S->E, S->x, S->p, S->ip1, &DH[(size_t)n * N])))
    return st;
  if ((st = cont_eval_fp(S->E, S->x, S->p, S->ip2, &DH[(size_t)(n + 1) * N])))
    return st;
  if ((st = g_state_derivatives(S, DH))) return st;
  for (int z = n; z < n + 2; z++)
    if ((st = g_derivative(S, z, &DH[n + (size_t)z * N]))) return st;
  return CONT_SUCCESS;
}

/* SVD of the r x k matrix A (copied): singular values in sv_s, U, V^T. */
static int svd(cont_cd2_sys *S, int r, int k, const double *A) {
  memcpy(S->sv_a, A, sizeof(double) * (size_t)r * k);
  lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'A', 'A', r, k,
                                        S->sv_a, r, S->sv_s, S->sv_u, r,
                                        S->sv_vt, k, S->sv_work, S->sv_lwork);
  return info == 0 ? CONT_SUCCESS : CONT_ELAPACK;
}

int cont_cd2_kernel(cont_cd2_sys *S, int r, const double *A, double *t) {
  int k = r + 1, st = svd(S, r, k, A);
  if (st) return st;
  for (int j = 0; j < k; j++) t[j] = S->sv_vt[r + (size_t)j * k];
  return CONT_SUCCESS;
}

int cont_cd2_null_vectors(cont_cd2_sys *S, const double *A, double *right,
                     double *left) {
  int n = S->n, st = svd(S, n, n, A);
  if (st) return st;
  for (int j = 0; j < n; j++) {
    right[j] = S->sv_vt[(n - 1) + (size_t)j * n];
    left[j] = S->sv_u[j + (size_t)(n - 1) * n];
  }
  return CONT_SUCCESS;
}

int cont_cd2_borders_from_svd(cont_cd2_sys *S, const double *y) {
  int m = S->m, st;
  cont_cd2_load(S, y);
  if ((st = cont_eval_jac(S->E, S->x, S->p, S->J))) return st;
  build_L(S);
  if ((st = svd(S, m, m, S->L))) return st;
  for (int j = 0; j < m; j++) {
    S->c[j] = S->sv_vt[(m - 1) + (size_t)j * m];
    S->b[j] = S->sv_u[j + (size_t)(m - 1) * m];
  }
  return CONT_SUCCESS;
}

static int unit(int m, const double *src, double *dst) {
  double nr = cont_norm2(m, src);
  if (!(nr > 0) || !isfinite(nr)) return CONT_EINVAL;
  for (int i = 0; i < m; i++) dst[i] = src[i] / nr;
  return CONT_SUCCESS;
}

int cont_cd2_borders_set(cont_cd2_sys *S, const double *bb, const double *cc) {
  int st = unit(S->m, bb, S->b);
  if (!st) st = unit(S->m, cc, S->c);
  return st;
}

void cont_cd2_borders_refresh(cont_cd2_sys *S) {
  /* unit() leaves the old border in place where the new vector is
   * degenerate */
  if (cont_norm2(S->m, S->v) > 0) unit(S->m, S->v, S->c);
  if (cont_norm2(S->m, S->w) > 0) unit(S->m, S->w, S->b);
}
