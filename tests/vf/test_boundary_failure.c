/* test_boundary_failure.c -- the engine's failure record carried into the
 * boundary results (vesflow/boundary.h "Failures", vesflow/status.h
 * vf_failure), the one engine -> model status mapping, the library's
 * point -> special point index, and the plane defaults.
 *
 *  - status mapping: every engine status maps to its model namesake,
 *    CONT_ERECOVER (a callback refused the point) to VF_EDOM, the rest to
 *    VF_EFAILED;
 *  - a forced failure: V* 0.78, (eta_in*, shear) at eta_mb* = 0 with the
 *    tracer's smallest step hmin = 0.015 (h0 0.02, hmax 0.08): a step that
 *    must be halved twice cannot be taken, the engine stops with CONT_ESTEP.
 *    The record of every failed end: VF_ESTEP, CONT_ESTEP, stop reason
 *    CONT_CURVE_FAILED ("FAILED"), the failed attempt's step in
 *    [hmin, 2 hmax], its residual finite, and the last good point equal to
 *    the curve's point at that end; ends that did not fail have status 0,
 *    no point.  The curve's status field is the record's status (not a
 *    collapsed VF_EFAILED);
 *  - vf_bd_point.special: the index of the last special point (not a
 *    crossing or an end) whose (curve, point) is that point, else -1,
 *    recomputed here from the special-point list;
 *  - vf_bd_params_plane_default: visc_lo 1 in the eta_in plane, 0 in the
 *    eta_mb plane, and vf_bd_alloc(p = NULL) uses it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "cont/cont_curve.h"
#include "cont/cont_status.h"
#include "vesflow/boundary.h"
#include "vesflow/status.h"

static void check_mapping(check_tally *t) {
  const int cont[] = {CONT_SUCCESS,  CONT_CONTINUE, CONT_EINVAL,
                      CONT_ENOMEM,   CONT_EMAXITER, CONT_ESTEP,
                      CONT_ESING,    CONT_ECALLBACK, CONT_ERECOVER,
                      CONT_ELAPACK,  CONT_EARPACK,  CONT_ESPARSE,
                      CONT_EIO,      CONT_EFAILED,  CONT_ENAN};
  const int vf[] = {VF_SUCCESS,  VF_CONTINUE, VF_EINVAL,    VF_ENOMEM,
                    VF_EMAXITER, VF_ESTEP,    VF_ESING,     VF_ECALLBACK,
                    VF_EDOM,     VF_EFAILED,  VF_EFAILED,   VF_EFAILED,
                    VF_EIO,      VF_EFAILED,  VF_EFAILED};
  int bad = 0;
  for (size_t i = 0; i < sizeof cont / sizeof cont[0]; i++)
    if (vf_status_from_cont(cont[i]) != vf[i]) {
      printf("  cont %d -> %d, want %d\n", cont[i],
             vf_status_from_cont(cont[i]), vf[i]);
      bad++;
    }
  check_true(t, bad == 0, "vf_status_from_cont: 15 engine statuses (%d wrong)",
             bad);
}

/* The record of end e of curve c (failed: the engine's ESTEP). */
static int check_end(check_tally *t, const vf_bd_workspace *w, size_t c,
                     int e, double hmin, double hmax) {
  const vf_bd_curve *cv = vf_bd_get_curve(w, c);
  const vf_failure *f = vf_bd_curve_failure(w, c, e);
  const vf_bd_point *p = vf_bd_get_point(w, c, e ? cv->npoints - 1 : 0);
  if (cv->stop[e] != VF_BD_STOP_FAILED) {
    check_true(t, f->status == VF_SUCCESS && !f->has_point &&
                      cv->status[e] == VF_SUCCESS,
               "curve %zu end %d (not failed): record empty", c, e);
    return 0;
  }
  check_true(t, f->status == VF_ESTEP && cv->status[e] == VF_ESTEP &&
                    f->cont_status == CONT_ESTEP,
             "curve %zu end %d: status %d (%s), curve status %d, engine %d",
             c, e, f->status, vf_strerror(f->status), cv->status[e],
             f->cont_status);
  check_true(t, f->stop_reason == CONT_CURVE_FAILED &&
                    strcmp(f->stop_name, "FAILED") == 0,
             "curve %zu end %d: stop reason %d '%s'", c, e, f->stop_reason,
             f->stop_name);
  check_true(t, f->step >= hmin && f->step <= 2.0 * hmax && isfinite(f->residual),
             "curve %zu end %d: step of the failed attempt %g in [%g, %g], "
             "residual %g",
             c, e, f->step, hmin, 2.0 * hmax, f->residual);
  check_true(t, f->has_point && f->param[0] == p->visc &&
                    f->param[1] == p->shear && f->alpha == p->alpha &&
                    f->theta == p->theta && f->s == p->s,
             "curve %zu end %d: last good point (%.10g, %.10g) = the curve's "
             "end point (%.10g, %.10g)",
             c, e, f->param[0], f->param[1], p->visc, p->shear);
  return 1;
}

static void check_special_index(check_tally *t, const vf_bd_workspace *w) {
  int bad = 0, marked = 0;
  for (size_t c = 0; c < vf_bd_ncurves(w); c++)
    for (size_t i = 0; i < vf_bd_get_curve(w, c)->npoints; i++) {
      int want = -1;
      for (size_t k = 0; k < vf_bd_nspecial(w); k++) {
        const vf_bd_special *s = vf_bd_get_special(w, k);
        if (s->type != VF_BD_SP_CROSS && s->type != VF_BD_SP_END &&
            s->curve == (int)c && s->point == (int)i)
          want = (int)k;
      }
      bad += vf_bd_get_point(w, c, i)->special != want;
      marked += want >= 0;
    }
  check_true(t, bad == 0 && marked > 0,
             "vf_bd_point.special: %d points marked, %d wrong", marked, bad);
}

int main(void) {
  check_tally t = {0, 0};
  check_mapping(&t);
  int st;
  vf_shape_table *table = vf_shape_table_alloc(0.78, NULL, &st);
  if (!check_true(&t, table != NULL, "table V* = 0.78")) return check_done(&t);
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  p.eta_mb = 0.0;

  vf_bd_params bp, bq;
  vf_bd_params_plane_default(&bp, VF_BD_PLANE_ETA_IN);
  vf_bd_params_plane_default(&bq, VF_BD_PLANE_ETA_MB);
  check_true(&t, bp.visc_lo == 1.0 && bq.visc_lo == 0.0 && bp.visc_hi == 10.0,
             "plane defaults: visc_lo %g (eta_in), %g (eta_mb)", bp.visc_lo,
             bq.visc_lo);
  vf_bd_workspace *w =
      vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, NULL, &st, NULL, 0);
  check_true(&t, w && vf_bd_get_params(w)->visc_lo == 1.0,
             "vf_bd_alloc(NULL params): the plane's visc_lo 1");
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(&t, st == VF_SUCCESS, "default run: %s", vf_strerror(st));
  if (w) check_special_index(&t, w);
  vf_bd_free(w);

  bp.curve.hmin = 0.015;
  w = vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(&t, st == VF_SUCCESS,
             "run with hmin 0.015: %s (a failing curve is not an error of "
             "the run)",
             vf_strerror(st));
  int nfailed = 0;
  for (size_t c = 0; w && c < vf_bd_ncurves(w); c++)
    for (int e = 0; e < 2; e++)
      nfailed += check_end(&t, w, c, e, bp.curve.hmin, bp.curve.hmax);
  check_true(&t, nfailed >= 1, "hmin 0.015: %d failed curve ends", nfailed);
  check_true(&t, w && vf_bd_curve_failure(w, vf_bd_ncurves(w), 0) == NULL &&
                     vf_bd_curve_failure(w, 0, 2) == NULL,
             "vf_bd_curve_failure out of range: NULL");
  vf_bd_free(w);
  vf_shape_table_free(table);
  return check_done(&t);
}
