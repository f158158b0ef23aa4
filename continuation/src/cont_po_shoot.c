/* cont_po_shoot.c -- multiple shooting for periodic orbits, and the
 * collocation start from a trajectory (cont/cont_po_shoot.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_eig.h"
#include "cont/cont_po_shoot.h"
#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_po_impl.h"

int cont_po_init_flow(cont_po *w, cont_ode *o, const double *x0, double T,
                      const double *p) {
  if (!w || !o || !x0 || !p || !(T > 0) || !isfinite(T)) return CONT_EINVAL;
  int n = w->n, st;
  memcpy(w->p, p, sizeof(double) * (size_t)w->np);
  memcpy(w->u, x0, sizeof(double) * (size_t)n);
  double s_prev = 0.0;
  for (int k = 1; k < w->N * w->m + 1; k++) {
    int j = (k - 1) / w->m, l = (k - 1) % w->m + 1;
    double s = w->mesh[j] + w->c[l] * (w->mesh[j + 1] - w->mesh[j]);
    memcpy(w->u + n * k, w->u + n * (k - 1), sizeof(double) * (size_t)n);
    if ((st = cont_ode_flow(o, w->u + n * k, p, T * (s - s_prev), NULL))) return st;
    s_prev = s;
  }
  w->T = T;
  return cont_po_sys_set_ref(w, w->u, w->p);
}

void cont_po_shoot_params_default(cont_po_shoot_params *par) {
  par->nseg = 4;
  cont_ode_params_default(&par->ode);
  par->newton_maxit = 20;
  par->tol_res = 1e-10;
  par->tol_step = 1e-10;
}

struct cont_po_shoot {
  cont_eval *E;
  cont_ode *ode;
  cont_po_shoot_params par;
  int n, np, M, dim;        /* dim = n M + 1 */
  double *X, *F, *A, *Phi;  /* dim, dim, dim^2, M n^2 */
  double *xr, *fr, *p, *shift, *seg, *fseg, *Mprod, *Mtmp;
  int *ipiv;
  cont_eig *eig;
};

cont_po_shoot *cont_po_shoot_alloc(cont_eval *E, const cont_po_shoot_params *par) {
  if (!E) return NULL;
  cont_po_shoot_params pd;
  cont_po_shoot_params_default(&pd);
  if (par) pd = *par;
  if (pd.nseg < 1 || pd.newton_maxit < 1 || !(pd.tol_res > 0)) return NULL;
  cont_po_shoot *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->E = E, s->par = pd, s->M = pd.nseg;
  s->n = cont_eval_problem(E)->n, s->np = cont_eval_problem(E)->np;
  int n = s->n;
  s->dim = n * s->M + 1;
  size_t d = (size_t)s->dim, nn = (size_t)n * n;
  s->ode = cont_ode_alloc(E, &pd.ode);
  s->X = calloc(d, sizeof(double)), s->F = calloc(d, sizeof(double));
  s->A = calloc(d * d, sizeof(double)), s->Phi = calloc(nn * s->M, sizeof(double));
  s->xr = calloc(n, sizeof(double)), s->fr = calloc(n, sizeof(double));
  s->p = calloc(s->np, sizeof(double)), s->shift = calloc(n, sizeof(double));
  s->seg = calloc((size_t)n * s->M, sizeof(double));
  s->fseg = calloc((size_t)n * s->M, sizeof(double));
  s->Mprod = calloc(nn, sizeof(double)), s->Mtmp = calloc(nn, sizeof(double));
  s->ipiv = calloc(d, sizeof(int));
  s->eig = cont_eig_alloc(n, 0);
  if (!s->ode || !s->X || !s->F || !s->A || !s->Phi || !s->xr || !s->fr || !s->p ||
      !s->shift || !s->seg || !s->fseg || !s->Mprod || !s->Mtmp || !s->ipiv || !s->eig) {
    cont_po_shoot_free(s);
    return NULL;
  }
  return s;
}

void cont_po_shoot_free(cont_po_shoot *s) {
  if (!s) return;
  cont_ode_free(s->ode);
  double *bufs[] = {s->X, s->F, s->A, s->Phi, s->xr, s->fr, s->p, s->shift,
                    s->seg, s->fseg, s->Mprod, s->Mtmp};
  for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
  free(s->ipiv);
  cont_eig_free(s->eig);
  free(s);
}

int cont_po_shoot_set_shift(cont_po_shoot *s, const double *shift) {
  if (!s) return CONT_EINVAL;
  for (int r = 0; r < s->n; r++) s->shift[r] = shift ? shift[r] : 0.0;
  return CONT_SUCCESS;
}

/* Integrate every segment from X: seg_i = phi(x_i, T/M), Phi_i, and
 * fseg_i = f(seg_i). */
static int integrate_segments(cont_po_shoot *s) {
  int n = s->n, st;
  double tau = s->X[n * s->M] / s->M;
  for (int i = 0; i < s->M; i++) {
    double *xe = s->seg + n * i;
    memcpy(xe, s->X + n * i, sizeof(double) * (size_t)n);
    if ((st = cont_ode_flow(s->ode, xe, s->p, tau, s->Phi + (size_t)n * n * i))) return st;
    if ((st = cont_eval_f(s->E, xe, s->p, s->fseg + n * i))) return st;
  }
  return CONT_SUCCESS;
}

/* Residual F and Jacobian A (column-major, dim x dim) at X. */
static int shoot_system(cont_po_shoot *s) {
  int n = s->n, M = s->M, d = s->dim, st;
  if ((st = integrate_segments(s))) return st;
  memset(s->A, 0, sizeof(double) * (size_t)d * d);
  for (int i = 0; i < M; i++) {
    int next = (i + 1) % M;
    const double *Phi = s->Phi + (size_t)n * n * i;
    for (int r = 0; r < n; r++) {
      int row = n * i + r;
      s->F[row] = s->seg[n * i + r] - s->X[n * next + r] - (i == M - 1 ? s->shift[r] : 0.0);
      for (int c = 0; c < n; c++) s->A[row + (size_t)d * (n * i + c)] += Phi[r + n * c];
      s->A[row + (size_t)d * (n * next + r)] -= 1.0;
      s->A[row + (size_t)d * (n * M)] = s->fseg[n * i + r] / M;
    }
  }
  double ph = 0.0;
  for (int r = 0; r < n; r++) {
    ph += s->fr[r] * (s->X[r] - s->xr[r]);
    s->A[n * M + (size_t)d * r] = s->fr[r];
  }
  s->F[n * M] = ph;
  return CONT_SUCCESS;
}

/* Starts of the segments by integrating the guess. */
static int initial_segments(cont_po_shoot *s, const double *x0, double T0) {
  int n = s->n, st;
  memcpy(s->X, x0, sizeof(double) * (size_t)n);
  for (int i = 1; i < s->M; i++) {
    memcpy(s->X + n * i, s->X + n * (i - 1), sizeof(double) * (size_t)n);
    if ((st = cont_ode_flow(s->ode, s->X + n * i, s->p, T0 / s->M, NULL))) return st;
  }
  s->X[n * s->M] = T0;
  return CONT_SUCCESS;
}

int cont_po_shoot_solve(cont_po_shoot *s, const double *x0, double T0,
                        const double *p, int *iters) {
  if (!s || !x0 || !p || !(T0 > 0) || !isfinite(T0)) return CONT_EINVAL;
  int n = s->n, d = s->dim, st, it;
  memcpy(s->p, p, sizeof(double) * (size_t)s->np);
  memcpy(s->xr, x0, sizeof(double) * (size_t)n);
  if ((st = cont_eval_f(s->E, s->xr, s->p, s->fr))) return st;
  if ((st = initial_segments(s, x0, T0))) return st;
  for (it = 1; it <= s->par.newton_maxit; it++) {
    if ((st = shoot_system(s))) break;
    double res = cont_norm_inf(d, s->F);
    if ((st = cont_dense_lu(d, s->A, s->ipiv))) break;
    if ((st = cont_dense_lu_solve(d, s->A, s->ipiv, 0, 1, s->F))) break;
    for (int k = 0; k < d; k++) s->X[k] -= s->F[k];
    double dn = cont_norm_inf(d, s->F), sc = 1.0 + cont_norm_inf(d, s->X);
    st = CONT_EMAXITER;
    if (!isfinite(dn)) {
      st = CONT_EFAILED;
      break;
    }
    if (dn <= s->par.tol_step * sc && res <= 10 * s->par.tol_res + dn) {
      if ((st = shoot_system(s))) break; /* segments and Phi at the solution */
      st = cont_norm_inf(d, s->F) <= s->par.tol_res ? CONT_SUCCESS : CONT_EMAXITER;
      if (st == CONT_SUCCESS) break;
    }
  }
  if (iters) *iters = it > s->par.newton_maxit ? s->par.newton_maxit : it;
  return st;
}

const double *cont_po_shoot_x0(const cont_po_shoot *s) { return s->X; }
double cont_po_shoot_period(const cont_po_shoot *s) { return s->X[s->n * s->M]; }

int cont_po_shoot_floquet(cont_po_shoot *s, double *re, double *im,
                          int *itriv, double *M) {
  if (!s || !re || !im) return CONT_EINVAL;
  int n = s->n;
  size_t nn = (size_t)n * n;
  memcpy(s->Mprod, s->Phi, sizeof(double) * nn);
  for (int i = 1; i < s->M; i++) {
    const double *Pi = s->Phi + nn * i;
    cont_po_matmul(n, Pi, s->Mprod, s->Mtmp);
    memcpy(s->Mprod, s->Mtmp, sizeof(double) * nn);
  }
  if (M) memcpy(M, s->Mprod, sizeof(double) * nn);
  int st = cont_eig_dense(s->eig, s->Mprod, re, im);
  if (st) return st;
  if (itriv) *itriv = cont_po_trivial_index(n, re, im);
  return CONT_SUCCESS;
}
