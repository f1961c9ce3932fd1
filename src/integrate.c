#include "sph/integrate.h"
#include "sph/meeting.h"
#include "sph/parallel.h"
#include "sph/shares.h"

#include "sph/density.h"
#include "sph/derivs.h"
#include "sph/eos.h"
#include "sph/stencil.h"
#include "sph/timestep.h"

#include <math.h>

/* The end-of-step passes go block by block, so that each block is read
 * from memory once (a minimum is the same in any order: bitwise the same
 * on any number of threads). A block is whole stencil blocks, and one
 * block of the ev.txt sums. */
enum { END_BLOCK = DIAG_BLOCK };
typedef char end_block_is_whole_stencil_blocks
    [END_BLOCK % STENCIL_BLOCK == 0 ? 1 : -1];

/* The health of the state of particles [start, end), as derivs found it
 * (start is a multiple of STENCIL_BLOCK). */
static int blocks_state_healthy(const struct particles *p, int start,
                                int end) {
  int healthy = 1;
  for (int b = start / STENCIL_BLOCK; b < stencil_blocks(end); b++)
    healthy = healthy && p->state_healthy[b];
  return healthy;
}

/* The timestep of particles [start, end), from the rates the pair loop
 * recorded per block (start is a multiple of STENCIL_BLOCK). */
static double blocks_timestep(const struct particles *p, int start, int end) {
  struct timestep_rates r = {0.0, 0.0};
  for (int b = start / STENCIL_BLOCK; b < stencil_blocks(end); b++)
    r = timestep_rates_max(r, p->timestep_rates[b]);
  return timestep_of_rates(r);
}

static int end_blocks(int n) { return (n + END_BLOCK - 1) / END_BLOCK; }
static int end_block_stop(int n, int b) {
  return (b + 1) * END_BLOCK < n ? (b + 1) * END_BLOCK : n;
}

double integrate_timestep(const struct params *par,
                          const struct particles *p) {
  const int n = p->n, nblocks = end_blocks(n);
  double dt = HUGE_VAL;
#pragma omp parallel for schedule(static) reduction(min : dt) \
    if (n >= PARALLEL_MIN_PARTICLES)
  for (int b = 0; b < nblocks; b++) {
    const double dt_b = timestep_of_rates(
        timestep_rates_of(p, b * END_BLOCK, end_block_stop(n, b)));
    dt = dt_b < dt ? dt_b : dt;
  }
  return par->ccour * dt;
}

/* Cullen & Dehnen (2010, MNRAS 408, 669, sec. 3) in 1D, where there is no
 * shear and their limiter xi is 1. With D = div v and its change over the
 * step, A = max(-dD/dt, 0), H = the kernel's support radius (their h) and
 * v_sig = cs + max_b |v_ab . r_hat| over approaching neighbours,
 *   alpha_loc = alpha H^2 A / (v_sig^2 + H^2 A),
 * alpha jumps up to alpha_loc, or else decays towards it on the time
 * H / (2 l v_sig), l = avdecay; never below alphamin. v_sig is recovered
 * from the timestep's signal speed of force.c, alpha' cs - beta' v.r_hat. */
static void switch_cd10(const struct params *par, const struct particles *p,
                        double *alpha_out, double dt, int start, int end) {
  const double beta_dt = timestep_signal_beta(par->beta);
  for (int i = start; i < end; i++) {
    if (p->type[i] != PARTICLE_GAS) {
      alpha_out[i] = p->alpha[i];
      continue;
    }
    const double alpha_dt = timestep_signal_alpha(p->alpha[i]);
    const double cs = eos_sound_speed(par, p->rho[i], p->u[i]);
    const double approach = fmax(p->vsig[i] - alpha_dt * cs, 0.0) / beta_dt;
    const double vsig = cs + approach;
    const double support = p->support * p->h[i];
    const double ddivv_dt = (p->divv[i] - p->divv0[i]) / dt;
    const double h2a = support * support * fmax(-ddivv_dt, 0.0);
    const double alpha_loc =
        fmax(par->alpha * h2a / (vsig * vsig + h2a), par->alphamin);
    if (p->alpha[i] < alpha_loc)
      alpha_out[i] = alpha_loc;
    else
      alpha_out[i] = alpha_loc + (p->alpha[i] - alpha_loc) *
                                     exp(-2.0 * par->avdecay * vsig * dt / support);
  }
}

static void swap_arrays(double **a, double **b) {
  double *const t = *a;
  *a = *b;
  *b = t;
}

/* Where the end of the step writes v, u and alpha: beside the predicted
 * ones, which the pair loop of a neighbouring block may still read (the
 * end of the step runs inside the sweep), and which stay whole for the
 * step done again when the sweep is abandoned. end_swap then trades
 * them. u and alpha only where they change. */
struct step_out {
  double *v, *u, *alpha;
};

/* What the leapfrog evolves beside x and v (the adiabatic EOS's u; the
 * mm97 switch's alpha), and whether the end of the step changes alpha
 * (either switch). */
static int evolves_u(const struct params *par) {
  return par->eos == EOS_ADIABATIC;
}
static int evolves_alpha(const struct params *par) {
  return par->avswitch == AVSWITCH_MM97;
}
static int alpha_changes(const struct params *par) {
  return par->avswitch != AVSWITCH_NONE;
}

static struct step_out step_out_of(const struct params *par,
                                   const struct particles *p) {
  const struct step_out out = {
      p->v_new, evolves_u(par) ? p->u_new : p->u,
      alpha_changes(par) ? p->alpha_new : p->alpha};
  return out;
}

static void end_swap(const struct params *par, struct particles *p) {
  swap_arrays(&p->v, &p->v_new);
  if (evolves_u(par))
    swap_arrays(&p->u, &p->u_new);
  if (alpha_changes(par))
    swap_arrays(&p->alpha, &p->alpha_new);
}

/* Writes one element of every 4 KiB of array's [start, end) back, so
 * that each page of it is mapped (and zeroed by the kernel) now. */
static void touch_range(double *array, int start, int end) {
  volatile double *const page = array;
  enum { PER_PAGE = 4096 / sizeof(double) };
  for (int i = start; i < end; i += PER_PAGE)
    page[i] = page[i];
  if (end > start)
    page[end - 1] = page[end - 1];
}

void integrate_touch(const struct params *par, const struct problem *prob,
                     struct particles *p) {
  const int n = p->n;
  const int evolve_u = evolves_u(par);
  const int evolve_alpha = evolves_alpha(par);
  double *const partners[] = {p->a0,    p->dudt0,     p->divv0,   p->v_new,
                              p->u_new, p->alpha_new, p->dalpha0, p->rho_last};
  const int used[] = {1,        1,
                      1,        1,
                      evolve_u, alpha_changes(par),
                      evolve_alpha, density_blockwise(par, prob->periodic)};
  enum { NPARTNERS = sizeof partners / sizeof partners[0] };
#pragma omp parallel if (n >= PARALLEL_MIN_PARTICLES)
  {
    int start, end;
    parallel_share(n, STENCIL_BLOCK, &start, &end);
    for (int k = 0; k < NPARTNERS; k++)
      if (used[k])
        touch_range(partners[k], start, end);
  }
}

/* The rates of the step become a0, dudt0, ...: the arrays trade places
 * instead of being copied, and derivs fills the others anew. (The sort
 * in derivs moves both alike, so a second swap undoes the first.) */
static void swap_rates(struct particles *p, int evolve_alpha) {
  swap_arrays(&p->a, &p->a0);
  swap_arrays(&p->dudt, &p->dudt0);
  swap_arrays(&p->divv, &p->divv0);
  if (evolve_alpha)
    swap_arrays(&p->dalpha, &p->dalpha0);
}

/* The predictor (3), (4) of particles [start, end), for u and alpha as
 * for v, with the rates of the last step (a0, ...: swap_rates is done).
 * u and alpha have loops of their own: with their conditions inside the
 * loop, gcc vectorises it with masked loads and stores (vmaskmovpd),
 * which are slow on AMD's Zen (integrate.c's loops took 15 % of a step on
 * 1 thread at 10^6, their masked moves half of that: perf annotate). */
static void predict_range(struct particles *p, double dt, int evolve_u,
                          int evolve_alpha, int start, int end) {
  double *restrict x = p->x, *restrict v = p->v, *restrict u = p->u;
  double *restrict alpha = p->alpha;
  const double *restrict a = p->a0, *restrict dudt = p->dudt0;
  const double *restrict dalpha = p->dalpha0;
#pragma omp simd
  for (int i = start; i < end; i++) {
    x[i] += dt * v[i] + 0.5 * dt * dt * a[i]; /* (3) */
    v[i] += dt * a[i];                        /* (4) */
  }
  if (evolve_u) {
#pragma omp simd
    for (int i = start; i < end; i++)
      u[i] += dt * dudt[i];
  }
  if (evolve_alpha) {
#pragma omp simd
    for (int i = start; i < end; i++)
      alpha[i] += dt * dalpha[i];
  }
}

/* Where thread t's share of the step's passes starts, in a team of team
 * (by the cut in *cut, shares.h; NULL: the even cut of parallel.h): for
 * what crosses two shares. */
static int share_start(const struct shares *cut, int n, int t, int team) {
  int start, end;
  shares_of(cut, n, t, team, &start, &end);
  return start;
}

/* The predictor of a thread's share of blocks [first, stop) as its sweep
 * needs it: the share's DERIVS_SWEEP_EDGE first and last blocks before
 * the sweep (other shares' density reads them), then each other block
 * just before the density of the block before it (derivs_sweep's ahead),
 * so that the sweep reads x, v and u from cache. The order of x is
 * checked as each block is moved: within it, and with the block before it
 * (and the one after it, if already moved). Blocks [first, next) and
 * [last, stop) are done. */
struct share_predictor {
  struct particles *p;
  double dt;
  int evolve_u, evolve_alpha;
  int first, stop, next, last;
  int disorder;        /* the thread's blocks are out of order */
  int *team_abandoned; /* some thread of the team abandoned its sweep */
};

/* The first particle of block b, or n past the last block. */
static int block_start(const struct particles *p, int b) {
  return b * STENCIL_BLOCK < p->n ? b * STENCIL_BLOCK : p->n;
}

/* Blocks [from, to) of the share, with the order checked within them and
 * with the blocks beside them that are done. */
static void predict_blocks(struct share_predictor *a, int from, int to) {
  struct particles *const p = a->p;
  const int start = block_start(p, from), end = block_start(p, to);
  if (end <= start)
    return;
  predict_range(p, a->dt, a->evolve_u, a->evolve_alpha, start, end);
  const int done_before = from > a->first && from <= a->next;
  const int done_after = to < a->stop && to >= a->last;
  a->disorder |= particles_out_of_order(p, done_before ? start - 1 : start,
                                        done_after ? end + 1 : end);
}

static void predict_edges(struct share_predictor *a) {
  const int edge = DERIVS_SWEEP_EDGE;
  const int head = a->first + edge < a->stop ? a->first + edge : a->stop;
  const int tail = a->stop - edge > head ? a->stop - edge : head;
  predict_blocks(a, a->first, head);
  a->next = head;
  predict_blocks(a, tail, a->stop);
  a->last = tail;
}

/* Blocks up to c (derivs_sweep's ahead): nonzero if x is out of order in
 * the thread's blocks, or another thread has abandoned its sweep. */
static int predict_up_to(void *ctx, int c) {
  struct share_predictor *a = ctx;
  while (a->next <= c && a->next < a->last) {
    predict_blocks(a, a->next, a->next + 1);
    a->next++;
  }
  int team_abandoned;
#pragma omp atomic read
  team_abandoned = *a->team_abandoned;
  return a->disorder || team_abandoned;
}

/* The rest of the share, block by block (when the sweep is abandoned, or
 * when there is none: integrate_predict). */
static void predict_rest(struct share_predictor *a) {
  for (; a->next < a->last; a->next++)
    predict_blocks(a, a->next, a->next + 1);
}

/* Nonzero if a pair of particles across two of the team's shares is out
 * of order. */
static int shares_out_of_order(const struct particles *p,
                               const struct shares *cut, int team) {
  const int n = p->n;
  int disorder = 0;
  for (int t = 1; t < team; t++) {
    const int start = share_start(cut, n, t, team);
    disorder |= start > 0 && start < n && p->x[start] < p->x[start - 1];
  }
  return disorder;
}

/* The predictor over all particles, each thread its share (parallel.h)
 * block by block, with the check of the order of x (particles_sort then
 * need not read x again). Returns 1 if x is in order. */
static int integrate_predict(struct particles *p, double dt, int evolve_u,
                             int evolve_alpha) {
  const int n = p->n;
  int disorder = 0, team = 1;
#pragma omp parallel reduction(| : disorder) if (n >= PARALLEL_MIN_PARTICLES)
  {
    int start, end, first, stop, none = 0;
    parallel_share(n, STENCIL_BLOCK, &start, &end);
    stencil_blocks_of_range(start, end, &first, &stop);
    if (parallel_thread() == 0)
      team = parallel_threads();
    struct share_predictor predictor = {
        .p = p,          .dt = dt,       .evolve_u = evolve_u,
        .evolve_alpha = evolve_alpha,
        .first = first,  .stop = stop,   .next = first,
        .last = stop,    .disorder = 0,  .team_abandoned = &none};
    predict_rest(&predictor);
    disorder |= predictor.disorder;
  }
  return !(disorder || shares_out_of_order(p, NULL, team));
}

/* The corrector (6) of particles [start, end) into out, for u and alpha
 * as for v (in loops of their own, as in predict_range). */
static void integrate_correct(const struct particles *p,
                              struct step_out out, double dt, int evolve_u,
                              int evolve_alpha, int start, int end) {
  const double *restrict v = p->v, *restrict u = p->u;
  const double *restrict alpha = p->alpha;
  double *restrict v_out = out.v, *restrict u_out = out.u;
  double *restrict alpha_out = out.alpha;
  const double *restrict a = p->a, *restrict a0 = p->a0;
  const double *restrict dudt = p->dudt, *restrict dudt0 = p->dudt0;
  const double *restrict dalpha = p->dalpha, *restrict dalpha0 = p->dalpha0;
#pragma omp simd
  for (int i = start; i < end; i++)
    v_out[i] = v[i] + 0.5 * dt * (a[i] - a0[i]); /* (6) */
  if (evolve_u) {
#pragma omp simd
    for (int i = start; i < end; i++)
      u_out[i] = u[i] + 0.5 * dt * (dudt[i] - dudt0[i]);
  }
  if (evolve_alpha) {
#pragma omp simd
    for (int i = start; i < end; i++)
      alpha_out[i] = alpha[i] + 0.5 * dt * (dalpha[i] - dalpha0[i]);
  }
}

/* The end of the step of particles [start, end) within one end block
 * (start a multiple of STENCIL_BLOCK): the cd10 switch (which uses cs of
 * the u that derivs saw, so before u is corrected), the corrector, then
 * the checks of the new state (the next timestep into *dt_min, the health
 * check's fast pass into *healthy) while they are in cache. */
static void finish_range(const struct params *par, struct particles *p,
                         struct step_out out, double dt, int start, int end,
                         double *dt_min, int *healthy) {
  const int evolve_u = evolves_u(par);
  const int evolve_alpha = evolves_alpha(par);
  if (par->avswitch == AVSWITCH_CD10) /* with the cs of the u of derivs */
    switch_cd10(par, p, out.alpha, dt, start, end);
  integrate_correct(p, out, dt, evolve_u, evolve_alpha, start, end);
  const double dt_b = blocks_timestep(p, start, end);
  *dt_min = dt_b < *dt_min ? dt_b : *dt_min;
  *healthy = derivs_step_healthy(par, p, out.u, start, end) &&
             blocks_state_healthy(p, start, end) && *healthy;
}

/* The end of the step of a thread's share [start, end), end block by end
 * block, with the ev.txt sums (diag.h) of each end block wholly in the
 * share into p->block_sums. */
static void finish_share(const struct params *par, struct particles *p,
                         double dt, int start, int end, double *dt_min,
                         int *healthy) {
  const int n = p->n;
  const struct step_out out = step_out_of(par, p);
  for (int from = start; from < end;) {
    const int b = from / END_BLOCK, block_end = end_block_stop(n, b);
    const int to = block_end < end ? block_end : end;
    finish_range(par, p, out, dt, from, to, dt_min, healthy);
    if (from == b * END_BLOCK && to == block_end)
      p->block_sums[b] =
          diag_sums_of_arrays(p->m, out.v, out.u, p->rho, from, to);
    from = to;
  }
}

/* What the end of the step leaves for after the team's region: the
 * blocks of the ev.txt sums that two shares cut are summed, and all
 * blocks' sums are added in order. */
static struct step_checks finish_checks(const struct params *par,
                                        struct particles *p,
                                        const struct shares *cut, int team,
                                        double dt_min, int healthy) {
  const int n = p->n;
  for (int t = 1; t < team; t++) { /* the end blocks cut by two shares */
    const int start = share_start(cut, n, t, team);
    const int b = start / END_BLOCK;
    if (start % END_BLOCK != 0 && start < n)
      p->block_sums[b] = diag_sums_of(p, b * END_BLOCK, end_block_stop(n, b));
  }
  struct diag_sums total = {0.0, 0.0, 0.0, 0.0};
  for (int b = 0; b < end_blocks(n); b++)
    total = diag_sums_add(total, p->block_sums[b]);
  const struct step_checks c = {par->ccour * dt_min, healthy, total};
  return c;
}

/* The end of the step, each thread its share (parallel.h). */
static struct step_checks integrate_finish(const struct params *par,
                                           struct particles *p, double dt) {
  const int n = p->n;
  double dt_min = HUGE_VAL;
  int healthy = 1, team = 1;
#pragma omp parallel reduction(min : dt_min) reduction(&& : healthy) \
    if (n >= PARALLEL_MIN_PARTICLES)
  {
    int start, end;
    parallel_share(n, STENCIL_BLOCK, &start, &end);
    if (parallel_thread() == 0)
      team = parallel_threads();
    finish_share(par, p, dt, start, end, &dt_min, &healthy);
  }
  end_swap(par, p);
  return finish_checks(par, p, NULL, team, dt_min, healthy);
}

/* The end of the step of a thread's share [start, end) as its sweep goes
 * (derivs_sweep's after): each end block, or the part of it in the share, once
 * the pair loop of its last stencil block is done, so that the corrector
 * reads a, v, u and rho from cache. */
struct finish_as_swept {
  const struct params *par;
  struct particles *p;
  double dt;
  int end;  /* the share's end */
  int done; /* the end of the step is done for [start, done) */
  double dt_min;
  int healthy;
};

static void finish_swept(void *ctx, int b) {
  struct finish_as_swept *f = ctx;
  const int n = f->p->n, swept = stencil_block_stop(n, b);
  while (f->done < f->end) {
    const int block_end = end_block_stop(n, f->done / END_BLOCK);
    const int to = block_end < f->end ? block_end : f->end;
    if (to > swept)
      break;
    finish_share(f->par, f->p, f->dt, f->done, to, &f->dt_min, &f->healthy);
    f->done = to;
  }
}

/* The widest stencil of the step's one region: a block's density and
 * pair loop then read only the blocks beside it (the room of a width K
 * is measured to the particles K + 1 away), which are predicted and
 * whose density is done when the sweep comes to it; no pair loop is left
 * out either (derivs_share_end). */
enum { SWEEP_MAX_WIDTH = STENCIL_BLOCK - 1 };

/* A thread's share [start, end) of derivs (5) in the step's one region,
 * with the predictor one block ahead and the end of the step (6) as each
 * block's pair loop is done (the time of the sweep's end into *busy).
 * Returns 0, or 1 if the sweep was abandoned. */
static int sweep_share(const struct params *par, struct particles *p,
                       double dt, enum force_store store,
                       struct share_predictor *predictor, int start, int end,
                       double begun, double *busy, double *dt_min,
                       int *healthy) {
  struct finish_as_swept f = {par, p, dt, end, start, HUGE_VAL, 1};
  const struct derivs_sweep sweep = {.rho_first = p->rho_last,
                                     .max_width = SWEEP_MAX_WIDTH,
                                     .ahead = predict_up_to,
                                     .ahead_ctx = predictor,
                                     .after = finish_swept,
                                     .after_ctx = &f};
  if (derivs_share(par, p, store, &p->shares, &sweep) != 0)
    return 1;
  *busy = parallel_seconds() - begun;
  if (f.done < end)
    finish_share(par, p, dt, f.done, end, &f.dt_min, &f.healthy);
  *dt_min = f.dt_min;
  *healthy = f.healthy;
  return 0;
}

/* The whole step in one parallel region of 3 or more threads, when
 * one_region (below; 1 or 2 threads: step_by_meeting). Each thread
 * predicts the first and last blocks of its share, and after a
 * barrier every thread checks the order of x across all shares (the same
 * answer on all). In order, each goes on with its share of derivs,
 * predicting each other block just before the sweep reads it, and with
 * the end of the step as each block's pair loop is done. A step's threads
 * so meet four times (the start, the barrier after the predictor's edges,
 * one in derivs, the end) instead of seven (three regions and a barrier),
 * and under OMP_WAIT_POLICY=passive each meeting can cost a sleep and a
 * wake-up (perf stat, 10^5 particles on 2 threads, with five meetings:
 * 5.0 context switches per step, against 7.1). The density writes p->rho
 * while the last step's rho, its first guess of (7), is kept in
 * p->rho_last; no stencil is wider than SWEEP_MAX_WIDTH. If x comes out
 * of order, or a stencil must be wider, the sweep is abandoned (the other
 * threads leave theirs at their next block to predict, or finish it: its
 * results are not used): the rest is predicted, p->rho is the last
 * step's again, and 1 is returned (the caller sorts and does derivs
 * again: the same numbers as if the sweep had not begun). Else 0, with
 * *checks filled. The cut is p->shares, rebalanced after the region from
 * the time at which each thread ended its sweep, counted from one clock
 * reading before the region (shares.h; omp_get_wtime is one clock for all
 * threads in libgomp: CLOCK_MONOTONIC). */
static int step_by_shares(const struct params *par, struct particles *p,
                          double dt, enum force_store store,
                          struct step_checks *checks) {
  const int n = p->n;
  const struct shares *const cut = &p->shares; /* not changed in the region */
  double dt_min = HUGE_VAL, busy[SHARES_MAX_THREADS];
  int healthy = 1, team = 1, disorder = 0, in_order = 1, team_abandoned = 0;
  swap_arrays(&p->rho, &p->rho_last);
  const double begun = parallel_seconds();
#pragma omp parallel reduction(min : dt_min) reduction(&& : healthy) \
    if (n >= PARALLEL_MIN_PARTICLES)
  {
    const int thread = parallel_thread(), threads = parallel_threads();
    int start, end;
    shares_of(cut, n, thread, threads, &start, &end);
    int first, stop;
    stencil_blocks_of_range(start, end, &first, &stop);
    struct share_predictor predictor = {
        .p = p,          .dt = dt,       .evolve_u = evolves_u(par),
        .evolve_alpha = evolves_alpha(par),
        .first = first,  .stop = stop,   .next = first,
        .last = stop,    .disorder = 0,  .team_abandoned = &team_abandoned};
    predict_edges(&predictor);
    if (predictor.disorder) {
#pragma omp atomic write
      disorder = 1;
    }
#pragma omp barrier
    /* disorder is only written before the barrier: all threads agree */
    const int ordered = !(disorder || shares_out_of_order(p, cut, threads));
    if (thread == 0) {
      team = threads;
      in_order = ordered;
    }
    double unused;
    if (ordered &&
        sweep_share(par, p, dt, store, &predictor, start, end, begun,
                    thread < SHARES_MAX_THREADS ? &busy[thread] : &unused,
                    &dt_min, &healthy) != 0) {
#pragma omp atomic write
      team_abandoned = 1;
    }
    predict_rest(&predictor); /* none left unless out of order or abandoned */
  }
  if (!in_order || team_abandoned) {
    swap_arrays(&p->rho, &p->rho_last);
    return 1;
  }
  end_swap(par, p);
  *checks = finish_checks(par, p, cut, team, dt_min, healthy);
  shares_update(&p->shares, n, team, busy);
  return 0;
}

/* The predictor of one side of a meeting (meeting.h, derivs_meet): the
 * side takes blocks as its sweep reaches them, and each is predicted once
 * the sweep asks for it, with the order of x checked within it (derivs_meet
 * checks it across blocks). A block is predicted only by the side that
 * took it, and marked in p->predicted. */
struct side_predictor {
  struct particles *p;
  double dt;
  int evolve_u, evolve_alpha;
  struct meeting *meeting;
  int side;
  int disorder; /* x is out of order in a block the side predicted */
  int *team_abandoned;
};

static void predict_side_block(struct side_predictor *a, int b) {
  struct particles *const p = a->p;
  const int start = block_start(p, b), end = block_start(p, b + 1);
  predict_range(p, a->dt, a->evolve_u, a->evolve_alpha, start, end);
  a->disorder |= particles_out_of_order(p, start, end);
  p->predicted[b] = 1;
}

/* derivs_meet's ahead: predicts block c, which the side has taken. */
static int side_ahead(void *ctx, int c) {
  struct side_predictor *a = ctx;
  predict_side_block(a, c);
  int team_abandoned;
#pragma omp atomic read
  team_abandoned = *a->team_abandoned;
  return a->disorder || team_abandoned ? DERIVS_AHEAD_ABANDON
                                       : DERIVS_AHEAD_READY;
}

/* When the side abandoned its sweep (derivs_meet returned 1): it takes
 * all it may of the blocks left, and predicts those it has taken and not
 * yet predicted. (A side whose sweep was not abandoned has predicted all
 * it took, and once all are taken: so every block is predicted, once.) */
static void side_predict_rest(struct side_predictor *a) {
  struct meeting *const m = a->meeting;
  (void)meeting_take(m, a->side, m->nblocks);
  for (int b = 0; b < m->nblocks; b++)
    if (meeting_has(m, a->side, b) && !a->p->predicted[b])
      predict_side_block(a, b);
}

/* The end of the step of each end block once the pair loops of all its
 * stencil blocks are done, by whichever side does the last of them
 * (derivs_meet's after): a count per end block, set before the region. */
struct finish_counted {
  const struct params *par;
  struct particles *p;
  double dt;
  double dt_min;
  int healthy;
};

static void finish_when_done(void *ctx, int b) {
  struct finish_counted *f = ctx;
  const int e = b * STENCIL_BLOCK / END_BLOCK;
  int left;
#pragma omp flush /* this block's a, du/dt, ... before the count */
#pragma omp atomic capture
  left = --f->p->pair_loops_left[e];
  if (left != 0)
    return;
#pragma omp flush /* and the other thread's, if it did some of them */
  finish_share(f->par, f->p, f->dt, e * END_BLOCK,
               end_block_stop(f->p->n, e), &f->dt_min, &f->healthy);
}

/* Before the region: no block predicted, every end block's pair loops to
 * do. */
static void meeting_marks_reset(struct particles *p) {
  const int nblocks = stencil_blocks(p->n);
  for (int b = 0; b < nblocks; b++)
    p->predicted[b] = 0;
  for (int e = 0; e < end_blocks(p->n); e++) {
    const int last = stencil_blocks(end_block_stop(p->n, e));
    p->pair_loops_left[e] = last - e * (END_BLOCK / STENCIL_BLOCK);
  }
}

/* The cut at which a pair (or one thread) met, kept in p->shares (and
 * held there, for tests). */
static struct shares met_at(const struct shares *kept, int nblocks,
                            int team, int seam) {
  struct shares s = *kept;
  s.team = team;
  s.nblocks = nblocks;
  s.cut[0] = 0;
  s.cut[1] = team == 2 ? seam : nblocks;
  s.cut[team] = nblocks;
  return s;
}

/* The seam held in p->shares for a pair (tests), or -1. */
static int held_seam(const struct shares *s, int nblocks) {
  return s->held && s->team == 2 && s->nblocks == nblocks ? s->cut[1] : -1;
}

/* The whole step in one parallel region of one or two threads, which
 * sweep towards each other (derivs_meet), taking blocks as they go
 * (meeting.h): the faster takes more of them in the step itself, and
 * they meet at whatever block their speeds bring them to, where the last
 * to arrive does the blocks at the seam. A step's threads so meet twice:
 * at the region's start and end. The predictor runs one block ahead of
 * the density, and the end of the step on each end block once all its
 * pair loops are done. The density writes p->rho while the last step's
 * rho, its first guess of (7), is kept in p->rho_last; no stencil is
 * wider than SWEEP_MAX_WIDTH.
 * If x comes out of order, or a stencil must be wider, the sweep is
 * abandoned: the rest is predicted, p->rho is the last step's again, and
 * 1 is returned (the caller sorts and does derivs again: the same numbers
 * as if the sweep had not begun). Else 0, with *checks filled, and the
 * seam in p->shares. */
static int step_by_meeting(const struct params *par, struct particles *p,
                           double dt, enum force_store store,
                           struct step_checks *checks) {
  const int n = p->n, nblocks = stencil_blocks(n);
  struct meeting meeting;
  meeting_start(&meeting, nblocks, held_seam(&p->shares, nblocks));
  meeting_marks_reset(p);
  double dt_min = HUGE_VAL;
  int healthy = 1, team = 1, team_abandoned = 0, seam = nblocks;
  swap_arrays(&p->rho, &p->rho_last);
#pragma omp parallel reduction(min : dt_min) reduction(&& : healthy) \
    if (n >= PARALLEL_MIN_PARTICLES)
  {
    struct side_predictor predictor = {
        .p = p,
        .dt = dt,
        .evolve_u = evolves_u(par),
        .evolve_alpha = evolves_alpha(par),
        .meeting = &meeting,
        .side = parallel_thread(),
        .disorder = 0,
        .team_abandoned = &team_abandoned};
    struct finish_counted f = {par, p, dt, HUGE_VAL, 1};
    const struct derivs_sweep sweep = {.rho_first = p->rho_last,
                                       .max_width = SWEEP_MAX_WIDTH,
                                       .ahead = side_ahead,
                                       .ahead_ctx = &predictor,
                                       .after = finish_when_done,
                                       .after_ctx = &f,
                                       .abandoned = &team_abandoned};
    if (derivs_meet(par, p, store, &sweep, &meeting, predictor.side)) {
      side_predict_rest(&predictor);
    } else {
      dt_min = f.dt_min;
      healthy = f.healthy;
      if (predictor.side == 0) {
        team = parallel_threads();
        seam = meeting_seam(&meeting);
      }
    }
  }
  if (team_abandoned) {
    swap_arrays(&p->rho, &p->rho_last);
    return 1;
  }
  end_swap(par, p);
  p->shares = met_at(&p->shares, nblocks, team, seam);
  *checks = finish_checks(par, p, NULL, 1, dt_min, healthy);
  return 0;
}

/* Whether the step is to try the one region: derivs_prepare_shares, and
 * the last step's stencils (each block's first guess) no wider than the
 * region's. A region abandoned for a wide stencil does the step twice:
 * while a stencil stays wide (a cluster of particles with fixed h), the
 * step goes the other way at once, with the same numbers. */
static int one_region(const struct params *par, const struct problem *prob,
                      struct particles *p, enum force_store store) {
  return derivs_prepare_shares(par, prob, p, store) &&
         stencil_widest(p->gather_width, stencil_blocks(p->n)) <=
             SWEEP_MAX_WIDTH;
}

int integrate_step_checked(const struct params *par,
                           const struct problem *prob, struct particles *p,
                           double dt, enum force_store store,
                           struct step_checks *checks) {
  const int evolve_u = evolves_u(par);
  const int evolve_alpha = evolves_alpha(par);
  swap_rates(p, evolve_alpha); /* the predictor's rates are now a0, ... */
  if (one_region(par, prob, p, store)) {
    const int pair =
        p->n < PARALLEL_MIN_PARTICLES || parallel_most_threads() <= 2;
    if ((pair ? step_by_meeting : step_by_shares)(par, p, dt, store,
                                                  checks) == 0)
      return 0;
    p->x_in_order = 0; /* predicted, and to be sorted by derivs */
  } else {
    p->x_in_order = integrate_predict(p, dt, evolve_u, evolve_alpha);
  }
  if (derivs(par, prob, p, store) != 0) { /* (5); it may reorder them */
    swap_rates(p, evolve_alpha); /* a crash file shows the last rates */
    return -1;
  }
  *checks = integrate_finish(par, p, dt);
  return 0;
}

int integrate_step(const struct params *par, const struct problem *prob,
                   struct particles *p, double dt) {
  struct step_checks checks;
  return integrate_step_checked(par, prob, p, dt, FORCE_STORE_ALL, &checks);
}
