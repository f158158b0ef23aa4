/* test_codim2_chain.c -- cont_curve2_chain on the ab problem
 * (docs/benchmarks.md) in the (Da, B) plane: from the Hopf point at B = 14 in
 * both directions, the chain must trace the Hopf curve to BT at
 * (e^{-4/3}/3, 64/3) on one side (stopping there) and through GH and its B
 * minimum 6 + sqrt(20) on the other, then hand over at BT to the fold curve
 * in both directions without being asked: one fold curve reaches the cusp
 * (e^{-2}, 16), every fold point is on the closed form
 * B u1^2 - B u1 + (1 + beta) = 0, every Hopf point on
 * B u1^2 - (B + beta + 1) u1 + (beta + 2) = 0.  Also: a fold start hands
 * over nothing, max_curves truncates, bad input is refused; and a Hopf
 * curve with a BT point at each end whose fold curve joins the two
 *   x' = y,  y' = b1 + b2 x + x^2 + (x - b2^2/4 + 1) y
 * (fold b1 = b2^2/4; Hopf x = b2^2/4 - 1 with g' = b2 + 2x < 0, i.e.
 * b2 in (-1 - sqrt5, -1 + sqrt5); BT at both ends): the second BT lies on
 * the fold curve handed over at the first and is not handed over again. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ab_problem.h"
#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_status.h"

enum { P_DA, P_B, P_BETA, NP };


/* max over the curve's points of the closed-form errors */
static double curve_error(const cont_curve2 *W, int kind) {
  double e = 0.0;
  cont_curve2_record r;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    double u1 = r.x[0], B = r.p2;
    e = fmax(e, fabs(r.x[1] - B * u1 / 4));                       /* u2 */
    e = fmax(e, fabs(r.p1 - u1 * exp(-r.x[1]) / (1 - u1)));       /* Da */
    if (kind == CONT_CURVE2_FOLD)
      e = fmax(e, fabs(B * u1 * u1 - B * u1 + 4) / B);
    else if (r.label == CONT_CD2_H)
      e = fmax(e, fabs(B * u1 * u1 - (B + 4) * u1 + 5) / B);
  }
  return e;
}

static int find(const cont_curve2 *W, int label, cont_curve2_record *r) {
  for (int k = 0; k < cont_curve2_nspecial(W); k++)
    if (cont_curve2_special(W, k, r) == CONT_SUCCESS && r->label == label &&
        r->status == CONT_SUCCESS)
      return 1;
  return 0;
}

static void boxes(cont_curve2_chain *C) {
  cont_curve2_chain_set_box(C, 2, 1e-3, 1.0);  /* Da */
  cont_curve2_chain_set_box(C, 3, 5.0, 40.0);  /* B */
}

static void from_hopf(check_tally *T) {
  cont_problem P = {2, NP, ab_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_curve2_chain *C = cont_curve2_chain_alloc(&P, P_DA, P_B, NULL, 8);
  check_true(T, C != NULL, "chain allocated");
  if (!C) return;
  boxes(C);
  double x[2] = {0.4059553721 + 0.002, 14 * 0.4059553721 / 4 - 0.003};
  double p[NP] = {0.1650420453 * 0.998, 14.01, 3.0};
  int st = cont_curve2_chain_run(C, CONT_CURVE2_HOPF, x, p, NULL, 0);
  check_true(T, st == CONT_SUCCESS, "Hopf start, both directions: chain runs "
             "(%s)", cont_strerror(st));
  int nc = cont_curve2_chain_ncurves(C);
  check_true(T, nc == 4 && !cont_curve2_chain_truncated(C),
             "4 curves: 2 Hopf directions + 2 fold directions from BT (got %d)",
             nc);
  if (nc != 4) goto out;
  int kinds_ok = 1, hb = -1;
  for (int i = 0; i < 4; i++) {
    int want = i < 2 ? CONT_CURVE2_HOPF : CONT_CURVE2_FOLD;
    kinds_ok &= cont_curve2_chain_kind(C, i) == want &&
                cont_curve2_chain_status(C, i) == CONT_SUCCESS;
    if (i < 2 && cont_curve2_stop_reason(cont_curve2_chain_curve(C, i)) ==
                     CONT_CURVE2_STOP_BT)
      hb = i;
  }
  check_true(T, kinds_ok, "kinds Hopf, Hopf, fold, fold; every status 0");
  check_true(T, hb == 0 && cont_curve2_chain_direction(C, 0) == -1,
             "the Da-down Hopf curve (curve %d) stopped at BT", hb);
  check_true(T, cont_curve2_chain_parent(C, 2) == 0 &&
                    cont_curve2_chain_parent(C, 3) == 0 &&
                    cont_curve2_chain_parent(C, 0) == -1 &&
                    cont_curve2_chain_parent(C, 1) == -1,
             "fold curves handed over from curve 0; Hopf curves are starts");
  check_true(T, cont_curve2_chain_direction(C, 2) == -1 &&
                    cont_curve2_chain_direction(C, 3) == +1,
             "fold curves in directions -1, +1");
  cont_curve2_record r;
  const cont_curve2 *H0 = cont_curve2_chain_curve(C, 0),
                    *H1 = cont_curve2_chain_curve(C, 1);
  double bt_da = exp(-4.0 / 3.0) / 3.0, bt_b = 64.0 / 3.0;
  check_true(T, find(H0, CONT_CD2_BT, &r), "BT on the Hopf curve");
  check_close(T, r.p1, bt_da, 0, 1e-6, "BT Da");
  check_close(T, r.p2, bt_b, 0, 1e-6, "BT B");
  check_true(T, find(H1, CONT_CD2_GH, &r), "GH on the other Hopf direction");
  check_close(T, r.p2, 11.0158490927, 0, 1e-6, "GH B");
  check_true(T, find(H1, CONT_CD2_TURN2, &r), "B minimum on the Hopf curve");
  check_close(T, r.p2, 6 + sqrt(20.0), 0, 1e-6, "B minimum = 6 + sqrt 20");
  check_le(T, fmax(curve_error(H0, CONT_CURVE2_HOPF),
                   curve_error(H1, CONT_CURVE2_HOPF)), 1e-8,
           "Hopf curves on the closed form");
  int cusp = 0, b_above = 0;
  for (int i = 2; i < 4; i++) {
    const cont_curve2 *F = cont_curve2_chain_curve(C, i);
    check_le(T, curve_error(F, CONT_CURVE2_FOLD), 1e-8,
             "fold curve %d: %d points on the closed form", i,
             cont_curve2_npoints(F));
    cont_curve2_point(F, 0, &r);
    check_close(T, r.p2, bt_b, 0, 1e-6, "fold curve %d starts at BT", i);
    check_true(T, !find(F, CONT_CD2_BT, &r), "fold curve %d: BT not "
               "reported again at its start", i);
    if (find(F, CONT_CD2_CUSP, &r)) {
      cusp++;
      check_close(T, r.p2, 16.0, 0, 1e-6, "cusp B");
      check_close(T, r.p1, exp(-2.0), 0, 1e-6, "cusp Da");
    }
    cont_curve2_point(F, cont_curve2_npoints(F) - 1, &r);
    if (r.p2 > 39.0 && fabs(r.x[0] - (1 - sqrt(1 - 16 / r.p2)) / 2) < 1e-6)
      b_above++; /* the BT branch u1 = (1 - sqrt(1 - 16/B))/2 up to B = 40 */
  }
  check_true(T, cusp == 1, "exactly one fold direction reaches the cusp");
  check_true(T, b_above == 1, "the other runs up the BT branch to the B box");
  /* the tables of a chain curve follow the output policy */
  FILE *fp = tmpfile();
  int w = cont_curve2_write_tsv(fp, cont_curve2_chain_curve(C, 2), NULL, NULL);
  rewind(fp);
  char line[4096];
  int nan_lines = 0;
  while (fgets(line, sizeof line, fp))
    if (line[0] != '#' && (strstr(line, "nan") || strstr(line, "inf")))
      nan_lines++;
  fclose(fp);
  check_true(T, w == CONT_SUCCESS && nan_lines == 0,
             "fold curve TSV written, no nan/inf");
out:
  cont_curve2_chain_free(C);
}

static void from_fold_and_limits(check_tally *T) {
  cont_problem P = {2, NP, ab_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_curve2_chain *C = cont_curve2_chain_alloc(&P, P_DA, P_B, NULL, 8);
  boxes(C);
  /* fold at B = 17, u1 = 0.3787321875 */
  double u1 = 0.3787321875, x[2] = {u1, 17 * u1 / 4};
  double p[NP] = {u1 * exp(-x[1]) / (1 - u1), 17.0, 3.0};
  int st = cont_curve2_chain_run(C, CONT_CURVE2_FOLD, x, p, NULL, 0);
  check_true(T, st == CONT_SUCCESS && cont_curve2_chain_ncurves(C) == 2,
             "fold start, both directions: 2 curves, no hand-over (%s, %d)",
             cont_strerror(st), cont_curve2_chain_ncurves(C));
  int bt = 0;
  cont_curve2_record r;
  for (int i = 0; i < cont_curve2_chain_ncurves(C); i++)
    bt += find(cont_curve2_chain_curve(C, i), CONT_CD2_BT, &r);
  check_true(T, bt == 1, "the fold curve passes BT (located on one "
             "direction, got %d)", bt);
  cont_curve2_chain_free(C);

  C = cont_curve2_chain_alloc(&P, P_DA, P_B, NULL, 2);
  boxes(C);
  double xh[2] = {0.4059553721, 14 * 0.4059553721 / 4};
  double ph[NP] = {0.1650420453, 14.0, 3.0};
  st = cont_curve2_chain_run(C, CONT_CURVE2_HOPF, xh, ph, NULL, 0);
  check_true(T, st == CONT_SUCCESS && cont_curve2_chain_ncurves(C) == 2 &&
                    cont_curve2_chain_truncated(C),
             "max_curves = 2: the hand-over is skipped and reported");
  check_true(T, cont_curve2_chain_run(C, 7, xh, ph, NULL, 0) == CONT_EINVAL &&
                    cont_curve2_chain_run(C, CONT_CURVE2_HOPF, xh, ph, NULL,
                                          2) == CONT_EINVAL &&
                    cont_curve2_chain_run(C, CONT_CURVE2_HOPF, NULL, ph, NULL,
                                          1) == CONT_EINVAL,
             "run: bad kind, direction, NULL x -> CONT_EINVAL");
  check_true(T, cont_curve2_chain_curve(C, 5) == NULL &&
                    cont_curve2_chain_status(C, -1) == CONT_EINVAL,
             "accessors: index out of range handled");
  check_true(T, cont_curve2_chain_set_box(C, 4, 0, 1) == CONT_EINVAL &&
                    cont_curve2_chain_set_box(C, 2, 1, 0) == CONT_EINVAL,
             "set_box: bad component / empty interval -> CONT_EINVAL");
  cont_curve2_chain_free(C);
  check_true(T, cont_curve2_chain_alloc(&P, P_DA, P_DA, NULL, 4) == NULL &&
                    cont_curve2_chain_alloc(&P, P_DA, P_B, NULL, 0) == NULL &&
                    cont_curve2_chain_alloc(NULL, P_DA, P_B, NULL, 4) == NULL,
             "alloc: ip1 = ip2, max_curves 0, NULL problem -> NULL");
}

static int two_bt_f(const double *u, const double *p, double *f, void *d) {
  (void)d;
  f[0] = u[1];
  f[1] = p[0] + p[1] * u[0] + u[0] * u[0] +
         (u[0] - p[1] * p[1] / 4 + 1) * u[1];
  return 0;
}

static void two_bt(check_tally *T) {
  cont_problem P = {2, 2, two_bt_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_curve2_chain *C = cont_curve2_chain_alloc(&P, 0, 1, NULL, 8);
  cont_curve2_chain_set_box(C, 2, -10.0, 10.0);
  cont_curve2_chain_set_box(C, 3, -5.0, 3.0);
  double b2 = -1.0, xe = b2 * b2 / 4 - 1, x[2] = {xe, 0.0};
  double p[2] = {-b2 * xe - xe * xe, b2};
  int st = cont_curve2_chain_run(C, CONT_CURVE2_HOPF, x, p, NULL, 0);
  int nc = cont_curve2_chain_ncurves(C);
  check_true(T, st == CONT_SUCCESS, "two BT: chain runs (%s)",
             cont_strerror(st));
  check_true(T, nc == 4, "two BT: 2 Hopf + 2 fold curves, the second BT not "
             "handed over again (got %d curves)", nc);
  double bta = -1 - sqrt(5.0), btb = -1 + sqrt(5.0);
  int stopped = 0, second_on_fold = 0;
  cont_curve2_record r;
  /* the BT where curve 0 (handed over first) stopped; the other one must
   * turn up on a fold curve */
  double first = NAN;
  if (nc > 0) {
    const cont_curve2 *H = cont_curve2_chain_curve(C, 0);
    for (int k = 0; k < cont_curve2_nspecial(H); k++)
      if (cont_curve2_special(H, k, &r) == CONT_SUCCESS &&
          r.label == CONT_CD2_BT)
        first = r.p2;
  }
  int first_a = fabs(first - bta) < 1e-6;
  check_true(T, first_a || fabs(first - btb) < 1e-6, "two BT: curve 0 ends "
             "at a BT (b2 = %.9f)", first);
  double other = first_a ? btb : bta;
  for (int i = 0; i < nc; i++) {
    const cont_curve2 *W = cont_curve2_chain_curve(C, i);
    if (cont_curve2_chain_kind(C, i) == CONT_CURVE2_HOPF) {
      stopped += cont_curve2_stop_reason(W) == CONT_CURVE2_STOP_BT;
      continue;
    }
    for (int k = 0; k < cont_curve2_nspecial(W); k++)
      if (cont_curve2_special(W, k, &r) == CONT_SUCCESS &&
          r.label == CONT_CD2_BT && r.status == CONT_SUCCESS &&
          fabs(r.p2 - other) < 1e-6 && fabs(r.p1 - other * other / 4) < 1e-6)
        second_on_fold++;
  }
  check_true(T, stopped == 2, "two BT: both Hopf directions stop at BT");
  check_true(T, second_on_fold == 1, "two BT: the other BT (b2 = %.6f) "
             "located on a fold curve handed over at the first", other);
  if (nc > 2) {
    cont_curve2_point(cont_curve2_chain_curve(C, 2), 0, &r);
    check_close(T, r.p2, first, 0, 1e-9, "two BT: fold curves start at "
                "curve 0's BT");
  }
  cont_curve2_chain_free(C);
}

int main(void) {
  check_tally T = {0, 0};
  from_hopf(&T);
  from_fold_and_limits(&T);
  two_bt(&T);
  return check_done(&T);
}
