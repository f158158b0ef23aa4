/* cont_status.c -- text for cont_ status codes; the allocators' verdict
 * (cont_refuse.h). */
#include "cont/cont_status.h"

#include "cont_refuse.h"

const char *cont_strerror(int status) {
  switch (status) {
  case CONT_SUCCESS: return "success";
  case CONT_EINVAL: return "invalid argument";
  case CONT_ENOMEM: return "out of memory";
  case CONT_EMAXITER: return "no convergence within the iteration limit";
  case CONT_ESTEP: return "step size below its minimum";
  case CONT_ESING: return "singular matrix";
  case CONT_ECALLBACK: return "callback reported a fatal failure";
  case CONT_ERECOVER: return "callback reported a recoverable failure";
  case CONT_ELAPACK: return "LAPACK error";
  case CONT_EARPACK: return "ARPACK error or no convergence";
  case CONT_ESPARSE: return "sparse factorisation failed";
  case CONT_EIO: return "output error";
  case CONT_CONTINUE: return "not done: iterate again";
  case CONT_EFAILED: return "numerical failure";
  case CONT_ENAN: return "callback returned NaN or Inf with status 0";
  default: return "unknown status";
  }
}

void cont_report_status(int *status, const char **why, int st,
                        const char *text) {
  if (status) *status = st;
  if (why) *why = text;
}
