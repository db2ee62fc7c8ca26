"""Free-decay analysis: natural period, damping ratio, equilibrium, method and fit quality.

* equilibrium: from consecutive extrema of the record's second half, exact for exponential
  decay (unbiased by the initial offset and by the decay);
* diagnosis: the Hann-windowed, zero-padded amplitude spectrum of x - x_eq; the record is *not a
  single damped mode* when it has secondary peaks above ``min_peak_ratio`` of the dominant one
  (several modes, beating) with at least 1.5 cycles in the record, or content below 1.5 cycles per
  record above 10 % of the dominant peak (drift);
* single damped mode (method ``log_decrement``): period by zero crossings (median interval between
  up-crossings of the equilibrium, linear interpolation), damping by the logarithmic decrement of
  successive positive peaks, delta = ln(x_i / x_{i+1}), zeta = delta / sqrt(4 pi^2 + delta^2),
  averaged over the first ``n_cycles`` cycles (quadratic damping makes it amplitude dependent);
* several modes (method ``least_squares``): a sum of K damped sinusoids (one per spectral peak,
  plus a linear trend with drift) fitted by variable-projection least squares (damped_fit.py),
  started from band-pass estimates; period and damping are those of the component at the dominant
  peak, every component is reported;
* fallback (method ``bandpass_log_decrement``): zero-phase Butterworth band-pass (4th order,
  scipy sosfiltfilt) around the dominant peak, then the log decrement of the filtered peaks (a
  least-squares line through ln(peak) vs time, edges trimmed);
* period by FFT: spectral peak with a parabolic refinement of the peak bin (always reported);
* fit quality: R^2 = 1 - SS_res / SS_tot of the decay model (the fitted modes, or one damped
  sinusoid with the reported period and damping and least-squares amplitude, phase and offset)
  over the record.
A negative damping ratio always comes with a warning that says why (growing record, or a record
that decays although the estimate is negative).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from openfloat.analysis.damped_fit import damped_basis, fit_damped_sinusoids

METHODS = ("log_decrement", "least_squares", "bandpass_log_decrement")


@dataclass(frozen=True)
class DecayResult:
    period_s: float
    period_fft_s: float
    frequency_hz: float
    damping_ratio: float
    equilibrium: float
    n_cycles: int
    method: str = "log_decrement"
    fit_quality: float = math.nan         # R^2 of the decay model over the record
    single_mode: bool = True
    components: tuple = ()                # ({frequency_hz, period_s, damping_ratio, amplitude}, ...) of the fit
    warnings: tuple = ()
    damping_ratio_peaks: float = math.nan  # log decrement of the raw record's peaks (for comparison)
    spectral_peaks: tuple = field(default=())   # ((frequency_hz, amplitude ratio), ...) dominant first

    def to_dict(self) -> dict:
        return asdict(self)

def _peaks(x: np.ndarray) -> np.ndarray:
    return np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1


def _parabolic_peak(t: np.ndarray, x: np.ndarray, i: int) -> tuple[float, float]:
    if 0 < i < len(x) - 1:
        a, b, c = x[i - 1], x[i], x[i + 1]
        den = a - 2 * b + c
        d = 0.5 * (a - c) / den if den != 0 else 0.0
        dt = t[1] - t[0]
        return t[i] + d * dt, b - 0.25 * (a - c) * d
    return t[i], x[i]


def equilibrium_estimate(t: np.ndarray, x: np.ndarray) -> float:
    """Equilibrium from consecutive extrema e1, e2, e3 of the record's second half.

    For an exponentially decaying oscillation (e1 - q)(e3 - q) = (e2 - q)^2, hence
    q = (e1 e3 - e2^2) / (e1 + e3 - 2 e2), exact under linear damping; the median over all
    triplets is taken.
    """
    half = len(x) // 2
    xs, ts = x[half:], t[half:]
    hi = set(_peaks(xs).tolist())
    idx = np.sort(np.concatenate([_peaks(xs), _peaks(-xs)]))
    if len(idx) < 3:
        return float(np.mean(xs))
    ext = np.array([_parabolic_peak(ts, xs, i)[1] if i in hi else -_parabolic_peak(ts, -xs, i)[1]
                    for i in idx])
    e1, e2, e3 = ext[:-2], ext[1:-1], ext[2:]
    den = e1 + e3 - 2.0 * e2
    ok = np.abs(den) > 1e-12 * (np.abs(ext).max() + 1e-300)
    if not ok.any():
        return float(np.mean(xs))
    return float(np.median((e1[ok] * e3[ok] - e2[ok] ** 2) / den[ok]))


def spectrum(t: np.ndarray, y: np.ndarray, pad: int = 16):
    """(frequencies [Hz], amplitude) of the Hann-windowed record zero-padded to pad x its length."""
    n_fft = 1 << int(np.ceil(np.log2(len(y) * pad)))
    return np.fft.rfftfreq(n_fft, t[1] - t[0]), np.abs(np.fft.rfft(y * np.hanning(len(y)), n_fft))


def spectral_peaks(t: np.ndarray, y: np.ndarray, *, min_ratio: float = 0.05, max_peaks: int = 4):
    """[(frequency [Hz], amplitude / dominant amplitude), ...] of the spectral peaks with at least
    1.5 cycles in the record and above ``min_ratio``, dominant first; and the ratio of the largest
    amplitude below 1.5 cycles per record (drift) to the dominant one."""
    from scipy.signal import find_peaks

    f, S = spectrum(t, y)
    f_low = 1.5 / (t[-1] - t[0])
    ok = f >= f_low
    if not ok.any() or S[ok].max() <= 0:
        return [], 0.0
    top = S[ok].max()
    idx, _ = find_peaks(S, height=min_ratio * top, prominence=0.5 * min_ratio * top)
    idx = [i for i in idx if f[i] >= f_low]
    idx.sort(key=lambda i: -S[i])
    peaks = [(float(_parabolic_peak(f, S, i)[0]), float(S[i] / top)) for i in idx[:max_peaks]]
    drift = float(S[~ok].max() / top) if (~ok).any() else 0.0
    return peaks, drift


def _log_decrement(t, y, n_cycles):
    pk = _peaks(y)
    amps = np.array([_parabolic_peak(t, y, i)[1] for i in pk])
    amps = amps[amps > 0]
    zetas = []
    for a0, a1 in zip(amps[:n_cycles], amps[1:n_cycles + 1]):
        if a1 > 0:
            d = np.log(a0 / a1)
            zetas.append(d / np.sqrt(4 * np.pi ** 2 + d ** 2))
    return float(np.mean(zetas)) if zetas else math.nan


def _zero_crossing_period(t, y):
    s = np.signbit(y)
    up = np.flatnonzero(s[:-1] & ~s[1:])
    tc = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
    periods = np.diff(tc)
    # reject spurious crossings from a superposed fast oscillation: keep intervals near the median
    if len(periods):
        periods = periods[periods > 0.5 * np.median(periods)]
    return (float(np.median(periods)) if len(periods) else math.nan), len(periods)


def bandpass_decrement(t, y, f0: float, half_width: float, *, n_cycles: int | None = None):
    """(damped period [s], damping ratio) of the band-passed record around f0 [Hz].

    Zero-phase 4th-order Butterworth band-pass [f0 - hw, f0 + hw]; the first and last 1.5 / hw
    seconds (filter transients) are dropped; ln(peak) vs time fitted by a line over the first
    ``n_cycles`` + 1 peaks (all if None): s = -slope, period = mean peak spacing, zeta = s / w_n.
    """
    from scipy.signal import butter, sosfiltfilt

    dt = t[1] - t[0]
    fs = 1.0 / dt
    lo, hi = max(f0 - half_width, 0.05 * f0), min(f0 + half_width, 0.45 * fs)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0.0 < lo < hi and half_width > 0):
        return math.nan, math.nan
    sos = butter(4, [lo, hi], btype="band", fs=fs, output="sos")
    yf = sosfiltfilt(sos, y)
    trim = 1.5 / half_width
    keep = (t >= t[0] + trim) & (t <= t[-1] - trim)
    tk, yk = t[keep], yf[keep]
    pk = _peaks(yk)
    pts = np.array([_parabolic_peak(tk, yk, i) for i in pk]).reshape(-1, 2)
    pts = pts[pts[:, 1] > 0]
    if n_cycles is not None:
        pts = pts[: n_cycles + 1]
    if len(pts) < 3:
        return math.nan, math.nan
    slope = np.polyfit(pts[:, 0], np.log(pts[:, 1]), 1)[0]
    period = float(np.mean(np.diff(pts[:, 0])))
    wd = 2 * np.pi / period
    sig = -slope
    return period, float(sig / math.hypot(wd, sig))


def _single_mode_quality(t, x, period, zeta):
    """R^2 of x_eq + e^{-s t}(a cos w t + b sin w t) with the given period and damping (a, b, x_eq fitted)."""
    if not (np.isfinite(period) and np.isfinite(zeta)) or period <= 0:
        return math.nan
    wd = 2 * np.pi / period
    s = zeta * wd / math.sqrt(max(1.0 - zeta * zeta, 1e-12))
    Phi = damped_basis(t - t[0], np.array([wd]), np.array([s]), False)
    coef, *_ = np.linalg.lstsq(Phi, x, rcond=None)
    ss = float(np.sum((x - x.mean()) ** 2))
    return 1.0 - float(np.sum((x - Phi @ coef) ** 2)) / ss if ss > 0 else 1.0


def _decays(y) -> bool:
    """True when the record's amplitude (max |y|) in its last quarter is below 0.9 x that of its first."""
    q = max(len(y) // 4, 1)
    return bool(np.max(np.abs(y[-q:])) < 0.9 * np.max(np.abs(y[:q])))


def decay_analysis(t: np.ndarray, x: np.ndarray, *, n_cycles: int = 5, min_peak_ratio: float = 0.05,
                   max_modes: int = 4, min_fit_quality: float = 0.9) -> DecayResult:
    """Natural period, damping, equilibrium, method and fit quality of a free-decay record x(t)
    (uniform t); see the module docstring for the methods and when each is used."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if len(t) < 16:
        raise ValueError("decay record too short")
    eq = equilibrium_estimate(t, x)
    y = x - eq
    period_zc, n_periods = _zero_crossing_period(t, y)
    f, S = spectrum(t, y)
    k = int(np.argmax(S[1:]) + 1)
    fk, _ = _parabolic_peak(f, S, k)
    period_fft = float(1.0 / fk) if fk > 0 else math.nan
    zeta_peaks = _log_decrement(t, y, n_cycles)
    peaks, drift = spectral_peaks(t, y, min_ratio=min_peak_ratio, max_peaks=max_modes)
    decaying = _decays(y)
    warnings = []
    secondary = peaks[1:]
    has_drift = drift >= 0.1 and bool(peaks)
    single = not secondary and not has_drift
    if not peaks:
        warnings.append("fewer than 1.5 cycles of any oscillation in the record: period and damping from the few "
                        "peaks there are (uncertain)")
    f0 = peaks[0][0] if peaks else fk
    if secondary:
        warnings.append("record is not a single damped mode: spectral peaks at "
                        + ", ".join(f"{fp:.4g} Hz ({100 * r:.0f} %)" for fp, r in secondary)
                        + f" besides the dominant {f0:.4g} Hz (several modes or beating)")
    if has_drift:
        warnings.append(f"record drifts: content below 1.5 cycles per record is {100 * drift:.0f} % of the "
                        "dominant peak (a linear trend is fitted)")
    method, comps, quality = "log_decrement", (), math.nan
    period, zeta = (period_zc if np.isfinite(period_zc) else period_fft), zeta_peaks
    if single and np.isfinite(zeta) and (zeta > 0 or not decaying):
        quality = _single_mode_quality(t, x, period, zeta)
    if peaks and (not single or not np.isfinite(quality) or quality < min_fit_quality or (zeta <= 0 and decaying)):
        if single and np.isfinite(zeta_peaks) and zeta_peaks <= 0 and decaying:
            warnings.append(f"the peaks' log decrement gives zeta = {zeta_peaks:.3g} for a decaying record: "
                            "least-squares fit used instead")
        # initial guesses from band-passed decrements; each peak's band stops halfway to its neighbours
        fps = [p[0] for p in peaks] or [f0]
        guesses = []
        for fp in fps:
            others = [abs(fp - o) for o in fps if o != fp]
            hw = min(0.3 * fp, 0.5 * min(others)) if others else 0.3 * fp
            pb, zb = bandpass_decrement(t, y, fp, hw)
            zb = zb if np.isfinite(zb) and abs(zb) < 0.5 else 0.01
            guesses.append((1.0 / pb if np.isfinite(pb) and pb > 0 else fp, zb))
        fit = fit_damped_sinusoids(t, x, guesses, trend=has_drift)
        dom = int(np.argmin([abs(c.damped_frequency_hz - f0) for c in fit.components]))
        c = fit.components[dom]
        if fit.success and fit.r_squared >= min_fit_quality and np.isfinite(c.damping_ratio):
            method, period, zeta, quality = "least_squares", c.period_s, c.damping_ratio, fit.r_squared
            comps = tuple(cc.to_dict() for cc in fit.components)
            eq = fit.offset if not has_drift else eq
        else:
            hw0 = min(0.3 * f0, 0.5 * min([abs(f0 - o) for o in fps if o != f0] or [f0]))
            pb, zb = bandpass_decrement(t, y, f0, hw0, n_cycles=None)
            warnings.append(f"least-squares fit of {len(guesses)} modes not usable (R^2 = {fit.r_squared:.3f}, "
                            f"converged: {fit.success}): band-pass log decrement around {f0:.4g} Hz")
            method, period, zeta = "bandpass_log_decrement", pb, zb
            quality = _single_mode_quality(t, x, pb, zb)
    if np.isfinite(quality) and quality < min_fit_quality:
        warnings.append(f"poor fit of the decay model (R^2 = {quality:.3f}): period and damping are uncertain")
    if np.isfinite(zeta) and zeta < 0:
        if decaying:
            warnings.append(f"negative damping ratio {zeta:.3g} although the record decays: the dominant mode's "
                            "estimate is biased by the other modes or by nonlinear (amplitude-dependent) damping; "
                            "do not use it")
        else:
            warnings.append(f"negative damping ratio {zeta:.3g}: the record does not decay (its amplitude in the "
                            "last quarter is not below that of the first): an undamped or unstable response")
    return DecayResult(period_s=period, period_fft_s=period_fft, frequency_hz=1.0 / period, damping_ratio=zeta,
                       equilibrium=eq, n_cycles=n_periods, method=method, fit_quality=float(quality),
                       single_mode=single, components=comps, warnings=tuple(warnings),
                       damping_ratio_peaks=zeta_peaks, spectral_peaks=tuple(peaks))
