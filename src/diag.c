#include "sph/diag.h"

#include <stddef.h>

static const struct {
  const char *name;
  size_t offset;
} COLUMNS[] = {
    {"step", offsetof(struct diag_row, step)},
    {"t", offsetof(struct diag_row, t)},
    {"dt", offsetof(struct diag_row, dt)},
    {"ekin", offsetof(struct diag_row, ekin)},
    {"etherm", offsetof(struct diag_row, etherm)},
    {"etot", offsetof(struct diag_row, etot)},
    {"px", offsetof(struct diag_row, px)},
    {"rhomax", offsetof(struct diag_row, rhomax)},
    {"ebound", offsetof(struct diag_row, ebound)},
};
enum { NCOLUMNS = sizeof COLUMNS / sizeof COLUMNS[0] };

/* Within a block of particles, particle i goes to lane (i - start) %
 * DIAG_LANES, each lane sums in order and the lanes are added in order:
 * the same rounding for any vector width (the lanes are in the source,
 * not chosen by the compiler), and a loop that vectorises. */
enum { DIAG_LANES = 8 };

static inline void lane_add(const double *restrict m, const double *restrict v,
                            const double *restrict u, const double *restrict rho,
                            int i, int l, double *restrict ekin,
                            double *restrict etherm, double *restrict px,
                            double *restrict rhomax) {
  ekin[l] += 0.5 * m[i] * v[i] * v[i];
  etherm[l] += m[i] * u[i];
  px[l] += m[i] * v[i];
  rhomax[l] = rho[i] > rhomax[l] ? rho[i] : rhomax[l];
}

struct diag_sums diag_sums_of(const struct particles *p, int start,
                              int end) {
  return diag_sums_of_arrays(p->m, p->v, p->u, p->rho, start, end);
}

struct diag_sums diag_sums_of_arrays(const double *restrict m,
                                     const double *restrict v,
                                     const double *restrict u,
                                     const double *restrict rho, int start,
                                     int end) {
  double ekin[DIAG_LANES] = {0.0}, etherm[DIAG_LANES] = {0.0};
  double px[DIAG_LANES] = {0.0}, rhomax[DIAG_LANES] = {0.0};
  const int whole = start + (end - start) / DIAG_LANES * DIAG_LANES;
  for (int first = start; first < whole; first += DIAG_LANES)
    for (int l = 0; l < DIAG_LANES; l++) /* a constant count: vectorises */
      lane_add(m, v, u, rho, first + l, l, ekin, etherm, px, rhomax);
  for (int i = whole; i < end; i++) /* the last few, into the first lanes */
    lane_add(m, v, u, rho, i, i - whole, ekin, etherm, px, rhomax);
  struct diag_sums s = {0.0, 0.0, 0.0, 0.0};
  for (int l = 0; l < DIAG_LANES; l++) {
    s.ekin += ekin[l];
    s.etherm += etherm[l];
    s.px += px[l];
    s.rhomax = rhomax[l] > s.rhomax ? rhomax[l] : s.rhomax;
  }
  return s;
}

struct diag_sums diag_sums_add(struct diag_sums total, struct diag_sums s) {
  total.ekin += s.ekin;
  total.etherm += s.etherm;
  total.px += s.px;
  total.rhomax = s.rhomax > total.rhomax ? s.rhomax : total.rhomax;
  return total;
}

struct diag_row diag_row_of(struct diag_sums s, long step, double t,
                            double dt) {
  const struct diag_row row = {(double)step, t,           dt,   s.ekin,
                               s.etherm,     s.ekin + s.etherm, s.px,
                               s.rhomax,     0.0};
  return row;
}

struct diag_row diag_compute(const struct particles *p, long step, double t,
                             double dt) {
  const int nblocks = (p->n + DIAG_BLOCK - 1) / DIAG_BLOCK;
  struct diag_sums total = {0.0, 0.0, 0.0, 0.0};
  for (int first = 0; first < nblocks; first += DIAG_CHUNK) {
    struct diag_sums sums[DIAG_CHUNK];
    const int count =
        nblocks - first < DIAG_CHUNK ? nblocks - first : DIAG_CHUNK;
#pragma omp parallel for schedule(static) if (count > 1)
    for (int b = 0; b < count; b++) {
      const int start = (first + b) * DIAG_BLOCK;
      const int end = start + DIAG_BLOCK < p->n ? start + DIAG_BLOCK : p->n;
      sums[b] = diag_sums_of(p, start, end);
    }
    for (int b = 0; b < count; b++)
      total = diag_sums_add(total, sums[b]);
  }
  return diag_row_of(total, step, t, dt);
}

void diag_write_header(FILE *out) {
  fputc('#', out);
  for (int c = 0; c < NCOLUMNS; c++)
    fprintf(out, " %s", COLUMNS[c].name);
  fputc('\n', out);
}

void diag_write_row(FILE *out, const struct diag_row *row) {
  for (int c = 0; c < NCOLUMNS; c++) {
    const double value = *(const double *)((const char *)row + COLUMNS[c].offset);
    fprintf(out, c == 0 ? "%.0f" : " %.17g", value);
  }
  fputc('\n', out);
}
