/* cont_tsv.c -- TSV cell writer without nan/inf (see cont_tsv.h). */
#include "cont_tsv.h"

#include <math.h>

void cont_tsv_num(cont_tsv *t, double v, int applies, const char *col,
                  int col_index) {
  int failed = applies && !isfinite(v);
  if (t->warn_pass) {
    if (!failed) return;
    if (col_index >= 0)
      fprintf(t->fp, "# warning: row %d column %s%d: value not finite "
              "(numerical failure), written as -\n", t->row, col, col_index);
    else
      fprintf(t->fp, "# warning: row %d column %s: value not finite "
              "(numerical failure), written as -\n", t->row, col);
    t->nwarn++;
    return;
  }
  if (!applies || failed) fputs("\t-", t->fp);
  else fprintf(t->fp, "\t%.15g", v);
}

void cont_tsv_text(cont_tsv *t, const char *s) {
  if (!t->warn_pass) fprintf(t->fp, "\t%s", s);
}

void cont_tsv_int(cont_tsv *t, int i, int first) {
  if (!t->warn_pass) fprintf(t->fp, first ? "%d" : "\t%d", i);
}

void cont_tsv_endrow(cont_tsv *t) {
  if (!t->warn_pass) fputc('\n', t->fp);
}
