/* test_energy.c -- bending energy and surface integrals (docs/model.md 3-4). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/energy.h"
#include "vesflow/geometry.h"
#include "vesflow/status.h"

#define PI 3.14159265358979323846

static double F_of(const vf_surface_quad *w, double a1, double a2, double a3) {
  vf_surface_integrals si;
  vf_surface_quad_eval(w, a1, a2, a3, &si);
  return si.F;
}

int main(void) {
  check_tally t = {0, 0};
  int st;
  vf_surface_quad *w = vf_surface_quad_alloc(64, 64, &st);
  check_true(&t, w && st == VF_SUCCESS, "alloc 64 x 64 rule");
  check_close(&t, F_of(w, 2.385, 2.385, 2.385) / (8 * PI), 1.0, 1e-14, 0, "sphere F = 8 pi kappa");
  check_close(&t, F_of(w, 2, 1, 1) / (8 * PI), 1.2295998, 0, 5e-8, "2:1:1 prolate F/8pi (docs/model.md 3)");
  check_close(&t, F_of(w, 2, 2, 1) / (8 * PI), 1.3450432, 0, 5e-8, "2:2:1 oblate F/8pi (docs/model.md 3)");
  check_close(&t, F_of(w, 3, 2, 1) / (8 * PI), 1.6889862, 0, 5e-8, "3:2:1 F/8pi (docs/model.md 3)");
  /* scale invariance and axis permutation (the rule is not symmetric under
   * permutations, so agreement is a genuine check of convergence) */
  double f321 = F_of(w, 3, 2, 1);
  check_close(&t, F_of(w, 0.3, 0.2, 0.1), f321, 1e-14, 0, "F scale invariant");
  check_close(&t, F_of(w, 1, 3, 2), f321, 1e-13, 0, "F invariant under axis permutation (1,3,2)");
  check_close(&t, F_of(w, 2, 1, 3), f321, 1e-13, 0, "F invariant under axis permutation (2,1,3)");
  /* spectral convergence: error drops by orders of magnitude per doubling */
  vf_surface_quad *w8 = vf_surface_quad_alloc(8, 8, &st);
  vf_surface_quad *w16 = vf_surface_quad_alloc(16, 16, &st);
  vf_surface_quad *w37 = vf_surface_quad_alloc(37, 41, &st);
  vf_surface_quad *w128 = vf_surface_quad_alloc(128, 128, &st);
  double a = 1.0, b = 0.4127, c = 0.6173;
  double ref = F_of(w128, a, b, c);
  double e8 = fabs(F_of(w8, a, b, c) - ref), e16 = fabs(F_of(w16, a, b, c) - ref);
  double e37 = fabs(F_of(w37, a, b, c) - ref);
  check_le(&t, e16, 1e-2 * e8, "spectral: error(16) < 1e-2 error(8)");
  check_le(&t, e37 / ref, 1e-13, "odd orders (37 x 41) converged to 1e-13 relative");
  check_close(&t, F_of(w, a, b, c), ref, 1e-14, 0, "64 vs 128 points agree");
  /* area by the same rule vs Carlson's closed form */
  vf_surface_integrals si;
  vf_ellipsoid g;
  vf_surface_quad_eval(w, 1.0, b, c, &si);
  vf_ellipsoid_eval(1.0, b, c, &g);
  check_close(&t, si.area, g.area, 1e-14, 0, "quadrature area = 4 pi abc R_G");
  /* phi integrals on the sphere: n1^2 + n2^2 integrates to 2/3 of the area,
   * n1^2 n2^2 to 1/15: dev = 2[2 - 4/3 + 2/15] S, full = 2[2 - 4/3 + 4/15] S */
  vf_surface_quad_eval(w, 1.37, 1.37, 1.37, &si);
  double S = 4 * PI * 1.37 * 1.37;
  check_close(&t, si.phi_dev, 2 * (2 - 4.0 / 3 + 2.0 / 15) * S, 1e-14, 0, "sphere oint phi_dev");
  check_close(&t, si.phi_full, 2 * (2 - 4.0 / 3 + 4.0 / 15) * S, 1e-14, 0, "sphere oint phi_full");
  double F;
  check_true(&t, vf_bending_energy(2, 1, 1, &F) == VF_SUCCESS, "convenience vf_bending_energy");
  check_close(&t, F / (8 * PI), 1.2295998, 0, 5e-8, "convenience 2:1:1");
  /* bad input */
  check_true(&t, vf_surface_quad_alloc(2, 64, &st) == NULL && st == VF_EINVAL, "nu = 2 -> EINVAL");
  check_true(&t, vf_surface_quad_eval(w, 1, -1, 1, &si) == VF_EINVAL, "negative axis -> EINVAL");
  check_true(&t, vf_surface_quad_eval(w, 1, NAN, 1, &si) == VF_EINVAL, "NaN axis -> EINVAL");
  check_true(&t, vf_surface_quad_eval(w, 1, 1e-5, 1, &si) == VF_EINVAL, "needle axis -> EINVAL");
  vf_surface_quad_free(w);
  vf_surface_quad_free(w8);
  vf_surface_quad_free(w16);
  vf_surface_quad_free(w37);
  vf_surface_quad_free(w128);
  return check_done(&t);
}
