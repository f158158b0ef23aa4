/* cont_equilibrium.c -- one-parameter equilibrium continuation with codim-1
 * detection (see cont/cont_equilibrium.h). */
#include "cont/cont_equilibrium.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_dense.h"
#include "cont_refuse.h"

typedef struct {
  int type, status, row, neig, piters, user_index;
  double *x, *p, *t, *re, *im;  /* one block */
  double omega, l1, a;
} sp_store;

struct cont_eq {
  cont_eval *E;
  cont_eq_params par;
  int k, n, np, sparse, neig;
  cont_curve *c;
  cont_codim1 *cd;
  cont_eig_solver *es;
  cont_eig *eigd;               /* dense eigenvalues from the tracer's DH */
  double *p0, *pH, *pD, *pM;    /* np each: base parameters and scratch */
  double *re, *im;              /* neig */
  double *xs, *ps;              /* n, np: special-point scratch */
  double *yst, *dv;             /* n + 1 */
  double logref_bp, logref_h;
  int have_ref_bp, have_ref_h;
  /* the accepted point waiting to be appended after its step's events */
  double *pend_x, pend_tf[CONT_EQ_NTF];
  double pend_pk;
  int pend_nunst, pend_valid;
  double *prev_y;               /* n + 1: the previous accepted point */
  double *xq, *pq;              /* n, np: scratch of bp_at_same_point */
  /* user test functions (cont_eq_set_user_functions) and the box, kept
   * to re-apply it when the tracer is rebuilt for them */
  int nuser, uz_index;
  cont_eq_user_fn ufn;
  void *udata;
  double box_lo, box_hi;
  int have_box;
  /* a start that failed before the tracer was set (arguments, Newton) */
  int start_failed;
  cont_curve_failure_info start_fail;
  /* rows */
  int nrows, caprows;
  double *rx, *rp, *rtf;
  int *rnun, *rtype, *rspec;
  /* special points */
  int nsp, capsp, nneutral;
  sp_store *sp;
};

const char *cont_sp_label(int type) {
  switch (type) {
  case CONT_SP_FOLD: return "LP";
  case CONT_SP_BP: return "BP";
  case CONT_SP_HOPF: return "HB";
  case CONT_SP_USER: return "UZ";
  case CONT_SP_START:
  case CONT_SP_END: return "EP";
  default: return "";
  }
}

void cont_eq_params_default(cont_eq_params *par) {
  cont_curve_params_default(&par->curve);
  par->curve.hmax_rel_index = CONT_CURVE_REL_LAST; /* relative to p_k */
  cont_newton_params_default(&par->newton);
  cont_eig_params_default(&par->eig);
  cont_codim1_params_default(&par->codim1);
  par->detect_fold = 1;
  par->detect_bp = 1;
  par->detect_hopf = 1;
  par->stability = 1;
  par->polish = 1;
}

/* cont status -> callback return (recoverable > 0, fatal < 0). */
static int to_cb(int st) {
  if (st == CONT_SUCCESS) return 0;
  return (st == CONT_ERECOVER || st == CONT_EFAILED || st == CONT_ESING ||
          st == CONT_ENAN ||
          st == CONT_EMAXITER || st == CONT_ESPARSE || st == CONT_EARPACK)
             ? 1 : -1;
}

static void params_at(const cont_eq *b, const double *y, double *p) {
  memcpy(p, b->p0, sizeof(double) * b->np);
  p[b->k] = y[b->n];
}

/* A NaN from f with status 0 is handed on as a NaN (the tracer reports
 * it as CONT_ENAN), not as a recoverable callback failure. */
static int nan_through(int st, int len, double *out) {
  if (st != CONT_ENAN) return to_cb(st);
  for (int i = 0; i < len; i++) out[i] = NAN;
  return 0;
}

static int eq_H(const double *y, double *h, void *user) {
  cont_eq *b = user;
  params_at(b, y, b->pH);
  return nan_through(cont_eval_f(b->E, y, b->pH, h), b->n, h);
}

static int eq_DH(const double *y, double *DH, void *user) {
  cont_eq *b = user;
  params_at(b, y, b->pD);
  int st = cont_eval_jac(b->E, y, b->pD, DH);
  if (!st) st = cont_eval_fp(b->E, y, b->pD, b->k, DH + (size_t)b->n * b->n);
  return nan_through(st, b->n * (b->n + 1), DH);
}

static int eq_DHsp(const double *y, cont_csc *A, double *bcol, void *user) {
  cont_eq *b = user;
  params_at(b, y, b->pD);
  int st = cont_eval_jac_sparse(b->E, y, b->pD, A);
  if (!st) st = cont_eval_fp(b->E, y, b->pD, b->k, bcol);
  return to_cb(st);
}

/* sign * exp(d) with the exponent clamped: keeps the sign, avoids inf. */
static double scaled(double sign, double d) {
  if (d > 600) d = 600;
  if (d < -600) d = -600;
  return sign * exp(d);
}

static int hopf_value(cont_eq *b, const double *J, int index, double *tf,
                      int *want) {
  double sg, la;
  int st = cont_hopf_testfn(b->cd, J, 0, &sg, &la);
  if (st) return st;
  if (index == 0 && !b->have_ref_h && isfinite(la)) {
    b->logref_h = la;
    b->have_ref_h = 1;
  }
  *tf = sg == 0.0 ? 0.0 : scaled(sg, la - b->logref_h);
  if (b->n == 2) /* tr J with det J > 0 (else a neutral saddle) */
    *want = J[0] * J[3] - J[1] * J[2] > 0;
  return CONT_SUCCESS;
}

static int eq_monitor(const cont_curve_point *pt, double *tf, int *want,
                      void *user) {
  cont_eq *b = user;
  int n = b->n, st;
  tf[0] = pt->t[n];
  tf[1] = NAN;
  if (pt->det_sign != 0.0 && isfinite(pt->log_abs_det)) {
    if (pt->index == 0 && !b->have_ref_bp) {
      b->logref_bp = pt->log_abs_det;
      b->have_ref_bp = 1;
    }
    tf[1] = scaled(pt->det_sign, pt->log_abs_det - b->logref_bp);
  } else if (pt->det_sign == 0.0 && pt->log_abs_det == -INFINITY) {
    tf[1] = 0.0; /* exactly singular: on the branch point */
  }
  tf[2] = NAN;
  if (b->par.detect_hopf && !b->sparse && n >= 2 && pt->DH) {
    if ((st = hopf_value(b, pt->DH, pt->index, &tf[2], &want[2])))
      return to_cb(st);
  }
  want[0] = want[0] && b->par.detect_fold;
  want[1] = want[1] && b->par.detect_bp;
  want[2] = want[2] && b->par.detect_hopf;
  if (b->nuser > 0) {
    params_at(b, pt->y, b->pM);
    int ust = b->ufn(pt->y, b->pM, tf + CONT_EQ_NTF, b->udata);
    if (ust) return ust;
  }
  if (pt->index < 0) return 0;
  /* accepted point: stability, then keep it pending until its events are in */
  int nun = -1;
  if (b->par.stability) {
    if (!b->sparse && pt->DH) st = cont_eig_dense(b->eigd, pt->DH, b->re, b->im);
    else {
      params_at(b, pt->y, b->pM);
      st = cont_eig_point(b->es, pt->y, b->pM, b->re, b->im, NULL);
    }
    if (st == CONT_SUCCESS)
      nun = cont_eig_count_unstable(b->neig, b->re, b->im, &b->par.eig);
  }
  memcpy(b->pend_x, pt->y, sizeof(double) * n);
  b->pend_pk = pt->y[n];
  memcpy(b->pend_tf, tf, sizeof b->pend_tf);
  b->pend_nunst = nun;
  b->pend_valid = 1;
  return 0;
}

static int grow_rows(cont_eq *b) {
  if (b->nrows < b->caprows) return CONT_SUCCESS;
  int cap = b->caprows ? 2 * b->caprows : 64;
  double *rx = realloc(b->rx, sizeof(double) * (size_t)cap * b->n);
  if (rx) b->rx = rx;
  double *rp = realloc(b->rp, sizeof(double) * (size_t)cap * b->np);
  if (rp) b->rp = rp;
  double *rtf = realloc(b->rtf, sizeof(double) * (size_t)cap * CONT_EQ_NTF);
  if (rtf) b->rtf = rtf;
  int *a = realloc(b->rnun, sizeof(int) * cap);
  if (a) b->rnun = a;
  int *t = realloc(b->rtype, sizeof(int) * cap);
  if (t) b->rtype = t;
  int *s = realloc(b->rspec, sizeof(int) * cap);
  if (s) b->rspec = s;
  if (!rx || !rp || !rtf || !a || !t || !s) return CONT_ENOMEM;
  b->caprows = cap;
  return CONT_SUCCESS;
}

static int add_row(cont_eq *b, const double *x, const double *p,
                   const double *tf, int nun, int type, int spec) {
  if (grow_rows(b)) return CONT_ENOMEM;
  int r = b->nrows++;
  memcpy(&b->rx[(size_t)r * b->n], x, sizeof(double) * b->n);
  memcpy(&b->rp[(size_t)r * b->np], p, sizeof(double) * b->np);
  memcpy(&b->rtf[(size_t)r * CONT_EQ_NTF], tf, sizeof(double) * CONT_EQ_NTF);
  b->rnun[r] = nun;
  b->rtype[r] = type;
  b->rspec[r] = spec;
  return CONT_SUCCESS;
}

static int commit_pending(cont_eq *b, int type) {
  if (!b->pend_valid) return CONT_SUCCESS;
  b->pend_valid = 0;
  memcpy(b->prev_y, b->pend_x, sizeof(double) * b->n);
  b->prev_y[b->n] = b->pend_pk;
  memcpy(b->pM, b->p0, sizeof(double) * b->np);
  b->pM[b->k] = b->pend_pk;
  return add_row(b, b->pend_x, b->pM, b->pend_tf, b->pend_nunst, type, -1);
}

/* Append a special point (x, p in xs/ps) with its row. */
static int add_special(cont_eq *b, int type, int status, const double *t,
                       const double *tf, double omega, double l1, double a,
                       int piters) {
  int n = b->n, np = b->np, st;
  if (b->nsp == b->capsp) {
    int cap = b->capsp ? 2 * b->capsp : 8;
    sp_store *s = realloc(b->sp, sizeof(sp_store) * cap);
    if (!s) return CONT_ENOMEM;
    b->sp = s;
    b->capsp = cap;
  }
  sp_store *s = &b->sp[b->nsp];
  memset(s, 0, sizeof *s);
  s->x = malloc(sizeof(double) * ((size_t)2 * n + 1 + np + 2 * (size_t)b->neig));
  if (!s->x) return CONT_ENOMEM;
  s->p = s->x + n;
  s->t = s->p + np;
  s->re = s->t + n + 1;
  s->im = s->re + b->neig;
  memcpy(s->x, b->xs, sizeof(double) * n);
  memcpy(s->p, b->ps, sizeof(double) * np);
  memcpy(s->t, t, sizeof(double) * (n + 1));
  s->neig = b->neig;
  int nun = -1;
  st = cont_eig_point(b->es, s->x, s->p, s->re, s->im, &nun);
  if (st) {
    for (int i = 0; i < b->neig; i++) s->re[i] = s->im[i] = NAN;
    nun = -1;
  }
  s->type = type;
  s->status = status;
  s->omega = omega;
  s->l1 = l1;
  s->a = a;
  s->piters = piters;
  s->user_index = type == CONT_SP_USER ? b->uz_index : -1;
  s->row = b->nrows;
  b->nsp++;
  return add_row(b, s->x, s->p, tf, nun, type, b->nsp - 1);
}

/* Is the located Hopf zero a genuine Hopf point? (not a neutral saddle) */
static int genuine_hopf(cont_eq *b, const double *x, const double *p,
                        double *omega_guess) {
  int n = b->n;
  if (cont_eig_point(b->es, x, p, b->re, b->im, NULL)) return 0;
  int bi = -1, bj = -1;
  double best = INFINITY;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double d = hypot(b->re[i] + b->re[j], b->im[i] + b->im[j]);
      if (d < best) {
        best = d;
        bi = i;
        bj = j;
      }
    }
  if (bi < 0) return 0;
  double scale = fmax(1.0, hypot(b->re[bi], b->im[bi]));
  double wmin = b->par.codim1.omega_min * scale;
  /* conjugate pair with nonzero imaginary part */
  int cplx = fabs(b->im[bi]) > fmax(wmin, b->par.eig.tol_imag * scale) &&
             fabs(b->im[bi] + b->im[bj]) <= 1e-6 * scale;
  *omega_guess = fabs(b->im[bi]);
  return cplx;
}

/* Is the polished point (xs, ps) within one step length of the located
 * approximation y?  (A polish started from a failed location must not
 * land on a point outside the step.) */
static int polish_near(const cont_eq *b, const double *y) {
  int n = b->n;
  double d2 = 0.0, h2 = 0.0, e;
  for (int i = 0; i <= n; i++) {
    double yi = i < n ? b->xs[i] : b->ps[b->k];
    double ei = i < n ? b->pend_x[i] : b->pend_pk;
    e = yi - y[i];
    d2 += e * e;
    e = ei - b->prev_y[i];
    h2 += e * e;
  }
  return d2 <= h2;
}

/* Polish of a located point; when location failed (status != 0) the
 * polish starts from the best location iterate and its success replaces
 * the location status.  0 = fold, 1 = BP, 2 = Hopf. */
static int polish_point(cont_eq *b, int which, const cont_curve_point *pt,
                        int status, int *piters) {
  if (!b->par.polish) return status;
  if (which == 1 && b->sparse) return status;
  int st;
  if (which == 0)
    st = cont_fold_polish(b->cd, b->k, b->xs, b->ps, pt->t, piters);
  else if (which == 1)
    st = cont_bp_polish(b->cd, b->k, b->xs, b->ps, piters);
  else
    st = cont_hopf_polish(b->cd, b->k, b->xs, b->ps, piters);
  if (status == CONT_SUCCESS) return st;
  if (st == CONT_SUCCESS && polish_near(b, pt->y)) return CONT_SUCCESS;
  /* keep the located approximation and the location status */
  memcpy(b->xs, pt->y, sizeof(double) * b->n);
  params_at(b, pt->y, b->ps);
  *piters = -1;
  return status;
}

/* Was a branch point located in this step at (about) the point y?  At a
 * pitchfork the fold test t_n changes sign too, since the branch turns
 * back in p_k there; the point is reported as BP only (as MatCont does).
 * The BP location is compared polished (cont_bp_polish on a copy; dense),
 * since regula falsi on the bordered determinant may stop a little off:
 * same point if |y_bp - y|_inf <= 1e-6 (1 + |y|_inf). */
static int bp_at_same_point(cont_eq *b, const double *y) {
  int n = b->n, which = -1, status = 0;
  double tol = 1e-6 * (1 + cont_norm_inf(n + 1, y));
  if (!b->par.detect_bp) return 0;
  for (int k = 0; k < cont_curve_nevents(b->c); k++) {
    const double *ye = NULL;
    if (cont_curve_event(b->c, k, &which, &status, &ye, NULL, NULL) ||
        which != 1)
      continue;
    memcpy(b->xq, ye, sizeof(double) * n);
    params_at(b, ye, b->pq);
    if (!b->sparse) cont_bp_polish(b->cd, b->k, b->xq, b->pq, NULL);
    double d = fabs(b->pq[b->k] - y[n]);
    for (int i = 0; i < n; i++) d = fmax(d, fabs(b->xq[i] - y[i]));
    if (d <= tol) return 1;
  }
  return 0;
}

static int eq_event(const cont_curve_point *pt, int which, int status,
                    const double *tf, void *user) {
  cont_eq *b = user;
  int n = b->n, st = status, piters = -1;
  double omega = NAN, l1 = NAN, a = NAN;
  memcpy(b->xs, pt->y, sizeof(double) * n);
  params_at(b, pt->y, b->ps);
  /* the events of a step come before its end point: commit nothing yet */
  if (which >= CONT_EQ_NTF) { /* a user function's zero: located only */
    b->uz_index = which - CONT_EQ_NTF;
    return add_special(b, CONT_SP_USER, st, pt->t, tf, omega, l1, a, piters)
               ? -1 : 0;
  }
  if (which == 0) {
    if (bp_at_same_point(b, pt->y)) return 0;
    st = polish_point(b, 0, pt, st, &piters);
    if (st == CONT_SUCCESS &&
        (st = cont_fold_coefficient(b->cd, b->xs, b->ps, pt->t, &a, NULL,
                                    NULL)))
      a = NAN;
    return add_special(b, CONT_SP_FOLD, st, pt->t, tf, omega, l1, a, piters)
               ? -1 : 0;
  }
  if (which == 1) {
    /* dense: polish on the (2n+2) branch-point system (cont_codim1.h); on
     * failure the located point stays, with the polish status */
    st = polish_point(b, 1, pt, st, &piters);
    return add_special(b, CONT_SP_BP, st, pt->t, tf, omega, l1, a, piters)
               ? -1 : 0;
  }
  double wguess = 0;
  if (st == CONT_SUCCESS && !genuine_hopf(b, b->xs, b->ps, &wguess)) {
    b->nneutral++;
    return 0;
  }
  if (st == CONT_SUCCESS) st = polish_point(b, 2, pt, st, &piters);
  if (st == CONT_SUCCESS &&
      (st = cont_hopf_l1(b->cd, b->xs, b->ps, wguess, &omega, &l1)))
    l1 = NAN; /* omega stays if the eigenvalue pair was found */
  return add_special(b, CONT_SP_HOPF, st, pt->t, tf, omega, l1, a, piters)
             ? -1 : 0;
}

void cont_eq_free(cont_eq *b) {
  if (!b) return;
  cont_curve_free(b->c);
  cont_codim1_free(b->cd);
  cont_eig_solver_free(b->es);
  cont_eig_free(b->eigd);
  free(b->p0);
  free(b->rx);
  free(b->rp);
  free(b->rtf);
  free(b->rnun);
  free(b->rtype);
  free(b->rspec);
  for (int s = 0; s < b->nsp; s++) free(b->sp[s].x);
  free(b->sp);
  free(b);
}

/* The tracer with CONT_EQ_NTF + nuser test functions. */
static cont_curve *make_tracer(cont_eq *b, int nuser) {
  const cont_problem *P = cont_eval_problem(b->E);
  cont_curve_fns F = {P->n, eq_H, b->sparse ? NULL : eq_DH,
                      b->sparse ? eq_DHsp : NULL, b->sparse ? P->nnz : 0,
                      CONT_EQ_NTF + nuser, eq_monitor, eq_event, b};
  return cont_curve_alloc(&F, &b->par.curve);
}

cont_eq *cont_eq_alloc(cont_eval *E, int k, const cont_eq_params *par) {
  return cont_eq_alloc_status(E, k, par, NULL, NULL);
}

static cont_eq *refuse(int *status, const char **why, int st,
                       const char *text) {
  cont_report_status(status, why, st, text);
  return NULL;
}

cont_eq *cont_eq_alloc_status(cont_eval *E, int k, const cont_eq_params *par,
                              int *status, const char **why) {
  if (!E) return refuse(status, why, CONT_EINVAL, "evaluation workspace: NULL");
  const cont_problem *P = cont_eval_problem(E);
  if (k < 0 || k >= P->np)
    return refuse(status, why, CONT_EINVAL, "parameter index k outside "
                  "0 .. np-1");
  const char *bad = par ? cont_curve_params_check(&par->curve) : NULL;
  if (bad) return refuse(status, why, CONT_EINVAL, bad);
  cont_eq *b = calloc(1, sizeof *b);
  if (!b) return refuse(status, why, CONT_ENOMEM, "out of memory");
  b->E = E;
  b->k = k;
  b->n = P->n;
  b->np = P->np;
  b->sparse = P->jac_sparse != NULL;
  if (par) b->par = *par; else cont_eq_params_default(&b->par);
  /* ARPACK needs nev <= n - 2 */
  if (b->sparse && b->par.eig.nev > P->n - 2) b->par.eig.nev = P->n - 2;
  b->c = make_tracer(b, 0);
  b->cd = cont_codim1_alloc(E, &b->par.codim1);
  b->es = cont_eig_solver_alloc(E, &b->par.eig);
  if (!b->sparse) b->eigd = cont_eig_alloc(P->n, 0);
  if (!b->c || !b->cd || !b->es || (!b->sparse && !b->eigd)) {
    cont_eq_free(b);
    return refuse(status, why, CONT_EINVAL, "codim1, newton or eig "
                  "parameters refused (or out of memory)");
  }
  b->neig = cont_eig_solver_count(b->es);
  size_t n = (size_t)P->n, np = (size_t)P->np;
  b->p0 = calloc(6 * np + 2 * (size_t)b->neig + 6 * n + 3, sizeof(double));
  if (!b->p0) {
    cont_eq_free(b);
    return refuse(status, why, CONT_ENOMEM, "out of memory");
  }
  b->pH = b->p0 + np;
  b->pD = b->pH + np;
  b->pM = b->pD + np;
  b->ps = b->pM + np;
  b->re = b->ps + np;
  b->im = b->re + b->neig;
  b->xs = b->im + b->neig;
  b->pend_x = b->xs + n;
  b->yst = b->pend_x + n;
  b->dv = b->yst + n + 1;
  b->prev_y = b->dv + n + 1;
  b->xq = b->prev_y + n + 1;
  b->pq = b->xq + n;
  refuse(status, why, CONT_SUCCESS, "");
  return b;
}

int cont_eq_set_pbox(cont_eq *b, double lo, double hi) {
  if (!b) return CONT_EINVAL;
  int st = cont_curve_set_box(b->c, b->n, lo, hi);
  if (st) return st;
  b->box_lo = lo;
  b->box_hi = hi;
  b->have_box = 1;
  return CONT_SUCCESS;
}


static void clear(cont_eq *b) {
  b->nrows = 0;
  for (int s = 0; s < b->nsp; s++) free(b->sp[s].x);
  b->nsp = 0;
  b->nneutral = 0;
  b->have_ref_bp = b->have_ref_h = 0;
  b->pend_valid = 0;
  b->start_failed = 0;
}

int cont_eq_set_user_functions(cont_eq *b, int nuser, cont_eq_user_fn fn,
                               void *data) {
  if (!b || nuser < 0 || (nuser > 0 && !fn)) return CONT_EINVAL;
  cont_curve *c = make_tracer(b, nuser);
  if (!c) return CONT_ENOMEM;
  if (b->have_box) cont_curve_set_box(c, b->n, b->box_lo, b->box_hi);
  cont_curve_free(b->c);
  b->c = c;
  b->nuser = nuser;
  b->ufn = nuser > 0 ? fn : NULL;
  b->udata = data;
  clear(b); /* the old tracer's curve is gone */
  return CONT_SUCCESS;
}

static int start_curve(cont_eq *b, const double *dir) {
  int st = cont_curve_set(b->c, b->yst, dir);
  if (st) return st;
  return commit_pending(b, CONT_SP_START);
}

/* The start failed before the tracer was set: the stop reason becomes
 * CONT_CURVE_FAILED with this status and text (cont_eq_failure). */
static int start_failure(cont_eq *b, int st, const char *what) {
  b->start_failed = 1;
  b->start_fail.status = st;
  b->start_fail.h_last = 0.0;
  b->start_fail.nres = 0;
  b->start_fail.res = NULL;
  b->start_fail.what = what;
  return st;
}

int cont_eq_set(cont_eq *b, const double *x0, const double *p0, double dir) {
  if (!b) return CONT_EINVAL;
  cont_curve_reset(b->c);
  clear(b);
  if (!x0 || !p0 || !(dir == 1.0 || dir == -1.0))
    return start_failure(b, CONT_EINVAL, "start: invalid arguments");
  int n = b->n, st;
  memcpy(b->p0, p0, sizeof(double) * b->np);
  memcpy(b->yst, x0, sizeof(double) * n);
  st = cont_newton_solve(b->E, b->yst, p0, &b->par.newton, NULL);
  if (st)
    return start_failure(b, st, "start: no equilibrium found at the start "
                         "parameters (damped Newton, cont_newton.h)");
  b->yst[n] = p0[b->k];
  memset(b->dv, 0, sizeof(double) * (n + 1));
  b->dv[n] = dir;
  return start_curve(b, b->dv);
}

int cont_eq_set_along(cont_eq *b, const double *x0, const double *p0,
                      const double *d, double offset) {
  if (!b) return CONT_EINVAL;
  cont_curve_reset(b->c);
  clear(b);
  if (!x0 || !p0 || !d || !isfinite(offset))
    return start_failure(b, CONT_EINVAL, "start: invalid arguments");
  int n = b->n;
  memcpy(b->p0, p0, sizeof(double) * b->np);
  for (int i = 0; i < n; i++) b->yst[i] = x0[i] + offset * d[i];
  b->yst[n] = p0[b->k] + offset * d[n];
  return start_curve(b, d);
}

int cont_eq_switch_direction(cont_eq *b, int s, double *d) {
  if (!b || s < 0 || s >= b->nsp || !d || b->sp[s].type != CONT_SP_BP)
    return CONT_EINVAL;
  const sp_store *sp = &b->sp[s];
  return cont_bp_direction(b->cd, b->k, sp->x, sp->p, sp->t, d);
}

static void mark_end(cont_eq *b) {
  if (b->nrows > 0 && b->rtype[b->nrows - 1] == CONT_SP_NONE)
    b->rtype[b->nrows - 1] = CONT_SP_END;
}

int cont_eq_iterate(cont_eq *b) {
  if (!b) return CONT_EINVAL;
  int st = cont_curve_iterate(b->c);
  int cst = commit_pending(b, CONT_SP_NONE);
  if (st) {
    mark_end(b);
    return st;
  }
  return cst;
}

int cont_eq_test(cont_eq *b) {
  if (!b) return CONT_EINVAL;
  int st = cont_curve_test(b->c);
  if (st == CONT_SUCCESS) mark_end(b);
  return st;
}

int cont_eq_run(cont_eq *b, const double *x0, const double *p0, double dir) {
  int st = cont_eq_set(b, x0, p0, dir);
  if (st) return st;
  while (cont_eq_test(b) == CONT_CONTINUE)
    if ((st = cont_eq_iterate(b))) return st;
  return CONT_SUCCESS;
}

int cont_eq_nrows(const cont_eq *b) { return b ? b->nrows : -1; }

int cont_eq_get_row(const cont_eq *b, int i, cont_eq_row *row) {
  if (!b || !row || i < 0 || i >= b->nrows) return CONT_EINVAL;
  row->x = &b->rx[(size_t)i * b->n];
  row->p = &b->rp[(size_t)i * b->np];
  row->nunstable = b->rnun[i];
  memcpy(row->tf, &b->rtf[(size_t)i * CONT_EQ_NTF], sizeof row->tf);
  row->type = b->rtype[i];
  row->special = b->rspec[i];
  return CONT_SUCCESS;
}

int cont_eq_nspecial(const cont_eq *b) { return b ? b->nsp : -1; }

int cont_eq_get_special(const cont_eq *b, int s, cont_eq_special *out) {
  if (!b || !out || s < 0 || s >= b->nsp) return CONT_EINVAL;
  const sp_store *sp = &b->sp[s];
  out->type = sp->type;
  out->status = sp->status;
  out->row = sp->row;
  out->x = sp->x;
  out->p = sp->p;
  out->t = sp->t;
  out->neig = sp->neig;
  out->ev_re = sp->re;
  out->ev_im = sp->im;
  out->omega = sp->omega;
  out->l1 = sp->l1;
  out->a = sp->a;
  out->polish_iters = sp->piters;
  out->user_index = sp->user_index;
  return CONT_SUCCESS;
}

int cont_eq_nneutral(const cont_eq *b) { return b ? b->nneutral : -1; }
int cont_eq_dim(const cont_eq *b) { return b ? b->n : -1; }
int cont_eq_tf_defined(const cont_eq *b, int j) {
  if (!b || j < 0 || j >= CONT_EQ_NTF) return 0;
  if (j == 2) /* no Hopf test: one dimension, sparse path, or switched off */
    return b->par.detect_hopf && !b->sparse && b->n >= 2;
  return 1;
}
int cont_eq_nparams(const cont_eq *b) { return b ? b->np : -1; }
int cont_eq_param_index(const cont_eq *b) { return b ? b->k : -1; }
int cont_eq_stop_reason(const cont_eq *b) {
  if (!b) return CONT_CURVE_FAILED;
  if (b->start_failed) return CONT_CURVE_FAILED;
  return cont_curve_stop_reason(b->c);
}
const cont_curve_failure_info *cont_eq_failure(const cont_eq *b) {
  if (!b) return NULL;
  if (b->start_failed) return &b->start_fail;
  return cont_curve_failure(b->c);
}
cont_curve *cont_eq_curve(cont_eq *b) { return b ? b->c : NULL; }

const char *cont_eq_stop_name(int reason) {
  return cont_curve_stop_name(reason);
}

int cont_eq_get_stats(const cont_eq *b, cont_curve_stats *curve,
                      cont_eval_stats *eval) {
  if (!b || (!curve && !eval)) return CONT_EINVAL;
  int st = CONT_SUCCESS;
  if (curve) st = cont_curve_get_stats(b->c, curve);
  if (!st && eval) st = cont_eval_get_stats(b->E, eval);
  return st;
}
