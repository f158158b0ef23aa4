/* test_eq_failure.c -- failure reporting: a continuation whose callback
 * fails beyond some parameter value stops, says why (status, text, last
 * step, corrector residual history) and keeps every point computed so far,
 * in memory and in the branch TSV.  Recoverable (> 0) and fatal (< 0)
 * callback failures; bad input gets a status, never a crash. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eq_helpers.h"

#define MU_FAIL 0.4173

typedef struct {
  int fatal;
} fail_user;

/* x' = mu + x - x^3, y' = -y; the callback refuses mu > MU_FAIL. */
static int f_fail(const double *x, const double *p, double *f, void *u) {
  const fail_user *fu = u;
  if (p[0] > MU_FAIL) return fu->fatal ? -1 : 1;
  f[0] = p[0] + x[0] - x[0] * x[0] * x[0];
  f[1] = -x[1];
  return 0;
}

static void run(check_tally *T, int fatal) {
  fail_user fu = {fatal};
  cont_problem P = {2, 1, f_fail, NULL, NULL, NULL, 0, NULL, NULL, &fu, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -2.0, 2.0);
  /* upper branch of mu = x^3 - x (x > 1/sqrt3), where mu increases with x
   * without a fold: start at mu = 0 (x = 1), run into mu > MU_FAIL */
  double x0[2] = {1.02, 0.1}, p0[1] = {0.0};
  int st = cont_eq_run(b, x0, p0, 1.0);
  const char *tag = fatal ? "fatal callback" : "recoverable callback";
  int want = fatal ? CONT_ECALLBACK : CONT_ESTEP;
  check_true(T, st == want, "%s: run returns %s (got %s)", tag,
             cont_strerror(want), cont_strerror(st));
  check_true(T, cont_eq_stop_reason(b) == CONT_CURVE_FAILED,
             "%s: stop reason FAILED", tag);
  const cont_curve_failure_info *fi = cont_eq_failure(b);
  check_true(T, fi->status == want && fi->what && fi->what[0],
             "%s: failure text '%s'", tag, fi->what ? fi->what : "");
  int nr = cont_eq_nrows(b);
  cont_eq_row last;
  cont_eq_get_row(b, nr - 1, &last);
  check_true(T, nr > 5, "%s: points kept (%d rows)", tag, nr);
  check_true(T, last.p[0] <= MU_FAIL, "%s: last row mu = %.9f <= %g", tag,
             last.p[0], MU_FAIL);
  if (!fatal) {
    /* within the central-difference step of f_p (6e-6 |mu|) of the failure:
     * nearer, the f_p stencil itself crosses MU_FAIL */
    check_true(T, last.p[0] > MU_FAIL - 1e-5,
               "%s: the run got within 1e-5 of the failure (mu = %.9f)", tag,
               last.p[0]);
    check_le(T, fi->h_last, 2e-9, "%s: last step tried below the minimum", tag);
  }
  check_true(T, last.type == CONT_SP_END, "%s: last row labelled EP", tag);
  /* the TSV has every row plus the failure footer */
  FILE *fp = tmpfile();
  st = cont_eq_write_branch(fp, b, NULL, NULL);
  check_true(T, st == CONT_SUCCESS, "%s: branch TSV written", tag);
  rewind(fp);
  char line[4096];
  int data = 0, header = 0, footer_fail = 0, footer_res = 0;
  while (fgets(line, sizeof line, fp)) {
    if (line[0] == '#') {
      if (strstr(line, "# failure:") && strstr(line, cont_strerror(want)))
        footer_fail = 1;
      if (strstr(line, "# corrector residuals")) footer_res = 1;
      if (!strncmp(line, "# columns:\trow\t", 15)) header = 1;
    } else {
      data++;
    }
  }
  fclose(fp);
  check_true(T, header, "%s: TSV column header present", tag);
  check_true(T, data == nr, "%s: TSV keeps all %d rows (got %d)", tag, nr, data);
  check_true(T, footer_fail, "%s: TSV footer names the failure", tag);
  check_true(T, footer_res, "%s: TSV footer has the residual history", tag);
  cont_eq_free(b);
  cont_eval_free(E);
}

static void bad_input(check_tally *T) {
  fail_user fu = {0};
  cont_problem P = {2, 1, f_fail, NULL, NULL, NULL, 0, NULL, NULL, &fu, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  check_true(T, cont_eq_alloc(E, 1, NULL) == NULL,
             "alloc refuses a parameter index >= np");
  check_true(T, cont_eq_alloc(NULL, 0, NULL) == NULL, "alloc refuses E = NULL");
  cont_problem Pbad = P;
  Pbad.n = 0;
  check_true(T, cont_eval_alloc(&Pbad, NULL) == NULL, "eval refuses n = 0");
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  double x0[2] = {NAN, 0}, p0[1] = {0.1};
  check_true(T, cont_eq_set(b, x0, p0, 1.0) == CONT_EINVAL,
             "set refuses a NaN start");
  x0[0] = 1.0;
  check_true(T, cont_eq_set(b, x0, p0, 0.5) == CONT_EINVAL,
             "set refuses dir not +-1");
  check_true(T, cont_eq_set_pbox(b, 1.0, -1.0) == CONT_EINVAL,
             "pbox refuses lo > hi");
  check_true(T, cont_eq_get_row(b, 5, &(cont_eq_row){0}) == CONT_EINVAL,
             "row index out of range refused");
  /* no equilibrium near the guess: x' = mu + x - x^3 at mu = 5 has one root;
   * a Newton limit of 2 iterations makes it fail with a status */
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.newton.maxit = 2;
  cont_eq *b2 = cont_eq_alloc(E, 0, &par);
  double x1[2] = {-3.0, 0}, p1[1] = {0.3};
  int st = cont_eq_set(b2, x1, p1, 1.0);
  check_true(T, st == CONT_EMAXITER, "start Newton failure reported (%s)",
             cont_strerror(st));
  cont_eq_free(b2);
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  run(&T, 0);
  run(&T, 1);
  bad_input(&T);
  return check_done(&T);
}
