/* cont_po_colloc.c -- the collocation workspace: allocation, the defining
 * system G(U, T, p) and its Jacobian, Newton at fixed parameters
 * (cont/cont_po.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_po_impl.h"

void cont_po_params_default(cont_po_params *par) {
  par->ntst = 40;
  par->ncol = 4;
  par->chebyshev = 0;
  par->newton_maxit = 20;
  par->tol_res = 1e-10;
  par->tol_step = 1e-10;
}

/* Quadrature weight of each node for int_0^1 g(s) ds, g the interpolant:
 * h_j int_0^1 ell_l, the basis integrals by the m Gauss points (exact). */
void cont_po_sys_node_weights(cont_po *w) {
  int N = w->N, m = w->m;
  memset(w->nodew, 0, sizeof(double) * (size_t)(N * m + 1));
  for (int j = 0; j < N; j++) {
    double h = w->mesh[j + 1] - w->mesh[j];
    for (int l = 0; l <= m; l++)
      for (int i = 0; i < m; i++)
        w->nodew[j * m + l] += h * w->gw[i] * w->L[i + m * l];
  }
}

static void basis_setup(cont_po *w) {
  int m = w->m;
  for (int l = 0; l <= m; l++)
    w->c[l] = w->par.chebyshev ? 0.5 * (1.0 - cos(CONT_PO_PI * l / m)) : (double)l / m;
  cont_po_gauss(m, w->z, w->gw);
  double val[8], der[8];
  for (int i = 0; i < m; i++) {
    cont_po_lagrange(m, w->c, w->z[i], val);
    cont_po_lagrange_deriv(m, w->c, w->z[i], der);
    for (int l = 0; l <= m; l++) w->L[i + m * l] = val[l], w->D[i + m * l] = der[l];
  }
  double fact = 1.0;
  for (int k = 2; k <= m; k++) fact *= k;
  for (int l = 0; l <= m; l++) {
    double d = 1.0;
    for (int k = 0; k <= m; k++)
      if (k != l) d *= w->c[l] - w->c[k];
    w->lead[l] = fact / d;
  }
  for (int j = 0; j <= w->N; j++) w->mesh[j] = (double)j / w->N;
  cont_po_sys_node_weights(w);
}

static int check_params(const cont_po_params *p) {
  return p->ntst >= 2 && p->ncol >= 1 && p->ncol <= 7 && p->newton_maxit >= 1 &&
         p->tol_res > 0 && p->tol_step > 0 && (p->chebyshev == 0 || p->chebyshev == 1);
}

cont_po *cont_po_alloc(cont_eval *E, const cont_po_params *par) {
  if (!E) return NULL;
  cont_po_params pd;
  cont_po_params_default(&pd);
  if (par) pd = *par;
  if (!check_params(&pd)) return NULL;
  cont_po *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  const cont_problem *P = cont_eval_problem(E);
  w->E = E, w->par = pd, w->n = P->n, w->np = P->np, w->N = pd.ntst, w->m = pd.ncol;
  int n = w->n, N = w->N, m = w->m;
  w->nu = n * (N * m + 1);
  w->neq = w->nu + 1;
  size_t ne = (size_t)w->neq + 1, nn = (size_t)n * n, mn = (size_t)m * n;
  w->mesh = calloc(N + 1, sizeof(double)), w->mesh_old = calloc(N + 1, sizeof(double));
  w->mesh_new = calloc(N + 1, sizeof(double));
  w->c = calloc(m + 1, sizeof(double)), w->z = calloc(m, sizeof(double));
  w->gw = calloc(m, sizeof(double)), w->lead = calloc(m + 1, sizeof(double));
  w->L = calloc((size_t)m * (m + 1), sizeof(double));
  w->D = calloc((size_t)m * (m + 1), sizeof(double));
  w->nodew = calloc(N * m + 1, sizeof(double));
  w->u = calloc(w->nu, sizeof(double)), w->uref = calloc(w->nu, sizeof(double));
  w->dref = calloc(w->nu, sizeof(double)), w->u_old = calloc(w->nu, sizeof(double));
  w->p = calloc(w->np, sizeof(double)), w->shift = calloc(n, sizeof(double));
  w->A = calloc(ne * (ne + 2), sizeof(double)), w->ipiv = calloc(ne, sizeof(int));
  w->G = calloc(ne, sizeof(double)), w->dx = calloc(ne, sizeof(double));
  w->x = calloc(n, sizeof(double)), w->fx = calloc(n, sizeof(double));
  w->J = calloc(nn, sizeof(double)), w->fp = calloc(n, sizeof(double));
  w->blk = calloc(mn * mn, sizeof(double)), w->rhs = calloc(mn * n, sizeof(double));
  w->Mj = calloc(nn, sizeof(double)), w->Mprod = calloc(nn, sizeof(double));
  w->Mtmp = calloc(nn, sizeof(double));
  w->Mall = calloc((size_t)N * nn, sizeof(double));
  w->Qa = calloc(nn, sizeof(double)), w->Qb = calloc(nn, sizeof(double));
  w->rlog = calloc(n, sizeof(double));
  w->rho = calloc(N + 1, sizeof(double)), w->cum = calloc(N + 1, sizeof(double));
  w->fall = calloc((size_t)N * m * n, sizeof(double));
  w->Jall = calloc((size_t)N * m * nn, sizeof(double));
  w->fpall = calloc((size_t)N * m * n * 2, sizeof(double));
  w->eig = cont_eig_alloc(n, 0);
  if (!w->mesh || !w->mesh_old || !w->mesh_new || !w->c || !w->z || !w->gw || !w->lead || !w->L ||
      !w->D || !w->nodew || !w->u || !w->uref || !w->dref || !w->u_old || !w->p ||
      !w->shift || !w->A || !w->ipiv || !w->G || !w->dx || !w->x || !w->fx ||
      !w->J || !w->fp || !w->blk || !w->rhs || !w->Mj || !w->Mprod || !w->Mtmp ||
      !w->Mall || !w->Qa || !w->Qb || !w->rlog ||
      !w->rho || !w->cum || !w->fall || !w->Jall || !w->fpall || !w->eig) {
    cont_po_free(w);
    return NULL;
  }
  basis_setup(w);
  w->floq_err = NAN;
  return w;
}

void cont_po_free(cont_po *w) {
  if (!w) return;
  double *bufs[] = {w->mesh, w->mesh_old, w->mesh_new, w->c, w->z, w->gw, w->lead, w->L, w->D,
                    w->nodew, w->u, w->uref, w->dref, w->u_old, w->p, w->shift,
                    w->A, w->G, w->dx, w->x, w->fx, w->J, w->fp, w->blk, w->rhs,
                    w->Mj, w->Mprod, w->Mtmp, w->Mall, w->Qa, w->Qb, w->rlog, w->rho, w->cum, w->fall, w->Jall,
                    w->fpall};
  for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
  free(w->ipiv);
  cont_eig_free(w->eig);
  free(w);
}

int cont_po_set_shift(cont_po *w, const double *shift) {
  if (!w) return CONT_EINVAL;
  for (int r = 0; r < w->n; r++) {
    if (shift && !isfinite(shift[r])) return CONT_EINVAL;
    w->shift[r] = shift ? shift[r] : 0.0;
  }
  return CONT_SUCCESS;
}

int cont_po_sys_set_ref(cont_po *w, const double *u, const double *p) {
  int st;
  if (u != w->uref) memcpy(w->uref, u, sizeof(double) * (size_t)w->nu);
  for (int k = 0; k < w->N * w->m + 1; k++)
    if ((st = cont_eval_f(w->E, u + w->n * k, p, w->dref + w->n * k))) return st;
  return CONT_SUCCESS;
}

int cont_po_init(cont_po *w, cont_po_guess_fn guess, void *user, double T0,
                 const double *p) {
  if (!w || !guess || !p || !(T0 > 0) || !isfinite(T0)) return CONT_EINVAL;
  memcpy(w->p, p, sizeof(double) * (size_t)w->np);
  for (int j = 0; j <= w->N; j++) w->mesh[j] = (double)j / w->N;
  cont_po_sys_node_weights(w);
  for (int j = 0; j < w->N; j++)
    for (int l = 0; l < w->m; l++) {
      double s = w->mesh[j] + w->c[l] * (w->mesh[j + 1] - w->mesh[j]);
      if (guess(s, w->u + w->n * (j * w->m + l), user)) return CONT_ECALLBACK;
    }
  if (guess(1.0, w->u + w->n * w->N * w->m, user)) return CONT_ECALLBACK;
  w->T = T0;
  return cont_po_sys_set_ref(w, w->u, w->p);
}

typedef struct {
  int n;
  const double *x0, *qr, *qi;
  double eps;
} hopf_guess;

static int hopf_mode(double s, double *x, void *user) {
  const hopf_guess *g = user;
  double c = cos(2 * CONT_PO_PI * s), sn = sin(2 * CONT_PO_PI * s);
  for (int r = 0; r < g->n; r++) x[r] = g->x0[r] + g->eps * (g->qr[r] * c - g->qi[r] * sn);
  return 0;
}

int cont_po_init_hopf(cont_po *w, const double *x0, const double *p,
                      const double *qr, const double *qi, double omega,
                      double eps) {
  if (!w || !x0 || !qr || !qi || !(omega > 0)) return CONT_EINVAL;
  hopf_guess g = {w->n, x0, qr, qi, eps};
  return cont_po_init(w, hopf_mode, &g, 2 * CONT_PO_PI / omega, p);
}

/* x_j(z_i) = sum_l ell_l(z_i) u_{j,l} -> w->x. */
static void colloc_point(cont_po *w, const double *u, int j, int i) {
  int n = w->n, m = w->m;
  for (int r = 0; r < n; r++) w->x[r] = 0.0;
  for (int l = 0; l <= m; l++) {
    const double *ul = u + n * (j * m + l);
    double a = w->L[i + m * l];
    for (int r = 0; r < n; r++) w->x[r] += a * ul[r];
  }
}

int cont_po_sys_residual(cont_po *w, const double *u, double T,
                         const double *p, double *G) {
  int n = w->n, m = w->m, N = w->N, st;
  for (int j = 0; j < N; j++) {
    double h = w->mesh[j + 1] - w->mesh[j];
    for (int i = 0; i < m; i++) {
      colloc_point(w, u, j, i);
      if ((st = cont_eval_f(w->E, w->x, p, w->fx))) return st;
      double *g = G + n * (j * m + i);
      for (int r = 0; r < n; r++) g[r] = -T * w->fx[r];
      for (int l = 0; l <= m; l++)
        for (int r = 0; r < n; r++) g[r] += w->D[i + m * l] / h * u[n * (j * m + l) + r];
    }
  }
  double *gc = G + n * N * m, ph = 0.0;
  for (int r = 0; r < n; r++) gc[r] = u[n * N * m + r] - u[r] - w->shift[r];
  for (int k = 0; k < N * m + 1; k++)
    for (int r = 0; r < n; r++)
      ph += w->nodew[k] * (u[n * k + r] - w->uref[n * k + r]) * w->dref[n * k + r];
  G[w->nu] = ph;
  return CONT_SUCCESS;
}

/* Collocation rows of interval j, Gauss point i: D/h I - T ell J at the U
 * columns, -f at T, -T f_p at the free parameters. */
static int colloc_rows(cont_po *w, const double *u, double T, const double *p,
                       int j, int i, int nfree, const int *kfree, double *DH,
                       int ld) {
  int n = w->n, m = w->m, st, row0 = n * (j * m + i);
  double h = w->mesh[j + 1] - w->mesh[j];
  colloc_point(w, u, j, i);
  if ((st = cont_eval_jac(w->E, w->x, p, w->J))) return st;
  if ((st = cont_eval_f(w->E, w->x, p, w->fx))) return st;
  for (int l = 0; l <= m; l++) {
    int col0 = n * (j * m + l);
    double d = w->D[i + m * l] / h, a = T * w->L[i + m * l];
    for (int c = 0; c < n; c++)
      for (int r = 0; r < n; r++)
        DH[row0 + r + (size_t)ld * (col0 + c)] =
            (r == c ? d : 0.0) - a * w->J[r + n * c];
  }
  for (int r = 0; r < n; r++) DH[row0 + r + (size_t)ld * w->nu] = -w->fx[r];
  for (int f = 0; f < nfree; f++) {
    if ((st = cont_eval_fp(w->E, w->x, p, kfree[f], w->fp))) return st;
    for (int r = 0; r < n; r++)
      DH[row0 + r + (size_t)ld * (w->nu + 1 + f)] = -T * w->fp[r];
  }
  return CONT_SUCCESS;
}

int cont_po_sys_jacobian(cont_po *w, const double *u, double T,
                         const double *p, int nfree, const int *kfree,
                         double *DH, int ld) {
  int n = w->n, m = w->m, N = w->N, st, ncol = w->nu + 1 + nfree;
  for (int c = 0; c < ncol; c++) memset(DH + (size_t)ld * c, 0, sizeof(double) * (size_t)w->neq);
  for (int j = 0; j < N; j++)
    for (int i = 0; i < m; i++)
      if ((st = colloc_rows(w, u, T, p, j, i, nfree, kfree, DH, ld))) return st;
  int rc = n * N * m;
  for (int r = 0; r < n; r++) {
    DH[rc + r + (size_t)ld * (n * N * m + r)] = 1.0;
    DH[rc + r + (size_t)ld * r] = -1.0;
  }
  for (int k = 0; k < N * m + 1; k++)
    for (int r = 0; r < n; r++)
      DH[w->nu + (size_t)ld * (n * k + r)] = w->nodew[k] * w->dref[n * k + r];
  return CONT_SUCCESS;
}

int cont_po_residual(cont_po *w, double *res) {
  if (!w || !res) return CONT_EINVAL;
  int st = cont_po_sys_residual(w, w->u, w->T, w->p, w->G);
  *res = st ? NAN : cont_norm_inf(w->neq, w->G);
  return st;
}

/* One Newton step on (U, T) at fixed p; *dnorm = |d|_inf. */
static int newton_step(cont_po *w, double *res, double *dnorm) {
  int st, neq = w->neq;
  if ((st = cont_po_sys_residual(w, w->u, w->T, w->p, w->G))) return st;
  *res = cont_norm_inf(neq, w->G);
  if ((st = cont_po_sys_jacobian(w, w->u, w->T, w->p, 0, NULL, w->A, neq))) return st;
  if ((st = cont_dense_lu(neq, w->A, w->ipiv))) return st;
  memcpy(w->dx, w->G, sizeof(double) * (size_t)neq);
  if ((st = cont_dense_lu_solve(neq, w->A, w->ipiv, 0, 1, w->dx))) return st;
  for (int k = 0; k < w->nu; k++) w->u[k] -= w->dx[k];
  w->T -= w->dx[w->nu];
  *dnorm = cont_norm_inf(neq, w->dx);
  return CONT_SUCCESS;
}

int cont_po_solve(cont_po *w, int *iters) {
  if (!w) return CONT_EINVAL;
  int st = CONT_EMAXITER, it;
  double res, dn;
  for (it = 1; it <= w->par.newton_maxit; it++) {
    if ((st = newton_step(w, &res, &dn))) break;
    double scale = 1.0 + fmax(cont_norm_inf(w->nu, w->u), fabs(w->T));
    if (!isfinite(dn)) {
      st = CONT_EFAILED;
      break;
    }
    if (dn <= w->par.tol_step * scale) {
      double r2;
      if ((st = cont_po_residual(w, &r2))) break;
      st = r2 <= w->par.tol_res ? CONT_SUCCESS : CONT_EMAXITER;
      if (st == CONT_SUCCESS) break;
    }
    st = CONT_EMAXITER;
  }
  if (iters) *iters = it > w->par.newton_maxit ? w->par.newton_maxit : it;
  if (st == CONT_SUCCESS) st = cont_po_sys_set_ref(w, w->u, w->p);
  return st;
}

void cont_po_get_orbit(const cont_po *w, cont_po_orbit *o) {
  o->n = w->n, o->ntst = w->N, o->ncol = w->m;
  o->mesh = w->mesh, o->u = w->u, o->cnodes = w->c, o->T = w->T, o->p = w->p;
}

double cont_po_period(const cont_po *w) { return w->T; }
const double *cont_po_p(const cont_po *w) { return w->p; }
double *cont_po_p_mut(cont_po *w) { return w->p; }
int cont_po_dim(const cont_po *w) { return w->n; }
int cont_po_nnodes(const cont_po *w) { return w->N * w->m + 1; }
const cont_po_params *cont_po_get_params(const cont_po *w) { return &w->par; }
cont_eval *cont_po_eval_ws(const cont_po *w) { return w->E; }
const double *cont_po_shift(const cont_po *w) { return w->shift; }
