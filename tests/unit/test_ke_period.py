"""Tests of scripts/ke_period.py on synthetic kinetic-energy series."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import ke_period  # the command line, scripts/ke_period.py (run by run_script)
from sph1d import load_ev, load_snapshot
from sph1d.ke_period import fit_ke_period, ke_model

SEED = 12345
N_WAVE_PERIODS = 4
SAMPLES = 1200
KE_AMPLITUDE = 2.5e-9  # typical 1/2 m v^2 of a 1e-4 cs wave
KE_OFFSET = 1e-12
PHASE = 0.3
NOISE = 1e-3  # Gaussian noise, relative to KE_AMPLITUDE
FLOAT_FLOOR = 1e-12  # relative slack for noise-free fits at rounding level


def synthetic_ke(period: float, decay: float, noise: float, seed: int = SEED):
    """(t, KE) of a standing wave of this period, on slightly uneven steps."""
    rng = np.random.default_rng(seed)
    steps = rng.uniform(0.7, 1.3, SAMPLES - 1)
    t = np.concatenate([[0.0], np.cumsum(steps)])
    t *= N_WAVE_PERIODS * period / t[-1]
    ke = ke_model(t, KE_AMPLITUDE, decay, 2 * math.pi / period, PHASE, KE_OFFSET)
    return t, ke + noise * KE_AMPLITUDE * rng.standard_normal(t.size)


CASES = [
    pytest.param(period, decay, noise, id=f"T={period}-G={decay}-noise={noise}")
    for period in (1.0, 3.7, 0.25)
    for decay in (0.0, 0.3)
    for noise in (0.0, NOISE)
]


@pytest.mark.parametrize("period, decay, noise", CASES)
def test_fit_recovers_period_and_decay(period: float, decay: float, noise: float) -> None:
    t, ke = synthetic_ke(period, decay, noise)
    fit = fit_ke_period(t, ke)
    err = fit["period"] - period
    assert abs(err) <= 4 * fit["period_sigma"] + FLOAT_FLOOR * period
    assert abs(err) / period < (5e-4 if noise else 1e-8)
    assert fit["ke_period"] == pytest.approx(fit["period"] / 2, rel=1e-12)
    derr = fit["decay_rate"] - decay
    assert abs(derr) <= 4 * fit["decay_rate_sigma"] + FLOAT_FLOOR
    assert abs(derr) < (2e-3 if noise else 1e-8)


@pytest.mark.parametrize("period, decay, noise", CASES)
def test_minima_estimate_agrees(period: float, decay: float, noise: float) -> None:
    t, ke = synthetic_ke(period, decay, noise)
    fit = fit_ke_period(t, ke)
    assert fit["n_minima"] == 2 * N_WAVE_PERIODS
    assert abs(fit["period_minima"] - period) / period < (2e-3 if noise else 1e-4)
    assert abs(fit["period_minima"] - period) <= 4 * fit["period_minima_sigma"]
    assert fit["agree_3sigma"]
    assert np.all(np.diff(fit["minima_times"]) > 0)


def test_undamped_decay_consistent_with_zero() -> None:
    t, ke = synthetic_ke(1.0, 0.0, NOISE)
    fit = fit_ke_period(t, ke)
    assert fit["decay_rate_sigma"] > 0
    assert abs(fit["decay_rate"]) <= 4 * fit["decay_rate_sigma"]


def test_seed_works_for_slow_and_fast_waves() -> None:
    """Seeding must not assume T ~ 1: a very slow and a very fast wave."""
    for period in (250.0, 0.004):
        t, ke = synthetic_ke(period, 0.0, NOISE)
        fit = fit_ke_period(t, ke)
        assert fit["period"] == pytest.approx(period, rel=5e-4)


def test_too_short_series_is_rejected() -> None:
    with pytest.raises(ValueError, match="at least"):
        fit_ke_period(np.arange(4.0), np.ones(4))


def run_script(*args: str) -> subprocess.CompletedProcess[str]:
    script = Path(ke_period.__file__)
    return subprocess.run([sys.executable, str(script), *args],
                          capture_output=True, text=True, check=False)


def test_script_end_to_end(make_wave_outdir) -> None:
    xmin, xmax, cs = -0.5, 1.35, 0.5
    expected = (xmax - xmin) / cs
    t, ke = synthetic_ke(expected, 0.0, NOISE)
    outdir = make_wave_outdir(t, ke, xmin, xmax, cs)

    done = run_script(str(outdir))
    assert done.returncode == 0, done.stderr
    assert "wave period" in done.stdout and "WARNING" not in done.stdout

    result = json.loads((outdir / "period.json").read_text())
    required = {"period", "period_sigma", "expected", "rel_error", "decay_rate",
                "decay_sigma", "period_minima", "period_minima_sigma",
                "agree_3sigma", "n_minima"}
    assert required <= result.keys()
    assert result["expected"] == pytest.approx(expected, rel=1e-14)
    assert abs(result["period"] - expected) <= 4 * result["period_sigma"]
    assert result["rel_error"] == pytest.approx(
        (result["period"] - expected) / expected, rel=1e-12)
    assert abs(result["decay_rate"]) <= 4 * result["decay_sigma"]
    assert result["period_minima"] == pytest.approx(expected, rel=2e-3)
    assert result["agree_3sigma"] is True
    assert result["n_minima"] == 2 * N_WAVE_PERIODS


def test_script_json_option_reports_mismatch(make_wave_outdir, tmp_path: Path) -> None:
    """--json writes elsewhere; a wave whose period is not the expected one
    still fits, and rel_error reports the mismatch."""
    t, ke = synthetic_ke(2.0, 0.3, NOISE)
    outdir = make_wave_outdir(t, ke, 0.0, 1.0, 1.0)
    target = tmp_path / "elsewhere" / "p.json"
    done = run_script(str(outdir), "--json", str(target))
    assert done.returncode == 0, done.stderr
    result = json.loads(target.read_text())
    assert not (outdir / "period.json").exists()
    assert result["rel_error"] == pytest.approx(1.0, rel=1e-3)
    assert result["decay_rate"] == pytest.approx(0.3, abs=2e-3)


def test_script_errors_name_the_file(make_wave_outdir) -> None:
    t, ke = synthetic_ke(1.0, 0.0, NOISE)
    outdir = make_wave_outdir(t, ke, 0.0, 1.0, 1.0)
    (outdir / "ev.txt").write_text("# step t etot\n0 0 1\n")
    done = run_script(str(outdir))
    assert done.returncode == 1
    assert "ev.txt" in done.stderr and "ekin" in done.stderr
    (outdir / "ev.txt").unlink()
    done = run_script(str(outdir))
    assert done.returncode == 1 and "ev.txt" in done.stderr


def test_loaders_read_columns_by_name_and_decode_strings(make_wave_outdir) -> None:
    t, ke = synthetic_ke(1.0, 0.0, 0.0)
    outdir = make_wave_outdir(t, ke, 0.0, 1.0, 1.0)
    ev = load_ev(outdir)
    np.testing.assert_array_equal(ev["t"], t)
    np.testing.assert_array_equal(ev["ekin"], ke)
    snap = load_snapshot(outdir / "snap_00000.h5")
    assert snap.attrs["problem"] == "wave" and snap.attrs["eos"] == "isothermal"
    assert snap.time == 0.0 and snap.params["xmax"] == 1.0
    assert snap["x"].shape == (snap.attrs["n"],)
