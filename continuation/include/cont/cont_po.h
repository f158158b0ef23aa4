/* cont/cont_po.h -- periodic orbits of x' = f(x, p) as boundary-value
 * problems, by orthogonal collocation (the method of AUTO-07p; Doedel,
 * Keller & Kernevez, Int. J. Bifurcation Chaos 1 (1991) 493; Ascher &
 * Russell, SIAM Rev. 23 (1981) 238).
 *
 * Time is scaled to s = t / T in [0, 1].  The mesh 0 = s_0 < ... < s_N = 1
 * has N intervals; on interval j the orbit is the polynomial of degree m
 * through its m + 1 nodes s_j + h_j c_l (c_l = l/m, or Chebyshev-Lobatto
 * c_l = (1 - cos(pi l/m))/2), h_j = s_{j+1} - s_j; consecutive intervals
 * share their end node, so the orbit is continuous and has n (N m + 1)
 * nodal values U.  The unknowns are (U, T) and the equations
 *   collocation  sum_l ell_l'(z_i) u_{j,l} / h_j = T f(x_j(z_i), p)
 *                at the m Gauss-Legendre points z_i of every interval,
 *   closure      x(1) - x(0) = shift        (n equations),
 *   phase        int_0^1 (x(s) - xr(s)) . xr'(s) ds = 0  (1 equation),
 * xr the reference orbit (the previous solution; integral phase condition,
 * Doedel et al. eq. 4.11), the integral by the Gauss weights of the Lagrange
 * basis.  shift is the per-coordinate period vector of angle variables (a
 * rotation: theta(T) = theta(0) + shift_theta; zero for a closed orbit).
 * The method converges as h^m in the orbit, h^{2m} at the mesh points and
 * in the period (superconvergence).
 *
 * Mesh adaptation (AUTO's rule): the m-th derivative of the orbit is
 * constant on each interval; its jumps between intervals estimate the
 * (m+1)-th derivative, and the new mesh equidistributes the integral of
 * |x^{(m+1)}|^{1/(m+1)}; the solution is interpolated onto it.
 *
 * Floquet multipliers from the collocation system: on each interval the
 * collocation equations of the variational equation v' = T J(x(s)) v are
 * solved for the interval's last node in terms of its first (condensation
 * of the collocation Jacobian, as AUTO does), which gives the interval's
 * transfer matrix; the monodromy matrix is their product.  When its
 * eigenvalues (LAPACK dgeev) are all real they are recomputed without
 * forming the product, by periodic orthogonal iteration on the factors
 * (periodic Schur form; multipliers = products of the diagonals of the
 * triangular factors), which keeps the trivial multiplier 1 accurate next to
 * an unstable one of size exp(lambda T) (long periods, near homoclinic
 * loops); complex pairs keep the dgeev values.  One multiplier is 1 (the
 * trivial one, along f); cont_po_floquet reports which, and
 * cont_po_floquet_error how far it is from 1.
 *
 * Linear algebra: dense LAPACK LU of the n (N m + 1) + 1 square system.
 * Workspace: everything allocated by cont_po_alloc; nothing afterwards. */
#ifndef CONT_PO_H
#define CONT_PO_H

#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Defaults from cont_po_params_default() in brackets. */
typedef struct {
  int ntst;          /* N, mesh intervals, >= 2 [40] */
  int ncol;          /* m, Gauss points per interval, 1..7 [4] */
  int chebyshev;     /* nodes: 0 equidistant, 1 Chebyshev-Lobatto [0] */
  int newton_maxit;  /* Newton iterations of cont_po_solve [20] */
  double tol_res;    /* converged when |G|_inf <= tol_res ... [1e-10] */
  double tol_step;   /* ... and |d(U,T)|_inf <= tol_step (1 + |U,T|_inf)
                        [1e-10] */
} cont_po_params;

void cont_po_params_default(cont_po_params *par);

/* A read-only view of an orbit (for user test functions and output).
 * Pointers owned by the workspace, valid during the call. */
typedef struct {
  int n, ntst, ncol;
  const double *mesh;   /* N + 1 values s_j */
  const double *u;      /* n (N m + 1) nodal values, node k at u + n k */
  const double *cnodes; /* m + 1 node positions c_l in [0, 1] */
  double T;             /* period */
  const double *p;      /* np parameters */
} cont_po_orbit;

/* x(s), s in [0, 1] (polynomial of the interval containing s) -> x[n]. */
void cont_po_orbit_eval(const cont_po_orbit *o, double s, double *x);
/* min over the orbit of coordinate i, located on each interval by sampling
 * its polynomial and refining the best sample by golden section; smin may be
 * NULL.  Returns the minimum. */
double cont_po_orbit_min(const cont_po_orbit *o, int i, double *smin);
/* max likewise. */
double cont_po_orbit_max(const cont_po_orbit *o, int i, double *smax);
/* int_0^1 |x(s) - c|^2 ds (c = NULL: the orbit's mean), by the Gauss
 * weights. */
double cont_po_orbit_l2dev(const cont_po_orbit *o, const double *c);

typedef struct cont_po cont_po;

/* E borrowed (its problem's f, jac, fp are used); par copied (NULL =
 * defaults).  NULL on bad input. */
cont_po *cont_po_alloc(cont_eval *E, const cont_po_params *par);
void cont_po_free(cont_po *w);

/* Closure shift (n values; NULL = all zero).  Default zero. */
int cont_po_set_shift(cont_po *w, const double *shift);
const double *cont_po_shift(const cont_po *w);

/* Initial orbit from a guess x(s) on the uniform mesh: guess(s, x, user)
 * fills x[n] for s in [0, 1]; T0 > 0 the period guess, p the parameters
 * (np, copied).  The guess also becomes the phase reference. */
typedef int (*cont_po_guess_fn)(double s, double *x, void *user);
int cont_po_init(cont_po *w, cont_po_guess_fn guess, void *user, double T0,
                 const double *p);
/* Initial orbit near a Hopf point: x(s) = x0 + eps (qr cos 2 pi s - qi sin
 * 2 pi s) (the real part of eps q e^{i omega t}), T = 2 pi / omega. */
int cont_po_init_hopf(cont_po *w, const double *x0, const double *p,
                      const double *qr, const double *qi, double omega,
                      double eps);

/* Newton on the collocation system at the current parameters, phase
 * reference = the current orbit; on success the reference is updated to
 * the solution.  CONT_EMAXITER if not converged (the orbit is then left
 * at the last iterate), CONT_ESING, or an evaluation error.  iters may be
 * NULL. */
int cont_po_solve(cont_po *w, int *iters);
/* Residual max-norm |G(U, T)|_inf at the current orbit. */
int cont_po_residual(cont_po *w, double *res);

/* Adapt the mesh to the current orbit (see above) and interpolate it; the
 * reference is reset to the interpolated orbit. */
int cont_po_adapt(cont_po *w);
/* Set a given mesh (N + 1 increasing values from 0 to 1) and interpolate. */
int cont_po_set_mesh(cont_po *w, const double *mesh);

/* Floquet multipliers (n values, LAPACK order) of the current orbit;
 * *itriv (may be NULL) receives the index of the trivial multiplier (the
 * real one nearest 1).  M (n x n, may be NULL) receives the monodromy. */
int cont_po_floquet(cont_po *w, double *re, double *im, int *itriv,
                    double *M);
/* |mu_trivial - 1| of the last cont_po_floquet: the multipliers are only as
 * accurate as this (it is exactly 1 in exact arithmetic); NAN before. */
double cont_po_floquet_error(const cont_po *w);

/* Accessors. */
void cont_po_get_orbit(const cont_po *w, cont_po_orbit *o);
double cont_po_period(const cont_po *w);
const double *cont_po_p(const cont_po *w);   /* np */
double *cont_po_p_mut(cont_po *w);           /* to change a parameter */
int cont_po_dim(const cont_po *w);           /* n */
int cont_po_nnodes(const cont_po *w);        /* N m + 1 */
const cont_po_params *cont_po_get_params(const cont_po *w);
cont_eval *cont_po_eval_ws(const cont_po *w);

#ifdef __cplusplus
}
#endif
#endif
