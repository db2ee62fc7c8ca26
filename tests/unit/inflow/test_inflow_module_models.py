"""Inflow module in the coupled glue (prescribed-rotor harness of tests/unit/aero, no aero):

* steady power-law and log-law shear at the moving blade nodes vs the closed-form profiles;
* turbulent box: cached on disk by a settings hash (second build reads the cache, identical field),
  another seed gives another field; the module samples the field as GridWindField does;
* .bts: a generated field written as TurbSim .bts and read by the module (round trip);
* IEC EOG at hub height vs the IEC 61400-1 formula; NPD series mean vs the NPD profile.
"""

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

_HARNESS = Path(__file__).resolve().parents[1] / "aero" / "test_aero_module_harness.py"


@pytest.fixture(autouse=True)
def _registered(monkeypatch):
    spec = importlib.util.spec_from_file_location("h14_inflow_harness", _HARNESS)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    from openfloat.glue import registry
    monkeypatch.setitem(sys.modules, "h14_inflow_harness", mod)
    monkeypatch.setitem(registry.REGISTRY["structure"], "prescribed_rotor", "h14_inflow_harness:PrescribedRotor")


RADII = [float(r) for r in np.linspace(3.0, 63.0, 7)]


def _sim(tmp_path, inflow, t_max=0.2, dt=0.05, rpm=10.0, name="deck.yaml"):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    deck = {"openfloat": 1, "simulation": {"dt": dt, "t_max": t_max, "integrator": "rk4"},
            "structure": {"model": "prescribed_rotor", "rpm": rpm, "radii": RADII, "tilt_deg": -5.0},
            "inflow": inflow}
    f = tmp_path / name
    f.write_text(yaml.safe_dump(deck))
    return Simulation(load_deck(f))


def _inflow(sim):
    return next(s for s in sim.slots if s.section == "inflow")


def test_steady_power_and_log_shear_at_blade_nodes(tmp_path):
    sim = _sim(tmp_path, {"model": "steady", "speed": 10.0, "reference_height": 90.0, "shear_exponent": 0.2})
    sim.run()
    slot = _inflow(sim)
    z = sim.structure.y["blades"].position[:, 2]
    np.testing.assert_allclose(slot.y["wind_blades"][:, 0], 10.0 * (z / 90.0) ** 0.2, rtol=1e-12)
    assert np.all(slot.y["wind_blades"][:, 1:] == 0.0)
    zt = sim.structure.y["tower"].position[:, 2]
    np.testing.assert_allclose(slot.y["wind_tower"][:, 0], np.where(zt > 0, 10.0 * (zt / 90.0) ** 0.2, 0.0))
    sim2 = _sim(tmp_path, {"model": "steady", "speed": 10.0, "reference_height": 90.0, "shear": "log",
                           "roughness": 0.03, "direction_deg": 10.0})
    res = sim2.run()
    slot = _inflow(sim2)
    u = 10.0 * np.log(z / 0.03) / math.log(90.0 / 0.03)
    np.testing.assert_allclose(slot.y["wind_blades"][:, 0], u * math.cos(math.radians(10.0)), rtol=1e-12)
    np.testing.assert_allclose(slot.y["wind_blades"][:, 1], -u * math.sin(math.radians(10.0)), rtol=1e-12)
    assert res.channel("Wind1VelX")[0] == pytest.approx(10.0 * math.cos(math.radians(10.0)))


def test_steady_ramp_and_log_without_roughness_error(tmp_path):
    from openfloat.core.errors import DeckError
    res = _sim(tmp_path, {"model": "steady", "speed": 10.0, "reference_height": 90.0, "ramp_time": 10.0,
                          "ramp_start_speed": 4.0}, t_max=12.0, dt=0.5).run()
    np.testing.assert_allclose(res.channel("Wind1VelX"), np.interp(res.time, [0, 10], [4.0, 10.0]), atol=1e-12)
    with pytest.raises(DeckError, match="roughness"):
        _sim(tmp_path, {"model": "steady", "speed": 10.0, "reference_height": 90.0, "shear": "log"})


def _box(tmp_path, seed=3):
    return {"model": "turbulent_box", "mean_speed": 11.4, "reference_height": 90.0, "turbulence_class": "B",
            "ny": 8, "nz": 8, "width": 140.0, "height": 140.0, "duration": 40.0, "dt": 0.25, "seed": seed,
            "cache_dir": str(tmp_path / "cache")}


def test_turbulent_box_cache_seed_and_sampling(tmp_path):
    s1 = _sim(tmp_path, _box(tmp_path))
    f1 = _inflow(s1).p.field
    files = list((tmp_path / "cache").glob("kaimal_*.npz"))
    assert len(files) == 1
    s2 = _sim(tmp_path, _box(tmp_path))
    assert "[cached]" in _inflow(s2).p.description
    np.testing.assert_array_equal(_inflow(s2).p.field.velocity, f1.velocity)
    s3 = _sim(tmp_path, _box(tmp_path, seed=4))
    assert len(list((tmp_path / "cache").glob("kaimal_*.npz"))) == 2
    assert not np.allclose(_inflow(s3).p.field.velocity, f1.velocity)
    # the module samples the field at the displaced node positions at time t
    res = s1.run()
    slot = _inflow(s1)
    pts = s1.structure.y["blades"].position
    np.testing.assert_allclose(slot.y["wind_blades"], f1.velocity_at(pts, res.time[-1]), rtol=1e-12)
    # sigma_u near the hub: the NTM class B value times the share of the Kaimal variance a 40 s,
    # 0.25 s box resolves, within the sampling error of four points of one short box
    from openfloat.modules.inflow import kaimal
    u = f1.velocity[:, 3:5, 3:5, 0].astype(float)
    frac = kaimal.discrete_variance_fraction(160, 0.25, 8.1 * 0.7 * 60.0, 11.4)
    assert u.std(axis=0).mean() == pytest.approx(kaimal.ntm_sigma(11.4, "B") * math.sqrt(frac), rel=0.3)


def test_one_stacked_evaluation_equals_one_call_per_point_set(tmp_path):
    """calc_output evaluates blades, tower and hub in one stacked call: identical to evaluating the
    field at each point set separately (the former path), at several times of a run."""
    from openfloat.modules.inflow.wind_field import gather_points
    a, b, c = np.arange(12.0).reshape(4, 3), np.zeros((0, 3)), -np.ones((1, 3))
    out = np.full((5, 3), np.nan)
    gather_points(a, b, c, out)
    np.testing.assert_array_equal(out, np.concatenate([a, b, c]))
    for inflow in (_box(tmp_path), {"model": "steady", "speed": 10.0, "reference_height": 90.0,
                                    "shear_exponent": 0.2, "direction_deg": 5.0}):
        sim = _sim(tmp_path, inflow, t_max=0.3)
        sim.run()
        slot = _inflow(sim)
        m, f, ys = sim.structure.y, slot.p.field, slot.y
        for t in (0.0, 0.13, 0.3):
            y = slot.module.calc_output(t, slot.u, slot.p, slot.x, slot.w)
            assert y is ys
            np.testing.assert_array_equal(y["wind_blades"], f.velocity_at(m["blades"].position, t))
            np.testing.assert_array_equal(y["wind_tower"], f.velocity_at(m["tower"].position, t))
            np.testing.assert_array_equal(y["wind_hub"], f.velocity_at(m["hub"].position, t)[0])
            assert y["wind_hub"].shape == (3,)


def test_bts_file_round_trip_through_the_module(tmp_path):
    from openfloat.io.turbsim_bts import write_bts
    box = _inflow(_sim(tmp_path, _box(tmp_path))).p.field
    path = tmp_path / "wind.bts"
    write_bts(path, box)
    sim = _sim(tmp_path, {"model": "bts", "file": str(path)})
    res = sim.run()
    slot = _inflow(sim)
    pts = sim.structure.y["blades"].position
    expect = box.velocity_at(pts, res.time[-1])
    span = float(box.velocity.max() - box.velocity.min())
    np.testing.assert_allclose(slot.y["wind_blades"], expect, atol=span / 2 ** 15 * 2)   # int16 quantisation
    assert res.channel("Wind1VelX")[0] == pytest.approx(float(box.velocity_at([[0, 0, 90.0]], 0.0)[0, 0]),
                                                        abs=span / 2 ** 14)


def test_iec_eog_at_hub_height(tmp_path):
    from openfloat.modules.inflow import iec_events, kaimal
    cfg = {"model": "iec_event", "event": "EOG", "mean_speed": 11.4, "reference_height": 90.0,
           "rotor_diameter": 126.0, "t_start": 2.0, "dt": 0.05}
    res = _sim(tmp_path, cfg, t_max=14.0, dt=0.05).run()
    vg = iec_events.eog_magnitude(11.4, kaimal.ntm_sigma(11.4, "A"), 126.0, 90.0, "I")
    tau = np.clip(res.time - 2.0, 0.0, 10.5)
    expect = 11.4 - 0.37 * vg * np.sin(3 * np.pi * tau / 10.5) * (1 - np.cos(2 * np.pi * tau / 10.5))
    np.testing.assert_allclose(res.channel("Wind1VelX"), expect, atol=1e-9)


def test_npd_series_mean_matches_profile(tmp_path):
    from openfloat.modules.inflow import shear
    cfg = {"model": "npd", "mean_speed": 12.0, "reference_height": 90.0, "duration": 600.0, "dt": 0.5, "seed": 7}
    sim = _sim(tmp_path, cfg)
    f = _inflow(sim).p.field
    assert f.speed.mean() == pytest.approx(12.0, rel=1e-6)
    # the uniform field carries the NPD profile slope at hub height as its power-law exponent
    u0 = shear.npd_u0_from_speed(12.0, 90.0)
    z = np.array([80.0, 100.0])
    slope_npd = np.diff(np.log(shear.npd_profile(z, u0))) / np.diff(np.log(z))
    assert f.vshr[0] == pytest.approx(float(slope_npd[0]), rel=0.01)
