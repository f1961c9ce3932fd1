/* One side of `make ab` (scripts/perf/ab.sh): the Sod set-up, some steps, and
 * one timed step. ab.sh builds it with each revision's own library and
 * prefixes every symbol of that side (A_, B_), so that two revisions run
 * in one process, their steps alternating. */
#include "sph/derivs.h"
#include "sph/integrate.h"
#include "sph/params.h"
#include "sph/particles.h"
#include "sph/problems.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

struct ab_side {
  struct params par;
  struct particles p;
  const struct problem *prob;
};

/* Exits saying what failed (the library's own message comes first). */
static void ab_fail(const char *what) {
  fprintf(stderr, "ab: %s failed (see the message above)\n", what);
  exit(4);
}

static double ab_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

enum { AB_MAX_WORDS = 32 };

/* runs/sod.in with dxleft and nmax, then the nextra words (key=value, as
 * on sph1d's command line: the option sets of make bench), set up, then
 * steps steps of the timestep the run would take. Exits on failure. */
void *ab_setup(const char *sod, const char *dxleft, const char *nmax,
               int steps, int nextra, char **extra) {
  struct ab_side *s = calloc(1, sizeof *s);
  char dx_word[80], nmax_word[80];
  snprintf(dx_word, sizeof dx_word, "dxleft=%s", dxleft);
  snprintf(nmax_word, sizeof nmax_word, "nmax=%s", nmax);
  char *words[AB_MAX_WORDS + 2] = {dx_word, nmax_word};
  if (nextra > AB_MAX_WORDS)
    ab_fail("more than 32 words of AB_WORDS: the parameters");
  for (int k = 0; k < nextra; k++)
    words[2 + k] = extra[k];
  if (!s || params_load(&s->par, sod, 2 + nextra, words) != 0)
    ab_fail("the parameters");
  s->prob = problems_get(s->par.problem);
  if (particles_alloc(&s->p, s->par.nmax) != 0 ||
      s->prob->setup(&s->par, &s->p) < 0 ||
      derivs(&s->par, s->prob, &s->p, FORCE_STORE_ALL) != 0)
    ab_fail("the set-up");
  for (int k = 0; k < steps; k++)
    if (integrate_step(&s->par, s->prob, &s->p,
                       integrate_timestep(&s->par, &s->p)) != 0)
      ab_fail("a set-up step");
  return s;
}

/* Seconds for one whole step (predictor, density, pair loop, corrector)
 * of length 0: the state, and so the work, stays the same. */
double ab_step(void *side) {
  struct ab_side *s = side;
  const double t0 = ab_now();
  if (integrate_step(&s->par, s->prob, &s->p, 0.0) != 0)
    ab_fail("a timed step");
  return ab_now() - t0;
}

int ab_particles(void *side) { return ((struct ab_side *)side)->p.n; }
