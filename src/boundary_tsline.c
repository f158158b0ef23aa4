/* boundary_tsline.c -- layer 2 of the boundary module
 * (boundary_internal.h): the exact tumbling-to-swinging line
 * (vesflow/tsconnect.h, the connection W^u(S+) = W^s(S-) continued in the
 * plane) as a curve of the boundary results (vesflow/boundary.h, ts_curve),
 * so that one table holds the whole phase boundary of a plane. */
#include <stdio.h>
#include <string.h>

#include "boundary_internal.h"

void bd_tsline_params(const vf_bd_params *par, vf_param_id vid,
                      vf_tsc_curve_params *cp) {
  vf_tsc_curve_params_default(cp);
  cp->which = (int)vid;
  cp->visc_lo = par->visc_lo;
  cp->visc_hi = par->visc_hi;
  cp->shear_lo = par->shear_lo;
  cp->shear_hi = par->shear_hi;
  cp->alpha_reset = 0.0; /* the exact connection */
}

/* A point of the line: no fixed point of the tank-treading family lies on
 * it (the connection runs between the saddles at alpha_D = 0), so alpha_D
 * = 0, s = s_max, the fixed-point columns 0, l1 and a NAN (boundary.h). */
static void line_point(const bd_tsline *ts, const vf_tsc_point *q, int curve,
                       vf_bd_point *pt) {
  memset(pt, 0, sizeof *pt);
  pt->curve = curve;
  pt->kind = VF_BD_TSLINE;
  pt->label = VF_BD_LABEL_TSLINE;
  pt->n_other_stable = -1;
  pt->special = -1;
  pt->outside = -1;
  pt->visc = q->visc;
  pt->shear = q->shear;
  pt->s = ts->s_max;
  pt->l1 = pt->a = NAN; /* not defined: no fixed point */
}

/* How a half of the line ended (st: vf_tsc_curve_run's status). */
static void half_end(const bd_tsline *ts, int st, vf_bd_curve *cv, int e,
                     vf_failure *f) {
  int reason = vf_tsc_curve_stop(ts->curve);
  cv->status[e] = st;
  cv->stop[e] = st                                ? VF_BD_STOP_FAILED
                : reason == VF_TSC_STOP_BOX       ? VF_BD_STOP_BOX
                : reason == VF_TSC_STOP_UNDEFINED ? VF_BD_STOP_UNDEFINED
                                                  : VF_BD_STOP_MAXPTS;
  vf_failure_clear(f);
  if (!st) return;
  snprintf(cv->message[e], sizeof cv->message[e], "TS line: %s (%s)",
           vf_strerror(st), vf_tsc_stop_name(reason));
  vf_failure_set(f, st, cv->message[e]);
}

/* Append one half (reversed for the first, without its seed point for the
 * second); VF_ENOMEM if it does not fit. */
static int append_half(const bd_tsline *ts, bd_curves *cs, int half) {
  size_t n = vf_tsc_curve_npoints(ts->curve), c = cs->n;
  const vf_tsc_point *q = vf_tsc_curve_points(ts->curve);
  size_t from = half ? 1 : 0;
  if (n <= from) return VF_SUCCESS;
  if (cs->npts + (n - from) > cs->cap_pts) return VF_ENOMEM;
  for (size_t k = from; k < n; k++) {
    size_t i = half ? k : n - 1 - k;
    line_point(ts, &q[i], (int)c, &cs->pts[cs->npts]);
    cs->tags[cs->npts++] = TAG_REGULAR;
  }
  cs->v[c].npoints += n - from;
  return VF_SUCCESS;
}

int bd_add_tsline(const bd_tsline *ts, bd_curves *cs, vf_failure (*fail)[2],
                  char *msg, size_t msglen) {
  double v0, g0;
  int st = vf_tsc_seed(ts->tw, (int)ts->vid, ts->par->visc_lo,
                       ts->par->visc_hi, ts->par->shear_lo, ts->par->shear_hi,
                       BD_TS_SEED_VISC, BD_TS_SEED_SHEAR, 0.0, &v0, &g0);
  if (st == VF_EFAILED) return VF_SUCCESS; /* no line in the box */
  if (st) {
    snprintf(msg, msglen, "TS line seed: %s", vf_strerror(st));
    return st;
  }
  if (cs->n >= cs->cap) {
    snprintf(msg, msglen, "more than %zu curves", cs->cap);
    return VF_ENOMEM;
  }
  size_t c = cs->n;
  vf_bd_curve *cv = &cs->v[c];
  memset(cv, 0, sizeof *cv);
  cv->kind = VF_BD_TSLINE;
  cv->first = cs->npts;
  /* half 0 towards lower viscosity (reversed: the curve's first end), half
   * 1 towards higher */
  for (int half = 0; half < 2; half++) {
    int run = vf_tsc_curve_run(ts->curve, v0, g0, half ? 1 : -1);
    if (append_half(ts, cs, half)) {
      snprintf(msg, msglen, "point store full");
      return VF_ENOMEM;
    }
    half_end(ts, run, cv, half, &fail[c][half]);
  }
  if (cv->npoints == 0) return VF_SUCCESS;
  cs->n++;
  for (int e = 0; e < 2; e++)
    if (fail[c][e].status) {
      const vf_bd_point *p = bd_pt(cs, c, e ? cv->npoints - 1 : 0);
      vf_failure_set_point(&fail[c][e], p->visc, p->shear, p->alpha,
                           p->theta, p->s);
    }
  return VF_SUCCESS;
}
