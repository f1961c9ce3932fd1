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
#else
static inline int parallel_threads(void) { return 1; }
static inline int parallel_thread(void) { return 0; }
#endif

#endif
