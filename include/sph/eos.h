/* Equation of state (spec steps 6 and 17). */
#ifndef SPH_EOS_H
#define SPH_EOS_H

#include "sph/params.h"
#include "sph/particles.h"

#include <math.h>

/* Pressure of one particle: isothermal P = cs^2 rho (step 6), adiabatic
 * P = (gamma - 1) rho u (step 17). */
static inline double eos_pressure(const struct params *p, double rho,
                                  double u) {
  if (p->eos == EOS_ADIABATIC)
    return (p->gamma - 1.0) * rho * u; /* step 17 */
  return p->cs * p->cs * rho;          /* step 6: isothermal */
}

/* The sound speed for the EOS in use, as the viscosity (9) needs it:
 * isothermal: the constant cs; adiabatic: sqrt(gamma P / rho). */
static inline double eos_sound_speed(const struct params *p, double rho,
                                     double u) {
  (void)rho;
  if (p->eos == EOS_ADIABATIC)
    return sqrt(p->gamma * (p->gamma - 1.0) * u);
  return p->cs;
}

/* P and cs for the real particles [0, n). */
void eos_compute(const struct params *p, struct particles *part);

/* P and cs for particles [start, end), on the calling thread. */
void eos_compute_range(const struct params *p, struct particles *part,
                       int start, int end);

#endif
