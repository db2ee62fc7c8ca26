"""The per-call shortcuts of AeroModule.calc_output: the disk inflow v_disk that rotor_inflow writes
into out_mean[6:9] (mean wind minus mean structural velocity, the same float subtraction as numpy's),
the hub views that are made once and made again when the glue hands over other arrays, and the
copy of the B-L states made once per state change (against a fresh copy at every call)."""

import sys

import numpy as np
import pytest

from openfloat.core.mesh import MotionMesh
from openfloat.modules.aero.module import AeroModule
from openfloat.modules.aero.node_coupling import blade_node_map, rotor_inflow
from openfloat.modules.aero.tower_influence import TWR_POTENTIAL

NB, NS, NN = 3, 5, 7


def _inflow(n_mean, seed=3):
    rng = np.random.default_rng(seed)
    rs = np.tile(np.linspace(2.0, 60.0, NS), NB)
    j0, j1, w0, w1 = blade_node_map(rs, NB, np.linspace(1.5, 62.0, NN))
    s_ori = np.linalg.qr(rng.standard_normal((NB * NS, 3, 3)))[0]
    shaft = np.array([0.996, 0.0, -0.087])
    shaft /= np.linalg.norm(shaft)
    t_pos = np.zeros((4, 3))
    t_pos[:, 0] = -4.0
    t_pos[:, 2] = np.linspace(10.0, 87.6, 4)
    out = [np.zeros((NB, NN, 3)), np.zeros((NB, NN, 3)), np.zeros((NB, NN, 3, 3)), np.zeros((NB, NN, 3)),
           np.zeros((NB, NN, 3)), np.zeros((NB, NN)), np.zeros(n_mean)]
    s_wind = rng.standard_normal((NB * NS, 3)) + [11.0, 0.0, 0.0]
    rotor_inflow(rng.standard_normal((NB * NS, 3)) * 3.0 + [-6.0, 0.0, 90.0], rng.standard_normal((NB * NS, 3)),
                 rng.standard_normal((NB * NS, 3)), s_ori, s_wind, np.stack([j0, j1]), np.stack([w0, w1]),
                 rng.standard_normal((3, NN)) * 0.3, np.zeros(NB), shaft, t_pos, np.array([0.0, 0.0, 1.0, 10.0]),
                 np.array([[0.0, 100.0], [6.0, 4.0], [1.0, 0.6]]), TWR_POTENTIAL, *out)
    wind_lin = w0[..., None] * s_wind[j0] + w1[..., None] * s_wind[j1]    # undisturbed node wind
    return out, wind_lin


def test_rotor_inflow_disk_inflow_is_mean_wind_minus_mean_velocity():
    (*fields6, mean6), _ = _inflow(6)
    (*fields9, mean9), wind_lin = _inflow(9)
    for a, b in zip(fields6, fields9):
        assert np.array_equal(a, b)
    assert np.array_equal(mean9[:6], mean6)
    np.testing.assert_allclose(mean9[:3], wind_lin.reshape(-1, 3).mean(0), rtol=1e-14)
    np.testing.assert_allclose(mean9[3:6], fields9[3].reshape(-1, 3).mean(0), rtol=1e-14, atol=1e-15)
    assert np.array_equal(mean9[6:9], mean6[:3] - mean6[3:])      # bit for bit: the old v_disk


class _Work:
    hub_src = (None, None, None)
    hub_views = None


def test_hub_views_follow_the_hub_arrays():
    hub = MotionMesh.zeros(1)
    hub.angular_velocity[0] = [1.2, 0.1, -0.05]
    w = _Work()
    shaft, omega, apex = AeroModule._hub_views(None, hub, w)
    assert np.array_equal(shaft, hub.orientation[0][:, 0]) and np.array_equal(omega, hub.angular_velocity[0])
    hub.orientation[0] = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])   # in place
    hub.position[0] = [0.0, 0.0, 90.0]
    assert np.array_equal(shaft, [0.0, 1.0, 0.0]) and np.array_equal(apex, [0.0, 0.0, 90.0])
    assert AeroModule._hub_views(None, hub, w)[0] is shaft        # same arrays: the views are kept
    hub.orientation = np.eye(3)[None] * [[[1.0], [-1.0], [1.0]]]   # the glue hands over a new array
    hub.angular_velocity = np.array([[0.0, 0.0, 2.0]])
    shaft2, omega2, _ = AeroModule._hub_views(None, hub, w)
    assert np.array_equal(shaft2, [1.0, 0.0, 0.0]) and float(omega2 @ shaft2) == 0.0
    assert np.array_equal(omega2, [0.0, 0.0, 2.0])


def test_bl_state_copy_follows_the_states(tmp_path, monkeypatch):
    """calc_output copies the B-L states for its evaluation step once per state change: after
    update_states and at any call, the loads equal those from a fresh copy, bit for bit."""
    h = pytest.importorskip("test_aero_module_harness")
    if not h.rosco_data.rosco_available():
        pytest.skip("rosco package not installed: the NREL 5-MW AeroDyn files ship with it")
    from openfloat.glue import registry
    from openfloat.io.aerodyn import read_aerodyn
    from openfloat.modules.aero.beddoes_leishman import K_STEP

    monkeypatch.setitem(sys.modules, "h14_aero_harness", h)
    monkeypatch.setitem(registry.REGISTRY["structure"], "prescribed_rotor", "h14_aero_harness:PrescribedRotor")
    ad = read_aerodyn(h.rosco_data.nrel5mw_aerodyn_file())
    radii = (h.HUB_RADIUS + ad.blades[0].span).tolist()
    sim = h._sim(tmp_path, {"rpm": 12.0, "radii": radii, "pitch": -4.0, "amplitude": 3.0, "period": 2.0},
                 aero={"unsteady": "bl", "pitch": -4.0}, inflow={"speed": 11.0}, t_max=0.3)
    sim.run()
    slot = h._aero_slot(sim)
    m, p, x, w = slot.module, slot.p, slot.x, slot.w
    xd = x.xd

    def loads(t, fresh):
        if fresh:
            w.ua_eval_of = None
        m.calc_output(t, slot.u, p, x, w)
        return w.ws.node.copy(), w.ws.force.copy()

    t1 = xd.t_now + 0.02
    ua0 = xd.ua.copy()
    m.update_states(xd.t_now, 0.02, None, p, x, w)          # one B-L step: the states change
    assert not np.array_equal(ua0, xd.ua)
    for t in (t1, t1 + 0.01):
        cached, fresh = loads(t, False), loads(t, True)
        assert np.array_equal(cached[0], fresh[0]) and np.array_equal(cached[1], fresh[1])
    assert np.array_equal(np.delete(w.ua_eval, K_STEP, -1), np.delete(xd.ua, K_STEP, -1))
