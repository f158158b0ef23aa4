/* test_po_pdns.c -- period doubling and Neimark-Sacker on cycle branches
 * (n = 3), on systems built so that the multipliers are known in closed
 * form.  The cycle is the unit circle r = 1, z = 0 in (x, y, z), travelled
 * at angular speed c; the transverse coordinates u = (r - 1, z) obey
 *   PD system:  u' = [R(th/2) D R(-th/2) + (c/2) J] u,  D = diag(a, b):
 *               in the frame turning by th/2 (a Moebius band) v' = D v, so
 *               after one period T = 2 pi/c, u(T) = R(pi) e^{DT} u(0) and the
 *               multipliers are -e^{aT}, -e^{bT} (PD at a = 0);
 *   NS system:  u' = [[a, -w2], [w2, a]] u, c = 1: multipliers
 *               e^{2 pi a} e^{+-2 pi i w2} (NS at a = 0, angle 2 pi w2).
 * p = (a, b); c = 1 + 0.3 a for the PD system so the period changes along
 * the branch. */
#include <math.h>
#include <stdio.h>

#include "../check.h"
#include "cont/cont_po_branch.h"
#include "po_problems.h"

static const double W2 = 0.2371;

/* (x, y, z)' from (rho', z') and th' = c on the circle coordinates. */
static void assemble(const double *x, double drho, double dz, double c, double *f) {
  double r = hypot(x[0], x[1]), cs = x[0] / r, sn = x[1] / r;
  f[0] = drho * cs - r * sn * c;
  f[1] = drho * sn + r * cs * c;
  f[2] = dz;
}

static int pd_f(const double *x, const double *p, double *f, void *u) {
  int twist = *(const int *)u;
  double r = hypot(x[0], x[1]), cs = x[0] / r, sn = x[1] / r, rho = r - 1, z = x[2];
  double a = p[0], b = p[1], drho, dz, c;
  if (twist) {
    c = 1 + 0.3 * a;
    double h = 0.5 * (a + b), d = 0.5 * (a - b);
    /* R(th/2) D R(-th/2) = h I + d [[cos th, sin th], [sin th, -cos th]]; J/2 c */
    drho = (h + d * cs) * rho + d * sn * z - 0.5 * c * z;
    dz = d * sn * rho + (h - d * cs) * z + 0.5 * c * rho;
  } else {
    c = 1.0;
    drho = a * rho - W2 * z;
    dz = W2 * rho + a * z;
  }
  assemble(x, drho, dz, c, f);
  return 0;
}

/* x(s) on the unit circle */
static int unit_circle(double s, double *x, void *user) {
  (void)user;
  x[0] = cos(2 * PO_PI * s), x[1] = sin(2 * PO_PI * s), x[2] = 0.0;
  return 0;
}

static int find_sp(const cont_po_branch *b, int type) {
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    if (sp.type == type) return s;
  }
  return -1;
}

static int count_sp(const cont_po_branch *b, int type) {
  int k = 0;
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    k += sp.type == type;
  }
  return k;
}

static void run(check_tally *T, int twist, double dir) {
  double p[2] = {dir > 0 ? -0.2137 : 0.1713, -0.4};
  const char *tag = twist ? "PD" : "NS";
  cont_problem P = {3, 2, pd_f, NULL, NULL, NULL, 0, NULL, NULL, &twist, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_po_params cp;
  cont_po_params_default(&cp);
  cp.ntst = 30;
  cont_po *w = cont_po_alloc(E, &cp);
  double c = twist ? 1 + 0.3 * p[0] : 1.0;
  int st = cont_po_init(w, unit_circle, NULL, 2 * PO_PI / c * 1.02, p);
  st = st ? st : cont_po_solve(w, NULL);
  check_true(T, st == CONT_SUCCESS, "%s dir %+g: cycle found (%s)", tag, dir, cont_strerror(st));
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.curve.hmax = 0.05;
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 0, NULL, NULL, &bp);
  cont_po_branch_set_pbox(b, -0.25, 0.2);
  st = st ? st : cont_po_branch_set_orbit(b, dir);
  st = st ? st : cont_po_branch_run(b);
  check_true(T, st == CONT_SUCCESS && cont_po_branch_stop_reason(b) == CONT_CURVE_BOX,
             "%s dir %+g: branch to the box (%s)", tag, dir, cont_strerror(st));
  int type = twist ? CONT_PO_SP_PD : CONT_PO_SP_NS, other = twist ? CONT_PO_SP_NS : CONT_PO_SP_PD;
  check_true(T, count_sp(b, type) == 1 && count_sp(b, other) == 0 &&
                    count_sp(b, CONT_PO_SP_LPC) == 0,
             "%s dir %+g: exactly one %s, nothing else", tag, dir, tag);
  int s = find_sp(b, type);
  if (s >= 0) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    check_close(T, sp.p[0], 0.0, 0, 1e-8, "%s dir %+g: located at a = 0", tag, dir);
    check_close(T, sp.T, 2 * PO_PI, 1e-9, 0, "%s dir %+g: period 2 pi there", tag, dir);
    double best = INFINITY, arg = 0;
    for (int i = 0; i < 3; i++) {
      if (i == sp.itriv) continue;
      double target_re = twist ? -1.0 : cos(2 * PO_PI * W2);
      double d = fabs(sp.mu_re[i] - target_re);
      if (d < best) best = d, arg = atan2(fabs(sp.mu_im[i]), sp.mu_re[i]);
    }
    check_le(T, best, 1e-7, "%s dir %+g: critical multiplier %s", tag, dir,
             twist ? "-1" : "on the unit circle");
    if (!twist)
      check_close(T, arg, 2 * PO_PI * W2, 1e-7, 0, "NS dir %+g: multiplier angle 2 pi w2", dir);
  }
  /* closed-form multipliers at the last row's parameter */
  cont_po_row row;
  cont_po_branch_get_row(b, cont_po_branch_nrows(b) - 1, &row);
  double re[3], im[3];
  int itr;
  cont_po_floquet(w, re, im, &itr, NULL);
  double a = cont_po_p(w)[0], Tp = cont_po_period(w), prod = 1;
  for (int i = 0; i < 3; i++)
    if (i != itr) prod *= hypot(re[i], im[i]);
  double want = twist ? exp((a - 0.4) * Tp) : exp(4 * PO_PI * a);
  check_close(T, prod, want, 1e-8, 0, "%s dir %+g: |mu1 mu2| closed form at a = %.4f", tag,
              dir, a);
  check_close(T, Tp, 2 * PO_PI / (twist ? 1 + 0.3 * a : 1.0), 1e-10, 0,
              "%s dir %+g: period 2 pi/c", tag, dir);
  cont_po_branch_free(b);
  cont_po_free(w);
  cont_eval_free(E);
}

int main(void) {
  check_tally T = {0, 0};
  run(&T, 1, +1.0);
  run(&T, 1, -1.0);
  run(&T, 0, +1.0);
  run(&T, 0, -1.0);
  return check_done(&T);
}
