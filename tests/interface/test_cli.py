"""The program's input handling (engine issue): every bad input exits
non-zero before anything is written, and the message names the file, the
line and the key."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# SPH1D_BIN: another build of the binary (scripts/hardening/asan.sh: bin-asan/sph1d).
BIN = Path(os.environ.get("SPH1D_BIN", ROOT / "bin" / "sph1d")).absolute()

GOOD = """\
# a small wave (the line under test is line 7)
problem = wave
nmax = 200
tmax = 0.1
dtout = 0.05
xmin = 0
"""


def run(args, cwd):
    return subprocess.run([str(BIN), *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=60)


def write(tmp_path, text, name="case.in"):
    path = tmp_path / name
    path.write_bytes(text.encode() if isinstance(text, str) else text)
    return path


@pytest.mark.parametrize("line, expect", [
    ("alhpa = 1", ["case.in:7", "unknown key 'alhpa'"]),
    ("alpha = 1x", ["case.in:7", "'alpha'", "'1x'", "not a number"]),
    ("alpha = -1", ["case.in:7", "'alpha'", "out of range", "[0, 100]"]),
    ("alpha =", ["case.in:7", "'alpha'", "empty"]),
    ("alpha = nan", ["case.in:7", "'alpha'", "not finite"]),
    ("alpha = inf", ["case.in:7", "'alpha'", "not finite"]),
    ("cs = 1e999", ["case.in:7", "'cs'", "not finite or overflows"]),
    ("nx = 2.5", ["case.in:7", "'nx'", "not an integer"]),
    ("eos = polytropic", ["case.in:7", "'eos'", "isothermal|adiabatic"]),
    ("nmax = 300", ["case.in:7", "'nmax'", "given twice", "case.in:3"]),
    ("just some words", ["case.in:7", "expected 'key = value'"]),
    ("rho0 = 0", ["case.in:7", "'rho0'", "out of range", "> 0"]),
    ("nx = 500", ["'nmax'", "n = 500", "nmax >= "]),
    ("xmax = -1", ["'xmax'", "greater than xmin"]),
])
def test_bad_input_is_refused_before_writing(tmp_path, line, expect):
    param = write(tmp_path, GOOD + line + "\n")
    out = tmp_path / "out"
    result = run([param, f"outdir={out}"], tmp_path)
    assert result.returncode != 0
    for fragment in expect:
        assert fragment in result.stderr, result.stderr
    assert not out.exists(), "nothing may be written for a bad input"


@pytest.mark.parametrize("word, expect", [
    ("alpha", "expected key=value"),
    ("=3", "expected key=value"),
    ("beta=two", "not a number"),
    ("nosuch=1", "unknown key 'nosuch'"),
])
def test_bad_command_line_words(tmp_path, word, expect):
    param = write(tmp_path, GOOD)
    result = run([param, word, f"outdir={tmp_path / 'out'}"], tmp_path)
    assert result.returncode != 0
    assert "command line argument" in result.stderr
    assert expect in result.stderr


@pytest.mark.parametrize("words, expect", [
    (["x0=0.5"], ["'x0'", "outside the domain", "xmin < x0 < xmax"]),
    (["x0=-2"], ["'x0'", "outside the domain"]),
    (["l1xmin=0.7"], ["'l1xmin'", "L1 window", "outside the domain"]),
    (["l1xmax=-0.6"], ["'l1xmax'", "L1 window", "outside the domain"]),
    (["l1xmin=0.2", "l1xmax=0.1"], ["'l1xmax'", "greater than l1xmin"]),
    (["boundary=periodic"], ["'boundary'", "fixed|moving|wall"]),
])
def test_bad_diaphragm_window_and_boundary_are_refused(tmp_path, words, expect):
    """The Riemann problem's diaphragm and the L1 window must lie in the
    domain (runs/sod.in: [-0.5, 0.5]), and its boundary be one of the
    kinds; nothing is written."""
    out = tmp_path / "out"
    result = run([ROOT / "runs" / "sod.in", *words, f"outdir={out}"], tmp_path)
    assert result.returncode == 2, result.stderr
    for fragment in expect:
        assert fragment in result.stderr, result.stderr
    assert not out.exists(), "nothing may be written for a bad input"


@pytest.mark.parametrize("problem", ["noh", "sedov", "blastwave"])
def test_problems_of_adiabatic_gas_refuse_isothermal(tmp_path, problem):
    """Noh, Sedov and the blast waves carry internal energy: the problem
    table marks them adiabatic only, and eos = isothermal is refused with
    the problem's name and the line that chose it."""
    out = tmp_path / "out"
    result = run([ROOT / "runs" / f"{problem}.in", "eos=isothermal",
                  f"outdir={out}"], tmp_path)
    assert result.returncode == 2, result.stderr
    for fragment in ["'eos'", f"problem {problem} (", f"runs/{problem}.in:",
                     "needs eos = adiabatic"]:
        assert fragment in result.stderr, result.stderr
    assert not out.exists(), "nothing may be written for a bad input"


def test_missing_file(tmp_path):
    result = run([tmp_path / "nope.in"], tmp_path)
    assert result.returncode != 0
    assert "nope.in" in result.stderr and "cannot open" in result.stderr


def test_binary_junk_and_long_lines(tmp_path):
    junk = write(tmp_path, b"nx = 10\n\x7fELF\x02\x01\x00\x00\n", "junk.in")
    result = run([junk], tmp_path)
    assert result.returncode != 0 and "junk.in:2" in result.stderr
    assert "non-text byte" in result.stderr
    long = write(tmp_path, "# " + "x" * 5000 + "\n", "long.in")
    result = run([long], tmp_path)
    assert result.returncode != 0 and "long.in:1" in result.stderr
    assert "longer than" in result.stderr


def test_unwritable_outdir(tmp_path):
    param = write(tmp_path, GOOD)
    blocker = tmp_path / "afile"
    blocker.write_text("not a folder")
    result = run([param, f"outdir={blocker}/sub"], tmp_path)
    assert result.returncode != 0
    assert "'outdir'" in result.stderr and "command line argument" in result.stderr


def test_default_outdir_follows_the_file_name(tmp_path):
    (tmp_path / "runs").mkdir()
    write(tmp_path / "runs", GOOD, "tiny.in")
    result = run(["runs/tiny.in"], tmp_path)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "runs" / "tiny" / "snap_00000.h5").exists()
    used = (tmp_path / "runs" / "tiny" / "params.used").read_text()
    assert "nmax       = 200" in used and "runs/tiny.in:3" in used


def test_banner_and_help(tmp_path):
    param = write(tmp_path, GOOD)
    result = run([param, f"outdir={tmp_path / 'o'}"], tmp_path)
    assert result.returncode == 0
    assert "OpenMP threads:" in result.stdout and "sph1d" in result.stdout
    assert "nmax       = 200" in result.stdout
    help_text = run(["--help"], tmp_path).stdout
    for key in ["problem", "nmax", "hfac", "varh", "nh_iter", "alpha",
                "dxright", "outdir", "output"]:
        assert f"  {key}" in help_text


def test_existing_output_needs_overwrite(tmp_path):
    param = write(tmp_path, GOOD)
    out = tmp_path / "o"
    assert run([param, f"outdir={out}"], tmp_path).returncode == 0
    again = run([param, f"outdir={out}"], tmp_path)
    assert again.returncode != 0 and "overwrite=1" in again.stderr
    assert run([param, f"outdir={out}", "overwrite=1"], tmp_path).returncode == 0


@pytest.mark.parametrize("kernel, hfac", [("cubic", "1.2"), ("quintic", "1"),
                                          ("wendlandc2", "1.5"), ("wendlandc4", "1.8")])
def test_each_kernel_has_its_own_default_hfac(tmp_path, kernel, hfac):
    param = write(tmp_path, GOOD)
    out = tmp_path / "o"
    result = run([param, f"kernel={kernel}", f"outdir={out}"], tmp_path)
    assert result.returncode == 0, result.stderr
    used = (out / "params.used").read_text()
    assert f"hfac       = {hfac} " in used and f"default of kernel {kernel}" in used


def test_nmax_auto_sizes_the_arrays(tmp_path):
    """nmax = auto (or 0) takes what the set-up makes: a finer Sod tube needs
    no second parameter worked out by hand; a restart of such a run sizes
    itself from the snapshot."""
    out = tmp_path / "fine"
    done = run([ROOT / "runs" / "sod.in", "dxleft=2e-4", "nmax=auto", "tmax=0.02",
                "dtout=0.01", f"outdir={out}"], tmp_path)
    assert done.returncode == 0, done.stderr
    assert "n = 2812 particles (nmax = 2812, auto)" in done.stdout
    again = run(["--restart", out / "snap_00001.h5"], tmp_path)
    assert again.returncode == 0, again.stderr
    wave = run([ROOT / "runs" / "wave.in", "nx=500", "nmax=0", "tmax=0.01",
                f"outdir={tmp_path / 'wave'}"], tmp_path)
    assert wave.returncode == 0 and "auto)" in wave.stdout, wave.stderr


@pytest.mark.parametrize("value, expect", [
    ("-1", "out of range"), ("lots", "not a number"), ("10", "too small"),
])
def test_bad_nmax_is_still_refused(tmp_path, value, expect):
    out = tmp_path / "out"
    done = run([ROOT / "runs" / "sod.in", f"nmax={value}", f"outdir={out}"], tmp_path)
    assert done.returncode in (1, 2), done.stderr  # 2: the parser; 1: the set-up
    assert "key 'nmax'" in done.stderr and expect in done.stderr
    assert not out.exists()
