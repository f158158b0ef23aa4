/* tests/vf/test_figures_slow.c -- the trends of the paper's Fig. 4 in the
 * phase-diagram driver (vf_pd_compute, figures.h) at reduced resolution:
 *   - gamma_os (the smallest shear of the swinging region) decreases with
 *     V* and the swinging region, which begins at the tank-treading
 *     boundary, shifts to higher viscosity with V*;
 *   - gamma_os increases monotonically with the viscosity;
 *   - the increase is much less pronounced for eta_mb* than for eta_in*;
 *   - every table is free of NaN.
 * Label "slow" (about half a minute of CPU). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "fig_table_check.h"
#include "vesflow/figures.h"
#include "vesflow/status.h"

typedef struct {
  double shear_min, shear_max, visc_min, visc_max;
  double bd_shear_min, bd_visc; /* tank-treading boundary at its lowest shear */
  size_t n_line;
  int monotone, finite;
} line_stats;

/* The tumbling-to-swinging line of one V* in one plane. */
static int line_of(double vstar, vf_bd_plane plane, line_stats *ls) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(vstar, NULL, &st);
  if (!tab) return st;
  vf_pd_params p;
  vf_pd_params_default(&p);
  p.plane = plane;
  if (plane == VF_BD_PLANE_ETA_MB) {
    p.fixed_visc = 1.0;
    p.visc_lo = 0.0;
  }
  p.n_visc = 5;
  p.scan_shear = 7;
  p.refine_rounds = 1;
  p.n_threads = 2;
  vf_fig_table *t = NULL;
  int next = 0;
  char msg[256];
  st = vf_pd_compute(tab, &p, 0, &next, &t, NULL, msg, sizeof msg);
  *ls = (line_stats){INFINITY, 0, INFINITY, 0, INFINITY, 0, 0, 1, 1};
  double prev = 0;
  for (size_t i = 0; st == VF_SUCCESS && i < vf_fig_table_nrow(t); i++) {
    for (size_t j = 0; j < vf_fig_table_ncol(t); j++)
      ls->finite &= isfinite(vf_fig_table_get(t, i, j)) != 0;
    if (col(t, i, "line") == 1 && col(t, i, "shear") < ls->bd_shear_min) {
      ls->bd_shear_min = col(t, i, "shear");
      ls->bd_visc = col(t, i, "visc");
    }
    if (col(t, i, "line") != 2) continue;
    double g = col(t, i, "shear"), v = col(t, i, "visc");
    ls->n_line++;
    ls->monotone &= g >= prev;
    prev = g;
    ls->shear_min = fmin(ls->shear_min, g);
    ls->shear_max = fmax(ls->shear_max, g);
    ls->visc_min = fmin(ls->visc_min, v);
    ls->visc_max = fmax(ls->visc_max, v);
  }
  vf_fig_table_free(t);
  vf_shape_table_free(tab);
  return st;
}

int main(void) {
  check_tally T = {0, 0};
  static const double vs[3] = {0.78, 0.85, 0.9};
  line_stats mb[3], in90;
  for (int k = 0; k < 3; k++) {
    int st = line_of(vs[k], VF_BD_PLANE_ETA_MB, &mb[k]);
    check_true(&T, st == VF_SUCCESS && mb[k].n_line >= 3,
               "eta-mb plane, V* %g: %zu line points", vs[k], mb[k].n_line);
    check_true(&T, mb[k].finite, "eta-mb plane, V* %g: no NaN", vs[k]);
    check_true(&T, mb[k].monotone,
               "eta-mb plane, V* %g: gamma_os increases with eta_mb*", vs[k]);
  }
  for (int k = 0; k + 1 < 3; k++) {
    check_true(&T, mb[k].shear_min > mb[k + 1].shear_min,
               "gamma_os decreases with V*: %.4g (V* %g) > %.4g (V* %g)",
               mb[k].shear_min, vs[k], mb[k + 1].shear_min, vs[k + 1]);
    /* the swinging region begins at the tank-treading boundary */
    check_true(&T, mb[k].bd_visc < mb[k + 1].bd_visc,
               "swinging shifts to higher eta_mb* with V* (boundary at "
               "shear 0.1): %.4g < %.4g", mb[k].bd_visc, mb[k + 1].bd_visc);
  }
  int st = line_of(0.9, VF_BD_PLANE_ETA_IN, &in90);
  check_true(&T, st == VF_SUCCESS && in90.n_line >= 3 && in90.monotone,
             "eta-in plane, V* 0.9: %zu line points, monotone", in90.n_line);
  /* growth rate of ln(gamma_os) per unit viscosity along the line */
  double rate_mb = log(mb[2].shear_max / mb[2].shear_min) /
                   (mb[2].visc_max - mb[2].visc_min);
  double rate_in = log(in90.shear_max / in90.shear_min) /
                   (in90.visc_max - in90.visc_min);
  check_true(&T, rate_in > 10 * rate_mb,
             "V* 0.9: gamma_os rises much faster with eta_in* (%.3g per unit) "
             "than with eta_mb* (%.3g)", rate_in, rate_mb);
  return check_done(&T);
}
