/* test_noise_split.c -- noise ensembles with their members split over
 * processes (noise.h vf_noise_split), simulated here in one process:
 *  - vf_noise_block: contiguous blocks covering [0, n) in order, sizes
 *    differing by at most one (the larger first), empty blocks past n;
 *  - a process computes only its own block (every other member slot is
 *    still zero when gather is called);
 *  - with the blocks of all processes gathered, every part reduces to the
 *    single-process result bit for bit (mean, std, standard error, resets,
 *    member frequencies), for 1, 2, 3 and 7 parts of 5 members;
 *  - a failing gather gives VF_EFAILED; a split without gather or with
 *    part >= nparts is refused (VF_EINVAL). */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vesflow/noise.h"
#include "vesflow/status.h"

#define NRUNS 5
#define M VF_NOISE_MEMBER_DATA

/* The simulated processes' shared memory: every block once computed. */
typedef struct {
  vf_noise_split split;
  double all[NRUNS * M];
  int record;          /* 1: store this part's block; 0: fill the others */
  int others_zero;     /* at the call: every slot outside the block was 0 */
  int fail;            /* return failure */
} fake_world;

static int fake_gather(double *data, size_t n, void *params) {
  fake_world *fw = params;
  size_t first, count;
  vf_noise_block(n, fw->split.nparts, fw->split.part, &first, &count);
  fw->others_zero = 1;
  for (size_t i = 0; i < n * M; i++)
    if ((i < first * M || i >= (first + count) * M) && data[i] != 0) fw->others_zero = 0;
  if (fw->record) memcpy(fw->all + first * M, data + first * M, count * M * sizeof *data);
  else
    for (size_t i = 0; i < n * M; i++)
      if (i < first * M || i >= (first + count) * M) data[i] = fw->all[i];
  return fw->fail ? -1 : 0;
}

static void check_blocks(check_tally *T) {
  static const size_t ns[] = {0, 1, 2, 5, 7, 32, 33}, parts[] = {1, 2, 3, 5, 40};
  int bad = 0;
  for (size_t a = 0; a < sizeof ns / sizeof ns[0]; a++)
    for (size_t b = 0; b < sizeof parts / sizeof parts[0]; b++) {
      size_t next = 0, first, count, largest = 0, smallest = (size_t)-1, prev = (size_t)-1;
      for (size_t k = 0; k < parts[b]; k++) {
        vf_noise_block(ns[a], parts[b], k, &first, &count);
        if (first != next || count > prev) bad++; /* in order, the larger first */
        next = first + count;
        prev = count;
        if (count > largest) largest = count;
        if (count < smallest) smallest = count;
      }
      if (next != ns[a] || largest - smallest > 1) bad++;
      vf_noise_block(ns[a], parts[b], parts[b], &first, &count);
      if (count != 0) bad++;
    }
  check_true(T, bad == 0, "vf_noise_block: contiguous cover of [0, n), sizes within one "
             "(%d violations over 35 (n, nparts) pairs)", bad);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  check_blocks(&T);
  vf_shape_table *t = vf_shape_table_alloc(0.785, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.785;
  p.eta_mb = 2.915; /* tumbling near Fig. 2's eta_mb* 2.9, shear 1.8 (f ~ 0.1/tau) */
  p.shear = 1.835;
  p.kT = 8 * vf_noise_kT_paper(p.shear); /* members differ within the window */
  vf_noise_params np;
  vf_noise_params_default(&np);
  np.n_runs = NRUNS;
  np.dt = 2e-3;
  np.t_transient = 1.0;
  np.t_measure = 41.3;
  np.base_seed = 77;
  double f0[NRUNS], f[NRUNS];
  vf_noise_result r0, r;
  st = vf_noise_ensemble(t, &p, &np, f0, &r0);
  check_true(&T, st == VF_SUCCESS && r0.std > 0, "single process: success, members differ "
             "(status %d, std %.3g)", st, r0.std);
  static const size_t nparts[] = {1, 2, 3, 7};
  for (size_t a = 0; a < sizeof nparts / sizeof nparts[0]; a++) {
    fake_world fw = {{0, nparts[a], fake_gather, NULL}, {0}, 1, 0, 0};
    fw.split.params = &fw;
    np.split = &fw.split;
    int own_only = 1, same = 1;
    for (int pass = 0; pass < 2; pass++) /* 0: each part computes, 1: all gathered */
      for (size_t k = 0; k < nparts[a]; k++) {
        fw.split.part = k;
        fw.record = pass == 0;
        st = vf_noise_ensemble(t, &p, &np, f, &r);
        if (pass == 0) own_only &= fw.others_zero;
        if (pass == 1)
          same &= st == VF_SUCCESS && r.mean == r0.mean && r.std == r0.std &&
                  r.stderr_mean == r0.stderr_mean && r.mean_resets == r0.mean_resets &&
                  r.n == r0.n && memcmp(f, f0, sizeof f) == 0;
      }
    check_true(&T, own_only, "%zu parts: each computes only its own block", nparts[a]);
    check_true(&T, same, "%zu parts: every part's result bit for bit the single-process "
               "one (mean %.17g)", nparts[a], r.mean);
  }
  fake_world fw = {{1, 3, fake_gather, NULL}, {0}, 1, 0, 1};
  fw.split.params = &fw;
  np.split = &fw.split;
  check_true(&T, vf_noise_ensemble(t, &p, &np, f, &r) == VF_EFAILED,
             "a failing gather: VF_EFAILED");
  fw.split.part = 3;
  check_true(&T, vf_noise_ensemble(t, &p, &np, f, &r) == VF_EINVAL &&
                 vf_noise_params_check(&np, NULL, 0) == VF_EINVAL,
             "part >= nparts: VF_EINVAL");
  fw.split.part = 0;
  fw.split.gather = NULL;
  check_true(&T, vf_noise_params_check(&np, NULL, 0) == VF_EINVAL, "no gather: VF_EINVAL");
  vf_shape_table_free(t);
  return check_done(&T);
}
