/* tests/check.h -- the tiny assertion harness shared by every test program.
 *
 * One assertion prints one line:  "ok   <description>  (got ..., want ...)"
 * or "FAIL <description> ...".  check_done() prints "N passed, M failed" and
 * returns the exit status for main().  Header-only; the tally lives in a
 * struct owned by the test program, so nothing here is global. */
#ifndef VESFLOW_TESTS_CHECK_H
#define VESFLOW_TESTS_CHECK_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

typedef struct {
  int passed;
  int failed;
} check_tally;

static inline void check_vreport(check_tally *t, int ok, const char *detail,
                          const char *fmt, va_list ap) {
  printf("%s ", ok ? "ok  " : "FAIL");
  vprintf(fmt, ap);
  if (detail && detail[0]) printf("  (%s)", detail);
  printf("\n");
  fflush(stdout);
  if (ok) t->passed++; else t->failed++;
}

/* Boolean assertion. */
static inline int check_true(check_tally *t, int cond, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  check_vreport(t, cond != 0, "", fmt, ap);
  va_end(ap);
  return cond != 0;
}

/* |got - want| <= atol + rtol*|want|, and got finite. */
static inline int check_close(check_tally *t, double got, double want, double rtol,
                       double atol, const char *fmt, ...) {
  char detail[160];
  double err = fabs(got - want);
  int ok = isfinite(got) && err <= atol + rtol * fabs(want);
  snprintf(detail, sizeof detail, "got %.15g, want %.15g, |err| %.3g", got,
           want, err);
  va_list ap;
  va_start(ap, fmt);
  check_vreport(t, ok, detail, fmt, ap);
  va_end(ap);
  return ok;
}

/* got <= bound (e.g. an error estimate), and got finite. */
static inline int check_le(check_tally *t, double got, double bound, const char *fmt,
                    ...) {
  char detail[128];
  int ok = isfinite(got) && got <= bound;
  snprintf(detail, sizeof detail, "got %.6g, bound %.6g", got, bound);
  va_list ap;
  va_start(ap, fmt);
  check_vreport(t, ok, detail, fmt, ap);
  va_end(ap);
  return ok;
}

static inline int check_done(const check_tally *t) {
  printf("%d passed, %d failed\n", t->passed, t->failed);
  return t->failed == 0 ? 0 : 1;
}

#endif
