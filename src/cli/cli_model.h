/* src/cli/cli_model.h -- the steps every model command shares: check the
 * physical parameters with the library's own validator, build the shape
 * table and the model, and record the parameters in a table header. */
#ifndef VESFLOW_CLI_MODEL_H
#define VESFLOW_CLI_MODEL_H

#include "cli.h"
#include "cli_tsv.h"
#include "vesflow/model.h"

/* Names of the f3 readings, indexed by vf_f3_reading (for --f3). */
extern const char *const cli_f3_names[];
/* --reset-rule choices: "nearest", "paper" (NULL-terminated). */
extern const char *const cli_reset_rule_names[];
/* vf_reset_rule value of choice index i. */
int cli_reset_rule_value(int i);

/* vf_params_check with its message naming the option: CLI_EXIT_OK or
 * CLI_EXIT_USAGE (one line printed). */
int cli_model_check(const cli_command *cmd, const vf_params *p);

/* Validate p with vf_params_check, then allocate the table for p->vstar
 * and a model on it.  Returns CLI_EXIT_OK, CLI_EXIT_USAGE (parameters
 * rejected; message printed) or CLI_EXIT_NUMERIC (table build failed;
 * vf_strerror printed).  On success the caller frees *model then *table. */
int cli_model_setup(const cli_command *cmd, const vf_params *p,
                    vf_shape_table **table, vf_model **model);

/* Free what cli_model_setup allocated (either may be NULL). */
void cli_model_release(vf_shape_table *table, vf_model *model);

/* "# vstar = ...", eta_in, eta_mb, shear, kT, f3 lines. */
int cli_tsv_model_params(cli_tsv *w, const vf_params *p);

#endif
