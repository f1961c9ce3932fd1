/* Acceleration (spec eq. 2) with artificial viscosity (eqs. 8-9) and the
 * internal energy equation (eq. 10), in one loop over neighbours. */
#ifndef SPH_FORCE_H
#define SPH_FORCE_H

#include "sph/params.h"
#include "sph/particles.h"

/* What force_compute stores beside a, du/dt and the timestep's rates per
 * block (which are all that a step without a viscosity switch needs).
 * FORCE_STORE_ALL also stores vsig and div v of every particle: for a
 * snapshot. The switches need them every step, and get them with either
 * value. Not storing them saves two array writes per step (about a tenth
 * of a step's time at 10^6 particles). */
enum force_store { FORCE_STORE_RATES = 0, FORCE_STORE_ALL = 1 };

/* Fills a and dudt of the real particles (zero on boundary particles,
 * step 14), their timestep rates, and vsig and divv as store says (and
 * p->vsig_divv_current). Needs x, v, m, h, 1/h, rho, u,
 * alpha (and Omega for gradh = 1) of the real particles and ghosts, the
 * pair widths of the density step, and neighbours_prepare() done. */
void force_compute(const struct params *par, struct particles *p,
                   enum force_store store);

/* The rate at which the gas gives energy to the boundary particles at the
 * last force_compute: the sum over them of m (v a + du/dt) with the rates
 * the pair loop found for them before step 14 set them to 0. The energy
 * they have given the gas, ebound in ev.txt, is minus its time integral. */
double force_boundary_power(const struct particles *p);

#endif
