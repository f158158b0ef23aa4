/* test_curve_weights.c -- arclength weights of the tracer
 * (cont_curve_set_weights) and the counters of the tracer and of the
 * workspaces built on it.
 *
 * Weights: the branch
 *     x0' = p - x0^3 + x0,   x1' = -x1 + 3e-6 sin(2 x0)
 * has folds at x0 = -+1/sqrt(3), p = +-2/(3 sqrt 3); x1 is 1e6 times
 * smaller than x0.  Traced from p = -0.528 (x0 = -1.2) to p = 1, with and without
 * weights W = (1, 1e12, 1): both runs find the same two folds (to 1e-9);
 * unweighted, consecutive rows are at most hmax apart in the plain norm
 * while x1 moves by far less than hmax / 1e6 (its variation is invisible);
 * weighted, consecutive rows are at most hmax apart in |.|_W, so x1 moves
 * by at most hmax / 1e6 per step and the run takes more rows.  Weights all
 * 1 give the rows of the unweighted run bit for bit; weights that are not
 * finite and > 0 are refused and leave the tracer unchanged.
 *
 * Counters: on the unit circle traced by cont_curve with a DH callback
 * that counts its calls, DH calls = Newton iterations + tangents (one per
 * converged corrector: start + accepted steps, no events); with H failing
 * recoverably in a region every failed corrector is a rejected step; on
 * cont_eq (ab problem), cont_curve2 (a fold curve of ab) and
 * cont_po_branch (Bautin cycles), the f and Jacobian counters equal the
 * calls the callbacks counted themselves. */
#include <math.h>
#include <string.h>

#include "ab_counting.h"
#include "eq_helpers.h"
#include "po_problems.h"
#include "cont/cont_codim2.h"
#include "cont/cont_po.h"
#include "cont/cont_po_branch.h"

static int sc_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - x[0] * x[0] * x[0] + x[0];
  f[1] = -x[1] + 3e-6 * sin(2 * x[0]);
  return 0;
}

#define HMAX 0.05

static cont_eq *trace(cont_eval *E, const double *w, int *st) {
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.curve.hmax = HMAX;
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  cont_eq_set_pbox(b, -1.0, 1.0); /* |p| <= 1: the step cap is hmax */
  if (w) cont_curve_set_weights(cont_eq_curve(b), w);
  double x0[2] = {-1.2, 3e-6 * sin(-2.4)}, p0[1] = {-1.2 * 1.2 * 1.2 + 1.2};
  *st = cont_eq_run(b, x0, p0, 1.0);
  return b;
}

/* largest (or, mean != NULL, also the mean) chord between consecutive
 * rows in the norm of weights w */
static double chords(const cont_eq *b, const double *w, double *mean) {
  double worst = 0.0, sum = 0.0;
  for (int r = 1; r < cont_eq_nrows(b); r++) {
    cont_eq_row a, c;
    cont_eq_get_row(b, r - 1, &a);
    cont_eq_get_row(b, r, &c);
    double d[3] = {c.x[0] - a.x[0], c.x[1] - a.x[1], c.p[0] - a.p[0]}, s = 0;
    for (int j = 0; j < 3; j++) s += (w ? w[j] : 1.0) * d[j] * d[j];
    worst = fmax(worst, sqrt(s));
    sum += sqrt(s);
  }
  if (mean) *mean = sum / (cont_eq_nrows(b) - 1);
  return worst;
}

static double max_chord(const cont_eq *b, const double *w) {
  return chords(b, w, NULL);
}

static void folds(check_tally *T, const cont_eq *b, const char *tag) {
  double pf = 2 / (3 * sqrt(3.0));
  check_true(T, count_special(b, CONT_SP_FOLD) == 2 && cont_eq_nspecial(b) == 2,
             "%s: two folds, nothing else (LP %d, all %d)", tag,
             count_special(b, CONT_SP_FOLD), cont_eq_nspecial(b));
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    int s = find_special(b, CONT_SP_FOLD, sgn * pf);
    cont_eq_special sp;
    if (s < 0 || cont_eq_get_special(b, s, &sp)) {
      check_true(T, 0, "%s: fold at p = %+g found", tag, sgn * pf);
      continue;
    }
    check_close(T, sp.p[0], sgn * pf, 1e-9, 0, "%s: fold p = %+.6f", tag,
                sgn * pf);
    check_close(T, sp.x[0], -sgn / sqrt(3.0), 1e-9, 0, "%s: fold x0", tag);
  }
}

static void weights(check_tally *T) {
  cont_problem P = {2, 1, sc_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double W[3] = {1.0, 1e12, 1.0}, ones[3] = {1.0, 1.0, 1.0};
  int st0, st1, st2;
  cont_eq *b0 = trace(E, NULL, &st0);
  cont_eval_forget_steps(E);
  cont_eq *b1 = trace(E, W, &st1);
  cont_eval_forget_steps(E);
  cont_eq *b2 = trace(E, ones, &st2);
  check_true(T, st0 == CONT_SUCCESS && st1 == CONT_SUCCESS &&
                    st2 == CONT_SUCCESS &&
                    cont_eq_stop_reason(b0) == CONT_CURVE_BOX &&
                    cont_eq_stop_reason(b1) == CONT_CURVE_BOX,
             "all three runs reach the box (%s, %s, %s)", cont_strerror(st0),
             cont_strerror(st1), cont_strerror(st2));
  folds(T, b0, "no weights");
  folds(T, b1, "weights (1, 1e12, 1)");
  double c0 = max_chord(b0, NULL), c1 = max_chord(b1, W);
  /* the chord of a step h exceeds h by the corrector's move normal to
   * the tangent, h (1 + (alpha / 2)^2 / 2) for a tangent turning by alpha
   * <= max_angle = 0.35: 1.6 % at most */
  check_le(T, c0, HMAX * 1.016, "no weights: rows at most hmax apart "
           "(plain norm)");
  check_le(T, c1, HMAX * 1.016, "weights: rows at most hmax apart in "
           "|.|_W");
  check_true(T, max_chord(b0, W) > 2 * HMAX, "no weights: in |.|_W the rows "
             "are up to %.3g apart (> 2 hmax: x1 not resolved)",
             max_chord(b0, W));
  double m0, m1;
  chords(b0, NULL, &m0);
  chords(b1, NULL, &m1);
  check_true(T, m1 < 0.7 * m0, "weights: mean plain spacing %.3g below the "
             "unweighted %.3g (the steps are shared with x1)", m1, m0);
  check_true(T, cont_eq_nrows(b1) > cont_eq_nrows(b0), "weights: more rows "
             "(%d > %d)", cont_eq_nrows(b1), cont_eq_nrows(b0));
  int same = cont_eq_nrows(b2) == cont_eq_nrows(b0);
  for (int r = 0; same && r < cont_eq_nrows(b0); r++) {
    cont_eq_row a, c;
    cont_eq_get_row(b0, r, &a);
    cont_eq_get_row(b2, r, &c);
    same = a.x[0] == c.x[0] && a.x[1] == c.x[1] && a.p[0] == c.p[0];
  }
  check_true(T, same, "weights all 1: the unweighted rows bit for bit (%d, "
             "%d rows)", cont_eq_nrows(b2), cont_eq_nrows(b0));
  cont_curve *c = cont_eq_curve(b1);
  double badw[3] = {1.0, 0.0, 1.0}, nanw[3] = {1.0, NAN, 1.0};
  check_true(T, cont_curve_set_weights(c, badw) == CONT_EINVAL &&
                    cont_curve_set_weights(c, nanw) == CONT_EINVAL &&
                    cont_curve_weights(c) && cont_curve_weights(c)[1] == 1e12,
             "weight 0 or NaN refused, weights unchanged");
  check_true(T, cont_curve_set_weights(c, NULL) == CONT_SUCCESS &&
                    cont_curve_weights(c) == NULL,
             "NULL weights: back to all 1");
  cont_eq_free(b0);
  cont_eq_free(b1);
  cont_eq_free(b2);
  cont_eval_free(E);
}

/* ---- counters ----------------------------------------------------------- */

typedef struct {
  long nH, nDH;
  double fail_below; /* H fails recoverably where y0 < this */
} circ;

static int circ_H(const double *y, double *h, void *u) {
  circ *c = u;
  c->nH++;
  if (y[0] < c->fail_below) return 1;
  h[0] = y[0] * y[0] + 2.385 * y[1] * y[1] - 1.0;
  return 0;
}

static int circ_DH(const double *y, double *DH, void *u) {
  ((circ *)u)->nDH++;
  DH[0] = 2 * y[0];
  DH[1] = 2 * 2.385 * y[1];
  return 0;
}

static void curve_counters(check_tally *T, double fail_below) {
  circ C = {0, 0, fail_below};
  cont_curve_fns F = {1, circ_H, circ_DH, NULL, 0, 0, NULL, NULL, &C};
  cont_curve_params par;
  cont_curve_params_default(&par);
  par.max_points = 40;
  cont_curve *c = cont_curve_alloc(&F, &par);
  double y0[2] = {1.0, 0.0}, dir[2] = {0.0, 1.0};
  int st = cont_curve_run(c, y0, dir);
  cont_curve_stats s;
  cont_curve_get_stats(c, &s);
  char tag[64];
  snprintf(tag, sizeof tag, "ellipse%s", fail_below > -2 ? ", H failing "
           "for y0 < -0.5" : "");
  check_true(T, (st == CONT_SUCCESS || st == CONT_ESTEP) &&
                    s.steps == cont_curve_npoints(c) - 1,
             "%s: steps = accepted points - 1 (%ld, %d points, %s)", tag,
             s.steps, cont_curve_npoints(c), cont_strerror(st));
  long tangents = 1 + s.steps + (s.step_rejections - s.corrector_fails);
  check_true(T, C.nDH == s.newton_iters + tangents, "%s: DH calls %ld = "
             "Newton iterations %ld + tangents %ld", tag, C.nDH,
             s.newton_iters, tangents);
  if (fail_below > -2) {
    check_true(T, s.corrector_fails > 0 &&
                    s.corrector_fails == s.step_rejections,
               "%s: every failed corrector rejected a step (%ld, %ld)", tag,
               s.corrector_fails, s.step_rejections);
  } else {
    check_true(T, s.corrector_fails == 0 && s.step_rejections == 0,
               "%s: no failure, no rejection (%ld, %ld)", tag,
               s.corrector_fails, s.step_rejections);
  }
  long v = -1;
  cont_curve_get_num_newton_iters(c, &v);
  check_true(T, v == s.newton_iters, "%s: get_num_newton_iters", tag);
  cont_curve_get_num_steps(c, &v);
  check_true(T, v == s.steps, "%s: get_num_steps", tag);
  cont_curve_free(c);
}

static void eq_counters(check_tally *T, int exact) {
  ab_counts C = {0, 0};
  cont_problem P = {2, 3, cab_f, exact ? cab_jac : NULL, NULL, NULL, 0, NULL,
                    NULL, &C, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, 0.01, 0.6);
  double u1 = 0.0523, u2 = 17 * u1 / 4, x0[2] = {u1, u2},
         p0[3] = {u1 * exp(-u2) / (1 - u1), 17, 3};
  int st = cont_eq_run(b, x0, p0, 1.0);
  cont_curve_stats cs;
  cont_eval_stats es;
  cont_eq_get_stats(b, &cs, &es);
  const char *tag = exact ? "cont_eq ab, exact J" : "cont_eq ab, FD J";
  check_true(T, st == CONT_SUCCESS && es.f_evals == C.nf && C.nf > 0,
             "%s: f_evals = callback's count (%ld, %ld)", tag, es.f_evals,
             C.nf);
  check_true(T, exact ? es.jac_evals == C.njac : C.njac == 0,
             "%s: jac_evals %ld, callback's count %ld", tag, es.jac_evals,
             C.njac);
  check_true(T, cs.steps > 0 && cs.newton_iters >= cs.steps,
             "%s: %ld steps, %ld Newton iterations", tag, cs.steps,
             cs.newton_iters);
  cont_eq_free(b);
  cont_eval_free(E);
}

static void curve2_counters(check_tally *T) {
  ab_counts C = {0, 0};
  cont_problem P = {2, 3, cab_f, cab_jac, NULL, NULL, 0, NULL, NULL, &C, NULL,
                    NULL};
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.curve.max_points = 30;
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, AB_DA, AB_B, &par);
  /* the lower fold of the ab branch at B = 17 (test_eq_ab) */
  double x[2] = {0.1369, 0.5817}, p[3] = {0.1219, 17, 3};
  int st = cont_curve2_run(W, x, p, NULL, 1);
  cont_curve_stats cs;
  cont_eval_stats es;
  cont_curve2_get_stats(W, &cs, &es);
  check_true(T, cont_curve2_npoints(W) > 5 && es.f_evals == C.nf &&
                    es.jac_evals == C.njac && C.njac > 0,
             "cont_curve2 fold of ab: f %ld = %ld, J %ld = %ld (%s, %d "
             "points)", es.f_evals, C.nf, es.jac_evals, C.njac,
             cont_strerror(st), cont_curve2_npoints(W));
  check_true(T, cs.steps > 0 && cs.steps <= cont_curve2_npoints(W) - 1,
             "cont_curve2: %ld steps for %d points (points include the "
             "located ones)", cs.steps,
             cont_curve2_npoints(W));
  cont_curve2_free(W);
}

typedef struct {
  long nf;
} pcount;

static int cb_f(const double *x, const double *p, double *f, void *u) {
  ((pcount *)u)->nf++;
  return bautin_f(x, p, f, NULL);
}

static void po_counters(check_tally *T) {
  pcount C = {0};
  double p[2] = {0.0, 1.3}, x0[2] = {0, 0}, qr[2], qi[2], om;
  cont_problem P = {2, 2, cb_f, bautin_jac, NULL, NULL, 0, NULL, NULL, &C,
                    NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po *w = cont_po_alloc(E, NULL);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.curve.hmax = 0.05;
  bp.curve.max_points = 12;
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 0, NULL, NULL, &bp);
  int st = cont_po_hopf_vector(E, x0, p, 1.0, qr, qi, &om);
  st = st ? st : cont_po_branch_set_hopf(b, x0, p, om, qr, qi);
  st = st ? st : cont_po_branch_run(b);
  cont_curve_stats cs;
  cont_eval_stats es;
  cont_po_branch_get_stats(b, &cs, &es);
  check_true(T, st == CONT_SUCCESS && es.f_evals == C.nf && C.nf > 0,
             "cont_po_branch Bautin: f_evals = callback's count (%ld, %ld, "
             "%s)", es.f_evals, C.nf, cont_strerror(st));
  check_true(T, cs.steps >= cont_po_branch_nrows(b) - 1 - 1 && cs.steps > 0,
             "cont_po_branch: %ld steps for %d rows", cs.steps,
             cont_po_branch_nrows(b));
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  weights(&T);
  curve_counters(&T, -10.0);
  curve_counters(&T, -0.5);
  eq_counters(&T, 1);
  eq_counters(&T, 0);
  curve2_counters(&T);
  po_counters(&T);
  return check_done(&T);
}
