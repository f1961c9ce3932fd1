"""Shock tubes against their exact Riemann solutions (spec steps 13-20).

Runs bin/sph1d on runs/sod.in and runs/isoshock.in into pytest's tmp_path
(each run < 1 s at the default resolution, the 2x Sod run about 1 s) and
checks accuracy (L1 thresholds), convergence (Athena++ style: the L1 error
must keep falling when the resolution doubles), energy conservation, the
inviscid run, and the consistency of the core's two exact-solution outputs.
Momentum is not tested: the fixed boundary particles exert forces, so px is
not conserved.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from sph1d import exact_grid, final_snapshot
from sph1d.shocks import decompose, find_waves
from sph1d.snapshots import Snapshot, ev_column, gas_mask, list_snapshots, load_ev, load_snapshot

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()
SOD_IN = ROOT / "runs" / "sod.in"
ISO_IN = ROOT / "runs" / "isoshock.in"

SOD_TMAX = 0.2  # step 18: the comparison time, written in runs/sod.in
# Accuracy thresholds at the default resolution (dxleft = 0.001, alpha 1, beta 2).
SOD_L1 = {"rho": 5e-3, "v": 1.2e-2, "P": 6e-3}
ISO_L1 = {"rho": 6e-3, "v": 1.2e-2}
ENERGY_RTOL = 1e-4  # max |E - E0| / E0 over the Sod run (measured 1.7e-6)
# Resolution doubling dxleft 0.001 -> 0.0005, measured L1 ratios (coarse / fine):
#   rho 1.204, v 1.156, P 1.211  (pairwise orders 0.27, 0.21, 0.28).
# The errors fall but far slower than dx^1: about 1/3 of L1(rho) and L1(P)
# is the constant states' density offset of the kernel sum (rho = 1.00176 on
# the hfac = 1.2 lattice, independent of dx), and about half of L1(v) is a
# +1.25% (of v_star) bias in the rarefaction fan that does not shrink with dx
# (see scripts/shock_regions.py). Thresholds sit a little below the measured
# ratios, so the test fails when a doubling stops improving any of them.
CONVERGENCE_MIN_RATIO = {"rho": 1.15, "v": 1.10, "P": 1.15}
FINE_ARGS = ("dxleft=0.0005", "nmax=20000")
EXACT_NPOINTS = 4001
EXACT_RTOL = 1e-6  # linear interpolation on 4001 points: (dx^2/8)|f''| ~ 1e-7 here
TIMEOUT_S = 120


def run_sph(paramfile: Path, outdir: Path, *overrides: str) -> subprocess.CompletedProcess:
    """Run the core into outdir; return the finished process (any exit code)."""
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    return subprocess.run([str(BIN), str(paramfile), f"outdir={outdir}", *overrides],
                          capture_output=True, text=True, timeout=TIMEOUT_S, env=env)


def run_ok(paramfile: Path, outdir: Path, *overrides: str) -> Path:
    """Run the core and require exit 0; return outdir."""
    result = run_sph(paramfile, outdir, *overrides)
    assert result.returncode == 0, f"{BIN} {paramfile} {' '.join(overrides)}: {result.stderr}"
    return outdir


def l1(snap: Snapshot, q: str) -> float:
    return float(snap.attr(f"L1_{q}"))


@pytest.fixture(scope="module")
def sod(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not BIN.is_file():
        pytest.fail(f"{BIN} missing: run `make` first")
    return run_ok(SOD_IN, tmp_path_factory.mktemp("shocks") / "sod")


@pytest.fixture(scope="module")
def sod_final(sod: Path) -> Snapshot:
    return final_snapshot(sod)


def test_sod_accuracy(sod_final: Snapshot) -> None:
    assert sod_final.time == SOD_TMAX, f"{sod_final.path}: time {sod_final.time!r}"
    for q, limit in SOD_L1.items():
        assert l1(sod_final, q) < limit, f"{sod_final.path}: L1_{q} = {l1(sod_final, q):.4g} >= {limit}"


def test_isothermal_shock_accuracy(tmp_path: Path) -> None:
    out = run_ok(ISO_IN, tmp_path / "isoshock")
    snap = final_snapshot(out)
    assert snap.time == float(snap.param("tmax")), f"{snap.path}: time {snap.time!r}"
    for q, limit in ISO_L1.items():
        assert l1(snap, q) < limit, f"{snap.path}: L1_{q} = {l1(snap, q):.4g} >= {limit}"


def test_sod_energy_conserved(sod: Path) -> None:
    ev = load_ev(sod)
    etot = ev_column(ev, "etot", sod)
    drift = float(np.max(np.abs(etot - etot[0])) / abs(etot[0]))
    assert np.isfinite(drift) and drift < ENERGY_RTOL, \
        f"{sod / 'ev.txt'}: max |E - E0|/E0 = {drift:.3g}, tol {ENERGY_RTOL}"


@pytest.mark.slow
def test_inviscid_sod_runs_and_is_noisier(sod_final: Snapshot, tmp_path: Path) -> None:
    out = tmp_path / "sod_a0_b0"
    result = run_sph(SOD_IN, out, "alpha=0", "beta=0")
    assert result.returncode == 0, f"alpha = beta = 0 Sod failed: {result.stderr.strip()}"
    inviscid = final_snapshot(out)
    assert inviscid.time == sod_final.time
    assert l1(inviscid, "v") > l1(sod_final, "v"), \
        f"L1_v without viscosity {l1(inviscid, 'v'):.4g} <= with {l1(sod_final, 'v'):.4g}"


def test_sod_converges(sod_final: Snapshot, tmp_path: Path) -> None:
    fine = final_snapshot(run_ok(SOD_IN, tmp_path / "sod_res2", *FINE_ARGS))
    assert fine.time == sod_final.time
    assert float(fine.param("dxleft")) == 0.5 * float(sod_final.param("dxleft"))
    for q, min_ratio in CONVERGENCE_MIN_RATIO.items():
        ratio = l1(sod_final, q) / l1(fine, q)
        assert ratio >= min_ratio, (f"L1_{q} fell only by {ratio:.3f} (< {min_ratio}) from "
                                    f"dxleft {sod_final.param('dxleft')} to {fine.param('dxleft')}")


def _far_from_waves(x: np.ndarray, grid: dict[str, np.ndarray]) -> np.ndarray:
    """Positions more than two grid cells from every jump and fan edge."""
    cell = float(grid["x"][1] - grid["x"][0])
    far = np.ones(x.shape, dtype=bool)
    for w in find_waves(grid):
        for edge in {w.x_lo, w.x_hi}:
            far &= np.abs(x - edge) > 2.0 * cell
    return far


def test_exact_outputs_agree(sod: Path, sod_final: Snapshot) -> None:
    grid = exact_grid(sod, sod_final.time, EXACT_NPOINTS)
    x = sod_final["x"]
    sel = gas_mask(sod_final) & _far_from_waves(x, grid)
    assert sel.sum() > 0.9 * gas_mask(sod_final).sum()
    for q in ("rho", "v", "P", "u"):
        interp = np.interp(x[sel], grid["x"], grid[q])
        stored = sod_final[f"exact_{q}"][sel]
        err = float(np.max(np.abs(interp - stored)))
        tol = EXACT_RTOL * float(np.max(np.abs(grid[q])))
        assert err < tol, f"{sod_final.path}: exact_{q} vs `sph1d exact` differ by {err:.3g} > {tol:.3g}"


def test_sod_wave_structure_and_regions(sod: Path, sod_final: Snapshot) -> None:
    """The region decomposition finds Sod's three waves and adds up to L1."""
    result = decompose(sod)
    assert [w["kind"] for w in result["waves"]] == ["rarefaction", "contact", "shock"]
    assert sum(r["n_gas"] for r in result["regions"]) == int(gas_mask(sod_final).sum())
    for q in ("rho", "v", "P"):
        total = sum(r[f"L1_{q}_contribution"] for r in result["regions"])
        assert total == pytest.approx(l1(sod_final, q), rel=1e-12)


def test_diaphragm_position_moves_the_whole_problem(sod_final: Snapshot, tmp_path: Path) -> None:
    """Sod on [0, 1] with x0 = 0.5 is runs/sod.in moved by 0.5: the same
    particles and steps, and L1 errors equal to round-off (positions differ
    in the last bits, as x0 + offset is rounded)."""
    moved = final_snapshot(run_ok(SOD_IN, tmp_path / "moved", "xmin=0", "xmax=1", "x0=0.5"))
    assert moved.attrs["step"] == sod_final.attrs["step"]
    np.testing.assert_allclose(moved["x"] - 0.5, sod_final["x"], rtol=0, atol=1e-12)
    for q in ("rho", "v", "P"):
        assert l1(moved, q) == pytest.approx(l1(sod_final, q), rel=1e-9)
    assert (moved.attrs["L1_xmin"], moved.attrs["L1_xmax"]) == (0.0, 1.0)


def test_l1_window_and_volume_weighted_l1(sod_final: Snapshot, tmp_path: Path) -> None:
    """The L1 attributes over a window, by their definitions (l1.h): the
    mean over the gas particles in [l1xmin, l1xmax], and sum |d| m/rho over
    the window's length; by default the window is the domain."""
    assert (sod_final.attrs["L1_xmin"], sod_final.attrs["L1_xmax"]) == (-0.5, 0.5)
    win = final_snapshot(run_ok(SOD_IN, tmp_path / "win", "l1xmin=-0.25", "l1xmax=0.3"))
    for snap, lo, hi in ((sod_final, -0.5, 0.5), (win, -0.25, 0.3)):
        inside = gas_mask(snap) & (snap["x"] >= lo) & (snap["x"] <= hi)
        assert snap.attrs["L1_count"] == np.count_nonzero(inside)
        volume = snap["m"][inside] / snap["rho"][inside]
        for q in ("rho", "v", "P"):
            d = np.abs(snap[q][inside] - snap[f"exact_{q}"][inside])
            assert l1(snap, q) == pytest.approx(d.mean(), rel=1e-12)
            assert snap.L1vol[q] == pytest.approx(np.sum(d * volume) / (hi - lo), rel=1e-12)
    # The window cuts off undisturbed gas (|x| > 0.3 at t = 0.2 is
    # untouched only on the right), so its particle mean is larger.
    assert l1(win, "rho") > l1(sod_final, "rho")
    # The run itself is the same: the window only changes what is measured.
    np.testing.assert_array_equal(win["rho"], sod_final["rho"])


def test_snapshots_reach_tmax(sod: Path) -> None:
    """The last snapshot is written at tmax exactly (the time attribute)."""
    last = load_snapshot(list_snapshots(sod)[-1])
    assert last.time == float(last.param("tmax"))
