/* vesflow/shape_table.h -- the fixed-V* shape family tabulated in the
 * regular coordinate s (docs/model.md sections 2-4).
 *
 * Coordinate.  With a1 = 1, p = a2/a1, q = a3/a1 the family is the lower
 * root q_lo(p) of V*(1, p, q) = V* (docs/model.md section 2).  The regular
 * coordinate is
 *     s = sqrt(alpha_max - alpha_D),   s in [0, s_max],  s_max = sqrt(alpha_max)
 * s = 0 is the fold alpha_D = alpha_max (where the two roots merge), s = s_max
 * the oblate end alpha_D = 0.  q is an analytic function of s through the
 * fold; its continuation to s < 0 is the UPPER root q_hi of the same alpha_D
 * (alpha_D = alpha_max - s^2 is even in s).  The table covers the whole
 * interval [-s_max, s_max], so s in [-s_max, 0) is a genuine, accurately
 * tabulated shape (same alpha_D, thicker along the vorticity axis), not an
 * extrapolation: a step that overshoots alpha_max lands on a smooth
 * continuation of the family.
 *
 * Representation.  Chebyshev interpolants (nodes of the first kind) of
 * F/kappa, q, f2, f3 (deviatoric) and f3 (full) in s on [-s_hi, s_hi],
 * s_hi = sqrt(1.25) s_max, i.e. continued past the oblate end to alpha_D =
 * -alpha_max/4 (a1 and a2 swapped), so that both physical ends are interior
 * points of the interpolation interval; plus the derivative series dF/ds,
 * d2F/ds2, df2/ds, df3/ds.  Every series is evaluated by Clenshaw's
 * recurrence; an evaluation allocates nothing.  The node count is chosen
 * automatically (trailing coefficients below 1e-14 relative; 48 nodes at
 * V* = 0.78, 40 at 0.85 and 0.9).
 *
 * Accuracy (tests/vf/test_shape_table.c, against direct quadrature at
 * V* = 0.5 (VF_VSTAR_MIN), 0.78 and 0.9): F, f2, f3 to 1e-10 relative (observed ~1e-12);
 * F' = dF/dalpha and P F' to 1e-10 relative/absolute on [0, alpha_max]
 * wherever alpha_max - alpha > 1e-5.  Closer to the fold F' ~ 1/s is
 * conditioned by the double-precision position of the fold itself (relative
 * error ~1e-16/(alpha_max - alpha) in any double computation); P F' stays
 * accurate to 1e-10 absolute there (tested down to s = 1e-4 s_max) and is 0
 * at alpha_max.  Known gap: towards the upper limit (V* 0.97 .. 0.995, not
 * in the test) F' misses 1e-10 relative near the fold: at V* 0.995 by
 * ~2.5e-10 where alpha_max - alpha is 1e-4 .. 1e-3 alpha_max and ~9e-10 at
 * 1e-5 alpha_max; F, P F', f2, f3 still meet it.  Below V* = 0.5 (not accepted) the adaptive surface rule resolves the
 * samples, but F' at the oblate end of the upper root and q at the fold
 * miss the test's 1e-10 / 1e-13 by small factors (V* 0.45, 0.4).
 *
 * Ownership and threads.  A table is immutable after vf_shape_table_alloc()
 * and may be shared read-only by any number of models and threads. */
#ifndef VESFLOW_SHAPE_TABLE_H
#define VESFLOW_SHAPE_TABLE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Build parameters (see vf_table_params_default for the defaults). */
typedef struct {
  size_t nodes;        /* Chebyshev nodes on [-s_hi, s_hi] (series degree
                          nodes - 1), even, in [8, 512]; or 0 (default) =
                          automatic: the first of 32, 40, 48, 64, 80, 96, 128
                          whose F series tail is below tail_tol */
  double tail_tol;     /* automatic degree target, relative; default 1e-14 */
  size_t quad_u;       /* Gauss-Legendre points in cos u on [0, 1] for the
                          surface integrals (docs/model.md section 3), [8, 512];
                          default 96 */
  size_t quad_v;       /* midpoint points in v on [0, pi/2] (equivalent to the
                          periodic trapezoid rule), [8, 512]; default 96 */
  double root_tol;     /* relative tolerance of the fold and root solves;
                          in [1e-16, 1e-6]; default 1e-15 */
  size_t root_maxiter; /* iteration cap of each 1-D root solve; default 200 */
  double quad_tol;     /* adaptive order of the quad_u x quad_v rule (last
                          member, added later): quad_u, quad_v are raised
                          by factors 1.5 until one more raise changes F, q,
                          f2, f3 at both ends of the interpolation interval
                          (the most deformed shapes sampled) by at most
                          quad_tol relative (absolute below 1); the order
                          used is vf_shape_table_quad().  In [0, 1e-6],
                          0 = use quad_u x quad_v as given; default 1e-13 */
} vf_table_params;

/* Largest surface-rule order in either direction (vf_table_params). */
#define VF_TABLE_QUAD_MAX 512

/* The range of reduced volumes V* the toolkit accepts (one source of truth:
 * vf_shape_table_alloc, vf_params_check and the CLI's --vstar use these two
 * numbers).  tests/vf/test_shape_table.c checks the accuracy stated above at
 * the lower limit; for the upper one see "Known gap" above. */
#define VF_VSTAR_MIN 0.5
#define VF_VSTAR_MAX 0.995

/* Fill *tp with the documented defaults above. */
void vf_table_params_default(vf_table_params *tp);

typedef struct vf_shape_table vf_shape_table;

/* Build the table for reduced volume vstar in [VF_VSTAR_MIN, VF_VSTAR_MAX].
 * tp may be NULL (defaults).  Returns NULL and *status = VF_EINVAL (bad
 * vstar / tp), VF_ENOMEM, VF_EMAXITER (a root solve failed) or VF_EFAILED
 * (automatic degree: no order up to 128 reached tail_tol; or the adaptive
 * quadrature order passed VF_TABLE_QUAD_MAX); *status =
 * VF_SUCCESS on success.  status may be NULL. */
vf_shape_table *vf_shape_table_alloc(double vstar, const vf_table_params *tp,
                                     int *status);
void vf_shape_table_free(vf_shape_table *t);

/* Accessors (all cheap). */
double vf_shape_table_vstar(const vf_shape_table *t);
double vf_shape_table_alpha_max(const vf_shape_table *t); /* (1-p_min)/(1+p_min) */
double vf_shape_table_p_min(const vf_shape_table *t);     /* a2/a1 at the fold */
double vf_shape_table_q_fold(const vf_shape_table *t);    /* a3/a1 at the fold */
double vf_shape_table_s_max(const vf_shape_table *t);     /* sqrt(alpha_max) */
/* The prolate member a2 = a3 (bending-energy minimum): its alpha_D and s. */
double vf_shape_table_alpha_prolate(const vf_shape_table *t);
double vf_shape_table_s_prolate(const vf_shape_table *t);
size_t vf_shape_table_nodes(const vf_shape_table *t);
/* Estimated truncation error of the F series: max |c_k| over the last four
 * Chebyshev coefficients, relative to |c_0|. */
double vf_shape_table_tail(const vf_shape_table *t);
/* The surface rule (points in u and v) the samples were computed with. */
void vf_shape_table_quad(const vf_shape_table *t, size_t *nu, size_t *nv);

/* Every shape quantity at one point of the family. */
typedef struct {
  double s;          /* the regular coordinate */
  double alpha;      /* alpha_D = alpha_max - s^2 */
  double p, q;       /* axes a1 = 1, a2 = p, a3 = q */
  double F;          /* bending energy F / kappa (sphere: 8 pi) */
  double dF_ds;      /* dF/ds along the family */
  double d2F_ds2;    /* d2F/ds2 */
  double dF_dalpha;  /* F' = dF/dalpha_D = -(dF/ds)/(2 s); +inf or -inf at
                        s = 0 (the only non-finite member, documented) */
  double P;          /* P = 1 - (alpha/alpha_max)^2 = s^2 (alpha_max+alpha)/alpha_max^2 */
  double PdF;        /* P * F' = -s (alpha_max + alpha) dF/ds / (2 alpha_max^2),
                        finite everywhere, 0 at s = 0 */
  double f0, f1;     /* Keller-Skalak f0, f1 (closed forms in alpha) */
  double f2, df2_ds;
  double f3dev, df3dev_ds;   /* f3, deviatoric reading */
  double f3full, df3full_ds; /* f3, full reading */
} vf_shape_point;

/* Evaluate everything at s in [-s_max, s_max].  VF_EDOM for s outside or
 * not finite (*out untouched), VF_SUCCESS otherwise. */
int vf_shape_table_eval(const vf_shape_table *t, double s, vf_shape_point *out);

/* Same at alpha_D in [0, alpha_max] on the physical (lower-root) branch,
 * s = sqrt(alpha_max - alpha) >= 0.  VF_EDOM outside. */
int vf_shape_table_eval_alpha(const vf_shape_table *t, double alpha,
                              vf_shape_point *out);

/* The hot-path subset used by the vector field: dF/ds, f2, f3 of the given
 * reading (full != 0 selects the full reading) and, if deriv != NULL,
 * deriv[0..2] = d2F/ds2, df2/ds, df3/ds.  No domain check (callers check);
 * s must lie in [-s_max, s_max]. */
void vf_shape_table_eval_fast(const vf_shape_table *t, double s, int full,
                              double val[3], double deriv[3]);

#ifdef __cplusplus
}
#endif
#endif
