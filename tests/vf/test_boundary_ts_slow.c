/* test_boundary_ts_slow.c -- the saddle-node part of the tank-treading
 * boundary leads to tumbling at small shear and to swinging at larger shear
 * (the paper's "linear stability analysis" paragraph): with
 * classify_outside (vesflow/boundary.h) the attractor just outside every
 * saddle-node boundary point is found by direct integration and the change
 * (TS point) is located along the fold curve.  Independent check: the
 * tumbling-to-swinging line of classify.h (vf_tsline: bisection in shear at
 * FIXED viscosity, from its own initial condition) at the TS point's
 * viscosity (where its class was read, just outside the fold) gives the
 * same shear.  V* = 0.78, (eta_mb*, shear) at
 * eta_in* = 1 (the plane of the paper's Fig. 1b / Fig. 2). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/boundary.h"
#include "vesflow/classify.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_shape_table *table = vf_shape_table_alloc(0.78, NULL, &st);
  if (!check_true(&t, table != NULL, "table V* = 0.78")) return check_done(&t);
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.classify_outside = 1;
  vf_bd_workspace *w =
      vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_MB, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(&t, st == VF_SUCCESS, "boundary with outside classification");
  const vf_bd_special *ts = NULL;
  int nts = 0;
  for (size_t k = 0; w && k < vf_bd_nspecial(w); k++)
    if (vf_bd_get_special(w, k)->type == VF_BD_SP_TS) {
      ts = vf_bd_get_special(w, k);
      nts++;
    }
  check_true(&t, nts == 1,
             "one tumbling/swinging change on the saddle-node "
             "boundary (%d)",
             nts);
  if (!ts) {
    vf_bd_free(w);
    vf_shape_table_free(table);
    return check_done(&t);
  }
  printf("  TS at eta_mb* = %.8f, shear = %.6f\n", ts->visc, ts->shear);

  /* every classified boundary fold point: tumbling below, swinging above */
  int nbelow = 0, nabove = 0, bad = 0;
  const vf_bd_curve *cv = vf_bd_get_curve(w, (size_t)ts->curve);
  for (size_t i = 0; i < cv->npoints; i++) {
    const vf_bd_point *q = vf_bd_get_point(w, (size_t)ts->curve, i);
    if (!q->boundary || q->outside < 0) continue;
    if (q->shear < ts->shear) {
      nbelow++;
      bad += q->outside != VF_ATTR_TUMBLING;
    } else {
      nabove++;
      bad += q->outside != VF_ATTR_SWINGING_RESET &&
             q->outside != VF_ATTR_SWINGING_SMOOTH;
    }
  }
  check_true(&t, nbelow >= 5 && nabove >= 3 && bad == 0,
             "outside: tumbling at all %d points below, swinging at all %d "
             "above (%d wrong)",
             nbelow, nabove, bad);

  /* independent: vf_tsline at the TS point's viscosity (recorded where its
   * class was read, just outside the fold) */
  vf_model *m = vf_model_alloc(table, &p, &st);
  double vout = ts->visc;
  vf_model_set_param(m, VF_PAR_ETA_MB, vout);
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, &st);
  vf_tsline_params tp;
  vf_tsline_params_default(&tp);
  tp.rel_tol = 1e-4;
  vf_tsline_result res;
  char msg[256] = "";
  st = vf_tsline(cw, 0.8 * ts->shear, 1.25 * ts->shear, &tp, &res, msg,
                 sizeof msg);
  check_true(&t, st == VF_SUCCESS,
             "vf_tsline at eta_mb* = %.6f brackets the "
             "line (%s)",
             vout, msg);
  if (st == VF_SUCCESS) {
    printf("  vf_tsline: shear %.6f (kind above: %s)\n", res.shear,
           vf_attractor_name(res.kind_hi));
    /* TS is located to ts_tol in ln shear along the fold curve, whose
     * outside viscosity varies by |d visc_fold| over that step */
    check_close(&t, ts->shear, res.shear, 3e-3, 0.0,
                "TS shear = tumbling-to-swinging line of vf_tsline");
  }
  vf_classify_free(cw);
  vf_model_free(m);
  vf_bd_free(w);
  vf_shape_table_free(table);
  return check_done(&t);
}
