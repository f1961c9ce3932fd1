/* A uniform periodic lattice (spec steps 4, 5, 7): every particle gets the
 * same density, equal to the hand-derived sum, and the acceleration on
 * the wave's initial set-up is the same for all particles and ~0. */
#include "sim.h"

#include "check.h"

int main(void) {
  struct check_tally t = {0, 0};
  struct params par;
  struct particles p;
  SIM_START(&par, &p, "problem=wave", "nx=100", "hfac=1.2", "amplitude=1e-4",
            "alpha=0", "beta=0", "nmax=200");

  /* By hand, h = 1.2 dx, m = rho0 dx: neighbours at r = k dx, q = k/1.2,
   * rho/rho0 = (2/3)/1.2 [f(0) + 2 f(1/1.2) + 2 f(2/1.2)], with
   * f(0) = 1, f(5/6) = 1 - 1.5 (5/6)^2 + 0.75 (5/6)^3 = 113/288,
   * f(5/3) = (1/4)(1/3)^3 = 1/108 (r = 3 dx has q = 2.5: outside), so
   * rho/rho0 = (5/9) (1 + 113/144 + 1/54) = 3895/3888 = 1.0018004... */
  const double by_hand = 3895.0 / 3888.0;
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < p.n; i++) {
    lo = p.rho[i] < lo ? p.rho[i] : lo;
    hi = p.rho[i] > hi ? p.rho[i] : hi;
  }
  check_close(&t, "lattice density: hand-derived value (1.2 dx)", p.rho[0],
              by_hand, 1e-14);
  check_close(&t, "lattice density: the same for every particle", hi - lo,
              0.0, 1e-14);

  /* Step 7. Each pair term is m (P_a/rho_a^2 + P_b/rho_b^2) |dW| ~ 50 for
   * h = 0.012, and they cancel; round-off in the positions (x = (i + 1/2)
   * dx is not exact in binary) and in the sums leaves ~1e-12 (measured).
   * The tolerance 1e-11 is 10 times that, and 1e-7 of the wave's own
   * acceleration omega A = 6.3e-4, which a wrong sign, a missing ghost or
   * a wrong kernel gradient would leave at least. */
  double amax = 0.0, spread_lo = 1e300, spread_hi = -1e300;
  for (int i = 0; i < p.n; i++) {
    amax = fabs(p.a[i]) > amax ? fabs(p.a[i]) : amax;
    spread_lo = p.a[i] < spread_lo ? p.a[i] : spread_lo;
    spread_hi = p.a[i] > spread_hi ? p.a[i] : spread_hi;
  }
  check_close(&t, "initial acceleration ~ 0 (max |a|)", amax, 0.0, 1e-11);
  check_close(&t, "initial acceleration the same for all", spread_hi -
              spread_lo, 0.0, 1e-11);
  check_true(&t, "ghosts: 2 copies at each edge for 2h = 2.4 dx",
             p.nghost == 4);
  particles_free(&p);
  return check_summary(&t, "test_lattice");
}
