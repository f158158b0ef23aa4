/* bench/bench_models.c -- the tank-treading boundary of each model level
 * (docs/model_levels.md) against the ellipsoid's, in one run.
 *
 * For V* 0.78, 0.9, 0.95 in the eta-in plane (eta_mb* = 0, default box of
 * vf_bd_params_plane_default, as `vesflow boundary` and `vesflow compare`),
 * the median wall time of vf_bd_run of each level over BENCH_REPEATS runs,
 * the number of curve points and the ratio to the ellipsoid measured in the
 * same run.  The shape table is built once per V*, outside the timing.
 * Also the raw field: the median time of 10^6 vf_model_rhs + vf_model_jac
 * evaluations per level (ratio to the ellipsoid).
 * Usage: bench_models [--quick] (one repeat). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench_timing.h"
#include "vesflow/boundary.h"
#include "vesflow/model.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#define BENCH_REPEATS 5
#define NLEVELS 4

static double boundary_time(const vf_shape_table *table, const vf_params *p, size_t *points,
                            int *status) {
  vf_bd_params bp;
  vf_bd_params_plane_default(&bp, VF_BD_PLANE_ETA_IN);
  vf_bd_workspace *w = vf_bd_alloc(table, p, VF_BD_PLANE_ETA_IN, &bp, status, NULL, 0);
  if (!w) return NAN;
  double t0 = bench_now();
  *status = vf_bd_run(w);
  double t = bench_now() - t0;
  *points = 0;
  for (size_t c = 0; c < vf_bd_ncurves(w); c++) *points += vf_bd_get_curve(w, c)->npoints;
  vf_bd_free(w);
  return t;
}

/* Seconds for 10^6 rhs + jac evaluations on a grid of states. */
static double field_time(const vf_shape_table *table, const vf_params *p, double *sink) {
  vf_model *m = vf_model_alloc(table, p, NULL);
  double sm = vf_model_s_max(m), acc = 0, t0 = bench_now();
  for (int i = 0; i < 1000; i++)
    for (int k = 0; k < 1000; k++) {
      double y[2] = {sm * (0.001 + 0.997 * i / 1000.0), -1.5 + 3.0 * k / 1000.0}, f[2], J[4];
      vf_model_rhs(m, y, f);
      vf_model_jac(m, y, J);
      acc += f[0] + J[3];
    }
  double t = bench_now() - t0;
  *sink += acc;
  vf_model_free(m);
  return t;
}

int main(int argc, char **argv) {
  int repeats = (argc > 1 && strcmp(argv[1], "--quick") == 0) ? 1 : BENCH_REPEATS;
  const double vstars[] = {0.78, 0.9, 0.95};
  double sink = 0;
  printf("# bench_models: vf_bd_run (eta-in plane, default box) per level, median of %d runs, "
         "one thread; field = 1e6 rhs+jac; ratios to the ellipsoid of the same run\n", repeats);
  printf("# vstar\tmodel\tstatus\tpoints\tboundary_s\tratio\tfield_s\tfield_ratio\n");
  for (size_t k = 0; k < sizeof vstars / sizeof vstars[0]; k++) {
    vf_shape_table *table = vf_shape_table_alloc(vstars[k], NULL, NULL);
    double base_b = NAN, base_f = NAN;
    for (int lv = 0; lv < NLEVELS; lv++) {
      vf_params p;
      vf_params_default(&p);
      p.vstar = vstars[k];
      p.level = (vf_model_level)lv;
      double tb[BENCH_MAX_REPEATS], tf[BENCH_MAX_REPEATS];
      size_t points = 0;
      int st = VF_SUCCESS;
      for (int r = 0; r < repeats; r++) {
        tb[r] = boundary_time(table, &p, &points, &st);
        tf[r] = field_time(table, &p, &sink);
      }
      double b = bench_median(tb, repeats), f = bench_median(tf, repeats);
      if (lv == 0) { base_b = b; base_f = f; }
      printf("%.2f\t%s\t%d\t%zu\t%.4f\t%.2f\t%.4f\t%.2f\n", vstars[k], vf_model_level_name(p.level),
             st, points, b, b / base_b, f, f / base_f);
    }
    vf_shape_table_free(table);
  }
  fprintf(stderr, "# (checksum %g)\n", sink);
  return 0;
}
