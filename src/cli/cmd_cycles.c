/* src/cli/cmd_cycles.c -- `vesflow cycles`: swinging and tumbling cycles of
 * the model continued in one parameter, with their period, multiplier,
 * amplitudes and the end at the tumbling-to-swinging connection.
 * Numerics: vf_cycles (vesflow/cycles.h); this file parses, calls, writes. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_output.h"
#include "cli_tsv.h"
#include "vesflow/cycles.h"
#include "vesflow/status.h"

static const char *const cyc_vary_names[] = {"shear", "eta-in", "eta-mb", NULL};
static const char *const cyc_kind_names[] = {"swinging", "tumbling", NULL};
static const char *const cyc_param_column[] = {"shear", "eta_in", "eta_mb"};

static const char *const cyc_branch_columns[] = {
    "branch", "point", "PARAM", "period", "multiplier", "alpha_min", "alpha_max",
    "theta_min", "theta_max", "amplitude", "winding", "stable", "label"};
#define CYC_BR_NCOL (sizeof cyc_branch_columns / sizeof cyc_branch_columns[0])
static const char *const cyc_special_columns[] = {
    "branch", "point", "label", "PARAM", "period", "multiplier", "alpha_min",
    "l1", "omega", "p_star", "shear_conn"};
#define CYC_SP_NCOL (sizeof cyc_special_columns / sizeof cyc_special_columns[0])

typedef struct {
  vf_params params;
  int vary, kind;
  double from, to, alpha_end;
  long max_points;
  const char *output, *special;
} cyc_options;

typedef struct {
  const cli_command *cmd;
  const cyc_options *o;
  vf_cycles *w;
  cli_tsv *br, *sp;
  int code;
} cyc_run;

/* Range checks beyond the option table (the varied option's own range). */
static int cyc_check(const cli_command *cmd, cli_option *opts, size_t nopt,
                     const cyc_options *o) {
  const char *pname = cyc_vary_names[o->vary];
  if (o->from == o->to) {
    cli_error(cmd, "--from and --to must differ, got %g twice", o->from);
    return CLI_PARSE_ERROR;
  }
  if (o->vary == VF_PAR_SHEAR && !(o->from > 0 && o->to > 0)) {
    cli_error(cmd, "--from and --to must be > 0 for --vary shear, got %g and %g", o->from,
              o->to);
    return CLI_PARSE_ERROR;
  }
  cli_option *given = cli_find_option(opts, nopt, pname);
  if (given && given->given) {
    cli_error(cmd, "--%s is the varied parameter: give its range with --from/--to only", pname);
    return CLI_PARSE_ERROR;
  }
  if (cli_check_value(cmd, given, "--from", o->from) != CLI_PARSE_OK ||
      cli_check_value(cmd, given, "--to", o->to) != CLI_PARSE_OK)
    return CLI_PARSE_ERROR;
  if (o->special && cli_output_same_file(o->special, o->output)) {
    cli_error(cmd, "-o '%s' and --special '%s' name the same file", o->output, o->special);
    return CLI_PARSE_ERROR;
  }
  return CLI_PARSE_OK;
}

static int cyc_parse(const cli_command *cmd, int argc, char **argv, cyc_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      {"vary", 0, CLI_OPT_CHOICE, "P", "the continuation parameter: shear, eta-in or eta-mb",
       0, 0, 0, cyc_vary_names, &o->vary, 1, 0, NULL, 0, NULL},
      {"from", 0, CLI_OPT_DOUBLE, "A", "start value of the varied parameter", 0, 0,
       CLI_LO_CLOSED, NULL, &o->from, 1, 0, NULL, 0,
       "and within the range of the --vary option"},
      {"to", 0, CLI_OPT_DOUBLE, "B", "end value of the varied parameter (!= --from)", 0, 0,
       CLI_LO_CLOSED, NULL, &o->to, 1, 0, NULL, 0,
       "and within the range of the --vary option"},
      {"kind", 0, CLI_OPT_CHOICE, "K",
       "swinging (from the Hopf points in the range) or tumbling (from the orbit at --from)",
       0, 0, 0, cyc_kind_names, &o->kind, 0, 0, "swinging", 0, NULL},
      CLI_OPTION_ETA_IN(&o->params.eta_in, "inner viscosity eta_in* (unless varied)"),
      CLI_OPTION_ETA_MB(&o->params.eta_mb, "membrane viscosity eta_mb* (unless varied)"),
      CLI_OPTION_SHEAR(&o->params.shear, "reduced shear rate gamma_dot* (unless varied)", 1, 0),
      CLI_OPTION_F3(&f3),
      {"alpha-end", 0, CLI_OPT_DOUBLE, "A",
       "a branch stops where min alpha_D over the cycle falls to A alpha_max (the connection "
       "at alpha_D = 0)", VF_CYC_ALPHA_END_MIN, 0.1, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL,
       &o->alpha_end, 0, 0, NULL, 0,
       "below, the collocation mesh no longer resolves the flip near alpha_D = 0 "
       "(VF_CYC_ALPHA_END_MIN, cycles.h)"},
      {"max-points", 0, CLI_OPT_LONG, "N", "accepted points per branch at most", 10, 100000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->max_points, 0, 0, NULL, 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "FILE", "write the branch table to FILE (atomically)", 0,
       0, 0, NULL, &o->output, 0, 0, "stdout", 0, NULL},
      {"special", 0, CLI_OPT_STRING, "FILE", "write the special-point table to FILE", 0, 0, 0,
       NULL, &o->special, 0, 0, "none", 0, NULL},
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(cmd, opts, nopt, argc, argv);
  o->params.f3 = (vf_f3_reading)f3;
  return r != CLI_PARSE_OK ? r : cyc_check(cmd, opts, nopt, o);
}

static int cyc_header(cli_tsv *w, const cyc_options *o, int special) {
  const char *const *cols = special ? cyc_special_columns : cyc_branch_columns;
  size_t ncol = special ? CYC_SP_NCOL : CYC_BR_NCOL;
  const char *names[CYC_BR_NCOL > CYC_SP_NCOL ? CYC_BR_NCOL : CYC_SP_NCOL];
  for (size_t i = 0; i < ncol; i++)
    names[i] = strcmp(cols[i], "PARAM") == 0 ? cyc_param_column[o->vary] : cols[i];
  int bad = cli_tsv_header(w, "cycles");
  bad |= cli_tsv_model_params(w, &o->params);
  bad |= cli_tsv_param_text(w, "vary", cyc_param_column[o->vary]);
  bad |= cli_tsv_param(w, "from", o->from);
  bad |= cli_tsv_param(w, "to", o->to);
  bad |= cli_tsv_param_text(w, "kind", cyc_kind_names[o->kind]);
  bad |= cli_tsv_param(w, "alpha_end", o->alpha_end);
  bad |= cli_tsv_comment(w, "(the %s value above is the start; it is the varied parameter)",
                         cyc_param_column[o->vary]);
  if (special)
    bad |= cli_tsv_comment(w, "label: HB Hopf start (l1, omega in tau units), EP start or end, "
                              "LPC fold of cycles, PD, NS, TS end at alpha_D -> 0; p_star: "
                              "the connection parameter extrapolated from alpha_min^nu linear "
                              "in the parameter; shear_conn: the connection's shear located "
                              "at the viscosities of p_star (vesflow/tsconnect.h); "
                              CLI_TSV_NA " = not defined at the point");
  else
    bad |= cli_tsv_comment(w, "period in tau = eta0 R_S^3/kappa; multiplier: the nontrivial "
                              "Floquet multiplier; theta range over one period (midpoint in "
                              "(-pi/2, pi/2]); amplitude: rms deviation of (s, theta) over the "
                              "cycle; winding: rotations of theta by pi per period; stable 1 if "
                              "|multiplier| < 1; label as in the special-point table, - else");
  bad |= cli_tsv_columns(w, names, ncol);
  return bad ? -1 : 0;
}

static int cyc_emit(cyc_run *R, cli_tsv *w, const cli_tsv_cell *row) {
  if (cli_tsv_row_cells(w, row) == 0) return 0;
  cli_error(R->cmd, "%s", cli_tsv_message(w));
  R->code = CLI_EXIT_NUMERIC;
  return -1;
}

static const char *cyc_label(int label) {
  return label ? vf_cycles_sp_name(label - 1) : "-";
}

static int cyc_rows(cyc_run *R, size_t b) {
  const vf_cycles_branch *br = vf_cycles_get_branch(R->w, b);
  for (size_t i = 0; i < br->nrows; i++) {
    const vf_cycles_row *r = vf_cycles_get_row(R->w, br->first_row + i);
    cli_tsv_cell v[CYC_BR_NCOL] = {
        cli_tsv_num((double)b), cli_tsv_num((double)i), cli_tsv_num(r->param),
        cli_tsv_num(r->period), cli_tsv_num(r->mu), cli_tsv_num(r->alpha_min),
        cli_tsv_num(r->alpha_max), cli_tsv_num(r->theta_min), cli_tsv_num(r->theta_max),
        cli_tsv_num(r->amplitude), cli_tsv_num(r->winding), cli_tsv_num(r->stable),
        cli_tsv_word(cyc_label(r->label))};
    if (cyc_emit(R, R->br, v) != 0) return -1;
  }
  return 0;
}

static int cyc_specials(cyc_run *R) {
  for (size_t k = 0; R->sp && k < vf_cycles_nspecial(R->w); k++) {
    const vf_cycles_special *s = vf_cycles_get_special(R->w, k);
    int hb = s->type == VF_CYC_SP_HOPF, ts = s->type == VF_CYC_SP_CONNECTION;
    size_t row = s->row - vf_cycles_get_branch(R->w, s->branch)->first_row;
    cli_tsv_cell v[CYC_SP_NCOL] = {
        cli_tsv_num((double)s->branch), cli_tsv_num((double)row),
        cli_tsv_word(vf_cycles_sp_name(s->type)), cli_tsv_num(s->param),
        cli_tsv_num(s->period), cli_tsv_num(s->mu), cli_tsv_num(s->alpha_min),
        cli_tsv_opt(s->l1, hb), cli_tsv_opt(s->omega, hb),
        cli_tsv_opt(s->p_star, ts && isfinite(s->p_star)),
        cli_tsv_opt(s->shear_conn, ts && isfinite(s->shear_conn))};
    if (cyc_emit(R, R->sp, v) != 0) return -1;
  }
  return 0;
}

/* How branch b ended; a failure names its last good point. */
static void cyc_report(cyc_run *R, size_t b) {
  const vf_cycles_branch *br = vf_cycles_get_branch(R->w, b);
  const char *pname = cyc_param_column[R->o->vary];
  cli_tsv_comment(R->br, "branch %zu (%s): %zu points (engine: %ld points, %ld special), "
                  "ended: %s", b, vf_cycles_kind_name(br->kind), br->nrows,
                  br->engine_points, br->engine_specials, vf_cycles_stop_name(br->stop));
  if (br->stop != VF_CYC_STOP_FAILED) return;
  char last[160] = "no point";
  if (br->nrows > 0) {
    const vf_cycles_row *r = vf_cycles_get_row(R->w, br->first_row + br->nrows - 1);
    snprintf(last, sizeof last, "%s = %.10g, period = %.10g, alpha_min = %.6g", pname,
             r->param, r->period, r->alpha_min);
  }
  cli_error(R->cmd, "branch %zu stopped: %s after %zu points; last good point %s", b,
            br->message, br->nrows, last);
  cli_tsv_comment(R->br, "error: branch %zu stopped: %s; last good point %s", b, br->message,
                  last);
  R->code = CLI_EXIT_NUMERIC;
}

static int cyc_compute(cyc_run *R) {
  int st = vf_cycles_set(R->w);
  if (st != VF_SUCCESS) {
    cli_error(R->cmd, "%s", vf_cycles_message(R->w));
    cli_tsv_comment(R->br, "error: %s", vf_cycles_message(R->w));
    return -1;
  }
  while (st == VF_SUCCESS && vf_cycles_test(R->w) == VF_CONTINUE)
    st = vf_cycles_iterate(R->w);
  int bad = 0;
  for (size_t b = 0; b < vf_cycles_nbranches(R->w) && !bad; b++) {
    cyc_report(R, b);
    bad = cyc_rows(R, b);
  }
  if (!bad) bad = cyc_specials(R);
  if (st != VF_SUCCESS) {
    cli_error(R->cmd, "cycles: %s", vf_strerror(st));
    return -1;
  }
  return bad;
}

static int cyc_open(cyc_run *R) {
  char err[512];
  R->br = cli_tsv_open(R->o->output, err, sizeof err);
  if (!R->br) {
    cli_error(R->cmd, "-o: %s", err);
    return -1;
  }
  if (R->o->special && !(R->sp = cli_tsv_open(R->o->special, err, sizeof err))) {
    cli_error(R->cmd, "--special: %s", err);
    cli_tsv_discard(R->br);
    R->br = NULL;
    return -1;
  }
  int bad = cyc_header(R->br, R->o, 0);
  if (R->sp) bad |= cyc_header(R->sp, R->o, 1);
  if (bad) {
    cli_error(R->cmd, "header: %s", cli_tsv_message(R->br));
    R->code = CLI_EXIT_NUMERIC;
  }
  return 0;
}

static void cyc_commit(cyc_run *R) {
  char err[512];
  cli_tsv *t[2] = {R->br, R->sp};
  for (int i = 0; i < 2; i++)
    if (t[i] && cli_tsv_commit(t[i], err, sizeof err) != 0) {
      cli_error(R->cmd, "%s", err);
      R->code = CLI_EXIT_NUMERIC;
    }
}

static void cyc_set_varied(vf_params *p, int which, double value) {
  if (which == VF_PAR_SHEAR) p->shear = value;
  else if (which == VF_PAR_ETA_IN) p->eta_in = value;
  else p->eta_mb = value;
}

int cli_cmd_cycles(const cli_command *self, int argc, char **argv) {
  cyc_options o;
  memset(&o, 0, sizeof o);
  vf_params_default(&o.params);
  o.params.eta_in = 1.0, o.params.eta_mb = 0.0, o.params.shear = 1.0;
  vf_cycles_params par;
  vf_cycles_params_default(&par);
  o.alpha_end = par.alpha_end;
  o.max_points = par.branch.curve.max_points;
  int r = cyc_parse(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  cyc_set_varied(&o.params, o.vary, o.from);
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  vf_params pend = o.params;
  cyc_set_varied(&pend, o.vary, o.to);
  char msg[256] = "";
  if (vf_params_check(&pend, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(self, "--to %g rejected by the model: %s", o.to, msg);
    cli_model_release(table, model);
    return CLI_EXIT_USAGE;
  }
  par.alpha_end = o.alpha_end;
  par.branch.curve.max_points = (int)o.max_points;
  int st;
  cyc_run R = {self, &o, NULL, NULL, NULL, CLI_EXIT_OK};
  R.w = vf_cycles_alloc(table, &o.params, (vf_param_id)o.vary, o.from, o.to, o.kind, &par,
                        &st, msg, sizeof msg);
  if (!R.w) {
    cli_error(self, "cycles: %s (%s)", vf_strerror(st), msg);
    cli_model_release(table, model);
    return CLI_EXIT_NUMERIC;
  }
  if (cyc_open(&R) != 0) {
    vf_cycles_free(R.w);
    cli_model_release(table, model);
    return CLI_EXIT_USAGE;
  }
  if (cyc_compute(&R) != 0) R.code = CLI_EXIT_NUMERIC;
  cyc_commit(&R);
  vf_cycles_free(R.w);
  cli_model_release(table, model);
  return R.code;
}
