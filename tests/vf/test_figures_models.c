/* tests/vf/test_figures_models.c -- the figure drivers on the model levels
 * (figures.h, docs/model_levels.md), each against an independent result:
 *   - phase diagram, qs-cubic: line 1 = the boundary tracer's boundary
 *     points on the same box, every Hopf row on the closed-form curve
 *     1/Lambda^2 = 1/2 + S^2, the number of stable fixed points changes
 *     across every line-1 row, two stable states inside each window, no
 *     rows of lines 2, 3, 5;
 *   - fixed shape: line 1 is the Keller-Skalak threshold B(rest) = 1 at
 *     every shear (3.97805 at V* 0.78, and at eta_mb* 0.2385);
 *   - qs-harmonic: line 1 is the closed-form limit A1 = alpha_max in both
 *     planes (eta-mb with the qs-mb friction; none with ks);
 *   - the energy landscape of qs-cubic against F at the circle's end, the
 *     oblate end and the prolate minimum; the ellipsoid's is the inset;
 *   - the attractor table's B_rest on qs-cubic = A1 / alpha_rest;
 *   - bad parameters refused, no NaN anywhere. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "fig_table_check.h"
#include "vesflow/figures.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif


static size_t count_line(const vf_fig_table *t, int line) {
  size_t n = 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) n += col(t, i, "line") == line;
  return n;
}

/* Delta_S = 4 pi (V*^(-2/3) - 1) and the circle's end alpha_max =
 * sqrt(15/2pi)/2 sqrt(Delta_S)/2 (docs/model_levels.md), independently. */
static double delta_s(double v) { return 4 * M_PI * (pow(v, -2.0 / 3.0) - 1); }
static double circle_end(double v) { return sqrt(15 / (2 * M_PI)) / 2 * sqrt(delta_s(v)) / 2; }

static vf_fig_table *compute(const vf_shape_table *tab, const vf_pd_params *p,
                             check_tally *T, const char *what) {
  vf_fig_table *t = NULL;
  int next = 0;
  char msg[256] = "";
  int st = vf_pd_compute(tab, p, 0, &next, &t, NULL, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t, "%s: computed (%s)", what, msg);
  if (t) check_true(T, all_finite(t), "%s: %zu rows, no NaN or inf", what,
                    vf_fig_table_nrow(t));
  if (t) check_true(T, count_line(t, 2) + count_line(t, 3) + count_line(t, 5) == 0,
                    "%s: no rows of lines 2, 3, 5", what);
  return t;
}

/* Stable fixed points of level p->level at (visc, shear) of the plane. */
static int stable_at(const vf_shape_table *tab, const vf_pd_params *p,
                     double visc, double shear) {
  vf_params mp;
  vf_params_default(&mp);
  mp.vstar = vf_shape_table_vstar(tab);
  mp.eta_in = p->plane == VF_BD_PLANE_ETA_IN ? visc : p->fixed_visc;
  mp.eta_mb = p->plane == VF_BD_PLANE_ETA_IN ? p->fixed_visc : visc;
  mp.shear = shear;
  mp.f3 = p->f3;
  mp.level = p->level;
  mp.friction = p->friction;
  int st, k = -1;
  vf_model *m = vf_model_alloc(tab, &mp, &st);
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  if (m && w && vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n) == VF_SUCCESS)
    for (size_t i = k = 0; i < n && i < VF_FP_MAX_POINTS; i++) k += fp[i].stable;
  vf_fp_free(w);
  vf_model_free(m);
  return k;
}

/* Line 1 against an independent boundary run on the same box. */
static void check_line1_is_boundary(check_tally *T, const vf_shape_table *tab,
                                    const vf_pd_params *p, const vf_fig_table *t) {
  vf_params base;
  vf_params_default(&base);
  base.vstar = vf_shape_table_vstar(tab);
  base.eta_in = p->visc_lo;
  base.eta_mb = p->fixed_visc;
  base.shear = p->shear_lo;
  base.level = p->level;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.shear_lo = p->shear_lo, bp.shear_hi = p->shear_hi;
  bp.visc_lo = p->visc_lo, bp.visc_hi = p->visc_hi;
  int st;
  vf_bd_workspace *w = vf_bd_alloc(tab, &base, p->plane, &bp, &st, NULL, 0);
  if (w) st = vf_bd_run(w);
  size_t row = 0, n1 = count_line(t, 1), same = 0, nb = 0;
  for (size_t c = 0; w && c < vf_bd_ncurves(w); c++)
    for (size_t i = 0; i < vf_bd_get_curve(w, c)->npoints; i++) {
      const vf_bd_point *pt = vf_bd_get_point(w, c, i);
      if (!pt->boundary) continue;
      nb++;
      while (row < vf_fig_table_nrow(t) && col(t, row, "line") != 1) row++;
      same += row < vf_fig_table_nrow(t) && col(t, row, "visc") == pt->visc &&
              col(t, row, "shear") == pt->shear;
      row++;
    }
  check_true(T, st == VF_SUCCESS && nb == n1 && same == nb && nb >= 20,
             "qs-cubic: line 1 = the boundary tracer's %zu boundary points (%zu rows, "
             "%zu equal)", nb, n1, same);
  vf_bd_free(w);
}

/* Hopf rows on 1/Lambda^2 = 1/2 + S^2; a change of the stable count
 * across every line-1 row (viscosity offset 1e-6 relative). */
static void check_line1_closed_form(check_tally *T, const vf_shape_table *tab,
                                    const vf_pd_params *p, const vf_fig_table *t) {
  double worst = 0;
  size_t nh = 0, nrow = 0, changed = 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t); i++) {
    if (col(t, i, "line") != 1) continue;
    double v = col(t, i, "visc"), g = col(t, i, "shear");
    int label = (int)col(t, i, "label");
    nrow++;
    changed += stable_at(tab, p, v * (1 - 1e-6), g) != stable_at(tab, p, v * (1 + 1e-6), g);
    if (label != VF_BD_LABEL_HOPF_SUPER && label != VF_BD_LABEL_HOPF_SUB) continue;
    vf_params mp;
    vf_params_default(&mp);
    mp.vstar = vf_shape_table_vstar(tab), mp.eta_in = v, mp.shear = g;
    mp.level = VF_MODEL_QS_CUBIC;
    vf_model *m = vf_model_alloc(tab, &mp, NULL);
    double L, S;
    if (m && vf_model_qs_scaled(m, &L, &S) == VF_SUCCESS) {
      worst = fmax(worst, fabs(1 / (L * L) - 0.5 - S * S));
      nh++;
    }
    vf_model_free(m);
  }
  check_true(T, nh >= 5, "qs-cubic: %zu Hopf rows on line 1", nh);
  check_le(T, worst, 1e-8, "qs-cubic: Hopf rows on 1/Lambda^2 = 1/2 + S^2");
  check_true(T, changed == nrow, "qs-cubic: the stable count changes across %zu of "
             "%zu line-1 rows", changed, nrow);
}

/* Two stable states at the middle of each window's widest cut. */
static void check_windows(check_tally *T, const vf_shape_table *tab,
                          const vf_pd_params *p, const vf_fig_table *t) {
  size_t n4 = count_line(t, 4), tested = 0, inside = 0;
  for (size_t i = 0; i + 1 < vf_fig_table_nrow(t); i++) {
    if (col(t, i, "line") != 4 || col(t, i + 1, "line") != 4) continue;
    double g = col(t, i, "shear");
    for (size_t j = i + 1; j < vf_fig_table_nrow(t) && col(t, j, "line") == 4; j++)
      if (col(t, j, "shear") == g && col(t, j, "visc") != col(t, i, "visc")) {
        tested++;
        inside += stable_at(tab, p, 0.5 * (col(t, i, "visc") + col(t, j, "visc")), g) >= 2;
        break;
      }
    if (tested >= 6) break;
  }
  check_true(T, n4 > 0 && tested >= 3 && inside == tested,
             "qs-cubic: %zu window rows; two stable states inside at %zu of %zu cuts",
             n4, inside, tested);
}

static void test_qs_cubic(check_tally *T) {
  vf_shape_table *tab = vf_shape_table_alloc(0.9, NULL, NULL);
  vf_pd_params p;
  vf_pd_params_default(&p);
  p.level = VF_MODEL_QS_CUBIC;
  const char *why = NULL;
  int has = vf_tsc_level_has_connection(VF_MODEL_QS_CUBIC, &why);
  check_true(T, !has && why && why[0], "qs-cubic: no tumbling-to-swinging line (%s)",
             why ? why : "");
  has = vf_tsc_level_has_connection(VF_MODEL_ELLIPSOID, &why);
  check_true(T, has && !why, "ellipsoid: has the tumbling-to-swinging line");
  vf_fig_table *t = compute(tab, &p, T, "qs-cubic V* 0.9 eta-in plane");
  if (t) {
    check_line1_is_boundary(T, tab, &p, t);
    check_line1_closed_form(T, tab, &p, t);
    check_windows(T, tab, &p, t);
  }
  vf_fig_table_free(t);
  vf_shape_table_free(tab);
}

static void test_fixed_shape(check_tally *T, double eta_mb, double want) {
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, NULL);
  vf_pd_params p;
  vf_pd_params_default(&p);
  p.level = VF_MODEL_FIXED_SHAPE;
  p.fixed_visc = eta_mb;
  p.shear_lo = 0.02385;
  p.shear_hi = 2385;
  double thr = NAN;
  vf_fig_threshold_eta_in(tab, eta_mb, VF_F3_DEVIATORIC, &thr);
  vf_fig_table *t = compute(tab, &p, T, "fixed-shape V* 0.78");
  double worst = 0, g_lo = INFINITY, g_hi = 0;
  size_t n1 = t ? count_line(t, 1) : 0;
  for (size_t i = 0; t && i < vf_fig_table_nrow(t); i++) {
    if (col(t, i, "line") != 1) continue;
    worst = fmax(worst, fabs(col(t, i, "visc") - thr));
    g_lo = fmin(g_lo, col(t, i, "shear"));
    g_hi = fmax(g_hi, col(t, i, "shear"));
  }
  check_true(T, n1 >= 2, "fixed-shape eta_mb %g: %zu line-1 rows", eta_mb, n1);
  check_le(T, worst, 1e-9 * thr, "fixed-shape eta_mb %g: line 1 at B(rest) = 1, "
           "eta_in^c = %.9g", eta_mb, thr);
  if (want > 0) check_close(T, thr, want, 0, 5e-6, "fixed-shape: threshold = docs 3.97805");
  check_close(T, g_lo, p.shear_lo, 1e-9, 0, "fixed-shape eta_mb %g: line 1 from "
              "the lowest shear", eta_mb);
  check_close(T, g_hi, p.shear_hi, 1e-9, 0, "fixed-shape eta_mb %g: to the highest",
              eta_mb);
  vf_fig_table_free(t);
  vf_shape_table_free(tab);
}

/* plane, fixed viscosity, friction; want = the closed form (0: none). */
static void test_harmonic(check_tally *T, vf_bd_plane plane, double fixed,
                          vf_friction fr, double want, const char *what) {
  vf_shape_table *tab = vf_shape_table_alloc(0.9, NULL, NULL);
  vf_pd_params p;
  vf_pd_params_default(&p);
  p.level = VF_MODEL_QS_HARMONIC;
  p.plane = plane;
  p.friction = fr;
  p.fixed_visc = fixed;
  p.visc_lo = plane == VF_BD_PLANE_ETA_IN ? 1.0 : 0.0;
  vf_fig_table *t = compute(tab, &p, T, what);
  size_t n1 = t ? count_line(t, 1) : 0, at = 0, flag = 0;
  for (size_t i = 0; t && i < vf_fig_table_nrow(t); i++)
    if (col(t, i, "line") == 1) {
      at += fabs(col(t, i, "visc") - want) <= 1e-12 * want;
      flag += col(t, i, "flag") == -1 && col(t, i, "label") == 0;
    }
  if (want > 0)
    check_true(T, n1 == 2 && at == 2 && flag == 2, "%s: two rows at A1 = alpha_max, "
               "visc %.12g (flag -1, label 0)", what, want);
  else
    check_true(T, n1 == 0, "%s: no limit (%zu rows)", what, n1);
  vf_fig_table_free(t);
  vf_shape_table_free(tab);
}

static void test_energy(check_tally *T) {
  const double v[2] = {0.78, 0.9};
  const size_t n = 20001;
  vf_fig_table *t = NULL, *e = NULL, *ins = NULL;
  char msg[256];
  int st = vf_fig_level_energy(VF_MODEL_QS_CUBIC, v, 2, n, &t, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t && vf_fig_table_nrow(t) == 2 * n && all_finite(t),
             "qs-cubic energy: %zu rows, no NaN", vf_fig_table_nrow(t));
  double c3 = 2.0 / 7.0 * sqrt(10 / M_PI);
  for (int k = 0; t && k < 2; k++) {
    double ds = delta_s(v[k]), amp = c3 * pow(ds, 1.5), F0 = 8 * M_PI + 6 * ds, fmin = INFINITY;
    double worst = 0;
    size_t r0 = (size_t)k * n, imin = 0;
    for (size_t i = 0; i < n; i++) {
      double rel = col(t, r0 + i, "alpha_rel"), F = col(t, r0 + i, "F_8pi") * 8 * M_PI;
      /* alpha = am cos chi on the circle */
      worst = fmax(worst, fabs(F - (F0 - amp * sin(3 * acos(rel)))));
      if (F < fmin) fmin = F, imin = i;
    }
    check_le(T, worst, 1e-12, "qs-cubic V* %g: every row F = 8pi + 6D - C3 D^1.5 "
             "sin 3chi, cos chi = alpha_rel", v[k]);
    check_close(T, col(t, r0, "F_8pi") * 8 * M_PI, F0 + amp, 1e-13, 0,
                "qs-cubic V* %g: F at the oblate end = 8pi + 6D + C3 D^1.5", v[k]);
    check_close(T, col(t, r0 + n - 1, "F_8pi") * 8 * M_PI, F0, 1e-13, 0,
                "qs-cubic V* %g: F at the circle's end = 8pi + 6D", v[k]);
    /* the grid's nearest point to chi = pi/6 lies within half a step
     * (2.5e-5 in alpha_rel, 5e-5 in chi): F - F_min <= (9/2) amp (5e-5)^2 */
    check_close(T, fmin, F0 - amp, 0, 4.5 * amp * 2.5e-9,
                "qs-cubic V* %g: minimum F = 8pi + 6D - C3 D^1.5", v[k]);
    check_close(T, col(t, r0 + imin, "alpha_rel"), sqrt(3) / 2, 0, 1e-4,
                "qs-cubic V* %g: minimum at chi = pi/6", v[k]);
    check_close(T, col(t, r0 + n - 1, "alpha_D"), circle_end(v[k]), 1e-14, 0,
                "qs-cubic V* %g: alpha_D ends at the circle's end", v[k]);
  }
  vf_fig_level_energy(VF_MODEL_ELLIPSOID, v, 2, 51, &e, NULL, 0);
  vf_fig3_inset(v, 2, 51, &ins, NULL, 0);
  int same = e && ins && vf_fig_table_nrow(e) == vf_fig_table_nrow(ins);
  for (size_t i = 0; same && i < vf_fig_table_nrow(e); i++)
    for (size_t j = 0; j < 4; j++) same &= vf_fig_table_get(e, i, j) == vf_fig_table_get(ins, i, j);
  check_true(T, same, "ellipsoid energy = vf_fig3_inset, bit for bit");
  vf_fig_table_free(t);
  vf_fig_table_free(e);
  vf_fig_table_free(ins);
  check_true(T, vf_fig_level_energy(VF_MODEL_QS_HARMONIC, v, 2, 5, &t, msg, sizeof msg) ==
                    VF_EINVAL && !t && vf_fig_level_energy_why(VF_MODEL_QS_HARMONIC),
             "qs-harmonic energy refused (%s)", msg);
  check_true(T, vf_fig_level_energy(VF_MODEL_FIXED_SHAPE, v, 2, 5, &t, msg, sizeof msg) ==
                    VF_EINVAL && !t, "fixed-shape energy refused (%s)", msg);
}

static void test_states(check_tally *T) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.9, p.eta_in = 2.385, p.shear = 0.4129, p.level = VF_MODEL_QS_CUBIC;
  vf_fig_table *t = NULL;
  char msg[256] = "";
  int st = vf_fig_states(&p, 1, &t, msg, sizeof msg);
  double a1 = 30 / (32 + 23 * 2.385), rest = circle_end(0.9) * sqrt(3) / 2;
  check_true(T, st == VF_SUCCESS && t && all_finite(t), "states on qs-cubic (%s)", msg);
  if (t) check_close(T, col(t, 0, "B_rest"), a1 / rest, 1e-13, 0,
                     "states qs-cubic: B_rest = A1 / alpha_rest");
  vf_fig_table_free(t);
  t = NULL;
  p.level = VF_MODEL_QS_HARMONIC;
  check_true(T, vf_fig_states(&p, 1, &t, msg, sizeof msg) == VF_EINVAL && !t,
             "states on qs-harmonic refused (%s)", msg);
}

static void test_refused(check_tally *T) {
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, NULL);
  vf_pd_params p;
  char msg[256] = "";
  struct { int level, friction, bisect; double alpha; const char *what; } bad[] = {
      {9, 0, 0, 0, "unknown level"}, {0, 5, 0, 0, "unknown friction"},
      {3, 0, 0, -0.1, "alpha_fixed < 0"}, {2, 0, 1, 0, "bisection on qs-cubic"},
      {3, 0, 0, 0.6, "alpha_fixed 0.6 beyond V* 0.78's alpha_max"}};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    vf_pd_params_default(&p);
    p.level = (vf_model_level)bad[k].level;
    p.friction = (vf_friction)bad[k].friction;
    p.with_bisection = bad[k].bisect;
    p.alpha_fixed = bad[k].alpha;
    vf_fig_table *t = NULL;
    int next = 0;
    int st = vf_pd_compute(tab, &p, 0, &next, &t, NULL, msg, sizeof msg);
    check_true(T, st == VF_EINVAL && !t && msg[0], "refused: %s (%s)", bad[k].what, msg);
    vf_fig_table_free(t);
  }
  vf_shape_table_free(tab);
}

int main(void) {
  check_tally T = {0, 0};
  test_qs_cubic(&T);
  test_fixed_shape(&T, 0.0, 3.97805);
  test_fixed_shape(&T, 0.2385, 0);
  double am = circle_end(0.9);
  test_harmonic(&T, VF_BD_PLANE_ETA_IN, 0.2385, VF_FRICTION_KS, (30 / am - 32) / 23,
                "qs-harmonic eta-in plane");
  test_harmonic(&T, VF_BD_PLANE_ETA_MB, 1.0, VF_FRICTION_QS_MB, (30 / am - 32 - 23) / 16,
                "qs-harmonic eta-mb plane, qs-mb friction");
  test_harmonic(&T, VF_BD_PLANE_ETA_MB, 1.0, VF_FRICTION_KS, 0,
                "qs-harmonic eta-mb plane, ks friction");
  test_energy(&T);
  test_states(&T);
  test_refused(&T);
  return check_done(&T);
}
