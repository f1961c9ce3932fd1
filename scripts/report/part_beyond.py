"""Numbers of "Beyond the specification" (tex/beyond.tex): the wave and Sod
against resolution, the viscous decay rate, the h_fac study, the runs."""

from __future__ import annotations

import math

import numpy as np

from emit import L1, Emit, Missing, fix, m, pct, plain, pm, sci, tt
from sph1d import shocks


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
    e.put("wconv", ns=", ".join(map(str, f["n"])), nprev=str(f["n"][-2]), nlast=str(f["n"][-1]),
          fixedorder=fix(f["order"], 3), fixedprev=pct(fe[-2], 3), fixedlast=pct(fe[-1], 3),
          varhorder=fix(v["order"], 3), varhprev=pct(ve[-2], 3), varhlast=pct(ve[-1], 3),
          level=abs(fe[-1] / fe[-2]) > 0.8 and abs(ve[-1] / ve[-2]) > 0.8, theorylast=pct(th[-1], 3),
          maxdiff=pct(max(diffs), 4), maxdiffn=str(f["n"][diffs.index(max(diffs))]),
          hfac=plain(hfac), neighbours=fix(4 * hfac, 1))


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
    e.put("wvisc", count=str(len(runs)), latticemax=pct(max(dl), 1), continuummax=pct(max(dc), 1),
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
    factors, po = [plain(c["dxleft"][0] / dx) for dx in c["dxleft"]], c["pairwise_order_rho"]
    e.put("sconv", factors=", ".join(factors[:-1]) + " and " + factors[-1], time=sci(c["time"], 3),
          orderrho=fix(c["order_rho"], 2), orderv=fix(c["order_v"], 2), orderP=fix(c["order_P"], 2),
          pofirst=fix(po[0], 2), polast=fix(po[-1], 2), level=po[-1] < 0.5 * po[0])


def sod_floor(e: Emit) -> None:
    """Two errors of the Sod runs that do not fall with the spacing, from their snapshots."""
    c, regions = e.inp.json("runs/sod_convergence/convergence.json"), e.inp.json("runs/sod/regions.json")
    runs = [r.split("/")[-1] for r in c["runs"]]
    f = [shocks.floor_errors(e.inp.snap(run, 0), e.inp.snap(run, -1), regions) for run in runs]
    e.table("floor", [r"$\Delta x_L$", r"$\delta$ at $t=0$", r"left: median $\delta\rho/\rho$",
                      r"left: L1$(\rho)$ part", r"star L: $\langle\delta v\rangle/v_*$",
                      r"star R: $\langle\delta v\rangle/v_*$", r"L1$(\rho)$"],
            [[m(sci(r["dxleft"], 4)), m(sci(r["lattice_bias"], 4)), m(sci(r["left_median_rel_rho"], 4)),
              m(sci(r["left_L1_rho"], 3)), pct(r["star_left_rel_v"], 2), pct(r["star_right_rel_v"], 2),
              m(sci(r["L1_rho"], 3))] for r in f], align="r" * 7)
    deltas = [r["lattice_bias"] for r in f]
    e.put("floor", spread=sci((max(deltas) - min(deltas)) / abs(np.mean(deltas)), 1),
          partfirst=sci(f[0]["left_L1_rho"], 3), partlast=sci(f[-1]["left_L1_rho"], 3),
          partfrac=pct(f[-1]["left_L1_rho"] / f[-1]["L1_rho"], 0),
          starLfirst=pct(f[0]["star_left_rel_v"], 2), starLlast=pct(f[-1]["star_left_rel_v"], 2),
          starRfirst=pct(f[0]["star_right_rel_v"], 2), starRlast=pct(f[-1]["star_right_rel_v"], 2),
          factor=plain(c["dxleft"][0] / c["dxleft"][-1]))


def hfac_study(e: Emit) -> None:
    """The variable-h wave period error beside the Sod velocity bias, per h_fac."""
    rows = e.inp.json("runs/hfac_study/hfac.json")["rows"]
    e.table("hfac", ["$h_{\\rm fac}$", "wave period error", "Sod fan bias", "star bias", "Sod L1$(v)$"],
            [[m(fix(r["hfac"], 2)), pct(r["wave_period_rel_error"], 3), pct(r["sod_fan_rel_v_bias"], 3),
              pct(r["sod_star_left_rel_v_bias"], 3), m(sci(r["sod_L1_v"], 3))] for r in rows])
    e.put("hfac", samesign=all((r["wave_period_rel_error"] < 0) == (r["sod_fan_rel_v_bias"] > 0) for r in rows))


def inventory(e: Emit) -> None:
    """Every run of the pipeline, from its run.json, in tables of at most 60 rows (a page)."""
    rows = []
    for name in e.inp.run_names():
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
