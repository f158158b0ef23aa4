/* figures_fig2.c -- the table of the paper's Fig. 2: the tumbling
 * frequency over the Keller-Skalak frequency, from the exact flow, the
 * paper's RK4 with the reset rule and noise ensembles (figures.h;
 * docs/model.md sections 5-6). */
#include "vesflow/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/cycles.h"
#include "vesflow/dynamics.h"
#include "vesflow/noise.h" /* vf_noise_ensemble, vf_ks_frequency */
#include "vesflow/status.h"

#include "figures_internal.h"
#include "parallel_internal.h"

/* ========================================================= Fig. 2 */

void vf_fig2_params_default(vf_fig2_params *p) {
  p->vstar = 0.78;
  p->eta_in = 1.0;
  p->eta_mb = 2.9;
  p->shear_lo = 0.2;
  p->shear_hi = 10.0;
  p->n_shear = 16;
  p->rk4_h = 1e-3;
  p->rk4_strain_transient = 40.0;
  p->rk4_strain_measure = 200.0;
  p->noise_runs = 32;
  p->base_seed = 20070323UL;
  p->noise_dt = 1e-3;
  p->noise_strain_transient = 10.0;
  p->noise_strain_measure = 100.0;
  p->kT_ratio = 36.8;
  p->with_noise = 1;
  p->reset_rule = VF_RESET_NEAREST;
  p->n_threads = 0;
  p->noise_split = NULL;
}

int vf_fig2_params_check(const vf_fig2_params *p, char *msg, size_t len) {
  if (!p) return vf__fig_fail(msg, len, VF_EINVAL, "fig2: params is NULL");
  int st = vf__fig_check_model_point(p->vstar, p->eta_in, p->eta_mb, msg, len);
  if (st == VF_SUCCESS)
    st = vf__fig_check_shear_grid(p->shear_lo, p->shear_hi, p->n_shear, msg, len);
  if (st == VF_SUCCESS) st = vf__fig_check_threads(p->n_threads, msg, len);
  if (st != VF_SUCCESS) return st;
  if (!(p->rk4_h > 0 && p->rk4_h <= 0.1))
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: rk4_h must be in (0, 0.1]");
  if (!(p->rk4_strain_transient >= 0 && p->rk4_strain_measure > 0 &&
        p->noise_strain_transient >= 0 && p->noise_strain_measure > 0 &&
        p->rk4_strain_transient + p->rk4_strain_measure <= 1e6 &&
        p->noise_strain_transient + p->noise_strain_measure <= 1e6))
    return vf__fig_fail(msg, len, VF_EINVAL,
                "fig2: strain windows must be >= 0 (transient), > 0 "
                "(measure) and sum to <= 1e6");
  if (p->noise_runs < 2 || p->noise_runs > 1000000)
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: noise_runs must be in [2, 1e6]");
  if (!(p->noise_dt > 0 && p->noise_dt <= 0.1))
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: noise_dt must be in (0, 0.1]");
  if (!(p->kT_ratio > 0 && isfinite(p->kT_ratio)))
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: kT_ratio must be > 0");
  if (p->with_noise != 0 && p->with_noise != 1)
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: with_noise must be 0 or 1");
  if (p->reset_rule != VF_RESET_NEAREST && p->reset_rule != VF_RESET_PAPER)
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: unknown reset_rule");
  /* the longest run, in steps: strain / (shear_lo h) */
  double steps = (p->rk4_strain_transient + p->rk4_strain_measure) /
                 (p->shear_lo * p->rk4_h);
  if (steps > 1e10)
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: more than 1e10 RK4 steps per run");
  return VF_SUCCESS;
}

static const char *const fig2_names[] = {
    "shear",   "B_rest",     "f_KS",      "state_exact",   "f_exact",
    "ratio_exact", "f_rk4",  "ratio_rk4", "resets_rk4",    "kT",
    "n_runs",  "seed_first", "f_noise",   "f_noise_se",    "ratio_noise",
    "ratio_noise_se", "resets_noise", "f_cycle", "ratio_cycle", "cycle"};
enum { FIG2_NCOL = sizeof fig2_names / sizeof fig2_names[0] };

/* One Fig. 2 row under construction. */
typedef struct {
  double shear, B_rest, f_ks;
  int state_exact;
  double f_exact, f_rk4, resets_rk4;
  double kT, f_noise, f_noise_se, resets_noise;
  unsigned long seed_first;
  double f_cycle; /* 1 / period of the tumbling cycle branch at this shear */
  int cycle;      /* 1 if that branch reaches this shear */
  int status;
  char msg[160];
} fig2_point;

/* Net rotation of the unwrapped theta, counted as first passages below the
 * successive levels pi/2 + L pi (reset jumps upward included: a level is
 * counted again only once theta has come back below the lowest one seen),
 * as noise.h counts its members. */
typedef struct {
  double record;       /* index L of the lowest level passed */
  long n_pass;
  double t_first, t_last;
  double t_prev, theta_prev;
} rotation_count;

static double level_index(double theta) {
  return floor((theta - M_PI / 2) / M_PI);
}

/* Passages between the previous sample and (t, theta); each passage time
 * by linear interpolation inside the step. */
static void rotation_update(rotation_count *rc, double t, double theta) {
  while (level_index(theta) < rc->record) {
    double c = M_PI / 2 + rc->record * M_PI;
    double dth = rc->theta_prev - theta;
    double frac = dth > 0 ? (rc->theta_prev - c) / dth : 1.0;
    frac = frac < 0 ? 0 : (frac > 1 ? 1 : frac);
    double tc = rc->t_prev + frac * (t - rc->t_prev);
    if (rc->n_pass == 0) rc->t_first = tc;
    rc->t_last = tc;
    rc->n_pass++;
    rc->record -= 1.0;
  }
  rc->t_prev = t;
  rc->theta_prev = theta;
}

static int dyn_advance(vf_dyn *d, double t_stop, rotation_count *rc) {
  vf_dyn_sample smp;
  vf_dyn_get(d, &smp);
  while (smp.t < t_stop) {
    int st = vf_dyn_step(d, t_stop);
    if (st != VF_SUCCESS) return st;
    vf_dyn_get(d, &smp);
    if (rc) rotation_update(rc, smp.t, smp.theta);
  }
  return VF_SUCCESS;
}

/* Rotations per unit time from the passages of one window of length
 * t_meas.  For a periodic rotation (N - 1)/(t_last - t_first) is exact
 * whatever the window's phase.  Passages bunched into a small part of the
 * window (reset jumps of an orbit that otherwise swings: two passages one
 * step apart would give 1/h) say nothing about a period, so unless the
 * passages span at least half the window the mean rate N / t_meas is
 * used. */
static double rotation_frequency(const rotation_count *rc, double t_meas) {
  if (rc->n_pass >= 2 && rc->t_last - rc->t_first >= 0.5 * t_meas)
    return (double)(rc->n_pass - 1) / (rc->t_last - rc->t_first);
  return (double)rc->n_pass / t_meas;
}

/* The paper's noise-free method: RK4 with step h and the reset rule
 * (dynamics.h).  Frequency by rotation_frequency; resets per unit time in
 * the window. */
static int fig2_rk4(const vf_model *m, const vf_fig2_params *p, double shear,
                    double *f, double *resets) {
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  dp.method = VF_ODE_RK4;
  dp.ode.h = p->rk4_h;
  dp.reset_rule = p->reset_rule;
  double t_tr = p->rk4_strain_transient / shear;
  double t_meas = p->rk4_strain_measure / shear;
  dp.t_end = t_tr + t_meas;
  int st;
  vf_dyn *d = vf_dyn_alloc(m, &dp, &st);
  if (!d) return st;
  st = vf_dyn_set(d, vf_shape_table_alpha_prolate(vf_model_table(m)),
                  M_PI / 4);
  if (st == VF_SUCCESS) st = dyn_advance(d, t_tr, NULL);
  vf_dyn_sample smp;
  vf_dyn_get(d, &smp);
  rotation_count rc = {level_index(smp.theta), 0, 0, 0, smp.t, smp.theta};
  unsigned long resets0 = smp.resets;
  if (st == VF_SUCCESS) st = dyn_advance(d, t_tr + t_meas, &rc);
  vf_dyn_get(d, &smp);
  vf_dyn_free(d);
  if (st != VF_SUCCESS) return st;
  *f = rotation_frequency(&rc, t_meas);
  *resets = (double)(smp.resets - resets0) / t_meas;
  return VF_SUCCESS;
}

/* Everything of one shear point except the ensemble. */
static int fig2_point_det(const vf_shape_table *table,
                          const vf_fig2_params *p, fig2_point *pt) {
  vf_params mp;
  vf__fig_point_params(p->vstar, p->eta_in, p->eta_mb, pt->shear, &mp);
  int st;
  vf_model *m = vf_model_alloc(table, &mp, &st);
  if (!m) return st;
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  if (w) {
    /* docs/model.md section 5: f_KS with B of the rest (prolate) shape */
    pt->B_rest = vf_model_B(m, vf_shape_table_alpha_prolate(table));
    st = vf_ks_frequency(m, &pt->f_ks);
    if (st != VF_SUCCESS)
      snprintf(pt->msg, sizeof pt->msg,
               "B of the rest shape is %.6g >= 1 (tank-treading at fixed "
               "shape): f_KS undefined", pt->B_rest);
  }
  if (w && st == VF_SUCCESS) {
    double a0, th0;
    vf_attractor a;
    vf_coexist_initial(m, 0, &a0, &th0);
    st = vf_classify(w, a0, th0, &a);
    pt->state_exact = a.kind;
    pt->f_exact = a.tumble_frequency;
    if (st != VF_SUCCESS)
      snprintf(pt->msg, sizeof pt->msg, "classification at shear %g: %s",
               pt->shear, vf_strerror(st));
  }
  if (w && st == VF_SUCCESS) {
    st = fig2_rk4(m, p, pt->shear, &pt->f_rk4, &pt->resets_rk4);
    if (st != VF_SUCCESS)
      snprintf(pt->msg, sizeof pt->msg, "RK4 run at shear %g: %s", pt->shear,
               vf_strerror(st));
  }
  vf_classify_free(w);
  vf_model_free(m);
  return st;
}

/* The ensemble of one shear point: noise.h's vf_noise_ensemble (member
 * frequency N / window, windows staggered over one half-turn period), with
 * the windows converted from strain to time and the period of the exact
 * flow if it tumbles, else Keller-Skalak's (figures.h). */
static int fig2_point_noise(const vf_shape_table *table,
                            const vf_fig2_params *p, size_t j,
                            fig2_point *pt) {
  vf_params mp;
  vf__fig_point_params(p->vstar, p->eta_in, p->eta_mb, pt->shear, &mp);
  mp.kT = pt->shear / p->kT_ratio; /* docs/model.md section 5: shear/36.8 */
  pt->kT = mp.kT;
  pt->seed_first = p->base_seed + (unsigned long)(j * p->noise_runs);
  vf_noise_params np;
  vf_noise_params_default(&np);
  np.n_runs = p->noise_runs;
  np.base_seed = pt->seed_first;
  np.dt = p->noise_dt;
  np.t_transient = p->noise_strain_transient / pt->shear;
  np.t_measure = p->noise_strain_measure / pt->shear;
  np.stagger_period = 1.0 / (pt->f_exact > 0 ? pt->f_exact : pt->f_ks);
  np.alpha0 = 0.0; /* the prolate rest shape */
  np.theta0 = M_PI / 4;
  np.reset_rule = p->reset_rule;
  np.n_threads = p->n_threads;
  np.split = p->noise_split;
  vf_noise_result r;
  int st = vf_noise_ensemble(table, &mp, &np, NULL, &r);
  if (st == VF_SUCCESS) {
    pt->f_noise = r.mean;
    pt->f_noise_se = r.stderr_mean;
    pt->resets_noise = r.mean_resets;
  } else {
    snprintf(pt->msg, sizeof pt->msg, "noise ensemble at shear %g: %s",
             pt->shear, vf_strerror(st));
  }
  return st;
}

/* The noise-free line from the tumbling cycle branch (cycles.h), started
 * at shear_lo and continued to shear_hi with a row located on every grid
 * shear; a grid shear the branch does not reach (past its end at
 * alpha_D -> 0, or no tumbling at shear_lo) keeps cycle = 0, f_cycle = 0.
 * f_exact (integration) stays in the table as the check. */
static void fig2_cycles(const vf_shape_table *table, const vf_fig2_params *p,
                        fig2_point *pts) {
  if (p->n_shear < 2 || !(p->shear_hi > p->shear_lo)) return;
  double *grid = malloc(p->n_shear * sizeof *grid);
  if (!grid) return;
  for (size_t j = 0; j < p->n_shear; j++) grid[j] = pts[j].shear;
  vf_params mp;
  vf__fig_point_params(p->vstar, p->eta_in, p->eta_mb, p->shear_lo, &mp);
  vf_cycles_params cp;
  vf_cycles_params_default(&cp);
  cp.at_values = grid, cp.n_at_values = p->n_shear;
  /* in the eta_mb plane min alpha_D ~ |shear - shear*|^(1/nu) with nu ~ 0.1:
   * only an end near alpha_D = 0 reaches the grid shears close to the
   * connection (the regular chart resolves it, cycles.h) */
  cp.alpha_end = VF_CYC_ALPHA_END_MIN;
  int st;
  vf_cycles *w = vf_cycles_alloc(table, &mp, VF_PAR_SHEAR, p->shear_lo, p->shear_hi,
                                 VF_CYC_TUMBLING, &cp, &st, NULL, 0);
  if (w && vf_cycles_run(w) == VF_SUCCESS && vf_cycles_nbranches(w) > 0)
    for (size_t j = 0; j < p->n_shear; j++) {
      const vf_cycles_row *r = vf_cycles_row_at(w, 0, j);
      if (r) pts[j].f_cycle = 1.0 / r->period, pts[j].cycle = 1;
    }
  vf_cycles_free(w);
  free(grid);
}

static int fig2_append(vf_fig_table *t, const vf_fig2_params *p,
                       const fig2_point *pt) {
  double row[FIG2_NCOL] = {
      pt->shear,         pt->B_rest,
      pt->f_ks,          (double)pt->state_exact,
      pt->f_exact,       pt->f_exact / pt->f_ks,
      pt->f_rk4,         pt->f_rk4 / pt->f_ks,
      pt->resets_rk4,    pt->kT,
      p->with_noise ? (double)p->noise_runs : 0.0,
      (double)pt->seed_first,
      pt->f_noise,       pt->f_noise_se,
      pt->f_noise / pt->f_ks, pt->f_noise_se / pt->f_ks,
      pt->resets_noise,  pt->f_cycle,
      pt->f_cycle / pt->f_ks, (double)pt->cycle};
  return vf_fig_table_append(t, row);
}

int vf_fig2_compute(const vf_shape_table *table, const vf_fig2_params *p,
                    vf_fig_table **out, char *msg, size_t len) {
  if (msg && len) msg[0] = '\0';
  if (!out) return vf__fig_fail(msg, len, VF_EINVAL, "fig2: out is NULL");
  *out = NULL;
  int st = vf_fig2_params_check(p, msg, len);
  if (st != VF_SUCCESS) return st;
  if (!table || vf_shape_table_vstar(table) != p->vstar)
    return vf__fig_fail(msg, len, VF_EINVAL, "fig2: table missing or not for V* %g",
                p->vstar);
  fig2_point *pts = calloc(p->n_shear, sizeof *pts);
  if (!pts) return VF_ENOMEM;
  for (size_t j = 0; j < p->n_shear; j++)
    pts[j].shear = vf_fig_log_grid(p->shear_lo, p->shear_hi, j, p->n_shear);
  long j;
#pragma omp parallel for schedule(dynamic, 1) num_threads(vf__thread_count(p->n_threads))
  for (j = 0; j < (long)p->n_shear; j++)
    pts[j].status = fig2_point_det(table, p, &pts[j]);
  fig2_cycles(table, p, pts);
  /* the ensembles are parallel over their members (noise.h) */
  for (size_t k = 0; k < p->n_shear && p->with_noise; k++)
    if (pts[k].status == VF_SUCCESS)
      pts[k].status = fig2_point_noise(table, p, k, &pts[k]);
  st = VF_SUCCESS;
  vf_fig_table *t = vf_fig_table_alloc(FIG2_NCOL, fig2_names);
  if (!t) st = VF_ENOMEM;
  for (size_t k = 0; k < p->n_shear && st == VF_SUCCESS; k++) {
    st = pts[k].status;
    if (st != VF_SUCCESS) vf__fig_fail(msg, len, st, "fig2: %s", pts[k].msg);
    else st = fig2_append(t, p, &pts[k]);
  }
  free(pts);
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}
