#!/usr/bin/env python3
"""Spec step 16: the conservation of the total energy in the Sod runs.

Usage: plot_energy.py --runs OUTDIR [OUTDIR ...] [--labels L [L ...]] --figdir DIR
                      [--name NAME]

Draws |E - E_0|/E_0 against t for each run, with E the column etot of its
ev.txt (the core's sum of m (v^2/2 + u)), on a logarithmic axis; values
below FLOOR (exact conservation, or the first step) are drawn at FLOOR.

Writes DIR/NAME.png and .pdf (NAME defaults to sod_energy).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sph1d.plotting import run_and_report, run_labels, runs_arguments, save_figure  # noqa: E402
from sph1d.snapshots import ev_column, load_ev, run_name  # noqa: E402

DEFAULT_NAME = "sod_energy"
FLOOR = 1e-16  # smallest relative change drawn (log axis)


def relative_change(outdir: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, |E - E_0|/E_0) of a run's ev.txt, without the first row."""
    ev = load_ev(outdir)
    t, etot = ev_column(ev, "t", outdir), ev_column(ev, "etot", outdir)
    if etot[0] == 0.0:
        raise ValueError(f"{outdir}/ev.txt: E_0 = 0, no relative change")
    return t[1:], np.maximum(np.abs(etot[1:] - etot[0]) / abs(etot[0]), FLOOR)


def make_figure(outdirs: list[Path], labels: list[str], figdir: Path, name: str) -> list[Path]:
    """Draw every run's relative energy change; save; return the files written."""
    if len(labels) != len(outdirs):
        raise ValueError(f"--labels has {len(labels)} names for {len(outdirs)} runs")
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    for outdir, label in zip(outdirs, labels):
        t, change = relative_change(outdir)
        ax.semilogy(t, change, label=f"{run_name(outdir)}: {label}")
    ax.set_xlabel("$t$ [code time]")
    ax.set_ylabel("$|E - E_0|/E_0$ [dimensionless]")
    ax.set_title("Total energy of the Sod runs (ev.txt, column etot)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    written = save_figure(fig, figdir / name)
    plt.close(fig)
    return written


def main(argv: list[str] | None = None) -> int:
    args = runs_arguments("Relative change of the total energy of shock-tube runs "
                          "against time.", DEFAULT_NAME).parse_args(argv)
    labels = run_labels(args)
    return run_and_report("plot_energy.py", lambda: make_figure(
        args.runs, labels, args.figdir, args.name))


if __name__ == "__main__":
    sys.exit(main())
