/* src/cli/cli_vary.h -- the pieces shared by the commands that continue the
 * model in one varied parameter (continue, cycles) and by those that cover a
 * (viscosity, shear) box (boundary, compare): the --vary names, the checks
 * of --from/--to against the varied option's own range and the model's check
 * at the far end, the branch / special-point table pair (open, emit, commit)
 * and the box ranges given on the command line. */
#ifndef VESFLOW_CLI_VARY_H
#define VESFLOW_CLI_VARY_H

#include <stddef.h>

#include "cli.h"
#include "cli_tsv.h"
#include "vesflow/boundary.h"
#include "vesflow/model.h"

/* --vary choices (NULL-terminated) and the column / header name of each,
 * both indexed by vf_param_id. */
extern const char *const cli_vary_names[];
extern const char *const cli_vary_column[];

/* The option-table entries of the varied parameter and its range (int
 * *vary, double *from, double *to), ... */
#define CLI_OPTIONS_VARY(vary, from, to)                                                   \
  {"vary", 0, CLI_OPT_CHOICE, "P", "the continuation parameter: shear, eta-in or eta-mb",  \
   0, 0, 0, cli_vary_names, (vary), 1, 0, NULL, 0, NULL},                                  \
  {"from", 0, CLI_OPT_DOUBLE, "A", "start value of the varied parameter", 0, 0,            \
   CLI_LO_CLOSED, NULL, (from), 1, 0, NULL, 0, "and within the range of the --vary option"}, \
  {"to", 0, CLI_OPT_DOUBLE, "B", "end value of the varied parameter (!= --from)", 0, 0,     \
   CLI_LO_CLOSED, NULL, (to), 1, 0, NULL, 0, "and within the range of the --vary option"}

/* ... the three flow parameters of vf_params *p (one of them varied, so
 * not to be given) and the f3 reading (int *f3) ... */
#define CLI_OPTIONS_VARY_FIXED(p, f3)                                                       \
  CLI_OPTION_ETA_IN(&(p)->eta_in, "inner viscosity eta_in* (unless varied)"),               \
  CLI_OPTION_ETA_MB(&(p)->eta_mb, "membrane viscosity eta_mb* (unless varied)"),            \
  CLI_OPTION_SHEAR(&(p)->shear, "reduced shear rate gamma_dot* (unless varied)", 1, 0),     \
  CLI_OPTION_F3(f3)

/* ... and the two tables (const char **output, **special). */
#define CLI_OPTIONS_VARY_TABLES(output, special)                                            \
  {"output", 'o', CLI_OPT_STRING, "FILE", "write the branch table to FILE (atomically)", 0, \
   0, 0, NULL, (output), 0, 0, "stdout", 0, NULL},                                          \
  {"special", 0, CLI_OPT_STRING, "FILE", "write the special-point table to FILE", 0, 0, 0,  \
   NULL, (special), 0, 0, "none", 0, NULL}

/* The varied parameter `which` (vf_param_id) of *p set to value. */
void cli_vary_set(vf_params *p, int which, double value);

/* After cli_parse: --from != --to, both > 0 for --vary shear (and with
 * log_scale), the varied option itself not given, and both ends within the
 * varied option's own range, as if typed to it; then -o and --special
 * (special may be NULL) not the same file.  CLI_PARSE_OK or CLI_PARSE_ERROR
 * (one line printed). */
int cli_vary_check(const cli_command *cmd, cli_option *opts, size_t nopt, int vary,
                   double from, double to, int log_scale, const char *output,
                   const char *special);

/* The model's own check of p with the varied parameter at --to (p holds
 * the --from value): CLI_EXIT_OK, else CLI_EXIT_USAGE with one line. */
int cli_vary_check_to(const cli_command *cmd, const vf_params *p, int vary, double to);

/* The model of *p for a run from --from to --to: the varied parameter of
 * *p set to from, the table and model set up (cli_model_setup) and the far
 * end checked (cli_vary_check_to).  CLI_EXIT_OK with *table and *model to
 * release (cli_model_release), else the exit code, nothing left allocated. */
int cli_vary_model_setup(const cli_command *cmd, vf_params *p, int vary, double from, double to,
                         vf_shape_table **table, vf_model **model);

/* Column names with "PARAM" replaced by the varied parameter's column. */
void cli_vary_column_names(const char *const *cols, size_t ncol, int vary,
                           const char **names);

/* The table header's common start: the command, the model parameters,
 * vary, from, to. Nonzero if a line could not be written. */
int cli_vary_header(cli_tsv *w, const char *command, const vf_params *p, int vary, double from,
                    double to);

/* The pair of tables: *br from output (NULL = stdout), *sp from special
 * unless NULL.  0, or -1 with one line printed and nothing left open. */
int cli_vary_open(const cli_command *cmd, const char *output, const char *special, cli_tsv **br,
                  cli_tsv **sp);

/* One row into w; on failure the reason is printed, *code set to
 * CLI_EXIT_NUMERIC and -1 returned. */
int cli_vary_emit(const cli_command *cmd, cli_tsv *w, const cli_tsv_cell *row, int *code);

/* Commit both tables (either may be NULL); a failure is printed and sets
 * *code to CLI_EXIT_NUMERIC. */
void cli_vary_commit(const cli_command *cmd, cli_tsv *br, cli_tsv *sp, int *code);

/* A run once its workspace exists: the tables opened (cli_vary_open),
 * headers(ctx) written (nonzero: "header:" failure, exit 1, the run goes
 * on), compute(ctx) (nonzero: exit 1), both tables committed.  Returns the
 * exit code: CLI_EXIT_USAGE if a table could not be opened, else *code
 * (CLI_EXIT_NUMERIC after any failure). */
int cli_vary_execute(const cli_command *cmd, const char *output, const char *special,
                     cli_tsv **br, cli_tsv **sp, int *code, int (*headers)(void *ctx),
                     int (*compute)(void *ctx), void *ctx);

/* The workspace of `what` could not be allocated (status st, reason msg):
 * one line, and CLI_EXIT_NUMERIC. */
int cli_vary_alloc_failed(const cli_command *cmd, const char *what, int st, const char *msg);

/* The --shear-range and --visc-range given on the command line over the
 * plane's defaults in *bd (options named so in opts). */
void cli_vary_box_ranges(vf_bd_params *bd, cli_option *opts, size_t nopt,
                         const double shear_range[2], const double visc_range[2]);

#endif
