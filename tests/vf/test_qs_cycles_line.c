/* test_qs_cycles_line.c -- the tumbling-to-swinging line of the qs-cubic
 * level as an event curve (vesflow/qs_cycles.h, docs/model_levels.md).
 *
 * - the event located at one Lambda gives the same S at V* 0.9 and 0.95
 *   (the level's bifurcation set does not depend on V* in (Lambda, S));
 * - points of the two-parameter event curve, traced both ways from the
 *   located orbit, equal one-parameter locates in shear at their eta_in*
 *   (the engine's two modes agree), and one of them mapped to V* 0.95 is
 *   on the line there too;
 * - along the curve S falls monotonically as Lambda grows. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/qs_cycles.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

typedef struct {
  vf_shape_table *tab;
  vf_model *m; /* for (Lambda, S) of a point */
  vf_qsc *w;
} level;

static int level_alloc(level *lv, double vstar, const vf_qsc_params *par) {
  int st;
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar, p.level = VF_MODEL_QS_CUBIC;
  lv->tab = vf_shape_table_alloc(vstar, NULL, &st);
  lv->m = lv->tab ? vf_model_alloc(lv->tab, &p, &st) : NULL;
  lv->w = lv->tab ? vf_qsc_alloc(lv->tab, &p, par, &st) : NULL;
  return lv->m && lv->w ? 0 : 1;
}

static void level_free(level *lv) {
  vf_qsc_free(lv->w);
  vf_model_free(lv->m);
  vf_shape_table_free(lv->tab);
}

static void scaled(level *lv, double eta, double shear, double *L, double *S) {
  vf_model_set_param(lv->m, VF_PAR_ETA_IN, eta);
  vf_model_set_param(lv->m, VF_PAR_SHEAR, shear);
  vf_model_qs_scaled(lv->m, L, S);
}

/* S of the event at Lambda on level lv, bracketed in S by [S_swing, S_tumble]. */
static int locate_S(level *lv, double Lambda, double S_tumble, double S_swing, double *S) {
  double eta, sh_from, sh_to, sh, L;
  if (vf_qsc_from_scaled(lv->w, Lambda, S_tumble, &eta, &sh_from) ||
      vf_qsc_from_scaled(lv->w, Lambda, S_swing, &eta, &sh_to))
    return 1;
  double z0[2] = {0.3, -0.3};
  if (vf_qsc_locate(lv->w, eta, sh_from, sh_to, z0, &sh)) return 1;
  scaled(lv, eta, sh, &L, S);
  return fabs(L - Lambda) > 1e-12 * Lambda;
}

int main(void) {
  check_tally t = {0, 0};
  vf_qsc_params par;
  vf_qsc_params_default(&par);
  par.branch.curve.hmax = 0.2;
  par.branch.curve.max_points = 30;
  level a, b;
  if (level_alloc(&a, 0.9, &par) || level_alloc(&b, 0.95, &par))
    return check_true(&t, 0, "workspaces"), check_done(&t);
  double Lambda = 1.3851, Sa = NAN, Sb = NAN;
  int sa = locate_S(&a, Lambda, 0.3457, 0.2113, &Sa), sb = locate_S(&b, Lambda, 0.3457, 0.2113, &Sb);
  check_true(&t, sa == 0 && sb == 0, "event located at Lambda %g at V* 0.9 and 0.95", Lambda);
  check_close(&t, Sb, Sa, 1e-9, 0, "Lambda %g: S of the line at V* 0.95 = at V* 0.9", Lambda);
  /* locate left the located orbit in the workspace: trace from it */
  double eb[2] = {1.0, 10.0}, sbx[2] = {1e-3, 100.0};
  for (int dir = -1; dir <= 1; dir += 2) {
    double S0;
    locate_S(&a, Lambda, 0.3457, 0.2113, &S0);
    int st = vf_qsc_line_set(a.w, dir, eb, sbx);
    if (!st) st = vf_qsc_line_run(a.w);
    size_t n = vf_qsc_line_nrows(a.w);
    check_true(&t, st == VF_SUCCESS && n == 30, "line traced, eta_in* %s: %zu rows (%s)",
               dir < 0 ? "decreasing" : "increasing", n, vf_qsc_line_stop(a.w));
    int mono = 1;
    double Lp = NAN, Sp = NAN;
    for (size_t i = 0; i < n; i++) {
      double e, sh, L, S;
      vf_qsc_line_row(a.w, i, &e, &sh, NULL);
      scaled(&a, e, sh, &L, &S);
      if (i > 0 && (L - Lp) * (S - Sp) >= 0.0) mono = 0;
      Lp = L, Sp = S;
    }
    check_true(&t, mono, "S strictly decreasing in Lambda along the line (last (%.6f, %.6f))", Lp, Sp);
    double e, sh, sh1, L, S;
    vf_qsc_line_row(a.w, n - 1, &e, &sh, NULL);
    double z0[2] = {0.3, -0.3};
    /* the curve's end point by the one-parameter mode from 10 % below */
    int s1 = vf_qsc_locate(a.w, e, 0.9 * sh, 1.1 * sh, z0, &sh1);
    check_true(&t, s1 == 0, "eta_in* %.6f: one-parameter locate", e);
    check_close(&t, sh1, sh, 1e-9, 0, "eta_in* %.6f: event-curve shear = one-parameter shear", e);
    scaled(&a, e, sh, &L, &S);
    double Sv;
    int s2 = locate_S(&b, L, 1.1 * S, 0.9 * S, &Sv);
    check_true(&t, s2 == 0, "V* 0.95 at Lambda %.6f: located", L);
    check_close(&t, Sv, S, 1e-9, 0, "Lambda %.6f: S at V* 0.95 = the V* 0.9 curve's", L);
  }
  level_free(&a);
  level_free(&b);
  return check_done(&t);
}
