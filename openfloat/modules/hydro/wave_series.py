"""Precomputed wave kinematics on the Morison nodes (HydroDyn/SeaState WaveDisp = 0), as time series.

With ``morison.kinematics_at: undisplaced`` the fluid kinematics of every strip and member end are
those at the node's rest position, so they are functions of time only. Instead of summing the N wave
components at every evaluation (cost ~ N x nodes per call), they are synthesised once at init on a
uniform time grid t_n = n dt_w and interpolated in time during the run (:func:`series_kinematics`).
The first-order excitation at the undisplaced body (HydroDyn ExctnDisp = 0) and the wave elevation of
the Wave1Elev.. probes are stored on the same grid.

Synthesis (per node). The components of an irregular sea lie on w_j = m_j dw (dw = 2 pi / T_rep,
the repeat period), so on a grid with T_rep = N dt_w a quantity Re sum_j Z_j e^{-i w_j t} is one
real inverse FFT of length N (O(N log N) instead of O(N x components)); components off such a grid
(not produced by sea_state.py) are summed directly. The depth factors depend on the evaluation depth
z_e, which varies in time with Wheeler stretching (z_e = h (z - eta)/(h + eta), for every wet node)
and, for a surface-piercing strip, with its wet centre. z_e(t) is computed exactly at each sample from
the elevation series; the kinematics are synthesised at M Chebyshev levels spanning [min z_e, max z_e]
and combined at each sample with the barycentric Lagrange weights of z_e(t_n). M is chosen from the
Chebyshev interpolation bound of the depth functions, |f^(M)| rho^M / (2^(M-1) M!) with
|f^(M)| <= k^M f (f = cosh or sinh ratio) and rho the half-width of the depth range, weighted by each
component's amplitude, so that the bound is below ``tol`` (1e-7) of the summed amplitude. Extrapolation
stretching adds the first-order term dz k f'(0) as its own series. The wet fraction, wet-centre depth,
ramp r(t) (which scales eta before the stretching, exactly as the direct path scales the amplitudes)
and the current at the wet-centre depth are all evaluated per sample, so the stored samples equal the
direct summation up to the FFT round-off and the Chebyshev bound. Inclined strips that can be partly
wet (their wet centre moves horizontally) are summed directly at each sample (the slow path, noted in
the summary).

Storage: float32, as OpenFAST's SeaState stores its kinematics (single precision, relative 6e-8,
far below the interpolation error): per sample 7 values per strip (wet fraction, fluid velocity incl.
current, acceleration) and 8 per end (wet flag, velocity, acceleration, dynamic pressure); positions
follow from the rest geometry and the wet fraction. Size = n_samples x (7 n_strips + 8 n_ends) x 4 B,
n_samples = min(N, t_max / dt_w + 4) (a full period when the run is longer: indices wrap).

Interpolation in time: ``linear`` (default: exact at the samples, so with dt_w = dt every committed
step sees the exact kinematics and only intermediate stage times are interpolated; error
(w dt_w)^2 / 8 of the amplitude, 1.2e-4 at w = 2.5 rad/s with dt_w = 0.0125 s; it never overshoots at
wet/dry transitions) or ``cubic`` (Catmull-Rom, C1, error O((w dt_w)^3): use it with a coarser
``wave_dt`` to cut memory on long runs). The wet fraction is clipped to [0, 1].
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numba
import numpy as np

from openfloat.core.errors import DeckError

from .current import current_point
from .excitation import excitation_time_series
from .morison import morison_kinematics_kernel, pose_point, pose_vector
from .waves import elevation_kernel

__all__ = ["WaveSeries", "build_wave_series", "series_kinematics", "series_interp_row", "series_bytes"]

N_EL = 7
N_END = 8


@dataclass(frozen=True, eq=False)
class WaveSeries:
    """Sampled kinematics / excitation / elevation on t_n = n dt (n < n_samples), see module doc."""

    dt: float
    n_samples: int
    wrap: bool               # the samples cover one full repeat period: index modulo n_samples
    order: int               # 1 linear, 3 cubic (Catmull-Rom)
    el: np.ndarray           # (n, ne, 7) float32
    end: np.ndarray          # (n, nd, 8) float32
    exc: np.ndarray          # (n, 6) float64 (or (0, 6)): excitation at the rest position, unramped
    elev: np.ndarray         # (n, n_points) float64, ramped
    info: dict

    @property
    def nbytes(self) -> int:
        return int(self.el.nbytes + self.end.nbytes + self.exc.nbytes + self.elev.nbytes)


def series_bytes(n_samples: int, n_el: int, n_end: int, n_exc: int = 0, n_elev: int = 0) -> int:
    """Memory [bytes] of a WaveSeries (float32 kinematics, float64 excitation and elevation)."""
    return int(n_samples) * (4 * (N_EL * n_el + N_END * n_end) + 8 * (6 * n_exc + n_elev))


# ----------------------------------------------------------------------------- time grid
def _repeat_period(omega: np.ndarray) -> float | None:
    """T_rep with every w_j an integer multiple of 2 pi / T_rep (None if not found)."""
    w = np.unique(omega[omega > 0])
    if w.size == 0:
        return None
    dw = w[0] if w.size == 1 else np.min(np.diff(w))
    dw = min(dw, w[0])
    m = w / dw
    if np.all(np.abs(m - np.round(m)) < 1e-6 * np.maximum(1.0, m)):
        # refine dw from the largest multiple (less round-off)
        return 2.0 * math.pi * float(np.round(m[-1])) / float(w[-1])
    return None


def _grid(omega, dt_target: float):
    """(dt_w, N or None): N samples per repeat period, dt_w <= dt_target; None -> direct sums."""
    T = _repeat_period(omega)
    if T is None:
        return float(dt_target), None
    N = int(math.ceil(T / dt_target - 1e-9))
    m_max = int(np.round(omega.max() * T / (2 * math.pi)))
    N = max(N, 2 * m_max + 2)
    return T / N, N


class _Synth:
    """Re sum_j Z_j e^{-i w_j t_n} for t_n = n dt, n < n_keep (FFT on the grid, else direct)."""

    def __init__(self, omega, dt, N, n_keep):
        self.omega = omega
        self.dt = dt
        self.N = N
        self.n_keep = n_keep
        if N is not None:
            self.m = np.round(omega * N * dt / (2 * math.pi)).astype(np.int64)
        else:
            self.t = np.arange(n_keep) * dt

    def __call__(self, Z):
        """Z (q, n_comp) complex -> (q, n_keep) real."""
        Z = np.atleast_2d(Z)
        if self.N is not None:
            Y = np.zeros((Z.shape[0], self.N // 2 + 1), complex)
            for r in range(Z.shape[0]):
                np.add.at(Y[r], self.m, np.conj(Z[r]))
            out = np.fft.irfft(Y, n=self.N, axis=1) * (self.N / 2.0)
            return out[:, :self.n_keep]
        out = np.empty((Z.shape[0], self.n_keep))
        chunk = max(1, 2_000_000 // max(1, self.omega.size))
        for a in range(0, self.n_keep, chunk):
            E = np.exp(-1j * np.outer(self.t[a:a + chunk], self.omega))
            out[:, a:a + chunk] = (E @ Z.T).real.T
        return out


# ----------------------------------------------------------------------------- depth functions
def _depth_functions(k, e3, ze):
    """fch, fsh, fcc (n_comp,) at depth ze: cosh/sinh k(z+h)/sinh kh, cosh k(z+h)/cosh kh (waves.py)."""
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        e1 = np.exp(k * ze)
        f = np.where(e3 > 0, e3 / e1, 0.0)
        fch = (e1 + f) / (1.0 - e3)
        fsh = (e1 - f) / (1.0 - e3)
        fcc = (e1 + f) / (1.0 + e3)
    zero = k == 0.0
    fch[zero] = 0.0
    fsh[zero] = 0.0
    fcc[zero] = 1.0
    return fch, fsh, fcc


def _quantities(tab, phase0, fch, fsh, fcc, rho, g, n_q):
    """Complex Z (n_q, n_comp) of ux, uy, uz, ax, ay, az (, p) at depth factors (cos -> Z, sin -> -i Z)."""
    w, a, cb, sb = tab[0], tab[1], tab[3], tab[4]
    E = np.exp(1j * phase0)
    Z = np.empty((n_q, w.size), complex)
    Z[0] = a * w * fch * cb * E
    Z[1] = a * w * fch * sb * E
    Z[2] = -1j * a * w * fsh * E
    Z[3] = -1j * a * w * w * fch * cb * E
    Z[4] = -1j * a * w * w * fch * sb * E
    Z[5] = -a * w * w * fsh * E
    if n_q > 6:
        Z[6] = rho * g * a * fcc * E
    return Z


def _chebyshev_levels(k, e3, amp_w, lo, hi, tol=1e-7, m_max=32):
    """Chebyshev points on [lo, hi] enough for the depth functions (module doc bound)."""
    if hi - lo <= 1e-12 * max(1.0, abs(lo)):
        return np.array([0.5 * (lo + hi)])
    rho = 0.5 * (hi - lo)
    fch, _, _ = _depth_functions(k, e3, hi)
    scale = amp_w * fch
    ref = max(float(np.sum(scale)), 1e-300)
    M = 2
    while M < m_max:
        bound = np.sum(scale * (k * rho) ** M) / (2.0 ** (M - 1) * math.factorial(M))
        if bound <= tol * ref:
            break
        M += 1
    x = np.cos(math.pi * (np.arange(M) + 0.5) / M)
    return 0.5 * (lo + hi) + rho * x


def _lagrange_weights(nodes, x):
    """(n_x, M) barycentric Lagrange weights of points x at nodes (exact at nodes)."""
    M = nodes.size
    if M == 1:
        return np.ones((x.size, 1))
    wb = np.array([1.0 / np.prod(nodes[i] - np.delete(nodes, i)) for i in range(M)])
    d = x[:, None] - nodes[None, :]
    hit = np.abs(d) < 1e-14 * max(1.0, np.abs(nodes).max())
    d[hit] = 1.0
    W = wb[None, :] / d
    W /= W.sum(axis=1, keepdims=True)
    rows = np.any(hit, axis=1)
    if np.any(rows):
        W[rows] = hit[rows].astype(float)
    return W


def _stretched(z, eta, depth, stretching):
    """Vectorised waves.stretched_depth: (ze, dz) arrays."""
    finite = math.isfinite(depth)
    if stretching == 3:
        ze = depth * (z - eta) / (depth + eta) if finite else z - eta
        if finite:
            ze = np.maximum(ze, -depth)
        return np.minimum(ze, 0.0), np.zeros_like(ze)
    ze = np.where(z > 0.0, 0.0, z)
    if finite:
        ze = np.where(z < -depth, -depth, ze)
    dz = np.where(z > 0.0, z, 0.0) if stretching == 2 else np.zeros_like(ze)
    return ze, dz


# ----------------------------------------------------------------------------- build
def build_wave_series(sea, mor, *, t_max: float, dt: float, order: int = 1, exc=None, rest=(0.0, 0.0),
                      warn_mb: float = 256.0, max_mb: float = 2048.0, where: dict | None = None) -> WaveSeries:
    """Sample the Morison-node kinematics (at ``mor.kin_body``), the excitation ``exc`` = (omega, kx, ky,
    c_re, c_im) at the rest (x, y) and the elevation probes on a grid of step <= dt up to t_max.

    Raises DeckError when the arrays would exceed ``max_mb`` [MB]; warns above ``warn_mb``."""
    w = sea.waves
    tab = w.table
    depth = w.depth
    if mor is None:
        from .morison import MorisonModel, MorisonMember

        mor = MorisonModel([MorisonMember((0, 0, -1.0), (0, 0, 0.0), 1.0)])
        mor.geo_el = np.zeros((0, 12))
        mor.geo_end = np.zeros((0, 13))
    g, rho, stretching = mor.g, mor.rho, mor.stretching
    ne, nd = int(mor.geo_el.shape[0]), int(mor.geo_end.shape[0])
    n_pts = sea.elevation_points.shape[0]
    have_exc = exc is not None and exc[0].size > 0
    if w.n:
        dtw, N = _grid(w.omega, dt)
    else:
        dtw, N = float(dt), None
    need = int(math.ceil(t_max / dtw)) + 4
    if N is not None and need >= N:
        n_keep, wrap = N, True
    else:
        n_keep, wrap = need, False
    nbytes = series_bytes(n_keep, ne, nd, 1 if have_exc else 0, n_pts)
    mb = nbytes / 2**20
    where = where or {}
    msg = (f"precomputed wave kinematics: {n_keep} samples (dt {dtw:.4g} s) x ({ne} strips x {N_EL} + "
           f"{nd} ends x {N_END}) values = {mb:.0f} MB")
    if mb > max_mb:
        raise DeckError(msg + f", above the limit of {max_mb:.0f} MB", file=where.get("file"),
                        key="hydro.morison.max_memory_mb", line=where.get("line"), value=round(mb),
                        expected=f"<= {max_mb:.0f} MB: raise the limit, use a coarser wave_dt with "
                                 "interpolation: cubic, or kinematics_at: displaced")
    if mb > warn_mb:
        warnings.warn(msg, stacklevel=2)
    t = np.arange(n_keep) * dtw
    ramp = np.array([sea.ramp(float(ti)) for ti in t]) if sea.ramp_time > 0 else np.ones(n_keep)
    el = np.zeros((n_keep, ne, N_EL), np.float32)
    end = np.zeros((n_keep, nd, N_END), np.float32)
    info = {"samples": n_keep, "dt": dtw, "megabytes": round(mb, 2), "fft": N is not None,
            "direct_strips": 0, "levels_max": 0}
    cur = sea.current.params()
    if w.n:
        synth = _Synth(w.omega, dtw, N, n_keep)
        e3 = np.zeros(w.n)
        finite = math.isfinite(depth)
        if finite:
            e3 = np.where(w.k * depth <= 40.0, np.exp(-2.0 * w.k * depth), 0.0)
        amp_w = w.amplitude * np.maximum(1.0, w.omega) ** 2
        eta_cache: dict = {}

        def eta_at(x, y):
            key = (round(x, 9), round(y, 9))
            if key not in eta_cache:
                ph = w.k * (x * w.cos_heading + y * w.sin_heading) + w.phase
                eta_cache[key] = (ph, ramp * synth((w.amplitude * np.exp(1j * ph))[None])[0])
            return eta_cache[key]

        def node(x, y, z_eval, wet, eta, ph, n_q, out):
            """Fill out (n_keep, 1 + n_q) columns 1.. with the kinematics at (x, y, z_eval(t)) where wet."""
            if not np.any(wet):
                return
            ze, dz = _stretched(z_eval, eta, depth, stretching)
            lo, hi = float(ze[wet].min()), float(ze[wet].max())
            levels = _chebyshev_levels(w.k, e3, amp_w, lo, hi)
            info["levels_max"] = max(info["levels_max"], int(levels.size))
            W = _lagrange_weights(levels, np.clip(ze, lo, hi))
            acc = np.zeros((n_q, n_keep))
            for m, zm in enumerate(levels):
                fch, fsh, fcc = _depth_functions(w.k, e3, zm)
                acc += W[:, m] * synth(_quantities(tab, ph, fch, fsh, fcc, rho, g, n_q))
            if np.any(dz != 0.0):
                tk = np.where(e3 > 0, (1.0 - e3) / (1.0 + e3), 1.0)
                acc += dz * synth(_quantities(tab, ph, w.k, w.k / tk, w.k * tk, rho, g, n_q))
            acc *= ramp
            acc[:, ~wet] = 0.0
            out[:, 1:1 + n_q] = acc.T

        kb = mor.kin_body
        R, r0 = kb[:3], kb[3]
        direct = []
        for i in range(ne):
            ge = mor.geo_el[i]
            c = r0 + R @ ge[0:3]
            e = R @ ge[3:6]
            if e[2] < 0:
                e = -e
            L = ge[6]
            half = 0.5 * L
            zlo, zhi = c[2] - half * e[2], c[2] + half * e[2]
            if (finite and zhi < -depth) or (stretching == 0 and zlo > 0.0):
                continue
            ph, eta = eta_at(c[0], c[1])
            surf = np.zeros(n_keep) if stretching == 0 else eta
            if zhi - zlo <= 1e-9 * L:
                frac = np.where(c[2] <= surf, 1.0, 0.0)
            else:
                frac = np.clip((surf - zlo) / (zhi - zlo), 0.0, 1.0)
            partial = (frac > 0.0) & (frac < 1.0)
            s = -half + 0.5 * frac * L
            if np.any(partial) and (e[0] != 0.0 or e[1] != 0.0):
                direct.append(i)
                continue
            z_eval = np.where(partial, c[2] + s * e[2], c[2])
            out = np.zeros((n_keep, N_EL))
            out[:, 0] = frac
            node(c[0], c[1], z_eval, frac > 0.0, eta, ph, 6, out)
            _add_current(cur, z_eval, frac > 0.0, out)
            el[:, i, :] = out
        if direct:
            info["direct_strips"] = len(direct)
            idx = np.array(direct, np.int64)
            sub = np.ascontiguousarray(mor.geo_el[idx])
            buf = np.zeros((n_keep, idx.size, N_EL))
            _direct_strips(kb, np.ascontiguousarray(tab), ramp, depth, g, rho, dtw, stretching, cur, sub, buf)
            el[:, idx, :] = buf
        for j in range(nd):
            gd = mor.geo_end[j]
            p = r0 + R @ gd[0:3]
            if finite and p[2] < -depth:
                continue
            ph, eta = eta_at(p[0], p[1])
            surf = np.zeros(n_keep) if stretching == 0 else eta
            wet = p[2] <= surf
            out = np.zeros((n_keep, N_END))
            out[:, 0] = wet
            z_eval = np.full(n_keep, p[2])
            node(p[0], p[1], z_eval, wet, eta, ph, 7, out)
            _add_current(cur, z_eval, wet, out)
            end[:, j, :] = out
    else:
        # still water: wet fractions at z = 0 and the current only
        mor_st_el = np.zeros((ne, 10))
        mor_st_end = np.zeros((nd, 11))
        morison_kinematics_kernel(mor.kin_body, np.zeros((6, 0)), depth, g, rho, 0.0, stretching, cur,
                                  mor.geo_el, mor.geo_end, mor_st_el, mor_st_end)
        el[:] = np.concatenate([mor_st_el[:, 3:4], mor_st_el[:, 4:10]], axis=1)[None]
        end[:] = np.concatenate([mor_st_end[:, 3:4], mor_st_end[:, 4:11]], axis=1)[None]
    exc_s = np.zeros((0, 6))
    if have_exc:
        om, kx, ky, c_re, c_im = exc
        if N is not None:
            Z = (c_re + 1j * c_im) * np.exp(-1j * (kx * rest[0] + ky * rest[1]))[:, None]
            # F = Re sum Z e^{+i w t} = Re sum conj(Z) e^{-i w t}
            exc_s = np.ascontiguousarray(_Synth(om, dtw, N, n_keep)(np.conj(Z.T)).T)
        else:
            exc_s = np.zeros((n_keep, c_re.shape[1]))
            excitation_time_series(t, float(rest[0]), float(rest[1]), om, kx, ky, c_re, c_im, exc_s)
    elev = np.zeros((n_keep, n_pts))
    if w.n:
        for a in range(n_pts):
            col = np.empty(n_keep)
            elevation_kernel(w.omega, w.amplitude, w.phase, w.cos_heading, w.sin_heading, w.k,
                             float(sea.elevation_points[a, 0]), float(sea.elevation_points[a, 1]), 0.0, dtw, col)
            elev[:, a] = ramp * col
    return WaveSeries(dtw, n_keep, wrap, int(order), el, end, exc_s, np.ascontiguousarray(elev), info)


def _add_current(cur, z_eval, wet, out):
    if cur[0] == 0 and cur[1] == 0 and cur[2] == 0 and cur[3] == 0 and cur[5] == 0 and cur[6] == 0:
        return
    buf = np.empty(3)
    zs, inv = np.unique(np.round(z_eval, 12), return_inverse=True)
    vals = np.empty((zs.size, 3))
    for a, z in enumerate(zs):
        current_point(cur, float(z), buf)
        vals[a] = buf
    out[:, 1:4] += np.where(wet[:, None], vals[inv], 0.0)


@numba.njit(cache=True)
def _direct_strips(kin_body, tab0, ramp, depth, g, rho, dt, stretching, cur, geo, out):
    """Direct summation at every sample for strips the FFT path cannot take (see module doc)."""
    tab = tab0.copy()
    st = np.zeros((geo.shape[0], 10))
    st_end = np.zeros((0, 11))
    geo_end = np.zeros((0, 13))
    for n in range(out.shape[0]):
        for j in range(tab.shape[1]):
            tab[1, j] = tab0[1, j] * ramp[n]
        morison_kinematics_kernel(kin_body, tab, depth, g, rho, n * dt, stretching, cur, geo, geo_end, st, st_end)
        for i in range(geo.shape[0]):
            for c in range(7):
                out[n, i, c] = st[i, 3 + c]


# ----------------------------------------------------------------------------- per-evaluation kernels
@numba.njit(cache=True)
def _weights(t, dt, n, wrap, order):
    """Indices i0..i3 and weights of the samples around t (linear: two non-zero weights)."""
    u = t / dt
    if not wrap:
        if u < 0.0:
            u = 0.0
        elif u > n - 1:
            u = n - 1.0
    i = int(math.floor(u))
    f = u - i
    if order == 3:
        f2 = f * f
        f3 = f2 * f
        w0 = 0.5 * (-f3 + 2.0 * f2 - f)
        w1 = 0.5 * (3.0 * f3 - 5.0 * f2 + 2.0)
        w2 = 0.5 * (-3.0 * f3 + 4.0 * f2 + f)
        w3 = 0.5 * (f3 - f2)
    else:
        w0 = 0.0
        w1 = 1.0 - f
        w2 = f
        w3 = 0.0
    i0 = i - 1
    i1 = i
    i2 = i + 1
    i3 = i + 2
    if wrap:
        i0 %= n
        i1 %= n
        i2 %= n
        i3 %= n
    else:
        i0 = min(max(i0, 0), n - 1)
        i1 = min(max(i1, 0), n - 1)
        i2 = min(max(i2, 0), n - 1)
        i3 = min(max(i3, 0), n - 1)
    return i0, i1, i2, i3, w0, w1, w2, w3


@numba.njit(cache=True)
def series_interp_row(t, dt, wrap, order, ser, out):
    """out (m,) = ser (n, m) interpolated at time t [s]."""
    n = ser.shape[0]
    i0, i1, i2, i3, w0, w1, w2, w3 = _weights(t, dt, n, wrap, order)
    for c in range(out.shape[0]):
        out[c] = w0 * ser[i0, c] + w1 * ser[i1, c] + w2 * ser[i2, c] + w3 * ser[i3, c]


@numba.njit(cache=True)
def series_kinematics(t, dt, wrap, order, kin_body, geo_el, geo_end, ser_el, ser_end, st_el, st_end):
    """Fill st_el / st_end (morison.py packed layouts) at time t from the sampled series at the rest
    pose kin_body: same content as morison_kinematics_kernel at that pose (module doc)."""
    n = ser_el.shape[0]
    i0, i1, i2, i3, w0, w1, w2, w3 = _weights(t, dt, n, wrap, order)
    for i in range(geo_el.shape[0]):
        p0 = geo_el[i, 0]
        p1 = geo_el[i, 1]
        p2 = geo_el[i, 2]
        cx, cy, cz = pose_point(kin_body, p0, p1, p2)
        frac = (w0 * ser_el[i0, i, 0] + w1 * ser_el[i1, i, 0] + w2 * ser_el[i2, i, 0]
                + w3 * ser_el[i3, i, 0])
        if frac > 1.0:
            frac = 1.0
        if frac <= 0.0:
            st_el[i, 0] = cx
            st_el[i, 1] = cy
            st_el[i, 2] = cz
            for c in range(3, 10):
                st_el[i, c] = 0.0
            continue
        if frac < 1.0:
            a0 = geo_el[i, 3]
            a1 = geo_el[i, 4]
            a2 = geo_el[i, 5]
            ex, ey, ez = pose_vector(kin_body, a0, a1, a2)
            if ez < 0.0:
                ex = -ex
                ey = -ey
                ez = -ez
            s = -0.5 * geo_el[i, 6] + 0.5 * frac * geo_el[i, 6]
            cx += s * ex
            cy += s * ey
            cz += s * ez
        st_el[i, 0] = cx
        st_el[i, 1] = cy
        st_el[i, 2] = cz
        st_el[i, 3] = frac
        for c in range(1, 7):
            st_el[i, 3 + c] = (w0 * ser_el[i0, i, c] + w1 * ser_el[i1, i, c] + w2 * ser_el[i2, i, c]
                               + w3 * ser_el[i3, i, c])
    for j in range(geo_end.shape[0]):
        p0 = geo_end[j, 0]
        p1 = geo_end[j, 1]
        p2 = geo_end[j, 2]
        st_end[j, 0], st_end[j, 1], st_end[j, 2] = pose_point(kin_body, p0, p1, p2)
        wet = (w0 * ser_end[i0, j, 0] + w1 * ser_end[i1, j, 0] + w2 * ser_end[i2, j, 0]
               + w3 * ser_end[i3, j, 0])
        if wet <= 0.0:
            for c in range(3, 11):
                st_end[j, c] = 0.0
            continue
        st_end[j, 3] = min(wet, 1.0)
        for c in range(1, 8):
            st_end[j, 3 + c] = (w0 * ser_end[i0, j, c] + w1 * ser_end[i1, j, c] + w2 * ser_end[i2, j, c]
                                + w3 * ser_end[i3, j, c])
