/* test_model_stats.c -- the stop reasons and counters of the model's
 * workspaces: vf_classify_stop_reason / _stop_name / _get_stats,
 * vf_bd_curve_stop_name / vf_bd_get_stats and vf_fp_get_stats.  The
 * counters are checked against counts made independently of them (the
 * attractor's work and reset totals, the number of fixed points found,
 * polishes called by hand), two identical runs must count the same, and
 * NULL workspaces give VF_EINVAL. */
#include <string.h>

#include "check.h"
#include "vesflow/boundary.h"
#include "vesflow/classify.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"
#include "vesflow/status.h"

static vf_model *make_model(const vf_shape_table *t, double eta_in,
                            double eta_mb, double shear) {
  vf_params p;
  int st;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_in = eta_in;
  p.eta_mb = eta_mb;
  p.shear = shear;
  return vf_model_alloc(t, &p, &st);
}

/* Names of reasons lo..hi: each non-empty, none equal to another or to the
 * name of an unknown value. */
static void check_names(check_tally *T, const char *what,
                        const char *(*name)(int), int lo, int hi) {
  const char *unknown = name(hi + 17);
  for (int i = lo; i <= hi; i++) {
    int distinct = strcmp(name(i), unknown) != 0;
    for (int j = lo; j < i; j++) distinct &= strcmp(name(i), name(j)) != 0;
    check_true(T, name(i)[0] != '\0' && distinct,
               "%s %d: name \"%s\" non-empty and distinct", what, i, name(i));
  }
}

typedef struct { long steps, fine, checks, resets; } cl_stats;

static int classify_stats(vf_classify_workspace *w, cl_stats *s) {
  return vf_classify_get_stats(w, &s->steps, &s->fine, &s->checks, &s->resets);
}

static void test_classify(check_tally *T, const vf_shape_table *t) {
  vf_model *m = make_model(t, 1.23, 1.137, 2.385);
  int st;
  vf_classify_workspace *w = vf_classify_alloc(m, NULL, &st);
  check_true(T, vf_classify_stop_reason(w) == VF_CLASSIFY_RUNNING,
             "classify: running before the first set");
  vf_attractor a;
  st = vf_classify(w, 0.3851, 0.4137, &a);
  cl_stats s1, s2;
  classify_stats(w, &s1);
  check_true(T, st == VF_SUCCESS &&
                    vf_classify_stop_reason(w) == VF_CLASSIFY_DECIDED,
             "classify TT point: decided, reason \"%s\"",
             vf_classify_stop_name(vf_classify_stop_reason(w)));
  check_true(T, s1.steps + s1.fine == (long)a.steps,
             "classify: steps + fine_steps = attractor work (%ld + %ld, %lu)",
             s1.steps, s1.fine, a.steps);
  check_true(T, s1.resets == a.resets_total && s1.checks >= 1 && s1.steps > 0,
             "classify: resets %ld = resets_total %ld, checks %ld >= 1",
             s1.resets, a.resets_total, s1.checks);
  /* the counters follow the iterate calls one by one */
  vf_classify_set(w, 0.3851, 0.4137);
  long calls = 0;
  while (vf_classify_test(w) == VF_CONTINUE && vf_classify_iterate(w) == 0)
    calls++;
  classify_stats(w, &s2);
  check_true(T, s2.checks == calls,
             "classify: checks %ld = iterate calls %ld", s2.checks, calls);
  check_true(T, memcmp(&s1, &s2, sizeof s1) == 0,
             "classify: two identical runs count the same");
  /* a cap below one check interval: capped */
  vf_classify_params cp = *vf_classify_get_params(w);
  cp.cap_strain = 1e-3;
  cp.cap_bending = 1e-3;
  vf_classify_set_params(w, &cp);
  st = vf_classify(w, 0.3851, 0.4137, &a);
  classify_stats(w, &s2);
  check_true(T, st == VF_EUNDECIDED &&
                    vf_classify_stop_reason(w) == VF_CLASSIFY_CAPPED &&
                    s2.checks == 1,
             "classify tiny cap: VF_EUNDECIDED, reason \"%s\", 1 check (%ld)",
             vf_classify_stop_name(vf_classify_stop_reason(w)), s2.checks);
  /* the work limit: at shear 1e-6 the cap is ~1e10 time units */
  vf_classify_params_default(&cp);
  cp.max_steps = 1000;
  vf_classify_set_params(w, &cp);
  vf_model_set_param(m, VF_PAR_SHEAR, 1e-6);
  st = vf_classify(w, 0.3851, 0.4137, &a);
  classify_stats(w, &s2);
  vf_model_set_param(m, VF_PAR_SHEAR, 2.385);
  check_true(T, st == VF_EWORK &&
                    vf_classify_stop_reason(w) == VF_CLASSIFY_WORK_LIMIT &&
                    s2.steps + s2.fine == 1000,
             "classify max_steps 1000: VF_EWORK (%d), reason \"%s\", work %ld",
             st, vf_classify_stop_name(vf_classify_stop_reason(w)),
             s2.steps + s2.fine);
  vf_classify_set(w, 0.3851, 0.4137);
  check_true(T, vf_classify_stop_reason(w) == VF_CLASSIFY_RUNNING,
             "classify: set makes the reason running again");
  check_names(T, "classify reason", vf_classify_stop_name,
              VF_CLASSIFY_RUNNING, VF_CLASSIFY_INTEGRATOR);
  check_true(T, vf_classify_get_stats(NULL, &s1.steps, NULL, NULL, NULL) ==
                    VF_EINVAL &&
                    vf_classify_stop_reason(NULL) == VF_CLASSIFY_RUNNING,
             "classify: NULL workspace -> VF_EINVAL, reason running");
  vf_classify_free(w);
  vf_model_free(m);
}

static void test_fixed_points(check_tally *T, const vf_shape_table *t) {
  vf_model *m = make_model(t, 1.23, 1.137, 2.385);
  vf_fp_workspace *w = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = 0;
  long it1, po1, ok1, it2, po2, ok2;
  check_true(T, vf_fp_get_stats(w, &it1, &po1, &ok1) == VF_SUCCESS &&
                    it1 == 0 && po1 == 0 && ok1 == 0,
             "fp: all counters 0 after alloc");
  int st = vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
  vf_fp_get_stats(w, &it1, &po1, &ok1);
  check_true(T, st == VF_SUCCESS && n >= 1, "fp: find succeeds (%zu points)", n);
  check_true(T, ok1 >= (long)n && po1 >= ok1 && po1 % 2 == 0,
             "fp: polishes %ld (even) >= converged %ld >= found %zu", po1, ok1,
             n);
  check_true(T, it1 >= po1, "fp: Newton steps %ld >= polishes %ld", it1, po1);
  vf_fp_find(w, m, fp, VF_FP_MAX_POINTS, &n);
  vf_fp_get_stats(w, &it2, &po2, &ok2);
  check_true(T, it2 == it1 && po2 == po1 && ok2 == ok1,
             "fp: a second identical find counts the same (not the sum)");
  /* a polish by hand adds one polish and its own Newton steps */
  double y[2] = {fp[0].s, fp[0].theta};
  st = vf_fp_polish(w, m, y, NULL);
  long it3, po3, ok3;
  vf_fp_get_stats(w, &it3, &po3, &ok3);
  check_true(T, st == VF_SUCCESS && po3 == po2 + 1 && ok3 == ok2 + 1 &&
                    it3 > it2,
             "fp: a hand polish adds 1 polish and %ld Newton steps",
             it3 - it2);
  check_true(T, vf_fp_get_stats(NULL, &it1, &po1, &ok1) == VF_EINVAL &&
                    vf_fp_get_stats(w, NULL, NULL, NULL) == VF_SUCCESS,
             "fp: NULL workspace -> VF_EINVAL; NULL counters allowed");
  vf_fp_free(w);
  vf_model_free(m);
}

static void run_boundary(const vf_shape_table *t, cont_curve_stats *cs,
                         cont_eval_stats *es, int *status) {
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.78;
  p.eta_mb = 0.0;
  int st;
  vf_bd_workspace *w =
      vf_bd_alloc(t, &p, VF_BD_PLANE_ETA_IN, NULL, &st, NULL, 0);
  *status = w ? vf_bd_run(w) : st;
  if (w) vf_bd_get_stats(w, cs, es);
  vf_bd_free(w);
}

static void test_boundary(check_tally *T, const vf_shape_table *t) {
  cont_curve_stats c1, c2;
  cont_eval_stats e1, e2;
  int st1, st2;
  run_boundary(t, &c1, &e1, &st1);
  run_boundary(t, &c2, &e2, &st2);
  check_true(T, st1 == VF_SUCCESS && c1.steps > 0 && e1.f_evals > 0,
             "bd: run succeeds, %ld steps, %ld f evaluations", c1.steps,
             e1.f_evals);
  check_true(T, c1.newton_iters >= c1.steps,
             "bd: Newton iterations %ld >= accepted steps %ld",
             c1.newton_iters, c1.steps);
  check_true(T, memcmp(&c1, &c2, sizeof c1) == 0 &&
                    memcmp(&e1, &e2, sizeof e1) == 0 && st2 == st1,
             "bd: two identical runs count the same");
  check_true(T, vf_bd_get_stats(NULL, &c1, &e1) == VF_EINVAL,
             "bd: NULL workspace -> VF_EINVAL");
  check_names(T, "bd stop", vf_bd_curve_stop_name, VF_BD_STOP_BOX,
              VF_BD_STOP_UNDEFINED);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *t = vf_shape_table_alloc(0.78, NULL, &st);
  if (!check_true(&T, t != NULL, "shape table V* = 0.78")) return 1;
  test_classify(&T, t);
  test_fixed_points(&T, t);
  test_boundary(&T, t);
  vf_shape_table_free(t);
  return check_done(&T);
}
