"""Golden regression, kept apart from the accuracy tests: the spec's default
scheme stays bit for bit what it was when the modern options (gradh,
alphau) were added. If a deliberate change to the spec's path alters these
digests, update them in the same commit and say why.

History: the Sod digest changed once, when snapshots began to store P and
cs recomputed from the final u of the step (before, the P of the predicted
u*); x, v, h, rho, u, a and du/dt were checked to be bitwise unchanged.
Both changed when the pair loops became fixed index offsets per block
(stencil.h, the performance issue): each particle's sums now run in order
of increasing j (before: interleaved over vector lanes), and the
timestep's signal speed takes the approaching pairs within the kernel's
support only (before: every approaching pair of the search window, a
superset). Against the build before, Sod at t = 0.05 differs by <= 1.4e-6
(relative) in x, v, rho, u, P (the dt sequence differs by < 1 %), the same
number of steps. As the sums no longer reduce across vector lanes, these
digests hold for any vector width (checked: -O2 with SSE2 and with
-march=native, AVX-512).
Both changed again when the density loop stopped dividing (performance
issue, session 3): 1/h = rho / (hfac m) with 1/(hfac m) computed once,
(1) as (sigma/h) sum m f(q), the cubic as 1/4 (2-q)^3 - (1-q)^3 and its
slope as 3 (1-q)^2 - 3/4 (2-q)^2 (no select between pieces), and the
timestep as 1 / max(vsig / h). Against the build before, Sod at t = 0.2
differs by <= 5e-13 (relative to each field's largest value) in x, v,
rho, u, h, P, in the same 1027 steps; ARCH= and -march=native builds
still give the same digests.
The modern options' Sod digest (alphau = 0.5) changed once, when the
conductivity moved from a scalar loop after the pair loop into the
vectorised pair loop (each pair's share now added with its other terms,
and the kernel gradients of the pair loop used): against the build
before, at t = 0.2 the largest difference relative to each field's
largest value is 8e-16 in x, 6e-13 in v, 3e-14 in h, 2e-13 in rho, 9e-14
in u, 3e-13 in P, 2e-11 in a and 5e-12 in du/dt, in the same 1323 steps,
with the L1 errors the same to 5 digits. The wave (isothermal: no
conductivity) is bitwise unchanged."""
import hashlib
import os
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()
FIELDS = ("x", "v", "h", "rho", "u", "P", "a", "dudt")

GOLDEN = {
    ("sod.in", "tmax=0.05"):
        "647a7bbee934f944787f072b9bab6f8f872bf4dbf4fc6586fa618f0207f426c1",
    ("wave_visc.in", "tmax=0.5"):
        "4a61b8dc092d1896f49732538f0edb75b8bfbe4a255115764d515406566a914b",
    # The modern options, taken before the step was rewritten as one plain
    # path (predict; derivs; correct): they hold through that rewrite.
    ("sod.in", "gradh=1", "hfac=1.0", "alpha=0.8", "alphau=0.5", "avswitch=cd10"):
        "c7c7fb4c22246d043161187794e074d97e85727c130e7dacb384308afb2d0f4b",
    ("wave_varh.in", "gradh=1", "kernel=quintic", "hfac=0"):
        "e5723a1e7073d48d03e830939f76482824dcb4a39fef56af95b6f3b48b25ad5d",
}


# The final snapshot's FIELDS of each case, as the digest was taken from
# (tests/regress/data/CASE.npz): to say how far a run that misses its digest is
# from it. The test checks that each file still has its digest.
REFERENCES = ROOT / "tests" / "regress" / "data"


def fields_digest(fields: dict[str, np.ndarray]) -> str:
    sha = hashlib.sha256()
    for name in FIELDS:
        sha.update(np.ascontiguousarray(fields[name], dtype="<f8").tobytes())
    return sha.hexdigest()


def final_fields(path: Path) -> dict[str, np.ndarray]:
    with h5py.File(path) as f:
        return {name: f[name][:] for name in FIELDS}


def digest(path: Path) -> str:
    return fields_digest(final_fields(path))


def run_case(tmp_path: Path, param: str, *words: str) -> Path:
    out = tmp_path / param
    subprocess.run([BIN, ROOT / "runs" / param, f"outdir={out}", *words], check=True,
                   capture_output=True, timeout=120)
    return sorted(out.glob("snap_*.h5"))[-1]


def final_digest(tmp_path: Path, param: str, *words: str) -> str:
    return digest(run_case(tmp_path, param, *words))


def reference_file(case: tuple[str, ...]) -> Path:
    return REFERENCES / ("_".join(w.replace("=", "-").replace(".in", "") for w in case)
                         + ".npz")


def differences(got: dict[str, np.ndarray], want: dict[str, np.ndarray]) -> str:
    """Each field's largest difference, absolute and relative to the
    field's largest value, for a run that misses its digest."""
    lines = []
    for name in FIELDS:
        if got[name].shape != want[name].shape:
            lines.append(f"  {name}: {got[name].shape} values against {want[name].shape}")
            continue
        diff = float(np.max(np.abs(got[name] - want[name])))
        scale = float(np.max(np.abs(want[name]))) or 1.0
        lines.append(f"  {name}: largest difference {diff:.3e} ({diff / scale:.3e} relative)")
    return "\n".join(lines)


@pytest.mark.parametrize("case", list(GOLDEN))
def test_reference_fields_have_their_digest(case):
    with np.load(reference_file(case)) as ref:
        assert fields_digest(dict(ref)) == GOLDEN[case]


@pytest.mark.parametrize("case", list(GOLDEN))
def test_spec_scheme_is_unchanged(tmp_path, case):
    got = final_fields(run_case(tmp_path, *case))
    if fields_digest(got) != GOLDEN[case]:
        with np.load(reference_file(case)) as ref:
            pytest.fail(f"{' '.join(case)}: the digest differs\n"
                        + differences(got, dict(ref)))
