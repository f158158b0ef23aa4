/* cont_po_basis.c -- the collocation basis and the orbit view: Gauss-Legendre
 * points, Lagrange basis on the interval nodes, evaluation, interpolation
 * between meshes, extrema and L2 deviation of an orbit (cont/cont_po.h). */
#include <math.h>
#include <stdlib.h>

#include "cont_po_impl.h"

/* Legendre P_m and P_m' at x in [-1, 1] by the three-term recurrence. */
static void legendre(int m, double x, double *P, double *dP) {
  double p0 = 1.0, p1 = x;
  if (m == 0) {
    *P = 1.0;
    *dP = 0.0;
    return;
  }
  for (int k = 2; k <= m; k++) {
    double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  *P = p1;
  *dP = m * (x * p1 - p0) / (x * x - 1.0);
}

/* The m Gauss points z (in (0, 1), increasing) and weights gw (sum 1):
 * Newton on P_m from the Chebyshev-like guesses cos(pi (i + 3/4)/(m + 1/2)). */
void cont_po_gauss(int m, double *z, double *gw) {
  for (int i = 0; i < m; i++) {
    double x = cos(CONT_PO_PI * (i + 0.75) / (m + 0.5)), P, dP;
    for (int it = 0; it < 100; it++) {
      legendre(m, x, &P, &dP);
      double dx = P / dP;
      x -= dx;
      if (fabs(dx) < 1e-16) break;
    }
    legendre(m, x, &P, &dP);
    z[m - 1 - i] = 0.5 * (x + 1.0);
    gw[m - 1 - i] = 1.0 / ((1.0 - x * x) * dP * dP); /* 2/(..) on [-1,1], halved */
  }
}

/* ell_l(tau) for the nodes c (m + 1) -> val[m + 1]. */
void cont_po_lagrange(int m, const double *c, double tau, double *val) {
  for (int l = 0; l <= m; l++) {
    double v = 1.0;
    for (int k = 0; k <= m; k++)
      if (k != l) v *= (tau - c[k]) / (c[l] - c[k]);
    val[l] = v;
  }
}

/* ell_l'(tau) -> der[m + 1] (product rule over the omitted factor r). */
void cont_po_lagrange_deriv(int m, const double *c, double tau, double *der) {
  for (int l = 0; l <= m; l++) {
    double s = 0.0;
    for (int r = 0; r <= m; r++) {
      if (r == l) continue;
      double v = 1.0 / (c[l] - c[r]);
      for (int k = 0; k <= m; k++)
        if (k != l && k != r) v *= (tau - c[k]) / (c[l] - c[k]);
      s += v;
    }
    der[l] = s;
  }
}

/* Interval containing s (binary search; s outside [0,1] clamps). */
static int interval_of(const double *mesh, int N, double s) {
  int lo = 0, hi = N - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (mesh[mid] <= s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/* x(s) of the orbit with nodal values u on mesh (degree m, nodes c). */
static void eval_on(int n, int N, int m, const double *mesh, const double *c,
                    const double *u, double s, double *x) {
  int j = interval_of(mesh, N, s);
  double tau = (s - mesh[j]) / (mesh[j + 1] - mesh[j]), ell[8];
  cont_po_lagrange(m, c, tau, ell);
  for (int r = 0; r < n; r++) x[r] = 0.0;
  for (int l = 0; l <= m; l++)
    for (int r = 0; r < n; r++) x[r] += ell[l] * u[n * (j * m + l) + r];
}

void cont_po_orbit_eval(const cont_po_orbit *o, double s, double *x) {
  eval_on(o->n, o->ntst, o->ncol, o->mesh, o->cnodes, o->u, s, x);
}

void cont_po_sys_interp(const cont_po *w, const double *mesh_from,
                        const double *u, const double *mesh_to, double *out) {
  for (int j = 0; j < w->N; j++)
    for (int l = 0; l < w->m; l++) {
      double s = mesh_to[j] + w->c[l] * (mesh_to[j + 1] - mesh_to[j]);
      eval_on(w->n, w->N, w->m, mesh_from, w->c, u, s, out + w->n * (j * w->m + l));
    }
  for (int r = 0; r < w->n; r++)
    out[w->n * w->N * w->m + r] = u[w->n * w->N * w->m + r];
}

/* Coordinate i of the orbit at s. */
static double coord_at(const cont_po_orbit *o, int i, double s) {
  int n = o->n, m = o->ncol, j = interval_of(o->mesh, o->ntst, s);
  double tau = (s - o->mesh[j]) / (o->mesh[j + 1] - o->mesh[j]), ell[8], v = 0;
  cont_po_lagrange(m, o->cnodes, tau, ell);
  for (int l = 0; l <= m; l++) v += ell[l] * o->u[n * (j * m + l) + i];
  return v;
}

/* Coordinate i at s, signed (sg = +1 min, -1 max). */
static double coord(const cont_po_orbit *o, int i, double s, double sg) {
  return sg * coord_at(o, i, s);
}

/* Position s of node k. */
static double node_s(const cont_po_orbit *o, int k) {
  int m = o->ncol, j = k / m;
  if (j >= o->ntst) return 1.0;
  return o->mesh[j] + o->cnodes[k % m] * (o->mesh[j + 1] - o->mesh[j]);
}

/* Golden-section minimum of sg * x_i on [a, b]; *sb its position. */
static double golden(const cont_po_orbit *o, int i, double sg, double a, double b,
                     double *sb) {
  double g = 0.5 * (sqrt(5.0) - 1), x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = coord(o, i, x1, sg), f2 = coord(o, i, x2, sg);
  for (int it = 0; it < 100 && b - a > 1e-15; it++) {
    if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = coord(o, i, x1, sg);
    else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = coord(o, i, x2, sg);
  }
  *sb = 0.5 * (a + b);
  return coord(o, i, *sb, sg);
}

/* Extremum of sg * x_i: the smallest nodal value picks the node k; the
 * polynomial extremum is sought by golden section between the nodes k - 1
 * and k + 1 (for k at an end of [0, 1] also next to the other end: the
 * orbit is periodic).  Cost O(N m) + O(100 m^2), so event functions built on
 * it stay cheap enough for the finite-difference Jacobian of event curves. */
static double orbit_extremum(const cont_po_orbit *o, int i, double sg,
                             double *sbest) {
  int n = o->n, nk = o->ntst * o->ncol + 1, kb = 0;
  for (int k = 1; k < nk; k++)
    if (sg * o->u[n * k + i] < sg * o->u[n * kb + i]) kb = k;
  double best = sg * o->u[n * kb + i], sb = node_s(o, kb), s, v;
  v = golden(o, i, sg, node_s(o, kb > 0 ? kb - 1 : 0), node_s(o, kb < nk - 1 ? kb + 1 : kb), &s);
  if (v < best) best = v, sb = s;
  if (kb == 0 && (v = golden(o, i, sg, node_s(o, nk - 2), 1.0, &s)) < best) best = v, sb = s;
  if (kb == nk - 1 && (v = golden(o, i, sg, 0.0, node_s(o, 1), &s)) < best) best = v, sb = s;
  if (sbest) *sbest = sb;
  return sg * best;
}

double cont_po_orbit_min(const cont_po_orbit *o, int i, double *smin) {
  return orbit_extremum(o, i, 1.0, smin);
}

double cont_po_orbit_max(const cont_po_orbit *o, int i, double *smax) {
  return orbit_extremum(o, i, -1.0, smax);
}

/* int_0^1 |x - c|^2 ds by m-point Gauss on every interval (exact for the
 * degree-2m integrand up to one degree: error O(h^{2m})). */
double cont_po_orbit_l2dev(const cont_po_orbit *o, const double *c) {
  int m = o->ncol;
  double z[8], gw[8], acc = 0.0;
  cont_po_gauss(m, z, gw);
  for (int r = 0; r < o->n; r++) {
    double mean = 0.0, dev = 0.0;
    for (int pass = c ? 1 : 0; pass < 2; pass++)
      for (int j = 0; j < o->ntst; j++) {
        double h = o->mesh[j + 1] - o->mesh[j];
        for (int i = 0; i < m; i++) {
          double v = coord_at(o, r, o->mesh[j] + h * z[i]);
          if (pass == 0) mean += h * gw[i] * v;
          else dev += h * gw[i] * (v - (c ? c[r] : mean)) * (v - (c ? c[r] : mean));
        }
      }
    acc += dev;
  }
  return acc;
}

void cont_po_matmul(int n, const double *A, const double *B, double *C) {
  for (int c = 0; c < n; c++)
    for (int r = 0; r < n; r++) {
      double acc = 0.0;
      for (int k = 0; k < n; k++) acc += A[r + n * k] * B[k + n * c];
      C[r + n * c] = acc;
    }
}
