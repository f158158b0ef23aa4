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

/* per_shear: f, J, B, C are the unscaled callbacks divided by the shear g,
 * and df/dp_k matches central differences of the scaled f (also for k =
 * shear, where the division is chain-ruled), in linear and log shear. */
static void check_per_shear(check_tally *T, const vf_shape_table *tab, const vf_params *par,
                            int log_shear) {
  vf_problem_params pp;
  vf_problem_params_default(&pp);
  vf_problem *raw = vf_problem_alloc(tab, par, &pp, NULL);
  pp.per_shear = 1;
  vf_problem *sc = vf_problem_alloc(tab, par, &pp, NULL);
  vf_problem_set_log(raw, VF_PAR_SHEAR, log_shear);
  vf_problem_set_log(sc, VF_PAR_SHEAR, log_shear);
  const cont_problem *a = vf_problem_cont(raw), *b = vf_problem_cont(sc);
  const double x[2] = {0.213, -0.377}, q1[2] = {0.613, -0.291}, q2[2] = {-0.174, 0.838};
  const double gs[3] = {0.0137, 2.385, 7.3e5};
  for (int i = 0; i < 3; i++) {
    double p[3] = {log_shear ? log(gs[i]) : gs[i], 1.9, 0.37};
    double g = log_shear ? exp(p[0]) : gs[i]; /* the value the adapter sees */
    double fa[2], fb[2], Ja[4], Jb[4], Ba[2], Bb[2], Ca[2], Cb[2];
    a->f(x, p, fa, a->user);
    b->f(x, p, fb, b->user);
    a->jac(x, p, Ja, a->user);
    b->jac(x, p, Jb, b->user);
    a->B(x, p, q1, q2, Ba, a->user);
    b->B(x, p, q1, q2, Bb, b->user);
    a->C(x, p, q1, q2, q1, Ca, a->user);
    b->C(x, p, q1, q2, q1, Cb, b->user);
    /* relative to the size of each vector; B and C are difference quotients
     * of J whose rounding (~1e-11 and ~1e-8 relative, header) depends on
     * where the factor 1/g enters */
    double e = 0.0, eB = 0.0, eC = 0.0, sf = maxabs2(fa) / g, sJ = 0.0;
    for (int j = 0; j < 4; j++) sJ = fmax(sJ, fabs(Ja[j]) / g);
    for (int j = 0; j < 2; j++) {
      e = fmax(e, fabs(fb[j] - fa[j] / g) / sf);
      eB = fmax(eB, fabs(Bb[j] - Ba[j] / g) / (maxabs2(Ba) / g));
      eC = fmax(eC, fabs(Cb[j] - Ca[j] / g) / (maxabs2(Ca) / g));
    }
    for (int j = 0; j < 4; j++) e = fmax(e, fabs(Jb[j] - Ja[j] / g) / sJ);
    check_le(T, e, 1e-15, "per_shear (log %d), shear %g: f, J = unscaled / shear", log_shear, g);
    check_le(T, eB, 1e-9, "per_shear (log %d), shear %g: B = unscaled / shear", log_shear, g);
    check_le(T, eC, 1e-6, "per_shear (log %d), shear %g: C = unscaled / shear", log_shear, g);
    for (int k = 0; k < 3; k++) {
      double fp[2], pp1[3] = {p[0], p[1], p[2]}, pm1[3] = {p[0], p[1], p[2]}, u[2], v[2];
      double h = 1e-6 * fmax(1.0, fabs(p[k]));
      b->fp(x, p, k, fp, b->user);
      pp1[k] += h;
      pm1[k] -= h;
      b->f(x, pp1, u, b->user);
      b->f(x, pm1, v, b->user);
      double d = fmax(fabs((u[0] - v[0]) / (2 * h) - fp[0]), fabs((u[1] - v[1]) / (2 * h) - fp[1]));
      check_le(T, d, 1e-7 * fmax(1.0, maxabs2(fp)),
               "per_shear (log %d), shear %g: d(f/shear)/dp_%d vs central differences",
               log_shear, g, k);
    }
  }
  vf_problem_free(raw);
  vf_problem_free(sc);
}

/* physical_only: every callback refuses s < 0 (recoverable), accepts s = 0
 * and s > 0 with the same values as without the option. */
static void check_physical_only(check_tally *T, const vf_shape_table *tab, const vf_params *par) {
  vf_problem_params pp;
  vf_problem_params_default(&pp);
  pp.physical_only = 1;
  vf_problem *pr = vf_problem_alloc(tab, par, &pp, NULL);
  vf_problem *open = vf_problem_alloc(tab, par, NULL, NULL);
  const cont_problem *cp = vf_problem_cont(pr), *co = vf_problem_cont(open);
  double p[3], f[2], J[4], q[2] = {0.3, 0.7}, out[2], fo[2];
  vf_problem_param_vector(pr, p);
  const double xneg[2] = {-0.0137, 0.2}, xzero[2] = {0.0, 0.2}, xpos[2] = {0.0137, 0.2};
  check_true(T, cp->f(xneg, p, f, cp->user) > 0 && cp->jac(xneg, p, J, cp->user) > 0 &&
                    cp->fp(xneg, p, 1, f, cp->user) > 0 &&
                    cp->B(xneg, p, q, q, out, cp->user) > 0 &&
                    cp->C(xneg, p, q, q, q, out, cp->user) > 0,
             "physical_only: f, J, f_p, B, C at s = -0.0137 recoverable (> 0)");
  check_true(T, co->f(xneg, p, fo, co->user) == 0, "default: s = -0.0137 evaluates");
  check_true(T, cp->f(xzero, p, f, cp->user) == 0 && co->f(xzero, p, fo, co->user) == 0 &&
                    f[0] == fo[0] && f[1] == fo[1], "physical_only: s = 0 evaluates, same f");
  check_true(T, cp->f(xpos, p, f, cp->user) == 0 && co->f(xpos, p, fo, co->user) == 0 &&
                    f[0] == fo[0] && f[1] == fo[1], "physical_only: s = 0.0137 evaluates, same f");
  vf_problem_free(pr);
  vf_problem_free(open);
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
  check_per_shear(&T, tab, &par, 0);
  check_per_shear(&T, tab, &par, 1);
  check_physical_only(&T, tab, &par);
  vf_problem_params bad_pp;
  vf_problem_params_default(&bad_pp);
  bad_pp.per_shear = 2;
  check_true(&T, vf_problem_alloc(tab, &par, &bad_pp, &st) == NULL && st == VF_EINVAL,
             "per_shear = 2 refused: VF_EINVAL");
  vf_params badp = par;
  badp.vstar = 0.85;
  check_true(&T, vf_problem_alloc(tab, &badp, NULL, &st) == NULL && st == VF_EINVAL,
             "V* different from the table's: VF_EINVAL");
  vf_problem_free(pr);
  vf_shape_table_free(tab);
  return check_done(&T);
}
