/* test_classify_hopf.c -- classification across a supercritical Hopf
 * bifurcation of the theta < 0 tank-treading focus (V* 0.78, eta_in* 1,
 * shear 10, eta_mb* ~ 1.62; paper: "a Hopf bifurcation at theta < 0"):
 *  - the Hopf point eta_H is located independently, by bisection on the
 *    trace of the Jacobian at the stable/unstable focus of the fixed-point
 *    finder (fixed_points.h);
 *  - 0.3% below eta_H (a weakly damped focus, contraction ~0.88 per period)
 *    the classification says tank-treading on the theta < 0 branch, at the
 *    finder's fixed point, not a slowly decaying "swinging";
 *  - 0.5% and 2% above it: smooth swinging whose alpha_D amplitude follows
 *    the Hopf normal form, amplitude ~ sqrt(eta - eta_H): the ratio of the
 *    two amplitudes is 2 up to the O(mu) correction of the normal form
 *    (tolerance 10%; measured 2.10 for 1%/4%, 2.07 for 0.5%/2%), and the
 *    period is near 2 pi / Im(lambda) at eta_H (2%). */
#include <math.h>

#include "check.h"
#include "model_setup.h"
#include "vesflow/classify.h"
#include "vesflow/fixed_points.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

/* The focus with theta < 0 (the Hopf candidate); returns 1 if found. */
static int theta_neg_focus(vf_fp_workspace *fw, const vf_model *m,
                           vf_fixed_point *out) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  if (vf_fp_find(fw, m, fp, VF_FP_MAX_POINTS, &n) != VF_SUCCESS) return 0;
  for (size_t i = 0; i < n && i < VF_FP_MAX_POINTS; i++)
    if (fp[i].theta < 0 && fp[i].eig_im[0] > 0) { *out = fp[i]; return 1; }
  return 0;
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t;
  vf_params p;
  vf_model *m = setup_model(0.78, 1.6, 10.0, &t, &p);
  vf_fp_workspace *fw = vf_fp_alloc(NULL);
  vf_fixed_point f;
  /* bisection on tr J between a stable and an unstable focus */
  double lo = 1.59, hi = 1.66;
  for (int i = 0; i < 60; i++) {
    double mid = 0.5 * (lo + hi);
    vf_model_set_param(m, VF_PAR_ETA_MB, mid);
    if (!theta_neg_focus(fw, m, &f)) break;
    if (f.trace < 0) lo = mid; else hi = mid;
  }
  double eta_h = 0.5 * (lo + hi);
  vf_model_set_param(m, VF_PAR_ETA_MB, eta_h);
  int have = theta_neg_focus(fw, m, &f);
  double omega_h = f.eig_im[0];
  check_true(&T, have && hi - lo < 1e-12 && eta_h > 1.59 && eta_h < 1.66,
             "Hopf of the theta < 0 focus at eta_mb %.10f (omega %.6f)",
             eta_h, omega_h);

  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  double a0, th0;
  vf_attractor below, up1, up4;
  vf_coexist_initial(m, 0, &a0, &th0);
  vf_model_set_param(m, VF_PAR_ETA_MB, eta_h * 0.997);
  theta_neg_focus(fw, m, &f);
  st = vf_classify(w, a0, th0, &below);
  double contraction = exp(0.5 * f.trace * 2 * PI / f.eig_im[0]);
  check_true(&T, st == VF_SUCCESS && below.kind == VF_ATTR_TANK_TREADING &&
                     below.branch == -1,
             "0.3%% below: tank-treading, theta < 0 branch (%s; contraction "
             "per period %.3f)", vf_attractor_name(below.kind), contraction);
  check_close(&T, below.alpha_min, f.alpha, 0, 1e-10,
              "0.3%% below: at the finder's focus (alpha_D)");
  check_close(&T, below.theta_min, f.theta, 0, 1e-10,
              "0.3%% below: at the finder's focus (theta)");
  vf_model_set_param(m, VF_PAR_ETA_MB, eta_h * 1.005);
  st = vf_classify(w, a0, th0, &up1);
  vf_model_set_param(m, VF_PAR_ETA_MB, eta_h * 1.02);
  st |= vf_classify(w, a0, th0, &up4);
  check_true(&T, st == VF_SUCCESS && up1.kind == VF_ATTR_SWINGING_SMOOTH &&
                     up4.kind == VF_ATTR_SWINGING_SMOOTH,
             "0.5%% and 2%% above: smooth swinging (%s, %s)",
             vf_attractor_name(up1.kind), vf_attractor_name(up4.kind));
  double amp1 = up1.alpha_max - up1.alpha_min;
  double amp4 = up4.alpha_max - up4.alpha_min;
  check_close(&T, amp4 / amp1, 2.0, 0.10, 0,
              "amplitude ~ sqrt(eta - eta_H): ratio of 2%% to 0.5%% above "
              "(%.4g / %.4g)", amp4, amp1);
  check_close(&T, up1.period, 2 * PI / omega_h, 0.02, 0,
              "0.5%% above: period near 2 pi / omega_H");
  check_true(&T, up1.theta_max < 0.05 && up1.theta_min < 0,
             "the small cycle surrounds the theta < 0 focus "
             "[%.4f, %.4f]", up1.theta_min, up1.theta_max);
  vf_classify_free(w);
  vf_fp_free(fw);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
