#include "sph/meeting.h"

void meeting_start(struct meeting *m, int nblocks, int seam) {
  const int held = seam >= 0 && seam <= nblocks;
  m->nblocks = nblocks;
  m->most[0] = held ? seam : nblocks;
  m->most[1] = held ? nblocks - seam : nblocks;
  m->asked = 0;
}

int meeting_take(struct meeting *m, int side, int taken, int all) {
  long asked;
#pragma omp atomic read
  asked = m->asked;
  const long left = m->nblocks - asked, room = m->most[side] - taken;
  long want = all ? room : (left > 4 ? left / 4 : 1);
  want = want < room ? want : room;
  if (want < 1 || left < 1)
    return 0;
  long before;
#pragma omp atomic capture
  {
    before = m->asked;
    m->asked += want;
  }
  const long got = m->nblocks - before; /* what was left when asked */
  return (int)(got < 0 ? 0 : got < want ? got : want);
}

int meeting_seam(const struct meeting *m, int side, int taken) {
  return side == 0 ? taken : m->nblocks - taken;
}
