"""Numbers of "Toro's tests 1-5" (tex/toro.tex), from the runs of make toro."""

from __future__ import annotations

from sph1d import energy_change

from emit import L1, L1_HEAD, Emit, m, plain, sci

TESTS = (1, 2, 3, 4, 5)
SCHEMES = (("", "spec"), ("_best", r"\texttt{best.in}"))


def results(e: Emit) -> None:
    """Per test and scheme: the L1 errors in the window (both forms), the
    energy error with the boundary's work, the boundary's work, the steps."""
    rows = []
    for t in TESTS:
        for suffix, scheme in SCHEMES:
            run = f"toro{t}{suffix}"
            snap, ev = e.inp.snap(run, -1), e.inp.ev(run)
            e0 = ev["etot"][0]
            rows.append([str(t), scheme] + [m(sci(snap.L1[q], 3)) for q in L1]
                        + [m(sci(snap.L1vol["rho"], 3)), m(sci(energy_change(ev), 1)),
                           m(sci(ev["ebound"][-1] / e0, 2)), str(e.inp.run_json(run)["steps"])])
    e.table("toro", ["test", "scheme"] + L1_HEAD
            + [r"L1vol$(\rho)$", r"$|\Delta E|/E_0$", r"$E_{\rm bound}/E_0$", "steps"], rows)
    first = e.inp.snap("toro1", -1)
    e.put("toro", lo=plain(first.attrs["L1_xmin"]), hi=plain(first.attrs["L1_xmax"]),
          dx=plain(first.params["dxleft"]), nbound=str(first.params["nbound"]))


PARTS = [results]
