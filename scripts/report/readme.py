#!/usr/bin/env python3
"""Write the README's figures from the run outputs (`make readme`).

README.md holds blocks

    <!-- generated: NAME -->
    ...
    <!-- end: NAME -->

and this script replaces each one's content with what BLOCKS[NAME] makes
from runs/ now, so that every figure in the README comes from the current
build. A block whose inputs are missing says which run to make instead.

Usage: readme.py [--readme README.md] [--check]   (--check: exit 1 if any
block would change, and change nothing)
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from typing import Callable

import numpy as np

import sph1d

ROOT = Path(__file__).resolve().parents[2]
RUNS = ROOT / "runs"


def g(x: float, digits: int = 4) -> str:
    """A figure to `digits` significant digits."""
    return f"{x:.{digits}g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.{digits - 1}e}"


def pct(x: float, decimals: int = 3) -> str:
    return f"{100 * x:+.{decimals}f} %".replace("-", "−")


def table(header: list[str], rows: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)] + \
        ["| " + " | ".join(r) + " |" for r in rows]


def wave_block() -> list[str]:
    rows = []
    for run, label in (("wave", "fixed h = 1.2 dx (`runs/wave.in`)"),
                       ("wave_varh", "variable h, eq. (7) (`runs/wave_varh.in`)"),
                       ("wave_visc", "variable h, α = 1, β = 2 (`runs/wave_visc.in`)")):
        p = sph1d.period(RUNS / run)
        rows.append([label, f"{p['period']:.6f}", pct(p["rel_error"]), g(p["decay_rate"], 3)])
    return table(["run", "period (KE fit)", "error", "KE decay rate Γ"], rows)


def shock_block() -> list[str]:
    rows = []
    for run, label in (("sod", "Sod, α = 1, β = 2 (`runs/sod.in`)"),
                       ("sod_a0_b2", "Sod, α = 0, β = 2"),
                       ("sod_a0_b0", "Sod, α = β = 0 (step 20)"),
                       ("isoshock", "isothermal, α = 1, β = 2 (`runs/isoshock.in`)"),
                       ("sod_best_res1", "Sod, `runs/best.in` (modern)"),
                       ("isoshock_best", "isothermal, `runs/best.in` (modern)")):
        s = sph1d.final_snapshot(RUNS / run)
        steps = json.loads((RUNS / run / "run.json").read_text())["steps"]
        drift = ("–" if sph1d.snapshots.is_isothermal(s)
                 else f"{sph1d.energy_change(sph1d.load_ev(RUNS / run)):.1e}")
        rows.append([label] + [f"{s.L1[q]:.3e}" for q in ("rho", "v", "P")] + [drift, str(steps)])
    return table(["run", "L1(ρ)", "L1(v)", "L1(P)", "max \\|ΔE\\|/E (adiabatic)", "steps"], rows)


def order(l1: list[dict]) -> float:
    """The mean order of L1(v) from the first to the last of runs that
    halve the spacing each time."""
    return float(np.log2(l1[0]["v"] / l1[-1]["v"]) / (len(l1) - 1))


def modern_block() -> list[str]:
    summ = json.loads((RUNS / "modern" / "summary.json").read_text())
    w, v = summ["wave"], summ["vsig"]
    i = w["n"].index(100)
    # The last pairwise order is left out: at the largest N the time-step
    # and spatial errors nearly cancel.
    orders = ", ".join(f"{o:.2f}" for o in w["gradh_orders"]["pairwise"][:-1])
    rows = [
        ["wave period error, N = 100", pct(w["spec_rel_error"][i]), pct(w["gradh_rel_error"][i])
         + f" (`gradh = 1`; orders {orders} for N = {w['n'][0]}…{w['n'][-2]})"],
        ["Sod L1(v): order from 1× to 8× the resolution", f"{order(summ['sod']['spec']):.2f}",
         f"{v['convergence']['order_v_1x_to_8x']:.2f} (`runs/best.in`)"],
        ["viscous wave of step 12: decay rate Γ", f"{summ['avswitch']['wave_decay_rate_fixed']:.4f}",
         f"{summ['avswitch']['wave_decay_rate_cd10']:.4f} (`avswitch = cd10`)"],
    ]
    return table(["figure", "spec scheme", "modern options"], rows)


def toro_block() -> list[str]:
    rows = []
    for t in range(1, 6):
        spec, best = (RUNS / f"toro{t}{suffix}" for suffix in ("", "_best"))
        s, b = sph1d.final_snapshot(spec), sph1d.final_snapshot(best)
        drift = max(sph1d.energy_change(sph1d.load_ev(d)) for d in (spec, best))
        rows.append([str(t)] + [f"{s.L1[q]:.2e} / {b.L1[q]:.2e}" for q in ("rho", "v", "P")]
                    + [f"{s.L1vol['rho']:.2e} / {b.L1vol['rho']:.2e}", f"{drift:.1e}"])
    return table(["test", "L1(ρ)", "L1(v)", "L1(P)", "L1vol(ρ)", "max \\|ΔE\\|/E"], rows)


SUITE_FIGURES = {"noh": ("wall_dip", "wall dip"), "sedov": ("shock_position_error", "shock position"),
                 "contact": ("pressure_blip", "pressure blip")}


def suite_block() -> list[str]:
    """A row per problem of runs/suite/scorecard.json: for each scheme
    (spec / modern / modern + alphau), L1(rho) at 4x and its orders; the
    problem's own figure at 4x."""
    card = json.loads((RUNS / "suite" / "scorecard.json").read_text())
    rows = []
    for name, entry in card["problems"].items():
        schemes = entry["schemes"].values()
        key, label = SUITE_FIGURES.get(name, (None, ""))
        rows.append([name, " / ".join(f"{r['runs']['4']['L1']['rho']:.1e}" for r in schemes),
                     " / ".join(" ".join(f"{o:.2f}" for o in r["orders"]["rho"]) for r in schemes),
                     label + " " + " / ".join(pct(r["runs"]["4"][key], 1) for r in schemes)
                     if key else ""])
    return table(["problem", "L1(ρ) at 4×", "orders of L1(ρ), 1×→2×→4×", "at 4×"], rows)


def bench_block() -> list[str]:
    b = json.loads((RUNS / "bench" / "bench.json").read_text())
    res = {(r["n"], r["threads"], r["policy"]): r for r in b["results"]}
    speed = {(s["n"], s["policy"]): s["median_of_pairs"] for s in b["speedups"]}
    rows = []
    for n in sorted({r["n"] for r in b["results"]}):
        one = res[(n, 1, "default")]
        row = [f"{n:.0e}".replace("e+0", "e"), f"{one['ns_per_particle_step']:.1f}"]
        for pol in ("default", "passive"):
            two = res.get((n, 2, pol))
            row += [f"{two['ns_per_particle_step']:.1f}" if two else "–",
                    f"{speed[(n, pol)]:.2f}" if (n, pol) in speed else "–"]
        rows.append(row + [f"{one['peak_bytes_per_particle']:.0f}"])
    lines = table(["N", "1 thread", "2 threads", "speed-up", "2 threads, passive", "speed-up",
                   "bytes/particle"], rows)
    lines += ["", f"ns per particle and step, medians of the rounds, on {b['cpu']}.", ""]
    if b.get("schemes"):
        lines += bench_scheme_table(b) + [
            "", "The modern option sets, each after `runs/sod.in`: ns per particle and step "
            "on 1 thread, and the median of the rounds' ratios to a spec-path run beside "
            "each; the 2-thread speed-ups (default / passive wait policy); 1 thread at "
            "10⁷ over 10⁴; peak memory at 10⁷.", ""]
    lines += ["Targets judged by `make bench`:", ""] + [
        f"- **{'met' if t['met'] else 'not measured' if t['met'] is None else 'MISSED'}**: "
        f"{t['target']}{verdict_figures(t['figures'])}" for t in b["targets"]]
    return lines


def verdict_figures(figures: list[dict]) -> str:
    """A target's figures, or for many, their range and those that miss."""
    def named(f: dict) -> str:
        return (f["label"] + " " if f["label"] else "") + g(f["value"], 3)
    if not figures:
        return ""
    if len(figures) <= 6:
        return ": " + ", ".join(named(f) for f in figures)
    values = [f["value"] for f in figures]
    missed = [named(f) for f in figures if not f["passes"]]
    misses = (f"; {len(missed)} of them miss" if len(missed) > 6
              else f"; missing: {', '.join(missed)}" if missed else "")
    return f": {g(min(values), 3)}–{g(max(values), 3)} over {len(figures)} figures" + misses


def bench_scheme_table(b: dict) -> list[str]:
    """A row per option set of bench.json: its time and ratio to the spec
    path at each size, its 2-thread speed-ups, O(N) and memory."""
    scaling = {(r["scheme"], f"{r['n']:.0e}"): r for r in b.get("scheme_scaling", [])}
    rows = []
    for key in dict.fromkeys(r["scheme"] for r in b["schemes"]):
        mine = sorted((r for r in b["schemes"] if r["scheme"] == key), key=lambda r: r["n"])
        row = [f"`{' '.join(mine[0]['words'])}`"]
        for r in mine:
            row += [f"{r['ns_per_particle_step']:.1f}", f"{r['over_spec']:.2f}"]
        row.append("; ".join(" / ".join(f"{s['median_of_pairs']:.2f}" for s in r["speedups"])
                             for r in mine if r.get("speedups")) or "–")
        small, large = scaling.get((key, "1e+04")), scaling.get((key, "1e+07"))
        row.append(f"{large['ns_per_particle_step'] / small['ns_per_particle_step']:.2f}"
                   if small and large else "–")
        row.append(f"{large['peak_bytes_per_particle']:.0f}" if large else "–")
        rows.append(row)
    sizes = [f"{r['n']:.0e}".replace("e+0", "e") for r in
             sorted((r for r in b["schemes"] if r["scheme"] == b["schemes"][0]["scheme"]),
                    key=lambda r: r["n"])]
    header = ["option set"] + [h for n in sizes for h in (f"{n}: ns", "× spec")] + [
        "2 threads, " + "; ".join(sizes), "1e7 / 1e4", "bytes/particle"]
    return table(header, rows)


BLOCKS: dict[str, tuple[Callable[[], list[str]], str]] = {
    "wave": (wave_block, "make wave"),
    "shocks": (shock_block, "make sod isoshock modern"),
    "modern": (modern_block, "make modern"),
    "toro": (toro_block, "make toro"),
    "suite": (suite_block, "make suite"),
    "bench": (bench_block, "make bench"),
}


def fill(text: str) -> str:
    """README text with every generated block made again."""
    def block(match: re.Match) -> str:
        name = match.group(1)
        make, command = BLOCKS[name]
        try:
            body = make()
        except (FileNotFoundError, KeyError, ValueError) as exc:
            body = [f"*Not made yet: run `{command}`, then `make readme` ({type(exc).__name__}: {exc}).*"]
        return f"<!-- generated: {name} -->\n" + "\n".join(body) + f"\n<!-- end: {name} -->"
    return re.sub(r"<!-- generated: (\w+) -->.*?<!-- end: \1 -->", block, text, flags=re.S)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--readme", type=Path, default=ROOT / "README.md")
    ap.add_argument("--check", action="store_true", help="exit 1 if a block is stale")
    args = ap.parse_args(argv)
    old = args.readme.read_text()
    new = fill(old)
    if args.check:
        if new != old:
            print(f"{args.readme}: generated blocks are stale; run make readme", file=sys.stderr)
            return 1
        return 0
    if new != old:
        tmp = args.readme.with_suffix(".md.tmp")
        tmp.write_text(new)
        tmp.replace(args.readme)
    print(f"{args.readme}: {len(re.findall('<!-- generated:', new))} blocks made from runs/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
