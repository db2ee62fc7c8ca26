"""Least-squares fit of a sum of exponentially damped sinusoids to a record.

Model (tau = t - t_0)::

    x(tau) = c_0 [+ c_1 tau] + sum_k e^{-s_k tau} (a_k cos(w_k tau) + b_k sin(w_k tau))

with damped angular frequencies w_k and decay rates s_k = zeta_k w_n,k, w_n,k = sqrt(w_k^2 + s_k^2),
zeta_k = s_k / w_n,k. Variable projection (Golub & Pereyra 1973): for given (w, s) the model is
linear in (c, a, b), solved by linear least squares, so only the 2 K nonlinear parameters are
iterated (scipy.optimize.least_squares, trust-region reflective). Fit quality: the coefficient of
determination R^2 = 1 - sum r^2 / sum (x - mean x)^2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["DampedComponent", "DampedFit", "fit_damped_sinusoids", "damped_basis"]


@dataclass(frozen=True)
class DampedComponent:
    frequency_hz: float           # undamped natural frequency w_n / 2 pi
    damped_frequency_hz: float    # w_d / 2 pi
    damping_ratio: float          # s / w_n (negative: the component grows)
    amplitude: float              # envelope sqrt(a^2 + b^2) at t_0 (record units)

    @property
    def period_s(self) -> float:
        """Damped period 2 pi / w_d [s] (what zero crossings measure)."""
        return 1.0 / self.damped_frequency_hz if self.damped_frequency_hz > 0 else math.inf

    def to_dict(self) -> dict:
        return {"frequency_hz": float(self.frequency_hz), "period_s": float(self.period_s),
                "damping_ratio": float(self.damping_ratio), "amplitude": float(self.amplitude)}


@dataclass(frozen=True)
class DampedFit:
    components: tuple             # DampedComponent, in the order of the initial guesses
    offset: float                 # c_0
    trend: float                  # c_1 [unit/s] (0 without the trend term)
    r_squared: float
    success: bool
    nfev: int


def damped_basis(tau: np.ndarray, w: np.ndarray, s: np.ndarray, trend: bool) -> np.ndarray:
    """Columns [1, (tau), e^{-s_k tau} cos w_k tau, e^{-s_k tau} sin w_k tau, ...] (n, 1 + trend + 2 K)."""
    cols = [np.ones_like(tau)] + ([tau] if trend else [])
    for wk, sk in zip(w, s):
        env = np.exp(-sk * tau)
        cols += [env * np.cos(wk * tau), env * np.sin(wk * tau)]
    return np.column_stack(cols)


def _linear(tau, x, w, s, trend):
    Phi = damped_basis(tau, w, s, trend)
    coef, *_ = np.linalg.lstsq(Phi, x, rcond=None)
    return coef, x - Phi @ coef


def fit_damped_sinusoids(t, x, guesses, *, trend: bool = False, max_nfev: int = 200) -> DampedFit:
    """Fit K damped sinusoids to x(t) from initial ``guesses`` [(damped frequency [Hz], damping ratio), ...].

    Frequencies are kept positive; decay rates are free (a growing component is reported with a
    negative damping ratio). Returns a :class:`DampedFit` (success False when the optimiser
    stopped without converging; the best parameters found are still returned).
    """
    from scipy.optimize import least_squares

    t = np.asarray(t, float)
    x = np.asarray(x, float)
    tau = t - t[0]
    g = np.asarray(guesses, float).reshape(-1, 2)
    w0 = 2 * np.pi * g[:, 0]
    s0 = g[:, 1] * w0 / np.sqrt(np.maximum(1.0 - g[:, 1] ** 2, 1e-12))
    K = len(g)
    # nonlinear parameters scaled by the initial frequencies: p = (w / w0, s / w0)
    p0 = np.concatenate([np.ones(K), s0 / w0])

    def residual(p):
        return _linear(tau, x, p[:K] * w0, p[K:] * w0, trend)[1]

    lo = np.concatenate([np.full(K, 0.5), np.full(K, -np.inf)])
    hi = np.concatenate([np.full(K, 2.0), np.full(K, np.inf)])
    sol = least_squares(residual, p0, bounds=(lo, hi), method="trf", x_scale="jac", max_nfev=max_nfev,
                        xtol=1e-12, ftol=1e-12, gtol=1e-12)
    w, s = sol.x[:K] * w0, sol.x[K:] * w0
    coef, r = _linear(tau, x, w, s, trend)
    ss = float(np.sum((x - x.mean()) ** 2))
    r2 = 1.0 - float(np.sum(r**2)) / ss if ss > 0 else 1.0
    comps = []
    base = 2 if trend else 1
    for k in range(K):
        wn = math.hypot(w[k], s[k])
        amp = math.hypot(coef[base + 2 * k], coef[base + 2 * k + 1])
        comps.append(DampedComponent(float(wn / (2 * np.pi)), float(w[k] / (2 * np.pi)),
                                     float(s[k] / wn) if wn > 0 else math.nan, float(amp)))
    return DampedFit(tuple(comps), float(coef[0]), float(coef[1]) if trend else 0.0, r2, bool(sol.success), int(sol.nfev))
