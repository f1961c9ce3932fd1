/* The claims of a pair of threads that sweep a step's blocks towards each
 * other (integrate.c): side 0 from the first block upwards, side 1 from
 * the last downwards, each taking blocks in chunks until none are left.
 * They then meet wherever their speeds took them, so that neither waits
 * for the other for more than about a block, however the host shares its
 * vCPUs out in the step (a cut set from the last step cannot do that:
 * README, "What is left"). The chunks shrink as the blocks left do: the
 * count they share is one cache line, which takes about 0.5 us to go from
 * one core to the other (make bench-pingpong), against about 8 us for a
 * block of a step. */
#ifndef SPH_MEETING_H
#define SPH_MEETING_H

struct meeting {
  int nblocks;
  int most[2]; /* the most blocks side 0 and side 1 may take */
  long asked;  /* blocks asked for by both sides so far (atomic); past
                  nblocks once they are all taken */
};

/* A meeting over nblocks, where the sides take what they can (seam < 0),
 * or where side 0 takes exactly blocks [0, seam) and side 1 the rest (a
 * seam held for tests, 0 <= seam <= nblocks). */
void meeting_start(struct meeting *m, int nblocks, int seam);

/* For side (0 or 1), which has taken `taken` blocks: takes a chunk of the
 * blocks left (about a quarter of them, at least one), or all that are
 * left with all, and returns how many it got: the side's next blocks in
 * its direction. 0 once the side may take no more. With both sides
 * calling it at once, no block goes to both, and once both have got 0
 * every block has gone to one of them. */
int meeting_take(struct meeting *m, int side, int taken, int all);

/* Where the sides met (side 0 has blocks [0, seam)), from one side's
 * count once it has got 0 from meeting_take (none abandoned). */
int meeting_seam(const struct meeting *m, int side, int taken);

#endif
