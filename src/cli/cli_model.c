/* src/cli/cli_model.c -- shared model set-up of the commands (cli_model.h). */
#include "cli_model.h"

#include "vesflow/status.h"

const char *const cli_f3_names[] = {"deviatoric", "full", NULL};

int cli_model_setup(const cli_command *cmd, const vf_params *p,
                    vf_shape_table **table, vf_model **model) {
  char msg[256] = "";
  int status = VF_SUCCESS;
  *table = NULL;
  *model = NULL;
  /* the CLI ranges are checked by cli_parse; the library has the last word
   * (e.g. the V* range the shape table supports) */
  if (vf_params_check(p, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(cmd, "%s", msg[0] ? msg : "invalid parameters");
    return CLI_EXIT_USAGE;
  }
  *table = vf_shape_table_alloc(p->vstar, NULL, &status);
  if (!*table) {
    cli_error(cmd, "shape table for V* = %g: %s", p->vstar,
              vf_strerror(status));
    return status == VF_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_NUMERIC;
  }
  *model = vf_model_alloc(*table, p, &status);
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
  return bad ? -1 : 0;
}
