/* sweep.c -- parallel classification maps (sweep.h). */
#include "vesflow/sweep.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "vesflow/status.h"
#include "status_internal.h"

#include "parallel_internal.h"

void vf_sweep_grid_default(vf_sweep_grid *g) {
  g->x_param = VF_PAR_ETA_IN;
  g->x_min = 1.0;
  g->x_max = 8.0;
  g->nx = 8;
  g->y_min = 0.5;
  g->y_max = 20.0;
  g->ny = 8;
  g->log_y = 0;
  g->n_threads = 0;
  g->n_ic = VF_COEXIST_NIC;
}

int vf_sweep_grid_check(const vf_sweep_grid *g, char *msg, size_t len) {
  if (!g) return vf__invalid(msg, len, "sweep: grid is NULL");
  if (g->x_param != VF_PAR_ETA_IN && g->x_param != VF_PAR_ETA_MB)
    return vf__invalid(msg, len, "sweep: x must be eta_in or eta_mb");
  if (!(isfinite(g->x_min) && isfinite(g->x_max) && g->x_min >= 0 &&
        g->x_max >= g->x_min))
    return vf__invalid(msg, len, "sweep: need 0 <= x_min <= x_max, finite");
  if (!(isfinite(g->y_min) && isfinite(g->y_max) && g->y_min > 0 &&
        g->y_max >= g->y_min))
    return vf__invalid(msg, len, "sweep: need 0 < shear_min <= shear_max, finite");
  if (g->nx < 1 || g->ny < 1 || g->nx > 100000 || g->ny > 100000)
    return vf__invalid(msg, len, "sweep: nx and ny must be in [1, 100000]");
  if (g->n_threads < 0 || g->n_threads > 1024)
    return vf__invalid(msg, len, "sweep: n_threads must be in [0, 1024]");
  if (g->n_ic < 1 || g->n_ic > VF_COEXIST_NIC)
    return vf__invalid(msg, len, "sweep: n_ic must be in [1, 4]");
  return VF_SUCCESS;
}

static double lin(double a, double b, size_t i, size_t n) {
  return n > 1 ? a + (b - a) * (double)i / (double)(n - 1) : a;
}

double vf_sweep_x(const vf_sweep_grid *g, size_t i) {
  return lin(g->x_min, g->x_max, i, g->nx);
}

double vf_sweep_y(const vf_sweep_grid *g, size_t j) {
  if (!g->log_y) return lin(g->y_min, g->y_max, j, g->ny);
  /* both end points exactly as given (exp(log(0.1)) is 0.10000000000000002),
   * in between y_min (y_max/y_min)^(j/(n-1)) */
  if (g->ny == 1 || j == 0) return g->y_min;
  if (j == g->ny - 1) return g->y_max;
  return g->y_min * exp((double)j * log(g->y_max / g->y_min) / (double)(g->ny - 1));
}

/* One cell: set the two swept parameters on the thread's model, classify
 * from the initial-condition set. */
static void sweep_cell(vf_model *m, vf_classify_workspace *w,
                       const vf_sweep_grid *g, const vf_coexist_params *xp,
                       size_t i, size_t j, vf_sweep_cell *c) {
  vf_coexist_result r;
  memset(c, 0, sizeof *c);
  c->x = vf_sweep_x(g, i);
  c->shear = vf_sweep_y(g, j);
  c->status = vf_model_set_param(m, g->x_param, c->x);
  if (c->status == VF_SUCCESS)
    c->status = vf_model_set_param(m, VF_PAR_SHEAR, c->shear);
  if (c->status != VF_SUCCESS) return;
  c->status = vf_coexist(w, xp, &r);
  if (c->status != VF_SUCCESS && c->status != VF_EUNDECIDED) return;
  c->attr = r.attr[r.primary];
  c->primary_ic = r.primary;
  c->n_distinct = r.n_distinct;
  c->bistable = r.bistable;
  c->n_undecided = r.n_undecided;
}

size_t vf_sweep_partition(size_t ncells, int nparts, int part, size_t *index) {
  size_t n = 0;
  if (nparts < 1 || part < 0 || part >= nparts) return 0;
  for (size_t k = (size_t)part; k < ncells; k += (size_t)nparts) {
    if (index) index[n] = k;
    n++;
  }
  return n;
}

int vf_sweep_run(const vf_shape_table *table, const vf_params *base,
                 const vf_sweep_grid *g, const vf_classify_params *cp,
                 vf_sweep_cell *cells, vf_sweep_progress_fn progress,
                 void *progress_params) {
  if (!g) return VF_EINVAL;
  return vf_sweep_run_cells(table, base, g, cp, NULL, g->nx * g->ny, cells,
                            progress, progress_params);
}

int vf_sweep_run_cells(const vf_shape_table *table, const vf_params *base,
                       const vf_sweep_grid *g, const vf_classify_params *cp,
                       const size_t *index, size_t total, vf_sweep_cell *cells,
                       vf_sweep_progress_fn progress, void *progress_params) {
  if (!table || !base || (!cells && total > 0) ||
      vf_sweep_grid_check(g, NULL, 0) != VF_SUCCESS ||
      vf_params_check(base, NULL, 0) != VF_SUCCESS ||
      (cp && vf_classify_params_check(cp, NULL, 0) != VF_SUCCESS))
    return VF_EINVAL;
  for (size_t k = 0; index && k < total; k++)
    if (index[k] >= g->nx * g->ny) return VF_EINVAL;
  size_t done = 0;
  vf_coexist_params xp;
  vf_coexist_params_default(&xp);
  xp.n_ic = g->n_ic;
  int nthreads = vf__thread_count(g->n_threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads)
  {
    int st = VF_SUCCESS;
    vf_model *m = vf_model_alloc(table, base, &st);
    vf_classify_workspace *w = m ? vf_classify_alloc(m, cp, &st) : NULL;
    long k;
#pragma omp for schedule(dynamic, 1)
    for (k = 0; k < (long)total; k++) {
      vf_sweep_cell *c = &cells[k];
      size_t cell = index ? index[k] : (size_t)k; /* grid cell in storage order */
      if (!w) {
        memset(c, 0, sizeof *c);
        c->x = vf_sweep_x(g, cell / g->ny);
        c->shear = vf_sweep_y(g, cell % g->ny);
        c->status = st != VF_SUCCESS ? st : VF_ENOMEM;
      } else {
        sweep_cell(m, w, g, &xp, cell / g->ny, cell % g->ny, c);
      }
#pragma omp critical(vf_sweep_progress)
      {
        done++;
        if (progress) progress(done, total, progress_params);
      }
    }
    vf_classify_free(w);
    vf_model_free(m);
  }
  return vf_sweep_status(cells, total);
}

int vf_sweep_status(const vf_sweep_cell *cells, size_t n) {
  int overall = VF_SUCCESS;
  for (size_t k = 0; k < n; k++) {
    int s = cells[k].status;
    if (s != VF_SUCCESS && s != VF_EUNDECIDED) return s;
    if (s == VF_EUNDECIDED) overall = VF_EUNDECIDED;
  }
  return overall;
}
