"""The standing wave's period from the kinetic energy in ev.txt.

KE(t) = A exp(-Gamma t) cos^2(omega t + phi) + C is fitted to the whole
series; omega is the wave's angular frequency, so the wave period is
2 pi / omega and KE itself repeats every pi / omega (half a wave period).
An independent estimate comes from the times of the KE minima. The result
is compared with the expected period (xmax - xmin) / cs read from
snap_00000.h5.

:func:`period` returns what ``scripts/ke_period.py OUTDIR`` writes to
OUTDIR/period.json; :func:`analyse` the full result it is made from.
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import OptimizeWarning, curve_fit

from .snapshots import EV_NAME, Snapshot, ev_column, list_snapshots, load_ev, load_snapshot

__all__ = [
    "TIME_COLUMN", "KE_COLUMN", "JSON_NAME", "AGREE_NSIGMA", "PARAM_NAMES",
    "ke_model", "ke_jacobian", "ke_envelope", "seed_ke_frequency", "seed_parameters",
    "find_ke_minima", "minima_period", "fit_ke_period", "expected_period", "analyse",
    "json_safe", "write_json", "report", "to_json_record", "json_record", "period",
    "mode_amplitude", "fit_amplitude",
]

TIME_COLUMN = "t"
KE_COLUMN = "ekin"
JSON_NAME = "period.json"
AGREE_NSIGMA = 3.0
FFT_MAX_SAMPLES = 1 << 16  # resampling size for the FFT seed
SEED_MIN_SAMPLES = 4096  # resampling size for the grid seed ...
SEED_PER_CYCLE = 32  # ... or this many per KE cycle if that is more
MIN_WINDOW = 0.25  # search window for each minimum, in KE periods
REFINE_WINDOW = 0.125  # half width of the parabola fit, in KE periods
PARAM_NAMES = ("amplitude", "decay_rate", "omega", "phase", "offset")


def ke_model(
    t: np.ndarray, amp: float, gamma: float, omega: float, phase: float, offset: float
) -> np.ndarray:
    """A exp(-Gamma t) cos^2(omega t + phi) + C."""
    return amp * np.exp(-gamma * t) * np.cos(omega * t + phase) ** 2 + offset


def ke_jacobian(
    t: np.ndarray, amp: float, gamma: float, omega: float, phase: float, offset: float
) -> np.ndarray:
    """Analytic derivatives of ke_model with respect to its five parameters."""
    env = np.exp(-gamma * t)
    arg = omega * t + phase
    cos2 = env * np.cos(arg) ** 2
    sin2 = amp * env * np.sin(2.0 * arg)
    return np.column_stack([cos2, -t * amp * cos2, -t * sin2, -sin2, np.ones_like(t)])


def ke_envelope(t: np.ndarray, fit: dict[str, Any]) -> np.ndarray:
    """Upper envelope A exp(-Gamma t) + C of a fit from fit_ke_period."""
    return fit["amplitude"] * np.exp(-fit["decay_rate"] * t) + fit["offset"]


def _check_series(t: np.ndarray, ke: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(t, dtype=float)
    ke = np.asarray(ke, dtype=float)
    if t.ndim != 1 or t.shape != ke.shape:
        raise ValueError(f"t and ke must be 1D of equal length ({t.shape}, {ke.shape})")
    if t.size < 8:
        raise ValueError(f"need at least 8 samples to fit KE, got {t.size}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(ke))):
        raise ValueError("t or ke contains NaN/inf")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    if np.ptp(ke) == 0:
        raise ValueError("KE is constant: no oscillation to fit")
    return t, ke


def _uniform(t: np.ndarray, y: np.ndarray, nmax: int) -> tuple[np.ndarray, np.ndarray]:
    """Resample onto at most nmax evenly spaced times."""
    tu = np.linspace(t[0], t[-1], min(t.size, nmax))
    return tu, np.interp(tu, t, y)


def seed_ke_frequency(t: np.ndarray, ke: np.ndarray) -> float:
    """Frequency (cycles per unit time) of the KE oscillation, from an FFT.

    The series is resampled evenly, detrended with a quadratic, Hann
    windowed and zero padded; the peak above one cycle per record is
    refined with a parabola through the three highest bins.
    """
    tu, y = _uniform(t, ke, FFT_MAX_SAMPLES)
    s = (tu - tu[0]) / (tu[-1] - tu[0])
    y = y - np.polyval(np.polyfit(s, y, 2), s)
    y = y * np.hanning(y.size)
    npad = 8 * (1 << int(np.ceil(np.log2(y.size))))
    spec = np.abs(np.fft.rfft(y, npad))
    freq = np.fft.rfftfreq(npad, tu[1] - tu[0])
    allowed = freq >= 1.0 / (tu[-1] - tu[0])
    if not np.any(allowed[1:-1]):
        raise ValueError("KE record too short to contain one oscillation")
    k = int(np.argmax(np.where(allowed, spec, -np.inf)[1:-1])) + 1
    lo, mid, hi = spec[k - 1], spec[k], spec[k + 1]
    denom = lo - 2.0 * mid + hi
    shift = 0.5 * (lo - hi) / denom if denom != 0 else 0.0
    return float((k + shift) * (freq[1] - freq[0]))


def _linear_seed(
    t: np.ndarray, y: np.ndarray, omega: float, gamma: float
) -> tuple[float, list[float]]:
    """Best linear fit for fixed omega, Gamma: residual and [A, G, w, phi, C]."""
    env = np.exp(-gamma * t)
    basis = np.column_stack(
        [np.ones_like(t), env, env * np.cos(2 * omega * t), env * np.sin(2 * omega * t)]
    )
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    resid = float(np.sum((basis @ coef - y) ** 2))
    amp = 2.0 * math.hypot(coef[2], coef[3])
    phase = 0.5 * math.atan2(-coef[3], coef[2])
    offset = float(coef[0] + (coef[1] - 0.5 * amp) * np.mean(env))
    return resid, [amp, gamma, omega, phase, offset]


def seed_parameters(t: np.ndarray, y: np.ndarray, omega0: float) -> list[float]:
    """Starting point for the fit: linear fits on grids in Gamma and omega.

    Gamma is scanned at omega0, then omega (+-5%) at the best Gamma, then
    Gamma again; each grid point is a linear least-squares problem.
    """
    span = t[-1] - t[0]
    cycles = omega0 * span / math.pi
    tu, yu = _uniform(t, y, max(SEED_MIN_SAMPLES, int(SEED_PER_CYCLE * cycles)))
    gammas = np.linspace(-1.0, 8.0, 37) / span
    omegas = omega0 * (1.0 + np.linspace(-0.05, 0.05, 21))

    def best(pairs) -> list[float]:
        return min((_linear_seed(tu, yu, float(w), float(g)) for w, g in pairs),
                   key=lambda trial: trial[0])[1]

    p = best((omega0, g) for g in gammas)
    p = best((w, p[1]) for w in omegas)
    return best((p[2], g) for g in gammas)


def _curve_fit(t: np.ndarray, y: np.ndarray, p0: list[float]) -> tuple[np.ndarray, np.ndarray]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", OptimizeWarning)
        try:
            popt, pcov = curve_fit(
                ke_model, t, y, p0=p0, jac=ke_jacobian,
                xtol=1e-14, ftol=1e-14, gtol=1e-14, maxfev=20000,
            )
        except RuntimeError as exc:
            raise RuntimeError(f"KE fit did not converge: {exc}") from exc
    return popt, pcov


def _normalise(
    t: np.ndarray, y: np.ndarray, popt: np.ndarray, pcov: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Make A > 0, omega > 0 and phi in [0, pi); refit so pcov matches."""
    amp, gamma, omega, phase, offset = popt
    if omega < 0:
        omega, phase = -omega, -phase
    if amp < 0:  # -|A| cos^2(x) + C == |A| cos^2(x + pi/2) + C - |A|
        amp, phase, offset = -amp, phase + 0.5 * math.pi, offset + amp
    phase = float(phase) % math.pi
    fixed = [amp, gamma, omega, phase, offset]
    if np.allclose(fixed, popt):
        return popt, pcov
    return _curve_fit(t, y, fixed)


def find_ke_minima(
    t: np.ndarray, ke: np.ndarray, ke_period: float
) -> tuple[np.ndarray, np.ndarray]:
    """Times of the KE minima and their 1 sigma, from local parabola fits.

    Minima are searched in windows of MIN_WINDOW KE periods stepped by the
    seed period ke_period; those too close to either end of the record to
    be refined symmetrically are dropped.
    """
    t, ke = _check_series(t, ke)
    times: list[float] = []
    sigmas: list[float] = []
    centre = t[0] + 0.5 * ke_period
    search = 0.5 * ke_period  # first window covers a whole KE period
    while centre - search <= t[-1]:
        sel = _within(t, centre, search)
        if sel.size == 0:
            break
        i = int(sel[np.argmin(ke[sel])])
        found = None
        if sel.size >= 3 and i not in (sel[0], sel[-1]):  # not on a window edge
            found = _refine_minimum(t, ke, float(t[i]), REFINE_WINDOW * ke_period)
        if found is not None:
            times.append(found[0])
            sigmas.append(found[1])
        centre = (found[0] if found is not None else t[i]) + ke_period
        search = MIN_WINDOW * ke_period
    return np.array(times), np.array(sigmas)


def _within(t: np.ndarray, centre: float, half: float) -> np.ndarray:
    """Indices of the (sorted) times within +-half of centre."""
    lo = int(np.searchsorted(t, centre - half, side="left"))
    hi = int(np.searchsorted(t, centre + half, side="right"))
    return np.arange(lo, hi)


def _parabola_vertex(tau: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """Weighted parabola fit: (curvature, vertex offset, vertex 1 sigma).

    Biweight weights fade samples out at the window edge, so the discrete
    window stays symmetric about its centre and the quartic part of the
    minimum causes no bias. The vertex sigma uses the sandwich covariance
    with the noise level estimated from the weighted residuals (NaN when
    only 3 samples are available).
    """
    half = float(np.max(np.abs(tau)))
    w = np.clip(1.0 - (tau / half) ** 2, 0.0, None) ** 2 if tau.size > 3 else np.ones_like(tau)
    basis = np.column_stack([np.ones_like(tau), tau, tau**2])
    bread = np.linalg.pinv(basis.T @ (w[:, None] * basis))
    c0, c1, c2 = bread @ (basis.T @ (w * y))
    if c2 <= 0:
        return float(c2), math.nan, math.nan
    n_eff = w.sum() ** 2 / np.sum(w**2)
    if n_eff <= 3.5:
        return float(c2), float(-0.5 * c1 / c2), math.nan
    resid = y - basis @ np.array([c0, c1, c2])
    noise_var = np.sum(w * resid**2) / w.sum() * n_eff / (n_eff - 3.0)
    cov = bread @ (basis.T @ ((w**2)[:, None] * basis)) @ bread * noise_var
    step = -0.5 * c1 / c2
    grad = np.array([0.0, -0.5 / c2, 0.5 * c1 / c2**2])
    return float(c2), float(step), float(math.sqrt(max(grad @ cov @ grad, 0.0)))


def _refine_minimum(
    t: np.ndarray, ke: np.ndarray, tc: float, half: float
) -> tuple[float, float] | None:
    """Vertex (and its sigma) of a parabola through samples within +-half of tc.

    The window is re-centred on the vertex a few times; None if the window
    leaves the record, the curvature is not positive or the vertex runs off.
    """
    sigma = math.nan
    for _ in range(4):
        if tc - half < t[0] or tc + half > t[-1]:
            return None
        sel = _within(t, tc, half)
        if sel.size < 3:  # sparse sampling: the 3 samples nearest tc
            j = int(np.clip(np.searchsorted(t, tc), 1, t.size - 2))
            sel = np.arange(j - 1, j + 2)
        curvature, step, sigma = _parabola_vertex(t[sel] - tc, ke[sel])
        if not (curvature > 0 and abs(step) <= half):
            return None
        tc += step
    return float(tc), sigma


def minima_period(
    t_min: np.ndarray, sigma_min: np.ndarray, ke_period: float
) -> tuple[float, float]:
    """Wave period = 2 x mean spacing of successive KE minima, and its 1 sigma.

    The mean spacing is the slope of a straight line through (minimum
    number, minimum time), weighted by the timing errors sigma_min; minimum
    numbers come from the seed KE period, so a dropped minimum does no harm.
    Unlike std(spacings)/sqrt(n), the slope error accounts for neighbouring
    spacings sharing a minimum. It is scaled up by sqrt(reduced chi^2) when
    the minima scatter more than their errors say. Without usable timing
    errors the fit is unweighted and the sigma comes from the scatter alone
    (NaN for fewer than 3 minima).
    """
    if t_min.size < 2:
        return math.nan, math.nan
    n = np.rint((t_min - t_min[0]) / ke_period)
    weighted = bool(np.all(np.isfinite(sigma_min)) and np.all(sigma_min > 0))
    w = 1.0 / sigma_min**2 if weighted else np.ones_like(t_min)
    n_bar = np.sum(w * n) / w.sum()
    snn = np.sum(w * (n - n_bar) ** 2)
    slope = np.sum(w * (n - n_bar) * t_min) / snn
    resid = t_min - (np.sum(w * t_min) / w.sum() + slope * (n - n_bar))
    dof = t_min.size - 2
    chi2_red = np.sum(w * resid**2) / dof if dof > 0 else math.nan
    if weighted:
        var = (1.0 / snn) * max(1.0, chi2_red if dof > 0 else 1.0)
    else:
        var = chi2_red / snn
    return float(2.0 * slope), float(2.0 * math.sqrt(var))


def fit_ke_period(
    t: np.ndarray, ke: np.ndarray, omega_guess: float | None = None
) -> dict[str, Any]:
    """Fit KE(t) = A e^(-Gamma t) cos^2(omega t + phi) + C and time its minima.

    omega_guess (wave angular frequency) overrides the FFT seed. Returns a
    dict with the fit parameters and 1 sigma errors (keys of PARAM_NAMES and
    '<name>_sigma'), 'period' = 2 pi/omega, 'period_sigma', 'ke_period',
    'minima_times', 'period_minima', 'period_minima_sigma', 'n_minima',
    'combined_sigma', 'nsigma' and 'agree_3sigma'.
    """
    t, ke = _check_series(t, ke)
    scale = float(np.max(np.abs(ke))) or 1.0
    y = ke / scale
    # KE oscillates at 2 omega: its frequency f gives omega = pi f.
    omega0 = omega_guess if omega_guess is not None else math.pi * seed_ke_frequency(t, y)
    popt, pcov = _curve_fit(t, y, seed_parameters(t, y, omega0))
    popt, pcov = _normalise(t, y, popt, pcov)
    sig = np.sqrt(np.abs(np.diag(pcov)))
    units = np.array([scale, 1.0, 1.0, 1.0, scale])
    result: dict[str, Any] = {"n_samples": int(t.size), "omega_seed": float(omega0)}
    for name, value, err, unit in zip(PARAM_NAMES, popt, sig, units):
        result[name] = float(value * unit)
        result[f"{name}_sigma"] = float(err * unit)
    omega, omega_sigma = result["omega"], result["omega_sigma"]
    result["period"] = 2.0 * math.pi / omega
    result["period_sigma"] = 2.0 * math.pi * omega_sigma / omega**2
    result["ke_period"] = math.pi / omega
    result.update(_minima_summary(t, ke, math.pi / omega0, result))
    return result


def _minima_summary(
    t: np.ndarray, ke: np.ndarray, ke_period_seed: float, fit: dict[str, Any]
) -> dict[str, Any]:
    """Minima-based period (seeded by the FFT, not the fit) and agreement test."""
    t_min, t_min_sigma = find_ke_minima(t, ke, ke_period_seed)
    period_min, sigma_min = minima_period(t_min, t_min_sigma, ke_period_seed)
    combined = math.hypot(fit["period_sigma"], sigma_min)
    diff = abs(fit["period"] - period_min)
    if not (math.isfinite(combined) and math.isfinite(diff)):
        nsigma = math.nan  # too few minima to compare
    elif combined > 0:
        nsigma = diff / combined
    else:
        nsigma = 0.0 if diff == 0 else math.inf
    return {
        "minima_times": t_min.tolist(),
        "minima_sigmas": t_min_sigma.tolist(),
        "n_minima": int(t_min.size),
        "period_minima": period_min,
        "period_minima_sigma": sigma_min,
        "combined_sigma": combined,
        "nsigma": nsigma,
        "agree_3sigma": bool(math.isfinite(nsigma) and nsigma <= AGREE_NSIGMA),
    }


def expected_period(outdir: str | Path) -> float:
    """(xmax - xmin) / cs from /params and the root attribute cs of snap_00000.h5."""
    path = Path(outdir) / "snap_00000.h5"
    snap = load_snapshot(path)
    length = float(snap.param("xmax")) - float(snap.param("xmin"))
    cs = float(snap.attr("cs"))
    if not (length > 0 and cs > 0):
        raise ValueError(f"{path}: need xmax > xmin and cs > 0 (got L = {length}, cs = {cs})")
    return length / cs


def analyse(
    outdir: str | Path, t_col: str = TIME_COLUMN, ke_col: str = KE_COLUMN
) -> dict[str, Any]:
    """Fit the KE of one run and compare with its expected period."""
    ev = load_ev(outdir)
    t, ke = ev_column(ev, t_col, outdir), ev_column(ev, ke_col, outdir)
    try:
        result = fit_ke_period(t, ke)
    except (ValueError, RuntimeError) as exc:
        kind = RuntimeError if isinstance(exc, RuntimeError) else ValueError
        raise kind(f"{Path(outdir) / EV_NAME}: {exc}") from exc
    expected = expected_period(outdir)
    result["expected"] = expected
    result["rel_error"] = (result["period"] - expected) / expected
    result["outdir"] = str(outdir)
    return result


def json_safe(value: Any) -> Any:
    """NaN/inf become null so the file is strict JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, list):
        return [json_safe(v) for v in value]
    return value


def write_json(result: dict[str, Any], path: str | Path) -> Path:
    """Write the analysis dict as indented strict JSON."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    clean = {k: json_safe(v) for k, v in result.items()}
    path.write_text(json.dumps(clean, indent=2, allow_nan=False) + "\n")
    return path


def report(result: dict[str, Any]) -> str:
    """Human-readable summary; WARNING lines for disagreement."""
    r = result
    lines = [
        f"KE period analysis of {r.get('outdir', '?')} ({r['n_samples']} samples)",
        f"  fit    : wave period = {r['period']:.9g} +/- {r['period_sigma']:.6g}"
        f"  (KE period {r['ke_period']:.9g})",
        f"  fit    : KE decay rate Gamma = {r['decay_rate']:.6g} +/- {r['decay_rate_sigma']:.6g}",
        f"  minima : wave period = {r['period_minima']:.9g} +/- "
        f"{r['period_minima_sigma']:.6g}  ({r['n_minima']} minima)",
    ]
    if "expected" in r:
        lines.append(
            f"  expected (xmax-xmin)/cs = {r['expected']:.9g}"
            f"   rel. error of fit = {r['rel_error']:.6e}"
        )
    if math.isnan(r["nsigma"]):
        lines.append(
            "WARNING: cannot compare fit and minima periods "
            f"(too few usable KE minima: {r['n_minima']})"
        )
    elif not r["agree_3sigma"]:
        lines.append(
            f"WARNING: fit and minima periods differ by {r['nsigma']:.2f} sigma "
            f"(> {AGREE_NSIGMA:g}; combined sigma {r['combined_sigma']:.3g})"
        )
    return "\n".join(lines)


def to_json_record(result: dict[str, Any]) -> dict[str, Any]:
    """The period.json content: required keys first, then fit details."""
    out = {
        "period": result["period"],
        "period_sigma": result["period_sigma"],
        "expected": result["expected"],
        "rel_error": result["rel_error"],
        "decay_rate": result["decay_rate"],
        "decay_sigma": result["decay_rate_sigma"],
        "period_minima": result["period_minima"],
        "period_minima_sigma": result["period_minima_sigma"],
        "agree_3sigma": result["agree_3sigma"],
        "n_minima": result["n_minima"],
    }
    extra = ("nsigma", "ke_period", "n_samples", "omega", "omega_sigma", "amplitude",
             "amplitude_sigma", "phase", "phase_sigma", "offset", "offset_sigma",
             "omega_seed", "minima_times", "minima_sigmas")
    out.update({k: result[k] for k in extra})
    return out


def json_record(result: dict[str, Any]) -> dict[str, Any]:
    """to_json_record(result) as period.json holds it: NaN and inf are None."""
    return {k: json_safe(v) for k, v in to_json_record(result).items()}


def period(outdir: str | Path, t_col: str = TIME_COLUMN,
           ke_col: str = KE_COLUMN) -> dict[str, Any]:
    """The KE period fit of the wave run in ``outdir``: the dict that
    ``scripts/ke_period.py OUTDIR`` writes to OUTDIR/period.json.

    Keys: period, period_sigma, expected ((xmax - xmin) / cs), rel_error,
    decay_rate, decay_sigma, period_minima, period_minima_sigma,
    agree_3sigma, n_minima, then the fit's details. Nothing is written.
    """
    list_snapshots(outdir)  # a clear error for a folder without snapshots
    return json_record(analyse(outdir, t_col, ke_col))


# ---- the wave's velocity amplitude ----

def mode_amplitude(snap: Snapshot) -> float:
    """The amplitude of the wave's mode in a snapshot, over its initial value:
    2 <v sin(k (x - xmin))> / (A cs), k = 2 pi / (xmax - xmin), with A the
    /params amplitude and cs the root attribute. 1 at t = 0."""
    xmin = float(snap.param("xmin"))
    k = 2 * math.pi / (float(snap.param("xmax")) - xmin)
    return float(2 * np.mean(snap["v"] * np.sin(k * (snap["x"] - xmin)))
                 / (float(snap.param("amplitude")) * float(snap.attr("cs"))))


def fit_amplitude(fit: dict[str, Any], t: float) -> float:
    """The mode amplitude (over its initial value) that a KE fit predicts at
    time t: cos(2 pi t / T + phi) exp(-Gamma t / 2), from the fit's period,
    phase and decay_rate (a fit_ke_period or period() result, a period.json)."""
    return math.cos(2 * math.pi * t / fit["period"] + fit["phase"]) * math.exp(-0.5 * fit["decay_rate"] * t)
