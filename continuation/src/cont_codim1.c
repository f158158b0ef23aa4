/* cont_codim1.c -- codim-1 test functions, polishing, l1, fold coefficient,
 * branching direction (formulas and references in cont/cont_codim1.h). */
#include "cont/cont_codim1.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_eig.h"
#include "cont/cont_normal_form.h"
#include "cont/cont_status.h"
#include "cont_dense.h"

struct cont_codim1 {
  cont_eval *E;
  cont_codim1_params par;
  int n, np, sparse, m;
  double *pw, *xw, *fv, *fp, *v, *w, *bb, *cc, *gx, *tmp, *tmp2; /* n / np */
  double *rhs, *sol;                  /* n + 1 */
  /* dense */
  double *J, *J2, *Mb;                /* n*n, n*n, (n+1)^2 */
  int *ipb;
  double *Pm;                          /* m*m bialternate */
  int *ipm;
  cont_eig *eigLR, *eigN;
  double *re, *im;
  double *l1buf;                       /* 4 n: q, p of l1 */
  cont_nf *nf;                         /* normal-form coefficients */
  double *DHs, *U, *S, *VT, *superb;   /* SVD of DH */
  double *yw, *y2;                     /* n+1 */
  /* branch-point polish: Newton on the (2n+2)-system of cont_bp_polish */
  double *bpA, *bpz, *bpG, *bpg1, *bpg2, *bpDH, *bpy0; /* m2^2, m2, m2,
                                          n+1, n+1, n(n+1), n+1 (m2=2n+2) */
  int *bpip;
  /* sparse */
  cont_csc *A, *A2, *Mbs;
  cont_splu *lu;
};

void cont_codim1_params_default(cont_codim1_params *par) {
  par->bialt_max_n = 30;
  par->polish_tol = 1e-10;
  par->polish_maxit = 20;
  par->grad_step = 1e-5;
  par->jdir_step = 1e-5;
  par->d2_step = 1e-4;
  par->omega_min = 1e-8;
  par->polish_tol_res = 1e-10;
  par->sparse_band_max = 32;
}

void cont_codim1_free(cont_codim1 *w) {
  if (!w) return;
  free(w->pw);
  free(w->J);
  free(w->J2);
  free(w->Mb);
  free(w->ipb);
  free(w->Pm);
  free(w->ipm);
  cont_eig_free(w->eigLR);
  cont_eig_free(w->eigN);
  free(w->re);
  cont_nf_free(w->nf);
  free(w->DHs);
  free(w->l1buf);
  free(w->bpA);
  free(w->bpip);
  if (w->A) cont_csc_free(w->A);
  if (w->A2) cont_csc_free(w->A2);
  if (w->Mbs) cont_csc_free(w->Mbs);
  if (w->lu) cont_splu_free(w->lu);
  free(w);
}

static int alloc_dense(cont_codim1 *w) {
  size_t n = (size_t)w->n, n1 = n + 1;
  w->J = malloc(n * n * sizeof(double));
  w->J2 = malloc(n * n * sizeof(double));
  w->Mb = malloc(n1 * n1 * sizeof(double));
  w->ipb = malloc(2 * n1 * sizeof(int));
  w->eigLR = cont_eig_alloc(w->n, CONT_EIG_RIGHT | CONT_EIG_LEFT);
  w->eigN = cont_eig_alloc(w->n, 0);
  w->re = malloc(2 * n * sizeof(double));
  w->nf = cont_nf_alloc(w->n);
  w->DHs = malloc((n * n1 + n * n + n + n1 * n1 + n) * sizeof(double));
  w->l1buf = malloc(4 * n * sizeof(double));
  size_t m2 = 2 * n + 2;
  w->bpA = malloc((m2 * m2 + 2 * m2 + 3 * n1 + n * n1) * sizeof(double));
  w->bpip = malloc(m2 * sizeof(int));
  if (!w->J || !w->J2 || !w->Mb || !w->ipb || !w->eigLR || !w->eigN ||
      !w->re || !w->nf || !w->DHs || !w->l1buf || !w->bpA ||
      !w->bpip)
    return CONT_ENOMEM;
  w->bpz = w->bpA + m2 * m2;
  w->bpG = w->bpz + m2;
  w->bpg1 = w->bpG + m2;
  w->bpg2 = w->bpg1 + n1;
  w->bpy0 = w->bpg2 + n1;
  w->bpDH = w->bpy0 + n1;
  w->im = w->re + n;
  w->U = w->DHs + n * n1;
  w->S = w->U + n * n;
  w->VT = w->S + n;
  w->superb = w->VT + n1 * n1;
  if (w->n >= 2 && w->n <= w->par.bialt_max_n) {
    size_t m = (size_t)w->m;
    w->Pm = malloc(m * m * sizeof(double));
    w->ipm = malloc(m * sizeof(int));
    if (!w->Pm || !w->ipm) return CONT_ENOMEM;
  }
  return CONT_SUCCESS;
}

cont_codim1 *cont_codim1_alloc(cont_eval *E, const cont_codim1_params *par) {
  if (!E) return NULL;
  const cont_problem *P = cont_eval_problem(E);
  cont_codim1 *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->E = E;
  if (par) w->par = *par; else cont_codim1_params_default(&w->par);
  const cont_codim1_params *q = &w->par;
  if (!(q->polish_tol > 0 && q->polish_tol_res > 0 && q->polish_maxit >= 1 && q->grad_step > 0 &&
        q->jdir_step > 0 && q->d2_step > 0 && q->omega_min >= 0 &&
        q->sparse_band_max >= 0)) {
    free(w);
    return NULL;
  }
  size_t n = (size_t)P->n;
  w->n = P->n;
  w->np = P->np;
  w->m = P->n * (P->n - 1) / 2;
  w->sparse = P->jac_sparse != NULL;
  w->pw = calloc(12 * n + 4 * (n + 1) + (size_t)P->np, sizeof(double));
  if (!w->pw) {
    free(w);
    return NULL;
  }
  w->xw = w->pw + P->np;
  w->fv = w->xw + n;
  w->fp = w->fv + n;
  w->v = w->fp + n;
  w->w = w->v + n;
  w->bb = w->w + n;
  w->cc = w->bb + n;
  w->gx = w->cc + n;
  w->tmp = w->gx + n;
  w->tmp2 = w->tmp + 2 * n;
  w->rhs = w->tmp2 + 2 * n;
  w->sol = w->rhs + n + 1;
  w->yw = w->sol + n + 1;
  w->y2 = w->yw + n + 1;
  int st;
  if (w->sparse) {
    w->A = cont_csc_alloc(P->n, P->nnz);
    w->A2 = cont_csc_alloc(P->n, P->nnz);
    cont_splu_params lp;
    cont_splu_params_default(&lp);
    lp.band_max = w->par.sparse_band_max;
    w->lu = cont_splu_alloc_params(&lp);
    st = (w->A && w->A2 && w->lu) ? CONT_SUCCESS : CONT_ENOMEM;
  } else {
    st = alloc_dense(w);
  }
  if (st) {
    cont_codim1_free(w);
    return NULL;
  }
  return w;
}

/* ---- bialternate product ------------------------------------------------ */

static int pair_index(int p, int q) { return p * (p - 1) / 2 + q; }

void cont_bialternate(int n, const double *A, double *P) {
  int m = n * (n - 1) / 2;
#define a(i, j) A[(i) + (size_t)(j) * n]
  for (int p = 1; p < n; p++)
    for (int q = 0; q < p; q++) {
      int row = pair_index(p, q);
      for (int r = 1; r < n; r++)
        for (int s = 0; s < r; s++) {
          double val = 0.0;
          /* Kuznetsov (10.2.2): entries of 2A (.) I */
          if (r == q) val = -a(p, s);
          else if (r != p && s == q) val = a(p, r);
          else if (r == p && s == q) val = a(p, p) + a(q, q);
          else if (r == p && s != q) val = a(q, s);
          else if (s == p) val = -a(q, r);
          P[row + (size_t)pair_index(r, s) * m] = val;
        }
    }
#undef a
}

int cont_hopf_testfn(cont_codim1 *w, const double *J, int force, double *sign,
                     double *logabs) {
  if (!w || w->sparse || w->n < 2 || !J) return CONT_EINVAL;
  int n = w->n, st;
  int use_matrix = force == 1 || (force == 0 && w->Pm);
  if (use_matrix && !w->Pm) return CONT_EINVAL;
  if (use_matrix) {
    cont_bialternate(n, J, w->Pm);
    st = cont_dense_lu(w->m, w->Pm, w->ipm);
    if (st == CONT_ESING) {
      *sign = 0.0;
      *logabs = -INFINITY;
      return CONT_SUCCESS;
    }
    if (st) return st;
    cont_dense_lu_det(w->m, w->Pm, w->ipm, sign, logabs);
    return CONT_SUCCESS;
  }
  /* det(2J (.) I) = prod_{i<j} (lambda_i + lambda_j) */
  if ((st = cont_eig_dense(w->eigN, J, w->re, w->im))) return st;
  double sg = 1.0, la = 0.0;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double sr = w->re[i] + w->re[j], si = w->im[i] + w->im[j];
      if (fabs(si) > 1e-14 * (1 + fabs(w->im[i]) + fabs(w->im[j]))) {
        /* a conjugate partner pairing appears twice with conjugate values:
         * accumulate |z| here and let the sign come out real below */
        la += log(hypot(sr, si));
        continue;
      }
      if (sr == 0.0) {
        *sign = 0.0;
        *logabs = -INFINITY;
        return CONT_SUCCESS;
      }
      if (sr < 0) sg = -sg;
      la += log(fabs(sr));
    }
  *sign = sg;
  *logabs = la;
  return CONT_SUCCESS;
}

/* ---- bordered solves (dense or sparse) ----------------------------------- */

/* Factor [J b; c^T d] with J = w->J (dense) or w->A (sparse). */
static int border_factor(cont_codim1 *w, const double *b, const double *c,
                         double d) {
  int n = w->n, n1 = n + 1;
  if (w->sparse) {
    int st = cont_csc_border(w->A, 1, b, c, &d, &w->Mbs);
    if (st) return st;
    return cont_splu_factor(w->lu, w->Mbs);
  }
  for (int j = 0; j < n; j++) {
    memcpy(&w->Mb[(size_t)j * n1], &w->J[(size_t)j * n], sizeof(double) * n);
    w->Mb[n + (size_t)j * n1] = c[j];
  }
  memcpy(&w->Mb[(size_t)n * n1], b, sizeof(double) * n);
  w->Mb[n + (size_t)n * n1] = d;
  return cont_dense_lu(n1, w->Mb, w->ipb);
}

/* sol = M^{-1} rhs (trans = 0) or M^{-T} rhs. */
static int border_solve(cont_codim1 *w, int trans) {
  if (w->sparse) return cont_splu_solve(w->lu, trans, w->rhs, w->sol);
  memcpy(w->sol, w->rhs, sizeof(double) * (w->n + 1));
  return cont_dense_lu_solve(w->n + 1, w->Mb, w->ipb, trans, 1, w->sol);
}

static int eval_J(cont_codim1 *w, const double *x, const double *p) {
  return w->sparse ? cont_eval_jac_sparse(w->E, x, p, w->A)
                   : cont_eval_jac(w->E, x, p, w->J);
}

static double scale1(double a) { return fabs(a) > 1 ? fabs(a) : 1.0; }

/* out = (d/dx (J(x) v))^T w = sum over J(x +- eps vhat) (central). */
static int jdir_transpose(cont_codim1 *w, const double *x, const double *p,
                          const double *v, const double *wl, double *out) {
  int n = w->n, st;
  double nv = cont_norm2(n, v);
  double eps = w->par.jdir_step * scale1(cont_norm_inf(n, x));
  memset(out, 0, sizeof(double) * n);
  if (nv == 0) return CONT_SUCCESS;
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    for (int i = 0; i < n; i++) w->xw[i] = x[i] + sgn * eps * v[i] / nv;
    double f = sgn * nv / (2 * eps);
    if (w->sparse) {
      if ((st = cont_eval_jac_sparse(w->E, w->xw, p, w->A2))) return st;
      const cont_csc *A = w->A2;
      for (int j = 0; j < n; j++) {
        double s = 0;
        for (int k = A->colptr[j]; k < A->colptr[j + 1]; k++)
          s += A->val[k] * wl[A->rowind[k]];
        out[j] += f * s;
      }
    } else {
      if ((st = cont_eval_jac(w->E, w->xw, p, w->J2))) return st;
      for (int j = 0; j < n; j++)
        out[j] += f * cont_dot(n, &w->J2[(size_t)j * n], wl);
    }
  }
  return CONT_SUCCESS;
}

/* w^T (dJ/dp_k) v, central differences in p_k. */
static int jpar_form(cont_codim1 *w, const double *x, const double *p, int k,
                     const double *v, const double *wl, double *out) {
  int n = w->n, st;
  double eps = w->par.jdir_step * scale1(p[k]);
  *out = 0;
  memcpy(w->pw, p, sizeof(double) * w->np);
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    w->pw[k] = p[k] + sgn * eps;
    if (w->sparse) {
      if ((st = cont_eval_jac_sparse(w->E, x, w->pw, w->A2))) return st;
      cont_csc_matvec(w->A2, v, w->tmp);
    } else {
      if ((st = cont_eval_jac(w->E, x, w->pw, w->J2))) return st;
      for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++) s += w->J2[i + (size_t)j * n] * v[j];
        w->tmp[i] = s;
      }
    }
    *out += sgn * cont_dot(n, wl, w->tmp) / (2 * eps);
  }
  return CONT_SUCCESS;
}

/* Minimally augmented fold function at (x, p) with borders bb, cc:
 * g, right vector v, left vector w (J already evaluated into J / A). */
static int minaug_fold(cont_codim1 *w, double *g) {
  int n = w->n, st;
  if ((st = border_factor(w, w->bb, w->cc, 0.0))) return st;
  memset(w->rhs, 0, sizeof(double) * (n + 1));
  w->rhs[n] = 1.0;
  if ((st = border_solve(w, 0))) return st;
  memcpy(w->v, w->sol, sizeof(double) * n);
  *g = w->sol[n];
  if ((st = border_solve(w, 1))) return st;
  memcpy(w->w, w->sol, sizeof(double) * n);
  return CONT_SUCCESS;
}

static int set_borders(cont_codim1 *w, const double *v0) {
  double nv = cont_norm2(w->n, v0);
  if (!(nv > 0) || !isfinite(nv)) return CONT_EINVAL;
  for (int i = 0; i < w->n; i++) w->bb[i] = w->cc[i] = v0[i] / nv;
  return CONT_SUCCESS;
}

static int refresh_borders(cont_codim1 *w) {
  double nv = cont_norm2(w->n, w->v), nw = cont_norm2(w->n, w->w);
  if (!(nv > 0) || !(nw > 0)) return CONT_ESING;
  for (int i = 0; i < w->n; i++) {
    w->cc[i] = w->v[i] / nv;
    w->bb[i] = w->w[i] / nw;
  }
  return CONT_SUCCESS;
}

/* One Newton step on the extended system [f; g] = 0 in z = (x, p_k):
 *     [J f_p; g_x^T g_p] dz = -[f; g]
 * with J, f, f_p, g_x in w->J, w->fv, w->fp, w->gx; *dn = |dz|_inf. */
static int extended_newton_step(cont_codim1 *w, int k, double g, double gp,
                                double *x, double *p, double *dn) {
  int n = w->n, st;
  if ((st = border_factor(w, w->fp, w->gx, gp))) return st;
  for (int i = 0; i < n; i++) w->rhs[i] = -w->fv[i];
  w->rhs[n] = -g;
  if ((st = border_solve(w, 0))) return st;
  for (int i = 0; i < n; i++) x[i] += w->sol[i];
  p[k] += w->sol[n];
  *dn = cont_norm_inf(n + 1, w->sol);
  return isfinite(*dn) ? CONT_SUCCESS : CONT_EFAILED;
}

static int converged(const cont_codim1 *w, double fn, double dn,
                     const double *x, const double *p, int k) {
  double zn = fmax(cont_norm_inf(w->n, x), fabs(p[k]));
  return fn <= w->par.polish_tol_res && dn <= w->par.polish_tol * (1 + zn);
}

int cont_fold_polish(cont_codim1 *w, int k, double *x, double *p,
                     const double *v0, int *iters) {
  if (!w || !x || !p || !v0 || k < 0 || k >= w->np) return CONT_EINVAL;
  int n = w->n, st;
  if ((st = set_borders(w, v0))) return st;
  double dn = INFINITY;
  for (int it = 0; it <= w->par.polish_maxit; it++) {
    double g;
    if ((st = cont_eval_f(w->E, x, p, w->fv))) return st;
    if ((st = eval_J(w, x, p))) return st;
    if ((st = minaug_fold(w, &g))) return st;
    double fn = fmax(cont_norm_inf(n, w->fv), 0.0);
    if (it > 0 && converged(w, fn, dn, x, p, k)) {
      if (iters) *iters = it;
      return CONT_SUCCESS;
    }
    if (it == w->par.polish_maxit) break;
    /* grad g = -w^T J_z v */
    double gp;
    if ((st = jdir_transpose(w, x, p, w->v, w->w, w->gx))) return st;
    if ((st = jpar_form(w, x, p, k, w->v, w->w, &gp))) return st;
    for (int i = 0; i < n; i++) w->gx[i] = -w->gx[i];
    gp = -gp;
    if ((st = cont_eval_fp(w->E, x, p, k, w->fp))) return st;
    if ((st = extended_newton_step(w, k, g, gp, x, p, &dn))) return st;
    if ((st = refresh_borders(w))) return st;
  }
  return CONT_EMAXITER;
}

/* psi(x, p) = det(2J (.) I) / scale. */
static int hopf_psi(cont_codim1 *w, const double *x, const double *p,
                    double logscale, double *psi) {
  int st;
  double sg, la;
  if ((st = cont_eval_jac(w->E, x, p, w->J2))) return st;
  if ((st = cont_hopf_testfn(w, w->J2, 0, &sg, &la))) return st;
  *psi = sg == 0.0 ? 0.0 : sg * exp(la - logscale);
  return isfinite(*psi) ? CONT_SUCCESS : CONT_EFAILED;
}

int cont_hopf_polish(cont_codim1 *w, int k, double *x, double *p, int *iters) {
  if (!w || w->sparse || w->n < 2 || !x || !p || k < 0 || k >= w->np)
    return CONT_EINVAL;
  int n = w->n, st;
  if ((st = cont_eval_jac(w->E, x, p, w->J))) return st;
  double logscale = w->m * log(fmax(cont_norm_inf(n * n, w->J), 1e-300));
  double dn = INFINITY;
  for (int it = 0; it <= w->par.polish_maxit; it++) {
    double psi;
    if ((st = cont_eval_f(w->E, x, p, w->fv))) return st;
    if ((st = hopf_psi(w, x, p, logscale, &psi))) return st;
    if (it > 0 && converged(w, cont_norm_inf(n, w->fv), dn, x, p, k)) {
      if (iters) *iters = it;
      return CONT_SUCCESS;
    }
    if (it == w->par.polish_maxit) break;
    /* grad psi by central differences in (x, p_k) */
    for (int j = 0; j <= n; j++) {
      double *z = j < n ? &x[j] : &p[k], z0 = *z;
      double h = w->par.grad_step * scale1(z0), up, dw;
      *z = z0 + h;
      st = hopf_psi(w, x, p, logscale, &up);
      *z = z0 - h;
      if (!st) st = hopf_psi(w, x, p, logscale, &dw);
      *z = z0;
      if (st) return st;
      w->sol[j] = (up - dw) / (2 * h);
    }
    memcpy(w->gx, w->sol, sizeof(double) * n);
    double gp = w->sol[n];
    if ((st = cont_eval_jac(w->E, x, p, w->J))) return st;
    if ((st = cont_eval_fp(w->E, x, p, k, w->fp))) return st;
    if ((st = extended_newton_step(w, k, psi, gp, x, p, &dn))) return st;
  }
  return CONT_EMAXITER;
}

/* ---- first Lyapunov coefficient ---------------------------------------- */

/* The critical pair: the eigenvalue with Im > omega_min max(1, |J|_inf)
 * nearest i omega_hint (hint > 0) or with the smallest |Re| (hint <= 0).
 * Returns its index in re/im, -1 if there is none. */
static int hopf_pair(const cont_codim1 *w, double omega_hint) {
  int n = w->n, jsel = -1;
  double jn = fmax(1.0, cont_norm_inf(n * n, w->J)), best = INFINITY;
  for (int j = 0; j < n; j++) {
    if (!(w->im[j] > w->par.omega_min * jn)) continue;
    double d = omega_hint > 0 ? hypot(w->re[j], w->im[j] - omega_hint)
                              : fabs(w->re[j]);
    if (d < best) {
      best = d;
      jsel = j;
    }
  }
  return jsel + 1 < n ? jsel : -1;
}

int cont_hopf_l1(cont_codim1 *w, const double *x, const double *p,
                 double omega_hint, double *omega, double *l1) {
  if (!w || w->sparse || w->n < 2 || !x || !p || !omega || !l1)
    return CONT_EINVAL;
  int n = w->n, st;
  *l1 = NAN;
  if ((st = cont_eval_jac(w->E, x, p, w->J))) return st;
  if ((st = cont_eig_dense(w->eigLR, w->J, w->re, w->im))) return st;
  int jsel = hopf_pair(w, omega_hint);
  if (jsel < 0) return CONT_EFAILED;
  *omega = w->im[jsel]; /* kept when a later stage of l1 fails */
  /* dgeev: columns jsel, jsel+1 hold the real and imaginary parts of the
   * right and left eigenvectors of lambda = i w; the left one u has
   * u^H J = lambda u^H, i.e. J^T u = -i w u: p = u, scaled to <p, q> = 1 */
  const double *VR = cont_eig_right(w->eigLR), *VL = cont_eig_left(w->eigLR);
  double *qr = w->l1buf, *qi = qr + n, *pr = qi + n, *pi = pr + n;
  memcpy(qr, &VR[(size_t)jsel * n], sizeof(double) * n);
  memcpy(qi, &VR[(size_t)(jsel + 1) * n], sizeof(double) * n);
  memcpy(pr, &VL[(size_t)jsel * n], sizeof(double) * n);
  memcpy(pi, &VL[(size_t)(jsel + 1) * n], sizeof(double) * n);
  if ((st = cont_nf_hopf_normalise(n, qr, qi, pr, pi))) return st;
  return cont_nf_hopf_l1(w->nf, w->E, x, p, w->J, *omega, qr, qi, pr, pi, l1);
}

/* ---- fold coefficient ---------------------------------------------------- */

/* Start vector for the null vector of J when the caller has none.  Dense:
 * the right singular vector of the smallest singular value of J (dgesvd);
 * sparse: a fixed quasi-random vector (golden-ratio sequence), generic
 * enough not to be orthogonal to a structured (e.g. odd or even) null
 * vector; the bordered passes below then converge to the null vector. */
static int null_start(cont_codim1 *w, const double *x, const double *p,
                      double *v0) {
  int n = w->n, st;
  if (w->sparse) {
    for (int i = 0; i < n; i++) {
      double fr = (i + 1) * 0.6180339887498949;
      v0[i] = fr - floor(fr) - 0.5;
    }
    return CONT_SUCCESS;
  }
  if ((st = cont_eval_jac(w->E, x, p, w->J2))) return st;
  lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'N', 'A', n, n, w->J2, n,
                                   w->S, NULL, 1, w->VT, n, w->superb);
  if (info != 0) return CONT_ELAPACK;
  for (int j = 0; j < n; j++) v0[j] = w->VT[(n - 1) + (size_t)j * n];
  return CONT_SUCCESS;
}

int cont_fold_coefficient(cont_codim1 *w, const double *x, const double *p,
                          const double *v0, double *a, double *q, double *pv) {
  if (!w || !x || !p || !a) return CONT_EINVAL;
  int n = w->n, st;
  double g;
  if (!v0) { /* tmp2 (2n) is free here: B below only uses tmp */
    if ((st = null_start(w, x, p, w->tmp2))) return st;
    v0 = w->tmp2;
  }
  if ((st = set_borders(w, v0))) return st;
  if ((st = eval_J(w, x, p))) return st;
  /* passes: each with borders from the previous null vectors (three when
   * the start vector was generic rather than a null-vector estimate) */
  int npass = v0 == w->tmp2 && w->sparse ? 3 : 2;
  for (int pass = 0; pass < npass; pass++) {
    if ((st = minaug_fold(w, &g))) return st;
    if ((st = refresh_borders(w))) return st;
  }
  double nv = cont_norm2(n, w->v);
  for (int i = 0; i < n; i++) w->v[i] /= nv; /* q, |q| = 1 */
  cont_nf_orient(n, w->v);
  if ((st = cont_nf_fold_a(w->E, x, p, w->v, w->w, w->tmp, a))) return st;
  if (q) memcpy(q, w->v, sizeof(double) * n);
  if (pv) { /* <p, q> = 1 */
    double wq = cont_dot(n, w->w, w->v);
    for (int i = 0; i < n; i++) pv[i] = w->w[i] / wq;
  }
  return CONT_SUCCESS;
}

/* ---- branching direction ------------------------------------------------ */

/* out = D2H(u, v) for H(y) = f(y_0..n-1, p with p_k = y_n), 4-point formula. */
static int d2H(cont_codim1 *w, int k, const double *y, const double *p,
               const double *u, const double *v, double *out) {
  int n = w->n, n1 = n + 1, st;
  double h = w->par.d2_step * scale1(cont_norm_inf(n1, y));
  memset(out, 0, sizeof(double) * n);
  memcpy(w->pw, p, sizeof(double) * w->np);
  for (int s1 = -1; s1 <= 1; s1 += 2)
    for (int s2 = -1; s2 <= 1; s2 += 2) {
      for (int j = 0; j < n1; j++) w->y2[j] = y[j] + h * (s1 * u[j] + s2 * v[j]);
      w->pw[k] = w->y2[n];
      if ((st = cont_eval_f(w->E, w->y2, w->pw, w->fv))) return st;
      for (int i = 0; i < n; i++) out[i] += s1 * s2 * w->fv[i];
    }
  for (int i = 0; i < n; i++) out[i] /= 4 * h * h;
  return CONT_SUCCESS;
}

/* The two real roots (al, be), unit length, of the branching equation
 * a11 al^2 + 2 a12 al be + a22 be^2 = 0, from the eigen-decomposition of
 * the symmetric form A = [a11 a12; a12 a22] = l1 v1 v1^T + l2 v2 v2^T: with
 * l1 l2 <= 0 the roots are sqrt|l2| v1 +- sqrt|l1| v2 (then Q = l1 |l2| +
 * l2 |l1| = 0).  Never a zero-length root, also when coefficients vanish
 * exactly (a11 = a22 = 0 at a Z2-symmetric pitchfork).  CONT_EFAILED if
 * A = 0 (the quadratic terms do not decide) or l1 l2 > 0 (no real root). */
static int branching_roots(double a11, double a12, double a22, double *al,
                           double *be) {
  double th = 0.5 * atan2(2 * a12, a11 - a22), c = cos(th), s = sin(th);
  double l1 = a11 * c * c + 2 * a12 * s * c + a22 * s * s;
  double l2 = a11 * s * s - 2 * a12 * s * c + a22 * c * c;
  double amax = fmax(fabs(l1), fabs(l2));
  if (!(amax > 0) || !isfinite(amax) || l1 * l2 > 0) return CONT_EFAILED;
  double r1 = sqrt(fabs(l2) / amax), r2 = sqrt(fabs(l1) / amax);
  double nr = hypot(r1, r2);
  for (int r = 0; r < 2; r++) {
    double sg = r ? -1.0 : 1.0; /* r1 v1 +- r2 v2, v1 = (c, s), v2 = (-s, c) */
    al[r] = (r1 * c - sg * r2 * s) / nr;
    be[r] = (r1 * s + sg * r2 * c) / nr;
  }
  return CONT_SUCCESS;
}

int cont_bp_direction(cont_codim1 *w, int k, const double *x, const double *p,
                      const double *t, double *d) {
  if (!w || w->sparse || !x || !p || !t || !d || k < 0 || k >= w->np)
    return CONT_EINVAL;
  int n = w->n, n1 = n + 1, st;
  if ((st = cont_eval_jac(w->E, x, p, w->DHs))) return st;
  if ((st = cont_eval_fp(w->E, x, p, k, w->DHs + (size_t)n * n))) return st;
  lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'A', 'A', n, n1, w->DHs,
                                   n, w->S, w->U, n, w->VT, n1, w->superb);
  if (info != 0) return CONT_ELAPACK;
  /* null space: right singular vectors n-1 and n (rows of VT) */
  double *e1 = w->yw, *phi2 = d;
  double tt[2];
  for (int r = 0; r < 2; r++) {
    tt[r] = 0;
    for (int j = 0; j < n1; j++) tt[r] += w->VT[(n - 1 + r) + (size_t)j * n1] * t[j];
  }
  /* phi1 = projection of t on the null space (unit); phi2 its complement */
  double nt = hypot(tt[0], tt[1]);
  if (!(nt > 0)) return CONT_EFAILED;
  for (int j = 0; j < n1; j++) {
    double va = w->VT[(n - 1) + (size_t)j * n1], vb = w->VT[n + (size_t)j * n1];
    e1[j] = (tt[0] * va + tt[1] * vb) / nt;
    phi2[j] = (-tt[1] * va + tt[0] * vb) / nt;
  }
  const double *psi = &w->U[(size_t)(n - 1) * n];
  double *bv = w->tmp;
  double a11, a12, a22;
  /* y = (x, p_k) in sol (n+1) */
  memcpy(w->sol, x, sizeof(double) * n);
  w->sol[n] = p[k];
  if ((st = d2H(w, k, w->sol, p, e1, e1, bv))) return st;
  a11 = cont_dot(n, psi, bv);
  if ((st = d2H(w, k, w->sol, p, e1, phi2, bv))) return st;
  a12 = cont_dot(n, psi, bv);
  if ((st = d2H(w, k, w->sol, p, phi2, phi2, bv))) return st;
  a22 = cont_dot(n, psi, bv);
  double al[2], be[2];
  if ((st = branching_roots(a11, a12, a22, al, be))) return st;
  /* keep the root least parallel to the known tangent (e1 = (1, 0)) */
  int rsel = fabs(al[1]) < fabs(al[0]);
  double nr = hypot(al[rsel], be[rsel]);
  if (!(nr > 0)) return CONT_EFAILED;
  for (int j = 0; j < n1; j++)
    d[j] = (al[rsel] * e1[j] + be[rsel] * phi2[j]) / nr;
  return CONT_SUCCESS;
}

/* ---- branch-point polish -------------------------------------------------- */

/* DH = [J f_p_k] (n x (n+1), column-major) at (x, p) into out. */
static int eval_DH(cont_codim1 *w, int k, const double *x, const double *p,
                   double *out) {
  int st = cont_eval_jac(w->E, x, p, out);
  if (!st) st = cont_eval_fp(w->E, x, p, k, out + (size_t)w->n * w->n);
  return st;
}

/* g = DH(y)^T psi (n+1) at y = (x, p_k); uses xw, pw. */
static int grad_psi_f(cont_codim1 *w, int k, const double *y, const double *p,
                      const double *psi, double *g) {
  int n = w->n, st;
  memcpy(w->xw, y, sizeof(double) * n);
  memcpy(w->pw, p, sizeof(double) * w->np);
  w->pw[k] = y[n];
  if ((st = eval_DH(w, k, w->xw, w->pw, w->DHs))) return st;
  for (int j = 0; j <= n; j++) g[j] = cont_dot(n, &w->DHs[(size_t)j * n], psi);
  return CONT_SUCCESS;
}

/* The branch-point system in z = (y, mu, psi), y = (x, p_k)
 * (cont_codim1.h; Govaerts 2000, sec. 4.3; Kuznetsov sec. 10.2.3):
 *   G1 = f(x, p) + mu psi        (n)
 *   G2 = DH(y)^T psi             (n + 1: J^T psi and f_p^T psi)
 *   G3 = (psi^T psi - 1) / 2     (1)
 * Writes G into bpG and DH(y) into bpDH; returns |f|_inf in *fn. */
static int bp_residual(cont_codim1 *w, int k, const double *z,
                       const double *p, double *fn) {
  int n = w->n, n1 = n + 1, st;
  const double *psi = z + n1 + 1;
  double mu = z[n1];
  memcpy(w->xw, z, sizeof(double) * n);
  memcpy(w->pw, p, sizeof(double) * w->np);
  w->pw[k] = z[n];
  if ((st = cont_eval_f(w->E, w->xw, w->pw, w->fv))) return st;
  if ((st = eval_DH(w, k, w->xw, w->pw, w->bpDH))) return st;
  *fn = cont_norm_inf(n, w->fv);
  for (int i = 0; i < n; i++) w->bpG[i] = w->fv[i] + mu * psi[i];
  for (int j = 0; j < n1; j++)
    w->bpG[n + j] = cont_dot(n, &w->bpDH[(size_t)j * n], psi);
  w->bpG[2 * n + 1] = 0.5 * (cont_dot(n, psi, psi) - 1.0);
  return CONT_SUCCESS;
}

/* Jacobian of G (m2 x m2, column-major) into bpA.  The block d(DH^T psi)/dy
 * (the Hessian of psi . f in y, symmetric) by central differences of
 * DH^T psi, step grad_step * max(1, |y_j|); the rest exactly from DH. */
static int bp_jacobian(cont_codim1 *w, int k, const double *z,
                       const double *p) {
  int n = w->n, n1 = n + 1, m2 = 2 * n + 2, st;
  const double *psi = z + n1 + 1;
  double mu = z[n1], *A = w->bpA;
  memset(A, 0, sizeof(double) * (size_t)m2 * m2);
  memcpy(w->yw, z, sizeof(double) * n1);
  for (int j = 0; j < n1; j++) {
    double *col = &A[(size_t)j * m2];
    memcpy(col, &w->bpDH[(size_t)j * n], sizeof(double) * n); /* dG1/dy */
    double h = w->par.grad_step * scale1(z[j]);
    w->yw[j] = z[j] + h;
    st = grad_psi_f(w, k, w->yw, p, psi, w->bpg1);
    w->yw[j] = z[j] - h;
    if (!st) st = grad_psi_f(w, k, w->yw, p, psi, w->bpg2);
    w->yw[j] = z[j];
    if (st) return st;
    for (int i = 0; i < n1; i++)
      col[n + i] = (w->bpg1[i] - w->bpg2[i]) / (2 * h); /* dG2/dy */
  }
  double *cmu = &A[(size_t)n1 * m2];
  memcpy(cmu, psi, sizeof(double) * n); /* dG1/dmu */
  for (int i = 0; i < n; i++) {
    double *col = &A[(size_t)(n1 + 1 + i) * m2];
    col[i] = mu;                                       /* dG1/dpsi = mu I */
    for (int j = 0; j < n1; j++)
      col[n + j] = w->bpDH[i + (size_t)j * n];         /* dG2/dpsi = DH^T */
    col[2 * n + 1] = psi[i];                           /* dG3/dpsi */
  }
  return CONT_SUCCESS;
}

/* Left null vector of DH at (x, p): left singular vector of its smallest
 * singular value, into psi (n). */
static int bp_left_null(cont_codim1 *w, int k, const double *x,
                        const double *p, double *psi) {
  int n = w->n, n1 = n + 1, st;
  if ((st = eval_DH(w, k, x, p, w->DHs))) return st;
  lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'A', 'N', n, n1, w->DHs,
                                   n, w->S, w->U, n, NULL, 1, w->superb);
  if (info != 0) return CONT_ELAPACK;
  memcpy(psi, &w->U[(size_t)(n - 1) * n], sizeof(double) * n);
  return CONT_SUCCESS;
}

int cont_bp_polish(cont_codim1 *w, int k, double *x, double *p, int *iters) {
  if (!w || w->sparse || !x || !p || k < 0 || k >= w->np) return CONT_EINVAL;
  int n = w->n, n1 = n + 1, m2 = 2 * n + 2, st;
  for (int i = 0; i < n; i++)
    if (!isfinite(x[i])) return CONT_EINVAL;
  if (!isfinite(p[k])) return CONT_EINVAL;
  double *z = w->bpz;
  memcpy(z, x, sizeof(double) * n);
  z[n] = p[k];
  z[n1] = 0.0; /* mu: zero on the branch point */
  if ((st = bp_left_null(w, k, x, p, z + n1 + 1))) return st;
  double dn = INFINITY;
  for (int it = 0; it <= w->par.polish_maxit; it++) {
    double fn;
    if ((st = bp_residual(w, k, z, p, &fn))) break;
    /* residual test on |f| (units of f, as for the other polishes), step
     * test on all of z (psi has unit length) */
    double zn = fmax(cont_norm_inf(n, z), fabs(z[n]));
    if (it > 0 && fn <= w->par.polish_tol_res &&
        dn <= w->par.polish_tol * (1 + zn)) {
      memcpy(x, z, sizeof(double) * n); /* only a converged point is kept */
      p[k] = z[n];
      if (iters) *iters = it;
      return CONT_SUCCESS;
    }
    if (it == w->par.polish_maxit) {
      st = CONT_EMAXITER;
      break;
    }
    if ((st = bp_jacobian(w, k, z, p))) break;
    for (int i = 0; i < m2; i++) w->bpG[i] = -w->bpG[i];
    if ((st = cont_dense_lu(m2, w->bpA, w->bpip))) break;
    if ((st = cont_dense_lu_solve(m2, w->bpA, w->bpip, 0, 1, w->bpG))) break;
    for (int i = 0; i < m2; i++) z[i] += w->bpG[i];
    dn = cont_norm_inf(m2, w->bpG);
    if (!isfinite(dn)) {
      st = CONT_EFAILED;
      break;
    }
  }
  return st; /* x, p untouched */
}
