/* src/cli/cli_figtable.c -- figure tables as TSV (cli_figtable.h). */
#include "cli_figtable.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_tsv.h"

static int write_header(cli_tsv *w, const cli_command *cmd,
                        const cli_fig_param *params, size_t np,
                        const char *const *comments, size_t nc) {
  int bad = cli_tsv_header(w, cmd->name) != 0;
  for (size_t i = 0; i < np && !bad; i++)
    bad = params[i].text ? cli_tsv_param_text(w, params[i].name, params[i].text)
                         : cli_tsv_param(w, params[i].name, params[i].value);
  for (size_t i = 0; i < nc && !bad; i++)
    bad = cli_tsv_comment(w, "%s", comments[i]) != 0;
  return bad;
}

int cli_fig_table_write(const cli_command *cmd, const vf_fig_table *t,
                        const char *path, const cli_fig_param *params,
                        size_t nparams, const char *const *comments,
                        size_t ncomments) {
  char err[512];
  size_t ncol = vf_fig_table_ncol(t);
  const char *names[64];
  if (ncol == 0 || ncol > 64) {
    cli_error(cmd, "internal: table with %zu columns", ncol);
    return CLI_EXIT_NUMERIC;
  }
  cli_tsv *w = cli_tsv_open(path, err, sizeof err);
  if (!w) {
    cli_error(cmd, "%s", err);
    return CLI_EXIT_USAGE;
  }
  for (size_t j = 0; j < ncol; j++) names[j] = vf_fig_table_name(t, j);
  int bad = write_header(w, cmd, params, nparams, comments, ncomments);
  if (!bad) bad = cli_tsv_columns(w, names, ncol) != 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t) && !bad; i++)
    bad = cli_tsv_row(w, vf_fig_table_row(t, i)) != 0;
  if (bad) {
    cli_error(cmd, "writing '%s': %s", path, cli_tsv_message(w));
    cli_tsv_discard(w);
    return CLI_EXIT_NUMERIC;
  }
  if (cli_tsv_commit(w, err, sizeof err) != 0) {
    cli_error(cmd, "%s", err);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

int cli_fig_ensure_dir(const cli_command *cmd, const char *option,
                       const char *dir) {
  struct stat st;
  if (stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) return CLI_EXIT_OK;
  if (mkdir(dir, 0777) == 0) return CLI_EXIT_OK;
  cli_error(cmd, "%s: cannot create '%s': %s", option, dir, strerror(errno));
  return CLI_EXIT_USAGE;
}
