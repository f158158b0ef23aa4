/* cont_po_branch_run.c -- rows, special points, stepping with mesh restarts
 * and the period law of a cycle branch (cont/cont_po_branch.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_status.h"
#include "cont_po_branch_impl.h"

/* Grow *p to cap elements of size sz (realloc, doubling is the caller's). */
static int grow(void *pp, size_t sz, int cap) {
  void **p = pp, *q = realloc(*p, sz * (size_t)cap);
  if (!q) return CONT_ENOMEM;
  *p = q;
  return CONT_SUCCESS;
}

static int grow_rows(cont_po_branch *b, int cap) {
  int n = b->n, np = b->np, st = 0;
  st |= grow(&b->r_p, sizeof(double) * np, cap) | grow(&b->r_T, sizeof(double), cap);
  st |= grow(&b->r_min, sizeof(double) * n, cap) | grow(&b->r_max, sizeof(double) * n, cap);
  st |= grow(&b->r_l2, sizeof(double), cap) | grow(&b->r_tf, sizeof(double) * b->ntf, cap);
  st |= grow(&b->r_nu, sizeof(int), cap) | grow(&b->r_type, sizeof(int), cap);
  st |= grow(&b->r_sp, sizeof(int), cap);
  if (!st) b->cap = cap;
  return st ? CONT_ENOMEM : CONT_SUCCESS;
}

static int grow_special(cont_po_branch *b, int cap) {
  int n = b->n, st = 0;
  st |= grow(&b->s_type, sizeof(int), cap) | grow(&b->s_which, sizeof(int), cap);
  st |= grow(&b->s_status, sizeof(int), cap) | grow(&b->s_row, sizeof(int), cap);
  st |= grow(&b->s_itriv, sizeof(int), cap) | grow(&b->s_T, sizeof(double), cap);
  st |= grow(&b->s_p, sizeof(double) * b->np, cap);
  st |= grow(&b->s_re, sizeof(double) * n, cap) | grow(&b->s_im, sizeof(double) * n, cap);
  st |= grow(&b->s_y, sizeof(double) * b->M, cap);
  st |= grow(&b->s_mesh, sizeof(double) * (b->w->N + 1), cap);
  if (!st) b->spcap = cap;
  return st ? CONT_ENOMEM : CONT_SUCCESS;
}

int cont_po_branch_storage_alloc(cont_po_branch *b) {
  int n = b->n, nu = b->w->nu;
  b->pbuf = calloc(b->np, sizeof(double)), b->ubuf = calloc(nu, sizeof(double));
  b->ybuf = calloc(b->M, sizeof(double)), b->tbuf = calloc(b->M, sizeof(double));
  b->gbuf = calloc(b->nuser + 1, sizeof(double)), b->yfd = calloc(b->M, sizeof(double));
  b->gjac = calloc(b->M, sizeof(double));
  b->mu_re = calloc(n, sizeof(double)), b->mu_im = calloc(n, sizeof(double));
  b->nt_re = calloc(n, sizeof(double)), b->nt_im = calloc(n, sizeof(double));
  if (!b->pbuf || !b->ubuf || !b->ybuf || !b->tbuf || !b->gbuf || !b->yfd || !b->gjac || !b->mu_re || !b->mu_im ||
      !b->nt_re || !b->nt_im)
    return CONT_ENOMEM;
  if (grow_rows(b, 64) || grow_special(b, 16)) return CONT_ENOMEM;
  return CONT_SUCCESS;
}

void cont_po_branch_storage_free(cont_po_branch *b) {
  void *bufs[] = {b->pbuf, b->ubuf, b->ybuf, b->tbuf, b->gbuf, b->yfd, b->gjac, b->s_y, b->s_mesh, b->mu_re, b->mu_im, b->nt_re,
                  b->nt_im, b->r_p, b->r_T, b->r_min, b->r_max, b->r_l2, b->r_tf,
                  b->r_nu, b->r_type, b->r_sp, b->s_type, b->s_which, b->s_status,
                  b->s_row, b->s_itriv, b->s_p, b->s_T, b->s_re, b->s_im};
  for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
}

void cont_po_branch_reset_rows(cont_po_branch *b) {
  b->nrows = b->nsp = 0;
  memset(&b->law, 0, sizeof b->law);
}

static int is_special(int type) {
  return type != CONT_PO_SP_NONE && type != CONT_PO_SP_START && type != CONT_PO_SP_END;
}

/* The special point at w's loaded orbit y (tracer layout). */
static int add_special(cont_po_branch *b, const double *y, int type, int which,
                       int status) {
  if (b->nsp == b->spcap && grow_special(b, 2 * b->spcap)) return CONT_ENOMEM;
  int s = b->nsp++, n = b->n;
  b->s_type[s] = type, b->s_which[s] = which, b->s_status[s] = status;
  b->s_row[s] = b->nrows - 1, b->s_itriv[s] = b->itriv, b->s_T[s] = b->w->T;
  memcpy(b->s_p + (size_t)b->np * s, b->w->p, sizeof(double) * (size_t)b->np);
  memcpy(b->s_re + (size_t)n * s, b->mu_re, sizeof(double) * (size_t)n);
  memcpy(b->s_im + (size_t)n * s, b->mu_im, sizeof(double) * (size_t)n);
  memcpy(b->s_y + (size_t)b->M * s, y, sizeof(double) * (size_t)b->M);
  memcpy(b->s_mesh + (size_t)(b->w->N + 1) * s, b->w->mesh,
         sizeof(double) * (size_t)(b->w->N + 1));
  b->r_sp[b->nrows - 1] = s;
  return CONT_SUCCESS;
}

int cont_po_branch_add_row(cont_po_branch *b, const double *y, const double *tf,
                           int type, int which, int status) {
  if (b->nrows == b->cap && grow_rows(b, 2 * b->cap)) return CONT_ENOMEM;
  int r = b->nrows, n = b->n, nu_unst = -1;
  cont_po_branch_load(b, y);
  if (cont_po_branch_multipliers(b, &nu_unst)) nu_unst = -1;
  cont_po_orbit o;
  cont_po_get_orbit(b->w, &o);
  for (int i = 0; i < n; i++) {
    b->r_min[(size_t)n * r + i] = cont_po_orbit_min(&o, i, NULL);
    b->r_max[(size_t)n * r + i] = cont_po_orbit_max(&o, i, NULL);
  }
  b->r_l2[r] = sqrt(cont_po_orbit_l2dev(&o, NULL));
  memcpy(b->r_p + (size_t)b->np * r, b->w->p, sizeof(double) * (size_t)b->np);
  memcpy(b->r_tf + (size_t)b->ntf * r, tf, sizeof(double) * (size_t)b->ntf);
  b->r_T[r] = b->w->T, b->r_nu[r] = nu_unst, b->r_type[r] = type, b->r_sp[r] = -1;
  b->nrows++;
  return is_special(type) ? add_special(b, y, type, which, status) : CONT_SUCCESS;
}

/* Adapt the mesh at the tracer's point and restart the tracer there with
 * the interpolated point and tangent and the same step. */
static int restart_on_new_mesh(cont_po_branch *b) {
  cont_po *w = b->w;
  const double *y = cont_curve_y(b->c), *t = cont_curve_tangent(b->c);
  double h = cont_curve_step(b->c);
  cont_po_branch_load(b, y);
  cont_po_sys_adapted_mesh(w, w->u, w->mesh_new);
  for (int i = 0; i < w->nu; i++) b->ubuf[i] = t[i] / b->cu;
  cont_po_sys_interp(w, w->mesh, b->ubuf, w->mesh_new, b->tbuf);
  for (int i = 0; i < w->nu; i++) b->tbuf[i] *= b->cu;
  for (int i = w->nu; i < b->M; i++) b->tbuf[i] = t[i];
  cont_po_sys_interp(w, w->mesh, w->u, w->mesh_new, w->u_old);
  memcpy(w->u, w->u_old, sizeof(double) * (size_t)w->nu);
  memcpy(w->mesh, w->mesh_new, sizeof(double) * (size_t)(w->N + 1));
  cont_po_sys_node_weights(w);
  int st = cont_po_sys_set_ref(w, w->u, w->p);
  if (st) return st;
  cont_po_branch_store(b, b->ybuf);
  if ((st = cont_curve_set(b->c, b->ybuf, b->tbuf))) return st;
  cont_curve_set_step(b->c, h);
  cont_po_branch_load(b, cont_curve_y(b->c));
  b->since_adapt = 0;
  return cont_po_sys_set_ref(w, w->u, w->p);
}

static int located_type(const cont_po_branch *b, int which) {
  if (which == 0 && b->nfree == 2) return CONT_PO_SP_TP;
  return which == 0 ? CONT_PO_SP_LPC : which == 1 ? CONT_PO_SP_PD
         : which == 2 ? CONT_PO_SP_NS : CONT_PO_SP_UZ;
}

int cont_po_branch_iterate(cont_po_branch *b) {
  if (!b) return CONT_EINVAL;
  int st = cont_curve_iterate(b->c);
  if (st) {
    b->stop_reason = CONT_CURVE_FAILED;
    return st;
  }
  for (int e = 0; e < cont_curve_nevents(b->c); e++) {
    int which, est;
    const double *ye, *te, *tfe;
    cont_curve_event(b->c, e, &which, &est, &ye, &te, &tfe);
    int uz = which >= CONT_PO_NTF ? which - CONT_PO_NTF : -1;
    if ((st = cont_po_branch_add_row(b, ye, tfe, located_type(b, which), uz, est))) return st;
  }
  const double *y = cont_curve_y(b->c);
  if ((st = cont_po_branch_add_row(b, y, cont_curve_tf(b->c), CONT_PO_SP_NONE, -1, 0)))
    return st;
  cont_po_branch_load(b, y); /* the phase reference follows the branch */
  if ((st = cont_po_sys_set_ref(b->w, b->w->u, b->w->p))) return st;
  if (b->par.adapt_every > 0 && ++b->since_adapt >= b->par.adapt_every &&
      (st = restart_on_new_mesh(b))) {
    b->stop_reason = CONT_CURVE_FAILED;
    return st;
  }
  return CONT_SUCCESS;
}

/* Mark the last row as the end (or IP) of the run. */
static int end_run(cont_po_branch *b, int reason) {
  b->stop_reason = reason;
  int r = b->nrows - 1;
  if (reason == CONT_PO_STOP_PERIOD) {
    b->r_type[r] = CONT_PO_SP_IP;
    cont_po_branch_load(b, cont_curve_y(b->c));
    cont_po_branch_multipliers(b, NULL);
    add_special(b, cont_curve_y(b->c), CONT_PO_SP_IP, -1, CONT_SUCCESS);
    b->r_sp[r] = b->nsp - 1;
    cont_po_branch_fit_law(b);
  } else if (b->r_type[r] == CONT_PO_SP_NONE) {
    b->r_type[r] = CONT_PO_SP_END;
  }
  return CONT_SUCCESS;
}

int cont_po_branch_test(cont_po_branch *b) {
  if (!b) return CONT_EINVAL;
  if (b->stop_reason != CONT_CURVE_RUNNING) return CONT_SUCCESS;
  if (b->nrows > 0 && b->r_T[b->nrows - 1] > b->par.tmax)
    return end_run(b, CONT_PO_STOP_PERIOD);
  if (cont_curve_test(b->c) == CONT_SUCCESS) return end_run(b, cont_curve_stop_reason(b->c));
  if (b->nrows >= b->par.curve.max_points) return end_run(b, CONT_CURVE_MAXPOINTS);
  return CONT_CONTINUE;
}

int cont_po_branch_run(cont_po_branch *b) {
  if (!b) return CONT_EINVAL;
  int st;
  while ((st = cont_po_branch_test(b)) == CONT_CONTINUE)
    if ((st = cont_po_branch_iterate(b))) return st;
  return CONT_SUCCESS;
}

int cont_po_branch_nrows(const cont_po_branch *b) { return b ? b->nrows : 0; }
int cont_po_branch_nspecial(const cont_po_branch *b) { return b ? b->nsp : 0; }
const cont_po_law *cont_po_branch_law(const cont_po_branch *b) {
  return b ? &b->law : NULL;
}
int cont_po_branch_stop_reason(const cont_po_branch *b) {
  return b ? b->stop_reason : CONT_CURVE_FAILED;
}
const char *cont_po_branch_stop_name(int reason) {
  if (reason == CONT_PO_STOP_PERIOD)
    return "period above the bound (approach to infinite period)";
  return cont_curve_stop_name(reason);
}
const cont_curve_failure_info *cont_po_branch_failure(const cont_po_branch *b) {
  return b ? cont_curve_failure(b->c) : NULL;
}
int cont_po_branch_nuser(const cont_po_branch *b) { return b ? b->nuser : 0; }
int cont_po_branch_param_index(const cont_po_branch *b) {
  return b ? b->k : -1;
}
cont_po *cont_po_branch_po(const cont_po_branch *b) { return b ? b->w : NULL; }

int cont_po_branch_get_stats(const cont_po_branch *b, cont_curve_stats *curve,
                             cont_eval_stats *eval) {
  if (!b || (!curve && !eval)) return CONT_EINVAL;
  int st = CONT_SUCCESS;
  if (curve) st = cont_curve_get_stats(b->c, curve);
  if (!st && eval) st = cont_eval_get_stats(cont_po_eval_ws(b->w), eval);
  return st;
}

int cont_po_branch_tf_defined(const cont_po_branch *b, int j) {
  if (!b) return 0;
  if (j == 0) return b->par.detect_lpc;
  if (j == 1) return b->par.detect_pd;
  if (j == 2) return b->par.detect_ns && b->n >= 3;
  return j < b->ntf;
}

int cont_po_branch_get_row(const cont_po_branch *b, int i, cont_po_row *row) {
  if (!b || !row || i < 0 || i >= b->nrows) return CONT_EINVAL;
  row->p = b->r_p + (size_t)b->np * i, row->T = b->r_T[i];
  row->xmin = b->r_min + (size_t)b->n * i, row->xmax = b->r_max + (size_t)b->n * i;
  row->l2 = b->r_l2[i], row->nunstable = b->r_nu[i];
  row->tf = b->r_tf + (size_t)b->ntf * i;
  row->type = b->r_type[i], row->special = b->r_sp[i];
  return CONT_SUCCESS;
}

int cont_po_branch_get_special(const cont_po_branch *b, int s, cont_po_special *sp) {
  if (!b || !sp || s < 0 || s >= b->nsp) return CONT_EINVAL;
  sp->type = b->s_type[s], sp->which = b->s_which[s], sp->status = b->s_status[s];
  sp->row = b->s_row[s], sp->p = b->s_p + (size_t)b->np * s, sp->T = b->s_T[s];
  sp->mu_re = b->s_re + (size_t)b->n * s, sp->mu_im = b->s_im + (size_t)b->n * s;
  sp->itriv = b->s_itriv[s];
  return CONT_SUCCESS;
}

int cont_po_branch_param_index2(const cont_po_branch *b) {
  return b ? b->k2 : -1;
}

int cont_po_branch_special_orbit(const cont_po_branch *b, int s, cont_po *dest) {
  if (!b || !dest || s < 0 || s >= b->nsp || dest->n != b->n || dest->N != b->w->N ||
      dest->m != b->w->m || dest->np != b->np)
    return CONT_EINVAL;
  const double *y = b->s_y + (size_t)b->M * s;
  memcpy(dest->mesh, b->s_mesh + (size_t)(b->w->N + 1) * s,
         sizeof(double) * (size_t)(dest->N + 1));
  cont_po_sys_node_weights(dest);
  for (int i = 0; i < dest->nu; i++) dest->u[i] = y[i] / b->cu;
  dest->T = y[dest->nu];
  memcpy(dest->p, b->s_p + (size_t)b->np * s, sizeof(double) * (size_t)b->np);
  memcpy(dest->shift, b->w->shift, sizeof(double) * (size_t)b->n);
  return cont_po_sys_set_ref(dest, dest->u, dest->p);
}
