/* derivs_meet (derivs.h) on its own, with the test's own predictor (which
 * moves nothing) and end of step (which counts), on 1, 2, 3, 17, 79 and
 * 300 blocks (the last one partial), with every seam held from 0 to all
 * the blocks and with the free meeting, on 2 threads; and on 1 thread
 * given a held seam (which it must ignore). Each block must be predicted
 * once, by the side that has it, before the density of it or of a block
 * beside it; each block's pair loop done once, after the densities of it
 * and of the blocks beside it; and rho, h, a and du/dt must come out bit
 * for bit those of derivs from the same first guess of rho. */
#include "sph/derivs.h"
#include "sph/meeting.h"
#include "sph/parallel.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MEET_SETUP                                                         \
  "problem=shocktube", "xmin=-0.5", "xmax=0.5", "dxleft=6e-6",             \
      "nmax=100000", "eos=adiabatic", "nbound=6"

/* What the callbacks saw, per block, and how often a rule was broken. */
struct tally {
  const struct particles *p;
  struct meeting *m;
  int *predicted, *pair_loops;
  int broken;
};

/* Whether the density of block b is done (it writes rho, zeroed before). */
static int density_done(const struct particles *p, int b) {
  return p->rho[b * STENCIL_BLOCK] != 0.0;
}

static void count(int *counter) {
#pragma omp atomic update
  (*counter)++;
}

static int tally_ahead(void *ctx, int c) {
  struct tally *t = ctx;
  const int nblocks = stencil_blocks(t->p->n);
  int broken = !meeting_has(t->m, parallel_thread(), c);
  for (int b = c - 1; b <= c + 1; b++)
    broken |= b >= 0 && b < nblocks && density_done(t->p, b);
  count(&t->predicted[c]);
  if (broken)
    count(&t->broken);
  return DERIVS_AHEAD_READY;
}

static void tally_after(void *ctx, int b) {
  struct tally *t = ctx;
  const int nblocks = stencil_blocks(t->p->n);
  int broken = 0;
  for (int c = b - 1; c <= b + 1; c++)
    broken |= c >= 0 && c < nblocks && !density_done(t->p, c);
  count(&t->pair_loops[b]);
  if (broken)
    count(&t->broken);
}

/* derivs' results for the first n particles, from the first guess
 * rho_first (which becomes p->rho's). */
struct reference {
  double *rho_first, *rho, *h, *a, *dudt;
};

static void copy(double *to, const double *from, int n) {
  memcpy(to, from, (size_t)n * sizeof *to);
}

static int same(const double *a, const double *b, int n) {
  return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

/* One meeting on `threads` threads with the seam held at seam (< 0:
 * free): 1 if every rule held and the results are derivs'. */
static int meeting_ok(const struct params *par, struct particles *p,
                      const struct reference *ref, int threads, int seam) {
  const int n = p->n, nblocks = stencil_blocks(n);
  int *marks = calloc(2 * (size_t)nblocks + 1, sizeof *marks);
  if (marks == NULL)
    return 0;
  struct meeting m;
  meeting_start(&m, nblocks, seam);
  struct tally t = {p, &m, marks, marks + nblocks, 0};
  memset(p->rho, 0, (size_t)n * sizeof *p->rho);
  int abandoned = 0, returned = 0, team = 0;
#pragma omp parallel num_threads(threads) reduction(| : returned)
  {
    const struct derivs_sweep sweep = {.rho_first = ref->rho_first,
                                       .max_width = STENCIL_BLOCK - 1,
                                       .ahead = tally_ahead,
                                       .ahead_ctx = &t,
                                       .after = tally_after,
                                       .after_ctx = &t,
                                       .abandoned = &abandoned};
#pragma omp single nowait
    team = parallel_threads();
    returned |= derivs_meet(par, p, FORCE_STORE_ALL, &sweep, &m,
                            parallel_thread());
  }
  int ok = team == threads && !abandoned && !returned && t.broken == 0 &&
           m.taken[0] + m.taken[1] == nblocks;
  if (seam >= 0 && threads == 2)
    ok = ok && meeting_seam(&m) == seam;
  for (int b = 0; b < nblocks && ok; b++)
    ok = t.predicted[b] == 1 && t.pair_loops[b] == 1;
  ok = ok && same(p->rho, ref->rho, n) && same(p->h, ref->h, n) &&
       same(p->a, ref->a, n) && same(p->dudt, ref->dudt, n);
  free(marks);
  return ok;
}

static void blocks_of(struct check_tally *tally, struct particles *p,
                      const struct params *par, const struct problem *prob,
                      struct reference *ref, int nblocks) {
  const int n = nblocks == 1 ? 200 : nblocks * STENCIL_BLOCK - 37;
  p->n = n;
  copy(ref->rho_first, p->rho, n);
  if (derivs(par, prob, p, FORCE_STORE_ALL) != 0 ||
      !derivs_prepare_shares(par, prob, p, FORCE_STORE_ALL)) {
    check_true(tally, "derivs of the set-up", 0);
    return;
  }
  copy(ref->rho, p->rho, n);
  copy(ref->h, p->h, n);
  copy(ref->a, p->a, n);
  copy(ref->dudt, p->dudt, n);
  int ok = meeting_ok(par, p, ref, 2, -1), seams = 0;
  for (int seam = 0; seam <= nblocks && ok; seam++, seams++)
    ok = meeting_ok(par, p, ref, 2, seam);
  ok = ok && meeting_ok(par, p, ref, 1, nblocks / 2);
  char name[200];
  snprintf(name, sizeof name, "%d blocks (%d particles): the free meeting, "
           "%d held seams, and 1 thread: each block predicted once, first; "
           "each pair loop once, last; derivs' rho, h, a, du/dt",
           nblocks, n, seams);
  check_true(tally, name, ok);
  copy(p->rho, ref->rho_first, n); /* the next size's first guess */
}

int main(void) {
  struct check_tally tally = {0, 0};
  struct params par;
  struct particles p;
  const struct problem *prob = SIM_START(&par, &p, MEET_SETUP);
  const int all = p.n;
  struct reference ref;
  double *arrays = malloc(5 * (size_t)all * sizeof *arrays);
  if (arrays == NULL)
    return 2;
  ref.rho_first = arrays;
  ref.rho = arrays + all;
  ref.h = arrays + 2 * all;
  ref.a = arrays + 3 * all;
  ref.dudt = arrays + 4 * all;
  const int sizes[] = {1, 2, 3, 17, 79, 300};
  for (int k = 0; k < (int)(sizeof sizes / sizeof sizes[0]); k++) {
    if (sizes[k] * STENCIL_BLOCK > all) {
      check_true(&tally, "the set-up has enough particles", 0);
      continue;
    }
    blocks_of(&tally, &p, &par, prob, &ref, sizes[k]);
  }
  free(arrays);
  particles_free(&p);
  return check_summary(&tally, "test_meet_sweep");
}
