/* cont_csc.c -- compressed sparse column matrices: construction from
 * triplets, validation, products, dense copies and bordered assembly.
 * See cont/cont_sparse.h for the contract. */
#include <stdlib.h>
#include <string.h>

#include "cont/cont_sparse.h"
#include "cont/cont_status.h"

cont_csc *cont_csc_alloc(int n, int nnz) {
  if (n < 1 || nnz < 0) return NULL;
  cont_csc *A = malloc(sizeof *A);
  if (!A) return NULL;
  A->n = n;
  A->nnz = nnz;
  /* calloc: an all-zero colptr is a valid empty pattern. */
  A->colptr = calloc((size_t)n + 1, sizeof *A->colptr);
  /* At least one slot so that nnz = 0 never hands out a NULL array. */
  A->rowind = malloc((size_t)(nnz > 0 ? nnz : 1) * sizeof *A->rowind);
  A->val = malloc((size_t)(nnz > 0 ? nnz : 1) * sizeof *A->val);
  if (!A->colptr || !A->rowind || !A->val) {
    cont_csc_free(A);
    return NULL;
  }
  return A;
}

void cont_csc_free(cont_csc *A) {
  if (!A) return;
  free(A->colptr);
  free(A->rowind);
  free(A->val);
  free(A);
}

int cont_csc_check(const cont_csc *A) {
  if (!A || A->n < 1 || A->nnz < 0 || !A->colptr || !A->rowind || !A->val)
    return CONT_EINVAL;
  if (A->colptr[0] != 0 || A->colptr[A->n] > A->nnz) return CONT_EINVAL;
  for (int j = 0; j < A->n; j++) {
    if (A->colptr[j + 1] < A->colptr[j]) return CONT_EINVAL;
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
      int i = A->rowind[p];
      if (i < 0 || i >= A->n) return CONT_EINVAL;
      /* Strictly increasing: sorted and free of duplicates. */
      if (p > A->colptr[j] && i <= A->rowind[p - 1]) return CONT_EINVAL;
    }
  }
  return CONT_SUCCESS;
}

/* Stable counting sort of the triplet indices by key[] in [0, n):
 * start[] (n + 1 ints) receives the bucket starts, out[] the permutation,
 * taking the triplets in the order given by in[] (NULL = 0, 1, 2, ...). */
static void bucket_sort(int n, int ntrip, const int *key, const int *in,
                        int *start, int *out) {
  memset(start, 0, ((size_t)n + 1) * sizeof *start);
  for (int t = 0; t < ntrip; t++) start[key[t] + 1]++;
  for (int j = 0; j < n; j++) start[j + 1] += start[j];
  /* start[j] now moves forward as bucket j fills; restore afterwards. */
  for (int s = 0; s < ntrip; s++) {
    int t = in ? in[s] : s;
    out[start[key[t]]++] = t;
  }
  for (int j = n; j > 0; j--) start[j] = start[j - 1];
  start[0] = 0;
}

cont_csc *cont_csc_from_triplets(int n, int ntrip, const int *row,
                                 const int *col, const double *val) {
  if (n < 1 || ntrip < 0) return NULL;
  if (ntrip > 0 && (!row || !col || !val)) return NULL;
  for (int t = 0; t < ntrip; t++)
    if (row[t] < 0 || row[t] >= n || col[t] < 0 || col[t] >= n) return NULL;

  cont_csc *A = cont_csc_alloc(n, ntrip);
  int *start = malloc(((size_t)n + 1) * sizeof *start);
  int *by_row = malloc((size_t)(ntrip > 0 ? ntrip : 1) * sizeof *by_row);
  int *by_col = malloc((size_t)(ntrip > 0 ? ntrip : 1) * sizeof *by_col);
  if (!A || !start || !by_row || !by_col) {
    cont_csc_free(A);
    A = NULL;
    goto done;
  }
  /* Sorting by row, then stably by column, leaves every column's rows
   * ascending with duplicates adjacent (two passes, O(n + ntrip)). */
  bucket_sort(n, ntrip, row, NULL, start, by_row);
  bucket_sort(n, ntrip, col, by_row, start, by_col);

  int used = 0;
  for (int j = 0; j < n; j++) {
    A->colptr[j] = used;
    for (int s = start[j]; s < start[j + 1]; s++) {
      int t = by_col[s];
      if (used > A->colptr[j] && A->rowind[used - 1] == row[t]) {
        A->val[used - 1] += val[t]; /* duplicate: summed */
      } else {
        A->rowind[used] = row[t];
        A->val[used] = val[t];
        used++;
      }
    }
  }
  A->colptr[n] = used;
  A->nnz = used;
done:
  free(start);
  free(by_row);
  free(by_col);
  return A;
}

void cont_csc_matvec(const cont_csc *A, const double *x, double *y) {
  for (int i = 0; i < A->n; i++) y[i] = 0.0;
  for (int j = 0; j < A->n; j++) {
    double xj = x[j];
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
      y[A->rowind[p]] += A->val[p] * xj;
  }
}

void cont_csc_to_dense(const cont_csc *A, double *dense) {
  size_t n = (size_t)A->n;
  memset(dense, 0, n * n * sizeof *dense);
  for (int j = 0; j < A->n; j++)
    for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
      dense[(size_t)A->rowind[p] + (size_t)j * n] += A->val[p];
}

/* Entries of [A B; C^T D]: A's, plus dense borders of n k (B), k n (C^T)
 * and k k (D) entries.  Explicit zeros in the borders are kept so that the
 * pattern never depends on the values. */
static long border_nnz(const cont_csc *A, int k) {
  return (long)A->colptr[A->n] + 2L * A->n * k + (long)k * k;
}

int cont_csc_border(const cont_csc *A, int k, const double *B,
                    const double *C, const double *D, cont_csc **out) {
  if (!out || cont_csc_check(A) != CONT_SUCCESS || k < 0) return CONT_EINVAL;
  if (k > 0 && (!B || !C || !D)) return CONT_EINVAL;
  int n = A->n, m = n + k;
  long need = border_nnz(A, k);
  if (need > 2147483647L) return CONT_EINVAL; /* int indices */

  cont_csc *M = *out;
  if (M && (M->n != m || M->nnz < need)) {
    /* Size or A's pattern grew: the only case that reallocates. */
    cont_csc_free(M);
    M = *out = NULL;
  }
  if (!M) {
    M = cont_csc_alloc(m, (int)need);
    if (!M) return CONT_ENOMEM;
    *out = M;
  }

  /* The pattern is rewritten every call (O(nnz), no allocation): a caller
   * whose A keeps its pattern gets an identical pattern back, which is what
   * lets cont_splu_factor skip the symbolic analysis. */
  int p = 0;
  for (int j = 0; j < n; j++) {
    M->colptr[j] = p;
    for (int q = A->colptr[j]; q < A->colptr[j + 1]; q++) {
      M->rowind[p] = A->rowind[q];
      M->val[p++] = A->val[q];
    }
    for (int i = 0; i < k; i++) { /* row n+i of column j is C^T(i, j) */
      M->rowind[p] = n + i;
      M->val[p++] = C[(size_t)j + (size_t)i * n];
    }
  }
  for (int i = 0; i < k; i++) { /* column n+i: B(:, i) over D(:, i) */
    M->colptr[n + i] = p;
    for (int r = 0; r < n; r++) {
      M->rowind[p] = r;
      M->val[p++] = B[(size_t)r + (size_t)i * n];
    }
    for (int r = 0; r < k; r++) {
      M->rowind[p] = n + r;
      M->val[p++] = D[(size_t)r + (size_t)i * k];
    }
  }
  M->colptr[m] = p;
  return CONT_SUCCESS;
}
