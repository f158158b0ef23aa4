/* cont_tsv.c -- the engine's TSV writer (dialect in cont_tsv.h). */
#include "cont_tsv.h"

#include <math.h>

#include "cont/cont_status.h"

void cont_tsv_format(FILE *fp, const char *format) {
  fprintf(fp, "# %s %d\n", format, CONT_TSV_VERSION);
  fputs("# units: the problem's own (state, parameters; eigenvalues, omega "
        "and periods in its time unit)\n", fp);
}

void cont_tsv_key_int(FILE *fp, const char *key, int value) {
  fprintf(fp, "# %s: %d\n", key, value);
}

void cont_tsv_columns(FILE *fp) { fputs("# columns:", fp); }

void cont_tsv_colname_str(char *buf, size_t len, const char *const *names,
                          const char *pre, int i, const char *post) {
  if (names && names[i]) snprintf(buf, len, "%s%s", names[i], post);
  else snprintf(buf, len, "%s%d%s", pre, i, post);
}

void cont_tsv_colname(FILE *fp, const char *const *names, const char *pre,
                      int i, const char *post) {
  char name[CONT_TSV_NAME_MAX];
  cont_tsv_colname_str(name, sizeof name, names, pre, i, post);
  fprintf(fp, "\t%s", name);
}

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

void cont_tsv_num_named(cont_tsv *t, double v, int applies,
                        const char *const *names, const char *pre, int i) {
  if (names && names[i]) cont_tsv_num(t, v, applies, names[i], -1);
  else cont_tsv_num(t, v, applies, pre, i);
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

void cont_tsv_footer(FILE *fp, const char *stopped,
                     const cont_curve_failure_info *fi) {
  fprintf(fp, "# stopped: %s\n", stopped);
  if (!fi) return;
  fprintf(fp, "# failure: %s (%s); last step tried %.6g\n",
          cont_strerror(fi->status), fi->what, fi->h_last);
  fputs("# corrector residuals |H|_inf of the last attempt:", fp);
  for (int i = 0; i < fi->nres; i++) fprintf(fp, " %.3e", fi->res[i]);
  fputc('\n', fp);
}
