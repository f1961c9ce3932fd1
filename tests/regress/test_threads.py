"""Thread invariance: every pass of a step is an OpenMP loop over whole
blocks, and every particle's sums are gathers in a fixed order, so a run
gives the same bits on any number of threads. Each case runs on 1, 2, 3
and 4 threads, and every dataset of every snapshot, and every row of
ev.txt, must be identical.

The spec's own runs have a few hundred particles, below the size at which
the loops go parallel (PARALLEL_MIN_PARTICLES = 4096 in
include/sph/parallel.h), so the cases are scaled up to about 9e3
particles (35 blocks of 256: 8 or more per thread) for some tens of
steps."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()
PARALLEL_MIN_PARTICLES = 4096
THREADS = (1, 2, 3, 4)

SOD_LARGE = ("runs/sod.in", "dxleft=6e-5", "nmax=10000")  # 9376 particles
CASES = {
    "sod (spec scheme)": (*SOD_LARGE, "tmax=0.0015", "dtout=0.0005"),
    "viscous wave": ("runs/wave_visc.in", "nx=9000", "nmax=9100", "tmax=0.003",
                     "dtout=0.001"),
    # the conductivity's loop is the slowest (about 4x the spec's step)
    "sod gradh alphau cd10 quintic": (*SOD_LARGE, "tmax=0.0005", "dtout=0.00025",
                                      "gradh=1", "alphau=0.5", "avswitch=cd10",
                                      "kernel=quintic"),
}


def run(out: Path, threads: int, param: str, *words: str) -> Path:
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive",
               OMP_DYNAMIC="false")
    subprocess.run([BIN, ROOT / param, f"outdir={out}", *words], check=True,
                   capture_output=True, timeout=600, env=env)
    return out


def contents(out: Path) -> dict[str, bytes]:
    """Every dataset of every snapshot, and ev.txt, as bytes."""
    found = {"ev.txt": (out / "ev.txt").read_bytes()}
    for snap in sorted(out.glob("snap_*.h5")):
        with h5py.File(snap) as f:
            for name, item in f.items():
                if isinstance(item, h5py.Dataset):
                    found[f"{snap.name}/{name}"] = np.ascontiguousarray(item[()]).tobytes()
    return found


@pytest.mark.parametrize("case", list(CASES))
def test_every_field_is_bitwise_the_same_on_1_to_4_threads(tmp_path: Path, case: str) -> None:
    outs = {t: run(tmp_path / f"t{t}", t, *CASES[case]) for t in THREADS}
    for t, out in outs.items():
        info = json.loads((out / "run.json").read_text())
        assert info["threads"] == t
        assert info["n"] >= 2 * PARALLEL_MIN_PARTICLES  # the loops ran in parallel
        assert info["steps"] > 10
    reference = contents(outs[1])
    assert len([k for k in reference if k.endswith("/x")]) >= 3  # snapshots written
    with h5py.File(outs[1] / "snap_00000.h5") as f0, \
            h5py.File(sorted(outs[1].glob("snap_*.h5"))[-1]) as f1:
        assert not np.array_equal(f0["v"][()], f1["v"][()])  # the state evolved
    for t in THREADS[1:]:
        other = contents(outs[t])
        assert other.keys() == reference.keys()
        differ = [k for k in reference if other[k] != reference[k]]
        assert not differ, f"{t} threads differ from 1 thread in {differ[:5]}"
