/* model.c -- the two-variable vesicle model in (s, theta) (docs/model.md
 * section 5; contract in include/vesflow/model.h).
 *
 * With alpha = alpha_max - s^2 and P = s^2 (am + alpha)/am^2, the equations
 *   d alpha/dt = P [ -(A0/V*) F'(alpha) + shear A1 sin 2theta ]
 *   d theta/dt = (shear/2) [ -1 + B(alpha) cos 2theta ]
 * become, with F' = -F_s/(2s) and ds/dt = -(d alpha/dt)/(2s),
 *   ds/dt     = -c(s) [ (A0/V*) F_s / 2 + shear A1 s sin 2theta ],
 *   c(s)      = (am + alpha)/(2 am^2) = (2 am - s^2)/(2 am^2),
 * which is analytic through s = 0.  For s < 0 the table continues onto the
 * upper root of the same alpha (shape_table.h), so the field stays smooth
 * for a step that overshoots alpha_max; B is even in s through alpha only
 * (f2, f3 are not).
 *
 * Levels (docs/model_levels.md).  The quasi-spherical levels have the same
 * ds/dt with their own F_s on their own circle end am = K sqrt(Delta_S)/2
 * (model_qs.c) and the theta equation Eq. (4), B = h/r = A1/alpha; the
 * fixed-shape level relaxes s to the frozen shape s0 at the rest prolate's
 * bending rate and uses B of the frozen shape (Keller-Skalak). */
#include "vesflow/model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vesflow/status.h"
#include "status_internal.h"
#include "model_qs_internal.h"

#define VF_PI_M 3.14159265358979323846

struct vf_model {
  const vf_shape_table *table;
  vf_params par;
  double am, smax; /* alpha_max, s_max */
  double A0, A1;   /* docs/model.md section 5, depend on eta_in only */
  double den;      /* their denominator 32 + 23 eta_in (+ 16 eta_mb) */
  double delta_s;  /* excess area Delta_S of V* (qs levels) */
  /* fixed-shape level: frozen s0, f2 f3 there (model's reading), its B,
   * and the relaxation rate per A0, c F_ss / (2 V*) at the rest prolate */
  double s0, f2_0, f3_0, B0, relax_per_A0;
};

void vf_params_default(vf_params *p) {
  p->vstar = 0.78;
  p->eta_in = 1.0;
  p->eta_mb = 0.0;
  p->shear = 1.0;
  p->kT = 0.0;
  p->f3 = VF_F3_DEVIATORIC;
  p->level = VF_MODEL_ELLIPSOID;
  p->friction = VF_FRICTION_KS;
  p->alpha_fixed = 0.0;
}


int vf_params_check(const vf_params *p, char *msg, size_t msglen) {
  if (!p) return vf__invalid(msg, msglen, "parameters: NULL pointer");
  if (!isfinite(p->vstar) || p->vstar < VF_VSTAR_MIN || p->vstar > VF_VSTAR_MAX)
    return vf__invalid(msg, msglen, "vstar must lie in [%g, %g]", VF_VSTAR_MIN, VF_VSTAR_MAX);
  if (!isfinite(p->eta_in) || p->eta_in < 0 || p->eta_in > VF_ETA_MAX)
    return vf__invalid(msg, msglen, "eta_in must lie in [0, %g]", VF_ETA_MAX);
  if (!isfinite(p->eta_mb) || p->eta_mb < 0 || p->eta_mb > VF_ETA_MAX)
    return vf__invalid(msg, msglen, "eta_mb must lie in [0, %g]", VF_ETA_MAX);
  if (!isfinite(p->shear) || p->shear < 0 || p->shear > VF_SHEAR_MAX)
    return vf__invalid(msg, msglen, "shear must lie in [0, %g]", VF_SHEAR_MAX);
  if (!isfinite(p->kT) || p->kT < 0 || p->kT > VF_KT_MAX)
    return vf__invalid(msg, msglen, "kT must lie in [0, %g]", VF_KT_MAX);
  if (p->f3 != VF_F3_DEVIATORIC && p->f3 != VF_F3_FULL)
    return vf__invalid(msg, msglen, "f3 must be deviatoric or full");
  if (!vf_model_level_name(p->level))
    return vf__invalid(msg, msglen,
                       "model must be ellipsoid, qs-harmonic, qs-cubic or fixed-shape");
  if (p->friction != VF_FRICTION_KS && p->friction != VF_FRICTION_QS_MB)
    return vf__invalid(msg, msglen, "friction must be ks or qs-mb");
  if (!isfinite(p->alpha_fixed) || p->alpha_fixed < 0 || p->alpha_fixed >= 1)
    return vf__invalid(msg, msglen, "alpha_fixed must lie in [0, 1)");
  return VF_SUCCESS;
}

/* B and its pieces at alpha (docs/model.md section 4):
 * B = b1 + b2 / D, b1 = 2a/(1+a^2), b2 = (1-a^2)^2/(2a(1+a^2)),
 * D = 1 + f2 (eta_in - 1) + f2 f3 eta_mb. */
typedef struct { double b1, b2, D, B; } b_parts;

static b_parts b_of(const vf_model *m, double alpha, double f2, double f3) {
  b_parts r;
  double a2 = alpha * alpha, one_p = 1.0 + a2, one_m = 1.0 - a2;
  r.b1 = 2.0 * alpha / one_p;
  r.b2 = one_m * one_m / (2.0 * alpha * one_p);
  r.D = 1.0 + f2 * (m->par.eta_in - 1.0) + f2 * f3 * m->par.eta_mb;
  r.B = r.b1 + r.b2 / r.D;
  return r;
}

static int is_qs(const vf_model *m) {
  return m->par.level == VF_MODEL_QS_HARMONIC || m->par.level == VF_MODEL_QS_CUBIC;
}

static void update_coefficients(vf_model *m) {
  /* A0 = 45/[8 pi (32 + 23 eta_in)], A1 = 30/(32 + 23 eta_in) (docs/model.md 5);
   * the qs-mb friction adds 16 eta_mb (docs/model_levels.md) */
  double den = 32.0 + 23.0 * m->par.eta_in;
  if (m->par.friction == VF_FRICTION_QS_MB) den += 16.0 * m->par.eta_mb;
  m->den = den;
  m->A0 = 45.0 / (8.0 * VF_PI_M * den);
  m->A1 = 30.0 / den;
  if (m->par.level == VF_MODEL_FIXED_SHAPE)
    m->B0 = b_of(m, m->am - m->s0 * m->s0, m->f2_0, m->f3_0).B;
}

/* Geometry of the level: circle end, and for the fixed shape the frozen
 * s0 (VF_EINVAL if alpha_fixed is not inside the family) and its rate. */
static int setup_level(vf_model *m) {
  const vf_shape_table *t = m->table;
  m->am = vf_shape_table_alpha_max(t);
  m->smax = vf_shape_table_s_max(t);
  m->delta_s = vf__qs_delta_s(m->par.vstar);
  if (is_qs(m)) {
    m->am = vf__qs_alpha_max(m->par.vstar);
    m->smax = sqrt(m->am);
  }
  if (m->par.level != VF_MODEL_FIXED_SHAPE) return VF_SUCCESS;
  double a0 = m->par.alpha_fixed > 0 ? m->par.alpha_fixed : vf_shape_table_alpha_prolate(t);
  if (!(a0 > 0 && a0 < m->am)) return VF_EINVAL;
  double v[3], d[3], sr = vf_shape_table_s_prolate(t), am = m->am;
  m->s0 = sqrt(am - a0);
  vf_shape_table_eval_fast(t, m->s0, m->par.f3 == VF_F3_FULL, v, NULL);
  m->f2_0 = v[1];
  m->f3_0 = v[2];
  /* linearised bending relaxation at the rest prolate: ds/dt = -c (A0/V*) F_s/2 */
  vf_shape_table_eval_fast(t, sr, 0, v, d);
  m->relax_per_A0 = (2.0 * am - sr * sr) / (2.0 * am * am) * 0.5 * d[0] / m->par.vstar;
  return VF_SUCCESS;
}

/* The V* of the parameters must be the table's: equal up to the rounding of
 * a value typed twice (e.g. 0.78 parsed and 0.78 stored). */
#define VSTAR_MATCH_TOL 1e-14

/* p valid and made for this table. */
static int params_fit_table(const vf_params *p, const vf_shape_table *table) {
  return table && vf_params_check(p, NULL, 0) == VF_SUCCESS &&
         fabs(p->vstar - vf_shape_table_vstar(table)) <= VSTAR_MATCH_TOL;
}

vf_model *vf_model_alloc(const vf_shape_table *table, const vf_params *p, int *status) {
  int dummy;
  if (!status) status = &dummy;
  if (!params_fit_table(p, table)) {
    *status = VF_EINVAL;
    return NULL;
  }
  vf_model *m = malloc(sizeof *m);
  if (!m) { *status = VF_ENOMEM; return NULL; }
  m->table = table;
  m->par = *p;
  if (setup_level(m) != VF_SUCCESS) {
    free(m);
    *status = VF_EINVAL;
    return NULL;
  }
  update_coefficients(m);
  *status = VF_SUCCESS;
  return m;
}

void vf_model_free(vf_model *m) { free(m); }

/* setup_level reads only these fields: when none changed (a viscosity or
 * the shear set along a branch, the hot path) its results stand. */
static int same_level(const vf_params *a, const vf_params *b) {
  return a->level == b->level && a->vstar == b->vstar && a->f3 == b->f3 &&
         a->alpha_fixed == b->alpha_fixed;
}

int vf_model_set_params(vf_model *m, const vf_params *p) {
  if (!m || !params_fit_table(p, m->table)) return VF_EINVAL;
  if (!same_level(&m->par, p)) {
    vf_model trial = *m;
    trial.par = *p;
    if (setup_level(&trial) != VF_SUCCESS) return VF_EINVAL;
    *m = trial;
  }
  m->par = *p;
  update_coefficients(m);
  return VF_SUCCESS;
}

int vf_model_set_param(vf_model *m, vf_param_id which, double value) {
  if (!m) return VF_EINVAL;
  vf_params p = m->par;
  switch (which) {
  case VF_PAR_SHEAR: p.shear = value; break;
  case VF_PAR_ETA_IN: p.eta_in = value; break;
  case VF_PAR_ETA_MB: p.eta_mb = value; break;
  default: return VF_EINVAL;
  }
  return vf_model_set_params(m, &p);
}

const vf_params *vf_model_params(const vf_model *m) { return &m->par; }
const vf_shape_table *vf_model_table(const vf_model *m) { return m->table; }
double vf_model_alpha_max(const vf_model *m) { return m->am; }
double vf_model_s_max(const vf_model *m) { return m->smax; }
double vf_model_alpha_of_s(const vf_model *m, double s) { return m->am - s * s; }
double vf_model_s_of_alpha(const vf_model *m, double alpha) {
  if (!isfinite(alpha)) return NAN;
  double d = m->am - alpha;
  return d > 0 ? sqrt(d) : 0.0; /* alpha >= alpha_max (rounding) maps to the fold */
}

static int in_domain(const vf_model *m, const double y[2]) {
  return y && isfinite(y[0]) && isfinite(y[1]) && fabs(y[0]) < m->smax;
}

/* The terms of docs/model.md section 5 at y = (s, theta) that the vector
 * field and its derivatives share: shape-table values v (and their
 * s-derivatives d when asked), alpha = alpha_max - s^2, the factor
 * c = (am + alpha)/(2 am^2) of d alpha/dt, sin/cos 2theta, B and
 * E = (A0/V*) F'/2 + shear A1 s sin 2theta.  VF_EDOM outside the domain. */
typedef struct {
  double v[3], d[3], s, alpha, c, s2t, c2t, E;
  b_parts b;
} point_terms;

/* The level's bending terms at s into t->v[0] (dF/ds) and, with with_d,
 * t->d[0] (d2F/ds2); the ellipsoid (and the fixed shape's B) also fill f2,
 * f3 and their derivatives from the table. */
static void level_bending(const vf_model *m, double s, int with_d, point_terms *t) {
  switch (m->par.level) {
  case VF_MODEL_QS_HARMONIC:
    t->v[0] = 0.0; /* harmonic F is constant on the circle (Eq. (5)) */
    t->d[0] = 0.0;
    break;
  case VF_MODEL_QS_CUBIC:
    vf__qs_cubic_energy(m->am, m->delta_s, s, NULL, &t->v[0], with_d ? &t->d[0] : NULL);
    break;
  default:
    vf_shape_table_eval_fast(m->table, s, m->par.f3 == VF_F3_FULL, t->v,
                             with_d ? t->d : NULL);
  }
}

static int point_eval(const vf_model *m, const double y[2], int with_d,
                      point_terms *t) {
  if (!in_domain(m, y)) return VF_EDOM;
  double am = m->am;
  t->s = y[0];
  level_bending(m, t->s, with_d, t);
  t->alpha = am - t->s * t->s;
  t->c = (am + t->alpha) / (2.0 * am * am);
  t->s2t = sin(2.0 * y[1]);
  t->c2t = cos(2.0 * y[1]);
  if (is_qs(m)) {
    /* Eq. (4): h / r = A1 / alpha */
    t->b.b1 = 0.0;
    t->b.b2 = m->A1 / t->alpha;
    t->b.D = 1.0;
    t->b.B = t->b.b2;
  } else if (m->par.level == VF_MODEL_FIXED_SHAPE) {
    t->b = b_of(m, am - m->s0 * m->s0, m->f2_0, m->f3_0);
  } else {
    t->b = b_of(m, t->alpha, t->v[1], t->v[2]);
  }
  if (!(t->b.D > 0) || !(t->alpha > 0)) return VF_EDOM;
  t->E = m->A0 / m->par.vstar * 0.5 * t->v[0] +
         m->par.shear * m->A1 * t->s * t->s2t;
  return VF_SUCCESS;
}

/* ds/dt of the fixed-shape level: relaxation to s0 at the rest rate. */
static double fixed_ds(const vf_model *m, double s) {
  return -m->A0 * m->relax_per_A0 * (s - m->s0);
}

int vf_model_rhs(const vf_model *m, const double y[2], double dydt[2]) {
  point_terms t;
  if (!m || !dydt || point_eval(m, y, 0, &t) != VF_SUCCESS) return VF_EDOM;
  dydt[0] = m->par.level == VF_MODEL_FIXED_SHAPE ? fixed_ds(m, t.s) : -t.c * t.E;
  dydt[1] = 0.5 * m->par.shear * (-1.0 + t.b.B * t.c2t);
  return VF_SUCCESS;
}

/* dB/ds at fixed parameters (chain rule through alpha = am - s^2, f2, f3). */
static double dB_ds(const vf_model *m, double s, double alpha, const b_parts *b,
                    double f2, double f3, double df2, double df3) {
  double a2 = alpha * alpha, one_p = 1.0 + a2, one_m = 1.0 - a2;
  double db1 = 2.0 * one_m / (one_p * one_p);
  double db2 = -one_m * (1.0 + 6.0 * a2 + a2 * a2) / (2.0 * a2 * one_p * one_p);
  double dD = df2 * (m->par.eta_in - 1.0) + m->par.eta_mb * (df2 * f3 + f2 * df3);
  return -2.0 * s * (db1 + db2 / b->D) - b->b2 * dD / (b->D * b->D);
}

/* dB_L/ds of the level at the point t. */
static double level_dB_ds(const vf_model *m, const point_terms *t) {
  if (is_qs(m)) return 2.0 * t->s * t->b.B / t->alpha; /* d(A1/alpha)/ds */
  if (m->par.level == VF_MODEL_FIXED_SHAPE) return 0.0;
  return dB_ds(m, t->s, t->alpha, &t->b, t->v[1], t->v[2], t->d[1], t->d[2]);
}

int vf_model_jac(const vf_model *m, const double y[2], double J[4]) {
  point_terms t;
  if (!m || !J || point_eval(m, y, 1, &t) != VF_SUCCESS) return VF_EDOM;
  double s = t.s, g = m->par.shear, am = m->am, dc = -s / (am * am);
  if (m->par.level == VF_MODEL_FIXED_SHAPE) {
    J[0] = -m->A0 * m->relax_per_A0;
    J[1] = 0.0;
  } else {
    J[0] = -dc * t.E -
           t.c * (m->A0 / m->par.vstar * 0.5 * t.d[0] + g * m->A1 * t.s2t);
    J[1] = -t.c * g * m->A1 * s * 2.0 * t.c2t;
  }
  J[2] = 0.5 * g * level_dB_ds(m, &t) * t.c2t;
  J[3] = -g * t.b.B * t.s2t;
  return VF_SUCCESS;
}

/* d(ds/dt)/d(viscosity) through A0, A1 ~ 1/den: -(d den/d visc)/den x ds/dt. */
static double ds_dvisc(const vf_model *m, const point_terms *t, double dden) {
  double ds = m->par.level == VF_MODEL_FIXED_SHAPE ? fixed_ds(m, t->s) : -t->c * t->E;
  return -dden / m->den * ds;
}

/* dB_L/d(viscosity): Keller-Skalak through D, or A1/alpha through den. */
static double dB_dvisc(const vf_model *m, const point_terms *t, vf_param_id which,
                       double dden) {
  if (is_qs(m)) return -dden / m->den * t->b.B;
  double f2 = m->par.level == VF_MODEL_FIXED_SHAPE ? m->f2_0 : t->v[1];
  double f3 = m->par.level == VF_MODEL_FIXED_SHAPE ? m->f3_0 : t->v[2];
  double dB_dD = -t->b.b2 / (t->b.D * t->b.D);
  return which == VF_PAR_ETA_IN ? dB_dD * f2 : dB_dD * f2 * f3;
}

/* Today's ellipsoid derivatives, kept as they were (bit for bit). */
static void dparam_ellipsoid(const vf_model *m, const point_terms *t,
                             vf_param_id which, double dfdp[2]) {
  double g = m->par.shear, dB_dD = -t->b.b2 / (t->b.D * t->b.D);
  switch (which) {
  case VF_PAR_SHEAR:
    dfdp[0] = -t->c * m->A1 * t->s * t->s2t;
    dfdp[1] = 0.5 * (-1.0 + t->b.B * t->c2t);
    break;
  case VF_PAR_ETA_IN:
    /* A0, A1 ~ 1/(32 + 23 eta_in): d/d eta_in of both is -23/(32+23 eta_in) x itself */
    dfdp[0] = 23.0 / (32.0 + 23.0 * m->par.eta_in) * t->c * t->E;
    dfdp[1] = 0.5 * g * dB_dD * t->v[1] * t->c2t;
    break;
  default: /* VF_PAR_ETA_MB */
    dfdp[0] = 0.0;
    dfdp[1] = 0.5 * g * dB_dD * t->v[1] * t->v[2] * t->c2t;
    break;
  }
}

int vf_model_dparam(const vf_model *m, const double y[2], vf_param_id which,
                    double dfdp[2]) {
  point_terms t;
  if (!m || !dfdp || !in_domain(m, y)) return VF_EDOM;
  if (which != VF_PAR_SHEAR && which != VF_PAR_ETA_IN && which != VF_PAR_ETA_MB)
    return VF_EINVAL;
  if (point_eval(m, y, 0, &t) != VF_SUCCESS) return VF_EDOM;
  if (m->par.level == VF_MODEL_ELLIPSOID && m->par.friction == VF_FRICTION_KS) {
    dparam_ellipsoid(m, &t, which, dfdp);
    return VF_SUCCESS;
  }
  double g = m->par.shear;
  if (which == VF_PAR_SHEAR) {
    dfdp[0] = m->par.level == VF_MODEL_FIXED_SHAPE ? 0.0 : -t.c * m->A1 * t.s * t.s2t;
    dfdp[1] = 0.5 * (-1.0 + t.b.B * t.c2t);
    return VF_SUCCESS;
  }
  /* d den / d visc: 23 for eta_in; 16 for eta_mb with the qs-mb friction */
  double dden = which == VF_PAR_ETA_IN ? 23.0
                : m->par.friction == VF_FRICTION_QS_MB ? 16.0 : 0.0;
  dfdp[0] = ds_dvisc(m, &t, dden);
  dfdp[1] = 0.5 * g * dB_dvisc(m, &t, which, dden) * t.c2t;
  return VF_SUCCESS;
}

int vf_model_rhs_alpha(const vf_model *m, double alpha, double theta,
                       double *dalpha_dt, double *dtheta_dt) {
  if (!m || !dalpha_dt || !dtheta_dt || !isfinite(alpha) || !isfinite(theta) ||
      !(alpha > 0) || alpha > m->am)
    return VF_EDOM;
  double am = m->am, s = sqrt(am - alpha), g = m->par.shear;
  if (m->par.level != VF_MODEL_ELLIPSOID) {
    /* d alpha/dt = -2 s ds/dt; at s = 0 both vanish (P = 0) */
    double y[2] = {s, theta}, f[2];
    if (s >= m->smax || vf_model_rhs(m, y, f) != VF_SUCCESS) return VF_EDOM;
    *dalpha_dt = -2.0 * s * f[0];
    *dtheta_dt = f[1];
    return VF_SUCCESS;
  }
  double v[3];
  vf_shape_table_eval_fast(m->table, s, m->par.f3 == VF_F3_FULL, v, NULL);
  b_parts b = b_of(m, alpha, v[1], v[2]);
  if (!(b.D > 0)) return VF_EDOM;
  double P = s * s * (am + alpha) / (am * am);
  double PdF = -s * (am + alpha) * v[0] / (2.0 * am * am); /* P F', finite at am */
  *dalpha_dt = -(m->A0 / m->par.vstar) * PdF + P * g * m->A1 * sin(2.0 * theta);
  *dtheta_dt = 0.5 * g * (-1.0 + b.B * cos(2.0 * theta));
  return VF_SUCCESS;
}

double vf_model_B(const vf_model *m, double alpha) {
  if (!m || !isfinite(alpha) || alpha < 0 || alpha > m->am) return NAN;
  if (alpha == 0) return INFINITY; /* B ~ 1/alpha (docs/model.md section 4) */
  if (is_qs(m)) return m->A1 / alpha; /* Eq. (4) */
  double v[3];
  vf_shape_table_eval_fast(m->table, sqrt(m->am - alpha), m->par.f3 == VF_F3_FULL, v, NULL);
  return b_of(m, alpha, v[1], v[2]).B;
}

int vf_model_noise(const vf_model *m, const double y[2], double g[2]) {
  if (!m || !g || !in_domain(m, y)) return VF_EDOM;
  double am = m->am, alpha = am - y[0] * y[0];
  /* g_alpha = sqrt(2 kT A0 P / V*), P = s^2 (am + alpha)/am^2; mapped by
   * ds = -d alpha/(2s) this is sqrt(2 kT A0/V*) sqrt(am + alpha)/(2 am) in
   * magnitude (the sign is immaterial for symmetric dW). */
  g[0] = sqrt(2.0 * m->par.kT * m->A0 / m->par.vstar) * sqrt(am + alpha) / (2.0 * am);
  if (m->par.level == VF_MODEL_FIXED_SHAPE) g[0] = 0.0; /* the shape is frozen */
  g[1] = sqrt(m->par.kT / (4.0 * VF_PI_M)); /* docs/model.md section 5 */
  return VF_SUCCESS;
}

void vf_model_coefficients(const vf_model *m, double *A0, double *A1) {
  *A0 = m->A0;
  *A1 = m->A1;
}

/* ---- model levels ------------------------------------------------------- */

vf_model_level vf_model_level_of(const vf_model *m) { return m->par.level; }

double vf_model_level_s_max(const vf_shape_table *t, const vf_params *p) {
  if (!t || !p || !vf_model_level_name(p->level)) return NAN;
  if (p->level == VF_MODEL_QS_HARMONIC || p->level == VF_MODEL_QS_CUBIC)
    return sqrt(vf__qs_alpha_max(p->vstar));
  return vf_shape_table_s_max(t);
}

const char *vf_model_level_name(vf_model_level level) {
  switch (level) {
  case VF_MODEL_ELLIPSOID: return "ellipsoid";
  case VF_MODEL_QS_HARMONIC: return "qs-harmonic";
  case VF_MODEL_QS_CUBIC: return "qs-cubic";
  case VF_MODEL_FIXED_SHAPE: return "fixed-shape";
  }
  return NULL;
}

double vf_model_bending_ds(const vf_model *m, double s) {
  point_terms t;
  if (is_qs(m)) {
    level_bending(m, s, 0, &t);
    return t.v[0];
  }
  vf_shape_table_eval_fast(m->table, s, 0, t.v, NULL); /* F_s: either reading */
  return t.v[0];
}

double vf_model_alpha_rest(const vf_model *m) {
  switch (m->par.level) {
  case VF_MODEL_QS_HARMONIC: return NAN;
  case VF_MODEL_QS_CUBIC: return m->am * 0.86602540378443865; /* cos(pi/6) */
  case VF_MODEL_FIXED_SHAPE: return m->am - m->s0 * m->s0;
  default: return vf_shape_table_alpha_prolate(m->table);
  }
}

int vf_model_first_integral(const vf_model *m, double alpha, double theta,
                            double *I) {
  if (!m || !I || m->par.level != VF_MODEL_QS_HARMONIC) return VF_EINVAL;
  double am = m->am;
  if (!(alpha > 0 && alpha < am) || !isfinite(theta)) return VF_EDOM;
  /* docs/model_levels.md, the harmonic first integral */
  *I = (am * am - m->A1 * alpha * cos(2.0 * theta)) / sqrt(am * am - alpha * alpha);
  return VF_SUCCESS;
}

/* Keller-Skalak inversion of B = b1 + b2/D for the viscosity (docs/model.md 4). */
static int ks_visc_for_B(const vf_model *m, double alpha, double f2, double f3,
                         double B, vf_param_id which, double *visc) {
  b_parts b = b_of(m, alpha, f2, f3);
  if (!(B > b.b1)) return VF_EDOM;
  double D = b.b2 / (B - b.b1);
  *visc = which == VF_PAR_ETA_IN ? 1.0 + (D - 1.0 - f2 * f3 * m->par.eta_mb) / f2
                                 : (D - 1.0 - f2 * (m->par.eta_in - 1.0)) / (f2 * f3);
  return isfinite(*visc) ? VF_SUCCESS : VF_EDOM;
}

int vf_model_visc_for_B(const vf_model *m, double s, double B,
                        vf_param_id which, double *visc) {
  if (!m || !visc || (which != VF_PAR_ETA_IN && which != VF_PAR_ETA_MB)) return VF_EINVAL;
  if (!isfinite(s) || !(fabs(s) < m->smax) || !isfinite(B)) return VF_EDOM;
  double alpha = m->am - s * s;
  if (is_qs(m)) {
    /* B = A1/alpha = 30 / (den alpha): den = 30 / (B alpha) */
    double den = 30.0 / (B * alpha), mb = m->par.friction == VF_FRICTION_QS_MB;
    if (which == VF_PAR_ETA_MB && !mb) return VF_EDOM;
    *visc = which == VF_PAR_ETA_IN
                ? (den - 32.0 - (mb ? 16.0 * m->par.eta_mb : 0.0)) / 23.0
                : (den - 32.0 - 23.0 * m->par.eta_in) / 16.0;
    return isfinite(*visc) ? VF_SUCCESS : VF_EDOM;
  }
  if (m->par.level == VF_MODEL_FIXED_SHAPE)
    return ks_visc_for_B(m, m->am - m->s0 * m->s0, m->f2_0, m->f3_0, B, which, visc);
  double v[3];
  vf_shape_table_eval_fast(m->table, s, m->par.f3 == VF_F3_FULL, v, NULL);
  return ks_visc_for_B(m, alpha, v[1], v[2], B, which, visc);
}

int vf_model_qs_scaled(const vf_model *m, double *Lambda, double *S) {
  if (!m || !Lambda || !S || !(m->par.shear > 0)) return VF_EINVAL;
  double am = vf__qs_alpha_max(m->par.vstar);
  *Lambda = am / m->A1;
  /* docs/model_levels.md: S = K_bend / shear, K_bend = 1.2 C3 A1 sqrt(Delta_S) / V* */
  *S = 0.6 * VF_QS_K * VF_QS_C3 * m->delta_s / (m->par.vstar * *Lambda * m->par.shear);
  return VF_SUCCESS;
}
