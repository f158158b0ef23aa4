/* vesflow/cycles.h -- the vesicle's periodic motions (swinging and
 * tumbling cycles) continued in one parameter (shear, eta_in* or eta_mb*)
 * as periodic orbits of the engine (cont/cont_po_branch.h: collocation,
 * Floquet multipliers, LPC / PD located), with the period, the nontrivial
 * Floquet multiplier, the alpha_D and theta ranges and the winding of every
 * cycle, and the end of a branch at the tumbling-to-swinging connection
 * (vesflow/tsconnect.h).  docs/model.md sections 5-6.
 *
 * Cycles.  The field is the model's problem (vesflow/problem.h: x = (s,
 * theta), s = sqrt(alpha_max - alpha_D)) in the time unit 1/shear
 * (per_shear = 1, so the engine's period is in strain units; every
 * reported period is T_engine / shear, in units of tau = eta0 R_S^3/kappa).
 *   swinging  theta bounded, alpha_D > 0: a closed orbit (shift 0), born at
 *             a Hopf point of the tank-treading branches; the Hopf points in
 *             [from, to] are those of vesflow/continue.h (vf_continue) and
 *             every one starts a branch (cont_po_branch_set_hopf);
 *             Where [from, to] holds no Hopf point (swinging cycles born
 *             at the connection, e.g. V* 0.9, eta_in* 6), the branch starts
 *             from the integrated swinging orbit as a tumbling one does;
 *   tumbling  theta decreases by pi per period: an angle-variable orbit,
 *             closed with the shift theta(T) = theta(0) - pi; started from
 *             the integrated attractor at `from` (the first initial
 *             condition of classify.h's set that reaches it, classified
 *             by vf_classify (kind, period), integrated by dynamics.h over
 *             max(t_transient_strain / shear, the classification's time);
 *             then one period by cont_po_init_flow and cont_po_solve),
 *             continued towards `to`; if the attractor at `from` is not of
 *             the kind, the one at `to`, continued towards `from`.
 * Winding = rotations of theta by pi per period (0 swinging, 1 tumbling).
 *
 * The end at alpha_D = 0.  The field is singular at alpha_D = 0 (B ~
 * 1/alpha_D).  Near the tumbling-to-swinging connection W^u(S+) = W^s(S-)
 * (tsconnect.h) both kinds of cycle shadow the heteroclinic cycle through
 * the saddles S+- at alpha_D = 0, and their minimum of alpha_D tends to 0
 * (the period stays finite: dt = alpha_D dtau near the saddles).  A branch
 * is never continued through it: the event
 *     g = min_orbit alpha_D / alpha_max - alpha_end
 * (the regular chart: g = ln(min alpha_D / (alpha_end alpha_max)), see
 * vf_cycles_chart) is located on the branch (UZ) and the branch stops
 * there with reason VF_CYC_STOP_CONNECTION.  The orbit leaving S+ returns at a distance G ~
 * (p - p*) from the separatrix and flips where G (alpha_sec/alpha)^nu ~ 1,
 * nu = beta0/A1 (tsconnect.h), so min alpha_D ~ c |p - p*|^(1/nu):
 * (min alpha_D)^nu is linear in p near the connection.  The connection's
 * parameter p* is extrapolated by a least-squares line p = p* + b
 * alpha_min^nu through the last law_points rows (nu of the end point; p
 * fitted against alpha_min^nu: next to the connection p no longer moves
 * within the collocation's resolution while alpha_min^nu still falls), and checked
 * against vf_tsc_locate: the connection in shear at the viscosities of p*
 * (for --vary shear: p* itself is a shear; else p* replaces the varied
 * viscosity), in the bracket shear x [1/(1+b), 1+b], b = connection_bracket;
 * where the branch really ends at the connection, that shear is the
 * shear of the branch (or p*).
 *
 * API (set / iterate / test, VF_CONTINUE): vf_cycles_set finds the starts
 * (Hopf points or the tumbling orbit at `from`) and clears the results;
 * vf_cycles_iterate advances the current branch by one engine point (and
 * moves to the next start when it stops); vf_cycles_test returns
 * VF_SUCCESS when every start has been traced, VF_CONTINUE otherwise.
 * vf_cycles_run does all three.  A branch that fails keeps its rows and
 * records the failure in its stop reason and message.
 *
 * Ownership and threads: the workspace borrows the shape table (it must
 * outlive it) and owns everything else; one thread per workspace. */
#ifndef VESFLOW_CYCLES_H
#define VESFLOW_CYCLES_H

#include <stddef.h>

#include "cont/cont_po_branch.h"
#include "vesflow/continue.h"
#include "vesflow/model.h"
#include "vesflow/problem.h"
#include "vesflow/tsconnect.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { VF_CYC_SWINGING = 0, VF_CYC_TUMBLING = 1 } vf_cycles_kind;
/* "swinging", "tumbling"; "?" otherwise. */
const char *vf_cycles_kind_name(int kind);

/* Why a branch ended. */
typedef enum {
  VF_CYC_STOP_RUNNING = 0,
  VF_CYC_STOP_RANGE = 1,      /* the parameter reached from or to */
  VF_CYC_STOP_CONNECTION = 2, /* min alpha_D fell to alpha_end alpha_max:
                                 the tumbling-to-swinging connection */
  VF_CYC_STOP_PERIOD = 3,     /* the period passed branch.tmax (IP) */
  VF_CYC_STOP_MAXPOINTS = 4,
  VF_CYC_STOP_CLOSED = 5,     /* the branch returned to its start */
  VF_CYC_STOP_FAILED = 6      /* the continuation failed (status, message) */
} vf_cycles_stop;
/* Short description; "?" otherwise. */
const char *vf_cycles_stop_name(int stop);

/* Special-point types (table labels HB, LPC, PD, NS, TS, EP). */
typedef enum {
  VF_CYC_SP_HOPF = 0,       /* start of a swinging branch at a Hopf point */
  VF_CYC_SP_START = 1,      /* start of a branch from an integrated orbit */
  VF_CYC_SP_LPC = 2, VF_CYC_SP_PD = 3, VF_CYC_SP_NS = 4,
  VF_CYC_SP_CONNECTION = 5, /* the end at alpha_D -> 0 */
  VF_CYC_SP_END = 6         /* any other end */
} vf_cycles_sp_type;
const char *vf_cycles_sp_name(int type);

/* Defaults (vf_cycles_params_default):
 *   po        cont_po_params_default with ntst 120, mesh adapted (the s
 *             chart ran with 60; at alpha_end 1e-12 the regular chart's
 *             end parameter is 1e-8 off with 60, 4e-12 with 120);
 *   branch    cont_po_branch_params_default with curve.h0 = 0.01,
 *             curve.hmax = 0.05 (regular chart: relative to the chart's
 *             period, curve.hmax_rel_index = its component, unless set),
 *             curve.max_points = 400, tmax = 1e4 (strain units; regular
 *             chart: the chart's period), hopf_eps = 1e-3, adapt_every = 3;
 *             the regular chart seeks no PD (detect_pd off: mu > 0);
 *   cont      vf_continue_params_default (the Hopf points);
 *   alpha_end 1e-4 (fraction of alpha_max, in [VF_CYC_ALPHA_END_MIN, 0.1];
 *             the s chart: [VF_CYC_ALPHA_END_MIN_S, 0.1]);
 *   t_transient_strain 400 (least strain units before an integrated start);
 *   law_points 5 (rows of the alpha_min^nu line, 3..32);
 *   connection_bracket 0.05 (relative half-width of vf_tsc_locate's
 *             bracket; 0 = do not locate);
 *   log_shear 1 (shear continued in ln shear);
 *   chart     VF_CYC_CHART_REGULAR (below; the s chart for model levels
 *             other than the Keller-Skalak ellipsoid). */
/* Smallest alpha_end of the s chart: below it the collocation mesh (ntst
 * 60, adapted) no longer resolves the flip of theta near alpha_D = 0.
 * Measured at V* 0.78, eta_in* 4.6 (connection at shear 11.22085):
 * alpha_end 1e-4 ends at 11.21928 with multiplier 0.22; 3e-5 at 11.22055,
 * multiplier 0.12 (already degraded); 1e-5 at 11.22134, past the
 * connection, multiplier -0.07: a spurious cycle. */
#define VF_CYC_ALPHA_END_MIN_S 1e-4
/* Smallest alpha_end of the regular chart (see vf_cycles_chart). */
#define VF_CYC_ALPHA_END_MIN 1e-100

/* The chart of the engine's orbits.
 *   VF_CYC_CHART_S        x = (s, theta) of problem.h, time in strain
 *                         units: singular at alpha_D = 0 (B ~ 1/alpha_D);
 *   VF_CYC_CHART_REGULAR  x = (xi, theta), xi = ln(s_max - s) (~ ln alpha_D
 *                         near alpha_D = 0, smooth in s at alpha_max), time
 *                         dtau = shear dt / alpha_D (tsconnect.h (E1)-(E2)):
 *                         regular down to alpha_D = 0, the saddles S+- at
 *                         xi = -inf, a passage near alpha_min costs tau ~
 *                         |ln alpha_min| / A1.  The multiplier is that of
 *                         the same return map; the period is the Gauss sum
 *                         of int alpha_D dtau on the collocation points; the
 *                         amplitude the rms of (s, theta) over physical time
 *                         (as in the s chart); branch.tmax bounds the chart's
 *                         period.  Analytic Jacobian and df/dp (cycles_chart.c).
 *                         Keller-Skalak ellipsoid only (other levels: the s
 *                         chart). */
typedef enum { VF_CYC_CHART_S = 0, VF_CYC_CHART_REGULAR = 1 } vf_cycles_chart;

typedef struct {
  cont_po_params po;
  cont_po_branch_params branch;
  vf_continue_params cont;
  double alpha_end;
  double t_transient_strain;
  int law_points;
  double connection_bracket;
  int log_shear;
  int chart;               /* vf_cycles_chart */
  const double *at_values; /* n_at_values values of the varied parameter
                              (borrowed; NULL / 0 = none, the default) at
                              which a row is located exactly on every branch
                              that passes them (engine events, UZ): for
                              tables on a given grid */
  size_t n_at_values;
} vf_cycles_params;

void vf_cycles_params_default(vf_cycles_params *p);
/* VF_SUCCESS or VF_EINVAL (msg names the field). */
int vf_cycles_params_check(const vf_cycles_params *p, char *msg, size_t msglen);

/* One row (a cycle). */
typedef struct {
  double param;            /* the varied parameter */
  double period;           /* tau units */
  double mu;               /* the nontrivial Floquet multiplier (real: a
                              planar flow; s chart: from 1 + mu, the
                              engine's PD test; regular chart: exp(int tr J
                              dtau), Liouville, > 0) */
  double alpha_min, alpha_max, theta_min, theta_max; /* over the cycle;
                              tumbling: theta over one period of the
                              unwrapped angle */
  double amplitude;        /* sqrt of the mean square deviation of (s,
                              theta) from their mean over the cycle (the
                              engine's l2; the Hopf normal form's scale) */
  int winding;             /* rotations by pi per period */
  int stable;              /* |mu| < 1 */
  int label;               /* vf_cycles_sp_type + 1 of a special row, 0 */
  int at_value;            /* index into params.at_values of a row located
                              there, else -1 */
} vf_cycles_row;

typedef struct {
  int type;                /* vf_cycles_sp_type */
  size_t branch, row;
  double param, period, mu, alpha_min;
  double l1;               /* VF_CYC_SP_HOPF: the first Lyapunov
                              coefficient of the Hopf point; else NaN */
  double omega;            /* VF_CYC_SP_HOPF: omega (tau units); else NaN */
  double p_star;           /* VF_CYC_SP_CONNECTION: the extrapolated
                              connection parameter; else NaN */
  double shear_conn;       /* VF_CYC_SP_CONNECTION: vf_tsc_locate's shear at
                              the viscosities of p* (NaN if not located) */
} vf_cycles_special;

typedef struct {
  int kind;                /* vf_cycles_kind */
  size_t first_row, nrows;
  int stop;                /* vf_cycles_stop */
  int status;              /* VF_CYC_STOP_FAILED: the model status */
  char message[160];
  long engine_points;      /* accepted engine points (cont_po_branch rows) */
  long engine_specials;    /* special points the engine located */
} vf_cycles_branch;

typedef struct vf_cycles vf_cycles;

/* Table borrowed; base parameters (vf_params_check, vstar of the table),
 * the varied parameter and range from != to (both > 0 for the shear), the
 * kind, params (NULL = defaults).  NULL and *status, msg on failure. */
vf_cycles *vf_cycles_alloc(const vf_shape_table *table, const vf_params *base,
                           vf_param_id vary, double from, double to, int kind,
                           const vf_cycles_params *params, int *status,
                           char *msg, size_t msglen);
void vf_cycles_free(vf_cycles *w);

int vf_cycles_set(vf_cycles *w);
int vf_cycles_iterate(vf_cycles *w);
int vf_cycles_test(const vf_cycles *w);
int vf_cycles_run(vf_cycles *w);
/* Why vf_cycles_set found no start, or the last failure; "" otherwise. */
const char *vf_cycles_message(const vf_cycles *w);

size_t vf_cycles_nbranches(const vf_cycles *w);
const vf_cycles_branch *vf_cycles_get_branch(const vf_cycles *w, size_t b);
size_t vf_cycles_nrows(const vf_cycles *w);   /* all branches */
const vf_cycles_row *vf_cycles_get_row(const vf_cycles *w, size_t i);
size_t vf_cycles_nspecial(const vf_cycles *w);
const vf_cycles_special *vf_cycles_get_special(const vf_cycles *w, size_t k);
const vf_cycles_params *vf_cycles_get_params(const vf_cycles *w);
/* The row of branch b at params.at_values[j] (located there, or a start or
 * end row on exactly that value); NULL if the branch does not reach it. */
const vf_cycles_row *vf_cycles_row_at(const vf_cycles *w, size_t b, size_t j);

#ifdef __cplusplus
}
#endif
#endif
