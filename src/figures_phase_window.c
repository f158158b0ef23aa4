/* figures_phase_window.c -- the bistable windows of the phase diagram
 * (line 4 of vf_pd_compute, figures.h): the regions of two or more stable
 * tank-treading states, whose edges are fold and Hopf curves of
 * boundary.h.  The number of stable fixed points changes only where a
 * fold or Hopf curve is crossed, so on a line of constant shear it is
 * constant between consecutive curve crossings: one count per piece
 * (fixed_points.h) decides it, and each edge of a bistable piece is
 * bisected on that count so that it lies on the curve, not on the chord
 * of the tracer's polyline. */
#include "vesflow/figures.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/fixed_points.h"
#include "vesflow/status.h"

#include "figures_internal.h"

/* Crossings of one shear line with the curves, at most this many. */
#define WIN_MAX_CROSS 64
/* Bistable pieces on one shear line, at most this many. */
#define WIN_MAX_PIECES 8

typedef struct {
  vf_model *m;
  vf_fp_workspace *fp;
  vf_param_id visc_id;
  double tol;
} win_ctx;

/* Stable fixed points at (visc, shear); negative on a finder failure. */
static int stable_count(const win_ctx *c, double visc, double shear) {
  vf_fixed_point fps[VF_FP_MAX_POINTS];
  size_t n = 0;
  if (vf_model_set_param(c->m, c->visc_id, visc) != VF_SUCCESS ||
      vf_model_set_param(c->m, VF_PAR_SHEAR, shear) != VF_SUCCESS ||
      vf_fp_find(c->fp, c->m, fps, VF_FP_MAX_POINTS, &n) != VF_SUCCESS)
    return -1;
  int k = 0;
  for (size_t i = 0; i < n && i < VF_FP_MAX_POINTS; i++) k += fps[i].stable;
  return k;
}

/* The edge between `in` (two or more stable) and `out` (fewer), bisected
 * to tol relative. */
static double bisect_edge(const win_ctx *c, double in, double out,
                          double shear) {
  for (int it = 0; it < 200 && fabs(out - in) > c->tol * fmax(1.0, fabs(in));
       it++) {
    double mid = 0.5 * (in + out);
    if (stable_count(c, mid, shear) >= 2) in = mid;
    else out = mid;
  }
  return 0.5 * (in + out);
}

static int dbl_cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Viscosities where the polylines of every curve cross ln shear = u,
 * with the box ends, sorted; their number. */
static size_t crossings(const vf_bd_workspace *bd, const vf_pd_params *p,
                        double u, double *x) {
  size_t n = 0;
  x[n++] = p->visc_lo;
  for (size_t c = 0; c < vf_bd_ncurves(bd); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bd, c);
    if (cv->kind != VF_BD_FOLD && cv->kind != VF_BD_HOPF) continue;
    for (size_t i = 0; i + 1 < cv->npoints && n + 1 < WIN_MAX_CROSS; i++) {
      const vf_bd_point *a = vf_bd_get_point(bd, c, i), *b = vf_bd_get_point(bd, c, i + 1);
      double ua = log(a->shear), ub = log(b->shear);
      if ((u - ua) * (u - ub) > 0 || ua == ub) continue;
      x[n++] = a->visc + (b->visc - a->visc) * (u - ua) / (ub - ua);
    }
  }
  x[n++] = p->visc_hi;
  qsort(x, n, sizeof *x, dbl_cmp);
  return n;
}

/* The bistable pieces [lo, hi] of the shear line ln shear = u, adjacent
 * bistable pieces merged, edges bisected; their number (< 0: failure). */
static int pieces_at(const win_ctx *c, const vf_bd_workspace *bd,
                     const vf_pd_params *p, double u, vf__pd_interval *out) {
  double x[WIN_MAX_CROSS], shear = exp(u);
  size_t n = crossings(bd, p, u, x);
  int count[WIN_MAX_CROSS], np = 0;
  for (size_t i = 0; i + 1 < n; i++) {
    count[i] = x[i + 1] > x[i] ? stable_count(c, 0.5 * (x[i] + x[i + 1]), shear) : 0;
    if (count[i] < 0) return -1;
  }
  for (size_t i = 0; i + 1 < n && np < WIN_MAX_PIECES; i++) {
    if (count[i] < 2 || (i > 0 && count[i - 1] >= 2)) continue;
    size_t j = i;
    while (j + 2 < n && count[j + 1] >= 2) j++;
    /* pieces i..j are bistable; their outer neighbours are not */
    double lo = x[i], hi = x[j + 1];
    double in_lo = 0.5 * (x[i] + x[i + 1]), in_hi = 0.5 * (x[j] + x[j + 1]);
    if (i > 0) lo = bisect_edge(c, in_lo, 0.5 * (x[i - 1] + x[i]), shear);
    if (j + 2 < n) hi = bisect_edge(c, in_hi, 0.5 * (x[j + 1] + x[j + 2]), shear);
    out[np++] = (vf__pd_interval){shear, lo, hi, count[i]};
  }
  return np;
}

/* The ln-shear extents of the runs of consecutive bistable_edge points of
 * each curve, merged where they overlap; their number (at most cap). */
static size_t edge_extents(const vf_bd_workspace *bd, double (*ext)[2],
                           size_t cap) {
  size_t n = 0;
  for (size_t c = 0; c < vf_bd_ncurves(bd); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bd, c);
    int open = 0;
    for (size_t i = 0; i < cv->npoints; i++) {
      const vf_bd_point *pt = vf_bd_get_point(bd, c, i);
      double u = log(pt->shear);
      if (!pt->bistable_edge) { open = 0; continue; }
      if (!open && n < cap) { ext[n][0] = ext[n][1] = u; n++; open = 1; }
      if (open) {
        ext[n - 1][0] = fmin(ext[n - 1][0], u);
        ext[n - 1][1] = fmax(ext[n - 1][1], u);
      }
    }
  }
  for (size_t a = 0; a < n; a++)
    for (size_t b = a + 1; b < n; b++)
      if (ext[b][0] <= ext[a][1] && ext[a][0] <= ext[b][1]) {
        ext[a][0] = fmin(ext[a][0], ext[b][0]);
        ext[a][1] = fmax(ext[a][1], ext[b][1]);
        ext[b][0] = ext[n - 1][0];
        ext[b][1] = ext[n - 1][1];
        n--;
        b = a; /* the grown extent may now overlap earlier ones */
      }
  return n;
}

/* One polygon from the pieces k of shear samples [j0, j1): lower edges
 * upwards, upper edges downwards, closed. */
static int polygon_rows(const vf__pd_interval (*pc)[WIN_MAX_PIECES],
                        size_t j0, size_t j1, int k, double vstar, int window,
                        vf_fig_table *t, int series) {
  int st = VF_SUCCESS;
  for (size_t j = j0; j < j1 && st == VF_SUCCESS; j++) {
    double row[VF__PD_NCOL] = {vstar, 4, series, pc[j][k].lo, pc[j][k].shear,
                               pc[j][k].n_stable, window, 0};
    st = vf_fig_table_append(t, row);
  }
  for (size_t j = j1; j-- > j0 && st == VF_SUCCESS;) {
    double row[VF__PD_NCOL] = {vstar, 4, series, pc[j][k].hi, pc[j][k].shear,
                               pc[j][k].n_stable, window, 0};
    st = vf_fig_table_append(t, row);
  }
  if (st == VF_SUCCESS) {
    double row[VF__PD_NCOL] = {vstar, 4, series, pc[j0][k].lo, pc[j0][k].shear,
                               pc[j0][k].n_stable, window, 0};
    st = vf_fig_table_append(t, row);
  }
  return st;
}

/* The windows of one extent [ua, ub]: a polygon per run of consecutive
 * samples with the same number of pieces. */
static int extent_rows(const win_ctx *c, const vf_bd_workspace *bd,
                       const vf_pd_params *p, double ua, double ub,
                       double vstar, vf_fig_table *t, int *series, int *window) {
  size_t ns = p->window_shears;
  vf__pd_interval (*pc)[WIN_MAX_PIECES] = calloc(ns, sizeof *pc);
  int *np = calloc(ns, sizeof *np), st = VF_SUCCESS;
  if (!pc || !np) { free(pc); free(np); return VF_ENOMEM; }
  for (size_t j = 0; j < ns && st == VF_SUCCESS; j++) {
    double u = ua + (ub - ua) * (double)j / (double)(ns - 1);
    np[j] = pieces_at(c, bd, p, u, pc[j]);
    if (np[j] < 0) st = VF_EFAILED;
  }
  for (size_t j0 = 0; j0 < ns && st == VF_SUCCESS;) {
    size_t j1 = j0 + 1;
    while (j1 < ns && np[j1] == np[j0]) j1++;
    for (int k = 0; k < np[j0] && st == VF_SUCCESS; k++) {
      st = polygon_rows((const vf__pd_interval (*)[WIN_MAX_PIECES])pc, j0, j1,
                        k, vstar, *window, t, *series);
      (*series)++;
      (*window)++;
    }
    j0 = j1;
  }
  free(pc);
  free(np);
  return st;
}

int vf__pd_window_rows(const vf_shape_table *table, const vf_params *base,
                       const vf_pd_params *p, const vf_bd_workspace *bd,
                       vf_fig_table *t, int *series, char *msg, size_t len) {
  double ext[32][2];
  size_t n = edge_extents(bd, ext, 32);
  if (n == 0) return VF_SUCCESS;
  int st;
  win_ctx c = {vf_model_alloc(table, base, &st), vf_fp_alloc(NULL),
               vf_bd_visc_param(p->plane), p->window_tol};
  if (!c.m || !c.fp) st = c.m ? VF_ENOMEM : st;
  else st = VF_SUCCESS;
  int window = 0;
  for (size_t k = 0; k < n && st == VF_SUCCESS; k++)
    if (ext[k][1] > ext[k][0])
      st = extent_rows(&c, bd, p, ext[k][0], ext[k][1], base->vstar, t, series,
                       &window);
  if (st != VF_SUCCESS)
    vf__fig_fail(msg, len, st, "bistable window: %s", vf_strerror(st));
  vf_fp_free(c.fp);
  vf_model_free(c.m);
  return st;
}
