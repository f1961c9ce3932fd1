/* The snapshot reader of a restart (restart.h): every attribute and
 * dataset a run takes from a snapshot, checked before anything runs. */
#include "sph/restart.h"

#include "sph/error.h"
#include "sph/health.h"
#include "sph/io.h"
#include "sph/problems.h"

#include <hdf5.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef char hid_fits[sizeof(hid_t) <= sizeof(long long) ? 1 : -1];

/* ---- HDF5's error stack: silent unless SPH1D_DEBUG=1 ---- */

struct h5_quiet {
  H5E_auto2_t func;
  void *data;
};

static struct h5_quiet quiet_begin(void) {
  struct h5_quiet q = {NULL, NULL};
  H5Eget_auto2(H5E_DEFAULT, &q.func, &q.data);
  const char *debug = getenv("SPH1D_DEBUG");
  if (!(debug && debug[0] == '1'))
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  return q;
}

static void quiet_end(struct h5_quiet q) {
  H5Eset_auto2(H5E_DEFAULT, q.func, q.data);
}

/* ---- attributes: one number or one string ---- */

enum attr_status {
  ATTR_OK,
  ATTR_MISSING,
  ATTR_NOT_ONE,
  ATTR_OTHER_TYPE,
  ATTR_TOO_LONG,
  ATTR_UNREADABLE
};

static const char *const ATTR_PROBLEM[] = {
    "", "is missing", "holds more than one value",
    "is neither a number nor a string", "is a string too long to be a value",
    "cannot be read"};

struct attr_value {
  H5T_class_t cls; /* H5T_INTEGER, H5T_FLOAT or H5T_STRING */
  long long integer;
  double real;
  char text[PARAMS_STRLEN]; /* the value as the parameter parser takes it */
};

/* Bytes of a string that are not printable ASCII become '?', so that a
 * message never carries a control character from a file. */
static void printable(char *text) {
  for (char *c = text; *c; c++)
    if (*c < 0x20 || *c > 0x7e)
      *c = '?';
}

static enum attr_status read_string(hid_t attr, hid_t type,
                                    struct attr_value *out) {
  memset(out->text, 0, sizeof out->text);
  if (H5Tis_variable_str(type) > 0) {
    const hid_t mem = H5Tcopy(H5T_C_S1);
    char *value = NULL;
    const int ok = mem >= 0 && H5Tset_size(mem, H5T_VARIABLE) >= 0 &&
                   H5Tset_cset(mem, H5Tget_cset(type)) >= 0 &&
                   H5Aread(attr, mem, &value) >= 0;
    if (mem >= 0)
      H5Tclose(mem);
    if (!ok || !value) {
      H5free_memory(value);
      return ATTR_UNREADABLE;
    }
    const int fits = strlen(value) < sizeof out->text;
    if (fits)
      strcpy(out->text, value);
    H5free_memory(value);
    return fits ? ATTR_OK : ATTR_TOO_LONG;
  }
  if (H5Tget_size(type) >= sizeof out->text)
    return ATTR_TOO_LONG;
  return H5Aread(attr, type, out->text) < 0 ? ATTR_UNREADABLE : ATTR_OK;
}

static enum attr_status read_value(hid_t attr, struct attr_value *out) {
  const hid_t space = H5Aget_space(attr);
  const hssize_t count = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
  if (space >= 0)
    H5Sclose(space);
  if (count != 1)
    return count < 0 ? ATTR_UNREADABLE : ATTR_NOT_ONE;
  const hid_t type = H5Aget_type(attr);
  if (type < 0)
    return ATTR_UNREADABLE;
  enum attr_status status = ATTR_OK;
  out->cls = H5Tget_class(type);
  if (out->cls == H5T_INTEGER) {
    status = H5Aread(attr, H5T_NATIVE_LLONG, &out->integer) < 0
                 ? ATTR_UNREADABLE
                 : ATTR_OK;
    out->real = (double)out->integer;
    snprintf(out->text, sizeof out->text, "%lld", out->integer);
  } else if (out->cls == H5T_FLOAT) {
    status = H5Aread(attr, H5T_NATIVE_DOUBLE, &out->real) < 0
                 ? ATTR_UNREADABLE
                 : ATTR_OK;
    snprintf(out->text, sizeof out->text, "%.17g", out->real);
  } else if (out->cls == H5T_STRING) {
    status = read_string(attr, type, out);
    printable(out->text);
  } else {
    status = ATTR_OTHER_TYPE;
  }
  H5Tclose(type);
  return status;
}

/* Attribute `name` of loc, if it is there and holds one value. */
static enum attr_status read_attr(hid_t loc, const char *name,
                                  struct attr_value *out) {
  const htri_t exists = H5Aexists(loc, name);
  if (exists <= 0)
    return exists == 0 ? ATTR_MISSING : ATTR_UNREADABLE;
  const hid_t attr = H5Aopen(loc, name, H5P_DEFAULT);
  if (attr < 0)
    return ATTR_UNREADABLE;
  const enum attr_status status = read_value(attr, out);
  H5Aclose(attr);
  return status;
}

/* ---- the root attributes ---- */

static int attr_error(const struct restart_snapshot *s, const char *name,
                      const char *problem, const char *expected) {
  return error_report_item(s->path, "attribute", name, "%s (expected %s)",
                           problem, expected);
}

/* A root attribute that must be there and be of class cls. */
static int root_attr(const struct restart_snapshot *s, const char *name,
                     H5T_class_t cls, const char *expected,
                     struct attr_value *out) {
  const enum attr_status status = read_attr((hid_t)s->file, name, out);
  if (status != ATTR_OK)
    return attr_error(s, name, ATTR_PROBLEM[status], expected);
  if (out->cls != cls) {
    char problem[PARAMS_STRLEN + 32];
    snprintf(problem, sizeof problem, "value '%.500s' is of the wrong type",
             out->text);
    return attr_error(s, name, problem, expected);
  }
  return 0;
}

static int read_time(struct restart_snapshot *s) {
  const char *expected = "a finite time >= 0";
  struct attr_value a;
  if (root_attr(s, "time", H5T_FLOAT, expected, &a) != 0)
    return -1;
  if (!(isfinite(a.real) && a.real >= 0.0))
    return error_report_item(s->path, "attribute", "time",
                             "value %g (expected %s)", a.real, expected);
  s->time = a.real;
  return 0;
}

static int read_step(struct restart_snapshot *s) {
  const char *expected = "a step number >= 0";
  struct attr_value a;
  if (root_attr(s, "step", H5T_INTEGER, expected, &a) != 0)
    return -1;
  if (a.integer < 0 || a.integer > 1000000000000000LL)
    return error_report_item(s->path, "attribute", "step",
                             "value %lld (expected %s)", a.integer, expected);
  s->step = (long)a.integer;
  return 0;
}

static int read_ndim(struct restart_snapshot *s) {
  const char *expected = "1: sph1d is one-dimensional";
  struct attr_value a;
  if (root_attr(s, "ndim", H5T_INTEGER, expected, &a) != 0)
    return -1;
  if (a.integer != 1)
    return error_report_item(s->path, "attribute", "ndim",
                             "value %lld (expected %s)", a.integer, expected);
  return 0;
}

static int read_problem(struct restart_snapshot *s) {
  struct attr_value a;
  if (root_attr(s, "problem", H5T_STRING, "the name of a problem", &a) != 0)
    return -1;
  snprintf(s->problem, sizeof s->problem, "%.63s", a.text);
  return 0;
}

/* ebound and boundary_power: both, or neither (a snapshot from before
 * they existed: 0 and 0). */
static int read_ledger(struct restart_snapshot *s) {
  const char *names[2] = {"ebound", "boundary_power"};
  double *values[2] = {&s->ebound, &s->boundary_power};
  const char *expected = "a finite real number";
  struct attr_value a[2];
  enum attr_status status[2];
  for (int k = 0; k < 2; k++)
    status[k] = read_attr((hid_t)s->file, names[k], &a[k]);
  s->ebound = s->boundary_power = 0.0;
  if (status[0] == ATTR_MISSING && status[1] == ATTR_MISSING)
    return 0;
  int rc = 0;
  for (int k = 0; k < 2; k++) {
    if (status[k] != ATTR_OK)
      rc = attr_error(s, names[k], ATTR_PROBLEM[status[k]], expected);
    else if (a[k].cls != H5T_FLOAT || !isfinite(a[k].real))
      rc = error_report_item(s->path, "attribute", names[k],
                             "value '%s' (expected %s)", a[k].text, expected);
    else
      *values[k] = a[k].real;
  }
  return rc;
}

/* The kind of object `name` of the file (H5I_GROUP, H5I_DATASET), if it
 * is stored there: not missing, and not a link to elsewhere. */
static H5I_type_t stored_object(hid_t file, const char *name) {
  H5L_info_t link;
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0 ||
      H5Lget_info(file, name, &link, H5P_DEFAULT) < 0 ||
      link.type != H5L_TYPE_HARD)
    return H5I_BADID;
  const hid_t object = H5Oopen(file, name, H5P_DEFAULT);
  if (object < 0)
    return H5I_BADID;
  const H5I_type_t kind = H5Iget_type(object);
  H5Oclose(object);
  return kind;
}

/* ---- /params: the parameters of the run that wrote it ---- */

static int read_params(const struct restart_snapshot *s, struct params *par) {
  params_defaults(par);
  snprintf(par->paramfile, PARAMS_STRLEN, "%s", s->path);
  const hid_t file = (hid_t)s->file;
  if (stored_object(file, "params") != H5I_GROUP)
    return error_report_item(s->path, "group", "/params",
                             "is missing (expected the parameters of the "
                             "run that wrote the snapshot)");
  const hid_t group = H5Gopen2(file, "params", H5P_DEFAULT);
  if (group < 0)
    return error_report_item(s->path, "group", "/params", "cannot be read");
  char where[PARAMS_ORIGINLEN];
  snprintf(where, sizeof where, "%.500s:/params", s->path);
  int count, rc = 0;
  const struct param_spec *table = params_table(&count);
  for (int i = 0; i < count && rc == 0; i++) {
    struct attr_value a;
    const enum attr_status status = read_attr(group, table[i].name, &a);
    if (status == ATTR_MISSING)
      continue; /* a snapshot from before the parameter existed */
    if (status != ATTR_OK)
      rc = error_report_key(where, table[i].name, "%s (expected one value)",
                            ATTR_PROBLEM[status]);
    else
      rc = params_set(par, table[i].name, a.text, where);
  }
  H5Gclose(group);
  return rc;
}

/* ---- datasets: present, one-dimensional, of the right type ---- */

static const char *class_name(H5T_class_t cls) {
  switch (cls) {
  case H5T_INTEGER:
    return "integers";
  case H5T_FLOAT:
    return "floating-point numbers";
  case H5T_STRING:
    return "strings";
  default:
    return "values of another kind";
  }
}

static int dataset_error(const struct restart_snapshot *s, const char *name,
                         const char *problem, int is_int) {
  return error_report_item(s->path, "dataset", name,
                           "%s (expected a one-dimensional array of %s, one "
                           "per particle)",
                           problem, class_name(is_int ? H5T_INTEGER
                                                      : H5T_FLOAT));
}

/* 1 if the values of the dataset are in the file itself: not in external
 * raw files, nor a virtual dataset mapping others (a snapshot is one file
 * and is read as nothing more). */
static int stored_inside(hid_t set) {
  const hid_t dcpl = H5Dget_create_plist(set);
  if (dcpl < 0)
    return 0;
  const H5D_layout_t layout = H5Pget_layout(dcpl);
  const int external = H5Pget_external_count(dcpl);
  H5Pclose(dcpl);
  return external == 0 && (layout == H5D_CONTIGUOUS ||
                           layout == H5D_CHUNKED || layout == H5D_COMPACT);
}

/* Opens dataset `name` if it is one stored in the file (not a link to
 * another), or reports why not. */
static hid_t open_dataset(const struct restart_snapshot *s,
                          const struct io_field *f) {
  const hid_t file = (hid_t)s->file;
  if (H5Lexists(file, f->name, H5P_DEFAULT) <= 0) {
    dataset_error(s, f->name, "is missing", f->is_int);
    return -1;
  }
  if (stored_object(file, f->name) != H5I_DATASET) {
    dataset_error(s, f->name, "is not a dataset stored in the file",
                  f->is_int);
    return -1;
  }
  const hid_t set = H5Dopen2(file, f->name, H5P_DEFAULT);
  if (set < 0) {
    dataset_error(s, f->name, "cannot be opened", f->is_int);
    return -1;
  }
  if (!stored_inside(set)) {
    dataset_error(s, f->name, "keeps its values in other files", f->is_int);
    H5Dclose(set);
    return -1;
  }
  return set;
}

/* The length of dataset f, or -1 (reported). */
static long long dataset_length(const struct restart_snapshot *s,
                                const struct io_field *f) {
  const hid_t set = open_dataset(s, f);
  if (set < 0)
    return -1;
  const hid_t space = H5Dget_space(set);
  const hid_t type = H5Dget_type(set);
  hsize_t dims[1] = {0};
  const int rank = space >= 0 ? H5Sget_simple_extent_ndims(space) : -1;
  const H5T_class_t cls = type >= 0 ? H5Tget_class(type) : H5T_NO_CLASS;
  long long length = -1;
  char problem[96];
  if (rank != 1) {
    snprintf(problem, sizeof problem, "has %d dimensions", rank);
    dataset_error(s, f->name, rank < 0 ? "cannot be read" : problem,
                  f->is_int);
  } else if (cls != (f->is_int ? H5T_INTEGER : H5T_FLOAT)) {
    snprintf(problem, sizeof problem, "holds %s", class_name(cls));
    dataset_error(s, f->name, problem, f->is_int);
  } else if (H5Sget_simple_extent_dims(space, dims, NULL) == 1) {
    length = (long long)dims[0];
  } else {
    dataset_error(s, f->name, "cannot be read", f->is_int);
  }
  if (type >= 0)
    H5Tclose(type);
  if (space >= 0)
    H5Sclose(space);
  H5Dclose(set);
  return length;
}

/* The length most of the datasets share (the first such, on a tie). */
static long long common_length(const long long *length, int count,
                               int *which) {
  int best = 0;
  *which = -1;
  for (int k = 0; k < count; k++) {
    int agree = 0;
    for (int j = 0; j < count; j++)
      agree += length[k] >= 0 && length[j] == length[k];
    if (agree > best) {
      best = agree;
      *which = k;
    }
  }
  return *which < 0 ? -1 : length[*which];
}

/* The particle count: the common length of every dataset a run reads,
 * which the attribute n must repeat. */
static int check_datasets(struct restart_snapshot *s) {
  struct particles none;
  memset(&none, 0, sizeof none);
  const int total = io_field_count();
  struct io_field field[total];
  long long length[total];
  int count = 0, rc = 0;
  for (int k = 0; k < total; k++) {
    field[count] = io_field_of(&none, k);
    if (field[count].exact)
      continue; /* the exact solution: written, never read */
    length[count] = dataset_length(s, &field[count]);
    rc |= length[count] < 0;
    count++;
  }
  int which;
  const long long n = common_length(length, count, &which);
  if (n < 0)
    return -1;
  const char *name = field[which].name;
  for (int k = 0; k < count; k++) {
    char problem[160];
    snprintf(problem, sizeof problem, "has %lld values where '%s' has %lld",
             length[k], name, n);
    if (length[k] >= 0 && length[k] != n)
      rc = dataset_error(s, field[k].name, problem, field[k].is_int);
  }
  int entries;
  const int nmax_max = (int)params_table(&entries)[params_find("nmax")].max;
  if (n == 0)
    rc = error_report_item(s->path, "dataset", name,
                           "is empty (expected one value per particle)");
  else if (n > nmax_max)
    rc = error_report_item(s->path, "dataset", name,
                           "has %lld values (expected at most %d particles)",
                           n, nmax_max);
  if (rc != 0)
    return -1;
  s->n = (int)n;
  struct attr_value a;
  const char *expected = "the particle count, the datasets' length";
  if (root_attr(s, "n", H5T_INTEGER, expected, &a) != 0)
    return -1;
  if (a.integer != n)
    return error_report_item(s->path, "attribute", "n",
                             "value %lld is not the datasets' length %lld "
                             "(expected %s)",
                             a.integer, n, expected);
  return 0;
}

/* ---- opening ---- */

static int name_index(struct restart_snapshot *s) {
  const char *base = strrchr(s->path, '/');
  base = base ? base + 1 : s->path;
  char tail[8] = "";
  if (sscanf(base, "snap_%5d.%7s", &s->index, tail) != 2 ||
      strcmp(tail, "h5") != 0 || s->index < 0)
    return error_report("'%s': a restart needs a snap_NNNNN.h5 snapshot",
                        s->path);
  return 0;
}

/* Everything restart_open checks, once the file is open. */
static int check_open(struct restart_snapshot *s, struct params *par) {
  if (read_params(s, par) != 0)
    return -1;
  int rc = read_time(s);
  rc |= read_step(s);
  rc |= read_ndim(s);
  rc |= read_problem(s);
  rc |= read_ledger(s);
  rc |= check_datasets(s);
  return rc ? -1 : 0;
}

/* s as no snapshot: nothing read, no file open. */
static void snapshot_reset(struct restart_snapshot *s) {
  memset(s, 0, sizeof *s);
  s->file = -1;
}

static int open_with(struct restart_snapshot *s, const char *path,
                     hid_t fapl, struct params *par) {
  snapshot_reset(s);
  if (strlen(path) >= sizeof s->path)
    return error_report("'%.500s...': the snapshot's name is too long",
                        path);
  strcpy(s->path, path);
  if (name_index(s) != 0)
    return -1;
  const struct h5_quiet q = quiet_begin();
  const hid_t file = H5Fopen(path, H5F_ACC_RDONLY, fapl);
  int rc = 0;
  if (file < 0) {
    rc = error_report("cannot open snapshot '%s' (expected an HDF5 file "
                      "that sph1d wrote)",
                      path);
  } else {
    s->file = (long long)file;
    rc = check_open(s, par);
  }
  quiet_end(q);
  if (rc != 0)
    restart_close(s);
  return rc;
}

int restart_open(struct restart_snapshot *s, const char *path,
                 struct params *par) {
  return open_with(s, path, H5P_DEFAULT, par);
}

int restart_open_image(struct restart_snapshot *s, const char *name,
                       const void *image, size_t size, struct params *par) {
  snapshot_reset(s);
  if (!image || size == 0) /* no image: HDF5 would open the file on disk */
    return error_report("cannot open snapshot '%s': its image is empty", name);
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  if (fapl < 0 || H5Pset_fapl_core(fapl, 1 << 16, 0) < 0 ||
      H5Pset_file_image(fapl, (void *)image, size) < 0) {
    if (fapl >= 0)
      H5Pclose(fapl);
    return error_report("'%s': cannot make an HDF5 file image", name);
  }
  const int rc = open_with(s, name, fapl, par);
  H5Pclose(fapl);
  return rc;
}

void restart_close(struct restart_snapshot *s) {
  if (s->file >= 0) {
    const struct h5_quiet q = quiet_begin();
    H5Fclose((hid_t)s->file);
    quiet_end(q);
  }
  s->file = -1;
}

/* ---- the snapshot against the parameters in force ---- */

static int check_problem(const struct restart_snapshot *s,
                         const struct params *par) {
  const char *run = problems_get(par->problem)->name;
  if (strcmp(s->problem, run) == 0)
    return 0;
  return error_report_item(s->path, "attribute", "problem",
                           "value '%s' is not the run's problem '%s' (%s; "
                           "expected the problem that wrote the snapshot: a "
                           "restart goes on with it)",
                           s->problem, run,
                           par->origin[params_find("problem")]);
}

/* The run goes on to the next output time, (index + 1) dtout, or tmax:
 * a time at or past it (another dtout, or a renamed file) cannot. */
static int check_schedule(const struct restart_snapshot *s,
                          const struct params *par) {
  const double next = (s->index + 1) * par->dtout;
  if (s->time >= par->tmax || s->time < next)
    return 0;
  return error_report_item(s->path, "attribute", "time",
                           "value %.17g is not before the next output time "
                           "%.17g of snap_%05d (expected a time before "
                           "(%d + 1) dtout, dtout = %g from %s)",
                           s->time, next, s->index, s->index, par->dtout,
                           par->origin[params_find("dtout")]);
}

static int check_room(const struct restart_snapshot *s,
                      const struct params *par, const struct particles *p) {
  if (s->n <= p->capacity)
    return 0;
  return error_report_key(par->origin[params_find("nmax")], "nmax",
                          "value %d is too small for the %d particles of "
                          "'%s' (set nmax=auto, or nmax=%d or more)",
                          p->capacity, s->n, s->path, s->n + 64);
}

/* ---- the particles' values ---- */

enum value_rule {
  FINITE,      /* any finite number */
  POSITIVE,    /* finite and > 0 */
  NONNEGATIVE, /* finite and >= 0 */
  POSITION,    /* finite, in order, in the domain if it has ghosts */
  KIND,        /* an enum particle_type */
  IDENTITY     /* distinct ids in [0, n) */
};

/* The datasets with more than FINITE to check; every other double is
 * checked to be finite. u >= 0: an adiabatic gas may be cold (Noh, Sedov),
 * as the health check allows. */
static const struct {
  const char *name;
  enum value_rule rule;
} RULES[] = {
    {"x", POSITION},     {"m", POSITIVE},        {"h", POSITIVE},
    {"rho", POSITIVE},   {"u", NONNEGATIVE},     {"vsig", NONNEGATIVE},
    {"alpha", NONNEGATIVE}, {"type", KIND},      {"id", IDENTITY},
};

static enum value_rule rule_of(const char *name) {
  for (size_t k = 0; k < sizeof RULES / sizeof RULES[0]; k++)
    if (strcmp(RULES[k].name, name) == 0)
      return RULES[k].rule;
  return FINITE;
}

/* What the reader needs to name a particle: its ids, once they passed. */
struct value_check {
  const struct restart_snapshot *s;
  const struct params *par;
  const struct particles *p;
  int ids_ok;
};

static int value_error(const struct value_check *c, const char *name, int i,
                       double value, const char *expected) {
  char who[64];
  if (c->ids_ok)
    snprintf(who, sizeof who, "particle id %d", c->p->id[i]);
  else
    snprintf(who, sizeof who, "the particle at index %d", i);
  return error_report_item(c->s->path, "dataset", name,
                           "%s has %s = %.17g (expected %s)", who, name,
                           value, expected);
}

static int check_numbers(const struct value_check *c, const char *name,
                         const double *v, enum value_rule rule) {
  const char *expected[] = {"a finite number", "a finite number > 0",
                            "a finite number >= 0"};
  for (int i = 0; i < c->s->n; i++) {
    const int ok = isfinite(v[i]) && (rule != POSITIVE || v[i] > 0.0) &&
                   (rule != NONNEGATIVE || v[i] >= 0.0);
    if (!ok)
      return value_error(c, name, i, v[i], expected[rule]);
  }
  return 0;
}

/* Finite; in increasing order, as sph1d writes them; and within
 * [xmin, xmax] when the run has ghosts (a periodic box or walls), which
 * need every particle inside. Open ends let particles leave. */
static int check_positions(const struct value_check *c, const double *x) {
  if (check_numbers(c, "x", x, FINITE) != 0)
    return -1;
  const struct params *par = c->par;
  const int periodic = problems_get(par->problem)->periodic;
  const int ghosts = periodic || par->boundary == BOUNDARY_WALL;
  char expected[160];
  snprintf(expected, sizeof expected,
           "a position in the domain [%g, %g]: the run has %s", par->xmin,
           par->xmax, periodic ? "a periodic box" : "walls");
  for (int i = 0; i < c->s->n; i++) {
    if (ghosts && !(x[i] >= par->xmin && x[i] <= par->xmax))
      return value_error(c, "x", i, x[i], expected);
    if (i > 0 && x[i] < x[i - 1]) {
      snprintf(expected, sizeof expected,
               "positions in increasing order, as sph1d writes them: the "
               "particle before it has x = %.17g",
               x[i - 1]);
      return value_error(c, "x", i, x[i], expected);
    }
  }
  return 0;
}

static int check_kinds(const struct value_check *c, const int *type) {
  for (int i = 0; i < c->s->n; i++)
    if (type[i] < 0 || type[i] >= PARTICLE_TYPE_COUNT)
      return value_error(c, "type", i, type[i],
                         "0 for gas or 1 for a boundary particle");
  return 0;
}

/* The ids of the set-up: each of 0 ... n-1 once. */
static int check_ids(struct value_check *c, const int *id) {
  const int n = c->s->n;
  unsigned char *seen = calloc((size_t)n, 1);
  if (!seen)
    return error_report("out of memory checking the ids of '%s'",
                        c->s->path);
  int rc = 0;
  for (int i = 0; i < n && rc == 0; i++) {
    if (id[i] < 0 || id[i] >= n || seen[id[i]])
      rc = value_error(c, "id", i, id[i],
                       "distinct ids in [0, n), each particle's index at "
                       "set-up");
    else
      seen[id[i]] = 1;
  }
  free(seen);
  c->ids_ok = rc == 0;
  return rc;
}

static int check_field(struct value_check *c, const struct io_field *f) {
  const enum value_rule rule = rule_of(f->name);
  switch (rule) {
  case POSITION:
    return check_positions(c, f->array);
  case KIND:
    return check_kinds(c, f->array);
  case IDENTITY:
    return 0; /* first of all, by check_values */
  default:
    return f->is_int ? 0 : check_numbers(c, f->name, f->array, rule);
  }
}

/* The state's pressure and sound speed through the equation of state,
 * which the snapshot does not give the run (it recomputes them). */
static int check_eos(const struct value_check *c) {
  const struct health_failure f = health_check(c->par, c->p);
  if (f.index < 0)
    return 0;
  return error_report("%s: particle id %d: its rho and u give %s = %g "
                      "(eos = %s; expected finite, and >= 0 for P and cs)",
                      c->s->path, f.id, f.quantity, f.value,
                      c->par->eos == EOS_ADIABATIC ? "adiabatic"
                                                   : "isothermal");
}

static int check_values(const struct restart_snapshot *s,
                        const struct params *par, struct particles *p) {
  struct value_check c = {s, par, p, 0};
  if (check_ids(&c, p->id) != 0)
    return -1;
  int rc = 0;
  for (int k = 0; k < io_field_count(); k++) {
    const struct io_field f = io_field_of(p, k);
    if (f.array && check_field(&c, &f) != 0)
      rc = -1;
  }
  return rc == 0 ? check_eos(&c) : -1;
}

static int read_dataset(const struct restart_snapshot *s,
                        const struct io_field *f) {
  const hid_t set = H5Dopen2((hid_t)s->file, f->name, H5P_DEFAULT);
  const hid_t mem = f->is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
  const int ok = set >= 0 && H5Dread(set, mem, H5S_ALL, H5S_ALL,
                                     H5P_DEFAULT, f->array) >= 0;
  if (set >= 0)
    H5Dclose(set);
  return ok ? 0 : dataset_error(s, f->name, "cannot be read", f->is_int);
}

int restart_read(struct restart_snapshot *s, const struct params *par,
                 struct particles *p) {
  if (s->file < 0)
    return error_report("'%s': the snapshot is not open", s->path);
  if (check_problem(s, par) != 0 || check_schedule(s, par) != 0 ||
      check_room(s, par, p) != 0)
    return -1;
  const struct h5_quiet q = quiet_begin();
  p->n = s->n;
  p->nghost = 0;
  int rc = 0;
  for (int k = 0; k < io_field_count() && rc == 0; k++) {
    const struct io_field f = io_field_of(p, k);
    if (f.array)
      rc = read_dataset(s, &f);
  }
  quiet_end(q);
  return rc == 0 ? check_values(s, par, p) : -1;
}
