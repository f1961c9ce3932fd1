"""The ASCII snapshots and `sph1d exact` as SPLASH reads them (spec step 3).

SPLASH (Price 2007, PASA 24, 159; danieljprice/splash) has no reader for
sph1d's own format: it takes the ASCII layout by the rules of its ASCII
reader (src/read_data_ascii.f90, src/asciiutils.f90), which this file
writes down as small functions and holds the output to:

- header lines start with '#'; the column labels are the single-spaced
  header line with as many labels as there are columns;
- the time is the first header line whose first token after '#' reads as a
  number and that holds a decimal point; gamma is the next header line
  that reads as a number in (1, 2.000001];
- a label maps to a quantity by its text: density if it starts with "den"
  or contains "rho" (the last such column wins), mass if "m" or "mass",
  smoothing length if it starts with "h" (the first), u if "u", pressure if
  it starts with "pr" or is "p", type if "type", velocity if "v" (1D), x if
  "x";
- particle types are counted from 1; a type <= 0 is put into type 1;
- SPLASH's exact-solution file reader (--exact=) drops the labels before an
  '=' in a header line.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()


def reads_as_number(text: str) -> float | None:
    """The first token as Fortran's list-directed read would take a real."""
    words = text.replace(",", " ").split()
    try:
        return float(words[0].replace("d", "e").replace("D", "e")) if words else None
    except ValueError:
        return None


def splash_header(lines: list[str], ncolumns: int) -> dict:
    """Time, gamma and labels as SPLASH's ASCII reader finds them."""
    header = [line for line in lines if line.startswith("#")]
    time = gamma = labels = None
    for line in header:
        value = reads_as_number(line[1:])
        words = line[1:].split()
        if len(words) == ncolumns and all(reads_as_number(w) is None for w in words):
            labels = words
        if time is not None and gamma is None and value is not None and 1.0 < value < 2.000001:
            gamma = value
        elif time is None and value is not None and "." in line:
            time = value
    return {"time": time, "gamma": gamma, "labels": labels}


def splash_columns(labels: list[str]) -> dict[str, int]:
    """The column of each quantity, by SPLASH's rules for labels."""
    found: dict[str, int] = {}
    for i, label in enumerate(labels):
        low = label.lower()
        if low.startswith("den") or "rho" in low:
            found["rho"] = i  # the last one wins
        elif low in ("m", "mass") or low.startswith("pmass"):
            found.setdefault("m", i)
        elif low.startswith("h"):
            found.setdefault("h", i)
        elif low == "u" or low.startswith("utherm"):
            found.setdefault("u", i)
        elif low.startswith("pr") or low == "p":
            found.setdefault("P", i)
        elif low == "type":
            found.setdefault("type", i)
        elif low == "v":
            found.setdefault("v", i)
        elif low == "x":
            found.setdefault("x", i)
    return found


def run(param: str, outdir: Path, *words: str) -> Path:
    done = subprocess.run([str(BIN), str(ROOT / "runs" / param), f"outdir={outdir}",
                           "output=both", *words], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return outdir


@pytest.mark.parametrize("param, words, gamma", [
    ("sod.in", ("tmax=0.05", "dtout=0.05"), 1.4),
    ("isoshock.in", ("tmax=0.05", "dtout=0.05"), None),
    ("wave.in", ("tmax=0.1",), None),
])
def test_ascii_snapshot_as_splash_reads_it(tmp_path: Path, param: str, words: tuple,
                                           gamma: float | None) -> None:
    """Time, gamma, the columns of x, v, m, h, rho, u, P and type, and the
    types, for every snapshot (t = 0 included, whose time needs its '.')."""
    out = run(param, tmp_path / "run", *words)
    for h5 in sorted(out.glob("snap_*.h5")):
        lines = h5.with_suffix(".dat").read_text().splitlines()
        table = np.loadtxt(lines, comments="#", ndmin=2)
        found = splash_header(lines, table.shape[1])
        cols = splash_columns(found["labels"])
        with h5py.File(h5) as f:
            assert found["time"] == f.attrs["time"]
            assert found["gamma"] == gamma
            for name in ("x", "v", "m", "h", "rho", "u", "P"):
                assert name in cols, f"SPLASH finds no {name} column in {found['labels']}"
                np.testing.assert_array_equal(table[:, cols[name]], f[name][:])
            types = table[:, cols["type"]]
            assert set(np.unique(types)) <= {1.0, 2.0}
            np.testing.assert_array_equal(types == 2.0, f["type"][:] == 1)
            if "exact_rho" in f:  # the exact columns do not take a quantity's slot
                assert found["labels"][cols["rho"]] == "rho"


def test_exact_output_as_splash_reads_it() -> None:
    """`sph1d exact`: the labels x rho v P u on a line of their own, no '=',
    the time readable as SPLASH's time line."""
    done = subprocess.run([str(BIN), "exact", str(ROOT / "runs" / "sod.in"), "t=0.2",
                           "npoints=11"], capture_output=True, text=True, timeout=60, check=True)
    lines = done.stdout.splitlines()
    header = [line for line in lines if line.startswith("#")]
    assert all("=" not in line for line in header)
    found = splash_header(lines, 5)
    assert found["labels"] == ["x", "rho", "v", "P", "u"]
    assert found["time"] == 0.2
    assert np.loadtxt(lines, comments="#").shape == (11, 5)


# The namelist groups SPLASH's defaults_read reads, in its order (src/defaults.f90).
SPLASH_GROUPS = ["dataopts", "plotopts", "pageopts", "renderopts", "vectoropts", "xsecrotopts",
                 "powerspecopts", "exactopts", "exactparams", "multi", "shapeopts", "calcopts",
                 "animopts"]


def namelist(text: str) -> dict[str, dict[str, str]]:
    """The groups of a Fortran namelist file: {group: {name: value}}."""
    groups: dict[str, dict[str, str]] = {}
    current = None
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("&"):
            current = groups.setdefault(line[1:].lower(), {})
        elif line == "/":
            current = None
        elif current is not None and "=" in line:
            name, value = line.split("=", 1)
            current[name.strip().lower()] = value.strip()
    return groups


@pytest.mark.parametrize("param, words, gamma, states", [
    ("sod.in", (), 1.4, [[1.0, 0.125], [1.0, 0.1], [0.0, 0.0]]),
    ("isoshock.in", (), 1.0, [[1.0, 0.1], [1.0, 0.1], [0.0, 0.0]]),  # P = cs^2 rho, cs = 1
    ("toro2.in", ("nmax=4000",), 1.4, [[1.0, 1.0], [0.4, 0.4], [-2.0, 2.0]]),
])
def test_splash_side_files_of_a_shock_tube(tmp_path: Path, param: str, words: tuple,
                                           gamma: float, states: list) -> None:
    """snap.shk (where SPLASH looks for snap_NNNNN.dat's states: "rhoL rhoR",
    "PL PR", "vL vR") and splash.defaults (every group in SPLASH's order; the
    shock-tube solution with the run's gamma and diaphragm; rho, v, P, u)."""
    out = run(param, tmp_path / "run", "tmax=0.01", "dtout=0.01", *words)
    np.testing.assert_allclose(np.loadtxt(out / "snap.shk"), states, rtol=1e-15)
    groups = namelist((out / "splash.defaults").read_text())
    assert list(groups) == SPLASH_GROUPS
    assert groups["plotopts"]["iexact"] == "3"
    exact = groups["exactparams"]
    assert float(exact["gamma_exact"]) == gamma and exact["use_gamma_exact"] == "T"
    assert float(exact["xshock"]) == (0.5 if param.startswith("toro") else 0.0)
    labels = (out / "snap_00000.dat").read_text().splitlines()[0].lstrip("# ").split()
    panels = [labels[int(c) - 1] for c in groups["multi"]["multiploty"].split(",")]
    assert panels == ["rho", "v", "P", "u"]
    assert {labels[int(c) - 1] for c in groups["multi"]["multiplotx"].split(",")} == {"x"}


def test_no_splash_files_without_ascii_output(tmp_path: Path) -> None:
    done = subprocess.run([str(BIN), str(ROOT / "runs" / "sod.in"), f"outdir={tmp_path / 'o'}",
                           "tmax=0.01", "dtout=0.01"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert not (tmp_path / "o" / "snap.shk").exists()
    assert not (tmp_path / "o" / "splash.defaults").exists()


@pytest.mark.skipif(shutil.which("splash") is None, reason="no splash on the PATH")
def test_splash_renders_sod_with_its_exact_solution(tmp_path: Path) -> None:
    """SPLASH itself (when installed): `splash -p OUTDIR/splash -multi` on
    Sod's last ASCII snapshot reads the time and gamma, draws rho, v, P and
    u with the shock-tube solution, and finds it close to the particles."""
    out = run("sod.in", tmp_path / "sod")
    done = subprocess.run(["splash", "-p", str(out / "splash"), "-multi", "-dev", "/png",
                           str(out / "snap_00004.dat")], cwd=tmp_path, stdin=subprocess.DEVNULL,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    log = done.stdout
    assert "setting time =   0.2" in log and "setting gamma =    1.39999" in log
    assert log.count("Plotting exact Riemann solution at t =   0.2") == 4
    errors = [float(line.split()[3]) for line in log.splitlines() if "L1 err =" in line]
    assert len(errors) == 4 and max(errors) < 2e-2, errors  # rho, v, P, u against the exact
    assert (tmp_path / "splash.png").stat().st_size > 10000


@pytest.mark.skipif(shutil.which("splash") is None, reason="no splash on the PATH")
def test_splash_reads_sph1d_exact(tmp_path: Path) -> None:
    """SPLASH itself: `splash --exact=FILE` maps sph1d exact's columns by
    their labels (x and rho for a rho-x plot) and measures the particles
    against them."""
    out = run("sod.in", tmp_path / "sod")
    exact = subprocess.run([str(BIN), "exact", str(ROOT / "runs" / "sod.in"), "t=0.2",
                            "npoints=2001"], capture_output=True, text=True, timeout=60, check=True)
    (tmp_path / "exact.txt").write_text(exact.stdout)
    done = subprocess.run(["splash", f"--exact={tmp_path / 'exact.txt'}", "-x", "1", "-y", "5",
                           "-dev", "/png", str(out / "snap_00004.dat")], cwd=tmp_path,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "reading x and rho from" in done.stdout
    errors = [float(line.split()[3]) for line in done.stdout.splitlines() if "L1 err =" in line]
    assert len(errors) == 1 and errors[0] < 1e-2, done.stdout
