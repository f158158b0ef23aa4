/* cont_splu.c -- sparse LU: UMFPACK (one symbolic analysis per pattern, a
 * numeric factorisation per call, allocation-free solves with
 * umfpack_di_wsolve and our own workspace), and the banded path for banded
 * and banded-bordered patterns (LAPACK dgbtrf/dgbtrs + block elimination
 * with iterative refinement).  See cont/cont_sparse.h for the contract. */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <umfpack.h>

#include "cont/cont_sparse.h"
#include "cont/cont_status.h"

enum { SPLU_EMPTY = 0, SPLU_FACTORED = 1, SPLU_SINGULAR = 2 };

/* Band structure of the analysed pattern (bk = border size, 0 or 1;
 * band.on = 0: not banded, UMFPACK only). */
typedef struct {
  int on, bk, m, kl, ku, ldab; /* leading block order m = n - bk */
  double *ab;                  /* ldab x m band storage (dgbtrf layout) */
  int *ipiv;                   /* m */
  double *bcol, *crow;         /* border column b, border row c (m each) */
  double dcorner;              /* d */
  double *xb, *xc;             /* A^{-1} b, A^{-T} c */
  double delta;                /* Schur complement d - c^T A^{-1} b */
  double *res, *dz;            /* refinement residual / correction (n) */
  double normM;                /* |M|_inf (max row sum) */
} band_t;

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
  int path;         /* CONT_SPLU_* of the current factors, -1 none */
  double rcond;     /* pivot ratio of the last numeric factorisation */
  double det_mant, det_exp; /* banded path: det = det_mant 10^det_exp */
  band_t band;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
};

void cont_splu_params_default(cont_splu_params *p) {
  /* The pivot ratio of a well-posed double-precision problem stays far
   * above this; an exactly singular matrix factored with rounding errors
   * leaves a last pivot of a few epsilons relative to the largest. */
  p->rcond_min = 1e-14;
  p->refine_steps = 2; /* UMFPACK's own default */
  /* band LU costs n (kl + ku) kl flops and (2 kl + ku + 1) n doubles: for
   * bandwidths up to 32 that beats UMFPACK's per-call overhead */
  p->band_max = 32;
  /* A nearly singular (J near a fold) is fine for block elimination with
   * refinement as long as M is regular; the residual test in band_solve
   * catches the rest */
  p->band_rcond_min = 1e-14;
}

cont_splu *cont_splu_alloc_params(const cont_splu_params *p) {
  cont_splu_params par;
  if (p) par = *p; else cont_splu_params_default(&par);
  if (!(par.rcond_min >= 0.0) || par.refine_steps < 0 || par.band_max < 0 ||
      !(par.band_rcond_min >= 0.0))
    return NULL;
  cont_splu *lu = calloc(1, sizeof *lu);
  if (!lu) return NULL;
  lu->par = par;
  lu->path = -1;
  umfpack_di_defaults(lu->control);
  lu->control[UMFPACK_IRSTEP] = par.refine_steps;
  return lu;
}

cont_splu *cont_splu_alloc(void) { return cont_splu_alloc_params(NULL); }

static void free_factors(cont_splu *lu) {
  if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
  lu->numeric = NULL;
  lu->state = SPLU_EMPTY;
  lu->path = -1;
  lu->rcond = 0.0;
}

static void free_band(band_t *b) {
  free(b->ab);
  memset(b, 0, sizeof *b);
}

static void free_symbolic(cont_splu *lu) {
  free_factors(lu);
  if (lu->symbolic) umfpack_di_free_symbolic(&lu->symbolic);
  lu->symbolic = NULL;
  free_band(&lu->band);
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
  if (lu->n == 0 || A->n != lu->n || A->colptr[A->n] != lu->nnz) return 0;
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

/* ---- band structure of a pattern ------------------------------------------ */

/* Bandwidths of the pattern, whole (bk = 0) and without its last row and
 * column (bk = 1); choose the smallest bk within band_max.  Allocates the
 * band workspace (once per pattern). */
static int band_analyse(cont_splu *lu) {
  band_t *b = &lu->band;
  int n = lu->n, kl0 = 0, ku0 = 0, kl1 = 0, ku1 = 0;
  memset(b, 0, sizeof *b);
  if (lu->par.band_max < 1 || n < 2) return CONT_SUCCESS;
  for (int j = 0; j < n; j++)
    for (int p = lu->colptr[j]; p < lu->colptr[j + 1]; p++) {
      int i = lu->rowind[p];
      if (i - j > kl0) kl0 = i - j;
      if (j - i > ku0) ku0 = j - i;
      if (i < n - 1 && j < n - 1) {
        if (i - j > kl1) kl1 = i - j;
        if (j - i > ku1) ku1 = j - i;
      }
    }
  int bmax = lu->par.band_max;
  if (kl0 <= bmax && ku0 <= bmax) {
    b->bk = 0;
    b->kl = kl0;
    b->ku = ku0;
  } else if (kl1 <= bmax && ku1 <= bmax) {
    b->bk = 1;
    b->kl = kl1;
    b->ku = ku1;
  } else {
    return CONT_SUCCESS; /* not banded: UMFPACK */
  }
  b->m = n - b->bk;
  b->ldab = 2 * b->kl + b->ku + 1;
  size_t m = (size_t)b->m, nd = (size_t)b->ldab * m + 4 * m + 2 * (size_t)n;
  b->ab = malloc(nd * sizeof(double) + m * sizeof(int));
  if (!b->ab) return CONT_ENOMEM;
  b->bcol = b->ab + (size_t)b->ldab * m;
  b->crow = b->bcol + m;
  b->xb = b->crow + m;
  b->xc = b->xb + m;
  b->res = b->xc + m;
  b->dz = b->res + n;
  b->ipiv = (int *)(b->dz + n);
  b->on = 1;
  return CONT_SUCCESS;
}

/* New pattern: validate, copy, find its band structure.  The UMFPACK
 * symbolic analysis is done when UMFPACK is first needed. */
static int analyse(cont_splu *lu, const cont_csc *A) {
  free_symbolic(lu);
  if (cont_csc_check(A) != CONT_SUCCESS) return CONT_EINVAL;
  int nnz = A->colptr[A->n];
  int status = reserve(lu, A->n, nnz);
  if (status) return status;
  memcpy(lu->colptr, A->colptr, ((size_t)A->n + 1) * sizeof(int));
  memcpy(lu->rowind, A->rowind, (size_t)nnz * sizeof(int));
  lu->n = A->n;
  lu->nnz = nnz;
  return band_analyse(lu);
}

/* ---- UMFPACK path ---------------------------------------------------------- */

static int umf_factor(cont_splu *lu) {
  if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
  lu->numeric = NULL;
  if (!lu->symbolic) {
    int status = umfpack_di_symbolic(lu->n, lu->n, lu->colptr, lu->rowind,
                                     lu->val, &lu->symbolic, lu->control,
                                     lu->info);
    if (status != UMFPACK_OK) {
      lu->symbolic = NULL;
      return status == UMFPACK_ERROR_out_of_memory ? CONT_ENOMEM : CONT_ESPARSE;
    }
  }
  int status = umfpack_di_numeric(lu->colptr, lu->rowind, lu->val,
                                  lu->symbolic, &lu->numeric, lu->control,
                                  lu->info);
  if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix) {
    /* No usable Numeric object. */
    if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
    lu->numeric = NULL;
    return umfpack_to_cont(status);
  }
  lu->path = CONT_SPLU_UMFPACK;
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

static int umf_solve(cont_splu *lu, int trans, const double *b, double *x) {
  /* For a real matrix UMFPACK_At (A' x = b) is the plain transpose. */
  int sys = trans ? UMFPACK_At : UMFPACK_A;
  int status = umfpack_di_wsolve(sys, lu->colptr, lu->rowind, lu->val, x, b,
                                 lu->numeric, lu->control, lu->info, lu->wi,
                                 lu->w);
  return status == UMFPACK_OK ? CONT_SUCCESS : umfpack_to_cont(status);
}

/* ---- banded path ----------------------------------------------------------- */

/* Scatter the values into band storage and the borders. */
static void band_fill(cont_splu *lu) {
  band_t *b = &lu->band;
  int m = b->m, off = b->kl + b->ku;
  memset(b->ab, 0, sizeof(double) * (size_t)b->ldab * m);
  if (b->bk) {
    memset(b->bcol, 0, sizeof(double) * m);
    memset(b->crow, 0, sizeof(double) * m);
    b->dcorner = 0.0;
  }
  double rowsum_max = 0.0;
  double *rs = b->res; /* row sums of |M| */
  memset(rs, 0, sizeof(double) * lu->n);
  for (int j = 0; j < lu->n; j++)
    for (int p = lu->colptr[j]; p < lu->colptr[j + 1]; p++) {
      int i = lu->rowind[p];
      double v = lu->val[p];
      rs[i] += fabs(v);
      if (i < m && j < m) b->ab[(size_t)(off + i - j) + (size_t)j * b->ldab] = v;
      else if (j == m && i < m) b->bcol[i] = v;
      else if (i == m && j < m) b->crow[j] = v;
      else b->dcorner = v;
    }
  for (int i = 0; i < lu->n; i++)
    if (rs[i] > rowsum_max) rowsum_max = rs[i];
  b->normM = rowsum_max;
}

static int gbtrs(band_t *b, int trans, double *x) {
  lapack_int info = LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, trans ? 'T' : 'N',
                                        b->m, b->kl, b->ku, 1, b->ab, b->ldab,
                                        b->ipiv, x, b->m);
  return info == 0 ? CONT_SUCCESS : CONT_ELAPACK;
}

/* det A * delta as mantissa 10^exponent, from the band LU. */
static void band_det(cont_splu *lu) {
  band_t *b = &lu->band;
  double lg = 0.0, sg = 1.0;
  for (int i = 0; i < b->m; i++) {
    double u = b->ab[(size_t)(b->kl + b->ku) + (size_t)i * b->ldab];
    if (u == 0.0) {
      lu->det_mant = lu->det_exp = 0.0;
      return;
    }
    if (u < 0) sg = -sg;
    if (b->ipiv[i] != i + 1) sg = -sg;
    lg += log10(fabs(u));
  }
  if (b->bk) {
    if (b->delta == 0.0) {
      lu->det_mant = lu->det_exp = 0.0;
      return;
    }
    if (b->delta < 0) sg = -sg;
    lg += log10(fabs(b->delta));
  }
  double e = floor(lg);
  lu->det_mant = sg * pow(10.0, lg - e);
  lu->det_exp = e;
  if (fabs(lu->det_mant) >= 10.0) { /* rounding of pow */
    lu->det_mant /= 10.0;
    lu->det_exp += 1.0;
  }
}

/* Factor on the band path.  Returns CONT_SUCCESS / CONT_ESING, or
 * CONT_EFAILED when this factorisation must go to UMFPACK instead. */
static int band_factor(cont_splu *lu) {
  band_t *b = &lu->band;
  band_fill(lu);
  lapack_int info = LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, b->m, b->m, b->kl,
                                        b->ku, b->ab, b->ldab, b->ipiv);
  if (info < 0) return CONT_ELAPACK;
  if (info > 0) return CONT_EFAILED; /* zero pivot: let UMFPACK pivot */
  double umin = INFINITY, umax = 0.0;
  for (int i = 0; i < b->m; i++) {
    double u = fabs(b->ab[(size_t)(b->kl + b->ku) + (size_t)i * b->ldab]);
    if (u < umin) umin = u;
    if (u > umax) umax = u;
  }
  double ratio = umax > 0 ? umin / umax : 0.0;
  /* A (numerically) singular matrix is left to UMFPACK, whose row scaling
   * and pivoting make that verdict: the band path only takes matrices that
   * are clearly regular, so singularity is judged exactly as before. */
  if (b->bk == 0) {
    if (!(ratio >= lu->par.rcond_min)) return CONT_EFAILED;
    lu->path = CONT_SPLU_BAND;
    lu->rcond = ratio;
    band_det(lu);
    lu->state = SPLU_FACTORED;
    return CONT_SUCCESS;
  }
  if (!(ratio >= lu->par.band_rcond_min)) return CONT_EFAILED;
  /* Schur complement (Govaerts 2000, ch. 3): delta = d - c^T A^{-1} b */
  memcpy(b->xb, b->bcol, sizeof(double) * b->m);
  memcpy(b->xc, b->crow, sizeof(double) * b->m);
  int st = gbtrs(b, 0, b->xb);
  if (!st) st = gbtrs(b, 1, b->xc);
  if (st) return st;
  double cx = 0.0, scale = fabs(b->dcorner);
  for (int i = 0; i < b->m; i++) {
    cx += b->crow[i] * b->xb[i];
    scale += fabs(b->crow[i] * b->xb[i]);
  }
  b->delta = b->dcorner - cx;
  if (!isfinite(b->delta)) return CONT_EFAILED;
  double dratio = scale > 0 ? fabs(b->delta) / scale : 0.0;
  /* delta at the rounding level of d - c.x_b: M (numerically) singular */
  if (!(dratio >= lu->par.rcond_min)) return CONT_EFAILED;
  lu->path = CONT_SPLU_BAND_BORDERED;
  lu->rcond = fmin(ratio, dratio);
  band_det(lu);
  lu->state = SPLU_FACTORED;
  return CONT_SUCCESS;
}

/* x = M^{-1} h (or M^{-T} h) by block elimination, in place in x (n). */
static int band_elim(cont_splu *lu, int trans, double *x) {
  band_t *b = &lu->band;
  int st = gbtrs(b, trans, x);
  if (st || b->bk == 0) return st;
  const double *row = trans ? b->bcol : b->crow; /* (M^T: border row b^T) */
  const double *xs = trans ? b->xc : b->xb;
  double y = x[b->m];
  for (int i = 0; i < b->m; i++) y -= row[i] * x[i];
  y /= b->delta;
  for (int i = 0; i < b->m; i++) x[i] -= y * xs[i];
  x[b->m] = y;
  return CONT_SUCCESS;
}

/* res = h - M z (or M^T z); returns |res|_inf. */
static double residual(const cont_splu *lu, int trans, const double *h,
                       const double *z, double *res) {
  int n = lu->n;
  memcpy(res, h, sizeof(double) * n);
  for (int j = 0; j < n; j++)
    for (int p = lu->colptr[j]; p < lu->colptr[j + 1]; p++) {
      int i = lu->rowind[p];
      if (trans) res[j] -= lu->val[p] * z[i];
      else res[i] -= lu->val[p] * z[j];
    }
  double r = 0.0;
  for (int i = 0; i < n; i++) {
    if (!isfinite(res[i])) return INFINITY;
    if (fabs(res[i]) > r) r = fabs(res[i]);
  }
  return r;
}

static double norm_inf(int n, const double *v) {
  double r = 0.0;
  for (int i = 0; i < n; i++)
    if (fabs(v[i]) > r) r = fabs(v[i]);
  return r;
}

/* Block elimination + iterative refinement on M (see cont_sparse.h).
 * Returns CONT_EFAILED if the residual stays above sqrt(eps) scale (the
 * caller then solves with UMFPACK). */
static int band_solve(cont_splu *lu, int trans, const double *h, double *x) {
  band_t *b = &lu->band;
  int n = lu->n, st;
  memcpy(x, h, sizeof(double) * n);
  if ((st = band_elim(lu, trans, x))) return st;
  int steps = lu->par.refine_steps;
  if (b->bk && steps < 3) steps = 3;
  double hn = norm_inf(n, h), r = 0.0;
  for (int it = 0; it <= steps; it++) {
    if (it == steps && b->bk == 0) break; /* no final check needed */
    r = residual(lu, trans, h, x, b->res);
    double floor_r = 8 * DBL_EPSILON * (b->normM * norm_inf(n, x) + hn);
    if (r <= floor_r || it == steps) break;
    memcpy(b->dz, b->res, sizeof(double) * n);
    if ((st = band_elim(lu, trans, b->dz))) return st;
    for (int i = 0; i < n; i++) x[i] += b->dz[i];
  }
  /* bordered: accept only a normwise backward-stable solution,
   * |h - M z| <= 1000 eps (|M| |z| + |h|); else UMFPACK solves it */
  if (b->bk && !(r <= 1e3 * DBL_EPSILON * (b->normM * norm_inf(n, x) + hn)))
    return CONT_EFAILED;
  return CONT_SUCCESS;
}

/* ---- public ---------------------------------------------------------------- */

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
  if (lu->band.on) {
    int st = band_factor(lu);
    if (st != CONT_EFAILED) return st;
    lu->state = SPLU_EMPTY; /* fall back to UMFPACK for these values */
  }
  return umf_factor(lu);
}

int cont_splu_solve(cont_splu *lu, int trans, const double *b, double *x) {
  if (!lu || !b || !x || (trans != 0 && trans != 1)) return CONT_EINVAL;
  if (lu->state == SPLU_SINGULAR) return CONT_ESING;
  if (lu->state != SPLU_FACTORED) return CONT_EINVAL;
  for (int i = 0; i < lu->n; i++)
    if (!isfinite(b[i])) return CONT_EINVAL;
  const double *rhs = b;
  if (x == b) { /* UMFPACK and the refinement need distinct b and x */
    memcpy(lu->rhs, b, (size_t)lu->n * sizeof *b);
    rhs = lu->rhs;
  }
  int status;
  if (lu->path == CONT_SPLU_UMFPACK) {
    status = umf_solve(lu, trans, rhs, x);
  } else {
    status = band_solve(lu, trans, rhs, x);
    if (status == CONT_EFAILED) {
      /* refinement did not reach the level: these values go to UMFPACK
       * (its factors then serve every further solve and cont_splu_det) */
      status = umf_factor(lu);
      if (status == CONT_SUCCESS) status = umf_solve(lu, trans, rhs, x);
    }
  }
  if (status) return status;
  for (int i = 0; i < lu->n; i++)
    if (!isfinite(x[i])) return CONT_ESING;
  return CONT_SUCCESS;
}

double cont_splu_rcond(const cont_splu *lu) {
  return (lu && lu->path >= 0) ? lu->rcond : 0.0;
}

int cont_splu_path(const cont_splu *lu) { return lu ? lu->path : -1; }

int cont_splu_det(const cont_splu *lu, double *mantissa, double *exponent) {
  if (!lu || !mantissa || !exponent || lu->path < 0) return CONT_EINVAL;
  if (lu->path != CONT_SPLU_UMFPACK) {
    *mantissa = lu->det_mant;
    *exponent = lu->det_exp;
    return CONT_SUCCESS;
  }
  if (!lu->numeric) return CONT_EINVAL;
  double info[UMFPACK_INFO]; /* local: keeps lu const */
  int status = umfpack_di_get_determinant(mantissa, exponent, lu->numeric,
                                          info);
  return status == UMFPACK_OK || status == UMFPACK_WARNING_singular_matrix
             ? CONT_SUCCESS
             : CONT_ESPARSE;
}
