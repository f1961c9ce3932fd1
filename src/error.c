#include "sph/error.h"

#include <stdarg.h>
#include <stdio.h>

/* The start of every report. stderr is locked until finish_report, so a
 * report from one thread is never broken by another's. */
static void begin_report(void) {
  fflush(stdout);
  flockfile(stderr);
  fputs("sph1d: error: ", stderr);
}

static int finish_report(const char *fmt, va_list args) {
  vfprintf(stderr, fmt, args);
  fputc('\n', stderr);
  funlockfile(stderr);
  return -1;
}

int error_report(const char *fmt, ...) {
  va_list args;
  begin_report();
  va_start(args, fmt);
  const int rc = finish_report(fmt, args);
  va_end(args);
  return rc;
}

/* "<where>: <kind> '<name>': <message>", the one form of a report about
 * one named item of an input. */
static int report_item(const char *where, const char *kind, const char *name,
                       const char *fmt, va_list args) {
  begin_report();
  fprintf(stderr, "%s: %s '%s': ", where, kind, name);
  return finish_report(fmt, args);
}

int error_report_key(const char *where, const char *key, const char *fmt,
                     ...) {
  va_list args;
  va_start(args, fmt);
  const int rc = report_item(where, "key", key, fmt, args);
  va_end(args);
  return rc;
}

int error_report_item(const char *where, const char *kind, const char *name,
                      const char *fmt, ...) {
  va_list args;
  va_start(args, fmt);
  const int rc = report_item(where, kind, name, fmt, args);
  va_end(args);
  return rc;
}

int error_into(char *errbuf, int errlen, const char *fmt, ...) {
  if (errbuf != NULL && errlen > 0) {
    va_list args;
    va_start(args, fmt);
    vsnprintf(errbuf, (size_t)errlen, fmt, args);
    va_end(args);
  }
  return -1;
}

void error_clear(char *errbuf, int errlen) {
  if (errbuf != NULL && errlen > 0)
    errbuf[0] = '\0';
}
