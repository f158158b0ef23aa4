/* test_codim2_ab.c -- fold and Hopf curves of the A->B reaction (ab) in the
 * (Da, B) plane, docs/benchmarks.md: BT at (e^{-4/3}/3, 64/3), cusp at
 * (e^{-2}, 16) with u = (1/2, 2), generalised Hopf at B = 11.0158490927,
 * Da = 0.2789854145, the Hopf curve's minimum B = 6 + sqrt(20) at
 * Da = 0.3663016744 followed through; every curve point checked against the
 * closed forms (equilibrium, fold / Hopf relation); omega^2 = det J and l1
 * cross-checked with the codim-1 routine (independent eigenvector path). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_codim1.h"
#include "cont/cont_codim2.h"
#include "cont/cont_equilibrium.h"
#include <string.h>
#include "cont/cont_status.h"
#include "ab_problem.h"

enum { P_DA, P_B, P_BETA, NP };

/* u1' = -u1 + Da (1-u1) e^{u2},  u2' = -u2 + Da B (1-u1) e^{u2} - beta u2 */

static cont_problem ab_problem(int exact) {
  cont_problem P = {0};
  P.n = 2;
  P.np = NP;
  P.f = ab_f;
  P.jac = ab_jac;
  if (exact) {
    P.B = ab_B;
    P.C = ab_C;
  }
  return P;
}

/* Largest deviation of the stored points from the closed forms:
 * equilibrium  u2 = B u1 / (1+beta),  Da = u1 e^{-u2} / (1-u1);
 * fold   B u1^2 - B u1 + (1+beta) = 0;
 * Hopf   B u1^2 - (B+beta+1) u1 + (beta+2) = 0. */
static double closed_form_error(const cont_curve2 *W, int kind, int *nlab) {
  double err = 0.0, beta = 3.0;
  *nlab = 0;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_record r;
    cont_curve2_point(W, i, &r);
    double u1 = r.x[0], u2 = r.x[1], Da = r.p1, B = r.p2;
    double e1 = fabs(u2 - B * u1 / (1 + beta));
    double e2 = fabs(Da - u1 * exp(-u2) / (1 - u1));
    double e3 = kind == CONT_CURVE2_FOLD
                    ? fabs(B * u1 * u1 - B * u1 + (1 + beta))
                    : fabs(B * u1 * u1 - (B + beta + 1) * u1 + (beta + 2));
    err = fmax(err, fmax(e1, fmax(e2, e3 / (1 + B))));
    if (r.label == (kind == CONT_CURVE2_FOLD ? CONT_CD2_LP : CONT_CD2_H))
      (*nlab)++;
  }
  return err;
}

static int find_special(const cont_curve2 *W, int label, cont_curve2_record *r) {
  for (int i = 0; i < cont_curve2_nspecial(W); i++) {
    cont_curve2_special(W, i, r);
    if (r->label == label && r->status == CONT_SUCCESS) return 1;
  }
  return 0;
}

static int count_special(const cont_curve2 *W, int label) {
  int c = 0;
  cont_curve2_record r;
  for (int i = 0; i < cont_curve2_nspecial(W); i++) {
    cont_curve2_special(W, i, &r);
    if (r.label == label) c++;
  }
  return c;
}

static void box(cont_curve2 *W) {
  cont_curve2_set_box(W, 2, 1e-3, 1.0);  /* Da */
  cont_curve2_set_box(W, 3, 5.0, 40.0);  /* B */
}

static void fold_curves(check_tally *T, int exact) {
  const char *tag = exact ? "exact B,C" : "FD B,C";
  cont_problem P = ab_problem(exact);
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, P_DA, P_B, NULL);
  check_true(T, W != NULL, "[%s] fold workspace allocated", tag);
  if (!W) return;
  box(W);
  /* start near the B = 17 fold (u1 = 0.3787321875): perturbed, Newton first */
  double B = 17.0, u1 = 0.5 * (1 - sqrt(1 - 16 / B));
  double p[NP] = {u1 * exp(-B * u1 / 4) / (1 - u1) * 1.002, B * 0.999, 3.0};
  double x[2] = {u1 + 0.003, B * u1 / 4 - 0.002};
  cont_curve2_record r;

  /* towards smaller Da: the BT point */
  int st = cont_curve2_run(W, x, p, NULL, -1);
  check_true(T, st == CONT_SUCCESS, "[%s] fold curve to BT runs (%s)", tag,
             cont_strerror(st));
  int nlp;
  double err = closed_form_error(W, CONT_CURVE2_FOLD, &nlp);
  check_le(T, err, 1e-8, "[%s] fold curve (Da down): %d points on the "
           "closed-form fold", tag, nlp);
  check_true(T, nlp > 10, "[%s] fold curve has regular LP points", tag);
  check_true(T, find_special(W, CONT_CD2_BT, &r), "[%s] BT found on fold curve",
             tag);
  check_close(T, r.p1, exp(-4.0 / 3.0) / 3.0, 0, 1e-6, "[%s] BT Da (fold)", tag);
  check_close(T, r.p2, 64.0 / 3.0, 0, 1e-6, "[%s] BT B (fold)", tag);
  check_close(T, r.x[0], 0.25, 0, 1e-6, "[%s] BT u1 (fold)", tag);
  check_close(T, r.x[1], 4.0 / 3.0, 0, 1e-6, "[%s] BT u2 (fold)", tag);
  /* BT normal form by hand: at u = (1/4, 4/3), Da e^{u2} = 1/3,
   * J = [-4/3 1/4; -64/9 4/3], q0 = (3, 16)/sqrt(265), p1 ~ (16, -3):
   * a = 64/(3 sqrt 265), b = 176/(3 sqrt 265) */
  check_close(T, r.nf1, 64 / (3 * sqrt(265.0)), 1e-6, 0, "[%s] BT a", tag);
  check_close(T, r.nf2, 176 / (3 * sqrt(265.0)), 1e-6, 0, "[%s] BT b", tag);
  check_true(T, count_special(W, CONT_CD2_CUSP) == 0,
             "[%s] no cusp on the BT side", tag);

  /* towards larger Da: the cusp */
  st = cont_curve2_run(W, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "[%s] fold curve to cusp runs (%s)", tag,
             cont_strerror(st));
  err = closed_form_error(W, CONT_CURVE2_FOLD, &nlp);
  check_le(T, err, 1e-8, "[%s] fold curve (Da up): %d points on the closed "
           "form", tag, nlp);
  check_true(T, find_special(W, CONT_CD2_CUSP, &r), "[%s] cusp found", tag);
  check_close(T, r.p1, exp(-2.0), 0, 1e-6, "[%s] cusp Da", tag);
  check_close(T, r.p2, 16.0, 0, 1e-6, "[%s] cusp B", tag);
  check_close(T, r.x[0], 0.5, 0, 1e-6, "[%s] cusp u1", tag);
  check_close(T, r.x[1], 2.0, 0, 1e-6, "[%s] cusp u2", tag);
  /* by hand: J = [-2 1/2; -16 4], q = (1,4)/sqrt17, p = (8,-1) sqrt17/4,
   * B(q,q) = 0, c = <p, C(q,q,q)>/6 = 16/51 */
  check_close(T, r.nf1, 16.0 / 51.0, 1e-6, 0, "[%s] cusp coefficient c", tag);
  /* the cusp is also the minimum of B along the fold curve */
  check_true(T, find_special(W, CONT_CD2_TURN2, &r), "[%s] B extremum at the "
             "cusp", tag);
  check_close(T, r.p2, 16.0, 0, 1e-6, "[%s] B extremum value", tag);
  cont_curve2_free(W);
}

static void hopf_curves(check_tally *T, int exact) {
  const char *tag = exact ? "exact B,C" : "FD B,C";
  cont_problem P = ab_problem(exact);
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, P_DA, P_B, NULL);
  cont_curve2 *F = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, P_DA, P_B, NULL);
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_codim1 *C1 = cont_codim1_alloc(E, NULL);
  check_true(T, W && F && E && C1, "[%s] Hopf workspaces allocated", tag);
  if (!W || !F || !E || !C1) return;
  box(W);
  box(F);
  /* start at the B = 14 Hopf point u1 = 0.4059553721, slightly off */
  double x[2] = {0.4059553721 + 0.002, 14 * 0.4059553721 / 4 - 0.003};
  double p[NP] = {0.1650420453 * 0.998, 14.01, 3.0};
  cont_curve2_record r;

  /* Da up: GH, then the B minimum, then on until B leaves the box */
  int st = cont_curve2_run(W, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "[%s] Hopf curve (Da up) runs (%s)", tag,
             cont_strerror(st));
  int nh;
  double err = closed_form_error(W, CONT_CURVE2_HOPF, &nh);
  check_le(T, err, 1e-8, "[%s] Hopf curve: %d points on the closed form", tag,
           nh);
  /* omega^2 = det J at every Hopf point; l1 against the codim-1 routine */
  double werr = 0.0, lerr = 0.0, J[4];
  int nl1 = 0, below = 0, above = 0;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    double pp[NP] = {r.p1, r.p2, 3.0};
    ab_jac(r.x, pp, J, NULL);
    double det = J[0] * J[3] - J[1] * J[2];
    werr = fmax(werr, fabs(r.kappa - det) / det);
    if (r.x[0] < 0.6909830056) below++; else above++;
    if (r.label == CONT_CD2_H && isfinite(r.l1) && i % 5 == 0) {
      double om, l1;
      if (cont_hopf_l1(C1, r.x, pp, r.omega, &om, &l1) == CONT_SUCCESS) {
        lerr = fmax(lerr, fabs(l1 - r.l1) / fmax(fabs(l1), 1e-2));
        nl1++;
      }
    }
  }
  check_le(T, werr, 1e-8, "[%s] kappa = omega^2 = det J along the curve", tag);
  check_true(T, nl1 > 5, "[%s] l1 cross-checked at %d points", tag, nl1);
  check_le(T, lerr, 1e-6,
           "[%s] l1 (invariant plane) = l1 (codim-1 eigenvectors)", tag);
  check_true(T, below > 5 && above > 5, "[%s] curve on both sides of the B "
             "minimum (%d / %d points)", tag, below, above);
  check_true(T, find_special(W, CONT_CD2_GH, &r), "[%s] GH found", tag);
  check_close(T, r.p2, 11.0158490927, 0, 1e-6, "[%s] GH B", tag);
  check_close(T, r.p1, 0.2789854145, 0, 1e-6, "[%s] GH Da", tag);
  check_le(T, fabs(r.l1), 1e-6, "[%s] l1 = 0 at GH", tag);
  check_true(T, count_special(W, CONT_CD2_GH) == 1, "[%s] exactly one GH", tag);
  check_true(T, find_special(W, CONT_CD2_TURN2, &r), "[%s] B minimum located",
             tag);
  check_close(T, r.p2, 6 + sqrt(20.0), 0, 1e-6, "[%s] minimum B = 6 + sqrt 20",
              tag);
  check_close(T, r.p1, 0.3663016744, 0, 1e-6, "[%s] Da at the B minimum", tag);
  check_true(T, count_special(W, CONT_CD2_BT) == 0, "[%s] no BT on this side",
             tag);

  /* Da down: BT, where the curve stops and hands over to the fold curve */
  st = cont_curve2_run(W, x, p, NULL, -1);
  check_true(T, st == CONT_SUCCESS, "[%s] Hopf curve (Da down) runs (%s)", tag,
             cont_strerror(st));
  check_true(T, cont_curve2_stop_reason(W) == CONT_CURVE2_STOP_BT,
             "[%s] Hopf curve stopped at BT for hand-over", tag);
  check_true(T, find_special(W, CONT_CD2_BT, &r), "[%s] BT found on Hopf curve",
             tag);
  check_close(T, r.p1, exp(-4.0 / 3.0) / 3.0, 0, 1e-6, "[%s] BT Da (Hopf)", tag);
  check_close(T, r.p2, 64.0 / 3.0, 0, 1e-6, "[%s] BT B (Hopf)", tag);
  check_le(T, fabs(r.kappa), 1e-6, "[%s] kappa = 0 at BT", tag);
  int ns = 0;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    if (r.label == CONT_CD2_NS) ns++;
  }
  check_true(T, ns == 0, "[%s] no neutral saddle before BT", tag);
  /* hand-over: fold curve from the BT point, towards the cusp */
  st = cont_curve2_handover(F, W, +1);
  check_true(T, st == CONT_SUCCESS, "[%s] hand-over to fold curve (%s)", tag,
             cont_strerror(st));
  while (cont_curve2_test(F) == CONT_CONTINUE && !st) st = cont_curve2_iterate(F);
  check_true(T, st == CONT_SUCCESS, "[%s] fold curve from BT runs", tag);
  err = closed_form_error(F, CONT_CURVE2_FOLD, &nh);
  check_le(T, err, 1e-8, "[%s] fold curve from BT on the closed form", tag);
  check_true(T, count_special(F, CONT_CD2_BT) == 0,
             "[%s] BT not reported again at the fold-curve start", tag);
  check_true(T, find_special(F, CONT_CD2_CUSP, &r), "[%s] fold curve from BT "
             "reaches the cusp", tag);
  check_close(T, r.p2, 16.0, 0, 1e-6, "[%s] cusp B (after hand-over)", tag);
  cont_codim1_free(C1);
  cont_eval_free(E);
  cont_curve2_free(F);
  cont_curve2_free(W);
}


/* Start functions from the codim-1 points of a one-parameter run in Da at
 * B = 17 (cont_equilibrium.h): the located LP with its tangent as null
 * vector, and the located HB; both curves must reach BT. */
static void from_codim1(check_tally *T) {
  cont_problem P = ab_problem(1);
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = E ? cont_eq_alloc(E, P_DA, NULL) : NULL;
  cont_curve2 *F = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, P_DA, P_B, NULL);
  cont_curve2 *H = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, P_DA, P_B, NULL);
  cont_codim1 *C1 = E ? cont_codim1_alloc(E, NULL) : NULL;
  check_true(T, E && b && F && H && C1, "codim-1 start: workspaces");
  if (!E || !b || !F || !H || !C1) return;
  box(F);
  box(H);
  cont_eq_set_pbox(b, 0.02, 0.125);
  double x0[2] = {0.06, 0.25}, p0[NP] = {0.05, 17.0, 3.0};
  int st = cont_eq_run(b, x0, p0, +1);
  check_true(T, st == CONT_SUCCESS, "codim-1 start: equilibrium run (%s)",
             cont_strerror(st));
  int got_lp = 0, got_hb = 0;
  cont_curve2_record r;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_special sp;
    cont_eq_get_special(b, s, &sp);
    if (sp.status != CONT_SUCCESS) continue;
    if (sp.type == CONT_SP_FOLD && !got_lp) {
      got_lp = 1;
      st = cont_curve2_run(F, sp.x, sp.p, sp.t, -1);
      check_true(T, st == CONT_SUCCESS, "fold curve from the located LP runs "
                 "(%s)", cont_strerror(st));
      check_true(T, find_special(F, CONT_CD2_BT, &r), "fold curve from LP: BT");
      check_close(T, r.p1, exp(-4.0 / 3.0) / 3.0, 0, 1e-6, "from LP: BT Da");
      check_close(T, r.p2, 64.0 / 3.0, 0, 1e-6, "from LP: BT B");
      /* fold coefficient a against the codim-1 routine */
      double aerr = 0.0;
      int na = 0;
      for (int i = 0; i < cont_curve2_npoints(F); i += 7) {
        cont_curve2_point(F, i, &r);
        double pp[NP] = {r.p1, r.p2, 3.0}, a1, v0[2] = {1.0, 0.37};
        if (r.label != CONT_CD2_LP || !isfinite(r.a) || fabs(r.x[0] - 0.25) <
            0.02)
          continue;
        if (cont_fold_coefficient(C1, r.x, pp, v0, &a1, NULL, NULL)) continue;
        aerr = fmax(aerr, fabs(a1 - r.a) / fmax(fabs(a1), 1e-3));
        na++;
      }
      check_true(T, na > 5, "fold coefficient compared at %d points", na);
      check_le(T, aerr, 1e-6, "fold coefficient a = codim-1 routine's");
    }
    if (sp.type == CONT_SP_HOPF && !got_hb) {
      got_hb = 1;
      st = cont_curve2_run(H, sp.x, sp.p, NULL, -1);
      check_true(T, st == CONT_SUCCESS, "Hopf curve from the located HB runs "
                 "(%s)", cont_strerror(st));
      check_true(T, find_special(H, CONT_CD2_BT, &r), "Hopf curve from HB: BT");
      check_close(T, r.p1, exp(-4.0 / 3.0) / 3.0, 0, 1e-6, "from HB: BT Da");
      check_close(T, r.p2, 64.0 / 3.0, 0, 1e-6, "from HB: BT B");
    }
  }
  check_true(T, got_lp && got_hb, "codim-1 run located LP and HB at B = 17");

  /* TSV tables of the Hopf curve */
  FILE *fp = tmpfile();
  check_true(T, fp != NULL, "tmpfile");
  if (fp) {
    const char *pn[NP] = {"Da", "B", "beta"}, *xn[2] = {"u1", "u2"};
    int w1 = cont_curve2_write_tsv(fp, H, xn, pn);
    int w2 = cont_curve2_write_special_tsv(fp, H, xn, pn);
    check_true(T, w1 == CONT_SUCCESS && w2 == CONT_SUCCESS, "TSV written");
    rewind(fp);
    char line[4096];
    int rows = 0, hdr = 0, tabs_hdr = -1, bad_cols = 0, table = 0, bt_rows = 0;
    int first_ok = 0, stopped = 0;
    while (fgets(line, sizeof line, fp)) {
      int tabs = 0;
      for (char *c = line; *c; c++) tabs += *c == '\t';
      if (!strcmp(line, "# columns:\trow\tDa\tB\tu1\tu2\tkappa\tomega\tl1\tt_p1"
                        "\tt_p2\tlabel\n")) {
        hdr++;
        tabs_hdr = tabs - 1; /* the tab after "# columns:" */
        continue;
      }
      if (line[0] == '#') {
        if (!strcmp(line, "# cont-curve2 2\n")) first_ok = 1, table = 1;
        if (!strcmp(line, "# cont-special2 2\n")) table = 2;
        if (!strncmp(line, "# stopped: Bogdanov-Takens", 26)) stopped++;
        continue;
      }
      if (table == 1) {
        rows++;
        if (tabs != tabs_hdr) bad_cols++;
      }
      if (table == 2 && !strncmp(line, "BT\thopf", 7)) bt_rows++;
    }
    fclose(fp);
    check_true(T, first_ok && hdr == 1, "TSV: format line and column header");
    check_true(T, rows == cont_curve2_npoints(H) && bad_cols == 0,
               "TSV: %d rows of %d columns", rows, tabs_hdr + 1);
    check_true(T, bt_rows == 1, "TSV: BT row in the special table");
    check_true(T, stopped == 2, "TSV: stop reason in both tables");
  }
  cont_codim1_free(C1);
  cont_curve2_free(H);
  cont_curve2_free(F);
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  fold_curves(&T, 1);
  hopf_curves(&T, 1);
  fold_curves(&T, 0);
  hopf_curves(&T, 0);
  from_codim1(&T);
  return check_done(&T);
}
