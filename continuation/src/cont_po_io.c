/* cont_po_io.c -- TSV tables of a cycle branch (cont/cont_po_branch.h),
 * with the cell rules of cont_io.h (cont_tsv.h). */
#include <math.h>

#include "cont/cont_status.h"
#include "cont_po_branch_impl.h"
#include "cont_tsv.h"

static const char *stop_text(int reason) {
  return cont_po_branch_stop_name(reason);
}

static void describe(FILE *fp, const cont_po_branch *b, const char *fmt_name) {
  const cont_po *w = b->w;
  cont_tsv_format(fp, fmt_name);
  cont_tsv_key_int(fp, "n", b->n);
  cont_tsv_key_int(fp, "np", b->np);
  cont_tsv_key_int(fp, "free_parameter_index", b->k);
  if (b->k2 >= 0) cont_tsv_key_int(fp, "second_free_parameter_index", b->k2);
  cont_tsv_key_int(fp, "ntst", w->N);
  cont_tsv_key_int(fp, "ncol", w->m);
  fputs("# shift:", fp);
  for (int r = 0; r < b->n; r++) fprintf(fp, "%s%.15g", r ? "," : " ", w->shift[r]);
  fputc('\n', fp);
}

static void header_row(FILE *fp, const cont_po_branch *b, const char *const *xnames,
                       const char *const *pnames) {
  cont_tsv_columns(fp);
  fputs("\trow", fp);
  for (int k = 0; k < b->np; k++) cont_tsv_colname(fp, pnames, "p", k, "");
  fputs("\tT", fp);
  for (int i = 0; i < b->n; i++) {
    cont_tsv_colname(fp, xnames, "x", i, "_min");
    cont_tsv_colname(fp, xnames, "x", i, "_max");
  }
  fputs("\tl2\tn_unstable\ttf_lpc\ttf_pd\ttf_ns", fp);
  for (int e = 0; e < b->nuser; e++) fprintf(fp, "\ttf_uz%d", e);
  fputs("\tlabel\n", fp);
}

static void footer(FILE *fp, const cont_po_branch *b) {
  int reason = b->stop_reason;
  cont_tsv_footer(fp, stop_text(reason),
                  reason == CONT_CURVE_FAILED ? cont_curve_failure(b->c) : NULL);
}

int cont_po_write_branch(FILE *fp, const cont_po_branch *b,
                         const char *const *xnames, const char *const *pnames) {
  if (!fp || !b) return CONT_EINVAL;
  describe(fp, b, "cont-po-branch");
  fprintf(fp, "# legend: row, parameters, period T, min and max of each coordinate "
              "over the orbit, l2 = sqrt(int_0^1 |x - mean|^2 ds), n_unstable "
              "(multipliers |mu| > 1, trivial excluded), test functions (lpc: "
              "tangent parameter component; pd: prod(1 + mu); ns: prod(mu_i mu_j - "
              "1), - for n = 2; uz<e>: user events), label (-, EP, LPC, PD, NS, UZ, "
              "IP, TP); a '-' number = not applicable or a numerical failure (then named "
              "in a '# warning:' line after the rows)\n");
  header_row(fp, b, xnames, pnames);
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int r = 0; r < b->nrows; r++) {
      cont_po_row row;
      cont_po_branch_get_row(b, r, &row);
      t.row = r;
      cont_tsv_int(&t, r, 1);
      for (int k = 0; k < b->np; k++) cont_tsv_num_named(&t, row.p[k], 1, pnames, "p", k);
      cont_tsv_num(&t, row.T, 1, "T", -1);
      for (int i = 0; i < b->n; i++) {
        char name[CONT_TSV_NAME_MAX];
        cont_tsv_colname_str(name, sizeof name, xnames, "x", i, "_min");
        cont_tsv_num(&t, row.xmin[i], 1, name, -1);
        cont_tsv_colname_str(name, sizeof name, xnames, "x", i, "_max");
        cont_tsv_num(&t, row.xmax[i], 1, name, -1);
      }
      cont_tsv_num(&t, row.l2, 1, "l2", -1);
      cont_tsv_int(&t, row.nunstable, 0);
      static const char *const tfn[CONT_PO_NTF] = {"tf_lpc", "tf_pd", "tf_ns"};
      for (int j = 0; j < b->ntf; j++)
        cont_tsv_num(&t, row.tf[j], cont_po_branch_tf_defined(b, j),
                     j < CONT_PO_NTF ? tfn[j] : "tf_uz", j < CONT_PO_NTF ? -1 : j - CONT_PO_NTF);
      const char *lab = cont_po_sp_label(row.type);
      cont_tsv_text(&t, lab[0] ? lab : "-");
      cont_tsv_endrow(&t);
    }
  footer(fp, b);
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}

static void write_law(FILE *fp, const cont_po_branch *b) {
  const cont_po_law *L = &b->law;
  if (L->kind == 0) {
    fputs("# period law: not determined\n", fp);
    return;
  }
  if (L->kind == 1)
    fprintf(fp, "# period law: saddle-node on invariant circle, T = C/sqrt|p - p*|, "
                "p* = %.15g, C = %.10g", L->pstar, L->coef);
  else
    fprintf(fp, "# period law: homoclinic, T = a - b ln|p - p*|, p* = %.15g, b = %.10g",
            L->pstar, L->coef);
  fprintf(fp, "; relative RMS residuals: sqrt-law %.3g, log-law %.3g (last %d points)\n",
          L->rms_snic, L->rms_hom, L->npoints);
}

int cont_po_write_special(FILE *fp, const cont_po_branch *b,
                          const char *const *pnames) {
  if (!fp || !b) return CONT_EINVAL;
  describe(fp, b, "cont-po-special");
  fprintf(fp, "# legend: type (LPC, PD, NS, UZ, IP, TP), row in the branch table, status "
              "(0 = located), event (UZ: index of the user function; else -), "
              "parameters, period T, Floquet multipliers (re, im; the trivial one "
              "first)\n");
  cont_tsv_columns(fp);
  fputs("\ttype\trow\tstatus\tevent", fp);
  for (int k = 0; k < b->np; k++) cont_tsv_colname(fp, pnames, "p", k, "");
  fputs("\tT", fp);
  for (int i = 0; i < b->n; i++) fprintf(fp, "\tmu%d_re\tmu%d_im", i, i);
  fputc('\n', fp);
  cont_tsv t = {fp, 0, 0, 0};
  for (t.warn_pass = 0; t.warn_pass < 2; t.warn_pass++)
    for (int s = 0; s < b->nsp; s++) {
      cont_po_special sp;
      cont_po_branch_get_special(b, s, &sp);
      t.row = s;
      if (!t.warn_pass) fprintf(fp, "%s\t%d\t%d", cont_po_sp_label(sp.type), sp.row, sp.status);
      if (sp.which >= 0) cont_tsv_int(&t, sp.which, 0);
      else cont_tsv_text(&t, "-");
      for (int k = 0; k < b->np; k++) cont_tsv_num_named(&t, sp.p[k], 1, pnames, "p", k);
      cont_tsv_num(&t, sp.T, 1, "T", -1);
      for (int q = 0; q < b->n; q++) { /* trivial first, then LAPACK order */
        int i = q == 0 ? sp.itriv : (q <= sp.itriv ? q - 1 : q);
        cont_tsv_num(&t, sp.mu_re[i], 1, "mu_re", q);
        cont_tsv_num(&t, sp.mu_im[i], 1, "mu_im", q);
      }
      cont_tsv_endrow(&t);
    }
  if (b->stop_reason == CONT_PO_STOP_PERIOD) write_law(fp, b);
  footer(fp, b);
  return ferror(fp) ? CONT_EIO : CONT_SUCCESS;
}
