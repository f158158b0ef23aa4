/* cycles.c -- swinging and tumbling cycles continued in one parameter
 * (vesflow/cycles.h): workspace, set / iterate / test, the rows. */
#include "vesflow/cycles.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "vesflow/status.h"

#include "cycles_internal.h"
#include "status_internal.h"

const char *vf_cycles_kind_name(int kind) {
  return kind == VF_CYC_SWINGING ? "swinging" : kind == VF_CYC_TUMBLING ? "tumbling" : "?";
}

const char *vf_cycles_stop_name(int stop) {
  static const char *const names[] = {
      "running", "end of the range", "alpha_D -> 0: the tumbling-to-swinging connection",
      "period bound", "maximum number of points", "closed branch", "failed"};
  return stop >= 0 && stop <= VF_CYC_STOP_FAILED ? names[stop] : "?";
}

const char *vf_cycles_sp_name(int type) {
  static const char *const names[] = {"HB", "EP", "LPC", "PD", "NS", "TS", "EP"};
  return type >= 0 && type <= VF_CYC_SP_END ? names[type] : "?";
}

void vf_cycles_params_default(vf_cycles_params *p) {
  memset(p, 0, sizeof *p);
  cont_po_params_default(&p->po);
  p->po.ntst = 120; /* the regular chart's end at alpha_end 1e-12: p to 4e-12
                       (60: 1e-8; the s chart ran with 60) */
  cont_po_branch_params_default(&p->branch);
  p->branch.curve.h0 = 0.01;
  p->branch.curve.hmax = 0.05;
  p->branch.curve.max_points = 400;
  p->branch.curve.box_on_edge = 1;
  p->branch.tmax = 1e4;
  p->branch.hopf_eps = 1e-3;
  p->branch.adapt_every = 3;
  vf_continue_params_default(&p->cont);
  p->alpha_end = 1e-4;
  p->t_transient_strain = 400.0;
  p->law_points = 5;
  p->connection_bracket = 0.05;
  p->log_shear = 1;
  p->chart = VF_CYC_CHART_REGULAR;
}

int vf_cycles_params_check(const vf_cycles_params *p, char *msg, size_t len) {
  if (!p) return vf__invalid(msg, len, "cycles: params is NULL");
  if (p->chart != VF_CYC_CHART_S && p->chart != VF_CYC_CHART_REGULAR)
    return vf__invalid(msg, len, "cycles: chart must be VF_CYC_CHART_S or VF_CYC_CHART_REGULAR");
  double amin = p->chart == VF_CYC_CHART_S ? VF_CYC_ALPHA_END_MIN_S : VF_CYC_ALPHA_END_MIN;
  if (!(p->alpha_end >= amin && p->alpha_end <= 0.1))
    return vf__invalid(msg, len, "cycles: alpha_end must be in [%g, 0.1]%s", amin,
                       p->chart == VF_CYC_CHART_S ? " in the s chart" : "");
  if (!(p->t_transient_strain >= 0 && p->t_transient_strain <= 1e6))
    return vf__invalid(msg, len, "cycles: t_transient_strain must be in [0, 1e6]");
  if (p->law_points < 3 || p->law_points > 32)
    return vf__invalid(msg, len, "cycles: law_points must be in [3, 32]");
  if (!(p->connection_bracket >= 0 && p->connection_bracket <= 1))
    return vf__invalid(msg, len, "cycles: connection_bracket must be in [0, 1]");
  if (p->log_shear != 0 && p->log_shear != 1)
    return vf__invalid(msg, len, "cycles: log_shear must be 0 or 1");
  if (p->n_at_values > 0 && !p->at_values)
    return vf__invalid(msg, len, "cycles: at_values is NULL with n_at_values > 0");
  if (p->n_at_values > 1000)
    return vf__invalid(msg, len, "cycles: n_at_values must be <= 1000");
  if (p->branch.detect_pd != 1)
    return vf__invalid(msg, len, "cycles: branch.detect_pd must be 1 (the s chart "
                       "reads the multiplier from the PD test 1 + mu)");
  return vf_continue_params_check(&p->cont, msg, len);
}

static int check_alloc_args(const vf_shape_table *table, const vf_params *base,
                            vf_param_id vary, double from, double to, int kind,
                            char *msg, size_t len) {
  if (!table || !base) return vf__invalid(msg, len, "cycles: table or base is NULL");
  if (vary != VF_PAR_SHEAR && vary != VF_PAR_ETA_IN && vary != VF_PAR_ETA_MB)
    return vf__invalid(msg, len, "cycles: unknown varied parameter");
  if (kind != VF_CYC_SWINGING && kind != VF_CYC_TUMBLING)
    return vf__invalid(msg, len, "cycles: unknown kind");
  if (!(from != to) || !isfinite(from) || !isfinite(to))
    return vf__invalid(msg, len, "cycles: from and to must be finite and differ");
  if (vary == VF_PAR_SHEAR && !(from > 0 && to > 0))
    return vf__invalid(msg, len, "cycles: the shear range must be > 0");
  vf_params q = *base;
  double ends[2] = {from, to};
  for (int i = 0; i < 2; i++) {
    if (vary == VF_PAR_SHEAR) q.shear = ends[i];
    else if (vary == VF_PAR_ETA_IN) q.eta_in = ends[i];
    else q.eta_mb = ends[i];
    if (vf_params_check(&q, msg, len) != VF_SUCCESS) return VF_EINVAL;
  }
  if (vary != VF_PAR_SHEAR && !(base->shear > 0))
    return vf__invalid(msg, len, "cycles: the shear must be > 0");
  if (vf_shape_table_vstar(table) != base->vstar)
    return vf__invalid(msg, len, "cycles: the table is not for V* %g", base->vstar);
  return VF_SUCCESS;
}

/* (C2) of cycles_chart.c is the Keller-Skalak ellipsoid's B. */
static int ks_ellipsoid(const vf_params *p) {
  return p->level == VF_MODEL_ELLIPSOID && p->friction == VF_FRICTION_KS;
}

/* Problem (per_shear, log shear), engine evaluator, orbit, integrator. */
static int alloc_engine(vf_cycles *w) {
  int st;
  vf_problem_params pp = w->par.cont.problem;
  pp.per_shear = 1;
  pp.physical_only = 1;
  w->pr = vf_problem_alloc(w->table, &w->base, &pp, &st);
  if (!w->pr) return st;
  if (w->vary == VF_PAR_SHEAR && w->par.log_shear &&
      (st = vf_problem_set_log(w->pr, VF_PAR_SHEAR, 1)))
    return st;
  w->E = cont_eval_alloc(vf_problem_cont(w->pr), NULL);
  w->po = w->E ? cont_po_alloc(w->E, &w->par.po) : NULL;
  w->ode = w->E ? cont_ode_alloc(w->E, NULL) : NULL;
  w->model = vf_model_alloc(w->table, &w->base, &st);
  if (!(w->E && w->po && w->ode && w->model)) return VF_ENOMEM;
  w->regular = w->par.chart == VF_CYC_CHART_REGULAR && ks_ellipsoid(&w->base);
  if (!w->regular) return VF_SUCCESS;
  if ((st = vf__cyc_chart_init(&w->chart, w->pr, w->table, w->par.po.ncol))) return st;
  w->Ec = cont_eval_alloc(&w->chart.cp, NULL);
  w->poc = w->Ec ? cont_po_alloc(w->Ec, &w->par.po) : NULL;
  w->tr_tau = malloc((VF_CYC_TRANSFER + 1) * sizeof *w->tr_tau);
  w->tr_x = malloc(2 * (VF_CYC_TRANSFER + 1) * sizeof *w->tr_x);
  return w->poc && w->tr_tau && w->tr_x ? VF_SUCCESS : VF_ENOMEM;
}

vf_cycles *vf_cycles_alloc(const vf_shape_table *table, const vf_params *base,
                           vf_param_id vary, double from, double to, int kind,
                           const vf_cycles_params *params, int *status,
                           char *msg, size_t msglen) {
  int st = check_alloc_args(table, base, vary, from, to, kind, msg, msglen);
  vf_cycles_params def;
  if (!params) vf_cycles_params_default(&def);
  if (st == VF_SUCCESS) st = vf_cycles_params_check(params ? params : &def, msg, msglen);
  if (st == VF_SUCCESS && !ks_ellipsoid(base) &&
      (params ? params : &def)->alpha_end < VF_CYC_ALPHA_END_MIN_S)
    st = vf__invalid(msg, msglen, "cycles: alpha_end must be >= %g for a model level other "
                     "than the Keller-Skalak ellipsoid (the s chart)", VF_CYC_ALPHA_END_MIN_S);
  vf_cycles *w = st == VF_SUCCESS ? calloc(1, sizeof *w) : NULL;
  if (st == VF_SUCCESS && !w) st = VF_ENOMEM;
  if (w) {
    w->table = table, w->base = *base, w->vary = vary;
    w->from = from, w->to = to, w->kind = kind;
    w->par = params ? *params : def;
    w->alpha_max = vf_shape_table_alpha_max(table);
    st = alloc_engine(w);
    if (st != VF_SUCCESS) {
      vf_cycles_free(w);
      w = NULL;
    }
  }
  if (status) *status = st;
  return w;
}

void vf_cycles_free(vf_cycles *w) {
  if (!w) return;
  cont_po_branch_free(w->br);
  cont_ode_free(w->ode);
  cont_po_free(w->po);
  cont_eval_free(w->E);
  vf_problem_free(w->pr);
  vf_model_free(w->model);
  cont_po_free(w->poc);
  cont_eval_free(w->Ec);
  vf__cyc_chart_release(&w->chart);
  free(w->tr_tau);
  free(w->tr_x);
  free(w->starts);
  free(w->branches);
  free(w->rows);
  free(w->sp);
  free(w);
}

/* Grow an array of n elements to hold one more (doubling). */
static int grow(void **a, size_t *cap, size_t n, size_t size) {
  if (n < *cap) return VF_SUCCESS;
  size_t nc = *cap ? 2 * *cap : 16;
  void *q = realloc(*a, nc * size);
  if (!q) return VF_ENOMEM;
  *a = q, *cap = nc;
  return VF_SUCCESS;
}

int vf__cyc_add_special(vf_cycles *w, const vf_cycles_special *sp) {
  if (grow((void **)&w->sp, &w->capsp, w->nsp, sizeof *w->sp)) return VF_ENOMEM;
  w->sp[w->nsp++] = *sp;
  return VF_SUCCESS;
}

/* The event g = min alpha_D / alpha_max - alpha_end (the end at alpha_D -> 0;
 * min alpha_D is at the largest s of the orbit, the smallest xi); in the
 * regular chart g = ln(min alpha_D / (alpha_end alpha_max)) (linear in
 * xi_min: located as well at alpha_end 1e-100), and g[1 + n_at_values ..
 * 3 + n_at_values] carry vf__cyc_chart_measures to the rows (all > 0:
 * never located). */
static int connection_event(const cont_po_orbit *o, double *g, void *user) {
  const vf_cycles *w = user;
  size_t nat = w->par.n_at_values;
  if (w->regular) {
    double xi = cont_po_orbit_min(o, 0, NULL), e = exp(xi);
    g[0] = xi + log(2.0 * w->chart.sm - e) - log(w->par.alpha_end * w->alpha_max);
    int st = vf__cyc_chart_measures(&w->chart, o, &g[1 + nat]);
    if (st != 0) return st;
  } else {
    double smax = cont_po_orbit_max(o, 0, NULL);
    g[0] = (w->alpha_max - smax * smax) / w->alpha_max - w->par.alpha_end;
  }
  /* g_1+j: the varied parameter (engine coordinate) minus at_values[j] */
  for (size_t j = 0; j < nat; j++)
    g[1 + j] = o->p[w->vary] - vf_problem_param_coord(w->pr, w->par.at_values[j], w->vary);
  return 0;
}

int vf_cycles_set(vf_cycles *w) {
  if (!w) return VF_EINVAL;
  cont_po_branch_free(w->br);
  w->br = NULL;
  w->nbr = w->nrows = w->nsp = 0;
  w->msg[0] = '\0';
  w->is_set = 0;
  int st = vf__cyc_find_starts(w);
  if (st == VF_SUCCESS && w->nstart == 0) st = VF_EFAILED;
  w->is_set = st == VF_SUCCESS;
  return st;
}

/* theta range shifted by a multiple of pi: midpoint in (-pi/2, pi/2]. */
static void center_theta(double *lo, double *hi) {
  double k = ceil((0.5 * (*lo + *hi) - M_PI / 2) / M_PI);
  *lo -= k * M_PI, *hi -= k * M_PI;
}

/* Engine row i of the current branch as a vf_cycles_row. */
static void convert_row(const vf_cycles *w, int i, vf_cycles_row *r) {
  cont_po_row er;
  cont_po_branch_get_row(w->br, i, &er);
  double shear = vf_problem_param_value(w->pr, er.p, VF_PAR_SHEAR);
  r->param = vf_problem_param_value(w->pr, er.p, w->vary);
  /* on an end of the range (box edge, start): the value given, not exp(ln) */
  if (er.p[w->vary] == vf_problem_param_coord(w->pr, w->from, w->vary)) r->param = w->from;
  if (er.p[w->vary] == vf_problem_param_coord(w->pr, w->to, w->vary)) r->param = w->to;
  r->mu = er.tf[1] - 1.0; /* the PD test of a planar cycle is 1 + mu */
  if (w->regular) { /* xi is largest where alpha_D is */
    const double *meas = er.tf + CONT_PO_NTF + 1 + w->par.n_at_values;
    r->period = meas[0] / shear;
    r->mu = meas[2];
    r->alpha_min = vf__cyc_chart_alpha(&w->chart, er.xmin[0]);
    r->alpha_max = vf__cyc_chart_alpha(&w->chart, er.xmax[0]);
    r->amplitude = sqrt(meas[1]);
  } else {
    r->period = er.T / shear;
    r->alpha_min = w->alpha_max - er.xmax[0] * er.xmax[0];
    r->alpha_max = w->alpha_max - er.xmin[0] * er.xmin[0];
    r->amplitude = er.l2;
  }
  r->theta_min = er.xmin[1], r->theta_max = er.xmax[1];
  center_theta(&r->theta_min, &r->theta_max);
  r->winding = w->kind == VF_CYC_TUMBLING ? 1 : 0;
  /* the regular chart's mu is Liouville's, not the monodromy's */
  r->stable = (w->regular || er.nunstable == 0) && fabs(r->mu) < 1;
  r->label = 0;
  r->at_value = -1;
}

static int special_type(int engine_type) {
  switch (engine_type) {
  case CONT_PO_SP_LPC: return VF_CYC_SP_LPC;
  case CONT_PO_SP_PD: return VF_CYC_SP_PD;
  case CONT_PO_SP_NS: return VF_CYC_SP_NS;
  case CONT_PO_SP_UZ: return VF_CYC_SP_CONNECTION;
  default: return -1;
  }
}

static void special_from_row(const vf_cycles *w, int type, const vf_cycles_row *r,
                             vf_cycles_special *sp) {
  memset(sp, 0, sizeof *sp);
  sp->type = type, sp->branch = w->nbr - 1, sp->row = w->nrows - 1;
  sp->param = r->param, sp->period = r->period, sp->mu = r->mu;
  sp->alpha_min = r->alpha_min;
  sp->l1 = sp->omega = sp->p_star = sp->shear_conn = NAN;
}

/* Next to the connection the branch's parameter stops moving within the
 * collocation's resolution (|p - p*| ~ alpha_min^nu, below 1e-12 relative
 * at alpha_min 1e-11 in the eta_in plane) and the tangent's parameter
 * component changes sign on noise: an LPC located where the last
 * law_points rows span less than 1e-9 (1 + |p|) in the parameter is no
 * fold. */
static int param_frozen(const vf_cycles *w, const vf_cycles_branch *b) {
  size_t n = b->nrows < (size_t)w->par.law_points ? b->nrows : (size_t)w->par.law_points;
  if (n < 3) return 0;
  const vf_cycles_row *r = &w->rows[b->first_row + b->nrows - n];
  double lo = r[0].param, hi = r[0].param;
  for (size_t i = 1; i < n; i++) lo = fmin(lo, r[i].param), hi = fmax(hi, r[i].param);
  return hi - lo < 1e-9 * (1.0 + fabs(hi));
}

/* Convert the engine rows not seen yet; a located connection event ends
 * the branch (*at_connection). */
static int take_rows(vf_cycles *w, int *at_connection) {
  vf_cycles_branch *b = &w->branches[w->nbr - 1];
  int n = cont_po_branch_nrows(w->br);
  for (; w->engine_seen < n && !*at_connection; w->engine_seen++) {
    if (grow((void **)&w->rows, &w->caprow, w->nrows, sizeof *w->rows)) return VF_ENOMEM;
    vf_cycles_row *r = &w->rows[w->nrows++];
    convert_row(w, w->engine_seen, r);
    b->nrows++;
    cont_po_row er;
    cont_po_branch_get_row(w->br, w->engine_seen, &er);
    int type = special_type(er.type);
    cont_po_special es;
    if (type == VF_CYC_SP_CONNECTION && er.special >= 0 &&
        cont_po_branch_get_special(w->br, er.special, &es) == 0 && es.which > 0) {
      r->at_value = es.which - 1; /* a grid value, not the connection */
      continue;
    }
    if (type < 0 || (type == VF_CYC_SP_LPC && param_frozen(w, b))) continue;
    r->label = type + 1;
    vf_cycles_special sp;
    special_from_row(w, type, r, &sp);
    if (type == VF_CYC_SP_CONNECTION) {
      *at_connection = 1;
      vf__cyc_connection(w, w->nbr - 1, &sp);
    }
    if (vf__cyc_add_special(w, &sp)) return VF_ENOMEM;
  }
  return VF_SUCCESS;
}

/* Begin the branch of the next start: engine branch, first row, start
 * special point. */
static int begin_branch(vf_cycles *w) {
  const vf__cyc_start *s = &w->starts[w->next_start++];
  if (grow((void **)&w->branches, &w->capbr, w->nbr, sizeof *w->branches))
    return VF_ENOMEM;
  vf_cycles_branch *b = &w->branches[w->nbr++];
  memset(b, 0, sizeof *b);
  b->kind = w->kind, b->first_row = w->nrows;
  cont_po_branch_params bp = w->par.branch;
  /* regular chart: the period in tau grows like |ln alpha_min| towards the
   * connection, so the step cap is relative to it (component T of the
   * tracer's y = (c U, T, p)) */
  if (w->regular && bp.curve.hmax_rel_index == -1)
    bp.curve.hmax_rel_index = 2 * (w->par.po.ntst * w->par.po.ncol + 1);
  /* a planar cycle has mu = exp(int tr J) > 0: no period doubling; the
   * regular chart's mu is Liouville's (the monodromy's PD test loses its
   * trivial multiplier near alpha_D = 0 and crosses 0 spuriously) */
  if (w->regular) bp.detect_pd = 0;
  w->br = cont_po_branch_alloc(w->regular ? w->poc : w->po, w->vary,
                               1 + (int)w->par.n_at_values + (w->regular ? 3 : 0),
                               connection_event, w, &bp);
  if (!w->br) return VF_ENOMEM;
  double lo = vf_problem_param_coord(w->pr, fmin(w->from, w->to), w->vary);
  double hi = vf_problem_param_coord(w->pr, fmax(w->from, w->to), w->vary);
  int st = cont_po_branch_set_pbox(w->br, lo, hi);
  if (st == 0) st = vf__cyc_start_branch(w, s);
  w->engine_seen = 0;
  vf_cycles_special sp;
  memset(&sp, 0, sizeof sp);
  sp.type = s->integrated ? VF_CYC_SP_START : VF_CYC_SP_HOPF;
  sp.branch = w->nbr - 1, sp.row = w->nrows, sp.param = s->param;
  sp.period = s->integrated ? s->period : 2 * M_PI / s->omega;
  sp.mu = 1.0, sp.l1 = s->l1, sp.omega = s->omega;
  sp.alpha_min = vf_model_alpha_of_s(w->model, s->x[0]);
  sp.p_star = sp.shear_conn = NAN;
  w->nsp_branch_start = w->nsp;
  if (vf__cyc_add_special(w, &sp)) return VF_ENOMEM;
  return st;
}

/* Record why the current branch stopped and release its engine branch. */
static void end_branch(vf_cycles *w, int stop, int status) {
  vf_cycles_branch *b = &w->branches[w->nbr - 1];
  b->stop = stop;
  b->status = status;
  b->engine_points = cont_po_branch_nrows(w->br);
  b->engine_specials = cont_po_branch_nspecial(w->br);
  if (stop == VF_CYC_STOP_FAILED) {
    const cont_curve_failure_info *fi = cont_po_branch_failure(w->br);
    snprintf(b->message, sizeof b->message, "%s%s%s", vf_strerror(status),
             fi && fi->what ? ": " : "", fi && fi->what ? fi->what : "");
    snprintf(w->msg, sizeof w->msg, "branch %zu: %s", w->nbr - 1, b->message);
  }
  if (b->nrows > 0 && stop != VF_CYC_STOP_CONNECTION) {
    vf_cycles_row *r = &w->rows[w->nrows - 1];
    vf_cycles_special sp;
    special_from_row(w, VF_CYC_SP_END, r, &sp);
    if (!r->label) r->label = VF_CYC_SP_END + 1;
    vf__cyc_add_special(w, &sp);
  }
  cont_po_branch_free(w->br);
  w->br = NULL;
}

static int stop_from_engine(int reason) {
  switch (reason) {
  case CONT_CURVE_BOX: return VF_CYC_STOP_RANGE;
  case CONT_CURVE_MAXPOINTS: return VF_CYC_STOP_MAXPOINTS;
  case CONT_CURVE_CLOSED: return VF_CYC_STOP_CLOSED;
  case CONT_PO_STOP_PERIOD: return VF_CYC_STOP_PERIOD;
  default: return VF_CYC_STOP_FAILED;
  }
}

int vf_cycles_iterate(vf_cycles *w) {
  if (!w || !w->is_set) return VF_EINVAL;
  int st, at_conn = 0;
  if (!w->br) {
    if (w->next_start >= w->nstart) return VF_EINVAL;
    st = begin_branch(w);
  } else {
    st = cont_po_branch_iterate(w->br);
  }
  if (st == VF_ENOMEM) return st;
  int tst = take_rows(w, &at_conn);
  if (tst != VF_SUCCESS) return tst;
  const vf_cycles_branch *cur = &w->branches[w->nbr - 1];
  if (cur->nrows > 0 && w->rows[cur->first_row].label == 0) /* the start row */
    w->rows[cur->first_row].label = w->sp[w->nsp_branch_start].type + 1;
  if (st != 0) end_branch(w, VF_CYC_STOP_FAILED, vf_status_from_cont(st));
  else if (at_conn) end_branch(w, VF_CYC_STOP_CONNECTION, 0);
  else if (cont_po_branch_test(w->br) == CONT_SUCCESS) {
    take_rows(w, &at_conn); /* the engine may relabel its last row */
    end_branch(w, stop_from_engine(cont_po_branch_stop_reason(w->br)), 0);
  }
  return VF_SUCCESS;
}

int vf_cycles_test(const vf_cycles *w) {
  if (!w || !w->is_set) return VF_EINVAL;
  return w->br || w->next_start < w->nstart ? VF_CONTINUE : VF_SUCCESS;
}

int vf_cycles_run(vf_cycles *w) {
  int st = vf_cycles_set(w);
  while (st == VF_SUCCESS && (st = vf_cycles_test(w)) == VF_CONTINUE)
    st = vf_cycles_iterate(w);
  return st;
}

const char *vf_cycles_message(const vf_cycles *w) { return w ? w->msg : ""; }
size_t vf_cycles_nbranches(const vf_cycles *w) { return w ? w->nbr : 0; }
const vf_cycles_branch *vf_cycles_get_branch(const vf_cycles *w, size_t b) {
  return w && b < w->nbr ? &w->branches[b] : NULL;
}
size_t vf_cycles_nrows(const vf_cycles *w) { return w ? w->nrows : 0; }
const vf_cycles_row *vf_cycles_get_row(const vf_cycles *w, size_t i) {
  return w && i < w->nrows ? &w->rows[i] : NULL;
}
size_t vf_cycles_nspecial(const vf_cycles *w) { return w ? w->nsp : 0; }
const vf_cycles_special *vf_cycles_get_special(const vf_cycles *w, size_t k) {
  return w && k < w->nsp ? &w->sp[k] : NULL;
}
const vf_cycles_params *vf_cycles_get_params(const vf_cycles *w) {
  return w ? &w->par : NULL;
}

const vf_cycles_row *vf_cycles_row_at(const vf_cycles *w, size_t b, size_t j) {
  if (!w || b >= w->nbr || j >= w->par.n_at_values) return NULL;
  const vf_cycles_branch *br = &w->branches[b];
  for (size_t i = br->first_row; i < br->first_row + br->nrows; i++)
    if (w->rows[i].at_value == (int)j || w->rows[i].param == w->par.at_values[j])
      return &w->rows[i];
  return NULL;
}
