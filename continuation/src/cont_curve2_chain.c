/* cont_curve2_chain.c -- a fold or Hopf curve and every BT hand-over from it
 * (driver on top of cont_curve2; contract in cont/cont_codim2.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont/cont_codim2.h"
#include "cont/cont_status.h"
#include "cont_refuse.h"

struct cont_curve2_chain {
  cont_problem P;
  cont_curve2_params par;
  int ip1, ip2, max_curves, ncurves, truncated;
  cont_curve2 **curve; /* max_curves slots, allocated by run */
  int *kind, *parent, *direction, *status;
  double *lo, *hi;     /* box per component of (x, p1, p2); lo > hi: none */
};

cont_curve2_chain *cont_curve2_chain_alloc(const cont_problem *P, int ip1,
                                           int ip2,
                                           const cont_curve2_params *par,
                                           int max_curves) {
  return cont_curve2_chain_alloc_status(P, ip1, ip2, par, max_curves, NULL,
                                        NULL);
}

cont_curve2_chain *cont_curve2_chain_alloc_status(
    const cont_problem *P, int ip1, int ip2, const cont_curve2_params *par,
    int max_curves, int *status, const char **why) {
  cont_curve2_params pd;
  if (par) pd = *par; else cont_curve2_params_default(&pd);
  const char *bad = cont_curve2_params_check(P, ip1, ip2, &pd);
  if (!bad && max_curves < 1) bad = "max_curves must be >= 1";
  if (!bad && !(pd.bt_same_tol >= 0)) bad = "bt_same_tol must be >= 0";
  if (bad) {
    cont_report_status(status, why, CONT_EINVAL, bad);
    return NULL;
  }
  cont_report_status(status, why, CONT_ENOMEM, "out of memory");
  cont_curve2_chain *C = calloc(1, sizeof *C);
  if (!C) return NULL;
  C->P = *P;
  C->par = pd;
  C->ip1 = ip1;
  C->ip2 = ip2;
  C->max_curves = max_curves;
  size_t m = (size_t)max_curves, M = (size_t)P->n + 2;
  C->curve = calloc(m, sizeof *C->curve);
  C->kind = calloc(4 * m, sizeof(int));
  C->lo = malloc(2 * M * sizeof(double));
  if (!C->curve || !C->kind || !C->lo) {
    cont_curve2_chain_free(C);
    return NULL;
  }
  C->parent = C->kind + m;
  C->direction = C->parent + m;
  C->status = C->direction + m;
  C->hi = C->lo + M;
  for (size_t k = 0; k < M; k++) {
    C->lo[k] = INFINITY; /* no box */
    C->hi[k] = -INFINITY;
  }
  cont_report_status(status, why, CONT_SUCCESS, "");
  return C;
}

static void free_curves(cont_curve2_chain *C) {
  for (int i = 0; i < C->max_curves; i++) {
    cont_curve2_free(C->curve[i]);
    C->curve[i] = NULL;
  }
  C->ncurves = 0;
  C->truncated = 0;
}

void cont_curve2_chain_free(cont_curve2_chain *C) {
  if (!C) return;
  if (C->curve) free_curves(C);
  free(C->curve);
  free(C->kind);
  free(C->lo);
  free(C);
}

int cont_curve2_chain_set_box(cont_curve2_chain *C, int k, double lo,
                              double hi) {
  if (!C || k < 0 || k >= C->P.n + 2 || !(lo < hi)) return CONT_EINVAL;
  C->lo[k] = lo;
  C->hi[k] = hi;
  return CONT_SUCCESS;
}

/* A new curve slot of the given kind with the chain's boxes; -1 if full
 * (truncated) or out of memory (status CONT_ENOMEM in *st). */
static int new_curve(cont_curve2_chain *C, int kind, int parent, int dir,
                     int *st) {
  if (C->ncurves >= C->max_curves) {
    C->truncated = 1;
    return -1;
  }
  cont_curve2 *W = cont_curve2_alloc(&C->P, kind, C->ip1, C->ip2, &C->par);
  if (!W) {
    *st = CONT_ENOMEM;
    return -1;
  }
  for (int k = 0; k < C->P.n + 2; k++)
    if (C->lo[k] < C->hi[k]) cont_curve2_set_box(W, k, C->lo[k], C->hi[k]);
  int i = C->ncurves++;
  C->curve[i] = W;
  C->kind[i] = kind;
  C->parent[i] = parent;
  C->direction[i] = dir;
  C->status[i] = CONT_SUCCESS;
  return i;
}

/* set + iterate while test (cont_curve2_run without the set). */
static int run_set_curve(cont_curve2 *W, int st) {
  while (st == CONT_SUCCESS && cont_curve2_test(W) == CONT_CONTINUE)
    st = cont_curve2_iterate(W);
  return st;
}

/* The BT point at which Hopf curve i stopped (last located BT). */
static int stop_bt(const cont_curve2_chain *C, int i, cont_curve2_record *r) {
  const cont_curve2 *W = C->curve[i];
  for (int k = cont_curve2_nspecial(W) - 1; k >= 0; k--)
    if (cont_curve2_special(W, k, r) == CONT_SUCCESS &&
        r->label == CONT_CD2_BT && r->status == CONT_SUCCESS)
      return 1;
  return 0;
}

/* Is the BT at (p1, p2) already on a fold curve of the chain? */
static int bt_followed(const cont_curve2_chain *C, double p1, double p2) {
  double tol = C->par.bt_same_tol * (1 + fabs(p1) + fabs(p2));
  for (int i = 0; i < C->ncurves; i++) {
    if (C->kind[i] != CONT_CURVE2_FOLD) continue;
    cont_curve2_record r;
    const cont_curve2 *W = C->curve[i];
    for (int k = 0; k < cont_curve2_nspecial(W); k++)
      if (cont_curve2_special(W, k, &r) == CONT_SUCCESS &&
          r.label == CONT_CD2_BT && r.status == CONT_SUCCESS &&
          fabs(r.p1 - p1) + fabs(r.p2 - p2) <= tol)
        return 1;
    /* the start point of a fold curve handed over at a BT */
    if (C->parent[i] >= 0 && cont_curve2_npoints(W) > 0 &&
        cont_curve2_point(W, 0, &r) == CONT_SUCCESS &&
        fabs(r.p1 - p1) + fabs(r.p2 - p2) <= tol)
      return 1;
  }
  return 0;
}

int cont_curve2_chain_run(cont_curve2_chain *C, int kind, const double *x,
                          const double *p, const double *vec, int direction) {
  if (!C || !x || !p || (kind != CONT_CURVE2_FOLD && kind != CONT_CURVE2_HOPF)
      || direction < -1 || direction > 1)
    return CONT_EINVAL;
  free_curves(C);
  int first = CONT_SUCCESS, st = CONT_SUCCESS;
  for (int d = -1; d <= 1; d += 2) {
    if (direction != 0 && d != direction) continue;
    int i = new_curve(C, kind, -1, d, &st);
    if (i < 0) return st ? st : CONT_SUCCESS;
    C->status[i] = cont_curve2_run(C->curve[i], x, p, vec, d);
  }
  /* breadth first: every Hopf curve that stopped at BT hands over */
  for (int i = 0; i < C->ncurves; i++) {
    if (C->status[i] && first == CONT_SUCCESS) first = C->status[i];
    cont_curve2_record r;
    if (C->kind[i] != CONT_CURVE2_HOPF ||
        cont_curve2_stop_reason(C->curve[i]) != CONT_CURVE2_STOP_BT ||
        !stop_bt(C, i, &r) || bt_followed(C, r.p1, r.p2))
      continue;
    for (int d = -1; d <= 1; d += 2) {
      int j = new_curve(C, CONT_CURVE2_FOLD, i, d, &st);
      if (j < 0) {
        if (st && first == CONT_SUCCESS) first = st;
        break;
      }
      C->status[j] = run_set_curve(
          C->curve[j], cont_curve2_handover(C->curve[j], C->curve[i], d));
    }
  }
  return first;
}

int cont_curve2_chain_ncurves(const cont_curve2_chain *C) {
  return C ? C->ncurves : 0;
}

static int valid(const cont_curve2_chain *C, int i) {
  return C && i >= 0 && i < C->ncurves;
}

const cont_curve2 *cont_curve2_chain_curve(const cont_curve2_chain *C, int i) {
  return valid(C, i) ? C->curve[i] : NULL;
}
int cont_curve2_chain_kind(const cont_curve2_chain *C, int i) {
  return valid(C, i) ? C->kind[i] : 0;
}
int cont_curve2_chain_parent(const cont_curve2_chain *C, int i) {
  return valid(C, i) ? C->parent[i] : -1;
}
int cont_curve2_chain_direction(const cont_curve2_chain *C, int i) {
  return valid(C, i) ? C->direction[i] : 0;
}
int cont_curve2_chain_status(const cont_curve2_chain *C, int i) {
  return valid(C, i) ? C->status[i] : CONT_EINVAL;
}
int cont_curve2_chain_truncated(const cont_curve2_chain *C) {
  return C ? C->truncated : 0;
}
