/* src/cli/cli_vary.c -- checks and table plumbing shared by the commands
 * that continue the model in one varied parameter (cli_vary.h). */
#include "cli_vary.h"

#include <string.h>

#include "cli_model.h"
#include "cli_output.h"
#include "vesflow/status.h"

const char *const cli_vary_names[] = {"shear", "eta-in", "eta-mb", NULL};
const char *const cli_vary_column[] = {"shear", "eta_in", "eta_mb"};

void cli_vary_set(vf_params *p, int which, double value) {
  if (which == VF_PAR_SHEAR) p->shear = value;
  else if (which == VF_PAR_ETA_IN) p->eta_in = value;
  else p->eta_mb = value;
}

int cli_vary_check(const cli_command *cmd, cli_option *opts, size_t nopt, int vary,
                   double from, double to, int log_scale, const char *output,
                   const char *special) {
  const char *pname = cli_vary_names[vary];
  if (from == to) {
    cli_error(cmd, "--from and --to must differ, got %g twice", from);
    return CLI_PARSE_ERROR;
  }
  if ((log_scale || vary == VF_PAR_SHEAR) && !(from > 0 && to > 0)) {
    cli_error(cmd, "--from and --to must be > 0 %s, got %g and %g",
              log_scale ? "with --log" : "for --vary shear", from, to);
    return CLI_PARSE_ERROR;
  }
  cli_option *given = cli_find_option(opts, nopt, pname);
  if (given && given->given) {
    cli_error(cmd, "--%s is the varied parameter: give its range with --from/--to only", pname);
    return CLI_PARSE_ERROR;
  }
  /* both ends in the varied option's own range, as if typed to it */
  if (cli_check_value(cmd, given, "--from", from) != CLI_PARSE_OK ||
      cli_check_value(cmd, given, "--to", to) != CLI_PARSE_OK)
    return CLI_PARSE_ERROR;
  /* the same file under two spellings (./x, a link, dir/../x) too */
  if (special && cli_output_same_file(special, output)) {
    cli_error(cmd, "-o '%s' and --special '%s' name the same file", output, special);
    return CLI_PARSE_ERROR;
  }
  return CLI_PARSE_OK;
}

int cli_vary_check_to(const cli_command *cmd, const vf_params *p, int vary, double to) {
  vf_params pend = *p;
  cli_vary_set(&pend, vary, to);
  char msg[256] = "";
  if (vf_params_check(&pend, msg, sizeof msg) == VF_SUCCESS) return CLI_EXIT_OK;
  cli_error(cmd, "--to %g rejected by the model: %s", to, msg);
  return CLI_EXIT_USAGE;
}

int cli_vary_model_setup(const cli_command *cmd, vf_params *p, int vary, double from, double to,
                         vf_shape_table **table, vf_model **model) {
  cli_vary_set(p, vary, from);
  int code = cli_model_setup(cmd, p, table, model);
  if (code != CLI_EXIT_OK) return code;
  /* the end value must be acceptable to the model too */
  code = cli_vary_check_to(cmd, p, vary, to);
  if (code != CLI_EXIT_OK) {
    cli_model_release(*table, *model);
    *table = NULL;
    *model = NULL;
  }
  return code;
}

void cli_vary_column_names(const char *const *cols, size_t ncol, int vary,
                           const char **names) {
  for (size_t i = 0; i < ncol; i++)
    names[i] = strcmp(cols[i], "PARAM") == 0 ? cli_vary_column[vary] : cols[i];
}

int cli_vary_header(cli_tsv *w, const char *command, const vf_params *p, int vary, double from,
                    double to) {
  int bad = cli_tsv_header(w, command);
  bad |= cli_tsv_model_params(w, p);
  bad |= cli_tsv_param_text(w, "vary", cli_vary_column[vary]);
  bad |= cli_tsv_param(w, "from", from);
  bad |= cli_tsv_param(w, "to", to);
  return bad;
}

int cli_vary_open(const cli_command *cmd, const char *output, const char *special, cli_tsv **br,
                  cli_tsv **sp) {
  char err[512];
  *sp = NULL;
  *br = cli_tsv_open(output, err, sizeof err);
  if (!*br) {
    cli_error(cmd, "-o: %s", err);
    return -1;
  }
  if (special && !(*sp = cli_tsv_open(special, err, sizeof err))) {
    cli_error(cmd, "--special: %s", err);
    cli_tsv_discard(*br);
    *br = NULL;
    return -1;
  }
  return 0;
}

int cli_vary_emit(const cli_command *cmd, cli_tsv *w, const cli_tsv_cell *row, int *code) {
  if (cli_tsv_row_cells(w, row) == 0) return 0;
  cli_error(cmd, "%s", cli_tsv_message(w));
  *code = CLI_EXIT_NUMERIC;
  return -1;
}

void cli_vary_commit(const cli_command *cmd, cli_tsv *br, cli_tsv *sp, int *code) {
  char err[512];
  cli_tsv *t[2] = {br, sp};
  for (int i = 0; i < 2; i++)
    if (t[i] && cli_tsv_commit(t[i], err, sizeof err) != 0) {
      cli_error(cmd, "%s", err);
      *code = CLI_EXIT_NUMERIC;
    }
}

int cli_vary_execute(const cli_command *cmd, const char *output, const char *special,
                     cli_tsv **br, cli_tsv **sp, int *code, int (*headers)(void *ctx),
                     int (*compute)(void *ctx), void *ctx) {
  if (cli_vary_open(cmd, output, special, br, sp) != 0) return CLI_EXIT_USAGE;
  if (headers(ctx) != 0) {
    cli_error(cmd, "header: %s", cli_tsv_message(*br));
    *code = CLI_EXIT_NUMERIC;
  }
  if (compute(ctx) != 0) *code = CLI_EXIT_NUMERIC;
  cli_vary_commit(cmd, *br, *sp, code);
  return *code;
}

int cli_vary_alloc_failed(const cli_command *cmd, const char *what, int st, const char *msg) {
  cli_error(cmd, "%s: %s (%s)", what, vf_strerror(st), msg);
  return CLI_EXIT_NUMERIC;
}

void cli_vary_box_ranges(vf_bd_params *bd, cli_option *opts, size_t nopt,
                         const double shear_range[2], const double visc_range[2]) {
  if (cli_find_option(opts, nopt, "shear-range")->given) {
    bd->shear_lo = shear_range[0];
    bd->shear_hi = shear_range[1];
  }
  if (cli_find_option(opts, nopt, "visc-range")->given) {
    bd->visc_lo = visc_range[0];
    bd->visc_hi = visc_range[1];
  }
}
