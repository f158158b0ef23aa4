/* cont_eig.c -- dense (LAPACK dgeev) and dispatching eigen-solvers. */
#include "cont/cont_eig.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"

struct cont_eig {
  int n, vectors, lwork;
  double *A, *vr, *vl, *work;
};

void cont_eig_params_default(cont_eig_params *par) {
  par->tol_real = 1e-8;
  par->tol_complex = 1e-8;
  par->tol_imag = 1e-10;
  par->nev = 6;
  par->sigma = 0.0;
  par->sigma_retry = 1e-3;
  par->sparse_band_max = 32;
}

void cont_eig_free(cont_eig *w) {
  if (!w) return;
  free(w->A);
  free(w->vr);
  free(w->vl);
  free(w->work);
  free(w);
}

cont_eig *cont_eig_alloc(int n, int vectors) {
  if (n < 1 || vectors < 0 || vectors > 3) return NULL;
  cont_eig *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  size_t nn = (size_t)n * n;
  w->n = n;
  w->vectors = vectors;
  w->A = malloc(nn * sizeof(double));
  if (vectors & CONT_EIG_RIGHT) w->vr = malloc(nn * sizeof(double));
  if (vectors & CONT_EIG_LEFT) w->vl = malloc(nn * sizeof(double));
  /* workspace query, once */
  double q = 0, dummy = 0;
  lapack_int info = LAPACKE_dgeev_work(
      LAPACK_COL_MAJOR, (vectors & CONT_EIG_LEFT) ? 'V' : 'N',
      (vectors & CONT_EIG_RIGHT) ? 'V' : 'N', n, &dummy, n, &dummy, &dummy,
      &dummy, n, &dummy, n, &q, -1);
  w->lwork = info == 0 ? (int)q : 4 * n;
  if (w->lwork < 4 * n) w->lwork = 4 * n;
  w->work = malloc((size_t)w->lwork * sizeof(double));
  if (!w->A || !w->work || ((vectors & CONT_EIG_RIGHT) && !w->vr) ||
      ((vectors & CONT_EIG_LEFT) && !w->vl)) {
    cont_eig_free(w);
    return NULL;
  }
  return w;
}

int cont_eig_dense(cont_eig *w, const double *J, double *re, double *im) {
  if (!w || !J || !re || !im) return CONT_EINVAL;
  int n = w->n;
  size_t nn = (size_t)n * n;
  for (size_t k = 0; k < nn; k++) {
    if (!isfinite(J[k])) return CONT_EINVAL;
    w->A[k] = J[k];
  }
  double dummy = 0;
  lapack_int info = LAPACKE_dgeev_work(
      LAPACK_COL_MAJOR, w->vl ? 'V' : 'N', w->vr ? 'V' : 'N', n, w->A, n, re,
      im, w->vl ? w->vl : &dummy, n, w->vr ? w->vr : &dummy, n, w->work,
      w->lwork);
  return info == 0 ? CONT_SUCCESS : CONT_ELAPACK;
}

const double *cont_eig_right(const cont_eig *w) { return w ? w->vr : NULL; }
const double *cont_eig_left(const cont_eig *w) { return w ? w->vl : NULL; }

int cont_eig_count_unstable(int m, const double *re, const double *im,
                            const cont_eig_params *par) {
  cont_eig_params d;
  if (!par) {
    cont_eig_params_default(&d);
    par = &d;
  }
  int count = 0;
  for (int k = 0; k < m; k++) {
    if (!isfinite(re[k]) || !isfinite(im[k])) continue;
    double scale = fmax(1.0, hypot(re[k], im[k]));
    int cplx = fabs(im[k]) > par->tol_imag * scale;
    double tol = (cplx ? par->tol_complex : par->tol_real) * scale;
    if (re[k] > tol) count++;
  }
  return count;
}

struct cont_eig_solver {
  cont_eval *E;
  cont_eig_params par;
  int n, sparse;
  cont_eig *dense;
  double *J;
  cont_csc *A;
  cont_eigs *eigs;
};

void cont_eig_solver_free(cont_eig_solver *S) {
  if (!S) return;
  cont_eig_free(S->dense);
  free(S->J);
  if (S->A) cont_csc_free(S->A);
  if (S->eigs) cont_eigs_free(S->eigs);
  free(S);
}

cont_eig_solver *cont_eig_solver_alloc(cont_eval *E,
                                       const cont_eig_params *par) {
  if (!E) return NULL;
  const cont_problem *P = cont_eval_problem(E);
  cont_eig_solver *S = calloc(1, sizeof *S);
  if (!S) return NULL;
  S->E = E;
  if (par) S->par = *par; else cont_eig_params_default(&S->par);
  S->n = P->n;
  S->sparse = P->jac_sparse != NULL;
  if (S->sparse) {
    S->A = cont_csc_alloc(P->n, P->nnz);
    cont_eigs_params ep;
    cont_eigs_params_default(&ep);
    ep.band_max = S->par.sparse_band_max;
    S->eigs = cont_eigs_alloc(P->n, S->par.nev, &ep);
    if (!S->A || !S->eigs) {
      cont_eig_solver_free(S);
      return NULL;
    }
  } else {
    S->dense = cont_eig_alloc(P->n, 0);
    S->J = malloc(sizeof(double) * (size_t)P->n * P->n);
    if (!S->dense || !S->J) {
      cont_eig_solver_free(S);
      return NULL;
    }
  }
  return S;
}

int cont_eig_solver_count(const cont_eig_solver *S) {
  return S->sparse ? S->par.nev : S->n;
}
int cont_eig_solver_is_sparse(const cont_eig_solver *S) { return S->sparse; }

int cont_eig_point(cont_eig_solver *S, const double *x, const double *p,
                   double *re, double *im, int *nunstable) {
  if (!S || !x || !p || !re || !im) return CONT_EINVAL;
  int st, m = cont_eig_solver_count(S);
  if (S->sparse) {
    if ((st = cont_eval_jac_sparse(S->E, x, p, S->A))) return st;
    st = cont_eigs_shift_invert(S->eigs, S->A, S->par.sigma, re, im, NULL);
    if (st == CONT_ESING)
      st = cont_eigs_shift_invert(S->eigs, S->A,
                                  S->par.sigma + S->par.sigma_retry, re, im,
                                  NULL);
  } else {
    if ((st = cont_eval_jac(S->E, x, p, S->J))) return st;
    st = cont_eig_dense(S->dense, S->J, re, im);
  }
  if (st) return st;
  if (nunstable) *nunstable = cont_eig_count_unstable(m, re, im, &S->par);
  return CONT_SUCCESS;
}
