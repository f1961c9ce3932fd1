#!/usr/bin/env python3
"""make bench: cost of one full step per particle (density with its h
iterations, EOS, forces with du/dt and viscosity, leapfrog) on the Sod
problem scaled by the particle spacing, for N = 1e3 .. 1e7 and 1 and 2
OpenMP threads. Each point is the median of several runs of a fixed number
of steps; the times come from the core's own run.json (the time loop,
snapshot writing excluded), the memory from getrusage's peak RSS. The
runs go in rounds over all sizes, and within a round the 1- and 2-thread
runs of a size follow each other; the speed-up is the median of the
ratios of these neighbours: on a shared machine the speed drifts over
minutes, and runs taken at once see the same drift. The 2-thread runs are
made under each OpenMP wait policy asked for: "default" (OMP_WAIT_POLICY
unset: the runtime spins a while, then sleeps), "passive" (a waiting
thread sleeps at once) or "active" (it spins).

Each round can start with probes of the host (PROBES below), recorded
beside the times so that a run shows the state of the host it ran in:
--clock-probe PROGRAM (make bench gives build/clock_probe_scalar,
scripts/perf/clock_probe.c), the time of one dependent FP add, which rises when
the host lowers the core's clock; --fp-probe PROGRAM (build/fp_throughput,
scripts/perf/fp_throughput.c), how much FP work 2 threads do against 1 when
they share no data: what the host gives the second thread at the time.

At the end it judges the targets of issue 6 (TARGETS below) against the
run's own figures, each printed (speed-ups to four places, so that 1.799
does not read as 1.80) and marked if it misses, and records the verdicts
in bench.json ("targets").

  bench.py [--sizes 1e3 1e4 ...] [--repeats 7] [--policies default passive]
           [--clock-probe PROGRAM] [--fp-probe PROGRAM] [--out runs/bench]
"""
from __future__ import annotations

import argparse
import json
import math
import operator
import os
import re
import statistics
import subprocess
import sys
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

from sph1d.core import override_words  # noqa: E402
from sph1d.plotting import save_figure  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BIN = ROOT / "bin" / "sph1d"
SOD = ROOT / "runs" / "sod.in"
# Sod's particles: 0.5/dxleft on the left, 0.5/(8 dxleft) on the right.
PARTICLES_PER_INVERSE_DX = 0.5 + 0.5 / 8.0


def steps_for(n: int) -> int:
    """About 2e7 particle-steps per run, at least 5 steps and at most 2000."""
    return int(min(2000, max(5, 2e7 // n)))


def run_once(n: int, threads: int, steps: int, outdir: Path, policy: str,
             output: str = "none", words: tuple[str, ...] = ()) -> dict:
    dx = PARTICLES_PER_INVERSE_DX / n
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    env.pop("OMP_WAIT_POLICY", None)
    if policy != "default":
        env["OMP_WAIT_POLICY"] = policy
    args = [str(BIN), str(SOD), f"dxleft={dx:.17g}", f"nmax={int(n * 1.01) + 64}",
            f"maxsteps={steps}", f"output={output}", "dtout=1e30",
            f"outdir={outdir}", "overwrite=1", *words]
    subprocess.run(args, check=True, env=env, stdout=subprocess.DEVNULL, timeout=1800)
    return json.loads((outdir / "run.json").read_text())


def best_words() -> tuple[str, ...]:
    """runs/best.in (the modern mode's best option set) as key=value words."""
    return tuple(override_words(ROOT / "runs" / "best.in"))


@dataclass(frozen=True)
class Scheme:
    """An option set of the modern mode, timed beside the spec path in the
    same rounds (run_schemes): its key in bench.json, its words (after
    runs/sod.in), and the most its 1-thread time per particle and step may
    be over the spec path's (issue: the research options at the spec
    path's speed)."""
    key: str
    words: tuple[str, ...]
    limit: float


SCHEMES = (
    Scheme("gradh", ("gradh=1", "hfac=1.0", "alpha=0.8"), 1.5),
    Scheme("gradh_alphau", ("gradh=1", "hfac=1.0", "alpha=0.8", "alphau=0.5"), 1.5),
    Scheme("best", best_words(), 1.5),
    Scheme("best_alphau", best_words() + ("alphau=0.5",), 1.5),
    Scheme("mm97", ("avswitch=mm97",), 1.5),
    Scheme("cd10", ("avswitch=cd10",), 1.5),
    Scheme("wendlandc2", ("kernel=wendlandc2",), 1.5),
    Scheme("quintic_gradh", ("gradh=1", "kernel=quintic", "hfac=0"), 2.0),
)
SCHEME_SIZES = (1e5, 1e6)  # each scheme's time over the spec path's, 1 and 2 threads
SCHEME_SCALING_SIZES = (1e4, 1e7)  # its O(N) and memory, 1 thread


def summarise(n_runs: list[dict], threads: int, steps: int, policy: str) -> dict:
    ns = [r["ns_per_particle_step"] for r in n_runs]
    return {"n": n_runs[0]["n"], "threads": threads, "steps": steps, "policy": policy,
            "ns_per_particle_step": statistics.median(ns), "ns_all": ns,
            "peak_bytes_per_particle": max(r["peak_bytes_per_particle"] for r in n_runs)}


def clock_ns_per_add(out: str) -> float:
    """The clock probe's ns per dependent FP add (its first line: "scalar:
    1.054 ns per dependent add: ...")."""
    words = out.split()
    if len(words) < 3 or words[2] != "ns":
        raise ValueError("no ns per add")
    return float(words[1])


def fp_two_thread_work(out: str) -> float:
    """fp_throughput's work per second of 2 threads over 1 ("... 2 threads do
    1.79x the work per second of 1 ...")."""
    found = re.search(r"2 threads do ([0-9.]+)x", out)
    if found is None:
        raise ValueError("no ratio of work")
    return float(found.group(1))


@dataclass(frozen=True)
class Probe:
    """A program run before each round: its option (and the option's help),
    its key in bench.json, how to read its output, how the footer and the
    plot's title name it, and the environment it runs in."""
    option: str
    help: str
    key: str
    read: Callable[[str], float]
    digits: int  # of the readings in the footer (as the program prints them)
    footer: str
    title: str
    env: tuple[tuple[str, str], ...] = ()


PROBES = (
    Probe("--clock-probe", "program printing ns per dependent FP add "
          "(scripts/perf/clock_probe.c), run before each round",
          "clock_ns_per_add", clock_ns_per_add, 3,
          "clock probe at the start of each round: {values} ns per dependent FP add "
          "(median {median:.3f}; the clock in GHz is the add's latency in cycles "
          "over this)", "FP add {median:.2f} ns (clock probe)"),
    Probe("--fp-probe", "program printing the FP work of 2 threads over 1 "
          "(scripts/perf/fp_throughput.c), run before each round",
          "fp_two_thread_work", fp_two_thread_work, 2,
          "FP probe at the start of each round: 2 threads did {values} times the "
          "FP work per second of 1 (median {median:.2f}; what the host gave 2 "
          "threads that share no data, the same work on 1 then on 2 threads)",
          "2-thread FP probe {median:.2f}x",
          (("OMP_WAIT_POLICY", "passive"),)),
)


def run_probe(probe: Probe, program: Path) -> float:
    env = dict(os.environ, **dict(probe.env))
    done = subprocess.run([str(program)], capture_output=True, text=True, timeout=120,
                          env=env)
    if done.returncode != 0:
        raise RuntimeError(f"{program} ({probe.option}) failed with status "
                           f"{done.returncode}: {done.stderr.strip()!r}")
    try:
        return probe.read(done.stdout)
    except ValueError as e:
        raise RuntimeError(f"{program} ({probe.option}): {e} in its output "
                           f"{done.stdout!r}") from e


def scheme_pair(n: int, outdir: Path, scheme: Scheme, scheme_first: int) -> tuple[dict, dict]:
    """A 1-thread run of the scheme and one of the spec path right beside
    it, in the order given: (the scheme's, the spec path's)."""
    def run(words: tuple[str, ...]) -> dict:
        return run_once(n, 1, steps_for(n), outdir, "default", words=words)
    if scheme_first:
        ran = run(scheme.words)
        return ran, run(())
    spec = run(())
    return run(scheme.words), spec


def near_one_of(n: int, sizes: tuple[float, ...]) -> bool:
    return any(abs(n - m) <= 0.1 * m for m in sizes)


@dataclass
class SchemeRuns:
    """The option sets' runs of the scheme rounds, by (key, n): each
    1-thread run with the spec-path run beside it (pairs), the 2-thread
    runs after the pair, by (key, n, policy) (two), and the 1-thread runs
    at SCHEME_SCALING_SIZES (scaling)."""
    pairs: dict = field(default_factory=lambda: defaultdict(list))
    two: dict = field(default_factory=lambda: defaultdict(list))
    scaling: dict = field(default_factory=lambda: defaultdict(list))


def run_schemes(n: int, round_index: int, outdir: Path, schemes: list[Scheme],
                policies: list[str], got: SchemeRuns) -> None:
    """One round's runs of every scheme at size n (none at other sizes)."""
    for scheme in schemes:
        if near_one_of(n, SCHEME_SIZES):
            got.pairs[(scheme.key, n)].append(
                scheme_pair(n, outdir, scheme, round_index % 2))
            for policy in policies:
                got.two[(scheme.key, n, policy)].append(
                    run_once(n, 2, steps_for(n), outdir, policy, words=scheme.words))
        if near_one_of(n, SCHEME_SCALING_SIZES):
            got.scaling[(scheme.key, n)].append(
                run_once(n, 1, steps_for(n), outdir, "default", words=scheme.words))


def ratios_of(over: list[dict], under: list[dict]) -> list[float]:
    return [a["ns_per_particle_step"] / b["ns_per_particle_step"]
            for a, b in zip(over, under)]


def scheme_rows_of(schemes: list[Scheme], policies: list[str],
                   got: SchemeRuns) -> tuple[list[dict], list[dict]]:
    """Per scheme and size of SCHEME_SIZES: its time, the median of its
    rounds' ratios to the spec path's run beside it, and its 2-thread
    speed-ups (the median of the ratios of its 1-thread run to the
    2-thread run after it, within seconds); and per scheme and size of
    SCHEME_SCALING_SIZES its time and peak memory."""
    rows, scaling = [], []
    for scheme in schemes:
        for (key, n), pairs in got.pairs.items():
            if key != scheme.key:
                continue
            ones = [a for a, _ in pairs]
            over = ratios_of(ones, [b for _, b in pairs])
            ns = [a["ns_per_particle_step"] for a in ones]
            speedups = []
            for policy in policies:
                pair_ratios = ratios_of(ones, got.two[(key, n, policy)])
                speedups.append({"policy": policy, "pairs": pair_ratios,
                                 "median_of_pairs": statistics.median(pair_ratios)})
            rows.append({"scheme": key, "words": list(scheme.words),
                         "limit": scheme.limit, "n": ones[0]["n"],
                         "ns_per_particle_step": statistics.median(ns), "ns_all": ns,
                         "over_spec": statistics.median(over), "over_spec_all": over,
                         "speedups": speedups})
        for (key, n), ran in got.scaling.items():
            if key == scheme.key:
                scaling.append({"scheme": key, **summarise(ran, 1, steps_for(n), "default")})
    return rows, scaling


def measure(sizes: list[int], repeats: int, outdir: Path, policies: list[str],
            probes: dict[Probe, Path], schemes: list[Scheme],
            scheme_rounds: int) -> tuple[list[dict], list[dict], dict, list[dict], list[dict]]:
    """repeats rounds, each over every size in turn: a 1-thread run, then a
    2-thread run under each policy. A slow spell of the machine (they last
    seconds to minutes here) then falls on a few rounds of every size,
    not on all the runs of one. Returns the summaries (per size, 1 thread
    first) and per size and policy the speed-up of each 2-thread run
    against the 1-thread run of its round, and each probe's readings at
    the start of each round. In the first scheme_rounds rounds, at the
    sizes of SCHEME_SIZES, each scheme's 1-thread run has a spec-path run
    of its own right beside it (the spec path first in even rounds, the
    scheme first in odd ones: the host's drift over the seconds of the
    other schemes' runs, and its trend within a pair, both left out) and
    a 2-thread run under each policy after the pair; at SCHEME_SCALING_SIZES
    it runs on 1 thread. The last two lists are scheme_rows_of's."""
    runs = {n: {"one": [], **{policy: [] for policy in policies}} for n in sizes}
    got = SchemeRuns()
    readings = {probe: [] for probe in probes}
    for k in range(repeats):
        for probe, program in probes.items():
            readings[probe].append(run_probe(probe, program))
        for n in sizes:
            runs[n]["one"].append(run_once(n, 1, steps_for(n), outdir, "default"))
            for policy in policies:
                runs[n][policy].append(run_once(n, 2, steps_for(n), outdir, policy))
            if k < scheme_rounds:
                run_schemes(n, k, outdir, schemes, policies, got)
        print(f"round {k + 1} of {repeats} done", flush=True)
    summaries, speedups = [], []
    for n in sizes:
        one = runs[n]["one"]
        summaries.append(summarise(one, 1, steps_for(n), "default"))
        for policy in policies:
            two = runs[n][policy]
            summaries.append(summarise(two, 2, steps_for(n), policy))
            ratios = ratios_of(one, two)
            speedups.append({"n": one[0]["n"], "policy": policy,
                             "median_of_pairs": statistics.median(ratios), "pairs": ratios})
    scheme_rows, scheme_scaling = scheme_rows_of(schemes, policies, got)
    return summaries, speedups, readings, scheme_rows, scheme_scaling


def snapshot_cost(n: int, repeats: int, outdir: Path) -> dict:
    """One HDF5 snapshot of n particles against 5 steps of the same run,
    1 thread: the medians of repeats runs (a write's time depends on the
    state of the page cache, and varies several-fold from run to run)."""
    runs = [run_once(n, 1, 5, outdir, "default", output="hdf5") for _ in range(repeats)]
    writes = [r["write_seconds"] for r in runs]
    five_steps = [5 * r["ns_per_particle_step"] * 1e-9 * r["n"] for r in runs]
    write, steps = statistics.median(writes), statistics.median(five_steps)
    return {"n": runs[0]["n"], "write_seconds": write, "write_seconds_all": writes,
            "five_steps_seconds": steps, "five_steps_seconds_all": five_steps,
            "ratio": write / steps}


def at_size(rows: list[dict], size: float) -> list[dict]:
    """The rows of the size nearest to size, if it is within 10 % of it
    (a run's n is what the set-up made of the asked N: 999999 for 1e6)."""
    sizes = {r["n"] for r in rows}
    if not sizes:
        return []
    n = min(sizes, key=lambda m: abs(m - size))
    return [r for r in rows if r["n"] == n] if abs(n - size) <= 0.1 * size else []


def one_thread_at(summary: dict, size: float) -> list[dict]:
    return [r for r in at_size(summary["results"], size) if r["threads"] == 1]


def power_of_ten(n: int) -> str:
    """999999 as 1e6: the size a run was asked for."""
    return f"1e{round(math.log10(n))}"


def one_thread_time(summary: dict) -> list[tuple[str, float]]:
    return [("", r["ns_per_particle_step"]) for r in one_thread_at(summary, 1e6)]


# The limits the spec path and every option set are held to alike.
SPEEDUP_MIN = 1.8  # 2 threads over 1, N >= 1e5
ORDER_N_MAX = 1.5  # 1 thread, its time at 1e7 over its time at 1e4
BYTES_MAX = 200.0  # peak bytes per particle at 1e7


def large_over_small(rows: list[dict]) -> list[float]:
    """The time per particle and step at 1e7 over that at 1e4 (1-thread
    rows), if both were run."""
    small, large = at_size(rows, 1e4), at_size(rows, 1e7)
    if not (small and large):
        return []
    return [large[0]["ns_per_particle_step"] / small[0]["ns_per_particle_step"]]


def peak_at_1e7(rows: list[dict]) -> list[float]:
    """The largest peak memory per particle of the rows at 1e7, if any."""
    rows = at_size(rows, 1e7)
    return [max(r["peak_bytes_per_particle"] for r in rows)] if rows else []


def two_thread_speedups(summary: dict) -> list[tuple[str, float]]:
    return [(f"{power_of_ten(s['n'])} {s['policy']}", s["median_of_pairs"])
            for s in summary["speedups"] if s["n"] >= 0.9e5]


def order_n(summary: dict) -> list[tuple[str, float]]:
    one = [r for r in summary["results"] if r["threads"] == 1]
    return [("", x) for x in large_over_small(one)]


def memory_at_1e7(summary: dict) -> list[tuple[str, float]]:
    return [("", x) for x in peak_at_1e7(summary["results"])]


def snapshot_over_steps(summary: dict) -> list[tuple[str, float]]:
    return [("", summary["snapshot_1e6"]["ratio"])]


@dataclass(frozen=True)
class Target:
    """A target of make bench (issue 6): what it asks, the figures of a
    run it judges (labelled), and the test each figure must pass."""
    name: str
    figures: Callable[[dict], list[tuple[str, float]]]
    passes: Callable[[float, float], bool]
    limit: float
    digits: int  # of the printed figures (a figure that misses is also marked)


def scheme_speedups(summary: dict) -> list[tuple[str, float]]:
    """Every scheme's 2-thread speed-ups, as the spec path's (N >= 1e5)."""
    return [(f"{r['scheme']} {power_of_ten(r['n'])} {s['policy']}", s["median_of_pairs"])
            for r in summary.get("schemes", []) for s in r.get("speedups", [])
            if r["n"] >= 0.9e5]


def scheme_sizes(summary: dict) -> dict[str, list[dict]]:
    rows = summary.get("scheme_scaling", [])
    return {key: [r for r in rows if r["scheme"] == key]
            for key in dict.fromkeys(r["scheme"] for r in rows)}


def scheme_order_n(summary: dict) -> list[tuple[str, float]]:
    """Every scheme's 1-thread time at 1e7 over its time at 1e4."""
    return [(key, x) for key, rows in scheme_sizes(summary).items()
            for x in large_over_small(rows)]


def scheme_memory(summary: dict) -> list[tuple[str, float]]:
    """Every scheme's peak bytes per particle at 1e7."""
    return [(key, x) for key, rows in scheme_sizes(summary).items()
            for x in peak_at_1e7(rows)]


def scheme_ratios(key: str) -> Callable[[dict], list[tuple[str, float]]]:
    """The figures of a scheme's target: its time over the spec path's
    (median of the rounds' ratios) at each size it was timed at."""
    def figures(summary: dict) -> list[tuple[str, float]]:
        return [(power_of_ten(r["n"]), r["over_spec"]) for r in summary.get("schemes", [])
                if r["scheme"] == key]
    return figures


SPEEDUP_TARGET = (f"2 threads at N >= 1e5: at least {SPEEDUP_MIN:g} times as fast as 1 "
                  "(median of the rounds' ratios)")
ORDER_N_TARGET = f"O(N): 1 thread at N = 1e7 at most {ORDER_N_MAX:g} times its time at 1e4"
MEMORY_TARGET = f"peak memory at N = 1e7: at most {BYTES_MAX:g} bytes per particle"

TARGETS = (
    Target("1 thread at N = 1e6: at most 40 ns per particle and step",
           one_thread_time, operator.le, 40.0, 2),
    Target(SPEEDUP_TARGET, two_thread_speedups, operator.ge, SPEEDUP_MIN, 4),
    Target(ORDER_N_TARGET, order_n, operator.le, ORDER_N_MAX, 3),
    Target(MEMORY_TARGET, memory_at_1e7, operator.le, BYTES_MAX, 0),
    Target("a snapshot of 1e6 particles: less time than 5 steps",
           snapshot_over_steps, operator.lt, 1.0, 3),
    Target("every option set, " + SPEEDUP_TARGET, scheme_speedups, operator.ge,
           SPEEDUP_MIN, 4),
    Target("every option set, " + ORDER_N_TARGET, scheme_order_n, operator.le,
           ORDER_N_MAX, 3),
    Target("every option set, " + MEMORY_TARGET, scheme_memory, operator.le,
           BYTES_MAX, 0),
) + tuple(
    Target(f"{' '.join(s.words)}: at most {s.limit:g} times the spec path's time "
           "(1 thread, median of the rounds' ratios)", scheme_ratios(s.key), operator.le,
           s.limit, 3)
    for s in SCHEMES)


def judge(summary: dict) -> list[dict]:
    """Each target's figures in summary, each passed or not, and whether
    the target is met: every figure passes (None if the run measured
    none of them, as when --sizes leaves out the sizes it needs)."""
    verdicts = []
    for target in TARGETS:
        figures = [{"label": label, "value": value,
                    "passes": bool(target.passes(value, target.limit))}
                   for label, value in target.figures(summary)]
        met = all(f["passes"] for f in figures) if figures else None
        verdicts.append({"target": target.name, "met": met, "figures": figures})
    return verdicts


def verdict_lines(verdicts: list[dict]) -> list[str]:
    lines = ["targets:"]
    for target, verdict in zip(TARGETS, verdicts):
        state = {True: "met", False: "MISSED", None: "not measured"}[verdict["met"]]
        figures = ", ".join(f"{f['value']:.{target.digits}f}"
                            + (f" ({f['label']})" if f["label"] else "")
                            + ("" if f["passes"] else " miss")
                            for f in verdict["figures"])
        lines.append(f"  {state:<12} {target.name}" + (f": {figures}" if figures else ""))
    return lines


def log_tick(value: float, rounding) -> float:
    """value rounded (math.floor or math.ceil) to a tick of a log axis:
    a whole multiple of the power of 10 below it."""
    step = 10.0 ** math.floor(math.log10(value))
    return rounding(value / step) * step


def label_of(r: dict) -> str:
    if r["threads"] == 1:
        return "1 thread"
    return f"{r['threads']} threads, {r['policy']} wait policy"


def plot(results: list[dict], out: Path, machine: str, readings: dict,
         schemes: list[dict]) -> None:
    if schemes:
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(11.5, 4.6),
                                     gridspec_kw={"width_ratios": [1.2, 1]})
        plot_schemes(bx, schemes)
    else:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
    curves = sorted({(r["threads"], r["policy"]) for r in results},
                    key=lambda c: (c[0], c[1] != "default", c[1]))
    for (threads, policy), marker in zip(curves, "osD^v"):
        rows = sorted((r for r in results if (r["threads"], r["policy"]) == (threads, policy)),
                      key=lambda r: r["n"])
        ax.loglog([r["n"] for r in rows], [r["ns_per_particle_step"] for r in rows],
                  marker=marker, label=label_of(rows[0]))
    ax.axhline(40, color="0.5", ls="--", label="target: 40 ns (1 thread, N = 1e6)")
    # limits on ticks of the log axis (1, 2, ..., 9 times a power of 10),
    # so that both ends of the axis carry a label
    values = [r["ns_per_particle_step"] for r in results] + [40.0]
    ax.set_ylim(log_tick(0.95 * min(values), math.floor),
                log_tick(1.05 * max(values), math.ceil))
    plain = FuncFormatter(lambda value, _: f"{value:g}")  # 60, not 6x10^1
    ax.yaxis.set_major_formatter(plain)
    ax.yaxis.set_minor_formatter(plain)
    ax.set_xlabel("number of particles N")
    ax.set_ylabel("ns per particle per step (median)")
    probes = "; ".join(probe.title.format(median=statistics.median(values))
                       for probe, values in readings.items())
    ax.set_title("sph1d: cost of a full step, Sod shock tube\n"
                 f"{machine}, {os.cpu_count()} CPUs; medians of "
                 f"{len(results[0]['ns_all'])} rounds" + (f"\n{probes}" if probes else ""),
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save_figure(fig, out / "bench")
    plt.close(fig)


def plot_schemes(ax, schemes: list[dict]) -> None:
    """Each scheme's time over the spec path's, per size, beside its limit."""
    keys = list(dict.fromkeys(r["scheme"] for r in schemes))
    sizes = sorted({r["n"] for r in schemes})
    width = 0.8 / len(sizes)
    for k, n in enumerate(sizes):
        ax.bar([i + (k - (len(sizes) - 1) / 2) * width for i in range(len(keys))],
               [next(r["over_spec"] for r in schemes if r["scheme"] == key and r["n"] == n)
                for key in keys], width, label=f"N = {power_of_ten(n)}")
    for i, key in enumerate(keys):
        limit = next(r["limit"] for r in schemes if r["scheme"] == key)
        ax.plot([i - 0.45, i + 0.45], [limit, limit], color="k", ls="--",
                label="target" if i == 0 else None)
    ax.set_xticks(range(len(keys)))
    ax.set_xticklabels(keys, rotation=35, ha="right", fontsize=8)
    ax.set_ylabel("time per particle and step / spec path's (1 thread)")
    ax.set_title("modern option sets over the spec path\n"
                 "(1 thread; each beside a spec-path run of its own)", fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)


def table(results: list[dict], speedups: list[dict], policies: list[str]) -> str:
    head = f"{'N':>10} {'1 thread':>10}"
    for policy in policies:
        head += f" {'2 thr ' + policy:>14} {'speed-up':>9}"
    lines = [head + f" {'B/particle':>11}"]
    for n in sorted({r["n"] for r in results}):
        rows = [r for r in results if r["n"] == n]
        one = next(r for r in rows if r["threads"] == 1)
        line = f"{n:>10d} {one['ns_per_particle_step']:>10.1f}"
        for policy in policies:
            two = next(r for r in rows if r["threads"] == 2 and r["policy"] == policy)
            speedup = next(s for s in speedups if s["n"] == n and s["policy"] == policy)
            line += f" {two['ns_per_particle_step']:>14.1f} {speedup['median_of_pairs']:>9.2f}"
        peak = max(r["peak_bytes_per_particle"] for r in rows)
        lines.append(line + f" {peak:>11.0f}")
    lines.append("(times: medians; speed-up: the median of the ratios of the "
                 "alternating 1- and 2-thread runs)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", type=float, default=[1e3, 1e4, 1e5, 1e6, 1e7])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--policies", nargs="+", default=["default", "passive"],
                        choices=["default", "passive", "active"],
                        help="OpenMP wait policies of the 2-thread runs")
    for probe in PROBES:
        parser.add_argument(probe.option, dest=probe.key, metavar="PROGRAM", type=Path,
                            default=None, help=probe.help)
    parser.add_argument("--schemes", nargs="*", default=[s.key for s in SCHEMES],
                        choices=[s.key for s in SCHEMES],
                        help="option sets timed beside the spec path (1 and 2 threads at "
                             "N = 1e5, 1e6; 1 thread at 1e4, 1e7; none: give --schemes "
                             "alone)")
    parser.add_argument("--scheme-rounds", type=int, default=5,
                        help="the rounds (the first ones) that time the schemes")
    parser.add_argument("--out", type=Path, default=ROOT / "runs" / "bench")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be at least 1")
    policies = list(dict.fromkeys(args.policies))  # each once, in order
    args.out.mkdir(parents=True, exist_ok=True)
    scratch = args.out / "scratch"
    sizes = list(dict.fromkeys(int(s) for s in args.sizes))
    probes = {}
    for probe in PROBES:
        program = getattr(args, probe.key)
        if program is None:
            continue
        if not os.access(program, os.X_OK):
            parser.error(f"{probe.option} {program}: not an executable file")
        probes[probe] = program
    schemes = [s for s in SCHEMES if s.key in args.schemes]
    results, speedups, readings, scheme_rows, scheme_scaling = measure(
        sizes, args.repeats, scratch, policies, probes, schemes,
        min(args.scheme_rounds, args.repeats))
    for r in results:
        print(f"N = {r['n']:>9d}, {label_of(r)}: {r['ns_per_particle_step']:8.1f} "
              f"ns/particle/step (median of {args.repeats}: "
              f"{', '.join(f'{x:.1f}' for x in r['ns_all'])})")
    for s in speedups:
        print(f"N = {s['n']:>9d}, speed-up of the pairs, {s['policy']} wait policy: "
              f"{', '.join(f'{x:.2f}' for x in s['pairs'])}")
    write = snapshot_cost(int(1e6), args.repeats, scratch)
    for r in scheme_rows:
        print(f"N = {r['n']:>9d}, 1 thread, {' '.join(r['words'])}: "
              f"{r['ns_per_particle_step']:.1f} ns/particle/step, {r['over_spec']:.3f} times "
              f"the spec path (rounds: {', '.join(f'{x:.3f}' for x in r['over_spec_all'])})")
        for sp in r["speedups"]:
            print(f"    2 threads, {sp['policy']} wait policy: speed-up "
                  f"{sp['median_of_pairs']:.2f} (rounds: "
                  f"{', '.join(f'{x:.2f}' for x in sp['pairs'])})")
    for r in scheme_scaling:
        print(f"N = {r['n']:>9d}, 1 thread, {r['scheme']}: {r['ns_per_particle_step']:.1f} "
              f"ns/particle/step, {r['peak_bytes_per_particle']:.0f} bytes/particle")
    summary = {"policies": policies, "results": results, "speedups": speedups,
               "schemes": scheme_rows, "scheme_scaling": scheme_scaling,
               "snapshot_1e6": write,
               **{probe.key: readings.get(probe, []) for probe in PROBES},
               "cpu": _cpu_model(), "version": subprocess.run(
                   [str(BIN), "--version"], capture_output=True, text=True).stdout.strip()}
    summary["targets"] = judge(summary)
    (args.out / "bench.json").write_text(json.dumps(summary, indent=2) + "\n")
    plot(results, args.out, summary["cpu"], readings, scheme_rows)
    print(table(results, speedups, policies))
    print(f"HDF5 snapshot of {write['n']} particles: {write['write_seconds']:.3f} s; "
          f"5 steps: {write['five_steps_seconds']:.3f} s (ratio {write['ratio']:.2f}; "
          f"medians of {args.repeats}: writes "
          f"{', '.join(f'{x:.3f}' for x in write['write_seconds_all'])} s)")
    for probe, values in readings.items():
        print(probe.footer.format(values=", ".join(f"{x:.{probe.digits}f}" for x in values),
                                  median=statistics.median(values)))
    print("\n".join(verdict_lines(summary["targets"])))
    print(f"wrote {args.out / 'bench.json'} and {args.out / 'bench.png'}")
    return 0


def _cpu_model() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown"


if __name__ == "__main__":
    sys.exit(main())
