/* src/cli/cli_opts.c -- option parsing and validation shared by all commands
 * (see cli.h).  Every error is one line on stderr naming the option. */
#include "cli.h"

#include <errno.h>
#include <float.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* getopt_long needs a table; commands have far fewer options than this. */
#define CLI_MAX_OPTIONS 64

void cli_error(const cli_command *cmd, const char *fmt, ...) {
  va_list ap;
  fprintf(stderr, "vesflow %s: ", cmd ? cmd->name : "");
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
}

/* A bound as the user would type it: "%g" without the exponent's "+" and
 * leading zeros (1e6, 2.5e-5, not 1e+06, 2.5e-05). */
static void format_bound(char *buf, size_t len, double v, int is_long) {
  char raw[40], *e;
  if (is_long) {
    snprintf(buf, len, "%ld", (long)v);
    return;
  }
  snprintf(raw, sizeof raw, "%g", v);
  e = strchr(raw, 'e');
  if (!e) {
    snprintf(buf, len, "%s", raw);
    return;
  }
  *e = '\0';
  const char *exp = e + 1;
  int neg = *exp == '-';
  if (*exp == '+' || *exp == '-') exp++;
  while (*exp == '0' && exp[1]) exp++;
  snprintf(buf, len, "%se%s%s", raw, neg ? "-" : "", exp);
}

const char *cli_range_text(const cli_option *opt, char *buf, size_t len) {
  char lo[48], hi[48];
  unsigned b = opt->bounds;
  int is_long = opt->kind == CLI_OPT_LONG;
  int has_lo = (b & (CLI_LO_CLOSED | CLI_LO_OPEN)) != 0;
  int has_hi = (b & (CLI_HI_CLOSED | CLI_HI_OPEN)) != 0;
  format_bound(lo, sizeof lo, opt->lo, is_long);
  format_bound(hi, sizeof hi, opt->hi, is_long);
  if (has_lo && has_hi)
    snprintf(buf, len, "%s%s, %s%s", (b & CLI_LO_OPEN) ? "(" : "[", lo, hi,
             (b & CLI_HI_OPEN) ? ")" : "]");
  else if (has_lo && is_long)
    snprintf(buf, len, "%s %s", (b & CLI_LO_OPEN) ? ">" : ">=", lo);
  else if (has_lo)
    snprintf(buf, len, "%s%s, inf)", (b & CLI_LO_OPEN) ? "(" : "[", lo);
  else if (has_hi && is_long)
    snprintf(buf, len, "%s %s", (b & CLI_HI_OPEN) ? "<" : "<=", hi);
  else if (has_hi)
    snprintf(buf, len, "(-inf, %s%s", hi, (b & CLI_HI_OPEN) ? ")" : "]");
  else
    snprintf(buf, len, "any finite value");
  return buf;
}

static int in_range(const cli_option *opt, double v) {
  unsigned b = opt->bounds;
  if ((b & CLI_LO_CLOSED) && !(v >= opt->lo)) return 0;
  if ((b & CLI_LO_OPEN) && !(v > opt->lo)) return 0;
  if ((b & CLI_HI_CLOSED) && !(v <= opt->hi)) return 0;
  if ((b & CLI_HI_OPEN) && !(v < opt->hi)) return 0;
  return 1;
}

/* The smallest magnitude a nonzero value may have: the option's floor, at
 * least the smallest normal double (subnormals carry fewer than 53 bits and
 * no option is meaningful there). */
static double floor_of(const cli_option *opt) {
  return opt->floor > DBL_MIN ? opt->floor : DBL_MIN;
}

/* v with the fewest digits (15..17) that read back to the same double. */
static const char *shortest(char *buf, size_t len, double v) {
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, len, "%.*g", digits, v);
    if (strtod(buf, NULL) == v) break;
  }
  return buf;
}

/* The check of cli_check_value; text: the value as typed (NULL: v). */
static int check_value(const cli_command *cmd, const cli_option *opt,
                       const char *name, double v, const char *text) {
  char range[128], fl[48], opt_name[80], num[40];
  if (!text) text = shortest(num, sizeof num, v);
  if (!name) {
    snprintf(opt_name, sizeof opt_name, "--%s", opt->name);
    name = opt_name;
  }
  const char *why_open = opt->why ? " (" : "", *why = opt->why ? opt->why : "",
             *why_close = opt->why ? ")" : "";
  if (!in_range(opt, v)) {
    unsigned b = opt->bounds;
    int two_sided = (b & (CLI_LO_CLOSED | CLI_LO_OPEN)) &&
                    (b & (CLI_HI_CLOSED | CLI_HI_OPEN));
    /* one-sided integer ranges read ">= 2"; everything else is an interval */
    int interval = two_sided || opt->kind != CLI_OPT_LONG;
    cli_error(cmd, "%s must be %s%s, got %s%s%s%s", name,
              interval ? "in " : "", cli_range_text(opt, range, sizeof range),
              text, why_open, why, why_close);
    return CLI_PARSE_ERROR;
  }
  if (opt->kind != CLI_OPT_LONG && v != 0 && fabs(v) < floor_of(opt)) {
    format_bound(fl, sizeof fl, floor_of(opt), 0);
    if (opt->floor > DBL_MIN)
      cli_error(cmd, "%s must be %sat least %s in magnitude, got %s%s%s%s",
                name, in_range(opt, 0.0) ? "0 or " : "", fl, text, why_open,
                why, why_close);
    else
      cli_error(cmd, "%s: %s is subnormal (nonzero, below the smallest "
                     "normal double %.17g); give 0 or a normal number",
                name, text, DBL_MIN);
    return CLI_PARSE_ERROR;
  }
  return CLI_PARSE_OK;
}

int cli_check_value(const cli_command *cmd, const cli_option *opt,
                    const char *name, double v) {
  return check_value(cmd, opt, name, v, NULL);
}

/* One number of an option's value (the whole value, or an element of
 * A:B[:N]) read by strtod up to one of the characters in `stops` (or the
 * end).  Rejects empty text, garbage, nan/inf and overflow (NULL, nothing
 * printed); an underflow is passed on to the floor check, which names the
 * right reason.  Returns the character after the number. */
static const char *read_number(const char *text, const char *stops, double *v) {
  char *end = NULL;
  errno = 0;
  *v = strtod(text, &end);
  int overflow = errno == ERANGE && fabs(*v) > 1.0;
  if (end == text || (*end != '\0' && !strchr(stops, *end)) || overflow ||
      !isfinite(*v))
    return NULL;
  /* strtod flushes some underflows to 0: refuse them as subnormal too */
  if (*v == 0 && errno == ERANGE) *v = DBL_TRUE_MIN;
  return end;
}

static int convert_double(const cli_command *cmd, cli_option *opt,
                          const char *text) {
  double v;
  if (!read_number(text, "", &v)) {
    cli_error(cmd, "--%s expects a finite number, got '%s'", opt->name, text);
    return CLI_PARSE_ERROR;
  }
  if (check_value(cmd, opt, NULL, v, text) != CLI_PARSE_OK) return CLI_PARSE_ERROR;
  *(double *)opt->target = v;
  return CLI_PARSE_OK;
}

/* Syntax of a list value: "A:B" or "A:B:N" into a, b (and n). */
static int read_list(const char *text, int grid, double *a, double *b,
                     long *n) {
  const char *p = read_number(text, ":", a);
  if (!p || *p != ':') return -1;
  p = read_number(p + 1, grid ? ":" : "", b);
  if (!p) return -1;
  if (!grid) return 0;
  if (*p != ':') return -1;
  char *end = NULL;
  errno = 0;
  *n = strtol(p + 1, &end, 10);
  return end == p + 1 || *end != '\0' || errno == ERANGE ? -1 : 0;
}

/* "A:B" (span) or "A:B:N" (grid): every element read and range-checked. */
static int convert_list(const cli_command *cmd, cli_option *opt,
                        const char *text) {
  double a, b;
  long n = 2;
  int grid = opt->kind == CLI_OPT_GRID;
  if (read_list(text, grid, &a, &b, &n) != 0) {
    cli_error(cmd, "--%s expects %s, got '%s'", opt->name,
              grid ? "A:B:N (two finite numbers and an integer)"
                   : "A:B (two finite numbers)", text);
    return CLI_PARSE_ERROR;
  }
  char each[80];
  snprintf(each, sizeof each, "--%s: each value", opt->name);
  if (check_value(cmd, opt, each, a, NULL) != CLI_PARSE_OK ||
      check_value(cmd, opt, each, b, NULL) != CLI_PARSE_OK)
    return CLI_PARSE_ERROR;
  if (grid && (n < 1 || n > CLI_GRID_MAX)) {
    cli_error(cmd, "--%s: N must be in [1, %d], got %ld", opt->name,
              CLI_GRID_MAX, n);
    return CLI_PARSE_ERROR;
  }
  if (grid ? (b < a || (n == 1 && b != a)) : !(a < b)) {
    cli_error(cmd, "--%s needs %s, got '%s'", opt->name,
              grid ? "A <= B (and A = B for N = 1)" : "A < B", text);
    return CLI_PARSE_ERROR;
  }
  if (grid) {
    *(cli_grid *)opt->target = (cli_grid){a, b, n};
  } else {
    ((double *)opt->target)[0] = a;
    ((double *)opt->target)[1] = b;
  }
  return CLI_PARSE_OK;
}

static int convert_long(const cli_command *cmd, cli_option *opt,
                        const char *text) {
  char *end = NULL;
  long v;
  errno = 0;
  v = strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno == ERANGE) {
    cli_error(cmd, "--%s expects an integer, got '%s'", opt->name, text);
    return CLI_PARSE_ERROR;
  }
  if (check_value(cmd, opt, NULL, (double)v, text) != CLI_PARSE_OK)
    return CLI_PARSE_ERROR;
  *(long *)opt->target = v;
  return CLI_PARSE_OK;
}

static void choice_list(const cli_option *opt, char *buf, size_t len) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; opt->choices[i] && used < len; i++)
    used += (size_t)snprintf(buf + used, len - used, "%s%s", i ? "|" : "",
                             opt->choices[i]);
}

static int convert_choice(const cli_command *cmd, cli_option *opt,
                          const char *text) {
  char list[256];
  for (int i = 0; opt->choices[i]; i++) {
    if (strcmp(opt->choices[i], text) == 0) {
      *(int *)opt->target = i;
      return CLI_PARSE_OK;
    }
  }
  choice_list(opt, list, sizeof list);
  cli_error(cmd, "--%s must be one of %s, got '%s'", opt->name, list, text);
  return CLI_PARSE_ERROR;
}

static int convert_value(const cli_command *cmd, cli_option *opt,
                         const char *text) {
  switch (opt->kind) {
  case CLI_OPT_DOUBLE: return convert_double(cmd, opt, text);
  case CLI_OPT_LONG: return convert_long(cmd, opt, text);
  case CLI_OPT_CHOICE: return convert_choice(cmd, opt, text);
  case CLI_OPT_SPAN:
  case CLI_OPT_GRID: return convert_list(cmd, opt, text);
  case CLI_OPT_STRING:
    if (text[0] == '\0') {
      cli_error(cmd, "--%s expects a non-empty value", opt->name);
      return CLI_PARSE_ERROR;
    }
    *(const char **)opt->target = text;
    return CLI_PARSE_OK;
  case CLI_OPT_FLAG: *(int *)opt->target = 1; return CLI_PARSE_OK;
  }
  return CLI_PARSE_ERROR;
}

cli_option *cli_find_option(cli_option *opts, size_t n, const char *name) {
  for (size_t i = 0; i < n; i++)
    if (strcmp(opts[i].name, name) == 0) return &opts[i];
  return NULL;
}

/* getopt_long's val for option i: its short letter if any, else 256 + i,
 * which cannot collide with a character. */
static int option_val(const cli_option *opts, size_t i) {
  return opts[i].short_name ? (unsigned char)opts[i].short_name
                            : 256 + (int)i;
}

static int index_of_val(const cli_option *opts, size_t n, int val) {
  for (size_t i = 0; i < n; i++)
    if (option_val(opts, i) == val) return (int)i;
  return -1;
}

/* Build the getopt tables.  The short string starts with ':' so that a
 * missing value is reported as ':' rather than '?'. */
static void build_tables(const cli_option *opts, size_t n,
                         struct option *lopts, char *shorts) {
  size_t k = 0;
  shorts[k++] = ':';
  shorts[k++] = 'h';
  for (size_t i = 0; i < n; i++) {
    int has_arg = opts[i].kind == CLI_OPT_FLAG ? no_argument
                                               : required_argument;
    lopts[i] = (struct option){opts[i].name, has_arg, NULL, option_val(opts, i)};
    if (opts[i].short_name) {
      shorts[k++] = opts[i].short_name;
      if (has_arg == required_argument) shorts[k++] = ':';
    }
  }
  lopts[n] = (struct option){"help", no_argument, NULL, 'h'};
  lopts[n + 1] = (struct option){NULL, 0, NULL, 0};
  shorts[k] = '\0';
}

/* Name of the option argv[optind - 1] as the user wrote it, for messages. */
static const char *offending_word(int argc, char **argv) {
  int i = optind - 1;
  if (i >= 1 && i < argc) return argv[i];
  return "?";
}

static int check_required(const cli_command *cmd, const cli_option *opts,
                          size_t n) {
  for (size_t i = 0; i < n; i++) {
    if (opts[i].required && !opts[i].given) {
      cli_error(cmd, "--%s is required (see 'vesflow %s --help')",
                opts[i].name, cmd->name);
      return CLI_PARSE_ERROR;
    }
  }
  return CLI_PARSE_OK;
}

int cli_parse(const cli_command *cmd, cli_option *opts, size_t n, int argc,
              char **argv) {
  struct option lopts[CLI_MAX_OPTIONS + 2];
  char shorts[2 * CLI_MAX_OPTIONS + 3];
  int c;
  if (n > CLI_MAX_OPTIONS) {
    cli_error(cmd, "internal error: too many options");
    return CLI_PARSE_ERROR;
  }
  build_tables(opts, n, lopts, shorts);
  opterr = 0; /* we print our own one-line messages */
  optind = 1;
  while ((c = getopt_long(argc, argv, shorts, lopts, NULL)) != -1) {
    if (c == 'h') {
      cli_print_help(cmd, opts, n);
      return CLI_PARSE_HELP;
    }
    if (c == ':') {
      cli_error(cmd, "option '%s' needs a value", offending_word(argc, argv));
      return CLI_PARSE_ERROR;
    }
    int i = index_of_val(opts, n, c);
    if (c == '?' || i < 0) {
      if (optopt > 0 && optopt < 256)
        cli_error(cmd, "unknown option '-%c' (see 'vesflow %s --help')",
                  optopt, cmd->name);
      else
        cli_error(cmd, "unknown option '%s' (see 'vesflow %s --help')",
                  offending_word(argc, argv), cmd->name);
      return CLI_PARSE_ERROR;
    }
    /* a repeated option is refused, not silently overridden: which value
     * was meant cannot be known (README, "Exit status") */
    if (opts[i].given) {
      cli_error(cmd, "--%s given more than once", opts[i].name);
      return CLI_PARSE_ERROR;
    }
    if (convert_value(cmd, &opts[i], optarg ? optarg : "") != CLI_PARSE_OK)
      return CLI_PARSE_ERROR;
    opts[i].given = 1;
  }
  if (optind < argc) {
    cli_error(cmd, "unexpected argument '%s' (see 'vesflow %s --help')",
              argv[optind], cmd->name);
    return CLI_PARSE_ERROR;
  }
  return check_required(cmd, opts, n);
}

/* The default shown by --help: the target's value before parsing. */
static void print_default(const cli_option *opt) {
  char num[40];
  if (opt->required || opt->kind == CLI_OPT_FLAG) return;
  if (opt->default_text) {
    if (opt->default_text[0]) printf("; default %s", opt->default_text);
    return;
  }
  switch (opt->kind) {
  case CLI_OPT_DOUBLE:
    snprintf(num, sizeof num, "%.10g", *(const double *)opt->target);
    printf("; default %s", num);
    break;
  case CLI_OPT_LONG: printf("; default %ld", *(const long *)opt->target); break;
  case CLI_OPT_CHOICE:
    printf("; default %s", opt->choices[*(const int *)opt->target]);
    break;
  case CLI_OPT_STRING:
    if (*(const char *const *)opt->target)
      printf("; default %s", *(const char *const *)opt->target);
    break;
  case CLI_OPT_SPAN: {
    const double *ab = opt->target;
    printf("; default %.10g:%.10g", ab[0], ab[1]);
    break;
  }
  default: break;
  }
}

static int has_range(const cli_option *opt) {
  return opt->kind == CLI_OPT_DOUBLE || opt->kind == CLI_OPT_LONG ||
         opt->kind == CLI_OPT_SPAN || opt->kind == CLI_OPT_GRID;
}

/* "; range [0, 1e6]" (each element for A:B, A:B:N), the floor and why. */
static void print_range(const cli_option *opt) {
  char range[128], fl[48];
  if (!has_range(opt)) return;
  int list = opt->kind == CLI_OPT_SPAN || opt->kind == CLI_OPT_GRID;
  if (opt->bounds || list)
    printf("; %s %s", list ? "each value in" : "range",
           cli_range_text(opt, range, sizeof range));
  if (opt->kind != CLI_OPT_LONG && opt->floor > DBL_MIN) {
    format_bound(fl, sizeof fl, opt->floor, 0);
    printf(", nonzero values >= %s in magnitude", fl);
  }
  if (opt->why) printf(" (%s)", opt->why);
}

static void print_option(const cli_option *opt) {
  char left[64];
  char alias[8] = "    ";
  if (opt->short_name) snprintf(alias, sizeof alias, "-%c, ", opt->short_name);
  if (opt->kind == CLI_OPT_FLAG) snprintf(left, sizeof left, "--%s", opt->name);
  else snprintf(left, sizeof left, "--%s %s", opt->name, opt->metavar);
  printf("  %s%-22s %s", alias, left, opt->help);
  print_default(opt);
  print_range(opt);
  if (opt->required) printf(" (required)");
  printf("\n");
}

/* The library's limits, the same in every command's help (the values of
 * the shared option entries of cli.h come from the same constants). */
static void print_model_ranges(void) {
  char vlo[48], vhi[48], eta[48], shear[48], kt[48];
  format_bound(vlo, sizeof vlo, VF_VSTAR_MIN, 0);
  format_bound(vhi, sizeof vhi, VF_VSTAR_MAX, 0);
  format_bound(eta, sizeof eta, VF_ETA_MAX, 0);
  format_bound(shear, sizeof shear, VF_SHEAR_MAX, 0);
  format_bound(kt, sizeof kt, VF_KT_MAX, 0);
  printf("\nmodel ranges (the library's): V* in [%s, %s] (shape_table.h); eta_in*, "
         "eta_mb* in [0, %s],\nshear gamma_dot* in [0, %s], kT in [0, %s] (model.h); "
         "units: time tau = eta0 R_S^3/kappa,\nangles in radians, alpha_D, V*, "
         "viscosities (/ eta0) and gamma_dot* dimensionless\n", vlo, vhi, eta, shear, kt);
}

void cli_print_help(const cli_command *cmd, const cli_option *opts, size_t n) {
  printf("usage: vesflow %s %s\n\n%s\n\noptions:\n", cmd->name, cmd->synopsis,
         cmd->summary);
  for (size_t i = 0; i < n; i++) print_option(&opts[i]);
  printf("  -h, --help                 print this help and exit\n");
  if (cmd->details) printf("\n%s", cmd->details);
  print_model_ranges();
  printf("\nexit status: 0 success, 1 numerical failure (partial output kept),"
         " 2 bad input (nothing written)\n");
}
