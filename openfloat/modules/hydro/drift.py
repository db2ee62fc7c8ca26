"""Second-order mean and slow-drift loads with Newman's approximation, as a per-step kernel.

The difference-frequency load of a wave train (components as in ``excitation.py``,
``eta = sum a_k cos(k_k . x - w_k t + phi_k)``) is

    F_i(t) = sum_j sum_k a_j a_k Re{ T_i(w_j, w_k) e^{i((w_j - w_k) t - (phi_j - phi_k)
                                                      - (k_j - k_k) . x)} }

with T the difference-frequency QTF. Newman (1974) replaces the off-diagonal QTF by the mean-drift
coefficients D_i(w) = T_i(w, w) on the diagonal (WAMIT ``.8``/``.9``/``.12d`` diagonal,
:func:`openfloat.io.wamit.read_wamit_drift`), which reduces the double sum to products of two
single sums (cost O(N) per step instead of O(N^2)). With z_j = a_j e^{i(w_j t - phi_j - k_j . x)}:

* ``"arithmetic"``: T_jk = (D_j + D_k)/2,  F = Re{ (sum_j D_j z_j) conj(sum_k z_k) }
* ``"geometric"`` (HydroDyn style): T_jk = sgn-weighted sqrt(|D_j D_k|),
  F = Re{ (sum_j sgn(D_j) sqrt|D_j| z_j) conj(sum_k sqrt|D_k| z_k) }, i.e. T_jk = sqrt|D_j D_k|
  when D_j, D_k share a sign, with that sign, and 0 when they differ.

Both give exactly the mean drift sum_j a_j^2 D_j and contain no sum-frequency terms. For waves from
several directions each component uses D at its own heading (the cross-directional QTF is then
also approximated). D is interpolated like the excitation (bilinear in frequency and heading),
ramped linearly to zero below the lowest tabulated frequency (drift vanishes for long waves) and
zero above the highest. The position (x, y) shifts the phases as for the first-order excitation.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba
import numpy as np

from openfloat.core.errors import DeckError
from openfloat.modules.hydro.excitation import _as_components, interpolate_transfer, \
    rotate_loads_z
from openfloat.modules.hydro.phasors import cos_sin

__all__ = ["NewmanDrift", "newman_drift_force", "newman_drift_force_phasor", "mean_drift"]


@numba.njit(cache=True)
def newman_drift_force(t, x, y, omega, kx, ky, amp, phase, P, Q, work, out):
    """Slow-drift load out (n,) = Re{ (sum_j P_j z_j) conj(sum_k Q_k z_k) }.

    z_j = amp_j exp(i (w_j t - phase_j - kx_j x - ky_j y)); P, Q (n_c, n) from
    :class:`NewmanDrift`; work (4, n) scratch.
    """
    n = out.shape[0]
    for i in range(n):
        work[0, i] = 0.0
        work[1, i] = 0.0
        work[2, i] = 0.0
        work[3, i] = 0.0
    for j in range(omega.shape[0]):
        th = omega[j] * t - phase[j] - kx[j] * x - ky[j] * y
        c = amp[j] * np.cos(th)
        s = amp[j] * np.sin(th)
        for i in range(n):
            work[0, i] += P[j, i] * c
            work[1, i] += P[j, i] * s
            work[2, i] += Q[j, i] * c
            work[3, i] += Q[j, i] * s
    for i in range(n):
        out[i] = work[0, i] * work[2, i] + work[1, i] * work[3, i]
    return out


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def newman_drift_force_phasor(t, x, y, omega, kx, ky, amp, phase, PT, QT, cs_work, work, out):
    """Same as :func:`newman_drift_force`, cos/sin from :func:`phasors.cos_sin`; PT, QT (n, n_c) the
    transposed P, Q (vectorized reductions; fastmath: reassociation and FMAs only); cs_work (3, >= n_c)."""
    nc = omega.shape[0]
    th = cs_work[0, :nc]
    cc = cs_work[1, :nc]
    ss = cs_work[2, :nc]
    for j in range(nc):
        th[j] = omega[j] * t - phase[j] - kx[j] * x - ky[j] * y
    cos_sin(th, cc, ss)
    for j in range(nc):
        cc[j] *= amp[j]
        ss[j] *= amp[j]
    for i in range(out.shape[0]):
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        a3 = 0.0
        for j in range(nc):
            a0 += PT[i, j] * cc[j]
            a1 += PT[i, j] * ss[j]
            a2 += QT[i, j] * cc[j]
            a3 += QT[i, j] * ss[j]
        work[0, i] = a0
        work[1, i] = a1
        work[2, i] = a2
        work[3, i] = a3
        out[i] = a0 * a2 + a1 * a3
    return out


def mean_drift(omega_tab, headings_tab, D_tab, *, omega, amplitude, heading):
    """Mean drift load (n,) = sum_j a_j^2 D(w_j, b_j) [N, N m]."""
    w = np.atleast_1d(np.asarray(omega, float))
    a = np.atleast_1d(np.asarray(amplitude, float))
    b = np.atleast_1d(np.asarray(heading, float)) * np.ones_like(w)
    D = interpolate_transfer(omega_tab, headings_tab, np.asarray(D_tab, float), w, b,
                             below="zero", what="mean-drift")
    return (a * a) @ D


@dataclass(frozen=True)
class NewmanDrift:
    """Precomputed Newman slow-drift model of a set of wave components."""

    omega: np.ndarray
    kx: np.ndarray
    ky: np.ndarray
    amp: np.ndarray
    phase: np.ndarray
    P: np.ndarray
    Q: np.ndarray
    yaw_ref: float = 0.0
    _work: np.ndarray = field(default=None, repr=False, compare=False)

    @classmethod
    def from_components(cls, omega_tab, headings_tab, D_tab, *, omega, amplitude, phase,
                        heading, wavenumber, method: str = "arithmetic",
                        yaw_ref: float = 0.0) -> "NewmanDrift":
        """D_tab (n_w, n_b, n) real mean-drift per unit amplitude squared [N/m^2, N m/m^2];
        components as in :class:`openfloat.modules.hydro.excitation.WaveExcitation`."""
        w, a, ph, b, k = _as_components(omega, amplitude, phase, heading, wavenumber)
        D = interpolate_transfer(omega_tab, headings_tab, np.asarray(D_tab, float), w,
                                 b - yaw_ref, below="zero", what="mean-drift")
        if method == "arithmetic":
            P, Q = D, np.ones_like(D)
        elif method == "geometric":
            r = np.sqrt(np.abs(D))
            P, Q = np.sign(D) * r, r
        else:
            raise DeckError("unknown Newman approximation", key="method", value=method,
                            expected="'arithmetic' or 'geometric'")
        n = D.shape[1]
        return cls(omega=w, kx=k * np.cos(b), ky=k * np.sin(b), amp=a, phase=ph,
                   P=np.ascontiguousarray(P), Q=np.ascontiguousarray(Q), yaw_ref=float(yaw_ref),
                   _work=np.zeros((4, n)))

    @property
    def n_dof(self) -> int:
        return self.P.shape[1]

    def force(self, t: float, x: float = 0.0, y: float = 0.0, out=None):
        """Mean + slow-drift load (n,) [N, N m] at time t with the reference point at (x, y).

        With ``yaw_ref`` the load is computed in the body frame and rotated to global.
        """
        out = np.zeros(self.n_dof) if out is None else out
        newman_drift_force(float(t), float(x), float(y), self.omega, self.kx, self.ky, self.amp,
                           self.phase, self.P, self.Q, self._work, out)
        if self.yaw_ref:
            out[:] = rotate_loads_z(out, self.yaw_ref)
        return out
