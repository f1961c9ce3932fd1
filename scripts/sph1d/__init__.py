"""sph1d: read and analyse the output of the sph1d core (bin/sph1d).

    import sph1d
    s = sph1d.load("runs/sod/snap_00004.h5")   # a Snapshot
    s.rho, s.exact.rho, s.time, s.params["alpha"], s.L1["rho"]
    sph1d.period("runs/wave")                  # the KE period fit (period.json)
    sph1d.exact("runs/sod.in", 0.2, 101)       # the core's exact solution

Modules, by concept (none imports matplotlib):

- :mod:`sph1d.snapshots`: Snapshot, load, load_snapshot, list_snapshots,
  final_snapshot, load_ev and the small helpers (gas_mask, crash_files, ...);
  checks of a run: energy_change, eos_residuals, smoothing_residual
- :mod:`sph1d.ke_period`: the kinetic-energy fit of a wave run (period), the
  wave's amplitude measured (mode_amplitude) and from the fit (fit_amplitude)
- :mod:`sph1d.wave_theory`: the scheme's linear theory on a lattice
- :mod:`sph1d.shocks`: a shock tube's L1 errors by region of the exact solution,
  its initial states, boundaries, plateau scatter and resolution floor
- :mod:`sph1d.core`: exact solutions from the core (``bin/sph1d exact``)
- :mod:`sph1d.plotting`: save_figure and the plotting scripts' CLI ending
  (not imported by ``import sph1d``)
"""

from __future__ import annotations

from . import core, ke_period, shocks, snapshots, wave_theory
from .core import exact, exact_grid, override_words, read_overrides, sph1d_binary
from .ke_period import analyse, fit_amplitude, fit_ke_period, mode_amplitude, period
from .shocks import boundary_motion, decompose, floor_errors, initial_states, l1_by_region, plateau_rms
from .snapshots import (ExactSolution, Snapshot, energy_change, eos_residuals, final_snapshot,
                        list_snapshots, load, load_ev, load_snapshot, smoothing_residual)

__version__ = "0.1.0"

__all__ = [
    "ExactSolution", "Snapshot", "analyse", "core", "decompose", "exact", "exact_grid",
    "override_words", "read_overrides",
    "final_snapshot", "fit_ke_period", "ke_period", "l1_by_region", "list_snapshots",
    "load", "load_ev", "load_snapshot", "period", "shocks", "snapshots", "sph1d_binary",
    "wave_theory",
    "boundary_motion", "energy_change", "eos_residuals", "fit_amplitude", "floor_errors",
    "initial_states", "mode_amplitude", "plateau_rms", "smoothing_residual",
]
