/* Set-ups (spec steps 2, 13, 18) and their exact solutions. */
#include "sph/problems.h"

#include "sph/eos.h"
#include "sph/error.h"
#include "sph/riemann.h"
#include "sph/sedov.h"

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

/* ---- tubes: two states either side of x0 (steps 13-14) ---- */

/* The right spacing by default gives equal masses: dx_right = dx_left
 * rho_left / rho_right (step 13). */
static struct tube tube_of_states(const struct params *par,
                                  struct riemann_state left,
                                  struct riemann_state right) {
  struct tube t = {left, right, par->dxleft, par->dxright};
  if (!(t.dx_right > 0.0))
    t.dx_right = par->dxleft * left.rho / right.rho;
  return t;
}

/* Whole spacings that fit in a length (tolerating round-off). */
static int spacings_in(double length, double dx) {
  return (int)floor(length / dx * (1.0 + 1e-12));
}

/* Specific internal energy of a state: P = (gamma - 1) rho u (step 17);
 * the isothermal gas carries none. */
static double state_u(const struct params *par, struct riemann_state s) {
  if (par->eos == EOS_ADIABATIC)
    return s.P / ((par->gamma - 1.0) * s.rho);
  return 0.0;
}

static void place(const struct params *par, struct particles *p, int i,
                  double x, double dx, struct riemann_state s) {
  p->x[i] = x;
  p->v[i] = s.v;
  p->m[i] = s.rho * dx;
  p->rho[i] = s.rho;
  p->h[i] = par->hfac * dx;
  p->u[i] = state_u(par, s);
  p->alpha[i] = initial_alpha(par);
  p->type[i] = PARTICLE_GAS;
  p->id[i] = i;
}

/* The particles left and right of the diaphragm (step 13). */
static void tube_counts(const struct params *par, const struct tube *t,
                        int *nl, int *nr) {
  *nl = spacings_in(par->x0 - par->xmin, t->dx_left);
  *nr = spacings_in(par->xmax - par->x0, t->dx_right);
}

static void tube_size(const struct params *par, const struct tube *t, int *n,
                      int *nghost) {
  int nl, nr;
  tube_counts(par, t, &nl, &nr);
  *n = nl + nr;
  *nghost = par->boundary == BOUNDARY_WALL ? ghost_room(par) : 0;
}

/* Particles at the middles of cells of width dx_left on [xmin, x0) and
 * dx_right on [x0, xmax], so that the diaphragm sits exactly at x0 and the
 * spacing sets the density (step 13); then the boundary particles at each
 * end (step 14), or none with walls (mirror ghosts). */
static int tube_setup(const struct params *par, const struct tube *t,
                      struct particles *p) {
  int nl, nr, n, nghost;
  tube_counts(par, t, &nl, &nr);
  tube_size(par, t, &n, &nghost);
  if (nl < 1 || nr < 1)
    return error_report("the tube needs particles on both sides of x0 = %g: "
                        "spacings %g and %g for xmin = %g, xmax = %g",
                        par->x0, t->dx_left, t->dx_right, par->xmin,
                        par->xmax);
  const int walls = par->boundary == BOUNDARY_WALL;
  if (check_fits(par, n, nghost) < 0)
    return -1;
  p->n = n;
  p->nghost = 0;
  /* Half a spacing from the diaphragm on each side (step 13); with walls,
   * half a spacing from each wall instead, so that a wall and its mirror
   * images continue the lattice, and what does not divide into spacings is
   * left at the diaphragm. */
  const double left_end = walls ? par->xmin + nl * t->dx_left : par->x0;
  const double right_start = walls ? par->xmax - nr * t->dx_right : par->x0;
  for (int k = 0; k < nl; k++)
    place(par, p, k, left_end - (nl - k - 0.5) * t->dx_left, t->dx_left,
          t->left);
  for (int k = 0; k < nr; k++)
    place(par, p, nl + k, right_start + (k + 0.5) * t->dx_right,
          t->dx_right, t->right);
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

/* size and setup of every tube problem, from its entry's tube. */
static void tube_problem_size(const struct params *par, int *n, int *nghost) {
  const struct tube t = problems_get(par->problem)->tube(par);
  tube_size(par, &t, n, nghost);
}

static int tube_problem_setup(const struct params *par, struct particles *p) {
  const struct tube t = problems_get(par->problem)->tube(par);
  return tube_setup(par, &t, p);
}

/* ---- the shock tube: any Riemann problem (steps 13-15, 18-20) ---- */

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

static struct tube shock_tube(const struct params *par) {
  const struct riemann_problem rp = problems_shock_riemann(par);
  return tube_of_states(par, rp.left, rp.right);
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

/* ---- Noh's wall shock, planar (Noh 1987, J. Comput. Phys. 72, 78) ---- */

/* Cold gas (P = 0) of density rho0 streaming at speed vin toward x0 from
 * both sides: x0 acts as a reflecting wall for each half (its mirror
 * image). The boundary particles keep the inflow (boundary = moving). */
static struct tube noh_tube(const struct params *par) {
  const struct riemann_state left = {par->rho0, par->vin, 0.0};
  const struct riemann_state right = {par->rho0, -par->vin, 0.0};
  return tube_of_states(par, left, right);
}

/* Two shocks leave x0 at D = (gamma - 1) vin / 2; behind them the gas is
 * at rest with rho = rho0 (gamma + 1)/(gamma - 1) (4 for gamma = 5/3),
 * u = vin^2 / 2 and P = (gamma - 1) rho u = rho0 vin^2 (gamma + 1)/2: the
 * Rankine-Hugoniot conditions of a strong shock into cold gas (Noh 1987,
 * sec. 5, planar case). */
static int noh_exact(const struct params *par, double t, const double *x,
                     int n, struct exact_fields *out, char *errbuf,
                     int errlen) {
  (void)errbuf;
  (void)errlen;
  const double g = par->gamma, vin = par->vin;
  const double front = 0.5 * (g - 1.0) * vin * t;
  for (int i = 0; i < n; i++) {
    const double r = x[i] - par->x0;
    if (fabs(r) < front) {
      out->rho[i] = par->rho0 * (g + 1.0) / (g - 1.0);
      out->v[i] = 0.0;
      out->u[i] = 0.5 * vin * vin;
      out->P[i] = 0.5 * (g + 1.0) * par->rho0 * vin * vin;
    } else {
      out->rho[i] = par->rho0;
      out->v[i] = r < 0.0 ? vin : -vin;
      out->u[i] = 0.0;
      out->P[i] = 0.0;
    }
  }
  return 0;
}

/* ---- the Sedov-Taylor point blast, planar (sedov.h) ---- */

/* Cold uniform gas at rest; the energy eblast (both sides together, per
 * unit area) is given as internal energy, evenly by mass, to the nblast
 * particles on each side of x0. */
static struct tube sedov_tube(const struct params *par) {
  const struct riemann_state ambient = {par->rho0, 0.0, 0.0};
  return tube_of_states(par, ambient, ambient);
}

static int sedov_setup(const struct params *par, struct particles *p) {
  const struct tube t = sedov_tube(par);
  int nl, nr;
  tube_counts(par, &t, &nl, &nr);
  if (nl < par->nblast || nr < par->nblast)
    return error_report_key(par->origin[params_find("nblast")], "nblast",
                            "value %d is more than the %d particles left or "
                            "%d right of x0 = %g",
                            par->nblast, nl, nr, par->x0);
  if (tube_setup(par, &t, p) < 0)
    return -1;
  double mass = 0.0;
  for (int i = nl - par->nblast; i < nl + par->nblast; i++)
    mass += p->m[i];
  for (int i = nl - par->nblast; i < nl + par->nblast; i++)
    p->u[i] = par->eblast / mass;
  return p->n;
}

static int sedov_exact(const struct params *par, double t, const double *x,
                       int n, struct exact_fields *out, char *errbuf,
                       int errlen) {
  struct sedov blast;
  if (sedov_init(&blast, par->gamma, par->rho0, par->eblast, errbuf,
                 errlen) != 0)
    return -1;
  for (int i = 0; i < n; i++) {
    const double r = x[i] - par->x0;
    double vr;
    sedov_sample(&blast, fabs(r), t, &out->rho[i], &vr, &out->P[i]);
    out->v[i] = r < 0.0 ? 0.0 - vr : vr; /* 0.0 - vr: no -0 */
    /* u -> infinity at the centre itself, where rho -> 0 at finite P */
    out->u[i] = out->P[i] / ((par->gamma - 1.0) * out->rho[i]);
  }
  return 0;
}

/* ---- interacting blast waves (Woodward & Colella 1984, JCP 54, 115) ---- */

/* rho = 1, v = 0 between reflecting walls at xmin and xmax; P = 1000 on
 * the first tenth of the tube, 0.01 in the middle, 100 on the last tenth
 * (their sec. IVa, on [0, 1], gamma = 1.4, to t = 0.038). No exact
 * solution: the suite measures its self-convergence. x0 only splits the
 * lattice (spacing dxleft on both sides). */
static const struct riemann_state WC84_MIDDLE = {1.0, 0.0, 0.01};
static const double WC84_P_LEFT = 1000.0, WC84_P_RIGHT = 100.0;

static struct tube blastwave_tube(const struct params *par) {
  struct tube t = tube_of_states(par, WC84_MIDDLE, WC84_MIDDLE);
  t.dx_right = t.dx_left;
  return t;
}

static int blastwave_setup(const struct params *par, struct particles *p) {
  if (tube_problem_setup(par, p) < 0)
    return -1;
  const double length = par->xmax - par->xmin;
  struct riemann_state s = WC84_MIDDLE;
  for (int i = 0; i < p->n; i++) {
    const double f = (p->x[i] - par->xmin) / length;
    if (f < 0.1 || f > 0.9) {
      s.P = f < 0.1 ? WC84_P_LEFT : WC84_P_RIGHT;
      p->u[i] = state_u(par, s);
    }
  }
  return p->n;
}

/* The order follows enum problem_kind and the `problem` choices. */
static const struct problem TABLE[] = {
    {"wave", "periodic isothermal linear standing wave (steps 2-12)", 1, 0,
     wave_setup, wave_size, wave_exact, NULL},
    {"shocktube",
     "Riemann problem with the diaphragm at x = x0; fixed or moving "
     "boundary particles, or reflecting walls "
     "(steps 13-20)",
     0, 0, tube_problem_setup, tube_problem_size, shock_exact, shock_tube},
    {"noh",
     "Noh's planar wall shock: cold gas at speed vin toward x0 from both "
     "sides (boundary = moving)",
     0, 1, tube_problem_setup, tube_problem_size, noh_exact, noh_tube},
    {"sedov",
     "planar Sedov-Taylor blast: energy eblast in the 2 nblast particles "
     "around x0 of a cold uniform gas",
     0, 1, sedov_setup, tube_problem_size, sedov_exact, sedov_tube},
    {"blastwave",
     "Woodward & Colella's interacting blast waves between walls (no "
     "exact solution)",
     0, 1, blastwave_setup, tube_problem_size, NULL, blastwave_tube},
};

int problems_count(void) { return (int)(sizeof TABLE / sizeof TABLE[0]); }

const struct problem *problems_entry(int i) { return &TABLE[i]; }

const struct problem *problems_get(int kind) { return &TABLE[kind]; }

int problems_check(const struct params *par) {
  const struct problem *prob = problems_get(par->problem);
  int rc = 0;
  if (prob->adiabatic_only && par->eos != EOS_ADIABATIC)
    rc = error_report_key(par->origin[params_find("eos")], "eos",
                          "value isothermal: problem %s (%s) needs eos = "
                          "adiabatic",
                          prob->name, par->origin[params_find("problem")]);
  if (prob->tube && !(par->xmin < par->x0 && par->x0 < par->xmax))
    rc = error_report_key(par->origin[params_find("x0")], "x0",
                          "value %g is outside the domain: the diaphragm "
                          "needs xmin < x0 < xmax (xmin = %g, xmax = %g)",
                          par->x0, par->xmin, par->xmax);
  return rc;
}
