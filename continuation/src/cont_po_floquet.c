/* cont_po_floquet.c -- Floquet multipliers by condensation of the collocation
 * system, and mesh adaptation (cont/cont_po.h). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_po_impl.h"

/* Transfer matrix of interval j: the collocation equations of v' = T J v,
 *   sum_{l=1}^m (D_il/h - T L_il J_i) v_l = -(D_i0/h - T L_i0 J_i) v_0,
 * solved for v_1..v_m with v_0 = I; the last block is v_m = M_j v_0. */
static int interval_transfer(cont_po *w, int j) {
  int n = w->n, m = w->m, mn = m * n, st;
  double h = w->mesh[j + 1] - w->mesh[j];
  for (int i = 0; i < m; i++) {
    for (int r = 0; r < n; r++) w->x[r] = 0.0;
    for (int l = 0; l <= m; l++)
      for (int r = 0; r < n; r++) w->x[r] += w->L[i + m * l] * w->u[n * (j * m + l) + r];
    if ((st = cont_eval_jac(w->E, w->x, w->p, w->J))) return st;
    for (int l = 0; l <= m; l++) {
      double d = w->D[i + m * l] / h, a = w->T * w->L[i + m * l];
      for (int c = 0; c < n; c++)
        for (int r = 0; r < n; r++) {
          double v = (r == c ? d : 0.0) - a * w->J[r + n * c];
          if (l == 0) w->rhs[n * i + r + (size_t)mn * c] = -v;
          else w->blk[n * i + r + (size_t)mn * (n * (l - 1) + c)] = v;
        }
    }
  }
  if ((st = cont_dense_lu(mn, w->blk, w->ipiv))) return st;
  if ((st = cont_dense_lu_solve(mn, w->blk, w->ipiv, 0, n, w->rhs))) return st;
  for (int c = 0; c < n; c++)
    for (int r = 0; r < n; r++) w->Mj[r + n * c] = w->rhs[n * (m - 1) + r + (size_t)mn * c];
  return CONT_SUCCESS;
}

/* Orthonormalise the columns of Z in place (modified Gram-Schmidt, applied
 * twice so that Q stays orthonormal to rounding whatever the column scales);
 * rd receives the diagonal of R.  Returns 1 if a column vanishes. */
static int orthonormalise(int n, double *Z, double *rd) {
  for (int k = 0; k < n; k++) {
    double *z = Z + (size_t)n * k;
    for (int pass = 0; pass < 2; pass++)
      for (int i = 0; i < k; i++) {
        double d = cont_dot(n, Z + (size_t)n * i, z);
        for (int r = 0; r < n; r++) z[r] -= d * Z[(size_t)n * i + r];
      }
    double nz = cont_norm2(n, z);
    if (!(nz > 0.0) || !isfinite(nz)) return 1;
    rd[k] = nz;
    for (int r = 0; r < n; r++) z[r] /= nz;
  }
  return 0;
}

/* One sweep of periodic orthogonal iteration over the transfer matrices:
 * M_j Q_j = Q_{j+1} R_j for j = 0..N-1, from Q_0 = Qa; Q_N is left in Qa,
 * Q_0 in Qb, and rlog[k] = sum_j log R_j[k][k]. */
static int product_sweep(cont_po *w) {
  int n = w->n;
  size_t nn = (size_t)n * n;
  memcpy(w->Qb, w->Qa, sizeof(double) * nn);
  for (int k = 0; k < n; k++) w->rlog[k] = 0.0;
  for (int j = 0; j < w->N; j++) {
    cont_po_matmul(n, w->Mall + nn * j, w->Qa, w->Mtmp);
    if (orthonormalise(n, w->Mtmp, w->x)) return 1;
    for (int k = 0; k < n; k++) w->rlog[k] += log(w->x[k]);
    memcpy(w->Qa, w->Mtmp, sizeof(double) * nn);
  }
  return 0;
}

/* Real multipliers as eigenvalues of the product M_{N-1} ... M_0 without
 * forming it (periodic Schur form by periodic orthogonal iteration): once
 * Q_N = Q_0 up to column signs s_k, Q_0^T M Q_0 is upper triangular with
 * diagonal s_k prod_j R_j[k][k], each factor computed from a well-
 * conditioned QR, so a multiplier 1 next to one of exp(lambda T) keeps its
 * relative accuracy.  Returns 0 when converged (distinct moduli, all real),
 * 1 otherwise (complex pairs, equal moduli). */
static int product_multipliers(cont_po *w, double *re, double *im) {
  int n = w->n;
  enum { MAX_SWEEPS = 200 };
  for (int k = 0; k < n * n; k++) w->Qa[k] = (k % (n + 1)) == 0 ? 1.0 : 0.0;
  for (int sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    if (product_sweep(w)) return 1;
    double gap = 0.0;
    for (int k = 0; k < n; k++) {
      double c = cont_dot(n, w->Qa + (size_t)n * k, w->Qb + (size_t)n * k);
      gap = fmax(gap, 1.0 - fabs(c));
      re[k] = (c < 0 ? -1.0 : 1.0) * exp(w->rlog[k]), im[k] = 0.0;
    }
    if (gap < 1e-15) return 0;
  }
  return 1;
}

int cont_po_floquet(cont_po *w, double *re, double *im, int *itriv,
                    double *M) {
  if (!w || !re || !im) return CONT_EINVAL;
  int n = w->n, st;
  size_t nn = (size_t)n * n;
  for (size_t k = 0; k < nn; k++) w->Mprod[k] = (k % (n + 1)) == 0 ? 1.0 : 0.0;
  for (int j = 0; j < w->N; j++) {
    if ((st = interval_transfer(w, j))) return st;
    memcpy(w->Mall + nn * j, w->Mj, sizeof(double) * nn);
    cont_po_matmul(n, w->Mj, w->Mprod, w->Mtmp);
    memcpy(w->Mprod, w->Mtmp, sizeof(double) * nn);
  }
  if (M) memcpy(M, w->Mprod, sizeof(double) * nn);
  double norm_M = cont_norm_inf((int)nn, w->Mprod); /* largest entry */
  if ((st = cont_eig_dense(w->eig, w->Mprod, re, im))) return st;
  /* dgeev is backward stable: each multiplier carries an absolute error of
   * order eps ||M||; recompute from the factors when that is not small
   * against the smallest one (and all are real). */
  int real = 1;
  double mu_min = INFINITY;
  for (int k = 0; k < n; k++) real &= (im[k] == 0.0), mu_min = fmin(mu_min, fabs(re[k]));
  if (real && DBL_EPSILON * norm_M > 1e-12 * mu_min && product_multipliers(w, re, im))
    if ((st = cont_eig_dense(w->eig, w->Mprod, re, im))) return st;
  int it = cont_po_trivial_index(n, re, im);
  w->floq_err = hypot(re[it] - 1.0, im[it]);
  if (itriv) *itriv = it;
  return CONT_SUCCESS;
}

double cont_po_floquet_error(const cont_po *w) { return w ? w->floq_err : NAN; }

/* The real multiplier nearest 1 (any multiplier if none is real). */
int cont_po_trivial_index(int n, const double *re, const double *im) {
  int best = 0, real_found = 0;
  double dbest = INFINITY;
  for (int pass = 0; pass < 2 && !real_found; pass++)
    for (int k = 0; k < n; k++) {
      int real = fabs(im[k]) <= 1e-9 * fmax(1.0, fabs(re[k]));
      if (pass == 0 && !real) continue;
      double d = hypot(re[k] - 1.0, im[k]);
      if (d < dbest) dbest = d, best = k, real_found = (pass == 0);
    }
  return best;
}

/* m-th derivative of the orbit on interval j, component r (constant). */
static double mth_derivative(const cont_po *w, const double *u, const double *mesh,
                             int j, int r) {
  double h = mesh[j + 1] - mesh[j], s = 0.0;
  for (int l = 0; l <= w->m; l++) s += w->lead[l] * u[w->n * (j * w->m + l) + r];
  return s / pow(h, w->m);
}

/* Density rho_j = sum_r |x_r^{(m+1)}|^{1/(m+1)} on interval j, the (m+1)-th
 * derivative from the jumps of the m-th at the interval's two ends (the
 * orbit is periodic, so the mesh wraps around); floored at 1e-3 of its
 * maximum so that no interval grows without bound where x is a polynomial
 * of degree <= m. */
static void mesh_density(cont_po *w, const double *u, const double *mesh) {
  int N = w->N, n = w->n;
  double rmax = 0.0;
  for (int j = 0; j < N; j++) {
    int jm = (j + N - 1) % N, jp = (j + 1) % N;
    double hj = mesh[j + 1] - mesh[j], hm = mesh[jm + 1] - mesh[jm];
    double hp = mesh[jp + 1] - mesh[jp], s = 0.0;
    for (int r = 0; r < n; r++) {
      double a = mth_derivative(w, u, mesh, j, r);
      double dl = fabs(a - mth_derivative(w, u, mesh, jm, r)) / (0.5 * (hj + hm));
      double dr = fabs(mth_derivative(w, u, mesh, jp, r) - a) / (0.5 * (hj + hp));
      s += pow(0.5 * (dl + dr), 1.0 / (w->m + 1));
    }
    w->rho[j] = s;
    rmax = fmax(rmax, s);
  }
  for (int j = 0; j < N; j++) w->rho[j] = fmax(w->rho[j], 1e-3 * rmax + 1e-300);
}

void cont_po_sys_adapted_mesh(cont_po *w, const double *u, double *mesh_new) {
  int N = w->N;
  const double *mesh = w->mesh;
  mesh_density(w, u, mesh);
  w->cum[0] = 0.0;
  for (int j = 0; j < N; j++) w->cum[j + 1] = w->cum[j] + w->rho[j] * (mesh[j + 1] - mesh[j]);
  int j = 0;
  mesh_new[0] = 0.0;
  for (int k = 1; k < N; k++) {
    double target = w->cum[N] * k / N;
    while (j < N - 1 && w->cum[j + 1] <= target) j++;
    mesh_new[k] = mesh[j] + (target - w->cum[j]) / w->rho[j];
  }
  mesh_new[N] = 1.0;
}

static int remesh(cont_po *w, const double *mesh_new) {
  memcpy(w->mesh_old, w->mesh, sizeof(double) * (size_t)(w->N + 1));
  memcpy(w->u_old, w->u, sizeof(double) * (size_t)w->nu);
  memcpy(w->mesh, mesh_new, sizeof(double) * (size_t)(w->N + 1));
  cont_po_sys_interp(w, w->mesh_old, w->u_old, w->mesh, w->u);
  cont_po_sys_node_weights(w);
  return cont_po_sys_set_ref(w, w->u, w->p);
}

int cont_po_adapt(cont_po *w) {
  if (!w) return CONT_EINVAL;
  cont_po_sys_adapted_mesh(w, w->u, w->mesh_new);
  return remesh(w, w->mesh_new);
}

int cont_po_set_mesh(cont_po *w, const double *mesh) {
  if (!w || !mesh || mesh[0] != 0.0 || mesh[w->N] != 1.0) return CONT_EINVAL;
  for (int j = 0; j < w->N; j++)
    if (!(mesh[j + 1] > mesh[j])) return CONT_EINVAL;
  memcpy(w->mesh_new, mesh, sizeof(double) * (size_t)(w->N + 1));
  return remesh(w, w->mesh_new);
}
