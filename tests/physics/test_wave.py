"""The linear wave (spec steps 9, 11, 12) against linear theory.

The spec's scheme has a period error that does not converge with N (see
wave_theory.py): measured -3.61% with fixed h and -1.12% with variable h at
100 particles. The tests hold the runs to those measured accuracies, and
the fixed-h period to the discrete dispersion relation, which predicts it
to 1e-5."""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from sph1d import ke_period, load_ev, wave_theory

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("wave")
    out = {}
    for name in ("wave", "wave_varh", "wave_visc"):
        outdir = base / name
        subprocess.run([BIN, ROOT / "runs" / f"{name}.in", f"outdir={outdir}"],
                       check=True, capture_output=True, timeout=120)
        out[name] = (outdir, ke_period.analyse(outdir))
    return out


def test_fixed_h_period_matches_the_discrete_dispersion_relation(runs):
    _, fit = runs["wave"]
    theory = wave_theory.dispersion_period(100, 1.2)
    # leapfrog's own phase error at this dt is ~1e-5; a wrong force term
    # or kernel gradient moves the period by far more than 1e-4.
    assert fit["period"] == pytest.approx(theory, rel=1e-4)
    assert abs(fit["rel_error"]) < 0.037  # measured 0.0361


def test_variable_h_period_within_the_scheme_accuracy(runs):
    _, fit = runs["wave_varh"]
    assert abs(fit["rel_error"]) < 0.0125  # measured 0.0112
    assert fit["agree_3sigma"], "fit and KE minima disagree"


def test_inviscid_runs_do_not_grow(runs):
    """No short-wavelength mode grows: the KE envelope never rises."""
    for name in ("wave", "wave_varh"):
        outdir, fit = runs[name]
        ke = load_ev(outdir)["ekin"]
        assert ke.max() <= ke[0] * (1 + 1e-6)
        last_period = ke[-len(ke) // 5:]
        assert last_period.max() > 0.99 * ke[0], "inviscid wave lost amplitude"
        assert abs(fit["decay_rate"]) < 1e-4


def test_viscous_decay_rate_matches_linear_theory(runs):
    _, fit = runs["wave_visc"]
    theory = wave_theory.viscous_decay_rate(100, 1.2, alpha=1.0)
    # measured 0.1131 against 0.1159 (-2.4%); viscosity on both approaching
    # and receding pairs would double it, alpha wrongly applied would scale it
    assert fit["decay_rate"] == pytest.approx(theory, rel=0.05)
    assert fit["decay_rate"] > 10 * fit["decay_rate_sigma"]


def test_theory_continuum_limit():
    """The lattice sum tends to (7/30) alpha cs h k^2 as kh -> 0."""
    lattice = wave_theory.viscous_decay_rate(2000, 1.2, 1.0)
    continuum = wave_theory.viscous_decay_rate_continuum(2000, 1.2, 1.0)
    # same h: the difference is the discrete moment of |W'|, independent of N
    assert lattice / continuum == pytest.approx(
        wave_theory.viscous_decay_rate(100, 1.2, 1.0)
        / wave_theory.viscous_decay_rate_continuum(100, 1.2, 1.0), rel=1e-3)
    # and for a kernel much wider than the spacing the lattice sum is the integral
    assert wave_theory.viscous_decay_rate(2000, 6.0, 1.0) == pytest.approx(
        wave_theory.viscous_decay_rate_continuum(2000, 6.0, 1.0), rel=1e-3)
