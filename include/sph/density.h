/* Density by summation (spec step 4, eq. 1) and the variable smoothing
 * length (step 10, eq. 7). */
#ifndef SPH_DENSITY_H
#define SPH_DENSITY_H

#include "sph/params.h"
#include "sph/particles.h"

/* rho_a = sum_b m_b W(|x_a - x_b|, h_a)   (1), for the real particles,
 * over real and ghost neighbours. */
void density_sum(struct particles *p);

/* h_a = hfac (m_a / rho_a)^(1/ndim)   (7), ndim = 1, for real particles. */
void density_update_h(const struct params *par, struct particles *p);

/* The density step of derivs: (1) with fixed h; with varh the iteration
 * "h from (7), then rho from (1)" done nh_iter times, starting from the
 * density of the previous call (or of the set-up); with gradh h and rho
 * solved together (Price 2012, sec. 2.3), with Omega. With ghosts
 * (periodic, or mirror images: ghosts.h) they are chosen again before
 * every sum. Also the stencil widths of the pair loop (stencil.h).
 * Returns 0 or -1 (h did not converge, ghosts). */
int density_compute(const struct params *par, int ghosts,
                    struct particles *p);

#endif
