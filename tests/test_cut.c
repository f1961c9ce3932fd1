/* A step's results do not depend on how its one parallel region cuts the
 * particles among the threads (3 threads: p->shares, shares.h, which
 * moves with the threads' speeds; 2: where the pair's sweeps meet,
 * meeting.h, side 1's in chunks swept upwards): steps of Sod under cuts
 * skewed towards either end (for 2 threads, seams held there, at the ends
 * too), and 2 threads meeting where they do, give, bit for bit, the state
 * and the checks (timestep, health, ev.txt sums) of the same steps on 1
 * thread; so does a step in which a particle crosses its neighbour at the
 * skewed cut's first boundary (found only by the check across shares, or
 * at the seam, which then sends the step to the sort). The end of the
 * step runs inside the
 * sweep: v and u after a step must be the corrector (6) of the final
 * accelerations, also when a gather width exceeds a block (a cluster of
 * particles packed beside normal ones, whose supports then cover the
 * whole cluster): the region does not try such a step, or abandons it if
 * the stencils widen in the step, as it does one whose x comes out of
 * order inside a share, and the step done again must be, bit for bit,
 * derivs of the predicted state. */
#include "sph/integrate.h"
#include "sph/parallel.h"
#include "sph/shares.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CUT_SETUP                                                          \
  "problem=shocktube", "xmin=-0.5", "xmax=0.5", "dxleft=3e-5",             \
      "nmax=20000", "eos=adiabatic", "nbound=6", "avswitch=mm97"

enum { STEPS = 5 };
static const double DT = 2e-6;

/* Whether a step ran the one region (integrate.c): mark_region before it
 * zeroes rho_last[0] and sets predicted[0] to -1 (both dead between
 * steps). On 1 or 2 threads the region marks every block it predicts in
 * p->predicted (all of them, abandoned or not). On 3, it leaves in
 * rho_last the last step's rho, or, abandoned, the rho it began to write
 * (block 0 is the first of thread 0's edge blocks, whose density runs
 * before any cause to abandon in these set-ups, but a crossing found at
 * the first barrier, before any density: such a step is "sent back"). */
static void mark_region(struct particles *p) {
  p->rho_last[0] = 0.0;
  p->predicted[0] = -1;
}
static int region_ran(const struct particles *p) {
  return p->rho_last[0] != 0.0 || p->predicted[0] != -1;
}

static int same_array(const double *a, const double *b, int n) {
  return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

static int same_checks(const struct step_checks *a,
                       const struct step_checks *b) {
  return memcmp(&a->dt_cfl, &b->dt_cfl, sizeof a->dt_cfl) == 0 &&
         a->healthy == b->healthy &&
         memcmp(&a->sums, &b->sums, sizeof a->sums) == 0;
}

/* steps steps with the cut held at first_share blocks for thread 0 (and
 * the rest even; with empty_second, none for thread 1 and the rest for
 * thread 2 of 3), or the team's own when first_share is negative (the
 * even cut for 3 threads; for 2, which meet where their sweeps do); the
 * checks of the last. With 2 threads the held cut is the pair's seam
 * (shares.h's held), and must still be after the step. With cross, the
 * particle before block cross_at first moves 1.5 gaps to the right in
 * the first step. 0 if a step failed or the region had fewer threads
 * than asked (the cut is then not used). */
static int run(struct particles *p, struct step_checks *last, int threads,
               int first_share, int empty_second, int cross_at, int steps) {
  struct params par;
  const struct problem *prob = SIM_START(&par, p, CUT_SETUP);
  sim_set_threads(threads);
  int ok = 1;
  if (cross_at > 0) {
    const int i = cross_at * STENCIL_BLOCK - 1;
    p->v[i] = 1.5 * (p->x[i + 1] - p->x[i]) / DT;
  }
  for (int k = 0; k < steps && ok; k++) {
    shares_reset(&p->shares, p->n, threads);
    if (first_share >= 0) {
      p->shares.held = threads == 2;
      p->shares.cut[1] = first_share;
      for (int t = 2; t < threads; t++) /* the rest cut evenly */
        p->shares.cut[t] =
            first_share + (p->shares.nblocks - first_share) * (t - 1) /
                              (threads - 1);
      if (empty_second)
        p->shares.cut[2] = first_share;
    }
    mark_region(p);
    ok = integrate_step_checked(&par, prob, p, DT, FORCE_STORE_ALL, last) ==
         0;
    /* the crossing is found at the region's first barrier, before any
     * density: the step is sent back with rho_last as it was */
    const int sent_back = cross_at > 0 && k == 0;
    ok = ok && (sent_back || region_ran(p)) && p->shares.team == threads;
    ok = ok && (first_share < 0 || threads != 2 || sent_back ||
                p->shares.cut[1] == first_share);
  }
  return ok;
}

static int same_as_one_thread(int threads, int first_share, int empty_second,
                        int cross, int steps) {
  struct particles one, skewed;
  struct step_checks c_one, c_skewed;
  const int cross_at = cross ? first_share : 0;
  const int ok_one = run(&one, &c_one, 1, -1, 0, cross_at, steps);
  const int ok_skewed = run(&skewed, &c_skewed, threads, first_share,
                            empty_second, cross_at, steps);
  int ok = ok_one && ok_skewed; /* both set up: both freed below */
  const int n = one.n;
  ok = ok && skewed.n == n && same_checks(&c_one, &c_skewed);
  const double *const a[] = {one.x, one.v, one.u, one.rho, one.h,
                             one.a, one.dudt, one.alpha, one.dalpha,
                             one.divv, one.vsig};
  const double *const b[] = {skewed.x, skewed.v, skewed.u, skewed.rho,
                             skewed.h, skewed.a, skewed.dudt, skewed.alpha,
                             skewed.dalpha, skewed.divv, skewed.vsig};
  for (int k = 0; k < (int)(sizeof a / sizeof a[0]) && ok; k++)
    ok = same_array(a[k], b[k], n);
  particles_free(&one);
  particles_free(&skewed);
  return ok;
}

/* 300 particles from block 20 on packed into a gap of 1e-4 of their
 * spacing (the particles after them moved up to close the gap). */
static void pack_cluster(struct particles *p) {
  const int first = 20 * STENCIL_BLOCK, count = 300;
  const double dx = p->x[first + 1] - p->x[first];
  for (int k = 1; k < p->n - first; k++)
    p->x[first + k] = k < count ? p->x[first] + k * 1e-4 * dx
                                : p->x[first + k] - (count - 1) * dx;
}

/* One step after 300 particles from block 20 on are packed into a gap of
 * 1e-4 of their spacing: v and u are (6) of the step's final a and du/dt,
 * bit for bit, and the gather widths did exceed a block. Packed after the
 * set-up's derivs (widen), the step's stencils widen in the sweep, which
 * is abandoned after the end of the step has begun in its first blocks;
 * with derivs after the packing, the region is not tried. */
static int corrector_of_final_rates(int threads, int widen) {
  struct params par;
  struct particles p;
  const struct problem *prob = SIM_START(&par, &p, CUT_SETUP);
  pack_cluster(&p);
  sim_set_threads(threads);
  int ok = widen || derivs(&par, prob, &p, FORCE_STORE_ALL) == 0;
  const int n = p.n;
  double *before = malloc(4 * (size_t)n * sizeof *before);
  ok = ok && before != NULL;
  if (ok) {
    memcpy(before, p.v, n * sizeof *before);
    memcpy(before + n, p.a, n * sizeof *before);
    memcpy(before + 2 * n, p.u, n * sizeof *before);
    memcpy(before + 3 * n, p.dudt, n * sizeof *before);
    const double dt = 1e-12;
    mark_region(&p);
    ok = integrate_step(&par, prob, &p, dt) == 0 &&
         stencil_widest(p.gather_width, stencil_blocks(n)) > STENCIL_BLOCK &&
         region_ran(&p) == widen;
    for (int i = 0; i < n && ok; i++) {
      const double *v0 = before, *a0 = before + n;
      const double *u0 = before + 2 * n, *du0 = before + 3 * n;
      const double v_star = v0[i] + dt * a0[i], u_star = u0[i] + dt * du0[i];
      const double v1 = v_star + 0.5 * dt * (p.a[i] - a0[i]);
      const double u1 = u_star + 0.5 * dt * (p.dudt[i] - du0[i]);
      ok = memcmp(&v1, &p.v[i], sizeof v1) == 0 &&
           memcmp(&u1, &p.u[i], sizeof u1) == 0;
    }
  }
  free(before);
  particles_free(&p);
  return ok;
}

/* The set-ups of the steps that the one region abandons or does not try
 * (integrate.c), on q, set up afresh. With fixed h, 300 particles from
 * block 20 on packed as above after derivs (the region finds a stencil
 * wider than a block in the sweep and abandons it), or before it (the
 * last step's stencils are that wide: the region is not tried). With
 * variable h, the last particle of block 10 (inside a thread's share, so
 * that the sweep has begun) sent 1.5 gaps to the right in one step of dt
 * (x out of order). */
enum abandon_cause { WIDENS, STAYS_WIDE, OUT_OF_ORDER, OUT_OF_ORDER_HIGH,
                     NCAUSES };

static int out_of_order(enum abandon_cause cause) {
  return cause == OUT_OF_ORDER || cause == OUT_OF_ORDER_HIGH;
}

/* The particle sent past its neighbour: the last of block 10, or (high)
 * of the block 10 from the end, on 2 threads side 1's (the seam held at
 * the middle). */
static int crossing_particle(enum abandon_cause cause, int n) {
  const int block = cause == OUT_OF_ORDER ? 10 : stencil_blocks(n) - 10;
  return block * STENCIL_BLOCK + STENCIL_BLOCK - 1;
}

static const struct problem *abandoned_setup(struct params *par,
                                             struct particles *q,
                                             enum abandon_cause cause,
                                             double dt) {
  /* fixed h keeps the packed particles' stencils wide; with varh, the
   * first guess of (7) is the last step's rho */
  const struct problem *prob =
      SIM_START(par, q, CUT_SETUP, out_of_order(cause) ? "varh=1" : "varh=0");
  if (!out_of_order(cause))
    pack_cluster(q);
  if (cause == STAYS_WIDE && derivs(par, prob, q, FORCE_STORE_ALL) != 0)
    return NULL;
  if (out_of_order(cause)) {
    const int i = crossing_particle(cause, q->n);
    q->v[i] = 1.5 * (q->x[i + 1] - q->x[i]) / dt;
  }
  return prob;
}

/* The predictor (3), (4) of every particle, for u and alpha too (the
 * set-up is adiabatic, with mm97), as integrate.c writes it. */
static void predict_all(struct particles *q, double dt) {
  for (int i = 0; i < q->n; i++) {
    q->x[i] += dt * q->v[i] + 0.5 * dt * dt * q->a[i];
    q->v[i] += dt * q->a[i];
    q->u[i] += dt * q->dudt[i];
    q->alpha[i] += dt * q->dalpha[i];
  }
}

/* A step that the one region abandons (or does not try) is, bit for bit,
 * derivs of the predicted state (sorted): x, h, rho (whose first guess in
 * (7) is the last step's rho: rho_last), a and du/dt; and the cause was
 * the one meant (the gather widths over a block, or a particle sorted one
 * place on). */
static int abandoned_step_is_derivs(int threads, enum abandon_cause cause) {
  const double dt = out_of_order(cause) ? DT : 1e-12;
  struct params par;
  struct particles p, q;
  sim_set_threads(threads);
  const struct problem *prob = abandoned_setup(&par, &p, cause, dt);
  int ok = prob != NULL && abandoned_setup(&par, &q, cause, dt) != NULL;
  const int moved = crossing_particle(cause, p.n), moved_id = p.id[moved];
  if (threads == 2) { /* side 1 has the high crossing */
    shares_reset(&p.shares, p.n, 2);
    p.shares.held = 1;
    p.shares.cut[1] = p.shares.nblocks / 2;
  }
  mark_region(&p);
  ok = ok && integrate_step(&par, prob, &p, dt) == 0 &&
       region_ran(&p) == (cause != STAYS_WIDE);
  predict_all(&q, dt);
  q.x_in_order = 0;
  ok = ok && derivs(&par, prob, &q, FORCE_STORE_ALL) == 0;
  const double *const a[] = {p.x, p.h, p.rho, p.a, p.dudt};
  const double *const b[] = {q.x, q.h, q.rho, q.a, q.dudt};
  for (int k = 0; k < (int)(sizeof a / sizeof a[0]) && ok; k++)
    ok = same_array(a[k], b[k], p.n);
  if (!out_of_order(cause))
    ok = ok && stencil_widest(p.gather_width, stencil_blocks(p.n)) >
                   STENCIL_BLOCK;
  else
    ok = ok && p.id[moved + 1] == moved_id;
  particles_free(&p);
  particles_free(&q);
  return ok;
}

int main(void) {
  struct check_tally t = {0, 0};
  const int nblocks = stencil_blocks(SIM_COUNT(CUT_SETUP));
  char name_free[160];
  for (int threads = 2; threads <= 3; threads++) {
    sim_set_threads(threads);
    /* 3 threads, 1-4 blocks: shares of at most two sets of edge blocks;
     * 2 threads: seams at and beside the ends too */
    const int firsts[] = {1, 2, 3, 4, 5, nblocks / 3 + 1, nblocks - threads,
                          0, nblocks - 1, nblocks};
    const int nfirsts = threads == 2 ? 10 : 7;
    char name[160];
    for (int k = 0; k < nfirsts; k++) {
      snprintf(name, sizeof name, "%d threads, thread 0 with %d of %d "
               "blocks: bitwise 1 thread's %d steps", threads, firsts[k],
               nblocks, STEPS);
      check_true(&t, name, same_as_one_thread(threads, firsts[k], 0, 0, STEPS));
    }
    if (threads == 3) {
      snprintf(name, sizeof name, "3 threads, thread 1 with none of the "
               "blocks: bitwise 1 thread's %d steps", STEPS);
      check_true(&t, name, same_as_one_thread(threads, firsts[5], 1, 0, STEPS));
    }
    snprintf(name, sizeof name, "%d threads, a crossing at the boundary of "
             "a cut at %d blocks: bitwise 1 thread's step", threads,
             firsts[5]);
    check_true(&t, name, same_as_one_thread(threads, firsts[5], 0, 1, 1));
  }
  sim_set_threads(2);
  snprintf(name_free, sizeof name_free, "2 threads meeting where they do: "
           "bitwise 1 thread's %d steps", 4 * STEPS);
  check_true(&t, name_free, same_as_one_thread(2, -1, 0, 0, 4 * STEPS));
  for (int threads = 1; threads <= 3; threads++)
    for (int widen = 0; widen <= 1; widen++) {
      char name[160];
      snprintf(name, sizeof name, "%d thread(s), a gather width over a block "
               "(%s): v and u are (6) of the final a and du/dt", threads,
               widen ? "the sweep abandoned" : "the region not tried");
      check_true(&t, name, corrector_of_final_rates(threads, widen));
    }
  const char *const causes[NCAUSES] = {
      "the sweep abandoned for a stencil wider than a block",
      "the region not tried, the last step's stencils that wide",
      "the sweep abandoned for x out of order inside a share",
      "the sweep abandoned for x out of order near the end (2 threads: "
      "side 1's)"};
  for (int threads = 1; threads <= 3; threads++)
    for (int cause = 0; cause < NCAUSES; cause++) {
      char name[160];
      snprintf(name, sizeof name, "%d thread(s), %s: bitwise derivs of the "
               "predicted state", threads, causes[cause]);
      check_true(&t, name, abandoned_step_is_derivs(threads, cause));
    }
  return check_summary(&t, "test_cut");
}
