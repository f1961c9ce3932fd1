/* Unit test of the exact Riemann solvers (src/riemann.c).
 *
 * Ideal gas: Toro's tests 1-5 (Toro 2009, Table 4.1 for the data, Table 4.3
 * for the exact star values, printed to 5-6 significant digits), then the
 * Rankine-Hugoniot conditions across every sampled shock and the
 * isentropic invariants through every sampled rarefaction fan.
 * Isothermal gas: the same jump conditions and invariants, two cases with a
 * closed-form star state, and mirror symmetry.
 */
#include "check.h"
#include "sph/riemann.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum side { LEFT = -1, RIGHT = +1 };

static const double DIAPHRAGM = 0.3; /* x0, deliberately not 0 */
static const double TIME = 0.2;      /* sampling time */
static const double CONSERVATION_TOL = 1e-10;
enum { FAN_POINTS = 7 }; /* samples inside each rarefaction fan */

/* ------------------------------------------------------------------------ */
/* Set-up helpers                                                           */
/* ------------------------------------------------------------------------ */

static struct riemann_state state(double rho, double v, double P) {
  struct riemann_state s;
  s.rho = rho;
  s.v = v;
  s.P = P;
  return s;
}

static struct riemann_problem ideal_problem(struct riemann_state left,
                                            struct riemann_state right,
                                            double gamma) {
  struct riemann_problem problem;
  memset(&problem, 0, sizeof problem);
  problem.left = left;
  problem.right = right;
  problem.gamma = gamma;
  problem.isothermal = 0;
  problem.x0 = DIAPHRAGM;
  return problem;
}

/* P is deliberately set inconsistently: the solver must use cs^2 rho. */
static struct riemann_problem isothermal_problem(double rho_L, double v_L,
                                                 double rho_R, double v_R,
                                                 double cs) {
  struct riemann_problem problem;
  memset(&problem, 0, sizeof problem);
  problem.left = state(rho_L, v_L, -1.0);
  problem.right = state(rho_R, v_R, -1.0);
  problem.cs = cs;
  problem.isothermal = 1;
  problem.x0 = DIAPHRAGM;
  return problem;
}

static int solve(struct check_tally *tally, const char *label,
                 const struct riemann_problem *problem,
                 struct riemann_solution *solution) {
  char errbuf[256];
  char text[160];
  const int status = riemann_solve(problem, solution, errbuf,
                                   (int)sizeof errbuf);
  if (status != 0)
    printf("     riemann_solve: %s\n", errbuf);
  snprintf(text, sizeof text, "%s: riemann_solve succeeds", label);
  return check_true(tally, text, status == 0);
}

/* The exact state at similarity coordinate xi = (x - x0)/t. */
static struct riemann_state sample_at(const struct riemann_solution *solution,
                                      double xi) {
  return riemann_sample(solution, solution->problem.x0 + xi * TIME, TIME);
}

/* A small offset in xi, to sample just beside a discontinuity. */
static double beside(double speed) { return 1e-8 * (1.0 + fabs(speed)); }

static const struct riemann_state *initial(
    const struct riemann_solution *solution, enum side side) {
  return side == LEFT ? &solution->problem.left : &solution->problem.right;
}

static double star_density(const struct riemann_solution *solution,
                           enum side side) {
  return side == LEFT ? solution->rho_star_left : solution->rho_star_right;
}

static void wave_edges(const struct riemann_solution *solution,
                       enum side side, double *head, double *tail) {
  const struct riemann_wave_speeds speeds = riemann_get_wave_speeds(solution);
  *head = side == LEFT ? speeds.left_head : speeds.right_head;
  *tail = side == LEFT ? speeds.left_tail : speeds.right_tail;
}

static const char *side_name(enum side side) {
  return side == LEFT ? "left" : "right";
}

/* Relative comparison scaled by the larger magnitude. */
static int check_same(struct check_tally *tally, const char *label,
                      double got, double want, double tol) {
  const double scale = fmax(fabs(got), fabs(want));
  return check_close(tally, label, got, want, tol * (scale > 0 ? scale : 1));
}

/* A published value printed with `decimals` digits after the point: the
 * exact value must round to it, i.e. lie within half a unit of the last
 * printed digit. */
static int check_published(struct check_tally *tally, const char *label,
                           double got, double printed, int decimals) {
  return check_close(tally, label, got, printed,
                     0.5 * pow(10.0, -decimals) * (1.0 + 1e-9));
}

static void check_state_equal(struct check_tally *tally, const char *label,
                              struct riemann_state got,
                              struct riemann_state want, double tol) {
  char text[160];
  snprintf(text, sizeof text, "%s rho", label);
  check_same(tally, text, got.rho, want.rho, tol);
  snprintf(text, sizeof text, "%s v", label);
  check_close(tally, text, got.v, want.v, tol * (1.0 + fabs(want.v)));
  snprintf(text, sizeof text, "%s P", label);
  check_same(tally, text, got.P, want.P, tol);
}

static struct riemann_state star_state(const struct riemann_solution *solution,
                                       enum side side) {
  return state(star_density(solution, side), solution->v_star,
               solution->P_star);
}

/* The undisturbed state of a side, with P = cs^2 rho if isothermal. */
static struct riemann_state undisturbed(
    const struct riemann_solution *solution, enum side side) {
  struct riemann_state s = *initial(solution, side);
  if (solution->problem.isothermal)
    s.P = solution->problem.cs * solution->problem.cs * s.rho;
  return s;
}

/* ------------------------------------------------------------------------ */
/* Generic checks of the sampled wave structure                             */
/* ------------------------------------------------------------------------ */

/* Fluxes of mass, momentum and energy in the frame of a discontinuity
 * moving at speed S. For the isothermal gas the energy flux is not
 * conserved (energy is not an equation of the system) and is skipped. */
struct fluxes {
  double mass, momentum, energy;
};

static struct fluxes fluxes_in_frame(const struct riemann_solution *solution,
                                     struct riemann_state s, double S) {
  struct fluxes f;
  const double w = s.v - S;
  f.mass = s.rho * w;
  f.momentum = s.rho * w * w + s.P;
  f.energy = solution->problem.isothermal
                 ? 0.0
                 : w * (0.5 * s.rho * w * w +
                        s.P * solution->problem.gamma /
                            (solution->problem.gamma - 1.0));
  return f;
}

/* Rankine-Hugoniot across the shock on `side`, using the states sampled
 * just inside (star side) and just outside (undisturbed side) of it. */
static void check_shock(struct check_tally *tally, const char *label,
                        const struct riemann_solution *solution,
                        enum side side) {
  char text[200];
  double S, tail;
  struct riemann_state outside, inside;
  struct fluxes f_out, f_in;
  wave_edges(solution, side, &S, &tail);
  snprintf(text, sizeof text, "%s: %s shock head == tail", label,
           side_name(side));
  check_true(tally, text, S == tail);
  outside = sample_at(solution, S + side * beside(S));
  inside = sample_at(solution, S - side * beside(S));
  snprintf(text, sizeof text, "%s: %s pre-shock sample ==", label,
           side_name(side));
  check_state_equal(tally, text, outside, undisturbed(solution, side), 0.0);
  snprintf(text, sizeof text, "%s: %s post-shock sample == star", label,
           side_name(side));
  check_state_equal(tally, text, inside, star_state(solution, side), 0.0);
  snprintf(text, sizeof text, "%s: %s shock is compressive", label,
           side_name(side));
  check_true(tally, text, inside.rho > outside.rho && inside.P > outside.P);

  f_out = fluxes_in_frame(solution, outside, S);
  f_in = fluxes_in_frame(solution, inside, S);
  snprintf(text, sizeof text, "%s: %s shock mass flux", label,
           side_name(side));
  check_same(tally, text, f_in.mass, f_out.mass, CONSERVATION_TOL);
  snprintf(text, sizeof text, "%s: %s shock momentum flux", label,
           side_name(side));
  check_same(tally, text, f_in.momentum, f_out.momentum, CONSERVATION_TOL);
  if (!solution->problem.isothermal) {
    snprintf(text, sizeof text, "%s: %s shock energy flux", label,
             side_name(side));
    check_same(tally, text, f_in.energy, f_out.energy, CONSERVATION_TOL);
  }
}

/* Quantities constant through a rarefaction on `side` (sign s = side):
 *   ideal gas:  entropy P/rho^gamma and J = v - s 2c/(gamma - 1)
 *               (v + 2c/(gamma-1) through a left fan);
 *   isothermal: J = v - s cs ln rho (v + cs ln rho through a left fan);
 * and the characteristic through the origin, v + s c = xi. */
static double sound_speed(const struct riemann_solution *solution,
                          struct riemann_state s) {
  if (solution->problem.isothermal)
    return solution->problem.cs;
  return sqrt(solution->problem.gamma * s.P / s.rho);
}

static double riemann_invariant(const struct riemann_solution *solution,
                                enum side side, struct riemann_state s) {
  if (solution->problem.isothermal)
    return s.v - side * solution->problem.cs * log(s.rho);
  return s.v - side * 2.0 * sound_speed(solution, s) /
                   (solution->problem.gamma - 1.0);
}

static double entropy(const struct riemann_solution *solution,
                      struct riemann_state s) {
  if (solution->problem.isothermal)
    return s.P / s.rho; /* = cs^2: checks P = cs^2 rho */
  return s.P / pow(s.rho, solution->problem.gamma);
}

static void check_fan_point(struct check_tally *tally, const char *label,
                            const struct riemann_solution *solution,
                            enum side side, double xi) {
  char text[200];
  const struct riemann_state K = undisturbed(solution, side);
  const struct riemann_state s = sample_at(solution, xi);
  const double J_K = riemann_invariant(solution, side, K);
  const double scale = fabs(K.v) + sound_speed(solution, K);
  snprintf(text, sizeof text, "%s: %s fan xi=% .4f invariant", label,
           side_name(side), xi);
  check_close(tally, text, riemann_invariant(solution, side, s), J_K,
              1e-12 * scale);
  snprintf(text, sizeof text, "%s: %s fan xi=% .4f entropy", label,
           side_name(side), xi);
  check_same(tally, text, entropy(solution, s), entropy(solution, K), 1e-12);
  snprintf(text, sizeof text, "%s: %s fan xi=% .4f v+s*c = xi", label,
           side_name(side), xi);
  check_close(tally, text, s.v + side * sound_speed(solution, s), xi,
              1e-12 * scale);
  snprintf(text, sizeof text, "%s: %s fan xi=% .4f rho between star and K",
           label, side_name(side), xi);
  check_true(tally, text,
             (s.rho - K.rho) * (s.rho - star_density(solution, side)) < 0.0);
}

static void check_rarefaction(struct check_tally *tally, const char *label,
                              const struct riemann_solution *solution,
                              enum side side) {
  char text[200];
  double head, tail;
  int k;
  const struct riemann_state K = undisturbed(solution, side);
  const struct riemann_state star = star_state(solution, side);
  wave_edges(solution, side, &head, &tail);
  snprintf(text, sizeof text, "%s: %s fan head outside tail", label,
           side_name(side));
  check_true(tally, text, side * head > side * tail);
  for (k = 1; k <= FAN_POINTS; ++k)
    check_fan_point(tally, label, solution, side,
                    head + (tail - head) * k / (FAN_POINTS + 1.0));

  /* The star state ends the fan: it carries the same invariants. The
   * invariant holds only if v_star is the root, so this tests the solver. */
  snprintf(text, sizeof text, "%s: %s star state invariant", label,
           side_name(side));
  check_close(tally, text, riemann_invariant(solution, side, star),
              riemann_invariant(solution, side, K),
              CONSERVATION_TOL * (fabs(K.v) + sound_speed(solution, K)));
  snprintf(text, sizeof text, "%s: %s star state entropy", label,
           side_name(side));
  check_same(tally, text, entropy(solution, star), entropy(solution, K),
             1e-12);
  snprintf(text, sizeof text, "%s: %s star tail v+s*c", label,
           side_name(side));
  check_close(tally, text, star.v + side * sound_speed(solution, star), tail,
              1e-12 * (fabs(K.v) + sound_speed(solution, K)));

  /* The fan joins the undisturbed and the star states continuously. */
  snprintf(text, sizeof text, "%s: %s fan at head ~ undisturbed", label,
           side_name(side));
  check_state_equal(tally, text,
                    sample_at(solution, head - side * beside(head)), K, 1e-6);
  snprintf(text, sizeof text, "%s: %s fan at tail ~ star", label,
           side_name(side));
  check_state_equal(tally, text,
                    sample_at(solution, tail + side * beside(tail)), star,
                    1e-6);
  snprintf(text, sizeof text, "%s: %s beyond head == undisturbed", label,
           side_name(side));
  check_state_equal(tally, text,
                    sample_at(solution, head + side * beside(head)), K, 0.0);
  snprintf(text, sizeof text, "%s: %s inside tail == star", label,
           side_name(side));
  check_state_equal(tally, text,
                    sample_at(solution, tail - side * beside(tail)), star,
                    0.0);
}

static void check_contact(struct check_tally *tally, const char *label,
                          const struct riemann_solution *solution) {
  char text[200];
  const double c = solution->v_star;
  const struct riemann_state l = sample_at(solution, c - beside(c));
  const struct riemann_state r = sample_at(solution, c + beside(c));
  snprintf(text, sizeof text, "%s: contact left side", label);
  check_state_equal(tally, text, l, star_state(solution, LEFT), 0.0);
  snprintf(text, sizeof text, "%s: contact right side", label);
  check_state_equal(tally, text, r, star_state(solution, RIGHT), 0.0);
}

static void check_far_field_and_t0(struct check_tally *tally,
                                   const char *label,
                                   const struct riemann_solution *solution) {
  char text[200];
  const double x0 = solution->problem.x0;
  snprintf(text, sizeof text, "%s: far left", label);
  check_state_equal(tally, text, sample_at(solution, -1e3),
                    undisturbed(solution, LEFT), 0.0);
  snprintf(text, sizeof text, "%s: far right", label);
  check_state_equal(tally, text, sample_at(solution, 1e3),
                    undisturbed(solution, RIGHT), 0.0);
  snprintf(text, sizeof text, "%s: t=0 left of x0", label);
  check_state_equal(tally, text, riemann_sample(solution, x0 - 1e-3, 0.0),
                    undisturbed(solution, LEFT), 0.0);
  snprintf(text, sizeof text, "%s: t=0 right of x0", label);
  check_state_equal(tally, text, riemann_sample(solution, x0 + 1e-3, 0.0),
                    undisturbed(solution, RIGHT), 0.0);
  snprintf(text, sizeof text, "%s: t<0 right of x0", label);
  check_state_equal(tally, text, riemann_sample(solution, x0 + 1e-3, -1.0),
                    undisturbed(solution, RIGHT), 0.0);
}

static void check_wave_structure(struct check_tally *tally, const char *label,
                                 const struct riemann_solution *solution) {
  if (solution->wave_left == RIEMANN_SHOCK)
    check_shock(tally, label, solution, LEFT);
  else
    check_rarefaction(tally, label, solution, LEFT);
  check_contact(tally, label, solution);
  if (solution->wave_right == RIEMANN_SHOCK)
    check_shock(tally, label, solution, RIGHT);
  else
    check_rarefaction(tally, label, solution, RIGHT);
  check_far_field_and_t0(tally, label, solution);
}

/* For a mirror-symmetric problem: rho, P even and v odd about x0. */
static void check_mirror_symmetry(struct check_tally *tally,
                                  const char *label,
                                  const struct riemann_solution *solution,
                                  double xi_max) {
  char text[200];
  int k;
  check_close(tally, "  v_star of a symmetric problem", solution->v_star, 0.0,
              1e-14);
  for (k = 0; k < 9; ++k) {
    const double xi = xi_max * (0.0137 + 0.1111 * k);
    const struct riemann_state l = sample_at(solution, -xi);
    const struct riemann_state r = sample_at(solution, xi);
    snprintf(text, sizeof text, "%s: mirror xi=%.4f rho", label, xi);
    check_same(tally, text, l.rho, r.rho, 1e-13);
    snprintf(text, sizeof text, "%s: mirror xi=%.4f v", label, xi);
    check_close(tally, text, l.v, -r.v, 1e-13 * (1.0 + fabs(r.v)));
    snprintf(text, sizeof text, "%s: mirror xi=%.4f P", label, xi);
    check_same(tally, text, l.P, r.P, 1e-13);
  }
}

/* ------------------------------------------------------------------------ */
/* Ideal gas                                                                */
/* ------------------------------------------------------------------------ */

struct star_values {
  double P, v, rho_left, rho_right;
};

struct toro_test {
  const char *name;
  struct riemann_state left, right;
  enum riemann_wave wave_left, wave_right;
  /* Toro Table 4.3 as printed, and the decimals printed for each value */
  struct star_values table;
  int P_decimals, v_decimals, rho_left_decimals, rho_right_decimals;
  /* Relative error of the printed value itself, beyond its rounding (0:
   * the printed digits are exact). */
  double table_rel_error;
  /* Reference: eqs. 4.5-4.9, 4.50-4.60 evaluated with 50-digit mpmath and
   * bisection, independently of this code, from the same decimal data. */
  struct star_values reference;
};

static void check_table_value(struct check_tally *tally, const char *name,
                              const char *quantity, double got,
                              double printed, int decimals,
                              double table_rel_error) {
  char text[160];
  snprintf(text, sizeof text, "%s: %s vs Toro Table 4.3", name, quantity);
  if (table_rel_error > 0.0)
    check_rel(tally, text, got, printed, table_rel_error);
  else
    check_published(tally, text, got, printed, decimals);
}

static void check_reference_value(struct check_tally *tally,
                                  const char *name, const char *quantity,
                                  double got, double reference) {
  char text[160];
  snprintf(text, sizeof text, "%s: %s vs 50-digit reference", name,
           quantity);
  check_close(tally, text, got, reference, 1e-12 * fabs(reference) + 1e-15);
}

static void run_toro_test(struct check_tally *tally,
                          const struct toro_test *test) {
  char text[160];
  struct riemann_solution solution;
  const struct riemann_problem problem =
      ideal_problem(test->left, test->right, 1.4);
  printf("--- %s\n", test->name);
  if (!solve(tally, test->name, &problem, &solution))
    return;
  check_table_value(tally, test->name, "p*", solution.P_star, test->table.P,
                    test->P_decimals, test->table_rel_error);
  check_table_value(tally, test->name, "u*", solution.v_star, test->table.v,
                    test->v_decimals, test->table_rel_error);
  check_table_value(tally, test->name, "rho*L", solution.rho_star_left,
                    test->table.rho_left, test->rho_left_decimals,
                    test->table_rel_error);
  check_table_value(tally, test->name, "rho*R", solution.rho_star_right,
                    test->table.rho_right, test->rho_right_decimals,
                    test->table_rel_error);
  check_reference_value(tally, test->name, "p*", solution.P_star,
                        test->reference.P);
  check_reference_value(tally, test->name, "u*", solution.v_star,
                        test->reference.v);
  check_reference_value(tally, test->name, "rho*L", solution.rho_star_left,
                        test->reference.rho_left);
  check_reference_value(tally, test->name, "rho*R", solution.rho_star_right,
                        test->reference.rho_right);
  snprintf(text, sizeof text, "%s: wave types", test->name);
  check_true(tally, text,
             solution.wave_left == test->wave_left &&
                 solution.wave_right == test->wave_right);
  check_wave_structure(tally, test->name, &solution);
}

static void test_toro_table(struct check_tally *tally) {
  /* Data: Toro Table 4.1; star values: Toro Table 4.3 (gamma = 1.4).
   * Test 5 starts from the rounded star states of tests 3 and 4; its
   * printed p* = 1691.64 and u* = 8.68975 are 4e-6 and 3e-6 (relative)
   * below the exact solution of those data (1691.64696, 8.68977), as
   * independent solvers also find, so it is held to 5e-6 relative. */
  static const struct toro_test tests[] = {
      {"Toro test 1 (Sod)", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1},
       RIEMANN_RAREFACTION, RIEMANN_SHOCK,
       {0.30313, 0.92745, 0.42632, 0.26557}, 5, 5, 5, 5, 0.0,
       {0.30313017805064682, 0.92745262004894995, 0.42631942817849519,
        0.26557371170530706}},
      {"Toro test 2 (123)", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4},
       RIEMANN_RAREFACTION, RIEMANN_RAREFACTION,
       {0.00189, 0.00000, 0.02185, 0.02185}, 5, 5, 5, 5, 0.0,
       {0.001893873420054763, 0.0, 0.021852118206812831,
        0.021852118206812831}},
      {"Toro test 3", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01},
       RIEMANN_RAREFACTION, RIEMANN_SHOCK,
       {460.894, 19.5975, 0.57506, 5.99924}, 3, 4, 5, 5, 0.0,
       {460.89378749138354, 19.597451388723052, 0.57506229847655549,
        5.999240704796234}},
      {"Toro test 4", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0},
       RIEMANN_SHOCK, RIEMANN_RAREFACTION,
       {46.0950, -6.19633, 5.99242, 0.57511}, 4, 5, 5, 5, 0.0,
       {46.095044248867966, -6.1963282497870359, 5.9924168635152249,
        0.5751127897824123}},
      {"Toro test 5", {5.99924, 19.5975, 460.894},
       {5.99242, -6.19633, 46.0950}, RIEMANN_SHOCK, RIEMANN_SHOCK,
       {1691.64, 8.68975, 14.2823, 31.0426}, 2, 5, 4, 4, 5e-6,
       {1691.6469553991261, 8.6897744116323806, 14.282349951978402,
        31.042601641619876}},
  };
  size_t i;
  for (i = 0; i < sizeof tests / sizeof tests[0]; ++i)
    run_toro_test(tally, &tests[i]);
}

static void test_ideal_symmetry(struct check_tally *tally) {
  struct riemann_solution solution;
  const struct riemann_problem rarefactions =
      ideal_problem(state(1.0, -2.0, 0.4), state(1.0, 2.0, 0.4), 1.4);
  const struct riemann_problem shocks =
      ideal_problem(state(1.0, 3.0, 0.4), state(1.0, -3.0, 0.4), 5.0 / 3.0);
  printf("--- ideal gas mirror symmetry\n");
  if (solve(tally, "ideal 123 symmetric", &rarefactions, &solution))
    check_mirror_symmetry(tally, "ideal 123", &solution, 4.0);
  if (solve(tally, "ideal colliding gamma=5/3", &shocks, &solution)) {
    check_mirror_symmetry(tally, "ideal colliding", &solution, 4.0);
    check_wave_structure(tally, "ideal colliding", &solution);
  }
}

/* A uniform state has no waves: the solution is the state everywhere. */
static void check_uniform(struct check_tally *tally, const char *label,
                          const struct riemann_problem *problem) {
  char text[160];
  struct riemann_solution solution;
  int k;
  if (!solve(tally, label, problem, &solution))
    return;
  snprintf(text, sizeof text, "%s: P* = P", label);
  check_same(tally, text, solution.P_star, undisturbed(&solution, LEFT).P,
             1e-14);
  snprintf(text, sizeof text, "%s: v* = v", label);
  check_close(tally, text, solution.v_star, problem->left.v, 1e-14);
  for (k = -3; k <= 3; ++k) {
    snprintf(text, sizeof text, "%s: sample xi=%d", label, k);
    check_state_equal(tally, text, sample_at(&solution, 0.7 * k),
                      undisturbed(&solution, LEFT), 1e-14);
  }
}

static void test_uniform_states(struct check_tally *tally) {
  const struct riemann_problem ideal =
      ideal_problem(state(0.7, 0.4, 2.5), state(0.7, 0.4, 2.5), 1.4);
  const struct riemann_problem iso =
      isothermal_problem(0.7, -0.4, 0.7, -0.4, 1.0);
  printf("--- uniform states\n");
  check_uniform(tally, "ideal uniform", &ideal);
  check_uniform(tally, "isothermal uniform", &iso);
}

static void test_internal_energy(struct check_tally *tally) {
  struct riemann_solution solution;
  struct riemann_state s;
  const struct riemann_problem sod =
      ideal_problem(state(1.0, 0.0, 1.0), state(0.125, 0.0, 0.1), 1.4);
  const struct riemann_problem iso = isothermal_problem(1.0, 0.0, 0.1, 0.0,
                                                        1.0);
  printf("--- internal energy\n");
  if (solve(tally, "Sod", &sod, &solution)) {
    s = sample_at(&solution, -10.0);
    check_close(tally, "u of Sod left state = 1/(0.4*1)",
                riemann_internal_energy(&solution, &s), 2.5, 1e-15);
    s = sample_at(&solution, 10.0);
    check_close(tally, "u of Sod right state = 0.1/(0.4*0.125)",
                riemann_internal_energy(&solution, &s), 2.0, 1e-15);
  }
  if (solve(tally, "isothermal", &iso, &solution)) {
    s = sample_at(&solution, 0.1);
    check_close(tally, "u of isothermal state = 0",
                riemann_internal_energy(&solution, &s), 0.0, 0.0);
  }
}

static void test_failures(struct check_tally *tally) {
  char errbuf[256];
  struct riemann_solution solution;
  int status;
  /* v_R - v_L = 20 > 2 (c_L + c_R)/(gamma - 1) = 7.48: vacuum (eq 4.40) */
  const struct riemann_problem vacuum =
      ideal_problem(state(1.0, -10.0, 0.4), state(1.0, 10.0, 0.4), 1.4);
  struct riemann_problem bad =
      ideal_problem(state(-1.0, 0.0, 1.0), state(1.0, 0.0, 1.0), 1.4);
  printf("--- failures\n");
  errbuf[0] = '\0';
  status = riemann_solve(&vacuum, &solution, errbuf, (int)sizeof errbuf);
  printf("     message: %s\n", errbuf);
  check_true(tally, "vacuum generation returns non-zero", status != 0);
  check_true(tally, "vacuum generation leaves a message", errbuf[0] != '\0');
  check_true(tally, "vacuum: star values are NaN", isnan(solution.P_star));
  status = riemann_solve(&vacuum, &solution, NULL, 0);
  check_true(tally, "vacuum with no errbuf returns non-zero", status != 0);

  status = riemann_solve(&bad, &solution, errbuf, (int)sizeof errbuf);
  printf("     message: %s\n", errbuf);
  check_true(tally, "negative density returns non-zero", status != 0);
  bad = ideal_problem(state(1.0, 0.0, 1.0), state(1.0, 0.0, 1.0), 1.0);
  status = riemann_solve(&bad, &solution, errbuf, (int)sizeof errbuf);
  printf("     message: %s\n", errbuf);
  check_true(tally, "gamma = 1 returns non-zero", status != 0);
  bad = isothermal_problem(1.0, 0.0, 1.0, 0.0, 0.0);
  status = riemann_solve(&bad, &solution, errbuf, (int)sizeof errbuf);
  printf("     message: %s\n", errbuf);
  check_true(tally, "isothermal cs = 0 returns non-zero", status != 0);
  /* No vacuum for the isothermal gas, but rho* = exp(-10^4) underflows. */
  bad = isothermal_problem(1.0, -100.0, 1.0, 100.0, 0.01);
  status = riemann_solve(&bad, &solution, errbuf, (int)sizeof errbuf);
  printf("     message: %s\n", errbuf);
  check_true(tally, "isothermal rho* below DBL_MIN returns non-zero",
             status != 0);
}

/* ------------------------------------------------------------------------ */
/* Isothermal gas                                                           */
/* ------------------------------------------------------------------------ */

static void test_isothermal_shock_tube(struct check_tally *tally) {
  struct riemann_solution solution;
  const struct riemann_problem problem =
      isothermal_problem(1.0, 0.0, 0.1, 0.0, 1.0);
  printf("--- isothermal rho 1 | 0.1, cs = 1\n");
  if (!solve(tally, "iso 1|0.1", &problem, &solution))
    return;
  check_true(tally, "iso 1|0.1: left rarefaction, right shock",
             solution.wave_left == RIEMANN_RAREFACTION &&
                 solution.wave_right == RIEMANN_SHOCK);
  check_true(tally, "iso 1|0.1: rho*L == rho*R",
             solution.rho_star_left == solution.rho_star_right);
  check_same(tally, "iso 1|0.1: P* = cs^2 rho*", solution.P_star,
             solution.rho_star_left, 1e-15);
  /* Reference: ln(rho*) + (rho* - 0.1)/sqrt(0.1 rho*) = 0 (left fan, right
   * shock, v* = -ln rho*) bisected with 50-digit mpmath. */
  check_same(tally, "iso 1|0.1: rho* vs 50-digit reference",
             solution.rho_star_left, 0.30692843993843774, 1e-12);
  check_close(tally, "iso 1|0.1: v* vs 50-digit reference", solution.v_star,
              1.1811406532287925, 1e-12);
  check_wave_structure(tally, "iso 1|0.1", &solution);
}

static void test_isothermal_two_shocks(struct check_tally *tally) {
  struct riemann_solution solution;
  const struct riemann_problem problem =
      isothermal_problem(1.0, 2.0, 1.0, -2.0, 1.0);
  printf("--- isothermal colliding flows v = +2 | -2\n");
  if (!solve(tally, "iso collide", &problem, &solution))
    return;
  check_true(tally, "iso collide: two shocks",
             solution.wave_left == RIEMANN_SHOCK &&
                 solution.wave_right == RIEMANN_SHOCK);
  /* v* = 0: 2 = cs (rho* - 1)/sqrt(rho*), sqrt(rho*) = 1 + sqrt(2). */
  check_same(tally, "iso collide: rho* = (1+sqrt2)^2",
             solution.rho_star_left, 3.0 + 2.0 * sqrt(2.0), 1e-13);
  check_wave_structure(tally, "iso collide", &solution);
  check_mirror_symmetry(tally, "iso collide", &solution, 4.0);
}

static void test_isothermal_two_rarefactions(struct check_tally *tally) {
  struct riemann_solution solution;
  const struct riemann_problem problem =
      isothermal_problem(1.0, -0.5, 1.0, 0.5, 1.0);
  const struct riemann_problem strong =
      isothermal_problem(1.0, -10.0, 1.0, 10.0, 1.0);
  printf("--- isothermal receding flows v = -0.5 | +0.5\n");
  if (solve(tally, "iso recede", &problem, &solution)) {
    check_true(tally, "iso recede: two rarefactions",
               solution.wave_left == RIEMANN_RAREFACTION &&
                   solution.wave_right == RIEMANN_RAREFACTION);
    /* v_star = 0 = v_L - cs ln(rho_star / rho_L): rho_star = exp(-1/2). */
    check_same(tally, "iso recede: rho* = exp(-1/2)", solution.rho_star_left,
               exp(-0.5), 1e-13);
    check_wave_structure(tally, "iso recede", &solution);
    check_mirror_symmetry(tally, "iso recede", &solution, 2.0);
  }
  printf("--- isothermal strongly receding flows v = -10 | +10\n");
  if (solve(tally, "iso no vacuum", &strong, &solution)) {
    check_same(tally, "iso no vacuum: rho* = exp(-10)",
               solution.rho_star_left, exp(-10.0), 1e-13);
    check_wave_structure(tally, "iso no vacuum", &solution);
  }
}

static void test_isothermal_asymmetric(struct check_tally *tally) {
  struct riemann_solution solution;
  const struct riemann_problem shock_and_fan =
      isothermal_problem(0.25, 1.5, 2.0, 0.3, 0.7);
  const struct riemann_problem fan_and_shock =
      isothermal_problem(3.0, -0.2, 0.5, -1.0, 1.3);
  printf("--- isothermal asymmetric cases\n");
  if (solve(tally, "iso asym A", &shock_and_fan, &solution))
    check_wave_structure(tally, "iso asym A", &solution);
  if (solve(tally, "iso asym B", &fan_and_shock, &solution))
    check_wave_structure(tally, "iso asym B", &solution);
}

int main(void) {
  struct check_tally tally = {0, 0};
  test_toro_table(&tally);
  test_ideal_symmetry(&tally);
  test_uniform_states(&tally);
  test_internal_energy(&tally);
  test_failures(&tally);
  test_isothermal_shock_tube(&tally);
  test_isothermal_two_shocks(&tally);
  test_isothermal_two_rarefactions(&tally);
  test_isothermal_asymmetric(&tally);
  return check_summary(&tally, "test_riemann");
}
