"""The modern mode (gradh = 1) against the targets it must meet, measured
on the same problems as the spec's scheme."""
import math
import os
import subprocess
from pathlib import Path

import h5py
import pytest

import sph1d
from sph1d import ke_period

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()
MODERN = ["gradh=1", "hfac=1.0", "alpha=0.8"]  # as in the Makefile's MODERN


def run(param, outdir, *words):
    subprocess.run([BIN, ROOT / "runs" / param, f"outdir={outdir}", *words],
                   check=True, capture_output=True, timeout=300)
    return outdir


def final(outdir):
    snap = sorted(Path(outdir).glob("snap_*.h5"))[-1]
    with h5py.File(snap) as f:
        return {k: float(f.attrs[k]) for k in ("time", "L1_rho", "L1_v", "L1_P")}


def test_gradh_wave_period(tmp_path):
    fit = ke_period.analyse(run("wave_varh.in", tmp_path / "w", "gradh=1"))
    assert abs(fit["rel_error"]) <= 0.0025  # measured 0.00234 (spec: 0.0112)


def test_gradh_wave_period_converges_at_second_order(tmp_path):
    e50 = ke_period.analyse(run("wave_varh.in", tmp_path / "a", "gradh=1", "nx=50"))
    e100 = ke_period.analyse(run("wave_varh.in", tmp_path / "b", "gradh=1", "nx=100"))
    ratio = e50["rel_error"] / e100["rel_error"]
    assert ratio > 3.3  # measured 3.86 (order 1.95); the spec scheme gives 1.29


def test_modern_sod_below_swift_at_its_default_eta(tmp_path):
    l1 = final(run("sod.in", tmp_path / "s", *MODERN))
    assert l1["time"] == 0.2
    # SWIFT at its default eta = 1.2348 (h = 1.07 dx): 1.84e-3, 4.14e-3,
    # 2.22e-3; measured 1.790e-3, 4.026e-3, 2.150e-3 (at h = 1.0 dx both
    # SWIFT and ndspmhd are level or ahead: see the best options below)
    assert l1["L1_rho"] < 1.84e-3 and l1["L1_v"] < 4.14e-3 and l1["L1_P"] < 2.22e-3


def test_modern_sod_velocity_converges_at_first_order(tmp_path):
    coarse = final(run("sod.in", tmp_path / "c", *MODERN))
    fine = final(run("sod.in", tmp_path / "f", *MODERN, "dxleft=0.0005", "nmax=20000"))
    assert fine["L1_v"] / coarse["L1_v"] <= 0.6  # measured 0.47


def test_modern_isothermal_shock(tmp_path):
    l1 = final(run("isoshock.in", tmp_path / "i", *MODERN))
    assert l1["L1_rho"] < 3.84e-3  # ndspmhd's figure; measured 2.51e-3


def test_mm97_switch_damps_the_wave_less_and_rises_in_the_shock(tmp_path):
    fixed = ke_period.analyse(run("wave_visc.in", tmp_path / "a"))
    switch = ke_period.analyse(run("wave_visc.in", tmp_path / "b", "avswitch=mm97"))
    # alpha stays near alphamin = 0.1 in a linear wave: Gamma ~ alpha
    # (measured ratio 0.102)
    assert switch["decay_rate"] < 0.15 * fixed["decay_rate"]
    assert switch["decay_rate"] > 0.05 * fixed["decay_rate"]
    sod = run("sod.in", tmp_path / "s", "avswitch=mm97")
    with h5py.File(sorted(sod.glob("snap_*.h5"))[-1]) as f:
        x, alpha = f["x"][:], f["alpha"][:]
        shock = (x > 0.3) & (x < 0.4)  # the exact shock is at x = 0.3504
        # measured: 0.49 at the shock, 0.100 in the undisturbed left state
        assert alpha[shock].max() > 0.3 and alpha[x < -0.3].max() < 0.2
        assert f.attrs["L1_v"] < 1.2e-2


def test_cd10_switch_damps_the_wave_less_and_rises_in_the_shock(tmp_path):
    fixed = ke_period.analyse(run("wave_visc.in", tmp_path / "a"))
    switch = ke_period.analyse(run("wave_visc.in", tmp_path / "b", "avswitch=cd10"))
    assert switch["decay_rate"] < 0.15 * fixed["decay_rate"]  # measured 0.102
    sod = run("sod.in", tmp_path / "s", "avswitch=cd10")
    with h5py.File(sorted(sod.glob("snap_*.h5"))[-1]) as f:
        x, alpha = f["x"][:], f["alpha"][:]
        # measured: 0.385 at x = 0.364, just ahead of the exact shock at 0.3504
        assert alpha[(x > 0.3) & (x < 0.4)].max() > 0.2
        assert alpha[x < -0.3].max() < 0.15
        assert f.attrs["L1_v"] < 1.2e-2


def best_options():
    """runs/best.in as key=value words (the Makefile's $(BEST))."""
    return sph1d.override_words(ROOT / "runs" / "best.in")


# The lowest of the peers' Sod figures at 562 particles (SWIFT at h = 1.0 dx
# for rho and P, ndspmhd for v; scripts/modern.py, PEERS_SOD).
PEERS_LOWEST = {"L1_rho": 1.742e-3, "L1_v": 3.429e-3, "L1_P": 2.071e-3}


def test_best_options_put_sod_below_every_peer_and_conserve_energy(tmp_path):
    out = run("sod.in", tmp_path / "b", *best_options())
    l1 = final(out)
    assert l1["time"] == 0.2
    for key, peer in PEERS_LOWEST.items():
        assert l1[key] < peer  # measured 1.700e-3, 2.852e-3, 2.036e-3
    rows = [line.split() for line in (out / "ev.txt").read_text().splitlines()
            if not line.startswith("#")]
    etot = [float(r[5]) for r in rows]
    drift = max(abs(e - etot[0]) for e in etot) / abs(etot[0])
    assert drift < 1e-5  # measured 1.1e-6


@pytest.mark.slow
def test_best_options_sod_velocity_converges_at_first_order(tmp_path):
    coarse = final(run("sod.in", tmp_path / "c", *best_options()))
    fine = final(run("sod.in", tmp_path / "f", *best_options(), "dxleft=0.000125",
                     "nmax=20000"))
    order = math.log(coarse["L1_v"] / fine["L1_v"]) / math.log(8.0)
    assert order >= 0.9  # measured 0.94 (2.852e-3 to 4.032e-4)


def test_vsig_form_conserves_energy_with_conductivity(tmp_path):
    out = run("sod.in", tmp_path / "u", "avform=vsig", "gradh=1", "hfac=1.0",
              "alphau=0.5", "tmax=0.1")
    rows = [line.split() for line in (out / "ev.txt").read_text().splitlines()
            if not line.startswith("#")]
    etot = [float(r[5]) for r in rows]
    assert max(abs(e - etot[0]) for e in etot) / abs(etot[0]) < 1e-5
