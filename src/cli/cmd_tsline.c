/* src/cli/cmd_tsline.c -- `vesflow tsline`: the tumbling-to-swinging line
 * of the exact flow in a (viscosity, shear) plane, continued as the
 * connection of vesflow/tsconnect.h (or its reset-level reading). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

static const char *const tsl_planes[] = {"eta-in:shear", "eta-mb:shear", NULL};
static const char *const tsl_columns[] = {"half", "point", "visc", "shear",
                                          "dvisc", "dlnshear", "turning"};
#define TSL_NCOL (sizeof tsl_columns / sizeof tsl_columns[0])

typedef struct {
  vf_params params;
  int plane;
  double shear_range[2], visc_range[2];
  double alpha_reset;
  const char *output;
  vf_tsc_curve_params cp;
} tsl_options;

/* Options given in the wrong plane, a model level without the connection;
 * -1 (message printed). */
static int tsl_validate(const cli_command *cmd, const tsl_options *o,
                        int eta_in_given, int eta_mb_given) {
  const char *why = NULL;
  if (!vf_tsc_level_has_connection(o->params.level, &why)) {
    cli_error(cmd, "--model %s: %s; levels accepted: ellipsoid",
              cli_model_names[o->params.level], why);
    return -1;
  }
  if (o->plane == 0 && eta_in_given) {
    cli_error(cmd, "--eta-in is the varied parameter of the plane eta-in:shear; "
                   "fix --eta-mb instead");
    return -1;
  }
  if (o->plane == 1 && eta_mb_given) {
    cli_error(cmd, "--eta-mb is the varied parameter of the plane eta-mb:shear; "
                   "fix --eta-in instead");
    return -1;
  }
  return 0;
}

/* The located end (vf_tsc_curve_end of half 0 or 1), one parameter line
 * each, and which row it is. */
static int tsl_end_lines(cli_tsv *w, vf_tsc_curve *const c[2], int seed_ok) {
  int bad = 0, found = 0;
  for (int half = 0; half < 2 && seed_ok; half++) {
    vf_tsc_end_result e;
    if (vf_tsc_curve_stop(c[half]) != VF_TSC_STOP_UNDEFINED ||
        vf_tsc_curve_end(c[half], &e) != VF_SUCCESS)
      continue;
    size_t row = vf_tsc_curve_npoints(c[half]) - 1;
    found = 1;
    bad |= cli_tsv_param(w, "end_half", half);
    bad |= cli_tsv_param(w, "end_point", (double)row);
    bad |= cli_tsv_param(w, "end_visc", e.fold.visc);
    bad |= cli_tsv_param(w, "end_shear", e.fold.shear);
    bad |= cli_tsv_param(w, "end_alpha", e.fold.alpha);
    bad |= cli_tsv_param(w, "end_theta", e.fold.theta);
    bad |= cli_tsv_comment(w, "the row (half %d, point %zu) is the line's end on the "
                              "saddle-node curve, located (the fold point where the "
                              "exit centre manifold of its equilibrium alpha_D = "
                              "end_alpha, theta = end_theta meets the incoming "
                              "separatrix), not a traced point; its tangent is the "
                              "chord from the row before", half, row);
  }
  if (!found && seed_ok)
    bad |= cli_tsv_comment(w, "no end located on a saddle-node curve (each half "
                              "ends on its last traced point)");
  return bad;
}

static int tsl_header(cli_tsv *w, const tsl_options *o, int seed_ok, double v0,
                      double g0, vf_tsc_curve *const c[2]) {
  int bad = cli_tsv_header(w, "tsline");
  bad |= cli_tsv_param(w, "vstar", o->params.vstar);
  bad |= cli_tsv_param_text(w, "plane", tsl_planes[o->plane]);
  bad |= o->plane == 0 ? cli_tsv_param(w, "eta_mb", o->params.eta_mb)
                       : cli_tsv_param(w, "eta_in", o->params.eta_in);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[o->params.f3]);
  bad |= cli_tsv_model_level(w, &o->params);
  bad |= cli_tsv_param(w, "visc_lo", o->cp.visc_lo);
  bad |= cli_tsv_param(w, "visc_hi", o->cp.visc_hi);
  bad |= cli_tsv_param(w, "shear_lo", o->cp.shear_lo);
  bad |= cli_tsv_param(w, "shear_hi", o->cp.shear_hi);
  bad |= cli_tsv_param(w, "alpha_reset", o->alpha_reset);
  if (o->alpha_reset > 0)
    bad |= cli_tsv_comment(w, "line: the reset-level reading (an orbit reaching "
                              "alpha_D = alpha_reset counts as swinging)");
  else
    bad |= cli_tsv_comment(w, "line: the exact flow's connection (the orbit leaving "
                              "alpha_D = 0 returns along the incoming separatrix)");
  if (seed_ok) {
    bad |= cli_tsv_param(w, "seed_visc", v0);
    bad |= cli_tsv_param(w, "seed_shear", g0);
  }
  bad |= tsl_end_lines(w, c, seed_ok);
  bad |= cli_tsv_comment(w, "visc = %s; half 0: from the seed towards lower "
                            "viscosity, 1: towards higher (from its second point)",
                         o->plane == 0 ? "eta_in*" : "eta_mb*");
  bad |= cli_tsv_comment(w, "dvisc, dlnshear: unit tangent in (visc, ln shear); "
                            "turning 1 at a located turning point in visc");
  bad |= cli_tsv_comment(w, "units: every column dimensionless (visc / eta0; shear "
                            "gamma_dot* = gamma_dot eta0 R_S^3/kappa; the tangent in "
                            "(visc, ln shear))");
  bad |= cli_tsv_columns(w, tsl_columns, TSL_NCOL);
  return bad;
}

static int tsl_rows(cli_tsv *w, int half, const vf_tsc_curve *c) {
  const vf_tsc_point *q = vf_tsc_curve_points(c);
  for (size_t i = half ? 1 : 0; i < vf_tsc_curve_npoints(c); i++) {
    double row[TSL_NCOL] = {half, (double)i, q[i].visc, q[i].shear, q[i].dvisc,
                            q[i].dlnshear, q[i].turning};
    if (cli_tsv_row(w, row)) return -1;
  }
  return 0;
}

/* Rows and stop comments of both halves (st: their run statuses). */
static int tsl_write_halves(const cli_command *self, cli_tsv *w,
                            vf_tsc_curve *const c[2], const int st[2], double v0,
                            double g0) {
  int code = CLI_EXIT_OK;
  for (int half = 0; half < 2; half++) {
    if (tsl_rows(w, half, c[half])) code = CLI_EXIT_NUMERIC;
    size_t n = vf_tsc_curve_npoints(c[half]);
    const vf_tsc_point *q = vf_tsc_curve_points(c[half]);
    int located = vf_tsc_curve_stop(c[half]) == VF_TSC_STOP_UNDEFINED &&
                  vf_tsc_curve_end(c[half], NULL) == VF_SUCCESS;
    cli_tsv_comment(w, "half %d: %zu points, stopped: %s%s", half, n,
                    vf_tsc_stop_name(vf_tsc_curve_stop(c[half])),
                    located ? " (last row: the located end)" : "");
    if (st[half] != VF_SUCCESS) {
      cli_error(self, "curve half %d: %s; last good point visc %.10g shear %.10g",
                half, vf_strerror(st[half]), n ? q[n - 1].visc : v0,
                n ? q[n - 1].shear : g0);
      cli_tsv_comment(w, "error: %s", vf_strerror(st[half]));
      code = CLI_EXIT_NUMERIC;
    }
  }
  return code;
}

/* Seed, both halves, header, rows and stop comments.  Returns the exit
 * code. */
static int tsl_compute(const cli_command *self, const tsl_options *o,
                       vf_model *model, cli_tsv *w) {
  int st, code = CLI_EXIT_OK, run_st[2] = {VF_SUCCESS, VF_SUCCESS};
  vf_tsc_workspace *tw = vf_tsc_alloc(model, NULL, &st);
  vf_tsc_curve *c[2] = {tw ? vf_tsc_curve_alloc(tw, &o->cp, &st) : NULL, NULL};
  c[1] = c[0] ? vf_tsc_curve_alloc(tw, &o->cp, &st) : NULL;
  double v0 = 0, g0 = 0;
  int seed_st = c[1] ? vf_tsc_seed(tw, o->cp.which, o->cp.visc_lo, o->cp.visc_hi,
                                   o->cp.shear_lo, o->cp.shear_hi, 41, 40,
                                   o->alpha_reset, &v0, &g0)
                     : st;
  for (int half = 0; half < 2 && seed_st == VF_SUCCESS; half++)
    run_st[half] = vf_tsc_curve_run(c[half], v0, g0, half ? 1 : -1);
  if (tsl_header(w, o, seed_st == VF_SUCCESS, v0, g0, c)) code = CLI_EXIT_NUMERIC;
  if (seed_st != VF_SUCCESS) {
    cli_error(self, "no tumbling-to-swinging line found in the box (%s)",
              vf_strerror(seed_st));
    cli_tsv_comment(w, "error: no line found in the box (%s)", vf_strerror(seed_st));
    code = CLI_EXIT_NUMERIC;
  } else if (tsl_write_halves(self, w, c, run_st, v0, g0) != CLI_EXIT_OK) {
    code = CLI_EXIT_NUMERIC;
  }
  vf_tsc_curve_free(c[0]);
  vf_tsc_curve_free(c[1]);
  vf_tsc_free(tw);
  return code;
}

/* Open the output, compute into it, commit.  Returns the exit code. */
static int tsl_output(const cli_command *self, const tsl_options *o,
                      vf_model *model) {
  char err[512];
  cli_tsv *w = cli_tsv_open(o->output, err, sizeof err);
  if (!w) {
    cli_error(self, "-o: %s", err);
    return CLI_EXIT_USAGE;
  }
  int code = tsl_compute(self, o, model, w);
  if (cli_tsv_commit(w, err, sizeof err)) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  return code;
}

/* The tracer's plane, box and reading from the parsed options. */
static void tsl_box(tsl_options *o, int visc_range_given) {
  o->cp.which = o->plane == 0 ? VF_PAR_ETA_IN : VF_PAR_ETA_MB;
  o->cp.visc_lo = o->plane == 0 ? 1.0 : 0.0;
  o->cp.visc_hi = 10.0;
  if (visc_range_given) {
    o->cp.visc_lo = o->visc_range[0];
    o->cp.visc_hi = o->visc_range[1];
  }
  o->cp.shear_lo = o->shear_range[0];
  o->cp.shear_hi = o->shear_range[1];
  o->cp.alpha_reset = o->alpha_reset;
}

int cli_cmd_tsline(const cli_command *self, int argc, char **argv) {
  tsl_options o;
  memset(&o, 0, sizeof o);
  vf_params_default(&o.params);
  o.params.eta_in = 1.0;
  o.params.eta_mb = 0.0;
  vf_tsc_curve_params_default(&o.cp);
  o.shear_range[0] = 0.1;
  o.shear_range[1] = 100.0;
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o.params.vstar),
      {"plane", 0, CLI_OPT_CHOICE, "P",
       "parameter plane: eta-in:shear (at fixed --eta-mb) or eta-mb:shear (at "
       "fixed --eta-in)", 0, 0, 0, tsl_planes, &o.plane, 0, 0, "eta-in:shear", 0, NULL},
      {"shear-range", 0, CLI_OPT_SPAN, "A:B", "shear range of the box (log axis)",
       0, VF_SHEAR_MAX, CLI_LO_OPEN | CLI_HI_CLOSED, NULL, o.shear_range, 0, 0,
       NULL, 0, CLI_WHY_MODEL},
      {"visc-range", 0, CLI_OPT_SPAN, "A:B",
       "viscosity range of the box (eta_in* or eta_mb*)", 0, VF_ETA_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, o.visc_range, 0, 0,
       "1:10 (eta-in), 0:10 (eta-mb)", 0, CLI_WHY_MODEL},
      CLI_OPTION_ETA_IN(&o.params.eta_in, "fixed eta_in* of the plane eta-mb:shear"),
      CLI_OPTION_ETA_MB(&o.params.eta_mb, "fixed eta_mb* of the plane eta-in:shear"),
      CLI_OPTION_F3(&f3),
      CLI_OPTIONS_MODEL(&o.params),
      {"alpha-reset", 0, CLI_OPT_DOUBLE, "A",
       "0: the exact flow's line; A > 0: the reading of a classifier that resets "
       "(upward) every orbit reaching alpha_D = A", 0, 1e-2,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.alpha_reset, 0, 0, "0", 0,
       "a level above 1e-2 is no resolution of alpha_D = 0"},
      {"output", 'o', CLI_OPT_STRING, "FILE", "write the table to FILE (atomically)",
       0, 0, 0, NULL, &o.output, 0, 0, "stdout", 0, NULL},
  };
  size_t nopts = sizeof opts / sizeof opts[0];
  int r = cli_parse(self, opts, nopts, argc, argv);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  o.params.f3 = (vf_f3_reading)f3;
  if (tsl_validate(self, &o, cli_find_option(opts, nopts, "eta-in")->given,
                   cli_find_option(opts, nopts, "eta-mb")->given))
    return CLI_EXIT_USAGE;
  tsl_box(&o, cli_find_option(opts, nopts, "visc-range")->given);
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  code = tsl_output(self, &o, model);
  cli_model_release(table, model);
  return code;
}
