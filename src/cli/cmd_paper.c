/* src/cli/cmd_paper.c -- `vesflow paper`: regenerate every figure of the
 * paper (Noguchi & Gompper 2007) into one directory, each as TSV + PNG:
 *   Fig. 1b  `vesflow fig1b`, called as a command
 *   Fig. 2   fig2_etamb2.9.tsv, fig2_etamb4.1.tsv, fig2.png  (figures.h)
 *   Fig. 3   fig3.tsv, fig3.png; inset fig3_inset.tsv, fig3_inset.png
 *   Fig. 4   fig4a.* (eta-mb plane), fig4b.* (eta-in plane): `vesflow
 *            phase-diagram`, called as a command
 *   ks_points.tsv  the attractors at the Kantsler-Steinberg observations
 * The numbers all come from the library (figures.h); this file only picks
 * the paper's parameters, writes and plots.  Wall time of each step goes
 * to stderr.  --model L (docs/model_levels.md) runs the steps defined on
 * level L (step_undefined) and skips the others with one stderr line. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_figplot.h"
#include "cli_figtable.h"
#include "cli_mpi.h"
#include "cli_progress.h"
#include "vesflow/dynamics.h"
#include "vesflow/figures.h"
#include "vesflow/status.h"

#define PAPER_PATH_MAX 4096

typedef struct {
  const char *dir;
  long threads;
  int quick;         /* low resolution (tests, smoke runs) */
  int reset_rule;    /* index into cli_reset_rule_names (Fig. 2 runs) */
  const char *only;  /* comma-separated step names, or NULL for all */
  int root;          /* this process writes (always, except ranks > 0 under
                        mpirun, which only share the noise ensembles) */
  const vf_noise_split *split; /* Fig. 2's members over the ranks, or NULL */
  vf_params model;   /* --model, --friction, --alpha-fixed (cli_model.h) */
} paper_options;

/* Why step `name` is not defined on o's model level, or NULL if it is
 * (the rule: such a step is skipped with one line on stderr; named in
 * --only it is refused as bad input). */
static const char *step_undefined(const paper_options *o, const char *name) {
  vf_model_level lv = o->model.level;
  int qs = lv == VF_MODEL_QS_HARMONIC || lv == VF_MODEL_QS_CUBIC;
  if (lv == VF_MODEL_ELLIPSOID || strcmp(name, "fig1b") == 0) return NULL;
  if (strcmp(name, "fig2") == 0 || strcmp(name, "fig3") == 0)
    return lv == VF_MODEL_QS_HARMONIC ? "qs-harmonic has no limit cycles (closed orbits)"
         : lv == VF_MODEL_FIXED_SHAPE ? "the frozen shape never swings and tumbles at f_KS itself"
         : "the Fig. 2 and 3 drivers (figures.h) integrate the ellipsoid level only";
  if (strcmp(name, "fig3-inset") == 0) return vf_fig_level_energy_why(lv);
  if (strcmp(name, "fig4a") == 0 && qs && o->model.friction == VF_FRICTION_KS)
    return "with --friction ks nothing of the qs levels depends on eta_mb* "
           "(give --friction qs-mb)";
  if (strcmp(name, "ks-points") == 0 && lv == VF_MODEL_QS_HARMONIC)
    return "qs-harmonic has no rest shape and no limit cycles to classify";
  return NULL;
}


/* Is step `name` selected by --only (a comma-separated list)? */
static int requested(const paper_options *o, const char *name) {
  if (!o->only) return 1;
  size_t n = strlen(name);
  for (const char *p = o->only; *p;) {
    const char *e = strchr(p, ',');
    size_t len = e ? (size_t)(e - p) : strlen(p);
    if (len == n && strncmp(p, name, n) == 0) return 1;
    p += len + (e ? 1 : 0);
  }
  return 0;
}

static double wall_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void path_in(char *buf, const paper_options *o, const char *name) {
  snprintf(buf, PAPER_PATH_MAX, "%s/%s", o->dir, name);
}

/* Requested and defined on the model level. */
static int selected(const paper_options *o, const char *name) {
  return requested(o, name) && !step_undefined(o, name);
}

/* The level's options of a sub-command (fig1b, phase-diagram) appended to
 * argv from *argc on (at most 6 entries; none for the defaults, so that
 * the default tables are those of before).  buf holds alpha_fixed. */
static void level_args(const paper_options *o, char **argv, int *argc,
                       char *buf, size_t len) {
  if (o->model.level != VF_MODEL_ELLIPSOID) {
    argv[(*argc)++] = "--model";
    argv[(*argc)++] = (char *)cli_model_names[o->model.level];
  }
  if (o->model.friction != VF_FRICTION_KS) {
    argv[(*argc)++] = "--friction";
    argv[(*argc)++] = (char *)cli_friction_names[o->model.friction];
  }
  if (o->model.level == VF_MODEL_FIXED_SHAPE && o->model.alpha_fixed != 0) {
    snprintf(buf, len, "%.17g", o->model.alpha_fixed);
    argv[(*argc)++] = "--alpha-fixed";
    argv[(*argc)++] = buf;
  }
  argv[*argc] = NULL;
}

/* ------------------------------------------------------------- Fig. 1b */

static int paper_fig1b(const paper_options *o) {
  cli_command fig1b = {"fig1b", "", "", NULL, cli_cmd_fig1b};
  char *argv[12] = {"fig1b", "--outdir", (char *)o->dir, "--strain-end", "4"};
  char alpha[32];
  int argc = o->quick ? 5 : 3;
  level_args(o, argv, &argc, alpha, sizeof alpha);
  return cli_cmd_fig1b(&fig1b, argc, argv);
}

/* -------------------------------------------------------------- Fig. 2 */

static const double fig2_eta_mb[2] = {2.9, 4.1}; /* the paper's Fig. 2 */

static void fig2_params(const paper_options *o, double eta_mb,
                        vf_fig2_params *p) {
  vf_fig2_params_default(p);
  p->eta_mb = eta_mb;
  p->n_threads = (int)o->threads;
  p->reset_rule = cli_reset_rule_value(o->reset_rule);
  p->noise_split = o->split;
  if (o->quick) {
    p->shear_lo = 0.5;
    p->shear_hi = 5;
    p->n_shear = 3;
    p->noise_runs = 4;
    p->rk4_strain_transient = 5;
    p->rk4_strain_measure = 40;
    p->noise_strain_transient = 5;
    p->noise_strain_measure = 20;
  }
}

static int fig2_write(const cli_command *cmd, const vf_fig2_params *p,
                      const vf_fig_table *t, const char *path) {
  cli_fig_param par[] = {
      {"vstar", p->vstar, NULL},
      {"eta_in", p->eta_in, NULL},
      {"eta_mb", p->eta_mb, NULL},
      {"f3", 0, "deviatoric"},
      {"rk4_h", p->rk4_h, NULL},
      {"rk4_strain_transient", p->rk4_strain_transient, NULL},
      {"rk4_strain_measure", p->rk4_strain_measure, NULL},
      {"noise_runs", (double)p->noise_runs, NULL},
      {"base_seed", (double)p->base_seed, NULL},
      {"noise_dt", p->noise_dt, NULL},
      {"noise_strain_transient", p->noise_strain_transient, NULL},
      {"noise_strain_measure", p->noise_strain_measure, NULL},
      {"kT_ratio", p->kT_ratio, NULL},
      {"reset_rule", 0, p->reset_rule == VF_RESET_PAPER ? "paper" : "nearest"},
  };
  const char *comments[] = {
      "f_KS = shear sqrt(1 - B_rest^2)/(2 pi), B_rest = Keller-Skalak B of the prolate rest shape (docs/model.md section 5)",
      "exact: noise-free flow, adaptive rk8pd + located reset (classify.h); state_exact 2 tumbling, 3 swinging with resets, 4 smooth swinging (f_exact = 0)",
      "rk4: the paper's noise-free method, RK4 step rk4_h with the reset rule at alpha_D = 0; f_rk4 = net rotation of theta by pi per unit time over the window (reset jumps included)",
      "noise: stochastic Heun ensembles (noise.h), kT = shear/kT_ratio; member i at shear row j has seed seed_first + i (seed_first = base_seed + j n_runs); f_noise_se = standard error of the mean",
      "units: shear = gamma_dot* = gamma_dot eta0 R_S^3/kappa, kT = k_B T/kappa, viscosities eta_in*, eta_mb* (/ eta0), B_rest, ratios, resets, counts dimensionless; frequencies f_* and f_noise_se in 1/tau, tau = eta0 R_S^3/kappa; rk4_h, noise_dt in tau; windows are strains (shear * t, dimensionless)",
  };
  return cli_fig_table_write(cmd, t, path, par, sizeof par / sizeof par[0],
                             comments, sizeof comments / sizeof comments[0]);
}

static int fig2_plot(const cli_command *cmd, const paper_options *o,
                     char paths[2][PAPER_PATH_MAX]) {
  /* the cycle branch is the line, the integrations the symbols
   * (cli_figplot_fig2) */
  const char *tables[2] = {paths[0], paths[1]};
  char png[PAPER_PATH_MAX], err[512];
  path_in(png, o, "fig2.png");
  if (cli_figplot_fig2(png, tables, fig2_eta_mb, 2,
                       "Fig. 2: V* = 0.78, η_{in}* = 1, γ̇ η_0 R_S^3/k_BT = 36.8",
                       err, sizeof err) != 0) {
    cli_error(cmd, "plot: %s", err);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

/* One Fig. 2 table; the error is reported by the process that writes. */
static int fig2_table(const cli_command *cmd, const paper_options *o,
                      const vf_fig2_params *p, vf_fig_table **t) {
  int st;
  char msg[256] = "";
  vf_shape_table *tab = vf_shape_table_alloc(p->vstar, NULL, &st);
  if (tab) st = vf_fig2_compute(tab, p, t, msg, sizeof msg);
  vf_shape_table_free(tab);
  if (st == VF_SUCCESS) return CLI_EXIT_OK;
  if (o->root)
    cli_error(cmd, "Fig. 2 (eta_mb %g): %s (%s)", p->eta_mb, msg, vf_strerror(st));
  return CLI_EXIT_NUMERIC;
}

/* Both tables before any file: under mpirun every rank takes part in the
 * same ensembles in the same order (cli_mpi.h) and only rank 0 writes. */
static int paper_fig2(const cli_command *cmd, const paper_options *o) {
  char paths[2][PAPER_PATH_MAX];
  vf_fig2_params p[2];
  vf_fig_table *t[2] = {NULL, NULL};
  int code = CLI_EXIT_OK;
  for (int k = 0; k < 2 && code == CLI_EXIT_OK; k++) {
    fig2_params(o, fig2_eta_mb[k], &p[k]);
    code = fig2_table(cmd, o, &p[k], &t[k]);
  }
  for (int k = 0; k < 2 && code == CLI_EXIT_OK && o->root; k++) {
    char name[64];
    snprintf(name, sizeof name, "fig2_etamb%g.tsv", p[k].eta_mb);
    path_in(paths[k], o, name);
    code = fig2_write(cmd, &p[k], t[k], paths[k]);
  }
  vf_fig_table_free(t[0]);
  vf_fig_table_free(t[1]);
  if (code != CLI_EXIT_OK || !o->root) return code;
  return fig2_plot(cmd, o, paths);
}

/* -------------------------------------------------------------- Fig. 3 */

static int fig3_plot(const cli_command *cmd, const paper_options *o,
                     const char *tsv) {
  /* the cycle branches are the lines, the integrations the symbols
   * (cli_figplot_fig3) */
  char png[PAPER_PATH_MAX], err[512];
  path_in(png, o, "fig3.png");
  if (cli_figplot_fig3(png, tsv, "Fig. 3: V* = 0.9, η_{in}* = 6, η_{mb}* = 0, no noise",
                       err, sizeof err) != 0) {
    cli_error(cmd, "plot: %s", err);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

static int paper_fig3(const cli_command *cmd, const paper_options *o) {
  vf_fig3_params p;
  vf_fig3_params_default(&p);
  p.n_threads = (int)o->threads;
  if (o->quick) { p.n_shear = 5; p.n_ic = 1; }
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(p.vstar, NULL, &st);
  vf_fig_table *t = NULL;
  size_t nund = 0;
  char msg[256] = "", path[PAPER_PATH_MAX], und[96];
  if (tab) st = vf_fig3_compute(tab, &p, &t, &nund, msg, sizeof msg);
  vf_shape_table_free(tab);
  if (st != VF_SUCCESS) {
    cli_error(cmd, "Fig. 3: %s (%s)", msg, vf_strerror(st));
    return CLI_EXIT_NUMERIC;
  }
  snprintf(und, sizeof und, "undecided classifications (left out): %zu", nund);
  cli_fig_param par[] = {{"vstar", p.vstar, NULL}, {"eta_in", p.eta_in, NULL},
                         {"eta_mb", p.eta_mb, NULL}, {"f3", 0, "deviatoric"},
                         {"initial_conditions", p.n_ic, NULL}};
  const char *comments[] = {
      "one row per distinct attractor at each shear (classify.h coexistence set, ic = initial condition)",
      "state 2 tumbling, 3 swinging with resets, 4 smooth swinging, 1 tank-treading",
      "alpha_amp = (alpha_max - alpha_min)/2, theta_amp = (theta_max - theta_min)/2 over one converged period (radians; tumbling: pi/2)",
      "units: shear = gamma_dot* = gamma_dot eta0 R_S^3/kappa; alpha_* dimensionless; theta_* in radians; frequency in 1/tau, tau = eta0 R_S^3/kappa; resets_per_period, counts dimensionless",
      und};
  path_in(path, o, "fig3.tsv");
  int code = cli_fig_table_write(cmd, t, path, par, sizeof par / sizeof par[0],
                                 comments, sizeof comments / sizeof comments[0]);
  vf_fig_table_free(t);
  return code == CLI_EXIT_OK ? fig3_plot(cmd, o, path) : code;
}

static int inset_plot(const cli_command *cmd, const paper_options *o,
                      const double *vstar, const char *path) {
  static const char *const color[3] = {"#0072b2", "#d55e00", "#009e73"};
  char png[PAPER_PATH_MAX], err[512], using[3][64], title[3][32], head[96];
  cli_figplot_series s[3];
  for (int k = 0; k < 3; k++) {
    snprintf(using[k], sizeof using[k], "2:($1==%g ? $3 : 1/0)", vstar[k]);
    snprintf(title[k], sizeof title[k], "V* = %g", vstar[k]);
    s[k] = (cli_figplot_series){path, using[k], "lines", color[k], 1, 2.0, 0,
                                title[k]};
  }
  path_in(png, o, "fig3_inset.png");
  if (o->model.level == VF_MODEL_ELLIPSOID)
    snprintf(head, sizeof head, "Fig. 3 inset: bending energy of the ellipsoid");
  else
    snprintf(head, sizeof head, "Fig. 3 inset: bending energy, %s level (constraint circle)",
             cli_model_names[o->model.level]);
  cli_figplot_spec spec = {png, head, "α_D", "F / 8πκ", 0, 0, 0, 0, 0, 0,
                           "top right", 700, 500};
  if (cli_figplot_png(&spec, s, 3, err, sizeof err) != 0) {
    cli_error(cmd, "plot: %s", err);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

/* The landscape of the model level (figures.h vf_fig_level_energy: the
 * ellipsoid's is vf_fig3_inset). */
static int paper_inset(const cli_command *cmd, const paper_options *o) {
  static const double vstar[3] = {0.78, 0.85, 0.9};
  vf_fig_table *t = NULL;
  char msg[256] = "", path[PAPER_PATH_MAX];
  int ell = o->model.level == VF_MODEL_ELLIPSOID;
  int st = vf_fig_level_energy(o->model.level, vstar, 3, o->quick ? 11 : 201, &t,
                               msg, sizeof msg);
  if (st != VF_SUCCESS) {
    cli_error(cmd, "Fig. 3 inset: %s (%s)", msg, vf_strerror(st));
    return CLI_EXIT_NUMERIC;
  }
  const char *comments[] = {
      ell ? "F_8pi = F/(8 pi kappa), bending energy of the fixed-V* ellipsoid family (docs/model.md sections 2-3) on alpha_D = alpha_max * alpha_rel"
          : "F_8pi = F/(8 pi kappa) of the qs-cubic level on the constraint circle, F = 8 pi + 6 Delta_S - C3 Delta_S^(3/2) sin 3chi with alpha_D = alpha_max cos chi, alpha_max the circle's end (docs/model_levels.md), on alpha_D = alpha_max * alpha_rel",
      "units: every column dimensionless (vstar, alpha_D, alpha_rel; F_8pi in units of 8 pi kappa)"};
  cli_fig_param par[] = {{"model", 0, cli_model_names[o->model.level]}};
  path_in(path, o, "fig3_inset.tsv");
  int code = cli_fig_table_write(cmd, t, path, ell ? NULL : par, ell ? 0 : 1,
                                 comments, 2);
  vf_fig_table_free(t);
  return code != CLI_EXIT_OK ? code : inset_plot(cmd, o, vstar, path);
}

/* -------------------------------------------------------------- Fig. 4 */

static int paper_fig4(const paper_options *o, int panel_a) {
  cli_command pd = {"phase-diagram", "", "", NULL, cli_cmd_phase_diagram};
  char prefix[PAPER_PATH_MAX], threads[32];
  path_in(prefix, o, panel_a ? "fig4a" : "fig4b");
  snprintf(threads, sizeof threads, "%ld", o->threads);
  char *full[20] = {"phase-diagram", "--plane",
                    panel_a ? "eta-mb:shear" : "eta-in:shear", "--threads",
                    threads, "-o", prefix, "--n-visc", "10", "--scan-shear", "13",
                    "--refine", "3"};
  char *quick[22] = {"phase-diagram", "--plane",
                     panel_a ? "eta-mb:shear" : "eta-in:shear", "--threads",
                     threads, "-o", prefix, "--vstar", "0.9", "--n-visc", "3",
                     "--scan-shear", "4", "--refine", "0"};
  char alpha[32];
  int argc = o->quick ? 15 : 13;
  level_args(o, o->quick ? quick : full, &argc, alpha, sizeof alpha);
  return cli_cmd_phase_diagram(&pd, argc, o->quick ? quick : full);
}

/* ------------------------------------------- Kantsler-Steinberg points */

static int paper_ks_points(const cli_command *cmd, const paper_options *o) {
  /* the paper: swinging at gamma_dot* ~ 17 with eta_in* = 6, tumbling at
   * ~ 4.5 with eta_in* = 8.4, V* ~ 0.9, eta_mb* ~ 0.1 (0 in Fig. 3) */
  static const double pts[][3] = {{6, 0, 17},   {6, 0.1, 17},
                                  {8.4, 0, 4.5}, {8.4, 0.1, 4.5}};
  vf_params p[4];
  for (int k = 0; k < 4; k++) {
    vf_params_default(&p[k]);
    p[k].vstar = 0.9;
    p[k].eta_in = pts[k][0];
    p[k].eta_mb = pts[k][1];
    p[k].shear = pts[k][2];
    p[k].level = o->model.level;
    p[k].friction = o->model.friction;
    p[k].alpha_fixed = o->model.alpha_fixed;
  }
  vf_fig_table *t = NULL;
  char msg[256] = "", path[PAPER_PATH_MAX];
  int st = vf_fig_states(p, 4, &t, msg, sizeof msg);
  if (st != VF_SUCCESS) {
    cli_error(cmd, "Kantsler-Steinberg points: %s (%s)", msg, vf_strerror(st));
    return CLI_EXIT_NUMERIC;
  }
  const char *comments[] = {
      "the experiments quoted by the paper (V* ~ 0.9): swinging at eta_in* 6, shear 17; tumbling at eta_in* 8.4, shear 4.5; eta_mb* ~ 0.1",
      "state 1 tank-treading, 2 tumbling, 3 swinging with resets, 4 smooth swinging (initial condition 0); n_distinct over the coexistence set; B_rest < 1: the frozen rest shape would tumble",
      "units: eta_in, eta_mb (/ eta0), shear = gamma_dot* = gamma_dot eta0 R_S^3/kappa, vstar, alpha_*, B_rest dimensionless; theta_* in radians; frequency, tumble_frequency in 1/tau, tau = eta0 R_S^3/kappa"};
  path_in(path, o, "ks_points.tsv");
  cli_fig_param par[3];
  size_t npar = cli_fig_model_params(&o->model, par);
  int code = cli_fig_table_write(cmd, t, path, npar ? par : NULL, npar, comments, 3);
  vf_fig_table_free(t);
  return code;
}

/* ------------------------------------------------------------- command */

typedef int (*paper_step_fn)(const cli_command *cmd, const paper_options *o);

static int step_fig1b(const cli_command *c, const paper_options *o) {
  (void)c;
  return paper_fig1b(o);
}
static int step_fig4a(const cli_command *c, const paper_options *o) {
  (void)c;
  return paper_fig4(o, 1);
}
static int step_fig4b(const cli_command *c, const paper_options *o) {
  (void)c;
  return paper_fig4(o, 0);
}

static const struct {
  const char *name;
  paper_step_fn fn;
} paper_steps[] = {{"fig1b", step_fig1b},       {"fig2", paper_fig2},
                   {"fig3", paper_fig3},        {"fig3-inset", paper_inset},
                   {"fig4a", step_fig4a},       {"fig4b", step_fig4b},
                   {"ks-points", paper_ks_points}};
#define PAPER_NSTEPS (sizeof paper_steps / sizeof paper_steps[0])

/* Step `name` (len chars) not defined on o's level: message naming the
 * steps of that level, 1; else 0. */
static int undefined_named(const cli_command *self, const paper_options *o,
                           const char *name, size_t len) {
  char step[16], ok[128] = "";
  snprintf(step, sizeof step, "%.*s", (int)(len < 15 ? len : 15), name);
  const char *why = step_undefined(o, step);
  if (!why) return 0;
  for (size_t k = 0; k < PAPER_NSTEPS; k++)
    if (!step_undefined(o, paper_steps[k].name))
      snprintf(ok + strlen(ok), sizeof ok - strlen(ok), "%s%s", ok[0] ? ", " : "",
               paper_steps[k].name);
  cli_error(self, "--only %s: not defined for --model %s (%s); steps of this level: %s",
            step, cli_model_names[o->model.level], why, ok);
  return 1;
}

/* --only: every name a step defined on the level, no empty element.  0 or
 * -1 (message printed). */
static int check_only(const cli_command *self, const paper_options *o) {
  const char *only = o->only;
  for (const char *p = only; p && *p;) {
    const char *e = strchr(p, ',');
    size_t len = e ? (size_t)(e - p) : strlen(p), known = 0;
    for (size_t k = 0; k < PAPER_NSTEPS; k++)
      known |= strlen(paper_steps[k].name) == len &&
               strncmp(p, paper_steps[k].name, len) == 0;
    if (!known) {
      cli_error(self, "--only: unknown step '%.*s' (steps: fig1b, fig2, fig3, "
                      "fig3-inset, fig4a, fig4b, ks-points)", (int)len, p);
      return -1;
    }
    if (undefined_named(self, o, p, len)) return -1;
    p += len + (e ? 1 : 0);
  }
  if (only && !only[0]) {
    cli_error(self, "--only: empty list");
    return -1;
  }
  if (only && only[strlen(only) - 1] == ',') {
    cli_error(self, "--only: empty step name at the end of '%s'", only);
    return -1;
  }
  return 0;
}

/* The frozen shape of --model fixed-shape on every V* the steps use
 * (0.78, 0.85, 0.9), before any work. */
static int check_level(const cli_command *self, const paper_options *o) {
  static const double vstar[3] = {0.78, 0.85, 0.9};
  int code = cli_model_check(self, &o->model);
  if (code != CLI_EXIT_OK || o->model.level != VF_MODEL_FIXED_SHAPE) return code;
  return cli_model_check_vstars(self, &o->model, vstar, 3);
}

/* A rank > 0 under mpirun: only its share of the Fig. 2 ensembles, once
 * rank 0 has reached Fig. 2 (cli_mpi_all_ok: rank 0 stopping before it
 * releases the others). */
static int paper_helper_rank(const cli_command *self, const paper_options *o) {
  if (!selected(o, "fig2") || !cli_mpi_all_ok(1)) return CLI_EXIT_OK;
  return paper_fig2(self, o);
}

/* The selected steps in order; wall time of each on stderr, progress on a
 * terminal. */
static int paper_run_steps(const cli_command *self, const paper_options *o) {
  double t_all = wall_now();
  size_t ran = 0, nsel = 0;
  int code = CLI_EXIT_OK, fig2_agreed = !selected(o, "fig2");
  char names[128] = "";
  cli_progress pg;
  cli_progress_begin(&pg, "paper");
  for (size_t k = 0; k < PAPER_NSTEPS; k++) {
    const char *why = step_undefined(o, paper_steps[k].name);
    nsel += selected(o, paper_steps[k].name);
    if (why && requested(o, paper_steps[k].name))
      fprintf(stderr, "paper: %-10s skipped: not defined for --model %s (%s)\n",
              paper_steps[k].name, cli_model_names[o->model.level], why);
  }
  for (size_t k = 0; k < PAPER_NSTEPS && code == CLI_EXIT_OK; k++) {
    if (!selected(o, paper_steps[k].name)) continue;
    if (paper_steps[k].fn == paper_fig2) fig2_agreed = cli_mpi_all_ok(1);
    cli_progress_text(&pg, "%s (step %zu of %zu)", paper_steps[k].name, ran + 1, nsel);
    double t0 = wall_now();
    code = paper_steps[k].fn(self, o);
    cli_progress_clear(&pg);
    fprintf(stderr, "paper: %-10s %s in %.1f s\n", paper_steps[k].name,
            code == CLI_EXIT_OK ? "done" : "FAILED", wall_now() - t0);
    size_t used = strlen(names);
    if (code == CLI_EXIT_OK)
      snprintf(names + used, sizeof names - used, "%s%s", ran++ ? ", " : "",
               paper_steps[k].name);
  }
  if (!fig2_agreed) cli_mpi_all_ok(0); /* stopped before Fig. 2 */
  if (code != CLI_EXIT_OK) return code;
  if (ran == PAPER_NSTEPS)
    fprintf(stderr, "paper: all %zu steps in %.1f s (wall)\n", ran, wall_now() - t_all);
  else
    fprintf(stderr, "paper: %zu of %zu steps (%s) in %.1f s (wall)\n", ran, PAPER_NSTEPS,
            names, wall_now() - t_all);
  return CLI_EXIT_OK;
}

int cli_cmd_paper(const cli_command *self, int argc, char **argv) {
  paper_options o = {.dir = "results", .root = 1};
  vf_params_default(&o.model);
  cli_option opts[] = {
      {"outdir", 'o', CLI_OPT_STRING, "DIR", "directory for every table and "
       "figure", 0, 0, 0, NULL, &o.dir, 0, 0, NULL, 0, NULL},
      CLI_OPTION_THREADS(&o.threads),
      {"quick", 0, CLI_OPT_FLAG, "", "low resolution (seconds; for tests), "
       "NOT the published tables", 0, 0, 0, NULL, &o.quick, 0, 0, "", 0, NULL},
      CLI_OPTION_RESET_RULE(&o.reset_rule, "reset rule of the Fig. 2 RK4 and noise runs"),
      {"only", 0, CLI_OPT_STRING, "LIST", "only these steps (comma-separated: "
       "fig1b,fig2,fig3,fig3-inset,fig4a,fig4b,ks-points)", 0, 0, 0, NULL,
       &o.only, 0, 0, "all", 0, NULL},
      CLI_OPTIONS_MODEL(&o.model),
  };
  int r = cli_parse(self, opts, sizeof opts / sizeof opts[0], argc, argv);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  if (strlen(o.dir) + 64 > PAPER_PATH_MAX || strchr(o.dir, '\'')) {
    cli_error(self, "--outdir: path too long or contains a quote");
    return CLI_EXIT_USAGE;
  }
  if (check_only(self, &o) != 0 || check_level(self, &o) != CLI_EXIT_OK)
    return CLI_EXIT_USAGE;
  vf_noise_split split;
  o.root = cli_mpi_begin(); /* under mpirun only rank 0 writes (cli_mpi.h) */
  o.split = cli_mpi_noise_split(&split);
  if (!o.root) return paper_helper_rank(self, &o);
  int code = cli_fig_ensure_dir(self, "--outdir", o.dir);
  if (code != CLI_EXIT_OK) {
    if (selected(&o, "fig2")) cli_mpi_all_ok(0); /* release the other ranks */
    return code;
  }
  return paper_run_steps(self, &o);
}
