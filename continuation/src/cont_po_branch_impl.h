/* cont_po_branch_impl.h -- private: the cycle-branch workspace shared by
 * cont_po_branch.c (defining system, starts), cont_po_branch_run.c (rows,
 * special points, stepping, mesh restarts, period law) and cont_po_io.c. */
#ifndef CONT_PO_BRANCH_IMPL_H
#define CONT_PO_BRANCH_IMPL_H

#include "cont/cont_po_branch.h"
#include "cont_po_impl.h"

struct cont_po_branch {
  cont_po *w;
  cont_curve *c;
  cont_po_branch_params par;
  int n, np, k, k2, nfree, nuser, ntf; /* k2 = -1 with one free parameter */
  int M, Neq;                  /* tracer unknowns neq + nfree, equations M - 1 */
  int kfree[2];
  cont_po_user_fn fn;
  void *user;
  double cu;                   /* orbit scale in y: 1/sqrt(N m + 1) */
  double *pbuf, *ubuf, *ybuf, *tbuf, *yfd, *gbuf, *gjac; /* np, nu, M, M, M, nuser + 1, M */
  double *mu_re, *mu_im, *nt_re, *nt_im; /* n each */
  int itriv;
  int since_adapt, stop_reason;
  cont_po_law law;
  /* rows */
  int nrows, cap;
  double *r_p, *r_T, *r_min, *r_max, *r_l2, *r_tf;
  int *r_nu, *r_type, *r_sp;
  /* special points */
  int nsp, spcap;
  int *s_type, *s_which, *s_status, *s_row, *s_itriv;
  double *s_p, *s_T, *s_re, *s_im, *s_y, *s_mesh; /* s_y: M, s_mesh: N + 1 */
};

/* tracer y <-> w's orbit */
void cont_po_branch_load(cont_po_branch *b, const double *y);
void cont_po_branch_store(const cont_po_branch *b, double *y);
int cont_po_branch_storage_alloc(cont_po_branch *b);
void cont_po_branch_storage_free(cont_po_branch *b);
void cont_po_branch_reset_rows(cont_po_branch *b);
/* Append the point y (tracer layout) with test functions tf as a row of
 * type (and a special point unless type is NONE / START / END). */
int cont_po_branch_add_row(cont_po_branch *b, const double *y, const double *tf,
                           int type, int which, int status);
/* Fit the period law on the last rows (cont_po_branch.h). */
void cont_po_branch_fit_law(cont_po_branch *b);
/* Multipliers of w's orbit (b->mu_*, b->nt_*, b->itriv). */
int cont_po_branch_multipliers(cont_po_branch *b, int *nunstable);

#endif
