/* test_engine_units.c -- unit checks of the engine modules below the
 * continuation: finite-difference fallbacks of cont_problem (against exact
 * derivatives), damped Newton (convergence, damping, singular Jacobian, no
 * root), dense eigenvalues and the stability count, the bialternate product
 * (matrix determinant = product of lambda_i + lambda_j). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "cont/cont_codim1.h"
#include "cont/cont_eig.h"
#include "cont/cont_newton.h"
#include "cont/cont_problem.h"
#include "cont/cont_status.h"

/* ---- a cubic map with exact derivatives: f = A x + Q(x,x) + K(x,x,x) + p */
static int cub_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = 2.385 * x[0] - 0.71 * x[1] + 1.3 * x[0] * x[1] + 0.37 * x[2] * x[2] * x[0] + p[0];
  f[1] = -1.12 * x[1] + 0.5 * x[2] + 0.83 * x[0] * x[0] - 0.29 * x[1] * x[1] * x[1] + p[1] * x[0];
  f[2] = 0.61 * x[0] - 1.9 * x[2] + 0.44 * x[1] * x[2] + 0.17 * x[0] * x[1] * x[2];
  return 0;
}
static int cub_jac(const double *x, const double *p, double *J, void *u) {
  (void)u;
  J[0] = 2.385 + 1.3 * x[1] + 0.37 * x[2] * x[2];
  J[1] = 1.66 * x[0] + p[1];
  J[2] = 0.61 + 0.17 * x[1] * x[2];
  J[3] = -0.71 + 1.3 * x[0];
  J[4] = -1.12 - 0.87 * x[1] * x[1];
  J[5] = 0.44 * x[2] + 0.17 * x[0] * x[2];
  J[6] = 0.74 * x[2] * x[0];
  J[7] = 0.5;
  J[8] = -1.9 + 0.44 * x[1] + 0.17 * x[0] * x[1];
  return 0;
}
static int cub_fp(const double *x, const double *p, int k, double *fp, void *u) {
  (void)p; (void)u;
  fp[0] = k == 0 ? 1.0 : 0.0;
  fp[1] = k == 1 ? x[0] : 0.0;
  fp[2] = 0.0;
  return 0;
}
/* exact symmetric second / third derivatives */
static int cub_B(const double *x, const double *p, const double *a,
                 const double *b, double *o, void *u) {
  (void)p; (void)u;
  o[0] = 1.3 * (a[0] * b[1] + a[1] * b[0]) +
         0.37 * 2 * (x[2] * x[2] * 0 + x[0] * a[2] * b[2] + x[2] * (a[0] * b[2] + a[2] * b[0]));
  o[1] = 0.83 * 2 * a[0] * b[0] - 0.29 * 6 * x[1] * a[1] * b[1];
  o[2] = 0.44 * (a[1] * b[2] + a[2] * b[1]) +
         0.17 * (x[0] * (a[1] * b[2] + a[2] * b[1]) + x[1] * (a[0] * b[2] + a[2] * b[0]) +
                 x[2] * (a[0] * b[1] + a[1] * b[0]));
  return 0;
}
static int cub_C(const double *x, const double *p, const double *a,
                 const double *b, const double *c, double *o, void *u) {
  (void)p; (void)u; (void)x;
  /* d3 of 0.37 x0 x2^2: 0.37 * 2 (a0 b2 c2 + a2 b0 c2 + a2 b2 c0) */
  o[0] = 0.74 * (a[0] * b[2] * c[2] + a[2] * b[0] * c[2] + a[2] * b[2] * c[0]);
  o[1] = -0.29 * 6 * a[1] * b[1] * c[1];
  o[2] = 0.17 * (a[0] * b[1] * c[2] + a[0] * b[2] * c[1] + a[1] * b[0] * c[2] +
                 a[1] * b[2] * c[0] + a[2] * b[0] * c[1] + a[2] * b[1] * c[0]);
  return 0;
}

static double maxdiff(int n, const double *a, const double *b) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

static void fd_fallbacks(check_tally *T) {
  cont_problem Pe = {3, 2, cub_f, cub_jac, cub_fp, NULL, 0, cub_B, cub_C, NULL, NULL, NULL};
  cont_problem Pf = {3, 2, cub_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *Ee = cont_eval_alloc(&Pe, NULL), *Ef = cont_eval_alloc(&Pf, NULL);
  double x[3] = {0.7312, -1.2391, 0.4417}, p[2] = {0.318, 1.4471};
  double Je[9], Jf[9], a[3], b[3];
  cont_eval_jac(Ee, x, p, Je);
  cont_eval_jac(Ef, x, p, Jf);
  check_le(T, maxdiff(9, Je, Jf), 1e-9, "central-difference J = exact J");
  cont_fd_params fd;
  cont_fd_params_default(&fd);
  fd.jac_central = 0;
  fd.jac_step = 1.5e-8;
  cont_eval *Eff = cont_eval_alloc(&Pf, &fd);
  cont_eval_jac(Eff, x, p, Jf);
  check_le(T, maxdiff(9, Je, Jf), 1e-6, "forward-difference J = exact J (O(h))");
  for (int k = 0; k < 2; k++) {
    cont_eval_fp(Ee, x, p, k, a);
    cont_eval_fp(Ef, x, p, k, b);
    check_le(T, maxdiff(3, a, b), 1e-9, "FD f_p%d = exact", k);
  }
  double q1[3] = {0.3, -1.1, 0.7}, q2[3] = {-0.45, 0.2, 1.3}, q3[3] = {1.1, 0.6, -0.2};
  cont_eval_B(Ee, x, p, q1, q2, a);
  cont_eval_B(Ef, x, p, q1, q2, b);
  check_le(T, maxdiff(3, a, b), 1e-7, "FD B(q1,q2) = exact");
  cont_eval_C(Ee, x, p, q1, q2, q3, a);
  cont_eval_C(Ef, x, p, q1, q2, q3, b);
  check_le(T, maxdiff(3, a, b), 1e-7, "FD C(q1,q2,q3) = exact (Richardson)");
  /* complex B(q, conj q) is real; complex C by multilinearity */
  double qr[3] = {0.3, -1.1, 0.7}, qi[3] = {0.25, 0.4, -0.9}, mqi[3], br[3], bi[3];
  for (int i = 0; i < 3; i++) mqi[i] = -qi[i];
  cont_eval_B_complex(Ee, x, p, qr, qi, qr, mqi, br, bi);
  check_le(T, fabs(bi[0]) + fabs(bi[1]) + fabs(bi[2]), 1e-14,
           "B(q, conj q) has zero imaginary part");
  cont_eval_B(Ee, x, p, qr, qr, a);
  cont_eval_B(Ee, x, p, qi, qi, b);
  for (int i = 0; i < 3; i++) a[i] += b[i];
  check_le(T, maxdiff(3, a, br), 1e-14, "B(q, conj q) = B(qr,qr) + B(qi,qi)");
  /* B, C as differences of the exact Jacobian (BC_from_jac, default) */
  cont_problem Pj = {3, 2, cub_f, cub_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *Ej = cont_eval_alloc(&Pj, NULL);
  cont_eval_B(Ee, x, p, q1, q2, a);
  cont_eval_B(Ej, x, p, q1, q2, b);
  check_le(T, maxdiff(3, a, b), 1e-8, "B from differences of J = exact");
  cont_eval_C(Ee, x, p, q1, q2, q3, a);
  cont_eval_C(Ej, x, p, q1, q2, q3, b);
  check_le(T, maxdiff(3, a, b), 1e-8, "C from differences of J = exact");
  cont_eval_free(Ej);
  cont_eval_free(Ee);
  cont_eval_free(Ef);
  cont_eval_free(Eff);
}

/* ---- Newton ---- */
static int atan_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = atan(x[0] - p[0]);       /* undamped Newton diverges from |x| > 1.39 */
  f[1] = x[1] * x[1] * x[1] + x[1] - 2.385;
  return 0;
}
static int noroot_f(const double *x, const double *p, double *f, void *u) {
  (void)p; (void)u;
  f[0] = x[0] * x[0] + 0.5;
  return 0;
}
static int sing_f(const double *x, const double *p, double *f, void *u) {
  (void)p; (void)u;
  f[0] = x[0] * x[0] - 1.0;   /* J = 2 x = 0 at x = 0 */
  return 0;
}

static void newton(check_tally *T) {
  cont_problem P = {2, 1, atan_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double x[2] = {3.7, 0.2}, p[1] = {0.4113};
  int it = 0, st = cont_newton_solve(E, x, p, NULL, &it);
  /* root of y^3 + y - 2.385 by Cardano-free check: residual */
  check_true(T, st == CONT_SUCCESS, "damped Newton converges from atan's "
             "divergence region (%s, %d iterations)", cont_strerror(st), it);
  check_close(T, x[0], 0.4113, 0, 1e-12, "Newton: x0 = p");
  check_le(T, fabs(x[1] * x[1] * x[1] + x[1] - 2.385), 1e-12, "Newton: x1 root");
  /* set / iterate / test by hand */
  cont_newton *s = cont_newton_alloc(E, NULL);
  double x0[2] = {1.2, 1.9};
  cont_newton_set(s, x0, p);
  int k = 0;
  while (cont_newton_test(s) == CONT_CONTINUE && k < 50 && cont_newton_iterate(s) == 0) k++;
  check_true(T, cont_newton_test(s) == CONT_SUCCESS, "Newton set/iterate/test converges (%d)", k);
  check_le(T, cont_newton_residual(s), 1e-10, "Newton residual after test");
  cont_newton_free(s);
  cont_eval_free(E);

  cont_problem Pn = {1, 1, noroot_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *En = cont_eval_alloc(&Pn, NULL);
  double xn[1] = {0.9};
  st = cont_newton_solve(En, xn, p, NULL, NULL);
  check_true(T, st == CONT_EMAXITER || st == CONT_ESING,
             "no real root: Newton reports no convergence (%s)", cont_strerror(st));
  cont_eval_free(En);

  cont_problem Ps = {1, 1, sing_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *Es = cont_eval_alloc(&Ps, NULL);
  double xs[1] = {0.0};
  st = cont_newton_solve(Es, xs, p, NULL, NULL);
  check_true(T, st == CONT_ESING, "singular Jacobian reported (%s)",
             cont_strerror(st));
  cont_eval_free(Es);
}

/* ---- eigenvalues ---- */
static void eig(check_tally *T) {
  /* block upper triangular: eigenvalues 0.7 +- 2.1 i, -1.385, 3e-9, 2e-7 */
  const int n = 5;
  double A[25] = {0};
#define a(i, j) A[(i) + (j) * n]
  a(0, 0) = 0.7; a(0, 1) = 2.1; a(1, 0) = -2.1; a(1, 1) = 0.7;
  a(2, 2) = -1.385; a(3, 3) = 3e-9; a(4, 4) = 2e-7;
  a(0, 2) = 0.3; a(1, 3) = -0.8; a(2, 4) = 1.1; a(0, 4) = 0.25; a(3, 4) = 0.6;
#undef a
  cont_eig *w = cont_eig_alloc(n, CONT_EIG_RIGHT | CONT_EIG_LEFT);
  double re[5], im[5];
  check_true(T, cont_eig_dense(w, A, re, im) == CONT_SUCCESS, "dgeev ok");
  int found = 0;
  for (int k = 0; k < n; k++) {
    if (fabs(re[k] - 0.7) < 1e-12 && fabs(fabs(im[k]) - 2.1) < 1e-12) found |= 1;
    if (fabs(re[k] + 1.385) < 1e-12 && im[k] == 0) found |= 2;
    if (fabs(re[k] - 3e-9) < 1e-15 && im[k] == 0) found |= 4;
  }
  check_true(T, found == 7, "dgeev: the known eigenvalues");
  /* right/left vector residuals for the complex pair */
  const double *VR = cont_eig_right(w), *VL = cont_eig_left(w);
  int j = -1;
  for (int k = 0; k < n; k++)
    if (im[k] > 0) j = k;
  double res = 0, resl = 0;
  for (int i = 0; i < n; i++) {
    double sr = 0, si = 0, lr = 0, li = 0;
    for (int m = 0; m < n; m++) {
      sr += A[i + m * n] * VR[m + j * n];
      si += A[i + m * n] * VR[m + (j + 1) * n];
      /* (A^T u)_i, u = VL_j + i VL_{j+1}; u^H A = lambda u^H <=> A^T u = conj(lambda) u */
      lr += A[m + i * n] * VL[m + j * n];
      li += A[m + i * n] * VL[m + (j + 1) * n];
    }
    double vr = VR[i + j * n], vi = VR[i + (j + 1) * n];
    res = fmax(res, hypot(sr - (re[j] * vr - im[j] * vi), si - (re[j] * vi + im[j] * vr)));
    double ur = VL[i + j * n], ui = VL[i + (j + 1) * n];
    resl = fmax(resl, hypot(lr - (re[j] * ur + im[j] * ui), li - (re[j] * ui - im[j] * ur)));
  }
  check_le(T, res, 1e-12, "right eigenvector residual |Jq - lambda q|");
  check_le(T, resl, 1e-12, "left eigenvector residual |J^T u - conj(lambda) u|");
  cont_eig_params ep;
  cont_eig_params_default(&ep);
  check_true(T, cont_eig_count_unstable(n, re, im, &ep) == 3,
             "unstable count (tol 1e-8): pair + 2e-7, not 3e-9");
  ep.tol_real = 1e-6;
  check_true(T, cont_eig_count_unstable(n, re, im, &ep) == 2,
             "unstable count (real tol 1e-6): only the pair");
  ep.tol_complex = 1.0;
  check_true(T, cont_eig_count_unstable(n, re, im, &ep) == 0,
             "unstable count (complex tol 1): none");
  double Abad[25];
  memcpy(Abad, A, sizeof A);
  Abad[7] = NAN;
  check_true(T, cont_eig_dense(w, Abad, re, im) == CONT_EINVAL,
             "dgeev refuses a NaN matrix");
  cont_eig_free(w);
}

/* ---- bialternate product ---- */
static int lin_f(const double *x, const double *p, double *f, void *u) {
  const double *A = u;
  int n = (int)p[0];
  for (int i = 0; i < n; i++) {
    f[i] = 0;
    for (int j = 0; j < n; j++) f[i] += A[i + j * n] * x[j];
  }
  return 0;
}

static void bialternate(check_tally *T) {
  double A[36];
  unsigned s = 12345u;
  for (int k = 0; k < 36; k++) {
    s = s * 1103515245u + 12345u;
    A[k] = ((s >> 8) % 20001) / 10000.0 - 1.0;
  }
  for (int n = 2; n <= 6; n++) {
    double An[36];
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) An[i + j * n] = A[i + j * 6];
    cont_problem P = {n, 1, lin_f, NULL, NULL, NULL, 0, NULL, NULL, An, NULL, NULL};
    cont_eval *E = cont_eval_alloc(&P, NULL);
    cont_codim1 *w = cont_codim1_alloc(E, NULL);
    double s1, l1, s2, l2;
    int a = cont_hopf_testfn(w, An, 1, &s1, &l1);
    int b = cont_hopf_testfn(w, An, 2, &s2, &l2);
    check_true(T, a == 0 && b == 0 && s1 == s2,
               "n=%d: det(2A (.) I) sign equal by matrix and eigenvalues", n);
    check_close(T, l1, l2, 0, 1e-10,
                "n=%d: log|det(2A (.) I)| matrix = eigenvalue product", n);
    if (n == 2)
      check_close(T, s1 * exp(l1), An[0] + An[3], 1e-13, 0, "n=2: 2A (.) I = tr A");
    cont_codim1_free(w);
    cont_eval_free(E);
  }
}

int main(void) {
  check_tally T = {0, 0};
  fd_fallbacks(&T);
  newton(&T);
  eig(&T);
  bialternate(&T);
  return check_done(&T);
}
