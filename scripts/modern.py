#!/usr/bin/env python3
"""make modern: the spec's scheme beside the conservative mode (gradh = 1,
h and rho solved together, Omega terms), measured on the same problems.

Reads the runs that the Makefile made (names below) and writes
runs/modern/summary.json and its figures. Every number comes from the runs.

  modern.py --out runs/modern
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sph1d import wave_theory  # noqa: E402
from sph1d.core import read_overrides  # noqa: E402
from sph1d.plotting import save_figure  # noqa: E402
from sph1d.snapshots import list_snapshots, load_ev, load_snapshot  # noqa: E402

RUNS = Path(__file__).resolve().parent.parent / "runs"
WAVE_N = [25, 50, 100, 200, 400]
SOD_RES = [1, 2, 4, 8]
# Research codes on this problem (quoted by the issue, not measured here)
REFERENCE_SOD = {"SWIFT at its default eta = 1.2348 (h = 1.07 dx)": [1.84e-3, 4.14e-3, 2.22e-3],
                 "SWIFT / ndspmhd (h = 1.2 dx)": [2.65e-3, 4.5e-3, 3.1e-3]}
REFERENCE_ISO_RHO = 3.84e-3  # ndspmhd
# Sod at 562 particles, t = 0.2, L1 = mean |SPH - exact| over the gas
# particles, each code's output against one exact solver: the figures the
# signal-velocity issue quotes (measured by its author with those codes; not
# measured here), with each code's settings.
PEERS_SOD = [
    {"code": "SWIFT 1D minimal SPH", "settings": "eta = 1.1547 (h = 1.0 dx), alpha = 0.8",
     "L1": {"rho": 1.742e-3, "v": 4.072e-3, "P": 2.071e-3}},
    {"code": "ndspmhd", "settings": "hfact = 1.0, alpha = 0.8 constant, no conductivity",
     "L1": {"rho": 1.743e-3, "v": 3.429e-3, "P": 2.110e-3}},
    {"code": "SWIFT 1D minimal SPH", "settings": "eta = 1.2348 (its default, h = 1.07 dx), "
     "alpha = 0.8", "L1": {"rho": 1.840e-3, "v": 4.137e-3, "P": 2.219e-3}},
]
# The options every vsig row of the scan shares, and the Toro tests' window.
SCAN_KEYS = ("avform", "gradh", "hfac", "alpha", "beta", "avswitch", "alphamin", "alphau")
TORO = [1, 2, 3, 4, 5]
TORO_WINDOW = (0.0, 1.0)  # Toro's domain, the L1 window of runs/toroN.in


def period(name: str) -> dict:
    return json.loads((RUNS / name / "period.json").read_text())


def final_l1(name: str) -> dict:
    snap = load_snapshot(list_snapshots(RUNS / name)[-1])
    return {"time": snap.time, "n": int(snap.attr("n")),
            **{q: float(snap.attr(f"L1_{q}")) for q in ("rho", "v", "P")}}


def energy_drift(name: str) -> float:
    etot = load_ev(RUNS / name)["etot"]
    return float(np.max(np.abs(etot - etot[0])) / abs(etot[0]))


def orders(n: list[float], err: list[float]) -> dict:
    n, err = np.asarray(n, float), np.abs(np.asarray(err, float))
    pairwise = [float(-np.log(err[i + 1] / err[i]) / np.log(n[i + 1] / n[i]))
                for i in range(len(n) - 1)]
    return {"fitted": float(-np.polyfit(np.log(n), np.log(err), 1)[0]), "pairwise": pairwise}


def lattice_bias(hfac: float, l1_rho: float, rho_mean: float) -> dict:
    """rho_SPH / rho - 1 of the uniform lattice, and the L1(rho) it alone
    would give if every particle carried it (bias x mean density)."""
    bias = wave_theory.lattice_density(1000, hfac) - 1.0
    floor = bias * rho_mean
    return {"hfac": hfac, "bias": bias, "l1_floor": floor, "fraction_of_L1": floor / l1_rho}


def wave_section(out: Path) -> dict:
    spec = [period(f"wave_varh_n{n}")["rel_error"] for n in WAVE_N]
    grad = [period(f"wave_gradh_n{n}")["rel_error"] for n in WAVE_N]
    best = period("wave_gradh_best")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.loglog(WAVE_N, np.abs(spec), "s-", label="spec: variable h (7), 3 iterations")
    ax.loglog(WAVE_N, np.abs(grad), "o-", label="gradh = 1 (Omega terms), hfac = 1.2")
    ref = np.array(WAVE_N, float)
    ax.loglog(ref, abs(grad[0]) * (ref[0] / ref) ** 2, color="0.6", ls="--", label="slope $N^{-2}$")
    ax.set_xlabel("number of particles N")
    ax.set_ylabel("|period error| / expected period")
    ax.set_title("Linear wave period error: spec scheme against gradh = 1")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, out / "modern_wave_convergence")
    plt.close(fig)
    return {"n": WAVE_N, "spec_rel_error": spec, "gradh_rel_error": grad,
            "spec_orders": orders(WAVE_N, spec), "gradh_orders": orders(WAVE_N, grad),
            "gradh_n100_rel_error": grad[WAVE_N.index(100)],
            "best": {"hfac": float(load_snapshot(RUNS / "wave_gradh_best" / "snap_00000.h5")
                                   .attr("hfac")),
                     "kernel": "cubic", "rel_error": best["rel_error"],
                     "period": best["period"], "period_sigma": best["period_sigma"]}}


def sod_section(out: Path) -> dict:
    spec = [final_l1(f"sod_res{k}") for k in SOD_RES]
    modern = [final_l1(f"sod_modern_res{k}") for k in SOD_RES]
    snap = load_snapshot(RUNS / "sod_modern_res1" / "snap_00000.h5")
    options = {k: snap.param(k) for k in ("gradh", "hfac", "alpha", "beta", "alphau")}
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    dx = [1e-3 / k for k in SOD_RES]
    for q, color in (("rho", "C0"), ("v", "C1"), ("P", "C2")):
        ax.loglog(dx, [r[q] for r in spec], "s--", color=color, label=f"spec: L1({q})")
        ax.loglog(dx, [r[q] for r in modern], "o-", color=color, label=f"modern: L1({q})")
    ax.loglog(dx, modern[0]["v"] * np.array(dx) / dx[0], color="0.6", ls=":", label="slope 1")
    ax.set_xlabel("left particle spacing dxleft [code length]")
    ax.set_ylabel("L1 error at t = 0.2")
    ax.set_title("Sod: spec scheme against the modern options")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    save_figure(fig, out / "modern_sod_convergence")
    plt.close(fig)
    ratios = [modern[i + 1]["v"] / modern[i]["v"] for i in range(len(modern) - 1)]
    rho_mean = float(np.mean(load_snapshot(list_snapshots(RUNS / "sod_modern_res1")[-1])
                             ["exact_rho"]))
    return {"options": options, "dxleft": dx, "spec": spec, "modern": modern,
            "modern_v_ratio_per_doubling": ratios,
            "below_swift_default": all(
                modern[0][q] < ref for q, ref in
                zip(("rho", "v", "P"), REFERENCE_SOD["SWIFT at its default eta = 1.2348 (h = 1.07 dx)"])),
            "reference": REFERENCE_SOD,
            "energy_drift_spec": energy_drift("sod"), "energy_drift_modern": energy_drift(
                "sod_modern_res1"),
            "lattice_bias": [lattice_bias(1.2, spec[0]["rho"], rho_mean),
                             lattice_bias(float(options["hfac"]), modern[0]["rho"], rho_mean)],
            "scan": scan()}


def scan() -> list[dict]:
    rows = []
    for d in sorted(RUNS.glob("sod_scan_*")):
        snap = load_snapshot(d / "snap_00000.h5")
        rows.append({"run": d.name, **{k: snap.param(k) for k in ("hfac", "alpha", "alphau")},
                     **final_l1(d.name)})
    return rows


def best_options() -> dict:
    """runs/best.in: the chosen option set, key = value per line."""
    return read_overrides(RUNS / "best.in")


def plain(value):
    """A parameter as JSON takes it: text for bytes, Python numbers."""
    if isinstance(value, bytes):
        return value.decode()
    return value.item() if hasattr(value, "item") else value


def below_peers(l1: dict) -> bool:
    """Below every peer's L1(rho), L1(v) and L1(P) at once."""
    return all(l1[q] < min(p["L1"][q] for p in PEERS_SOD) for q in ("rho", "v", "P"))


def windowed_l1(name: str) -> dict:
    """The stored L1 errors of a Toro run's final snapshot: the mean over the
    gas particles in its L1 window, Toro's [0, 1] (runs/toroN.in)."""
    snap = load_snapshot(list_snapshots(RUNS / name)[-1])
    if (snap.attrs.get("L1_xmin"), snap.attrs.get("L1_xmax")) != TORO_WINDOW:
        raise ValueError(f"{snap.path}: L1 window is not Toro's {TORO_WINDOW}")
    return dict(snap.L1)


def vsig_section() -> dict:
    """The signal-velocity scan on Sod, and the chosen set (runs/best.in)
    beside MODERN on Sod's convergence, the isothermal shock, the viscous
    wave and Toro's tests 1-5 (there also the scan's best Sod row with beta
    = 2, which the strong shocks of tests 3 and 4 rule out)."""
    scan_rows = []
    for d in sorted(RUNS.glob("sod_vsig_*")):
        snap = load_snapshot(d / "snap_00000.h5")
        l1 = final_l1(d.name)
        scan_rows.append({"run": d.name, **{k: plain(snap.param(k)) for k in SCAN_KEYS}, **l1,
                          "below_peers": below_peers(l1)})
    best = [final_l1(f"sod_best_res{k}") for k in SOD_RES]
    modern = [final_l1(f"sod_modern_res{k}") for k in SOD_RES]
    dx = [1e-3 / k for k in SOD_RES]
    toro = []
    for t in TORO:
        m, b = windowed_l1(f"toro{t}_modern"), windowed_l1(f"toro{t}_best")
        b2 = windowed_l1(f"toro{t}_beta2")
        toro.append({"test": t, "modern": m, "best": b, "beta2": b2,
                     "best_over_modern": {q: b[q] / m[q] for q in m},
                     "beta2_over_modern": {q: b2[q] / m[q] for q in m}})
    waves = {name: {"rel_error": period(f"wave_visc_{name}")["rel_error"],
                    "decay_rate": period(f"wave_visc_{name}")["decay_rate"]}
             for name in ("modern", "best")}
    return {"peers": PEERS_SOD, "scan": scan_rows, "chosen": best_options(),
            "sod": best[0], "below_peers": below_peers(best[0]),
            "convergence": {"dxleft": dx, "best": best, "modern": modern,
                            "order_v": orders([1 / d for d in dx], [r["v"] for r in best]),
                            "order_v_1x_to_8x": float(np.log(best[0]["v"] / best[-1]["v"])
                                                      / np.log(dx[0] / dx[-1]))},
            "energy_drift": energy_drift("sod_best_res1"),
            "isoshock": {"modern": final_l1("isoshock_modern"), "best": final_l1("isoshock_best")},
            "viscous_wave": waves, "toro_window": TORO_WINDOW, "toro": toro}


def switch_section(out: Path) -> dict:
    """The viscous wave with constant alpha beside the Morris & Monaghan
    switch, and Sod with the switch."""
    fixed, switch, cd10 = period("wave_visc"), period("wave_visc_mm97"), period("wave_visc_cd10")
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for name, label in (("wave_visc", "constant alpha = 1 (spec, step 12)"),
                        ("wave_visc_mm97", "avswitch = mm97 (alpha from 0.1)"),
                        ("wave_visc_cd10", "avswitch = cd10 (alpha from 0.1)")):
        ev = load_ev(RUNS / name)
        ax.plot(ev["t"], ev["ekin"], lw=1, label=f"{label}: Gamma = {period(name)['decay_rate']:.4f}")
    ax.set_xlabel("t [code time]")
    ax.set_ylabel("kinetic energy [code energy]")
    ax.set_title("Viscous linear wave (N = 100): constant alpha against the switch")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, out / "modern_avswitch_wave")
    plt.close(fig)
    return {"wave_decay_rate_fixed": fixed["decay_rate"],
            "wave_decay_rate_mm97": switch["decay_rate"],
            "wave_decay_ratio": switch["decay_rate"] / fixed["decay_rate"],
            "wave_decay_rate_cd10": cd10["decay_rate"],
            "sod_fixed": final_l1("sod"), "sod_mm97": final_l1("sod_mm97"),
            "sod_cd10": final_l1("sod_cd10"),
            "sod_alpha_max": {name: float(np.max(load_snapshot(list_snapshots(RUNS / name)[-1])
                                                 ["alpha"])) for name in ("sod_mm97", "sod_cd10")}}


KERNELS = ["cubic", "quintic", "wendlandc2", "wendlandc4"]


def kernel_section() -> dict:
    """Each kernel at its default hfac: the lattice density with h = hfac dx
    (the spec's fixed h) and the gradh wave's period error at N = 100."""
    rows = []
    for kernel in KERNELS:
        snap = load_snapshot(RUNS / f"lattice_{kernel}" / "snap_00000.h5")
        rows.append({"kernel": kernel, "hfac": float(snap.attr("hfac")),
                     "lattice_bias": float(np.mean(snap["rho"]) / float(snap.param("rho0")) - 1),
                     "gradh_wave_rel_error": period(f"wave_gradh_{kernel}")["rel_error"]})
    return {"rows": rows}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=RUNS / "modern")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    iso_spec, iso_modern = final_l1("isoshock"), final_l1("isoshock_modern")
    summary = {"wave": wave_section(args.out), "sod": sod_section(args.out),
               "avswitch": switch_section(args.out), "kernels": kernel_section(),
               "isoshock": {"spec": iso_spec, "modern": iso_modern,
                            "reference_rho": REFERENCE_ISO_RHO,
                            "below_reference": iso_modern["rho"] < REFERENCE_ISO_RHO},
               "vsig": vsig_section()}
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    w, s = summary["wave"], summary["sod"]
    print(f"wave gradh=1 (N=100): period error {100 * w['gradh_n100_rel_error']:+.4f}%, "
          f"order {w['gradh_orders']['fitted']:.2f} {w['gradh_orders']['pairwise']}")
    print(f"wave best (cubic, hfac {w['best']['hfac']}): {100 * w['best']['rel_error']:+.4f}%")
    print(f"sod modern {s['options']}: L1 rho {s['modern'][0]['rho']:.3e} v {s['modern'][0]['v']:.3e}"
          f" P {s['modern'][0]['P']:.3e}; below SWIFT at its default eta: {s['below_swift_default']}")
    print(f"sod modern L1(v) ratio per doubling: {[round(r, 3) for r in s['modern_v_ratio_per_doubling']]}")
    print(f"isoshock modern L1(rho) {iso_modern['rho']:.3e} (ndspmhd {REFERENCE_ISO_RHO})")
    for row in summary["kernels"]["rows"]:
        print(f"kernel {row['kernel']:>10} hfac {row['hfac']:.2f}: lattice rho/rho0 - 1 = "
              f"{row['lattice_bias']:+.3e}, gradh wave period error "
              f"{100 * row['gradh_wave_rel_error']:+.4f}%")
    a = summary["avswitch"]
    print(f"viscous wave decay rate: constant alpha {a['wave_decay_rate_fixed']:.4g}, "
          f"mm97 {a['wave_decay_rate_mm97']:.4g} (ratio {a['wave_decay_ratio']:.3f}), "
          f"cd10 {a['wave_decay_rate_cd10']:.4g}; Sod alpha max {a['sod_alpha_max']}")
    v = summary["vsig"]
    print(f"vsig best {v['chosen']}: L1 rho {v['sod']['rho']:.3e} v {v['sod']['v']:.3e} "
          f"P {v['sod']['P']:.3e}; below every peer: {v['below_peers']}; L1(v) order 1x-8x "
          f"{v['convergence']['order_v_1x_to_8x']:.3f}; energy drift {v['energy_drift']:.2e}")
    for row in v["toro"]:
        print(f"Toro {row['test']}: best / modern L1 in {list(TORO_WINDOW)}: " + ", ".join(
            f"{q} {r:.3f}" for q, r in row["best_over_modern"].items()) + "; beta = 2: " +
            ", ".join(f"{q} {r:.3f}" for q, r in row["beta2_over_modern"].items()))
    print(f"wrote {args.out / 'summary.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
