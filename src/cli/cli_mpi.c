/* src/cli/cli_mpi.c -- the sweep over MPI ranks (cli_mpi.h). */
#include "cli_mpi.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/status.h"

#ifdef VESFLOW_HAVE_MPI
#include <mpi.h>

static int mpi_on = 0; /* set once by cli_mpi_begin (process-wide by nature) */

/* Started by a launcher with more than one rank? (Open MPI, MPICH/PMI.) */
static int launched_parallel(void) {
  static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"};
  for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++) {
    const char *v = getenv(vars[i]);
    if (v && atoi(v) > 1) return 1;
  }
  return 0;
}

static void finalize(void) {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

int cli_mpi_begin(void) {
  int init = 0, rank = 0;
  if (!launched_parallel()) return 1;
  MPI_Initialized(&init);
  if (!init) {
    if (MPI_Init(NULL, NULL) != MPI_SUCCESS) return 1;
    atexit(finalize);
  }
  mpi_on = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank == 0;
}

int cli_mpi_all_ok(int ok) {
  int all = ok;
  if (mpi_on) MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all;
}

/* Is this rank the one the test hook VESFLOW_MPI_FAIL_RANK names? */
static int hook_fails(int rank) {
  const char *fail = getenv("VESFLOW_MPI_FAIL_RANK");
  return fail && *fail && atoi(fail) == rank;
}

/* A cell that was not computed: its coordinates and the status. */
static void mark_failed(const vf_sweep_grid *g, size_t cell, int st, vf_sweep_cell *c) {
  memset(c, 0, sizeof *c);
  c->x = vf_sweep_x(g, cell / g->ny);
  c->shear = vf_sweep_y(g, cell % g->ny);
  c->status = st;
}

/* This rank's part: run, or (test hook) fail without computing. */
static int run_part(const vf_shape_table *table, const vf_params *base,
                    const vf_sweep_grid *g, const vf_classify_params *cp, int rank,
                    const size_t *index, size_t n, vf_sweep_cell *part,
                    vf_sweep_progress_fn progress, void *pp) {
  if (hook_fails(rank)) {
    for (size_t k = 0; k < n; k++) mark_failed(g, index[k], VF_EFAILED, &part[k]);
    return VF_EFAILED;
  }
  return vf_sweep_run_cells(table, base, g, cp, index, n, part, rank == 0 ? progress : NULL, pp);
}

/* Rank 0: put rank r's n cells in place (part NULL: none arrived, all are
 * marked with the rank's status st) and name a failed rank's cells. */
static void place(const vf_sweep_grid *g, int r, int nranks, int st, size_t *index,
                  const vf_sweep_cell *part, vf_sweep_cell *cells) {
  size_t n = vf_sweep_partition(g->nx * g->ny, nranks, r, index), nbad = 0, first = 0;
  for (size_t k = 0; k < n; k++) {
    vf_sweep_cell *c = &cells[index[k]];
    if (part) *c = part[k];
    else mark_failed(g, index[k], st, c);
    if (c->status != VF_SUCCESS && c->status != VF_EUNDECIDED && nbad++ == 0) first = index[k];
  }
  if (st != VF_SUCCESS && st != VF_EUNDECIDED)
    fprintf(stderr, "vesflow sweep: rank %d of %d failed (%s): %zu of its %zu cells not "
                    "computed (grid cells %zu + %d k; first x = %g, shear = %g); the other "
                    "cells are kept\n", r, nranks, vf_strerror(st), nbad, n, (size_t)r, nranks,
            cells[first].x, cells[first].shear);
}

int cli_mpi_sweep_run(const vf_shape_table *table, const vf_params *base,
                      const vf_sweep_grid *g, const vf_classify_params *cp,
                      vf_sweep_cell *cells, vf_sweep_progress_fn progress, void *pp) {
  if (!mpi_on) return vf_sweep_run(table, base, g, cp, cells, progress, pp);
  int rank = 0, nranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  size_t total = g->nx * g->ny, cap = total / (size_t)nranks + 1;
  size_t *index = malloc(cap * sizeof *index);
  vf_sweep_cell *part = malloc(cap * sizeof *part);
  if (!index || !part) MPI_Abort(MPI_COMM_WORLD, 1); /* nothing sensible left to do */
  int st = VF_SUCCESS;
  size_t n = vf_sweep_partition(total, nranks, rank, index);
  if (st == VF_SUCCESS) st = run_part(table, base, g, cp, rank, index, n, part, progress, pp);
  if (rank != 0) {
    MPI_Send(&st, 1, MPI_INT, 0, 1, MPI_COMM_WORLD);
    int send = st != VF_ENOMEM;
    MPI_Send(&send, 1, MPI_INT, 0, 2, MPI_COMM_WORLD);
    if (send) MPI_Send(part, (int)(n * sizeof *part), MPI_BYTE, 0, 3, MPI_COMM_WORLD);
  } else {
    place(g, 0, nranks, st, index, st == VF_ENOMEM ? NULL : part, cells);
    for (int r = 1; r < nranks; r++) {
      int rst, sent;
      MPI_Recv(&rst, 1, MPI_INT, r, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Recv(&sent, 1, MPI_INT, r, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      size_t nr = vf_sweep_partition(total, nranks, r, NULL);
      if (sent)
        MPI_Recv(part, (int)(nr * sizeof *part), MPI_BYTE, r, 3, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
      place(g, r, nranks, rst, index, sent ? part : NULL, cells);
    }
    st = vf_sweep_status(cells, total);
  }
  free(index);
  free(part);
  return st;
}

/* vf_noise_split's gather: every rank's block (vf_noise_block) to every
 * rank, in place. */
static int noise_gather(double *data, size_t n_members, void *params) {
  const vf_noise_split *split = params;
  const size_t m = VF_NOISE_MEMBER_DATA;
  int nranks = (int)split->nparts, *counts = malloc(2 * (size_t)nranks * sizeof *counts);
  if (!counts) MPI_Abort(MPI_COMM_WORLD, 1); /* the other ranks wait here too */
  int *displs = counts + nranks;
  for (int r = 0; r < nranks; r++) {
    size_t first, count;
    vf_noise_block(n_members, split->nparts, (size_t)r, &first, &count);
    counts[r] = (int)(count * m);
    displs[r] = (int)(first * m);
    if ((size_t)r == split->part && hook_fails(r))
      for (size_t i = first; i < first + count; i++) data[m * i + 2] = VF_EFAILED;
  }
  int rc = MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, data, counts, displs,
                          MPI_DOUBLE, MPI_COMM_WORLD);
  free(counts);
  return rc == MPI_SUCCESS ? 0 : -1;
}

const vf_noise_split *cli_mpi_noise_split(vf_noise_split *split) {
  int rank = 0, nranks = 1;
  if (!mpi_on) return NULL;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  split->part = (size_t)rank;
  split->nparts = (size_t)nranks;
  split->gather = noise_gather;
  split->params = split;
  return split;
}

#else /* one process */

int cli_mpi_begin(void) { return 1; }
int cli_mpi_all_ok(int ok) { return ok; }
int cli_mpi_sweep_run(const vf_shape_table *table, const vf_params *base,
                      const vf_sweep_grid *g, const vf_classify_params *cp,
                      vf_sweep_cell *cells, vf_sweep_progress_fn progress, void *pp) {
  return vf_sweep_run(table, base, g, cp, cells, progress, pp);
}

const vf_noise_split *cli_mpi_noise_split(vf_noise_split *split) {
  (void)split;
  return NULL;
}

#endif
