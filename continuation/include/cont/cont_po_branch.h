/* cont/cont_po_branch.h -- one-parameter continuation of periodic orbits
 * (collocation, cont_po.h) by the engine's pseudo-arclength tracer
 * (cont_curve.h), with detection and location of the fold of cycles (LPC),
 * period doubling (PD), Neimark-Sacker (NS) and user events (UZ) on the
 * orbit, and the approach to an infinite period with its law.
 *
 * Defining system for the tracer: H(y) = G(U, T, p_k) of cont_po.h
 * (collocation, closure with the workspace's shift, integral phase
 * condition), y = (c U, T, p_k), c = 1/sqrt(N m + 1), so that the
 * Euclidean arclength weights the orbit by its discrete L2 norm (AUTO's
 * choice) rather than by its number of nodes.  The phase reference is the
 * previous accepted orbit (updated after every step).  Every adapt_every
 * accepted points the mesh is adapted (cont_po_adapt's rule); the point and
 * its tangent are interpolated onto the new mesh and the tracer restarts
 * there with the step it had.
 *
 * Test functions at every accepted point (mu_i the Floquet multipliers of
 * cont_po_floquet without the trivial one):
 *   tf[0] LPC  the parameter component of the unit tangent;
 *   tf[1] PD   prod_i (1 + mu_i);
 *   tf[2] NS   prod_{i<j} (mu_i mu_j - 1) (n >= 3; a sign change is only
 *              located where a non-real multiplier pair exists: a real pair
 *              with mu_i mu_j = 1 is a neutral saddle cycle, not an NS);
 *   tf[3 + e]  the user's event functions g_e(orbit) (e < nuser).
 * Zeros are located by the tracer (cont_curve.h) and become special
 * points.  Infinite period: the run stops when T > tmax (label IP) and the
 * law of T against p_k is fitted on the last law_points rows:
 *   SNIC        T = C / sqrt|p - p*|   (1/T^2 linear in p);
 *   homoclinic  T = a - b ln|p - p*|   (p* by a one-dimensional search);
 * the model with the smaller relative RMS residual in T is reported.
 *
 * The orbit of every special point is kept (cont_po_branch_special_orbit).
 * Rows and special points are kept as computed (storage grows by doubling;
 * nothing else allocates after _alloc); on failure they stay and
 * cont_po_branch_failure() says why. */
#ifndef CONT_PO_BRANCH_H
#define CONT_PO_BRANCH_H

#include <stdio.h>

#include "cont/cont_curve.h"
#include "cont/cont_po.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Special-point types (row labels). */
enum {
  CONT_PO_SP_NONE = 0,
  CONT_PO_SP_LPC = 1,   /* "LPC" fold of cycles */
  CONT_PO_SP_PD = 2,    /* "PD" period doubling */
  CONT_PO_SP_NS = 3,    /* "NS" Neimark-Sacker */
  CONT_PO_SP_UZ = 4,    /* "UZ" a user event function is zero */
  CONT_PO_SP_IP = 5,    /* "IP" the period passed tmax */
  CONT_PO_SP_START = 6, /* "EP" */
  CONT_PO_SP_END = 7,   /* "EP" */
  CONT_PO_SP_TP = 8     /* "TP" two-parameter mode: turning point in p_k */
};
const char *cont_po_sp_label(int type);

enum { CONT_PO_NTF = 3 }; /* built-in test functions */

/* User event functions: g[0..nuser-1] from the orbit.  0 / >0 / <0. */
typedef int (*cont_po_user_fn)(const cont_po_orbit *o, double *g, void *user);

/* Defaults from cont_po_branch_params_default() in brackets. */
typedef struct {
  cont_curve_params curve; /* tracer; default cont_curve_params_default with
                              h0 = 0.02, hmax = 0.2, max_points = 500 */
  int adapt_every;         /* accepted points between mesh adaptations [5];
                              0 = never */
  double tmax;             /* stop when T > tmax [1e4] */
  int detect_lpc, detect_pd, detect_ns; /* [1, 1, 1] */
  double unit_tol;         /* a multiplier is unstable if |mu| > 1 + unit_tol
                              [1e-6] */
  int law_points;          /* rows used for the period law, 4..64 [8] */
  double hopf_eps;         /* amplitude of the first orbit from a Hopf point
                              [1e-3] */
  double event_fd_step;    /* two-parameter mode: central-difference step of
                              the g_0 row, h_j = event_fd_step max(1, |y_j|)
                              [1e-8]; small because an extremum over the orbit
                              curves like (N m)^2 in the nodal values */
  int sparse;              /* tracer linear algebra: 1 = sparse (UMFPACK on
                              the collocation pattern, cont_sparse.h), 0 =
                              dense LAPACK [1] */
} cont_po_branch_params;

void cont_po_branch_params_default(cont_po_branch_params *par);

/* One row (pointers owned by the branch). */
typedef struct {
  const double *p;     /* np */
  double T;
  const double *xmin, *xmax; /* n: extrema of each coordinate over the orbit */
  double l2;           /* sqrt(int_0^1 |x - mean|^2 ds) */
  int nunstable;       /* multipliers with |mu| > 1 + unit_tol, trivial
                          excluded */
  const double *tf;    /* CONT_PO_NTF + nuser */
  int type, special;   /* CONT_PO_SP_*, special index or -1 */
} cont_po_row;

typedef struct {
  int type;
  int which;           /* UZ: event index; else -1 */
  int status;          /* CONT_SUCCESS or the location failure */
  int row;
  const double *p;     /* np */
  double T;
  const double *mu_re, *mu_im; /* n multipliers */
  int itriv;           /* index of the trivial multiplier */
} cont_po_special;

/* The period law fitted at an IP stop. */
typedef struct {
  int kind;            /* 0 none, 1 SNIC (1/sqrt), 2 homoclinic (log) */
  double pstar;        /* limit parameter */
  double coef;         /* SNIC: C; homoclinic: b */
  double rms_snic, rms_hom; /* relative RMS residuals of both fits */
  int npoints;
} cont_po_law;

typedef struct cont_po_branch cont_po_branch;

/* Continue the orbits of w in parameter k.  w borrowed (its mesh and orbit
 * change during the run), nuser event functions (fn may be NULL if nuser =
 * 0).  NULL on bad input. */
cont_po_branch *cont_po_branch_alloc(cont_po *w, int k, int nuser,
                                     cont_po_user_fn fn, void *user,
                                     const cont_po_branch_params *par);
/* Two-parameter mode (an event curve): the zero set of user function 0,
 *   G(U, T, p) = 0,  g_0(orbit) = 0,  p_k and p_k2 free,
 * traced by the same tracer (y = (c U, T, p_k, p_k2)); the g_0 row of DH by
 * central differences of g_0 (step event_fd_step max(1, |y_j|)).  tf[0] is
 * then the p_k component of the tangent (its zeros are turning points in
 * p_k, label TP); g_0 is not located (it is the constraint), the other user
 * functions are (UZ); LPC, PD, NS tests as in one-parameter mode (for
 * LPC: TP).  nuser >= 1, k2 != k.  Start with set_orbit from an orbit on
 * the event (e.g. cont_po_branch_special_orbit of a UZ point): the first
 * point is corrected at fixed p_k2. */
cont_po_branch *cont_po_branch_alloc2(cont_po *w, int k, int k2, int nuser,
                                      cont_po_user_fn fn, void *user,
                                      const cont_po_branch_params *par);
/* The same two, saying why they refused: *status (may be NULL) =
 * CONT_SUCCESS, CONT_EINVAL or CONT_ENOMEM; *why (may be NULL) = a static
 * one-line text naming the offending argument or field, "" on success. */
cont_po_branch *cont_po_branch_alloc_status(cont_po *w, int k, int nuser,
                                            cont_po_user_fn fn, void *user,
                                            const cont_po_branch_params *par,
                                            int *status, const char **why);
cont_po_branch *cont_po_branch_alloc2_status(
    cont_po *w, int k, int k2, int nuser, cont_po_user_fn fn, void *user,
    const cont_po_branch_params *par, int *status, const char **why);
void cont_po_branch_free(cont_po_branch *b);
int cont_po_branch_set_pbox(cont_po_branch *b, double lo, double hi);
/* Two-parameter mode: box for p_k2. */
int cont_po_branch_set_pbox2(cont_po_branch *b, double lo, double hi);

/* The Hopf eigenvector: q = qr + i qi of J(x, p) for the eigenvalue nearest
 * i omega_hint (omega_hint <= 0: the pair with the smallest |Re|),
 * normalised |q| = 1 with qr . qi = 0; *omega its imaginary part. */
int cont_po_hopf_vector(cont_eval *E, const double *x, const double *p,
                        double omega_hint, double *qr, double *qi,
                        double *omega);
/* Start at a Hopf point (x, p, omega) with eigenvector q: the first orbit
 * has amplitude hopf_eps along Re(q e^{i omega t}) (held fixed while it is
 * corrected, T and p_k free), and the branch travels to larger amplitude. */
int cont_po_branch_set_hopf(cont_po_branch *b, const double *x,
                            const double *p, double omega, const double *qr,
                            const double *qi);
/* Start from w's current orbit (e.g. after cont_po_solve), p_k (two-
 * parameter mode: p_k2) increasing (dir > 0) or decreasing (dir < 0). */
int cont_po_branch_set_orbit(cont_po_branch *b, double dir);

int cont_po_branch_iterate(cont_po_branch *b);
int cont_po_branch_test(cont_po_branch *b); /* CONT_CONTINUE go on, CONT_SUCCESS stop */
/* set must have been called; iterate until test says stop or an error. */
int cont_po_branch_run(cont_po_branch *b);

int cont_po_branch_nrows(const cont_po_branch *b);
int cont_po_branch_get_row(const cont_po_branch *b, int i, cont_po_row *row);
int cont_po_branch_nspecial(const cont_po_branch *b);
int cont_po_branch_get_special(const cont_po_branch *b, int s,
                               cont_po_special *sp);
const cont_po_law *cont_po_branch_law(const cont_po_branch *b);
/* CONT_CURVE_* of cont_curve.h, or CONT_PO_STOP_PERIOD (IP). */
enum { CONT_PO_STOP_PERIOD = 16 };
int cont_po_branch_stop_reason(const cont_po_branch *b);
/* Text of a stop reason: CONT_PO_STOP_PERIOD here, else the tracer's
 * (cont_curve_stop_name).  Static storage, never NULL. */
const char *cont_po_branch_stop_name(int reason);
/* Counters since _alloc of the branch's tracer (cont_curve_get_stats) and
 * of the orbit workspace's evaluation workspace (cont_eval_get_stats);
 * either pointer may be NULL, not both.  CONT_EINVAL for b NULL. */
int cont_po_branch_get_stats(const cont_po_branch *b, cont_curve_stats *curve,
                             cont_eval_stats *eval);
const cont_curve_failure_info *cont_po_branch_failure(const cont_po_branch *b);
int cont_po_branch_nuser(const cont_po_branch *b);
int cont_po_branch_param_index(const cont_po_branch *b);
int cont_po_branch_param_index2(const cont_po_branch *b); /* -1: one parameter */
/* Load the orbit of special point s (mesh, nodal values, T, p, shift) into
 * dest (same n, N, m, np; may be the branch's own workspace when the run
 * is over); the phase reference becomes that orbit. */
int cont_po_branch_special_orbit(const cont_po_branch *b, int s, cont_po *dest);
cont_po *cont_po_branch_po(const cont_po_branch *b);
/* 1 if test function j is computed (NS: n >= 3; each by its detect flag). */
int cont_po_branch_tf_defined(const cont_po_branch *b, int j);

/* Tables (formats "cont-po-branch 2" and "cont-po-special 2", the
 * conventions of cont_io.h: '#' lines, a column line, "-" for not
 * applicable or non-finite (then a warning line), never nan, a "# stopped:"
 * footer).  Branch columns: row, parameters, T, min/max of each coordinate,
 * l2, n_unstable, tf_lpc, tf_pd, tf_ns, tf_uz<e>, label.  Special columns:
 * type, row, status, event, parameters, T, mu<i>_re, mu<i>_im, then at IP
 * the law in a comment line.  xnames / pnames may be NULL. */
int cont_po_write_branch(FILE *fp, const cont_po_branch *b,
                         const char *const *xnames, const char *const *pnames);
int cont_po_write_special(FILE *fp, const cont_po_branch *b,
                          const char *const *pnames);

#ifdef __cplusplus
}
#endif
#endif
