"""Where the L1 error of a shock-tube run comes from, region by region.

The final snapshot's gas particles are split by the structure of the exact
Riemann solution at its time: constant states, rarefaction fans, and bands of
+-K mean smoothing lengths (default 3) around each contact and shock. The wave
positions come from the core's exact solution on a fine grid
(`sph1d exact OUTDIR/params.used t=T npoints=N`, default 20001): a run of grid
intervals over which (rho, v, P) change is a fan when it spans many intervals
and a discontinuity when it spans one or two; a discontinuity across which v
and P are continuous is a contact, otherwise a shock. Nothing is hard-coded
for Sod: an isothermal tube (rarefaction + shock, no contact) comes out with
one star region.

Per region: gas-particle count, contribution to L1 of rho, v and P
(sum |SPH - exact_*| / N_gas over the region, so the contributions add up
to the snapshot's L1_* attributes, which is checked), and the mean absolute
and signed velocity errors relative to the star velocity v_star.

:func:`decompose` is what ``scripts/shock_regions.py OUTDIR`` writes to
OUTDIR/regions.json; :func:`l1_by_region` its L1 contributions alone.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .core import exact_grid
from .snapshots import Snapshot, final_snapshot, gas_mask

__all__ = [
    "QUANTITIES", "REGION_NPOINTS", "BAND_H", "KERNEL_SUPPORT", "Wave", "Region",
    "find_waves", "state_values", "star_velocity", "band_halfwidth", "build_regions",
    "region_stats", "l1_check", "decompose", "l1_by_region", "format_table",
    "initial_states", "boundary_motion", "plateau_rms", "floor_errors",
]

QUANTITIES = ("rho", "v", "P")
REGION_NPOINTS = 20001  # exact grid for locating the waves
BAND_H = 3.0  # half-width of contact/shock bands in mean smoothing lengths
KERNEL_SUPPORT = 2.0  # W = 0 for r >= 2 h (include/sph/kernel.h KERNEL_SUPPORT)
CHANGE_TOL = 1e-10  # relative change between grid points that counts as "not constant"
MAX_JUMP_INTERVALS = 2  # a changing run this short is a discontinuity, longer is a fan
L1_CHECK_RTOL = 1e-10  # sum of contributions against the stored L1_* attributes


@dataclass
class Wave:
    """One wave of the exact solution: a fan [x_lo, x_hi] or a jump x_lo = x_hi."""

    kind: str  # "rarefaction", "contact" or "shock"
    x_lo: float
    x_hi: float

    @property
    def centre(self) -> float:
        """Middle of the wave (its position, for a jump)."""
        return 0.5 * (self.x_lo + self.x_hi)

    @property
    def is_jump(self) -> bool:
        """True for a contact or a shock, False for a rarefaction fan."""
        return self.kind in ("contact", "shock")


@dataclass
class Region:
    """A set of gas particles: [x_lo, x_hi) of a state, fan or band."""

    name: str
    kind: str  # "state", "fan" or "band"
    x_lo: float
    x_hi: float


# ------------------------------------------------------- wave structure --

def _changing_intervals(grid: dict[str, np.ndarray]) -> np.ndarray:
    """True for grid intervals over which rho, v or P changes."""
    changed = np.zeros(grid["x"].size - 1, dtype=bool)
    for name in QUANTITIES:
        q = grid[name]
        scale = max(float(np.max(np.abs(q))), np.finfo(float).tiny)
        changed |= np.abs(np.diff(q)) > CHANGE_TOL * scale
    return changed


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index of each run of True in mask."""
    padded = np.concatenate([[False], mask, [False]]).astype(int)
    edges = np.diff(padded)
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), ends.tolist()))


def _jump_kind(grid: dict[str, np.ndarray], i0: int, i1: int) -> str:
    """'contact' if v and P are continuous across points i0..i1+1, else 'shock'."""
    for name in ("v", "P"):
        q = grid[name]
        scale = max(float(np.max(np.abs(q))), np.finfo(float).tiny)
        if abs(q[i1 + 1] - q[i0]) > CHANGE_TOL * scale:
            return "shock"
    return "contact"


def find_waves(grid: dict[str, np.ndarray]) -> list[Wave]:
    """Fans and jumps of an exact solution on a fine grid, left to right."""
    x = grid["x"]
    waves = []
    for i0, i1 in _runs(_changing_intervals(grid)):
        if i1 - i0 + 1 <= MAX_JUMP_INTERVALS:
            xj = 0.5 * (x[i0] + x[i1 + 1])
            waves.append(Wave(_jump_kind(grid, i0, i1), float(xj), float(xj)))
        else:  # from the last point of the state before to the first after
            waves.append(Wave("rarefaction", float(x[i0]), float(x[i1 + 1])))
    if not waves:
        raise ValueError("exact solution is constant: no wave to decompose by")
    return waves


def state_values(grid: dict[str, np.ndarray], x_lo: float, x_hi: float) -> dict[str, float]:
    """rho, v, P of the constant state between x_lo and x_hi (its middle point)."""
    i = int(np.argmin(np.abs(grid["x"] - 0.5 * (x_lo + x_hi))))
    return {name: float(grid[name][i]) for name in QUANTITIES}


def star_velocity(grid: dict[str, np.ndarray], waves: list[Wave]) -> float:
    """Velocity of the constant states between the outermost waves."""
    vs = [state_values(grid, a.x_hi, b.x_lo)["v"] for a, b in zip(waves, waves[1:])]
    if not vs:
        raise ValueError("exact solution has a single wave: no star region")
    if max(vs) - min(vs) > CHANGE_TOL * max(abs(v) for v in vs):
        raise ValueError(f"star states have different velocities {vs}")
    return vs[0]


# --------------------------------------------------------------- regions --

def band_halfwidth(snap: Snapshot, x_jump: float, nband: float) -> float:
    """nband times the mean h of the gas particles whose kernel covers x_jump."""
    gas = gas_mask(snap)
    x, h = snap["x"][gas], snap["h"][gas]
    near = np.abs(x - x_jump) < KERNEL_SUPPORT * h
    if not np.any(near):
        raise ValueError(f"{snap.path}: no gas particle's kernel covers x = {x_jump:g}")
    return nband * float(np.mean(h[near]))


def _state_name(index: int, nstates: int, left: Wave | None, right: Wave | None,
                nstar: int) -> str:
    if index == 0:
        return "left state"
    if index == nstates - 1:
        return "right state"
    if right is not None and right.kind == "contact":
        return "star, left of contact"
    if left is not None and left.kind == "contact":
        return "star, right of contact"
    return "star region" if nstar == 1 else f"star region {index}"


def _unique(names: list[str]) -> list[str]:
    return [n if names.count(n) == 1 else f"{n} #{names[:i].count(n) + 1}"
            for i, n in enumerate(names)]


def build_regions(snap: Snapshot, waves: list[Wave], nband: float) -> list[Region]:
    """States, fans and jump bands, left to right, tiling [-inf, inf)."""
    # each wave occupies [lo, hi): a fan its extent, a jump its band
    spans = []
    for w in waves:
        if w.is_jump:
            half = band_halfwidth(snap, w.centre, nband)
            spans.append((w.centre - half, w.centre + half))
        else:
            spans.append((w.x_lo, w.x_hi))
    for (a_lo, a_hi), (b_lo, b_hi), wa, wb in zip(spans, spans[1:], waves, waves[1:]):
        if b_lo < a_hi:
            raise ValueError(f"{snap.path}: the {wa.kind} region [{a_lo:.4g}, {a_hi:.4g}] "
                             f"overlaps the {wb.kind} region [{b_lo:.4g}, {b_hi:.4g}]; "
                             "use narrower bands (--bands)")
    nstates = len(waves) + 1
    edges = [-np.inf] + [e for span in spans for e in span] + [np.inf]
    names, regions = [], []
    for k in range(nstates):
        left = waves[k - 1] if k > 0 else None
        right = waves[k] if k < len(waves) else None
        names.append(_state_name(k, nstates, left, right, nstates - 2))
        regions.append(Region("", "state", edges[2 * k], edges[2 * k + 1]))
        if right is not None:
            names.append(f"{right.kind} band" if right.is_jump else "rarefaction fan")
            regions.append(Region("", "band" if right.is_jump else "fan",
                                  spans[k][0], spans[k][1]))
    for region, name in zip(regions, _unique(names)):
        region.name = name
    return regions


# ------------------------------------------------------------ statistics --

def in_l1_window(snap: Snapshot) -> np.ndarray:
    """The particles in the window of the L1 errors: x in [l1xmin, l1xmax]
    as given (by default every particle; the core's l1.h)."""
    lo = float(snap.params.get("l1xmin", -np.inf))
    hi = float(snap.params.get("l1xmax", np.inf))
    return (snap["x"] >= lo) & (snap["x"] <= hi)


def region_stats(snap: Snapshot, regions: list[Region], v_star: float) -> list[dict[str, Any]]:
    """Per region: n, L1 contributions, relative velocity errors; over the
    gas particles in the L1 window (parameters l1xmin, l1xmax; by default
    all), as the stored L1 errors are."""
    gas = gas_mask(snap) & in_l1_window(snap)
    x = snap["x"][gas]
    ngas = int(gas.sum())
    err = {q: snap[q][gas] - snap[f"exact_{q}"][gas] for q in QUANTITIES}
    rows = []
    for r in regions:
        sel = (x >= r.x_lo) & (x < r.x_hi)
        row: dict[str, Any] = asdict(r)
        row["x_lo"] = None if not np.isfinite(r.x_lo) else r.x_lo  # JSON has no inf
        row["x_hi"] = None if not np.isfinite(r.x_hi) else r.x_hi
        row["n_gas"] = int(sel.sum())
        for q in QUANTITIES:
            row[f"L1_{q}_contribution"] = float(np.sum(np.abs(err[q][sel])) / ngas)
        rel = err["v"][sel] / v_star
        row["mean_abs_rel_v_error"] = float(np.mean(np.abs(rel))) if sel.any() else None
        row["mean_signed_rel_v_error"] = float(np.mean(rel)) if sel.any() else None
        rows.append(row)
    if sum(row["n_gas"] for row in rows) != ngas:
        raise RuntimeError(f"{snap.path}: regions do not cover every gas particle")
    return rows


def l1_check(snap: Snapshot, rows: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Sum of region contributions against the stored L1_* attributes."""
    out = {}
    for q in QUANTITIES:
        total = sum(row[f"L1_{q}_contribution"] for row in rows)
        stored = float(snap.attr(f"L1_{q}"))
        if abs(total - stored) > L1_CHECK_RTOL * max(abs(stored), np.finfo(float).tiny):
            raise RuntimeError(f"{snap.path}: region contributions to L1_{q} add up to "
                               f"{total!r}, the stored attribute is {stored!r}")
        out[q] = {"stored": stored, "sum_of_regions": total}
    return out


def decompose(outdir: str | Path, npoints: int = REGION_NPOINTS, nband: float = BAND_H) -> dict[str, Any]:
    """The full decomposition of outdir's final snapshot, as a JSON-able dict."""
    snap = final_snapshot(outdir)
    grid = exact_grid(outdir, snap.time, npoints)
    waves = find_waves(grid)
    v_star = star_velocity(grid, waves)
    regions = build_regions(snap, waves, nband)
    rows = region_stats(snap, regions, v_star)
    for row in rows:
        for q in QUANTITIES:
            stored = float(snap.attr(f"L1_{q}"))
            row[f"L1_{q}_fraction"] = row[f"L1_{q}_contribution"] / stored if stored else None
    return {
        "outdir": str(outdir), "snapshot": snap.path.name, "time": snap.time,
        "n_gas": int(gas_mask(snap).sum()), "exact_npoints": npoints,
        "band_halfwidth_in_mean_h": nband,
        "waves": [asdict(w) for w in waves], "v_star": v_star,
        "L1": l1_check(snap, rows), "regions": rows,
    }


def l1_by_region(outdir: str | Path, npoints: int = REGION_NPOINTS,
                 nband: float = BAND_H) -> dict[str, dict[str, float]]:
    """Each region's contribution to the L1 errors of outdir's final snapshot:
    ``{region name: {"rho": ..., "v": ..., "P": ...}}``, left to right; over
    the regions they add up to the snapshot's L1_* attributes."""
    result = decompose(outdir, npoints, nband)
    return {row["name"]: {q: row[f"L1_{q}_contribution"] for q in QUANTITIES}
            for row in result["regions"]}


def _fmt(value: float | None, spec: str, none: str = "-") -> str:
    """value formatted by spec; `none` right-aligned to the same width if None."""
    if value is None:
        return none.rjust(int(spec.lstrip("+").split(".")[0]))
    return format(value, spec)


def format_table(result: dict[str, Any]) -> str:
    """Readable table of the decomposition."""
    lines = [f"{result['outdir']} {result['snapshot']}: t = {result['time']:g}, "
             f"{result['n_gas']} gas particles, v_star = {result['v_star']:.6g}",
             "waves: " + ", ".join(
                 f"{w['kind']} at x = {w['x_lo']:.4f}" if w["x_lo"] == w["x_hi"]
                 else f"{w['kind']} x = [{w['x_lo']:.4f}, {w['x_hi']:.4f}]"
                 for w in result["waves"]),
             f"bands: +-{result['band_halfwidth_in_mean_h']:g} mean h; contribution = "
             "sum|SPH-exact| / N_gas (% of L1); rel. v error = (v - v_exact) / v_star",
             ""]
    head = (f"{'region':<24}{'x from':>9}{'x to':>9}{'n':>6}  "
            f"{'L1(rho) contrib':>18}{'L1(v) contrib':>18}{'L1(P) contrib':>18}"
            f"{'<|dv|>/v*':>11}{'<dv>/v*':>11}")
    lines += [head, "-" * len(head)]
    for row in result["regions"]:
        cells = "".join(
            f"{row[f'L1_{q}_contribution']:>10.2e} ({100 * (row[f'L1_{q}_fraction'] or 0):4.1f}%)"
            for q in QUANTITIES)
        lines.append(f"{row['name']:<24}{_fmt(row['x_lo'], '9.4f', '-inf')}"
                     f"{_fmt(row['x_hi'], '9.4f', '+inf')}"
                     f"{row['n_gas']:>6}  {cells}"
                     f"{_fmt(row['mean_abs_rel_v_error'], '11.2e')}"
                     f"{_fmt(row['mean_signed_rel_v_error'], '+11.2e')}")
    lines.append("-" * len(head))
    total = "".join(f"{result['L1'][q]['stored']:>10.2e} (100%) " for q in QUANTITIES)
    lines.append(f"{'total = stored L1_*':<24}{'':>18}{result['n_gas']:>6}  {total}")
    return "\n".join(lines)


# ------------------------------------------- set-up, boundaries, plateaus --

def initial_states(snap: Snapshot, margin: float = 0.1) -> dict[str, float]:
    """The SPH states either side of the diaphragm at x = 0: the medians of
    rho and P over the gas particles more than `margin` from x = 0 and from
    the walls (/params xmin, xmax), as ``{"rho_l", "P_l", "rho_r", "P_r"}``."""
    x, gas = snap["x"], gas_mask(snap)
    sides = {"l": gas & (x < -margin) & (x > float(snap.param("xmin")) + margin),
             "r": gas & (x > margin) & (x < float(snap.param("xmax")) - margin)}
    return {f"{q}_{side}": float(np.median(snap[q][sel])) for side, sel in sides.items()
            for q in ("rho", "P")}


def boundary_motion(first: Snapshot, last: Snapshot) -> dict[str, Any]:
    """The boundary particles (type != 0) of a run, from two of its snapshots:
    ``nbound`` (/params), ``count`` (in `first`), ``ends`` (how many of them
    are among the nbound first and nbound last particles), ``vmax`` (their
    max |v| in `last`) and ``moved`` (their largest displacement, by id)."""
    b0, b1 = first["type"] != 0, last["type"] != 0
    nb, n = int(first.param("nbound")), int(first.attr("n"))
    x0 = dict(zip(first["id"][b0].tolist(), first["x"][b0].tolist()))
    moved = max(abs(x - x0.get(i, np.nan)) for i, x in zip(last["id"][b1].tolist(), last["x"][b1].tolist()))
    return {"nbound": nb, "count": int(b0.sum()), "ends": int(b0[:nb].sum() + b0[n - nb:].sum()),
            "vmax": float(np.max(np.abs(last["v"][b1]))), "moved": float(moved)}


def plateau_rms(snap: Snapshot, x_lo: float, x_hi: float) -> float:
    """The scatter of the velocity on a plateau of the exact solution: the
    rms of v - exact_v over the gas particles with x_lo < x < x_hi."""
    x = snap["x"]
    sel = gas_mask(snap) & (x > x_lo) & (x < x_hi)
    return float(np.sqrt(np.mean((snap["v"][sel] - snap["exact_v"][sel]) ** 2)))


def floor_errors(first: Snapshot, last: Snapshot, regions: dict[str, Any]) -> dict[str, float]:
    """The errors of a Sod run that do not fall with the spacing, from its
    first and last snapshots and a :func:`decompose` result (regions by name,
    v_star), which may be that of another resolution of the same problem:

    - ``lattice_bias``: the initial left state's SPH density over /params
      rhol, minus 1 (:func:`initial_states`);
    - ``left_median_rel_rho``: the median of (rho - exact_rho) / exact_rho
      over the gas left of the "left state" region's right end, and
      ``left_L1_rho`` the sum of |rho - exact_rho| there over the number of
      gas particles (its part of an L1 error over every gas particle);
    - ``star_left_rel_v``, ``star_right_rel_v``: the mean of
      (v - exact_v) / v_star over the two star regions;
    - ``dxleft`` (/params) and ``L1_rho`` (the last snapshot's attribute).
    """
    reg = {g["name"]: g for g in regions["regions"]}
    x, gas = last["x"], gas_mask(last)
    left = gas & (x < reg["left state"]["x_hi"])
    drho = last["rho"][left] - last["exact_rho"][left]
    dv = (last["v"] - last["exact_v"]) / regions["v_star"]
    star = [float(np.mean(dv[gas & (x > g["x_lo"]) & (x < g["x_hi"])]))
            for g in (reg["star, left of contact"], reg["star, right of contact"])]
    return {"dxleft": float(first.param("dxleft")),
            "lattice_bias": initial_states(first)["rho_l"] / float(first.param("rhol")) - 1,
            "left_median_rel_rho": float(np.median(drho / last["exact_rho"][left])),
            "left_L1_rho": float(np.sum(np.abs(drho))) / int(gas.sum()),
            "star_left_rel_v": star[0], "star_right_rel_v": star[1],
            "L1_rho": float(last.attr("L1_rho"))}
