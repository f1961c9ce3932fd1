/* The files that let SPLASH (Price 2007, PASA 24, 159) plot a shock-tube
 * run's ASCII snapshots with the exact solution at once:
 *   splash -p OUTDIR/splash -multi OUTDIR/snap_*.dat */
#ifndef SPH_SPLASH_H
#define SPH_SPLASH_H

#include "sph/params.h"

/* For a shock tube with ASCII output: OUTDIR/snap.shk and
 * OUTDIR/splash.defaults (splash.c). Nothing for other runs. Returns 0,
 * or -1 with a message. */
int splash_write_files(const struct params *par);

#endif
