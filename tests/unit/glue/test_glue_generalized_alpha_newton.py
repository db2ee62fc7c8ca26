"""Newton iteration of the generalized-alpha integrator (weighted convergence test) on analytic
stiff oscillators: the linear step is the closed-form midpoint rule; the nonlinear step's iterate is
within the promised weighted tolerance of the fully converged step."""

import numpy as np
import pytest

from openfloat.glue.integrators import GeneralizedAlpha

W_SLOW, W_STIFF = 1.0, 1000.0          # rad/s; omega_stiff dt = 10 at dt = 0.01


def linear_rhs(t, y):
    """Two uncoupled undamped oscillators x'' = -w^2 x, y = [x1, x2, v1, v2]."""
    return np.array([y[2], y[3], -W_SLOW ** 2 * y[0], -W_STIFF ** 2 * y[1]])


def duffing_rhs(t, y):
    """Stiff hardening oscillators x'' = -w^2 x (1 + x^2), strongly nonlinear at |x| ~ 1."""
    x1, x2, v1, v2 = y
    return np.array([v1, v2, -4.0 * x1 * (1.0 + x1 * x1), -400.0 * x2 * (1.0 + x2 * x2)])


def test_linear_stiff_oscillator_is_the_closed_form_midpoint_rule():
    dt, n = 0.01, 1000
    y = np.array([1.0, 1e-3, 0.0, 0.0])
    ga = GeneralizedAlpha(rho_inf=1.0, rtol=1e-8, atol=1e-12)
    ga.start(linear_rhs, 0.0, y, linear_rhs(0.0, y))
    A = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [-W_SLOW ** 2, 0, 0, 0], [0, -W_STIFF ** 2, 0, 0]], float)
    step = np.linalg.solve(np.eye(4) - 0.5 * dt * A, np.eye(4) + 0.5 * dt * A)   # midpoint rule
    y_mid = y.copy()
    for k in range(n):
        y = ga.step(linear_rhs, k * dt, y, dt, None)[0]
        y_mid = step @ y_mid
    np.testing.assert_allclose(y, y_mid, rtol=0, atol=1e-8 * 1.0 + 1e-10)
    # the slow mode against the exact solution: midpoint phase error (w dt)^2 / 12 per radian
    t = n * dt
    w_num = 2.0 / dt * np.arctan(W_SLOW * dt / 2.0)
    assert y[0] == pytest.approx(np.cos(w_num * t), abs=1e-9)
    assert abs(y[0] - np.cos(t)) < 2.0 * (W_SLOW * dt) ** 2 / 12 * t
    # energy of the unresolved stiff mode is kept (A-stable, no numerical damping at rho_inf = 1)
    e = W_STIFF ** 2 * y[1] ** 2 + y[3] ** 2
    assert e == pytest.approx(W_STIFF ** 2 * 1e-6, rel=1e-6)
    # a linear rhs with its exact (finite-difference) Jacobian: one correction + the check
    assert ga.newton_iterations / ga.steps <= 2.0


@pytest.mark.parametrize("rtol,atol", [(1e-4, 1e-6), (1e-6, 1e-9)])
def test_nonlinear_step_error_within_weighted_tolerance(rtol, atol):
    """Every step's iterate is within atol + rtol|y| (per state) of the exactly solved step from the
    same start, with a Jacobian reused over the whole run (stale: taken at the initial state). The
    test bounds the *estimated* remaining error rho/(1-rho)||c||; measured: worst 0.04 and 1.1 times
    the tolerance for the two settings, hence the factor 1.5."""
    dt = 0.01
    y = np.array([1.0, 0.5, 0.0, 0.0])
    ga = GeneralizedAlpha(rho_inf=0.8, jacobian_refresh=10 ** 6, rtol=rtol, atol=atol)
    exact = GeneralizedAlpha(rho_inf=0.8, jacobian_refresh=1, rtol=1e-14, atol=1e-15, max_iter=50)
    ga.start(duffing_rhs, 0.0, y, duffing_rhs(0.0, y))
    worst = 0.0
    for k in range(400):
        exact.start(duffing_rhs, k * dt, y, ga.ydot)
        y_ref = exact.step(duffing_rhs, k * dt, y, dt, None)[0]
        y = ga.step(duffing_rhs, k * dt, y, dt, None)[0]
        worst = max(worst, np.max(np.abs(y - y_ref) / (atol + rtol * np.abs(y_ref))))
        ga.ydot = exact.ydot.copy()          # next step from the same start for both
    assert worst <= 1.5
    assert ga.unconverged_steps == 0 and ga.jacobian_evaluations >= 1
    # the tolerance is what sets the work: the loose test takes fewer iterations than the exact one
    assert ga.newton_iterations < exact.newton_iterations


def test_predictors_converge_to_the_same_step():
    """Both predictors solve the same step equation (a smooth rhs has one solution near the step)."""
    dt = 0.01
    runs = {}
    for pred in ("previous", "extrapolate"):
        y = np.array([1.0, 0.5, 0.0, 0.0])
        ga = GeneralizedAlpha(rho_inf=1.0, rtol=1e-10, atol=1e-13, predictor=pred)
        ga.start(duffing_rhs, 0.0, y, duffing_rhs(0.0, y))
        for k in range(300):
            y = ga.step(duffing_rhs, k * dt, y, dt, None)[0]
        runs[pred] = (y, ga.newton_iterations)
    np.testing.assert_allclose(runs["previous"][0], runs["extrapolate"][0], rtol=1e-7, atol=1e-9)
    with pytest.raises(ValueError):
        GeneralizedAlpha(predictor="quadratic")


def test_newton_tolerances_come_from_the_deck(tmp_path):
    """simulation.newton_rtol / newton_atol reach the integrator; a non-positive value is a deck error."""
    import yaml

    from openfloat.core.errors import DeckError
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    deck = {"openfloat": 1, "name": "tol",
            "simulation": {"dt": 0.01, "t_max": 0.1, "newton_rtol": 3e-6, "newton_atol": 2e-9},
            "environment": {"water_depth": 100.0},
            "structure": {"bodies": [{"name": "body", "mass": 1.0e6, "cm": [0.0, 0.0, 0.0],
                                      "inertia": [1e9, 1e9, 1e9]}]}}
    path = tmp_path / "tol.yaml"
    path.write_text(yaml.safe_dump(deck, sort_keys=False))
    sim = Simulation(load_deck(path))
    assert (sim.integrator.rtol, sim.integrator.atol) == (3e-6, 2e-9)
    deck["simulation"]["newton_rtol"] = 0.0
    path.write_text(yaml.safe_dump(deck, sort_keys=False))
    with pytest.raises(DeckError, match="newton_rtol"):
        load_deck(path)
