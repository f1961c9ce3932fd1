/* Global quantities: one row of OUTDIR/ev.txt per step. The columns are
 * declared once, in diag.c. */
#ifndef SPH_DIAG_H
#define SPH_DIAG_H

#include "sph/particles.h"

#include <stdio.h>

struct diag_row {
  double step;   /* step number */
  double t;      /* time at the end of the step */
  double dt;     /* length of the step */
  double ekin;   /* sum 1/2 m v^2 */
  double etherm; /* sum m u */
  double etot;   /* ekin + etherm */
  double px;     /* sum m v */
  double rhomax; /* largest density */
  double ebound; /* energy given to the particles by the boundary particles
                  * since t = 0, their work and heat (force.h): etot - ebound
                  * is conserved for every boundary kind */
};

/* The sums of a row are taken over fixed blocks of DIAG_BLOCK particles,
 * each summed in a fixed order, then the blocks in order: the same
 * rounding on any number of threads. The corrector's pass of each step
 * takes them (integrate.c: per block into p->block_sums), diag_compute at
 * other times (DIAG_CHUNK blocks at a time over the threads). */
enum { DIAG_BLOCK = 2048, DIAG_CHUNK = 64 };

struct diag_sums {
  double ekin, etherm, px, rhomax;
};

/* The sums over particles [start, end): a block. */
struct diag_sums diag_sums_of(const struct particles *p, int start, int end);
/* The same of the arrays given (the end of the step's new v and u). */
struct diag_sums diag_sums_of_arrays(const double *m, const double *v,
                                     const double *u, const double *rho,
                                     int start, int end);

/* total, then block s (in block order). */
struct diag_sums diag_sums_add(struct diag_sums total, struct diag_sums s);

struct diag_row diag_row_of(struct diag_sums s, long step, double t,
                            double dt);

/* The row of the particles as they are. */
struct diag_row diag_compute(const struct particles *p, long step, double t,
                             double dt);

/* "# step t dt ..." */
void diag_write_header(FILE *out);
void diag_write_row(FILE *out, const struct diag_row *row);

#endif
