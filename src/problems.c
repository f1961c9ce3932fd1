/* Set-ups (spec steps 2, 13, 18) and their exact solutions. */
#include "sph/problems.h"

#include "sph/eos.h"
#include "sph/error.h"
#include "sph/riemann.h"

#include <math.h>

#define PI 3.14159265358979323846

/* Ghost room a periodic set-up reserves beside its particles: each edge
 * copies the particles within 2h, i.e. about 2 hfac of them; variable h
 * may grow that, and ghosts_update() reports it if it ever does not fit. */
static int ghost_room(const struct params *par) {
  return 2 * ((int)ceil(2.0 * par->hfac) + 4);
}

/* alpha of each particle at set-up: the constant alpha, or with the
 * Morris & Monaghan switch the floor it rises from. */
static double initial_alpha(const struct params *par) {
  return par->avswitch == AVSWITCH_NONE ? par->alpha : par->alphamin;
}

static int check_fits(const struct params *par, int n, int nghost) {
  if (params_check_setup(par, n, nghost) != 0)
    return -1;
  return n;
}

/* ---- the linear standing wave (steps 2, 9, 11, 12) ---- */

static double wave_k(const struct params *par) {
  return 2.0 * PI / (par->xmax - par->xmin);
}

/* Specific internal energy giving an adiabatic sound speed equal to cs:
 * cs^2 = gamma (gamma - 1) u. Isothermal gas carries no u (u = 0). */
static double wave_u0(const struct params *par) {
  if (par->eos == EOS_ADIABATIC)
    return par->cs * par->cs / (par->gamma * (par->gamma - 1.0));
  return 0.0;
}

static void wave_size(const struct params *par, int *n, int *nghost) {
  *n = par->nx;
  *nghost = ghost_room(par);
}

static int wave_setup(const struct params *par, struct particles *p) {
  int n, nghost;
  wave_size(par, &n, &nghost);
  if (check_fits(par, n, nghost) < 0)
    return -1;
  const double dx = (par->xmax - par->xmin) / n;
  const double k = wave_k(par), amp = par->amplitude * par->cs;
  p->n = n;
  p->nghost = 0;
  for (int i = 0; i < n; i++) {
    p->x[i] = par->xmin + (i + 0.5) * dx;
    p->v[i] = amp * sin(k * (p->x[i] - par->xmin));
    p->m[i] = par->rho0 * dx;
    p->rho[i] = par->rho0;
    p->h[i] = par->hfac * dx;
    p->u[i] = wave_u0(par);
    p->alpha[i] = initial_alpha(par);
    p->type[i] = PARTICLE_GAS;
    p->id[i] = i;
  }
  return n;
}

/* Linear standing wave: v = A sin(k(x - xmin)) cos(wt), and from
 * continuity rho = rho0 (1 - (A/cs) cos(k(x - xmin)) sin(wt)), w = k cs. */
static int wave_exact(const struct params *par, double t, const double *x,
                      int n, struct exact_fields *out, char *errbuf,
                      int errlen) {
  (void)errbuf;
  (void)errlen;
  const double k = wave_k(par), omega = k * par->cs;
  const double amp = par->amplitude * par->cs;
  const double u0 = wave_u0(par);
  const double P0 = eos_pressure(par, par->rho0, u0);
  for (int i = 0; i < n; i++) {
    const double phase = k * (x[i] - par->xmin);
    const double drho =
        -par->rho0 * (amp / par->cs) * cos(phase) * sin(omega * t);
    out->v[i] = amp * sin(phase) * cos(omega * t);
    out->rho[i] = par->rho0 + drho;
    out->P[i] = P0 + par->cs * par->cs * drho;
    out->u[i] = u0 * (1.0 + (par->gamma - 1.0) * drho / par->rho0);
  }
  return 0;
}

/* ---- the shock tube: any Riemann problem (steps 13-15, 18-20) ---- */

static double shock_dxright(const struct params *par) {
  if (par->dxright > 0.0)
    return par->dxright;
  return par->dxleft * par->rhol / par->rhor; /* equal masses */
}

/* Whole spacings that fit in a length (tolerating round-off). */
static int spacings_in(double length, double dx) {
  return (int)floor(length / dx * (1.0 + 1e-12));
}

static double shock_u(const struct params *par, double rho, double P) {
  if (par->eos == EOS_ADIABATIC)
    return P / ((par->gamma - 1.0) * rho);
  return 0.0;
}

static void place(const struct params *par, struct particles *p, int i,
                  double x, double dx, double rho, double v, double P) {
  p->x[i] = x;
  p->v[i] = v;
  p->m[i] = rho * dx;
  p->rho[i] = rho;
  p->h[i] = par->hfac * dx;
  p->u[i] = shock_u(par, rho, P);
  p->alpha[i] = initial_alpha(par);
  p->type[i] = PARTICLE_GAS;
  p->id[i] = i;
}

/* Particles at the middles of cells of width dxleft on [xmin, 0) and
 * dxright on [0, xmax], so the diaphragm sits exactly at x = 0 and the
 * spacing sets the density (step 13). */
/* The particles left and right of the diaphragm (step 13). */
static void shock_counts(const struct params *par, int *nl, int *nr) {
  *nl = spacings_in(par->x0 - par->xmin, par->dxleft);
  *nr = spacings_in(par->xmax - par->x0, shock_dxright(par));
}

static void shock_size(const struct params *par, int *n, int *nghost) {
  int nl, nr;
  shock_counts(par, &nl, &nr);
  *n = nl + nr;
  *nghost = par->boundary == BOUNDARY_WALL ? ghost_room(par) : 0;
}

static int shock_setup(const struct params *par, struct particles *p) {
  const double dxl = par->dxleft, dxr = shock_dxright(par);
  int nl, nr, n, nghost;
  shock_counts(par, &nl, &nr);
  shock_size(par, &n, &nghost);
  if (nl < 1 || nr < 1)
    return error_report("the shock tube needs particles on both sides: "
                        "dxleft = %g, dxright = %g for xmin = %g, xmax = %g",
                        dxl, dxr, par->xmin, par->xmax);
  const int walls = par->boundary == BOUNDARY_WALL;
  if (check_fits(par, n, nghost) < 0)
    return -1;
  p->n = n;
  p->nghost = 0;
  /* Half a spacing from the diaphragm on each side (step 13); with walls,
   * half a spacing from each wall instead, so that a wall and its mirror
   * images continue the lattice, and what does not divide into spacings is
   * left at the diaphragm. */
  const double left_end = walls ? par->xmin + nl * dxl : par->x0;
  const double right_start = walls ? par->xmax - nr * dxr : par->x0;
  for (int k = 0; k < nl; k++)
    place(par, p, k, left_end - (nl - k - 0.5) * dxl, dxl, par->rhol,
          par->vl, par->pl);
  for (int k = 0; k < nr; k++)
    place(par, p, nl + k, right_start + (k + 0.5) * dxr, dxr, par->rhor,
          par->vr, par->pr);
  const int nbound = walls ? 0 : par->nbound; /* walls: mirror ghosts */
  for (int b = 0; b < nbound; b++) { /* step 14 */
    p->type[b] = PARTICLE_BOUNDARY;
    p->type[n - 1 - b] = PARTICLE_BOUNDARY;
    if (par->boundary == BOUNDARY_FIXED) {
      p->v[b] = 0.0;
      p->v[n - 1 - b] = 0.0;
    } /* moving: they keep their side's v (and a = du/dt = 0: force.c) */
  }
  return n;
}

struct riemann_problem problems_shock_riemann(const struct params *par) {
  struct riemann_problem rp;
  const int iso = par->eos == EOS_ISOTHERMAL;
  rp.left.rho = par->rhol;
  rp.left.v = par->vl;
  rp.left.P = iso ? par->cs * par->cs * par->rhol : par->pl;
  rp.right.rho = par->rhor;
  rp.right.v = par->vr;
  rp.right.P = iso ? par->cs * par->cs * par->rhor : par->pr;
  rp.gamma = par->gamma;
  rp.cs = par->cs;
  rp.isothermal = iso;
  rp.x0 = par->x0;
  return rp;
}

static int shock_exact(const struct params *par, double t, const double *x,
                       int n, struct exact_fields *out, char *errbuf,
                       int errlen) {
  const struct riemann_problem rp = problems_shock_riemann(par);
  struct riemann_solution sol;
  if (riemann_solve(&rp, &sol, errbuf, errlen) != 0)
    return -1;
  for (int i = 0; i < n; i++) {
    const struct riemann_state s = riemann_sample(&sol, x[i], t);
    out->rho[i] = s.rho;
    out->v[i] = s.v;
    out->P[i] = s.P;
    out->u[i] = riemann_internal_energy(&sol, &s);
  }
  return 0;
}

/* The order follows enum problem_kind and the `problem` choices. */
static const struct problem TABLE[] = {
    {"wave", "periodic isothermal linear standing wave (steps 2-12)", 1,
     wave_setup, wave_size, wave_exact},
    {"shocktube",
     "Riemann problem with the diaphragm at x = x0; fixed or moving "
     "boundary particles, or reflecting walls "
     "(steps 13-20)",
     0, shock_setup, shock_size, shock_exact},
};

int problems_count(void) { return (int)(sizeof TABLE / sizeof TABLE[0]); }

const struct problem *problems_entry(int i) { return &TABLE[i]; }

const struct problem *problems_get(int kind) { return &TABLE[kind]; }
