/* src/cli/cmd_redcell_tst.c -- `vesflow redcell --table tst-young|tst-old`:
 * the fixed-shape Keller-Skalak tank-treading frequency and inclination of
 * the red cells measured by Tran-Son-Tay, Sutera & Rao (1984), with their
 * axes at each shear rate, beside the measured values (redcell.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli_model.h"
#include "cmd_redcell.h"
#include "vesflow/redcell.h"
#include "vesflow/status.h"

#define DEG (180.0 / 3.14159265358979323846)

static const char *const tst_columns[] = {
    "gamma", "f_data", "f_sd", "a", "b", "c", "theta_data", "f_model", "theta_model",
    "f_model_mb0", "theta_model_mb0", "eta_m_data", "eta_m_fit", "eta_mb", "theta_eq10"};
#define TST_NCOL (sizeof tst_columns / sizeof tst_columns[0])

/* The measured row: shear, f and, where stated, the axes and angle. */
typedef struct {
  double gamma, f, f_sd, abc[3], theta, eta_m;
  int has_sd, has_axes, has_eta_m;
} tst_row;

/* The old-cell file states (a, b, c, theta) only at the two ends of the
 * shear range, in its header: "(a, b, c, theta) = (..) to (..)". */
static int note_axes(const rc_data *d, double ends[2][4]) {
  const char *p = strstr(d->header, "(a, b, c, theta) = (");
  if (!p) return 0;
  return sscanf(p + strlen("(a, b, c, theta) = ("), "%lf, %lf, %lf, %lf) to (%lf, %lf, %lf, %lf)",
                &ends[0][0], &ends[0][1], &ends[0][2], &ends[0][3], &ends[1][0], &ends[1][1],
                &ends[1][2], &ends[1][3]) == 8;
}

static int read_row(const rc_data *d, size_t i, int have_ends, double ends[2][4], tst_row *r) {
  memset(r, 0, sizeof *r);
  if (rc_data_num(d, i, "gamma", &r->gamma) || rc_data_num(d, i, "f", &r->f)) return -1;
  r->has_sd = rc_data_num(d, i, "f_sd", &r->f_sd) == 0;
  r->has_eta_m = rc_data_num(d, i, "eta_m", &r->eta_m) == 0;
  r->has_axes = rc_data_num(d, i, "a", &r->abc[0]) == 0 && rc_data_num(d, i, "b", &r->abc[1]) == 0 &&
                rc_data_num(d, i, "c", &r->abc[2]) == 0 && rc_data_num(d, i, "theta", &r->theta) == 0;
  if (!r->has_axes && have_ends && (i == 0 || i + 1 == d->nrows)) {
    const double *e = ends[i == 0 ? 0 : 1];
    r->abc[0] = e[0], r->abc[1] = e[1], r->abc[2] = e[2], r->theta = e[3];
    r->has_axes = 1;
  }
  if (!(r->gamma > 0 && r->f > 0)) return -1;
  return 0;
}

/* Model values of one row (only with axes). */
typedef struct {
  vf_redcell_state with_mb, no_mb;
  double eta_mb, eta_m_fit, r_s, theta_eq10;
  int has_fit;
} tst_model;

static int model_row(const vf_surface_quad *q, const rc_options *o, const tst_row *r,
                     tst_model *m) {
  vf_ellipsoid g;
  double lam = o->eta_in_cp / o->eta_out_cp, a = r->abc[0], b = r->abc[1];
  int st = vf_ellipsoid_eval(r->abc[0], r->abc[1], r->abc[2], &g);
  if (st) return st;
  m->r_s = g.r_s; /* um */
  /* eta_mb* = eta_m/(eta0 R_S): eta_m in 1e-4 dyn s/cm, eta0 in cP = 1e-2 P, R_S in 1e-4 cm */
  m->eta_mb = r->has_eta_m ? 100.0 * r->eta_m / (o->eta_out_cp * m->r_s) : 0.0;
  vf_redcell_visc v = {lam, m->eta_mb, (vf_f3_reading)o->f3}, v0 = {lam, 0.0, (vf_f3_reading)o->f3};
  if ((st = vf_redcell_eval(q, r->abc, &v, &m->with_mb))) return st;
  if ((st = vf_redcell_eval(q, r->abc, &v0, &m->no_mb))) return st;
  double mb = 0;
  m->has_fit = vf_redcell_eta_mb_of_nu(&m->no_mb, lam, r->f / r->gamma, &mb) == VF_SUCCESS;
  m->eta_m_fit = mb * o->eta_out_cp * m->r_s / 100.0;
  /* the paper's Eq. (10) with the measured f: the angle the kinematics imply */
  double c2 = (a * a + b * b - 4.0 * a * b * r->f / r->gamma) / (a * a - b * b);
  m->theta_eq10 = fabs(c2) <= 1.0 ? 0.5 * acos(c2) * DEG : NAN;
  return VF_SUCCESS;
}

static int write_row(cli_tsv *w, const tst_row *r, const tst_model *m) {
  int ax = r->has_axes, tt = ax && m->with_mb.tank_treading, t0 = ax && m->no_mb.tank_treading;
  int mb = ax && r->has_eta_m && tt;
  cli_tsv_cell c[TST_NCOL] = {
      cli_tsv_num(r->gamma), cli_tsv_num(r->f), cli_tsv_opt(r->f_sd, r->has_sd),
      cli_tsv_opt(r->abc[0], ax), cli_tsv_opt(r->abc[1], ax), cli_tsv_opt(r->abc[2], ax),
      cli_tsv_opt(r->theta, ax),
      cli_tsv_opt(m->with_mb.nu_shear * r->gamma, mb), cli_tsv_opt(m->with_mb.theta * DEG, mb),
      cli_tsv_opt(m->no_mb.nu_shear * r->gamma, t0), cli_tsv_opt(m->no_mb.theta * DEG, t0),
      cli_tsv_opt(r->eta_m, r->has_eta_m), cli_tsv_opt(m->eta_m_fit, ax && m->has_fit),
      cli_tsv_opt(m->eta_mb, ax && r->has_eta_m), cli_tsv_opt(m->theta_eq10, ax && isfinite(m->theta_eq10))};
  return cli_tsv_row_cells(w, c);
}

static int tst_header(cli_tsv *w, const rc_options *o, const rc_data *d, int young, int ends) {
  int bad = cli_tsv_header(w, "redcell");
  bad |= cli_tsv_param_text(w, "table", young ? "tst-young" : "tst-old");
  bad |= cli_tsv_param(w, "eta_out_cP", o->eta_out_cp);
  bad |= cli_tsv_param(w, "eta_in_cP", o->eta_in_cp);
  bad |= cli_tsv_param(w, "lambda", o->eta_in_cp / o->eta_out_cp);
  bad |= cli_tsv_param_text(w, "f3", cli_f3_names[o->f3]);
  bad |= cli_tsv_param_text(w, "data", d->path);
  bad |= cli_tsv_comment(w, "model: the fixed ellipsoid (a, b in the shear plane, c along the "
                            "vorticity) of each row, Keller-Skalak B with eta_in/eta0 = lambda "
                            "and eta_mb* = eta_m/(eta0 R_S), R_S of that ellipsoid");
  bad |= cli_tsv_comment(w, "f_model, theta_model: with the row's eta_m; *_mb0: eta_m = 0; "
                            "eta_m_fit: the eta_m at which the model's f equals f_data; theta_eq10: "
                            "the angle of the paper's Eq. (10) with f_data");
  if (!young)
    bad |= cli_tsv_comment(w, "old cells: axes stated only at the ends of the shear range (%s); "
                              "model columns '-' elsewhere", ends ? "from the file's header" : "not found");
  bad |= cli_tsv_comment(w, "units: gamma 1/s; f rad/s; a b c um; theta degrees; eta_m "
                            "1e-4 dyn s/cm; eta_mb dimensionless");
  bad |= cli_tsv_columns(w, tst_columns, TST_NCOL);
  return bad ? -1 : 0;
}

int rc_write_tst(const cli_command *cmd, cli_tsv *w, const rc_options *o,
                 const rc_data *d, int young) {
  double ends[2][4];
  int st, have_ends = note_axes(d, ends);
  vf_surface_quad *q = vf_surface_quad_alloc(96, 96, &st);
  if (!q) {
    cli_error(cmd, "surface quadrature: %s", vf_strerror(st));
    return CLI_EXIT_NUMERIC;
  }
  int code = tst_header(w, o, d, young, have_ends) == 0 ? CLI_EXIT_OK : CLI_EXIT_NUMERIC;
  if (code != CLI_EXIT_OK) cli_error(cmd, "header: %s", cli_tsv_message(w));
  for (size_t i = 0; code == CLI_EXIT_OK && i < d->nrows; i++) {
    tst_row r;
    tst_model m;
    memset(&m, 0, sizeof m);
    st = read_row(d, i, have_ends, ends, &r) ? VF_EINVAL : VF_SUCCESS;
    if (st == VF_SUCCESS && r.has_axes) st = model_row(q, o, &r, &m);
    if (st != VF_SUCCESS || write_row(w, &r, &m) != 0) {
      cli_error(cmd, "'%s' row %zu: %s (%zu rows written)", d->path, i + 1,
                st ? vf_strerror(st) : cli_tsv_message(w), cli_tsv_rows(w));
      cli_tsv_comment(w, "error: stopped after %zu rows", cli_tsv_rows(w));
      code = CLI_EXIT_NUMERIC;
    }
  }
  vf_surface_quad_free(q);
  return code;
}
