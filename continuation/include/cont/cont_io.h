/* cont/cont_io.h -- tab-separated writers for equilibrium branches and their
 * special points.  Every engine table (these, cont_curve2_write_tsv /
 * cont_curve2_write_special_tsv of cont_codim2.h, cont_po_write_branch /
 * cont_po_write_special of cont_po_branch.h) has the layout of the vesflow
 * command's tables (README "TSV tables"): every non-data line starts with
 * '#', so gnuplot, numpy.loadtxt and awk read the numbers directly.
 *   # cont-branch 2                       format name and version
 *   # units: the problem's own ...        "# key: value" lines: units,
 *   # n: 2                                dimensions, free parameter
 *   # np: 3                               index (cont_codim2: curve,
 *   # free_parameter_index: 0             free_parameter_indices: i,j,
 *   # legend: row, parameters, ...        fixed_parameters), what the
 *   # columns:<TAB>row<TAB>mu<TAB>...     columns hold, their names
 *   0<TAB>0.5<TAB>...                     one line per row
 * Numbers are printed with %.15g.
 *
 * No table ever contains nan or inf.  A number that does not apply to the
 * row is written "-" (not applicable: omega and l1 off HB, a off LP,
 * tf_hopf for n = 1, sparse problems or Hopf detection switched off,
 * eigenvalue columns beyond the point's count); l1 = 0 is a value (a
 * generalised-Hopf point).  A number that applies but came out non-finite
 * (a numerical failure) is written "-" as well, and a comment line after
 * the data rows names it:
 *   # warning: row <r> column <name>: value not finite (numerical failure),
 *   written as -
 * where <r> is the 0-based data line of that table (in the branch table the
 * same as its row column) and <name> the column header.  Readers: treat "-"
 * in a numeric column as "no value"; the '#' lines may be skipped.
 *
 * Branch table (format "cont-branch 2"), one row per accepted point and per
 * special point in order of arclength:
 *   row  <p names>  <x names>  n_unstable  tf_fold  tf_bp  tf_hopf  label
 * label is "-" for a regular point, EP (first/last), LP, BP or HB.
 * tf_hopf is "-" where it is not computed (cont_eq_tf_defined).
 * The last lines (comments) are the warnings (if any), then why the run
 * stopped ("# stopped: <reason>") and, if it failed, the status, the last
 * step tried and the corrector residual history.
 *
 * Special points (format "cont-special 2"):
 *   type  row  status  <p names>  <x names>  omega  l1  criticality  a
 *   n_unstable  ev0_re  ev0_im  ev1_re ...
 * criticality is "supercritical" (l1 < 0), "subcritical" (l1 > 0) for HB,
 * "-" otherwise; status is 0 for a located and polished point, else the
 * CONT_ code of the failed stage (its missing coefficients are then "-"
 * with a warning).  omega and l1 are "-" except at HB, a except at LP.  At
 * most max_ev eigenvalues per row ("-" beyond the point's own count). */
#ifndef CONT_IO_H
#define CONT_IO_H

#include <stdio.h>

#include "cont/cont_equilibrium.h"

#ifdef __cplusplus
extern "C" {
#endif

/* xnames (n) and pnames (np) may be NULL: "x0", "x1", ... / "p0", ...
 * Return CONT_SUCCESS or CONT_EIO. */
int cont_eq_write_branch(FILE *fp, const cont_eq *b, const char *const *xnames,
                         const char *const *pnames);
int cont_eq_write_special(FILE *fp, const cont_eq *b,
                          const char *const *xnames, const char *const *pnames,
                          int max_ev);
/* Restart from a saved table: read row `row` (the row column) of a branch
 * table written by cont_eq_write_branch into x (n) and p (np), reading fp
 * from its current position; then e.g. cont_eq_set(b, x, p, dir) starts a
 * branch there (its Newton polishes the printed %.15g values).
 * CONT_EINVAL if the table's n / np ("# n:", "# np:" lines) differ or the
 * row is missing or has a "-" in a parameter or state column, CONT_EIO on
 * a read error. */
int cont_eq_read_row(FILE *fp, int row, int n, int np, double *x,
                     double *p);

#ifdef __cplusplus
}
#endif
#endif
