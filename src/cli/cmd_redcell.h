/* src/cli/cmd_redcell.h -- pieces of `vesflow redcell` shared by its files:
 * a published table of data/ read by column names, and the table writers. */
#ifndef VESFLOW_CLI_CMD_REDCELL_H
#define VESFLOW_CLI_CMD_REDCELL_H

#include <stddef.h>

#include "cli.h"
#include "cli_tsv.h"
#include "vesflow/model.h"

#define RC_MAX_ROWS 64
#define RC_MAX_COLS 16
#define RC_CELL 256
#define RC_NOTE 1024

/* One data/ table (data/README.md format): the "# columns:" names, the cells
 * as text, and the '#' lines joined (for notes stated only in the header). */
typedef struct {
  size_t nrows, ncols;
  char names[RC_MAX_COLS][RC_CELL];
  char cells[RC_MAX_ROWS][RC_MAX_COLS][RC_CELL];
  char header[RC_NOTE];
  char path[4096];
} rc_data;

/* Find `name` in the data folder (--data DIR or the default places,
 * cli_figtable.h) and read it.  0, or -1 with the reason in err. */
int rc_data_load(const char *dir, const char *name, rc_data *d, char *err, size_t len);

/* Column index of `name`, or -1. */
int rc_data_col(const rc_data *d, const char *name);

/* Cell (row, column name) as a finite number: 0, or -1 (absent, "-", not a
 * number). */
int rc_data_num(const rc_data *d, size_t row, const char *name, double *v);

/* Options of `vesflow redcell`. */
typedef struct {
  int table;          /* index into rc_table_names */
  double vstar;       /* the arc's V* */
  double volume;      /* um^3 the arc is scaled to */
  long points;        /* rows of the arc */
  double eta_mb;      /* eta_mb* of the arc and Table 1 thresholds */
  int f3;             /* vf_f3_reading */
  double eta_out_cp, eta_in_cp; /* Tran-Son-Tay viscosities, cP */
  const char *data_dir;
  const char *output;
} rc_options;

/* The tables: the Keller-Skalak arc, Table 1 and the Tran-Son-Tay overlays.
 * Each returns a CLI exit code and writes to w (opened by the caller). */
int rc_write_arc(const cli_command *cmd, cli_tsv *w, const rc_options *o);
int rc_write_table1(const cli_command *cmd, cli_tsv *w, const rc_options *o,
                    const rc_data *rows, const rc_data *thresholds);
int rc_write_tst(const cli_command *cmd, cli_tsv *w, const rc_options *o,
                 const rc_data *d, int young);

#endif
