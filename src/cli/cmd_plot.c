/* src/cli/cmd_plot.c -- `vesflow plot FILE.tsv [-o FILE.png]`: draws any
 * table the toolkit writes, deciding what it is from the table's own header
 * (the "# vesflow <version> <command>" line, or the engine's
 * "# cont-branch 2" / "# cont-special 2" / "# cont-curve2 2" /
 * "# cont-special2 2" / "# cont-po-branch 2" format lines, and the
 * "# columns:" list of both).
 *
 * Conventions of the drawings (those of AUTO-07p and MATCONT): equilibrium
 * branches solid where stable (n_unstable = 0) and dashed where unstable,
 * special points (LP, HB, BP; BT, CP, GH on two-parameter curves) marked and
 * labelled; boundary curves solid where they bound the tank-treading region;
 * periodic-orbit branches (`vesflow cycles`) as period and amplitude panels
 * in the same style; `vesflow compare` as one boundary colour per model level;
 * sweep maps as one coloured cell per grid point and state; trajectories as
 * alpha_D(t), theta(t) and the (alpha_D, theta) plane.
 *
 * The script (<stem>.gp next to the image) refers to the table by name, so
 * it redraws the figure by hand; the gnuplot round trip is cli_plot.h's. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_output.h"
#include "cli_figplot.h"
#include "cli_plot.h"
#include "cmd_phase_diagram.h"
#include "vesflow/boundary.h"
#include "vesflow/classify.h"

#define PLOT_MAXCOLS 64
#define PLOT_MAXPARAMS 64
#define PLOT_MAXSERIES 4096

typedef enum {
  PK_UNKNOWN = 0, PK_RUN, PK_BRANCH, PK_SPECIAL, PK_BD_CURVES, PK_BD_SPECIAL,
  PK_SWEEP, PK_PHASE, PK_FIXED, PK_SHAPE, PK_FIG2, PK_FIG3, PK_INSET, PK_KS,
  PK_TSLINE, PK_ENG_PO, PK_ENG_POSPECIAL, PK_ENG_BRANCH, PK_ENG_SPECIAL, PK_ENG_CURVE2, PK_ENG_SPECIAL2,
  PK_CYCLES, PK_CYC_SPECIAL, PK_COMPARE, PK_RC_ARC, PK_RC_TABLE1, PK_RC_TST
} plot_kind;

#define PLOT_MAXMODELS 8

/* What the header says, and the few facts of the rows a drawing needs. */
typedef struct {
  char source[64];             /* vesflow command or engine format name */
  char *col[PLOT_MAXCOLS];
  int ncols;
  char *pname[PLOT_MAXPARAMS], *pval[PLOT_MAXPARAMS];
  int nparams;
  int eng_np, eng_k, eng_k2;   /* engine: parameters, free index (indices) */
  int eng_hopf;                /* engine curve2: a Hopf curve */
  long nrows, max_group;       /* data rows; largest branch / curve / series */
  double xs[2], ys[2];         /* sweep: grid spacing in x and in ln shear */
  double series_vstar[PLOT_MAXSERIES];
  int series_line[PLOT_MAXSERIES];
  char model[PLOT_MAXMODELS][32]; /* compare: the model levels, in order */
  int nmodels;
  int pc[2], lc;               /* the drawing's main x, y columns; label */
  long nplot;                  /* rows with a number in both pc columns */
  long nlabelled, nmarked;     /* rows labelled (not "-"); of them not EP */
  long nturning;               /* tsline: rows at a turning point */
  char groups[256];            /* tsline, inset: the distinct values of the
                                  column that separates the lines, as text */
  double ts_join[4];           /* tsline: the seed and half 1's first point */
  int ts_joined;               /* bit 1: seed seen, bit 2: half 1's first */
  long numeric[PLOT_MAXCOLS];  /* redcell: rows with a number in column k+1
                                  ('-' marks a value the source does not state) */
} plot_table;

typedef struct {
  const char *data;            /* table as seen from the image's directory */
  const char *sibling;         /* boundary: the special-point table, or NULL */
  char sib_x[16], sib_y[16], sib_lab[48]; /* its visc, shear, type columns */
  const char *png;
  plot_kind kind;
  const plot_table *t;
} plot_job;

/* ---- reading the header -------------------------------------------------- */

static char *dupn(const char *s, size_t n) {
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, s, n);
    d[n] = '\0';
  }
  return d;
}

static void split_columns(plot_table *t, const char *s) {
  while (*s && t->ncols < PLOT_MAXCOLS) {
    size_t n = strcspn(s, "\t\r\n");
    if (n) t->col[t->ncols++] = dupn(s, n);
    s += n;
    s += strspn(s, "\t\r\n");
  }
}

/* "# name: value" (name one word), or the "# name = value" of tables
 * written by earlier versions */
static void header_param(plot_table *t, const char *line) {
  size_t n = strcspn(line + 2, " :");
  const char *v = line + 2 + n;
  if (strncmp(v, ": ", 2) == 0) v += 2;
  else if (strncmp(v, " = ", 3) == 0) v += 3;
  else return;
  if (n == 0 || n > 40 || t->nparams >= PLOT_MAXPARAMS) return;
  t->pname[t->nparams] = dupn(line + 2, n);
  t->pval[t->nparams++] = dupn(v, strcspn(v, "\r\n"));
}

static void header_line(plot_table *t, const char *line, int first) {
  int a = -1, b = -1;
  char ver[32];
  if (first && sscanf(line, "# vesflow %31s %63s", ver, t->source) == 2) return;
  if (first && strncmp(line, "# cont-", 7) == 0) {
    sscanf(line + 2, "%63s", t->source);
    return;
  }
  /* the engine's "# key: value" lines (cont_tsv.h) */
  if (strncmp(line, "# columns:\t", 11) == 0) split_columns(t, line + 11);
  else if (sscanf(line, "# np: %d", &a) == 1) t->eng_np = a;
  else if (sscanf(line, "# free_parameter_index: %d", &a) == 1) t->eng_k = a;
  else if (sscanf(line, "# free_parameter_indices: %d,%d", &a, &b) == 2)
    t->eng_k = a, t->eng_k2 = b;
  else if (strncmp(line, "# curve: hopf", 13) == 0) t->eng_hopf = 1;
  else header_param(t, line);
}

static const char *plot_param(const plot_table *t, const char *name) {
  for (int i = 0; i < t->nparams; i++)
    if (strcmp(t->pname[i], name) == 0) return t->pval[i];
  return NULL;
}

static double param_num(const plot_table *t, const char *name, double otherwise) {
  const char *v = plot_param(t, name);
  char *end;
  double x = v ? strtod(v, &end) : NAN;
  return v && end != v && isfinite(x) ? x : otherwise;
}

/* 1-based column of name, 0 if absent. */
static int col(const plot_table *t, const char *name) {
  for (int i = 0; i < t->ncols; i++)
    if (name && strcmp(t->col[i], name) == 0) return i + 1;
  return 0;
}

static void plot_table_free(plot_table *t) {
  for (int i = 0; i < t->ncols; i++) free(t->col[i]);
  for (int i = 0; i < t->nparams; i++) free(t->pname[i]), free(t->pval[i]);
}

/* ---- what the table is ----------------------------------------------------- */

static int has(const plot_table *t, const char *a, const char *b) {
  return col(t, a) && (!b || col(t, b));
}

static plot_kind engine_kind(const plot_table *t) {
  if (strcmp(t->source, "cont-branch") == 0) return PK_ENG_BRANCH;
  if (strcmp(t->source, "cont-special") == 0) return PK_ENG_SPECIAL;
  if (strcmp(t->source, "cont-curve2") == 0) return PK_ENG_CURVE2;
  if (strcmp(t->source, "cont-special2") == 0) return PK_ENG_SPECIAL2;
  if (strcmp(t->source, "cont-po-branch") == 0) return PK_ENG_PO;
  if (strcmp(t->source, "cont-po-special") == 0) return PK_ENG_POSPECIAL;
  return PK_UNKNOWN;
}

/* `vesflow redcell`: the header's "# table:" names the drawing. */
static plot_kind redcell_kind(const plot_table *t) {
  const char *table = plot_param(t, "table");
  if (!table) return PK_UNKNOWN;
  if (strcmp(table, "ks-arc") == 0) return PK_RC_ARC;
  if (strcmp(table, "ks-table1") == 0) return PK_RC_TABLE1;
  if (strcmp(table, "tst-young") == 0 || strcmp(table, "tst-old") == 0) return PK_RC_TST;
  return PK_UNKNOWN;
}

static plot_kind table_kind(const plot_table *t) {
  const char *s = t->source;
  if (strncmp(s, "cont-", 5) == 0) return t->ncols >= 3 ? engine_kind(t) : PK_UNKNOWN;
  if (has(t, "t", "alpha_D") && has(t, "theta", NULL)) return PK_RUN;
  if (strcmp(s, "continue") == 0)
    return has(t, "n_unstable", "label") ? PK_BRANCH : has(t, "label", NULL) ? PK_SPECIAL
                                                                              : PK_UNKNOWN;
  if (strcmp(s, "boundary") == 0)
    return has(t, "kind", "visc") ? PK_BD_CURVES : has(t, "type", "visc") ? PK_BD_SPECIAL
                                                                          : PK_UNKNOWN;
  if (strcmp(s, "cycles") == 0)
    return has(t, "period", "stable") ? PK_CYCLES : has(t, "label", "period") ? PK_CYC_SPECIAL
                                                                             : PK_UNKNOWN;
  if (strcmp(s, "compare") == 0 && has(t, "model", "kind") && has(t, "visc", "curve"))
    return PK_COMPARE;
  if (strcmp(s, "sweep") == 0 && has(t, "x", "shear") && has(t, "state", NULL)) return PK_SWEEP;
  if (has(t, "series", "line") && has(t, "visc", "shear")) return PK_PHASE;
  if (strcmp(s, "fixed-points") == 0 && has(t, "alpha_D", "stable")) return PK_FIXED;
  if (strcmp(s, "shape") == 0 && has(t, "alpha_D", "F_8pi")) return PK_SHAPE;
  if (strcmp(s, "tsline") == 0 && has(t, "half", "visc") && has(t, "shear", NULL))
    return PK_TSLINE;
  if (has(t, "ratio_exact", "shear")) return PK_FIG2;
  if (has(t, "alpha_amp", "theta_amp")) return PK_FIG3;
  if (has(t, "F_8pi", "alpha_rel")) return PK_INSET;
  if (has(t, "eta_in", "eta_mb") && has(t, "state", "shear")) return PK_KS;
  if (strcmp(s, "redcell") == 0) return redcell_kind(t);
  return PK_UNKNOWN;
}

/* ---- the rows: group counts, grid spacing, phase-diagram series ----------- */

/* The text of column k (1-based) of a row, *n its length; NULL if the row
 * has no such column. */
static const char *column_text(const char *line, int k, size_t *n) {
  for (int i = 1; i < k && line; i++) {
    line = strchr(line, '\t');
    if (line) line++;
  }
  *n = line && k > 0 ? strcspn(line, "\t\r\n") : 0;
  return k > 0 ? line : NULL;
}

static double field(const char *line, int k) { /* column k (1-based) */
  size_t n;
  line = column_text(line, k, &n);
  if (!line) return NAN;
  char *end;
  double v = strtod(line, &end);
  return end == line ? NAN : v;
}

static void note_grid(double *vals, long *n, double v) {
  for (long i = 0; i < *n; i++)
    if (vals[i] == v) return;
  if (*n < 4096) vals[(*n)++] = v;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Smallest gap between sorted distinct values (0 if fewer than two). */
static double min_gap(double *v, long n, int logscale) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  double gap = 0;
  for (long i = 1; i < n; i++) {
    double d = logscale ? log(v[i] / v[i - 1]) : v[i] - v[i - 1];
    if (d > 0 && (gap == 0 || d < gap)) gap = d;
  }
  return gap;
}

/* compare: the model level of a row, noted once (at most PLOT_MAXMODELS). */
static void note_model(plot_table *t, const char *line, int mc) {
  size_t n;
  line = column_text(line, mc, &n);
  if (n == 0 || n >= sizeof t->model[0] || strcspn(line, "'") < n) return;
  for (int i = 0; i < t->nmodels; i++)
    if (strncmp(t->model[i], line, n) == 0 && t->model[i][n] == '\0') return;
  if (t->nmodels < PLOT_MAXMODELS) memcpy(t->model[t->nmodels++], line, n);
}

/* The columns without which a drawing is empty (its x and y), and the
 * label column of the kinds that mark special points (0: none). */
static void main_columns(plot_table *t, plot_kind k) {
  int x = col(t, plot_param(t, "vary")), np = t->eng_np, ek = t->eng_k;
  int c[][3] = {
      [PK_RUN] = {col(t, "t"), col(t, "alpha_D"), 0},
      [PK_BRANCH] = {x, col(t, "alpha_D"), col(t, "label")},
      [PK_SPECIAL] = {x, col(t, "alpha_D"), col(t, "label")},
      [PK_CYCLES] = {x, col(t, "period"), col(t, "label")},
      [PK_CYC_SPECIAL] = {x, col(t, "period"), col(t, "label")},
      [PK_ENG_BRANCH] = {2 + ek, 2 + np, col(t, "label")},
      [PK_ENG_PO] = {2 + ek, 4 + np, col(t, "label")},
      [PK_ENG_SPECIAL] = {4 + ek, 4 + np, 1},
      [PK_ENG_POSPECIAL] = {5 + ek, 5 + np, 1},
      [PK_ENG_SPECIAL2] = {5, 6, 1},
      [PK_ENG_CURVE2] = {2, 3, col(t, "label")},
      [PK_SWEEP] = {col(t, "x"), col(t, "shear"), 0},
      [PK_FIXED] = {col(t, "alpha_D"), col(t, "theta"), 0},
      [PK_SHAPE] = {col(t, "alpha_D"), col(t, "F_8pi"), 0},
      [PK_FIG2] = {col(t, "shear"), col(t, "ratio_exact"), 0},
      [PK_FIG3] = {col(t, "shear"), col(t, "alpha_amp"), 0},
      [PK_INSET] = {col(t, "alpha_rel"), col(t, "F_8pi"), 0},
      [PK_KS] = {col(t, "eta_in"), col(t, "shear"), 0},
      [PK_RC_ARC] = {col(t, "r3"), col(t, "eta_in_c"), 0},
      [PK_RC_TABLE1] = {col(t, "a3"), col(t, "eta_in_c_model"), 0},
      [PK_RC_TST] = {col(t, "gamma"), col(t, "f_data"), 0},
  };
  int n = (int)(sizeof c / sizeof c[0]);
  int visc_shear = k == PK_BD_CURVES || k == PK_BD_SPECIAL || k == PK_COMPARE ||
                   k == PK_PHASE || k == PK_TSLINE;
  t->pc[0] = visc_shear ? col(t, "visc") : (int)k < n ? c[k][0] : 0;
  t->pc[1] = visc_shear ? col(t, "shear") : (int)k < n ? c[k][1] : 0;
  t->lc = !visc_shear && (int)k < n ? c[k][2] : 0;
}

/* Counts the rows with a label, and those with a label other than EP. */
static void note_label(plot_table *t, const char *line) {
  size_t n;
  line = column_text(line, t->lc, &n);
  if (n == 0 || (n == 1 && line[0] == '-')) return;
  t->nlabelled++;
  if (!(n == 2 && strncmp(line, "EP", 2) == 0)) t->nmarked++;
}

/* The text of column gc, added to t->groups if new (no quote, no blank). */
static void note_group(plot_table *t, const char *line, int gc) {
  size_t n, len = strlen(t->groups);
  line = column_text(line, gc, &n);
  if (n == 0 || n > 30 || strcspn(line, "' ") < n || len + n + 2 > sizeof t->groups) return;
  for (const char *g = t->groups; *g; g += strcspn(g, " "), g += *g == ' ')
    if (strncmp(g, line, n) == 0 && (g[n] == ' ' || g[n] == '\0')) return;
  snprintf(t->groups + len, sizeof t->groups - len, "%s%.*s", len ? " " : "", (int)n, line);
}

/* tsline: half 0 starts at the seed, half 1 at the step after it, so the
 * drawing joins the seed to half 1's first point. */
static void note_tsline(plot_table *t, const char *line) {
  double half = field(line, col(t, "half")), point = field(line, col(t, "point"));
  double x = field(line, col(t, "visc")), y = field(line, col(t, "shear"));
  if (field(line, col(t, "turning")) == 1) t->nturning++;
  if (!isfinite(x) || !isfinite(y)) return;
  if (half == 0 && point == 0 && !(t->ts_joined & 1))
    t->ts_join[0] = x, t->ts_join[1] = y, t->ts_joined |= 1;
  if (half == 1 && !(t->ts_joined & 2))
    t->ts_join[2] = x, t->ts_join[3] = y, t->ts_joined |= 2;
}

/* redcell: which columns hold numbers on this row (one pass over it). */
static void note_numeric(plot_table *t, const char *line) {
  for (int k = 0; k < t->ncols && line; k++) {
    char *end;
    strtod(line, &end);
    if (end != line && strchr("\t\r\n", *end)) t->numeric[k]++;
    line = strchr(line, '\t');
    if (line) line++;
  }
}

typedef struct {
  double xv[4096], yv[4096];
  long nx, ny;
} grid_scan;

static void scan_row(plot_table *t, plot_kind k, const char *line, grid_scan *g) {
  int gc = k == PK_BRANCH || k == PK_CYCLES ? col(t, "branch")
           : k == PK_BD_CURVES || k == PK_COMPARE ? col(t, "curve")
           : k == PK_PHASE ? col(t, "series") : 0;
  double gv = gc ? field(line, gc) : NAN;
  if (isfinite(gv) && gv >= 0 && gv < PLOT_MAXSERIES && gv > t->max_group) t->max_group = (long)gv;
  if (k == PK_PHASE && isfinite(gv) && gv >= 0 && gv < PLOT_MAXSERIES) {
    t->series_vstar[(int)gv] = field(line, col(t, "vstar"));
    t->series_line[(int)gv] = (int)field(line, col(t, "line"));
  }
  if (isfinite(field(line, t->pc[0])) && isfinite(field(line, t->pc[1]))) t->nplot++;
  note_label(t, line);
  if (k == PK_TSLINE) note_tsline(t, line);
  if (k == PK_TSLINE || k == PK_INSET) note_group(t, line, col(t, k == PK_TSLINE ? "half" : "vstar"));
  if (k == PK_COMPARE) note_model(t, line, col(t, "model"));
  if (k == PK_RC_ARC || k == PK_RC_TABLE1 || k == PK_RC_TST) note_numeric(t, line);
  if (k == PK_SWEEP) {
    double x = field(line, col(t, "x")), y = field(line, col(t, "shear"));
    if (isfinite(x)) note_grid(g->xv, &g->nx, x);
    if (isfinite(y) && y > 0) note_grid(g->yv, &g->ny, y);
  }
}

/* Reads the header, then the rows (for the facts above).  0, or -1 with
 * errno set (the file could not be read). */
static int read_table(const char *path, plot_table *t, plot_kind *kind) {
  FILE *fp = fopen(path, "r");
  if (!fp) return -1;
  char *line = NULL;
  size_t cap = 0;
  int first = 1;
  grid_scan *g = calloc(1, sizeof *g);
  *kind = PK_UNKNOWN;
  while (g && getline(&line, &cap, fp) > 0) {
    if (line[0] == '#') {
      header_line(t, line, first);
    } else {
      if (*kind == PK_UNKNOWN) *kind = table_kind(t), main_columns(t, *kind);
      if (*kind == PK_UNKNOWN) break;
      t->nrows++;
      scan_row(t, *kind, line, g);
    }
    first = 0;
  }
  if (*kind == PK_UNKNOWN) *kind = table_kind(t), main_columns(t, *kind);
  if (g && *kind == PK_SWEEP) {
    t->xs[0] = min_gap(g->xv, g->nx, 0);
    t->ys[0] = min_gap(g->yv, g->ny, 1);
    t->ys[1] = min_gap(g->yv, g->ny, 0);
  }
  int bad = ferror(fp) || !g;
  free(g);
  free(line);
  fclose(fp);
  return bad ? -1 : 0;
}

/* ---- script pieces ---------------------------------------------------------- */

static const char *const plot_colors[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                          "#e69f00", "#56b4e9", "#000000", "#f0e442"};
#define NCOLORS (sizeof plot_colors / sizeof plot_colors[0])

/* keep(c, g): the row is drawn when c holds on it, or held on the previous
 * row of the same group g, so that a line changing style (stable to
 * unstable, boundary to not) stays connected. */
static void gp_keep_function(FILE *fp) {
  fprintf(fp, "keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, "
              "g_prev = g, k_)\nk_prev = 0; g_prev = -1\n");
}

/* Names equal up to '-' versus '_' ("eta-in", "eta_in"). */
static int same_name(const char *a, const char *b) {
  if (!a || !b) return 0;
  for (; *a && *b; a++, b++)
    if (*a != *b && !(strchr("-_", *a) && strchr("-_", *b))) return 0;
  return *a == *b;
}

static void gp_data(FILE *fp, const plot_job *j) { cli_plot_gp_string(fp, j->data); }

/* The title: what the table is and the header's parameters, e.g.
 * "continue: V* = 0.78, η_{mb}* = 0" (the varied ones left out). */
static void title_text(const plot_job *j, const char *what, char *buf, size_t len) {
  static const char *const keys[] = {"vstar", "eta_in", "eta_mb", "shear", "plane"};
  static const char *const shown[] = {"V*", "η_{in}*", "η_{mb}*", "γ̇*", "plane"};
  const char *vary = plot_param(j->t, "vary"), *xaxis = plot_param(j->t, "x");
  size_t n = (size_t)snprintf(buf, len, "%s", what);
  int first = 1;
  for (size_t i = 0; i < sizeof keys / sizeof keys[0] && n < len; i++) {
    const char *v = plot_param(j->t, keys[i]);
    if (!v || same_name(vary, keys[i]) || same_name(xaxis, keys[i])) continue;
    if ((j->kind == PK_SWEEP || j->kind == PK_BD_CURVES) && strcmp(keys[i], "shear") == 0)
      continue;
    n += (size_t)snprintf(buf + n, len - n, "%s%s = %s", first ? ": " : ", ", shown[i], v);
    first = 0;
  }
}

static void gp_title(FILE *fp, const plot_job *j, const char *what) {
  char buf[512];
  title_text(j, what, buf, sizeof buf);
  fprintf(fp, "set title ");
  cli_plot_gp_string(fp, buf);
  fputc('\n', fp);
}

static const char *key_below = "outside bottom center horizontal box";

/* A key below the plot sits at the bottom of the image, under a margin
 * that holds the tic labels, the x label and key_rows rows of it (left to
 * itself gnuplot 5.4 draws the key over the x label). */
static void gp_axes_key(FILE *fp, const char *xl, const char *yl, int logx, int logy,
                        const char *key, int key_rows) {
  cli_plot_labels(fp, NULL, xl, yl);
  if (logx) fprintf(fp, "set logscale x\n");
  if (logy) fprintf(fp, "set logscale y\n");
  fprintf(fp, "set grid\nset key %s\n", key);
  if (key == key_below) fprintf(fp, "set bmargin %d\n", 5 + key_rows);
}

static void gp_axes(FILE *fp, const char *xl, const char *yl, int logx, int logy) {
  gp_axes_key(fp, xl, yl, logx, logy, key_below, 1); /* below: never hides data */
}

/* The label of a column: the model's symbols, else the name with '_'
 * escaped for gnuplot's enhanced text (buf holds it). */
static const char *axis_label_buf(const char *name, char *buf, size_t len) {
  static const char *const names[][2] = {
      {"eta_in", "η_{in}*"}, {"eta-in", "η_{in}*"}, {"eta_mb", "η_{mb}*"},
      {"eta-mb", "η_{mb}*"}, {"shear", "γ̇*"}, {"alpha_D", "α_D"}, {"theta", "θ"}};
  for (size_t i = 0; name && i < sizeof names / sizeof names[0]; i++)
    if (strcmp(names[i][0], name) == 0) return names[i][1];
  size_t k = 0;
  for (; name && *name && k + 3 < len; name++) {
    if (*name == '_' || *name == '^') buf[k++] = '\\';
    buf[k++] = *name;
  }
  buf[k] = '\0';
  return buf;
}
#define axis_label(name) axis_label_buf((name), (char[128]){0}, 128)

/* spec(s): a label worth marking (not "-", "EP" or one of skip, a string
 * like "|LP|H|"); defined before `plot`, used by gp_label_series. */
static void gp_label_function(FILE *fp, const char *skip) {
  fprintf(fp, "spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('%s', '|'.s.'|') == 0\n",
          skip);
}

/* Points and labels of the rows whose column lc is a special label. */
static void gp_label_series(FILE *fp, const char *data, const char *x, const char *y,
                            const char *lab, long marked) {
  /* no element over rows that are all undefined: gnuplot 5.4 fails on it
   * (and crashes on such labels from a one-row file) */
  if (marked == 0) {
    fprintf(fp, "NaN notitle");
    return;
  }
  cli_plot_gp_string(fp, data);
  fprintf(fp, " using %s:(spec(%s) ? %s : NaN) with points pt 7 ps 1.3 lc rgb "
              "'#000000' notitle, \\\n     ", x, lab, y);
  cli_plot_gp_string(fp, data);
  fprintf(fp, " using %s:(spec(%s) ? %s : NaN):(%s) with labels offset char 1.3,0.9 "
              "font ',12' notitle", x, lab, y, lab);
}

static void gp_colors(FILE *fp) {
  fprintf(fp, "cl = '");
  for (size_t i = 0; i < NCOLORS; i++) fprintf(fp, "%s%s", i ? " " : "", plot_colors[i]);
  fprintf(fp, "'\n");
}

static int is_yes(const char *v) { return v && strcmp(v, "yes") == 0; }

/* A line needs two points: a table with one gets a symbol instead. */
static const char *lines_of(const plot_table *t) {
  return t->nplot < 2 ? "linespoints pt 7 ps 1.5" : "lines";
}

/* ---- equilibrium branches and special points -------------------------------- */

/* The lines of branches (group g = 0..max_group, one colour each): solid
 * where stable[0] holds on the row, dashed where stable[1] does; then the
 * legend's two entries (the plot command continues after them). */
static void gp_stability_lines(FILE *fp, const plot_job *j, int xc, int yc, const char *g,
                               const char stable[2][32]) {
  static const char *const style[2] = {"lw 2.5", "lw 1.5 dt 2"};
  for (int u = 0; u < 2; u++) {
    fprintf(fp, "for [b=0:%ld] ", j->t->max_group);
    gp_data(fp, j);
    fprintf(fp, " using %d:(keep(%s == b && %s, %s) ? $%d : NaN) with %s %s "
                "lc rgb word(cl, b %% %zu + 1) notitle, \\\n     ",
            xc, g, stable[u], g, yc, lines_of(j->t), style[u], NCOLORS);
  }
  fprintf(fp, "NaN with lines lw 2.5 lc rgb '#555555' title 'stable', \\\n     "
              "NaN with lines lw 1.5 dt 2 lc rgb '#555555' title 'unstable', \\\n     ");
}

static void draw_branch(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int po = j->kind == PK_ENG_PO, eng = j->kind == PK_ENG_BRANCH || po;
  int xc = eng ? 2 + t->eng_k : col(t, plot_param(t, "vary"));
  /* periodic orbits: the maximum of the first coordinate over the orbit */
  int yc = po ? 4 + t->eng_np : eng ? 2 + t->eng_np : col(t, "alpha_D");
  int nu = col(t, "n_unstable");
  int bc = eng ? 0 : col(t, "branch");
  char g[32], x[16], y[16], lab[32];
  snprintf(g, sizeof g, "column(%d)", bc);
  if (!bc) snprintf(g, sizeof g, "0");
  snprintf(x, sizeof x, "%d", xc);
  snprintf(y, sizeof y, "$%d", yc);
  snprintf(lab, sizeof lab, "strcol(%d)", col(t, "label"));
  gp_title(fp, j, po ? "periodic orbits" : eng ? "equilibrium branch" : "continue");
  gp_axes(fp, axis_label(t->col[xc - 1]), axis_label(t->col[yc - 1]),
          is_yes(plot_param(t, "log")), 0);
  gp_keep_function(fp);
  gp_label_function(fp, "|");
  gp_colors(fp);
  char stable[2][32];
  snprintf(stable[0], sizeof stable[0], "column(%d) == 0", nu);
  snprintf(stable[1], sizeof stable[1], "column(%d) > 0", nu);
  fprintf(fp, "plot ");
  gp_stability_lines(fp, j, xc, yc, g, stable);
  gp_label_series(fp, j->data, x, y, lab, t->nmarked);
  fputc('\n', fp);
}

/* The periodic-orbit branches of `vesflow cycles`: the period and, below,
 * the amplitude against the varied parameter, stable (stable = 1) solid. */
static void draw_cycles(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int xc = col(t, plot_param(t, "vary")), sc = col(t, "stable");
  int yc[2] = {col(t, "period"), col(t, "amplitude") ? col(t, "amplitude") : col(t, "alpha_min")};
  const char *yl[2] = {"period (τ)", col(t, "amplitude") ? "amplitude" : "min α_D"};
  char g[32], x[16], y[16], lab[32], stable[2][32];
  snprintf(g, sizeof g, "column(%d)", col(t, "branch"));
  snprintf(x, sizeof x, "%d", xc);
  snprintf(lab, sizeof lab, "strcol(%d)", col(t, "label"));
  snprintf(stable[0], sizeof stable[0], "column(%d) == 1", sc);
  snprintf(stable[1], sizeof stable[1], "column(%d) != 1", sc);
  /* one legend, inside the upper panel: below a panel it would cover the
   * x label of a stacked layout; same left margin, so the axes align */
  fprintf(fp, "set multiplot layout 2,1\nset lmargin 10\n"
              "set offsets graph 0.02, graph 0.02, graph 0.06, graph 0.06\n");
  for (int p = 0; p < 2; p++) {
    if (p == 0) gp_title(fp, j, "cycles");
    else fprintf(fp, "unset title\n");
    snprintf(y, sizeof y, "$%d", yc[p]);
    gp_axes_key(fp, axis_label(t->col[xc - 1]), yl[p], is_yes(plot_param(t, "log")), 0,
                p == 0 ? "inside top right box opaque" : "off", 0);
    gp_keep_function(fp);
    gp_label_function(fp, "|");
    gp_colors(fp);
    fprintf(fp, "plot ");
    gp_stability_lines(fp, j, xc, yc[p], g, stable);
    gp_label_series(fp, j->data, x, y, lab, t->nmarked);
    fputc('\n', fp);
  }
  fprintf(fp, "unset multiplot\n");
}

/* Special-point tables alone: the points, labelled. */
static void draw_special(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int xc, yc, lc;
  if (j->kind == PK_ENG_SPECIAL) xc = 4 + t->eng_k, yc = 4 + t->eng_np, lc = 1;
  else if (j->kind == PK_ENG_SPECIAL2) xc = 5, yc = 6, lc = 1;
  else if (j->kind == PK_ENG_POSPECIAL) xc = 5 + t->eng_k, yc = 5 + t->eng_np, lc = 1;
  else xc = col(t, plot_param(t, "vary")), lc = col(t, "label"),
       yc = col(t, j->kind == PK_CYC_SPECIAL ? "period" : "alpha_D");
  char x[16], y[16], lab[32];
  snprintf(x, sizeof x, "%d", xc);
  snprintf(y, sizeof y, "$%d", yc);
  snprintf(lab, sizeof lab, "strcol(%d)", lc);
  gp_title(fp, j, "special points");
  gp_axes(fp, axis_label(t->col[xc - 1]), axis_label(t->col[yc - 1]),
          is_yes(plot_param(t, "log")), 0);
  /* every row of a special table is a point, a branch's ends (EP) too;
   * the labels say what they are, no legend */
  fprintf(fp, "spec(s) = s ne '-' && s ne ''\nset key off\nset bmargin\n");
  fprintf(fp, "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nplot ");
  gp_label_series(fp, j->data, x, y, lab, t->nlabelled);
  fputc('\n', fp);
}

/* The engine's two-parameter curve: solid; a Hopf curve's neutral-saddle
 * part (label NS) dashed; BT, CP, GH labelled. */
static void draw_curve2(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int lc = col(t, "label");
  char lab[32];
  snprintf(lab, sizeof lab, "strcol(%d)", lc);
  gp_title(fp, j, t->eng_hopf ? "Hopf curve" : "fold curve");
  gp_axes(fp, axis_label(t->col[1]), axis_label(t->col[2]), 0, 0);
  gp_keep_function(fp);
  gp_label_function(fp, "|LP|H|NS|TURN1|TURN2|");
  fprintf(fp, "plot ");
  gp_data(fp, j);
  fprintf(fp, " using 2:(keep(strcol(%d) ne 'NS', 0) ? $3 : NaN) with lines lw 2.5 lc rgb "
              "'%s' title '%s', \\\n     ", lc, plot_colors[t->eng_hopf ? 1 : 0],
          t->eng_hopf ? "Hopf" : "fold");
  if (t->eng_hopf) {
    gp_data(fp, j);
    fprintf(fp, " using 2:(keep(strcol(%d) eq 'NS', 0) ? $3 : NaN) with lines lw 1.5 dt 2 "
                "lc rgb '%s' title 'neutral saddle', \\\n     ", lc, plot_colors[1]);
  }
  gp_label_series(fp, j->data, "2", "$3", lab, t->nmarked);
  fputc('\n', fp);
}

/* ---- boundary curves ------------------------------------------------------- */

/* sptype(s): the special-point name of a type code (or the name itself). */
static void gp_sp_function(FILE *fp) {
  fprintf(fp, "sptype(s) = ");
  for (int k = VF_BD_SP_BT; k <= VF_BD_SP_TS; k++)
    if (k != VF_BD_SP_END) fprintf(fp, "s eq '%d' ? '%s' : ", k, vf_bd_sp_name(k));
  fprintf(fp, "s eq '%d' || s eq '%s' ? '-' : s\n", VF_BD_SP_END, vf_bd_sp_name(VF_BD_SP_END));
}

static void boundary_labels(FILE *fp, const plot_table *t) {
  const char *plane = plot_param(t, "plane");
  gp_axes_key(fp, plane && strncmp(plane, "eta-mb", 6) == 0 ? "η_{mb}*" : "η_{in}*",
              "γ̇*", 0, 1, key_below, 5);
}

/* The special points of a boundary: one symbol per type, in the legend
 * (they cluster near BT and cusp, where text labels would overlap). */
static void gp_bd_special_series(FILE *fp, const plot_job *j, const char *data) {
  static const int sym[] = {0, 5, 9, 7, 3, 0, 13};
  const char *what[] = {"", "Bogdanov-Takens", "cusp", "generalised Hopf", "crossing",
                        "", "tumbling/swinging switch"};
  for (int k = VF_BD_SP_BT; k <= VF_BD_SP_TS; k++) {
    if (k == VF_BD_SP_END) continue;
    char title[64];
    snprintf(title, sizeof title, "%s (%s)", vf_bd_sp_name(k), what[k]);
    fprintf(fp, ", \\\n     ");
    cli_plot_gp_string(fp, data);
    fprintf(fp, " using %s:(%s eq '%s' ? %s : NaN) with points pt %d ps 1.8 lw 2 lc rgb "
                "'#000000' title '%s'", j->sib_x, j->sib_lab, vf_bd_sp_name(k), j->sib_y,
            sym[k], title);
  }
}

/* The boundary curves c = 0..max_group of the rows where sel holds: solid
 * where they bound the tank-treading region (boundary = 1), thin dashed
 * where not. */
static void gp_bd_lines(FILE *fp, const plot_job *j, const char *sel, const char *color) {
  const plot_table *t = j->t;
  int cc = col(t, "curve"), bc = col(t, "boundary"), vc = col(t, "visc"), sc = col(t, "shear");
  for (int on = 1; on >= 0; on--) {
    fprintf(fp, "for [c=0:%ld] ", t->max_group);
    gp_data(fp, j);
    fprintf(fp, " using %d:(keep(column(%d) == c && %s && column(%d) == %d, column(%d)) ? $%d "
                ": NaN) with lines %s lc rgb '%s' notitle, \\\n     ", vc, cc, sel, bc, on,
            cc, sc, on ? "lw 3" : "lw 1.2 dt 2", color);
  }
}

/* `vesflow compare`: the boundary of each model level, one colour each,
 * with the special points (BT, CP, GH, X) of all levels. */
static void draw_compare(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int mc = col(t, "model"), kc = col(t, "kind");
  gp_title(fp, j, "tank-treading boundary per model level");
  boundary_labels(fp, t);
  gp_keep_function(fp);
  gp_sp_function(fp);
  fprintf(fp, "plot ");
  for (int m = 0; m < t->nmodels; m++) {
    char sel[128];
    snprintf(sel, sizeof sel, "strcol(%d) eq '%s' && (strcol(%d) eq 'fold' || strcol(%d) eq "
             "'hopf')", mc, t->model[m], kc, kc);
    gp_bd_lines(fp, j, sel, plot_colors[m % NCOLORS]);
    fprintf(fp, "NaN with lines lw 3 lc rgb '%s' title '%s', \\\n     ",
            plot_colors[m % NCOLORS], t->model[m]);
  }
  fprintf(fp, "NaN with lines lw 1.2 dt 2 lc rgb '#555555' title 'fold / Hopf inside'");
  gp_bd_special_series(fp, j, j->data);
  fputc('\n', fp);
}

static void draw_boundary(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int cc = col(t, "curve"), kc = col(t, "kind");
  int ec = col(t, "bistable_edge"), vc = col(t, "visc"), sc = col(t, "shear");
  gp_title(fp, j, "tank-treading boundary");
  boundary_labels(fp, t);
  gp_keep_function(fp);
  gp_label_function(fp, "|-|");
  gp_sp_function(fp);
  static const char *const kinds[2][2] = {{"1", "fold"}, {"2", "hopf"}};
  fprintf(fp, "plot ");
  for (int k = 0; k < 2; k++) {
    char sel[96];
    snprintf(sel, sizeof sel, "(strcol(%d) eq '%s' || strcol(%d) eq '%s')", kc, kinds[k][0],
             kc, kinds[k][1]);
    gp_bd_lines(fp, j, sel, plot_colors[k]);
  }
  if (ec) {
    fprintf(fp, "for [c=0:%ld] ", t->max_group);
    gp_data(fp, j);
    fprintf(fp, " using %d:(keep(column(%d) == c && column(%d) == 1, column(%d)) ? $%d : NaN) "
                "with lines lw 2 dt 3 lc rgb '%s' notitle, \\\n     ", vc, cc, ec, cc, sc,
            plot_colors[2]);
    fprintf(fp, "NaN with lines lw 2 dt 3 lc rgb '%s' title 'edge of the bistable window', "
                "\\\n     ", plot_colors[2]);
  }
  fprintf(fp, "NaN with lines lw 3 lc rgb '%s' title 'fold (boundary)', \\\n     NaN with lines "
              "lw 3 lc rgb '%s' title 'Hopf (boundary)', \\\n     NaN with lines lw 1.2 dt 2 lc "
              "rgb '#555555' title 'fold / Hopf inside'", plot_colors[0], plot_colors[1]);
  if (j->sibling) gp_bd_special_series(fp, j, j->sibling);
  fputc('\n', fp);
}

/* A boundary special-point table without its curves. */
static void draw_bd_special(FILE *fp, const plot_job *j) {
  gp_title(fp, j, "boundary special points");
  boundary_labels(fp, j->t);
  gp_label_function(fp, "|-|");
  gp_sp_function(fp);
  fprintf(fp, "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nplot NaN notitle");
  gp_bd_special_series(fp, j, j->data);
  fputc('\n', fp);
}

/* ---- sweep maps and phase diagrams -------------------------------------------- */

static void draw_sweep(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  static const char *const color[] = {"#bbbbbb", "#009e73", "#0072b2", "#e69f00", "#d55e00"};
  int xc = col(t, "x"), yc = col(t, "shear"), sc = col(t, "state"), bc = col(t, "bistable");
  int logy = !same_name(plot_param(t, "shear_spacing"), "linear");
  double hx = t->xs[0] > 0 ? t->xs[0] / 2 : 0.5, hy = t->ys[logy ? 0 : 1];
  hy = hy > 0 ? hy / 2 : (logy ? 0.1 : 0.5);
  gp_title(fp, j, "sweep");
  gp_axes_key(fp, axis_label(plot_param(t, "x")), "γ̇*", 0, logy, key_below, 2);
  fprintf(fp, "set style fill solid 1.0 noborder\n");
  const char *lo = logy ? "$%d*exp(-%.17g)" : "$%d-%.17g", *hi = logy ? "$%d*exp(%.17g)"
                                                                     : "$%d+%.17g";
  fprintf(fp, "plot ");
  for (int k = VF_ATTR_UNDECIDED; k <= VF_ATTR_SWINGING_SMOOTH; k++) {
    gp_data(fp, j);
    fprintf(fp, " using %d:(strcol(%d) eq '%d' || strcol(%d) eq '%s' ? $%d : NaN):($%d-%.17g):"
                "($%d+%.17g):(", xc, sc, k, sc, vf_attractor_name(k), yc, xc, hx, xc, hx);
    fprintf(fp, lo, yc, hy);
    fprintf(fp, "):(");
    fprintf(fp, hi, yc, hy);
    fprintf(fp, ") with boxxyerror lc rgb '%s' title '%s', \\\n     ", color[k],
            vf_attractor_name(k));
  }
  gp_data(fp, j);
  fprintf(fp, " using %d:(column(%d) == 1 ? $%d : NaN) with points pt 2 ps 1.2 lc rgb '#000000' "
              "title 'bistable'\n", xc, bc, yc);
}

static void draw_phase(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int vc = col(t, "visc"), sc = col(t, "shear"), ser = col(t, "series");
  double vstars[NCOLORS];
  int nv = 0, titled[NCOLORS][3] = {{0}};
  gp_title(fp, j, "phase diagram");
  boundary_labels(fp, t);
  fprintf(fp, "plot ");
  for (long s = 0; s <= t->max_group && s < PLOT_MAXSERIES; s++) {
    double v = t->series_vstar[s];
    int line = t->series_line[s], vi = 0;
    while (vi < nv && vstars[vi] != v) vi++;
    if (vi == nv && nv < (int)NCOLORS) vstars[nv++] = v;
    if (vi >= (int)NCOLORS) vi = NCOLORS - 1;
    int li = line == 1 ? 0 : line == 2 ? 1 : 2;
    gp_data(fp, j);
    fprintf(fp, " using %d:($%d == %ld ? $%d : NaN) with %s lc rgb '%s' ", vc, ser, s, sc,
            li == 0 ? "lines lw 2 dt 2" : li == 1 ? "lines lw 2" : "points pt 7 ps 1",
            plot_colors[vi]);
    if (titled[vi][li]++) fprintf(fp, "notitle");
    else fprintf(fp, "title 'V* = %g, %s'", v, li == 0 ? "tank-treading boundary"
                                           : li == 1 ? "tumbling → swinging" : "points");
    fprintf(fp, "%s", s < t->max_group ? ", \\\n     " : "\n");
  }
}

/* ---- trajectories and the other tables -------------------------------------------- */

static void draw_run(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  int tc = col(t, "t"), ac = col(t, "alpha_D"), thc = col(t, "theta");
  char title[512];
  title_text(j, "run", title, sizeof title);
  fprintf(fp, "set grid\nset multiplot layout 1,3 margins 0.06,0.98,0.14,0.88 spacing 0.08,0 title ");
  cli_plot_gp_string(fp, title);
  fprintf(fp, "\nset xlabel 't (τ = η_0 R_S^3/κ)'\nset ylabel 'α_D'\nplot ");
  gp_data(fp, j);
  fprintf(fp, " using %d:%d with lines lw 1.5 lc rgb '%s' notitle\n", tc, ac, plot_colors[0]);
  fprintf(fp, "set ylabel 'θ / π (unwrapped)'\nplot ");
  gp_data(fp, j);
  fprintf(fp, " using %d:($%d/pi) with lines lw 1.5 lc rgb '%s' notitle\n", tc, thc,
          plot_colors[1]);
  fprintf(fp, "set xlabel 'α_D'\nset ylabel 'θ / π  (mod 1, in [-1/2, 1/2))'\nplot ");
  gp_data(fp, j);
  fprintf(fp, " using %d:(w_ = $%d/pi, w_ - floor(w_ + 0.5)) with points pt 7 ps 0.35 lc rgb "
              "'%s' notitle\nunset multiplot\n", ac, thc, plot_colors[2]);
}

/* One curve of a plain x-y drawing: gnuplot `using` and `with`, legend. */
typedef struct {
  const char *using, *with, *title;
  int per_group;               /* 1: one line per value g of t->groups (the
                                  using tests `g`, title is an expression) */
} xy_series;

static void draw_xy(FILE *fp, const plot_job *j, const char *what, const char *xl,
                    const char *yl, int logx, const xy_series *s, size_t n) {
  int logy = j->kind == PK_TSLINE;
  /* the red-cell legends are long: room for one row per entry below */
  int key_rows = j->kind == PK_RC_TST || j->kind == PK_RC_TABLE1 ? (int)n : 1;
  gp_title(fp, j, what);
  gp_axes_key(fp, xl, yl, logx, logy, key_below, key_rows);
  fprintf(fp, "plot ");
  for (size_t i = 0; i < n; i++) {
    /* one element per group: a line does not join the groups, and no
     * group loses a point to the break */
    if (s[i].per_group) fprintf(fp, "for [g in '%s'] ", j->t->groups);
    gp_data(fp, j);
    int line = strncmp(s[i].with, "lines", 5) == 0;
    fprintf(fp, " using %s with %s%s ", s[i].using, line ? lines_of(j->t) : "",
            s[i].with + (line ? 5 : 0));
    if (s[i].title && s[i].per_group) {
      fprintf(fp, "title %s", s[i].title);
    } else if (s[i].title) {
      fprintf(fp, "title ");
      cli_plot_gp_string(fp, s[i].title);
    } else {
      fprintf(fp, "notitle");
    }
    fprintf(fp, "%s", i + 1 < n ? ", \\\n     " : "\n");
  }
}

/* "A:B" with columns looked up by name (%c placeholders filled in order). */
static const char *using_of(char *buf, size_t len, const plot_table *t, const char *fmt,
                            const char *c1, const char *c2, const char *c3) {
  snprintf(buf, len, fmt, col(t, c1), col(t, c2), col(t, c3));
  return buf;
}

/* The paper's observation points, labelled by their state. */
static void draw_ks(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  char u[2][128];
  xy_series s[] = {
      {using_of(u[0], 128, t, "%d:%d", "eta_in", "shear", NULL), "points pt 7 ps 2", "observations", 0},
      {using_of(u[1], 128, t, "%d:%d:(' '.stname(strcol(%d)))", "eta_in", "shear", "state"),
       "labels left offset char 1,0", NULL, 0}};
  fprintf(fp, "stname(s) = ");
  for (int k = VF_ATTR_UNDECIDED; k <= VF_ATTR_SWINGING_SMOOTH; k++)
    fprintf(fp, "s eq '%d' ? '%s' : ", k, vf_attractor_name(k));
  fprintf(fp, "s\nset offsets graph 0.1, graph 0.3, graph 0.1, graph 0.1\n");
  draw_xy(fp, j, "observation points", "η_{in}*", "γ̇*", 0, s, 2);
}

/* The exact-flow line, or the reset-level reading when the header gives an
 * alpha_reset > 0; turning points marked where there are any. */
static void draw_tsline(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  char u[2][128], title[128], with[64];
  const char *plane = plot_param(t, "plane"), *reset = plot_param(t, "alpha_reset");
  int is_reset = param_num(t, "alpha_reset", 0) > 0;
  if (is_reset)
    snprintf(title, sizeof title, "reset reading: an orbit reaching α_D = %s counts as swinging",
             reset);
  else
    snprintf(title, sizeof title, "tumbling → swinging (exact-flow connection)");
  snprintf(with, sizeof with, "lines lw 2.5 lc rgb '%s'%s", plot_colors[is_reset ? 1 : 0],
           is_reset ? " dt 4" : "");
  char gtitle[320], first[32]; /* the legend names the first half only */
  snprintf(first, sizeof first, "%.*s", (int)strcspn(t->groups, " "), t->groups);
  snprintf(gtitle, sizeof gtitle, "(g eq '%s' ? '%s' : '')", first, title);
  xy_series s[] = {
      {using_of(u[0], 128, t, "%d:(strcol(%d) eq g ? $%d : NaN)", "visc", "half", "shear"), with,
       gtitle, 1},
      {using_of(u[1], 128, t, "%d:($%d == 1 ? $%d : NaN)", "visc", "turning", "shear"),
       "points pt 7 ps 1.5 lc rgb '#000000'", "turning point", 0}};
  /* labelled tics at 1, 2, 5 per decade: the line often spans less than one */
  cli_plot_log_tics(fp, 'y');
  if (t->ts_joined == 3)
    fprintf(fp, "set arrow from %.17g,%.17g to %.17g,%.17g nohead back %s\n", t->ts_join[0],
            t->ts_join[1], t->ts_join[2], t->ts_join[3], with + 6);
  draw_xy(fp, j, is_reset ? "tumbling-to-swinging line, reset reading" : "tumbling-to-swinging line",
          plane && strncmp(plane, "eta-mb", 6) == 0 ? "η_{mb}*" : "η_{in}*", "γ̇*", 0, s,
          t->nturning > 0 ? 2 : 1);
}

static void draw_other(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  char u[4][128];
  switch (j->kind) {
  case PK_FIXED: {
    xy_series s[] = {
        {using_of(u[0], 128, t, "%d:($%d == 1 ? $%d : NaN)", "alpha_D", "stable", "theta"),
         "points pt 7 ps 2 lc rgb '#0072b2'", "stable", 0},
        {using_of(u[1], 128, t, "%d:($%d == 0 ? $%d : NaN)", "alpha_D", "stable", "theta"),
         "points pt 6 ps 2 lw 2 lc rgb '#d55e00'", "unstable", 0}};
    draw_xy(fp, j, "fixed points", "α_D", "θ (rad)", 0, s, 2);
    break;
  }
  case PK_SHAPE: {
    xy_series s[] = {{using_of(u[0], 128, t, "%d:%d", "alpha_D", "F_8pi", NULL),
                      "lines lw 2", "F / 8πκ", 0}};
    draw_xy(fp, j, "shape family", "α_D", "F / 8πκ", 0, s, 1);
    break;
  }
  case PK_INSET: {
    xy_series s[] = {{using_of(u[0], 128, t, "%d:(strcol(%d) eq g ? $%d : NaN)", "alpha_rel",
                               "vstar", "F_8pi"), "lines lw 2", "'V* = '.g", 1}};
    draw_xy(fp, j, "bending energy", "α_D / α_D^{max}", "F / 8πκ", 0, s, 1);
    break;
  }
  case PK_TSLINE: draw_tsline(fp, j); break;
  default: draw_ks(fp, j); break;
  }
}

/* ---- red cells: the tables of `vesflow redcell` --------------------------------- */

/* Keller & Skalak (1982) quote the threshold of their Table 1 cells as
 * 2.8 to 3.2 (data/keller_skalak_1982_thresholds.tsv); the ks-table1 header
 * restates it, the ks-arc header does not. */
#define KS_QUOTED_LO 2.8
#define KS_QUOTED_HI 3.2

/* The quoted threshold range as a grey band behind the lines. */
static void gp_ks_band(FILE *fp, const plot_table *t) {
  double lo = param_num(t, "ks_table1_lambda_lo", KS_QUOTED_LO);
  double hi = param_num(t, "ks_table1_lambda_hi", KS_QUOTED_HI);
  /* %.15g: the quoted decimals as written (2.8, not 2.7999999999999998) */
  fprintf(fp, "set object 1 rect from graph 0, first %.15g to graph 1, first %.15g "
              "fc rgb '#dddddd' fs solid 0.5 noborder behind\n", lo, hi);
  fprintf(fp, "set label 1 'Keller and Skalak: %g to %g' at graph 0.02, first %.15g "
              "offset 0,-0.8 font ',11'\n", lo, hi, hi);
}

/* ks-arc: lambda_c = eta_in/eta0 at B = 1 (Keller-Skalak) along the arc of
 * ellipsoids at V*, against r3 = a3/a1, one line per root of the arc. */
static void draw_rc_arc(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  char u[2][128];
  xy_series s[] = {
      {using_of(u[0], 128, t, "%d:(strcol(%d) ne 'lower' ? $%d : NaN)", "r3", "root", "eta_in_c"),
       "lines lw 2.5 lc rgb '#0072b2'", "vesflow, upper root (from a3 = a1)", 0},
      {using_of(u[1], 128, t, "%d:(strcol(%d) ne 'upper' ? $%d : NaN)", "r3", "root", "eta_in_c"),
       "lines lw 2.5 lc rgb '#d55e00'", "vesflow, lower root (fold to prolate)", 0}};
  gp_ks_band(fp, t);
  draw_xy(fp, j, "Keller-Skalak threshold along the red-cell-like arc",
          "r3 = a3/a1 (a1 ≥ a3 ≥ a2; a3 along the vorticity)", "threshold λ_c = η_{in}/η_0 (B = 1)",
          0, s, 2);
}

/* ks-table1: the threshold of each row of Keller & Skalak's Table 1, from
 * their axes and from the model's arc member, against r3 = a3/a1; their
 * quoted range as a band and their oblate-end value as a symbol. */
static void draw_rc_table1(FILE *fp, const plot_job *j) {
  const plot_table *t = j->t;
  char u[4][128], quoted[2][160];
  double r3 = param_num(t, "ks_oblate_r3", NAN), lc = param_num(t, "ks_oblate_lambda_c", NAN);
  double r2 = param_num(t, "ks_oblate_r2", NAN), lm = param_num(t, "ks_oblate_eta_in_c_model", NAN);
  snprintf(u[2], 128, "(%.15g):(%.15g) every ::0::0", r3, lc); /* one point each */
  snprintf(u[3], 128, "(%.17g):(%.17g) every ::0::0", r3, lm);
  snprintf(quoted[0], 160, "oblate cell r2 = %g: Keller and Skalak's λ_c = %g", r2, lc);
  snprintf(quoted[1], 160, "oblate cell r2 = %g: vesflow λ_c = %.4g", r2, lm);
  xy_series s[] = {
      {using_of(u[0], 128, t, "($%d/$%d):%d", "a3", "a1", "eta_in_c_data"),
       "points pt 7 ps 1.6 lc rgb '#000000'", "their axes (Table 1 rows)", 0},
      {using_of(u[1], 128, t, "($%d/$%d):%d", "a3_model", "a1_model", "eta_in_c_model"),
       "linespoints pt 6 ps 2 lw 2 lc rgb '#0072b2'", "vesflow arc member at V* (same a3/a1)", 0},
      {u[2], "points pt 5 ps 1.6 lc rgb '#d55e00'", quoted[0], 0},
      {u[3], "points pt 4 ps 2.4 lw 2 lc rgb '#009e73'", quoted[1], 0}};
  gp_ks_band(fp, t);
  fprintf(fp, "set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n");
  draw_xy(fp, j, "Keller-Skalak Table 1: threshold per row", "r3 = a3/a1",
          "threshold λ_c = η_{in}/η_0 (B = 1)", 0, s,
          isfinite(r2) && isfinite(r3) && isfinite(lc) && isfinite(lm) ? 4 : 2);
}

/* One tst panel: measured symbols (error bars where the table has them),
 * the model with the table's eta_m and with eta_m = 0; a column without a
 * number (the old cells' '-') is left out, a column with gaps drawn as
 * symbols only. */
static int tst_panel(xy_series *s, char u[][128], const plot_table *t, const char *const c[4]) {
  static const char *const what[3] = {"measured (Tran-Son-Tay et al. 1984)",
                                      "model, η_m of the table", "model, η_m = 0"};
  static const char *const style[3][2] = {
      {"points pt 7 ps 1.4 lc rgb '#000000'", "yerrorbars pt 7 ps 1.4 lc rgb '#000000'"},
      {"points pt 5 ps 1.6 lc rgb '#0072b2'", "linespoints pt 5 lw 2 lc rgb '#0072b2'"},
      {"points pt 4 ps 1.6 lc rgb '#d55e00'", "linespoints pt 4 lw 2 dt 2 lc rgb '#d55e00'"}};
  int n = 0, gc = col(t, "gamma");
  for (int i = 0; i < 3; i++) {
    int yc = col(t, c[i + 1]), sd = i == 0 ? col(t, c[0]) : 0;
    long num = yc ? t->numeric[yc - 1] : 0;
    if (num == 0) continue;
    int bars = i == 0 && sd && t->numeric[sd - 1] > 0, full = i > 0 && num == t->nrows;
    if (bars) snprintf(u[n], 128, "%d:%d:%d", gc, yc, sd);
    else snprintf(u[n], 128, "%d:%d", gc, yc);
    s[n] = (xy_series){u[n], style[i][bars || full], what[i], 0};
    n++;
  }
  return n;
}

/* tst-young, tst-old: tank-treading frequency and inclination against the
 * shear rate, side by side. */
static void draw_rc_tst(FILE *fp, const plot_job *j) {
  static const char *const fc[4] = {"f_sd", "f_data", "f_model", "f_model_mb0"};
  static const char *const tc[4] = {"", "theta_data", "theta_model", "theta_model_mb0"};
  const char *table = plot_param(j->t, "table");
  char title[256], u[3][128];
  xy_series s[3];
  snprintf(title, sizeof title, "%s: red cells in shear and the fixed-ellipsoid Keller-Skalak "
           "model, λ = η_{in}/η_0 = %.4g", table, param_num(j->t, "lambda", NAN));
  fprintf(fp, "set datafile missing '-'\nset multiplot layout 1,2 title ");
  cli_plot_gp_string(fp, title);
  fprintf(fp, "\n");
  int n = tst_panel(s, u, j->t, fc);
  if (n > 0) draw_xy(fp, j, "tank-treading frequency", "shear rate γ̇ (1/s)", "f (rad/s)", 0, s,
                     (size_t)n);
  n = tst_panel(s, u, j->t, tc);
  if (n > 0) draw_xy(fp, j, "inclination", "shear rate γ̇ (1/s)", "θ (degrees)", 0, s, (size_t)n);
  fprintf(fp, "unset multiplot\n");
}

static void write_plot_script(FILE *fp, size_t dlen, int cairo, const void *ctx) {
  const plot_job *j = ctx;
  int wide = j->kind == PK_RUN || j->kind == PK_RC_TST, tall = j->kind == PK_CYCLES;
  cli_plot_preamble(fp, j->png, dlen, cairo, wide ? 1500 : 1000, wide ? 520 : tall ? 900 : 650);
  switch (j->kind) {
  case PK_RUN: draw_run(fp, j); break;
  case PK_BRANCH: case PK_ENG_BRANCH: case PK_ENG_PO: draw_branch(fp, j); break;
  case PK_SPECIAL: case PK_ENG_SPECIAL: case PK_ENG_SPECIAL2: case PK_ENG_POSPECIAL:
    draw_special(fp, j);
    break;
  case PK_ENG_CURVE2: draw_curve2(fp, j); break;
  case PK_BD_CURVES: draw_boundary(fp, j); break;
  case PK_BD_SPECIAL: draw_bd_special(fp, j); break;
  case PK_CYCLES: draw_cycles(fp, j); break;
  case PK_CYC_SPECIAL: draw_special(fp, j); break;
  case PK_COMPARE: draw_compare(fp, j); break;
  case PK_SWEEP: draw_sweep(fp, j); break;
  case PK_PHASE: draw_phase(fp, j); break;
  case PK_RC_ARC: draw_rc_arc(fp, j); break;
  case PK_RC_TABLE1: draw_rc_table1(fp, j); break;
  case PK_RC_TST: draw_rc_tst(fp, j); break;
  default: draw_other(fp, j); break;
  }
  fprintf(fp, "set output\n");
}

/* FILE.tsv -> FILE.png (newly allocated). */
static char *default_png(const char *data) {
  size_t n = strlen(data);
  if (n > 4 && strcmp(data + n - 4, ".tsv") == 0) n -= 4;
  char *p = malloc(n + 5);
  if (p) memcpy(p, data, n), memcpy(p + n, ".png", 5);
  return p;
}

/* path as the script in the image's directory can name it (newly allocated). */
static char *seen_from(const char *path, const char *png) {
  size_t dlen = cli_plot_dir_len(png);
  const char *s = cli_plot_seen_from(path, png, dlen);
  if (s) return strdup(s);
  /* both relative, the image's directory going down only: "../" per level,
   * so that the folder can be moved with its script */
  int up = 0, down_only = path[0] != '/' && png[0] != '/';
  for (size_t i = 0; down_only && i < dlen; i++) {
    if (png[i] == '/' && i > 0 && png[i - 1] != '/') up++;
    if (png[i] == '.' && (i == 0 || png[i - 1] == '/') && (png[i + 1] == '.' || png[i + 1] == '/'))
      down_only = 0;
  }
  if (!down_only) return realpath(path, NULL);
  char *rel = malloc(3 * (size_t)up + strlen(path) + 1);
  if (!rel) return NULL;
  rel[0] = '\0';
  for (int i = 0; i < up; i++) strcat(rel, "../");
  return strcat(rel, path);
}

/* The boundary table beside path: X_curves.tsv <-> X_special.tsv. */
static char *boundary_sibling(const char *path, int want_special) {
  const char *from = want_special ? "_curves.tsv" : "_special.tsv";
  const char *to = want_special ? "_special.tsv" : "_curves.tsv";
  size_t n = strlen(path), nf = strlen(from);
  if (n < nf || strcmp(path + n - nf, from) != 0) return NULL;
  char *s = malloc(n - nf + strlen(to) + 1);
  if (!s) return NULL;
  memcpy(s, path, n - nf);
  strcpy(s + n - nf, to);
  if (access(s, R_OK) != 0) {
    free(s);
    return NULL;
  }
  return s;
}

/* Column numbers of the special table's visc, shear and type for labels. */
static void sibling_columns(plot_job *j, const char *special_path) {
  plot_table st = {.eng_k = 0};
  plot_kind k;
  if (read_table(special_path, &st, &k) == 0 && k == PK_BD_SPECIAL) {
    snprintf(j->sib_x, sizeof j->sib_x, "%d", col(&st, "visc"));
    snprintf(j->sib_y, sizeof j->sib_y, "$%d", col(&st, "shear"));
    snprintf(j->sib_lab, sizeof j->sib_lab, "sptype(strcol(%d))", col(&st, "type"));
  } else {
    j->sibling = NULL;
  }
  plot_table_free(&st);
}

/* compare: its special points are rows of the table itself (kind BT, ...). */
static void compare_columns(plot_job *j) {
  snprintf(j->sib_x, sizeof j->sib_x, "%d", col(j->t, "visc"));
  snprintf(j->sib_y, sizeof j->sib_y, "$%d", col(j->t, "shear"));
  snprintf(j->sib_lab, sizeof j->sib_lab, "sptype(strcol(%d))", col(j->t, "kind"));
}

/* The columns a drawing reads exist (a header that names the command but
 * lacks them is refused as unknown). */
static int columns_ok(const plot_table *t, plot_kind k) {
  switch (k) {
  case PK_BRANCH: case PK_SPECIAL: case PK_CYC_SPECIAL: return col(t, plot_param(t, "vary")) > 0;
  case PK_CYCLES: return col(t, plot_param(t, "vary")) > 0 && has(t, "branch", "label");
  case PK_COMPARE: return has(t, "boundary", "shear") && t->nmodels > 0;
  case PK_ENG_BRANCH: return t->eng_np > 0 && t->eng_k >= 0 && t->ncols >= 3 + t->eng_np &&
                             col(t, "n_unstable") && col(t, "label");
  case PK_ENG_PO: return t->eng_np > 0 && t->eng_k >= 0 && t->ncols >= 5 + t->eng_np &&
                         col(t, "n_unstable") && col(t, "label");
  case PK_ENG_SPECIAL: return t->eng_np > 0 && t->eng_k >= 0 && t->ncols >= 5 + t->eng_np;
  case PK_ENG_CURVE2: return t->ncols >= 4 && col(t, "label");
  case PK_ENG_SPECIAL2: return t->ncols >= 6;
  case PK_ENG_POSPECIAL: return t->eng_np > 0 && t->eng_k >= 0 && t->ncols >= 6 + t->eng_np;
  case PK_BD_CURVES: return has(t, "curve", "boundary") && has(t, "shear", NULL);
  case PK_BD_SPECIAL: return has(t, "shear", NULL);
  case PK_SWEEP: return has(t, "bistable", NULL);
  case PK_PHASE: return has(t, "vstar", NULL);
  case PK_RC_ARC: return has(t, "r3", "eta_in_c") && has(t, "root", NULL);
  case PK_RC_TABLE1: return has(t, "a1", "a3") && has(t, "eta_in_c_data", "eta_in_c_model");
  case PK_RC_TST: return has(t, "gamma", "f_data") && has(t, "theta_data", "f_model_mb0") &&
                         has(t, "theta_model_mb0", NULL);
  default: return k != PK_UNKNOWN;
  }
}

/* argv without the one positional argument (the table), which goes to *data.
 * Returns the new argc, -1 if there are two positional arguments. */
static int split_positional(int argc, char **argv, char **rest, const char **data) {
  int n = 0;
  *data = NULL;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    int takes_value = strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0;
    if (i == 0 || a[0] == '-') {
      rest[n++] = argv[i];
      if (takes_value && i + 1 < argc) rest[n++] = argv[++i];
    } else if (*data) {
      return -1;
    } else {
      *data = a;
    }
  }
  rest[n] = NULL;
  return n;
}

typedef struct {
  const char *data, *png;
} plot_args;

static int parse_plot(const cli_command *cmd, int argc, char **argv, plot_args *a) {
  cli_option opts[] = {
      {"output", 'o', CLI_OPT_STRING, "FILE", "the image (PNG; its gnuplot script goes "
       "next to it as .gp); default: the table's name with .png", 0, 0, 0, NULL, &a->png, 0, 0,
       "", 0, NULL}};
  char **rest = calloc((size_t)argc + 1, sizeof *rest);
  if (!rest) return CLI_PARSE_ERROR;
  int n = split_positional(argc, argv, rest, &a->data);
  int r = n < 0 ? CLI_PARSE_ERROR : cli_parse(cmd, opts, 1, n, rest);
  free(rest);
  if (n < 0) cli_error(cmd, "one table at a time: usage vesflow plot FILE.tsv [-o FILE.png]");
  else if (r == CLI_PARSE_OK && !a->data)
    cli_error(cmd, "FILE.tsv: missing (usage vesflow plot FILE.tsv [-o FILE.png])");
  return r == CLI_PARSE_OK && !a->data ? CLI_PARSE_ERROR : r;
}

/* The commands whose tables plot draws (those recognised by their header's
 * command; a few figure tables are recognised by their columns). */
#define DRAWN_LIST "run, continue, boundary, cycles, compare, sweep, phase-diagram, " \
                   "fixed-points, shape, tsline, redcell, paper"

static int drawn_command(const char *s) {
  char item[80];
  snprintf(item, sizeof item, ", %s,", s);
  return strlen(s) < 64 && strstr(", " DRAWN_LIST ",", item) != NULL;
}

/* Refuse what cannot be drawn or written, before any work: exit 2. */
static int check_inputs(const cli_command *cmd, const plot_args *a, const char *png,
                        plot_table *t, plot_kind *kind) {
  char err[512];
  if (read_table(a->data, t, kind) != 0) {
    cli_error(cmd, "FILE.tsv: cannot read '%s': %s", a->data, strerror(errno));
    return CLI_EXIT_USAGE;
  }
  if (*kind == PK_UNKNOWN && t->source[0] && strncmp(t->source, "cont-", 5) != 0 &&
      !drawn_command(t->source)) {
    cli_error(cmd, "%s: tables of 'vesflow %s' are not drawn (drawn: %s)", a->data, t->source,
              DRAWN_LIST);
    return CLI_EXIT_USAGE;
  }
  if (*kind == PK_UNKNOWN || !columns_ok(t, *kind)) {
    cli_error(cmd, "FILE.tsv: '%s' is not a table vesflow writes (needs a '# vesflow "
              "<version> <command>' or '# cont-...' header naming its columns)", a->data);
    return CLI_EXIT_USAGE;
  }
  if (t->nplot == 0) { /* a valid table with nothing to draw: no drawing */
    char xn[128], yn[128];
    snprintf(xn, sizeof xn, "%s", t->pc[0] > 0 ? t->col[t->pc[0] - 1] : "x");
    snprintf(yn, sizeof yn, "%s", t->pc[1] > 0 ? t->col[t->pc[1] - 1] : "y");
    if (t->nrows == 0) cli_error(cmd, "%s: nothing to draw: the table has no data rows", a->data);
    else cli_error(cmd, "%s: nothing to draw: no row has numbers in both '%s' and '%s'",
                   a->data, xn, yn);
    return CLI_EXIT_NUMERIC;
  }
  if (cli_output_same_file(png, a->data)) {
    cli_error(cmd, "-o: '%s' is the table itself", png);
    return CLI_EXIT_USAGE;
  }
  if (cli_output_probe(png, err, sizeof err) != 0) {
    cli_error(cmd, "-o: %s", err);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* Boundary tables come in pairs: the curves are drawn with the special
 * points of the other table when it is there, whichever of the two is
 * named.  *table becomes the curves table if the special one was named
 * (t and *kind re-read), *special the special-point table or NULL. */
static void boundary_pair(const char *named, plot_table *t, plot_kind *kind, char **table,
                          char **special) {
  *table = strdup(named);
  *special = NULL;
  if (*kind == PK_BD_CURVES) {
    *special = boundary_sibling(named, 1);
  } else if (*kind == PK_BD_SPECIAL) {
    char *curves = boundary_sibling(named, 0);
    plot_table ct = {.eng_k = -1};
    plot_kind ck;
    if (curves && read_table(curves, &ct, &ck) == 0 && ck == PK_BD_CURVES && ct.nrows > 0) {
      plot_table_free(t);
      *t = ct;
      *kind = ck;
      *special = *table;
      *table = curves;
      return;
    }
    plot_table_free(&ct);
    free(curves);
  }
}

/* ---- phase diagrams: the drawing of `vesflow phase-diagram` itself ------------ */

static const char *const pd_columns[8] = {"vstar", "line", "series", "visc",
                                          "shear", "label", "flag", "ref_shear"};

/* The rows in the column order pd_plot reads (cmd_phase_diagram_plot.c);
 * label, flag and ref_shear default to 0 where a row has none. */
static vf_fig_table *phase_rows(const char *path, const plot_table *t) {
  int c[8];
  for (int k = 0; k < 8; k++) c[k] = col(t, pd_columns[k]);
  vf_fig_table *ft = vf_fig_table_alloc(8, pd_columns);
  FILE *fp = ft ? fopen(path, "r") : NULL;
  char *line = NULL;
  size_t cap = 0;
  int ok = fp != NULL;
  while (ok && getline(&line, &cap, fp) > 0) {
    if (line[0] == '#') continue;
    double row[8];
    int bad = 0;
    for (int k = 0; k < 8; k++) {
      row[k] = field(line, c[k]);
      if (!isfinite(row[k]) && k < 5) bad = 1;
      if (!isfinite(row[k])) row[k] = 0;
    }
    if (!bad && row[4] > 0) ok = vf_fig_table_append(ft, row) == 0;
  }
  free(line);
  if (fp) fclose(fp);
  if (!ok) vf_fig_table_free(ft);
  return ok ? ft : NULL;
}

/* What the drawing needs of the command's options, from the header (the
 * box, plane, fixed viscosity, f3, reset level) and the rows (the V*). */
static void phase_options(const plot_table *t, const vf_fig_table *ft, pd_options *o) {
  memset(o, 0, sizeof *o);
  vf_pd_params_default(&o->pd);
  const char *plane = plot_param(t, "plane"), *f3 = plot_param(t, "f3");
  o->plane = plane && strncmp(plane, "eta-mb", 6) == 0;
  o->pd.plane = o->plane ? VF_BD_PLANE_ETA_MB : VF_BD_PLANE_ETA_IN;
  o->pd.fixed_visc = param_num(t, o->plane ? "eta_in" : "eta_mb", o->plane ? 1 : 0);
  o->pd.f3 = f3 && strcmp(f3, "full") == 0 ? VF_F3_FULL : VF_F3_DEVIATORIC;
  o->pd.alpha_reset = param_num(t, "alpha_reset", o->pd.alpha_reset);
  double box[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (size_t i = 0; i < vf_fig_table_nrow(ft); i++) {
    double v = vf_fig_table_get(ft, i, 0), x = vf_fig_table_get(ft, i, 3);
    double y = vf_fig_table_get(ft, i, 4);
    box[0] = fmin(box[0], x), box[1] = fmax(box[1], x);
    box[2] = fmin(box[2], y), box[3] = fmax(box[3], y);
    size_t k = 0;
    while (k < o->nv && o->vstar[k] != v) k++;
    if (k == o->nv && o->nv < PD_MAX_VSTAR) o->vstar[o->nv++] = v;
  }
  o->pd.visc_lo = param_num(t, "visc_lo", box[0]);
  o->pd.visc_hi = param_num(t, "visc_hi", box[1]);
  o->pd.shear_lo = param_num(t, "shear_lo", box[2]);
  o->pd.shear_hi = param_num(t, "shear_hi", box[3]);
  if (!(o->pd.visc_lo < o->pd.visc_hi)) o->pd.visc_lo -= 0.5, o->pd.visc_hi += 0.5;
  if (!(o->pd.shear_lo < o->pd.shear_hi)) o->pd.shear_lo /= 2, o->pd.shear_hi *= 2;
}

static int render_phase(const cli_command *cmd, const char *table, const char *png,
                        const plot_table *t) {
  vf_fig_table *ft = phase_rows(table, t);
  char *abs = cli_plot_seen_from(table, png, cli_plot_dir_len(png)) ? NULL
                                                                    : realpath(table, NULL);
  int rc = CLI_EXIT_NUMERIC;
  if (!ft || vf_fig_table_nrow(ft) == 0) {
    cli_error(cmd, "%s: nothing to draw: no row with a viscosity and a shear > 0", table);
  } else {
    pd_options o;
    phase_options(t, ft, &o);
    rc = pd_plot(cmd, &o, ft, abs ? abs : table, png);
  }
  free(abs);
  vf_fig_table_free(ft);
  return rc;
}

/* The paper's Fig. 2 and Fig. 3 tables: the paper's own drawings
 * (cli_figplot.h), one table at a time. */
static int render_paper_figure(const cli_command *cmd, const char *table, const char *png,
                               const plot_table *t, plot_kind kind) {
  char *abs = cli_plot_seen_from(table, png, cli_plot_dir_len(png)) ? NULL
                                                                    : realpath(table, NULL);
  const char *path = abs ? abs : table;
  plot_job j = {.png = png, .kind = kind, .t = t};
  char title[512], err[512];
  title_text(&j, kind == PK_FIG2 ? "tumbling frequency" : "oscillation amplitudes", title,
             sizeof title);
  double eta_mb = param_num(t, "eta_mb", 0);
  int r = kind == PK_FIG2 ? cli_figplot_fig2(png, &path, &eta_mb, 1, title, err, sizeof err)
                          : cli_figplot_fig3(png, path, title, err, sizeof err);
  if (r != 0) cli_error(cmd, "%s", err);
  free(abs);
  return r == 0 ? CLI_EXIT_OK : CLI_EXIT_NUMERIC;
}

static int render(const cli_command *cmd, const char *named, const char *png, plot_table *t,
                  plot_kind kind) {
  if (kind == PK_PHASE) return render_phase(cmd, named, png, t);
  if (kind == PK_FIG2 || kind == PK_FIG3) return render_paper_figure(cmd, named, png, t, kind);
  char *table = NULL, *special = NULL, err[512];
  boundary_pair(named, t, &kind, &table, &special);
  plot_job j = {.png = png, .kind = kind, .t = t};
  char *data = table ? seen_from(table, png) : NULL;
  char *sib = special ? seen_from(special, png) : NULL;
  j.data = data;
  j.sibling = sib;
  if (sib || kind == PK_BD_SPECIAL) sibling_columns(&j, sib ? special : table);
  if (kind == PK_COMPARE) compare_columns(&j);
  int rc = CLI_EXIT_OK;
  if (!data) rc = CLI_EXIT_NUMERIC, snprintf(err, sizeof err, "cannot resolve '%s'", named);
  else if (cli_plot_render(png, write_plot_script, &j, err, sizeof err) != 0)
    rc = CLI_EXIT_NUMERIC;
  if (rc != CLI_EXIT_OK) cli_error(cmd, "%s", err);
  free(data);
  free(sib);
  free(table);
  free(special);
  return rc;
}

int cli_cmd_plot(const cli_command *self, int argc, char **argv) {
  plot_args a = {NULL, NULL};
  int r = parse_plot(self, argc, argv, &a);
  if (r != CLI_PARSE_OK) return r == CLI_PARSE_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE;
  char *png = a.png ? strdup(a.png) : default_png(a.data);
  plot_table t = {.eng_k = -1};
  plot_kind kind = PK_UNKNOWN;
  int rc = png ? check_inputs(self, &a, png, &t, &kind) : CLI_EXIT_NUMERIC;
  if (rc == CLI_EXIT_OK) rc = render(self, a.data, png, &t, kind);
  free(png);
  plot_table_free(&t);
  return rc;
}
