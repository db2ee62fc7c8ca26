"""Jacobians per rotor-azimuth sector (GeneralizedAlpha ``azimuth_sectors``) on an analytic rotating system.

The model: an azimuth psi turning at a constant rate (psi' = omega) carries a two-degree-of-freedom
oscillator whose stiffness axes turn with it, K(psi) = R(psi) diag(k1, k2) R(psi)^T (a linear
time-periodic system, as a spinning rotor's blade modes seen from the ground): its Jacobian depends
on psi. The
sectors must change the work (fewer Newton iterations and Jacobians once the rotor has come round),
not the solution (within the Newton tolerance of the same run without sectors, measured against a
fully converged run), and must leave bit for bit as it was a rotor that stays in one sector and a run
whose Jacobian never goes stale by its contraction rate (sectors start with the first early refresh).
"""

import numpy as np
import pytest

from openfloat.glue.integrators import GeneralizedAlpha

K1, K2, C = 1.0e4, 25.0, 0.5     # N/m per kg, 1/s (the stiff axis: omega dt = 1 at dt = 0.01, like blade modes)


def rotating_rhs(omega):
    def f(t, y):
        psi, x, v = y[0], y[1:3], y[3:5]
        c, s = np.cos(psi), np.sin(psi)
        R = np.array([[c, -s], [s, c]])
        K = R @ np.diag([K1, K2]) @ R.T
        a = -K @ x - C * v
        return np.array([omega, v[0], v[1], a[0], a[1]])
    return f


def _run(omega, sectors, *, rtol=1e-4, atol=1e-6, n=2000, dt=0.01, psi0=0.1, rate_refresh=0.3):
    f = rotating_rhs(omega)
    y = np.array([psi0, 0.3, -0.2, 0.0, 1.0])
    ga = GeneralizedAlpha(rho_inf=1.0, rtol=rtol, atol=atol, azimuth_index=0 if sectors else None,
                          azimuth_sectors=sectors, max_iter=30, rate_refresh=rate_refresh)
    ga.start(f, 0.0, y, f(0.0, y))
    out = [y]
    for k in range(n):
        y = ga.step(f, k * dt, y, dt, None)[0]
        out.append(y)
    return np.array(out), ga


def test_sectors_save_newton_work_on_a_turning_rotor():
    omega = 2.0 * np.pi / 4.0                # one turn per 4 s: 5 turns in 20 s
    plain_y, plain = _run(omega, 0)
    sect_y, sect = _run(omega, 12)
    work = lambda ga: ga.newton_iterations + 6 * ga.jacobian_evaluations   # noqa: E731 - rhs per Jacobian = n + 1
    assert sect.unconverged_steps == 0 and plain.unconverged_steps == 0
    assert sect.newton_iterations < plain.newton_iterations
    assert work(sect) < 0.95 * work(plain)    # measured 0.91
    assert sect.jacobian_evaluations <= 12 + plain.jacobian_evaluations


def test_sectors_change_the_solution_only_within_the_newton_tolerance():
    omega = 2.0 * np.pi / 4.0
    exact_y, _ = _run(omega, 0, rtol=1e-12, atol=1e-14)
    plain_y, _ = _run(omega, 0)
    sect_y, _ = _run(omega, 12)
    err_plain = np.abs(plain_y - exact_y).max()
    err_sect = np.abs(sect_y - exact_y).max()
    # both carry the Newton tolerance (1e-4 relative, 1e-6 absolute) accumulated over 2000 steps of a
    # lightly damped stiff oscillator (measured: 9.3e-3 and 9.6e-3 of states of order 1)
    assert err_plain < 0.05
    assert err_sect <= 1.5 * err_plain


def test_a_rotor_that_stays_in_one_sector_is_integrated_bit_for_bit_as_without_sectors():
    plain_y, plain = _run(0.0, 0)
    sect_y, sect = _run(0.0, 12)
    assert np.array_equal(plain_y, sect_y)
    assert (sect.newton_iterations, sect.jacobian_evaluations) == (plain.newton_iterations,
                                                                  plain.jacobian_evaluations)


def test_a_jacobian_that_only_ages_out_is_integrated_bit_for_bit_as_without_sectors():
    """Sectors start with the first early (contraction-rate) refresh; without one nothing changes."""
    omega = 2.0 * np.pi / 4.0
    plain_y, plain = _run(omega, 0, rate_refresh=10.0)
    sect_y, sect = _run(omega, 12, rate_refresh=10.0)
    assert not sect._by_sector and sect._sectors == {}
    assert np.array_equal(plain_y, sect_y)
    assert sect.jacobian_evaluations == plain.jacobian_evaluations


def test_a_new_time_step_drops_the_factorizations_of_the_former_one():
    f = rotating_rhs(2.0 * np.pi / 4.0)
    y = np.array([0.0, 0.3, -0.2, 0.0, 1.0])
    ga = GeneralizedAlpha(azimuth_index=0, azimuth_sectors=12, rate_refresh=0.02)   # sectors from early on
    ga.start(f, 0.0, y, f(0.0, y))
    t = 0.0
    for _ in range(300):                     # 3 s: 9 sectors visited
        y = ga.step(f, t, y, 0.01, None)[0]
        t += 0.01
    assert ga._by_sector and len(ga._sectors) >= 6
    n_jac = ga.jacobian_evaluations
    y = ga.step(f, t, y, 0.005, None)[0]
    assert ga.jacobian_evaluations == n_jac + 1 and ga._sectors == {}


@pytest.mark.parametrize("sectors", [1, 12])
def test_sector_index_covers_the_full_turn(sectors):
    ga = GeneralizedAlpha(azimuth_index=0, azimuth_sectors=sectors)
    seen = set()
    for psi in np.linspace(-4.0 * np.pi, 4.0 * np.pi, 1001):
        ga._enter_sector(np.array([psi]))
        seen.add(ga._sector)
    assert seen == set(range(sectors))
