/* test_eq_brusselator.c -- Brusselator (benchmarks.md): equilibrium (A, B/A),
 * Hopf at B = 1 + A^2 with omega = A, l1 = -0.5 (A = 1) and -1.5 (A = 0.5),
 * no folds; continuation in B from both sides; the same with a decoupled
 * third equation z' = -1.7 z (Hopf test by the 3x3 bialternate matrix). */
#include <math.h>

#include "eq_helpers.h"

/* p = (A, B) */
static int bru_f(const double *x, const double *p, double *f, void *u) {
  int n = *(const int *)u;
  f[0] = p[0] - (p[1] + 1) * x[0] + x[0] * x[0] * x[1];
  f[1] = p[1] * x[0] - x[0] * x[0] * x[1];
  if (n == 3) f[2] = -1.7 * x[2];
  return 0;
}

static void run(check_tally *T, int n, double A, double dir) {
  cont_problem P = {n, 2, bru_f, NULL, NULL, NULL, 0, NULL, NULL, &n};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 1, NULL);
  double Bh = 1 + A * A;
  cont_eq_set_pbox(b, 0.2, Bh + 1.3);
  double B0 = dir > 0 ? 0.3 : Bh + 1.2;
  double x0[3] = {A * 1.02, B0 / A * 0.97, 0.01}, p0[2] = {A, B0};
  int st = cont_eq_run(b, x0, p0, dir);
  char tag[64];
  snprintf(tag, sizeof tag, "brusselator n=%d A=%g dir %+g", n, A, dir);
  check_true(T, st == CONT_SUCCESS && cont_eq_stop_reason(b) == CONT_CURVE_BOX,
             "%s: run ends at the B box (%s)", tag, cont_strerror(st));
  check_true(T, count_special(b, CONT_SP_FOLD) == 0, "%s: no fold", tag);
  check_true(T, count_special(b, CONT_SP_BP) == 0, "%s: no branch point", tag);
  check_true(T, count_special(b, CONT_SP_HOPF) == 1, "%s: one Hopf point (got %d)",
             tag, count_special(b, CONT_SP_HOPF));
  int s = find_special(b, CONT_SP_HOPF, Bh);
  cont_eq_special sp;
  if (s >= 0 && cont_eq_get_special(b, s, &sp) == CONT_SUCCESS) {
    check_true(T, sp.status == CONT_SUCCESS, "%s: HB polished", tag);
    check_close(T, sp.p[1], Bh, 1e-7, 0, "%s: HB at B = 1 + A^2", tag);
    check_close(T, sp.x[0], A, 1e-7, 0, "%s: HB x = A", tag);
    check_close(T, sp.x[1], Bh / A, 1e-7, 0, "%s: HB y = B/A", tag);
    check_close(T, sp.omega, A, 1e-7, 0, "%s: omega = A", tag);
    double f[3];
    bru_f(sp.x, sp.p, f, &n);
    check_le(T, fmax(fabs(f[0]), fabs(f[1])), 1e-10, "%s: |f| at HB", tag);
    double l1w = A == 1.0 ? -0.5 : -1.5;
    check_close(T, sp.l1, l1w, 1e-3, 0, "%s: l1", tag);
    check_true(T, sp.l1 < 0, "%s: supercritical", tag);
  }
  /* unstable count: 0 below the Hopf point, 2 above */
  int ok = 1;
  for (int r = 0; r < cont_eq_nrows(b); r++) {
    cont_eq_row row;
    cont_eq_get_row(b, r, &row);
    if (row.type == CONT_SP_HOPF) continue;
    double Bv = row.p[1];
    int want = Bv < Bh ? 0 : 2;
    if (fabs(Bv - Bh) > 1e-6 && row.nunstable != want) ok = 0;
    if (fabs(row.x[0] - A) > 1e-9 || fabs(row.x[1] - Bv / A) > 1e-9) ok = 0;
  }
  check_true(T, ok, "%s: every row on (A, B/A) with 0 / 2 unstable", tag);
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  const double As[2] = {1.0, 0.5};
  for (int n = 2; n <= 3; n++)
    for (int i = 0; i < 2; i++) {
      run(&T, n, As[i], +1);
      run(&T, n, As[i], -1);
    }
  return check_done(&T);
}
