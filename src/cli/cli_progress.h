/* src/cli/cli_progress.h -- one progress line on stderr, shown only when
 * stderr is a terminal (isatty): rewritten in place with '\r' and erased at
 * the end, so pipes, files and CI logs never see it.
 *
 *   cli_progress pg;
 *   cli_progress_begin(&pg, "sweep");
 *   ... cli_progress_count(&pg, done, total);     "sweep: 12/40 (30%)"
 *   ... cli_progress_text(&pg, "V* %g", v);       "sweep: V* 0.78"
 *   ... if (cli_progress_due(&pg)) cli_progress_text(&pg, ...);  (frequent)
 *   cli_progress_clear(&pg);  (before other stderr output, and at the end)
 *
 * The state lives in the caller's struct (no allocation, nothing global).
 * Updates are drawn at most every CLI_PROGRESS_INTERVAL seconds (the first
 * one and the one that completes a count always), so a fast loop costs a
 * clock read per call.  Not thread-safe: call it from one thread at a time
 * (the sweep's progress callback is serialised by the library). */
#ifndef VESFLOW_CLI_PROGRESS_H
#define VESFLOW_CLI_PROGRESS_H

#include <stddef.h>

#define CLI_PROGRESS_INTERVAL 0.1 /* seconds between two redraws */

typedef struct {
  int on;            /* stderr is a terminal */
  int shown;         /* a line is on the screen */
  const char *label; /* "sweep", "paper", ... (borrowed) */
  double last;       /* time of the last redraw (CLOCK_MONOTONIC, s) */
} cli_progress;

/* Start: on only when stderr is a terminal; nothing is drawn yet. */
void cli_progress_begin(cli_progress *p, const char *label);
/* "label: done/total (pct%)". */
void cli_progress_count(cli_progress *p, size_t done, size_t total);
/* "label: <text>" (always drawn: text updates are rare). */
void cli_progress_text(cli_progress *p, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* 1 when a redraw is due (on a terminal, and nothing shown yet or the last
 * redraw CLI_PROGRESS_INTERVAL ago): for frequent updates through _text. */
int cli_progress_due(const cli_progress *p);
/* Erase the line if one is shown (the next output starts at column 0). */
void cli_progress_clear(cli_progress *p);

#endif
