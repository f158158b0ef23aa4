/* tsconnect_internal.h -- the legs of the defining function G of
 * tsconnect.h, shared by tsconnect.c (G from W^u(S+)) and tsconnect_end.c
 * (G_f from the centre manifold of a saddle-node equilibrium).  Not
 * installed. */
#ifndef VESFLOW_TSCONNECT_INTERNAL_H
#define VESFLOW_TSCONNECT_INTERNAL_H

#include "vesflow/tsconnect.h"

/* The per-evaluation constants at the model's current parameters and the
 * local expansion; VF_EINVAL for shear <= 0. */
int vf__tsc_prepare(vf_tsc_workspace *w, vf_tsc_local *loc);
/* theta_s: W^s(S-) backward from alpha_start to alpha_sec (after prepare). */
int vf__tsc_incoming(vf_tsc_workspace *w, const vf_tsc_local *loc,
                     vf_tsc_eval_info *info);
/* From y = (s, theta) forward in the regular field to the first descending
 * crossing of alpha_sec, giving up after cap_strain strain units: y ends
 * there, info->theta_u is set and the time added to info->t_return.  VF_SUCCESS; VF_EUNDECIDED
 * with info->G = +-pi/2 by the side decided (tsconnect.h, vf_tsc_eval). */
int vf__tsc_return(vf_tsc_workspace *w, double y[2], double cap_strain,
                   vf_tsc_eval_info *info);
/* From y = (s, theta) forward in the regular field, unchecked, until it is
 * radius away from e (y ends there; info->t_return and nsteps grow);
 * VF_EUNDECIDED if not within cap_strain. */
int vf__tsc_leave(vf_tsc_workspace *w, const double e[2], double radius,
                  double cap_strain, double y[2], vf_tsc_eval_info *info);
/* G = theta_u - theta_s - j pi, j = round((theta_u - theta_s) / pi). */
void vf__tsc_finish(vf_tsc_eval_info *info);

#endif
