/* test_curve.c -- the generic pseudo-arclength tracer on curves with known
 * geometry: a circle of radius R (closed-curve stop, event location on the
 * curve, both directions, analytic vs finite-difference DH), and a failing
 * callback (the run says why and keeps its points). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "cont/cont_curve.h"
#include "cont/cont_status.h"

#define R 1.7342
#define XEV 0.9137

typedef struct {
  int nev[3];
  double ev_y[3][4][2];
  int npts;
  double max_res;  /* max |H| at accepted points */
  double fail_above;  /* H fails (recoverable) for y0 > this */
} circ_user;

static int H_circle(const double *y, double *h, void *user) {
  circ_user *u = user;
  if (y[0] > u->fail_above) return 1;
  h[0] = y[0] * y[0] + y[1] * y[1] - R * R;
  return 0;
}
static int DH_circle(const double *y, double *DH, void *user) {
  (void)user;
  DH[0] = 2 * y[0];
  DH[1] = 2 * y[1];
  return 0;
}
static int monitor(const cont_curve_point *pt, double *tf, int *want,
                   void *user) {
  circ_user *u = user;
  tf[0] = pt->y[1];
  tf[1] = pt->y[0] - XEV;
  tf[2] = pt->y[0] + 0.5;  /* changes sign twice, but never to be located:
                            * refused at accepted points (the flag that
                            * counts), left at 1 while other zeros are
                            * being located */
  if (pt->index >= 0) want[2] = 0;
  if (pt->index >= 0) {
    u->npts++;
    double r = fabs(pt->y[0] * pt->y[0] + pt->y[1] * pt->y[1] - R * R);
    if (r > u->max_res) u->max_res = r;
  }
  return 0;
}
static int event(const cont_curve_point *pt, int which, int status,
                 const double *tf, void *user) {
  (void)tf;
  circ_user *u = user;
  if (status == CONT_SUCCESS && u->nev[which] < 4) {
    u->ev_y[which][u->nev[which]][0] = pt->y[0];
    u->ev_y[which][u->nev[which]][1] = pt->y[1];
  }
  u->nev[which]++;
  return 0;
}

static void run_circle(check_tally *T, int analytic, double dirsign) {
  circ_user u;
  memset(&u, 0, sizeof u);
  u.fail_above = INFINITY;
  cont_curve_fns F = {1, H_circle, analytic ? DH_circle : NULL, NULL, 0, 3,
                      monitor, event, &u};
  cont_curve_params par;
  cont_curve_params_default(&par);
  par.h0 = 0.05;
  par.hmax = 0.2;
  cont_curve *c = cont_curve_alloc(&F, &par);
  double y0[2] = {0.3 * R, -1.1 * R}; /* off the curve: set() corrects it */
  double dir[2] = {dirsign, 0.0};
  int st = cont_curve_run(c, y0, dir);
  const char *tag = analytic ? "analytic DH" : "FD DH";
  check_true(T, st == CONT_SUCCESS, "circle %s dir %+g: run ok (%s)", tag,
             dirsign, cont_strerror(st));
  check_true(T, cont_curve_stop_reason(c) == CONT_CURVE_CLOSED,
             "circle %s dir %+g: stopped as closed curve", tag, dirsign);
  check_le(T, u.max_res, 1e-10, "circle %s: |H| at accepted points", tag);
  /* one full turn: y1 = 0 twice (x = +-R), x = XEV twice */
  check_true(T, u.nev[0] == 2, "circle %s dir %+g: two zeros of y1 (got %d)",
             tag, dirsign, u.nev[0]);
  check_true(T, u.nev[1] == 2, "circle %s dir %+g: two zeros of x-XEV (got %d)",
             tag, dirsign, u.nev[1]);
  check_true(T, u.nev[2] == 0, "circle %s dir %+g: want = 0 respected (got %d)",
             tag, dirsign, u.nev[2]);
  for (int k = 0; k < 2 && k < u.nev[0]; k++) {
    check_close(T, fabs(u.ev_y[0][k][0]), R, 1e-12, 0,
                "circle %s: event y1=0 #%d at |x| = R", tag, k);
    check_le(T, fabs(u.ev_y[0][k][1]), 1e-12, "circle %s: event #%d y1", tag,
             k);
  }
  for (int k = 0; k < 2 && k < u.nev[1]; k++) {
    check_close(T, u.ev_y[1][k][0], XEV, 1e-12, 0,
                "circle %s: event x=XEV #%d x", tag, k);
    check_close(T, fabs(u.ev_y[1][k][1]), sqrt(R * R - XEV * XEV), 1e-11, 0,
                "circle %s: event x=XEV #%d |y| on the circle", tag, k);
  }
  /* direction of travel: dir (+1,0) from the bottom of the circle is
   * counter-clockwise, so x = XEV is met first with y < 0 */
  if (u.nev[1] >= 1)
    check_true(T, (u.ev_y[1][0][1] < 0) == (dirsign > 0),
               "circle %s dir %+g: orientation kept (first x=XEV has y %s 0)",
               tag, dirsign, dirsign > 0 ? "<" : ">");
  cont_curve_free(c);
}

static void run_failing(check_tally *T) {
  circ_user u;
  memset(&u, 0, sizeof u);
  u.fail_above = 1.2345;
  cont_curve_fns F = {1, H_circle, DH_circle, NULL, 0, 3, monitor, NULL, &u};
  cont_curve *c = cont_curve_alloc(&F, NULL);
  double y0[2] = {0.0, -R}, dir[2] = {1.0, 0.0};
  int st = cont_curve_run(c, y0, dir);
  check_true(T, st == CONT_ESTEP, "failing callback: run returns CONT_ESTEP (%s)",
             cont_strerror(st));
  check_true(T, cont_curve_stop_reason(c) == CONT_CURVE_FAILED,
             "failing callback: stop reason FAILED");
  const cont_curve_failure_info *fi = cont_curve_failure(c);
  check_true(T, fi->status == CONT_ESTEP && strstr(fi->what, "minimum"),
             "failing callback: failure says '%s'", fi->what);
  check_le(T, fi->h_last, 2e-9, "failing callback: last step tried near hmin");
  const double *y = cont_curve_y(c);
  check_true(T, y[0] <= 1.2345 && y[0] > 1.2345 - 1e-6,
             "failing callback: last kept point just below the failure x = %.9f",
             y[0]);
  check_true(T, u.npts == cont_curve_npoints(c) && u.npts > 10,
             "failing callback: every accepted point was reported (%d)", u.npts);
  cont_curve_free(c);
}

/* set/iterate/test by hand: events retrievable after each iterate, max
 * points, cont_curve_correct. */
static void manual(check_tally *T) {
  circ_user u;
  memset(&u, 0, sizeof u);
  u.fail_above = INFINITY;
  cont_curve_fns F = {1, H_circle, DH_circle, NULL, 0, 3, monitor, event, &u};
  cont_curve_params par;
  cont_curve_params_default(&par);
  par.max_points = 500;
  cont_curve *c = cont_curve_alloc(&F, &par);
  double y0[2] = {0.0, -R}, dir[2] = {1.0, 0.0};
  int st = cont_curve_set(c, y0, dir), nev = 0, ok = 1;
  while (st == CONT_SUCCESS && cont_curve_test(c) == CONT_CONTINUE) {
    st = cont_curve_iterate(c);
    for (int k = 0; k < cont_curve_nevents(c); k++) {
      int which, status;
      const double *y, *t, *tf;
      cont_curve_event(c, k, &which, &status, &y, &t, &tf);
      if (status != CONT_SUCCESS || fabs(tf[which]) > 1e-12 ||
          fabs(y[0] * y[0] + y[1] * y[1] - R * R) > 1e-10 ||
          fabs(t[0] * t[0] + t[1] * t[1] - 1) > 1e-12)
        ok = 0;
      nev++;
    }
  }
  check_true(T, nev == u.nev[0] + u.nev[1] && nev == 4,
             "manual loop: %d events retrieved = %d reported", nev,
             u.nev[0] + u.nev[1]);
  check_true(T, ok, "manual loop: each event on the curve, unit tangent, its "
             "test function zero");
  cont_curve_free(c);
  par.max_points = 7;
  c = cont_curve_alloc(&F, &par);
  st = cont_curve_run(c, y0, dir);
  check_true(T, st == CONT_SUCCESS && cont_curve_stop_reason(c) ==
             CONT_CURVE_MAXPOINTS && cont_curve_npoints(c) == 7,
             "max_points = 7: stops with 7 points");
  double y[2] = {0.31, 2.2}, anchor[2] = {0.31, 0.0}, v[2] = {1.0, 0.0};
  int it = 0;
  st = cont_curve_correct(c, y, anchor, v, 0.0, &it);
  check_true(T, st == CONT_SUCCESS, "correct: converged in %d iterations", it);
  check_close(T, y[0], 0.31, 0, 1e-14, "correct: constraint x = 0.31 kept");
  check_close(T, y[1], sqrt(R * R - 0.31 * 0.31), 1e-13, 0,
              "correct: y on the circle");
  cont_curve_free(c);
}

static void bad_input(check_tally *T) {
  circ_user u;
  memset(&u, 0, sizeof u);
  u.fail_above = INFINITY;
  cont_curve_fns F = {1, H_circle, DH_circle, NULL, 0, 3, NULL, NULL, &u};
  check_true(T, cont_curve_alloc(&F, NULL) == NULL,
             "alloc refuses ntf > 0 without monitor");
  F.monitor = monitor;
  cont_curve_params par;
  cont_curve_params_default(&par);
  par.hmin = -1;
  check_true(T, cont_curve_alloc(&F, &par) == NULL, "alloc refuses hmin < 0");
  cont_curve *c = cont_curve_alloc(&F, NULL);
  double y0[2] = {0, -R}, zero[2] = {0, 0}, nan2[2] = {NAN, 0};
  check_true(T, cont_curve_set(c, y0, zero) == CONT_EINVAL,
             "set refuses a zero direction");
  check_true(T, cont_curve_set(c, nan2, y0) == CONT_EINVAL,
             "set refuses a NaN start");
  check_true(T, cont_curve_iterate(c) == CONT_EINVAL,
             "iterate before a successful set is refused");
  cont_curve_free(c);
}

/* Two test functions changing sign in the same step, the second vetoed by
 * the monitor at the accepted point: locating the first calls the monitor
 * again (which sees want[] reset to 1), and the veto must survive that.
 * (Before the fix in handle_events the veto was read after locate() and so
 * lost: the vetoed zero was located and reported.) */
#define XA 0.6129
#define XB 0.6302
typedef struct {
  int nev[2], both_steps, have_prev;
  double prev[2];
} veto_user;

static int H_plain_circle(const double *y, double *h, void *user) {
  (void)user;
  h[0] = y[0] * y[0] + y[1] * y[1] - R * R;
  return 0;
}

static int veto_monitor(const cont_curve_point *pt, double *tf, int *want,
                        void *user) {
  veto_user *u = user;
  tf[0] = pt->y[0] - XA;
  tf[1] = pt->y[0] - XB;
  if (pt->index < 0) return 0; /* location iterate */
  want[1] = 0;
  if (u->have_prev && (u->prev[0] < 0) != (tf[0] < 0) &&
      (u->prev[1] < 0) != (tf[1] < 0))
    u->both_steps++;
  u->prev[0] = tf[0];
  u->prev[1] = tf[1];
  u->have_prev = 1;
  return 0;
}
static int veto_event(const cont_curve_point *pt, int which, int status,
                      const double *tf, void *user) {
  (void)pt, (void)status, (void)tf;
  veto_user *u = user;
  u->nev[which]++;
  return 0;
}

static void veto_same_step(check_tally *T) {
  veto_user u;
  memset(&u, 0, sizeof u);
  cont_curve_fns F = {1, H_plain_circle, DH_circle, NULL, 0, 2, veto_monitor,
                      veto_event, &u};
  cont_curve_params par;
  cont_curve_params_default(&par);
  par.h0 = par.hmax = 0.3; /* steps of 0.3 >> XB - XA: both in one step */
  par.refine = 0;          /* (the step control would separate them) */
  cont_curve *c = cont_curve_alloc(&F, &par);
  double y0[2] = {0.0, -R}, dir[2] = {1.0, 0.0};
  int st = cont_curve_run(c, y0, dir);
  check_true(T, st == CONT_SUCCESS && cont_curve_stop_reason(c) ==
             CONT_CURVE_CLOSED, "veto: one closed turn (%s)", cont_strerror(st));
  check_true(T, u.both_steps == 2, "veto: both test functions changed sign "
             "within one step, twice (got %d)", u.both_steps);
  check_true(T, u.nev[0] == 2, "veto: the first zero located twice (got %d)",
             u.nev[0]);
  check_true(T, u.nev[1] == 0, "veto: the vetoed second zero never located "
             "(got %d)", u.nev[1]);
  cont_curve_free(c);
}

int main(void) {
  check_tally T = {0, 0};
  run_circle(&T, 1, 1.0);
  run_circle(&T, 1, -1.0);
  run_circle(&T, 0, 1.0);
  run_failing(&T);
  manual(&T);
  bad_input(&T);
  veto_same_step(&T);
  return check_done(&T);
}
