"""Numbers of "The modern mode" (tex/modern.tex), all from runs/modern/summary.json."""

from __future__ import annotations

from emit import L1, L1_HEAD, Emit, esc, fix, m, pct, plain, sci, tt

SUMMARY = "runs/modern/summary.json"


def options(opts: dict[str, object]) -> str:
    """Run options as a list of `key = value`."""
    return ", ".join(f"\\texttt{{{esc(k)} = {esc(v)}}}" for k, v in opts.items())


def l1(r: dict[str, float], sig: int = 3) -> list[str]:
    """The cells L1(rho), L1(v), L1(P) of a result."""
    return [m(sci(r[q], sig)) for q in L1]


def wave(e: Emit) -> None:
    """The wave period error against N, spec scheme and gradh = 1."""
    w = e.inp.json(SUMMARY)["wave"]
    e.table("mwave", ["$N$", "spec (7)", "gradh = 1"],
            [[str(n), pct(a, 4), pct(b, 4)]
             for n, a, b in zip(w["n"], w["spec_rel_error"], w["gradh_rel_error"])])
    e.put("mwave", nhundred=pct(w["gradh_n100_rel_error"], 3), nfirst=str(w["n"][0]),
          nlast=str(w["n"][-1]), orders=", ".join(fix(x, 2) for x in w["gradh_orders"]["pairwise"]),
          kernel=esc(w["best"]["kernel"]), besthfac=fix(w["best"]["hfac"], 2),
          besterr=pct(w["best"]["rel_error"], 4))


def sod(e: Emit) -> None:
    """Sod with the modern options against the spec scheme, and the scan."""
    s = e.inp.json(SUMMARY)["sod"]
    e.table("msod", ["dxleft", r"spec $\rho$", "spec $v$", "spec $P$", r"modern $\rho$", "modern $v$",
                     "modern $P$"],
            [[m(sci(dx, 3))] + l1(a) + l1(b) for dx, a, b in zip(s["dxleft"], s["spec"], s["modern"])]
            + [[rf"\raggedright {esc(name)} (quoted)", "", "", ""] + [m(sci(x, 3)) for x in ref]
               for name, ref in s["reference"].items()], align="p{14em}" + "r" * 6)
    e.table("mscan", [r"$h_{\rm fac}$", r"$\alpha$", r"$\alpha_u$"] + L1_HEAD,
            [[m(fix(r[k], 2)) for k in ("hfac", "alpha", "alphau")] + l1(r) for r in s["scan"]])
    e.put("msod", options=options(s["options"]), belowswift=s["below_swift_default"],
          time=plain(s["spec"][0]["time"]),
          ratios=", ".join(fix(r, 2) for r in s["modern_v_ratio_per_doubling"]),
          driftmodern=sci(s["energy_drift_modern"], 2), driftspec=sci(s["energy_drift_spec"], 2),
          bias="; ".join(f"$h_{{\\rm fac}} = {fix(b['hfac'], 2)}$: ${sci(b['bias'], 3)}$ "
                       f"({pct(b['fraction_of_L1'], 0)})" for b in s["lattice_bias"]))


def switch_kernels(e: Emit) -> None:
    """The isothermal shock, the viscosity switches and the kernels."""
    summ = e.inp.json(SUMMARY)
    iso, a = summ["isoshock"], summ["avswitch"]
    e.put("mswitch", isomodern=sci(iso["modern"]["rho"], 3), isospec=sci(iso["spec"]["rho"], 3),
          isoref=sci(iso["reference_rho"], 3), fixed=fix(a["wave_decay_rate_fixed"], 4),
          mm97=fix(a["wave_decay_rate_mm97"], 4), ratio=fix(a["wave_decay_ratio"], 3),
          cd10=fix(a["wave_decay_rate_cd10"], 4), sod=", ".join(l1(a["sod_mm97"])),
          alphamax=", ".join(f"{tt(k)} ${v:.3f}$" for k, v in a["sod_alpha_max"].items()))
    e.table("mkernels", ["kernel", r"$h_{\rm fac}$", r"$\rho/\rho_0 - 1$", "period error"],
            [[esc(r["kernel"]), m(fix(r["hfac"], 2)), m(sci(r["lattice_bias"], 3)),
              pct(r["gradh_wave_rel_error"], 4)] for r in summ["kernels"]["rows"]])


def vsig(e: Emit) -> None:
    """The signal-velocity viscosity: the chosen set against the peers and on Toro's tests."""
    v = e.inp.json(SUMMARY)["vsig"]
    ch, iso, wv = v["chosen"], v["isoshock"], v["viscous_wave"]
    e.table("vsigpeers", ["code", "settings"] + L1_HEAD,
            [[esc(p["code"]), esc(p["settings"])] + l1(p["L1"], 4) for p in v["peers"]]
            + [["sph1d", esc("runs/best.in (this run)")] + l1(v["sod"], 4)], align="llrrr")
    e.table("vsigtoro", ["test", r"$\rho$", "$v$", "$P$", r"$\rho$ ($\beta = 2$)", r"$v$ ($\beta = 2$)",
                         r"$P$ ($\beta = 2$)"],
            [[m(str(r["test"]))] + [m(fix(r[k][q], 3)) for k in ("best_over_modern", "beta2_over_modern")
                                    for q in L1] for r in v["toro"]])
    e.put("vsig", chosen=options(ch), n=str(v["sod"]["n"]), time=plain(v["sod"]["time"]),
          below=v["below_peers"], order=fix(v["convergence"]["order_v_1x_to_8x"], 2),
          drift=sci(v["energy_drift"], 2), avswitch=esc(ch["avswitch"]), alpha=esc(ch["alpha"]),
          alphamin=esc(ch["alphamin"]), beta=esc(ch["beta"]), window=", ".join(plain(w) for w in v["toro_window"]),
          isobest=sci(iso["best"]["rho"], 3), isomodern=sci(iso["modern"]["rho"], 3),
          gammabest=fix(wv["best"]["decay_rate"], 4), gammamodern=fix(wv["modern"]["decay_rate"], 4),
          errbest=pct(wv["best"]["rel_error"], 4), errmodern=pct(wv["modern"]["rel_error"], 4))


PARTS = [wave, sod, switch_kernels, vsig]
