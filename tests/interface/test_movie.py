"""scripts/movie.py on short runs: one frame per snapshot, the stills, and an
mp4 when ffmpeg is on the PATH (make movie's set-up installs it)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()


@pytest.mark.parametrize("param, words, frames", [
    ("sod.in", ("tmax=0.04", "dtout=0.01"), 5),
    ("wave_visc.in", ("tmax=0.3", "dtout=0.1"), 4),
])
def test_movie_of_a_run(tmp_path: Path, param: str, words: tuple, frames: int) -> None:
    out = tmp_path / "run"
    done = subprocess.run([str(BIN), str(ROOT / "runs" / param), f"outdir={out}", *words],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    movie = tmp_path / "movies" / "m"
    made = subprocess.run([sys.executable, str(ROOT / "scripts" / "movie.py"), str(out),
                           "--out", str(movie), "--fps", "5"],
                          capture_output=True, text=True, timeout=300)
    assert made.returncode == 0, made.stderr
    with Image.open(movie.with_suffix(".gif")) as gif:
        assert gif.n_frames == frames
    for k in (0, frames // 2, frames - 1):
        assert (movie.parent / f"m_frame{k:03d}.png").stat().st_size > 10000
    if shutil.which("ffmpeg"):
        assert movie.with_suffix(".mp4").stat().st_size > 10000


def test_movie_needs_two_snapshots(tmp_path: Path) -> None:
    out = tmp_path / "run"
    subprocess.run([str(BIN), str(ROOT / "runs" / "sod.in"), f"outdir={out}", "tmax=0.01",
                    "dtout=1"], capture_output=True, text=True, timeout=60, check=True)
    (out / "snap_00001.h5").unlink()
    made = subprocess.run([sys.executable, str(ROOT / "scripts" / "movie.py"), str(out),
                           "--out", str(tmp_path / "m")], capture_output=True, text=True,
                          timeout=60)
    assert made.returncode == 1 and "a movie needs at least 2" in made.stderr
