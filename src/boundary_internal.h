/* boundary_internal.h -- the layers of the boundary module
 * (vesflow/boundary.h), each a set of functions with a status that get what
 * they read as arguments and call only the layers below:
 *
 *   0  evaluation   the model at a point of the plane (boundary_eval.c)
 *   1  seeding      codim-1 points on the seed lines (boundary_seed.c)
 *   1  tracing      the engine's two-parameter curves (boundary_trace.c,
 *                   the engine problem in boundary_problem.c)
 *   2  classifying  segments (boundary_classify.c), special points
 *                   (boundary_special.c), the attractor just outside the
 *                   saddle-node boundary and the TS points
 *                   (boundary_outside.c), the exact TS line
 *                   (boundary_tsline.c)
 *   3  results      workspace, driver, accessors (boundary.c)
 *
 * Not a public header: nothing outside src/boundary*.c includes it. */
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
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

#define BD_PI 3.14159265358979323846

/* Curve coordinates y, in the engine's order (cont_curve2: state, then
 * p[ip1] = ln shear, p[ip2] = visc), so a point is handed to the engine as
 * it is. */
enum { Y_S = 0, Y_TH = 1, Y_U = 2, Y_V = 3, BD_M = 4 };

/* ---- constants that are not results' tolerances --------------------------
 * Points within this relative distance of a box edge are on it (rounding
 * of the engine's corrector). */
#define BD_EDGE_SNAP 1e-12
/* A point of a curve within this relative distance in ln shear of a seed
 * line lies on it (rounding; seed dedup only). */
#define BD_LINE_SNAP 1e-12
/* Shift in ln shear of the second corrected point bracketing a seed line
 * (polish_seed); any small value: the located point is exact. */
#define BD_SEED_DU 1e-3
/* Two BT points (the hand-over seed and a located BT point, or the BT of a
 * fold curve and of a Hopf curve) are the same within this relative
 * distance in visc and absolute in ln shear: the engine locates both to
 * ~1e-10. */
#define BD_BT_SAME 1e-6
/* The first manifold sample of a seed line is at s = BD_MANIFOLD_S0 s_max
 * (s = 0 is the prolate end, where the graph starts); refinement stops at
 * intervals narrower than BD_MANIFOLD_DS s_max or BD_MANIFOLD_DEPTH
 * bisections. */
#define BD_MANIFOLD_S0 1e-9
#define BD_MANIFOLD_DS 1e-12
#define BD_MANIFOLD_DEPTH 48
/* Crossing Newton: also accepted when the update is below BD_CROSS_DZ
 * relative to the plane coordinates and the residual below
 * BD_CROSS_RES_FACTOR cross_tol (rounding floor of the differenced
 * Jacobian); two fixed points closer than BD_CROSS_MERGED same_point_tol
 * after it are one (Newton merged them: not a crossing). */
#define BD_CROSS_N 6
#define BD_CROSS_DZ 1e-14
#define BD_CROSS_RES_FACTOR 1e3
#define BD_CROSS_MERGED 1e-3
/* Positions on a curve (index + fraction) closer than BD_POS_EPS are the
 * same cut; a special point at position pos lies on the segment after
 * floor(pos + BD_POS_EPS). */
#define BD_POS_EPS 1e-12
#define BD_POS_FLOOR_EPS 1e-9
/* Capacities.  Seeds: per line and kind, one per sample interval of the
 * initial seed_samples plus an allowance of BD_SEEDS_REFINED for refined
 * intervals; BD_SEEDS_BT more for the BT hand-overs.  A full seed list is
 * VF_ENOMEM of vf_bd_set (hand-overs beyond it are dropped: the curve of
 * the other kind is still seeded on the seed lines).  Seed-line crossings
 * kept for the dedup: BD_HITS_PER_LINE per curve and line (beyond that a
 * seed is traced again, an extra curve, never a missing one). */
#define BD_SEEDS_REFINED 64
#define BD_SEEDS_BT 16
#define BD_HITS_PER_LINE 16

/* Internal tag of a stored point: regular, or the codim-2 event it is. */
enum { TAG_REGULAR = 0, TAG_BT = 1, TAG_CUSP = 2, TAG_GH = 3 };

static inline double vf_bdi_det2(const double J[4]) {
  return J[0] * J[3] - J[1] * J[2];
}

/* Distance of two director angles (mod pi). */
static inline double vf_bdi_theta_dist(double a, double b) {
  double d = fmod(fabs(a - b), BD_PI);
  return fmin(d, BD_PI - d);
}

/* ---- layer 0: evaluation (boundary_eval.c) ------------------------------- */
typedef struct {
  const vf_shape_table *table;
  vf_params base;        /* vstar, f3 and the fixed viscosity */
  vf_bd_plane plane;
  vf_param_id vid;       /* the plane's viscosity */
  double s_max;
  vf_model *model;       /* its parameters are those of the last bd_eval_at */
  vf_fp_workspace *fpw;
} bd_eval;

/* The box of the plane in y: s in [0, s_edge_frac s_max], theta free,
 * ln shear and visc in their ranges. */
typedef struct {
  double lo[BD_M], hi[BD_M];
} bd_box;

void bd_box_of(const vf_bd_params *par, double s_max, bd_box *box);
/* Set the plane's viscosity v and the shear exp(u) on the model. */
int bd_eval_at(bd_eval *e, double v, double u);
/* The curve's test function scaled to be shear-free (det J / shear^2 or
 * tr J / shear) at x, for the model's current parameters. */
int bd_eval_test_value(bd_eval *e, vf_bd_kind kind, const double x[2],
                       double *T);
/* All fixed points at (v, exp(u)) (fixed_points.h) into out
 * (VF_FP_MAX_POINTS entries), count in *n. */
int bd_eval_find_all(bd_eval *e, double v, double u, vf_fixed_point *out,
                     size_t *n);

/* ---- layer 1: seeding (boundary_seed.c) ---------------------------------- */
typedef struct {
  vf_bd_kind kind;
  int line; /* seed line, -1 for a BT hand-over */
  double y[BD_M];
  int traced;
} bd_seed;

typedef struct {
  bd_seed *v;
  size_t n, cap;
} bd_seed_list;

/* One sample of the fixed-point manifold of a seed line: the fixed point
 * at shape s and its viscosity. */
typedef struct {
  double s, th, v, tr, det;
  int ok; /* 0 no fixed point at this s; 1 fixed point with J; 2 fixed
             point at a viscosity outside the model's domain (no J) */
} bd_msample;

typedef struct {
  bd_msample *v;
  size_t n, cap;
} bd_manifold;

/* Append the seeds of seed line `line` at ln shear u (boundary.h "Seeds",
 * par->seed_method) to *out; ms is the manifold's scratch.  VF_ENOMEM when
 * *out is full. */
int bd_seed_line(bd_eval *e, const vf_bd_params *par, int line, double u,
                 bd_manifold *ms, bd_seed_list *out);

/* ---- layer 1: tracing (boundary_trace.c, boundary_problem.c) ------------ */
typedef struct {
  vf_problem *prob;     /* the model as an engine problem, ln shear */
  cont_problem wrapped; /* prob scaled by 1/shear, with the parameter
                           domain visc >= 0 (boundary_problem.c) */
  double p_lo[VF_PROBLEM_NP];
  cont_curve2 *c2[2];   /* the engine's fold and Hopf curves */
  vf_param_id vid;
  bd_box box;
} bd_tracer;

/* The engine problem of the curves (boundary_problem.c) over prob. */
void bd_problem_wrap(vf_problem *prob, vf_param_id vid,
                     double p_lo[VF_PROBLEM_NP], cont_problem *P);

/* VF_SUCCESS, VF_EINVAL or VF_ENOMEM; bd_tracer_free in every case. */
int bd_tracer_init(bd_tracer *t, const vf_shape_table *table,
                   const vf_params *base, vf_param_id vid,
                   const vf_bd_params *par, const bd_box *box);
void bd_tracer_free(bd_tracer *t);
/* Newton-correct y onto the curve of `kind` by the engine's corrector
 * (cont_curve2_correct): fix_k = -1 in the hyperplane through y normal to
 * the tangent, else with y[fix_k] = target.  *r is the engine's record.
 * The engine's stored curve is not touched.  VF_SUCCESS or the engine's
 * failure (vf_status_from_cont). */
int bd_trace_correct(bd_tracer *t, vf_bd_kind kind, double *y, int fix_k,
                     double target, cont_curve2_record *r);
/* The point of the curve through neighbours ya, yb with y[k] = target,
 * corrected with y[k] held from the chord point; ya[k] - target and
 * yb[k] - target must differ in sign (or one be zero). */
int bd_trace_locate(bd_tracer *t, vf_bd_kind kind, const double *ya,
                    const double *yb, int k, double target, double *y,
                    cont_curve2_record *r);

/* The points of one run, and how it ended. */
typedef struct {
  vf_bd_point *pts;
  int *tags;
  size_t n, cap;
} bd_run;

typedef struct {
  int started;      /* 1 if the engine accepted the seed */
  int stop;         /* vf_bd_stop */
  int status;       /* VF_SUCCESS or why the run failed */
  char message[96]; /* failure reason, "" if none */
  vf_failure fail;  /* the engine's failure record (status VF_SUCCESS if
                       none); the last good point is set by the caller */
} bd_end;

/* Trace from seed sd in direction sgn (+1: shear increasing) into *run
 * (without the seed itself if skip_seed), up to the box edge, closure,
 * max points or a failure (*end). */
void bd_trace_run(bd_tracer *t, bd_eval *e, const vf_bd_params *par,
                  const bd_seed *sd, int sgn, int skip_seed, bd_run *run,
                  bd_end *end);

/* ---- the traced curves (boundary.c fills, layer 2 reads / labels) -------- */
typedef struct {
  vf_bd_curve *v;
  size_t n, cap;
  vf_bd_point *pts; /* every curve's points, curve c from v[c].first */
  int *tags;        /* TAG_* of each point */
  size_t npts, cap_pts;
} bd_curves;

static inline vf_bd_point *bd_pt(const bd_curves *cs, size_t c, size_t i) {
  return &cs->pts[cs->v[c].first + i];
}
static inline int bd_tag(const bd_curves *cs, size_t c, size_t i) {
  return cs->tags[cs->v[c].first + i];
}

/* ---- layer 2: special points (boundary_special.c) ------------------------ */
/* A special point with its position on the curve(s): pos = i + frac
 * between points i and i + 1. */
typedef struct {
  vf_bd_special sp;
  double pos, pos2;
} bd_special;

typedef struct {
  bd_special *v;
  size_t n, cap;
} bd_specials;

/* VF_ENOMEM when full. */
int bd_specials_add(bd_specials *out, const bd_special *s);
/* BT, cusp and GH points of the curves (a BT point on a fold and a Hopf
 * curve listed once). */
int bd_find_codim2(const bd_curves *cs, bd_specials *out);
/* Crossings at different fixed points (boundary.h "Crossings"). */
int bd_find_crossings(bd_eval *e, const vf_bd_params *par,
                      const bd_curves *cs, bd_specials *out);
/* boundary_switch of every special point (after classification). */
void bd_mark_switches(const bd_curves *cs, bd_specials *sps);
/* The two ends of every curve, with the curve's status there. */
int bd_find_ends(const bd_curves *cs, bd_specials *out);
/* vf_bd_point.special: the last special point (not a crossing or an end)
 * at each point, else -1. */
void bd_mark_points(bd_curves *cs, const bd_specials *sps);

/* ---- layer 2: classification (boundary_classify.c) ----------------------- */
/* n_other_stable, boundary, bistable_edge of the bifurcating fixed point
 * (s, theta) of a curve of `kind` at (visc, shear) (boundary.h). */
int bd_classify_point(bd_eval *e, double own_tol, vf_bd_kind kind,
                      double visc, double shear, double s, double theta,
                      vf_bd_point *pt);
/* Split every curve at the special points and classify its segments;
 * cuts is scratch of 2 sps->cap + 2 entries.  On failure msg says where. */
int bd_classify_curves(bd_eval *e, const vf_bd_params *par, bd_curves *cs,
                       const bd_specials *sps, double *cuts, char *msg,
                       size_t msglen);

/* ---- layer 2: outside the saddle-node boundary (boundary_outside.c) ------ */
typedef struct {
  bd_eval *e;
  bd_tracer *t;              /* corrects the bisection points onto folds */
  vf_classify_workspace *cw; /* direct integration, on e->model */
  const vf_bd_params *par;
} bd_outside;

/* outside of every boundary fold point and the TS points. */
int bd_classify_outside(const bd_outside *o, bd_curves *cs,
                        bd_specials *sps);

/* ---- layer 2: the exact TS line (boundary_tsline.c) ---------------------- */
/* The seed scan of the line, as `vesflow tsline`: BD_TS_SEED_VISC
 * viscosities from the right edge, BD_TS_SEED_SHEAR shears each
 * (vf_tsc_seed). */
#define BD_TS_SEED_VISC 41
#define BD_TS_SEED_SHEAR 40

typedef struct {
  vf_tsc_workspace *tw; /* on the evaluation layer's model */
  vf_tsc_curve *curve;
  const vf_bd_params *par;
  vf_param_id vid;
  double s_max;
} bd_tsline;

/* The box and steps of the line's tracer for the plane (tsconnect.h). */
void bd_tsline_params(const vf_bd_params *par, vf_param_id vid,
                      vf_tsc_curve_params *cp);
/* The continued tumbling-to-swinging line (tsconnect.h: the exact
 * connection) appended to *cs as a curve of kind VF_BD_TSLINE, its end
 * records in fail[curve].  VF_SUCCESS also when the box holds no line (no
 * curve then); VF_ENOMEM if the curve store is full (msg). */
int bd_add_tsline(const bd_tsline *ts, bd_curves *cs, vf_failure (*fail)[2],
                  char *msg, size_t msglen);

#endif
