/* cont_refuse.h -- private helper of the engine's *_alloc_status functions
 * (not installed): the one place that reports an allocator's verdict. */
#ifndef CONT_REFUSE_PRIVATE_H
#define CONT_REFUSE_PRIVATE_H

/* *status = st and *why = text (static storage), each when not NULL. */
void cont_report_status(int *status, const char **why, int st,
                        const char *text);

#endif
