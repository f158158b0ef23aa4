/* cont_tsv.h -- private: the one TSV writer of the engine's tables
 * (cont_io.c, cont_codim2.c, cont_po_io.c).
 *
 * Dialect (the same as the vesflow command's tables, README "TSV tables";
 * documented for users in cont/cont_io.h):
 *   # cont-branch 2                      format name and version, first line
 *   # n: 2                               "# key: value" lines (dimensions,
 *   # units: ...                           indices, units, the meaning of
 *   # legend: ...                          the columns)
 *   # columns:<TAB>row<TAB>p0<TAB>...    the column names
 *   0<TAB>1.5<TAB>...                    data rows
 *   # warning: row R column C: ...       after the rows
 *   # stopped: <reason>                  footer
 * Every non-data line starts with '#'.
 *
 * Cells: a table never holds nan or inf.  A number is written with %.15g;
 * a value that does not apply to the row (omega at a fold, l1 off a Hopf
 * point, tf_hopf for n = 1, ...) is written "-"; a value that applies but
 * came out non-finite (a numerical failure) is also written "-" and, in a
 * second pass over the rows, named in a "# warning: row R column C: ..."
 * comment line after the data.  The writers therefore emit every row twice
 * through the same function: once with warn_pass = 0 (the cells) and once
 * with warn_pass = 1 (only the warnings), so the rule deciding what applies
 * lives in one place and nothing is allocated. */
#ifndef CONT_TSV_H
#define CONT_TSV_H

#include <stddef.h>
#include <stdio.h>

#include "cont/cont_curve.h"

/* Version of every engine table format (the "# <format> <version>" line). */
#define CONT_TSV_VERSION 2

typedef struct {
  FILE *fp;
  int warn_pass; /* 0: write cells; 1: write warning lines only */
  int row;       /* row number named in warnings */
  int nwarn;     /* warnings written so far */
} cont_tsv;

/* "# <format> <CONT_TSV_VERSION>", then "# units: ..." (the engine does not
 * rescale: every number is in the problem's own units). */
void cont_tsv_format(FILE *fp, const char *format);
/* "# key: value" with an integer value. */
void cont_tsv_key_int(FILE *fp, const char *key, int value);
/* "# columns:" -- the column names follow (cont_tsv_colname, or
 * "\t<name>" literals), then a newline. */
void cont_tsv_columns(FILE *fp);
/* One column name "\t<names[i]><post>", or "\t<pre><i><post>" when names
 * or names[i] is NULL. */
void cont_tsv_colname(FILE *fp, const char *const *names, const char *pre,
                      int i, const char *post);
/* The same name into buf (truncated to len - 1 characters), for warnings
 * that must name the column as the header does. */
#define CONT_TSV_NAME_MAX 128
void cont_tsv_colname_str(char *buf, size_t len, const char *const *names,
                          const char *pre, int i, const char *post);

/* One numeric cell "\t<value>" (or "\t-"), named col / col_index in
 * warnings (col_index < 0: col alone). */
void cont_tsv_num(cont_tsv *t, double v, int applies, const char *col,
                  int col_index);
/* The same, named in warnings as its column (cont_tsv_colname). */
void cont_tsv_num_named(cont_tsv *t, double v, int applies,
                        const char *const *names, const char *pre, int i);
/* A text cell "\t<s>"; nothing on the warning pass. */
void cont_tsv_text(cont_tsv *t, const char *s);
/* An integer cell "\t<i>" (or the first cell of a line without the tab:
 * first = 1); nothing on the warning pass. */
void cont_tsv_int(cont_tsv *t, int i, int first);
/* End of a row: '\n' on the cell pass. */
void cont_tsv_endrow(cont_tsv *t);

/* Footer: "# stopped: <stopped>" and, when fi is not NULL (the run
 * failed), "# failure: <status> (<what>); last step tried h" and the
 * corrector residual history. */
void cont_tsv_footer(FILE *fp, const char *stopped,
                     const cont_curve_failure_info *fi);

#endif
