"""Time integrators of the coupled continuous states y' = f(t, y).

* ``rk4``: classical explicit Runge-Kutta, 4 evaluations per step (the first reused from the
  committed state). Conditionally stable: omega dt < 2.8 for an undamped oscillator.
* ``generalized_alpha``: the first-order generalized-alpha method of Jansen, Whiting & Hulbert
  (2000, CMAME 190:305), second order, A-stable, with controllable high-frequency dissipation
  rho_inf in [0, 1] (rho_inf = 1 is the implicit midpoint rule, no numerical damping). Solved by a
  modified Newton iteration whose Jacobian df/dy is taken by finite differences and reused over
  many steps, so stiff tendons do not limit dt.

    alpha_m = (3 - rho) / (2 (1 + rho)),  alpha_f = 1 / (1 + rho),  gamma = 1/2 + alpha_m - alpha_f
    y_{n+1} = y_n + dt ydot_n + gamma dt (ydot_{n+1} - ydot_n)
    ydot_{n+alpha_m} = f(t_n + alpha_f dt, y_n + alpha_f (y_{n+1} - y_n))
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
import scipy.linalg

from openfloat.glue.solve import alpha_point, end_state, newton_iteration

Rhs = Callable[[float, np.ndarray], np.ndarray]


class RK4:
    name = "rk4"

    def start(self, f: Rhs, t: float, y: np.ndarray, ydot: np.ndarray) -> None:
        pass

    def step(self, f: Rhs, t: float, y: np.ndarray, dt: float, k1: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        k2 = f(t + 0.5 * dt, y + 0.5 * dt * k1)
        k3 = f(t + 0.5 * dt, y + 0.5 * dt * k2)
        k4 = f(t + dt, y + dt * k3)
        return y + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4), None


class GeneralizedAlpha:
    """First-order generalized-alpha with a modified Newton iteration (see the module docstring).

    Newton iteration (docs/developer/integrators.md has the measurements behind each choice):

    * predictor: ydot_{n+1}^(0) = ydot_n (default). ``predictor="extrapolate"`` extrapolates the
      alpha-point derivative g = ydot_{n+alpha_m} = f(t_n + alpha_f dt, y_{n+alpha_f}), smooth in time
      where ydot_n is not (for rho_inf = 1, ydot_{n+1} = 2 g - ydot_n carries a step-to-step sawtooth
      as large as ydot): ydot_{n+1}^(0) = ydot_n + (2 g_n - g_{n-1} - ydot_n) / alpha_m. It starts 10x
      closer but saved < 0.1 iteration per step on the flagship and, where the rhs is discontinuous,
      can land on another solution of the step equation (integrators.md);
    * convergence: the correction of the end-of-step state, c = gamma dt delta, in the weighted max
      norm ||c|| = max_i |c_i| / (atol + rtol |y_{n+1,i}|) (units of the states: m, rad, m/s, rad/s);
      converged when ||c_k|| <= 1, or, from the second iteration on, when the estimated remaining
      error rho/(1 - rho) ||c_k|| <= 1 with the observed contraction rho = ||c_k|| / ||c_{k-1}||
      (Hairer & Wanner, Solving ODEs II, sec. IV.8);
    * Jacobian: finite differences, reused for ``jacobian_refresh`` steps; refreshed early when the
      iteration contracts slower than ``rate_refresh``, and refreshed and retried once when it does
      not converge in ``max_iter`` iterations or diverges (rho > 2; a weighted max norm can grow for
      an iteration or two while the error moves between components, so rho in [1, 2] is tolerated);
    * Jacobians that follow the rotor (``azimuth_index``: the rotor azimuth state, ``azimuth_sectors`` N):
      a spinning rotor's Jacobian depends on its azimuth (on the flagship the contraction rate grows
      from 0.011 to 0.056 and the iterations per step from 2.3 to 3.5 as the rotor turns 0-30 deg to
      120-180 deg away from the factorization's azimuth; docs/developer/integrators.md). From the
      first early refresh on (a Jacobian gone stale by its contraction rate, not by its age), one
      factorization is kept per azimuth sector of 360/N deg, made when the rotor first enters the
      sector and reused whenever it comes back; the refresh rules above apply to each sector's own
      factorization (its age counts the steps that used it). A run whose Jacobian only ever ages out
      (the IEA-15 semi: its iterations are set by the predictor, not by the Jacobian) and a rotor that
      stays in one sector (parked, idling slowly) are integrated bit for bit as without sectors.
      The converged step is the same to the Newton tolerance either way; only the work changes.
    """

    name = "generalized_alpha"

    def __init__(self, rho_inf: float = 1.0, jacobian_refresh: int = 200, max_iter: int = 10,
                 rtol: float = 1e-4, atol: float = 1e-6, predictor: str = "previous",
                 rate_refresh: float = 0.3, azimuth_index: int | None = None, azimuth_sectors: int = 0):
        rho = float(rho_inf)
        self.am = (3.0 - rho) / (2.0 * (1.0 + rho))
        self.af = 1.0 / (1.0 + rho)
        self.gamma = 0.5 + self.am - self.af
        self.refresh = int(jacobian_refresh)
        self.max_iter = int(max_iter)
        self.rtol = float(rtol)
        self.atol = float(atol)
        if predictor not in ("extrapolate", "previous"):
            raise ValueError(predictor)
        self.predictor = predictor
        self.rate_refresh = float(rate_refresh)
        self.azimuth_index = azimuth_index if int(azimuth_sectors) > 0 else None
        self.azimuth_sectors = int(azimuth_sectors)
        self._sector = None     # azimuth sector of the active factorization
        self._by_sector = False  # sectors in use: from the first early (contraction-rate) refresh on
        self._sectors = {}      # the other sectors' (factorization, age, stale)
        self._lu = None
        self._dt = None
        self._age = 0
        self._stale = False
        self._g = []            # alpha-point derivatives of the last two steps (same dt)
        self.ydot = None
        self.jacobian_evaluations = 0
        self.unconverged_steps = 0
        self.steps = 0
        self.newton_iterations = 0

    def start(self, f: Rhs, t: float, y: np.ndarray, ydot: np.ndarray) -> None:
        self.ydot = ydot.copy()
        self._g = []

    def stats(self) -> dict:
        """Counters of the Newton iteration (for summaries and benchmarks)."""
        n = max(self.steps, 1)
        return {"steps": self.steps, "newton_iterations": self.newton_iterations,
                "newton_iterations_per_step": self.newton_iterations / n,
                "jacobian_evaluations": self.jacobian_evaluations,
                "unconverged_steps": self.unconverged_steps}

    def _factor(self, f: Rhs, t: float, y: np.ndarray, dt: float) -> None:
        n = y.size
        f0 = f(t, y)
        J = np.empty((n, n))
        for i in range(n):
            h = 1e-6 * (1.0 + abs(y[i]))
            yp = y.copy()
            yp[i] += h
            J[:, i] = (f(t, yp) - f0) / h
        S = self.am * np.eye(n) - self.af * self.gamma * dt * J
        self._lu = scipy.linalg.lu_factor(S)
        if self._dt != dt:
            self._g = []
            self._sectors = {}  # factorized with the former dt
        self._dt = dt
        self._age = 0
        self._stale = False
        self.jacobian_evaluations += 1

    def _predict(self, yd0: np.ndarray) -> np.ndarray:
        if self.predictor == "extrapolate" and len(self._g) == 2:
            g0, g1 = self._g
            return yd0 + (2.0 * g1 - g0 - yd0) / self.am
        return yd0.copy()

    def _iterate(self, f: Rhs, t: float, y: np.ndarray, dt: float, yd0: np.ndarray, yd1: np.ndarray,
                 y1: np.ndarray, delta: np.ndarray) -> tuple[bool, float]:
        """Modified Newton on yd1 (in place); returns (converged, last contraction rate)."""
        lu, piv = self._lu
        c1 = self.gamma * dt
        err_prev = -1.0
        rate = 0.0
        af, am, rtol, atol = self.af, self.am, self.rtol, self.atol
        for _ in range(self.max_iter):
            yaf = np.empty_like(y)        # a new array: the structure keeps a view of the state it gets
            alpha_point(y, y1, af, yaf)
            res = f(t + af * dt, yaf)
            err = newton_iteration(lu, piv, res, yd0, yd1, am, delta, y, dt, c1, rtol, atol, y1)
            self.newton_iterations += 1
            if err <= 1.0:
                return True, rate
            if err_prev > 0.0:
                rate = err / err_prev
                if rate > 2.0:
                    return False, rate                # diverging: the Jacobian is unusable
                if rate < 1.0 and rate / (1.0 - rate) * err <= 1.0:
                    return True, rate
            err_prev = err
        return False, rate

    def _enter_sector(self, y: np.ndarray) -> None:
        """Make the factorization of the rotor azimuth's sector the active one (None: not made yet)."""
        k = int(math.floor((y[self.azimuth_index] % (2.0 * math.pi)) * self.azimuth_sectors / (2.0 * math.pi)))
        k = min(k, self.azimuth_sectors - 1)
        if k == self._sector:
            return
        if self._sector is not None and self._lu is not None:
            self._sectors[self._sector] = (self._lu, self._age, self._stale)
        self._lu, self._age, self._stale = self._sectors.pop(k, (None, 0, False))
        self._sector = k

    def step(self, f: Rhs, t: float, y: np.ndarray, dt: float, ydot_committed: np.ndarray):
        if self._by_sector:
            self._enter_sector(y)
        if self._lu is None or self._dt != dt or self._age >= self.refresh or self._stale:
            self._factor(f, t, y, dt)
        self._age += 1
        self.steps += 1
        yd0 = self.ydot
        delta = np.empty_like(y)
        y1 = np.empty_like(y)
        for attempt in range(2):
            yd1 = self._predict(yd0)
            end_state(y, yd0, yd1, dt, self.gamma * dt, y1)
            converged, rate = self._iterate(f, t, y, dt, yd0, yd1, y1, delta)
            if converged or attempt == 1:
                break
            self._factor(f, t, y, dt)   # stale Jacobian: refresh once and retry
        if not converged:
            self.unconverged_steps += 1
        self._stale = rate > self.rate_refresh
        if self._stale and self.azimuth_index is not None:
            self._by_sector = True
        g = yd0 + self.am * (yd1 - yd0)
        self._g = [self._g[-1], g] if self._g else [g]
        self.ydot = yd1
        return y1, yd1


def make_integrator(name: str, **options):
    if name == "rk4":
        return RK4()
    if name == "generalized_alpha":
        return GeneralizedAlpha(**options)
    raise ValueError(name)
