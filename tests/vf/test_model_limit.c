/* test_model_limit.c -- the ellipsoid level as V* -> 1 against the qs-cubic
 * level (docs/model_levels.md, "The limit V* -> 1").
 *
 * In the scaled pair (Lambda, S) of vf_model_qs_scaled the ellipsoid's field
 * tends, as eps = sqrt(Delta_S) -> 0 at fixed (Lambda, S), to
 *   dchi/dtau = S cos 3chi - a sin chi sin phi,
 *   dphi/dtau = -1 + kappa a cos phi / cos chi,      a = 1/Lambda,
 * with kappa = 23/24: Keller-Skalak's B alpha_D -> 1/(2 f2 eta_in*) =
 * 5/(4 eta_in*) (f2 = 2/5, the sphere) while A1 -> 30/(23 eta_in*).  qs-cubic
 * is kappa = 1.  Every other difference (alpha_D against K r, f0, f1,
 * f2 - 2/5, the 32 of the friction) is O(eps).  So the ellipsoid's
 * codimension-two points converge at rate eps = Delta_S^(1/2) to those of
 * the kappa system, not to qs-cubic's (2/sqrt 3, 1/2), (1.1875639, 0.4494127).
 *
 * Checked for V* = 0.95 ... 0.995: the ellipsoid's BT and cusp located by the
 * library's boundary tracer and its low-shear saddle-node threshold (B = 1 at
 * the rest shape, shear -> 0) in (Lambda, S): the distances to the kappa
 * limit decrease monotonically; the log-log slope of the distance against
 * Delta_S over the last two V* is 1/2 to 0.06, and to 0.01 extrapolated in
 * eps; a fit L + c1 eps + c2 eps^2 + c3 eps^3 extrapolates to the kappa limit
 * (to 2e-3) and not to qs-cubic's, with c1 != 0 (the correction is O(eps),
 * not O(Delta_S)); for the threshold c1 equals its derived value (with
 * f2 = 2/5 - (4/35) alpha_D along prolates, checked on the library's f2).
 * The qs-cubic level's BT, cusp and threshold from the same calls are its
 * closed forms at every V*.
 *
 * With an argument, the table results/limit_ellipsoid_qs-cubic.tsv is written
 * to that path from the same numbers. */
#include <gsl/gsl_multifit.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vesflow/boundary.h"
#include "vesflow/keller_skalak.h"
#include "vesflow/model.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"
#include "vesflow/version.h"

#define PI 3.14159265358979323846
#define QS_K 0.7725484040463791  /* sqrt(15/2pi)/2 */
#define QS_C3 0.5097497474722203 /* (2/7) sqrt(10/pi) */
#define LIM_KAPPA (23.0 / 24.0)
/* qs-cubic cusp (docs/model_levels.md): 1/Lambda and S */
#define QS_CUSP_A 0.8420599740
#define QS_CUSP_S 0.4494126770
#define LIM_NV 9
#define LIM_NQ 5 /* BT Lambda, BT S, CP Lambda, CP S, SN Lambda */

static const double lim_vstar[LIM_NV] = {0.95, 0.96, 0.97, 0.975, 0.98, 0.985, 0.99, 0.9925, 0.995};
static const char *const lim_qname[LIM_NQ] = {"BT Lambda", "BT S", "CP Lambda", "CP S", "SN Lambda"};

/* One located point in both coordinate pairs. */
typedef struct {
  double eta, shear, Lambda, S;
  int found;
} lim_point;

typedef struct {
  double vstar, delta_s;
  lim_point bt[2], cp[2], sn[2]; /* [0] ellipsoid, [1] qs-cubic */
} lim_row;

static double delta_s_of(double v) { return 4 * PI * (pow(v, -2.0 / 3.0) - 1); }

/* ---- the limit system in closed form ------------------------------------- */

/* tr J = 0 at a fixed point of the kappa system: the Hopf curve chi_H. */
static double hopf_g(double c, double kappa) {
  return 3 * sin(3 * c) * sin(c) * cos(c) + cos(3 * c) * (cos(c) * cos(c) + kappa);
}

/* BT, cusp and S -> infinity fold of the kappa system in (Lambda, S):
 * q[0..4] as lim_qname.  Fixed points: kappa a cos phi = cos chi,
 * a sin chi sin phi = S cos 3chi; det J = 0 gives
 * kappa^2 S^2 = -sin^4 chi cos chi / [cos 3chi (3 sin 3chi sin chi + cos 3chi cos chi)],
 * so the fold curve is qs-cubic's mapped by (Lambda, S) -> (kappa Lambda, S/kappa). */
static void kappa_limit(double kappa, double q[LIM_NQ]) {
  double lo = PI / 6, hi = PI / 3; /* hopf_g > 0 at pi/6, < 0 at pi/3 */
  for (int k = 0; k < 200 && hi - lo > 1e-16; k++) {
    double mid = 0.5 * (lo + hi);
    if (hopf_g(mid, kappa) > 0) lo = mid; else hi = mid;
  }
  double c = 0.5 * (lo + hi), c3 = cos(3 * c), s1 = sin(c);
  double S2 = -pow(s1, 4) * cos(c) / (kappa * kappa * c3 * (3 * sin(3 * c) * s1 + c3 * cos(c)));
  double a2 = cos(c) * cos(c) / (kappa * kappa) + S2 * c3 * c3 / (s1 * s1);
  q[0] = 1 / sqrt(a2);
  q[1] = sqrt(S2);
  q[2] = kappa / QS_CUSP_A;
  q[3] = QS_CUSP_S / kappa;
  q[4] = 2 * kappa / sqrt(3.0); /* kappa a = cos(pi/6): B = 1 at the rest shape */
}

/* beta of alpha_D = alpha_c (1 + beta eps + O(eps^2)) at the rest prolate,
 * alpha_c = (sqrt 3/2) K eps/2 the circle's rest amplitude: from the exact
 * prolate spheroid (axes 1 + x, 1, 1; closed-form area), extrapolated
 * linearly in eps from x = 1e-3 and 2e-3. */
static double spheroid_beta(void) {
  double beta[2], eps[2];
  for (int k = 0; k < 2; k++) {
    double a = 1 + 1e-3 * (k + 1), e = sqrt(1 - 1 / (a * a));
    double area = 2 * PI * (1 + a / e * asin(e)), vol = 4 * PI / 3 * a;
    double RV = cbrt(3 * vol / (4 * PI)), RS = sqrt(area / (4 * PI)), v = pow(RV / RS, 3);
    eps[k] = sqrt(delta_s_of(v));
    double ac = sqrt(3.0) / 2 * QS_K * eps[k] / 2, aD = (a - 1) / (a + 1);
    beta[k] = (aD / ac - 1) / eps[k];
  }
  return beta[0] - eps[0] * (beta[1] - beta[0]) / (eps[1] - eps[0]);
}

/* d f2 / d alpha_D at the sphere along prolates (a2 = a3), from the
 * library's f2 at x = 1e-4 and 2e-4 (axes 1 + x, 1, 1), extrapolated
 * linearly; derived -4/35 (first order of g3' in the axes). */
static double f2_slope(void) {
  double d[2];
  for (int k = 0; k < 2; k++) {
    double a = 1 + 1e-4 * (k + 1), f2 = NAN, alpha = (a - 1) / (a + 1);
    vf_ks_f2(a, 1, 1, &f2);
    d[k] = (f2 - 0.4) / alpha;
  }
  return 2 * d[0] - d[1];
}

/* The O(eps) coefficient of the low-shear threshold, derived: B = 1 at the
 * rest shape is exactly D - 1 = 1/(2 alpha) + alpha/2 (D = 1 + f2 (eta - 1)),
 * so Lambda_0 = am [55 + 23 (1/(2 alpha) + alpha/2)/f2] / 30 with
 * f2 = 2/5 - (4/35) alpha (near-sphere prolate, a2 = a3) and alpha the
 * ellipsoid's rest alpha_D: c1 = (55/30)(K/2) + kappa (2/7)(K/2)
 * - (2 kappa/sqrt 3) beta. */
static double threshold_c1(void) {
  return 55.0 / 30.0 * QS_K / 2 + LIM_KAPPA * 2.0 / 7.0 * QS_K / 2 -
         2 * LIM_KAPPA / sqrt(3.0) * spheroid_beta();
}

/* ---- the library's points ------------------------------------------------ */

/* (Lambda, S) of the level at (eta_in*, shear); S = inf at shear 0. */
static void scaled_at(const vf_shape_table *tab, vf_model_level level, lim_point *pt) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.level = level;
  p.eta_in = pt->eta;
  p.shear = pt->shear > 0 ? pt->shear : 1.0;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  pt->Lambda = pt->S = NAN;
  if (m) vf_model_qs_scaled(m, &pt->Lambda, &pt->S);
  if (m && !(pt->shear > 0)) pt->S = INFINITY;
  vf_model_free(m);
}

/* The boundary box in scaled terms, Lambda in [0.9, 3] and S in
 * [0.02, 20] / 1.2 (the qs geometry of V*): every V* sees the same part of
 * the (Lambda, S) plane. */
static void limit_box(double vstar, vf_bd_params *bp) {
  double dl = delta_s_of(vstar), am = QS_K * sqrt(dl) / 2;
  double c = 0.6 * QS_K * QS_C3 * dl / vstar; /* S Lambda shear */
  vf_bd_params_plane_default(bp, VF_BD_PLANE_ETA_IN);
  bp->visc_lo = (30.0 * 0.9 / am - 32.0) / 23.0;
  bp->visc_hi = (30.0 * 3.0 / am - 32.0) / 23.0;
  bp->shear_lo = c / (1.2 * 20.0);
  bp->shear_hi = c / (1.2 * 0.02);
}

/* BT and cusp of one level from the boundary tracer; *count[0..1] how many
 * of each were located. */
static int locate(const vf_shape_table *tab, vf_model_level level, lim_point *bt, lim_point *cp,
                  int count[2]) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.level = level;
  vf_bd_params bp;
  limit_box(p.vstar, &bp);
  int st;
  char msg[256] = "";
  vf_bd_workspace *w = vf_bd_alloc(tab, &p, VF_BD_PLANE_ETA_IN, &bp, &st, msg, sizeof msg);
  st = w ? vf_bd_run(w) : st;
  count[0] = count[1] = 0;
  for (size_t k = 0; w && k < vf_bd_nspecial(w); k++) {
    const vf_bd_special *sp = vf_bd_get_special(w, k);
    if (sp->type != VF_BD_SP_BT && sp->type != VF_BD_SP_CUSP) continue;
    int j = sp->type == VF_BD_SP_CUSP;
    lim_point q = {sp->visc, sp->shear, 0, 0, sp->status == VF_SUCCESS};
    scaled_at(tab, level, &q);
    if (count[j]++ == 0) *(j ? cp : bt) = q;
  }
  vf_bd_free(w);
  return st;
}

/* Low-shear saddle-node threshold: B = 1 at the rest shape (shear -> 0). */
static int threshold(const vf_shape_table *tab, vf_model_level level, lim_point *sn) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vf_shape_table_vstar(tab);
  p.level = level;
  vf_model *m = vf_model_alloc(tab, &p, NULL);
  int st = m ? VF_SUCCESS : VF_ENOMEM;
  double s_rest = m ? vf_model_s_of_alpha(m, vf_model_alpha_rest(m)) : 0;
  if (m) st = vf_model_visc_for_B(m, s_rest, 1.0, VF_PAR_ETA_IN, &sn->eta);
  vf_model_free(m);
  sn->shear = 0;
  sn->found = st == VF_SUCCESS;
  if (sn->found) scaled_at(tab, level, sn);
  return st;
}

/* Both levels at one V*; the tracer's status and counts are asserted. */
static void compute_row(check_tally *t, double vstar, lim_row *r) {
  vf_shape_table *tab = vf_shape_table_alloc(vstar, NULL, NULL);
  memset(r, 0, sizeof *r);
  r->vstar = vstar;
  r->delta_s = delta_s_of(vstar);
  check_true(t, tab != NULL, "V* %.4f: shape table", vstar);
  for (int l = 0; tab && l < 2; l++) {
    vf_model_level level = l ? VF_MODEL_QS_CUBIC : VF_MODEL_ELLIPSOID;
    int n[2], st = locate(tab, level, &r->bt[l], &r->cp[l], n);
    check_true(t, st == VF_SUCCESS && n[0] == 1 && n[1] == 1 && r->bt[l].found && r->cp[l].found,
               "V* %.4f %s: boundary locates one BT and one cusp (status %d, %d BT, %d CP)", vstar,
               vf_model_level_name(level), st, n[0], n[1]);
    st = threshold(tab, level, &r->sn[l]);
    check_true(t, st == VF_SUCCESS, "V* %.4f %s: threshold B(rest) = 1 (status %d)", vstar,
               vf_model_level_name(level), st);
  }
  vf_shape_table_free(tab);
}

/* Quantity j of level l at row r (lim_qname order). */
static double quantity(const lim_row *r, int l, int j) {
  switch (j) {
  case 0: return r->bt[l].Lambda;
  case 1: return r->bt[l].S;
  case 2: return r->cp[l].Lambda;
  case 3: return r->cp[l].S;
  default: return r->sn[l].Lambda;
  }
}

/* ---- convergence --------------------------------------------------------- */

/* Least-squares fit y = c0 + c1 eps + c2 eps^2 + c3 eps^3 over the rows. */
static int fit_eps(const lim_row *rows, int j, double c[4]) {
  gsl_matrix *X = gsl_matrix_alloc(LIM_NV, 4), *cov = gsl_matrix_alloc(4, 4);
  gsl_vector *y = gsl_vector_alloc(LIM_NV), *cv = gsl_vector_alloc(4);
  gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(LIM_NV, 4);
  double chisq;
  int st = !X || !cov || !y || !cv || !w;
  for (int i = 0; !st && i < LIM_NV; i++) {
    double e = sqrt(rows[i].delta_s);
    for (int k = 0; k < 4; k++) gsl_matrix_set(X, i, k, pow(e, k));
    gsl_vector_set(y, i, quantity(&rows[i], 0, j));
  }
  if (!st) st = gsl_multifit_linear(X, y, cv, cov, &chisq, w);
  for (int k = 0; !st && k < 4; k++) c[k] = gsl_vector_get(cv, k);
  gsl_multifit_linear_free(w);
  gsl_vector_free(cv);
  gsl_vector_free(y);
  gsl_matrix_free(cov);
  gsl_matrix_free(X);
  return st;
}

/* Log-log slope of |q - limit| against Delta_S between rows i and i+1. */
static double local_order(const lim_row *rows, int j, int i, double limit) {
  double d0 = fabs(quantity(&rows[i], 0, j) - limit), d1 = fabs(quantity(&rows[i + 1], 0, j) - limit);
  return log(d1 / d0) / log(rows[i + 1].delta_s / rows[i].delta_s);
}

/* The local order extrapolated linearly in eps to eps = 0 from the last
 * three V* (the O(eps^2) term bends the local slope by O(eps)). */
static double extrapolated_order(const lim_row *rows, int j, double limit) {
  int i = LIM_NV - 3;
  double p1 = local_order(rows, j, i, limit), p2 = local_order(rows, j, i + 1, limit);
  double e1 = pow(rows[i].delta_s * rows[i + 1].delta_s, 0.25);
  double e2 = pow(rows[i + 1].delta_s * rows[i + 2].delta_s, 0.25);
  return p2 - e2 * (p2 - p1) / (e2 - e1);
}

static void check_convergence(check_tally *t, const lim_row *rows, int j, const double lim[LIM_NQ],
                              const double qs[LIM_NQ], double c[4]) {
  int mono = 1;
  for (int i = 0; i + 1 < LIM_NV; i++)
    mono &= fabs(quantity(&rows[i + 1], 0, j) - lim[j]) < fabs(quantity(&rows[i], 0, j) - lim[j]);
  check_true(t, mono, "ellipsoid %s: |q - kappa limit| decreases monotonically over V* 0.95 ... 0.995",
             lim_qname[j]);
  /* derived order 1/2 in Delta_S (O(eps)); the raw slope at eps = 0.2
   * still carries the O(eps^2) term (0.51 for Lambda, 0.45-0.46 for S),
   * extrapolated in eps it is 1/2 to 2e-3 (observed) */
  check_close(t, local_order(rows, j, LIM_NV - 2, lim[j]), 0.5, 0, 0.06,
              "ellipsoid %s: log-log order of |q - limit| vs Delta_S, V* 0.9925-0.995", lim_qname[j]);
  check_close(t, extrapolated_order(rows, j, lim[j]), 0.5, 0, 0.01,
              "ellipsoid %s: that order extrapolated to eps = 0 (V* 0.99-0.995)", lim_qname[j]);
  check_true(t, fit_eps(rows, j, c) == 0, "ellipsoid %s: cubic fit in eps", lim_qname[j]);
  /* fit residual of the limit ~3e-4 (observed); qs-cubic is > 0.019 away */
  check_close(t, c[0], lim[j], 0, 2e-3, "ellipsoid %s: fit extrapolated to eps = 0 is the kappa = 23/24 limit",
              lim_qname[j]);
  check_true(t, fabs(c[0] - qs[j]) > 5 * 2e-3, "ellipsoid %s: extrapolated %.5f is not qs-cubic's %.5f",
             lim_qname[j], c[0], qs[j]);
  check_true(t, fabs(c[1]) > 0.3, "ellipsoid %s: leading correction O(eps), c1 = %.4f", lim_qname[j], c[1]);
}

/* qs-cubic from the same tracer: its closed forms at every V*. */
static void check_qs_rows(check_tally *t, const lim_row *rows, const double qs[LIM_NQ]) {
  double worst = 0;
  for (int i = 0; i < LIM_NV; i++)
    for (int j = 0; j < LIM_NQ; j++) {
      double d = fabs(quantity(&rows[i], 1, j) / qs[j] - 1);
      if (!(d <= worst)) worst = d;
    }
  check_le(t, worst, 1e-8, "qs-cubic: BT, cusp, threshold = closed forms at every V* (worst relative)");
}

/* ---- the table ----------------------------------------------------------- */

/* The fewest digits (15-17) that read back to the same double; "-" for a
 * value that does not apply (non-finite). */
static void put_num(FILE *fp, double x, const char *sep) {
  char buf[40];
  if (!isfinite(x)) {
    fprintf(fp, "-%s", sep);
    return;
  }
  for (int d = 15; d <= 17; d++) {
    snprintf(buf, sizeof buf, "%.*g", d, x == 0 ? 0.0 : x);
    if (strtod(buf, NULL) == x) break;
  }
  fprintf(fp, "%s%s", buf, sep);
}

static void write_header(FILE *fp, const double lim[LIM_NQ], const double fits[LIM_NQ][4],
                         const double order[LIM_NQ]) {
  fprintf(fp, "# vesflow %s test_model_limit\n", VESFLOW_VERSION);
  fprintf(fp, "# plane: eta-in:shear\n# eta_mb: 0\n# f3: deviatoric\n# friction: ks\n# kappa: ");
  put_num(fp, LIM_KAPPA, "\n");
  fprintf(fp, "# the ellipsoid level as V* -> 1 against qs-cubic (docs/model_levels.md, The limit V* -> 1): "
              "BT and cusp (CP) from the boundary tracer, SN = low-shear saddle-node threshold "
              "(B = 1 at the rest shape, shear -> 0; S infinite, written -)\n");
  fprintf(fp, "# Lambda = alpha_max/A1 and S = 0.6 K C3 Delta_S/(V* Lambda shear) of the qs geometry "
              "(vf_model_qs_scaled); dLambda, dS = value - kappa limit (kappa = 23/24, the ellipsoid's "
              "limit system); qs-cubic is kappa = 1\n");
  for (int j = 0; j < LIM_NQ; j++) {
    char key[32];
    snprintf(key, sizeof key, "%s", lim_qname[j]);
    key[2] = '_';
    fprintf(fp, "# limit_%s: ", key);
    put_num(fp, lim[j], "\n");
    fprintf(fp, "# fit_%s: ", key);
    for (int k = 0; k < 4; k++) put_num(fp, fits[j][k], k < 3 ? " " : "\n");
    fprintf(fp, "# order_%s: ", key);
    put_num(fp, order[j], "\n");
  }
  fprintf(fp, "# fit_*: c0 c1 c2 c3 of the least-squares fit c0 + c1 eps + c2 eps^2 + c3 eps^3, "
              "eps = sqrt(Delta_S), over the ellipsoid rows; order_*: log-log slope of |value - limit| "
              "against Delta_S between V* 0.9925 and 0.995 (derived: 1/2)\n");
  fprintf(fp, "# columns:\tvstar\tdelta_s\tpoint\tlevel\teta_in\tshear\tLambda\tS\tdLambda\tdS\n");
}

static void write_point(FILE *fp, const lim_row *r, const char *name, const lim_point *pt, int l,
                        double L, double S) {
  put_num(fp, r->vstar, "\t");
  put_num(fp, r->delta_s, "\t");
  fprintf(fp, "%s\t%s\t", name, l ? "qs-cubic" : "ellipsoid");
  put_num(fp, pt->eta, "\t");
  put_num(fp, pt->shear, "\t");
  put_num(fp, pt->Lambda, "\t");
  put_num(fp, pt->S, "\t");
  put_num(fp, pt->Lambda - L, "\t");
  put_num(fp, pt->S - S, "\n");
}

static int write_table(const char *path, const lim_row *rows, const double lim[LIM_NQ],
                       const double fits[LIM_NQ][4], const double order[LIM_NQ]) {
  FILE *fp = fopen(path, "w");
  if (!fp) return -1;
  write_header(fp, lim, fits, order);
  for (int i = 0; i < LIM_NV; i++)
    for (int l = 0; l < 2; l++) {
      write_point(fp, &rows[i], "BT", &rows[i].bt[l], l, lim[0], lim[1]);
      write_point(fp, &rows[i], "CP", &rows[i].cp[l], l, lim[2], lim[3]);
      write_point(fp, &rows[i], "SN", &rows[i].sn[l], l, lim[4], INFINITY);
    }
  return fclose(fp) ? -1 : 0;
}

int main(int argc, char **argv) {
  check_tally t = {0, 0};
  double lim[LIM_NQ], qs[LIM_NQ], fits[LIM_NQ][4], order[LIM_NQ];
  kappa_limit(1.0, qs);
  check_close(&t, qs[0], 2 / sqrt(3.0), 1e-15, 0, "kappa = 1: BT Lambda = 2/sqrt 3 (qs-cubic)");
  check_close(&t, qs[1], 0.5, 1e-14, 0, "kappa = 1: BT S = 1/2 (qs-cubic)");
  kappa_limit(LIM_KAPPA, lim);
  printf("# kappa 23/24 limit: BT (%.10f, %.10f) CP (%.10f, %.10f) SN Lambda %.10f\n", lim[0], lim[1],
         lim[2], lim[3], lim[4]);
  lim_row rows[LIM_NV];
  for (int i = 0; i < LIM_NV; i++) compute_row(&t, lim_vstar[i], &rows[i]);
  check_qs_rows(&t, rows, qs);
  for (int j = 0; j < LIM_NQ; j++) {
    check_convergence(&t, rows, j, lim, qs, fits[j]);
    order[j] = local_order(rows, j, LIM_NV - 2, lim[j]);
  }
  printf("# beta %.8f\n", spheroid_beta());
  check_close(&t, f2_slope(), -4.0 / 35.0, 1e-6, 0, "f2 = 2/5 - (4/35) alpha_D + O(alpha^2) along prolates");
  /* the fit's c1 carries its O(eps^4) truncation (c1 of the quadratic and
   * cubic fits agree to 2e-4) */
  check_close(&t, fits[4][1], threshold_c1(), 0, 1e-3,
              "ellipsoid SN Lambda: fitted O(eps) coefficient = derived (friction 32, f2 - 2/5, alpha_D vs K r)");
  if (argc > 1) check_true(&t, write_table(argv[1], rows, lim, fits, order) == 0, "table written to %s", argv[1]);
  return check_done(&t);
}
