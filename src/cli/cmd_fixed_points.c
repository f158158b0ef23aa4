/* src/cli/cmd_fixed_points.c -- `vesflow fixed-points`: every tank-treading
 * fixed point of the model at one parameter set (vf_fp_find,
 * include/vesflow/fixed_points.h; docs/model.md section 5). */
#include <stdio.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

static const char *const fp_columns[] = {
    "alpha_D", "theta", "s", "trace", "det", "ev1_re", "ev1_im",
    "ev2_re", "ev2_im", "stable", "type", "B", "residual"};
#define FP_NCOL (sizeof fp_columns / sizeof fp_columns[0])

typedef struct {
  vf_params params;
  const char *output;
} fp_options;

static int parse_fp(const cli_command *cmd, int argc, char **argv, fp_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      CLI_OPTION_ETA_IN(&o->params.eta_in, "inner viscosity eta_in*"),
      CLI_OPTION_ETA_MB(&o->params.eta_mb, "membrane viscosity eta_mb*"),
      CLI_OPTION_SHEAR(&o->params.shear, "reduced shear rate gamma_dot*", 1, 1),
      CLI_OPTION_F3(&f3),
      CLI_OPTIONS_MODEL(&o->params),
      {"output", 'o', CLI_OPT_STRING, "FILE",
       "write the table to FILE (atomically)", 0, 0, 0, NULL, &o->output, 0, 0,
       "stdout", 0, NULL},
  };
  int r = cli_parse(cmd, opts, sizeof opts / sizeof opts[0], argc, argv);
  o->params.f3 = (vf_f3_reading)f3;
  return r;
}

static int write_header(cli_tsv *w, const vf_params *p, size_t n) {
  int bad = cli_tsv_header(w, "fixed-points");
  bad |= cli_tsv_model_params(w, p);
  bad |= cli_tsv_param(w, "count", (double)n);
  bad |= cli_tsv_comment(w, "all tank-treading fixed points (d alpha_D/dt = d theta/dt = 0), "
                            "sorted by alpha_D; theta in radians in (-pi/2, pi/2]");
  bad |= cli_tsv_comment(w, "s = sqrt(alpha_max - alpha_D); trace, det, ev* of the Jacobian "
                            "of (alpha_D, theta); residual = max |dy/dt|");
  bad |= cli_tsv_comment(w, "units: alpha_D, s, B, stable dimensionless; theta in radians; "
                            "trace, ev*_re, ev*_im, residual in 1/tau, det in 1/tau^2, "
                            "tau = eta0 R_S^3/kappa");
  bad |= cli_tsv_comment(w, "stable: 1 if both eigenvalues have Re < 0; type (a word): "
                            "stable_node, unstable_node, stable_focus, unstable_focus, saddle, "
                            "nonhyperbolic");
  bad |= cli_tsv_columns(w, fp_columns, FP_NCOL);
  return bad ? -1 : 0;
}

static void fill_row(const vf_fixed_point *fp, cli_tsv_cell row[FP_NCOL]) {
  size_t j = 0;
  row[j++] = cli_tsv_num(fp->alpha);
  row[j++] = cli_tsv_num(fp->theta);
  row[j++] = cli_tsv_num(fp->s);
  row[j++] = cli_tsv_num(fp->trace);
  row[j++] = cli_tsv_num(fp->det);
  row[j++] = cli_tsv_num(fp->eig_re[0]);
  row[j++] = cli_tsv_num(fp->eig_im[0]);
  row[j++] = cli_tsv_num(fp->eig_re[1]);
  row[j++] = cli_tsv_num(fp->eig_im[1]);
  row[j++] = cli_tsv_num(fp->stable);
  row[j++] = cli_tsv_word(vf_fp_type_name(fp->type));
  row[j++] = cli_tsv_num(fp->B);
  row[j++] = cli_tsv_num(fp->residual);
}

/* Header and one row per point; -1 (message printed) if the writer refused. */
static int write_table(const cli_command *self, cli_tsv *w, const vf_params *p,
                       const vf_fixed_point *fp, size_t n) {
  if (write_header(w, p, n) != 0) {
    cli_error(self, "header: %s", cli_tsv_message(w));
    return -1;
  }
  for (size_t i = 0; i < n; i++) {
    cli_tsv_cell row[FP_NCOL];
    fill_row(&fp[i], row);
    if (cli_tsv_row_cells(w, row) != 0) {
      cli_error(self, "%s", cli_tsv_message(w));
      return -1;
    }
  }
  return 0;
}

int cli_cmd_fixed_points(const cli_command *self, int argc, char **argv) {
  fp_options o;
  char err[512];
  vf_params_default(&o.params);
  o.output = NULL;
  int r = parse_fp(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;

  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  cli_tsv *w = cli_tsv_open(o.output, err, sizeof err);
  vf_fp_workspace *ws = w ? vf_fp_alloc(NULL) : NULL;
  if (!w || !ws) {
    if (!w) cli_error(self, "-o: %s", err);
    else cli_error(self, "fixed-point workspace: %s", vf_strerror(VF_ENOMEM));
    cli_tsv_discard(w);
    cli_model_release(table, model);
    return w ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
  }
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  int st = vf_fp_find(ws, model, fp, VF_FP_MAX_POINTS, &n);
  if (st != VF_SUCCESS) {
    cli_error(self, "fixed points: %s", vf_strerror(st));
    code = CLI_EXIT_NUMERIC;
    n = 0;
  } else if (n > VF_FP_MAX_POINTS) {
    cli_error(self, "%zu fixed points, only %d are listed", n, VF_FP_MAX_POINTS);
    code = CLI_EXIT_NUMERIC;
    n = VF_FP_MAX_POINTS;
  }
  if (write_table(self, w, &o.params, fp, n) != 0) code = CLI_EXIT_NUMERIC;
  if (code != CLI_EXIT_OK) cli_tsv_comment(w, "error: %s", st != VF_SUCCESS ? vf_strerror(st) : "see stderr");
  if (cli_tsv_commit(w, err, sizeof err) != 0) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  vf_fp_free(ws);
  cli_model_release(table, model);
  return code;
}
