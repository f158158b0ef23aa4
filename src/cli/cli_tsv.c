/* src/cli/cli_tsv.c -- the TSV writer (conventions in cli_tsv.h). */
#include "cli_tsv.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vesflow/version.h"

/* Longest path we build for the temporary file. */
#define CLI_TSV_PATH_MAX 4096
/* Most columns a table may have (rows are checked against it). */
#define CLI_TSV_MAX_COLUMNS 64

struct cli_tsv {
  FILE *fp;
  int is_stdout;
  char target[CLI_TSV_PATH_MAX];
  char temp[CLI_TSV_PATH_MAX];
  char column[CLI_TSV_MAX_COLUMNS][32];
  size_t ncol;
  size_t nrows;
  char message[256];
};

void cli_format_double(char *buf, size_t len, double v) {
  /* 17 significant digits always round-trip a binary64; fewer are tried
   * first so that 0.78 prints as 0.78. */
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, len, "%.*g", digits, v);
    if (strtod(buf, NULL) == v) return;
  }
}

static int set_message(cli_tsv *w, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(w->message, sizeof w->message, fmt, ap);
  va_end(ap);
  return -1;
}

/* Temporary name in the target's directory: dir/.base.tmp.<pid>.<k>. */
static int temp_name(char *out, size_t len, const char *target, int k) {
  const char *slash = strrchr(target, '/');
  int dirlen = slash ? (int)(slash - target + 1) : 0;
  const char *base = slash ? slash + 1 : target;
  int n = snprintf(out, len, "%.*s.%s.tmp.%ld.%d", dirlen, target, base,
                   (long)getpid(), k);
  return n > 0 && (size_t)n < len ? 0 : -1;
}

/* Create the temporary file with O_EXCL (never clobber anything) and mode
 * 0666 filtered by the umask, like an ordinary fopen(path, "w"). */
static FILE *create_temp(cli_tsv *w) {
  for (int k = 0; k < 100; k++) {
    if (temp_name(w->temp, sizeof w->temp, w->target, k) != 0) {
      errno = ENAMETOOLONG;
      return NULL;
    }
    int fd = open(w->temp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd >= 0) {
      FILE *fp = fdopen(fd, "w");
      if (!fp) {
        close(fd);
        unlink(w->temp);
      }
      return fp;
    }
    if (errno != EEXIST) return NULL;
  }
  return NULL;
}

cli_tsv *cli_tsv_open(const char *path, char *err, size_t errlen) {
  cli_tsv *w = calloc(1, sizeof *w);
  if (!w) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  if (!path || strcmp(path, "-") == 0) {
    w->fp = stdout;
    w->is_stdout = 1;
    snprintf(w->target, sizeof w->target, "stdout");
    return w;
  }
  if (strlen(path) + 1 > sizeof w->target) {
    snprintf(err, errlen, "output path too long");
    free(w);
    return NULL;
  }
  snprintf(w->target, sizeof w->target, "%s", path);
  /* the final rename would fail: say so now, before anything is computed */
  struct stat st;
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "cannot write '%s': is a directory", path);
    free(w);
    return NULL;
  }
  w->fp = create_temp(w);
  if (!w->fp) {
    snprintf(err, errlen, "cannot write '%s': %s", path, strerror(errno));
    free(w);
    return NULL;
  }
  return w;
}

static int io_check(cli_tsv *w, int printed) {
  if (printed < 0 || ferror(w->fp))
    return set_message(w, "write error on '%s'", w->target);
  return 0;
}

int cli_tsv_header(cli_tsv *w, const char *command) {
  return io_check(w, fprintf(w->fp, "# vesflow %s %s\n", VESFLOW_VERSION,
                             command));
}

int cli_tsv_param(cli_tsv *w, const char *name, double value) {
  char num[40];
  if (!isfinite(value))
    return set_message(w, "parameter %s is not finite", name);
  cli_format_double(num, sizeof num, value);
  return io_check(w, fprintf(w->fp, "# %s = %s\n", name, num));
}

int cli_tsv_param_text(cli_tsv *w, const char *name, const char *value) {
  return io_check(w, fprintf(w->fp, "# %s = %s\n", name, value));
}

int cli_tsv_comment(cli_tsv *w, const char *fmt, ...) {
  char text[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  /* one comment = one line, whatever the caller's text contains */
  for (char *c = text; *c; c++)
    if (*c == '\n' || *c == '\r') *c = ' ';
  return io_check(w, fprintf(w->fp, "# %s\n", text));
}

int cli_tsv_columns(cli_tsv *w, const char *const *names, size_t ncol) {
  if (ncol == 0 || ncol > CLI_TSV_MAX_COLUMNS)
    return set_message(w, "bad column count %zu", ncol);
  int printed = fprintf(w->fp, "# columns:");
  for (size_t j = 0; j < ncol && printed >= 0; j++) {
    snprintf(w->column[j], sizeof w->column[j], "%s", names[j]);
    printed = fprintf(w->fp, "\t%s", names[j]);
  }
  if (printed >= 0) printed = fprintf(w->fp, "\n");
  w->ncol = ncol;
  return io_check(w, printed);
}

cli_tsv_cell cli_tsv_num(double value) {
  cli_tsv_cell c = {value, NULL};
  return c;
}

cli_tsv_cell cli_tsv_word(const char *text) {
  cli_tsv_cell c = {0.0, text};
  return c;
}

/* A word cell must stay one whitespace-free field and must not look like a
 * comment line (see cli_tsv_cell). */
static int word_ok(const char *text) {
  size_t n = strlen(text);
  if (n == 0 || n > CLI_TSV_TEXT_MAX || text[0] == '#') return 0;
  for (size_t i = 0; i < n; i++)
    if (text[i] <= ' ' || text[i] > '~') return 0;
  return 1;
}

static int check_cell(cli_tsv *w, const cli_tsv_cell *c, size_t j) {
  if (c->text && !word_ok(c->text))
    return set_message(w, "refusing malformed word '%.40s' in column %s, row %zu", c->text,
                       w->column[j], w->nrows + 1);
  if (!c->text && !isfinite(c->value))
    return set_message(w, "refusing non-finite value %g in column %s, row %zu", c->value,
                       w->column[j], w->nrows + 1);
  return 0;
}

int cli_tsv_row_cells(cli_tsv *w, const cli_tsv_cell *cells) {
  char num[40];
  int printed = 0;
  if (w->ncol == 0) return set_message(w, "row written before columns");
  /* validate the whole row first so that a refused row leaves no trace */
  for (size_t j = 0; j < w->ncol; j++)
    if (check_cell(w, &cells[j], j) != 0) return -1;
  for (size_t j = 0; j < w->ncol && printed >= 0; j++) {
    const char *text = cells[j].text;
    if (!text) {
      cli_format_double(num, sizeof num, cells[j].value);
      text = num;
    }
    printed = fprintf(w->fp, j ? "\t%s" : "%s", text);
  }
  if (printed >= 0) printed = fprintf(w->fp, "\n");
  if (io_check(w, printed) != 0) return -1;
  w->nrows++;
  return 0;
}

int cli_tsv_row(cli_tsv *w, const double *values) {
  cli_tsv_cell cells[CLI_TSV_MAX_COLUMNS];
  if (w->ncol == 0) return set_message(w, "row written before columns");
  for (size_t j = 0; j < w->ncol; j++) cells[j] = cli_tsv_num(values[j]);
  return cli_tsv_row_cells(w, cells);
}

size_t cli_tsv_rows(const cli_tsv *w) { return w->nrows; }
const char *cli_tsv_message(const cli_tsv *w) { return w->message; }
const char *cli_tsv_path(const cli_tsv *w) { return w->target; }

int cli_tsv_commit(cli_tsv *w, char *err, size_t errlen) {
  int status = 0;
  if (w->is_stdout) {
    if (fflush(stdout) != 0 || ferror(stdout)) {
      snprintf(err, errlen, "write error on stdout");
      status = -1;
    }
    free(w);
    return status;
  }
  int failed = ferror(w->fp) != 0;
  failed |= fclose(w->fp) != 0;
  if (failed) {
    snprintf(err, errlen, "write error on '%s'", w->target);
    unlink(w->temp);
    status = -1;
  } else if (rename(w->temp, w->target) != 0) {
    snprintf(err, errlen, "cannot rename onto '%s': %s", w->target,
             strerror(errno));
    unlink(w->temp);
    status = -1;
  }
  free(w);
  return status;
}

void cli_tsv_discard(cli_tsv *w) {
  if (!w) return;
  if (!w->is_stdout) {
    fclose(w->fp);
    unlink(w->temp);
  } else {
    fflush(stdout);
  }
  free(w);
}
