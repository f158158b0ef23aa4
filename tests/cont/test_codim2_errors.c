/* test_codim2_errors.c -- bad input gets a status, never a crash or NaN;
 * a curve that cannot proceed says why and keeps every point so far. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_status.h"

/* cusp normal form; the callback fails (recoverable or fatal) once b2
 * exceeds a limit, to test failure reporting */
typedef struct {
  double b2_limit;
  int rc;
} fail_data;

static int cusp_f(const double *x, const double *p, double *f, void *user) {
  const fail_data *d = user;
  if (d && p[1] > d->b2_limit) return d->rc;
  f[0] = p[0] + p[1] * x[0] - x[0] * x[0] * x[0];
  f[1] = -x[1];
  return 0;
}

/* x' = p0 - x, y' = p1 - y: J = -I, no fold anywhere */
static int linear_f(const double *x, const double *p, double *f, void *user) {
  (void)user;
  f[0] = p[0] - x[0];
  f[1] = p[1] - x[1];
  return 0;
}

static int one_f(const double *x, const double *p, double *f, void *user) {
  (void)user;
  f[0] = p[0] + p[1] * x[0] - x[0] * x[0];
  return 0;
}

static int all_finite(const cont_curve2 *W) {
  cont_curve2_record r;
  for (int i = 0; i < cont_curve2_npoints(W); i++) {
    cont_curve2_point(W, i, &r);
    if (!isfinite(r.p1) || !isfinite(r.p2) || !isfinite(r.x[0])) return 0;
  }
  return 1;
}

static void bad_arguments(check_tally *T) {
  cont_problem P = {0};
  P.n = 2;
  P.np = 2;
  P.f = cusp_f;
  check_true(T, cont_curve2_alloc(NULL, CONT_CURVE2_FOLD, 0, 1, NULL) == NULL,
             "alloc: NULL problem -> NULL");
  check_true(T, cont_curve2_alloc(&P, 7, 0, 1, NULL) == NULL,
             "alloc: unknown kind -> NULL");
  check_true(T, cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 1, 1, NULL) == NULL,
             "alloc: ip1 == ip2 -> NULL");
  check_true(T, cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 2, NULL) == NULL,
             "alloc: parameter index out of range -> NULL");
  cont_problem P1 = {0};
  P1.n = 1;
  P1.np = 2;
  P1.f = one_f;
  check_true(T, cont_curve2_alloc(&P1, CONT_CURVE2_HOPF, 0, 1, NULL) == NULL,
             "alloc: Hopf curve with n = 1 -> NULL");
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.jp_step = 0.0;
  check_true(T, cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, &par) == NULL,
             "alloc: jp_step = 0 -> NULL");
  cont_curve2_params_default(&par);
  par.curve.hmin = -1.0;
  check_true(T, cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, &par) == NULL,
             "alloc: bad tracer parameters -> NULL");

  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  cont_curve2 *H = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, 0, 1, NULL);
  check_true(T, W && H, "alloc: valid fold and Hopf workspaces");
  if (!W || !H) return;
  double x[2] = {0.7, 0.0}, p[2] = {-0.686, 1.47}, xn[2] = {NAN, 0.0};
  check_true(T, cont_curve2_set(W, xn, p, NULL, 1) == CONT_EINVAL,
             "set: NaN state -> CONT_EINVAL");
  check_true(T, cont_curve2_set(W, x, p, NULL, 0) == CONT_EINVAL,
             "set: direction 0 -> CONT_EINVAL");
  check_true(T, cont_curve2_set(W, NULL, p, NULL, 1) == CONT_EINVAL,
             "set: NULL state -> CONT_EINVAL");
  double zero[2] = {0.0, 0.0};
  check_true(T, cont_curve2_set(W, x, p, zero, 1) == CONT_EINVAL,
             "set: zero null-vector guess -> CONT_EINVAL");
  check_true(T, cont_curve2_iterate(NULL) == CONT_EINVAL,
             "iterate: NULL -> CONT_EINVAL");
  check_true(T, cont_curve2_handover(W, H, 1) == CONT_EINVAL,
             "handover: Hopf curve without BT -> CONT_EINVAL");
  check_true(T, cont_curve2_handover(H, W, 1) == CONT_EINVAL,
             "handover: kinds swapped -> CONT_EINVAL");
  cont_curve2_record r;
  check_true(T, cont_curve2_point(W, 0, &r) == CONT_EINVAL &&
                    cont_curve2_special(W, -1, &r) == CONT_EINVAL,
             "accessors: index out of range -> CONT_EINVAL");
  check_true(T, cont_curve2_set_box(W, 9, 0.0, 1.0) == CONT_EINVAL,
             "set_box: component out of range -> CONT_EINVAL");
  check_true(T, !strcmp(cont_curve2_label_name(999), "?") &&
                    !strcmp(cont_curve2_label_name(CONT_CD2_NS), "NS"),
             "label names");
  cont_curve2_free(H);
  cont_curve2_free(W);
  cont_curve2_free(NULL); /* allowed */
}

static void no_fold(check_tally *T) {
  cont_problem P = {0};
  P.n = 2;
  P.np = 2;
  P.f = linear_f;
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  if (!check_true(T, W != NULL, "no-fold problem: workspace")) return;
  double x[2] = {0.3, 0.4}, p[2] = {0.3, 0.4};
  int st = cont_curve2_run(W, x, p, NULL, 1);
  check_true(T, st != CONT_SUCCESS, "no-fold problem: start fails (%s)",
             cont_strerror(st));
  check_true(T, cont_curve2_npoints(W) == 0, "no-fold problem: no point "
             "stored");
  cont_curve2_free(W);
}

static void failing_callback(check_tally *T, int rc) {
  fail_data d = {2.0, rc};
  cont_problem P = {0};
  P.n = 2;
  P.np = 2;
  P.f = cusp_f;
  P.user = &d;
  cont_curve2 *W = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  if (!check_true(T, W != NULL, "rc %+d: workspace", rc)) return;
  double x[2] = {0.7, 0.0}, p[2] = {-0.686, 1.47};
  int st = cont_curve2_run(W, x, p, NULL, -1); /* b2 grows this way */
  int want = rc > 0 ? CONT_ESTEP : CONT_ECALLBACK;
  check_true(T, st == want, "rc %+d: run ends with %s (got %s)", rc,
             cont_strerror(want), cont_strerror(st));
  check_true(T, cont_curve2_stop_reason(W) == CONT_CURVE_FAILED,
             "rc %+d: stop reason FAILED", rc);
  int n = cont_curve2_npoints(W);
  double b2max = 0.0;
  cont_curve2_record r;
  for (int i = 0; i < n; i++) {
    cont_curve2_point(W, i, &r);
    b2max = fmax(b2max, r.p2);
  }
  check_true(T, n > 5, "rc %+d: %d points kept", rc, n);
  check_le(T, b2max, 2.0, "rc %+d: no kept point beyond the failure", rc);
  if (rc > 0) /* recoverable: steps halved down to hmin at the boundary */
    check_close(T, b2max, 2.0, 0, 1e-3, "rc %+d: kept points reach the "
                "failure boundary", rc);
  check_true(T, all_finite(W), "rc %+d: kept points finite", rc);
  FILE *fp = tmpfile();
  if (fp) {
    cont_curve2_write_tsv(fp, W, NULL, NULL);
    rewind(fp);
    char line[4096];
    int failure = 0, resid = 0;
    while (fgets(line, sizeof line, fp)) {
      if (!strncmp(line, "# failure:", 10)) failure++;
      if (!strncmp(line, "# corrector residuals", 21)) resid++;
    }
    fclose(fp);
    check_true(T, failure == 1 && resid == 1, "rc %+d: TSV says why it "
               "stopped (failure line, residual history)", rc);
  }
  cont_curve2_free(W);
}

int main(void) {
  check_tally T = {0, 0};
  bad_arguments(&T);
  no_fold(&T);
  failing_callback(&T, +1);
  failing_callback(&T, -1);
  return check_done(&T);
}
