/* cycles_chart.c -- the regular chart of the cycles (vesflow/cycles.h):
 * the coordinate xi = ln(s_max - s) and the time dtau = dt / alpha_D, in
 * which the field is regular down to alpha_D = 0 (tsconnect.h (E1)-(E2)).
 *
 * With e = exp(xi), s = s_max - e and alpha_D = e (2 s_max - e) (exact
 * also where alpha_D << eps alpha_max; s_max = sqrt(alpha_max)), and f the
 * field of problem.h in (s, theta) per strain unit:
 *   d xi / dtau    = alpha_D (-1/e) f_s = -(s_max + s) f_s          (C1)
 *   d theta / dtau = alpha_D f_theta = (-alpha_D + beta cos 2theta)/2 (C2)
 * beta = alpha_D B = 2 a^2/(1 + a^2) + c2(a)/D, c2 = (1 - a^2)^2 /
 * (2 (1 + a^2)), D = 1 + f2 (eta_in - 1) + f2 f3 eta_mb (docs/model.md
 * section 4, a = alpha_D): B ~ 1/alpha_D is never formed, so (C2) keeps
 * full relative accuracy at alpha_D = 1e-300.  f_s has no B (it is
 * -(am + alpha)/(2 am^2) [(A0/V*) F_s/2 + shear A1 s sin 2theta]) and is
 * taken from problem.h, with its parameter derivatives (log shear, per
 * shear).  (C1)-(C2) are the Keller-Skalak ellipsoid; other model levels
 * keep the s chart (cycles.c).  Jacobian and df/dp analytic (below).
 *
 * The physical period T = int alpha_D dtau, the amplitude in (s, theta)
 * over the physical time and the nontrivial multiplier of the planar
 * cycle, mu = exp(int tr J dtau) (Liouville; invariant under the positive
 * time change), are Gauss sums on the collocation points of the orbit: the
 * quadrature that components t' = alpha_D(x), q' = tr J(x) added to the
 * collocation system would carry, so they converge as the period does.
 * mu is not read from the monodromy: near alpha_D = 0 its product of
 * transfer matrices is far from normal and the trivial multiplier loses
 * digits (|mu_triv - 1| = 2.6e-3 at alpha_min 5e-6 alpha_max, 0.92 at
 * 5e-9, V* 0.78, eta_in* 4.6), while the Liouville sum is exact to the
 * quadrature. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#include "cycles_internal.h"

double vf__cyc_chart_alpha(const vf__cyc_chart *c, double xi) {
  double e = exp(xi);
  return e * (2.0 * c->sm - e);
}

double vf__cyc_chart_s(const vf__cyc_chart *c, double xi) { return c->sm - exp(xi); }

double vf__cyc_chart_xi(const vf__cyc_chart *c, double s) { return log(c->sm - s); }

/* The point of the chart: e, s (kept inside the table's domain: s rounds
 * to s_max only where alpha_D < eps alpha_max, and the table is smooth
 * there), alpha_D.  0 on the physical family (s >= 0), 1 outside. */
typedef struct { double e, s, alpha, y[2]; } chart_point;

static int chart_enter(const vf__cyc_chart *c, const double *x, chart_point *q) {
  q->e = exp(x[0]);
  if (!isfinite(x[0]) || !isfinite(x[1]) || !(q->e <= c->sm)) return 1;
  q->s = fmin(c->sm - q->e, c->s_in);
  q->alpha = q->e * (2.0 * c->sm - q->e);
  q->y[0] = q->s, q->y[1] = x[1];
  return 0;
}

/* beta, d beta/d xi, D, f2, f3 at the chart point (parameters of m). */
typedef struct { double beta, dbeta_dxi, c2, D, f2, f3; } beta_terms;

static int beta_at(const vf__cyc_chart *c, const vf_model *m, const chart_point *q,
                   beta_terms *b) {
  const vf_params *par = vf_model_params(m);
  double v[3], d[3], a = q->alpha, a2 = a * a, op = 1.0 + a2, om = 1.0 - a2;
  vf_shape_table_eval_fast(c->table, q->s, par->f3 == VF_F3_FULL, v, d);
  b->f2 = v[1], b->f3 = v[2];
  b->D = 1.0 + v[1] * (par->eta_in - 1.0) + v[1] * v[2] * par->eta_mb;
  if (!(b->D > 0)) return 1;
  double dD_ds = d[1] * (par->eta_in - 1.0) + par->eta_mb * (d[1] * v[2] + v[1] * d[2]);
  b->c2 = om * om / (2.0 * op);
  double dc2 = -a * om * (3.0 + a2) / (op * op); /* d c2 / d alpha */
  b->beta = 2.0 * a2 / op + b->c2 / b->D;
  /* d alpha/d xi = 2 e s, d s/d xi = -e */
  b->dbeta_dxi = 2.0 * q->e * q->s * (4.0 * a / (op * op) + dc2 / b->D) +
                 q->e * b->c2 * dD_ds / (b->D * b->D);
  return 0;
}

/* The model at p (set by the s chart's callback just made). */
static int model_at(const vf__cyc_chart *c, const double *p, const vf_model **m) {
  return vf_problem_model_at(c->pr, p, m) == VF_SUCCESS ? 0 : 1;
}

static int chart_f(const double *x, const double *p, double *f, void *user) {
  const vf__cyc_chart *c = user;
  chart_point q;
  double fs[2];
  const vf_model *m;
  beta_terms b;
  int st = chart_enter(c, x, &q);
  if (st == 0) st = c->base->f(q.y, p, fs, c->base->user);
  if (st == 0) st = model_at(c, p, &m);
  if (st == 0) st = beta_at(c, m, &q, &b);
  if (st != 0) return st;
  f[0] = -(c->sm + q.s) * fs[0];                          /* (C1) */
  f[1] = 0.5 * (-q.alpha + b.beta * cos(2.0 * x[1]));     /* (C2) */
  return 0;
}

/* Column-major: J[0] = d f0/d xi, J[1] = d f1/d xi, J[2] = d f0/d theta,
 * J[3] = d f1/d theta; from (C1)-(C2) and the s chart's Jacobian. */
static int chart_jac(const double *x, const double *p, double *J, void *user) {
  const vf__cyc_chart *c = user;
  chart_point q;
  double fs[2], Js[4];
  const vf_model *m;
  beta_terms b;
  int st = chart_enter(c, x, &q);
  if (st == 0) st = c->base->f(q.y, p, fs, c->base->user);
  if (st == 0) st = c->base->jac(q.y, p, Js, c->base->user);
  if (st == 0) st = model_at(c, p, &m);
  if (st == 0) st = beta_at(c, m, &q, &b);
  if (st != 0) return st;
  double c2t = cos(2.0 * x[1]), s2t = sin(2.0 * x[1]);
  J[0] = q.e * (fs[0] + (c->sm + q.s) * Js[0]);
  J[2] = -(c->sm + q.s) * Js[2];
  J[1] = 0.5 * (-2.0 * q.e * q.s + b.dbeta_dxi * c2t);
  J[3] = -b.beta * s2t;
  return 0;
}

/* d/dp_k: (C1) from the s chart's df/dp (log shear, per shear); (C2) per
 * strain unit does not depend on the shear, and on a viscosity only
 * through D: d beta/d visc = -c2 dD/d visc / D^2. */
static int chart_fp(const double *x, const double *p, int k, double *fp, void *user) {
  const vf__cyc_chart *c = user;
  chart_point q;
  double fps[2];
  const vf_model *m;
  beta_terms b;
  int st = chart_enter(c, x, &q);
  if (st == 0) st = c->base->fp(q.y, p, k, fps, c->base->user);
  if (st == 0) st = model_at(c, p, &m);
  if (st == 0) st = beta_at(c, m, &q, &b);
  if (st != 0) return st;
  fp[0] = -(c->sm + q.s) * fps[0];
  double dD = k == VF_PAR_ETA_IN ? b.f2 : k == VF_PAR_ETA_MB ? b.f2 * b.f3 : 0.0;
  fp[1] = 0.5 * cos(2.0 * x[1]) * (-b.c2 * dD / (b.D * b.D));
  if (k != VF_PAR_SHEAR && vf_problem_is_log(c->pr, (vf_param_id)k)) fp[1] *= exp(p[k]);
  return 0;
}

int vf__cyc_chart_init(vf__cyc_chart *c, vf_problem *pr, const vf_shape_table *table,
                       int ncol) {
  memset(c, 0, sizeof *c);
  c->pr = pr;
  c->base = vf_problem_cont(pr);
  c->table = table;
  c->sm = sqrt(vf_shape_table_alpha_max(table));
  c->s_in = nextafter(fmin(c->sm, vf_shape_table_s_max(table)), 0.0);
  c->gauss = gsl_integration_glfixed_table_alloc((size_t)ncol);
  c->cp = *c->base;
  c->cp.f = chart_f, c->cp.jac = chart_jac, c->cp.fp = chart_fp;
  c->cp.B = NULL, c->cp.C = NULL; /* the engine's differences of chart_jac */
  c->cp.user = c;
  return c->gauss ? VF_SUCCESS : VF_ENOMEM;
}

void vf__cyc_chart_release(vf__cyc_chart *c) {
  if (c && c->gauss) gsl_integration_glfixed_table_free(c->gauss);
  if (c) c->gauss = NULL;
}

/* Gauss sums over the orbit of alpha_D, alpha_D x, tr J (pass 0) or
 * alpha_D |x - mean|^2 (pass 1), x = (s, theta).  0 or the callback's
 * status. */
static int gauss_sums(const vf__cyc_chart *c, const cont_po_orbit *o, int pass,
                      const double mean[2], double sum[4]) {
  sum[0] = sum[1] = sum[2] = sum[3] = 0.0;
  for (int j = 0; j < o->ntst; j++) {
    double a = o->mesh[j], b = o->mesh[j + 1];
    for (size_t i = 0; i < c->gauss->n; i++) {
      double z, wz, x[2], J[4];
      gsl_integration_glfixed_point(a, b, i, &z, &wz, c->gauss);
      cont_po_orbit_eval(o, z, x);
      double al = vf__cyc_chart_alpha(c, x[0]), s = vf__cyc_chart_s(c, x[0]);
      if (pass == 1) {
        double ds = s - mean[0], dth = x[1] - mean[1];
        sum[0] += wz * al * (ds * ds + dth * dth);
        continue;
      }
      int st = chart_jac(x, o->p, J, (void *)c);
      if (st != 0) return st;
      sum[0] += wz * al, sum[1] += wz * al * s, sum[2] += wz * al * x[1];
      sum[3] += wz * (J[0] + J[3]);
    }
  }
  return 0;
}

int vf__cyc_chart_measures(const vf__cyc_chart *c, const cont_po_orbit *o,
                           double meas[3]) {
  double s0[4], s1[4], mean[2];
  int st = gauss_sums(c, o, 0, NULL, s0);
  if (st != 0) return st;
  mean[0] = s0[1] / s0[0], mean[1] = s0[2] / s0[0];
  gauss_sums(c, o, 1, mean, s1);
  meas[0] = o->T * s0[0];       /* T = int alpha_D dtau */
  meas[1] = s1[0] / s0[0];      /* mean square amplitude */
  meas[2] = exp(o->T * s0[3]);  /* Liouville: mu = exp(int tr J dtau) */
  return 0;
}

/* ---- an orbit of the s chart carried over to the chart ---- */

typedef struct {
  const double *tau;  /* VF_CYC_TRANSFER + 1 cumulative chart times, 0..1 */
  const double *x;    /* chart states at those times */
} transfer_data;

/* x(sigma) of the chart's orbit: linear interpolation in tau. */
static int transfer_guess(double sigma, double *x, void *user) {
  const transfer_data *d = user;
  size_t lo = 0, hi = VF_CYC_TRANSFER;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (d->tau[mid] <= sigma) lo = mid;
    else hi = mid;
  }
  double h = d->tau[hi] - d->tau[lo], r = h > 0 ? (sigma - d->tau[lo]) / h : 0.0;
  for (int i = 0; i < 2; i++)
    x[i] = (1 - r) * d->x[2 * lo + i] + r * d->x[2 * hi + i];
  return 0;
}

int vf__cyc_chart_transfer(const vf__cyc_chart *c, const cont_po *from, cont_po *to,
                           double *tau, double *xs) {
  cont_po_orbit o;
  cont_po_get_orbit(from, &o);
  const size_t K = VF_CYC_TRANSFER;
  double x[2], inv_prev = 0.0;
  tau[0] = 0.0;
  for (size_t k = 0; k <= K; k++) { /* dtau = dt / alpha_D, trapezoid */
    cont_po_orbit_eval(&o, (double)k / K, x);
    double alpha = vf_shape_table_alpha_max(c->table) - x[0] * x[0];
    if (!(alpha > 0) || !(c->sm - x[0] > 0)) return VF_EDOM;
    xs[2 * k] = vf__cyc_chart_xi(c, x[0]), xs[2 * k + 1] = x[1];
    double inv = 1.0 / alpha;
    if (k > 0) tau[k] = tau[k - 1] + 0.5 * (inv + inv_prev) / K;
    inv_prev = inv;
  }
  double T_tau = o.T * tau[K];
  for (size_t k = 0; k <= K; k++) tau[k] /= tau[K];
  transfer_data d = {tau, xs};
  int st = cont_po_init(to, transfer_guess, &d, T_tau, o.p);
  if (st == 0) st = cont_po_solve(to, NULL);
  return st;
}
