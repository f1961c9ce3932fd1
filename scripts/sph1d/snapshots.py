"""Readers for sph1d output: HDF5 snapshots and the ev.txt energy log.

An output folder holds ``ev.txt`` (one row per time step, columns named by
its ``#`` header line) and ``snap_NNNNN.h5`` snapshots. Everything here only
reads what the C core stored; nothing is recomputed.

A :class:`Snapshot` gives its datasets as attributes (``s.rho``, ``s.x``,
...) and as items (``s["rho"]``), the core's exact solution at the particle
positions as ``s.exact`` (an :class:`ExactSolution`, or None), the root
attributes ``time`` and ``step``, the ``/params`` group as the dict
``s.params`` and the stored L1 errors as the dict ``s.L1``.
"""

from __future__ import annotations

import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import h5py
import numpy as np

__all__ = [
    "EV_NAME", "SNAP_PATTERN", "EXACT_FIELDS", "L1_FIELDS", "TIME_RTOL",
    "ExactSolution", "Snapshot", "decode_attr", "snapshot_index", "list_snapshots",
    "load_snapshot", "load", "load_ev", "ev_column", "crash_files", "final_snapshot",
    "snapshot_at", "gas_mask", "run_name", "is_isothermal", "energy_change",
    "eos_residuals", "smoothing_residual",
]

EV_NAME = "ev.txt"
SNAP_PATTERN = re.compile(r"^snap_(\d+)\.h5$")
EXACT_FIELDS = ("rho", "v", "P", "u")  # exact_<name> datasets of a snapshot
L1_FIELDS = ("rho", "v", "P")  # L1_<name> root attributes of a snapshot
TIME_RTOL = 1e-12  # snapshot time against a requested time


@dataclass
class ExactSolution:
    """An exact solution: positions ``x`` and ``rho``, ``v``, ``P``, ``u`` there.

    ``time`` is the time of the solution (None when not known).
    """

    x: np.ndarray
    rho: np.ndarray
    v: np.ndarray
    P: np.ndarray
    u: np.ndarray
    time: float | None = None

    def as_dict(self) -> dict[str, np.ndarray]:
        """The columns ``x rho v P u`` as a dict of arrays."""
        return {"x": self.x, "rho": self.rho, "v": self.v, "P": self.P, "u": self.u}


@dataclass
class Snapshot:
    """One snapshot: root attributes, /params, and root datasets.

    Datasets are attributes too: ``s.rho is s["rho"]``.
    """

    path: Path
    attrs: dict[str, Any]
    params: dict[str, Any]
    data: dict[str, np.ndarray]
    units: dict[str, str] = field(default_factory=dict)
    descriptions: dict[str, str] = field(default_factory=dict)

    @property
    def time(self) -> float:
        """Simulation time of the snapshot (root attribute ``time``)."""
        return float(self.attr("time"))

    @property
    def step(self) -> int:
        """Time step number of the snapshot (root attribute ``step``)."""
        return int(self.attr("step"))

    @property
    def has_exact(self) -> bool:
        """True when the core stored an exact solution in this file."""
        return any(name.startswith("exact_") for name in self.data)

    @property
    def exact(self) -> ExactSolution | None:
        """The core's exact solution at the particles (``exact_*`` datasets).

        None when the snapshot has no ``exact_*`` dataset; KeyError naming the
        file when only some of ``exact_rho exact_v exact_P exact_u`` are there.
        """
        if not self.has_exact:
            return None
        columns = {name: self[f"exact_{name}"] for name in EXACT_FIELDS}
        return ExactSolution(x=self["x"], time=self.time, **columns)

    @property
    def L1(self) -> dict[str, float] | None:  # noqa: N802 - the core's name
        """The stored L1 errors ``{"rho": L1_rho, "v": L1_v, "P": L1_P}``.

        Only the attributes present are included; None when there is none.
        """
        return self._l1_attrs("L1_")

    @property
    def L1vol(self) -> dict[str, float] | None:  # noqa: N802 - the core's name
        """The volume-weighted L1 errors ``{"rho": L1vol_rho, ...}``:
        sum |SPH - exact| m / rho over the window's length, the window
        being ``(attrs["L1_xmin"], attrs["L1_xmax"])`` like ``L1``'s."""
        return self._l1_attrs("L1vol_")

    def _l1_attrs(self, prefix: str) -> dict[str, float] | None:
        """The attributes prefix + rho, v, P that are present, or None."""
        out = {q: float(self.attrs[prefix + q]) for q in L1_FIELDS if prefix + q in self.attrs}
        return out or None

    def attr(self, name: str) -> Any:
        """Root attribute ``name``; KeyError naming the file if absent."""
        if name not in self.attrs:
            raise KeyError(
                f"{self.path}: no root attribute '{name}' "
                f"(has: {', '.join(sorted(self.attrs))})"
            )
        return self.attrs[name]

    def param(self, name: str) -> Any:
        """Input parameter ``name`` from /params; KeyError naming the file."""
        if name not in self.params:
            raise KeyError(
                f"{self.path}: no attribute '{name}' in /params "
                f"(has: {', '.join(sorted(self.params))})"
            )
        return self.params[name]

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.data:
            raise KeyError(
                f"{self.path}: no dataset '{name}' "
                f"(has: {', '.join(sorted(self.data))})"
            )
        return self.data[name]

    def __contains__(self, name: object) -> bool:
        return name in self.data

    def __getattr__(self, name: str) -> np.ndarray:
        # Called only when ordinary lookup fails: the datasets as attributes.
        data = self.__dict__.get("data")
        if data is not None and name in data:
            return data[name]
        where = self.__dict__.get("path", "Snapshot")
        has = ", ".join(sorted(data)) if data is not None else "none"
        raise AttributeError(f"{where}: no attribute or dataset '{name}' (datasets: {has})")

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(self.__dict__.get("data", {})))


def decode_attr(value: Any) -> Any:
    """Turn an HDF5 attribute into plain Python (str, int, float or array)."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8").rstrip("\x00")
    if isinstance(value, np.ndarray):
        if value.size == 1:
            return decode_attr(value.reshape(-1)[0])
        if value.dtype.kind in ("S", "O", "U"):
            return [decode_attr(v) for v in value.reshape(-1)]
        return value
    if isinstance(value, np.generic):
        return value.item()
    return value


def _decode_attrs(attrs: h5py.AttributeManager) -> dict[str, Any]:
    return {str(k): decode_attr(attrs[k]) for k in attrs.keys()}


def snapshot_index(path: Path) -> int:
    """The number NNNNN of ``snap_NNNNN.h5``."""
    match = SNAP_PATTERN.match(path.name)
    if match is None:
        raise ValueError(f"{path}: not a snapshot name (snap_NNNNN.h5)")
    return int(match.group(1))


def list_snapshots(outdir: str | Path) -> list[Path]:
    """Snapshots ``snap_NNNNN.h5`` of ``outdir``, sorted by number.

    Raises FileNotFoundError if the folder is missing or has no snapshot.
    """
    outdir = Path(outdir)
    if not outdir.is_dir():
        raise FileNotFoundError(f"{outdir}: output folder does not exist")
    snaps = [p for p in outdir.iterdir() if SNAP_PATTERN.match(p.name)]
    if not snaps:
        raise FileNotFoundError(f"{outdir}: no snapshot files snap_NNNNN.h5")
    return sorted(snaps, key=snapshot_index)


def _read_datasets(
    f: h5py.File, path: Path
) -> tuple[dict[str, np.ndarray], dict[str, str], dict[str, str]]:
    data: dict[str, np.ndarray] = {}
    units: dict[str, str] = {}
    descriptions: dict[str, str] = {}
    for name, obj in f.items():
        if not isinstance(obj, h5py.Dataset):
            continue
        data[name] = np.asarray(obj[()])
        units[name] = str(decode_attr(obj.attrs.get("units", "")))
        descriptions[name] = str(decode_attr(obj.attrs.get("description", "")))
    lengths = {name: arr.shape[0] for name, arr in data.items() if arr.ndim == 1}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"{path}: datasets have different lengths {lengths}")
    return data, units, descriptions


def load_snapshot(path: str | Path) -> Snapshot:
    """Read one HDF5 snapshot written by the core."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: snapshot file does not exist")
    try:
        with h5py.File(path, "r") as f:
            attrs = _decode_attrs(f.attrs)
            params = _decode_attrs(f["params"].attrs) if "params" in f else {}
            data, units, descriptions = _read_datasets(f, path)
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read as HDF5 ({exc})") from exc
    snap = Snapshot(path, attrs, params, data, units, descriptions)
    _ = snap.time  # fail early, naming the file, if 'time' is missing
    n = attrs.get("n")
    if n is not None and "x" in data and data["x"].shape[0] != int(n):
        raise ValueError(
            f"{path}: attribute n = {n} but dataset x has {data['x'].shape[0]} rows"
        )
    return snap


def load(path: str | Path) -> Snapshot:
    """A snapshot file ``snap_NNNNN.h5``, or the last snapshot of an output folder."""
    path = Path(path)
    if path.is_dir():
        return final_snapshot(path)
    return load_snapshot(path)


def _ev_header(path: Path) -> list[str]:
    with path.open() as f:
        first = f.readline()
    if not first.startswith("#"):
        raise ValueError(f"{path}: first line must be a '# name name ...' header")
    names = first.lstrip("#").split()
    if not names:
        raise ValueError(f"{path}: header line names no columns")
    if len(set(names)) != len(names):
        raise ValueError(f"{path}: repeated column names in header {names}")
    return names


def load_ev(outdir: str | Path) -> dict[str, np.ndarray]:
    """Columns of ``outdir/ev.txt`` keyed by the names in its header line."""
    path = Path(outdir) / EV_NAME
    if not path.is_file():
        raise FileNotFoundError(f"{path}: energy log does not exist")
    names = _ev_header(path)
    try:
        table = np.loadtxt(path, comments="#", ndmin=2)
    except ValueError as exc:
        raise ValueError(f"{path}: malformed row ({exc})") from exc
    if table.shape[0] == 0:
        raise ValueError(f"{path}: no data rows after the header")
    if table.shape[1] != len(names):
        raise ValueError(
            f"{path}: header names {len(names)} columns {names} "
            f"but rows have {table.shape[1]}"
        )
    return {name: table[:, i].copy() for i, name in enumerate(names)}


def ev_column(ev: dict[str, np.ndarray], name: str, outdir: str | Path) -> np.ndarray:
    """Column ``name`` of a loaded ev table; KeyError naming ev.txt."""
    if name not in ev:
        raise KeyError(
            f"{Path(outdir) / EV_NAME}: no column '{name}' (has: {', '.join(ev)})"
        )
    return ev[name]


def crash_files(outdir: str | Path) -> list[Path]:
    """crash_*.h5 files the core leaves when a run fails."""
    return sorted(Path(outdir).glob("crash_*.h5"))


def final_snapshot(outdir: str | Path) -> Snapshot:
    """The last snap_NNNNN.h5 of outdir; warns when the run left a crash file."""
    outdir = Path(outdir)
    crashes = crash_files(outdir)
    if crashes:
        warnings.warn(f"{outdir}: the run failed ({crashes[-1].name} present); its last "
                      "snapshot is earlier than tmax", stacklevel=2)
    return load_snapshot(list_snapshots(outdir)[-1])


def snapshot_at(outdir: str | Path, time: float) -> Snapshot:
    """The snapshot of outdir whose time attribute is `time` (rel. 1e-12)."""
    outdir = Path(outdir)
    times = []
    for path in list_snapshots(outdir):
        snap = load_snapshot(path)
        if abs(snap.time - time) <= TIME_RTOL * max(abs(time), 1.0):
            return snap
        times.append(snap.time)
    raise ValueError(f"{outdir}: no snapshot at t = {time:g} "
                     f"(snapshot times: {', '.join(f'{t:g}' for t in times)})")


def gas_mask(snap: Snapshot) -> np.ndarray:
    """Mask of gas particles (type 0)."""
    return np.asarray(snap["type"]) == 0


def run_name(outdir: str | Path) -> str:
    """The OUTDIR's folder name."""
    return Path(outdir).resolve().name


def is_isothermal(snap: Snapshot) -> bool:
    """True when the snapshot's eos attribute is 'isothermal'."""
    return str(snap.attr("eos")) == "isothermal"


# ---- checks of what a run stored ----

def energy_change(ev: dict[str, np.ndarray]) -> float:
    """The largest relative change of the total energy over a run:
    max_t |E(t) - E(0)| / |E(0)| with E = etot - ebound of an ev.txt table
    (:func:`load_ev`): ebound, the energy the boundary particles gave the
    gas, is left out of the balance when the table has it."""
    etot = ev["etot"] - ev["ebound"] if "ebound" in ev else ev["etot"]
    return float(np.max(np.abs(etot - etot[0])) / abs(etot[0]))


def eos_residuals(snap: Snapshot) -> dict[str, float]:
    """How far the gas particles of an ideal-gas snapshot are from its
    equation of state, gamma being the root attribute ``gamma``:
    ``{"P": max |P - (gamma - 1) rho u| / P,
    "cs": max |cs - sqrt(gamma (gamma - 1) u)| / cs}``."""
    gamma, gas = float(snap.attr("gamma")), gas_mask(snap)
    rho, u, p, cs = (snap[q][gas] for q in ("rho", "u", "P", "cs"))
    return {"P": float(np.max(np.abs(p - (gamma - 1) * rho * u) / p)),
            "cs": float(np.max(np.abs(cs - np.sqrt(gamma * (gamma - 1) * u)) / cs))}


def smoothing_residual(snap: Snapshot) -> float:
    """How well the gas particles' smoothing lengths satisfy h = hfac m / rho
    (the spec's eq. 7; hfac the root attribute): max |h rho / (hfac m) - 1|."""
    gas, hfac = gas_mask(snap), float(snap.attr("hfac"))
    return float(np.max(np.abs(snap["h"][gas] * snap["rho"][gas] / (hfac * snap["m"][gas]) - 1)))
