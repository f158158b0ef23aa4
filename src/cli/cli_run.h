/* src/cli/cli_run.h -- one trajectory written as a table; shared by
 * `vesflow run` and the commands that are made of several runs (fig1b), so
 * that their tables are byte-identical to the equivalent `vesflow run`. */
#ifndef VESFLOW_CLI_RUN_H
#define VESFLOW_CLI_RUN_H

#include "cli.h"
#include "vesflow/dynamics.h"
#include "vesflow/model.h"

typedef struct {
  vf_params model;   /* V*, viscosities, shear, kT, f3 */
  vf_dyn_params dyn; /* method, step, tolerances, t_end, dt_out, seed */
  double alpha0;     /* initial alpha_D, used if alpha0_given */
  int alpha0_given;  /* 0: start from the prolate rest shape */
  double theta0;     /* initial theta (radians) */
} cli_run_config;

/* Default theta0: pi/4, the inclination of the spherical limit (the angle
 * the reset rule of docs/model.md section 5 restarts from). */
#define CLI_RUN_THETA0_DEFAULT 0.78539816339744830962

/* Defaults of `vesflow run` (documented in its --help). */
void cli_run_config_default(cli_run_config *c);

/* Every check of cli_run_write that needs no shape table (option
 * combinations, the work estimated against dyn.ode.max_steps, the
 * library's parameter checks): CLI_EXIT_OK or CLI_EXIT_USAGE (one line
 * printed).  For commands made of several runs, to refuse bad input before
 * anything is written. */
int cli_run_check(const cli_command *cmd, const cli_run_config *c);

/* Build the model, integrate, write the table to path (NULL or "-":
 * stdout).  Returns a CLI exit status: CLI_EXIT_OK; CLI_EXIT_USAGE for
 * input the library rejects (e.g. --alpha0 beyond alpha_max), a run that
 * would exceed the step cap or 1e7 rows, --kT > 0 without heun, or an
 * unwritable path, nothing written; CLI_EXIT_NUMERIC when the integration
 * fails (message with vf_strerror and the last good point; the rows up to
 * there are kept, followed by a "# error:" line). */
int cli_run_write(const cli_command *cmd, const cli_run_config *c,
                  const char *path);

#endif
