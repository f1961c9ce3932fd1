"""Snapshots: what h5py reads is what the core wrote, with its attributes;
the ASCII layout; and bitwise identity across OpenMP thread counts."""
import os
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()

FIELDS = ["x", "v", "m", "h", "rho", "u", "P", "cs", "a", "dudt", "vsig", "alpha",
          "dalpha", "divv", "type", "id"]


def run(args, threads=None, cwd=None):
    env = dict(os.environ)
    if threads:
        env["OMP_NUM_THREADS"] = str(threads)
    result = subprocess.run([str(BIN), *map(str, args)], capture_output=True,
                            text=True, env=env, cwd=cwd, timeout=300)
    assert result.returncode == 0, result.stderr
    return result


def test_roundtrip_and_attributes(tmp_path):
    out = tmp_path / "wave"
    run([ROOT / "runs" / "wave.in", f"outdir={out}", "tmax=0.1",
         "output=both"])
    with h5py.File(out / "snap_00000.h5") as f:
        n = int(f.attrs["n"])
        for name in FIELDS + ["exact_rho", "exact_v", "exact_P", "exact_u"]:
            assert f[name].shape == (n,)
            assert "units" in f[name].attrs and "description" in f[name].attrs
        for key in ["time", "step", "n", "ndim", "problem", "eos", "gamma",
                    "cs", "alpha", "beta", "hfac", "version", "L1_rho"]:
            assert key in f.attrs
        assert f.attrs["time"] == 0.0 and int(f.attrs["ndim"]) == 1
        assert f["params"].attrs["nx"] == 100
        x = f["x"][:]
        dx = 1.0 / 100
        # what the set-up wrote: x = xmin + (i + 1/2) dx, m = rho0 dx
        np.testing.assert_array_equal(f["id"][:], np.arange(n))
        np.testing.assert_allclose(x, (np.arange(n) + 0.5) * dx, rtol=0, atol=1e-15)
        np.testing.assert_allclose(f["m"][:], dx, rtol=1e-15)
        np.testing.assert_allclose(
            f["v"][:], 1e-4 * np.sin(2 * np.pi * x), rtol=0, atol=1e-19)
    # The ASCII twin holds the same numbers (17 significant digits).
    lines = (out / "snap_00000.dat").read_text().splitlines()
    labels = lines[0].lstrip("# ").split()
    assert labels[:len(FIELDS)] == FIELDS and lines[1].split()[1:] == ["0.00000000000000000e+00", "time"]
    table = np.loadtxt(out / "snap_00000.dat")
    with h5py.File(out / "snap_00000.h5") as f:
        for k, name in enumerate(labels):
            # the ASCII layout's names and type numbers are SPLASH's (io.c;
            # tests/interface/test_splash_layout.py)
            dataset = f["exact_rho" if name == "exact_dens" else name][:]
            expected = dataset + 1 if name == "type" else dataset
            np.testing.assert_array_equal(table[:, k], expected)
    # Snapshots land exactly on the multiples of dtout.
    with h5py.File(out / "snap_00002.h5") as f:
        assert f.attrs["time"] == 2 * 0.05


def test_ev_columns(tmp_path):
    out = tmp_path / "wave"
    run([ROOT / "runs" / "wave.in", f"outdir={out}", "tmax=0.1"])
    header = (out / "ev.txt").read_text().splitlines()[0].split()[1:]
    for column in ["step", "t", "dt", "ekin", "etherm", "etot", "px"]:
        assert column in header
    data = np.loadtxt(out / "ev.txt")
    assert data[0, header.index("t")] == 0.0
    assert data[-1, header.index("t")] == 0.1


@pytest.mark.slow
def test_threads_give_bitwise_identical_snapshots(tmp_path):
    """Large enough (8000 particles) that the loops really run on 2 threads."""
    outs = []
    for threads in (1, 2):
        out = tmp_path / f"t{threads}"
        run([ROOT / "runs" / "sod.in", f"outdir={out}", "tmax=0.01",
             "dtout=0.01", "dxleft=0.0001", "nmax=20000"], threads=threads)
        outs.append(out)
    for snap in ["snap_00000.h5", "snap_00001.h5"]:
        with h5py.File(outs[0] / snap) as a, h5py.File(outs[1] / snap) as b:
            assert int(a.attrs["n"]) > 4096
            for name in FIELDS + ["exact_rho"]:
                np.testing.assert_array_equal(a[name][:], b[name][:])
