/* Density by summation (spec step 4, eq. 1) and the variable smoothing
 * length (step 10, eq. 7). */
#ifndef SPH_DENSITY_H
#define SPH_DENSITY_H

#include "sph/params.h"
#include "sph/particles.h"

#include <limits.h>

/* rho_a = sum_b m_b W(|x_a - x_b|, h_a)   (1), for the real particles,
 * over real and ghost neighbours. */
void density_sum(struct particles *p);

/* h_a = hfac (m_a / rho_a)^(1/ndim)   (7), ndim = 1, for real particles. */
void density_update_h(const struct params *par, struct particles *p);

/* Work on the real particles [start, end) once their h and rho are final
 * (derivs: the health check of x, h and rho), done block by block while
 * the block is in cache. */
typedef void (*density_finish_fn)(const struct params *par,
                                  struct particles *p, int start, int end);

/* The density step of derivs: (1) with fixed h, or with varh the
 * iteration "h from (7), then rho from (1)" done nh_iter times, starting
 * from the density of the previous call (or of the setup). Periodic
 * ghosts are chosen again before every sum. Then finish on every real
 * particle. Returns 0 or -1 (ghosts). */
int density_compute(const struct params *par, int periodic,
                    struct particles *p, density_finish_fn finish);

/* 1 if density_compute is one pass of independent blocks (no grad-h, no
 * periodic ghosts): then density_block(b) for every block b of
 * STENCIL_BLOCK particles, in any order, with rho_first = p->rho and
 * max_width = DENSITY_ANY_WIDTH, then density_pair_widths, is the same.
 * density_block takes the first guess of (7) from rho_first[i] (p->rho,
 * or the last step's rho kept elsewhere while p->rho is written anew) and
 * uses no stencil wider than max_width: it then reads x only within
 * max_width + 1 particles of the block. Returns 0, or -1 if the block
 * needs a wider stencil (its h, rho, hinv are then not all made, and
 * finish is not called). */
int density_blockwise(const struct params *par, int periodic);
enum { DENSITY_ANY_WIDTH = INT_MAX };
int density_block(const struct params *par, struct particles *p, int b,
                  const double *rho_first, int max_width,
                  density_finish_fn finish);
/* p->pair_width of every block, from the gather widths of all. */
void density_pair_widths(struct particles *p);

#endif
