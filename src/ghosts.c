#include "sph/ghosts.h"

#include "sph/error.h"
#include "sph/kernel.h"

void ghosts_wrap(struct particles *p, double xmin, double xmax) {
  const double length = xmax - xmin;
  p->x_in_order = 0; /* a wrapped particle changes places */
  for (int i = 0; i < p->n; i++) {
    if (p->x[i] >= xmax)
      p->x[i] -= length;
    else if (p->x[i] < xmin)
      p->x[i] += length;
  }
}

/* Ghost g of real particle src: shifted by `shift` (periodic), or its
 * mirror image x -> 2 wall - x, v -> -v (a reflecting wall). */
static void add_ghost(struct particles *p, int src, double shift) {
  const int g = p->n + p->nghost++;
  particles_copy(p, g, src);
  p->x[g] += shift;
  p->ghost_of[g] = src;
}

static void add_mirror(struct particles *p, int src, double wall) {
  const int g = p->n + p->nghost++;
  particles_copy(p, g, src);
  p->x[g] = 2.0 * wall - p->x[src];
  p->v[g] = -p->v[src];
  p->ghost_of[g] = src;
}

static int no_room(const struct particles *p, int count, const char *kind) {
  return error_report("key 'nmax': value %d has no room for %d %s ghosts "
                      "beside n = %d real particles (set nmax >= %d)",
                      p->capacity, count, kind, p->n, p->n + count);
}

/* Mirror ghosts for walls at xmin and xmax: the images of the real
 * particles within the kernel's reach of a wall, in increasing x (the left
 * wall's images of particles k = last ... 0, then the right wall's). */
static int mirrors_update(struct particles *p, double xmin, double xmax) {
  const int n = p->n;
  const double reach = p->support * particles_max_h(p);
  if (p->x[0] < xmin || p->x[n - 1] > xmax) {
    const int i = p->x[0] < xmin ? 0 : n - 1;
    return error_report("particle id %d (x = %.10g) has gone through the "
                        "wall at x = %g (boundary = wall)",
                        p->id[i], p->x[i], p->x[0] < xmin ? xmin : xmax);
  }
  int left = 0; /* images 2 xmin - x_k within reach of x[0] */
  while (left < n && p->x[left] + p->x[0] - 2.0 * xmin < reach)
    left++;
  int right = 0; /* images 2 xmax - x_k within reach of x[n-1] */
  while (right < n && 2.0 * xmax - p->x[n - 1 - right] - p->x[n - 1] < reach)
    right++;
  if (n + left + right > p->capacity)
    return no_room(p, left + right, "mirror");
  p->nghost = 0;
  for (int k = left - 1; k >= 0; k--)
    add_mirror(p, k, xmin);
  for (int k = n - 1; k >= n - right; k--)
    add_mirror(p, k, xmax);
  return 0;
}

int ghosts_update(struct particles *p, double xmin, double xmax) {
  if (p->ghost_mirror)
    return mirrors_update(p, xmin, xmax);
  const int n = p->n;
  const double length = xmax - xmin;
  const double reach = p->support * particles_max_h(p);
  /* A ghost at x_k +/- L matters only if some real particle is within
   * reach; the extreme real particles are x[0] and x[n-1]. */
  int first_left = n;
  while (first_left > 0 && p->x[first_left - 1] - length > p->x[0] - reach)
    first_left--;
  int end_right = 0;
  while (end_right < n && p->x[end_right] + length < p->x[n - 1] + reach)
    end_right++;
  const int count = (n - first_left) + end_right;
  if (first_left == 0 || end_right == n)
    return error_report("the periodic box (length %g) is shorter than the "
                        "kernel's reach 2h = %g; use more particles or a "
                        "smaller hfac",
                        length, reach);
  if (n + count > p->capacity)
    return no_room(p, count, "periodic");
  p->nghost = 0;
  for (int k = first_left; k < n; k++)
    add_ghost(p, k, -length);
  for (int k = 0; k < end_right; k++)
    add_ghost(p, k, +length);
  return 0;
}

void ghosts_refresh(struct particles *p) {
  for (int g = p->n; g < p->n + p->nghost; g++) {
    const double x = p->x[g];
    const int src = p->ghost_of[g];
    particles_copy(p, g, src);
    p->x[g] = x;
    if (p->ghost_mirror)
      p->v[g] = -p->v[src];
    p->ghost_of[g] = src;
  }
}
