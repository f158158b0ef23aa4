/* test_eq_api.c -- the equilibrium API off the happy path:
 *  - an allocation that refuses its parameters says why (status + text);
 *  - accessors given NULL return an error value, not a crash;
 *  - f returning NaN with status 0 is reported as CONT_ENAN / "NaN", not as
 *    a recoverable callback failure;
 *  - omega is kept at a Hopf point when only the l1 stage fails;
 *  - the TSV footer after a failed start says that the start failed;
 *  - user test functions: their zeros are reported as UZ points at the
 *    closed-form positions;
 *  - restart from a saved table row (cont_eq_read_row + cont_eq_set). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eq_helpers.h"

#define PA 0.3719
#define PU 0.8123
#define W0 1.2417

/* x0' = p - x0, x1' = -1.3 x1: branch x0 = p */
static int lin_f(const double *x, const double *p, double *f, void *u) {
  f[0] = p[0] - x[0];
  f[1] = -1.3 * x[1];
  if (u && p[0] > 0.5) f[0] = NAN; /* u != NULL: NaN beyond p = 0.5 */
  return 0;
}

static void alloc_refusal(check_tally *T) {
  cont_problem P = {2, 1, lin_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.curve.hmax = 0.5 * par.curve.h0;
  int st = -1;
  const char *why = NULL;
  cont_eq *b = cont_eq_alloc_status(E, 0, &par, &st, &why);
  check_true(T, b == NULL && st == CONT_EINVAL && why && strstr(why, "hmax"),
             "hmax < h0: refused with a reason (status %d, \"%s\")", st,
             why ? why : "(null)");
  check_true(T, cont_eq_alloc(E, 0, &par) == NULL,
             "the old cont_eq_alloc still refuses it (NULL)");
  b = cont_eq_alloc_status(E, 3, NULL, &st, &why);
  check_true(T, b == NULL && st == CONT_EINVAL && strstr(why, "index"),
             "k out of range: \"%s\"", why);
  b = cont_eq_alloc_status(E, 0, NULL, &st, &why);
  check_true(T, b != NULL && st == CONT_SUCCESS && why && !why[0],
             "defaults accepted (status %d)", st);
  cont_eq_free(b);
  cont_curve_fns F = {1, NULL, NULL, NULL, 0, 0, NULL, NULL, NULL};
  cont_curve *c = cont_curve_alloc_status(&F, NULL, &st, &why);
  check_true(T, c == NULL && st == CONT_EINVAL && strstr(why, "H"),
             "curve without H: \"%s\"", why);
  cont_eval_free(E);
}

static void null_accessors(check_tally *T) {
  cont_eq_row row;
  cont_eq_special sp;
  check_true(T, cont_eq_nrows(NULL) == -1 && cont_eq_nspecial(NULL) == -1 &&
                    cont_eq_dim(NULL) == -1 && cont_eq_nparams(NULL) == -1,
             "cont_eq counts of NULL: -1");
  check_true(T, cont_eq_get_row(NULL, 0, &row) == CONT_EINVAL &&
                    cont_eq_get_special(NULL, 0, &sp) == CONT_EINVAL,
             "cont_eq_get_row / _special of NULL: CONT_EINVAL");
  check_true(T, cont_eq_failure(NULL) == NULL && cont_eq_curve(NULL) == NULL &&
                    cont_eq_stop_reason(NULL) == CONT_CURVE_FAILED,
             "cont_eq_failure / _curve / _stop_reason of NULL");
  check_true(T, cont_curve_y(NULL) == NULL && cont_curve_npoints(NULL) == -1 &&
                    cont_curve_failure(NULL) == NULL &&
                    isnan(cont_curve_step(NULL)) &&
                    cont_curve_nevents(NULL) == -1,
             "cont_curve accessors of NULL");
}

static void nan_reported(check_tally *T) {
  int flag = 1;
  cont_problem P = {2, 1, lin_f, NULL, NULL, NULL, 0, NULL, NULL, &flag, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double x[2] = {0.6, 0.0}, p[1] = {0.6}, f[2];
  int st = cont_eval_f(E, x, p, f);
  check_true(T, st == CONT_ENAN && strstr(cont_strerror(st), "NaN"),
             "cont_eval_f: NaN with status 0 -> CONT_ENAN (\"%s\")",
             cont_strerror(st));
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, 0.0, 1.0);
  double x0[2] = {0.2, 0.0}, p0[1] = {0.2};
  st = cont_eq_run(b, x0, p0, 1.0);
  const cont_curve_failure_info *fi = cont_eq_failure(b);
  check_true(T, st != CONT_SUCCESS && fi && strstr(fi->what, "NaN") &&
                    !strstr(fi->what, "recoverable"),
             "run into the NaN region: \"%s\"", fi ? fi->what : "(null)");
  cont_eq_free(b);
  cont_eval_free(E);
}

/* Hopf normal form, mu = p: omega = W0; its B callback always fails */
static int hb_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  double r2 = x[0] * x[0] + x[1] * x[1];
  f[0] = p[0] * x[0] - W0 * x[1] - x[0] * r2;
  f[1] = W0 * x[0] + p[0] * x[1] - x[1] * r2;
  return 0;
}
static int hb_B_fails(const double *x, const double *p, const double *q1,
                      const double *q2, double *out, void *u) {
  (void)out; (void)p; (void)q1; (void)q2; (void)u; (void)x;
  return 1;
}

static void omega_kept(check_tally *T) {
  cont_problem P = {2, 1, hb_f, NULL, NULL, NULL, 0, hb_B_fails, NULL, NULL,
                    NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -0.5, 0.5);
  double x0[2] = {0.0, 0.0}, p0[1] = {-0.31};
  int st = cont_eq_run(b, x0, p0, 1.0);
  int h = find_special(b, CONT_SP_HOPF, 0.0);
  cont_eq_special sp;
  check_true(T, st == CONT_SUCCESS && h >= 0, "Hopf found (%s)",
             cont_strerror(st));
  if (h >= 0 && !cont_eq_get_special(b, h, &sp)) {
    check_true(T, sp.status != CONT_SUCCESS && isnan(sp.l1),
               "l1 failed (status %d), l1 NAN", sp.status);
    check_close(T, sp.omega, W0, 1e-10, 0, "omega kept");
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

static void footer_after_failed_start(check_tally *T) {
  cont_problem P = {2, 1, hb_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.newton.maxit = 1; /* one iteration from far away: no convergence */
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  double x0[2] = {3.1, -2.7}, p0[1] = {0.4};
  int st = cont_eq_set(b, x0, p0, 1.0);
  FILE *fp = tmpfile();
  cont_eq_write_branch(fp, b, NULL, NULL);
  rewind(fp);
  char buf[4096];
  size_t nr = fread(buf, 1, sizeof buf - 1, fp);
  buf[nr] = 0;
  fclose(fp);
  check_true(T, st != CONT_SUCCESS && strstr(buf, "# stopped: FAILED") &&
                    strstr(buf, "start"),
             "footer after a failed start: \"# stopped: FAILED\" and the "
             "start named");
  cont_eq_free(b);
  cont_eval_free(E);
}

/* user functions: g0 = x0 - PA, g1 = p - PU on the branch x0 = p */
static int ufun(const double *x, const double *p, double *g, void *d) {
  int *calls = d;
  (*calls)++;
  g[0] = x[0] - PA;
  g[1] = p[0] - PU;
  return 0;
}

static void user_functions(check_tally *T, double dir) {
  cont_problem P = {2, 1, lin_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, 0.0, 1.0);
  int calls = 0;
  int st = cont_eq_set_user_functions(b, 2, ufun, &calls);
  double x0[2] = {dir > 0 ? 0.05 : 0.95, 0.0}, p0[1] = {x0[0]};
  if (!st) st = cont_eq_run(b, x0, p0, dir);
  check_true(T, st == CONT_SUCCESS && calls > 0 &&
                    cont_eq_stop_reason(b) == CONT_CURVE_BOX,
             "UZ dir %+g: run to the box (%s)", dir, cont_strerror(st));
  check_true(T, count_special(b, CONT_SP_USER) == 2 && cont_eq_nspecial(b) == 2,
             "UZ dir %+g: two UZ points, nothing else (%d)", dir,
             cont_eq_nspecial(b));
  for (int i = 0; i < 2; i++) {
    double want = i ? PU : PA;
    int s = find_special(b, CONT_SP_USER, want);
    cont_eq_special sp;
    if (s < 0 || cont_eq_get_special(b, s, &sp)) continue;
    check_true(T, sp.user_index == i && sp.status == CONT_SUCCESS &&
                    !strcmp(cont_sp_label(sp.type), "UZ"),
               "UZ dir %+g: g%d zero labelled UZ (index %d)", dir, i,
               sp.user_index);
    check_close(T, sp.p[0], want, 0, 1e-12, "UZ dir %+g: g%d zero at p", dir,
                i);
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

static void restart_from_row(check_tally *T) {
  cont_problem P = {2, 1, hb_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL,
                    NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, -0.5, 0.5);
  double x0[2] = {0.0, 0.0}, p0[1] = {-0.4137};
  cont_eq_run(b, x0, p0, 1.0);
  FILE *fp = tmpfile();
  cont_eq_write_branch(fp, b, NULL, NULL);
  rewind(fp);
  double x[2], p[1];
  int st = cont_eq_read_row(fp, 7, 2, 1, x, p);
  cont_eq_row row;
  cont_eq_get_row(b, 7, &row);
  check_true(T, st == CONT_SUCCESS, "row 7 read back (%s)", cont_strerror(st));
  check_close(T, p[0], row.p[0], 1e-14, 1e-300, "row 7: p as computed");
  rewind(fp);
  check_true(T, cont_eq_read_row(fp, 100000, 2, 1, x, p) == CONT_EINVAL,
             "missing row: CONT_EINVAL");
  rewind(fp);
  check_true(T, cont_eq_read_row(fp, 7, 3, 1, x, p) == CONT_EINVAL,
             "wrong n: CONT_EINVAL");
  fclose(fp);
  cont_eq *b2 = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b2, -0.5, 0.5);
  st = cont_eq_run(b2, x, p, 1.0);
  cont_eq_row r0;
  cont_eq_get_row(b2, 0, &r0);
  check_true(T, st == CONT_SUCCESS && count_special(b2, CONT_SP_HOPF) ==
                    count_special(b, CONT_SP_HOPF),
             "restarted branch: the same Hopf points (%d)",
             count_special(b2, CONT_SP_HOPF));
  check_close(T, r0.p[0], row.p[0], 1e-14, 1e-300,
              "restarted branch starts at the saved row");
  cont_eq_free(b2);
  cont_eq_free(b);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  alloc_refusal(&T);
  null_accessors(&T);
  nan_reported(&T);
  omega_kept(&T);
  footer_after_failed_start(&T);
  user_functions(&T, +1.0);
  user_functions(&T, -1.0);
  restart_from_row(&T);
  return check_done(&T);
}
