/* cont_po_sparse.c -- the collocation Jacobian in compressed sparse column
 * form (the tracer's sparse path, cont_curve.h DH_sparse), for the branch's
 * scaled unknowns y = (c U, T, p_k [, p_k2]).
 *
 * Column pattern (rows increasing): a nodal column (node k, component c)
 * holds the collocation rows of the one or two intervals that share node k
 * (n m rows each), the closure row of component c when k is the first or
 * the last node, the phase row, and the event row in two-parameter mode;
 * the T column and the p_k column (two-parameter mode) hold all collocation
 * rows and the event row.  The last free parameter is the dense column b.
 * The pattern depends only on (n, N, m, nfree), so UMFPACK's symbolic
 * analysis is done once. */
#include <math.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_po_impl.h"

/* f, J and f_p (for each free parameter) at every collocation point. */
static int colloc_values(cont_po *w, const double *u, const double *p, int nfree,
                         const int *kfree) {
  int n = w->n, m = w->m, st;
  for (int j = 0; j < w->N; j++)
    for (int i = 0; i < m; i++) {
      int q = j * m + i;
      double *x = w->x;
      for (int r = 0; r < n; r++) x[r] = 0.0;
      for (int l = 0; l <= m; l++)
        for (int r = 0; r < n; r++) x[r] += w->L[i + m * l] * u[n * (j * m + l) + r];
      if ((st = cont_eval_f(w->E, x, p, w->fall + (size_t)n * q))) return st;
      if ((st = cont_eval_jac(w->E, x, p, w->Jall + (size_t)n * n * q))) return st;
      for (int f = 0; f < nfree; f++)
        if ((st = cont_eval_fp(w->E, x, p, kfree[f], w->fpall + (size_t)n * (2 * q + f))))
          return st;
    }
  return CONT_SUCCESS;
}

/* The (interval, local node) pairs of node k, in row order; returns count. */
static int node_intervals(const cont_po *w, int k, int *jj, int *ll) {
  int m = w->m, N = w->N;
  if (k == 0) return jj[0] = 0, ll[0] = 0, 1;
  if (k == N * m) return jj[0] = N - 1, ll[0] = m, 1;
  if (k % m == 0) return jj[0] = k / m - 1, ll[0] = m, jj[1] = k / m, ll[1] = 0, 2;
  return jj[0] = k / m, ll[0] = k % m, 1;
}

/* Nodal column (k, c) from position pos; returns the new position. */
static int nodal_column(const cont_po *w, int k, int c, double T, double scale, int ev,
                        cont_csc *A, int pos) {
  int n = w->n, m = w->m, jj[2], ll[2], cnt = node_intervals(w, k, jj, ll);
  for (int q = 0; q < cnt; q++) {
    int j = jj[q], l = ll[q];
    double h = w->mesh[j + 1] - w->mesh[j];
    for (int i = 0; i < m; i++) {
      const double *J = w->Jall + (size_t)n * n * (j * m + i);
      double d = w->D[i + m * l] / h, a = T * w->L[i + m * l];
      for (int r = 0; r < n; r++, pos++) {
        A->rowind[pos] = n * (j * m + i) + r;
        A->val[pos] = ((r == c ? d : 0.0) - a * J[r + n * c]) * scale;
      }
    }
  }
  if (k == 0 || k == w->N * m) {
    A->rowind[pos] = n * w->N * m + c;
    A->val[pos++] = (k == 0 ? -1.0 : 1.0) * scale;
  }
  A->rowind[pos] = w->nu;
  A->val[pos++] = w->nodew[k] * w->dref[n * k + c] * scale;
  if (ev) A->rowind[pos] = w->neq, A->val[pos++] = 0.0; /* filled by the caller */
  return pos;
}

/* A dense collocation column (values v(q, r) over all points) + event row. */
static int dense_column(const cont_po *w, const double *v, int stride, double fac, int ev,
                        cont_csc *A, int pos) {
  int n = w->n, nc = w->N * w->m;
  for (int q = 0; q < nc; q++)
    for (int r = 0; r < n; r++, pos++) {
      A->rowind[pos] = n * q + r;
      A->val[pos] = fac * v[(size_t)stride * q + r];
    }
  if (ev) A->rowind[pos] = w->neq, A->val[pos++] = 0.0;
  return pos;
}

int cont_po_sys_nnz(const cont_po *w, int nfree) {
  int n = w->n, m = w->m, N = w->N, ev = nfree == 2, nc = N * m;
  int nodal = n * (n * m * (nc + 1 + (N - 1)) + 2 + (nc + 1) * (1 + ev));
  return nodal + nfree * (n * nc + ev);
}

int cont_po_sys_jacobian_csc(cont_po *w, const double *u, double T, const double *p,
                             int nfree, const int *kfree, double scale, cont_csc *A,
                             double *bcol) {
  int n = w->n, st, pos = 0, ev = nfree == 2, col = 0, neq = w->neq;
  if ((st = colloc_values(w, u, p, nfree, kfree))) return st;
  for (int k = 0; k < w->N * w->m + 1; k++)
    for (int c = 0; c < n; c++, col++) {
      A->colptr[col] = pos;
      pos = nodal_column(w, k, c, T, 1.0 / scale, ev, A, pos);
    }
  A->colptr[col++] = pos;
  pos = dense_column(w, w->fall, n, -1.0, ev, A, pos); /* T */
  if (ev) {
    A->colptr[col++] = pos;
    pos = dense_column(w, w->fpall, 2 * n, -T, ev, A, pos); /* p_k */
  }
  A->colptr[col] = pos;
  /* b: the last free parameter, dense */
  memset(bcol, 0, sizeof(double) * (size_t)(neq + ev));
  const double *fpl = w->fpall + (nfree - 1) * n;
  for (int q = 0; q < w->N * w->m; q++)
    for (int r = 0; r < n; r++) bcol[n * q + r] = -T * fpl[(size_t)2 * n * q + r];
  return CONT_SUCCESS;
}
