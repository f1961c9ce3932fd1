"""Numbers of steps 9-12 (tex/wave.tex): the wave runs' period fits, variable h, viscosity."""

from __future__ import annotations

import math

import numpy as np

from emit import Emit, fix, m, pct, pm, sci, tt
from part_setup import put

RUNS = ("wave", "wave_varh", "wave_visc")  # steps 9, 11 and 12


def periods(e: Emit) -> None:
    """Steps 9, 11, 12: each run's period fit (values, Table tab:wave) and final amplitude."""
    rows = []
    for run in RUNS:
        p, s = e.inp.json(f"runs/{run}/period.json"), e.inp.snap(run, 0)
        T, err = pm(p["period"], p["period_sigma"]), pct(p["rel_error"], 3)
        Tmin = pm(p["period_minima"], p["period_minima_sigma"])
        tmax = float(s.params["tmax"])
        put(e, "period." + run.replace("_", "-"), period=T, minima=Tmin, error=err,
            expected=fix(p["expected"], 4), nminima=p["n_minima"],
            agree="yes" if p.get("agree_3sigma") else "no", tmax=f"{tmax:g}",
            dt=sci(p["rel_error"] * p["expected"], 4), nperiods=f"{tmax / p['expected']:g}",
            nsigma=sci(abs(p["rel_error"] * p["expected"]) / p["period_sigma"], 2),
            decay=sci(p["decay_rate"], 4), decaysigma=sci(p["decay_sigma"], 2))
        rows.append([tt(run), f"{s.attrs['alpha']:g}, {s.attrs['beta']:g}", m(T), m(Tmin),
                     m(fix(p["expected"], 4)), err,
                     m(f"{sci(p['decay_rate'], 3)} \\pm {sci(p['decay_sigma'], 2)}")])
    e.table("wave-periods", ["run", r"$\alpha,\beta$", r"period $T$ (KE fit) $\pm1\sigma$",
                             r"$T$ (KE minima) $\pm1\sigma$", "expected", r"$T$ error",
                             r"KE decay $\Gamma \pm 1\sigma$"], rows)
    rows = []  # step 9: the final sin(k x) amplitude over A, and its prediction from the fit
    for run in RUNS:
        s, p = e.inp.snap(run, -1), e.inp.json(f"runs/{run}/period.json")
        xmin, t = float(s.params["xmin"]), s.time
        k = 2 * math.pi / (float(s.params["xmax"]) - xmin)
        meas = 2 * np.mean(s["v"] * np.sin(k * (s["x"] - xmin))) / \
            (float(s.params["amplitude"]) * float(s.attrs["cs"]))
        pred = math.cos(2 * math.pi * t / p["period"] + p["phase"]) * \
            math.exp(-0.5 * p["decay_rate"] * t)
        rows.append([tt(run), m(sci(t, 3)), m(fix(meas, 4)), m(fix(pred, 4))])
    e.table("wave-amplitudes",
            ["run", "$t$", "measured", r"$\cos(2\pi t/T+\phi)e^{-\Gamma t/2}$"], rows)


def varh(e: Emit) -> None:
    """Steps 10, 11: eq. (7) in wave_varh, and its period error against N."""
    s = e.inp.snap("wave_varh", 0)
    g, hfac = s["type"] == 0, float(s.attrs["hfac"])
    h, rho = s["h"][g], s["rho"][g]
    put(e, "step10", nhiter=s.params["nh_iter"], hfac=f"{hfac:g}",
        hdx=fix(np.mean(h) / np.median(np.diff(s["x"])), 6),
        rho=fix(np.mean(rho) / float(s.params["rho0"]), 6),
        resid=sci(np.max(np.abs(h * rho / (hfac * s["m"][g]) - 1)), 2))
    v = e.inp.json("runs/wave_convergence/convergence.json")["varh"]  # step 11: against N
    err = v["rel_error"]
    ratio = abs(err[-1] / err[-2])
    put(e, "step11", n0=v["n"][0], n1=v["n"][-1], e0=pct(err[0], 3), e1=pct(err[-1], 3),
        ratio=fix(ratio, 3), flat="yes" if ratio > 0.8 else "no")


def viscosity(e: Emit) -> None:
    """Step 12: the viscous run and the linear theory of its decay (viscosity.json)."""
    s = e.inp.snap("wave_visc", 0)
    n = int(s.attrs["n"])
    put(e, "step12", alpha=f"{s.attrs['alpha']:g}", beta=f"{s.attrs['beta']:g}", n=n)
    p = e.inp.json("runs/wave_visc/period.json")
    runs = e.inp.json("runs/wave_viscosity/viscosity.json")["runs"]
    r = next((r for r in runs if int(r["n"]) == n), None)
    e.val("step12.found", "yes" if r else "no")
    if r:
        same = abs(r["measured"] - p["decay_rate"]) <= 1e-12 * abs(p["decay_rate"])
        put(e, "step12", lattice=sci(r["theory_lattice"], 4), measured=sci(r["measured"], 4),
            continuum=sci(r["theory_continuum"], 4), rlattice=fix(r["ratio_lattice"], 4),
            rcontinuum=fix(r["ratio_continuum"], 4), same="yes" if same else "no")


PARTS = [periods, varh, viscosity]
