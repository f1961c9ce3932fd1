"""The Python package sph1d (scripts/sph1d/) as a user meets it.

The example of README.md's "## Python" section is taken from the README
itself (so the two cannot drift) and run as printed, from a folder holding
real runs under the paths it names (runs/sod: runs/sod.in; runs/wave:
runs/wave.in with tmax = 2): once as a user would, in a fresh interpreter
that finds sph1d only as installed into .venv by scripts/install-deps.sh,
and once here, to check the values it computes against the files.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest

import sph1d
from sph1d import wave_theory

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()
README = ROOT / "README.md"
SOD_SNAPSHOT = Path("runs/sod/snap_00004.h5")  # t = 0.2 = tmax of runs/sod.in


def readme_example() -> str:
    """The one ```python block of README.md's '## Python' section."""
    text = README.read_text(encoding="utf-8")
    section = re.search(r"^## Python[ \t]*\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    assert section is not None, f"{README}: no '## Python' section"
    blocks = re.findall(r"^```python[ \t]*\n(.*?)^```", section.group(1), re.S | re.M)
    assert len(blocks) == 1, f"{README}: '## Python' has {len(blocks)} python blocks, not 1"
    return blocks[0]


def run_core(*args: Any) -> None:
    done = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with runs/sod and runs/wave, as `make sod wave` leaves them
    (the wave for 2 periods instead of 5)."""
    base = tmp_path_factory.mktemp("api")
    run_core(ROOT / "runs" / "sod.in", f"outdir={base / 'runs' / 'sod'}")
    run_core(ROOT / "runs" / "wave.in", f"outdir={base / 'runs' / 'wave'}", "tmax=2")
    return base


@pytest.fixture(scope="module")
def example(workdir: Path) -> dict[str, Any]:
    """The README example's variables, run here from workdir."""
    code = readme_example()
    namespace: dict[str, Any] = {"__name__": "__readme__"}
    cwd = Path.cwd()
    os.chdir(workdir)
    try:
        exec(compile(code, f"{README}: ## Python", "exec"), namespace)
    finally:
        os.chdir(cwd)
    return namespace


def isolated_python(code: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    """`python -I -c code`: no PYTHONPATH, no script folder on sys.path, so
    sph1d comes from what is installed into this interpreter."""
    return subprocess.run([sys.executable, "-I", "-c", code], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def test_readme_example_runs_as_printed_with_the_installed_package(workdir: Path) -> None:
    done = isolated_python(readme_example(), workdir)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip(), "the example prints nothing"


def test_the_installed_package_is_this_tree(tmp_path: Path) -> None:
    done = isolated_python(
        "import importlib.metadata, json, sph1d; print(json.dumps("
        "[sph1d.__file__, sph1d.__version__, importlib.metadata.version('sph1d')]))",
        tmp_path)
    assert done.returncode == 0, ("sph1d is not installed: run bash scripts/install-deps.sh\n"
                                  + done.stderr)
    path, version, installed = json.loads(done.stdout)
    assert Path(path).resolve() == (ROOT / "scripts" / "sph1d" / "__init__.py").resolve()
    assert version == installed == "0.1.0"


def test_analysis_modules_import_without_matplotlib(tmp_path: Path) -> None:
    done = isolated_python(
        "import importlib, json, pkgutil, sys, sph1d\n"
        "assert 'matplotlib' not in sys.modules, 'import sph1d imported matplotlib'\n"
        "for m in pkgutil.iter_modules(sph1d.__path__):\n"
        "    if m.name != 'plotting':\n"
        "        importlib.import_module('sph1d.' + m.name)\n"
        "        assert 'matplotlib' not in sys.modules, 'sph1d.' + m.name\n"
        "print(json.dumps([m.name for m in pkgutil.iter_modules(sph1d.__path__)]))\n",
        tmp_path)
    assert done.returncode == 0, done.stderr
    modules = set(json.loads(done.stdout))
    assert {"snapshots", "ke_period", "wave_theory", "shocks", "core"} <= modules


def test_example_snapshot_fields_exact_and_l1(example: dict[str, Any], workdir: Path) -> None:
    s = example["s"]
    with h5py.File(workdir / SOD_SNAPSHOT) as f:
        n = int(f.attrs["n"])
        stored_l1 = {q: float(f.attrs[f"L1_{q}"]) for q in ("rho", "v", "P")}
        alpha = float(f["params"].attrs["alpha"])
        rho, exact_rho = f["rho"][:], f["exact_rho"][:]
    assert s.x.shape == s.rho.shape == (n,)
    assert s.exact.rho.shape == (n,)  # one exact value per particle
    np.testing.assert_array_equal(s.rho, rho)
    np.testing.assert_array_equal(s.exact.rho, exact_rho)
    assert s.exact.v.shape == s.exact.P.shape == s.exact.u.shape == (n,)
    assert s.L1["rho"] == stored_l1["rho"]  # the snapshot attribute, as stored
    assert s.L1 == stored_l1
    assert s.time == pytest.approx(0.2, rel=1e-12)
    assert s.step > 0
    assert s.params["alpha"] == alpha == 1.0


def test_example_period_is_what_period_json_holds(example: dict[str, Any],
                                                  workdir: Path) -> None:
    p = example["p"]
    assert p["expected"] == 1.0  # (xmax - xmin) / cs
    # runs/wave.in is the spec's fixed-h scheme: its period is 3.6 % short of
    # 1.0, as the lattice's dispersion relation predicts (tests/physics/test_wave.py)
    theory = wave_theory.dispersion_period(100, 1.2)
    assert p["period"] == pytest.approx(theory, rel=1e-2)
    assert abs(p["rel_error"]) < 0.037  # measured 0.0361
    assert p["agree_3sigma"] is True
    out = workdir / "period.json"
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "ke_period.py"),
                           str(workdir / "runs" / "wave"), "--json", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert json.loads(out.read_text()) == p


def test_example_exact_and_regions(example: dict[str, Any], workdir: Path) -> None:
    e, s = example["e"], example["s"]
    np.testing.assert_allclose(e.x, np.linspace(-0.5, 0.5, 5), rtol=0, atol=1e-15)
    assert e.rho[0] == 1.0 and e.rho[-1] == 0.125  # runs/sod.in's left and right states
    assert e.time == 0.2
    # the same solution from the snapshot's /params and from the grid itself
    again = sph1d.exact(s, 0.2, e.x)
    for name in ("x", "rho", "v", "P", "u"):
        np.testing.assert_array_equal(getattr(again, name), getattr(e, name))
    with pytest.raises(ValueError, match="grid"):
        sph1d.exact(s, 0.2, s.x)
    regions = sph1d.l1_by_region(workdir / "runs" / "sod")
    for q in ("rho", "v", "P"):
        assert sum(r[q] for r in regions.values()) == pytest.approx(s.L1[q], rel=1e-10)


def test_snapshot_without_exact_or_l1(make_wave_outdir) -> None:
    t = np.linspace(0.0, 2.0, 200)
    outdir = make_wave_outdir(t, np.cos(2 * np.pi * t) ** 2, 0.0, 1.0, 1.0)
    s = sph1d.load(outdir)
    assert s.exact is None and s.L1 is None
    assert s.path.name == "snap_00000.h5" and s.step == 0
    np.testing.assert_array_equal(s.x, s["x"])
    with pytest.raises(AttributeError, match="no_such_field"):
        _ = s.no_such_field
