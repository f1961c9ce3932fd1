#include "sph/neighbours.h"

#include "sph/parallel.h"

#include <math.h>

/* reach_hi: prefix maximum of x + 2h; reach_lo: suffix minimum of x - 2h,
 * over [start, end). Done in chunks (each scanned in order, then the
 * running extreme of the chunks before it folded in): a max or min is the
 * same in any order, so the result is exact on any number of threads. */
enum { SCAN_CHUNKS = 64 };

static void scan_chunk(struct particles *p, int start, int end,
                       double *chunk_hi, double *chunk_lo) {
  const double *x = p->x, *h = p->h;
  double hi = -HUGE_VAL, lo = HUGE_VAL;
  for (int i = start; i < end; i++) {
    const double right = x[i] + p->support * h[i];
    hi = right > hi ? right : hi;
    p->reach_hi[i] = hi;
  }
  for (int i = end - 1; i >= start; i--) {
    const double left = x[i] - p->support * h[i];
    lo = left < lo ? left : lo;
    p->reach_lo[i] = lo;
  }
  *chunk_hi = hi;
  *chunk_lo = lo;
}

static void prepare_block(struct particles *p, int start, int end) {
  const int n = end - start;
  const int chunks = n >= PARALLEL_MIN_PARTICLES ? SCAN_CHUNKS : 1;
  double chunk_hi[SCAN_CHUNKS], chunk_lo[SCAN_CHUNKS];
#pragma omp parallel for schedule(static) if (chunks > 1)
  for (int c = 0; c < chunks; c++)
    scan_chunk(p, start + (int)((long)n * c / chunks),
               start + (int)((long)n * (c + 1) / chunks), &chunk_hi[c],
               &chunk_lo[c]);
  if (chunks == 1)
    return;
  double carry_hi[SCAN_CHUNKS], carry_lo[SCAN_CHUNKS];
  carry_hi[0] = -HUGE_VAL;
  for (int c = 1; c < chunks; c++)
    carry_hi[c] = fmax(carry_hi[c - 1], chunk_hi[c - 1]);
  carry_lo[chunks - 1] = HUGE_VAL;
  for (int c = chunks - 2; c >= 0; c--)
    carry_lo[c] = fmin(carry_lo[c + 1], chunk_lo[c + 1]);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < chunks; c++) {
    const int a = start + (int)((long)n * c / chunks);
    const int b = start + (int)((long)n * (c + 1) / chunks);
    for (int i = a; i < b; i++) {
      p->reach_hi[i] = fmax(p->reach_hi[i], carry_hi[c]);
      p->reach_lo[i] = fmin(p->reach_lo[i], carry_lo[c]);
    }
  }
}

void neighbours_prepare(struct particles *p) {
  prepare_block(p, p->n, p->n + p->nghost);
}
