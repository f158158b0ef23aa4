/* cont_hopf_curve.c -- quantities along a Hopf curve (bialternate defining
 * system): kappa from the invariant plane, omega, the eigenvectors q, p and
 * the first Lyapunov coefficient l1. */
#include "cont_codim2_impl.h"

#include <math.h>
#include <string.h>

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

/* Real 2n x 2n LU of the complex matrix (i s I - A) for solving
 * (i s - A) z = r:  [-A, -s I; s I, -A] [zr; zi] = [rr; ri]. */
static int complex_shift_lu(cont_cd2_sys *S, double s) {
  int n = S->n, n2 = 2 * n;
  double *M = S->big;
  memset(M, 0, sizeof(double) * (size_t)n2 * n2);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      double a = -S->J[i + (size_t)j * n];
      M[i + (size_t)j * n2] = a;
      M[(i + n) + (size_t)(j + n) * n2] = a;
    }
  for (int i = 0; i < n; i++) {
    M[i + (size_t)(i + n) * n2] = -s;
    M[(i + n) + (size_t)i * n2] = s;
  }
  return cont_dense_lu(n2, M, S->ipiv2);
}

/* Re <p, X> with <p, X> = conj(p)^T X. */
static double re_inner(int n, const double *pr, const double *pi,
                       const double *xr, const double *xi) {
  return cont_dot(n, pr, xr) + cont_dot(n, pi, xi);
}

/* First Lyapunov coefficient (Kuznetsov, Elements, 3rd ed., eq. (3.20) and
 * sec. 10.2; Kuznetsov 1999 "Numerical normalization techniques"):
 *   J q = i w q, J^T p = -i w p, <q,q> = 1, <p,q> = 1,
 *   h11 = -J^{-1} B(q, conj q),  h20 = (2 i w - J)^{-1} B(q, q),
 *   c1 = <p, C(q,q,conj q) + B(conj q, h20) + 2 B(q, h11)> / 2,
 *   l1 = Re c1 / w.
 * q from the right invariant plane (null vector of L), p from the left one
 * (null vector of L^T, read as an antisymmetric matrix). */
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
  double nq = sqrt(cont_dot(n, qr, qr) + cont_dot(n, qi, qi));
  for (int i = 0; i < n; i++) {
    qr[i] /= nq;
    qi[i] /= nq;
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
  /* scale p by 1/conj(z), z = <p, q>, so that <p, q> = 1 */
  double zr = cont_dot(n, pr, qr) + cont_dot(n, pi, qi);
  double zi = cont_dot(n, pr, qi) - cont_dot(n, pi, qr);
  double z2 = zr * zr + zi * zi;
  if (!(z2 > 1e-28)) return CONT_ESING;
  /* 1/conj(z) = z / |z|^2 */
  double ar = zr / z2, ai = zi / z2;
  for (int i = 0; i < n; i++) {
    double a = pr[i], b = pi[i];
    pr[i] = ar * a - ai * b;
    pi[i] = ar * b + ai * a;
  }
  /* h11 = -J^{-1} B(q, conj q) (real) */
  double *t_r = S->s5, *t_i = S->s6, *h11 = S->rhs2;
  double *cqi = S->Jz; /* -qi (P no longer needed) */
  for (int i = 0; i < n; i++) cqi[i] = -qi[i];
  if ((st = cont_eval_B_complex(S->E, S->x, S->p, qr, qi, qr, cqi, t_r, t_i)))
    return st;
  memcpy(S->big, S->J, sizeof(double) * (size_t)n * n);
  if ((st = cont_dense_lu(n, S->big, S->ipiv2))) return st;
  for (int i = 0; i < n; i++) h11[i] = -t_r[i];
  if ((st = cont_dense_lu_solve(n, S->big, S->ipiv2, 0, 1, h11))) return st;
  /* sum = C(q,q,conj q) + 2 B(q, h11) */
  double *sr = S->Jz + n, *si = S->Jz + 2 * n; /* Jz has 2n^2 >= 3n (n >= 2) */
  double *zero = S->Jz + 3 * n;                /* 2n^2 >= 4n for n >= 2 */
  memset(zero, 0, sizeof(double) * n);
  if ((st = cont_eval_C_complex(S->E, S->x, S->p, qr, qi, qr, qi, qr, cqi, sr,
                                si)))
    return st;
  if ((st = cont_eval_B_complex(S->E, S->x, S->p, qr, qi, h11, zero, t_r, t_i)))
    return st;
  for (int i = 0; i < n; i++) {
    sr[i] += 2.0 * t_r[i];
    si[i] += 2.0 * t_i[i];
  }
  /* h20 = (2 i w - J)^{-1} B(q, q) */
  if ((st = cont_eval_B_complex(S->E, S->x, S->p, qr, qi, qr, qi, t_r, t_i)))
    return st;
  if ((st = complex_shift_lu(S, 2.0 * w))) return st;
  double *h20 = S->rhs2; /* 2n: (real; imag); h11 no longer needed */
  memcpy(h20, t_r, sizeof(double) * n);
  memcpy(h20 + n, t_i, sizeof(double) * n);
  if ((st = cont_dense_lu_solve(2 * n, S->big, S->ipiv2, 0, 1, h20))) return st;
  if ((st = cont_eval_B_complex(S->E, S->x, S->p, qr, cqi, h20, h20 + n, t_r,
                                t_i)))
    return st;
  for (int i = 0; i < n; i++) {
    sr[i] += t_r[i];
    si[i] += t_i[i];
  }
  double rec1 = 0.5 * re_inner(n, pr, pi, sr, si);
  *l1 = rec1 / w;
  return isfinite(*l1) ? CONT_SUCCESS : CONT_ESING;
}
