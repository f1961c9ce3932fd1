/* The particle arrays' allocator (memory.h): small arrays from calloc,
 * large ones mapped on their own at a huge-page boundary; both zeroed,
 * writable to their last element, and released. */
#include "sph/memory.h"

#include "check.h"

#include <stdint.h>

/* 1 if every one of count doubles is zero. */
static int all_zero(const double *a, size_t count) {
  for (size_t i = 0; i < count; i++)
    if (a[i] != 0.0)
      return 0;
  return 1;
}

/* Allocates count doubles, checks them, writes them all, releases them. */
static void check_array(struct check_tally *t, size_t count, int mapped) {
  double *a = memory_zeroed(count, sizeof(double));
  char label[96];
  snprintf(label, sizeof label, "%zu doubles: allocated", count);
  if (!check_true(t, label, a != NULL))
    return;
  snprintf(label, sizeof label, "%zu doubles: zero", count);
  check_true(t, label, all_zero(a, count));
  if (mapped) {
    snprintf(label, sizeof label, "%zu doubles: at a huge-page boundary",
             count);
    check_true(t, label, (uintptr_t)a % MEMORY_HUGE_PAGE == 0);
  }
  for (size_t i = 0; i < count; i++) /* every element is ours to write */
    a[i] = (double)i;
  snprintf(label, sizeof label, "%zu doubles: last element kept", count);
  check_true(t, label, a[count - 1] == (double)(count - 1));
  memory_release(a, count, sizeof(double));
}

int main(void) {
  struct check_tally t = {0, 0};
  const size_t per_page = MEMORY_HUGE_PAGE / sizeof(double);
  check_array(&t, 1000, 0);                /* calloc */
  check_array(&t, per_page - 1, 0);        /* just below: calloc */
  check_array(&t, per_page, 1);            /* exactly one huge page */
  check_array(&t, 3 * per_page + 17, 1);   /* a part page at the end */
  memory_release(NULL, 10, sizeof(double)); /* like free(NULL) */
  return check_summary(&t, "test_memory");
}
