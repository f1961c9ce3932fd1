/* Acceleration (spec eq. 2) with artificial viscosity (eqs. 8-9) and the
 * internal energy equation (eq. 10), in one loop over neighbours. */
#ifndef SPH_FORCE_H
#define SPH_FORCE_H

#include "sph/params.h"
#include "sph/particles.h"

/* The pair loop's factors 1/rho and P / (Omega rho^2) of particles
 * [start, end), from their rho, P and (gradh = 1) omega, on the calling
 * thread. (1/h comes from the density step.) */
void force_prepare(struct particles *p, int gradh, int start, int end);

/* Fills a, dudt, vsig and divv of the real particles (zero a and du/dt on
 * boundary particles, step 14). Needs rho, P, cs, alpha and the factors
 * of force_prepare for real particles and ghosts, the pair widths of the
 * density step, and neighbours_prepare() done. */
void force_compute(const struct params *par, struct particles *p);

#endif
