/* test_bratu.c -- Bratu u'' + lambda e^u = 0, u(0) = u(1) = 0, second-order
 * finite differences on N interior points (docs/benchmarks.md).  The fold of the
 * equilibrium branch in lambda, through the sparse path (UMFPACK bordered
 * LU in the tracer and the fold polish, ARPACK for stability):
 *  - N = 1001 and 2001: lambda_c -> 3.51383071912516 with observed order 2
 *    (h = 1/(N+1)), u(1/2) -> 1.186842168;
 *  - N = 200: the sparse and dense paths give the same fold, and ARPACK's
 *    eigenvalues nearest 0 agree with LAPACK's. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_eig.h"
#include "eq_helpers.h"

#define LAMBDA_C 3.51383071912516
#define UMID_C 1.186842168

typedef struct {
  int N;
} bratu;

static int br_f(const double *u, const double *p, double *f, void *v) {
  int N = ((const bratu *)v)->N;
  double h = 1.0 / (N + 1), ih2 = 1.0 / (h * h);
  for (int i = 0; i < N; i++) {
    double ul = i > 0 ? u[i - 1] : 0.0, ur = i < N - 1 ? u[i + 1] : 0.0;
    f[i] = (ul - 2 * u[i] + ur) * ih2 + p[0] * exp(u[i]);
  }
  return 0;
}
static int br_fp(const double *u, const double *p, int k, double *fp, void *v) {
  (void)k; (void)p;
  int N = ((const bratu *)v)->N;
  for (int i = 0; i < N; i++) fp[i] = exp(u[i]);
  return 0;
}
static int br_jac_dense(const double *u, const double *p, double *J, void *v) {
  int N = ((const bratu *)v)->N;
  double h = 1.0 / (N + 1), ih2 = 1.0 / (h * h);
  memset(J, 0, sizeof(double) * (size_t)N * N);
  for (int i = 0; i < N; i++) {
    J[i + (size_t)i * N] = -2 * ih2 + p[0] * exp(u[i]);
    if (i > 0) J[i + (size_t)(i - 1) * N] = ih2;
    if (i < N - 1) J[i + (size_t)(i + 1) * N] = ih2;
  }
  return 0;
}
/* B(q, r)_i = lambda e^{u_i} q_i r_i (the only nonlinear term) */
static int br_B(const double *u, const double *p, const double *q,
                const double *r, double *out, void *v) {
  int N = ((const bratu *)v)->N;
  for (int i = 0; i < N; i++) out[i] = p[0] * exp(u[i]) * q[i] * r[i];
  return 0;
}

/* CSC of the tridiagonal Jacobian: column j holds rows j-1, j, j+1. */
static int br_jac_sparse(const double *u, const double *p, cont_csc *J, void *v) {
  int N = ((const bratu *)v)->N, k = 0;
  double h = 1.0 / (N + 1), ih2 = 1.0 / (h * h);
  for (int j = 0; j < N; j++) {
    J->colptr[j] = k;
    if (j > 0) { J->rowind[k] = j - 1; J->val[k++] = ih2; }
    J->rowind[k] = j; J->val[k++] = -2 * ih2 + p[0] * exp(u[j]);
    if (j < N - 1) { J->rowind[k] = j + 1; J->val[k++] = ih2; }
  }
  J->colptr[N] = k;
  return 0;
}

/* Trace from lambda = 0.5 (u ~ 0) until 3 points past the fold; fold values
 * out.  Returns 0 on success. */
/* sparse = 0 dense, 1 sparse, 2 dense with the exact B callback */
static int fold_of(check_tally *T, int N, int sparse, double *lam,
                   double *umid, int *status, double *acoef) {
  bratu B = {N};
  cont_problem P = {N, 1, br_f, sparse != 1 ? br_jac_dense : NULL, br_fp,
                    sparse == 1 ? br_jac_sparse : NULL, sparse == 1 ? 3 * N - 2 : 0,
                    sparse == 2 ? br_B : NULL, NULL, &B, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  /* |u|_2 grows like sqrt(N): allow long steps in the Euclidean arclength */
  par.curve.h0 = 0.5;
  par.curve.hmax = 0.05 * sqrt((double)N);
  par.detect_hopf = 0;
  /* residual tolerances in the units of f: its terms are ~ |u|/h^2, so the
   * rounding floor is ~1e-16/h^2; the step tests (1e-10) keep the accuracy */
  double ih2 = (N + 1.0) * (N + 1.0);
  par.curve.tol_res = 1e-13 * ih2;
  par.newton.tol_res = 1e-13 * ih2;
  par.codim1.polish_tol_res = 1e-13 * ih2;
  par.stability = sparse == 1;  /* ARPACK at every point on the sparse path */
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  double *u0 = calloc(N, sizeof(double)), p0[1] = {0.5};
  int st = cont_eq_set(b, u0, p0, 1.0), after = -1;
  while (st == CONT_SUCCESS && cont_eq_test(b) == CONT_CONTINUE) {
    st = cont_eq_iterate(b);
    if (after < 0 && count_special(b, CONT_SP_FOLD) > 0) after = 0;
    if (after >= 0 && ++after > 3) break;
  }
  int s = find_special(b, CONT_SP_FOLD, LAMBDA_C), rc = 1;
  cont_eq_special sp;
  if (st == CONT_SUCCESS && s >= 0 && !cont_eq_get_special(b, s, &sp)) {
    *lam = sp.p[0];
    /* u(1/2): N odd, x_i = (i+1) h, i = (N-1)/2 */
    *umid = sp.x[(N - 1) / 2];
    *status = sp.status;
    if (acoef) *acoef = sp.a;
    rc = 0;
    if (sparse == 1) {
      /* ARPACK stability count: 0 unstable before the fold, 1 after */
      int ok = 1, nafter = 0;
      for (int r = 0; r < cont_eq_nrows(b); r++) {
        cont_eq_row row;
        cont_eq_get_row(b, r, &row);
        if (r == sp.row) continue;
        if (row.nunstable != (r < sp.row ? 0 : 1)) ok = 0;
        nafter += r > sp.row;
      }
      check_true(T, ok && nafter > 0, "Bratu N=%d sparse: 0 unstable eigenvalues "
                 "before the fold, 1 after (ARPACK)", N);
    }
  } else {
    fprintf(stderr, "N=%d sparse=%d: status %s, stop %d, %d rows, %s\n", N,
            sparse, cont_strerror(st), cont_eq_stop_reason(b), cont_eq_nrows(b),
            cont_eq_failure(b)->what);
  }
  free(u0);
  cont_eq_free(b);
  cont_eval_free(E);
  return rc;
}

static void convergence(check_tally *T) {
  const int Ns[2] = {1001, 2001};
  double lam[2] = {NAN, NAN}, um[2] = {NAN, NAN};
  for (int i = 0; i < 2; i++) {
    int status = -1;
    int rc = fold_of(T, Ns[i], 1, &lam[i], &um[i], &status, NULL);
    check_true(T, rc == 0 && status == CONT_SUCCESS,
               "Bratu N=%d sparse: fold located and polished", Ns[i]);
    check_close(T, lam[i], LAMBDA_C, 1e-6, 0, "Bratu N=%d: lambda_c", Ns[i]);
    check_close(T, um[i], UMID_C, 1e-6, 0, "Bratu N=%d: u(1/2) at the fold",
                Ns[i]);
  }
  double h0 = 1.0 / (Ns[0] + 1), h1 = 1.0 / (Ns[1] + 1);
  double order = log(fabs(lam[0] - LAMBDA_C) / fabs(lam[1] - LAMBDA_C)) /
                 log(h0 / h1);
  check_close(T, order, 2.0, 0, 0.05, "Bratu: observed order of lambda_c");
  double order_u = log(fabs(um[0] - UMID_C) / fabs(um[1] - UMID_C)) /
                   log(h0 / h1);
  /* UMID_C has 10 digits: its own error (5e-10) is ~2% of the N = 2001 error */
  check_close(T, order_u, 2.0, 0, 0.1, "Bratu: observed order of u(1/2)");
}

static void dense_vs_sparse(check_tally *T) {
  const int N = 199; /* odd, N ~ 200 */
  double ld = NAN, ud = NAN, ls = NAN, us = NAN;
  int sd = -1, ss = -1;
  double ad = NAN, as = NAN;
  int rd = fold_of(T, N, 0, &ld, &ud, &sd, &ad);
  int rs = fold_of(T, N, 1, &ls, &us, &ss, &as);
  check_true(T, rd == 0 && sd == CONT_SUCCESS, "Bratu N=%d dense: fold", N);
  check_true(T, rs == 0 && ss == CONT_SUCCESS, "Bratu N=%d sparse: fold", N);
  check_close(T, ls, ld, 1e-10, 0, "Bratu N=%d: lambda_c sparse = dense", N);
  check_close(T, us, ud, 1e-9, 0, "Bratu N=%d: u(1/2) sparse = dense", N);
  check_true(T, isfinite(ad) && ad != 0, "Bratu N=%d: fold coefficient a = %.6g",
             N, ad);
  check_close(T, as, ad, 1e-8, 0, "Bratu N=%d: fold coefficient sparse = dense",
              N);
  double le = NAN, ue = NAN, ae = NAN;
  int se = -1;
  fold_of(T, N, 2, &le, &ue, &se, &ae);
  check_close(T, ad, ae, 1e-7, 0, "Bratu N=%d: fold coefficient (B from "
              "differences of J) = with the exact B", N);
  /* eigenvalues nearest 0 at a point of the branch: ARPACK vs LAPACK */
  bratu B = {N};
  cont_problem Ps = {N, 1, br_f, NULL, br_fp, br_jac_sparse, 3 * N - 2, NULL,
                     NULL, &B, NULL, NULL};
  cont_problem Pd = {N, 1, br_f, br_jac_dense, br_fp, NULL, 0, NULL, NULL, &B, NULL, NULL};
  cont_eval *Es = cont_eval_alloc(&Ps, NULL), *Ed = cont_eval_alloc(&Pd, NULL);
  cont_eig_params ep;
  cont_eig_params_default(&ep);
  ep.nev = 6;
  cont_eig_solver *Ss = cont_eig_solver_alloc(Es, &ep),
                  *Sd = cont_eig_solver_alloc(Ed, &ep);
  double *u = malloc(sizeof(double) * N), p[1] = {2.3851};
  for (int i = 0; i < N; i++) {
    double x = (i + 1.0) / (N + 1);
    u[i] = 1.7 * x * (1 - x);
  }
  double rs6[6], is6[6], *rd_ = malloc(sizeof(double) * N),
         *id_ = malloc(sizeof(double) * N);
  int a = cont_eig_point(Ss, u, p, rs6, is6, NULL);
  int c = cont_eig_point(Sd, u, p, rd_, id_, NULL);
  check_true(T, a == 0 && c == 0, "Bratu N=%d: sparse and dense eigenvalues", N);
  /* the dense spectrum is real (symmetric J); match each ARPACK value to
   * its nearest dense eigenvalue */
  double maxrel = 0;
  for (int k = 0; k < 6; k++) {
    double best = INFINITY;
    for (int j = 0; j < N; j++) best = fmin(best, fabs(rd_[j] - rs6[k]));
    maxrel = fmax(maxrel, (best + fabs(is6[k])) / fmax(1.0, fabs(rs6[k])));
  }
  check_le(T, maxrel, 1e-9, "Bratu N=%d: ARPACK values = LAPACK values", N);
  /* and they are the 6 nearest 0 */
  int closer = 0;
  double far = 0;
  for (int k = 0; k < 6; k++) far = fmax(far, fabs(rs6[k]));
  for (int j = 0; j < N; j++) closer += fabs(rd_[j]) < far - 1e-9 * far;
  check_true(T, closer <= 6, "Bratu N=%d: ARPACK found the 6 nearest 0 "
             "(%d dense values nearer than the farthest)", N, closer);
  free(u);
  free(rd_);
  free(id_);
  cont_eig_solver_free(Ss);
  cont_eig_solver_free(Sd);
  cont_eval_free(Es);
  cont_eval_free(Ed);
}

int main(void) {
  check_tally T = {0, 0};
  convergence(&T);
  dense_vs_sparse(&T);
  return check_done(&T);
}
