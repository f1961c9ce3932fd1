/* The timestep's rates (spec step 8): over gas particles, the largest
 * vsig / h and |a| / h, of which dt = ccour min(1 / max(vsig / h),
 * sqrt(1 / max(|a| / h))) (see integrate_timestep). The rates of a range
 * of particles combine with those of others by max, in any order: the
 * pair loop records them per block as it makes vsig and a, and the end
 * of the step combines the blocks. */
#ifndef SPH_TIMESTEP_H
#define SPH_TIMESTEP_H

#include "sph/particles.h"

#include <math.h>

struct timestep_rates {
  double signal; /* max vsig / h */
  double force;  /* max |a| / h */
};

/* The rates of len particles, from their type, vsig, a and 1/h: no
 * division per particle. A NaN rate is passed over on its own, as fmax
 * would (the health check finds it). */
static inline struct timestep_rates
timestep_rates_of_arrays(const int *restrict type, const double *restrict vsig,
                         const double *restrict a, const double *restrict hinv,
                         int len) {
  double signal_max = 0.0, force_max = 0.0;
#pragma omp simd reduction(max : signal_max, force_max)
  for (int i = 0; i < len; i++) {
    /* 0 (or NaN) for a boundary particle: never above a rate >= 0. A
     * product, not a condition, so that the loop vectorises. */
    const double gas = type[i] == PARTICLE_GAS ? 1.0 : 0.0;
    const double signal = gas * vsig[i] * hinv[i];
    const double force = gas * fabs(a[i]) * hinv[i];
    signal_max = signal > signal_max ? signal : signal_max;
    force_max = force > force_max ? force : force_max;
  }
  const struct timestep_rates r = {signal_max, force_max};
  return r;
}

/* The rates of particles [start, end) of p. */
static inline struct timestep_rates
timestep_rates_of(const struct particles *p, int start, int end) {
  return timestep_rates_of_arrays(p->type + start, p->vsig + start,
                                  p->a + start, p->hinv + start, end - start);
}

static inline struct timestep_rates
timestep_rates_max(struct timestep_rates x, struct timestep_rates y) {
  const struct timestep_rates r = {y.signal > x.signal ? y.signal : x.signal,
                                   y.force > x.force ? y.force : x.force};
  return r;
}

/* The timestep's signal speed keeps at least alpha = 1 and beta = 2 of
 * eq. (9), so that an inviscid run still sees particles approaching:
 * alpha' = max(alpha, 1), beta' = max(beta, 2). */
static inline double timestep_signal_alpha(double alpha) {
  return alpha > 1.0 ? alpha : 1.0;
}
static inline double timestep_signal_beta(double beta) {
  return beta > 2.0 ? beta : 2.0;
}

/* min(h / vsig, sqrt(h / |a|)) over the particles of the rates: one square
 * root. HUGE_VAL if both are 0. */
static inline double timestep_of_rates(struct timestep_rates r) {
  const double dt_signal = r.signal > 0.0 ? 1.0 / r.signal : HUGE_VAL;
  const double dt_force = r.force > 0.0 ? sqrt(1.0 / r.force) : HUGE_VAL;
  return dt_force < dt_signal ? dt_force : dt_signal;
}

#endif
