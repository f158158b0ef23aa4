/* vesflow/noise.h -- thermal-noise ensembles: the tumbling frequency with a
 * standard error from independent stochastic Heun runs (docs/model.md
 * section 5, "Thermal noise").
 *
 * Each member is a dynamics.h trajectory with method VF_ODE_HEUN (the
 * paper's stochastic RK2, Stratonovich) from (alpha0, theta0), the model's
 * kT (k_B T / kappa; the paper's Figs 1-2 use kT = shear / 36.8, see
 * vf_noise_kT_paper), the alpha_D = 0 reset rule (params reset_rule) and
 * the reflecting boundary at alpha_max of dynamics.h.  This is the one
 * ensemble implementation; figures.h's Fig. 2 calls it.  Seeds: member i
 * (0-based) uses seed base_seed + i, so every member, and therefore every
 * ensemble number, can be reproduced alone.
 *
 * Frequency of one member.  After a transient, over a window of length
 * t_measure the net number N of downward passages of theta through
 * pi/2 (mod pi) is counted: first passages below the successive levels
 * pi/2 + L pi of the unwrapped theta, so an upward reset jump (or an
 * upward swing) must be made up before the next level counts; the reset
 * jump itself is not a passage.  f_i = N / t_measure, in units of 1/tau:
 * the rotation rate in half-turns, equal to the deterministic tumbling
 * frequency (classify.h tumble_frequency) at kT = 0 up to the Heun step
 * error and the finite window (|f_i - f| <= 1/t_measure).  Why N / window
 * and not (N - 1)/(t_N - t_1): the latter is exact for a strictly periodic
 * orbit, but with noise two passages can fall arbitrarily close together
 * (a near-passage that swings back and forth in the swinging regime, or a
 * member with only two passages), and then it diverges (352 +- 352 was
 * seen); with N / window a close pair adds one count, 1/t_measure, and the
 * estimate is unbiased for a stationary rotation.
 *
 * Staggered windows.  N / window of one window phase is biased by up to
 * 1/t_measure, and weak noise does not decorrelate members that start
 * alike, so an ensemble of identical phases keeps that bias.
 * Member i (0-based) therefore starts counting at
 *   t_transient + stagger_period * i / n_runs
 * (window length t_measure as for every member): the phases are spread
 * evenly over one period, and for a periodic orbit of that period the
 * ensemble mean is exact up to 1/(n_runs t_measure).  stagger_period is
 * the half-turn period 1/f of the rotation when known (e.g. 1/f from
 * classify.h); 0 selects 1/f_KS (vf_ks_frequency) of the model, or no
 * staggering when f_KS is undefined (B >= 1).
 *
 * Ensemble: mean, sample standard deviation (n - 1) and standard error
 * std / sqrt(n).
 *
 * Threads.  Members are distributed over n_threads OpenMP threads; each
 * member is independent (own workspace, own seed) and the reductions run
 * serially in member order afterwards, so the output is bit-identical for
 * any thread count.
 *
 * Processes.  With a vf_noise_split (params split, default NULL) the members
 * are also divided over several processes (e.g. MPI ranks, src/cli/cli_mpi.h):
 * this process computes the block vf_noise_block(n_runs, nparts, part) of
 * members and the gather callback fills in the other blocks, so every
 * process reduces the same full arrays in member order and the result is
 * bit-identical to the single-process one. */
#ifndef VESFLOW_NOISE_H
#define VESFLOW_NOISE_H

#include <stddef.h>

#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Per member, the data exchanged between processes: VF_NOISE_MEMBER_DATA
 * doubles (frequency, resets in the window, integrator status). */
#define VF_NOISE_MEMBER_DATA 3

/* The members [*first, *first + *count) of block part (0-based) of nparts
 * contiguous blocks of n members (sizes differ by at most one, the larger
 * first). */
void vf_noise_block(size_t n, size_t nparts, size_t part, size_t *first,
                    size_t *count);

/* Members split over processes (see above).  gather: called once per
 * ensemble, by every process, after its own block of data (n_members *
 * VF_NOISE_MEMBER_DATA doubles, member-major, own block filled) is
 * computed; it must fill every other process's block (the same
 * vf_noise_block partition) and return 0, or nonzero on failure (the
 * ensemble then returns VF_EFAILED). */
typedef struct {
  size_t part, nparts; /* this process's block and the number of blocks */
  int (*gather)(double *data, size_t n_members, void *params);
  void *params;
} vf_noise_split;

typedef struct {
  size_t n_runs;           /* members, >= 2; default 32 */
  unsigned long base_seed; /* member i uses base_seed + i; default 1 */
  double dt;               /* Heun step (reduced time), > 0; default 1e-3 */
  double t_transient;      /* discarded start, >= 0; default 20 */
  double t_measure;        /* counting window length, > 0; default 200 */
  double stagger_period;   /* >= 0: member i's window starts
                              stagger_period * i / n_runs after t_transient
                              (see above); 0 = 1/f_KS (none if B >= 1);
                              default 0 */
  double alpha0, theta0;   /* initial state; alpha0 <= 0 selects the
                              prolate rest shape; default (0, pi/4) */
  int reset_rule;          /* dynamics.h vf_reset_rule of the runs;
                              default VF_RESET_NEAREST */
  int n_threads;           /* >= 0; 0 = the OpenMP default; default 0 */
  const vf_noise_split *split; /* members over processes; NULL (default):
                                  all members here */
} vf_noise_params;

void vf_noise_params_default(vf_noise_params *p);
/* VF_SUCCESS or VF_EINVAL with the reason in msg (if non-NULL). */
int vf_noise_params_check(const vf_noise_params *p, char *msg, size_t len);

/* The paper's noise level for Figs 1-2: gamma_dot eta0 R_S^3 / k_B T = 36.8,
 * i.e. kT = shear / 36.8 (docs/model.md section 5). */
double vf_noise_kT_paper(double shear);

typedef struct {
  size_t n;            /* members that completed */
  double mean;         /* mean tumbling frequency (1/tau) */
  double std;          /* sample standard deviation of the members */
  double stderr_mean;  /* std / sqrt(n) */
  double mean_resets;  /* mean number of resets per member in its window */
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
 * with B of the prolate rest shape (docs/model.md section 5).  VF_EDOM when
 * B >= 1 (no tumbling at fixed shape), *f = 0 then. */
int vf_ks_frequency(const vf_model *m, double *f);

#ifdef __cplusplus
}
#endif
#endif
