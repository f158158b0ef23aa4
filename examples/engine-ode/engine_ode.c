/* engine_ode.c -- x' = x (mu - x^3/3 + nu x) - y,  y' = gamma (x - y),  gamma = 0.35,
 * analysed with the cont_ engine alone.  Closed forms (README.md): on x = 0 a Hopf point
 * at mu = gamma and a branch point at mu = 1; on y = x (mu = 1 + x^3/3 - nu x) folds at
 * x = +-sqrt(nu) and a Hopf point where x (x^2 - nu) = 1 - gamma; omega = sqrt(gamma (1 -
 * gamma)).  Usage: engine_ode [OUTDIR]   (writes OUTDIR/ *.tsv, default ".") */
#include <math.h>
#include <stdio.h>

#include "cont/cont_codim2.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_io.h"
#include "cont/cont_po_branch.h"
#include "cont/cont_status.h"

enum { MU, NU };                                      /* parameter indices */
static const double g = 0.35;                         /* gamma */
static const char *xn[] = {"x", "y"}, *pn[] = {"mu", "nu"}, *dir = ".";

static int f(const double *x, const double *p, double *fx, void *user) {
  fx[0] = x[0] * (p[MU] - x[0] * x[0] * x[0] / 3 + p[NU] * x[0]) - x[1];
  fx[1] = g * (x[0] - x[1]);
  return 0;                                           /* > 0: outside the domain, < 0: fatal */
}
static int jac(const double *x, const double *p, double *J, void *user) { /* optional */
  J[0] = p[MU] - 4 * x[0] * x[0] * x[0] / 3 + 2 * p[NU] * x[0], J[1] = g, J[2] = -1, J[3] = -g;
  return 0;                                           /* column-major: J[i + 2 j] = df_i/dx_j */
}
static FILE *out(const char *name, const char *suffix) { /* DIR/name+suffix.tsv */
  char path[4096];
  snprintf(path, sizeof path, "%s/%s%s.tsv", dir, name, suffix);
  return fopen(path, "w");
}
static void save(const char *name, const cont_eq *b, int st) {
  FILE *fp = out(name, ""), *fs = out(name, "_special");
  cont_eq_write_branch(fp, b, xn, pn), cont_eq_write_special(fs, b, xn, pn, 2);
  fclose(fp), fclose(fs);
  printf("%s: %s, %d rows\n", name, cont_strerror(st), cont_eq_nrows(b));
}
static int find(const cont_eq *b, int type, cont_eq_special *sp) { /* first of type, or -1 */
  for (int s = 0; s < cont_eq_nspecial(b); s++)
    if (cont_eq_get_special(b, s, sp) == CONT_SUCCESS && sp->type == type) return s;
  return -1;
}

int main(int argc, char **argv) {
  if (argc > 1) dir = argv[1];
  cont_problem P = {.n = 2, .np = 2, .f = f, .jac = jac};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double p[2] = {0.5, 1.3}, x0[2] = {0, 0}, p0[2] = {-0.2, 1.3}, last = NAN, J[4], re[2], im[2];
  cont_eig *eig = cont_eig_alloc(2, 0);               /* 1. equilibria at mu = 0.5 */
  for (double guess = -3; guess <= 3; guess += 0.5) {
    double x[2] = {guess, guess};
    if (cont_newton_solve(E, x, p, NULL, NULL) || fabs(x[0] - last) < 1e-8) continue;
    cont_eval_jac(E, x, p, J), cont_eig_dense(eig, J, re, im);
    printf("equilibrium mu=%g x=%.12g eigenvalues %.6g%+.6gi %.6g%+.6gi unstable=%d\n", p[MU],
           last = x[0], re[0], im[0], re[1], im[1], cont_eig_count_unstable(2, re, im, NULL));
  }
  cont_eq *b[3];                                      /* 2. x = 0 in mu: HB and BP */
  for (int k = 0; k < 3; k++) cont_eq_set_pbox(b[k] = cont_eq_alloc(E, MU, NULL), -0.2, 2.5);
  save("trivial", b[0], cont_eq_run(b[0], x0, p0, +1.0));
  cont_eq_special bp, lp, hb;                         /* 3. switch at the BP, both ways */
  double d[3], qr[2], qi[2], w;                       /* b[1], b[2]: the other branch +- */
  for (int k = 1, s = find(b[0], CONT_SP_BP, &bp); s >= 0 && k < 3; k++) {
    cont_eq_switch_direction(b[0], s, d);
    for (int i = 0; k == 2 && i < 3; i++) d[i] = -d[i];
    int st = cont_eq_set_along(b[k], bp.x, bp.p, d, 1e-2);  /* set / test / iterate */
    while (st == CONT_SUCCESS && cont_eq_test(b[k]) == CONT_CONTINUE) st = cont_eq_iterate(b[k]);
    save(k == 1 ? "switched_plus" : "switched_minus", b[k], st);
  }
  if (find(b[1], CONT_SP_FOLD, &lp) < 0) return 1;
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, NU, MU, NULL); /* 4. fold curve */
  cont_curve2_set_box(W, P.n, 0.2, 2.5);             /* component n of (x, y, nu, mu) */
  for (int way = -1; way <= 1; way += 2) {
    int st = cont_curve2_run(W, lp.x, lp.p, NULL, way);
    FILE *fp = out(way > 0 ? "fold_curve_up" : "fold_curve_down", "");
    cont_curve2_write_tsv(fp, W, xn, pn), fclose(fp);
    printf("fold curve %+d: %s, %d points\n", way, cont_strerror(st), cont_curve2_npoints(W));
  }
  cont_po_branch_params pbp;                          /* 5. orbits from the HB of x = 0 */
  cont_po_branch_params_default(&pbp);
  pbp.tmax = 60;                                      /* stop as the period diverges */
  cont_po *po = cont_po_alloc(E, NULL);
  cont_po_branch *pb = cont_po_branch_alloc(po, MU, 0, NULL, NULL, &pbp);
  cont_po_branch_set_pbox(pb, -0.2, 2.5);
  int st = find(b[0], CONT_SP_HOPF, &hb) < 0 ? CONT_EINVAL
           : cont_po_hopf_vector(E, hb.x, hb.p, hb.omega, qr, qi, &w);
  if (st == CONT_SUCCESS) st = cont_po_branch_set_hopf(pb, hb.x, hb.p, w, qr, qi);
  if (st == CONT_SUCCESS) st = cont_po_branch_run(pb);
  FILE *fp = out("orbits", ""), *fs = out("orbits", "_special");
  cont_po_write_branch(fp, pb, xn, pn), cont_po_write_special(fs, pb, pn), fclose(fp), fclose(fs);
  printf("periodic orbits: %s, %d rows\n", cont_strerror(st), cont_po_branch_nrows(pb));
  cont_po_branch_free(pb), cont_po_free(po), cont_curve2_free(W), cont_eig_free(eig);
  for (int k = 0; k < 3; k++) cont_eq_free(b[k]);
  cont_eval_free(E);
}
