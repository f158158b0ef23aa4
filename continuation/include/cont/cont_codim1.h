/* cont/cont_codim1.h -- codimension-one bifurcations of equilibria:
 * test functions, polishing on augmented systems, normal-form coefficients
 * and the branching direction at a branch point.
 *
 *  - Hopf test: det(2J (.) I), the bialternate product (Kuznetsov, Elements
 *    of Applied Bifurcation Theory, 3rd ed., sec. 10.2.2), whose eigenvalues
 *    are lambda_i + lambda_j (i < j): zero at a Hopf point and at a neutral
 *    saddle (lambda, -lambda real).  For n = 2 it is tr J.  Above
 *    bialt_max_n the same determinant is formed as prod_{i<j}(lambda_i +
 *    lambda_j) from the dgeev eigenvalues.
 *  - Fold polish: Newton on (x, p_k) for  f = 0,  g = 0,  g from the
 *    minimally augmented system [J b; c^T 0][v; g] = [0; 1] (Kuznetsov sec.
 *    10.2.1), grad g = -w^T J_z v with [J^T c; b^T 0][w; h] = [0; 1], the
 *    derivative J_z v by central differences of J along v; borders refreshed
 *    (b = w, c = v) every iteration.  Dense or sparse (cont_sparse.h).
 *  - Hopf polish (dense): Newton on (x, p_k) for  f = 0,  psi = 0,  psi =
 *    the bialternate determinant above (scaled by |J|_inf^m, m = n(n-1)/2,
 *    fixed at the first iterate), grad psi by central differences.
 *  - First Lyapunov coefficient l1 and fold coefficient a: the formulas of
 *    cont/cont_normal_form.h (Kuznetsov normalisation <q,q> = 1,
 *    <p,q> = 1; a with q oriented so that its largest-magnitude entry is
 *    positive), on the eigenvectors of dgeev (Hopf) and on the null vectors
 *    of the minimally augmented system (fold).
 *  - Branch direction at a branch point (Kuznetsov sec. 10.2.3 / Keller):
 *    with DH = [J f_p] of rank n-1, null space span{phi1 = known tangent,
 *    phi2}, left null vector psi, the algebraic branching equation
 *    psi . D2H(a phi1 + b phi2, same) = 0 is solved for the root other than
 *    the known tangent (dense, SVD of DH; D2H by central differences of f).
 *  - Branch-point polish (dense): Newton on the regular (2n+2)-system in
 *    z = (x, p_k, mu, psi) (Govaerts, Numerical Methods for Bifurcations of
 *    Dynamical Equilibria, 2000, sec. 4.3; the BP system of MatCont)
 *        f(x, p) + mu psi = 0,   J^T psi = 0,   f_p^T psi = 0,
 *        (psi^T psi - 1)/2 = 0,
 *    mu an unfolding parameter (0 at the solution: f = 0 there), psi the
 *    left null vector of DH = [J f_p], started from the SVD of DH.  The
 *    system is regular at a simple branch point (two branches crossing
 *    transversally: the branching equation has distinct real roots), unlike
 *    the bordered determinant, which changes sign there but is no equation
 *    to polish on.  The Hessian block d(DH^T psi)/d(x, p_k) by central
 *    differences of J and f_p (step grad_step); tolerances polish_tol_res
 *    (|f|_inf) and polish_tol (|dz|_inf <= tol (1 + |(x, p_k)|_inf)).
 * B, C, J, f_p come from cont_eval (exact if the problem supplies them,
 * finite differences otherwise). */
#ifndef CONT_CODIM1_H
#define CONT_CODIM1_H

#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int bialt_max_n;     /* bialternate matrix up to this n, else eigenvalue
                          product [30] */
  double polish_tol;   /* step test |dz|_inf <= tol (1 + |z|_inf) [1e-10] */
  int polish_maxit;    /* [20] */
  double grad_step;    /* central-difference step of grad psi, relative to
                          max(1, |z_k|) [1e-5] */
  double jdir_step;    /* step eps of (J(x + eps v) - J(x - eps v)) / 2 eps,
                          |v| = 1, relative to max(1, |x|_inf) [1e-5] */
  double d2_step;      /* step of D2H in the branching equation [1e-4] */
  double omega_min;    /* Hopf candidates need w > omega_min max(1, |J|_inf)
                          [1e-8] */
  double polish_tol_res; /* residual test |f|_inf <= polish_tol_res, absolute,
                          in the units of f (raise it for badly scaled f
                          whose rounding floor is above it) [1e-10] */
  int sparse_band_max; /* sparse problems: band path of the LU for banded
                          J (cont_splu_params.band_max) [32]; 0 = UMFPACK */
} cont_codim1_params;

void cont_codim1_params_default(cont_codim1_params *par);

typedef struct cont_codim1 cont_codim1;

/* E borrowed; par copied (NULL = defaults).  Dense work arrays are only
 * allocated for dense problems; on a sparse problem the dense-only calls
 * (Hopf test/polish, l1, branch direction, branch-point polish) return
 * CONT_EINVAL. */
cont_codim1 *cont_codim1_alloc(cont_eval *E, const cont_codim1_params *par);
void cont_codim1_free(cont_codim1 *w);

/* det(2J (.) I) as sign (+1, -1, 0) and log|det| for the n x n matrix J
 * (n >= 2).  Chooses the bialternate matrix or the eigenvalue product by
 * bialt_max_n; force = 1 / 2 forces matrix / eigenvalue product (for
 * cross-checks), 0 = automatic. */
int cont_hopf_testfn(cont_codim1 *w, const double *J, int force, double *sign,
                     double *logabs);

/* Fill the m x m bialternate product 2A (.) I, m = n(n-1)/2, rows/columns
 * indexed by pairs (p, q), p > q, at p(p-1)/2 + q (0-based). */
void cont_bialternate(int n, const double *A, double *P);

/* Polish a fold (x, p in/out; p[k] is the free parameter) from a located
 * approximation; v0 (n) approximates the null vector of J (e.g. the state
 * part of the branch tangent).  iters may be NULL. */
int cont_fold_polish(cont_codim1 *w, int k, double *x, double *p,
                     const double *v0, int *iters);
/* Polish a branch point (dense; see above) located near (x, p) on an
 * equilibrium curve in (x, p_k).  x, p are overwritten only on success
 * (else left as given).  CONT_EMAXITER if Newton does not converge in
 * polish_maxit iterations, CONT_ESING if the system is singular (a
 * degenerate branch point), CONT_EINVAL on a sparse problem.  iters may be
 * NULL. */
int cont_bp_polish(cont_codim1 *w, int k, double *x, double *p, int *iters);
/* Polish a Hopf point (dense). */
int cont_hopf_polish(cont_codim1 *w, int k, double *x, double *p, int *iters);

/* omega and l1 at a Hopf point (dense).  omega_hint > 0 selects the
 * eigenvalue nearest i omega_hint, else the complex pair with the smallest
 * |Re lambda|.  CONT_EFAILED if there is no complex pair.  omega is set as
 * soon as the pair is found: when a later stage fails (an evaluation of B
 * or C, a singular solve, l1 not finite) omega stays valid and l1 = NAN. */
int cont_hopf_l1(cont_codim1 *w, const double *x, const double *p,
                 double omega_hint, double *omega, double *l1);

/* Fold coefficient a (see above); v0 approximates the null vector, or is
 * NULL: then the start vector is computed (dense: right singular vector of
 * the smallest singular value of J; sparse: a fixed generic vector and one
 * more bordered pass).  q, pv (n each, may be NULL) receive the normalised
 * null vectors. */
int cont_fold_coefficient(cont_codim1 *w, const double *x, const double *p,
                          const double *v0, double *a, double *q, double *pv);

/* Direction d (n+1, unit) of the other branch through the branch point
 * (x, p) of the equilibrium curve in (x, p_k) whose known unit tangent is t
 * (n+1).  CONT_EFAILED if the branching equation has no real root. */
int cont_bp_direction(cont_codim1 *w, int k, const double *x, const double *p,
                      const double *t, double *d);

#ifdef __cplusplus
}
#endif
#endif
