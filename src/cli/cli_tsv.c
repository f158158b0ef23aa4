/* src/cli/cli_tsv.c -- the TSV writer (conventions in cli_tsv.h). */
#include "cli_tsv.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_output.h"
#include "vesflow/version.h"

/* Most columns a table may have (rows are checked against it). */
#define CLI_TSV_MAX_COLUMNS 64
/* Longest line: a full row of numbers (at most 24 characters each plus a
 * tab) or of words, or a comment. */
#define CLI_TSV_LINE_MAX (CLI_TSV_MAX_COLUMNS * 40 + 600)

struct cli_tsv {
  cli_output *out;
  char column[CLI_TSV_MAX_COLUMNS][32];
  size_t ncol;
  size_t nrows;     /* data rows accepted */
  size_t nreached;  /* of those, rows that reached the output */
  size_t nbuffered; /* accepted rows still in the output's buffer */
  char line[CLI_TSV_LINE_MAX];
  char message[256];
};

void cli_format_double(char *buf, size_t len, double v) {
  /* zero prints as 0 whatever its sign: -0 compares equal to 0, and a
   * reader of the table should not see a distinction the values lack */
  if (v == 0.0) {
    snprintf(buf, len, "0");
    return;
  }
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

cli_tsv *cli_tsv_open(const char *path, char *err, size_t errlen) {
  cli_tsv *w = calloc(1, sizeof *w);
  if (!w) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  w->out = cli_output_open(path, err, errlen);
  if (!w->out) {
    free(w);
    return NULL;
  }
  return w;
}

/* Count what reached the output after a write or flush that moved
 * cli_output_written from `before` (is_row: the last write was a row). */
static void count_reached(cli_tsv *w, size_t before, int is_row) {
  if (cli_output_written(w->out) == before) {
    w->nbuffered += (size_t)is_row;
    return;
  }
  /* the whole buffer went out, and only between two writes (cli_output.h):
   * every row before this line is out; this one too unless it is pending */
  w->nreached += w->nbuffered;
  w->nbuffered = 0;
  if (cli_output_pending(w->out) == 0) w->nreached += (size_t)is_row;
  else w->nbuffered = (size_t)is_row;
}

/* Write one complete line (is_row: a data row). */
static int emit_line(cli_tsv *w, const char *text, size_t len, int is_row) {
  size_t before = cli_output_written(w->out);
  if (cli_output_write(w->out, text, len) != 0)
    return set_message(w, "write error on '%s': %s", cli_output_name(w->out),
                       strerror(errno));
  count_reached(w, before, is_row);
  return 0;
}

static int emit_printf(cli_tsv *w, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static int emit_printf(cli_tsv *w, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(w->line, sizeof w->line, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n >= sizeof w->line) return set_message(w, "line too long");
  return emit_line(w, w->line, (size_t)n, 0);
}

int cli_tsv_header(cli_tsv *w, const char *command) {
  return emit_printf(w, "# vesflow %s %s\n", VESFLOW_VERSION, command);
}

int cli_tsv_param(cli_tsv *w, const char *name, double value) {
  char num[40];
  if (!isfinite(value))
    return set_message(w, "parameter %s is not finite", name);
  cli_format_double(num, sizeof num, value);
  return emit_printf(w, "# %s: %s\n", name, num);
}

int cli_tsv_param_text(cli_tsv *w, const char *name, const char *value) {
  return emit_printf(w, "# %s: %s\n", name, value);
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
  return emit_printf(w, "# %s\n", text);
}

/* Append s to w->line at *used; -1 if it does not fit. */
static int append(cli_tsv *w, size_t *used, const char *s) {
  size_t n = strlen(s);
  if (*used + n + 1 >= sizeof w->line) return -1;
  memcpy(w->line + *used, s, n + 1);
  *used += n;
  return 0;
}

int cli_tsv_columns(cli_tsv *w, const char *const *names, size_t ncol) {
  size_t used = 0;
  int bad = 0;
  if (ncol == 0 || ncol > CLI_TSV_MAX_COLUMNS)
    return set_message(w, "bad column count %zu", ncol);
  bad |= append(w, &used, "# columns:");
  for (size_t j = 0; j < ncol && !bad; j++) {
    snprintf(w->column[j], sizeof w->column[j], "%s", names[j]);
    bad |= append(w, &used, "\t") | append(w, &used, names[j]);
  }
  bad |= append(w, &used, "\n");
  if (bad) return set_message(w, "column names too long");
  w->ncol = ncol;
  return emit_line(w, w->line, used, 0);
}

cli_tsv_cell cli_tsv_num(double value) {
  cli_tsv_cell c = {value, NULL};
  return c;
}

cli_tsv_cell cli_tsv_word(const char *text) {
  cli_tsv_cell c = {0.0, text};
  return c;
}

cli_tsv_cell cli_tsv_opt(double value, int applies) {
  return applies ? cli_tsv_num(value) : cli_tsv_word(CLI_TSV_NA);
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
  size_t used = 0;
  if (w->ncol == 0) return set_message(w, "row written before columns");
  /* validate the whole row first so that a refused row leaves no trace */
  for (size_t j = 0; j < w->ncol; j++)
    if (check_cell(w, &cells[j], j) != 0) return -1;
  for (size_t j = 0; j < w->ncol; j++) {
    const char *text = cells[j].text;
    if (!text) {
      cli_format_double(num, sizeof num, cells[j].value);
      text = num;
    }
    if ((j && append(w, &used, "\t")) || append(w, &used, text))
      return set_message(w, "row %zu too long", w->nrows + 1);
  }
  if (append(w, &used, "\n")) return set_message(w, "row %zu too long", w->nrows + 1);
  if (emit_line(w, w->line, used, 1) != 0) return -1;
  w->nrows++;
  return 0;
}

int cli_tsv_row(cli_tsv *w, const double *values) {
  cli_tsv_cell cells[CLI_TSV_MAX_COLUMNS];
  if (w->ncol == 0) return set_message(w, "row written before columns");
  for (size_t j = 0; j < w->ncol; j++) cells[j] = cli_tsv_num(values[j]);
  return cli_tsv_row_cells(w, cells);
}

size_t cli_tsv_rows(cli_tsv *w) {
  size_t before = cli_output_written(w->out);
  if (cli_output_flush(w->out) == 0) count_reached(w, before, 0);
  return w->nreached;
}

const char *cli_tsv_message(const cli_tsv *w) { return w->message; }
const char *cli_tsv_path(const cli_tsv *w) { return cli_output_name(w->out); }

int cli_tsv_commit(cli_tsv *w, char *err, size_t errlen) {
  int status = cli_output_commit(w->out, err, errlen);
  free(w);
  return status;
}

void cli_tsv_discard(cli_tsv *w) {
  if (!w) return;
  cli_output_discard(w->out);
  free(w);
}
