/* The progress of a run (progress.h). */
#include "sph/progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

enum { PROGRESS_NONE = 0, PROGRESS_LINE = 1, PROGRESS_SNAPSHOTS = 2 };

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

struct progress progress_start(const struct params *par, long step) {
  struct progress pr = {PROGRESS_NONE, now(), 0.0, step, 0};
  if (!par->quiet)
    pr.mode = isatty(STDOUT_FILENO) ? PROGRESS_LINE : PROGRESS_SNAPSHOTS;
  pr.last_shown = pr.started;
  return pr;
}

void progress_step(struct progress *pr, long step, double t, double tmax,
                   double dt, int n) {
  if (pr->mode != PROGRESS_LINE)
    return;
  const double wall = now();
  if (wall - pr->last_shown < PROGRESS_INTERVAL)
    return;
  pr->last_shown = wall;
  const double elapsed = wall - pr->started;
  const double rate = (double)(step - pr->first_step) * n / elapsed;
  const double left = t > 0.0 ? elapsed * (tmax - t) / t : 0.0;
  printf("\r step %ld  t = %.6g / %.6g  dt = %.3g  %.3g particles/s  %.0f s left ",
         step, t, tmax, dt, rate, left);
  fflush(stdout);
  pr->shown = 1;
}

void progress_snapshot(struct progress *pr, int index, long step, double t) {
  if (pr->mode != PROGRESS_SNAPSHOTS)
    return;
  printf(" snapshot %d: t = %.6g, step %ld, %.1f s\n", index, t, step,
         now() - pr->started);
  fflush(stdout);
}

void progress_end(struct progress *pr) {
  if (pr->shown)
    putchar('\n');
  pr->shown = 0;
}
