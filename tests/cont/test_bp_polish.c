/* test_bp_polish.c -- branch points polished on the (2n+2) system
 * f + mu psi = 0, DH^T psi = 0, |psi| = 1 (cont_bp_polish, cont_codim1.h),
 * and the fold coefficient with v0 = NULL.
 *
 * Normal forms with high-entropy offsets, seen in rotated and shifted
 * coordinates x = c + Q w (Q a rotation by 0.6491), so that nothing sits at
 * the origin or on an axis:
 *   pitchfork      w0' = (mu - M0) w0 - w0^3 + 0.7 w0 w1,  w1' = -1.27 w1 + 0.41 w0^2
 *   transcritical  w0' = (mu - M0) w0 - 1.3 w0^2 + 0.7 w0 w1, w1' likewise
 * Both have a simple branch point at w = 0, mu = M0 = 0.3718 (x = c) on the
 * trivial branch w = 0.  Checks: polish from a perturbed start converges to
 * 1e-10 in a few iterations and leaves the input untouched when it fails;
 * cont_eq along the trivial branch from both directions reports the BP
 * polished (status 0, iterations >= 1) at x = c, mu = M0 to 1e-10; the
 * switched branch from the polished point is the nontrivial one.
 * Fold coefficient: rotated fold  w0' = mu - 0.4127 - w0^2 + 0.3 w1^2,
 * w1' = -1.3 w1: |a| = 1 with v0 = NULL equal to a with the exact null
 * vector; and a sparse copy of the problem (v0 = NULL: generic start vector)
 * agrees with the dense one. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "cont/cont_codim1.h"
#include "cont/cont_equilibrium.h"
#include "cont/cont_status.h"

#define M0 0.3718
#define TH 0.6491
#define C0 0.4217
#define C1 (-0.2931)
#define PF 0.4127

typedef struct {
  int kind; /* 0 pitchfork, 1 transcritical, 2 fold */
} nf_data;

static void to_w(const double *x, double *w) {
  double d0 = x[0] - C0, d1 = x[1] - C1, c = cos(TH), s = sin(TH);
  w[0] = c * d0 + s * d1; /* w = Q^T (x - c) */
  w[1] = -s * d0 + c * d1;
}

static void to_x(const double *w, double *x) {
  double c = cos(TH), s = sin(TH);
  x[0] = C0 + c * w[0] - s * w[1];
  x[1] = C1 + s * w[0] + c * w[1];
}

static int nf_f(const double *x, const double *p, double *f, void *u) {
  const nf_data *d = u;
  double w[2], g[2], c = cos(TH), s = sin(TH);
  to_w(x, w);
  if (d->kind == 2) {
    g[0] = p[0] - PF - w[0] * w[0] + 0.3 * w[1] * w[1];
    g[1] = -1.3 * w[1];
  } else {
    double quad = d->kind == 0 ? -w[0] * w[0] * w[0] : -1.3 * w[0] * w[0];
    g[0] = (p[0] - M0) * w[0] + quad + 0.7 * w[0] * w[1];
    g[1] = -1.27 * w[1] + 0.41 * w[0] * w[0];
  }
  f[0] = c * g[0] - s * g[1]; /* f = Q g */
  f[1] = s * g[0] + c * g[1];
  return 0;
}

static const char *kind_name(int kind) {
  return kind == 0 ? "pitchfork" : "transcritical";
}

static void polish_direct(check_tally *T, int kind) {
  nf_data d = {kind};
  cont_problem P = {2, 1, nf_f, NULL, NULL, NULL, 0, NULL, NULL, &d, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_codim1 *C = cont_codim1_alloc(E, NULL);
  const char *nm = kind_name(kind);
  /* perturbed start: off the branch in x and 0.017 off in mu */
  double w0[2] = {0.013, -0.021}, x[2], p[1] = {M0 + 0.017}, c[2] = {C0, C1};
  to_x(w0, x);
  int it = -1, st = cont_bp_polish(C, 0, x, p, &it);
  check_true(T, st == CONT_SUCCESS, "%s: polish converges from 2e-2 away (%s)",
             nm, cont_strerror(st));
  check_close(T, p[0], M0, 0, 1e-10, "%s: polished mu", nm);
  check_close(T, x[0], c[0], 0, 1e-10, "%s: polished x0", nm);
  check_close(T, x[1], c[1], 0, 1e-10, "%s: polished x1", nm);
  check_true(T, it >= 2 && it <= 8, "%s: %d Newton iterations", nm, it);
  /* a start too far off (polish_maxit = 2): failure, input untouched */
  cont_codim1_params par;
  cont_codim1_params_default(&par);
  par.polish_maxit = 2;
  cont_codim1 *C2 = cont_codim1_alloc(E, &par);
  double xs[2] = {x[0] + 0.31, x[1] - 0.27}, ps[1] = {M0 + 0.43};
  double xk[2] = {xs[0], xs[1]}, pk = ps[0];
  st = cont_bp_polish(C2, 0, xs, ps, NULL);
  check_true(T, st != CONT_SUCCESS, "%s: 2 iterations from far away: failure "
             "reported (%s)", nm, cont_strerror(st));
  check_true(T, xs[0] == xk[0] && xs[1] == xk[1] && ps[0] == pk,
             "%s: failed polish leaves x, p untouched", nm);
  check_true(T, cont_bp_polish(C, 1, x, p, NULL) == CONT_EINVAL &&
                    cont_bp_polish(C, 0, NULL, p, NULL) == CONT_EINVAL,
             "%s: bad parameter index / NULL x -> CONT_EINVAL", nm);
  cont_codim1_free(C2);
  cont_codim1_free(C);
  cont_eval_free(E);
}

static int find_bp(const cont_eq *b, cont_eq_special *sp) {
  int found = -1;
  for (int s = 0; s < cont_eq_nspecial(b); s++) {
    cont_eq_get_special(b, s, sp);
    if (sp->type == CONT_SP_BP) found = s;
  }
  if (found >= 0) cont_eq_get_special(b, found, sp);
  return found;
}

static void along_branch(check_tally *T, int kind, double dir) {
  nf_data d = {kind};
  cont_problem P = {2, 1, nf_f, NULL, NULL, NULL, 0, NULL, NULL, &d, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL);
  cont_eq *b = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b, M0 - 0.6, M0 + 0.6);
  const char *nm = kind_name(kind);
  double w0[2] = {0.0, 0.0}, x0[2], p0[1] = {M0 - 0.47 * dir};
  to_x(w0, x0);
  int st = cont_eq_run(b, x0, p0, dir);
  check_true(T, st == CONT_SUCCESS, "%s dir %+g: trivial branch (%s)", nm, dir,
             cont_strerror(st));
  cont_eq_special sp;
  int s = find_bp(b, &sp), nbp = 0;
  for (int k = 0; k < cont_eq_nspecial(b); k++) {
    cont_eq_special q;
    cont_eq_get_special(b, k, &q);
    nbp += q.type == CONT_SP_BP;
  }
  check_true(T, s >= 0 && nbp == 1, "%s dir %+g: one BP (got %d)", nm, dir,
             nbp);
  if (s < 0) goto out;
  check_true(T, sp.status == CONT_SUCCESS && sp.polish_iters >= 1,
             "%s dir %+g: BP polished (status %d, %d iterations)", nm, dir,
             sp.status, sp.polish_iters);
  check_close(T, sp.p[0], M0, 0, 1e-10, "%s dir %+g: BP mu", nm, dir);
  check_close(T, sp.x[0], C0, 0, 1e-10, "%s dir %+g: BP x0", nm, dir);
  check_close(T, sp.x[1], C1, 0, 1e-10, "%s dir %+g: BP x1", nm, dir);
  /* the other branch from the polished point leaves w = 0 */
  double dv[3];
  st = cont_eq_switch_direction(b, s, dv);
  check_true(T, st == CONT_SUCCESS, "%s dir %+g: switching direction (%s)", nm,
             dir, cont_strerror(st));
  cont_eq *b2 = cont_eq_alloc(E, 0, NULL);
  cont_eq_set_pbox(b2, M0 - 0.6, M0 + 0.6);
  st = cont_eq_set_along(b2, sp.x, sp.p, dv, 0.03);
  for (int k = 0; k < 25 && st == CONT_SUCCESS &&
                  cont_eq_test(b2) == CONT_CONTINUE; k++)
    st = cont_eq_iterate(b2);
  cont_eq_row last;
  cont_eq_get_row(b2, cont_eq_nrows(b2) - 1, &last);
  double wl[2];
  to_w(last.x, wl);
  /* nontrivial branch: pitchfork mu - M0 = w0^2 - 0.7 w1 (> 0 near BP),
   * transcritical mu - M0 = 1.3 w0 - 0.7 w1, w1 = 0.41 w0^2 / 1.27 */
  double w1 = 0.41 * wl[0] * wl[0] / 1.27;
  double mu = kind == 0 ? M0 + wl[0] * wl[0] - 0.7 * w1
                        : M0 + 1.3 * wl[0] - 0.7 * w1;
  check_true(T, st == CONT_SUCCESS && fabs(wl[0]) > 0.05,
             "%s dir %+g: switched branch leaves w = 0 (w0 = %.3g)", nm, dir,
             wl[0]);
  check_close(T, last.p[0], mu, 0, 1e-9, "%s dir %+g: switched branch on the "
              "nontrivial equilibria", nm, dir);
  check_close(T, wl[1], w1, 0, 1e-9, "%s dir %+g: switched branch w1", nm,
              dir);
  cont_eq_free(b2);
out:
  cont_eq_free(b);
  cont_eval_free(E);
}

/* ---- fold coefficient with v0 = NULL ------------------------------------- */

/* the same fold problem with a sparse (full 2x2 pattern) Jacobian */
static int fold_jac_sparse(const double *x, const double *p, cont_csc *J,
                           void *u) {
  double f0[2], f1[2], xh[2], h = 1e-6;
  int k = 0;
  for (int j = 0; j < 2; j++) {
    J->colptr[j] = k;
    memcpy(xh, x, sizeof xh);
    xh[j] = x[j] + h;
    nf_f(xh, p, f1, u);
    xh[j] = x[j] - h;
    nf_f(xh, p, f0, u);
    for (int i = 0; i < 2; i++) {
      J->rowind[k] = i;
      J->val[k++] = (f1[i] - f0[i]) / (2 * h);
    }
  }
  J->colptr[2] = k;
  return 0;
}

static void fold_coefficient_null(check_tally *T) {
  nf_data d = {2};
  cont_problem P = {2, 1, nf_f, NULL, NULL, NULL, 0, NULL, NULL, &d, NULL, NULL};
  cont_problem Ps = {2, 1, nf_f, NULL, NULL, fold_jac_sparse, 4, NULL, NULL,
                     &d, NULL, NULL};
  cont_eval *E = cont_eval_alloc(&P, NULL), *Es = cont_eval_alloc(&Ps, NULL);
  cont_codim1 *C = cont_codim1_alloc(E, NULL), *Cs = cont_codim1_alloc(Es, NULL);
  double w0[2] = {0.0, 0.0}, x[2], p[1] = {PF};
  to_x(w0, x);
  /* exact null vector: Q e0 */
  double v0[2] = {cos(TH), sin(TH)}, a1, a2, a3, q[2];
  int s1 = cont_fold_coefficient(C, x, p, v0, &a1, NULL, NULL);
  int s2 = cont_fold_coefficient(C, x, p, NULL, &a2, q, NULL);
  int s3 = cont_fold_coefficient(Cs, x, p, NULL, &a3, NULL, NULL);
  check_true(T, s1 == CONT_SUCCESS && s2 == CONT_SUCCESS && s3 == CONT_SUCCESS,
             "fold a: computed with v0, with v0 = NULL (dense, sparse)");
  check_close(T, fabs(a2), 1.0, 1e-7, 0, "fold a (v0 = NULL): |a| = 1");
  check_close(T, a2, a1, 1e-12, 0, "fold a: v0 = NULL equals exact v0");
  check_close(T, a3, a2, 1e-7, 0, "fold a: sparse v0 = NULL equals dense");
  check_close(T, fabs(q[0] * v0[0] + q[1] * v0[1]), 1.0, 1e-10, 0,
              "fold a (v0 = NULL): q is the null vector");
  cont_codim1_free(C);
  cont_codim1_free(Cs);
  cont_eval_free(E);
  cont_eval_free(Es);
}

int main(void) {
  check_tally T = {0, 0};
  for (int kind = 0; kind < 2; kind++) {
    polish_direct(&T, kind);
    along_branch(&T, kind, +1.0);
    along_branch(&T, kind, -1.0);
  }
  fold_coefficient_null(&T);
  return check_done(&T);
}
