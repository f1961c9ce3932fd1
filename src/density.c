#include "sph/density.h"
#include "sph/parallel.h"

#include "sph/error.h"
#include "sph/ghosts.h"
#include "sph/kernel.h"
#include "sph/neighbours.h"
#include "sph/stencil.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

typedef double (*kernel_shape)(double q);

/* sum_b m_b f(|x_a - x_b| / h_a) over the ghosts [lo, hi) of particle i
 * (a short window, found by search), for the kernel shape f: (1) without
 * its factor sigma / h_a. */
KERNEL_INLINE double density_window(kernel_shape f, const double *restrict x,
                                    const double *restrict m, double xi,
                                    double hinv, int lo, int hi) {
  double sum = 0.0;
  for (int j = lo; j < hi; j++)
    sum += m[j] * f(fabs(xi - x[j]) * hinv);
  return sum;
}

/* The widest stencil the vectorised loop takes as a constant. */
enum { DENSITY_KMAX = 4, DENSITY_GAPS = STENCIL_BLOCK + DENSITY_KMAX };

/* One block's work: its particles [start, end) and their trial h. */
struct density_block {
  int start, end;
  int width;                    /* the stencil half-width in use */
  int glo, ghi;                 /* ghost window of the last edge particle */
  double hinv[STENCIL_BLOCK];   /* 1 / h for the trial h of each particle */
  double room[STENCIL_BLOCK];   /* stencil_room for width */
  /* The least room * 1/h of the last check that width covers the trial h
   * (density_cover), -HUGE_VAL if room changed since */
  double room_q;
  /* In the last iteration of (7): the least q, for the trial h, of the
   * interior particles' rooms for width - 1 (the lesser q of the offsets
   * -width and width, taken as stencil_room takes the lesser distance; a
   * NaN passes over), HUGE_VAL if not measured */
  double edge_q;
  double sum[STENCIL_BLOCK];    /* sum_b m_b f(q_ab) for that h */
  /* The distances of the vectorised loop, the same in every h iteration:
   * gap[k - 1][j - start + gap_width] = x_{j+k} - x_j, k = 1..gap_width,
   * for the j it needs; gap_width = 0 until they are measured. */
  int gap_width;
  double gap[DENSITY_KMAX][DENSITY_GAPS];
  /* In the last iteration of (7): the h kept (1 over the trial 1/h) and
   * 1 over it, for the interior particles [kept_from, kept_to), made in
   * the loop of (1), where the divider works while the FP units sum; NULL
   * in the other iterations. */
  double *h_kept, *hinv_kept;
  int kept_from, kept_to;
  /* 1: the interior loop tries the kernel's far form at the offsets |k|
   * >= STENCIL_FAR_OFFSET (p->density_far, from the block's last sums) */
  int far;
};

/* |x_i - x_{i+k}| for x sorted: one subtraction, in the order that makes
 * it >= 0 (the same number as fabs of either order). */
KERNEL_INLINE double density_distance(const double *restrict x, int i, int k) {
  return k < 0 ? x[i] - x[i + k] : x[i + k] - x[i];
}

/* rho_i = (sigma / h_i) sum_{k=lo..hi} m_{i+k} f(|x_i - x_{i+k}| / h_i)
 * (1): the sum, in order of increasing k. The self term (k = 0, q = 0) is
 * m_i f(0), a constant the compiler folds. */
KERNEL_INLINE double density_stencil(kernel_shape f, const double *restrict x,
                                     const double *restrict m, int i,
                                     double hinv, int lo, int hi) {
  double sum = 0.0;
#pragma GCC unroll 16 /* in full for constant lo, hi: see density_interior */
  for (int k = lo; k <= hi; k++)
    sum += k == 0 ? m[i] * f(0.0)
                  : m[i + k] * f(density_distance(x, i, k) * hinv);
  return sum;
}

/* The block's gaps for the interior particles [from, to) of width K
 * (from >= K, to <= n - K), once per width. */
static void density_measure_gaps(const struct particles *p,
                                 struct density_block *blk, int from, int to,
                                 int K) {
  if (blk->gap_width == K)
    return;
  const double *restrict x = p->x;
  const int first = from - K, offset = K - blk->start;
  for (int k = 1; k <= K; k++) {
    double *restrict gap = blk->gap[k - 1];
#pragma omp simd
    for (int j = first; j < to; j++)
      gap[j + offset] = x[j + k] - x[j]; /* j + offset >= 0 */
  }
  blk->gap_width = K;
}

/* The h kept from the trial 1/h, and 1/h of it (as a restart makes it). */
KERNEL_INLINE void density_keep(const double *restrict hinv,
                                double *restrict h_kept,
                                double *restrict hinv_kept, int b) {
  h_kept[b] = 1.0 / hinv[b];
  hinv_kept[b] = 1.0 / h_kept[b];
}

/* The 1/h kept is 1 / (1 / (the trial 1/h)): the trial's to two rounding
 * errors while both quotients are normal numbers, and a q of it is one
 * more rounding, so a q of the trial h that is DENSITY_KEPT_MARGIN *
 * DBL_EPSILON (relative) from the support is on the same side of it for
 * the h kept. Where they are not:
 * - a trial 1/h below about 2^-1022 makes the h kept huge or inf and its
 *   1/h subnormal or 0: q moves by a few 2^-1074 at most, or becomes 0
 *   (or inf times 0: NaN, which a check passes over), and "at least"
 *   still holds;
 * - a trial 1/h above about 2^1022 makes the h kept subnormal and its 1/h
 *   inf or far from the trial's: q grows (or 0 times inf: NaN), and "at
 *   least" still holds, but "below" may not.
 * So "covers" (surely_at_least) is exact for every input, and the kept
 * width always covers the h kept; "does not narrow" (surely_below) can
 * be wrong only with an h kept below about 2^-1022, and then keeps a
 * width wider than the smallest: a cost, with the same sums. */
enum { DENSITY_KEPT_MARGIN = 4096 };

static int surely_at_least(double q_trial, double support) {
  return q_trial >= support * (1.0 + DENSITY_KEPT_MARGIN * DBL_EPSILON);
}

static int surely_below(double q_trial, double support) {
  return q_trial < support * (1.0 - DENSITY_KEPT_MARGIN * DBL_EPSILON);
}

/* Particles [from, to), whose stencils [i - K, i + K] lie inside [0, n):
 * one loop vectorised across particles (with K a constant, the stencil
 * unrolls), as density_stencil with the distances from the gaps: x_i -
 * x_{i-k} is the gap of i - k, the same subtraction. f_far is used at the
 * offsets |k| >= STENCIL_FAR_OFFSET: the sums are those of f if every q
 * there is at least 1 (kernel.h). Returns the least of those q (HUGE_VAL
 * if none; a NaN q is passed over: f_far and f are both +0 there). With
 * keep, also the h kept of the same particles (density_keep) and
 * blk->edge_q. */
KERNEL_INLINE double density_interior(kernel_shape f, kernel_shape f_far,
                                      const struct particles *p,
                                      struct density_block *blk, int from,
                                      int to, int K, int keep) {
  density_measure_gaps(p, blk, from, to, K);
  const double *restrict m = p->m;
  const double *restrict hinv = blk->hinv;
  double *restrict sum = blk->sum;
  double *restrict h_kept = blk->h_kept, *restrict hinv_kept = blk->hinv_kept;
  double(*restrict gap)[DENSITY_GAPS] = blk->gap; /* read only */
  const int s = blk->start, offset = K - s;
  double q_far = HUGE_VAL; /* the least q of the offsets given f_far */
  double q_edge = HUGE_VAL; /* the least room q for K - 1 (edge_q) */
#pragma omp simd reduction(min : q_far, q_edge)
  for (int i = from; i < to; i++) {
    double total = 0.0;
    double q_left = 0.0; /* q at k = -K */
#pragma GCC unroll 16
    for (int k = -K; k <= K; k++) {
      if (k == 0) {
        total += m[i] * f(0.0);
        continue;
      }
      const double r =
          k < 0 ? gap[-k - 1][i + k + offset] : gap[k - 1][i + offset];
      const double q = r * hinv[i - s];
      if (keep && k == -K)
        q_left = q;
      if (keep && k == K) {
        const double room_q = q_left < q ? q_left : q;
        q_edge = room_q < q_edge ? room_q : q_edge;
      }
      if (k <= -STENCIL_FAR_OFFSET || k >= STENCIL_FAR_OFFSET) {
        q_far = q < q_far ? q : q_far;
        total += m[i + k] * f_far(q);
      } else {
        total += m[i + k] * f(q);
      }
    }
    sum[i - s] = total;
    if (keep)
      density_keep(hinv, h_kept, hinv_kept, i - s);
  }
  if (keep) {
    blk->kept_from = from - s;
    blk->kept_to = to - s;
    blk->edge_q = q_edge;
  }
  return q_far;
}

/* density_interior, with the h kept when the block asks for it. */
KERNEL_INLINE double density_interior_kept(kernel_shape f, kernel_shape f_far,
                                           const struct particles *p,
                                           struct density_block *blk,
                                           int from, int to, int K) {
  return blk->h_kept ? density_interior(f, f_far, p, blk, from, to, K, 1)
                     : density_interior(f, f_far, p, blk, from, to, K, 0);
}

/* The interior sums with the far form where the block's last sums found
 * q >= 1 at the far offsets and these do too; else (done again) with f
 * at every offset. Either way the sums of f, and blk->far says whether q
 * was at least 1 there this time. A kernel that is its own far form
 * (f_far == f, a constant here) takes one pass. */
KERNEL_INLINE void density_interior_of(kernel_shape f, kernel_shape f_far,
                                       const struct particles *p,
                                       struct density_block *blk, int from,
                                       int to, int K) {
  if (f_far == f) {
    (void)density_interior_kept(f, f, p, blk, from, to, K);
    return;
  }
  if (blk->far &&
      density_interior_kept(f, f_far, p, blk, from, to, K) >= 1.0)
    return;
  blk->far = density_interior_kept(f, f, p, blk, from, to, K) >= 1.0;
}

/* The neighbours of particle i for 1/h = hinv, walking out from i while
 * q < support, at most K and the ends of [0, n): the stencil [i - *l, i +
 * *r] holds every nonzero term (x is sorted), and a NaN h only i itself. */
KERNEL_INLINE void density_reach(const struct particles *p, int i,
                                 double hinv, int K, int *l, int *r) {
  const double *x = p->x, support = p->support;
  const int n = p->n;
  const int left = i - K < 0 ? i : K, right = i + K >= n ? n - 1 - i : K;
  int a = 0, b = 0;
  while (a < left && fabs(x[i] - x[i - a - 1]) * hinv < support)
    a++;
  while (b < right && fabs(x[i] - x[i + b + 1]) * hinv < support)
    b++;
  *l = a;
  *r = b;
}

/* Particles [lo, hi) of the block one by one: each summed over its own
 * neighbours only (found by walking out from i until q >= support, at
 * most K and the ends of [0, n)), which are the stencil's nonzero terms
 * in the same order: the same sum. For the particles near the ends, and
 * for wide stencils (a particle with a far larger h than its block). */
KERNEL_INLINE void density_cut(kernel_shape f, const struct particles *p,
                               struct density_block *blk, int lo, int hi) {
  const double *x = p->x;
  const int K = blk->width;
  for (int i = lo; i < hi; i++) {
    const double hinv = blk->hinv[i - blk->start];
    int l, r;
    density_reach(p, i, hinv, K, &l, &r);
    blk->sum[i - blk->start] = density_stencil(f, x, p->m, i, hinv, -l, r);
  }
}

/* The sums (1) of the block's particles over their stencils. */
KERNEL_INLINE void density_offsets(kernel_shape f, kernel_shape f_far,
                                   const struct particles *p,
                                   struct density_block *blk) {
  const int s = blk->start, e = blk->end, n = p->n, K = blk->width;
  const int from = s > K ? s : K, to = e < n - K ? e : n - K;
  if (from >= to) { /* every particle near an end */
    density_cut(f, p, blk, s, e);
    return;
  }
  density_cut(f, p, blk, s, from);
  density_cut(f, p, blk, to, e);
  switch (K) { /* the common widths as constants */
  case 1:
    density_interior_of(f, f_far, p, blk, from, to, 1);
    break;
  case 2:
    density_interior_of(f, f_far, p, blk, from, to, 2);
    break;
  case 3:
    density_interior_of(f, f_far, p, blk, from, to, 3);
    break;
  case 4:
    density_interior_of(f, f_far, p, blk, from, to, 4);
    break;
  default: /* wide stencils: particle by particle */
    density_cut(f, p, blk, from, to);
  }
}

/* The ghosts' part of (1), for the few particles whose reach passes the
 * ends of the real particles (every ghost lies outside [x_0, x_{n-1}]). */
KERNEL_INLINE void density_ghosts(kernel_shape f, const struct particles *p,
                                  struct density_block *blk) {
  const double *x = p->x;
  const int n = p->n, end = p->n + p->nghost;
  for (int i = blk->start; i < blk->end; i++) {
    const int b = i - blk->start;
    const double reach = p->support / blk->hinv[b];
    if (x[i] - reach >= x[0] && x[i] + reach <= x[n - 1])
      continue;
    blk->glo = neighbours_first_above(x, n, end, x[i] - reach, blk->glo);
    blk->ghi = neighbours_first_at_least(x, n, end, x[i] + reach, blk->ghi);
    blk->sum[b] += density_window(f, x, p->m, x[i], blk->hinv[b], blk->glo,
                                  blk->ghi);
  }
}

KERNEL_INLINE void density_of_kernel(kernel_shape f, kernel_shape f_far,
                                     const struct particles *p,
                                     struct density_block *blk) {
  density_offsets(f, f_far, p, blk);
  if (p->nghost > 0)
    density_ghosts(f, p, blk);
}

/* The sums of (1) of a block for its trial h (each kernel gets its own
 * vectorised loops). */
static void density_of(const struct particles *p, struct density_block *blk) {
  switch (p->kernel) {
  case KERNEL_QUINTIC:
    density_of_kernel(kernel_quintic_f, kernel_quintic_f_far, p, blk);
    break;
  case KERNEL_WENDLAND_C2:
    density_of_kernel(kernel_wc2_f, kernel_wc2_f, p, blk);
    break;
  case KERNEL_WENDLAND_C4:
    density_of_kernel(kernel_wc4_f, kernel_wc4_f, p, blk);
    break;
  default:
    density_of_kernel(kernel_cubic_f, kernel_cubic_f_far, p, blk);
  }
}

/* Sets the block's width (and room) to w. */
static void density_set_width(const struct particles *p,
                              struct density_block *blk, int w) {
  blk->width = w;
  stencil_room(p->x, p->n, blk->start, blk->end, w, blk->room);
  blk->room_q = -HUGE_VAL;
}

/* The smallest width that covers the block for the h of hinv, searched
 * from guess (with a negative h, every particle: stencil_half_width). */
static int density_width_for(const struct particles *p,
                             const struct density_block *blk,
                             const double *hinv, int guess) {
  return stencil_half_width(p->x, p->n, blk->start, blk->end, hinv,
                            p->support, guess);
}

/* Widens the block's stencil if it does not cover its trial h (hinv). */
static void density_cover(const struct particles *p,
                          struct density_block *blk) {
  const int len = blk->end - blk->start;
  const double least = stencil_room_least_q(blk->room, blk->hinv, len);
  if (stencil_q_covers(least, p->support)) {
    blk->room_q = least;
    return;
  }
  density_set_width(p, blk, density_width_for(p, blk, blk->hinv, blk->width));
}

/* The smallest width that covers the block for the 1/h kept (the pair
 * loop's input and the next call's first guess). The width of the last
 * iteration covers its trial h, which the h kept may differ from in the
 * last bit: checked again with the room already measured, unless the
 * last check's least q was clear of the support. Then one less is tried,
 * unless an interior particle's room q for it (edge_q, for the trial h)
 * was clearly short of the support. */
static int density_kept_width(const struct particles *p,
                              struct density_block *blk,
                              const double *hinv_kept) {
  const int len = blk->end - blk->start;
  if (!surely_at_least(blk->room_q, p->support) &&
      !stencil_room_covers(blk->room, hinv_kept, len, p->support))
    return density_width_for(p, blk, hinv_kept, blk->width);
  if (blk->width == 0)
    return 0;
  if (surely_below(blk->edge_q, p->support))
    return blk->width;
  stencil_room(p->x, p->n, blk->start, blk->end, blk->width - 1, blk->room);
  if (!stencil_room_covers(blk->room, hinv_kept, len, p->support))
    return blk->width;
  return density_width_for(p, blk, hinv_kept, blk->width - 1);
}

/* out[k] = 1 / (hfac m[k]), the factor of (7), for a block's masses: one
 * division for the block when its masses are all the same (as in
 * equal-mass set-ups), else one each; the same numbers either way. */
static void inverse_hfac_masses(double hfac, const double *restrict m,
                                int len, double *restrict out) {
  double same = 1.0; /* 1.0 or 0.0: a double, so that it vectorises */
#pragma omp simd reduction(min : same)
  for (int k = 0; k < len; k++)
    same = m[k] == m[0] ? same : 0.0;
  if (same > 0.0) {
    const double inv = 1.0 / (hfac * m[0]);
#pragma omp simd
    for (int k = 0; k < len; k++)
      out[k] = inv;
    return;
  }
#pragma omp simd
  for (int k = 0; k < len; k++)
    out[k] = 1.0 / (hfac * m[k]);
}

/* Block b: "h from (7), then rho from (1)", iterations times (update_h),
 * or once with the h it has. rho_a depends only on h_a (eq. 1 is a
 * gather), so doing the iterations block by block gives the same numbers
 * as that many sweeps over all particles, in one pass through memory.
 * (7) is taken as 1/h = rho / (hfac m), with 1 / (hfac m) computed once,
 * and (1) as (sigma / h) sum_b m_b f(q): no division in the iterations.
 * The h kept is 1 over the last trial's 1/h, and p->hinv is 1/h of that h
 * (as everywhere, and as a restart recomputes it). The first guess of
 * (7) is the density the particles have (of the last step). */
static void block_density(double hfac, struct particles *p, int b,
                          int iterations, int update_h) {
  struct density_block blk;
  blk.start = b * STENCIL_BLOCK;
  blk.end = stencil_block_stop(p->n, b);
  blk.glo = blk.ghi = p->n;
  blk.gap_width = 0;
  blk.far = p->density_far[b];
  blk.edge_q = HUGE_VAL;
  density_set_width(p, &blk, p->gather_width[b]);
  const int len = blk.end - blk.start;
  const double norm = kernel_info(p->kernel)->norm;
  const double *restrict m = p->m + blk.start;
  /* not restrict: density_of reaches the same arrays through p and &blk */
  double *h = p->h + blk.start, *rho = p->rho + blk.start;
  double *hinv = blk.hinv, *sum = blk.sum;
  double inv_hfac_m[STENCIL_BLOCK]; /* 1 / (hfac m) of (7) */
  if (update_h) {
    inverse_hfac_masses(hfac, m, len, inv_hfac_m);
#pragma omp simd
    for (int k = 0; k < len; k++)
      hinv[k] = rho[k] * inv_hfac_m[k]; /* (7) from the last rho */
  } else {
#pragma omp simd
    for (int k = 0; k < len; k++)
      hinv[k] = 1.0 / h[k];
  }
  double *hinv_out = p->hinv + blk.start;
  blk.h_kept = blk.hinv_kept = NULL;
  blk.kept_from = blk.kept_to = 0;
  for (int it = 0; it < iterations; it++) {
    if (it > 0 && update_h) {
#pragma omp simd
      for (int k = 0; k < len; k++) /* (7) from the last iteration's (1) */
        hinv[k] = norm * hinv[k] * sum[k] * inv_hfac_m[k];
    }
    if (update_h && it == iterations - 1) { /* this trial's h is kept */
      blk.h_kept = h;
      blk.hinv_kept = hinv_out;
    }
    density_cover(p, &blk);
    density_of(p, &blk);
  }
#pragma omp simd
  for (int k = 0; k < len; k++)
    rho[k] = norm * hinv[k] * sum[k]; /* (1) */
  if (update_h) { /* the particles the interior loop did not keep */
    for (int k = 0; k < blk.kept_from; k++)
      density_keep(hinv, h, hinv_out, k);
    for (int k = blk.kept_to; k < len; k++)
      density_keep(hinv, h, hinv_out, k);
  } else {
#pragma omp simd
    for (int k = 0; k < len; k++)
      hinv_out[k] = hinv[k];
  }
  p->gather_width[b] = density_kept_width(p, &blk, hinv_out);
  p->density_far[b] = blk.far;
}

/* The pair loop's half-width of every block, from the gather widths. */
static void density_pair_widths(struct particles *p) {
  stencil_pair_widths(p->gather_width, stencil_blocks(p->n), p->pair_width);
}

static void density_blocks(double hfac, struct particles *p, int iterations,
                           int update_h) {
  const int nblocks = stencil_blocks(p->n);
#pragma omp parallel for schedule(static) if (p->n >= PARALLEL_MIN_PARTICLES)
  for (int b = 0; b < nblocks; b++)
    block_density(hfac, p, b, iterations, update_h);
  density_pair_widths(p);
}

void density_sum(struct particles *p) {
  density_blocks(0.0, p, 1, 0); /* (1) with the h it has */
}

void density_update_h(const struct params *par, struct particles *p) {
  const int n = p->n;
#pragma omp parallel for schedule(static) if (n >= PARALLEL_MIN_PARTICLES)
  for (int i = 0; i < n; i++)
    p->h[i] = par->hfac * p->m[i] / p->rho[i]; /* (7), ndim = 1 */
}

/* The widths of the blocks for the h the particles have (after the gradh
 * solver, which finds its own neighbours). */
static void density_measure_widths(struct particles *p) {
  const int nblocks = stencil_blocks(p->n);
#pragma omp parallel for schedule(static) if (p->n >= PARALLEL_MIN_PARTICLES)
  for (int b = 0; b < nblocks; b++) {
    const int start = b * STENCIL_BLOCK;
    const int end = stencil_block_stop(p->n, b);
    for (int i = start; i < end; i++)
      p->hinv[i] = 1.0 / p->h[i];
    p->gather_width[b] = stencil_half_width(p->x, p->n, start, end,
                                            p->hinv + start, p->support,
                                            p->gather_width[b]);
  }
  density_pair_widths(p);
}

/* ---- gradh = 1: h and rho solved together (Price 2012, sec. 2.3) ---- */

enum { NEWTON_MAX_ITER = 60 };

struct density_h {
  double rho;     /* sum_b m_b W(h_a)                       (1) */
  double drho_dh; /* sum_b m_b dW/dh, dW/dh = -(W + r dW/dr)/h in 1D */
};

static struct density_h density_and_derivative(const struct particles *p,
                                               int i, double h, int lo,
                                               int hi) {
  const double xi = p->x[i], hinv = 1.0 / h;
  struct density_h d = {0.0, 0.0};
  for (int j = lo; j < hi; j++) {
    const double r = fabs(xi - p->x[j]);
    const struct kernel_value k = kernel_w_dw(p->kernel, r, hinv);
    d.rho += p->m[j] * k.w;
    d.drho_dh -= p->m[j] * (k.w + r * k.dw) * hinv;
  }
  return d;
}

static struct density_h density_at(const struct particles *p, int i,
                                   double h, struct neighbour_window *w) {
  neighbours_gather_h(p, i, h, w);
  struct density_h d = density_and_derivative(p, i, h, w->lo, w->hi);
  if (w->ghi > w->glo) {
    const struct density_h g = density_and_derivative(p, i, h, w->glo, w->ghi);
    d.rho += g.rho;
    d.drho_dh += g.drho_dh;
  }
  return d;
}

/* Newton-Raphson on f(h) = rho_sum(h) - m hfac / h (ndim = 1), kept inside
 * a bracket [lo, hi] of the root, with bisection when a Newton step leaves
 * it. Sets h, rho and Omega = 1 + (h / rho) drho/dh (Price 2012, eq. 26
 * with dh/drho = -h/rho). Returns 0, or -1 if it has not converged. */
static int solve_h(const struct params *par, struct particles *p, int i,
                   struct neighbour_window *w) {
  const double target = p->m[i] * par->hfac; /* rho h at the root */
  double h = p->h[i], lo = 0.0, hi = HUGE_VAL;
  for (int it = 0; it < NEWTON_MAX_ITER; it++) {
    const struct density_h d = density_at(p, i, h, w);
    const double f = d.rho - target / h;
    const double df = d.drho_dh + target / (h * h);
    if (f < 0.0)
      lo = h;
    else
      hi = h;
    double next = h - f / df;
    if (!(next > lo && next < hi)) /* leave the bracket: bisect instead */
      next = isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * h;
    if (fabs(next - h) <= par->htol * h) {
      p->h[i] = h;
      p->rho[i] = d.rho;
      p->omega[i] = 1.0 + h * d.drho_dh / d.rho;
      return 0;
    }
    h = next;
  }
  return -1;
}

/* ---- gradh = 1 without ghosts: the same Newton-Raphson, a block at a
 * time, the block's particles in lockstep (a loop vectorised across them,
 * as block_density's) ----
 *
 * Each particle's iterations are those of solve_h, bit for bit: its sums
 * run over the stencil [i - K, i + K] in order of increasing j, which
 * holds solve_h's window in the same order, and every particle beyond the
 * window is at q >= support, where the kernels are clamped to exact zeros
 * (W = 0 and dW/dr = +-0 add nothing). A particle that has converged keeps
 * its h while the others go on; the block ends when all have. */

/* A block's particles [start, end) in the solver: each one's trial h and
 * 1/h, its bracket [lo, hi] of the root, and 1 once it has converged. */
struct gradh_block {
  int start, end, width;
  int far; /* p->density_far: try the far form (gradh_interior_of) */
  double h[STENCIL_BLOCK], hinv[STENCIL_BLOCK];
  double lo[STENCIL_BLOCK], hi[STENCIL_BLOCK];
  double rho[STENCIL_BLOCK], drho_dh[STENCIL_BLOCK];
  double done[STENCIL_BLOCK]; /* 1.0 or 0.0: a double, so that it vectorises */
};

/* The sums of density_and_derivative for the trial h of particles [from,
 * to), whose stencils of width K lie inside [0, n): one loop across the
 * particles, the stencil unrolled for a constant K. The self term (k = 0:
 * r = q = 0, and f'(0) = 0 for every kernel) is m_i W(0) in both sums,
 * as the general term gives it for a finite x_i and the finite h > 0 the
 * solver keeps.
 * f_far and df_far are used at the offsets |k| >= STENCIL_FAR_OFFSET: the
 * sums are those of f and df if every q there is at least 1 (kernel.h).
 * Returns the least of those q (HUGE_VAL if none; a NaN q passes over). */
KERNEL_INLINE double gradh_interior(kernel_shape f, kernel_shape df,
                                    kernel_shape f_far, kernel_shape df_far,
                                    double sigma, const struct particles *p,
                                    struct gradh_block *blk, int from, int to,
                                    int K) {
  const double *restrict x = p->x, *restrict m = p->m;
  const double *restrict hinv = blk->hinv;
  double *restrict rho = blk->rho, *restrict drho_dh = blk->drho_dh;
  const int s = blk->start;
  double q_far = HUGE_VAL;
#pragma omp simd reduction(min : q_far)
  for (int i = from; i < to; i++) {
    const double hi = hinv[i - s], norm = sigma * hi;
    double d_rho = 0.0, d_drho = 0.0;
#pragma GCC unroll 16
    for (int k = -K; k <= K; k++) {
      if (k == 0) {
        const double w = norm * f(0.0);
        d_rho += m[i] * w;
        d_drho -= m[i] * w * hi;
        continue;
      }
      const double r = fabs(x[i] - x[i + k]);
      const double q = r * hi;
      const int far = k <= -STENCIL_FAR_OFFSET || k >= STENCIL_FAR_OFFSET;
      if (far)
        q_far = q < q_far ? q : q_far;
      const double w = norm * (far ? f_far(q) : f(q));
      const double dw = norm * hi * (far ? df_far(q) : df(q));
      d_rho += m[i + k] * w;
      d_drho -= m[i + k] * (w + r * dw) * hi;
    }
    rho[i - s] = d_rho;
    drho_dh[i - s] = d_drho;
  }
  return q_far;
}

/* The interior sums with the far form where the block's last sums found
 * q >= 1 at the far offsets and these do too; else (done again) with f
 * and df at every offset, as density_interior_of. */
KERNEL_INLINE void gradh_interior_of(kernel_shape f, kernel_shape df,
                                     kernel_shape f_far, kernel_shape df_far,
                                     double sigma, const struct particles *p,
                                     struct gradh_block *blk, int from,
                                     int to, int K) {
  if (f_far == f) {
    (void)gradh_interior(f, df, f, df, sigma, p, blk, from, to, K);
    return;
  }
  if (blk->far && gradh_interior(f, df, f_far, df_far, sigma, p, blk, from,
                                 to, K) >= 1.0)
    return;
  blk->far =
      gradh_interior(f, df, f, df, sigma, p, blk, from, to, K) >= 1.0;
}

/* The same for particles [lo, hi) one by one, each over its own
 * neighbours only (density_reach, as density_cut): the stencil's nonzero
 * terms in the same order. For the particles near the ends, and for wide stencils (a
 * particle with a far larger h than its block, or a NaN h). */
KERNEL_INLINE void gradh_cut(kernel_shape f, kernel_shape df, double sigma,
                             const struct particles *p,
                             struct gradh_block *blk, int lo, int hi, int K) {
  const double *x = p->x, *m = p->m;
  const int s = blk->start;
  for (int i = lo; i < hi; i++) {
    const double hv = blk->hinv[i - s], norm = sigma * hv;
    int l, r;
    density_reach(p, i, hv, K, &l, &r);
    double d_rho = 0.0, d_drho = 0.0;
    for (int j = i - l; j <= i + r; j++) {
      const double r = fabs(x[i] - x[j]);
      const double q = r * hv;
      const double w = norm * f(q), dw = norm * hv * df(q);
      d_rho += m[j] * w;
      d_drho -= m[j] * (w + r * dw) * hv;
    }
    blk->rho[i - s] = d_rho;
    blk->drho_dh[i - s] = d_drho;
  }
}

KERNEL_INLINE void gradh_sums(kernel_shape f, kernel_shape df,
                              kernel_shape f_far, kernel_shape df_far,
                              double sigma, const struct particles *p,
                              struct gradh_block *blk) {
  const int s = blk->start, e = blk->end, n = p->n, K = blk->width;
  const int from = s > K ? s : K, to = e < n - K ? e : n - K;
  if (from >= to) {
    gradh_cut(f, df, sigma, p, blk, s, e, K);
    return;
  }
  gradh_cut(f, df, sigma, p, blk, s, from, K);
  gradh_cut(f, df, sigma, p, blk, to, e, K);
  switch (K) {
  case 1:
    gradh_interior_of(f, df, f_far, df_far, sigma, p, blk, from, to, 1);
    break;
  case 2:
    gradh_interior_of(f, df, f_far, df_far, sigma, p, blk, from, to, 2);
    break;
  case 3:
    gradh_interior_of(f, df, f_far, df_far, sigma, p, blk, from, to, 3);
    break;
  case 4:
    gradh_interior_of(f, df, f_far, df_far, sigma, p, blk, from, to, 4);
    break;
  case 5:
    gradh_interior_of(f, df, f_far, df_far, sigma, p, blk, from, to, 5);
    break;
  case 6:
    gradh_interior_of(f, df, f_far, df_far, sigma, p, blk, from, to, 6);
    break;
  default: gradh_cut(f, df, sigma, p, blk, from, to, K);
  }
}

/* One Newton-Raphson step of solve_h for every particle of the block not
 * yet converged: a particle that converges keeps its trial h, with its
 * bracket and done = 1. Returns 1 when all have converged. */
static int gradh_newton(const struct params *par, const struct particles *p,
                        struct gradh_block *blk) {
  const int len = blk->end - blk->start;
  const double hfac = par->hfac, htol = par->htol;
  const double *restrict m = p->m + blk->start;
  double *restrict h = blk->h, *restrict lo = blk->lo, *restrict hi = blk->hi;
  double *restrict done = blk->done;
  const double *restrict rho = blk->rho, *restrict drho_dh = blk->drho_dh;
  /* the state before the step, read from copies: a select between an
   * array's old value and a new one, stored back to it, becomes a masked
   * store (vmaskmovpd, slow on Zen) */
  double h0[STENCIL_BLOCK], lo0[STENCIL_BLOCK], hi0[STENCIL_BLOCK];
  double done0[STENCIL_BLOCK];
#pragma omp simd
  for (int k = 0; k < len; k++) {
    h0[k] = h[k];
    lo0[k] = lo[k];
    hi0[k] = hi[k];
    done0[k] = done[k];
  }
  double all_done = 1.0;
  /* Every operand is loaded before the selects, and every condition is a
   * select of doubles: an && of comparisons (bytes) keeps gcc from
   * vectorising the loop, and a select of a load becomes a masked load
   * (vmaskmovpd), slow on AMD's Zen. */
#pragma omp simd reduction(min : all_done)
  for (int k = 0; k < len; k++) {
    const double hk = h0[k], lo_old = lo0[k], hi_old = hi0[k];
    const double done_old = done0[k];
    const double target = m[k] * hfac; /* rho h at the root */
    const double fk = rho[k] - target / hk;
    const double dfk = drho_dh[k] + target / (hk * hk);
    const double lo_k = fk < 0.0 ? hk : lo_old, hi_k = fk < 0.0 ? hi_old : hk;
    const double newton = hk - fk / dfk;
    const double bisect = hi_k < HUGE_VAL ? 0.5 * (lo_k + hi_k) : 2.0 * hk;
    const double next =
        newton > lo_k ? (newton < hi_k ? newton : bisect) : bisect;
    const double converged = fabs(next - hk) <= htol * hk ? 1.0 : 0.0;
    const double active = done_old > 0.0 ? 0.0 : 1.0;
    lo[k] = active > 0.0 ? lo_k : lo_old;
    hi[k] = active > 0.0 ? hi_k : hi_old;
    h[k] = active > 0.0 ? (converged > 0.0 ? hk : next) : hk;
    const double done_k = active > 0.0 ? converged : 1.0;
    done[k] = done_k;
    all_done = done_k < all_done ? done_k : all_done;
  }
  return all_done > 0.0;
}

/* A converged block's h, 1/h, rho and Omega (Price 2012, eq. 26), and
 * its gather width. The last iteration's sums are those of the h each
 * particle converged at: a particle that has converged keeps its h, and
 * its sums over a stencil of another width are the same (the terms
 * beyond its support are exact zeros), so these are the values solve_h
 * returns. Its 1/h and width are those of the h kept: what
 * density_measure_widths would find. */
static void gradh_block_store(struct particles *p,
                              const struct gradh_block *blk, int b) {
  const int s = blk->start, len = blk->end - blk->start;
  const double *restrict h = blk->h, *restrict hinv = blk->hinv;
  const double *restrict rho = blk->rho, *restrict drho_dh = blk->drho_dh;
  double *restrict h_out = p->h + s, *restrict hinv_out = p->hinv + s;
  double *restrict rho_out = p->rho + s, *restrict omega_out = p->omega + s;
#pragma omp simd
  for (int k = 0; k < len; k++) {
    h_out[k] = h[k];
    hinv_out[k] = hinv[k];
    rho_out[k] = rho[k];
    omega_out[k] = 1.0 + h[k] * drho_dh[k] / rho[k];
  }
  p->gather_width[b] = blk->width;
  p->density_far[b] = blk->far;
}

/* Block b solved: returns the index of its first particle that did not
 * converge in NEWTON_MAX_ITER iterations, or n. The block's particles
 * that did converge then have their h, rho and Omega (as solve_h), the
 * others the h they had. */
KERNEL_INLINE int gradh_block_solve(kernel_shape f, kernel_shape df,
                                    kernel_shape f_far, kernel_shape df_far,
                                    const struct params *par,
                                    struct particles *p, int b) {
  struct gradh_block blk;
  blk.start = b * STENCIL_BLOCK;
  blk.end = stencil_block_stop(p->n, b);
  blk.width = p->gather_width[b];
  blk.far = p->density_far[b];
  const int len = blk.end - blk.start;
  const double sigma = kernel_info(p->kernel)->norm;
#pragma omp simd
  for (int k = 0; k < len; k++) {
    blk.h[k] = p->h[blk.start + k];
    blk.lo[k] = 0.0;
    blk.hi[k] = HUGE_VAL;
    blk.done[k] = 0.0;
  }
  for (int it = 0; it < NEWTON_MAX_ITER; it++) {
#pragma omp simd
    for (int k = 0; k < len; k++)
      blk.hinv[k] = 1.0 / blk.h[k];
    blk.width = stencil_half_width(p->x, p->n, blk.start, blk.end, blk.hinv,
                                   p->support, blk.width);
    gradh_sums(f, df, f_far, df_far, sigma, p, &blk);
    if (gradh_newton(par, p, &blk)) {
      gradh_block_store(p, &blk, b);
      return p->n;
    }
  }
  p->density_far[b] = blk.far;
  int first_failed = p->n;
  for (int k = len - 1; k >= 0; k--) {
    const int i = blk.start + k;
    if (blk.done[k] > 0.0) { /* its h kept, and its sums of the last */
      p->h[i] = blk.h[k];
      p->rho[i] = blk.rho[k];
      p->omega[i] = 1.0 + blk.h[k] * blk.drho_dh[k] / blk.rho[k];
    } else {
      first_failed = i;
    }
  }
  return first_failed;
}

/* Block b with the kernel in use (each kernel gets its own loops: the
 * kernel is chosen inside the parallel loop, whose body OpenMP makes a
 * function of its own, so that f and f' are constants there). */
static int gradh_block_of_kernel(const struct params *par, struct particles *p,
                                 int b) {
  switch (p->kernel) {
  case KERNEL_QUINTIC:
    return gradh_block_solve(kernel_quintic_f, kernel_quintic_df,
                             kernel_quintic_f_far, kernel_quintic_df_far, par,
                             p, b);
  case KERNEL_WENDLAND_C2:
    return gradh_block_solve(kernel_wc2_f, kernel_wc2_df, kernel_wc2_f,
                             kernel_wc2_df, par, p, b);
  case KERNEL_WENDLAND_C4:
    return gradh_block_solve(kernel_wc4_f, kernel_wc4_df, kernel_wc4_f,
                             kernel_wc4_df, par, p, b);
  default:
    return gradh_block_solve(kernel_cubic_f, kernel_cubic_df,
                             kernel_cubic_f_far, kernel_cubic_df_far, par, p,
                             b);
  }
}

/* Every particle's h by blocks (no ghosts): the first particle that did
 * not converge, or n. */
static int gradh_blocks(const struct params *par, struct particles *p) {
  const int nblocks = stencil_blocks(p->n);
  int first_failed = p->n;
#pragma omp parallel for schedule(static) reduction(min : first_failed) \
    if (p->n >= PARALLEL_MIN_PARTICLES)
  for (int b = 0; b < nblocks; b++) {
    const int failed = gradh_block_of_kernel(par, p, b);
    first_failed = failed < first_failed ? failed : first_failed;
  }
  return first_failed;
}

/* Every particle's h to htol. With ghosts chosen for the h at the
 * start, a particle whose h grew past them is solved again with ghosts
 * for the new h. Returns 0, or -1 with a message. */
static int density_solve_gradh(const struct params *par, int ghosts,
                               struct particles *p) {
  const int n = p->n;
  for (int attempt = 0; attempt < 8; attempt++) {
    const double reach_h = ghosts ? particles_max_h(p) : 0.0;
    if (ghosts && ghosts_update(p, par->xmin, par->xmax) != 0)
      return -1;
    int first_failed = n;
    const int by_blocks = p->nghost == 0;
    if (by_blocks) {
      first_failed = gradh_blocks(par, p);
    } else {
#pragma omp parallel if (n >= PARALLEL_MIN_PARTICLES)
      {
        struct neighbour_window w = {-1, -1, -1, -1};
#pragma omp for schedule(static) reduction(min : first_failed)
        for (int i = 0; i < n; i++) {
          if (w.lo < 0)
            w = neighbours_start(p, i);
          if (solve_h(par, p, i, &w) != 0 && i < first_failed)
            first_failed = i;
        }
      }
    }
    if (first_failed < n)
      return error_report("h of particle id %d (x = %.10g) did not converge "
                          "to htol = %g in %d Newton-Raphson/bisection "
                          "iterations",
                          p->id[first_failed], p->x[first_failed], par->htol,
                          (int)NEWTON_MAX_ITER);
    if (!ghosts || particles_max_h(p) <= reach_h) {
      if (by_blocks) /* the blocks have set 1/h and their gather widths */
        density_pair_widths(p);
      else
        density_measure_widths(p);
      return 0;
    }
  }
  return error_report("h keeps growing past the ghosts");
}

int density_compute(const struct params *par, int ghosts,
                    struct particles *p) {
  if (par->gradh)
    return density_solve_gradh(par, ghosts, p);
  if (!ghosts) { /* (7) then (1), nh_iter times, block by block */
    if (par->varh)
      density_blocks(par->hfac, p, par->nh_iter, 1);
    else
      density_blocks(0.0, p, 1, 0);
    return 0;
  }
  /* With ghosts, each sweep needs the ghosts chosen anew for the
   * h of the sweep before, so the sweeps stay separate. */
  const int iterations = par->varh ? par->nh_iter : 1;
  for (int k = 0; k < iterations; k++) {
    if (par->varh)
      density_update_h(par, p);
    if (ghosts_update(p, par->xmin, par->xmax) != 0)
      return -1;
    density_blocks(0.0, p, 1, 0);
  }
  return 0;
}
