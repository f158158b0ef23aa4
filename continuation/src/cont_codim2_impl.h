/* cont_codim2_impl.h -- private: the minimally augmented defining systems of
 * fold and Hopf curves shared by cont_fold_curve.c, cont_hopf_curve.c and
 * cont_codim2.c (not installed, not part of the public API).
 *
 * Unknowns y = (x[0..n-1], p[ip1], p[ip2]) in R^{n+2}; equations
 * H(y) = (f(x, p), g(x, p)) in R^{n+1}, where g is the last component of the
 * solution of the bordered system (Govaerts, Numerical Methods for
 * Bifurcations of Dynamical Equilibria, SIAM 2000, ch. 4; Kuznetsov,
 * Elements of Applied Bifurcation Theory, 3rd ed., sec. 10.2.2)
 *
 *     [ L    b ] [ v ]   [ 0 ]          [ L^T  c ] [ w ]   [ 0 ]
 *     [ c^T  0 ] [ g ] = [ 1 ],         [ b^T  0 ] [ h ] = [ 1 ]   (h = g),
 *
 * with L = J = f_x (fold, size m = n) or L = 2 J (.) I, the bialternate
 * product (Hopf, size m = n(n-1)/2), whose determinant vanishes exactly when
 * J has two eigenvalues with lambda_i + lambda_j = 0 (Hopf: +-i omega, or a
 * neutral saddle: +-k).  g = 0 iff L is singular, for any borders that keep
 * the bordered matrix regular, so refreshing b, c changes the
 * parametrisation of g but not the curve.  Derivatives by the adjoint
 * formula g_z = -w^T L_z v. */
#ifndef CONT_CODIM2_IMPL_H
#define CONT_CODIM2_IMPL_H

#include "cont/cont_codim2.h"
#include "cont/cont_normal_form.h"
#include "cont/cont_problem.h"

typedef struct {
  int kind;          /* CONT_CURVE2_FOLD or CONT_CURVE2_HOPF */
  int n, np, m;      /* state size, parameters, size of L */
  int ip1, ip2;      /* the two free parameters */
  double jp_step;    /* relative step for J_p by central differences */
  cont_eval *E;      /* f, J, f_p, B, C with finite-difference fallbacks */
  double *x, *p;     /* current point (n) and full parameter vector (np) */
  double *J;         /* n x n Jacobian at (x, p) */
  double *Jz;        /* n x n scratch: J_z by central differences */
  double *L;         /* m x m: J or 2 J (.) I */
  double *LU;        /* (m+1) x (m+1) bordered matrix, then its LU */
  int *ipiv;         /* m+1 */
  double *b, *c;     /* borders, m each (unit vectors) */
  double *v, *w;     /* m+1: right / left solutions; v[m] = w[m] = g */
  double *Vm, *Wm;   /* n x n antisymmetric images of v, w (Hopf) */
  double *s1, *s2, *s3, *s4, *s5, *s6; /* n scratch vectors */
  double *big;       /* (2n)^2 scratch */
  int *ipiv2;        /* 2n */
  double *rhs2;      /* 2n */
  /* SVD scratch for initial borders and start tangents: sizes up to
   * q = max(m, n+2) */
  int q;
  double *sv_a, *sv_u, *sv_vt, *sv_s, *sv_work;
  int sv_lwork;
  cont_nf *nf;       /* normal-form coefficients (cont_normal_form.h) */
} cont_cd2_sys;

int cont_cd2_sys_init(cont_cd2_sys *S, const cont_problem *P, const cont_fd_params *fd,
                 int kind, int ip1, int ip2, double jp_step);
void cont_cd2_sys_free(cont_cd2_sys *S);

/* Copy y into S->x and the free entries of S->p. */
void cont_cd2_load(cont_cd2_sys *S, const double *y);
/* Load y, evaluate J, build L and factor the bordered matrix; solve for v
 * (and, if want_w, w).  On success S->v[m] = g(y). */
int cont_cd2_factor(cont_cd2_sys *S, const double *y, int want_w);
/* H(y) (n+1) and DH(y) ((n+1) x (n+2), column-major). */
int cont_cd2_H(cont_cd2_sys *S, const double *y, double *h);
int cont_cd2_DH(cont_cd2_sys *S, const double *y, double *DH);
/* Borders from the smallest singular vectors of L at y (start points). */
int cont_cd2_borders_from_svd(cont_cd2_sys *S, const double *y);
/* Borders from given vectors (m each), normalised. */
int cont_cd2_borders_set(cont_cd2_sys *S, const double *bb, const double *cc);
/* Refresh borders to the current v, w (after cont_cd2_factor(.., 1)). */
void cont_cd2_borders_refresh(cont_cd2_sys *S);
/* Unit kernel vector of an r x (r+1) matrix A (column-major), by SVD. */
int cont_cd2_kernel(cont_cd2_sys *S, int r, const double *A, double *t);
/* Smallest right/left singular vectors of the n x n matrix A. */
int cont_cd2_null_vectors(cont_cd2_sys *S, const double *A, double *right,
                     double *left);

/* J_z u for z = state index k < n (d/dx_k) or parameter column k = n, n+1,
 * applied to the columns of U (n x ncol) -> out (n x ncol). */
int cont_cd2_jz_apply(cont_cd2_sys *S, int z, int ncol, const double *U, double *out);

/* ---- fold quantities (after cont_cd2_factor(S, y, 1) with kind FOLD) ---- */
/* Test functions: bt = <w,v>/(|w||v|), cusp = w^T B(v,v)/(|w||v|^2), and
 * the fold coefficient a of cont_normal_form.h (NaN when <p,q> ~ 0). */
int cont_cd2_fold_tests(cont_cd2_sys *S, double *bt, double *cusp, double *a);
/* Cusp coefficient c = <p, C(q,q,q) + 3 B(q,h2)>/6 (Kuznetsov sec. 8.2). */
int cont_cd2_cusp_coef(cont_cd2_sys *S, double *c);

/* ---- Hopf quantities (after cont_cd2_factor(S, y, 1) with kind HOPF) ---- */
/* kappa = det of J restricted to the invariant plane of the eigenvalue pair
 * with lambda_i + lambda_j = 0 (omega^2 for a Hopf point, -k^2 for a
 * neutral saddle).  Q (n x 2) receives an orthonormal basis of the plane
 * and R (2 x 2) = Q^T J Q. */
int cont_cd2_hopf_kappa(cont_cd2_sys *S, double *kappa, double *Q, double *R);
/* omega = sqrt(kappa) and l1 (cont_normal_form.h) at a Hopf point
 * (kappa > 0).  CONT_ESING where J is singular or <p, q> ~ 0 (BT). */
int cont_cd2_hopf_l1(cont_cd2_sys *S, double kappa, const double *Q, const double *R,
                double *omega, double *l1);

/* ---- BT normal form at (x, p) = S->x, S->p (J already in S->J) ---- */
/* a = <p1, B(q0,q0)>/2, b = <p0, B(q0,q0)> + <p1, B(q0,q1)> with |q0| = 1
 * (Kuznetsov sec. 8.4); also returns q0 (n). */
int cont_cd2_bt_coefs(cont_cd2_sys *S, double *a, double *b, double *q0);

#endif
