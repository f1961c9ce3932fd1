"""Numbers of steps 1-8 (tex/setup.tex), from the wave run (runs/wave)."""

from __future__ import annotations

import math

import numpy as np

from emit import VERBATIM_WIDTH, Emit, esc, fix, pct, plain, sci, tt
from sph1d import wave_theory


def texts(e: Emit) -> None:
    """Steps 1-3: the head of the wave's log, its set-up lines, the ASCII snapshot's head."""
    lines = e.inp.text_lines("runs/logs/wave.log")
    e.listing("wave-banner", lines[:12])
    e.listing("wave-setup", [s for s in lines if s.lstrip().startswith(("set-up:", "done:"))])
    e.put("step1", shown=len(lines[:12]), lines=len(lines))
    lines = e.inp.text_lines("runs/wave/snap_00000.dat")
    e.listing("wave-dat", lines[:4])
    e.put("step3", lines=len(lines), width=VERBATIM_WIDTH,
          cols=len(lines[0].lstrip("#").split()) if lines else 0)


def initial(e: Emit) -> None:
    """Steps 2-7: the wave's first snapshot against its parameters."""
    s = e.inp.snap("wave", 0)
    par, x, dx, a = s.params, s["x"], np.diff(s["x"]), s["a"]
    rho0, cs, hfac = float(par["rho0"]), float(s.attrs["cs"]), float(s.attrs["hfac"])
    length = float(par["xmax"]) - float(par["xmin"])
    ratio = float(np.mean(s["rho"])) / rho0
    lattice = wave_theory.lattice_density(int(s.attrs["n"]), hfac, length, rho0) / rho0
    scale = 2 * math.pi / length * cs * float(par["amplitude"]) * cs  # omega A
    amax = float(np.max(np.abs(a)))
    e.put("step2", n=s.attrs["n"], nmax=par["nmax"], xmin=par["xmin"], xmax=par["xmax"],
          rho0=par["rho0"], x0=sci(x[0], 4), x1=sci(x[-1], 4), dxmin=sci(dx.min(), 6),
          dxmax=sci(dx.max(), 6), mmin=sci(s["m"].min(), 6), mmax=sci(s["m"].max(), 6),
          hdx=sci(np.mean(s["h"]) / np.mean(dx), 5), amp=sci(par["amplitude"], 3),
          vmax=sci(np.max(np.abs(s["v"])) / cs, 4))
    e.val("step3.time", sci(s.time, 3))
    e.table("wave-datasets", ["dataset", "units", "description"],
            [[tt(k), esc(s.units.get(k, "")), esc(s.descriptions.get(k, ""))] for k in s.data],
            align="llp{0.5\\linewidth}")
    e.put("step4", ratio=fix(ratio, 10), lattice=fix(lattice, 10), diff=sci(ratio - lattice, 2),
          spread=sci(np.ptp(s["rho"]) / rho0, 2), hfac=sci(hfac, 3), excess=pct(ratio - 1, 3))
    e.put("step6", cs=plain(cs), csmin=sci(s["cs"].min(), 6), csmax=sci(s["cs"].max(), 6),
          dev=sci(np.max(np.abs(s["P"] - cs * cs * s["rho"])), 2))
    e.put("step7", amax=sci(amax, 2), mean=sci(np.mean(a), 2), range=sci(np.ptp(a), 2),
          scale=sci(scale, 3), ratio=sci(amax / scale, 2), ok=amax < 1e-6 * scale)


def evolution(e: Emit) -> None:
    """Steps 5 and 8: the momentum, the particles' range and the times of the wave run."""
    s, last, ev = e.inp.snap("wave", 0), e.inp.snap("wave", -1), e.inp.ev("wave")
    par, rho = s.params, s["rho"]
    scale = float(par["rho0"]) * float(par["amplitude"]) * float(s.attrs["cs"]) * \
        (float(par["xmax"]) - float(par["xmin"]))  # rho0 A L
    e.put("step5", first=sci(rho[0] - rho[len(rho) // 2], 2), scale=sci(scale, 1),
          last=sci(rho[-1] - rho[len(rho) // 2], 2), px=sci(np.max(np.abs(ev["px"])), 2),
          t=sci(last.time, 3), xmin=sci(last["x"].min(), 4), xmax=sci(last["x"].max(), 4))
    times = np.array([e.inp.snap("wave", i).time for i in range(len(e.inp.snapshots("wave")))])
    dtout, dt = float(par["dtout"]), ev["dt"][1:]
    e.put("step8", ccour=par.get("ccour", "n/a"), dtout=plain(dtout), snaps=len(times),
          dev=sci(np.max(np.abs(times - dtout * np.arange(len(times)))), 2),
          steps=e.inp.run_json("wave").get("steps", "n/a"), dtmin=sci(dt.min(), 4), dtmax=sci(dt.max(), 4))


PARTS = [texts, initial, evolution]
