/* src/cli/cli_model.c -- shared model set-up of the commands (cli_model.h). */
#include "cli_model.h"

#include "vesflow/dynamics.h"

#include <string.h>

#include "vesflow/status.h"

const char *const cli_f3_names[] = {"deviatoric", "full", NULL};
const char *const cli_reset_rule_names[] = {"nearest", "paper", NULL};
const char *const cli_model_names[] = {"ellipsoid", "qs-harmonic", "qs-cubic",
                                       "fixed-shape", NULL};
const char *const cli_friction_names[] = {"ks", "qs-mb", NULL};

int cli_reset_rule_value(int i) { return i == 1 ? VF_RESET_PAPER : VF_RESET_NEAREST; }

/* The option behind each vf_params field, so that a message of
 * vf_params_check ("vstar must lie in ...") can name what the user typed. */
static const struct {
  const char *field;
  const char *option;
} param_options[] = {{"vstar", "--vstar"}, {"eta_in", "--eta-in"},
                     {"eta_mb", "--eta-mb"}, {"shear", "--shear"},
                     {"kT", "--kT"}, {"model", "--model"},
                     {"friction", "--friction"}, {"alpha_fixed", "--alpha-fixed"}};

static const char *option_of_message(const char *msg) {
  for (size_t i = 0; i < sizeof param_options / sizeof param_options[0]; i++) {
    size_t n = strlen(param_options[i].field);
    if (strncmp(msg, param_options[i].field, n) == 0 &&
        (msg[n] == ' ' || msg[n] == '*' || msg[n] == ':'))
      return param_options[i].option;
  }
  return NULL;
}

int cli_model_check(const cli_command *cmd, const vf_params *p) {
  char msg[256] = "";
  /* the CLI ranges are checked by cli_parse; the library has the last word
   * (e.g. the V* range the shape table supports) */
  if (vf_params_check(p, msg, sizeof msg) != VF_SUCCESS) {
    const char *opt = option_of_message(msg);
    cli_error(cmd, "%s rejected by the model: %s", opt ? opt : "parameters",
              msg[0] ? msg : "invalid");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

int cli_model_setup(const cli_command *cmd, const vf_params *p,
                    vf_shape_table **table, vf_model **model) {
  int status = VF_SUCCESS;
  *table = NULL;
  *model = NULL;
  if (cli_model_check(cmd, p) != CLI_EXIT_OK) return CLI_EXIT_USAGE;
  *table = vf_shape_table_alloc(p->vstar, NULL, &status);
  if (!*table) {
    cli_error(cmd, "--vstar %g: shape table: %s", p->vstar,
              vf_strerror(status));
    return status == VF_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_NUMERIC;
  }
  *model = vf_model_alloc(*table, p, &status);
  if (!*model && p->level == VF_MODEL_FIXED_SHAPE && status == VF_EINVAL) {
    cli_error(cmd, "--alpha-fixed must be 0 or in (0, %.17g) (the shape family's "
                   "alpha_max at --vstar %g), got %g",
              vf_shape_table_alpha_max(*table), p->vstar, p->alpha_fixed);
    vf_shape_table_free(*table);
    *table = NULL;
    return CLI_EXIT_USAGE;
  }
  if (!*model) {
    cli_error(cmd, "model: %s", vf_strerror(status));
    vf_shape_table_free(*table);
    *table = NULL;
    return status == VF_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

void cli_model_release(vf_shape_table *table, vf_model *model) {
  if (model) vf_model_free(model);
  if (table) vf_shape_table_free(table);
}

int cli_tsv_model_params(cli_tsv *w, const vf_params *p) {
  int bad = 0;
  bad |= cli_tsv_param(w, "vstar", p->vstar);
  bad |= cli_tsv_param(w, "eta_in", p->eta_in);
  bad |= cli_tsv_param(w, "eta_mb", p->eta_mb);
  bad |= cli_tsv_param(w, "shear", p->shear);
  bad |= cli_tsv_param(w, "kT", p->kT);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[p->f3]);
  bad |= cli_tsv_model_level(w, p);
  return bad ? -1 : 0;
}

int cli_tsv_model_level(cli_tsv *w, const vf_params *p) {
  int bad = 0;
  if (p->level != VF_MODEL_ELLIPSOID)
    bad |= cli_tsv_param_text(w, "model", cli_model_names[p->level]);
  if (p->friction != VF_FRICTION_KS)
    bad |= cli_tsv_param_text(w, "friction", cli_friction_names[p->friction]);
  if (p->level == VF_MODEL_FIXED_SHAPE && p->alpha_fixed != 0)
    bad |= cli_tsv_param(w, "alpha_fixed", p->alpha_fixed);
  return bad ? -1 : 0;
}

int cli_model_check_vstars(const cli_command *cmd, const vf_params *p,
                           const double *vstar, size_t n) {
  int code = CLI_EXIT_OK;
  for (size_t k = 0; k < n && code == CLI_EXIT_OK; k++) {
    vf_params at = *p;
    at.vstar = vstar[k];
    vf_shape_table *table;
    vf_model *model;
    code = cli_model_setup(cmd, &at, &table, &model);
    cli_model_release(table, model);
  }
  return code;
}

size_t cli_fig_model_params(const vf_params *p, cli_fig_param par[3]) {
  size_t n = 0;
  if (p->level != VF_MODEL_ELLIPSOID)
    par[n++] = (cli_fig_param){"model", 0, cli_model_names[p->level]};
  if (p->friction != VF_FRICTION_KS)
    par[n++] = (cli_fig_param){"friction", 0, cli_friction_names[p->friction]};
  if (p->level == VF_MODEL_FIXED_SHAPE && p->alpha_fixed != 0)
    par[n++] = (cli_fig_param){"alpha_fixed", p->alpha_fixed, NULL};
  return n;
}
