/* src/cli/cli_figtable.c -- figure tables as TSV (cli_figtable.h). */
/* realpath (POSIX.1-2008, XSI) */
#define _XOPEN_SOURCE 700

#include "cli_figtable.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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

/* ------------------------------------------------ published data */

#ifndef VESFLOW_DATA_REL
#define VESFLOW_DATA_REL "../share/vesflow/data"
#endif

static char *join3(const char *a, const char *b, const char *c) {
  size_t n = strlen(a) + strlen(b) + strlen(c) + 3;
  char *s = malloc(n);
  if (s) snprintf(s, n, "%s/%s/%s", a, b, c);
  return s;
}

static int readable_file(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, R_OK) == 0;
}

/* path without "." and ".." components and links (the name the table
 * header records); path itself if that fails.  Takes ownership. */
static char *canonical(char *path) {
  char *c = path ? realpath(path, NULL) : NULL;
  if (!c) return path;
  free(path);
  return c;
}

/* The directory of the running binary (/proc/self/exe), or "" */
static void exe_dir(char *dir, size_t len) {
  ssize_t n = readlink("/proc/self/exe", dir, len - 1);
  dir[n > 0 ? n : 0] = '\0';
  char *slash = strrchr(dir, '/');
  if (slash) *slash = '\0';
  else dir[0] = '\0';
}

char *cli_fig_data_file(const char *dir, const char *name, char *err,
                        size_t errlen) {
  if (dir) {
    char *p = join3(dir, ".", name);
    if (p && readable_file(p)) return canonical(p);
    snprintf(err, errlen, "no readable '%s' in '%s'", name, dir);
    free(p);
    return NULL;
  }
  char bin[4096];
  exe_dir(bin, sizeof bin);
  static const char *const rel[] = {VESFLOW_DATA_REL, "../data"};
  for (size_t k = 0; bin[0] && k < 2; k++) {
    char *p = join3(bin, rel[k], name);
    if (p && readable_file(p)) return canonical(p);
    free(p);
  }
  snprintf(err, errlen, "'%s' not found in %s/%s or %s/../data (give --data DIR)",
           name, bin, VESFLOW_DATA_REL, bin);
  return NULL;
}

/* "# columns:\tvstar\teta_in\teta_mb\tshear\tstate" (tabs or spaces) */
static int columns_ok(const char *line) {
  static const char *const want[] = {"vstar", "eta_in", "eta_mb", "shear", "state"};
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", line + strlen("# columns:"));
  char *save = NULL, *tok = strtok_r(buf, " \t\r\n", &save);
  for (size_t k = 0; k < 5; k++, tok = strtok_r(NULL, " \t\r\n", &save))
    if (!tok || strcmp(tok, want[k]) != 0) return 0;
  return tok == NULL;
}

static int parse_observation(char *line, cli_fig_observation *o) {
  double v[4];
  char *p = line, *end;
  for (int k = 0; k < 4; k++, p = end) {
    v[k] = strtod(p, &end);
    if (end == p || !isfinite(v[k])) return -1;
  }
  while (*p == ' ' || *p == '\t') p++;
  p[strcspn(p, " \t\r\n")] = '\0';
  if (strcmp(p, "swinging") != 0 && strcmp(p, "tumbling") != 0) return -1;
  *o = (cli_fig_observation){v[0], v[1], v[2], v[3], strcmp(p, "swinging") == 0};
  return 0;
}

int cli_fig_read_observations(const char *path, cli_fig_observation *out,
                              size_t cap, size_t *n, char *err, size_t errlen) {
  FILE *fp = fopen(path, "r");
  char line[1024];
  int have_columns = 0, bad = 0;
  size_t lineno = 0;
  *n = 0;
  if (!fp) {
    snprintf(err, errlen, "'%s': %s", path, strerror(errno));
    return -1;
  }
  while (!bad && fgets(line, sizeof line, fp)) {
    lineno++;
    if (strncmp(line, "# columns:", 10) == 0) bad = !(have_columns = columns_ok(line));
    else if (line[0] == '#' || line[strspn(line, " \t\r\n")] == '\0') continue;
    else bad = !have_columns || *n == cap || parse_observation(line, &out[*n]) != 0;
    if (!bad && line[0] != '#') (*n)++;
  }
  fclose(fp);
  if (bad || *n == 0) {
    snprintf(err, errlen, "'%s' line %zu: expected '# columns: vstar eta_in eta_mb "
             "shear state' then rows of 4 numbers and swinging|tumbling (at most %zu)",
             path, lineno, cap);
    return -1;
  }
  return 0;
}
