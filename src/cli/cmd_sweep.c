/* src/cli/cmd_sweep.c -- `vesflow sweep`: a map of the attractor reached
 * (tank-treading, tumbling, swinging) over a (viscosity, shear) grid, with
 * amplitudes, frequencies and coexistence (vf_sweep_run, sweep.h and
 * classify.h).  Parse, validate, call the library, write; no numerics. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_mpi.h"
#include "cli_model.h"
#include "cli_progress.h"
#include "cli_tsv.h"
#include "vesflow/classify.h"
#include "vesflow/model.h"
#include "vesflow/status.h"
#include "vesflow/sweep.h"

static const char *const sweep_x_names[] = {"eta-in", "eta-mb", NULL};
static const char *const sweep_y_names[] = {"shear", NULL};

/* The shear range of `sweep`: the decades over which the classification
 * was measured to decide every run well inside its work limit (V* 0.78,
 * eta_in* 3 and 8, eta_mb* 2.9: at most 2.2e5 steps, < 0.5 s per initial
 * condition at both ends).  The cost of a run grows as 1/shear below 0.1
 * and as shear above 10 (classify.h VF_CLASSIFY_MAX_STEPS_DEFAULT), so a
 * wider range would hit the work limit: below 1e-5 or above 1e5 every run
 * does. */
#define SWEEP_SHEAR_MIN 1e-3
#define SWEEP_SHEAR_MAX 1e3
#define SWEEP_MAX_CELLS 1000000

typedef struct {
  vf_params params;
  vf_sweep_grid grid;
  cli_grid x_range, y_range;
  const char *output;
  long threads, ics, max_steps;
  int x_axis, y_axis, log_y, eta_in_given, eta_mb_given;
} sweep_options;

static int parse_sweep(const cli_command *cmd, int argc, char **argv,
                       sweep_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      {"x", 0, CLI_OPT_CHOICE, "AXIS", "swept viscosity: eta-in or eta-mb",
       0, 0, 0, sweep_x_names, &o->x_axis, 1, 0, NULL, 0, NULL},
      {"x-range", 0, CLI_OPT_GRID, "A:B:N",
       "viscosity from A to B in N points", 0, VF_ETA_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->x_range, 1, 0, NULL, 0,
       CLI_WHY_MODEL},
      {"y", 0, CLI_OPT_CHOICE, "AXIS", "second axis: shear", 0, 0, 0,
       sweep_y_names, &o->y_axis, 0, 0, "shear", 0, NULL},
      {"y-range", 0, CLI_OPT_GRID, "A:B:N",
       "reduced shear gamma_dot* from A to B in N points", SWEEP_SHEAR_MIN,
       SWEEP_SHEAR_MAX, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->y_range, 1,
       0, NULL, 0,
       "where every run was measured to decide well inside its work limit; "
       "the cost grows as 1/shear below 0.1 and as shear above 10"},
      {"log-y", 0, CLI_OPT_FLAG, NULL, "logarithmic spacing in shear", 0, 0,
       0, NULL, &o->log_y, 0, 0, "", 0, NULL},
      CLI_OPTION_ETA_IN(&o->params.eta_in,
                        "inner viscosity eta_in* when --x eta-mb"),
      CLI_OPTION_ETA_MB(&o->params.eta_mb,
                        "membrane viscosity eta_mb* when --x eta-in"),
      CLI_OPTION_THREADS(&o->threads),
      {"ics", 0, CLI_OPT_LONG, "N",
       "initial conditions per cell for coexistence", 1,
       VF_COEXIST_NIC, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->ics, 0, 0,
       NULL, 0, "the documented set of classify.h"},
      {"max-steps", 0, CLI_OPT_LONG, "N", "work limit: integrator steps per "
       "initial condition (a cell over it fails with status 11, exit 1)",
       1000, 1e10, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->max_steps, 0, 0,
       NULL, 0, "the default is a few seconds per initial condition"},
      CLI_OPTION_F3(&f3),
      CLI_OPTIONS_MODEL(&o->params),
      {"output", 'o', CLI_OPT_STRING, "FILE",
       "write the table to FILE (atomically)", 0, 0, 0, NULL, &o->output, 0,
       0, "stdout", 0, NULL},
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(cmd, opts, nopt, argc, argv);
  if (r != CLI_PARSE_OK) return r;
  o->params.f3 = (vf_f3_reading)f3;
  o->eta_in_given = cli_find_option(opts, nopt, "eta-in")->given;
  o->eta_mb_given = cli_find_option(opts, nopt, "eta-mb")->given;
  return CLI_PARSE_OK;
}

/* Every grid value, not only the ends, through the model's own check:
 * a cell the model refuses would otherwise fail mid-run. */
static int check_grid_values(const cli_command *cmd, const sweep_options *o) {
  char msg[256];
  const vf_sweep_grid *g = &o->grid;
  vf_params p = o->params;
  for (size_t i = 0; i < g->nx; i++) {
    double x = vf_sweep_x(g, i);
    if (g->x_param == VF_PAR_ETA_IN) p.eta_in = x;
    else p.eta_mb = x;
    if (vf_params_check(&p, msg, sizeof msg) != VF_SUCCESS) {
      cli_error(cmd, "--x-range: grid value %.17g (point %zu of %zu) "
                     "rejected by the model: %s", x, i + 1, g->nx, msg);
      return -1;
    }
  }
  for (size_t j = 0; j < g->ny; j++) {
    p.shear = vf_sweep_y(g, j);
    if (!(p.shear >= SWEEP_SHEAR_MIN && p.shear <= SWEEP_SHEAR_MAX) ||
        vf_params_check(&p, msg, sizeof msg) != VF_SUCCESS) {
      cli_error(cmd, "--y-range: grid value %.17g (point %zu of %zu) must "
                     "be in [%g, %g]", p.shear, j + 1, g->ny,
                SWEEP_SHEAR_MIN, SWEEP_SHEAR_MAX);
      return -1;
    }
  }
  return 0;
}

/* Cross-option checks and the grid.  Returns 0 or -1 (message printed). */
static int build_grid(const cli_command *cmd, sweep_options *o) {
  char msg[256];
  vf_sweep_grid *g = &o->grid;
  vf_sweep_grid_default(g);
  g->x_param = o->x_axis == 0 ? VF_PAR_ETA_IN : VF_PAR_ETA_MB;
  if ((g->x_param == VF_PAR_ETA_IN && o->eta_in_given) ||
      (g->x_param == VF_PAR_ETA_MB && o->eta_mb_given)) {
    cli_error(cmd, "--%s is the swept axis (--x); give only the other "
                   "viscosity", sweep_x_names[o->x_axis]);
    return -1;
  }
  g->x_min = o->x_range.a;
  g->x_max = o->x_range.b;
  g->nx = (size_t)o->x_range.n;
  g->y_min = o->y_range.a;
  g->y_max = o->y_range.b;
  g->ny = (size_t)o->y_range.n;
  if ((double)g->nx * (double)g->ny > SWEEP_MAX_CELLS) {
    cli_error(cmd, "--x-range, --y-range: %zu x %zu cells, more than %d",
              g->nx, g->ny, SWEEP_MAX_CELLS);
    return -1;
  }
  g->log_y = o->log_y;
  g->n_threads = (int)o->threads;
  g->n_ic = (int)o->ics;
  if (vf_sweep_grid_check(g, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(cmd, "%s", msg);
    return -1;
  }
  return check_grid_values(cmd, o);
}

/* state: the attractor's name (classify.h vf_attractor_name, a word as
 * fixed-points' type), state_code: its vf_attractor_kind number. */
static const char *const sweep_columns[] = {
    "x", "shear", "state", "state_code", "branch", "alpha_min", "alpha_max", "theta_min",
    "theta_max", "period", "frequency", "f_tumble", "rotations",
    "resets_per_period", "n_attractors", "bistable", "n_undecided",
    "primary_ic", "status"};
#define SWEEP_NCOL (sizeof sweep_columns / sizeof sweep_columns[0])

static int write_header(cli_tsv *w, const sweep_options *o) {
  const vf_sweep_grid *g = &o->grid;
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.max_steps = (unsigned long)o->max_steps;
  int bad = cli_tsv_header(w, "sweep");
  bad |= cli_tsv_model_params(w, &o->params);
  bad |= cli_tsv_comment(w, "the swept viscosity and shear above are the "
                            "first grid values; the grid follows");
  bad |= cli_tsv_param_text(w, "x", g->x_param == VF_PAR_ETA_IN ? "eta_in"
                                                                : "eta_mb");
  bad |= cli_tsv_param(w, "x_min", g->x_min);
  bad |= cli_tsv_param(w, "x_max", g->x_max);
  bad |= cli_tsv_param(w, "nx", (double)g->nx);
  bad |= cli_tsv_param(w, "shear_min", g->y_min);
  bad |= cli_tsv_param(w, "shear_max", g->y_max);
  bad |= cli_tsv_param(w, "nshear", (double)g->ny);
  bad |= cli_tsv_param_text(w, "shear_spacing", g->log_y ? "log" : "linear");
  bad |= cli_tsv_param(w, "initial_conditions", (double)g->n_ic);
  bad |= cli_tsv_param(w, "int_rtol", cp.int_rtol);
  bad |= cli_tsv_param(w, "period_rtol", cp.period_rtol);
  bad |= cli_tsv_param(w, "cap_strain", cp.cap_strain);
  bad |= cli_tsv_param(w, "cap_bending", cp.cap_bending);
  bad |= cli_tsv_param(w, "alpha_reset", cp.alpha_reset);
  bad |= cli_tsv_comment(w, "units: x (eta_in* or eta_mb*, viscosity / eta0), "
                            "shear (gamma_dot* = gamma_dot eta0 R_S^3/kappa), "
                            "alpha_min, alpha_max dimensionless; theta_min, "
                            "theta_max in radians; period in tau = eta0 "
                            "R_S^3/kappa; frequency, f_tumble in 1/tau; "
                            "rotations, resets_per_period and counts "
                            "dimensionless");
  bad |= cli_tsv_comment(w, "state (a word) and state_code: undecided 0, "
                            "tank-treading 1, tumbling 2, swinging-reset 3 "
                            "(swinging with resets), swinging-smooth 4");
  bad |= cli_tsv_comment(w, "branch (tank-treading): +1 theta* > 0, -1 "
                            "theta* < 0; alpha/theta min..max over one "
                            "converged period (radians; tumbling: -pi/2..pi/2)");
  bad |= cli_tsv_comment(w, "period, frequency = 1/period, f_tumble = "
                            "rotations/period (half-turns of theta per unit "
                            "time), time unit tau = eta0 R_S^3/kappa");
  bad |= cli_tsv_comment(w, "initial conditions: 0 (prolate, pi/4), 1 "
                            "(0.98 alpha_max, 0), 2 (0.1 alpha_max, -pi/8), "
                            "3 (0.6 alpha_max, -3pi/8); the row reports the "
                            "first decided (primary_ic); n_attractors = "
                            "distinct attractors found");
  bad |= cli_tsv_comment(w, "status: 0 ok, 9 some initial condition "
                            "undecided within the cap, 11 work limit "
                            "(max_steps) reached, other = vf_ status of a "
                            "failed cell");
  bad |= cli_tsv_param(w, "max_steps", (double)cp.max_steps);
  bad |= cli_tsv_columns(w, sweep_columns, SWEEP_NCOL);
  return bad ? -1 : 0;
}

static void fill_row(const vf_sweep_cell *c, cli_tsv_cell cell[SWEEP_NCOL]) {
  const double num[] = {
      c->attr.branch, c->attr.alpha_min, c->attr.alpha_max, c->attr.theta_min,
      c->attr.theta_max, c->attr.period, c->attr.frequency,
      c->attr.tumble_frequency, c->attr.rotations, c->attr.resets_per_period,
      c->n_distinct, c->bistable, c->n_undecided, c->primary_ic, c->status};
  size_t j = 0;
  cell[j++] = cli_tsv_num(c->x);
  cell[j++] = cli_tsv_num(c->shear);
  cell[j++] = cli_tsv_word(vf_attractor_name(c->attr.kind));
  cell[j++] = cli_tsv_num(c->attr.kind);
  for (size_t k = 0; k < sizeof num / sizeof num[0]; k++) cell[j++] = cli_tsv_num(num[k]);
}

/* Cells done so far, on a terminal only (cli_progress.h). */
static void show_progress(size_t done, size_t total, void *params) {
  cli_progress_count(params, done, total);
}

/* Rank 0: the header, one row per cell (the first failed cell named), the
 * undecided count and the commit.  Returns the exit code. */
static int write_table(const cli_command *self, cli_tsv *w, const sweep_options *o,
                       const vf_sweep_cell *cells, int st) {
  char err[512];
  int code = CLI_EXIT_OK;
  size_t n = o->grid.nx * o->grid.ny, undecided = 0, failed = 0;
  if (write_header(w, o) != 0) {
    cli_error(self, "header: %s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  }
  for (size_t k = 0; k < n && code == CLI_EXIT_OK; k++) {
    cli_tsv_cell row[SWEEP_NCOL];
    fill_row(&cells[k], row);
    if (cells[k].n_undecided) undecided++;
    if (cells[k].status != VF_SUCCESS && cells[k].status != VF_EUNDECIDED) {
      if (failed++ == 0)
        cli_error(self, "cell x = %g, shear = %g: %s%s", cells[k].x,
                  cells[k].shear, vf_strerror(cells[k].status),
                  cells[k].status == VF_EWORK
                      ? " (--max-steps, per initial condition); the other "
                        "cells are kept"
                      : "");
    }
    if (cli_tsv_row_cells(w, row) != 0) {
      cli_error(self, "%s", cli_tsv_message(w));
      code = CLI_EXIT_NUMERIC;
    }
  }
  if (undecided)
    fprintf(stderr, "vesflow sweep: %zu of %zu cells have undecided initial "
                    "conditions (status 9)\n", undecided, n);
  if (failed) {
    cli_tsv_comment(w, "error: %zu cells failed (first: %s)", failed,
                    vf_strerror(st));
    code = CLI_EXIT_NUMERIC;
  }
  if (cli_tsv_commit(w, err, sizeof err) != 0) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  return code;
}

int cli_cmd_sweep(const cli_command *self, int argc, char **argv) {
  sweep_options o;
  char err[512];
  memset(&o, 0, sizeof o);
  vf_params_default(&o.params);
  o.threads = 0;
  o.ics = VF_COEXIST_NIC;
  o.max_steps = (long)VF_CLASSIFY_MAX_STEPS_DEFAULT;
  int r = parse_sweep(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  if (build_grid(self, &o) != 0) return CLI_EXIT_USAGE;
  /* the swept viscosity's first value, so that the check sees real input */
  if (o.grid.x_param == VF_PAR_ETA_IN) o.params.eta_in = o.grid.x_min;
  else o.params.eta_mb = o.grid.x_min;
  o.params.shear = o.grid.y_min;

  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  size_t n = o.grid.nx * o.grid.ny;
  int root = cli_mpi_begin(); /* under mpirun only rank 0 writes (cli_mpi.h) */
  cli_tsv *w = root ? cli_tsv_open(o.output, err, sizeof err) : NULL;
  vf_sweep_cell *cells = w || !root ? calloc(n, sizeof *cells) : NULL;
  if (!cli_mpi_all_ok(cells != NULL)) {
    if (!root) {
      free(cells);
      cli_model_release(table, model);
      return CLI_EXIT_USAGE;
    }
    if (!w) cli_error(self, "-o: %s", err);
    else cli_error(self, "cells: %s", vf_strerror(VF_ENOMEM));
    free(cells);
    cli_tsv_discard(w);
    cli_model_release(table, model);
    return w ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
  }
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.max_steps = (unsigned long)o.max_steps;
  cli_progress pg;
  cli_progress_begin(&pg, "sweep");
  int st = cli_mpi_sweep_run(table, &o.params, &o.grid, &cp, cells,
                             root && pg.on ? show_progress : NULL, &pg);
  cli_progress_clear(&pg);
  if (!root) { /* its cells went to rank 0 */
    free(cells);
    cli_model_release(table, model);
    return CLI_EXIT_OK;
  }
  code = write_table(self, w, &o, cells, st);
  free(cells);
  cli_model_release(table, model);
  return code;
}
