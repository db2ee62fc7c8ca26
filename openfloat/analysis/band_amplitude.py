"""Band amplitudes of a record: the root of the one-sided power of the mean-removed record in frequency bands.

For a record x(t) on [t0, t1) resampled to a uniform step dt (linear interpolation; n samples), with
X_k = sum_j (x_j - mean) e^{-2 pi i j k / n} and f_k = k / (n dt), the one-sided power of bin k is
P_k = 2 |X_k|^2 / n^2 (P_0 and, for even n, P_{n/2} without the factor 2); the band amplitude is
a(f_lo, f_hi) = sqrt(sum_{f_lo <= f_k < f_hi} P_k). Parseval: the sum over all bins is the variance, so the
bands of a partition of [0, 1/(2 dt)] add in quadrature to the standard deviation; a sinusoid of amplitude A
on a bin frequency contributes A / sqrt(2) (its standard deviation) to the band that holds it.
Used to compare tower-load spectra with OpenFAST's (docs/theory/tower_load_spectra.md).
"""

from __future__ import annotations

import numpy as np


def band_amplitudes(t, x, bands, *, window: tuple[float, float], dt: float = 0.05) -> list[float]:
    """Band amplitudes [unit of x] of ``x(t)`` over ``window`` = (t0, t1) [s] for ``bands`` = [(f_lo, f_hi), ...]
    [Hz], on a uniform resampling of step ``dt`` [s] (t0 <= t < t1)."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if t.ndim != 1 or t.shape != x.shape or t.size < 2:
        raise ValueError(f"t and x must be 1-D arrays of the same length >= 2 (got {t.shape}, {x.shape})")
    t0, t1 = float(window[0]), float(window[1])
    if not (t[0] - 1e-9 <= t0 < t1 <= t[-1] + 1e-9):
        raise ValueError(f"window {window} s is not inside the record [{t[0]}, {t[-1]}] s")
    n = int(np.floor((t1 - t0) / dt + 1e-9))
    if n < 4:
        raise ValueError(f"window {window} s holds fewer than 4 samples of dt = {dt} s")
    tu = t0 + dt * np.arange(n)
    xu = np.interp(tu, t, x)
    xu = xu - xu.mean()
    power = 2.0 * np.abs(np.fft.rfft(xu)) ** 2 / n ** 2
    power[0] *= 0.5
    if n % 2 == 0:
        power[-1] *= 0.5
    f = np.fft.rfftfreq(n, dt)
    out = []
    for lo, hi in bands:
        sel = (f >= lo) & (f < hi)
        out.append(float(np.sqrt(power[sel].sum())))
    return out
