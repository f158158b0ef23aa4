/* cont_io.c -- TSV writers (format in cont/cont_io.h). */
#include "cont/cont_io.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_tsv.h"

static void put_name(FILE *fp, const char *const *names, const char *pre,
                     int i) {
  if (names && names[i]) fprintf(fp, "\t%s", names[i]);
  else fprintf(fp, "\t%s%d", pre, i);
}

/* Column name for warnings: the user's name, else pre + index. */
static void put_cell_named(cont_tsv *t, double v, int applies,
                           const char *const *names, const char *pre, int i) {
  if (names && names[i]) cont_tsv_num(t, v, applies, names[i], -1);
  else cont_tsv_num(t, v, applies, pre, i);
}


static void describe(FILE *fp, const cont_eq *b, const char *fmt_name) {
  fprintf(fp, "# %s 1\n", fmt_name);
  fprintf(fp, "# n=%d np=%d free_parameter_index=%d\n", cont_eq_dim(b),
          cont_eq_nparams(b), cont_eq_param_index(b));
}

int cont_eq_write_branch(FILE *fp, const cont_eq *b, const char *const *xnames,
                         const char *const *pnames) {
  if (!fp || !b) return CONT_EINVAL;
  int n = cont_eq_dim(b), np = cont_eq_nparams(b);
  describe(fp, b, "cont-branch");
  fprintf(fp, "# columns: row, parameters, state, n_unstable (eigenvalues "
              "with Re > tol; -1 = not computed), test functions (fold: "
              "tangent parameter component; bp: det of the bordered "
              "Jacobian, scaled; hopf: det of the bialternate product, "
              "scaled; - where not computed: n = 1, sparse problems, Hopf "
              "detection off), label (-, EP, LP, BP, HB); a '-' number = not "
              "applicable or a numerical failure (then named in a '# warning:' "
              "line after the rows)\n");
  fputs("row", fp);
  for (int k = 0; k < np; k++) put_name(fp, pnames, "p", k);
  for (int i = 0; i < n; i++) put_name(fp, xnames, "x", i);
  fputs("\tn_unstable\ttf_fold\ttf_bp\ttf_hopf\tlabel\n", fp);
  static const char *const tf_names[CONT_EQ_NTF] = {"tf_fold", "tf_bp",
                                                     "tf_hopf"};
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int r = 0; r < cont_eq_nrows(b); r++) {
      cont_eq_row row;
      cont_eq_get_row(b, r, &row);
      t.row = r;
      cont_tsv_int(&t, r, 1);
      for (int k = 0; k < np; k++) put_cell_named(&t, row.p[k], 1, pnames, "p", k);
      for (int i = 0; i < n; i++) put_cell_named(&t, row.x[i], 1, xnames, "x", i);
      cont_tsv_int(&t, row.nunstable, 0);
      for (int j = 0; j < CONT_EQ_NTF; j++)
        cont_tsv_num(&t, row.tf[j], cont_eq_tf_defined(b, j), tf_names[j], -1);
      const char *lab = cont_sp_label(row.type);
      cont_tsv_text(&t, lab[0] ? lab : "-");
      cont_tsv_endrow(&t);
    }
  int reason = cont_eq_stop_reason(b); /* after the warnings */
  fprintf(fp, "# stopped: %s\n", cont_curve_stop_name(reason));
  if (reason == CONT_CURVE_FAILED) {
    const cont_curve_failure_info *fi = cont_eq_failure(b);
    fprintf(fp, "# failure: %s (%s); last step tried %.6g\n",
            cont_strerror(fi->status), fi->what, fi->h_last);
    fputs("# corrector residuals |H|_inf of the last attempt:", fp);
    for (int i = 0; i < fi->nres; i++) fprintf(fp, " %.3e", fi->res[i]);
    fputc('\n', fp);
  }
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}

int cont_eq_write_special(FILE *fp, const cont_eq *b,
                          const char *const *xnames, const char *const *pnames,
                          int max_ev) {
  if (!fp || !b || max_ev < 0) return CONT_EINVAL;
  int n = cont_eq_dim(b), np = cont_eq_nparams(b), nev = 0;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_special sp;
    cont_eq_get_special(b, s, &sp);
    if (sp.neig > nev) nev = sp.neig;
  }
  if (nev > max_ev) nev = max_ev;
  describe(fp, b, "cont-special");
  fprintf(fp, "# columns: type (LP, BP, HB), row in the branch table, status "
              "(0 = located and polished), parameters, state, omega (HB), l1 "
              "(HB, Kuznetsov normalisation), criticality, a (LP normal-form "
              "coefficient), n_unstable, eigenvalues (re, im); '-' = not "
              "applicable (omega, l1 off HB; a off LP) or a numerical failure "
              "(then named in a '# warning:' line after the rows)\n");
  fputs("type\trow\tstatus", fp);
  for (int k = 0; k < np; k++) put_name(fp, pnames, "p", k);
  for (int i = 0; i < n; i++) put_name(fp, xnames, "x", i);
  fputs("\tomega\tl1\tcriticality\ta\tn_unstable", fp);
  for (int e = 0; e < nev; e++) fprintf(fp, "\tev%d_re\tev%d_im", e, e);
  fputc('\n', fp);
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int s = 0; s < cont_eq_nspecial(b); s++) {
      cont_eq_special sp;
      cont_eq_row row;
      cont_eq_get_special(b, s, &sp);
      cont_eq_get_row(b, sp.row, &row);
      int hb = sp.type == CONT_SP_HOPF, lp = sp.type == CONT_SP_FOLD;
      t.row = s; /* row of this table (0-based data line) */
      if (!t.warn_pass)
        fprintf(fp, "%s\t%d\t%d", cont_sp_label(sp.type), sp.row, sp.status);
      for (int k = 0; k < np; k++) put_cell_named(&t, sp.p[k], 1, pnames, "p", k);
      for (int i = 0; i < n; i++) put_cell_named(&t, sp.x[i], 1, xnames, "x", i);
      cont_tsv_num(&t, sp.omega, hb, "omega", -1);
      cont_tsv_num(&t, sp.l1, hb, "l1", -1);
      cont_tsv_text(&t, !hb || !isfinite(sp.l1) ? "-"
                        : sp.l1 < 0 ? "supercritical" : "subcritical");
      cont_tsv_num(&t, sp.a, lp, "a", -1);
      cont_tsv_int(&t, row.nunstable, 0);
      for (int e = 0; e < nev; e++) {
        int have = e < sp.neig;
        char col[32];
        snprintf(col, sizeof col, "ev%d_re", e);
        cont_tsv_num(&t, have ? sp.ev_re[e] : 0.0, have, col, -1);
        snprintf(col, sizeof col, "ev%d_im", e);
        cont_tsv_num(&t, have ? sp.ev_im[e] : 0.0, have, col, -1);
      }
      cont_tsv_endrow(&t);
    }
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}

/* Parse the data line of a branch table if its row index is `row`: np
 * parameters, n states ("-" = no value: refused).  x, p are written only
 * for that row. */
static int parse_row(char *line, int n, int np, int row, double *x,
                     double *p) {
  char *save = NULL, *tok = strtok_r(line, "\t\n", &save), *end;
  if (!tok) return 0;
  long rv = strtol(tok, &end, 10);
  if (end == tok || *end || rv != row) return 0;
  for (int j = 0; j < np + n; j++) {
    tok = strtok_r(NULL, "\t\n", &save);
    if (!tok) return 0;
    double v = strtod(tok, &end);
    if (end == tok || *end || !isfinite(v)) return 0;
    if (j < np) p[j] = v; else x[j - np] = v;
  }
  return 1;
}

int cont_eq_read_row(FILE *fp, int row, int n, int np, double *x,
                     double *p) {
  if (!fp || row < 0 || n < 1 || np < 1 || !x || !p) return CONT_EINVAL;
  char *line = NULL;
  size_t cap = 0;
  int st = CONT_EINVAL, header = 0, dims_ok = 0, nf = -1, npf = -1;
  while (getline(&line, &cap, fp) >= 0) {
    if (line[0] == '#') {
      if (sscanf(line, "# n=%d np=%d", &nf, &npf) == 2)
        dims_ok = nf == n && npf == np;
      continue;
    }
    if (!header) { /* the column header */
      header = 1;
      continue;
    }
    if (dims_ok && parse_row(line, n, np, row, x, p)) {
      st = CONT_SUCCESS;
      break;
    }
  }
  if (st && ferror(fp)) st = CONT_EIO;
  free(line);
  return st;
}
