#!/usr/bin/env python3
"""An animation of a run's snapshots, with the exact solution where the
snapshots carry one (their exact_* datasets).

Usage: movie.py OUTDIR --out FILE_WITHOUT_SUFFIX [--fps 20]

A shock tube gets panels of rho, v, P and u against x; the wave v and rho
against x, with the kinetic-energy series of ev.txt filling in below. The
time is in the title. Writes FILE.mp4 through ffmpeg (when it is on the
PATH) and FILE.gif (Pillow) always.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402

from sph1d.plotting import run_and_report  # noqa: E402
from sph1d.snapshots import (ev_column, gas_mask, list_snapshots, load_ev,  # noqa: E402
                             load_snapshot, run_name)

# (dataset, axis label, whether the exact solution is drawn). The wave's
# exact density is left out: the lattice's density offset of the kernel sum
# (about 2e-3 at h = 1.2 dx) is larger than the wave's own 1e-4.
SHOCK_PANELS = (("rho", r"$\rho$ [code mass / code length]", True),
                ("v", "$v$ [code velocity]", True),
                ("P", "$P$ [code mass code velocity$^2$ / code length]", True),
                ("u", "$u$ [code velocity$^2$]", True))
WAVE_PANELS = (("v", "$v$ [code velocity]", True),
               ("rho", r"$\rho$ [code mass / code length]", False))


def limits(values: list[np.ndarray]) -> tuple[float, float]:
    """Axis limits holding every frame's values, with a margin."""
    lo, hi = min(float(np.min(v)) for v in values), max(float(np.max(v)) for v in values)
    pad = 0.05 * (hi - lo) if hi > lo else 0.05 * max(abs(hi), 1.0)
    return lo - pad, hi + pad


def movie(outdir: Path, out: Path, fps: int) -> list[Path]:
    """The animation of outdir's snapshots; returns the files written."""
    snaps = [load_snapshot(p) for p in list_snapshots(outdir)]
    if len(snaps) < 2:
        raise ValueError(f"{outdir}: {len(snaps)} snapshot(s); a movie needs at least 2")
    wave = str(snaps[0].attrs.get("problem", "")) == "wave"
    panels = WAVE_PANELS if wave else SHOCK_PANELS
    rows = 3 if wave else 2
    fig = plt.figure(figsize=(10.0, 7.5))
    axes = ([fig.add_subplot(rows, 1, k + 1) for k in range(2)] if wave
            else [fig.add_subplot(2, 2, k + 1) for k in range(4)])
    x_lim = limits([s["x"] for s in snaps])
    particles, exact = [], []
    exact_label = "exact (linear, inviscid)" if wave else "exact"
    for ax, (name, label, _) in zip(axes, panels):
        ax.set_xlim(*x_lim)
        ax.set_ylim(*limits([s[name][gas_mask(s)] for s in snaps]))
        ax.set_xlabel("$x$ [code length]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        exact.append(ax.plot([], [], "k-", lw=1.0, label=exact_label)[0])
        particles.append(ax.plot([], [], ".", ms=2.5, color="tab:blue", label="SPH gas")[0])
    axes[0].legend(loc="upper right", fontsize="small")
    ke_line = None
    if wave:
        ev = load_ev(outdir)
        t_ev, ke = ev_column(ev, "t", outdir), ev_column(ev, "ekin", outdir)
        ax_ke = fig.add_subplot(rows, 1, 3)
        ax_ke.set_xlim(0.0, float(t_ev[-1]))
        ax_ke.set_ylim(0.0, 1.05 * float(np.max(ke)))
        ax_ke.set_xlabel("$t$ [code time]")
        ax_ke.set_ylabel("kinetic energy [code energy]")
        ax_ke.grid(alpha=0.3)
        ke_line = ax_ke.plot([], [], "-", lw=0.8, color="tab:red")[0]
    title = fig.suptitle("")
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.95))

    def draw(k: int) -> list:
        s = snaps[k]
        gas = gas_mask(s)
        order = np.argsort(s["x"])
        for (name, _, with_exact), dots, line in zip(panels, particles, exact):
            dots.set_data(s["x"][gas], s[name][gas])
            if with_exact and s.exact is not None:
                line.set_data(s["x"][order], getattr(s.exact, name)[order])
        if ke_line is not None:
            upto = t_ev <= s.time
            ke_line.set_data(t_ev[upto], ke[upto])
        title.set_text(f"{run_name(outdir)}: t = {s.time:.4f} [code time], "
                       f"snapshot {k} of {len(snaps) - 1}")
        return particles + exact + [title]

    anim = animation.FuncAnimation(fig, draw, frames=len(snaps), blit=False)
    out.parent.mkdir(parents=True, exist_ok=True)
    written = []
    if shutil.which("ffmpeg"):
        anim.save(out.with_suffix(".mp4"), writer=animation.FFMpegWriter(fps=fps), dpi=90)
        written.append(out.with_suffix(".mp4"))
    anim.save(out.with_suffix(".gif"), writer=animation.PillowWriter(fps=fps), dpi=60)
    written.append(out.with_suffix(".gif"))
    for k in (0, len(snaps) // 2, len(snaps) - 1):  # stills of the start, middle and end
        draw(k)
        fig.savefig(out.parent / f"{out.name}_frame{k:03d}.png", dpi=80)
        written.append(out.parent / f"{out.name}_frame{k:03d}.png")
    plt.close(fig)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", type=Path)
    parser.add_argument("--out", type=Path, required=True, help="file name without suffix")
    parser.add_argument("--fps", type=int, default=20)
    args = parser.parse_args(argv)
    return run_and_report("movie.py", lambda: movie(args.outdir, args.out, args.fps))


if __name__ == "__main__":
    sys.exit(main())
