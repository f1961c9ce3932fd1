/* Ghost particles: periodic boundaries (spec step 5), and reflecting
 * walls (boundary = wall: mirror images, p->ghost_mirror). */
#ifndef SPH_GHOSTS_H
#define SPH_GHOSTS_H

#include "sph/particles.h"

/* Puts every real particle back into [xmin, xmax). */
void ghosts_wrap(struct particles *p, double xmin, double xmax);

/* Chooses the ghosts for the current x and h, stored at [n, n + nghost)
 * in increasing x: periodic, copies shifted by the box length of only the
 * real particles within the kernel's reach of the other edge; with
 * p->ghost_mirror, the images x -> 2 x_wall - x, v -> -v of the real
 * particles within the kernel's reach of each wall (xmin, xmax). Every
 * field is copied, so call it again whenever the real particles change
 * (h, rho, P). Needs the real particles sorted. Returns 0, or -1 with a
 * message when they do not fit in nmax, the box is shorter than the
 * kernel, or a particle has gone through a wall. */
int ghosts_update(struct particles *p, double xmin, double xmax);

/* Copies the fields of the current ghosts from their originals (x
 * excepted; a mirror image's v reversed) without choosing them again. */
void ghosts_refresh(struct particles *p);

#endif
