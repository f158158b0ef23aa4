/* src/cli/cmd_compare.c -- `vesflow compare`: the tank-treading boundary
 * (fold and Hopf curves, codimension-two points) of every model level
 * (docs/model_levels.md) at one V*, in one table and one plot. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_output.h"
#include "cli_plot.h"
#include "cli_tsv.h"
#include "cli_vary.h"
#include "vesflow/boundary.h"
#include "vesflow/figures.h"
#include "vesflow/model.h"
#include "vesflow/qs_cycles.h"
#include "vesflow/status.h"

#define CMP_NLEVELS 4

static const char *const cmp_planes[] = {"eta-in:shear", "eta-mb:shear", NULL};

static const char *const cmp_columns[] = {"model", "curve", "kind", "boundary", "label",
                                          "visc", "shear", "alpha_D", "theta"};
#define CMP_NCOL (sizeof cmp_columns / sizeof cmp_columns[0])

typedef struct {
  vf_params params;
  int plane;
  double shear_range[2], visc_range[2];
  const char *prefix;
  vf_bd_params bd;
  int ncurves[CMP_NLEVELS]; /* per level, for the plot */
  int ts_rows;              /* rows of qs-cubic's tumbling-to-swinging line */
  int ts_rows_ellipsoid;    /* rows of the ellipsoid's (the connection) */
} cmp_options;

static int parse_compare(const cli_command *self, int argc, char **argv, cmp_options *o) {
  memset(o, 0, sizeof *o);
  vf_params_default(&o->params);
  vf_bd_params_plane_default(&o->bd, VF_BD_PLANE_ETA_IN);
  o->shear_range[0] = o->bd.shear_lo;
  o->shear_range[1] = o->bd.shear_hi;
  int f3 = VF_F3_DEVIATORIC, friction = VF_FRICTION_KS;
  cli_option opts[] = {
      CLI_OPTION_VSTAR(&o->params.vstar),
      {"plane", 0, CLI_OPT_CHOICE, "P", "parameter plane: eta-in:shear (at fixed --eta-mb) "
       "or eta-mb:shear (at fixed --eta-in)", 0, 0, 0, cmp_planes, &o->plane, 0, 0,
       "eta-in:shear", 0, NULL},
      {"shear-range", 0, CLI_OPT_SPAN, "A:B", "shear range of the box (log axis)", 0,
       VF_SHEAR_MAX, CLI_LO_OPEN | CLI_HI_CLOSED, NULL, o->shear_range, 0, 0, NULL, 0,
       CLI_WHY_MODEL},
      {"visc-range", 0, CLI_OPT_SPAN, "A:B", "viscosity range of the box", 0, VF_ETA_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, o->visc_range, 0, 0,
       "1:10 (eta-in), 0:10 (eta-mb)", 0, CLI_WHY_MODEL},
      CLI_OPTION_ETA_IN(&o->params.eta_in, "fixed eta_in* of the plane eta-mb:shear"),
      CLI_OPTION_ETA_MB(&o->params.eta_mb, "fixed eta_mb* of the plane eta-in:shear"),
      CLI_OPTION_F3(&f3),
      {"friction", 0, CLI_OPT_CHOICE, "R", "shape friction of A0, A1 for every level: ks "
       "(32 + 23 eta_in*) or qs-mb (+ 16 eta_mb*)", 0, 0, 0, cli_friction_names, &friction,
       0, 0, "ks", 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "PREFIX", "write PREFIX.tsv and the plot PREFIX.png "
       "(with PREFIX.gp)", 0, 0, 0, NULL, &o->prefix, 0, 0, "the table to stdout, no plot",
       0, NULL},
  };
  size_t n = sizeof opts / sizeof opts[0];
  int r = cli_parse(self, opts, n, argc, argv);
  if (r != CLI_PARSE_OK) return r;
  o->params.f3 = (vf_f3_reading)f3;
  o->params.friction = (vf_friction)friction;
  vf_bd_params_plane_default(&o->bd, (vf_bd_plane)o->plane);
  cli_vary_box_ranges(&o->bd, opts, n, o->shear_range, o->visc_range);
  const char *fixed_other = o->plane == VF_BD_PLANE_ETA_IN ? "eta-in" : "eta-mb";
  if (cli_find_option(opts, n, fixed_other)->given) {
    cli_error(self, "--%s is the varied parameter of the plane %s; fix the other viscosity",
              fixed_other, cmp_planes[o->plane]);
    return CLI_PARSE_ERROR;
  }
  return CLI_PARSE_OK;
}

static int write_header(cli_tsv *w, const cmp_options *o) {
  int bad = cli_tsv_header(w, "compare");
  bad |= cli_tsv_param(w, "vstar", o->params.vstar);
  bad |= cli_tsv_param_text(w, "plane", cmp_planes[o->plane]);
  bad |= cli_tsv_param(w, o->plane == VF_BD_PLANE_ETA_IN ? "eta_mb" : "eta_in",
                       o->plane == VF_BD_PLANE_ETA_IN ? o->params.eta_mb : o->params.eta_in);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[o->params.f3]);
  bad |= cli_tsv_param_text(w, "friction", cli_friction_names[o->params.friction]);
  bad |= cli_tsv_comment(w, "the tank-treading boundaries of the model levels (docs/model_levels.md): "
                            "curve points (kind fold or hopf, label as in boundary) then the special "
                            "points of each level (kind BT, CP, GH, X, END; curve = its curve); "
                            "qs-harmonic: kind limit, its closed-form limit A1 = alpha_max; "
                            "qs-cubic: kind ts, its tumbling-to-swinging line (the cycle through "
                            "alpha_D = 0, label UZ at the located seed), plane eta-in:shear only; "
                            "ellipsoid: kind ts, the connection of tsconnect.h continued as by "
                            "tsline and phase-diagram (label END at its located end on the "
                            "tank-treading boundary)");
  bad |= cli_tsv_comment(w, "visc = eta_in* or eta_mb* of the plane; boundary 1 where the segment "
                            "bounds tank-treading; alpha_D, theta of the bifurcating fixed point");
  bad |= cli_tsv_columns(w, cmp_columns, CMP_NCOL);
  return bad ? -1 : 0;
}

/* Rows of one level's curves and special points. */
static int write_level(cli_tsv *w, const char *name, const vf_bd_workspace *bw) {
  for (size_t c = 0; c < vf_bd_ncurves(bw); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bw, c);
    for (size_t i = 0; i < cv->npoints; i++) {
      const vf_bd_point *pt = vf_bd_get_point(bw, c, i);
      cli_tsv_cell row[CMP_NCOL] = {
          cli_tsv_word(name), cli_tsv_num((double)c),
          cli_tsv_word(pt->kind == VF_BD_FOLD ? "fold" : "hopf"), cli_tsv_num(pt->boundary),
          cli_tsv_word(vf_bd_label_name(pt->label)), cli_tsv_num(pt->visc),
          cli_tsv_num(pt->shear), cli_tsv_num(pt->alpha), cli_tsv_num(pt->theta)};
      if (cli_tsv_row_cells(w, row)) return -1;
    }
  }
  for (size_t k = 0; k < vf_bd_nspecial(bw); k++) {
    const vf_bd_special *sp = vf_bd_get_special(bw, k);
    cli_tsv_cell row[CMP_NCOL] = {
        cli_tsv_word(name), cli_tsv_num(sp->curve), cli_tsv_word(vf_bd_sp_name(sp->type)),
        cli_tsv_num(sp->boundary_switch), cli_tsv_word("-"), cli_tsv_num(sp->visc),
        cli_tsv_num(sp->shear), cli_tsv_num(sp->alpha), cli_tsv_num(sp->theta)};
    if (cli_tsv_row_cells(w, row)) return -1;
  }
  return 0;
}

/* qs-harmonic: its tank-treading limit A1 = alpha_max (docs/model_levels.md)
 * does not depend on the shear and lies on the circle's end, where the
 * tracer does not go: two rows of kind "limit" (closed form) across the box. */
static int write_harmonic_limit(cli_tsv *w, const cmp_options *o, const vf_shape_table *table) {
  vf_params p = o->params;
  p.level = VF_MODEL_QS_HARMONIC;
  vf_model *m = vf_model_alloc(table, &p, NULL);
  double visc, ends[2] = {o->bd.shear_lo, o->bd.shear_hi};
  int st = m ? vf_model_visc_for_B(m, 0.0, 1.0, vf_bd_visc_param((vf_bd_plane)o->plane), &visc)
             : VF_ENOMEM;
  double am = m ? vf_model_alpha_max(m) : 0.0; /* the point is the circle's end */
  vf_model_free(m);
  if (st || !(visc >= o->bd.visc_lo && visc <= o->bd.visc_hi)) return 0;
  for (int k = 0; k < 2; k++) {
    cli_tsv_cell row[CMP_NCOL] = {
        cli_tsv_word("qs-harmonic"), cli_tsv_num(0), cli_tsv_word("limit"), cli_tsv_num(1),
        cli_tsv_word("-"), cli_tsv_num(visc), cli_tsv_num(ends[k]),
        cli_tsv_num(am), cli_tsv_num(0)};
    if (cli_tsv_row_cells(w, row)) return -1;
  }
  return 1;
}

/* qs-cubic's tumbling-to-swinging line (vesflow/qs_cycles.h): the cycle
 * through alpha_D = 0, located in shear at Lambda = TS_SEED_LAMBDA (S in
 * [TS_SEED_S_SWING, TS_SEED_S_TUMBLE]: tumbling at the larger S, swinging
 * at the smaller, for every V* since the set depends on (Lambda, S) only)
 * and continued both ways in (eta_in*, shear) inside the box. */
#define TS_SEED_LAMBDA 1.3851
#define TS_SEED_S_TUMBLE 0.3457
#define TS_SEED_S_SWING 0.2113
#define TS_MAX_POINTS 150

/* The seed (*eta, *shear) on the line; its orbit stays in w. */
static int ts_seed(vf_qsc *w, double *eta, double *shear) {
  double sh_from, sh_to, z0[2] = {0.3, -0.3};
  int st = vf_qsc_from_scaled(w, TS_SEED_LAMBDA, TS_SEED_S_TUMBLE, eta, &sh_from);
  if (!st) st = vf_qsc_from_scaled(w, TS_SEED_LAMBDA, TS_SEED_S_SWING, eta, &sh_to);
  return st ? st : vf_qsc_locate(w, *eta, sh_from, sh_to, z0, shear);
}

/* Rows first..last (step +-1) of the current line as kind "ts" rows; the
 * tracer's last point, just past the box edge, is left out. */
static int ts_rows(cli_tsv *w, const vf_qsc *q, int curve, long first, long last,
                   const double eb[2], const double sb[2]) {
  long step = last >= first ? 1 : -1;
  for (long i = first; i != last + step; i += step) {
    double eta, shear;
    vf_qsc_line_row(q, (size_t)i, &eta, &shear, NULL);
    if (!(eta >= eb[0] && eta <= eb[1] && shear >= sb[0] && shear <= sb[1])) continue;
    cli_tsv_cell row[CMP_NCOL] = {
        cli_tsv_word("qs-cubic"), cli_tsv_num(curve), cli_tsv_word("ts"), cli_tsv_num(0),
        cli_tsv_word(i == 0 ? "UZ" : "-"), cli_tsv_num(eta), cli_tsv_num(shear),
        cli_tsv_num(0), cli_tsv_word("-")};
    if (cli_tsv_row_cells(w, row)) return -1;
  }
  return 0;
}

/* The line as one curve (decreasing eta_in* reversed, then increasing).
 * 0 written (or the seed lies outside the box), else the exit code. */
static int write_ts_line(const cli_command *self, cmp_options *o, const vf_shape_table *table,
                         cli_tsv *w) {
  vf_qsc_params par;
  vf_qsc_params_default(&par);
  par.branch.curve.hmax = 0.5; /* the strain period dominates the arclength */
  par.branch.curve.max_points = TS_MAX_POINTS;
  int st, code = CLI_EXIT_OK;
  vf_qsc *q = vf_qsc_alloc(table, &o->params, &par, &st);
  double eb[2] = {o->bd.visc_lo, o->bd.visc_hi}, sb[2] = {o->bd.shear_lo, o->bd.shear_hi};
  for (int dir = -1; q && code == CLI_EXIT_OK && dir <= 1; dir += 2) {
    double eta = NAN, shear = NAN;
    st = ts_seed(q, &eta, &shear);
    if (st == VF_EINVAL || (!st && !(eta >= eb[0] && eta <= eb[1] && shear >= sb[0] &&
                                     shear <= sb[1])))
      break; /* no eta_in* >= 0 has the seed's Lambda, or the seed is outside the box */
    if (!st) st = vf_qsc_line_set(q, dir, eb, sb);
    if (!st) st = vf_qsc_line_run(q);
    long n = (long)vf_qsc_line_nrows(q);
    if (n > 0 && ts_rows(w, q, o->ncurves[VF_MODEL_QS_CUBIC], dir < 0 ? n - 1 : 1,
                         dir < 0 ? 0 : n - 1, eb, sb)) {
      cli_error(self, "%s", cli_tsv_message(w));
      code = CLI_EXIT_NUMERIC;
    } else if (n > 0) {
      o->ts_rows += (int)n;
    }
    if (code == CLI_EXIT_OK && st) {
      cli_error(self, "qs-cubic tumbling-to-swinging line: %s (%s); the rows traced so far "
                "are written", vf_strerror(st), vf_qsc_line_stop(q));
      code = CLI_EXIT_NUMERIC;
    }
  }
  if (!q) cli_error(self, "qs-cubic tumbling-to-swinging line: %s", vf_strerror(st));
  vf_qsc_free(q);
  return q ? code : CLI_EXIT_NUMERIC;
}

/* The ellipsoid's tumbling-to-swinging line: line 2 of the phase diagram
 * (figures.h vf_pd_compute: the connection of tsconnect.h seeded and
 * continued as `vesflow tsline` does) in the same box, as kind "ts" rows.
 * 0 written (no line in the box writes nothing), else the exit code. */
static int write_ellipsoid_ts(const cli_command *self, cmp_options *o,
                              const vf_shape_table *table, cli_tsv *w) {
  vf_pd_params pd;
  vf_pd_params_default(&pd);
  pd.plane = (vf_bd_plane)o->plane;
  pd.fixed_visc = o->plane == VF_BD_PLANE_ETA_IN ? o->params.eta_mb : o->params.eta_in;
  pd.visc_lo = o->bd.visc_lo, pd.visc_hi = o->bd.visc_hi;
  pd.shear_lo = o->bd.shear_lo, pd.shear_hi = o->bd.shear_hi;
  pd.f3 = o->params.f3, pd.friction = o->params.friction;
  pd.alpha_reset = 0.0; /* no reading line */
  vf_fig_table *t = NULL;
  size_t n_failed = 0;
  int next = 0;
  char msg[256] = "";
  int st = vf_pd_compute(table, &pd, 0, &next, &t, &n_failed, msg, sizeof msg);
  int bad = 0, curve = o->ncurves[VF_MODEL_ELLIPSOID];
  size_t n = t ? vf_fig_table_nrow(t) : 0, col_line = t ? (size_t)vf_fig_table_col(t, "line") : 0;
  for (size_t i = 0; i < n && !bad; i++) {
    if (vf_fig_table_get(t, i, col_line) != 2) continue;
    int end = vf_fig_table_get(t, i, (size_t)vf_fig_table_col(t, "label")) == VF_TSC_STOP_UNDEFINED;
    cli_tsv_cell row[CMP_NCOL] = {
        cli_tsv_word("ellipsoid"), cli_tsv_num(curve), cli_tsv_word("ts"), cli_tsv_num(0),
        cli_tsv_word(end ? "END" : "-"),
        cli_tsv_num(vf_fig_table_get(t, i, (size_t)vf_fig_table_col(t, "visc"))),
        cli_tsv_num(vf_fig_table_get(t, i, (size_t)vf_fig_table_col(t, "shear"))),
        cli_tsv_num(0), cli_tsv_word("-")};
    bad = cli_tsv_row_cells(w, row);
    o->ts_rows_ellipsoid++;
  }
  vf_fig_table_free(t);
  if (bad) cli_error(self, "%s", cli_tsv_message(w));
  else if (st != VF_SUCCESS)
    cli_error(self, "ellipsoid tumbling-to-swinging line: %s (%s); the rows traced so far are "
              "written", vf_strerror(st), msg);
  return bad || st != VF_SUCCESS ? CLI_EXIT_NUMERIC : CLI_EXIT_OK;
}

/* One level: its boundary traced and written.  Exit code of the level. */
static int run_level(const cli_command *self, cmp_options *o, const vf_shape_table *table,
                     int level, cli_tsv *w) {
  vf_params p = o->params;
  p.level = (vf_model_level)level;
  char msg[256] = "";
  int st;
  vf_bd_workspace *bw = vf_bd_alloc(table, &p, (vf_bd_plane)o->plane, &o->bd, &st, msg, sizeof msg);
  if (!bw) {
    cli_error(self, "%s: boundary workspace: %s (%s)", cli_model_names[level], vf_strerror(st), msg);
    return CLI_EXIT_NUMERIC;
  }
  int code = CLI_EXIT_OK;
  st = vf_bd_run(bw);
  if (st) {
    cli_error(self, "%s: %s (%s); the curves traced so far are written", cli_model_names[level],
              vf_strerror(st), vf_bd_message(bw));
    code = CLI_EXIT_NUMERIC;
  }
  o->ncurves[level] = (int)vf_bd_ncurves(bw);
  int lim = level == VF_MODEL_QS_HARMONIC ? write_harmonic_limit(w, o, table) : 0;
  if (lim > 0 && o->ncurves[level] == 0) o->ncurves[level] = 1;
  if (lim < 0 || write_level(w, cli_model_names[level], bw)) {
    cli_error(self, "%s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  }
  if (level == VF_MODEL_QS_CUBIC && o->plane == VF_BD_PLANE_ETA_IN) {
    int c = write_ts_line(self, o, table, w);
    if (c != CLI_EXIT_OK) code = c;
  }
  if (level == VF_MODEL_ELLIPSOID) {
    int c = write_ellipsoid_ts(self, o, table, w);
    if (c != CLI_EXIT_OK) code = c;
  }
  vf_bd_free(bw);
  return code;
}

typedef struct {
  const cmp_options *o;
  const char *png;
  const char *data; /* the table's name as seen from the PNG */
} cmp_plot;

/* One level's tumbling-to-swinging rows (kind ts) as a dashed line; 0
 * (the next element is not the first). */
static int plot_ts_line(FILE *fp, const cmp_plot *cp, int first, int level,
                        const char *colour) {
  fprintf(fp, "%s", first ? "" : ", \\\n     ");
  cli_plot_gp_string(fp, cp->data);
  fprintf(fp, " using (strcol(1) eq '%s' && strcol(3) eq 'ts' ? $6 : NaN):7 with lines "
              "lw 2 dt 2 lc rgb '%s' title '%s tumbling-swinging'",
          cli_model_names[level], colour, cli_model_names[level]);
  return 0;
}

/* Boundary segments of each level, one colour per level; special points. */
static void write_plot(FILE *fp, size_t dlen, int cairo, const void *ctx) {
  const cmp_plot *cp = ctx;
  const cmp_options *o = cp->o;
  static const char *const colours[CMP_NLEVELS] = {"#000000", "#1f77b4", "#d62728", "#2ca02c"};
  char title[96];
  snprintf(title, sizeof title, "tank-treading boundary of the model levels, V* = %g", o->params.vstar);
  cli_plot_preamble(fp, cp->png, dlen, cairo, 900, 600);
  cli_plot_labels(fp, title, o->plane == VF_BD_PLANE_ETA_IN ? "η_{in}*" : "η_{mb}*", "γ̇*");
  fprintf(fp, "set logscale y\nset key top right box opaque\nset grid\nplot ");
  int first = 1;
  for (int lv = 0; lv < CMP_NLEVELS; lv++) {
    if (o->ncurves[lv] == 0) continue;
    fprintf(fp, "%sfor [c=0:%d] ", first ? "" : ", \\\n     ", o->ncurves[lv] - 1);
    cli_plot_gp_string(fp, cp->data);
    fprintf(fp, " using (strcol(1) eq '%s' && $2 == c && $4 == 1 && (strcol(3) eq 'fold' || "
                "strcol(3) eq 'hopf' || strcol(3) eq 'limit') ? $6 : NaN):7 with lines lw 2 lc rgb '%s' title "
                "(c == 0 ? '%s' : '')",
            cli_model_names[lv], colours[lv], cli_model_names[lv]);
    fprintf(fp, ", \\\n     ");
    cli_plot_gp_string(fp, cp->data);
    fprintf(fp, " using (strcol(1) eq '%s' && (strcol(3) eq 'BT' || strcol(3) eq 'CP' || "
                "strcol(3) eq 'GH') ? $6 : NaN):7 with points pt 7 ps 1.2 lc rgb '%s' notitle",
            cli_model_names[lv], colours[lv]);
    first = 0;
  }
  if (o->ts_rows_ellipsoid > 0)
    first = plot_ts_line(fp, cp, first, VF_MODEL_ELLIPSOID, colours[VF_MODEL_ELLIPSOID]);
  if (o->ts_rows > 0)
    first = plot_ts_line(fp, cp, first, VF_MODEL_QS_CUBIC, colours[VF_MODEL_QS_CUBIC]);
  if (first) fprintf(fp, "NaN notitle");
  fprintf(fp, "\nset output\n");
}

static int make_plot(const cli_command *self, const cmp_options *o, const char *tsv) {
  char err[512];
  char *png = cli_output_derived(o->prefix, ".png", err, sizeof err);
  if (!png) {
    cli_error(self, "-o: %s", err);
    return CLI_EXIT_USAGE;
  }
  size_t dlen = cli_plot_dir_len(png);
  cmp_plot cp = {o, png, cli_plot_seen_from(tsv, png, dlen)};
  int r = cp.data ? cli_plot_render(png, write_plot, &cp, err, sizeof err) : -1;
  if (r) cli_error(self, "plot: %s", cp.data ? err : "the table must be beside the plot");
  free(png);
  return r ? CLI_EXIT_NUMERIC : CLI_EXIT_OK;
}

int cli_cmd_compare(const cli_command *self, int argc, char **argv) {
  cmp_options o;
  int r = parse_compare(self, argc, argv, &o);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  char err[512] = "";
  int to_file = o.prefix && strcmp(o.prefix, "-") != 0;
  char *tsv = to_file ? cli_output_derived(o.prefix, ".tsv", err, sizeof err) : NULL;
  if (to_file && !tsv) {
    cli_error(self, "-o: %s", err);
    return CLI_EXIT_USAGE;
  }
  vf_shape_table *table = NULL;
  vf_model *model = NULL;
  int code = cli_model_setup(self, &o.params, &table, &model);
  cli_tsv *w = code == CLI_EXIT_OK ? cli_tsv_open(tsv, err, sizeof err) : NULL;
  if (code == CLI_EXIT_OK && !w) {
    cli_error(self, "-o: %s", err);
    code = CLI_EXIT_USAGE;
  }
  if (code == CLI_EXIT_OK && write_header(w, &o)) {
    cli_error(self, "header: %s", cli_tsv_message(w));
    code = CLI_EXIT_NUMERIC;
  }
  for (int lv = 0; code != CLI_EXIT_USAGE && w && lv < CMP_NLEVELS; lv++) {
    int c = run_level(self, &o, table, lv, w);
    if (c != CLI_EXIT_OK) code = c;
  }
  if (w && cli_tsv_commit(w, err, sizeof err) && code == CLI_EXIT_OK) {
    cli_error(self, "%s", err);
    code = CLI_EXIT_NUMERIC;
  }
  if (w && to_file && code == CLI_EXIT_OK) code = make_plot(self, &o, tsv);
  free(tsv);
  cli_model_release(table, model);
  return code;
}
