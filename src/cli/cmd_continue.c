/* src/cli/cmd_continue.c -- `vesflow continue`: equilibrium branches of the
 * model in one parameter, from every fixed point at the start value, with
 * folds (LP) and Hopf points (HB, with omega and the first Lyapunov
 * coefficient l1) labelled.  Numerics: vf_fp_find (fixed_points.h), the
 * adapter vf_problem (problem.h) and the engine's cont_eq
 * (cont_equilibrium.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_status.h"
#include "vesflow/fixed_points.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

static const char *const vary_names[] = {"shear", "eta-in", "eta-mb", NULL};
/* column / header names of the varied parameter, indexed by vf_param_id */
static const char *const param_column[] = {"shear", "eta_in", "eta_mb"};

static const char *const branch_columns[] = {
    "branch", "point", "PARAM", "alpha_D", "theta", "s", "n_unstable",
    "trace", "det", "type", "label"};
#define BR_NCOL (sizeof branch_columns / sizeof branch_columns[0])
static const char *const special_columns[] = {
    "branch", "point", "label", "status", "PARAM", "alpha_D", "theta", "s",
    "omega", "coef", "ev1_re", "ev1_im", "ev2_re", "ev2_im"};
#define SP_NCOL (sizeof special_columns / sizeof special_columns[0])

typedef struct {
  vf_params params;
  int vary;           /* vf_param_id */
  double from, to;
  int log_scale;
  long max_points;
  double step_max;
  const char *output;
  const char *special;
} cont_options;

typedef struct {
  const cli_command *cmd;
  const cont_options *o;
  vf_problem *pr;
  cli_tsv *br, *sp; /* sp may be NULL (no --special) */
  int code;
} cont_run;

static int parse_cont(const cli_command *cmd, int argc, char **argv, cont_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      {"vary", 0, CLI_OPT_CHOICE, "P", "the continuation parameter: shear, eta-in or eta-mb",
       0, 0, 0, vary_names, &o->vary, 1, 0, NULL},
      {"from", 0, CLI_OPT_DOUBLE, "A", "start value of the varied parameter", 0, 0,
       CLI_LO_CLOSED, NULL, &o->from, 1, 0, NULL},
      {"to", 0, CLI_OPT_DOUBLE, "B", "end value of the varied parameter (!= --from)", 0, 0,
       CLI_LO_CLOSED, NULL, &o->to, 1, 0, NULL},
      {"eta-in", 0, CLI_OPT_DOUBLE, "X", "inner viscosity eta_in* (unless varied)", 0, 0,
       CLI_LO_CLOSED, NULL, &o->params.eta_in, 0, 0, NULL},
      {"eta-mb", 0, CLI_OPT_DOUBLE, "Y", "membrane viscosity eta_mb* (unless varied)", 0, 0,
       CLI_LO_CLOSED, NULL, &o->params.eta_mb, 0, 0, NULL},
      {"shear", 0, CLI_OPT_DOUBLE, "G", "reduced shear rate gamma_dot* (unless varied)", 0, 0,
       CLI_LO_OPEN, NULL, &o->params.shear, 0, 0, NULL},
      CLI_OPTION_F3(&f3),
      {"log", 0, CLI_OPT_FLAG, NULL,
       "continue in ln(parameter): steps uniform in decades (needs --from, --to > 0)", 0, 0, 0,
       NULL, &o->log_scale, 0, 0, ""},
      {"max-points", 0, CLI_OPT_LONG, "N", "accepted points per branch at most", 10, 1000000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->max_points, 0, 0, NULL},
      {"step-max", 0, CLI_OPT_DOUBLE, "H",
       "largest arclength step in (s, theta, parameter or its log)", 0, 10,
       CLI_LO_OPEN | CLI_HI_CLOSED, NULL, &o->step_max, 0, 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "FILE", "write the branch table to FILE (atomically)", 0,
       0, 0, NULL, &o->output, 0, 0, "stdout"},
      {"special", 0, CLI_OPT_STRING, "FILE", "write the special-point table to FILE", 0, 0, 0,
       NULL, &o->special, 0, 0, "none"},
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(cmd, opts, nopt, argc, argv);
  o->params.f3 = (vf_f3_reading)f3;
  if (r != CLI_PARSE_OK) return r;
  const char *pname = vary_names[o->vary];
  if (o->from == o->to) {
    cli_error(cmd, "--from and --to must differ, got %g twice", o->from);
    return CLI_PARSE_ERROR;
  }
  if ((o->log_scale || o->vary == VF_PAR_SHEAR) && !(o->from > 0 && o->to > 0)) {
    cli_error(cmd, "--from and --to must be > 0 %s, got %g and %g",
              o->log_scale ? "with --log" : "for --vary shear", o->from, o->to);
    return CLI_PARSE_ERROR;
  }
  cli_option *given = cli_find_option(opts, nopt, pname);
  if (given && given->given) {
    cli_error(cmd, "--%s is the varied parameter: give its range with --from/--to only", pname);
    return CLI_PARSE_ERROR;
  }
  if (o->special && o->output && strcmp(o->special, o->output) == 0 &&
      strcmp(o->output, "-") != 0) {
    cli_error(cmd, "--special and -o name the same file '%s'", o->output);
    return CLI_PARSE_ERROR;
  }
  return CLI_PARSE_OK;
}

static void set_varied(vf_params *p, int which, double value) {
  if (which == VF_PAR_SHEAR) p->shear = value;
  else if (which == VF_PAR_ETA_IN) p->eta_in = value;
  else p->eta_mb = value;
}

static int write_header(cli_tsv *w, const cont_options *o, const char *const *cols, size_t ncol,
                        int special) {
  const char *names[SP_NCOL > BR_NCOL ? SP_NCOL : BR_NCOL];
  for (size_t i = 0; i < ncol; i++) /* "PARAM" is the varied parameter's column */
    names[i] = strcmp(cols[i], "PARAM") == 0 ? param_column[o->vary] : cols[i];
  int bad = cli_tsv_header(w, "continue");
  bad |= cli_tsv_model_params(w, &o->params);
  bad |= cli_tsv_param_text(w, "vary", param_column[o->vary]);
  bad |= cli_tsv_param(w, "from", o->from);
  bad |= cli_tsv_param(w, "to", o->to);
  bad |= cli_tsv_param_text(w, "log", o->log_scale ? "yes" : "no");
  bad |= cli_tsv_param(w, "max_points", (double)o->max_points);
  bad |= cli_tsv_param(w, "step_max", o->step_max);
  bad |= cli_tsv_comment(w, "(the %s value above is the start; it is the varied parameter)",
                         param_column[o->vary]);
  bad |= cli_tsv_comment(w, "branch k starts at fixed point k (sorted by alpha_D) at %s = from; "
                            "a branch that returns to from via a fold is traced from both ends",
                         param_column[o->vary]);
  bad |= cli_tsv_comment(w, "label (a word): - regular point, LP fold, BP branch point, "
                            "HB Hopf, EP start or end of a branch");
  if (special)
    bad |= cli_tsv_comment(w, "omega: HB imaginary part of the critical pair, 0 for LP/BP; "
                              "coef: LP fold coefficient a = <p,B(q,q)>/2, HB first Lyapunov "
                              "coefficient l1 (< 0 supercritical), BP 0; status 0 = located and "
                              "polished, else the cont_ status code of the failed stage");
  else
    bad |= cli_tsv_comment(w, "theta in radians, continuous along a branch (mod pi); "
                              "s = sqrt(alpha_max - alpha_D); type (a word): stable_node, "
                              "unstable_node, stable_focus, unstable_focus, saddle, nonhyperbolic");
  bad |= cli_tsv_columns(w, names, ncol);
  return bad ? -1 : 0;
}

static int emit(cont_run *R, cli_tsv *w, const cli_tsv_cell *row) {
  if (cli_tsv_row_cells(w, row) == 0) return 0;
  cli_error(R->cmd, "%s", cli_tsv_message(w));
  R->code = CLI_EXIT_NUMERIC;
  return -1;
}

/* The label word of a branch row or special point: cont_sp_label's name,
 * "-" for a regular point (an empty cell would shift the columns). */
static const char *label_word(int type) {
  const char *label = cont_sp_label(type);
  return label[0] ? label : "-";
}

static int write_rows(cont_run *R, int branch, const cont_eq *b) {
  for (int i = 0; i < cont_eq_nrows(b); i++) {
    cont_eq_row row;
    vf_fixed_point fp;
    cont_eq_get_row(b, i, &row);
    int st = vf_problem_classify(R->pr, row.x, row.p, &fp);
    if (st != VF_SUCCESS) {
      cli_error(R->cmd, "branch %d point %d: %s", branch, i, vf_strerror(st));
      R->code = CLI_EXIT_NUMERIC;
      return -1;
    }
    double pv = vf_problem_param_value(R->pr, row.p, (vf_param_id)R->o->vary);
    cli_tsv_cell v[BR_NCOL] = {
        cli_tsv_num(branch),    cli_tsv_num(i),          cli_tsv_num(pv),
        cli_tsv_num(fp.alpha),  cli_tsv_num(fp.theta),   cli_tsv_num(fp.s),
        cli_tsv_num(row.nunstable), cli_tsv_num(fp.trace), cli_tsv_num(fp.det),
        cli_tsv_word(vf_fp_type_name(fp.type)), cli_tsv_word(label_word(row.type))};
    if (emit(R, R->br, v) != 0) return -1;
  }
  return 0;
}

/* The special-point row; returns 0 if every number in it is finite. */
static int special_row(cont_run *R, int branch, const cont_eq_special *sp,
                       cli_tsv_cell v[SP_NCOL], double *pv, double *alpha, double *theta) {
  *pv = vf_problem_param_value(R->pr, sp->p, (vf_param_id)R->o->vary);
  vf_problem_physical(R->pr, sp->x, alpha, theta);
  double omega = sp->type == CONT_SP_HOPF ? sp->omega : 0.0;
  double coef = sp->type == CONT_SP_HOPF ? sp->l1 : sp->type == CONT_SP_FOLD ? sp->a : 0.0;
  double num[SP_NCOL] = {branch, sp->row, 0.0, sp->status, *pv, *alpha, *theta, sp->x[0],
                         omega, coef,
                         sp->neig > 0 ? sp->ev_re[0] : NAN, sp->neig > 0 ? sp->ev_im[0] : NAN,
                         sp->neig > 1 ? sp->ev_re[1] : NAN, sp->neig > 1 ? sp->ev_im[1] : NAN};
  int finite = 1;
  for (size_t j = 0; j < SP_NCOL; j++) {
    v[j] = cli_tsv_num(num[j]);
    finite &= isfinite(num[j]) != 0;
  }
  v[2] = cli_tsv_word(label_word(sp->type)); /* the "label" column */
  return finite ? 0 : -1;
}

static int write_specials(cont_run *R, int branch, const cont_eq *b) {
  for (int k = 0; k < cont_eq_nspecial(b); k++) {
    cont_eq_special sp;
    cli_tsv_cell v[SP_NCOL];
    double pv, alpha, theta;
    cont_eq_get_special(b, k, &sp);
    if (special_row(R, branch, &sp, v, &pv, &alpha, &theta) != 0) {
      /* e.g. l1 could not be computed: say so instead of printing a NaN */
      cli_error(R->cmd, "branch %d: %s at %s = %.10g, alpha_D = %.10g: normal form or "
                "eigenvalues not available (%s)", branch, cont_sp_label(sp.type),
                param_column[R->o->vary], pv, alpha, cont_strerror(sp.status));
      if (R->sp)
        cli_tsv_comment(R->sp, "branch %d: %s at %s = %.17g, alpha_D = %.17g, theta = %.17g: "
                        "not tabulated, normal form or eigenvalues not available",
                        branch, cont_sp_label(sp.type), param_column[R->o->vary], pv, alpha,
                        theta);
      R->code = CLI_EXIT_NUMERIC;
      continue;
    }
    if (R->sp && emit(R, R->sp, v) != 0) return -1;
  }
  return 0;
}

/* Report why a branch stopped early, with its last good point. */
static void report_failure(cont_run *R, int branch, const cont_eq *b, int st) {
  const cont_curve_failure_info *fi = cont_eq_failure(b);
  const char *what = fi && fi->what ? fi->what : "";
  int n = cont_eq_nrows(b);
  char last[256] = "no point";
  if (n > 0) {
    cont_eq_row row;
    cont_eq_get_row(b, n - 1, &row);
    double alpha, theta;
    vf_problem_physical(R->pr, row.x, &alpha, &theta);
    snprintf(last, sizeof last, "%s = %.10g, alpha_D = %.10g, theta = %.10g",
             param_column[R->o->vary],
             vf_problem_param_value(R->pr, row.p, (vf_param_id)R->o->vary), alpha, theta);
  }
  cli_error(R->cmd, "branch %d stopped: %s%s%s after %d points; last good point %s", branch,
            cont_strerror(st), what[0] ? ": " : "", what, n, last);
  cli_tsv_comment(R->br, "error: branch %d stopped: %s%s%s; last good point %s", branch,
                  cont_strerror(st), what[0] ? ": " : "", what, last);
  R->code = CLI_EXIT_NUMERIC;
}

/* A viscosity cannot go below 0 (the model rejects it), so a branch that
 * comes back to eta = 0 ends with the tracer's step shrinking onto the
 * bound: that is the end of the range, not a failure.  "At the bound" =
 * within BOUND_TOL of 0 relative to the range. */
#define BOUND_TOL 1e-7

static int ended_at_bound(const cont_run *R, const cont_eq *b, int st) {
  int n = cont_eq_nrows(b);
  if (st != CONT_ESTEP || R->o->vary == VF_PAR_SHEAR || n == 0) return 0;
  cont_eq_row row;
  cont_eq_get_row(b, n - 1, &row);
  double v = vf_problem_param_value(R->pr, row.p, (vf_param_id)R->o->vary);
  return fabs(v) <= BOUND_TOL * fmax(1.0, fabs(R->o->to - R->o->from));
}

/* Continue one branch from the fixed point x0 at the engine parameters p0:
 * the start direction is the parameter axis, oriented towards --to (the
 * tracer corrects the start at fixed parameter and orients its tangent). */
static int trace_branch(cont_run *R, cont_eq *b, int branch, const double x0[2],
                        const double *p0) {
  double dir[3] = {0.0, 0.0, R->o->to > R->o->from ? 1.0 : -1.0};
  int st = cont_eq_set_along(b, x0, p0, dir, 0.0);
  while (st == CONT_SUCCESS && cont_eq_test(b) == CONT_SUCCESS) st = cont_eq_iterate(b);
  if (ended_at_bound(R, b, st))
    cli_tsv_comment(R->br, "branch %d ended at the bound %s = 0", branch, param_column[R->o->vary]);
  else if (st != CONT_SUCCESS)
    report_failure(R, branch, b, st);
  else if (cont_eq_stop_reason(b) == CONT_CURVE_MAXPOINTS)
    cli_tsv_comment(R->br, "branch %d stopped at --max-points %ld before leaving [from, to]",
                    branch, R->o->max_points);
  else if (cont_eq_stop_reason(b) == CONT_CURVE_CLOSED)
    cli_tsv_comment(R->br, "branch %d is a closed curve (returned to its start)", branch);
  if (write_rows(R, branch, b) != 0) return -1;
  return write_specials(R, branch, b);
}

static int continue_all(cont_run *R, const vf_model *model) {
  const cont_options *o = R->o;
  vf_fp_workspace *ws = vf_fp_alloc(NULL);
  cont_eval *E = cont_eval_alloc(vf_problem_cont(R->pr), NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.curve.max_points = (int)o->max_points;
  par.curve.hmax = o->step_max;
  if (par.curve.h0 > par.curve.hmax) par.curve.h0 = par.curve.hmax;
  cont_eq *b = E ? cont_eq_alloc(E, o->vary, &par) : NULL;
  int ret = -1;
  if (!ws || !E || !b) {
    cli_error(R->cmd, "continuation workspace: %s", vf_strerror(VF_ENOMEM));
    goto done;
  }
  double lo = vf_problem_param_coord(R->pr, fmin(o->from, o->to), (vf_param_id)o->vary);
  double hi = vf_problem_param_coord(R->pr, fmax(o->from, o->to), (vf_param_id)o->vary);
  cont_eq_set_pbox(b, lo, hi);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  int st = vf_fp_find(ws, model, fp, VF_FP_MAX_POINTS, &n);
  if (st != VF_SUCCESS) {
    cli_error(R->cmd, "fixed points at %s = %g: %s", param_column[o->vary], o->from,
              vf_strerror(st));
    goto done;
  }
  if (n > VF_FP_MAX_POINTS) n = VF_FP_MAX_POINTS;
  cli_tsv_comment(R->br, "%zu fixed point(s) at %s = %.17g", n, param_column[o->vary], o->from);
  double p0[VF_PROBLEM_NP];
  vf_problem_param_vector(R->pr, p0);
  ret = 0;
  for (size_t i = 0; i < n && ret == 0; i++) {
    double x0[2] = {fp[i].s, fp[i].theta};
    ret = trace_branch(R, b, (int)i, x0, p0);
  }
done:
  cont_eq_free(b);
  cont_eval_free(E);
  vf_fp_free(ws);
  return ret;
}

static int open_tables(cont_run *R) {
  char err[512];
  R->br = cli_tsv_open(R->o->output, err, sizeof err);
  if (!R->br) {
    cli_error(R->cmd, "-o: %s", err);
    return -1;
  }
  if (R->o->special) {
    R->sp = cli_tsv_open(R->o->special, err, sizeof err);
    if (!R->sp) {
      cli_error(R->cmd, "--special: %s", err);
      cli_tsv_discard(R->br);
      R->br = NULL;
      return -1;
    }
  }
  int bad = write_header(R->br, R->o, branch_columns, BR_NCOL, 0);
  if (R->sp) bad |= write_header(R->sp, R->o, special_columns, SP_NCOL, 1);
  if (bad) {
    cli_error(R->cmd, "header: %s", cli_tsv_message(R->br));
    R->code = CLI_EXIT_NUMERIC;
  }
  return 0;
}

static void commit_tables(cont_run *R) {
  char err[512];
  if (R->br && cli_tsv_commit(R->br, err, sizeof err) != 0) {
    cli_error(R->cmd, "%s", err);
    R->code = CLI_EXIT_NUMERIC;
  }
  if (R->sp && cli_tsv_commit(R->sp, err, sizeof err) != 0) {
    cli_error(R->cmd, "%s", err);
    R->code = CLI_EXIT_NUMERIC;
  }
}

int cli_cmd_continue(const cli_command *self, int argc, char **argv) {
  cont_options o;
  memset(&o, 0, sizeof o);
  vf_params_default(&o.params);
  o.params.eta_in = 1.0;
  o.params.eta_mb = 0.0;
  o.params.shear = 1.0;
  o.max_points = 2000;
  o.step_max = 0.1;
  int r = parse_cont(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  set_varied(&o.params, o.vary, o.from);

  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  /* the end value must be acceptable to the model too */
  vf_params pend = o.params;
  set_varied(&pend, o.vary, o.to);
  char msg[256] = "";
  if (vf_params_check(&pend, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(self, "--to %g rejected by the model: %s", o.to, msg);
    cli_model_release(table, model);
    return CLI_EXIT_USAGE;
  }
  int st;
  cont_run R = {self, &o, vf_problem_alloc(table, &o.params, NULL, &st), NULL, NULL, CLI_EXIT_OK};
  if (!R.pr || (o.log_scale && vf_problem_set_log(R.pr, (vf_param_id)o.vary, 1) != VF_SUCCESS)) {
    cli_error(self, "continuation problem: %s", vf_strerror(R.pr ? VF_EINVAL : st));
    vf_problem_free(R.pr);
    cli_model_release(table, model);
    return CLI_EXIT_NUMERIC;
  }
  if (open_tables(&R) != 0) {
    vf_problem_free(R.pr);
    cli_model_release(table, model);
    return CLI_EXIT_USAGE;
  }
  if (continue_all(&R, model) != 0) R.code = CLI_EXIT_NUMERIC;
  commit_tables(&R);
  vf_problem_free(R.pr);
  cli_model_release(table, model);
  return R.code;
}
