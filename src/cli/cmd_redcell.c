/* src/cli/cmd_redcell.c -- `vesflow redcell`: fixed red-cell-like ellipsoids
 * in shear (vesflow/redcell.h): the Keller-Skalak arc and its thresholds,
 * Keller & Skalak's Table 1, and the Tran-Son-Tay overlays (cmd_redcell_tst.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_model.h"
#include "cmd_redcell.h"
#include "vesflow/redcell.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

static const char *const rc_table_names[] = {"ks-arc", "ks-table1", "tst-young",
                                             "tst-old", NULL};
#define RC_TABLE1_FILE "keller_skalak_1982_table1.tsv"
#define RC_THRESH_FILE "keller_skalak_1982_thresholds.tsv"
#define RC_TST_YOUNG_FILE "tran-son-tay_1984_young.tsv"
#define RC_TST_OLD_FILE "tran-son-tay_1984_old.tsv"

static const char *const arc_columns[] = {"s", "a1", "a2", "a3", "r2", "r3", "alpha_D", "f2",
                                          "f3", "eta_in_c", "KT_rigid", "root"};
#define ARC_NCOL (sizeof arc_columns / sizeof arc_columns[0])

/* State of a fixed ellipsoid at (eta_in, eta_mb); w allocated by the caller. */
static int state_at(const vf_surface_quad *w, const double ax[3], double eta_in,
                    double eta_mb, int f3, vf_redcell_state *st) {
  vf_redcell_visc v = {eta_in, eta_mb, (vf_f3_reading)f3};
  return vf_redcell_eval(w, ax, &v, st);
}

/* The first header lines of the two arc tables. */
static int arc_params(cli_tsv *w, const rc_options *o, const char *table) {
  int bad = cli_tsv_header(w, "redcell");
  bad |= cli_tsv_param_text(w, "table", table);
  bad |= cli_tsv_param(w, "vstar", o->vstar);
  bad |= cli_tsv_param(w, "volume", o->volume);
  bad |= cli_tsv_param(w, "eta_mb", o->eta_mb);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[o->f3]);
  return bad;
}

static int arc_header(cli_tsv *w, const rc_options *o, const vf_redcell_arc *arc) {
  int bad = arc_params(w, o, "ks-arc");
  bad |= cli_tsv_param(w, "points", (double)o->points);
  bad |= cli_tsv_param(w, "p_min", arc->fam.p_min);
  bad |= cli_tsv_param(w, "q_fold", arc->fam.q_fold);
  bad |= cli_tsv_param(w, "p_oblate", arc->p_oblate);
  bad |= cli_tsv_param(w, "p_prolate", arc->fam.p_prolate);
  bad |= cli_tsv_comment(w, "rows: %ld equal steps of s from s_oblate = %.6f (a3 = a1, upper "
                            "root) through the fold s = 0 to s_prolate = %.6f (a2 = a3, lower "
                            "root); a1 >= a3 >= a2, a1 a2 in the shear plane, a3 along the "
                            "vorticity", o->points, arc->s_oblate, arc->s_prolate);
  bad |= cli_tsv_comment(w, "eta_in_c: eta_in/eta0 where Keller-Skalak B = 1 (tank-treading "
                            "below, flipping above); KT_rigid = pi (r2 + 1/r2)");
  bad |= cli_tsv_comment(w, "units: a1 a2 a3 in um (volume in um^3), r2 = a2/a1, r3 = a3/a1; "
                            "the rest dimensionless");
  bad |= cli_tsv_columns(w, arc_columns, ARC_NCOL);
  return bad ? -1 : 0;
}

static int arc_row(cli_tsv *w, const vf_surface_quad *q, const rc_options *o,
                   const vf_redcell_arc *arc, double s) {
  double ax[3];
  vf_redcell_state ks;
  int st = vf_redcell_arc_axes(arc, s, ax);
  if (st == VF_SUCCESS) st = state_at(q, ax, 1.0, o->eta_mb, o->f3, &ks);
  if (st != VF_SUCCESS) return st;
  double um[3] = {ax[0], ax[1], ax[2]};
  if ((st = vf_redcell_scale_to_volume(um, o->volume))) return st;
  cli_tsv_cell c[ARC_NCOL] = {
      cli_tsv_num(s),         cli_tsv_num(um[0]),        cli_tsv_num(um[1]),
      cli_tsv_num(um[2]),     cli_tsv_num(ax[1]),        cli_tsv_num(ax[2]),
      cli_tsv_num(ks.alpha),  cli_tsv_num(ks.f2),        cli_tsv_num(ks.f3),
      cli_tsv_num(ks.eta_in_c), cli_tsv_num(ks.kt_rigid),
      cli_tsv_word(s < 0 ? "upper" : s > 0 ? "lower" : "fold")};
  return cli_tsv_row_cells(w, c) == 0 ? VF_SUCCESS : -1;
}

/* The arc at --arc-vstar and a surface quadrature for f3; NULL after a
 * message on failure. */
static vf_surface_quad *arc_setup(const cli_command *cmd, const rc_options *o,
                                  vf_redcell_arc *arc) {
  int st = vf_redcell_arc_init(arc, o->vstar);
  vf_surface_quad *q = st == VF_SUCCESS ? vf_surface_quad_alloc(96, 96, &st) : NULL;
  if (!q) cli_error(cmd, "arc at V* %.17g: %s", o->vstar, vf_strerror(st));
  return q;
}

int rc_write_arc(const cli_command *cmd, cli_tsv *w, const rc_options *o) {
  vf_redcell_arc arc;
  int st;
  vf_surface_quad *q = arc_setup(cmd, o, &arc);
  if (!q) return CLI_EXIT_NUMERIC;
  int code = CLI_EXIT_OK;
  if (arc_header(w, o, &arc) != 0) {
    cli_error(cmd, "header: %s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  }
  for (long k = 0; code == CLI_EXIT_OK && k < o->points; k++) {
    double t = (double)k / (double)(o->points - 1);
    double s = k == o->points - 1 ? arc.s_prolate : arc.s_oblate + t * (arc.s_prolate - arc.s_oblate);
    if ((st = arc_row(w, q, o, &arc, s)) != VF_SUCCESS) {
      cli_error(cmd, "at s = %.17g: %s (%zu rows written)", s,
                st < 0 ? cli_tsv_message(w) : vf_strerror(st), cli_tsv_rows(w));
      cli_tsv_comment(w, "error: stopped after %zu rows", cli_tsv_rows(w));
      code = CLI_EXIT_NUMERIC;
    }
  }
  vf_surface_quad_free(q);
  return code;
}

/* ---- Keller & Skalak Table 1 ---------------------------------------------- */

static const char *const t1_columns[] = {"a1", "a2", "a3", "a1_model", "a2_model", "a3_model",
                                         "vstar_data", "eta_in_c_data", "eta_in_c_model",
                                         "KT_rigid_data", "end"};
#define T1_NCOL (sizeof t1_columns / sizeof t1_columns[0])

/* Row of the thresholds table whose column `case` is name, or -1. */
static long case_row(const rc_data *d, const char *name) {
  int j = rc_data_col(d, "case");
  for (size_t i = 0; j >= 0 && i < d->nrows; i++)
    if (strcmp(d->cells[i][j], name) == 0) return (long)i;
  return -1;
}

/* Header: KS's stated thresholds beside the model's at the same shapes. */
static int t1_ks_params(cli_tsv *w, const vf_surface_quad *q, const rc_options *o,
                        const rc_data *th) {
  long ob = case_row(th, "oblate_r3_1"), t1 = case_row(th, "table1_shapes");
  double r2, r3, lam, kt, lo, hi;
  if (ob < 0 || t1 < 0 || rc_data_num(th, (size_t)ob, "r2", &r2) ||
      rc_data_num(th, (size_t)ob, "r3", &r3) || rc_data_num(th, (size_t)ob, "lambda_lo", &lam) ||
      rc_data_num(th, (size_t)ob, "KT_rigid", &kt) || rc_data_num(th, (size_t)t1, "lambda_lo", &lo) ||
      rc_data_num(th, (size_t)t1, "lambda_hi", &hi))
    return -2;
  double ax[3] = {1.0, r2, r3};
  vf_redcell_state ks;
  if (state_at(q, ax, 1.0, o->eta_mb, o->f3, &ks) != VF_SUCCESS) return -2;
  int bad = cli_tsv_param(w, "ks_table1_lambda_lo", lo);
  bad |= cli_tsv_param(w, "ks_table1_lambda_hi", hi);
  bad |= cli_tsv_param(w, "ks_oblate_r2", r2);
  bad |= cli_tsv_param(w, "ks_oblate_r3", r3);
  bad |= cli_tsv_param(w, "ks_oblate_lambda_c", lam);
  bad |= cli_tsv_param(w, "ks_oblate_eta_in_c_model", ks.eta_in_c);
  bad |= cli_tsv_param(w, "ks_oblate_KT_rigid", kt);
  bad |= cli_tsv_param(w, "ks_oblate_KT_rigid_model", ks.kt_rigid);
  return bad ? -1 : 0;
}

static int t1_header(cli_tsv *w, const vf_surface_quad *q, const rc_options *o,
                     const rc_data *rows, const rc_data *th) {
  int bad = arc_params(w, o, "ks-table1");
  bad |= cli_tsv_param_text(w, "data", rows->path);
  bad |= cli_tsv_param_text(w, "thresholds", th->path);
  int ks = t1_ks_params(w, q, o, th);
  if (ks == -2) return -2;
  bad |= ks;
  bad |= cli_tsv_comment(w, "rows: the rows of Keller & Skalak's Table 1; *_model: the arc "
                            "member at V* = vstar with the row's a3/a1 (the ends: a3 = a1 and "
                            "a2 = a3), scaled to the volume");
  bad |= cli_tsv_comment(w, "eta_in_c: eta_in/eta0 where Keller-Skalak B = 1 for the data's and "
                            "the model's axes; units: axes in um, the rest dimensionless");
  bad |= cli_tsv_columns(w, t1_columns, T1_NCOL);
  return bad ? -1 : 0;
}

/* The model's member for row i: its a3/a1, or the exact end. */
static int t1_model_axes(const vf_redcell_arc *arc, const rc_data *d, size_t i,
                         const double data[3], double ax[3]) {
  int j = rc_data_col(d, "end");
  const char *end = j >= 0 ? d->cells[i][j] : "-";
  double q = data[2] / data[0];
  if (strcmp(end, "oblate") == 0) q = 1.0;
  if (strcmp(end, "prolate") == 0) q = arc->fam.p_prolate;
  return vf_redcell_arc_axes_of_q(arc, q, ax);
}

static int t1_row(cli_tsv *w, const vf_surface_quad *q, const rc_options *o,
                  const vf_redcell_arc *arc, const rc_data *d, size_t i) {
  double a[3], m[3];
  if (rc_data_num(d, i, "a1", &a[0]) || rc_data_num(d, i, "a2", &a[1]) ||
      rc_data_num(d, i, "a3", &a[2]))
    return VF_EINVAL;
  vf_ellipsoid g;
  vf_redcell_state kd, km;
  int st = vf_ellipsoid_eval(a[0], a[1], a[2], &g);
  if (st == VF_SUCCESS) st = t1_model_axes(arc, d, i, a, m);
  if (st == VF_SUCCESS) st = vf_redcell_scale_to_volume(m, o->volume);
  if (st == VF_SUCCESS) st = state_at(q, a, 1.0, o->eta_mb, o->f3, &kd);
  if (st == VF_SUCCESS) st = state_at(q, m, 1.0, o->eta_mb, o->f3, &km);
  if (st != VF_SUCCESS) return st;
  int je = rc_data_col(d, "end");
  cli_tsv_cell c[T1_NCOL] = {
      cli_tsv_num(a[0]), cli_tsv_num(a[1]), cli_tsv_num(a[2]), cli_tsv_num(m[0]),
      cli_tsv_num(m[1]), cli_tsv_num(m[2]), cli_tsv_num(g.vstar), cli_tsv_num(kd.eta_in_c),
      cli_tsv_num(km.eta_in_c), cli_tsv_num(kd.kt_rigid),
      cli_tsv_word(je >= 0 ? d->cells[i][je] : "-")};
  return cli_tsv_row_cells(w, c) == 0 ? VF_SUCCESS : -1;
}

int rc_write_table1(const cli_command *cmd, cli_tsv *w, const rc_options *o,
                    const rc_data *rows, const rc_data *th) {
  vf_redcell_arc arc;
  int st;
  vf_surface_quad *q = arc_setup(cmd, o, &arc);
  if (!q) return CLI_EXIT_NUMERIC;
  int code = CLI_EXIT_OK, h = t1_header(w, q, o, rows, th);
  if (h != 0) {
    cli_error(cmd, h == -2 ? "'%s': no oblate_r3_1 / table1_shapes rows with numbers" : "header: %s",
              h == -2 ? th->path : cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  }
  for (size_t i = 0; code == CLI_EXIT_OK && i < rows->nrows; i++) {
    if ((st = t1_row(w, q, o, &arc, rows, i)) != VF_SUCCESS) {
      cli_error(cmd, "'%s' row %zu: %s (%zu rows written)", rows->path, i + 1,
                st < 0 ? cli_tsv_message(w) : vf_strerror(st), cli_tsv_rows(w));
      cli_tsv_comment(w, "error: stopped after %zu rows", cli_tsv_rows(w));
      code = CLI_EXIT_NUMERIC;
    }
  }
  vf_surface_quad_free(q);
  return code;
}

/* ---- the command ----------------------------------------------------------- */

static int parse_redcell(const cli_command *cmd, int argc, char **argv, rc_options *o) {
  cli_option opts[] = {
      {"table", 0, CLI_OPT_CHOICE, "T",
       "ks-arc (the a1 >= a3 >= a2 arc and its thresholds), ks-table1 (Keller & Skalak's "
       "Table 1 against the arc), tst-young or tst-old (Tran-Son-Tay et al. 1984 overlays)",
       0, 0, 0, rc_table_names, &o->table, 0, 0, NULL, 0, NULL},
      {"arc-vstar", 0, CLI_OPT_DOUBLE, "V", "reduced volume V* of the arc (ks-arc, ks-table1; "
       "0.6443 = 0.746^(3/2), Keller & Skalak's)", VF_VSTAR_MIN, VF_VSTAR_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->vstar, 0, 0, NULL, 0,
       "the range of the shape table, shape_table.h"},
      {"volume", 0, CLI_OPT_DOUBLE, "U", "volume in um^3 the arc's axes are scaled to", 0, 1e9,
       CLI_LO_OPEN | CLI_HI_CLOSED, NULL, &o->volume, 0, 0, NULL, 0, "a length scale only"},
      {"points", 0, CLI_OPT_LONG, "N", "rows of ks-arc, both ends included", 2, 100000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->points, 0, 0, NULL, 0,
       "each row is one surface quadrature (~1 ms): 1e5 rows take about two minutes"},
      CLI_OPTION_ETA_MB(&o->eta_mb, "eta_mb* of the thresholds (ks-arc, ks-table1)"),
      CLI_OPTION_F3(&o->f3),
      {"eta-out-cp", 0, CLI_OPT_DOUBLE, "X", "outer viscosity in cP (tst-*: the measured 35)",
       0, 1e6, CLI_LO_OPEN | CLI_HI_CLOSED, NULL, &o->eta_out_cp, 0, 0, NULL, 0, NULL},
      {"eta-in-cp", 0, CLI_OPT_DOUBLE, "X", "inner viscosity in cP (tst-*: the stated 10)",
       0, 1e6, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->eta_in_cp, 0, 0, NULL, 0, NULL},
      {"data", 0, CLI_OPT_STRING, "DIR", "folder of the published tables (data/README.md)", 0,
       0, 0, NULL, &o->data_dir, 0, 0, "the installed share/vesflow/data, else data/ of the checkout", 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "FILE", "write the table to FILE (atomically)", 0, 0, 0,
       NULL, &o->output, 0, 0, "stdout", 0, NULL},
  };
  return cli_parse(cmd, opts, sizeof opts / sizeof opts[0], argc, argv);
}

/* Read what the table needs from data/ (before any output): exit code. */
static int load_inputs(const cli_command *cmd, const rc_options *o, rc_data *a, rc_data *b) {
  static const char *const first[] = {NULL, RC_TABLE1_FILE, RC_TST_YOUNG_FILE, RC_TST_OLD_FILE};
  char err[1024];
  if (!first[o->table]) return CLI_EXIT_OK;
  int bad = rc_data_load(o->data_dir, first[o->table], a, err, sizeof err);
  if (!bad && o->table == 1) bad = rc_data_load(o->data_dir, RC_THRESH_FILE, b, err, sizeof err);
  if (bad) {
    cli_error(cmd, "--data: %s", err);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

static int run_table(const cli_command *cmd, cli_tsv *w, const rc_options *o,
                     const rc_data *a, const rc_data *b) {
  switch (o->table) {
  case 0: return rc_write_arc(cmd, w, o);
  case 1: return rc_write_table1(cmd, w, o, a, b);
  default: return rc_write_tst(cmd, w, o, a, o->table == 2);
  }
}

int cli_cmd_redcell(const cli_command *self, int argc, char **argv) {
  rc_options o = {0, 0.6443, 95.0, 101, 0.0, VF_F3_DEVIATORIC, 35.0, 10.0, NULL, NULL};
  int r = parse_redcell(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  rc_data *a = calloc(2, sizeof *a);
  if (!a) {
    cli_error(self, "out of memory");
    return CLI_EXIT_NUMERIC;
  }
  int code = load_inputs(self, &o, &a[0], &a[1]);
  char err[512];
  cli_tsv *w = code == CLI_EXIT_OK ? cli_tsv_open(o.output, err, sizeof err) : NULL;
  if (code == CLI_EXIT_OK && !w) {
    cli_error(self, "-o: %s", err);
    code = CLI_EXIT_USAGE;
  }
  if (w) {
    code = run_table(self, w, &o, &a[0], &a[1]);
    if (cli_tsv_commit(w, err, sizeof err) != 0 && code == CLI_EXIT_OK) {
      cli_error(self, "%s", err);
      code = CLI_EXIT_NUMERIC;
    }
  }
  free(a);
  return code;
}
