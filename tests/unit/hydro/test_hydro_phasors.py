"""Vectorized cos/sin (phasors.py) and the component sums built on it vs the libm sums.

The time loop sums the first-order excitation and the Newman drift over the wave components with
``phasors.cos_sin`` (fdlibm reduction + kernels); these tests check that it is the same direct sum as
the libm one (``excitation_force`` / ``newman_drift_force``), to round-off, and that the hydro module
in waves applies exactly F_exc(t; x, y) at the displaced position.
"""

import numpy as np
import pytest

from openfloat.modules.hydro.drift import newman_drift_force, newman_drift_force_phasor
from openfloat.modules.hydro.excitation import excitation_force, excitation_force_phasor
from openfloat.modules.hydro.phasors import THETA_MAX, cos_sin

G = 9.80665


def test_cos_sin_equals_libm_to_one_ulp():
    rng = np.random.default_rng(3)
    q = np.arange(-4000, 4001) * (np.pi / 4)                 # octant boundaries of the reduction
    th = np.concatenate([rng.uniform(-3e4, 3e4, 400_000), rng.uniform(-4.0, 4.0, 200_000), q,
                         np.nextafter(q, np.inf), np.nextafter(q, -np.inf),
                         [0.0, -0.0, 1e-300, -5e-9, THETA_MAX * 0.999, THETA_MAX, -2.5e7, 1e12]])
    c = np.empty_like(th)
    s = np.empty_like(th)
    cos_sin(th, c, s)
    # 2.2e-16 = ulp(1): the same values as libm up to the last bit of the larger result
    assert np.abs(c - np.cos(th)).max() <= 2.3e-16
    assert np.abs(s - np.sin(th)).max() <= 2.3e-16
    assert np.all(np.abs(c) <= 1.0) and np.all(np.abs(s) <= 1.0)


def _components(n=1031, spread=True, seed=7):
    rng = np.random.default_rng(seed)
    w = np.linspace(0.2, 2.0, n)
    k = w * w / G
    b = rng.normal(0.0, 0.4, n) if spread else np.zeros(n)
    return w, k * np.cos(b), k * np.sin(b), rng.uniform(0.0, 2 * np.pi, n), rng


@pytest.mark.parametrize("spread", [False, True])
def test_excitation_sum_equals_libm_sum(spread):
    w, kx, ky, _, rng = _components(spread=spread)
    c_re = rng.normal(size=(w.size, 6)) * 1e6
    c_im = rng.normal(size=(w.size, 6)) * 1e6
    work = np.zeros((3, w.size))
    scale = np.abs(c_re).sum(axis=0) + np.abs(c_im).sum(axis=0)
    a, b = np.zeros(6), np.zeros(6)
    worst = 0.0
    for t, x, y in zip(rng.uniform(0, 10800, 200), rng.uniform(-30, 30, 200), rng.uniform(-10, 10, 200)):
        excitation_force(t, x, y, w, kx, ky, c_re, c_im, a)
        excitation_force_phasor(t, x, y, w, kx, ky, c_re.T.copy(), c_im.T.copy(), work, b)
        worst = max(worst, float(np.max(np.abs(a - b) / scale)))
    # both are the same sum up to its order of summation: bound n_c eps sum|c_k| for each (Higham 4.2)
    assert worst < 2 * w.size * 2.3e-16


def test_newman_drift_sum_equals_libm_sum():
    w, kx, ky, ph, rng = _components(n=400)
    amp = rng.uniform(0.01, 0.3, w.size)
    P = rng.normal(size=(w.size, 6)) * 1e4
    Q = np.ones((w.size, 6))
    cs = np.zeros((3, w.size))
    wk = np.zeros((4, 6))
    a, b = np.zeros(6), np.zeros(6)
    scale = (np.abs(P) * amp[:, None]).sum(axis=0) * amp.sum()
    for t, x, y in zip(rng.uniform(0, 3600, 100), rng.uniform(-20, 20, 100), rng.uniform(-5, 5, 100)):
        newman_drift_force(t, x, y, w, kx, ky, amp, ph, P, Q, wk, a)
        newman_drift_force_phasor(t, x, y, w, kx, ky, amp, ph, P.T.copy(), Q.T.copy(), cs, wk, b)
        assert np.all(np.abs(a - b) <= 4 * w.size * 2.3e-16 * scale)


def test_module_applies_the_libm_excitation_at_the_displaced_position():
    """Hydro module in a JONSWAP sea (MIT/NREL TLP WAMIT data, 1031 components): the load with waves
    minus the load with excitation: none equals ramp(t) F_exc(t; x, y) from the libm sum."""
    from pathlib import Path

    from openfloat.core.paths import reference_path
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    if not reference_path("mit_nrel_tlp").exists():
        pytest.skip("reference data mit_nrel_tlp not found (set OPENFLOAT_REFERENCE)")
    deck = Path(__file__).resolve().parents[3] / "examples" / "mit_nrel_tlp_jonswap.yaml"

    def slot(hydro):
        sim = Simulation(load_deck(deck, overrides={"simulation": {"t_max": 200.0}, "hydro": hydro}))
        s = next(s for s in sim.slots if s.section == "hydro")
        sim.rhs(0.0, sim.structure.x.x.copy())
        return s

    waves, calm = slot({}), slot({"excitation": "none"})
    _, w, kx, ky, c_re, c_im = waves.p.exc
    assert w.size > 1000
    ref = np.zeros(6)
    rng = np.random.default_rng(11)
    worst, peak = 0.0, 0.0
    for t in np.concatenate([[5.0, 20.0], rng.uniform(30.0, 200.0, 40)]):
        pose = rng.uniform(-1, 1, 3) * [15.0, 5.0, 0.5]
        loads = []
        for s in (waves, calm):
            mm = s.u["platform"]
            mm.position[0] = pose
            mm.velocity[0] = [0.5, -0.1, 0.02]
            mm.angular_velocity[0] = [0.0, 0.002, 0.001]
            lm = s.module.calc_output(float(t), s.u, s.p, s.x, s.w)["platform_loads"]
            loads.append(np.concatenate([lm.force[0], lm.moment[0]]))
        excitation_force(float(t), pose[0], pose[1], w, kx, ky, c_re, c_im, ref)
        ref *= waves.p.sea.ramp(float(t))
        worst = max(worst, float(np.max(np.abs(loads[0] - loads[1] - ref))))
        peak = max(peak, float(np.max(np.abs(ref[[0, 2, 4]]))))
    assert peak > 1e6                       # surge force / pitch moment of a 6 m sea: MN, MN m
    assert worst <= 1e-12 * peak
