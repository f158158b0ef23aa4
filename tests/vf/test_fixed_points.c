/* test_fixed_points.c -- vf_fp_find: every tank-treading fixed point.
 *
 * Checks (docs/model.md section 5):
 *  - every point: residual < 1e-12, a root of the scalar equation h(s), the
 *    two conditions cos 2theta = 1/B and sin 2theta = 3 F'/(16 pi V* shear)
 *    (F' from the shape table, independent of h), B >= 1;
 *  - the set equals a brute-force scan (grid in (s, theta) + a plain Newton
 *    written here from every grid point, deduplicated) at several parameter
 *    sets, one with 3 fixed points;
 *  - eigenvalues: closed form vs the Jacobian of the (alpha, theta) field
 *    by central differences (a different coordinate: eigenvalues at a fixed
 *    point are coordinate free);
 *  - a near-tangent pair (two roots ~1e-6 apart just before a fold, located
 *    by bisection on the count) is found, while a 200-point sign-change
 *    scan of h misses it;
 *  - stability by direct integration (local RK4): a perturbation of a stable
 *    point decays, one of a saddle grows;
 *  - the fixed-shape property: on the theta > 0 branch (eta_mb = 0) theta = 0
 *    exactly where B(prolate) = 1, for every shear;
 *  - bad input gives a status, not a crash. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "model_rk4.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846
#define MAXP 64

typedef struct {
  double s, theta;
} pt2;

static double wrap(double th) { return th - PI * floor(th / PI + 0.5); }

/* Plain damped Newton on the vector field, written independently of the
 * library's polish.  Returns 1 on convergence to max|f| < 1e-13. */
static int plain_newton(const vf_model *m, double y[2]) {
  double f[2], J[4];
  if (vf_model_rhs(m, y, f) != VF_SUCCESS) return 0;
  for (int it = 0; it < 80; it++) {
    double r = fmax(fabs(f[0]), fabs(f[1]));
    if (r < 1e-13) return 1;
    if (vf_model_jac(m, y, J) != VF_SUCCESS) return 0;
    double det = J[0] * J[3] - J[1] * J[2];
    if (det == 0.0) return 0;
    double d0 = -(J[3] * f[0] - J[1] * f[1]) / det;
    double d1 = -(J[0] * f[1] - J[2] * f[0]) / det;
    double lam = 1.0;
    int moved = 0;
    for (int k = 0; k < 40 && !moved; k++, lam *= 0.5) {
      double yt[2] = {y[0] + lam * d0, y[1] + lam * d1}, ft[2];
      if (vf_model_rhs(m, yt, ft) != VF_SUCCESS) continue;
      if (fmax(fabs(ft[0]), fabs(ft[1])) < r) {
        y[0] = yt[0]; y[1] = yt[1]; f[0] = ft[0]; f[1] = ft[1];
        moved = 1;
      }
    }
    if (!moved) return 0;
  }
  return 0;
}

/* Brute force: Newton from every point of an ns x nt grid on
 * (0, s_max) x (-pi/2, pi/2], deduplicated. */
static int brute_force(const vf_model *m, pt2 *pts, int ns, int nt) {
  int n = 0;
  double smax = vf_model_s_max(m);
  for (int i = 0; i < ns; i++)
    for (int j = 0; j < nt; j++) {
      double y[2] = {smax * (i + 0.5) / ns, -0.5 * PI + PI * (j + 0.5) / nt};
      if (!plain_newton(m, y)) continue;
      if (!(y[0] > 0.0 && y[0] < smax)) continue;
      int dup = 0;
      for (int k = 0; k < n && !dup; k++)
        dup = fabs(pts[k].s - y[0]) < 1e-8 && fabs(wrap(pts[k].theta - y[1])) < 1e-8;
      if (!dup && n < MAXP) pts[n++] = (pt2){y[0], wrap(y[1])};
    }
  return n;
}

/* Eigenvalues of the (alpha, theta) Jacobian by central differences of
 * vf_model_rhs_alpha: real parts sum and product (tr, det). */
static void alpha_jacobian_trdet(const vf_model *m, double alpha, double theta,
                                 double *tr, double *det) {
  /* the (alpha, theta) field is singular at alpha_max (sqrt): keep the
   * alpha step well inside the distance to it */
  double gap = vf_model_alpha_max(m) - alpha, J[4];
  double hs[2] = {fmin(1e-6, 1e-3 * gap), 1e-6};
  double x[2] = {alpha, theta};
  for (int j = 0; j < 2; j++) {
    double h = hs[j], xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]}, fp[2], fm[2];
    xp[j] += h;
    xm[j] -= h;
    vf_model_rhs_alpha(m, xp[0], xp[1], &fp[0], &fp[1]);
    vf_model_rhs_alpha(m, xm[0], xm[1], &fm[0], &fm[1]);
    for (int i = 0; i < 2; i++) J[2 * i + j] = (fp[i] - fm[i]) / (2 * h);
  }
  *tr = J[0] + J[3];
  *det = J[0] * J[3] - J[1] * J[2];
}

static void check_point(check_tally *T, const vf_model *m, const vf_fixed_point *fp,
                        const char *tag) {
  const vf_params *p = vf_model_params(m);
  check_le(T, fp->residual, 1e-12, "%s: residual < 1e-12 at alpha %.6f", tag, fp->alpha);
  double y[2] = {fp->s, fp->theta}, f[2];
  vf_model_rhs(m, y, f);
  check_le(T, fmax(fabs(f[0]), fabs(f[1])), 1e-12, "%s: rhs re-evaluated < 1e-12", tag);
  double h;
  vf_fp_scalar(m, fp->s, &h);
  check_le(T, fabs(h), 1e-12, "%s: |h(s)| (scalar equation)", tag);
  vf_shape_point sp;
  vf_shape_table_eval(vf_model_table(m), fp->s, &sp);
  double c = 3.0 / (16.0 * PI * p->vstar * p->shear);
  check_close(T, cos(2 * fp->theta), 1.0 / vf_model_B(m, fp->alpha), 0, 1e-11,
              "%s: cos 2theta = 1/B", tag);
  check_close(T, sin(2 * fp->theta), c * sp.dF_dalpha, 0, 1e-10,
              "%s: sin 2theta = 3 F'/(16 pi V* shear)", tag);
  check_true(T, fp->B >= 1.0 - 1e-12, "%s: B >= 1 (B = %.12g)", tag, fp->B);
  check_close(T, fp->eig_re[0] + fp->eig_re[1], fp->trace, 1e-12, 1e-12,
              "%s: eigenvalue sum = trace", tag);
  double prod = fp->eig_re[0] * fp->eig_re[1] + fp->eig_im[0] * fp->eig_im[0];
  if (fp->eig_im[0] == 0.0) prod = fp->eig_re[0] * fp->eig_re[1];
  check_close(T, prod, fp->det, 1e-10, 1e-12, "%s: eigenvalue product = det", tag);
  double tra, deta;
  alpha_jacobian_trdet(m, fp->alpha, fp->theta, &tra, &deta);
  check_close(T, fp->trace, tra, 1e-6, 1e-7 * fabs(p->shear),
              "%s: trace = trace of the FD (alpha, theta) Jacobian", tag);
  check_close(T, fp->det, deta, 1e-6, 1e-7 * p->shear * p->shear,
              "%s: det = det of the FD (alpha, theta) Jacobian", tag);
}

/* Compare with the brute-force scan; returns the number of points. */
/* The model of the table tab (V* vstar) at the viscosities and shear. */
static vf_model *model_at(vf_shape_table *tab, double vstar, double eta_in, double eta_mb,
                          double shear) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  p.shear = shear;
  int st;
  return vf_model_alloc(tab, &p, &st);
}

static size_t check_set(check_tally *T, vf_fp_workspace *w, vf_shape_table *tab,
                        double vstar, double eta_in, double eta_mb, double shear) {
  vf_model *m = model_at(tab, vstar, eta_in, eta_mb, shear);
  char tag[96];
  snprintf(tag, sizeof tag, "V* %.2f eta_in %.4g eta_mb %.4g shear %.4g", vstar, eta_in,
           eta_mb, shear);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  int st = vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
  check_true(T, st == VF_SUCCESS && n >= 1, "%s: find ok, %zu points", tag, n);
  for (size_t i = 0; i < n; i++) check_point(T, m, &fp[i], tag);
  for (size_t i = 1; i < n; i++)
    check_true(T, fp[i].alpha > fp[i - 1].alpha, "%s: sorted by alpha", tag);
  pt2 bf[MAXP];
  int nb = brute_force(m, bf, 48, 48);
  check_true(T, (size_t)nb == n, "%s: brute force finds %d points, finder %zu", tag, nb, n);
  int matched = 0;
  for (int k = 0; k < nb; k++)
    for (size_t i = 0; i < n; i++)
      if (fabs(bf[k].s - fp[i].s) < 1e-9 && fabs(wrap(bf[k].theta - fp[i].theta)) < 1e-9) {
        matched++;
        break;
      }
  check_true(T, matched == nb, "%s: every brute-force point matched to 1e-9 (%d of %d)", tag,
             matched, nb);
  vf_model_free(m);
  return n;
}

static size_t count_at(vf_fp_workspace *w, vf_model *m, double shear, vf_fixed_point *fp) {
  size_t n = 0;
  vf_model_set_param(m, VF_PAR_SHEAR, shear);
  if (vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n) != VF_SUCCESS) return 0;
  return n;
}

/* Smallest s-distance between two points of the set. */
static double min_sep(const vf_fixed_point *fp, size_t n, size_t *ia) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < n; i++)
    for (size_t j = i + 1; j < n; j++)
      if (fabs(fp[i].s - fp[j].s) < best) {
        best = fabs(fp[i].s - fp[j].s);
        *ia = i;
      }
  return best;
}

/* A fold in shear (3 -> 1 points), located by bisection on the count; then
 * parameters just before it where the merging pair is ~1e-6 apart. */
static void check_near_tangent(check_tally *T, vf_fp_workspace *w, vf_shape_table *tab) {
  vf_model *m = model_at(tab, 0.78, 2.385, 0.0, 1.0);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  double lo = 0.5, hi = 2.0;
  check_true(T, count_at(w, m, lo, fp) == 3 && count_at(w, m, hi, fp) == 1,
             "near-tangent: 3 points at shear %.3g, 1 at %.3g", lo, hi);
  while (hi - lo > 1e-14 * hi) {
    double mid = 0.5 * (lo + hi);
    if (count_at(w, m, mid, fp) == 3) lo = mid; else hi = mid;
  }
  printf("     fold by bisection on the count: shear = %.15g\n", lo);
  size_t ia = 0;
  double d1 = 1e-6 * lo;
  count_at(w, m, lo - d1, fp);
  double sep1 = min_sep(fp, 3, &ia);
  double delta = d1 * (1e-6 / sep1) * (1e-6 / sep1); /* sep ~ sqrt(delta) */
  double shear = lo - delta;
  size_t n = count_at(w, m, shear, fp);
  check_true(T, n == 3, "near-tangent: 3 points at shear_fold - %.3g", delta);
  double sep = min_sep(fp, n, &ia);
  check_true(T, sep > 2e-7 && sep < 5e-6, "near-tangent: the merging pair is %.3g apart in s", sep);
  for (size_t i = 0; i < n; i++) check_point(T, m, &fp[i], "near-tangent");
  /* h has opposite signs between and outside the pair: two genuine roots */
  double a = fp[ia].s, b = fp[ia + 1].s, ha, hm, hb;
  double lo_s = fmin(a, b), hi_s = fmax(a, b);
  vf_fp_scalar(m, lo_s - (hi_s - lo_s), &ha);
  vf_fp_scalar(m, 0.5 * (lo_s + hi_s), &hm);
  vf_fp_scalar(m, hi_s + (hi_s - lo_s), &hb);
  check_true(T, (ha > 0) == (hb > 0) && (hm > 0) != (ha > 0),
             "near-tangent: h changes sign twice (%.3g, %.3g, %.3g)", ha, hm, hb);
  /* a uniform 200-point sign-change scan of h sees only the isolated root */
  double smax = vf_model_s_max(m), hprev;
  int changes = 0;
  vf_fp_scalar(m, 0.0, &hprev);
  for (int i = 1; i <= 200; i++) {
    double hv;
    vf_fp_scalar(m, smax * i / 200.0, &hv);
    if ((hv > 0) != (hprev > 0)) changes++;
    hprev = hv;
  }
  check_true(T, changes == 1, "near-tangent: a 200-point sign scan sees %d sign change(s)",
             changes);
  check_true(T, count_at(w, m, lo + 2 * (hi - lo) + 1e-9, fp) == 1,
             "near-tangent: 1 point just past the fold");
  vf_model_free(m);
}

/* Local RK4 integration of the (s, theta) field (model_rk4.h). */
static void rk4(const vf_model *m, double y[2], double dt, int nsteps) {
  for (int k = 0; k < nsteps && model_rk4_step(m, y, dt) == VF_SUCCESS; k++) {
  }
}

static void check_integration(check_tally *T, vf_fp_workspace *w, vf_shape_table *tab) {
  vf_model *m = model_at(tab, 0.78, 2.385, 0.0, 0.37);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n;
  vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
  int nstable = 0, nsaddle = 0;
  for (size_t i = 0; i < n; i++) {
    double rate = fabs(fp[i].eig_re[0]);
    double tend = 12.0 / fmax(rate, 1e-3), dt = fmin(1e-2, 0.05 / fabs(fp[i].eig_re[1]));
    int steps = (int)ceil(tend / dt);
    double y[2] = {fp[i].s + 1.3e-4, fp[i].theta - 0.7e-4};
    double d0 = hypot(1.3e-4, 0.7e-4);
    rk4(m, y, tend / steps, steps);
    double d1 = hypot(y[0] - fp[i].s, y[1] - fp[i].theta);
    if (fp[i].stable) {
      nstable++;
      check_le(T, d1 / d0, 1e-3, "integration: perturbation of the stable %s at alpha %.4f decays",
               vf_fp_type_name(fp[i].type), fp[i].alpha);
    } else if (fp[i].type == VF_FP_SADDLE) {
      nsaddle++;
      check_true(T, d1 / d0 > 10.0, "integration: perturbation of the saddle at alpha %.4f grows (x%.3g)",
                 fp[i].alpha, d1 / d0);
    }
  }
  check_true(T, nstable >= 1 && nsaddle >= 1, "integration: tested %d stable, %d saddle", nstable,
             nsaddle);
  vf_model_free(m);
}

/* theta of the stable fixed point with the largest theta (the tank-treading
 * branch), NAN if none. */
static double branch_theta(vf_fp_workspace *w, vf_model *m, double eta_in) {
  vf_model_set_param(m, VF_PAR_ETA_IN, eta_in);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n;
  if (vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n) != VF_SUCCESS) return NAN;
  double best = NAN;
  for (size_t i = 0; i < n; i++)
    if (fp[i].stable && !(fp[i].theta <= best)) best = fp[i].theta;
  return best;
}

/* eta_in where B(prolate) = 1 at eta_mb = 0, by bisection on vf_model_B. */
static double eta_c_from_B(vf_model *m, double alpha_p) {
  double lo = 1.0, hi = 20.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; it++) {
    double mid = 0.5 * (lo + hi);
    vf_model_set_param(m, VF_PAR_ETA_IN, mid);
    if (vf_model_B(m, alpha_p) > 1.0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void check_fixed_shape(check_tally *T, vf_fp_workspace *w, double vstar, double quoted) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(vstar, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  vf_model *m = vf_model_alloc(tab, &p, &st);
  double eta_c = eta_c_from_B(m, vf_shape_table_alpha_prolate(tab));
  check_close(T, eta_c, quoted, 0, 5e-4, "fixed shape V* %.2f: eta_in where B(prolate) = 1", vstar);
  const double shears[3] = {0.37, 2.385, 17.3};
  for (int k = 0; k < 3; k++) {
    vf_model_set_param(m, VF_PAR_SHEAR, shears[k]);
    double lo = eta_c - 0.05, hi = eta_c + 1e-5;
    double tlo = branch_theta(w, m, lo), thi = branch_theta(w, m, hi);
    check_true(T, tlo > 0 && thi < 0, "fixed shape V* %.2f shear %.4g: theta %.3g at eta %.5f, %.3g at %.5f",
               vstar, shears[k], tlo, lo, thi, hi);
    for (int it = 0; it < 100 && hi - lo > 1e-13; it++) {
      double mid = 0.5 * (lo + hi), tm = branch_theta(w, m, mid);
      if (tm > 0) lo = mid; else hi = mid;
    }
    double root = 0.5 * (lo + hi);
    check_close(T, root, eta_c, 0, 1e-8,
                "fixed shape V* %.2f shear %.4g: theta = 0 on the branch at eta_in^c", vstar, shears[k]);
    check_close(T, root, quoted, 0, 5e-4, "fixed shape V* %.2f shear %.4g: eta_in^c = %.3f (4 digits)",
                vstar, shears[k], quoted);
  }
  vf_model_free(m);
  vf_shape_table_free(tab);
}

static void check_bad_input(check_tally *T, vf_fp_workspace *w, vf_shape_table *tab) {
  vf_params p;
  vf_params_default(&p);
  p.shear = 0.0;
  int st;
  vf_model *m = vf_model_alloc(tab, &p, &st);
  vf_fixed_point fp[4];
  size_t n = 99;
  check_true(T, vf_fp_find(w, m, fp, 4, &n) == VF_EINVAL && n == 0, "bad input: shear 0 -> VF_EINVAL");
  check_true(T, vf_fp_find(NULL, m, fp, 4, &n) == VF_EINVAL, "bad input: NULL workspace");
  check_true(T, vf_fp_find(w, m, NULL, 4, &n) == VF_EINVAL, "bad input: NULL out with max_out 4");
  vf_model_set_param(m, VF_PAR_SHEAR, 0.37);
  check_true(T, vf_fp_find(w, m, NULL, 0, &n) == VF_SUCCESS && n == 3,
             "count only (out NULL, max_out 0): %zu points", n);
  check_true(T, vf_fp_find(w, m, fp, 1, &n) == VF_SUCCESS && n == 3,
             "max_out 1: still counts %zu", n);
  double h;
  check_true(T, vf_fp_scalar(m, -0.1, &h) == VF_EDOM, "bad input: h at s < 0 -> VF_EDOM");
  check_true(T, vf_fp_scalar(m, NAN, &h) == VF_EINVAL, "bad input: h at NaN -> VF_EINVAL");
  vf_fp_params bad;
  vf_fp_params_default(&bad);
  bad.cheb_tail_tol = -1;
  check_true(T, vf_fp_alloc(&bad) == NULL, "bad params -> NULL workspace");
  check_true(T, vf_fp_newton_set(w, m, (double[2]){5.0, 0.0}) == VF_EDOM,
             "bad input: Newton start outside the domain -> VF_EDOM");
  vf_model_free(m);
}

/* Robustness over a wide grid (far beyond the paper's ranges): every call
 * succeeds, every point is polished and a root of h, B >= 1. */
static void check_sweep(check_tally *T) {
  const double vs[3] = {0.6, 0.78, 0.95};
  const double shears[7] = {1e-3, 0.0137, 0.1, 1.0, 10.0, 100.0, 1e3};
  const double etas[5] = {0.0, 0.5, 3.978, 20.0, 100.0}, mbs[4] = {0.0, 1.3, 50.0, 100.0};
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  int calls = 0, ok_calls = 0, npts = 0;
  /* shear <= 100 (the paper's range): absolute bounds; shear 1e3: the field's
   * terms reach shear * B ~ 1e5 near the oblate end, so its roundoff floor is
   * ~1e-11 absolute and the residual is checked relative to max(1, shear B) */
  double worst_res = 0, worst_h = 0, worst_rel = 0, worst_h_hi = 0, min_B = INFINITY;
  for (int v = 0; v < 3; v++) {
    int st;
    vf_shape_table *tab = vf_shape_table_alloc(vs[v], NULL, &st);
    vf_params p;
    vf_params_default(&p);
    p.vstar = vs[v];
    vf_model *m = vf_model_alloc(tab, &p, &st);
    for (int a = 0; a < 7; a++)
      for (int b = 0; b < 5; b++)
        for (int k = 0; k < 4; k++) {
          p.shear = shears[a];
          p.eta_in = etas[b];
          p.eta_mb = mbs[k];
          vf_model_set_params(m, &p);
          vf_fixed_point fp[VF_FP_MAX_POINTS];
          size_t n = 0;
          calls++;
          if (vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n) != VF_SUCCESS || n < 1) continue;
          ok_calls++;
          for (size_t i = 0; i < n; i++, npts++) {
            double h;
            vf_fp_scalar(m, fp[i].s, &h);
            if (p.shear <= 100.0) {
              worst_res = fmax(worst_res, fp[i].residual);
              /* h carries c = 3/(16 pi V* shear) times the roundoff of dF/ds */
              worst_h = fmax(worst_h, fabs(h) / fmax(1.0, 3.0 / (16.0 * PI * p.vstar * p.shear)));
            } else {
              worst_h_hi = fmax(worst_h_hi, fabs(h));
            }
            worst_rel = fmax(worst_rel, fp[i].residual / fmax(1.0, p.shear * fp[i].B));
            min_B = fmin(min_B, fp[i].B);
          }
        }
    vf_model_free(m);
    vf_shape_table_free(tab);
  }
  check_true(T, ok_calls == calls, "sweep: %d of %d parameter sets succeed (>= 1 point each)", ok_calls, calls);
  check_le(T, worst_res, 1e-12, "sweep: max residual, shear <= 100 (%d points in all)", npts);
  check_le(T, worst_h, 1e-12, "sweep: max |h(s)| / max(1, c), shear <= 100");
  /* vf_fp_params.roundoff_rel: the documented acceptance floor */
  check_le(T, worst_rel, 1e-13, "sweep: max residual / max(1, shear B), all shears");
  check_le(T, worst_h_hi, 1e-10, "sweep: max |h(s)| at shear 1e3");
  check_true(T, min_B >= 1.0 - 1e-9, "sweep: min B at a fixed point %.15g >= 1", min_B);
  vf_fp_free(w);
}

/* ---- edges of the accepted shear range (1e-12 .. 1e8) -------------------
 * Independent count: for every s where B(s) >= 1 the theta equation
 * cos 2theta = 1/B has the two roots theta = +-(1/2) acos(1/B) (mod pi);
 * ds/dt along each of these two branches is a function of s alone, whose
 * sign changes on a dense grid (uniform in s, plus geometric towards both
 * ends, where the fixed points sit at large and small shear) are the fixed
 * points.  Each sign change is refined by bisection.  This uses only
 * vf_model_B and vf_model_rhs: no h(s), no Chebyshev series, no Newton. */
#define EDGE_GRID 6000
#define EDGE_MAXR 16

static double branch_theta_at(const vf_model *m, double s, int sign, int *ok) {
  double B = vf_model_B(m, vf_model_alpha_of_s(m, s));
  *ok = isfinite(B) && B >= 1.0;
  return *ok ? sign * 0.5 * acos(1.0 / B) : 0.0;
}

static double branch_ds(const vf_model *m, double s, int sign, int *ok) {
  double y[2] = {s, branch_theta_at(m, s, sign, ok)}, f[2];
  if (!*ok || vf_model_rhs(m, y, f) != VF_SUCCESS) {
    *ok = 0;
    return 0.0;
  }
  return f[0];
}

static int cmp_dbl(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The scan grid in (0, s_max): uniform, plus 1e-16 .. 1e-1 geometric from
 * each end; sorted. */
static int scan_grid(const vf_model *m, double *g) {
  double smax = vf_model_s_max(m);
  int n = 0;
  for (int i = 1; i < EDGE_GRID / 3; i++) g[n++] = smax * i / (EDGE_GRID / 3);
  for (int i = 0; i < EDGE_GRID / 3; i++) {
    double d = smax * pow(10.0, -16.0 + 15.0 * i / (EDGE_GRID / 3 - 1));
    g[n++] = d;
    if (smax - d < smax) g[n++] = smax - d;
  }
  qsort(g, (size_t)n, sizeof *g, cmp_dbl);
  /* where B crosses 1 the two branches meet at theta = 0: add the crossing
   * (bisected to rounding, on its B >= 1 side) so that a fixed point with
   * theta ~ 0 between it and the next grid point is bracketed */
  int n0 = n, ok, prev;
  branch_theta_at(m, g[0], 1, &prev);
  for (int i = 1; i < n0; i++, prev = ok) {
    branch_theta_at(m, g[i], 1, &ok);
    if (ok == prev) continue;
    double in = ok ? g[i] : g[i - 1], out = ok ? g[i - 1] : g[i];
    for (int it = 0; it < 200 && fabs(in - out) > 1e-16 * in; it++) {
      double c = 0.5 * (in + out);
      int okc;
      branch_theta_at(m, c, 1, &okc);
      if (okc) in = c; else out = c;
    }
    if (n < EDGE_GRID + 64) g[n++] = in;
  }
  qsort(g, (size_t)n, sizeof *g, cmp_dbl);
  return n;
}

/* Roots (s, theta) of ds/dt on both branches. */
static int scan_roots(const vf_model *m, pt2 *roots) {
  static double g[EDGE_GRID + 64];
  int ng = scan_grid(m, g), nr = 0;
  for (int sign = -1; sign <= 1; sign += 2)
    for (int i = 0; i + 1 < ng; i++) {
      int oka, okb;
      double a = g[i], b = g[i + 1];
      double fa = branch_ds(m, a, sign, &oka), fb = branch_ds(m, b, sign, &okb);
      if (!oka || !okb || fa == 0.0 || (fa < 0.0) == (fb < 0.0)) continue;
      for (int it = 0; it < 200 && b - a > 2e-16 * b; it++) {
        double c = 0.5 * (a + b), fc = branch_ds(m, c, sign, &oka);
        if ((fc < 0.0) == (fa < 0.0)) { a = c; fa = fc; } else b = c;
      }
      double r = 0.5 * (a + b);
      if (nr < EDGE_MAXR) roots[nr++] = (pt2){r, branch_theta_at(m, r, sign, &oka)};
    }
  return nr;
}

static void check_edge_set(check_tally *T, vf_fp_workspace *w, vf_model *m,
                           double eta_in, double eta_mb, double shear) {
  vf_params p = *vf_model_params(m);
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  p.shear = shear;
  vf_model_set_params(m, &p);
  pt2 ref[EDGE_MAXR];
  int nref = scan_roots(m, ref);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  int st = vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
  char tag[96];
  snprintf(tag, sizeof tag, "edge V* %.2f eta_in %g eta_mb %g shear %g", p.vstar, eta_in,
           eta_mb, shear);
  check_true(T, st == VF_SUCCESS, "%s: vf_fp_find succeeds (status %d)", tag, st);
  check_true(T, nref >= 1 && (int)n == nref, "%s: %zu fixed points, sign scan of the field %d",
             tag, n, nref);
  double smax = vf_model_s_max(m);
  for (size_t i = 0; i < n && i < VF_FP_MAX_POINTS; i++) {
    double y[2] = {fp[i].s, fp[i].theta}, r = INFINITY;
    vf_fp_scaled_residual(m, y, &r);
    check_le(T, r, 1e-13, "%s: point %zu scaled residual", tag, i);
    /* theta condition, dimensionless whatever the shear */
    /* near the oblate end cos 2theta = 1/B ~ shear is a difference taken at
     * theta ~ -pi/4: absolute rounding ~1e-16 there, amplified by the
     * steepness of B(s) (the bug this guards against left theta 1e-8 off,
     * cos 2theta 2e-8) */
    check_le(T, fabs(cos(2.0 * fp[i].theta) - 1.0 / fp[i].B), 1e-12 / fp[i].B + 1e-14,
             "%s: point %zu |cos 2theta - 1/B| <= 1e-12/B + 1e-14", tag, i);
    double best = INFINITY, dth = INFINITY;
    for (int k = 0; k < nref; k++) {
      double dth_k = fabs(wrap(ref[k].theta - fp[i].theta));
      if (dth_k > 1e-6) continue; /* the other branch */
      double ds = fabs(ref[k].s - fp[i].s);
      if (ds < best) { best = ds; dth = dth_k; }
    }
    check_le(T, best / smax, 1e-12, "%s: point %zu s = scanned root (relative to s_max)", tag, i);
    /* the scan's theta = (1/2) acos(1/B) resolves theta only to ~sqrt(eps)
     * where B - 1 is at rounding level (theta ~ 0) */
    double th_tol = fp[i].B - 1.0 > 1e-6 ? 1e-10 : 3e-8;
    check_le(T, dth, th_tol, "%s: point %zu theta = scanned root", tag, i);
  }
  for (size_t i = 0; i + 1 < n && i + 1 < VF_FP_MAX_POINTS; i++)
    check_true(T, fabs(fp[i].s - fp[i + 1].s) > 1e-9 * smax ||
                      fabs(wrap(fp[i].theta - fp[i + 1].theta)) > 1e-9,
               "%s: points %zu, %zu distinct in (s, theta)", tag, i, i + 1);
}

static void check_edges(check_tally *T, vf_fp_workspace *w, vf_shape_table *t78,
                        vf_shape_table *t90) {
  int st;
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  vf_model *m = vf_model_alloc(t78, &p, &st);
  const double shears[7] = {1e-12, 1e-9, 1e-6, 1e-5, 2.385e-4, 1e6, 1e8};
  for (int k = 0; k < 7; k++) check_edge_set(T, w, m, 1.0, 0.0, shears[k]);
  check_edge_set(T, w, m, 1.0, 10.0, 1e-12);
  check_edge_set(T, w, m, 1.0, 10.0, 1e-6);
  check_edge_set(T, w, m, 1.0, 10.0, 10.0);
  vf_model_free(m);
  p.vstar = 0.90;
  m = vf_model_alloc(t90, &p, &st);
  check_edge_set(T, w, m, 6.0, 0.0, 3.7e-9);
  check_edge_set(T, w, m, 6.0, 0.0, 1.7e7);
  vf_model_free(m);
}

/* Series of 128 samples and more (cosines read from the strided table)
 * and of 16..64 (tabulated matrices) find the same points: both readings of
 * the Chebyshev transform are the same sums. */
static void check_untabulated(check_tally *T, vf_fp_workspace *w, vf_shape_table *tab) {
  vf_fp_params par;
  vf_fp_params_default(&par);
  par.cheb_min_points = 128;
  vf_fp_workspace *big = vf_fp_alloc(&par);
  const double shears[3] = {0.37, 2.385, 93.7};
  for (int k = 0; k < 3 && big; k++) {
    vf_model *m = model_at(tab, 0.78, 2.385, 0.0, shears[k]);
    vf_fixed_point a[VF_FP_MAX_POINTS], b[VF_FP_MAX_POINTS];
    size_t na = 0, nb = 0;
    int sa = vf_fp_find(w, m, a, VF_FP_MAX_POINTS, &na);
    int sb = vf_fp_find(big, m, b, VF_FP_MAX_POINTS, &nb);
    double worst = 0;
    for (size_t i = 0; i < na && na == nb; i++)
      worst = fmax(worst, fmax(fabs(a[i].s - b[i].s), fabs(wrap(a[i].theta - b[i].theta))));
    check_true(T, sa == VF_SUCCESS && sb == VF_SUCCESS && na == nb && na >= 1 && worst < 1e-12,
               "128-sample series at shear %g: %zu points as with 16..64 (%zu), within %.2g",
               shears[k], nb, na, worst);
    vf_model_free(m);
  }
  check_true(T, big != NULL, "workspace with cheb_min_points 128 allocated");
  vf_fp_free(big);
}

/* A polish from a root, then from the same start after the model changed,
 * is the polish of a fresh workspace bit for bit (nothing computed for the
 * previous model at that point is reused). */
static void check_polish_restart(check_tally *T, vf_fp_workspace *w, vf_shape_table *tab) {
  vf_model *m = model_at(tab, 0.78, 2.385, 0.0, 0.37);
  vf_fixed_point fp[VF_FP_MAX_POINTS], a, b;
  size_t n = 0;
  vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
  int same = n >= 1;
  for (size_t i = 0; i < n; i++) {
    double y0[2] = {fp[i].s, fp[i].theta}; /* a root of the first model */
    vf_model_set_param(m, VF_PAR_SHEAR, 0.37);
    int s1 = vf_fp_polish(w, m, y0, &a);
    vf_model_set_param(m, VF_PAR_SHEAR, 0.3761);
    int s2 = vf_fp_polish(w, m, y0, &a);
    vf_fp_workspace *fresh = vf_fp_alloc(NULL);
    int s3 = vf_fp_polish(fresh, m, y0, &b);
    vf_fp_free(fresh);
    same &= s1 == VF_SUCCESS && s2 == s3 && (s2 != VF_SUCCESS || (a.s == b.s && a.theta == b.theta &&
                                                                  a.det == b.det && a.trace == b.trace));
  }
  check_true(T, same, "polish after a change of shear = a fresh workspace's (%zu starts)", n);
  vf_model_free(m);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  check_true(&T, w != NULL, "workspace allocated");
  vf_shape_table *t78 = vf_shape_table_alloc(0.78, NULL, &st);
  vf_shape_table *t85 = vf_shape_table_alloc(0.85, NULL, &st);
  vf_shape_table *t90 = vf_shape_table_alloc(0.90, NULL, &st);
  size_t n3 = check_set(&T, w, t78, 0.78, 2.385, 0.0, 0.37);
  check_true(&T, n3 >= 3, "a parameter set with 3+ fixed points (%zu)", n3);
  check_set(&T, w, t78, 0.78, 3.9, 0.0, 2.385);
  check_set(&T, w, t78, 0.78, 1.0, 2.9, 1.8);
  check_set(&T, w, t85, 0.85, 1.37, 0.53, 0.61);
  check_set(&T, w, t90, 0.90, 6.0, 0.0, 17.3);
  check_set(&T, w, t78, 0.78, 1.0, 0.0, 93.7);
  check_near_tangent(&T, w, t78);
  check_integration(&T, w, t78);
  check_fixed_shape(&T, w, 0.78, 3.978);
  check_fixed_shape(&T, w, 0.85, 4.535);
  check_fixed_shape(&T, w, 0.90, 5.269);
  check_bad_input(&T, w, t78);
  check_edges(&T, w, t78, t90);
  check_sweep(&T);
  check_untabulated(&T, w, t78);
  check_polish_restart(&T, w, t78);
  vf_shape_table_free(t78);
  vf_shape_table_free(t85);
  vf_shape_table_free(t90);
  vf_fp_free(w);
  return check_done(&T);
}
