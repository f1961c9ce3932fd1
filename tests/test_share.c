/* parallel_share_of (parallel.h), the even cut of the particles among
 * the threads: for each n and team size, the shares are contiguous, in
 * thread order, cover [0, n) exactly, start on a block boundary, and hold
 * numbers of blocks that differ by at most one (the last block of all may
 * be partial). The cut that moves from step to step (shares.h) starts as
 * that one, is that one when it does not fit the team, stays a cut
 * (contiguous, covering, at least a block each) whatever the busy times,
 * does not move when the threads were equally fast, and gives a thread
 * that is twice as slow half as many blocks. */
#include "sph/parallel.h"
#include "sph/shares.h"
#include "sph/stencil.h"

#include "check.h"

#include <stdio.h>
#include <stdlib.h>

static int shares_ok(int n, int block, int threads) {
  int expected_start = 0, smallest = n, largest = 0; /* sizes in blocks */
  for (int t = 0; t < threads; t++) {
    int start, end;
    parallel_share_of(n, block, t, threads, &start, &end);
    if (start != expected_start || end < start || start % block != 0)
      return 0;
    const int size = (end - start + block - 1) / block; /* in blocks */
    smallest = size < smallest ? size : smallest;
    largest = size > largest ? size : largest;
    expected_start = end;
  }
  return expected_start == n && largest - smallest <= 1;
}

/* shares_of by s is parallel_share_of for every thread. */
static int same_as_even(const struct shares *s, int n, int threads) {
  for (int t = 0; t < threads; t++) {
    int a0, a1, b0, b1;
    shares_of(s, n, t, threads, &a0, &a1);
    parallel_share_of(n, STENCIL_BLOCK, t, threads, &b0, &b1);
    if (a0 != b0 || a1 != b1)
      return 0;
  }
  return 1;
}

/* s is a cut of its blocks: from 0 to nblocks, at least a block each, and
 * shares_of gives contiguous particle ranges covering [0, n). */
static int is_cut(const struct shares *s, int n) {
  if (s->cut[0] != 0 || s->cut[s->team] != s->nblocks)
    return 0;
  int expected = 0;
  for (int t = 0; t < s->team; t++) {
    int start, end;
    shares_of(s, n, t, s->team, &start, &end);
    if (s->cut[t + 1] < s->cut[t] + 1 || start != expected || end <= start)
      return 0;
    expected = end;
  }
  return expected == n;
}

/* Steps of threads whose speeds (blocks per second) are speed[t]. */
static void rebalance_steps(struct shares *s, const double *speed, int steps) {
  for (int k = 0; k < steps; k++) {
    double busy[SHARES_MAX_THREADS];
    for (int t = 0; t < s->team; t++)
      busy[t] = (s->cut[t + 1] - s->cut[t]) / speed[t];
    shares_rebalance(s, busy);
  }
}

static void moving_cut(struct check_tally *t) {
  const int n = 1000007;
  struct shares s;
  int ok = 1;
  for (int threads = 1; threads <= 7; threads++) {
    shares_reset(&s, n, threads);
    ok = ok && same_as_even(&s, n, threads);
  }
  check_true(t, "shares_reset is the even cut, 1-7 threads", ok);
  shares_reset(&s, n, 2);
  check_true(t, "a cut for 2 threads is not used for 3 (the even cut)",
             same_as_even(&s, n, 3));
  check_true(t, "a cut for 10^6 particles is not used for 10^5",
             same_as_even(&s, 100000, 2));
  check_true(t, "no cut (NULL) is the even cut", same_as_even(NULL, n, 2));
  shares_reset(&s, n, SHARES_MAX_THREADS + 1);
  check_true(t, "a team larger than SHARES_MAX_THREADS has no cut",
             s.team == 0 && same_as_even(&s, n, SHARES_MAX_THREADS + 1));

  const double equal[3] = {1.0, 1.0, 1.0};
  shares_reset(&s, n, 3);
  const struct shares before = s;
  rebalance_steps(&s, equal, 10);
  check_true(t, "equally fast threads: the cut does not move",
             s.cut[1] == before.cut[1] && s.cut[2] == before.cut[2]);
  const double zero[2] = {0.0, 0.0};
  shares_reset(&s, n, 2);
  shares_rebalance(&s, zero);
  check_true(t, "no clock (busy 0): the cut does not move",
             same_as_even(&s, n, 2));

  const double slow_second[2] = {2.0, 1.0};
  shares_reset(&s, n, 2);
  rebalance_steps(&s, slow_second, 30);
  check_true(t, "2 threads, the second twice as slow: it gets a third of "
                "the blocks (within 2)",
             is_cut(&s, n) && abs(3 * s.cut[1] - 2 * s.nblocks) <= 6);
  const double fast_middle[3] = {1.0, 2.0, 1.0};
  shares_reset(&s, n, 3);
  rebalance_steps(&s, fast_middle, 30);
  check_true(t, "3 threads, the middle one twice as fast: quarter, half, "
                "quarter (within 2 blocks)",
             is_cut(&s, n) && abs(4 * s.cut[1] - s.nblocks) <= 8 &&
                 abs(4 * s.cut[2] - 3 * s.nblocks) <= 8);

  unsigned state = 12345u; /* random busy times: always a cut */
  ok = 1;
  for (int threads = 2; threads <= 7; threads++) {
    shares_reset(&s, 4096 * 7 + 3, threads);
    for (int k = 0; k < 1000 && ok; k++) {
      double busy[SHARES_MAX_THREADS];
      for (int u = 0; u < threads; u++) {
        state = state * 1664525u + 1013904223u;
        busy[u] = 1e-6 + (state >> 8) * 1e-9;
      }
      shares_rebalance(&s, busy);
      ok = is_cut(&s, 4096 * 7 + 3);
    }
  }
  check_true(t, "random busy times, 2-7 threads, 1000 steps: always a cut",
             ok);
  shares_reset(&s, 3 * STENCIL_BLOCK, 3); /* a block each: nothing to move */
  const double uneven[3] = {1.0, 5.0, 1.0};
  rebalance_steps(&s, uneven, 5);
  check_true(t, "as many blocks as threads: a block each, always",
             is_cut(&s, 3 * STENCIL_BLOCK));
}

int main(void) {
  struct check_tally t = {0, 0};
  const int sizes[] = {0, 1, 255, 256, 257, 4095, 4096, 18750, 1000007};
  for (int k = 0; k < (int)(sizeof sizes / sizeof sizes[0]); k++)
    for (int threads = 1; threads <= 7; threads++) {
      char name[96];
      snprintf(name, sizeof name, "n = %d, %d thread(s): shares cut [0, n)",
               sizes[k], threads);
      check_true(&t, name, shares_ok(sizes[k], 256, threads));
    }
  moving_cut(&t);
  return check_summary(&t, "test_share");
}
