/* bench/bench_tsline.c -- the tumbling-to-swinging line of one V* in one
 * plane: by continuation of the connection (tsconnect.h) against the
 * bisection of classify.h (vf_tsline_find at 1e-4, the method of the phase
 * diagram's viscosity samples), both measured in this run.
 *
 * Baseline: n_visc viscosity samples equally spaced on the box (as
 * `vesflow phase-diagram`: 10), each a 13-shear scan of [0.1, 100] and a
 * bisection to 1e-4 relative with its tighter-tolerance check; samples
 * inside the tank-treading region find no line (they still cost their
 * scan).  Continuation: one vf_tsc_find seed at the box's right edge, then
 * the tracer in both directions (to the tank-treading boundary and to the
 * box edge), at the default integrator tolerance (1e-12) and at 1e-9.  The
 * accuracy of the traced points is measured against vf_tsc_locate at 10x
 * tighter tolerances and alpha_start 1e-8; that of the bisection points
 * is their bracket (1e-4).  Two baselines: the phase diagram's sampling
 * (10 equally spaced viscosities), and the bisection at the viscosities of
 * the continuation's points (the same line, equal output; run once).
 * The end on the tank-treading boundary, located by the continuation
 * (vf_tsc_end_locate), is timed on its own and measured against the end
 * at 10x tighter tolerances.
 * Usage: bench_tsline [--plane eta-in|eta-mb] [--vstar V] [--repeats N]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_timing.h"
#include "vesflow/classify.h"
#include "vesflow/status.h"
#include "vesflow/tsconnect.h"

typedef struct {
  int which;
  double vstar, visc_lo, visc_hi, seed_visc;
  int repeats, n_visc;
} bench_cfg;

static void set_visc(vf_model *m, int which, double v) {
  vf_model_set_param(m, which, v);
}

/* The bisection baseline at nv viscosities (visc[] or, if NULL, n_visc
 * equally spaced on the box): seconds, points found. */
static double run_bisection(vf_model *m, const bench_cfg *b, const double *visc,
                            int nv, int *npts) {
  int st;
  vf_classify_workspace *cw = vf_classify_alloc(m, NULL, &st);
  double t0 = bench_now();
  *npts = 0;
  for (int i = 0; i < nv; i++) {
    set_visc(m, b->which, visc ? visc[i]
                               : b->visc_lo + (b->visc_hi - b->visc_lo) * i / (nv - 1));
    vf_tsline_result r;
    char msg[200];
    if (vf_tsline_find(cw, 0.1, 100.0, 13, NULL, &r, msg, sizeof msg) == VF_SUCCESS)
      (*npts)++;
  }
  double dt = bench_now() - t0;
  vf_classify_free(cw);
  return dt;
}

/* The continuation, both directions from the seed: seconds; the two
 * halves are left in c[0] (decreasing viscosity) and c[1]. */
static double run_continuation(vf_tsc_workspace *w, vf_tsc_curve *c[2],
                               const bench_cfg *b, int *status) {
  double t0 = bench_now();
  set_visc(vf_tsc_model(w), b->which, b->seed_visc);
  vf_tsc_locate_result r;
  char msg[200];
  *status = vf_tsc_find(w, 0.1, 100.0, 30, 0.0, &r, msg, sizeof msg);
  for (int k = 0; k < 2 && *status == VF_SUCCESS; k++)
    *status = vf_tsc_curve_run(c[k], b->seed_visc, r.shear, k ? 1 : -1);
  return bench_now() - t0;
}

/* The end on the saddle-node curve from the last traced point before it
 * (c's point n - 2, when c ends on the located end): seconds (median of
 * repeats) and its relative distance in (visc, shear) from the end
 * located at 10x tighter tolerances. */
static double time_end(vf_tsc_workspace *w, const vf_tsc_curve *c, const bench_cfg *b,
                       double *err, int *n_eval) {
  vf_tsc_end_result e, tight;
  *err = INFINITY;
  size_t n = vf_tsc_curve_npoints(c);
  if (vf_tsc_curve_end(c, &e) != VF_SUCCESS || n < 2) return NAN;
  const vf_tsc_point *q = vf_tsc_curve_points(c) + n - 2;
  int dir = q->dvisc > 0 ? 1 : -1;
  double t[BENCH_MAX_REPEATS];
  for (int k = 0; k < b->repeats; k++) {
    double t0 = bench_now();
    vf_tsc_end_locate(w, b->which, q->visc, q->shear, dir, &e, NULL, 0);
    t[k] = bench_now() - t0;
  }
  vf_tsc_params tp = *vf_tsc_get_params(w), tighter = tp;
  tighter.rtol = 1e-13;
  tighter.atol = 1e-15;
  vf_tsc_set_params(w, &tighter);
  if (vf_tsc_end_locate(w, b->which, q->visc, q->shear, dir, &tight, NULL, 0) == VF_SUCCESS)
    *err = fmax(fabs(e.fold.visc - tight.fold.visc) / tight.fold.visc,
                fabs(e.fold.shear - tight.fold.shear) / tight.fold.shear);
  vf_tsc_set_params(w, &tp);
  *n_eval = e.n_eval;
  return bench_median(t, b->repeats);
}

/* Largest relative error of the curve's points against a tighter locate. */
static double curve_accuracy(vf_model *m, const bench_cfg *b,
                             const vf_tsc_curve *c) {
  vf_tsc_params tp;
  vf_tsc_params_default(&tp);
  tp.rtol = 1e-13;
  tp.atol = 1e-15;
  tp.alpha_start = 1e-8;
  int st;
  vf_tsc_workspace *w = vf_tsc_alloc(m, &tp, &st);
  const vf_tsc_point *q = vf_tsc_curve_points(c);
  size_t n = vf_tsc_curve_npoints(c);
  double emax = 0;
  for (size_t i = 0; i + 1 < n; i += 3) { /* every third point, not the end */
    set_visc(m, b->which, q[i].visc);
    vf_tsc_locate_result r;
    char msg[200];
    if (vf_tsc_locate(w, 0.99 * q[i].shear, 1.01 * q[i].shear, 0, &r, msg,
                      sizeof msg) == VF_SUCCESS)
      emax = fmax(emax, fabs(q[i].shear - r.shear) / r.shear);
    else
      emax = INFINITY;
  }
  vf_tsc_free(w);
  return emax;
}

static void print_end(double tend, int end_eval, double end_err,
                      const vf_tsc_point *q, size_t n0) {
  if (!isfinite(tend)) {
    printf("end on the saddle-node curve: not located\n");
    return;
  }
  printf("end on the saddle-node curve (part of the continuation above): %.4f s, "
         "%d G_f evaluations, error %.1e (vs rtol 1e-13); last traced point "
         "%.1e off in visc\n", tend, end_eval, end_err,
         n0 > 1 ? fabs(q[n0 - 2].visc - q[n0 - 1].visc) : NAN);
}

static void parse(int argc, char **argv, bench_cfg *b) {
  b->which = VF_PAR_ETA_MB;
  b->vstar = 0.78;
  b->repeats = 3;
  b->n_visc = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!strcmp(argv[i], "--plane"))
      b->which = !strcmp(argv[i + 1], "eta-in") ? VF_PAR_ETA_IN : VF_PAR_ETA_MB;
    else if (!strcmp(argv[i], "--vstar")) b->vstar = atof(argv[i + 1]);
    else if (!strcmp(argv[i], "--repeats")) b->repeats = atoi(argv[i + 1]);
  }
  if (b->repeats < 1 || b->repeats > BENCH_MAX_REPEATS) b->repeats = 3;
  b->visc_lo = b->which == VF_PAR_ETA_IN ? 1.0 : 0.0;
  b->visc_hi = 10.0;
  /* the seed: eta_mb 10 (the box edge); in the eta_in plane the line has
   * left the box's shear range (it turns vertical) well before eta_in 10 */
  b->seed_visc = b->which == VF_PAR_ETA_IN ? 4.3 : 10.0;
}

int main(int argc, char **argv) {
  bench_cfg b;
  parse(argc, argv, &b);
  int st;
  vf_shape_table *t = vf_shape_table_alloc(b.vstar, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.vstar = b.vstar;
  p.eta_in = 1.0;
  p.eta_mb = 0.0;
  vf_model *m = vf_model_alloc(t, &p, &st);
  vf_tsc_workspace *w = vf_tsc_alloc(m, NULL, &st);
  vf_tsc_curve_params cp;
  vf_tsc_curve_params_default(&cp);
  cp.which = b.which;
  cp.visc_lo = b.visc_lo;
  cp.visc_hi = b.visc_hi;
  vf_tsc_curve *c[2] = {vf_tsc_curve_alloc(w, &cp, &st),
                        vf_tsc_curve_alloc(w, &cp, &st)};
  vf_tsc_params defp, fast; /* the defaults (rtol 1e-12) and rtol 1e-9 */
  vf_tsc_params_default(&defp);
  fast = defp;
  fast.rtol = 1e-9;
  fast.atol = 1e-11;
  double tb[BENCH_MAX_REPEATS], tc[BENCH_MAX_REPEATS], tf[BENCH_MAX_REPEATS];
  int nb = 0, stc = 0, stf = 0;
  double acc_fast = 0;
  size_t nf = 0;
  for (int k = 0; k < b.repeats; k++) { /* interleaved: same load for all */
    tb[k] = run_bisection(m, &b, NULL, b.n_visc, &nb);
    vf_tsc_set_params(w, &fast);
    tf[k] = run_continuation(w, c, &b, &stf);
    nf = vf_tsc_curve_npoints(c[0]) + vf_tsc_curve_npoints(c[1]);
    if (k == 0)
      acc_fast = fmax(curve_accuracy(m, &b, c[0]), curve_accuracy(m, &b, c[1]));
    vf_tsc_set_params(w, &defp);
    tc[k] = run_continuation(w, c, &b, &stc);
  }
  double mb = bench_median(tb, b.repeats), mc = bench_median(tc, b.repeats);
  double mf = bench_median(tf, b.repeats);
  size_t nc = vf_tsc_curve_npoints(c[0]) + vf_tsc_curve_npoints(c[1]);
  const vf_tsc_point *q = vf_tsc_curve_points(c[0]);
  size_t n0 = vf_tsc_curve_npoints(c[0]);
  /* the same line by bisection at the continuation's viscosities (all but
   * the end on the tank-treading boundary): equal output, once */
  double *vs = malloc(nc * sizeof *vs);
  int nv = 0, ne = 0;
  for (int h = 0; h < 2; h++) {
    const vf_tsc_point *qh = vf_tsc_curve_points(c[h]);
    size_t nh = vf_tsc_curve_npoints(c[h]);
    for (size_t i = (h ? 1 : 0); i < nh; i++)
      if (!(h == 0 && i + 1 == nh && vf_tsc_curve_stop(c[0]) == VF_TSC_STOP_UNDEFINED))
        vs[nv++] = qh[i].visc;
  }
  double te = run_bisection(m, &b, vs, nv, &ne), end_err;
  int end_eval = 0;
  double tend = time_end(w, c[0], &b, &end_err, &end_eval);
  free(vs);
  printf("# V* %g, %s plane, box visc [%g, %g] x shear [0.1, 100], %d repeats "
         "(median)\n", b.vstar, b.which == VF_PAR_ETA_IN ? "eta_in" : "eta_mb",
         b.visc_lo, b.visc_hi, b.repeats);
  printf("continuation status %d: low end (%.6f, %.6f) [%s], high end [%s]\n",
         stc, n0 ? q[n0 - 1].visc : NAN, n0 ? q[n0 - 1].shear : NAN,
         vf_tsc_stop_name(vf_tsc_curve_stop(c[0])),
         vf_tsc_stop_name(vf_tsc_curve_stop(c[1])));
  double acc = fmax(curve_accuracy(m, &b, c[0]), curve_accuracy(m, &b, c[1]));
  printf("continuation rtol 1e-12: %3zu points, error %.1e (measured) %8.3f s  (%.1f ms/point)\n",
         nc, acc, mc, 1e3 * mc / (nc ? nc : 1));
  printf("continuation rtol 1e-9:  %3zu points, error %.1e (measured) %8.3f s  (%.1f ms/point)\n",
         nf, acc_fast, mf, 1e3 * mf / (nf ? nf : 1));
  printf("bisection 1e-4, %2d equally spaced samples: %3d points   %8.3f s  (%.1f ms/point)\n",
         b.n_visc, nb, mb, 1e3 * mb / (nb ? nb : 1));
  printf("bisection 1e-4, at the continuation's %d viscosities: %d points %8.3f s  (%.1f ms/point)\n",
         nv, ne, te, 1e3 * te / (ne ? ne : 1));
  print_end(tend, end_eval, end_err, q, n0);
  printf("ratio, same points:        bisection / continuation(1e-12) = %.1fx, "
         "/ continuation(1e-9) = %.1fx\n", te / mc, te / mf);
  printf("ratio, phase-diagram sampling (%d samples) / continuation(1e-12) = %.1fx wall\n",
         b.n_visc, mb / mc);
  if (stf) printf("continuation rtol 1e-9 failed: status %d\n", stf);
  vf_tsc_curve_free(c[0]);
  vf_tsc_curve_free(c[1]);
  vf_tsc_free(w);
  vf_model_free(m);
  vf_shape_table_free(t);
  return stc == VF_SUCCESS ? 0 : 1;
}
