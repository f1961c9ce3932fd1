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
};
enum { NCOLUMNS = sizeof COLUMNS / sizeof COLUMNS[0] };

/* Sums over fixed blocks of particles, each summed in order, then the
 * blocks in order: the same rounding on any number of threads. */
enum { DIAG_BLOCK = 4096 };

struct diag_sums {
  double ekin, etherm, px, rhomax;
};

static struct diag_sums block_sums(const struct particles *p, int start,
                                   int end) {
  struct diag_sums s = {0.0, 0.0, 0.0, 0.0};
  for (int i = start; i < end; i++) {
    s.ekin += 0.5 * p->m[i] * p->v[i] * p->v[i];
    s.etherm += p->m[i] * p->u[i];
    s.px += p->m[i] * p->v[i];
    s.rhomax = p->rho[i] > s.rhomax ? p->rho[i] : s.rhomax;
  }
  return s;
}

struct diag_row diag_compute(const struct particles *p, long step, double t,
                             double dt) {
  struct diag_row row = {(double)step, t, dt, 0.0, 0.0, 0.0, 0.0, 0.0};
  const int nblocks = (p->n + DIAG_BLOCK - 1) / DIAG_BLOCK;
  for (int first = 0; first < nblocks; first += 64) {
    struct diag_sums sums[64];
    const int count = nblocks - first < 64 ? nblocks - first : 64;
#pragma omp parallel for schedule(static) if (count > 1)
    for (int b = 0; b < count; b++) {
      const int start = (first + b) * DIAG_BLOCK;
      const int end = start + DIAG_BLOCK < p->n ? start + DIAG_BLOCK : p->n;
      sums[b] = block_sums(p, start, end);
    }
    for (int b = 0; b < count; b++) {
      row.ekin += sums[b].ekin;
      row.etherm += sums[b].etherm;
      row.px += sums[b].px;
      row.rhomax = sums[b].rhomax > row.rhomax ? sums[b].rhomax : row.rhomax;
    }
  }
  row.etot = row.ekin + row.etherm;
  return row;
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
