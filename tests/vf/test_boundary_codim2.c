/* test_boundary_codim2.c -- the codim-2 points of vesflow/boundary.h must
 * be those of the engine's own curves on the model's unmodified problem:
 *   vesflow/boundary.h: cont/cont_codim2.h curves on the boundary's problem
 *     (ln shear, the field divided by the shear, continued through
 *     visc = 0; src/boundary_problem.c), started from the closed-form
 *     manifold seeds, with edge and seed-line location on top;
 *   here: cont/cont_codim2.h directly on vesflow/problem.h with LINEAR
 *     shear and the unscaled field, started from a regular boundary point.
 * The two defining systems differ (scaling and parametrisation of f and of
 * the test functions), so agreement to 1e-10 checks the wrapper.  (Before
 * boundary.h moved onto the engine, this compared it with boundary.h's own
 * defining systems (f, det J), (f, tr J); the results/boundary_* tables of
 * both versions agree: BT, cusp and crossings to < 3e-14 in the parameters.)
 * V* = 0.78 and 0.9, plane (eta_in*, shear) at eta_mb* = 0. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_status.h"
#include "vesflow/boundary.h"
#include "vesflow/problem.h"
#include "vesflow/status.h"

/* The point of curve c nearest shear g (a regular point on a boundary
 * segment, to start the engine's curve from). */
static const vf_bd_point *point_near(const vf_bd_workspace *w, size_t c,
                                     double g) {
  const vf_bd_point *best = NULL;
  double d = INFINITY;
  for (size_t i = 0; i < vf_bd_get_curve(w, c)->npoints; i++) {
    const vf_bd_point *q = vf_bd_get_point(w, c, i);
    if (!q->boundary) continue;
    double e = fabs(log(q->shear / g));
    if (e < d) {
      d = e;
      best = q;
    }
  }
  return best;
}

static const vf_bd_special *special_of(const vf_bd_workspace *w, int type) {
  for (size_t k = 0; k < vf_bd_nspecial(w); k++)
    if (vf_bd_get_special(w, k)->type == type) return vf_bd_get_special(w, k);
  return NULL;
}

/* Run the engine's curve of `kind` from q (eta_in increasing initially for
 * dir = +1, decreasing for -1) and
 * compare its located point with label `label` to `ref`. */
static void compare(check_tally *t, const vf_problem *pr, int kind,
                    const vf_bd_point *q, int dir, int label,
                    const vf_bd_special *ref, double vstar, const char *what) {
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.curve.max_points = 400;
  cont_curve2 *W = cont_curve2_alloc(vf_problem_cont(pr), kind, VF_PAR_ETA_IN,
                                     VF_PAR_SHEAR, &par);
  if (!check_true(t, W != NULL, "V*=%g: engine %s curve allocated", vstar,
                  kind == CONT_CURVE2_FOLD ? "fold" : "Hopf"))
    return;
  cont_curve2_set_box(W, 2, 1.0, 10.0);  /* p[ip1] = eta_in */
  cont_curve2_set_box(W, 3, 0.1, 100.0); /* p[ip2] = shear */
  double x[2] = {q->s, q->theta}, p[VF_PROBLEM_NP];
  p[VF_PAR_SHEAR] = q->shear;
  p[VF_PAR_ETA_IN] = q->visc;
  p[VF_PAR_ETA_MB] = 0.0;
  int st = cont_curve2_run(W, x, p, NULL, dir);
  int found = 0;
  double dv = INFINITY, dg = INFINITY;
  for (int k = 0; k < cont_curve2_nspecial(W); k++) {
    cont_curve2_record sp;
    cont_curve2_special(W, k, &sp);
    if (sp.label != label || sp.status != CONT_SUCCESS) continue;
    double e1 = fabs(sp.p1 - ref->visc), e2 = fabs(sp.p2 / ref->shear - 1.0);
    if (fmax(e1, e2) < fmax(dv, dg)) {
      dv = e1;
      dg = e2;
      found = 1;
    }
  }
  check_true(t, found,
             "V*=%g: engine %s curve locates the %s (run status "
             "%s, %d points)",
             vstar, kind == CONT_CURVE2_FOLD ? "fold" : "Hopf", what,
             cont_strerror(st), cont_curve2_npoints(W));
  if (found) {
    check_le(t, dv, 1e-10, "V*=%g: %s eta_in*: boundary.h %.10f vs engine",
             vstar, what, ref->visc);
    check_le(t, dg, 1e-10,
             "V*=%g: %s shear (relative): boundary.h %.10f vs "
             "engine",
             vstar, what, ref->shear);
  }
  cont_curve2_free(W);
}

static void run(check_tally *t, double vstar, double g_fold, double g_hopf) {
  int st;
  vf_shape_table *table = vf_shape_table_alloc(vstar, NULL, &st);
  if (!check_true(t, table != NULL, "V*=%g: table", vstar)) return;
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  p.eta_mb = 0.0;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.visc_lo = 1.0;
  vf_bd_workspace *w =
      vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(t, st == VF_SUCCESS, "V*=%g: boundary computed", vstar);
  const vf_bd_special *bt = w ? special_of(w, VF_BD_SP_BT) : NULL;
  const vf_bd_special *cp = w ? special_of(w, VF_BD_SP_CUSP) : NULL;
  check_true(t, bt && cp, "V*=%g: boundary.h found BT and cusp", vstar);
  vf_problem *pr = vf_problem_alloc(table, &p, NULL, &st);
  if (bt && cp && pr) {
    size_t cf = (size_t)bt->curve, ch = (size_t)bt->curve2;
    const vf_bd_point *qf = point_near(w, cf, g_fold);
    const vf_bd_point *qh = point_near(w, ch, g_hopf);
    if (check_true(t, qf && qh, "V*=%g: start points on both curves", vstar)) {
      compare(t, pr, CONT_CURVE2_FOLD, qf, +1, CONT_CD2_BT, bt, vstar, "BT");
      compare(t, pr, CONT_CURVE2_FOLD, qf, +1, CONT_CD2_CUSP, cp, vstar,
              "cusp");
      /* the Hopf curve from large shear runs down to the BT point */
      compare(t, pr, CONT_CURVE2_HOPF, qh, -1, CONT_CD2_BT, bt, vstar,
              "BT (from the Hopf side)");
    }
  }
  vf_problem_free(pr);
  vf_bd_free(w);
  vf_shape_table_free(table);
}

int main(void) {
  check_tally t = {0, 0};
  run(&t, 0.78, 1.0, 6.0);
  run(&t, 0.9, 0.3, 2.0);
  return check_done(&t);
}
