/* parallel_share_of (parallel.h), the cut of the particles that every
 * pass of a step uses: for each n and team size, the shares are
 * contiguous, in thread order, cover [0, n) exactly, start on a block
 * boundary, and hold numbers of blocks that differ by at most one (the
 * last block of all may be partial). */
#include "sph/parallel.h"

#include "check.h"

#include <stdio.h>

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
  return check_summary(&t, "test_share");
}
