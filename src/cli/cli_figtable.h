/* src/cli/cli_figtable.h -- write a figure table (vesflow/figures.h) as a
 * TSV through the one table writer (cli_tsv.h), with its parameters in the
 * header; shared by `vesflow phase-diagram` and `vesflow paper`. */
#ifndef VESFLOW_CLI_FIGTABLE_H
#define VESFLOW_CLI_FIGTABLE_H

#include <stddef.h>

#include "cli.h"
#include "vesflow/figures.h"

/* One "# name = value" header line: text if non-NULL, else value. */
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

#endif
