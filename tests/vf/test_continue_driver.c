/* test_continue_driver.c -- the one-parameter driver vf_continue
 * (vesflow/continue.h) against the all-fixed-points finder, on the cases
 * where the branch used to go wrong.
 *
 *  - V* 0.78, eta_in from 0 to 100, shear 1.333521432163324: the branch
 *    stays on s >= 0, every row is a root of the finder at its eta_in, the
 *    two folds (eta_in 3.98086 and 0.77835) are located where the finder's
 *    count changes (bisection), and there is no branch point; the branch
 *    ends at eta_in = 100 on the finder's fixed point there, which is
 *    therefore not continued again (one branch);
 *  - V* 0.78, shear 4.216965034285822: the fold pair at eta_in 3.99630 /
 *    4.01658 (0.02 apart) and the Hopf point at 3.99667 between them,
 *    against the finder (count and tr J bisection), from 0 up to 10 and
 *    from 10 down to 0;
 *  - V* 0.78 at shear 1e6: the Hopf point in eta_in (finder tr J
 *    bisection) from both directions, omega = sqrt(det J) in reduced time;
 *  - in ln shear (eta_in 2.385): the fold once per direction, = the
 *    finder's count change;
 *  - bad arguments refused with a message; NULL-safe accessors. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#include "check.h"
#include "vesflow/continue.h"
#include "vesflow/fixed_points.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

typedef struct {
  vf_shape_table *tab;
  vf_model *m;
  vf_fp_workspace *fw;
  vf_params base;
} ctx;

static void ctx_init(ctx *c, double vstar, double shear) {
  int st;
  c->tab = vf_shape_table_alloc(vstar, NULL, &st);
  vf_params_default(&c->base);
  c->base.vstar = vstar;
  c->base.eta_in = 1.0;
  c->base.eta_mb = 0.0;
  c->base.shear = shear;
  c->m = vf_model_alloc(c->tab, &c->base, &st);
  c->fw = vf_fp_alloc(NULL);
}

static void ctx_free(ctx *c) {
  vf_fp_free(c->fw);
  vf_model_free(c->m);
  vf_shape_table_free(c->tab);
}

static size_t finder_at(ctx *c, double eta_in, vf_fixed_point *fp) {
  size_t n = 0;
  vf_model_set_param(c->m, VF_PAR_ETA_IN, eta_in);
  if (vf_fp_find(c->fw, c->m, fp, VF_FP_MAX_POINTS, &n) != VF_SUCCESS) return 0;
  return n;
}

/* Bisect [a, b] (finder counts differ at the ends) to 1e-13. */
static double fold_by_count(ctx *c, double a, double b) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t na = finder_at(c, a, fp);
  while (b - a > 1e-13 * fmax(1.0, b)) {
    double mid = 0.5 * (a + b);
    if (finder_at(c, mid, fp) == na) a = mid; else b = mid;
  }
  return 0.5 * (a + b);
}

/* tr J of the finder's fixed point nearest alpha at eta_in. */
static double trace_near(ctx *c, double eta_in, double alpha, double *det) {
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t n = finder_at(c, eta_in, fp), best = 0;
  if (det) *det = NAN;
  if (n == 0) return NAN;
  for (size_t i = 1; i < n; i++)
    if (fabs(fp[i].alpha - alpha) < fabs(fp[best].alpha - alpha)) best = i;
  if (det) *det = fp[best].det;
  return fp[best].trace;
}

static double hopf_by_trace(ctx *c, double a, double b, double alpha) {
  double ta = trace_near(c, a, alpha, NULL);
  for (int it = 0; it < 200 && b - a > 1e-13 * fmax(1.0, b); it++) {
    double mid = 0.5 * (a + b), tm = trace_near(c, mid, alpha, NULL);
    if ((tm > 0) == (ta > 0)) a = mid; else b = mid;
  }
  return 0.5 * (a + b);
}

static vf_continue *run(check_tally *T, ctx *c, double from, double to, const char *tag) {
  int st;
  char msg[256] = "";
  vf_continue *w = vf_continue_alloc(c->tab, &c->base, VF_PAR_ETA_IN, from, to, 0, NULL, &st,
                                     msg, sizeof msg);
  check_true(T, w && vf_continue_run(w) == VF_SUCCESS, "%s: run (%s)", tag, msg);
  for (size_t b = 0; w && b < vf_continue_nbranches(w); b++) {
    const vf_continue_branch *br = vf_continue_get_branch(w, b);
    check_true(T, br->stop != VF_CONT_STOP_FAILED && br->stop != VF_CONT_STOP_MAXPOINTS,
               "%s: branch %zu ended normally (%s %s)", tag, b, vf_continue_stop_name(br->stop),
               br->message);
  }
  return w;
}

/* The special points of a kind, in order of eta_in, with status 0. */
static size_t collect(const vf_continue *w, int type, double *eta, double *alpha, size_t cap,
                      size_t *unpolished) {
  size_t n = 0;
  for (size_t b = 0; b < vf_continue_nbranches(w); b++)
    for (size_t k = 0; k < vf_continue_get_branch(w, b)->nspecial; k++) {
      const vf_continue_special *sp = vf_continue_get_special(w, b, k);
      if (sp->type != type) continue;
      if (sp->status != 0 && unpolished) (*unpolished)++;
      if (n < cap) {
        eta[n] = sp->param;
        alpha[n] = sp->alpha;
      }
      n++;
    }
  for (size_t i = 1; i < n && i < cap; i++) /* insertion sort by eta */
    for (size_t j = i; j > 0 && eta[j] < eta[j - 1]; j--) {
      double t = eta[j]; eta[j] = eta[j - 1]; eta[j - 1] = t;
      t = alpha[j]; alpha[j] = alpha[j - 1]; alpha[j - 1] = t;
    }
  return n;
}

static void check_physical_family(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 1.333521432163324);
  vf_continue *w = run(T, &c, 0.0, 100.0, "shear 1.3335");
  size_t rows = 0, neg = 0, off = 0;
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  for (size_t b = 0; b < vf_continue_nbranches(w); b++)
    for (size_t i = 0; i < vf_continue_get_branch(w, b)->nrows; i++, rows++) {
      const vf_continue_row *r = vf_continue_get_row(w, b, i);
      if (r->fp.s < 0) neg++;
      if (i % 7) continue; /* every 7th row against the finder */
      size_t n = finder_at(&c, r->param, fp);
      double d = INFINITY;
      for (size_t k = 0; k < n; k++)
        d = fmin(d, fmax(fabs(fp[k].s - r->fp.s), fabs(remainder(fp[k].theta - r->fp.theta, M_PI))));
      if (!(d <= 1e-8)) off++;
    }
  check_true(T, rows > 0 && neg == 0, "shear 1.3335: no row with s < 0 (%zu of %zu)", neg, rows);
  check_true(T, off == 0, "shear 1.3335: every 7th row is a finder root at its eta_in (%zu off)",
             off);
  double eta[8], alpha[8];
  size_t nlp = collect(w, VF_CONT_LP, eta, alpha, 8, NULL);
  size_t nbp = collect(w, VF_CONT_BP, eta + 4, alpha + 4, 4, NULL);
  check_true(T, nbp == 0, "shear 1.3335: no branch point (%zu)", nbp);
  check_true(T, nlp == 2, "shear 1.3335: two folds (%zu)", nlp);
  if (nlp == 2) {
    check_close(T, eta[0], fold_by_count(&c, 0.77, 0.79), 0, 1e-9,
                "shear 1.3335: fold = finder count change near eta_in 0.77835");
    check_close(T, eta[1], fold_by_count(&c, 3.97, 3.99), 0, 1e-9,
                "shear 1.3335: fold = finder count change near eta_in 3.98086");
  }
  check_true(T, vf_continue_nbranches(w) == 1 && vf_continue_nstart(w) == 2 &&
                    vf_continue_start_branch(w, 1) == 0 &&
                    vf_continue_get_branch(w, 0)->stop == VF_CONT_STOP_JOINED,
             "shear 1.3335: one branch, ending on the fixed point at eta_in = 100");
  vf_continue_free(w);
  ctx_free(&c);
}

static void check_fold_pair(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 4.216965034285822);
  double lp1 = fold_by_count(&c, 3.99, 4.0), lp2 = fold_by_count(&c, 4.01, 4.02);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  check_true(T, finder_at(&c, 3.99, fp) != finder_at(&c, 4.005, fp) &&
                    finder_at(&c, 4.005, fp) != finder_at(&c, 4.02, fp),
             "shear 4.217: the finder's count changes at both folds");
  for (int dir = 0; dir < 2; dir++) {
    const char *tag = dir ? "shear 4.217, down" : "shear 4.217, up";
    vf_continue *w = run(T, &c, dir ? 10.0 : 0.0, dir ? 0.0 : 10.0, tag);
    double eta[8], alpha[8], heta[8], halpha[8];
    size_t unpol = 0;
    size_t nlp = collect(w, VF_CONT_LP, eta, alpha, 8, &unpol);
    size_t nhb = collect(w, VF_CONT_HB, heta, halpha, 8, &unpol);
    check_true(T, nlp == 2 && nhb == 1 && unpol == 0 &&
                      collect(w, VF_CONT_BP, eta + 4, alpha + 4, 4, NULL) == 0,
               "%s: 2 LP, 1 HB, no BP, all polished (%zu, %zu)", tag, nlp, nhb);
    if (nlp == 2) {
      check_close(T, eta[0], lp1, 0, 1e-9, "%s: fold 3.99630 = finder count change", tag);
      check_close(T, eta[1], lp2, 0, 1e-9, "%s: fold 4.01658 = finder count change", tag);
    }
    if (nhb == 1)
      check_close(T, heta[0], hopf_by_trace(&c, lp1 + 1e-9, lp2 - 1e-9, halpha[0]), 0, 1e-9,
                  "%s: Hopf = finder tr J root, between the folds", tag);
    vf_continue_free(w);
  }
  ctx_free(&c);
}

static void check_high_shear_hopf(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 1e6);
  for (int dir = 0; dir < 2; dir++) {
    const char *tag = dir ? "shear 1e6, down" : "shear 1e6, up";
    vf_continue *w = run(T, &c, dir ? 10.0 : 0.0, dir ? 0.0 : 10.0, tag);
    double heta[4], halpha[4];
    size_t unpol = 0, nhb = collect(w, VF_CONT_HB, heta, halpha, 4, &unpol);
    check_true(T, nhb == 1 && unpol == 0, "%s: one Hopf point, polished (%zu)", tag, nhb);
    if (nhb == 1) {
      double ref = hopf_by_trace(&c, heta[0] - 0.05, heta[0] + 0.05, halpha[0]), det;
      check_close(T, heta[0], ref, 0, 1e-9, "%s: Hopf = finder tr J root", tag);
      trace_near(&c, ref, halpha[0], &det);
      const vf_continue_special *sp = NULL;
      for (size_t b = 0; b < vf_continue_nbranches(w) && !sp; b++)
        for (size_t k = 0; k < vf_continue_get_branch(w, b)->nspecial; k++)
          if (vf_continue_get_special(w, b, k)->type == VF_CONT_HB)
            sp = vf_continue_get_special(w, b, k);
      check_close(T, sp->omega, sqrt(det), 1e-7, 0, "%s: omega = sqrt(det J), reduced time", tag);
      check_true(T, isfinite(sp->coef), "%s: l1 finite (%g)", tag, sp->coef);
    }
    vf_continue_free(w);
  }
  ctx_free(&c);
}

/* In ln shear (V* 0.78, eta_in 2.385): the fold where 3 fixed points become
 * 1, found once in each direction, = the finder's count change. */
static void check_log_shear(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 1.0);
  c.base.eta_in = 2.385;
  vf_model_set_param(c.m, VF_PAR_ETA_IN, 2.385);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  double a = 0.37, b = 50.0;
  size_t na = 0;
  vf_model_set_param(c.m, VF_PAR_SHEAR, a);
  vf_fp_find(c.fw, c.m, fp, VF_FP_MAX_POINTS, &na);
  while (b - a > 1e-13 * b) {
    double mid = 0.5 * (a + b);
    size_t n = 0;
    vf_model_set_param(c.m, VF_PAR_SHEAR, mid);
    vf_fp_find(c.fw, c.m, fp, VF_FP_MAX_POINTS, &n);
    if (n == na) a = mid; else b = mid;
  }
  for (int dir = 0; dir < 2; dir++) {
    int st;
    vf_continue *w = vf_continue_alloc(c.tab, &c.base, VF_PAR_SHEAR, dir ? 50.0 : 0.37,
                                       dir ? 0.37 : 50.0, 1, NULL, &st, NULL, 0);
    double eta[4], alpha[4];
    size_t unpol = 0, nlp = (w && vf_continue_run(w) == VF_SUCCESS)
                                ? collect(w, VF_CONT_LP, eta, alpha, 4, &unpol) : 0;
    check_true(T, nlp == 1 && unpol == 0, "log shear %s: one fold, polished (%zu)",
               dir ? "down" : "up", nlp);
    if (nlp == 1)
      check_close(T, eta[0], 0.5 * (a + b), 1e-10, 0, "log shear %s: fold = finder count change",
                  dir ? "down" : "up");
    vf_continue_free(w);
  }
  ctx_free(&c);
}

static void check_api(check_tally *T) {
  ctx c;
  ctx_init(&c, 0.78, 2.385);
  int st = 0;
  char msg[256] = "";
  vf_continue *w = vf_continue_alloc(c.tab, &c.base, VF_PAR_ETA_IN, 2.0, 2.0, 0, NULL, &st, msg,
                                     sizeof msg);
  check_true(T, !w && st == VF_EINVAL && msg[0], "from = to refused (%s)", msg);
  w = vf_continue_alloc(c.tab, &c.base, VF_PAR_ETA_IN, 1.0, -0.5, 0, NULL, &st, msg, sizeof msg);
  check_true(T, !w && st == VF_EINVAL && msg[0], "eta_in to < 0 refused (%s)", msg);
  w = vf_continue_alloc(c.tab, &c.base, VF_PAR_SHEAR, 0.0, 3.0, 0, NULL, &st, msg, sizeof msg);
  check_true(T, !w && st == VF_EINVAL && msg[0], "shear from 0 refused (%s)", msg);
  vf_continue_params p;
  vf_continue_params_default(&p);
  p.eq.curve.box_on_edge = 0;
  w = vf_continue_alloc(c.tab, &c.base, VF_PAR_ETA_IN, 1.0, 2.0, 0, &p, &st, msg, sizeof msg);
  check_true(T, !w && st == VF_EINVAL && strstr(msg, "box_on_edge"), "box_on_edge = 0 refused (%s)",
             msg);
  check_true(T, vf_continue_nbranches(NULL) == 0 && vf_continue_get_branch(NULL, 0) == NULL &&
                    vf_continue_get_row(NULL, 0, 0) == NULL && vf_continue_test(NULL) == VF_EINVAL &&
                    vf_continue_iterate(NULL) == VF_EINVAL,
             "NULL workspace: accessors return 0 / NULL, test and iterate VF_EINVAL");
  w = vf_continue_alloc(c.tab, &c.base, VF_PAR_ETA_IN, 1.0, 2.0, 0, NULL, &st, msg, sizeof msg);
  check_true(T, w && vf_continue_iterate(w) == VF_EINVAL, "iterate before set: VF_EINVAL");
  check_true(T, vf_continue_run(w) == VF_SUCCESS && vf_continue_test(w) == VF_SUCCESS &&
                    vf_continue_iterate(w) == VF_EINVAL,
             "after a run: test says done, iterate has nothing left");
  check_true(T, vf_continue_get_row(w, 0, 1u << 30) == NULL &&
                    vf_continue_get_special(w, 99, 0) == NULL,
             "out-of-range rows / branches: NULL");
  vf_continue_free(w);
  ctx_free(&c);
}

int main(void) {
  check_tally T = {0, 0};
  check_physical_family(&T);
  check_fold_pair(&T);
  check_high_shear_hopf(&T);
  check_log_shear(&T);
  check_api(&T);
  return check_done(&T);
}
