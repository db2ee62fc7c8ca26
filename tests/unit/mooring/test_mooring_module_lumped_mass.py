"""Lumped-mass mooring adapter in the coupled run (OC3-Hywind lines, 3 x 20 segments): refusal of an
unstable internal dt, static consistency with the quasi-static catenary, coupled surge response vs the
quasi-static model, fairlead end-node inertia, and a line released mid-run."""

import numpy as np
import pytest

from openfloat.core.errors import DeckError
from openfloat.core.paths import PROJECT_ROOT, reference_path

OC3_DECK = PROJECT_ROOT / "validation" / "oc3_hywind" / "deck_rigid.yaml"
LM = {"model": "lumped_mass", "n_segments": 20, "dt": 1.0e-3, "initial_settle": 10.0}


def _need_reference():
    if not reference_path("oc3_hywind").exists():
        pytest.skip("reference data ../shared/reference/oc3_hywind not found (set OPENFLOAT_REFERENCE)")


def _sim(overrides, t_max):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    return Simulation(load_deck(OC3_DECK, overrides=overrides), t_max=t_max)


def _mooring(sim):
    return next(s for s in sim.slots if s.section == "mooring")


def test_too_large_internal_dt_is_refused_with_the_dt_that_works():
    _need_reference()
    with pytest.raises(DeckError) as e:
        _sim({"mooring": dict(LM, dt=0.01)}, t_max=0.1)
    err = e.value
    assert err.key == "mooring.dt" and err.value == 0.01 and str(OC3_DECK) in str(err)
    # the limit it names (RK2: |lambda| dt <= 1) is the fastest of: the axial out-of-phase mode of a
    # 45.11 m chain segment, omega = 2/l sqrt(EA/m) (MAP CIntDamp gives zeta 0.08 < 1), and the
    # overdamped seabed contact mode (kbot d, cbot d on m + rho A Can): lambda = w (z + sqrt(z^2 - 1))
    l, EA, m, d = 902.2 / 20, 384.243e6, 77.7066, 0.09
    mt = m + 1025.0 * np.pi * d ** 2 / 4 * 0.6
    ws = np.sqrt(3.0e6 * d / mt)
    zs = 3.0e5 * d / (2 * mt * ws)
    lam = max(2.0 / l * np.sqrt(EA / m), ws * (zs + np.sqrt(zs * zs - 1)))
    limit = 1.0 / lam
    assert f"{limit:.3g}" in err.expected
    ok = float(str(err).split("use dtM <= ")[1].split(" s")[0])
    sim = _sim({"mooring": dict(LM, dt=ok)}, t_max=0.1)   # the suggested dt is accepted
    assert _mooring(sim).p.dt_internal == ok


def test_static_loads_equal_quasi_static_catenary():
    """After dynamic relaxation, the lumped-mass line loads on the platform equal the analytic catenary's
    (MoorPy-verified quasi-static model) within 1 %."""
    _need_reference()
    fix = {"structure": {"dofs": ["heave"]}}
    qs = _sim(fix, t_max=0.5)
    qs.run()
    lm = _sim(dict(fix, mooring=dict(LM, initial_settle=30.0)), t_max=0.5)
    lm.run()
    f_qs = _mooring(qs).y["fairlead_loads"]
    f_lm = _mooring(lm).y["fairlead_loads"]
    assert f_lm.force[0, 2] == pytest.approx(f_qs.force[0, 2], rel=1e-2)
    # FAIRTEN of the lumped-mass model is the top segment's tension (as MoorDyn): the catenary tension
    # half a segment below the fairlead, T = T_F - w (l/2) sin(theta_F), sin(theta_F) = V_F / T_F
    w = (77.7066 - 1025.0 * np.pi * 0.09 ** 2 / 4) * 9.80665
    out = _mooring(qs).w.qs._out
    T_F = np.hypot(out[:, 0], out[:, 1])
    expected = T_F - w * (902.2 / 40) * out[:, 1] / T_F
    np.testing.assert_allclose(_mooring(lm).w.fair_ten, expected, rtol=3e-3)


def test_fairlead_end_node_inertia_is_in_the_acceleration_jacobian():
    _need_reference()
    sim = _sim({"mooring": LM}, t_max=0.1)
    sim.run()
    slot = _mooring(sim)
    jac = slot.y["fairlead_loads"].acc_jacobian
    # end node: (m + rho A Can) l/2 transverse, (m + rho A Cat) l/2 tangential (MAP Ca = 0.6, Cat = 0)
    l, m, A = 902.2 / 20, 77.7066, np.pi * 0.09 ** 2 / 4
    trans, tang = (m + 1025.0 * A * 0.6) * l / 2, m * l / 2
    assert -np.trace(jac[:3, :3]) == pytest.approx(3 * (2 * trans + tang), rel=1e-9)
    # symmetric (it is a mass matrix) and its rotational block carries the fairlead lever arms
    np.testing.assert_allclose(jac, jac.T, atol=1e-6 * abs(jac).max())
    assert -jac[4, 4] > 3 * trans * 69.0 ** 2


def test_coupled_surge_response_close_to_quasi_static():
    """Released from 10 m surge, 40 s of surge with dynamic lines follow the quasi-static mooring within a
    few percent of the swing, lagging it (line drag adds damping); halving the internal dt changes nothing."""
    _need_reference()
    over = {"structure": {"dofs": ["surge", "heave", "pitch"], "initial": {"surge": 10.0}}}
    r_qs = _sim(over, t_max=40.0).run()
    r_lm = _sim(dict(over, mooring=LM), t_max=40.0).run()
    r_lm2 = _sim(dict(over, mooring=dict(LM, dt=5e-4)), t_max=40.0).run()
    x_qs, x_lm = r_qs.channel("PtfmSurge"), r_lm.channel("PtfmSurge")
    assert x_qs[-1] < -1.0   # it has swung through the equilibrium
    swing = 10.0 - x_qs[-1]
    assert np.max(np.abs(x_lm - x_qs)) < 0.06 * swing
    assert x_lm[-1] > x_qs[-1]   # more damping with dynamic lines
    np.testing.assert_allclose(r_lm.channel("FAIRTEN2"), r_qs.channel("FAIRTEN2"), rtol=0.03)
    np.testing.assert_allclose(r_lm2.channel("PtfmSurge"), x_lm, atol=1e-3)


def test_line_released_mid_run():
    _need_reference()
    res = _sim({"mooring": dict(LM, failures=[{"line": 1, "time": 1.0, "end": "B"}], mbl=[6e6, 6e6, 6e6])},
               t_max=3.0).run()
    t = res.time
    f1 = res.channel("FAIRTEN1")
    assert np.all(f1[t < 0.99] > 8e5) and np.all(f1[t >= 1.0] == 0.0)
    assert np.all(res.channel("FAIRTEN2") > 8e5)
    m = res.summary["mooring"]
    assert m["failures"][0]["line"] == 1 and m["failures"][0]["time"] == pytest.approx(1.0)
    assert m["lines"][0]["broken"] and m["lines"][0]["safety_factor"] == pytest.approx(6e6 / m["lines"][0]["max_tension_n"])
    # the platform is pulled towards the remaining lines (-x): surge acceleration sets in after the break
    assert res.channel("PtfmSurge")[-1] < res.channel("PtfmSurge")[t < 1.0][-1] - 1e-3
