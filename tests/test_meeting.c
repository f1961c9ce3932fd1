/* The claims of a pair of threads that sweep towards each other
 * (meeting.h): whatever order the two sides ask in, every block goes to
 * exactly one side, side 0's from the first block up and side 1's from
 * the last down, both sides then see the same seam, and a side stops
 * getting blocks only when there are none left; the first chunk is a
 * quarter of the blocks, and they shrink to one as the blocks run out; a
 * held seam is kept exactly; "all" takes what is left. Then the same
 * with two OpenMP threads asking at once, many times over. */
#include "sph/meeting.h"
#include "sph/parallel.h"

#include "check.h"

#include <stdio.h>
#include <stdlib.h>

struct side_state {
  int taken;
  int done; /* has got 0 */
};

/* One ask by a side; 0 if a grant broke a rule: a grant after a 0, a 0
 * while blocks are left (free meeting), more than a quarter of what is
 * left (and more than one). */
static int ask(struct meeting *m, struct side_state *s, int side, int all,
               int free_meeting) {
  const long left = m->nblocks - m->asked;
  const int got = meeting_take(m, side, s[side].taken, all);
  int ok = !(s[side].done && got != 0);
  if (got == 0)
    s[side].done = 1;
  if (free_meeting && !all) {
    const long most = left > 4 ? left / 4 : 1;
    ok = ok && (got > 0 || left < 1) && got <= (left > 0 ? most : 0);
  }
  s[side].taken += got;
  return ok;
}

/* Both sides ask, in the order of the random bits of *state (with all
 * asked on the side's ask number all_at, if any) until both have got 0:
 * 1 if the rules held, the counts cover nblocks, and both sides see the
 * seam (want_seam if >= 0). */
static int interleaving(int nblocks, int seam, unsigned *state, int all_at,
                        int want_seam) {
  struct meeting m;
  meeting_start(&m, nblocks, seam);
  struct side_state s[2] = {{0, 0}, {0, 0}};
  int ok = 1, asks[2] = {0, 0};
  while (!(s[0].done && s[1].done)) {
    *state = *state * 1664525u + 1013904223u;
    const int side = s[0].done ? 1 : s[1].done ? 0 : (int)(*state >> 31);
    ok = ask(&m, s, side, asks[side]++ == all_at, seam < 0) && ok;
  }
  const int seam0 = meeting_seam(&m, 0, s[0].taken);
  const int seam1 = meeting_seam(&m, 1, s[1].taken);
  return ok && s[0].taken + s[1].taken == nblocks && seam0 == seam1 &&
         (want_seam < 0 || seam0 == want_seam);
}

static void sequential(struct check_tally *t) {
  const int sizes[] = {0, 1, 2, 3, 4, 5, 7, 64, 391, 3907};
  enum { NSIZES = sizeof sizes / sizeof sizes[0] };
  unsigned state = 2026u;
  int ok = 1;
  for (int k = 0; k < NSIZES; k++)
    for (int r = 0; r < 200; r++)
      ok = ok && interleaving(sizes[k], -1, &state, -1, -1);
  check_true(t, "free meeting, 0-3907 blocks, 200 random orders each: "
                "every block to one side, one seam, chunks <= 1/4 of left",
             ok);
  ok = 1;
  for (int k = 0; k < NSIZES; k++)
    for (int seam = 0; seam <= sizes[k]; seam += 1 + sizes[k] / 50)
      for (int r = 0; r < 20; r++)
        ok = ok && interleaving(sizes[k], seam, &state, -1, seam);
  check_true(t, "held seams 0..nblocks, random orders: side 0 gets "
                "exactly [0, seam)",
             ok);
  ok = 1;
  for (int k = 0; k < NSIZES; k++)
    for (int at = 0; at < 6; at++)
      for (int r = 0; r < 20; r++)
        ok = ok && interleaving(sizes[k], -1, &state, at, -1) &&
             interleaving(sizes[k], sizes[k] / 3, &state, at, sizes[k] / 3);
  check_true(t, "\"all\" asked at any point (abandoned): still every "
                "block to one side, and a held seam kept",
             ok);

  struct meeting m;
  meeting_start(&m, 1000, -1);
  const int first = meeting_take(&m, 0, 0, 0);
  const int second = meeting_take(&m, 1, 0, 0);
  const int rest = meeting_take(&m, 0, first, 1);
  check_true(t, "1000 blocks: chunks of 250, then 187 (a quarter of "
                "750), then all the 563 left",
             first == 250 && second == 187 && rest == 563 &&
                 meeting_take(&m, 1, second, 0) == 0);
  meeting_start(&m, 10, -1);
  int one_side = 0, asks = 0, got;
  while ((got = meeting_take(&m, 0, one_side, 0)) > 0) {
    one_side += got;
    asks++;
  }
  check_true(t, "one side alone takes all 10 blocks (2, 2, 1, ... asks: "
                "shrinking chunks)",
             one_side == 10 && asks == 8);
}

/* Two threads take blocks at once, each marking the blocks it got (side
 * 0 with 1, side 1 with 2): every block marked once, by side 0 below the
 * seam and side 1 above it, and both see the same seam. */
static int concurrent_round(int nblocks, int seam, int *marks) {
  struct meeting m;
  meeting_start(&m, nblocks, seam);
  for (int b = 0; b < nblocks; b++)
    marks[b] = 0;
  int seams[2] = {-1, -1}, threads = 1;
#pragma omp parallel num_threads(2)
  {
    const int side = parallel_thread();
#pragma omp single
    threads = parallel_threads();
    int taken = 0, got;
    while ((got = meeting_take(&m, side, taken, 0)) > 0) {
      for (int k = taken; k < taken + got; k++) {
        const int b = side == 0 ? k : nblocks - 1 - k;
#pragma omp atomic update
        marks[b] += 1 + side;
      }
      taken += got;
    }
    seams[side] = meeting_seam(&m, side, taken);
  }
  int ok = threads == 1 ? seams[0] == nblocks : seams[0] == seams[1];
  for (int b = 0; b < nblocks && ok; b++) /* side 0's 1, side 1's 2 */
    ok = marks[b] == (b < seams[0] ? 1 : 2);
  return ok && (seam < 0 || threads == 1 || seams[0] == seam);
}

static void concurrent(struct check_tally *t) {
  enum { NBLOCKS = 3907, ROUNDS = 2000 };
  int *marks = malloc(NBLOCKS * sizeof *marks);
  int ok = marks != NULL;
  for (int r = 0; r < ROUNDS && ok; r++)
    ok = concurrent_round(NBLOCKS, -1, marks) &&
         concurrent_round(1 + r % 7, -1, marks) &&
         concurrent_round(NBLOCKS, r % (NBLOCKS + 1), marks);
  free(marks);
  check_true(t, "2 threads at once, 2000 rounds of 3907 blocks, 1-7 "
                "blocks, and held seams: every block to one side, one seam",
             ok);
}

int main(void) {
  struct check_tally t = {0, 0};
  sequential(&t);
  concurrent(&t);
  return check_summary(&t, "test_meeting");
}
