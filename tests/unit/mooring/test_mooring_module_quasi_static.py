"""Quasi-static mooring adapter in the coupled run: OC3-Hywind stiffness vs MoorPy at the running pose,
line failure mid-run, reach check before the run, MoorDyn/MAP inputs, channels and summary."""

import json

import numpy as np
import pytest

from openfloat.core.errors import DeckError
from openfloat.core.paths import PROJECT_ROOT, reference_path

OC3_DECK = PROJECT_ROOT / "validation" / "oc3_hywind" / "deck_rigid.yaml"
OC3_MAP = ("oc3_hywind", "openfast", "NRELOffshrBsline5MW_OC3Hywind_MAP.dat")


def _need_reference():
    if not reference_path("oc3_hywind").exists():
        pytest.skip("reference data ../shared/reference/oc3_hywind not found (set OPENFLOAT_REFERENCE)")


def _sim(overrides, t_max):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    return Simulation(load_deck(OC3_DECK, overrides=overrides), t_max=t_max)


def _slot(sim):
    return next(s for s in sim.slots if s.section == "mooring")


def _moorpy_oc3():
    mp = pytest.importorskip("moorpy")
    from openfloat.io.map_input import read_map_input

    spec = read_map_input(reference_path(*OC3_MAP), depth=320.0)
    ms = mp.System(depth=spec.depth, rho=spec.rho, g=spec.g)
    for t in spec.line_types.values():
        ms.addLineType(t.name, t.diameter, t.mass_per_length, t.EA, name=t.name)
    body = ms.addBody(-1, np.zeros(6))
    ids = {}
    for p in spec.points:
        ms.addPoint(1, np.array(p.position, float))
        if p.kind == "body":
            body.attachPoint(len(ms.pointList), np.array(p.position, float))
        ids[p.id] = len(ms.pointList)
    for ln in spec.lines:
        ms.addLine(ln.length, ln.line_type, pointA=ids[ln.point_a], pointB=ids[ln.point_b])
    ms.initialize()
    return ms, body


def _scaled_error(K, Kref):
    scale = np.sqrt(np.outer(np.abs(np.diag(Kref)), np.abs(np.diag(Kref))))
    return float(np.max(np.abs(K - Kref) / scale))


def test_running_stiffness_equals_moorpy_on_oc3():
    """6x6 stiffness of the adapter inside a running OC3 simulation (platform displaced in surge and heave)
    equals MoorPy's coupled stiffness at the same pose within 0.5 %."""
    _need_reference()
    sim = _sim({"structure": {"dofs": ["surge", "heave"], "initial": {"surge": 12.0}}}, t_max=4.0)
    sim.run()
    slot = _slot(sim)
    pos = slot.u["platform"].position[0].copy()
    assert pos[0] > 5.0   # still well displaced
    K = slot.module.stiffness(slot.u, slot.p, slot.x, slot.w)
    ms, body = _moorpy_oc3()
    body.setPosition(np.array([pos[0], pos[1], pos[2], 0.0, 0.0, 0.0]))
    ms.solveEquilibrium(tol=1e-6)
    Kref = ms.getCoupledStiffnessA()
    assert _scaled_error(K, Kref) < 5e-3
    # the loads the adapter put on the platform equal MoorPy's line forces at that pose
    f_ref = body.getForces(lines_only=True)
    np.testing.assert_allclose(slot.y["fairlead_loads"].force[0], f_ref[:3], rtol=5e-3, atol=5e-3 * abs(f_ref[2]))
    # and the surge stiffness differs from the one at rest (it is evaluated at the running pose)
    K0 = np.array(sim.structure and slot.w.stiffness0)
    assert abs(K[0, 0] - K0[0, 0]) > 0.02 * K0[0, 0]


def test_line_breaks_at_time_channels_zero_and_event_in_summary(tmp_path):
    _need_reference()
    from openfloat.simulation import run

    res = run(OC3_DECK, outdir=tmp_path, t_max=6.0,
              overrides={"mooring": {"failures": [{"line": 2, "time": 3.0}], "mbl": [6.0e6, 6.0e6, 6.0e6]}})
    t = res.time
    f2, a2 = res.channel("FAIRTEN2"), res.channel("ANCHTEN2")
    assert np.all(f2[t < 2.99] > 8e5) and np.all(f2[t >= 3.0] == 0.0) and np.all(a2[t >= 3.0] == 0.0)
    assert np.all(res.channel("FAIRTEN1") > 5e5)
    # the platform now drifts away from the broken line's anchor (line 2 at 120 deg)
    summ = json.loads((tmp_path / "summary.json").read_text())["mooring"]
    assert summ["failures"] == [{"time": 3.0, "event": "break", "line": 2, "end": "B", "reason": "time",
                                 "tension_n": pytest.approx(f2[t < 3.0][-1], rel=1e-3)}]
    lines = {e["line"]: e for e in summ["lines"]}
    assert lines[2]["broken"] and not lines[1]["broken"]
    for e in summ["lines"]:
        assert e["safety_factor"] == pytest.approx(6.0e6 / e["max_tension_n"])
    assert summ["min_safety_factor"] == pytest.approx(min(e["safety_factor"] for e in summ["lines"]))


def test_line_breaks_above_a_tension():
    """Platform released 10 m downwind of line 1's anchor: lines 2/3 tighten; line 2 fails when its tension
    crosses a threshold between its rest and its offset tension."""
    _need_reference()
    sim = _sim({"structure": {"dofs": ["surge", "sway", "heave"]}}, t_max=1.0)
    T_rest = sim.run().channel("FAIRTEN2")[0]
    sim = _sim({"structure": {"dofs": ["surge", "sway", "heave"], "initial": {"surge": 10.0}}}, t_max=1.0)
    T_off = sim.run().channel("FAIRTEN2")[0]
    assert T_off > T_rest * 1.1
    thr = 0.5 * (T_rest + T_off)
    sim = _sim({"structure": {"dofs": ["surge", "sway", "heave"], "initial": {"surge": 10.0}},
                "mooring": {"failures": [{"line": 2, "tension": float(thr)}]}}, t_max=1.0)
    res = sim.run()
    ev = res.summary["mooring"]["failures"]
    assert len(ev) == 1 and ev[0]["line"] == 2 and ev[0]["reason"] == "tension" and ev[0]["tension_n"] >= thr
    assert res.channel("FAIRTEN2")[-1] == 0.0


def _inline(length=902.2, **extra):
    m = {"model": "quasi_static", "file": None,
         "line_types": [{"name": "chain", "diameter": 0.09, "mass_per_length": 77.7066, "ea": 384.243e6,
                         "cb": 0.001,
                         "mbl": 8.0e6}],
         "points": [{"id": 1, "kind": "fixed", "position": [853.87, 0.0, -320.0]},
                    {"id": 2, "kind": "body", "position": [5.2, 0.0, -70.0]}],
         "lines": [{"line_type": "chain", "point_a": 1, "point_b": 2, "length": length}],
         "repeat_deg": [240.0, 120.0]}
    m.update(extra)
    return {"mooring": m}


def test_inline_yaml_equals_map_file():
    _need_reference()
    r_map = _sim({}, t_max=0.1).run()
    r_yaml = _sim(_inline(), t_max=0.1).run()
    for c in ("FAIRTEN1", "FAIRTEN2", "FAIRTEN3", "ANCHTEN1", "PtfmSurge", "PtfmHeave"):
        np.testing.assert_allclose(r_yaml.channel(c), r_map.channel(c), rtol=1e-9, atol=1e-9)
    assert r_yaml.summary["mooring"]["lines"][0]["mbl_n"] == 8.0e6


def test_moordyn_file_in_the_deck(tmp_path):
    _need_reference()
    from openfloat.io.map_input import read_map_input
    from openfloat.io.moordyn_input import write_moordyn_input

    spec = read_map_input(reference_path(*OC3_MAP), depth=320.0)
    f = write_moordyn_input(spec, tmp_path / "oc3_moordyn.dat")
    r_md = _sim({"mooring": {"file": str(f), "format": "moordyn"}}, t_max=0.1).run()
    r_map = _sim({}, t_max=0.1).run()
    np.testing.assert_allclose(r_md.channel("FAIRTEN1"), r_map.channel("FAIRTEN1"), rtol=1e-6)


def test_line_that_cannot_reach_its_anchor_is_refused_before_the_run():
    _need_reference()
    with pytest.raises(DeckError) as e:
        _sim(_inline(length=700.0), t_max=0.1)
    msg = str(e.value)
    assert "cannot reach its anchor" in msg and "line 1" in msg and e.value.key.startswith("mooring.lines")
    assert str(OC3_DECK) in msg
    # slightly short: reaches only with an implausible stretch (checked on the catenary solution)
    with pytest.raises(DeckError, match="cannot reach its anchor"):
        _sim(_inline(length=845.0, max_strain=0.02), t_max=0.1)
    # too short for the minimum breaking load
    with pytest.raises(DeckError, match="minimum breaking load"):
        _sim(_inline(length=860.0), t_max=0.1)


def test_unknown_line_type_and_bad_failure_line():
    _need_reference()
    d = _inline()
    d["mooring"]["lines"][0]["line_type"] = "chian"
    with pytest.raises(DeckError, match="did you mean 'chain'"):
        _sim(d, t_max=0.1)
    with pytest.raises(DeckError, match="unknown line") as e:
        _sim({"mooring": {"failures": [{"line": 4, "time": 1.0}]}}, t_max=0.1)
    assert e.value.key == "mooring.failures[0].line"


def test_node_position_channels_end_at_anchor_and_fairlead():
    _need_reference()
    res = _sim({"mooring": {"node_outputs": [1], "node_output_count": 6}}, t_max=0.1).run()
    anchor = [res.channel(f"L1N0p{c}")[-1] for c in "xyz"]
    fair = [res.channel(f"L1N5p{c}")[-1] for c in "xyz"]
    np.testing.assert_allclose(anchor, [853.87, 0.0, -320.0], atol=1e-6)
    surge, heave = res.channel("PtfmSurge")[-1], res.channel("PtfmHeave")[-1]
    np.testing.assert_allclose(fair, [5.2 + surge, 0.0, -70.0 + heave], atol=0.05)
