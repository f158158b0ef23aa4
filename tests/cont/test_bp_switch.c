/* test_bp_switch.c -- branch switching at branch points in n = 3, with and
 * without exact derivatives, and no fold label at a pitchfork.
 *
 *   x0' = x0 (p - P) + q(x0) + 0.3 x0 x1,   q = -x0^3 (pitchfork, Z2:
 *                                           x0 -> -x0), q = -1.3 x0^2 (TC)
 *   x1' = -1.1 x1 + x0^2 + 0.2 x2,
 *   x2' = -0.7 x2 + 0.4 x0^2,               P = 0.6180339887...
 * Trivial branch x = 0 with a branch point at p = P.  Nontrivial branch:
 * x2 = (0.4/0.7) x0^2, x1 = K x0^2, K = (1 + 0.08/0.7) / 1.1, and
 * p = P + (1 - 0.3 K) x0^2 (pitchfork) or p = P + 1.3 x0 - 0.3 K x0^2 (TC).
 * At the symmetric pitchfork the branching equation has exactly zero
 * coefficients a11 = a22 = 0 (psi . f_pp = 0, psi . f_x0x0 = 0), the case
 * where a 0/0 comparison used to pick a zero-length root.
 * Checks: the BP on the trivial branch from both sides, the switching
 * direction (pitchfork: along x0, TC: (1, 0, 0, 1.3) / norm to first order),
 * the switched branch on the closed-form nontrivial branch, and the
 * nontrivial pitchfork branch continued through the BP (where p_k turns
 * back, so the fold test changes sign too): one BP, no LP. */
#include <math.h>
#include <string.h>

#include "eq_helpers.h"

#define PB 0.6180339887498949
#define KK ((1 + 0.08 / 0.7) / 1.1)

typedef struct {
  int kind; /* 0 pitchfork, 1 transcritical */
} sw_data;

static int sw_f(const double *x, const double *p, double *f, void *u) {
  const sw_data *d = u;
  double q = d->kind == 0 ? -x[0] * x[0] * x[0] : -1.3 * x[0] * x[0];
  f[0] = x[0] * (p[0] - PB) + q + 0.3 * x[0] * x[1];
  f[1] = -1.1 * x[1] + x[0] * x[0] + 0.2 * x[2];
  f[2] = -0.7 * x[2] + 0.4 * x[0] * x[0];
  return 0;
}

static int sw_jac(const double *x, const double *p, double *J, void *u) {
  const sw_data *d = u;
  double dq = d->kind == 0 ? -3 * x[0] * x[0] : -2.6 * x[0];
  memset(J, 0, 9 * sizeof(double));
  J[0] = (p[0] - PB) + dq + 0.3 * x[1];
  J[1] = 2 * x[0];
  J[2] = 0.8 * x[0];
  J[3] = 0.3 * x[0];
  J[4] = -1.1;
  J[7] = 0.2;
  J[8] = -0.7;
  return 0;
}

static int sw_fp(const double *x, const double *p, int k, double *fp,
                 void *u) {
  (void)k; (void)p; (void)u;
  fp[0] = x[0];
  fp[1] = fp[2] = 0.0;
  return 0;
}

/* p on the nontrivial branch at x0 */
static double p_nontrivial(int kind, double x0) {
  return kind == 0 ? PB + (1 - 0.3 * KK) * x0 * x0
                   : PB + 1.3 * x0 - 0.3 * KK * x0 * x0;
}

/* guess0 = 1: start guess x = 0 exactly, so the branch is exactly x = 0
 * and the zero coefficients of the branching equation are exact zeros;
 * guess0 = 0: a guess off the branch (x = 0 up to rounding). */
static void trivial_and_switch(check_tally *T, int kind, int exact,
                               double dir, int guess0) {
  sw_data d = {kind};
  cont_problem P = {3, 1, sw_f, exact ? sw_jac : NULL, exact ? sw_fp : NULL,
                    NULL, 0, NULL, NULL, &d, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, PB - 0.5, PB + 0.5);
  char tag[96];
  snprintf(tag, sizeof tag, "%s, %s derivatives, dir %+g, guess %s",
           kind ? "transcritical" : "pitchfork", exact ? "exact" : "difference",
           dir, guess0 ? "0" : "off");
  double x0[3] = {0.011, -0.007, 0.004}, p0[1] = {PB - 0.41 * dir};
  if (guess0) x0[0] = x0[1] = x0[2] = 0.0;
  int st = cont_eq_run(b, x0, p0, dir);
  check_true(T, st == CONT_SUCCESS, "%s: trivial branch (%s)", tag,
             cont_strerror(st));
  int nbp = count_special(b, CONT_SP_BP), nlp = count_special(b, CONT_SP_FOLD);
  check_true(T, nbp == 1 && nlp == 0, "%s: one BP, no LP (BP %d, LP %d)", tag,
             nbp, nlp);
  int s = find_special(b, CONT_SP_BP, PB);
  cont_eq_special sp;
  if (s < 0 || cont_eq_get_special(b, s, &sp)) goto out;
  check_true(T, sp.status == CONT_SUCCESS, "%s: BP polished (status %d)", tag,
             sp.status);
  check_close(T, sp.p[0], PB, 0, 1e-10, "%s: BP p", tag);
  double dv[4];
  st = cont_eq_switch_direction(b, s, dv);
  check_true(T, st == CONT_SUCCESS, "%s: switching direction (%s)", tag,
             cont_strerror(st));
  if (st) goto out;
  /* first-order direction of the other branch: (1, 0, 0, p'(0)) / norm */
  double slope = kind == 0 ? 0.0 : 1.3, nrm = hypot(1.0, slope);
  check_close(T, fabs(dv[0]), 1.0 / nrm, 0, 1e-5, "%s: direction x0", tag);
  check_close(T, dv[3] * (dv[0] > 0 ? 1 : -1), slope / nrm, 0, 1e-5,
              "%s: direction p", tag);
  cont_eq *b2 = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b2, PB - 0.5, PB + 0.5);
  st = cont_eq_set_along(b2, sp.x, sp.p, dv, 0.02);
  for (int k = 0; k < 30 && st == CONT_SUCCESS &&
                  cont_eq_test(b2) == CONT_CONTINUE; k++)
    st = cont_eq_iterate(b2);
  cont_eq_row last;
  cont_eq_get_row(b2, cont_eq_nrows(b2) - 1, &last);
  check_true(T, st == CONT_SUCCESS && fabs(last.x[0]) > 0.05,
             "%s: switched branch leaves x = 0 (x0 = %.3g)", tag, last.x[0]);
  check_close(T, last.p[0], p_nontrivial(kind, last.x[0]), 0, 1e-9,
              "%s: switched branch on the nontrivial equilibria", tag);
  check_close(T, last.x[1], KK * last.x[0] * last.x[0], 0, 1e-9,
              "%s: switched branch x1 = K x0^2", tag);
  cont_eq_free(b2);
out:
  cont_eq_free(b);
  cont_eval_free(E);
}

/* The nontrivial pitchfork branch through the BP: p turns back there. */
static void through_pitchfork(check_tally *T, int exact, double xs) {
  sw_data d = {0};
  cont_problem P = {3, 1, sw_f, exact ? sw_jac : NULL, exact ? sw_fp : NULL,
                    NULL, 0, NULL, NULL, &d, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, PB - 0.5, PB + 0.2);
  double x0[3] = {xs * 1.02, KK * xs * xs, 0.4 / 0.7 * xs * xs};
  double p0[1] = {p_nontrivial(0, xs)};
  int st = cont_eq_run(b, x0, p0, -1.0);
  char tag[96];
  snprintf(tag, sizeof tag, "through the pitchfork from x0 = %+g, %s", xs,
           exact ? "exact" : "difference");
  check_true(T, st == CONT_SUCCESS, "%s: run (%s)", tag, cont_strerror(st));
  int nbp = count_special(b, CONT_SP_BP), nlp = count_special(b, CONT_SP_FOLD);
  check_true(T, nbp == 1 && nlp == 0, "%s: one BP and no LP at it (BP %d, "
             "LP %d)", tag, nbp, nlp);
  int s = find_special(b, CONT_SP_BP, PB);
  cont_eq_special sp;
  if (s >= 0 && !cont_eq_get_special(b, s, &sp))
    check_close(T, sp.p[0], PB, 0, 1e-10, "%s: BP p", tag);
  cont_eq_row last;
  cont_eq_get_row(b, cont_eq_nrows(b) - 1, &last);
  check_true(T, last.x[0] * xs < 0, "%s: the run went on to the other side "
             "(x0 = %.3g)", tag, last.x[0]);
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  for (int kind = 0; kind < 2; kind++)
    for (int exact = 1; exact >= 0; exact--)
      for (int g = 0; g < 2; g++) {
        trivial_and_switch(&T, kind, exact, +1.0, g);
        trivial_and_switch(&T, kind, exact, -1.0, g);
      }
  for (int exact = 1; exact >= 0; exact--) {
    through_pitchfork(&T, exact, -0.45);
    through_pitchfork(&T, exact, +0.45);
  }
  return check_done(&T);
}
