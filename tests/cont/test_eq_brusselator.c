/* test_eq_brusselator.c -- Brusselator (docs/benchmarks.md): equilibrium (A, B/A),
 * Hopf at B = 1 + A^2 with omega = A, l1 = -0.5 (A = 1) and -1.5 (A = 0.5),
 * no folds; continuation in B from both sides.  Then n = 3: the Brusselator
 * with a third equation w' = -1.7 w, seen in rotated coordinates z = Q
 * (x, y, w) (Q orthogonal, so J is full): the Hopf test is the 3x3
 * bialternate determinant, and omega, l1 (invariant under orthogonal
 * changes of coordinates in the Kuznetsov normalisation) must not change. */
#include <math.h>

#include "eq_helpers.h"

/* Q = R_z(0.7) R_x(-1.1), row-major */
static void rotation(double Q[9]) {
  double a = 0.7, b = -1.1, ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
  double Rz[9] = {ca, -sa, 0, sa, ca, 0, 0, 0, 1};
  double Rx[9] = {1, 0, 0, 0, cb, -sb, 0, sb, cb};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      Q[3 * i + j] = 0;
      for (int k = 0; k < 3; k++) Q[3 * i + j] += Rz[3 * i + k] * Rx[3 * k + j];
    }
}

static void bru2(const double *x, const double *p, double *f) {
  f[0] = p[0] - (p[1] + 1) * x[0] + x[0] * x[0] * x[1];
  f[1] = p[1] * x[0] - x[0] * x[0] * x[1];
}

/* p = (A, B); n = 3: f~(z) = Q f(Q^T z) with f_3(w) = -1.7 w */
static int bru_f(const double *x, const double *p, double *f, void *u) {
  int n = *(const int *)u;
  if (n == 2) {
    bru2(x, p, f);
    return 0;
  }
  double Q[9], w[3], g[3];
  rotation(Q);
  for (int i = 0; i < 3; i++)
    w[i] = Q[i] * x[0] + Q[3 + i] * x[1] + Q[6 + i] * x[2]; /* Q^T z */
  bru2(w, p, g);
  g[2] = -1.7 * w[2];
  for (int i = 0; i < 3; i++)
    f[i] = Q[3 * i] * g[0] + Q[3 * i + 1] * g[1] + Q[3 * i + 2] * g[2];
  return 0;
}

/* state of the equilibrium (A, B/A, 0) in the problem's coordinates */
static void equilibrium(int n, double A, double B, double *x) {
  double w[3] = {A, B / A, 0.0}, Q[9];
  if (n == 2) {
    x[0] = w[0];
    x[1] = w[1];
    return;
  }
  rotation(Q);
  for (int i = 0; i < 3; i++)
    x[i] = Q[3 * i] * w[0] + Q[3 * i + 1] * w[1] + Q[3 * i + 2] * w[2];
}

static void run(check_tally *T, int n, double A, double dir) {
  cont_problem P = {n, 2, bru_f, NULL, NULL, NULL, 0, NULL, NULL, &n, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 1, NULL);
  double Bh = 1 + A * A;
  cont_eq_set_pbox(b, 0.2, Bh + 1.3);
  double B0 = dir > 0 ? 0.3 : Bh + 1.2;
  double x0[3], p0[2] = {A, B0};
  equilibrium(n, A, B0, x0);
  for (int i = 0; i < n; i++) x0[i] += 0.013 * (i + 1); /* a guess, not the root */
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
    double xw[3];
    equilibrium(n, A, Bh, xw);
    for (int i = 0; i < n; i++)
      check_close(T, sp.x[i], xw[i], 1e-7, 1e-9, "%s: HB state %d", tag, i);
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
    double xw[3];
    equilibrium(n, A, Bv, xw);
    for (int i = 0; i < n; i++)
      if (fabs(row.x[i] - xw[i]) > 1e-9) ok = 0;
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
