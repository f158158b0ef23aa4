/* test_noise.c -- thermal-noise ensembles (noise.h) at a tumbling point of
 * Fig. 2 (V* 0.78, eta_in 1, eta_mb 2.9, shear 1.8):
 *  - kT = 0: each member (N / t_measure) within 1/t_measure of the
 *    classification's (adaptive rk8pd) tumbling frequency, and with the
 *    windows staggered over the exact period the mean within 1/(n T);
 *  - kT -> 0: the noisy mean tends to the deterministic frequency, and at
 *    kT 1e-8 every member counts as at kT = 0;
 *  - two passages close together (short windows, strong noise): every
 *    member is N / t_measure with N integer (the old (N - 1)/(t_N - t_1)
 *    is not, and diverged when t_N - t_1 -> 0);
 *  - standard error ~ 1/sqrt(N): SE(N) / SE(4N) = 2 within a statistical
 *    tolerance derived from the sampled kurtosis (see below);
 *  - seeds: member i uses base_seed + i (and window start t_transient +
 *    P i / n); the output does not depend on the thread count;
 *  - bad input. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "model_setup.h"
#include "vesflow/classify.h"
#include "vesflow/dynamics.h" /* vf_reset_rule */
#include "vesflow/noise.h"
#include "vesflow/status.h"

/* Sample kurtosis m4 / m2^2 of x[0..n-1]. */
static double kurtosis(const double *x, size_t n) {
  double mean = 0, m2 = 0, m4 = 0;
  for (size_t i = 0; i < n; i++) mean += x[i] / n;
  for (size_t i = 0; i < n; i++) {
    double d = (x[i] - mean) * (x[i] - mean);
    m2 += d / n;
    m4 += d * d / n;
  }
  return m4 / (m2 * m2);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t;
  vf_params p;
  /* deterministic reference from the classification */
  vf_model *m = setup_model(0.78, 2.9, 1.8, &t, &p);
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  double a0, th0;
  vf_attractor det;
  vf_coexist_initial(m, 0, &a0, &th0);
  vf_classify(w, a0, th0, &det);
  check_true(&T, det.kind == VF_ATTR_TUMBLING, "deterministic: tumbling");

  /* kT = 0: member frequencies are N / t_measure, each within 1/t_measure
   * of the exact frequency f, and with the windows staggered over the
   * exact period 1/f the mean is exact up to 1/(n t_measure) (noise.h);
   * plus the Heun step error (2e-5 relative bounds it at dt 2e-3) */
  vf_noise_params np;
  vf_noise_params_default(&np);
  np.dt = 2e-3;
  np.t_transient = 10.0;
  np.t_measure = 50.0;
  np.base_seed = 2385;
  np.n_runs = 24;
  np.stagger_period = 1.0 / det.tumble_frequency;
  const double fdet = det.tumble_frequency;
  const double heun_tol = 2e-5 * fdet;
  double f0[24];
  vf_noise_result r0;
  p.kT = 0.0;
  st = vf_noise_ensemble(t, &p, &np, f0, &r0);
  double worst = 0.0;
  for (int i = 0; i < 24; i++)
    worst = fmax(worst, fabs(f0[i] - fdet));
  check_true(&T, st == VF_SUCCESS && r0.n == 24, "kT = 0: ensemble ran");
  check_le(&T, worst, 1.0 / np.t_measure + heun_tol,
           "kT = 0: every member within 1/t_measure of f");
  check_le(&T, fabs(r0.mean - fdet), 1.0 / (24 * np.t_measure) + heun_tol,
           "kT = 0, staggered windows: mean within 1/(n T) of f (%.6g)",
           fdet);

  /* kT -> 0 with the same seeds and windows: the mean lies within 4 SE
   * plus the kT = 0 bound of f, and at kT 1e-8 every member counts as at
   * kT = 0 (the count is continuous in the noise amplitude) */
  const double kTs[3] = {1e-4, 1e-6, 1e-8};
  vf_noise_result rk[3];
  double fk[24];
  for (int k = 0; k < 3; k++) {
    p.kT = kTs[k];
    st = vf_noise_ensemble(t, &p, &np, fk, &rk[k]);
    check_le(&T, fabs(rk[k].mean - fdet),
             4 * rk[k].stderr_mean + 1.0 / (24 * np.t_measure) + heun_tol,
             "kT %g: mean within 4 SE (%.3g) + 1/(n T) of f", kTs[k],
             rk[k].stderr_mean);
  }
  check_true(&T, memcmp(f0, fk, sizeof f0) == 0,
             "kT 1e-8: every member's frequency equals kT = 0's");

  /* Two passages close together.  In a net passage count two passages
   * are a drop of pi apart, which the noise (and the alpha_D = 0 reset
   * jumps) can make arbitrarily fast; the old member estimator
   * (N - 1)/(t_N - t_1) then diverged (352 +- 352 in the swinging regime).
   * Here: short windows (2-3 passages each) at 8x the paper's noise
   * level.  N / t_measure makes
   * every member an integer over t_measure, bounded by the members'
   * passages; (N - 1)/(t_N - t_1) is not a multiple of 1/t_measure. */
  {
    vf_params ps = p;
    ps.kT = 8 * vf_noise_kT_paper(ps.shear);
    vf_noise_params nq = np;
    nq.n_runs = 48;
    nq.base_seed = 7;
    nq.t_transient = 3.0;
    nq.t_measure = 23.85; /* 2-3 half-turns */
    nq.stagger_period = 0; /* 1/f_KS */
    double fq[48];
    vf_noise_result rq;
    st = vf_noise_ensemble(t, &ps, &nq, fq, &rq);
    double off_grid = 0;
    int n_multi = 0; /* members with >= 2 passages: where the estimators
                        differ */
    for (int i = 0; i < 48; i++) {
      double n_pass = fq[i] * nq.t_measure;
      off_grid = fmax(off_grid, fabs(n_pass - nearbyint(n_pass)));
      if (nearbyint(n_pass) >= 2) n_multi++;
    }
    check_true(&T, st == VF_SUCCESS && n_multi >= 4,
               "short windows at strong noise: ran, %d members with >= 2 "
               "passages", n_multi);
    check_le(&T, off_grid, 1e-9,
             "short windows: every member is N / t_measure, N integer");
  }

  /* 1/sqrt(N): two independent ensembles (disjoint seeds) of N and 4N at
   * the paper's noise level kT = shear / 36.8 */
  const size_t N = 64;
  double *fa = malloc(N * sizeof *fa), *fb = malloc(4 * N * sizeof *fb);
  vf_noise_result ra, rb;
  p.kT = vf_noise_kT_paper(p.shear);
  np.n_runs = N;
  np.base_seed = 1000;
  np.n_threads = 2;
  st = vf_noise_ensemble(t, &p, &np, fa, &ra);
  np.n_runs = 4 * N;
  np.base_seed = 1000 + N;
  st |= vf_noise_ensemble(t, &p, &np, fb, &rb);
  check_true(&T, st == VF_SUCCESS && ra.n == N && rb.n == 4 * N,
             "ensembles of %zu and %zu members ran", N, 4 * N);
  /* ln R = ln 2 + ln s_N - ln s_4N; for n samples var(ln s) ~ (kappa - 1)
   * / (4 n) with kappa the kurtosis (delta method on s^2), so
   * sd(ln R) = sqrt((kappa - 1) / 4 * (1/N + 1/(4N))).  Accept 3 sd. */
  double kap = kurtosis(fb, 4 * N);
  double sd = sqrt((kap - 1) / 4 * (1.0 / N + 1.0 / (4 * N)));
  double lnR = log(ra.stderr_mean / rb.stderr_mean);
  check_le(&T, fabs(lnR - log(2.0)), 3 * sd,
           "SE(N)/SE(4N) = %.3f ~ 2 (kurtosis %.2f, 3 sd of ln R = %.3f)",
           ra.stderr_mean / rb.stderr_mean, kap, 3 * sd);
  check_le(&T, fabs(ra.mean - rb.mean),
           4 * hypot(ra.stderr_mean, rb.stderr_mean),
           "the two ensembles' means agree within 4 combined SE");
  check_true(&T, rb.mean > 0 && rb.stderr_mean < 0.1 * rb.mean,
             "noisy frequency %.5f +- %.5f (deterministic %.5f)", rb.mean,
             rb.stderr_mean, det.tumble_frequency);

  /* seeds and threads */
  double *fc = malloc(N * sizeof *fc), fd[2];
  vf_noise_result rc, rd;
  np.n_runs = N;
  np.base_seed = 1000;
  np.n_threads = 1;
  vf_noise_ensemble(t, &p, &np, fc, &rc);
  check_true(&T, memcmp(fa, fc, N * sizeof *fa) == 0 && ra.mean == rc.mean &&
                     ra.stderr_mean == rc.stderr_mean,
             "1 and 2 threads: bit-identical members and statistics");
  /* member 5 of the N alone: seed base + 5 and its window start
   * t_transient + 5 P / N (noise.h) */
  double P = np.stagger_period;
  np.n_runs = 2;
  np.base_seed = 1000 + 5;
  np.t_transient = 10.0 + P * 5.0 / (double)N;
  np.stagger_period = 2.0 * P / (double)N;
  vf_noise_ensemble(t, &p, &np, fd, &rd);
  check_true(&T, fd[0] == fa[5] && fd[1] == fa[6],
             "member i has seed base + i (reproduced alone)");
  np.t_transient = 10.0;
  np.stagger_period = P;
  /* Each member is a count over a finite window, so two members may coincide;
   * seeds that were ignored would make them (nearly) all alike. */
  int distinct = 0;
  for (size_t i = 0; i < N; i++) {
    int seen = 0;
    for (size_t j = 0; j < i; j++) seen |= fa[j] == fa[i];
    distinct += !seen;
  }
  check_true(&T, distinct >= 2,
             "different seeds give different members (%d distinct of %d)",
             distinct, (int)N);

  /* bad input */
  np.n_runs = 1;
  check_true(&T, vf_noise_ensemble(t, &p, &np, NULL, &rd) == VF_EINVAL,
             "n_runs = 1: EINVAL");
  np.n_runs = 4;
  np.dt = 0;
  check_true(&T, vf_noise_params_check(&np, NULL, 0) == VF_EINVAL,
             "dt = 0: EINVAL");
  np.dt = 1e-3;
  np.t_measure = INFINITY;
  check_true(&T, vf_noise_params_check(&np, NULL, 0) == VF_EINVAL,
             "t_measure = inf: EINVAL");
  np.t_measure = 10;
  np.stagger_period = -1;
  check_true(&T, vf_noise_params_check(&np, NULL, 0) == VF_EINVAL,
             "stagger_period < 0: EINVAL");
  np.stagger_period = 0;
  np.reset_rule = 7;
  check_true(&T, vf_noise_params_check(&np, NULL, 0) == VF_EINVAL,
             "unknown reset_rule: EINVAL");
  np.reset_rule = VF_RESET_NEAREST;
  p.shear = 0;
  check_true(&T, vf_noise_ensemble(t, &p, &np, NULL, &rd) == VF_EINVAL,
             "shear = 0: EINVAL");
  double fks;
  vf_model_set_param(m, VF_PAR_ETA_MB, 0.0); /* B(prolate) > 1 here */
  check_true(&T, vf_ks_frequency(m, &fks) == VF_EDOM && fks == 0,
             "f_KS without tumbling at fixed shape: EDOM");
  free(fa); free(fb); free(fc);
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
