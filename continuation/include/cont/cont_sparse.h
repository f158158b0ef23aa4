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

/* Build from triplets (duplicates are summed). Returns NULL on bad input.
 * (n < 1, ntrip < 0, an index outside [0, n), NULL arrays with ntrip > 0).
 * The result has nnz = colptr[n] = number of distinct (row, col) pairs;
 * explicit zeros, and duplicates summing to zero, stay in the pattern, so
 * the pattern depends only on the index lists.  The inputs are copied. */
cont_csc *cont_csc_from_triplets(int n, int ntrip, const int *row,
                                 const int *col, const double *val);

/* CONT_SUCCESS if A is a valid square CSC matrix (n >= 1, colptr[0] = 0,
 * colptr nondecreasing with colptr[n] <= nnz, row indices in [0, n) and
 * strictly increasing within each column), CONT_EINVAL otherwise.
 * O(n + nnz); the LU calls it whenever it sees a new pattern. */
int cont_csc_check(const cont_csc *A);

/* y = A x (x and y must not overlap). */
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

/* Tuning of the LU; cont_splu_params_default() documents the defaults. */
typedef struct {
  double rcond_min;  /* factors whose UMFPACK estimate Info[UMFPACK_RCOND] =
                        min|U_ii| / max|U_ii| (after UMFPACK's row scaling)
                        falls below this are refused as singular; default
                        1e-14 (about 50 machine epsilons) */
  int refine_steps;  /* iterative-refinement steps per solve (UMFPACK's
                        Control[UMFPACK_IRSTEP]); default 2, 0 = none */
  int band_max;      /* banded path (below): used when the matrix, or its
                        leading (n-1) x (n-1) block, has lower and upper
                        bandwidth <= band_max; default 32, 0 = never (always
                        UMFPACK) */
  double band_rcond_min; /* bordered banded path: if the pivot ratio of the
                        leading block A is below this (A nearly singular, e.g.
                        J at a fold), that factorisation goes to UMFPACK
                        instead; default 1e-10 */
} cont_splu_params;

void cont_splu_params_default(cont_splu_params *p);

/* cont_splu_alloc() uses the defaults; _alloc_params copies *p (NULL =
 * defaults) and returns NULL for a negative rcond_min or refine_steps. */
cont_splu *cont_splu_alloc(void);
cont_splu *cont_splu_alloc_params(const cont_splu_params *p);
void cont_splu_free(cont_splu *lu);
/* Factor A (symbolic analysis redone only if the pattern changed).
 * Returns CONT_ESING for a numerically singular matrix. */
int cont_splu_factor(cont_splu *lu, const cont_csc *A);
/* Solve A x = b (trans = 0) or A^T x = b (trans = 1) with the last factors. */
int cont_splu_solve(cont_splu *lu, int trans, const double *b, double *x);
/* Details of the two calls above:
 * - factor copies A's pattern and values, so A may be changed or freed
 *   afterwards; allocation happens only when the pattern changes (plus what
 *   umfpack_di_numeric allocates for its factors).  Status: CONT_EINVAL for an
 *   invalid matrix (cont_csc_check) or a non-finite entry, CONT_ESING when
 *   UMFPACK finds a zero pivot or the pivot ratio is below rcond_min,
 *   CONT_ENOMEM, CONT_ESPARSE for any other UMFPACK failure.
 * - solve: b and x may be the same array.  CONT_EINVAL without valid factors
 *   or for a non-finite b, CONT_ESING after a refused factorisation or if the
 *   solution overflowed. */

/* Banded path.  When the pattern (analysed once) is banded, or banded but
 * for its last row and column -- the bordered matrices [J b; c^T d] of the
 * pseudo-arclength and minimally augmented systems with a banded J, e.g. a
 * 1-D discretisation -- the factorisation avoids UMFPACK:
 *   - banded A: LAPACK dgbtrf / dgbtrs;
 *   - bordered M = [A b; c^T d], A banded: block elimination on the band LU
 *     of A (Govaerts, Numerical Methods for Bifurcations of Dynamical
 *     Equilibria, 2000, ch. 3): x_b = A^{-1} b, the Schur complement
 *     delta = d - c^T x_b, and M z = h by  w = A^{-1} h_1,
 *     y = (h_2 - c^T w) / delta,  x = w - y x_b  (M^T alike with A^{-T} c);
 *     every solve is followed by iterative refinement on the full M
 *     (residual with M itself, up to max(refine_steps, 2) steps, stopping at
 *     the rounding level), which makes block elimination stable also when A
 *     is ill-conditioned but M is not (Govaerts & Pryce 1993: block
 *     elimination plus one refinement step); a solution whose residual
 *     stays above sqrt(eps) (|M| |z| + |h|) is recomputed with UMFPACK.
 *   The band path only keeps matrices that are clearly regular: a zero
 *   pivot in A (dgbtrf info > 0), a pivot ratio min|u_ii| / max|u_ii| of
 *   the band LU below rcond_min (banded) or band_rcond_min (bordered), or
 *   |delta| <= rcond_min (|d| + sum |c_i x_b,i|) (delta at its rounding
 *   level) send that factorisation to UMFPACK, which then decides about
 *   singularity exactly as without the band path.  det M = det A * delta.
 *   cont_splu_rcond on the band path: the pivot ratio of A (bordered: the
 *   smaller of that and |delta| / (|d| + sum |c_i x_b,i|)).
 * The results agree with UMFPACK's to rounding (tests/cont/test_sparse.c);
 * the gain is speed: no per-factorisation allocation, O(n bw^2) work. */

/* Which path the last successful (or singular) factorisation took. */
enum { CONT_SPLU_UMFPACK = 0, CONT_SPLU_BAND = 1, CONT_SPLU_BAND_BORDERED = 2 };
/* CONT_SPLU_* of the last factorisation; -1 if none.  (Diagnostics and
 * tests: the caller never needs it.) */
int cont_splu_path(const cont_splu *lu);

/* UMFPACK's pivot-ratio estimate of the last factorisation (0 if none;
 * banded path: see above). */
double cont_splu_rcond(const cont_splu *lu);
/* det A = mantissa * 10^exponent of the last factorisation (1 <= |mantissa|
 * < 10, or mantissa = 0 for an exactly singular matrix); also available after
 * a factor that returned CONT_ESING.  The sign is what branch-point tests on
 * bordered matrices need.  CONT_EINVAL if nothing was factored. */
int cont_splu_det(const cont_splu *lu, double *mantissa, double *exponent);

/* ---- sparse eigenvalues (ARPACK dnaupd/dneupd, shift-invert) ------------ */
/* Thread safety: the cont_ code keeps no global state, but the reference
 * ARPACK (arpack-ng) keeps SAVEd variables inside dnaupd/dneupd, so two
 * cont_eigs_shift_invert calls must not run at the same time in one process.
 * The CSC and LU parts above carry no such restriction. */
typedef struct {
  int ncv;         /* Lanczos/Arnoldi basis size; 0 = min(n, max(2 nev + 1, 20)) */
  int maxiter;     /* Arnoldi restarts; default 1000 */
  double tol;      /* ARPACK relative tolerance; default 1e-12 */
  unsigned seed;   /* starting vector seed (deterministic); default 1 */
  int refine_steps; /* iterative refinement per LU solve inside the Arnoldi
                       loop (cont_splu_params.refine_steps); default 0 */
  int band_max;     /* band path of that LU (cont_splu_params.band_max);
                       default 32, 0 = UMFPACK */
} cont_eigs_params;

void cont_eigs_params_default(cont_eigs_params *p);

typedef struct cont_eigs cont_eigs;

/* Workspace for problems of size n asking for nev eigenvalues.  NULL on bad
 * input: n >= 3 and 1 <= nev <= n - 2 (ARPACK), ncv = 0 or
 * nev + 2 <= ncv <= n, maxiter >= 1, tol >= 0 (0 = machine precision).
 * p = NULL means the defaults. */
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
/* More on the call above: A need not store its diagonal (the shifted copy
 * A - sigma I is assembled inside w, reallocated only when A's pattern
 * grows).  The starting vector is drawn from p->seed afresh on each call, so
 * equal input gives bit-identical output.  If the nev-th value is one half
 * of a complex pair, its conjugate (also an eigenvalue) is not listed.
 * Status: CONT_EINVAL (bad arguments, A->n != n, non-finite sigma or entry),
 * CONT_ESING if A - sigma I is numerically singular (sigma is an eigenvalue:
 * move it), CONT_EARPACK (ARPACK error or fewer than nev converged),
 * CONT_ENOMEM / CONT_ESPARSE from the LU. */

#ifdef __cplusplus
}
#endif
#endif
