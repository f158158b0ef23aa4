/* src/cli/cmd_sweep.c -- `vesflow sweep`: a map of the attractor reached
 * (tank-treading, tumbling, swinging) over a (viscosity, shear) grid, with
 * amplitudes, frequencies and coexistence (vf_sweep_run, sweep.h and
 * classify.h).  Parse, validate, call the library, write; no numerics. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "vesflow/classify.h"
#include "vesflow/model.h"
#include "vesflow/status.h"
#include "vesflow/sweep.h"

static const char *const sweep_x_names[] = {"eta-in", "eta-mb", NULL};
static const char *const sweep_y_names[] = {"shear", NULL};

typedef struct {
  vf_params params;
  vf_sweep_grid grid;
  const char *x_range, *y_range, *output;
  long threads, ics;
  int x_axis, y_axis, log_y, eta_in_given, eta_mb_given;
} sweep_options;

/* "A:B:N" -> a, b, n.  Returns 0, or -1 with the reason in msg. */
static int parse_range(const char *text, double *a, double *b, size_t *n,
                       char *msg, size_t len) {
  char *end;
  errno = 0;
  *a = strtod(text, &end);
  if (end == text || *end != ':' || errno) goto bad;
  const char *p = end + 1;
  *b = strtod(p, &end);
  if (end == p || *end != ':' || errno) goto bad;
  p = end + 1;
  long k = strtol(p, &end, 10);
  if (end == p || *end != '\0' || errno) goto bad;
  if (!isfinite(*a) || !isfinite(*b)) goto bad;
  if (k < 1 || k > 100000) {
    snprintf(msg, len, "N must be in [1, 100000], got %ld", k);
    return -1;
  }
  if (*b < *a) {
    snprintf(msg, len, "need A <= B, got %g:%g", *a, *b);
    return -1;
  }
  if (k == 1 && *b != *a) {
    snprintf(msg, len, "N = 1 needs A = B");
    return -1;
  }
  *n = (size_t)k;
  return 0;
bad:
  snprintf(msg, len, "expected A:B:N (two finite numbers and an integer), "
                     "got '%s'", text);
  return -1;
}

static int parse_sweep(const cli_command *cmd, int argc, char **argv,
                       sweep_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      {"vstar", 0, CLI_OPT_DOUBLE, "V", "reduced volume V*", 0, 1,
       CLI_LO_OPEN | CLI_HI_OPEN, NULL, &o->params.vstar, 1, 0, NULL},
      {"x", 0, CLI_OPT_CHOICE, "AXIS", "swept viscosity: eta-in or eta-mb",
       0, 0, 0, sweep_x_names, &o->x_axis, 1, 0, NULL},
      {"x-range", 0, CLI_OPT_STRING, "A:B:N",
       "viscosity from A to B (>= 0) in N points", 0, 0, 0, NULL,
       &o->x_range, 1, 0, NULL},
      {"y", 0, CLI_OPT_CHOICE, "AXIS", "second axis: shear", 0, 0, 0,
       sweep_y_names, &o->y_axis, 0, 0, "shear"},
      {"y-range", 0, CLI_OPT_STRING, "A:B:N",
       "reduced shear gamma_dot* from A (> 0) to B in N points", 0, 0, 0,
       NULL, &o->y_range, 1, 0, NULL},
      {"log-y", 0, CLI_OPT_FLAG, NULL, "logarithmic spacing in shear", 0, 0,
       0, NULL, &o->log_y, 0, 0, ""},
      {"eta-in", 0, CLI_OPT_DOUBLE, "X",
       "inner viscosity eta_in* when --x eta-mb", 0, 0, CLI_LO_CLOSED, NULL,
       &o->params.eta_in, 0, 0, NULL},
      {"eta-mb", 0, CLI_OPT_DOUBLE, "Y",
       "membrane viscosity eta_mb* when --x eta-in", 0, 0, CLI_LO_CLOSED,
       NULL, &o->params.eta_mb, 0, 0, NULL},
      {"threads", 0, CLI_OPT_LONG, "N", "OpenMP threads (0 = all cores)", 0,
       1024, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->threads, 0, 0, NULL},
      {"ics", 0, CLI_OPT_LONG, "N",
       "initial conditions per cell for coexistence (1..4)", 1,
       VF_COEXIST_NIC, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->ics, 0, 0,
       NULL},
      {"f3", 0, CLI_OPT_CHOICE, "R",
       "membrane-dissipation reading of f3: deviatoric or full", 0, 0, 0,
       cli_f3_names, &f3, 0, 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "FILE",
       "write the table to FILE (atomically)", 0, 0, 0, NULL, &o->output, 0,
       0, "stdout"},
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(cmd, opts, nopt, argc, argv);
  if (r != CLI_PARSE_OK) return r;
  o->params.f3 = (vf_f3_reading)f3;
  o->eta_in_given = cli_find_option(opts, nopt, "eta-in")->given;
  o->eta_mb_given = cli_find_option(opts, nopt, "eta-mb")->given;
  return CLI_PARSE_OK;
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
  if (parse_range(o->x_range, &g->x_min, &g->x_max, &g->nx, msg,
                  sizeof msg) != 0) {
    cli_error(cmd, "--x-range: %s", msg);
    return -1;
  }
  if (g->x_min < 0) {
    cli_error(cmd, "--x-range: viscosities must be >= 0, got %g", g->x_min);
    return -1;
  }
  if (parse_range(o->y_range, &g->y_min, &g->y_max, &g->ny, msg,
                  sizeof msg) != 0) {
    cli_error(cmd, "--y-range: %s", msg);
    return -1;
  }
  if (!(g->y_min > 0)) {
    cli_error(cmd, "--y-range: shear must be > 0, got %g", g->y_min);
    return -1;
  }
  if (g->nx * g->ny > 1000000) {
    cli_error(cmd, "grid of %zu cells exceeds 1e6", g->nx * g->ny);
    return -1;
  }
  g->log_y = o->log_y;
  g->n_threads = (int)o->threads;
  g->n_ic = (int)o->ics;
  if (vf_sweep_grid_check(g, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(cmd, "%s", msg);
    return -1;
  }
  return 0;
}

static const char *const sweep_columns[] = {
    "x", "shear", "state", "branch", "alpha_min", "alpha_max", "theta_min",
    "theta_max", "period", "frequency", "f_tumble", "rotations",
    "resets_per_period", "n_attractors", "bistable", "n_undecided",
    "primary_ic", "status"};
#define SWEEP_NCOL (sizeof sweep_columns / sizeof sweep_columns[0])

static int write_header(cli_tsv *w, const sweep_options *o) {
  const vf_sweep_grid *g = &o->grid;
  vf_classify_params cp;
  vf_classify_params_default(&cp);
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
  bad |= cli_tsv_comment(w, "state: 0 undecided, 1 tank-treading, 2 tumbling, "
                            "3 swinging with resets, 4 smooth swinging");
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
                            "undecided within the cap, other = vf_ status "
                            "of a failed cell");
  bad |= cli_tsv_columns(w, sweep_columns, SWEEP_NCOL);
  return bad ? -1 : 0;
}

static void fill_row(const vf_sweep_cell *c, double row[SWEEP_NCOL]) {
  size_t j = 0;
  row[j++] = c->x;
  row[j++] = c->shear;
  row[j++] = c->attr.kind;
  row[j++] = c->attr.branch;
  row[j++] = c->attr.alpha_min;
  row[j++] = c->attr.alpha_max;
  row[j++] = c->attr.theta_min;
  row[j++] = c->attr.theta_max;
  row[j++] = c->attr.period;
  row[j++] = c->attr.frequency;
  row[j++] = c->attr.tumble_frequency;
  row[j++] = c->attr.rotations;
  row[j++] = c->attr.resets_per_period;
  row[j++] = c->n_distinct;
  row[j++] = c->bistable;
  row[j++] = c->n_undecided;
  row[j++] = c->primary_ic;
  row[j++] = c->status;
}

/* A progress bar on stderr, only when stderr is a terminal. */
static void progress_bar(size_t done, size_t total, void *params) {
  (void)params;
  int width = 40, filled = (int)(width * done / total);
  fprintf(stderr, "\rsweep [");
  for (int i = 0; i < width; i++) fputc(i < filled ? '#' : '.', stderr);
  fprintf(stderr, "] %zu/%zu", done, total);
  if (done == total) fputc('\n', stderr);
  fflush(stderr);
}

int cli_cmd_sweep(const cli_command *self, int argc, char **argv) {
  sweep_options o;
  char err[512];
  memset(&o, 0, sizeof o);
  vf_params_default(&o.params);
  o.threads = 0;
  o.ics = VF_COEXIST_NIC;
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
  cli_tsv *w = cli_tsv_open(o.output, err, sizeof err);
  vf_sweep_cell *cells = w ? calloc(n, sizeof *cells) : NULL;
  if (!w || !cells) {
    if (!w) cli_error(self, "-o: %s", err);
    else cli_error(self, "cells: %s", vf_strerror(VF_ENOMEM));
    cli_tsv_discard(w);
    cli_model_release(table, model);
    return w ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
  }
  int st = vf_sweep_run(table, &o.params, &o.grid, NULL, cells,
                        isatty(fileno(stderr)) ? progress_bar : NULL, NULL);
  if (write_header(w, &o) != 0) {
    cli_error(self, "header: %s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  }
  size_t undecided = 0, failed = 0;
  for (size_t k = 0; k < n && code == CLI_EXIT_OK; k++) {
    double row[SWEEP_NCOL];
    fill_row(&cells[k], row);
    if (cells[k].n_undecided) undecided++;
    if (cells[k].status != VF_SUCCESS && cells[k].status != VF_EUNDECIDED) {
      if (failed++ == 0)
        cli_error(self, "cell x = %g, shear = %g: %s", cells[k].x,
                  cells[k].shear, vf_strerror(cells[k].status));
    }
    if (cli_tsv_row(w, row) != 0) {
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
  free(cells);
  cli_model_release(table, model);
  return code;
}
