/* cont/cont_status.h -- status codes of the cont_ engine.
 *
 * Every cont_ function that can fail returns one of these (0 = success).
 * User callbacks (f, Jacobian, ...) return 0 on success, > 0 for a
 * recoverable failure (the engine shrinks the step and retries), < 0 for a
 * fatal one (the engine stops and keeps what it has computed). */
#ifndef CONT_STATUS_H
#define CONT_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

enum {
  CONT_CONTINUE = -2,  /* returned by a *_test function: not done, iterate
                          again (as GSL_CONTINUE); never an error */
  CONT_SUCCESS = 0,
  CONT_EINVAL = 1,     /* argument out of its documented range */
  CONT_ENOMEM = 2,     /* allocation failed */
  CONT_EMAXITER = 3,   /* Newton (or another iteration) did not converge */
  CONT_ESTEP = 4,      /* continuation step fell below its minimum */
  CONT_ESING = 5,      /* singular (bordered) matrix */
  CONT_ECALLBACK = 6,  /* a callback reported a fatal failure */
  CONT_ERECOVER = 7,   /* a callback reported a recoverable failure */
  CONT_ELAPACK = 8,    /* LAPACK reported an error */
  CONT_EARPACK = 9,    /* ARPACK reported an error or did not converge */
  CONT_ESPARSE = 10,   /* sparse factorisation failed */
  CONT_EIO = 11,       /* output could not be written */
  CONT_EFAILED = 13,   /* generic numerical failure */
  CONT_ENAN = 14       /* a callback returned 0 (success) but its output
                          holds NaN or Inf */
};

/* Human-readable text for a status code; never NULL. */
const char *cont_strerror(int status);

#ifdef __cplusplus
}
#endif
#endif
