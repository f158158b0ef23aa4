/* test_sweep.c -- sweeps (sweep.h): grid coordinates, the cells against
 * direct classifications (Fig. 1b points and a tank-treading point), every
 * cell against the fixed-point finder (tank-treading exactly where a stable
 * fixed point exists, at that point, unless coexistence is reported), the
 * progress callback, bit-identical results for 1, 2 and 3 threads, bad
 * grids. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"
#include "vesflow/sweep.h"

typedef struct { size_t calls, last, total; int monotone; } progress_log;

static void on_progress(size_t done, size_t total, void *params) {
  progress_log *p = params;
  if (done != p->last + 1) p->monotone = 0;
  p->last = done;
  p->total = total;
  p->calls++;
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  vf_params base;
  vf_params_default(&base);
  base.eta_in = 1.0;
  vf_sweep_grid g;
  vf_sweep_grid_default(&g);
  g.x_param = VF_PAR_ETA_MB;
  g.x_min = 0.5;
  g.x_max = 4.1;
  g.nx = 4; /* 0.5, 1.7, 2.9, 4.1 */
  g.y_min = 1.8;
  g.y_max = 10.0;
  g.ny = 3;
  g.log_y = 1;
  g.n_ic = 2;
  check_true(&T, vf_sweep_grid_check(&g, NULL, 0) == VF_SUCCESS,
             "grid passes its check");
  check_close(&T, vf_sweep_x(&g, 2), 2.9, 1e-15, 0, "x[2] = 2.9");
  check_close(&T, vf_sweep_y(&g, 1), sqrt(1.8 * 10.0), 1e-14, 0,
              "log grid: middle shear is the geometric mean");
  check_close(&T, vf_sweep_y(&g, 2), 10.0, 1e-14, 0, "log grid: last = max");
  size_t n = g.nx * g.ny;
  vf_sweep_cell *c[3];
  progress_log pl = {0, 0, 0, 1};
  for (int k = 0; k < 3; k++) {
    c[k] = calloc(n, sizeof **c);
    g.n_threads = k + 1;
    st = vf_sweep_run(t, &base, &g, NULL, c[k], k == 0 ? on_progress : NULL,
                      &pl);
    check_true(&T, st == VF_SUCCESS, "sweep with %d thread(s): %s", k + 1,
               vf_strerror(st));
  }
  check_true(&T, pl.calls == n && pl.total == n && pl.monotone,
             "progress called once per cell, counting 1..%zu", n);
  check_true(&T, memcmp(c[0], c[1], n * sizeof **c) == 0,
             "1 and 2 threads: bit-identical cells");
  check_true(&T, memcmp(c[0], c[2], n * sizeof **c) == 0,
             "1 and 3 threads: bit-identical cells");
  /* cells against the direct classification */
  vf_params p = base;
  p.eta_mb = 2.9;
  p.shear = 1.8;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  vf_coexist_params xp;
  vf_coexist_params_default(&xp);
  xp.n_ic = 2;
  const size_t check_cells[3][2] = {{2, 0}, {2, 2}, {0, 0}};
  const int want[3] = {VF_ATTR_TUMBLING, VF_ATTR_SWINGING_SMOOTH,
                       VF_ATTR_TANK_TREADING};
  for (int k = 0; k < 3; k++) {
    size_t i = check_cells[k][0], j = check_cells[k][1];
    const vf_sweep_cell *cell = &c[0][i * g.ny + j];
    vf_coexist_result r;
    vf_model_set_param(m, VF_PAR_ETA_MB, vf_sweep_x(&g, i));
    vf_model_set_param(m, VF_PAR_SHEAR, vf_sweep_y(&g, j));
    vf_coexist(w, &xp, &r);
    check_true(&T, cell->attr.kind == want[k] &&
                       cell->attr.kind == r.attr[r.primary].kind &&
                       cell->attr.period == r.attr[r.primary].period &&
                       cell->attr.alpha_min == r.attr[r.primary].alpha_min &&
                       cell->n_distinct == r.n_distinct,
               "cell (eta_mb %.2f, shear %.4g) = direct coexistence run: %s",
               cell->x, cell->shear, vf_attractor_name(cell->attr.kind));
  }
  /* every cell against the fixed-point finder (fixed_points.h) */
  vf_fp_workspace *fw = vf_fp_alloc(NULL);
  int agree = 0;
  for (size_t k = 0; k < n; k++) {
    const vf_sweep_cell *cell = &c[0][k];
    vf_fixed_point fp[VF_FP_MAX_POINTS];
    size_t nf = 0, ns = 0, match = 0;
    vf_model_set_param(m, VF_PAR_ETA_MB, cell->x);
    vf_model_set_param(m, VF_PAR_SHEAR, cell->shear);
    vf_fp_find(fw, m, fp, VF_FP_MAX_POINTS, &nf);
    for (size_t i = 0; i < nf && i < VF_FP_MAX_POINTS; i++) {
      if (!fp[i].stable) continue;
      ns++;
      if (fabs(fp[i].alpha - cell->attr.alpha_min) < 1e-9 &&
          fabs(fp[i].theta - cell->attr.theta_min) < 1e-9)
        match = 1;
    }
    int tt = cell->attr.kind == VF_ATTR_TANK_TREADING;
    if ((tt && match) || (!tt && ns == 0) || cell->bistable) agree++;
    else
      printf("# cell eta_mb %.3g shear %.4g: %s but %zu stable fixed points\n",
             cell->x, cell->shear, vf_attractor_name(cell->attr.kind), ns);
  }
  check_true(&T, agree == (int)n, "all %zu cells: tank-treading exactly "
             "where (and at) a stable fixed point of the finder", n);
  vf_fp_free(fw);
  /* bad grids */
  vf_sweep_grid b = g;
  b.nx = 0;
  check_true(&T, vf_sweep_run(t, &base, &b, NULL, c[0], NULL, NULL) ==
                     VF_EINVAL, "nx = 0: EINVAL");
  b = g;
  b.y_min = 0.0;
  check_true(&T, vf_sweep_grid_check(&b, NULL, 0) == VF_EINVAL,
             "shear_min = 0: EINVAL");
  b = g;
  b.x_param = VF_PAR_SHEAR;
  check_true(&T, vf_sweep_grid_check(&b, NULL, 0) == VF_EINVAL,
             "x = shear: EINVAL");
  b = g;
  b.x_max = NAN;
  check_true(&T, vf_sweep_grid_check(&b, NULL, 0) == VF_EINVAL,
             "x_max = NaN: EINVAL");
  vf_params bp = base;
  bp.vstar = 0.9; /* not the table's V* */
  check_true(&T, vf_sweep_run(t, &bp, &g, NULL, c[0], NULL, NULL) != VF_SUCCESS,
             "V* different from the table's: refused");
  for (int k = 0; k < 3; k++) free(c[k]);
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
