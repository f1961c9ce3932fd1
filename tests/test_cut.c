/* A step's results do not depend on how its one parallel region cuts the
 * particles among the threads (p->shares, shares.h, which moves with the
 * threads' speeds): steps of Sod under cuts skewed towards either end
 * give, bit for bit, the state and the checks (timestep, health, ev.txt
 * sums) of the same steps under the even cut, on 2 and 3 threads. */
#include "sph/integrate.h"
#include "sph/parallel.h"
#include "sph/shares.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <stdio.h>
#include <string.h>

#define CUT_SETUP                                                          \
  "problem=shocktube", "xmin=-0.5", "xmax=0.5", "dxleft=3e-5",             \
      "nmax=20000", "eos=adiabatic", "nbound=6", "avswitch=mm97"

enum { STEPS = 5 };

static void set_threads(int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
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

/* STEPS steps with the cut held at first_share blocks for thread 0 (and
 * the rest even), or even when first_share is 0; the checks of the last. */
static void run(struct particles *p, struct step_checks *last, int threads,
                int first_share) {
  struct params par;
  const struct problem *prob = SIM_START(&par, p, CUT_SETUP);
  for (int k = 0; k < STEPS; k++) {
    shares_reset(&p->shares, p->n, threads);
    if (first_share > 0) {
      p->shares.cut[1] = first_share;
      for (int t = 2; t < threads; t++) /* the rest cut evenly */
        p->shares.cut[t] =
            first_share + (p->shares.nblocks - first_share) * (t - 1) /
                              (threads - 1);
    }
    if (integrate_step_checked(&par, prob, p, 2e-6, FORCE_STORE_ALL,
                               last) != 0)
      fprintf(stderr, "test_cut: a step failed\n");
  }
}

static int same_as_even(int threads, int first_share) {
  struct particles even, skewed;
  struct step_checks c_even, c_skewed;
  run(&even, &c_even, threads, 0);
  run(&skewed, &c_skewed, threads, first_share);
  const int n = even.n;
  int ok = skewed.n == n && same_checks(&c_even, &c_skewed);
  const double *const a[] = {even.x, even.v, even.u, even.rho, even.h,
                             even.a, even.dudt, even.alpha, even.dalpha,
                             even.divv, even.vsig};
  const double *const b[] = {skewed.x, skewed.v, skewed.u, skewed.rho,
                             skewed.h, skewed.a, skewed.dudt, skewed.alpha,
                             skewed.dalpha, skewed.divv, skewed.vsig};
  for (int k = 0; k < (int)(sizeof a / sizeof a[0]) && ok; k++)
    ok = same_array(a[k], b[k], n);
  particles_free(&even);
  particles_free(&skewed);
  return ok;
}

int main(void) {
  struct check_tally t = {0, 0};
  const int nblocks = stencil_blocks(18749);
  for (int threads = 2; threads <= 3; threads++) {
    set_threads(threads);
    const int firsts[] = {1, 5, nblocks / 3 + 1, nblocks - threads};
    for (int k = 0; k < 4; k++) {
      char name[128];
      snprintf(name, sizeof name, "%d threads, thread 0 with %d of %d "
               "blocks: bitwise the even cut's %d steps", threads,
               firsts[k], nblocks, STEPS);
      check_true(&t, name, same_as_even(threads, firsts[k]));
    }
  }
  return check_summary(&t, "test_cut");
}
