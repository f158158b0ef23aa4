/* test_io.c -- the output policy of the engine's TSV tables (cont_io.h,
 * cont_codim2.h): never nan/inf; "-" where a value does not apply; "-" plus
 * a "# warning: row R column C" line where a value applies but came out
 * non-finite.
 *  - n = 1 fold x' = p - 0.4127 - x^2: tf_hopf "-" on every row, omega, l1,
 *    criticality "-" at LP while a is a number, no warning;
 *  - Brusselator with a third-derivative callback that returns NaN: l1 at
 *    HB cannot be computed, so omega and l1 are "-" and named in warnings;
 *    the Hopf curve in (A, B) likewise on every Hopf row;
 *  - BT normal form, fold curve through BT: a "-" at BT, nf1 nf2 numbers;
 *    kappa, omega, l1 "-" in the fold curve's special table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_io.h"
#include "cont/cont_status.h"

#define PF 0.4127 /* fold parameter of the n = 1 problem */

/* ---- a parsed table ------------------------------------------------------ */

enum { MAXCOL = 24, MAXROW = 4096 };

typedef struct {
  int ncol, nrow, nwarn, nonfinite, badcols;
  char head[MAXCOL][24];
  char cell[MAXROW][MAXCOL][32]; /* truncated cells are enough here */
  char warn[64][160];
} table;

static int split(char *line, char **f) {
  int nf = 0;
  for (char *tok = strtok(line, "\t\n"); tok && nf < MAXCOL;
       tok = strtok(NULL, "\t\n"))
    f[nf++] = tok;
  return nf;
}

/* Read the table starting at the current position of fp: '#' lines
 * (warnings kept; the column names from "# columns:"), then data rows
 * until EOF or the next format line "# cont-". */
static void read_table(FILE *fp, table *t) {
  char line[8192], *f[MAXCOL];
  int seen_format = 0;
  memset(t, 0, sizeof *t);
  long pos = ftell(fp);
  while (fgets(line, sizeof line, fp)) {
    if (line[0] == '#') {
      if (!strncmp(line, "# cont-", 7)) {
        if (seen_format) { /* next table: leave it for the next call */
          fseek(fp, pos, SEEK_SET);
          return;
        }
        seen_format = 1;
      }
      if (!strncmp(line, "# warning:", 10) && t->nwarn < 64)
        snprintf(t->warn[t->nwarn++], sizeof t->warn[0], "%.150s", line);
      if (!strncmp(line, "# columns:\t", 11)) {
        int nf = split(line + 11, f);
        t->ncol = nf;
        for (int k = 0; k < nf; k++)
          snprintf(t->head[k], sizeof t->head[0], "%s", f[k]);
      }
      pos = ftell(fp);
      continue;
    }
    int nf = split(line, f);
    if (t->nrow < MAXROW) {
      if (nf != t->ncol) t->badcols++;
      for (int k = 0; k < nf; k++) {
        if (strstr(f[k], "nan") || strstr(f[k], "inf")) t->nonfinite++;
        snprintf(t->cell[t->nrow][k], sizeof t->cell[0][0], "%s", f[k]);
      }
      t->nrow++;
    }
    pos = ftell(fp);
  }
}

static int col(const table *t, const char *name) {
  for (int k = 0; k < t->ncol; k++)
    if (!strcmp(t->head[k], name)) return k;
  return -1;
}

static int is_dash(const table *t, int r, const char *name) {
  int k = col(t, name);
  return k >= 0 && !strcmp(t->cell[r][k], "-");
}

static int is_number(const table *t, int r, const char *name) {
  int k = col(t, name);
  if (k < 0) return 0;
  char *end;
  double v = strtod(t->cell[r][k], &end);
  return end != t->cell[r][k] && *end == '\0' && isfinite(v);
}

static int has_warning(const table *t, int r, const char *name) {
  char want[96];
  snprintf(want, sizeof want, "# warning: row %d column %s:", r, name);
  for (int w = 0; w < t->nwarn; w++)
    if (!strncmp(t->warn[w], want, strlen(want))) return 1;
  return 0;
}


/* ---- n = 1 fold ---------------------------------------------------------- */

static int fold1_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - PF - x[0] * x[0];
  return 0;
}

static void fold_n1(check_tally *T, table *TB, table *TS) {
  cont_problem P = {1, 1, fold1_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, 0.0, 1.3);
  double x0 = sqrt(1.2 - PF), p0 = 1.2;
  int st = cont_eq_run(b, &x0, &p0, -1.0);
  check_true(T, st == CONT_SUCCESS, "n=1 fold: run (%s)", cont_strerror(st));
  check_true(T, !cont_eq_tf_defined(b, 2) && cont_eq_tf_defined(b, 0) &&
                    cont_eq_tf_defined(b, 1),
             "n=1 fold: tf_fold, tf_bp defined, tf_hopf not");
  FILE *fp = tmpfile();
  const char *xn[1] = {"u"}, *pn[1] = {"mu"};
  int w1 = cont_eq_write_branch(fp, b, xn, pn);
  int w2 = cont_eq_write_special(fp, b, xn, pn, 2);
  check_true(T, w1 == CONT_SUCCESS && w2 == CONT_SUCCESS, "n=1 fold: written");
  rewind(fp);
  read_table(fp, TB);
  read_table(fp, TS);
  fclose(fp);
  check_true(T, TB->nrow == cont_eq_nrows(b) && TB->badcols == 0,
             "n=1 fold: branch table %d rows of %d cells", TB->nrow, TB->ncol);
  check_true(T, TB->nonfinite == 0 && TS->nonfinite == 0,
             "n=1 fold: no nan/inf cell (%d, %d)", TB->nonfinite, TS->nonfinite);
  int dash_h = 1, num_fold = 1;
  for (int r = 0; r < TB->nrow; r++) {
    dash_h &= is_dash(TB, r, "tf_hopf");
    num_fold &= is_number(TB, r, "tf_fold") && is_number(TB, r, "mu") &&
                is_number(TB, r, "u");
  }
  check_true(T, dash_h, "n=1 fold: tf_hopf is - on every row");
  check_true(T, num_fold, "n=1 fold: mu, u, tf_fold numbers on every row");
  check_true(T, TB->nwarn == 0 && TS->nwarn == 0, "n=1 fold: no warning");
  int lp = -1;
  for (int r = 0; r < TS->nrow; r++)
    if (!strcmp(TS->cell[r][0], "LP")) lp = r;
  check_true(T, lp >= 0 && TS->badcols == 0, "n=1 fold: LP row in the special "
             "table");
  if (lp >= 0) {
    check_true(T, is_dash(TS, lp, "omega") && is_dash(TS, lp, "l1") &&
                      is_dash(TS, lp, "criticality"),
               "n=1 fold: omega, l1, criticality - at LP");
    check_true(T, is_number(TS, lp, "a"), "n=1 fold: a is a number at LP");
    /* a = 1/2 <p, B(q,q)> = -1 for f = mu - PF - u^2 (q = p = 1) */
    check_close(T, atof(TS->cell[lp][col(TS, "a")]), -1.0, 1e-6, 0,
                "n=1 fold: a read back");
    check_close(T, atof(TS->cell[lp][col(TS, "mu")]), PF, 1e-10, 0,
                "n=1 fold: LP mu read back");
  }
  cont_eq_free(b);
  cont_eval_free(E);
}

/* ---- Brusselator with a failing third derivative -------------------------- */

static int bru_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = p[0] - (p[1] + 1) * x[0] + x[0] * x[0] * x[1];
  f[1] = p[1] * x[0] - x[0] * x[0] * x[1];
  return 0;
}

/* "Succeeds" but produces NaN: cont_eval_C reports a non-finite value. */
static int bru_C_nan(const double *x, const double *p, const double *q1,
                     const double *q2, const double *q3, double *out,
                     void *u) {
  (void)x, (void)p, (void)q1, (void)q2, (void)q3, (void)u;
  out[0] = out[1] = NAN;
  return 0;
}

static void bru_failed_l1(check_tally *T, table *TB, table *TS) {
  const double A = 0.8731;
  cont_problem P = {2, 2, bru_f, NULL, NULL, NULL, 0, NULL, bru_C_nan, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 1, NULL);
  cont_eq_set_pbox(b, 1.0, 2.6);
  double x0[2] = {A, 1.1 / A}, p0[2] = {A, 1.1};
  int st = cont_eq_run(b, x0, p0, +1.0);
  check_true(T, st == CONT_SUCCESS, "Brusselator, C = NaN: run (%s)",
             cont_strerror(st));
  int hb = -1;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_special sp;
    cont_eq_get_special(b, s, &sp);
    if (sp.type == CONT_SP_HOPF) hb = s;
  }
  check_true(T, hb >= 0, "Brusselator, C = NaN: HB located");
  FILE *fp = tmpfile();
  cont_eq_write_branch(fp, b, NULL, NULL);
  cont_eq_write_special(fp, b, NULL, NULL, 2);
  rewind(fp);
  read_table(fp, TB);
  read_table(fp, TS);
  fclose(fp);
  check_true(T, TB->nonfinite == 0 && TS->nonfinite == 0,
             "Brusselator, C = NaN: no nan/inf cell");
  int tfh = 1;
  for (int r = 0; r < TB->nrow; r++) tfh &= is_number(TB, r, "tf_hopf");
  check_true(T, tfh, "Brusselator: tf_hopf a number on every row (n = 2)");
  if (hb >= 0) {
    check_true(T, strcmp(TS->cell[hb][2], "0") != 0,
               "Brusselator, C = NaN: HB status nonzero (%s)", TS->cell[hb][2]);
    check_true(T, is_dash(TS, hb, "l1") && is_dash(TS, hb, "criticality"),
               "Brusselator, C = NaN: l1, criticality - at HB");
    check_true(T, has_warning(TS, hb, "l1"),
               "Brusselator, C = NaN: warning names row %d column l1", hb);
    check_true(T, is_number(TS, hb, "p1"), "Brusselator: HB B is a number");
    check_close(T, atof(TS->cell[hb][col(TS, "p1")]), 1 + A * A, 1e-9, 0,
                "Brusselator: HB at B = 1 + A^2 read back");
    check_true(T, is_dash(TS, hb, "a") && !has_warning(TS, hb, "a"),
               "Brusselator: a - at HB without a warning (not applicable)");
  }
  check_true(T, TB->nwarn == 0, "Brusselator: no warning in the branch table");
  cont_eq_free(b);

  /* the Hopf curve in (A, B): every Hopf row has l1 "-" and a warning */
  cont_curve2 *H = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, 0, 1, NULL);
  cont_curve2_set_box(H, 2, 0.5, 1.2);
  double xh[2] = {A, (1 + A * A) / A}, ph[2] = {A, 1 + A * A};
  st = cont_curve2_run(H, xh, ph, NULL, +1);
  check_true(T, st == CONT_SUCCESS, "Brusselator Hopf curve, C = NaN: runs "
             "(%s)", cont_strerror(st));
  fp = tmpfile();
  cont_curve2_write_tsv(fp, H, NULL, NULL);
  rewind(fp);
  read_table(fp, TB);
  fclose(fp);
  int all = TB->nrow > 3 && TB->badcols == 0, nh = 0;
  for (int r = 0; r < TB->nrow; r++) {
    if (strcmp(TB->cell[r][TB->ncol - 1], "H")) continue;
    nh++;
    all &= is_number(TB, r, "kappa") && is_number(TB, r, "omega") &&
           is_dash(TB, r, "l1") && has_warning(TB, r, "l1");
  }
  check_true(T, all && nh == TB->nrow, "Hopf curve, C = NaN: %d H rows with "
             "omega a number, l1 - and a warning", nh);
  check_true(T, TB->nonfinite == 0 && TB->nwarn == nh,
             "Hopf curve, C = NaN: no nan cell, %d warnings", TB->nwarn);
  cont_curve2_free(H);
  cont_eval_free(E);
}

/* ---- fold curve through BT ------------------------------------------------ */

static int bt_f(const double *x, const double *p, double *f, void *u) {
  (void)u;
  f[0] = x[1];
  f[1] = p[0] + p[1] * x[0] + x[0] * x[0] - x[0] * x[1];
  return 0;
}

static void bt_fold(check_tally *T, table *TB, table *TS) {
  cont_problem P = {2, 2, bt_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_curve2 *F = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  cont_curve2_set_box(F, 3, -1.5, 0.8);
  /* fold b1 = b2^2/4, x = -b2/2, from b2 = -0.9137 towards BT at b2 = 0 */
  double b2 = -0.9137, x[2] = {-b2 / 2, 0.0}, p[2] = {b2 * b2 / 4, b2};
  int st = cont_curve2_run(F, x, p, NULL, -1);
  check_true(T, st == CONT_SUCCESS, "BT fold curve: runs (%s)",
             cont_strerror(st));
  FILE *fp = tmpfile();
  const char *pn[2] = {"b1", "b2"};
  cont_curve2_write_tsv(fp, F, NULL, pn);
  cont_curve2_write_special_tsv(fp, F, NULL, pn);
  rewind(fp);
  read_table(fp, TB);
  read_table(fp, TS);
  fclose(fp);
  check_true(T, TB->nonfinite == 0 && TS->nonfinite == 0 && TB->badcols == 0 &&
                    TS->badcols == 0,
             "BT fold curve: no nan/inf, full rows");
  int bt = -1, bt_row = -1, others = 1;
  for (int r = 0; r < TS->nrow; r++)
    if (!strcmp(TS->cell[r][0], "BT")) bt = r, bt_row = atoi(TS->cell[r][2]);
  check_true(T, bt >= 0, "BT fold curve: BT in the special table");
  if (bt < 0) return;
  check_true(T, is_dash(TS, bt, "kappa") && is_dash(TS, bt, "omega") &&
                    is_dash(TS, bt, "l1") && is_dash(TS, bt, "a"),
             "BT fold curve: kappa, omega, l1, a - at BT");
  check_true(T, is_number(TS, bt, "nf1") && is_number(TS, bt, "nf2"),
             "BT fold curve: nf1, nf2 numbers at BT");
  check_close(T, atof(TS->cell[bt][col(TS, "b2")]), 0.0, 0, 1e-6,
              "BT fold curve: BT at b2 = 0 read back");
  check_true(T, bt_row >= 0 && bt_row < TB->nrow && is_dash(TB, bt_row, "a"),
             "BT fold curve: a - in the curve table's BT row %d", bt_row);
  /* b1 = b2^2/4 has its minimum (TURN1) at BT itself: a diverges there too,
   * so that row (|b2| ~ 1e-15) is "-" with a warning; everywhere else a is
   * a number */
  int nat_bt = 0, warned = 1;
  for (int r = 0; r < TB->nrow; r++) {
    if (r == bt_row) continue;
    if (fabs(atof(TB->cell[r][col(TB, "b2")])) < 1e-9) {
      nat_bt++;
      warned &= is_dash(TB, r, "a") && has_warning(TB, r, "a");
      continue;
    }
    others &= is_number(TB, r, "a") && is_number(TB, r, "bt_test");
  }
  check_true(T, others, "BT fold curve: a, bt_test numbers on the rows away "
             "from BT");
  check_true(T, nat_bt == 1 && warned && TB->nwarn == 1,
             "BT fold curve: the TURN1 row on BT has a - with its warning "
             "(%d such rows, %d warnings)", nat_bt, TB->nwarn);
  cont_curve2_free(F);
}

int main(void) {
  check_tally T = {0, 0};
  table *TB = malloc(sizeof *TB), *TS = malloc(sizeof *TS); /* ~3 MB each */
  if (!TB || !TS) return 1;
  fold_n1(&T, TB, TS);
  bru_failed_l1(&T, TB, TS);
  bt_fold(&T, TB, TS);
  free(TB);
  free(TS);
  return check_done(&T);
}
