#include "sph/stencil.h"

static int min_int(int a, int b) { return a < b ? a : b; }
static int max_int(int a, int b) { return a > b ? a : b; }

int stencil_covers(const double *x, int n, int start, int end,
                   const double *reach, int K) {
  int ok = 1;
  /* left: j = i - K - 1 (if it exists) is at or beyond x_i - reach_i */
  for (int i = max_int(start, K + 1); i < end; i++)
    ok &= x[i - K - 1] <= x[i] - reach[i - start];
  /* right: j = i + K + 1 (if it exists) is at or beyond x_i + reach_i */
  for (int i = start; i < min_int(end, n - K - 1); i++)
    ok &= x[i + K + 1] >= x[i] + reach[i - start];
  return ok;
}

/* Covering is monotone in K (x is sorted): an exponential search from the
 * guess brackets the smallest covering K, a bisection finds it. */
int stencil_half_width(const double *x, int n, int start, int end,
                       const double *reach, int guess) {
  int good = max_int(guess, 0), bad = -1; /* covers(good), !covers(bad) */
  if (stencil_covers(x, n, start, end, reach, good)) {
    for (int step = 1; good - step >= 0; step *= 2) {
      if (!stencil_covers(x, n, start, end, reach, good - step)) {
        bad = good - step;
        break;
      }
      good -= step;
    }
  } else {
    bad = good;
    for (int step = 1;; step *= 2) { /* K >= n - 1 covers trivially */
      good = min_int(bad + step, max_int(n - 1, 0));
      if (stencil_covers(x, n, start, end, reach, good))
        break;
      bad = good;
    }
  }
  while (good - bad > 1) {
    const int mid = bad + (good - bad) / 2;
    if (stencil_covers(x, n, start, end, reach, mid))
      good = mid;
    else
      bad = mid;
  }
  return good;
}

/* A pair (i, j) interacts through h_i (then |i - j| <= gather_width of i's
 * block) or through h_j (then |i - j| <= gather_width of j's block). A
 * block at index distance gap from block b matters only if its width
 * reaches that far. */
void stencil_pair_widths(const int *gather_width, int nblocks,
                         int *pair_width) {
  int widest = 0;
  for (int c = 0; c < nblocks; c++)
    widest = max_int(widest, gather_width[c]);
  for (int b = 0; b < nblocks; b++) {
    int K = gather_width[b];
    for (int d = 1; b - d >= 0 || b + d < nblocks; d++) {
      const int gap = (d - 1) * STENCIL_BLOCK + 1; /* nearest i, j apart */
      if (gap > widest)
        break;
      if (b - d >= 0 && gather_width[b - d] >= gap)
        K = max_int(K, gather_width[b - d]);
      if (b + d < nblocks && gather_width[b + d] >= gap)
        K = max_int(K, gather_width[b + d]);
    }
    pair_width[b] = K;
  }
}
