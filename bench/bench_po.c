/* bench_po.c -- speed of cycle continuation (cont_po_branch.h, engine API
 * only).
 *
 * The Bautin normal form (docs/benchmarks.md), l = 1.3: the cycle branch from the
 * Hopf point mu = 0 through the fold of cycles (located) to mu = 0.2, with
 * Floquet multipliers at every point; repeated for at least min_seconds.
 * Printed: accepted points per second for N = 20, 40, 80 intervals (m = 4),
 * each with the analytic vector-field Jacobian and with the engine's
 * finite-difference fallback (the in-run baseline), and the linear-algebra
 * path of the tracer (dense LAPACK LU or sparse UMFPACK, par.sparse).  The
 * located LPC parameter is printed as a check (exact: -l^2/4 = -0.4225).
 *
 * Usage: bench_po [min_seconds]   (default 1.0) */
#include <stdio.h>
#include <stdlib.h>

#include "../tests/cont/po_problems.h"
#include "bench_timing.h"
#include "cont/cont_po_branch.h"

/* One full branch; returns the number of rows and the LPC parameter. */
static int one_branch(cont_eval *E, int N, int sparse, double *lpc) {
  cont_po_params cp;
  cont_po_params_default(&cp);
  cp.ntst = N;
  cont_po *w = cont_po_alloc(E, &cp);
  cont_po_branch_params bp;
  cont_po_branch_params_default(&bp);
  bp.curve.hmax = 0.05;
  bp.sparse = sparse;
  cont_po_branch *b = cont_po_branch_alloc(w, 0, 0, NULL, NULL, &bp);
  double p[2] = {0.0, 1.3}, x0[2] = {0, 0}, qr[2], qi[2], om;
  cont_po_branch_set_pbox(b, -0.6, 0.2);
  int st = cont_po_hopf_vector(E, x0, p, 1.0, qr, qi, &om);
  st = st ? st : cont_po_branch_set_hopf(b, x0, p, om, qr, qi);
  st = st ? st : cont_po_branch_run(b);
  int rows = st ? -1 : cont_po_branch_nrows(b);
  *lpc = 0.0;
  for (int s = 0; s < cont_po_branch_nspecial(b); s++) {
    cont_po_special sp;
    cont_po_branch_get_special(b, s, &sp);
    if (sp.type == CONT_PO_SP_LPC) *lpc = sp.p[0];
  }
  cont_po_branch_free(b);
  cont_po_free(w);
  return rows;
}

static double rate(cont_eval *E, int N, int sparse, double tmin, double *lpc, int *rows) {
  double t0 = bench_now(), t;
  long total = 0;
  do {
    int r = one_branch(E, N, sparse, lpc);
    if (r < 0) return -1;
    total += r, *rows = r;
    t = bench_now() - t0;
  } while (t < tmin);
  return total / t;
}

int main(int argc, char **argv) {
  double tmin = argc > 1 ? atof(argv[1]) : 1.0;
  cont_problem Pa = {2, 2, bautin_f, bautin_jac, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_problem Pf = {2, 2, bautin_f, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL, NULL};
  cont_eval *Ea = cont_eval_alloc(&Pa, NULL), *Ef = cont_eval_alloc(&Pf, NULL);
  printf("# Bautin l = 1.3, cycle branch from Hopf through the LPC, m = 4\n");
  printf("N\tpath\tjacobian\trows\tpoints_per_s\tLPC_mu\n");
  for (int N = 20; N <= 80; N *= 2)
    for (int sparse = 0; sparse < 2; sparse++) {
      double lpc_a, lpc_f;
      int ra = 0, rf = 0;
      double a = rate(Ea, N, sparse, tmin, &lpc_a, &ra);
      double f = rate(Ef, N, sparse, tmin, &lpc_f, &rf);
      const char *path = sparse ? "sparse" : "dense";
      printf("%d\t%s\tanalytic\t%d\t%.1f\t%.12f\n", N, path, ra, a, lpc_a);
      printf("%d\t%s\tfinite-diff\t%d\t%.1f\t%.12f\n", N, path, rf, f, lpc_f);
    }
  cont_eval_free(Ea);
  cont_eval_free(Ef);
  return 0;
}
