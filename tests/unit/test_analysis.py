"""The small analyses of sph1d that the report uses, on synthetic inputs
whose answers are known: energy_change, eos_residuals, smoothing_residual
(sph1d.snapshots), mode_amplitude, fit_amplitude (sph1d.ke_period),
initial_states, boundary_motion, plateau_rms, floor_errors (sph1d.shocks)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import sph1d
from sph1d import ke_period, shocks, snapshots
from sph1d.snapshots import Snapshot


def snap(attrs: dict[str, Any] | None = None, params: dict[str, Any] | None = None,
         **data: Any) -> Snapshot:
    """A Snapshot held in memory; `type` defaults to all gas, `id` to 0..n-1."""
    data = {k: np.asarray(v) for k, v in data.items()}
    n = len(next(iter(data.values())))
    data.setdefault("type", np.zeros(n, dtype=np.int32))
    data.setdefault("id", np.arange(n))
    return Snapshot(path=Path("synthetic.h5"), attrs={"n": n, "time": 0.0, "step": 0, **(attrs or {})},
                    params=dict(params or {}), data=data)


def test_exported_at_the_top() -> None:
    for name in ("energy_change", "eos_residuals", "smoothing_residual", "mode_amplitude",
                 "fit_amplitude", "initial_states", "boundary_motion", "plateau_rms", "floor_errors"):
        assert name in sph1d.__all__ and callable(getattr(sph1d, name))


# ---- sph1d.snapshots ----

def test_energy_change_is_the_largest_relative_change() -> None:
    assert snapshots.energy_change({"etot": np.array([2.0, 2.1, 1.8, 2.0])}) == pytest.approx(0.1)
    assert snapshots.energy_change({"etot": np.array([-4.0, -3.0, -4.5])}) == pytest.approx(0.25)
    assert snapshots.energy_change({"etot": np.array([1.5, 1.5, 1.5])}) == 0.0


def test_eos_residuals_over_the_gas_only() -> None:
    gamma, rho, u = 1.4, np.array([1.0, 0.5, 0.25, 2.0]), np.array([2.5, 2.0, 1.0, 9.0])
    p = (gamma - 1) * rho * u
    cs = np.sqrt(gamma * (gamma - 1) * u)
    p[1] *= 1.01   # a gas particle 1 % off in P
    cs[2] *= 0.998  # and one 0.2 % off in cs
    p[3] *= 5.0     # a boundary particle far off: not counted
    cs[3] *= 5.0
    r = snapshots.eos_residuals(snap({"gamma": gamma}, rho=rho, u=u, P=p, cs=cs, type=[0, 0, 0, 1]))
    assert r["P"] == pytest.approx(0.01 / 1.01, rel=1e-12)
    assert r["cs"] == pytest.approx(0.002 / 0.998, rel=1e-12)


def test_smoothing_residual_of_eq7() -> None:
    hfac, m, rho = 1.2, np.array([0.01, 0.01, 0.02]), np.array([1.0, 0.8, 1.1])
    h = hfac * m / rho
    exact = snap({"hfac": hfac}, h=h, m=m, rho=rho)
    assert snapshots.smoothing_residual(exact) == pytest.approx(0.0, abs=1e-15)
    h[1] *= 1 - 3e-4
    assert snapshots.smoothing_residual(snap({"hfac": hfac}, h=h, m=m, rho=rho)) == pytest.approx(3e-4, rel=1e-9)


# ---- sph1d.ke_period ----

def wave(v_of_kx: Any, n: int = 64, xmin: float = -0.5, xmax: float = 1.5, amp: float = 1e-4,
         cs: float = 2.0) -> Snapshot:
    """A uniform periodic lattice with v = amp cs v_of_kx(k (x - xmin))."""
    x = xmin + (np.arange(n) + 0.5) * (xmax - xmin) / n
    kx = 2 * math.pi / (xmax - xmin) * (x - xmin)
    return snap({"cs": cs}, {"xmin": xmin, "xmax": xmax, "amplitude": amp}, x=x, v=amp * cs * v_of_kx(kx))


def test_mode_amplitude_projects_on_sin_kx() -> None:
    assert ke_period.mode_amplitude(wave(np.sin)) == pytest.approx(1.0, rel=1e-12)
    # other modes of the lattice are orthogonal to sin(k x) and do not count
    mixed = wave(lambda kx: 0.7 * np.sin(kx) + 0.3 * np.cos(kx) + 0.2 * np.sin(2 * kx) + 0.1)
    assert ke_period.mode_amplitude(mixed) == pytest.approx(0.7, rel=1e-12)
    assert ke_period.mode_amplitude(wave(lambda kx: -0.25 * np.sin(kx))) == pytest.approx(-0.25, rel=1e-12)


def test_fit_amplitude_is_the_square_root_of_the_ke_model() -> None:
    fit = {"period": 0.8, "phase": 0.0, "decay_rate": 0.0}
    assert ke_period.fit_amplitude(fit, 0.0) == 1.0
    assert ke_period.fit_amplitude(fit, 0.4) == pytest.approx(-1.0, rel=1e-12)
    assert ke_period.fit_amplitude(fit, 0.2) == pytest.approx(0.0, abs=1e-12)
    fit = {"period": 0.9, "phase": 0.3, "decay_rate": 0.05}
    t = np.linspace(0.0, 5.0, 11)
    ke = ke_period.ke_model(t, 1.0, fit["decay_rate"], 2 * math.pi / fit["period"], fit["phase"], 0.0)
    amp = np.array([ke_period.fit_amplitude(fit, ti) for ti in t])
    np.testing.assert_allclose(amp ** 2, ke, rtol=1e-12, atol=1e-15)
    assert ke_period.fit_amplitude(fit, 0.9) == pytest.approx(math.cos(2 * math.pi + 0.3) * math.exp(-0.0225))


# ---- sph1d.shocks ----

def tube(n: int = 200, xmin: float = -0.5, xmax: float = 0.5) -> dict[str, np.ndarray]:
    """Sod's initial states on a uniform grid of n particles."""
    x = xmin + (np.arange(n) + 0.5) * (xmax - xmin) / n
    left = x < 0
    return {"x": x, "rho": np.where(left, 1.0, 0.125), "P": np.where(left, 1.0, 0.1)}


def test_initial_states_are_the_medians_away_from_diaphragm_and_walls() -> None:
    d = tube()
    x, rho, p, kind = d["x"], d["rho"].copy(), d["P"].copy(), np.zeros(len(d["x"]), dtype=np.int32)
    smeared = np.abs(x) < 0.1  # the diaphragm's neighbourhood, and the walls', are ignored
    rho[smeared], p[smeared] = 0.5, 0.5
    rho[x < -0.41], rho[x > 0.41] = 7.0, 7.0
    rho[[30, 35, 170]] *= [1.01, 0.99, 1.5]  # a few outliers: the median ignores them
    kind[[25, 175]] = 1  # boundary particles, whatever their state, are not gas
    rho[[25, 175]] = 9.0
    s = snap(params={"xmin": -0.5, "xmax": 0.5}, x=x, rho=rho, P=p, type=kind)
    assert shocks.initial_states(s) == {"rho_l": 1.0, "P_l": 1.0, "rho_r": 0.125, "P_r": 0.1}


def test_boundary_motion_matches_particles_by_id() -> None:
    kind = np.array([1, 1, 0, 0, 0, 0, 1, 1])
    x0 = np.linspace(0.0, 0.7, 8)
    first = snap(params={"nbound": 2}, x=x0, v=np.zeros(8), type=kind)
    order = np.array([7, 6, 5, 4, 3, 2, 1, 0])  # the last snapshot lists them in another order
    x1 = x0.copy()
    x1[1] += 0.001
    x1[6] -= 0.002
    x1[3] += 0.5  # gas moves: not counted
    v1 = np.zeros(8)
    v1[0], v1[7], v1[4] = 0.5, -0.1, 3.0
    last = snap(x=x1[order], v=v1[order], type=kind[order], id=order)
    assert shocks.boundary_motion(first, last) == pytest.approx(
        {"nbound": 2, "count": 4, "ends": 4, "vmax": 0.5, "moved": 0.002}, rel=1e-9)
    # a boundary particle that is not among the end ones
    kind2 = np.array([1, 1, 0, 1, 0, 0, 1, 1])
    first2 = snap(params={"nbound": 2}, x=x0, v=np.zeros(8), type=kind2)
    r = shocks.boundary_motion(first2, snap(x=x0, v=np.zeros(8), type=kind2))
    assert (r["count"], r["ends"], r["moved"], r["vmax"]) == (5, 4, 0.0, 0.0)


def test_plateau_rms_of_the_velocity_error() -> None:
    x = np.array([-0.1, 0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2])
    exact_v = np.full(8, 0.9)
    v = exact_v + np.array([5.0, 5.0, 0.1, -0.1, 0.1, -0.3, 5.0, 5.0])
    kind = np.array([0, 0, 0, 0, 0, 1, 0, 0])  # the one at 0.8 is a boundary particle
    s = snap(x=x, v=v, exact_v=exact_v, type=kind)
    assert shocks.plateau_rms(s, 0.0, 1.0) == pytest.approx(0.1, rel=1e-12)  # ends excluded
    assert shocks.plateau_rms(s, 0.1, 0.5) == pytest.approx(0.1, rel=1e-12)


def test_floor_errors_of_a_synthetic_sod_run() -> None:
    n, v_star = 200, 0.9
    d = tube(n)
    rho0 = d["rho"] * np.where(d["x"] < 0, 1.002, 1.0)  # the lattice's density excess, left
    first = snap(params={"xmin": -0.5, "xmax": 0.5, "rhol": 1.0, "dxleft": 0.005},
                 x=d["x"], rho=rho0, P=d["P"])
    x = d["x"]
    exact_rho = np.where(x < -0.2, 1.0, np.where(x < 0.1, 0.4, 0.25))
    exact_v = np.where(x < -0.2, 0.0, v_star)
    rho = exact_rho * np.where(x < -0.3, 1.01, 1.0)  # 1 % high on the left state
    v = exact_v + v_star * np.where((x > -0.2) & (x < 0.1), 0.02, np.where(x >= 0.1, -0.01, 0.0))
    last = snap({"L1_rho": 0.0042}, x=x, rho=rho, exact_rho=exact_rho, v=v, exact_v=exact_v)
    regions = {"v_star": v_star, "regions": [
        {"name": "left state", "x_lo": None, "x_hi": -0.3},
        {"name": "star, left of contact", "x_lo": -0.2, "x_hi": 0.1},
        {"name": "star, right of contact", "x_lo": 0.1, "x_hi": 0.5}]}
    f = shocks.floor_errors(first, last, regions)
    nleft = int(np.sum(x < -0.3))
    assert f == pytest.approx({"dxleft": 0.005, "lattice_bias": 0.002, "left_median_rel_rho": 0.01,
                               "left_L1_rho": 0.01 * nleft / n, "star_left_rel_v": 0.02,
                               "star_right_rel_v": -0.01, "L1_rho": 0.0042}, rel=1e-9)
