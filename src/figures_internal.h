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

#endif
