/* test_param_domain.c -- parameter domains of cont_problem (p_lo / p_hi:
 * one-sided parameter differences at a domain edge) and the public corrector
 * of the two-parameter curves (cont_curve2_correct), on the A->B reaction
 * (ab, docs/benchmarks.md) with beta = 3:
 *   - cont_problem_param_side picks central / forward / backward stencils;
 *   - df/dDa by the one-sided stencil (Da bounded below / above within one
 *     step of the point) agrees with the central one to 1e-7 and with the
 *     closed form, and f is never evaluated outside the domain;
 *   - a fold point corrected at fixed B lies on the closed-form fold curve
 *     (B u1^2 - B u1 + 4 = 0), corrected at fixed Da exactly on it;
 *   - the corrector leaves the stored curve alone and, with fix_k = -1,
 *     reproduces the start correction of cont_curve2_set;
 *   - with f rejecting Da below a bound 3e-5 away (less than the J_p step
 *     1e-4), the fold curve is corrected and traced from that point only
 *     when the bound is declared (one-sided J_p), with analytic J and with
 *     J by finite differences, and reaches the cusp (Da, B) = (e^-2, 16).
 *   - with box_on_edge the curve traced INTO the bound ends exactly on it. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_problem.h"
#include "cont/cont_status.h"

enum { P_DA, P_B, P_BETA, NP };

typedef struct {
  double lo;      /* f, J reject Da < lo (the model's domain) */
  int reject;     /* 1: reject outside, 0: evaluate anywhere */
  double min_da;  /* smallest Da f or J was evaluated at */
  double max_da;  /* largest */
} ab_dom;

static int outside(ab_dom *d, const double *p) {
  if (p[P_DA] < d->min_da) d->min_da = p[P_DA];
  if (p[P_DA] > d->max_da) d->max_da = p[P_DA];
  return d->reject && p[P_DA] < d->lo;
}

/* u1' = -u1 + Da (1-u1) e^{u2},  u2' = -u2 + Da B (1-u1) e^{u2} - beta u2 */
static int ab_f(const double *u, const double *p, double *f, void *user) {
  if (outside(user, p)) return 1;
  double g = p[P_DA] * (1 - u[0]) * exp(u[1]);
  f[0] = -u[0] + g;
  f[1] = -u[1] + p[P_B] * g - p[P_BETA] * u[1];
  return 0;
}

static int ab_jac(const double *u, const double *p, double *J, void *user) {
  if (outside(user, p)) return 1;
  double e = p[P_DA] * exp(u[1]), g = e * (1 - u[0]);
  J[0] = -1 - e;
  J[1] = -p[P_B] * e;
  J[2] = g;
  J[3] = -1 + p[P_B] * g - p[P_BETA];
  return 0;
}

static cont_problem ab_problem(ab_dom *d, int jac, const double *lo,
                               const double *hi) {
  cont_problem P = {0};
  P.n = 2;
  P.np = NP;
  P.f = ab_f;
  P.jac = jac ? ab_jac : NULL;
  P.user = d;
  P.p_lo = lo;
  P.p_hi = hi;
  return P;
}

/* Largest deviation of (x, Da, B) from the closed-form fold curve:
 * u2 = B u1 / 4, Da = u1 e^{-u2} / (1-u1), B u1^2 - B u1 + 4 = 0. */
static double fold_error(const double *y) {
  double u1 = y[0], u2 = y[1], Da = y[2], B = y[3];
  double e1 = fabs(u2 - B * u1 / 4), e2 = fabs(Da - u1 * exp(-u2) / (1 - u1));
  double e3 = fabs(B * u1 * u1 - B * u1 + 4) / (1 + B);
  return fmax(e1, fmax(e2, e3));
}

static void side_selection(check_tally *T) {
  double lo[NP] = {0.1, -INFINITY, -INFINITY}, hi[NP] = {0.2, INFINITY, 7.0};
  ab_dom d = {0};
  cont_problem P = ab_problem(&d, 1, lo, hi), Q = ab_problem(&d, 1, NULL, NULL);
  check_true(T, cont_problem_param_side(&Q, P_DA, 0.1, 1e-3) == 0,
             "no bounds: central");
  check_true(T, cont_problem_param_side(&P, P_DA, 0.15, 1e-3) == 0,
             "inside: central");
  check_true(T, cont_problem_param_side(&P, P_DA, 0.1, 1e-3) == 1,
             "on the lower bound: forward");
  check_true(T, cont_problem_param_side(&P, P_DA, 0.1005, 1e-3) == 1,
             "within h of the lower bound: forward");
  check_true(T, cont_problem_param_side(&P, P_DA, 0.1995, 1e-3) == -1,
             "within h of the upper bound: backward");
  check_true(T, cont_problem_param_side(&P, P_BETA, 6.9995, 1e-3) == -1,
             "upper bound only: backward");
  check_true(T, cont_problem_param_side(&P, P_B, -1e300, 1e-3) == 0,
             "infinite bounds: central");
  check_true(T, cont_problem_check(&P) == CONT_SUCCESS, "bounded problem ok");
  double bad[NP] = {0.3, -INFINITY, NAN};
  P.p_lo = bad;
  check_true(T, cont_problem_check(&P) == CONT_EINVAL,
             "lo >= hi or NaN bound rejected");
  check_true(T, cont_eval_alloc(&P, NULL) == NULL,
             "no evaluation workspace for a bad domain");
}

/* df/dDa = ((1-u1) e^{u2}, B (1-u1) e^{u2}) */
static void fp_one_sided(check_tally *T) {
  double x[2] = {0.3815, 1.6214}, p[NP] = {0.1287, 17.385, 3.0};
  double e = (1 - x[0]) * exp(x[1]), want[2] = {e, p[P_B] * e};
  double h = 6.0e-6; /* fp_step default at |Da| < 1 */
  for (int s = -1; s <= 1; s += 2) {
    double lo[NP] = {-INFINITY, -INFINITY, -INFINITY};
    double hi[NP] = {INFINITY, INFINITY, INFINITY};
    if (s > 0) lo[P_DA] = p[P_DA] - 0.37 * h;
    else hi[P_DA] = p[P_DA] + 0.37 * h;
    ab_dom d = {lo[P_DA], 1, INFINITY, -INFINITY};
    cont_problem Pb = ab_problem(&d, 1, lo, hi), Pc = ab_problem(&d, 1, 0, 0);
    cont_eval *Eb = cont_eval_alloc(&Pb, NULL), *Ec = cont_eval_alloc(&Pc, NULL);
    double fb[2], fc[2];
    d.reject = 0;
    int stc = cont_eval_fp(Ec, x, p, P_DA, fc);
    d.min_da = INFINITY;
    d.max_da = -INFINITY;
    int stb = cont_eval_fp(Eb, x, p, P_DA, fb);
    const char *tag = s > 0 ? "lower" : "upper";
    check_true(T, stb == CONT_SUCCESS && stc == CONT_SUCCESS,
               "[%s bound] both df/dDa evaluated", tag);
    if (s > 0)
      check_true(T, d.min_da >= lo[P_DA], "[lower bound] no f call below "
                 "the bound (min Da - lo = %.3g)", d.min_da - lo[P_DA]);
    else
      check_true(T, d.max_da <= hi[P_DA], "[upper bound] no f call above "
                 "the bound (hi - max Da = %.3g)", hi[P_DA] - d.max_da);
    for (int i = 0; i < 2; i++) {
      check_close(T, fb[i], fc[i], 0, 1e-7 * fabs(fc[i]),
                  "[%s bound] one-sided df%d/dDa = central", tag, i);
      check_close(T, fb[i], want[i], 1e-7, 0,
                  "[%s bound] one-sided df%d/dDa = closed form", tag, i);
    }
    cont_eval_free(Eb);
    cont_eval_free(Ec);
  }
}

static void corrector(check_tally *T) {
  ab_dom d = {0};
  cont_problem P = ab_problem(&d, 1, NULL, NULL);
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, P_DA, P_B, NULL);
  check_true(T, W != NULL, "fold workspace");
  if (!W) return;
  cont_curve2_set_box(W, 2, 1e-3, 1.0);
  cont_curve2_set_box(W, 3, 5.0, 40.0);
  /* a point near the B = 17 fold, off the curve */
  double Bs = 17.0, u1 = 0.5 * (1 - sqrt(1 - 16 / Bs));
  double p[NP] = {u1 * exp(-Bs * u1 / 4) / (1 - u1) * 1.002, Bs * 0.999, 3.0};
  double x[2] = {u1 + 0.003, Bs * u1 / 4 - 0.002};
  int st = cont_curve2_run(W, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "fold curve to the cusp runs");
  int npts = cont_curve2_npoints(W), nsp = cont_curve2_nspecial(W);
  cont_curve2_record r5, r;
  cont_curve2_point(W, 5, &r5);
  double y5[4] = {r5.x[0], r5.x[1], r5.p1, r5.p2};

  /* at fixed B = 17.385: the closed form u1 = (1 - sqrt(1 - 16/B)) / 2 */
  double B = 17.385, y[4] = {x[0], x[1], p[P_DA], 0.0};
  int it = -1;
  st = cont_curve2_correct(W, y, 3, B, &r, &it);
  check_true(T, st == CONT_SUCCESS, "correct at fixed B (%s)",
             cont_strerror(st));
  double u1B = 0.5 * (1 - sqrt(1 - 16 / B));
  check_true(T, y[3] == B && r.p2 == B, "B held exactly");
  check_close(T, y[0], u1B, 0, 1e-10, "u1 at fixed B = closed form");
  check_close(T, y[2], u1B * exp(-B * u1B / 4) / (1 - u1B), 0, 1e-10,
              "Da at fixed B = closed form");
  check_true(T, it >= 1 && it <= 10, "Newton iterations reported (%d)", it);
  check_true(T, r.label == CONT_CD2_LP && r.x[0] == y[0],
             "record: LP label, x = the corrected point");
  check_true(T, isfinite(r.tf[0]) && isfinite(r.tf[2]) && isfinite(r.tf[3]),
             "record: test functions and tangent filled");

  /* at fixed Da = 0.1183 */
  double y2[4] = {x[0], x[1], 0.0, p[P_B]};
  st = cont_curve2_correct(W, y2, 2, 0.1183, &r, NULL);
  check_true(T, st == CONT_SUCCESS && y2[2] == 0.1183, "correct at fixed Da");
  check_le(T, fold_error(y2), 1e-10, "fixed-Da point on the closed-form fold");

  /* the stored curve is untouched */
  cont_curve2_record q5;
  cont_curve2_point(W, 5, &q5);
  check_true(T, cont_curve2_npoints(W) == npts &&
                    cont_curve2_nspecial(W) == nsp,
             "stored and special point counts unchanged");
  check_true(T, q5.x[0] == y5[0] && q5.x[1] == y5[1] && q5.p1 == y5[2] &&
                    q5.p2 == y5[3],
             "stored point 5 unchanged");

  /* fix_k = -1: the correction cont_curve2_set applies to its start point */
  double y3[4] = {x[0], x[1], p[P_DA], p[P_B]};
  st = cont_curve2_correct(W, y3, -1, 0.0, &r, NULL);
  check_true(T, st == CONT_SUCCESS, "correct normal to the tangent");
  cont_curve2_set(W, x, p, NULL, +1);
  cont_curve2_point(W, 0, &q5);
  double dmax = fmax(fmax(fabs(q5.x[0] - y3[0]), fabs(q5.x[1] - y3[1])),
                     fmax(fabs(q5.p1 - y3[2]), fabs(q5.p2 - y3[3])));
  check_le(T, dmax, 1e-15, "fix_k = -1 reproduces the start correction");
  check_close(T, r.tf[1], q5.tf[1], 0, 1e-14, "same cusp test value there");

  /* bad input */
  double yb[4] = {x[0], x[1], p[P_DA], p[P_B]};
  check_true(T, cont_curve2_correct(W, yb, 4, 1.0, NULL, NULL) == CONT_EINVAL,
             "fix_k out of range rejected");
  check_true(T, cont_curve2_correct(W, yb, -2, 1.0, NULL, NULL) == CONT_EINVAL,
             "fix_k < -1 rejected");
  check_true(T, cont_curve2_correct(W, yb, 3, NAN, NULL, NULL) == CONT_EINVAL,
             "NaN value rejected");
  yb[1] = INFINITY;
  check_true(T, cont_curve2_correct(W, yb, 3, 17.0, NULL, NULL) == CONT_EINVAL,
             "non-finite y rejected");
  check_true(T, cont_curve2_correct(NULL, yb, 3, 17.0, NULL, NULL) ==
                    CONT_EINVAL, "NULL workspace rejected");
  check_true(T, cont_curve2_set_fixed(W, NULL) == CONT_EINVAL,
             "set_fixed(NULL) rejected");
  cont_curve2_free(W);
}

/* The fold curve from a point 3e-5 above a hard lower bound of Da (f and J
 * reject Da < lo); the J_p step is 1e-4. */
static void trace_from_bound(check_tally *T, int jac, int bounded) {
  const char *tag = jac ? (bounded ? "J, bounded" : "J, unbounded")
                        : (bounded ? "FD J, bounded" : "FD J, unbounded");
  double lo_da = 0.1067;
  double lo[NP] = {lo_da, -INFINITY, -INFINITY};
  ab_dom d = {lo_da, 1, INFINITY, -INFINITY};
  cont_problem P = ab_problem(&d, jac, bounded ? lo : NULL, NULL);
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, P_DA, P_B, NULL);
  if (!check_true(T, W != NULL, "[%s] workspace", tag)) return;
  cont_curve2_set_box(W, 2, lo_da, 1.0);
  cont_curve2_set_box(W, 3, 5.0, 40.0);
  /* stop just past the cusp (u1 = 1/2): the other fold branch returns to
   * Da = lo, where the default tracer (box_on_edge = 0) steps below it */
  cont_curve2_set_box(W, 0, 0.0, 0.55);
  double p[NP] = {0.12, 17.0, 3.0}, u1 = 0.5 * (1 - sqrt(1 - 16 / 17.0));
  double y[4] = {u1, 17.0 * u1 / 4, 0.0, 17.0};
  int st = cont_curve2_set_fixed(W, p);
  if (!st) st = cont_curve2_correct(W, y, 2, lo_da + 3e-5, NULL, NULL);
  if (!bounded) {
    check_true(T, st != CONT_SUCCESS, "[%s] correction at the bound fails "
               "without the declared domain (%s)", tag, cont_strerror(st));
    cont_curve2_free(W);
    return;
  }
  check_true(T, st == CONT_SUCCESS, "[%s] corrected at Da = lo + 3e-5 (%s)",
             tag, cont_strerror(st));
  check_le(T, fold_error(y), 1e-9, "[%s] that point on the closed-form fold",
           tag);
  double x[2] = {y[0], y[1]};
  p[P_DA] = y[2];
  p[P_B] = y[3];
  d.min_da = INFINITY;
  st = cont_curve2_run(W, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "[%s] fold curve traced from the bound "
             "(%s)", tag, cont_strerror(st));
  check_true(T, d.min_da >= lo_da, "[%s] never evaluated below the bound",
             tag);
  double err = 0;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_record r;
    cont_curve2_point(W, i, &r);
    double yi[4] = {r.x[0], r.x[1], r.p1, r.p2};
    err = fmax(err, fold_error(yi));
  }
  check_le(T, err, 1e-8, "[%s] %d points on the closed-form fold", tag,
           cont_curve2_npoints(W));
  int found = 0;
  for (int i = 0; i < cont_curve2_nspecial(W); i++) {
    cont_curve2_record r;
    cont_curve2_special(W, i, &r);
    if (r.label == CONT_CD2_CUSP && r.status == CONT_SUCCESS) {
      found = 1;
      check_close(T, r.p1, exp(-2.0), 0, 1e-6, "[%s] cusp Da", tag);
      check_close(T, r.p2, 16.0, 0, 1e-6, "[%s] cusp B", tag);
    }
  }
  check_true(T, found, "[%s] cusp located", tag);
  cont_curve2_free(W);
}

/* Into the bound: past the cusp the other fold branch returns to Da = lo;
 * with box_on_edge the run ends on the edge Da = lo exactly, on the curve,
 * without evaluating f below it. */
static void trace_to_bound(check_tally *T) {
  double lo_da = 0.1067;
  double lo[NP] = {lo_da, -INFINITY, -INFINITY};
  ab_dom d = {lo_da, 1, INFINITY, -INFINITY};
  cont_problem P = ab_problem(&d, 1, lo, NULL);
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.curve.box_on_edge = 1;
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, P_DA, P_B, &par);
  if (!check_true(T, W != NULL, "[to bound] workspace")) return;
  cont_curve2_set_box(W, 2, lo_da, 1.0);
  cont_curve2_set_box(W, 3, 5.0, 40.0);
  double p[NP] = {0.12, 17.0, 3.0}, u1 = 0.5 * (1 - sqrt(1 - 16 / 17.0));
  double y[4] = {u1, 17.0 * u1 / 4, 0.0, 17.0};
  int st = cont_curve2_set_fixed(W, p);
  if (!st) st = cont_curve2_correct(W, y, 2, lo_da + 3e-5, NULL, NULL);
  double x[2] = {y[0], y[1]};
  p[P_DA] = y[2];
  p[P_B] = y[3];
  d.min_da = INFINITY;
  if (!st) st = cont_curve2_run(W, x, p, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "[to bound] fold curve runs (%s)",
             cont_strerror(st));
  check_true(T, cont_curve2_stop_reason(W) == CONT_CURVE_BOX,
             "[to bound] stopped by the box");
  int last = cont_curve2_npoints(W) - 1;
  cont_curve2_record r;
  cont_curve2_point(W, last, &r);
  double yl[4] = {r.x[0], r.x[1], r.p1, r.p2};
  check_true(T, r.p1 == lo_da, "[to bound] last point exactly on Da = lo "
             "(Da - lo = %.3g)", r.p1 - lo_da);
  check_true(T, r.x[0] > 0.5, "[to bound] on the other branch (u1 = %.6f)",
             r.x[0]);
  check_le(T, fold_error(yl), 1e-9, "[to bound] edge point on the fold");
  check_true(T, d.min_da >= lo_da, "[to bound] never evaluated below the "
             "bound");
  cont_curve2_free(W);
}

int main(void) {
  check_tally T = {0, 0};
  side_selection(&T);
  fp_one_sided(&T);
  corrector(&T);
  for (int jac = 1; jac >= 0; jac--)
    for (int b = 1; b >= 0; b--) trace_from_bound(&T, jac, b);
  trace_to_bound(&T);
  return check_done(&T);
}
