/* The predictor's check of the order of x (integrate.c, in chunks of
 * PARTICLES_ORDER_CHUNK particles) and the sort it lets particles_sort
 * skip: a particle pushed past its right-hand neighbour, inside a chunk
 * and across each chunk boundary, must come out of the step sorted, with
 * the same set of particles; a step with nothing crossing leaves them in
 * their order. particles_sort's own scan (used when the predictor did not
 * check, as with periodic ghosts) must find a swapped pair at a boundary
 * of its chunks too. */
#include "sph/integrate.h"

#include "check.h"
#include "sim.h"

enum { CHUNK = PARTICLES_ORDER_CHUNK };

static int x_sorted(const struct particles *p) {
  for (int i = 1; i < p->n; i++)
    if (p->x[i] < p->x[i - 1])
      return 0;
  return 1;
}

/* Particle `left` is given the velocity that takes it 1.5 gaps to the
 * right in one step of dt: past particle left + 1, short of left + 2. */
static int step_with_crossing(int left, int *moved_id) {
  struct params par;
  struct particles p;
  const struct problem *prob =
      SIM_START(&par, &p, "problem=shocktube", "xmin=-0.5", "xmax=0.5",
                "dxleft=3e-5", "nmax=20000",
                "eos=adiabatic", "nbound=6");
  const double dt = 1e-9;
  int ok = 1;
  if (left >= 0) {
    const double gap = p.x[left + 1] - p.x[left];
    p.v[left] = 1.5 * gap / dt;
    *moved_id = p.id[left];
  }
  long id_sum = 0, id_sum_after = 0;
  for (int i = 0; i < p.n; i++)
    id_sum += p.id[i];
  if (integrate_step(&par, prob, &p, dt) != 0)
    ok = 0;
  for (int i = 0; i < p.n; i++)
    id_sum_after += p.id[i];
  ok = ok && x_sorted(&p) && id_sum == id_sum_after;
  if (left >= 0) /* the moved particle is now one place to the right */
    ok = ok && p.id[left + 1] == *moved_id;
  else /* nothing crossed: every particle kept its place */
    for (int i = 0; i < p.n && ok; i++)
      ok = p.id[i] == i;
  particles_free(&p);
  return ok;
}

/* Particles `left` and `left` + 1 trade places, then particles_sort with
 * no word from the predictor: sorted again, and one particle moved. */
static int sort_finds_swap(int left) {
  struct params par;
  struct particles p;
  SIM_START(&par, &p, "problem=shocktube", "xmin=-0.5", "xmax=0.5",
            "dxleft=3e-5", "nmax=20000", "eos=adiabatic", "nbound=6");
  const double x = p.x[left];
  p.x[left] = p.x[left + 1];
  p.x[left + 1] = x;
  p.x_in_order = 0;
  const int moved = particles_sort(&p);
  const int ok = moved == 1 && x_sorted(&p);
  particles_free(&p);
  return ok;
}

int main(void) {
  struct check_tally t = {0, 0};
  int id = -1;
  check_true(&t, "a step with no crossing keeps every particle's place",
             step_with_crossing(-1, &id));
  const int cases[] = {100, CHUNK - 1, 2 * CHUNK - 1, 3 * CHUNK - 1};
  const char *names[] = {
      "a crossing inside the first chunk is sorted",
      "a crossing at the first chunk boundary is sorted",
      "a crossing at the second chunk boundary is sorted",
      "a crossing at the third chunk boundary is sorted"};
  for (int k = 0; k < 4; k++)
    check_true(&t, names[k], step_with_crossing(cases[k], &id));
  check_true(&t, "the sort's scan finds a swap at its chunk boundary",
             sort_finds_swap(CHUNK - 1));
  check_true(&t, "the sort's scan finds a swap inside a chunk",
             sort_finds_swap(CHUNK + 7));
  return check_summary(&t, "test_order");
}
