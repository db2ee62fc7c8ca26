"""Integrator studies (docs/developer/integrators.md).

1. Largest dt for 1 % period accuracy of each integrator, on the MIT/NREL TLP heave decay. The reference
   period is the one of the smallest step with generalized-alpha (dt = 0.005 s).
       python benchmarks/study_integrator_dt.py            (needs ../shared/reference)
2. ``--newton T``: the generalized-alpha Newton iteration on the flagship deck (examples/nrel5mw_tlp.yaml,
   T s simulated): rhs evaluations and Newton iterations per step, and the change of the outputs caused by
   the convergence test (each variant vs the reference: the former test, rtol 1e-7 of max|ydot|) next to the
   time-step discretisation error (dt 0.02 vs dt 0.01), all in one process (same code, same JIT).
       python benchmarks/study_integrator_dt.py --newton 80
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from openfloat.glue.integrators import GeneralizedAlpha  # noqa: E402
from openfloat.glue.simulation import Simulation  # noqa: E402
from openfloat.glue.solve import lu_solve_factored, newton_update  # noqa: E402
from openfloat.io.deck import load_deck  # noqa: E402
from openfloat.simulation import free_decay  # noqa: E402

DECK = Path(__file__).resolve().parents[1] / "validation" / "mit_nrel_tlp" / "deck.yaml"


def period(integrator: str, dt: float, dof: str = "heave", offset: float = 0.1, t_max: float = 40.0):
    over = {"simulation": {"integrator": integrator, "dt": dt}}
    try:
        r = free_decay(DECK, dof, offset, t_max=t_max, overrides=over)
        return r["period_s"], r["damping_ratio"]
    except Exception as exc:  # a diverged run is a result of the study
        return float("nan"), str(exc).split("(")[0]


FLAGSHIP = Path(__file__).resolve().parents[1] / "examples" / "nrel5mw_tlp.yaml"
CHANNELS = ("PtfmSurge", "PtfmPitch", "GenPwr", "RotSpeed", "TwrBsMyt", "FAIRTEN1")


class FormerNewton(GeneralizedAlpha):
    """The iteration before issue 7: predictor ydot_{n+1} = ydot_n, converged when
    max|delta| <= 1e-7 max|ydot_{n+1}| (one global scale), no early Jacobian refresh."""

    def __init__(self, tol: float = 1e-7, **kw):
        super().__init__(predictor="previous", rate_refresh=np.inf, **kw)
        self.tol = tol

    def _iterate(self, f, t, y, dt, yd0, yd1, y1, delta):
        lu, piv = self._lu
        for _ in range(self.max_iter):
            y1[:] = y + dt * yd0 + self.gamma * dt * (yd1 - yd0)
            res = f(t + self.af * dt, y + self.af * (y1 - y))
            res -= yd0 + self.am * (yd1 - yd0)
            lu_solve_factored(lu, piv, res, delta)
            self.newton_iterations += 1
            if newton_update(yd1, delta, self.tol):
                y1[:] = y + dt * yd0 + self.gamma * dt * (yd1 - yd0)
                return True, 0.0
        y1[:] = y + dt * yd0 + self.gamma * dt * (yd1 - yd0)
        return False, 0.0


def flagship(t_max: float, dt: float, integrator) -> tuple[dict, float, float, float]:
    deck = load_deck(FLAGSHIP, overrides={"outputs": {"figures": False}, "simulation": {"dt": dt}})
    sim = Simulation(deck, t_max=t_max)
    sim.integrator = integrator
    r = sim.run()
    steps = round(t_max / dt)
    st = integrator.stats()
    return ({c: r.channel(c) for c in CHANNELS}, r.summary["rhs_evaluations"] / steps,
            st["newton_iterations_per_step"], r.summary["wall_time_s"])


def newton_study(t_max: float) -> None:
    flagship(2.0, 0.02, GeneralizedAlpha())            # JIT warm-up, caches
    ref, ev, it, wall = flagship(t_max, 0.02, FormerNewton())
    print(f"flagship {t_max:g} s, dt 0.02: former iteration {ev:.2f} rhs/step ({it:.2f} Newton), {wall:.1f} s")
    fine, ev_f, it_f, wall_f = flagship(t_max, 0.01, FormerNewton())
    skip = slice(int(len(ref["GenPwr"]) * 0.0), None)
    head = f"{'variant':<34}{'rhs/step':>9}{'Newton':>7}{'wall s':>7}  " + "  ".join(f"{c:>10}" for c in CHANNELS)
    print("max |difference| vs the former iteration at dt 0.02 (units of the .out channels)")
    print(head)
    disc = {c: np.max(np.abs(fine[c][::2][skip] - ref[c][skip])) for c in CHANNELS}
    print(f"{'dt 0.01 (discretisation error)':<34}{ev_f:>9.2f}{it_f:>7.2f}{wall_f:>7.1f}  "
          + "  ".join(f"{disc[c]:>10.3g}" for c in CHANNELS))
    variants = [("former, tolerance 1e-9", "tight"),
                ("rtol 1e-6 atol 1e-8", dict(rtol=1e-6, atol=1e-8)),
                ("rtol 1e-5 atol 1e-7", dict(rtol=1e-5, atol=1e-7)),
                ("rtol 1e-4 atol 1e-6 (default)", dict(rtol=1e-4, atol=1e-6)),
                ("rtol 1e-3 atol 1e-5", dict(rtol=1e-3, atol=1e-5)),
                ("default, extrapolating predictor", dict(predictor="extrapolate"))]
    for label, kw in variants:
        if kw == "tight":
            integ = FormerNewton(tol=1e-9)
        else:
            integ = GeneralizedAlpha(**kw)
        got, ev_v, it_v, wall_v = flagship(t_max, 0.02, integ)
        d = {c: np.max(np.abs(got[c][skip] - ref[c][skip])) for c in CHANNELS}
        print(f"{label:<34}{ev_v:>9.2f}{it_v:>7.2f}{wall_v:>7.1f}  " + "  ".join(f"{d[c]:>10.3g}" for c in CHANNELS)
              + f"   (max ratio to dt error {max(d[c] / disc[c] for c in CHANNELS):.1e})")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--newton", type=float, default=0.0, help="run the flagship Newton study over this many s")
    a = ap.parse_args()
    if a.newton > 0:
        newton_study(a.newton)
        return
    ref, _ = period("generalized_alpha", 0.005)
    print(f"reference heave period (generalized_alpha, dt=0.005 s): {ref:.5f} s")
    print(f"{'integrator':<18} {'dt [s]':>7} {'period [s]':>11} {'error %':>8}  damping ratio")
    for integ in ("generalized_alpha", "rk4"):
        for dt in (0.01, 0.025, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4):
            p, z = period(integ, dt)
            err = 100 * (p - ref) / ref
            print(f"{integ:<18} {dt:>7.3f} {p:>11.5f} {err:>8.3f}  {z}")


if __name__ == "__main__":
    main()
