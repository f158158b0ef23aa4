/* test_engine_contract.c -- the engine's workspace contract, table-driven:
 *  - every accessor and driver of cont_eval, cont_newton, cont_curve,
 *    cont_eq, cont_curve2 (and its chain) and cont_po_branch given NULL
 *    returns 0 / -1 / NULL / NAN / CONT_EINVAL (or the FAILED stop
 *    reason), never crashes;
 *  - every *_alloc_status refuses each bad argument or field with
 *    CONT_EINVAL, NULL and a one-line message naming it, and accepts the
 *    defaults with CONT_SUCCESS and "";
 *  - stop reasons have names: each workspace's own reasons, the rest
 *    falling back to the tracer's (one text per reason);
 *  - cont_newton_stop_reason follows a solve on x^2 = 2.385 (converged),
 *    an iteration cap (maxit reached) and a singular Jacobian. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_newton.h"
#include "cont/cont_po.h"
#include "cont/cont_po_branch.h"
#include "cont/cont_status.h"

typedef struct {
  const char *call;
  int ok;
} null_row;

static int sq_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = x[0] * x[0] - p[0];
  f[1] = x[1] - 0.5 * x[0];
  return 0;
}

static void report_nulls(check_tally *T, const null_row *R, size_t nr) {
  for (size_t i = 0; i < nr; i++)
    check_true(T, R[i].ok, "%s(NULL, ...) returns its documented NULL value",
               R[i].call);
}

#define NULL_TABLE(name, ...)                                                 \
  static void name(check_tally *T) {                                          \
    long n = 7;                                                               \
    double v[2] = {0, 0};                                                     \
    cont_eval_stats es;                                                       \
    cont_curve_stats cs;                                                      \
    cont_curve2_record rec;                                                   \
    cont_eq_row row;                                                          \
    cont_eq_special sp;                                                       \
    cont_po_row prow;                                                         \
    cont_po_special psp;                                                      \
    null_row R[] = {__VA_ARGS__};                                             \
    (void)n, (void)v, (void)es, (void)cs, (void)rec, (void)row, (void)sp;      \
    (void)prow, (void)psp;                                                    \
    report_nulls(T, R, sizeof R / sizeof R[0]);                               \
  }

NULL_TABLE(nulls_eval,
      {"cont_eval_problem", cont_eval_problem(NULL) == NULL},
      {"cont_eval_f", cont_eval_f(NULL, v, v, v) == CONT_EINVAL},
      {"cont_eval_jac", cont_eval_jac(NULL, v, v, v) == CONT_EINVAL},
      {"cont_eval_jac_sparse",
       cont_eval_jac_sparse(NULL, v, v, NULL) == CONT_EINVAL},
      {"cont_eval_fp", cont_eval_fp(NULL, v, v, 0, v) == CONT_EINVAL},
      {"cont_eval_B", cont_eval_B(NULL, v, v, v, v, v) == CONT_EINVAL},
      {"cont_eval_C", cont_eval_C(NULL, v, v, v, v, v, v) == CONT_EINVAL},
      {"cont_eval_B_complex",
       cont_eval_B_complex(NULL, v, v, v, v, v, v, v, v) == CONT_EINVAL},
      {"cont_eval_C_complex",
       cont_eval_C_complex(NULL, v, v, v, v, v, v, v, v, v, v) ==
           CONT_EINVAL},
      {"cont_eval_get_num_f_evals",
       cont_eval_get_num_f_evals(NULL, &n) == CONT_EINVAL && n == 7},
      {"cont_eval_get_num_jac_evals",
       cont_eval_get_num_jac_evals(NULL, &n) == CONT_EINVAL},
      {"cont_eval_get_num_fd_f_evals",
       cont_eval_get_num_fd_f_evals(NULL, &n) == CONT_EINVAL},
      {"cont_eval_get_num_jac_balances",
       cont_eval_get_num_jac_balances(NULL, &n) == CONT_EINVAL},
      {"cont_eval_get_stats", cont_eval_get_stats(NULL, &es) == CONT_EINVAL})

NULL_TABLE(nulls_newton,
      {"cont_newton_set", cont_newton_set(NULL, v, v) == CONT_EINVAL},
      {"cont_newton_iterate", cont_newton_iterate(NULL) == CONT_EINVAL},
      {"cont_newton_test", cont_newton_test(NULL) == CONT_EINVAL},
      {"cont_newton_x", cont_newton_x(NULL) == NULL},
      {"cont_newton_residual", isnan(cont_newton_residual(NULL))},
      {"cont_newton_iters", cont_newton_iters(NULL) == 0},
      {"cont_newton_stop_reason",
       cont_newton_stop_reason(NULL) == CONT_NEWTON_FAILED},
      {"cont_newton_solve", cont_newton_solve(NULL, v, v, NULL, NULL) ==
                                CONT_EINVAL})

NULL_TABLE(nulls_curve,
      {"cont_curve_set", cont_curve_set(NULL, v, v) == CONT_EINVAL},
      {"cont_curve_iterate", cont_curve_iterate(NULL) == CONT_EINVAL},
      {"cont_curve_test", cont_curve_test(NULL) == CONT_EINVAL},
      {"cont_curve_y", cont_curve_y(NULL) == NULL},
      {"cont_curve_tangent", cont_curve_tangent(NULL) == NULL},
      {"cont_curve_tf", cont_curve_tf(NULL) == NULL},
      {"cont_curve_npoints", cont_curve_npoints(NULL) == -1},
      {"cont_curve_step", isnan(cont_curve_step(NULL))},
      {"cont_curve_stop_reason",
       cont_curve_stop_reason(NULL) == CONT_CURVE_FAILED},
      {"cont_curve_failure", cont_curve_failure(NULL) == NULL},
      {"cont_curve_nevents", cont_curve_nevents(NULL) == -1},
      {"cont_curve_event",
       cont_curve_event(NULL, 0, NULL, NULL, NULL, NULL, NULL) ==
           CONT_EINVAL},
      {"cont_curve_set_weights", cont_curve_set_weights(NULL, v) ==
                                     CONT_EINVAL},
      {"cont_curve_weights", cont_curve_weights(NULL) == NULL},
      {"cont_curve_get_num_newton_iters",
       cont_curve_get_num_newton_iters(NULL, &n) == CONT_EINVAL},
      {"cont_curve_get_num_corrector_fails",
       cont_curve_get_num_corrector_fails(NULL, &n) == CONT_EINVAL},
      {"cont_curve_get_num_step_rejections",
       cont_curve_get_num_step_rejections(NULL, &n) == CONT_EINVAL},
      {"cont_curve_get_num_steps",
       cont_curve_get_num_steps(NULL, &n) == CONT_EINVAL},
      {"cont_curve_get_stats", cont_curve_get_stats(NULL, &cs) ==
                                   CONT_EINVAL},
      {"cont_curve_correct",
       cont_curve_correct(NULL, v, v, v, 0.0, NULL) == CONT_EINVAL})

NULL_TABLE(nulls_eq,
      {"cont_eq_set", cont_eq_set(NULL, v, v, 1.0) != CONT_SUCCESS},
      {"cont_eq_iterate", cont_eq_iterate(NULL) != CONT_SUCCESS},
      {"cont_eq_nrows", cont_eq_nrows(NULL) == -1},
      {"cont_eq_get_row", cont_eq_get_row(NULL, 0, &row) == CONT_EINVAL},
      {"cont_eq_nspecial", cont_eq_nspecial(NULL) == -1},
      {"cont_eq_get_special",
       cont_eq_get_special(NULL, 0, &sp) == CONT_EINVAL},
      {"cont_eq_stop_reason",
       cont_eq_stop_reason(NULL) == CONT_CURVE_FAILED},
      {"cont_eq_failure", cont_eq_failure(NULL) == NULL},
      {"cont_eq_curve", cont_eq_curve(NULL) == NULL},
      {"cont_eq_get_stats", cont_eq_get_stats(NULL, &cs, &es) == CONT_EINVAL})

NULL_TABLE(nulls_curve2,
      {"cont_curve2_set_box", cont_curve2_set_box(NULL, 0, 0, 1) ==
                                  CONT_EINVAL},
      {"cont_curve2_set",
       cont_curve2_set(NULL, v, v, NULL, 1) == CONT_EINVAL},
      {"cont_curve2_iterate", cont_curve2_iterate(NULL) == CONT_EINVAL},
      {"cont_curve2_test", cont_curve2_test(NULL) == CONT_EINVAL},
      {"cont_curve2_run",
       cont_curve2_run(NULL, v, v, NULL, 1) == CONT_EINVAL},
      {"cont_curve2_set_fixed", cont_curve2_set_fixed(NULL, v) ==
                                    CONT_EINVAL},
      {"cont_curve2_correct",
       cont_curve2_correct(NULL, v, -1, 0, &rec, NULL) == CONT_EINVAL},
      {"cont_curve2_handover",
       cont_curve2_handover(NULL, NULL, 1) == CONT_EINVAL},
      {"cont_curve2_stop_reason",
       cont_curve2_stop_reason(NULL) == CONT_CURVE_FAILED},
      {"cont_curve2_failure", cont_curve2_failure(NULL) == NULL},
      {"cont_curve2_get_stats",
       cont_curve2_get_stats(NULL, &cs, &es) == CONT_EINVAL},
      {"cont_curve2_npoints", cont_curve2_npoints(NULL) == 0},
      {"cont_curve2_point", cont_curve2_point(NULL, 0, &rec) == CONT_EINVAL},
      {"cont_curve2_nspecial", cont_curve2_nspecial(NULL) == 0},
      {"cont_curve2_special",
       cont_curve2_special(NULL, 0, &rec) == CONT_EINVAL},
      {"cont_curve2_write_tsv",
       cont_curve2_write_tsv(stdout, NULL, NULL, NULL) == CONT_EINVAL},
      {"cont_curve2_write_special_tsv",
       cont_curve2_write_special_tsv(stdout, NULL, NULL, NULL) ==
           CONT_EINVAL})

NULL_TABLE(nulls_chain,
      {"cont_curve2_chain_set_box",
       cont_curve2_chain_set_box(NULL, 0, 0, 1) == CONT_EINVAL},
      {"cont_curve2_chain_run",
       cont_curve2_chain_run(NULL, CONT_CURVE2_FOLD, v, v, NULL, 0) ==
           CONT_EINVAL},
      {"cont_curve2_chain_ncurves", cont_curve2_chain_ncurves(NULL) == 0},
      {"cont_curve2_chain_curve", cont_curve2_chain_curve(NULL, 0) == NULL},
      {"cont_curve2_chain_status",
       cont_curve2_chain_status(NULL, 0) == CONT_EINVAL},
      {"cont_curve2_chain_truncated",
       cont_curve2_chain_truncated(NULL) == 0})

NULL_TABLE(nulls_po,
      {"cont_po_branch_set_pbox",
       cont_po_branch_set_pbox(NULL, 0, 1) == CONT_EINVAL},
      {"cont_po_branch_set_pbox2",
       cont_po_branch_set_pbox2(NULL, 0, 1) == CONT_EINVAL},
      {"cont_po_branch_set_hopf",
       cont_po_branch_set_hopf(NULL, v, v, 1.0, v, v) == CONT_EINVAL},
      {"cont_po_branch_set_orbit",
       cont_po_branch_set_orbit(NULL, 1.0) == CONT_EINVAL},
      {"cont_po_branch_iterate", cont_po_branch_iterate(NULL) ==
                                     CONT_EINVAL},
      {"cont_po_branch_test", cont_po_branch_test(NULL) == CONT_EINVAL},
      {"cont_po_branch_run", cont_po_branch_run(NULL) == CONT_EINVAL},
      {"cont_po_branch_nrows", cont_po_branch_nrows(NULL) == 0},
      {"cont_po_branch_get_row",
       cont_po_branch_get_row(NULL, 0, &prow) == CONT_EINVAL},
      {"cont_po_branch_nspecial", cont_po_branch_nspecial(NULL) == 0},
      {"cont_po_branch_get_special",
       cont_po_branch_get_special(NULL, 0, &psp) == CONT_EINVAL},
      {"cont_po_branch_law", cont_po_branch_law(NULL) == NULL},
      {"cont_po_branch_stop_reason",
       cont_po_branch_stop_reason(NULL) == CONT_CURVE_FAILED},
      {"cont_po_branch_get_stats",
       cont_po_branch_get_stats(NULL, &cs, &es) == CONT_EINVAL},
      {"cont_po_branch_failure", cont_po_branch_failure(NULL) == NULL},
      {"cont_po_branch_nuser", cont_po_branch_nuser(NULL) == 0},
      {"cont_po_branch_param_index",
       cont_po_branch_param_index(NULL) == -1},
      {"cont_po_branch_param_index2",
       cont_po_branch_param_index2(NULL) == -1},
      {"cont_po_branch_po", cont_po_branch_po(NULL) == NULL},
      {"cont_po_branch_tf_defined", cont_po_branch_tf_defined(NULL, 0) == 0},
      {"cont_po_branch_special_orbit",
       cont_po_branch_special_orbit(NULL, 0, NULL) == CONT_EINVAL})

static void null_accessors(check_tally *T) {
  nulls_eval(T);
  nulls_newton(T);
  nulls_curve(T);
  nulls_eq(T);
  nulls_curve2(T);
  nulls_chain(T);
  nulls_po(T);
  /* the free functions and setters take NULL too */
  cont_eval_free(NULL);
  cont_newton_free(NULL);
  cont_curve_free(NULL);
  cont_eq_free(NULL);
  cont_curve2_free(NULL);
  cont_curve2_chain_free(NULL);
  cont_po_branch_free(NULL);
  cont_eval_forget_steps(NULL);
  cont_curve_set_step(NULL, 0.1);
  cont_curve_reset(NULL);
  check_true(T, 1, "free functions and setters given NULL return");
}

/* An allocation refused: no object, CONT_EINVAL and one line naming key. */
static void check_refusal(check_tally *T, const char *what, const void *obj,
                          int status, const char *why, const char *key) {
  int one_line = why && !strchr(why, '\n');
  check_true(T, obj == NULL && status == CONT_EINVAL && one_line &&
                    strstr(why, key) != NULL,
             "%s refused (status %d, why \"%s\", want a line naming %s)",
             what, status, why ? why : "(null)", key);
}

/* An allocation with default parameters accepted: an object, CONT_SUCCESS
 * and an empty why. */
static void check_accepted(check_tally *T, const char *what, const void *obj,
                           int status, const char *why) {
  check_true(T, obj && status == CONT_SUCCESS && why && why[0] == '\0',
             "%s defaults accepted (status %d)", what, status);
}

static void refusals_eval(check_tally *T) {
  cont_problem P = {2, 1, sq_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  int st;
  const char *why;
  /* cont_eval */
  cont_problem bad = P;
  bad.np = 0;
  cont_eval *E = cont_eval_alloc_status(&bad, NULL, &st, &why);
  check_refusal(T, "cont_eval np = 0", E, st, why, "np");
  bad = P;
  bad.f = NULL;
  E = cont_eval_alloc_status(&bad, NULL, &st, &why);
  check_refusal(T, "cont_eval f = NULL", E, st, why, "f ");
  double lo[1] = {1.0}, hi[1] = {0.5};
  bad = P;
  bad.p_lo = lo;
  bad.p_hi = hi;
  E = cont_eval_alloc_status(&bad, NULL, &st, &why);
  check_refusal(T, "cont_eval p_lo > p_hi", E, st, why, "p_lo");
  cont_fd_params fd;
  cont_fd_params_default(&fd);
  fd.B_step = -2.385e-4;
  E = cont_eval_alloc_status(&P, &fd, &st, &why);
  check_refusal(T, "cont_eval B_step < 0", E, st, why, "B_step");
  double typ[2] = {1.0, 0.0};
  cont_fd_params_default(&fd);
  fd.x_typ = typ;
  E = cont_eval_alloc_status(&P, &fd, &st, &why);
  check_refusal(T, "cont_eval x_typ[1] = 0", E, st, why, "x_typ");
  E = cont_eval_alloc_status(&P, NULL, &st, &why);
  check_accepted(T, "cont_eval", E, st, why);
  cont_eval_free(E);
}

static void refusals_newton(check_tally *T) {
  cont_problem P = {2, 1, sq_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  int st;
  const char *why;
  cont_eval *E = cont_eval_alloc(&P, NULL);
  /* cont_newton */
  cont_newton_params np;
  cont_newton_params_default(&np);
  np.armijo = 0.5;
  cont_newton *s = cont_newton_alloc_status(E, &np, &st, &why);
  check_refusal(T, "cont_newton armijo = 0.5", s, st, why, "armijo");
  cont_newton_params_default(&np);
  np.maxit = 0;
  s = cont_newton_alloc_status(E, &np, &st, &why);
  check_refusal(T, "cont_newton maxit = 0", s, st, why, "maxit");
  s = cont_newton_alloc_status(NULL, NULL, &st, &why);
  check_refusal(T, "cont_newton E = NULL", s, st, why, "workspace");
  s = cont_newton_alloc_status(E, NULL, &st, &why);
  check_accepted(T, "cont_newton", s, st, why);
  cont_newton_free(s);
  cont_eval_free(E);
}

static void refusals_curve2(check_tally *T) {
  cont_problem P = {2, 1, sq_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  int st;
  const char *why;
  /* cont_curve2 and its chain */
  cont_problem P3 = P;
  P3.np = 2;
  cont_curve2_params c2;
  cont_curve2_params_default(&c2);
  cont_curve2 *W = cont_curve2_alloc_status(&P3, 7, 0, 1, &c2, &st, &why);
  check_refusal(T, "cont_curve2 kind = 7", W, st, why, "kind");
  W = cont_curve2_alloc_status(&P3, CONT_CURVE2_FOLD, 1, 1, &c2, &st, &why);
  check_refusal(T, "cont_curve2 ip1 = ip2", W, st, why, "ip1");
  c2.max_special = 0;
  W = cont_curve2_alloc_status(&P3, CONT_CURVE2_FOLD, 0, 1, &c2, &st, &why);
  check_refusal(T, "cont_curve2 max_special = 0", W, st, why, "max_special");
  cont_curve2_params_default(&c2);
  c2.curve.hmax = 0.5 * c2.curve.h0;
  W = cont_curve2_alloc_status(&P3, CONT_CURVE2_HOPF, 0, 1, &c2, &st, &why);
  check_refusal(T, "cont_curve2 hmax < h0", W, st, why, "hmax");
  cont_curve2_params_default(&c2);
  c2.fd.jac_step = 0.0;
  W = cont_curve2_alloc_status(&P3, CONT_CURVE2_FOLD, 0, 1, &c2, &st, &why);
  check_refusal(T, "cont_curve2 fd.jac_step = 0", W, st, why, "jac_step");
  cont_problem P1 = P3;
  P1.n = 1;
  W = cont_curve2_alloc_status(&P1, CONT_CURVE2_HOPF, 0, 1, NULL, &st, &why);
  check_refusal(T, "cont_curve2 Hopf with n = 1", W, st, why, "n >= 2");
  W = cont_curve2_alloc_status(&P3, CONT_CURVE2_FOLD, 0, 1, NULL, &st, &why);
  check_accepted(T, "cont_curve2", W, st, why);
  cont_curve2_free(W);
  cont_curve2_chain *C =
      cont_curve2_chain_alloc_status(&P3, 0, 1, NULL, 0, &st, &why);
  check_refusal(T, "cont_curve2_chain max_curves = 0", C, st, why, "max_curves");
  C = cont_curve2_chain_alloc_status(&P3, 0, 2, NULL, 4, &st, &why);
  check_refusal(T, "cont_curve2_chain ip2 = np", C, st, why, "ip1");
  C = cont_curve2_chain_alloc_status(&P3, 0, 1, NULL, 4, &st, &why);
  check_accepted(T, "cont_curve2_chain", C, st, why);
  cont_curve2_chain_free(C);
}

static void refusals_po(check_tally *T) {
  cont_problem P = {2, 1, sq_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  int st;
  const char *why;
  cont_eval *E = cont_eval_alloc(&P, NULL);
  /* cont_po_branch */
  cont_po_params pp;
  cont_po_params_default(&pp);
  cont_po *w = cont_po_alloc(E, &pp);
  cont_po_branch *b = cont_po_branch_alloc_status(w, 3, 0, NULL, NULL, NULL,
                                                  &st, &why);
  check_refusal(T, "cont_po_branch k = 3 (np = 1)", b, st, why, "k ");
  b = cont_po_branch_alloc_status(w, 0, 1, NULL, NULL, NULL, &st, &why);
  check_refusal(T, "cont_po_branch nuser = 1 without fn", b, st, why, "user function");
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.law_points = 3;
  b = cont_po_branch_alloc_status(w, 0, 0, NULL, NULL, &bp, &st, &why);
  check_refusal(T, "cont_po_branch law_points = 3", b, st, why, "law_points");
  cont_po_branch_params_default(&bp);
  bp.curve.shrink = 1.0;
  b = cont_po_branch_alloc_status(w, 0, 0, NULL, NULL, &bp, &st, &why);
  check_refusal(T, "cont_po_branch curve.shrink = 1", b, st, why, "shrink");
  b = cont_po_branch_alloc2_status(w, 0, -1, 1, NULL, NULL, NULL, &st, &why);
  check_refusal(T, "cont_po_branch2 k2 = -1", b, st, why, "k2");
  b = cont_po_branch_alloc_status(NULL, 0, 0, NULL, NULL, NULL, &st, &why);
  check_refusal(T, "cont_po_branch w = NULL", b, st, why, "orbit workspace");
  if (w) {
    b = cont_po_branch_alloc_status(w, 0, 0, NULL, NULL, NULL, &st, &why);
    check_accepted(T, "cont_po_branch", b, st, why);
    cont_po_branch_free(b);
  } else {
    check_true(T, 0, "cont_po_alloc with defaults");
  }
  cont_po_free(w);
  cont_eval_free(E);
}

static void refusals(check_tally *T) {
  refusals_eval(T);
  refusals_newton(T);
  refusals_curve2(T);
  refusals_po(T);
}

static void stop_names(check_tally *T) {
  const char *curve_names[5];
  for (int r = 0; r < 5; r++) curve_names[r] = cont_curve_stop_name(r);
  for (int r = 0; r < 5; r++) {
    check_true(T, cont_eq_stop_name(r) == curve_names[r], "cont_eq reason %d "
               "is the tracer's text (%s)", r, cont_eq_stop_name(r));
    check_true(T, cont_curve2_stop_name(r) == curve_names[r] &&
                      cont_po_branch_stop_name(r) == curve_names[r],
               "curve2 and po_branch reason %d fall back to the tracer's",
               r);
  }
  check_true(T, strstr(cont_curve2_stop_name(CONT_CURVE2_STOP_BT),
                       "Bogdanov") != NULL,
             "CONT_CURVE2_STOP_BT named (%s)",
             cont_curve2_stop_name(CONT_CURVE2_STOP_BT));
  check_true(T, strstr(cont_curve2_stop_name(CONT_CURVE2_STOP_FULL),
                       "max_special") != NULL,
             "CONT_CURVE2_STOP_FULL named (%s)",
             cont_curve2_stop_name(CONT_CURVE2_STOP_FULL));
  check_true(T, strstr(cont_po_branch_stop_name(CONT_PO_STOP_PERIOD),
                       "period") != NULL,
             "CONT_PO_STOP_PERIOD named (%s)",
             cont_po_branch_stop_name(CONT_PO_STOP_PERIOD));
  int distinct = 1;
  for (int a = CONT_NEWTON_RUNNING; a <= CONT_NEWTON_FAILED; a++)
    for (int b = a + 1; b <= CONT_NEWTON_FAILED; b++)
      distinct &= strcmp(cont_newton_stop_name(a),
                         cont_newton_stop_name(b)) != 0;
  check_true(T, distinct && strcmp(cont_newton_stop_name(99), "unknown") == 0,
             "newton reasons have distinct names, others \"unknown\"");
}

static int sing_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = x[0] + x[1] - p[0];
  f[1] = 2 * x[0] + 2 * x[1] - 2 * p[0] + 1.0; /* J singular, no root */
  return 0;
}

static int sing_jac(const double *x, const double *p, double *J, void *u) {
  (void)p; (void)u; (void)x;
  J[0] = 1, J[1] = 2, J[2] = 1, J[3] = 2;
  return 0;
}

static void newton_reasons(check_tally *T) {
  cont_problem P = {2, 1, sq_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_newton *s = cont_newton_alloc(E, NULL);
  double x0[2] = {3.0, 1.0}, p[1] = {2.385};
  check_true(T, cont_newton_stop_reason(s) == CONT_NEWTON_RUNNING,
             "newton before set: running");
  cont_newton_set(s, x0, p);
  while (cont_newton_test(s) == CONT_CONTINUE && cont_newton_iters(s) < 50)
    if (cont_newton_iterate(s)) break;
  check_true(T, cont_newton_stop_reason(s) == CONT_NEWTON_CONVERGED,
             "x^2 = 2.385: %s", cont_newton_stop_name(
                 cont_newton_stop_reason(s)));
  check_close(T, cont_newton_x(s)[0], sqrt(2.385), 1e-12, 0,
              "x^2 = 2.385: root");
  cont_newton_free(s);
  cont_newton_params np;
  cont_newton_params_default(&np);
  np.maxit = 2;
  s = cont_newton_alloc(E, &np);
  cont_newton_set(s, x0, p);
  cont_newton_iterate(s);
  cont_newton_iterate(s);
  check_true(T, cont_newton_test(s) == CONT_CONTINUE &&
                    cont_newton_stop_reason(s) == CONT_NEWTON_MAXITER,
             "maxit = 2 from x = 3: %s",
             cont_newton_stop_name(cont_newton_stop_reason(s)));
  cont_newton_free(s);
  cont_eval_free(E);
  P.f = sing_f;
  P.jac = sing_jac;
  E = cont_eval_alloc(&P, NULL);
  s = cont_newton_alloc(E, NULL);
  cont_newton_set(s, x0, p);
  int st = cont_newton_iterate(s);
  check_true(T, st == CONT_ESING &&
                    cont_newton_stop_reason(s) == CONT_NEWTON_SINGULAR,
             "singular J: %s (%s)", cont_strerror(st),
             cont_newton_stop_name(cont_newton_stop_reason(s)));
  cont_newton_free(s);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  null_accessors(&T);
  refusals(&T);
  stop_names(&T);
  newton_reasons(&T);
  return check_done(&T);
}
