/* Particles as a struct of arrays, sized for nmax real particles plus
 * ghosts (spec step 1). Real particles are [0, n), kept sorted in x;
 * ghosts (periodic, step 5, or mirror images in walls) are [n, n + nghost),
 * also sorted in x. */
#ifndef SPH_PARTICLES_H
#define SPH_PARTICLES_H

#include <stddef.h>

struct timestep_rates;
struct diag_sums;

enum particle_type { PARTICLE_GAS = 0, PARTICLE_BOUNDARY = 1 };
enum { PARTICLE_TYPE_COUNT = 2 }; /* the kinds above */

struct particles {
  int n;        /* real particles: an output of the setup (step 2) */
  int nghost;   /* ghosts stored after the real particles */
  int ghost_mirror; /* 0: periodic ghosts (copies shifted by the box);
                     * 1: mirror images in walls at the domain's edges */
  int capacity; /* nmax: room for real particles plus ghosts */
  int kernel;     /* enum kernel_kind, set from the parameters by derivs */
  double support; /* the kernel's support in units of h */

  double *x;    /* position */
  double *v;    /* velocity */
  double *m;    /* mass */
  double *h;    /* smoothing length */
  double *rho;  /* density, eq. (1) */
  double *u;    /* specific internal energy */
  double *P;    /* pressure */
  double *cs;   /* sound speed */
  double *a;    /* acceleration, eq. (2) */
  double *dudt; /* du/dt, eq. (10) */
  double *a0;    /* a and du/dt of the last step, leapfrog eq. (6) */
  double *dudt0;
  double *vsig;     /* signal speed for the timestep */
  double *hinv;  /* 1/h, from the density step (the pair loops multiply) */
  double *omega; /* grad-h term Omega (set by the gradh solver only) */
  double *alpha;   /* viscosity alpha of each particle (eqs. 8-9) */
  double *dalpha;  /* its time derivative (avswitch = mm97) */
  double *dalpha0; /* ... of the last step, leapfrog */
  double *divv;    /* velocity divergence, -(1/rho) sum m v_ab . grad W */
  double *divv0;   /* ... at the last step (avswitch = cd10) */
  /* 1 if vsig and divv are of the last derivs call, 0 if it left them as
   * they were (force_compute's FORCE_STORE_RATES: a step with no output) */
  int vsig_divv_current;
  /* 1 if the predictor found the real particles in order of x as it moved
   * them: particles_sort trusts it once, then clears it (ghosts_wrap,
   * which moves particles, clears it too) */
  int x_in_order;
  double *reach_lo; /* neighbour search helpers (neighbours.c) */
  double *reach_hi;
  int *type; /* enum particle_type */
  int *id;   /* index at set-up; never changes */
  int *ghost_of; /* for a ghost: the real particle it copies */

  /* Per block of STENCIL_BLOCK real particles (stencil.h), not per
   * particle: the index half-width of each block's density gather (kept
   * from step to step as the next guess) and of its pair loop. */
  int *gather_width;
  int *pair_width;
  /* Per block: 1 if its last density sums (its last pair loop) found q at
   * least 1 at every stencil offset |k| >= STENCIL_FAR_OFFSET, so that
   * the next ones try the kernel's far form there (kernel.h); a hint for
   * speed only: the numbers are the same either way. Only the vectorised
   * loops set it (stencils up to 4 wide; the grad-h solver's, up to 6);
   * other blocks keep theirs. */
  int *density_far;
  int *pair_far;
  /* Per block: the timestep's rates of its gas particles (timestep.h),
   * recorded by the pair loop as it makes vsig and a (stored or not). */
  struct timestep_rates *timestep_rates;
  /* Per block: sum over its boundary particles of m (v a + du/dt) with the
   * a and du/dt the pair loop found for them before setting them to 0: the
   * rate at which the gas loses energy to them (force.c). */
  double *boundary_power;
  /* Per block of DIAG_BLOCK real particles (diag.h): the ev.txt sums the
   * corrector takes (integrate.c), added in block order. */
  struct diag_sums *block_sums;
};

/* Allocates every array for capacity particles, zeroed. Returns 0 or -1. */
int particles_alloc(struct particles *p, int capacity);
void particles_free(struct particles *p);

/* Maps the pages of the arrays that a step first writes by trading them
 * with others (a0, du/dt0, div v0, and dalpha0 if evolve_alpha) for
 * particles [0, n), keeping their values: for a run to call before its
 * first step, which would otherwise pay for the kernel's zeroing of them
 * (at 10^7 particles on 1 thread, 5 steps took 34.3 ns per particle and
 * step without it, 28.2 with it). */
void particles_touch_rates(struct particles *p, int evolve_alpha);

/* Copies every per-particle field of particle src to slot dst. */
void particles_copy(struct particles *p, int dst, int src);

/* Sorts the real particles by x (insertion sort: O(n) when nearly sorted,
 * as they are between steps), unless x_in_order says they are. Returns
 * how many particles moved. */
int particles_sort(struct particles *p);

/* 1 if x[i] < x[i - 1] for some i in (start, end): the order check of a
 * range (pairs within it only). particles_sort's scan of all of x takes
 * chunks of this many (the predictor's checks go by stencil blocks). */
enum { PARTICLES_ORDER_CHUNK = 4096 };
int particles_out_of_order(const struct particles *p, int start, int end);

/* hinv = 1/h for the real particles (after reading a snapshot, which
 * stores h only). */
void particles_set_hinv(struct particles *p);

/* The largest h of the real particles. */
double particles_max_h(const struct particles *p);

/* Number of gas (non-boundary) real particles. */
int particles_count_gas(const struct particles *p);

#endif
