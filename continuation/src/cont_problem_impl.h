/* cont_problem_impl.h -- engine-internal evaluations of cont_problem.c that
 * are not part of the public cont/cont_problem.h. */
#ifndef CONT_PROBLEM_IMPL_H
#define CONT_PROBLEM_IMPL_H

#include "cont/cont_problem.h"

/* B(q, e_z) for z = 0..n-1 into column z of out (n x n, column-major),
 * each column equal to cont_eval_B(E, x, p, q, e_z, .).  With an exact
 * dense Jacobian, B from it and step control (the defaults), the four
 * shifted Jacobians of the first stencil pair are shared by all columns
 * (4 Jacobians instead of 4 n); a column whose pair is not accepted at the
 * first step is computed by cont_eval_B.  Otherwise n calls of cont_eval_B. */
int cont_eval_B_unit_columns(cont_eval *E, const double *x, const double *p,
                             const double *q, double *out);

#endif
