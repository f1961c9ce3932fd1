"""What the plotting scripts share: saving a figure, and the end of their main().

Nothing here imports matplotlib (``save_figure`` takes a figure the caller
made); ``import sph1d`` does not import this module.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path
from typing import Any, Callable

__all__ = ["FIGURE_FORMATS", "CLI_ERRORS", "save_figure", "run_and_report", "runs_arguments",
           "run_labels"]

FIGURE_FORMATS = (("png", 150), ("pdf", None))
CLI_ERRORS = (OSError, KeyError, ValueError, RuntimeError, subprocess.SubprocessError)


def save_figure(fig: Any, path_without_suffix: str | Path) -> list[Path]:
    """Save ``fig`` as PNG (dpi 150) and PDF; create the folder. Return paths."""
    base = Path(path_without_suffix)
    if base.suffix.lower() in {".png", ".pdf"}:
        base = base.with_suffix("")
    base.parent.mkdir(parents=True, exist_ok=True)
    written = []
    for ext, dpi in FIGURE_FORMATS:
        out = base.parent / f"{base.name}.{ext}"
        fig.savefig(out, dpi=dpi, bbox_inches="tight")
        written.append(out)
    return written


def run_and_report(script: str, make: Callable[[], list[Path]]) -> int:
    """The end of a plotting script's main(): run make(), print the files it
    wrote, or one error line naming the script; return the exit status."""
    try:
        written = make()
    except CLI_ERRORS as exc:
        message = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"{script}: error: {message}", file=sys.stderr)
        return 1
    for path in written:
        print(f"wrote {path}")
    return 0


def runs_arguments(description: str, default_name: str) -> argparse.ArgumentParser:
    """The command line of a figure of several runs: --runs OUTDIR ...,
    --labels (one per run), --figdir and --name (default `default_name`)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--runs", nargs="+", type=Path, required=True, metavar="OUTDIR")
    parser.add_argument("--labels", nargs="+", default=None,
                        help="legend names, one per run (default: folder names)")
    parser.add_argument("--figdir", type=Path, required=True)
    parser.add_argument("--name", default=default_name, help=f"file name (default {default_name})")
    return parser


def run_labels(args: argparse.Namespace) -> list[str]:
    """The legend names of runs_arguments' runs: --labels, or the folders' names."""
    return args.labels or [Path(d).resolve().name for d in args.runs]
