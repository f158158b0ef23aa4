/* status.c -- text for vf_ status codes. */
#include "vesflow/status.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "cont/cont_status.h"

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

int vf_status_from_cont(int cont_status) {
  switch (cont_status) {
  case CONT_SUCCESS: return VF_SUCCESS;
  case CONT_CONTINUE: return VF_CONTINUE;
  case CONT_EINVAL: return VF_EINVAL;
  case CONT_ENOMEM: return VF_ENOMEM;
  case CONT_EMAXITER: return VF_EMAXITER;
  case CONT_ESTEP: return VF_ESTEP;
  case CONT_ESING: return VF_ESING;
  case CONT_ECALLBACK: return VF_ECALLBACK;
  case CONT_ERECOVER: return VF_EDOM;
  case CONT_EIO: return VF_EIO;
  default: return VF_EFAILED;
  }
}

void vf_failure_clear(vf_failure *f) {
  memset(f, 0, sizeof *f);
  f->stop_name = "";
  f->residual = f->step = NAN;
  f->param[0] = f->param[1] = f->alpha = f->theta = f->s = NAN;
}

int vf_failure_from_cont(vf_failure *f, int cont_status, int stop_reason,
                         const cont_curve_failure_info *info) {
  vf_failure_clear(f);
  f->status = vf_status_from_cont(cont_status);
  f->cont_status = cont_status;
  f->stop_reason = stop_reason;
  f->stop_name = cont_curve_stop_name(stop_reason);
  if (info) {
    if (info->nres > 0 && info->res) f->residual = info->res[info->nres - 1];
    f->step = info->h_last;
    snprintf(f->what, sizeof f->what, "%s", info->what ? info->what : "");
  }
  return f->status;
}

int vf_failure_set(vf_failure *f, int status, const char *what) {
  vf_failure_clear(f);
  f->status = status;
  snprintf(f->what, sizeof f->what, "%s", what ? what : "");
  return status;
}

void vf_failure_set_point(vf_failure *f, double param0, double param1,
                          double alpha, double theta, double s) {
  f->has_point = 1;
  f->param[0] = param0;
  f->param[1] = param1;
  f->alpha = alpha;
  f->theta = theta;
  f->s = s;
}
