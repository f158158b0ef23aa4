/* cont_codim2.c -- fold / Hopf curve workspace on the generic tracer: the
 * H / DH / monitor / event callbacks, start functions (user point, BT
 * hand-over), the point store and the TSV writers (cont/cont_codim2.h). */
#include "cont/cont_codim2.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_codim2_impl.h"
#include "cont_dense.h"
#include "cont_tsv.h"
#include "cont_refuse.h"

/* Per stored point: y (n+2) and these values. */
enum { V_TF0, V_TF1, V_TF2, V_TF3, V_KAPPA, V_OMEGA, V_L1, V_A, V_NF1, V_NF2,
       NVAL };
#define NTF 4

struct cont_curve2 {
  cont_cd2_sys S;
  cont_curve2_params par;
  cont_curve *tr;
  int kind, n, M; /* M = n + 2 unknowns */
  /* point store: every accepted and every located point */
  int cap, npts;
  double *pt_y, *pt_val;
  int *pt_label, *pt_status;
  /* located special points */
  int capsp, nsp;
  double *sp_y, *sp_val;
  int *sp_label, *sp_status, *sp_row;
  /* values at the last monitored accepted (trial) point */
  double cur_val[NVAL];
  int cur_label;
  /* want[] for the step being processed (kept for location iterates) */
  int want_step[NTF];
  int zero_at_start[NTF];
  double kappa_prev;   /* Hopf: kappa at the previous accepted point */
  int stop_bt, full;
  double *ytmp, *dir, *DHtmp; /* M, M, (n+1) x M */
  double *xbuf, *pbuf;        /* n, np: hand-over start point */
  double *bsave, *csave;      /* m, m: borders kept across a correction */
  double *ycorr, *anchor;     /* M, M: corrected point, corrector anchor */
};

void cont_curve2_params_default(cont_curve2_params *par) {
  cont_curve_params_default(&par->curve);
  cont_fd_params_default(&par->fd);
  par->jp_step = 1e-4;
  par->stop_at_bt = 1;
  par->zero_tol = 1e-7;
  par->max_special = 64;
  par->bt_same_tol = 1e-6;
}

const char *cont_curve2_label_name(int label) {
  switch (label) {
  case CONT_CD2_LP: return "LP";
  case CONT_CD2_H: return "H";
  case CONT_CD2_NS: return "NS";
  case CONT_CD2_BT: return "BT";
  case CONT_CD2_CUSP: return "CP";
  case CONT_CD2_GH: return "GH";
  case CONT_CD2_TURN1: return "TURN1";
  case CONT_CD2_TURN2: return "TURN2";
  default: return "?";
  }
}

static void fill_point(const cont_curve2 *W, const double *y, const double *val,
                       int label, int status, cont_curve2_record *pt);

/* ---- callbacks of the tracer -------------------------------------------- */

/* Map engine statuses to the callback convention of the tracer: 0 ok,
 * > 0 recoverable (the tracer shrinks the step: a callback's recoverable
 * failure, a singular bordered matrix, a non-finite value), < 0 fatal. */
static int to_cb(int st) {
  if (st == CONT_SUCCESS) return 0;
  if (st == CONT_ERECOVER || st == CONT_ESING || st == CONT_EFAILED ||
      st == CONT_ENAN)
    return 1;
  return -1;
}

static int cb_H(const double *y, double *h, void *user) {
  cont_curve2 *W = user;
  return to_cb(cont_cd2_H(&W->S, y, h));
}

static int cb_DH(const double *y, double *DH, void *user) {
  cont_curve2 *W = user;
  return to_cb(cont_cd2_DH(&W->S, y, DH));
}

/* All values at y (factoring there with the current borders). */
static int point_values(cont_curve2 *W, const double *y, const double *t,
                        double *val, int *label) {
  cont_cd2_sys *S = &W->S;
  int n = W->n, st;
  for (int k = 0; k < NVAL; k++) val[k] = NAN;
  if ((st = cont_cd2_factor(S, y, 1))) return st;
  if (W->kind == CONT_CURVE2_FOLD) {
    double bt, cusp, a;
    if ((st = cont_cd2_fold_tests(S, &bt, &cusp, &a))) return st;
    val[V_TF0] = bt;
    val[V_TF1] = cusp;
    val[V_A] = a;
    *label = CONT_CD2_LP;
  } else {
    double kappa, R[4];
    /* Q (n x 2) must survive cont_cd2_hopf_l1, which uses Jz: keep it in sv_a */
    double *Qb = S->sv_a;
    if ((st = cont_cd2_hopf_kappa(S, &kappa, Qb, R))) return st;
    val[V_TF0] = kappa;
    val[V_KAPPA] = kappa;
    *label = kappa > 0 ? CONT_CD2_H : CONT_CD2_NS;
    if (kappa > 0) {
      double omega, l1;
      val[V_OMEGA] = sqrt(kappa);
      /* near BT J^{-1} blows up: l1 undefined there, not an error */
      if (cont_cd2_hopf_l1(S, kappa, Qb, R, &omega, &l1) == CONT_SUCCESS) {
        val[V_L1] = l1;
        val[V_TF1] = l1;
      }
    }
  }
  val[V_TF2] = t ? t[n] : NAN;
  val[V_TF3] = t ? t[n + 1] : NAN;
  return CONT_SUCCESS;
}

static int cb_monitor(const cont_curve_point *pt, double *tf, int *want,
                      void *user) {
  cont_curve2 *W = user;
  double val[NVAL];
  int label, st = point_values(W, pt->y, pt->t, val, &label);
  if (st) return to_cb(st);
  for (int k = 0; k < NTF; k++) tf[k] = val[V_TF0 + k];
  if (pt->index == 0) {
    for (int k = 0; k < NTF; k++) {
      W->zero_at_start[k] = fabs(tf[k]) <= W->par.zero_tol;
      W->want_step[k] = 1;
    }
  } else if (pt->index > 0) {
    /* the trial point that will be accepted: decide what may be located on
     * the step ending here, for this call and the location iterates */
    for (int k = 0; k < NTF; k++)
      W->want_step[k] = !(pt->index == 1 && W->zero_at_start[k]);
    if (W->kind == CONT_CURVE2_HOPF && !(W->kappa_prev > 0 && val[V_KAPPA] > 0))
      W->want_step[1] = 0; /* l1 only between Hopf points */
  }
  for (int k = 0; k < NTF; k++) want[k] = W->want_step[k];
  if (pt->index >= 0) {
    memcpy(W->cur_val, val, sizeof val);
    W->cur_label = label;
    if (W->kind == CONT_CURVE2_HOPF) W->kappa_prev = val[V_KAPPA];
    /* borders -> current null vectors (cont_cd2_factor above solved for v, w) */
    cont_cd2_borders_refresh(&W->S);
  }
  return 0;
}

static void store_point(cont_curve2 *W, const double *y, const double *val,
                        int label, int status) {
  if (W->npts >= W->cap) {
    W->full = 1;
    return;
  }
  int k = W->npts++;
  memcpy(&W->pt_y[(size_t)k * W->M], y, sizeof(double) * W->M);
  memcpy(&W->pt_val[(size_t)k * NVAL], val, sizeof(double) * NVAL);
  W->pt_label[k] = label;
  W->pt_status[k] = status;
}

static int special_label(int kind, int which) {
  switch (which) {
  case 0: return CONT_CD2_BT;
  case 1: return kind == CONT_CURVE2_FOLD ? CONT_CD2_CUSP : CONT_CD2_GH;
  case 2: return CONT_CD2_TURN1;
  default: return CONT_CD2_TURN2;
  }
}

static int cb_event(const cont_curve_point *pt, int which, int status,
                    const double *tf, void *user) {
  cont_curve2 *W = user;
  if (W->stop_bt) return 0; /* already past the hand-over point */
  double val[NVAL];
  int label = special_label(W->kind, which), dummy, st;
  st = point_values(W, pt->y, pt->t, val, &dummy);
  if (st) {
    for (int k = 0; k < NVAL; k++) val[k] = NAN;
    for (int k = 0; k < NTF; k++) val[V_TF0 + k] = tf[k];
    if (!status) status = st;
  } else if (label == CONT_CD2_BT) {
    double a, b;
    if (cont_cd2_bt_coefs(&W->S, &a, &b, NULL) == CONT_SUCCESS) {
      val[V_NF1] = a;
      val[V_NF2] = b;
    }
  } else if (label == CONT_CD2_CUSP) {
    double c;
    if (cont_cd2_cusp_coef(&W->S, &c) == CONT_SUCCESS) val[V_NF1] = c;
  }
  if (W->nsp < W->capsp) {
    int k = W->nsp++;
    memcpy(&W->sp_y[(size_t)k * W->M], pt->y, sizeof(double) * W->M);
    memcpy(&W->sp_val[(size_t)k * NVAL], val, sizeof val);
    W->sp_label[k] = label;
    W->sp_status[k] = status;
    W->sp_row[k] = W->npts; /* the row store_point gives it below */
  } else {
    W->full = 1;
  }
  store_point(W, pt->y, val, label, status);
  if (label == CONT_CD2_BT && W->kind == CONT_CURVE2_HOPF &&
      W->par.stop_at_bt && status == CONT_SUCCESS)
    W->stop_bt = 1;
  return 0;
}

/* ---- workspace ------------------------------------------------------------ */

/* NULL if the arguments of cont_curve2_alloc are acceptable, else a
 * static text naming the first that is not. */
const char *cont_curve2_params_check(const cont_problem *P, int ip1, int ip2,
                                     const cont_curve2_params *par) {
  const char *bad = cont_problem_why(P);
  if (bad) return bad;
  if (!par) return "parameters: NULL";
  if ((bad = cont_fd_params_check(&par->fd, P))) return bad;
  if (ip1 < 0 || ip2 < 0 || ip1 >= P->np || ip2 >= P->np || ip1 == ip2)
    return "ip1 and ip2 must be two different parameter indices in [0, np)";
  if (!(par->jp_step > 0)) return "jp_step must be > 0";
  if (!(par->zero_tol >= 0)) return "zero_tol must be >= 0";
  if (par->max_special < 1) return "max_special must be >= 1";
  return cont_curve_params_check(&par->curve);
}

static const char *curve2_why(const cont_problem *P, int kind, int ip1,
                              int ip2, const cont_curve2_params *par) {
  if (kind != CONT_CURVE2_FOLD && kind != CONT_CURVE2_HOPF)
    return "kind must be CONT_CURVE2_FOLD or CONT_CURVE2_HOPF";
  if (kind == CONT_CURVE2_HOPF && P && P->n < 2)
    return "a Hopf curve needs n >= 2";
  return cont_curve2_params_check(P, ip1, ip2, par);
}

cont_curve2 *cont_curve2_alloc(const cont_problem *P, int kind, int ip1,
                               int ip2, const cont_curve2_params *par) {
  return cont_curve2_alloc_status(P, kind, ip1, ip2, par, NULL, NULL);
}

/* The tracer of the curve in (x, p1, p2), calling back into W. */
static cont_curve *curve2_tracer(cont_curve2 *W) {
  cont_curve_fns fns = {0};
  fns.N = W->n + 1;
  fns.H = cb_H;
  fns.DH = cb_DH;
  fns.ntf = NTF;
  fns.monitor = cb_monitor;
  fns.event = cb_event;
  fns.user = W;
  return cont_curve_alloc(&fns, &W->par.curve);
}

/* The point and special-point tables and the scratch vectors; 0 when all
 * were allocated. */
static int curve2_alloc_buffers(cont_curve2 *W, const cont_problem *P) {
  W->capsp = W->par.max_special;
  W->cap = W->par.curve.max_points + W->capsp + 1;
  size_t M = (size_t)W->M;
  W->pt_y = calloc((size_t)W->cap * M, sizeof(double));
  W->pt_val = calloc((size_t)W->cap * NVAL, sizeof(double));
  W->pt_label = calloc(W->cap, sizeof(int));
  W->pt_status = calloc(W->cap, sizeof(int));
  W->sp_y = calloc((size_t)W->capsp * M, sizeof(double));
  W->sp_val = calloc((size_t)W->capsp * NVAL, sizeof(double));
  W->sp_label = calloc(W->capsp, sizeof(int));
  W->sp_status = calloc(W->capsp, sizeof(int));
  W->sp_row = calloc(W->capsp, sizeof(int));
  W->ytmp = calloc(M, sizeof(double));
  W->dir = calloc(M, sizeof(double));
  W->DHtmp = calloc((M - 1) * M, sizeof(double));
  W->xbuf = calloc(W->n, sizeof(double));
  W->pbuf = calloc(P->np, sizeof(double));
  W->bsave = calloc((size_t)W->S.m, sizeof(double));
  W->csave = calloc((size_t)W->S.m, sizeof(double));
  W->ycorr = calloc(M, sizeof(double));
  W->anchor = calloc(M, sizeof(double));
  return !W->bsave || !W->csave || !W->ycorr || !W->anchor || !W->pt_y ||
         !W->pt_val || !W->pt_label || !W->pt_status || !W->sp_y ||
         !W->sp_val || !W->sp_label || !W->sp_status || !W->sp_row ||
         !W->ytmp || !W->dir || !W->DHtmp || !W->xbuf || !W->pbuf;
}

cont_curve2 *cont_curve2_alloc_status(const cont_problem *P, int kind,
                                      int ip1, int ip2,
                                      const cont_curve2_params *par,
                                      int *status, const char **why) {
  cont_curve2_params pd;
  if (par) pd = *par; else cont_curve2_params_default(&pd);
  const char *bad = curve2_why(P, kind, ip1, ip2, &pd);
  if (bad) {
    cont_report_status(status, why, CONT_EINVAL, bad);
    return NULL;
  }
  cont_report_status(status, why, CONT_ENOMEM, "out of memory");
  cont_curve2 *W = calloc(1, sizeof *W);
  if (!W) return NULL;
  W->par = pd;
  W->kind = kind;
  W->n = P->n;
  W->M = P->n + 2;
  if (cont_cd2_sys_init(&W->S, P, &W->par.fd, kind, ip1, ip2,
                        W->par.jp_step)) {
    cont_curve2_free(W);
    return NULL;
  }
  W->tr = curve2_tracer(W);
  if (curve2_alloc_buffers(W, P) || !W->tr) {
    cont_curve2_free(W);
    return NULL;
  }
  cont_report_status(status, why, CONT_SUCCESS, "");
  return W;
}

void cont_curve2_free(cont_curve2 *W) {
  if (!W) return;
  cont_cd2_sys_free(&W->S);
  cont_curve_free(W->tr);
  free(W->pt_y); free(W->pt_val); free(W->pt_label); free(W->pt_status);
  free(W->sp_y); free(W->sp_val); free(W->sp_label); free(W->sp_status);
  free(W->sp_row);
  free(W->ytmp); free(W->dir); free(W->DHtmp); free(W->xbuf); free(W->pbuf);
  free(W->bsave); free(W->csave); free(W->ycorr); free(W->anchor);
  free(W);
}

int cont_curve2_set_box(cont_curve2 *W, int k, double lo, double hi) {
  if (!W) return CONT_EINVAL;
  return cont_curve_set_box(W->tr, k, lo, hi);
}

/* c = vec(q_r ^ q_i): the bialternate image of the Hopf eigenplane. */
static void wedge(int n, const double *qr, const double *qi, double *c) {
  for (int r = 1; r < n; r++)
    for (int s = 0; s < r; s++)
      c[r * (r - 1) / 2 + s] = qr[r] * qi[s] - qr[s] * qi[r];
}

/* Unit kernel of DH(y) into dir, oriented so that the component of p[ip1]
 * (or of p[ip2], where p[ip1] hardly moves) has the sign of direction. */
static int tangent_estimate(cont_curve2 *W, const double *y, int direction,
                            double *dir) {
  int n = W->n, st;
  if ((st = cont_cd2_DH(&W->S, y, W->DHtmp))) return st;
  if ((st = cont_cd2_kernel(&W->S, n + 1, W->DHtmp, dir))) return st;
  int ref = fabs(dir[n]) >= 1e-3 ? n : n + 1;
  if (dir[ref] * direction < 0)
    for (int j = 0; j < W->M; j++) dir[j] = -dir[j];
  return CONT_SUCCESS;
}

int cont_curve2_set(cont_curve2 *W, const double *x, const double *p,
                    const double *vec, int direction) {
  if (W) cont_curve_reset(W->tr); /* a failed start: nothing to iterate on */
  if (!W || !x || !p || (direction != 1 && direction != -1))
    return CONT_EINVAL;
  int n = W->n, st;
  cont_cd2_sys *S = &W->S;
  for (int i = 0; i < n; i++)
    if (!isfinite(x[i])) return CONT_EINVAL;
  for (int k = 0; k < S->np; k++)
    if (!isfinite(p[k])) return CONT_EINVAL;
  W->npts = W->nsp = 0;
  W->stop_bt = W->full = 0;
  W->kappa_prev = NAN;
  memcpy(S->p, p, sizeof(double) * S->np);
  memcpy(W->ytmp, x, sizeof(double) * n);
  W->ytmp[n] = p[S->ip1];
  W->ytmp[n + 1] = p[S->ip2];
  if ((st = cont_cd2_borders_from_svd(S, W->ytmp))) return st;
  if (vec) {
    double *c = S->sv_a; /* scratch of size >= m */
    if (W->kind == CONT_CURVE2_FOLD) memcpy(c, vec, sizeof(double) * n);
    else wedge(n, vec, vec + n, c);
    double nc = cont_norm2(S->m, c);
    if (!(nc > 0) || !isfinite(nc)) return CONT_EINVAL;
    for (int i = 0; i < S->m; i++) S->c[i] = c[i] / nc;
  }
  /* tangent estimate at the (possibly approximate) start: kernel of DH */
  if ((st = tangent_estimate(W, W->ytmp, direction, W->dir))) return st;
  /* Newton onto the curve in the hyperplane normal to dir, then tangent and
   * the monitor at the start (which refreshes the borders) */
  st = cont_curve_set(W->tr, W->ytmp, W->dir);
  if (st) return st;
  store_point(W, cont_curve_y(W->tr), W->cur_val, W->cur_label, CONT_SUCCESS);
  return CONT_SUCCESS;
}

int cont_curve2_set_fixed(cont_curve2 *W, const double *p) {
  if (!W || !p) return CONT_EINVAL;
  for (int k = 0; k < W->S.np; k++)
    if (!isfinite(p[k])) return CONT_EINVAL;
  memcpy(W->S.p, p, sizeof(double) * W->S.np);
  return CONT_SUCCESS;
}

/* The correction of cont_curve2_correct with the borders already set from
 * y: constraint direction (e_k, or the unit tangent estimate normalised as
 * cont_curve_set does), Newton, then the record's values. */
static int correct_with_borders(cont_curve2 *W, double *y, int fix_k,
                                double *val, int *label, int *iters) {
  int M = W->M, st;
  if (fix_k >= 0) {
    memset(W->dir, 0, sizeof(double) * M);
    W->dir[fix_k] = 1.0;
  } else {
    if ((st = tangent_estimate(W, y, +1, W->dir))) return st;
    double nd = cont_norm2(M, W->dir);
    for (int j = 0; j < M; j++) W->dir[j] /= nd;
  }
  memcpy(W->anchor, y, sizeof(double) * M);
  st = cont_curve_correct(W->tr, y, W->anchor, W->dir, 0.0, iters);
  if (st) return st;
  double *t = W->ytmp; /* tangent at the corrected point, for tf[2], tf[3] */
  if ((st = tangent_estimate(W, y, +1, t))) return st;
  return point_values(W, y, t, val, label);
}

int cont_curve2_correct(cont_curve2 *W, double *y, int fix_k, double value,
                        cont_curve2_record *rec, int *iters) {
  if (!W || !y || fix_k < -1 || fix_k >= W->M) return CONT_EINVAL;
  if (fix_k >= 0 && !isfinite(value)) return CONT_EINVAL;
  int M = W->M, m = W->S.m, st, label = 0, it = 0;
  if (fix_k >= 0) y[fix_k] = value;
  for (int j = 0; j < M; j++)
    if (!isfinite(y[j])) return CONT_EINVAL;
  cont_cd2_sys *S = &W->S;
  memcpy(W->bsave, S->b, sizeof(double) * m);
  memcpy(W->csave, S->c, sizeof(double) * m);
  double val[NVAL];
  st = cont_cd2_borders_from_svd(S, y);
  if (!st) st = correct_with_borders(W, y, fix_k, val, &label, &it);
  memcpy(S->b, W->bsave, sizeof(double) * m);
  memcpy(S->c, W->csave, sizeof(double) * m);
  if (iters) *iters = it;
  if (st) return st;
  memcpy(W->ycorr, y, sizeof(double) * M);
  if (rec) fill_point(W, W->ycorr, val, label, CONT_SUCCESS, rec);
  return CONT_SUCCESS;
}

int cont_curve2_handover(cont_curve2 *fold, const cont_curve2 *hopf,
                         int direction) {
  if (!fold || !hopf || fold->kind != CONT_CURVE2_FOLD ||
      hopf->kind != CONT_CURVE2_HOPF || fold->n != hopf->n ||
      fold->S.ip1 != hopf->S.ip1 || fold->S.ip2 != hopf->S.ip2)
    return CONT_EINVAL;
  for (int k = hopf->nsp - 1; k >= 0; k--) {
    if (hopf->sp_label[k] != CONT_CD2_BT || hopf->sp_status[k]) continue;
    const double *y = &hopf->sp_y[(size_t)k * hopf->M];
    memcpy(fold->pbuf, hopf->S.p, sizeof(double) * hopf->S.np);
    fold->pbuf[hopf->S.ip1] = y[hopf->n];
    fold->pbuf[hopf->S.ip2] = y[hopf->n + 1];
    memcpy(fold->xbuf, y, sizeof(double) * fold->n);
    return cont_curve2_set(fold, fold->xbuf, fold->pbuf, NULL, direction);
  }
  return CONT_EINVAL;
}

int cont_curve2_iterate(cont_curve2 *W) {
  if (!W) return CONT_EINVAL;
  int st = cont_curve_iterate(W->tr);
  if (st) return st;
  if (!W->stop_bt)
    store_point(W, cont_curve_y(W->tr), W->cur_val, W->cur_label,
                CONT_SUCCESS);
  return CONT_SUCCESS;
}

int cont_curve2_test(cont_curve2 *W) {
  if (!W) return CONT_EINVAL;
  if (W->stop_bt || W->full) return CONT_SUCCESS;
  return cont_curve_test(W->tr);
}

int cont_curve2_run(cont_curve2 *W, const double *x, const double *p,
                    const double *vec, int direction) {
  int st = cont_curve2_set(W, x, p, vec, direction);
  if (st) return st;
  while (cont_curve2_test(W) == CONT_CONTINUE)
    if ((st = cont_curve2_iterate(W))) return st;
  return CONT_SUCCESS;
}

int cont_curve2_stop_reason(const cont_curve2 *W) {
  if (!W) return CONT_CURVE_FAILED;
  if (W->stop_bt) return CONT_CURVE2_STOP_BT;
  if (W->full) return CONT_CURVE2_STOP_FULL;
  return cont_curve_stop_reason(W->tr);
}

const cont_curve_failure_info *cont_curve2_failure(const cont_curve2 *W) {
  if (!W) return NULL;
  return cont_curve_failure(W->tr);
}

int cont_curve2_get_stats(const cont_curve2 *W, cont_curve_stats *curve,
                          cont_eval_stats *eval) {
  if (!W || (!curve && !eval)) return CONT_EINVAL;
  int st = CONT_SUCCESS;
  if (curve) st = cont_curve_get_stats(W->tr, curve);
  if (!st && eval) st = cont_eval_get_stats(W->S.E, eval);
  return st;
}

/* ---- accessors ------------------------------------------------------------ */

static void fill_point(const cont_curve2 *W, const double *y, const double *val,
                       int label, int status, cont_curve2_record *pt) {
  int n = W->n;
  pt->label = label;
  pt->status = status;
  pt->x = y;
  pt->p1 = y[n];
  pt->p2 = y[n + 1];
  for (int k = 0; k < NTF; k++) pt->tf[k] = val[V_TF0 + k];
  pt->kappa = val[V_KAPPA];
  pt->omega = val[V_OMEGA];
  pt->l1 = val[V_L1];
  pt->a = val[V_A];
  pt->nf1 = val[V_NF1];
  pt->nf2 = val[V_NF2];
}

int cont_curve2_npoints(const cont_curve2 *W) { return W ? W->npts : 0; }

int cont_curve2_point(const cont_curve2 *W, int i, cont_curve2_record *pt) {
  if (!W || !pt || i < 0 || i >= W->npts) return CONT_EINVAL;
  fill_point(W, &W->pt_y[(size_t)i * W->M], &W->pt_val[(size_t)i * NVAL],
             W->pt_label[i], W->pt_status[i], pt);
  return CONT_SUCCESS;
}

int cont_curve2_nspecial(const cont_curve2 *W) { return W ? W->nsp : 0; }

int cont_curve2_special(const cont_curve2 *W, int i, cont_curve2_record *pt) {
  if (!W || !pt || i < 0 || i >= W->nsp) return CONT_EINVAL;
  fill_point(W, &W->sp_y[(size_t)i * W->M], &W->sp_val[(size_t)i * NVAL],
             W->sp_label[i], W->sp_status[i], pt);
  return CONT_SUCCESS;
}

/* ---- TSV (same conventions as cont_io.h) ---------------------------------- */

/* Which values apply at a point with this label (cont_codim2.h):
 * omega, l1 only at Hopf points (kappa > 0), not at BT where omega -> 0;
 * the fold coefficient a diverges at BT; nf1 at BT and CP, nf2 at BT. */
static int hopf_values_apply(const double *v, int label) {
  return v[V_KAPPA] > 0 && label != CONT_CD2_BT;
}

static const char *kind_name(int kind) {
  return kind == CONT_CURVE2_FOLD ? "fold" : "hopf";
}

const char *cont_curve2_stop_name(int reason) {
  switch (reason) {
  case CONT_CURVE2_STOP_BT: return "Bogdanov-Takens point: hand over to the "
                                   "fold curve";
  case CONT_CURVE2_STOP_FULL: return "point store full (max_special)";
  default: return cont_curve_stop_name(reason);
  }
}

static void describe(FILE *fp, const cont_curve2 *W, const char *fmt,
                     const char *const *pnames) {
  cont_tsv_format(fp, fmt);
  fprintf(fp, "# curve: %s\n", kind_name(W->kind));
  cont_tsv_key_int(fp, "n", W->n);
  cont_tsv_key_int(fp, "np", W->S.np);
  fprintf(fp, "# free_parameter_indices: %d,%d\n", W->S.ip1, W->S.ip2);
  fputs(W->S.np > 2 ? "# fixed_parameters:" : "# fixed_parameters: none", fp);
  for (int k = 0; k < W->S.np; k++)
    if (k != W->S.ip1 && k != W->S.ip2) {
      if (pnames && pnames[k]) fprintf(fp, " %s=%.15g", pnames[k], W->S.p[k]);
      else fprintf(fp, " p%d=%.15g", k, W->S.p[k]);
    }
  fputc('\n', fp);
}

static void put_stop(FILE *fp, const cont_curve2 *W) {
  int reason = cont_curve2_stop_reason(W);
  cont_tsv_footer(fp, cont_curve2_stop_name(reason),
                  reason == CONT_CURVE_FAILED ? cont_curve2_failure(W) : NULL);
}

int cont_curve2_write_tsv(FILE *fp, const cont_curve2 *W,
                          const char *const *xnames,
                          const char *const *pnames) {
  if (!W || !fp) return CONT_EINVAL;
  int n = W->n, fold = W->kind == CONT_CURVE2_FOLD;
  describe(fp, W, "cont-curve2", pnames);
  fprintf(fp, "# legend: row, the two free parameters, state, %s, "
          "t_p1 t_p2 (tangent components of the free parameters), label "
          "(%s; special: BT, CP, GH, TURN1, TURN2); '-' = not applicable "
          "(%s) or a numerical failure (then named in a '# warning:' line "
          "after the rows)\n",
          fold ? "bt_test (<w,v>/|w||v|), cusp_test (w.B(v,v)/|w||v|^2), a "
                 "(fold normal-form coefficient)"
               : "kappa (omega^2 > 0 Hopf, < 0 neutral saddle), omega, l1 "
                 "(Kuznetsov normalisation)",
          fold ? "LP" : "H, NS = neutral saddle",
          fold ? "a at BT, where it diverges"
               : "omega, l1 where kappa <= 0 and at BT");
  cont_tsv_columns(fp);
  fputs("\trow", fp);
  cont_tsv_colname(fp, pnames, "p", W->S.ip1, "");
  cont_tsv_colname(fp, pnames, "p", W->S.ip2, "");
  for (int i = 0; i < n; i++) cont_tsv_colname(fp, xnames, "x", i, "");
  fputs(fold ? "\tbt_test\tcusp_test\ta" : "\tkappa\tomega\tl1", fp);
  fputs("\tt_p1\tt_p2\tlabel\n", fp);
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int k = 0; k < W->npts; k++) {
      const double *y = &W->pt_y[(size_t)k * W->M];
      const double *v = &W->pt_val[(size_t)k * NVAL];
      int lab = W->pt_label[k], hv = hopf_values_apply(v, lab);
      t.row = k;
      cont_tsv_int(&t, k, 1);
      cont_tsv_num_named(&t, y[n], 1, pnames, "p", W->S.ip1);
      cont_tsv_num_named(&t, y[n + 1], 1, pnames, "p", W->S.ip2);
      for (int i = 0; i < n; i++) cont_tsv_num_named(&t, y[i], 1, xnames, "x", i);
      if (fold) {
        cont_tsv_num(&t, v[V_TF0], 1, "bt_test", -1);
        cont_tsv_num(&t, v[V_TF1], 1, "cusp_test", -1);
        cont_tsv_num(&t, v[V_A], lab != CONT_CD2_BT, "a", -1);
      } else {
        cont_tsv_num(&t, v[V_KAPPA], 1, "kappa", -1);
        cont_tsv_num(&t, v[V_OMEGA], hv, "omega", -1);
        cont_tsv_num(&t, v[V_L1], hv, "l1", -1);
      }
      cont_tsv_num(&t, v[V_TF2], 1, "t_p1", -1);
      cont_tsv_num(&t, v[V_TF3], 1, "t_p2", -1);
      cont_tsv_text(&t, cont_curve2_label_name(lab));
      cont_tsv_endrow(&t);
    }
  put_stop(fp, W);
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}

int cont_curve2_write_special_tsv(FILE *fp, const cont_curve2 *W,
                                  const char *const *xnames,
                                  const char *const *pnames) {
  if (!W || !fp) return CONT_EINVAL;
  int n = W->n;
  describe(fp, W, "cont-special2", pnames);
  fputs("# legend: type (BT, CP, GH, TURN1, TURN2), curve (fold, hopf), row "
        "in the curve table, status (0 = located), the two free parameters, "
        "state, kappa, omega, l1 (Hopf curve), a (fold curve), nf1 nf2 "
        "(BT: normal-form a, b with |q0| = 1; CP: nf1 = cubic coefficient c); "
        "'-' = not applicable (kappa, omega, l1 on a fold curve or where "
        "kappa <= 0 or at BT; a on a Hopf curve or at BT; nf1, nf2 off BT/CP) "
        "or a numerical failure (then named in a '# warning:' line after the "
        "rows)\n", fp);
  cont_tsv_columns(fp);
  fputs("\ttype\tcurve\trow\tstatus", fp);
  cont_tsv_colname(fp, pnames, "p", W->S.ip1, "");
  cont_tsv_colname(fp, pnames, "p", W->S.ip2, "");
  for (int i = 0; i < n; i++) cont_tsv_colname(fp, xnames, "x", i, "");
  fputs("\tkappa\tomega\tl1\ta\tnf1\tnf2\n", fp);
  int fold = W->kind == CONT_CURVE2_FOLD;
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int k = 0; k < W->nsp; k++) {
      const double *y = &W->sp_y[(size_t)k * W->M];
      const double *v = &W->sp_val[(size_t)k * NVAL];
      int lab = W->sp_label[k], hv = !fold && hopf_values_apply(v, lab);
      t.row = k;
      if (!t.warn_pass)
        fprintf(fp, "%s\t%s\t%d\t%d", cont_curve2_label_name(lab),
                kind_name(W->kind), W->sp_row[k], W->sp_status[k]);
      cont_tsv_num_named(&t, y[n], 1, pnames, "p", W->S.ip1);
      cont_tsv_num_named(&t, y[n + 1], 1, pnames, "p", W->S.ip2);
      for (int i = 0; i < n; i++) cont_tsv_num_named(&t, y[i], 1, xnames, "x", i);
      cont_tsv_num(&t, v[V_KAPPA], !fold, "kappa", -1);
      cont_tsv_num(&t, v[V_OMEGA], hv, "omega", -1);
      cont_tsv_num(&t, v[V_L1], hv, "l1", -1);
      cont_tsv_num(&t, v[V_A], fold && lab != CONT_CD2_BT, "a", -1);
      cont_tsv_num(&t, v[V_NF1], lab == CONT_CD2_BT || lab == CONT_CD2_CUSP,
                   "nf1", -1);
      cont_tsv_num(&t, v[V_NF2], lab == CONT_CD2_BT, "nf2", -1);
      cont_tsv_endrow(&t);
    }
  put_stop(fp, W);
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}
