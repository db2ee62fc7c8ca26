"""ServoDyn's simple torque laws (servo model ``simple``): the law against the ServoDyn equations
evaluated independently here, and the closed loop on the one-DOF rotor harness against the analytic
equilibrium N T(N Omega) = Q_aero."""

from __future__ import annotations

import math

import numpy as np
import pytest

from openfloat.core.errors import DeckError
from openfloat.modules.servo.simple_torque import SimpleTorqueParams, simple_torque
from test_servo_module_harness import harness, write_deck  # noqa: F401  (fixture)

RPM = math.pi / 30.0
# a simple-VS set in ServoDyn's units (rpm, N-m, N-m/rpm^2, %), NREL 5-MW-like
RT_SPD, RT_TQ, K_RPM, SLIP = 1161.963, 43093.55, 0.0255764, 10.0


def _servodyn_vs(w, wr, tr, k, slip):
    """ServoDyn SrvD_SetParameters + DrvTrTrq (VSContrl = 1), written out directly (SI, slip fraction)."""
    sync = wr / (1 + slip)
    slope = tr / (wr - sync)
    trans = (slope - math.sqrt(slope * (slope - 4 * k * sync))) / (2 * k)
    if w >= wr:
        return tr
    if w < trans:
        return k * w * w
    return slope * (w - sync)


def _vs_params():
    return SimpleTorqueParams(law="variable_speed", rated_speed=RT_SPD * RPM, rated_torque=RT_TQ,
                              rgn2_k=K_RPM / RPM ** 2, slip=SLIP / 100)


def test_variable_speed_law_matches_servodyn_equations_in_every_region():
    p = _vs_params()
    v = p.to_array()
    wr, k = RT_SPD * RPM, K_RPM / RPM ** 2
    for w in np.linspace(0.0, 1.3 * wr, 301):
        assert simple_torque(w, v) == pytest.approx(_servodyn_vs(w, wr, RT_TQ, k, SLIP / 100), rel=1e-13, abs=1e-9)
    # the transition speed is where the quadratic meets the region-2.5 line (continuity)
    sync = wr / 1.1
    slope = RT_TQ / (wr - sync)
    w_t = (slope - math.sqrt(slope * (slope - 4 * k * sync))) / (2 * k)
    assert k * w_t ** 2 == pytest.approx(slope * (w_t - sync), rel=1e-12)
    assert simple_torque(w_t * (1 - 1e-9), v) == pytest.approx(simple_torque(w_t * (1 + 1e-9), v), rel=1e-6)
    assert simple_torque(wr, v) == RT_TQ


def test_variable_speed_law_without_slip_or_without_region2():
    wr = RT_SPD * RPM
    v0 = SimpleTorqueParams(law="variable_speed", rated_speed=wr, rated_torque=RT_TQ, rgn2_k=2.0, slip=0.0).to_array()
    assert simple_torque(0.99 * wr, v0) == pytest.approx(2.0 * (0.99 * wr) ** 2)   # region 2 up to rated
    assert simple_torque(wr, v0) == RT_TQ
    v1 = SimpleTorqueParams(law="variable_speed", rated_speed=wr, rated_torque=RT_TQ, rgn2_k=0.0, slip=0.1).to_array()
    sync = wr / 1.1
    assert simple_torque(0.9 * sync, v1) == 0.0                       # flat region 2 (K = 0) below sync
    assert simple_torque(0.5 * (sync + wr), v1) == pytest.approx(RT_TQ / (wr - sync) * (0.5 * (wr - sync)))


def test_induction_generator_law_and_pullout():
    ws, s, tr, por = 1200 * RPM, 0.02, 40000.0, 2.0
    v = SimpleTorqueParams(law="induction", sync_speed=ws, slip=s, rated_torque=tr, pullout_ratio=por).to_array()
    assert simple_torque(ws * (1 + s), v) == pytest.approx(tr)          # rated slip -> rated torque
    assert simple_torque(ws * (1 - s), v) == pytest.approx(-tr)         # motoring
    assert simple_torque(ws * (1 + 3 * s), v) == pytest.approx(por * tr)  # beyond pull-out slip r s ws
    assert simple_torque(ws * (1 - 3 * s), v) == pytest.approx(-por * tr)


def test_no_transition_speed_is_a_clear_error():
    with pytest.raises(DeckError, match="transition"):
        SimpleTorqueParams(law="variable_speed", rated_speed=100.0, rated_torque=1000.0, rgn2_k=50.0, slip=0.1)


def test_simple_model_closed_loop_settles_where_the_law_balances_the_aero_torque(harness, tmp_path):
    """Region 2 of the law: N K (N Omega)^2 = Q  ->  Omega = sqrt(Q / (N^3 K)); pitch stays at
    initial_pitch (PCMode 0)."""
    from openfloat.simulation import run

    N, K = 97.0, K_RPM / RPM ** 2
    q = 2.0e6                                            # N-m on the LSS
    omega_eq = math.sqrt(q / (N ** 3 * K))
    servo = {"model": "simple", "initial_pitch": 3.0,
             "simple": {"law": "variable_speed", "rated_speed": RT_SPD, "rated_torque": RT_TQ, "rgn2_k": K_RPM,
                        "slip_percent": SLIP}}
    deck = write_deck(tmp_path, structure={"rotor_speed": 0.9 * omega_eq / RPM, "idle_torque": q, "inertia": 2.0e5,
                                           "yaw_rate": 0.0}, servo=servo, t_max=20.0)
    r = run(deck)
    assert r.diverged is None
    assert r.channel("RotSpeed")[-1] == pytest.approx(omega_eq / RPM, rel=1e-4)
    assert r.channel("GenTq")[-1] * 1e3 == pytest.approx(q / N, rel=1e-4)
    np.testing.assert_allclose(r.channel("BldPitch1"), 3.0, atol=1e-12)


def test_imported_pitch_manoeuvre_and_generator_stop_behave_as_servodyn(harness, tmp_path):
    """A ServoDyn file with the simple VS law, a pitch manoeuvre (TPitManS 2 s, PitManRat 2 deg/s to
    BlPitchF 90 deg) and TimGenOf 4 s, imported and run on the harness: the pitch holds ElastoDyn's
    BlPitch until 2 s, then ramps linearly at 2 deg/s (ServoDyn's override manoeuvre); the torque law
    keeps acting through the manoeuvre and the generator is off for good from 4 s."""
    import yaml

    from openfloat.io.openfast_deck.context import FstContext, ModuleFile
    from openfloat.io.openfast_deck.servodyn import map_servodyn
    from openfloat.simulation import run

    (tmp_path / "ed.dat").write_text("--- ElastoDyn ---\nsynthetic\n3  NumBl  - blades\n2.5  BlPitch(1)  - deg\n"
                                     "2.5  BlPitch(2)  - deg\n2.5  BlPitch(3)  - deg\n97  GBRatio  - ratio\n")
    (tmp_path / "case.fst").write_text('--- OpenFAST ---\nsynthetic\n6  TMax  - s\n"ed.dat"  EDFile  - ED file\n')
    lines = ["--- SERVODYN ---", "synthetic", '"default"  DT  - s', "0  PCMode  - none", "0  TPCOn  - s"]
    lines += [f"2.0  TPitManS({k})  - s" for k in (1, 2, 3)] + [f"2  PitManRat({k})  - deg/s" for k in (1, 2, 3)]
    lines += [f"90  BlPitchF({k})  - deg" for k in (1, 2, 3)]
    lines += ["1  VSContrl  - simple VS", "94.4  GenEff  - %", "True  GenTiStr  - flag", "True  GenTiStp  - flag",
              "0  TimGenOn  - s", "4.0  TimGenOf  - s", f"{RT_SPD}  VS_RtGnSp  - rpm", f"{RT_TQ}  VS_RtTq  - N-m",
              f"{K_RPM}  VS_Rgn2K  - N-m/rpm^2", f"{SLIP}  VS_SlPc  - %", "0  HSSBrMode  - none", "0  YCMode  - none"]
    (tmp_path / "sd.dat").write_text("\n".join(lines) + "\n")
    ctx = FstContext(fst=ModuleFile.read(tmp_path / "case.fst", "OpenFAST"))
    ctx.t_max, ctx.dt = 6.0, 0.0125
    deck: dict = {}
    map_servodyn(ctx, ModuleFile.read(tmp_path / "sd.dat", "ServoDyn"), deck)
    q = 2.0e6
    path = write_deck(tmp_path, structure={"rotor_speed": 9.3, "idle_torque": q, "inertia": 2.0e5, "yaw_rate": 0.0},
                      servo=deck["servo"], t_max=6.0)
    r = run(path)
    assert r.diverged is None
    t, pitch, tq = r.time, r.channel("BldPitch1"), r.channel("GenTq")
    expected = np.where(t < 2.0, 2.5, 2.5 + 2.0 * (t - 2.0))
    # ideal actuator (PCMode 0: the command is the pitch), the ramp sampled at the controller dt: at
    # most one sample (2 deg/s x 0.0125 s) behind ServoDyn's continuous ramp
    assert deck["servo"]["pitch_actuator"]["order"] == 0
    np.testing.assert_allclose(pitch[t <= 2.0], 2.5, atol=1e-9)
    lag = expected - pitch
    assert np.all(lag > -1e-9) and np.all(lag <= 2.0 * 0.0125 + 1e-9)
    assert np.all(tq[(t > 2.0) & (t < 3.95)] > 0)           # torque law on during the manoeuvre
    np.testing.assert_allclose(tq[t > 4.05], 0.0, atol=0.0)  # generator off for good at TimGenOf
    assert yaml.safe_dump(deck["servo"])                     # plain YAML-level values
