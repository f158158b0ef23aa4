/* src/cli/cmd_boundary.c -- `vesflow boundary`: the fold and Hopf curves
 * that bound the tank-treading region in the (eta_in*, shear) or
 * (eta_mb*, shear) plane, with their codim-2 points (vesflow/boundary.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_progress.h"
#include "cli_output.h"
#include "cli_tsv.h"
#include "cli_vary.h"
#include "vesflow/boundary.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

static const char *const plane_names[] = {"eta-in:shear", "eta-mb:shear", NULL};

static const char *const curve_columns[] = {
    "curve",   "kind", "label",  "boundary", "bistable_edge", "n_other_stable",
    "special", "visc", "shear",  "alpha_D",  "theta",         "s",
    "trace",   "det",  "ev1_re", "ev1_im",   "ev2_re",        "ev2_im",
    "l1",      "a",    "outside"};
#define CURVE_NCOL (sizeof curve_columns / sizeof curve_columns[0])

static const char *const special_columns[] = {
    "index",           "type", "curve", "curve2",  "point", "status",
    "boundary_switch", "visc", "shear", "alpha_D", "theta", "alpha_D2",
    "theta2"};
#define SPECIAL_NCOL (sizeof special_columns / sizeof special_columns[0])

typedef struct {
  vf_params params;
  int plane;
  double shear_range[2], visc_range[2]; /* as given (cli_parse) */
  const char *prefix;
  vf_bd_params bd;
} bd_options;

static int parse_boundary(const cli_command *cmd, int argc, char **argv,
                          cli_option **eta_in_opt, cli_option **eta_mb_opt,
                          cli_option *opts, size_t nopts) {
  int r = cli_parse(cmd, opts, nopts, argc, argv);
  *eta_in_opt = cli_find_option(opts, nopts, "eta-in");
  *eta_mb_opt = cli_find_option(opts, nopts, "eta-mb");
  return r;
}

static int validate(const cli_command *cmd, bd_options *o, int eta_in_given,
                    int eta_mb_given) {
  if (o->plane == VF_BD_PLANE_ETA_IN && eta_in_given) {
    cli_error(cmd, "--eta-in is the varied parameter of the plane "
                   "eta-in:shear; fix --eta-mb instead");
    return -1;
  }
  if (o->plane == VF_BD_PLANE_ETA_MB && eta_mb_given) {
    cli_error(cmd, "--eta-mb is the varied parameter of the plane "
                   "eta-mb:shear; fix --eta-in instead");
    return -1;
  }
  char msg[256];
  if (vf_bd_params_check(&o->bd, msg, sizeof msg)) {
    cli_error(cmd, "%s", msg);
    return -1;
  }
  return 0;
}

static const char *stop_name(int stop) { return vf_bd_curve_stop_name(stop); }

static int write_common_header(cli_tsv *w, const bd_options *o,
                               const char *what) {
  int bad = cli_tsv_header(w, "boundary");
  bad |= cli_tsv_param_text(w, "table", what);
  bad |= cli_tsv_param(w, "vstar", o->params.vstar);
  bad |= cli_tsv_param_text(w, "plane", plane_names[o->plane]);
  if (o->plane == VF_BD_PLANE_ETA_IN)
    bad |= cli_tsv_param(w, "eta_mb", o->params.eta_mb);
  else
    bad |= cli_tsv_param(w, "eta_in", o->params.eta_in);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[o->params.f3]);
  bad |= cli_tsv_model_level(w, &o->params);
  bad |= cli_tsv_param(w, "shear_lo", o->bd.shear_lo);
  bad |= cli_tsv_param(w, "shear_hi", o->bd.shear_hi);
  bad |= cli_tsv_param(w, "visc_lo", o->bd.visc_lo);
  bad |= cli_tsv_param(w, "visc_hi", o->bd.visc_hi);
  bad |= cli_tsv_param_text(w, "visc",
                            o->plane == VF_BD_PLANE_ETA_IN ? "eta_in*" : "eta_mb*");
  return bad;
}

/* The row of point i of curve c. */
static void curve_row(const vf_bd_workspace *bw, size_t c, size_t i,
                      cli_tsv_cell row[CURVE_NCOL]) {
  const vf_bd_point *p = vf_bd_get_point(bw, c, i);
  /* l1, a: NAN where not defined at the point (boundary.h): "-" */
  cli_tsv_cell cells[CURVE_NCOL] = {
      cli_tsv_num((double)c), cli_tsv_num((double)p->kind),
      cli_tsv_num((double)p->label), cli_tsv_num((double)p->boundary),
      cli_tsv_num((double)p->bistable_edge), cli_tsv_num((double)p->n_other_stable),
      cli_tsv_num((double)p->special), cli_tsv_num(p->visc), cli_tsv_num(p->shear),
      cli_tsv_num(p->alpha), cli_tsv_num(p->theta), cli_tsv_num(p->s),
      cli_tsv_num(p->trace), cli_tsv_num(p->det), cli_tsv_num(p->eig_re[0]),
      cli_tsv_num(p->eig_im[0]), cli_tsv_num(p->eig_re[1]), cli_tsv_num(p->eig_im[1]),
      cli_tsv_opt(p->l1, !isnan(p->l1)), cli_tsv_opt(p->a, !isnan(p->a)),
      cli_tsv_num((double)p->outside)};
  memcpy(row, cells, sizeof cells);
}

static int write_curves(cli_tsv *w, const bd_options *o,
                        const vf_bd_workspace *bw) {
  int bad = write_common_header(w, o, "curves");
  for (size_t c = 0; c < vf_bd_ncurves(bw); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bw, c);
    bad |= cli_tsv_comment(
        w, "curve %zu: %s, %zu points, first end: %s%s%s, last end: %s%s%s", c,
        cv->kind == VF_BD_FOLD   ? "fold"
        : cv->kind == VF_BD_HOPF ? "Hopf"
                                 : "TS line",
        cv->npoints,
        stop_name(cv->stop[0]), cv->message[0][0] ? ": " : "", cv->message[0],
        stop_name(cv->stop[1]), cv->message[1][0] ? ": " : "", cv->message[1]);
  }
  if (vf_bd_nseed_failures(bw) > 0)
    bad |= cli_tsv_comment(w,
                           "error: %zu of %zu seeds could not be "
                           "corrected onto their curve (not traced)",
                           vf_bd_nseed_failures(bw), vf_bd_nseeds(bw));
  bad |= cli_tsv_comment(w, o->bd.ts_curve
                                ? "kind: 1 fold (det J = 0), 2 Hopf (tr J = 0), "
                                  "3 TS line (--ts-curve: the exact "
                                  "tumbling-to-swinging line; alpha_D = 0, "
                                  "s = s_max, fixed-point columns 0, l1 and a not defined)"
                                : "kind: 1 fold (det J = 0), 2 Hopf (tr J = 0)");
  bad |= cli_tsv_comment(
      w,
      "label: 1 sn-theta0 (fold on the TT boundary, theta >= -%g: towards "
      "tumbling), 2 sn-theta-neg (towards swinging), 3 sn-inner, "
      "4 hopf-super (l1 < 0), 5 hopf-sub (l1 > 0), 6 hopf-inner, "
      "7 neutral-saddle (tr J = 0, det J < 0)%s",
      o->bd.theta0_tol, o->bd.ts_curve ? ", 8 ts-line" : "");
  bad |= cli_tsv_comment(
      w, "boundary: 1 if the segment bounds the tank-treading region; "
         "bistable_edge: 1 if it bounds the region of two stable fixed points");
  bad |= cli_tsv_comment(
      w, "special: row of the special-points table, -1 regular; trace, det, "
         "ev* of J in reduced time; l1 first Lyapunov coefficient (Hopf "
         "points with det J > 0; 0 is a value: GH); a fold coefficient "
         "(normalised, fold points); " CLI_TSV_NA " = not defined at the point "
         "(l1 on folds, at BT and neutral saddles; a on Hopf points and at BT)");
  bad |= cli_tsv_comment(
      w, "outside (--outside): attractor just outside a saddle-node boundary "
         "point, by direct integration: 2 tumbling, 3 swinging with resets, "
         "4 smooth swinging, 0 undecided, -1 not computed");
  bad |= cli_tsv_columns(w, curve_columns, CURVE_NCOL);
  if (bad) return -1;
  for (size_t c = 0; c < vf_bd_ncurves(bw); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bw, c);
    for (size_t i = 0; i < cv->npoints; i++) {
      cli_tsv_cell row[CURVE_NCOL];
      curve_row(bw, c, i, row);
      if (cli_tsv_row_cells(w, row)) return -1;
    }
  }
  return 0;
}

static int write_specials(cli_tsv *w, const bd_options *o,
                          const vf_bd_workspace *bw) {
  int bad = write_common_header(w, o, "special points");
  bad |= cli_tsv_comment(
      w, "type: 1 BT (Bogdanov-Takens), 2 CP (cusp), 3 GH (generalised "
         "Hopf), 4 X (two curves cross at different fixed points), 5 END "
         "(curve end: box edge or failure, see status), 6 TS (--outside: "
         "the attractor just outside a saddle-node boundary changes between "
         "tumbling and swinging)");
  bad |= cli_tsv_comment(
      w, "curve2: the other curve (BT: the Hopf curve, X: the crossing "
         "curve; -1 none); point: index on `curve` (X: the point before)");
  bad |= cli_tsv_comment(
      w, "boundary_switch: 1 if the tank-treading boundary passes from one "
         "curve or segment to another here; status: 0 ok, else vf_strerror "
         "code");
  bad |= cli_tsv_columns(w, special_columns, SPECIAL_NCOL);
  if (bad) return -1;
  for (size_t k = 0; k < vf_bd_nspecial(bw); k++) {
    const vf_bd_special *s = vf_bd_get_special(bw, k);
    double row[SPECIAL_NCOL] = {(double)k,
                                (double)s->type,
                                (double)s->curve,
                                (double)s->curve2,
                                (double)s->point,
                                (double)s->status,
                                (double)s->boundary_switch,
                                s->visc,
                                s->shear,
                                s->alpha,
                                s->theta,
                                s->alpha2,
                                s->theta2};
    if (cli_tsv_row(w, row)) return -1;
  }
  return 0;
}

/* Open both outputs before computing (an unwritable prefix is bad input). */
static int open_outputs(const cli_command *cmd, const char *prefix,
                        cli_tsv **wc, cli_tsv **ws) {
  char err[512] = "";
  char *curves = NULL, *special = NULL;
  *wc = *ws = NULL;
  if (prefix && strcmp(prefix, "-") != 0) {
    curves = cli_output_derived(prefix, "_curves.tsv", err, sizeof err);
    special = curves ? cli_output_derived(prefix, "_special.tsv", err, sizeof err) : NULL;
    if (special && cli_output_same_file(curves, special))
      snprintf(err, sizeof err, "'%s' and '%s' name the same file", curves, special);
    else if (special && (*wc = cli_tsv_open(curves, err, sizeof err)))
      *ws = cli_tsv_open(special, err, sizeof err);
  } else {
    *wc = cli_tsv_open(NULL, err, sizeof err);
    *ws = *wc ? cli_tsv_open(NULL, err, sizeof err) : NULL;
  }
  free(curves);
  free(special);
  if (!*wc || !*ws) {
    cli_error(cmd, "-o: %s", err);
    cli_tsv_discard(*wc);
    *wc = NULL;
    return -1;
  }
  return 0;
}

static int report_failures(const cli_command *cmd, const vf_bd_workspace *bw) {
  int failed = 0;
  for (size_t c = 0; c < vf_bd_ncurves(bw); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bw, c);
    for (int e = 0; e < 2; e++) {
      if (cv->stop[e] != VF_BD_STOP_FAILED && cv->status[e] == VF_SUCCESS)
        continue;
      const vf_failure *f = vf_bd_curve_failure(bw, c, e);
      cli_error(cmd,
                "curve %zu: continuation stopped: %s (%s); last good point "
                "visc = %.10g, shear = %.10g, alpha_D = %.10g, "
                "theta = %.10g",
                c, cv->message[e][0] ? cv->message[e] : "unknown reason",
                vf_strerror(f->status), f->param[0], f->param[1], f->alpha,
                f->theta);
      failed = 1;
    }
  }
  return failed;
}

/* Options into *o (the plane's defaults of vf_bd_params_plane_default,
 * then the ranges given); CLI_PARSE_OK, _HELP or _ERROR (message printed). */
static int parse_all(const cli_command *self, int argc, char **argv,
                     bd_options *o) {
  memset(o, 0, sizeof *o);
  vf_params_default(&o->params);
  o->params.eta_in = 1.0;
  o->params.eta_mb = 0.0;
  o->plane = VF_BD_PLANE_ETA_IN;
  vf_bd_params_plane_default(&o->bd, VF_BD_PLANE_ETA_IN);
  o->shear_range[0] = o->bd.shear_lo; /* the defaults --help prints */
  o->shear_range[1] = o->bd.shear_hi;
  int f3 = VF_F3_DEVIATORIC, outside = 0, ts_curve = 0;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      {"plane", 0, CLI_OPT_CHOICE, "P",
       "parameter plane: eta-in:shear (at fixed --eta-mb) or eta-mb:shear "
       "(at fixed --eta-in)",
       0, 0, 0, plane_names, &o->plane, 0, 0, "eta-in:shear", 0, NULL},
      {"shear-range", 0, CLI_OPT_SPAN, "A:B",
       "shear range of the box (log axis)", 0, VF_SHEAR_MAX,
       CLI_LO_OPEN | CLI_HI_CLOSED, NULL, o->shear_range, 0, 0, NULL, 0,
       CLI_WHY_MODEL},
      {"visc-range", 0, CLI_OPT_SPAN, "A:B",
       "viscosity range of the box (eta_in* or eta_mb*)", 0, VF_ETA_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, o->visc_range, 0, 0,
       "1:10 (eta-in), 0:10 (eta-mb)", 0, CLI_WHY_MODEL},
      CLI_OPTION_ETA_IN(&o->params.eta_in,
                        "fixed eta_in* of the plane eta-mb:shear"),
      CLI_OPTION_ETA_MB(&o->params.eta_mb,
                        "fixed eta_mb* of the plane eta-in:shear"),
      {"f3", 0, CLI_OPT_CHOICE, "R",
       "membrane-dissipation reading of f3: deviatoric or full", 0, 0, 0,
       cli_f3_names, &f3, 0, 0, "deviatoric", 0, NULL},
      CLI_OPTIONS_MODEL(&o->params),
      {"outside", 0, CLI_OPT_FLAG, NULL,
       "integrate just outside the saddle-node boundary: attractor column "
       "and TS points (slow, seconds)",
       0, 0, 0, NULL, &outside, 0, 0, "", 0, NULL},
      {"ts-curve", 0, CLI_OPT_FLAG, NULL,
       "also continue the exact tumbling-to-swinging line (as vesflow "
       "tsline) and write it as a curve of kind 3 with its end points",
       0, 0, 0, NULL, &ts_curve, 0, 0, "", 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "PREFIX",
       "write PREFIX_curves.tsv and PREFIX_special.tsv (atomically)", 0, 0, 0,
       NULL, &o->prefix, 0, 0, "both tables to stdout", 0, NULL},
  };
  size_t nopts = sizeof opts / sizeof opts[0];
  cli_option *ein, *emb;
  int r = parse_boundary(self, argc, argv, &ein, &emb, opts, nopts);
  if (r != CLI_PARSE_OK) return r;
  o->params.f3 = (vf_f3_reading)f3;
  vf_bd_params_plane_default(&o->bd, (vf_bd_plane)o->plane);
  o->bd.classify_outside = outside;
  o->bd.ts_curve = ts_curve;
  cli_vary_box_ranges(&o->bd, opts, nopts, o->shear_range, o->visc_range);
  if (validate(self, o, ein->given, emb->given)) return CLI_PARSE_ERROR;
  return CLI_PARSE_OK;
}

/* Run, and report a failure of the run, of curves, of seeds (exit 1). */
static int run_and_report(const cli_command *self, const bd_options *o,
                          vf_bd_workspace *bw) {
  int code = CLI_EXIT_OK, st;
  cli_progress pg; /* --outside takes seconds: a line on a terminal only */
  cli_progress_begin(&pg, self->name);
  if (o->bd.classify_outside) cli_progress_text(&pg, "tracing the curves, classifying outside them");
  st = vf_bd_run(bw);
  cli_progress_clear(&pg);
  if (st) {
    cli_error(self, "%s (%s); the curves traced so far are written",
              vf_strerror(st), vf_bd_message(bw));
    code = CLI_EXIT_NUMERIC;
  }
  if (report_failures(self, bw)) code = CLI_EXIT_NUMERIC;
  if (vf_bd_nseed_failures(bw) > 0) {
    /* a curve met only by these seeds would be missing from the tables */
    cli_error(self,
              "%zu of %zu seeds could not be corrected onto their "
              "curve and were not traced",
              vf_bd_nseed_failures(bw), vf_bd_nseeds(bw));
    code = CLI_EXIT_NUMERIC;
  }
  return code;
}

/* Commit both tables; a failure is exit 1 unless an earlier one was. */
static int commit_both(const cli_command *self, cli_tsv *wc, cli_tsv *ws,
                       int code) {
  char err[512];
  if (cli_tsv_commit(wc, err, sizeof err) && code == CLI_EXIT_OK) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  if (cli_tsv_commit(ws, err, sizeof err) && code == CLI_EXIT_OK) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  return code;
}

int cli_cmd_boundary(const cli_command *self, int argc, char **argv) {
  bd_options o;
  int r = parse_all(self, argc, argv, &o);
  if (r != CLI_PARSE_OK)
    return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;

  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  if (code != CLI_EXIT_OK) return code;
  cli_tsv *wc = NULL, *ws = NULL;
  if (open_outputs(self, o.prefix, &wc, &ws)) {
    cli_model_release(table, model);
    return CLI_EXIT_USAGE;
  }
  char msg[256];
  int st;
  vf_bd_workspace *bw = vf_bd_alloc(table, &o.params, (vf_bd_plane)o.plane,
                                    &o.bd, &st, msg, sizeof msg);
  if (!bw) {
    cli_error(self, "%s", msg);
    cli_tsv_discard(wc);
    cli_tsv_discard(ws);
    cli_model_release(table, model);
    return st == VF_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_NUMERIC;
  }
  code = run_and_report(self, &o, bw);
  if (write_curves(wc, &o, bw) || write_specials(ws, &o, bw)) {
    cli_error(self, "writing: %s%s", cli_tsv_message(wc), cli_tsv_message(ws));
    code = CLI_EXIT_NUMERIC;
  }
  code = commit_both(self, wc, ws, code);
  vf_bd_free(bw);
  cli_model_release(table, model);
  return code;
}
