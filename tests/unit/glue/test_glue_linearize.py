"""Linearisation of the coupled model vs analytic linear systems, tendon statics and the
multi-blade coordinate transform on a synthetic rotating 3-blade system."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp
from scipy.linalg import eig, expm

from openfloat.glue.linearize import (
    linearize,
    mbc_matrices,
    mbc_state_space,
    modal_analysis,
    modes_to_json,
    static_equilibrium,
    thrust_load,
)
from openfloat.glue.simulation import Simulation
from openfloat.io.deck import load_deck

G = 9.81
MASS = 2.0e6
INERTIA = [4.0e9, 5.0e9, 3.0e9]


def _spring_deck(tmp_path, K, B, added=None, name="lin"):
    """Rigid body (mass at the reference point) on additional linear springs/dampers, weight balanced."""
    am = np.zeros((6, 6)) if added is None else np.asarray(added)
    deck = {
        "openfloat": 1, "name": name,
        "simulation": {"dt": 0.01, "t_max": 1.0},
        "environment": {"gravity": G, "water_depth": 100.0},
        "structure": {"bodies": [{"name": "body", "mass": MASS, "cm": [0.0, 0.0, 0.0], "inertia": INERTIA}]},
        "hydro": {"displaced_volume": 0.0, "cob_xy": [0.0, 0.0], "hydrostatics": "none", "added_mass": "none",
                  "radiation": {"method": "none"},
                  "additional": {"preload": [0, 0, MASS * G, 0, 0, 0],
                                 "linear_stiffness": np.asarray(K, float).tolist(),
                                 "linear_damping": np.asarray(B, float).tolist(),
                                 "added_mass": am.tolist()}},
    }
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(deck, sort_keys=False))
    return Simulation(load_deck(path))


M_RIGID = np.diag([MASS, MASS, MASS] + INERTIA)
K_DIAG = np.array([1.0e5, 2.0e5, 8.0e6, 3.0e9, 4.0e9, 5.0e8])


def test_uncoupled_frequencies_damping_labels_match_analytic(tmp_path):
    zeta = np.array([0.01, 0.02, 0.05, 0.03, 0.04, 0.1])
    A_add = np.diag([1.0e6, 1.0e6, 0.5e6, 1e9, 1e9, 0.0])
    M = M_RIGID + A_add
    Bd = 2 * zeta * np.sqrt(K_DIAG * np.diag(M))
    sim = _spring_deck(tmp_path, np.diag(K_DIAG), np.diag(Bd), A_add)
    lin = linearize(sim)
    np.testing.assert_allclose(lin.M_eff, M, rtol=1e-12, atol=1e-6)
    modes = modal_analysis(lin)
    assert len(modes) == 6
    wn = np.sqrt(K_DIAG / np.diag(M))
    names = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    for m in modes:
        i = names.index(m.label)
        assert m.frequency_hz == pytest.approx(wn[i] / (2 * math.pi), rel=1e-6)
        assert m.damping_ratio == pytest.approx(zeta[i], rel=1e-6)
        assert m.participation[m.label] == pytest.approx(1.0, abs=1e-9)
        assert m.damped_frequency_hz == pytest.approx(m.frequency_hz * math.sqrt(1 - zeta[i] ** 2), rel=1e-6)
    # stiffness and damping recovered from A
    np.testing.assert_allclose(lin.stiffness, np.diag(K_DIAG), rtol=1e-6, atol=1e-3 * K_DIAG.min())
    np.testing.assert_allclose(lin.damping, np.diag(Bd), rtol=1e-6, atol=1e-6 * Bd.min())
    # B = [0; M_eff^-1] for the load at the reference point
    np.testing.assert_allclose(lin.B[6:] @ M, np.eye(6), atol=1e-10)
    assert not lin.B[:6].any()


def test_coupled_stiffness_eigenvalues_match_generalised_eigenproblem(tmp_path):
    K = np.diag(K_DIAG)
    K[0, 4] = K[4, 0] = -2.0e6      # surge-pitch coupling
    K[1, 3] = K[3, 1] = 1.5e6
    sim = _spring_deck(tmp_path, K, np.zeros((6, 6)))
    lin = linearize(sim)
    lam = np.sort(np.real(eig(K, M_RIGID, right=False)))
    f_exact = np.sqrt(lam) / (2 * math.pi)
    f = np.array([m.frequency_hz for m in modal_analysis(lin)])
    np.testing.assert_allclose(np.sort(f), f_exact, rtol=1e-6)


def test_static_offset_under_external_load_is_k_inverse_f(tmp_path):
    sim = _spring_deck(tmp_path, np.diag(K_DIAG), np.zeros((6, 6)))
    F = np.array([3.0e5, -1.0e5, 2.0e5, 1.0e7, -2.0e7, 5.0e6])
    op = static_equilibrium(sim, external_load=F)
    np.testing.assert_allclose(op.offset, F / K_DIAG, rtol=1e-6, atol=1e-12)
    assert op.residual < 1e-3


def test_disabled_dofs_are_excluded(tmp_path):
    sim = _spring_deck(tmp_path, np.diag(K_DIAG), np.zeros((6, 6)))
    sim.structure.p.enabled[:] = [True, False, True, False, False, False]
    modes = modal_analysis(linearize(sim))
    assert sorted(m.label for m in modes) == ["heave", "surge"]


def test_modes_json_format(tmp_path):
    sim = _spring_deck(tmp_path, np.diag(K_DIAG), np.zeros((6, 6)))
    data = json.loads(modes_to_json(modal_analysis(linearize(sim))))
    assert len(data) == 6
    assert all(set(d) == {"frequency_hz", "damping_ratio", "label"} for d in data)
    assert [d["frequency_hz"] for d in data] == sorted(d["frequency_hz"] for d in data)


def test_thrust_load_moment_arm():
    F = thrust_load(1.0e6, 90.0, reference_point=(0, 0, -10.0))
    np.testing.assert_allclose(F, [1.0e6, 0, 0, 0, 1.0e6 * 100.0, 0])


# ---------------------------------------------------------------------------- MIT/NREL TLP
@pytest.fixture
def tlp(reference):
    reference("mit_nrel_tlp", "openfast", "HydroData", "tlpmit.1")
    deck = load_deck("validation/mit_nrel_tlp/deck_rigid.yaml", overrides={"hydro": {"radiation": {"method": "none"}}})
    return deck, Simulation(deck)


def test_tlp_tendon_stiffness_and_tension_sensitivity_vs_statics(tlp):
    """Heave stiffness = n EA/L0 + rho g Awp (WAMIT .hst); surge = sum T_i / l_i (pendulum);
    dT_i/dz = EA/L0 for vertical tendons."""
    deck, sim = tlp
    n = 8
    names = [f"FAIRTEN{i + 1}" for i in range(n)]
    lin = linearize(sim, outputs=names)
    ten = deck.data["mooring"]["tendons"][0]
    ea_l = ten["ea"] / ten["unstretched_length"]
    from openfloat.io.wamit import read_wamit

    hyd = deck.data["hydro"]
    c33 = read_wamit(hyd["wamit"]).C_hst[2, 2]
    K = lin.stiffness
    assert K[2, 2] == pytest.approx(n * ea_l + c33, rel=1e-4)
    # pendulum stiffness: mean tension T = EA (l - L0)/L0 at the operating point, l = fairlead - anchor
    fl = np.array(ten["fairlead"])
    an = np.array(ten["anchor"])
    l = fl[2] + lin.op.offset[2] - an[2]
    T_mean = ten["ea"] * (l - ten["unstretched_length"]) / ten["unstretched_length"]
    assert K[0, 0] == pytest.approx(n * T_mean / l, rel=2e-3)
    np.testing.assert_allclose(lin.C[:, 2], ea_l, rtol=1e-4)
    # equilibrium: vertical force balance weight = buoyancy - tendon tensions (rigid tower + RNA)
    assert lin.op.residual < 1.0


def test_tlp_mean_thrust_offset_and_setdown(tlp):
    """Surge offset under a thrust T at hub height: x ~ T / K11 for small offsets; the tendon
    geometry gives set-down z ~ -x^2 / (2 l) (pendulum)."""
    deck, sim = tlp
    op0 = static_equilibrium(sim)
    T = 4.0e5
    op = static_equilibrium(sim, external_load=thrust_load(T, 90.0))
    lin = linearize(sim, op0)
    dx = op.offset[0] - op0.offset[0]
    assert dx == pytest.approx(T / lin.stiffness[0, 0], rel=0.05)
    l = 200.0 - 47.89
    setdown = op.offset[2] - op0.offset[2]
    assert setdown == pytest.approx(-dx**2 / (2 * l), rel=0.25)
    assert setdown < 0


# ---------------------------------------------------------------------------- MBC
def test_mbc_matrices_reconstruct_blade_coordinates():
    for nb in (3, 4, 5):
        psi = 0.37
        T1, T2, T3 = mbc_matrices(psi, nb)
        q_nr = np.arange(1.0, nb + 1)
        qb = T1 @ q_nr
        for b in range(nb):
            pb = psi + 2 * math.pi * b / nb
            expect = q_nr[0] + q_nr[1] * math.cos(pb) + q_nr[2] * math.sin(pb)
            if nb >= 5:
                expect += q_nr[3] * math.cos(2 * pb) + q_nr[4] * math.sin(2 * pb)
            if nb == 4:
                expect += q_nr[3] * (-1) ** (b + 1)
            assert qb[b] == pytest.approx(expect)
        # derivatives by central differences in psi
        h = 1e-6
        Tp, Tm = mbc_matrices(psi + h, nb)[0], mbc_matrices(psi - h, nb)[0]
        np.testing.assert_allclose(T2, (Tp - Tm) / (2 * h), atol=1e-8)
        np.testing.assert_allclose(T3, (Tp - 2 * T1 + Tm) / h**2, atol=1e-3)


def _rotor_system(psi, Omega, wb, k_c, m_h=5.0, k_h=40.0, zb=0.02):
    """Hub DOF y (fixed frame) + 3 blade DOFs (rotating), coupled through sin(psi_b):
    m_h y'' + k_h y + k_c sum_b sin(psi_b) q_b = 0;  q_b'' + 2 zb wb q_b' + wb^2 q_b + k_c sin(psi_b) y = 0.
    States [y, q1, q2, q3, y', q1', q2', q3']. Returns A(psi) (8, 8)."""
    n = 4
    Mi = np.diag([1 / m_h, 1, 1, 1])
    K = np.zeros((n, n))
    Cd = np.zeros((n, n))
    K[0, 0] = k_h
    for b in range(3):
        s = math.sin(psi + 2 * math.pi * b / 3)
        K[0, 1 + b] = k_c * s
        K[1 + b, 0] = k_c * s
        K[1 + b, 1 + b] = wb**2
        Cd[1 + b, 1 + b] = 2 * zb * wb
    return np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ Cd]])


def test_mbc_uncoupled_isotropic_rotor_gives_whirl_frequencies():
    """Blades alone: collective at wb, cyclic pair at wb -/+ Omega seen from the fixed frame."""
    Omega, wb = 1.2, 4.0
    A = _rotor_system(0.0, Omega, wb, k_c=0.0, zb=0.0)
    Anr, *_ = mbc_state_space(A, np.zeros((8, 1)), np.zeros((1, 8)), np.zeros((1, 1)), psi=0.3,
                              rotor_speed=Omega, rotating=[(1, 2, 3)], n_dof=4)
    lam = np.linalg.eigvals(Anr)
    f = np.sort(np.abs(lam.imag[lam.imag > 1e-9]))
    expect = np.sort([math.sqrt(40.0 / 5.0), wb, wb - Omega, wb + Omega])
    np.testing.assert_allclose(f, expect, rtol=1e-10)


def test_mbc_removes_periodicity_and_matches_time_integration():
    """Coupled rotor: A_nr is the same at every azimuth, and exp(A_nr t) reproduces the
    time integration of the periodic system transformed to multi-blade coordinates."""
    Omega, wb, kc = 0.9, 3.0, 2.0
    mats = []
    for psi in np.linspace(0.0, 2 * math.pi, 7):
        A = _rotor_system(psi, Omega, wb, kc)
        Anr, *_ = mbc_state_space(A, np.zeros((8, 1)), np.zeros((1, 8)), np.zeros((1, 1)), psi=psi,
                                  rotor_speed=Omega, rotating=[(1, 2, 3)], n_dof=4)
        mats.append(Anr)
    for Anr in mats[1:]:
        np.testing.assert_allclose(Anr, mats[0], atol=1e-12)
    Anr = mats[0]

    def rhs(t, x):
        return _rotor_system(Omega * t, Omega, wb, kc) @ x

    x0 = np.array([0.1, 0.05, -0.02, 0.03, 0.0, 0.1, 0.0, -0.05])
    t_end = 6.0
    sol = solve_ivp(rhs, (0.0, t_end), x0, rtol=1e-11, atol=1e-13)
    xT = sol.y[:, -1]

    def to_nr(x, psi):
        T1, T2, _ = mbc_matrices(psi, 3)
        T1f = np.eye(4)
        T1f[1:, 1:] = T1
        T2f = np.zeros((4, 4))
        T2f[1:, 1:] = T2
        T = np.block([[T1f, np.zeros((4, 4))], [Omega * T2f, T1f]])
        return np.linalg.solve(T, x)

    pred = expm(Anr * t_end) @ to_nr(x0, 0.0)
    np.testing.assert_allclose(to_nr(xT, Omega * t_end), pred, atol=1e-8)
