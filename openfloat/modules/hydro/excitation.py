"""First-order wave excitation from WAMIT transfer functions, as a per-step numba kernel.

Wave convention (the sea-state module provides the components)::

    eta(x, y, t) = sum_k a_k cos( k_k (x cos b_k + y sin b_k) - w_k t + phi_k )

a_k [m] amplitude, w_k [rad/s], phi_k [rad], b_k [rad] direction the component travels to
(counter-clockwise from +x, same as WAMIT's BETA), k_k [1/m] wavenumber (from the dispersion relation
at the site depth, which must be the depth of the WAMIT run). In WAMIT's complex notation
(``Re{Z e^{+i w t}}``) component k has the elevation amplitude ``a_k e^{-i phi_k}`` at the origin,
so with the WAMIT excitation X(w, b) per unit amplitude::

    F_i(t; x, y) = Re sum_k  c_ik  e^{i (w_k t - k_k (x cos b_k + y sin b_k))},
    c_ik = a_k e^{-i phi_k} X_i(w_k, b_k)

(x, y) is the horizontal position of the body reference point: a horizontal translation of the
body over a flat sea bed only shifts the phase of the incident wave, so evaluating at the
displaced position is exact for translations (HydroDyn ExctnDisp = 1); forces and moments are
about the displaced reference point, axes parallel to the global ones. A constant reference yaw
``yaw_ref`` (HydroDyn PtfmRefY) is handled at set-up: the table is read at the relative heading
b - yaw_ref and the body-frame loads are rotated back to the global frame.

Interpolation of X: bilinear on real and imaginary parts in frequency and heading; the heading
axis is periodic when the table spans a full circle; below the lowest tabulated frequency X is
held at its first value; above the highest it is zero (the component is dropped, as HydroDyn
does). Headings outside a partial table are an error.

The complex coefficients are computed once (:meth:`WaveExcitation.from_components`); the per-step
cost is one cos/sin pair per component and 2 n multiply-adds. :func:`excitation_force_phasor` (used in
the time loop) takes the cos/sin pairs from the vectorized fdlibm kernel of ``phasors.py`` (same values
as libm to ~2e-16, ~6x cheaper); :func:`excitation_force` is the same sum through libm (reference).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from openfloat.core.errors import DeckError
from openfloat.modules.hydro.phasors import cos_sin

__all__ = ["interpolate_transfer", "WaveExcitation", "excitation_force", "excitation_force_phasor",
           "excitation_time_series", "rotate_loads_z"]

TWO_PI = 2.0 * np.pi


def _as_components(omega, amplitude, phase, heading, wavenumber):
    arrs = [np.atleast_1d(np.asarray(a, float)) for a in (omega, amplitude, phase, heading,
                                                            wavenumber)]
    n = max(a.size for a in arrs)
    out = []
    for name, a in zip(("omega", "amplitude", "phase", "heading", "wavenumber"), arrs):
        if a.size == 1:
            a = np.full(n, a[0])
        if a.size != n or a.ndim != 1:
            raise DeckError("wave component arrays must have the same length", key=name,
                            value=a.shape, expected=f"({n},)")
        if not np.all(np.isfinite(a)):
            raise DeckError("wave component values must be finite", key=name)
        out.append(a)
    if np.any(out[0] < 0) or np.any(out[4] < 0):
        raise DeckError("wave frequencies and wavenumbers must be >= 0", key="omega")
    return out


def _heading_weights(table, beta, what="excitation"):
    """Indices (i0, i1) and weight w1 for linear interpolation of each heading in beta."""
    table = np.asarray(table, float)
    nb = table.size
    if nb == 1:
        d = (beta - table[0] + np.pi) % TWO_PI - np.pi
        if np.any(np.abs(d) > 1e-6):
            raise DeckError(f"the {what} table has the single heading "
                            f"{np.rad2deg(table[0]):.6g} deg", key="heading",
                            value=np.rad2deg(beta[np.abs(d) > 1e-6][:3]),
                            expected="the tabulated heading")
        z = np.zeros(beta.size, np.int64)
        return z, z, np.zeros(beta.size)
    span = table[-1] - table[0]
    # periodic when the wrap-around gap is no larger than the largest interior spacing
    periodic = span >= TWO_PI - 1e-6 or (TWO_PI - span) <= np.diff(table).max() + 1e-6
    if periodic:
        # drop the duplicated end point (e.g. -180 and +180) and wrap
        base = table[:-1] if abs(span - TWO_PI) < 1e-6 else table
        b = table[0] + (beta - table[0]) % TWO_PI
        ext = np.concatenate([base, [base[0] + TWO_PI]])
        i1 = np.clip(np.searchsorted(ext, b, side="right"), 1, ext.size - 1)
        i0 = i1 - 1
        w1 = (b - ext[i0]) / (ext[i1] - ext[i0])
        i1 = np.where(i1 == ext.size - 1, 0, i1)
        return i0, i1, w1
    # partial table: allow wrapping by 2 pi into the range
    b = beta.copy()
    for shift in (-TWO_PI, TWO_PI):
        m = (b < table[0] - 1e-9) | (b > table[-1] + 1e-9)
        b = np.where(m & (b + shift >= table[0] - 1e-9) & (b + shift <= table[-1] + 1e-9),
                     b + shift, b)
    bad = (b < table[0] - 1e-6) | (b > table[-1] + 1e-6)
    if np.any(bad):
        raise DeckError(f"wave heading outside the {what} table", key="heading",
                        value=np.rad2deg(beta[bad][:3]),
                        expected=f"{np.rad2deg(table[0]):.6g} .. {np.rad2deg(table[-1]):.6g} deg")
    b = np.clip(b, table[0], table[-1])
    i1 = np.clip(np.searchsorted(table, b, side="right"), 1, nb - 1)
    i0 = i1 - 1
    w1 = (b - table[i0]) / (table[i1] - table[i0])
    return i0, i1, w1


def interpolate_transfer(omega_tab, headings_tab, T_tab, omega, heading, *,
                         below: str = "hold", what: str = "excitation"):
    """Interpolate a transfer table T_tab (n_w, n_b, n) at component (omega, heading) pairs.

    Bilinear in (omega, heading) on the (complex or real) values; heading periodic if the
    table covers the full circle (with or without the duplicated end point). ``below="hold"`` keeps the first tabulated value for omega below the
    table, ``"zero"`` ramps linearly to zero at omega = 0. Above the table: zero.
    Returns (n_c, n) of T_tab's dtype.
    """
    w_tab = np.asarray(omega_tab, float)
    T_tab = np.asarray(T_tab)
    omega = np.atleast_1d(np.asarray(omega, float))
    heading = np.atleast_1d(np.asarray(heading, float))
    if T_tab.ndim != 3 or T_tab.shape[0] != w_tab.size or T_tab.shape[1] != np.size(headings_tab):
        raise DeckError(f"{what} table shape mismatch", value=T_tab.shape)
    j0, j1, wb = _heading_weights(headings_tab, heading, what)
    # frequency weights
    nw = w_tab.size
    if nw == 1:
        k0 = k1 = np.zeros(omega.size, np.int64)
        ww = np.zeros(omega.size)
    else:
        k1 = np.clip(np.searchsorted(w_tab, omega, side="right"), 1, nw - 1)
        k0 = k1 - 1
        ww = np.clip((omega - w_tab[k0]) / (w_tab[k1] - w_tab[k0]), 0.0, 1.0)
    T = ((1 - ww)[:, None] * ((1 - wb)[:, None] * T_tab[k0, j0] + wb[:, None] * T_tab[k0, j1])
         + ww[:, None] * ((1 - wb)[:, None] * T_tab[k1, j0] + wb[:, None] * T_tab[k1, j1]))
    low = omega < w_tab[0]
    if below == "zero":
        T[low] *= (omega[low] / w_tab[0])[:, None]
    elif below != "hold":
        raise DeckError("unknown low-frequency rule", key="below", value=below,
                        expected="'hold' or 'zero'")
    T[omega > w_tab[-1] * (1 + 1e-9)] = 0.0
    return T


def rotate_loads_z(F, psi):
    """Rotate body-frame loads (..., 6k) about z by psi [rad] into the global frame."""
    F = np.array(F, copy=True)
    c, s = np.cos(psi), np.sin(psi)
    for b in range(F.shape[-1] // 6):
        for o in (0, 3):
            i = 6 * b + o
            fx, fy = F[..., i].copy(), F[..., i + 1].copy()
            F[..., i] = c * fx - s * fy
            F[..., i + 1] = s * fx + c * fy
    return F


@numba.njit(cache=True)
def excitation_force(t, x, y, omega, kx, ky, c_re, c_im, out):
    """out_i = sum_k Re{ c_ik e^{i (w_k t - kx_k x - ky_k y)} }  [N, N m].

    omega, kx, ky (n_c,); c_re, c_im (n_c, n); out (n,) filled in place.
    """
    n = out.shape[0]
    for i in range(n):
        out[i] = 0.0
    for k in range(omega.shape[0]):
        th = omega[k] * t - kx[k] * x - ky[k] * y
        c = np.cos(th)
        s = np.sin(th)
        for i in range(n):
            out[i] += c_re[k, i] * c - c_im[k, i] * s
    return out


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def excitation_force_phasor(t, x, y, omega, kx, ky, c_reT, c_imT, work, out):
    """Same sum as :func:`excitation_force`, cos/sin from :func:`phasors.cos_sin`; coefficients
    transposed, c_reT, c_imT (n, n_c) contiguous, so each load component is one vectorized reduction
    (fastmath: reassociation of that sum and FMAs only; work (3, >= n_c) scratch)."""
    nc = omega.shape[0]
    th = work[0, :nc]
    c = work[1, :nc]
    s = work[2, :nc]
    for k in range(nc):
        th[k] = omega[k] * t - kx[k] * x - ky[k] * y
    cos_sin(th, c, s)
    for i in range(out.shape[0]):
        acc = 0.0
        for k in range(nc):
            acc += c_reT[i, k] * c[k] - c_imT[i, k] * s[k]
        out[i] = acc
    return out


@numba.njit(cache=True)
def excitation_time_series(times, x, y, omega, kx, ky, c_re, c_im, out):
    """Fill out (nt, n) with the excitation at each time for a fixed position (x, y)."""
    for m in range(times.shape[0]):
        excitation_force(times[m], x, y, omega, kx, ky, c_re, c_im, out[m])
    return out


@dataclass(frozen=True)
class WaveExcitation:
    """Precomputed first-order excitation of a set of wave components (see module docstring)."""

    omega: np.ndarray
    kx: np.ndarray
    ky: np.ndarray
    c_re: np.ndarray
    c_im: np.ndarray

    @classmethod
    def from_components(cls, omega_tab, headings_tab, X_tab, *, omega, amplitude, phase,
                        heading, wavenumber, yaw_ref: float = 0.0) -> "WaveExcitation":
        """Build from a WAMIT table (omega_tab [rad/s], headings_tab [rad], X_tab (n_w, n_b, n)
        complex per unit amplitude) and wave components (arrays, SI, see module docstring)."""
        w, a, ph, b, k = _as_components(omega, amplitude, phase, heading, wavenumber)
        X = interpolate_transfer(omega_tab, headings_tab, X_tab, w, b - yaw_ref)
        c = (a * np.exp(-1j * ph))[:, None] * X
        if yaw_ref:
            c = rotate_loads_z(c, yaw_ref)
        return cls(omega=w, kx=k * np.cos(b), ky=k * np.sin(b),
                   c_re=np.ascontiguousarray(c.real), c_im=np.ascontiguousarray(c.imag))

    @property
    def n_dof(self) -> int:
        return self.c_re.shape[1]

    def force(self, t: float, x: float = 0.0, y: float = 0.0, out=None):
        """Excitation load (n,) at time t [s] with the reference point at (x, y) [m]."""
        out = np.zeros(self.n_dof) if out is None else out
        return excitation_force(float(t), float(x), float(y), self.omega, self.kx, self.ky,
                                self.c_re, self.c_im, out)

    def time_series(self, times, x: float = 0.0, y: float = 0.0):
        times = np.ascontiguousarray(times, dtype=float)
        out = np.zeros((times.size, self.n_dof))
        return excitation_time_series(times, float(x), float(y), self.omega, self.kx, self.ky,
                                      self.c_re, self.c_im, out)
