/* Equation of state (spec steps 6 and 17). */
#ifndef SPH_EOS_H
#define SPH_EOS_H

#include "sph/params.h"
#include "sph/particles.h"

#include <math.h>

/* The equation of state's constants, by value: loops over particles keep
 * them in registers (and vectorise, with no load under a branch). */
struct eos_law {
  int adiabatic; /* 1: P = (gamma - 1) rho u; 0: isothermal P = cs^2 rho */
  double gamma;
  double cs; /* the isothermal sound speed */
};

static inline struct eos_law eos_law_of(const struct params *p) {
  const struct eos_law e = {p->eos == EOS_ADIABATIC, p->gamma, p->cs};
  return e;
}

/* Pressure of one particle: isothermal P = cs^2 rho (step 6), adiabatic
 * P = (gamma - 1) rho u (step 17). */
static inline double eos_law_pressure(struct eos_law e, double rho, double u) {
  if (e.adiabatic)
    return (e.gamma - 1.0) * rho * u; /* step 17 */
  return e.cs * e.cs * rho;           /* step 6: isothermal */
}

/* The sound speed for the EOS in use, as the viscosity (9) needs it:
 * isothermal: the constant cs; adiabatic: sqrt(gamma P / rho). */
static inline double eos_law_sound_speed(struct eos_law e, double rho,
                                         double u) {
  (void)rho;
  if (e.adiabatic)
    return sqrt(e.gamma * (e.gamma - 1.0) * u);
  return e.cs;
}

/* A value that is positive and finite exactly when the sound speed is,
 * with no square root (for a health check): gamma (gamma - 1) u, the
 * square of the adiabatic cs, or the isothermal cs itself. */
static inline double eos_law_sound_speed_test(struct eos_law e, double rho,
                                              double u) {
  (void)rho;
  if (e.adiabatic)
    return e.gamma * (e.gamma - 1.0) * u;
  return e.cs;
}

static inline double eos_pressure(const struct params *p, double rho,
                                  double u) {
  return eos_law_pressure(eos_law_of(p), rho, u);
}

static inline double eos_sound_speed(const struct params *p, double rho,
                                     double u) {
  return eos_law_sound_speed(eos_law_of(p), rho, u);
}

/* P and cs for the real particles [0, n). */
void eos_compute(const struct params *p, struct particles *part);

/* P and cs for particles [start, end), on the calling thread. */
void eos_compute_range(const struct params *p, struct particles *part,
                       int start, int end);

#endif
