/* The claims of a pair of threads that sweep towards each other
 * (meeting.h): whatever order the two sides ask in, and for however many
 * blocks, every block goes to exactly one side, side 0's from the first
 * block up and side 1's from the last down; a side gets fewer than it
 * asked for only when the blocks run out; a held seam is kept exactly;
 * the chunk sizes shrink as the blocks left do. Then the same with two
 * OpenMP threads asking at once, many times over; and of two threads
 * arriving at the seam, one is the last, and sees what the other wrote. */
#include "sph/meeting.h"
#include "sph/parallel.h"

#include "check.h"

#include <stdio.h>
#include <stdlib.h>

static unsigned next_random(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return *state >> 8;
}

/* Every block is exactly one side's, side 0 below the seam. */
static int one_side_each(const struct meeting *m) {
  int ok = m->taken[0] + m->taken[1] == m->nblocks;
  for (int b = 0; b < m->nblocks && ok; b++)
    ok = meeting_has(m, 0, b) != meeting_has(m, 1, b) &&
         meeting_has(m, 0, b) == (b < meeting_seam(m));
  return ok;
}

/* Both sides ask for random numbers of blocks (1-70, or all) in a random
 * order until both have got fewer than they asked for: 1 if no grant
 * broke the rules (short only when none were left, or the side's most
 * was reached; nothing after a short one), every block went to one side,
 * and the seam is want_seam (if >= 0). */
static int interleaving(int nblocks, int seam, unsigned *state,
                        int want_seam) {
  struct meeting m;
  meeting_start(&m, nblocks, seam);
  int done[2] = {0, 0}, ok = 1;
  while (!(done[0] && done[1])) {
    const int side = done[0] ? 1 : done[1] ? 0 : (int)(next_random(state) & 1);
    const int want = next_random(state) % 8 == 0
                         ? nblocks
                         : 1 + (int)(next_random(state) % 70);
    const int left = meeting_left(&m);
    const int room = m.most[side] - m.taken[side];
    const int got = meeting_take(&m, side, want);
    const int expected = want < left ? want : left;
    ok = ok && got == (expected < room ? expected : room);
    done[side] = got < want;
  }
  return ok && one_side_each(&m) &&
         (want_seam < 0 || meeting_seam(&m) == want_seam);
}

static void sequential(struct check_tally *t) {
  const int sizes[] = {0, 1, 2, 3, 4, 5, 7, 64, 391, 3907};
  enum { NSIZES = sizeof sizes / sizeof sizes[0] };
  unsigned state = 2026u;
  int ok = 1;
  for (int k = 0; k < NSIZES; k++)
    for (int r = 0; r < 300; r++)
      ok = ok && interleaving(sizes[k], -1, &state, -1);
  check_true(t, "free meeting, 0-3907 blocks, 300 random orders and sizes "
                "each: every block to one side, grants short only at the end",
             ok);
  ok = 1;
  for (int k = 0; k < NSIZES; k++)
    for (int seam = 0; seam <= sizes[k]; seam += 1 + sizes[k] / 50)
      for (int r = 0; r < 20; r++)
        ok = ok && interleaving(sizes[k], seam, &state, seam);
  check_true(t, "held seams 0..nblocks, random orders: side 0 gets "
                "exactly [0, seam)",
             ok);

  struct meeting m;
  meeting_start(&m, 100, -1);
  const int a = meeting_take(&m, 1, 30), b = meeting_take(&m, 0, 60);
  const int c = meeting_take(&m, 1, 30), d = meeting_take(&m, 0, 5);
  check_true(t, "100 blocks: side 1 30, side 0 60, side 1 gets the 10 "
                "left of 30, then side 0 none; seam at 60",
             a == 30 && b == 60 && c == 10 && d == 0 && one_side_each(&m) &&
                 meeting_seam(&m) == 60 && meeting_has(&m, 1, 99) &&
                 meeting_has(&m, 1, 60) && !meeting_has(&m, 1, 59));

  const int up_left[] = {0, 3, 4, 7, 8, 100, 256, 257, 10000};
  const int up_want[] = {1, 1, 1, 1, 2, 25, 64, 64, 64};
  const int down_left[] = {0, 15, 16, 63, 64, 255, 256, 10000};
  const int down_want[] = {1, 1, 4, 4, 16, 16, 64, 64};
  ok = 1;
  for (int k = 0; k < 9; k++)
    ok = ok && meeting_chunk_up(up_left[k]) == up_want[k];
  for (int k = 0; k < 8; k++)
    ok = ok && meeting_chunk_down(down_left[k]) == down_want[k];
  check_true(t, "chunks: side 0 a quarter of those left (1-64), side 1 64, "
                "16, 4, 1 as fewer than 4 times as many are left",
             ok);
}

/* Two threads take random chunks at once, each marking the blocks it got
 * (side 0 with 1, side 1 with 2): every block marked once, by side 0
 * below the seam and side 1 above it. */
static int concurrent_round(int nblocks, int seam, int *marks,
                            unsigned seed) {
  struct meeting m;
  meeting_start(&m, nblocks, seam);
  for (int b = 0; b < nblocks; b++)
    marks[b] = 0;
  int threads = 1;
#pragma omp parallel num_threads(2)
  {
    const int side = parallel_thread();
#pragma omp single
    threads = parallel_threads();
    unsigned state = seed + 7u * (unsigned)side;
    for (;;) {
      const int want = 1 + (int)(next_random(&state) % 70);
      const int before = m.taken[side], got = meeting_take(&m, side, want);
      for (int k = before; k < before + got; k++) {
        const int b = side == 0 ? k : nblocks - 1 - k;
#pragma omp atomic update
        marks[b] += 1 + side;
      }
      if (got < want)
        break;
    }
  }
  const int meet = meeting_seam(&m);
  int ok = threads == 2; /* OpenMP gave the region both threads */
  for (int b = 0; b < nblocks && ok; b++)
    ok = marks[b] == (b < meet ? 1 : 2);
  return ok && one_side_each(&m) && (seam < 0 || meet == seam);
}

static void concurrent(struct check_tally *t) {
  enum { NBLOCKS = 3907, ROUNDS = 2000 };
  int *marks = malloc(NBLOCKS * sizeof *marks);
  int ok = marks != NULL;
  for (int r = 0; r < ROUNDS && ok; r++)
    ok = concurrent_round(NBLOCKS, -1, marks, (unsigned)r) &&
         concurrent_round(1 + r % 7, -1, marks, (unsigned)r) &&
         concurrent_round(NBLOCKS, r % (NBLOCKS + 1), marks, (unsigned)r);
  free(marks);
  check_true(t, "2 threads at once, 2000 rounds of 3907 blocks, 1-7 "
                "blocks, and held seams: every block to one side",
             ok);
}

/* Two threads arrive at the seam at once, each having written its own
 * number first: exactly one is the last, and it sees the other's. Alone,
 * a thread is always the last. */
static void arrivals(struct check_tally *t) {
  int ok = 1;
  for (int r = 0; r < 20000 && ok; r++) {
    struct meeting m;
    meeting_start(&m, 10, -1);
    int lasts = 0, seen = 0, threads = 0;
#pragma omp parallel num_threads(2) reduction(+ : lasts, seen)
    {
      const int side = parallel_thread();
#pragma omp single nowait
      threads = parallel_threads();
      m.last[side] = 100 + side + r;
      if (meeting_arrive(&m, parallel_threads())) {
        lasts++;
        seen += m.last[1 - side] == 100 + (1 - side) + r;
      }
    }
    ok = threads == 2 && lasts == 1 && seen == 1;
  }
  struct meeting alone;
  meeting_start(&alone, 10, -1);
  check_true(t, "arrivals: of 2 threads, 20000 times, exactly one is the "
                "last, and it sees what the other wrote; alone, the last",
             ok && meeting_arrive(&alone, 1));
}

int main(void) {
  struct check_tally t = {0, 0};
  sequential(&t);
  concurrent(&t);
  arrivals(&t);
  return check_summary(&t, "test_meeting");
}
