/* The block stencil (stencil.h) against the definitions it stands for:
 * the smallest covering half-width against a direct count of each
 * particle's neighbours, and the pair widths against every interacting
 * pair found by brute force, for particles whose h jumps by 60x across
 * a block boundary. */
#include "sph/stencil.h"

#include "check.h"

#include <math.h>
#include <stdlib.h>

enum { N = 2000 };

enum { SUPPORT = 2 };

/* Index distance to the farthest j with q = |x_i - x_j| / h_i < support. */
static int farthest(const double *x, int n, int i, double hinv) {
  int far = 0;
  for (int j = 0; j < n; j++)
    if (abs(j - i) > far && fabs(x[i] - x[j]) * hinv < SUPPORT)
      far = abs(j - i);
  return far;
}

static int covers(const double *x, int start, int end, const double *hinv,
                  int K) {
  double room[STENCIL_BLOCK];
  stencil_room(x, N, start, end, K, room);
  return stencil_room_covers(room, hinv, end - start, SUPPORT);
}

static int covers_agrees(void) {
  enum { LEN = 13 };
  const double below = nextafter((double)SUPPORT, 0.0);
  const double one_q[3] = {below, SUPPORT, NAN};
  const int want[3] = {0, 1, 1};
  double room[LEN], hinv[LEN];
  int ok = 1;
  for (int len = 1; len <= LEN; len++)
    for (int at = 0; at < len; at++)
      for (int c = 0; c < 3; c++) {
        for (int b = 0; b < len; b++) {
          room[b] = 0.5 * (b + 5); /* q = b + 5 > support */
          hinv[b] = 2.0;
        }
        room[at] = one_q[c];
        hinv[at] = 1.0;
        ok &= stencil_room_covers(room, hinv, len, SUPPORT) == want[c];
      }
  return ok;
}

int main(void) {
  struct check_tally t = {0, 0};
  static double x[N], h[N], hinv[N];
  check_true(&t, "room covers: q below, at and NaN, any length and place",
             covers_agrees());
  /* uneven spacing; h = 1.2 dx, but 60x larger for 20 particles at the
   * end of block 2 [512, 768): they reach ~144 particles into block 3 */
  for (int i = 0; i < N; i++) {
    x[i] = i + 0.3 * ((i * 7919) % 11) / 11.0;
    h[i] = (i >= 740 && i < 760) ? 72.0 : 1.2;
    hinv[i] = 1.0 / h[i];
  }
  const int nblocks = stencil_blocks(N);
  int gather[16], pair[16];
  int exact = 1, minimal = 1;
  for (int b = 0; b < nblocks; b++) {
    const int start = b * STENCIL_BLOCK;
    const int end = start + STENCIL_BLOCK < N ? start + STENCIL_BLOCK : N;
    int want = 0;
    for (int i = start; i < end; i++)
      if (farthest(x, N, i, hinv[i]) > want)
        want = farthest(x, N, i, hinv[i]);
    /* from a guess too small, right, and too large */
    for (int guess = 0; guess < 200; guess += 37) {
      const int got =
          stencil_half_width(x, N, start, end, hinv + start, SUPPORT, guess);
      exact &= got == want;
    }
    gather[b] = stencil_half_width(x, N, start, end, hinv + start, SUPPORT, 1);
    minimal &= covers(x, start, end, hinv + start, gather[b]) &&
               (gather[b] == 0 || !covers(x, start, end, hinv + start, gather[b] - 1));
  }
  check_true(&t, "half-width = farthest neighbour, from any guess", exact);
  check_true(&t, "half-width covers, and one less does not", minimal);
  check_true(&t, "the wide particles widen their block only (K > 50)",
             gather[2] > 50 && gather[1] == 2 && gather[3] == 2);

  stencil_pair_widths(gather, nblocks, pair);
  int covered = 1;
  for (int b = 0; b < nblocks; b++) {
    const int start = b * STENCIL_BLOCK;
    const int end = start + STENCIL_BLOCK < N ? start + STENCIL_BLOCK : N;
    int need = 0;
    for (int i = start; i < end; i++)
      for (int j = 0; j < N; j++) {
        const double r = fabs(x[i] - x[j]);
        if ((r * hinv[i] < SUPPORT || r * hinv[j] < SUPPORT) && abs(i - j) > need)
          need = abs(i - j);
      }
    covered &= pair[b] >= need;
  }
  check_true(&t, "pair width covers every interacting pair (brute force)",
             covered);
  /* block 3 needs the wide width through h_j; block 1 gets it too (the
   * bound is per block: a cost, not an error); blocks farther do not */
  check_true(&t, "blocks beside the wide one take its width",
             pair[1] == gather[2] && pair[3] == gather[2]);
  check_true(&t, "blocks farther away keep the narrow width 2",
             pair[0] == 2 && pair[4] == 2 && pair[7] == 2);
  /* a negative h (a corrupt restart file, say) has no covering width: the
   * search must stop at every particle, n - 1, for the health check to
   * report it */
  hinv[300] = -1.0;
  check_true(&t, "a negative h gives K = n - 1, and the search ends",
             stencil_half_width(x, N, 256, 512, hinv + 256, SUPPORT, 2) == N - 1);
  return check_summary(&t, "test_stencil");
}
