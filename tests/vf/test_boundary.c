/* test_boundary.c -- the tank-treading boundary by two-parameter
 * continuation (vesflow/boundary.h), checked against methods that share
 * nothing with the continuation:
 *  - every checked boundary point agrees to 1e-8 with the viscosity at which,
 *    at the same shear, the all-fixed-points finder (fixed_points.h) changes
 *    its number of fixed points (fold) or the stability of the fixed point
 *    (Hopf), located by bisection on those discrete changes;
 *  - BT points have det J = tr J = 0; crossings agree with both bisections;
 *  - just inside the region, direct integration (classify.h) from near the
 *    stable fixed point ends tank-treading; just outside, from the same
 *    place, it does not;
 *  - the structure of the paper's "linear stability analysis" paragraph:
 *    saddle-node boundary at small shear, Hopf at large shear, the switch
 *    between them, and the window of two coexisting stable fixed points;
 *  - nothing non-finite is stored; bad input is refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "vesflow/boundary.h"
#include "vesflow/classify.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

typedef struct {
  vf_model *m;
  vf_fp_workspace *fpw;
  vf_param_id vid;
} brute;

/* l1 and a are values where they are defined and NAN elsewhere
 * (boundary.h): a on every fold point, l1 on Hopf points with det J > 0
 * clear of BT (det J above a margin; between 0 and the margin either). */
static int coefficients_ok(const vf_bd_point *q) {
  if (q->kind == VF_BD_FOLD) return isfinite(q->a) && isnan(q->l1);
  if (!isnan(q->a)) return 0;
  if (q->det > 1e-6 * (1.0 + fabs(q->det))) return isfinite(q->l1) != 0;
  return q->det > 0 || isnan(q->l1);
}

static void brute_set(brute *b, double v, double shear) {
  vf_model_set_param(b->m, b->vid, v);
  vf_model_set_param(b->m, VF_PAR_SHEAR, shear);
}

static size_t brute_count(brute *b, double v, double shear,
                          vf_fixed_point *fp) {
  size_t n = 0;
  brute_set(b, v, shear);
  if (vf_fp_find(b->fpw, b->m, fp, VF_FP_MAX_POINTS, &n)) return 999;
  return n;
}

/* Stability of the fixed point nearest (s, theta) at (v, shear), from the
 * finder: 1 stable, 0 unstable, -1 none found near. */
static int brute_stable_near(brute *b, double v, double shear, double s,
                             double th) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = brute_count(b, v, shear, fp);
  if (n == 999) return -1;
  double best = 1e-2;
  int st = -1;
  for (size_t k = 0; k < n; k++) {
    double d = hypot(fp[k].s - s, fp[k].theta - th);
    if (d < best) {
      best = d;
      st = fp[k].stable;
    }
  }
  return st;
}

/* Fold: bisect in viscosity on the count change inside [v - h, v + h].
 * Returns NAN if the count does not change across the bracket. */
static double brute_fold(brute *b, double v, double shear, double h) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  double lo = v - h, hi = v + h;
  size_t nlo = brute_count(b, lo, shear, fp),
         nhi = brute_count(b, hi, shear, fp);
  if (nlo == nhi) return NAN;
  while (hi - lo > 1e-13 * fmax(1.0, v)) {
    double mid = 0.5 * (lo + hi);
    if (brute_count(b, mid, shear, fp) == nlo)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* Hopf: bisect on the stability of the fixed point near (s, theta). */
static double brute_hopf(brute *b, double v, double shear, double s, double th,
                         double h) {
  double lo = v - h, hi = v + h;
  int slo = brute_stable_near(b, lo, shear, s, th);
  int shi = brute_stable_near(b, hi, shear, s, th);
  if (slo < 0 || shi < 0 || slo == shi) return NAN;
  while (hi - lo > 1e-13 * fmax(1.0, v)) {
    double mid = 0.5 * (lo + hi);
    int sm = brute_stable_near(b, mid, shear, s, th);
    /* the finder can fail in a window ~1e-11 wide right next to a fold of
     * ANOTHER pair of fixed points (at a crossing: vf_fp_find VF_ESTEP);
     * the bracket, which holds the stability change, is then the answer
     * if it is already far below the 1e-8 the tests ask for */
    if (sm < 0)
      return hi - lo <= 1e-10 * fmax(1.0, v) ? 0.5 * (lo + hi) : NAN;
    if (sm == slo)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static double brute_point(brute *b, const vf_bd_point *p) {
  return p->kind == VF_BD_FOLD
             ? brute_fold(b, p->visc, p->shear, 1e-4)
             : brute_hopf(b, p->visc, p->shear, p->s, p->theta, 1e-4);
}

/* Direct integration from near the stable fixed point on one side:
 * returns the attractor kind reached from (alpha, theta) at (v, shear). */
static int attractor_at(vf_classify_workspace *cw, brute *b, double v,
                        double shear, double alpha, double theta) {
  brute_set(b, v, shear);
  vf_attractor a;
  int st = vf_classify(cw, alpha, theta, &a);
  if (st != VF_SUCCESS) return -1;
  return a.kind;
}

/* The side (sign of dv) on which the point's bifurcating fixed point is
 * stable, with that stable fixed point. */
static int stable_side(brute *b, const vf_bd_point *p, double dv,
                       vf_fixed_point *stable_fp) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    size_t n = brute_count(b, p->visc + sgn * dv, p->shear, fp);
    for (size_t k = 0; k < n && n != 999; k++)
      if (fp[k].stable &&
          hypot(fp[k].s - p->s, fp[k].theta - p->theta) < 0.05) {
        *stable_fp = fp[k];
        return sgn;
      }
  }
  return 0;
}

static void check_plane(check_tally *t, const vf_shape_table *table,
                        double vstar, vf_bd_plane plane, double fixed,
                        int dynamics) {
  const char *pn = plane == VF_BD_PLANE_ETA_IN ? "eta-in" : "eta-mb";
  vf_params p;
  vf_params_default(&p);
  p.vstar = vstar;
  if (plane == VF_BD_PLANE_ETA_IN)
    p.eta_mb = fixed;
  else
    p.eta_in = fixed;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  int st;
  char msg[256];
  vf_bd_workspace *w = vf_bd_alloc(table, &p, plane, &bp, &st, msg, sizeof msg);
  if (!check_true(t, w != NULL, "V*=%g %s: workspace allocated (%s)", vstar, pn,
                  w ? "" : msg))
    return;
  st = vf_bd_run(w);
  check_true(t, st == VF_SUCCESS, "V*=%g %s: vf_bd_run succeeds (%s)", vstar,
             pn, vf_bd_message(w));
  size_t nc = vf_bd_ncurves(w);
  check_true(t, nc >= 2,
             "V*=%g %s: at least one fold and one Hopf curve "
             "(%zu curves)",
             vstar, pn, nc);

  brute b;
  b.vid = vf_bd_visc_param(plane);
  b.m = vf_model_alloc(table, &p, &st);
  b.fpw = vf_fp_alloc(NULL);

  int failed_ends = 0, nonfinite = 0, nfold = 0, nhopf = 0;
  double worst = 0;
  int nchecked = 0, nbrute_missing = 0;
  int low_is_fold = 0, high_is_hopf = 0, nbistable = 0;
  double low_shear = INFINITY, high_shear = 0;
  for (size_t c = 0; c < nc; c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(w, c);
    for (int e = 0; e < 2; e++)
      if (cv->stop[e] == VF_BD_STOP_FAILED) failed_ends++;
    if (cv->kind == VF_BD_FOLD)
      nfold++;
    else
      nhopf++;
    for (size_t i = 0; i < cv->npoints; i++) {
      const vf_bd_point *q = vf_bd_get_point(w, c, i);
      double vals[] = {q->visc,      q->shear,     q->alpha,     q->theta,
                       q->s,         q->trace,     q->det,       q->eig_re[0],
                       q->eig_re[1], q->eig_im[0], q->eig_im[1]};
      for (size_t k = 0; k < sizeof vals / sizeof vals[0]; k++)
        if (!isfinite(vals[k])) nonfinite++;
      if (!coefficients_ok(q)) nonfinite++;
      if (q->bistable_edge) nbistable++;
      if (!q->boundary) continue;
      if (q->shear < low_shear) {
        low_shear = q->shear;
        low_is_fold =
            q->kind == VF_BD_FOLD && q->label == VF_BD_LABEL_SN_THETA0;
      }
      if (q->shear > high_shear) {
        high_shear = q->shear;
        high_is_hopf = q->kind == VF_BD_HOPF;
      }
      /* every 7th boundary point against the brute-force bisection */
      if (i % 7 != 3) continue;
      double vb = brute_point(&b, q);
      if (!isfinite(vb)) {
        nbrute_missing++;
        continue;
      }
      nchecked++;
      worst = fmax(worst, fabs(vb - q->visc));
    }
  }
  check_true(t, failed_ends == 0 && vf_bd_nseed_failures(w) == 0,
             "V*=%g %s: no curve end failed, every seed corrected", vstar, pn);
  check_true(t, nonfinite == 0, "V*=%g %s: every stored value finite", vstar,
             pn);
  check_true(t, nfold >= 1 && nhopf >= 1, "V*=%g %s: %d fold, %d Hopf curves",
             vstar, pn, nfold, nhopf);
  check_true(t, nchecked >= 10 && nbrute_missing == 0,
             "V*=%g %s: %d boundary points bracketed by the finder (%d not)",
             vstar, pn, nchecked, nbrute_missing);
  check_le(t, worst, 1e-8,
           "V*=%g %s: boundary viscosity = brute-force "
           "bisection of fixed-point count / stability",
           vstar, pn);
  check_true(t, low_is_fold && low_shear == bp.shear_lo,
             "V*=%g %s: boundary at shear %g is a saddle-node at theta ~ 0",
             vstar, pn, bp.shear_lo);
  check_true(t, high_is_hopf && high_shear == bp.shear_hi,
             "V*=%g %s: boundary at shear %g is a Hopf bifurcation", vstar, pn,
             bp.shear_hi);
  check_true(t, nbistable > 0,
             "V*=%g %s: bistable window (two stable fixed "
             "points) found: %d edge points",
             vstar, pn, nbistable);

  /* special points */
  int nbt = 0, ncusp = 0, nswitch = 0;
  double bt_res = 0, cross_err = 0;
  int ncross_checked = 0;
  for (size_t k = 0; k < vf_bd_nspecial(w); k++) {
    const vf_bd_special *s = vf_bd_get_special(w, k);
    if (s->type == VF_BD_SP_BT) {
      nbt++;
      double J[4], y[2] = {vf_model_s_of_alpha(b.m, s->alpha), s->theta};
      brute_set(&b, s->visc, s->shear);
      vf_model_jac(b.m, y, J);
      double jn = fabs(J[0]) + fabs(J[1]) + fabs(J[2]) + fabs(J[3]);
      bt_res = fmax(bt_res, fabs(J[0] + J[3]) / jn);
      bt_res = fmax(bt_res, fabs(J[0] * J[3] - J[1] * J[2]) / (jn * jn));
    }
    if (s->type == VF_BD_SP_CUSP) ncusp++;
    if (s->type == VF_BD_SP_CROSS && s->boundary_switch) {
      nswitch++;
      const vf_bd_curve *c1 = vf_bd_get_curve(w, (size_t)s->curve);
      const vf_bd_curve *c2 = vf_bd_get_curve(w, (size_t)s->curve2);
      vf_bd_point p1 = {0}, p2 = {0};
      p1.kind = c1->kind;
      p1.visc = s->visc;
      p1.shear = s->shear;
      p1.s = vf_model_s_of_alpha(b.m, s->alpha);
      p1.theta = s->theta;
      p2 = p1;
      p2.kind = c2->kind;
      p2.s = vf_model_s_of_alpha(b.m, s->alpha2);
      p2.theta = s->theta2;
      double v1 = brute_point(&b, &p1), v2 = brute_point(&b, &p2);
      if (!(isfinite(v1) && isfinite(v2)))
        printf("  crossing at visc %.10g shear %.10g: brute fold/Hopf %g %g\n",
               s->visc, s->shear, v1, v2);
      if (isfinite(v1) && isfinite(v2)) {
        ncross_checked++;
        cross_err =
            fmax(cross_err, fmax(fabs(v1 - s->visc), fabs(v2 - s->visc)));
      }
    }
  }
  check_true(t, nbt >= 1, "V*=%g %s: Bogdanov-Takens point located (%d)", vstar,
             pn, nbt);
  check_le(t, bt_res, 1e-8, "V*=%g %s: at BT |tr J|/|J| and |det J|/|J|^2",
           vstar, pn);
  check_true(t, ncusp >= 1, "V*=%g %s: cusp located (%d)", vstar, pn, ncusp);
  check_true(t, nswitch >= 1 && ncross_checked == nswitch,
             "V*=%g %s: boundary switch from fold to Hopf curve at a "
             "crossing (%d), bracketed on both curves",
             vstar, pn, nswitch);
  check_le(t, cross_err, 1e-8,
           "V*=%g %s: crossing viscosity = brute-force "
           "fold and Hopf bisections at its shear",
           vstar, pn);

  /* the same curves from independent seeds: the all-fixed-points finder
   * scanned in viscosity instead of the closed-form manifold */
  {
    vf_bd_params fp_par = bp;
    fp_par.seed_method = VF_BD_SEED_FINDER;
    vf_bd_workspace *w2 =
        vf_bd_alloc(table, &p, plane, &fp_par, &st, msg, sizeof msg);
    int st2 = w2 ? vf_bd_run(w2) : VF_EFAILED;
    int nmatch = 0, nsp2 = 0;
    double worst_sp = 0;
    for (size_t k = 0; w2 && k < vf_bd_nspecial(w2); k++) {
      const vf_bd_special *a = vf_bd_get_special(w2, k);
      if (a->type == VF_BD_SP_END) continue;
      nsp2++;
      double best = INFINITY;
      for (size_t j = 0; j < vf_bd_nspecial(w); j++) {
        const vf_bd_special *b2 = vf_bd_get_special(w, j);
        if (b2->type != a->type) continue;
        double d =
            fmax(fabs(a->visc - b2->visc), fabs(log(a->shear / b2->shear)));
        if (d < best) best = d;
      }
      if (best < 1e-6) {
        nmatch++;
        worst_sp = fmax(worst_sp, best);
      }
    }
    check_true(t, st2 == VF_SUCCESS && nsp2 >= 3 && nmatch == nsp2,
               "V*=%g %s: finder-seeded run finds the same BT/cusp/crossing "
               "points (%d of %d matched)",
               vstar, pn, nmatch, nsp2);
    check_le(t, worst_sp, 1e-9,
             "V*=%g %s: special points of the two seed "
             "methods agree (max |d visc|, |d ln shear|)",
             vstar, pn);
    vf_bd_free(w2);
  }

  if (dynamics) {
    vf_classify_workspace *cw = vf_classify_alloc(b.m, NULL, &st);
    int tested = 0, inside_ok = 0, outside_ok = 0;
    for (size_t c = 0; c < nc; c++) {
      const vf_bd_curve *cv = vf_bd_get_curve(w, c);
      /* one boundary point per curve kind, in the middle of its segment */
      size_t nb = 0, best = 0, seen = 0;
      for (size_t i = 0; i < cv->npoints; i++)
        nb += vf_bd_get_point(w, c, i)->boundary;
      if (nb == 0) continue;
      for (size_t i = 0; i < cv->npoints; i++)
        if (vf_bd_get_point(w, c, i)->boundary && seen++ == nb / 2) best = i;
      const vf_bd_point *q = vf_bd_get_point(w, c, best);
      double dv = q->kind == VF_BD_FOLD ? 1e-3 : 1e-2;
      vf_fixed_point sfp;
      int side = stable_side(&b, q, dv, &sfp);
      if (side == 0) continue;
      tested++;
      double th0 = sfp.theta + 0.02, al0 = sfp.alpha - 0.005;
      int kin = attractor_at(cw, &b, q->visc + side * dv, q->shear, al0, th0);
      int kout = attractor_at(cw, &b, q->visc - side * dv, q->shear, al0, th0);
      if (kin == VF_ATTR_TANK_TREADING) inside_ok++;
      if (kout > VF_ATTR_TANK_TREADING) outside_ok++;
      printf("  curve %zu (%s) at shear %.4g visc %.6g: inside -> %s, "
             "outside -> %s\n",
             c, cv->kind == VF_BD_FOLD ? "fold" : "Hopf", q->shear, q->visc,
             vf_attractor_name(kin), vf_attractor_name(kout));
    }
    check_true(t, tested >= 2, "V*=%g %s: dynamics tested on %d curves", vstar,
               pn, tested);
    check_true(t, inside_ok == tested,
               "V*=%g %s: just inside -> "
               "tank-treading by direct integration (%d/%d)",
               vstar, pn, inside_ok, tested);
    check_true(t, outside_ok == tested,
               "V*=%g %s: just outside -> not "
               "tank-treading (%d/%d)",
               vstar, pn, outside_ok, tested);
    vf_classify_free(cw);
  }
  vf_fp_free(b.fpw);
  vf_model_free(b.m);
  vf_bd_free(w);
}

static void check_bad_input(check_tally *t, const vf_shape_table *table) {
  vf_params p;
  vf_params_default(&p);
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  int st = 0;
  char msg[256];
  vf_bd_workspace *w;
  bp.shear_lo = -0.3;
  w = vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, msg, sizeof msg);
  check_true(t, w == NULL && st == VF_EINVAL,
             "negative shear range refused "
             "(%s)",
             msg);
  vf_bd_params_default(&bp);
  bp.visc_hi = bp.visc_lo;
  w = vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, msg, sizeof msg);
  check_true(t, w == NULL && st == VF_EINVAL,
             "empty viscosity range refused "
             "(%s)",
             msg);
  vf_bd_params_default(&bp);
  bp.visc_hi = NAN;
  w = vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, msg, sizeof msg);
  check_true(t, w == NULL && st == VF_EINVAL, "NaN range refused");
  w = vf_bd_alloc(table, &p, (vf_bd_plane)7, NULL, &st, msg, sizeof msg);
  check_true(t, w == NULL && st == VF_EINVAL, "unknown plane refused");
  w = vf_bd_alloc(NULL, &p, VF_BD_PLANE_ETA_IN, NULL, &st, msg, sizeof msg);
  check_true(t, w == NULL && st == VF_EINVAL, "NULL table refused");
}

/* The high-shear end: with the shear range extended to 1e6 the fold curve
 * near alpha_max runs to within 1e-4 of alpha_max (s -> 0 in the regular
 * coordinate) and every curve still ends on the box edge. */
static void check_high_shear(check_tally *t, const vf_shape_table *table) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.shear_hi = 1e6;
  int st;
  vf_bd_workspace *w =
      vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_MB, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(t, st == VF_SUCCESS, "shear to 1e6: run succeeds");
  double amax = vf_shape_table_alpha_max(table), closest = INFINITY;
  int bad_end = 0, nonfinite = 0, negative_s = 0;
  for (size_t c = 0; w && c < vf_bd_ncurves(w); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(w, c);
    bad_end += cv->stop[0] != VF_BD_STOP_BOX;
    bad_end += cv->stop[1] != VF_BD_STOP_BOX;
    for (size_t i = 0; i < cv->npoints; i++) {
      const vf_bd_point *q = vf_bd_get_point(w, c, i);
      if (!isfinite(q->alpha) || !isfinite(q->theta) || !isfinite(q->trace) ||
          !isfinite(q->det) || !coefficients_ok(q))
        nonfinite++;
      if (q->s < 0) negative_s++;
      closest = fmin(closest, amax - q->alpha);
    }
  }
  check_true(t, bad_end == 0 && nonfinite == 0 && negative_s == 0,
             "shear to 1e6: every curve ends on the box, all values finite, "
             "s >= 0");
  check_le(t, closest, 1e-4,
           "shear to 1e6: a fold curve reaches alpha_max "
           "(alpha_max - alpha_D)");
  vf_bd_free(w);
}

/* A continuation that cannot proceed (every step rejected: the tangent may
 * turn by at most 1e-7 rad, and the step may not shrink below 1e-3) is
 * reported per curve with its reason; the points computed up to there are
 * kept and finite.  A seed that cannot even be corrected onto its curve is
 * counted (vf_bd_nseed_failures). */
static void check_failure_report(check_tally *t, const vf_shape_table *table) {
  vf_params p;
  vf_params_default(&p);
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.visc_lo = 1.0;
  bp.curve.max_angle = 1e-7;
  bp.curve.hmin = 1e-3;
  int st;
  vf_bd_workspace *w =
      vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  int failed = 0, with_reason = 0, nonfinite = 0;
  for (size_t c = 0; w && c < vf_bd_ncurves(w); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(w, c);
    for (int e = 0; e < 2; e++)
      if (cv->stop[e] == VF_BD_STOP_FAILED) {
        failed++;
        with_reason += cv->message[e][0] != 0;
      }
    for (size_t i = 0; i < cv->npoints; i++) {
      const vf_bd_point *q = vf_bd_get_point(w, c, i);
      if (!isfinite(q->visc) || !isfinite(q->shear) || !isfinite(q->alpha))
        nonfinite++;
    }
  }
  size_t nseeds = w ? vf_bd_nseeds(w) : 0;
  printf("  forced failure: run status %d, %zu seeds, %zu curves, %d failed "
         "ends\n",
         st, nseeds, w ? vf_bd_ncurves(w) : 0, failed);
  check_true(
      t, st == VF_SUCCESS && nseeds > 0 && w && vf_bd_nseed_failures(w) == 0,
      "forced failure: the run itself completes, seeds corrected");
  check_true(t, failed > 0 && with_reason == failed && nonfinite == 0,
             "forced failure: %d failed curve ends, each with a reason, "
             "points finite",
             failed);
  vf_bd_free(w);
  /* a corrector limited to one iteration at an unreachable tolerance:
   * no seed can be corrected, and that is counted, not hidden */
  vf_bd_params_default(&bp);
  bp.visc_lo = 1.0;
  bp.curve.newton_maxit = 1;
  bp.curve.tol_res = 1e-30;
  bp.curve.tol_step = 1e-30;
  w = vf_bd_alloc(table, &p, VF_BD_PLANE_ETA_IN, &bp, &st, NULL, 0);
  st = w ? vf_bd_run(w) : VF_EFAILED;
  check_true(t,
             w && vf_bd_ncurves(w) == 0 && vf_bd_nseed_failures(w) > 0 &&
                 vf_bd_nseed_failures(w) == vf_bd_nseeds(w),
             "seeds that cannot be corrected are counted (%zu of %zu)",
             w ? vf_bd_nseed_failures(w) : 0, w ? vf_bd_nseeds(w) : 0);
  vf_bd_free(w);
}

/* The command line: exit 2 for bad input (nothing written), 0 and finite
 * tables for a good run.  Needs VESFLOW_BIN (set by CTest). */
static int run_cmd(const char *bin, const char *args) {
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "%s boundary %s >/dev/null 2>&1", bin, args);
  int r = system(cmd);
  return WIFEXITED(r) ? WEXITSTATUS(r) : -1;
}

static void check_cli(check_tally *t) {
  const char *bin = getenv("VESFLOW_BIN");
  if (!bin) {
    printf("  (VESFLOW_BIN not set: command-line checks skipped)\n");
    return;
  }
  check_true(t, run_cmd(bin, "--vstar 1.5") == 2, "cli: --vstar 1.5 -> exit 2");
  check_true(t, run_cmd(bin, "--vstar 0.9 --shear-range 5:1") == 2,
             "cli: --shear-range 5:1 -> exit 2");
  check_true(t, run_cmd(bin, "--vstar 0.9 --visc-range a:b") == 2,
             "cli: --visc-range a:b -> exit 2");
  check_true(t,
             run_cmd(bin, "--vstar 0.9 --plane eta-in:shear --eta-in 3") == 2,
             "cli: --eta-in in the eta-in plane -> exit 2");
  check_true(t, run_cmd(bin, "--vstar 0.9 --plane foo") == 2,
             "cli: unknown plane -> exit 2");
  check_true(t, run_cmd(bin, "--vstar 0.9 -o /nonexistent-dir/x") == 2,
             "cli: unwritable prefix -> exit 2");
  char prefix[] = "/tmp/test_boundary_cli_XXXXXX";
  int fd = mkstemp(prefix);
  if (fd >= 0) close(fd);
  char args[256], path[300];
  snprintf(args, sizeof args, "--vstar 0.95 --plane eta-mb:shear -o %s",
           prefix);
  check_true(t, run_cmd(bin, args) == 0,
             "cli: V* = 0.95 eta-mb plane -> exit 0");
  int rows = 0, nonfinite = 0;
  for (int k = 0; k < 2; k++) {
    snprintf(path, sizeof path, "%s_%s.tsv", prefix, k ? "special" : "curves");
    FILE *fp = fopen(path, "r");
    char line[4096];
    while (fp && fgets(line, sizeof line, fp)) {
      if (line[0] == '#') continue;
      rows++;
      for (char *q = line; *q; q++) *q = (char)(*q | 0x20);
      if (strstr(line, "nan") || strstr(line, "inf")) nonfinite++;
    }
    if (fp) fclose(fp);
    remove(path);
  }
  remove(prefix);
  check_true(t, rows > 100 && nonfinite == 0,
             "cli: %d rows written, %d with "
             "nan/inf",
             rows, nonfinite);
}

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_shape_table *t78 = vf_shape_table_alloc(0.78, NULL, &st);
  check_true(&t, t78 != NULL, "shape table V* = 0.78");
  if (!t78) return check_done(&t);
  check_plane(&t, t78, 0.78, VF_BD_PLANE_ETA_IN, 0.0, 1);
  check_plane(&t, t78, 0.78, VF_BD_PLANE_ETA_MB, 1.0, 1);
  check_bad_input(&t, t78);
  check_high_shear(&t, t78);
  check_failure_report(&t, t78);
  check_cli(&t);
  vf_shape_table_free(t78);
  vf_shape_table *t90 = vf_shape_table_alloc(0.9, NULL, &st);
  if (t90) check_plane(&t, t90, 0.9, VF_BD_PLANE_ETA_IN, 0.0, 0);
  vf_shape_table_free(t90);
  return check_done(&t);
}
