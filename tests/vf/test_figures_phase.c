/* tests/vf/test_figures_phase.c -- the phase-diagram driver's lines
 * (vf_pd_compute, figures.h) against independent computations:
 *   - line 2 (the continued connection) agrees with vf_tsc_locate at fixed
 *     viscosity, and ends on the tank-treading boundary (line 1);
 *   - line 3 (the reset reading): its reference shear is the exact line's
 *     (= line 2 at the box edge), far above the reading in the eta_mb
 *     plane, equal to it in the eta_in plane (no row flagged);
 *   - line 4 (bistable windows): closed polygons; inside, two stable fixed
 *     points (fixed_points.h), just outside each edge fewer;
 *   - line 5 (bisection check): within the bisection's tolerance of the
 *     exact line;
 *   - the f3 reading reaches the lines; bad parameters are refused;
 *     no NaN anywhere. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "fig_table_check.h"
#include "vesflow/figures.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"


/* Rows of line `line` into idx[] (at most cap); their number. */
static size_t rows_of(const vf_fig_table *t, int line, size_t *idx, size_t cap) {
  size_t n = 0;
  for (size_t i = 0; i < vf_fig_table_nrow(t) && n < cap; i++)
    if (col(t, i, "line") == line) idx[n++] = i;
  return n;
}

static vf_fig_table *compute(const vf_shape_table *tab, const vf_pd_params *p,
                             check_tally *T, const char *what) {
  vf_fig_table *t = NULL;
  int next = 0;
  size_t nfail = 0;
  char msg[256] = "";
  int st = vf_pd_compute(tab, p, 0, &next, &t, &nfail, msg, sizeof msg);
  check_true(T, st == VF_SUCCESS && t, "%s: computed (%s)", what, msg);
  if (t) check_true(T, all_finite(t), "%s: %zu rows, no NaN or inf", what,
                    vf_fig_table_nrow(t));
  return t;
}

/* The exact connection at viscosity v by Brent in shear (independent of
 * the continuation). */
static double located(const vf_shape_table *tab, vf_bd_plane plane,
                      double fixed, vf_f3_reading f3, double v, double g) {
  vf_params mp;
  vf_params_default(&mp);
  mp.vstar = vf_shape_table_vstar(tab);
  mp.eta_in = plane == VF_BD_PLANE_ETA_IN ? v : fixed;
  mp.eta_mb = plane == VF_BD_PLANE_ETA_IN ? fixed : v;
  mp.shear = g;
  mp.f3 = f3;
  int st;
  vf_model *m = vf_model_alloc(tab, &mp, &st);
  vf_tsc_workspace *w = m ? vf_tsc_alloc(m, NULL, &st) : NULL;
  vf_tsc_locate_result r = {0};
  if (w) st = vf_tsc_locate(w, g * 0.97, g * 1.03, 0.0, &r, NULL, 0);
  vf_tsc_free(w);
  vf_model_free(m);
  return st == VF_SUCCESS ? r.shear : NAN;
}

static void check_line2(check_tally *T, const vf_shape_table *tab,
                        const vf_pd_params *p, const vf_fig_table *t,
                        const char *what) {
  size_t idx[512], n = rows_of(t, 2, idx, 512);
  check_true(T, n >= 10, "%s: line 2 has %zu points", what, n);
  if (n < 10) return;
  int order = 1;
  for (size_t k = 1; k < n; k++)
    order &= col(t, idx[k], "visc") > col(t, idx[k - 1], "visc") &&
             col(t, idx[k], "shear") >= col(t, idx[k - 1], "shear");
  check_true(T, order, "%s: line 2 by increasing viscosity, shear rising", what);
  size_t pick[3] = {1, n / 2, n - 2};
  for (int k = 0; k < 3; k++) {
    double v = col(t, idx[pick[k]], "visc"), g = col(t, idx[pick[k]], "shear");
    check_close(T, g, located(tab, p->plane, p->fixed_visc, p->f3, v, g), 1e-9, 0,
                "%s: line 2 at visc %.6g = vf_tsc_locate", what, v);
  }
  check_true(T, col(t, idx[0], "label") == VF_TSC_STOP_UNDEFINED,
             "%s: line 2 ends on the tank-treading boundary (stop %g)", what,
             col(t, idx[0], "label"));
  /* the end lies on line 1 at its shear (the boundary is steep there) */
  double u = log(col(t, idx[0], "shear")), v_end = col(t, idx[0], "visc"), vb = -1;
  for (size_t i = 0; i + 1 < vf_fig_table_nrow(t); i++) {
    if (col(t, i, "line") != 1 || col(t, i + 1, "line") != 1 ||
        col(t, i, "series") != col(t, i + 1, "series"))
      continue;
    double ua = log(col(t, i, "shear")), ub = log(col(t, i + 1, "shear"));
    if ((u - ua) * (u - ub) > 0 || ua == ub) continue;
    double x = col(t, i, "visc") + (col(t, i + 1, "visc") - col(t, i, "visc")) *
                                       (u - ua) / (ub - ua);
    if (fabs(x - v_end) < fabs(vb - v_end)) vb = x;
  }
  check_close(T, v_end, vb, 0, 2e-3, "%s: line 2's end on line 1", what);
}

static int stable_at(const vf_shape_table *tab, vf_bd_plane plane,
                     double fixed, double v, double g) {
  vf_params mp;
  vf_params_default(&mp);
  mp.vstar = vf_shape_table_vstar(tab);
  mp.eta_in = plane == VF_BD_PLANE_ETA_IN ? v : fixed;
  mp.eta_mb = plane == VF_BD_PLANE_ETA_IN ? fixed : v;
  mp.shear = g;
  int st, k = 0;
  vf_model *m = vf_model_alloc(tab, &mp, &st);
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  if (m && w && vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n) == VF_SUCCESS)
    for (size_t i = 0; i < n && i < VF_FP_MAX_POINTS; i++) k += fp[i].stable;
  else k = -1;
  vf_fp_free(w);
  vf_model_free(m);
  return k;
}

/* Every window: closed; at each shear row pair (lo, hi) with hi - lo above
 * 1e-5, 2 stable inside, fewer at 1e-7 relative outside each edge. */
static void check_windows(check_tally *T, const vf_shape_table *tab,
                          const vf_pd_params *p, const vf_fig_table *t,
                          const char *what) {
  size_t idx[4096], n = rows_of(t, 4, idx, 4096), nwin = 0, tested = 0;
  int closed = 1, inside = 1, edges = 1;
  for (size_t a = 0; a < n;) {
    size_t b = a;
    while (b + 1 < n && col(t, idx[b + 1], "series") == col(t, idx[a], "series")) b++;
    nwin++;
    closed &= col(t, idx[a], "visc") == col(t, idx[b], "visc") &&
              col(t, idx[a], "shear") == col(t, idx[b], "shear");
    size_t m = (b - a) / 2; /* rows a..a+m-1 lower edges, then upper */
    for (size_t j = 0; j < m; j += 4) {
      double lo = col(t, idx[a + j], "visc"), hi = col(t, idx[b - 1 - j], "visc");
      double g = col(t, idx[a + j], "shear");
      if (hi - lo < 1e-5 || col(t, idx[b - 1 - j], "shear") != g) continue;
      tested++;
      inside &= stable_at(tab, p->plane, p->fixed_visc, 0.5 * (lo + hi), g) >= 2;
      double d = 1e-7 * fmax(1.0, lo);
      if (lo > p->visc_lo) edges &= stable_at(tab, p->plane, p->fixed_visc, lo - d, g) < 2;
      if (hi < p->visc_hi) edges &= stable_at(tab, p->plane, p->fixed_visc, hi + d, g) < 2;
    }
    a = b + 1;
  }
  check_true(T, nwin >= 1 && closed, "%s: %zu bistable windows, closed polygons",
             what, nwin);
  check_true(T, tested >= 3 && inside, "%s: two stable states inside (%zu shears)",
             what, tested);
  check_true(T, edges, "%s: fewer than two 1e-7 outside every edge", what);
}

/* The diagram of p with the checks of every plane (line 2, windows); NULL
 * if it was not computed. */
static vf_fig_table *compute_checked(const vf_shape_table *tab, const vf_pd_params *p,
                                     check_tally *T, const char *what) {
  vf_fig_table *t = compute(tab, p, T, what);
  if (!t) return NULL;
  check_line2(T, tab, p, t, what);
  check_windows(T, tab, p, t, what);
  return t;
}

/* The defaults with the window scan of these tests: 21 shears, 2 threads. */
static void test_params_default(vf_pd_params *p) {
  vf_pd_params_default(p);
  p->window_shears = 21;
  p->n_threads = 2;
}

/* How many of the rows idx[0..n) are flagged (flag 1). */
static size_t n_flagged(const vf_fig_table *t, const size_t *idx, size_t n) {
  size_t flagged = 0;
  for (size_t k = 0; k < n; k++) flagged += col(t, idx[k], "flag") == 1;
  return flagged;
}

/* eta_mb plane (V* 0.78, eta_in* 1): the reading lies far below the line */
static void test_eta_mb(check_tally *T, const vf_shape_table *tab) {
  vf_pd_params p;
  test_params_default(&p);
  p.plane = VF_BD_PLANE_ETA_MB;
  p.fixed_visc = 1.0;
  p.visc_lo = 0.0;
  vf_fig_table *t = compute_checked(tab, &p, T, "eta-mb");
  if (!t) return;
  size_t i2[512], i3[512], n2 = rows_of(t, 2, i2, 512), n3 = rows_of(t, 3, i3, 512);
  size_t flagged = n_flagged(t, i3, n3);
  check_true(T, n3 >= 10 && flagged >= 5, "eta-mb: reading has %zu points, %zu "
             "differ from the exact line", n3, flagged);
  if (n2 && n3) {
    double r = col(t, i3[n3 - 1], "ref_shear"), g = col(t, i3[n3 - 1], "shear");
    check_close(T, col(t, i3[n3 - 1], "visc"), 10.0, 1e-12, 0,
                "eta-mb: reading ends on the box edge");
    check_close(T, r, col(t, i2[n2 - 1], "shear"), 1e-9, 0,
                "eta-mb: its reference at eta_mb* 10 = line 2 there");
    check_true(T, g < 0.5 * r, "eta-mb: reading %.6g far below the exact %.6g "
               "at eta_mb* 10", g, r);
  }
  /* the f3 reading reaches the line: eta_mb enters B through f2 f3 */
  double dev = n2 ? col(t, i2[n2 - 1], "shear") : 0;
  vf_fig_table_free(t);
  p.f3 = VF_F3_FULL;
  p.visc_lo = 8.0;
  p.alpha_reset = 0;
  t = compute(tab, &p, T, "eta-mb, f3 full");
  if (!t) return;
  n2 = rows_of(t, 2, i2, 512);
  if (n2) {
    double g = col(t, i2[n2 - 1], "shear");
    check_true(T, fabs(g / dev - 1) > 1e-3, "f3 full moves the line at eta_mb* 10: "
               "%.10g vs %.10g (deviatoric)", g, dev);
    check_close(T, g, located(tab, p.plane, 1.0, VF_F3_FULL, 10.0, g), 1e-9, 0,
                "f3 full: line 2 at eta_mb* 10 = vf_tsc_locate (full)");
  }
  check_true(T, rows_of(t, 3, i3, 512) == 0, "alpha_reset 0: no reading line");
  vf_fig_table_free(t);
}

/* eta_in plane (V* 0.78, eta_mb* 0), a box around the line's lower part,
 * with the bisection check */
static void test_eta_in(check_tally *T, const vf_shape_table *tab) {
  vf_pd_params p;
  test_params_default(&p);
  p.visc_lo = 3.5;
  p.visc_hi = 5.5;
  p.shear_lo = 1.0;
  p.shear_hi = 30.0;
  p.with_bisection = 1;
  p.n_visc = 4;
  p.scan_shear = 7;
  p.refine_rounds = 1;
  vf_fig_table *t = compute_checked(tab, &p, T, "eta-in");
  if (!t) return;
  size_t i3[512], i5[512], n3 = rows_of(t, 3, i3, 512), n5 = rows_of(t, 5, i5, 512);
  size_t flagged = n_flagged(t, i3, n3);
  check_true(T, n3 >= 1 && flagged == 0, "eta-in: reading (%zu points) equal to "
             "the exact line", n3);
  size_t n_shear = 0;
  double worst = 0;
  for (size_t k = 0; k < n5; k++) {
    if (col(t, i5[k], "flag") != 1) continue;
    n_shear++;
    double r = col(t, i5[k], "ref_shear");
    worst = fmax(worst, r > 0 ? fabs(col(t, i5[k], "shear") / r - 1) : INFINITY);
  }
  check_true(T, n_shear >= 2, "eta-in: %zu bisection points in shear", n_shear);
  check_le(T, worst, 2 * p.ts.rel_tol,
           "eta-in: bisection within its tolerance of the exact line");
  vf_fig_table_free(t);
}

static void test_refused(check_tally *T, const vf_shape_table *tab) {
  vf_pd_params p;
  char msg[256];
  vf_pd_params_default(&p);
  p.alpha_reset = 0.5;
  check_true(T, vf_pd_params_check(&p, msg, sizeof msg) == VF_EINVAL,
             "alpha_reset 0.5 refused (%s)", msg);
  vf_pd_params_default(&p);
  p.f3 = (vf_f3_reading)7;
  check_true(T, vf_pd_params_check(&p, msg, sizeof msg) == VF_EINVAL,
             "unknown f3 refused (%s)", msg);
  vf_pd_params_default(&p);
  p.window_shears = 1;
  vf_fig_table *t = NULL;
  int next = 0;
  check_true(T, vf_pd_compute(tab, &p, 0, &next, &t, NULL, msg, sizeof msg) ==
                    VF_EINVAL && t == NULL,
             "window_shears 1 refused before any row (%s)", msg);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.78, NULL, &st);
  check_true(&T, tab != NULL, "shape table V* 0.78");
  if (!tab) return check_done(&T);
  test_eta_mb(&T, tab);
  test_eta_in(&T, tab);
  test_refused(&T, tab);
  vf_shape_table_free(tab);
  return check_done(&T);
}
