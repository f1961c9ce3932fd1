/* derivs (spec step 7): density, then the acceleration (with the
 * equation of state inside the pair loop), for the current positions and
 * velocities. */
#ifndef SPH_DERIVS_H
#define SPH_DERIVS_H

#include "sph/force.h"
#include "sph/params.h"
#include "sph/particles.h"
#include "sph/problems.h"

/* Puts periodic particles back in the box, keeps them sorted, then
 * computes rho (and h), a, du/dt, and vsig and div v as store says
 * (force_compute; P and cs, from the equation of state, are made where
 * they are needed: eos_compute() fills their arrays for output). Returns
 * 0, or -1 with a message printed (ghosts that do not fit). */
int derivs(const struct params *par, const struct problem *prob,
           struct particles *p, enum force_store store);

/* How a thread's sweep of derivs_share goes (NULL: the first guess of (7)
 * from p->rho, any width, no calls; derivs_meet's below):
 * - density_block of every block with rho_first and max_width;
 * - ahead(ahead_ctx, c), if not NULL, before the density of a block that
 *   reads block c, for every block c of the share but its
 *   DERIVS_SWEEP_EDGE first and last (the edge blocks), in increasing
 *   order: x there must then be made final (in the edge blocks of every
 *   share it must be before derivs_share is called); nonzero abandons
 *   the sweep, and a sweep with ahead must have max_width <
 *   STENCIL_BLOCK (then it reads only the blocks beside each block);
 * - after(after_ctx, b), if not NULL, once the pair loop of block b is done
 *   (with the switch's rates of its particles), for each block of the
 *   share in increasing order. Also for a block whose pair loop the sweep
 *   left out (too wide): derivs_share_end then does every pair loop again
 *   and returns 1. */
enum { DERIVS_SWEEP_EDGE = 2 };
struct derivs_sweep {
  const double *rho_first;
  int max_width;
  int (*ahead)(void *ctx, int c);
  void *ahead_ctx;
  void (*after)(void *ctx, int b);
  void *after_ctx;
  int *abandoned; /* derivs_meet: the pair's flag (atomic), set to abandon */
};
/* What ahead returns. */
enum derivs_ahead { DERIVS_AHEAD_READY = 0, DERIVS_AHEAD_ABANDON = 1 };

/* derivs by the threads of a parallel region that the caller opens, for
 * particles already in order of x: when there are no ghosts and density
 * is blockwise, derivs_prepare_shares sets p up for it (and records what
 * store keeps) and returns 1, and then every thread of the region (or the one
 * thread outside one) calls derivs_share, then derivs_share_end. They do
 * the thread's share of the particles (shares_of with s, which the
 * region must not change), with barriers inside where they need other
 * shares' results: the density of the share's first and last blocks,
 * then the sweep (derivs_share, as sweep says); a barrier, and the pair
 * loop of every block again if a gather width exceeds a block
 * (derivs_share_end: then it returns 1, and what after did with the first
 * results is to be done again). On return the thread's own particles are
 * done, the others' only after a barrier. derivs_share returns 0, or 1 if
 * the sweep was abandoned (by ahead, or by a block that needs a stencil
 * wider than max_width): then not every block of the share is done. A
 * sweep that can be abandoned has max_width < STENCIL_BLOCK, and its
 * caller does not call derivs_share_end (no pair loop is left out; its
 * barrier would wait for threads that have left). Else 0: call derivs. */
int derivs_prepare_shares(const struct params *par,
                          const struct problem *prob, struct particles *p,
                          enum force_store store);
int derivs_share(const struct params *par, struct particles *p,
                 enum force_store store, const struct shares *s,
                 const struct derivs_sweep *sweep);
int derivs_share_end(const struct params *par, struct particles *p,
                     enum force_store store);

/* derivs_share for a pair of threads (or one) that sweep towards each
 * other, taking blocks by the meeting m as they go (meeting.h), called by
 * each thread of the region as its side (a thread alone is side 0, and
 * sweeps them all). Side 0 goes from the first block upwards, the pair
 * loop one block behind the density, as derivs_share. Side 1 goes from
 * the last block downwards in chunks (meeting_chunk_down), each swept
 * upwards: block by block downwards, the step ran 14 % slower on 1 thread
 * at 10^6 (make ab), as memory is then read in short runs each below the
 * last (a loop over 14 arrays in blocks of 256 took 1.7 times as long
 * descending as ascending; in runs of 64 blocks, about as long). A
 * chunk's lowest pair loop then waits for the chunk below. sweep->ahead
 * makes a block's x final (once per block, after the side has taken it);
 * the order of x across a block's edges is checked before its density.
 * Where a side finds the next block the other's, it stops before the
 * density of its last block, and arrives at the seam (meeting_arrive):
 * the side that arrives last does the densities of both sides' last
 * blocks and the pair loops that need them, while the first goes on (no
 * barrier: the region's end is the threads' only meeting after its
 * start). sweep->after once per block's pair loop, in no set order, by
 * either thread. Returns 1 if the side abandoned its sweep (by ahead, a
 * stencil wider than max_width < STENCIL_BLOCK, or x out of order), or
 * if it did the seam and the pair had abandoned; else 0. Whether the pair
 * abandoned is *sweep->abandoned after the region. A side that returns 1
 * may have blocks it took and did not predict: the caller's to predict. */
struct meeting;
int derivs_meet(const struct params *par, struct particles *p,
                enum force_store store, const struct derivs_sweep *sweep,
                struct meeting *m, int side);

/* The spec's constant alpha (eqs. 8-9) on every real particle, when no
 * switch evolves it: the set-up puts it there, and a restart calls this
 * (the parameter may have been changed since the snapshot). */
void derivs_set_constant_alpha(const struct params *par, struct particles *p);

/* The first real particle whose x, h, rho, u, P, cs or a is non-finite,
 * or whose h, rho or cs is not positive (nor u or P, if adiabatic), with
 * P and cs from the equation of state for its rho and u now. */
struct derivs_failure {
  int index;            /* slot in the arrays, -1 if none */
  int id;               /* the particle's id */
  const char *quantity; /* "rho", "h", ... */
  double value;
};
struct derivs_failure derivs_check(const struct params *par,
                                   const struct particles *p);

/* The fast test of particles [start, end), on the calling thread, in two
 * vectorised parts, each done while its quantities are in cache: x, h
 * and rho as the density step makes them (derivs records it per block in
 * p->state_healthy), then u (the array given: the corrector's, before
 * it trades places with p->u), a, and P and cs from rho and u, after the
 * corrector. derivs_check() finds no failure among them iff both return
 * 1. */
int derivs_state_healthy(const struct particles *p, int start, int end);
int derivs_step_healthy(const struct params *par, const struct particles *p,
                        const double *u, int start, int end);

#endif
