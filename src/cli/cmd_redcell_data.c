/* src/cli/cmd_redcell_data.c -- read a published table of data/ by column
 * names (data/README.md: '#' header lines, "# columns:", tab-separated rows). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_figtable.h"
#include "cmd_redcell.h"

/* Split line at tabs into out[] (at most cap fields); returns the count or
 * -1 if a field is too long or there are too many. */
static int split_tabs(char *line, char out[][RC_CELL], size_t cap) {
  size_t n = 0;
  line[strcspn(line, "\r\n")] = '\0';
  for (char *p = line;; n++) {
    size_t len = strcspn(p, "\t");
    if (n >= cap || len >= RC_CELL) return -1;
    memcpy(out[n], p, len);
    out[n][len] = '\0';
    if (p[len] == '\0') return (int)n + 1;
    p += len + 1;
  }
}

static void add_header(rc_data *d, const char *line) {
  size_t used = strlen(d->header);
  if (used + strlen(line) + 1 < sizeof d->header) strcat(d->header, line);
}

static int read_lines(FILE *fp, rc_data *d, char *err, size_t len) {
  char line[2048];
  size_t lineno = 0;
  while (fgets(line, sizeof line, fp)) {
    lineno++;
    if (strncmp(line, "# columns:\t", 11) == 0) {
      int n = split_tabs(line + 11, d->names, RC_MAX_COLS);
      if (n <= 0) break;
      d->ncols = (size_t)n;
    } else if (line[0] == '#') {
      add_header(d, line);
    } else if (line[strspn(line, " \t\r\n")] != '\0') {
      if (d->ncols == 0 || d->nrows >= RC_MAX_ROWS) break;
      int n = split_tabs(line, d->cells[d->nrows], RC_MAX_COLS);
      if (n != (int)d->ncols) break;
      d->nrows++;
    }
  }
  if (!feof(fp) || d->ncols == 0 || d->nrows == 0) {
    snprintf(err, len, "'%s' line %zu: not a data table with '# columns:' and "
                       "%zu fields a row", d->path, lineno, d->ncols);
    return -1;
  }
  return 0;
}

int rc_data_load(const char *dir, const char *name, rc_data *d, char *err, size_t len) {
  memset(d, 0, sizeof *d);
  char *path = cli_fig_data_file(dir, name, err, len);
  if (!path) return -1;
  snprintf(d->path, sizeof d->path, "%s", path);
  free(path);
  FILE *fp = fopen(d->path, "r");
  if (!fp) {
    snprintf(err, len, "'%s': %s", d->path, strerror(errno));
    return -1;
  }
  int r = read_lines(fp, d, err, len);
  fclose(fp);
  return r;
}

int rc_data_col(const rc_data *d, const char *name) {
  for (size_t j = 0; j < d->ncols; j++)
    if (strcmp(d->names[j], name) == 0) return (int)j;
  return -1;
}

int rc_data_num(const rc_data *d, size_t row, const char *name, double *v) {
  int j = rc_data_col(d, name);
  if (j < 0 || row >= d->nrows) return -1;
  const char *text = d->cells[row][j];
  char *end = NULL;
  errno = 0;
  double x = strtod(text, &end);
  if (end == text || *end != '\0' || errno || !isfinite(x)) return -1;
  *v = x;
  return 0;
}
