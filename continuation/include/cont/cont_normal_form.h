/* cont/cont_normal_form.h -- normal-form coefficients of the codimension-one
 * bifurcations of equilibria, from the Jacobian, the critical eigenvectors
 * and the multilinear forms B, C of a cont_eval (exact callbacks, or the
 * finite-difference fallbacks of cont_problem.h).  One implementation, used
 * by the location of special points on equilibrium branches (cont_codim1.h)
 * and along fold and Hopf curves (cont_codim2.h).
 *
 * Notation (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed.,
 * 2004, sec. 3.5 and 5.4; Kuznetsov, SIAM J. Numer. Anal. 36 (1999) 1104,
 * "Numerical normalization techniques for all codim 2 bifurcations of
 * equilibria in ODE's"): A = f_x, <u, v> = conj(u)^T v,
 * B(u, v) = D^2 f(x)[u, v], C(u, v, w) = D^3 f(x)[u, v, w].
 *
 *  - Fold (Kuznetsov sec. 3.3 and 5.4.1: x' = a x^2 on the centre
 *    manifold):  A q = 0, A^T p = 0, <q, q> = 1, <p, q> = 1,
 *        a = <p, B(q, q)> / 2.
 *    a changes sign with q: q is oriented so that its largest-magnitude
 *    entry is positive (cont_nf_orient).
 *  - Hopf (Kuznetsov sec. 3.5 and 5.4.2, the invariant projection form of
 *    the first Lyapunov coefficient): A q = i w q, A^T p = -i w p,
 *    <q, q> = 1, <p, q> = 1,
 *        l1 = Re <p, C(q,q,qbar) - 2 B(q, A^{-1} B(q,qbar))
 *                    + B(qbar, (2 i w - A)^{-1} B(q,q))> / (2 w).
 *    l1 < 0: supercritical (stable cycles), l1 > 0: subcritical; l1 = 0 is
 *    a value (a generalised-Hopf point), not "none".
 *
 * The complex forms are expanded into real evaluations by multilinearity
 * and symmetry (q = a + i b):  B(q, qbar) = B(a,a) + B(b,b) (real),
 * B(q, q) = B(a,a) - B(b,b) + 2 i B(a,b), C(q,q,qbar) = C(a,a,a) + C(a,b,b)
 * + i (C(a,a,b) + C(b,b,b)): 11 evaluations of B and 4 of C per l1. */
#ifndef CONT_NORMAL_FORM_H
#define CONT_NORMAL_FORM_H

#include "cont/cont_problem.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cont_nf cont_nf;

/* Workspace for states of dimension n >= 1 (the dense solves of l1). */
cont_nf *cont_nf_alloc(int n);
void cont_nf_free(cont_nf *w);

/* Orient q in place: its largest-magnitude entry made positive.  Returns
 * the sign applied (+1 or -1). */
double cont_nf_orient(int n, double *q);

/* Normalise a Hopf pair in place: q <- q / |q| (<q, q> = 1) and
 * p <- p / conj(<p, q>) (<p, q> = 1).  CONT_ESING if q = 0 or
 * |<p, q>| <= 1e-14 |p| |q| (left and right vectors orthogonal: the
 * Bogdanov-Takens limit w -> 0). */
int cont_nf_hopf_normalise(int n, double *qr, double *qi, double *pr,
                           double *pi);

/* Fold coefficient a = <p, B(q, q)> / (2 <p, q>) at (x, par): q unit and
 * oriented (cont_nf_orient), p the left null vector at any scale.  Bqq (n)
 * receives B(q, q).  CONT_ESING if |<p, q>| <= 1e-12 |p| (a Bogdanov-Takens
 * point: no fold coefficient), else the status of the B evaluation or
 * CONT_EFAILED if a is not finite. */
int cont_nf_fold_a(cont_eval *E, const double *x, const double *par,
                   const double *q, const double *p, double *Bqq, double *a);

/* First Lyapunov coefficient l1 (above) at (x, par): J (n x n,
 * column-major) = f_x there, omega > 0, q = qr + i qi and p = pr + i pi
 * normalised (cont_nf_hopf_normalise).  CONT_ESING if J or 2 i w - J is
 * singular, the status of a B or C evaluation, or CONT_EFAILED if l1 is
 * not finite (*l1 is NAN unless CONT_SUCCESS). */
int cont_nf_hopf_l1(cont_nf *w, cont_eval *E, const double *x,
                    const double *par, const double *J, double omega,
                    const double *qr, const double *qi, const double *pr,
                    const double *pi, double *l1);

#ifdef __cplusplus
}
#endif
#endif
