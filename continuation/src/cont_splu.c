/* cont_splu.c -- sparse LU with UMFPACK: one symbolic analysis per pattern,
 * a numeric factorisation per call, allocation-free solves (umfpack_di_wsolve
 * with our own workspace).  See cont/cont_sparse.h for the contract. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <umfpack.h>

#include "cont/cont_sparse.h"
#include "cont/cont_status.h"

enum { SPLU_EMPTY = 0, SPLU_FACTORED = 1, SPLU_SINGULAR = 2 };

struct cont_splu {
  cont_splu_params par;
  int n;            /* order of the analysed pattern (0 = none yet) */
  int nnz;          /* entries of the analysed pattern */
  int n_cap, nnz_cap;
  int *colptr;      /* private copy of the pattern (n_cap + 1) */
  int *rowind;      /* (nnz_cap) */
  double *val;      /* private copy of the values: wsolve's iterative
                       refinement reads A, which the caller may have changed */
  int *wi;          /* wsolve workspace: n_cap ints ... */
  double *w;        /* ... and 5 n_cap doubles (with refinement) */
  double *rhs;      /* copy of b when the caller solves in place */
  void *symbolic, *numeric;
  int state;        /* SPLU_* */
  double rcond;     /* Info[UMFPACK_RCOND] of the last numeric factorisation */
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
};

void cont_splu_params_default(cont_splu_params *p) {
  /* The pivot ratio of a well-posed double-precision problem stays far
   * above this; an exactly singular matrix factored with rounding errors
   * leaves a last pivot of a few epsilons relative to the largest. */
  p->rcond_min = 1e-14;
  p->refine_steps = 2; /* UMFPACK's own default */
}

cont_splu *cont_splu_alloc_params(const cont_splu_params *p) {
  cont_splu_params par;
  if (p) par = *p; else cont_splu_params_default(&par);
  if (!(par.rcond_min >= 0.0) || par.refine_steps < 0) return NULL;
  cont_splu *lu = calloc(1, sizeof *lu);
  if (!lu) return NULL;
  lu->par = par;
  umfpack_di_defaults(lu->control);
  lu->control[UMFPACK_IRSTEP] = par.refine_steps;
  return lu;
}

cont_splu *cont_splu_alloc(void) { return cont_splu_alloc_params(NULL); }

static void free_factors(cont_splu *lu) {
  if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
  lu->numeric = NULL;
  lu->state = SPLU_EMPTY;
  lu->rcond = 0.0;
}

static void free_symbolic(cont_splu *lu) {
  free_factors(lu);
  if (lu->symbolic) umfpack_di_free_symbolic(&lu->symbolic);
  lu->symbolic = NULL;
  lu->n = lu->nnz = 0;
}

void cont_splu_free(cont_splu *lu) {
  if (!lu) return;
  free_symbolic(lu);
  free(lu->colptr);
  free(lu->rowind);
  free(lu->val);
  free(lu->wi);
  free(lu->w);
  free(lu->rhs);
  free(lu);
}

static int same_pattern(const cont_splu *lu, const cont_csc *A) {
  if (!lu->symbolic || A->n != lu->n || A->colptr[A->n] != lu->nnz) return 0;
  return memcmp(A->colptr, lu->colptr, ((size_t)A->n + 1) * sizeof(int)) == 0
      && memcmp(A->rowind, lu->rowind, (size_t)lu->nnz * sizeof(int)) == 0;
}

/* Grow the private arrays to order n and nnz entries (never shrinks). */
static int reserve(cont_splu *lu, int n, int nnz) {
  if (n > lu->n_cap) {
    int *cp = realloc(lu->colptr, ((size_t)n + 1) * sizeof *cp);
    if (cp) lu->colptr = cp;
    int *wi = realloc(lu->wi, (size_t)n * sizeof *wi);
    if (wi) lu->wi = wi;
    double *w = realloc(lu->w, 5 * (size_t)n * sizeof *w);
    if (w) lu->w = w;
    double *rhs = realloc(lu->rhs, (size_t)n * sizeof *rhs);
    if (rhs) lu->rhs = rhs;
    if (!cp || !wi || !w || !rhs) return CONT_ENOMEM;
    lu->n_cap = n;
  }
  if (nnz > lu->nnz_cap) {
    size_t m = (size_t)(nnz > 0 ? nnz : 1);
    int *ri = realloc(lu->rowind, m * sizeof *ri);
    if (ri) lu->rowind = ri;
    double *v = realloc(lu->val, m * sizeof *v);
    if (v) lu->val = v;
    if (!ri || !v) return CONT_ENOMEM;
    lu->nnz_cap = nnz;
  }
  return CONT_SUCCESS;
}

static int umfpack_to_cont(int status) {
  if (status == UMFPACK_OK) return CONT_SUCCESS;
  if (status == UMFPACK_WARNING_singular_matrix) return CONT_ESING;
  if (status == UMFPACK_ERROR_out_of_memory) return CONT_ENOMEM;
  return CONT_ESPARSE;
}

/* New pattern: validate, copy, and run the symbolic analysis once. */
static int analyse(cont_splu *lu, const cont_csc *A) {
  free_symbolic(lu);
  if (cont_csc_check(A) != CONT_SUCCESS) return CONT_EINVAL;
  int nnz = A->colptr[A->n];
  int status = reserve(lu, A->n, nnz);
  if (status) return status;
  memcpy(lu->colptr, A->colptr, ((size_t)A->n + 1) * sizeof(int));
  memcpy(lu->rowind, A->rowind, (size_t)nnz * sizeof(int));
  status = umfpack_di_symbolic(A->n, A->n, lu->colptr, lu->rowind, A->val,
                               &lu->symbolic, lu->control, lu->info);
  if (status != UMFPACK_OK) {
    lu->symbolic = NULL;
    return status == UMFPACK_ERROR_out_of_memory ? CONT_ENOMEM : CONT_ESPARSE;
  }
  lu->n = A->n;
  lu->nnz = nnz;
  return CONT_SUCCESS;
}

int cont_splu_factor(cont_splu *lu, const cont_csc *A) {
  if (!lu || !A || !A->colptr || !A->rowind || !A->val || A->n < 1)
    return CONT_EINVAL;
  free_factors(lu);
  if (!same_pattern(lu, A)) {
    int status = analyse(lu, A);
    if (status) return status;
  }
  for (int p = 0; p < lu->nnz; p++)
    if (!isfinite(A->val[p])) return CONT_EINVAL;
  memcpy(lu->val, A->val, (size_t)lu->nnz * sizeof(double));

  int status = umfpack_di_numeric(lu->colptr, lu->rowind, lu->val,
                                  lu->symbolic, &lu->numeric, lu->control,
                                  lu->info);
  if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix) {
    /* No usable Numeric object. */
    if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
    lu->numeric = NULL;
    return umfpack_to_cont(status);
  }
  lu->rcond = lu->info[UMFPACK_RCOND];
  /* Exact zero pivot (UMFPACK's warning) or a pivot ratio so small that the
   * solve would be noise: either way the matrix is singular for us.  The
   * negated test also catches a NaN estimate. */
  if (status == UMFPACK_WARNING_singular_matrix ||
      !(lu->rcond >= lu->par.rcond_min)) {
    lu->state = SPLU_SINGULAR;
    return CONT_ESING;
  }
  lu->state = SPLU_FACTORED;
  return CONT_SUCCESS;
}

int cont_splu_solve(cont_splu *lu, int trans, const double *b, double *x) {
  if (!lu || !b || !x || (trans != 0 && trans != 1)) return CONT_EINVAL;
  if (lu->state == SPLU_SINGULAR) return CONT_ESING;
  if (lu->state != SPLU_FACTORED) return CONT_EINVAL;
  for (int i = 0; i < lu->n; i++)
    if (!isfinite(b[i])) return CONT_EINVAL;
  const double *rhs = b;
  if (x == b) { /* UMFPACK needs distinct B and X */
    memcpy(lu->rhs, b, (size_t)lu->n * sizeof *b);
    rhs = lu->rhs;
  }
  /* For a real matrix UMFPACK_At (A' x = b) is the plain transpose. */
  int sys = trans ? UMFPACK_At : UMFPACK_A;
  int status = umfpack_di_wsolve(sys, lu->colptr, lu->rowind, lu->val, x, rhs,
                                 lu->numeric, lu->control, lu->info, lu->wi,
                                 lu->w);
  if (status != UMFPACK_OK) return umfpack_to_cont(status);
  for (int i = 0; i < lu->n; i++)
    if (!isfinite(x[i])) return CONT_ESING;
  return CONT_SUCCESS;
}

double cont_splu_rcond(const cont_splu *lu) {
  return (lu && lu->numeric) ? lu->rcond : 0.0;
}

int cont_splu_det(const cont_splu *lu, double *mantissa, double *exponent) {
  if (!lu || !mantissa || !exponent || !lu->numeric) return CONT_EINVAL;
  double info[UMFPACK_INFO]; /* local: keeps lu const */
  int status = umfpack_di_get_determinant(mantissa, exponent, lu->numeric,
                                          info);
  return status == UMFPACK_OK || status == UMFPACK_WARNING_singular_matrix
             ? CONT_SUCCESS
             : CONT_ESPARSE;
}
