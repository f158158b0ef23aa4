/* test_continue_boundary_slow.c -- one-parameter continuation (vf_continue)
 * against the two-parameter boundary curves (vf_bd) on shear lines.
 *
 * For V* 0.78, 0.85, 0.90, 0.95 in the eta_in plane (eta_mb = 0) and V*
 * 0.78, 0.90 in the eta_mb plane (eta_in = 1), each with both f3 readings,
 * the fold and Hopf curves of vf_bd are traced over shear [0.05, 2e6],
 * viscosity [0, 10].  On every shear line 10^(k/8), k = -8..16, and 1e6
 * the reference points are the curves' crossings of the line: each chord
 * of a curve that crosses the line is corrected onto the curve with ln
 * shear held at the line by the engine's corrector cont_curve2_correct (a
 * curve2 workspace of its own on the model's problem); Hopf crossings with
 * kappa = omega^2 <= 0 are neutral saddles and are not Hopf points.  Then
 * vf_continue runs along the line from viscosity 0 to 10 and from 10 to 0
 * with its defaults; each direction must report exactly the reference
 * points: every reference fold / Hopf point matched by a located and
 * polished special point of the same kind within 1e-9 (1 + visc) in the
 * viscosity (and 1e-5 in alpha_D: the same fixed point), none extra (no
 * other LP, HB or BP), every branch ended
 * normally.  Points within 1e-6 of the viscosity edges are not compared
 * (whether a point exactly on the edge counts is a matter of rounding). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cont/cont_codim2.h"
#include "cont/cont_status.h"
#include "vesflow/boundary.h"
#include "vesflow/continue.h"
#include "vesflow/problem.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

#define VISC_LO 0.0
#define VISC_HI 10.0
#define EDGE 1e-6
#define MATCH_TOL 1e-9
/* the same fixed point: alpha_D at a fold is determined to ~sqrt(tol) only */
#define ALPHA_TOL 1e-5
#define MAX_REF 64

typedef struct {
  int kind; /* VF_BD_FOLD or VF_BD_HOPF */
  double visc, alpha;
} ref_point;

typedef struct {
  double vstar;
  vf_bd_plane plane;
  vf_f3_reading f3;
} config;

typedef struct {
  vf_problem *pr;
  cont_problem P;
  double p_lo[VF_PROBLEM_NP];
  cont_curve2 *W[3]; /* indexed by vf_bd_kind */
} corrector;

static const char *kind_name(int kind) { return kind == VF_BD_FOLD ? "LP" : "HB"; }

static int corrector_init(corrector *c, const vf_shape_table *tab, const vf_params *base,
                          vf_param_id vid) {
  vf_problem_params pp;
  vf_problem_params_default(&pp);
  pp.per_shear = 1;
  c->pr = vf_problem_alloc(tab, base, &pp, NULL);
  if (!c->pr || vf_problem_set_log(c->pr, VF_PAR_SHEAR, 1) != VF_SUCCESS) return -1;
  c->P = *vf_problem_cont(c->pr);
  for (int k = 0; k < VF_PROBLEM_NP; k++) c->p_lo[k] = -INFINITY;
  c->p_lo[vid] = 0.0; /* one-sided parameter derivatives at visc = 0 */
  c->P.p_lo = c->p_lo;
  cont_curve2_params cp;
  cont_curve2_params_default(&cp);
  cp.curve.tol_res = 1e-13;
  cp.curve.tol_step = 1e-13;
  cp.curve.newton_maxit = 20;
  cp.jp_step = 1e-6;
  c->W[VF_BD_FOLD] = cont_curve2_alloc(&c->P, CONT_CURVE2_FOLD, vid, VF_PAR_SHEAR, &cp);
  c->W[VF_BD_HOPF] = cont_curve2_alloc(&c->P, CONT_CURVE2_HOPF, vid, VF_PAR_SHEAR, &cp);
  double p[VF_PROBLEM_NP];
  vf_problem_param_vector(c->pr, p);
  if (!c->W[1] || !c->W[2]) return -1;
  cont_curve2_set_fixed(c->W[VF_BD_FOLD], p);
  cont_curve2_set_fixed(c->W[VF_BD_HOPF], p);
  return 0;
}

static void corrector_free(corrector *c) {
  cont_curve2_free(c->W[VF_BD_FOLD]);
  cont_curve2_free(c->W[VF_BD_HOPF]);
  vf_problem_free(c->pr);
}

static int add_unique(ref_point *out, size_t *n, const ref_point *r) {
  for (size_t i = 0; i < *n; i++)
    if (out[i].kind == r->kind && fabs(out[i].visc - r->visc) <= 1e-8 * (1.0 + r->visc) &&
        fabs(out[i].alpha - r->alpha) <= 1e-5)
      return 0;
  if (*n >= MAX_REF) return -1;
  out[(*n)++] = *r;
  return 0;
}

/* The crossing of chord (a, b) of a curve with ln shear = u, corrected. */
static int correct_crossing(corrector *c, const vf_shape_table *tab, const vf_bd_point *a,
                            const vf_bd_point *b, double u, ref_point *r, int *keep) {
  double ua = log(a->shear), ub = log(b->shear), t = ua == ub ? 0.0 : (u - ua) / (ub - ua);
  double y[4] = {a->s + t * (b->s - a->s), a->theta + t * (b->theta - a->theta),
                 a->visc + t * (b->visc - a->visc), u};
  cont_curve2_record rec;
  int st = cont_curve2_correct(c->W[a->kind], y, 3, u, &rec, NULL);
  *keep = 0;
  if (st != CONT_SUCCESS) return st;
  r->kind = a->kind;
  r->visc = y[2];
  r->alpha = vf_shape_table_alpha_max(tab) - y[0] * y[0];
  *keep = y[0] >= 0.0 && r->visc > VISC_LO + EDGE && r->visc < VISC_HI - EDGE &&
          (a->kind == VF_BD_FOLD || rec.kappa > 0.0);
  return CONT_SUCCESS;
}

/* Reference points on the line: crossings of every curve of the boundary. */
static int reference_points(check_tally *T, const vf_bd_workspace *bd, corrector *c,
                            const vf_shape_table *tab, double shear, ref_point *out,
                            size_t *n, const char *tag) {
  double u = log(shear);
  int failures = 0;
  *n = 0;
  for (size_t k = 0; k < vf_bd_ncurves(bd); k++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bd, k);
    for (size_t i = 0; i + 1 < cv->npoints; i++) {
      const vf_bd_point *a = vf_bd_get_point(bd, k, i), *b = vf_bd_get_point(bd, k, i + 1);
      double da = log(a->shear) - u, db = log(b->shear) - u;
      if (!(da * db <= 0.0) || (da == 0.0 && db == 0.0)) continue;
      ref_point r;
      int keep;
      int st = correct_crossing(c, tab, a, b, u, &r, &keep);
      if (st != CONT_SUCCESS) {
        failures++;
        check_true(T, 0, "%s: curve %zu chord %zu corrected onto shear line (%s)", tag, k, i,
                   cont_strerror(st));
        continue;
      }
      if (keep && add_unique(out, n, &r) != 0) failures++;
    }
  }
  return failures;
}

/* Compare one direction of vf_continue with the reference points. */
static void compare_direction(check_tally *T, const vf_shape_table *tab, const vf_params *base,
                              vf_param_id vid, double from, double to, const ref_point *ref,
                              size_t nref, const char *tag) {
  int st;
  char msg[256] = "";
  vf_continue *w = vf_continue_alloc(tab, base, vid, from, to, 0, NULL, &st, msg, sizeof msg);
  if (!check_true(T, w != NULL, "%s: vf_continue_alloc (%s)", tag, msg)) return;
  st = vf_continue_run(w);
  int matched[MAX_REF] = {0}, extra = 0, bad_end = 0, unpolished = 0;
  char detail[1024] = "";
  size_t dl = 0;
  for (size_t b = 0; b < vf_continue_nbranches(w); b++) {
    const vf_continue_branch *br = vf_continue_get_branch(w, b);
    if (br->stop == VF_CONT_STOP_FAILED || br->stop == VF_CONT_STOP_MAXPOINTS) {
      bad_end++;
      dl += (size_t)snprintf(detail + dl, sizeof detail - dl > 0 ? sizeof detail - dl : 0,
                             " branch %zu: %s %s;", b, vf_continue_stop_name(br->stop),
                             br->message);
    }
    for (size_t k = 0; k < br->nspecial && dl < sizeof detail; k++) {
      const vf_continue_special *sp = vf_continue_get_special(w, b, k);
      int kind = sp->type == VF_CONT_LP ? VF_BD_FOLD : sp->type == VF_CONT_HB ? VF_BD_HOPF : 0;
      if (sp->param <= VISC_LO + EDGE || sp->param >= VISC_HI - EDGE) continue;
      /* what the command would not tabulate (exit 1): a failed stage or a
       * non-finite coefficient */
      int hb = sp->type == VF_CONT_HB, bp = sp->type == VF_CONT_BP;
      /* (omega is defined only at HB, coef not at BP: NAN there) */
      if (sp->status != 0 || (hb != (isfinite(sp->omega) != 0)) ||
          (!bp && !isfinite(sp->coef)))
        unpolished++;
      int hit = -1;
      for (size_t i = 0; i < nref && hit < 0; i++)
        if (ref[i].kind == kind && fabs(ref[i].visc - sp->param) <= MATCH_TOL * (1 + ref[i].visc) &&
            fabs(ref[i].alpha - sp->alpha) <= ALPHA_TOL)
          hit = (int)i;
      if (hit >= 0 && !matched[hit]) {
        matched[hit] = 1;
        continue;
      }
      extra++;
      dl += (size_t)snprintf(detail + dl, sizeof detail - dl, " extra %s at %.10g (alpha %.6g);",
                             vf_continue_label_name(sp->type), sp->param, sp->alpha);
    }
  }
  int missing = 0;
  for (size_t i = 0; i < nref && dl < sizeof detail; i++)
    if (!matched[i]) {
      missing++;
      dl += (size_t)snprintf(detail + dl, sizeof detail - dl, " missing %s at %.12g (alpha %.6g);",
                             kind_name(ref[i].kind), ref[i].visc, ref[i].alpha);
    }
  if (st == VF_SUCCESS && vf_continue_end_status(w, 1) != VF_SUCCESS) bad_end++;
  check_true(T, st == VF_SUCCESS && bad_end == 0 && extra == 0 && missing == 0 && unpolished == 0,
             "%s: %zu reference points, %d missing, %d extra, %d unpolished, %d bad ends%s",
             tag, nref, missing, extra, unpolished, bad_end, detail);
  vf_continue_free(w);
}

static void run_config(check_tally *T, const config *cf) {
  int st;
  vf_shape_table *tab = vf_shape_table_alloc(cf->vstar, NULL, &st);
  vf_params base;
  vf_params_default(&base);
  base.vstar = cf->vstar;
  base.f3 = cf->f3;
  base.eta_in = 1.0; /* the fixed viscosity of the eta_mb plane */
  base.eta_mb = 0.0;
  base.shear = 1.0;
  vf_bd_params bp;
  vf_bd_params_default(&bp);
  bp.shear_lo = 0.05;
  bp.shear_hi = 2e6;
  bp.visc_lo = VISC_LO;
  bp.visc_hi = VISC_HI;
  bp.seed_lines = 16;
  char msg[256] = "";
  vf_bd_workspace *bd = vf_bd_alloc(tab, &base, cf->plane, &bp, &st, msg, sizeof msg);
  vf_param_id vid = vf_bd_visc_param(cf->plane);
  char tag[160];
  snprintf(tag, sizeof tag, "V* %.2f, %s plane, f3 %s", cf->vstar,
           cf->plane == VF_BD_PLANE_ETA_IN ? "eta_in" : "eta_mb",
           cf->f3 == VF_F3_FULL ? "full" : "deviatoric");
  if (!check_true(T, bd && vf_bd_run(bd) == VF_SUCCESS, "%s: boundary traced (%s)", tag, msg)) {
    vf_bd_free(bd);
    vf_shape_table_free(tab);
    return;
  }
  corrector c;
  memset(&c, 0, sizeof c);
  if (check_true(T, corrector_init(&c, tab, &base, vid) == 0, "%s: curve corrector", tag)) {
    for (int k = -8; k <= 17; k++) {
      double shear = k <= 16 ? pow(10.0, k / 8.0) : 1e6;
      ref_point ref[MAX_REF];
      size_t nref;
      char ltag[200];
      snprintf(ltag, sizeof ltag, "%s, shear %.6g", tag, shear);
      reference_points(T, bd, &c, tab, shear, ref, &nref, ltag);
      vf_params line = base;
      line.shear = shear;
      char dtag[220];
      snprintf(dtag, sizeof dtag, "%s, up", ltag);
      compare_direction(T, tab, &line, vid, VISC_LO, VISC_HI, ref, nref, dtag);
      snprintf(dtag, sizeof dtag, "%s, down", ltag);
      compare_direction(T, tab, &line, vid, VISC_HI, VISC_LO, ref, nref, dtag);
    }
  }
  corrector_free(&c);
  vf_bd_free(bd);
  vf_shape_table_free(tab);
}

int main(int argc, char **argv) {
  check_tally T = {0, 0};
  const config cfg[] = {
      {0.78, VF_BD_PLANE_ETA_IN, VF_F3_DEVIATORIC}, {0.78, VF_BD_PLANE_ETA_IN, VF_F3_FULL},
      {0.85, VF_BD_PLANE_ETA_IN, VF_F3_DEVIATORIC}, {0.85, VF_BD_PLANE_ETA_IN, VF_F3_FULL},
      {0.90, VF_BD_PLANE_ETA_IN, VF_F3_DEVIATORIC}, {0.90, VF_BD_PLANE_ETA_IN, VF_F3_FULL},
      {0.95, VF_BD_PLANE_ETA_IN, VF_F3_DEVIATORIC}, {0.95, VF_BD_PLANE_ETA_IN, VF_F3_FULL},
      {0.78, VF_BD_PLANE_ETA_MB, VF_F3_DEVIATORIC}, {0.78, VF_BD_PLANE_ETA_MB, VF_F3_FULL},
      {0.90, VF_BD_PLANE_ETA_MB, VF_F3_DEVIATORIC}, {0.90, VF_BD_PLANE_ETA_MB, VF_F3_FULL}};
  size_t ncfg = sizeof cfg / sizeof cfg[0];
  /* optional argument: run only configuration i (for diagnosis) */
  int only = argc > 1 ? atoi(argv[1]) : -1;
  for (size_t i = 0; i < ncfg; i++)
    if (only < 0 || (size_t)only == i) run_config(&T, &cfg[i]);
  return check_done(&T);
}
