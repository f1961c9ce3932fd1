/* What a long run says while it runs: on a terminal, one status line
 * updated in place (step, t / tmax, dt, particles per second, time left),
 * at most PROGRESS_INTERVAL apart; otherwise a plain line per snapshot;
 * nothing with quiet = 1. */
#ifndef SPH_PROGRESS_H
#define SPH_PROGRESS_H

#include "sph/params.h"

#define PROGRESS_INTERVAL 0.25 /* seconds between status lines */

struct progress {
  int mode;           /* PROGRESS_NONE, _LINE (a terminal), _SNAPSHOTS */
  double started;     /* wall clock at progress_start */
  double last_shown;  /* wall clock of the last status line */
  long first_step;    /* the step the run started from */
  int shown;          /* 1 once a status line is on the terminal */
};

struct progress progress_start(const struct params *par, long step);
/* After each step: the status line, if it is time for one. */
void progress_step(struct progress *pr, long step, double t, double tmax,
                   double dt, int n);
/* After each snapshot: its line, when stdout is not a terminal. */
void progress_snapshot(struct progress *pr, int index, long step, double t);
/* Ends the status line before the run's last words. */
void progress_end(struct progress *pr);

#endif
