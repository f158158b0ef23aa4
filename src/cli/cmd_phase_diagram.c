/* src/cli/cmd_phase_diagram.c -- `vesflow phase-diagram`: the dynamic phase
 * diagram of the paper's Fig. 4 for several V* in one plane: the
 * tank-treading boundaries (boundary.h), the tumbling-to-swinging lines of
 * the exact flow and their reset-level reading (tsconnect.h), the bistable
 * windows, optionally the bisection check, all computed by vf_pd_compute
 * (figures.h), and the Kantsler-Steinberg observations read from data/
 * (cli_figtable.h), as ONE table PREFIX.tsv and ONE plot PREFIX.png (+
 * PREFIX.gp, drawn in cmd_phase_diagram_plot.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_figplot.h"
#include "cli_figtable.h"
#include "cli_model.h"
#include "cli_progress.h"
#include "cmd_phase_diagram.h"
#include "cli_output.h"
#include "cli_tsv.h"
#include "vesflow/figures.h"
#include "vesflow/status.h"

#define PD_PATH_MAX 4096
/* the largest shear of vf_pd_params_check (figures.h) */
#define PD_SHEAR_MAX 1e6

static const char *const pd_planes[] = {"eta-in:shear", "eta-mb:shear", NULL};
/* the observations' file in the data folder (data/README.md) */
#define PD_OBS_FILE "kantsler_steinberg_2006.tsv"

/* "0.78,0.85,0.9" -> o->vstar[], each in [VF_VSTAR_MIN, VF_VSTAR_MAX]
 * (shape_table.h); an empty element (",," or a trailing comma) is refused. */
static int parse_vstars(const cli_command *cmd, pd_options *o) {
  const char *p = o->vstar_text;
  o->nv = 0;
  while (*p) {
    char *end;
    double v = strtod(p, &end);
    if (end == p || (*end != ',' && *end != '\0') || (*end == ',' && !end[1]) ||
        !(v >= VF_VSTAR_MIN && v <= VF_VSTAR_MAX)) {
      cli_error(cmd, "--vstar: expected a comma-separated list of values in "
                     "[%g, %g], got '%s'", VF_VSTAR_MIN, VF_VSTAR_MAX,
                o->vstar_text);
      return CLI_EXIT_USAGE;
    }
    if (o->nv == PD_MAX_VSTAR) {
      cli_error(cmd, "--vstar: at most %d values", PD_MAX_VSTAR);
      return CLI_EXIT_USAGE;
    }
    o->vstar[o->nv++] = v;
    p = *end == ',' ? end + 1 : end;
  }
  if (o->nv == 0) {
    cli_error(cmd, "--vstar: empty list");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* Refuse a bad -o before computing anything: PREFIX.tsv, PREFIX.png and
 * PREFIX.gp must each be writable (cli_output_probe creates nothing that
 * stays and opens no FIFO) and must be three different files. */
static int writable(const cli_command *cmd, const char *prefix) {
  static const char *const suffix[3] = {".tsv", ".png", ".gp"};
  char *path[3] = {NULL, NULL, NULL}, err[600] = "";
  int bad = 0;
  for (int k = 0; k < 3 && !bad; k++) {
    path[k] = cli_output_derived(prefix, suffix[k], err, sizeof err);
    bad = !path[k] || cli_output_probe(path[k], err, sizeof err) != 0;
  }
  for (int k = 0; k < 3 && !bad; k++)
    for (int j = k + 1; j < 3 && !bad; j++)
      if ((bad = cli_output_same_file(path[k], path[j])))
        snprintf(err, sizeof err, "'%s' and '%s' name the same file", path[k], path[j]);
  for (int k = 0; k < 3; k++) free(path[k]);
  if (bad) {
    cli_error(cmd, "-o: %s", err);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* The Kantsler-Steinberg observations (data/README.md), drawn in the
 * eta-in plane.  A --data folder without a valid file is refused; without
 * --data a missing file only means no symbols (said on stderr). */
static int read_observations(const cli_command *cmd, pd_options *o) {
  char err[600];
  o->nobs = 0;
  if (o->plane != 0 && !o->data_dir) return CLI_EXIT_OK;
  o->obs_path = cli_fig_data_file(o->data_dir, PD_OBS_FILE, err, sizeof err);
  if (!o->obs_path) {
    if (o->data_dir) {
      cli_error(cmd, "--data: %s", err);
      return CLI_EXIT_USAGE;
    }
    fprintf(stderr, "%s: no observation symbols: %s\n", cmd->name, err);
    return CLI_EXIT_OK;
  }
  if (cli_fig_read_observations(o->obs_path, o->obs, PD_MAX_OBS, &o->nobs, err,
                                sizeof err) != 0) {
    cli_error(cmd, "--data: %s", err);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* --model, --friction, --alpha-fixed -> o->pd: the options that check
 * the tumbling-to-swinging line are refused on a level without one, and
 * the frozen shape must lie on every V*'s family (before any work). */
static int validate_level(const cli_command *cmd, pd_options *o) {
  const char *why = NULL;
  o->pd.level = o->model.level;
  o->pd.friction = o->model.friction;
  o->pd.alpha_fixed = o->model.alpha_fixed;
  if (!vf_tsc_level_has_connection(o->pd.level, &why) &&
      (o->bisection || o->alpha_reset_given)) {
    cli_error(cmd, "%s: checks the tumbling-to-swinging line, not computed for "
                   "--model %s (%s); levels accepted: ellipsoid",
              o->bisection ? "--bisection" : "--alpha-reset",
              cli_model_names[o->pd.level], why);
    return CLI_EXIT_USAGE;
  }
  /* the qs levels see eta_mb* only through the friction qs-mb (A0, A1;
   * docs/model_levels.md): with ks the eta-mb plane is one state */
  int qs = o->pd.level == VF_MODEL_QS_HARMONIC || o->pd.level == VF_MODEL_QS_CUBIC;
  if (qs && o->plane == 1 && o->pd.friction == VF_FRICTION_KS) {
    cli_error(cmd, "--plane eta-mb:shear: nothing of --model %s depends on eta_mb* "
                   "with --friction ks (give --friction qs-mb, or the eta-in:shear plane)",
              cli_model_names[o->pd.level]);
    return CLI_EXIT_USAGE;
  }
  if (o->pd.level != VF_MODEL_FIXED_SHAPE) return CLI_EXIT_OK;
  return cli_model_check_vstars(cmd, &o->model, o->vstar, o->nv);
}

/* Options -> o->pd (defaults of figures.h where not given). */
static int validate(const cli_command *cmd, pd_options *o, int eta_in_given,
                    int eta_mb_given) {
  int code = parse_vstars(cmd, o);
  if (code != CLI_EXIT_OK) return code;
  vf_pd_params_default(&o->pd);
  o->pd.plane = o->plane == 0 ? VF_BD_PLANE_ETA_IN : VF_BD_PLANE_ETA_MB;
  if (o->plane == 0 && eta_in_given) {
    cli_error(cmd, "--eta-in: not allowed in the eta-in:shear plane "
                   "(it is the varied viscosity)");
    return CLI_EXIT_USAGE;
  }
  if (o->plane == 1 && eta_mb_given) {
    cli_error(cmd, "--eta-mb: not allowed in the eta-mb:shear plane "
                   "(it is the varied viscosity)");
    return CLI_EXIT_USAGE;
  }
  o->pd.fixed_visc = o->plane == 0 ? o->eta_mb : o->eta_in;
  o->pd.visc_lo = o->plane == 0 ? 1.0 : 0.0;
  o->pd.visc_hi = 10.0;
  if (o->visc_given) {
    o->pd.visc_lo = o->visc_range[0];
    o->pd.visc_hi = o->visc_range[1];
  }
  if (o->shear_given) {
    o->pd.shear_lo = o->shear_range[0];
    o->pd.shear_hi = o->shear_range[1];
  }
  o->pd.n_visc = (size_t)o->n_visc;
  o->pd.scan_shear = (size_t)o->scan_shear;
  o->pd.refine_rounds = (int)o->refine;
  o->pd.n_threads = (int)o->threads;
  o->pd.f3 = (vf_f3_reading)o->f3;
  o->pd.alpha_reset = o->alpha_reset;
  o->pd.with_bisection = o->bisection;
  if ((code = validate_level(cmd, o)) != CLI_EXIT_OK) return code;
  if (strlen(o->prefix) + 16 > PD_PATH_MAX) {
    cli_error(cmd, "-o: path too long");
    return CLI_EXIT_USAGE;
  }
  char msg[256];
  if (vf_pd_params_check(&o->pd, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(cmd, "%s", msg);
    return CLI_EXIT_USAGE;
  }
  code = read_observations(cmd, o);
  return code != CLI_EXIT_OK ? code : writable(cmd, o->prefix);
}

/* The observations as rows of line PD_LINE_OBSERVED, one series (eta-in
 * plane only: they were made at eta_in* 6 and 8.4, not at the eta-mb
 * plane's fixed eta_in*).  label 3 swinging, 2 tumbling (classify.h
 * codes; an observation does not tell whether a swing has resets); flag =
 * the row of the data file. */
static int append_observations(const pd_options *o, vf_fig_table **t,
                               int series, char *err, size_t len) {
  if (o->plane != 0 || o->nobs == 0 || !*t) return CLI_EXIT_OK;
  for (size_t i = 0; i < o->nobs; i++) {
    const cli_fig_observation *b = &o->obs[i];
    double row[8] = {b->vstar, PD_LINE_OBSERVED, series, b->eta_in, b->shear,
                     b->swinging ? VF_ATTR_SWINGING_RESET : VF_ATTR_TUMBLING,
                     (double)i, 0};
    if (vf_fig_table_ncol(*t) != 8 || vf_fig_table_append(*t, row) != VF_SUCCESS) {
      snprintf(err, len, "observations: cannot append to the table");
      return CLI_EXIT_NUMERIC;
    }
  }
  return CLI_EXIT_OK;
}

/* All V* into one table; *failed_st receives the first library failure. */
static int compute(const cli_command *cmd, const pd_options *o,
                   vf_fig_table **t, int *failed_st, char *err, size_t len) {
  int series = 0;
  *failed_st = VF_SUCCESS;
  cli_progress pg; /* on a terminal only (cli_progress.h) */
  cli_progress_begin(&pg, cmd->name);
  for (size_t k = 0; k < o->nv; k++) {
    int st;
    cli_progress_text(&pg, "V* %g (%zu of %zu)", o->vstar[k], k + 1, o->nv);
    vf_shape_table *tab = vf_shape_table_alloc(o->vstar[k], NULL, &st);
    if (!tab) {
      snprintf(err, len, "V* %g: shape table: %s", o->vstar[k],
               vf_strerror(st));
      *failed_st = st;
      return CLI_EXIT_NUMERIC;
    }
    size_t nfail = 0, before = *t ? vf_fig_table_nrow(*t) : 0;
    char msg[256];
    st = vf_pd_compute(tab, &o->pd, series, &series, t, &nfail, msg,
                       sizeof msg);
    vf_shape_table_free(tab);
    cli_progress_clear(&pg);
    fprintf(stderr, "%s: V* %g: %zu rows", cmd->name, o->vstar[k],
            (*t ? vf_fig_table_nrow(*t) : 0) - before);
    if (nfail) fprintf(stderr, ", %zu line samples failed (first: %s)", nfail, msg);
    fputc('\n', stderr);
    if (st != VF_SUCCESS) {
      snprintf(err, len, "V* %g: %s (%s)", o->vstar[k], msg, vf_strerror(st));
      *failed_st = st;
      return CLI_EXIT_NUMERIC;
    }
  }
  return append_observations(o, t, series, err, len);
}

static int write_table(const cli_command *cmd, const pd_options *o,
                       const vf_fig_table *t, const char *path,
                       const char *error_line);

/* Compute, write the table (also the rows before a failure), plot. */
static int run(const cli_command *self, const pd_options *o) {
  char tsv[PD_PATH_MAX], png[PD_PATH_MAX], err[600], eline[700];
  snprintf(tsv, sizeof tsv, "%s.tsv", o->prefix);
  snprintf(png, sizeof png, "%s.png", o->prefix);
  vf_fig_table *t = NULL;
  int failed_st;
  int code = compute(self, o, &t, &failed_st, err, sizeof err);
  if (code != CLI_EXIT_OK) {
    cli_error(self, "%s; the rows computed so far are kept", err);
    snprintf(eline, sizeof eline, "error: %s", err);
  }
  int wcode = t ? write_table(self, o, t, tsv, code != CLI_EXIT_OK ? eline : NULL)
                : CLI_EXIT_NUMERIC;
  if (wcode == CLI_EXIT_OK && code == CLI_EXIT_OK) wcode = pd_plot(self, o, t, tsv, png);
  vf_fig_table_free(t);
  return code != CLI_EXIT_OK ? code : wcode;
}

/* Parameter lines of the table header: 22 + the level's 3 */
#define PD_NPAR 25

/* The comments on lines 2 to 5, in line order: what they are, or (on
 * another level) why the table has no line 2, 3, 5; *n of them into c.
 * buf holds the reason line. */
static void line_comments(const pd_options *o, const char **c, size_t *n,
                          char *buf, size_t len) {
  static const char *const line4 = "line 4: bistable windows (two or more stable tank-treading states), closed polygons; label = number of stable fixed points inside; flag = window index";
  const char *why = NULL;
  if (!vf_tsc_level_has_connection(o->pd.level, &why)) {
    snprintf(buf, len, "tumbling-to-swinging line: not computed for this level "
                       "(%s); no rows of lines 2, 3, 5", why);
    c[(*n)++] = buf;
    if (o->pd.level == VF_MODEL_QS_HARMONIC)
      c[(*n)++] = "line 1 (qs-harmonic): label 0, flag -1: the closed-form limit "
                  "A1 = alpha_max (docs/model_levels.md) across the shear axis, "
                  "where it lies in the viscosity range (no line where A1 does not "
                  "depend on the plane's viscosity)";
    c[(*n)++] = line4;
    return;
  }
  c[(*n)++] = "line 2: tumbling-to-swinging line of the exact flow, the connection of vesflow tsline continued in the plane (same seed and steps); flag 3; label on the two end rows = stop reason (1 box edge, 2 tank-treading boundary, 3 max points)";
  c[(*n)++] = "line 3: the reset-level reading of that line (an orbit reaching alpha_D = alpha_reset counts as swinging: the paper's reset rule at a finite resolution); ref_shear = the exact line's shear at that viscosity; flag 1 where |ln(shear/ref_shear)| > reading_dln";
  c[(*n)++] = line4;
  c[(*n)++] = "line 5 (--bisection): the line bisected by direct integration (flag 1 in shear, 2 in viscosity; to ts_rel_tol); label = swinging kind (3 with resets, 4 smooth); ref_shear = the exact line's shear at that viscosity";
}

static int write_table(const cli_command *cmd, const pd_options *o,
                       const vf_fig_table *t, const char *path,
                       const char *error_line) {
  cli_fig_param par[PD_NPAR] = { /* the last 3 for cli_fig_model_params */
      {"vstar", 0, o->vstar_text},
      {"plane", 0, pd_planes[o->plane]},
      {o->plane == 0 ? "eta_mb" : "eta_in", o->pd.fixed_visc, NULL},
      {"f3", 0, cli_f3_names[o->pd.f3]},
      {"visc_lo", o->pd.visc_lo, NULL},
      {"visc_hi", o->pd.visc_hi, NULL},
      {"shear_lo", o->pd.shear_lo, NULL},
      {"shear_hi", o->pd.shear_hi, NULL},
      {"alpha_reset", o->pd.alpha_reset, NULL},
      {"reading_dln", o->pd.reading_dln, NULL},
      {"tsc_seed_visc", o->pd.tsc_seed_visc, NULL},
      {"tsc_seed_scan", o->pd.tsc_seed_scan, NULL},
      {"window_shears", (double)o->pd.window_shears, NULL},
      {"window_tol", o->pd.window_tol, NULL},
      {"bisection", o->pd.with_bisection, NULL},
      {"n_visc", (double)o->pd.n_visc, NULL},
      {"scan_shear", (double)o->pd.scan_shear, NULL},
      {"refine_rounds", o->pd.refine_rounds, NULL},
      {"refine_dln", o->pd.refine_dln, NULL},
      {"ts_rel_tol", o->pd.ts.rel_tol, NULL},
      {"ts_tight_factor", o->pd.ts.tight_factor, NULL},
      {"observations", 0, o->obs_path && o->plane == 0 ? o->obs_path : "none"},
  };
  size_t npar = 0, nc = 2;
  while (npar < PD_NPAR && par[npar].name) npar++;
  npar += cli_fig_model_params(&o->model, par + npar);
  const char *comments[12] = {
      "visc = eta_in* (eta-in plane) or eta_mb* (eta-mb plane); shear = gamma_dot*",
      "line 1: tank-treading boundary (fold/Hopf curves of vesflow boundary with boundary = 1); label = segment label (1 sn-theta0, 2 sn-theta-neg, 4 hopf-super, 5 hopf-sub); flag = curve index"};
  char why[400];
  line_comments(o, comments, &nc, why, sizeof why);
  comments[nc++] = "line 6 (eta-in plane): observations of Kantsler & Steinberg 2006 as quoted by Noguchi & Gompper 2007 (data/kantsler_steinberg_2006.tsv; V* ~ 0.9, eta_mb* ~ 0.1, values approximate); label 3 swinging, 2 tumbling; flag = row in that file";
  comments[nc++] = "series: one polyline or polygon per number (plot each separately)";
  comments[nc++] = error_line ? error_line : "complete";
  return cli_fig_table_write(cmd, t, path, par, npar, comments, nc);
}

/* Which of the options with a default of their own were given. */
static void note_given(pd_options *o, cli_option *opts, size_t nopt) {
  o->visc_given = cli_find_option(opts, nopt, "visc-range")->given;
  o->shear_given = cli_find_option(opts, nopt, "shear-range")->given;
  o->alpha_reset_given = cli_find_option(opts, nopt, "alpha-reset")->given;
}

int cli_cmd_phase_diagram(const cli_command *self, int argc, char **argv) {
  pd_options o = {.vstar_text = "0.78,0.85,0.9", .prefix = "phase_diagram",
                  .eta_in = 1.0, .eta_mb = 0.0, .n_visc = 8, .scan_shear = 10,
                  .refine = 2};
  vf_pd_params_default(&o.pd);
  o.shear_range[0] = o.pd.shear_lo; /* the default --help prints */
  o.shear_range[1] = o.pd.shear_hi;
  o.alpha_reset = o.pd.alpha_reset;
  cli_option opts[] = {
      {"vstar", 0, CLI_OPT_STRING, "V1,V2,...",
       "reduced volumes, comma-separated, each in [" CLI_VSTAR_RANGE_TEXT "]", 0, 0, 0, NULL,
       &o.vstar_text, 0, 0, NULL, 0, NULL},
      {"plane", 0, CLI_OPT_CHOICE, "P", "parameter plane", 0, 0, 0, pd_planes,
       &o.plane, 0, 0, NULL, 0, NULL},
      CLI_OPTION_ETA_MB(&o.eta_mb, "fixed eta_mb* in the eta-in:shear plane"),
      CLI_OPTION_ETA_IN(&o.eta_in, "fixed eta_in* in the eta-mb:shear plane"),
      CLI_OPTION_F3(&o.f3),
      {"visc-range", 0, CLI_OPT_SPAN, "A:B", "viscosity axis", 0, VF_ETA_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, o.visc_range, 0, 0,
       "1:10 (eta-in), 0:10 (eta-mb)", 0, CLI_WHY_MODEL},
      {"shear-range", 0, CLI_OPT_SPAN, "A:B", "shear axis (log)", 0, PD_SHEAR_MAX,
       CLI_LO_OPEN | CLI_HI_CLOSED, NULL, o.shear_range, 0, 0, NULL, 0,
       "vf_pd_params_check's limit (figures.h)"},
      {"alpha-reset", 0, CLI_OPT_DOUBLE, "A", "level of the reset reading drawn "
       "beside the exact line where they differ (0: none)", 0, 1e-2,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.alpha_reset, 0, 0, NULL, 0,
       "a level above 1e-2 is no resolution of alpha_D = 0"},
      {"bisection", 0, CLI_OPT_FLAG, NULL, "also bisect the tumbling-to-swinging "
       "line by direct integration (a check of the exact line; slower)", 0, 0, 0,
       NULL, &o.bisection, 0, 0, "", 0, NULL},
      {"n-visc", 0, CLI_OPT_LONG, "N", "--bisection: initial viscosity samples "
       "(bisection in shear)", 2, 10000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.n_visc, 0, 0, NULL, 0, NULL},
      {"scan-shear", 0, CLI_OPT_LONG, "N", "--bisection: log-spaced shears of the "
       "bracket scan and of the bisection in viscosity", 2, 10000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.scan_shear, 0, 0, NULL, 0, NULL},
      {"refine", 0, CLI_OPT_LONG, "R", "--bisection: refinement rounds of the "
       "viscosity samples", 0, 20, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.refine,
       0, 0, NULL, 0, NULL},
      {"data", 0, CLI_OPT_STRING, "DIR", "folder of the published data "
       "(kantsler_steinberg_2006.tsv)", 0, 0, 0, NULL, &o.data_dir, 0, 0,
       "the installed share/vesflow/data, else data/ of the checkout", 0, NULL},
      {"threads", 0, CLI_OPT_LONG, "N", "OpenMP threads (0 = default); the "
       "output does not depend on it", 0, 1024, CLI_LO_CLOSED | CLI_HI_CLOSED,
       NULL, &o.threads, 0, 0, NULL, 0, NULL},
      CLI_OPTIONS_MODEL(&o.model),
      {"output", 'o', CLI_OPT_STRING, "PREFIX", "writes PREFIX.tsv, "
       "PREFIX.png, PREFIX.gp", 0, 0, 0, NULL, &o.prefix, 0, 0, NULL, 0, NULL},
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(self, opts, nopt, argc, argv);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  note_given(&o, opts, nopt);
  int code = validate(self, &o, cli_find_option(opts, nopt, "eta-in")->given,
                      cli_find_option(opts, nopt, "eta-mb")->given);
  if (code == CLI_EXIT_OK) code = run(self, &o);
  free(o.obs_path);
  return code;
}
