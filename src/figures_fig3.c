/* figures_fig3.c -- the tables of the paper's Fig. 3: oscillation
 * amplitudes of every distinct attractor against shear, and the inset's
 * bending energy of the fixed-V* family (figures.h; docs/model.md
 * sections 3 and 6). */
#include "vesflow/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/cycles.h"
#include "vesflow/status.h"

#include "figures_internal.h"
#include "parallel_internal.h"

/* ========================================================= Fig. 3 */

void vf_fig3_params_default(vf_fig3_params *p) {
  p->vstar = 0.9;
  p->eta_in = 6.0;
  p->eta_mb = 0.0;
  p->shear_lo = 0.1;
  p->shear_hi = 100.0;
  p->n_shear = 40;
  p->n_ic = VF_COEXIST_NIC;
  p->n_threads = 0;
}

int vf_fig3_params_check(const vf_fig3_params *p, char *msg, size_t len) {
  if (!p) return vf__fig_fail(msg, len, VF_EINVAL, "fig3: params is NULL");
  int st = vf__fig_check_model_point(p->vstar, p->eta_in, p->eta_mb, msg, len);
  if (st == VF_SUCCESS)
    st = vf__fig_check_shear_grid(p->shear_lo, p->shear_hi, p->n_shear, msg, len);
  if (st == VF_SUCCESS) st = vf__fig_check_threads(p->n_threads, msg, len);
  if (st == VF_SUCCESS && (p->n_ic < 1 || p->n_ic > VF_COEXIST_NIC))
    st = vf__fig_fail(msg, len, VF_EINVAL, "fig3: n_ic must be in [1, %d]",
              VF_COEXIST_NIC);
  return st;
}

static const char *const fig3_names[] = {
    "shear",     "state",     "ic",        "n_distinct",
    "alpha_min", "alpha_max", "alpha_amp", "theta_min",
    "theta_max", "theta_amp", "frequency", "resets_per_period",
    "alpha_amp_cycle", "theta_amp_cycle", "frequency_cycle", "cycle"};
enum { FIG3_NCOL = sizeof fig3_names / sizeof fig3_names[0] };

static int fig3_point(const vf_shape_table *table, const vf_fig3_params *p,
                      double shear, vf_coexist_result *res) {
  vf_params mp;
  vf__fig_point_params(p->vstar, p->eta_in, p->eta_mb, shear, &mp);
  int st;
  vf_model *m = vf_model_alloc(table, &mp, &st);
  vf_classify_workspace *w = m ? vf_classify_alloc(m, NULL, &st) : NULL;
  if (w) {
    vf_coexist_params cp;
    vf_coexist_params_default(&cp);
    cp.n_ic = p->n_ic;
    st = vf_coexist(w, &cp, res);
  }
  vf_classify_free(w);
  vf_model_free(m);
  return st;
}

/* Same attractor as an earlier decided run of the set (as classify.h's
 * coexistence test: kind, branch and period or fixed point agree). */
static int fig3_seen_before(const vf_coexist_result *r, int i) {
  const vf_attractor *a = &r->attr[i];
  for (int k = 0; k < i; k++) {
    const vf_attractor *b = &r->attr[k];
    if (r->status[k] != VF_SUCCESS || a->kind != b->kind ||
        a->branch != b->branch)
      continue;
    vf_coexist_params cp;
    vf_coexist_params_default(&cp);
    if (a->kind == VF_ATTR_TANK_TREADING
            ? fabs(a->alpha_min - b->alpha_min) <= cp.same_atol
            : fabs(a->period - b->period) <= cp.same_rtol * a->period)
      return 1;
  }
  return 0;
}

/* The cycle branches of both kinds over [shear_lo, shear_hi] (cycles.h)
 * with a row located on every grid shear; cyc[kind] NULL where none was
 * computed (no Hopf point, no tumbling at shear_lo, or a failure). */
static void fig3_cycles(const vf_shape_table *table, const vf_fig3_params *p,
                        const double *grid, vf_cycles *cyc[2]) {
  vf_params mp;
  vf__fig_point_params(p->vstar, p->eta_in, p->eta_mb, p->shear_lo, &mp);
  vf_cycles_params cp;
  vf_cycles_params_default(&cp);
  cp.at_values = grid, cp.n_at_values = p->n_shear;
  for (int kind = 0; kind < 2; kind++) {
    int st;
    cyc[kind] = p->n_shear < 2 || !(p->shear_hi > p->shear_lo) ? NULL
                : vf_cycles_alloc(table, &mp, VF_PAR_SHEAR, p->shear_lo, p->shear_hi,
                                  kind, &cp, &st, NULL, 0);
    if (cyc[kind] && vf_cycles_run(cyc[kind]) != VF_SUCCESS) {
      vf_cycles_free(cyc[kind]);
      cyc[kind] = NULL;
    }
  }
}

/* The cycle on a branch of the attractor's kind at grid shear k whose
 * period is nearest the attractor's; NULL if none. */
static const vf_cycles_row *fig3_match(vf_cycles *const cyc[2], const vf_attractor *a,
                                       size_t k) {
  int kind = a->kind == VF_ATTR_TUMBLING ? VF_CYC_TUMBLING
             : a->kind == VF_ATTR_SWINGING_SMOOTH ? VF_CYC_SWINGING : -1;
  if (kind < 0 || !cyc[kind]) return NULL;
  const vf_cycles_row *best = NULL;
  for (size_t b = 0; b < vf_cycles_nbranches(cyc[kind]); b++) {
    const vf_cycles_row *r = vf_cycles_row_at(cyc[kind], b, k);
    if (r && (!best || fabs(r->period - a->period) < fabs(best->period - a->period)))
      best = r;
  }
  return best;
}

static int fig3_append(vf_fig_table *t, double shear,
                       const vf_coexist_result *r, int i, const vf_cycles_row *c) {
  const vf_attractor *a = &r->attr[i];
  double row[FIG3_NCOL] = {shear,
                           (double)a->kind,
                           (double)i,
                           (double)r->n_distinct,
                           a->alpha_min,
                           a->alpha_max,
                           0.5 * (a->alpha_max - a->alpha_min),
                           a->theta_min,
                           a->theta_max,
                           0.5 * (a->theta_max - a->theta_min),
                           a->frequency,
                           (double)a->resets_per_period,
                           c ? 0.5 * (c->alpha_max - c->alpha_min) : 0.0,
                           c ? 0.5 * (c->theta_max - c->theta_min) : 0.0,
                           c ? 1.0 / c->period : 0.0,
                           c ? 1.0 : 0.0};
  return vf_fig_table_append(t, row);
}

int vf_fig3_compute(const vf_shape_table *table, const vf_fig3_params *p,
                    vf_fig_table **out, size_t *n_undecided, char *msg,
                    size_t len) {
  if (msg && len) msg[0] = '\0';
  if (!out) return vf__fig_fail(msg, len, VF_EINVAL, "fig3: out is NULL");
  *out = NULL;
  if (n_undecided) *n_undecided = 0;
  int st = vf_fig3_params_check(p, msg, len);
  if (st != VF_SUCCESS) return st;
  if (!table || vf_shape_table_vstar(table) != p->vstar)
    return vf__fig_fail(msg, len, VF_EINVAL, "fig3: table missing or not for V* %g",
                p->vstar);
  vf_coexist_result *res = calloc(p->n_shear, sizeof *res);
  int *status = calloc(p->n_shear, sizeof *status);
  if (!res || !status) { free(res); free(status); return VF_ENOMEM; }
  long j;
#pragma omp parallel for schedule(dynamic, 1) num_threads(vf__thread_count(p->n_threads))
  for (j = 0; j < (long)p->n_shear; j++)
    status[j] = fig3_point(table, p, vf_fig_log_grid(p->shear_lo, p->shear_hi,
                                                     (size_t)j, p->n_shear),
                           &res[j]);
  double *grid = malloc(p->n_shear * sizeof *grid);
  vf_cycles *cyc[2] = {NULL, NULL};
  for (size_t k = 0; grid && k < p->n_shear; k++)
    grid[k] = vf_fig_log_grid(p->shear_lo, p->shear_hi, k, p->n_shear);
  if (grid) fig3_cycles(table, p, grid, cyc);
  vf_fig_table *t = vf_fig_table_alloc(FIG3_NCOL, fig3_names);
  st = t && grid ? VF_SUCCESS : VF_ENOMEM;
  for (size_t k = 0; k < p->n_shear && st == VF_SUCCESS; k++) {
    double shear = vf_fig_log_grid(p->shear_lo, p->shear_hi, k, p->n_shear);
    if (status[k] != VF_SUCCESS && status[k] != VF_EUNDECIDED) {
      st = vf__fig_fail(msg, len, status[k], "fig3: shear %g: %s", shear,
                vf_strerror(status[k]));
      break;
    }
    if (n_undecided) *n_undecided += (size_t)res[k].n_undecided;
    for (int i = 0; i < res[k].n_used && st == VF_SUCCESS; i++)
      if (res[k].status[i] == VF_SUCCESS && !fig3_seen_before(&res[k], i))
        st = fig3_append(t, shear, &res[k], i, fig3_match(cyc, &res[k].attr[i], k));
  }
  vf_cycles_free(cyc[0]);
  vf_cycles_free(cyc[1]);
  free(grid);
  free(res);
  free(status);
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}

static const char *const inset_names[] = {"vstar", "alpha_D", "F_8pi",
                                          "alpha_rel"};

/* Rows of one V*: F/(8 pi) on alpha_D = alpha_max k/(npts-1). */
static int inset_rows(vf_fig_table *t, double vstar, size_t npts) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(vstar, NULL, &st);
  if (!tab) return st;
  double amax = vf_shape_table_alpha_max(tab);
  for (size_t k = 0; k < npts && st == VF_SUCCESS; k++) {
    double rel = (double)k / (double)(npts - 1);
    vf_shape_point sp;
    /* s = sqrt(alpha_max (1 - rel)) exactly: both ends are tabulated */
    st = vf_shape_table_eval(tab, sqrt(amax * (1.0 - rel)), &sp);
    if (st == VF_SUCCESS) {
      double row[4] = {vstar, sp.alpha, sp.F / (8 * M_PI), rel};
      st = vf_fig_table_append(t, row);
    }
  }
  vf_shape_table_free(tab);
  return st;
}

int vf_fig3_inset(const double *vstar, size_t nv, size_t npts,
                  vf_fig_table **out, char *msg, size_t len) {
  if (msg && len) msg[0] = '\0';
  if (!out) return vf__fig_fail(msg, len, VF_EINVAL, "inset: out is NULL");
  *out = NULL;
  if (!vstar || nv == 0 || npts < 2 || npts > 1000000)
    return vf__fig_fail(msg, len, VF_EINVAL,
                "inset: need >= 1 reduced volume and 2 .. 1e6 points");
  vf_fig_table *t = vf_fig_table_alloc(4, inset_names);
  if (!t) return VF_ENOMEM;
  int st = VF_SUCCESS;
  for (size_t i = 0; i < nv && st == VF_SUCCESS; i++) {
    st = inset_rows(t, vstar[i], npts);
    if (st != VF_SUCCESS)
      vf__fig_fail(msg, len, st, "inset: V* %g: %s", vstar[i], vf_strerror(st));
  }
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}
