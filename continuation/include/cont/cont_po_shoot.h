/* cont/cont_po_shoot.h -- periodic orbits by multiple shooting on the
 * variational equations: the independent second method beside collocation
 * (cont_po.h), and the engine's own ODE integrator.
 *
 * Integrator: explicit Runge-Kutta Dormand-Prince 5(4) (Dormand & Prince,
 * J. Comput. Appl. Math. 6 (1980) 19; Hairer, Norsett & Wanner, Solving
 * ODEs I, table II.5.2) with local extrapolation and the step controller
 * h_new = h min(5, max(0.2, 0.9 err^{-1/5})), err the RMS of the local error
 * estimate scaled by atol + rtol |y|.  With the variational equations the
 * state is (x, Phi), Phi' = J(x) Phi, Phi(0) = I, and Phi enters the error
 * norm, so the monodromy is as accurate as the orbit.
 *
 * Shooting: the period T is split into M equal segments; the unknowns are
 * the segment starts x_0 .. x_{M-1} and T, the equations
 *   phi(x_i, T/M) - x_{i+1} = 0 (i < M - 1),  phi(x_{M-1}, T/M) - x_0 = shift,
 *   f(xr, p) . (x_0 - xr) = 0     (Poincare section through the guess xr),
 * solved by Newton with the exact Jacobian [Phi_i, -I, f(phi_i)/M] (dense
 * LAPACK LU).  Floquet multipliers: eigenvalues of Phi_{M-1} ... Phi_0.
 * Everything is allocated by _alloc. */
#ifndef CONT_PO_SHOOT_H
#define CONT_PO_SHOOT_H

#include "cont/cont_po.h"
#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Defaults from cont_ode_params_default() in brackets. */
typedef struct {
  double rtol;       /* [1e-11] */
  double atol;       /* [1e-12] */
  double h0;         /* first step; 0 = 1e-3 of the span [0] */
  double hmin;       /* relative to the span: below this the run fails
                        (CONT_ESTEP) [1e-14] */
  long max_steps;    /* per call [1000000] */
} cont_ode_params;

void cont_ode_params_default(cont_ode_params *par);

typedef struct cont_ode cont_ode;

cont_ode *cont_ode_alloc(cont_eval *E, const cont_ode_params *par);
void cont_ode_free(cont_ode *o);

/* Integrate x' = f(x, p) from x (n, overwritten with x(t)) over the time
 * span t (any sign); Phi (n x n, NULL = no variational equations) receives
 * dx(t)/dx(0).  CONT_ESTEP (step below hmin), CONT_EMAXITER (max_steps),
 * or an evaluation error. */
int cont_ode_flow(cont_ode *o, double *x, const double *p, double t,
                  double *Phi);
long cont_ode_nsteps(const cont_ode *o);  /* accepted steps of the last call */

/* Initial collocation orbit by integration: the nodes of w's current mesh
 * are filled with the trajectory from x0 over [0, T] (T > 0) at p; the
 * trajectory becomes the phase reference. */
int cont_po_init_flow(cont_po *w, cont_ode *o, const double *x0, double T,
                      const double *p);

/* Defaults from cont_po_shoot_params_default() in brackets. */
typedef struct {
  int nseg;             /* M segments [4] */
  cont_ode_params ode;  /* segment integration */
  int newton_maxit;     /* [20] */
  double tol_res;       /* |residual|_inf [1e-10] */
  double tol_step;      /* |dX|_inf <= tol_step (1 + |X|_inf) [1e-10] */
} cont_po_shoot_params;

void cont_po_shoot_params_default(cont_po_shoot_params *par);

typedef struct cont_po_shoot cont_po_shoot;

cont_po_shoot *cont_po_shoot_alloc(cont_eval *E, const cont_po_shoot_params *par);
void cont_po_shoot_free(cont_po_shoot *s);
int cont_po_shoot_set_shift(cont_po_shoot *s, const double *shift); /* n or NULL */

/* Newton from the guess x0 (n) on the orbit, period T0, parameters p (np,
 * copied); x0 is also the section point xr.  iters may be NULL. */
int cont_po_shoot_solve(cont_po_shoot *s, const double *x0, double T0,
                        const double *p, int *iters);
const double *cont_po_shoot_x0(const cont_po_shoot *s);  /* n */
double cont_po_shoot_period(const cont_po_shoot *s);
/* Multipliers of the last solution (n, LAPACK order); *itriv as in
 * cont_po_floquet; M (n x n, may be NULL) the monodromy. */
int cont_po_shoot_floquet(cont_po_shoot *s, double *re, double *im,
                          int *itriv, double *M);

#ifdef __cplusplus
}
#endif
#endif
