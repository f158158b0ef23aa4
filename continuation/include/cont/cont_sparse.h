/* cont/cont_sparse.h -- sparse matrices, sparse LU (UMFPACK) and the
 * ARPACK shift-invert eigen-solver of the cont_ engine.
 *
 * Matrices are square, compressed sparse column (CSC), 0-based, row indices
 * sorted within each column, as UMFPACK wants them.  A Jacobian callback
 * keeps the sparsity pattern fixed between calls and only rewrites val[];
 * the LU workspace then reuses its symbolic analysis.
 *
 * Ownership: cont_csc_alloc'ed matrices are freed with cont_csc_free.  The
 * LU and eigen workspaces are opaque and reusable; nothing here allocates
 * after _alloc except where stated (symbolic re-analysis when the pattern
 * changes).  No global state: distinct workspaces may be used from distinct
 * threads. */
#ifndef CONT_SPARSE_H
#define CONT_SPARSE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int n;        /* rows = columns */
  int nnz;      /* stored entries (capacity of rowind/val) */
  int *colptr;  /* n + 1 column starts; colptr[n] = number used */
  int *rowind;  /* row index of each entry, sorted within a column */
  double *val;  /* value of each entry */
} cont_csc;

/* Allocate an n x n CSC matrix with room for nnz entries (pattern unset). */
cont_csc *cont_csc_alloc(int n, int nnz);
void cont_csc_free(cont_csc *A);

/* Build from triplets (duplicates are summed). Returns NULL on bad input. */
cont_csc *cont_csc_from_triplets(int n, int ntrip, const int *row,
                                 const int *col, const double *val);

/* y = A x. */
void cont_csc_matvec(const cont_csc *A, const double *x, double *y);

/* Dense column-major copy (n*n doubles) for cross-checks on small n. */
void cont_csc_to_dense(const cont_csc *A, double *dense);

/* The bordered matrix  [ A  B ; C^T  D ]  of size n+k, with B, C dense n x k
 * (column-major) and D dense k x k, written into *out (allocated on first
 * use, pattern reused afterwards: pass the same *out every time).
 * This is what the pseudo-arclength and minimally augmented systems solve. */
int cont_csc_border(const cont_csc *A, int k, const double *B,
                    const double *C, const double *D, cont_csc **out);

/* ---- sparse LU (UMFPACK) ------------------------------------------------ */
typedef struct cont_splu cont_splu;

cont_splu *cont_splu_alloc(void);
void cont_splu_free(cont_splu *lu);
/* Factor A (symbolic analysis redone only if the pattern changed).
 * Returns CONT_ESING for a numerically singular matrix. */
int cont_splu_factor(cont_splu *lu, const cont_csc *A);
/* Solve A x = b (trans = 0) or A^T x = b (trans = 1) with the last factors. */
int cont_splu_solve(cont_splu *lu, int trans, const double *b, double *x);

/* ---- sparse eigenvalues (ARPACK dnaupd/dneupd, shift-invert) ------------ */
typedef struct {
  int ncv;         /* Lanczos/Arnoldi basis size; 0 = min(n, max(2 nev + 1, 20)) */
  int maxiter;     /* Arnoldi restarts; default 1000 */
  double tol;      /* ARPACK relative tolerance; default 1e-12 */
  unsigned seed;   /* starting vector seed (deterministic); default 1 */
} cont_eigs_params;

void cont_eigs_params_default(cont_eigs_params *p);

typedef struct cont_eigs cont_eigs;

/* Workspace for problems of size n asking for nev eigenvalues. */
cont_eigs *cont_eigs_alloc(int n, int nev, const cont_eigs_params *p);
void cont_eigs_free(cont_eigs *w);

/* The nev eigenvalues of A nearest the real shift sigma, via shift-invert
 * (A - sigma I)^{-1} with a sparse LU.  re[], im[] receive nev values sorted by
 * distance from sigma (complex pairs adjacent, positive imaginary part first).
 * nconv (may be NULL) receives the number ARPACK declared converged.
 * Returns CONT_EARPACK if fewer than nev converged (what did converge is
 * still written, the rest set to NAN). */
int cont_eigs_shift_invert(cont_eigs *w, const cont_csc *A, double sigma,
                           double *re, double *im, int *nconv);

#ifdef __cplusplus
}
#endif
#endif
