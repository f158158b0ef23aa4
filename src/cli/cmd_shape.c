/* src/cli/cmd_shape.c -- `vesflow shape`: the fixed-V* family as a table
 * (docs/model.md sections 2-4), one row per point of the regular coordinate. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "vesflow/energy.h"
#include "vesflow/model.h"
#include "vesflow/redcell.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

typedef struct {
  vf_params params;
  long points;
  int root; /* 0 lower (the model's family), 1 upper */
  const char *output;
} shape_options;

static const char *const shape_root_names[] = {"lower", "upper", NULL};

/* Columns of --root upper: no dF/dalpha (the energy's derivative along the
 * upper root enters no equation); eta_in_c is the fixed-shape threshold. */
static const char *const upper_columns[] = {
    "alpha_D", "a1", "a2", "a3", "F_8pi", "f0", "f1", "f2", "f3", "B", "s", "eta_in_c"};
#define UPPER_NCOL (sizeof upper_columns / sizeof upper_columns[0])

static const char *const shape_columns[] = {
    "alpha_D", "a1", "a2", "a3", "F_8pi", "dF_dalpha", "P_dF_dalpha",
    "f0", "f1", "f2", "f3", "B", "s"};
#define SHAPE_NCOL (sizeof shape_columns / sizeof shape_columns[0])
/* F of the sphere, 8 pi kappa: the unit of the F_8pi column */
#define EIGHT_PI (8.0 * 3.14159265358979323846)

/* Row k of n: the midpoint of cell k of [0, s_max] in s, so that neither
 * end is sampled: F' is infinite at alpha_max (s = 0) and B at alpha_D = 0
 * (s = s_max); the finite end values go into the header instead. */
static double row_s(double s_max, long k, long n) {
  return s_max * ((double)(n - 1 - k) + 0.5) / (double)n;
}

static void fill_row(const vf_model *model, const vf_shape_point *pt,
                     vf_f3_reading f3, double row[SHAPE_NCOL]) {
  size_t j = 0;
  row[j++] = pt->alpha;
  row[j++] = 1.0; /* a1 = 1: the family is scaled by the long axis */
  row[j++] = pt->p;
  row[j++] = pt->q;
  row[j++] = pt->F / EIGHT_PI; /* unit conversion: sphere = 1 */
  row[j++] = pt->dF_dalpha;
  row[j++] = pt->PdF;
  row[j++] = pt->f0;
  row[j++] = pt->f1;
  row[j++] = pt->f2;
  row[j++] = f3 == VF_F3_FULL ? pt->f3full : pt->f3dev;
  row[j++] = vf_model_B(model, pt->alpha);
  row[j++] = pt->s;
}

/* The first header lines of both roots: command, parameters, level, root. */
static int write_params(cli_tsv *w, const shape_options *o) {
  int bad = cli_tsv_header(w, "shape");
  bad |= cli_tsv_param(w, "vstar", o->params.vstar);
  bad |= cli_tsv_param(w, "eta_in", o->params.eta_in);
  bad |= cli_tsv_param(w, "eta_mb", o->params.eta_mb);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[o->params.f3]);
  bad |= cli_tsv_model_level(w, &o->params);
  if (o->root == 1) bad |= cli_tsv_param_text(w, "root", "upper");
  bad |= cli_tsv_param(w, "points", (double)o->points);
  return bad;
}

/* Finite facts about the two ends and the prolate member (header lines). */
static int write_end_values(cli_tsv *w, const vf_shape_table *table) {
  vf_shape_point end, oblate, prolate;
  int st = vf_shape_table_eval(table, 0.0, &end);
  st |= vf_shape_table_eval(table, vf_shape_table_s_max(table), &oblate);
  st |= vf_shape_table_eval(table, vf_shape_table_s_prolate(table), &prolate);
  if (st != VF_SUCCESS) return -1;
  int bad = 0;
  bad |= cli_tsv_param(w, "alpha_max", vf_shape_table_alpha_max(table));
  bad |= cli_tsv_param(w, "p_min", vf_shape_table_p_min(table));
  bad |= cli_tsv_param(w, "F_8pi_at_alpha_max", end.F / EIGHT_PI);
  bad |= cli_tsv_param(w, "F_8pi_oblate", oblate.F / EIGHT_PI);
  bad |= cli_tsv_param(w, "alpha_prolate", prolate.alpha);
  bad |= cli_tsv_param(w, "F_8pi_prolate", prolate.F / EIGHT_PI);
  return bad ? -1 : 0;
}

static int write_header(cli_tsv *w, const shape_options *o,
                        const vf_shape_table *table) {
  int bad = write_params(w, o);
  bad |= write_end_values(w, table);
  bad |= cli_tsv_comment(w, "rows: midpoints of %ld equal cells of "
                            "s = sqrt(alpha_max - alpha_D) in [0, s_max]",
                         o->points);
  bad |= cli_tsv_comment(w, "units: F_8pi = F/(8 pi kappa); dF_dalpha, "
                            "P_dF_dalpha in kappa; a1:a2:a3 with a1 = 1; "
                            "alpha_D, s, f0..f3 and B dimensionless");
  bad |= cli_tsv_columns(w, shape_columns, SHAPE_NCOL);
  return bad ? -1 : 0;
}

static int write_rows(const cli_command *cmd, cli_tsv *w,
                      const shape_options *o, const vf_shape_table *table,
                      const vf_model *model) {
  double row[SHAPE_NCOL];
  vf_shape_point pt;
  double s_max = vf_shape_table_s_max(table);
  for (long k = 0; k < o->points; k++) {
    double s = row_s(s_max, k, o->points);
    int st = vf_shape_table_eval(table, s, &pt);
    if (st != VF_SUCCESS) {
      cli_error(cmd, "evaluation at s = %.17g failed: %s (%zu rows written)",
                s, vf_strerror(st), cli_tsv_rows(w));
      return -1;
    }
    fill_row(model, &pt, o->params.f3, row);
    if (cli_tsv_row(w, row) != 0) {
      cli_error(cmd, "%s (%zu rows written)", cli_tsv_message(w),
                cli_tsv_rows(w));
      return -1;
    }
  }
  return 0;
}

/* ---- --root upper: the upper root from the a3 = a1 member to the fold --- */

static int write_upper_header(cli_tsv *w, const shape_options *o,
                              const vf_redcell_arc *arc) {
  int bad = write_params(w, o);
  bad |= cli_tsv_param(w, "alpha_max", arc->fam.alpha_max);
  bad |= cli_tsv_param(w, "p_min", arc->fam.p_min);
  bad |= cli_tsv_param(w, "q_fold", arc->fam.q_fold);
  bad |= cli_tsv_param(w, "p_oblate_upper", arc->p_oblate);
  bad |= cli_tsv_param(w, "s_oblate_upper", arc->s_oblate);
  bad |= cli_tsv_comment(w, "rows: midpoints of %ld equal cells of s in [s_oblate_upper, 0] "
                            "(s = -sqrt(alpha_max - alpha_D) on the upper root), from the "
                            "a3 = a1 member to the fold", o->points);
  bad |= cli_tsv_comment(w, "eta_in_c: the fixed-shape Keller-Skalak threshold (B = 1) at "
                            "--eta-mb; units: F_8pi = F/(8 pi kappa); a1:a2:a3 with a1 = 1; "
                            "the rest dimensionless");
  bad |= cli_tsv_columns(w, upper_columns, UPPER_NCOL);
  return bad ? -1 : 0;
}

/* One row of the upper root at s < 0. */
static int upper_row(const vf_surface_quad *q, const vf_redcell_arc *arc,
                     const shape_options *o, double s, double row[UPPER_NCOL]) {
  double ax[3];
  vf_surface_integrals si;
  vf_redcell_state ks;
  vf_redcell_visc v = {o->params.eta_in, o->params.eta_mb, o->params.f3};
  int st = vf_redcell_arc_axes(arc, s, ax);
  if (st == VF_SUCCESS) st = vf_surface_quad_eval(q, ax[0], ax[1], ax[2], &si);
  if (st == VF_SUCCESS) st = vf_redcell_eval(q, ax, &v, &ks);
  if (st != VF_SUCCESS) return st;
  double vals[UPPER_NCOL] = {ks.alpha, ax[0], ax[1], ax[2], si.F / EIGHT_PI, ks.f0,
                             ks.f1, ks.f2, ks.f3, ks.B, s, ks.eta_in_c};
  for (size_t j = 0; j < UPPER_NCOL; j++) row[j] = vals[j];
  return VF_SUCCESS;
}

static int write_upper_rows(const cli_command *cmd, cli_tsv *w, const shape_options *o,
                            const vf_redcell_arc *arc, const vf_surface_quad *q) {
  double row[UPPER_NCOL];
  for (long k = 0; k < o->points; k++) {
    double s = arc->s_oblate * ((double)(o->points - 1 - k) + 0.5) / (double)o->points;
    int st = upper_row(q, arc, o, s, row);
    if (st != VF_SUCCESS) {
      cli_error(cmd, "evaluation at s = %.17g failed: %s (%zu rows written)", s,
                vf_strerror(st), cli_tsv_rows(w));
      return -1;
    }
    if (cli_tsv_row(w, row) != 0) {
      cli_error(cmd, "%s (%zu rows written)", cli_tsv_message(w), cli_tsv_rows(w));
      return -1;
    }
  }
  return 0;
}

/* The whole --root upper table; CLI exit code. */
static int shape_upper(const cli_command *cmd, const shape_options *o) {
  char err[512];
  vf_redcell_arc arc;
  int st = vf_redcell_arc_init(&arc, o->params.vstar);
  vf_surface_quad *q = st == VF_SUCCESS ? vf_surface_quad_alloc(96, 96, &st) : NULL;
  if (!q) {
    cli_error(cmd, "upper root at V* %.17g: %s", o->params.vstar, vf_strerror(st));
    return CLI_EXIT_NUMERIC;
  }
  cli_tsv *w = cli_tsv_open(o->output, err, sizeof err);
  if (!w) {
    cli_error(cmd, "-o: %s", err);
    vf_surface_quad_free(q);
    return CLI_EXIT_USAGE;
  }
  int code = CLI_EXIT_OK;
  if (write_upper_header(w, o, &arc) != 0) {
    cli_error(cmd, "header: %s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  } else if (write_upper_rows(cmd, w, o, &arc, q) != 0) {
    cli_tsv_comment(w, "error: stopped after %zu rows", cli_tsv_rows(w));
    code = CLI_EXIT_NUMERIC;
  }
  if (cli_tsv_commit(w, err, sizeof err) != 0 && code == CLI_EXIT_OK) {
    cli_error(cmd, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  vf_surface_quad_free(q);
  return code;
}

static int parse_shape(const cli_command *cmd, int argc, char **argv,
                       shape_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      CLI_OPTION_F3(&f3),
      {"points", 0, CLI_OPT_LONG, "N", "number of rows", 2,
       100000, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->points, 0, 0, NULL, 0,
       "1e5 rows take seconds; the table itself has 40-48 Chebyshev nodes"},
      {"root", 0, CLI_OPT_CHOICE, "R",
       "lower: the model's family (oblate a1 = a2 to the fold); upper: the upper "
       "root from the fold to the a3 = a1 member (red-cell-like, a1 >= a3 >= a2)",
       0, 0, 0, shape_root_names, &o->root, 0, 0, NULL, 0, NULL},
      {"model", 0, CLI_OPT_CHOICE, "M",
       "model level whose family is listed: ellipsoid or fixed-shape (the same "
       "family); the qs levels are refused", 0, 0, 0, cli_model_names,
       (int *)&o->params.level, 0, 0, "ellipsoid", 0, NULL},
      CLI_OPTION_ETA_IN(&o->params.eta_in, "eta_in* for the column B"),
      CLI_OPTION_ETA_MB(&o->params.eta_mb, "eta_mb* for the column B"),
      {"output", 'o', CLI_OPT_STRING, "FILE",
       "write the table to FILE (atomically)", 0, 0, 0, NULL,
       &o->output, 0, 0, "stdout", 0, NULL},
  };
  int r = cli_parse(cmd, opts, sizeof opts / sizeof opts[0], argc, argv);
  o->params.f3 = (vf_f3_reading)f3;
  if (r == CLI_PARSE_OK && o->params.level != VF_MODEL_ELLIPSOID &&
      o->params.level != VF_MODEL_FIXED_SHAPE) {
    /* the qs levels describe the shape by l = 2 amplitudes, not by this family */
    cli_error(cmd, "--model must be ellipsoid or fixed-shape (the levels with the "
                   "ellipsoid family), got '%s'", cli_model_names[o->params.level]);
    return CLI_PARSE_ERROR;
  }
  return r;
}

int cli_cmd_shape(const cli_command *self, int argc, char **argv) {
  shape_options o;
  char err[512];
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  vf_params_default(&o.params);
  o.params.eta_in = 1.0;
  o.params.eta_mb = 0.0;
  o.points = 101;
  o.root = 0;
  o.output = NULL;
  int r = parse_shape(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  if (o.root == 1) {
    int code = cli_model_check(self, &o.params);
    return code != CLI_EXIT_OK ? code : shape_upper(self, &o);
  }

  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  cli_tsv *w = cli_tsv_open(o.output, err, sizeof err);
  if (!w) {
    cli_error(self, "-o: %s", err);
    cli_model_release(table, model);
    return CLI_EXIT_USAGE;
  }
  if (write_header(w, &o, table) != 0) {
    cli_error(self, "header: %s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  } else if (write_rows(self, w, &o, table, model) != 0) {
    cli_tsv_comment(w, "error: stopped after %zu rows", cli_tsv_rows(w));
    code = CLI_EXIT_NUMERIC;
  }
  /* a failure already reported above usually explains a failed commit */
  if (cli_tsv_commit(w, err, sizeof err) != 0 && code == CLI_EXIT_OK) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  cli_model_release(table, model);
  return code;
}
