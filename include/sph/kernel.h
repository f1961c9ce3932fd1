/* Smoothing kernels in 1D, W(r, h) = (sigma / h) f(q), q = r / h, zero for
 * q >= the kernel's support.
 *
 * cubic (the spec's, step 4): the M4 cubic spline (Monaghan & Lattanzio
 *   1985, A&A 149, 135), sigma = 2/3, support 2:
 *     f = 1 - 3/2 q^2 + 3/4 q^3 (q < 1),  1/4 (2 - q)^3 (1 <= q < 2).
 * quintic: the M6 quintic spline (Schoenberg 1946; Price 2012, JCP 231,
 *   759, eq. 8), sigma = 1/120, support 3:
 *     f = (3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5, each term where positive.
 * wendlandc2, wendlandc4: Wendland (1995) functions for 1D (Dehnen & Aly
 *   2012, MNRAS 425, 1068, table 1), with the support radius H = 2h so that
 *   h keeps the cubic's meaning; s = q/2:
 *     C2: (1 - s)^3 (1 + 3s),            sigma = (5/4)/2,
 *     C4: (1 - s)^5 (1 + 5s + 8s^2),     sigma = (3/2)/2.
 * The pieces are written branch-free (a clamped t = max(R - q, 0)) so that
 * the pair loops vectorise.
 *
 * Each kernel also has its "far" form, f and f' for q >= 1 only: the
 * cubic's and the quintic's (1 - q) piece, whose clamp is exactly +0
 * there, left out; the Wendland functions have no such piece and are
 * their own far form. For q >= 1 (and for a NaN q, where every clamp is
 * +0 too) the far form gives bit for bit what the full one gives:
 * x - (+0) is x; (+0) - x stays 0.0 - x in the far form (not -x, which
 * is -0 at x = +0); x + (+0) is x for the quintic's x = A - B, which is
 * never -0; the other operations are the same, in the same order (with
 * multiply-adds fused, as clang does, each form's fused operations round
 * the same exact values). The pair loops use it for the offsets whose q
 * is at least 1 (density.c, force.c). */
#ifndef SPH_KERNEL_H
#define SPH_KERNEL_H

enum kernel_kind {
  KERNEL_CUBIC = 0,
  KERNEL_QUINTIC = 1,
  KERNEL_WENDLAND_C2 = 2,
  KERNEL_WENDLAND_C4 = 3
};

struct kernel_info {
  const char *name;    /* as given to `kernel =` */
  double support;      /* W = 0 for r >= support h */
  double norm;         /* sigma: int W dx = 1 */
  double default_hfac; /* h / dx used when hfac is not given */
};

/* The kernel table (kernel.c), in the order of enum kernel_kind. */
const struct kernel_info *kernel_info(int kind);

#define KERNEL_NORM_1D (2.0 / 3.0) /* the cubic's sigma */

/* The pair loops take the kernel shape as a function pointer and must be
 * inlined into each case of their kernel switch to become direct,
 * vectorised code. */
#if defined(__GNUC__)
#define KERNEL_INLINE static inline __attribute__((always_inline))
#else
#define KERNEL_INLINE static inline
#endif

static inline double kernel_clamp(double t) { return t > 0.0 ? t : 0.0; }

/* The cubic as its two clamped pieces, 1/4 (2 - q)^3 - (1 - q)^3 (which
 * is 1 - 3/2 q^2 + 3/4 q^3 for q < 1): no select between the pieces. */
static inline double kernel_cubic_f(double q) {
  const double t2 = kernel_clamp(2.0 - q), t1 = kernel_clamp(1.0 - q);
  return 0.25 * t2 * (t2 * t2) - t1 * (t1 * t1);
}

static inline double kernel_cubic_df(double q) { /* -3/4 t2^2 + 3 t1^2 */
  const double t2 = kernel_clamp(2.0 - q), t1 = kernel_clamp(1.0 - q);
  return 3.0 * (t1 * t1) - 0.75 * (t2 * t2);
}

static inline double kernel_cubic_f_far(double q) { /* q >= 1 */
  const double t2 = kernel_clamp(2.0 - q);
  return 0.25 * t2 * (t2 * t2);
}

static inline double kernel_cubic_df_far(double q) { /* q >= 1 */
  const double t2 = kernel_clamp(2.0 - q);
  return 0.0 - 0.75 * (t2 * t2); /* 3 (+0)^2 - ...: not -(...), at t2 = 0 */
}

static inline double kernel_quintic_f(double q) {
  const double t3 = kernel_clamp(3.0 - q), t2 = kernel_clamp(2.0 - q),
               t1 = kernel_clamp(1.0 - q);
  const double t3_2 = t3 * t3, t2_2 = t2 * t2, t1_2 = t1 * t1;
  return t3_2 * t3_2 * t3 - 6.0 * t2_2 * t2_2 * t2 + 15.0 * t1_2 * t1_2 * t1;
}

static inline double kernel_quintic_df(double q) {
  const double t3 = kernel_clamp(3.0 - q), t2 = kernel_clamp(2.0 - q),
               t1 = kernel_clamp(1.0 - q);
  const double t3_2 = t3 * t3, t2_2 = t2 * t2, t1_2 = t1 * t1;
  return -5.0 * t3_2 * t3_2 + 30.0 * t2_2 * t2_2 - 75.0 * t1_2 * t1_2;
}

static inline double kernel_quintic_f_far(double q) { /* q >= 1 */
  const double t3 = kernel_clamp(3.0 - q), t2 = kernel_clamp(2.0 - q);
  const double t3_2 = t3 * t3, t2_2 = t2 * t2;
  return t3_2 * t3_2 * t3 - 6.0 * t2_2 * t2_2 * t2;
}

static inline double kernel_quintic_df_far(double q) { /* q >= 1 */
  const double t3 = kernel_clamp(3.0 - q), t2 = kernel_clamp(2.0 - q);
  const double t3_2 = t3 * t3, t2_2 = t2 * t2;
  return -5.0 * t3_2 * t3_2 + 30.0 * t2_2 * t2_2;
}

static inline double kernel_wc2_f(double q) {
  const double s = 0.5 * q, t = kernel_clamp(1.0 - s);
  return t * t * t * (1.0 + 3.0 * s);
}

static inline double kernel_wc2_df(double q) { /* d/dq = (1/2) d/ds */
  const double s = 0.5 * q, t = kernel_clamp(1.0 - s);
  return -6.0 * s * t * t;
}

static inline double kernel_wc4_f(double q) {
  const double s = 0.5 * q, t = kernel_clamp(1.0 - s), t2 = t * t;
  return t2 * t2 * t * (1.0 + s * (5.0 + 8.0 * s));
}

static inline double kernel_wc4_df(double q) {
  const double s = 0.5 * q, t = kernel_clamp(1.0 - s), t2 = t * t;
  return -7.0 * s * (1.0 + 4.0 * s) * t2 * t2;
}

/* f and f' of any kernel (for code off the hot paths; the pair loops are
 * specialised per kernel instead). */
static inline double kernel_f(int kind, double q) {
  switch (kind) {
  case KERNEL_QUINTIC:
    return kernel_quintic_f(q);
  case KERNEL_WENDLAND_C2:
    return kernel_wc2_f(q);
  case KERNEL_WENDLAND_C4:
    return kernel_wc4_f(q);
  default:
    return kernel_cubic_f(q);
  }
}

static inline double kernel_df(int kind, double q) {
  switch (kind) {
  case KERNEL_QUINTIC:
    return kernel_quintic_df(q);
  case KERNEL_WENDLAND_C2:
    return kernel_wc2_df(q);
  case KERNEL_WENDLAND_C4:
    return kernel_wc4_df(q);
  default:
    return kernel_cubic_df(q);
  }
}

struct kernel_value {
  double w;  /* W(r, h) */
  double dw; /* dW/dr(r, h) */
};

/* The kernel routine of spec step 4: W and its scalar gradient dW/dr, for
 * r >= 0 and hinv = 1/h. */
static inline struct kernel_value kernel_w_dw(int kind, double r, double hinv) {
  const double q = r * hinv, norm = kernel_info(kind)->norm * hinv;
  const struct kernel_value k = {norm * kernel_f(kind, q),
                                 norm * hinv * kernel_df(kind, q)};
  return k;
}

#endif
