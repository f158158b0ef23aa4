/* noise.c -- thermal-noise ensembles of the tumbling frequency (noise.h;
 * docs/model.md section 5). */
#include "vesflow/noise.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "vesflow/dynamics.h"
#include "vesflow/status.h"
#include "status_internal.h"

#include "parallel_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void vf_noise_params_default(vf_noise_params *p) {
  p->n_runs = 32;
  p->base_seed = 1;
  p->dt = 1e-3;
  p->t_transient = 20.0;
  p->t_measure = 200.0;
  p->stagger_period = 0.0;
  p->alpha0 = 0.0;
  p->theta0 = M_PI / 4;
  p->reset_rule = VF_RESET_NEAREST;
  p->n_threads = 0;
  p->split = NULL;
}

int vf_noise_params_check(const vf_noise_params *p, char *msg, size_t len) {
  if (!p) return vf__invalid(msg, len, "noise: params is NULL");
  if (p->n_runs < 2 || p->n_runs > 100000000)
    return vf__invalid(msg, len, "noise: n_runs must be in [2, 1e8]");
  if (!(p->dt > 0 && p->dt <= 0.1)) return vf__invalid(msg, len, "noise: dt must be in (0, 0.1]");
  if (!(p->t_transient >= 0 && isfinite(p->t_transient)))
    return vf__invalid(msg, len, "noise: t_transient must be finite and >= 0");
  if (!(p->t_measure > 0 && isfinite(p->t_measure)))
    return vf__invalid(msg, len, "noise: t_measure must be finite and > 0");
  if (!(p->stagger_period >= 0 && isfinite(p->stagger_period)))
    return vf__invalid(msg, len, "noise: stagger_period must be finite and >= 0");
  if (p->reset_rule != VF_RESET_NEAREST && p->reset_rule != VF_RESET_PAPER)
    return vf__invalid(msg, len, "noise: unknown reset_rule");
  if ((p->t_transient + p->stagger_period + p->t_measure) / p->dt > 1e10)
    return vf__invalid(msg, len, "noise: more than 1e10 steps per member");
  if (!isfinite(p->alpha0) || !isfinite(p->theta0))
    return vf__invalid(msg, len, "noise: alpha0 and theta0 must be finite");
  if (p->n_threads < 0 || p->n_threads > 1024)
    return vf__invalid(msg, len, "noise: n_threads must be in [0, 1024]");
  if (p->split && (!p->split->gather || p->split->nparts < 1 ||
                   p->split->part >= p->split->nparts))
    return vf__invalid(msg, len, "noise: split needs gather and part < nparts >= 1");
  return VF_SUCCESS;
}

double vf_noise_kT_paper(double shear) { return shear / 36.8; }

/* Level index of theta = pi/2 (mod pi): theta in [pi/2 + L pi, ...). */
static double level(double theta) { return floor((theta - M_PI / 2) / M_PI); }

/* One member's counting state: first passages of theta (unwrapped, reset
 * jumps included, as in classify.h's rotation count) below the successive
 * levels pi/2 + L pi. */
typedef struct {
  int counting;          /* inside the measuring window */
  double record;         /* lowest level index reached in the window */
  long n_pass;           /* first passages counted */
  double theta_prev;     /* theta at the previous step end */
  unsigned long resets;  /* resets in the window */
} member;

static void on_reset(const vf_dyn_reset_info *info, void *params) {
  (void)info;
  member *mb = params;
  if (mb->counting) mb->resets++;
}

/* New records of the level index between the previous step end and the
 * current one: each is one net downward passage (noise.h). */
static void count_passages(member *mb, double theta) {
  double L = level(theta);
  while (L < mb->record) {
    mb->n_pass++;
    mb->record -= 1.0;
  }
}

/* Step to t_stop, counting passages when mb->counting. */
static int member_advance(vf_dyn *d, member *mb, double t_stop) {
  vf_dyn_sample smp;
  vf_dyn_get(d, &smp);
  while (smp.t < t_stop) {
    int st = vf_dyn_step(d, t_stop);
    if (st != VF_SUCCESS) return st;
    vf_dyn_get(d, &smp);
    if (mb->counting) count_passages(mb, smp.theta);
    mb->theta_prev = smp.theta;
  }
  return VF_SUCCESS;
}

/* Frequency of one member, N / t_measure (noise.h: bounded when passages
 * fall close together, unlike (N - 1)/(t_N - t_1)), over the window that
 * starts t_start after t = 0. */
static int run_member(vf_dyn *d, const vf_noise_params *np, double alpha0,
                      double t_start, double *f, double *resets) {
  member mb = {0};
  vf_dyn_set_reset_hook(d, on_reset, &mb);
  int st = vf_dyn_set(d, alpha0, np->theta0);
  mb.theta_prev = np->theta0;
  if (st == VF_SUCCESS) st = member_advance(d, &mb, t_start);
  mb.counting = 1;
  mb.record = level(mb.theta_prev);
  if (st == VF_SUCCESS) st = member_advance(d, &mb, t_start + np->t_measure);
  vf_dyn_set_reset_hook(d, NULL, NULL);
  *f = (double)mb.n_pass / np->t_measure;
  *resets = (double)mb.resets;
  return st;
}

int vf_ks_frequency(const vf_model *m, double *f) {
  double B = vf_model_B(m, vf_shape_table_alpha_prolate(vf_model_table(m)));
  double shear = vf_model_params(m)->shear;
  *f = 0.0;
  if (!(B < 1) || !isfinite(B)) return VF_EDOM;
  *f = shear * sqrt(1.0 - B * B) / (2.0 * M_PI); /* docs/model.md section 5 */
  return VF_SUCCESS;
}

/* Ensemble statistics in member order (deterministic); data as
 * vf_noise_split's: frequency, resets, status per member. */
static void reduce(const double *data, size_t n, vf_noise_result *out) {
  const size_t m = VF_NOISE_MEMBER_DATA;
  double sum = 0.0, sr = 0.0, ss = 0.0;
  for (size_t i = 0; i < n; i++) { sum += data[m * i]; sr += data[m * i + 1]; }
  double mean = sum / (double)n;
  for (size_t i = 0; i < n; i++) ss += (data[m * i] - mean) * (data[m * i] - mean);
  out->n = n;
  out->mean = mean;
  out->std = sqrt(ss / (double)(n - 1));
  out->stderr_mean = out->std / sqrt((double)n);
  out->mean_resets = sr / (double)n;
}

void vf_noise_block(size_t n, size_t nparts, size_t part, size_t *first,
                    size_t *count) {
  size_t q = nparts ? n / nparts : 0, r = nparts ? n % nparts : 0;
  if (part >= nparts) { *first = n; *count = 0; return; }
  *count = q + (part < r ? 1 : 0);
  *first = part * q + (part < r ? part : r);
}

/* The period over which the window phases are spread (noise.h):
 * np->stagger_period, or for 0 the Keller-Skalak half-turn period 1/f_KS
 * (docs/model.md section 5), or 0 (no staggering) where f_KS is undefined. */
static int stagger_period(const vf_shape_table *table, const vf_params *p,
                          const vf_noise_params *np, double *period) {
  *period = np->stagger_period;
  if (*period > 0) return VF_SUCCESS;
  int st;
  vf_model *m = vf_model_alloc(table, p, &st);
  if (!m) return st;
  double f_ks;
  if (vf_ks_frequency(m, &f_ks) == VF_SUCCESS && f_ks > 0)
    *period = 1.0 / f_ks;
  vf_model_free(m);
  return VF_SUCCESS;
}

/* Members [first, first + count) into data (vf_noise_split's layout),
 * over the threads: member i has seed base_seed + i and its window starts
 * at phase i/n of one period (noise.h). */
static void run_members(const vf_shape_table *table, const vf_params *p,
                        const vf_noise_params *np, double alpha0, double period,
                        size_t first, size_t count, double *data) {
  const size_t n = np->n_runs, m = VF_NOISE_MEMBER_DATA;
#pragma omp parallel num_threads(vf__thread_count(np->n_threads))
  {
    int st = VF_SUCCESS;
    vf_dyn_params dp;
    vf_dyn_params_default(&dp);
    dp.method = VF_ODE_HEUN;
    dp.ode.h = np->dt;
    dp.reset_rule = np->reset_rule;
    vf_model *mod = vf_model_alloc(table, p, &st);
    long k;
#pragma omp for schedule(dynamic, 1)
    for (k = 0; k < (long)count; k++) {
      size_t i = first + (size_t)k;
      /* the seed is fixed when the trajectory workspace is made, one per
       * member (not per step) */
      dp.seed = np->base_seed + (unsigned long)i;
      double t_start = np->t_transient + period * (double)i / (double)n;
      dp.t_end = t_start + np->t_measure;
      vf_dyn *d = mod ? vf_dyn_alloc(mod, &dp, &st) : NULL;
      int mst = d ? run_member(d, np, alpha0, t_start, &data[m * i], &data[m * i + 1])
                  : (st != VF_SUCCESS ? st : VF_ENOMEM);
      data[m * i + 2] = (double)mst;
      vf_dyn_free(d);
    }
    vf_model_free(mod);
  }
}

int vf_noise_ensemble(const vf_shape_table *table, const vf_params *p,
                      const vf_noise_params *np, double *freq,
                      vf_noise_result *out) {
  if (!table || !p || !out || vf_noise_params_check(np, NULL, 0) != VF_SUCCESS ||
      vf_params_check(p, NULL, 0) != VF_SUCCESS || !(p->shear > 0))
    return VF_EINVAL;
  double alpha0 = np->alpha0 > 0 ? np->alpha0
                                 : vf_shape_table_alpha_prolate(table);
  if (!(alpha0 <= vf_shape_table_alpha_max(table))) return VF_EINVAL;
  double period;
  int pst = stagger_period(table, p, np, &period);
  if (pst != VF_SUCCESS) return pst;
  const size_t n = np->n_runs, m = VF_NOISE_MEMBER_DATA;
  size_t first = 0, count = n;
  if (np->split) vf_noise_block(n, np->split->nparts, np->split->part, &first, &count);
  double *data = calloc(m * n, sizeof *data);
  if (!data) return VF_ENOMEM;
  run_members(table, p, np, alpha0, period, first, count, data);
  int result = VF_SUCCESS;
  if (np->split && np->split->gather(data, n, np->split->params) != 0) result = VF_EFAILED;
  for (size_t i = 0; i < n && result == VF_SUCCESS; i++) result = (int)data[m * i + 2];
  if (result == VF_SUCCESS) {
    reduce(data, n, out);
    out->base_seed = np->base_seed;
    if (freq)
      for (size_t i = 0; i < n; i++) freq[i] = data[m * i];
  }
  free(data);
  return result;
}
