/* vesflow/status.h -- status codes of the vf_ library.
 *
 * Every vf_ function that can fail returns one of these (0 = success).
 * Callbacks supplied by users follow the SUNDIALS convention instead:
 * 0 success, > 0 recoverable (the caller shrinks the step), < 0 fatal. */
#ifndef VESFLOW_STATUS_H
#define VESFLOW_STATUS_H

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

#ifdef __cplusplus
}
#endif
#endif
