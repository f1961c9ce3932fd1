/* The kernels (spec step 4, and kernel = ... of the modern mode):
 * normalisation, gradient against a finite difference, W >= 0, compact
 * support, the step-4 routine returning W and dW/dr together, and the far
 * forms (bit for bit the full ones for q >= 1). */
#include "sph/kernel.h"

#include "check.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* int_{-R h}^{R h} W dx by 5-point Gauss-Legendre on each interval of width
 * h between the kernel's breakpoints (integers in q): exact for the
 * polynomial pieces (degree <= 9), so what is left is round-off. */
static double integral_of_w(int kind, double h) {
  static const double node[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                 0.5384693101056831, 0.9061798459386640};
  static const double weight[5] = {0.2369268850561891, 0.4786286704993665,
                                   0.5688888888888889, 0.4786286704993665,
                                   0.2369268850561891};
  double total = 0.0;
  for (int piece = 0; piece < (int)kernel_info(kind)->support; piece++)
    for (int k = 0; k < 5; k++) {
      const double r = h * (piece + 0.5 + 0.5 * node[k]);
      total += 0.5 * h * weight[k] * kernel_w_dw(kind, r, 1.0 / h).w;
    }
  return 2.0 * total;
}

static void check_kernel(struct check_tally *t, int kind) {
  const struct kernel_info *info = kernel_info(kind);
  char label[96];
  const double hs[] = {0.01, 1.0, 3.7};
  for (int k = 0; k < 3; k++) {
    snprintf(label, sizeof label, "%s: int W dx = 1 (h = %g)", info->name, hs[k]);
    check_close(t, label, integral_of_w(kind, hs[k]), 1.0, 1e-12);
  }
  /* dW/dr against a central difference of W; the step 1e-6 h leaves a
   * truncation error ~1e-12 h^-2, far below the tolerance 1e-7 h^-2. */
  const double h = 0.7, eps = 1e-6 * h, reach = info->support * h;
  double worst = 0.0, most_negative = 0.0, outside = 0.0;
  for (int i = 1; i < 600; i++) {
    const double r = i * 1.1 * reach / 600.0;
    const struct kernel_value kv = kernel_w_dw(kind, r, 1.0 / h);
    const double fd = (kernel_w_dw(kind, r + eps, 1.0 / h).w -
                       kernel_w_dw(kind, r - eps, 1.0 / h).w) / (2.0 * eps);
    worst = fmax(worst, fabs(fd - kv.dw) * h * h);
    most_negative = fmin(most_negative, kv.w);
    if (r >= reach)
      outside = fmax(outside, fabs(kv.w) + fabs(kv.dw));
  }
  snprintf(label, sizeof label, "%s: dW/dr = finite difference of W", info->name);
  check_close(t, label, worst, 0.0, 1e-7);
  snprintf(label, sizeof label, "%s: W >= 0 (most negative W)", info->name);
  check_close(t, label, most_negative, 0.0, 0.0);
  snprintf(label, sizeof label, "%s: W = dW = 0 beyond the support", info->name);
  check_close(t, label, outside, 0.0, 0.0);
  snprintf(label, sizeof label, "%s: dW/dr(0) = 0", info->name);
  check_close(t, label, kernel_w_dw(kind, 0.0, 1.0 / h).dw, 0.0, 1e-15);
}

/* The number of q in [1, 4] where far(q) and full(q) differ in any bit
 * (memcmp: -0 and +0 differ): the piece ends 1, 2, 3 and the doubles
 * beside them, the largest double, infinity and NaN, then a fine sweep. */
static int far_form_misses(double (*full)(double), double (*far)(double)) {
  const double ends[] = {1.0, nextafter(1.0, 2.0), nextafter(2.0, 1.0),
                         2.0, nextafter(2.0, 3.0), nextafter(3.0, 2.0),
                         3.0, nextafter(3.0, 4.0), DBL_MAX, INFINITY, NAN};
  enum { NENDS = sizeof ends / sizeof ends[0], SWEEP = 300000 };
  int misses = 0;
  for (int k = 0; k < NENDS + SWEEP; k++) {
    const double q = k < NENDS ? ends[k] : 1.0 + 3.0 * (k - NENDS) / SWEEP;
    const double a = full(q), b = far(q);
    misses += memcmp(&a, &b, sizeof a) != 0;
  }
  return misses;
}

static void check_far_forms(struct check_tally *t) {
  check_close(t, "cubic: far form of f differs for q >= 1 at (count)",
              far_form_misses(kernel_cubic_f, kernel_cubic_f_far), 0, 0);
  check_close(t, "cubic: far form of f' differs for q >= 1 at (count)",
              far_form_misses(kernel_cubic_df, kernel_cubic_df_far), 0, 0);
  check_close(t, "quintic: far form of f differs for q >= 1 at (count)",
              far_form_misses(kernel_quintic_f, kernel_quintic_f_far), 0, 0);
  check_close(t, "quintic: far form of f' differs for q >= 1 at (count)",
              far_form_misses(kernel_quintic_df, kernel_quintic_df_far), 0, 0);
  /* below 1 the (1 - q) piece counts: a far form that kept it, or a test
   * that could not tell, would show 0 here */
  const double q = 0.9;
  check_true(t, "cubic: far form of f differs from f at q = 0.9",
             kernel_cubic_f_far(q) != kernel_cubic_f(q));
  check_true(t, "cubic: far form of f' differs from f' at q = 0.9",
             kernel_cubic_df_far(q) != kernel_cubic_df(q));
  check_true(t, "quintic: far form of f differs from f at q = 0.9",
             kernel_quintic_f_far(q) != kernel_quintic_f(q));
  check_true(t, "quintic: far form of f' differs from f' at q = 0.9",
             kernel_quintic_df_far(q) != kernel_quintic_df(q));
}

int main(void) {
  struct check_tally t = {0, 0};
  for (int kind = KERNEL_CUBIC; kind <= KERNEL_WENDLAND_C4; kind++)
    check_kernel(&t, kind);
  const double h = 0.7;
  check_close(&t, "cubic: W(0) = 2/(3h) (the spec's normalisation)",
              kernel_w_dw(KERNEL_CUBIC, 0.0, 1.0 / h).w, 2.0 / (3.0 * h), 1e-15);
  check_far_forms(&t);
  return check_summary(&t, "test_kernel");
}
