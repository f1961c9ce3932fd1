/* The exact planar Sedov-Taylor blast wave (geometry j = 1, uniform
 * ambient density omega = 0, cold ideal gas of index gamma).
 *
 * References: L. I. Sedov, "Similarity and Dimensional Methods in
 * Mechanics" (1959), the strong point explosion; J. R. Kamm, "Evaluation
 * of the Sedov-von Neumann-Taylor blast wave solution", LA-UR-00-6055
 * (2000), sect. 2.2 (closed form) and 2.3 (energy integral), called K00
 * below; Kamm & Timmes, LA-UR-07-2849 (2007), KT07.
 *
 * 1. Similarity. With xi = r/r_s(t), r_s ~ t^(2/3) and D = dr_s/dt =
 *    (2/3) r_s/t, the flow is rho = rho0 G(xi), v = D U(xi),
 *    P = rho0 D^2 Pi(xi), and the planar Euler equations become
 *      (U - xi) G' + G U' = 0                      (mass)
 *      (U - xi) U' + Pi'/G = U/2                   (momentum)
 *      (U - xi) (ln Pi - gamma ln G)' = 1          (entropy),
 *    integrated inward from the strong-shock (Rankine-Hugoniot) state
 *      G(1) = (gamma+1)/(gamma-1), U(1) = Pi(1) = 2/(gamma+1).
 *    tests/unit/test_sedov.c checks the profile below against these.
 * 2. Closed form (Sedov's integrals; K00 sect. 2.2 at j = 1,
 *    omega = 0). The parameter is V = v t / r, from V0 = 2/(3 gamma) at
 *    the centre to V2 = 4/(3 (gamma+1)) at the shock; we use instead
 *    q = (V2 - V)/(V2 - V0), 0 at the shock and 1 at the centre, in which
 *    K00's four linear factors of V read (each 1 at the shock)
 *      x1 = 1 - (gamma-1) q/(2 gamma),  x2 = 1 - q,
 *      x3 = 1 + (gamma-1) q/gamma,      x4 = 1 + q/gamma,
 *    and give lambda = r/r_s and the profiles normalised by their
 *    post-shock values (rho_2, v_2, P_2: see 3.):
 *      lambda = x1^-a0 x2^-a2 x3^-a1,   f = v/v_2   = x1 lambda,
 *      g = rho/rho_2 = x2^a3 x3^a4 x4^a5,
 *      h = P/P_2     = x1^a0 x3^(a4 - 2 a1) x4^(1 + a5),
 *    with the exponents of set_exponents below. At the centre x2 -> 0:
 *    lambda, f and g -> 0 while h stays finite. So the code's parameter is
 *    u = ln x2 in (-inf, 0], q = -expm1(u), and every factor is kept as a
 *    logarithm (log1p): nothing under- or overflows, and the shock (u = 0)
 *    is exact.
 * 3. Energy (K00 sect. 2.3). With the strong-shock values
 *    rho_2 = rho0 (gamma+1)/(gamma-1), v_2 = 2D/(gamma+1),
 *    P_2 = 2 rho0 D^2/(gamma+1), the energy density is
 *    2 rho0 D^2 (g f^2 + h)/(gamma^2-1), and both sides together give
 *      E = alpha rho0 r_s^3/t^2,
 *      alpha = 16/(9 (gamma^2-1)) integral_0^1 (g f^2 + h) dlambda,
 *    computed with GSL's QAGIL in u (dlambda = lambda (dln lambda/du) du).
 * 4. Sampling: lambda = r/r_s is increasing in u, so ln lambda(u) = target
 *    is bracketed and solved by GSL's Brent solver.
 */
#include "sph/sedov.h"

#include "sph/error.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>

enum {
  QUADRATURE_INTERVALS = 1000, /* GSL workspace size */
  INVERSION_MAX_ITERATIONS = 200,
  BRACKET_MAX_STEPS = 60
};
static const double QUADRATURE_TOLERANCE = 1e-12; /* relative */
static const double INVERSION_TOLERANCE = 4.0 * DBL_EPSILON; /* in u */
/* Near gamma = 2, x3 and x4 become proportional and a4, a5 blow up like
 * 1/(2 - gamma) (KT07's special case omega = j (2 - gamma)): rounding in
 * g and h grows like DBL_EPSILON/|2 - gamma|. Excluded, that stays below
 * ~1e-12, which the quadrature's tolerance needs. */
static const double GAMMA_TWO_EXCLUDED = 1e-4;

/* ------------------------------------------------------------------------ */
/* The parametric solution at u = ln x2                                     */
/* ------------------------------------------------------------------------ */

struct sedov_point {
  double log_lambda;   /* ln(r/r_s) */
  double dlog_lambda;  /* d ln lambda / du, > 0 */
  double f, g, h;      /* v/v_2, rho/rho_2, P/P_2 */
};

static struct sedov_point sedov_point_at(const struct sedov *s, double u) {
  struct sedov_point p;
  const double gamma = s->gamma;
  const double x2 = exp(u); /* underflows harmlessly to 0 at the centre */
  const double q = -expm1(u);
  const double x1 = 1.0 - (gamma - 1.0) * q / (2.0 * gamma);
  const double x3 = 1.0 + (gamma - 1.0) * q / gamma;
  const double log_x1 = log1p(-(gamma - 1.0) * q / (2.0 * gamma));
  const double log_x3 = log1p((gamma - 1.0) * q / gamma);
  const double log_x4 = log1p(q / gamma);
  p.log_lambda = -s->a0 * log_x1 - s->a2 * u - s->a1 * log_x3;
  /* dq/du = -x2 */
  p.dlog_lambda = -s->a2 + x2 * (gamma - 1.0) / gamma *
                               (s->a1 / x3 - 0.5 * s->a0 / x1);
  p.f = exp(log_x1 + p.log_lambda);
  p.g = exp(s->a3 * u + s->a4 * log_x3 + s->a5 * log_x4);
  p.h = exp(s->a0 * log_x1 + (s->a4 - 2.0 * s->a1) * log_x3 +
            (1.0 + s->a5) * log_x4);
  return p;
}

/* The exponents alpha_0..alpha_5 of K00 sect. 2.2 at j = 1, omega = 0,
 * and the limits at the centre (q = 1). */
static void set_exponents(struct sedov *s) {
  const double gamma = s->gamma;
  const double log_x1_centre = log((gamma + 1.0) / (2.0 * gamma));
  const double log_x3_centre = log((2.0 * gamma - 1.0) / gamma);
  const double log_x4_centre = log((gamma + 1.0) / gamma);
  s->a0 = 2.0 / 3.0;
  s->a2 = -(gamma - 1.0) / (2.0 * gamma - 1.0);
  s->a1 = 3.0 * gamma / (gamma + 1.0) *
          (2.0 * (2.0 - gamma) / (9.0 * gamma) - s->a2);
  s->a3 = 1.0 / (2.0 * gamma - 1.0);
  s->a4 = 3.0 * s->a1 / (2.0 - gamma);
  s->a5 = -2.0 / (2.0 - gamma);
  /* As x2 -> 0, ln lambda = log_lambda_centre - a2 u + O(x2). */
  s->log_lambda_centre = -s->a0 * log_x1_centre - s->a1 * log_x3_centre;
  s->log_h_centre = s->a0 * log_x1_centre +
                    (s->a4 - 2.0 * s->a1) * log_x3_centre +
                    (1.0 + s->a5) * log_x4_centre;
}

/* ------------------------------------------------------------------------ */
/* The energy constant alpha (K00 sect. 2.3)                                */
/* ------------------------------------------------------------------------ */

/* (g f^2 + h) dlambda/du */
static double energy_integrand(double u, void *params) {
  const struct sedov_point p =
      sedov_point_at((const struct sedov *)params, u);
  return (p.g * p.f * p.f + p.h) * exp(p.log_lambda) * p.dlog_lambda;
}

static int compute_alpha(struct sedov *s, char *errbuf, int errlen) {
  gsl_integration_workspace *workspace;
  gsl_function integrand;
  double integral, abserr;
  int status;
  workspace = gsl_integration_workspace_alloc(QUADRATURE_INTERVALS);
  if (workspace == NULL)
    return error_into(errbuf, errlen,
                      "sedov_init: gsl_integration_workspace_alloc failed");
  integrand.function = energy_integrand;
  integrand.params = s;
  status = gsl_integration_qagil(&integrand, 0.0, 0.0, QUADRATURE_TOLERANCE,
                                 QUADRATURE_INTERVALS, workspace, &integral,
                                 &abserr);
  gsl_integration_workspace_free(workspace);
  if (status != GSL_SUCCESS)
    return error_into(
        errbuf, errlen,
        "sedov_init: energy integral at gamma = %.10g: GSL qagil: %s", s->gamma,
        gsl_strerror(status));
  s->alpha = 16.0 / (9.0 * (s->gamma * s->gamma - 1.0)) * integral;
  if (!(isfinite(s->alpha) && s->alpha > 0.0))
    return error_into(
        errbuf, errlen,
        "sedov_init: energy integral at gamma = %.10g gave alpha = %g",
        s->gamma, s->alpha);
  return 0;
}

int sedov_init(struct sedov *s, double gamma, double rho0, double E,
               char *errbuf, int errlen) {
  gsl_error_handler_t *previous_handler;
  int status;
  error_clear(errbuf, errlen);
  if (!(isfinite(gamma) && gamma > 1.0))
    return error_into(errbuf, errlen,
                      "sedov_init: gamma = %.10g: expected a finite gamma > 1",
                      gamma);
  if (fabs(gamma - 2.0) < GAMMA_TWO_EXCLUDED)
    return error_into(
        errbuf, errlen,
        "sedov_init: gamma = %.10g: gamma within %g of 2 is a special "
        "case of the planar solution that is not implemented",
        gamma, GAMMA_TWO_EXCLUDED);
  if (!(isfinite(rho0) && rho0 > 0.0))
    return error_into(errbuf, errlen,
                      "sedov_init: rho0 = %g: expected a finite density > 0",
                      rho0);
  if (!(isfinite(E) && E > 0.0))
    return error_into(errbuf, errlen,
                      "sedov_init: E = %g: expected a finite energy > 0", E);
  s->gamma = gamma;
  s->rho0 = rho0;
  s->E = E;
  set_exponents(s);
  /* GSL reports its failures through status codes only, never by
   * printing or aborting; the caller's handler is put back after. */
  previous_handler = gsl_set_error_handler_off();
  status = compute_alpha(s, errbuf, errlen);
  gsl_set_error_handler(previous_handler);
  return status;
}

double sedov_shock_radius(const struct sedov *s, double t) {
  if (!(t > 0.0))
    return 0.0;
  return cbrt(s->E * t * t / (s->alpha * s->rho0));
}

/* ------------------------------------------------------------------------ */
/* Sampling: lambda -> u by GSL's Brent solver on ln lambda(u), increasing  */
/* ------------------------------------------------------------------------ */

struct inversion {
  const struct sedov *s;
  double log_lambda; /* the target ln(r / r_s) */
};

static double inversion_residual(double u, void *params) {
  const struct inversion *in = params;
  return sedov_point_at(in->s, u).log_lambda - in->log_lambda;
}

/* u in [lo, 0] with ln lambda(u) = log_lambda < 0, or NaN if GSL cannot
 * allocate its solver. The bracket: from the centre's asymptote
 * ln lambda ~ log_lambda_centre - a2 u, widened down until below the
 * target; u = 0 is the shock. */
static double u_at_log_lambda(const struct sedov *s, double log_lambda) {
  struct inversion in = {s, log_lambda};
  gsl_function function = {inversion_residual, &in};
  double hi = 0.0;
  double lo = fmin(0.0, (log_lambda - s->log_lambda_centre) / (-s->a2)) - 1.0;
  double step = 1.0;
  for (int n = 0; n < BRACKET_MAX_STEPS && inversion_residual(lo, &in) > 0.0;
       ++n) {
    hi = lo;
    step *= 2.0;
    lo -= step;
  }
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!solver)
    return NAN;
  double u = 0.5 * (lo + hi);
  if (gsl_root_fsolver_set(solver, &function, lo, hi) == GSL_SUCCESS) {
    for (int n = 0; n < INVERSION_MAX_ITERATIONS; ++n) {
      gsl_root_fsolver_iterate(solver);
      u = gsl_root_fsolver_root(solver);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver),
                                 gsl_root_fsolver_x_upper(solver),
                                 INVERSION_TOLERANCE,
                                 INVERSION_TOLERANCE) != GSL_CONTINUE)
        break;
    }
  }
  gsl_root_fsolver_free(solver);
  return u;
}

void sedov_sample(const struct sedov *s, double r, double t, double *rho,
                  double *v, double *P) {
  const double r_s = sedov_shock_radius(s, t);
  const double distance = fabs(r);
  double D, f, g, h;
  if (!(t > 0.0) || !(distance <= r_s)) { /* undisturbed gas */
    *rho = s->rho0;
    *v = 0.0;
    *P = 0.0;
    return;
  }
  if (distance == 0.0) { /* the limit at the centre */
    f = 0.0;
    g = 0.0;
    h = exp(s->log_h_centre);
  } else {
    const double log_lambda = log(distance / r_s);
    const struct sedov_point p =
        sedov_point_at(s, log_lambda < 0.0 ? u_at_log_lambda(s, log_lambda)
                                           : 0.0);
    f = p.f;
    g = p.g;
    h = p.h;
  }
  D = 2.0 * r_s / (3.0 * t);
  *rho = s->rho0 * (s->gamma + 1.0) / (s->gamma - 1.0) * g; /* rho_2 g */
  *v = 2.0 * D / (s->gamma + 1.0) * f;                      /* v_2 f */
  *P = 2.0 * s->rho0 * D * D / (s->gamma + 1.0) * h;        /* P_2 h */
}
