/* src/cli/cli_figtable.h -- write a figure table (vesflow/figures.h) as a
 * TSV through the one table writer (cli_tsv.h), with its parameters in the
 * header; shared by `vesflow phase-diagram` and `vesflow paper`. */
#ifndef VESFLOW_CLI_FIGTABLE_H
#define VESFLOW_CLI_FIGTABLE_H

#include <stddef.h>

#include "cli.h"
#include "vesflow/figures.h"

/* One "# name: value" header line: text if non-NULL, else value. */
typedef struct {
  const char *name;
  double value;
  const char *text;
} cli_fig_param;

/* Write table t to path with "# vesflow <version> <command>", the params,
 * the comment lines (each written as "# <line>") and the columns.  Returns
 * CLI_EXIT_OK, CLI_EXIT_USAGE (path not writable, nothing written) or
 * CLI_EXIT_NUMERIC (a write failed; the temporary file is removed).
 * Messages go to stderr through cli_error. */
int cli_fig_table_write(const cli_command *cmd, const vf_fig_table *t,
                        const char *path, const cli_fig_param *params,
                        size_t nparams, const char *const *comments,
                        size_t ncomments);

/* Make directory dir if it does not exist (one level).  CLI_EXIT_OK or
 * CLI_EXIT_USAGE with a message naming the option. */
int cli_fig_ensure_dir(const cli_command *cmd, const char *option,
                       const char *dir);

/* ---- published data (data/README.md) ----
 * The folder is, in this order: the --data DIR given (dir != NULL), else
 * the installed copy relative to the binary (<bindir>/VESFLOW_DATA_REL,
 * i.e. <prefix>/share/vesflow/data), else the checkout's data/ seen from a
 * build directory inside it (<bindir>/../data). */

/* The path of file `name` in the data folder (malloc'd; caller frees), or
 * NULL with the reason in err (with dir given: that dir has no readable
 * `name`; without: no candidate folder has it). */
char *cli_fig_data_file(const char *dir, const char *name, char *err,
                        size_t errlen);

/* One observation of data/kantsler_steinberg_2006.tsv. */
typedef struct {
  double vstar, eta_in, eta_mb, shear;
  int swinging; /* 1 swinging, 0 tumbling */
} cli_fig_observation;

/* Read up to cap observations from path (columns vstar eta_in eta_mb shear
 * state, state "swinging" or "tumbling", every number finite).  0, or -1
 * with the file, line and reason in err. */
int cli_fig_read_observations(const char *path, cli_fig_observation *out,
                              size_t cap, size_t *n, char *err, size_t errlen);

#endif
