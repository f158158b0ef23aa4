/* test_eq_ab.c -- the A->B reaction (docs/benchmarks.md "ab"): equilibrium
 * continuation in Da at B = 14, 16, 17 (beta = 3), both directions; every
 * fold and Hopf point against the closed forms
 *   fold:  B u1^2 - B u1 + (1+beta) = 0,
 *   Hopf:  B u1^2 - (B+beta+1) u1 + (beta+2) = 0  (det J > 0),
 *   u2 = B u1/(1+beta),  Da = u1 e^{-u2}/(1-u1),
 * l1 against the benchmark table (1e-3 relative), and l1 with finite-
 * difference B, C against l1 with the exact multilinear forms. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eq_helpers.h"
#include "ab_problem.h"

#define BETA 3.0

/* p = (Da, B, beta) */

typedef struct {
  double Da, u1, u2;
} ab_pt;

static ab_pt closed_form(double B, double u1) {
  ab_pt r;
  r.u1 = u1;
  r.u2 = B * u1 / (1 + BETA);
  r.Da = u1 * exp(-r.u2) / (1 - u1);
  return r;
}

/* Roots in (0,1) of a u^2 + b u + c = 0 into u[]; returns how many. */
static int roots01(double a, double b, double c, double *u) {
  double d = b * b - 4 * a * c;
  int m = 0;
  if (d <= 0) return 0; /* a double root (B = 16: the cusp) is no fold */
  for (int s = -1; s <= 1; s += 2) {
    double r = (-b + s * sqrt(d)) / (2 * a);
    if (r > 0 && r < 1) u[m++] = r;
  }
  return m;
}

/* u1 on the upper branch (u1 > 0.7, Da increasing there) with Da(u1) = Da. */
static double u1_of_high_Da(double B, double Da) {
  double lo = 0.7, hi = 1 - 1e-12;
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    if (closed_form(B, mid).Da < Da) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

static int hopf_det_positive(double B, ab_pt h) {
  double x[2] = {h.u1, h.u2}, p[3] = {h.Da, B, BETA}, J[4];
  ab_jac(x, p, J, NULL);
  return J[0] * J[3] - J[1] * J[2] > 0;
}

/* Benchmark l1 (table) for a Hopf point at u1, or NAN if not tabulated. */
static double table_l1(double B, double u1) {
  static const double tab[][3] = {{14, 0.4059553721, 1.552},
                                  {14, 0.8797589136, -0.3592},
                                  {16, 0.3454915028, 4.458},
                                  {17, 0.3220624817, 7.543},
                                  {17, 0.9132316359, -0.4012}};
  for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++)
    if (tab[i][0] == B && fabs(tab[i][1] - u1) < 1e-8) return tab[i][2];
  return NAN;
}

static void check_point(check_tally *T, const cont_eq *b, int type,
                        ab_pt want, const char *tag) {
  int s = find_special(b, type, want.Da);
  if (!check_true(T, s >= 0, "%s: %s near Da = %.10f found", tag,
                  cont_sp_label(type), want.Da))
    return;
  cont_eq_special sp;
  cont_eq_get_special(b, s, &sp);
  check_true(T, sp.status == CONT_SUCCESS, "%s: %s located and polished (%s)",
             tag, cont_sp_label(type), cont_strerror(sp.status));
  check_close(T, sp.p[0], want.Da, 1e-7, 0, "%s: %s Da", tag,
              cont_sp_label(type));
  check_close(T, sp.x[0], want.u1, 1e-7, 0, "%s: %s u1", tag,
              cont_sp_label(type));
  check_close(T, sp.x[1], want.u2, 1e-7, 0, "%s: %s u2", tag,
              cont_sp_label(type));
  double f[2];
  ab_f(sp.x, sp.p, f, NULL);
  check_le(T, fmax(fabs(f[0]), fabs(f[1])), 1e-10, "%s: %s |f| at the point",
           tag, cont_sp_label(type));
}

/* The special-points TSV: self-describing header, one line per point, the
 * numbers read back equal the stored ones. */
static void tsv_roundtrip(check_tally *T, const cont_eq *b) {
  FILE *fp = tmpfile();
  const char *xn[2] = {"u1", "u2"}, *pn[3] = {"Da", "B", "beta"};
  int st = cont_eq_write_special(fp, b, xn, pn, 4);
  check_true(T, st == CONT_SUCCESS, "special TSV written");
  rewind(fp);
  char line[4096];
  int header = 0, rows = 0, values_ok = 1, nan_cells = 0, warnings = 0;
  while (fgets(line, sizeof line, fp)) {
    if (!strncmp(line, "# warning:", 10)) warnings++;
    if (!strncmp(line, "# columns:\ttype\trow\tstatus\tDa\tB\tbeta\tu1\tu2\tomega"
                 "\tl1\tcriticality\ta\tn_unstable\tev0_re", 71)) {
      header = 1;
      continue;
    }
    if (line[0] == '#') continue;
    /* split on tabs: numbers, or "-" where a value does not apply */
    char *f[16];
    int nf = 0;
    for (char *tok = strtok(line, "\t\n"); tok && nf < 16;
         tok = strtok(NULL, "\t\n"))
      f[nf++] = tok;
    if (nf < 12 || strstr(f[0], "nan")) {
      values_ok = 0;
      continue;
    }
    for (int k = 0; k < nf; k++)
      if (strstr(f[k], "nan") || strstr(f[k], "inf")) nan_cells++;
    cont_eq_special sp;
    cont_eq_get_special(b, rows, &sp);
    int row = atoi(f[1]);
    double Da = atof(f[3]), u1 = atof(f[6]), u2 = atof(f[7]);
    /* %.15g: 15 significant digits */
#define NEAR(a, b) (fabs((a) - (b)) <= 1e-14 * fabs(b))
    if (strcmp(f[0], cont_sp_label(sp.type)) || row != sp.row ||
        !NEAR(Da, sp.p[0]) || !NEAR(u1, sp.x[0]) || !NEAR(u2, sp.x[1]))
      values_ok = 0;
    if (sp.type == CONT_SP_HOPF &&
        (!NEAR(atof(f[9]), sp.l1) || !NEAR(atof(f[8]), sp.omega) ||
         strcmp(f[10], sp.l1 < 0 ? "supercritical" : "subcritical") ||
         strcmp(f[11], "-")))
      values_ok = 0;
    if (sp.type == CONT_SP_FOLD &&
        (strcmp(f[8], "-") || strcmp(f[9], "-") || strcmp(f[10], "-") ||
         !NEAR(atof(f[11]), sp.a)))
      values_ok = 0;
#undef NEAR
    rows++;
  }
  fclose(fp);
  check_true(T, header, "special TSV: column header with the given names");
  check_true(T, rows == cont_eq_nspecial(b), "special TSV: %d rows (want %d)",
             rows, cont_eq_nspecial(b));
  check_true(T, values_ok, "special TSV: values read back to 15 digits, '-' "
             "for omega/l1 at LP and a at HB");
  check_true(T, nan_cells == 0, "special TSV: no nan/inf cell (got %d)",
             nan_cells);
  check_true(T, warnings == 0, "special TSV: no numerical-failure warning "
             "(got %d)", warnings);
}

static void run_B(check_tally *T, double B, double dir, int analytic_jac) {
  cont_problem P = {2, 3, ab_f, analytic_jac ? ab_jac : NULL, NULL, NULL, 0,
                    NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq_params par;
  cont_eq_params_default(&par);
  par.curve.hmax = 0.05;
  cont_eq *b = cont_eq_alloc(E, 0, &par);
  cont_eq_set_pbox(b, 0.01, 0.6);
  /* start on the low branch going up, or on the high branch going down */
  ab_pt s0 = closed_form(B, dir > 0 ? 0.0523 : u1_of_high_Da(B, 0.5513));
  double x0[2] = {s0.u1 * 1.01, s0.u2 * 0.99}, p0[3] = {s0.Da, B, BETA};
  int st = cont_eq_run(b, x0, p0, dir);
  char tag[96];
  snprintf(tag, sizeof tag, "ab B=%g dir %+g %s J", B, dir,
           analytic_jac ? "exact" : "FD");
  check_true(T, st == CONT_SUCCESS && cont_eq_stop_reason(b) == CONT_CURVE_BOX,
             "%s: run ends at the Da box (%s)", tag, cont_strerror(st));
  double u[2];
  int nf = roots01(B, -B, 1 + BETA, u);
  check_true(T, count_special(b, CONT_SP_FOLD) == nf,
             "%s: %d folds reported (want %d)", tag,
             count_special(b, CONT_SP_FOLD), nf);
  for (int i = 0; i < nf; i++)
    check_point(T, b, CONT_SP_FOLD, closed_form(B, u[i]), tag);
  int nh = roots01(B, -(B + BETA + 1), BETA + 2, u), nhw = 0;
  for (int i = 0; i < nh; i++) {
    ab_pt h = closed_form(B, u[i]);
    if (!hopf_det_positive(B, h)) continue;
    nhw++;
    check_point(T, b, CONT_SP_HOPF, h, tag);
    int s = find_special(b, CONT_SP_HOPF, h.Da);
    cont_eq_special sp;
    if (s < 0 || cont_eq_get_special(b, s, &sp)) continue;
    /* omega^2 = det J at the Hopf point */
    double x[2] = {h.u1, h.u2}, p[3] = {h.Da, B, BETA}, J[4];
    ab_jac(x, p, J, NULL);
    check_close(T, sp.omega, sqrt(J[0] * J[3] - J[1] * J[2]), 1e-7, 0,
                "%s: HB Da=%.6f omega = sqrt(det J)", tag, h.Da);
    double l1t = table_l1(B, h.u1);
    if (!isnan(l1t)) {
      check_close(T, sp.l1, l1t, 1e-3, 0, "%s: HB Da=%.6f l1 (table)", tag,
                  h.Da);
      check_true(T, (sp.l1 > 0) == (l1t > 0), "%s: HB Da=%.6f l1 sign", tag,
                 h.Da);
    }
  }
  check_true(T, count_special(b, CONT_SP_HOPF) == nhw,
             "%s: %d Hopf points reported (want %d)", tag,
             count_special(b, CONT_SP_HOPF), nhw);
  check_true(T, count_special(b, CONT_SP_BP) == 0, "%s: no branch point", tag);
  /* stability along the branch: count changes only at LP/HB rows.  At
   * B = 16 the fold polynomial 16u^2 - 16u + 4 = 4 (2u - 1)^2 has a double
   * root: u1 = 1/2 is the cusp, where a real eigenvalue touches 0 without
   * crossing and its counted sign is rounding; the step control resolves
   * the cusp (it may hide a fold pair), so rows land next to it. */
  int ok = 1;
  for (int r = 1; r < cont_eq_nrows(b); r++) {
    cont_eq_row r0, r1;
    cont_eq_get_row(b, r - 1, &r0);
    cont_eq_get_row(b, r, &r1);
    int at_cusp = B == 16 && (fabs(r0.x[0] - 0.5) < 1e-4 ||
                              fabs(r1.x[0] - 0.5) < 1e-4);
    if (r0.nunstable != r1.nunstable && !at_cusp && r0.type != CONT_SP_FOLD &&
        r0.type != CONT_SP_HOPF && r1.type != CONT_SP_FOLD &&
        r1.type != CONT_SP_HOPF)
      ok = 0;
  }
  check_true(T, ok, "%s: stability changes only at LP/HB rows", tag);
  if (B == 17 && dir > 0 && analytic_jac) tsv_roundtrip(T, b);
  cont_eq_free(b);
  cont_eval_free(E);
}

/* l1 from exact B, C vs finite differences of f at every Hopf point. */
static void l1_methods(check_tally *T) {
  cont_problem Pe = {2, 3, ab_f, ab_jac, NULL, NULL, 0, ab_B, ab_C, NULL, NULL, NULL};
  cont_problem Pf = {2, 3, ab_f, ab_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *Ee = cont_eval_alloc(&Pe, NULL), *Ef = cont_eval_alloc(&Pf, NULL);
  cont_codim1 *we = cont_codim1_alloc(Ee, NULL), *wf = cont_codim1_alloc(Ef, NULL);
  const double Bs[3] = {14, 16, 17};
  for (int i = 0; i < 3; i++) {
    double u[2];
    int nh = roots01(Bs[i], -(Bs[i] + BETA + 1), BETA + 2, u);
    for (int j = 0; j < nh; j++) {
      ab_pt h = closed_form(Bs[i], u[j]);
      double x[2] = {h.u1, h.u2}, p[3] = {h.Da, Bs[i], BETA};
      double we_om, we_l1, wf_om, wf_l1;
      int s1 = cont_hopf_l1(we, x, p, 0, &we_om, &we_l1);
      int s2 = cont_hopf_l1(wf, x, p, 0, &wf_om, &wf_l1);
      check_true(T, s1 == 0 && s2 == 0, "l1 B=%g u1=%.6f computed both ways",
                 Bs[i], h.u1);
      check_close(T, wf_l1, we_l1, 1e-6, 0,
                  "l1 B=%g u1=%.6f: FD B,C agree with exact B,C", Bs[i], h.u1);
      double l1t = table_l1(Bs[i], h.u1);
      if (!isnan(l1t))
        check_close(T, we_l1, l1t, 1e-3, 0, "l1 B=%g u1=%.6f exact vs table",
                    Bs[i], h.u1);
    }
  }
  cont_codim1_free(we);
  cont_codim1_free(wf);
  cont_eval_free(Ee);
  cont_eval_free(Ef);
}

int main(void) {
  check_tally T = {0, 0};
  const double Bs[3] = {14, 16, 17};
  for (int i = 0; i < 3; i++) {
    run_B(&T, Bs[i], +1, 1);
    run_B(&T, Bs[i], -1, 1);
  }
  run_B(&T, 17, +1, 0);
  run_B(&T, 17, -1, 0);
  l1_methods(&T);
  return check_done(&T);
}
