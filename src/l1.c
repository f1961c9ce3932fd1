/* L1 errors against an exact solution, in a window (l1.h). */
#include "sph/l1.h"

#include <math.h>

void l1_window(const struct params *par, double *lo, double *hi) {
  *lo = par->l1xmin > par->xmin ? par->l1xmin : par->xmin;
  *hi = par->l1xmax < par->xmax ? par->l1xmax : par->xmax;
}

struct l1_errors l1_measure(const struct params *par,
                            const struct particles *p,
                            const struct exact_fields *exact) {
  struct l1_errors e = {0};
  l1_window(par, &e.lo, &e.hi);
  /* The particles are taken in [l1xmin, l1xmax] as given: by default
   * every gas particle, one that has left the domain included (as the spec's
   * L1 is); the window clipped to the domain is the volume form's length. */
  for (int i = 0; i < p->n; i++) {
    if (p->type[i] != PARTICLE_GAS || p->x[i] < par->l1xmin ||
        p->x[i] > par->l1xmax)
      continue;
    const double d_rho = fabs(p->rho[i] - exact->rho[i]);
    const double d_v = fabs(p->v[i] - exact->v[i]);
    const double d_P = fabs(p->P[i] - exact->P[i]);
    const double volume = p->m[i] / p->rho[i];
    e.rho += d_rho;
    e.v += d_v;
    e.P += d_P;
    e.vol_rho += d_rho * volume;
    e.vol_v += d_v * volume;
    e.vol_P += d_P * volume;
    e.count++;
  }
  if (e.count) {
    e.rho /= e.count;
    e.v /= e.count;
    e.P /= e.count;
  }
  const double length = e.hi - e.lo;
  e.vol_rho /= length;
  e.vol_v /= length;
  e.vol_P /= length;
  return e;
}
