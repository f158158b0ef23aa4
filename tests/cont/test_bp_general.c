/* test_bp_general.c -- branch points in general position: f vanishes on the
 * trivial branch only up to rounding and the branch point sits at a
 * parameter that is not representable in binary.
 *
 * Transcritical and pitchfork normal forms in rotated, shifted coordinates
 * x = c + Q w (Q a rotation by 0.6491), with the trivial-branch factor
 * computed through exp(w0) - 1:
 *   w0' = (exp(w0) - 1) (mu - MB) + q(w0) + 0.7 w0 w1,  q = -1.3 w0^2 (TC),
 *                                                        q = -w0^3   (PF)
 *   w1' = -1.27 w1 + 0.41 w0^2,          MB = 0.73164291...
 * plus a sum of O(|x|) terms that cancels in exact arithmetic, so on the
 * computed trivial branch x = c = (12.4217, -7.2931) f is zero only up to
 * rounding (~1e-15), also at the branch point.
 * Over a grid of start points mu0 = MB -+ a and initial steps h0 (both
 * directions; the start guess is off the branch, so Newton lands on the
 * trivial or, for the transcritical form, on the crossing branch: both pass
 * through the BP), every run must report exactly one BP, located (status
 * 0), polished (cont_bp_polish iterations >= 1) at mu = MB, x = c to 1e-10
 * with the exact Jacobian (3e-8 with differences, see grid()).
 * The success rate over the grid is printed; it must be 100 %. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_status.h"

#define MB 0.731642913377
#define TH 0.6491
#define C0 12.4217
#define C1 (-7.2931)

typedef struct {
  int kind; /* 0 transcritical, 1 pitchfork */
} nf_data;

static void to_w(const double *x, double *w) {
  double d0 = x[0] - C0, d1 = x[1] - C1, c = cos(TH), s = sin(TH);
  w[0] = c * d0 + s * d1;
  w[1] = -s * d0 + c * d1;
}

static int nf_f(const double *x, const double *p, double *f, void *u) {
  const nf_data *d = u;
  double w[2], g[2], c = cos(TH), s = sin(TH);
  to_w(x, w);
  double q = d->kind == 0 ? -1.3 * w[0] * w[0] : -w[0] * w[0] * w[0];
  /* the last bracket is 0 in exact arithmetic; in floating point it is a
   * rounding error of size ulp(x0) ~ 2e-15 that does not vanish at the
   * branch point (f formed as a sum of O(|x|) terms) */
  g[0] = (exp(w[0]) - 1.0) * (p[0] - MB) + q + 0.7 * w[0] * w[1] +
         ((x[0] + w[0]) - x[0] - w[0]);
  g[1] = -1.27 * w[1] + 0.41 * w[0] * w[0];
  f[0] = c * g[0] - s * g[1];
  f[1] = s * g[0] + c * g[1];
  return 0;
}

/* Exact Jacobian J = Q (dg/dw) Q^T. */
static int nf_jac(const double *x, const double *p, double *J, void *u) {
  const nf_data *d = u;
  double w[2], c = cos(TH), s = sin(TH);
  to_w(x, w);
  double dq = d->kind == 0 ? -2.6 * w[0] : -3.0 * w[0] * w[0];
  double G[4] = {exp(w[0]) * (p[0] - MB) + dq + 0.7 * w[1], 0.82 * w[0],
                 0.7 * w[0], -1.27}; /* column-major dg/dw */
  double Q[4] = {c, s, -s, c};
  double QG[4];
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      QG[i + 2 * j] = Q[i] * G[2 * j] + Q[i + 2] * G[1 + 2 * j];
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) /* (QG Q^T)_ij = sum_k QG_ik Q_jk */
      J[i + 2 * j] = QG[i] * Q[j] + QG[i + 2] * Q[j + 2];
  return 0;
}

/* One run: 1 if exactly one BP, located and polished at (c, MB). */
static int one_run(cont_eval *E, double mu0, double h0, double dir,
                   double tol, double *err) {
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.curve.h0 = h0;
  if (par.curve.hmax < h0) par.curve.hmax = h0;
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  if (!b) return 0;
  cont_eq_set_pbox(b, MB - 0.8, MB + 0.8);
  double x0[2] = {C0 + 0.0113, C1 - 0.0071}, p0[1] = {mu0};
  int st = cont_eq_run(b, x0, p0, dir), nbp = 0, ok = 0;
  *err = INFINITY;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_special sp;
    cont_eq_get_special(b, s, &sp);
    if (sp.type != CONT_SP_BP) continue;
    nbp++;
    double e = fmax(fabs(sp.p[0] - MB), fmax(fabs(sp.x[0] - C0),
                                             fabs(sp.x[1] - C1)));
    *err = e;
    if (getenv("BPG_VERBOSE"))
      printf("    BP status %d polish %d err %.3g p %.15g\n", sp.status,
             sp.polish_iters, e, sp.p[0]);
    ok = sp.status == CONT_SUCCESS && sp.polish_iters >= 1 && e <= tol;
  }
  cont_eq_free(b);
  return st == CONT_SUCCESS && nbp == 1 && ok;
}

/* exact = 1: exact Jacobian, tolerance 1e-10; exact = 0: central
 * differences of f with h_j = 6e-6 |x_j| ~ 7.5e-5, whose truncation error
 * h^2 |d3f| ~ 3e-8 (pitchfork) shifts the branch point by that much. */
static void grid(check_tally *T, int kind, int exact) {
  nf_data d = {kind};
  cont_problem P = {2, 1, nf_f, exact ? nf_jac : NULL, NULL, NULL, 0, NULL,
                    NULL, &d, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double tol = exact ? 1e-10 : 3e-8;
  char nm[64];
  snprintf(nm, sizeof nm, "%s, %s Jacobian",
           kind == 0 ? "transcritical" : "pitchfork",
           exact ? "exact" : "difference");
  static const double a[] = {0.0137, 0.05, 0.1234, 0.2718, 0.4142, 0.577};
  static const double h0[] = {1e-3, 3.3e-3, 1e-2, 2.7e-2, 0.05, 0.0731, 0.1};
  int na = sizeof a / sizeof a[0], nh = sizeof h0 / sizeof h0[0];
  int good = 0, total = 0;
  double worst = 0.0;
  for (int id = 0; id < 2; id++) {
    double dir = id == 0 ? 1.0 : -1.0;
    for (int i = 0; i < na; i++)
      for (int j = 0; j < nh; j++) {
        double e = INFINITY;
        int ok = one_run(E, MB - dir * a[i], h0[j], dir, tol, &e);
        good += ok;
        total++;
        if (isfinite(e) && e > worst) worst = e;
        if (!ok)
          printf("  %s: miss from mu0 = %.6g, h0 = %g, dir %+g (err %.3g)\n",
                 nm, MB - dir * a[i], h0[j], dir, e);
      }
  }
  printf("%s: BP located and polished in %d of %d runs (%.1f %%), worst "
         "error %.3g\n", nm, good, total, 100.0 * good / total, worst);
  check_true(T, good == total, "%s: success rate %.1f %% over %d start points "
             "and steps (want 100 %%)", nm, 100.0 * good / total, total);
  check_le(T, worst, tol, "%s: worst BP error over the grid", nm);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  for (int exact = 1; exact >= 0; exact--) {
    grid(&T, 0, exact);
    grid(&T, 1, exact);
  }
  return check_done(&T);
}
