/* qs_cycles.c -- cycles of the qs-cubic level in the complex amplitude and
 * the tumbling-to-swinging line where they pass through the oblate pole
 * (vesflow/qs_cycles.h; docs/model_levels.md). */
#include "vesflow/qs_cycles.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_po_shoot.h"
#include "cont/cont_status.h"
#include "vesflow/status.h"

#define QSC_PI 3.14159265358979323846

struct vf_qsc {
  vf_model *m; /* qs-cubic level: a = 1/Lambda, beta = S shear */
  cont_problem P;
  double p_lo[2], p_hi[2];
  cont_eval *E;
  cont_po *po;
  cont_ode *ode;
  cont_po_branch *line;
  vf_qsc_params par;
};

void vf_qsc_params_default(vf_qsc_params *par) {
  memset(par, 0, sizeof *par);
  cont_po_params_default(&par->po);
  par->po.ntst = 80;
  par->po.ncol = 5;
  cont_po_branch_params_default(&par->branch);
  par->branch.curve.h0 = 0.01;
  par->branch.curve.hmax = 0.05;
  par->branch.curve.max_points = 400;
  par->branch.detect_lpc = par->branch.detect_pd = par->branch.detect_ns = 0;
  par->branch.adapt_every = 5;
  par->t_transient_strain = 300.0;
  par->closest_tol = 1e-14;
}

/* a = A1 / alpha_max and S of the scaled pair at p. */
static int qsc_coefficients(vf_qsc *w, const double *p, double *a, double *S) {
  if (!(p[0] >= 0.0 && p[0] <= VF_ETA_MAX) || !(p[1] > 0.0 && p[1] <= VF_SHEAR_MAX))
    return 1;
  double Lambda;
  if (vf_model_set_param(w->m, VF_PAR_ETA_IN, p[0]) ||
      vf_model_set_param(w->m, VF_PAR_SHEAR, p[1]) || vf_model_qs_scaled(w->m, &Lambda, S))
    return 1;
  *a = 1.0 / Lambda;
  return 0;
}

/* The field of the header in strain time (the scaled pair in z = x + i y). */
static int qsc_f(const double *z, const double *p, double *f, void *user) {
  double a, S, q = z[0] * z[0] + z[1] * z[1];
  if (!(q < 1.0) || qsc_coefficients(user, p, &a, &S)) return 1;
  double g = (4.0 * q - 3.0) * sqrt(1.0 - q);
  f[0] = z[1] - a * z[0] * z[1] - S * g * z[0];
  f[1] = a * (1.0 - z[1] * z[1]) - z[0] - S * g * z[1];
  return 0;
}

/* Its Jacobian (column-major), dg/dq = 4 w - (4q - 3) / (2 w), w = sqrt(1 - q). */
static int qsc_jac(const double *z, const double *p, double *J, void *user) {
  double a, S, x = z[0], y = z[1], q = x * x + y * y;
  if (!(q < 1.0) || qsc_coefficients(user, p, &a, &S)) return 1;
  double w = sqrt(1.0 - q), g = (4.0 * q - 3.0) * w, gq = 4.0 * w - (4.0 * q - 3.0) / (2.0 * w);
  J[0] = -a * y - S * (g + 2.0 * x * x * gq);
  J[1] = -1.0 - S * 2.0 * x * y * gq;
  J[2] = 1.0 - a * x - S * 2.0 * x * y * gq;
  J[3] = -2.0 * a * y - S * (g + 2.0 * y * y * gq);
  return 0;
}

vf_qsc *vf_qsc_alloc(const vf_shape_table *table, const vf_params *p,
                     const vf_qsc_params *par, int *status) {
  int st = VF_EINVAL;
  vf_qsc *w = table && p ? calloc(1, sizeof *w) : NULL;
  if (!w) goto fail;
  if (par) w->par = *par;
  else vf_qsc_params_default(&w->par);
  vf_params mp = *p;
  mp.level = VF_MODEL_QS_CUBIC;
  if (!(mp.shear > 0.0)) mp.shear = 1.0;
  w->m = vf_model_alloc(table, &mp, &st);
  w->P.n = 2, w->P.np = 2, w->P.f = qsc_f, w->P.jac = qsc_jac, w->P.user = w;
  w->p_lo[0] = 0.0, w->p_hi[0] = VF_ETA_MAX, w->p_lo[1] = 0.0, w->p_hi[1] = VF_SHEAR_MAX;
  w->P.p_lo = w->p_lo, w->P.p_hi = w->p_hi;
  st = VF_ENOMEM;
  if (!w->m || !(w->E = cont_eval_alloc(&w->P, NULL)) ||
      !(w->po = cont_po_alloc(w->E, &w->par.po)) || !(w->ode = cont_ode_alloc(w->E, NULL)))
    goto fail;
  if (status) *status = VF_SUCCESS;
  return w;
fail:
  vf_qsc_free(w);
  if (status) *status = st;
  return NULL;
}

void vf_qsc_free(vf_qsc *w) {
  if (!w) return;
  cont_po_branch_free(w->line);
  cont_ode_free(w->ode);
  cont_po_free(w->po);
  cont_eval_free(w->E);
  vf_model_free(w->m);
  free(w);
}

const cont_problem *vf_qsc_problem(const vf_qsc *w) { return w ? &w->P : NULL; }
cont_po *vf_qsc_po(const vf_qsc *w) { return w ? w->po : NULL; }

int vf_qsc_field(vf_qsc *w, const double z[2], const double p[2], double f[2]) {
  int st = qsc_f(z, p, f, w);
  if (!st) f[0] *= p[1], f[1] *= p[1]; /* d/dt = shear d/dtau' */
  return st;
}

/* s of node k of the orbit's mesh. */
static double node_s(const cont_po_orbit *o, int k) {
  int j = k / o->ncol, l = k % o->ncol;
  if (j == o->ntst) return 1.0;
  return o->mesh[j] + (o->mesh[j + 1] - o->mesh[j]) * o->cnodes[l];
}

/* The closest node to z = 0, then Newton on q(s) = z(s) . f(z(s)) with
 * q'(s) = T (|f|^2 + z . J f) (z' = T f on the orbit). */
static int closest_point(vf_qsc *w, const cont_po_orbit *o, double *s_out, double z[2]) {
  int nn = o->ntst * o->ncol, kbest = 0;
  for (int k = 1; k < nn; k++) {
    const double *u = o->u + 2 * k, *b = o->u + 2 * kbest;
    if (u[0] * u[0] + u[1] * u[1] < b[0] * b[0] + b[1] * b[1]) kbest = k;
  }
  double s = node_s(o, kbest), hmax = 1.0 / o->ntst;
  for (int it = 0; it < 50; it++) {
    double f[2], J[4];
    cont_po_orbit_eval(o, s, z);
    if (qsc_f(z, o->p, f, w) || qsc_jac(z, o->p, J, w)) return 1;
    double Jf0 = J[0] * f[0] + J[2] * f[1], Jf1 = J[1] * f[0] + J[3] * f[1];
    double dq = o->T * (f[0] * f[0] + f[1] * f[1] + z[0] * Jf0 + z[1] * Jf1);
    if (!(dq > 0.0)) return 1; /* not a minimum of |z| */
    double ds = -(z[0] * f[0] + z[1] * f[1]) / dq;
    ds = fmax(-hmax, fmin(hmax, ds));
    s += ds;
    s -= floor(s); /* periodic: s in [0, 1) */
    if (fabs(ds) <= w->par.closest_tol) {
      cont_po_orbit_eval(o, s, z);
      *s_out = s;
      return 0;
    }
  }
  return 1;
}

int vf_qsc_signed_distance(vf_qsc *w, const cont_po_orbit *o, double *d, double zc[2]) {
  double s, z[2], f[2];
  if (!w || !o || o->n != 2 || closest_point(w, o, &s, z) || qsc_f(z, o->p, f, w)) return 1;
  *d = (z[0] * f[1] - z[1] * f[0]) / hypot(f[0], f[1]);
  if (zc) zc[0] = z[0], zc[1] = z[1];
  return 0;
}

int vf_qsc_event(const cont_po_orbit *o, double *g, void *user) {
  return vf_qsc_signed_distance(user, o, &g[0], NULL);
}

int vf_qsc_winding(const cont_po_orbit *o) {
  int nn = o->ntst * o->ncol;
  double turn = 0.0;
  for (int k = 0; k < nn; k++) {
    const double *u = o->u + 2 * k, *v = o->u + 2 * (k + 1);
    turn += atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1]);
  }
  return (int)lround(fabs(turn) / (2.0 * QSC_PI));
}

/* Strain time of the first return of the flow from z to the line through z
 * normal to f(z), crossed in the direction of f (sampled every 0.02, linear
 * interpolation of the crossing); 0 if none within 2000. */
static double return_time(vf_qsc *w, const double z[2], const double p[2]) {
  double f0[2], x[2] = {z[0], z[1]}, dt = 0.02, e_prev = 0.0;
  int left = 0;
  if (qsc_f(z, p, f0, w)) return 0.0;
  for (int k = 1; k * dt < 2000.0; k++) {
    if (cont_ode_flow(w->ode, x, p, dt, NULL)) return 0.0;
    double e = (x[0] - z[0]) * f0[0] + (x[1] - z[1]) * f0[1];
    if (e < 0.0) left = 1;
    else if (left) return (k - 1) * dt + dt * (-e_prev) / (e - e_prev);
    e_prev = e;
  }
  return 0.0;
}

/* The nontrivial multiplier of a planar orbit: the product of the two
 * over the trivial one (the trivial one is 1 to the accuracy of the
 * collocation). */
static int nontrivial_mu(cont_po *po, double *mu) {
  double re[2], im[2];
  int itriv;
  int st = cont_po_floquet(po, re, im, &itriv, NULL);
  if (st) return st;
  *mu = re[1 - itriv];
  return 0;
}

int vf_qsc_solve(vf_qsc *w, double eta_in, double shear, const double z0[2],
                 vf_qsc_cycle *out) {
  if (!w || !z0 || !(shear > 0.0) || !(eta_in >= 0.0)) return VF_EINVAL;
  double p[2] = {eta_in, shear}, z[2] = {z0[0], z0[1]};
  if (cont_ode_flow(w->ode, z, p, w->par.t_transient_strain, NULL)) return VF_EFAILED;
  double T = return_time(w, z, p);
  if (!(T > 0.0)) return VF_EFAILED;
  if (cont_po_init_flow(w->po, w->ode, z, T, p) || cont_po_solve(w->po, NULL))
    return VF_EFAILED;
  vf_qsc_cycle c;
  cont_po_orbit o;
  cont_po_get_orbit(w->po, &o);
  c.T = o.T / shear;
  c.winding = vf_qsc_winding(&o);
  if (nontrivial_mu(w->po, &c.mu) || vf_qsc_signed_distance(w, &o, &c.d, NULL))
    return VF_EFAILED;
  if (out) *out = c;
  return VF_SUCCESS;
}

int vf_qsc_from_scaled(vf_qsc *w, double Lambda, double S, double *eta_in, double *shear) {
  if (!w || !eta_in || !shear || !(Lambda > 0.0) || !(S > 0.0)) return VF_EINVAL;
  double L0, L1, S1, unused;
  if (vf_model_set_param(w->m, VF_PAR_SHEAR, 1.0) ||
      vf_model_set_param(w->m, VF_PAR_ETA_IN, 0.0) || vf_model_qs_scaled(w->m, &L0, &unused) ||
      vf_model_set_param(w->m, VF_PAR_ETA_IN, 1.0) || vf_model_qs_scaled(w->m, &L1, &unused))
    return VF_EINVAL;
  double eta = (Lambda - L0) / (L1 - L0); /* Lambda = am (friction) / 30 */
  if (!(eta >= 0.0 && eta <= VF_ETA_MAX)) return VF_EINVAL;
  if (vf_model_set_param(w->m, VF_PAR_ETA_IN, eta) || vf_model_qs_scaled(w->m, &unused, &S1))
    return VF_EINVAL;
  *eta_in = eta, *shear = S1 / S; /* S ~ 1 / shear */
  return VF_SUCCESS;
}

/* Index of the first special point of type UZ on branch b, or -1. */
static int first_event(const cont_po_branch *b) {
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    if (cont_po_branch_get_special(b, s, &sp) == 0 && sp.type == CONT_PO_SP_UZ &&
        sp.status == CONT_SUCCESS)
      return s;
  }
  return -1;
}

int vf_qsc_locate(vf_qsc *w, double eta_in, double shear_from, double shear_to,
                  const double z0[2], double *shear_ts) {
  if (!w || !shear_ts || !(shear_to > 0.0) || !(shear_to != shear_from)) return VF_EINVAL;
  int st = vf_qsc_solve(w, eta_in, shear_from, z0, NULL);
  if (st) return st;
  cont_po_branch *b = cont_po_branch_alloc(w->po, VF_QSC_SHEAR, 1, vf_qsc_event, w,
                                           &w->par.branch);
  if (!b) return VF_ENOMEM;
  st = cont_po_branch_set_pbox(b, fmin(shear_from, shear_to), fmax(shear_from, shear_to));
  if (st == 0) st = cont_po_branch_set_orbit(b, shear_to > shear_from ? 1.0 : -1.0);
  while (st == 0 && first_event(b) < 0 && cont_po_branch_test(b) == CONT_CONTINUE)
    st = cont_po_branch_iterate(b);
  int s = st == 0 ? first_event(b) : -1;
  cont_po_special sp;
  if (s >= 0 && cont_po_branch_get_special(b, s, &sp) == 0 &&
      cont_po_branch_special_orbit(b, s, w->po) == 0) {
    *shear_ts = sp.p[VF_QSC_SHEAR];
    st = VF_SUCCESS;
  } else {
    st = VF_EFAILED;
  }
  cont_po_branch_free(b);
  return st;
}

int vf_qsc_line_set(vf_qsc *w, double dir, const double eta_box[2],
                    const double shear_box[2]) {
  if (!w || !eta_box || !shear_box || !(eta_box[0] < eta_box[1]) ||
      !(shear_box[0] < shear_box[1]) || !(dir != 0.0))
    return VF_EINVAL;
  cont_po_branch_free(w->line);
  w->line = cont_po_branch_alloc2(w->po, VF_QSC_SHEAR, VF_QSC_ETA_IN, 1, vf_qsc_event, w,
                                  &w->par.branch);
  if (!w->line) return VF_ENOMEM;
  int st = cont_po_branch_set_pbox(w->line, shear_box[0], shear_box[1]);
  if (st == 0) st = cont_po_branch_set_pbox2(w->line, eta_box[0], eta_box[1]);
  if (st == 0) st = cont_po_branch_set_orbit(w->line, dir);
  return st ? VF_EFAILED : VF_SUCCESS;
}

int vf_qsc_line_iterate(vf_qsc *w) {
  if (!w || !w->line) return VF_EINVAL;
  return cont_po_branch_iterate(w->line) ? VF_EFAILED : VF_SUCCESS;
}

int vf_qsc_line_test(const vf_qsc *w) {
  if (!w || !w->line) return VF_EINVAL;
  return cont_po_branch_test(w->line) == CONT_CONTINUE ? VF_CONTINUE : VF_SUCCESS;
}

int vf_qsc_line_run(vf_qsc *w) {
  int st = VF_SUCCESS;
  while (st == VF_SUCCESS && vf_qsc_line_test(w) == VF_CONTINUE) st = vf_qsc_line_iterate(w);
  return st;
}

size_t vf_qsc_line_nrows(const vf_qsc *w) {
  return w && w->line ? (size_t)cont_po_branch_nrows(w->line) : 0;
}

int vf_qsc_line_row(const vf_qsc *w, size_t i, double *eta_in, double *shear, double *T) {
  cont_po_row r;
  if (i >= vf_qsc_line_nrows(w) || cont_po_branch_get_row(w->line, (int)i, &r)) return VF_EINVAL;
  if (eta_in) *eta_in = r.p[VF_QSC_ETA_IN];
  if (shear) *shear = r.p[VF_QSC_SHEAR];
  if (T) *T = r.T / r.p[VF_QSC_SHEAR];
  return VF_SUCCESS;
}

const char *vf_qsc_line_stop(const vf_qsc *w) {
  return w && w->line ? cont_po_branch_stop_name(cont_po_branch_stop_reason(w->line)) : "";
}
