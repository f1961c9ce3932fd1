/* The parameter table and everything it drives: defaults, parsing of
 * "key = value" files and key=value words, validation, --help and the
 * record of the values used. */
#include "sph/params.h"

#include "sph/error.h"
#include "sph/kernel.h"
#include "sph/problems.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define P_OFF(field) offsetof(struct params, field)
#define BIG 1e30
#define LINE_MAX_CHARS 1024

/* The smallest positive double: x >= POSITIVE is the same as x > 0. */
#define POSITIVE 0x1p-1074

static const struct param_spec TABLE[] = {
    {"problem", PARAM_CHOICE, P_OFF(problem), "wave", 0, 0,
     "wave|shocktube|noh|sedov|blastwave",
     "initial conditions: periodic linear sound wave, a Riemann problem, "
     "Noh's wall shock, a planar Sedov-Taylor blast, or Woodward & "
     "Colella's blast waves (listed at the end of --help)"},
    {"nmax", PARAM_INT, P_OFF(nmax), "100000", 0, 200000000, NULL,
     "capacity: real particles plus ghosts (spec step 1); auto (or 0): "
     "what the set-up makes, with room for twice its ghosts"},
    {"nx", PARAM_INT, P_OFF(nx), "100", 2, 100000000, NULL,
     "wave: number of particles across the box"},
    {"xmin", PARAM_DOUBLE, P_OFF(xmin), "0", -BIG, BIG, NULL,
     "left edge of the domain"},
    {"xmax", PARAM_DOUBLE, P_OFF(xmax), "1", -BIG, BIG, NULL,
     "right edge of the domain"},
    {"rho0", PARAM_DOUBLE, P_OFF(rho0), "1", POSITIVE, BIG, NULL,
     "wave: unperturbed density; noh, sedov: the uniform density"},
    {"amplitude", PARAM_DOUBLE, P_OFF(amplitude), "1e-4", 0, 1, NULL,
     "wave: velocity amplitude in units of cs"},
    {"rhol", PARAM_DOUBLE, P_OFF(rhol), "1", POSITIVE, BIG, NULL,
     "shocktube: density for x < x0"},
    {"vl", PARAM_DOUBLE, P_OFF(vl), "0", -BIG, BIG, NULL,
     "shocktube: velocity for x < x0"},
    {"pl", PARAM_DOUBLE, P_OFF(pl), "1", POSITIVE, BIG, NULL,
     "shocktube: pressure for x < x0 (adiabatic only)"},
    {"rhor", PARAM_DOUBLE, P_OFF(rhor), "0.125", POSITIVE, BIG, NULL,
     "shocktube: density for x >= x0"},
    {"vr", PARAM_DOUBLE, P_OFF(vr), "0", -BIG, BIG, NULL,
     "shocktube: velocity for x >= x0"},
    {"pr", PARAM_DOUBLE, P_OFF(pr), "0.1", POSITIVE, BIG, NULL,
     "shocktube: pressure for x >= x0 (adiabatic only)"},
    {"dxleft", PARAM_DOUBLE, P_OFF(dxleft), "0.001", POSITIVE, BIG, NULL,
     "shocktube: particle spacing for x < x0"},
    {"dxright", PARAM_DOUBLE, P_OFF(dxright), "0", 0, BIG, NULL,
     "shocktube: spacing for x >= x0; 0 means equal masses "
     "(dxleft*rhol/rhor)"},
    {"x0", PARAM_DOUBLE, P_OFF(x0), "0", -BIG, BIG, NULL,
     "shocktube: position of the diaphragm (xmin < x0 < xmax); noh, sedov: "
     "the centre"},
    {"vin", PARAM_DOUBLE, P_OFF(vin), "1", POSITIVE, BIG, NULL,
     "noh: speed of the cold gas toward x0"},
    {"eblast", PARAM_DOUBLE, P_OFF(eblast), "1", POSITIVE, BIG, NULL,
     "sedov: energy of the blast (both sides, per unit area)"},
    {"nblast", PARAM_INT, P_OFF(nblast), "1", 1, 1000000, NULL,
     "sedov: particles on each side of x0 that share eblast"},
    {"l1xmin", PARAM_DOUBLE, P_OFF(l1xmin), "-1e30", -BIG, BIG, NULL,
     "left edge of the window of the L1 errors (clipped to the domain: "
     "the default is xmin)"},
    {"l1xmax", PARAM_DOUBLE, P_OFF(l1xmax), "1e30", -BIG, BIG, NULL,
     "right edge of the window of the L1 errors (clipped to the domain: "
     "the default is xmax)"},
    {"eos", PARAM_CHOICE, P_OFF(eos), "isothermal", 0, 0,
     "isothermal|adiabatic",
     "equation of state: P = cs^2 rho, or P = (gamma-1) rho u (step 17)"},
    {"cs", PARAM_DOUBLE, P_OFF(cs), "1", POSITIVE, BIG, NULL,
     "isothermal sound speed"},
    {"gamma", PARAM_DOUBLE, P_OFF(gamma), "1.4", 1, 10, NULL,
     "adiabatic index (must be > 1 for eos = adiabatic)"},
    {"kernel", PARAM_CHOICE, P_OFF(kernel), "cubic", 0, 0,
     "cubic|quintic|wendlandc2|wendlandc4",
     "smoothing kernel (kernel.h cites each); cubic is the spec's (step 4)"},
    {"hfac", PARAM_DOUBLE, P_OFF(hfac), "0", 0, 10, NULL,
     "smoothing length in units of the particle spacing, eq. (7); 0: the "
     "kernel's own, 1.2 (cubic, the spec's), 1.0 (quintic), 1.5 "
     "(wendlandc2), 1.8 (wendlandc4)"},
    {"varh", PARAM_INT, P_OFF(varh), "0", 0, 1, NULL,
     "1: variable smoothing length h = hfac m/rho, eq. (7) (step 10)"},
    {"nh_iter", PARAM_INT, P_OFF(nh_iter), "3", 3, 1000, NULL,
     "density/h iterations per derivs call when varh = 1"},
    {"gradh", PARAM_INT, P_OFF(gradh), "0", 0, 1, NULL,
     "1: h and rho solved together to htol (Newton-Raphson) with the grad-h "
     "terms Omega (Price 2012, JCP 231, 759, sec. 2.3, 3); 0: the spec's "
     "scheme"},
    {"htol", PARAM_DOUBLE, P_OFF(htol), "1e-6", 1e-14, 0.1, NULL,
     "gradh = 1: relative tolerance on h"},
    {"alphau", PARAM_DOUBLE, P_OFF(alphau), "0", 0, 10, NULL,
     "artificial thermal conductivity (Price 2008, JCP 227, 10040), signal "
     "speed sqrt(|P_a - P_b| / rho_ab); 0: off (the spec's scheme)"},
    {"avswitch", PARAM_CHOICE, P_OFF(avswitch), "none", 0, 0,
     "none|mm97|cd10",
     "per-particle alpha: none (the spec's constant alpha), mm97 (Morris & "
     "Monaghan 1997, J. Comput. Phys. 136, 41) or cd10 (Cullen & Dehnen "
     "2010, MNRAS 408, 669, in 1D), alpha in [alphamin, alpha]"},
    {"alphamin", PARAM_DOUBLE, P_OFF(alphamin), "0.1", 0, 100, NULL,
     "avswitch = mm97, cd10: the alpha that particles decay to away from "
     "shocks"},
    {"avdecay", PARAM_DOUBLE, P_OFF(avdecay), "0.1", 1e-3, 10, NULL,
     "avswitch: decay rate of alpha, in units of cs/h (mm97) or of "
     "2 v_sig/H with H the kernel support (cd10, their l)"},
    {"alpha", PARAM_DOUBLE, P_OFF(alpha), "1", 0, 100, NULL,
     "artificial viscosity alpha, eq. (9)"},
    {"beta", PARAM_DOUBLE, P_OFF(beta), "2", 0, 100, NULL,
     "artificial viscosity beta, eq. (9)"},
    {"avform", PARAM_CHOICE, P_OFF(avform), "spec", 0, 0, "spec|vsig",
     "form of the artificial viscosity: spec (eqs. 8-9: each particle's q, "
     "Monaghan 1992) or vsig (one Pi_ab per pair with the signal speed "
     "v_sig = (c_a + c_b - beta v_ab.r_ab)/2 and the kernel gradients "
     "averaged with their Omega, its heating in du/dt, and the conductivity "
     "alphau in the same averages: Monaghan 1997, Price 2012 sec. 4)"},
    {"boundary", PARAM_CHOICE, P_OFF(boundary), "fixed", 0, 0,
     "fixed|moving|wall",
     "shocktube: the ends: nbound particles held at v = 0 (step 14), "
     "nbound particles moving with their side's initial state, or "
     "reflecting walls at xmin and xmax"},
    {"nbound", PARAM_INT, P_OFF(nbound), "6", 0, 1000000, NULL,
     "shocktube: boundary particles at each end (step 14; boundary = "
     "fixed or moving)"},
    {"tmax", PARAM_DOUBLE, P_OFF(tmax), "1", POSITIVE, BIG, NULL,
     "end time of the run"},
    {"dtout", PARAM_DOUBLE, P_OFF(dtout), "0.05", POSITIVE, BIG, NULL,
     "time between snapshots (step 8)"},
    {"ccour", PARAM_DOUBLE, P_OFF(ccour), "0.2", POSITIVE, 1, NULL,
     "Courant factor: dt = ccour min(h/v_sig, sqrt(h/|a|))"},
    {"outdir", PARAM_STRING, P_OFF(outdir), "", 0, 0, NULL,
     "output folder; empty: runs/<parameter file name without .in>"},
    {"output", PARAM_CHOICE, P_OFF(output), "hdf5", 0, 0,
     "hdf5|ascii|both|none", "snapshot format (none: benchmarks)"},
    {"h5part", PARAM_INT, P_OFF(h5part), "0", 0, 1, NULL,
     "1: each HDF5 snapshot also holds a group Step#0 of hard links to its "
     "datasets (no copies), named for SPLASH's h5part reader, which takes "
     "1D data: splash -f h5part OUTDIR/snap_*.h5 (a SPLASH built with "
     "H5Part: README)"},
    {"maxsteps", PARAM_INT, P_OFF(maxsteps), "0", 0, 2000000000, NULL,
     "stop after this many steps (0: run to tmax); benchmarks"},
    {"overwrite", PARAM_INT, P_OFF(overwrite), "0", 0, 1, NULL,
     "1: allow writing into an outdir that already holds snapshots"},
    {"quiet", PARAM_INT, P_OFF(quiet), "0", 0, 1, NULL,
     "1: no progress (a status line on a terminal, else a line per "
     "snapshot)"},
};

enum { NTABLE = sizeof(TABLE) / sizeof(TABLE[0]) };

typedef char table_fits_capacity[NTABLE <= PARAMS_MAX ? 1 : -1];

const struct param_spec *params_table(int *count) {
  *count = NTABLE;
  return TABLE;
}

int params_find(const char *name) {
  for (int i = 0; i < NTABLE; i++)
    if (strcmp(TABLE[i].name, name) == 0)
      return i;
  return -1;
}

static int is_positive_only(const struct param_spec *s) {
  return s->min == POSITIVE && s->max == BIG;
}

/* Text for "what was expected", e.g. "a real number > 0". */
static void describe_expected(const struct param_spec *s, char *buf,
                              size_t len) {
  switch (s->type) {
  case PARAM_DOUBLE:
    if (is_positive_only(s))
      snprintf(buf, len, "a finite real number > 0");
    else if (s->min == -BIG && s->max == BIG)
      snprintf(buf, len, "a finite real number");
    else if (s->min == POSITIVE)
      snprintf(buf, len, "a real number in (0, %g]", s->max);
    else
      snprintf(buf, len, "a real number in [%g, %g]", s->min, s->max);
    break;
  case PARAM_INT:
    snprintf(buf, len, "an integer in [%.0f, %.0f]", s->min, s->max);
    break;
  case PARAM_CHOICE:
    snprintf(buf, len, "one of %s", s->choices);
    break;
  case PARAM_STRING:
    snprintf(buf, len, "a string of at most %d characters",
             PARAMS_STRLEN - 1);
    break;
  }
}

static void report(const char *where, const struct param_spec *s,
                   const char *value, const char *problem) {
  char expected[128];
  describe_expected(s, expected, sizeof expected);
  error_report_key(where, s->name, "value '%s' %s (expected %s)", value,
                   problem, expected);
}

static int parse_double_text(const char *text, double *out) {
  char *end;
  errno = 0;
  const double x = strtod(text, &end);
  if (end == text || *end != '\0')
    return -1;
  if (errno == ERANGE || !isfinite(x))
    return -2;
  *out = x;
  return 0;
}

/* Choice index of text in "a|b|c", or -1. */
static int choice_index(const char *choices, const char *text) {
  const size_t n = strlen(text);
  int index = 0;
  for (const char *c = choices; *c;) {
    const char *bar = strchr(c, '|');
    const size_t len = bar ? (size_t)(bar - c) : strlen(c);
    if (len == n && strncmp(c, text, n) == 0)
      return index;
    index++;
    if (!bar)
      break;
    c = bar + 1;
  }
  return -1;
}

/* Parses value into table entry s of p. Returns 0, or prints why not. */
static int set_value(struct params *p, const struct param_spec *s,
                     const char *value, const char *where) {
  char *field = (char *)p + s->offset;
  double x = 0;
  if (value[0] == '\0' && s->type != PARAM_STRING) {
    report(where, s, value, "is empty");
    return -1;
  }
  switch (s->type) {
  case PARAM_DOUBLE:
  case PARAM_INT: {
    const int rc = parse_double_text(value, &x);
    if (rc == -1) {
      report(where, s, value, "is not a number");
      return -1;
    }
    if (rc == -2) {
      report(where, s, value, "is not finite or overflows");
      return -1;
    }
    if (x < s->min || x > s->max) {
      report(where, s, value, "is out of range");
      return -1;
    }
    if (s->type == PARAM_INT) {
      if (x != floor(x)) {
        report(where, s, value, "is not an integer");
        return -1;
      }
      *(int *)field = (int)x;
    } else {
      *(double *)field = x;
    }
    return 0;
  }
  case PARAM_CHOICE: {
    const int index = choice_index(s->choices, value);
    if (index < 0) {
      report(where, s, value, "is not a known choice");
      return -1;
    }
    *(int *)field = index;
    return 0;
  }
  case PARAM_STRING:
    if (strlen(value) >= PARAMS_STRLEN) {
      report(where, s, value, "is too long");
      return -1;
    }
    strcpy(field, value);
    return 0;
  }
  return -1;
}

static char *trim(char *s) {
  while (isspace((unsigned char)*s))
    s++;
  char *end = s + strlen(s);
  while (end > s && isspace((unsigned char)end[-1]))
    *--end = '\0';
  return s;
}

/* Assigns key = value from "where"; seen[] catches duplicates within one
 * source (the file, or the command line). */
static int assign(struct params *p, char *key, char *value, const char *where,
                  int *seen) {
  key = trim(key);
  value = trim(value);
  const int i = params_find(key);
  if (i < 0)
    return error_report("%s: unknown key '%s' (sph1d --help lists the "
                        "parameters)",
                        where, key);
  if (seen[i])
    return error_report("%s: key '%s' given twice (first at %s)", where, key,
                        p->origin[i]);
  /* nmax = auto is its 0 (the table's integers are numbers only) */
  const int auto_nmax = strcmp(key, "nmax") == 0 && strcmp(value, "auto") == 0;
  if (set_value(p, &TABLE[i], auto_nmax ? "0" : value, where) != 0)
    return -1;
  seen[i] = 1;
  snprintf(p->origin[i], PARAMS_ORIGINLEN, "%s", where);
  return 0;
}

/* Reads one line of at most LINE_MAX_CHARS characters. Returns 1 for a line,
 * 0 at end of file, -1 for a line too long, -2 for a non-text byte. */
static int read_line(FILE *f, char *buf, int *bad_byte) {
  int len = 0, c;
  while ((c = getc(f)) != EOF && c != '\n') {
    if (c == '\r')
      continue;
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      *bad_byte = c;
      return -2;
    }
    if (len == LINE_MAX_CHARS)
      return -1;
    buf[len++] = (char)c;
  }
  buf[len] = '\0';
  return (c == EOF && len == 0) ? 0 : 1;
}

static int parse_line(struct params *p, char *line, const char *where,
                      int *seen) {
  char *hash = strchr(line, '#');
  if (hash)
    *hash = '\0';
  char *text = trim(line);
  if (*text == '\0')
    return 0;
  char *eq = strchr(text, '=');
  if (!eq)
    return error_report("%s: expected 'key = value', found '%s'", where,
                        text);
  *eq = '\0';
  return assign(p, text, eq + 1, where, seen);
}

int params_read_stream(struct params *p, FILE *f, const char *path) {
  int seen[PARAMS_MAX] = {0};
  char line[LINE_MAX_CHARS + 1];
  char where[PARAMS_ORIGINLEN];
  int rc = 0, lineno = 0, status, bad_byte = 0;
  while (rc == 0 && (status = read_line(f, line, &bad_byte)) != 0) {
    lineno++;
    snprintf(where, sizeof where, "%s:%d", path, lineno);
    if (status == -1)
      rc = error_report("%s: line longer than %d characters", where,
                        LINE_MAX_CHARS);
    else if (status == -2)
      rc = error_report("%s: non-text byte 0x%02x (is this a parameter "
                        "file?)",
                        where, (unsigned)bad_byte);
    else
      rc = parse_line(p, line, where, seen);
  }
  return rc;
}

static int parse_file(struct params *p, const char *path) {
  FILE *f = fopen(path, "r");
  if (!f)
    return error_report("cannot open parameter file '%s': %s", path,
                        strerror(errno));
  const int rc = params_read_stream(p, f, path);
  fclose(f);
  return rc;
}

int params_apply_words(struct params *p, int argc, char *const argv[]) {
  int seen[PARAMS_MAX] = {0};
  char where[PARAMS_ORIGINLEN];
  for (int a = 0; a < argc; a++) {
    snprintf(where, sizeof where, "command line argument '%.500s'", argv[a]);
    char word[LINE_MAX_CHARS + 1];
    if (strlen(argv[a]) > LINE_MAX_CHARS)
      return error_report("%s: longer than %d characters", where,
                          LINE_MAX_CHARS);
    strcpy(word, argv[a]);
    char *eq = strchr(word, '=');
    if (!eq || eq == word)
      return error_report("%s: expected key=value", where);
    *eq = '\0';
    if (assign(p, word, eq + 1, where, seen) != 0)
      return -1;
  }
  return 0;
}

void params_defaults(struct params *p) {
  memset(p, 0, sizeof *p);
  for (int i = 0; i < NTABLE; i++) {
    char value[PARAMS_STRLEN];
    snprintf(value, sizeof value, "%s", TABLE[i].default_value);
    if (set_value(p, &TABLE[i], value, "default") != 0)
      abort(); /* a broken table is a programming error */
    snprintf(p->origin[i], PARAMS_ORIGINLEN, "default");
  }
}

/* runs/wave.in -> runs/wave */
static void default_outdir(struct params *p, const char *path) {
  const char *base = path ? path : "sph1d";
  char stem[PARAMS_STRLEN];
  snprintf(stem, sizeof stem, "%s", base);
  const size_t len = strlen(stem);
  if (len > 3 && strcmp(stem + len - 3, ".in") == 0)
    stem[len - 3] = '\0';
  const char *slash = strrchr(stem, '/');
  const char *name = slash ? slash + 1 : stem;
  snprintf(p->outdir, PARAMS_STRLEN, "runs/%.*s", PARAMS_STRLEN - 6, name);
}

/* hfac = 0 stands for the kernel's own. */
static void kernel_default_hfac(struct params *p) {
  if (p->hfac != 0.0)
    return;
  const int i = params_find("hfac");
  p->hfac = kernel_info(p->kernel)->default_hfac;
  char origin[PARAMS_ORIGINLEN];
  snprintf(origin, sizeof origin, "%.400s: 0, the default of kernel %s",
           p->origin[i], kernel_info(p->kernel)->name);
  snprintf(p->origin[i], PARAMS_ORIGINLEN, "%s", origin);
}

int params_set(struct params *p, const char *key, const char *value,
               const char *where) {
  const int i = params_find(key);
  if (i < 0)
    return error_report("%s: unknown key '%s'", where, key);
  if (set_value(p, &TABLE[i], value, where) != 0)
    return -1;
  snprintf(p->origin[i], PARAMS_ORIGINLEN, "%s", where);
  return 0;
}

int params_check(struct params *p) {
  int rc = 0;
  kernel_default_hfac(p);
  if (p->hfac < 0.1)
    rc = error_report_key(p->origin[params_find("hfac")], "hfac",
                          "value %g is too small (expected 0 for the "
                          "kernel's own, or a real number in [0.1, 10])",
                          p->hfac);
  if (!(p->xmin < p->xmax))
    rc = error_report_key(p->origin[params_find("xmax")], "xmax",
                          "value %g must be greater than xmin = %g (%s)",
                          p->xmax, p->xmin, p->origin[params_find("xmin")]);
  if (p->eos == EOS_ADIABATIC && !(p->gamma > 1))
    rc = error_report_key(p->origin[params_find("gamma")], "gamma",
                          "value %g must be > 1 for eos = adiabatic",
                          p->gamma);
  if (problems_check(p) != 0)
    rc = -1;
  if (!(p->l1xmin < p->l1xmax))
    rc = error_report_key(p->origin[params_find("l1xmax")], "l1xmax",
                          "value %g must be greater than l1xmin = %g",
                          p->l1xmax, p->l1xmin);
  else if (!(p->l1xmin < p->xmax && p->l1xmax > p->xmin))
    rc = error_report_key(p->origin[params_find(p->l1xmin >= p->xmax
                                                    ? "l1xmin" : "l1xmax")],
                          p->l1xmin >= p->xmax ? "l1xmin" : "l1xmax",
                          "the L1 window [%g, %g] is outside the domain "
                          "[%g, %g]",
                          p->l1xmin, p->l1xmax, p->xmin, p->xmax);
  return rc;
}

int params_load(struct params *p, const char *path, int argc,
                char *const argv[]) {
  params_defaults(p);
  snprintf(p->paramfile, PARAMS_STRLEN, "%s", path ? path : "");
  if (path && parse_file(p, path) != 0)
    return -1;
  if (params_apply_words(p, argc, argv) != 0)
    return -1;
  if (p->outdir[0] == '\0')
    default_outdir(p, path);
  return params_check(p);
}

int params_check_setup(const struct params *p, int n, int nghost_max) {
  if (p->nmax > 0 && n + nghost_max > p->nmax)
    return error_report_key(p->origin[params_find("nmax")], "nmax",
                            "value %d is too small: the setup made n = %d "
                            "particles and needs room for %d ghosts (set "
                            "nmax >= %d)",
                            p->nmax, n, nghost_max, n + nghost_max);
  if (problems_get(p->problem)->tube && p->boundary != BOUNDARY_WALL &&
      2 * p->nbound >= n)
    return error_report_key(p->origin[params_find("nbound")], "nbound",
                            "value %d must be smaller than half of n = %d",
                            p->nbound, n);
  return 0;
}

void params_format_value(const struct params *p, int i, char *buf,
                         size_t len) {
  const struct param_spec *s = &TABLE[i];
  const char *field = (const char *)p + s->offset;
  switch (s->type) {
  case PARAM_DOUBLE:
    snprintf(buf, len, "%.17g", *(const double *)field);
    break;
  case PARAM_INT:
    snprintf(buf, len, "%d", *(const int *)field);
    break;
  case PARAM_CHOICE: {
    const char *c = s->choices;
    for (int k = *(const int *)field; k > 0 && c; k--) {
      c = strchr(c, '|');
      if (c)
        c++;
    }
    const char *bar = c ? strchr(c, '|') : NULL;
    snprintf(buf, len, "%.*s", bar ? (int)(bar - c) : (int)strlen(c), c);
    break;
  }
  case PARAM_STRING:
    snprintf(buf, len, "%s", field);
    break;
  }
}

void params_write(const struct params *p, FILE *out) {
  for (int i = 0; i < NTABLE; i++) {
    char value[PARAMS_STRLEN];
    params_format_value(p, i, value, sizeof value);
    fprintf(out, "%-10s = %-24s # %s\n", TABLE[i].name, value, p->origin[i]);
  }
}

void params_print_help(FILE *out) {
  fprintf(out, "Parameters (key = value in the file, or key=value words):\n");
  for (int i = 0; i < NTABLE; i++) {
    char expected[128];
    describe_expected(&TABLE[i], expected, sizeof expected);
    fprintf(out, "  %-10s default %-12s %s\n  %10s %s\n", TABLE[i].name,
            TABLE[i].default_value[0] ? TABLE[i].default_value : "\"\"",
            TABLE[i].description, "", expected);
  }
}
