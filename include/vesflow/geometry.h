/* vesflow/geometry.h -- ellipsoid geometry and the fixed-V* shape family
 * (docs/model.md sections 1-2).
 *
 * Axes a1, a2, a3 are semi-axes (any length unit; every reduced quantity is
 * scale-free).  a1 >= a2 lie in the shear plane, a3 along the vorticity. */
#ifndef VESFLOW_GEOMETRY_H
#define VESFLOW_GEOMETRY_H

#ifdef __cplusplus
extern "C" {
#endif

/* Carlson's symmetric integral R_G(x, y, z) for x, y, z >= 0 finite, at most
 * one of them zero (built from GSL's R_F and R_D, docs/model.md section 1, with
 * the median argument in the z slot so that every term is non-negative).
 * VF_EINVAL (and *rg untouched) otherwise. */
int vf_carlson_rg(double x, double y, double z, double *rg);

/* All the geometry of one ellipsoid (docs/model.md section 1). */
typedef struct {
  double volume;  /* V = 4 pi a1 a2 a3 / 3 */
  double area;    /* S = 4 pi a1 a2 a3 R_G(a1^-2, a2^-2, a3^-2) */
  double r_v;     /* (3V / 4 pi)^(1/3) */
  double r_s;     /* (S / 4 pi)^(1/2) */
  double vstar;   /* (R_V / R_S)^3, in (0, 1] */
  double delta_s; /* S / R_V^2 - 4 pi >= 0 */
  double alpha_d; /* (a1 - a2) / (a1 + a2) (negative if a2 > a1) */
} vf_ellipsoid;

/* Axes must be finite, positive, with min/max >= 1e-8 (VF_EINVAL else). */
int vf_ellipsoid_eval(double a1, double a2, double a3, vf_ellipsoid *g);

/* Derivatives of ln V* with respect to p and q at (1, p, q), analytic
 * (dR_G/dz = (R_F - z R_D / 3) / 4).  Used by the fold solve and tests. */
int vf_vstar_log_grad(double p, double q, double *dlnv_dp, double *dlnv_dq);

/* The fixed-V* family of docs/model.md section 2, a1 = 1, a2 = p, a3 = q. */
typedef struct {
  double vstar;     /* the reduced volume */
  double p_min;     /* fold: where the two roots q of V*(1,p,q) = V* merge */
  double q_fold;    /* q at the fold */
  double alpha_max; /* (1 - p_min) / (1 + p_min) */
  double s_max;     /* sqrt(alpha_max) */
  double p_prolate; /* the prolate member a2 = a3 = p_prolate */
  double alpha_prolate;
  double tol;       /* relative tolerance of every root solve */
  int maxiter;      /* iteration cap of every 1-D root solve */
} vf_family;

/* Solve the fold equations (V* = vstar and dV*(1,p,q)/dq = 0) to relative tol
 * (1e-15 is attainable) and the prolate member.  vstar in [0.3, 0.995],
 * tol in [1e-16, 1e-6], maxiter >= 10.  VF_EINVAL / VF_EMAXITER. */
int vf_family_init(vf_family *fam, double vstar, double tol, int maxiter);

/* Axes (p, q) of the member at regular coordinate s in [-s_max, s_max]:
 * alpha = alpha_max - s^2, p = (1-alpha)/(1+alpha), q the lower root for
 * s > 0, the upper root for s < 0, q_fold at s = 0 (docs/model.md section 2).
 * Near s = 0 the root is ill-conditioned: |error in q| ~ 1e-16 / |s|. */
int vf_family_axes(const vf_family *fam, double s, double *p, double *q);

/* Inverse map alpha_D in [0, alpha_max] -> axes (1, p, q) on the lower
 * branch.  VF_EDOM outside. */
int vf_family_axes_of_alpha(const vf_family *fam, double alpha, double axes[3]);

/* Both roots q_lo(p) <= q_hi(p) of V*(1, p, q) = V* at p in [p_min, 1]
 * (docs/model.md section 2): q_lo is the model's family, q_hi the upper root
 * (red-cell-like for q in [q_fold, 1], a1 >= a3 >= a2).  They merge at
 * p_min (both q_fold there) like q - q_fold ~ +-sqrt(p - p_min), so near p_min
 * q is ill-conditioned in p: prefer vf_family_axes with s < 0 there.
 * VF_EDOM for p outside [p_min, 1]. */
int vf_family_q_roots(const vf_family *fam, double p, double *q_lo, double *q_hi);

/* dq/dp along either root at a point (1, p, q) of the curve V* = const:
 * -(dlnV/dp)/(dlnV/dq) with lnV = ln V*(1, p, q), analytic.  VF_EDOM at the
 * fold (dlnV/dq = 0,
 * where dq/dp is infinite; dq/ds is finite there). */
int vf_family_dq_dp(double p, double q, double *dq_dp);

/* The member with a3 = a1 on the upper root: V*(1, p, 1) = V*, i.e. the
 * oblate spheroid whose symmetry axis lies along the shear gradient (the
 * same body as the lower root's oblate end (1, 1, p) turned by pi/2).
 * Its regular coordinate is s = -sqrt(alpha_max - (1-p)/(1+p)). */
int vf_family_p_oblate_upper(const vf_family *fam, double *p);

#ifdef __cplusplus
}
#endif
#endif
