/* bench_cont2.c -- two-parameter continuation speed on ab in (Da, B):
 * time to trace the fold curve (from the B = 17 fold, both directions) and
 * the Hopf curve (from the B = 14 Hopf point, both directions; the Da-down
 * half stops at BT) inside Da in [1e-3, 1], B in [5, 40], Newton tolerance
 * 1e-10 (tol_res and tol_step), with exact B, C and with finite-difference
 * B, C.  Prints the points of both halves (accepted points plus the
 * located special points, each of which costs a location), the located
 * special points, the seconds per full trace (median of REPS repetitions)
 * and points per second.
 * Usage: bench_cont2 [reps]   (default 20) */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>
#include <time.h>

#include "cont/cont_codim2.h"
#include "cont/cont_status.h"
#include "../tests/cont/ab_problem.h"

enum { P_DA, P_B, P_BETA, NP };


static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Trace both directions; returns accepted+located points, specials. */
static int trace(cont_curve2 *W, const double *x, const double *p, int *nsp) {
  int pts = 0;
  *nsp = 0;
  for (int dir = -1; dir <= 1; dir += 2) {
    int st = cont_curve2_run(W, x, p, NULL, dir);
    if (st) {
      fprintf(stderr, "run failed: %s\n", cont_strerror(st));
      return -1;
    }
    pts += cont_curve2_npoints(W);
    *nsp += cont_curve2_nspecial(W);
  }
  return pts;
}

int main(int argc, char **argv) {
  /* argument: repetitions (default 20); --quick = 3 */
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  int reps = quick ? 3 : argc > 1 ? atoi(argv[1]) : 20;
  if (reps < 1 || reps > 10000) {
    fprintf(stderr, "usage: bench_cont2 [reps 1..10000]\n");
    return 2;
  }
  double *t = malloc(sizeof(double) * reps);
  if (!t) return 1;
  cont_curve2_params par;
  cont_curve2_params_default(&par);
  par.curve.tol_res = 1e-10;
  par.curve.tol_step = 1e-10;
  double B = 17.0, u1 = 0.5 * (1 - sqrt(1 - 16 / B));
  double xf[2] = {u1, B * u1 / 4}, pf[NP] = {u1 * exp(-B * u1 / 4) / (1 - u1), B, 3};
  double xh[2] = {0.4059553721, 14 * 0.4059553721 / 4}, ph[NP] = {0.1650420453, 14, 3};
  printf("# bench_cont2: ab in (Da, B), box Da [1e-3,1] B [5,40], Newton tol "
         "1e-10, median of %d reps\n", reps);
  printf("curve\tderivs\tpoints\tspecial\tseconds\tpoints_per_s\n");
  for (int exact = 1; exact >= 0; exact--) {
    cont_problem P = {0};
    P.n = 2;
    P.np = NP;
    P.f = ab_f;
    P.jac = ab_jac;
    if (exact) {
      P.B = ab_B;
      P.C = ab_C;
    }
    for (int kind = CONT_CURVE2_FOLD; kind <= CONT_CURVE2_HOPF; kind++) {
      cont_curve2 *W = cont_curve2_alloc(&P, kind, P_DA, P_B, &par);
      if (!W) return 1;
      cont_curve2_set_box(W, 2, 1e-3, 1.0);
      cont_curve2_set_box(W, 3, 5.0, 40.0);
      const double *x = kind == CONT_CURVE2_FOLD ? xf : xh;
      const double *p = kind == CONT_CURVE2_FOLD ? pf : ph;
      int pts = 0, nsp = 0;
      for (int r = 0; r < reps; r++) {
        double t0 = now();
        pts = trace(W, x, p, &nsp);
        t[r] = now() - t0;
        if (pts < 0) return 1;
      }
      qsort(t, reps, sizeof(double), cmp);
      double med = t[reps / 2];
      printf("%s\t%s\t%d\t%d\t%.3e\t%.0f\n",
             kind == CONT_CURVE2_FOLD ? "fold" : "hopf", exact ? "exact" : "fd",
             pts, nsp, med, pts / med);
      cont_curve2_free(W);
    }
  }
  free(t);
  return 0;
}
