/* test_fd_jac_reuse.c -- difference Jacobians with step control keep their
 * balanced steps (cont_problem.h, cont_fd_params step_control):
 *  - on the ab problem (docs/benchmarks.md) at Da = 0.0523 e^{-u2}...,
 *    the first Jacobian balances (2 stencils per column, 4n f calls), the
 *    next ones at points a little away take one central stencil (2n f
 *    calls) and equal the fixed-step differences bit for bit; every 16
 *    Jacobians the steps are balanced again; a point far away balances at
 *    once;
 *  - a fold of curvature scale L = 1e-5 (as in test_scaling): a Jacobian
 *    at the fold after one at u = -4L is the one a fresh workspace gives
 *    there (the move exceeds the length its balance holds for), and it
 *    agrees with the exact derivative;
 *  - the evaluation counters (cont_eval_get_*) agree exactly with a
 *    callback that counts its own calls: f, the Jacobian (also through B
 *    from the exact Jacobian), and the f calls of differences. */
#include <math.h>
#include <string.h>

#include "ab_counting.h"
#include "check.h"
#include "cont/cont_problem.h"
#include "cont/cont_status.h"
#include "small_fold_problem.h"

static long num_f(const cont_eval *E) {
  long n = -1;
  cont_eval_get_num_f_evals(E, &n);
  return n;
}

static long num_balances(const cont_eval *E) {
  long n = -1;
  cont_eval_get_num_jac_balances(E, &n);
  return n;
}

static double max_diff(int n, const double *a, const double *b) {
  double d = 0.0;
  for (int i = 0; i < n; i++) d = fmax(d, fabs(a[i] - b[i]));
  return d;
}

/* ab point on the branch B = 17, beta = 3 near the lower fold */
static void ab_point(double *x, double *p) {
  x[0] = 0.0523;
  x[1] = 17 * x[0] / 4;
  p[0] = x[0] * exp(-x[1]) / (1 - x[0]);
  p[1] = 17;
  p[2] = 3;
}

/* Points and parameters far from the balance balance at once, and so
 * does the first Jacobian after cont_eval_forget_steps. */
static void reuse_far(check_tally *T, cont_eval *E, const double *x,
                      const double *p) {
  double J[4];
  double far[2] = {0.61, 2.93};
  cont_eval_jac(E, x, p, J);
  long before = num_balances(E);
  cont_eval_jac(E, far, p, J);
  check_true(T, num_balances(E) == before + 1, "a point far away balances "
             "at once (balances %ld -> %ld)", before, num_balances(E));
  double p2[3] = {p[0] + 0.5, p[1], p[2]}; /* > 0.25 max(1, |p|) */
  before = num_balances(E);
  cont_eval_jac(E, far, p2, J);
  check_true(T, num_balances(E) == before + 1, "a parameter far away "
             "balances at once (balances %ld -> %ld)", before,
             num_balances(E));
  cont_eval_forget_steps(E);
  before = num_balances(E);
  cont_eval_jac(E, far, p2, J);
  check_true(T, num_balances(E) == before + 1, "after forget_steps the next "
             "Jacobian balances (balances %ld -> %ld)", before,
             num_balances(E));
}

static void reuse_ab(check_tally *T) {
  ab_counts C = {0, 0};
  cont_problem P = {2, 3, cab_f, NULL, NULL, NULL, 0, NULL, NULL, &C, NULL,
                    NULL};
  cont_fd_params fixed;
  cont_fd_params_default(&fixed);
  fixed.step_control = 0;
  cont_eval *E = cont_eval_alloc(&P, NULL), *F = cont_eval_alloc(&P, &fixed);
  double x[2], p[3], J[4], JF[4], JA[4];
  ab_point(x, p);
  long f0 = C.nf;
  cont_eval_jac(E, x, p, J);
  check_true(T, C.nf - f0 >= 8, "first Jacobian balances: %ld f calls "
             "(>= 4n = 8)", C.nf - f0);
  double worst_fixed = 0.0, worst_exact = 0.0;
  long per_jac_max = 0;
  for (int k = 1; k < 16; k++) {
    double xk[2] = {x[0] + 1.385e-4 * k, x[1] - 0.97e-4 * k};
    long before = C.nf;
    cont_eval_jac(E, xk, p, J);
    per_jac_max = C.nf - before > per_jac_max ? C.nf - before : per_jac_max;
    cont_eval_jac(F, xk, p, JF);
    ab_jac(xk, p, JA, NULL);
    worst_fixed = fmax(worst_fixed, max_diff(4, J, JF));
    worst_exact = fmax(worst_exact, max_diff(4, J, JA));
  }
  check_true(T, per_jac_max == 4, "Jacobians 2..16 near the balance: %ld f "
             "calls each at most (want 2n = 4)", per_jac_max);
  check_true(T, worst_fixed == 0.0, "kept unit step ratio: equal to fixed-"
             "step differences bit for bit (max diff %.3g)", worst_fixed);
  check_le(T, worst_exact, 1e-8, "kept steps: agree with the exact "
           "Jacobian");
  check_true(T, num_balances(E) == 1, "one balance in 16 Jacobians (got %ld)",
             num_balances(E));
  double x9[2] = {x[0] + 1e-5, x[1]};
  cont_eval_jac(E, x9, p, J);
  check_true(T, num_balances(E) == 2, "the 17th Jacobian balances again "
             "(balances %ld)", num_balances(E));
  reuse_far(T, E, x, p);
  check_true(T, num_f(E) + num_f(F) == C.nf, "f counters of both workspaces "
             "sum to the callback's own count (%ld + %ld, callback %ld)",
             num_f(E), num_f(F), C.nf);
  cont_eval_free(E);
  cont_eval_free(F);
}

static void small_feature(check_tally *T) {
  cont_problem P = {2, 1, fl_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL), *G = cont_eval_alloc(&P, NULL);
  double p[1] = {P0 + 2.385e-7};
  double far[2] = {2 * LS - 4 * LS, 0.2 * (-4 * LS) / 1.7};
  double at[2] = {2 * LS, 0.0}, J[4], JG[4];
  cont_eval_jac(E, far, p, J);
  cont_eval_jac(E, at, p, J);
  cont_eval_jac(G, at, p, JG);
  check_true(T, max_diff(4, J, JG) == 0.0, "fold of scale 1e-5: Jacobian "
             "after one 4L away equals a fresh one (max diff %.3g)",
             max_diff(4, J, JG));
  check_le(T, fabs(J[0] - 0.0), 1e-6, "fold of scale 1e-5: J00 = "
           "-expm1(0) = 0");
  check_close(T, J[1], 0.2, 1e-9, 0, "fold of scale 1e-5: J10 = 0.2");
  /* repeated Jacobians at the fold itself reuse the balance and agree */
  cont_eval_jac(E, at, p, J);
  check_true(T, max_diff(4, J, JG) == 0.0, "fold of scale 1e-5: a second "
             "Jacobian at the same point is the same (max diff %.3g)",
             max_diff(4, J, JG));
  cont_eval_free(E);
  cont_eval_free(G);
}

static void counters(check_tally *T) {
  ab_counts C = {0, 0};
  cont_problem P = {2, 3, cab_f, cab_jac, NULL, NULL, 0, NULL, NULL, &C, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double x[2], p[3], f[2], J[4], fp[2], q1[2] = {0.6, -0.8},
         q2[2] = {0.31, 0.95}, out[2];
  ab_point(x, p);
  long njac_calls = 0, nf_direct = 0;
  for (int k = 0; k < 3; k++) {
    cont_eval_f(E, x, p, f);
    nf_direct++;
    cont_eval_jac(E, x, p, J);
    njac_calls++;
  }
  cont_eval_fp(E, x, p, 0, fp);   /* two f calls by differences */
  cont_eval_B(E, x, p, q1, q2, out); /* Jacobians through B from J */
  cont_eval_stats s;
  check_true(T, cont_eval_get_stats(E, &s) == CONT_SUCCESS, "get_stats ok");
  check_true(T, s.f_evals == C.nf, "f_evals = callback's count (%ld, %ld)",
             s.f_evals, C.nf);
  check_true(T, s.jac_evals == C.njac, "jac_evals = callback's count (%ld, "
             "%ld)", s.jac_evals, C.njac);
  check_true(T, C.njac > njac_calls, "B from the exact Jacobian called jac "
             "(%ld calls > %ld)", C.njac, njac_calls);
  check_true(T, s.fd_f_evals == C.nf - nf_direct, "fd_f_evals = f calls "
             "minus direct ones (%ld, want %ld)", s.fd_f_evals,
             C.nf - nf_direct);
  check_true(T, s.fd_f_evals == 2, "df/dp by central differences: 2 f calls "
             "(got %ld)", s.fd_f_evals);
  long v = -1, w = -1;
  int st = cont_eval_get_num_jac_evals(E, &v);
  check_true(T, st == CONT_SUCCESS && v == C.njac, "get_num_jac_evals = %ld",
             v);
  st = cont_eval_get_num_fd_f_evals(E, &w);
  check_true(T, st == CONT_SUCCESS && w == s.fd_f_evals,
             "get_num_fd_f_evals = %ld", w);
  cont_eval_free(E);

  /* differences only: the Jacobian's f calls are difference calls */
  C.nf = C.njac = 0;
  P.jac = NULL;
  E = cont_eval_alloc(&P, NULL);
  for (int k = 0; k < 5; k++) {
    x[0] += 1.3e-5;
    cont_eval_jac(E, x, p, J);
  }
  cont_eval_get_stats(E, &s);
  check_true(T, s.jac_evals == 5 && C.njac == 0, "FD Jacobians counted (%ld, "
             "want 5; user jac %ld)", s.jac_evals, C.njac);
  check_true(T, s.f_evals == C.nf && s.fd_f_evals == C.nf, "FD: f_evals = "
             "fd_f_evals = callback's count (%ld, %ld, %ld)", s.f_evals,
             s.fd_f_evals, C.nf);
  check_true(T, C.nf == 8 + 4 * 4, "FD: one balance (8) and 4 reuses (4 "
             "each): %ld f calls (want 24)", C.nf);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  reuse_ab(&T);
  small_feature(&T);
  counters(&T);
  return check_done(&T);
}
