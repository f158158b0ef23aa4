/* boundary_internal.h -- shared internals of the boundary module
 * (boundary.c: tracing on the engine's curves, driver;
 * boundary_problem.c: the engine problem; boundary_seed.c: seeds;
 * boundary_classify.c: crossings, classification, special points).  Not a
 * public header: nothing outside src/boundary*.c includes it. */
#ifndef VESFLOW_BOUNDARY_INTERNAL_H
#define VESFLOW_BOUNDARY_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "cont/cont_codim2.h"
#include "cont/cont_curve.h"
#include "cont/cont_problem.h"
#include "vesflow/boundary.h"
#include "vesflow/classify.h"
#include "vesflow/fixed_points.h"
#include "vesflow/problem.h"

#define BD_PI 3.14159265358979323846
#define BD_M 4 /* curve coordinates: s, theta, visc, u = ln shear */
/* Points within this relative distance of a box edge are on it (rounding
 * of the engine's corrector); not a tolerance of any result. */
#define BD_EDGE_SNAP 1e-12
/* Shift in ln shear of the second corrected point bracketing a seed line
 * (polish_seed); any small value: the located point is exact. */
#define BD_SEED_DU 1e-3
#define BD_CROSS_N 6

enum { Y_S = 0, Y_TH = 1, Y_V = 2, Y_U = 3 };

/* Internal tag of a stored point: regular, or the codim-2 event it is. */
enum { TAG_REGULAR = 0, TAG_BT = 1, TAG_CUSP = 2, TAG_GH = 3 };

typedef struct {
  vf_bd_kind kind;
  int line; /* seed line */
  double y[BD_M];
  int traced;
} bd_seed;

/* A located crossing of a traced curve with a seed line (for dedup). */
typedef struct {
  vf_bd_kind kind;
  int line;
  double y[BD_M];
} bd_hit;

/* A special point with its position on the curve(s): pos = i + frac
 * between points i and i + 1. */
typedef struct {
  vf_bd_special sp;
  double pos, pos2;
} bd_special;

/* One sample of the fixed-point manifold of a seed line (seed_method
 * VF_BD_SEED_MANIFOLD): the fixed point at shape s and its viscosity. */
typedef struct {
  double s, th, v, tr, det;
  int ok; /* 0 no fixed point at this s; 1 fixed point with J; 2 fixed
             point at a viscosity outside the model's domain (no J) */
} bd_msample;

struct vf_bd_workspace {
  const vf_shape_table *table;
  vf_params base;
  vf_bd_plane plane;
  vf_param_id vid;
  vf_bd_params par;
  double s_max, u_lo, u_hi;
  vf_model *model;
  vf_fp_workspace *fpw;
  vf_classify_workspace *cw; /* classify_outside only */
  vf_fixed_point fp[VF_FP_MAX_POINTS], fp2[VF_FP_MAX_POINTS];
  vf_problem *prob;      /* the model as an engine problem, ln shear */
  cont_problem wrapped;  /* prob scaled by 1/shear, with the parameter
                            domain visc >= 0 (boundary_problem.c) */
  double p_lo[VF_PROBLEM_NP]; /* wrapped.p_lo: lower parameter bounds */
  cont_curve2 *c2[2];    /* the engine's fold and Hopf curves */
  double *lines; /* u of the seed lines */
  bd_seed *seeds;
  size_t nseeds, cap_seeds, next_seed;
  size_t nseed_failed; /* seeds whose correction onto the curve failed */
  bd_hit *hits;
  size_t nhits, cap_hits;
  vf_bd_curve *curves;
  size_t ncurves;
  vf_bd_point *pts;
  int *tags;
  size_t npts, cap_pts;
  vf_bd_point *dirbuf[2];
  int *dirtag[2];
  size_t ndir[2];
  bd_special *sps;
  size_t nsp;
  bd_msample *ms; /* manifold samples of one seed line */
  size_t nms, cap_ms;
  char msg[256];
};

/* ---- helpers shared by the three files ---------------------------------- */
static inline double vf_bdi_det2(const double J[4]) {
  return J[0] * J[3] - J[1] * J[2];
}

/* Distance of two director angles (mod pi). */
static inline double vf_bdi_theta_dist(double a, double b) {
  double d = fmod(fabs(a - b), BD_PI);
  return fmin(d, BD_PI - d);
}

/* Point i of curve c. */
static inline const vf_bd_point *vf_bdi_cpt(const vf_bd_workspace *w, size_t c,
                                            size_t i) {
  return &w->pts[w->curves[c].first + i];
}

/* Set the plane's viscosity v and the shear exp(u) on the workspace model. */
int vf_bdi_set_vu(vf_bd_workspace *w, double v, double u);
/* The curve's scaled test function (det J / shear^2 or tr J / shear) at x
 * for the model's current parameters. */
int vf_bdi_test_value(vf_bd_workspace *w, vf_bd_kind kind, const double x[2],
                      double *T);
/* All fixed points at (v, exp(u)) (fixed_points.h), count in *n. */
int vf_bdi_find_all(vf_bd_workspace *w, double v, double u, vf_fixed_point *out,
                    size_t *n);
/* Seeds of seed line `line` (boundary.h "Seeds"). */
int vf_bdi_scan_manifold(vf_bd_workspace *w, int line);
int vf_bdi_scan_finder(vf_bd_workspace *w, int line);
/* The engine problem the curves are traced on (boundary_problem.c). */
void vf_bdi_wrap_problem(vf_bd_workspace *w, cont_problem *P);
/* Correct y = (s, theta, visc, u) onto the curve of `kind` by the engine's
 * corrector (cont_curve2_correct, in the hyperplane through y normal to the
 * tangent); *r is the engine's record there.  The engine's stored curve is
 * not touched.  VF_SUCCESS or VF_EFAILED. */
int vf_bdi_correct(vf_bd_workspace *w, vf_bd_kind kind, double *y,
                   cont_curve2_record *r);

#endif
