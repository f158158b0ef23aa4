/* engine_ode.c -- a two-variable ODE analysed with the cont_ engine.
 *
 *   x' = x (mu - x^3/3 + nu x) - y,      y' = gamma (x - y),   gamma = 0.35
 *
 * Equilibria: x = y = 0 for every mu, and y = x with mu = 1 + x^3/3 - nu x.
 * Closed forms (README.md): on x = 0 a Hopf point at mu = gamma and a branch
 * point at mu = 1; on the other branch folds at x = +-sqrt(nu),
 * mu = 1 -+ (2/3) nu^(3/2), and a Hopf point where x (x^2 - nu) = 1 - gamma;
 * omega = sqrt(gamma (1 - gamma)) at both Hopf points.
 * Usage: engine_ode [OUTDIR]   (writes OUTDIR/*.tsv, default ".") */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cont/cont_codim2.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_io.h"
#include "cont/cont_po_branch.h"
#include "cont/cont_status.h"

enum { MU, NU };                       /* parameter indices */
static const double gamma_ = 0.35;

static int f(const double *x, const double *p, double *fx, void *user) {
  fx[0] = x[0] * (p[MU] - x[0] * x[0] * x[0] / 3 + p[NU] * x[0]) - x[1];
  fx[1] = gamma_ * (x[0] - x[1]);
  return 0;
}
/* Optional: with jac = NULL the engine uses finite differences of f. */
static int jac(const double *x, const double *p, double *J, void *user) {
  J[0] = p[MU] - 4 * x[0] * x[0] * x[0] / 3 + 2 * p[NU] * x[0]; /* df0/dx */
  J[1] = gamma_;                       /* df1/dx   (column-major) */
  J[2] = -1;                           /* df0/dy */
  J[3] = -gamma_;                      /* df1/dy */
  return 0;
}

static const char *xn[] = {"x", "y"}, *pn[] = {"mu", "nu"};
static const char *dir = ".";

static FILE *out(const char *name, const char *suffix) {   /* DIR/name[suffix].tsv */
  char path[4096];
  snprintf(path, sizeof path, "%s/%s%s.tsv", dir, name, suffix);
  return fopen(path, "w");
}
static void save(const char *name, const cont_eq *b) {
  FILE *fp, *sp;
  cont_eq_write_branch(fp = out(name, ""), b, xn, pn);
  cont_eq_write_special(sp = out(name, "_special"), b, xn, pn, 2);
  fclose(fp), fclose(sp);
}
/* First special point of the given type on b, -1 if none. */
static int find(const cont_eq *b, int type, cont_eq_special *sp) {
  for (int s = 0; s < cont_eq_nspecial(b); s++)
    if (cont_eq_get_special(b, s, sp) == CONT_SUCCESS && sp->type == type) return s;
  return -1;
}

int main(int argc, char **argv) {
  if (argc > 1) dir = argv[1];
  cont_problem P = {.n = 2, .np = 2, .f = f, .jac = jac};
  cont_eval *E = cont_eval_alloc(&P, NULL);

  /* 1. Equilibria at mu = 0.5 by Newton from a few guesses, with stability. */
  double p[2] = {0.5, 1.3}, last = NAN;
  cont_eig *eig = cont_eig_alloc(2, 0);
  for (double guess = -3; guess <= 3; guess += 0.5) {
    double x[2] = {guess, guess}, J[4], re[2], im[2];
    if (cont_newton_solve(E, x, p, NULL, NULL) || fabs(x[0] - last) < 1e-8) continue;
    cont_eval_jac(E, x, p, J);
    cont_eig_dense(eig, J, re, im);
    printf("equilibrium mu=%g x=%.12g eigenvalues %.6g%+.6gi %.6g%+.6gi %s\n", p[MU],
           last = x[0], re[0], im[0], re[1], im[1],
           cont_eig_count_unstable(2, re, im, NULL) ? "unstable" : "stable");
  }
  cont_eig_free(eig);

  /* 2. The branch x = 0 in mu: a Hopf point and a branch point. */
  cont_eq *b0 = cont_eq_alloc(E, MU, NULL), *b1 = cont_eq_alloc(E, MU, NULL);
  double x0[2] = {0, 0}, p0[2] = {-0.2, 1.3}, d[3], lpx[2], lpp[2];
  cont_eq_set_pbox(b0, -0.2, 2.5), cont_eq_set_pbox(b1, -0.2, 2.5);
  int st = cont_eq_run(b0, x0, p0, +1.0);
  save("trivial", b0);
  printf("trivial branch: %s, %d rows\n", cont_strerror(st), cont_eq_nrows(b0));

  /* 3. Branch switch at the BP, both ways along the other branch. */
  cont_eq_special bp, lp;
  int s = find(b0, CONT_SP_BP, &bp);
  for (int side = 0; s >= 0 && side < 2; side++) {
    cont_eq_switch_direction(b0, s, d);
    for (int i = 0; side && i < 3; i++) d[i] = -d[i];
    st = cont_eq_set_along(b1, bp.x, bp.p, d, 1e-2);
    while (st == CONT_SUCCESS && cont_eq_test(b1) == CONT_CONTINUE) st = cont_eq_iterate(b1);
    save(side ? "switched_minus" : "switched_plus", b1);
    printf("switched branch %d: %s, %d rows\n", side, cont_strerror(st), cont_eq_nrows(b1));
    if (side == 0 && find(b1, CONT_SP_FOLD, &lp) >= 0)   /* b1 is reused: copy */
      memcpy(lpx, lp.x, sizeof lpx), memcpy(lpp, lp.p, sizeof lpp);
  }

  /* 4. The fold curve through that LP in (nu, mu), both directions. */
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, NU, MU, NULL);
  cont_curve2_set_box(W, P.n, 0.2, 2.5);       /* y = (x, y, nu, mu): nu in box */
  for (int direction = -1; direction <= 1; direction += 2) {
    st = cont_curve2_run(W, lpx, lpp, NULL, direction);
    FILE *fp = out(direction > 0 ? "fold_curve_up" : "fold_curve_down", "");
    cont_curve2_write_tsv(fp, W, xn, pn), fclose(fp);
    printf("fold curve %+d: %s, %d points\n", direction, cont_strerror(st), cont_curve2_npoints(W));
  }

  /* 5. Periodic orbits born at the Hopf point of x = 0 (cont/cont_po_branch.h). */
  cont_eq_special hb;
  cont_po_branch_params pbp;
  cont_po_branch_params_default(&pbp);
  pbp.tmax = 60;                       /* stop as the period grows (homoclinic) */
  cont_po *po = cont_po_alloc(E, NULL);
  cont_po_branch *pb = cont_po_branch_alloc(po, MU, 0, NULL, NULL, &pbp);
  cont_po_branch_set_pbox(pb, -0.2, 2.5);
  double qr[2], qi[2], omega;
  st = find(b0, CONT_SP_HOPF, &hb) < 0 ? CONT_EINVAL
       : cont_po_hopf_vector(E, hb.x, hb.p, hb.omega, qr, qi, &omega);
  if (st == CONT_SUCCESS) st = cont_po_branch_set_hopf(pb, hb.x, hb.p, omega, qr, qi);
  if (st == CONT_SUCCESS) st = cont_po_branch_run(pb);
  FILE *fp, *sp;
  cont_po_write_branch(fp = out("orbits", ""), pb, xn, pn);
  cont_po_write_special(sp = out("orbits", "_special"), pb, pn);
  fclose(fp), fclose(sp);
  printf("periodic orbits: %s, %d rows\n", cont_strerror(st), cont_po_branch_nrows(pb));
  cont_po_branch_free(pb), cont_po_free(po), cont_curve2_free(W);
  cont_eq_free(b1), cont_eq_free(b0), cont_eval_free(E);
  return 0;
}
