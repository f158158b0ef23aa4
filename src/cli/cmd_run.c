/* src/cli/cmd_run.c -- `vesflow run`: one trajectory (t, alpha_D, theta,
 * resets) of the two-variable model (docs/model.md section 5) through the
 * dynamics driver (dynamics.h). */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_progress.h"
#include "cli_run.h"
#include "cli_tsv.h"
#include "vesflow/dynamics.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

/* Guard against requests that would print absurdly many rows (a typo in
 * --output-every should be an error, not a disk full of output). */
#define CLI_RUN_MAX_ROWS 1e7
/* --rtol: rk8pd cannot control a relative error of a few ulps */
#define CLI_RUN_RTOL_FLOOR 1e-14
/* --alpha0: the lower limit of dynamics.h's reset_alpha */
#define CLI_RUN_ALPHA0_FLOOR 1e-14

static const char *const method_names[] = {"rk4", "adaptive", "heun", NULL};
static const char *const run_columns[] = {"t", "alpha_D", "theta", "resets"};

void cli_run_config_default(cli_run_config *c) {
  vf_params_default(&c->model);
  vf_dyn_params_default(&c->dyn);
  /* The error-controlled method by default: near a close approach to
   * alpha_D = 0 (B ~ 1/alpha_D) fixed-step RK4 at h = 1e-3 can cross
   * alpha_D = 0 spuriously and reset (Fig. 1b at shear 3;
   * tests/cli/test_fig1b_methods.sh).  rk4 stays available (the paper's). */
  c->dyn.method = VF_ODE_ADAPTIVE;
  c->alpha0 = 0.0;
  c->alpha0_given = 0;
  c->theta0 = CLI_RUN_THETA0_DEFAULT;
}

static int write_header(cli_tsv *w, const cli_run_config *c, double alpha0) {
  const vf_dyn_params *d = &c->dyn;
  int bad = cli_tsv_header(w, "run");
  bad |= cli_tsv_model_params(w, &c->model);
  bad |= cli_tsv_param_text(w, "method", vf_ode_method_name(d->method));
  bad |= cli_tsv_param(w, "dt", d->ode.h);
  if (d->method == VF_ODE_ADAPTIVE) {
    bad |= cli_tsv_param(w, "rtol", d->ode.rtol);
    bad |= cli_tsv_param(w, "atol", d->ode.atol);
    bad |= cli_tsv_param(w, "h_max", d->ode.h_max);
  }
  if (d->method == VF_ODE_HEUN) bad |= cli_tsv_param(w, "seed", (double)d->seed);
  bad |= cli_tsv_param(w, "t_end", d->t_end);
  bad |= cli_tsv_param(w, "output_every", d->dt_out);
  bad |= cli_tsv_param(w, "alpha0", alpha0);
  bad |= cli_tsv_param(w, "theta0", c->theta0);
  bad |= cli_tsv_param(w, "reset_alpha", d->reset_alpha);
  bad |= cli_tsv_param_text(w, "reset_rule",
                            cli_reset_rule_names[d->reset_rule == VF_RESET_PAPER]);
  bad |= cli_tsv_comment(w, "units: t in tau = eta0 R_S^3/kappa; alpha_D "
                            "dimensionless; theta in radians, unwrapped; "
                            "resets = number of alpha_D = 0 resets so far");
  bad |= cli_tsv_columns(w, run_columns, 4);
  return bad ? -1 : 0;
}

/* Where the samples go, and the progress shown on a terminal. */
typedef struct {
  cli_tsv *w;
  double t_end;
  cli_progress pg; /* on a terminal only (cli_progress.h) */
} run_sink;

static int write_sample(const vf_dyn_sample *smp, void *params) {
  run_sink *sink = params;
  double row[4] = {smp->t, smp->alpha, smp->theta, (double)smp->resets};
  if (cli_progress_due(&sink->pg))
    cli_progress_text(&sink->pg, "t = %.6g of %.6g (%d%%)", smp->t, sink->t_end,
                      (int)(100.0 * smp->t / sink->t_end));
  return cli_tsv_row(sink->w, row) == 0 ? 0 : -1;
}

/* Initial alpha_D: the given one, checked against this V*'s alpha_max
 * (known only once the table exists), or the prolate rest shape. */
static int initial_alpha(const cli_command *cmd, const cli_run_config *c,
                         const vf_shape_table *t, double *alpha0) {
  double amax = vf_shape_table_alpha_max(t);
  if (!c->alpha0_given) {
    *alpha0 = vf_shape_table_alpha_prolate(t);
    return CLI_EXIT_OK;
  }
  if (!(c->alpha0 > 0.0 && c->alpha0 <= amax)) {
    cli_error(cmd, "--alpha0 must be in (0, %.10g] (alpha_max at V* = %g), "
                   "got %.10g", amax, c->model.vstar, c->alpha0);
    return CLI_EXIT_USAGE;
  }
  *alpha0 = c->alpha0;
  return CLI_EXIT_OK;
}

/* Integrate into w; on failure report the last good point. */
static int integrate(const cli_command *cmd, const cli_run_config *c,
                     vf_dyn *d, cli_tsv *w) {
  char work[160];
  run_sink sink = {w, c->dyn.t_end, {0, 0, NULL, 0}};
  cli_progress_begin(&sink.pg, "run");
  int st = vf_dyn_run(d, write_sample, &sink);
  cli_progress_clear(&sink.pg);
  if (st == VF_SUCCESS) return CLI_EXIT_OK;
  vf_dyn_sample last;
  vf_dyn_get(d, &last);
  snprintf(work, sizeof work, "%s: --max-steps %lu spent before --t-end %g",
           vf_strerror(st), c->dyn.ode.max_steps, c->dyn.t_end);
  const char *why = st == VF_ECALLBACK && cli_tsv_message(w)[0]
                        ? cli_tsv_message(w)
                    : st == VF_EWORK ? work
                                     : vf_strerror(st);
  cli_error(cmd, "integration stopped: %s; last good point t = %.10g, "
                 "alpha_D = %.10g, theta = %.10g (%zu rows written to %s)",
            why, last.t, last.alpha, last.theta, cli_tsv_rows(w),
            cli_tsv_path(w));
  cli_tsv_comment(w, "error: %s at t = %.17g (alpha_D = %.17g, theta = %.17g)",
                  why, last.t, last.alpha, last.theta);
  return CLI_EXIT_NUMERIC;
}

static int run_with_model(const cli_command *cmd, const cli_run_config *c,
                          const vf_shape_table *table, const vf_model *model,
                          const char *path) {
  char err[512];
  double alpha0;
  int status, code = initial_alpha(cmd, c, table, &alpha0);
  if (code != CLI_EXIT_OK) return code;
  vf_dyn *d = vf_dyn_alloc(model, &c->dyn, &status);
  if (!d) {
    cli_error(cmd, "trajectory set-up: %s", vf_strerror(status));
    return status == VF_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_NUMERIC;
  }
  if ((status = vf_dyn_set(d, alpha0, c->theta0)) != VF_SUCCESS) {
    cli_error(cmd, "initial state (alpha_D %.10g, theta %.10g): %s", alpha0,
              c->theta0, vf_strerror(status));
    vf_dyn_free(d);
    return CLI_EXIT_USAGE;
  }
  cli_tsv *w = cli_tsv_open(path, err, sizeof err);
  if (!w) {
    cli_error(cmd, "-o: %s", err);
    vf_dyn_free(d);
    return CLI_EXIT_USAGE;
  }
  if (write_header(w, c, alpha0) != 0) {
    cli_error(cmd, "%s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  } else {
    code = integrate(cmd, c, d, w);
  }
  /* a failure already reported above usually explains a failed commit */
  if (cli_tsv_commit(w, err, sizeof err) != 0 && code == CLI_EXIT_OK) {
    cli_error(cmd, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  vf_dyn_free(d);
  return code;
}

/* Cross-option rules that a single option's range cannot express: the
 * work of the run estimated up front against the work limit. */
static int check_combinations(const cli_command *cmd, const cli_run_config *c) {
  const vf_dyn_params *d = &c->dyn;
  if (c->model.kT > 0.0 && d->method != VF_ODE_HEUN) {
    cli_error(cmd, "--kT > 0 needs --method heun (rk4 and adaptive are "
                   "deterministic)");
    return CLI_EXIT_USAGE;
  }
  /* a fixed-step run needs t_end / h steps; an adaptive one at least
   * t_end / h_max: more than the work limit would only fail after it */
  if (d->method != VF_ODE_ADAPTIVE &&
      d->t_end / d->ode.h > (double)d->ode.max_steps) {
    cli_error(cmd, "--dt %g: --t-end %g / --dt is more than --max-steps %lu "
                   "steps", d->ode.h, d->t_end, d->ode.max_steps);
    return CLI_EXIT_USAGE;
  }
  if (d->method == VF_ODE_ADAPTIVE && d->ode.h_max > 0 &&
      d->t_end / d->ode.h_max > (double)d->ode.max_steps) {
    cli_error(cmd, "--h-max %g: --t-end %g / --h-max is more than "
                   "--max-steps %lu steps", d->ode.h_max, d->t_end,
              d->ode.max_steps);
    return CLI_EXIT_USAGE;
  }
  if (d->t_end / d->dt_out > CLI_RUN_MAX_ROWS) {
    cli_error(cmd, "--output-every %g gives more than %.0e rows up to "
                   "--t-end %g", d->dt_out, CLI_RUN_MAX_ROWS, d->t_end);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

int cli_run_check(const cli_command *cmd, const cli_run_config *c) {
  char msg[256] = "";
  int code = check_combinations(cmd, c);
  if (code != CLI_EXIT_OK) return code;
  if (vf_dyn_params_check(&c->dyn, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(cmd, "%s", msg[0] ? msg : "invalid integration parameters");
    return CLI_EXIT_USAGE;
  }
  return cli_model_check(cmd, &c->model);
}

int cli_run_write(const cli_command *cmd, const cli_run_config *c,
                  const char *path) {
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_run_check(cmd, c);
  if (code != CLI_EXIT_OK) return code;
  code = cli_model_setup(cmd, &c->model, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  code = run_with_model(cmd, c, table, model, path);
  cli_model_release(table, model);
  return code;
}

/* What the options of `run` write into before they become a
 * cli_run_config (choices and counts arrive as int / long). */
typedef struct {
  cli_run_config c;
  const char *output;
  int method, f3, reset_rule;
  long seed, max_steps;
} run_cli;

static void run_cli_default(run_cli *r) {
  cli_run_config_default(&r->c);
  r->output = NULL;
  r->method = (int)r->c.dyn.method;
  r->f3 = VF_F3_DEVIATORIC;
  r->reset_rule = 0;
  r->seed = (long)r->c.dyn.seed;
  r->max_steps = (long)r->c.dyn.ode.max_steps;
}

/* The option table of `run` into opts (room for RUN_NOPTS). */
#define RUN_NOPTS 22
static size_t run_options(run_cli *r, cli_option *opts) {
  const cli_option table[] = {
      CLI_OPTION_VSTAR(&r->c.model.vstar),
      CLI_OPTION_ETA_IN(&r->c.model.eta_in, "inner viscosity eta_in*"),
      CLI_OPTION_ETA_MB(&r->c.model.eta_mb, "membrane viscosity eta_mb*"),
      CLI_OPTION_SHEAR(&r->c.model.shear, "reduced shear rate gamma_dot*", 0, 1),
      {"t-end", 0, CLI_OPT_DOUBLE, "T", "end time in tau", 0, 0,
       CLI_LO_OPEN, NULL, &r->c.dyn.t_end, 0, 0, NULL, 0,
       "a run is also stopped by --max-steps"},
      {"dt", 0, CLI_OPT_DOUBLE, "H",
       "step (rk4, heun) or first step (adaptive) in tau", 0,
       0, CLI_LO_OPEN, NULL, &r->c.dyn.ode.h, 0, 0, NULL, 0,
       "rk4, heun: --t-end/--dt must not exceed --max-steps"},
      {"method", 0, CLI_OPT_CHOICE, "M",
       "adaptive (GSL rk8pd, error control, located resets), rk4 (the "
       "paper's, fixed step) or heun (stochastic, needed for --kT > 0)", 0, 0, 0, method_names, &r->method,
       0, 0, NULL, 0, NULL},
      {"rtol", 0, CLI_OPT_DOUBLE, "R", "adaptive: relative tolerance", 0, 1,
       CLI_LO_OPEN | CLI_HI_OPEN, NULL, &r->c.dyn.ode.rtol, 0, 0, NULL,
       CLI_RUN_RTOL_FLOOR, "below ~100 ulps the rk8pd error estimate is "
       "round-off and the step collapses"},
      {"atol", 0, CLI_OPT_DOUBLE, "A", "adaptive: absolute tolerance", 0, 1,
       CLI_LO_OPEN | CLI_HI_OPEN, NULL, &r->c.dyn.ode.atol, 0, 0, NULL, 0, NULL},
      {"h-max", 0, CLI_OPT_DOUBLE, "H", "adaptive: largest step in tau, 0 = "
       "unlimited", 0, 0, CLI_LO_CLOSED, NULL, &r->c.dyn.ode.h_max, 0, 0, NULL, 0,
       "--t-end/--h-max must not exceed --max-steps"},
      CLI_OPTION_KT(&r->c.model.kT, "thermal energy k_B T/kappa (heun only)"),
      {"seed", 0, CLI_OPT_LONG, "S", "heun: random seed", 0,
       4294967295.0, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &r->seed, 0, 0, NULL, 0,
       "the generator's 32-bit seed"},
      {"alpha0", 0, CLI_OPT_DOUBLE, "A", "initial alpha_D, at most alpha_max(V*)",
       0, 1, CLI_LO_OPEN | CLI_HI_OPEN, NULL, &r->c.alpha0, 0, 0,
       "the prolate rest shape", CLI_RUN_ALPHA0_FLOOR,
       "closer to alpha_D = 0 the state is the reset point itself; the "
       "smallest restart offset reset_alpha of dynamics.h"},
      {"theta0", 0, CLI_OPT_DOUBLE, "T0", "initial theta in radians", -1e6, 1e6,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &r->c.theta0, 0, 0,
       "pi/4 (the spherical-limit angle)", 0,
       "an unwrapped angle of 1e6 rad still resolves 1e-10 rad"},
      {"output-every", 0, CLI_OPT_DOUBLE, "DT", "output interval in tau", 0, 0,
       CLI_LO_OPEN, NULL, &r->c.dyn.dt_out, 0, 0, NULL, 0,
       "at most 1e7 rows up to --t-end"},
      {"max-steps", 0, CLI_OPT_LONG, "N", "work limit: integrator steps of the "
       "run (then exit 1 with the rows so far)", 1000, 1e10,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &r->max_steps, 0, 0, NULL, 0,
       "the default is about 5 s of rk4, 15 s of adaptive on one core"},
      CLI_OPTION_F3(&r->f3),
      CLI_OPTIONS_MODEL(&r->c.model),
      CLI_OPTION_RESET_RULE(&r->reset_rule, "reset rule at alpha_D = 0"),
      {"output", 'o', CLI_OPT_STRING, "FILE",
       "write the table to FILE (atomically)", 0, 0, 0, NULL,
       &r->output, 0, 0, "stdout", 0, NULL},
  };
  _Static_assert(sizeof table / sizeof table[0] <= RUN_NOPTS,
                 "RUN_NOPTS must hold the option table");
  size_t n = sizeof table / sizeof table[0];
  memcpy(opts, table, sizeof table);
  return n;
}

int cli_cmd_run(const cli_command *self, int argc, char **argv) {
  run_cli r;
  cli_option opts[RUN_NOPTS];
  run_cli_default(&r);
  size_t n = run_options(&r, opts);
  int code = cli_parse(self, opts, n, argc, argv);
  if (code != CLI_PARSE_OK) return code == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  r.c.dyn.method = (vf_ode_method)r.method;
  r.c.dyn.seed = (unsigned long)r.seed;
  r.c.dyn.ode.max_steps = (unsigned long)r.max_steps;
  r.c.model.f3 = (vf_f3_reading)r.f3;
  r.c.dyn.reset_rule = cli_reset_rule_value(r.reset_rule);
  r.c.alpha0_given = cli_find_option(opts, n, "alpha0")->given;
  return cli_run_write(self, &r.c, r.output);
}
