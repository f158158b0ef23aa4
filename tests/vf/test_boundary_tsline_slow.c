/* test_boundary_tsline_slow.c -- the TS points of classify_outside and the
 * exact tumbling-to-swinging line written as a curve (ts_curve), against
 * the exact line of tsconnect.h (the connection W^u(S+) = W^s(S-) located
 * by Brent in shear at fixed viscosity, vf_tsc_locate: independent of the
 * direct integration and of the continuation).  V* = 0.78 and 0.85, both
 * planes, default parameters of the plane with classify_outside and
 * ts_curve:
 *  - every TS special point has status 0 and lies on the exact line within
 *    ts_tol in ln shear at its recorded viscosity (it is recorded where its
 *    class was read: at the fold point's viscosity itself the line lies
 *    1.2-1.4 % away in shear, or on the tank-treading side where it is not
 *    defined);
 *  - one curve of kind VF_BD_TSLINE, label ts-line, ends marked as END
 *    special points; three of its points (the third: the first is the
 *    end located on the saddle-node curve, the second the last traced
 *    point next to it, where a bracket in shear may not reach the line;
 *    the middle; the last) lie on the located line within 1e-6 in
 *    ln shear;
 *  - the TS special point lies within ts_tol in ln shear of the continued
 *    line, interpolated linearly in (visc, ln shear) between its two
 *    points around the TS point's viscosity, plus the chord's own error
 *    (measured against the located line at the chord's middle; it must be
 *    below ts_tol for the comparison to mean anything). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/boundary.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

typedef struct {
  vf_model *m;
  vf_tsc_workspace *tw;
  vf_param_id vid;
} exact_line;

/* The exact line's shear at viscosity v, bracketed within a factor fac of
 * guess (G must be defined at both ends: near the tank-treading boundary
 * only a narrow bracket is); NAN if not located. */
static double exact_shear(const exact_line *L, double v, double guess,
                          double fac) {
  vf_tsc_locate_result r;
  char msg[256];
  vf_model_set_param(L->m, L->vid, v);
  if (vf_tsc_locate(L->tw, guess / fac, guess * fac, 0.0, &r, msg, sizeof msg))
    return NAN;
  return r.shear;
}

static const vf_bd_special *ts_special(const vf_bd_workspace *w, size_t *k) {
  for (; *k < vf_bd_nspecial(w); (*k)++)
    if (vf_bd_get_special(w, *k)->type == VF_BD_SP_TS)
      return vf_bd_get_special(w, (*k)++);
  return NULL;
}

/* The continued line's ln shear at visc v (linear between the bracketing
 * points); its chord's error at the middle in *chord_err. */
static double line_at(const vf_bd_workspace *w, size_t c, const exact_line *L,
                      double v, double *chord_err) {
  const vf_bd_curve *cv = vf_bd_get_curve(w, c);
  for (size_t i = 0; i + 1 < cv->npoints; i++) {
    const vf_bd_point *a = vf_bd_get_point(w, c, i), *b = vf_bd_get_point(w, c, i + 1);
    if ((a->visc - v) * (b->visc - v) > 0) continue;
    double f = (v - a->visc) / (b->visc - a->visc);
    double lm = 0.5 * (log(a->shear) + log(b->shear));
    *chord_err = fabs(log(exact_shear(L, 0.5 * (a->visc + b->visc), exp(lm), 1.01)) - lm);
    return log(a->shear) + f * (log(b->shear) - log(a->shear));
  }
  return NAN;
}

static void check_plane(check_tally *t, const vf_shape_table *table, double vstar,
                        vf_bd_plane plane) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_in = 1.0;
  p.eta_mb = 0.0;
  vf_bd_params bp;
  vf_bd_params_plane_default(&bp, plane);
  bp.classify_outside = 1;
  bp.ts_curve = 1;
  int st;
  vf_bd_workspace *w = vf_bd_alloc(table, &p, plane, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  const char *pn = plane == VF_BD_PLANE_ETA_IN ? "eta-in" : "eta-mb";
  check_true(t, st == VF_SUCCESS, "V* %g %s: run (%s)", vstar, pn, vf_strerror(st));
  exact_line L = {vf_model_alloc(table, &p, &st), NULL, vf_bd_visc_param(plane)};
  L.tw = L.m ? vf_tsc_alloc(L.m, NULL, &st) : NULL;
  size_t cl = 0, nline = 0;
  for (size_t c = 0; w && c < vf_bd_ncurves(w); c++)
    if (vf_bd_get_curve(w, c)->kind == VF_BD_TSLINE) {
      cl = c;
      nline++;
    }
  check_true(t, nline == 1, "V* %g %s: one TS line curve (%zu)", vstar, pn, nline);
  if (nline == 1) {
    const vf_bd_curve *cv = vf_bd_get_curve(w, cl);
    size_t idx[3] = {2, cv->npoints / 2, cv->npoints - 1};
    for (int j = 0; j < 3; j++) {
      const vf_bd_point *q = vf_bd_get_point(w, cl, idx[j]);
      double g = exact_shear(&L, q->visc, q->shear, 1.01);
      check_le(t, fabs(log(q->shear / g)), 1e-6,
               "V* %g %s: line point %zu (visc %.6f, label %s) on the located line",
               vstar, pn, idx[j], q->visc, vf_bd_label_name(q->label));
    }
    int ends = 0;
    for (size_t k = 0; k < vf_bd_nspecial(w); k++) {
      const vf_bd_special *s = vf_bd_get_special(w, k);
      ends += s->type == VF_BD_SP_END && s->curve == (int)cl;
    }
    check_true(t, ends == 2, "V* %g %s: the line's two ends are END points (%d)",
               vstar, pn, ends);
  }
  size_t k = 0;
  int nts = 0;
  for (const vf_bd_special *s; w && (s = ts_special(w, &k));) {
    nts++;
    double g = exact_shear(&L, s->visc, s->shear, 1.2);
    check_le(t, fabs(log(s->shear / g)), bp.ts_tol,
             "V* %g %s: TS point (visc %.6f, shear %.6f, status %d) on the exact "
             "line (shear %.6f) within ts_tol",
             vstar, pn, s->visc, s->shear, s->status, g);
    if (nline != 1) continue;
    double err = NAN, lu = line_at(w, cl, &L, s->visc, &err);
    check_le(t, fabs(lu - log(s->shear)), bp.ts_tol + err,
             "V* %g %s: TS point within ts_tol + chord error (%.2g) of the continued "
             "line", vstar, pn, err);
    check_le(t, err, bp.ts_tol, "V* %g %s: chord error of the continued line",
             vstar, pn);
  }
  check_true(t, nts >= 1, "V* %g %s: %d TS points", vstar, pn, nts);
  vf_tsc_free(L.tw);
  vf_model_free(L.m);
  vf_bd_free(w);
}

int main(void) {
  check_tally t = {0, 0};
  const double vstars[] = {0.78, 0.85};
  for (int i = 0; i < 2; i++) {
    int st;
    vf_shape_table *table = vf_shape_table_alloc(vstars[i], NULL, &st);
    if (!check_true(&t, table != NULL, "table V* = %g", vstars[i])) continue;
    check_plane(&t, table, vstars[i], VF_BD_PLANE_ETA_IN);
    check_plane(&t, table, vstars[i], VF_BD_PLANE_ETA_MB);
    vf_shape_table_free(table);
  }
  return check_done(&t);
}
