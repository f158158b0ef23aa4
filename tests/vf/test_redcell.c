/* test_redcell.c -- the red-cell-like arc of the fixed-V* curve: the upper
 * root q_hi(p), its ends, the merge with the lower root at p_min, and the
 * Keller-Skalak Table 1 shapes (docs/model.md section 2, redcell.h). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/geometry.h"
#include "vesflow/redcell.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

/* V* of the oblate spheroid with axes (1, c, 1), c < 1, closed form
 * S = 2 pi (1 + (1 - e^2)/e atanh e), e^2 = 1 - c^2; V* = c / (S/4pi)^(3/2). */
static double oblate_vstar(double c) {
  double e = sqrt(1.0 - c * c);
  double area = 2.0 * PI * (1.0 + (1.0 - e * e) / e * atanh(e));
  return c / pow(area / (4.0 * PI), 1.5);
}

/* The c with oblate_vstar(c) = v by bisection (independent of the library). */
static double oblate_root(double v) {
  double lo = 1e-3, hi = 1.0 - 1e-12;
  for (int i = 0; i < 200 && hi - lo > 1e-17; i++) {
    double mid = 0.5 * (lo + hi);
    if (oblate_vstar(mid) < v) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void oblate_end(check_tally *t, double vstar) {
  vf_redcell_arc arc;
  int st = vf_redcell_arc_init(&arc, vstar);
  check_true(t, st == VF_SUCCESS, "V* %.4f: arc init (status %d)", vstar, st);
  check_close(t, arc.p_oblate, oblate_root(vstar), 1e-13, 0,
              "V* %.4f: a3 = a1 end p against the oblate-spheroid closed form", vstar);
  double ax[3];
  st = vf_redcell_arc_axes(&arc, arc.s_oblate, ax);
  check_close(t, ax[2], 1.0, 0, 1e-7, "V* %.4f: q at s_oblate = 1 (upper root)", vstar);
  check_close(t, ax[1], arc.p_oblate, 1e-14, 0, "V* %.4f: p at s_oblate", vstar);
  /* the lower root's oblate end (1, 1, q0) is the same body: q0 = p_oblate */
  double lo, hi;
  st = vf_family_q_roots(&arc.fam, 1.0, &lo, &hi);
  check_close(t, lo, arc.p_oblate, 1e-13, 0, "V* %.4f: q_lo(1) = p_oblate (same body turned)", vstar);
  st = vf_redcell_arc_axes(&arc, arc.s_prolate, ax);
  check_close(t, ax[2], ax[1], 1e-9, 0, "V* %.4f: prolate end a2 = a3", vstar);
  check_true(t, arc.s_oblate < 0 && arc.s_prolate > 0, "V* %.4f: s_oblate < 0 < s_prolate", vstar);
}

/* q_hi - q_lo = 2 sqrt(2 g_p dp / (-g_qq)) + O(dp) near p_min, with g the
 * log V* gradient at the fold (the square-root merge of the two roots). */
static void merge(check_tally *t, double vstar) {
  vf_family f;
  vf_family_init(&f, vstar, 1e-15, 200);
  double gp, gq, gqp, gqm, h = 1e-5 * f.q_fold, d;
  vf_vstar_log_grad(f.p_min, f.q_fold, &gp, &gq);
  vf_vstar_log_grad(f.p_min, f.q_fold + h, &d, &gqp);
  vf_vstar_log_grad(f.p_min, f.q_fold - h, &d, &gqm);
  double gqq = (gqp - gqm) / (2.0 * h);
  double lo, hi;
  int st = vf_family_q_roots(&f, f.p_min, &lo, &hi);
  check_true(t, st == VF_SUCCESS && lo == f.q_fold && hi == f.q_fold,
             "V* %.4f: both roots are q_fold at p_min", vstar);
  for (int k = 6; k <= 10; k += 2) {
    double dp = pow(10.0, -k) * f.p_min;
    st = vf_family_q_roots(&f, f.p_min + dp, &lo, &hi);
    double want = 2.0 * sqrt(2.0 * gp * dp / (-gqq));
    check_close(t, hi - lo, want, 2e-5, 0, /* O(dp) truncation, 1e-16/dp rounding */
                "V* %.4f: q_hi - q_lo at p_min (1 + 1e-%d): square-root merge", vstar, k);
    check_true(t, lo < f.q_fold && f.q_fold < hi, "V* %.4f: q_lo < q_fold < q_hi at 1e-%d", vstar, k);
  }
  check_true(t, vf_family_q_roots(&f, f.p_min * (1 - 1e-12), &lo, &hi) == VF_EDOM,
             "V* %.4f: p below p_min -> VF_EDOM", vstar);
  check_true(t, vf_family_dq_dp(f.p_min, f.q_fold, &d) == VF_EDOM || fabs(d) > 1e6,
             "V* %.4f: dq/dp unbounded at the fold", vstar);
}

/* dq_hi/dp against central differences of q_hi on both roots. */
static void derivative(check_tally *t, double vstar, double p) {
  vf_family f;
  vf_family_init(&f, vstar, 1e-15, 200);
  double h = 1e-5 * p, lo_p, hi_p, lo_m, hi_m, lo, hi, d_lo, d_hi;
  vf_family_q_roots(&f, p + h, &lo_p, &hi_p);
  vf_family_q_roots(&f, p - h, &lo_m, &hi_m);
  vf_family_q_roots(&f, p, &lo, &hi);
  vf_family_dq_dp(p, lo, &d_lo);
  vf_family_dq_dp(p, hi, &d_hi);
  check_close(t, d_hi, (hi_p - hi_m) / (2 * h), 1e-7, 0, "V* %.4f p %.4f: dq_hi/dp vs differences", vstar, p);
  check_close(t, d_lo, (lo_p - lo_m) / (2 * h), 1e-7, 0, "V* %.4f p %.4f: dq_lo/dp vs differences", vstar, p);
}

/* Keller & Skalak 1982 Table 1 (data/keller_skalak_1982_table1.tsv): the
 * arc at V* = 0.746^(3/2) ~ 0.6443, scaled to 95 um^3, from a3/a1 of each row. */
static void ks_table1(check_tally *t) {
  static const double rows[6][3] = {{4.296, 1.229, 4.296}, {4.872, 1.235, 3.770},
                                    {5.639, 1.258, 3.196}, {6.599, 1.319, 2.606},
                                    {7.366, 1.414, 2.178}, {7.942, 1.690, 1.690}};
  vf_redcell_arc arc;
  vf_redcell_arc_init(&arc, 0.6443);
  for (int i = 0; i < 6; i++) {
    double ax[3], q = rows[i][2] / rows[i][0];
    if (i == 0) q = 1.0;                    /* the a3 = a1 end */
    if (i == 5) q = arc.fam.p_prolate;      /* the a2 = a3 end */
    int st = vf_redcell_arc_axes_of_q(&arc, q, ax);
    st |= vf_redcell_scale_to_volume(ax, 95.0);
    check_true(t, st == VF_SUCCESS, "KS row %d: arc member (status %d)", i, st);
    for (int j = 0; j < 3; j++)
      check_close(t, ax[j], rows[i][j], 1e-3, 0, "KS row %d axis a%d (um, 95 um^3)", i,
                  j == 0 ? 1 : j == 1 ? 2 : 3);
  }
}

/* Every arc member (1, p, q) satisfies V* = vstar and is the transpose of a
 * lower-root member: q_lo(q) = p. */
static void arc_transpose(check_tally *t, double vstar) {
  vf_redcell_arc arc;
  vf_redcell_arc_init(&arc, vstar);
  for (int k = 0; k <= 8; k++) {
    double s = arc.s_oblate + (arc.s_prolate - arc.s_oblate) * (k + 0.37) / 9.0, ax[3];
    vf_redcell_arc_axes(&arc, s, ax);
    vf_ellipsoid g;
    vf_ellipsoid_eval(ax[0], ax[1], ax[2], &g);
    check_close(t, g.vstar, vstar, 1e-14, 0, "V* %.4f s %.4f: V* of the member", vstar, s);
    double by_q[3];
    vf_redcell_arc_axes_of_q(&arc, ax[2], by_q);
    check_close(t, by_q[1], ax[1], 1e-9, 0, "V* %.4f s %.4f: p from q (transpose) = p from s", vstar, s);
    check_true(t, ax[0] >= ax[2] && ax[2] >= ax[1] * (1 - 1e-12), "V* %.4f s %.4f: a1 >= a3 >= a2", vstar, s);
  }
}

static void bad_input(check_tally *t) {
  vf_redcell_arc arc;
  check_true(t, vf_redcell_arc_init(&arc, 0.4999) == VF_EINVAL, "arc V* below 0.5 -> EINVAL");
  check_true(t, vf_redcell_arc_init(&arc, NAN) == VF_EINVAL, "arc V* NaN -> EINVAL");
  vf_redcell_arc_init(&arc, 0.78);
  double ax[3] = {1, 1, 1};
  check_true(t, vf_redcell_arc_axes(&arc, arc.s_oblate - 1e-9, ax) == VF_EDOM, "s below s_oblate -> EDOM");
  check_true(t, vf_redcell_arc_axes(&arc, arc.s_prolate + 1e-9, ax) == VF_EDOM, "s above s_prolate -> EDOM");
  check_true(t, vf_redcell_arc_axes_of_q(&arc, 1.0 + 1e-12, ax) == VF_EDOM, "q above 1 -> EDOM");
  check_true(t, vf_redcell_scale_to_volume(ax, -1) == VF_EINVAL, "negative volume -> EINVAL");
}

int main(void) {
  check_tally t = {0, 0};
  const double vs[] = {0.5, 0.6443, 0.78, 0.9, 0.995};
  for (int i = 0; i < 5; i++) {
    oblate_end(&t, vs[i]);
    merge(&t, vs[i]);
    arc_transpose(&t, vs[i]);
  }
  derivative(&t, 0.6443, 0.2385);
  derivative(&t, 0.9, 0.6);
  ks_table1(&t);
  bad_input(&t);
  return check_done(&t);
}
