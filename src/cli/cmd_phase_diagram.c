/* src/cli/cmd_phase_diagram.c -- `vesflow phase-diagram`: the dynamic phase
 * diagram of the paper's Fig. 4 for several V* in one plane: the
 * tank-treading boundaries (boundary.h) and the tumbling-to-swinging lines
 * (classify.h), computed by vf_pd_compute (figures.h), as ONE table
 * PREFIX.tsv and ONE plot PREFIX.png (+ PREFIX.gp). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_figplot.h"
#include "cli_figtable.h"
#include "cli_output.h"
#include "cli_tsv.h"
#include "vesflow/figures.h"
#include "vesflow/status.h"

#define PD_MAX_VSTAR 8
#define PD_PATH_MAX 4096
/* the largest shear of vf_pd_params_check (figures.h) */
#define PD_SHEAR_MAX 1e6

static const char *const pd_planes[] = {"eta-in:shear", "eta-mb:shear", NULL};
/* one colour per V* (colour-blind safe palette) */
static const char *const pd_colors[PD_MAX_VSTAR] = {
    "#0072b2", "#d55e00", "#009e73", "#cc79a7",
    "#e69f00", "#56b4e9", "#000000", "#999999"};

typedef struct {
  const char *vstar_text, *prefix;
  double visc_range[2], shear_range[2]; /* as given (cli_parse) */
  int visc_given, shear_given;
  int plane;
  double eta_in, eta_mb;
  long n_visc, scan_shear, refine, threads;
  double vstar[PD_MAX_VSTAR];
  size_t nv;
  vf_pd_params pd;
} pd_options;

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
  if (strlen(o->prefix) + 16 > PD_PATH_MAX) {
    cli_error(cmd, "-o: path too long");
    return CLI_EXIT_USAGE;
  }
  char msg[256];
  if (vf_pd_params_check(&o->pd, msg, sizeof msg) != VF_SUCCESS) {
    cli_error(cmd, "%s", msg);
    return CLI_EXIT_USAGE;
  }
  return writable(cmd, o->prefix);
}

/* All V* into one table; *failed_st receives the first library failure. */
static int compute(const cli_command *cmd, const pd_options *o,
                   vf_fig_table **t, int *failed_st, char *err, size_t len) {
  int series = 0;
  *failed_st = VF_SUCCESS;
  for (size_t k = 0; k < o->nv; k++) {
    int st;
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
  return CLI_EXIT_OK;
}

static int write_table(const cli_command *cmd, const pd_options *o,
                       const vf_fig_table *t, const char *path,
                       const char *error_line) {
  cli_fig_param par[] = {
      {"vstar", 0, o->vstar_text},
      {"plane", 0, pd_planes[o->plane]},
      {o->plane == 0 ? "eta_mb" : "eta_in", o->pd.fixed_visc, NULL},
      {"f3", 0, "deviatoric"},
      {"visc_lo", o->pd.visc_lo, NULL},
      {"visc_hi", o->pd.visc_hi, NULL},
      {"shear_lo", o->pd.shear_lo, NULL},
      {"shear_hi", o->pd.shear_hi, NULL},
      {"n_visc", (double)o->pd.n_visc, NULL},
      {"scan_shear", (double)o->pd.scan_shear, NULL},
      {"refine_rounds", o->pd.refine_rounds, NULL},
      {"refine_dln", o->pd.refine_dln, NULL},
      {"ts_rel_tol", o->pd.ts.rel_tol, NULL},
      {"ts_tight_factor", o->pd.ts.tight_factor, NULL},
      {"ts_initial_condition", o->pd.ts.ic, NULL},
  };
  const char *comments[] = {
      "visc = eta_in* (eta-in plane) or eta_mb* (eta-mb plane); shear = gamma_dot*",
      "line 1: tank-treading boundary (fold/Hopf curves of vesflow boundary with boundary = 1); label = its segment label (1 sn-theta0, 2 sn-theta-neg, 4 hopf-super, 5 hopf-sub); flag = curve index",
      "line 2: tumbling-to-swinging line; label = swinging kind next to it (3 with resets, 4 smooth); flag = 1 bisection in shear at fixed viscosity (vf_tsline), 2 bisection in viscosity at fixed shear; every point passed the tighter-tolerance check",
      "series: one polyline per number (plot each separately)",
      error_line ? error_line : "complete",
  };
  return cli_fig_table_write(cmd, t, path, par, sizeof par / sizeof par[0],
                             comments, sizeof comments / sizeof comments[0]);
}

/* Which V* (index) and line a series belongs to: from its first row. */
static void series_info(const vf_fig_table *t, int s, const pd_options *o,
                        size_t *vi, int *line) {
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) {
    const double *r = vf_fig_table_row(t, i);
    if ((int)r[2] != s) continue;
    *line = (int)r[1];
    for (size_t k = 0; k < o->nv; k++)
      if (r[0] == o->vstar[k]) *vi = k;
    return;
  }
}

static int plot(const cli_command *cmd, const pd_options *o,
                const vf_fig_table *t, const char *tsv, const char *png) {
  size_t nrow = vf_fig_table_nrow(t);
  int nseries = nrow ? (int)vf_fig_table_get(t, nrow - 1, 2) + 1 : 0;
  for (size_t i = 0; i < nrow; i++)
    if ((int)vf_fig_table_get(t, i, 2) + 1 > nseries)
      nseries = (int)vf_fig_table_get(t, i, 2) + 1;
  if (nseries == 0) {
    cli_error(cmd, "nothing to plot");
    return CLI_EXIT_NUMERIC;
  }
  cli_figplot_series *ser = calloc((size_t)nseries, sizeof *ser);
  char (*using)[96] = calloc((size_t)nseries, sizeof *using);
  char (*title)[96] = calloc((size_t)nseries, sizeof *title);
  int titled[PD_MAX_VSTAR][3] = {{0}};
  if (!ser || !using || !title) {
    free(ser); free(using); free(title);
    cli_error(cmd, "out of memory");
    return CLI_EXIT_NUMERIC;
  }
  for (int s = 0; s < nseries; s++) {
    size_t vi = 0;
    int line = 1;
    series_info(t, s, o, &vi, &line);
    snprintf(using[s], sizeof using[s], "4:($3==%d ? $5 : 1/0)", s);
    if (!titled[vi][line])
      snprintf(title[s], sizeof title[s], "V* = %g, %s", o->vstar[vi],
               line == 1 ? "tank-treading boundary" : "tumbling → swinging");
    titled[vi][line] = 1;
    ser[s] = (cli_figplot_series){tsv, using[s], "lines", pd_colors[vi],
                                  line == 1 ? 2 : 1, 2.0, 0, title[s]};
  }
  char err[512];
  const char *vlabel = o->plane == 0 ? "η_{in}*" : "η_{mb}*";
  char ttl[160];
  snprintf(ttl, sizeof ttl, "Dynamic phase diagram (Fig. 4%s), %s = %g",
           o->plane == 0 ? "b" : "a", o->plane == 0 ? "η_{mb}*" : "η_{in}*",
           o->pd.fixed_visc);
  cli_figplot_spec spec = {png, ttl, vlabel, "γ̇* = γ̇ η_0 R_S^3 / κ", 0, 1,
                           o->pd.visc_lo, o->pd.visc_hi, o->pd.shear_lo,
                           o->pd.shear_hi, "outside right top", 1200, 650};
  int r = cli_figplot_png(&spec, ser, (size_t)nseries, err, sizeof err);
  free(ser); free(using); free(title);
  if (r != 0) {
    cli_error(cmd, "plot: %s", err);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

int cli_cmd_phase_diagram(const cli_command *self, int argc, char **argv) {
  pd_options o = {.vstar_text = "0.78,0.85,0.9", .prefix = "phase_diagram",
                  .eta_in = 1.0, .eta_mb = 0.0, .n_visc = 8, .scan_shear = 10,
                  .refine = 2};
  vf_pd_params_default(&o.pd);
  o.shear_range[0] = o.pd.shear_lo; /* the default --help prints */
  o.shear_range[1] = o.pd.shear_hi;
  cli_option opts[] = {
      {"vstar", 0, CLI_OPT_STRING, "V1,V2,...",
       "reduced volumes, comma-separated, each in [" CLI_VSTAR_RANGE_TEXT "]", 0, 0, 0, NULL,
       &o.vstar_text, 0, 0, NULL, 0, NULL},
      {"plane", 0, CLI_OPT_CHOICE, "P", "parameter plane", 0, 0, 0, pd_planes,
       &o.plane, 0, 0, NULL, 0, NULL},
      CLI_OPTION_ETA_MB(&o.eta_mb, "fixed eta_mb* in the eta-in:shear plane"),
      CLI_OPTION_ETA_IN(&o.eta_in, "fixed eta_in* in the eta-mb:shear plane"),
      {"visc-range", 0, CLI_OPT_SPAN, "A:B", "viscosity axis", 0, VF_ETA_MAX,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, o.visc_range, 0, 0,
       "1:10 (eta-in), 0:10 (eta-mb)", 0, CLI_WHY_MODEL},
      {"shear-range", 0, CLI_OPT_SPAN, "A:B", "shear axis (log)", 0, PD_SHEAR_MAX,
       CLI_LO_OPEN | CLI_HI_CLOSED, NULL, o.shear_range, 0, 0, NULL, 0,
       "vf_pd_params_check's limit (figures.h)"},
      {"n-visc", 0, CLI_OPT_LONG, "N", "initial viscosity samples of the "
       "tumbling-to-swinging line (bisection in shear)", 2, 10000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.n_visc, 0, 0, NULL, 0, NULL},
      {"scan-shear", 0, CLI_OPT_LONG, "N", "log-spaced shears: bracket scan "
       "and samples of the bisection in viscosity", 2, 10000,
       CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.scan_shear, 0, 0, NULL, 0, NULL},
      {"refine", 0, CLI_OPT_LONG, "R", "refinement rounds of the viscosity "
       "samples", 0, 20, CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, &o.refine, 0, 0,
       NULL, 0, NULL},
      {"threads", 0, CLI_OPT_LONG, "N", "OpenMP threads (0 = default); the "
       "output does not depend on it", 0, 1024, CLI_LO_CLOSED | CLI_HI_CLOSED,
       NULL, &o.threads, 0, 0, NULL, 0, NULL},
      {"output", 'o', CLI_OPT_STRING, "PREFIX", "writes PREFIX.tsv, "
       "PREFIX.png, PREFIX.gp", 0, 0, 0, NULL, &o.prefix, 0, 0, NULL, 0, NULL},
  };
  size_t nopt = sizeof opts / sizeof opts[0];
  int r = cli_parse(self, opts, nopt, argc, argv);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  o.visc_given = cli_find_option(opts, nopt, "visc-range")->given;
  o.shear_given = cli_find_option(opts, nopt, "shear-range")->given;
  int code = validate(self, &o, cli_find_option(opts, nopt, "eta-in")->given,
                      cli_find_option(opts, nopt, "eta-mb")->given);
  if (code != CLI_EXIT_OK) return code;
  char tsv[PD_PATH_MAX], png[PD_PATH_MAX], err[600], eline[700];
  snprintf(tsv, sizeof tsv, "%s.tsv", o.prefix);
  snprintf(png, sizeof png, "%s.png", o.prefix);
  vf_fig_table *t = NULL;
  int failed_st;
  code = compute(self, &o, &t, &failed_st, err, sizeof err);
  if (code != CLI_EXIT_OK) {
    cli_error(self, "%s; the rows computed so far are kept", err);
    snprintf(eline, sizeof eline, "error: %s", err);
  }
  int wcode = t ? write_table(self, &o, t, tsv, code != CLI_EXIT_OK ? eline : NULL)
                : CLI_EXIT_NUMERIC;
  if (wcode == CLI_EXIT_OK && code == CLI_EXIT_OK) wcode = plot(self, &o, t, tsv, png);
  vf_fig_table_free(t);
  return code != CLI_EXIT_OK ? code : wcode;
}
