/* test_normal_form.c -- cont_normal_form.h on its own, against closed forms.
 *
 * Hopf: the planar field u' = -w v + f2(u, v) + f3(u, v),
 * v' = w u + g2(u, v) + g3(u, v) (w = 2.385) has, by the formula of
 * Guckenheimer & Holmes (3.4.11),
 *   Re c1 = [f_uuu + f_uvv + g_uuv + g_vvv] / 16
 *         + [f_uv (f_uu + f_vv) - g_uv (g_uu + g_vv) - f_uu g_uu + f_vv g_vv] / (16 w)
 * for z = u + i v, z' = i w z + c1 z |z|^2 + ...; with Kuznetsov's
 * normalisation <q, q> = 1 the coordinate along q is z / sqrt(2), so
 * l1 = 2 Re c1 / w.  The engine sees the field in the coordinates x = R u,
 * R a rotation (which keeps <q, q> = 1, hence l1), with the eigenvectors
 * R q_u and R p_u given unnormalised (times a complex factor).  B and C
 * exact, and by the engine's differences of the Jacobian.
 * Fold: u' = alpha u^2 + beta u v, v' = -lambda v + gamma u^2 at 0:
 * q_u = (1, 0), p_u = (1, 0), a = alpha; in x = T u, q = T q_u / |T q_u|
 * (oriented), so a = alpha / |T q_u|. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_normal_form.h"
#include "cont/cont_status.h"

#define W 2.385
static const double T[4] = {1.0, 0.4, 0.7, 1.3};     /* column-major */
static const double TI[4] = {1.3 / 1.02, -0.4 / 1.02, -0.7 / 1.02,
                             1.0 / 1.02};            /* T^{-1}, det 1.02 */
/* a rotation by 0.7 rad and its inverse (the Hopf case: <q, q> = 1 is
 * kept by an orthogonal change of coordinates, so l1 is) */
#define RC 0.7648421872844885 /* cos 0.7 */
#define RS 0.6442176872376911 /* sin 0.7 */
static const double R[4] = {RC, RS, -RS, RC}, RI[4] = {RC, -RS, RS, RC};
/* quadratic and cubic coefficients of f (a*, b*) and g (c*, d*) */
static const double a20 = 0.31, a11 = -1.17, a02 = 0.52, b30 = -0.83,
                    b12 = 0.29, c20 = 0.74, c11 = 0.61, c02 = -0.45,
                    d21 = 0.37, d03 = -1.21;

static void mv(const double *M, const double *v, double *out) {
  out[0] = M[0] * v[0] + M[2] * v[1];
  out[1] = M[1] * v[0] + M[3] * v[1];
}

static void field_u(const double *u, double *fu) {
  double x = u[0], y = u[1];
  fu[0] = -W * y + a20 * x * x + a11 * x * y + a02 * y * y + b30 * x * x * x +
          b12 * x * y * y;
  fu[1] = W * x + c20 * x * x + c11 * x * y + c02 * y * y + d21 * x * x * y +
          d03 * y * y * y;
}

/* J_u (column-major) */
static void jac_u(const double *u, double *J) {
  double x = u[0], y = u[1];
  J[0] = 2 * a20 * x + a11 * y + 3 * b30 * x * x + b12 * y * y;
  J[1] = W + 2 * c20 * x + c11 * y + 2 * d21 * x * y;
  J[2] = -W + a11 * x + 2 * a02 * y + 2 * b12 * x * y;
  J[3] = c11 * x + 2 * c02 * y + d21 * x * x + 3 * d03 * y * y;
}

static int hf(const double *x, const double *p, double *f, void *user) {
  (void)p, (void)user;
  double u[2], fu[2];
  mv(RI, x, u);
  field_u(u, fu);
  mv(R, fu, f);
  return 0;
}

/* J_x = R J_u R^{-1} */
static int hjac(const double *x, const double *p, double *J, void *user) {
  (void)p, (void)user;
  double u[2], Ju[4], M[4];
  mv(RI, x, u);
  jac_u(u, Ju);
  for (int j = 0; j < 2; j++) mv(Ju, &RI[2 * j], &M[2 * j]);
  for (int j = 0; j < 2; j++) mv(R, &M[2 * j], &J[2 * j]);
  return 0;
}

/* B_x(q1, q2) = R B_u(R^{-1} q1, R^{-1} q2), B_u of the quadratic terms */
static int hB(const double *x, const double *p, const double *q1,
              const double *q2, double *out, void *user) {
  (void)x, (void)p, (void)user;
  double v[2], w[2], b[2];
  mv(RI, q1, v);
  mv(RI, q2, w);
  b[0] = 2 * a20 * v[0] * w[0] + a11 * (v[0] * w[1] + v[1] * w[0]) +
         2 * a02 * v[1] * w[1];
  b[1] = 2 * c20 * v[0] * w[0] + c11 * (v[0] * w[1] + v[1] * w[0]) +
         2 * c02 * v[1] * w[1];
  mv(R, b, out);
  return 0;
}

static int hC(const double *x, const double *p, const double *q1,
              const double *q2, const double *q3, double *out, void *user) {
  (void)x, (void)p, (void)user;
  double v[2], w[2], z[2], c[2];
  mv(RI, q1, v);
  mv(RI, q2, w);
  mv(RI, q3, z);
  c[0] = 6 * b30 * v[0] * w[0] * z[0] +
         2 * b12 * (v[0] * w[1] * z[1] + v[1] * w[0] * z[1] + v[1] * w[1] * z[0]);
  c[1] = 2 * d21 * (v[0] * w[0] * z[1] + v[0] * w[1] * z[0] + v[1] * w[0] * z[0]) +
         6 * d03 * v[1] * w[1] * z[1];
  mv(R, c, out);
  return 0;
}

static double l1_closed_form(void) {
  double fuu = 2 * a20, fuv = a11, fvv = 2 * a02, fuuu = 6 * b30, fuvv = 2 * b12;
  double guu = 2 * c20, guv = c11, gvv = 2 * c02, guuv = 2 * d21, gvvv = 6 * d03;
  double rc1 = (fuuu + fuvv + guuv + gvvv) / 16.0 +
               (fuv * (fuu + fvv) - guv * (guu + gvv) - fuu * guu + fvv * gvv) /
                   (16.0 * W);
  return 2.0 * rc1 / W; /* <q, q> = 1: z = x + i y is sqrt(2) times the
                          coordinate along q, so c1 = 2 Re c1(G&H) */
}

static void hopf_case(check_tally *t, int exact) {
  cont_problem P = {.n = 2, .np = 1, .f = hf, .jac = hjac};
  if (exact) P.B = hB, P.C = hC;
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_nf *nf = cont_nf_alloc(2);
  const char *tag = exact ? "exact B, C" : "B, C from J";
  double x[2] = {0, 0}, par[1] = {0}, J[4];
  hjac(x, par, J, NULL);
  /* q_u = (1, -i), p_u = (1, -i) (A q = i w q, A^T p = -i w p), then
   * q = R q_u, p = R^{-T} p_u, both times (0.6 + 1.9 i) */
  double qu_r[2] = {1, 0}, qu_i[2] = {0, -1}, qr[2], qi[2], pr[2], pi[2];
  double RIT[4] = {RI[0], RI[2], RI[1], RI[3]};
  mv(R, qu_r, qr);
  mv(R, qu_i, qi);
  mv(RIT, qu_r, pr);
  mv(RIT, qu_i, pi);
  for (int i = 0; i < 2; i++) {
    double a = qr[i], b = qi[i];
    qr[i] = 0.6 * a - 1.9 * b, qi[i] = 1.9 * a + 0.6 * b;
    a = pr[i], b = pi[i];
    pr[i] = 0.6 * a - 1.9 * b, pi[i] = 1.9 * a + 0.6 * b;
  }
  int st = cont_nf_hopf_normalise(2, qr, qi, pr, pi);
  check_true(t, st == CONT_SUCCESS, "%s: Hopf vectors normalised (%s)", tag,
             cont_strerror(st));
  double zr = pr[0] * qr[0] + pr[1] * qr[1] + pi[0] * qi[0] + pi[1] * qi[1];
  double zi = pr[0] * qi[0] + pr[1] * qi[1] - pi[0] * qr[0] - pi[1] * qr[1];
  check_close(t, zr, 1.0, 0, 1e-14, "%s: Re <p, q> = 1", tag);
  check_close(t, zi, 0.0, 0, 1e-14, "%s: Im <p, q> = 0", tag);
  double l1 = NAN;
  st = cont_nf_hopf_l1(nf, E, x, par, J, W, qr, qi, pr, pi, &l1);
  check_true(t, st == CONT_SUCCESS, "%s: l1 computed (%s)", tag, cont_strerror(st));
  check_close(t, l1, l1_closed_form(), exact ? 1e-13 : 1e-8, 0,
              "%s: l1 = 2 Re c1 / w, Guckenheimer-Holmes (3.4.11), w = 2.385", tag);
  double l1w = 0;
  st = cont_nf_hopf_l1(nf, E, x, par, J, -W, qr, qi, pr, pi, &l1w);
  check_true(t, st == CONT_EINVAL && isnan(l1w), "%s: omega <= 0 refused, l1 NAN", tag);
  cont_nf_free(nf);
  cont_eval_free(E);
}

/* fold field (u, v) = (alpha u^2 + beta u v, -lambda v + gamma u^2) */
static int ff(const double *x, const double *p, double *f, void *user) {
  (void)p, (void)user;
  double u[2], fu[2];
  mv(TI, x, u);
  fu[0] = 1.7 * u[0] * u[0] - 0.9 * u[0] * u[1];
  fu[1] = -2.3 * u[1] + 0.8 * u[0] * u[0];
  mv(T, fu, f);
  return 0;
}

static void fold_case(check_tally *t) {
  cont_problem P = {.n = 2, .np = 1, .f = ff};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  double x[2] = {0, 0}, par[1] = {0}, Bqq[2], a = NAN;
  double qu[2] = {1, 0}, q[2], p[2] = {TI[0] * 3.1, TI[2] * 3.1}; /* T^{-T} p_u */
  mv(T, qu, q);
  double s = hypot(q[0], q[1]);
  q[0] = -q[0] / s, q[1] = -q[1] / s; /* unit, wrongly oriented */
  check_close(t, cont_nf_orient(2, q), -1.0, 0, 0, "fold: orientation flips -q");
  check_true(t, q[0] > 0, "fold: largest entry positive after orienting");
  int st = cont_nf_fold_a(E, x, par, q, p, Bqq, &a);
  check_true(t, st == CONT_SUCCESS, "fold: a computed (%s)", cont_strerror(st));
  check_close(t, a, 1.7 / s, 1e-8, 0, "fold: a = alpha / |T q_u| (B from f)");
  double pperp[2] = {-q[1], q[0]};
  st = cont_nf_fold_a(E, x, par, q, pperp, Bqq, &a);
  check_true(t, st == CONT_ESING, "fold: <p, q> = 0 (BT) refused (%s)", cont_strerror(st));
  double qr[2] = {1, 0}, qi[2] = {0, 0}, pr[2] = {0, 1}, pi[2] = {0, 0};
  st = cont_nf_hopf_normalise(2, qr, qi, pr, pi);
  check_true(t, st == CONT_ESING, "Hopf: <p, q> = 0 refused (%s)", cont_strerror(st));
  cont_eval_free(E);
}

int main(void) {
  check_tally t = {0, 0};
  hopf_case(&t, 1);
  hopf_case(&t, 0);
  fold_case(&t);
  return check_done(&t);
}
