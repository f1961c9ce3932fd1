/* The predictor's check of the order of x (integrate.c: block by block,
 * then across the blocks' edges) and the sort it lets particles_sort
 * skip: a particle pushed past its right-hand neighbour, inside a block,
 * across a block boundary, across a chunk boundary of the sort's own scan
 * and where the threads' static shares of the blocks meet, must come out
 * of the step sorted, with the same set of particles, on 1, 2 and 3
 * threads; a step with nothing crossing leaves them in their order. Both
 * density paths are checked (blockwise, and grad-h). particles_sort's own
 * scan (used when the predictor did not check, as with periodic ghosts)
 * must find a swapped pair at a boundary of its chunks too. */
#include "sph/integrate.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <stdio.h>

enum { CHUNK = PARTICLES_ORDER_CHUNK };

static int x_sorted(const struct particles *p) {
  for (int i = 1; i < p->n; i++)
    if (p->x[i] < p->x[i - 1])
      return 0;
  return 1;
}

/* Particle `left` is given the velocity that takes it 1.5 gaps to the
 * right in one step of dt: past particle left + 1, short of left + 2. */
/* The test's set-up: 18750 particles, so that the parallel regions run. */
#define ORDER_SETUP                                                        \
  "problem=shocktube", "xmin=-0.5", "xmax=0.5", "dxleft=3e-5",             \
      "nmax=20000", "eos=adiabatic", "nbound=6"

/* The two ways integrate.c runs a step, as the set-up's last word. */
static char *const PATHS[] = {"gradh=0", "gradh=1"};
static const char *const PATH_NAMES[] = {"blockwise density",
                                         "grad-h density"};
enum { NPATHS = sizeof PATHS / sizeof PATHS[0] };

static int step_with_crossing(char *path, int left, int *moved_id) {
  struct params par;
  struct particles p;
  const struct problem *prob = SIM_START(&par, &p, ORDER_SETUP, path);
  const double dt = 1e-9;
  int ok = 1;
  if (left >= 0) {
    const double gap = p.x[left + 1] - p.x[left];
    p.v[left] = 1.5 * gap / dt;
    *moved_id = p.id[left];
  }
  long id_sum = 0, id_sum_after = 0;
  for (int i = 0; i < p.n; i++)
    id_sum += p.id[i];
  if (integrate_step(&par, prob, &p, dt) != 0)
    ok = 0;
  for (int i = 0; i < p.n; i++)
    id_sum_after += p.id[i];
  ok = ok && x_sorted(&p) && id_sum == id_sum_after;
  if (left >= 0) /* the moved particle is now one place to the right */
    ok = ok && p.id[left + 1] == *moved_id;
  else /* nothing crossed: every particle kept its place */
    for (int i = 0; i < p.n && ok; i++)
      ok = p.id[i] == i;
  particles_free(&p);
  return ok;
}

/* Particles `left` and `left` + 1 trade places, then particles_sort with
 * no word from the predictor: sorted again, and one particle moved. */
static int sort_finds_swap(int left) {
  struct params par;
  struct particles p;
  SIM_START(&par, &p, ORDER_SETUP);
  const double x = p.x[left];
  p.x[left] = p.x[left + 1];
  p.x[left + 1] = x;
  p.x_in_order = 0;
  const int moved = particles_sort(&p);
  const int ok = moved == 1 && x_sorted(&p);
  particles_free(&p);
  return ok;
}

/* The first particle of thread t's share of n particles in a team of
 * threads, under OpenMP's schedule(static) over the blocks: the blocks cut
 * into contiguous runs, the first (blocks % threads) runs one longer. */
static int share_start(int n, int t, int threads) {
  const int blocks = stencil_blocks(n), base = blocks / threads;
  const int extra = blocks % threads;
  return (t * base + (t < extra ? t : extra)) * STENCIL_BLOCK;
}

/* The crossings on a team of `threads`: inside the first block, at the
 * first block boundary, at the sort's chunk boundaries, and at the start
 * of every other thread's share. */
static void crossings_on(struct check_tally *t, int path, int threads,
                         int n) {
  char name[160];
  int id = -1;
  char *const word = PATHS[path];
  sim_set_threads(threads);
  snprintf(name, sizeof name, "%s, %d thread(s): a step with no crossing "
           "keeps every particle's place", PATH_NAMES[path], threads);
  check_true(t, name, step_with_crossing(word, -1, &id));
  const int cases[] = {100, STENCIL_BLOCK - 1, CHUNK - 1, 2 * CHUNK - 1};
  const char *what[] = {"inside the first block", "at the first block boundary",
                        "at the first chunk boundary",
                        "at the second chunk boundary"};
  for (int k = 0; k < 4; k++) {
    snprintf(name, sizeof name, "%s, %d thread(s): a crossing %s is sorted",
             PATH_NAMES[path], threads, what[k]);
    check_true(t, name, step_with_crossing(word, cases[k], &id));
  }
  for (int s = 1; s < threads; s++) {
    const int start = share_start(n, s, threads);
    snprintf(name, sizeof name, "%s, %d thread(s): a crossing into share "
             "%d (at %d) is sorted", PATH_NAMES[path], threads, s, start);
    check_true(t, name, step_with_crossing(word, start - 1, &id));
  }
}

int main(void) {
  struct check_tally t = {0, 0};
  const int n = SIM_COUNT(ORDER_SETUP);
  for (int path = 0; path < NPATHS; path++)
    for (int threads = 1; threads <= 3; threads++)
      crossings_on(&t, path, threads, n);
  check_true(&t, "the sort's scan finds a swap at its chunk boundary",
             sort_finds_swap(CHUNK - 1));
  check_true(&t, "the sort's scan finds a swap inside a chunk",
             sort_finds_swap(CHUNK + 7));
  return check_summary(&t, "test_order");
}
