#ifndef SPH_L1_H
#define SPH_L1_H

#include "sph/params.h"
#include "sph/particles.h"
#include "sph/problems.h"

/* The L1 errors of a state against the exact solution, over the gas
 * particles with x in [l1xmin, l1xmax] (by default all of them); [lo, hi]
 * is that window clipped to the domain, whose length the volume form
 * divides by.
 *  - mean:   (1/N_w) sum_a |f_a - f_exact(x_a)|, the particle mean;
 *  - volume: (1/(hi - lo)) sum_a |f_a - f_exact(x_a)| m_a / rho_a, the
 *    particles' estimate of (1/L) int |f - f_exact| dx, the figure grid
 *    codes report. */
struct l1_errors {
  double lo, hi;
  int count;                    /* gas particles in the window */
  double rho, v, P;             /* particle means */
  double vol_rho, vol_v, vol_P; /* volume-weighted */
};

/* The window of par: [max(l1xmin, xmin), min(l1xmax, xmax)]. */
void l1_window(const struct params *par, double *lo, double *hi);

struct l1_errors l1_measure(const struct params *par,
                            const struct particles *p,
                            const struct exact_fields *exact);

#endif
