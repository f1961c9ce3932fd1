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
