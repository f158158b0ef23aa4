/* cont_curve.c -- generic pseudo-arclength tracer (see cont/cont_curve.h). */
#include "cont/cont_curve.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_refuse.h"

/* Internal status: the angle between consecutive tangents was too large. */
#define CURVE_EANGLE (-1000)

struct cont_curve {
  cont_curve_fns F;
  cont_curve_params par;
  int N, M;                 /* equations, unknowns = N + 1 */
  double *block;            /* owns all double arrays below */
  double *y, *t, *tf;       /* accepted point */
  double *yp, *tp, *tfp;    /* previous accepted point */
  double *yw, *tw, *tfw;    /* work point (trial step or location iterate) */
  double *y0;               /* start point (closed-curve test) */
  double *hres;             /* N: residual */
  double *DH;               /* N x M dense Jacobian */
  double *Mat;              /* M x M bordered matrix / LU */
  int *ipiv;
  double *rhs, *sol;        /* M */
  double *fdy, *fh1, *fh2;  /* FD scratch */
  int *want, *want_acc;      /* monitor flags; copy for the accepted point */
  double *lo, *hi;          /* box per component */
  double *ek;               /* M: unit vector of an edge step */
  double *reshist;          /* newton_maxit + 1 residual norms */
  cont_curve_failure_info fail;
  /* sparse path */
  cont_csc *A, *Mb;
  double *bcol;
  cont_splu *lu;
  /* facts about the work point */
  double det_sign, log_abs_det;
  int nit;
  /* state */
  double h, maxdist0;
  int npoints, stop_reason, is_set;
  int on_edge;              /* box_on_edge: the accepted point is the edge
                               point ending the run */
  int clamp_k;              /* corrector: component held at clamp_v (-1) */
  double clamp_v;
  /* events of the last step */
  int nev;
  int *ev_which, *ev_status;
  double *ev_s, *ev_y, *ev_t, *ev_tf;
  /* location: the best corrected iterate so far (smallest |tf[i]|) */
  double *yb, *tb, *tfb;
  double s_last;             /* arclength of the last accepted step */
  double *rscale;           /* N: size of the terms of H (weighted residual) */
  double *t0;               /* M: tangent at the start (closed-curve test) */
  int dh_valid;             /* DH holds a Jacobian (rscale can be formed) */
  /* arclength weights (cont_curve_set_weights): w[j] > 0, or NULL = all 1;
   * wv: M scratch for a weighted constraint row W v */
  double *w, *wv, *wbuf;
  long n_newton, n_corr_fail, n_reject, n_steps; /* cont_curve_get_* */
};

void cont_curve_params_default(cont_curve_params *par) {
  par->h0 = 1e-2;
  par->hmin = 1e-9;
  par->hmax = 0.1;
  par->grow = 1.5;
  par->shrink = 0.5;
  par->nit_fast = 3;
  par->nit_slow = 6;
  par->newton_maxit = 10;
  par->tol_res = 1e-10;
  par->tol_step = 1e-10;
  par->max_angle = 0.35;
  par->max_points = 2000;
  par->fd_step = 6e-6;
  par->loc_tol = 1e-13;
  par->loc_maxit = 60;
  par->closed_frac = 0.5;
  par->sparse_band_max = 32;
  par->box_on_edge = 0;
  par->hmax_rel_index = -1;
  par->refine = 1;
  par->refine_hmin = 1e-4;
  par->refine_max = 24;
  par->angle_target = 0.5 * par->max_angle;
}

const char *cont_curve_params_check(const cont_curve_params *p) {
  if (!p) return "parameters: NULL";
  if (!(p->h0 > 0) || !(p->hmin > 0)) return "h0 and hmin must be > 0";
  if (!(p->h0 >= p->hmin)) return "h0 (initial step) is below hmin";
  if (!(p->hmax >= p->h0)) return "hmax (maximum step) is below h0 (initial "
                                  "step)";
  if (!(p->grow >= 1)) return "grow must be >= 1";
  if (!(p->shrink > 0 && p->shrink < 1)) return "shrink must be in (0, 1)";
  if (!(p->nit_fast >= 0 && p->nit_slow > p->nit_fast))
    return "need 0 <= nit_fast < nit_slow";
  if (!(p->newton_maxit >= 1)) return "newton_maxit must be >= 1";
  if (!(p->tol_res > 0 && p->tol_step > 0)) return "tol_res and tol_step "
                                                   "must be > 0";
  if (!(p->max_angle > 0)) return "max_angle must be > 0";
  if (!(p->max_points >= 1)) return "max_points must be >= 1";
  if (!(p->fd_step > 0)) return "fd_step must be > 0";
  if (!(p->loc_tol > 0 && p->loc_maxit >= 1))
    return "loc_tol must be > 0 and loc_maxit >= 1";
  if (!(p->closed_frac > 0)) return "closed_frac must be > 0";
  if (!(p->sparse_band_max >= 0)) return "sparse_band_max must be >= 0";
  if (p->box_on_edge != 0 && p->box_on_edge != 1) return "box_on_edge must "
                                                         "be 0 or 1";
  if ((p->refine != 0 && p->refine != 1) ||
      p->hmax_rel_index < CONT_CURVE_REL_LAST)
    return "refine must be 0 or 1 and hmax_rel_index >= -2";
  if (!(p->refine_hmin > 0) || p->refine_max < 0)
    return "refine_hmin must be > 0 and refine_max >= 0";
  if (!(p->angle_target >= 0)) return "angle_target must be >= 0";
  return NULL;
}

static const char *fns_check(const cont_curve_fns *fns) {
  if (!fns) return "functions: NULL";
  if (fns->N < 1) return "N must be >= 1";
  if (!fns->H) return "H is required";
  if (fns->ntf < 0) return "ntf must be >= 0";
  if (fns->ntf > 0 && !fns->monitor) return "a monitor is required when "
                                           "ntf > 0";
  if (fns->DH_sparse && fns->nnz < 1) return "nnz must be >= 1 with "
                                             "DH_sparse";
  return NULL;
}

static int c_par_index_bad(const cont_curve_params *p, int N) {
  return p->hmax_rel_index > N;
}

void cont_curve_free(cont_curve *c) {
  if (!c) return;
  free(c->block);
  free(c->yb);
  free(c->ipiv);
  free(c->want);
  free(c->ev_which);
  free(c->ev_status);
  free(c->wv);
  free(c->wbuf);
  if (c->A) cont_csc_free(c->A);
  if (c->Mb) cont_csc_free(c->Mb);
  if (c->lu) cont_splu_free(c->lu);
  free(c);
}

/* The work arrays inside the one block b (sizes as counted in _alloc). */
static void carve(cont_curve *c, double *b, size_t N, size_t M, size_t T) {
  c->want_acc = c->want + T + 1;
  c->t = b += M;
  c->yp = b += M;
  c->tp = b += M;
  c->yw = b += M;
  c->tw = b += M;
  c->y0 = b += M;
  c->rhs = b += M;
  c->sol = b += M;
  c->fdy = b += M;
  c->lo = b += M;
  c->hi = b += M;
  c->ek = b += M;
  c->tf = b += M;
  c->tfp = b += T;
  c->tfw = b += T;
  c->hres = b += T;
  c->fh1 = b += N;
  c->fh2 = b += N;
  c->DH = b += N;
  c->Mat = b += N * M;
  c->reshist = b += M * M;
  c->ev_s = b += c->par.newton_maxit + 1;
  c->ev_y = b += T;
  c->ev_t = b += T * M;
  c->ev_tf = b += T * M;
  c->bcol = b += T * T;
  c->tb = c->yb + M;
  c->tfb = c->tb + M;
  c->rscale = c->tfb + T;
  c->t0 = c->rscale + N;
}

cont_curve *cont_curve_alloc(const cont_curve_fns *fns,
                             const cont_curve_params *par) {
  return cont_curve_alloc_status(fns, par, NULL, NULL);
}

cont_curve *cont_curve_alloc_status(const cont_curve_fns *fns,
                                    const cont_curve_params *par, int *status,
                                    const char **why) {
  const char *bad = fns_check(fns);
  cont_curve_params pd;
  cont_curve_params_default(&pd);
  if (!bad) bad = cont_curve_params_check(par ? par : &pd);
  if (bad) {
    cont_report_status(status, why, CONT_EINVAL, bad);
    return NULL;
  }
  cont_report_status(status, why, CONT_ENOMEM, "out of memory");
  cont_curve *c = calloc(1, sizeof *c);
  if (!c) return NULL;
  if (c_par_index_bad(par ? par : &pd, fns->N)) {
    cont_report_status(status, why, CONT_EINVAL, "hmax_rel_index must be < N + 1");
    return NULL;
  }
  c->F = *fns;
  c->par = par ? *par : pd;
  size_t N = (size_t)fns->N, M = N + 1, T = (size_t)fns->ntf;
  c->N = (int)N;
  c->M = (int)M;
  size_t nd = 13 * M + 3 * T + 3 * N + N * M + M * M +
              (size_t)c->par.newton_maxit + 1 + T * (2 * M + T + 1) + N;
  double *b = calloc(nd, sizeof(double));
  c->y = c->block = b;
  c->ipiv = calloc(M, sizeof(int));
  c->want = calloc(2 * (T + 1), sizeof(int));
  c->ev_which = calloc(T + 1, sizeof(int));
  c->ev_status = calloc(T + 1, sizeof(int));
  c->yb = calloc(3 * M + T + N + 1, sizeof(double));
  c->wv = calloc(2 * M, sizeof(double));
  if (!b || !c->ipiv || !c->want || !c->ev_which || !c->ev_status || !c->yb ||
      !c->wv) {
    cont_curve_free(c);
    return NULL;
  }
  carve(c, b, N, M, T);
  for (size_t k = 0; k < M; k++) {
    c->lo[k] = -INFINITY;
    c->hi[k] = INFINITY;
  }
  if (fns->DH_sparse) {
    c->A = cont_csc_alloc(c->N, fns->nnz);
    cont_splu_params lp;
    cont_splu_params_default(&lp);
    lp.band_max = c->par.sparse_band_max;
    c->lu = cont_splu_alloc_params(&lp);
    if (!c->A || !c->lu) {
      cont_curve_free(c);
      return NULL;
    }
  }
  c->fail.res = c->reshist;
  c->fail.what = "";
  c->clamp_k = -1;
  cont_report_status(status, why, CONT_SUCCESS, "");
  return c;
}

int cont_curve_set_box(cont_curve *c, int k, double lo, double hi) {
  if (!c || k < 0 || k >= c->M || !(lo < hi)) return CONT_EINVAL;
  c->lo[k] = lo;
  c->hi[k] = hi;
  return CONT_SUCCESS;
}

static int cb_status(int rc) {
  if (rc == 0) return CONT_SUCCESS;
  return rc > 0 ? CONT_ERECOVER : CONT_ECALLBACK;
}

/* The arclength inner product <a, b>_W = sum_j w_j a_j b_j (plain dot
 * product without weights, bit for bit) and its norm. */
static double wdot(const cont_curve *c, const double *a, const double *b) {
  if (!c->w) return cont_dot(c->M, a, b);
  double s = 0.0;
  for (int j = 0; j < c->M; j++) s += c->w[j] * a[j] * b[j];
  return s;
}

static double wnorm(const cont_curve *c, const double *a) {
  return sqrt(wdot(c, a, a));
}

/* |a - b|_W */
static double wdist(const cont_curve *c, const double *a, const double *b) {
  double d = 0.0;
  for (int j = 0; j < c->M; j++)
    d += (c->w ? c->w[j] : 1.0) * (a[j] - b[j]) * (a[j] - b[j]);
  return sqrt(d);
}

/* The constraint row W v of the pseudo-arclength equation
 * <v, y - y_k>_W = s (v itself without weights). */
static const double *wrow(cont_curve *c, const double *v, double *out) {
  if (!c->w) return v;
  for (int j = 0; j < c->M; j++) out[j] = c->w[j] * v[j];
  return out;
}

static int eval_H(cont_curve *c, const double *y, double *h) {
  int st = cb_status(c->F.H(y, h, c->F.user));
  if (st) return st;
  for (int i = 0; i < c->N; i++)
    if (!isfinite(h[i])) return CONT_ENAN;
  return CONT_SUCCESS;
}

/* DH by central differences: h_j = fd_step * max(1, |y_j|). */
static int DH_fd(cont_curve *c, const double *y) {
  int N = c->N, M = c->M, st;
  memcpy(c->fdy, y, sizeof(double) * M);
  for (int j = 0; j < M; j++) {
    double hj = c->par.fd_step * (fabs(y[j]) > 1 ? fabs(y[j]) : 1.0);
    c->fdy[j] = y[j] + hj;
    if ((st = eval_H(c, c->fdy, c->fh1))) return st;
    c->fdy[j] = y[j] - hj;
    if ((st = eval_H(c, c->fdy, c->fh2))) return st;
    c->fdy[j] = y[j];
    for (int i = 0; i < N; i++)
      c->DH[i + (size_t)j * N] = (c->fh1[i] - c->fh2[i]) / (2 * hj);
  }
  return CONT_SUCCESS;
}

static int eval_DH_raw(cont_curve *c, const double *y);

/* DH(y), and the term sizes rscale of H at y from it (cont_dense.h). */
static int eval_DH(cont_curve *c, const double *y) {
  int st = eval_DH_raw(c, y);
  c->dh_valid = st == CONT_SUCCESS;
  if (st) return st;
  if (c->F.DH_sparse) cont_csc_row_scale(c->A, c->bcol, y, c->rscale);
  else cont_dense_row_scale(c->N, c->M, c->DH, y, c->rscale);
  return CONT_SUCCESS;
}

static int eval_DH_raw(cont_curve *c, const double *y) {
  int st;
  if (c->F.DH_sparse) {
    st = cb_status(c->F.DH_sparse(y, c->A, c->bcol, c->F.user));
    return st;
  }
  if (c->F.DH) {
    st = cb_status(c->F.DH(y, c->DH, c->F.user));
    if (st) return st;
    for (int i = 0; i < c->N * c->M; i++)
      if (!isfinite(c->DH[i])) return CONT_ENAN;
    return CONT_SUCCESS;
  }
  return DH_fd(c, y);
}

/* Solve [DH; v^T] sol = rhs with the current DH; records det (dense). */
static int solve_bordered(cont_curve *c, const double *v) {
  int N = c->N, M = c->M, st;
  if (c->F.DH_sparse) {
    st = cont_csc_border(c->A, 1, c->bcol, v, &v[N], &c->Mb);
    if (st) return st;
    st = cont_splu_factor(c->lu, c->Mb);
    double mant = 0.0, ex = 0.0;
    if (cont_splu_det(c->lu, &mant, &ex) == CONT_SUCCESS && mant != 0.0) {
      c->det_sign = mant > 0 ? 1.0 : -1.0;
      c->log_abs_det = log(fabs(mant)) + ex * log(10.0);
    } else {
      c->det_sign = 0.0;
      c->log_abs_det = NAN;
    }
    if (st) return st;
    return cont_splu_solve(c->lu, 0, c->rhs, c->sol);
  }
  for (int j = 0; j < M; j++) {
    memcpy(&c->Mat[(size_t)j * M], &c->DH[(size_t)j * N], sizeof(double) * N);
    c->Mat[N + (size_t)j * M] = v[j];
  }
  if ((st = cont_dense_lu(M, c->Mat, c->ipiv))) {
    c->det_sign = 0.0;
    c->log_abs_det = -INFINITY;
    return st;
  }
  cont_dense_lu_det(M, c->Mat, c->ipiv, &c->det_sign, &c->log_abs_det);
  memcpy(c->sol, c->rhs, sizeof(double) * M);
  return cont_dense_lu_solve(M, c->Mat, c->ipiv, 0, 1, c->sol);
}

/* Newton on H(y) = 0, v.(y - anchor) = s.  y in/out.  Residual norms go to
 * reshist / fail.nres. */
static int corrector_run(cont_curve *c, double *y, const double *anchor,
                         const double *v, double s, int *iters);

static int corrector(cont_curve *c, double *y, const double *anchor,
                     const double *v, double s, int *iters) {
  int st = corrector_run(c, y, anchor, v, s, iters);
  if (st) c->n_corr_fail++;
  return st;
}

static int corrector_run(cont_curve *c, double *y, const double *anchor,
                         const double *v, double s, int *iters) {
  int N = c->N, M = c->M, st;
  double dn = INFINITY, dn_prev = INFINITY;
  c->fail.nres = 0;
  for (int it = 0;; it++) {
    if ((st = eval_H(c, y, c->hres))) return st;
    c->reshist[c->fail.nres++] = cont_norm_inf(N, c->hres);
    /* weighted residual |H_i| / (1 + sum_j |DH_ij| |y_j|) (cont_dense.h),
     * the term sizes from the latest DH (none yet at the very start) */
    double rn = c->dh_valid ? cont_res_scaled(N, c->hres, c->rscale)
                            : c->reshist[c->fail.nres - 1];
    /* converged: residual and correction small; or residual small and the
     * corrections stopped contracting (rounding floor: near a branch point
     * the bordered matrix is nearly singular and amplifies the rounding of
     * H into corrections along the crossing branch that never shrink) */
    double gap = s, ytol = c->par.tol_step * (1 + cont_norm_inf(M, y));
    for (int j = 0; j < M; j++) gap -= v[j] * (y[j] - anchor[j]);
    /* a point that already satisfies both equations (e.g. a location
     * iterate on a straight branch) is accepted as it is: a Newton step
     * from it would only amplify rounding where [DH; v^T] is singular */
    if (rn <= c->par.tol_res &&
        ((it == 0 && fabs(gap) <= ytol) ||
         (it > 0 && (dn <= ytol || (it > 1 && dn > 0.25 * dn_prev))))) {
      if (iters) *iters = it;
      return CONT_SUCCESS;
    }
    dn_prev = dn;
    if (it == c->par.newton_maxit) return CONT_EMAXITER;
    if ((st = eval_DH(c, y))) return st;
    for (int i = 0; i < N; i++) c->rhs[i] = -c->hres[i];
    c->rhs[N] = gap;
    c->n_newton++;
    if ((st = solve_bordered(c, v))) {
      /* exactly singular bordered matrix (a branch point hit exactly) at a
       * point that already satisfies both equations: accept it */
      if (st == CONT_ESING && rn <= c->par.tol_res && fabs(gap) <= ytol) {
        if (iters) *iters = it;
        return CONT_SUCCESS;
      }
      return st;
    }
    for (int j = 0; j < M; j++) y[j] += c->sol[j];
    /* an edge step: the constraint row fixes y[k]; keep it exactly on the
     * edge, where rounding of the solve could push it past */
    if (c->clamp_k >= 0) y[c->clamp_k] = c->clamp_v;
    dn = cont_norm_inf(M, c->sol);
    if (!isfinite(dn)) return CONT_EFAILED;
  }
}

/* Unit tangent at y, oriented along vref: [DH(y); vref^T] tau = e_M.
 * Leaves DH(y) in c->DH and det[DH; t^T] in det_sign/log_abs_det. */
static int tangent(cont_curve *c, const double *y, const double *vref,
                   double *t) {
  int N = c->N, M = c->M, st;
  if ((st = eval_DH(c, y))) return st;
  memset(c->rhs, 0, sizeof(double) * M);
  c->rhs[N] = 1.0;
  /* row W vref: <vref, tau>_W = 1 > 0 orients tau along vref */
  if ((st = solve_bordered(c, wrow(c, vref, c->wv + M)))) return st;
  double nr = wnorm(c, c->sol);
  if (!(nr > 0) || !isfinite(nr)) return CONT_ESING;
  for (int j = 0; j < M; j++) t[j] = c->sol[j] / nr;
  /* tau = cof / det_M, so det [DH; t^T] = cof . t = det_M |tau| */
  c->log_abs_det += log(nr);
  return CONT_SUCCESS;
}

static int call_monitor(cont_curve *c, const double *y, const double *t,
                        int index, double s, double *tf) {
  if (c->F.ntf == 0 || !c->F.monitor) return CONT_SUCCESS;
  cont_curve_point pt = {c->N, y, t, index, s, c->nit, c->det_sign,
                         c->log_abs_det, NULL, NULL, NULL};
  if (c->F.DH_sparse) {
    pt.DHA = c->A;
    pt.DHb = c->bcol;
  } else {
    pt.DH = c->DH;
  }
  for (int i = 0; i < c->F.ntf; i++) c->want[i] = 1;
  return cb_status(c->F.monitor(&pt, tf, c->want, c->F.user));
}

int cont_curve_correct(cont_curve *c, double *y, const double *anchor,
                       const double *v, double s, int *iters) {
  if (!c || !y || !anchor || !v) return CONT_EINVAL;
  return corrector(c, y, anchor, v, s, iters);
}

static void set_failure(cont_curve *c, int st, const char *what) {
  c->fail.status = st;
  c->fail.h_last = c->h;
  c->fail.what = what;
  c->stop_reason = CONT_CURVE_FAILED;
}

void cont_curve_reset(cont_curve *c) {
  if (!c) return;
  c->is_set = 0;
  c->nev = 0;
  c->npoints = 0;
}

int cont_curve_set(cont_curve *c, const double *y0, const double *dir) {
  if (!c) return CONT_EINVAL;
  cont_curve_reset(c); /* a failed set leaves no curve to iterate on */
  const char *bad = "start point: invalid point or direction (NULL, zero "
                    "or not finite)";
  if (!y0 || !dir) {
    set_failure(c, CONT_EINVAL, bad);
    return CONT_EINVAL;
  }
  int M = c->M, st;
  double nd = cont_norm2(M, dir);
  if (!(nd > 0) || !isfinite(nd)) {
    set_failure(c, CONT_EINVAL, bad);
    return CONT_EINVAL;
  }
  for (int j = 0; j < M; j++) {
    if (!isfinite(y0[j])) {
      set_failure(c, CONT_EINVAL, bad);
      return CONT_EINVAL;
    }
    c->tp[j] = dir[j] / nd;
    c->yw[j] = y0[j];
  }
  c->is_set = 0;
  c->dh_valid = 0;
  c->nev = 0;
  c->h = c->par.h0;
  c->fail.status = 0;
  c->fail.nres = 0;
  c->fail.what = "";
  st = corrector(c, c->yw, y0, c->tp, 0.0, &c->nit);
  if (st) {
    set_failure(c, st, "start point: corrector failed");
    return st;
  }
  if ((st = tangent(c, c->yw, c->tp, c->t))) {
    set_failure(c, st, "start point: tangent failed (singular)");
    return st;
  }
  memcpy(c->y, c->yw, sizeof(double) * M);
  memcpy(c->y0, c->yw, sizeof(double) * M);
  memcpy(c->t0, c->t, sizeof(double) * M);
  if ((st = call_monitor(c, c->y, c->t, 0, 0.0, c->tf))) {
    set_failure(c, st, "start point: monitor failed");
    return st;
  }
  memcpy(c->want_acc, c->want, sizeof(int) * c->F.ntf);
  c->npoints = 1;
  c->s_last = 0.0;
  c->on_edge = 0;
  c->maxdist0 = 0.0;
  c->stop_reason = CONT_CURVE_RUNNING;
  c->is_set = 1;
  return CONT_SUCCESS;
}

/* One trial step of size h from (y, t) into (yw, tw, tfw). */
static int try_step(cont_curve *c, double h) {
  int M = c->M, st;
  for (int j = 0; j < M; j++) c->yw[j] = c->y[j] + h * c->t[j];
  if ((st = corrector(c, c->yw, c->y, wrow(c, c->t, c->wv), h, &c->nit)))
    return st;
  if ((st = tangent(c, c->yw, c->t, c->tw))) return st;
  if (wdot(c, c->tw, c->t) < cos(c->par.max_angle)) return CURVE_EANGLE;
  return call_monitor(c, c->yw, c->tw, c->npoints, h, c->tfw);
}

/* box_on_edge: the component the predictor y + h t leaves first (from
 * inside the box) and the arclength s_edge (< h) to that edge along t;
 * -1 if the predictor stays inside. */
static int box_exit_step(const cont_curve *c, double h, double *s_edge,
                         double *edge) {
  int kbest = -1;
  double sbest = h;
  for (int k = 0; k < c->M; k++) {
    double yk = c->y[k], tk = c->t[k], e;
    if (yk < c->lo[k] || yk > c->hi[k]) return -1; /* not inside: no edge */
    if (tk > 0 && yk + h * tk > c->hi[k]) e = c->hi[k];
    else if (tk < 0 && yk + h * tk < c->lo[k]) e = c->lo[k];
    else continue;
    double s = (e - yk) / tk;
    if (s < sbest) {
      sbest = s;
      kbest = k;
      *edge = e;
    }
  }
  *s_edge = sbest;
  return kbest;
}

/* Trial step onto the box edge y[k] = edge (predictor y + s t): Newton with
 * e_k . (y - y_k) = edge - y_k, y[k] held at the edge. */
static int try_edge_step(cont_curve *c, int k, double s, double edge) {
  int M = c->M, st;
  for (int j = 0; j < M; j++) c->yw[j] = c->y[j] + s * c->t[j];
  c->yw[k] = edge;
  double *ek = c->ek;
  memset(ek, 0, sizeof(double) * M);
  ek[k] = 1.0;
  c->clamp_k = k;
  c->clamp_v = edge;
  st = corrector(c, c->yw, c->y, ek, edge - c->y[k], &c->nit);
  c->clamp_k = -1;
  if (st) return st;
  if ((st = tangent(c, c->yw, c->t, c->tw))) return st;
  if (wdot(c, c->tw, c->t) < cos(c->par.max_angle)) return CURVE_EANGLE;
  double arc = wdot(c, c->t, c->yw) - wdot(c, c->t, c->y);
  return call_monitor(c, c->yw, c->tw, c->npoints, arc, c->tfw);
}

static int is_fatal(int st) {
  return st == CONT_ECALLBACK || st == CONT_ENOMEM || st == CONT_EINVAL ||
         st == CONT_ELAPACK;
}

static void swap_ptr(double **a, double **b) {
  double *t = *a;
  *a = *b;
  *b = t;
}

/* Point at arclength s from (yp, tp) towards y: corrected, tangent and all
 * test functions recomputed (into yw, tw, tfw). */
static int point_at(cont_curve *c, double s, double s1) {
  int M = c->M, st;
  for (int j = 0; j < M; j++)
    c->yw[j] = c->yp[j] + (s / s1) * (c->y[j] - c->yp[j]);
  if ((st = corrector(c, c->yw, c->yp, wrow(c, c->tp, c->wv), s, &c->nit)))
    return st;
  if ((st = tangent(c, c->yw, c->tp, c->tw)) == CONT_ESING) {
    /* exactly singular [DH; t^T]: we sit on a branch point; the previous
     * tangent stands in and the determinant is reported as exactly 0 */
    memcpy(c->tw, c->tp, sizeof(double) * M);
    c->det_sign = 0.0;
    c->log_abs_det = -INFINITY;
  } else if (st) {
    return st;
  } else if (wdot(c, c->tw, c->tp) < cos(2 * c->par.max_angle)) {
    /* next to a branch point [DH; t^T] is nearly singular and the computed
     * tangent is any vector of the two-dimensional null space of DH; inside
     * an accepted step the tangent turns by less than max_angle, so the
     * interpolated tangent of the step stands in */
    for (int j = 0; j < M; j++)
      c->tw[j] = c->tp[j] + (s / s1) * (c->t[j] - c->tp[j]);
    double nt = wnorm(c, c->tw);
    for (int j = 0; j < M; j++) c->tw[j] /= nt;
  }
  return call_monitor(c, c->yw, c->tw, -1, s, c->tfw);
}

static void keep_best(cont_curve *c, double s, double *s_best) {
  memcpy(c->yb, c->yw, sizeof(double) * c->M);
  memcpy(c->tb, c->tw, sizeof(double) * c->M);
  memcpy(c->tfb, c->tfw, sizeof(double) * c->F.ntf);
  *s_best = s;
}

/* Illinois regula falsi for the zero of tf[i] on s in [0, s1].  On
 * failure (e.g. the corrector no longer converges within its limit next to
 * a branch point, where two branches cut the constraint plane close
 * together) *have_best says whether yw/tw/tfw hold the best corrected
 * iterate (smallest |tf[i]|), the approximation handed to the event. */
static int locate(cont_curve *c, int i, double *s_out, int *have_best) {
  double s1 = wdot(c, c->tp, c->y) - wdot(c, c->tp, c->yp);
  double sa = 0.0, fa = c->tfp[i], sb = s1, fb = c->tf[i];
  double sc = sb, sprev = NAN, fbest = INFINITY, sbest = sb;
  int side = 0, st = CONT_EMAXITER;
  *have_best = 0;
  for (int it = 0; it < c->par.loc_maxit; it++) {
    sc = (sa * fb - sb * fa) / (fb - fa);
    if (!(sc > fmin(sa, sb) && sc < fmax(sa, sb))) sc = 0.5 * (sa + sb);
    int pst = point_at(c, sc, s1);
    if (pst) {
      st = pst;
      break;
    }
    double fc = c->tfw[i];
    if (fabs(fc) < fbest) {
      fbest = fabs(fc);
      keep_best(c, sc, &sbest);
    }
    if (fc == 0.0 || fabs(sc - sprev) <= c->par.loc_tol * fabs(s1) ||
        fabs(sb - sa) <= c->par.loc_tol * fabs(s1)) {
      st = CONT_SUCCESS;
      break;
    }
    sprev = sc;
    if ((fc < 0) == (fb < 0)) {
      sb = sc;
      fb = fc;
      if (side == 1) fa *= 0.5;
      side = 1;
    } else {
      sa = sc;
      fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    }
  }
  *s_out = sc;
  if (st && isfinite(fbest) && !is_fatal(st)) {
    memcpy(c->yw, c->yb, sizeof(double) * c->M);
    memcpy(c->tw, c->tb, sizeof(double) * c->M);
    memcpy(c->tfw, c->tfb, sizeof(double) * c->F.ntf);
    *s_out = sbest;
    *have_best = 1;
  }
  return st;
}

static void store_event(cont_curve *c, int which, int status, double s,
                        const double *y, const double *t, const double *tf) {
  int k = c->nev++, M = c->M, T = c->F.ntf;
  c->ev_which[k] = which;
  c->ev_status[k] = status;
  c->ev_s[k] = s;
  memcpy(&c->ev_y[(size_t)k * M], y, sizeof(double) * M);
  memcpy(&c->ev_t[(size_t)k * M], t, sizeof(double) * M);
  memcpy(&c->ev_tf[(size_t)k * T], tf, sizeof(double) * T);
}

static void sort_events(cont_curve *c) {
  int M = c->M, T = c->F.ntf;
  for (int a = 1; a < c->nev; a++)
    for (int b = a; b > 0 && c->ev_s[b] < c->ev_s[b - 1]; b--) {
      int iw = c->ev_which[b]; c->ev_which[b] = c->ev_which[b - 1]; c->ev_which[b - 1] = iw;
      int is = c->ev_status[b]; c->ev_status[b] = c->ev_status[b - 1]; c->ev_status[b - 1] = is;
      double ds = c->ev_s[b]; c->ev_s[b] = c->ev_s[b - 1]; c->ev_s[b - 1] = ds;
      for (int j = 0; j < M; j++) {
        double *u = &c->ev_y[(size_t)b * M + j], *v = u - M, tmp = *u;
        *u = *v; *v = tmp;
        u = &c->ev_t[(size_t)b * M + j]; v = u - M; tmp = *u; *u = *v; *v = tmp;
      }
      for (int j = 0; j < T; j++) {
        double *u = &c->ev_tf[(size_t)b * T + j], *v = u - T, tmp = *u;
        *u = *v; *v = tmp;
      }
    }
}

static int sign_changed(double a, double b) {
  return a != 0.0 && ((a < 0 && b >= 0) || (a > 0 && b <= 0));
}

/* Locate every requested sign change between (yp) and (y), then report. */
static int handle_events(cont_curve *c) {
  int T = c->F.ntf, M = c->M, st;
  c->nev = 0;
  /* locating calls the monitor again, which rewrites want[] */
  memcpy(c->want_acc, c->want, sizeof(int) * T);
  for (int i = 0; i < T; i++) {
    if (!c->want_acc[i] || !isfinite(c->tfp[i]) || !isfinite(c->tf[i]) ||
        !sign_changed(c->tfp[i], c->tf[i]))
      continue;
    double s = 0.0;
    if (c->tf[i] == 0.0) {
      store_event(c, i, CONT_SUCCESS, wdot(c, c->tp, c->y) -
                  wdot(c, c->tp, c->yp), c->y, c->t, c->tf);
      continue;
    }
    int have_best = 0;
    st = locate(c, i, &s, &have_best);
    if (is_fatal(st)) return st;
    if (st == CONT_SUCCESS || have_best)
      store_event(c, i, st, s, c->yw, c->tw, c->tfw);
    else store_event(c, i, st, s, c->y, c->t, c->tf);
  }
  sort_events(c);
  if (!c->F.event) return CONT_SUCCESS;
  for (int k = 0; k < c->nev; k++) {
    const double *ye = &c->ev_y[(size_t)k * M], *te = &c->ev_t[(size_t)k * M];
    /* refresh DH (and det) at the event point for the callback */
    memcpy(c->yw, ye, sizeof(double) * M);
    st = tangent(c, c->yw, te, c->tw);
    if (st == CONT_ESING) { /* exactly at a branch point: DH is still fresh */
      c->det_sign = 0.0;
      c->log_abs_det = -INFINITY;
    } else if (st) {
      return st;
    }
    cont_curve_point pt = {c->N, ye, te, -1, c->ev_s[k], 0, c->det_sign,
                           c->log_abs_det, NULL, NULL, NULL};
    if (c->F.DH_sparse) {
      pt.DHA = c->A;
      pt.DHb = c->bcol;
    } else {
      pt.DH = c->DH;
    }
    st = c->F.event(&pt, c->ev_which[k], c->ev_status[k],
                    &c->ev_tf[(size_t)k * T], c->F.user);
    if (st < 0) return CONT_ECALLBACK;
  }
  return CONT_SUCCESS;
}

/* Does the parabola through (-s_pp, fpp), (0, fp), (h, fw) (previous,
 * current and trial point) have its extremum strictly inside (0, h) with
 * the sign opposite to fp and fw? */
static int parabola_hides_zeros(double fpp, double fp, double fw,
                                double s_pp, double h) {
  double d1 = (fp - fpp) / s_pp, d2 = (fw - fp) / h;
  double cq = (d2 - d1) / (h + s_pp), bq = d1 + cq * s_pp;
  if (!(cq != 0.0) || !isfinite(cq)) return 0;
  double sx = -bq / (2 * cq);
  if (!(sx > 0 && sx < h)) return 0;
  double fx = fp - bq * bq / (4 * cq);
  return fp > 0 ? fx < 0 : fx > 0;
}

/* Step control (cont_curve.h): is the trial step (y -> yw, arclength h)
 * suspect of having crossed zeros its end values do not show? */
static int step_suspect(const cont_curve *c, double h) {
  int nchange = 0;
  for (int i = 0; i < c->F.ntf; i++) {
    double fp = c->tf[i], fw = c->tfw[i];
    /* only test functions the monitor wants at either end (a test switched
     * off, or vetoed at both ends, cannot hide a wanted zero) */
    if (!c->want_acc[i] && !c->want[i]) continue;
    if (!isfinite(fp) || !isfinite(fw)) continue;
    if (sign_changed(fp, fw)) {
      nchange++;
      continue;
    }
    if (c->s_last > 0 && fp != 0.0 && fw != 0.0 && isfinite(c->tfp[i]) &&
        parabola_hides_zeros(c->tfp[i], fp, fw, c->s_last, h))
      return 1;
  }
  return nchange >= 2;
}

/* The step cap at the accepted point (cont_curve_params.hmax_rel_index). */
static double hmax_at(const cont_curve *c) {
  int k = c->par.hmax_rel_index;
  if (k == CONT_CURVE_REL_LAST) k = c->N;
  if (k < 0 || k >= c->M) return c->par.hmax;
  return c->par.hmax * fmax(1.0, fabs(c->y[k]));
}

/* Curvature control: the next step turns the tangent by about
 * angle_target at most (alpha / hused = curvature of the last step). */
static void curvature_cap(cont_curve *c, double hused) {
  if (!(c->par.angle_target > 0)) return;
  double ct = wdot(c, c->t, c->tp);
  double alpha = acos(fmin(1.0, fmax(-1.0, ct)));
  if (!(alpha > 0)) return;
  double hc = hused * c->par.angle_target / alpha;
  if (hc < c->h) c->h = fmax(hc, c->par.hmin);
}

/* Step control: shrink an accepted trial step that is suspect (while
 * allowed); 1 = retry with the shorter step, 0 = accept. */
static int refine_again(cont_curve *c, int *nref) {
  if (!(c->par.refine && *nref < c->par.refine_max &&
        c->h * c->par.shrink >= c->par.refine_hmin && step_suspect(c, c->h)))
    return 0;
  (*nref)++;
  c->h *= c->par.shrink;
  return 1;
}

/* The trial point becomes the accepted one; the next step from the
 * corrector's effort and the curvature. */
static void accept_step(cont_curve *c) {
  swap_ptr(&c->yp, &c->y);
  swap_ptr(&c->y, &c->yw);
  swap_ptr(&c->tp, &c->t);
  swap_ptr(&c->t, &c->tw);
  swap_ptr(&c->tfp, &c->tf);
  swap_ptr(&c->tf, &c->tfw);
  c->npoints++;
  c->n_steps++;
  double d0 = wdist(c, c->y, c->y0);
  if (d0 > c->maxdist0) c->maxdist0 = d0;
  double hused = c->h;
  c->s_last = hused;
  if (c->nit <= c->par.nit_fast) c->h = fmin(c->h * c->par.grow, hmax_at(c));
  else if (c->nit >= c->par.nit_slow) c->h = fmax(c->h * c->par.shrink, c->par.hmin);
  curvature_cap(c, hused);
  c->fail.h_last = hused;
}

int cont_curve_iterate(cont_curve *c) {
  if (!c || !c->is_set) return CONT_EINVAL;
  if (c->stop_reason == CONT_CURVE_FAILED) return c->fail.status;
  int st, nref = 0;
  c->nev = 0;
  for (;;) {
    double s_edge = 0.0, edge = 0.0;
    int k = c->par.box_on_edge ? box_exit_step(c, c->h, &s_edge, &edge) : -1;
    if (k >= 0 && s_edge > 0) {
      st = try_edge_step(c, k, s_edge, edge);
      if (st == CONT_SUCCESS) {
        c->on_edge = 1;
        break;
      }
      if (is_fatal(st)) {
        set_failure(c, st, "fatal error in the edge step");
        return st;
      }
      /* retry with a step short of the edge */
      c->n_reject++;
      if (c->h > s_edge) c->h = s_edge;
    } else {
      st = try_step(c, c->h);
      if (st == CONT_SUCCESS) {
        if (!refine_again(c, &nref)) break;
        c->n_reject++; /* refined: retried shorter */
        continue;
      }
    }
    if (is_fatal(st)) {
      set_failure(c, st, st == CONT_ECALLBACK ? "callback reported a fatal "
                  "failure" : "fatal error in the corrector");
      return st;
    }
    c->n_reject++;
    c->h *= c->par.shrink;
    if (c->h < c->par.hmin) {
      c->h /= c->par.shrink;  /* report the last step actually tried */
      set_failure(c, CONT_ESTEP, st == CURVE_EANGLE ? "step below minimum "
                  "(tangent angle too large)" : st == CONT_ERECOVER ?
                  "step below minimum (callback recoverable failures)" :
                  st == CONT_ENAN ? "step below minimum (H or DH returned "
                  "NaN or Inf with status 0)" :
                  "step below minimum (corrector did not converge)");
      return CONT_ESTEP;
    }
  }
  accept_step(c);
  if (c->F.ntf > 0 && (st = handle_events(c))) {
    set_failure(c, st, "event location or event callback failed");
    return st;
  }
  return CONT_SUCCESS;
}

/* Distance from point q to the segment [a, b] in the arclength norm. */
static double dist_to_segment(const cont_curve *c, const double *q,
                              const double *a, const double *b) {
  double ab2 = 0, t = 0, d = 0;
  for (int j = 0; j < c->M; j++) {
    double wj = c->w ? c->w[j] : 1.0;
    ab2 += wj * (b[j] - a[j]) * (b[j] - a[j]);
    t += wj * (q[j] - a[j]) * (b[j] - a[j]);
  }
  t = ab2 > 0 ? fmin(fmax(t / ab2, 0.0), 1.0) : 0.0;
  for (int j = 0; j < c->M; j++) {
    double e = q[j] - (a[j] + t * (b[j] - a[j]));
    d += (c->w ? c->w[j] : 1.0) * e * e;
  }
  return sqrt(d);
}

/* Closed curve (cont_curve.h closed_frac): the last segment passes the
 * start point within closed_frac len max(alpha, 0.02) (the chord of an arc
 * of length len turning by alpha deviates from it by <= len alpha / 8),
 * travelling the way the curve left it (t . t0 > 0, t0.t > 0 at both
 * ends), after it went more than 3 len away. */
static int closed_here(const cont_curve *c) {
  double len = wdist(c, c->y, c->yp);
  if (!(c->maxdist0 > 3 * len)) return 0;
  if (wdot(c, c->t, c->t0) <= 0 || wdot(c, c->tp, c->t0) <= 0) return 0;
  double alpha = acos(fmin(1.0, fmax(-1.0, wdot(c, c->t, c->tp))));
  double seg = dist_to_segment(c, c->y0, c->yp, c->y);
  return seg <= c->par.closed_frac * len * fmax(alpha, 0.02);
}

int cont_curve_test(cont_curve *c) {
  if (!c || !c->is_set) return CONT_EINVAL;
  if (c->stop_reason == CONT_CURVE_FAILED) return CONT_SUCCESS;
  if (c->npoints >= c->par.max_points) {
    c->stop_reason = CONT_CURVE_MAXPOINTS;
    return CONT_SUCCESS;
  }
  for (int j = 0; j < c->M; j++)
    if (c->y[j] < c->lo[j] || c->y[j] > c->hi[j] || c->on_edge ||
        (c->par.box_on_edge && ((c->y[j] == c->lo[j] && c->t[j] < 0) ||
                                (c->y[j] == c->hi[j] && c->t[j] > 0)))) {
      c->stop_reason = CONT_CURVE_BOX;
      return CONT_SUCCESS;
    }
  if (c->npoints > 3 && closed_here(c)) {
    c->stop_reason = CONT_CURVE_CLOSED;
    return CONT_SUCCESS;
  }
  return CONT_CONTINUE;
}

int cont_curve_run(cont_curve *c, const double *y0, const double *dir) {
  int st = cont_curve_set(c, y0, dir);
  if (st) return st;
  while (cont_curve_test(c) == CONT_CONTINUE)
    if ((st = cont_curve_iterate(c))) return st;
  return CONT_SUCCESS;
}

const double *cont_curve_y(const cont_curve *c) { return c ? c->y : NULL; }
const double *cont_curve_tangent(const cont_curve *c) {
  return c ? c->t : NULL;
}
const double *cont_curve_tf(const cont_curve *c) { return c ? c->tf : NULL; }
int cont_curve_npoints(const cont_curve *c) { return c ? c->npoints : -1; }
double cont_curve_step(const cont_curve *c) { return c ? c->h : NAN; }
void cont_curve_set_step(cont_curve *c, double h) {
  if (c && h >= c->par.hmin && h <= hmax_at(c)) c->h = h;
}
int cont_curve_stop_reason(const cont_curve *c) {
  return c ? c->stop_reason : CONT_CURVE_FAILED;
}
const char *cont_curve_stop_name(int reason) {
  switch (reason) {
  case CONT_CURVE_RUNNING: return "still running (not stopped)";
  case CONT_CURVE_MAXPOINTS: return "maximum number of points";
  case CONT_CURVE_BOX: return "left the parameter box";
  case CONT_CURVE_CLOSED: return "closed curve";
  case CONT_CURVE_FAILED: return "FAILED";
  default: return "unknown";
  }
}
const cont_curve_failure_info *cont_curve_failure(const cont_curve *c) {
  return c ? &c->fail : NULL;
}
int cont_curve_nevents(const cont_curve *c) { return c ? c->nev : -1; }
int cont_curve_event(const cont_curve *c, int k, int *which, int *status,
                     const double **y, const double **t, const double **tf) {
  if (!c || k < 0 || k >= c->nev) return CONT_EINVAL;
  if (which) *which = c->ev_which[k];
  if (status) *status = c->ev_status[k];
  if (y) *y = &c->ev_y[(size_t)k * c->M];
  if (t) *t = &c->ev_t[(size_t)k * c->M];
  if (tf) *tf = &c->ev_tf[(size_t)k * c->F.ntf];
  return CONT_SUCCESS;
}

int cont_curve_set_weights(cont_curve *c, const double *w) {
  if (!c) return CONT_EINVAL;
  if (!w) {
    c->w = NULL;
    return CONT_SUCCESS;
  }
  for (int j = 0; j < c->M; j++)
    if (!(w[j] > 0) || !isfinite(w[j])) return CONT_EINVAL;
  /* copied: the caller's array need not outlive the call */
  if (!c->wbuf) c->wbuf = malloc(sizeof(double) * (size_t)c->M);
  if (!c->wbuf) return CONT_ENOMEM;
  memcpy(c->wbuf, w, sizeof(double) * (size_t)c->M);
  c->w = c->wbuf;
  return CONT_SUCCESS;
}

const double *cont_curve_weights(const cont_curve *c) {
  return c ? c->w : NULL;
}

/* One counter of the tracer by its offset in the struct (the four
 * cont_curve_get_num_* read the fields cont_curve_get_stats reads). */
static int get_counter(const cont_curve *c, size_t offset, long *n) {
  if (!c || !n) return CONT_EINVAL;
  memcpy(n, (const char *)c + offset, sizeof *n);
  return CONT_SUCCESS;
}

int cont_curve_get_num_newton_iters(const cont_curve *c, long *n) {
  return get_counter(c, offsetof(cont_curve, n_newton), n);
}

int cont_curve_get_num_corrector_fails(const cont_curve *c, long *n) {
  return get_counter(c, offsetof(cont_curve, n_corr_fail), n);
}

int cont_curve_get_num_step_rejections(const cont_curve *c, long *n) {
  return get_counter(c, offsetof(cont_curve, n_reject), n);
}

int cont_curve_get_num_steps(const cont_curve *c, long *n) {
  return get_counter(c, offsetof(cont_curve, n_steps), n);
}

int cont_curve_get_stats(const cont_curve *c, cont_curve_stats *st) {
  if (!c || !st) return CONT_EINVAL;
  st->newton_iters = c->n_newton;
  st->corrector_fails = c->n_corr_fail;
  st->step_rejections = c->n_reject;
  st->steps = c->n_steps;
  return CONT_SUCCESS;
}
