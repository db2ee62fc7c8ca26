"""DBEMT (AeroDyn's dynamic BEM, openfloat/modules/aero/dbemt.py) against closed forms.

* the two filters v_int + tau1 v_int' = v_s + k tau1 v_s', v_ind + tau2 v_ind' = v_int: the discrete
  update is exact for an input linear over each step, so a ramp-then-hold input reproduces the
  analytic response (superposition of ramp responses) to round-off, and a short ramp approaches the
  step response with its k = 0.6 lead;
* tau1 = 1.1 R / ((1 - 1.3 min(a, 0.5)) U0) with AeroDyn's limits, tau2 = (0.39 - 0.26 (r/R)^2) tau1,
  AeroDyn's averaging weights of the rotor induction;
* steady state: the filter's fixed point is the quasi-steady input, and a rotor solve with the states
  at that fixed point gives the quasi-steady BEM loads to round-off;
* rotor: a rigid NREL 5-MW rotor in the coupled glue with a wind step 8 -> 10 m/s: before the step
  DBEMT equals the quasi-steady run, after it the induced velocity at a node follows the closed-form
  response of the filters to the quasi-steady change (induction lag of order tau1), and it returns to
  the quasi-steady value.
"""

import math
import sys

import numpy as np
import pytest

from openfloat.io import rosco_data
from openfloat.modules.aero import dbemt

K = dbemt.K_OYE


def _ramp_response(t, tau1, kt):
    """Response of v_ind to the unit ramp v_s = t (states 0 at t = 0, v_s'(0-) = 0): the integral of
    the step response S(t) = 1 - c1 e^{-t/tau1} + c2 e^{-t/tau2}, c1 = (1-k)/(1-k_tau), c2 = c1 - 1."""
    tau2 = kt * tau1
    c1 = (1.0 - K) / (1.0 - kt)
    c2 = c1 - 1.0
    t = np.maximum(t, 0.0)
    return t - c1 * tau1 * (1.0 - np.exp(-t / tau1)) + c2 * tau2 * (1.0 - np.exp(-t / tau2))


def _ramp_response_int(t, tau1):
    """v_int for the unit ramp: t - (1 - k) tau1 (1 - e^{-t/tau1})."""
    t = np.maximum(t, 0.0)
    return t - (1.0 - K) * tau1 * (1.0 - np.exp(-t / tau1))


def _run_filter(vs, dt, tau1, kt):
    v_int = v_ind = 0.0
    out_int, out_ind = [0.0], [0.0]
    for n in range(len(vs) - 1):
        v_int, v_ind = dbemt.oye_step(dt, tau1, kt, vs[n], vs[n + 1], v_int, v_ind)
        out_int.append(v_int)
        out_ind.append(v_ind)
    return np.array(out_int), np.array(out_ind)


@pytest.mark.parametrize("tau1, span, dt", [(4.0, 0.7, 0.05), (11.3, 0.2, 0.00625), (0.7, 1.0, 0.1)])
def test_filter_ramp_then_hold_equals_closed_form(tau1, span, dt):
    kt = dbemt.tau2_ratio(span)
    assert kt == pytest.approx(0.39 - 0.26 * span ** 2, abs=1e-15)
    T0 = 20 * dt                                  # ramp 0 -> 1 over T0, then hold
    t = np.arange(0.0, 8 * tau1 + T0, dt)
    vs = np.minimum(t / T0, 1.0)
    v_int, v_ind = _run_filter(vs, dt, tau1, kt)
    ref_ind = (_ramp_response(t, tau1, kt) - _ramp_response(t - T0, tau1, kt)) / T0
    ref_int = (_ramp_response_int(t, tau1) - _ramp_response_int(t - T0, tau1)) / T0
    np.testing.assert_allclose(v_ind, ref_ind, rtol=0, atol=1e-12)
    np.testing.assert_allclose(v_int, ref_int, rtol=0, atol=1e-12)
    assert v_ind[-1] == pytest.approx(1.0, abs=1e-3)      # settles on the input


def test_short_ramp_approaches_step_response_with_k_lead():
    """A ramp much shorter than tau1: v_int jumps to k at once (the k tau1 dv_s/dt lead), then
    v_int = 1 - (1 - k) e^{-t/tau1}; v_ind follows the two-lag step response."""
    tau1, kt = 5.0, dbemt.tau2_ratio(0.7)
    tau2 = kt * tau1
    dt = 1e-4
    v_int, v_ind = dbemt.oye_step(dt, tau1, kt, 0.0, 1.0, 0.0, 0.0)
    assert v_int == pytest.approx(K, abs=dt / tau1)
    c1 = (1.0 - K) / (1.0 - kt)
    for tt in (0.5, 2.0, 5.0, 15.0):
        s_int, s_ind = v_int, v_ind
        n = int(round((tt - dt) / 0.01))
        for _ in range(n):
            s_int, s_ind = dbemt.oye_step(0.01, tau1, kt, 1.0, 1.0, s_int, s_ind)
        assert s_int == pytest.approx(1.0 - (1.0 - K) * math.exp(-tt / tau1), abs=3 * dt / tau1)
        step = 1.0 - c1 * math.exp(-tt / tau1) + (c1 - 1.0) * math.exp(-tt / tau2)
        assert s_ind == pytest.approx(step, abs=3 * dt / tau2)


def test_tau1_formula_and_limits():
    R, U0 = 63.0, 8.0
    for a in (0.0, 0.2, 0.33, 0.5):
        assert dbemt.tau1_of(dbemt.DBEMT_VARYING, 4.0, a, U0, R) == pytest.approx(
            1.1 / (1.0 - 1.3 * a) * R / U0, rel=1e-15)
    # a_bar limited to 0.5, U0 to 0.1 m/s, tau1 to 100 s (AeroDyn ComputeTau1)
    assert dbemt.tau1_of(dbemt.DBEMT_VARYING, 4.0, 0.8, U0, R) == pytest.approx(1.1 / 0.35 * R / U0)
    assert dbemt.tau1_of(dbemt.DBEMT_VARYING, 4.0, 0.0, 0.01, 5.0) == pytest.approx(1.1 * 5.0 / 0.1)
    assert dbemt.tau1_of(dbemt.DBEMT_VARYING, 4.0, 0.3, 0.05, R) == 100.0
    assert dbemt.tau1_of(dbemt.DBEMT_CONSTANT, 4.0, 0.3, U0, R) == 4.0


def test_disk_weights_are_aerodyns_kernel():
    r = np.tile(np.linspace(2.0, 63.0, 40), (3, 1))
    w = dbemt.disk_weights(r)
    assert w.sum() == pytest.approx(1.0, rel=1e-14)
    for b in range(3):
        assert w[b].sum() == pytest.approx(1.0 / 3.0, rel=1e-14)
    x = r[0] / 63.0
    outside = (x <= 0.6) | (x >= 0.8)
    assert np.all(w[:, outside] == 0.0) and np.all(w[:, ~outside] > 0.0)
    u = (x - 0.7) / 0.1
    raw = np.where(outside, 0.0, (1 - u ** 2) ** 3)
    np.testing.assert_allclose(w[0], raw / raw.sum() / 3.0, rtol=1e-13)


def test_step_all_extrapolates_the_committed_inputs():
    """dbemt_step_all(prev, now, h) = oye_step with the input linearly extrapolated to t + dt."""
    rng = np.random.default_rng(3)
    nb, nn = 3, 5
    span = np.tile(np.linspace(0.1, 1.0, nn), (nb, 1))
    prev, now = rng.normal(size=(nb, nn, 2)), rng.normal(size=(nb, nn, 2))
    vind, vint = rng.normal(size=(nb, nn, 2)), rng.normal(size=(nb, nn, 2))
    ref_ind, ref_int = vind.copy(), vint.copy()
    dt, h, tau1 = 0.05, 0.04, 6.0
    dbemt.dbemt_step_all(dt, tau1, span, prev, now, h, vind, vint)
    for b in range(nb):
        for i in range(nn):
            for c in range(2):
                v1 = now[b, i, c] + (now[b, i, c] - prev[b, i, c]) * (dt / h)
                e_int, e_ind = dbemt.oye_step(dt, tau1, dbemt.tau2_ratio(span[b, i]), now[b, i, c], v1,
                                              ref_int[b, i, c], ref_ind[b, i, c])
                assert vint[b, i, c] == pytest.approx(e_int, rel=1e-12, abs=1e-12)
                assert vind[b, i, c] == pytest.approx(e_ind, rel=1e-12, abs=1e-12)
    # a constant input is the fixed point, to round-off
    vs = rng.normal(size=(nb, nn, 2))
    vind, vint = vs.copy(), vs.copy()
    for _ in range(500):
        dbemt.dbemt_step_all(dt, tau1, span, vs, vs, dt, vind, vint)
    np.testing.assert_allclose(vind, vs, rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(vint, vs, rtol=1e-13, atol=1e-14)


@pytest.mark.skipif(not rosco_data.rosco_available(), reason="rosco package not installed: NREL 5-MW AeroDyn files")
@pytest.mark.parametrize("U, rpm, pitch", [(8.0, 9.2, 0.0), (11.4, 12.1, 0.0), (18.0, 12.1, 14.9)])
def test_rotor_at_the_fixed_point_equals_quasi_steady_bem(U, rpm, pitch):
    """Tilted, coned rotor (the Pitt-Peters skew correction acts after the DBEMT inductions)."""
    from openfloat.io.aerodyn import read_aerodyn
    from openfloat.modules.aero import bem
    from openfloat.modules.aero.rotor_geometry import rigid_rotor_nodes, shaft_axis
    from openfloat.modules.aero.steady import BemWorkspace, rotor_from_aerodyn

    ad = read_aerodyn(rosco_data.nrel5mw_aerodyn_file())
    model = rotor_from_aerodyn(ad, hub_radius=1.5, precone=math.radians(-2.5), shaft_tilt=math.radians(-5.0),
                               shaft_height=90.0)
    g, pp = model.geometry, model.polars
    ws = BemWorkspace.for_model(model)
    om = rpm * math.pi / 30
    nn = g.n_nodes
    z = np.zeros(nn)
    rigid_rotor_nodes(0.4, om, 0.0, g.shaft_tilt, g.precone, np.full(3, math.radians(pitch)),
                      g.hub_position(), np.zeros(3), g.r, z, z, np.asarray(g.twist), ws.pos, ws.frames, ws.theta,
                      ws.vel)
    ws.wind[..., 0] = U
    xs = shaft_axis(g.shaft_tilt)
    v_disk = np.array([U, 0.0, 0.0])

    def solve(opts, vind):
        bem.bem_rotor(ws.pos, ws.frames, ws.theta, ws.chord, ws.r_loc, ws.dr, ws.af_idx, ws.wind, ws.vel,
                      g.hub_position(), xs, om, v_disk, 3, g.rtip, g.hub_radius, model.rho, model.kin_visc, opts,
                      bem.PITT_PETERS, pp.alpha, pp.cl, pp.cd, pp.cm, pp.sep, pp.tab_off, pp.af_off, pp.logre,
                      pp.ua, ws.ua_x, ws.alpha_prev, 0.0, ws.phi_guess, vind, ws.node, ws.force, ws.rotor)
        return ws.node.copy(), ws.force.copy(), ws.rotor.copy()

    qs = solve(bem.default_options(), np.full((3, nn, 2), np.nan))
    # the DBEMT states initialised as AeroDyn does: the quasi-steady solution
    vs = np.zeros((3, nn, 2))
    a_bar, u0 = dbemt.dbemt_inputs(qs[0], bem.N_AQS, bem.N_APQS, bem.N_VX, bem.N_VY, dbemt.disk_weights(ws.r_loc),
                                   ws.wind, ws.vel, xs, vs)
    assert 0.0 < a_bar < 0.5 and u0 == pytest.approx(U * xs[0], rel=1e-12)
    not_init = solve(bem.default_options(dbemt=True), np.full((3, nn, 2), np.nan))
    dyn = solve(bem.default_options(dbemt=True), vs)
    for k in range(3):
        np.testing.assert_array_equal(not_init[k], qs[k])            # NaN states: quasi-steady, bit for bit
    scale = np.abs(qs[1]).max()
    np.testing.assert_allclose(dyn[1], qs[1], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(dyn[2], qs[2], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(dyn[0][..., bem.N_A], qs[0][..., bem.N_A], rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------------------- rotor
@pytest.fixture
def harness(monkeypatch):
    """The prescribed-motion rigid rotor of test_aero_module_harness (registered as a structure)."""
    import importlib
    from openfloat.glue import registry

    mod = importlib.import_module("tests.unit.aero.test_aero_module_harness")
    monkeypatch.setitem(sys.modules, "h14_aero_harness", mod)
    monkeypatch.setitem(registry.REGISTRY["structure"], "prescribed_rotor", "h14_aero_harness:PrescribedRotor")
    return mod


def _wind_step_deck(tmp_path, aero, t_step, U0, U1, ramp, t_max, dt, node):
    import yaml
    from openfloat.io.aerodyn import read_aerodyn

    ad = read_aerodyn(rosco_data.nrel5mw_aerodyn_file())
    radii = 1.5 + ad.blades[0].span
    wind = tmp_path / "step.wnd"
    rows = [(0.0, U0), (t_step, U0), (t_step + ramp, U1), (1000.0, U1)]
    wind.write_text("! time speed dir vz hshr vshr vlinshr gust\n"
                    + "".join(f"{t:.4f} {u:.4f} 0 0 0 0 0 0\n" for t, u in rows))
    ch = f"AB1N{node + 1:03d}AxInd"
    deck = {"openfloat": 1, "simulation": {"dt": dt, "t_max": t_max, "integrator": "rk4"},
            "structure": {"model": "prescribed_rotor", "rpm": 9.0, "radii": radii.tolist()},
            "inflow": {"model": "uniform_file", "file": str(wind), "reference_height": 90.0,
                       "reference_length": 126.0},
            "aero": {"model": "bem", "rosco": "NREL-5MW", "tower_influence": "none", "tower_drag": False,
                     "unsteady": "none", "skew": False, "node_channels": [ch], **aero}}
    f = tmp_path / f"deck_{aero.get('dynamic_inflow')}.yaml"
    f.write_text(yaml.safe_dump(deck))
    return f, ch


def _wind_step_run(tmp_path, harness, aero, t_step, U0, U1, ramp, t_max, dt, node):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    f, ch = _wind_step_deck(tmp_path, aero, t_step, U0, U1, ramp, t_max, dt, node)
    sim = Simulation(load_deck(f))
    res = sim.run()
    slot = next(s for s in sim.slots if s.section == "aero")
    return res.channel("Time"), res.channel(ch), res.channel("RotThrust"), slot


@pytest.mark.skipif(not rosco_data.rosco_available(), reason="rosco package not installed: NREL 5-MW AeroDyn files")
def test_wind_step_gives_the_induction_lag_of_the_filters(tmp_path, harness):
    """Rigid rotor (no tilt or cone, uniform wind, no tower: Vx = U at every node), wind 8 -> 10 m/s
    over 0.2 s at t = 2 s, tau1 = 4 s. The quasi-steady induced velocity v_s = -a U steps; the DBEMT
    one must follow v_s(before) + dv_s (R(t - t0) - R(t - t0 - T0))/T0 (the filters' closed-form
    response to the ramp) and the thrust overshoots, then relaxes to the quasi-steady thrust."""
    tau1, t0, T0, dt = 4.0, 2.0, 0.2, 0.05
    node = 13
    t, a_qs, T_qs, _ = _wind_step_run(tmp_path, harness, {"dynamic_inflow": "none"}, t0, 8.0, 10.0, T0, 30.0, dt,
                                      node)
    t, a_dy, T_dy, slot = _wind_step_run(tmp_path, harness, {"dynamic_inflow": "dbemt_constant", "dbemt_tau1": tau1},
                                         t0, 8.0, 10.0, T0, 30.0, dt, node)
    U = np.interp(t, [0.0, t0, t0 + T0, 1000.0], [8.0, 8.0, 10.0, 10.0])
    before = t <= t0
    np.testing.assert_allclose(a_dy[before], a_qs[before], rtol=1e-9)
    np.testing.assert_allclose(T_dy[before], T_qs[before], rtol=1e-9)
    p = slot.p
    span = p.dbemt_span[0, node]
    kt = dbemt.tau2_ratio(span)
    v_qs, v_dy = -a_qs * U, -a_dy * U
    dv = v_qs[-1] - v_qs[0]
    assert abs(dv) > 0.1          # the quasi-steady induced velocity changed by a resolvable amount
    expected = v_qs[0] + dv * (_ramp_response(t - t0, tau1, kt) - _ramp_response(t - t0 - T0, tau1, kt)) / T0
    # the input is extrapolated from the last two committed steps (module.update_states), so the
    # k tau1 dv_s/dt lead comes one step late during the 4-step ramp (3 % of dv just after it)
    err = np.abs(v_dy - expected) / abs(dv)
    assert err.max() < 0.05, err.max()
    assert err[t > t0 + 1.0].max() < 0.015, err[t > t0 + 1.0].max()
    # the lag: one tau1 after the step the induced velocity has covered ~ 1 - (1-k)/(1-kt) e^-1 of the change
    i1 = np.searchsorted(t, t0 + T0 / 2 + tau1)
    frac = (v_dy[i1] - v_qs[0]) / dv
    assert 0.5 < frac < 0.9, frac
    # the induced velocity lags: more (less) of it than quasi-steady gives less (more) thrust, relaxing
    # to the quasi-steady thrust
    i_after = np.searchsorted(t, t0 + T0 + 0.5)
    assert np.sign(T_dy[i_after] - T_qs[i_after]) == np.sign(v_dy[i_after] - v_qs[i_after])
    assert abs(T_dy[i_after] / T_qs[i_after] - 1.0) > 3e-3
    assert T_dy[-1] == pytest.approx(T_qs[-1], rel=2e-3)
    assert slot.x.xd.tau1 == tau1


@pytest.mark.skipif(not rosco_data.rosco_available(), reason="rosco package not installed: NREL 5-MW AeroDyn files")
@pytest.mark.parametrize("choice", ["none", "dbemt"])
def test_restart_in_the_dbemt_transient_reproduces_the_run(tmp_path, harness, choice):
    """The DBEMT states are discrete states of the module: a checkpoint written during the induction
    lag and resumed gives the uninterrupted run (time-varying tau1, wind step at 1 s), as without DBEMT.
    Round-off: the BEM warm start (workspace, not checkpointed) converges to the solver tolerance, and
    the rotating hub-frame moments of the symmetric rotor (RtFldMyh/Mzh) are cancellation residues."""
    from openfloat.simulation import run

    f, _ = _wind_step_deck(tmp_path, {"dynamic_inflow": choice}, 1.0, 8.0, 10.0, 0.2, 6.0, 0.05, 13)
    full = run(f)
    run(f, outdir=tmp_path / "a", checkpoint_every=2.5)
    resumed = run(f, outdir=tmp_path / "b", restart=tmp_path / "a" / f"{f.stem}.chkp")
    assert full.summary["aero"]["dynamic_inflow"] == choice
    assert resumed.data.shape == full.data.shape
    scale = np.abs(full.data).max(axis=0) + 1e-3
    np.testing.assert_allclose(resumed.data / scale, full.data / scale, rtol=0, atol=2e-5)
    for ch in ("AB1N014AxInd", "RotThrust", "RotTorq"):
        np.testing.assert_allclose(resumed.channel(ch), full.channel(ch), rtol=1e-8)
