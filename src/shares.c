#include "sph/shares.h"

#include "sph/parallel.h"
#include "sph/stencil.h"

#include <stddef.h>

static int fits(const struct shares *s, int n, int team) {
  return s != NULL && s->team == team && s->nblocks == stencil_blocks(n);
}

void shares_of(const struct shares *s, int n, int t, int team, int *start,
               int *end) {
  if (!fits(s, n, team)) {
    parallel_share_of(n, STENCIL_BLOCK, t, team, start, end);
    return;
  }
  const int first = s->cut[t] * STENCIL_BLOCK;
  *start = first < n ? first : n;
  *end = s->cut[t + 1] > s->cut[t] ? stencil_block_stop(n, s->cut[t + 1] - 1)
                                   : *start;
}

void shares_reset(struct shares *s, int n, int team) {
  s->team = 0;
  s->held = 0;
  s->nblocks = stencil_blocks(n);
  if (team < 1 || team > SHARES_MAX_THREADS)
    return;
  for (int t = 0; t <= team; t++)
    s->cut[t] = (int)((long)s->nblocks * t / team); /* as parallel_share_of */
  s->team = team;
}

void shares_update(struct shares *s, int n, int team, const double *busy) {
  if (fits(s, n, team))
    shares_rebalance(s, busy);
  else
    shares_reset(s, n, team);
}

/* The boundary before thread t that would have given the threads equal
 * times at their speeds (blocks per second), out of nblocks. */
static int balanced_cut(const struct shares *s, const double *speed,
                        double total_speed, int t) {
  double before = 0.0;
  for (int u = 0; u < t; u++)
    before += speed[u];
  return (int)(s->nblocks * (before / total_speed) + 0.5);
}

void shares_rebalance(struct shares *s, const double *busy) {
  const int team = s->team;
  double speed[SHARES_MAX_THREADS], total = 0.0;
  for (int t = 0; t < team; t++) {
    const int blocks = s->cut[t + 1] - s->cut[t];
    if (!(busy[t] > 0.0) || blocks < 1)
      return;
    speed[t] = blocks / busy[t];
    total += speed[t];
  }
  int target[SHARES_MAX_THREADS + 1];
  for (int t = 1; t < team; t++)
    target[t] = balanced_cut(s, speed, total, t);
  for (int t = 1; t < team; t++) { /* halfway, then at least a block each */
    int cut = s->cut[t] + (target[t] - s->cut[t]) / 2;
    const int lowest = s->cut[t - 1] + 1, highest = s->nblocks - (team - t);
    cut = cut < lowest ? lowest : cut;
    s->cut[t] = cut > highest ? highest : cut;
  }
}
