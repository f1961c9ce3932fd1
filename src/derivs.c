#include "sph/derivs.h"

#include "sph/avswitch.h"
#include "sph/density.h"
#include "sph/force.h"
#include "sph/ghosts.h"
#include "sph/kernel.h"
#include "sph/neighbours.h"
#include "sph/parallel.h"
#include "sph/stencil.h"

static void set_kernel(const struct params *par, struct particles *p) {
  p->kernel = par->kernel;
  p->support = kernel_info(par->kernel)->support;
}

/* d alpha / dt of every particle (avswitch = mm97: it needs div v). */
static void switch_rates(const struct params *par, struct particles *p) {
  if (par->avswitch != AVSWITCH_MM97)
    return;
  const int nblocks = stencil_blocks(p->n);
#pragma omp parallel for schedule(static) if (p->n >= PARALLEL_MIN_PARTICLES)
  for (int b = 0; b < nblocks; b++)
    avswitch_rates(par, p, b * STENCIL_BLOCK, stencil_block_stop(p->n, b));
}

/* 1 if the run has ghosts: periodic ones (step 5), or mirror images in
 * reflecting walls (boundary = wall), which p->ghost_mirror says. */
static int set_ghosts(const struct params *par, const struct problem *prob,
                      struct particles *p) {
  const int walls = !prob->periodic && par->boundary == BOUNDARY_WALL;
  p->ghost_mirror = walls;
  return prob->periodic || walls;
}

int derivs(const struct params *par, const struct problem *prob,
           struct particles *p, enum force_store store) {
  set_kernel(par, p);
  const int ghosts = set_ghosts(par, prob, p);
  if (prob->periodic)
    ghosts_wrap(p, par->xmin, par->xmax); /* step 5 */
  particles_sort(p);
  if (density_compute(par, ghosts, p) != 0) /* (1), (7) */
    return -1;
  if (ghosts)
    ghosts_refresh(p); /* the ghosts copy h, rho, ... from their originals */
  neighbours_prepare(p);
  force_compute(par, p, store); /* (2), (8)-(10), with (6)/(17) inside */
  switch_rates(par, p);
  return 0;
}
