"""Mean wave drift from Capytaine's Kochin functions: the far-field momentum formula (Maruo 1960, Newman 1967).

Conventions: Capytaine's, time factor e^{-i w t}, unit incident amplitude, incident potential
phi_0 = -i g/w cosh(k(z+h))/cosh(kh) e^{i k (x cos b + y sin b)} (phase at the global origin), radiation
potentials per unit *motion* amplitude, Kochin function of a source strength sigma on the hull (and lid)

    H(theta) = 1/(4 pi) int sigma(xi) cosh(k(zeta+h))/cosh(kh) e^{-i k (xi cos theta + eta sin theta)} dS

(``capytaine.post_pro.kochin.compute_kochin`` about the origin). The far field of Capytaine's Green function
G = -1/(4 pi) (1/r + ...) is G ~ -(i/2) k/(2 n tanh kh) cosh(k(z+h)) cosh(k(zeta+h))/cosh^2(kh) H_0^(1)(k R)
(Wehausen & Laitone 1960, eq. 13.18; deep water: -(i k/2) e^{k(z+zeta)} H_0^(1)), so the scattered and
radiated free-surface elevation (eta = i w phi / g) at large r is

    eta_s ~ f(theta) sqrt(2 / (pi k r)) e^{i (k r - pi/4)},   f = (2 pi w k' / g) H_tot,   k' = k / (2 n tanh kh)

with n = c_g / c = (1 + 2kh / sinh 2kh) / 2 and H_tot = H_diffraction + sum_j xi_j H_radiation,j (xi the motion
RAOs). The balance of the mean horizontal momentum and of the mean angular momentum about z through a
vertical cylinder at infinity (the incident wave written by stationary phase as outgoing at theta = b and
incoming at theta = b + pi) gives per unit wave amplitude squared

    F_x = -(rho g n / (pi k))   [ 2 pi cos b Re f(b) + int_0^2pi |f|^2 cos theta dtheta ]
    F_y = -(rho g n / (pi k))   [ 2 pi sin b Re f(b) + int_0^2pi |f|^2 sin theta dtheta ]
    M_z = -(rho g n / (pi k^2)) [ 2 pi Im f'(b)      + int_0^2pi Im(conj(f) f') dtheta ]      (about the origin)

(Maruo 1960; Newman 1967, J. Ship Res. 11; Mei, Stiassnie & Yue 2005, sec. 7.x). These forms need no energy
conservation, so they hold with external damping too; without absorption the optical theorem
int |f|^2 dtheta = -2 pi Re f(b) turns F_x into Maruo's int |f|^2 (cos b - cos theta) dtheta form. In deep water
they equal ``capytaine.post_pro.mean_drift_force.far_field_mean_drift_force`` term by term.
Only the horizontal modes (surge, sway, yaw) follow from the far field; heave, roll and pitch drift are
not given (zero in the table).

theta: a uniform periodic grid (trapezoidal rule, spectrally accurate for the periodic integrands),
f'(theta) by FFT differentiation, f(b) and f'(b) by trigonometric interpolation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from openfloat.core.errors import DeckError

__all__ = ["KochinTable", "n_theta_for", "motion_raos", "far_field_drift", "drift_from_kochin",
           "gravity_stiffness"]


@dataclass
class KochinTable:
    """Kochin functions of a hull (Capytaine normalization, about the global origin).

    omega (n_w,), k (n_w,) wavenumbers, depth (n_w,) water depth each frequency was solved in (inf: deep),
    headings (n_b,) [rad], theta (n_t,) uniform on [0, 2 pi), H_diff (n_w, n_b, n_t) per unit incident
    amplitude, H_rad (n_w, 6, n_t) per unit motion amplitude of each rigid-body mode about the reference point.
    """

    omega: np.ndarray
    k: np.ndarray
    depth: np.ndarray
    headings: np.ndarray
    theta: np.ndarray
    H_diff: np.ndarray
    H_rad: np.ndarray


def n_theta_for(k_max: float, r_max: float) -> int:
    """Odd number of theta points resolving the angular content of the far field of a body within radius
    r_max of the origin (Fourier orders up to ~ k r_max + 20), between 65 and 721."""
    n = 2 * int(math.ceil(k_max * r_max)) + 41
    n = min(max(n, 65), 721)
    return n if n % 2 else n + 1


def gravity_stiffness(mass_matrix: np.ndarray, g: float) -> np.ndarray:
    """Body-weight restoring about the reference point (the terms WAMIT's .hst / C_hst exclude):
    C44 = C55 = -m g z_G, C46 = m g x_G, C56 = m g y_G, the centre of mass from the rigid-body mass matrix
    (M[0,4] = m z_G, M[1,5] = m x_G, M[2,3] = m y_G)."""
    M = np.asarray(mass_matrix, float)
    m = M[0, 0]
    C = np.zeros((6, 6))
    if m <= 0:
        return C
    xg, yg, zg = M[1, 5] / m, M[2, 3] / m, M[0, 4] / m
    C[3, 3] = C[4, 4] = -m * g * zg
    C[3, 5] = m * g * xg
    C[4, 5] = m * g * yg
    return C


def motion_raos(omega, A, B, F, mass_matrix, stiffness, damping=None):
    """Rigid-body motion RAOs xi (n_w, n_b, 6), e^{-i w t} convention:
    [-w^2 (M + A(w)) - i w (B(w) + B_ext) + C] xi = F(w, b); F (n_w, n_b, 6) the excitation per unit amplitude
    in the same convention (Capytaine's; = conj of WAMIT's), C the total restoring (hydrostatic + weight +
    mooring/tendons)."""
    omega = np.asarray(omega, float)
    M = np.asarray(mass_matrix, float)
    Bx = np.zeros((6, 6)) if damping is None else np.asarray(damping, float)
    xi = np.empty(F.shape, complex)
    for i, w in enumerate(omega):
        Z = -w * w * (M + A[i]) - 1j * w * (B[i] + Bx) + stiffness
        xi[i] = np.linalg.solve(Z, F[i].T).T
    return xi


def _trig_eval(c, m, beta):
    """Trigonometric interpolant sum_m c_m e^{i m beta} and its derivative; c (..., n_t) FFT/n_t."""
    e = np.exp(1j * m * beta)
    return (c * e).sum(-1), (c * (1j * m) * e).sum(-1)


def far_field_drift(H_tot, theta, *, omega, k, depth, beta, rho, g):
    """(F_x, F_y, M_z) per unit amplitude squared from the total Kochin function H_tot (..., n_t) on the
    uniform grid theta of one frequency (wavenumber k, depth, inf = deep) and heading beta (module docstring)."""
    n_t = theta.size
    if math.isfinite(depth):
        kh = k * depth
        n = 0.5 * (1.0 + 2.0 * kh / math.sinh(2.0 * kh)) if kh < 350 else 0.5
        th = math.tanh(kh)
    else:
        n, th = 0.5, 1.0
    kp = k / (2.0 * n * th)
    f = (2.0 * math.pi * omega * kp / g) * H_tot
    c = np.fft.fft(f, axis=-1) / n_t
    m = np.fft.fftfreq(n_t, 1.0 / n_t)
    fp = np.fft.ifft(c * (1j * m), axis=-1) * n_t
    fb, fpb = _trig_eval(c, m, beta - theta[0])
    dth = 2.0 * math.pi / n_t
    a2 = np.abs(f) ** 2
    cf = rho * g * n / (math.pi * k)
    Fx = -cf * (2.0 * math.pi * math.cos(beta) * fb.real + dth * (a2 * np.cos(theta)).sum(-1))
    Fy = -cf * (2.0 * math.pi * math.sin(beta) * fb.real + dth * (a2 * np.sin(theta)).sum(-1))
    Mz = -(cf / k) * (2.0 * math.pi * fpb.imag + dth * (np.conj(f) * fp).imag.sum(-1))
    return Fx, Fy, Mz


def drift_from_kochin(kt: KochinTable, *, rho: float, g: float, xi=None, reference_point=(0.0, 0.0)):
    """Mean-drift table D (n_w, n_b, 6) [N/m^2, N m/m^2] (WAMIT .12d diagonal conventions, real, per unit
    amplitude squared; surge, sway and yaw about the reference point (x, y); heave/roll/pitch 0).

    xi (n_w, n_b, 6): motion RAOs (Capytaine convention) or None for the fixed body.
    """
    n_w, n_b = kt.H_diff.shape[:2]
    D = np.zeros((n_w, n_b, 6))
    px, py = float(reference_point[0]), float(reference_point[1])
    for i in range(n_w):
        for j in range(n_b):
            H = kt.H_diff[i, j].copy()
            if xi is not None:
                H = H + xi[i, j] @ kt.H_rad[i]
            if not np.all(np.isfinite(H)):
                raise DeckError("non-finite Kochin function (Capytaine)", key="hydro.drift",
                                value=float(kt.omega[i]))
            Fx, Fy, Mz = far_field_drift(H, kt.theta, omega=float(kt.omega[i]), k=float(kt.k[i]),
                                         depth=float(kt.depth[i]), beta=float(kt.headings[j]), rho=rho, g=g)
            D[i, j, 0] = Fx
            D[i, j, 1] = Fy
            D[i, j, 5] = Mz - (px * Fy - py * Fx)
    return D
