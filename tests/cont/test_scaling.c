/* test_scaling.c -- badly scaled problems traced with the default
 * parameters.
 *  - A branch over twelve decades of the parameter:
 *        x0' = p - x0^3,   x1' = 0.37 x0 - x1,
 *    from p = 1.3e-3 up to p = 1e9 (x0 = p^(1/3) from 0.109 to 1000) and
 *    back down; f has terms of size up to 1e9, whose rounding (1e-7) is far
 *    above an absolute residual tolerance of 1e-10: the weighted residual
 *    test (cont_curve.h tol_res) and the scaled maximum step
 *    (hmax relative to the parameter, hmax_rel_index) must carry it within
 *    the default max_points.
 *  - A fold whose curvature scale is L = 1e-5, at x0 = 2L, p = P0:
 *        x0' = (p - P0) - L (exp(u / L) - 1 - u / L),  u = x0 - 2L,
 *        x1' = -1.7 x1 + 0.2 u,
 *    fold at u = 0, fold coefficient |a| = q0 / (2 L) (B(q,q)_0 = -q0^2 / L,
 *    q = (1, 0.2 / 1.7) / norm from J q = 0, p = e0 / q0), with exact
 *    derivatives and default parameters, and with differences given the
 *    typical size x_typ = L. */
#include <math.h>
#include <string.h>

#include "eq_helpers.h"
#include "small_fold_problem.h"

static int dec_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - x[0] * x[0] * x[0];
  f[1] = 0.37 * x[0] - x[1];
  return 0;
}

static void decades(check_tally *T, double dir) {
  cont_problem P = {2, 1, dec_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, 1e-3, 1e9);
  double p0[1] = {dir > 0 ? 1.3e-3 : 0.93e9}, x0[2];
  x0[0] = 1.1 * cbrt(p0[0]);
  x0[1] = 0.37 * x0[0];
  int st = cont_eq_run(b, x0, p0, dir);
  char tag[64];
  snprintf(tag, sizeof tag, "decades, dir %+g", dir);
  check_true(T, st == CONT_SUCCESS && cont_eq_stop_reason(b) == CONT_CURVE_BOX,
             "%s: run ends at the parameter box (%s, reason %d)", tag,
             cont_strerror(st), cont_eq_stop_reason(b));
  int nr = cont_eq_nrows(b);
  cont_eq_row last;
  cont_eq_get_row(b, nr - 1, &last);
  check_true(T, dir > 0 ? last.p[0] >= 1e9 : last.p[0] <= 1e-3,
             "%s: last row beyond the box edge (p = %.6g, %d rows)", tag,
             last.p[0], nr);
  double worst = 0.0;
  for (int r = 0; r < nr; r++) {
    cont_eq_row row;
    cont_eq_get_row(b, r, &row);
    double e = fabs(row.x[0] - cbrt(row.p[0])) / cbrt(row.p[0]);
    if (e > worst) worst = e;
  }
  check_le(T, worst, 1e-9, "%s: every row on x0 = p^(1/3), relative error",
           tag);
  check_true(T, cont_eq_nspecial(b) == 0, "%s: no special point (got %d)",
             tag, cont_eq_nspecial(b));
  cont_eq_free(b);
  cont_eval_free(E);
}

/* Derivatives of the small fold: exact J and B; differences given the
 * typical size x_typ = L; differences with all parameters default, where
 * the step control of cont_fd_params must shrink the steps of 6e-6 (J) and
 * 1e-4 (B), which cannot resolve a feature of 1e-5 (fixed steps put the
 * fold 3 % of L off and its coefficient a factor ~1e6 off). */
enum { FOLD_DIFF_DEFAULT, FOLD_DIFF_XTYP, FOLD_EXACT };

static void small_fold(check_tally *T, double us, int mode) {
  int exact = mode == FOLD_EXACT;
  cont_problem P = {2, 1, fl_f, exact ? fl_jac : NULL, NULL, NULL, 0,
                    exact ? fl_B : NULL, NULL, NULL, NULL, NULL};
  cont_fd_params fd;
  cont_fd_params_default(&fd);
  double typ[2] = {LS, LS};
  if (mode == FOLD_DIFF_XTYP) fd.x_typ = typ;
  cont_eval *E = cont_eval_alloc(&P, &fd);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, P0 - 1.0, P0 + 1e-3);
  double u = us * LS, x0[2] = {2 * LS + u, 0.2 * u / 1.7};
  double p0[1] = {P0 + LS * (expm1(us) - us)};
  int st = cont_eq_run(b, x0, p0, -1.0);
  char tag[96];
  snprintf(tag, sizeof tag, "fold of scale 1e-5 from u = %+g L, %s", us,
           exact ? "exact J, B"
                 : mode == FOLD_DIFF_XTYP ? "differences, x_typ = L"
                                          : "differences, defaults");
  check_true(T, st == CONT_SUCCESS, "%s: run ok (%s)", tag, cont_strerror(st));
  check_true(T, count_special(b, CONT_SP_FOLD) == 1 &&
                    cont_eq_nspecial(b) == 1,
             "%s: one fold, nothing else (LP %d, all %d)", tag,
             count_special(b, CONT_SP_FOLD), cont_eq_nspecial(b));
  int s = find_special(b, CONT_SP_FOLD, P0);
  cont_eq_special sp;
  if (s >= 0 && !cont_eq_get_special(b, s, &sp)) {
    check_true(T, sp.status == CONT_SUCCESS, "%s: fold polished (status %d)",
               tag, sp.status);
    check_close(T, sp.x[0], 2 * LS, exact ? 1e-9 : 1e-6, 0,
                "%s: fold x0 = 2L", tag);
    check_close(T, sp.p[0], P0, 0, 1e-14, "%s: fold p = P0", tag);
    double r = 0.2 / 1.7, q0 = 1 / sqrt(1 + r * r);
    check_close(T, fabs(sp.a), 1.0 / (2 * LS) * q0, exact ? 1e-8 : 1e-5, 0,
                "%s: fold |a| = q0 / (2L)", tag);
  }
  if (exact || mode == FOLD_DIFF_XTYP) goto done;
  /* Exact J only: B from differences of J, the same step control. */
  cont_eq_free(b);
  cont_eval_free(E);
  P.jac = fl_jac;
  E = cont_eval_alloc(&P, &fd);
  b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, P0 - 1.0, P0 + 1e-3);
  x0[0] = 2 * LS + u;
  x0[1] = 0.2 * u / 1.7;
  p0[0] = P0 + LS * (expm1(us) - us);
  st = cont_eq_run(b, x0, p0, -1.0);
  s = find_special(b, CONT_SP_FOLD, P0);
  check_true(T, st == CONT_SUCCESS && s >= 0 && cont_eq_nspecial(b) == 1,
             "%s, exact J: one fold (%s, %d special)", tag, cont_strerror(st),
             cont_eq_nspecial(b));
  if (s >= 0 && !cont_eq_get_special(b, s, &sp)) {
    double r = 0.2 / 1.7, q0 = 1 / sqrt(1 + r * r);
    check_close(T, sp.x[0], 2 * LS, 1e-9, 0, "%s, exact J: fold x0 = 2L", tag);
    check_close(T, fabs(sp.a), 1.0 / (2 * LS) * q0, 1e-5, 0,
                "%s, exact J: fold |a| = q0 / (2L)", tag);
  }
done:
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  decades(&T, +1.0);
  decades(&T, -1.0);
  for (int mode = FOLD_EXACT; mode >= FOLD_DIFF_DEFAULT; mode--) {
    small_fold(&T, -4.0, mode);
    small_fold(&T, +3.0, mode);
  }
  return check_done(&T);
}
