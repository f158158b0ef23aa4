/* vesflow/status.h -- status codes of the vf_ library.
 *
 * Every vf_ function that can fail returns one of these (0 = success).
 * Callbacks supplied by users follow the SUNDIALS convention instead:
 * 0 success, > 0 recoverable (the caller shrinks the step), < 0 fatal. */
#ifndef VESFLOW_STATUS_H
#define VESFLOW_STATUS_H

#include "cont/cont_curve.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  VF_CONTINUE = -2, /* returned by a *_test function: not done, iterate
                       again (as GSL_CONTINUE); never an error */
  VF_SUCCESS = 0,
  VF_EINVAL = 1,    /* argument out of its documented range */
  VF_ENOMEM = 2,    /* allocation failed */
  VF_EMAXITER = 3,  /* iteration did not converge within its budget */
  VF_ESTEP = 4,     /* step size fell below its minimum */
  VF_ESING = 5,     /* singular matrix / degenerate configuration */
  VF_EDOM = 6,      /* evaluation point outside the model's domain */
  VF_EIO = 7,       /* file could not be opened or written */
  VF_ECALLBACK = 8, /* a user callback reported a fatal failure */
  VF_EUNDECIDED = 9,/* a classification did not settle within its cap */
  VF_EFAILED = 10,  /* generic numerical failure (see the message) */
  VF_EWORK = 11     /* work limit reached: a trajectory or classification
                       took more steps than its params' max_steps allows */
};

/* Human-readable text for a status code; never NULL. */
const char *vf_strerror(int status);

/* The one mapping from an engine status (cont/cont_status.h) to a model
 * status: CONT_SUCCESS, CONT_CONTINUE, EINVAL, ENOMEM, EMAXITER, ESTEP,
 * ESING, ECALLBACK, EIO map to their VF_ namesakes; CONT_ERECOVER (a
 * callback refused the point: the model's domain, vesflow/problem.h) to
 * VF_EDOM; every other failure (LAPACK, ARPACK, sparse, NaN, generic) to
 * VF_EFAILED. */
int vf_status_from_cont(int cont_status);

/* Why a continuation run of the engine stopped early, as the results of
 * vesflow/boundary.h (per curve end) and vesflow/continue.h (per branch)
 * keep it.  All zero / NaN / "" when nothing failed (status VF_SUCCESS). */
typedef struct {
  int status;            /* the model status (vf_status_from_cont, or the
                            model's own reason, e.g. VF_ENOMEM) */
  int cont_status;       /* the engine's status (cont_strerror); CONT_SUCCESS
                            when the engine did not fail (e.g. a store of
                            the model was full) */
  int stop_reason;       /* the tracer's stop reason (CONT_CURVE_* of
                            cont/cont_curve.h, or a curve type's own) */
  const char *stop_name; /* its name (cont_curve_stop_name; "" when the
                            engine did not fail); static, never NULL */
  double residual;       /* |H|_inf of the last corrector iterate of the
                            failed attempt; NaN if there was none */
  double step;           /* arclength step of the failed attempt; NaN if
                            none */
  int has_point;         /* 1 if the run kept a point before it failed */
  double param[2];       /* the last good point: boundary (visc, shear);
                            continue (parameter value, NaN) */
  double alpha, theta, s;/* ... and its fixed point */
  char what[96];         /* the engine's text ("step below minimum", ...) */
} vf_failure;

/* Clear *f (status VF_SUCCESS, no point). */
void vf_failure_clear(vf_failure *f);
/* Fill *f from the engine: cont_status (mapped by vf_status_from_cont),
 * stop reason, and the tracer's failure record info (may be NULL: no
 * residual / step).  The last good point is left unset (has_point 0) for
 * the caller, which knows its coordinates (vf_failure_set_point).  Returns
 * f->status. */
int vf_failure_from_cont(vf_failure *f, int cont_status, int stop_reason,
                         const cont_curve_failure_info *info);
/* A failure of the model's own (no engine status): status and text. */
int vf_failure_set(vf_failure *f, int status, const char *what);
void vf_failure_set_point(vf_failure *f, double param0, double param1,
                          double alpha, double theta, double s);

#ifdef __cplusplus
}
#endif
#endif
