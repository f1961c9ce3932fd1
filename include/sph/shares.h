/* The cut of a step's particles among the threads of its one parallel
 * region (integrate.c), moved from step to step so that the threads end
 * their sweeps together. On a shared host one vCPU can run slower than
 * the other for tens of steps; with the even cut of parallel_share the
 * other then waits at the sweep's last barrier (0.5-6 ms of a 20 ms step
 * at 10^6 particles, for stretches of 10 steps and more). The results do
 * not depend on the cut: every block's numbers are the same whichever
 * thread makes them. */
#ifndef SPH_SHARES_H
#define SPH_SHARES_H

enum { SHARES_MAX_THREADS = 64 };

struct shares {
  int team;    /* the cut is for this many threads; 0: no cut yet */
  int nblocks; /* and for this many stencil blocks */
  int cut[SHARES_MAX_THREADS + 1]; /* thread t: blocks [cut[t], cut[t+1]) */
  int held; /* tests: a pair of threads meets at cut[1] (integrate.c) */
};

/* Thread t's particles [*start, *end) of [0, n) in a team of team: by the
 * cut s if it is one for that team and n (s may be NULL), else the even
 * cut of parallel_share_of in blocks of STENCIL_BLOCK. */
void shares_of(const struct shares *s, int n, int t, int team, int *start,
               int *end);

/* s becomes the even cut of n particles for team (no cut, team = 0, for
 * a team larger than SHARES_MAX_THREADS). */
void shares_reset(struct shares *s, int n, int team);

/* Moves each boundary of the cut halfway towards where it would have
 * had to be for every thread to end at the same time at the speed it had
 * (its blocks in busy[t] seconds: the step's region times from one clock
 * reading before it to the end of the thread's sweep), so that a slower
 * thread gets fewer blocks. Every thread keeps at least one block. No
 * change if a busy time is not positive (no clock) or a share is empty
 * (fewer blocks than threads). */
void shares_rebalance(struct shares *s, const double *busy);

/* After a step of team threads over n particles by the cut s:
 * shares_rebalance if s was the cut used, else shares_reset. */
void shares_update(struct shares *s, int n, int team, const double *busy);

#endif
