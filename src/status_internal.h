/* src/status_internal.h -- private: the one helper that fills a caller's
 * message buffer for a refused parameter set. */
#ifndef VESFLOW_STATUS_INTERNAL_H
#define VESFLOW_STATUS_INTERNAL_H

#include <stddef.h>

/* printf-style text into msg (when msg != NULL and len > 0); returns
 * VF_EINVAL so a check can end with "return vf__invalid(...)". */
int vf__invalid(char *msg, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
