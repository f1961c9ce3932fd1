#include "sph/eos.h"
#include "sph/parallel.h"

#include <math.h>

double eos_pressure(const struct params *p, double rho, double u) {
  if (p->eos == EOS_ADIABATIC)
    return (p->gamma - 1.0) * rho * u; /* step 17 */
  return p->cs * p->cs * rho;          /* step 6: isothermal */
}

double eos_sound_speed(const struct params *p, double rho, double u) {
  if (p->eos == EOS_ADIABATIC)
    return sqrt(p->gamma * (p->gamma - 1.0) * u);
  (void)rho;
  return p->cs;
}

void eos_compute_range(const struct params *p, struct particles *part,
                       int start, int end) {
  for (int i = start; i < end; i++) {
    part->P[i] = eos_pressure(p, part->rho[i], part->u[i]);
    part->cs[i] = eos_sound_speed(p, part->rho[i], part->u[i]);
  }
}

void eos_compute(const struct params *p, struct particles *part) {
  const int n = part->n;
#pragma omp parallel for schedule(static) if (n >= PARALLEL_MIN_PARTICLES)
  for (int i = 0; i < n; i++)
    eos_compute_range(p, part, i, i + 1);
}
