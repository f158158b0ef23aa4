/* cont_hopf_curve.c -- quantities along a Hopf curve (bialternate defining
 * system): kappa from the invariant plane, omega, the eigenvectors q, p and
 * the first Lyapunov coefficient l1. */
#include "cont_codim2_impl.h"

#include <math.h>
#include <string.h>

#include "cont/cont_normal_form.h"
#include "cont/cont_status.h"
#include "cont_dense.h"

/* Orthonormal basis Q (n x 2) of the range of the antisymmetric rank-2
 * matrix U = q1 q2^T - q2 q1^T (the null vector of 2 J (.) I read as a
 * matrix): q1 = the largest column, q2 = U q1 orthogonalised (U q1 lies in
 * the range and is orthogonal to q1 for exact rank 2). */
static int plane_basis(int n, const double *U, double *Q) {
  int jmax = 0;
  double best = -1.0;
  for (int j = 0; j < n; j++) {
    double nr = cont_norm2(n, &U[(size_t)j * n]);
    if (nr > best) {
      best = nr;
      jmax = j;
    }
  }
  if (!(best > 0) || !isfinite(best)) return CONT_ESING;
  double *q1 = Q, *q2 = Q + n;
  for (int i = 0; i < n; i++) q1[i] = U[i + (size_t)jmax * n] / best;
  for (int i = 0; i < n; i++) {
    double s = 0.0;
    for (int j = 0; j < n; j++) s += U[i + (size_t)j * n] * q1[j];
    q2[i] = s;
  }
  double d = cont_dot(n, q1, q2);
  for (int i = 0; i < n; i++) q2[i] -= d * q1[i];
  double nr = cont_norm2(n, q2);
  if (!(nr > 0) || !isfinite(nr)) return CONT_ESING;
  for (int i = 0; i < n; i++) q2[i] /= nr;
  return CONT_SUCCESS;
}

/* R = Q^T A Q (2 x 2, column-major) for A n x n. */
static void restrict2(int n, const double *A, const double *Q, double *R,
                      double *tmp) {
  for (int b = 0; b < 2; b++) {
    for (int i = 0; i < n; i++) {
      double s = 0.0;
      for (int j = 0; j < n; j++) s += A[i + (size_t)j * n] * Q[j + (size_t)b * n];
      tmp[i] = s;
    }
    for (int a = 0; a < 2; a++) R[a + 2 * b] = cont_dot(n, &Q[(size_t)a * n], tmp);
  }
}

/* On the curve J Q = Q R with tr R = 0 (the pair sums to zero), so
 * det R = lambda_i lambda_j = omega^2 (Hopf) or -k^2 (neutral saddle). */
int cont_cd2_hopf_kappa(cont_cd2_sys *S, double *kappa, double *Q, double *R) {
  int st = plane_basis(S->n, S->Vm, Q);
  if (st) return st;
  restrict2(S->n, S->J, Q, R, S->s6);
  *kappa = R[0] * R[3] - R[2] * R[1];
  return CONT_SUCCESS;
}

/* Eigenvector r of the 2 x 2 matrix R (trace ~ 0) for the eigenvalue i mu:
 * (R - i mu) r = 0 from its first row, or its second if that is
 * degenerate.  rr, ri: real and imaginary parts. */
static void eig2(const double *R, double mu, double *rr, double *ri) {
  double r00 = R[0], r10 = R[1], r01 = R[2], r11 = R[3];
  if (fabs(r01) >= fabs(r10)) {
    rr[0] = r01; ri[0] = 0.0;
    rr[1] = -r00; ri[1] = mu;
  } else {
    rr[0] = -r11; ri[0] = mu;
    rr[1] = r10; ri[1] = 0.0;
  }
}

/* First Lyapunov coefficient (cont/cont_normal_form.h) on the curve:
 * q from the right invariant plane (null vector of L), p from the left one
 * (null vector of L^T, read as an antisymmetric matrix), each the
 * eigenvector of the 2 x 2 restriction for +i w and -i w. */
int cont_cd2_hopf_l1(cont_cd2_sys *S, double kappa, const double *Q, const double *R,
                double *omega, double *l1) {
  int n = S->n, st;
  if (!(kappa > 0)) return CONT_EINVAL;
  double w = sqrt(kappa);
  *omega = w;
  double rr[2], ri[2], Rl[4];
  double *qr = S->s1, *qi = S->s2, *pr = S->s3, *pi = S->s4;
  double *P = S->Jz; /* n x 2 left plane basis (Jz is free here) */
  eig2(R, w, rr, ri);
  for (int i = 0; i < n; i++) {
    qr[i] = Q[i] * rr[0] + Q[i + n] * rr[1];
    qi[i] = Q[i] * ri[0] + Q[i + n] * ri[1];
  }
  /* left plane: J^T P = P Rl; eigenvector of Rl for -i w */
  if ((st = plane_basis(n, S->Wm, P))) return st;
  double *Jt = S->Jz + (size_t)n * n;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) Jt[i + (size_t)j * n] = S->J[j + (size_t)i * n];
  restrict2(n, Jt, P, Rl, S->s6);
  eig2(Rl, -w, rr, ri);
  for (int i = 0; i < n; i++) {
    pr[i] = P[i] * rr[0] + P[i + n] * rr[1];
    pi[i] = P[i] * ri[0] + P[i + n] * ri[1];
  }
  if ((st = cont_nf_hopf_normalise(n, qr, qi, pr, pi))) return st;
  return cont_nf_hopf_l1(S->nf, S->E, S->x, S->p, S->J, w, qr, qi, pr, pi, l1);
}
