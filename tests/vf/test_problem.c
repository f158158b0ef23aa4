/* test_problem.c -- the model as a cont_problem (vf_problem).
 *
 * Checks: the adapter's f, J (column-major), df/dp agree with the model
 * (vf_model_rhs / _jac / _dparam) exactly and with central differences of
 * f; B(q1,q2) and C(q1,q2,q3) (from differences of the analytic Jacobian)
 * agree with difference formulas on f and with the engine's own
 * f-based fallbacks (cont_eval with B, C removed), are symmetric and
 * bilinear; callbacks follow the 0 / >0 / <0 convention at domain and
 * parameter violations; the parameter vector and the physical conversion. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_problem.h"
#include "cont/cont_status.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

static double maxabs2(const double a[2]) { return fmax(fabs(a[0]), fabs(a[1])); }

static void check_at(check_tally *T, vf_problem *pr, const double x[2],
                     const double p[3], const char *tag) {
  const cont_problem *cp = vf_problem_cont(pr);
  const vf_model *m;
  vf_problem_model_at(pr, p, &m);
  double f[2], fm[2], J[4], Jm[4];
  cp->f(x, p, f, cp->user);
  vf_model_rhs(m, x, fm);
  check_true(T, f[0] == fm[0] && f[1] == fm[1], "%s: f = vf_model_rhs", tag);
  cp->jac(x, p, J, cp->user);
  vf_model_jac(m, x, Jm);
  check_true(T, J[0] == Jm[0] && J[1] == Jm[2] && J[2] == Jm[1] && J[3] == Jm[3],
             "%s: J = vf_model_jac transposed to column-major", tag);
  /* J against central differences of f, column j = df/dx_j */
  double err = 0.0, scale = 0.0;
  for (int j = 0; j < 2; j++) {
    double h = 1e-6, xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]}, a[2], b[2];
    xp[j] += h;
    xm[j] -= h;
    cp->f(xp, p, a, cp->user);
    cp->f(xm, p, b, cp->user);
    for (int i = 0; i < 2; i++) {
      err = fmax(err, fabs((a[i] - b[i]) / (2 * h) - J[i + 2 * j]));
      scale = fmax(scale, fabs(J[i + 2 * j]));
    }
  }
  check_le(T, err, 1e-7 * fmax(1.0, scale), "%s: J vs central differences of f", tag);
  for (int k = 0; k < 3; k++) {
    double fp[2], fpm[2], pp[3] = {p[0], p[1], p[2]}, pm[3] = {p[0], p[1], p[2]};
    cp->fp(x, p, k, fp, cp->user);
    vf_model_dparam(m, x, (vf_param_id)k, fpm); /* m is the adapter's model */
    check_true(T, fp[0] == fpm[0] && fp[1] == fpm[1], "%s: df/dp_%d = vf_model_dparam", tag, k);
    double h = 1e-6 * fmax(1.0, fabs(p[k])), a[2], b[2], d[2];
    if (p[k] - h >= 0.0) { /* central */
      pp[k] += h;
      pm[k] -= h;
      cp->f(x, pp, a, cp->user);
      cp->f(x, pm, b, cp->user);
      d[0] = (a[0] - b[0]) / (2 * h) - fp[0];
      d[1] = (a[1] - b[1]) / (2 * h) - fp[1];
    } else { /* at eta = 0 (a bound): second-order one-sided */
      double c0[2];
      cp->f(x, p, c0, cp->user);
      pp[k] += h;
      pm[k] += 2 * h;
      cp->f(x, pp, a, cp->user);
      cp->f(x, pm, b, cp->user);
      d[0] = (-3 * c0[0] + 4 * a[0] - b[0]) / (2 * h) - fp[0];
      d[1] = (-3 * c0[1] + 4 * a[1] - b[1]) / (2 * h) - fp[1];
    }
    check_le(T, maxabs2(d), 1e-7 * fmax(1.0, maxabs2(fp)), "%s: df/dp_%d vs central differences", tag, k);
  }
}

/* B and C against difference formulas on f (independent of the adapter's
 * J-based ones) and against the engine's fallbacks. */
static void check_BC(check_tally *T, vf_problem *pr, const double x[2], const double p[3],
                     const char *tag) {
  const cont_problem *cp = vf_problem_cont(pr);
  double q1[2] = {0.613, -0.291}, q2[2] = {-0.174, 0.838}, q3[2] = {0.45, 0.27};
  double B12[2], B21[2], C[2], C2[2];
  cp->B(x, p, q1, q2, B12, cp->user);
  cp->B(x, p, q2, q1, B21, cp->user);
  check_le(T, maxabs2((double[2]){B12[0] - B21[0], B12[1] - B21[1]}), 1e-8 * fmax(1, maxabs2(B12)),
           "%s: B symmetric", tag);
  double q2s[2] = {2.385 * q2[0], 2.385 * q2[1]}, Bs[2];
  cp->B(x, p, q1, q2s, Bs, cp->user);
  check_close(T, Bs[0], 2.385 * B12[0], 1e-9, 1e-12, "%s: B linear in q2", tag);
  /* f-based: B(u,v) = [f(x+h(u+v)) - f(x+h(u-v)) - f(x-h(u-v)) + f(x-h(u+v))]/(4h^2) */
  double h = 1e-4, Bf[2] = {0, 0};
  const double sg[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (int k = 0; k < 4; k++) {
    double xt[2] = {x[0] + h * (sg[k][0] * q1[0] + sg[k][1] * q2[0]),
                    x[1] + h * (sg[k][0] * q1[1] + sg[k][1] * q2[1])}, ft[2];
    cp->f(xt, p, ft, cp->user);
    Bf[0] += sg[k][2] * ft[0] / (4 * h * h);
    Bf[1] += sg[k][2] * ft[1] / (4 * h * h);
  }
  check_le(T, maxabs2((double[2]){B12[0] - Bf[0], B12[1] - Bf[1]}), 1e-6 * fmax(1, maxabs2(B12)),
           "%s: B vs second differences of f", tag);
  cp->C(x, p, q1, q2, q3, C, cp->user);
  cp->C(x, p, q3, q1, q2, C2, cp->user);
  check_le(T, maxabs2((double[2]){C[0] - C2[0], C[1] - C2[1]}), 1e-6 * fmax(1, maxabs2(C)),
           "%s: C symmetric under permutation", tag);
  /* the engine's f-based fallbacks, with the adapter's B and C removed */
  cont_problem bare = *cp;
  bare.B = NULL;
  bare.C = NULL;
  cont_eval *E = cont_eval_alloc(&bare, NULL);
  double Be[2], Ce[2];
  int s1 = cont_eval_B(E, x, p, q1, q2, Be);
  int s2 = cont_eval_C(E, x, p, q1, q2, q3, Ce);
  check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS, "%s: engine fallbacks evaluate", tag);
  check_le(T, maxabs2((double[2]){B12[0] - Be[0], B12[1] - Be[1]}), 1e-6 * fmax(1, maxabs2(B12)),
           "%s: B = engine FD fallback", tag);
  check_le(T, maxabs2((double[2]){C[0] - Ce[0], C[1] - Ce[1]}), 1e-4 * fmax(1, maxabs2(C)),
           "%s: C = engine FD fallback", tag);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, &st);
  vf_params par;
  vf_params_default(&par);
  par.eta_in = 2.385;
  par.eta_mb = 0.613;
  par.shear = 1.37;
  vf_problem *pr = vf_problem_alloc(tab, &par, NULL, &st);
  check_true(&T, pr != NULL && st == VF_SUCCESS, "adapter allocated");
  const cont_problem *cp = vf_problem_cont(pr);
  check_true(&T, cp->n == 2 && cp->np == 3 && cont_problem_check(cp) == CONT_SUCCESS,
             "cont_problem: n = 2, np = 3, well formed");
  double p[3];
  vf_problem_param_vector(pr, p);
  check_true(&T, p[VF_PAR_SHEAR] == 1.37 && p[VF_PAR_ETA_IN] == 2.385 && p[VF_PAR_ETA_MB] == 0.613,
             "parameter vector in vf_param_id order");
  double smax = vf_shape_table_s_max(tab);
  const double xs[4][2] = {{0.31, 0.27}, {0.0137, -0.41}, {0.97 * smax, 0.6}, {-0.021, 0.13}};
  const double ps[3][3] = {{1.37, 2.385, 0.613}, {17.3, 0.41, 3.9}, {0.23, 6.1, 0.0}};
  for (int i = 0; i < 4; i++)
    for (int k = 0; k < 3; k++) {
      char tag[128];
      snprintf(tag, sizeof tag, "x = (%.4g, %.3g), p = (%.3g, %.3g, %.3g)", xs[i][0], xs[i][1],
               ps[k][0], ps[k][1], ps[k][2]);
      check_at(&T, pr, xs[i], ps[k], tag);
      if (i < 2) check_BC(&T, pr, xs[i], ps[k], tag);
    }
  /* callback convention */
  double f[2], xbad[2] = {1.01 * smax, 0.1}, pneg[3] = {1.37, -0.5, 0.0};
  check_true(&T, cp->f(xbad, p, f, cp->user) > 0, "f at s > s_max: recoverable (> 0)");
  check_true(&T, cp->f(xs[0], pneg, f, cp->user) > 0, "f at eta_in < 0: recoverable (> 0)");
  check_true(&T, cp->fp(xs[0], p, 7, f, cp->user) < 0, "df/dp with a bad index: fatal (< 0)");
  const vf_model *m;
  check_true(&T, vf_problem_model_at(pr, pneg, &m) == VF_EINVAL, "model_at with eta_in < 0: VF_EINVAL");
  check_true(&T, cp->f(xs[0], p, f, cp->user) == 0, "f evaluates again after a rejected parameter");
  double alpha, theta;
  vf_problem_physical(pr, (double[2]){0.31, 0.27}, &alpha, &theta);
  check_close(&T, alpha, vf_shape_table_alpha_max(tab) - 0.31 * 0.31, 1e-15, 0, "alpha_D = alpha_max - s^2");
  check_true(&T, theta == 0.27, "theta passed through");
  vf_params badp = par;
  badp.vstar = 0.85;
  check_true(&T, vf_problem_alloc(tab, &badp, NULL, &st) == NULL && st == VF_EINVAL,
             "V* different from the table's: VF_EINVAL");
  vf_problem_free(pr);
  vf_shape_table_free(tab);
  return check_done(&T);
}
