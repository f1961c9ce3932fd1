/* Whole-code conservation (Phantom-style): momentum to round-off in a
 * periodic run, and total energy of a periodic adiabatic run with
 * viscosity to the integrator's accuracy, with the error falling as dt^2. */
#include "sph/diag.h"
#include "sph/integrate.h"

#include "check.h"
#include "sim.h"

/* Largest |E(t) - E(0)| / E(0) over nsteps leapfrog steps of length dt. */
static double energy_error(double dt, double tend, int varh) {
  struct params par;
  struct particles p;
  char *words[] = {"problem=wave",  "nx=100",    "nmax=300",
                   "eos=adiabatic", "gamma=1.4",
                   varh == 2 ? "amplitude=0.3" : "amplitude=0.05",
                   "alpha=1",       "beta=2",    varh ? "varh=1" : "varh=0",
                   varh == 2 ? "alphau=1" : "alphau=0"};
  const struct problem *prob = sim_start(&par, &p, 10, words);
  const double e0 = diag_compute(&p, 0, 0.0, 0.0).etot;
  double worst = 0.0;
  const int nsteps = (int)(tend / dt + 0.5);
  for (int s = 0; s < nsteps; s++) {
    if (integrate_step(&par, prob, &p, dt) != 0)
      exit(2);
    const double e = diag_compute(&p, s, 0.0, 0.0).etot;
    worst = fmax(worst, fabs(e - e0) / e0);
  }
  particles_free(&p);
  return worst;
}

/* Largest |sum m v - P(0)| relative to sum m |v| in a strongly perturbed
 * periodic run with variable h and viscosity. */
static double momentum_drift(void) {
  struct params par;
  struct particles p;
  const struct problem *prob =
      SIM_START(&par, &p, "problem=wave", "nx=200", "nmax=500",
                "eos=adiabatic", "amplitude=0.2", "varh=1", "alpha=1",
                "beta=2");
  double worst = 0.0;
  const struct diag_row start = diag_compute(&p, 0, 0.0, 0.0);
  for (int s = 0; s < 400; s++) {
    if (integrate_step(&par, prob, &p, 0.5 * integrate_timestep(&par, &p)) != 0)
      exit(2);
    double scale = 0.0;
    for (int i = 0; i < p.n; i++)
      scale += p.m[i] * fabs(p.v[i]);
    const struct diag_row row = diag_compute(&p, s, 0.0, 0.0);
    worst = fmax(worst, fabs(row.px - start.px) / scale);
  }
  particles_free(&p);
  return worst;
}

/* A step whose derivs fails (here: no room for the periodic ghosts) must
 * leave a, du/dt and div v of the state it started from, for the crash
 * file: the leapfrog trades the rate arrays for the step and back. */
static int failed_step_keeps_rates(void) {
  struct params par;
  struct particles p;
  const struct problem *prob =
      SIM_START(&par, &p, "problem=wave", "nx=200", "nmax=1000",
                "eos=adiabatic", "avswitch=cd10");
  for (int s = 0; s < 3; s++)
    if (integrate_step(&par, prob, &p, integrate_timestep(&par, &p)) != 0)
      exit(2);
  const int n = p.n;
  double *before = malloc(3 * (size_t)n * sizeof *before);
  for (int i = 0; i < n; i++) {
    before[3 * p.id[i]] = p.a[i];
    before[3 * p.id[i] + 1] = p.dudt[i];
    before[3 * p.id[i] + 2] = p.divv[i];
  }
  p.capacity = p.n + 1; /* the next ghosts_update finds no room */
  const int failed = integrate_step(&par, prob, &p, 1e-4) != 0;
  int same = 0;
  for (int i = 0; i < n; i++)
    same += p.a[i] == before[3 * p.id[i]] &&
            p.dudt[i] == before[3 * p.id[i] + 1] &&
            p.divv[i] == before[3 * p.id[i] + 2];
  free(before);
  particles_free(&p);
  return failed && same == n;
}

int main(void) {
  struct check_tally t = {0, 0};
  check_true(&t, "a step whose derivs fails keeps the state's a, du/dt, div v",
             failed_step_keeps_rates());
  /* Pair forces are antisymmetric term by term; what is left is the
   * round-off of sums of ~50 terms per particle: ~1e-15 per step. */
  check_close(&t, "momentum: |sum m v - P0| / sum m|v| (400 steps)",
              momentum_drift(), 0.0, 1e-13);

  /* amplitude 0.05, with the viscosity (8) acting on every approaching
   * pair: kinetic and thermal energy exchange 1.8e-4 of E by t = 0.6
   * (measured), so a du/dt (10) inconsistent with (2) would show at that
   * level. dt = 2e-3 is the Courant step (ccour 0.2); measured error
   * 1.5e-8, so the tolerance 1e-7 catches anything a thousand times
   * smaller than such a bug. */
  const double tend = 0.6;
  const double e1 = energy_error(2e-3, tend, 0);
  const double e2 = energy_error(1e-3, tend, 0);
  const double e3 = energy_error(5e-4, tend, 0);
  check_close(&t, "energy: max |dE|/E at the Courant step (fixed h)", e1, 0.0,
              1e-7);
  check_close(&t, "energy: error ratio for dt/2 ~ 4 (dt^2)", e1 / e2, 4.0,
              0.6);
  check_close(&t, "energy: error ratio for dt/4 ~ 4 (dt^2)", e2 / e3, 4.0,
              0.6);
  const double v1 = energy_error(2e-3, tend, 1);
  const double v2 = energy_error(1e-3, tend, 1);
  check_close(&t, "energy: max |dE|/E (variable h)", v1, 0.0, 1e-7);
  check_close(&t, "energy: error ratio for dt/2 ~ 4 (variable h)", v1 / v2,
              4.0, 0.6);
  /* varh = 2: variable h with the artificial conductivity at amplitude
   * 0.3, which steepens into shocks by t ~ 0.45 so that both viscosity and
   * conductivity work hard; the conductivity moves heat pair by pair and
   * so must conserve energy too */
  const double c1 = energy_error(2e-3, tend, 2);
  const double c2 = energy_error(1e-3, tend, 2);
  /* dt = 2e-3 is now ~1.5 times the Courant step (shocks: v_sig ~ 2 cs);
   * measured 5.1e-7, and the dt^2 ratio below is what shows it converges */
  check_close(&t, "energy: max |dE|/E (variable h, alphau = 1)", c1, 0.0, 2e-6);
  check_close(&t, "energy: error ratio for dt/2 ~ 4 (alphau = 1)", c1 / c2, 4.0,
              0.6);
  printf("energy errors: %.3e %.3e %.3e (fixed h), %.3e %.3e (variable h), "
         "%.3e %.3e (alphau = 1)\n",
         e1, e2, e3, v1, v2, c1, c2);
  return check_summary(&t, "test_conservation");
}
