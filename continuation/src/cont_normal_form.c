/* cont_normal_form.c -- fold coefficient and first Lyapunov coefficient
 * (formulas and references in cont/cont_normal_form.h). */
#include "cont/cont_normal_form.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"

struct cont_nf {
  int n;
  double *LU;   /* n x n: LU of J */
  double *R2;   /* 2n x 2n: LU of the real form of 2 i w - J */
  int *ipiv;    /* 2n */
  double *h11;  /* n: -J^{-1} B(q, qbar) */
  double *h20;  /* 2n: (2 i w - J)^{-1} B(q, q), real part then imaginary */
  double *sr, *si; /* n each: the vector inside <p, .> of l1 */
  double *t;    /* n: one evaluation of B or C */
};

cont_nf *cont_nf_alloc(int n) {
  if (n < 1) return NULL;
  cont_nf *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  size_t nn = (size_t)n;
  w->n = n;
  w->LU = malloc((nn * nn + 4 * nn * nn + 6 * nn) * sizeof(double));
  w->ipiv = malloc(2 * nn * sizeof(int));
  if (!w->LU || !w->ipiv) {
    cont_nf_free(w);
    return NULL;
  }
  w->R2 = w->LU + nn * nn;
  w->h11 = w->R2 + 4 * nn * nn;
  w->h20 = w->h11 + nn;
  w->sr = w->h20 + 2 * nn;
  w->si = w->sr + nn;
  w->t = w->si + nn;
  return w;
}

void cont_nf_free(cont_nf *w) {
  if (!w) return;
  free(w->LU);
  free(w->ipiv);
  free(w);
}

double cont_nf_orient(int n, double *q) {
  int imax = 0;
  for (int i = 1; i < n; i++)
    if (fabs(q[i]) > fabs(q[imax])) imax = i;
  if (!(q[imax] < 0)) return 1.0;
  for (int i = 0; i < n; i++) q[i] = -q[i];
  return -1.0;
}

int cont_nf_hopf_normalise(int n, double *qr, double *qi, double *pr,
                           double *pi) {
  double nq = sqrt(cont_dot(n, qr, qr) + cont_dot(n, qi, qi));
  if (!(nq > 0) || !isfinite(nq)) return CONT_ESING;
  for (int i = 0; i < n; i++) {
    qr[i] /= nq;
    qi[i] /= nq;
  }
  /* z = <p, q> = conj(p)^T q; p <- p / conj(z) = p z / |z|^2 */
  double zr = cont_dot(n, pr, qr) + cont_dot(n, pi, qi);
  double zi = cont_dot(n, pr, qi) - cont_dot(n, pi, qr);
  double z2 = zr * zr + zi * zi;
  double np2 = cont_dot(n, pr, pr) + cont_dot(n, pi, pi);
  if (!(z2 > 1e-28 * np2) || !isfinite(z2)) return CONT_ESING;
  for (int i = 0; i < n; i++) {
    double a = pr[i], b = pi[i];
    pr[i] = (zr * a - zi * b) / z2;
    pi[i] = (zr * b + zi * a) / z2;
  }
  return CONT_SUCCESS;
}

int cont_nf_fold_a(cont_eval *E, const double *x, const double *par,
                   const double *q, const double *p, double *Bqq, double *a) {
  int n = cont_eval_problem(E)->n, st;
  double pq = cont_dot(n, p, q);
  if (!(fabs(pq) > 1e-12 * cont_norm2(n, p))) return CONT_ESING;
  if ((st = cont_eval_B(E, x, par, q, q, Bqq))) return st;
  *a = 0.5 * cont_dot(n, p, Bqq) / pq; /* a = <p, B(q,q)>/2, <p, q> = 1 */
  return isfinite(*a) ? CONT_SUCCESS : CONT_EFAILED;
}

/* out += c * B(u, v). */
static int add_B(cont_nf *w, cont_eval *E, const double *x, const double *par,
                 const double *u, const double *v, double c, double *out) {
  int st = cont_eval_B(E, x, par, u, v, w->t);
  if (st) return st;
  for (int i = 0; i < w->n; i++) out[i] += c * w->t[i];
  return CONT_SUCCESS;
}

/* out += C(u, v, z). */
static int add_C(cont_nf *w, cont_eval *E, const double *x, const double *par,
                 const double *u, const double *v, const double *z,
                 double *out) {
  int st = cont_eval_C(E, x, par, u, v, z, w->t);
  if (st) return st;
  for (int i = 0; i < w->n; i++) out[i] += w->t[i];
  return CONT_SUCCESS;
}

/* h11 = -J^{-1} B(q, qbar), B(q, qbar) = B(a,a) + B(b,b) (q = a + i b). */
static int solve_h11(cont_nf *w, cont_eval *E, const double *x,
                     const double *par, const double *J, const double *qr,
                     const double *qi) {
  int n = w->n, st;
  memset(w->h11, 0, sizeof(double) * n);
  if ((st = add_B(w, E, x, par, qr, qr, -1.0, w->h11)) ||
      (st = add_B(w, E, x, par, qi, qi, -1.0, w->h11)))
    return st;
  memcpy(w->LU, J, sizeof(double) * n * n);
  if ((st = cont_dense_lu(n, w->LU, w->ipiv))) return st;
  return cont_dense_lu_solve(n, w->LU, w->ipiv, 0, 1, w->h11);
}

/* h20 = (2 i w - J)^{-1} B(q, q), B(q, q) = B(a,a) - B(b,b) + 2 i B(a,b),
 * solved as the real 2n system [-J, -2w I; 2w I, -J] [hr; hi] = [br; bi]. */
static int solve_h20(cont_nf *w, cont_eval *E, const double *x,
                     const double *par, const double *J, double omega,
                     const double *qr, const double *qi) {
  int n = w->n, n2 = 2 * n, st;
  double *hr = w->h20, *hi = w->h20 + n;
  memset(w->h20, 0, sizeof(double) * n2);
  if ((st = add_B(w, E, x, par, qr, qr, 1.0, hr)) ||
      (st = add_B(w, E, x, par, qi, qi, -1.0, hr)) ||
      (st = add_B(w, E, x, par, qr, qi, 2.0, hi)))
    return st;
  memset(w->R2, 0, sizeof(double) * (size_t)n2 * n2);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      double a = -J[i + (size_t)j * n];
      w->R2[i + (size_t)j * n2] = a;
      w->R2[(i + n) + (size_t)(j + n) * n2] = a;
    }
  for (int i = 0; i < n; i++) {
    w->R2[i + (size_t)(i + n) * n2] = -2.0 * omega;
    w->R2[(i + n) + (size_t)i * n2] = 2.0 * omega;
  }
  if ((st = cont_dense_lu(n2, w->R2, w->ipiv))) return st;
  return cont_dense_lu_solve(n2, w->R2, w->ipiv, 0, 1, w->h20);
}

int cont_nf_hopf_l1(cont_nf *w, cont_eval *E, const double *x,
                    const double *par, const double *J, double omega,
                    const double *qr, const double *qi, const double *pr,
                    const double *pi, double *l1) {
  *l1 = NAN;
  if (!w || !E || cont_eval_problem(E)->n != w->n || !(omega > 0))
    return CONT_EINVAL;
  int n = w->n, st;
  double *sr = w->sr, *si = w->si, *hr = w->h20, *hi = w->h20 + n;
  memset(sr, 0, sizeof(double) * n);
  memset(si, 0, sizeof(double) * n);
  /* C(q,q,qbar) = C(a,a,a) + C(a,b,b) + i (C(a,a,b) + C(b,b,b)) */
  if ((st = add_C(w, E, x, par, qr, qr, qr, sr)) ||
      (st = add_C(w, E, x, par, qr, qi, qi, sr)) ||
      (st = add_C(w, E, x, par, qr, qr, qi, si)) ||
      (st = add_C(w, E, x, par, qi, qi, qi, si)))
    return st;
  /* - 2 B(q, A^{-1} B(q, qbar)) = 2 B(q, h11), h11 real:
   * 2 (B(a, h11) + i B(b, h11)) */
  if ((st = solve_h11(w, E, x, par, J, qr, qi)) ||
      (st = add_B(w, E, x, par, qr, w->h11, 2.0, sr)) ||
      (st = add_B(w, E, x, par, qi, w->h11, 2.0, si)))
    return st;
  /* + B(qbar, h20) = B(a,hr) + B(b,hi) + i (B(a,hi) - B(b,hr)) */
  if ((st = solve_h20(w, E, x, par, J, omega, qr, qi)) ||
      (st = add_B(w, E, x, par, qr, hr, 1.0, sr)) ||
      (st = add_B(w, E, x, par, qi, hi, 1.0, sr)) ||
      (st = add_B(w, E, x, par, qr, hi, 1.0, si)) ||
      (st = add_B(w, E, x, par, qi, hr, -1.0, si)))
    return st;
  /* l1 = Re <p, sum> / (2 w), Re <p, s> = pr . sr + pi . si */
  double l = (cont_dot(n, pr, sr) + cont_dot(n, pi, si)) / (2.0 * omega);
  if (!isfinite(l)) return CONT_EFAILED;
  *l1 = l;
  return CONT_SUCCESS;
}
