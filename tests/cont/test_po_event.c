/* test_po_event.c -- events on cycles: a user function of the orbit located
 * on a cycle branch (UZ) and continued in two parameters as a curve
 * (cont_po_branch_alloc2):
 *  - Bautin: "max over the orbit of x = R0" is the cycle r = R0, i.e. the
 *    line mu = R0^4 - l R0^2 in (mu, l); every row of the event curve must
 *    lie on it, and a second user event l = 1.5 is located on it;
 *  - Brusselator: "min over the orbit of x = 0.5" located on the branch in
 *    B at A = 1.17, continued in (B, A) to A = 1.2345 (a second event),
 *    must give the B found by an independent one-parameter branch at
 *    A = 1.2345 born at its own Hopf point. */
#include <math.h>
#include <stdio.h>

#include "../check.h"
#include "cont/cont_po_branch.h"
#include "po_problems.h"

typedef struct {
  int coord;     /* coordinate of the extremum */
  int use_max;   /* 1: max, 0: min */
  double level;  /* g0 = extremum - level */
  int kp;        /* g1 = p[kp] - plevel */
  double plevel;
} ev_spec;

static int events(const cont_po_orbit *o, double *g, void *user) {
  const ev_spec *e = user;
  double v = e->use_max ? cont_po_orbit_max(o, e->coord, NULL)
                        : cont_po_orbit_min(o, e->coord, NULL);
  g[0] = v - e->level;
  g[1] = o->p[e->kp] - e->plevel;
  return 0;
}

/* First special point of a type (and event index), -1 if none. */
static int find_sp(const cont_po_branch *b, int type, int which) {
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    if (sp.type == type && (which < 0 || sp.which == which)) return s;
  }
  return -1;
}

/* One-parameter branch in p_k from the Hopf point at p (x0 the equilibrium,
 * omega hint wh); returns the branch (w its workspace). */
static cont_po_branch *hopf_branch(cont_eval *E, cont_po *w, int k, const double *x0,
                                   const double *p, double wh, ev_spec *ev, double lo,
                                   double hi, int *st) {
  double qr[2], qi[2], om;
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.curve.hmax = 0.05;
  cont_po_branch *b = cont_po_branch_alloc(w, k, 2, events, ev, &bp);
  cont_po_branch_set_pbox(b, lo, hi);
  *st = cont_po_hopf_vector(E, x0, p, wh, qr, qi, &om);
  *st = *st ? *st : cont_po_branch_set_hopf(b, x0, p, om, qr, qi);
  *st = *st ? *st : cont_po_branch_run(b);
  return b;
}

static void bautin(check_tally *T) {
  double l = 1.3, R0 = 0.8731, s0 = R0 * R0, p[2] = {0.0, l}, x0[2] = {0, 0};
  ev_spec ev = {0, 1, R0, 1, 1.5};
  cont_problem P = {2, 2, bautin_f, bautin_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po *w = cont_po_alloc(E, NULL);
  int st;
  cont_po_branch *b = hopf_branch(E, w, 0, x0, p, 1.0, &ev, -0.6, 0.2, &st);
  int s = find_sp(b, CONT_PO_SP_UZ, 0);
  check_true(T, st == CONT_SUCCESS && s >= 0, "bautin: event max x = R0 located (%s)",
             cont_strerror(st));
  cont_po_special sp;
  cont_po_branch_get_special(b, s, &sp);
  check_close(T, sp.p[0], s0 * s0 - l * s0, 1e-10, 1e-12, "bautin: at mu = R0^4 - l R0^2");
  cont_po *w2 = cont_po_alloc(E, NULL);
  cont_po_branch_special_orbit(b, s, w2);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  cont_po_branch *c = cont_po_branch_alloc2(w2, 0, 1, 2, events, &ev, &bp);
  cont_po_branch_set_pbox2(c, 1.0, 1.8);
  st = cont_po_branch_set_orbit(c, +1.0);
  st = st ? st : cont_po_branch_run(c);
  check_true(T, st == CONT_SUCCESS && cont_po_branch_stop_reason(c) == CONT_CURVE_BOX,
             "bautin: event curve traced in (mu, l) to the l box (%s, %d rows)",
             cont_strerror(st), cont_po_branch_nrows(c));
  double emu = 0, eg = 0, lmax = 0;
  for (int r = 0; r < cont_po_branch_nrows(c); r++) {
    cont_po_row row;
    cont_po_branch_get_row(c, r, &row);
    emu = fmax(emu, fabs(row.p[0] - (s0 * s0 - row.p[1] * s0)));
    eg = fmax(eg, fabs(row.xmax[0] - R0));
    lmax = fmax(lmax, row.p[1]);
  }
  check_le(T, emu, 1e-9, "bautin: every row on mu = R0^4 - l R0^2");
  check_le(T, eg, 1e-10, "bautin: every row has max x = R0");
  check_true(T, lmax >= 1.8, "bautin: the curve reaches l = 1.8 (last l %.4f)", lmax);
  int s1 = find_sp(c, CONT_PO_SP_UZ, 1);
  check_true(T, s1 >= 0, "bautin: second event l = 1.5 located on the curve");
  if (s1 >= 0) {
    cont_po_branch_get_special(c, s1, &sp);
    check_close(T, sp.p[1], 1.5, 1e-12, 0, "bautin: second event at l = 1.5");
    check_close(T, sp.p[0], s0 * s0 - 1.5 * s0, 1e-9, 0, "bautin: mu there = R0^4 - 1.5 R0^2");
  }
  check_true(T, find_sp(c, CONT_PO_SP_UZ, 0) < 0, "bautin: the constraint is not reported");
  cont_po_branch_free(c);
  cont_po_free(w2);
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

static void brusselator(check_tally *T, int ntst) {
  double A1 = 1.17, A2 = 1.2345, level = 0.5;
  cont_problem P = {2, 2, bru_f, bru_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po_params cp;
  cont_po_params_default(&cp);
  cp.ntst = ntst;
  ev_spec ev = {0, 0, level, 0, A2};
  int st;
  /* B* at A2 from its own one-parameter branch */
  cont_po *wa = cont_po_alloc(E, &cp);
  double pa[2] = {A2, 1 + A2 * A2}, xa[2] = {A2, pa[1] / A2};
  cont_po_branch *ba = hopf_branch(E, wa, 1, xa, pa, A2, &ev, 1.0, pa[1] + 1.5, &st);
  int sa = find_sp(ba, CONT_PO_SP_UZ, 0);
  check_true(T, sa >= 0, "brusselator: min x = %g on the branch at A = %g", level, A2);
  cont_po_special spa;
  cont_po_branch_get_special(ba, sa, &spa);
  /* the event curve from A1 to A2 */
  cont_po *w = cont_po_alloc(E, &cp);
  double p[2] = {A1, 1 + A1 * A1}, x0[2] = {A1, p[1] / A1};
  cont_po_branch *b = hopf_branch(E, w, 1, x0, p, A1, &ev, 1.0, p[1] + 1.5, &st);
  int s = find_sp(b, CONT_PO_SP_UZ, 0);
  check_true(T, s >= 0, "brusselator: min x = %g on the branch at A = %g", level, A1);
  cont_po *w2 = cont_po_alloc(E, &cp);
  cont_po_branch_special_orbit(b, s, w2);
  cont_po_branch *c = cont_po_branch_alloc2(w2, 1, 0, 2, events, &ev, NULL);
  cont_po_branch_set_pbox2(c, 1.0, 1.4);
  st = cont_po_branch_set_orbit(c, +1.0);
  st = st ? st : cont_po_branch_run(c);
  check_true(T, st == CONT_SUCCESS, "brusselator: event curve in (B, A) (%s, %d rows)",
             cont_strerror(st), cont_po_branch_nrows(c));
  int s1 = find_sp(c, CONT_PO_SP_UZ, 1);
  check_true(T, s1 >= 0, "brusselator: A = %g located on the event curve", A2);
  if (s1 >= 0 && sa >= 0) {
    cont_po_special sp;
    cont_po_branch_get_special(c, s1, &sp);
    printf("# N = %d: B %.12f (curve) %.12f (branch), T %.12f %.12f\n", ntst, sp.p[1],
           spa.p[1], sp.T, spa.T);
    check_close(T, sp.p[1], spa.p[1], 1e-8, 0,
                "brusselator N=%d: B on the event curve = B from the branch at A = %g", ntst, A2);
    check_close(T, sp.T, spa.T, 1e-8, 0, "brusselator N=%d: and the same period", ntst);
  }
  double eg = 0;
  for (int r = 0; r < cont_po_branch_nrows(c); r++) {
    cont_po_row row;
    cont_po_branch_get_row(c, r, &row);
    eg = fmax(eg, fabs(row.xmin[0] - level));
  }
  check_le(T, eg, 1e-10, "brusselator: every row of the curve has min x = %g", level);
  cont_po_branch_free(c);
  cont_po_free(w2);
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_po_branch_free(ba);
  cont_po_free(wa);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  bautin(&T);
  /* the event value min x sits inside an interval, where collocation is
   * O(h^{m+1}) (not h^{2m}): N = 80 for agreement to 1e-8 (N = 40 differs by
   * ~3e-7 between meshes adapted along different paths) */
  brusselator(&T, 80);
  return check_done(&T);
}
