/* vesflow/figures.h -- the drivers that produce the tables of the paper's
 * figures (Noguchi & Gompper 2007, Figs 2-4; Fig. 1b is `vesflow fig1b`)
 * from the library: classification (classify.h), noise ensembles
 * (noise.h), trajectories (dynamics.h), tank-treading boundaries
 * (boundary.h) and the shape table (shape_table.h).  The CLI only writes
 * and plots what these return (docs/model.md section 6).
 *
 * Tables.  Every driver fills a vf_fig_table: named columns of doubles,
 * one row per point, all values finite (a driver never stores NaN or inf;
 * integer quantities such as state codes are stored exactly as doubles).
 * Column names are static strings documented per driver below.
 *
 * Shear grids are logarithmic (the paper's axes): point j of n in
 * [lo, hi] is lo (hi/lo)^(j/(n-1)), n = 1 gives lo.
 *
 * Threads.  Drivers with an n_threads field parallelise over independent
 * points with OpenMP (each thread owns its model and workspaces; the shape
 * table is shared read-only); every point is computed independently, so
 * tables are bit-identical for any thread count.  0 = the OpenMP default.
 * No driver keeps global or static mutable state. */
#ifndef VESFLOW_FIGURES_H
#define VESFLOW_FIGURES_H

#include <stddef.h>

#include "vesflow/boundary.h"
#include "vesflow/classify.h"
#include "vesflow/model.h"
#include "vesflow/noise.h" /* vf_noise_split */
#include "vesflow/tsconnect.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- tables */

typedef struct vf_fig_table vf_fig_table;

/* A table of ncol columns named names[0..ncol-1] (the strings are borrowed:
 * they must outlive the table; drivers pass string literals).  NULL on
 * ncol = 0 or out of memory. */
vf_fig_table *vf_fig_table_alloc(size_t ncol, const char *const *names);
void vf_fig_table_free(vf_fig_table *t);

/* Append one row of ncol values (copied; the storage grows geometrically).
 * VF_EDOM if a value is not finite (nothing appended), VF_ENOMEM. */
int vf_fig_table_append(vf_fig_table *t, const double *row);

size_t vf_fig_table_ncol(const vf_fig_table *t);
size_t vf_fig_table_nrow(const vf_fig_table *t);
const char *vf_fig_table_name(const vf_fig_table *t, size_t col);
/* Column index of a name, or -1. */
long vf_fig_table_col(const vf_fig_table *t, const char *name);
/* Row i (ncol values) or NULL if out of range. */
const double *vf_fig_table_row(const vf_fig_table *t, size_t i);
/* Value (i, col); NaN if out of range (the only NaN a table ever yields). */
double vf_fig_table_get(const vf_fig_table *t, size_t i, size_t col);

/* Point j of a logarithmic grid of n points on [lo, hi] (0 < lo <= hi). */
double vf_fig_log_grid(double lo, double hi, size_t j, size_t n);

/* --------------------------------------------- Fig. 2: f_tum / f_KS */

/* Fig. 2 of the paper: the tumbling frequency normalised by the
 * Keller-Skalak frequency f_KS = shear sqrt(1 - B^2)/(2 pi), B of the
 * prolate rest shape (docs/model.md section 5), against shear, at one
 * (V*, eta_in*, eta_mb*).  Three estimates per shear:
 *   exact  the noise-free flow, adaptive integration, attractor from
 *          classify.h (initial condition 0: prolate rest shape at pi/4);
 *          tumble_frequency (0 when the attractor swings);
 *   rk4    the paper's noise-free method: fixed-step RK4 with step rk4_h
 *          and the reset rule applied when a step reaches alpha_D = 0
 *          (dynamics.h), from the prolate rest shape at pi/4; frequency
 *          = (N - 1)/(t_N - t_1) from the N first passages of theta below
 *          the successive levels pi/2 + L pi in the window (net rotation:
 *          an upward reset jump must be made up before the next level
 *          counts; exact for a periodic orbit), N / window if N < 2;
 *   noise  an ensemble of stochastic Heun runs (noise.h vf_noise_ensemble;
 *          dynamics.h, the paper's noisy RK2) with kT = shear / kT_ratio (the paper: gamma_dot eta0
 *          R_S^3 / k_B T = 36.8), from the rest shape at pi/4; member
 *          frequency N / window with N the net first passages as for rk4
 *          (unbiased for a stationary rotation, unlike (N-1)/(t_N - t_1),
 *          which diverges when two passages fall close together); member
 *          i starts its window (i/n) of a half-turn period (1/f_exact, or
 *          1/f_KS if the flow swings) after the transient, so the window
 *          phases are stratified over one period (unbiased also when the
 *          noise is too weak to decorrelate the members); mean and
 *          standard error of the mean over the members.
 * Windows are given in strain units (shear * t) and divided by the shear,
 * so every shear sees the same number of turns.  Seeds: at shear point j
 * member i of the ensemble uses base_seed + j * noise_runs + i (recorded
 * per row as seed_first). */
typedef struct {
  double vstar, eta_in, eta_mb; /* default 0.78, 1, 2.9 */
  double shear_lo, shear_hi;    /* > 0; default 0.2 .. 10 */
  size_t n_shear;               /* >= 1; default 16 */
  double rk4_h;                 /* RK4 step (reduced time); default 1e-3 */
  double rk4_strain_transient;  /* default 40 */
  double rk4_strain_measure;    /* default 200 */
  size_t noise_runs;            /* >= 2; default 32 */
  unsigned long base_seed;      /* default 20070323 */
  double noise_dt;              /* Heun step; default 1e-3 */
  double noise_strain_transient;/* default 10 */
  double noise_strain_measure;  /* default 100 */
  double kT_ratio;              /* shear / kT; default 36.8 */
  int with_noise;               /* 0: skip the ensembles (columns 0); 1 */
  int reset_rule;               /* dynamics.h vf_reset_rule of the rk4 and
                                   noise runs; default VF_RESET_NEAREST (the
                                   exact flow's limit); VF_RESET_PAPER = the
                                   paper's literal upward jump */
  int n_threads;                /* default 0 */
  const vf_noise_split *noise_split; /* the ensembles' members over
                                   processes (noise.h); default NULL */
} vf_fig2_params;

void vf_fig2_params_default(vf_fig2_params *p);
/* VF_SUCCESS or VF_EINVAL with the reason in msg. */
int vf_fig2_params_check(const vf_fig2_params *p, char *msg, size_t len);

/* Columns: shear, B_rest, f_KS, state_exact (vf_attractor_kind), f_exact,
 * ratio_exact, f_rk4, ratio_rk4, resets_rk4 (resets per unit time in the
 * window), kT, n_runs, seed_first, f_noise, f_noise_se, ratio_noise,
 * ratio_noise_se, resets_noise (mean resets per member in the window),
 * f_cycle, ratio_cycle, cycle: the noise-free line from the tumbling cycle
 * branch (vesflow/cycles.h) continued from shear_lo with a row located on
 * every grid shear (f_cycle = 1/period); cycle = 0 (and f_cycle 0) where
 * the branch does not reach (past its end at alpha_D -> 0); f_exact is
 * the integration's check of it.
 * The ensemble members are distributed over n_threads (each independent,
 * reduced in member order: identical output for any thread count).
 * VF_EDOM when B_rest >= 1 at these viscosities (the rest shape
 * tank-treads: f_KS undefined).  *out is allocated here (caller frees);
 * on failure *out is NULL and msg says why. */
int vf_fig2_compute(const vf_shape_table *table, const vf_fig2_params *p,
                    vf_fig_table **out, char *msg, size_t len);

/* ---------------------------------------------- Fig. 3: amplitudes */

/* Fig. 3: oscillation amplitudes of alpha_D and theta against shear at
 * one (V*, eta_in*, eta_mb*) (paper: 0.9, 6, 0).  At each shear the
 * attractors from every initial condition of classify.h's coexistence set
 * are classified; one row per DISTINCT attractor (so a bistable shear has
 * two rows).  Amplitudes are half the peak-to-peak ranges over one
 * converged period: alpha_amp = (alpha_max - alpha_min)/2, theta_amp =
 * (theta_max - theta_min)/2 (tumbling: pi/2, theta rotates). */
typedef struct {
  double vstar, eta_in, eta_mb; /* default 0.9, 6, 0 */
  double shear_lo, shear_hi;    /* default 0.1 .. 100 */
  size_t n_shear;               /* default 40 */
  int n_ic;                     /* initial conditions, 1..VF_COEXIST_NIC;
                                   default VF_COEXIST_NIC */
  int n_threads;
} vf_fig3_params;

void vf_fig3_params_default(vf_fig3_params *p);
int vf_fig3_params_check(const vf_fig3_params *p, char *msg, size_t len);

/* Columns: shear, state (vf_attractor_kind), ic (initial condition it came
 * from), n_distinct, alpha_min, alpha_max, alpha_amp, theta_min,
 * theta_max, theta_amp, frequency, resets_per_period, then from the cycle
 * branches (vesflow/cycles.h: tumbling from shear_lo, swinging from every
 * Hopf point, rows located on every grid shear) alpha_amp_cycle,
 * theta_amp_cycle, frequency_cycle of the cycle of the row's kind with the
 * nearest period, and cycle = 1 (0 and zeros where no branch reaches that
 * shear or the row is not a smooth cycle); the classified values are the
 * integration's check of them.  Rows sorted by
 * shear, then ic.  A shear at which a classification is undecided keeps
 * its decided rows and is counted in *n_undecided (may be NULL). */
int vf_fig3_compute(const vf_shape_table *table, const vf_fig3_params *p,
                    vf_fig_table **out, size_t *n_undecided, char *msg,
                    size_t len);

/* The inset of Fig. 3: F(alpha_D)/(8 pi kappa) of the fixed-V* ellipsoid
 * family (docs/model.md section 3) on npts points alpha_D = alpha_max k/(npts-1)
 * for each of the nv reduced volumes.  Columns: vstar, alpha_D, F_8pi,
 * alpha_rel (alpha_D / alpha_max). */
int vf_fig3_inset(const double *vstar, size_t nv, size_t npts,
                  vf_fig_table **out, char *msg, size_t len);

/* The same landscape on the state space of model level `level`
 * (docs/model_levels.md), same columns: the ellipsoid's is vf_fig3_inset;
 * qs-cubic: F = 8 pi + 6 Delta_S - C3 Delta_S^(3/2) sin 3chi on the
 * constraint circle, alpha = alpha_max,L cos chi, alpha_max,L the
 * circle's end (larger than the ellipsoid's), on the same relative grid.
 * Other levels: VF_EINVAL with vf_fig_level_energy_why's reason in msg. */
int vf_fig_level_energy(vf_model_level level, const double *vstar, size_t nv,
                        size_t npts, vf_fig_table **out, char *msg, size_t len);
/* NULL if vf_fig_level_energy draws level `level`, else why not (static). */
const char *vf_fig_level_energy_why(vf_model_level level);

/* ------------------------------------- Fig. 4: dynamic phase diagram */

/* The dynamic phase diagram of one V* in one plane (paper Fig. 4), as
 * rows of one table (line = what a row belongs to):
 *   line 1  the tank-treading boundary: the points of the fold and Hopf
 *           curves of boundary.h that bound the tank-treading region
 *           (boundary = 1), one series per contiguous run of such points.
 *   line 2  the tumbling-to-swinging line of the exact flow: the
 *           heteroclinic connection of tsconnect.h continued in the plane
 *           (vf_tsc_seed with tsc_seed_visc x tsc_seed_scan samples, then
 *           vf_tsc_curve_run in both directions with the curve params
 *           tsc; the defaults are those of `vesflow tsline`, so the two
 *           give the same points).  One series ordered by increasing
 *           viscosity; it ends on the box edge or on the tank-treading
 *           boundary (tsconnect.h: its last point is the end located on
 *           the saddle-node curve, vf_tsc_curve_end).
 *   line 3  the reset-level reading of the same line (tsconnect.h,
 *           alpha_reset > 0: an orbit reaching alpha_D = alpha_reset counts
 *           as swinging, the paper's reset rule at a finite resolution),
 *           continued the same way; absent when alpha_reset = 0.
 *   line 4  the bistable windows: closed polygons (first row repeated
 *           last) of the region where two or more stable tank-treading
 *           states coexist.  Its shear extent is that of the curve
 *           segments of boundary.h with bistable_edge = 1; on
 *           window_shears shears across it the viscosity line is cut at
 *           every fold and Hopf curve it crosses, the stable fixed points
 *           are counted (fixed_points.h) inside each piece, and each edge of
 *           a piece with two or more is bisected on that count to
 *           window_tol (relative), so the edges lie on the curves.
 *   line 5  (with_bisection = 1) the bisection check of line 2 by direct
 *           integration (classify.h): at n_visc viscosity samples (refined
 *           in up to refine_rounds rounds where neighbours differ by more
 *           than refine_dln in ln shear or only one has a point) vf_tsline
 *           bisects in shear, its bracket from a scan of scan_shear
 *           log-spaced shears (vf_tsline_bracket); on those shears a
 *           bisection in viscosity starts just right of the tank-treading
 *           boundary.  Both to ts.rel_tol, each point re-classified under
 *           ts.tight_factor tighter tolerances.
 * plane, fixed viscosity and ranges as boundary.h (the paper: eta-mb
 * plane at eta_in* = 1, eta-in plane at eta_mb* = 0). */
typedef struct {
  vf_bd_plane plane;      /* default VF_BD_PLANE_ETA_IN */
  double fixed_visc;      /* the other viscosity; default 0 (eta_mb* for
                             the eta-in plane; use 1 = eta_in* for eta-mb) */
  double visc_lo, visc_hi;/* default 1 .. 10 */
  double shear_lo, shear_hi; /* default 0.1 .. 100 */
  size_t n_visc;          /* line 5: initial samples, >= 2; default 10 */
  size_t scan_shear;      /* line 5: coarse scan points, >= 2; default 13 */
  int refine_rounds;      /* line 5: default 3 */
  double refine_dln;      /* line 5: default 0.35 */
  vf_tsline_params ts;    /* line 5: classify.h defaults */
  int n_threads;          /* default 0 */
  vf_f3_reading f3;       /* default VF_F3_DEVIATORIC */
  vf_tsc_curve_params tsc;/* lines 2, 3: tsconnect.h defaults; which, the
                             box and alpha_reset are set from the fields
                             here */
  int tsc_seed_visc;      /* lines 2, 3: seed samples; default 41 */
  int tsc_seed_scan;      /* lines 2, 3: seed shear scan; default 40 */
  double alpha_reset;     /* line 3: the reading's level, in [0, 1e-2];
                             default 1e-7; 0 = no line 3 */
  double reading_dln;     /* line 3: a point differs from the exact line
                             when |ln(shear / ref_shear)| > this; 1e-3 */
  size_t window_shears;   /* line 4: shears per window, >= 2; default 41 */
  double window_tol;      /* line 4: edge bisection, relative; 1e-10 */
  int with_bisection;     /* 1: compute line 5; default 0 */
  vf_model_level level;   /* model level (model.h, docs/model_levels.md);
                             default VF_MODEL_ELLIPSOID.  Lines 2, 3, 5
                             exist for the ellipsoid only
                             (vf_tsc_level_has_connection, tsconnect.h) */
  vf_friction friction;   /* default VF_FRICTION_KS */
  double alpha_fixed;     /* fixed-shape level: the frozen alpha_D, 0 (the
                             rest prolate, default) or in (0, alpha_max) */
} vf_pd_params;

void vf_pd_params_default(vf_pd_params *p);
int vf_pd_params_check(const vf_pd_params *p, char *msg, size_t len);

/* The qs-harmonic level's tank-treading limit A1 = alpha_max
 * (docs/model_levels.md) as the viscosity of the plane at which it lies:
 * *visc = (30/alpha_max - 32)/23 - (the other friction terms), by
 * vf_model_visc_for_B at the circle's end.  It does not depend on the
 * shear.  VF_EDOM when the plane's viscosity does not enter A1 (the
 * eta-mb plane with VF_FRICTION_KS) or no viscosity >= 0 reaches it. */
int vf_pd_harmonic_limit(const vf_shape_table *table, const vf_pd_params *p,
                         double *visc);

/* Append the rows of one V* to *out (allocated on the first call when
 * *out is NULL; pass the same table for several V*, which then share the
 * columns).  series_base: the series numbers of this call start there;
 * *series_next receives the next free one.  Columns: vstar, line (above),
 * series, visc, shear, label, flag, ref_shear:
 *   line 1: label = vf_bd_label, flag = the boundary.h curve index;
 *           qs-harmonic: its closed-form limit (vf_pd_harmonic_limit), two
 *           rows at shear_lo and shear_hi, label 0, flag -1 (the tracer
 *           does not enter the circle's end, where the limit lies);
 *   line 2: flag 3 (continued); label = the tsconnect.h stop reason
 *           (VF_TSC_STOP_*) on the two end rows, 0 between;
 *   line 3: label as line 2; flag 1 where the reading differs from the
 *           exact line (above), 0 where it does not or ref_shear is 0;
 *   line 4: label = the number of stable fixed points inside, flag = the
 *           window's index;
 *   line 5: label = the swinging kind next to the point, flag = 1
 *           bisection in shear (vf_tsline), 2 in viscosity;
 *   ref_shear (lines 3 and 5): the exact line's shear at the row's
 *           viscosity (vf_tsc_locate at that viscosity, bracketed from line
 *           2), 0 where the exact line has no point there; 0 on lines 1, 2, 4.
 *           For line-5 points bisected in viscosity (flag 2) it measures
 *           their viscosity error times the line's slope, which is large
 *           where the line is nearly vertical (eta_in plane).
 * Lines 2, 3 and 5 only where vf_tsc_level_has_connection(p->level)
 * (tsconnect.h); lines 1 and 4 on every level, computed on the level's
 * model.
 * Rows of one series are in curve order (line 1), increasing viscosity
 * (lines 2, 3, 5) or around the polygon (line 4).  *n_failed (may be
 * NULL) counts samples of line 5 whose bisection failed (the first reason
 * goes to msg; the others are still computed).  Returns VF_SUCCESS, VF_EINVAL, or the failure of the
 * boundary tracer or of the continuation of lines 2, 3 (the rows computed
 * before it are kept). */
int vf_pd_compute(const vf_shape_table *table, const vf_pd_params *p,
                  int series_base, int *series_next, vf_fig_table **out,
                  size_t *n_failed, char *msg, size_t len);

/* ------------------------------------- single points (README checks) */

/* The attractors at given parameter points (e.g. the Kantsler-Steinberg
 * observations quoted by the paper): points[k] gives V*, eta_in*, eta_mb*,
 * shear and f3 (kT is ignored: noise-free); each is classified from every
 * initial condition of classify.h's coexistence set.  Columns: vstar,
 * eta_in, eta_mb, shear, state (of the primary initial condition),
 * n_distinct, alpha_min, alpha_max, theta_min, theta_max, frequency,
 * tumble_frequency, B_rest (B of the level's rest shape, vf_model_alpha_rest:
 * Keller-Skalak's of the prolate on the ellipsoid; < 1 means the frozen
 * shape would tumble).  The points' model levels are used (VF_EINVAL for
 * qs-harmonic: no rest shape).  Shape tables are built per point. */
int vf_fig_states(const vf_params *points, size_t n, vf_fig_table **out,
                  char *msg, size_t len);

/* The fixed-shape threshold of the rest shape: the eta_in* at which B of
 * the prolate rest shape equals 1 at the given eta_mb* (docs/model.md section 6:
 * 3.978, 4.535, 5.269 for V* 0.78, 0.85, 0.90 at eta_mb* = 0), by
 * bisection on [1, 100] to 1e-12.  VF_EDOM when there is no sign change. */
int vf_fig_threshold_eta_in(const vf_shape_table *table, double eta_mb,
                            vf_f3_reading f3, double *eta_in_c);

#ifdef __cplusplus
}
#endif
#endif
