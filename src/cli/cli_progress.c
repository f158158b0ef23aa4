/* src/cli/cli_progress.c -- the progress line on a terminal (cli_progress.h). */
#include "cli_progress.h"

#include <stdarg.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void cli_progress_begin(cli_progress *p, const char *label) {
  p->on = isatty(fileno(stderr));
  p->shown = 0;
  p->label = label;
  p->last = 0.0;
}

/* "\r<label>: <text>" and erase the rest of the previous line (ESC [K). */
static void draw(cli_progress *p, const char *text) {
  fprintf(stderr, "\r%s: %s\033[K", p->label, text);
  fflush(stderr);
  p->shown = 1;
  p->last = now();
}

int cli_progress_due(const cli_progress *p) {
  return p->on && (!p->shown || now() - p->last >= CLI_PROGRESS_INTERVAL);
}

void cli_progress_count(cli_progress *p, size_t done, size_t total) {
  char text[96];
  if (!p->on || total == 0) return;
  if (done < total && !cli_progress_due(p)) return;
  snprintf(text, sizeof text, "%zu/%zu (%d%%)", done, total,
           (int)(100.0 * (double)done / (double)total));
  draw(p, text);
}

void cli_progress_text(cli_progress *p, const char *fmt, ...) {
  char text[160];
  va_list ap;
  if (!p->on) return;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  draw(p, text);
}

void cli_progress_clear(cli_progress *p) {
  if (!p->on || !p->shown) return;
  fputs("\r\033[K", stderr);
  fflush(stderr);
  p->shown = 0;
}
