/* fixed_points.c -- every tank-treading fixed point of the model
 * (docs/model.md section 5); see include/vesflow/fixed_points.h for the method. */
#include "vesflow/fixed_points.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "vesflow/status.h"

#define FP_PI 3.14159265358979323846
/* Largest sample count whose cosine matrix is tabulated (the usual series
 * need 16 or 32 samples a piece; 64: 43 kB with cheb_min_points 16). */
#define FP_DCT_MAX 64

struct vf_fp_workspace {
  vf_fp_params par;
  size_t nmax;     /* cheb_max_points */
  double *fval;    /* samples of h at the Chebyshev nodes (nmax) */
  double *coef;    /* Chebyshev coefficients of h on [0, s_max] (nmax) */
  double *dcoef;   /* coefficients of dh/dx (nmax + 1) */
  double *costab;  /* cos(pi m / (2 nmax)), m < 4 nmax: the table of every
                    * N = nmax / r at stride r (cheb_coefficients) */
  double *dct;     /* cos(pi k (2j + 1) / (2N)), k, j < N, row by row, for
                    * N = cheb_min_points 2^i <= FP_DCT_MAX one after the other */
  double *H;       /* colleague matrix, nmax x nmax */
  double *wr, *wi; /* its eigenvalues */
  double *scale;   /* balancing factors */
  double *work;    /* dhseqr workspace */
  size_t lwork;
  double *split;   /* split points in s, sorted (nsplit_max) */
  double *hsplit;  /* h at the split points */
  double *cand;    /* candidate roots in s (2 nsplit_max) */
  int *cand_bracketed; /* 1: a sign change of h (must polish), 0: a critical
                        * point with |h| small (a possible double root) */
  vf_fixed_point *pts; /* polished, deduplicated points (2 nsplit_max) */
  size_t nsplit_max;
  size_t degree;   /* largest degree of the series of the last call */
  size_t degree_piece; /* degree of the series being processed */
  /* Newton state */
  const vf_model *nm;
  double y[2], f[2];
  double resid;
  double step;     /* size of the last Newton step taken (step_size) */
  double J[4], Jy[2]; /* the Jacobian at Jy (J_valid): the last one computed */
  int J_valid;
  double sigma[2];  /* row_scales at Jy (sigma_valid; f there is w->f) */
  int sigma_valid;
  /* counters since the last vf_fp_find (vf_fp_get_stats) */
  long n_newton, n_polish, n_polish_ok;
};

void vf_fp_params_default(vf_fp_params *p) {
  p->pieces = 2;
  p->cheb_min_points = 16;
  p->cheb_max_points = 512;
  p->cheb_tail_tol = 1e-14;
  p->crit_imag_tol = 1e-3;
  p->root_xtol = 1e-15;
  p->root_maxiter = 200;
  p->double_root_tol = 1e-13;
  p->newton_tol = 1e-12;
  p->newton_maxiter = 50;
  p->scaled_tol = 1e-13;
  p->polish_jump_tol = 1e-6;
  p->dedup_tol = 1e-9;
  p->hyperbolic_tol = 1e-12;
  p->b_tol = 1e-9;
}

static int params_valid(const vf_fp_params *p) {
  return p->pieces >= 1 && p->pieces <= 64 && p->cheb_min_points >= 4 && p->cheb_max_points >= p->cheb_min_points &&
         p->cheb_max_points <= 4096 && p->cheb_tail_tol > 0 &&
         p->cheb_tail_tol < 1 && p->crit_imag_tol >= 0 && p->root_xtol > 0 &&
         p->root_maxiter >= 1 && p->double_root_tol >= 0 &&
         p->newton_tol > 0 && p->newton_maxiter >= 1 && p->scaled_tol > 0 &&
         p->polish_jump_tol > 0 && p->dedup_tol > 0 &&
         p->hyperbolic_tol >= 0 && p->b_tol >= 0;
}

/* The cosine matrix of N samples (N <= FP_DCT_MAX), or NULL. */
static const double *dct_matrix(const vf_fp_workspace *w, size_t N) {
  size_t off = 0;
  for (size_t n = w->par.cheb_min_points; n <= w->nmax && n <= FP_DCT_MAX; n *= 2) {
    if (n == N) return w->dct + off;
    off += n * n;
  }
  return NULL;
}

/* Tabulate the cosine matrices from costab (the same doubles). */
static int dct_alloc(vf_fp_workspace *w) {
  size_t total = 0;
  for (size_t n = w->par.cheb_min_points; n <= w->nmax && n <= FP_DCT_MAX; n *= 2)
    total += n * n;
  if (total == 0) return VF_SUCCESS;
  if (!(w->dct = malloc(total * sizeof(double)))) return VF_ENOMEM;
  for (size_t n = w->par.cheb_min_points; n <= w->nmax && n <= FP_DCT_MAX; n *= 2) {
    double *C = (double *)dct_matrix(w, n);
    for (size_t k = 0; k < n; k++)
      for (size_t j = 0; j < n; j++)
        C[k * n + j] = w->costab[(w->nmax / n) * ((k * (2 * j + 1)) % (4 * n))];
  }
  return VF_SUCCESS;
}

vf_fp_workspace *vf_fp_alloc(const vf_fp_params *params) {
  vf_fp_params par;
  if (params) par = *params; else vf_fp_params_default(&par);
  if (!params_valid(&par)) return NULL;
  vf_fp_workspace *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->par = par;
  /* sample counts are cheb_min_points * 2^k <= cheb_max_points */
  size_t n = par.cheb_min_points;
  while (2 * n <= par.cheb_max_points) n *= 2;
  w->nmax = n;
  w->lwork = 8 * n + 16;
  w->fval = malloc(n * sizeof(double));
  w->coef = malloc(n * sizeof(double));
  w->dcoef = malloc((n + 2) * sizeof(double));
  w->costab = malloc(4 * n * sizeof(double));
  w->H = malloc(n * n * sizeof(double));
  w->wr = malloc(n * sizeof(double));
  w->wi = malloc(n * sizeof(double));
  w->scale = malloc(n * sizeof(double));
  w->work = malloc(w->lwork * sizeof(double));
  size_t nsplit = par.pieces * (n + 1) + 1; /* zeros + piece ends */
  w->nsplit_max = nsplit;
  w->split = malloc(nsplit * sizeof(double));
  w->hsplit = malloc(nsplit * sizeof(double));
  w->cand = malloc(2 * nsplit * sizeof(double));
  w->cand_bracketed = malloc(2 * nsplit * sizeof(int));
  w->pts = malloc(2 * nsplit * sizeof(vf_fixed_point));
  if (!w->fval || !w->coef || !w->dcoef || !w->costab || !w->H || !w->wr ||
      !w->wi || !w->scale || !w->work || !w->split || !w->hsplit ||
      !w->cand || !w->cand_bracketed || !w->pts) {
    vf_fp_free(w);
    return NULL;
  }
  for (size_t q = 0; q < 4 * n; q++) w->costab[q] = cos(FP_PI * q / (2.0 * n));
  if (dct_alloc(w) != VF_SUCCESS) {
    vf_fp_free(w);
    return NULL;
  }
  return w;
}

void vf_fp_free(vf_fp_workspace *w) {
  if (!w) return;
  free(w->fval);
  free(w->coef);
  free(w->dcoef);
  free(w->costab);
  free(w->dct);
  free(w->H);
  free(w->wr);
  free(w->wi);
  free(w->scale);
  free(w->work);
  free(w->split);
  free(w->hsplit);
  free(w->cand);
  free(w->cand_bracketed);
  free(w->pts);
  free(w);
}

size_t vf_fp_last_degree(const vf_fp_workspace *w) { return w ? w->degree : 0; }

const char *vf_fp_type_name(vf_fp_type type) {
  switch (type) {
    case VF_FP_STABLE_NODE: return "stable_node";
    case VF_FP_UNSTABLE_NODE: return "unstable_node";
    case VF_FP_STABLE_FOCUS: return "stable_focus";
    case VF_FP_UNSTABLE_FOCUS: return "unstable_focus";
    case VF_FP_SADDLE: return "saddle";
    case VF_FP_NONHYPERBOLIC: return "nonhyperbolic";
  }
  return "unknown";
}

/* ---- the scalar equation ----------------------------------------------- */

/* c = A0 / (A1 V* gamma_dot) = 3 / (16 pi V* gamma_dot)  (docs/model.md section 5) */
static double sin_coefficient(const vf_model *m) {
  const vf_params *p = vf_model_params(m);
  return 3.0 / (16.0 * FP_PI * p->vstar * p->shear);
}

/* 1/B at alpha_D, with the limit 1/B -> 0 at the oblate end alpha_D = 0
 * (B ~ 1/alpha_D there, docs/model.md section 4). */
static double inverse_B(const vf_model *m, double alpha) {
  if (alpha <= 0.0) return 0.0;
  double B = vf_model_B(m, alpha);
  return isinf(B) ? 0.0 : 1.0 / B;
}

/* The two fixed-point conditions multiplied by s (docs/model.md section 5):
 *   s sin 2theta = c s F' = -c (dF/ds) / 2 =: u,   s cos 2theta = s / B =: v.
 * Both are smooth on [0, s_max]; h = u^2 + v^2 - s^2. */
static void scaled_conditions(const vf_model *m, double s, double *u,
                              double *v) {
  /* the level's dF/ds (model.h: every level has the form of section 5) */
  *u = -0.5 * sin_coefficient(m) * vf_model_bending_ds(m, s);
  *v = s * inverse_B(m, vf_model_alpha_of_s(m, s));
}

static double scalar_h(const vf_model *m, double s) {
  double u, v;
  scaled_conditions(m, s, &u, &v);
  return u * u + v * v - s * s;
}

int vf_fp_scalar(const vf_model *m, double s, double *h) {
  if (!m || !h || !isfinite(s)) return VF_EINVAL;
  if (vf_model_params(m)->shear <= 0.0) return VF_EINVAL;
  if (s < 0.0 || s > vf_model_s_max(m)) return VF_EDOM;
  *h = scalar_h(m, s);
  return isfinite(*h) ? VF_SUCCESS : VF_EFAILED;
}

/* ---- Chebyshev series of h on [0, s_max] ------------------------------- */

/* Coefficients from N samples at the Chebyshev points of the first kind,
 * x_j = cos(pi (j + 1/2) / N); returns the largest |coefficient|.
 * cos(pi q / (2N)) is the table entry r q, r = nmax / N a power of 2 (the
 * same double: pi q r / (2 N r) rounds as pi q / (2N)). */
static double cheb_coefficients(vf_fp_workspace *w, const vf_model *m,
                                size_t N, double a, double b) {
  size_t r = w->nmax / N;
  for (size_t j = 0; j < N; j++) {
    double x = w->costab[r * ((2 * j + 1) % (4 * N))];
    w->fval[j] = scalar_h(m, a + 0.5 * (b - a) * (1.0 + x));
  }
  double amax = 0.0;
  const double *C = dct_matrix(w, N); /* the same doubles, tabulated */
  for (size_t k = 0; k < N; k++) {
    double sum = 0.0;
    if (C)
      for (size_t j = 0; j < N; j++) sum += w->fval[j] * C[k * N + j];
    else
      for (size_t j = 0; j < N; j++)
        sum += w->fval[j] * w->costab[r * ((k * (2 * j + 1)) % (4 * N))];
    w->coef[k] = (k == 0 ? 1.0 : 2.0) * sum / N;
    if (fabs(w->coef[k]) > amax) amax = fabs(w->coef[k]);
  }
  return amax;
}

/* Build the series with doubling sample counts until the last three
 * coefficients are below cheb_tail_tol * max; chop the negligible tail. */
static int build_series(vf_fp_workspace *w, const vf_model *m, double a, double b) {
  for (size_t N = w->par.cheb_min_points; N <= w->nmax; N *= 2) {
    double amax = cheb_coefficients(w, m, N, a, b);
    if (!isfinite(amax)) return VF_EFAILED;
    double tail = 0.0;
    for (size_t k = N - 3; k < N; k++) tail = fmax(tail, fabs(w->coef[k]));
    if (tail <= w->par.cheb_tail_tol * amax || amax == 0.0) {
      size_t deg = N - 1;
      while (deg > 0 && fabs(w->coef[deg]) <= w->par.cheb_tail_tol * amax) deg--;
      w->degree_piece = deg;
      return VF_SUCCESS;
    }
  }
  return VF_EMAXITER;
}

/* Derivative series: b_{k-1} = b_{k+1} + 2 k a_k (then b_0 halved). */
static void derivative_series(vf_fp_workspace *w) {
  size_t n = w->degree_piece;
  double *b = w->dcoef;
  b[n] = b[n + 1] = 0.0;
  for (size_t k = n; k >= 1; k--) b[k - 1] = b[k + 1] + 2.0 * k * w->coef[k];
  b[0] *= 0.5;
}

/* Real zeros in (-1, 1) of sum_{k<=deg} b_k T_k (x) from the eigenvalues of
 * the colleague matrix; appends s = a + (b - a)(1 + x)/2 to split[], returns
 * the count or -1 on LAPACK failure.  Eigenvalues with |Im| <= crit_imag_tol are
 * kept: a near-real pair still marks a point to split at. */
static int colleague_zeros(vf_fp_workspace *w, const double *b, size_t deg,
                           double lo, double hi, double *split) {
  while (deg > 0 && b[deg] == 0.0) deg--;
  if (deg == 0) return 0;
  int count = 0;
  if (deg == 1) {
    double x = -b[0] / b[1];
    if (x > -1.0 && x < 1.0) split[count++] = lo + 0.5 * (hi - lo) * (1.0 + x);
    return count;
  }
  size_t n = deg;
  double *M = w->H; /* M row-major = the upper Hessenberg M^T column-major */
  memset(M, 0, n * n * sizeof(double));
  M[0 * n + 1] = 1.0;
  for (size_t k = 1; k + 1 < n; k++) {
    M[k * n + k - 1] = 0.5;
    M[k * n + k + 1] = 0.5;
  }
  M[(n - 1) * n + n - 2] += 0.5;
  for (size_t j = 0; j < n; j++) M[(n - 1) * n + j] -= b[j] / (2.0 * b[n]);
  lapack_int ilo, ihi;
  lapack_int info = LAPACKE_dgebal_work(LAPACK_COL_MAJOR, 'S', (lapack_int)n, M,
                                        (lapack_int)n, &ilo, &ihi, w->scale);
  if (info != 0) return -1;
  info = LAPACKE_dhseqr_work(LAPACK_COL_MAJOR, 'E', 'N', (lapack_int)n, ilo, ihi,
                             M, (lapack_int)n, w->wr, w->wi, NULL, 1, w->work,
                             (lapack_int)w->lwork);
  if (info != 0) return -1;
  for (size_t i = 0; i < n; i++) {
    double x = w->wr[i];
    if (fabs(w->wi[i]) <= w->par.crit_imag_tol && x > -1.0 && x < 1.0)
      split[count++] = lo + 0.5 * (hi - lo) * (1.0 + x);
  }
  return count;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* ---- root bracketing on monotone pieces -------------------------------- */

/* The root of h in the bracket [lo, hi] (h(lo) h(hi) < 0) by the Illinois
 * variant of regula falsi with a bisection step whenever the bracket did not
 * at least halve over two steps (so it converges at worst like bisection).
 * Written here rather than with gsl_root_fsolver so that no global GSL
 * error handler has to be touched. */
static int bracket_root(const vf_fp_workspace *w, const vf_model *m, double lo,
                        double hi, double flo, double fhi, double *root) {
  double xtol = w->par.root_xtol * vf_model_s_max(m);
  double width_prev = hi - lo;
  int side = 0; /* which end was kept last time (Illinois halving) */
  for (size_t it = 0; it < w->par.root_maxiter; it++) {
    double x = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(x > lo && x < hi) || (it % 2 == 1 && hi - lo > 0.5 * width_prev))
      x = 0.5 * (lo + hi);
    if (it % 2 == 1) width_prev = hi - lo;
    double fx = scalar_h(m, x);
    if (!isfinite(fx)) return VF_EFAILED;
    if (fx == 0.0) {
      *root = x;
      return VF_SUCCESS;
    }
    if ((fx < 0.0) == (flo < 0.0)) {
      lo = x;
      flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == 1) flo *= 0.5;
      side = 1;
    }
    if (hi - lo <= xtol + 4.0 * DBL_EPSILON * fabs(x)) {
      *root = fabs(flo) < fabs(fhi) ? lo : hi;
      return VF_SUCCESS;
    }
  }
  return VF_EMAXITER;
}

/* Candidate roots of h in (0, s_max): sign changes of the true h across the
 * monotone pieces between consecutive critical points, plus critical points
 * where |h| is at roundoff level (double roots). */
static int scalar_roots(vf_fp_workspace *w, const vf_model *m, size_t *ncand) {
  double smax = vf_model_s_max(m);
  size_t ns = 0;
  w->degree = 0;
  /* [0, s_max] in `pieces` equal parts, one series each: the colleague
   * matrices are smaller (the cost is cubic in the degree); the piece ends
   * are split points too */
  for (size_t k = 0; k < w->par.pieces; k++) {
    double a = smax * k / w->par.pieces, b = smax * (k + 1) / w->par.pieces;
    int st = build_series(w, m, a, b);
    if (st != VF_SUCCESS) return st;
    derivative_series(w);
    w->split[ns++] = a;
    int nc = colleague_zeros(w, w->dcoef, w->degree_piece > 0 ? w->degree_piece - 1 : 0,
                             a, b, w->split + ns);
    if (nc < 0) return VF_EFAILED;
    ns += (size_t)nc;
    if (w->degree_piece > w->degree) w->degree = w->degree_piece;
  }
  w->split[ns++] = smax;
  qsort(w->split, ns, sizeof(double), cmp_double);
  int st;
  double hscale = 0.0;
  for (size_t i = 0; i < ns; i++) {
    w->hsplit[i] = scalar_h(m, w->split[i]);
    if (!isfinite(w->hsplit[i])) return VF_EFAILED;
    hscale = fmax(hscale, fabs(w->hsplit[i]));
  }
  size_t n = 0;
  for (size_t i = 0; i + 1 < ns; i++) {
    double a = w->split[i], b = w->split[i + 1], ha = w->hsplit[i], hb = w->hsplit[i + 1];
    if (i > 0 && fabs(ha) <= w->par.double_root_tol * hscale) {
      w->cand_bracketed[n] = 0;
      w->cand[n++] = a;
    }
    if (ha != 0.0 && hb != 0.0 && (ha < 0.0) != (hb < 0.0)) {
      double r;
      st = bracket_root(w, m, a, b, ha, hb, &r);
      if (st != VF_SUCCESS) return st;
      w->cand_bracketed[n] = 1;
      w->cand[n++] = r;
    }
  }
  *ncand = n;
  return VF_SUCCESS;
}

/* ---- classification ----------------------------------------------------- */

void vf_fp_classify(const double J[4], double tol_rel, vf_fixed_point *fp) {
  double tr = J[0] + J[3];
  double det = J[0] * J[3] - J[1] * J[2];
  double disc = tr * tr - 4.0 * det;
  fp->trace = tr;
  fp->det = det;
  if (disc >= 0.0) {
    /* real pair; avoid cancellation: the larger-|.| root first */
    double r = sqrt(disc);
    double big = tr >= 0.0 ? 0.5 * (tr + r) : 0.5 * (tr - r);
    double other = big != 0.0 ? det / big : 0.0;
    fp->eig_re[0] = fmax(big, other);
    fp->eig_re[1] = fmin(big, other);
    fp->eig_im[0] = fp->eig_im[1] = 0.0;
  } else {
    fp->eig_re[0] = fp->eig_re[1] = 0.5 * tr;
    fp->eig_im[0] = 0.5 * sqrt(-disc);
    fp->eig_im[1] = -fp->eig_im[0];
  }
  fp->stable = fp->eig_re[0] < 0.0;
  /* det against the product of the row sizes and tr against the size of its
   * two terms: both invariant to scaling one equation (the theta row is
   * ~shear times the s row), where |J|^2 would call every point
   * nonhyperbolic at shear 1e-12 */
  double row0 = fmax(fabs(J[0]), fabs(J[1])), row1 = fmax(fabs(J[2]), fabs(J[3]));
  if (fabs(det) <= tol_rel * row0 * row1)
    fp->type = VF_FP_NONHYPERBOLIC;
  else if (det < 0.0)
    fp->type = VF_FP_SADDLE;
  else if (fabs(tr) <= tol_rel * (fabs(J[0]) + fabs(J[3])))
    fp->type = VF_FP_NONHYPERBOLIC;
  else if (disc < 0.0)
    fp->type = tr < 0.0 ? VF_FP_STABLE_FOCUS : VF_FP_UNSTABLE_FOCUS;
  else
    fp->type = tr < 0.0 ? VF_FP_STABLE_NODE : VF_FP_UNSTABLE_NODE;
}

/* ---- 2-D Newton --------------------------------------------------------- */

static double max_abs2(const double v[2]) { return fmax(fabs(v[0]), fabs(v[1])); }

/* Scale of each component of the field at y, against which its rounding
 * and its residual are measured (docs/model.md section 5 in y = (s, theta)):
 * the size of its terms plus what a relative change of the state moves it
 * by, sum_j |J_ij| yref_j with yref = (|s|, max(1, |theta|)):
 *   d theta/dt = (shear/2)(-1 + B cos 2theta):  terms (shear/2)(1 + B);
 *   ds/dt = bend + shr,  shr = -shear A1 P sin 2theta / (2 s):
 *     terms |bend| + shear A1 P / (2 s),  P / (2 s) = s (a_max + a) / (2 a_max^2)
 *     (no cancellation at s -> 0).
 * The residual scaled so is ~ the relative distance to the root in the
 * regular coordinate and does not depend on the scale of the field (the
 * rows differ by the factor shear, 1e-12 .. 1e8). */
static int row_scales(const vf_model *m, const double y[2], const double f[2],
                      const double J[4], double sigma[2]) {
  double alpha = vf_model_alpha_of_s(m, y[0]), amax = vf_model_alpha_max(m);
  double B = vf_model_B(m, alpha), A0, A1;
  if (!isfinite(B)) return VF_EDOM;
  vf_model_coefficients(m, &A0, &A1);
  double g = vf_model_params(m)->shear;
  double p_over_2s = fabs(y[0]) * (amax + alpha) / (2.0 * amax * amax);
  double shr_size = g * A1 * p_over_2s;
  double shr = -shr_size * sin(2.0 * y[1]);
  double yref[2] = {fabs(y[0]), fmax(1.0, fabs(y[1]))};
  sigma[0] = fabs(f[0] - shr) + shr_size + fabs(J[0]) * yref[0] + fabs(J[1]) * yref[1];
  sigma[1] = 0.5 * g * (1.0 + fabs(B)) + fabs(J[2]) * yref[0] + fabs(J[3]) * yref[1];
  return sigma[0] > 0.0 && sigma[1] > 0.0 ? VF_SUCCESS : VF_EDOM;
}

static double scaled_max(const double f[2], const double sigma[2]) {
  return fmax(fabs(f[0]) / sigma[0], fabs(f[1]) / sigma[1]);
}

int vf_fp_scaled_residual(const vf_model *m, const double y[2], double *r) {
  if (!m || !y || !r) return VF_EINVAL;
  if (!(vf_model_params(m)->shear > 0.0)) return VF_EINVAL;
  double f[2], J[4], sigma[2];
  int st = vf_model_rhs(m, y, f);
  if (st == VF_SUCCESS) st = vf_model_jac(m, y, J);
  if (st != VF_SUCCESS) return st;
  if ((st = row_scales(m, y, f, J, sigma)) != VF_SUCCESS) return st;
  *r = scaled_max(f, sigma);
  return VF_SUCCESS;
}

/* The Jacobian at the Newton iterate w->y, computed once per iterate: the
 * step, the final residual test and the classification of a polish all
 * need it at the same point (the model does not change within a polish). */
static int iterate_jac(vf_fp_workspace *w, const double **J) {
  if (!(w->J_valid && w->Jy[0] == w->y[0] && w->Jy[1] == w->y[1])) {
    w->J_valid = w->sigma_valid = 0;
    int st = vf_model_jac(w->nm, w->y, w->J);
    if (st != VF_SUCCESS) return st;
    w->Jy[0] = w->y[0];
    w->Jy[1] = w->y[1];
    w->J_valid = 1;
  }
  *J = w->J;
  return VF_SUCCESS;
}

int vf_fp_newton_set(vf_fp_workspace *w, const vf_model *m, const double y0[2]) {
  if (!w || !m || !y0) return VF_EINVAL;
  w->nm = m;
  w->y[0] = y0[0];
  w->y[1] = y0[1];
  int st = vf_model_rhs(m, w->y, w->f);
  if (st != VF_SUCCESS) return st;
  w->resid = max_abs2(w->f);
  w->step = INFINITY;
  w->J_valid = w->sigma_valid = 0; /* a new start (the model may have changed) */
  return VF_SUCCESS;
}

/* Size of a Newton step dy at y in the regular coordinate: s relative to
 * |s| (at large shear the fixed point sits at s ~ 1e-8), theta absolute
 * relative to max(1, |theta|).  Invariant to any scaling of the equations. */
static double step_size(const double y[2], const double dy[2]) {
  double s_ref = fabs(y[0]) > 0.0 ? fabs(y[0]) : 1.0;
  return fmax(fabs(dy[0]) / s_ref, fabs(dy[1]) / fmax(1.0, fabs(y[1])));
}

/* Move the iterate to yt, where the field is ft. */
static void take_step(vf_fp_workspace *w, const double yt[2], const double ft[2]) {
  double taken[2] = {yt[0] - w->y[0], yt[1] - w->y[1]};
  w->step = step_size(w->y, taken);
  w->y[0] = yt[0];
  w->y[1] = yt[1];
  w->f[0] = ft[0];
  w->f[1] = ft[1];
  w->resid = max_abs2(ft);
}

/* The row scales at the iterate, kept with its Jacobian. */
static int iterate_scales(vf_fp_workspace *w, const double **J, const double **sigma) {
  int st = iterate_jac(w, J);
  if (st == VF_SUCCESS && !w->sigma_valid) {
    if ((st = row_scales(w->nm, w->y, w->f, *J, w->sigma)) != VF_SUCCESS) return st;
    w->sigma_valid = 1;
  }
  *sigma = w->sigma;
  return st;
}

/* Newton step dy = -J^{-1} f, halved while it leaves the domain or does not
 * decrease the residual scaled by the row sizes at the current iterate (a
 * weighted norm: the rows differ by the factor shear, so max|f| would let
 * the theta row, of size ~shear, go unresolved).  A full step already at
 * rounding size (newton_tol) is taken as it is. */
int vf_fp_newton_iterate(vf_fp_workspace *w) {
  const double *J, *sigma;
  w->n_newton++;
  int st = iterate_scales(w, &J, &sigma);
  if (st != VF_SUCCESS) return st;
  double det = J[0] * J[3] - J[1] * J[2];
  if (det == 0.0 || !isfinite(det)) return VF_ESING;
  double dy[2] = {-(J[3] * w->f[0] - J[1] * w->f[1]) / det,
                  -(-J[2] * w->f[0] + J[0] * w->f[1]) / det};
  double merit = scaled_max(w->f, sigma);
  double lambda = 1.0;
  for (int k = 0; k < 60; k++, lambda *= 0.5) {
    double yt[2] = {w->y[0] + lambda * dy[0], w->y[1] + lambda * dy[1]}, ft[2];
    if (yt[0] == w->y[0] && yt[1] == w->y[1]) {
      /* the step rounds away: so does every shorter one (rounding is
       * monotone), and the field there is w->f, which does not decrease */
      if (k == 0 && merit == 0.0) take_step(w, yt, w->f);
      return k == 0 && merit == 0.0 ? VF_SUCCESS : VF_ESTEP;
    }
    if (vf_model_rhs(w->nm, yt, ft) != VF_SUCCESS) continue;
    double mt = scaled_max(ft, sigma);
    if (mt < merit || (k == 0 && mt == 0.0)) {
      take_step(w, yt, ft);
      return VF_SUCCESS;
    }
  }
  return VF_ESTEP;
}

int vf_fp_newton_test(const vf_fp_workspace *w, double tol) {
  return w->step <= tol ? VF_SUCCESS : VF_CONTINUE;
}

void vf_fp_newton_state(const vf_fp_workspace *w, double y[2], double *residual) {
  if (y) {
    y[0] = w->y[0];
    y[1] = w->y[1];
  }
  if (residual) *residual = w->resid;
}

/* theta mod pi into (-pi/2, pi/2]. */
static double wrap_theta(double th) {
  double r = th - FP_PI * floor(th / FP_PI + 0.5);
  if (r <= -0.5 * FP_PI) r += FP_PI;
  return r;
}

/* The point at y with its Jacobian J there. */
static void fill_point(const vf_fp_workspace *w, const vf_model *m, const double y[2],
                       const double J[4], double resid, vf_fixed_point *fp) {
  fp->s = y[0];
  fp->alpha = vf_model_alpha_of_s(m, y[0]);
  fp->theta = wrap_theta(y[1]);
  fp->residual = resid;
  fp->B = vf_model_B(m, fp->alpha);
  vf_fp_classify(J, w->par.hyperbolic_tol, fp);
}

/* Newton until a step is below newton_tol in the regular coordinate (the
 * iterate is then at rounding distance from the root, whatever the scale of
 * the field: d theta/dt ~ shear spans 1e-12 .. 1e8).  A point where no step
 * decreases the scaled residual any more is accepted if that residual is at
 * rounding level (scaled_tol).  Either way the scaled residual must end
 * below scaled_tol, else VF_EMAXITER. */
/* One polish, counted (vf_fp_get_stats). */
static int polish_once(vf_fp_workspace *w, const vf_model *m,
                       const double y0[2], vf_fixed_point *fp);

int vf_fp_polish(vf_fp_workspace *w, const vf_model *m, const double y0[2],
                 vf_fixed_point *fp) {
  if (!w) return VF_EINVAL;
  w->n_polish++;
  int st = polish_once(w, m, y0, fp);
  if (st == VF_SUCCESS) w->n_polish_ok++;
  return st;
}

int vf_fp_get_stats(const vf_fp_workspace *w, long *newton_iters,
                    long *polishes, long *polishes_ok) {
  if (!w) return VF_EINVAL;
  if (newton_iters) *newton_iters = w->n_newton;
  if (polishes) *polishes = w->n_polish;
  if (polishes_ok) *polishes_ok = w->n_polish_ok;
  return VF_SUCCESS;
}

static int polish_once(vf_fp_workspace *w, const vf_model *m,
                       const double y0[2], vf_fixed_point *fp) {
  int st = vf_fp_newton_set(w, m, y0);
  if (st != VF_SUCCESS) return st;
  /* after the first step below newton_tol, up to 3 more while they still
   * decrease the scaled residual (the last bits of rounding) */
  size_t extra = 0;
  for (size_t it = 0; extra < 3; it++) {
    if (vf_fp_newton_test(w, w->par.newton_tol) == VF_SUCCESS) extra++;
    else if (it >= w->par.newton_maxiter) return VF_EMAXITER;
    st = vf_fp_newton_iterate(w);
    if (st == VF_ESTEP) break;
    if (st != VF_SUCCESS) return st;
  }
  /* the scaled residual at the iterate, whose field is w->f */
  const double *J, *sigma;
  if (!(vf_model_params(m)->shear > 0.0)) return VF_EINVAL;
  if ((st = iterate_scales(w, &J, &sigma)) != VF_SUCCESS) return st;
  if (!(scaled_max(w->f, sigma) <= w->par.scaled_tol)) return VF_EMAXITER;
  if (fp) fill_point(w, m, w->y, J, w->resid, fp);
  return VF_SUCCESS;
}

/* ---- the driver ---------------------------------------------------------- */

/* Same point: within tol in s (relative to s_max) and in theta (mod pi). */
static int is_duplicate(const vf_fixed_point *pts, size_t n, const vf_fixed_point *q,
                        double tol, double smax) {
  for (size_t i = 0; i < n; i++) {
    double dth = fabs(wrap_theta(pts[i].theta - q->theta));
    if (fabs(pts[i].s - q->s) <= tol * smax && dth <= tol) return 1;
  }
  return 0;
}

static int cmp_alpha(const void *a, const void *b) {
  double x = ((const vf_fixed_point *)a)->alpha, y = ((const vf_fixed_point *)b)->alpha;
  return (x > y) - (x < y);
}

/* The fixed-shape level (model.h): s relaxes to the frozen s0 whatever theta,
 * so s0 is the only candidate; theta then polishes onto cos 2theta = 1/B. */
static int fixed_shape_candidate(vf_fp_workspace *w, const vf_model *m, size_t *ncand) {
  w->cand[0] = vf_model_s_of_alpha(m, vf_model_alpha_rest(m));
  w->cand_bracketed[0] = 0;
  *ncand = 1;
  return VF_SUCCESS;
}

/* Initial theta from the two conditions: theta = atan2(u, v) / 2, and its
 * mirror atan2(-u, v) / 2 (the other root of cos 2theta = 1/B). */
static void thetas_of_root(const vf_model *m, double s, double theta[2]) {
  double u, v;
  scaled_conditions(m, s, &u, &v);
  if (vf_model_level_of(m) == VF_MODEL_FIXED_SHAPE) /* u is not the shape's */
    u = sqrt(fmax(0.0, s * s - v * v));
  theta[0] = 0.5 * atan2(u, v);
  theta[1] = 0.5 * atan2(-u, v);
}

/* Keep a polished point unless it is outside (0, s_max), has B < 1, or is
 * within dedup_tol of a kept one in (s, theta). */
static void keep_point(vf_fp_workspace *w, const vf_model *m, const vf_fixed_point *fp,
                       size_t *npts) {
  double smax = vf_model_s_max(m);
  if (!(fp->s > 0.0 && fp->s < smax) || fp->B < 1.0 - w->par.b_tol) return;
  if (is_duplicate(w->pts, *npts, fp, w->par.dedup_tol, smax)) return;
  w->pts[(*npts)++] = *fp;
}

/* Each candidate s is polished from theta = atan2(u, v)/2, which must
 * succeed near s if the candidate is a sign change of h (a critical point
 * with small |h| is only a possible double root: where the 2-D polish finds
 * no root there, there is none, e.g. at the rest shape with B < 1 and small
 * shear, where |h| is small against the global scale of h ~ c^2); then from
 * the mirrored theta, which may converge anywhere
 * or fail (it is kept only if it is a root).  Why the mirror: where the two
 * fixed points near the rest shape are closer in s than h resolves (shear
 * below ~1e-8) the sign of u = c s F' at the candidate is rounding, while
 * the two points sit at theta = +-(1/2) acos(1/B), far apart. */
int vf_fp_find(vf_fp_workspace *w, const vf_model *m, vf_fixed_point *out,
               size_t max_out, size_t *n_found) {
  if (!w || !m || !n_found || (max_out > 0 && !out)) return VF_EINVAL;
  *n_found = 0;
  w->n_newton = w->n_polish = w->n_polish_ok = 0;
  const vf_params *p = vf_model_params(m);
  if (!(p->shear > 0.0) || !isfinite(p->shear)) return VF_EINVAL;
  size_t ncand = 0;
  int st = vf_model_level_of(m) == VF_MODEL_FIXED_SHAPE
               ? fixed_shape_candidate(w, m, &ncand) /* no shear forcing of s */
               : scalar_roots(w, m, &ncand);
  if (st != VF_SUCCESS) return st;
  double smax = vf_model_s_max(m);
  size_t npts = 0;
  for (size_t i = 0; i < ncand; i++) {
    double s = w->cand[i], th[2];
    if (!(s > 0.0 && s < smax)) continue;
    thetas_of_root(m, s, th);
    vf_fixed_point fp;
    st = vf_fp_polish(w, m, (double[2]){s, th[0]}, &fp);
    if (st == VF_SUCCESS && fabs(fp.s - s) > w->par.polish_jump_tol * smax) st = VF_EFAILED;
    if (st == VF_SUCCESS)
      keep_point(w, m, &fp, &npts);
    else if (w->cand_bracketed[i])
      return st;
    if (vf_fp_polish(w, m, (double[2]){s, th[1]}, &fp) == VF_SUCCESS)
      keep_point(w, m, &fp, &npts);
  }
  if (npts > 1) qsort(w->pts, npts, sizeof *w->pts, cmp_alpha);
  for (size_t i = 0; i < npts && i < max_out; i++) out[i] = w->pts[i];
  *n_found = npts;
  return VF_SUCCESS;
}
