/* src/cli/cli_mpi.h -- `mpirun -n N vesflow sweep ...`: the sweep's cells
 * split over MPI processes (ranks), one table written by rank 0; the same
 * for the members of the noise ensembles of `vesflow paper` (below).
 *
 * Built with the CMake option VESFLOW_MPI (VESFLOW_HAVE_MPI defined) and
 * started by mpirun (the launcher's environment names the world size), the
 * ranks take the cyclic parts of vf_sweep_partition (sweep.h) and rank 0
 * receives every other rank's cells; a cell's result does not depend on
 * where it ran, so the table is byte for byte the single-process one.
 * Otherwise (no option, or not under mpirun, or one rank) the functions
 * below are the single-process sweep and rank 0 is the only rank.
 *
 * Failure of a rank (its part of the sweep returned an error): rank 0 names
 * the rank, its status and the cells it did not compute (one line), marks
 * them with that status, and keeps the other ranks' cells; the command then
 * reports the failed cells as it does for one process (exit 1, rows kept).
 * For tests, VESFLOW_MPI_FAIL_RANK=r makes rank r fail its part before
 * computing anything. */
#ifndef VESFLOW_CLI_MPI_H
#define VESFLOW_CLI_MPI_H

#include <stddef.h>

#include "vesflow/noise.h"
#include "vesflow/sweep.h"

/* Initialises MPI when started by mpirun with more than one rank (MPI is
 * finalised at exit).  Returns 1 on the rank that writes the output (rank
 * 0; always 1 without MPI), else 0. */
int cli_mpi_begin(void);

/* All ranks agree: the minimum of ok over the ranks (ok itself without
 * MPI).  Every rank must call it at the same point. */
int cli_mpi_all_ok(int ok);

/* vf_sweep_run over all ranks: on rank 0 cells[0..nx*ny-1] are all filled
 * and the return value is vf_sweep_run's rule over every cell; on the
 * others cells holds scratch and the return value is this rank's part's. */
int cli_mpi_sweep_run(const vf_shape_table *table, const vf_params *base,
                      const vf_sweep_grid *g, const vf_classify_params *cp,
                      vf_sweep_cell *cells, vf_sweep_progress_fn progress,
                      void *progress_params);

/* The noise ensembles over the ranks (noise.h vf_noise_split; `vesflow
 * paper`, Fig. 2): fills *split with this rank's block of members and a
 * gather that puts every rank's block on every rank (MPI_Allgatherv), so
 * each rank reduces the full ensemble and rank 0 writes the single-process
 * table byte for byte.  Returns split, or NULL without MPI or outside
 * mpirun (then the library computes every member in this process).  Every
 * rank must run the same ensembles in the same order.  The test hook
 * VESFLOW_MPI_FAIL_RANK=r marks rank r's members as failed (VF_EFAILED). */
const vf_noise_split *cli_mpi_noise_split(vf_noise_split *split);

#endif
