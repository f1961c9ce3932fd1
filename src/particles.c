#include "sph/particles.h"

#include "sph/diag.h"
#include "sph/memory.h"
#include "sph/parallel.h"
#include "sph/stencil.h"
#include "sph/timestep.h"

#include <stdlib.h>
#include <string.h>

/* Every per-particle array, declared once: allocation, copies and sorting
 * all walk these tables. */
static const size_t DOUBLE_FIELDS[] = {
    offsetof(struct particles, x),     offsetof(struct particles, v),
    offsetof(struct particles, m),     offsetof(struct particles, h),
    offsetof(struct particles, rho),   offsetof(struct particles, u),
    offsetof(struct particles, P),     offsetof(struct particles, cs),
    offsetof(struct particles, a),     offsetof(struct particles, dudt),
    offsetof(struct particles, a0),    offsetof(struct particles, dudt0),
    offsetof(struct particles, vsig),  offsetof(struct particles, reach_lo),
    offsetof(struct particles, reach_hi), offsetof(struct particles, hinv),
    offsetof(struct particles, omega),    offsetof(struct particles, alpha),
    offsetof(struct particles, dalpha),   offsetof(struct particles, dalpha0),
    offsetof(struct particles, divv),     offsetof(struct particles, divv0),
};
/* The per-block int arrays (particles.h), one int per stencil block. */
static const size_t BLOCK_FIELDS[] = {
    offsetof(struct particles, gather_width),
    offsetof(struct particles, pair_width),
    offsetof(struct particles, density_far),
    offsetof(struct particles, pair_far),
};
static const size_t INT_FIELDS[] = {
    offsetof(struct particles, type),
    offsetof(struct particles, id),
    offsetof(struct particles, ghost_of),
};
enum {
  NDOUBLE = sizeof DOUBLE_FIELDS / sizeof DOUBLE_FIELDS[0],
  NINT = sizeof INT_FIELDS / sizeof INT_FIELDS[0],
  NBLOCKFIELDS = sizeof BLOCK_FIELDS / sizeof BLOCK_FIELDS[0]
};

static double **double_field(struct particles *p, int k) {
  return (double **)((char *)p + DOUBLE_FIELDS[k]);
}
static int **int_field(struct particles *p, int k) {
  return (int **)((char *)p + INT_FIELDS[k]);
}
static int **block_field(struct particles *p, int k) {
  return (int **)((char *)p + BLOCK_FIELDS[k]);
}

int particles_alloc(struct particles *p, int capacity) {
  memset(p, 0, sizeof *p);
  p->capacity = capacity;
  const size_t size = (size_t)capacity;
  int ok = 1;
  for (int k = 0; k < NDOUBLE; k++)
    ok &= (*double_field(p, k) = memory_zeroed(size, sizeof(double))) != NULL;
  for (int k = 0; k < NINT; k++)
    ok &= (*int_field(p, k) = memory_zeroed(size, sizeof(int))) != NULL;
  const size_t nblocks = (size_t)stencil_blocks(capacity) + 1; /* never 0 */
  for (int k = 0; k < NBLOCKFIELDS; k++)
    ok &= (*block_field(p, k) = calloc(nblocks, sizeof(int))) != NULL;
  ok &= (p->timestep_rates = calloc(nblocks, sizeof *p->timestep_rates)) !=
        NULL;
  ok &= (p->boundary_power = calloc(nblocks, sizeof(double))) != NULL;
  const size_t ndiag = (size_t)capacity / DIAG_BLOCK + 1; /* never 0 */
  ok &= (p->block_sums = calloc(ndiag, sizeof *p->block_sums)) != NULL;
  if (!ok) {
    particles_free(p);
    return -1;
  }
  return 0;
}

void particles_free(struct particles *p) {
  const size_t size = (size_t)p->capacity;
  for (int k = 0; k < NDOUBLE; k++) {
    memory_release(*double_field(p, k), size, sizeof(double));
    *double_field(p, k) = NULL;
  }
  for (int k = 0; k < NINT; k++) {
    memory_release(*int_field(p, k), size, sizeof(int));
    *int_field(p, k) = NULL;
  }
  for (int k = 0; k < NBLOCKFIELDS; k++) {
    free(*block_field(p, k));
    *block_field(p, k) = NULL;
  }
  free(p->timestep_rates);
  free(p->boundary_power);
  free(p->block_sums);
  p->timestep_rates = NULL;
  p->boundary_power = NULL;
  p->block_sums = NULL;
}

void particles_touch_rates(struct particles *p, int evolve_alpha) {
  double *const rates[] = {p->a0, p->dudt0, p->divv0, p->dalpha0};
  const int count = evolve_alpha ? 4 : 3;
  for (int k = 0; k < count; k++)
    memory_touch(rates[k], (size_t)p->n * sizeof(double));
}

void particles_copy(struct particles *p, int dst, int src) {
  for (int k = 0; k < NDOUBLE; k++)
    (*double_field(p, k))[dst] = (*double_field(p, k))[src];
  for (int k = 0; k < NINT; k++)
    (*int_field(p, k))[dst] = (*int_field(p, k))[src];
}

/* Moves particle i down to slot j < i, shifting [j, i) up by one. */
static void move_down(struct particles *p, int i, int j) {
  for (int k = 0; k < NDOUBLE; k++) {
    double *f = *double_field(p, k);
    const double saved = f[i];
    memmove(f + j + 1, f + j, (size_t)(i - j) * sizeof *f);
    f[j] = saved;
  }
  for (int k = 0; k < NINT; k++) {
    int *f = *int_field(p, k);
    const int saved = f[i];
    memmove(f + j + 1, f + j, (size_t)(i - j) * sizeof *f);
    f[j] = saved;
  }
}

int particles_out_of_order(const struct particles *p, int start, int end) {
  const double *restrict x = p->x;
  double in_order = 1.0; /* 1.0 or 0.0: a double, so that it vectorises */
#pragma omp simd reduction(min : in_order)
  for (int i = start + 1; i < end; i++) {
    const double ok = x[i] < x[i - 1] ? 0.0 : 1.0;
    in_order = ok < in_order ? ok : in_order;
  }
  return !(in_order > 0.0);
}

/* 1 if the real particles are in order of x (a parallel scan: between
 * steps they nearly always are, and then nothing else is done). The
 * chunks overlap by one particle, so that every pair is checked. */
static int sorted(const struct particles *p) {
  const int n = p->n, chunk = PARTICLES_ORDER_CHUNK;
  int disorder = 0;
#pragma omp parallel for schedule(static) reduction(| : disorder) \
    if (n >= PARALLEL_MIN_PARTICLES)
  for (int start = 0; start < n; start += chunk)
    disorder |= particles_out_of_order(p, start > 0 ? start - 1 : 0,
                                       start + chunk < n ? start + chunk : n);
  return !disorder;
}

int particles_sort(struct particles *p) {
  const int known_in_order = p->x_in_order;
  p->x_in_order = 0; /* trusted once: x may move before the next call */
  if (known_in_order || sorted(p))
    return 0;
  int moved = 0;
  for (int i = 1; i < p->n; i++) {
    if (!(p->x[i] < p->x[i - 1]))
      continue;
    int j = i - 1;
    while (j > 0 && p->x[i] < p->x[j - 1])
      j--;
    move_down(p, i, j);
    moved++;
  }
  return moved;
}

void particles_set_hinv(struct particles *p) {
  for (int i = 0; i < p->n; i++)
    p->hinv[i] = 1.0 / p->h[i];
}

double particles_max_h(const struct particles *p) {
  double hmax = 0.0;
  for (int i = 0; i < p->n; i++)
    hmax = p->h[i] > hmax ? p->h[i] : hmax;
  return hmax;
}

int particles_count_gas(const struct particles *p) {
  int count = 0;
  for (int i = 0; i < p->n; i++)
    count += p->type[i] == PARTICLE_GAS;
  return count;
}
