/* test_sweep_partition.c -- a sweep split into parts (sweep.h:
 * vf_sweep_partition, vf_sweep_run_cells, vf_sweep_status), the library
 * side of `mpirun -n N vesflow sweep`: every cell in exactly one part, and
 * the parts put together bit-identical to the whole sweep. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vesflow/status.h"
#include "vesflow/sweep.h"

/* Each cell of ncells in exactly one of nparts parts, in increasing order,
 * part sizes differing by at most one. */
static int covers(size_t ncells, int nparts) {
  int *seen = calloc(ncells + 1, sizeof *seen), ok = seen != NULL;
  size_t *idx = malloc((ncells / (size_t)nparts + 1) * sizeof *idx), lo = ncells, hi = 0;
  for (int p = 0; ok && idx && p < nparts; p++) {
    size_t n = vf_sweep_partition(ncells, nparts, p, idx);
    lo = n < lo ? n : lo, hi = n > hi ? n : hi;
    for (size_t k = 0; k < n; k++) {
      ok &= idx[k] < ncells && (k == 0 || idx[k] > idx[k - 1]);
      if (idx[k] < ncells) seen[idx[k]]++;
    }
  }
  for (size_t k = 0; ok && k < ncells; k++) ok &= seen[k] == 1;
  ok &= idx != NULL && hi - lo <= 1;
  free(seen);
  free(idx);
  return ok;
}

int main(void) {
  check_tally T = {0, 0};
  static const size_t ncells[] = {1, 2, 7, 20, 101};
  static const int nparts[] = {1, 2, 3, 8, 150};
  for (size_t a = 0; a < sizeof ncells / sizeof *ncells; a++)
    for (size_t b = 0; b < sizeof nparts / sizeof *nparts; b++)
      check_true(&T, covers(ncells[a], nparts[b]), "%zu cells in %d parts: each once, balanced",
                 ncells[a], nparts[b]);
  check_true(&T, vf_sweep_partition(10, 3, 3, NULL) == 0 && vf_sweep_partition(10, 0, 0, NULL) == 0
                 && vf_sweep_partition(10, 3, -1, NULL) == 0, "bad part -> 0 cells");

  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.785, NULL, &st);
  if (!check_true(&T, t != NULL, "shape table V* = 0.785")) return check_done(&T);
  vf_params base;
  vf_params_default(&base);
  base.vstar = 0.785;
  vf_sweep_grid g;
  vf_sweep_grid_default(&g);
  g.x_min = 2.385, g.x_max = 6.115, g.nx = 4, g.y_min = 0.37, g.y_max = 23.3, g.ny = 3;
  g.log_y = 1, g.n_ic = 2, g.n_threads = 1;
  size_t n = g.nx * g.ny, idx[12];
  vf_sweep_cell whole[12], parts[12], part[12];
  int st_whole = vf_sweep_run(t, &base, &g, NULL, whole, NULL, NULL);
  check_true(&T, st_whole == VF_SUCCESS || st_whole == VF_EUNDECIDED, "whole sweep: %s",
             vf_strerror(st_whole));
  memset(parts, 0xff, sizeof parts);
  for (int p = 0; p < 3; p++) {
    size_t m = vf_sweep_partition(n, 3, p, idx);
    st = vf_sweep_run_cells(t, &base, &g, NULL, idx, m, part, NULL, NULL);
    check_true(&T, st == VF_SUCCESS || st == VF_EUNDECIDED, "part %d of 3 (%zu cells): %s", p, m,
               vf_strerror(st));
    for (size_t k = 0; k < m; k++) parts[idx[k]] = part[k];
  }
  check_true(&T, memcmp(whole, parts, sizeof whole) == 0,
             "three parts put together = the whole sweep, bit for bit");
  check_true(&T, vf_sweep_status(parts, n) == st_whole, "status of the parts = the sweep's");
  int states = 0;
  for (size_t k = 1; k < n; k++) states |= whole[k].attr.kind != whole[0].attr.kind;
  check_true(&T, states, "the grid crosses a boundary (more than one state)");
  size_t bad_idx[1] = {n};
  check_true(&T, vf_sweep_run_cells(t, &base, &g, NULL, bad_idx, 1, part, NULL, NULL) == VF_EINVAL,
             "a cell index outside the grid -> VF_EINVAL");
  part[0].status = VF_EFAILED;
  part[1].status = VF_EUNDECIDED;
  check_true(&T, vf_sweep_status(part, 2) == VF_EFAILED, "status: a failure wins over undecided");
  vf_shape_table_free(t);
  return check_done(&T);
}
