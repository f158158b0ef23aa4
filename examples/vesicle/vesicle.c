/* vesicle.c -- the vesicle library from C, without the vesflow command:
 * the tank-treading fixed points of one parameter set and the tank-treading
 * boundary (fold and Hopf curves) in the (eta_in*, shear) plane of one V*.
 *
 * Usage: vesicle [VSTAR [ETA_IN ETA_MB SHEAR]]  (defaults 0.78, 2.385, 0, 2.5)
 * Output lines (space-separated key=value, read by scripts/test-install):
 *   fixed_point alpha_D= theta= stable= type= residual=
 *   boundary kind= label= eta_in= shear= alpha_D= theta=   (every 10th point
 *            of the curve segments that bound the tank-treading region)
 *   special type= eta_in= shear=                           (BT, cusp, ...) */
#include <stdio.h>
#include <stdlib.h>

#include "vesflow/boundary.h"
#include "vesflow/fixed_points.h"
#include "vesflow/model.h"
#include "vesflow/shape_table.h"
#include "vesflow/status.h"

int main(int argc, char **argv) {
  vf_params par;
  vf_params_default(&par);               /* V* 0.78, eta_in* 1, eta_mb* 0 */
  par.vstar = argc > 1 ? atof(argv[1]) : 0.78;
  par.eta_in = argc > 4 ? atof(argv[2]) : 2.385;
  par.eta_mb = argc > 4 ? atof(argv[3]) : 0.0;
  par.shear = argc > 4 ? atof(argv[4]) : 2.5;
  char msg[256];
  if (vf_params_check(&par, msg, sizeof msg) != VF_SUCCESS) {
    fprintf(stderr, "vesicle: %s\n", msg);
    return 2;
  }
  int st;
  /* One shape table per V* (Chebyshev series of F, f2, f3 along the family),
   * shared read-only by every model on it. */
  vf_shape_table *table = vf_shape_table_alloc(par.vstar, NULL, &st);
  vf_model *m = table ? vf_model_alloc(table, &par, &st) : NULL;
  if (!m) {
    fprintf(stderr, "vesicle: %s\n", vf_strerror(st));
    return 1;
  }

  /* 1. Every tank-treading fixed point, with its eigenvalues. */
  vf_fp_workspace *fpw = vf_fp_alloc(NULL);
  vf_fixed_point fp[VF_FP_MAX_POINTS];
  size_t nfp = 0;
  st = vf_fp_find(fpw, m, fp, VF_FP_MAX_POINTS, &nfp);
  if (st != VF_SUCCESS) fprintf(stderr, "vesicle: fixed points: %s\n", vf_strerror(st));
  for (size_t i = 0; i < nfp && i < VF_FP_MAX_POINTS; i++)
    printf("fixed_point alpha_D=%.15g theta=%.15g stable=%d type=%s residual=%.3g\n",
           fp[i].alpha, fp[i].theta, fp[i].stable, vf_fp_type_name(fp[i].type),
           fp[i].residual);

  /* 2. The tank-treading boundary in (eta_in*, shear) at this eta_mb*. */
  vf_bd_workspace *bd = vf_bd_alloc(table, &par, VF_BD_PLANE_ETA_IN, NULL, &st, msg, sizeof msg);
  if (!bd || (st = vf_bd_run(bd)) != VF_SUCCESS) {
    fprintf(stderr, "vesicle: boundary: %s\n", bd ? vf_bd_message(bd) : msg);
    return 1;
  }
  for (size_t c = 0; c < vf_bd_ncurves(bd); c++) {
    const vf_bd_curve *cv = vf_bd_get_curve(bd, c);
    for (size_t i = 0; i < cv->npoints; i += 10) {
      const vf_bd_point *q = vf_bd_get_point(bd, c, i);
      if (q->boundary)
        printf("boundary kind=%s label=%s eta_in=%.15g shear=%.15g alpha_D=%.15g theta=%.15g\n",
               cv->kind == VF_BD_FOLD ? "fold" : "hopf", vf_bd_label_name(q->label),
               q->visc, q->shear, q->alpha, q->theta);
    }
  }
  for (size_t k = 0; k < vf_bd_nspecial(bd); k++) {
    const vf_bd_special *sp = vf_bd_get_special(bd, k);
    if (sp->type != VF_BD_SP_END)
      printf("special type=%s eta_in=%.15g shear=%.15g\n", vf_bd_sp_name(sp->type),
             sp->visc, sp->shear);
  }
  vf_bd_free(bd);
  vf_fp_free(fpw);
  vf_model_free(m);
  vf_shape_table_free(table);
  return 0;
}
