/* continue.c -- equilibrium branches of the model in one parameter
 * (see include/vesflow/continue.h). */
#include "vesflow/continue.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct {
  vf_continue_branch pub;
  vf_failure fail; /* the engine's failure record, last good point */
  size_t first_row, first_sp;
} branch_store;

struct vf_continue {
  vf_continue_params par;
  vf_param_id vary;
  double from, to;
  double s_max;
  vf_problem *pr;
  vf_fp_workspace *fpw;
  cont_eval *E;
  cont_eq *eq;
  double pend[2][VF_PROBLEM_NP]; /* engine parameters at from, at to */
  vf_fixed_point start[2 * VF_FP_MAX_POINTS];
  int start_end[2 * VF_FP_MAX_POINTS];    /* 0: at from, 1: at to */
  int start_branch[2 * VF_FP_MAX_POINTS];
  size_t nstart, nfrom, next; /* starts 0..nfrom-1 are at from */
  int end_status[2];           /* the finder's status at from, at to */
  int is_set;
  branch_store br[2 * VF_FP_MAX_POINTS];
  size_t nbr;
  vf_continue_row *rows;
  size_t nrows, cap_rows;
  vf_continue_special *sp;
  size_t nsp, cap_sp;
};

static const char *const label_names[] = {"-", "LP", "BP", "HB", "EP"};

const char *vf_continue_label_name(int label) {
  return label >= 0 && label <= VF_CONT_EP ? label_names[label] : "?";
}

const char *vf_continue_stop_name(int stop) {
  switch (stop) {
  case VF_CONT_STOP_RANGE: return "end of the parameter range";
  case VF_CONT_STOP_JOINED: return "returned to the start value at another fixed point";
  case VF_CONT_STOP_PROLATE: return "end of the shape family at alpha_D = alpha_max (s = 0)";
  case VF_CONT_STOP_OBLATE: return "oblate end of the shape family (alpha_D -> 0)";
  case VF_CONT_STOP_CLOSED: return "closed branch (returned to its start)";
  case VF_CONT_STOP_MAXPOINTS: return "maximum number of points reached";
  case VF_CONT_STOP_FAILED: return "continuation failed";
  default: return "?";
  }
}

void vf_continue_params_default(vf_continue_params *p) {
  cont_eq_params_default(&p->eq);
  p->eq.curve.h0 = 0.01;
  p->eq.curve.hmax = 0.02;
  p->eq.curve.max_angle = 0.2;
  p->eq.curve.tol_res = 1e-12;
  p->eq.curve.box_on_edge = 1;
  p->eq.curve.max_points = 20000;
  vf_problem_params_default(&p->problem);
  p->problem.physical_only = 1;
  p->problem.per_shear = 1;
  vf_fp_params_default(&p->fp);
  p->s_hi_frac = 1.0 - 1e-6;
  p->join_tol = 1e-7;
}

void vf_continue_params_set_step_max(vf_continue_params *p, double hmax) {
  p->eq.curve.hmax = hmax;
  if (p->eq.curve.h0 > hmax) p->eq.curve.h0 = hmax;
}

int vf_continue_params_check(const vf_continue_params *p, char *msg, size_t msglen) {
  const char *bad = NULL;
  if (!p) bad = "params (NULL)";
  else if (p->eq.curve.box_on_edge != 1) bad = "eq.curve.box_on_edge (must be 1)";
  else if (!(p->s_hi_frac > 0.0 && p->s_hi_frac < 1.0)) bad = "s_hi_frac (in (0, 1))";
  else if (!(p->join_tol > 0.0 && p->join_tol < 1e-2)) bad = "join_tol (in (0, 1e-2))";
  else if (p->problem.physical_only != 1) bad = "problem.physical_only (must be 1)";
  if (!bad) return VF_SUCCESS;
  if (msg && msglen) snprintf(msg, msglen, "vf_continue_params: %s", bad);
  return VF_EINVAL;
}

static int alloc_fail(int *status, int code, char *msg, size_t msglen, const char *what) {
  if (status) *status = code;
  if (msg && msglen && what) snprintf(msg, msglen, "%s", what);
  return 0;
}

/* Check both ends of the range with the model's own check. */
static int check_range(const vf_params *base, vf_param_id vary, double from, double to,
                       int log_scale, char *msg, size_t msglen) {
  if (vary < 0 || vary >= VF_PROBLEM_NP || !isfinite(from) || !isfinite(to) || from == to) {
    if (msg && msglen) snprintf(msg, msglen, "vary must be a parameter and from != to, finite");
    return VF_EINVAL;
  }
  if ((log_scale || vary == VF_PAR_SHEAR) && !(from > 0.0 && to > 0.0)) {
    if (msg && msglen) snprintf(msg, msglen, "from and to must be > 0 %s",
                                log_scale ? "on a log scale" : "for the shear");
    return VF_EINVAL;
  }
  double ends[2] = {from, to};
  for (int e = 0; e < 2; e++) {
    vf_params q = *base;
    double *v = vary == VF_PAR_SHEAR ? &q.shear : vary == VF_PAR_ETA_IN ? &q.eta_in : &q.eta_mb;
    *v = ends[e];
    if (vf_params_check(&q, msg, msglen) != VF_SUCCESS) return VF_EINVAL;
  }
  return VF_SUCCESS;
}

static int build_engine(vf_continue *w, int log_scale) {
  if (log_scale && vf_problem_set_log(w->pr, w->vary, 1) != VF_SUCCESS) return VF_EINVAL;
  /* in ln of the parameter the steps are uniform in decades already */
  if (log_scale) w->par.eq.curve.hmax_rel_index = -1;
  w->E = cont_eval_alloc(vf_problem_cont(w->pr), NULL);
  w->eq = w->E ? cont_eq_alloc(w->E, (int)w->vary, &w->par.eq) : NULL;
  w->fpw = vf_fp_alloc(&w->par.fp);
  if (!w->E || !w->eq || !w->fpw) return VF_ENOMEM;
  double lo = vf_problem_param_coord(w->pr, fmin(w->from, w->to), w->vary);
  double hi = vf_problem_param_coord(w->pr, fmax(w->from, w->to), w->vary);
  if (cont_eq_set_pbox(w->eq, lo, hi) != CONT_SUCCESS) return VF_EINVAL;
  /* the physical family: s in [0, s_hi_frac s_max] (header) */
  if (cont_curve_set_box(cont_eq_curve(w->eq), 0, 0.0, w->par.s_hi_frac * w->s_max) !=
      CONT_SUCCESS)
    return VF_EINVAL;
  vf_problem_param_vector(w->pr, w->pend[0]);
  memcpy(w->pend[1], w->pend[0], sizeof w->pend[1]);
  w->pend[1][w->vary] = vf_problem_param_coord(w->pr, w->to, w->vary);
  return VF_SUCCESS;
}

vf_continue *vf_continue_alloc(const vf_shape_table *table, const vf_params *base,
                               vf_param_id vary, double from, double to,
                               int log_scale, const vf_continue_params *params,
                               int *status, char *msg, size_t msglen) {
  vf_continue_params par;
  if (params) par = *params; else vf_continue_params_default(&par);
  if (!table || !base) {
    alloc_fail(status, VF_EINVAL, msg, msglen, "table and base parameters required");
    return NULL;
  }
  if (vf_continue_params_check(&par, msg, msglen) != VF_SUCCESS ||
      check_range(base, vary, from, to, log_scale, msg, msglen) != VF_SUCCESS) {
    alloc_fail(status, VF_EINVAL, NULL, 0, NULL);
    return NULL;
  }
  vf_continue *w = calloc(1, sizeof *w);
  if (!w) {
    alloc_fail(status, VF_ENOMEM, msg, msglen, "out of memory");
    return NULL;
  }
  w->par = par;
  w->vary = vary;
  w->from = from;
  w->to = to;
  w->s_max = vf_model_level_s_max(table, base); /* the model level's circle */
  vf_params p0 = *base;
  if (vary == VF_PAR_SHEAR) p0.shear = from;
  else if (vary == VF_PAR_ETA_IN) p0.eta_in = from;
  else p0.eta_mb = from;
  int st = VF_SUCCESS;
  w->pr = vf_problem_alloc(table, &p0, &par.problem, &st);
  if (st == VF_SUCCESS) st = build_engine(w, log_scale);
  if (st != VF_SUCCESS) {
    alloc_fail(status, st, msg, msglen, st == VF_ENOMEM ? "out of memory" :
               "parameters refused by the model's problem");
    vf_continue_free(w);
    return NULL;
  }
  if (status) *status = VF_SUCCESS;
  return w;
}

void vf_continue_free(vf_continue *w) {
  if (!w) return;
  cont_eq_free(w->eq);
  cont_eval_free(w->E);
  vf_fp_free(w->fpw);
  vf_problem_free(w->pr);
  free(w->rows);
  free(w->sp);
  free(w);
}

/* Append the fixed points at end e (0 from, 1 to) to the start list. */
static int find_starts(vf_continue *w, int e) {
  const vf_model *m;
  int st = vf_problem_model_at(w->pr, w->pend[e], &m);
  size_t n = 0;
  if (st == VF_SUCCESS)
    st = vf_fp_find(w->fpw, m, w->start + w->nstart, VF_FP_MAX_POINTS, &n);
  if (st != VF_SUCCESS) return st;
  if (n > VF_FP_MAX_POINTS) n = VF_FP_MAX_POINTS;
  for (size_t k = w->nstart; k < w->nstart + n; k++) {
    w->start_end[k] = e;
    w->start_branch[k] = -1;
  }
  w->nstart += n;
  return VF_SUCCESS;
}

int vf_continue_set(vf_continue *w) {
  if (!w) return VF_EINVAL;
  w->is_set = 0;
  w->nbr = w->nrows = w->nsp = w->nstart = w->next = 0;
  w->end_status[0] = find_starts(w, 0);
  if (w->end_status[0] != VF_SUCCESS) return w->end_status[0];
  w->nfrom = w->nstart;
  /* without the fixed points at `to` the branches from `from` still are
   * branches: the failure is recorded, not returned */
  w->end_status[1] = find_starts(w, 1);
  w->is_set = 1;
  return VF_SUCCESS;
}

int vf_continue_test(const vf_continue *w) {
  if (!w || !w->is_set) return VF_EINVAL;
  for (size_t k = w->next; k < w->nstart; k++)
    if (w->start_branch[k] < 0) return VF_CONTINUE;
  return VF_SUCCESS;
}

static int grow(void **buf, size_t *cap, size_t need, size_t size) {
  if (need <= *cap) return VF_SUCCESS;
  size_t c = *cap ? *cap : 64;
  while (c < need) c *= 2;
  void *nb = realloc(*buf, c * size);
  if (!nb) return VF_ENOMEM;
  *buf = nb;
  *cap = c;
  return VF_SUCCESS;
}

static int label_of(int cont_type) {
  switch (cont_type) {
  case CONT_SP_FOLD: return VF_CONT_LP;
  case CONT_SP_BP: return VF_CONT_BP;
  case CONT_SP_HOPF: return VF_CONT_HB;
  case CONT_SP_START:
  case CONT_SP_END: return VF_CONT_EP;
  default: return VF_CONT_REGULAR;
  }
}

/* Copy the engine's rows of the branch just traced, classified with the
 * model's (unscaled) Jacobian. */
static int copy_rows(vf_continue *w, branch_store *b) {
  int n = cont_eq_nrows(w->eq), st;
  if ((st = grow((void **)&w->rows, &w->cap_rows, w->nrows + (size_t)n, sizeof *w->rows)))
    return st;
  for (int i = 0; i < n; i++) {
    cont_eq_row row;
    cont_eq_get_row(w->eq, i, &row);
    vf_continue_row *r = &w->rows[w->nrows];
    if ((st = vf_problem_classify(w->pr, row.x, row.p, &r->fp)) != VF_SUCCESS) return st;
    r->param = vf_problem_param_value(w->pr, row.p, w->vary);
    r->n_unstable = row.nunstable;
    r->label = label_of(row.type);
    w->nrows++;
    b->pub.nrows++;
  }
  return VF_SUCCESS;
}

/* One special point in physical units (header: omega and eigenvalues from
 * the model's Jacobian, a rescaled by the shear). */
static int convert_special(vf_continue *w, const cont_eq_special *e, vf_continue_special *o) {
  vf_fixed_point fp;
  int st = vf_problem_classify(w->pr, e->x, e->p, &fp);
  if (st != VF_SUCCESS) return st;
  double g = vf_problem_param_value(w->pr, e->p, VF_PAR_SHEAR);
  o->type = label_of(e->type);
  o->status = e->status;
  o->row = (size_t)e->row;
  o->param = vf_problem_param_value(w->pr, e->p, w->vary);
  o->alpha = fp.alpha;
  o->theta = fp.theta;
  o->s = fp.s;
  /* NAN: not defined at this kind of point (continue.h) */
  o->omega = e->type == CONT_SP_HOPF && isfinite(e->omega) ? fabs(fp.eig_im[0]) : NAN;
  o->coef = e->type == CONT_SP_HOPF ? e->l1 : e->type == CONT_SP_FOLD ? e->a * g : NAN;
  for (int j = 0; j < 2; j++) {
    o->ev_re[j] = fp.eig_re[j];
    o->ev_im[j] = fp.eig_im[j];
  }
  return VF_SUCCESS;
}

static int copy_specials(vf_continue *w, branch_store *b) {
  int n = cont_eq_nspecial(w->eq), st;
  if ((st = grow((void **)&w->sp, &w->cap_sp, w->nsp + (size_t)n, sizeof *w->sp))) return st;
  for (int k = 0; k < n; k++) {
    cont_eq_special e;
    cont_eq_get_special(w->eq, k, &e);
    if ((st = convert_special(w, &e, &w->sp[w->nsp])) != VF_SUCCESS) return st;
    w->nsp++;
    b->pub.nspecial++;
  }
  return VF_SUCCESS;
}

/* Distance in (s, theta mod pi). */
static double state_distance(double s1, double t1, double s2, double t2) {
  double dt = remainder(t1 - t2, M_PI);
  return fmax(fabs(s1 - s2), fabs(dt));
}

/* The untraced start fixed point at end e the branch's last point x lies
 * on, or -1. */
static int joined_start(const vf_continue *w, const double *x, int e) {
  for (size_t k = w->next; k < w->nstart; k++)
    if (w->start_branch[k] < 0 && w->start_end[k] == e &&
        state_distance(x[0], x[1], w->start[k].s, w->start[k].theta) <= w->par.join_tol)
      return (int)k;
  return -1;
}

/* Why the engine's run of the branch stopped (header's vf_continue_stop). */
static void classify_stop(vf_continue *w, branch_store *b, int st) {
  vf_continue_branch *p = &b->pub;
  p->joined = -1;
  vf_failure_clear(&b->fail);
  if (st != CONT_SUCCESS) {
    const cont_curve_failure_info *fi = cont_eq_failure(w->eq);
    vf_failure_from_cont(&b->fail, st, cont_eq_stop_reason(w->eq), fi);
    p->stop = VF_CONT_STOP_FAILED;
    p->status = st;
    snprintf(p->message, sizeof p->message, "%s%s%s", cont_strerror(st),
             fi && fi->what && fi->what[0] ? ": " : "", fi && fi->what ? fi->what : "");
    return;
  }
  int reason = cont_eq_stop_reason(w->eq);
  if (reason == CONT_CURVE_MAXPOINTS) p->stop = VF_CONT_STOP_MAXPOINTS;
  else if (reason == CONT_CURVE_CLOSED) p->stop = VF_CONT_STOP_CLOSED;
  else {
    const double *y = cont_curve_y(cont_eq_curve(w->eq));
    if (y[0] <= 0.0) p->stop = VF_CONT_STOP_PROLATE;
    else if (y[0] >= w->par.s_hi_frac * w->s_max) p->stop = VF_CONT_STOP_OBLATE;
    else p->stop = VF_CONT_STOP_RANGE;
    for (int e = 0; e < 2 && p->stop == VF_CONT_STOP_RANGE; e++)
      if (y[2] == w->pend[e][w->vary]) {
        p->joined = joined_start(w, y, e);
        if (p->joined >= 0) p->stop = VF_CONT_STOP_JOINED;
      }
  }
}

/* Continue start fixed point k into the range (towards `to` from `from`,
 * towards `from` from `to`): the start direction is the parameter axis
 * (the tracer corrects at fixed parameter and orients its tangent). */
static int trace(vf_continue *w, size_t k) {
  int e = w->start_end[k];
  double x0[2] = {w->start[k].s, w->start[k].theta};
  double up = (w->to > w->from) == (e == 0) ? 1.0 : -1.0;
  double dir[3] = {0.0, 0.0, up};
  int st = cont_eq_set_along(w->eq, x0, w->pend[e], dir, 0.0);
  while (st == CONT_SUCCESS && cont_eq_test(w->eq) == CONT_CONTINUE) st = cont_eq_iterate(w->eq);
  return st;
}

int vf_continue_iterate(vf_continue *w) {
  if (!w || !w->is_set) return VF_EINVAL;
  while (w->next < w->nstart && w->start_branch[w->next] >= 0) w->next++;
  if (w->next >= w->nstart) return VF_EINVAL;
  size_t k = w->next++;
  branch_store *b = &w->br[w->nbr];
  memset(b, 0, sizeof *b);
  b->pub.start = k;
  b->first_row = w->nrows;
  b->first_sp = w->nsp;
  w->start_branch[k] = (int)w->nbr;
  w->nbr++;
  int st = trace(w, k);
  classify_stop(w, b, st);
  if (b->pub.joined >= 0) w->start_branch[b->pub.joined] = (int)(w->nbr - 1);
  if ((st = copy_rows(w, b)) != VF_SUCCESS) return st;
  if (b->fail.status != VF_SUCCESS && b->pub.nrows > 0) {
    const vf_continue_row *r = &w->rows[w->nrows - 1];
    vf_failure_set_point(&b->fail, r->param, NAN, r->fp.alpha, r->fp.theta,
                         r->fp.s);
  }
  return copy_specials(w, b);
}

int vf_continue_run(vf_continue *w) {
  int st = vf_continue_set(w);
  while (st == VF_SUCCESS && vf_continue_test(w) == VF_CONTINUE) st = vf_continue_iterate(w);
  return st;
}

size_t vf_continue_nstart(const vf_continue *w) { return w ? w->nstart : 0; }

size_t vf_continue_nstart_from(const vf_continue *w) { return w ? w->nfrom : 0; }

int vf_continue_end_status(const vf_continue *w, int end) {
  if (!w || !w->is_set || end < 0 || end > 1) return VF_EINVAL;
  return w->end_status[end];
}

const vf_fixed_point *vf_continue_get_start(const vf_continue *w, size_t k) {
  return w && k < w->nstart ? &w->start[k] : NULL;
}

int vf_continue_start_branch(const vf_continue *w, size_t k) {
  return w && k < w->nstart ? w->start_branch[k] : -1;
}

size_t vf_continue_nbranches(const vf_continue *w) { return w ? w->nbr : 0; }

const vf_continue_branch *vf_continue_get_branch(const vf_continue *w, size_t b) {
  return w && b < w->nbr ? &w->br[b].pub : NULL;
}

const vf_failure *vf_continue_branch_failure(const vf_continue *w, size_t b) {
  return w && b < w->nbr ? &w->br[b].fail : NULL;
}

const vf_continue_row *vf_continue_get_row(const vf_continue *w, size_t b, size_t i) {
  if (!w || b >= w->nbr || i >= w->br[b].pub.nrows) return NULL;
  return &w->rows[w->br[b].first_row + i];
}

const vf_continue_special *vf_continue_get_special(const vf_continue *w, size_t b,
                                                   size_t k) {
  if (!w || b >= w->nbr || k >= w->br[b].pub.nspecial) return NULL;
  return &w->sp[w->br[b].first_sp + k];
}

const vf_continue_params *vf_continue_get_params(const vf_continue *w) {
  return w ? &w->par : NULL;
}
