/* cont_fold_curve.c -- quantities along a fold curve: the BT and cusp test
 * functions, the fold normal-form coefficient, the cusp coefficient, and
 * the BT normal-form coefficients (also used at BT points of Hopf curves). */
#include "cont_codim2_impl.h"

#include <math.h>
#include <string.h>

#include "cont/cont_normal_form.h"
#include "cont/cont_status.h"
#include "cont_dense.h"

/* Unit copies of v and w (first n entries) into s1, s2. */
static void unit_null_vectors(cont_cd2_sys *S) {
  int n = S->n;
  double nv = cont_norm2(n, S->v), nw = cont_norm2(n, S->w);
  for (int i = 0; i < n; i++) {
    S->s1[i] = S->v[i] / nv;
    S->s2[i] = S->w[i] / nw;
  }
}

/* Fold curve tests (Kuznetsov sec. 10.2.2 / Govaerts sec. 4.3):
 * BT:   <w, v> = 0, the zero eigenvalue becomes double (w, v are the left
 *       and right null vectors of J on the curve);
 * cusp: <w, B(v, v)> = 0, the quadratic fold coefficient vanishes.
 * Both normalised by |w|, |v| so that refreshing the borders (which rescales
 * v, w by positive factors) does not change them; bt with v as it comes
 * (its sign is continuous along the curve, the oriented q's is not).
 * a: the fold coefficient of cont/cont_normal_form.h, NAN at a BT point. */
int cont_cd2_fold_tests(cont_cd2_sys *S, double *bt, double *cusp, double *a) {
  int n = S->n;
  unit_null_vectors(S);
  const double *wh = S->s2;
  double *q = S->s4, *Bqq = S->s3;
  *bt = cont_dot(n, wh, S->s1);
  memcpy(q, S->s1, sizeof(double) * n);
  cont_nf_orient(n, q);
  int st = cont_nf_fold_a(S->E, S->x, S->p, q, wh, Bqq, a);
  if (st == CONT_ESING) { /* <w, v> ~ 0: no fold coefficient, cusp still */
    *a = NAN;
    st = cont_eval_B(S->E, S->x, S->p, q, q, Bqq);
  }
  if (st && st != CONT_EFAILED) return st;
  if (st) *a = NAN;
  *cusp = cont_dot(n, wh, Bqq);
  return CONT_SUCCESS;
}

/* Cusp coefficient c = <p, C(q,q,q) + 3 B(q, h2)>/6 with J h2 = -B(q,q)
 * (solvable at the cusp, where <p, B(q,q)> = 0) -- Kuznetsov sec. 8.2,
 * the cubic coefficient of x' = c x^3.  h2 is taken from the factored
 * bordered matrix [J b; c^T 0]: the component of h2 along q it fixes does
 * not change c at the cusp because <p, B(q,q)> = 0 there. */
int cont_cd2_cusp_coef(cont_cd2_sys *S, double *cc) {
  int n = S->n, m1 = S->m + 1, st;
  unit_null_vectors(S);
  double *q = S->s1, *wh = S->s2, *Bqq = S->s3, *h2 = S->rhs2, *t = S->s4;
  if ((st = cont_eval_B(S->E, S->x, S->p, q, q, Bqq))) return st;
  for (int i = 0; i < n; i++) h2[i] = -Bqq[i];
  h2[n] = 0.0;
  if ((st = cont_dense_lu_solve(m1, S->LU, S->ipiv, 0, 1, h2))) return st;
  double wq = cont_dot(n, wh, q);
  if (!(fabs(wq) > 1e-12)) {
    *cc = NAN;
    return CONT_SUCCESS;
  }
  if ((st = cont_eval_C(S->E, S->x, S->p, q, q, q, t))) return st;
  double sum = cont_dot(n, wh, t);
  if ((st = cont_eval_B(S->E, S->x, S->p, q, h2, t))) return st;
  sum += 3.0 * cont_dot(n, wh, t);
  *cc = sum / (6.0 * wq);
  return CONT_SUCCESS;
}

/* Solve [A r; s^T 0][z; sigma] = [rhs; 0] for z (n), A n x n column-major,
 * using S->big ((n+1)^2 <= 4 n^2) and S->ipiv2. */
static int bordered_solve(cont_cd2_sys *S, const double *A, int trans,
                          const double *r, const double *s, const double *rhs,
                          double *z) {
  int n = S->n, n1 = n + 1, st;
  double *M = S->big, *sol = S->rhs2;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      M[i + (size_t)j * n1] = trans ? A[j + (size_t)i * n] : A[i + (size_t)j * n];
  for (int i = 0; i < n; i++) {
    M[i + (size_t)n * n1] = r[i];
    M[n + (size_t)i * n1] = s[i];
  }
  M[n + (size_t)n * n1] = 0.0;
  /* ipiv2 has 2n >= n+1 entries */
  if ((st = cont_dense_lu(n1, M, S->ipiv2))) return st;
  memcpy(sol, rhs, sizeof(double) * n);
  sol[n] = 0.0;
  if ((st = cont_dense_lu_solve(n1, M, S->ipiv2, 0, 1, sol))) return st;
  memcpy(z, sol, sizeof(double) * n);
  return CONT_SUCCESS;
}

/* BT normal form w0' = w1, w1' = a w0^2 + b w0 w1 (Kuznetsov sec. 8.4):
 * J q0 = 0, J q1 = q0, J^T p1 = 0, J^T p0 = p1 with <p0,q0> = <p1,q1> = 1,
 * <p0,q1> = <p1,q0> = 0;  a = <p1, B(q0,q0)>/2,
 * b = <p0, B(q0,q0)> + <p1, B(q0,q1)>.  |q0| = 1, q0 oriented with its
 * largest component positive. */
int cont_cd2_bt_coefs(cont_cd2_sys *S, double *a, double *b, double *q0out) {
  int n = S->n, st;
  double *q0 = S->s1, *p1 = S->s2, *q1 = S->s3, *p0 = S->s4, *t = S->s5;
  if ((st = cont_cd2_null_vectors(S, S->J, q0, p1))) return st;
  cont_nf_orient(n, q0);
  /* J q1 = q0 (consistent at BT since <p1, q0> = 0) */
  if ((st = bordered_solve(S, S->J, 0, p1, q0, q0, q1))) return st;
  /* J^T p0 = p1 */
  if ((st = bordered_solve(S, S->J, 1, q0, p1, p1, p0))) return st;
  double mu = cont_dot(n, p1, q1); /* = <p0, q0> */
  if (!(fabs(mu) > 1e-14)) return CONT_ESING;
  for (int i = 0; i < n; i++) {
    p0[i] /= mu;
    p1[i] /= mu;
  }
  double c01 = cont_dot(n, p0, q1);
  for (int i = 0; i < n; i++) q1[i] -= c01 * q0[i];
  if ((st = cont_eval_B(S->E, S->x, S->p, q0, q0, t))) return st;
  *a = 0.5 * cont_dot(n, p1, t);
  double bb = cont_dot(n, p0, t);
  if ((st = cont_eval_B(S->E, S->x, S->p, q0, q1, t))) return st;
  *b = bb + cont_dot(n, p1, t);
  if (q0out) memcpy(q0out, q0, sizeof(double) * n);
  return CONT_SUCCESS;
}
