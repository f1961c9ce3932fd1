"""Steps 13-20 (tex/shocks.tex): the isothermal and Sod shock tubes, energy, equation of state,
viscosity. The values are math-mode LaTeX without $, except those made by pct, tt and esc."""

from __future__ import annotations

from typing import Any

import numpy as np

from emit import Emit, esc, fix, m, pct, sci, tt

VISC_RUNS = ("sod_a0_b0", "sod_a0_b2", "sod")  # step 20; the last is alpha = 1, beta = 2
Q = ("rho", "v", "P")
L1_HEADER = ["run", "$t$", r"L1$(\rho)$", "L1$(v)$", "L1$(P)$"]
REGION_HEADER = ["region", "$x$ range", "$N$", r"L1$(\rho)$ part", "L1$(v)$ part", "L1$(P)$ part",
                 r"$\langle|\delta v|\rangle/v_*$", r"$\langle\delta v\rangle/v_*$"]


def put(e: Emit, prefix: str, **values: Any) -> None:
    """e.val("prefix.name", value) for each keyword; a bool becomes yes/no."""
    for name, v in values.items():
        e.val(f"{prefix}.{name}", ("yes" if v else "no") if isinstance(v, (bool, np.bool_)) else v)


def energy_change(e: Emit, run: str) -> float:
    """max_t |E - E_0|/E_0 of ev.txt's etot."""
    et = e.inp.ev(run)["etot"]
    return float(np.max(np.abs(et - et[0])) / abs(et[0]))


def setup(e: Emit, run: str) -> None:
    """RUN.setup.*: the initial particles of a shock tube (steps 13, 18)."""
    s = e.inp.snap(run, 0)
    x, left, par, gas = s["x"], s["x"] < 0, s.params, s["type"] == 0
    far = (gas & (x < -0.1) & (x > float(par["xmin"]) + 0.1),  # 0.1 from the walls and x = 0
           gas & (x > 0.1) & (x < float(par["xmax"]) - 0.1))
    (rl, pl), (rr, pr) = ((np.median(s["rho"][f]), np.median(s["P"][f])) for f in far)
    put(e, f"{run}.setup", n=e.inp.run_json(run)["n"], nattr=s.attrs["n"], nl=int(left.sum()),
        nr=int((~left).sum()), dxl=sci(np.median(np.diff(x[left])), 4),
        dxr=sci(np.median(np.diff(x[~left])), 4), mmin=sci(s["m"].min(), 4), mmax=sci(s["m"].max(), 4),
        sphrhol=fix(rl, 6), sphrhor=fix(rr, 6), sphpl=fix(pl, 6), sphpr=fix(pr, 6),
        rhol=f"{par['rhol']:g}", rhor=f"{par['rhor']:g}", ratio=fix(rl / float(par["rhol"]), 6))


def region_row(g: dict[str, Any]) -> list[str]:
    """A row of a regions table: name, x range, N, the parts of the L1 errors, the mean errors of v."""
    lo = r"$-\infty$" if g["x_lo"] is None else m(fix(g["x_lo"], 4))
    hi = r"$+\infty$" if g["x_hi"] is None else m(fix(g["x_hi"], 4))
    parts = [m(sci(g[f"L1_{q}_contribution"], 2, True)) + f" ({100 * g[f'L1_{q}_fraction']:.0f}\\%)" for q in Q]
    return [esc(g["name"]), f"{lo}, {hi}", str(g["n_gas"])] + parts + \
        [m(sci(g[f"mean_{k}_rel_v_error"], 2, True)) for k in ("abs", "signed")]


def tables(e: Emit, run: str) -> None:
    """Tables l1-RUN (the final L1 errors), regions-RUN (regions.json) and its notes RUN.reg.*."""
    s = e.inp.snap(run, -1)
    e.table(f"l1-{run}", L1_HEADER, [[tt(run), m(sci(s.time, 3))] + [m(sci(s.attrs[f"L1_{q}"], 4)) for q in Q]])
    r = e.inp.json(f"runs/{run}/regions.json")
    rows = [region_row(g) for g in r["regions"]]
    totals = ((r"\textit{sum of regions}", "sum_of_regions", sum(g["n_gas"] for g in r["regions"])),
              (r"\textit{stored L1 attribute}", "stored", r["n_gas"]))
    rows += [[label, "", str(n)] + [m(sci(r["L1"][q][which], 4, True)) for q in Q] + ["", ""]
             for label, which, n in totals]
    e.table(f"regions-{run}", REGION_HEADER, rows, align="lcrrrrrr")
    waves = ", ".join(f"{esc(w['kind'])} at $x = {fix(w['x_lo'], 4)}$" if w["x_lo"] == w["x_hi"] else
                      f"{esc(w['kind'])} on $[{fix(w['x_lo'], 4)}, {fix(w['x_hi'], 4)}]$" for w in r["waves"])
    put(e, f"{run}.reg", file=tt(f"runs/{run}/regions.json"), snap=tt(r["snapshot"]), t=sci(r["time"], 3),
        vstar=fix(r["v_star"], 6), waves=waves, band=f"{r['band_halfwidth_in_mean_h']:g}")


def isothermal(e: Emit) -> None:
    """Steps 13-15: the isothermal tube (isoshock.*), and the boundaries of both tubes (RUN.bnd.*)."""
    for run in ("isoshock", "sod"):
        s0, s1 = e.inp.snap(run, 0), e.inp.snap(run, -1)
        b0, b1, nb, n = s0["type"] != 0, s1["type"] != 0, int(s0.params["nbound"]), int(s0.attrs["n"])
        x0 = dict(zip(s0["id"][b0].tolist(), s0["x"][b0].tolist()))
        moved = max(abs(x - x0.get(i, np.nan)) for i, x in zip(s1["id"][b1].tolist(), s1["x"][b1].tolist()))
        put(e, f"{run}.bnd", nbound=nb, count=int(b0.sum()), ends=int(b0[:nb].sum() + b0[n - nb:].sum()),
            t=sci(s1.time, 3), vmax=sci(np.max(np.abs(s1["v"][b1])), 2), moved=sci(moved, 2))
    setup(e, "isoshock")
    s, rj = e.inp.snap("isoshock", -1), e.inp.run_json("isoshock")
    same = abs(s.attrs["L1_rho"] - s.attrs["L1_P"]) <= 1e-12 * abs(s.attrs["L1_rho"])
    put(e, "isoshock", tmax=sci(s.params["tmax"], 3), steps=rj.get("steps", "n/a"), t=sci(s.time, 3),
        wall=sci(rj.get("wall_seconds"), 3), snap=tt(s.path.name), same=same and float(s.attrs["cs"]) == 1.0,
        ethermzero=bool(np.all(e.inp.ev("isoshock")["etherm"] == 0)))
    tables(e, "isoshock")


def sod(e: Emit) -> None:
    """Steps 16-19: energy, equation of state, set-up and errors of Sod (sod.*)."""
    s0, s1, ev = e.inp.snap("sod", 0), e.inp.snap("sod", -1), e.inp.ev("sod")
    gam, par = float(s0.attrs["gamma"]), s0.params
    alphau, gradh = float(par.get("alphau", 0) or 0), int(par.get("gradh", 0) or 0)
    put(e, "sod.energy", e0=fix(ev["etot"][0], 6), e1=fix(ev["etot"][-1], 6), steps=len(ev["t"]) - 1,
        change=sci(energy_change(e, "sod"), 3), ekin=fix(ev["ekin"][-1], 5), etherm=fix(ev["etherm"][-1], 5),
        extra=alphau > 0 or gradh != 0, alphau=f"{alphau:g}", gradh=gradh)
    gas = [{q: s[q][s["type"] == 0] for q in ("rho", "u", "P", "cs")} for s in (s0, s1)]
    p0, p1 = (np.max(np.abs(g["P"] - (gam - 1) * g["rho"] * g["u"]) / g["P"]) for g in gas)
    cs0 = np.max(np.abs(gas[0]["cs"] - np.sqrt(gam * (gam - 1) * gas[0]["u"])) / gas[0]["cs"])
    put(e, "sod.eos", gamma=f"{gam:g}", p0=sci(p0, 2), cs0=sci(cs0, 2), p1=sci(p1, 2))
    put(e, "sod", alpha=f"{s0.attrs['alpha']:g}", beta=f"{s0.attrs['beta']:g}", nbound=par["nbound"],
        pl=f"{par['pl']:g}", pr=f"{par['pr']:g}", t=sci(s1.time, 3), tg=f"{s1.time:g}", steps=s1.attrs["step"])
    setup(e, "sod")
    tables(e, "sod")
    regs = e.inp.json("runs/sod/regions.json")["regions"]
    by_v, by_rho = (sorted(regs, key=lambda g: -g[f"L1_{q}_contribution"]) for q in ("v", "rho"))
    frac = lambda g, q: f"{100 * g[f'L1_{q}_fraction']:.0f}"  # noqa: E731
    star = [g for g in regs if g["name"].startswith("star")]
    put(e, "sod.l1", v1=esc(by_v[0]["name"]), v1frac=frac(by_v[0], "v"), v2=esc(by_v[1]["name"]),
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
        sel = (s["type"] == 0) & (x > plateau["x_lo"]) & (x < plateau["x_hi"])
        info[run] = d = dict(L1=float(s.attrs["L1_rho"]), e=energy_change(e, run), steps=rj.get("steps"),
                             out=int(np.sum((x < float(par["xmin"])) | (x > float(par["xmax"])))),
                             scatter=float(np.sqrt(np.mean((s["v"][sel] - s["exact_v"][sel]) ** 2))),
                             xmin=fix(np.min(x), 3), vmin=fix(np.min(s["v"]), 2))
        rows.append([tt(run), f"{s.attrs['alpha']:g}, {s.attrs['beta']:g}"]
                    + [m(sci(s.attrs[f"L1_{q}"], 3)) for q in Q] + [m(sci(d["e"], 2)), m(sci(d["scatter"], 2)),
                       str(d["steps"]), m(sci(rj.get("wall_seconds"), 3)), str(d["out"])])
    e.table("sod-visc", ["run", r"$\alpha,\beta$"] + L1_HEADER[2:] + [r"$\max|\Delta E|/E_0$",
            r"rms $\delta v$, plateau", "steps", "wall [s]", "outside"], rows, align="llrrrrrrrr")
    a00, a02, a12 = (info[r] for r in VISC_RUNS)
    put(e, "visc", best=tt(min(info, key=lambda k: info[k]["L1"])), ratio00=f"{a00['L1'] / a12['L1']:.0f}",
        drift00=pct(a00["e"], 2), left00=a00["out"] > 0, out00=a00["out"], xmin00=a00["xmin"],
        vmin00=a00["vmin"], steps00=a00["steps"], steps12=a12["steps"],
        ratio02=fix(a02["L1"] / a12["L1"], 2), scatter02=sci(a02["scatter"], 2),
        scatter12=sci(a12["scatter"], 2), scatterratio=fix(a02["scatter"] / a12["scatter"], 1))


PARTS = [isothermal, sod, viscosity]
