/* bench/bench_figures.c -- wall time of the figure drivers (figures.h) with
 * the settings of `vesflow phase-diagram` (default) and `vesflow paper`:
 * the default phase diagram (3 V*, eta-in plane), the Fig. 4a plane, and
 * Figs 2 and 3.  Threads: OMP_NUM_THREADS (scripts/bench sets 1).
 *   bench_figures           everything (minutes on one core)
 *   bench_figures --quick   the default phase diagram only */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "vesflow/figures.h"
#include "vesflow/status.h"

static double wall(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static const double vstars[3] = {0.78, 0.85, 0.9};

/* The phase diagram of the three V* in one plane, as the command does. */
static int bench_pd(const char *what, vf_bd_plane plane, size_t n_visc,
                    size_t scan, int rounds) {
  double t0 = wall();
  vf_fig_table *t = NULL;
  int series = 0, st = VF_SUCCESS;
  size_t fails = 0;
  for (int k = 0; k < 3 && st == VF_SUCCESS; k++) {
    vf_shape_table *tab = vf_shape_table_alloc(vstars[k], NULL, &st);
    vf_pd_params p;
    vf_pd_params_default(&p);
    p.plane = plane;
    if (plane == VF_BD_PLANE_ETA_MB) {
      p.fixed_visc = 1.0;
      p.visc_lo = 0.0;
    }
    p.n_visc = n_visc;
    p.scan_shear = scan;
    p.refine_rounds = rounds;
    size_t nf = 0;
    char msg[256];
    if (tab) st = vf_pd_compute(tab, &p, series, &series, &t, &nf, msg, sizeof msg);
    fails += nf;
    vf_shape_table_free(tab);
  }
  printf("%-44s %8.2f s  %5zu rows  %zu failed samples  status %d\n", what,
         wall() - t0, vf_fig_table_nrow(t), fails, st);
  vf_fig_table_free(t);
  return st;
}

static int bench_fig2(double eta_mb) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, &st);
  vf_fig2_params p;
  vf_fig2_params_default(&p);
  p.eta_mb = eta_mb;
  vf_fig_table *t = NULL;
  char msg[256];
  double t0 = wall();
  if (tab) st = vf_fig2_compute(tab, &p, &t, msg, sizeof msg);
  printf("Fig. 2, eta_mb %-4g (%zu shears, %zu-member ensembles) %8.2f s  status %d\n",
         eta_mb, p.n_shear, p.noise_runs, wall() - t0, st);
  vf_fig_table_free(t);
  vf_shape_table_free(tab);
  return st;
}

static int bench_fig3(void) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.9, NULL, &st);
  vf_fig3_params p;
  vf_fig3_params_default(&p);
  vf_fig_table *t = NULL;
  size_t nund = 0;
  char msg[256];
  double t0 = wall();
  if (tab) st = vf_fig3_compute(tab, &p, &t, &nund, msg, sizeof msg);
  printf("Fig. 3 (%zu shears x %d initial conditions)        %8.2f s  status %d\n",
         p.n_shear, p.n_ic, wall() - t0, st);
  vf_fig_table_free(t);
  vf_shape_table_free(tab);
  return st;
}

int main(int argc, char **argv) {
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  int bad = 0;
  /* `vesflow phase-diagram` defaults (cmd_phase_diagram.c) */
  bad |= bench_pd("default phase diagram (eta-in, 3 V*)", VF_BD_PLANE_ETA_IN,
                  8, 10, 2) != VF_SUCCESS;
  if (!quick) {
    /* `vesflow paper` settings (cmd_paper.c) */
    bad |= bench_pd("paper Fig. 4b (eta-in, 3 V*)", VF_BD_PLANE_ETA_IN, 10,
                    13, 3) != VF_SUCCESS;
    bad |= bench_pd("paper Fig. 4a (eta-mb, 3 V*)", VF_BD_PLANE_ETA_MB, 10,
                    13, 3) != VF_SUCCESS;
    bad |= bench_fig2(2.9) != VF_SUCCESS;
    bad |= bench_fig2(4.1) != VF_SUCCESS;
    bad |= bench_fig3() != VF_SUCCESS;
  }
  return bad;
}
