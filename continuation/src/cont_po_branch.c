/* cont_po_branch.c -- cycle continuation on the generic tracer
 * (cont/cont_po_branch.h). */
#include "cont/cont_po_branch.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_eig.h"
#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_po_branch_impl.h"
#include "cont_refuse.h"

const char *cont_po_sp_label(int type) {
  switch (type) {
  case CONT_PO_SP_LPC: return "LPC";
  case CONT_PO_SP_PD: return "PD";
  case CONT_PO_SP_NS: return "NS";
  case CONT_PO_SP_UZ: return "UZ";
  case CONT_PO_SP_IP: return "IP";
  case CONT_PO_SP_TP: return "TP";
  case CONT_PO_SP_START:
  case CONT_PO_SP_END: return "EP";
  default: return "";
  }
}

void cont_po_branch_params_default(cont_po_branch_params *par) {
  cont_curve_params_default(&par->curve);
  par->curve.h0 = 0.02;
  par->curve.hmax = 0.2;
  par->curve.max_points = 500;
  par->adapt_every = 5;
  par->tmax = 1e4;
  par->detect_lpc = par->detect_pd = par->detect_ns = 1;
  par->unit_tol = 1e-6;
  par->law_points = 8;
  par->hopf_eps = 1e-3;
  par->sparse = 1;
  par->event_fd_step = 1e-8;
}

/* y (tracer) -> w's orbit: U = y / cu, T, p_k. */
void cont_po_branch_load(cont_po_branch *b, const double *y) {
  cont_po *w = b->w;
  for (int i = 0; i < w->nu; i++) w->u[i] = y[i] / b->cu;
  w->T = y[w->nu];
  w->p[b->k] = y[w->nu + 1];
  if (b->nfree == 2) w->p[b->k2] = y[w->nu + 2];
}

/* w's orbit -> y (tracer). */
void cont_po_branch_store(const cont_po_branch *b, double *y) {
  const cont_po *w = b->w;
  for (int i = 0; i < w->nu; i++) y[i] = w->u[i] * b->cu;
  y[w->nu] = w->T;
  y[w->nu + 1] = w->p[b->k];
  if (b->nfree == 2) y[w->nu + 2] = w->p[b->k2];
}

/* Engine status -> callback convention: fatal only for a fatal callback. */
static int cb_code(int st) { return st == 0 ? 0 : st == CONT_ECALLBACK ? -1 : 1; }

/* y -> (ubuf, T, pbuf). */
static void unpack(cont_po_branch *b, const double *y) {
  cont_po *w = b->w;
  for (int i = 0; i < w->nu; i++) b->ubuf[i] = y[i] / b->cu;
  b->pbuf[b->k] = y[w->nu + 1];
  if (b->nfree == 2) b->pbuf[b->k2] = y[w->nu + 2];
}

/* g_0 of the orbit (ubuf, T, pbuf): the event equation of the
 * two-parameter mode. */
static int event_row(cont_po_branch *b, double T, double *g0) {
  cont_po *w = b->w;
  cont_po_orbit o = {w->n, w->N, w->m, w->mesh, b->ubuf, w->c, T, b->pbuf};
  int r = b->fn(&o, b->gbuf, b->user);
  *g0 = b->gbuf[0];
  return r;
}

/* H(y) = G(U, T, p) (and g_0 with two free parameters). */
static int po_H(const double *y, double *h, void *user) {
  cont_po_branch *b = user;
  cont_po *w = b->w;
  unpack(b, y);
  int st = cb_code(cont_po_sys_residual(w, b->ubuf, y[w->nu], b->pbuf, h));
  if (st || b->nfree == 1) return st;
  return event_row(b, y[w->nu], h + w->neq);
}

/* The g_0 row of DH by central differences (step event_fd_step max(1, |y_j|))
 * into b->gjac (M). */
static int event_gradient(cont_po_branch *b, const double *y) {
  double *yy = b->yfd, gp, gm;
  memcpy(yy, y, sizeof(double) * (size_t)b->M);
  for (int j = 0; j < b->M; j++) {
    double hj = b->par.event_fd_step * fmax(1.0, fabs(y[j])), r;
    yy[j] = y[j] + hj;
    unpack(b, yy);
    if ((r = event_row(b, yy[b->w->nu], &gp))) return r;
    yy[j] = y[j] - hj;
    unpack(b, yy);
    if ((r = event_row(b, yy[b->w->nu], &gm))) return r;
    yy[j] = y[j];
    b->gjac[j] = (gp - gm) / (2 * hj);
  }
  return 0;
}

static int po_DH(const double *y, double *DH, void *user) {
  cont_po_branch *b = user;
  cont_po *w = b->w;
  unpack(b, y);
  int st = cont_po_sys_jacobian(w, b->ubuf, y[w->nu], b->pbuf, b->nfree, b->kfree, DH,
                                b->Neq);
  if (st) return cb_code(st);
  for (int c = 0; c < w->nu; c++)
    for (int r = 0; r < w->neq; r++) DH[r + (size_t)b->Neq * c] /= b->cu;
  if (b->nfree == 1) return 0;
  if ((st = event_gradient(b, y))) return st;
  for (int j = 0; j < b->M; j++) DH[b->Neq - 1 + (size_t)b->Neq * j] = b->gjac[j];
  return 0;
}

/* Sparse DH = [A | bcol] (cont_po_sparse.c); event row into the last entry
 * of every column of A and of bcol. */
static int po_DHsp(const double *y, cont_csc *A, double *bcol, void *user) {
  cont_po_branch *b = user;
  cont_po *w = b->w;
  unpack(b, y);
  int st = cont_po_sys_jacobian_csc(w, b->ubuf, y[w->nu], b->pbuf, b->nfree, b->kfree,
                                    b->cu, A, bcol);
  if (st) return cb_code(st);
  if (b->nfree == 1) return 0;
  if ((st = event_gradient(b, y))) return st;
  for (int j = 0; j < b->Neq; j++) A->val[A->colptr[j + 1] - 1] = b->gjac[j];
  bcol[b->Neq - 1] = b->gjac[b->M - 1];
  return 0;
}

/* Multipliers of w's orbit without the trivial one -> b->mu (count n - 1). */
int cont_po_branch_multipliers(cont_po_branch *b, int *nu_unst) {
  int n = b->n, st, itr;
  if ((st = cont_po_floquet(b->w, b->mu_re, b->mu_im, &itr, NULL))) return st;
  b->itriv = itr;
  int q = 0, unst = 0;
  for (int i = 0; i < n; i++) {
    if (i == itr) continue;
    b->nt_re[q] = b->mu_re[i], b->nt_im[q] = b->mu_im[i];
    if (hypot(b->mu_re[i], b->mu_im[i]) > 1 + b->par.unit_tol) unst++;
    q++;
  }
  if (nu_unst) *nu_unst = unst;
  return CONT_SUCCESS;
}

/* PD: prod (1 + mu); NS: prod_{i<j} (mu_i mu_j - 1), complex arithmetic
 * (the product of a conjugate-closed set is real); *has_pair = a non-real
 * multiplier exists. */
static void period_tests(const cont_po_branch *b, double *pd, double *ns,
                         int *has_pair) {
  int m = b->n - 1;
  double pr = 1.0, pi = 0.0, nr = 1.0, ni = 0.0;
  *has_pair = 0;
  for (int i = 0; i < m; i++) {
    double ar = 1 + b->nt_re[i], ai = b->nt_im[i], t = pr * ar - pi * ai;
    pi = pr * ai + pi * ar, pr = t;
    if (fabs(b->nt_im[i]) > 1e-9 * fmax(1.0, fabs(b->nt_re[i]))) *has_pair = 1;
    for (int j = i + 1; j < m; j++) {
      double cr = b->nt_re[i] * b->nt_re[j] - b->nt_im[i] * b->nt_im[j] - 1.0;
      double ci = b->nt_re[i] * b->nt_im[j] + b->nt_im[i] * b->nt_re[j];
      double u = nr * cr - ni * ci;
      ni = nr * ci + ni * cr, nr = u;
    }
  }
  *pd = pr;
  *ns = b->n >= 3 ? nr : NAN;
}

static int po_monitor(const cont_curve_point *pt, double *tf, int *want,
                      void *user) {
  cont_po_branch *b = user;
  int st, has_pair;
  cont_po_branch_load(b, pt->y);
  if ((st = cont_po_branch_multipliers(b, NULL))) return cb_code(st);
  double pd, ns;
  period_tests(b, &pd, &ns, &has_pair);
  tf[0] = b->par.detect_lpc ? pt->t[b->w->nu + 1] : NAN;
  tf[1] = b->par.detect_pd ? pd : NAN;
  tf[2] = b->par.detect_ns ? ns : NAN;
  want[0] = b->par.detect_lpc, want[1] = b->par.detect_pd;
  want[2] = b->par.detect_ns && b->n >= 3 && has_pair;
  if (b->nuser > 0) {
    cont_po_orbit o;
    cont_po_get_orbit(b->w, &o);
    int r = b->fn(&o, tf + CONT_PO_NTF, b->user);
    if (r) return r;
    if (b->nfree == 2) want[CONT_PO_NTF] = 0; /* the constraint itself */
  }
  return 0;
}

/* NULL if par is acceptable, else a static text naming the field. */
static const char *branch_params_why(const cont_po_branch_params *p) {
  if (!(p->adapt_every >= 0)) return "adapt_every must be >= 0";
  if (!(p->event_fd_step > 0)) return "event_fd_step must be > 0";
  if (!(p->tmax > 0)) return "tmax must be > 0";
  if (!(p->unit_tol >= 0)) return "unit_tol must be >= 0";
  if (p->sparse != 0 && p->sparse != 1) return "sparse must be 0 or 1";
  if (!(p->law_points >= 4 && p->law_points <= 64))
    return "law_points must be in [4, 64]";
  if (!(p->hopf_eps > 0)) return "hopf_eps must be > 0";
  return cont_curve_params_check(&p->curve);
}

/* NULL if the arguments of branch_alloc are acceptable, else why not. */
static const char *branch_args_why(const cont_po *w, int k, int k2,
                                   int nuser, cont_po_user_fn fn) {
  if (!w) return "orbit workspace: NULL";
  if (k < 0 || k >= w->np) return "k must be a parameter index in [0, np)";
  if (nuser < 0) return "nuser must be >= 0";
  if (nuser > 0 && !fn) return "a user function is required when nuser > 0";
  if (k2 >= w->np || k2 == k)
    return "k2 must be a parameter index in [0, np) other than k";
  if (k2 >= 0 && nuser < 1) return "two-parameter mode needs nuser >= 1";
  return NULL;
}

static cont_po_branch *branch_alloc(cont_po *w, int k, int k2, int nuser,
                                    cont_po_user_fn fn, void *user,
                                    const cont_po_branch_params *par,
                                    int *status, const char **why) {
  cont_po_branch_params pd;
  if (par) pd = *par; else cont_po_branch_params_default(&pd);
  const char *bad = branch_args_why(w, k, k2, nuser, fn);
  if (!bad) bad = branch_params_why(&pd);
  if (bad) {
    cont_report_status(status, why, CONT_EINVAL, bad);
    return NULL;
  }
  cont_report_status(status, why, CONT_ENOMEM, "out of memory");
  cont_po_branch *b = calloc(1, sizeof *b);
  if (!b) return NULL;
  b->par = pd;
  b->w = w, b->k = k, b->k2 = k2, b->nuser = nuser, b->fn = fn, b->user = user;
  b->n = w->n, b->np = w->np, b->ntf = CONT_PO_NTF + nuser;
  b->nfree = k2 >= 0 ? 2 : 1;
  b->kfree[0] = k, b->kfree[1] = k2;
  b->M = w->neq + b->nfree, b->Neq = b->M - 1;
  b->cu = 1.0 / sqrt((double)(w->N * w->m + 1));
  cont_curve_params cp = b->par.curve;
  cp.max_points = 1 << 30; /* the branch counts its own rows across restarts */
  cont_curve_fns F = {b->Neq, po_H, po_DH, NULL, 0, b->ntf, po_monitor, NULL, b};
  if (b->par.sparse) {
    F.DH = NULL, F.DH_sparse = po_DHsp;
    F.nnz = cont_po_sys_nnz(w, b->nfree);
  }
  b->c = cont_curve_alloc(&F, &cp);
  if (!b->c || cont_po_branch_storage_alloc(b)) {
    cont_po_branch_free(b);
    return NULL;
  }
  cont_report_status(status, why, CONT_SUCCESS, "");
  return b;
}

cont_po_branch *cont_po_branch_alloc(cont_po *w, int k, int nuser,
                                     cont_po_user_fn fn, void *user,
                                     const cont_po_branch_params *par) {
  return branch_alloc(w, k, -1, nuser, fn, user, par, NULL, NULL);
}

cont_po_branch *cont_po_branch_alloc_status(cont_po *w, int k, int nuser,
                                            cont_po_user_fn fn, void *user,
                                            const cont_po_branch_params *par,
                                            int *status, const char **why) {
  return branch_alloc(w, k, -1, nuser, fn, user, par, status, why);
}

cont_po_branch *cont_po_branch_alloc2(cont_po *w, int k, int k2, int nuser,
                                      cont_po_user_fn fn, void *user,
                                      const cont_po_branch_params *par) {
  return cont_po_branch_alloc2_status(w, k, k2, nuser, fn, user, par, NULL,
                                      NULL);
}

cont_po_branch *cont_po_branch_alloc2_status(
    cont_po *w, int k, int k2, int nuser, cont_po_user_fn fn, void *user,
    const cont_po_branch_params *par, int *status, const char **why) {
  if (k2 < 0) {
    cont_report_status(status, why, CONT_EINVAL, "k2 must be a parameter index in "
               "[0, np) other than k");
    return NULL;
  }
  return branch_alloc(w, k, k2, nuser, fn, user, par, status, why);
}

void cont_po_branch_free(cont_po_branch *b) {
  if (!b) return;
  cont_curve_free(b->c);
  cont_po_branch_storage_free(b);
  free(b);
}

int cont_po_branch_set_pbox(cont_po_branch *b, double lo, double hi) {
  if (!b || !(lo < hi)) return CONT_EINVAL;
  return cont_curve_set_box(b->c, b->w->nu + 1, lo, hi);
}

int cont_po_branch_set_pbox2(cont_po_branch *b, double lo, double hi) {
  if (!b || b->nfree != 2 || !(lo < hi)) return CONT_EINVAL;
  return cont_curve_set_box(b->c, b->w->nu + 2, lo, hi);
}

/* Start the tracer at y0 along dir (both in b->ybuf / b->tbuf). */
static int start(cont_po_branch *b) {
  memcpy(b->pbuf, b->w->p, sizeof(double) * (size_t)b->np);
  cont_po_branch_reset_rows(b);
  int st = cont_curve_set(b->c, b->ybuf, b->tbuf);
  if (st) {
    b->stop_reason = CONT_CURVE_FAILED;
    return st;
  }
  cont_po_branch_load(b, cont_curve_y(b->c));
  if ((st = cont_po_sys_set_ref(b->w, b->w->u, b->w->p))) return st;
  b->since_adapt = 0;
  b->stop_reason = CONT_CURVE_RUNNING;
  return cont_po_branch_add_row(b, cont_curve_y(b->c), cont_curve_tf(b->c),
                                CONT_PO_SP_START, -1, CONT_SUCCESS);
}

int cont_po_branch_set_hopf(cont_po_branch *b, const double *x,
                            const double *p, double omega, const double *qr,
                            const double *qi) {
  if (!b || !x || !p || !qr || !qi || !(omega > 0)) return CONT_EINVAL;
  cont_po *w = b->w;
  int st = cont_po_init_hopf(w, x, p, qr, qi, omega, b->par.hopf_eps);
  if (st) return st;
  cont_po_branch_store(b, b->ybuf);
  for (int i = 0; i < w->nu; i++)
    b->tbuf[i] = (w->u[i] - x[i % b->n]) / b->par.hopf_eps * b->cu;
  for (int i = w->nu; i < b->M; i++) b->tbuf[i] = 0.0;
  return start(b);
}

int cont_po_branch_set_orbit(cont_po_branch *b, double dir) {
  if (!b || !(dir != 0)) return CONT_EINVAL;
  cont_po_branch_store(b, b->ybuf);
  memset(b->tbuf, 0, sizeof(double) * (size_t)b->M);
  b->tbuf[b->M - 1] = dir > 0 ? 1.0 : -1.0;
  return start(b);
}

int cont_po_hopf_vector(cont_eval *E, const double *x, const double *p,
                        double omega_hint, double *qr, double *qi,
                        double *omega) {
  if (!E || !x || !p || !qr || !qi) return CONT_EINVAL;
  int n = cont_eval_problem(E)->n, st, best = -1;
  if (n < 2) return CONT_EINVAL;
  double *J = malloc(sizeof(double) * (size_t)(n * n + 2 * n));
  cont_eig *eg = cont_eig_alloc(n, CONT_EIG_RIGHT);
  if (!J || !eg) {
    free(J), cont_eig_free(eg);
    return CONT_ENOMEM;
  }
  double *re = J + n * n, *im = re + n, dbest = INFINITY;
  st = cont_eval_jac(E, x, p, J);
  if (!st) st = cont_eig_dense(eg, J, re, im);
  for (int i = 0; !st && i < n; i++) {
    if (!(im[i] > 0)) continue;
    double d = omega_hint > 0 ? hypot(re[i], im[i] - omega_hint) : fabs(re[i]);
    if (d < dbest) dbest = d, best = i;
  }
  if (!st && best < 0) st = CONT_EFAILED;
  if (!st) {
    const double *V = cont_eig_right(eg);
    double a = 0, c = 0, d = 0;
    for (int r = 0; r < n; r++) {
      double vr = V[r + n * best], vi = V[r + n * (best + 1)];
      a += vr * vr, c += vi * vi, d += vr * vi;
    }
    /* e^{i th} q with Re . Im = 0: tan 2 th = -2 d / (a - c) */
    double th = 0.5 * atan2(-2 * d, a - c), cs = cos(th), sn = sin(th);
    double nrm = sqrt(a + c);
    for (int r = 0; r < n; r++) {
      double vr = V[r + n * best], vi = V[r + n * (best + 1)];
      qr[r] = (cs * vr - sn * vi) / nrm;
      qi[r] = (sn * vr + cs * vi) / nrm;
    }
    if (omega) *omega = im[best];
  }
  free(J);
  cont_eig_free(eg);
  return st;
}
