/* Neighbours as fixed index offsets, block by block.
 *
 * The real particles [0, n) are sorted in x, so the particles within a
 * reach R_i of particle i are all in [i - K, i + K] for a large enough
 * half-width K. The pair loops take the particles in blocks of
 * STENCIL_BLOCK with one K per block and, for each offset k in [-K, K],
 * run one loop over the block's particles i (pairs i, i + k): a loop of
 * fixed length that the compiler vectorises across particles, with no
 * search and no data-dependent branch. A particle beyond the kernel's
 * support adds an exact zero (the kernels are clamped to zero there), so
 * every sum is the same, bit for bit, for any K that covers the
 * neighbours: K sets only the cost. */
#ifndef SPH_STENCIL_H
#define SPH_STENCIL_H

enum { STENCIL_BLOCK = 256 };

static inline int stencil_blocks(int n) {
  return (n + STENCIL_BLOCK - 1) / STENCIL_BLOCK;
}

/* 1 if every i in [start, end) has all j with |x_i - x_j| < reach[i - start]
 * inside [i - K, i + K] (x sorted, n particles). */
int stencil_covers(const double *x, int n, int start, int end,
                   const double *reach, int K);

/* The smallest K >= 0 that covers [start, end), searched from guess
 * (O(1) checks when the guess is right or off by one). */
int stencil_half_width(const double *x, int n, int start, int end,
                       const double *reach, int guess);

/* The half-width of the pair loop of every block b: covers every j with
 * |x_i - x_j| < support max(h_i, h_j) for i in b, given each block's
 * half-width for its own h (gather_width, from stencil_half_width). */
void stencil_pair_widths(const int *gather_width, int nblocks,
                         int *pair_width);

#endif
