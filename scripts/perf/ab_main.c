/* `make ab`: steps of revisions A and B alternating in one process (see
 * scripts/perf/ab.sh). Prints the medians and the quartiles of the ratio. */
#include <stdio.h>
#include <stdlib.h>

void *A_ab_setup(const char *, const char *, const char *, int, int, char **);
double A_ab_step(void *);
int A_ab_particles(void *);
void *B_ab_setup(const char *, const char *, const char *, int, int, char **);
double B_ab_step(void *);
int B_ab_particles(void *);

static int by_value(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv) {
  if (argc < 6) {
    fprintf(stderr, "usage: ab SOD_IN DXLEFT NMAX CALLS STEPS [KEY=VALUE ...]\n");
    return 2;
  }
  const int calls = atoi(argv[4]), steps = atoi(argv[5]);
  if (calls < 4) {
    fprintf(stderr, "ab: CALLS must be at least 4\n");
    return 2;
  }
  /* the words after STEPS: the option set both sides run (AB_WORDS) */
  void *a = A_ab_setup(argv[1], argv[2], argv[3], steps, argc - 6, argv + 6);
  void *b = B_ab_setup(argv[1], argv[2], argv[3], steps, argc - 6, argv + 6);
  const double n = A_ab_particles(a);
  if (B_ab_particles(b) != A_ab_particles(a)) {
    fprintf(stderr, "ab: A set up %d particles and B %d: not the same run\n",
            A_ab_particles(a), B_ab_particles(b));
    return 3;
  }
  double *ta = malloc(calls * sizeof *ta), *tb = malloc(calls * sizeof *tb);
  double *ratio = malloc(calls * sizeof *ratio);
  if (!ta || !tb || !ratio)
    return 3;
  for (int k = 0; k < calls; k++) { /* B first, then A first: no order bias */
    if (k % 2) {
      ta[k] = A_ab_step(a);
      tb[k] = B_ab_step(b);
    } else {
      tb[k] = B_ab_step(b);
      ta[k] = A_ab_step(a);
    }
    ratio[k] = tb[k] / ta[k];
  }
  qsort(ta, calls, sizeof *ta, by_value);
  qsort(tb, calls, sizeof *tb, by_value);
  qsort(ratio, calls, sizeof *ratio, by_value);
  printf("n = %.0f, %d steps each: A median %.2f (min %.2f), B median %.2f "
         "(min %.2f) ns/particle/step; B/A median %.4f (quartiles %.4f, "
         "%.4f)\n",
         n, calls, ta[calls / 2] / n * 1e9, ta[0] / n * 1e9,
         tb[calls / 2] / n * 1e9, tb[0] / n * 1e9, ratio[calls / 2],
         ratio[calls / 4], ratio[3 * calls / 4]);
  return 0;
}
