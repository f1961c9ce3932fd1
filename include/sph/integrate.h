/* Leapfrog time integration (spec step 8, eqs. 3-6) and the timestep. */
#ifndef SPH_INTEGRATE_H
#define SPH_INTEGRATE_H

#include "sph/diag.h"
#include "sph/force.h"
#include "sph/params.h"
#include "sph/particles.h"
#include "sph/problems.h"

/* dt = ccour min_a min(h_a / vsig_a, sqrt(h_a / |a_a|)) over gas particles.
 * vsig_a = max(cs_a, max_b [alpha' cs_a - beta' v_ab . r_hat]) over
 * approaching neighbours b: the signal speed of eq. (9) with alpha' =
 * max(alpha, 1) and beta' = max(beta, 2), so that it never falls below cs
 * and still counts approaching particles when the viscosity is off. The
 * second term is the force condition. It reads p->vsig, so it is for a
 * state whose vsig is stored (p->vsig_divv_current: after the set-up's
 * derivs, or a restart); the steps take their next timestep from the
 * pair loop's rates instead (step_checks.dt_cfl). */
double integrate_timestep(const struct params *par, const struct particles *p);

/* One leapfrog step of length dt (eqs. 3-6), with u advanced like v:
 *   x1 = x0 + dt v0 + dt^2 a0 / 2   (3)
 *   v* = v0 + dt a0                  (4)   u* = u0 + dt du0
 *   derivs(x1, v*, u*)               (5)
 *   v1 = v* + dt (a1 - a0) / 2       (6)   u1 = u* + dt (du1 - du0) / 2
 * u is evolved only for the adiabatic EOS. Expects a, dudt from the last
 * derivs call. Returns 0, or -1 when derivs failed. */
int integrate_step(const struct params *par, const struct problem *prob,
                   struct particles *p, double dt);

/* Maps the pages of the arrays that the step trades with those derivs and
 * the corrector fill (a0, du/dt0, div v0, v_new; u_new if adiabatic,
 * alpha_new with a switch, dalpha0 for mm97, rho_last when the step can
 * run in one region) for particles [0, n),
 * each thread its share, keeping their values: for a run to call before
 * its first step, which would otherwise pay for the kernel's zeroing of
 * them (at 10^7 particles on 1 thread, 5 steps took 34.3 ns per particle
 * and step without it, 28.2 with it). */
void integrate_touch(const struct params *par, const struct problem *prob,
                     struct particles *p);

/* What integrate_step_checked learns of the new state on its way. */
struct step_checks {
  double dt_cfl;         /* integrate_timestep() of the new state */
  int healthy;           /* 0 if derivs_check() would find a failure */
  struct diag_sums sums; /* the sums of its ev.txt row, as diag_compute */
};

/* integrate_step, which also fills checks (in the same pass through
 * memory as the corrector), and stores vsig and div v as store says
 * (integrate_step: all). */
int integrate_step_checked(const struct params *par,
                           const struct problem *prob, struct particles *p,
                           double dt, enum force_store store,
                           struct step_checks *checks);

#endif
