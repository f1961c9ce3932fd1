/* Error reports: every "sph1d: error: <message>" goes through here. The
 * runs never exit from deep inside: the caller returns -1, so everything
 * written so far is kept. */
#ifndef SPH_ERROR_H
#define SPH_ERROR_H

#if defined(__GNUC__)
#define SPH_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define SPH_PRINTF(a, b)
#endif

/* Prints "sph1d: error: <message>" and a newline on stderr, after
 * flushing stdout. Returns -1, so a site can write return error_report(...). */
int error_report(const char *fmt, ...) SPH_PRINTF(1, 2);

/* The same for a bad parameter: "sph1d: error: <where>: key '<key>':
 * <message>", where is the origin of the value (file:line, command line).
 * Returns -1. */
int error_report_key(const char *where, const char *key, const char *fmt,
                     ...) SPH_PRINTF(3, 4);

/* The same for one item of another input, a snapshot's dataset or
 * attribute: "sph1d: error: <where>: <kind> '<name>': <message>", e.g.
 * "runs/sod/snap_00002.h5: dataset 'h': particle id 7 has h = -1 (...)".
 * Returns -1. */
int error_report_item(const char *where, const char *kind, const char *name,
                      const char *fmt, ...) SPH_PRINTF(4, 5);

/* For code that reports to its caller rather than to the user (the exact
 * solvers): the message into errbuf (if not NULL, errlen > 0), nothing
 * printed. Returns -1. */
int error_into(char *errbuf, int errlen, const char *fmt, ...)
    SPH_PRINTF(3, 4);

/* Empties errbuf (if not NULL, errlen > 0): no message yet. */
void error_clear(char *errbuf, int errlen);

#endif
