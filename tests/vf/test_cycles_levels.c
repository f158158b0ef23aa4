/* test_cycles_levels.c -- the cycles of `vf_cycles` on the qs-cubic level
 * (continued in the s chart from a Hopf point or an integrated orbit)
 * against the same cycles computed independently by `qs_cycles.h`
 * (collocation of the Cartesian field of the complex amplitude, started
 * from an integrated attractor): period and nontrivial multiplier at one
 * shear of a swinging and of a tumbling branch (V* 0.9, eta_in* 3.517). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vesflow/cycles.h"
#include "vesflow/qs_cycles.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

typedef struct {
  const char *what;
  int kind;
  double from, to, at; /* branch range in shear; the compared shear */
  double z0[2];        /* qs_cycles' start of the integration */
  int winding;
} level_case;

/* The row of the branch located at shear c->at (params.at_values). */
static int branch_row_at(const vf_shape_table *tab, const vf_params *p, const level_case *c,
                         vf_cycles_row *out) {
  vf_cycles_params par;
  vf_cycles_params_default(&par);
  par.at_values = &c->at;
  par.n_at_values = 1;
  int st;
  char msg[256] = "";
  vf_cycles *w = vf_cycles_alloc(tab, p, VF_PAR_SHEAR, c->from, c->to, c->kind, &par, &st,
                                 msg, sizeof msg);
  if (!w) return st;
  st = vf_cycles_run(w);
  int found = 0;
  for (size_t i = 0; i < vf_cycles_nrows(w) && !found; i++) {
    const vf_cycles_row *r = vf_cycles_get_row(w, i);
    if (r->at_value == 0) *out = *r, found = 1;
  }
  vf_cycles_free(w);
  return st != VF_SUCCESS ? st : (found ? VF_SUCCESS : VF_EFAILED);
}

static void check_case(check_tally *T, const vf_shape_table *tab, vf_params p,
                       vf_qsc *q, const level_case *c) {
  vf_cycles_row r = {0};
  int st = branch_row_at(tab, &p, c, &r);
  check_true(T, st == VF_SUCCESS, "%s: vf_cycles row at shear %g (%s)", c->what, c->at,
             vf_strerror(st));
  if (st != VF_SUCCESS) return;
  check_close(T, r.param, c->at, 1e-12, 0, "%s: the row is at the requested shear", c->what);
  vf_qsc_cycle cy;
  st = vf_qsc_solve(q, p.eta_in, c->at, c->z0, &cy);
  check_true(T, st == VF_SUCCESS && cy.winding == c->winding,
             "%s: qs_cycles cycle, winding %d (got %d)", c->what, c->winding, cy.winding);
  if (st != VF_SUCCESS) return;
  check_close(T, r.period, cy.T, 1e-10, 0, "%s: period (tau) = qs_cycles'", c->what);
  check_close(T, r.mu, cy.mu, 1e-9, 1e-12, "%s: multiplier = qs_cycles'", c->what);
  check_true(T, r.winding == c->winding, "%s: winding %d", c->what, r.winding);
}

int main(void) {
  check_tally T = {0, 0};
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(0.9, NULL, &st);
  vf_params p;
  vf_params_default(&p);
  p.vstar = 0.9, p.eta_in = 3.517, p.shear = 1.0;
  p.level = VF_MODEL_QS_CUBIC;
  vf_qsc *q = tab ? vf_qsc_alloc(tab, &p, NULL, &st) : NULL;
  if (!q) {
    check_true(&T, 0, "table and qs_cycles workspace");
    return check_done(&T);
  }
  const level_case cases[2] = {
      {"swinging (from the Hopf point)", VF_CYC_SWINGING, 1.1931, 1.4, 1.2385, {0.3, -0.3}, 0},
      {"tumbling (from the orbit at 0.4517)", VF_CYC_TUMBLING, 0.4517, 0.3, 0.4213, {0.3, -0.3},
       1},
  };
  for (int i = 0; i < 2; i++) check_case(&T, tab, p, q, &cases[i]);
  vf_qsc_free(q);
  vf_shape_table_free(tab);
  return check_done(&T);
}
