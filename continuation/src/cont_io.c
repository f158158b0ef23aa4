/* cont_io.c -- TSV writers (format in cont/cont_io.h). */
#include "cont/cont_io.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_tsv.h"

static void describe(FILE *fp, const cont_eq *b, const char *fmt_name) {
  cont_tsv_format(fp, fmt_name);
  cont_tsv_key_int(fp, "n", cont_eq_dim(b));
  cont_tsv_key_int(fp, "np", cont_eq_nparams(b));
  cont_tsv_key_int(fp, "free_parameter_index", cont_eq_param_index(b));
}

/* "# columns:<lead>", the parameter names, the state names. */
static void names_line(FILE *fp, const char *lead, int n, int np,
                       const char *const *xnames, const char *const *pnames) {
  cont_tsv_columns(fp);
  fputs(lead, fp);
  for (int k = 0; k < np; k++) cont_tsv_colname(fp, pnames, "p", k, "");
  for (int i = 0; i < n; i++) cont_tsv_colname(fp, xnames, "x", i, "");
}

/* The cells of the parameters p (np) and the state x (n). */
static void point_cells(cont_tsv *t, const double *p, const double *x, int n,
                        int np, const char *const *xnames,
                        const char *const *pnames) {
  for (int k = 0; k < np; k++) cont_tsv_num_named(t, p[k], 1, pnames, "p", k);
  for (int i = 0; i < n; i++) cont_tsv_num_named(t, x[i], 1, xnames, "x", i);
}

static void branch_columns(FILE *fp, int n, int np, const char *const *xnames,
                           const char *const *pnames) {
  fputs("# legend: row, parameters, state, n_unstable (eigenvalues with Re > "
        "tol; -1 = not computed), test functions (fold: tangent parameter "
        "component; bp: det of the bordered Jacobian, scaled; hopf: det of "
        "the bialternate product, scaled; - where not computed: n = 1, sparse "
        "problems, Hopf detection off), label (-, EP, LP, BP, HB); a '-' "
        "number = not applicable or a numerical failure (then named in a "
        "'# warning:' line after the rows)\n", fp);
  names_line(fp, "\trow", n, np, xnames, pnames);
  fputs("\tn_unstable\ttf_fold\ttf_bp\ttf_hopf\tlabel\n", fp);
}

int cont_eq_write_branch(FILE *fp, const cont_eq *b, const char *const *xnames,
                         const char *const *pnames) {
  if (!fp || !b) return CONT_EINVAL;
  int n = cont_eq_dim(b), np = cont_eq_nparams(b);
  describe(fp, b, "cont-branch");
  branch_columns(fp, n, np, xnames, pnames);
  static const char *const tf_names[CONT_EQ_NTF] = {"tf_fold", "tf_bp",
                                                     "tf_hopf"};
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int r = 0; r < cont_eq_nrows(b); r++) {
      cont_eq_row row;
      cont_eq_get_row(b, r, &row);
      t.row = r;
      cont_tsv_int(&t, r, 1);
      point_cells(&t, row.p, row.x, n, np, xnames, pnames);
      cont_tsv_int(&t, row.nunstable, 0);
      for (int j = 0; j < CONT_EQ_NTF; j++)
        cont_tsv_num(&t, row.tf[j], cont_eq_tf_defined(b, j), tf_names[j], -1);
      const char *lab = cont_sp_label(row.type);
      cont_tsv_text(&t, lab[0] ? lab : "-");
      cont_tsv_endrow(&t);
    }
  int reason = cont_eq_stop_reason(b); /* after the warnings */
  cont_tsv_footer(fp, cont_curve_stop_name(reason),
                  reason == CONT_CURVE_FAILED ? cont_eq_failure(b) : NULL);
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}

static void special_columns(FILE *fp, int n, int np, int nev,
                            const char *const *xnames,
                            const char *const *pnames) {
  fputs("# legend: type (LP, BP, HB), row in the branch table, status (0 = "
        "located and polished), parameters, state, omega (HB), l1 (HB, "
        "Kuznetsov normalisation; 0 is a value: GH), criticality, a (LP "
        "normal-form coefficient), n_unstable, eigenvalues (re, im); '-' = "
        "not applicable (omega, l1 off HB; a off LP) or a numerical failure "
        "(then named in a '# warning:' line after the rows)\n", fp);
  names_line(fp, "\ttype\trow\tstatus", n, np, xnames, pnames);
  fputs("\tomega\tl1\tcriticality\ta\tn_unstable", fp);
  for (int e = 0; e < nev; e++) fprintf(fp, "\tev%d_re\tev%d_im", e, e);
  fputc('\n', fp);
}

/* The cells of special point s (type, row, status written by the caller). */
static void special_cells(cont_tsv *t, const cont_eq_special *sp,
                          const cont_eq_row *row, int n, int np, int nev,
                          const char *const *xnames,
                          const char *const *pnames) {
  int hb = sp->type == CONT_SP_HOPF, lp = sp->type == CONT_SP_FOLD;
  point_cells(t, sp->p, sp->x, n, np, xnames, pnames);
  cont_tsv_num(t, sp->omega, hb, "omega", -1);
  cont_tsv_num(t, sp->l1, hb, "l1", -1);
  cont_tsv_text(t, !hb || !isfinite(sp->l1) ? "-"
                   : sp->l1 < 0 ? "supercritical" : "subcritical");
  cont_tsv_num(t, sp->a, lp, "a", -1);
  cont_tsv_int(t, row->nunstable, 0);
  for (int e = 0; e < nev; e++) {
    int have = e < sp->neig;
    char col[32];
    snprintf(col, sizeof col, "ev%d_re", e);
    cont_tsv_num(t, have ? sp->ev_re[e] : 0.0, have, col, -1);
    snprintf(col, sizeof col, "ev%d_im", e);
    cont_tsv_num(t, have ? sp->ev_im[e] : 0.0, have, col, -1);
  }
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
  special_columns(fp, n, np, nev, xnames, pnames);
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int s = 0; s < cont_eq_nspecial(b); s++) {
      cont_eq_special sp;
      cont_eq_row row;
      cont_eq_get_special(b, s, &sp);
      cont_eq_get_row(b, sp.row, &row);
      t.row = s; /* row of this table (0-based data line) */
      if (!t.warn_pass)
        fprintf(fp, "%s\t%d\t%d", cont_sp_label(sp.type), sp.row, sp.status);
      special_cells(&t, &sp, &row, n, np, nev, xnames, pnames);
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
  int st = CONT_EINVAL, nf = -1, npf = -1;
  while (getline(&line, &cap, fp) >= 0) {
    if (line[0] == '#') { /* "# n: N", "# np: NP" (cont_tsv.h) */
      if (sscanf(line, "# n: %d", &nf) != 1) sscanf(line, "# np: %d", &npf);
      continue;
    }
    if (nf == n && npf == np && parse_row(line, n, np, row, x, p)) {
      st = CONT_SUCCESS;
      break;
    }
  }
  if (st && ferror(fp)) st = CONT_EIO;
  free(line);
  return st;
}
