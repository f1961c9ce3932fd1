"""Numbers of steps 9-12 (tex/wave.tex): the wave runs' period fits, variable h, viscosity."""

from __future__ import annotations

import numpy as np

from emit import Emit, fix, m, pct, plain, pm, sci, tt
from sph1d import ke_period, snapshots

RUNS = ("wave", "wave_varh", "wave_visc")  # steps 9, 11 and 12


def periods(e: Emit) -> None:
    """Steps 9, 11, 12: each run's period fit (values, Table tab:wave)."""
    rows = []
    for run in RUNS:
        p, s = e.inp.json(f"runs/{run}/period.json"), e.inp.snap(run, 0)
        T, Tmin = pm(p["period"], p["period_sigma"]), pm(p["period_minima"], p["period_minima_sigma"])
        err, dt, tmax = pct(p["rel_error"], 3), p["rel_error"] * p["expected"], float(s.params["tmax"])
        e.put("period." + run.replace("_", "-"), period=T, minima=Tmin, error=err,
              expected=fix(p["expected"], 4), nminima=p["n_minima"], agree=bool(p.get("agree_3sigma")),
              tmax=plain(tmax), dt=sci(dt, 4), nperiods=plain(tmax / p["expected"]),
              nsigma=sci(abs(dt) / p["period_sigma"], 2), decay=sci(p["decay_rate"], 4),
              decaysigma=sci(p["decay_sigma"], 2))
        rows.append([tt(run), f"{plain(s.attrs['alpha'])}, {plain(s.attrs['beta'])}", m(T), m(Tmin),
                     m(fix(p["expected"], 4)), err,
                     m(f"{sci(p['decay_rate'], 3)} \\pm {sci(p['decay_sigma'], 2)}")])
    e.table("wave-periods", ["run", r"$\alpha,\beta$", r"period $T$ (KE fit) $\pm1\sigma$",
                             r"$T$ (KE minima) $\pm1\sigma$", "expected", r"$T$ error",
                             r"KE decay $\Gamma \pm 1\sigma$"], rows)


def amplitudes(e: Emit) -> None:
    """Step 9: each run's final mode amplitude over A, and its prediction from the fit."""
    rows = []
    for run in RUNS:
        s, p = e.inp.snap(run, -1), e.inp.json(f"runs/{run}/period.json")
        rows.append([tt(run), m(sci(s.time, 3)), m(fix(ke_period.mode_amplitude(s), 4)),
                     m(fix(ke_period.fit_amplitude(p, s.time), 4))])
    e.table("wave-amplitudes", ["run", "$t$", "measured", r"$\cos(2\pi t/T+\phi)e^{-\Gamma t/2}$"], rows)


def varh(e: Emit) -> None:
    """Steps 10, 11: eq. (7) in wave_varh, and its period error against N."""
    s = e.inp.snap("wave_varh", 0)
    gas = s["type"] == 0
    e.put("step10", nhiter=s.params["nh_iter"], hfac=plain(s.attrs["hfac"]),
          hdx=fix(np.mean(s["h"][gas]) / np.median(np.diff(s["x"])), 6),
          rho=fix(np.mean(s["rho"][gas]) / float(s.params["rho0"]), 6),
          resid=sci(snapshots.smoothing_residual(s), 2))
    v = e.inp.json("runs/wave_convergence/convergence.json")["varh"]  # step 11: against N
    err = v["rel_error"]
    ratio = abs(err[-1] / err[-2])
    e.put("step11", n0=v["n"][0], n1=v["n"][-1], e0=pct(err[0], 3), e1=pct(err[-1], 3),
          ratio=fix(ratio, 3), flat=ratio > 0.8)


def viscosity(e: Emit) -> None:
    """Step 12: the viscous run and the linear theory of its decay (viscosity.json)."""
    s = e.inp.snap("wave_visc", 0)
    n = int(s.attrs["n"])
    e.put("step12", alpha=plain(s.attrs["alpha"]), beta=plain(s.attrs["beta"]), n=n)
    p = e.inp.json("runs/wave_visc/period.json")
    r = next((r for r in e.inp.json("runs/wave_viscosity/viscosity.json")["runs"] if int(r["n"]) == n), None)
    e.put("step12", found=r is not None)
    if r:
        e.put("step12", lattice=sci(r["theory_lattice"], 4), measured=sci(r["measured"], 4),
              continuum=sci(r["theory_continuum"], 4), rlattice=fix(r["ratio_lattice"], 4),
              rcontinuum=fix(r["ratio_continuum"], 4),
              same=abs(r["measured"] - p["decay_rate"]) <= 1e-12 * abs(p["decay_rate"]))


PARTS = [periods, amplitudes, varh, viscosity]
