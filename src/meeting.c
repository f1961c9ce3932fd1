#include "sph/meeting.h"

void meeting_start(struct meeting *m, int nblocks, int seam) {
  const int held = seam >= 0 && seam <= nblocks;
  m->nblocks = nblocks;
  m->most[0] = held ? seam : nblocks;
  m->most[1] = held ? nblocks - seam : nblocks;
  m->taken[0] = m->taken[1] = 0;
  m->asked = 0;
  m->last[0] = m->last[1] = -1;
  m->arrived = 0;
}

int meeting_take(struct meeting *m, int side, int want) {
  const int room = m->most[side] - m->taken[side];
  want = want < room ? want : room;
  if (want < 1 || meeting_left(m) < 1)
    return 0;
  long before;
#pragma omp atomic capture
  {
    before = m->asked;
    m->asked += want;
  }
  const long left = m->nblocks - before; /* when asked */
  const int got = (int)(left < 0 ? 0 : left < want ? left : want);
  m->taken[side] += got;
  return got;
}

int meeting_has(const struct meeting *m, int side, int b) {
  return side == 0 ? b < m->taken[0] : b >= m->nblocks - m->taken[1];
}

int meeting_left(struct meeting *m) {
  long asked;
#pragma omp atomic read
  asked = m->asked;
  return asked < m->nblocks ? (int)(m->nblocks - asked) : 0;
}

int meeting_chunk_up(int left) {
  const int quarter = left / 4;
  return quarter < 1 ? 1 : quarter > 64 ? 64 : quarter;
}

int meeting_chunk_down(int left) {
  int chunk = 64;
  while (chunk > 1 && left < 4 * chunk)
    chunk /= 4;
  return chunk;
}

int meeting_arrive(struct meeting *m, int team) {
  int before;
#pragma omp flush
#pragma omp atomic capture
  before = m->arrived++;
#pragma omp flush
  return before == team - 1;
}

int meeting_seam(const struct meeting *m) { return m->taken[0]; }
