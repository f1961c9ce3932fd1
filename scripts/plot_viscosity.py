#!/usr/bin/env python3
"""Spec step 20: the effect of the viscosity parameters on the Sod shock.

Usage: plot_viscosity.py --runs OUTDIR [OUTDIR ...] --labels L [L ...] --figdir DIR
                         [--time T] [--name NAME]

Overlays the runs (e.g. alpha = beta = 0; alpha = 0, beta = 2; alpha = 1,
beta = 2) on the exact solution: density, velocity and pressure across the
tube, and zoom panels on the post-shock region between the contact and the
shock, where an under-damped shock rings: velocity with a y-range that holds
every run, and velocity and pressure with a y-range that leaves out the
noisiest run (largest mean |v - exact_v| there), so that the smaller ringing
of the others is visible. Each zoom lists every run's mean error there. The
contact and shock positions come from the exact solution (`sph1d exact`) via
shock_regions.find_waves; the zoom's y-range from the runs' own values in
that region. The legend gives each run's stored L1 errors.

All runs are compared at one time: --time T, or by default the latest time
for which every run has a snapshot. A run that failed (crash_*.h5 present)
ends early; the figure is then drawn at its last snapshot time, the title
says so, and a warning names the run.

Writes DIR/NAME.png and .pdf (NAME defaults to sod_viscosity).
"""

from __future__ import annotations

import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from plot_shock import axis_label, eos_text  # noqa: E402
from sph1d.core import exact_grid  # noqa: E402
from sph1d.plotting import run_and_report, run_labels, runs_arguments, save_figure  # noqa: E402
from sph1d.shocks import band_halfwidth, find_waves  # noqa: E402
from sph1d.snapshots import (Snapshot, crash_files, gas_mask, list_snapshots,  # noqa: E402
                             load_snapshot, snapshot_at)

DEFAULT_NAME = "sod_viscosity"
FULL_PANELS = ("rho", "v", "P")
ZOOM_PANELS = ("v", "v", "P")
ZOOM_MARGIN = 0.15  # zoom x-window extends this fraction of (shock - contact) each side
ZOOM_BAND_H = 3.0  # y-range from particles this many mean h inside contact and shock
ZOOM_PERCENTILES = (1.0, 99.0)  # robust y-range of the runs' values in the zoom
ZOOM_PAD = 0.12  # fractional padding of the zoom y-range
MARKERS = ("o", "s", "^", "D", "v", "P")
MARKER_SIZES = (2.6, 2.4, 2.8, 2.4, 2.8, 2.8)
NAMES = {"rho": "density", "v": "velocity", "P": "pressure"}
SAME_PROBLEM_PARAMS = ("problem", "eos", "gamma", "cs", "xmin", "xmax",
                       "rhol", "vl", "pl", "rhor", "vr", "pr")


def check_same_problem(snaps: list[Snapshot]) -> None:
    """All runs must solve the same Riemann problem (one exact solution)."""
    ref = snaps[0]
    for s in snaps[1:]:
        for key in SAME_PROBLEM_PARAMS:
            if key in ref.params and s.params.get(key) != ref.params[key]:
                raise ValueError(f"{s.path}: /params {key} = {s.params.get(key)!r} but "
                                 f"{ref.path} has {ref.params[key]!r}; the runs must share "
                                 "the initial states to be drawn on one exact solution")


def common_time(outdirs: list[Path]) -> float:
    """Latest time for which every run has a snapshot; warns about short runs."""
    finals = {d: load_snapshot(list_snapshots(d)[-1]).time for d in outdirs}
    t = min(finals.values())
    for d, tf in finals.items():
        if tf > t:
            continue
        crashes = crash_files(d)
        if crashes or any(other > tf for other in finals.values()):
            why = f"failed ({crashes[-1].name} present)" if crashes else "ended early"
            warnings.warn(f"{d}: the run {why}; its last snapshot is at t = {tf:g}, "
                          f"so all runs are compared at t = {t:g}", stacklevel=2)
    return t


def short_runs_note(outdirs: list[Path], labels: list[str]) -> str:
    """Title note naming the runs that failed (crash_*.h5) and when."""
    notes = []
    for d, label in zip(outdirs, labels):
        crashes = crash_files(d)
        if crashes:
            tmax = float(load_snapshot(list_snapshots(d)[0]).param("tmax"))
            notes.append(f"the {label} run failed at t = {load_snapshot(crashes[-1]).time:.4g}"
                         f" < tmax = {tmax:g}")
    return ("\n(" + "; ".join(notes) + ": all runs shown at its last snapshot)") if notes else ""


def zoom_window(snap: Snapshot, grid: dict[str, np.ndarray]) -> tuple[float, float, float, float]:
    """(x_lo, x_hi, x_contact, x_shock): the post-shock region between the
    contact and the shock right of it, from the exact solution's structure."""
    waves = find_waves(grid)
    contacts = [w.centre for w in waves if w.kind == "contact"]
    shocks = [w.centre for w in waves if w.kind == "shock"]
    if not shocks:
        raise ValueError(f"{snap.path}: the exact solution has no shock to zoom on")
    x_shock = shocks[-1]
    left_of_shock = [x for x in contacts if x < x_shock]
    if left_of_shock:
        x_contact = left_of_shock[-1]
    else:  # isothermal: no contact; start at the fan tail
        x_contact = max(w.x_hi for w in waves if w.x_hi < x_shock)
    margin = ZOOM_MARGIN * (x_shock - x_contact)
    return x_contact - margin, x_shock + margin, x_contact, x_shock


def inner_mask(snap: Snapshot, x_in: tuple[float, float]) -> np.ndarray:
    """Gas particles strictly inside x_in."""
    return gas_mask(snap) & (snap["x"] > x_in[0]) & (snap["x"] < x_in[1])


def local_l1(snap: Snapshot, name: str, x_in: tuple[float, float]) -> float:
    """mean |SPH - exact_*| of the gas particles inside x_in (the plateau)."""
    sel = inner_mask(snap, x_in)
    if not np.any(sel):
        raise ValueError(f"{snap.path}: no gas particle between x = {x_in[0]:g} and {x_in[1]:g}")
    return float(np.mean(np.abs(snap[name][sel] - snap[f"exact_{name}"][sel])))


def zoom_ylim(snaps: list[Snapshot], name: str, x_in: tuple[float, float],
              exact_value: float) -> tuple[float, float]:
    """Robust y-range of the runs' gas values inside x_in, and the exact value."""
    allv = np.concatenate([np.asarray([exact_value])] +
                          [s[name][inner_mask(s, x_in)] for s in snaps])
    lo, hi = np.percentile(allv, ZOOM_PERCENTILES)
    lo, hi = min(lo, exact_value), max(hi, exact_value)
    pad = ZOOM_PAD * max(hi - lo, 1e-3 * abs(exact_value))
    return lo - pad, hi + pad


def run_legend(label: str, snap: Snapshot) -> str:
    """'label: L1 rho ..., v ..., P ...' from the stored attributes."""
    l1 = ", ".join(f"{q} {float(snap.attr(f'L1_{q}')):.2e}" for q in ("rho", "v", "P"))
    return f"{label}   (L1 over the tube: {l1})"


def wrapped_label(snap: Snapshot, name: str) -> str:
    """Axis label with long units moved to a second line."""
    text = axis_label(snap, name)
    return text.replace(" [", "\n[", 1) if len(text) > 32 else text


def _plot_runs(ax: Any, snaps: list[Snapshot], name: str) -> list[Any]:
    handles = []
    for i, s in enumerate(snaps):
        gas = gas_mask(s)
        (h,) = ax.plot(s["x"][gas], s[name][gas], MARKERS[i % len(MARKERS)],
                       ms=MARKER_SIZES[i % len(MARKERS)], color=f"C{i}", ls="none",
                       mfc="none" if i % 2 else f"C{i}", mew=0.7, alpha=0.85, zorder=2 + i)
        handles.append(h)
    return handles


def _zoom_panel(ax: Any, snaps: list[Snapshot], labels: list[str], grid: dict[str, np.ndarray],
                name: str, window: tuple[float, float, float, float],
                x_in: tuple[float, float], range_from: list[int]) -> None:
    """Zoom on the post-shock region; y-range from the runs listed in range_from."""
    x_lo, x_hi, x_c, x_s = window
    ax.plot(grid["x"], grid[name], "k-", lw=1.0, zorder=10)
    _plot_runs(ax, snaps, name)
    ax.set_xlim(x_lo, x_hi)
    i_mid = int(np.argmin(np.abs(grid["x"] - 0.5 * (x_c + x_s))))
    ax.set_ylim(*zoom_ylim([snaps[i] for i in range_from], name, x_in, float(grid[name][i_mid])))
    for xv, what in ((x_c, "contact"), (x_s, "shock")):
        ax.axvline(xv, color="0.4", ls=":", lw=1.0)
        ax.annotate(what, (xv, 1.0), xycoords=("data", "axes fraction"), xytext=(2, -10),
                    textcoords="offset points", fontsize="small", color="0.3")
    rows = [f"{lab}: {local_l1(s, name, x_in):.2e}" for lab, s in zip(labels, snaps)]
    text = ax.text(0.0, -0.19, f"mean |{name} $-$ exact| for x in [{x_in[0]:.3f}, {x_in[1]:.3f}]"
                   f"\n(contact, shock $\\pm${ZOOM_BAND_H:g} mean h left out):\n" + "\n".join(rows),
                   transform=ax.transAxes, fontsize="small", va="top", ha="left")
    text.set_in_layout(False)
    left_out = [labels[i] for i in range(len(snaps)) if i not in range_from]
    scope = f"\ny-range fitted to all runs but {', '.join(left_out)}" if left_out \
        else "\ny-range fitted to all runs"
    ax.set_title(f"zoom on the post-shock {NAMES[name]} (shaded above){scope}",
                 fontsize="medium")


def plot_viscosity(snaps: list[Snapshot], labels: list[str], grid: dict[str, np.ndarray],
                   note: str) -> plt.Figure:
    """Top row: rho, v, P across the tube. Bottom row: zooms on the post-shock
    region of v (all runs), v (without the noisiest run) and P (ditto)."""
    fig, axes = plt.subplots(2, 3, figsize=(16.0, 10.0))
    ref = snaps[-1]
    window = zoom_window(ref, grid)
    x_lo, x_hi, x_c, x_s = window
    x_in = (x_c + band_halfwidth(ref, x_c, ZOOM_BAND_H), x_s - band_halfwidth(ref, x_s, ZOOM_BAND_H))
    handles: list[Any] = []
    for ax, name in zip(axes[0], FULL_PANELS):
        (hx,) = ax.plot(grid["x"], grid[name], "k-", lw=1.0, zorder=10, label="exact")
        handles = _plot_runs(ax, snaps, name) + [hx]
        ax.axvspan(x_lo, x_hi, color="0.85", alpha=0.5, lw=0, zorder=0)
        ax.set_title(f"{NAMES[name]} across the tube", fontsize="medium")
    everyone = list(range(len(snaps)))
    noisiest = int(np.argmax([local_l1(s, "v", x_in) for s in snaps]))
    quiet = [i for i in everyone if i != noisiest] or everyone
    for ax, name, range_from in zip(axes[1], ZOOM_PANELS, (everyone, quiet, quiet)):
        _zoom_panel(ax, snaps, labels, grid, name, window, x_in, range_from)
    for ax, name in zip(axes.flat, FULL_PANELS + ZOOM_PANELS):
        ax.set_xlabel(axis_label(ref, "x"))
        ax.set_ylabel(wrapped_label(ref, name))
        ax.grid(alpha=0.3)
    fig.suptitle(f"Shock tube ({eos_text(ref)}), viscosity settings (spec step 20): "
                 f"t = {ref.time:.6g} "
                 f"[code time]{note}")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.subplots_adjust(hspace=0.45, bottom=0.22)
    legend_labels = [run_legend(lab, s) for lab, s in zip(labels, snaps)] + \
        ["exact solution (sph1d exact)"]
    fig.legend(handles, legend_labels, loc="lower center", ncol=2, fontsize="small",
               frameon=False, markerscale=2.0)
    return fig


def make_figure(outdirs: list[Path], labels: list[str], figdir: Path, time: float | None,
                name: str) -> list[Path]:
    """Load the runs at one time, draw, save; return the files written."""
    if len(labels) != len(outdirs):
        raise ValueError(f"--labels has {len(labels)} names for {len(outdirs)} runs")
    t = common_time(outdirs) if time is None else time
    snaps = [snapshot_at(d, t) for d in outdirs]
    check_same_problem(snaps)
    grid = exact_grid(outdirs[-1], snaps[-1].time)
    fig = plot_viscosity(snaps, labels, grid, short_runs_note(outdirs, labels))
    written = save_figure(fig, figdir / name)
    plt.close(fig)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = runs_arguments("Sod runs with different viscosity parameters against the "
                            "exact solution.", DEFAULT_NAME)
    parser.add_argument("--time", type=float, default=None,
                        help="snapshot time (default: latest time all runs have)")
    args = parser.parse_args(argv)
    labels = run_labels(args)
    return run_and_report("plot_viscosity.py", lambda: make_figure(
        args.runs, labels, args.figdir, args.time, args.name))


if __name__ == "__main__":
    sys.exit(main())
