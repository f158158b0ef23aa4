/* test_po_branch.c -- cycle continuation (cont_po_branch.h) on the tracer:
 *  - Bautin (l = 1.3): the branch born at the subcritical Hopf point mu = 0
 *    has r^2 = (l -+ sqrt(l^2 + 4 mu))/2 and T = 2 pi at every row, its fold
 *    of cycles at mu = -l^2/4 with r^2 = l/2 and multiplier 1 there, and the
 *    multiplier exp(4 pi s (l - 2 s)) at the user events mu = -0.2137 on
 *    both the inner and the outer cycle;
 *  - Brusselator (A = 1.17): the cycle born at B = 1 + A^2 has T -> 2 pi/A
 *    and mean-square amplitude / (B - B_H) -> -1/(A l1) (l1 from the
 *    equilibrium engine); collocation = shooting at a located user event;
 *  - the circle phi' = omega - sin phi (angle variable, shift 2 pi, padded
 *    with y' = -0.7 y): T = 2 pi/sqrt(omega^2 - 1) along the branch, the
 *    multiplier exp(-0.7 T), shooting = collocation, the divergence of T
 *    stops the run (IP) with the square-root law and p* = 1;
 *  - a cycle family ending at a homoclinic loop (saddle eigenvalues +-1),
 *    started from an integrated orbit: the log law T = a - ln|h| with
 *    p* = 0 and b = 1;
 *  - the tables: no nan, a "# stopped:" footer; a failing f (fatal or
 *    recoverable) mid-branch keeps the rows before it and the table says so;
 *  - Chebyshev nodes; bad parameters refused. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../check.h"
#include "cont/cont_codim1.h"
#include "cont/cont_po_branch.h"
#include "po_problems.h"

/* user event: p_0 - level */
static int event_p0(const cont_po_orbit *o, double *g, void *user) {
  g[0] = o->p[0] - *(const double *)user;
  return 0;
}

static int event_p1(const cont_po_orbit *o, double *g, void *user) {
  g[0] = o->p[1] - *(const double *)user;
  return 0;
}

static double nontrivial(const cont_po_special *sp) { return sp->mu_re[1 - sp->itriv]; }

/* Table output: no "nan"/"inf" text, and the footer. */
static void check_tables(check_tally *T, const cont_po_branch *b, const char *tag) {
  char buf[1 << 16];
  FILE *fp = tmpfile();
  cont_po_write_branch(fp, b, NULL, NULL);
  cont_po_write_special(fp, b, NULL);
  rewind(fp);
  size_t len = fread(buf, 1, sizeof buf - 1, fp);
  buf[len] = 0;
  fclose(fp);
  int bad = strstr(buf, "nan") != NULL || strstr(buf, "inf\t") != NULL;
  check_true(T, !bad && strstr(buf, "# stopped:") != NULL && strstr(buf, "# cont-po-branch 2\n"),
             "%s: tables without nan, with format and stopped lines", tag);
}

static void bautin(check_tally *T) {
  double l = 1.3, p[2] = {0.0, l}, x0[2] = {0, 0}, qr[2], qi[2], om, lev = -0.2137;
  cont_problem P = {2, 2, bautin_f, bautin_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po *w = cont_po_alloc(E, NULL);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.curve.hmax = 0.05;
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 1, event_p0, &lev, &bp);
  cont_po_branch_set_pbox(b, -0.6, 0.2);
  int st = cont_po_hopf_vector(E, x0, p, 1.0, qr, qi, &om);
  check_close(T, om, 1.0, 1e-14, 0, "bautin: Hopf omega");
  st = st ? st : cont_po_branch_set_hopf(b, x0, p, om, qr, qi);
  st = st ? st : cont_po_branch_run(b);
  check_true(T, st == CONT_SUCCESS && cont_po_branch_stop_reason(b) == CONT_CURVE_BOX,
             "bautin: branch ends at the box (%s, %d rows)", cont_strerror(st),
             cont_po_branch_nrows(b));
  double eT = 0, er = 0;
  int outer_seen = 0;
  for (int r = 0; r < cont_po_branch_nrows(b); r++) {
    cont_po_row row;
    cont_po_branch_get_row(b, r, &row);
    double s = row.xmax[0] * row.xmax[0], mu = row.p[0];
    double e = fabs(mu - (s * s - l * s)); /* mu + l s - s^2 = 0, well conditioned */
    if (s > l / 2 + 0.05) outer_seen = 1;
    er = fmax(er, e), eT = fmax(eT, fabs(row.T - 2 * PO_PI));
  }
  check_le(T, er, 1e-9, "bautin: r^2 = s with mu = s^2 - l s (r^2 = (l -+ sqrt(l^2 + 4 mu))/2) on every row");
  check_le(T, eT, 1e-9, "bautin: T = 2 pi on every row");
  check_true(T, outer_seen, "bautin: the branch reaches the outer cycles");
  int nlpc = 0, nuz = 0;
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    cont_po_row row;
    cont_po_branch_get_row(b, sp.row, &row);
    double r2 = row.xmax[0] * row.xmax[0];
    if (sp.type == CONT_PO_SP_LPC) {
      nlpc++;
      check_close(T, sp.p[0], -l * l / 4, 1e-7, 0, "bautin: LPC at mu = -l^2/4");
      check_close(T, r2, l / 2, 1e-6, 0, "bautin: r^2 = l/2 at the LPC");
      check_close(T, nontrivial(&sp), 1.0, 0, 1e-6, "bautin: multiplier 1 at the LPC");
    } else if (sp.type == CONT_PO_SP_UZ) {
      nuz++;
      check_close(T, sp.p[0], lev, 1e-12, 0, "bautin: event at mu = %g", lev);
      check_close(T, nontrivial(&sp), bautin_multiplier(r2, l), 1e-7, 0,
                  "bautin: multiplier exp(4 pi s(l-2s)) at s = %.6f", r2);
    }
  }
  check_true(T, nlpc == 1 && nuz == 2, "bautin: one LPC, two events (got %d, %d)", nlpc, nuz);
  check_tables(T, b, "bautin");
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

static void brusselator(check_tally *T) {
  double A = 1.17, BH = 1 + A * A, p[2] = {A, BH}, x0[2] = {A, BH / A}, qr[2], qi[2];
  double om, l1, lev = BH + 0.213;
  cont_problem P = {2, 2, bru_f, bru_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_codim1 *c1 = cont_codim1_alloc(E, NULL);
  cont_hopf_l1(c1, x0, p, A, &om, &l1);
  cont_codim1_free(c1);
  cont_po *w = cont_po_alloc(E, NULL);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.hopf_eps = 1e-3;
  bp.curve.h0 = 1e-3;
  cont_po_branch *b = cont_po_branch_alloc(w, 1, 1, event_p1, &lev, &bp);
  cont_po_branch_set_pbox(b, BH - 0.5, BH + 0.4);
  int st = cont_po_hopf_vector(E, x0, p, A, qr, qi, &om);
  check_close(T, om, A, 1e-12, 0, "brusselator: Hopf omega = A");
  st = st ? st : cont_po_branch_set_hopf(b, x0, p, om, qr, qi);
  st = st ? st : cont_po_branch_run(b);
  check_true(T, st == CONT_SUCCESS && cont_po_branch_stop_reason(b) == CONT_CURVE_BOX,
             "brusselator: branch ends at the box (%s)", cont_strerror(st));
  cont_po_row r0, r1;
  cont_po_branch_get_row(b, 0, &r0);
  for (int r = 1; r < cont_po_branch_nrows(b); r++) /* first row 100x farther */
    if (cont_po_branch_get_row(b, r, &r1) == 0 && r1.p[1] - BH > 100 * (r0.p[1] - BH)) break;
  double d0 = r0.p[1] - BH, d1 = r1.p[1] - BH, want = -1.0 / (A * l1);
  check_true(T, d0 > 0 && d1 > d0, "brusselator: cycles for B > B_H (supercritical, l1 %.4f)", l1);
  check_close(T, r0.T, 2 * PO_PI / A, 1e-6, 0, "brusselator: T -> 2 pi/A at the first orbit");
  double q0 = r0.l2 * r0.l2 / d0, q1 = r1.l2 * r1.l2 / d1;
  printf("# amplitude^2/(B-B_H): %.8g (dB %.3g), %.8g (dB %.3g); -1/(A l1) = %.8g\n",
         q0, d0, q1, d1, want);
  check_close(T, q0, want, 1e-4, 0, "brusselator: amplitude^2 ~ (B - B_H) / (-A l1)");
  int found = 0;
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    if (sp.type != CONT_PO_SP_UZ) continue;
    found++;
    cont_po_shoot *sh = cont_po_shoot_alloc(E, NULL);
    double xs[2] = {A + 0.1, sp.p[1] / A}, pe[2] = {A, sp.p[1]};
    cont_ode *ode = cont_ode_alloc(E, NULL);
    cont_ode_flow(ode, xs, pe, 300.0, NULL); /* onto the attracting cycle */
    cont_ode_free(ode);
    st = cont_po_shoot_solve(sh, xs, sp.T, pe, NULL);
    check_true(T, st == CONT_SUCCESS, "brusselator: shooting at the event (%s)",
               cont_strerror(st));
    check_close(T, cont_po_shoot_period(sh), sp.T, 1e-8, 0,
                "brusselator: collocation period at B = %.4f = shooting period", sp.p[1]);
    cont_po_shoot_free(sh);
  }
  check_true(T, found == 1, "brusselator: one event");
  check_tables(T, b, "brusselator");
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

typedef struct {
  double T;
} angle_guess;

/* phi(s) = 2 pi s (one rotation), y = 0. */
static int guess_rotation(double s, double *x, void *user) {
  (void)user;
  x[0] = 2 * PO_PI * s;
  x[1] = 0.0;
  return 0;
}

static double circle_period(double om) { return 2 * PO_PI / sqrt(om * om - 1); }

static void circle(check_tally *T) {
  double p[2] = {1.9137, 0.7}, shift[2] = {2 * PO_PI, 0.0};
  cont_problem P = {2, 2, circle_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po *w = cont_po_alloc(E, NULL);
  cont_po_set_shift(w, shift);
  int st = cont_po_init(w, guess_rotation, NULL, 0.8 * circle_period(p[0]), p);
  st = st ? st : cont_po_solve(w, NULL);
  check_true(T, st == CONT_SUCCESS, "circle: rotation found with the shift closure (%s)",
             cont_strerror(st));
  check_close(T, cont_po_period(w), circle_period(p[0]), 1e-10, 0,
              "circle: T = 2 pi/sqrt(omega^2 - 1) at omega = %g", p[0]);
  double re[2], im[2];
  int it;
  cont_po_floquet(w, re, im, &it, NULL);
  check_close(T, re[it], 1.0, 0, 1e-9, "circle: trivial multiplier");
  check_close(T, re[1 - it], exp(-0.7 * cont_po_period(w)), 1e-8, 0,
              "circle: multiplier exp(-0.7 T)");
  cont_po_shoot *sh = cont_po_shoot_alloc(E, NULL);
  cont_po_shoot_set_shift(sh, shift);
  double xs[2] = {0.3, 0.01};
  st = cont_po_shoot_solve(sh, xs, 3.0, p, NULL);
  check_true(T, st == CONT_SUCCESS, "circle: shooting with the shift (%s)", cont_strerror(st));
  check_close(T, cont_po_shoot_period(sh), cont_po_period(w), 1e-8, 0,
              "circle: shooting period = collocation period");
  cont_po_shoot_free(sh);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.tmax = 300.0;
  bp.adapt_every = 2;
  bp.curve.hmax = 20.0; /* the period grows by hundreds: allow large steps */
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 0, NULL, NULL, &bp);
  cont_po_branch_set_pbox(b, 0.5, 3.0);
  st = cont_po_branch_set_orbit(b, -1.0);
  st = st ? st : cont_po_branch_run(b);
  check_true(T, st == CONT_SUCCESS && cont_po_branch_stop_reason(b) == CONT_PO_STOP_PERIOD,
             "circle: stops at the period bound (%s, %d rows)", cont_strerror(st),
             cont_po_branch_nrows(b));
  double eT = 0;
  for (int r = 0; r < cont_po_branch_nrows(b); r++) {
    cont_po_row row;
    cont_po_branch_get_row(b, r, &row);
    eT = fmax(eT, fabs(row.T / circle_period(row.p[0]) - 1));
  }
  check_le(T, eT, 1e-8, "circle: T = 2 pi/sqrt(omega^2 - 1) on every row (relative)");
  const cont_po_law *L = cont_po_branch_law(b);
  check_true(T, L->kind == 1, "circle: square-root (SNIC) law chosen (rms %.3g vs log %.3g)",
             L->rms_snic, L->rms_hom);
  check_close(T, L->pstar, 1.0, 0, 1e-5, "circle: p* = 1 from the law");
  check_close(T, L->coef, 2 * PO_PI / sqrt(2.0), 1e-2, 0, "circle: C = 2 pi/sqrt(2)");
  check_tables(T, b, "circle");
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

/* x' = y, y' = x - x^2 - y (H - h), H = y^2/2 - x^2/2 + x^3/3: the level
 * set H = h (-1/6 < h < 0) is an attracting cycle on which the flow is
 * Hamiltonian; at h = 0 it is the homoclinic loop of the saddle (0, 0)
 * with eigenvalues +-1, so T = a - ln|h| + o(1) (one passage near the
 * saddle, time ln(1/|h|) + const). */
static int loop_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  double H = 0.5 * x[1] * x[1] - 0.5 * x[0] * x[0] + x[0] * x[0] * x[0] / 3;
  f[0] = x[1];
  f[1] = x[0] - x[0] * x[0] - x[1] * (H - p[0]);
  return 0;
}

static void homoclinic(check_tally *T) {
  double h = -0.0713, p[1] = {h}, x0[2] = {1.2, 0.0};
  for (int it = 0; it < 60; it++) { /* x0 on H = h, y = 0, x in (1, 1.5) */
    double g = -0.5 * x0[0] * x0[0] + x0[0] * x0[0] * x0[0] / 3 - h;
    x0[0] -= g / (-x0[0] + x0[0] * x0[0]);
  }
  cont_problem P = {2, 1, loop_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po_shoot *sh = cont_po_shoot_alloc(E, NULL);
  int st = cont_po_shoot_solve(sh, x0, 7.0, p, NULL);
  check_true(T, st == CONT_SUCCESS, "loop: cycle H = h by shooting (%s)", cont_strerror(st));
  cont_ode *ode = cont_ode_alloc(E, NULL);
  cont_po *w = cont_po_alloc(E, NULL);
  st = cont_po_init_flow(w, ode, cont_po_shoot_x0(sh), cont_po_shoot_period(sh), p);
  st = st ? st : cont_po_solve(w, NULL);
  check_true(T, st == CONT_SUCCESS, "loop: collocation from the integrated orbit (%s)",
             cont_strerror(st));
  check_close(T, cont_po_period(w), cont_po_shoot_period(sh), 1e-8, 0,
              "loop: collocation period = shooting period at h = %g", h);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.tmax = 22.0;
  bp.adapt_every = 2;
  bp.curve.hmax = 2.0;
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 0, NULL, NULL, &bp);
  cont_po_branch_set_pbox(b, -0.16, 0.01);
  st = cont_po_branch_set_orbit(b, +1.0);
  st = st ? st : cont_po_branch_run(b);
  check_true(T, st == CONT_SUCCESS && cont_po_branch_stop_reason(b) == CONT_PO_STOP_PERIOD,
             "loop: stops at the period bound (%s, %d rows)", cont_strerror(st),
             cont_po_branch_nrows(b));
  const cont_po_law *L = cont_po_branch_law(b);
  check_true(T, L->kind == 2, "loop: logarithmic (homoclinic) law chosen (rms log %.3g vs "
             "sqrt %.3g)", L->rms_hom, L->rms_snic);
  check_close(T, L->pstar, 0.0, 0, 1e-6, "loop: p* = 0 from the law");
  check_close(T, L->coef, 1.0, 2e-2, 0, "loop: b = 1/lambda_u = 1");
  check_tables(T, b, "loop");
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_ode_free(ode);
  cont_po_shoot_free(sh);
  cont_eval_free(E);
}

/* Bautin whose f fails (fatal, -1, or recoverable, +1) for mu > 0.1237. */
static int bautin_failing(const double *x, const double *p, double *f, void *u) {
  if (p[0] > 0.1237) return *(const int *)u;
  return bautin_f(x, p, f, NULL);
}

static void failure(check_tally *T, int code) {
  double l = 1.3, p[2] = {0.0, l}, x0[2] = {0, 0}, qr[2], qi[2], om;
  cont_problem P = {2, 2, bautin_failing, bautin_jac, NULL, NULL, 0, NULL, NULL, &code,
                    NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po *w = cont_po_alloc(E, NULL);
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 0, NULL, NULL, NULL);
  cont_po_branch_set_pbox(b, -0.6, 0.5);
  int st = cont_po_hopf_vector(E, x0, p, 1.0, qr, qi, &om);
  st = st ? st : cont_po_branch_set_hopf(b, x0, p, om, qr, qi);
  st = st ? st : cont_po_branch_run(b);
  int nr = cont_po_branch_nrows(b), lpc = 0;
  double pmax = -1;
  for (int r = 0; r < nr; r++) {
    cont_po_row row;
    cont_po_branch_get_row(b, r, &row);
    pmax = fmax(pmax, row.p[0]);
    lpc += row.type == CONT_PO_SP_LPC;
  }
  check_true(T, st != CONT_SUCCESS && cont_po_branch_stop_reason(b) == CONT_CURVE_FAILED,
             "failing f (%+d): the run reports the failure (%s)", code, cont_strerror(st));
  check_true(T, nr > 10 && lpc == 1 && pmax <= 0.1237 && pmax > 0.0,
             "failing f (%+d): the rows before it are kept (%d rows, LPC, last mu %.4f)", code,
             nr, pmax);
  char buf[1 << 16];
  FILE *fp = tmpfile();
  cont_po_write_branch(fp, b, NULL, NULL);
  rewind(fp);
  size_t len = fread(buf, 1, sizeof buf - 1, fp);
  buf[len] = 0;
  fclose(fp);
  check_true(T, strstr(buf, "# stopped: FAILED") && strstr(buf, "# failure:") && !strstr(buf, "nan"),
             "failing f (%+d): the table ends with the failure", code);
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

/* Chebyshev nodes give the same orbit (period 2 pi, multiplier). */
static void chebyshev(check_tally *T) {
  double p[2] = {-0.2137, 1.3}, s = bautin_s(p[0], p[1], 1);
  cont_problem P = {2, 2, bautin_f, bautin_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po_params cp;
  cont_po_params_default(&cp);
  cp.chebyshev = 1;
  cont_po *w = cont_po_alloc(E, &cp);
  circle_guess g = {1.03 * sqrt(s), 0};
  int st = cont_po_init(w, guess_circle, &g, 6.0, p);
  st = st ? st : cont_po_solve(w, NULL);
  double re[2], im[2];
  int it;
  cont_po_floquet(w, re, im, &it, NULL);
  check_true(T, st == CONT_SUCCESS, "chebyshev nodes: converges (%s)", cont_strerror(st));
  check_close(T, cont_po_period(w), 2 * PO_PI, 1e-11, 0, "chebyshev nodes: period 2 pi");
  check_close(T, re[1 - it], bautin_multiplier(s, p[1]), 1e-8, 0, "chebyshev nodes: multiplier");
  cont_po_params bad = cp;
  bad.ncol = 8;
  check_true(T, cont_po_alloc(E, &bad) == NULL, "ncol = 8 refused");
  check_true(T, cont_po_init(w, guess_circle, &g, -1.0, p) == CONT_EINVAL, "T0 < 0 refused");
  cont_po_free(w);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  bautin(&T);
  brusselator(&T);
  circle(&T);
  homoclinic(&T);
  failure(&T, -1);
  failure(&T, +1);
  chebyshev(&T);
  return check_done(&T);
}
