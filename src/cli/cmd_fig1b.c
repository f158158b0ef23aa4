/* src/cli/cmd_fig1b.c -- `vesflow fig1b`: the noise-free theta(t) curves of
 * the paper's Fig. 1b (V* = 0.78, eta_in* = 1, eta_mb* = 2.9, shear 1.8, 3,
 * 10: two tumbling, the last swinging) and their plot.  Integrated with the
 * adaptive rk8pd pair by default (see cli_cmd_fig1b for why not RK4).
 *
 * Each table is exactly what `vesflow run` writes for the options recorded
 * in its header (same code path, cli_run_write), so every curve can be
 * regenerated or extended with `vesflow run` alone.  Time is scaled per
 * curve so that the figure's axis is the strain gamma_dot* t, like the
 * paper's: t_end and the output interval are given in strain units and
 * divided by the shear rate.  --model L (cli_model.h) integrates the same
 * three runs on model level L (docs/model_levels.md); each table then
 * records the level and equals `vesflow run --model L` with its options. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cli_model.h"
#include "cli_plot.h"
#include "cli_run.h"

#define FIG1B_NCURVES 3
#define FIG1B_PATH_MAX 4096

/* The paper's parameters (Fig. 1 caption; docs/model.md section 6). */
static const double fig1b_shear[FIG1B_NCURVES] = {1.8, 3.0, 10.0};
static const double fig1b_vstar = 0.78;
static const double fig1b_eta_in = 1.0;
static const double fig1b_eta_mb = 2.9;

typedef struct {
  const char *outdir;
  double strain_end;   /* gamma_dot* t_end */
  double strain_out;   /* output interval in gamma_dot* t */
  double dt;           /* RK4 step in tau */
  int method;
  vf_params model;     /* --model, --friction, --alpha-fixed (cli_model.h) */
} fig1b_options;

static const char *const fig1b_methods[] = {"rk4", "adaptive", NULL};

static int ensure_dir(const cli_command *cmd, const char *dir) {
  struct stat st;
  if (stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) return CLI_EXIT_OK;
  if (mkdir(dir, 0777) == 0) return CLI_EXIT_OK;
  cli_error(cmd, "--outdir: cannot create '%s': %s", dir, strerror(errno));
  return CLI_EXIT_USAGE;
}

static void curve_path(char *buf, size_t len, const char *dir, double shear) {
  snprintf(buf, len, "%s/fig1b_shear%g.tsv", dir, shear);
}

/* The run behind curve i (the same options `vesflow run` would take). */
static void curve_config(const fig1b_options *o, int i, cli_run_config *c) {
  cli_run_config_default(c);
  c->model.vstar = fig1b_vstar;
  c->model.eta_in = fig1b_eta_in;
  c->model.eta_mb = fig1b_eta_mb;
  c->model.shear = fig1b_shear[i];
  c->model.level = o->model.level;
  c->model.friction = o->model.friction;
  c->model.alpha_fixed = o->model.alpha_fixed;
  c->dyn.method = (vf_ode_method)o->method;
  c->dyn.ode.h = o->dt;
  c->dyn.t_end = o->strain_end / fig1b_shear[i];
  c->dyn.dt_out = o->strain_out / fig1b_shear[i];
}

/* Every run's options checked before the folder or any table is made;
 * a frozen shape also against the family's alpha_max (needs the table). */
static int check_curves(const cli_command *self, const fig1b_options *o) {
  for (int i = 0; i < FIG1B_NCURVES; i++) {
    cli_run_config c;
    curve_config(o, i, &c);
    int code = cli_run_check(self, &c);
    if (code == CLI_EXIT_OK && i == 0 && c.model.level == VF_MODEL_FIXED_SHAPE)
      code = cli_model_check_vstars(self, &c.model, &fig1b_vstar, 1);
    if (code != CLI_EXIT_OK) return code;
  }
  return CLI_EXIT_OK;
}

static int run_curves(const cli_command *self, const fig1b_options *o,
                      char paths[FIG1B_NCURVES][FIG1B_PATH_MAX]) {
  for (int i = 0; i < FIG1B_NCURVES; i++) {
    cli_run_config c;
    curve_config(o, i, &c);
    curve_path(paths[i], FIG1B_PATH_MAX, o->outdir, fig1b_shear[i]);
    int code = cli_run_write(self, &c, paths[i]);
    if (code != CLI_EXIT_OK) return code;
  }
  return CLI_EXIT_OK;
}

static int plot_curves(const cli_command *self, const fig1b_options *o,
                       char paths[FIG1B_NCURVES][FIG1B_PATH_MAX]) {
  char png[FIG1B_PATH_MAX], err[512];
  char xexpr[FIG1B_NCURVES][64], legend[FIG1B_NCURVES][64];
  cli_plot_series series[FIG1B_NCURVES];
  for (int i = 0; i < FIG1B_NCURVES; i++) {
    /* x = gamma_dot* t (column 1 times the shear), y = theta/pi (column 3) */
    snprintf(xexpr[i], sizeof xexpr[i], "($1*%.17g)", fig1b_shear[i]);
    snprintf(legend[i], sizeof legend[i], "γ̇* = %g", fig1b_shear[i]);
    series[i] = (cli_plot_series){paths[i], xexpr[i], "($3/pi)", legend[i]};
  }
  char title[200], level[64] = "";
  snprintf(png, sizeof png, "%s/fig1b.png", o->outdir);
  if (o->model.level != VF_MODEL_ELLIPSOID || o->model.friction != VF_FRICTION_KS)
    snprintf(level, sizeof level, ", model %s, friction %s",
             cli_model_names[o->model.level], cli_friction_names[o->model.friction]);
  snprintf(title, sizeof title, "Fig. 1b: V* = 0.78, η_{in}* = 1, "
           "η_{mb}* = 2.9, no noise (%s%s)",
           vf_ode_method_name((vf_ode_method)o->method), level);
  cli_plot_spec spec = {png, title, "γ̇* t", "θ / π", 900, 600};
  if (cli_plot_png(&spec, series, FIG1B_NCURVES, err, sizeof err) != 0) {
    cli_error(self, "plot: %s", err);
    return CLI_EXIT_NUMERIC;
  }
  return CLI_EXIT_OK;
}

int cli_cmd_fig1b(const cli_command *self, int argc, char **argv) {
  /* adaptive by default: at shear 3 the orbit passes within ~5e-7 of
   * alpha_D = 0, and fixed-step RK4 at h = 1e-3 (or 1e-5) crosses it
   * spuriously and resets; RK4 only agrees with the adaptive run for
   * h <~ 2e-6 (tests/cli/test_fig1b_methods.sh) */
  fig1b_options o = {.outdir = "results", .strain_end = 40.0, .strain_out = 0.02,
                     .dt = 1e-3, .method = VF_ODE_ADAPTIVE};
  vf_params_default(&o.model);
  char paths[FIG1B_NCURVES][FIG1B_PATH_MAX];
  cli_option opts[] = {
      {"outdir", 0, CLI_OPT_STRING, "DIR",
       "directory for fig1b_shear{1.8,3,10}.tsv, fig1b.png, fig1b.gp", 0, 0,
       0, NULL, &o.outdir, 0, 0, NULL, 0, NULL},
      {"strain-end", 0, CLI_OPT_DOUBLE, "X",
       "end of each run in strain units gamma_dot* t", 0, 1e3,
       CLI_LO_OPEN | CLI_HI_CLOSED, NULL, &o.strain_end, 0, 0, NULL, 0,
       "the figure shows 40; 1e3 takes seconds, longer runs are `vesflow "
       "run`'s"},
      {"strain-every", 0, CLI_OPT_DOUBLE, "DX",
       "output interval in strain units", 0, 0, CLI_LO_OPEN, NULL,
       &o.strain_out, 0, 0, NULL, 0, "at most 1e7 rows per run"},
      {"dt", 0, CLI_OPT_DOUBLE, "H", "integrator step in tau (first step "
       "for adaptive)", 0, 0, CLI_LO_OPEN, NULL, &o.dt, 0, 0, NULL, 0,
       "rk4: a run needs strain / (shear --dt) steps, at most the run's "
       "work limit"},
      {"method", 0, CLI_OPT_CHOICE, "M", "adaptive (GSL rk8pd, rtol 1e-10) "
       "or rk4 (the paper's; not converged at shear 3 for --dt > 2e-6)", 0,
       0, 0, fig1b_methods, &o.method, 0, 0, NULL, 0, NULL},
      CLI_OPTIONS_MODEL(&o.model),
  };
  int r = cli_parse(self, opts, sizeof opts / sizeof opts[0], argc, argv);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  if (strlen(o.outdir) + 64 > FIG1B_PATH_MAX) {
    cli_error(self, "--outdir: path too long");
    return CLI_EXIT_USAGE;
  }
  int code = check_curves(self, &o);
  if (code == CLI_EXIT_OK) code = ensure_dir(self, o.outdir);
  if (code == CLI_EXIT_OK) code = run_curves(self, &o, paths);
  if (code == CLI_EXIT_OK) code = plot_curves(self, &o, paths);
  return code;
}
