/* vesflow/sweep.h -- classification maps over a (viscosity, shear) grid,
 * in parallel.
 *
 * Grid.  x is eta_in* or eta_mb* (the other viscosity fixed at its value in
 * the base parameters), linearly spaced from x_min to x_max in nx points;
 * y is the reduced shear gamma_dot*, linearly or (log_y) logarithmically
 * spaced from y_min to y_max in ny points.  A single point (n = 1) takes
 * the minimum.  Cell (i, j) -- x index i, shear index j -- is stored at
 * cells[i * ny + j] (x outer, shear inner: the order of the TSV rows).
 *
 * Each cell runs vf_coexist (classify.h) from the first n_ic initial
 * conditions of the documented set and reports the attractor of the first
 * decided one (initial condition 0 when decided), with the coexistence
 * count and flag.
 *
 * Threads.  With OpenMP the cells are distributed over n_threads threads
 * (dynamic schedule); every thread owns its model and classification
 * workspace, the shape table is shared read-only.  Every cell is computed
 * independently of every other, so the results are bit-identical for any
 * thread count and any schedule.  Without OpenMP the sweep runs serially. */
#ifndef VESFLOW_SWEEP_H
#define VESFLOW_SWEEP_H

#include <stddef.h>

#include "vesflow/classify.h"
#include "vesflow/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  vf_param_id x_param; /* VF_PAR_ETA_IN or VF_PAR_ETA_MB; default ETA_IN */
  double x_min, x_max; /* >= 0, x_min <= x_max; default 1 .. 8 */
  size_t nx;           /* >= 1; default 8 */
  double y_min, y_max; /* shear, > 0, y_min <= y_max; default 0.5 .. 20 */
  size_t ny;           /* >= 1; default 8 */
  int log_y;           /* 1: logarithmic spacing in shear; default 0 */
  int n_threads;       /* >= 0; 0 = the OpenMP default; default 0 */
  int n_ic;            /* initial conditions per cell, 1..VF_COEXIST_NIC;
                          default VF_COEXIST_NIC */
} vf_sweep_grid;

void vf_sweep_grid_default(vf_sweep_grid *g);
/* VF_SUCCESS or VF_EINVAL with the reason in msg (if non-NULL). */
int vf_sweep_grid_check(const vf_sweep_grid *g, char *msg, size_t msglen);

/* Coordinates of grid index i (x) and j (shear). */
double vf_sweep_x(const vf_sweep_grid *g, size_t i);
double vf_sweep_y(const vf_sweep_grid *g, size_t j);

/* One cell of the map. */
typedef struct {
  double x;            /* eta_in* or eta_mb* (see the grid) */
  double shear;        /* gamma_dot* */
  int status;          /* vf_coexist status: VF_SUCCESS, VF_EUNDECIDED
                          (some initial condition hit its cap), or a
                          failure */
  vf_attractor attr;   /* the attractor reported (see the header) */
  int primary_ic;      /* the initial condition it came from */
  int n_distinct;      /* distinct attractors among the decided runs */
  int bistable;        /* n_distinct >= 2 */
  int n_undecided;     /* runs that hit the cap */
} vf_sweep_cell;

/* Progress callback: called after each finished cell with the number done
 * so far, serialised (never concurrently) but from any thread. */
typedef void (*vf_sweep_progress_fn)(size_t done, size_t total, void *params);

/* Run the sweep.  base: the fixed parameters (V* must be the table's; the
 * swept viscosity and the shear are overwritten per cell).  cp: the
 * classification parameters (NULL: defaults).  cells: nx * ny caller-owned
 * cells.  progress may be NULL.
 * Returns VF_SUCCESS when every cell decided, VF_EUNDECIDED when some cell
 * has undecided runs (all cells are still filled), VF_EINVAL for bad
 * input, else the failure status of the first failed cell in storage order
 * (the other cells are still filled, with their own status). */
int vf_sweep_run(const vf_shape_table *table, const vf_params *base,
                 const vf_sweep_grid *g, const vf_classify_params *cp,
                 vf_sweep_cell *cells, vf_sweep_progress_fn progress,
                 void *progress_params);

/* Part of a sweep: the cells index[0..n-1] (grid indices in storage order,
 * i * ny + j; index NULL = cells 0..n-1) into cells[0..n-1], with the same
 * threads, results and status rule as vf_sweep_run (which is this with
 * every cell).  A cell's result does not depend on which other cells are
 * run with it, so the parts of a partition put together are bit-identical
 * to the whole sweep (how `mpirun -n N vesflow sweep` splits the grid over
 * processes).  VF_EINVAL also for an index outside the grid. */
int vf_sweep_run_cells(const vf_shape_table *table, const vf_params *base,
                       const vf_sweep_grid *g, const vf_classify_params *cp,
                       const size_t *index, size_t n, vf_sweep_cell *cells,
                       vf_sweep_progress_fn progress, void *progress_params);

/* The status rule of vf_sweep_run over n cells: the first failure in
 * storage order, else VF_EUNDECIDED if a cell has undecided runs, else
 * VF_SUCCESS (for cells put together from several parts). */
int vf_sweep_status(const vf_sweep_cell *cells, size_t n);

/* The cells of part `part` of `nparts` of a grid of ncells: cyclic,
 * k = part, part + nparts, ... (neighbouring cells, which cost alike, go to
 * different parts, so the parts take about equally long).  Writes them to
 * index (if non-NULL; room for ncells / nparts + 1) and returns how many;
 * 0 for a bad part. */
size_t vf_sweep_partition(size_t ncells, int nparts, int part, size_t *index);

#ifdef __cplusplus
}
#endif
#endif
