/* cont_tsv.h -- private: the cell writer shared by the TSV tables of
 * cont_io.c and cont_codim2.c.
 *
 * Output policy (documented for users in cont/cont_io.h): a table never
 * holds nan or inf.  A number is written with %.15g; a value that does not
 * apply to the row (omega at a fold, l1 off a Hopf point, tf_hopf for n = 1,
 * ...) is written "-"; a value that applies but came out non-finite (a
 * numerical failure) is also written "-" and, in a second pass over the
 * rows, named in a "# warning: row R column C: ..." comment line after the
 * data.  The writers therefore emit every row twice through the same
 * function: once with warn_pass = 0 (the cells) and once with warn_pass = 1
 * (only the warnings), so the rule deciding what applies lives in one place
 * and nothing is allocated. */
#ifndef CONT_TSV_H
#define CONT_TSV_H

#include <stdio.h>

typedef struct {
  FILE *fp;
  int warn_pass; /* 0: write cells; 1: write warning lines only */
  int row;       /* row number named in warnings */
  int nwarn;     /* warnings written so far */
} cont_tsv;

/* One numeric cell "\t<value>" (or "\t-"), named col / col_index in
 * warnings (col_index < 0: col alone). */
void cont_tsv_num(cont_tsv *t, double v, int applies, const char *col,
                  int col_index);
/* A text cell "\t<s>"; nothing on the warning pass. */
void cont_tsv_text(cont_tsv *t, const char *s);
/* An integer cell "\t<i>" (or the first cell of a line without the tab:
 * first = 1); nothing on the warning pass. */
void cont_tsv_int(cont_tsv *t, int i, int first);
/* End of a row: '\n' on the cell pass. */
void cont_tsv_endrow(cont_tsv *t);

#endif
