"""What the report's LaTeX reads, written from the run outputs.

The prose of the report is in LaTeX (scripts/report/tex/*.tex). It takes
every number from here, through three kinds of generated file in the
output folder:

- ``numbers.tex``: ``\\setval{key}{value}`` lines, read by ``\\val{key}``;
- ``tables/NAME.tex``: a whole ``tabular``, read by ``\\gentable{NAME}``;
- ``listings/NAME.txt``: verbatim text, read by ``\\listing{NAME}``.

A value, table or listing that is not written (its input was missing or
could not be read) shows in the PDF as a box saying ``missing``, and the
first page lists the inputs that were missing.
"""

from __future__ import annotations

import functools
import json
import math
import re
import sys
import traceback
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from sph1d import snapshots

ROOT = Path(__file__).resolve().parents[2]
RUNS = ROOT / "runs"
VERBATIM_WIDTH = 118  # characters per line of \scriptsize verbatim text
L1 = snapshots.L1_FIELDS  # rho, v, P: the quantities of the L1 errors, and their headers
L1_HEAD = [r"L1$(\rho)$", "L1$(v)$", "L1$(P)$"]

_TEX_SPECIAL = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&",
    "#": r"\#", "^": r"\^{}", "_": r"\_", "%": r"\%",
    "~": r"\~{}", "<": r"$<$", ">": r"$>$",
}
_ASCII = {"α": "alpha", "β": "beta", "γ": "gamma", "ρ": "rho", "±": "+-",
          "—": "--", "–": "-", "−": "-", "×": "x", "µ": "u", "…": "...",
          "’": "'", "‘": "'", "“": '"', "”": '"', "\t": "    "}


# ---- formatting: each returns LaTeX ----

def to_ascii(text: str) -> str:
    """Plain ASCII for pdflatex: known symbols spelled out, others '?'."""
    return "".join(_ASCII.get(ch, ch if ch.isascii() and (ch.isprintable() or ch == "\n") else "?")
                   for ch in text)


def esc(text: Any) -> str:
    """Text from a file or a name, made safe for LaTeX."""
    return "".join(_TEX_SPECIAL.get(ch, ch) for ch in to_ascii(str(text)))


def tt(text: Any) -> str:
    """Typewriter text (a file or run name), breakable after / and _."""
    body = esc(text).replace("/", "/\\allowbreak{}").replace("\\_", "\\_\\allowbreak{}")
    return r"\texttt{" + body + "}"


def finite(x: Any) -> bool:
    try:
        return x is not None and math.isfinite(float(x))
    except (TypeError, ValueError):
        return False


def sci(x: Any, sig: int = 3, always: bool = False) -> str:
    """A number for math mode: fixed point for moderate sizes (unless
    `always`), else a \\times 10^{e}, with `sig` significant digits."""
    if not finite(x):
        return r"\text{n/a}"
    x = float(x)
    if x == 0.0:
        return "0"
    mant, exp = f"{x:.{sig - 1}e}".split("e")
    e = int(exp)
    if -3 <= e < 4 and not always:
        return f"{x:.{max(sig - 1 - e, 0)}f}"
    return rf"{mant}\times10^{{{e}}}"


def fix(x: Any, decimals: int) -> str:
    return f"{float(x):.{decimals}f}" if finite(x) else r"\text{n/a}"


def plain(x: Any) -> str:
    """A parameter as printf's %g writes it."""
    return f"{x:g}"


def m(s: str) -> str:
    """Inline math."""
    return f"${s}$"


def pct(x: Any, decimals: int = 3) -> str:
    """A fraction as per cent, with its own $...$."""
    return f"${100.0 * float(x):.{decimals}f}\\,\\%$" if finite(x) else "n/a"


def pm(x: Any, s: Any, decimals: int = 7, sig: int = 2) -> str:
    """value +- sigma in math mode (without $)."""
    return f"{fix(x, decimals)} \\pm {sci(s, sig)}"


def fold(lines: Iterable[str], width: int = VERBATIM_WIDTH) -> list[str]:
    """Lines longer than `width` folded between words; the continuation
    lines start with '  > '."""
    out: list[str] = []
    for line in lines:
        line = to_ascii(line.rstrip("\n"))
        if len(line) <= width:
            out.append(line)
            continue
        cur = ""
        for chunk in re.findall(r"\s*\S+", line) or [line]:
            if cur and len(cur) + len(chunk) > width:
                out.append(cur)
                cur = "  >" + chunk
            else:
                cur += chunk
        out.append(cur)
    return out


def tabular(header: list[str] | None, rows: list[list[str]], align: str | None = None) -> str:
    """A booktabs tabular (no header row if `header` is None); the cells
    are LaTeX already."""
    align = align or ("l" + "r" * (len(header or rows[0]) - 1))
    end = r" \tabularnewline"
    lines = [f"\\begin{{tabular}}{{{align}}}", r"\toprule"]
    if header:
        lines += [" & ".join(header) + end, r"\midrule"]
    lines += [" & ".join(r) + end for r in rows]
    return "\n".join(lines + [r"\bottomrule", r"\end{tabular}", ""])


# ---- the inputs: every read goes through here ----

class Missing(Exception):
    """A required input file does not exist."""

    def __init__(self, path: str):
        super().__init__(path)
        self.path = path


class Inputs:
    """Readers of the run outputs, each file read once; a missing file raises Missing."""

    def path(self, relpath: str) -> Path:
        if not (ROOT / relpath).exists():
            raise Missing(relpath)
        return ROOT / relpath

    @functools.lru_cache(maxsize=None)
    def json(self, relpath: str) -> Any:
        return json.loads(self.path(relpath).read_text())

    def text_lines(self, relpath: str) -> list[str]:
        return self.path(relpath).read_text(errors="replace").splitlines()

    def snapshots(self, run: str) -> list[Path]:
        try:
            return snapshots.list_snapshots(RUNS / run)
        except FileNotFoundError:
            raise Missing(f"runs/{run}/snap_*.h5") from None

    def snap(self, run: str, index: int = 0) -> snapshots.Snapshot:
        """Snapshot `index` of a run's sorted list (0 = first, -1 = last)."""
        return self._load(self.snapshots(run)[index])

    @functools.lru_cache(maxsize=None)
    def _load(self, path: Path) -> snapshots.Snapshot:
        return snapshots.load_snapshot(path)

    @functools.lru_cache(maxsize=None)
    def ev(self, run: str) -> dict[str, np.ndarray]:
        self.path(f"runs/{run}/ev.txt")
        return snapshots.load_ev(RUNS / run)

    def run_json(self, run: str) -> dict[str, Any]:
        return self.json(f"runs/{run}/run.json")

    def run_names(self) -> list[str]:
        """The runs that wrote a run.json, sorted."""
        return sorted(f.parent.name for f in RUNS.glob("*/run.json"))


# ---- the outputs ----

class Emit:
    """Collects the values, tables and listings, and the inputs that were
    missing; `write` puts them in the output folder."""

    def __init__(self, out: Path) -> None:
        self.out = out
        self.inp = Inputs()
        self.values: dict[str, str] = {}
        self.tables: dict[str, str] = {}
        self.listings: dict[str, list[str]] = {}
        self.missing: list[str] = []
        self.errors: list[str] = []

    def val(self, key: str, value: Any) -> None:
        """\\val{key} in the LaTeX; `value` is LaTeX already (numbers via
        sci, fix, pct...)."""
        if not re.fullmatch(r"[A-Za-z0-9.:-]+", key):
            raise ValueError(f"value key {key!r}: letters, digits, '.', ':' and '-' only")
        self.values[key] = str(value)

    def put(self, prefix: str, **values: Any) -> None:
        """\\val{prefix.name} for each keyword; a bool is written yes/no."""
        for name, v in values.items():
            self.val(f"{prefix}.{name}", ("yes" if v else "no") if isinstance(v, (bool, np.bool_)) else v)

    def table(self, name: str, header: list[str] | None, rows: list[list[str]],
              align: str | None = None) -> None:
        """\\gentable{name} in the LaTeX."""
        if not rows:
            raise ValueError(f"table {name}: no rows")
        self.tables[name] = tabular(header, rows, align)

    def listing(self, name: str, lines: Iterable[str]) -> None:
        """\\listing{name} in the LaTeX: verbatim, folded to the page."""
        self.listings[name] = fold(lines)

    def guard(self, part: Callable[["Emit"], None]) -> None:
        """Run one collector; a missing input or an error is recorded, and
        what it did not write shows as missing in the PDF."""
        try:
            part(self)
        except Missing as exc:
            if exc.path not in self.missing:
                self.missing.append(exc.path)
        except Exception as exc:  # noqa: BLE001 - any failure is shown
            self.errors.append(f"{getattr(part, '__qualname__', 'part')}: {type(exc).__name__}: {exc}")
            traceback.print_exc(file=sys.stderr)

    def write(self) -> None:
        for sub in ("tables", "listings"):
            (self.out / sub).mkdir(parents=True, exist_ok=True)
            for old in (self.out / sub).iterdir():
                old.unlink()
        for name, tex in self.tables.items():
            (self.out / "tables" / f"{name}.tex").write_text(tex)
        for name, lines in self.listings.items():
            (self.out / "listings" / f"{name}.txt").write_text("\n".join(lines) + "\n")
        numbers = [f"\\def\\projectroot{{{ROOT}/}}"]
        numbers += [f"\\setval{{{k}}}{{{v}}}" for k, v in sorted(self.values.items())]
        (self.out / "numbers.tex").write_text("\n".join(numbers) + "\n")
        items = [f"\\item missing: {tt(p)}" for p in self.missing]
        items += [f"\\item could not read: {esc(e)}" for e in self.errors]
        status = ("\\incomplete{\n" + "\n".join(items) + "\n}\n") if items else \
            "\\noindent All inputs of the report were present.\n"
        (self.out / "status.tex").write_text(status)
