/* When to run a particle loop with OpenMP. Below this many particles the
 * fork/join cost exceeds the work (and on shared cores spinning threads can
 * stall each other), so small problems run on one thread. The loops are
 * gathers, so the results are bitwise the same either way. */
#ifndef SPH_PARALLEL_H
#define SPH_PARALLEL_H

#define PARALLEL_MIN_PARTICLES 4096

/* The threads of the parallel region the caller is in, and its own
 * number among them (1 and 0 outside one, or without OpenMP). */
#ifdef _OPENMP
#include <omp.h>
static inline int parallel_threads(void) { return omp_get_num_threads(); }
static inline int parallel_thread(void) { return omp_get_thread_num(); }
/* Wall-clock seconds from some fixed time (0 without OpenMP). */
static inline double parallel_seconds(void) { return omp_get_wtime(); }
/* The most threads a parallel region opened now would have. */
static inline int parallel_most_threads(void) { return omp_get_max_threads(); }
#else
static inline int parallel_threads(void) { return 1; }
static inline int parallel_thread(void) { return 0; }
static inline double parallel_seconds(void) { return 0.0; }
static inline int parallel_most_threads(void) { return 1; }
#endif

/* Thread t of threads' share [*start, *end) of items [0, n), cut at
 * multiples of block: the shares are contiguous and in thread order, and
 * their numbers of blocks differ by at most one (tests/test_share.c). */
static inline void parallel_share_of(int n, int block, int t, int threads,
                                     int *start, int *end) {
  const long blocks = (n + block - 1) / block;
  const long first = blocks * t / threads, stop = blocks * (t + 1) / threads;
  *start = (int)(first * block);
  *end = stop * block < n ? (int)(stop * block) : n;
}

/* The calling thread's share. The passes of a step (the predictor, the
 * sweep of density and pair loop, the end of the step) all cut the
 * particles one way, in blocks of STENCIL_BLOCK, so that each thread works
 * on the same particles in every pass and finds them in its own caches:
 * on this machine a cache line takes about 450 ns to go from one core to
 * the other and back (make bench-pingpong). This even cut is the one of
 * steps in several regions; a step in one region moves its cut with the
 * threads' speeds (shares.h). */
static inline void parallel_share(int n, int block, int *start, int *end) {
  parallel_share_of(n, block, parallel_thread(), parallel_threads(), start,
                    end);
}

#endif
