/* cycles_end.c -- the end of a cycle branch at alpha_D -> 0 (vesflow/
 * cycles.h): the connection parameter extrapolated from the branch and
 * located by vesflow/tsconnect.h at the end's viscosities. */
#include <math.h>
#include <string.h>

#include "vesflow/status.h"

#include "cycles_internal.h"

/* Near the connection min alpha_D ~ c |p - p*|^(1/nu) (cycles.h), so
 * y = alpha_min^nu is linear in p: least-squares line p = p* + b y through
 * the last law_points rows of branch b, p* its value at y = 0 (NaN if
 * undetermined).  p is fitted against y, not y against p: close to the
 * connection the rows' p differ by less than their discretisation error
 * while y still falls by decades. */
static double extrapolate_pstar(const vf_cycles *w, size_t b, double nu) {
  const vf_cycles_branch *br = &w->branches[b];
  size_t n = br->nrows < (size_t)w->par.law_points ? br->nrows : (size_t)w->par.law_points;
  if (n < 3) return NAN;
  const vf_cycles_row *r = &w->rows[br->first_row + br->nrows - n];
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; i++) {
    double x = pow(fmax(r[i].alpha_min, 0.0), nu), y = r[i].param;
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  double den = n * sxx - sx * sx;
  if (!(fabs(den) > 0)) return NAN;
  double slope = (n * sxy - sx * sy) / den;
  return (sy - slope * sx) / n;
}

/* The model at the varied parameter's value (the others as in base). */
static int model_at(vf_cycles *w, double value) {
  vf_params q = w->base;
  if (w->vary == VF_PAR_SHEAR) q.shear = value;
  else if (w->vary == VF_PAR_ETA_IN) q.eta_in = value;
  else q.eta_mb = value;
  return vf_model_set_params(w->model, &q);
}

int vf__cyc_connection(vf_cycles *w, size_t b, vf_cycles_special *sp) {
  const vf_cycles_row *r = &w->rows[w->nrows - 1];
  int st = model_at(w, r->param);
  vf_tsc_local loc;
  if (st == VF_SUCCESS) st = vf_tsc_local_expansion(w->model, &loc);
  if (st != VF_SUCCESS) return st;
  sp->p_star = extrapolate_pstar(w, b, loc.nu);
  if (!(w->par.connection_bracket > 0)) return VF_SUCCESS;
  /* the connection in shear where the branch puts it: at p* if that is a
   * valid parameter, else at the end row */
  if (!(isfinite(sp->p_star) && model_at(w, sp->p_star) == VF_SUCCESS) &&
      (st = model_at(w, r->param)) != VF_SUCCESS)
    return st;
  vf_tsc_workspace *tw = vf_tsc_alloc(w->model, NULL, &st);
  if (!tw) return st;
  double shear = vf_model_params(w->model)->shear, f = 1 + w->par.connection_bracket;
  vf_tsc_locate_result res;
  char msg[160];
  st = vf_tsc_locate(tw, shear / f, shear * f, 0.0, &res, msg, sizeof msg);
  if (st == VF_SUCCESS) sp->shear_conn = res.shear;
  vf_tsc_free(tw);
  return st;
}
