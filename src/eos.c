#include "sph/eos.h"
#include "sph/parallel.h"

void eos_compute_range(const struct params *p, struct particles *part,
                       int start, int end) {
  const double *restrict rho = part->rho, *restrict u = part->u;
  double *restrict P = part->P, *restrict cs = part->cs;
  const struct eos_law eos = eos_law_of(p);
#pragma omp simd
  for (int i = start; i < end; i++) {
    P[i] = eos_law_pressure(eos, rho[i], u[i]);
    cs[i] = eos_law_sound_speed(eos, rho[i], u[i]);
  }
}

void eos_compute(const struct params *p, struct particles *part) {
  const int n = part->n;
  const int chunk = 4096; /* whole chunks per thread: any thread count */
#pragma omp parallel for schedule(static) if (n >= PARALLEL_MIN_PARTICLES)
  for (int start = 0; start < n; start += chunk)
    eos_compute_range(p, part, start, start + chunk < n ? start + chunk : n);
}
