/* vesflow/qs_cycles.h -- tumbling and swinging cycles of the qs-cubic level
 * in the complex amplitude, and the tumbling-to-swinging line where the
 * cycle passes through the oblate pole (docs/model_levels.md "qs-cubic" and
 * "Is the alpha_D = 0 reset needed?"; README "qs-cubic's tumbling-to-swinging
 * line").
 *
 * Chart.  z = x + i y = (alpha / alpha_max) e^{2 i theta}: the level's
 * Eqs. (2)-(5) (docs/model_levels.md, the scaled pair: a = 1/Lambda and S
 * from vf_model_qs_scaled, beta = S shear the bending rate) read, with
 * q = x^2 + y^2 and g(q) = (4q - 3) sqrt(1 - q),
 *     dx/dt = shear (y - a x y) - beta g x,
 *     dy/dt = shear (a (1 - y^2) - x) - beta g y,
 * (the problem's field is this over the shear: strain time, so the engine's
 * period is in strain units and depends on (Lambda, S) only; every period
 * reported here is in reduced time), smooth on the open disc q < 1 and
 * through z = 0 (alpha_D = 0), where the
 * (s, theta) chart of model.h is singular.  Tumbling: the cycle encircles
 * z = 0 (theta rotates by pi per period); swinging: it does not.
 *
 * Problem.  cont_problem with x = (x, y), p = (eta_in*, shear); analytic
 * Jacobian, parameter derivatives by the engine's finite differences;
 * eta_mb*, V*, f3 and the friction of the parameters given at _alloc.  A
 * state with q >= 1 or a parameter outside eta_in* >= 0, shear > 0 is a
 * recoverable failure (1).
 *
 * Event.  The signed distance of the orbit from z = 0,
 *     d = (z* x f(z*)) / |f(z*)|,
 * z* the orbit point closest to 0 (root of z . f(z) = 0 along the orbit,
 * Newton from the closest node): |d| = |z*|, d < 0 when the clockwise
 * cycle encircles 0 (tumbling), d > 0 when it does not (swinging), smooth
 * through d = 0 where the cycle passes through the pole: the
 * codimension-one event of the line.  It is located on a shear branch (the
 * engine's UZ) and continued in (eta_in*, shear) by the engine's
 * two-parameter event mode (cont_po_branch_alloc2).
 *
 * Ownership: the workspace owns its model and engine workspaces and borrows
 * the shape table (it must outlive it).  One thread per workspace. */
#ifndef VESFLOW_QS_CYCLES_H
#define VESFLOW_QS_CYCLES_H

#include <stddef.h>

#include "cont/cont_po_branch.h"
#include "vesflow/model.h"
#include "vesflow/shape_table.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { VF_QSC_ETA_IN = 0, VF_QSC_SHEAR = 1 }; /* parameter indices */

/* Defaults (vf_qsc_params_default):
 *   po       cont_po_params_default with ntst 80, ncol 5;
 *   branch   cont_po_branch_params_default with curve.h0 = 0.01,
 *            curve.hmax = 0.05, curve.max_points = 400, no LPC/PD/NS
 *            detection, adapt_every 5;
 *   t_transient_strain  300 (strain units integrated before a start orbit);
 *   closest_tol 1e-14 (Newton step in s ending the closest-point search). */
typedef struct {
  cont_po_params po;
  cont_po_branch_params branch;
  double t_transient_strain;
  double closest_tol;
} vf_qsc_params;

void vf_qsc_params_default(vf_qsc_params *par);

typedef struct vf_qsc vf_qsc;

/* p: V*, eta_mb*, f3, friction (level forced to qs-cubic; eta_in*, shear
 * are the problem's parameters).  NULL and *status (may be NULL) =
 * VF_EINVAL / VF_ENOMEM on failure. */
vf_qsc *vf_qsc_alloc(const vf_shape_table *table, const vf_params *p,
                     const vf_qsc_params *par, int *status);
void vf_qsc_free(vf_qsc *w);

const cont_problem *vf_qsc_problem(const vf_qsc *w);
cont_po *vf_qsc_po(const vf_qsc *w); /* the collocation workspace */

/* The field at (x, y) and p = (eta_in*, shear): f[2] (0, or 1 outside). */
int vf_qsc_field(vf_qsc *w, const double z[2], const double p[2], double f[2]);

/* Signed distance of orbit o from z = 0 (see Event) and, if non-NULL, the
 * closest point zc[2].  0, or > 0 if the closest point is not found. */
int vf_qsc_signed_distance(vf_qsc *w, const cont_po_orbit *o, double *d,
                           double zc[2]);
/* The same as an engine event (g[0] = d; user = the workspace). */
int vf_qsc_event(const cont_po_orbit *o, double *g, void *user);

/* One cycle by collocation at (eta_in*, shear): the attractor integrated
 * from z0 over t_transient_strain / shear, one return to the section
 * through its end point, then cont_po_solve.  The orbit stays in
 * vf_qsc_po(w).  T the period, mu the nontrivial multiplier, d the signed
 * distance, winding the rotations of theta by pi per period (1 tumbling,
 * 0 swinging).  Any output pointer may be NULL. */
typedef struct {
  double T, mu, d;
  int winding;
} vf_qsc_cycle;
int vf_qsc_solve(vf_qsc *w, double eta_in, double shear, const double z0[2],
                 vf_qsc_cycle *out);

/* Winding of an orbit around z = 0 (rotations of theta by pi, >= 0). */
int vf_qsc_winding(const cont_po_orbit *o);

/* (eta_in*, shear) of the scaled pair (Lambda, S) of docs/model_levels.md
 * (Lambda is linear in eta_in* at fixed eta_mb*, S shear does not depend
 * on the shear).  VF_EINVAL if no eta_in* >= 0 has this Lambda. */
int vf_qsc_from_scaled(vf_qsc *w, double Lambda, double S, double *eta_in, double *shear);

/* The transition in shear at fixed eta_in*: the cycle of vf_qsc_solve at
 * shear_from (from z0) continued towards shear_to until the event d = 0
 * (UZ).  *shear_ts the located shear; the orbit there stays in
 * vf_qsc_po(w).  VF_EFAILED if the branch ends without the event. */
int vf_qsc_locate(vf_qsc *w, double eta_in, double shear_from,
                  double shear_to, const double z0[2], double *shear_ts);

/* The line d = 0 in (eta_in*, shear) from the orbit on the event in
 * vf_qsc_po(w) (after vf_qsc_locate), eta_in* increasing (dir > 0) or
 * decreasing, inside [eta_lo, eta_hi] x [shear_lo, shear_hi]:
 * set / iterate / test (VF_CONTINUE), rows read by vf_qsc_line_row. */
int vf_qsc_line_set(vf_qsc *w, double dir, const double eta_box[2],
                    const double shear_box[2]);
int vf_qsc_line_iterate(vf_qsc *w);
int vf_qsc_line_test(const vf_qsc *w);
int vf_qsc_line_run(vf_qsc *w);
size_t vf_qsc_line_nrows(const vf_qsc *w);
/* Row i: eta_in*, shear, period. */
int vf_qsc_line_row(const vf_qsc *w, size_t i, double *eta_in, double *shear,
                    double *T);
/* Why the line stopped (cont_po_branch_stop_name of the engine). */
const char *vf_qsc_line_stop(const vf_qsc *w);

#ifdef __cplusplus
}
#endif
#endif
