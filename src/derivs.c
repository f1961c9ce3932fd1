#include "sph/derivs.h"

#include "sph/density.h"
#include "sph/eos.h"
#include "sph/force.h"
#include "sph/ghosts.h"
#include "sph/kernel.h"
#include "sph/meeting.h"
#include "sph/neighbours.h"
#include "sph/parallel.h"
#include "sph/shares.h"
#include "sph/stencil.h"

#include <assert.h>
#include <float.h>
#include <math.h>

/* The health check of x, h and rho of particles [start, end) once they
 * are known, into p->state_healthy. */
static void after_density(const struct params *par, struct particles *p,
                          int start, int end) {
  (void)par; /* the signature of a density_finish_fn */
  p->state_healthy[start / STENCIL_BLOCK] =
      derivs_state_healthy(p, start, end);
}

void derivs_set_constant_alpha(const struct params *par, struct particles *p) {
  for (int i = 0; i < p->n; i++)
    p->alpha[i] = par->alpha;
}

/* Block b's pair loop, then the switch's rates of its particles (they
 * need its div v). */
static void pair_loop_block(const struct params *par, struct particles *p,
                            int b, enum force_store store) {
  force_block(par, p, b, store);
  force_switch_rates(par, p, b * STENCIL_BLOCK, stencil_block_stop(p->n, b));
}

/* Block b's pair loop in the sweep, with its pair width from its
 * neighbours' gather widths; none if that is wider than a block (it would
 * reach blocks whose density may not be done: derivs_share_end does it
 * again). Then the sweep's after, if any. */
static void sweep_force(const struct params *par, struct particles *p, int b,
                        enum force_store store,
                        const struct derivs_sweep *sweep) {
  p->pair_width[b] =
      stencil_pair_width_near(p->gather_width, stencil_blocks(p->n), b);
  if (p->pair_width[b] <= STENCIL_BLOCK)
    pair_loop_block(par, p, b, store);
  if (sweep && sweep->after)
    sweep->after(sweep->after_ctx, b);
}

/* The density of block b in a sweep (NULL: from p->rho, any width). */
static int sweep_density(const struct params *par, struct particles *p,
                         int b, const struct derivs_sweep *sweep) {
  if (!sweep)
    return density_block(par, p, b, p->rho, DENSITY_ANY_WIDTH, after_density);
  return density_block(par, p, b, sweep->rho_first, sweep->max_width,
                       after_density);
}

/* The sweep's call before the density of a block that reads block c, if
 * c is none of the share's [first, stop) DERIVS_SWEEP_EDGE first and last
 * blocks: nonzero to abandon the sweep. */
static int sweep_ahead(const struct derivs_sweep *sweep, int c, int first,
                       int stop) {
  const int edge = DERIVS_SWEEP_EDGE;
  if (!sweep || !sweep->ahead || c < first + edge || c >= stop - edge)
    return 0;
  return sweep->ahead(sweep->ahead_ctx, c);
}

/* Density and the pair loop in one sweep over the blocks (when density is
 * blockwise), so that a block's pair loop reads the x, m, 1/h and rho
 * that the density of it and its neighbours has just left in cache. Each
 * thread takes its share of the blocks [first, stop) (shares_of with s:
 * the particles it has in the predictor and the end of the step too): the
 * density of its first and last block first (the neighbours of other
 * threads' shares), then the others in order with the pair loop one block
 * behind. Every block's numbers are those of the two separate passes, on
 * any number of threads. The pair widths from the neighbours only are
 * right while no gather width exceeds a block; else the pair loop is done
 * again with the widths of all blocks (rare: h changing by a factor of
 * about 100): derivs_share_end, after a barrier. Each block's pair loop
 * is followed by the switch's rates of its particles (they need its div
 * v) and by the sweep's after, which the end of the step uses to run on
 * each end block as soon as its last stencil block's pair loop is done.
 * The density of a block is preceded by the sweep's ahead for the block
 * after it, when that is not an edge block (the predictor, one block
 * ahead). */
int derivs_share(const struct params *par, struct particles *p,
                 enum force_store store, const struct shares *s,
                 const struct derivs_sweep *sweep) {
  assert(!sweep || !sweep->ahead || sweep->max_width < STENCIL_BLOCK);
  int start, end;
  shares_of(s, p->n, parallel_thread(), parallel_threads(), &start, &end);
  int first, stop;
  stencil_blocks_of_range(start, end, &first, &stop);
  int abandoned = 0;
  if (stop > first)
    abandoned |= sweep_density(par, p, first, sweep) != 0;
  if (stop - 1 > first)
    abandoned |= sweep_density(par, p, stop - 1, sweep) != 0;
#pragma omp barrier
  if (abandoned)
    return 1;
  int next = first; /* the next block of the pair loop */
  for (int b = first + 1; b < stop - 1; b++) {
    if (sweep_ahead(sweep, b + 1, first, stop) != 0 ||
        sweep_density(par, p, b, sweep) != 0)
      return 1;
    sweep_force(par, p, next++, store, sweep); /* block b - 1 */
  }
  while (next < stop)
    sweep_force(par, p, next++, store, sweep);
  return 0;
}

int derivs_share_end(const struct params *par, struct particles *p,
                     enum force_store store) {
  const int nblocks = stencil_blocks(p->n);
#pragma omp barrier
  if (stencil_widest(p->gather_width, nblocks) <= STENCIL_BLOCK)
    return 0;
#pragma omp single
  density_pair_widths(p);
#pragma omp for schedule(static)
  for (int b = 0; b < nblocks; b++)
    pair_loop_block(par, p, b, store);
  return 1;
}

static void set_abandoned(const struct derivs_sweep *sweep) {
#pragma omp atomic write
  *sweep->abandoned = 1;
}

static int pair_abandoned(const struct derivs_sweep *sweep) {
  int abandoned;
#pragma omp atomic read
  abandoned = *sweep->abandoned;
  return abandoned;
}

/* Nonzero if x is out of order across either edge of block b (its blocks
 * beside it must be final). */
static int edges_out_of_order(const struct particles *p, int b) {
  const int start = b * STENCIL_BLOCK;
  const int stop = stencil_block_stop(p->n, b);
  return (start > 0 && p->x[start] < p->x[start - 1]) ||
         (stop < p->n && p->x[stop] < p->x[stop - 1]);
}

/* The density of block b in a meeting, after the check of the order of x
 * across its edges: nonzero to abandon. */
static int meet_density(const struct params *par, struct particles *p,
                        int b, const struct derivs_sweep *sweep) {
  return edges_out_of_order(p, b) || sweep_density(par, p, b, sweep) != 0;
}

static int ahead_ready(const struct derivs_sweep *sweep, int c) {
  return sweep->ahead(sweep->ahead_ctx, c) == DERIVS_AHEAD_READY;
}

/* Whether side 0 has block c, taking a chunk more if it has not: 0 if
 * side 1 has it. */
static int up_reaches(struct meeting *m, int c) {
  if (!meeting_has(m, 0, c))
    (void)meeting_take(m, 0, meeting_chunk_up(meeting_left(m)));
  return meeting_has(m, 0, c);
}

/* Side 0's sweep upwards from block 0, the pair loop one block behind the
 * density, taking blocks as it goes until the block beyond is side 1's (or
 * there is none): returns the side's last block, whose density is not
 * done, nor its pair loop or the one before it (-1: the side has none).
 * *abandoned is set if the sweep was abandoned. */
static int sweep_up(const struct params *par, struct particles *p,
                    enum force_store store, const struct derivs_sweep *sweep,
                    struct meeting *m, int *abandoned) {
  const int nblocks = stencil_blocks(p->n);
  if (nblocks == 0 || !up_reaches(m, 0))
    return -1;
  if (!ahead_ready(sweep, 0)) {
    *abandoned = 1;
    return 0;
  }
  for (int b = 0;; b++) {
    if (b + 1 == nblocks || !up_reaches(m, b + 1))
      return b;
    if (!ahead_ready(sweep, b + 1) || meet_density(par, p, b, sweep) != 0) {
      *abandoned = 1;
      return b;
    }
    if (b > 0)
      sweep_force(par, p, b - 1, store, sweep);
  }
}

/* Whether the pair loop of block b of a chunk can be done, once the
 * density of b + 1 is: the density of b - 1 is done too (the chunk does
 * the densities of its blocks from done_from up), or there is no b - 1. */
static int densities_done(int b, int done_from) {
  return b - 1 >= done_from || (b == 0 && done_from == 0);
}

/* One chunk [lo, hi) of side 1, swept upwards. Below it: with below_ready,
 * block lo - 1's x is final (or lo is 0); else lo - 1 is side 0's, and the
 * density of lo waits for the seam. Above it, blocks from hi on are done
 * but the pair loop of hi (pending, if hi is not the last block's end),
 * done here once the density of hi - 1 is; top_ready: hi - 1's x is final
 * already. The pair loop of lo (and of lo + 1, if the density of lo waits)
 * is left for after the chunk. Returns nonzero to abandon. */
static int sweep_chunk(const struct params *par, struct particles *p,
                       enum force_store store,
                       const struct derivs_sweep *sweep, int lo, int hi,
                       int below_ready, int top_ready) {
  const int from = below_ready ? lo : lo + 1; /* the densities done here */
  const int predicted = top_ready ? hi - 1 : hi; /* [predicted, hi) are */
  if (lo < predicted && !ahead_ready(sweep, lo))
    return 1;
  for (int b = lo; b < hi; b++) {
    if (b + 1 < predicted && !ahead_ready(sweep, b + 1))
      return 1;
    if (b < from)
      continue;
    if (meet_density(par, p, b, sweep) != 0)
      return 1;
    if (b - 1 >= lo && densities_done(b - 1, from))
      sweep_force(par, p, b - 1, store, sweep);
  }
  if (hi - 1 >= lo && hi - 1 >= from && densities_done(hi - 1, from))
    sweep_force(par, p, hi - 1, store, sweep);
  if (hi < stencil_blocks(p->n) && hi - 1 >= from)
    sweep_force(par, p, hi, store, sweep); /* the chunk above's lowest */
  return 0;
}

/* Side 1's sweep from the last block down, in chunks (meeting_chunk_down,
 * on multiples of its size), each swept upwards (derivs.h says why):
 * before each chunk, the side takes it and the block below it, and makes
 * that block's x final. Returns the side's last block (as sweep_up: if it
 * is not block 0, its density and the pair loops of it and of the block
 * above it are left for the seam; -1: none). */
static int sweep_down(const struct params *par, struct particles *p,
                      enum force_store store,
                      const struct derivs_sweep *sweep, struct meeting *m,
                      int *abandoned) {
  const int nblocks = stencil_blocks(p->n);
  int hi = nblocks, top_ready = 0;
  while (hi > 0) {
    const int size = meeting_chunk_down(meeting_left(m));
    const int floor = (hi - 1) / size * size;
    const int below = floor > 0 ? floor - 1 : 0; /* the block to reach */
    const int lowest = nblocks - m->taken[1];
    if (lowest > below)
      (void)meeting_take(m, 1, lowest - below);
    if (!meeting_has(m, 1, hi - 1)) /* only at the first: none taken */
      return -1;
    const int lo = meeting_has(m, 1, floor) ? floor : nblocks - m->taken[1];
    const int more = lo > 0 && meeting_has(m, 1, lo - 1);
    if ((more && !ahead_ready(sweep, lo - 1)) ||
        sweep_chunk(par, p, store, sweep, lo, hi, more || lo == 0,
                    top_ready) != 0) {
      *abandoned = 1;
      return lo;
    }
    if (!more)
      return lo;
    top_ready = 1; /* and the pair loop of lo waits for the next chunk */
    hi = lo;
  }
  return -1; /* no blocks at all */
}

/* The blocks at the seam, which the side that arrives there last does
 * for both: the density of each side's last block, then the pair loops
 * that needed it (side 1's last block is done if it is block 0). Returns
 * nonzero to abandon. */
static int seam_blocks(const struct params *par, struct particles *p,
                       enum force_store store,
                       const struct derivs_sweep *sweep,
                       const struct meeting *m) {
  const int nblocks = stencil_blocks(p->n);
  const int last0 = m->last[0], last1 = m->last[1];
  const int has0 = last0 >= 0, has1 = last1 > 0;
  if ((has0 && meet_density(par, p, last0, sweep) != 0) ||
      (has1 && meet_density(par, p, last1, sweep) != 0))
    return 1;
  if (has0 && last0 > 0)
    sweep_force(par, p, last0 - 1, store, sweep);
  if (has1 && last1 + 1 < nblocks)
    sweep_force(par, p, last1 + 1, store, sweep);
  if (has0)
    sweep_force(par, p, last0, store, sweep);
  if (has1)
    sweep_force(par, p, last1, store, sweep);
  return 0;
}

int derivs_meet(const struct params *par, struct particles *p,
                enum force_store store, const struct derivs_sweep *sweep,
                struct meeting *m, int side) {
  assert(sweep->max_width < STENCIL_BLOCK && sweep->abandoned);
  assert(parallel_threads() <= 2 && side == parallel_thread());
  if (parallel_threads() == 1) /* alone, it takes all: a seam held for */
    m->most[0] = m->nblocks;    /* tests is for a pair */
  int abandoned = 0;
  m->last[side] = side == 0 ? sweep_up(par, p, store, sweep, m, &abandoned)
                            : sweep_down(par, p, store, sweep, m, &abandoned);
  if (abandoned)
    set_abandoned(sweep);
  if (!meeting_arrive(m, parallel_threads()))
    return abandoned; /* the other side does the seam */
  if (!pair_abandoned(sweep) && seam_blocks(par, p, store, sweep, m) != 0)
    set_abandoned(sweep);
  return abandoned || pair_abandoned(sweep);
}

static void set_kernel(const struct params *par, struct particles *p) {
  p->kernel = par->kernel;
  p->support = kernel_info(par->kernel)->support;
}

int derivs_prepare_shares(const struct params *par,
                          const struct problem *prob, struct particles *p,
                          enum force_store store) {
  if (prob->periodic || p->nghost != 0 || !density_blockwise(par, 0))
    return 0;
  set_kernel(par, p);
  force_record_store(par, p, store);
  return 1;
}

int derivs(const struct params *par, const struct problem *prob,
           struct particles *p, enum force_store store) {
  set_kernel(par, p);
  if (prob->periodic)
    ghosts_wrap(p, par->xmin, par->xmax);
  particles_sort(p);
  if (density_blockwise(par, prob->periodic) && p->nghost == 0) {
#pragma omp parallel if (p->n >= PARALLEL_MIN_PARTICLES)
    { /* (1), (7), then (2), (8)-(10) */
      (void)derivs_share(par, p, store, NULL, NULL); /* cannot abandon */
      derivs_share_end(par, p, store);
    }
    force_record_store(par, p, store);
    return 0;
  }
  if (density_compute(par, prob->periodic, p, after_density) != 0) /* (1), (7) */
    return -1;
  if (prob->periodic)
    ghosts_refresh(p); /* the ghosts copy all of that from their originals */
  neighbours_prepare(p);
  force_compute(par, p, store); /* (2), (8)-(10) */
  return 0;
}

static int bad(double value, int must_be_positive) {
  return !isfinite(value) || (must_be_positive && !(value > 0.0));
}

/* The quantities checked, in the order a failure is best explained by:
 * the state first, the acceleration it leads to last. */
static const char *const CHECKED[] = {"x", "h", "rho", "u", "P", "cs", "a"};
enum { NCHECKED = sizeof CHECKED / sizeof CHECKED[0] };

static double checked_value(const struct params *par,
                            const struct particles *p, int k, int i) {
  const double values[NCHECKED] = {
      p->x[i],
      p->h[i],
      p->rho[i],
      p->u[i],
      eos_pressure(par, p->rho[i], p->u[i]),
      eos_sound_speed(par, p->rho[i], p->u[i]),
      p->a[i]};
  return values[k];
}

static int must_be_positive(const struct params *par, int k) {
  const int adiabatic = par->eos == EOS_ADIABATIC;
  const int positive[NCHECKED] = {0, 1, 1, adiabatic, adiabatic, 1, 0};
  return positive[k];
}

/* 0.0 if v is finite, else NaN (inf - inf is NaN): a sum of these is 0.0
 * exactly when every term is finite, and cannot overflow. */
static inline double finite_zero(double v) { return v - v; }

int derivs_state_healthy(const struct particles *p, int start, int end) {
  const double *restrict x = p->x, *restrict h = p->h, *restrict rho = p->rho;
  double healthy = 1.0; /* 1.0 or 0.0: a double, so that it vectorises */
#pragma omp simd reduction(min : healthy)
  for (int i = start; i < end; i++) {
    const double finite = finite_zero(x[i]) + finite_zero(h[i]) +
                          finite_zero(rho[i]); /* a NaN fails == */
    const double lowest = h[i] < rho[i] ? h[i] : rho[i]; /* must be > 0 */
    const double ok = finite == 0.0 && lowest > 0.0 ? 1.0 : 0.0;
    healthy = ok < healthy ? ok : healthy;
  }
  return healthy > 0.0;
}

int derivs_step_healthy(const struct params *par, const struct particles *p,
                        const double *u_of, int start, int end) {
  const int adiabatic = par->eos == EOS_ADIABATIC;
  const double floor_u = adiabatic ? 0.0 : -HUGE_VAL;
  const double floor_P = adiabatic ? 0.0 : -HUGE_VAL;
  const struct eos_law eos = eos_law_of(par);
  const double *restrict u = u_of, *restrict a = p->a, *restrict rho = p->rho;
  double healthy = 1.0;
#pragma omp simd reduction(min : healthy)
  for (int i = start; i < end; i++) {
    const double P = eos_law_pressure(eos, rho[i], u[i]);
    const double cs = eos_law_sound_speed_test(eos, rho[i], u[i]);
    const double finite = finite_zero(u[i]) + finite_zero(a[i]) +
                          finite_zero(P) + finite_zero(cs);
    const double ok =
        finite == 0.0 && u[i] > floor_u && P > floor_P && cs > 0.0 ? 1.0 : 0.0;
    healthy = ok < healthy ? ok : healthy;
  }
  return healthy > 0.0;
}

/* The fast test of every particle, in chunks over the threads. */
static int all_healthy(const struct params *par, const struct particles *p) {
  const int n = p->n, chunk = 4096;
  int healthy = 1;
#pragma omp parallel for schedule(static) reduction(&& : healthy) \
    if (n >= PARALLEL_MIN_PARTICLES)
  for (int start = 0; start < n; start += chunk) {
    const int end = start + chunk < n ? start + chunk : n;
    healthy = derivs_state_healthy(p, start, end) &&
              derivs_step_healthy(par, p, p->u, start, end) && healthy;
  }
  return healthy;
}

struct derivs_failure derivs_check(const struct params *par,
                                   const struct particles *p) {
  struct derivs_failure f = {-1, -1, "", 0.0};
  if (all_healthy(par, p))
    return f;
  for (int k = 0; k < NCHECKED; k++) {
    for (int i = 0; i < p->n; i++) {
      const double value = checked_value(par, p, k, i);
      if (bad(value, must_be_positive(par, k))) {
        f.index = i;
        f.id = p->id[i];
        f.quantity = CHECKED[k];
        f.value = value;
        return f;
      }
    }
  }
  return f;
}
