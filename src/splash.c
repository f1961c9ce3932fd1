/* SPLASH's side files for a shock tube (splash.h), as its source reads
 * them (danieljprice/splash, src/exact.f90 and src/defaults.f90):
 *  - snap.shk: the left and right states, "rhoL rhoR", "PL PR", "vL vR",
 *    which SPLASH looks for at the data file's name up to its last '_'
 *    (snap_00004.dat -> snap.shk);
 *  - splash.defaults: SPLASH's namelists, every group in the order it
 *    reads them (one it does not find ends its reading): the shock-tube
 *    solution (iexact = 3) with the run's gamma (1 for isothermal) and
 *    diaphragm (xshock = x0), and a page of rho, v, P and u against x. */
#include "sph/splash.h"

#include "sph/io.h"
#include "sph/outdir.h"
#include "sph/problems.h"

#include <stdio.h>

static void write_shk(FILE *f, const void *data) {
  const struct riemann_problem rp = problems_shock_riemann(data);
  fprintf(f, "%.17g %.17g\n", rp.left.rho, rp.right.rho);
  fprintf(f, "%.17g %.17g\n", rp.left.P, rp.right.P);
  fprintf(f, "%.17g %.17g\n", rp.left.v, rp.right.v);
}

static void write_defaults(FILE *f, const void *data) {
  const struct params *par = data;
  const double gamma = par->eos == EOS_ISOTHERMAL ? 1.0 : par->gamma;
  const int x = io_ascii_column("x"), panels[] = {io_ascii_column("rho"),
                                                  io_ascii_column("v"),
                                                  io_ascii_column("P"),
                                                  io_ascii_column("u")};
  fprintf(f, "&dataopts\n/\n&plotopts\n iexact = 3\n/\n");
  /* the exact solution goes on every panel of a page: four on one page */
  fprintf(f, "&pageopts\n nacross = 2\n ndown = 2\n/\n");
  fprintf(f, "&renderopts\n/\n&vectoropts\n/\n&xsecrotopts\n/\n"
             "&powerspecopts\n/\n&exactopts\n/\n");
  fprintf(f, "&exactparams\n gamma_exact = %.17g\n use_gamma_exact = T\n"
             " xshock = %.17g\n/\n",
          gamma, par->x0);
  fprintf(f, "&multi\n nyplotmulti = 4\n multiplotx = %d, %d, %d, %d\n"
             " multiploty = %d, %d, %d, %d\n/\n",
          x, x, x, x, panels[0], panels[1], panels[2], panels[3]);
  fprintf(f, "&shapeopts\n/\n&calcopts\n/\n&animopts\n/\n");
}

int splash_write_files(const struct params *par) {
  if (par->problem != PROBLEM_SHOCKTUBE ||
      !(par->output == OUTPUT_ASCII || par->output == OUTPUT_BOTH))
    return 0;
  return outdir_write_text(par->outdir, "snap.shk", write_shk, par) != 0 ||
                 outdir_write_text(par->outdir, "splash.defaults",
                                   write_defaults, par) != 0
             ? -1
             : 0;
}
