/* boundary_eval.c -- layer 0 of the boundary module (boundary_internal.h):
 * the model at a point (visc, u = ln shear) of the plane. */
#include "boundary_internal.h"

void bd_box_of(const vf_bd_params *par, double s_max, bd_box *box) {
  box->lo[Y_S] = 0.0;
  box->hi[Y_S] = par->s_edge_frac * s_max;
  box->lo[Y_TH] = -INFINITY;
  box->hi[Y_TH] = INFINITY;
  box->lo[Y_U] = log(par->shear_lo);
  box->hi[Y_U] = log(par->shear_hi);
  box->lo[Y_V] = par->visc_lo;
  box->hi[Y_V] = par->visc_hi;
}

int bd_eval_at(bd_eval *e, double v, double u) {
  if (!isfinite(v) || !isfinite(u)) return VF_EDOM;
  int st = vf_model_set_param(e->model, e->vid, v);
  if (st) return st;
  return vf_model_set_param(e->model, VF_PAR_SHEAR, exp(u));
}

int bd_eval_test_value(bd_eval *e, vf_bd_kind kind, const double x[2],
                       double *T) {
  double J[4];
  int st = vf_model_jac(e->model, x, J);
  if (st) return st;
  double g = vf_model_params(e->model)->shear;
  *T = kind == VF_BD_FOLD ? vf_bdi_det2(J) / (g * g) : (J[0] + J[3]) / g;
  return isfinite(*T) ? VF_SUCCESS : VF_EDOM;
}

int bd_eval_find_all(bd_eval *e, double v, double u, vf_fixed_point *out,
                     size_t *n) {
  int st = bd_eval_at(e, v, u);
  if (st) return st;
  st = vf_fp_find(e->fpw, e->model, out, VF_FP_MAX_POINTS, n);
  if (*n > VF_FP_MAX_POINTS) *n = VF_FP_MAX_POINTS;
  return st;
}
