#!/usr/bin/env python3
"""Profiles of the final snapshot of an sph1d shock-tube run (spec steps 15, 19).

Usage: plot_shock.py OUTDIR [--figdir DIR] [--label TEXT]

Draws rho, v, P and u (isothermal runs: the Mach number v/c_s instead of u,
which the isothermal core does not evolve) against x on a 2x2 grid: gas
particles as points, boundary particles in a light marker, and the exact
Riemann solution as a line. The line is the core's own exact solution on a
fine grid (``bin/sph1d exact OUTDIR/params.used t=T``); the L1 errors are the
snapshot's L1_* attributes (mean |SPH - exact| over the gas particles, with
exact_* at the particle positions). Nothing here solves the Riemann problem.

Writes FIGDIR/<run name>_profiles.png and .pdf (FIGDIR defaults to OUTDIR).

The analysis (final_snapshot, exact_grid, gas_mask, ...) is in the package
sph1d; the other shock scripts import the plotting helpers here (axis_label,
eos_text, units_of).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sph1d.core import exact_grid  # noqa: E402
from sph1d.plotting import run_and_report, save_figure  # noqa: E402
from sph1d.shocks import in_l1_window  # noqa: E402
from sph1d.snapshots import (Snapshot, final_snapshot, gas_mask, is_isothermal,  # noqa: E402
                             run_name)

LINE_POINTS = 4001  # exact-solution grid for drawing lines
SYMBOLS = {"x": "$x$", "rho": r"$\rho$", "v": "$v$", "P": "$P$", "u": "$u$",
           "mach": r"$\mathcal{M} = v/c_s$"}
NAMES = {"rho": "density", "v": "velocity", "P": "pressure", "u": "specific internal energy",
         "mach": "Mach number"}
FALLBACK_UNITS = {"x": "code length", "rho": "code mass / code length", "v": "code velocity",
                  "P": "code mass code velocity^2 / code length", "u": "code velocity^2",
                  "mach": "dimensionless"}
GAS_STYLE = {"marker": "o", "ms": 2.2, "ls": "none", "color": "C0"}
BOUNDARY_STYLE = {"marker": "s", "ms": 3.5, "ls": "none", "mfc": "none",
                  "mec": "0.6", "mew": 0.8}
EXACT_STYLE = {"color": "k", "lw": 1.0}


# ---------------------------------------------------------------- helpers --

def eos_text(snap: Snapshot) -> str:
    """'adiabatic eos, gamma = 1.4' or 'isothermal eos, c_s = 1'."""
    if is_isothermal(snap):
        return f"isothermal eos, $c_s$ = {float(snap.attr('cs')):g}"
    return f"{snap.attr('eos')} eos, $\\gamma$ = {float(snap.attr('gamma')):g}"


def units_of(snap: Snapshot, name: str) -> str:
    """Units of dataset `name` from its attribute (fallback: code units table)."""
    return snap.units.get(name) or FALLBACK_UNITS.get(name, "code units")


def axis_label(snap: Snapshot, name: str) -> str:
    """'symbol [units]'."""
    units = FALLBACK_UNITS["mach"] if name == "mach" else units_of(snap, name)
    return f"{SYMBOLS.get(name, name)} [{units}]"


def panel_quantities(snap: Snapshot) -> tuple[str, ...]:
    """rho, v, P and u; for isothermal runs the Mach number instead of u."""
    return ("rho", "v", "P", "mach") if is_isothermal(snap) else ("rho", "v", "P", "u")


def sph_values(snap: Snapshot, name: str) -> np.ndarray:
    """Particle values of `name` ('mach' is v / cs of each particle)."""
    if name == "mach":
        return snap["v"] / snap["cs"]
    return snap[name]


def exact_at_particles(snap: Snapshot, name: str) -> np.ndarray:
    """The snapshot's exact_* values ('mach': exact_v / cs attribute)."""
    if name == "mach":
        return snap["exact_v"] / float(snap.attr("cs"))
    return snap[f"exact_{name}"]


def exact_line(snap: Snapshot, grid: dict[str, np.ndarray], name: str) -> np.ndarray:
    """Exact grid values of `name` ('mach': v / cs attribute)."""
    if name == "mach":
        return grid["v"] / float(snap.attr("cs"))
    return grid[name]


def l1_error(snap: Snapshot, name: str) -> float:
    """L1 of `name`: the stored attribute L1_<name> when the core wrote one,
    else mean |SPH - exact_*| over the gas particles in the L1 window (the
    core's definition)."""
    key = f"L1_{name}"
    if key in snap.attrs:
        return float(snap.attrs[key])
    gas = gas_mask(snap) & in_l1_window(snap)
    return float(np.mean(np.abs(sph_values(snap, name)[gas] - exact_at_particles(snap, name)[gas])))


def l1_text(snap: Snapshot, name: str) -> str:
    """'L1 = ...', saying when the value is not a stored attribute."""
    stored = f"L1_{name}" in snap.attrs
    return f"L1 = {l1_error(snap, name):.3e}" + ("" if stored else " (from exact_*)")


# ------------------------------------------------------------------ figure --

BOUNDARY_KINDS = {"fixed": "held at v = 0", "moving": "moving with their gas"}


def boundary_label(snap: Snapshot, count: int) -> str:
    """The legend of the boundary particles: how they move, how many."""
    kind = str(snap.params.get("boundary", "fixed"))
    return f"boundary particles, {BOUNDARY_KINDS.get(kind, kind)} ({count})"


def l1_window(snap: Snapshot) -> tuple[float, float] | None:
    """The L1 window (attributes L1_xmin, L1_xmax) when it is narrower than
    the domain, else None."""
    if "L1_xmin" not in snap.attrs:
        return None
    lo, hi = float(snap.attrs["L1_xmin"]), float(snap.attrs["L1_xmax"])
    domain = float(snap.params["xmin"]), float(snap.params["xmax"])
    return (lo, hi) if (lo, hi) != domain else None

def plot_profiles(snap: Snapshot, grid: dict[str, np.ndarray], label: str) -> plt.Figure:
    """2x2 profiles of the snapshot with the exact solution."""
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 7.2), sharex=True)
    gas = gas_mask(snap)
    x = snap["x"]
    for ax, name in zip(axes.flat, panel_quantities(snap)):
        y = sph_values(snap, name)
        ax.plot(grid["x"], exact_line(snap, grid, name), **EXACT_STYLE,
                label="exact (sph1d exact)", zorder=3)
        ax.plot(x[gas], y[gas], **GAS_STYLE, label=f"SPH gas ({int(gas.sum())})", zorder=2)
        if (~gas).any():
            ax.plot(x[~gas], y[~gas], **BOUNDARY_STYLE,
                    label=boundary_label(snap, int((~gas).sum())), zorder=1)
        window = l1_window(snap)
        if window:
            for k, edge in enumerate(window):
                ax.axvline(edge, color="0.5", linestyle=":", linewidth=1.0, zorder=0,
                           label="L1 window" if k == 0 else None)
        ax.set_title(f"{NAMES[name]}: {l1_text(snap, name)}", fontsize="medium")
        ax.set_ylabel(axis_label(snap, name))
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(axis_label(snap, "x"))
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize="small",
               frameon=False)
    fig.suptitle(f"{label}: t = {snap.time:.6g} [code time] ({snap.path.name}), "
                 f"{eos_text(snap)}, $\\alpha$ = {float(snap.attr('alpha')):g}, "
                 f"$\\beta$ = {float(snap.attr('beta')):g}")
    fig.tight_layout(rect=(0.0, 0.04, 1.0, 1.0))
    return fig


def make_figure(outdir: Path, figdir: Path, label: str | None) -> list[Path]:
    """Plot the final snapshot of outdir; return the files written."""
    snap = final_snapshot(outdir)
    grid = exact_grid(outdir, snap.time, LINE_POINTS)
    fig = plot_profiles(snap, grid, label or run_name(outdir))
    written = save_figure(fig, figdir / f"{run_name(outdir)}_profiles")
    plt.close(fig)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Final-snapshot profiles of a shock-tube run "
                                     "against the exact Riemann solution.")
    parser.add_argument("outdir", type=Path, metavar="OUTDIR")
    parser.add_argument("--figdir", type=Path, default=None, help="output folder (default OUTDIR)")
    parser.add_argument("--label", default=None, help="run name in the title (default: folder name)")
    args = parser.parse_args(argv)
    return run_and_report("plot_shock.py", lambda: make_figure(
        args.outdir, args.figdir or args.outdir, args.label))


if __name__ == "__main__":
    sys.exit(main())
