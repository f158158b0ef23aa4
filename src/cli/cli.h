/* src/cli/cli.h -- the layer shared by every `vesflow <command>`.
 *
 * The executable contains no numerics: a command parses and validates its
 * options (this header), calls the vf_ library, and writes tables
 * (cli_tsv.h) and plots (cli_plot.h).
 *
 * Adding a command = one file src/cli/cmd_<name>.c defining
 *     int cli_cmd_<name>(const cli_command *self, int argc, char **argv);
 * plus one entry in the table of src/cli/main.c.
 *
 * Exit status of every command (also documented in `vesflow --help`):
 *   0  success (including --help)
 *   1  numerical failure in the library: the message names vf_strerror and
 *      the last good point; what was computed up to there is kept
 *   2  bad input (unknown option, missing or non-numeric value, value out of
 *      range, unwritable output path); nothing is written.
 *
 * Option tables.  A command describes its options as an array of
 * cli_option (a local variable of the command, so nothing here is global
 * state); cli_parse() builds the getopt_long table from it, converts and
 * range-checks every value, reports the first error as one line naming the
 * option and its allowed range, and generates --help from the same array:
 * the range printed by --help is the range enforced, element by element for
 * the list options (A:B, A:B:N).  The options shared by several commands
 * (CLI_OPTION_VSTAR, _ETA_IN, _ETA_MB, _SHEAR, _KT below) take their limits
 * from the library's (shape_table.h, model.h), so every command states and
 * enforces the same ranges with the same defaults. */
#ifndef VESFLOW_CLI_H
#define VESFLOW_CLI_H

#include <stddef.h>

#include "vesflow/model.h"       /* VF_ETA_MAX, VF_SHEAR_MAX, VF_KT_MAX */
#include "vesflow/shape_table.h" /* VF_VSTAR_MIN, VF_VSTAR_MAX */

enum {
  CLI_EXIT_OK = 0,
  CLI_EXIT_NUMERIC = 1, /* library reported a numerical failure */
  CLI_EXIT_USAGE = 2    /* bad command-line input */
};

typedef struct cli_command cli_command;
typedef int (*cli_command_fn)(const cli_command *self, int argc, char **argv);

/* One entry of the command table (main.c). */
struct cli_command {
  const char *name;     /* "run" */
  const char *summary;  /* one line for `vesflow --help` */
  const char *synopsis; /* usage line after "vesflow <name> " */
  const char *details;  /* free text printed after the option list, or NULL */
  cli_command_fn fn;
};

/* Kinds of option value. */
typedef enum {
  CLI_OPT_DOUBLE, /* target: double*; range lo/hi with `bounds` */
  CLI_OPT_LONG,   /* target: long*;   range lo/hi with `bounds` (inclusive) */
  CLI_OPT_CHOICE, /* target: int*, index into `choices` (NULL-terminated) */
  CLI_OPT_STRING, /* target: const char** (points into argv) */
  CLI_OPT_FLAG,   /* target: int*, set to 1; takes no value */
  CLI_OPT_SPAN,   /* "A:B", A < B; target: double[2]; range lo/hi with
                     `bounds` and `floor` apply to both ends */
  CLI_OPT_GRID    /* "A:B:N", A <= B, N in [1, CLI_GRID_MAX] (N = 1 needs
                     A = B); target: cli_grid*; range as CLI_OPT_SPAN */
} cli_opt_kind;

/* Value of a CLI_OPT_GRID option: n points from a to b. */
typedef struct {
  double a, b;
  long n;
} cli_grid;
#define CLI_GRID_MAX 100000

/* Range bounds of a DOUBLE / LONG option (bitwise or). */
enum {
  CLI_LO_CLOSED = 1, /* value >= lo */
  CLI_LO_OPEN = 2,   /* value >  lo */
  CLI_HI_CLOSED = 4, /* value <= hi */
  CLI_HI_OPEN = 8    /* value <  hi */
};

typedef struct {
  const char *name;    /* long name without "--", e.g. "vstar" */
  char short_name;     /* single-letter alias ('o'), or 0 */
  cli_opt_kind kind;
  const char *metavar; /* "V", "FILE", ...; ignored for flags */
  const char *help;    /* one line, including the default if any */
  double lo, hi;       /* range, used with `bounds` */
  unsigned bounds;     /* 0 = any finite value */
  const char *const *choices; /* CHOICE only */
  void *target;        /* where the converted value goes */
  int required;        /* 1: cli_parse fails if the option is absent */
  int given;           /* output: set to 1 by cli_parse when present */
  const char *default_text; /* --help: NULL prints the target's value
                               before parsing (the default), "" nothing,
                               else this text */
  double floor;        /* DOUBLE, SPAN, GRID: a nonzero value must have
                          magnitude >= floor (0: the smallest normal double,
                          so that subnormal input is always refused) */
  const char *why;     /* why the range is limited (printed by --help and
                          with a range error), or NULL */
} cli_option;

/* The --vstar entry of an option table (required; target a double*): the
 * library's range [VF_VSTAR_MIN, VF_VSTAR_MAX], so --help and the error
 * message state the same limits that vf_params_check enforces. */
#define CLI_OPTION_VSTAR(target)                                                        \
  {"vstar", 0, CLI_OPT_DOUBLE, "V", "reduced volume V*", VF_VSTAR_MIN, VF_VSTAR_MAX, \
   CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, (target), 1, 0, NULL, 0,                     \
   "the range of the shape table, shape_table.h"}

/* "0.5, 0.995": the library's V* range as text, for help strings. */
#define CLI_STR2(x) #x
#define CLI_STR(x) CLI_STR2(x)
#define CLI_VSTAR_RANGE_TEXT CLI_STR(VF_VSTAR_MIN) ", " CLI_STR(VF_VSTAR_MAX)

/* The viscosity entries (target a double*, default the target's value:
 * vf_params_default's eta_in* = 1, eta_mb* = 0) and their range
 * [0, VF_ETA_MAX] of vf_params_check. */
#define CLI_WHY_MODEL "the range the model accepts, vf_params_check in model.h"
#define CLI_OPTION_ETA_IN(target, help)                                                  \
  {"eta-in", 0, CLI_OPT_DOUBLE, "X", help, 0, VF_ETA_MAX,                               \
   CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, (target), 0, 0, NULL, 0, CLI_WHY_MODEL}
#define CLI_OPTION_ETA_MB(target, help)                                                  \
  {"eta-mb", 0, CLI_OPT_DOUBLE, "Y", help, 0, VF_ETA_MAX,                               \
   CLI_LO_CLOSED | CLI_HI_CLOSED, NULL, (target), 0, 0, NULL, 0, CLI_WHY_MODEL}
/* The --shear entry: [0, VF_SHEAR_MAX] or (lo_open: 0 excluded, for the
 * commands that need a flow) (0, VF_SHEAR_MAX]. */
#define CLI_OPTION_SHEAR(target, help, lo_open, required)                                \
  {"shear", 0, CLI_OPT_DOUBLE, "G", help, 0, VF_SHEAR_MAX,                              \
   ((lo_open) ? CLI_LO_OPEN : CLI_LO_CLOSED) | CLI_HI_CLOSED, NULL, (target), (required), \
   0, NULL, 0, CLI_WHY_MODEL}
#define CLI_OPTION_KT(target, help)                                                      \
  {"kT", 0, CLI_OPT_DOUBLE, "K", help, 0, VF_KT_MAX, CLI_LO_CLOSED | CLI_HI_CLOSED,     \
   NULL, (target), 0, 0, NULL, 0, CLI_WHY_MODEL}

/* The --threads entry (target a long*, default the target's value, 0):
 * OpenMP threads of the commands whose output does not depend on them. */
#define CLI_OPTION_THREADS(target)                                                       \
  {"threads", 0, CLI_OPT_LONG, "N", "OpenMP threads (0 = the OpenMP default: all "     \
   "cores); the output does not depend on it", 0, 1024, CLI_LO_CLOSED | CLI_HI_CLOSED, \
   NULL, (target), 0, 0, NULL, 0, NULL}

/* The --f3 entry (target an int*, index into cli_f3_names of cli_model.h:
 * 0 deviatoric, 1 full, i.e. a vf_f3_reading). */
#define CLI_OPTION_F3(target)                                                            \
  {"f3", 0, CLI_OPT_CHOICE, "R", "membrane-dissipation reading of f3: deviatoric or full", \
   0, 0, 0, cli_f3_names, (target), 0, 0, NULL, 0, NULL}

/* The --reset-rule entry (target an int*, index into cli_reset_rule_names
 * of cli_model.h: 0 nearest, 1 paper; cli_reset_rule_value maps it to
 * dynamics.h's vf_reset_rule). */
#define CLI_OPTION_RESET_RULE(target, what)                                              \
  {"reset-rule", 0, CLI_OPT_CHOICE, "R", what " (dynamics.h): nearest pi/4 + k pi "      \
   "(the exact flow's limit) or paper (the paper's upward jump)",                        \
   0, 0, 0, cli_reset_rule_names, (target), 0, 0, NULL, 0, NULL}

/* Result of cli_parse. */
enum {
  CLI_PARSE_OK = 0,   /* run the command */
  CLI_PARSE_HELP = 1, /* --help was printed; exit CLI_EXIT_OK */
  CLI_PARSE_ERROR = 2 /* one-line message printed; exit CLI_EXIT_USAGE */
};

/* Parse argv[1..argc-1] (argv[0] is the command name) against `opts`
 * (n entries).  --help / -h is always accepted.  Positional arguments are
 * rejected.  On success every given option's target holds its validated
 * value and `given` is set; targets of absent options are left untouched
 * (so they hold the caller's defaults). */
int cli_parse(const cli_command *cmd, cli_option *opts, size_t n, int argc,
              char **argv);

/* Print the generated help of a command to stdout. */
void cli_print_help(const cli_command *cmd, const cli_option *opts, size_t n);

/* Print "vesflow <cmd>: <message>" as one line to stderr. */
void cli_error(const cli_command *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Format the allowed range of an option ("(0, 1)", "[0, inf)", ">= 2") into
 * buf; returns buf. */
const char *cli_range_text(const cli_option *opt, char *buf, size_t len);

/* Check a value computed from options (a grid point, the --from of the
 * varied parameter) against the range and floor of table entry opt, exactly
 * as cli_parse checks a typed value; on failure print one line naming
 * `name` (e.g. "--x-range", NULL: the option's own) with the range.
 * Returns CLI_PARSE_OK or CLI_PARSE_ERROR. */
int cli_check_value(const cli_command *cmd, const cli_option *opt,
                    const char *name, double v);

/* Look up an option of the table by long name (NULL if absent). */
cli_option *cli_find_option(cli_option *opts, size_t n, const char *name);

/* Commands (one file each). */
int cli_cmd_shape(const cli_command *self, int argc, char **argv);
int cli_cmd_run(const cli_command *self, int argc, char **argv);
int cli_cmd_compare(const cli_command *self, int argc, char **argv);
int cli_cmd_fig1b(const cli_command *self, int argc, char **argv);
int cli_cmd_fixed_points(const cli_command *self, int argc, char **argv);
int cli_cmd_continue(const cli_command *self, int argc, char **argv);
int cli_cmd_boundary(const cli_command *self, int argc, char **argv);
int cli_cmd_sweep(const cli_command *self, int argc, char **argv);
int cli_cmd_phase_diagram(const cli_command *self, int argc, char **argv);
int cli_cmd_paper(const cli_command *self, int argc, char **argv);
int cli_cmd_plot(const cli_command *self, int argc, char **argv);
int cli_cmd_tsline(const cli_command *self, int argc, char **argv);
int cli_cmd_cycles(const cli_command *self, int argc, char **argv);
int cli_cmd_redcell(const cli_command *self, int argc, char **argv);

#endif
