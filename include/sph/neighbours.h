/* Neighbour windows found by search, for what the block stencils
 * (stencil.h) leave: the ghosts [n, n + nghost) of periodic problems, and
 * the gradh solver, whose trial h changes within a particle's iteration.
 * Both blocks, real and ghost, are sorted in x, so the neighbours of a
 * particle are one contiguous window in each, found from a hint (the
 * previous particle's window) in O(1).
 *
 * For pair interactions (eq. 2), j may see i through h_i or h_j. The reach
 * arrays of the ghost block make the ghost window exact:
 *   reach_lo[i] = min_{k >= i} (x_k - 2 h_k)  (non-decreasing),
 *   reach_hi[i] = max_{k <= i} (x_k + 2 h_k)  (non-decreasing),
 * so every j outside the window has |x_i - x_j| >= 2 max(h_i, h_j). */
#ifndef SPH_NEIGHBOURS_H
#define SPH_NEIGHBOURS_H

#include "sph/kernel.h"
#include "sph/particles.h"

struct neighbour_window {
  int lo, hi;   /* real block: j in [lo, hi) */
  int glo, ghi; /* ghost block: j in [glo, ghi) */
};

/* Fills reach_lo and reach_hi of the ghosts from their x and h. */
void neighbours_prepare(struct particles *p);

/* First j in [lo, hi) with a[j] > value (a non-decreasing), walking from
 * hint: O(1) when hint is close, correct for any hint. */
static inline int neighbours_first_above(const double *a, int lo, int hi,
                                         double value, int hint) {
  int j = hint < lo ? lo : (hint > hi ? hi : hint);
  while (j > lo && a[j - 1] > value)
    j--;
  while (j < hi && !(a[j] > value))
    j++;
  return j;
}

/* First j in [lo, hi) with a[j] >= value. */
static inline int neighbours_first_at_least(const double *a, int lo, int hi,
                                            double value, int hint) {
  int j = hint < lo ? lo : (hint > hi ? hi : hint);
  while (j > lo && a[j - 1] >= value)
    j--;
  while (j < hi && !(a[j] >= value))
    j++;
  return j;
}

static inline int neighbours_min(int a, int b) { return a < b ? a : b; }
static inline int neighbours_max(int a, int b) { return a > b ? a : b; }

/* Window of the particles within 2h of x_i (the density gather, eq. 1),
 * for a trial h of particle i. w holds the previous window (the hint). */
static inline void neighbours_gather_h(const struct particles *p, int i,
                                       double h, struct neighbour_window *w) {
  const double *x = p->x;
  const double reach = p->support * h;
  const int n = p->n, end = p->n + p->nghost;
  w->lo = neighbours_first_above(x, 0, n, x[i] - reach, w->lo);
  w->hi = neighbours_first_at_least(x, 0, n, x[i] + reach, w->hi);
  if (end == n)
    return; /* no ghosts: the ghost window stays empty */
  w->glo = neighbours_first_above(x, n, end, x[i] - reach, w->glo);
  w->ghi = neighbours_first_at_least(x, n, end, x[i] + reach, w->ghi);
}

/* The ghosts [glo, ghi) that may pair with real particle i: every ghost g
 * with |x_i - x_g| < 2 max(h_i, h_g), found from x_i -/+ 2 h_i and the
 * ghosts' reach arrays. (The real neighbours are fixed index offsets,
 * stencil.h.) */
static inline void neighbours_pair_ghosts(const struct particles *p, int i,
                                          struct neighbour_window *w) {
  const double *x = p->x, *rlo = p->reach_lo, *rhi = p->reach_hi;
  const double reach = p->support * p->h[i];
  const int start = p->n, end = p->n + p->nghost;
  w->glo = neighbours_min(
      neighbours_first_above(x, start, end, x[i] - reach, w->glo),
      neighbours_first_above(rhi, start, end, x[i], w->glo));
  w->ghi = neighbours_max(
      neighbours_first_at_least(x, start, end, x[i] + reach, w->ghi),
      neighbours_first_at_least(rlo, start, end, x[i], w->ghi));
}

/* A window to start a sweep at particle i. */
static inline struct neighbour_window neighbours_start(const struct particles *p,
                                                       int i) {
  struct neighbour_window w = {i, i, p->n, p->n};
  return w;
}

#endif
