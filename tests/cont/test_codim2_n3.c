/* test_codim2_n3.c -- the general-n path (bialternate product of size
 * n(n-1)/2 = 3, invariant-plane kappa, full eigenvectors for l1) on a
 * rotated, padded Bogdanov-Takens normal form:
 *   x = R xi,  xi = (u, v, z),  u' = v,  v' = b1 + b2 u + u^2 + s u v,
 *   z' = -2.3 z,
 * with R a fixed rotation, so the Jacobian is full.  Rotations keep
 * <q,q> = 1, hence l1 (Kuznetsov normalisation), omega, the curves in
 * (b1, b2) and the BT coefficients (up to the orientation of q0) are those
 * of the planar normal form: Hopf b1 = 0, omega^2 = -b2, l1 = s/4 at
 * b2 = -1; fold b1 = b2^2/4; BT at the origin with a b = s, |a| = |b| = 1. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "cont/cont_codim1.h"
#include "cont/cont_codim2.h"
#include "cont/cont_status.h"

typedef struct {
  double s;
  double R[9]; /* column-major rotation */
} rot_data;

/* R = Rz(0.7) Ry(-0.4) Rx(1.1) */
static void make_rotation(double *R) {
  double a = 1.1, b = -0.4, c = 0.7;
  double Rx[9] = {1, 0, 0, 0, cos(a), sin(a), 0, -sin(a), cos(a)};
  double Ry[9] = {cos(b), 0, -sin(b), 0, 1, 0, sin(b), 0, cos(b)};
  double Rz[9] = {cos(c), sin(c), 0, -sin(c), cos(c), 0, 0, 0, 1};
  double T[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < 3; k++) s += Ry[i + 3 * k] * Rx[k + 3 * j];
      T[i + 3 * j] = s;
    }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < 3; k++) s += Rz[i + 3 * k] * T[k + 3 * j];
      R[i + 3 * j] = s;
    }
}

static int rot_f(const double *x, const double *p, double *f, void *user) {
  const rot_data *d = user;
  const double *R = d->R;
  double xi[3], g[3];
  for (int i = 0; i < 3; i++) /* xi = R^T x */
    xi[i] = R[0 + 3 * i] * x[0] + R[1 + 3 * i] * x[1] + R[2 + 3 * i] * x[2];
  g[0] = xi[1];
  g[1] = p[0] + p[1] * xi[0] + xi[0] * xi[0] + d->s * xi[0] * xi[1];
  g[2] = -2.3 * xi[2];
  for (int i = 0; i < 3; i++)
    f[i] = R[i] * g[0] + R[i + 3] * g[1] + R[i + 6] * g[2];
  return 0;
}

/* u = first normal-form coordinate of x */
static double u_of(const rot_data *d, const double *x) {
  return d->R[0] * x[0] + d->R[1] * x[1] + d->R[2] * x[2];
}

static int find_special(const cont_curve2 *W, int label, cont_curve2_record *r) {
  for (int i = 0; i < cont_curve2_nspecial(W); i++) {
    cont_curve2_special(W, i, r);
    if (r->label == label && r->status == CONT_SUCCESS) return 1;
  }
  return 0;
}

static void run(check_tally *T, double s) {
  rot_data d;
  d.s = s;
  make_rotation(d.R);
  cont_problem P = {0};
  P.n = 3;
  P.np = 2;
  P.f = rot_f;
  P.user = &d;
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.stop_at_bt = 0;
  cont_curve2 *H = cont_curve2_alloc(&P, CONT_CURVE2_HOPF, 0, 1, &par);
  cont_curve2 *F = cont_curve2_alloc(&P, CONT_CURVE2_FOLD, 0, 1, NULL);
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_codim1 *C1 = E ? cont_codim1_alloc(E, NULL) : NULL;
  check_true(T, H && F && E && C1, "n=3 s=%+g: workspaces", s);
  if (!H || !F || !E || !C1) return;
  cont_curve2_set_box(H, 4, -2.0, 1.2);
  cont_curve2_set_box(F, 4, -2.0, 1.2);
  cont_curve2_record r;

  /* Hopf curve from b2 = -1 with the eigenvector given: q = R (1, i, 0)/sqrt2 */
  double x0[3] = {0, 0, 0}, p0[2] = {0.0, -1.0}, q[6];
  for (int i = 0; i < 3; i++) {
    q[i] = d.R[i];         /* real part: R e1 */
    q[i + 3] = d.R[i + 3]; /* imaginary part: R e2 */
  }
  int st = cont_curve2_run(H, x0, p0, q, +1);
  check_true(T, st == CONT_SUCCESS, "n=3 s=%+g: Hopf curve runs (%s)", s,
             cont_strerror(st));
  cont_curve2_point(H, 0, &r);
  check_close(T, r.l1, s / 4, 1e-3, 0, "n=3 s=%+g: l1 = s/4 at b2 = -1", s);
  double err = 0.0, lerr = 0.0;
  int nh = 0, nns = 0, bad = 0, ncmp = 0;
  for (int i = 0; i < cont_curve2_npoints(H); i++) {
    cont_curve2_point(H, i, &r);
    err = fmax(err, fabs(r.p1) + fabs(u_of(&d, r.x)) + fabs(r.kappa + r.p2));
    if (r.label == CONT_CD2_H) {
      nh++;
      bad += r.p2 > 0;
      double om, l1, pp[2] = {r.p1, r.p2};
      if (r.p2 < -0.2 &&
          cont_hopf_l1(C1, r.x, pp, r.omega, &om, &l1) == CONT_SUCCESS) {
        lerr = fmax(lerr, fabs(l1 - r.l1) / fabs(l1));
        ncmp++;
      }
    } else if (r.label == CONT_CD2_NS) {
      nns++;
      bad += r.p2 < 0;
    }
  }
  check_le(T, err, 1e-8, "n=3 s=%+g: Hopf curve b1 = 0, u = 0, kappa = -b2",
           s);
  check_true(T, nh > 5 && nns > 5 && bad == 0, "n=3 s=%+g: %d H (b2 < 0), %d "
             "NS (b2 > 0), %d mislabelled", s, nh, nns, bad);
  check_true(T, ncmp > 3, "n=3 s=%+g: l1 compared at %d points", s, ncmp);
  check_le(T, lerr, 1e-6, "n=3 s=%+g: l1 = codim-1 routine's (dgeev "
           "eigenvectors)", s);
  check_true(T, find_special(H, CONT_CD2_BT, &r), "n=3 s=%+g: BT on Hopf "
             "curve", s);
  check_close(T, r.p1, 0.0, 0, 1e-6, "n=3 s=%+g: BT b1", s);
  check_close(T, r.p2, 0.0, 0, 1e-6, "n=3 s=%+g: BT b2", s);
  check_close(T, r.nf1 * r.nf2, s, 1e-6, 0, "n=3 s=%+g: BT a b = s", s);
  check_close(T, fabs(r.nf1), 1.0, 1e-6, 0, "n=3 s=%+g: BT |a| = 1", s);
  check_true(T, !find_special(H, CONT_CD2_GH, &r), "n=3 s=%+g: no GH", s);

  /* fold curve through BT */
  double u = 0.5, xf[3], pf[2] = {0.25, -1.0};
  for (int i = 0; i < 3; i++) xf[i] = d.R[i] * u;
  st = cont_curve2_run(F, xf, pf, NULL, -1);
  check_true(T, st == CONT_SUCCESS, "n=3 s=%+g: fold curve runs", s);
  err = 0.0;
  for (int i = 0; i < cont_curve2_npoints(F); i++) {
    cont_curve2_point(F, i, &r);
    err = fmax(err, fabs(r.p1 - r.p2 * r.p2 / 4) + fabs(u_of(&d, r.x) + r.p2 / 2));
  }
  check_le(T, err, 1e-8, "n=3 s=%+g: fold curve b1 = b2^2/4", s);
  check_true(T, find_special(F, CONT_CD2_BT, &r) && fabs(r.p1) < 1e-6 &&
                    fabs(r.p2) < 1e-6,
             "n=3 s=%+g: BT on the fold curve at the origin", s);
  cont_codim1_free(C1);
  cont_eval_free(E);
  cont_curve2_free(F);
  cont_curve2_free(H);
}

int main(void) {
  check_tally T = {0, 0};
  run(&T, +1.0);
  run(&T, -1.0);
  return check_done(&T);
}
