/* src/cli/cli_model.h -- the steps every model command shares: check the
 * physical parameters with the library's own validator, build the shape
 * table and the model, and record the parameters in a table header. */
#ifndef VESFLOW_CLI_MODEL_H
#define VESFLOW_CLI_MODEL_H

#include "cli.h"
#include "cli_figtable.h"
#include "cli_tsv.h"
#include "vesflow/model.h"

/* Names of the f3 readings, indexed by vf_f3_reading (for --f3). */
extern const char *const cli_f3_names[];
/* Names of the model levels, indexed by vf_model_level (for --model), and
 * of the frictions, indexed by vf_friction (for --friction). */
extern const char *const cli_model_names[];
extern const char *const cli_friction_names[];

/* The model-level entries of a model command's option table: --model,
 * --friction and --alpha-fixed, written straight into the vf_params *p
 * (defaults: ellipsoid, ks, 0 = the rest prolate; docs/model_levels.md). */
#define CLI_OPTIONS_MODEL(p)                                                            \
  {"model", 0, CLI_OPT_CHOICE, "M",                                                    \
   "model level: ellipsoid (Eqs. 6-7), qs-harmonic, qs-cubic (Eqs. 2-5), fixed-shape",  \
   0, 0, 0, cli_model_names, (int *)&(p)->level, 0, 0, "ellipsoid", 0, NULL},          \
  {"friction", 0, CLI_OPT_CHOICE, "R",                                                 \
   "shape friction of A0, A1: ks (32 + 23 eta_in*) or qs-mb (+ 16 eta_mb*)", 0, 0, 0,   \
   cli_friction_names, (int *)&(p)->friction, 0, 0, "ks", 0, NULL},                     \
  {"alpha-fixed", 0, CLI_OPT_DOUBLE, "A",                                              \
   "fixed-shape level: the frozen alpha_D (0 = the rest prolate)", 0, 1,                \
   CLI_LO_CLOSED | CLI_HI_OPEN, NULL, &(p)->alpha_fixed, 0, 0, "0", 0,                 \
   "alpha_D of an ellipsoid; below the family's alpha_max, checked by the model"}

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

/* The model, friction and alpha_fixed lines alone (for commands that
 * write their own parameter lines); nothing for the defaults. */
int cli_tsv_model_level(cli_tsv *w, const vf_params *p);

/* cli_model_setup's checks (a model of p built and released) at each of
 * the n reduced volumes vstar[] in turn, for commands that compute several
 * V*: CLI_EXIT_OK, or the first failure (one line printed). */
int cli_model_check_vstars(const cli_command *cmd, const vf_params *p,
                           const double *vstar, size_t n);

/* The model, friction and alpha_fixed lines of a figure table's header
 * (cli_figtable.h) into par[0..2], only where they differ from the
 * defaults (as cli_tsv_model_level); returns their number. */
size_t cli_fig_model_params(const vf_params *p, cli_fig_param par[3]);

/* Free what cli_model_setup allocated (either may be NULL). */
void cli_model_release(vf_shape_table *table, vf_model *model);

/* "# vstar: ...", eta_in, eta_mb, shear, kT, f3 lines, then model,
 * friction and alpha_fixed lines only where they differ from the defaults
 * (so that a default run writes the same header as before levels existed). */
int cli_tsv_model_params(cli_tsv *w, const vf_params *p);

#endif
