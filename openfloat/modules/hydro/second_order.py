"""Second-order wave loads from full QTFs (difference and sum frequency), precomputed as time series.

Sea (components as in ``excitation.py``): ``eta = sum_j a_j cos(k_j . x - w_j t + phi_j) = Re sum_j c_j
e^{i w_j t}`` with the complex amplitude at the body's rest point (x0, y0)
``c_j = a_j exp(-i (phi_j + k_j (x0 cos b_j + y0 sin b_j)))`` (WAMIT's ``e^{+i w t}``). The load is the
double sum over *ordered* pairs of components (WAMIT's QTF definition, see
:mod:`openfloat.io.wamit_qtf`; the same sums as HydroDyn's WAMIT2 ``DiffQTF_InitCalc`` /
``SumQTF_InitCalc``, which add the mean drift to ``2 Re sum_{m > n}`` of the off-diagonal terms and,
for the sum, take the diagonal once and each off-diagonal pair twice)::

    F-(t) = Re sum_j sum_k c_j conj(c_k) Q-(w_j, w_k, b_j, b_k) e^{i (w_j - w_k) t}
    F+(t) = Re sum_j sum_k c_j c_k       Q+(w_j, w_k, b_j, b_k) e^{i (w_j + w_k) t}

so a bichromatic wave (a_1, w_1, phi_1; a_2, w_2, phi_2) gives the mean ``a_1^2 Q-_11 + a_2^2 Q-_22``,
the difference-frequency load ``2 a_1 a_2 |Q-_12| cos((w_1 - w_2) t + arg Q-_12 - (phi_1 - phi_2))`` and
the sum-frequency loads ``a_j^2 |Q+_jj| cos(2 w_j t + arg Q+_jj - 2 phi_j)`` and
``2 a_1 a_2 |Q+_12| cos((w_1 + w_2) t + arg Q+_12 - (phi_1 + phi_2))``. A QTF that is zero off the
diagonal gives the mean drift ``sum_j a_j^2 D_j``; Newman's QTF ``(D_j + D_k)/2`` gives
:class:`openfloat.modules.hydro.drift.NewmanDrift`'s load.

The QTF is interpolated at the component pairs bilinearly in (w_1, w_2) (separable weights: the
table's frequency axis ramped linearly to zero below its first frequency, zero above its last) and
bilinearly in (b_1, b_2) (``excitation._heading_weights``: a one-heading table must match the sea).
Pairs whose difference frequency |w_j - w_k| is outside [omega_min, omega_max], or whose sum frequency is
outside its own range, are dropped (HydroDyn WvLowCOffD/WvHiCOffD, WvLowCOffS/WvHiCOffS); as in HydroDyn,
a difference omega_min > 0 therefore also drops the mean drift (difference frequency 0).

Cost: with every w_j = m_j dw on a grid (the irregular seas of sea_state.py; repeat period
T = 2 pi / dw), ``F(t_n)`` at t_n = n T / N is exact by binning each pair's product at the index
(m_j -+ m_k) mod N and one inverse FFT per load component (HydroDyn's per-heading IFFT, done once at
init for the undisplaced body); the series is then interpolated linearly per evaluation (O(1)).
Otherwise the pairs are summed directly on a time grid up to t_max.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba
import numpy as np

from openfloat.core.errors import DeckError
from openfloat.modules.hydro.excitation import _as_components, _heading_weights
from openfloat.modules.hydro.wave_series import _weights

__all__ = ["SecondOrderLoads", "frequency_weights", "qtf_on_components", "newman_qtf", "second_order_direct",
           "second_order_interp", "second_order_add"]

_CHUNK = 4_000_000   # complex entries per block of pairs


def frequency_weights(omega_tab, omega) -> np.ndarray:
    """(n_c, n_w) linear-interpolation weights of the components' omega on the table's frequency axis
    (ramped linearly to zero below the first frequency, zero above the last)."""
    w_tab = np.asarray(omega_tab, float)
    omega = np.atleast_1d(np.asarray(omega, float))
    nw, nc = w_tab.size, omega.size
    W = np.zeros((nc, nw))
    r = np.arange(nc)
    if nw == 1:
        W[:, 0] = 1.0
    else:
        k1 = np.clip(np.searchsorted(w_tab, omega, side="right"), 1, nw - 1)
        k0 = k1 - 1
        f = np.clip((omega - w_tab[k0]) / (w_tab[k1] - w_tab[k0]), 0.0, 1.0)
        W[r, k0] = 1.0 - f
        W[r, k1] += f
    low = omega < w_tab[0]
    W[low] *= (omega[low] / w_tab[0])[:, None]
    W[omega > w_tab[-1] * (1 + 1e-9)] = 0.0
    return W


def _heading_groups(heading):
    """(unique headings (n_g,), index of each component's group (n_c,))."""
    key = np.round(np.asarray(heading, float), 12)
    u, inv = np.unique(key, return_inverse=True)
    return u, inv


def _qtf_blocks(omega_tab, headings_tab, values, omega, heading, what):
    """Yield (rows, cols, callable dof -> Q block (len(rows), len(cols)) complex) over heading-group pairs."""
    values = np.asarray(values)
    if values.ndim != 5 or values.shape[0] != np.size(omega_tab) or values.shape[1] != np.size(omega_tab) \
            or values.shape[2] != np.size(headings_tab) or values.shape[3] != np.size(headings_tab):
        raise DeckError(f"{what} table shape mismatch", value=values.shape,
                        expected="(n_w, n_w, n_b, n_b, n_modes)")
    W = frequency_weights(omega_tab, omega)
    u, inv = _heading_groups(heading)
    i0, i1, wb = _heading_weights(np.asarray(headings_tab, float), u, what)
    groups = [np.flatnonzero(inv == g) for g in range(u.size)]
    for p, rows in enumerate(groups):
        for q, cols in enumerate(groups):
            corners = ((i0[p], i0[q], (1 - wb[p]) * (1 - wb[q])), (i0[p], i1[q], (1 - wb[p]) * wb[q]),
                       (i1[p], i0[q], wb[p] * (1 - wb[q])), (i1[p], i1[q], wb[p] * wb[q]))

            def block(dof, rows=rows, cols=cols, corners=corners, r=None):
                Qh = sum(c * values[:, :, h1, h2, dof] for h1, h2, c in corners if c != 0.0)
                if np.isscalar(Qh):
                    return np.zeros((rows.size if r is None else r.size, cols.size), complex)
                Wr = W[rows if r is None else r]
                return (Wr @ Qh) @ W[cols].T

            yield rows, cols, block


def qtf_on_components(omega_tab, headings_tab, values, *, omega, heading, what: str = "QTF") -> np.ndarray:
    """Q(w_j, w_k, b_j, b_k) (n_c, n_c, n) complex at the component pairs (interpolation: module doc)."""
    omega = np.atleast_1d(np.asarray(omega, float))
    heading = np.atleast_1d(np.asarray(heading, float)) * np.ones_like(omega)
    n = np.asarray(values).shape[-1]
    out = np.zeros((omega.size, omega.size, n), complex)
    for rows, cols, block in _qtf_blocks(omega_tab, headings_tab, values, omega, heading, what):
        for i in range(n):
            out[np.ix_(rows, cols, [i])] = block(i)[:, :, None]
    return out


def newman_qtf(D, form: str = "arithmetic") -> np.ndarray:
    """Newman's QTF (n_c, n_c, n) from the mean drift D (n_c, n) at the components: (D_j + D_k)/2
    (``arithmetic``) or sgn(D_j) sqrt|D_j D_k| (``geometric``, the P_j Q_k of drift.py)."""
    D = np.asarray(D, float)
    if form == "arithmetic":
        return 0.5 * (D[:, None, :] + D[None, :, :]) + 0j
    if form == "geometric":
        r = np.sqrt(np.abs(D))
        return (np.sign(D) * r)[:, None, :] * r[None, :, :] + 0j
    raise DeckError("unknown Newman form", key="hydro.second_order.newman_form", value=form,
                    expected="arithmetic or geometric")


def second_order_direct(t, *, omega, amplitude, phase, heading, wavenumber, Q_diff=None, Q_sum=None,
                        rest_xy=(0.0, 0.0)) -> np.ndarray:
    """Reference double sum (module doc) at times t (n_t,) -> (n_t, n); Q_* (n_c, n_c, n) at the components.
    No cut-offs; O(n_c^2 n_t): for tests and small wave sets."""
    w, a, ph, b, k = _as_components(omega, amplitude, phase, heading, wavenumber)
    c = a * np.exp(-1j * (ph + k * (rest_xy[0] * np.cos(b) + rest_xy[1] * np.sin(b))))
    t = np.atleast_1d(np.asarray(t, float))
    n = (Q_diff if Q_diff is not None else Q_sum).shape[-1]
    out = np.zeros((t.size, n))
    if Q_diff is not None:
        M = (c[:, None] * np.conj(c)[None, :])[:, :, None] * Q_diff
        E = np.exp(1j * t[:, None] * (w[:, None] - w[None, :]).ravel()[None, :])
        out += (E @ M.reshape(-1, n)).real
    if Q_sum is not None:
        M = (c[:, None] * c[None, :])[:, :, None] * Q_sum
        E = np.exp(1j * t[:, None] * (w[:, None] + w[None, :]).ravel()[None, :])
        out += (E @ M.reshape(-1, n)).real
    return out


@numba.njit(cache=True)
def second_order_interp(t, dt, wrap, ser, out):
    """out (n,) = ser (n_s, n) linearly interpolated at t (periodic when wrap, else held at the ends)."""
    for c in range(out.shape[0]):
        out[c] = 0.0
    return second_order_add(t, dt, wrap, ser, 1.0, out)


@numba.njit(cache=True)
def second_order_add(t, dt, wrap, ser, scale, out):
    """out (n,) += scale * ser (n_s, n) linearly interpolated at t (periodic when wrap, else held at the
    ends; the sample weights of the precomputed wave series, wave_series._weights): the per-evaluation cost
    of the precomputed loads, one call."""
    _, i1, i2, _, _, w1, w2, _ = _weights(t, dt, ser.shape[0], wrap, 1)
    for c in range(out.shape[0]):
        out[c] += scale * (w1 * ser[i1, c] + w2 * ser[i2, c])
    return out


def _repeat_grid(omega):
    """(dw, m) with omega_j = m_j dw (integers), or None."""
    w = np.unique(omega[omega > 0])
    if w.size == 0:
        return None
    dw = w[0] if w.size == 1 else min(float(np.min(np.diff(w))), float(w[0]))
    m = omega / dw
    if not np.all(np.abs(m - np.round(m)) < 1e-6 * np.maximum(1.0, m)):
        return None
    m = np.round(m).astype(np.int64)
    dw = float(w[-1]) / float(np.round(w[-1] / dw))  # refined from the largest multiple
    return dw, m


@dataclass(frozen=True)
class SecondOrderLoads:
    """Precomputed second-order load series of one sea at the body's rest point (module doc).

    series (n_s, n) [N, N m] sampled every dt from t = 0 (periodic when wrap); mean (n,) the mean drift
    part; info: sizes, timings, what was kept."""

    dt: float
    wrap: bool
    series: np.ndarray
    mean: np.ndarray
    info: dict = field(default_factory=dict)

    @property
    def n_dof(self) -> int:
        return self.series.shape[1]

    def force(self, t: float, out=None) -> np.ndarray:
        """Second-order load (n,) at time t (linear interpolation of the series)."""
        out = np.zeros(self.n_dof) if out is None else out
        return second_order_interp(float(t), self.dt, self.wrap, self.series, out)

    @classmethod
    def from_components(cls, *, omega, amplitude, phase, heading, wavenumber, dt: float, t_max: float,
                        diff=None, sum=None, rest_xy=(0.0, 0.0),
                        diff_cutoff=(0.0, math.inf), sum_cutoff=(0.0, math.inf),
                        max_pair_samples: float = 5e8) -> "SecondOrderLoads":
        """Build the series. ``diff`` / ``sum``: a table ``(omega_tab, headings_tab, values (n_w, n_w, n_b,
        n_b, n))`` (e.g. a :class:`openfloat.io.wamit_qtf.WamitQTF`'s fields) or a matrix (n_c, n_c, n)
        already at the components (e.g. :func:`newman_qtf`). dt: target sample step (rounded down to a whole
        number of samples per repeat period); t_max: length needed when the frequencies are not on a grid."""
        import time

        t0 = time.perf_counter()
        w, a, ph, b, k = _as_components(omega, amplitude, phase, heading, wavenumber)
        c = a * np.exp(-1j * (ph + k * (rest_xy[0] * np.cos(b) + rest_xy[1] * np.sin(b))))
        parts = [(s, q) for s, q in ((-1, diff), (1, sum)) if q is not None]
        if not parts:
            raise DeckError("second-order loads need a difference or a sum QTF", key="hydro.second_order")
        n = (parts[0][1][2] if isinstance(parts[0][1], tuple) else np.asarray(parts[0][1])).shape[-1]
        grid = _repeat_grid(w)
        if grid is not None:
            dw, m = grid
            T = 2 * math.pi / dw
            N = max(int(math.ceil(T / dt - 1e-9)), 2)
            dts, wrap = T / N, True
        else:
            N = int(math.ceil(t_max / dt)) + 2
            dts, wrap, m, dw = float(dt), False, None, None
            if w.size ** 2 * N * len(parts) > max_pair_samples:
                raise DeckError("second-order loads of wave components that are not on a frequency grid are "
                                "summed directly: too many pairs x samples", key="hydro.second_order",
                                value=f"{w.size} components, {N} samples",
                                expected="an irregular sea (components on a d omega grid) or fewer components")
        spec = np.zeros((N, n), complex) if wrap else None
        out = np.zeros((N, n))
        mean = np.zeros(n)
        t_grid = np.arange(N) * dts
        kept = {}
        for sign, q in parts:
            lo, hi = diff_cutoff if sign < 0 else sum_cutoff
            cc = np.conj(c) if sign < 0 else c
            ws = w[:, None] + sign * w[None, :]

            def blocks():
                if isinstance(q, tuple):
                    yield from _qtf_blocks(q[0], q[1], q[2], w, b, "difference QTF" if sign < 0 else "sum QTF")
                else:
                    Q = np.asarray(q)
                    if Q.shape[:2] != (w.size, w.size):
                        raise DeckError("QTF matrix does not match the wave components", value=Q.shape,
                                        expected=f"({w.size}, {w.size}, n)")
                    allr = np.arange(w.size)
                    yield allr, allr, (lambda dof, r=None: Q[:, :, dof] if r is None else Q[r, :, dof])

            n_kept = 0
            f_top = 0.0
            for rows, cols, block in blocks():
                step = max(1, _CHUNK // max(1, cols.size))
                for r0 in range(0, rows.size, step):
                    r = rows[r0:r0 + step]
                    prod = c[r][:, None] * cc[cols][None, :]
                    f = np.abs(ws[np.ix_(r, cols)])
                    if sign < 0:
                        zero = np.abs(w[r][:, None] - w[cols][None, :]) <= 1e-9 * max(1.0, float(w.max()))
                        f = np.where(zero, 0.0, f)
                    keep = (f >= lo * (1 - 1e-12)) & (f <= hi * (1 + 1e-12))
                    prod = np.where(keep, prod, 0.0)
                    n_kept += int(keep.sum())
                    if keep.any():
                        f_top = max(f_top, float(f[keep].max()))
                    if wrap:
                        idx = ((m[r][:, None] + sign * m[cols][None, :]) % N).ravel()
                    for i in range(n):
                        M = prod * block(i, r=r)
                        if sign < 0:
                            mean[i] += float(np.where(zero, M, 0.0).sum().real)
                        if wrap:
                            spec[:, i] += np.bincount(idx, weights=M.real.ravel(), minlength=N) \
                                + 1j * np.bincount(idx, weights=M.imag.ravel(), minlength=N)
                        else:
                            fl = ws[np.ix_(r, cols)].ravel()
                            Mf = M.ravel()
                            nz = Mf != 0
                            fl, Mf = fl[nz], Mf[nz]
                            tc = max(1, 2_000_000 // max(1, fl.size))     # ~32 MB of phasors per chunk
                            for a0 in range(0, N, tc):
                                E = np.exp(1j * np.outer(t_grid[a0:a0 + tc], fl))
                                out[a0:a0 + tc, i] += (E @ Mf).real
            kept["difference_pairs" if sign < 0 else "sum_pairs"] = n_kept
            kept["omega_top"] = max(kept.get("omega_top", 0.0), f_top)
        if wrap:
            out = (np.fft.ifft(spec, axis=0) * N).real
        # linear interpolation between samples: amplitude error <= (W dt)^2 / 8 at the highest kept frequency W
        kept["interpolation_error_bound"] = (kept["omega_top"] * dts) ** 2 / 8.0
        if kept["interpolation_error_bound"] > 0.01:
            import warnings

            warnings.warn(f"second-order load series sampled every {dts:.3g} s: linear interpolation loses up to "
                          f"{100 * kept['interpolation_error_bound']:.1f} % of the amplitude at "
                          f"{kept['omega_top']:.3g} rad/s (use a smaller hydro.second_order.wave_dt or a lower "
                          "sum_omega_max)", stacklevel=2)
        info = {"samples": N, "dt": dts, "periodic": wrap, "components": int(w.size),
                "init_seconds": round(time.perf_counter() - t0, 4), **kept}
        return cls(dt=float(dts), wrap=bool(wrap), series=np.ascontiguousarray(out), mean=mean, info=info)
