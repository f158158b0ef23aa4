/* test_continue_failure.c -- the engine's failure record carried into the
 * branch results of vesflow/continue.h (vf_continue_branch_failure,
 * vesflow/status.h vf_failure).  A forced failure: V* 0.78, eta_in* from 0
 * to 10 at shear 4.216965034285822 (a fold pair 0.02 apart with a Hopf
 * point between), the tracer's smallest step hmin = 0.009 next to h0 =
 * 0.01, hmax = 0.02, so a step that must be halved twice cannot be taken.
 * Every failed branch: stop VF_CONT_STOP_FAILED with status the engine's
 * (CONT_ESTEP), the record VF_ESTEP, CONT_ESTEP, stop reason
 * CONT_CURVE_FAILED, step of the failed attempt in [hmin, 2 hmax], finite
 * residual, and the last good point = the branch's last row.  A branch that
 * did not fail has an empty record.  Also vf_continue_params_set_step_max:
 * hmax set, h0 clipped to it. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_curve.h"
#include "cont/cont_status.h"
#include "vesflow/continue.h"
#include "vesflow/status.h"

static int check_branch(check_tally *t, const vf_continue *w, size_t b,
                        double hmin, double hmax) {
  const vf_continue_branch *br = vf_continue_get_branch(w, b);
  const vf_failure *f = vf_continue_branch_failure(w, b);
  if (br->stop != VF_CONT_STOP_FAILED) {
    check_true(t, f->status == VF_SUCCESS && !f->has_point,
               "branch %zu (%s): record empty", b,
               vf_continue_stop_name(br->stop));
    return 0;
  }
  check_true(t, br->status == CONT_ESTEP && f->cont_status == CONT_ESTEP &&
                    f->status == VF_ESTEP,
             "branch %zu: engine status %d / %d, model status %d (%s)", b,
             br->status, f->cont_status, f->status, vf_strerror(f->status));
  check_true(t, f->stop_reason == CONT_CURVE_FAILED && f->step >= hmin &&
                    f->step <= 2.0 * hmax && isfinite(f->residual),
             "branch %zu: stop reason %d, step %g in [%g, %g], residual %g", b,
             f->stop_reason, f->step, hmin, 2.0 * hmax, f->residual);
  const vf_continue_row *r = vf_continue_get_row(w, b, br->nrows - 1);
  check_true(t, f->has_point && r && f->param[0] == r->param &&
                    isnan(f->param[1]) && f->alpha == r->fp.alpha &&
                    f->theta == r->fp.theta && f->s == r->fp.s,
             "branch %zu: last good point eta_in = %.10g = last row %.10g", b,
             f->param[0], r ? r->param : NAN);
  return 1;
}

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_continue_params par;
  vf_continue_params_default(&par);
  vf_continue_params_set_step_max(&par, 0.004);
  check_true(&t, par.eq.curve.hmax == 0.004 && par.eq.curve.h0 == 0.004,
             "set_step_max 0.004: hmax %g, h0 %g", par.eq.curve.hmax,
             par.eq.curve.h0);
  vf_continue_params_default(&par);
  vf_continue_params_set_step_max(&par, 0.5);
  check_true(&t, par.eq.curve.hmax == 0.5 && par.eq.curve.h0 == 0.01,
             "set_step_max 0.5: hmax %g, h0 %g kept", par.eq.curve.hmax,
             par.eq.curve.h0);

  vf_shape_table *table = vf_shape_table_alloc(0.78, NULL, &st);
  if (!check_true(&t, table != NULL, "table V* = 0.78")) return check_done(&t);
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = 1.0;
  p.eta_mb = 0.0;
  p.shear = 4.216965034285822;
  vf_continue_params_default(&par);
  par.eq.curve.hmin = 0.009;
  char msg[256] = "";
  vf_continue *w = vf_continue_alloc(table, &p, VF_PAR_ETA_IN, 0.0, 10.0, 0,
                                     &par, &st, msg, sizeof msg);
  check_true(&t, w != NULL, "alloc (%s)", msg);
  st = w ? vf_continue_run(w) : VF_EFAILED;
  check_true(&t, st == VF_SUCCESS, "run: %s (a failed branch is recorded)",
             vf_strerror(st));
  int nfailed = 0;
  for (size_t b = 0; w && b < vf_continue_nbranches(w); b++)
    nfailed += check_branch(&t, w, b, par.eq.curve.hmin, par.eq.curve.hmax);
  check_true(&t, nfailed >= 1, "hmin 0.009: %d failed branches", nfailed);
  check_true(&t, w && vf_continue_branch_failure(w, vf_continue_nbranches(w)) == NULL,
             "vf_continue_branch_failure out of range: NULL");
  vf_continue_free(w);
  vf_shape_table_free(table);
  return check_done(&t);
}
