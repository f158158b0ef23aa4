/* src/cli/cmd_phase_diagram.h -- private to `vesflow phase-diagram`: its
 * options and the drawing of its table (cmd_phase_diagram_plot.c). */
#ifndef VESFLOW_CMD_PHASE_DIAGRAM_H
#define VESFLOW_CMD_PHASE_DIAGRAM_H

#include <stddef.h>

#include "cli.h"
#include "cli_figtable.h"
#include "vesflow/figures.h"

#define PD_MAX_VSTAR 8
#define PD_MAX_OBS 16

typedef struct {
  const char *vstar_text, *prefix, *data_dir;
  double visc_range[2], shear_range[2]; /* as given (cli_parse) */
  int visc_given, shear_given;
  int plane, f3, bisection, alpha_reset_given;
  vf_params model; /* --model, --friction, --alpha-fixed (cli_model.h) */
  double eta_in, eta_mb, alpha_reset;
  long n_visc, scan_shear, refine, threads;
  double vstar[PD_MAX_VSTAR];
  size_t nv;
  char *obs_path;                      /* the observations' file or NULL */
  cli_fig_observation obs[PD_MAX_OBS]; /* eta-in plane only */
  size_t nobs;
  vf_pd_params pd;
} pd_options;

/* Line number of the observation rows the command appends to the table. */
#define PD_LINE_OBSERVED 6

/* Draw table t (written to tsv) into png (+ .gp).  CLI_EXIT_OK or
 * CLI_EXIT_NUMERIC with a message. */
int pd_plot(const cli_command *cmd, const pd_options *o, const vf_fig_table *t,
            const char *tsv, const char *png);

#endif
