/* vesflow/noise.h -- thermal-noise ensembles: the tumbling frequency with a
 * standard error from independent stochastic Heun runs (issue 5 item 5;
 * model.md section 5, "Thermal noise").
 *
 * Each member is a dynamics.h trajectory with method VF_ODE_HEUN (the
 * paper's stochastic RK2, Stratonovich), the model's kT (k_B T / kappa;
 * the paper's Figs 1-2 use kT = shear / 36.8, see vf_noise_kT_paper), the
 * alpha_D = 0 reset rule and the reflecting boundary at alpha_max of
 * dynamics.h.  Seeds: member i (0-based) uses seed base_seed + i, so every
 * member, and therefore every ensemble number, can be reproduced alone.
 *
 * Frequency of one member.  After a transient t_transient, over t_measure
 * the net number N of downward passages of the continuous flow through
 * theta = pi/2 (mod pi) is counted (passages up count -1; the reset jump
 * itself is not a passage: for a step containing a reset the count uses
 * theta just before and just after the jump).  f_i = N / t_measure, in
 * units of 1/tau: the rotation rate in half-turns, equal to the
 * deterministic tumbling frequency (classify.h tumble_frequency) at kT = 0
 * up to the Heun step error and the finite window (|error| <= 1/t_measure).
 * Ensemble: mean, sample standard deviation (n - 1) and standard error
 * std / sqrt(n).
 *
 * Threads.  Members are distributed over n_threads OpenMP threads; each
 * member is independent (own workspace, own seed) and the reductions run
 * serially in member order afterwards, so the output is bit-identical for
 * any thread count. */
#ifndef VESFLOW_NOISE_H
#define VESFLOW_NOISE_H

#include <stddef.h>

#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  size_t n_runs;           /* members, >= 2; default 32 */
  unsigned long base_seed; /* member i uses base_seed + i; default 1 */
  double dt;               /* Heun step (reduced time), > 0; default 1e-3 */
  double t_transient;      /* discarded start, >= 0; default 20 */
  double t_measure;        /* counting window, > 0; default 200 */
  double alpha0, theta0;   /* initial state; alpha0 <= 0 selects the
                              prolate rest shape; default (0, pi/4) */
  int n_threads;           /* >= 0; 0 = the OpenMP default; default 0 */
} vf_noise_params;

void vf_noise_params_default(vf_noise_params *p);
/* VF_SUCCESS or VF_EINVAL with the reason in msg (if non-NULL). */
int vf_noise_params_check(const vf_noise_params *p, char *msg, size_t len);

/* The paper's noise level for Figs 1-2: gamma_dot eta0 R_S^3 / k_B T = 36.8,
 * i.e. kT = shear / 36.8 (model.md section 5). */
double vf_noise_kT_paper(double shear);

typedef struct {
  size_t n;            /* members that completed */
  double mean;         /* mean tumbling frequency (1/tau) */
  double std;          /* sample standard deviation of the members */
  double stderr_mean;  /* std / sqrt(n) */
  double mean_resets;  /* mean number of resets per member in the window */
  unsigned long base_seed; /* as used: member i had seed base_seed + i */
} vf_noise_result;

/* Run the ensemble for the parameters p (kT may be 0: deterministic Heun
 * runs, all members equal).  freq (optional, n_runs entries, caller-owned)
 * receives the members' frequencies in member order.  Returns VF_SUCCESS,
 * VF_EINVAL, VF_ENOMEM or the first failing member's integrator status (in
 * member order; out then describes nothing). */
int vf_noise_ensemble(const vf_shape_table *table, const vf_params *p,
                      const vf_noise_params *np, double *freq,
                      vf_noise_result *out);

/* The Keller-Skalak reference frequency f_KS = shear sqrt(1 - B^2) / (2 pi)
 * with B of the prolate rest shape (model.md section 5).  VF_EDOM when
 * B >= 1 (no tumbling at fixed shape), *f = 0 then. */
int vf_ks_frequency(const vf_model *m, double *f);

#ifdef __cplusplus
}
#endif
#endif
