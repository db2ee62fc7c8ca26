"""Wet modes (openfloat.analysis.wet_modes): A(w), B(w) at each mode's own frequency, n > 6 DOFs
through a platform load-port Jacobian, against independent root finding of det(K - w^2 M(w)) = 0."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from openfloat.analysis.frequency_domain import HydroCoefficients
from openfloat.analysis.wet_modes import wet_modes, wet_modes_of_linear_model
from openfloat.glue.linearize import LinearModel, OperatingPoint

W_TAB = np.linspace(0.02, 12.0, 600)


def _hydro(a0, a1, b=0.0, a_inf=None):
    """Surge added mass A11 = a0 + a1 w (other DOFs 1 kg), damping B11 = b; A_inf given or the table end."""
    A = np.zeros((W_TAB.size, 6, 6))
    B = np.zeros((W_TAB.size, 6, 6))
    for i in range(6):
        A[:, i, i] = 1.0
    A[:, 0, 0] = a0 + a1 * W_TAB
    B[:, 0, 0] = b
    Ainf = A[-1].copy()
    if a_inf is not None:
        Ainf[0, 0] = a_inf
    return HydroCoefficients(W_TAB, A, B, Ainf, None, None, None, True)


def _two_dof():
    """Platform surge q1 with a tower tip DOF q2 (relative); the platform point moves with q1 + 0.2 q2."""
    m1, m2, k1, k2 = 8.0e6, 4.0e5, 2.0e5, 4.0e6
    M0 = np.array([[m1 + m2, m2], [m2, m2]])
    K = np.diag([k1, k2])
    J = np.zeros((6, 2))
    J[0] = [1.0, 0.2]
    return M0, K, J


def test_two_dof_wet_frequencies_are_roots_of_the_frequency_dependent_determinant():
    M0, K, J = _two_dof()
    hyd = _hydro(9.0e6, 2.0e7)

    def det(w):
        Mw = M0 + J.T @ hyd.added_mass(w)[0] @ J
        return np.linalg.det(K - w**2 * Mw)

    modes = wet_modes(M0, K, np.zeros((2, 2)), hyd, J=J, labels=("PtfmSurge", "TwFA1"))
    assert len(modes) == 2
    # independent: sign changes of det on a fine grid, refined by brentq
    grid = np.linspace(0.01, 12.0, 20000)
    d = np.array([det(w) for w in grid])
    roots = [brentq(det, grid[i], grid[i + 1], xtol=1e-14) for i in np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))]
    assert len(roots) == 2
    for m, w in zip(modes, roots):
        assert m.frequency_hz == pytest.approx(w / (2 * math.pi), rel=1e-7)
        assert m.converged and m.iterations >= 2 and m.added_mass == "A(w_n)"
    assert modes[0].label == "PtfmSurge" and modes[1].label == "TwFA1"
    # the iteration matters: the A_inf (table end) estimate of the surge mode is far off
    w_inf = math.sqrt(K[0, 0] / (M0[0, 0] + hyd.A_inf[0, 0]))
    assert abs(modes[0].frequency_hz * 2 * math.pi / w_inf - 1.0) > 0.5


def test_single_dof_damping_at_own_frequency():
    """1 DOF: w_n^2 = k / (m + a(w_n)), zeta = (b + c) / (2 w_n (m + a(w_n))) (exact for frozen coefficients)."""
    m, k, c, b = 1.0e6, 9.0e6, 4.0e4, 6.0e4
    hyd = _hydro(4.0e5, 2.0e5, b=b)
    M0 = np.eye(6)
    K = np.eye(6)
    D = np.zeros((6, 6))
    M0[0, 0], K[0, 0], D[0, 0] = m, k, c
    en = np.zeros(6, bool)
    en[0] = True
    (mode,) = wet_modes(M0, K, D, hyd, enabled=en)
    w = brentq(lambda w: w**2 * (m + 4.0e5 + 2.0e5 * w) - k, 0.1, 10.0, xtol=1e-14)
    assert mode.frequency_hz == pytest.approx(w / (2 * math.pi), rel=1e-8)
    assert mode.damping_ratio == pytest.approx((b + c) / (2 * w * (m + 4.0e5 + 2.0e5 * w)), rel=1e-8)


def test_linear_model_wrapper_removes_a_inf_from_the_effective_mass():
    """LinearModel.M_eff holds A_inf (the glue's mass matrix): the wrapper replaces it by A(w_n)."""
    M0, K, J = _two_dof()
    hyd = _hydro(9.0e6, 2.0e7, a_inf=7.0e6)
    M_eff = M0 + J.T @ hyd.A_inf @ J
    n = 2
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -np.linalg.solve(M_eff, K)
    op = OperatingPoint(np.zeros(2 * n), np.zeros(6), np.zeros(n), 0.0, 0)
    lin = LinearModel(A, np.zeros((2 * n, 6)), np.zeros((0, 2 * n)), np.zeros((0, 6)), M_eff, M0, op,
                      ("PtfmSurge", "TwFA1", "v1", "v2"), enabled=np.ones(n, bool), J_load=J)
    got = wet_modes_of_linear_model(lin, hyd, a_inf_in_mass=True)
    ref = wet_modes(M0, K, np.zeros((2, 2)), hyd, J=J)
    for a, b in zip(got, ref):
        assert a.frequency_hz == pytest.approx(b.frequency_hz, rel=1e-9)
    assert got[0].label == "surge"


def test_overdamped_dof_is_reported_not_dropped():
    """Surge oscillates, heave is overdamped (zeta = 2): both are returned, heave at A_inf with zeta 1."""
    hyd = _hydro(4.0e5, 2.0e5)
    M0, K, D = np.eye(6), np.eye(6), np.zeros((6, 6))
    M0[0, 0], K[0, 0] = 1.0e6, 9.0e6
    M0[2, 2], K[2, 2] = 1.0e6, 1.0e6
    D[2, 2] = 2 * 2.0 * math.sqrt(K[2, 2] * (M0[2, 2] + 1.0))
    en = np.zeros(6, bool)
    en[[0, 2]] = True
    modes = wet_modes(M0, K, D, hyd, enabled=en, labels=("surge", "sway", "heave", "roll", "pitch", "yaw"))
    heave = [m for m in modes if m.label == "heave"]
    assert len(heave) == 2 and all(m.damping_ratio == 1.0 and m.added_mass == "A_inf" for m in heave)
    # the two real eigenvalues of the overdamped heave: their product is k / m
    assert heave[0].eigenvalue.real * heave[1].eigenvalue.real == pytest.approx(K[2, 2] / (M0[2, 2] + 1.0), rel=1e-9)
    assert [m.label for m in modes].count("surge") == 1


def _symmetric_hydro():
    """Axisymmetric hull: surge = sway, roll = pitch, surge-pitch / sway-roll coupled, all varying with w."""
    A = np.zeros((W_TAB.size, 6, 6))
    for i in range(6):
        A[:, i, i] = 1.0
    A[:, 0, 0] = A[:, 1, 1] = 9.0e6 + 2.0e7 * W_TAB
    A[:, 3, 3] = A[:, 4, 4] = 2.0e9 - 1.0e8 * W_TAB
    A[:, 0, 4] = A[:, 4, 0] = -5.0e7 * (1 + 0.3 * W_TAB)
    A[:, 1, 3] = A[:, 3, 1] = 5.0e7 * (1 + 0.3 * W_TAB)
    return HydroCoefficients(W_TAB, A, np.zeros_like(A), A[-1].copy(), None, None, None, True)


def test_degenerate_pairs_and_mixed_units():
    """Symmetric platform, centre of mass 20 m below the reference point: surge/sway and pitch/roll
    are degenerate pairs and the pitch mode is mostly surge in metres. Every mode must be found once,
    labelled by its own DOF, at the roots of det(K - w^2 M(w)) of the surge-pitch block (the tracking
    uses the M(w)-weighted MAC and resolves each degenerate pair onto its starting shapes)."""
    m, inertia, h = 1.0e7, 1.0e10, -20.0
    M0, K = np.eye(6), np.eye(6)
    M0[np.ix_([0, 4], [0, 4])] = [[m, m * h], [m * h, inertia]]
    M0[np.ix_([1, 3], [1, 3])] = [[m, -m * h], [-m * h, inertia]]
    K[0, 0] = K[1, 1] = 1.0e5
    K[3, 3] = K[4, 4] = 5.0e9
    en = np.zeros(6, bool)
    en[[0, 1, 3, 4]] = True
    hyd = _symmetric_hydro()
    modes = wet_modes(M0, K, np.zeros((6, 6)), hyd, enabled=en, labels=("surge", "sway", "heave", "roll", "pitch", "yaw"))
    assert sorted(md.label for md in modes) == ["pitch", "roll", "surge", "sway"]
    assert all(md.converged for md in modes)

    def det(w):
        Mw = (M0 + hyd.added_mass(w)[0])[np.ix_([0, 4], [0, 4])]
        return np.linalg.det(K[np.ix_([0, 4], [0, 4])] - w**2 * Mw)

    grid = np.linspace(0.01, 3.0, 30000)
    d = np.array([det(w) for w in grid])
    roots = [brentq(det, grid[i], grid[i + 1], xtol=1e-14) / (2 * math.pi)
             for i in np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))]
    assert len(roots) == 2
    by = {md.label: md.frequency_hz for md in modes}
    for lab, f in (("surge", roots[0]), ("sway", roots[0]), ("pitch", roots[1]), ("roll", roots[1])):
        assert by[lab] == pytest.approx(f, rel=1e-7), lab
    pitch = next(md for md in modes if md.label == "pitch")
    assert abs(pitch.shape[0]) > 5 * abs(pitch.shape[4])          # mostly surge in metres
