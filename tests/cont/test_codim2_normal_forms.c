/* test_codim2_normal_forms.c -- two-parameter curves of the normal forms of
 * docs/benchmarks.md, through the public API (finite-difference derivatives
 * only: the problems give f alone):
 *  - cusp  x' = b1 + b2 x - x^3 (padded y' = -y): fold curve on
 *    27 b1^2 = 4 b2^3, cusp at the origin with cubic coefficient c = -1;
 *    its "Hopf" curve (eigenvalues +1, -1) is all neutral saddles;
 *  - Bogdanov-Takens  x' = y, y' = b1 + b2 x + x^2 + s x y, s = +1, -1:
 *    fold curve b1 = b2^2/4, Hopf curve b1 = 0 (b2 < 0) with
 *    omega^2 = -b2, l1 = s/4 at b2 = -1, BT at the origin with normal-form
 *    a = 1, b = s; hand-over Hopf -> fold at BT; past BT the Hopf system
 *    continues as neutral saddles (labelled NS, kappa = -b2). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_status.h"

static int cusp_f(const double *x, const double *p, double *f, void *user) {
  (void)user;
  f[0] = p[0] + p[1] * x[0] - x[0] * x[0] * x[0];
  f[1] = -x[1];
  return 0;
}

typedef struct {
  double s;
} bt_data;

static int bt_f(const double *x, const double *p, double *f, void *user) {
  const bt_data *d = user;
  f[0] = x[1];
  f[1] = p[0] + p[1] * x[0] + x[0] * x[0] + d->s * x[0] * x[1];
  return 0;
}

static int find_special(const cont_curve2 *W, int label, cont_curve2_record *r) {
  for (int i = 0; i < cont_curve2_nspecial(W); i++) {
    cont_curve2_special(W, i, r);
    if (r->label == label && r->status == CONT_SUCCESS) return 1;
  }
  return 0;
}

static int count_label(const cont_curve2 *W, int label) {
  int c = 0;
  cont_curve2_record r;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    if (r.label == label) c++;
  }
  return c;
}

static void cusp_tests(check_tally *T) {
  cont_problem P = {0};
  P.n = 2;
  P.np = 2;
  P.f = cusp_f;
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  check_true(T, W != NULL, "cusp: fold workspace");
  if (!W) return;
  cont_curve2_set_box(W, 3, -1.0, 2.5);
  /* near the fold at x = 0.7: b2 = 3 x^2, b1 = -2 x^3 */
  double x[2] = {0.7 + 0.01, 0.002}, p[2] = {-2 * 0.343 + 0.003, 1.47 - 0.004};
  int st = cont_curve2_run(W, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "cusp: fold curve runs (%s)",
             cont_strerror(st));
  double err = 0.0, b2min = 1e9, b2max = -1e9;
  int npos = 0, nneg = 0;
  cont_curve2_record r;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    err = fmax(err, fabs(27 * r.p1 * r.p1 - 4 * r.p2 * r.p2 * r.p2));
    err = fmax(err, fabs(r.p2 - 3 * r.x[0] * r.x[0]));
    b2min = fmin(b2min, r.p2);
    b2max = fmax(b2max, r.p2);
    if (r.x[0] > 0.05) npos++;
    if (r.x[0] < -0.05) nneg++;
  }
  check_le(T, err, 1e-8, "cusp: all %d points on 27 b1^2 = 4 b2^3, b2 = 3x^2",
           cont_curve2_npoints(W));
  check_true(T, npos > 5 && nneg > 5, "cusp: curve passes through the cusp "
             "(%d points x > 0, %d x < 0)", npos, nneg);
  check_true(T, find_special(W, CONT_CD2_CUSP, &r), "cusp: CP located");
  check_close(T, r.p1, 0.0, 0, 1e-6, "cusp: CP b1");
  check_close(T, r.p2, 0.0, 0, 1e-6, "cusp: CP b2");
  check_close(T, r.x[0], 0.0, 0, 1e-6, "cusp: CP x");
  check_close(T, r.nf1, -1.0, 1e-6, 0, "cusp: cubic coefficient c = -1");
  check_true(T, !find_special(W, CONT_CD2_BT, &r), "cusp: no BT (second "
             "eigenvalue -1)");
  /* fold normal-form coefficient a = -3x away from the cusp (f_xx / 2) */
  double aerr = 0.0;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    if (r.label == CONT_CD2_LP) aerr = fmax(aerr, fabs(r.a + 3 * r.x[0]));
  }
  check_le(T, aerr, 1e-6, "cusp: a = -3x along the fold curve");
  cont_curve2_free(W);

  /* eigenvalues b2 - 3x^2 and -1 sum to zero on b2 = 1 + 3x^2: a "Hopf"
   * curve of neutral saddles (kappa = -1), never Hopf points */
  W = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, 0, 1, NULL);
  check_true(T, W != NULL, "cusp: Hopf workspace");
  if (!W) return;
  cont_curve2_set_box(W, 2, -3.0, 3.0);
  /* x = 0.3: b2 = 1 + 3 x^2, b1 = x^3 - b2 x (f = 0) */
  double xh[2] = {0.3, 0.0}, ph[2] = {0.027 - 1.27 * 0.3, 1.27};
  st = cont_curve2_run(W, xh, ph, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "cusp: neutral-saddle curve runs (%s)",
             cont_strerror(st));
  int n = cont_curve2_npoints(W);
  double kerr = 0.0;
  for (int i = 0; i < n; i++) {
    cont_curve2_point(W, i, &r);
    kerr = fmax(kerr, fabs(r.kappa + 1.0));
  }
  check_true(T, n > 10 && count_label(W, CONT_CD2_NS) ==
                              n - cont_curve2_nspecial(W),
             "cusp: all %d regular points labelled NS",
             n - cont_curve2_nspecial(W));
  check_true(T, count_label(W, CONT_CD2_H) == 0, "cusp: no point labelled H");
  check_le(T, kerr, 1e-8, "cusp: kappa = -1 (eigenvalues +-1)");
  check_true(T, !find_special(W, CONT_CD2_GH, &r) &&
                    !find_special(W, CONT_CD2_BT, &r),
             "cusp: no GH, no BT reported on neutral saddles");
  cont_curve2_free(W);
}

static void bt_tests(check_tally *T, double s) {
  bt_data d = {s};
  cont_problem P = {0};
  P.n = 2;
  P.np = 2;
  P.f = bt_f;
  P.user = &d;
  cont_curve2_record r;
  cont_curve2 *H = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, 0, 1, NULL);
  cont_curve2 *F = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  check_true(T, H && F, "BT s=%+g: workspaces", s);
  if (!H || !F) return;
  cont_curve2_set_box(H, 3, -2.5, 1.5);
  cont_curve2_set_box(F, 3, -2.5, 1.5);

  /* Hopf curve from (b1, b2) = (0, -1), towards b2 = 0 */
  double x[2] = {0.0, 0.0}, p[2] = {0.0, -1.0};
  int st = cont_curve2_run(H, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "BT s=%+g: Hopf curve runs (%s)", s,
             cont_strerror(st));
  cont_curve2_point(H, 0, &r);
  check_close(T, r.p2, -1.0, 0, 1e-12, "BT s=%+g: start at b2 = -1", s);
  check_close(T, r.l1, s / 4, 1e-3, 0, "BT s=%+g: l1 = s/4 at b2 = -1", s);
  check_close(T, r.omega, 1.0, 1e-9, 0, "BT s=%+g: omega = 1 at b2 = -1", s);
  double err = 0.0;
  for (int i = 0; i < cont_curve2_npoints(H); i++) {
    cont_curve2_point(H, i, &r);
    err = fmax(err, fabs(r.p1) + fabs(r.x[0]) + fabs(r.x[1]));
    if (r.label == CONT_CD2_H) err = fmax(err, fabs(r.omega * r.omega + r.p2));
  }
  check_le(T, err, 1e-8, "BT s=%+g: Hopf curve on b1 = 0, omega^2 = -b2", s);
  check_true(T, cont_curve2_stop_reason(H) == CONT_CURVE2_STOP_BT,
             "BT s=%+g: Hopf curve stops at BT (hand-over)", s);
  check_true(T, find_special(H, CONT_CD2_BT, &r), "BT s=%+g: BT on Hopf curve",
             s);
  check_close(T, r.p1, 0.0, 0, 1e-6, "BT s=%+g: BT b1 (Hopf)", s);
  check_close(T, r.p2, 0.0, 0, 1e-6, "BT s=%+g: BT b2 (Hopf)", s);
  check_close(T, r.nf1, 1.0, 1e-6, 0, "BT s=%+g: normal-form a = 1", s);
  check_close(T, r.nf2, s, 1e-6, 0, "BT s=%+g: normal-form b = s", s);
  check_true(T, count_label(H, CONT_CD2_NS) == 0, "BT s=%+g: no NS before BT",
             s);
  check_true(T, !find_special(H, CONT_CD2_GH, &r), "BT s=%+g: no GH", s);

  /* hand-over: fold curve from BT, both directions */
  for (int dir = -1; dir <= 1; dir += 2) {
    st = cont_curve2_handover(F, H, dir);
    check_true(T, st == CONT_SUCCESS, "BT s=%+g dir %+d: hand-over (%s)", s,
               dir, cont_strerror(st));
    while (!st && cont_curve2_test(F) == CONT_CONTINUE)
      st = cont_curve2_iterate(F);
    check_true(T, st == CONT_SUCCESS, "BT s=%+g dir %+d: fold curve runs", s,
               dir);
    err = 0.0;
    double b2end = 0.0;
    for (int i = 0; i < cont_curve2_npoints(F); i++) {
      cont_curve2_point(F, i, &r);
      err = fmax(err, fabs(r.p1 - r.p2 * r.p2 / 4) + fabs(r.x[0] + r.p2 / 2));
      b2end = r.p2;
    }
    check_le(T, err, 1e-8, "BT s=%+g dir %+d: %d fold points on b1 = b2^2/4",
             s, dir, cont_curve2_npoints(F));
    check_true(T, dir * b2end > 1.0, "BT s=%+g dir %+d: fold curve leaves BT "
               "in the requested direction (b2 end %.3g)", s, dir, b2end);
    check_true(T, !find_special(F, CONT_CD2_BT, &r), "BT s=%+g dir %+d: BT "
               "not reported twice", s, dir);
  }

  /* fold curve through BT from b2 = -1: BT located there too */
  double xf[2] = {0.5, 0.0}, pf[2] = {0.25, -1.0};
  st = cont_curve2_run(F, xf, pf, NULL, -1);
  check_true(T, st == CONT_SUCCESS, "BT s=%+g: fold curve through BT", s);
  check_true(T, find_special(F, CONT_CD2_BT, &r), "BT s=%+g: BT on fold curve",
             s);
  check_close(T, r.p1, 0.0, 0, 1e-6, "BT s=%+g: BT b1 (fold)", s);
  check_close(T, r.p2, 0.0, 0, 1e-6, "BT s=%+g: BT b2 (fold)", s);
  check_close(T, r.nf2 * r.nf1, s, 1e-6, 0, "BT s=%+g: a b = s (fold)", s);
  check_true(T, !find_special(F, CONT_CD2_CUSP, &r), "BT s=%+g: no cusp", s);

  /* past BT: the same system, continued, describes neutral saddles */
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.stop_at_bt = 0;
  cont_curve2 *N = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, 0, 1, &par);
  check_true(T, N != NULL, "BT s=%+g: workspace (stop_at_bt = 0)", s);
  if (N) {
    cont_curve2_set_box(N, 3, -2.5, 1.5);
    st = cont_curve2_run(N, x, p, NULL, +1);
    check_true(T, st == CONT_SUCCESS && cont_curve2_stop_reason(N) ==
                      CONT_CURVE_BOX, "BT s=%+g: continued past BT to the box",
               s);
    int bad = 0, nns = 0, nh = 0;
    double kerr = 0.0;
    for (int i = 0; i < cont_curve2_npoints(N); i++) {
      cont_curve2_point(N, i, &r);
      kerr = fmax(kerr, fabs(r.kappa + r.p2));
      if (r.label == CONT_CD2_H) {
        nh++;
        if (r.p2 > 0) bad++;
      } else if (r.label == CONT_CD2_NS) {
        nns++;
        if (r.p2 < 0) bad++;
      }
    }
    check_true(T, nh > 5 && nns > 5 && bad == 0, "BT s=%+g: H for b2 < 0 (%d), "
               "NS for b2 > 0 (%d), %d mislabelled", s, nh, nns, bad);
    check_le(T, kerr, 1e-8, "BT s=%+g: kappa = -b2 on both sides", s);
    check_true(T, find_special(N, CONT_CD2_BT, &r) && fabs(r.p2) < 1e-6,
               "BT s=%+g: BT still located when continuing", s);
    check_true(T, !find_special(N, CONT_CD2_GH, &r), "BT s=%+g: no GH across "
               "BT", s);
    cont_curve2_free(N);
  }
  cont_curve2_free(F);
  cont_curve2_free(H);
}

int main(void) {
  check_tally T = {0, 0};
  cusp_tests(&T);
  bt_tests(&T, +1.0);
  bt_tests(&T, -1.0);
  return check_done(&T);
}
