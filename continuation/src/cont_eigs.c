/* cont_eigs.c -- eigenvalues of a sparse nonsymmetric real matrix nearest a
 * real shift: ARPACK dnaupd/dneupd in regular shift-invert mode (mode 3,
 * OP = (A - sigma I)^{-1}, B = I, which = "LM"), with the operator applied
 * through the UMFPACK LU of cont_splu.c.  See cont/cont_sparse.h. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <arpack/arpack.h>

#include "cont/cont_sparse.h"
#include "cont/cont_status.h"

struct cont_eigs {
  cont_eigs_params par;
  int n, nev, ncv, lworkl;
  double *resid;   /* n: starting vector in, final residual out */
  double *v;       /* n ncv: Arnoldi basis */
  double *workd;   /* 3 n */
  double *workl;   /* lworkl = 3 ncv^2 + 6 ncv */
  double *workev;  /* 3 ncv (dneupd) */
  double *dr, *di; /* ncv: Ritz values from dneupd (it may return nev + 1) */
  a_int *select;   /* ncv (dneupd workspace) */
  cont_csc *shifted; /* A - sigma I with the full diagonal in its pattern */
  cont_splu *lu;
};

void cont_eigs_params_default(cont_eigs_params *p) {
  p->ncv = 0;        /* min(n, max(2 nev + 1, 20)) */
  p->maxiter = 1000; /* restarts; shift-invert near sigma converges in few */
  p->tol = 1e-12;    /* ARPACK: ||residual|| <= tol |Ritz value of OP| */
  p->seed = 1;
  /* No iterative refinement by default: the LU (threshold partial pivoting)
   * is backward stable in practice, so the
   * Ritz values carry an absolute error of order eps ||A|| either way, the
   * accuracy dgeev has too (test_eigs, Laplacian N = 2000, ||A|| = 1.6e7,
   * sigma = -1000: 2.7e-10 without, 2e-11 with refinement, on |lambda| ~
   * 1e3), while refinement costs ~4 extra solves per operator apply. */
  p->refine_steps = 0;
  p->band_max = 32; /* as cont_splu_params_default */
}

void cont_eigs_free(cont_eigs *w) {
  if (!w) return;
  free(w->resid);
  free(w->v);
  free(w->workd);
  free(w->workl);
  free(w->workev);
  free(w->dr);
  free(w->di);
  free(w->select);
  cont_csc_free(w->shifted);
  cont_splu_free(w->lu);
  free(w);
}

cont_eigs *cont_eigs_alloc(int n, int nev, const cont_eigs_params *p) {
  cont_eigs_params par;
  if (p) par = *p; else cont_eigs_params_default(&par);
  /* ARPACK's own limits: 0 < nev < n - 1 and nev + 2 <= ncv <= n. */
  if (n < 3 || nev < 1 || nev > n - 2) return NULL;
  if (par.maxiter < 1 || !(par.tol >= 0.0) || par.refine_steps < 0 ||
      par.band_max < 0)
    return NULL;
  int ncv = par.ncv;
  if (ncv == 0) {
    ncv = 2 * nev + 1 > 20 ? 2 * nev + 1 : 20;
    if (ncv > n) ncv = n;
  }
  if (ncv < nev + 2 || ncv > n) return NULL;
  if ((double)n * ncv > 2147483647.0) return NULL;

  cont_eigs *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->par = par;
  w->par.ncv = ncv;
  w->n = n;
  w->nev = nev;
  w->ncv = ncv;
  w->lworkl = 3 * ncv * ncv + 6 * ncv;
  size_t un = (size_t)n, uc = (size_t)ncv;
  w->resid = malloc(un * sizeof(double));
  w->v = malloc(un * uc * sizeof(double));
  w->workd = malloc(3 * un * sizeof(double));
  w->workl = malloc((size_t)w->lworkl * sizeof(double));
  w->workev = malloc(3 * uc * sizeof(double));
  w->dr = malloc(uc * sizeof(double));
  w->di = malloc(uc * sizeof(double));
  w->select = malloc(uc * sizeof(a_int));
  cont_splu_params lu_par;
  cont_splu_params_default(&lu_par);
  lu_par.refine_steps = par.refine_steps;
  lu_par.band_max = par.band_max;
  w->lu = cont_splu_alloc_params(&lu_par);
  if (!w->resid || !w->v || !w->workd || !w->workl || !w->workev || !w->dr ||
      !w->di || !w->select || !w->lu) {
    cont_eigs_free(w);
    return NULL;
  }
  return w;
}

/* Entries of A - sigma I: A's plus one for each column lacking a diagonal. */
static int shifted_nnz(const cont_csc *A) {
  int count = A->colptr[A->n];
  for (int j = 0; j < A->n; j++) {
    int has_diag = 0;
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
      if (A->rowind[p] == j) has_diag = 1;
    count += !has_diag;
  }
  return count;
}

/* w->shifted = A - sigma I, the diagonal merged into each sorted column.
 * Reallocated only when A's pattern needs more room. */
static int build_shifted(cont_eigs *w, const cont_csc *A, double sigma) {
  int need = shifted_nnz(A);
  if (w->shifted && w->shifted->nnz < need) {
    cont_csc_free(w->shifted);
    w->shifted = NULL;
  }
  if (!w->shifted) {
    w->shifted = cont_csc_alloc(A->n, need);
    if (!w->shifted) return CONT_ENOMEM;
  }
  cont_csc *S = w->shifted;
  int q = 0;
  for (int j = 0; j < A->n; j++) {
    S->colptr[j] = q;
    int p = A->colptr[j], end = A->colptr[j + 1];
    for (; p < end && A->rowind[p] < j; p++) {
      S->rowind[q] = A->rowind[p];
      S->val[q++] = A->val[p];
    }
    double diag = 0.0;
    if (p < end && A->rowind[p] == j) diag = A->val[p++];
    S->rowind[q] = j;
    S->val[q++] = diag - sigma;
    for (; p < end; p++) {
      S->rowind[q] = A->rowind[p];
      S->val[q++] = A->val[p];
    }
  }
  S->colptr[A->n] = q;
  return CONT_SUCCESS;
}

/* Deterministic starting vector: splitmix64 stream from the seed, uniform
 * in [-1, 1).  Local state only (thread-safe, reproducible). */
static void starting_vector(unsigned seed, int n, double *resid) {
  uint64_t state = 0x9E3779B97F4A7C15u * ((uint64_t)seed + 1u);
  for (int i = 0; i < n; i++) {
    uint64_t z = (state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    z ^= z >> 31;
    resid[i] = 2.0 * ((double)(z >> 11) * 0x1.0p-53) - 1.0;
  }
}

/* Order: distance from sigma, then real part, then positive imaginary part
 * first.  Conjugates have equal distance (hypot uses |im|), so a pair stays
 * adjacent with its upper member first. */
static int precedes(double re1, double im1, double re2, double im2,
                    double sigma) {
  double d1 = hypot(re1 - sigma, im1), d2 = hypot(re2 - sigma, im2);
  if (d1 != d2) return d1 < d2;
  if (re1 != re2) return re1 < re2;
  return im1 > im2;
}

/* Insertion sort of the (few) Ritz values, in place. */
static void sort_by_distance(int m, double *re, double *im, double sigma) {
  for (int a = 1; a < m; a++) {
    double r = re[a], i = im[a];
    int b = a;
    for (; b > 0 && precedes(r, i, re[b - 1], im[b - 1], sigma); b--) {
      re[b] = re[b - 1];
      im[b] = im[b - 1];
    }
    re[b] = r;
    im[b] = i;
  }
}

/* Reverse-communication loop of dnaupd: y = (A - sigma I)^{-1} x.
 * Returns a CONT_ status; *info receives dnaupd's final info. */
static int arnoldi(cont_eigs *w, a_int *iparam, a_int *ipntr, a_int *info) {
  a_int ido = 0;
  *info = 1; /* resid holds our starting vector */
  for (;;) {
    dnaupd_c(&ido, "I", w->n, "LM", w->nev, w->par.tol, w->resid, w->ncv,
             w->v, w->n, iparam, ipntr, w->workd, w->workl, w->lworkl, info);
    if (ido != -1 && ido != 1) break; /* 99: done (or an error in info) */
    /* Mode 3, B = I: x at ipntr[0], result to ipntr[1] (Fortran 1-based). */
    int status = cont_splu_solve(w->lu, 0, w->workd + ipntr[0] - 1,
                                 w->workd + ipntr[1] - 1);
    if (status) return status;
  }
  return CONT_SUCCESS;
}

int cont_eigs_shift_invert(cont_eigs *w, const cont_csc *A, double sigma,
                           double *re, double *im, int *nconv) {
  if (nconv) *nconv = 0;
  if (!w || !re || !im || !isfinite(sigma)) return CONT_EINVAL;
  if (cont_csc_check(A) != CONT_SUCCESS || A->n != w->n) return CONT_EINVAL;
  for (int k = 0; k < w->nev; k++) re[k] = im[k] = NAN;

  int status = build_shifted(w, A, sigma);
  if (status) return status;
  status = cont_splu_factor(w->lu, w->shifted);
  if (status) return status;

  a_int iparam[11] = {0}, ipntr[14] = {0}, info = 0;
  iparam[0] = 1;               /* exact shifts */
  iparam[2] = w->par.maxiter;  /* restarts */
  iparam[6] = 3;               /* mode 3: shift-invert, B = I */
  starting_vector(w->par.seed, w->n, w->resid);
  status = arnoldi(w, iparam, ipntr, &info);
  if (status) return status;
  /* info = 1: maxiter reached, iparam[4] wanted values converged; info = 3:
   * no shifts could be applied (ncv too small); < 0: input error. */
  if (info < 0) return CONT_EARPACK;
  int converged = iparam[4];
  if (converged <= 0) return CONT_EARPACK;

  /* Ritz values only (rvec = 0; z may alias v then).  With sigmar = sigma,
   * sigmai = 0 in mode 3 dneupd returns eigenvalues of A, lambda = sigma +
   * 1/nu, not those (nu) of OP; tests/cont/test_eigs.c checks this against
   * closed forms and dgeev, at sigma != 0 and for complex pairs. */
  a_int eupd_info = 0;
  dneupd_c(0, "A", w->select, w->dr, w->di, w->v, w->n, sigma, 0.0, w->workev,
           "I", w->n, "LM", w->nev, w->par.tol, w->resid, w->ncv, w->v, w->n,
           iparam, ipntr, w->workd, w->workl, w->lworkl, &eupd_info);
  if (eupd_info != 0) return CONT_EARPACK;
  converged = iparam[4];
  if (converged > w->ncv) converged = w->ncv;

  sort_by_distance(converged, w->dr, w->di, sigma);
  int keep = converged < w->nev ? converged : w->nev;
  for (int k = 0; k < keep; k++) {
    re[k] = w->dr[k];
    im[k] = w->di[k];
  }
  if (nconv) *nconv = keep;
  return (info == 0 && keep == w->nev) ? CONT_SUCCESS : CONT_EARPACK;
}
