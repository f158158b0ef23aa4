/* src/cli/cmd_cycles.c -- `vesflow cycles`: swinging and tumbling cycles of
 * the model continued in one parameter, with their period, multiplier,
 * amplitudes and the end at the tumbling-to-swinging connection.
 * Numerics: vf_cycles (vesflow/cycles.h); this file parses, calls, writes. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "cli_vary.h"
#include "vesflow/cycles.h"
#include "vesflow/status.h"

static const char *const cyc_kind_names[] = {"swinging", "tumbling", NULL};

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

/* The regular chart, and with it alpha_end below VF_CYC_ALPHA_END_MIN_S,
 * exists for the Keller-Skalak ellipsoid only (cycles.h): other levels
 * and frictions are continued in the s chart. */
static int cyc_alpha_end_fits(const cli_command *cmd, const cyc_options *o) {
  int regular = o->params.level == VF_MODEL_ELLIPSOID && o->params.friction == VF_FRICTION_KS;
  if (regular || o->alpha_end >= VF_CYC_ALPHA_END_MIN_S) return 1;
  cli_error(cmd, "--alpha-end: with --model %s --friction %s the range is [%g, 0.1] (the s chart; "
            "below, only the ellipsoid with friction ks)", cli_model_names[o->params.level],
            cli_friction_names[o->params.friction], VF_CYC_ALPHA_END_MIN_S);
  return 0;
}

static int cyc_parse(const cli_command *cmd, int argc, char **argv, cyc_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      CLI_OPTIONS_VARY(&o->vary, &o->from, &o->to),
      {"kind", 0, CLI_OPT_CHOICE, "K",
       "swinging (from the Hopf points in the range) or tumbling (from the orbit at --from)",
       0, 0, 0, cyc_kind_names, &o->kind, 0, 0, "swinging", 0, NULL},
      CLI_OPTIONS_VARY_FIXED(&o->params, &f3),
      CLI_OPTIONS_MODEL(&o->params),
      {"alpha-end", 0, CLI_OPT_DOUBLE, "A",
       "a branch stops where min alpha_D over the cycle falls to A alpha_max (the connection "
       "at alpha_D = 0)", VF_CYC_ALPHA_END_MIN, 0.1, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL,
       &o->alpha_end, 0, 0, NULL, 0,
       "the cycles are continued in the regular chart ln(s_max - s), dtau = dt/alpha_D, "
       "checked down to 1e-100 (VF_CYC_ALPHA_END_MIN, cycles.h)"},
      {"max-points", 0, CLI_OPT_LONG, "N", "accepted points per branch at most", 10, 100000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->max_points, 0, 0, NULL, 0, NULL},
      CLI_OPTIONS_VARY_TABLES(&o->output, &o->special),
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(cmd, opts, nopt, argc, argv);
  o->params.f3 = (vf_f3_reading)f3;
  if (r == CLI_PARSE_OK && !cyc_alpha_end_fits(cmd, o)) return CLI_PARSE_ERROR;
  return r != CLI_PARSE_OK ? r : cli_vary_check(cmd, opts, nopt, o->vary, o->from, o->to, 0,
                                                 o->output, o->special);
}

static int cyc_header(cli_tsv *w, const cyc_options *o, int special) {
  const char *const *cols = special ? cyc_special_columns : cyc_branch_columns;
  size_t ncol = special ? CYC_SP_NCOL : CYC_BR_NCOL;
  const char *names[CYC_BR_NCOL > CYC_SP_NCOL ? CYC_BR_NCOL : CYC_SP_NCOL];
  cli_vary_column_names(cols, ncol, o->vary, names);
  int bad = cli_vary_header(w, "cycles", &o->params, o->vary, o->from, o->to);
  bad |= cli_tsv_param_text(w, "kind", cyc_kind_names[o->kind]);
  bad |= cli_tsv_param(w, "alpha_end", o->alpha_end);
  bad |= cli_tsv_comment(w, "(the %s value above is the start; it is the varied parameter)",
                         cli_vary_column[o->vary]);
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
    if (cli_vary_emit(R->cmd, R->br, v, &R->code) != 0) return -1;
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
    if (cli_vary_emit(R->cmd, R->sp, v, &R->code) != 0) return -1;
  }
  return 0;
}

/* How branch b ended; a failure names its last good point. */
static void cyc_report(cyc_run *R, size_t b) {
  const vf_cycles_branch *br = vf_cycles_get_branch(R->w, b);
  const char *pname = cli_vary_column[R->o->vary];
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

static int cyc_headers(void *run) {
  const cyc_run *R = run;
  int bad = cyc_header(R->br, R->o, 0);
  if (R->sp) bad |= cyc_header(R->sp, R->o, 1);
  return bad;
}

static int cyc_run_all(void *run) { return cyc_compute(run); }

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
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_vary_model_setup(self, &o.params, o.vary, o.from, o.to, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  par.alpha_end = o.alpha_end;
  par.branch.curve.max_points = (int)o.max_points;
  int st;
  char msg[256] = "";
  cyc_run R = {self, &o, NULL, NULL, NULL, CLI_EXIT_OK};
  R.w = vf_cycles_alloc(table, &o.params, (vf_param_id)o.vary, o.from, o.to, o.kind, &par,
                        &st, msg, sizeof msg);
  if (!R.w) {
    code = cli_vary_alloc_failed(self, "cycles", st, msg);
  } else {
    code = cli_vary_execute(self, o.output, o.special, &R.br, &R.sp, &R.code, cyc_headers,
                            cyc_run_all, &R);
    vf_cycles_free(R.w);
  }
  cli_model_release(table, model);
  return code;
}
