#include "sph/run.h"

#include "sph/avswitch.h"
#include "sph/derivs.h"
#include "sph/diag.h"
#include "sph/eos.h"
#include "sph/force.h"
#include "sph/health.h"
#include "sph/error.h"
#include "sph/integrate.h"
#include "sph/io.h"
#include "sph/l1.h"
#include "sph/outdir.h"
#include "sph/particles.h"
#include "sph/problems.h"
#include "sph/progress.h"
#include "sph/restart.h"
#include "sph/splash.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

static int thread_count(void) {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

static double wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void run_banner(const struct params *par) {
  printf("==============================================================\n");
  printf(" %s: one-dimensional smoothed particle hydrodynamics\n",
         io_version());
  printf(" OpenMP threads: %d\n", thread_count());
  printf(" parameters in use:\n");
  printf("==============================================================\n");
  params_write(par, stdout);
  printf("--------------------------------------------------------------\n");
}

/* params.used: the parameters of the run, as params_write gives them. */
static void write_params_used(FILE *f, const void *data) {
  const struct params *par = data;
  fprintf(f, "# parameters used by %s\n", io_version());
  params_write(par, f);
}

/* ---- the state of a run ---- */

struct run_state {
  const struct params *par;
  const struct problem *prob;
  struct particles p;
  struct exact_fields exact; /* NULL arrays when there is none */
  double t;
  long step;
  int next_snapshot; /* index of the next snapshot */
  FILE *ev;
  long steps_run;       /* steps taken by this process (not a restart's) */
  /* The energy ledger of the boundary particles (ev.txt's ebound): what
   * they have given the gas since t = 0, and the rate at which the gas
   * gave them energy at the last derivs (force_boundary_power). */
  double ebound, boundary_power;
  double write_seconds; /* time spent writing snapshots */
};

struct run_summary {
  const struct run_state *run;
  double wall;   /* the whole run */
  double evolve; /* the time loop */
};

static long peak_rss_kb(void) {
  struct rusage usage;
  return getrusage(RUSAGE_SELF, &usage) == 0 ? usage.ru_maxrss : -1;
}

/* ns per particle per step of the time loop, snapshot writing excluded. */
static double ns_per_particle_step(const struct run_summary *s) {
  const struct run_state *r = s->run;
  if (r->steps_run == 0)
    return 0.0;
  return 1e9 * (s->evolve - r->write_seconds) /
         ((double)r->p.n * (double)r->steps_run);
}

/* 1 if the problem is a tube whose gas moves at either end (its left or
 * right state has v != 0). */
static int gas_moves_at_ends(const struct problem *prob,
                             const struct params *par) {
  if (!prob->tube)
    return 0;
  const struct tube t = prob->tube(par);
  return t.left.v != 0.0 || t.right.v != 0.0;
}

/* The warning of a set-up that runs but is probably not what was meant,
 * or NULL: fixed boundary particles (v = 0, step 14) beside gas that
 * moves, which then meets them as walls that launch waves into the tube
 * and do work on it (boundary = moving keeps the gas's velocity). */
static const char *setup_warning(const struct params *par) {
  if (par->boundary == BOUNDARY_FIXED && par->nbound > 0 &&
      gas_moves_at_ends(problems_get(par->problem), par))
    return "the boundary particles are held at v = 0 (boundary = fixed) "
           "while the gas beside them moves (v is not 0 at an end): they act as "
           "walls and launch waves into the tube; boundary = moving keeps "
           "the gas's velocity";
  return NULL;
}

static void write_run_json(FILE *f, const void *data) {
  const struct run_summary *s = data;
  const struct run_state *r = s->run;
  const long rss = peak_rss_kb();
  fprintf(f,
          "{\n  \"version\": \"%s\",\n  \"n\": %d,\n  \"steps\": %ld,\n"
          "  \"steps_this_run\": %ld,\n  \"t_end\": %.17g,\n"
          "  \"wall_seconds\": %.6f,\n  \"evolve_seconds\": %.6f,\n"
          "  \"write_seconds\": %.6f,\n  \"snapshots_written\": %d,\n"
          "  \"threads\": %d,\n  \"ns_per_particle_step\": %.6g,\n"
          "  \"peak_rss_bytes\": %ld,\n  \"peak_bytes_per_particle\": %.6g,\n",
          io_version(), r->p.n, r->step, r->steps_run, r->t, s->wall,
          s->evolve, r->write_seconds, r->next_snapshot, thread_count(),
          ns_per_particle_step(s), rss * 1024L,
          r->p.n > 0 ? rss * 1024.0 / r->p.n : 0.0);
  const char *warning = setup_warning(r->par);
  fprintf(f, "  \"warnings\": [%s%s%s]\n}\n", warning ? "\"" : "",
          warning ? warning : "", warning ? "\"" : "");
}

/* The exact solution, if the problem has one for these parameters (an
 * ideal-gas Riemann problem that opens a vacuum has none here). */
static int has_exact(const struct run_state *r) {
  if (!r->prob->exact)
    return 0;
  double x = r->par->xmin, rho, v, P, u;
  struct exact_fields probe = {&rho, &v, &P, &u};
  char err[256] = "";
  if (r->prob->exact(r->par, 0.0, &x, 1, &probe, err, sizeof err) == 0)
    return 1;
  printf(" note: no exact solution for these parameters (%s); the snapshots "
         "carry none\n",
         err);
  return 0;
}

static int alloc_exact(struct run_state *r) {
  memset(&r->exact, 0, sizeof r->exact);
  if (r->par->output == OUTPUT_NONE || !has_exact(r))
    return 0;
  const size_t n = (size_t)r->p.n;
  r->exact.rho = malloc(n * sizeof(double));
  r->exact.v = malloc(n * sizeof(double));
  r->exact.P = malloc(n * sizeof(double));
  r->exact.u = malloc(n * sizeof(double));
  return (r->exact.rho && r->exact.v && r->exact.P && r->exact.u) ? 0 : -1;
}

static void free_exact(struct exact_fields *e) {
  free(e->rho);
  free(e->v);
  free(e->P);
  free(e->u);
}

/* Mean |SPH - exact| over gas particles. */
static int write_snapshot_now(struct run_state *r, const char *stem,
                              int index);

static int write_snapshot(struct run_state *r, const char *stem, int index) {
  if (r->par->output == OUTPUT_NONE)
    return 0;
  const double t0 = wall_seconds();
  const int rc = write_snapshot_now(r, stem, index);
  r->write_seconds += wall_seconds() - t0;
  return rc;
}

static int write_snapshot_now(struct run_state *r, const char *stem,
                              int index) {
  /* P and cs as the EOS gives them for the final rho and u of the step
   * (the pair loop makes its own from the predicted u*, and never reads
   * these arrays): what is written, not the evolution. */
  eos_compute(r->par, &r->p);
  struct snapshot s = {.par = r->par, .p = &r->p, .time = r->t, .step = r->step,
                       .ebound = r->ebound, .boundary_power = r->boundary_power};
  if (r->exact.rho) {
    char err[256] = "";
    if (r->prob->exact(r->par, r->t, r->p.x, r->p.n, &r->exact, err,
                       sizeof err) != 0)
      return error_report("exact solution: %s", err);
    s.exact = &r->exact;
    s.l1 = l1_measure(r->par, &r->p, &r->exact);
  }
  return io_write_snapshot(&s, stem, index);
}

/* NaN for each particle's vsig and div v if the last step did not store
 * them (force_compute): a crash file shows no value of an earlier step. */
static void mark_unstored(struct particles *p) {
  if (p->vsig_divv_current)
    return;
  for (int i = 0; i < p->n; i++)
    p->vsig[i] = p->divv[i] = NAN;
}

/* Leaves the state at a numerical failure in crash_NNNNN.h5. */
static void write_crash(struct run_state *r) {
  mark_unstored(&r->p);
  if (write_snapshot(r, "crash", r->next_snapshot) == 0)
    fprintf(stderr, "sph1d: the state at the failure is in %s/crash_%05d.h5; "
                    "earlier snapshots are intact\n",
            r->par->outdir, r->next_snapshot);
}

/* Stops the run with a message naming the particle, step, time and
 * quantity, and leaves its state in crash_NNNNN.h5. */
static int check_health(struct run_state *r) {
  const struct health_failure f = health_check(r->par, &r->p);
  if (f.index < 0)
    return 0;
  error_report("numerical failure at step %ld, t = %.10g: particle id %d "
               "(x = %.10g) has %s = %g",
               r->step, r->t, f.id, r->p.x[f.index], f.quantity, f.value);
  write_crash(r);
  return -1;
}

/* A timestep that stays this far below the run's time scales for this many
 * steps in a row means the run has stalled and would never reach tmax (an
 * inviscid Sod at pl = 1e4 settles at dt ~ 3e-18). A short dip, or a
 * blow-up that check_health names a few steps later, is left alone. */
#define DT_STALL 1e-12
#define DT_STALL_STEPS 1000

static int check_timestep(struct run_state *r, double dt_cfl, long *tiny) {
  const double dt_floor = DT_STALL * fmin(r->par->dtout, r->par->tmax);
  *tiny = dt_cfl < dt_floor ? *tiny + 1 : 0;
  if (*tiny < DT_STALL_STEPS)
    return 0;
  error_report("numerical failure at step %ld, t = %.10g: the timestep has "
               "stayed below %g for %d steps (dt = %g): the run has stalled",
               r->step, r->t, dt_floor, DT_STALL_STEPS, dt_cfl);
  write_crash(r);
  return -1;
}

static int log_row(struct run_state *r, const struct diag_row *row) {
  diag_write_row(r->ev, row);
  return ferror(r->ev) ? -1 : 0;
}

struct ev_rewrite {
  const char *old_path; /* the ev.txt to keep rows of, NULL for none */
  long last_step;       /* rows up to this step are kept */
};

/* The header, then the whole rows of the old file up to last_step. */
static void write_ev_start(FILE *out, const void *data) {
  const struct ev_rewrite *e = data;
  diag_write_header(out);
  FILE *old = e->old_path ? fopen(e->old_path, "r") : NULL;
  char line[4096];
  while (old && fgets(line, sizeof line, old))
    if (line[0] != '#' && strtol(line, NULL, 10) <= e->last_step &&
        strchr(line, '\n'))
      fputs(line, out);
  if (old)
    fclose(old);
}

/* Opens ev.txt: anew, or (restart) keeping the rows up to the restart
 * step, rewritten atomically, then appending. */
static int open_ev(struct run_state *r, int restart) {
  char path[PARAMS_STRLEN + 64];
  snprintf(path, sizeof path, "%s/ev.txt", r->par->outdir);
  const struct ev_rewrite start = {restart ? path : NULL, r->step};
  if (outdir_write_text(r->par->outdir, "ev.txt", write_ev_start,
                        &start) != 0)
    return -1;
  r->ev = fopen(path, "a");
  if (!r->ev)
    return error_report("cannot open '%s': %s", path, strerror(errno));
  setvbuf(r->ev, NULL, _IOLBF, 0); /* whole lines only, even if killed */
  return 0;
}

/* The next time the run must land on exactly: a multiple of dtout, or
 * tmax (step 8, with the output times hit exactly). */
static double next_target(const struct run_state *r) {
  const double t_out = r->next_snapshot * r->par->dtout;
  return t_out < r->par->tmax ? t_out : r->par->tmax;
}

/* Shortens dt to land on the target, and avoids a sliver of a step after
 * it by halving the last two steps instead. */
static double step_towards(double dt, double remaining, int *lands) {
  *lands = dt >= remaining * (1.0 - 1e-12);
  if (*lands)
    return remaining;
  if (dt > 0.5 * remaining)
    return 0.5 * remaining;
  return dt;
}

static int evolve_steps(struct run_state *r, struct progress *progress) {
  const double tmax = r->par->tmax;
  long tiny_steps = 0; /* steps in a row with dt below the stall floor */
  double dt_cfl = integrate_timestep(r->par, &r->p);
  while (r->t < tmax) {
    const double target = next_target(r);
    int lands;
    if (check_timestep(r, dt_cfl, &tiny_steps) != 0)
      return -1;
    const double dt = step_towards(dt_cfl, target - r->t, &lands);
    if (!(dt > 0.0) || !isfinite(dt))
      return error_report("timestep %g at step %ld, t = %.10g", dt, r->step,
                          r->t);
    /* vsig and div v are stored when a snapshot follows the step (at an
     * output time, or the last step of maxsteps), and while the timestep
     * is below the stall floor (the crash file of a stall shows the
     * signal speeds that set it) */
    const int last =
        r->par->maxsteps > 0 && r->steps_run + 1 >= r->par->maxsteps;
    const enum force_store store = lands || last || tiny_steps > 0
                                       ? FORCE_STORE_ALL
                                       : FORCE_STORE_RATES;
    struct step_checks checks;
    if (integrate_step_checked(r->par, r->prob, &r->p, dt, store, &checks) !=
        0) {
      /* derivs said why (h not converged, ghosts that do not fit) */
      error_report("the step from t = %.10g (step %ld) failed", r->t,
                   r->step);
      write_crash(r);
      return -1;
    }
    r->step++;
    r->steps_run++;
    r->t = lands ? target : r->t + dt;
    const double power = force_boundary_power(&r->p);
    r->ebound -= 0.5 * dt * (r->boundary_power + power); /* as (6) */
    r->boundary_power = power;
    struct diag_row row = diag_row_of(checks.sums, r->step, r->t, dt);
    row.ebound = r->ebound;
    if (log_row(r, &row) != 0 || (!checks.healthy && check_health(r) != 0))
      return -1;
    dt_cfl = checks.dt_cfl;
    progress_step(progress, r->step, r->t, tmax, dt, r->p.n);
    const int stop = r->par->maxsteps > 0 && r->steps_run >= r->par->maxsteps;
    if (lands || stop) {
      if (write_snapshot(r, "snap", r->next_snapshot) != 0)
        return -1;
      progress_snapshot(progress, r->next_snapshot, r->step, r->t);
      r->next_snapshot++;
    }
    if (stop)
      break;
  }
  return 0;
}

/* The time loop, with its progress lines (progress.h). */
static int evolve(struct run_state *r) {
  struct progress progress = progress_start(r->par, r->step);
  const int rc = evolve_steps(r, &progress);
  progress_end(&progress);
  return rc;
}

/* The arrays for nmax particles; with nmax = auto (0), for the n real
 * particles of the set-up (or of the snapshot a restart reads) and twice
 * the ghost room the set-up reserves, so that an h that grows a little
 * still finds its ghosts room. */
static int allocate(struct run_state *r, int n_restart) {
  int capacity = r->par->nmax;
  if (capacity == 0) {
    int n, nghost;
    r->prob->size(r->par, &n, &nghost);
    capacity = (n_restart > 0 ? n_restart : n) + 2 * nghost;
  }
  if (particles_alloc(&r->p, capacity) != 0)
    return error_report_key(r->par->origin[params_find("nmax")], "nmax",
                            "cannot allocate %d particles", capacity);
  return 0;
}

static int start(struct run_state *r) {
  if (allocate(r, 0) != 0 || r->prob->setup(r->par, &r->p) < 0)
    return -1;
  printf(" set-up: problem %s, n = %d particles (nmax = %d%s)\n",
         r->prob->name, r->p.n, r->p.capacity, r->par->nmax ? "" : ", auto");
  const char *warning = setup_warning(r->par);
  if (warning)
    fprintf(stderr, "sph1d: warning: %s\n", warning);
  if (alloc_exact(r) != 0)
    return error_report("out of memory for the exact solution");
  if (derivs(r->par, r->prob, &r->p, FORCE_STORE_ALL) != 0)
    return -1;
  r->boundary_power = force_boundary_power(&r->p);
  /* Nothing is written before the input and the set-up have passed. */
  if (outdir_prepare(r->par) != 0 ||
      outdir_write_text(r->par->outdir, "params.used", write_params_used,
                        r->par) != 0 ||
      splash_write_files(r->par) != 0 || open_ev(r, 0) != 0)
    return -1;
  const struct diag_row row = diag_compute(&r->p, r->step, r->t, 0.0);
  if (log_row(r, &row) != 0 || check_health(r) != 0)
    return -1;
  if (write_snapshot(r, "snap", 0) != 0) /* step 3: output after setup */
    return -1;
  r->next_snapshot = 1;
  return 0;
}

/* Continues from a snapshot: its stored a, du/dt and vsig are those of the
 * step that reached it, so the run goes on bitwise as if never stopped.
 * restart_read checks every value first: a damaged snapshot is refused
 * before anything is written. */
static int resume(struct run_state *r, struct restart_snapshot *snap) {
  if (allocate(r, snap->n) != 0 || restart_read(snap, r->par, &r->p) != 0)
    return -1;
  restart_close(snap);
  r->t = snap->time;
  r->step = snap->step;
  r->ebound = snap->ebound;
  r->boundary_power = snap->boundary_power;
  run_banner(r->par);
  if (alloc_exact(r) != 0)
    return error_report("out of memory for the exact solution");
  printf(" restart: %s at t = %.17g, step %ld, n = %d\n", snap->path, r->t,
         r->step, r->p.n);
  particles_set_hinv(&r->p); /* for the first timestep */
  r->p.vsig_divv_current = 1; /* the snapshot's, of the step that reached it */
  if (r->par->avswitch == AVSWITCH_NONE)
    avswitch_set_constant_alpha(r->par, &r->p);
  r->next_snapshot = snap->index + 1;
  if (outdir_make_writable(r->par) != 0 ||
      outdir_write_text(r->par->outdir, "params.used", write_params_used,
                        r->par) != 0 ||
      open_ev(r, 1) != 0)
    return -1;
  return 0;
}

static int run_from(const struct params *par, struct restart_snapshot *snap) {
  struct run_state r;
  memset(&r, 0, sizeof r);
  r.par = par;
  r.prob = problems_get(par->problem);
  const double t0 = wall_seconds();
  int rc = snap ? resume(&r, snap) : start(&r);
  if (rc == 0)
    particles_touch_rates(&r.p, par->avswitch == AVSWITCH_MM97);
  const double t1 = wall_seconds();
  r.write_seconds = 0.0; /* count only the writes inside the loop */
  if (rc == 0)
    rc = evolve(&r);
  const double t2 = wall_seconds();
  if (r.ev && fclose(r.ev) != 0)
    rc = -1;
  if (rc == 0) {
    const struct run_summary summary = {&r, t2 - t0, t2 - t1};
    rc = outdir_write_text(par->outdir, "run.json", write_run_json, &summary);
    printf(" done: %ld steps to t = %.6g in %.3f s (%d snapshots in %s)\n",
           r.step, r.t, t2 - t0, r.next_snapshot, par->outdir);
  }
  free_exact(&r.exact);
  particles_free(&r.p);
  return rc == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int run_simulation(const struct params *par) { return run_from(par, NULL); }

int run_restart(const struct params *par, struct restart_snapshot *snap) {
  return run_from(par, snap);
}

int run_print_exact(const struct params *par, double t, int npoints) {
  const struct problem *prob = problems_get(par->problem);
  if (!prob->exact) {
    error_report("problem %s has no exact solution", prob->name);
    return EXIT_FAILURE;
  }
  double *x = malloc((size_t)npoints * 5 * sizeof(double));
  if (!x)
    return EXIT_FAILURE;
  struct exact_fields e = {x + npoints, x + 2 * npoints, x + 3 * npoints,
                           x + 4 * npoints};
  for (int i = 0; i < npoints; i++)
    x[i] = par->xmin + (par->xmax - par->xmin) * i / (npoints - 1);
  char err[256] = "";
  if (prob->exact(par, t, x, npoints, &e, err, sizeof err) != 0) {
    error_report("exact solution: %s", err);
    free(x);
    return EXIT_FAILURE;
  }
  /* As the ASCII snapshots (io.c): labels, then the time with a decimal
   * point first on its line; no '=' (SPLASH's --exact= reader drops every
   * label before one). */
  printf("# x rho v P u\n# %.17e   time: the exact solution of problem %s\n",
         t, prob->name);
  for (int i = 0; i < npoints; i++)
    printf("%.17g %.17g %.17g %.17g %.17g\n", x[i], e.rho[i], e.v[i], e.P[i],
           e.u[i]);
  free(x);
  return EXIT_SUCCESS;
}
