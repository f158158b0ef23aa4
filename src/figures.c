/* figures.c -- drivers for the tables of the paper's figures (figures.h;
 * issue 5 items 6-7; model.md section 6). */
#include "vesflow/figures.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "vesflow/dynamics.h"
#include "vesflow/noise.h" /* vf_noise_ensemble, vf_ks_frequency */
#include "vesflow/status.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ================================================================ tables */

struct vf_fig_table {
  size_t ncol, nrow, cap; /* cap in rows */
  const char *const *names;
  double *data;           /* row-major, nrow * ncol used */
};

vf_fig_table *vf_fig_table_alloc(size_t ncol, const char *const *names) {
  if (ncol == 0 || !names) return NULL;
  vf_fig_table *t = calloc(1, sizeof *t);
  if (!t) return NULL;
  t->ncol = ncol;
  t->names = names;
  return t;
}

void vf_fig_table_free(vf_fig_table *t) {
  if (!t) return;
  free(t->data);
  free(t);
}

int vf_fig_table_append(vf_fig_table *t, const double *row) {
  if (!t || !row) return VF_EINVAL;
  for (size_t j = 0; j < t->ncol; j++)
    if (!isfinite(row[j])) return VF_EDOM;
  if (t->nrow == t->cap) {
    size_t cap = t->cap ? 2 * t->cap : 64;
    double *d = realloc(t->data, cap * t->ncol * sizeof *d);
    if (!d) return VF_ENOMEM;
    t->data = d;
    t->cap = cap;
  }
  memcpy(t->data + t->nrow * t->ncol, row, t->ncol * sizeof *row);
  t->nrow++;
  return VF_SUCCESS;
}

size_t vf_fig_table_ncol(const vf_fig_table *t) { return t ? t->ncol : 0; }
size_t vf_fig_table_nrow(const vf_fig_table *t) { return t ? t->nrow : 0; }

const char *vf_fig_table_name(const vf_fig_table *t, size_t col) {
  return t && col < t->ncol ? t->names[col] : NULL;
}

long vf_fig_table_col(const vf_fig_table *t, const char *name) {
  if (!t || !name) return -1;
  for (size_t j = 0; j < t->ncol; j++)
    if (strcmp(t->names[j], name) == 0) return (long)j;
  return -1;
}

const double *vf_fig_table_row(const vf_fig_table *t, size_t i) {
  return t && i < t->nrow ? t->data + i * t->ncol : NULL;
}

double vf_fig_table_get(const vf_fig_table *t, size_t i, size_t col) {
  if (!t || i >= t->nrow || col >= t->ncol) return NAN;
  return t->data[i * t->ncol + col];
}

double vf_fig_log_grid(double lo, double hi, size_t j, size_t n) {
  if (n <= 1) return lo;
  if (j == n - 1) return hi; /* exact end point */
  return lo * pow(hi / lo, (double)j / (double)(n - 1));
}

/* ============================================================= helpers */

static int fail(char *msg, size_t len, int st, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail(char *msg, size_t len, int st, const char *fmt, ...) {
  if (msg && len) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, len, fmt, ap);
    va_end(ap);
  }
  return st;
}

static int threads_of(int n) {
#ifdef _OPENMP
  return n > 0 ? n : omp_get_max_threads();
#else
  (void)n;
  return 1;
#endif
}

static int check_model_point(double vstar, double eta_in, double eta_mb,
                             char *msg, size_t len) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  return vf_params_check(&p, msg, len);
}

static int check_shear_grid(double lo, double hi, size_t n, char *msg,
                            size_t len) {
  if (!(lo > 0 && hi >= lo && isfinite(hi) && hi <= 1e6))
    return fail(msg, len, VF_EINVAL,
                "shear range: need 0 < lo <= hi <= 1e6, got %g .. %g", lo, hi);
  if (n < 1 || n > 100000)
    return fail(msg, len, VF_EINVAL, "shear points: need 1 .. 100000");
  return VF_SUCCESS;
}

static int check_threads(int n, char *msg, size_t len) {
  if (n < 0 || n > 1024)
    return fail(msg, len, VF_EINVAL, "n_threads must be in [0, 1024]");
  return VF_SUCCESS;
}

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
}

int vf_fig2_params_check(const vf_fig2_params *p, char *msg, size_t len) {
  if (!p) return fail(msg, len, VF_EINVAL, "fig2: params is NULL");
  int st = check_model_point(p->vstar, p->eta_in, p->eta_mb, msg, len);
  if (st == VF_SUCCESS)
    st = check_shear_grid(p->shear_lo, p->shear_hi, p->n_shear, msg, len);
  if (st == VF_SUCCESS) st = check_threads(p->n_threads, msg, len);
  if (st != VF_SUCCESS) return st;
  if (!(p->rk4_h > 0 && p->rk4_h <= 0.1))
    return fail(msg, len, VF_EINVAL, "fig2: rk4_h must be in (0, 0.1]");
  if (!(p->rk4_strain_transient >= 0 && p->rk4_strain_measure > 0 &&
        p->noise_strain_transient >= 0 && p->noise_strain_measure > 0 &&
        p->rk4_strain_transient + p->rk4_strain_measure <= 1e6 &&
        p->noise_strain_transient + p->noise_strain_measure <= 1e6))
    return fail(msg, len, VF_EINVAL,
                "fig2: strain windows must be >= 0 (transient), > 0 "
                "(measure) and sum to <= 1e6");
  if (p->noise_runs < 2 || p->noise_runs > 1000000)
    return fail(msg, len, VF_EINVAL, "fig2: noise_runs must be in [2, 1e6]");
  if (!(p->noise_dt > 0 && p->noise_dt <= 0.1))
    return fail(msg, len, VF_EINVAL, "fig2: noise_dt must be in (0, 0.1]");
  if (!(p->kT_ratio > 0 && isfinite(p->kT_ratio)))
    return fail(msg, len, VF_EINVAL, "fig2: kT_ratio must be > 0");
  if (p->with_noise != 0 && p->with_noise != 1)
    return fail(msg, len, VF_EINVAL, "fig2: with_noise must be 0 or 1");
  if (p->reset_rule != VF_RESET_NEAREST && p->reset_rule != VF_RESET_PAPER)
    return fail(msg, len, VF_EINVAL, "fig2: unknown reset_rule");
  /* the longest run, in steps: strain / (shear_lo h) */
  double steps = (p->rk4_strain_transient + p->rk4_strain_measure) /
                 (p->shear_lo * p->rk4_h);
  if (steps > 1e10)
    return fail(msg, len, VF_EINVAL, "fig2: more than 1e10 RK4 steps per run");
  return VF_SUCCESS;
}

static const char *const fig2_names[] = {
    "shear",   "B_rest",     "f_KS",      "state_exact",   "f_exact",
    "ratio_exact", "f_rk4",  "ratio_rk4", "resets_rk4",    "kT",
    "n_runs",  "seed_first", "f_noise",   "f_noise_se",    "ratio_noise",
    "ratio_noise_se", "resets_noise"};
enum { FIG2_NCOL = sizeof fig2_names / sizeof fig2_names[0] };

/* One Fig. 2 row under construction. */
typedef struct {
  double shear, B_rest, f_ks;
  int state_exact;
  double f_exact, f_rk4, resets_rk4;
  double kT, f_noise, f_noise_se, resets_noise;
  unsigned long seed_first;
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

/* The paper's noise-free method: RK4 with step h and the reset rule
 * (dynamics.h).  Frequency = (N - 1)/(t_last - t_first) from N >= 2 first
 * passages in the window (exact for a periodic orbit, whatever the window
 * phase), else N / window; resets per unit time in the window. */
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
  *f = rc.n_pass >= 2 ? (double)(rc.n_pass - 1) / (rc.t_last - rc.t_first)
                      : (double)rc.n_pass / t_meas;
  *resets = (double)(smp.resets - resets0) / t_meas;
  return VF_SUCCESS;
}

/* Everything of one shear point except the ensemble. */
static int fig2_point_det(const vf_shape_table *table,
                          const vf_fig2_params *p, fig2_point *pt) {
  vf_params mp;
  vf_params_default(&mp);
  mp.vstar = p->vstar;
  mp.eta_in = p->eta_in;
  mp.eta_mb = p->eta_mb;
  mp.shear = pt->shear;
  int st;
  vf_model *m = vf_model_alloc(table, &mp, &st);
  if (!m) return st;
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  if (w) {
    /* model.md section 5: f_KS with B of the rest (prolate) shape */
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
  vf_params_default(&mp);
  mp.vstar = p->vstar;
  mp.eta_in = p->eta_in;
  mp.eta_mb = p->eta_mb;
  mp.shear = pt->shear;
  mp.kT = pt->shear / p->kT_ratio; /* model.md section 5: shear/36.8 */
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
      pt->resets_noise};
  return vf_fig_table_append(t, row);
}

int vf_fig2_compute(const vf_shape_table *table, const vf_fig2_params *p,
                    vf_fig_table **out, char *msg, size_t len) {
  if (msg && len) msg[0] = '\0';
  if (!out) return fail(msg, len, VF_EINVAL, "fig2: out is NULL");
  *out = NULL;
  int st = vf_fig2_params_check(p, msg, len);
  if (st != VF_SUCCESS) return st;
  if (!table || vf_shape_table_vstar(table) != p->vstar)
    return fail(msg, len, VF_EINVAL, "fig2: table missing or not for V* %g",
                p->vstar);
  fig2_point *pts = calloc(p->n_shear, sizeof *pts);
  if (!pts) return VF_ENOMEM;
  for (size_t j = 0; j < p->n_shear; j++)
    pts[j].shear = vf_fig_log_grid(p->shear_lo, p->shear_hi, j, p->n_shear);
  long j;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_of(p->n_threads))
  for (j = 0; j < (long)p->n_shear; j++)
    pts[j].status = fig2_point_det(table, p, &pts[j]);
  /* the ensembles are parallel over their members (noise.h) */
  for (size_t k = 0; k < p->n_shear && p->with_noise; k++)
    if (pts[k].status == VF_SUCCESS)
      pts[k].status = fig2_point_noise(table, p, k, &pts[k]);
  st = VF_SUCCESS;
  vf_fig_table *t = vf_fig_table_alloc(FIG2_NCOL, fig2_names);
  if (!t) st = VF_ENOMEM;
  for (size_t k = 0; k < p->n_shear && st == VF_SUCCESS; k++) {
    st = pts[k].status;
    if (st != VF_SUCCESS) fail(msg, len, st, "fig2: %s", pts[k].msg);
    else st = fig2_append(t, p, &pts[k]);
  }
  free(pts);
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}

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
  if (!p) return fail(msg, len, VF_EINVAL, "fig3: params is NULL");
  int st = check_model_point(p->vstar, p->eta_in, p->eta_mb, msg, len);
  if (st == VF_SUCCESS)
    st = check_shear_grid(p->shear_lo, p->shear_hi, p->n_shear, msg, len);
  if (st == VF_SUCCESS) st = check_threads(p->n_threads, msg, len);
  if (st == VF_SUCCESS && (p->n_ic < 1 || p->n_ic > VF_COEXIST_NIC))
    st = fail(msg, len, VF_EINVAL, "fig3: n_ic must be in [1, %d]",
              VF_COEXIST_NIC);
  return st;
}

static const char *const fig3_names[] = {
    "shear",     "state",     "ic",        "n_distinct",
    "alpha_min", "alpha_max", "alpha_amp", "theta_min",
    "theta_max", "theta_amp", "frequency", "resets_per_period"};
enum { FIG3_NCOL = sizeof fig3_names / sizeof fig3_names[0] };

static int fig3_point(const vf_shape_table *table, const vf_fig3_params *p,
                      double shear, vf_coexist_result *res) {
  vf_params mp;
  vf_params_default(&mp);
  mp.vstar = p->vstar;
  mp.eta_in = p->eta_in;
  mp.eta_mb = p->eta_mb;
  mp.shear = shear;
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

static int fig3_append(vf_fig_table *t, double shear,
                       const vf_coexist_result *r, int i) {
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
                           (double)a->resets_per_period};
  return vf_fig_table_append(t, row);
}

int vf_fig3_compute(const vf_shape_table *table, const vf_fig3_params *p,
                    vf_fig_table **out, size_t *n_undecided, char *msg,
                    size_t len) {
  if (msg && len) msg[0] = '\0';
  if (!out) return fail(msg, len, VF_EINVAL, "fig3: out is NULL");
  *out = NULL;
  if (n_undecided) *n_undecided = 0;
  int st = vf_fig3_params_check(p, msg, len);
  if (st != VF_SUCCESS) return st;
  if (!table || vf_shape_table_vstar(table) != p->vstar)
    return fail(msg, len, VF_EINVAL, "fig3: table missing or not for V* %g",
                p->vstar);
  vf_coexist_result *res = calloc(p->n_shear, sizeof *res);
  int *status = calloc(p->n_shear, sizeof *status);
  if (!res || !status) { free(res); free(status); return VF_ENOMEM; }
  long j;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_of(p->n_threads))
  for (j = 0; j < (long)p->n_shear; j++)
    status[j] = fig3_point(table, p, vf_fig_log_grid(p->shear_lo, p->shear_hi,
                                                     (size_t)j, p->n_shear),
                           &res[j]);
  vf_fig_table *t = vf_fig_table_alloc(FIG3_NCOL, fig3_names);
  st = t ? VF_SUCCESS : VF_ENOMEM;
  for (size_t k = 0; k < p->n_shear && st == VF_SUCCESS; k++) {
    double shear = vf_fig_log_grid(p->shear_lo, p->shear_hi, k, p->n_shear);
    if (status[k] != VF_SUCCESS && status[k] != VF_EUNDECIDED) {
      st = fail(msg, len, status[k], "fig3: shear %g: %s", shear,
                vf_strerror(status[k]));
      break;
    }
    if (n_undecided) *n_undecided += (size_t)res[k].n_undecided;
    for (int i = 0; i < res[k].n_used && st == VF_SUCCESS; i++)
      if (res[k].status[i] == VF_SUCCESS && !fig3_seen_before(&res[k], i))
        st = fig3_append(t, shear, &res[k], i);
  }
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
  if (!out) return fail(msg, len, VF_EINVAL, "inset: out is NULL");
  *out = NULL;
  if (!vstar || nv == 0 || npts < 2 || npts > 1000000)
    return fail(msg, len, VF_EINVAL,
                "inset: need >= 1 reduced volume and 2 .. 1e6 points");
  vf_fig_table *t = vf_fig_table_alloc(4, inset_names);
  if (!t) return VF_ENOMEM;
  int st = VF_SUCCESS;
  for (size_t i = 0; i < nv && st == VF_SUCCESS; i++) {
    st = inset_rows(t, vstar[i], npts);
    if (st != VF_SUCCESS)
      fail(msg, len, st, "inset: V* %g: %s", vstar[i], vf_strerror(st));
  }
  if (st != VF_SUCCESS) { vf_fig_table_free(t); return st; }
  *out = t;
  return VF_SUCCESS;
}

/* ========================================================= Fig. 4 */

void vf_pd_params_default(vf_pd_params *p) {
  p->plane = VF_BD_PLANE_ETA_IN;
  p->fixed_visc = 0.0;
  p->visc_lo = 1.0;
  p->visc_hi = 10.0;
  p->shear_lo = 0.1;
  p->shear_hi = 100.0;
  p->n_visc = 10;
  p->scan_shear = 13;
  p->refine_rounds = 3;
  p->refine_dln = 0.35;
  vf_tsline_params_default(&p->ts);
  p->n_threads = 0;
}

int vf_pd_params_check(const vf_pd_params *p, char *msg, size_t len) {
  if (!p) return fail(msg, len, VF_EINVAL, "phase diagram: params is NULL");
  if (p->plane != VF_BD_PLANE_ETA_IN && p->plane != VF_BD_PLANE_ETA_MB)
    return fail(msg, len, VF_EINVAL, "phase diagram: unknown plane");
  if (!(p->fixed_visc >= 0 && p->fixed_visc <= 1e6))
    return fail(msg, len, VF_EINVAL,
                "phase diagram: fixed viscosity must be in [0, 1e6]");
  if (!(p->visc_lo >= 0 && p->visc_hi > p->visc_lo && p->visc_hi <= 1e6))
    return fail(msg, len, VF_EINVAL,
                "phase diagram: need 0 <= visc_lo < visc_hi <= 1e6");
  if (!(p->shear_lo > 0 && p->shear_hi > p->shear_lo && p->shear_hi <= 1e6))
    return fail(msg, len, VF_EINVAL,
                "phase diagram: need 0 < shear_lo < shear_hi <= 1e6");
  if (p->n_visc < 2 || p->n_visc > 10000 || p->scan_shear < 2 ||
      p->scan_shear > 10000)
    return fail(msg, len, VF_EINVAL,
                "phase diagram: n_visc and scan_shear must be in [2, 1e4]");
  if (p->refine_rounds < 0 || p->refine_rounds > 20 ||
      !(p->refine_dln > 0 && isfinite(p->refine_dln)))
    return fail(msg, len, VF_EINVAL,
                "phase diagram: refine_rounds in [0, 20], refine_dln > 0");
  return check_threads(p->n_threads, msg, len);
}

static const char *const pd_names[] = {"vstar", "line", "series", "visc",
                                       "shear", "label", "flag"};
enum { PD_NCOL = sizeof pd_names / sizeof pd_names[0] };

/* One viscosity sample of the tumbling-to-swinging line. */
typedef struct {
  double visc;
  int has_point;     /* 1 if the line has a point at this viscosity */
  double shear;      /* the point */
  int kind_hi, verified;
  int status;        /* VF_SUCCESS, or why the bisection failed */
  char msg[160];
} ts_sample;

static int is_swinging(int kind) {
  return kind == VF_ATTR_SWINGING_RESET || kind == VF_ATTR_SWINGING_SMOOTH;
}

/* Classify from initial condition ic at one shear. */
static int kind_at(vf_classify_workspace *w, vf_model *m, int ic,
                   double shear, int *kind) {
  double a0, th0;
  vf_attractor a = {0};
  int st = vf_model_set_param(m, VF_PAR_SHEAR, shear);
  if (st != VF_SUCCESS) return st;
  vf_coexist_initial(m, ic, &a0, &th0);
  st = vf_classify(w, a0, th0, &a);
  *kind = a.kind;
  return st;
}

/* The coarse scan upward in shear: the first adjacent tumbling -> swinging
 * pair (*found = 0 if none). */
static int ts_bracket(vf_classify_workspace *w, vf_model *m,
                      const vf_pd_params *p, double *lo, double *hi,
                      int *found) {
  int prev = VF_ATTR_UNDECIDED;
  *found = 0;
  for (size_t k = 0; k < p->scan_shear; k++) {
    double g = vf_fig_log_grid(p->shear_lo, p->shear_hi, k, p->scan_shear);
    int kind = VF_ATTR_UNDECIDED;
    int st = kind_at(w, m, p->ts.ic, g, &kind);
    if (st != VF_SUCCESS && st != VF_EUNDECIDED) return st;
    if (prev == VF_ATTR_TUMBLING && is_swinging(kind)) {
      *hi = g;
      *found = 1;
      return VF_SUCCESS;
    }
    prev = kind;
    *lo = g;
  }
  return VF_SUCCESS;
}

static void ts_sample_compute(vf_classify_workspace *w, vf_model *m,
                              const vf_pd_params *p, ts_sample *s) {
  vf_param_id visc_id = vf_bd_visc_param(p->plane);
  double lo = 0, hi = 0;
  int found = 0;
  s->has_point = 0;
  s->status = vf_model_set_param(m, visc_id, s->visc);
  if (s->status == VF_SUCCESS)
    s->status = ts_bracket(w, m, p, &lo, &hi, &found);
  if (s->status != VF_SUCCESS) {
    snprintf(s->msg, sizeof s->msg, "scan at visc %g: %s", s->visc,
             vf_strerror(s->status));
    return;
  }
  if (!found) return;
  vf_tsline_result r;
  s->status = vf_tsline(w, lo, hi, &p->ts, &r, s->msg, sizeof s->msg);
  if (s->status != VF_SUCCESS) return;
  s->has_point = 1;
  s->shear = r.shear;
  s->kind_hi = r.kind_hi;
  s->verified = r.verified;
}

/* Compute samples [from, to) in parallel. */
static int ts_compute_range(const vf_shape_table *table, const vf_params *base,
                            const vf_pd_params *p, ts_sample *s, size_t from,
                            size_t to) {
  int alloc_failed = 0;
#pragma omp parallel num_threads(threads_of(p->n_threads))
  {
    int st;
    vf_model *m = vf_model_alloc(table, base, &st);
    vf_classify_workspace *w = m ? vf_classify_alloc(m, NULL, &st) : NULL;
    long i;
    if (!w) {
#pragma omp atomic write
      alloc_failed = 1;
    }
#pragma omp for schedule(dynamic, 1)
    for (i = (long)from; i < (long)to; i++) {
      if (w) ts_sample_compute(w, m, p, &s[i]);
      else s[i].status = VF_ENOMEM;
    }
    vf_classify_free(w);
    vf_model_free(m);
  }
  return alloc_failed ? VF_ENOMEM : VF_SUCCESS;
}

static int ts_cmp(const void *a, const void *b) {
  double x = ((const ts_sample *)a)->visc, y = ((const ts_sample *)b)->visc;
  return (x > y) - (x < y);
}

/* Midpoints of the neighbour pairs that need refinement, appended at
 * s[n..]; returns how many. */
static size_t ts_refine_points(const vf_pd_params *p, ts_sample *s, size_t n,
                               size_t cap) {
  size_t added = 0;
  for (size_t i = 0; i + 1 < n && n + added < cap; i++) {
    const ts_sample *a = &s[i], *b = &s[i + 1];
    int need = a->has_point != b->has_point;
    if (a->has_point && b->has_point)
      need = fabs(log(b->shear / a->shear)) > p->refine_dln;
    if (!need) continue;
    memset(&s[n + added], 0, sizeof s[0]);
    s[n + added].visc = 0.5 * (a->visc + b->visc);
    added++;
  }
  return added;
}

/* All samples of the tumbling-to-swinging line, sorted by viscosity;
 * *ns receives their number.  The caller frees *out. */
static int ts_line(const vf_shape_table *table, const vf_params *base,
                   const vf_pd_params *p, ts_sample **out, size_t *ns) {
  size_t cap = p->n_visc << (p->refine_rounds > 12 ? 12 : p->refine_rounds);
  if (cap < p->n_visc) cap = p->n_visc;
  ts_sample *s = calloc(cap, sizeof *s);
  if (!s) return VF_ENOMEM;
  for (size_t i = 0; i < p->n_visc; i++)
    s[i].visc = p->visc_lo +
                (p->visc_hi - p->visc_lo) * (double)i / (double)(p->n_visc - 1);
  size_t n = p->n_visc;
  int st = ts_compute_range(table, base, p, s, 0, n);
  for (int round = 0; round < p->refine_rounds && st == VF_SUCCESS; round++) {
    size_t added = ts_refine_points(p, s, n, cap);
    if (added == 0) break;
    st = ts_compute_range(table, base, p, s, n, n + added);
    n += added;
    qsort(s, n, sizeof *s, ts_cmp);
  }
  *out = s;
  *ns = n;
  return st;
}


/* ------------------------------------------------------------------
 * The same line parametrised by shear: at a fixed shear the viscosity
 * where the attractor passes from swinging (smaller viscosity, next to the
 * tank-treading region) to tumbling.  Independent of vf_tsline (it
 * bisects in the other parameter), so the two agree only if the line is
 * right; where the line is steep in (visc, ln shear) this direction
 * resolves it. */

/* The largest viscosity of the tank-treading boundary at ln(shear) = u:
 * crossings of the polylines of line 1 (rows [first, t->nrow)). */
static int boundary_visc_at(const vf_fig_table *t, size_t first, double u,
                            double *visc) {
  int found = 0;
  for (size_t i = first; i + 1 < vf_fig_table_nrow(t); i++) {
    const double *a = vf_fig_table_row(t, i), *b = vf_fig_table_row(t, i + 1);
    if (a[1] != 1.0 || b[1] != 1.0 || a[2] != b[2]) continue;
    double ua = log(a[4]), ub = log(b[4]);
    if ((u - ua) * (u - ub) > 0 || ua == ub) continue;
    double v = a[3] + (b[3] - a[3]) * (u - ua) / (ub - ua);
    if (!found || v > *visc) *visc = v;
    found = 1;
  }
  return found;
}

typedef struct {
  double shear;
  double visc_start;  /* the boundary's viscosity (search starts right) */
  int has_point;
  double visc;        /* the point */
  int kind_lo, verified;
  int status;
  char msg[160];
} vs_sample;

static int kind_at_visc(vf_classify_workspace *w, vf_model *m,
                        const vf_pd_params *p, double visc, int *kind) {
  int st = vf_model_set_param(m, vf_bd_visc_param(p->plane), visc);
  if (st != VF_SUCCESS) return st;
  return kind_at(w, m, p->ts.ic, vf_model_params(m)->shear, kind);
}

/* Offsets (fractions of the viscosity range) right of the tank-treading
 * boundary at which the search may start, in the order tried: just beyond
 * a Hopf curve the swinging cycle is born with zero amplitude and its
 * transients decay slowly (classification may hit its cap), so a moderate
 * offset comes first; a narrow swinging strip needs the small one. */
static const double vs_start_offsets[] = {0.02, 0.005, 0.05};
enum { VS_NSTART = sizeof vs_start_offsets / sizeof vs_start_offsets[0] };

/* Bracket [lo, hi]: swinging at lo, tumbling at hi, stepping right from
 * the first start that swings, with doubling steps.  *found = 0 if no
 * start swings or no tumbling is met before visc_hi. */
static int vs_bracket(vf_classify_workspace *w, vf_model *m,
                      const vf_pd_params *p, vs_sample *s, double *lo,
                      double *hi, int *found) {
  double range = p->visc_hi - p->visc_lo, step = 1e-2 * range;
  int kind = VF_ATTR_UNDECIDED, st = VF_SUCCESS;
  *found = 0;
  for (int k = 0; k < VS_NSTART; k++) {
    *lo = s->visc_start + vs_start_offsets[k] * range;
    st = kind_at_visc(w, m, p, *lo, &kind);
    if (st != VF_SUCCESS && st != VF_EUNDECIDED) return st;
    if (st == VF_SUCCESS && is_swinging(kind)) break;
  }
  if (!is_swinging(kind)) return VF_SUCCESS;
  s->kind_lo = kind;
  for (double v = *lo + step; v <= p->visc_hi; v = *lo + step) {
    st = kind_at_visc(w, m, p, v, &kind);
    if (st != VF_SUCCESS) return st;
    if (kind == VF_ATTR_TUMBLING) { *hi = v; *found = 1; return st; }
    if (!is_swinging(kind)) return st; /* tank-treading again: no line */
    *lo = v;
    step *= 2;
  }
  return st;
}

/* Bisection; a midpoint whose classification hits its cap is replaced by
 * the points at 0.3 and 0.7 of the bracket (any interior point keeps the
 * bracket valid). */
static int vs_bisect(vf_classify_workspace *w, vf_model *m,
                     const vf_pd_params *p, double *lo, double *hi) {
  static const double tries[] = {0.5, 0.3, 0.7};
  for (int it = 0; it < p->ts.max_bisect && *hi - *lo > p->ts.rel_tol * *hi;
       it++) {
    int kind = VF_ATTR_UNDECIDED, st = VF_EUNDECIDED;
    double x = 0.5 * (*lo + *hi);
    for (int k = 0; k < 3 && st == VF_EUNDECIDED; k++) {
      x = *lo + tries[k] * (*hi - *lo);
      st = kind_at_visc(w, m, p, x, &kind);
    }
    if (st != VF_SUCCESS) return st;
    if (kind == VF_ATTR_TUMBLING) *hi = x;
    else if (is_swinging(kind)) *lo = x;
    else return VF_EFAILED;
  }
  return *hi - *lo <= p->ts.rel_tol * *hi ? VF_SUCCESS : VF_EMAXITER;
}

/* Re-classify the final bracket with the integrator tolerances times
 * ts.tight_factor (as vf_tsline's convergence check). */
static int vs_verify(vf_classify_workspace *w, vf_model *m,
                     const vf_pd_params *p, double lo, double hi,
                     int *verified) {
  vf_classify_params saved = *vf_classify_get_params(w), tight = saved;
  tight.int_rtol *= p->ts.tight_factor;
  tight.int_atol *= p->ts.tight_factor;
  int klo = VF_ATTR_UNDECIDED, khi = VF_ATTR_UNDECIDED;
  int st = vf_classify_set_params(w, &tight);
  if (st == VF_SUCCESS) st = kind_at_visc(w, m, p, lo, &klo);
  if (st == VF_SUCCESS) st = kind_at_visc(w, m, p, hi, &khi);
  int st2 = vf_classify_set_params(w, &saved);
  *verified = is_swinging(klo) && khi == VF_ATTR_TUMBLING;
  return st != VF_SUCCESS ? st : st2;
}

static void vs_sample_compute(vf_classify_workspace *w, vf_model *m,
                              const vf_pd_params *p, vs_sample *s) {
  double lo = 0, hi = 0;
  int found = 0;
  s->has_point = 0;
  s->status = vf_model_set_param(m, VF_PAR_SHEAR, s->shear);
  if (s->status == VF_SUCCESS)
    s->status = vs_bracket(w, m, p, s, &lo, &hi, &found);
  if (s->status == VF_SUCCESS && found)
    s->status = vs_bisect(w, m, p, &lo, &hi);
  if (s->status == VF_SUCCESS && found)
    s->status = vs_verify(w, m, p, lo, hi, &s->verified);
  if (s->status != VF_SUCCESS) {
    snprintf(s->msg, sizeof s->msg, "viscosity bisection at shear %g: %s",
             s->shear, vf_strerror(s->status));
    return;
  }
  if (found && !s->verified) {
    s->status = VF_EFAILED;
    snprintf(s->msg, sizeof s->msg,
             "viscosity bisection at shear %g: the bracket changes class "
             "under tighter tolerances", s->shear);
    return;
  }
  s->has_point = found;
  s->visc = 0.5 * (lo + hi);
}

static int vs_compute(const vf_shape_table *table, const vf_params *base,
                      const vf_pd_params *p, vs_sample *s, size_t n) {
  int alloc_failed = 0;
#pragma omp parallel num_threads(threads_of(p->n_threads))
  {
    int st;
    vf_model *m = vf_model_alloc(table, base, &st);
    vf_classify_workspace *w = m ? vf_classify_alloc(m, NULL, &st) : NULL;
    long i;
    if (!w) {
#pragma omp atomic write
      alloc_failed = 1;
    }
#pragma omp for schedule(dynamic, 1)
    for (i = 0; i < (long)n; i++) {
      if (w) vs_sample_compute(w, m, p, &s[i]);
      else s[i].status = VF_ENOMEM;
    }
    vf_classify_free(w);
    vf_model_free(m);
  }
  return alloc_failed ? VF_ENOMEM : VF_SUCCESS;
}

static int vs_cmp(const void *a, const void *b) {
  double x = ((const vs_sample *)a)->shear, y = ((const vs_sample *)b)->shear;
  return (x > y) - (x < y);
}

static void vs_init(vs_sample *s, double shear, const vf_pd_params *p,
                    const vf_fig_table *t, size_t first) {
  memset(s, 0, sizeof *s);
  s->shear = shear;
  s->visc_start = p->visc_lo;
  boundary_visc_at(t, first, log(shear), &s->visc_start);
}

/* Shear samples: scan_shear log-spaced points; then, in up to
 * refine_rounds rounds, the log-midpoint of every neighbouring pair of
 * which only one has a point (the line's low end, where it meets the
 * tank-treading boundary).  The search at each starts just right of the
 * tank-treading boundary (rows from `first` of t). */
static int vs_line(const vf_shape_table *table, const vf_params *base,
                   const vf_pd_params *p, const vf_fig_table *t, size_t first,
                   vs_sample **out, size_t *ns) {
  size_t n = p->scan_shear, cap = n + 2 * (size_t)p->refine_rounds + 2;
  vs_sample *s = calloc(cap, sizeof *s);
  if (!s) return VF_ENOMEM;
  for (size_t j = 0; j < n; j++)
    vs_init(&s[j], vf_fig_log_grid(p->shear_lo, p->shear_hi, j, n), p, t,
            first);
  int st = vs_compute(table, base, p, s, n);
  for (int round = 0; round < p->refine_rounds && st == VF_SUCCESS; round++) {
    size_t added = 0;
    for (size_t j = 0; j + 1 < n && n + added + 2 <= cap; j++)
      if (s[j].has_point != s[j + 1].has_point)
        vs_init(&s[n + added++], sqrt(s[j].shear * s[j + 1].shear), p, t,
                first);
    if (added == 0) break;
    st = vs_compute(table, base, p, s + n, added);
    n += added;
    qsort(s, n, sizeof *s, vs_cmp);
  }
  *out = s;
  *ns = n;
  return st;
}

/* Line 1: the runs of boundary points of every curve. */
static int pd_boundary_rows(const vf_shape_table *table, const vf_params *base,
                            const vf_pd_params *p, vf_fig_table *t,
                            int *series, char *msg, size_t len) {
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.shear_lo = p->shear_lo;
  bp.shear_hi = p->shear_hi;
  bp.visc_lo = p->visc_lo;
  bp.visc_hi = p->visc_hi;
  int st;
  vf_bd_workspace *w = vf_bd_alloc(table, base, p->plane, &bp, &st, msg, len);
  if (!w) return st;
  st = vf_bd_run(w);
  if (st != VF_SUCCESS)
    fail(msg, len, st, "boundary: %s", vf_bd_message(w));
  for (size_t c = 0; c < vf_bd_ncurves(w) && st == VF_SUCCESS; c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(w, c);
    int open = 0;
    for (size_t i = 0; i < cv->npoints && st == VF_SUCCESS; i++) {
      const vf_bd_point *pt = vf_bd_get_point(w, c, i);
      if (!pt->boundary) {
        if (open) (*series)++;
        open = 0;
        continue;
      }
      open = 1;
      double row[PD_NCOL] = {base->vstar, 1.0, (double)*series, pt->visc, pt->shear,
                             (double)pt->label, (double)c};
      st = vf_fig_table_append(t, row);
    }
    if (open) (*series)++;
  }
  vf_bd_free(w);
  return st;
}

/* A point of line 2 from either parametrisation. */
typedef struct {
  double visc, shear;
  int kind, method; /* method 1: vf_tsline (in shear), 2: in viscosity */
} ts_point;

static int ts_point_cmp(const void *a, const void *b) {
  const ts_point *x = a, *y = b;
  if (x->visc != y->visc) return (x->visc > y->visc) - (x->visc < y->visc);
  return (x->shear > y->shear) - (x->shear < y->shear);
}

/* Line 2: the verified points of both parametrisations, sorted by
 * viscosity then shear, as one series (the line is monotone: gamma_os
 * increases with the viscosity, the paper's statement and what both
 * searches find). */
static int pd_ts_rows(const vf_params *base, const ts_sample *s, size_t n,
                      const vs_sample *v, size_t nv, vf_fig_table *t,
                      int *series) {
  ts_point *pts = malloc((n + nv + 1) * sizeof *pts);
  if (!pts) return VF_ENOMEM;
  size_t np = 0;
  for (size_t i = 0; i < n; i++)
    if (s[i].has_point)
      pts[np++] = (ts_point){s[i].visc, s[i].shear, s[i].kind_hi, 1};
  for (size_t i = 0; i < nv; i++)
    if (v[i].has_point)
      pts[np++] = (ts_point){v[i].visc, v[i].shear, v[i].kind_lo, 2};
  qsort(pts, np, sizeof *pts, ts_point_cmp);
  int st = VF_SUCCESS;
  for (size_t i = 0; i < np && st == VF_SUCCESS; i++) {
    double row[PD_NCOL] = {base->vstar, 2.0, (double)*series, pts[i].visc,
                           pts[i].shear, (double)pts[i].kind,
                           (double)pts[i].method};
    st = vf_fig_table_append(t, row);
  }
  if (np > 0) (*series)++;
  free(pts);
  return st;
}

static void count_failures(int status, const char *what, size_t *n_failed,
                           char *msg, size_t len) {
  if (status == VF_SUCCESS || !n_failed) return;
  if ((*n_failed)++ == 0)
    fail(msg, len, status, "tumbling-to-swinging line: %s", what);
}

int vf_pd_compute(const vf_shape_table *table, const vf_pd_params *p,
                  int series_base, int *series_next, vf_fig_table **out,
                  size_t *n_failed, char *msg, size_t len) {
  if (msg && len) msg[0] = '\0';
  if (n_failed) *n_failed = 0;
  if (!table || !out || !series_next)
    return fail(msg, len, VF_EINVAL, "phase diagram: NULL argument");
  int st = vf_pd_params_check(p, msg, len);
  if (st != VF_SUCCESS) return st;
  vf_params base;
  vf_params_default(&base);
  base.vstar = vf_shape_table_vstar(table);
  base.eta_in = p->plane == VF_BD_PLANE_ETA_MB ? p->fixed_visc : p->visc_lo;
  base.eta_mb = p->plane == VF_BD_PLANE_ETA_IN ? p->fixed_visc : p->visc_lo;
  base.shear = p->shear_lo;
  if (!*out) *out = vf_fig_table_alloc(PD_NCOL, pd_names);
  if (!*out) return VF_ENOMEM;
  if (vf_fig_table_ncol(*out) != PD_NCOL)
    return fail(msg, len, VF_EINVAL, "phase diagram: table of other columns");
  int series = series_base;
  size_t first = vf_fig_table_nrow(*out);
  st = pd_boundary_rows(table, &base, p, *out, &series, msg, len);
  if (st != VF_SUCCESS) { *series_next = series; return st; }
  ts_sample *s = NULL;
  vs_sample *v = NULL;
  size_t n = 0, nv = 0;
  st = ts_line(table, &base, p, &s, &n);
  if (st == VF_SUCCESS) st = vs_line(table, &base, p, *out, first, &v, &nv);
  for (size_t i = 0; i < n; i++)
    count_failures(s[i].status, s[i].msg, n_failed, msg, len);
  for (size_t i = 0; i < nv; i++)
    count_failures(v[i].status, v[i].msg, n_failed, msg, len);
  if (st == VF_SUCCESS) st = pd_ts_rows(&base, s, n, v, nv, *out, &series);
  free(s);
  free(v);
  *series_next = series;
  return st;
}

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
    fail(msg, len, st, "states: V* %g eta_in %g eta_mb %g shear %g: %s",
         pt->vstar, pt->eta_in, pt->eta_mb, pt->shear, vf_strerror(st));
  if (st == VF_SUCCESS) {
    const vf_attractor *a = &r.attr[r.primary];
    double row[STATES_NCOL] = {
        pt->vstar, pt->eta_in, pt->eta_mb, pt->shear, (double)a->kind,
        (double)r.n_distinct, a->alpha_min, a->alpha_max, a->theta_min,
        a->theta_max, a->frequency, a->tumble_frequency,
        vf_model_B(m, vf_shape_table_alpha_prolate(tab))};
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
  if (!out) return fail(msg, len, VF_EINVAL, "states: out is NULL");
  *out = NULL;
  if (!points || n == 0) return fail(msg, len, VF_EINVAL, "states: no points");
  for (size_t k = 0; k < n; k++) {
    int st = vf_params_check(&points[k], msg, len);
    if (st == VF_SUCCESS && !(points[k].shear > 0))
      st = fail(msg, len, VF_EINVAL, "states: shear must be > 0");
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
  /* B decreases with eta_in (model.md section 4): B(lo) > 1 > B(hi) */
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
