/* The core's clock while it runs vector floating-point adds: one chain of
 * dependent adds (each waits for the last), timed, at 4 cycles per add
 * (the latency of an FP add on Intel's Skylake family: an assumption, so
 * the figure is an estimate). Built three ways by `make bench-clock`:
 * 512-bit vectors (the code's ARCH), 256-bit, and scalar; on CPUs that
 * slow their clock for wide vectors the three differ. */
#include <stdio.h>
#include <time.h>

#ifndef PROBE_LANES
#define PROBE_LANES 8
#endif

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void) {
  enum { ADD_LATENCY_CYCLES = 4 };
  const long iterations = 200000000;
  double a[PROBE_LANES];
  for (int l = 0; l < PROBE_LANES; l++)
    a[l] = 1.0 + 1e-9 * l;
  const double t0 = now();
  for (long it = 0; it < iterations; it++)
#pragma omp simd
    for (int l = 0; l < PROBE_LANES; l++)
      a[l] = a[l] + 1e-12; /* no reassociation: each add waits */
  const double seconds = now() - t0;
  double check = 0.0;
  for (int l = 0; l < PROBE_LANES; l++)
    check += a[l];
  printf("%s: %.3f ns per dependent add, about %.2f GHz (at %d cycles per "
         "add; check %.6f)\n",
         PROBE_NAME, 1e9 * seconds / iterations,
         ADD_LATENCY_CYCLES * iterations / seconds * 1e-9,
         (int)ADD_LATENCY_CYCLES, check);
  return 0;
}
