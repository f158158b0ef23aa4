/* status.c -- text for vf_ status codes. */
#include "vesflow/status.h"

#include <stdarg.h>
#include <stdio.h>

#include "status_internal.h"

const char *vf_strerror(int status) {
  switch (status) {
  case VF_CONTINUE: return "not done: iterate again";
  case VF_SUCCESS: return "success";
  case VF_EINVAL: return "invalid argument";
  case VF_ENOMEM: return "out of memory";
  case VF_EMAXITER: return "no convergence within the iteration limit";
  case VF_ESTEP: return "step size below its minimum";
  case VF_ESING: return "singular matrix";
  case VF_EDOM: return "point outside the model domain";
  case VF_EIO: return "input/output error";
  case VF_ECALLBACK: return "callback reported a fatal failure";
  case VF_EUNDECIDED: return "classification undecided within its cap";
  case VF_EFAILED: return "numerical failure";
  case VF_EWORK: return "work limit reached (more integration steps than max_steps allows)";
  default: return "unknown status";
  }
}

int vf__invalid(char *msg, size_t len, const char *fmt, ...) {
  if (msg && len) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, len, fmt, ap);
    va_end(ap);
  }
  return VF_EINVAL;
}
