/* Exact Riemann solvers for the ideal and the isothermal gas.
 *
 * Equation numbers refer to E. F. Toro, "Riemann Solvers and Numerical
 * Methods for Fluid Dynamics", 3rd ed. (Springer 2009), chapter 4.
 *
 * Both star-region problems reduce to one monotone increasing scalar
 * function of one unknown, which is solved in the logarithm of that unknown
 * (ln p for the ideal gas, ln rho for the isothermal gas): the logarithm
 * keeps the unknown positive, makes bracketing by additive steps work for
 * any scale, and turns GSL's absolute/relative interval test into a relative
 * accuracy of a few ulps in the unknown itself.
 */
#include "sph/riemann.h"

#include "sph/error.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>

/* The side of the contact a wave lives on, used as the sign of the wave's
 * characteristic speed relative to the flow: the left wave moves at
 * v - c, the right wave at v + c. */
enum side { LEFT = -1, RIGHT = +1 };

enum {
  ROOT_MAX_ITERATIONS = 200, /* Brent converges in far fewer */
  BRACKET_MAX_STEPS = 12     /* steps double: reaches e^(+-4095) */
};
static const double ROOT_TOLERANCE = 4.0 * DBL_EPSILON; /* in ln(unknown) */

/* ------------------------------------------------------------------------ */
/* Root finding: bracket and Brent for a monotone increasing function       */
/* ------------------------------------------------------------------------ */

/* Widens [*lo, *hi] by doubling steps until f(lo) <= 0 <= f(hi). */
static int bracket_increasing_root(gsl_function *function, double *lo,
                                   double *hi, double *f_lo, double *f_hi,
                                   char *errbuf, int errlen) {
  double step = 1.0;
  int n;
  *f_lo = GSL_FN_EVAL(function, *lo);
  *f_hi = GSL_FN_EVAL(function, *hi);
  for (n = 0; *f_lo > 0.0 && n < BRACKET_MAX_STEPS; ++n) {
    *hi = *lo;
    *f_hi = *f_lo;
    *lo -= step;
    step *= 2.0;
    *f_lo = GSL_FN_EVAL(function, *lo);
  }
  step = 1.0;
  for (n = 0; *f_hi < 0.0 && n < BRACKET_MAX_STEPS; ++n) {
    *lo = *hi;
    *f_lo = *f_hi;
    *hi += step;
    step *= 2.0;
    *f_hi = GSL_FN_EVAL(function, *hi);
  }
  if (!(isfinite(*f_lo) && isfinite(*f_hi) && *f_lo <= 0.0 && *f_hi >= 0.0))
    return error_into(errbuf, errlen,
                      "riemann: cannot bracket the star-region root "
                      "(ln x in [%g, %g], f = %g, %g): star state outside the "
                      "floating-point range (near vacuum?)",
                      *lo, *hi, *f_lo, *f_hi);
  return 0;
}

/* Brent's method on a bracket with f(lo) < 0 < f(hi). */
static int brent_root(gsl_function *function, double lo, double hi,
                      double *root, char *errbuf, int errlen) {
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  int status, iteration;
  if (solver == NULL)
    return error_into(errbuf, errlen, "riemann: gsl_root_fsolver_alloc failed");
  status = gsl_root_fsolver_set(solver, function, lo, hi);
  if (status != GSL_SUCCESS) {
    gsl_root_fsolver_free(solver);
    return error_into(errbuf, errlen, "riemann: gsl_root_fsolver_set: %s",
                      gsl_strerror(status));
  }
  status = GSL_CONTINUE;
  for (iteration = 0; status == GSL_CONTINUE && iteration < ROOT_MAX_ITERATIONS;
       ++iteration) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS)
      break;
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver),
                                    gsl_root_fsolver_x_upper(solver),
                                    ROOT_TOLERANCE, ROOT_TOLERANCE);
  }
  *root = gsl_root_fsolver_root(solver);
  gsl_root_fsolver_free(solver);
  if (status == GSL_CONTINUE)
    return error_into(errbuf, errlen,
                      "riemann: Brent did not converge in %d iterations",
                      ROOT_MAX_ITERATIONS);
  if (status != GSL_SUCCESS)
    return error_into(errbuf, errlen, "riemann: Brent iteration: %s",
                      gsl_strerror(status));
  return 0;
}

/* Root of a monotone increasing function, searched from [lo, hi]. */
static int find_increasing_root(gsl_function *function, double lo, double hi,
                                double *root, char *errbuf, int errlen) {
  double f_lo, f_hi;
  if (bracket_increasing_root(function, &lo, &hi, &f_lo, &f_hi, errbuf,
                              errlen))
    return 1;
  if (f_lo == 0.0) {
    *root = lo;
    return 0;
  }
  if (f_hi == 0.0) {
    *root = hi;
    return 0;
  }
  return brent_root(function, lo, hi, root, errbuf, errlen);
}

/* ------------------------------------------------------------------------ */
/* Small helpers shared by both gases                                       */
/* ------------------------------------------------------------------------ */

static const struct riemann_state *initial_state(
    const struct riemann_problem *problem, enum side side) {
  return side == LEFT ? &problem->left : &problem->right;
}

static enum riemann_wave wave_on(const struct riemann_solution *solution,
                                 enum side side) {
  return side == LEFT ? solution->wave_left : solution->wave_right;
}

static struct riemann_state star_state(
    const struct riemann_solution *solution, enum side side) {
  struct riemann_state star;
  star.rho = side == LEFT ? solution->rho_star_left : solution->rho_star_right;
  star.v = solution->v_star;
  star.P = solution->P_star;
  return star;
}

/* The isothermal gas takes its pressure from the equation of state
 * P = cs^2 rho, whatever P the caller put into the initial states. */
static struct riemann_state with_equation_of_state(
    const struct riemann_problem *problem, struct riemann_state state) {
  if (problem->isothermal)
    state.P = problem->cs * problem->cs * state.rho;
  return state;
}

static int state_is_valid(const struct riemann_state *state, int need_P) {
  return isfinite(state->rho) && state->rho > 0.0 && isfinite(state->v) &&
         (!need_P || (isfinite(state->P) && state->P > 0.0));
}

static void mark_unsolved(struct riemann_solution *solution) {
  solution->P_star = NAN;
  solution->v_star = NAN;
  solution->rho_star_left = NAN;
  solution->rho_star_right = NAN;
  solution->wave_left = RIEMANN_SHOCK;
  solution->wave_right = RIEMANN_SHOCK;
}

/* ------------------------------------------------------------------------ */
/* Ideal gas                                                                */
/* ------------------------------------------------------------------------ */

static double ideal_sound_speed(double rho, double P, double gamma) {
  return sqrt(gamma * P / rho);
}

/* f_K(p), Toro eq. 4.6 (shock, p > p_K) and eq. 4.7 (rarefaction), with
 * A_K, B_K of eq. 4.8. The same expression serves K = L and K = R. */
static double ideal_pressure_function(double p,
                                      const struct riemann_state *K,
                                      double gamma) {
  if (p > K->P) {
    const double A = 2.0 / ((gamma + 1.0) * K->rho);        /* eq. 4.8 */
    const double B = (gamma - 1.0) / (gamma + 1.0) * K->P;  /* eq. 4.8 */
    return (p - K->P) * sqrt(A / (p + B));                  /* eq. 4.6 */
  }
  return 2.0 * ideal_sound_speed(K->rho, K->P, gamma) / (gamma - 1.0) *
         (pow(p / K->P, (gamma - 1.0) / (2.0 * gamma)) - 1.0); /* eq. 4.7 */
}

/* f(p) = f_L(p) + f_R(p) + (v_R - v_L), Toro eq. 4.5, as a function of
 * ln p. */
static double ideal_star_function_of_log_p(double log_p, void *params) {
  const struct riemann_problem *problem = params;
  const double p = exp(log_p);
  return ideal_pressure_function(p, &problem->left, problem->gamma) +
         ideal_pressure_function(p, &problem->right, problem->gamma) +
         (problem->right.v - problem->left.v);
}

/* Star density behind a shock (Toro eqs. 4.50, 4.57) or a rarefaction
 * (eqs. 4.53, 4.60); the formulas are the same on both sides. */
static double ideal_star_density(double P_star,
                                 const struct riemann_state *K,
                                 double gamma) {
  const double ratio = P_star / K->P;
  if (P_star > K->P) {
    const double g = (gamma - 1.0) / (gamma + 1.0);
    return K->rho * (ratio + g) / (g * ratio + 1.0); /* eqs. 4.50, 4.57 */
  }
  return K->rho * pow(ratio, 1.0 / gamma); /* eqs. 4.53, 4.60 */
}

static int ideal_check_input(const struct riemann_problem *problem,
                             char *errbuf, int errlen) {
  if (!(isfinite(problem->gamma) && problem->gamma > 1.0))
    return error_into(errbuf, errlen,
                      "riemann: ideal gas needs gamma > 1 (got %g)",
                      problem->gamma);
  if (!state_is_valid(&problem->left, 1) || !state_is_valid(&problem->right, 1))
    return error_into(
        errbuf, errlen,
        "riemann: ideal gas needs finite states with rho > 0, P > 0 "
        "(left %g %g %g, right %g %g %g)",
        problem->left.rho, problem->left.v, problem->left.P, problem->right.rho,
        problem->right.v, problem->right.P);
  return 0;
}

/* Pressure positivity condition, Toro eq. 4.40: the star region exists only
 * if (du)_crit = 2 (c_L + c_R)/(gamma - 1) > v_R - v_L. */
static int ideal_check_no_vacuum(const struct riemann_problem *problem,
                                 char *errbuf, int errlen) {
  const double gamma = problem->gamma;
  const double c_L = ideal_sound_speed(problem->left.rho, problem->left.P,
                                       gamma);
  const double c_R = ideal_sound_speed(problem->right.rho, problem->right.P,
                                       gamma);
  const double du_crit = 2.0 * (c_L + c_R) / (gamma - 1.0); /* eq. 4.40 */
  const double du = problem->right.v - problem->left.v;
  if (!(du_crit > du))
    return error_into(errbuf, errlen,
                      "riemann: the initial states generate a vacuum "
                      "(v_R - v_L = %g >= 2 (c_L + c_R)/(gamma - 1) = %g, "
                      "Toro eq. 4.40)",
                      du, du_crit);
  return 0;
}

static int ideal_solve(const struct riemann_problem *problem,
                       struct riemann_solution *solution, char *errbuf,
                       int errlen) {
  gsl_function function;
  double log_p_star, f_L, f_R;
  const double gamma = problem->gamma;
  if (ideal_check_input(problem, errbuf, errlen) ||
      ideal_check_no_vacuum(problem, errbuf, errlen))
    return 1;
  function.function = ideal_star_function_of_log_p;
  function.params = (void *)problem;
  if (find_increasing_root(&function, log(fmin(problem->left.P,
                                               problem->right.P)),
                           log(fmax(problem->left.P, problem->right.P)),
                           &log_p_star, errbuf, errlen))
    return 1;
  solution->P_star = exp(log_p_star);
  f_L = ideal_pressure_function(solution->P_star, &problem->left, gamma);
  f_R = ideal_pressure_function(solution->P_star, &problem->right, gamma);
  solution->v_star = 0.5 * (problem->left.v + problem->right.v) +
                     0.5 * (f_R - f_L); /* eq. 4.9 */
  solution->rho_star_left =
      ideal_star_density(solution->P_star, &problem->left, gamma);
  solution->rho_star_right =
      ideal_star_density(solution->P_star, &problem->right, gamma);
  solution->wave_left = solution->P_star > problem->left.P
                            ? RIEMANN_SHOCK
                            : RIEMANN_RAREFACTION;
  solution->wave_right = solution->P_star > problem->right.P
                             ? RIEMANN_SHOCK
                             : RIEMANN_RAREFACTION;
  return 0;
}

/* Head and tail speeds of the wave on one side. Shock speed: Toro eq. 4.52
 * (left), eq. 4.59 (right). Rarefaction head: eqs. 4.55, 4.62; tail
 * v* -/+ c*_K with c*_K from eqs. 4.54, 4.61. */
static void ideal_wave_speeds(const struct riemann_solution *solution,
                              enum side side, double *head, double *tail) {
  const struct riemann_state *K = initial_state(&solution->problem, side);
  const double gamma = solution->problem.gamma;
  const double c_K = ideal_sound_speed(K->rho, K->P, gamma);
  const double ratio = solution->P_star / K->P;
  if (wave_on(solution, side) == RIEMANN_SHOCK) {
    *head = K->v + side * c_K *
                       sqrt((gamma + 1.0) / (2.0 * gamma) * ratio +
                            (gamma - 1.0) / (2.0 * gamma)); /* 4.52, 4.59 */
    *tail = *head;
    return;
  }
  *head = K->v + side * c_K; /* eqs. 4.55, 4.62 */
  *tail = solution->v_star +
          side * c_K * pow(ratio, (gamma - 1.0) / (2.0 * gamma)); /* 4.54 */
}

/* State inside a rarefaction fan at xi = (x - x0)/t: Toro eq. 4.56 (left,
 * side = -1) and eq. 4.63 (right, side = +1). */
static struct riemann_state ideal_fan_state(const struct riemann_state *K,
                                            enum side side, double gamma,
                                            double xi) {
  struct riemann_state fan;
  const double c_K = ideal_sound_speed(K->rho, K->P, gamma);
  const double base = 2.0 / (gamma + 1.0) -
                      side * (gamma - 1.0) / ((gamma + 1.0) * c_K) *
                          (K->v - xi);
  fan.rho = K->rho * pow(base, 2.0 / (gamma - 1.0));
  fan.v = 2.0 / (gamma + 1.0) *
          (-side * c_K + 0.5 * (gamma - 1.0) * K->v + xi);
  fan.P = K->P * pow(base, 2.0 * gamma / (gamma - 1.0));
  return fan;
}

/* ------------------------------------------------------------------------ */
/* Isothermal gas, P = cs^2 rho                                             */
/* ------------------------------------------------------------------------ */

/* The isothermal analogue of f_K: the velocity change across the wave on
 * side K, as a function of y = ln rho, such that v* = v_L - f_L = v_R + f_R.
 *   shock (rho > rho_K), Rankine-Hugoniot:
 *     f_K = cs (rho - rho_K)/sqrt(rho rho_K) = 2 cs sinh((y - y_K)/2)
 *   rarefaction, Riemann invariant v -/+ cs ln rho constant:
 *     f_K = cs ln(rho/rho_K) = cs (y - y_K). */
static double isothermal_velocity_function(double log_rho,
                                           const struct riemann_state *K,
                                           double cs) {
  const double log_ratio = log_rho - log(K->rho);
  if (log_ratio > 0.0)
    return 2.0 * cs * sinh(0.5 * log_ratio);
  return cs * log_ratio;
}

/* f_L + f_R + (v_R - v_L), the analogue of Toro eq. 4.5, in ln rho. */
static double isothermal_star_function_of_log_rho(double log_rho,
                                                  void *params) {
  const struct riemann_problem *problem = params;
  return isothermal_velocity_function(log_rho, &problem->left, problem->cs) +
         isothermal_velocity_function(log_rho, &problem->right, problem->cs) +
         (problem->right.v - problem->left.v);
}

static int isothermal_check_input(const struct riemann_problem *problem,
                                  char *errbuf, int errlen) {
  if (!(isfinite(problem->cs) && problem->cs > 0.0))
    return error_into(errbuf, errlen,
                      "riemann: isothermal gas needs cs > 0 (got %g)",
                      problem->cs);
  if (!state_is_valid(&problem->left, 0) || !state_is_valid(&problem->right, 0))
    return error_into(
        errbuf, errlen,
        "riemann: isothermal gas needs finite states with rho > 0 "
        "(left %g %g, right %g %g)",
        problem->left.rho, problem->left.v, problem->right.rho,
        problem->right.v);
  return 0;
}

/* Both f_K tend to -infinity as rho -> 0, so a root always exists: the
 * isothermal gas never generates a vacuum, but rho_star = exp(y) can fall
 * below the smallest double. Below min(y_L, y_R) both waves are
 * rarefactions, f is linear, and its root is explicit:
 * y = (y_L + y_R)/2 - (v_R - v_L)/(2 cs). */
static int isothermal_check_representable(
    const struct riemann_problem *problem, char *errbuf, int errlen) {
  const double log_rho_L = log(problem->left.rho);
  const double log_rho_R = log(problem->right.rho);
  const double log_rho_two_rarefactions =
      0.5 * (log_rho_L + log_rho_R) -
      (problem->right.v - problem->left.v) / (2.0 * problem->cs);
  if (log_rho_two_rarefactions < log(DBL_MIN) &&
      log_rho_two_rarefactions < fmin(log_rho_L, log_rho_R))
    return error_into(errbuf, errlen,
                      "riemann: isothermal star density exp(%g) underflows "
                      "(v_R - v_L = %g is too large for cs = %g)",
                      log_rho_two_rarefactions,
                      problem->right.v - problem->left.v, problem->cs);
  return 0;
}

static int isothermal_solve(const struct riemann_problem *problem,
                            struct riemann_solution *solution, char *errbuf,
                            int errlen) {
  gsl_function function;
  double log_rho_star, f_L, f_R;
  const double cs = problem->cs;
  if (isothermal_check_input(problem, errbuf, errlen) ||
      isothermal_check_representable(problem, errbuf, errlen))
    return 1;
  function.function = isothermal_star_function_of_log_rho;
  function.params = (void *)problem;
  if (find_increasing_root(
          &function, log(fmin(problem->left.rho, problem->right.rho)),
          log(fmax(problem->left.rho, problem->right.rho)), &log_rho_star,
          errbuf, errlen))
    return 1;
  f_L = isothermal_velocity_function(log_rho_star, &problem->left, cs);
  f_R = isothermal_velocity_function(log_rho_star, &problem->right, cs);
  solution->rho_star_left = exp(log_rho_star);
  solution->rho_star_right = solution->rho_star_left; /* P continuous */
  solution->P_star = cs * cs * solution->rho_star_left;
  solution->v_star = 0.5 * (problem->left.v + problem->right.v) +
                     0.5 * (f_R - f_L); /* analogue of eq. 4.9 */
  solution->wave_left = solution->rho_star_left > problem->left.rho
                            ? RIEMANN_SHOCK
                            : RIEMANN_RAREFACTION;
  solution->wave_right = solution->rho_star_right > problem->right.rho
                             ? RIEMANN_SHOCK
                             : RIEMANN_RAREFACTION;
  return 0;
}

/* Isothermal shock speed from the mass flux through the shock,
 *   m = rho_K |v_K - S| = rho_star |v_star - S|,
 * which with the momentum jump m^2 (1/rho_K - 1/rho_star) =
 * cs^2 (rho_star - rho_K) gives m = cs sqrt(rho_K rho_star), so
 * S = v_K -/+ cs sqrt(rho_star / rho_K) (left/right). A rarefaction spans
 * head v_K -/+ cs to tail v_star -/+ cs (characteristics dx/dt = v -/+ cs).
 */
static void isothermal_wave_speeds(const struct riemann_solution *solution,
                                   enum side side, double *head,
                                   double *tail) {
  const struct riemann_state *K = initial_state(&solution->problem, side);
  const double cs = solution->problem.cs;
  if (wave_on(solution, side) == RIEMANN_SHOCK) {
    *head = K->v + side * cs * sqrt(star_state(solution, side).rho / K->rho);
    *tail = *head;
    return;
  }
  *head = K->v + side * cs;
  *tail = solution->v_star + side * cs;
}

/* Inside the fan the characteristic through the origin gives
 * xi = v -/+ cs, and the invariant carried across the fan by the other
 * family, v +/- cs ln rho (left/right), fixes rho:
 *   left:  v = xi + cs, rho = rho_L exp(-(v - v_L)/cs)
 *   right: v = xi - cs, rho = rho_R exp(+(v - v_R)/cs). */
static struct riemann_state isothermal_fan_state(
    const struct riemann_state *K, enum side side, double cs, double xi) {
  struct riemann_state fan;
  fan.v = xi - side * cs;
  fan.rho = K->rho * exp(side * (fan.v - K->v) / cs);
  fan.P = cs * cs * fan.rho;
  return fan;
}

/* ------------------------------------------------------------------------ */
/* Sampling, Toro section 4.5                                               */
/* ------------------------------------------------------------------------ */

static void wave_speeds_on(const struct riemann_solution *solution,
                           enum side side, double *head, double *tail) {
  if (solution->problem.isothermal)
    isothermal_wave_speeds(solution, side, head, tail);
  else
    ideal_wave_speeds(solution, side, head, tail);
}

static struct riemann_state fan_state(const struct riemann_solution *solution,
                                      enum side side, double xi) {
  const struct riemann_problem *problem = &solution->problem;
  if (problem->isothermal)
    return isothermal_fan_state(initial_state(problem, side), side,
                                problem->cs, xi);
  return ideal_fan_state(initial_state(problem, side), side, problem->gamma,
                         xi);
}

/* The state at xi = (x - x0)/t on one side of the contact. Distances are
 * measured outward from the contact, side * xi, so the left and right
 * branches of Toro's flow chart (Fig. 4.14) are one code path. A point
 * exactly on a shock or a fan head gets the undisturbed state, as in
 * Toro's sampling. */
static struct riemann_state sample_side(
    const struct riemann_solution *solution, enum side side, double xi) {
  const struct riemann_problem *problem = &solution->problem;
  double head, tail;
  const double outward = side * xi;
  wave_speeds_on(solution, side, &head, &tail);
  if (outward >= side * head)
    return with_equation_of_state(problem, *initial_state(problem, side));
  if (outward <= side * tail)
    return star_state(solution, side);
  return fan_state(solution, side, xi); /* only a rarefaction has a fan */
}

/* ------------------------------------------------------------------------ */
/* Public interface                                                         */
/* ------------------------------------------------------------------------ */

int riemann_solve(const struct riemann_problem *problem,
                  struct riemann_solution *solution, char *errbuf,
                  int errlen) {
  int status;
  error_clear(errbuf, errlen);
  if (problem == NULL || solution == NULL)
    return error_into(errbuf, errlen, "riemann: NULL problem or solution");
  solution->problem = *problem;
  status = problem->isothermal
               ? isothermal_solve(problem, solution, errbuf, errlen)
               : ideal_solve(problem, solution, errbuf, errlen);
  if (status != 0)
    mark_unsolved(solution);
  return status;
}

struct riemann_state riemann_sample(const struct riemann_solution *solution,
                                    double x, double t) {
  const struct riemann_problem *problem = &solution->problem;
  const double dx = x - problem->x0;
  double xi;
  if (t <= 0.0) /* the initial discontinuity; x0 itself counts as left */
    return with_equation_of_state(
        problem, *initial_state(problem, dx <= 0.0 ? LEFT : RIGHT));
  xi = dx / t;
  return sample_side(solution, xi <= solution->v_star ? LEFT : RIGHT, xi);
}

double riemann_internal_energy(const struct riemann_solution *solution,
                               const struct riemann_state *state) {
  if (solution->problem.isothermal)
    return 0.0;
  return state->P / ((solution->problem.gamma - 1.0) * state->rho);
}

struct riemann_wave_speeds riemann_get_wave_speeds(
    const struct riemann_solution *solution) {
  struct riemann_wave_speeds speeds;
  wave_speeds_on(solution, LEFT, &speeds.left_head, &speeds.left_tail);
  wave_speeds_on(solution, RIGHT, &speeds.right_head, &speeds.right_tail);
  speeds.contact = solution->v_star;
  return speeds;
}
