/* The stencil widths the density keeps (p->gather_width, the pair loop's
 * input): each block's is the smallest that covers it for the h kept,
 * as stencil_half_width finds it from scratch (with an h kept below about
 * 2^-1022, one that covers it: density.c).
 *
 * - A Sod tube, step by step (widths narrow and widen where the shock
 *   compresses the particles).
 * - Three lattices made so that the h kept and the trial h of the last h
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
 *     4.
 *   - Cubic, spacing 5 2^-1027 (a subnormal), trial 1/h = DBL_MAX: 1 over
 *     it is 2^-1024 and 1 over that overflows, so the h kept has 1/h =
 *     inf. q at |k| = 3 is 1.875 for the trial h (width 3 covers it: q at
 *     4 is 2.5) and inf for the h kept, whose smallest width is 0. Far
 *     outside any run, but it is where the two roundings of 1/(1/x) stop
 *     being small: the kept width must still cover the h kept, and be no
 *     wider than the trial h's.
 * Each density starts from first widths 0, the trial h's (its first check
 * passes at once, and that check's q is then what the kept width has to
 * go on), the kept one, and 9. */
#include "sph/density.h"
#include "sph/integrate.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <float.h>
#include <math.h>

/* The smallest width that covers block b for the h kept, from scratch. */
static int smallest_width(const struct particles *p, int b) {
  const int start = b * STENCIL_BLOCK, end = stencil_block_stop(p->n, b);
  return stencil_half_width(p->x, p->n, start, end, p->hinv + start,
                            p->support, 0);
}

/* 1 if every block's kept width is in [the smallest that covers it,
 * widest]. */
static int widths_cover(const struct particles *p, int widest) {
  for (int b = 0; b < stencil_blocks(p->n); b++) {
    const int smallest = smallest_width(p, b);
    if (p->gather_width[b] < smallest || p->gather_width[b] > widest) {
      printf("  block %d: kept width %d, smallest covering %d, widest %d\n",
             b, p->gather_width[b], smallest, widest);
      return 0;
    }
  }
  return 1;
}

/* 1 if every block's kept width is the smallest that covers it. */
static int widths_smallest(const struct particles *p) {
  for (int b = 0; b < stencil_blocks(p->n); b++) {
    const int smallest = smallest_width(p, b);
    if (p->gather_width[b] != smallest) {
      printf("  block %d: kept width %d, smallest covering %d\n", b,
             p->gather_width[b], smallest);
      return 0;
    }
  }
  return 1;
}

/* What a straddle asks of the kept widths. */
enum kept_rule {
  KEPT_SMALLEST, /* the smallest covering width, kept_width in block 1 */
  KEPT_COVERS    /* a covering width no wider than the trial h's */
};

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
 * room hinv at the offset of the premise lies on the two sides of the
 * support for the trial h and the h kept, then the kept widths. */
static void straddle(struct check_tally *t, const char *kernel,
                     double spacing, double hinv_trial, double room,
                     int trial_width, int kept_width, enum kept_rule rule) {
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
           "%s, trial 1/h %a: premise, q = %g (1/h) below the support for "
           "one of the trial h and the h kept and not the other",
           kernel, hinv_trial, room);
  check_true(t, name,
             (room * hinv_trial < p.support) != (room * hinv_kept < p.support));
  const int first_widths[] = {0, trial_width, kept_width, 9};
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
    if (density_compute(&par, 0, &p) != 0)
      exit(2);
    ok &= p.hinv[p.n / 2] == hinv_kept &&
          (rule == KEPT_SMALLEST
               ? widths_smallest(&p) && p.gather_width[1] == kept_width
               : widths_cover(&p, trial_width));
  }
  if (rule == KEPT_SMALLEST)
    snprintf(name, sizeof name,
             "%s, trial 1/h %a: the kept width is the h kept's smallest, %d, "
             "from first widths 0, %d, %d, 9",
             kernel, hinv_trial, kept_width, trial_width, kept_width);
  else
    snprintf(name, sizeof name,
             "%s, trial 1/h %a: the kept width covers the h kept (smallest "
             "%d) and is at most the trial h's, %d, from first widths 0, %d, "
             "%d, 9",
             kernel, hinv_trial, kept_width, trial_width, trial_width,
             kept_width);
  check_true(t, name, ok);
  particles_free(&p);
}

int main(void) {
  struct check_tally t = {0, 0};
  sod_steps(&t);
  straddle(&t, "cubic", 1.25, nextafter(0.4, 0.0), 5.0, 4, 3, KEPT_SMALLEST);
  straddle(&t, "quintic", 3.25, nextafter(3.0 / 13.0, 0.0), 13.0, 3, 4,
           KEPT_SMALLEST);
  const double tiny = 5.0 * 0x1p-1027;
  straddle(&t, "cubic", tiny, DBL_MAX, 3.0 * tiny, 3, 0, KEPT_COVERS);
  return check_summary(&t, "test_widths");
}
