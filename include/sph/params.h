/* Run-time parameters: one table (params.c) of name, type, default, range
 * and description drives parsing, validation, --help, params.used and the
 * /params group of every snapshot. */
#ifndef SPH_PARAMS_H
#define SPH_PARAMS_H

#include <stddef.h>
#include <stdio.h>

#define PARAMS_MAX 64          /* capacity for the parameter table */
#define PARAMS_STRLEN 512      /* longest string value, including '\0' */
#define PARAMS_ORIGINLEN 600   /* "file:line" of the value in force */

enum problem_kind {
  PROBLEM_WAVE = 0,
  PROBLEM_SHOCKTUBE = 1,
  PROBLEM_NOH = 2,
  PROBLEM_SEDOV = 3,
  PROBLEM_BLASTWAVE = 4
};
enum eos_kind { EOS_ISOTHERMAL = 0, EOS_ADIABATIC = 1 };
enum avswitch_kind {
  AVSWITCH_NONE = 0,
  AVSWITCH_MM97 = 1,
  AVSWITCH_CD10 = 2
};
enum avform_kind { AVFORM_SPEC = 0, AVFORM_VSIG = 1 };
/* A Riemann problem's ends: boundary particles held at v = 0 (step 14),
 * boundary particles that keep their side's initial state and move with
 * its velocity (an infinite tube), or reflecting walls at xmin and xmax
 * (mirror ghosts, no boundary particles). */
enum boundary_kind {
  BOUNDARY_FIXED = 0,
  BOUNDARY_MOVING = 1,
  BOUNDARY_WALL = 2
};
enum output_kind {
  OUTPUT_HDF5 = 0,
  OUTPUT_ASCII = 1,
  OUTPUT_BOTH = 2,
  OUTPUT_NONE = 3
};

struct params {
  int problem; /* enum problem_kind */
  int nmax;
  int nx;
  double xmin, xmax;
  double rho0, amplitude;
  double rhol, vl, pl, rhor, vr, pr;
  double dxleft, dxright;
  double x0;             /* tubes: the diaphragm, or the centre */
  double vin;            /* noh: inflow speed */
  double eblast;         /* sedov: the blast's energy */
  int nblast;            /* sedov: particles each side that take it */
  double l1xmin, l1xmax; /* the window of the L1 errors (l1.h) */
  int eos; /* enum eos_kind */
  double cs, gamma;
  int kernel; /* enum kernel_kind */
  double hfac;
  int varh, nh_iter;
  int gradh;   /* 1: h-rho solved to htol, with Omega terms */
  double htol;
  double alpha, beta;
  int avform;    /* enum avform_kind: the form of the viscosity */
  double alphau; /* artificial conductivity */
  int avswitch;  /* enum avswitch_kind */
  double alphamin, avdecay;
  int boundary; /* enum boundary_kind */
  int nbound;
  double tmax, dtout, ccour;
  char outdir[PARAMS_STRLEN];
  int output; /* enum output_kind */
  int h5part; /* 1: HDF5 snapshots also hold SPLASH's h5part layout (io.c) */
  int maxsteps;
  int overwrite;
  int quiet; /* 1: no progress lines */

  /* Where each value came from ("default", "runs/wave.in:3",
   * "command line argument 2"), indexed like the table. */
  char origin[PARAMS_MAX][PARAMS_ORIGINLEN];
  char paramfile[PARAMS_STRLEN]; /* the file read, "" if none */
};

enum param_type { PARAM_DOUBLE, PARAM_INT, PARAM_CHOICE, PARAM_STRING };

struct param_spec {
  const char *name;
  enum param_type type;
  size_t offset;             /* offsetof(struct params, ...) */
  const char *default_value; /* parsed by the same code as user input */
  double min, max;           /* inclusive range of numbers */
  const char *choices;       /* "a|b|c" for PARAM_CHOICE: stored as index */
  const char *description;
};

/* The table itself and its length. */
const struct param_spec *params_table(int *count);

/* Index of a parameter by name, or -1. */
int params_find(const char *name);

/* Fills p with the defaults, then the file (if path is not NULL), then the
 * key=value words of argv[0..argc-1]. On any error prints a message that
 * names the file, the line, the key, the value and what was expected, and
 * returns non-zero. Also checks consistency between parameters. */
int params_load(struct params *p, const char *path, int argc,
                char *const argv[]);

/* The pieces of params_load, for other sources (a restart snapshot):
 * defaults; one key = value from "where"; key=value words; consistency. */
void params_defaults(struct params *p);
/* The lines of an open parameter file, named path in messages. */
int params_read_stream(struct params *p, FILE *f, const char *path);
int params_set(struct params *p, const char *key, const char *value,
               const char *where);
int params_apply_words(struct params *p, int argc, char *const argv[]);
/* Fills what depends on other values (hfac = 0: the kernel's own), then
 * checks consistency between parameters. */
int params_check(struct params *p);

/* Checks the values that depend on the setup (n real particles). */
int params_check_setup(const struct params *p, int n, int nghost_max);

/* Writes the value of table entry i as text (the inverse of parsing). */
void params_format_value(const struct params *p, int i, char *buf,
                         size_t len);

/* Prints every parameter as "key = value  # origin" (parseable). */
void params_write(const struct params *p, FILE *out);

/* Prints the table for --help. */
void params_print_help(FILE *out);

#endif
