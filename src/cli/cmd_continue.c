/* src/cli/cmd_continue.c -- `vesflow continue`: equilibrium branches of the
 * model in one parameter, through every fixed point at either end, with
 * folds (LP) and Hopf points (HB, with omega and the first Lyapunov
 * coefficient l1) labelled.  Numerics: vf_continue (vesflow/continue.h);
 * this file only parses, calls and writes. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_tsv.h"
#include "cli_vary.h"
#include "cont/cont_status.h"
#include "vesflow/continue.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"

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
  double step_min;    /* the tracer's hmin: the floor of --step-max */
  const char *output;
  const char *special;
} cont_options;

typedef struct {
  const cli_command *cmd;
  const cont_options *o;
  vf_continue *w;
  cli_tsv *br, *sp; /* sp may be NULL (no --special) */
  int code;
} cont_run;

static int parse_cont(const cli_command *cmd, int argc, char **argv, cont_options *o) {
  int f3 = VF_F3_DEVIATORIC;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      CLI_OPTIONS_VARY(&o->vary, &o->from, &o->to),
      CLI_OPTIONS_VARY_FIXED(&o->params, &f3),
      CLI_OPTIONS_MODEL(&o->params),
      {"log", 0, CLI_OPT_FLAG, NULL,
       "continue in ln(parameter): steps uniform in decades (needs --from, --to > 0)", 0, 0, 0,
       NULL, &o->log_scale, 0, 0, "", 0, NULL},
      {"max-points", 0, CLI_OPT_LONG, "N", "accepted points per branch at most", 10, 1000000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->max_points, 0, 0, NULL, 0, NULL},
      {"step-max", 0, CLI_OPT_DOUBLE, "H",
       "largest arclength step in (s, theta, parameter), times max(1, |parameter|); "
       "with --log in (s, theta, ln parameter)", o->step_min, 10,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o->step_max, 0, 0, NULL, 0,
       "the tracer's smallest step hmin, cont_curve.h"},
      CLI_OPTIONS_VARY_TABLES(&o->output, &o->special),
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(cmd, opts, nopt, argc, argv);
  o->params.f3 = (vf_f3_reading)f3;
  if (r != CLI_PARSE_OK) return r;
  return cli_vary_check(cmd, opts, nopt, o->vary, o->from, o->to, o->log_scale, o->output,
                        o->special);
}

static int write_header(cli_tsv *w, const cont_options *o, const char *const *cols, size_t ncol,
                        int special) {
  const char *names[SP_NCOL > BR_NCOL ? SP_NCOL : BR_NCOL];
  cli_vary_column_names(cols, ncol, o->vary, names);
  int bad = cli_vary_header(w, "continue", &o->params, o->vary, o->from, o->to);
  bad |= cli_tsv_param_text(w, "log", o->log_scale ? "yes" : "no");
  bad |= cli_tsv_param(w, "max_points", (double)o->max_points);
  bad |= cli_tsv_param(w, "step_max", o->step_max);
  bad |= cli_tsv_comment(w, "(the %s value above is the start; it is the varied parameter)",
                         cli_vary_column[o->vary]);
  bad |= cli_tsv_comment(w, "branches start at every fixed point at %s = from and at %s = to "
                            "(first those at from); a branch through fixed points at both ends "
                            "is traced once; s >= 0 (alpha_D <= alpha_max) on every branch",
                         cli_vary_column[o->vary], cli_vary_column[o->vary]);
  bad |= cli_tsv_comment(w, "label (a word): - regular point, LP fold, BP branch point, "
                            "HB Hopf, EP start or end of a branch");
  if (special)
    bad |= cli_tsv_comment(w, "omega: HB imaginary part of the critical pair; "
                              "coef: LP fold coefficient a = <p,B(q,q)>/2, HB first Lyapunov "
                              "coefficient l1 (< 0 supercritical, 0 a value: GH); "
                              CLI_TSV_NA " = not defined at the point (omega at LP and BP, "
                              "coef at BP); status 0 = located and polished, else the cont_ "
                              "status code of the failed stage");
  else
    bad |= cli_tsv_comment(w, "theta in radians, continuous along a branch (mod pi); "
                              "s = sqrt(alpha_max - alpha_D); type (a word): stable_node, "
                              "unstable_node, stable_focus, unstable_focus, saddle, nonhyperbolic");
  bad |= cli_tsv_columns(w, names, ncol);
  return bad ? -1 : 0;
}

static int write_rows(cont_run *R, size_t branch) {
  const vf_continue_branch *b = vf_continue_get_branch(R->w, branch);
  for (size_t i = 0; i < b->nrows; i++) {
    const vf_continue_row *r = vf_continue_get_row(R->w, branch, i);
    cli_tsv_cell v[BR_NCOL] = {
        cli_tsv_num((double)branch), cli_tsv_num((double)i), cli_tsv_num(r->param),
        cli_tsv_num(r->fp.alpha), cli_tsv_num(r->fp.theta), cli_tsv_num(r->fp.s),
        cli_tsv_num(r->n_unstable), cli_tsv_num(r->fp.trace), cli_tsv_num(r->fp.det),
        cli_tsv_word(vf_fp_type_name(r->fp.type)), cli_tsv_word(vf_continue_label_name(r->label))};
    if (cli_vary_emit(R->cmd, R->br, v, &R->code) != 0) return -1;
  }
  return 0;
}

/* The special-point row; returns 0 if every number that applies is
 * finite.  omega applies at HB, coef at HB (l1) and LP (a): elsewhere the
 * marker CLI_TSV_NA (continue.h: NAN there). */
static int special_row(size_t branch, const vf_continue_special *sp, cli_tsv_cell v[SP_NCOL]) {
  int hb = sp->type == VF_CONT_HB, lp = sp->type == VF_CONT_LP;
  double num[SP_NCOL] = {(double)branch, (double)sp->row, 0.0, sp->status, sp->param,
                         sp->alpha, sp->theta, sp->s, sp->omega, sp->coef,
                         sp->ev_re[0], sp->ev_im[0], sp->ev_re[1], sp->ev_im[1]};
  int applies[SP_NCOL] = {1, 1, 1, 1, 1, 1, 1, 1, hb, hb || lp, 1, 1, 1, 1};
  int finite = 1;
  for (size_t j = 0; j < SP_NCOL; j++) {
    v[j] = cli_tsv_opt(num[j], applies[j]);
    finite &= !applies[j] || isfinite(num[j]) != 0;
  }
  v[2] = cli_tsv_word(vf_continue_label_name(sp->type)); /* the "label" column */
  return finite ? 0 : -1;
}

static int write_specials(cont_run *R, size_t branch) {
  const vf_continue_branch *b = vf_continue_get_branch(R->w, branch);
  const char *pname = cli_vary_column[R->o->vary];
  for (size_t k = 0; k < b->nspecial; k++) {
    const vf_continue_special *sp = vf_continue_get_special(R->w, branch, k);
    cli_tsv_cell v[SP_NCOL];
    if (special_row(branch, sp, v) != 0) {
      /* e.g. l1 could not be computed: say so instead of printing a NaN */
      const char *label = vf_continue_label_name(sp->type);
      cli_error(R->cmd, "branch %zu: %s at %s = %.10g, alpha_D = %.10g: normal form or "
                "eigenvalues not available (%s)", branch, label, pname, sp->param, sp->alpha,
                cont_strerror(sp->status));
      if (R->sp)
        cli_tsv_comment(R->sp, "branch %zu: %s at %s = %.17g, alpha_D = %.17g, theta = %.17g: "
                        "not tabulated, normal form or eigenvalues not available",
                        branch, label, pname, sp->param, sp->alpha, sp->theta);
      R->code = CLI_EXIT_NUMERIC;
      continue;
    }
    if (R->sp && cli_vary_emit(R->cmd, R->sp, v, &R->code) != 0) return -1;
  }
  return 0;
}

/* Report why a branch stopped early, with its last good point (the
 * library's failure record). */
static void report_failure(cont_run *R, size_t branch) {
  const vf_continue_branch *b = vf_continue_get_branch(R->w, branch);
  const vf_failure *f = vf_continue_branch_failure(R->w, branch);
  char last[256] = "no point";
  if (f->has_point)
    snprintf(last, sizeof last, "%s = %.10g, alpha_D = %.10g, theta = %.10g",
             cli_vary_column[R->o->vary], f->param[0], f->alpha, f->theta);
  cli_error(R->cmd, "branch %zu stopped: %s after %zu points; last good point %s", branch,
            b->message, b->nrows, last);
  cli_tsv_comment(R->br, "error: branch %zu stopped: %s; last good point %s", branch,
                  b->message, last);
  R->code = CLI_EXIT_NUMERIC;
}

/* The comment that says how branch k ended. */
static void report_stop(cont_run *R, size_t branch) {
  const vf_continue_branch *b = vf_continue_get_branch(R->w, branch);
  if (b->stop == VF_CONT_STOP_FAILED) {
    report_failure(R, branch);
  } else if (b->stop == VF_CONT_STOP_JOINED) {
    const vf_fixed_point *fp = vf_continue_get_start(R->w, (size_t)b->joined);
    cli_tsv_comment(R->br, "branch %zu ended at %s = %s on the fixed point alpha_D = %.17g: "
                    "it is not continued again", branch, cli_vary_column[R->o->vary],
                    (size_t)b->joined < vf_continue_nstart_from(R->w) ? "from" : "to",
                    fp->alpha);
  } else if (b->stop == VF_CONT_STOP_MAXPOINTS) {
    cli_tsv_comment(R->br, "branch %zu stopped at --max-points %ld before leaving [from, to]",
                    branch, R->o->max_points);
  } else {
    cli_tsv_comment(R->br, "branch %zu ended: %s", branch, vf_continue_stop_name(b->stop));
  }
}

static int write_results(cont_run *R) {
  const cont_options *o = R->o;
  size_t n = vf_continue_nstart(R->w), nfrom = vf_continue_nstart_from(R->w);
  const char *pname = cli_vary_column[o->vary];
  cli_tsv_comment(R->br, "%zu fixed point(s) at %s = %.17g (from), %zu at %s = %.17g (to)",
                  nfrom, pname, o->from, n - nfrom, pname, o->to);
  for (size_t b = 0; b < vf_continue_nbranches(R->w); b++) {
    size_t k = vf_continue_get_branch(R->w, b)->start;
    const vf_fixed_point *fp = vf_continue_get_start(R->w, k);
    cli_tsv_comment(R->br, "branch %zu starts at %s = %s, alpha_D = %.17g, theta = %.17g", b,
                    pname, k < nfrom ? "from" : "to", fp->alpha, fp->theta);
    report_stop(R, b);
    if (write_rows(R, b) != 0 || write_specials(R, b) != 0) return -1;
  }
  return 0;
}

static int continue_all(cont_run *R) {
  int st = vf_continue_set(R->w);
  if (st != VF_SUCCESS) {
    cli_error(R->cmd, "fixed points at %s = %g (--from): %s", cli_vary_column[R->o->vary],
              R->o->from, vf_strerror(st));
    return -1;
  }
  int st_to = vf_continue_end_status(R->w, 1);
  if (st_to != VF_SUCCESS) {
    cli_error(R->cmd, "fixed points at %s = %g (--to): %s; branches are traced from --from only",
              cli_vary_column[R->o->vary], R->o->to, vf_strerror(st_to));
    cli_tsv_comment(R->br, "error: fixed points at %s = %.17g (to): %s; branches traced from "
                    "from only", cli_vary_column[R->o->vary], R->o->to, vf_strerror(st_to));
    R->code = CLI_EXIT_NUMERIC;
  }
  while (st == VF_SUCCESS && vf_continue_test(R->w) == VF_CONTINUE)
    st = vf_continue_iterate(R->w);
  int bad = write_results(R);
  if (st != VF_SUCCESS) {
    cli_error(R->cmd, "branch %zu: %s", vf_continue_nbranches(R->w) - 1, vf_strerror(st));
    return -1;
  }
  return bad;
}

static int write_headers(void *run) {
  const cont_run *R = run;
  int bad = write_header(R->br, R->o, branch_columns, BR_NCOL, 0);
  if (R->sp) bad |= write_header(R->sp, R->o, special_columns, SP_NCOL, 1);
  return bad;
}

static int compute(void *run) { return continue_all(run); }

int cli_cmd_continue(const cli_command *self, int argc, char **argv) {
  cont_options o;
  memset(&o, 0, sizeof o);
  vf_params_default(&o.params);
  o.params.eta_in = 1.0;
  o.params.eta_mb = 0.0;
  o.params.shear = 1.0;
  vf_continue_params defaults;
  vf_continue_params_default(&defaults);
  o.max_points = defaults.eq.curve.max_points;
  o.step_max = defaults.eq.curve.hmax;
  o.step_min = defaults.eq.curve.hmin;
  int r = parse_cont(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_vary_model_setup(self, &o.params, o.vary, o.from, o.to, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  vf_continue_params par;
  vf_continue_params_default(&par);
  par.eq.curve.max_points = (int)o.max_points;
  vf_continue_params_set_step_max(&par, o.step_max);
  int st;
  char msg[256] = "";
  cont_run R = {self, &o, NULL, NULL, NULL, CLI_EXIT_OK};
  R.w = vf_continue_alloc(table, &o.params, (vf_param_id)o.vary, o.from, o.to, o.log_scale, &par,
                          &st, msg, sizeof msg);
  if (!R.w) {
    code = cli_vary_alloc_failed(self, "continuation", st, msg);
  } else {
    code = cli_vary_execute(self, o.output, o.special, &R.br, &R.sp, &R.code, write_headers,
                            compute, &R);
    vf_continue_free(R.w);
  }
  cli_model_release(table, model);
  return code;
}
