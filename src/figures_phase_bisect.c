/* figures_phase_bisect.c -- the bisection check of the phase diagram's
 * tumbling-to-swinging line (line 5 of vf_pd_compute, figures.h): by
 * direct integration and classification (classify.h), bisected in shear
 * at fixed viscosity (vf_tsline) and in viscosity at fixed shear. */
#include "vesflow/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/status.h"

#include "figures_internal.h"
#include "parallel_internal.h"

/* One viscosity sample of the tumbling-to-swinging line. */
typedef struct {
  double visc;
  int has_point;     /* 1 if the line has a point at this viscosity */
  double shear;      /* the point */
  int kind_hi, verified;
  int status;        /* VF_SUCCESS, or why the bisection failed */
  char msg[160];
} ts_sample;

static int is_swinging(int kind) {
  return kind == VF_ATTR_SWINGING_RESET || kind == VF_ATTR_SWINGING_SMOOTH;
}

/* Classify from initial condition ic at one shear. */
static int kind_at(vf_classify_workspace *w, vf_model *m, int ic,
                   double shear, int *kind) {
  double a0, th0;
  vf_attractor a = {0};
  int st = vf_model_set_param(m, VF_PAR_SHEAR, shear);
  if (st != VF_SUCCESS) return st;
  vf_coexist_initial(m, ic, &a0, &th0);
  st = vf_classify(w, a0, th0, &a);
  *kind = a.kind;
  return st;
}

static void ts_sample_compute(vf_classify_workspace *w, vf_model *m,
                              const vf_pd_params *p, ts_sample *s) {
  vf_param_id visc_id = vf_bd_visc_param(p->plane);
  double lo = 0, hi = 0;
  int found = 0;
  s->has_point = 0;
  s->status = vf_model_set_param(m, visc_id, s->visc);
  if (s->status == VF_SUCCESS)
    s->status = vf_tsline_bracket(w, p->shear_lo, p->shear_hi,
                                  (int)p->scan_shear, p->ts.ic, &lo, &hi,
                                  &found, NULL);
  if (s->status != VF_SUCCESS) {
    snprintf(s->msg, sizeof s->msg, "scan at visc %g: %s", s->visc,
             vf_strerror(s->status));
    return;
  }
  if (!found) return;
  vf_tsline_result r;
  s->status = vf_tsline(w, lo, hi, &p->ts, &r, s->msg, sizeof s->msg);
  if (s->status != VF_SUCCESS) return;
  s->has_point = 1;
  s->shear = r.shear;
  s->kind_hi = r.kind_hi;
  s->verified = r.verified;
}

/* Run sample_fn on samples [from, to) of an array of elements of `size`
 * bytes, in parallel: each thread owns a model at base and its classify
 * workspace; a sample whose thread could not allocate them is handed over
 * with w = m = NULL (sample_fn marks it VF_ENOMEM). */
typedef void pd_sample_fn(vf_classify_workspace *w, vf_model *m,
                          const vf_pd_params *p, void *sample);

static int pd_parallel(const vf_shape_table *table, const vf_params *base,
                       const vf_pd_params *p, void *samples, size_t size,
                       size_t from, size_t to, pd_sample_fn *sample_fn) {
  int alloc_failed = 0;
#pragma omp parallel num_threads(vf__thread_count(p->n_threads))
  {
    int st;
    vf_model *m = vf_model_alloc(table, base, &st);
    vf_classify_workspace *w = m ? vf_classify_alloc(m, NULL, &st) : NULL;
    long i;
    if (!w) {
#pragma omp atomic write
      alloc_failed = 1;
    }
#pragma omp for schedule(dynamic, 1)
    for (i = (long)from; i < (long)to; i++)
      sample_fn(w, w ? m : NULL, p, (char *)samples + (size_t)i * size);
    vf_classify_free(w);
    vf_model_free(m);
  }
  return alloc_failed ? VF_ENOMEM : VF_SUCCESS;
}

static void ts_sample_run(vf_classify_workspace *w, vf_model *m,
                          const vf_pd_params *p, void *sample) {
  ts_sample *s = sample;
  if (w) ts_sample_compute(w, m, p, s);
  else s->status = VF_ENOMEM;
}

/* Compute samples [from, to) in parallel. */
static int ts_compute_range(const vf_shape_table *table, const vf_params *base,
                            const vf_pd_params *p, ts_sample *s, size_t from,
                            size_t to) {
  return pd_parallel(table, base, p, s, sizeof *s, from, to, ts_sample_run);
}

static int ts_cmp(const void *a, const void *b) {
  double x = ((const ts_sample *)a)->visc, y = ((const ts_sample *)b)->visc;
  return (x > y) - (x < y);
}

/* Midpoints of the neighbour pairs that need refinement, appended at
 * s[n..]; returns how many. */
static size_t ts_refine_points(const vf_pd_params *p, ts_sample *s, size_t n,
                               size_t cap) {
  size_t added = 0;
  for (size_t i = 0; i + 1 < n && n + added < cap; i++) {
    const ts_sample *a = &s[i], *b = &s[i + 1];
    int need = a->has_point != b->has_point;
    if (a->has_point && b->has_point)
      need = fabs(log(b->shear / a->shear)) > p->refine_dln;
    if (!need) continue;
    memset(&s[n + added], 0, sizeof s[0]);
    s[n + added].visc = 0.5 * (a->visc + b->visc);
    added++;
  }
  return added;
}

/* All samples of the tumbling-to-swinging line, sorted by viscosity;
 * *ns receives their number.  The caller frees *out. */
static int ts_line(const vf_shape_table *table, const vf_params *base,
                   const vf_pd_params *p, ts_sample **out, size_t *ns) {
  size_t cap = p->n_visc << (p->refine_rounds > 12 ? 12 : p->refine_rounds);
  if (cap < p->n_visc) cap = p->n_visc;
  ts_sample *s = calloc(cap, sizeof *s);
  if (!s) return VF_ENOMEM;
  for (size_t i = 0; i < p->n_visc; i++)
    s[i].visc = p->visc_lo +
                (p->visc_hi - p->visc_lo) * (double)i / (double)(p->n_visc - 1);
  size_t n = p->n_visc;
  int st = ts_compute_range(table, base, p, s, 0, n);
  for (int round = 0; round < p->refine_rounds && st == VF_SUCCESS; round++) {
    size_t added = ts_refine_points(p, s, n, cap);
    if (added == 0) break;
    st = ts_compute_range(table, base, p, s, n, n + added);
    n += added;
    qsort(s, n, sizeof *s, ts_cmp);
  }
  *out = s;
  *ns = n;
  return st;
}


/* ------------------------------------------------------------------
 * The same line parametrised by shear: at a fixed shear the viscosity
 * where the attractor passes from swinging (smaller viscosity, next to the
 * tank-treading region) to tumbling.  Independent of vf_tsline (it
 * bisects in the other parameter), so the two agree only if the line is
 * right; where the line is steep in (visc, ln shear) this direction
 * resolves it. */

/* The largest viscosity of the tank-treading boundary at ln(shear) = u:
 * crossings of the polylines of line 1 (rows [first, t->nrow)). */
static int boundary_visc_at(const vf_fig_table *t, size_t first, double u,
                            double *visc) {
  int found = 0;
  for (size_t i = first; i + 1 < vf_fig_table_nrow(t); i++) {
    const double *a = vf_fig_table_row(t, i), *b = vf_fig_table_row(t, i + 1);
    if (a[1] != 1.0 || b[1] != 1.0 || a[2] != b[2]) continue;
    double ua = log(a[4]), ub = log(b[4]);
    if ((u - ua) * (u - ub) > 0 || ua == ub) continue;
    double v = a[3] + (b[3] - a[3]) * (u - ua) / (ub - ua);
    if (!found || v > *visc) *visc = v;
    found = 1;
  }
  return found;
}

typedef struct {
  double shear;
  double visc_start;  /* the boundary's viscosity (search starts right) */
  int has_point;
  double visc;        /* the point */
  int kind_lo, verified;
  int status;
  char msg[160];
} vs_sample;

static int kind_at_visc(vf_classify_workspace *w, vf_model *m,
                        const vf_pd_params *p, double visc, int *kind) {
  int st = vf_model_set_param(m, vf_bd_visc_param(p->plane), visc);
  if (st != VF_SUCCESS) return st;
  return kind_at(w, m, p->ts.ic, vf_model_params(m)->shear, kind);
}

/* Offsets (fractions of the viscosity range) right of the tank-treading
 * boundary at which the search may start, in the order tried: just beyond
 * a Hopf curve the swinging cycle is born with zero amplitude and its
 * transients decay slowly (classification may hit its cap), so a moderate
 * offset comes first; a narrow swinging strip needs the small one. */
static const double vs_start_offsets[] = {0.02, 0.005, 0.05};
enum { VS_NSTART = sizeof vs_start_offsets / sizeof vs_start_offsets[0] };

/* Bracket [lo, hi]: swinging at lo, tumbling at hi, stepping right from
 * the first start that swings, with doubling steps.  *found = 0 if no
 * start swings or no tumbling is met before visc_hi. */
static int vs_bracket(vf_classify_workspace *w, vf_model *m,
                      const vf_pd_params *p, vs_sample *s, double *lo,
                      double *hi, int *found) {
  double range = p->visc_hi - p->visc_lo, step = 1e-2 * range;
  int kind = VF_ATTR_UNDECIDED, st = VF_SUCCESS;
  *found = 0;
  for (int k = 0; k < VS_NSTART; k++) {
    *lo = s->visc_start + vs_start_offsets[k] * range;
    st = kind_at_visc(w, m, p, *lo, &kind);
    if (st != VF_SUCCESS && st != VF_EUNDECIDED) return st;
    if (st == VF_SUCCESS && is_swinging(kind)) break;
  }
  if (!is_swinging(kind)) return VF_SUCCESS;
  s->kind_lo = kind;
  for (double v = *lo + step; v <= p->visc_hi; v = *lo + step) {
    st = kind_at_visc(w, m, p, v, &kind);
    if (st != VF_SUCCESS) return st;
    if (kind == VF_ATTR_TUMBLING) { *hi = v; *found = 1; return st; }
    if (!is_swinging(kind)) return st; /* tank-treading again: no line */
    *lo = v;
    step *= 2;
  }
  return st;
}

/* Bisection; a midpoint whose classification hits its cap is replaced by
 * the points at 0.3 and 0.7 of the bracket (any interior point keeps the
 * bracket valid). */
static int vs_bisect(vf_classify_workspace *w, vf_model *m,
                     const vf_pd_params *p, double *lo, double *hi) {
  static const double tries[] = {0.5, 0.3, 0.7};
  for (int it = 0; it < p->ts.max_bisect && *hi - *lo > p->ts.rel_tol * *hi;
       it++) {
    int kind = VF_ATTR_UNDECIDED, st = VF_EUNDECIDED;
    double x = 0.5 * (*lo + *hi);
    for (int k = 0; k < 3 && st == VF_EUNDECIDED; k++) {
      x = *lo + tries[k] * (*hi - *lo);
      st = kind_at_visc(w, m, p, x, &kind);
    }
    if (st != VF_SUCCESS) return st;
    if (kind == VF_ATTR_TUMBLING) *hi = x;
    else if (is_swinging(kind)) *lo = x;
    else return VF_EFAILED;
  }
  return *hi - *lo <= p->ts.rel_tol * *hi ? VF_SUCCESS : VF_EMAXITER;
}

/* Re-classify the final bracket with the integrator tolerances times
 * ts.tight_factor (as vf_tsline's convergence check). */
static int vs_verify(vf_classify_workspace *w, vf_model *m,
                     const vf_pd_params *p, double lo, double hi,
                     int *verified) {
  vf_classify_params saved = *vf_classify_get_params(w), tight = saved;
  tight.int_rtol *= p->ts.tight_factor;
  tight.int_atol *= p->ts.tight_factor;
  int klo = VF_ATTR_UNDECIDED, khi = VF_ATTR_UNDECIDED;
  int st = vf_classify_set_params(w, &tight);
  if (st == VF_SUCCESS) st = kind_at_visc(w, m, p, lo, &klo);
  if (st == VF_SUCCESS) st = kind_at_visc(w, m, p, hi, &khi);
  int st2 = vf_classify_set_params(w, &saved);
  *verified = is_swinging(klo) && khi == VF_ATTR_TUMBLING;
  return st != VF_SUCCESS ? st : st2;
}

static void vs_sample_compute(vf_classify_workspace *w, vf_model *m,
                              const vf_pd_params *p, vs_sample *s) {
  double lo = 0, hi = 0;
  int found = 0;
  s->has_point = 0;
  s->status = vf_model_set_param(m, VF_PAR_SHEAR, s->shear);
  if (s->status == VF_SUCCESS)
    s->status = vs_bracket(w, m, p, s, &lo, &hi, &found);
  if (s->status == VF_SUCCESS && found)
    s->status = vs_bisect(w, m, p, &lo, &hi);
  if (s->status == VF_SUCCESS && found)
    s->status = vs_verify(w, m, p, lo, hi, &s->verified);
  if (s->status != VF_SUCCESS) {
    snprintf(s->msg, sizeof s->msg, "viscosity bisection at shear %g: %s",
             s->shear, vf_strerror(s->status));
    return;
  }
  if (found && !s->verified) {
    s->status = VF_EFAILED;
    snprintf(s->msg, sizeof s->msg,
             "viscosity bisection at shear %g: the bracket changes class "
             "under tighter tolerances", s->shear);
    return;
  }
  s->has_point = found;
  s->visc = 0.5 * (lo + hi);
}

static void vs_sample_run(vf_classify_workspace *w, vf_model *m,
                          const vf_pd_params *p, void *sample) {
  vs_sample *s = sample;
  if (w) vs_sample_compute(w, m, p, s);
  else s->status = VF_ENOMEM;
}

static int vs_compute(const vf_shape_table *table, const vf_params *base,
                      const vf_pd_params *p, vs_sample *s, size_t n) {
  return pd_parallel(table, base, p, s, sizeof *s, 0, n, vs_sample_run);
}

static int vs_cmp(const void *a, const void *b) {
  double x = ((const vs_sample *)a)->shear, y = ((const vs_sample *)b)->shear;
  return (x > y) - (x < y);
}

static void vs_init(vs_sample *s, double shear, const vf_pd_params *p,
                    const vf_fig_table *t, size_t first) {
  memset(s, 0, sizeof *s);
  s->shear = shear;
  s->visc_start = p->visc_lo;
  boundary_visc_at(t, first, log(shear), &s->visc_start);
}

/* Shear samples: scan_shear log-spaced points; then, in up to
 * refine_rounds rounds, the log-midpoint of every neighbouring pair of
 * which only one has a point (the line's low end, where it meets the
 * tank-treading boundary).  The search at each starts just right of the
 * tank-treading boundary (rows from `first` of t). */
static int vs_line(const vf_shape_table *table, const vf_params *base,
                   const vf_pd_params *p, const vf_fig_table *t, size_t first,
                   vs_sample **out, size_t *ns) {
  size_t n = p->scan_shear, cap = n + 2 * (size_t)p->refine_rounds + 2;
  vs_sample *s = calloc(cap, sizeof *s);
  if (!s) return VF_ENOMEM;
  for (size_t j = 0; j < n; j++)
    vs_init(&s[j], vf_fig_log_grid(p->shear_lo, p->shear_hi, j, n), p, t,
            first);
  int st = vs_compute(table, base, p, s, n);
  for (int round = 0; round < p->refine_rounds && st == VF_SUCCESS; round++) {
    size_t added = 0;
    for (size_t j = 0; j + 1 < n && n + added + 2 <= cap; j++)
      if (s[j].has_point != s[j + 1].has_point)
        vs_init(&s[n + added++], sqrt(s[j].shear * s[j + 1].shear), p, t,
                first);
    if (added == 0) break;
    st = vs_compute(table, base, p, s + n, added);
    n += added;
    qsort(s, n, sizeof *s, vs_cmp);
  }
  *out = s;
  *ns = n;
  return st;
}

static int bpoint_cmp(const void *a, const void *b) {
  const vf__pd_bpoint *x = a, *y = b;
  if (x->visc != y->visc) return (x->visc > y->visc) - (x->visc < y->visc);
  return (x->shear > y->shear) - (x->shear < y->shear);
}

/* The verified points of both parametrisations, sorted by viscosity then
 * shear (the line is monotone: gamma_os increases with the viscosity). */
static int merge_points(const ts_sample *s, size_t n, const vs_sample *v,
                        size_t nv, vf__pd_bpoint **out, size_t *np) {
  vf__pd_bpoint *pts = malloc((n + nv + 1) * sizeof *pts);
  if (!pts) return VF_ENOMEM;
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (s[i].has_point)
      pts[k++] = (vf__pd_bpoint){s[i].visc, s[i].shear, s[i].kind_hi, 1};
  for (size_t i = 0; i < nv; i++)
    if (v[i].has_point)
      pts[k++] = (vf__pd_bpoint){v[i].visc, v[i].shear, v[i].kind_lo, 2};
  qsort(pts, k, sizeof *pts, bpoint_cmp);
  *out = pts;
  *np = k;
  return VF_SUCCESS;
}

static void count_failure(int status, const char *what, size_t *n_failed,
                          char *msg, size_t len) {
  if (status == VF_SUCCESS || !n_failed) return;
  if ((*n_failed)++ == 0)
    vf__fig_fail(msg, len, status, "tumbling-to-swinging bisection: %s", what);
}

int vf__pd_bisect_points(const vf_shape_table *table, const vf_params *base,
                         const vf_pd_params *p, const vf_fig_table *t,
                         size_t first, vf__pd_bpoint **pts, size_t *np,
                         size_t *n_failed, char *msg, size_t len) {
  ts_sample *s = NULL;
  vs_sample *v = NULL;
  size_t n = 0, nv = 0;
  *pts = NULL;
  *np = 0;
  int st = ts_line(table, base, p, &s, &n);
  if (st == VF_SUCCESS) st = vs_line(table, base, p, t, first, &v, &nv);
  for (size_t i = 0; i < n; i++)
    count_failure(s[i].status, s[i].msg, n_failed, msg, len);
  for (size_t i = 0; i < nv; i++)
    count_failure(v[i].status, v[i].msg, n_failed, msg, len);
  if (st == VF_SUCCESS) st = merge_points(s, n, v, nv, pts, np);
  free(s);
  free(v);
  return st;
}
