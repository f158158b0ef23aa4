/* figures_internal.h -- private to the figure drivers (figures.h): the
 * argument checks and the model point they share. */
#ifndef VESFLOW_FIGURES_INTERNAL_H
#define VESFLOW_FIGURES_INTERNAL_H

#include <stddef.h>

#include "vesflow/figures.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Write the printf-formatted reason into msg (when msg and len allow) and
 * return st. */
int vf__fig_fail(char *msg, size_t len, int st, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* The default model parameters at (V*, eta_in*, eta_mb*, shear). */
void vf__fig_point_params(double vstar, double eta_in, double eta_mb,
                          double shear, vf_params *mp);

/* VF_SUCCESS or VF_EINVAL with the reason in msg: the model point
 * (vf_params_check), a logarithmic shear grid (0 < lo <= hi <= 1e6,
 * 1 .. 1e5 points), a thread count (0 .. 1024). */
int vf__fig_check_model_point(double vstar, double eta_in, double eta_mb,
                              char *msg, size_t len);
int vf__fig_check_shear_grid(double lo, double hi, size_t n, char *msg,
                             size_t len);
int vf__fig_check_threads(int n, char *msg, size_t len);

/* ---- the phase diagram (figures_phase*.c) ---- */

/* A point of the bisection check (line 5 of vf_pd_compute). */
typedef struct {
  double visc, shear;
  int kind;   /* the swinging kind next to the line */
  int method; /* 1: bisection in shear (vf_tsline), 2: in viscosity */
} vf__pd_bpoint;

/* The bisection check of the tumbling-to-swinging line at the model point
 * base (figures_phase_bisect.c): verified points sorted by viscosity in
 * *pts (caller frees), their number in *np.  The search in viscosity
 * starts right of the tank-treading boundary given by the line-1 rows of t
 * from row `first`.  *n_failed and msg as vf_pd_compute. */
int vf__pd_bisect_points(const vf_shape_table *table, const vf_params *base,
                         const vf_pd_params *p, const vf_fig_table *t,
                         size_t first, vf__pd_bpoint **pts, size_t *np,
                         size_t *n_failed, char *msg, size_t len);

/* One edge of a bistable window at one shear. */
typedef struct {
  double shear, lo, hi; /* the viscosity interval [lo, hi] */
  int n_stable;         /* stable fixed points inside */
} vf__pd_interval;

/* The bistable windows (figures_phase_window.c) of the boundary
 * workspace's curves: appends line-4 rows (closed polygons, one series
 * each) to t; *series advanced.  base: the model point. */
int vf__pd_window_rows(const vf_shape_table *table, const vf_params *base,
                       const vf_pd_params *p, const vf_bd_workspace *bd,
                       vf_fig_table *t, int *series, char *msg, size_t len);

/* Columns of the phase-diagram table (figures.h vf_pd_compute). */
enum { VF__PD_NCOL = 8 };

#endif
