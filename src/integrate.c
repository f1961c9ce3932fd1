#include "sph/integrate.h"
#include "sph/parallel.h"

#include "sph/derivs.h"

#include <math.h>

double integrate_timestep(const struct params *par,
                          const struct particles *p) {
  const int n = p->n;
  double dt = HUGE_VAL;
  /* a minimum is the same in any order: bitwise the same on any threads */
#pragma omp parallel for schedule(static) reduction(min : dt) \
    if (n >= PARALLEL_MIN_PARTICLES)
  for (int i = 0; i < n; i++) {
    if (p->type[i] != PARTICLE_GAS)
      continue;
    const double dt_signal = p->h[i] / p->vsig[i];
    const double amag = fabs(p->a[i]);
    const double dt_force = amag > 0.0 ? sqrt(p->h[i] / amag) : HUGE_VAL;
    dt = fmin(dt, fmin(dt_signal, dt_force));
  }
  return par->ccour * dt;
}

/* Cullen & Dehnen (2010, MNRAS 408, 669, sec. 3) in 1D, where there is no
 * shear and their limiter xi is 1. With D = div v and its change over the
 * step, A = max(-dD/dt, 0), H = the kernel's support radius (their h) and
 * v_sig = cs + max_b |v_ab . r_hat| over approaching neighbours,
 *   alpha_loc = alpha H^2 A / (v_sig^2 + H^2 A),
 * alpha jumps up to alpha_loc, or else decays towards it on the time
 * H / (2 l v_sig), l = avdecay; never below alphamin. v_sig is recovered
 * from the timestep's signal speed of force.c, alpha' cs - beta' v.r_hat. */
static void switch_cd10(const struct params *par, struct particles *p,
                        double dt) {
  const int n = p->n;
  const double beta_dt = par->beta > 2.0 ? par->beta : 2.0;
#pragma omp parallel for schedule(static) if (n >= PARALLEL_MIN_PARTICLES)
  for (int i = 0; i < n; i++) {
    if (p->type[i] != PARTICLE_GAS)
      continue;
    const double alpha_dt = p->alpha[i] > 1.0 ? p->alpha[i] : 1.0;
    const double approach = fmax(p->vsig[i] - alpha_dt * p->cs[i], 0.0) / beta_dt;
    const double vsig = p->cs[i] + approach;
    const double support = p->support * p->h[i];
    const double ddivv_dt = (p->divv[i] - p->divv0[i]) / dt;
    const double h2a = support * support * fmax(-ddivv_dt, 0.0);
    const double alpha_loc =
        fmax(par->alpha * h2a / (vsig * vsig + h2a), par->alphamin);
    if (p->alpha[i] < alpha_loc)
      p->alpha[i] = alpha_loc;
    else
      p->alpha[i] = alpha_loc + (p->alpha[i] - alpha_loc) *
                                    exp(-2.0 * par->avdecay * vsig * dt / support);
  }
}

static void swap_arrays(double **a, double **b) {
  double *const t = *a;
  *a = *b;
  *b = t;
}

int integrate_step(const struct params *par, const struct problem *prob,
                   struct particles *p, double dt) {
  const int n = p->n;
  const int evolve_u = par->eos == EOS_ADIABATIC;
  const int evolve_alpha = par->avswitch == AVSWITCH_MM97;
#pragma omp parallel for schedule(static) if (n >= PARALLEL_MIN_PARTICLES)
  for (int i = 0; i < n; i++) {
    p->x[i] += dt * p->v[i] + 0.5 * dt * dt * p->a[i]; /* (3) */
    p->v[i] += dt * p->a[i];                           /* (4) */
    if (evolve_u)
      p->u[i] += dt * p->dudt[i];
    if (evolve_alpha)
      p->alpha[i] += dt * p->dalpha[i];
  }
  /* The rates of this step become a0, dudt0, ...: the arrays trade
   * places instead of being copied, and derivs fills the others anew. */
  swap_arrays(&p->a, &p->a0);
  swap_arrays(&p->dudt, &p->dudt0);
  swap_arrays(&p->divv, &p->divv0);
  if (evolve_alpha)
    swap_arrays(&p->dalpha, &p->dalpha0);
  if (derivs(par, prob, p) != 0) /* (5); it may reorder the particles */
    return -1;
#pragma omp parallel for schedule(static) if (n >= PARALLEL_MIN_PARTICLES)
  for (int i = 0; i < n; i++) {
    p->v[i] += 0.5 * dt * (p->a[i] - p->a0[i]); /* (6) */
    if (evolve_u)
      p->u[i] += 0.5 * dt * (p->dudt[i] - p->dudt0[i]);
    if (evolve_alpha)
      p->alpha[i] += 0.5 * dt * (p->dalpha[i] - p->dalpha0[i]);
  }
  if (par->avswitch == AVSWITCH_CD10)
    switch_cd10(par, p, dt);
  return 0;
}
