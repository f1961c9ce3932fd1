/* The stencil widths the density keeps (p->gather_width, the pair loop's
 * input): each block's is the smallest that covers it for the h kept,
 * as stencil_half_width finds it from scratch.
 *
 * - A Sod tube, step by step (widths narrow and widen where the shock
 *   compresses the particles).
 * - Two lattices made so that the h kept and the trial h of the last h
 *   iteration of (7) fall on the two sides of the support at one offset:
 *   the h kept is 1 / (the trial 1/h), and 1 over that is not always the
 *   trial 1/h again. With one h iteration, hfac = 1 and m = 1 the trial
 *   1/h is rho (the first guess of (7)), set here.
 *   - Cubic (support 2), spacing 1.25, trial 1/h = 0.4 less an ulp: q at
 *     |k| = 4 is 5 (1/h), 2 less an ulp for the trial h and 2 for the h
 *     kept. Width 4 covers the trial h (q at 5 is 2.5), width 3 covers
 *     the h kept too: kept width 3.
 *   - Quintic (support 3), spacing 3.25, trial 1/h = 3/13 less an ulp: q
 *     at |k| = 4 is 13 (1/h), 3 for the trial h and 3 less an ulp for the
 *     h kept. Width 3 covers the trial h but not the h kept: kept width
 *     4. */
#include "sph/density.h"
#include "sph/integrate.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <float.h>
#include <math.h>

/* 1 if every block's kept width is the smallest that covers it. */
static int widths_smallest(const struct particles *p) {
  for (int b = 0; b < stencil_blocks(p->n); b++) {
    const int start = b * STENCIL_BLOCK, end = stencil_block_stop(p->n, b);
    const int smallest = stencil_half_width(p->x, p->n, start, end,
                                            p->hinv + start, p->support, 0);
    if (p->gather_width[b] != smallest) {
      printf("  block %d: kept width %d, smallest covering %d\n", b,
             p->gather_width[b], smallest);
      return 0;
    }
  }
  return 1;
}

static void sod_steps(struct check_tally *t) {
  struct params par;
  struct particles p;
  const struct problem *prob =
      SIM_START(&par, &p, "problem=shocktube", "dxleft=0.0005", "nmax=2000",
                "xmin=-0.5", "xmax=0.5", "eos=adiabatic", "alpha=1",
                "beta=2", "varh=1", "nh_iter=3");
  int ok = widths_smallest(&p);
  for (int step = 0; step < 200 && ok; step++) {
    if (integrate_step(&par, prob, &p, integrate_timestep(&par, &p)) != 0)
      exit(2);
    ok = widths_smallest(&p);
  }
  check_true(t, "Sod, 200 steps: every block's kept width the smallest", ok);
  particles_free(&p);
}

/* The lattice x_i = spacing i, m = 1, trial 1/h = hinv_trial; the density
 * from each first width (the widths' starting guesses). Checks that q =
 * room hinv at the offset of the premise lies on the stated sides of the
 * support for the trial h and the h kept, then the kept widths. */
static void straddle(struct check_tally *t, const char *kernel,
                     double spacing, double hinv_trial, double room,
                     int kept_width) {
  struct params par;
  struct particles p;
  char kernel_word[64], name[160];
  snprintf(kernel_word, sizeof kernel_word, "kernel=%s", kernel);
  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.001", "nmax=1000",
            "xmin=-0.5", "xmax=0.5", "nbound=0", "varh=1", "hfac=1",
            kernel_word);
  par.nh_iter = 1; /* the parameter file asks for 3 or more (step 10); the
                    * last iteration's code is the same for any number */
  const double hinv_kept = 1.0 / (1.0 / hinv_trial);
  snprintf(name, sizeof name,
           "%s: premise, q = %g (1/h) below the support for one of the trial "
           "h and the h kept and not the other",
           kernel, room);
  check_true(t, name,
             (room * hinv_trial < p.support) != (room * hinv_kept < p.support));
  /* kept_width - 1 and kept_width: the last check of the trial h passes
   * at once, and its q is all the kept width has to go on */
  const int first_widths[] = {0, kept_width - 1, kept_width, 9};
  int ok = 1;
  for (int g = 0; g < 4; g++) {
    for (int i = 0; i < p.n; i++) {
      p.x[i] = spacing * i;
      p.m[i] = 1.0;
      p.rho[i] = hinv_trial; /* the first guess of (7): 1/h = rho/(hfac m) */
      p.type[i] = PARTICLE_GAS;
    }
    p.nghost = 0;
    for (int b = 0; b < stencil_blocks(p.n); b++)
      p.gather_width[b] = first_widths[g];
    if (density_compute(&par, 0, &p, NULL) != 0)
      exit(2);
    ok &= p.hinv[p.n / 2] == hinv_kept && widths_smallest(&p) &&
          p.gather_width[1] == kept_width;
  }
  snprintf(name, sizeof name,
           "%s: the kept width is the h kept's smallest, %d, from first "
           "widths 0, %d, %d, 9",
           kernel, kept_width, kept_width - 1, kept_width);
  check_true(t, name, ok);
  particles_free(&p);
}

int main(void) {
  struct check_tally t = {0, 0};
  sod_steps(&t);
  straddle(&t, "cubic", 1.25, nextafter(0.4, 0.0), 5.0, 3);
  straddle(&t, "quintic", 3.25, nextafter(3.0 / 13.0, 0.0), 13.0, 4);
  return check_summary(&t, "test_widths");
}
