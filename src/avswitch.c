#include "sph/avswitch.h"

#include "sph/eos.h"
#include "sph/timestep.h"

#include <math.h>

void avswitch_set_constant_alpha(const struct params *par,
                                 struct particles *p) {
  for (int i = 0; i < p->n; i++)
    p->alpha[i] = par->alpha;
}

/* Morris & Monaghan (1997, J. Comput. Phys. 136, 41), eq. 7 with their
 * source term:
 *   dalpha_a/dt = -(alpha_a - alphamin) avdecay cs_a / h_a
 *                 + max(-div v_a, 0) (alphamax - alpha_a),
 * with alphamax the parameter alpha: alpha rises in compression (shocks)
 * and decays over ~1/avdecay smoothing lengths elsewhere. */
void avswitch_rates(const struct params *par, struct particles *p, int start,
                    int end) {
  if (par->avswitch != AVSWITCH_MM97)
    return;
  for (int i = start; i < end; i++) {
    const double cs = eos_sound_speed(par, p->rho[i], p->u[i]);
    const double decay =
        (p->alpha[i] - par->alphamin) * par->avdecay * cs * p->hinv[i];
    const double source = fmax(-p->divv[i], 0.0) * (par->alpha - p->alpha[i]);
    p->dalpha[i] = p->type[i] == PARTICLE_GAS ? source - decay : 0.0;
  }
}

/* Cullen & Dehnen (2010, MNRAS 408, 669, sec. 3) in 1D, where there is no
 * shear and their limiter xi is 1. With D = div v and its change over the
 * step, A = max(-dD/dt, 0), H = the kernel's support radius (their h) and
 * v_sig = cs + max_b |v_ab . r_hat| over approaching neighbours,
 *   alpha_loc = alpha H^2 A / (v_sig^2 + H^2 A),
 * alpha jumps up to alpha_loc, or else decays towards it on the time
 * H / (2 l v_sig), l = avdecay; never below alphamin. v_sig is recovered
 * from the timestep's signal speed of force.c, alpha' cs - beta' v.r_hat. */
/* fmax(a, b) where neither is NaN but a may be, as a select that
 * vectorises (fmax is a call): b if a is NaN, as fmax gives. */
static inline double max_of(double a, double b) { return a > b ? a : b; }

/* Particles [start, end) in chunks of this many: the chunk's alpha_loc
 * and decay exponents in one vectorised loop, the jumps in a second, and
 * the decays (an exponential each) in a scalar loop, where there are any. */
enum { CD10_CHUNK = 256 };

void avswitch_update(const struct params *par, struct particles *p,
                     double dt, int start, int end) {
  if (par->avswitch != AVSWITCH_CD10)
    return;
  const double beta_dt = timestep_signal_beta(par->beta);
  const struct eos_law eos = eos_law_of(par);
  const double *restrict rho = p->rho, *restrict u = p->u, *restrict h = p->h;
  const double *restrict vsig_dt = p->vsig, *restrict divv = p->divv;
  const double *restrict divv0 = p->divv0;
  const int *restrict type = p->type;
  double *restrict alpha = p->alpha;
  for (int from = start; from < end; from += CD10_CHUNK) {
    const int to = from + CD10_CHUNK < end ? from + CD10_CHUNK : end;
    double alpha_loc[CD10_CHUNK], exponent[CD10_CHUNK];
#pragma omp simd
    for (int i = from; i < to; i++) {
      const double alpha_dt = timestep_signal_alpha(alpha[i]);
      const double cs = eos_law_sound_speed(eos, rho[i], u[i]);
      const double approach = max_of(vsig_dt[i] - alpha_dt * cs, 0.0) / beta_dt;
      const double vsig = cs + approach;
      const double support = p->support * h[i];
      const double ddivv_dt = (divv[i] - divv0[i]) / dt;
      const double h2a = support * support * max_of(-ddivv_dt, 0.0);
      alpha_loc[i - from] =
          max_of(par->alpha * h2a / (vsig * vsig + h2a), par->alphamin);
      exponent[i - from] = -2.0 * par->avdecay * vsig * dt / support;
    }
    /* the jumps, vectorised; the decays (an exp each) after, only in a
     * chunk that has any: at loc, alpha stays (most of the gas, away
     * from shocks) */
    int decaying = 0;
#pragma omp simd reduction(+ : decaying)
    for (int i = from; i < to; i++) {
      /* every operand loaded before the selects, each condition a
       * double: an && of them becomes a masked load (slow on Zen) */
      const double loc = alpha_loc[i - from], old = alpha[i];
      const double gas = type[i] == PARTICLE_GAS ? 1.0 : 0.0;
      const double up = old < loc ? gas : 0.0, down = old > loc ? gas : 0.0;
      alpha[i] = up > 0.0 ? loc : old;
      decaying += down > 0.0 ? 1 : 0;
    }
    for (int i = from; decaying > 0 && i < to; i++) {
      const double loc = alpha_loc[i - from];
      if (type[i] == PARTICLE_GAS && alpha[i] > loc)
        alpha[i] = loc + (alpha[i] - loc) * exp(exponent[i - from]);
    }
  }
}
