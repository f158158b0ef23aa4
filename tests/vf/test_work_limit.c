/* test_work_limit.c -- the work limits of the library: a trajectory
 * (vf_dyn_params.ode.max_steps, vf_dyn_run) and a classification run
 * (vf_classify_params.max_steps, vf_classify, vf_coexist, vf_sweep_run)
 * stop with the distinct status VF_EWORK after exactly their budget of
 * steps, keep what was computed, and their defaults are the documented
 * ones; a run inside the budget is unchanged by the limit. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "model_setup.h"
#include "vesflow/classify.h"
#include "vesflow/dynamics.h"
#include "vesflow/status.h"
#include "vesflow/sweep.h"

typedef struct { unsigned long n; double t_last; int finite; } sample_log;

static int on_sample(const vf_dyn_sample *s, void *params) {
  sample_log *log = params;
  log->n++;
  log->t_last = s->t;
  if (!isfinite(s->alpha) || !isfinite(s->theta)) log->finite = 0;
  return 0;
}

/* A trajectory with t_end = 1e9 (hours of work) and a budget of 20000
 * steps: VF_EWORK, with the samples up to there delivered. */
static void trajectory_limit(check_tally *T, const vf_model *m) {
  vf_dyn_params dp;
  vf_dyn_params_default(&dp);
  check_true(T, dp.ode.max_steps == VF_DYN_MAX_STEPS_DEFAULT,
             "vf_dyn default max_steps = VF_DYN_MAX_STEPS_DEFAULT (%lu)",
             dp.ode.max_steps);
  dp.method = VF_ODE_ADAPTIVE;
  dp.t_end = 1e9;
  dp.dt_out = 0.37;
  dp.ode.max_steps = 20000;
  int st;
  vf_dyn *d = vf_dyn_alloc(m, &dp, &st);
  vf_dyn_set(d, 0.3851, 0.4137);
  sample_log log = {0, 0.0, 1};
  st = vf_dyn_run(d, on_sample, &log);
  check_true(T, st == VF_EWORK, "t_end 1e9, max_steps 2e4: VF_EWORK (got %d)", st);
  vf_dyn_sample last;
  vf_dyn_get(d, &last);
  check_true(T, vf_ode_solver_nsteps(vf_dyn_solver(d)) == 20000,
             "exactly max_steps steps taken (%lu)",
             vf_ode_solver_nsteps(vf_dyn_solver(d)));
  check_true(T, log.n >= 2 && log.finite && last.t > log.t_last - 1e-12 &&
                    last.t < 1e9,
             "samples up to the stop kept: %lu, last at t = %.6g, state t = %.6g",
             log.n, log.t_last, last.t);
  /* inside the budget the limit changes nothing */
  dp.t_end = 2.385;
  dp.ode.max_steps = 1000000;
  vf_dyn *d2 = vf_dyn_alloc(m, &dp, &st);
  vf_dyn_set(d2, 0.3851, 0.4137);
  st = vf_dyn_run(d2, NULL, NULL);
  vf_dyn_sample a;
  vf_dyn_get(d2, &a);
  dp.ode.max_steps = vf_ode_solver_nsteps(vf_dyn_solver(d2)) + 1;
  vf_dyn *d3 = vf_dyn_alloc(m, &dp, &st);
  vf_dyn_set(d3, 0.3851, 0.4137);
  int st3 = vf_dyn_run(d3, NULL, NULL);
  vf_dyn_sample b;
  vf_dyn_get(d3, &b);
  check_true(T, st3 == VF_SUCCESS && a.t == b.t && a.alpha == b.alpha &&
                    a.theta == b.theta,
             "a budget one step above the need gives the same end state bit "
             "for bit (theta %.17g)", b.theta);
  vf_dyn_free(d);
  vf_dyn_free(d2);
  vf_dyn_free(d3);
}

/* A classification at shear 1e-6 (cap 1e10 time units) with a budget of
 * 5000 steps: VF_EWORK, steps counted; the status text is its own. */
static void classify_limit(check_tally *T, vf_model *m) {
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  check_true(T, cp.max_steps == VF_CLASSIFY_MAX_STEPS_DEFAULT,
             "classify default max_steps = VF_CLASSIFY_MAX_STEPS_DEFAULT (%lu)",
             cp.max_steps);
  cp.max_steps = 999;
  check_true(T, vf_classify_params_check(&cp, NULL, 0) == VF_EINVAL,
             "max_steps 999 refused (>= 1000)");
  cp.max_steps = 5000;
  vf_params p = *vf_model_params(m);
  p.shear = 1e-6;
  vf_model_set_params(m, &p);
  int st;
  vf_classify_workspace *w = vf_classify_alloc(m, &cp, &st);
  vf_attractor a;
  st = vf_classify(w, 0.3851, 0.4137, &a);
  check_true(T, st == VF_EWORK, "shear 1e-6, max_steps 5000: VF_EWORK (got %d)", st);
  check_true(T, a.steps == 5000, "steps counted: %lu", a.steps);
  check_true(T, a.t_used > 0 && a.t_used < a.t_cap,
             "stopped before the time cap: t_used %.6g < t_cap %.6g", a.t_used,
             a.t_cap);
  check_true(T, strcmp(vf_strerror(VF_EWORK), vf_strerror(VF_EUNDECIDED)) != 0 &&
                    strstr(vf_strerror(VF_EWORK), "work limit") != NULL,
             "VF_EWORK text: %s", vf_strerror(VF_EWORK));
  /* a decided run within the budget reports its steps below it */
  p.shear = 3.1;
  vf_model_set_params(m, &p);
  st = vf_classify(w, 0.3851, 0.4137, &a);
  check_true(T, st == VF_SUCCESS && a.steps > 0 && a.steps < 5000,
             "shear 3.1 decided within the budget (%lu steps, kind %s)",
             a.steps, vf_attractor_name(a.kind));
  vf_classify_free(w);
}

/* A sweep whose low-shear cells exceed the budget: those cells carry
 * VF_EWORK, the others are filled normally. */
static void sweep_limit(check_tally *T, const vf_shape_table *t,
                        const vf_params *base) {
  vf_sweep_grid g;
  vf_sweep_grid_default(&g);
  g.x_param = VF_PAR_ETA_IN;
  g.x_min = g.x_max = 3.0;
  g.nx = 1;
  g.y_min = 1e-6;
  g.y_max = 3.1;
  g.ny = 2;
  g.n_ic = 1;
  g.n_threads = 1;
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.max_steps = 5000;
  vf_sweep_cell cells[2];
  int st = vf_sweep_run(t, base, &g, &cp, cells, NULL, NULL);
  check_true(T, st == VF_EWORK, "sweep returns VF_EWORK (got %d)", st);
  check_true(T, cells[0].status == VF_EWORK && cells[1].status == VF_SUCCESS &&
                    cells[1].attr.kind != VF_ATTR_UNDECIDED,
             "cell at shear 1e-6: VF_EWORK; cell at 3.1 kept (%s)",
             vf_attractor_name(cells[1].attr.kind));
}

int main(void) {
  check_tally T = {0, 0};
  vf_shape_table *t;
  vf_params p;
  vf_model *m = setup_model(0.78, 2.9, 3.1, &t, &p);
  trajectory_limit(&T, m);
  classify_limit(&T, m);
  sweep_limit(&T, t, &p);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
