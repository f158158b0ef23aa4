/* cont_po_impl.h -- private: the collocation workspace and its defining
 * system, shared by cont_po_colloc.c (orbits at fixed parameters),
 * cont_po_branch.c (cycle continuation) and cont_po_event.c (event curves).
 *
 * Unknown vector layout: U (n (N m + 1) nodal values, node k at n k), T,
 * then the free parameters.  Equation layout: collocation n N m rows
 * (interval j, Gauss point i, component r at n (j m + i) + r), closure n
 * rows, phase 1 row; neq = n (N m + 1) + 1 in all. */
#ifndef CONT_PO_IMPL_H
#define CONT_PO_IMPL_H

#include "cont/cont_eig.h"
#include "cont/cont_po.h"

/* pi (M_PI is not ISO C). */
#define CONT_PO_PI 3.14159265358979323846

struct cont_po {
  cont_eval *E;
  cont_po_params par;
  int n, np, N, m, nu, neq; /* nu = n (N m + 1) */
  double *mesh, *mesh_old, *mesh_new; /* N + 1 */
  double *c, *z, *gw;       /* nodes (m+1), Gauss points and weights (m) */
  double *L, *D;            /* ell_l(z_i), ell_l'(z_i) at [i + m l] */
  double *lead;             /* m! / prod_{k != l}(c_l - c_k): m-th derivative */
  double *nodew;            /* phase quadrature weight of each node (N m + 1) */
  double *u, *uref, *dref, *u_old; /* nu each; dref = f(uref, p) */
  double T;
  double *p, *shift;        /* np, n */
  /* scratch */
  double *A;                /* (neq + 1) x (neq + 3) */
  int *ipiv;                /* neq + 1 */
  double *G, *dx;           /* neq + 1 */
  double *x, *fx, *J, *fp;  /* n, n, n*n, n */
  double *blk, *rhs;        /* (m n)^2, m n x n: interval condensation */
  double *Mj, *Mprod, *Mtmp;/* n x n */
  double *Mall;             /* N x (n x n): the interval transfer matrices */
  double *Qa, *Qb, *rlog;   /* n x n, n x n, n: periodic orthogonal iteration */
  double floq_err;          /* |trivial multiplier - 1| of the last cont_po_floquet */
  double *rho, *cum;        /* N + 1: adaptation */
  double *fall, *Jall, *fpall; /* f, J, f_p (2 parameters) at the N m points */
  cont_eig *eig;
};

/* G(u, T, p) -> G[neq], phase against w->uref / w->dref. */
int cont_po_sys_residual(cont_po *w, const double *u, double T,
                         const double *p, double *G);
/* DG at (u, T, p): rows 0..neq-1 of the column-major matrix DH with leading
 * dimension ld: columns U (nu), T, then d/dp_{kfree[f]} for f < nfree. */
int cont_po_sys_jacobian(cont_po *w, const double *u, double T,
                         const double *p, int nfree, const int *kfree,
                         double *DH, int ld);
/* Phase reference := (u, p). */
int cont_po_sys_set_ref(cont_po *w, const double *u, const double *p);
/* Interpolate the orbit u (on mesh_from) at the nodes of mesh_to into out. */
void cont_po_sys_interp(const cont_po *w, const double *mesh_from,
                        const double *u, const double *mesh_to, double *out);
/* The adapted mesh for orbit u (into mesh_new, N + 1). */
void cont_po_sys_adapted_mesh(cont_po *w, const double *u, double *mesh_new);

/* Sparse path: entries of the pattern and the CSC Jacobian of the branch
 * unknowns (U scaled by 1/scale, T, then p_k when nfree = 2, plus an event
 * row of zeros for nfree = 2) with the last free parameter in bcol
 * (cont_po_sparse.c). */
int cont_po_sys_nnz(const cont_po *w, int nfree);
int cont_po_sys_jacobian_csc(cont_po *w, const double *u, double T, const double *p,
                             int nfree, const int *kfree, double scale, cont_csc *A,
                             double *bcol);
/* Node quadrature weights for the current mesh. */
void cont_po_sys_node_weights(cont_po *w);
/* Basis helpers (cont_po_basis.c). */
void cont_po_gauss(int m, double *z, double *gw);
void cont_po_lagrange(int m, const double *c, double tau, double *val);
void cont_po_lagrange_deriv(int m, const double *c, double tau, double *der);
/* C = A B, n x n column-major (C distinct from A and B). */
void cont_po_matmul(int n, const double *A, const double *B, double *C);
/* Index of the trivial multiplier (real, nearest 1). */
int cont_po_trivial_index(int n, const double *re, const double *im);

#endif
