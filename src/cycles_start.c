/* cycles_start.c -- where the cycle branches of vesflow/cycles.h begin:
 * the Hopf points of the tank-treading branches (swinging) and the
 * integrated tumbling orbit at `from` (tumbling). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/classify.h"
#include "vesflow/dynamics.h"
#include "cont/cont_status.h"
#include "vesflow/status.h"

#include "cycles_internal.h"

void vf__cyc_engine_p(const vf_cycles *w, double value, double p[VF_PROBLEM_NP]) {
  vf_problem_param_vector(w->pr, p);
  p[w->vary] = vf_problem_param_coord(w->pr, value, w->vary);
}

/* Every located Hopf point of the equilibrium branches over [from, to]. */
static int find_hopf_points(vf_cycles *w) {
  int st;
  int log_scale = w->vary == VF_PAR_SHEAR && w->par.log_shear;
  vf_continue *c = vf_continue_alloc(w->table, &w->base, w->vary, w->from, w->to,
                                     log_scale, &w->par.cont, &st, w->msg,
                                     sizeof w->msg);
  if (!c) return st;
  st = vf_continue_run(c);
  size_t n = 0;
  for (size_t b = 0; b < vf_continue_nbranches(c); b++)
    n += vf_continue_get_branch(c, b)->nspecial;
  w->starts = calloc(n ? n : 1, sizeof *w->starts);
  if (!w->starts) st = VF_ENOMEM;
  for (size_t b = 0; st == VF_SUCCESS && b < vf_continue_nbranches(c); b++) {
    for (size_t k = 0; k < vf_continue_get_branch(c, b)->nspecial; k++) {
      const vf_continue_special *h = vf_continue_get_special(c, b, k);
      if (h->type != VF_CONT_HB || h->status != 0 || !(h->omega > 0)) continue;
      vf__cyc_start *s = &w->starts[w->nstart++];
      s->x[0] = h->s, s->x[1] = h->theta;
      s->param = h->param, s->omega = h->omega, s->l1 = h->coef;
      s->period = 2 * M_PI / h->omega;
    }
  }
  if (st != VF_SUCCESS)
    snprintf(w->msg, sizeof w->msg, "equilibrium branches over [%g, %g]: %s",
             w->from, w->to, vf_strerror(st));
  else if (w->nstart == 0)
    snprintf(w->msg, sizeof w->msg,
             "no Hopf point of the tank-treading branches in [%g, %g]: no "
             "swinging cycle is born there", w->from, w->to);
  vf_continue_free(c);
  return st;
}

/* The attractor of the workspace's kind (tumbling without resets, or
 * smooth swinging) from the first initial condition of classify.h's set
 * that reaches it; *a its measures, *last the kind found otherwise. */
static int classify_kind(vf_cycles *w, const vf_model *m, double *alpha0, double *theta0,
                         vf_attractor *a, int *last) {
  int st, want = w->kind == VF_CYC_TUMBLING ? VF_ATTR_TUMBLING : VF_ATTR_SWINGING_SMOOTH;
  vf_classify_workspace *cw = vf_classify_alloc((vf_model *)m, NULL, &st);
  if (!cw) return st;
  int found = 0;
  for (int i = 0; i < VF_COEXIST_NIC && !found; i++) {
    vf_coexist_initial(m, i, alpha0, theta0);
    st = vf_classify(cw, *alpha0, *theta0, a);
    *last = a->kind;
    found = st == VF_SUCCESS && a->kind == want && a->resets_per_period == 0;
  }
  vf_classify_free(cw);
  return found ? VF_SUCCESS : VF_EFAILED;
}

/* The state (s, theta) at time t_end from (alpha0, theta0),
 * by dynamics.h's adaptive integrator (the one the classification used:
 * it resolves close passages to alpha_D = 0, where the engine's integrator
 * in s loses the side of the flip). */
static int transient(const vf_model *m, double t_end, double alpha0, double theta0,
                     double x[2]) {
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  dp.method = VF_ODE_ADAPTIVE;
  dp.t_end = t_end;
  dp.dt_out = dp.t_end;
  int st;
  vf_dyn *d = vf_dyn_alloc(m, &dp, &st);
  if (!d) return st;
  st = vf_dyn_set(d, alpha0, theta0);
  vf_dyn_sample smp;
  vf_dyn_get(d, &smp);
  while (st == VF_SUCCESS && smp.t < dp.t_end) {
    st = vf_dyn_step(d, dp.t_end);
    vf_dyn_get(d, &smp);
  }
  vf_dyn_free(d);
  x[0] = vf_model_s_of_alpha(m, smp.alpha), x[1] = smp.theta;
  return st;
}

/* An integrated start at `value` continued towards `toward`: classify,
 * then a point on the orbit by the engine's integrator over the transient
 * (strain units: the problem's time unit is 1/shear). */
static int integrated_start(vf_cycles *w, double value, double toward, int *last) {
  double p[VF_PROBLEM_NP];
  vf__cyc_engine_p(w, value, p);
  const vf_model *m;
  int st = vf_problem_model_at(w->pr, p, &m);
  double a0, th0;
  vf_attractor a;
  if (st == VF_SUCCESS) st = classify_kind(w, m, &a0, &th0, &a, last);
  if (st != VF_SUCCESS) return st;
  vf__cyc_start *s = &w->starts[w->nstart];
  s->param = value, s->toward = toward, s->period = a.period, s->integrated = 1;
  s->omega = s->l1 = NAN;
  /* at least as long as the classification took to converge (at large
   * shear the shape relaxes over many periods, tau_b >> period) */
  double t_end = fmax(w->par.t_transient_strain / vf_model_params(m)->shear, a.t_used);
  st = transient(m, t_end, a0, th0, s->x);
  if (st != VF_SUCCESS) {
    snprintf(w->msg, sizeof w->msg, "%s start: integration over %g strain units at %g: %s",
             vf_cycles_kind_name(w->kind), w->par.t_transient_strain, value,
             vf_strerror(st));
    return st;
  }
  w->nstart++;
  return VF_SUCCESS;
}

/* The integrated orbit of the kind at `from` (continued towards `to`), or
 * else at `to` (continued towards `from`). */
static int find_integrated_orbit(vf_cycles *w) {
  if (!w->starts && !(w->starts = calloc(1, sizeof *w->starts))) return VF_ENOMEM;
  int last0 = VF_ATTR_UNDECIDED, last1 = VF_ATTR_UNDECIDED;
  int st = integrated_start(w, w->from, w->to, &last0);
  if (st == VF_EFAILED) st = integrated_start(w, w->to, w->from, &last1);
  if (st == VF_EFAILED)
    snprintf(w->msg, sizeof w->msg, "no %s cycle at %g or %g (the integrated attractors: "
             "%s, %s)", vf_cycles_kind_name(w->kind), w->from, w->to,
             vf_attractor_name(last0), vf_attractor_name(last1));
  return st;
}

int vf__cyc_find_starts(vf_cycles *w) {
  free(w->starts);
  w->starts = NULL;
  w->nstart = w->next_start = 0;
  if (w->kind == VF_CYC_TUMBLING) return find_integrated_orbit(w);
  int st = find_hopf_points(w);
  if (st == VF_SUCCESS && w->nstart == 0) { /* born elsewhere (e.g. at alpha_D = 0) */
    char why[sizeof w->msg];
    memcpy(why, w->msg, sizeof why);
    st = find_integrated_orbit(w);
    if (st == VF_EFAILED) { /* both reasons */
      char also[sizeof w->msg];
      memcpy(also, w->msg, sizeof also);
      snprintf(w->msg, sizeof w->msg, "%.120s; %.120s", why, also);
    } else if (st == VF_SUCCESS) {
      w->msg[0] = '\0';
    }
  }
  return st;
}

/* Hopf start: the eigenvector at the polished point, omega in the engine's
 * time unit (1/shear; in the regular chart alpha_D/shear: at an equilibrium
 * the time change scales the Jacobian by alpha_D, the coordinate change is
 * a similarity). */
static int start_hopf(vf_cycles *w, const vf__cyc_start *s) {
  double p[VF_PROBLEM_NP], qr[2], qi[2], om, x[2] = {s->x[0], s->x[1]};
  vf__cyc_engine_p(w, s->param, p);
  double shear = vf_problem_param_value(w->pr, p, VF_PAR_SHEAR), hint = s->omega / shear;
  if (w->regular) {
    hint *= vf_model_alpha_of_s(w->model, s->x[0]);
    x[0] = vf__cyc_chart_xi(&w->chart, s->x[0]);
  }
  int st = cont_po_hopf_vector(w->regular ? w->Ec : w->E, x, p, hint, qr, qi, &om);
  if (st == 0) st = cont_po_branch_set_hopf(w->br, x, p, om, qr, qi);
  return st;
}

/* Integrated start: collocation from one integrated period (closed with
 * theta(T) = theta(0) - pi for a tumbling cycle) in the s chart, carried
 * over to the regular chart, then continued towards the other end. */
static int start_integrated(vf_cycles *w, const vf__cyc_start *s) {
  double p[VF_PROBLEM_NP];
  vf__cyc_engine_p(w, s->param, p);
  double shear = vf_problem_param_value(w->pr, p, VF_PAR_SHEAR);
  double shift[2] = {0.0, -M_PI}, *sh = w->kind == VF_CYC_TUMBLING ? shift : NULL;
  int st = cont_po_set_shift(w->po, sh);
  if (st == 0) st = cont_po_init_flow(w->po, w->ode, s->x, s->period * shear, p);
  if (st == 0) st = cont_po_solve(w->po, NULL);
  if (st == 0 && w->regular) st = cont_po_set_shift(w->poc, sh);
  if (st == 0 && w->regular)
    st = vf__cyc_chart_transfer(&w->chart, w->po, w->poc, w->tr_tau, w->tr_x);
  double dir = vf_problem_param_coord(w->pr, s->toward, w->vary) - p[w->vary];
  if (st == 0) st = cont_po_branch_set_orbit(w->br, dir);
  return st;
}

int vf__cyc_start_branch(vf_cycles *w, const vf__cyc_start *s) {
  if (s->integrated) return start_integrated(w, s);
  int st = cont_po_set_shift(w->regular ? w->poc : w->po, NULL);
  return st ? st : start_hopf(w, s);
}
