#include "sph/force.h"

#include "sph/eos.h"
#include "sph/kernel.h"
#include "sph/neighbours.h"
#include "sph/parallel.h"
#include "sph/stencil.h"
#include "sph/timestep.h"

#include <math.h>

typedef double (*kernel_slope)(double q);

/* What the pair loop reads that is the same for every pair. */
struct force_constants {
  double norm;    /* the kernel's sigma */
  double support; /* its support in units of h */
  double beta;    /* viscosity beta, eq. (9) */
  int gradh;      /* 1: P / (Omega rho^2), else Omega = 1 */
  struct eos_law eos; /* the equation of state */
  /* 1: every particle has alpha = the parameter alpha (avswitch = none),
   * and the alpha array is not read */
  int alpha_constant;
  double alpha;
  /* 1: the signal-velocity form of the viscosity (avform = vsig,
   * force_pair_vsig), 0: the spec's q of eqs. (8)-(9) */
  int vsig_form;
  /* 1: the artificial conductivity alphau > 0 (adiabatic only) */
  int conduction;
  double alphau;
};

/* One particle as the pair terms see it: its state, its P and cs from the
 * equation of state (steps 6, 17: made here, where the pair loop needs
 * them, not stored), and the products of it that every pair would
 * otherwise compute again. */
struct force_particle {
  double x, v, m, hinv, cs;
  double dw_norm;     /* sigma / h^2: dW/dr = dw_norm f'(q) */
  double alpha_cs;    /* alpha cs of eq. (9) */
  double signal_cs;   /* max(alpha, 1) cs: the timestep's (timestep.h) */
  double Prho2;       /* P / (Omega rho^2), eqs. (2) and (10) */
  double half_rhoinv; /* 1 / (2 rho), the factor of q / rho^2 in eq. (8) */
  /* the signal-velocity form only (else 0): alpha, and 1 / Omega */
  double alpha, omega_inv;
  /* the conductivity only (else 0): u, P and rho */
  double u, P, rho;
};

/* The particle arrays that force_particle_of reads. */
struct force_arrays {
  const double *x, *v, *m, *hinv, *rho, *u, *alpha, *omega;
};

static struct force_arrays force_arrays_of(const struct particles *p) {
  const struct force_arrays f = {p->x,   p->v, p->m,     p->hinv,
                                 p->rho, p->u, p->alpha, p->omega};
  return f;
}

KERNEL_INLINE struct force_particle
force_particle_of(const struct force_constants *c, const struct force_arrays *a,
                  int j) {
  const double rhoinv = 1.0 / a->rho[j];
  const double P = eos_law_pressure(c->eos, a->rho[j], a->u[j]);
  struct force_particle f;
  f.x = a->x[j];
  f.v = a->v[j];
  f.m = a->m[j];
  f.hinv = a->hinv[j];
  f.cs = eos_law_sound_speed(c->eos, a->rho[j], a->u[j]);
  f.dw_norm = c->norm * a->hinv[j] * a->hinv[j];
  const double alpha = c->alpha_constant ? c->alpha : a->alpha[j];
  f.alpha_cs = alpha * f.cs;
  f.signal_cs = timestep_signal_alpha(alpha) * f.cs;
  f.Prho2 = P * rhoinv * rhoinv;
  if (c->gradh)
    f.Prho2 /= a->omega[j]; /* Omega = 1 exactly in the spec's scheme */
  f.half_rhoinv = 0.5 * rhoinv;
  f.alpha = c->vsig_form ? alpha : 0.0;
  f.omega_inv = c->vsig_form && c->gradh ? 1.0 / a->omega[j] : 1.0;
  f.u = c->conduction ? a->u[j] : 0.0;
  f.P = c->conduction ? P : 0.0;
  f.rho = c->conduction ? a->rho[j] : 0.0;
  return f;
}

/* Artificial thermal conductivity (Price 2008, JCP 227, 10040, eq. 28),
 * the pair's share of du_a/dt:
 *   m_b alphau v_u (u_a - u_b) Fbar / rho_ab,  v_u = sqrt(|P_a - P_b| / rho_ab),
 * with Fbar the mean of the pair's kernel gradients (<= 0: heat flows down
 * the gradient of u, and pair by pair, so energy is conserved) and
 * 1 / rho_ab as the form of the viscosity takes it: 2 / (rho_a + rho_b)
 * with the spec's q, (1/rho_a + 1/rho_b) / 2 with the signal-velocity form
 * (whose Fbar has the 1/Omega factors, Price 2012, sec. 4). Zero beyond
 * both supports, like the other pair terms. */
struct conduction_factors {
  double rhoinv_ab, v_u; /* both the same from either side of the pair */
};

/* 1/rho_ab as the form takes it, and v_u. */
KERNEL_INLINE struct conduction_factors
conduction_factors_of_values(const struct force_constants *c, double P_a,
                             double P_b, double rho_a, double rho_b,
                             double half_rhoinv_a, double half_rhoinv_b) {
  struct conduction_factors f;
  f.rhoinv_ab = c->vsig_form ? half_rhoinv_a + half_rhoinv_b
                             : 2.0 / (rho_a + rho_b);
  f.v_u = sqrt(fabs(P_a - P_b) * f.rhoinv_ab);
  return f;
}

/* The pair's factors (zeros without the conductivity, c->conduction). */
KERNEL_INLINE struct conduction_factors
conduction_factors_of_pair(const struct force_constants *c,
                           const struct force_particle *i,
                           const struct force_particle *j) {
  const struct conduction_factors none = {0.0, 0.0};
  if (!c->conduction)
    return none;
  return conduction_factors_of_values(c, i->P, j->P, i->rho, j->rho,
                                      i->half_rhoinv, j->half_rhoinv);
}

/* The pair's share of du_a/dt above, from its factors. */
KERNEL_INLINE double conduction_pair(const struct force_constants *c,
                                     const struct force_particle *i,
                                     const struct force_particle *j,
                                     struct conduction_factors f,
                                     double fbar) {
  return j->m * c->alphau * f.v_u * (i->u - j->u) * f.rhoinv_ab * fbar;
}

/* One pair's share of particle i's sums. */
struct pair_terms {
  double a;    /* eq. (2) */
  double dudt; /* eq. (10) */
  double divv; /* m_b v_ab . grad_a W_ab(h_a) */
  double mu;   /* v_ab . r_hat if approaching and interacting, else 0 */
  /* q_i and q_j (not summed): the far form holds for the pair when both
   * are at least 1 (or NaN: +0 in both forms, kernel.h) */
  double qi, qj;
};

/* What both forms of the pair terms share: r, q and dW/dr of each side,
 * and v_ab . r_hat (the approach mu if negative, else 0). */
struct pair_geometry {
  int left; /* j to the left of i */
  double qi, qj, dwi, dwj;
  double vdotr, mu;
};

KERNEL_INLINE struct pair_geometry pair_geometry_of(kernel_slope df,
                                                    const struct force_particle *i,
                                                    const struct force_particle *j,
                                                    double rhat) {
  struct pair_geometry g;
  g.left = rhat > 0.0;
  const double r = g.left ? i->x - j->x : j->x - i->x; /* |x_i - x_j| */
  g.qi = r * i->hinv;
  g.qj = r * j->hinv;
  g.dwi = i->dw_norm * df(g.qi);
  g.dwj = j->dw_norm * df(g.qj);
  g.vdotr = g.left ? i->v - j->v : j->v - i->v; /* v_ab . r_hat */
  g.mu = g.vdotr < 0.0 ? g.vdotr : 0.0; /* approaching only (8) */
  return g;
}

/* The pair's terms from its geometry, the scalar force m_b (...) along
 * r_hat and its du/dt; div v and the approach as both forms take them. */
KERNEL_INLINE struct pair_terms pair_terms_of(const struct force_constants *c,
                                              const struct force_particle *j,
                                              const struct pair_geometry *g,
                                              double force, double dudt) {
  const double qmin = g->qi < g->qj ? g->qi : g->qj; /* < support: interacts */
  struct pair_terms t;
  t.a = g->left ? -force : force; /* (2): -m_b (...) r_hat */
  t.dudt = dudt;
  t.divv = j->m * g->vdotr * g->dwi;
  t.mu = qmin < c->support ? g->mu : 0.0;
  t.qi = g->qi;
  t.qj = g->qj;
  return t;
}

/* Eqs. (2), (8), (9) and (10) for the pair (i, j), sharing r, r_hat,
 * dW(h_i), dW(h_j) and v_ab . r_hat. rhat is the sign of x_i - x_j, +1 or
 * -1: the stencil loops know it from the order of the particles (j < i
 * lies to the left), and with it a constant, r and v_ab . r_hat are each
 * one subtraction and the signs fold. At r = 0 (two particles at the same
 * x) the lower index counts as the left one, so the pair is seen alike
 * from both sides; dW(0) = 0, so only the approach mu (the timestep's
 * signal speed, the cd10 switch) depends on that choice. Branch-free, so
 * that the loops that inline it vectorise. */
KERNEL_INLINE struct pair_terms force_pair(kernel_slope df,
                                           const struct force_constants *c,
                                           const struct force_particle *i,
                                           const struct force_particle *j,
                                           double rhat,
                                           struct conduction_factors cf) {
  const struct pair_geometry g = pair_geometry_of(df, i, j, rhat);
  const double mu = g.mu;
  const double vsig_i = i->alpha_cs - c->beta * mu; /* (9) */
  const double vsig_j = j->alpha_cs - c->beta * mu;
  /* (P + q) / (Omega rho^2) with q = -rho vsig mu / 2, eq. (8) */
  const double term_i = i->Prho2 - vsig_i * mu * i->half_rhoinv;
  const double term_j = j->Prho2 - vsig_j * mu * j->half_rhoinv;
  const double force = j->m * (term_i * g.dwi + term_j * g.dwj);
  double dudt = j->m * term_i * g.vdotr * g.dwi; /* (10) */
  if (c->conduction)
    dudt += conduction_pair(c, i, j, cf, 0.5 * (g.dwi + g.dwj));
  return pair_terms_of(c, j, &g, force, dudt);
}

/* The pair terms with the signal-velocity form of the viscosity
 * (avform = vsig; Monaghan 1997, J. Comput. Phys. 136, 298, sec. 4; Price
 * 2012, J. Comput. Phys. 231, 759, sec. 4, as in his ndspmhd): one
 * viscous pressure of the pair,
 *   Pi_ab = -alpha_ab v_sig w / rho_ab   for w = v_ab . r_hat < 0, else 0,
 *   v_sig = (c_a + c_b - beta w) / 2,   alpha_ab = (alpha_a + alpha_b) / 2,
 *   1 / rho_ab = (1/rho_a + 1/rho_b) / 2,
 * acting through the mean kernel gradient Fbar = (dW_a / Omega_a + dW_b /
 * Omega_b) / 2 (dW_a = dW_ab(h_a)/dr <= 0):
 *   a_a    = -sum_b m_b [P_a dW_a / (Omega_a rho_a^2)
 *                        + P_b dW_b / (Omega_b rho_b^2) + Pi_ab Fbar] r_hat
 *   du_a/dt = sum_b m_b [P_a / (Omega_a rho_a^2) w dW_a + Pi_ab w Fbar / 2],
 * so that the heating is the work the viscosity takes out, pair by pair,
 * and total energy is conserved. The pressure terms, div v and the
 * timestep's signal speed are those of force_pair. */
KERNEL_INLINE struct pair_terms force_pair_vsig(kernel_slope df,
                                                const struct force_constants *c,
                                                const struct force_particle *i,
                                                const struct force_particle *j,
                                                double rhat,
                                                struct conduction_factors cf) {
  const struct pair_geometry g = pair_geometry_of(df, i, j, rhat);
  const double vsig = 0.5 * (i->cs + j->cs - c->beta * g.mu);
  const double alpha_ab = 0.5 * (i->alpha + j->alpha);
  const double rhoinv_ab = i->half_rhoinv + j->half_rhoinv;
  const double Pi = -alpha_ab * vsig * g.mu * rhoinv_ab; /* >= 0 */
  const double fbar = 0.5 * (g.dwi * i->omega_inv + g.dwj * j->omega_inv);
  const double force =
      j->m * (i->Prho2 * g.dwi + j->Prho2 * g.dwj + Pi * fbar);
  double dudt = j->m * (i->Prho2 * g.dwi + 0.5 * Pi * fbar) * g.vdotr;
  if (c->conduction)
    dudt += conduction_pair(c, i, j, cf, fbar);
  return pair_terms_of(c, j, &g, force, dudt);
}

/* The pair terms of the form in use (c->vsig_form, a constant where the
 * loops are made), with the conductivity's factors of the pair (cf). */
KERNEL_INLINE struct pair_terms
force_pair_given(kernel_slope df, const struct force_constants *c,
                 const struct force_particle *i, const struct force_particle *j,
                 double rhat, struct conduction_factors cf) {
  return c->vsig_form ? force_pair_vsig(df, c, i, j, rhat, cf)
                      : force_pair(df, c, i, j, rhat, cf);
}

/* The same, the factors made here. */
KERNEL_INLINE struct pair_terms force_pair_of(kernel_slope df,
                                              const struct force_constants *c,
                                              const struct force_particle *i,
                                              const struct force_particle *j,
                                              double rhat) {
  const struct conduction_factors cf = conduction_factors_of_pair(c, i, j);
  return force_pair_given(df, c, i, j, rhat, cf);
}

/* sum += t: the sums add; mu keeps the most negative (the fastest
 * approach, which sets the timestep's signal speed). */
KERNEL_INLINE void pair_terms_add(struct pair_terms *sum,
                                  const struct pair_terms *t) {
  sum->a += t->a;
  sum->dudt += t->dudt;
  sum->divv += t->divv;
  sum->mu = t->mu < sum->mu ? t->mu : sum->mu;
}

/* One block's sums, per particle: set by the stencil loops (force_offsets
 * takes each particle once), then added to by the ghost pairs; and its
 * particles' cs and 1/rho. */
struct force_block {
  int start, end;
  double cs[STENCIL_BLOCK], signal_cs[STENCIL_BLOCK], rhoinv[STENCIL_BLOCK];
  double a[STENCIL_BLOCK];
  double dudt[STENCIL_BLOCK];
  double divv[STENCIL_BLOCK];
  double mu[STENCIL_BLOCK];
  /* 1: the interior loop tries the kernel's far form at the offsets |k|
   * >= STENCIL_FAR_OFFSET (p->pair_far, from the block's last pair loop) */
  int far;
};

/* Particle b's sums in the block, and back. */
KERNEL_INLINE struct pair_terms force_block_get(const struct force_block *blk,
                                                int b) {
  const struct pair_terms sum = {blk->a[b], blk->dudt[b], blk->divv[b],
                                 blk->mu[b], 0.0, 0.0};
  return sum;
}

KERNEL_INLINE void force_block_put(struct force_block *blk, int b,
                                   const struct pair_terms *sum) {
  blk->a[b] = sum->a;
  blk->dudt[b] = sum->dudt;
  blk->divv[b] = sum->divv;
  blk->mu[b] = sum->mu;
}

/* The widest stencil the vectorised loop takes as a constant. */
enum { FORCE_KMAX = 4, FORCE_WINDOW = STENCIL_BLOCK + 2 * FORCE_KMAX };

/* The products of particles [first, first + len) that a block's
 * vectorised pair loop reads, as force_particle_of makes them: made once
 * per particle, not once per pair. */
struct force_window {
  int first;
  double cs[FORCE_WINDOW], dw_norm[FORCE_WINDOW], alpha_cs[FORCE_WINDOW];
  double signal_cs[FORCE_WINDOW], Prho2[FORCE_WINDOW];
  double half_rhoinv[FORCE_WINDOW];
  double alpha[FORCE_WINDOW], omega_inv[FORCE_WINDOW]; /* vsig form only */
  double u[FORCE_WINDOW], P[FORCE_WINDOW], rho[FORCE_WINDOW]; /* conduction */
  /* the conductivity's factors of the pairs (first + s, first + s + d)
   * for d = 1..K, at [d - 1][s]: each pair's once, not from each side */
  struct {
    double rhoinv_ab[FORCE_WINDOW], v_u[FORCE_WINDOW];
  } pairs[FORCE_KMAX];
};

/* The window of one case of grad-h, of the equation of state and of
 * alpha, given as constants (the form of the viscosity is one already):
 * the loop then does only its own case's work (a masked division or
 * square root costs a vector unit as much as a done one) and reads only
 * the arrays it needs. */
KERNEL_INLINE void force_window_fill_as(const struct force_constants *c,
                                        const struct force_arrays *arrays,
                                        int first, int len,
                                        struct force_window *restrict w,
                                        int gradh, int adiabatic,
                                        int alpha_constant) {
  struct force_constants constants = *c;
  const struct force_arrays in = *arrays; /* both in registers */
  constants.gradh = gradh;
  constants.eos.adiabatic = adiabatic;
  constants.alpha_constant = alpha_constant;
  const int vsig_form = c->vsig_form, conduction = c->conduction;
  w->first = first;
#pragma omp simd
  for (int s = 0; s < len; s++) {
    const struct force_particle f = force_particle_of(&constants, &in, first + s);
    w->cs[s] = f.cs;
    w->dw_norm[s] = f.dw_norm;
    w->alpha_cs[s] = f.alpha_cs;
    w->signal_cs[s] = f.signal_cs;
    w->Prho2[s] = f.Prho2;
    w->half_rhoinv[s] = f.half_rhoinv;
    if (vsig_form) {
      w->alpha[s] = f.alpha;
      w->omega_inv[s] = f.omega_inv;
    }
    if (conduction) {
      w->u[s] = f.u;
      w->P[s] = f.P;
      w->rho[s] = f.rho;
    }
  }
}

KERNEL_INLINE void force_window_fill_form(const struct force_constants *c0,
                                          const struct force_arrays *arrays,
                                          int first, int len,
                                          struct force_window *restrict w,
                                          int vsig_form, int conduction) {
  struct force_constants form = *c0;
  form.vsig_form = vsig_form;
  form.conduction = conduction;
  const struct force_constants *const c = &form;
  const int gradh = c->gradh != 0, adiabatic = c->eos.adiabatic != 0;
  const int alpha_constant = c->alpha_constant != 0;
  switch (4 * gradh + 2 * adiabatic + alpha_constant) {
  case 0: force_window_fill_as(c, arrays, first, len, w, 0, 0, 0); break;
  case 1: force_window_fill_as(c, arrays, first, len, w, 0, 0, 1); break;
  case 2: force_window_fill_as(c, arrays, first, len, w, 0, 1, 0); break;
  case 3: force_window_fill_as(c, arrays, first, len, w, 0, 1, 1); break;
  case 4: force_window_fill_as(c, arrays, first, len, w, 1, 0, 0); break;
  case 5: force_window_fill_as(c, arrays, first, len, w, 1, 0, 1); break;
  case 6: force_window_fill_as(c, arrays, first, len, w, 1, 1, 0); break;
  default: force_window_fill_as(c, arrays, first, len, w, 1, 1, 1);
  }
}

static void force_window_fill(const struct force_constants *c,
                              const struct force_arrays *arrays, int first,
                              int len, struct force_window *restrict w) {
  switch (2 * (c->vsig_form != 0) + (c->conduction != 0)) {
  case 0: force_window_fill_form(c, arrays, first, len, w, 0, 0); break;
  case 1: force_window_fill_form(c, arrays, first, len, w, 0, 1); break;
  case 2: force_window_fill_form(c, arrays, first, len, w, 1, 0); break;
  default: force_window_fill_form(c, arrays, first, len, w, 1, 1);
  }
}

/* Particle j, from the arrays and the window. */
KERNEL_INLINE struct force_particle
force_window_get(const struct force_constants *c, const struct force_arrays *a,
                 const struct force_window *w, int j) {
  const int s = j - w->first;
  const struct force_particle f = {
      a->x[j],        a->v[j],          a->m[j],
      a->hinv[j],     w->cs[s],         w->dw_norm[s],
      w->alpha_cs[s], w->signal_cs[s],  w->Prho2[s],
      w->half_rhoinv[s],
      c->vsig_form ? w->alpha[s] : 0.0,
      c->vsig_form ? w->omega_inv[s] : 1.0,
      c->conduction ? w->u[s] : 0.0,
      c->conduction ? w->P[s] : 0.0,
      c->conduction ? w->rho[s] : 0.0};
  return f;
}

/* The conductivity's factors of the window's pairs at offsets d = 1..K
 * (K a constant), from its P, rho and 1 / (2 rho): half the square roots
 * (and, with the spec's q, the divisions) of making them from each side. */
KERNEL_INLINE void force_window_pairs_fill(const struct force_constants *c,
                                           struct force_window *restrict w,
                                           int len, int K) {
  if (!c->conduction)
    return;
  for (int d = 1; d <= K; d++) {
#pragma omp simd
    for (int s = 0; s < len - d; s++) {
      const struct conduction_factors f = conduction_factors_of_values(
          c, w->P[s], w->P[s + d], w->rho[s], w->rho[s + d],
          w->half_rhoinv[s], w->half_rhoinv[s + d]);
      w->pairs[d - 1].rhoinv_ab[s] = f.rhoinv_ab;
      w->pairs[d - 1].v_u[s] = f.v_u;
    }
  }
}

/* The factors of the pair (i, i + k), k != 0, from the window. */
KERNEL_INLINE struct conduction_factors
force_window_conduction(const struct force_constants *c,
                        const struct force_window *w, int i, int k) {
  const struct conduction_factors none = {0.0, 0.0};
  if (!c->conduction)
    return none;
  const int d = k < 0 ? -k : k, s = (k < 0 ? i + k : i) - w->first;
  const struct conduction_factors f = {w->pairs[d - 1].rhoinv_ab[s],
                                       w->pairs[d - 1].v_u[s]};
  return f;
}

/* Sets the sums of block particles [from, to), whose stencils lie inside
 * the window: one loop vectorised across particles, the pairs (i, i + k)
 * for k = -K..K in order of increasing k (with K a constant, the stencil
 * unrolls). The self pair (r = 0, dW = 0, v_ab = 0) would add exactly
 * zero and is left out. df_far is used for the pairs |k| >=
 * STENCIL_FAR_OFFSET: the sums are those of df if q_i and q_j of every
 * such pair are at least 1 (kernel.h). Returns the least of those q
 * (HUGE_VAL if none; a NaN q is passed over). */
KERNEL_INLINE double force_interior(kernel_slope df, kernel_slope df_far,
                                    const struct force_constants *c,
                                    const struct force_arrays *arrays,
                                    const struct force_window *w,
                                    struct force_block *blk, int from, int to,
                                    int K) {
  double *restrict a = blk->a, *restrict dudt = blk->dudt;
  double *restrict divv = blk->divv, *restrict mu = blk->mu;
  double *restrict cs = blk->cs, *restrict rhoinv = blk->rhoinv;
  double *restrict signal_cs = blk->signal_cs;
  const int s = blk->start;
  double q_far = HUGE_VAL; /* the least q of the pairs given df_far */
#pragma omp simd reduction(min : q_far)
  for (int i = from; i < to; i++) {
    const struct force_particle pi = force_window_get(c, arrays, w, i);
    struct pair_terms sum = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
#pragma GCC unroll 16
    for (int k = -K; k <= K; k++) {
      if (k == 0)
        continue;
      const struct force_particle pj = force_window_get(c, arrays, w, i + k);
      const double rhat = k < 0 ? 1.0 : -1.0; /* i + k lies to the left */
      const struct conduction_factors cf = force_window_conduction(c, w, i, k);
      if (k <= -STENCIL_FAR_OFFSET || k >= STENCIL_FAR_OFFSET) {
        const struct pair_terms t =
            force_pair_given(df_far, c, &pi, &pj, rhat, cf);
        q_far = t.qi < q_far ? t.qi : q_far; /* each: a NaN passes over */
        q_far = t.qj < q_far ? t.qj : q_far;
        pair_terms_add(&sum, &t);
      } else {
        const struct pair_terms t =
            force_pair_given(df, c, &pi, &pj, rhat, cf);
        pair_terms_add(&sum, &t);
      }
    }
    a[i - s] = sum.a;
    dudt[i - s] = sum.dudt;
    divv[i - s] = sum.divv;
    mu[i - s] = sum.mu;
    cs[i - s] = pi.cs;
    signal_cs[i - s] = pi.signal_cs;
    rhoinv[i - s] = 2.0 * pi.half_rhoinv; /* 1/rho: 2 (1/2 rho) is exact */
  }
  return q_far;
}

/* Sets the sums of particles [lo, hi) of the block one by one: the pair
 * terms only for the pairs that interact (q < support for h_i or h_j)
 * among [i - K, i + K] within [0, n), in order of increasing k; the
 * others would add exact zeros. For the particles near the ends, and for
 * wide stencils (a particle with a far larger h than its neighbours). */
KERNEL_INLINE void force_cut(kernel_slope df, const struct force_constants *c,
                             const struct particles *p, int K,
                             struct force_block *blk, int lo, int hi) {
  const struct force_arrays arrays = force_arrays_of(p);
  const int n = p->n;
  for (int i = lo; i < hi; i++) {
    const struct force_particle pi = force_particle_of(c, &arrays, i);
    struct pair_terms sum = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const int first = i - K < 0 ? 0 : i - K, last = i + K >= n ? n - 1 : i + K;
    for (int j = first; j <= last; j++) {
      /* q as force_pair computes it (keep the two the same: the skipped
       * terms are exact zeros only for that q) */
      const double r = fabs(p->x[i] - p->x[j]);
      if (j == i ||
          (r * p->hinv[i] >= c->support && r * p->hinv[j] >= c->support))
        continue;
      const struct force_particle pj = force_particle_of(c, &arrays, j);
      const double rhat = j < i ? 1.0 : -1.0;
      const struct pair_terms t = force_pair_of(df, c, &pi, &pj, rhat);
      pair_terms_add(&sum, &t);
    }
    force_block_put(blk, i - blk->start, &sum);
    blk->cs[i - blk->start] = pi.cs;
    blk->signal_cs[i - blk->start] = pi.signal_cs;
    blk->rhoinv[i - blk->start] = 2.0 * pi.half_rhoinv;
  }
}

/* The interior particles of width K, through the window: with the far
 * form where the block's last pair loop found q >= 1 at the far offsets
 * and this one does too; else (done again) with df at every offset.
 * Either way the sums of df, and blk->far says whether q was at least 1
 * there this time. A kernel that is its own far form (df_far == df, a
 * constant here) takes one pass. */
KERNEL_INLINE void force_window_pairs(kernel_slope df, kernel_slope df_far,
                                      const struct force_constants *c,
                                      const struct particles *p,
                                      struct force_block *blk, int from,
                                      int to, int K) {
  const struct force_arrays arrays = force_arrays_of(p);
  struct force_window w;
  force_window_fill(c, &arrays, from - K, to - from + 2 * K, &w);
  force_window_pairs_fill(c, &w, to - from + 2 * K, K);
  if (df_far == df) {
    (void)force_interior(df, df, c, &arrays, &w, blk, from, to, K);
    return;
  }
  if (blk->far &&
      force_interior(df, df_far, c, &arrays, &w, blk, from, to, K) >= 1.0)
    return;
  blk->far = force_interior(df, df, c, &arrays, &w, blk, from, to, K) >= 1.0;
}

/* The real pairs (i, i + k), k = -K..K, of the block's particles. */
KERNEL_INLINE void force_offsets(kernel_slope df, kernel_slope df_far,
                                 const struct force_constants *c,
                                 const struct particles *p, int K,
                                 struct force_block *blk) {
  const int s = blk->start, e = blk->end, n = p->n;
  const int from = s > K ? s : K, to = e < n - K ? e : n - K;
  if (from >= to) { /* every particle near an end */
    force_cut(df, c, p, K, blk, s, e);
    return;
  }
  force_cut(df, c, p, K, blk, s, from);
  force_cut(df, c, p, K, blk, to, e);
  switch (K) { /* the common widths as constants */
  case 1:
    force_window_pairs(df, df_far, c, p, blk, from, to, 1);
    break;
  case 2:
    force_window_pairs(df, df_far, c, p, blk, from, to, 2);
    break;
  case 3:
    force_window_pairs(df, df_far, c, p, blk, from, to, 3);
    break;
  case 4:
    force_window_pairs(df, df_far, c, p, blk, from, to, 4);
    break;
  default: /* wide stencils: particle by particle */
    force_cut(df, c, p, K, blk, from, to);
  }
}

/* The ghost pairs of every particle of the block (periodic problems). */
KERNEL_INLINE void force_ghosts(kernel_slope df,
                                const struct force_constants *c,
                                const struct particles *restrict p,
                                struct force_block *blk) {
  const struct force_arrays arrays = force_arrays_of(p);
  struct neighbour_window w = neighbours_start(p, blk->start);
  for (int i = blk->start; i < blk->end; i++) {
    const int b = i - blk->start;
    neighbours_pair_ghosts(p, i, &w);
    if (w.ghi <= w.glo)
      continue;
    const struct force_particle pi = force_particle_of(c, &arrays, i);
    struct pair_terms sum = force_block_get(blk, b);
    for (int j = w.glo; j < w.ghi; j++) {
      const struct force_particle pj = force_particle_of(c, &arrays, j);
      const double rhat = copysign(1.0, pi.x - pj.x); /* a ghost: either side */
      const struct pair_terms t = force_pair_of(df, c, &pi, &pj, rhat);
      pair_terms_add(&sum, &t);
    }
    force_block_put(blk, b, &sum);
  }
}

KERNEL_INLINE void force_of_kernel(kernel_slope df, kernel_slope df_far,
                                   const struct force_constants *c,
                                   const struct particles *p, int K,
                                   struct force_block *blk) {
  force_offsets(df, df_far, c, p, K, blk);
  if (p->nghost > 0)
    force_ghosts(df, c, p, blk);
}

/* The block's pair sums with the kernel in use and the form of the
 * viscosity (vsig_form, a constant: each gets its own vectorised loops). */
KERNEL_INLINE void force_of_form(const struct params *par,
                                 const struct particles *p, int K,
                                 struct force_block *blk, int vsig_form,
                                 int conduction) {
  const struct force_constants c = {kernel_info(p->kernel)->norm,
                                    p->support,
                                    par->beta,
                                    par->gradh,
                                    eos_law_of(par),
                                    par->avswitch == AVSWITCH_NONE,
                                    par->alpha,
                                    vsig_form,
                                    conduction,
                                    par->alphau};
  switch (p->kernel) {
  case KERNEL_QUINTIC:
    force_of_kernel(kernel_quintic_df, kernel_quintic_df_far, &c, p, K, blk);
    break;
  case KERNEL_WENDLAND_C2:
    force_of_kernel(kernel_wc2_df, kernel_wc2_df, &c, p, K, blk);
    break;
  case KERNEL_WENDLAND_C4:
    force_of_kernel(kernel_wc4_df, kernel_wc4_df, &c, p, K, blk);
    break;
  default:
    force_of_kernel(kernel_cubic_df, kernel_cubic_df_far, &c, p, K, blk);
  }
}

static void force_of(const struct params *par, const struct particles *p,
                     int K, struct force_block *blk) {
  const int vsig = par->avform == AVFORM_VSIG;
  const int conduction = par->alphau > 0.0 && par->eos == EOS_ADIABATIC;
  switch (2 * vsig + conduction) {
  case 0: force_of_form(par, p, K, blk, 0, 0); break;
  case 1: force_of_form(par, p, K, blk, 0, 1); break;
  case 2: force_of_form(par, p, K, blk, 1, 0); break;
  default: force_of_form(par, p, K, blk, 1, 1);
  }
}

/* Sum over the block's boundary particles of m (v a + du/dt), with the a
 * and du/dt the pair loop found for them: what the gas gives them per unit
 * time. Each pair's terms of (2) and (10) conserve m (v^2/2 + u) between
 * its two particles, so the gas's energy changes at minus this rate when
 * the boundary particles' rates are set to 0 (step 14). In index order: the
 * same sum on any number of threads and vector width. */
static double block_boundary_power(const struct particles *p,
                                   const struct force_block *blk) {
  const int s = blk->start, len = blk->end - blk->start;
  const int *restrict type = p->type + s;
  int any = 0; /* most blocks hold none: one vectorised look first */
#pragma omp simd reduction(| : any)
  for (int k = 0; k < len; k++)
    any |= type[k] != PARTICLE_GAS;
  double power = 0.0;
  for (int k = 0; any && k < len; k++)
    if (type[k] != PARTICLE_GAS)
      power += p->m[s + k] * (p->v[s + k] * blk->a[k] + blk->dudt[k]);
  return power;
}

/* a, du/dt, v_sig and div v of the block's particles (a = du/dt = 0 for
 * boundary particles, step 14), and the block's timestep rates from them.
 * v_sig and div v go to p's arrays if store_all, else to scratch. The
 * timestep's signal speed does not drop with the viscosity: it keeps at
 * least alpha = 1, beta = 2, so that an inviscid run still sees particles
 * approaching each other. It is cs, or with approaching neighbours
 * max(alpha, 1) cs - max(beta, 2) mu for the fastest approach mu: eq. (9)
 * for the pair with the largest signal. */
static void force_block_store(const struct params *par, struct particles *p,
                              const struct force_block *blk, int store_all) {
  const int s = blk->start, len = blk->end - blk->start;
  const double beta_dt = timestep_signal_beta(par->beta);
  const int *restrict type = p->type + s;
  const double *restrict cs = blk->cs, *restrict signal_cs = blk->signal_cs;
  double *restrict a = p->a + s, *restrict dudt = p->dudt + s;
  double vsig_scratch[STENCIL_BLOCK], divv_scratch[STENCIL_BLOCK];
  double *restrict vsig = store_all ? p->vsig + s : vsig_scratch;
  double *restrict divv = store_all ? p->divv + s : divv_scratch;
  /* every operand is loaded before the selects: a select of a load
   * becomes a masked load (vmaskmovpd), slow on AMD's Zen */
#pragma omp simd
  for (int k = 0; k < len; k++) {
    const double gas = type[k] == PARTICLE_GAS ? 1.0 : 0.0;
    const double mu = blk->mu[k], ak = blk->a[k], dudtk = blk->dudt[k];
    const double approach = signal_cs[k] - beta_dt * mu, csk = cs[k];
    a[k] = gas > 0.0 ? ak : 0.0;
    dudt[k] = gas > 0.0 ? dudtk : 0.0;
    vsig[k] = mu < 0.0 ? approach : csk;
    divv[k] = -blk->divv[k] * blk->rhoinv[k];
  }
  p->timestep_rates[s / STENCIL_BLOCK] =
      timestep_rates_of_arrays(type, vsig, a, p->hinv + s, len); /* from L1 */
  p->boundary_power[s / STENCIL_BLOCK] = block_boundary_power(p, blk);
}

/* Block b: its sums, then a, du/dt, v_sig and div v of its particles. */
static void force_block_compute(const struct params *par, struct particles *p,
                                int b, int store_all) {
  struct force_block blk;
  blk.start = b * STENCIL_BLOCK;
  blk.end = stencil_block_stop(p->n, b);
  blk.far = p->pair_far[b];
  force_of(par, p, p->pair_width[b], &blk);
  p->pair_far[b] = blk.far;
  force_block_store(par, p, &blk, store_all);
}

/* 1 if vsig and div v go to their arrays: the switches read vsig (cd10)
 * and div v (both) every step. */
static int force_stores_all(const struct params *par, enum force_store store) {
  return store == FORCE_STORE_ALL || par->avswitch != AVSWITCH_NONE;
}

void force_compute(const struct params *par, struct particles *p,
                   enum force_store store) {
  const int nblocks = stencil_blocks(p->n);
  const int store_all = force_stores_all(par, store);
#pragma omp parallel for schedule(static) if (p->n >= PARALLEL_MIN_PARTICLES)
  for (int b = 0; b < nblocks; b++)
    force_block_compute(par, p, b, store_all);
  p->vsig_divv_current = store_all;
}

double force_boundary_power(const struct particles *p) {
  double power = 0.0;
  for (int b = 0; b < stencil_blocks(p->n); b++)
    power += p->boundary_power[b];
  return power;
}
