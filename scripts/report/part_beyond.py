"""Numbers of "Beyond the specification" (tex/beyond.tex): the wave and Sod
against resolution, the viscous decay rate, the h_fac study, the runs."""

from __future__ import annotations

import math

import numpy as np

from emit import RUNS, Emit, Missing, fix, m, pct, pm, sci, tt

L1 = ("rho", "v", "P")


def put(e: Emit, prefix: str, **values: str | bool) -> None:
    """\\val{prefix.name} for each keyword; True/False are written as yes/no."""
    for k, v in values.items():
        e.val(f"{prefix}.{k}", ("yes" if v else "no") if isinstance(v, bool) else v)


def order(orders: list[float], i: int) -> str:
    """The pairwise order between rows i-1 and i (none for the first row)."""
    return m(fix(orders[i - 1], 3)) if i > 0 else ""


def wave_convergence(e: Emit) -> None:
    """The wave period error against N, fixed and variable h."""
    f, v = (e.inp.json("runs/wave_convergence/convergence.json")[k] for k in ("fixed", "varh"))
    fe, ve, th, vi = f["rel_error"], v["rel_error"], f["theory_rel_error"], v["n"].index
    e.table("wconv", ["$N$", r"fixed $h$: $T\pm1\sigma$", "error", "dispersion rel.", "order",
                      "variable $h$: error", "order"],
            [[str(n), m(pm(f["period"][i], f["period_sigma"][i])), pct(fe[i], 4), pct(th[i], 4),
              order(f["pairwise_order"], i)]
             + ([pct(ve[vi(n)], 4), order(v["pairwise_order"], vi(n))] if n in v["n"] else ["--", "--"])
             for i, n in enumerate(f["n"])])
    diffs = [abs(a - b) for a, b in zip(fe, th)]
    hfac = float(e.inp.snap("wave", 0).attrs["hfac"])
    put(e, "wconv", ns=", ".join(map(str, f["n"])), nprev=str(f["n"][-2]), nlast=str(f["n"][-1]),
        fixedorder=fix(f["order"], 3), fixedprev=pct(fe[-2], 3), fixedlast=pct(fe[-1], 3),
        varhorder=fix(v["order"], 3), varhprev=pct(ve[-2], 3), varhlast=pct(ve[-1], 3),
        level=abs(fe[-1] / fe[-2]) > 0.8 and abs(ve[-1] / ve[-2]) > 0.8, theorylast=pct(th[-1], 3),
        maxdiff=pct(max(diffs), 4), maxdiffn=str(f["n"][diffs.index(max(diffs))]),
        hfac=f"{hfac:g}", neighbours=fix(4 * hfac, 1))


def viscosity(e: Emit) -> None:
    """The measured KE decay rate of the viscous wave against linear theory."""
    runs = e.inp.json("runs/wave_viscosity/viscosity.json")["runs"]
    e.table("wvisc", ["$N$", r"measured $\Gamma\pm1\sigma$", "lattice sum",
                     r"$\frac{7}{30}\alpha c_s h k^2$", "meas./lattice", "meas./continuum"],
            [[str(r["n"]), m(f"{sci(r['measured'], 4)} \\pm {sci(r['measured_sigma'], 2)}"),
              m(sci(r["theory_lattice"], 4)), m(sci(r["theory_continuum"], 4)),
              m(fix(r["ratio_lattice"], 4)), m(fix(r["ratio_continuum"], 4))] for r in runs])
    n, gamma = [r["n"] for r in runs], [r["measured"] for r in runs]
    dl, dc = ([abs(1 - r[k]) for r in runs] for k in ("ratio_lattice", "ratio_continuum"))
    flagged = []
    for r in runs:
        p = e.inp.json(f"runs/wave_visc_n{r['n']}/period.json")
        if not p.get("agree_3sigma", True):
            flagged.append(f"$N = {r['n']}$ ($T_{{\\rm fit}} = {fix(p['period'], 7)}$, $T_{{\\rm min}} "
                           f"= {fix(p['period_minima'], 7)}$, ${fix(p['nsigma'], 1)}\\sigma$)")
    put(e, "wvisc", count=str(len(runs)), latticemax=pct(max(dl), 1), continuummax=pct(max(dc), 1),
        slope=fix(np.polyfit(np.log(n), np.log(gamma), 1)[0] if len(runs) > 1 else None, 3),
        toward=all(np.diff(dl) < 0), away=all(np.diff(dc) > 0),
        flagged=bool(flagged), flaggedlist="; ".join(flagged))


def sod_convergence(e: Emit) -> None:
    """The Sod L1 errors against the spacing, with their orders."""
    c = e.inp.json("runs/sod_convergence/convergence.json")
    rows = [[m(sci(dx, 4)), str(c["n"][i])]
            + [x for q in L1 for x in (m(sci(c[f"L1_{q}"][i], 4)), order(c[f"pairwise_order_{q}"], i))]
            for i, dx in enumerate(c["dxleft"])]
    rows.append([r"\textit{fit}", ""] + [x for q in L1 for x in ("", m(fix(c[f"order_{q}"], 3)))])
    e.table("sconv", [r"$\Delta x_L$", "$n$", r"L1$(\rho)$", "order", "L1$(v)$", "order",
                      "L1$(P)$", "order"], rows)
    factors, po = [f"{c['dxleft'][0] / dx:g}" for dx in c["dxleft"]], c["pairwise_order_rho"]
    put(e, "sconv", factors=", ".join(factors[:-1]) + " and " + factors[-1], time=sci(c["time"], 3),
        orderrho=fix(c["order_rho"], 2), orderv=fix(c["order_v"], 2), orderP=fix(c["order_P"], 2),
        pofirst=fix(po[0], 2), polast=fix(po[-1], 2), level=po[-1] < 0.5 * po[0])


def sod_floor(e: Emit) -> None:
    """Two errors of the Sod runs that do not fall with the spacing, from their snapshots."""
    c, regions = e.inp.json("runs/sod_convergence/convergence.json"), e.inp.json("runs/sod/regions.json")
    reg = {g["name"]: g for g in regions["regions"]}
    stars = [reg["star, left of contact"], reg["star, right of contact"]]
    rows, deltas, parts, l1s, offs = [], [], [], [], []
    for run in (r.split("/")[-1] for r in c["runs"]):
        s0, s1 = e.inp.snap(run, 0), e.inp.snap(run, -1)
        x0, x1, g1 = s0["x"], s1["x"], s1["type"] == 0
        far = (s0["type"] == 0) & (x0 < -0.1) & (x0 > float(s0.params["xmin"]) + 0.1)
        deltas.append(float(np.median(s0["rho"][far])) / float(s0.params["rhol"]) - 1)
        left = g1 & (x1 < reg["left state"]["x_hi"])
        drho = s1["rho"][left] - s1["exact_rho"][left]
        parts.append(float(np.sum(np.abs(drho))) / int(g1.sum()))
        dv = (s1["v"] - s1["exact_v"]) / regions["v_star"]
        offs.append([float(np.mean(dv[g1 & (x1 > st["x_lo"]) & (x1 < st["x_hi"])])) for st in stars])
        l1s.append(float(s1.attrs["L1_rho"]))
        rows.append([m(sci(float(s0.params["dxleft"]), 4)), m(sci(deltas[-1], 4)),
                     m(sci(float(np.median(drho / s1["exact_rho"][left])), 4)), m(sci(parts[-1], 3))]
                    + [pct(o, 2) for o in offs[-1]] + [m(sci(l1s[-1], 3))])
    e.table("floor", [r"$\Delta x_L$", r"$\delta$ at $t=0$", r"left: median $\delta\rho/\rho$",
                      r"left: L1$(\rho)$ part", r"star L: $\langle\delta v\rangle/v_*$",
                      r"star R: $\langle\delta v\rangle/v_*$", r"L1$(\rho)$"], rows, align="r" * 7)
    put(e, "floor", spread=sci((max(deltas) - min(deltas)) / abs(np.mean(deltas)), 1),
        partfirst=sci(parts[0], 3), partlast=sci(parts[-1], 3), partfrac=pct(parts[-1] / l1s[-1], 0),
        starLfirst=pct(offs[0][0], 2), starLlast=pct(offs[-1][0], 2), starRfirst=pct(offs[0][1], 2),
        starRlast=pct(offs[-1][1], 2), factor=f"{c['dxleft'][0] / c['dxleft'][-1]:g}")


def hfac_study(e: Emit) -> None:
    """The variable-h wave period error beside the Sod velocity bias, per h_fac."""
    rows = e.inp.json("runs/hfac_study/hfac.json")["rows"]
    e.table("hfac", ["$h_{\\rm fac}$", "wave period error", "Sod fan bias", "star bias", "Sod L1$(v)$"],
            [[m(fix(r["hfac"], 2)), pct(r["wave_period_rel_error"], 3), pct(r["sod_fan_rel_v_bias"], 3),
              pct(r["sod_star_left_rel_v_bias"], 3), m(sci(r["sod_L1_v"], 3))] for r in rows])
    put(e, "hfac", samesign=all((r["wave_period_rel_error"] < 0) == (r["sod_fan_rel_v_bias"] > 0)
                                for r in rows))


def inventory(e: Emit) -> None:
    """Every run of the pipeline, from its run.json, in tables of at most 60 rows (a page)."""
    rows = []
    for name in sorted(f.parent.name for f in RUNS.glob("*/run.json")):
        try:
            j = e.inp.run_json(name)
        except ValueError:
            rows.append([tt(name), r"\multicolumn{6}{l}{unreadable}"])
            continue
        rows.append([tt(name), str(j.get("n", "")), str(j.get("steps", "")), m(sci(j.get("t_end"), 3)),
                     m(fix(j.get("wall_seconds"), 3)), m(sci(j.get("ns_per_particle_step"), 3)),
                     str(j.get("threads", ""))])
    if not rows:
        raise Missing("runs/*/run.json")
    per = math.ceil(len(rows) / math.ceil(len(rows) / 60))
    for k in range(0, len(rows), per):
        e.table(f"runs-{k // per + 1}", ["run", "$n$", "steps", r"$t_{\rm end}$", "wall [s]",
                                         "ns/(particle step)", "threads"], rows[k:k + per])


PARTS = [wave_convergence, viscosity, sod_convergence, sod_floor, hfac_study, inventory]
