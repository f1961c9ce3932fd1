"""The C core's exact solutions: ``bin/sph1d exact PARAMFILE [key=value ...] t=T npoints=N``.

The core evaluates the exact solution of a run's problem (the linear
standing wave, or the Riemann problem of a shock tube, ``src/riemann.c``)
at time T on N evenly spaced points from xmin to xmax and prints the
columns ``x rho v P u``. Nothing here solves the problem again: the values
are the core's, read back from its output.

The executable is ``$SPH1D_BIN`` if set, else ``bin/sph1d`` of the
repository that holds this package.
"""

from __future__ import annotations

import io
import math
import os
import subprocess
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Union

import numpy as np

from .snapshots import ExactSolution, Snapshot

__all__ = ["ROOT", "SPH1D_ENV", "EXACT_COLUMNS", "CORE_NPOINTS", "GRID_POINTS",
           "sph1d_binary", "exact", "exact_grid"]

ROOT = Path(__file__).resolve().parent.parent.parent  # the repository (scripts/sph1d/..)
SPH1D_ENV = "SPH1D_BIN"  # environment variable that overrides ROOT/bin/sph1d
EXACT_COLUMNS = ("x", "rho", "v", "P", "u")  # what `sph1d exact` prints
CORE_NPOINTS = 2001  # the core's own default npoints
GRID_POINTS = 4001  # exact_grid's default: fine enough to draw lines with
TIME_RTOL = 1e-12  # the header's time against the requested one
GRID_RTOL = 1e-12  # requested positions against the core's grid, relative to xmax - xmin
TIMEOUT = 120  # seconds for one `sph1d exact`

ParamsLike = Union[str, os.PathLike, Mapping[str, Any], Snapshot]


def sph1d_binary() -> Path:
    """The core's executable: $SPH1D_BIN, else ROOT/bin/sph1d."""
    path = Path(os.environ.get(SPH1D_ENV, ROOT / "bin" / "sph1d"))
    if not path.is_file():
        raise FileNotFoundError(f"{path}: sph1d executable not found (run `make` in {ROOT})")
    return path


def _exact_header_time(header: str, source: str) -> float:
    """The time of the `sph1d exact` header's second line, "# T   time: ..."."""
    words = header.lstrip("#").split()
    if len(words) < 2 or words[1] != "time:":
        raise ValueError(f"{source}: second header line is not '# T   time: ...': {header!r}")
    return float(words[0])


def _param_value(value: Any) -> str:
    """A parameter value as the core's parser reads it (17 digits for floats)."""
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (np.floating, np.integer)):
        return repr(value.item())
    return str(value)


def _run_exact(param_file: Path, words: list[str], t: float,
               npoints: int) -> ExactSolution:
    t = float(t)
    cmd = [str(sph1d_binary()), "exact", str(param_file), *words, f"t={t!r}",
           f"npoints={npoints}"]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    source = " ".join(cmd)
    if result.returncode != 0:
        raise RuntimeError(f"{source}: exit {result.returncode}: {result.stderr.strip()}")
    lines = result.stdout.splitlines()
    if len(lines) < 2 or not (lines[0].startswith("#") and lines[1].startswith("#")):
        raise ValueError(f"{source}: output does not start with two '#' header lines")
    names = lines[0].lstrip("#").split()
    if tuple(names) != EXACT_COLUMNS:
        raise ValueError(f"{source}: columns {names}, expected {list(EXACT_COLUMNS)}")
    t_header = _exact_header_time(lines[1], source)
    if abs(t_header - t) > TIME_RTOL * max(abs(t), 1.0):
        raise ValueError(f"{source}: header time {t_header!r} is not the requested {t!r}")
    table = np.loadtxt(io.StringIO(result.stdout), comments="#", ndmin=2)
    if table.shape != (npoints, len(names)):
        raise ValueError(f"{source}: table of shape {table.shape}, expected ({npoints}, {len(names)})")
    columns = {name: table[:, i] for i, name in enumerate(names)}
    return ExactSolution(time=t, **columns)


def exact(params: ParamsLike, t: float, x: int | np.ndarray = CORE_NPOINTS,
          **overrides: Any) -> ExactSolution:
    """The core's exact solution of a problem at time ``t``.

    params: a parameter file (``runs/sod.in``, ``OUTDIR/params.used``), an
        output folder (its ``params.used``), a mapping of parameters (such as
        ``Snapshot.params``) or a Snapshot (its /params).
    t: the time (>= 0).
    x: the number of points of the core's grid, evenly spaced from xmin to
        xmax (default 2001, the core's); or that grid itself as an array
        (``np.linspace(xmin, xmax, n)``). The core evaluates only on this
        grid, so other positions are a ValueError: the values at a
        snapshot's particles are ``Snapshot.exact``.
    overrides: parameters that override those of ``params``, as the core's
        key=value words (``exact("runs/sod.in", 0.1, 101, gamma=5 / 3)``).

    Returns an ExactSolution with the columns x, rho, v, P, u.
    Raises FileNotFoundError (no file or executable), RuntimeError (the
    core failed, with its message) or ValueError.
    """
    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        npoints, positions = int(x), None
    else:
        positions = np.asarray(x, dtype=float)
        if positions.ndim != 1 or positions.size < 2:
            raise ValueError(f"x must be a number of points or a 1D grid of >= 2 points "
                             f"(got shape {positions.shape})")
        npoints = positions.size
    if not (isinstance(t, (int, float, np.floating, np.integer)) and math.isfinite(t)):
        raise ValueError(f"t must be a finite number, got {t!r}")
    words = [f"{key}={_param_value(value)}" for key, value in overrides.items()]
    if isinstance(params, Snapshot):
        params = params.params
    if isinstance(params, Mapping):
        with tempfile.TemporaryDirectory(prefix="sph1d-exact-") as tmp:
            param_file = Path(tmp) / "params.in"
            param_file.write_text("".join(f"{key} = {_param_value(value)}\n"
                                          for key, value in params.items()))
            solution = _run_exact(param_file, words, float(t), npoints)
    else:
        param_file = Path(params)
        if param_file.is_dir():
            param_file = param_file / "params.used"
        if not param_file.is_file():
            raise FileNotFoundError(f"{param_file}: parameter file does not exist")
        solution = _run_exact(param_file, words, float(t), npoints)
    if positions is not None:
        span = float(solution.x[-1] - solution.x[0])
        if not np.allclose(positions, solution.x, rtol=0.0, atol=GRID_RTOL * abs(span)):
            raise ValueError(
                f"x is not the core's grid ({npoints} points evenly spaced from xmin = "
                f"{solution.x[0]:g} to xmax = {solution.x[-1]:g}): `sph1d exact` evaluates "
                "only there; pass the number of points, or use Snapshot.exact for the "
                "values at the particles")
    return solution


def exact_grid(outdir: str | Path, time: float, npoints: int = GRID_POINTS) -> dict[str, np.ndarray]:
    """The core's exact solution for run ``outdir`` at ``time`` on npoints
    points: a dict of the columns x, rho, v, P, u.

    Runs `sph1d exact OUTDIR/params.used t=T npoints=N` and checks that the
    columns and the time in its header are the expected ones.
    """
    params = Path(outdir) / "params.used"
    if not params.is_file():
        raise FileNotFoundError(f"{params}: parameter record of the run does not exist")
    return _run_exact(params, [], time, npoints).as_dict()


def read_overrides(path: str | Path) -> dict[str, str]:
    """A file of parameter overrides (runs/best.in): "key = value" per
    line, '#' comments, as the core's parameter files write them."""
    found: dict[str, str] = {}
    for line in Path(path).read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            key, value = (part.strip() for part in line.split("=", 1))
            found[key] = value
    return found


def override_words(path: str | Path) -> list[str]:
    """read_overrides(path) as the core's command-line words, key=value."""
    return [f"{key}={value}" for key, value in read_overrides(path).items()]
