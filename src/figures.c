/* figures.c -- the tables every figure driver fills, the logarithmic shear
 * grid and the argument checks the drivers share (figures.h;
 * docs/model.md section 6). */
#include "vesflow/figures.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vesflow/status.h"

#include "figures_internal.h"

/* ================================================================ tables */

struct vf_fig_table {
  size_t ncol, nrow, cap; /* cap in rows */
  const char *const *names;
  double *data;           /* row-major, nrow * ncol used */
};

vf_fig_table *vf_fig_table_alloc(size_t ncol, const char *const *names) {
  if (ncol == 0 || !names) return NULL;
  vf_fig_table *t = calloc(1, sizeof *t);
  if (!t) return NULL;
  t->ncol = ncol;
  t->names = names;
  return t;
}

void vf_fig_table_free(vf_fig_table *t) {
  if (!t) return;
  free(t->data);
  free(t);
}

int vf_fig_table_append(vf_fig_table *t, const double *row) {
  if (!t || !row) return VF_EINVAL;
  for (size_t j = 0; j < t->ncol; j++)
    if (!isfinite(row[j])) return VF_EDOM;
  if (t->nrow == t->cap) {
    size_t cap = t->cap ? 2 * t->cap : 64;
    double *d = realloc(t->data, cap * t->ncol * sizeof *d);
    if (!d) return VF_ENOMEM;
    t->data = d;
    t->cap = cap;
  }
  memcpy(t->data + t->nrow * t->ncol, row, t->ncol * sizeof *row);
  t->nrow++;
  return VF_SUCCESS;
}

size_t vf_fig_table_ncol(const vf_fig_table *t) { return t ? t->ncol : 0; }
size_t vf_fig_table_nrow(const vf_fig_table *t) { return t ? t->nrow : 0; }

const char *vf_fig_table_name(const vf_fig_table *t, size_t col) {
  return t && col < t->ncol ? t->names[col] : NULL;
}

long vf_fig_table_col(const vf_fig_table *t, const char *name) {
  if (!t || !name) return -1;
  for (size_t j = 0; j < t->ncol; j++)
    if (strcmp(t->names[j], name) == 0) return (long)j;
  return -1;
}

const double *vf_fig_table_row(const vf_fig_table *t, size_t i) {
  return t && i < t->nrow ? t->data + i * t->ncol : NULL;
}

double vf_fig_table_get(const vf_fig_table *t, size_t i, size_t col) {
  if (!t || i >= t->nrow || col >= t->ncol) return NAN;
  return t->data[i * t->ncol + col];
}

double vf_fig_log_grid(double lo, double hi, size_t j, size_t n) {
  if (n <= 1) return lo;
  if (j == n - 1) return hi; /* exact end point */
  return lo * pow(hi / lo, (double)j / (double)(n - 1));
}

/* ============================================================= helpers */

int vf__fig_fail(char *msg, size_t len, int st, const char *fmt, ...) {
  if (msg && len) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, len, fmt, ap);
    va_end(ap);
  }
  return st;
}

void vf__fig_point_params(double vstar, double eta_in, double eta_mb,
                          double shear, vf_params *mp) {
  vf_params_default(mp);
  mp->vstar = vstar;
  mp->eta_in = eta_in;
  mp->eta_mb = eta_mb;
  mp->shear = shear;
}

int vf__fig_check_model_point(double vstar, double eta_in, double eta_mb,
                              char *msg, size_t len) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  return vf_params_check(&p, msg, len);
}

int vf__fig_check_shear_grid(double lo, double hi, size_t n, char *msg,
                             size_t len) {
  if (!(lo > 0 && hi >= lo && isfinite(hi) && hi <= 1e6))
    return vf__fig_fail(msg, len, VF_EINVAL,
                        "shear range: need 0 < lo <= hi <= 1e6, got %g .. %g",
                        lo, hi);
  if (n < 1 || n > 100000)
    return vf__fig_fail(msg, len, VF_EINVAL, "shear points: need 1 .. 100000");
  return VF_SUCCESS;
}

int vf__fig_check_threads(int n, char *msg, size_t len) {
  if (n < 0 || n > 1024)
    return vf__fig_fail(msg, len, VF_EINVAL, "n_threads must be in [0, 1024]");
  return VF_SUCCESS;
}
