/* test_classify_tsline.c -- the tumbling-to-swinging line (classify.h
 * vf_tsline): bisection to 1e-4 relative with its tighter-tolerance check,
 * an independent re-run of the whole bisection at 100x tighter integrator
 * tolerances, the classes on both sides, the alpha_D minimum of the
 * tumbling orbit tending to 0 at the line (orbits begin to reach
 * alpha_D = 0), the paper's trend (the line rises with eta_mb*), the
 * bracket search vf_tsline_find, the reset rule: with VF_RESET_NEAREST
 * (default) the line does not depend on the reset resolution alpha_reset,
 * with the paper's upward rule it lies below and tends to it as
 * alpha_reset -> 0 (and vf_tsline's resolution check reports it), bad
 * brackets. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "vesflow/classify.h"
#include "vesflow/status.h"

int main(void) {
  check_tally T = {0, 0};
  int st;
  char msg[256];
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.eta_mb = 2.9;
  p.shear = 1.8;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  vf_tsline_params tp;
  vf_tsline_params_default(&tp);
  vf_tsline_result r, rt, r41;
  st = vf_tsline(w, 1.8, 10.0, &tp, &r, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS && r.verified,
             "V* 0.78 eta_mb 2.9: line found and verified (%s) at %.8f",
             msg, r.shear);
  check_le(&T, (r.shear_hi - r.shear_lo) / r.shear_hi, 1e-4,
           "bracket width <= 1e-4 relative");
  check_true(&T, r.shear_lo > 1.8 && r.shear_hi < 10.0 &&
                    (r.kind_hi == VF_ATTR_SWINGING_RESET ||
                     r.kind_hi == VF_ATTR_SWINGING_SMOOTH),
             "line inside (1.8, 10), swinging above (%s)",
             vf_attractor_name(r.kind_hi));
  check_close(&T, vf_model_params(m)->shear, 1.8, 0, 0,
              "the model's shear is restored");
  /* the whole bisection again with 100x tighter integration */
  vf_classify_params cp;
  vf_classify_params_default(&cp);
  cp.int_rtol *= 0.01;
  cp.int_atol *= 0.01;
  vf_classify_set_params(w, &cp);
  st = vf_tsline(w, 1.8, 10.0, &tp, &rt, msg, sizeof msg);
  check_close(&T, rt.shear, r.shear, 1e-4, 0,
              "line moves by < 1e-4 relative under 100x tighter tolerances");
  vf_classify_params_default(&cp);
  vf_classify_set_params(w, &cp);
  /* on both sides of the line, and the approach of alpha_D to 0 */
  double a0, th0;
  vf_attractor below, far_below, above;
  vf_coexist_initial(m, 0, &a0, &th0);
  vf_model_set_param(m, VF_PAR_SHEAR, r.shear_lo);
  vf_classify(w, a0, th0, &below);
  vf_model_set_param(m, VF_PAR_SHEAR, r.shear * 0.98);
  vf_classify(w, a0, th0, &far_below);
  vf_model_set_param(m, VF_PAR_SHEAR, r.shear * 1.02);
  vf_classify(w, a0, th0, &above);
  check_true(&T, below.kind == VF_ATTR_TUMBLING &&
                    far_below.kind == VF_ATTR_TUMBLING,
             "tumbling at the lower bracket end and 2%% below");
  check_true(&T, above.kind == VF_ATTR_SWINGING_SMOOTH ||
                    above.kind == VF_ATTR_SWINGING_RESET,
             "swinging 2%% above (%s)", vf_attractor_name(above.kind));
  check_le(&T, below.alpha_min, 1e-6,
           "alpha_D min of the tumbling orbit at the line ~ 0");
  check_true(&T, far_below.alpha_min > below.alpha_min,
             "alpha_D min decreases toward the line (%.3g > %.3g)",
             far_below.alpha_min, below.alpha_min);
  /* the paper: the line rises with the membrane viscosity */
  vf_model_set_param(m, VF_PAR_ETA_MB, 4.1);
  st = vf_tsline(w, 1.8, 20.0, &tp, &r41, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS && r41.verified && r41.shear > r.shear,
             "eta_mb 4.1: line %.6f above that of eta_mb 2.9 (%s)",
             r41.shear, msg);
  /* the reset rule and resolution */
  vf_model_set_param(m, VF_PAR_ETA_MB, 2.9);
  vf_tsline_result rn7, rp9, rp7, rpf;
  vf_classify_params_default(&cp);
  cp.alpha_reset = 1e-7;
  vf_classify_set_params(w, &cp);
  st = vf_tsline(w, 1.8, 10.0, &tp, &rn7, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS && rn7.shear_lo < r.shear_hi &&
                     r.shear_lo < rn7.shear_hi,
             "nearest rule: alpha_reset 1e-7 and 1e-9 give overlapping "
             "brackets (%.8f, %.8f)", rn7.shear, r.shear);
  vf_tsline_params tp1 = tp;
  tp1.reset_factor = 1.0;
  cp.reset_rule = VF_RESET_PAPER;
  vf_classify_set_params(w, &cp);
  st = vf_tsline(w, 1.8, 10.0, &tp1, &rp7, msg, sizeof msg);
  cp.alpha_reset = 1e-9;
  vf_classify_set_params(w, &cp);
  st |= vf_tsline(w, 1.8, 10.0, &tp1, &rp9, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS && rp7.shear_hi < rp9.shear_lo &&
                     rp9.shear_hi < r.shear_lo,
             "paper rule: line %.6f (1e-7) < %.6f (1e-9) < %.6f (exact "
             "flow): converging from below as alpha_reset -> 0",
             rp7.shear, rp9.shear, r.shear);
  vf_model_set_param(m, VF_PAR_SHEAR, rp9.shear_lo);
  vf_attractor lo9;
  vf_classify(w, a0, th0, &lo9);
  check_le(&T, lo9.alpha_min, 1e-9 * 1.5,
           "paper rule: at its line the tumbling orbit's alpha_D min "
           "reaches alpha_reset (%.3g)", lo9.alpha_min);
  st = vf_tsline(w, 1.8, 10.0, &tp, &rpf, msg, sizeof msg);
  check_true(&T, st == VF_EFAILED && rpf.verified_tol && !rpf.verified_reset,
             "paper rule: the resolution check reports the dependence (%s)",
             msg);
  vf_classify_params_default(&cp);
  vf_classify_set_params(w, &cp);
  vf_model_set_param(m, VF_PAR_SHEAR, 1.8);
  /* the bracket search finds the same line */
  vf_model_set_param(m, VF_PAR_ETA_MB, 2.9);
  vf_tsline_result rf;
  st = vf_tsline_find(w, 0.5, 30.0, 12, &tp, &rf, msg, sizeof msg);
  check_true(&T, st == VF_SUCCESS && rf.verified &&
                     rf.shear_lo < r.shear_hi && r.shear_lo < rf.shear_hi,
             "vf_tsline_find over [0.5, 30] (12 log points): its bracket "
             "[%.8f, %.8f] overlaps the first (%d classifications)",
             rf.shear_lo, rf.shear_hi, rf.n_classify);
  vf_model_set_param(m, VF_PAR_ETA_MB, 0.5); /* tank-treading at low shear */
  st = vf_tsline_find(w, 0.5, 2.0, 4, &tp, &rf, msg, sizeof msg);
  check_true(&T, st == VF_EFAILED && strstr(msg, "no tumbling"),
             "no transition in range: VF_EFAILED (%s)", msg);
  /* the bracket search alone: no pair here, which is not an error */
  double blo = 0, bhi = 0;
  int found = 1, nb = 0;
  st = vf_tsline_bracket(w, 0.5, 2.0, 4, tp.ic, &blo, &bhi, &found, &nb);
  check_true(&T, st == VF_SUCCESS && !found && nb == 4,
             "vf_tsline_bracket without a transition: found 0 after %d "
             "classifications (status %d)", nb, st);
  /* ... and with one: the adjacent pair of the 12-point grid around the
   * line bisected above, the shear restored */
  vf_model_set_param(m, VF_PAR_ETA_MB, 2.9);
  vf_model_set_param(m, VF_PAR_SHEAR, 2.385);
  st = vf_tsline_bracket(w, 0.5, 30.0, 12, tp.ic, &blo, &bhi, &found, &nb);
  check_true(&T, st == VF_SUCCESS && found && blo < r.shear_hi &&
                     r.shear_lo < bhi,
             "vf_tsline_bracket over [0.5, 30]: [%.8f, %.8f] holds the line "
             "[%.8f, %.8f]", blo, bhi, r.shear_lo, r.shear_hi);
  check_close(&T, bhi / blo, pow(60.0, 1.0 / 11.0), 1e-12, 0.0,
              "the pair is adjacent on the log grid: ratio hi/lo");
  check_true(&T, vf_model_params(m)->shear == 2.385,
             "vf_tsline_bracket restores the shear (%.17g)",
             vf_model_params(m)->shear);
  st = vf_tsline_bracket(w, 0.5, 30.0, 1, tp.ic, &blo, &bhi, &found, NULL);
  check_true(&T, st == VF_EINVAL, "vf_tsline_bracket n_scan 1: EINVAL (%d)",
             st);
  /* bad brackets */
  vf_model_set_param(m, VF_PAR_ETA_MB, 2.9);
  st = vf_tsline(w, 5.0, 2.0, &tp, &r, msg, sizeof msg);
  check_true(&T, st == VF_EINVAL && strlen(msg) > 0,
             "reversed bracket: EINVAL (%s)", msg);
  st = vf_tsline(w, 5.0, 8.0, &tp, &r, msg, sizeof msg);
  check_true(&T, st == VF_EINVAL && strstr(msg, "not tumbling"),
             "both ends swinging: EINVAL (%s)", msg);
  tp.rel_tol = 0;
  st = vf_tsline(w, 1.8, 10.0, &tp, &r, msg, sizeof msg);
  check_true(&T, st == VF_EINVAL, "rel_tol = 0: EINVAL");
  vf_classify_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
  return check_done(&T);
}
