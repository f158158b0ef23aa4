/* src/cycles_internal.h -- private: the workspace of vesflow/cycles.h,
 * shared by cycles.c (branches, rows), cycles_start.c (starts) and
 * cycles_end.c (the end at the connection). */
#ifndef VESFLOW_CYCLES_INTERNAL_H
#define VESFLOW_CYCLES_INTERNAL_H

#include <gsl/gsl_integration.h>

#include "cont/cont_po_shoot.h"
#include "vesflow/cycles.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* One start: a Hopf point (swinging) or the integrated tumbling orbit. */
typedef struct {
  double x[2];          /* (s, theta) of the Hopf point */
  double param;         /* physical value of the varied parameter */
  double omega;         /* reduced time units */
  double l1;
  double period;        /* integrated start: its period (tau units) */
  double toward;        /* integrated start: the end of the range it is
                           continued to */
  int integrated;       /* 1: started from an integrated orbit */
} vf__cyc_start;

/* The regular chart (cycles_chart.c): xi = ln(s_max - s), dtau = dt /
 * alpha_D, as a cont_problem (cp, user = the chart) over the s chart pr. */
typedef struct {
  vf_problem *pr;                 /* borrowed: the s chart, per strain unit */
  const cont_problem *base;       /* its engine view */
  const vf_shape_table *table;
  double sm;                      /* sqrt(alpha_max): alpha_D = 0 */
  double s_in;                    /* largest s handed to the model */
  gsl_integration_glfixed_table *gauss; /* the collocation's Gauss points */
  cont_problem cp;
} vf__cyc_chart;

/* Samples of an s-chart orbit carried over to the chart. */
#define VF_CYC_TRANSFER 2000

int vf__cyc_chart_init(vf__cyc_chart *c, vf_problem *pr, const vf_shape_table *table,
                       int ncol);
void vf__cyc_chart_release(vf__cyc_chart *c);
double vf__cyc_chart_alpha(const vf__cyc_chart *c, double xi);
double vf__cyc_chart_s(const vf__cyc_chart *c, double xi);
double vf__cyc_chart_xi(const vf__cyc_chart *c, double s);
/* meas[0] the physical period (strain units) = int alpha_D dtau, meas[1]
 * the mean square deviation of (s, theta) over the physical time, meas[2]
 * the multiplier exp(int tr J dtau), by Gauss sums.  0 or a callback
 * status. */
int vf__cyc_chart_measures(const vf__cyc_chart *c, const cont_po_orbit *o, double meas[3]);
/* The orbit of `from` (s chart, strain time) as the orbit of `to` (the
 * chart): reparametrised by tau, then corrected (cont_po_solve); tau and
 * xs scratch of VF_CYC_TRANSFER + 1 and 2 (VF_CYC_TRANSFER + 1) doubles. */
int vf__cyc_chart_transfer(const vf__cyc_chart *c, const cont_po *from, cont_po *to,
                           double *tau, double *xs);

struct vf_cycles {
  const vf_shape_table *table;
  vf_params base;
  vf_param_id vary;
  double from, to;
  int kind;
  vf_cycles_params par;
  double alpha_max;
  vf_problem *pr;
  cont_eval *E;
  cont_po *po;
  cont_ode *ode;
  vf_model *model;      /* the connection's model (tsconnect.h) */
  int regular;          /* 1: branches in the regular chart (chart, Ec, poc) */
  vf__cyc_chart chart;
  cont_eval *Ec;
  cont_po *poc;
  double *tr_tau, *tr_x; /* vf__cyc_chart_transfer's scratch */
  cont_po_branch *br;   /* the branch being traced, NULL between branches */
  int engine_seen;      /* rows of br already converted */
  vf__cyc_start *starts;
  size_t nstart, next_start;
  vf_cycles_branch *branches;
  size_t nbr, capbr;
  vf_cycles_row *rows;
  size_t nrows, caprow;
  vf_cycles_special *sp;
  size_t nsp, capsp;
  size_t nsp_branch_start; /* the start special point of the current branch */
  int is_set;
  char msg[256];
};

/* cycles_start.c: fill w->starts (VF_SUCCESS, or a status with w->msg). */
int vf__cyc_find_starts(vf_cycles *w);
/* Start the engine branch of start k on w->br (allocated by the caller). */
int vf__cyc_start_branch(vf_cycles *w, const vf__cyc_start *s);
/* Engine parameter vector at physical value `value` of the varied one. */
void vf__cyc_engine_p(const vf_cycles *w, double value, double p[VF_PROBLEM_NP]);

/* cycles_end.c: the connection's special point for the last row of branch
 * b (extrapolated p*, vf_tsc_locate's shear). */
int vf__cyc_connection(vf_cycles *w, size_t b, vf_cycles_special *sp);

/* cycles.c: append a special point (VF_ENOMEM). */
int vf__cyc_add_special(vf_cycles *w, const vf_cycles_special *sp);

#endif
