/* The neighbour windows and pair loops against a brute-force O(N^2) sum of
 * eqs. (1), (2), (8)-(10), on random particles with varying h, both with
 * fixed boundaries and periodic (with the box images). */
#include "sph/density.h"
#include "sph/eos.h"
#include "sph/force.h"
#include "sph/ghosts.h"
#include "sph/kernel.h"
#include "sph/neighbours.h"
#include "sph/stencil.h"

#include "check.h"
#include "sim.h"

#include <string.h>

/* xorshift: the same numbers on every machine */
static double uniform(unsigned long long *state) {
  *state ^= *state << 13;
  *state ^= *state >> 7;
  *state ^= *state << 17;
  return (double)(*state >> 11) / 9007199254740992.0;
}

struct brute {
  double rho, a, dudt;
};

static double w_of(double r, double h) {
  return kernel_w_dw(KERNEL_CUBIC, r, 1.0 / h).w;
}
static double dw_of(double r, double h) {
  return kernel_w_dw(KERNEL_CUBIC, r, 1.0 / h).dw;
}

/* Distances to j and its periodic images. */
static int images(const struct params *par, int periodic, double dx0,
                  double out[3]) {
  const double length = par->xmax - par->xmin;
  out[0] = dx0;
  if (!periodic)
    return 1;
  out[1] = dx0 - length;
  out[2] = dx0 + length;
  return 3;
}

static double brute_rho(const struct params *par, const struct particles *p,
                        int periodic, int i) {
  double rho = 0.0, d[3];
  for (int j = 0; j < p->n; j++) {
    const int k = images(par, periodic, p->x[i] - p->x[j], d);
    for (int c = 0; c < k; c++)
      rho += p->m[j] * w_of(fabs(d[c]), p->h[i]);
  }
  return rho;
}

/* The pair (i, j) at signed distance d = x_i - x_j in the signal-velocity
 * form (avform = vsig: force.c, force_pair_vsig and conduction_pair_vsig),
 * with the Omega of each particle (gradh = 1) and the conductivity alphau
 * (adiabatic), added to b. */
static void brute_vsig_pair(const struct params *par,
                            const struct particles *p, int i, int j, double d,
                            struct brute *b) {
  const double r = fabs(d), rhat = d > 0 ? 1.0 : -1.0;
  const double w = (p->v[i] - p->v[j]) * rhat, mu = w < 0 ? w : 0.0;
  const double oi = par->gradh ? p->omega[i] : 1.0;
  const double oj = par->gradh ? p->omega[j] : 1.0;
  const double rhoinv_ab = 0.5 * (1.0 / p->rho[i] + 1.0 / p->rho[j]);
  const double Pi = -par->alpha * 0.5 * (p->cs[i] + p->cs[j] - par->beta * mu) *
                    mu * rhoinv_ab;
  const double dwi = dw_of(r, p->h[i]), dwj = dw_of(r, p->h[j]);
  const double gi = dwi * rhat, gj = dwj * rhat;
  const double gbar = 0.5 * (gi / oi + gj / oj);
  const double Pi_i = p->P[i] / (oi * p->rho[i] * p->rho[i]);
  const double Pj_j = p->P[j] / (oj * p->rho[j] * p->rho[j]);
  b->a -= p->m[j] * (Pi_i * gi + Pj_j * gj + Pi * gbar);
  b->dudt += p->m[j] * (Pi_i * gi + 0.5 * Pi * gbar) * (p->v[i] - p->v[j]);
  if (par->alphau > 0.0)
    b->dudt += p->m[j] * par->alphau *
               sqrt(fabs(p->P[i] - p->P[j]) * rhoinv_ab) *
               (p->u[i] - p->u[j]) * rhoinv_ab * 0.5 * (dwi / oi + dwj / oj);
}

static struct brute brute_force(const struct params *par,
                                const struct particles *p, int periodic,
                                int i) {
  struct brute b = {0.0, 0.0, 0.0};
  double d[3];
  for (int j = 0; j < p->n; j++) {
    const int k = images(par, periodic, p->x[i] - p->x[j], d);
    for (int c = 0; c < k; c++) {
      const double r = fabs(d[c]);
      if (r == 0.0)
        continue;
      if (par->avform == AVFORM_VSIG) {
        brute_vsig_pair(par, p, i, j, d[c], &b);
        continue;
      }
      const double rhat = d[c] > 0 ? 1.0 : -1.0;
      const double vr = (p->v[i] - p->v[j]) * rhat;
      double qi = 0.0, qj = 0.0;
      if (vr < 0) { /* (8), (9) */
        qi = -0.5 * p->rho[i] * (par->alpha * p->cs[i] - par->beta * vr) * vr;
        qj = -0.5 * p->rho[j] * (par->alpha * p->cs[j] - par->beta * vr) * vr;
      }
      const double gi = dw_of(r, p->h[i]) * rhat, gj = dw_of(r, p->h[j]) * rhat;
      b.a -= p->m[j] * ((p->P[i] + qi) / (p->rho[i] * p->rho[i]) * gi +
                        (p->P[j] + qj) / (p->rho[j] * p->rho[j]) * gj); /* (2) */
      b.dudt += p->m[j] * (p->P[i] + qi) / (p->rho[i] * p->rho[i]) *
                (p->v[i] - p->v[j]) * gi; /* (10) */
      if (par->alphau > 0.0) { /* Price 2008, eq. 28 */
        const double rho_ab = 0.5 * (p->rho[i] + p->rho[j]);
        b.dudt += p->m[j] * par->alphau * sqrt(fabs(p->P[i] - p->P[j]) / rho_ab) *
                  (p->u[i] - p->u[j]) / rho_ab * 0.5 *
                  (dw_of(r, p->h[i]) + dw_of(r, p->h[j]));
      }
    }
  }
  return b;
}

/* Random positions (sorted), masses, h varying by 4x, velocities. */
static void scramble(const struct params *par, struct particles *p,
                     unsigned long long seed) {
  unsigned long long s = seed;
  const double length = par->xmax - par->xmin, dx = length / p->n;
  for (int i = 0; i < p->n; i++) {
    p->x[i] = par->xmin + (i + 0.1 + 0.8 * uniform(&s)) * dx;
    p->m[i] = dx * (0.5 + uniform(&s));
    p->h[i] = dx * (1.0 + 3.0 * uniform(&s));
    p->v[i] = uniform(&s) - 0.5;
    p->u[i] = 1.0 + uniform(&s);
    p->type[i] = PARTICLE_GAS;
  }
}

static void compare(struct check_tally *t, const char *label,
                    const struct params *par, struct particles *p,
                    int periodic, int stride, double tol) {
  if (periodic && ghosts_update(p, par->xmin, par->xmax) != 0)
    exit(2);
  density_sum(p);
  eos_compute(par, p);
  if (periodic)
    ghosts_refresh(p);
  neighbours_prepare(p);
  force_compute(par, p, FORCE_STORE_ALL);
  double err_rho = 0, err_a = 0, err_du = 0, scale_a = 0, scale_du = 0;
  for (int i = 0; i < p->n; i += stride) {
    const double rho = brute_rho(par, p, periodic, i);
    err_rho = fmax(err_rho, fabs(p->rho[i] - rho) / rho);
  }
  for (int i = 0; i < p->n; i += stride) {
    const struct brute b = brute_force(par, p, periodic, i);
    err_a = fmax(err_a, fabs(p->a[i] - b.a));
    err_du = fmax(err_du, fabs(p->dudt[i] - b.dudt));
    scale_a = fmax(scale_a, fabs(b.a));
    scale_du = fmax(scale_du, fabs(b.dudt));
  }
  char name[128];
  /* Same terms, summed in another order, and a ghost's x_j + L rounded
   * where the brute force rounds x_i - x_j - L: agreement to tol. */
  snprintf(name, sizeof name, "%s: rho (1) vs brute force (rel)", label);
  check_close(t, name, err_rho, 0.0, tol);
  snprintf(name, sizeof name, "%s: a (2) vs brute force (rel)", label);
  check_close(t, name, err_a / scale_a, 0.0, 10 * tol);
  snprintf(name, sizeof name, "%s: du/dt (10) vs brute force (rel)", label);
  check_close(t, name, err_du / scale_du, 0.0, 10 * tol);
}

/* 1 if every block's far-form hint (particles.h: 1 if its last sums
 * found q >= 1 at every |k| >= STENCIL_FAR_OFFSET) is wanted. */
static int all_hints(const int *hint, int n, int wanted) {
  for (int b = 0; b < stencil_blocks(n); b++)
    if (hint[b] != wanted)
      return 0;
  return 1;
}

/* The kernel's far form (kernel.h). Particles on a lattice of spacing dx,
 * with h = 1.2 dx (q = 1.67 at |k| = 2) and then h about 2.2 dx (q about
 * 0.9 there; stencils of 4): the second sums start from the hints of the
 * first, which try the far form, and must find that it does not hold and
 * sum with the full form. Both against the brute force. */
static void far_form(struct check_tally *t) {
  struct params par;
  struct particles p;
  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.001", "nmax=1000",
            "eos=adiabatic", "alpha=1", "beta=2", "nbound=0", "xmin=-0.5",
            "xmax=0.5");
  unsigned long long s = 777;
  const double dx = (par.xmax - par.xmin) / p.n;
  for (int i = 0; i < p.n; i++) {
    p.x[i] = par.xmin + (i + 0.5) * dx;
    p.m[i] = dx;
    p.h[i] = 1.2 * dx;
    p.v[i] = uniform(&s) - 0.5;
    p.u[i] = 1.0 + uniform(&s);
    p.type[i] = PARTICLE_GAS;
  }
  p.nghost = 0;
  for (int b = 0; b < stencil_blocks(p.n); b++)
    p.gather_width[b] = 0; /* not the set-up's, wide at its contact */
  compare(t, "lattice, h = 1.2 dx", &par, &p, 0, 1, 1e-13);
  check_true(t, "lattice, h = 1.2 dx: every block's density hint is far",
             all_hints(p.density_far, p.n, 1));
  check_true(t, "lattice, h = 1.2 dx: every block's pair hint is far",
             all_hints(p.pair_far, p.n, 1));
  for (int i = 0; i < p.n; i++)
    p.h[i] = (2.15 + 0.1 * uniform(&s)) * dx;
  compare(t, "lattice, h = 2.2 dx after 1.2 dx", &par, &p, 0, 1, 1e-13);
  check_true(t, "lattice, h = 2.2 dx: no block's density hint is far",
             all_hints(p.density_far, p.n, 0));
  check_true(t, "lattice, h = 2.2 dx: no block's pair hint is far",
             all_hints(p.pair_far, p.n, 0));
  particles_free(&p);
}

/* Density (with varh, the h iterations of (7) and the h kept), the EOS
 * and the pair loop from p's state, every block's far-form hints set to
 * hint and its first density stencil width to width first; the h, rho, a
 * and du/dt they make go to out[0 .. 4n), and p's h, rho and stencil
 * widths are put back. */
static void sums_with_hints(const struct params *par, struct particles *p,
                            int hint, int width, double *out) {
  const int n = p->n, nblocks = stencil_blocks(n);
  double *saved = malloc(2 * (size_t)n * sizeof *saved);
  int *widths = malloc((size_t)nblocks * sizeof *widths);
  if (!saved || !widths)
    exit(2);
  memcpy(saved, p->h, n * sizeof *saved);
  memcpy(saved + n, p->rho, n * sizeof *saved);
  memcpy(widths, p->gather_width, nblocks * sizeof *widths);
  for (int b = 0; b < nblocks; b++) {
    p->density_far[b] = p->pair_far[b] = hint;
    p->gather_width[b] = width;
  }
  if (density_compute(par, 0, p) != 0)
    exit(2);
  eos_compute(par, p);
  force_compute(par, p, FORCE_STORE_ALL);
  const double *made[] = {p->h, p->rho, p->a, p->dudt};
  for (int k = 0; k < 4; k++)
    memcpy(out + k * n, made[k], n * sizeof *out);
  memcpy(p->h, saved, n * sizeof *saved);
  memcpy(p->rho, saved + n, n * sizeof *saved);
  memcpy(p->gather_width, widths, nblocks * sizeof *widths);
  free(saved);
  free(widths);
}

/* The sums from far hints (a first width of 0), then from full ones (a
 * first width of full_width): 1 if they are the same bit for bit. *hints
 * is 1 if the first left every block's density hint at density_hint and,
 * unless pair_hint < 0, its pair hint at pair_hint. */
static int far_then_full(const struct params *par, struct particles *p,
                         int full_width, int density_hint, int pair_hint,
                         int *hints) {
  const int n = p->n;
  double *far = malloc(8 * (size_t)n * sizeof *far), *full = far + 4 * n;
  if (!far)
    exit(2);
  sums_with_hints(par, p, 1, 0, far);
  *hints = all_hints(p->density_far, n, density_hint) &&
           (pair_hint < 0 || all_hints(p->pair_far, n, pair_hint));
  sums_with_hints(par, p, 0, full_width, full);
  const int same = memcmp(far, full, 4 * (size_t)n * sizeof *far) == 0;
  free(far);
  return same;
}

/* p's gas on a lattice of spacing dx over the box, each particle moved by
 * up to 0.05 dx, at h = h_dx dx, rho = 1 and random v and u: the state
 * of the far-form tests. */
static void jittered_lattice(const struct params *par, struct particles *p,
                             double h_dx, unsigned long long seed) {
  const double dx = (par->xmax - par->xmin) / p->n;
  for (int i = 0; i < p->n; i++) {
    p->x[i] = par->xmin + (i + 0.45 + 0.1 * uniform(&seed)) * dx;
    p->m[i] = dx;
    p->h[i] = h_dx * dx;
    p->rho[i] = 1.0;
    p->v[i] = uniform(&seed) - 0.5;
    p->u[i] = 1.0 + uniform(&seed);
    p->type[i] = PARTICLE_GAS;
  }
  p->nghost = 0;
}

/* The far form kept: on a jittered lattice with h about 1.2 dx (q >= 1.3
 * at |k| = 2), with varh, the sums that start from far hints keep the far
 * form (the hints stay 1) and give bit for bit the full form's: the
 * density particle by particle (a first stencil of 5, wider than the
 * vectorised loops take, which the h iterations keep), the pair loop
 * from hints of 0. */
static void far_form_kept(struct check_tally *t, const char *kernel) {
  struct params par;
  struct particles p;
  char kernel_word[64];
  snprintf(kernel_word, sizeof kernel_word, "kernel=%s", kernel);
  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.001", "nmax=1000",
            "eos=adiabatic", "alpha=1", "beta=2", "nbound=0", "xmin=-0.5",
            "xmax=0.5", "varh=1", "nh_iter=3", kernel_word);
  jittered_lattice(&par, &p, 1.2, 4711);
  int hints;
  const int same = far_then_full(&par, &p, 5, 1, 1, &hints);
  char name[128];
  snprintf(name, sizeof name, "%s, varh: the far form is kept in every block",
           kernel);
  check_true(t, name, hints);
  snprintf(name, sizeof name,
           "%s, varh: h, rho, a, du/dt of the far form bit for bit the full "
           "form's", kernel);
  check_true(t, name, same);
  particles_free(&p);
}

/* The grad-h solver's sums (density.c, gradh_interior) on the jittered
 * lattice of far_form_kept, h solved for hfac: from far hints, bit for
 * bit what they are from hints of 0 (the full form first). At hfac = 1.2
 * (q >= 1.3 at |k| = 2) the far form holds and the hints stay 1; at
 * hfac = 2.2 (q about 0.9 there) it fails, is summed again in full, and
 * the hints become 0. */
static void far_form_gradh(struct check_tally *t, const char *kernel,
                           const char *hfac, int far_holds) {
  struct params par;
  struct particles p;
  char kernel_word[64], hfac_word[64];
  snprintf(kernel_word, sizeof kernel_word, "kernel=%s", kernel);
  snprintf(hfac_word, sizeof hfac_word, "hfac=%s", hfac);
  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.001", "nmax=1000",
            "eos=adiabatic", "alpha=1", "beta=2", "nbound=0", "xmin=-0.5",
            "xmax=0.5", "gradh=1", kernel_word, hfac_word);
  jittered_lattice(&par, &p, par.hfac, 1729);
  int hints;
  const int same = far_then_full(&par, &p, 0, far_holds, -1, &hints);
  char name[160];
  snprintf(name, sizeof name, "%s, gradh, hfac = %s: every block's density "
           "hint %s", kernel, hfac, far_holds ? "stays far" : "turns full");
  check_true(t, name, hints);
  snprintf(name, sizeof name,
           "%s, gradh, hfac = %s: h, rho, a, du/dt from far hints bit for bit "
           "those from full ones", kernel, hfac);
  check_true(t, name, same);
  particles_free(&p);
}

int main(void) {
  struct check_tally t = {0, 0};
  struct params par;
  struct particles p;
  SIM_START(&par, &p, "problem=wave", "nx=300", "nmax=1000", "eos=adiabatic",
            "alpha=1", "beta=2", "xmin=-0.3", "xmax=1.7");
  scramble(&par, &p, 12345);
  compare(&t, "periodic, random", &par, &p, 1, 1, 1e-13);
  particles_free(&p);

  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.01", "nmax=1000",
            "eos=adiabatic", "alpha=1", "beta=2", "nbound=0", "xmin=-0.5",
            "xmax=0.5");
  scramble(&par, &p, 987);
  p.nghost = 0;
  compare(&t, "open, random", &par, &p, 0, 1, 1e-13);
  particles_free(&p);

  /* h 20x larger for 16 particles at the end of the first stencil block
   * (256 particles): the pair loop of the next block must reach them
   * through h_j. */
  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.001", "nmax=1000",
            "eos=adiabatic", "alpha=1", "beta=2", "nbound=0", "xmin=-0.5",
            "xmax=0.5");
  scramble(&par, &p, 31337);
  for (int i = 240; i < 256; i++)
    p.h[i] *= 20.0;
  p.nghost = 0;
  compare(&t, "open, random, wide h across blocks", &par, &p, 0, 1, 1e-13);
  particles_free(&p);

  /* Large enough for the threaded paths (chunked reach scans, parallel
   * loops); every 37th particle against the brute-force sum. With h ~ 1e-4
   * of the box, rounding of x +- L shifts q by ~eps L / h ~ 1e-12: the
   * tolerance follows (measured 1e-13). */
  SIM_START(&par, &p, "problem=wave", "nx=20000", "nmax=21000",
            "eos=adiabatic", "alpha=1", "beta=2");
  scramble(&par, &p, 4242);
  compare(&t, "periodic, random, 20000", &par, &p, 1, 37, 1e-11);
  particles_free(&p);

  /* The conductivity with the spec's viscosity. */
  SIM_START(&par, &p, "problem=wave", "nx=300", "nmax=1000", "eos=adiabatic",
            "alpha=1", "beta=2", "xmin=-0.3", "xmax=1.7", "alphau=0.5");
  scramble(&par, &p, 5772);
  compare(&t, "periodic, random, alphau", &par, &p, 1, 1, 1e-13);
  particles_free(&p);

  /* The signal-velocity form, with each particle's Omega (random, as the
   * gradh solver would leave them) and the conductivity. */
  SIM_START(&par, &p, "problem=wave", "nx=300", "nmax=1000", "eos=adiabatic",
            "alpha=0.8", "beta=2", "xmin=-0.3", "xmax=1.7", "avform=vsig",
            "alphau=0.5", "gradh=1");
  scramble(&par, &p, 2718);
  for (int i = 0; i < p.n; i++)
    p.omega[i] = 0.7 + 0.6 * (double)((i * 7919) % 1000) / 1000.0;
  compare(&t, "periodic, random, vsig form, Omega, alphau", &par, &p, 1, 1,
          1e-13);
  particles_free(&p);
  SIM_START(&par, &p, "problem=shocktube", "dxleft=0.01", "nmax=1000",
            "eos=adiabatic", "alpha=1", "beta=2", "nbound=0", "xmin=-0.5",
            "xmax=0.5", "avform=vsig");
  scramble(&par, &p, 1618);
  p.nghost = 0;
  compare(&t, "open, random, vsig form", &par, &p, 0, 1, 1e-13);
  particles_free(&p);

  far_form(&t);
  far_form_kept(&t, "cubic");
  far_form_kept(&t, "quintic");
  far_form_gradh(&t, "cubic", "1.2", 1);
  far_form_gradh(&t, "cubic", "2.2", 0);
  far_form_gradh(&t, "quintic", "1.2", 1);
  return check_summary(&t, "test_pairs");
}
