/* gradh = 1 (Price 2012, sec. 2.3): h and rho converge together to htol
 * for every particle; Omega matches a finite difference of rho(h); energy
 * is conserved to the integrator's accuracy with variable h. */
#include "sph/density.h"
#include "sph/diag.h"
#include "sph/integrate.h"

#include "check.h"
#include "sim.h"

static double energy_error(double dt) {
  struct params par;
  struct particles p;
  const struct problem *prob =
      SIM_START(&par, &p, "problem=wave", "nx=100", "nmax=300", "gradh=1",
                "eos=adiabatic", "amplitude=0.05", "alpha=1", "beta=2");
  const double e0 = diag_compute(&p, 0, 0.0, 0.0).etot;
  double worst = 0.0;
  for (int s = 0; s < (int)(0.6 / dt + 0.5); s++) {
    if (integrate_step(&par, prob, &p, dt) != 0)
      exit(2);
    worst = fmax(worst, fabs(diag_compute(&p, s, 0.0, 0.0).etot - e0) / e0);
  }
  particles_free(&p);
  return worst;
}

int main(void) {
  struct check_tally t = {0, 0};
  struct params par;
  struct particles p;
  SIM_START(&par, &p, "problem=wave", "nx=200", "nmax=600", "gradh=1",
            "htol=1e-8", "amplitude=0.3", "eos=adiabatic");
  /* A strongly perturbed (30%) wave, after one leapfrog-free derivs. */
  double worst = 0.0, omega_lo = 1e300, omega_hi = -1e300;
  for (int i = 0; i < p.n; i++) {
    const double target = p.m[i] * par.hfac / p.h[i]; /* rho from (7) */
    worst = fmax(worst, fabs(p.rho[i] - target) / target);
    omega_lo = fmin(omega_lo, p.omega[i]);
    omega_hi = fmax(omega_hi, p.omega[i]);
  }
  /* |dh|/h < htol at the last Newton step, and f'(h) h / rho ~ 1, so the
   * residual rho - m hfac/h is below htol (measured 9e-12 for htol = 1e-8:
   * Newton converges quadratically). */
  check_close(&t, "every particle: |rho - m hfac/h| / rho <= htol", worst, 0.0,
              par.htol);
  check_true(&t, "Omega is positive and near 1 everywhere",
             omega_lo > 0.8 && omega_hi < 1.2);

  /* Omega = 1 + (h/rho) drho/dh, against a central difference of the
   * density sum of particle 7 at h +- 1e-6 h. */
  const int i = 7;
  const double h = p.h[i], eps = 1e-6 * h, omega = p.omega[i];
  double rho_pm[2];
  for (int s = 0; s < 2; s++) {
    p.h[i] = h + (s ? -eps : eps);
    density_sum(&p); /* recomputes all (and sets Omega = 1); reads rho_i */
    rho_pm[s] = p.rho[i];
  }
  p.h[i] = h;
  density_sum(&p);
  const double drho_dh = (rho_pm[0] - rho_pm[1]) / (2 * eps);
  check_close(&t, "Omega matches 1 + (h/rho) drho/dh (finite difference)",
              omega, 1.0 + h * drho_dh / p.rho[i], 1e-7);
  particles_free(&p);

  const double e1 = energy_error(2e-3), e2 = energy_error(1e-3);
  check_close(&t, "energy (gradh): max |dE|/E at the Courant step", e1, 0.0,
              1e-7);
  check_close(&t, "energy (gradh): error ratio for dt/2 ~ 4 (dt^2)", e1 / e2,
              4.0, 0.6);
  printf("energy errors with gradh: %.3e (dt = 2e-3), %.3e (dt = 1e-3)\n", e1,
         e2);
  return check_summary(&t, "test_gradh");
}
