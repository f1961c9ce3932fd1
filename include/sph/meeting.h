/* The claims of a pair of threads that sweep a step's blocks towards each
 * other (derivs_meet): side 0 from the first block upwards, side 1 from
 * the last downwards, each taking blocks as its sweep needs them until
 * none are left. They then meet wherever their speeds took them, so that
 * neither waits for the other for more than about a block, however the
 * host shares its vCPUs out in the step (a cut set from the last step
 * cannot do that: README, "What is left"). The count of blocks asked for
 * is one cache line shared by the two cores, which takes about 0.5 us to
 * go from one to the other (make bench-pingpong), against about 8 us for
 * a block of a step: the sides take blocks in chunks, which shrink as the
 * blocks left do. */
#ifndef SPH_MEETING_H
#define SPH_MEETING_H

struct meeting {
  int nblocks;
  int most[2];  /* the most blocks side 0 and side 1 may take */
  int taken[2]; /* side 0 has blocks [0, taken[0]), side 1 the last
                   taken[1] (each written by its side only) */
  long asked;   /* blocks asked for by both sides so far (atomic); past
                   nblocks once they are all taken */
  int last[2];  /* each side's last block, once it has arrived (-1: none) */
  int arrived;  /* the sides at the seam (atomic) */
};

/* A meeting over nblocks, where the sides take what they can (seam < 0),
 * or where side 0 takes exactly blocks [0, seam) and side 1 the rest (a
 * seam held for tests, 0 <= seam <= nblocks). */
void meeting_start(struct meeting *m, int nblocks, int seam);

/* Side (0 or 1) takes up to `want` more blocks, its next ones from its
 * end, and returns how many it got: fewer once the blocks left run out
 * (or its most is reached), 0 after that. With both sides calling it at
 * once, no block goes to both, and once both have got 0 (or fewer than
 * they asked for) every block has gone to one of them. */
int meeting_take(struct meeting *m, int side, int want);

/* Whether side has block b. */
int meeting_has(const struct meeting *m, int side, int b);

/* The blocks neither side has asked for yet (as last seen). */
int meeting_left(struct meeting *m);

/* The sides' chunks for `left` blocks left: side 0's a quarter of them
 * (1 to 64 blocks); side 1's 64 blocks while at least 4 times as many are
 * left, then 16, 4 and 1 (each swept upwards, derivs_meet). */
int meeting_chunk_up(int left);
int meeting_chunk_down(int left);

/* A side arrives at the seam, in a team of `team` (1 or 2) threads:
 * returns 1 if it is the last to arrive, and then it sees all that the
 * others wrote before they arrived (a flush on each side of the count). */
int meeting_arrive(struct meeting *m, int team);

/* Where the sides met (side 0 has blocks [0, seam)), once both have got
 * all they will (none abandoned). */
int meeting_seam(const struct meeting *m);

#endif
