/* figures_points.c -- single parameter points: the attractors at given
 * points (the observations the paper quotes) and the fixed-shape threshold
 * eta_in* of the rest shape, the energy landscape of a model level
 * (figures.h; docs/model.md sections 4 and 6, docs/model_levels.md). */
#include "vesflow/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/status.h"

#include "figures_internal.h"
#include "model_qs_internal.h"

/* ======================================== single points */

static const char *const states_names[] = {
    "vstar",     "eta_in",    "eta_mb",    "shear",     "state",
    "n_distinct", "alpha_min", "alpha_max", "theta_min", "theta_max",
    "frequency", "tumble_frequency", "B_rest"};
enum { STATES_NCOL = sizeof states_names / sizeof states_names[0] };

static int state_row(const vf_params *pt, vf_fig_table *t, char *msg,
                     size_t len) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(pt->vstar, NULL, &st);
  vf_params mp = *pt;
  mp.kT = 0;
  vf_model *m = tab ? vf_model_alloc(tab, &mp, &st) : NULL;
  vf_classify_workspace *w = m ? vf_classify_alloc(m, NULL, &st) : NULL;
  vf_coexist_result r;
  if (w) st = vf_coexist(w, NULL, &r);
  if (st != VF_SUCCESS)
    vf__fig_fail(msg, len, st, "states: V* %g eta_in %g eta_mb %g shear %g: %s",
         pt->vstar, pt->eta_in, pt->eta_mb, pt->shear, vf_strerror(st));
  if (st == VF_SUCCESS) {
    const vf_attractor *a = &r.attr[r.primary];
    double row[STATES_NCOL] = {
        pt->vstar, pt->eta_in, pt->eta_mb, pt->shear, (double)a->kind,
        (double)r.n_distinct, a->alpha_min, a->alpha_max, a->theta_min,
        a->theta_max, a->frequency, a->tumble_frequency,
        vf_model_B(m, vf_model_alpha_rest(m))};
    st = vf_fig_table_append(t, row);
  }
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(tab);
  return st;
}

int vf_fig_states(const vf_params *points, size_t n, vf_fig_table **out,
                  char *msg, size_t len) {
  if (msg && len) msg[0] = '\0';
  if (!out) return vf__fig_fail(msg, len, VF_EINVAL, "states: out is NULL");
  *out = NULL;
  if (!points || n == 0) return vf__fig_fail(msg, len, VF_EINVAL, "states: no points");
  for (size_t k = 0; k < n; k++) {
    int st = vf_params_check(&points[k], msg, len);
    if (st == VF_SUCCESS && !(points[k].shear > 0))
      st = vf__fig_fail(msg, len, VF_EINVAL, "states: shear must be > 0");
    if (st == VF_SUCCESS && points[k].level == VF_MODEL_QS_HARMONIC)
      st = vf__fig_fail(msg, len, VF_EINVAL, "states: qs-harmonic has no rest "
                        "shape (B_rest) and no limit cycles to classify");
    if (st != VF_SUCCESS) return st;
  }
  vf_fig_table *t = vf_fig_table_alloc(STATES_NCOL, states_names);
  if (!t) return VF_ENOMEM;
  int st = VF_SUCCESS;
  for (size_t k = 0; k < n && st == VF_SUCCESS; k++)
    st = state_row(&points[k], t, msg, len);
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}

/* ======================================== fixed-shape threshold */

int vf_fig_threshold_eta_in(const vf_shape_table *table, double eta_mb,
                            vf_f3_reading f3, double *eta_in_c) {
  if (!table || !eta_in_c || !(eta_mb >= 0)) return VF_EINVAL;
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(table);
  p.eta_mb = eta_mb;
  p.f3 = f3;
  int st;
  vf_model *m = vf_model_alloc(table, &p, &st);
  if (!m) return st;
  double alpha = vf_shape_table_alpha_prolate(table);
  double lo = 1.0, hi = 100.0;
  /* B decreases with eta_in (docs/model.md section 4): B(lo) > 1 > B(hi) */
  vf_model_set_param(m, VF_PAR_ETA_IN, lo);
  double b_lo = vf_model_B(m, alpha) - 1.0;
  vf_model_set_param(m, VF_PAR_ETA_IN, hi);
  double b_hi = vf_model_B(m, alpha) - 1.0;
  st = (b_lo > 0 && b_hi < 0) ? VF_SUCCESS : VF_EDOM;
  for (int it = 0; it < 200 && st == VF_SUCCESS && hi - lo > 1e-12; it++) {
    double mid = 0.5 * (lo + hi);
    vf_model_set_param(m, VF_PAR_ETA_IN, mid);
    if (vf_model_B(m, alpha) > 1.0) lo = mid;
    else hi = mid;
  }
  *eta_in_c = 0.5 * (lo + hi);
  vf_model_free(m);
  return st;
}

/* ======================================== energy landscape of a level */

static const char *const energy_names[] = {"vstar", "alpha_D", "F_8pi", "alpha_rel"};

/* qs-cubic rows of one V*: F/(8 pi) on the constraint circle at
 * alpha = am rel, i.e. s = sqrt(am (1 - rel)) (docs/model_levels.md). */
static int qs_cubic_rows(vf_fig_table *t, double vstar, size_t npts) {
  double am = vf__qs_alpha_max(vstar), delta_s = vf__qs_delta_s(vstar);
  int st = VF_SUCCESS;
  for (size_t k = 0; k < npts && st == VF_SUCCESS; k++) {
    double rel = (double)k / (double)(npts - 1), F;
    vf__qs_cubic_energy(am, delta_s, sqrt(am * (1.0 - rel)), &F, NULL, NULL);
    double row[4] = {vstar, am * rel, F / (8 * M_PI), rel};
    st = vf_fig_table_append(t, row);
  }
  return st;
}

int vf_fig_level_energy(vf_model_level level, const double *vstar, size_t nv,
                        size_t npts, vf_fig_table **out, char *msg, size_t len) {
  if (level == VF_MODEL_ELLIPSOID) return vf_fig3_inset(vstar, nv, npts, out, msg, len);
  if (msg && len) msg[0] = '\0';
  if (!out) return vf__fig_fail(msg, len, VF_EINVAL, "energy: out is NULL");
  *out = NULL;
  if (level != VF_MODEL_QS_CUBIC)
    return vf__fig_fail(msg, len, VF_EINVAL, "energy: %s",
                        vf_fig_level_energy_why(level));
  if (!vstar || nv == 0 || npts < 2 || npts > 1000000)
    return vf__fig_fail(msg, len, VF_EINVAL,
                        "energy: need >= 1 reduced volume and 2 .. 1e6 points");
  for (size_t i = 0; i < nv; i++)
    if (!(vstar[i] >= VF_VSTAR_MIN && vstar[i] <= VF_VSTAR_MAX))
      return vf__fig_fail(msg, len, VF_EINVAL, "energy: V* must lie in [%g, %g]",
                          VF_VSTAR_MIN, VF_VSTAR_MAX);
  vf_fig_table *t = vf_fig_table_alloc(4, energy_names);
  if (!t) return VF_ENOMEM;
  int st = VF_SUCCESS;
  for (size_t i = 0; i < nv && st == VF_SUCCESS; i++) st = qs_cubic_rows(t, vstar[i], npts);
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}

const char *vf_fig_level_energy_why(vf_model_level level) {
  switch (level) {
  case VF_MODEL_ELLIPSOID:
  case VF_MODEL_QS_CUBIC:
    return NULL;
  case VF_MODEL_QS_HARMONIC:
    return "the harmonic F is constant on the constraint circle (8 pi + 6 Delta_S): "
           "no landscape";
  case VF_MODEL_FIXED_SHAPE:
    return "the frozen shape has no energy in its dynamics (s relaxes to alpha_fixed)";
  default:
    return "unknown model level";
  }
}
