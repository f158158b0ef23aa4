/* redcell.c -- fixed red-cell-like ellipsoids in shear (vesflow/redcell.h;
 * docs/model.md sections 2 and 4, Keller & Skalak 1982). */
#include "vesflow/redcell.h"

#include <math.h>
#include <stddef.h>

#include "geometry_internal.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#define REDCELL_TOL 1e-15
#define REDCELL_MAXITER 200

int vf_redcell_arc_init(vf_redcell_arc *arc, double vstar) {
  if (!arc || !isfinite(vstar) || vstar < VF_VSTAR_MIN || vstar > VF_VSTAR_MAX)
    return VF_EINVAL;
  int st = vf_family_init(&arc->fam, vstar, REDCELL_TOL, REDCELL_MAXITER);
  if (st) return st;
  if ((st = vf_family_p_oblate_upper(&arc->fam, &arc->p_oblate))) return st;
  /* s^2 = alpha_max - alpha_D (docs/model.md section 2); both ends below
   * alpha_max since p_min is the smallest a2/a1 on the curve */
  double alpha_ob = (1.0 - arc->p_oblate) / (1.0 + arc->p_oblate);
  arc->s_oblate = -sqrt(fmax(arc->fam.alpha_max - alpha_ob, 0.0));
  arc->s_prolate = sqrt(fmax(arc->fam.alpha_max - arc->fam.alpha_prolate, 0.0));
  return VF_SUCCESS;
}

int vf_redcell_arc_axes(const vf_redcell_arc *arc, double s, double axes[3]) {
  if (!arc || !axes || !isfinite(s) || s < arc->s_oblate || s > arc->s_prolate)
    return VF_EDOM;
  axes[0] = 1.0;
  return vf_family_axes(&arc->fam, s, &axes[1], &axes[2]);
}

int vf_redcell_arc_axes_of_q(const vf_redcell_arc *arc, double q, double axes[3]) {
  if (!arc || !axes || !isfinite(q) || q < arc->fam.p_prolate || q > 1.0) return VF_EDOM;
  double lo = 0, hi = 0;
  int st = vf_family_q_roots(&arc->fam, q, &lo, &hi); /* the roots in p, by symmetry */
  if (st) return st;
  axes[0] = 1.0;
  axes[1] = fmin(lo, q); /* lo = q to rounding at the prolate end */
  axes[2] = q;
  return VF_SUCCESS;
}

int vf_redcell_scale_to_volume(double axes[3], double volume) {
  if (!axes || !isfinite(volume) || !(volume > 0)) return VF_EINVAL;
  for (int i = 0; i < 3; i++)
    if (!isfinite(axes[i]) || !(axes[i] > 0)) return VF_EINVAL;
  double now = 4.0 * VF_PI * axes[0] * axes[1] * axes[2] / 3.0;
  double scale = cbrt(volume / now);
  for (int i = 0; i < 3; i++) axes[i] *= scale;
  return VF_SUCCESS;
}

/* Threshold, inclination, frequency and period from B (redcell.h header). */
static void fill_dynamics(double eta_mb, vf_redcell_state *o) {
  double a = o->alpha, r = o->f0 * o->f1; /* r = 2a/(1+a^2): B of a rigid body */
  /* B = 1 <=> D = 1 + f2 (eta_in - 1) + f2 f3 eta_mb = (1 + a)^2 / (2a) */
  o->eta_in_c = 1.0 + (1.0 + a * a) / (2.0 * a * o->f2) - o->f3 * eta_mb;
  o->kt_rigid = 2.0 * VF_PI / sqrt((1.0 - r) * (1.0 + r));
  o->tank_treading = o->B > 1.0;
  o->theta = o->nu_shear = o->kt_flip = 0.0;
  if (o->tank_treading) {
    o->theta = 0.5 * acos(1.0 / o->B);
    o->nu_shear = (o->B - r) / (2.0 * o->f0 * o->B); /* at cos 2 theta = 1/B */
  } else {
    o->kt_flip = 2.0 * VF_PI / sqrt((1.0 - o->B) * (1.0 + o->B));
  }
}

int vf_redcell_eval(const vf_surface_quad *w, const double axes[3],
                    const vf_redcell_visc *v, vf_redcell_state *out) {
  if (!w || !axes || !v || !out) return VF_EINVAL;
  if (!(isfinite(v->eta_in) && v->eta_in >= 0 && isfinite(v->eta_mb) && v->eta_mb >= 0))
    return VF_EINVAL;
  if (v->f3 != VF_F3_DEVIATORIC && v->f3 != VF_F3_FULL) return VF_EINVAL;
  vf_ks_coeffs c;
  int st = vf_ks_coeffs_eval(w, axes[0], axes[1], axes[2], &c);
  if (st) return st;
  double alpha = (axes[0] - axes[1]) / (axes[0] + axes[1]);
  double f3 = v->f3 == VF_F3_FULL ? c.f3full : c.f3dev;
  if (!(alpha > 0)) return VF_EDOM;
  vf_redcell_state o = {alpha, c.f0, c.f1, c.f2, f3, 0, 0, 0, 0, 0, 0, 0};
  if ((st = vf_ks_B(alpha, c.f2, f3, v->eta_in, v->eta_mb, &o.B))) return st;
  fill_dynamics(v->eta_mb, &o);
  *out = o;
  return VF_SUCCESS;
}

int vf_redcell_eta_mb_of_nu(const vf_redcell_state *st, double eta_in,
                            double nu_shear, double *eta_mb) {
  if (!st || !eta_mb || !isfinite(eta_in) || eta_in < 0 || !isfinite(nu_shear))
    return VF_EINVAL;
  double r = st->f0 * st->f1, den = 1.0 - 2.0 * st->f0 * nu_shear;
  if (!(nu_shear > 0) || !(den > 0)) return VF_EDOM;
  double B = r / den; /* nu/K = (B - r)/(2 f0 B) solved for B */
  if (!(B > 1.0)) return VF_EDOM;
  double D = st->f0 / (st->f1 * (B - r)); /* B = r + f0/(f1 D), docs/model.md 4 */
  *eta_mb = (D - 1.0 - st->f2 * (eta_in - 1.0)) / (st->f2 * st->f3);
  return VF_SUCCESS;
}
