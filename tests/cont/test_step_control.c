/* test_step_control.c -- special points closer than one continuation step
 * are not stepped over, from either direction, with the default steps.
 *
 *  - Fold pairs near a cusp: u = x0 - U0,
 *        x0' = -u^3 + a u - (p - PC),   x1' = -1.9 x1 + 0.3 u^2,
 *    the branch p = PC - u^3 + a u has folds at u = -+sqrt(a/3),
 *    p = PC -+ 2 (a/3)^(3/2); a = 3e-2 .. 3e-5 puts the pair 0.2 .. 0.0063
 *    apart in arclength, below the default maximum step 0.1 (the S is
 *    nearly straight: the tangent turns by less than 2 degrees).
 *  - A Hopf point next to a fold (n = 3): u = x0 - U0,
 *        x0' = -u^2 - (p - PC),
 *        x1' = (u - UH) x1 - W x2 - x1 (x1^2 + x2^2),
 *        x2' = W x1 + (u - UH) x2 - x2 (x1^2 + x2^2),
 *    fold at u = 0, p = PC; Hopf at u = UH = 0.0047 (0.0047 of arclength
 *    from the fold), p = PC - UH^2, omega = W, l1 = -2/W (x = z q + conj,
 *    <q, q> = 1, so |x|^2 = 2 |z|^2 and c1 = -2).
 *  - Bogdanov-Takens unfolding near the cusp of its fold and Hopf curves
 *    (n = 2): x0' = x1, x1' = b1 + B2 x0 + x0^2 - x0 x1, B2 = -0.0371: on
 *    x1 = 0, b1 = -B2 x0 - x0^2, Hopf at x0 = 0 (b1 = 0, omega =
 *    sqrt(-B2)), fold at x0 = -B2/2 = 0.01855 (b1 = B2^2/4): a step that
 *    crosses both ends where det J < 0, i.e. where the trace test of n = 2
 *    is not wanted.
 * Each problem is run towards and away from the special points (both
 * directions along the branch); every special point must be found exactly
 * once, polished, at its closed-form position, and nothing else reported. */
#include <math.h>
#include <string.h>

#include "eq_helpers.h"

#define U0 0.3127
#define PC 0.4619
#define UH 0.0047
#define W 1.3183

static int cusp_f(const double *x, const double *p, double *f, void *ud) {
  double a = *(const double *)ud, u = x[0] - U0;
  f[0] = -u * u * u + a * u - (p[0] - PC);
  f[1] = -1.9 * x[1] + 0.3 * u * u;
  return 0;
}

/* exact Jacobian: differences of f would shift the folds by h^2 / (6 u)
 * (6e-10 at u = 0.01), more than the position tolerance here */
static int cusp_jac(const double *x, const double *p, double *J, void *ud) {
  (void)p;
  double a = *(const double *)ud, u = x[0] - U0;
  J[0] = -3 * u * u + a;
  J[1] = 0.6 * u;
  J[2] = 0.0;
  J[3] = -1.9;
  return 0;
}

static void fold_pair(check_tally *T, double a, double dir) {
  cont_problem P = {2, 1, cusp_f, cusp_jac, NULL, NULL, 0, NULL, NULL, &a,
                    NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, PC - 0.6, PC + 0.6);
  /* dir +1: from u = +0.75 (p below PC) upwards in p; dir -1: from
   * u = -0.75 */
  double us = dir > 0 ? 0.75 : -0.75;
  double x0[2] = {U0 + us + 0.01, 0.0}, p0[1] = {PC - us * us * us + a * us};
  int st = cont_eq_run(b, x0, p0, dir);
  char tag[80];
  snprintf(tag, sizeof tag, "fold pair a = %g, from u = %+g", a, us);
  check_true(T, st == CONT_SUCCESS, "%s: run ok (%s)", tag, cont_strerror(st));
  int nf = count_special(b, CONT_SP_FOLD), nsp = cont_eq_nspecial(b);
  check_true(T, nf == 2 && nsp == 2, "%s: two folds, nothing else (LP %d, "
             "all %d)", tag, nf, nsp);
  double uf = sqrt(a / 3), pf = 2 * pow(a / 3, 1.5);
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    int s = find_special(b, CONT_SP_FOLD, PC + sgn * pf);
    cont_eq_special sp;
    if (s < 0 || cont_eq_get_special(b, s, &sp)) continue;
    check_true(T, sp.status == CONT_SUCCESS, "%s: fold u = %+.3g polished "
               "(status %d)", tag, sgn * uf, sp.status);
    check_close(T, sp.x[0] - U0, sgn * uf, 1e-9, 0, "%s: fold u", tag);
    check_close(T, sp.p[0] - PC, sgn * pf, 1e-7, 1e-14, "%s: fold p - PC",
                tag);
    /* a = 1/2 <p, B(q,q)>: J q = 0 gives q = (1, 0.6 u / 1.9) / norm,
     * J^T p = 0 gives p || e0, <p, q> = 1; B(q,q)_0 = -6 u q0^2, so
     * |a| = 3 u q0 = 3 u / sqrt(1 + (0.6 u / 1.9)^2) */
    double r = 0.6 * uf / 1.9;
    check_close(T, fabs(sp.a), 3 * uf / sqrt(1 + r * r), 1e-6, 0,
                "%s: fold |a| = 3 u q0", tag);
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

static int hf_f(const double *x, const double *p, double *f, void *ud) {
  (void)ud;
  double u = x[0] - U0, r2 = x[1] * x[1] + x[2] * x[2], mu = u - UH;
  f[0] = -u * u - (p[0] - PC);
  f[1] = mu * x[1] - W * x[2] - x[1] * r2;
  f[2] = W * x[1] + mu * x[2] - x[2] * r2;
  return 0;
}

static void hopf_fold(check_tally *T, double us) {
  cont_problem P = {3, 1, hf_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, PC - 0.6, PC + 0.6);
  /* both starts below the fold, p increasing: from u = -0.7 the fold comes
   * first, from u = +0.7 the Hopf point */
  double x0[3] = {U0 + us + 0.01, 0.003, -0.002}, p0[1] = {PC - us * us};
  int st = cont_eq_run(b, x0, p0, 1.0);
  char tag[80];
  snprintf(tag, sizeof tag, "Hopf next to fold, from u = %+g", us);
  check_true(T, st == CONT_SUCCESS, "%s: run ok (%s)", tag, cont_strerror(st));
  int nf = count_special(b, CONT_SP_FOLD), nh = count_special(b, CONT_SP_HOPF);
  check_true(T, nf == 1 && nh == 1 && cont_eq_nspecial(b) == 2,
             "%s: one LP and one HB, nothing else (LP %d, HB %d, all %d)", tag,
             nf, nh, cont_eq_nspecial(b));
  cont_eq_special sp;
  int f = find_special(b, CONT_SP_FOLD, PC);
  if (f >= 0 && !cont_eq_get_special(b, f, &sp)) {
    check_close(T, sp.p[0], PC, 0, 1e-10, "%s: LP p", tag);
    check_close(T, sp.x[0] - U0, 0.0, 0, 1e-7, "%s: LP u", tag);
  }
  int h = find_special(b, CONT_SP_HOPF, PC - UH * UH);
  if (h >= 0 && !cont_eq_get_special(b, h, &sp)) {
    check_true(T, sp.status == CONT_SUCCESS, "%s: HB status %d", tag,
               sp.status);
    check_close(T, sp.x[0] - U0, UH, 0, 1e-10, "%s: HB u = UH", tag);
    check_close(T, sp.p[0], PC - UH * UH, 0, 1e-12, "%s: HB p", tag);
    check_close(T, sp.omega, W, 1e-9, 0, "%s: HB omega", tag);
    check_close(T, sp.l1, -2.0 / W, 1e-4, 0, "%s: HB l1 = -2/omega", tag);
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

#define B2 (-0.0371)

static int bt_f(const double *x, const double *p, double *f, void *ud) {
  (void)ud;
  f[0] = x[1];
  f[1] = p[0] + B2 * x[0] + x[0] * x[0] - x[0] * x[1];
  return 0;
}

static void bt_near(check_tally *T, double xs) {
  cont_problem P = {2, 1, bt_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -0.6, 0.05);
  /* b1 increasing: from x0 = -0.5 the Hopf point comes first, from
   * x0 = +0.6 the fold */
  double x0[2] = {xs + 0.01, 0.002}, p0[1] = {-B2 * xs - xs * xs};
  int st = cont_eq_run(b, x0, p0, 1.0);
  char tag[80];
  snprintf(tag, sizeof tag, "BT, Hopf 0.0186 from the fold, from x0 = %+g",
           xs);
  check_true(T, st == CONT_SUCCESS, "%s: run ok (%s)", tag, cont_strerror(st));
  int nf = count_special(b, CONT_SP_FOLD), nh = count_special(b, CONT_SP_HOPF);
  check_true(T, nf == 1 && nh == 1 && cont_eq_nspecial(b) == 2,
             "%s: one LP and one HB, nothing else (LP %d, HB %d, all %d)", tag,
             nf, nh, cont_eq_nspecial(b));
  cont_eq_special sp;
  int f = find_special(b, CONT_SP_FOLD, B2 * B2 / 4);
  if (f >= 0 && !cont_eq_get_special(b, f, &sp)) {
    check_close(T, sp.p[0], B2 * B2 / 4, 0, 1e-12, "%s: LP b1", tag);
    check_close(T, sp.x[0], -B2 / 2, 0, 1e-7, "%s: LP x0", tag);
  }
  int h = find_special(b, CONT_SP_HOPF, 0.0);
  if (h >= 0 && !cont_eq_get_special(b, h, &sp)) {
    check_close(T, sp.p[0], 0.0, 0, 1e-12, "%s: HB b1", tag);
    check_close(T, sp.x[0], 0.0, 0, 1e-10, "%s: HB x0", tag);
    check_close(T, sp.omega, sqrt(-B2), 1e-9, 0, "%s: HB omega", tag);
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  static const double a[] = {3e-2, 3e-3, 3e-4, 3e-5};
  for (int i = 0; i < 4; i++) {
    fold_pair(&T, a[i], +1.0);
    fold_pair(&T, a[i], -1.0);
  }
  hopf_fold(&T, -0.7);
  hopf_fold(&T, +0.7);
  bt_near(&T, -0.5);
  bt_near(&T, +0.6);
  return check_done(&T);
}
