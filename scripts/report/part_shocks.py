"""Steps 13-20 (tex/shocks.tex): the isothermal and Sod shock tubes, energy, equation of state,
viscosity. The values are math-mode LaTeX without $, except those made by pct, tt and esc."""

from __future__ import annotations

from typing import Any

import numpy as np

from emit import L1, L1_HEAD, Emit, esc, fix, m, pct, plain, sci, tt
from sph1d import shocks, snapshots

VISC_RUNS = ("sod_a0_b0", "sod_a0_b2", "sod")  # step 20; the last is alpha = 1, beta = 2
REGION_HEADER = ["region", "$x$ range", "$N$", r"L1$(\rho)$ part", "L1$(v)$ part", "L1$(P)$ part",
                 r"$\langle|\delta v|\rangle/v_*$", r"$\langle\delta v\rangle/v_*$"]


def setup(e: Emit, run: str) -> None:
    """RUN.setup.*: the initial particles of a shock tube (steps 13, 18)."""
    s = e.inp.snap(run, 0)
    x, left, par, st = s["x"], s["x"] < 0, s.params, shocks.initial_states(s)
    e.put(f"{run}.setup", n=e.inp.run_json(run)["n"], nattr=s.attrs["n"], nl=int(left.sum()),
          nr=int((~left).sum()), dxl=sci(np.median(np.diff(x[left])), 4),
          dxr=sci(np.median(np.diff(x[~left])), 4), mmin=sci(s["m"].min(), 4), mmax=sci(s["m"].max(), 4),
          sphrhol=fix(st["rho_l"], 6), sphrhor=fix(st["rho_r"], 6), sphpl=fix(st["P_l"], 6),
          sphpr=fix(st["P_r"], 6), rhol=plain(par["rhol"]), rhor=plain(par["rhor"]),
          ratio=fix(st["rho_l"] / float(par["rhol"]), 6))


def region_row(g: dict[str, Any]) -> list[str]:
    """A row of a regions table: name, x range, N, the parts of the L1 errors, the mean errors of v."""
    lo = r"$-\infty$" if g["x_lo"] is None else m(fix(g["x_lo"], 4))
    hi = r"$+\infty$" if g["x_hi"] is None else m(fix(g["x_hi"], 4))
    parts = [m(sci(g[f"L1_{q}_contribution"], 2, True)) + f" ({100 * g[f'L1_{q}_fraction']:.0f}\\%)" for q in L1]
    return [esc(g["name"]), f"{lo}, {hi}", str(g["n_gas"])] + parts + \
        [m(sci(g[f"mean_{k}_rel_v_error"], 2, True)) for k in ("abs", "signed")]


def tables(e: Emit, run: str) -> None:
    """Tables l1-RUN (the final L1 errors), regions-RUN (regions.json) and its notes RUN.reg.*."""
    s = e.inp.snap(run, -1)
    e.table(f"l1-{run}", ["run", "$t$"] + L1_HEAD,
            [[tt(run), m(sci(s.time, 3))] + [m(sci(s.attrs[f"L1_{q}"], 4)) for q in L1]])
    r = e.inp.json(f"runs/{run}/regions.json")
    rows = [region_row(g) for g in r["regions"]]
    totals = ((r"\textit{sum of regions}", "sum_of_regions", sum(g["n_gas"] for g in r["regions"])),
              (r"\textit{stored L1 attribute}", "stored", r["n_gas"]))
    rows += [[label, "", str(n)] + [m(sci(r["L1"][q][which], 4, True)) for q in L1] + ["", ""]
             for label, which, n in totals]
    e.table(f"regions-{run}", REGION_HEADER, rows, align="lcrrrrrr")
    waves = ", ".join(f"{esc(w['kind'])} at $x = {fix(w['x_lo'], 4)}$" if w["x_lo"] == w["x_hi"] else
                      f"{esc(w['kind'])} on $[{fix(w['x_lo'], 4)}, {fix(w['x_hi'], 4)}]$" for w in r["waves"])
    e.put(f"{run}.reg", file=tt(f"runs/{run}/regions.json"), snap=tt(r["snapshot"]), t=sci(r["time"], 3),
          vstar=fix(r["v_star"], 6), waves=waves, band=plain(r["band_halfwidth_in_mean_h"]))


def isothermal(e: Emit) -> None:
    """Steps 13-15: the isothermal tube (isoshock.*), and the boundaries of both tubes (RUN.bnd.*)."""
    for run in ("isoshock", "sod"):
        s1 = e.inp.snap(run, -1)
        b = shocks.boundary_motion(e.inp.snap(run, 0), s1)
        e.put(f"{run}.bnd", nbound=b["nbound"], count=b["count"], ends=b["ends"], t=sci(s1.time, 3),
              vmax=sci(b["vmax"], 2), moved=sci(b["moved"], 2))
    setup(e, "isoshock")
    s, rj = e.inp.snap("isoshock", -1), e.inp.run_json("isoshock")
    same = abs(s.attrs["L1_rho"] - s.attrs["L1_P"]) <= 1e-12 * abs(s.attrs["L1_rho"])
    e.put("isoshock", tmax=sci(s.params["tmax"], 3), steps=rj.get("steps", "n/a"), t=sci(s.time, 3),
          wall=sci(rj.get("wall_seconds"), 3), snap=tt(s.path.name), same=same and float(s.attrs["cs"]) == 1.0,
          ethermzero=bool(np.all(e.inp.ev("isoshock")["etherm"] == 0)))
    tables(e, "isoshock")


def sod(e: Emit) -> None:
    """Steps 16-19: energy, equation of state, set-up and errors of Sod (sod.*)."""
    s0, s1, ev = e.inp.snap("sod", 0), e.inp.snap("sod", -1), e.inp.ev("sod")
    par = s0.params
    alphau, gradh = float(par.get("alphau", 0) or 0), int(par.get("gradh", 0) or 0)
    e.put("sod.energy", e0=fix(ev["etot"][0], 6), e1=fix(ev["etot"][-1], 6), steps=len(ev["t"]) - 1,
          change=sci(snapshots.energy_change(ev), 3), ekin=fix(ev["ekin"][-1], 5),
          etherm=fix(ev["etherm"][-1], 5), extra=alphau > 0 or gradh != 0, alphau=plain(alphau), gradh=gradh)
    eos0, eos1 = snapshots.eos_residuals(s0), snapshots.eos_residuals(s1)
    e.put("sod.eos", gamma=plain(s0.attrs["gamma"]), p0=sci(eos0["P"], 2), cs0=sci(eos0["cs"], 2),
          p1=sci(eos1["P"], 2))
    e.put("sod", alpha=plain(s0.attrs["alpha"]), beta=plain(s0.attrs["beta"]), nbound=par["nbound"],
          pl=plain(par["pl"]), pr=plain(par["pr"]), t=sci(s1.time, 3), tg=plain(s1.time),
          steps=s1.attrs["step"])
    setup(e, "sod")
    tables(e, "sod")
    regs = e.inp.json("runs/sod/regions.json")["regions"]
    by_v, by_rho = (sorted(regs, key=lambda g: -g[f"L1_{q}_contribution"]) for q in ("v", "rho"))
    frac = lambda g, q: f"{100 * g[f'L1_{q}_fraction']:.0f}"  # noqa: E731
    star = [g for g in regs if g["name"].startswith("star")]
    e.put("sod.l1", v1=esc(by_v[0]["name"]), v1frac=frac(by_v[0], "v"), v2=esc(by_v[1]["name"]),
          v2frac=frac(by_v[1], "v"), rho1=esc(by_rho[0]["name"]), rho1frac=frac(by_rho[0], "rho"),
          star=", ".join(f"{esc(g['name'])}: ${sci(100 * g['mean_signed_rel_v_error'], 2)}\\,\\%$" for g in star),
          offset=bool(star) and all(g["mean_signed_rel_v_error"] >= 0.9 * g["mean_abs_rel_v_error"] for g in star))


def viscosity(e: Emit) -> None:
    """Step 20: table sod-visc and visc.*, the three viscosity settings compared."""
    rows, info = [], {}
    plateau = {g["name"]: g for g in e.inp.json("runs/sod/regions.json")["regions"]}["star, right of contact"]
    for run in VISC_RUNS:
        s, rj = e.inp.snap(run, -1), e.inp.run_json(run)
        x, par = s["x"], s.params
        info[run] = d = dict(L1=float(s.attrs["L1_rho"]), e=snapshots.energy_change(e.inp.ev(run)),
                             out=int(np.sum((x < float(par["xmin"])) | (x > float(par["xmax"])))),
                             scatter=shocks.plateau_rms(s, plateau["x_lo"], plateau["x_hi"]),
                             steps=rj.get("steps"), xmin=fix(np.min(x), 3), vmin=fix(np.min(s["v"]), 2))
        rows.append([tt(run), f"{plain(s.attrs['alpha'])}, {plain(s.attrs['beta'])}"]
                    + [m(sci(s.attrs[f"L1_{q}"], 3)) for q in L1] + [m(sci(d["e"], 2)), m(sci(d["scatter"], 2)),
                       str(d["steps"]), m(sci(rj.get("wall_seconds"), 3)), str(d["out"])])
    e.table("sod-visc", ["run", r"$\alpha,\beta$"] + L1_HEAD + [r"$\max|\Delta E|/E_0$",
            r"rms $\delta v$, plateau", "steps", "wall [s]", "outside"], rows, align="llrrrrrrrr")
    a00, a02, a12 = (info[r] for r in VISC_RUNS)
    e.put("visc", best=tt(min(info, key=lambda k: info[k]["L1"])), ratio00=f"{a00['L1'] / a12['L1']:.0f}",
          drift00=pct(a00["e"], 2), left00=a00["out"] > 0, out00=a00["out"], xmin00=a00["xmin"],
          vmin00=a00["vmin"], steps00=a00["steps"], steps12=a12["steps"],
          ratio02=fix(a02["L1"] / a12["L1"], 2), scatter02=sci(a02["scatter"], 2),
          scatter12=sci(a12["scatter"], 2), scatterratio=fix(a02["scatter"] / a12["scatter"], 1))


PARTS = [isothermal, sod, viscosity]
