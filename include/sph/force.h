/* Acceleration (spec eq. 2) with artificial viscosity (eqs. 8-9) and the
 * internal energy equation (eq. 10), in one loop over neighbours. */
#ifndef SPH_FORCE_H
#define SPH_FORCE_H

#include "sph/params.h"
#include "sph/particles.h"

/* Fills a, dudt, vsig and divv of the real particles (zero a and du/dt on
 * boundary particles, step 14). Needs x, v, m, h, 1/h, rho, u,
 * alpha (and Omega for gradh = 1) of the real particles and ghosts, the
 * pair widths of the density step, and neighbours_prepare() done. */
void force_compute(const struct params *par, struct particles *p);

#endif
