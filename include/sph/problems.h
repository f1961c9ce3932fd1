/* The problem table: initial conditions and exact solutions, chosen at
 * run time by the parameter `problem`. */
#ifndef SPH_PROBLEMS_H
#define SPH_PROBLEMS_H

#include "sph/params.h"
#include "sph/particles.h"
#include "sph/riemann.h"

/* The exact solution sampled at n positions (arrays of length n). */
struct exact_fields {
  double *rho, *v, *P, *u;
};

/* A tube (every problem but the wave): the states left and right of x0
 * and their particle spacings (step 13). */
struct tube {
  struct riemann_state left, right;
  double dx_left, dx_right;
};

struct problem {
  const char *name; /* as given to `problem =` */
  const char *doc;
  int periodic; /* 1: periodic ghosts; 0: fixed boundary particles */
  int adiabatic_only; /* 1: its gas has internal energy (eos = adiabatic) */
  /* Places the particles; n is an output (spec step 2). Returns n, or -1
   * with a message when they do not fit in nmax. */
  int (*setup)(const struct params *par, struct particles *p);
  /* The particles the set-up makes and the ghost room it reserves, without
   * making them (nmax = auto). */
  void (*size)(const struct params *par, int *n, int *nghost);
  /* The exact solution at time t at the positions x[0..n-1]. Returns 0, or
   * -1 with a message in errbuf. */
  int (*exact)(const struct params *par, double t, const double *x, int n,
               struct exact_fields *out, char *errbuf, int errlen);
  /* A tube problem's states and spacings; NULL for the wave. */
  struct tube (*tube)(const struct params *par);
};

/* The entry for par->problem. */
const struct problem *problems_get(int kind);

/* What the entry for par->problem asks of the parameters: the equation
 * of state it needs, and a tube's diaphragm x0 inside [xmin, xmax].
 * Reports every failure (file, line, key) and returns -1, or returns 0. */
int problems_check(const struct params *par);

/* Number of entries, and entry i (for tests and --help). */
int problems_count(void);
const struct problem *problems_entry(int i);

/* A shock tube's Riemann problem: its two states (P = cs^2 rho when
 * isothermal), gamma and the diaphragm x0. */
struct riemann_problem problems_shock_riemann(const struct params *par);

#endif
