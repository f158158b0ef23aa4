/* src/cli/cli_tsv.h -- the one table writer used by every command.
 *
 * File convention (documented in the README, "TSV tables"):
 *
 *   # vesflow 0.1.0 run                      <- version and command
 *   # vstar: 0.78                             <- every parameter, one a line
 *   # method: rk4                                ("# key: value", as in the
 *                                                engine's tables, cont_io.h)
 *   # columns:<TAB>t<TAB>alpha_D<TAB>theta<TAB>resets
 *   0<TAB>0.497853...<TAB>0.785398...<TAB>0   <- data rows
 *
 * Every non-data line starts with '#', so gnuplot, numpy.loadtxt, awk ... read
 * the numbers directly; the column names are the tab-separated fields after
 * "# columns:".  A number is printed with the fewest digits (15, 16 or 17
 * significant) that read back to the same double, so tables are exact.
 * A column may instead hold words naming a category (cli_tsv_row_cells:
 * fixed-point type "saddle", special-point label "HB", "-" for none), one
 * whitespace-free token per cell, so awk '$11 == "LP"' selects rows; a
 * number that does not apply to the row is the word "-" (CLI_TSV_NA).
 * Non-finite values are refused: cli_tsv_row returns an error and writes
 * nothing for that row.  A command that stops on a numerical failure adds a
 * "# error: ..." line and still commits what it computed.
 *
 * Output (cli_output.h).  A new path or a regular file is written to a
 * hidden temporary file in the same directory, fsync'ed and renamed over
 * the target by cli_tsv_commit; cli_tsv_discard removes it.  So a failed
 * run never leaves a partial file under the requested name, and an
 * unwritable path is detected by cli_tsv_open before anything is computed.
 * A symbolic link is resolved and its target replaced (the link stays); a
 * character device, FIFO or socket, and path NULL or "-" (stdout), are
 * written straight into (then nothing can be taken back); a directory is
 * refused. */
#ifndef VESFLOW_CLI_TSV_H
#define VESFLOW_CLI_TSV_H

#include <stddef.h>

typedef struct cli_tsv cli_tsv;

/* Open a table for `path` (NULL or "-" = stdout).  Returns NULL if the
 * target is refused or cannot be opened; err receives a one-line reason. */
cli_tsv *cli_tsv_open(const char *path, char *err, size_t errlen);

/* "# vesflow <version> <command>" -- call first. */
int cli_tsv_header(cli_tsv *w, const char *command);
/* "# name: value" with the round-trip format; refuses non-finite. */
int cli_tsv_param(cli_tsv *w, const char *name, double value);
int cli_tsv_param_text(cli_tsv *w, const char *name, const char *value);
/* "# <text>" (text must not contain a newline). */
int cli_tsv_comment(cli_tsv *w, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* "# columns:\t<name>\t..." -- fixes the number of values per row. */
int cli_tsv_columns(cli_tsv *w, const char *const *names, size_t ncol);
/* One data row of exactly ncol values.  Returns 0, or -1 if a value is not
 * finite (message names the column and row, nothing written) or on an I/O
 * error. */
int cli_tsv_row(cli_tsv *w, const double *values);

/* One cell of a mixed row: a number (text == NULL) or a word (text != NULL,
 * value ignored).  Words name categories (fixed-point type, special-point
 * label): non-empty, at most CLI_TSV_TEXT_MAX bytes, printable ASCII with no
 * tab, space, newline or leading '#', so every reader that splits on
 * white space still sees one field per column. */
typedef struct {
  double value;
  const char *text;
} cli_tsv_cell;
#define CLI_TSV_TEXT_MAX 31
/* Shorthands for building rows: {v, NULL} and {0, s}. */
cli_tsv_cell cli_tsv_num(double value);
cli_tsv_cell cli_tsv_word(const char *text);
/* The marker of a number that does not apply to the row (l1 off a Hopf
 * point, the fold coefficient off a fold, omega at a fold): the same "-"
 * as in the engine's tables (cont/cont_io.h).  Never 0, which is a value
 * (l1 = 0 at a generalised-Hopf point). */
#define CLI_TSV_NA "-"
/* cli_tsv_num(value) if applies, else the word CLI_TSV_NA.  An applicable
 * value that is not finite is refused by the row writer as usual. */
cli_tsv_cell cli_tsv_opt(double value, int applies);
/* One data row of exactly ncol cells.  Same contract as cli_tsv_row: the
 * whole row is validated first (numbers finite, words as above); a refused
 * row returns -1 with a message naming the column and row and writes
 * nothing. */
int cli_tsv_row_cells(cli_tsv *w, const cli_tsv_cell *cells);

/* Flush what is buffered and return the number of data rows that reached
 * the output (its temporary file, or the stream): rows still buffered when
 * a write failed are not counted. */
size_t cli_tsv_rows(cli_tsv *w);
/* Message of the last failure ("" if none). */
const char *cli_tsv_message(const cli_tsv *w);
/* Path shown in messages ("stdout" for stdout). */
const char *cli_tsv_path(const cli_tsv *w);

/* Flush, close and rename onto the target; frees w.  Returns 0, or -1 with
 * a one-line reason in err (the temporary file is then removed). */
int cli_tsv_commit(cli_tsv *w, char *err, size_t errlen);
/* Close and remove the temporary file; frees w.  NULL is a no-op. */
void cli_tsv_discard(cli_tsv *w);

/* Format v with the fewest significant digits (15..17) that round-trip;
 * used for rows and parameters, exposed for other writers (plots). */
void cli_format_double(char *buf, size_t len, double v);

#endif
