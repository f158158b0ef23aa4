/* test_eq_normal_forms.c -- normal forms of docs/benchmarks.md through the
 * public API:
 *  - Bogdanov-Takens x' = y, y' = b1 + b2 x + x^2 + s x y at b2 = -1,
 *    continued in b1: Hopf at b1 = 0 (omega = 1, l1 = -1/4 for s = -1,
 *    +1/4 for s = +1), fold at b1 = b2^2/4 = 1/4 with a = -2/s;
 *  - neutral saddle x' = mu x + y, y' = x: nothing reported; padded with
 *    z' = -2.3 z (n = 3, bialternate test): located and discarded;
 *  - circle phi' = omega - sin phi: fold at omega = 1, phi = pi/2, a = 1/2;
 *  - pitchfork x' = mu x - x^3 and transcritical x' = mu x - x^2 (padded
 *    with y' = -y): branch point at mu = 0 and switching onto x = +-sqrt(mu)
 *    and x = mu.
 * Each codim-1 point is approached from both sides. */
#include <math.h>
#include <string.h>

#include "eq_helpers.h"

#define PI 3.14159265358979323846
#define SQRT1_2 0.70710678118654752440

/* ---- Bogdanov-Takens normal form, p = (b1, b2, s) ---- */
static int bt_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = x[1];
  f[1] = p[0] + p[1] * x[0] + x[0] * x[0] + p[2] * x[0] * x[1];
  return 0;
}

static void bt(check_tally *T, double s, double dir) {
  cont_problem P = {2, 3, bt_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -2.0, 1.0);
  /* branch b1 = x - x^2 (b2 = -1): from x = -0.9 up through HB (x = 0) and
   * LP (x = 1/2); or from x = 1.9 (upper part) up to the LP, then HB */
  double xs = dir > 0 ? -0.9 : 1.9, p0[3] = {xs - xs * xs, -1.0, s};
  double x0[2] = {xs + 0.01, 0.02};
  int st = cont_eq_run(b, x0, p0, 1.0);
  char tag[64];
  snprintf(tag, sizeof tag, "BT s=%+g from x=%g", s, xs);
  check_true(T, st == CONT_SUCCESS, "%s: run ok (%s)", tag, cont_strerror(st));
  check_true(T, count_special(b, CONT_SP_HOPF) == 1, "%s: one Hopf (got %d)",
             tag, count_special(b, CONT_SP_HOPF));
  check_true(T, count_special(b, CONT_SP_FOLD) == 1, "%s: one fold (got %d)",
             tag, count_special(b, CONT_SP_FOLD));
  int h = find_special(b, CONT_SP_HOPF, 0.0), f = find_special(b, CONT_SP_FOLD, 0.25);
  cont_eq_special sp;
  if (h >= 0 && !cont_eq_get_special(b, h, &sp)) {
    check_close(T, sp.p[0], 0.0, 0, 1e-10, "%s: HB at b1 = 0", tag);
    check_close(T, sp.x[0], 0.0, 0, 1e-10, "%s: HB x = 0", tag);
    check_close(T, sp.omega, 1.0, 1e-7, 0, "%s: HB omega = sqrt(-b2)", tag);
    check_close(T, sp.l1, s > 0 ? 0.25 : -0.25, 1e-3, 0, "%s: HB l1", tag);
    check_true(T, (sp.l1 > 0) == (s > 0), "%s: HB l1 sign", tag);
  }
  if (f >= 0 && !cont_eq_get_special(b, f, &sp)) {
    check_close(T, sp.p[0], 0.25, 1e-7, 0, "%s: LP at b1 = b2^2/4", tag);
    check_close(T, sp.x[0], 0.5, 1e-7, 0, "%s: LP x = -b2/2", tag);
    check_close(T, sp.a, -2.0 / s, 1e-6, 0, "%s: LP coefficient a = -2/s", tag);
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

/* ---- neutral saddle, p = (mu) ---- */
static int ns_f(const double *x, const double *p, double *f, void *u) {
  int n = *(const int *)u;
  f[0] = p[0] * x[0] + x[1];
  f[1] = x[0];
  if (n == 3) f[2] = -2.3 * x[2];
  return 0;
}

static void neutral(check_tally *T, int n, double dir) {
  cont_problem P = {n, 1, ns_f, NULL, NULL, NULL, 0, NULL, NULL, &n, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -1.3, 1.3);
  double x0[3] = {0.1, -0.05, 0.02}, p0[1] = {-1.2 * dir};
  int st = cont_eq_run(b, x0, p0, dir);
  check_true(T, st == CONT_SUCCESS, "neutral saddle n=%d dir %+g: run ok", n, dir);
  check_true(T, cont_eq_nspecial(b) == 0,
             "neutral saddle n=%d dir %+g: nothing reported (got %d)", n, dir,
             cont_eq_nspecial(b));
  if (n == 3)
    check_true(T, cont_eq_nneutral(b) == 1,
               "neutral saddle n=3 dir %+g: located and discarded once", dir);
  int ok = 1;
  for (int r = 0; r < cont_eq_nrows(b); r++) {
    cont_eq_row row;
    cont_eq_get_row(b, r, &row);
    if (row.nunstable != 1) ok = 0;
  }
  check_true(T, ok, "neutral saddle n=%d dir %+g: one unstable eigenvalue "
             "everywhere (no change of stability)", n, dir);
  cont_eq_free(b);
  cont_eval_free(E);
}

/* ---- circle, p = (omega) ---- */
static int circ_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - sin(x[0]);
  return 0;
}

static void circle(check_tally *T, int upper) {
  cont_problem P = {1, 1, circ_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -0.5, 1.5);
  double om = 0.3127, x0[1] = {upper ? PI - asin(om) : asin(om)}, p0[1] = {om};
  int st = cont_eq_run(b, x0, p0, 1.0);
  const char *tag = upper ? "circle from phi > pi/2" : "circle from phi < pi/2";
  check_true(T, st == CONT_SUCCESS, "%s: run ok", tag);
  check_true(T, count_special(b, CONT_SP_FOLD) == 1, "%s: one fold (got %d)",
             tag, count_special(b, CONT_SP_FOLD));
  check_true(T, count_special(b, CONT_SP_HOPF) + count_special(b, CONT_SP_BP) == 0,
             "%s: nothing else", tag);
  int f = find_special(b, CONT_SP_FOLD, 1.0);
  cont_eq_special sp;
  if (f >= 0 && !cont_eq_get_special(b, f, &sp)) {
    check_close(T, sp.p[0], 1.0, 1e-7, 0, "%s: LP at omega = 1", tag);
    check_close(T, sp.x[0], PI / 2, 1e-7, 0, "%s: LP phi = pi/2", tag);
    check_close(T, sp.a, 0.5, 1e-6, 0, "%s: LP a = sin(phi)/2", tag);
  }
  /* stable (J = -cos phi < 0) for phi < pi/2, unstable beyond */
  int ok = 1;
  for (int r = 0; r < cont_eq_nrows(b); r++) {
    cont_eq_row row;
    cont_eq_get_row(b, r, &row);
    if (fabs(row.x[0] - PI / 2) > 1e-6 &&
        row.nunstable != (row.x[0] > PI / 2 ? 1 : 0))
      ok = 0;
  }
  check_true(T, ok, "%s: stable below phi = pi/2, unstable above", tag);
  cont_eq_free(b);
  cont_eval_free(E);
}

/* ---- pitchfork (cubic = 1) / transcritical (cubic = 0), p = (mu) ---- */
static int bp_f(const double *x, const double *p, double *f, void *u) {
  int cubic = *(const int *)u;
  f[0] = p[0] * x[0] - (cubic ? x[0] * x[0] * x[0] : x[0] * x[0]);
  f[1] = -x[1];
  return 0;
}

/* max over rows of |x - x_branch(mu)| for the bifurcating branch */
static double branch_err(const cont_eq *b, int cubic, double sgn) {
  double e = 0;
  for (int r = 0; r < cont_eq_nrows(b); r++) {
    cont_eq_row row;
    cont_eq_get_row(b, r, &row);
    double mu = row.p[0];
    double xw = cubic ? sgn * sqrt(fmax(mu, 0)) : mu;
    e = fmax(e, fabs(row.x[0] - xw) + fabs(row.x[1]));
    if (cubic && mu < 0) e = INFINITY;
  }
  return e;
}

static void branching(check_tally *T, int cubic, double dir) {
  cont_problem P = {2, 1, bp_f, NULL, NULL, NULL, 0, NULL, NULL, &cubic, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL), *b2 = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -1.0, 1.0);
  cont_eq_set_pbox(b2, -1.0, 1.0);
  const char *name = cubic ? "pitchfork" : "transcritical";
  double x0[2] = {0.01, 0.01}, p0[1] = {-0.8 * dir};
  int st = cont_eq_run(b, x0, p0, dir);
  check_true(T, st == CONT_SUCCESS, "%s dir %+g: trivial branch run ok", name, dir);
  check_true(T, count_special(b, CONT_SP_BP) == 1, "%s dir %+g: one BP (got %d)",
             name, dir, count_special(b, CONT_SP_BP));
  int s = find_special(b, CONT_SP_BP, 0.0);
  cont_eq_special sp;
  if (s < 0 || cont_eq_get_special(b, s, &sp)) goto out;
  check_close(T, sp.p[0], 0.0, 0, 1e-10, "%s dir %+g: BP at mu = 0", name, dir);
  check_close(T, sp.x[0], 0.0, 0, 1e-10, "%s dir %+g: BP at x = 0", name, dir);
  double d[3];
  st = cont_eq_switch_direction(b, s, d);
  check_true(T, st == CONT_SUCCESS, "%s dir %+g: switching direction (%s)", name,
             dir, cont_strerror(st));
  /* expected: pitchfork (1,0,0), transcritical (1,0,1)/sqrt2, up to sign */
  double w0 = cubic ? 1.0 : SQRT1_2, w2 = cubic ? 0.0 : SQRT1_2;
  double sg = d[0] < 0 ? -1 : 1;
  check_close(T, sg * d[0], w0, 0, 1e-6, "%s: direction x component", name);
  check_close(T, fabs(d[1]), 0.0, 0, 1e-6, "%s: direction y component", name);
  check_close(T, sg * d[2], w2, 0, 1e-6, "%s: direction mu component", name);
  for (int side = -1; side <= 1; side += 2) {
    double dd[3] = {side * d[0], side * d[1], side * d[2]};
    st = cont_eq_set_along(b2, sp.x, sp.p, dd, 0.05);
    while (st == CONT_SUCCESS && cont_eq_test(b2) == CONT_CONTINUE)
      st = cont_eq_iterate(b2);
    check_true(T, st == CONT_SUCCESS && cont_eq_nrows(b2) > 5,
               "%s: switched branch side %+d traced (%d rows)", name, side,
               cont_eq_nrows(b2));
    cont_eq_row last;
    cont_eq_get_row(b2, cont_eq_nrows(b2) - 1, &last);
    check_true(T, fabs(last.x[0]) > 0.2,
               "%s side %+d: the new branch leaves x = 0 (x = %.3g)", name,
               side, last.x[0]);
    check_le(T, branch_err(b2, cubic, side * sg), 1e-9,
             "%s side %+d: rows on the %s branch", name, side,
             cubic ? "x = +-sqrt(mu)" : "x = mu");
  }
out:
  cont_eq_free(b);
  cont_eq_free(b2);
  cont_eval_free(E);
}

/* ---- transcritical through the sparse path: n = 4 (x' = mu x - x^2,
 * y_i' = -(i+1.3) y_i), diagonal CSC Jacobian; the BP test is the sign of
 * the UMFPACK determinant of the bordered matrix ---- */
static int tc4_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] * x[0] - x[0] * x[0];
  for (int i = 1; i < 4; i++) f[i] = -(i + 1.3) * x[i];
  return 0;
}
static int tc4_jac(const double *x, const double *p, cont_csc *J, void *u) {
  (void)u;
  for (int j = 0; j < 4; j++) {
    J->colptr[j] = j;
    J->rowind[j] = j;
    J->val[j] = j == 0 ? p[0] - 2 * x[0] : -(j + 1.3);
  }
  J->colptr[4] = 4;
  return 0;
}

static void sparse_bp(check_tally *T, double dir) {
  cont_problem P = {4, 1, tc4_f, NULL, NULL, tc4_jac, 4, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL); /* default nev = 6 > n - 2: reduced */
  check_true(T, b != NULL, "sparse transcritical: branch allocated");
  if (!b) {
    cont_eval_free(E);
    return;
  }
  cont_eq_set_pbox(b, -1.0, 1.0);
  double x0[4] = {0.01, 0.01, -0.02, 0.01}, p0[1] = {-0.7 * dir};
  int st = cont_eq_run(b, x0, p0, dir);
  check_true(T, st == CONT_SUCCESS, "sparse transcritical dir %+g: run ok (%s)",
             dir, cont_strerror(st));
  check_true(T, count_special(b, CONT_SP_BP) == 1,
             "sparse transcritical dir %+g: one BP (got %d)", dir,
             count_special(b, CONT_SP_BP));
  int s = find_special(b, CONT_SP_BP, 0.0);
  cont_eq_special sp;
  if (s >= 0 && !cont_eq_get_special(b, s, &sp))
    check_close(T, sp.p[0], 0.0, 0, 1e-10, "sparse transcritical dir %+g: BP "
                "at mu = 0", dir);
  int ok = 1;
  for (int r = 0; r < cont_eq_nrows(b); r++) {
    cont_eq_row row;
    cont_eq_get_row(b, r, &row);
    if (row.type == CONT_SP_BP) continue;
    if (row.nunstable != (row.p[0] > 0 ? 1 : 0)) ok = 0;
  }
  check_true(T, ok, "sparse transcritical dir %+g: x = 0 unstable exactly "
             "for mu > 0 (ARPACK count)", dir);
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  bt(&T, -1.0, +1);
  bt(&T, -1.0, -1);
  bt(&T, +1.0, +1);
  bt(&T, +1.0, -1);
  neutral(&T, 2, +1);
  neutral(&T, 2, -1);
  neutral(&T, 3, +1);
  neutral(&T, 3, -1);
  circle(&T, 0);
  circle(&T, 1);
  branching(&T, 1, +1);
  branching(&T, 1, -1);
  branching(&T, 0, +1);
  branching(&T, 0, -1);
  sparse_bp(&T, +1);
  sparse_bp(&T, -1);
  return check_done(&T);
}
