"""The servo sees the generator (HSS) speed the structure computes (ElastoDyn's HSS_Spd), not the gearbox ratio
times the rotor speed: with drivetrain torsion the two differ, and ServoDyn's electrical power and the DLL's
generator speed use the former. On the rosco NREL-5MW deck (drivetrain DOF on, ROSCO), GenPwr must equal
GenTq x GenSpeed x efficiency at every sample, with GenSpeed the structure's channel."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.turbines
def test_electrical_power_uses_the_structures_generator_speed():
    from openfloat.io.openfast_deck.fst import load_openfast_deck
    from openfloat.io.rosco_data import rosco_test_cases_dir
    from openfloat.simulation import run

    try:
        fst = rosco_test_cases_dir() / "NREL-5MW" / "NREL-5MW.fst"
    except Exception as exc:  # noqa: BLE001
        pytest.skip(f"rosco not installed ({exc})")
    deck = load_openfast_deck(fst)
    assert deck.data["structure"]["dofs"]["drivetrain"] in (None, True)
    r = run(deck, t_max=1.0)
    df = r.to_dataframe()
    eff = deck.data["servo"]["generator"]["efficiency"]
    w_gen = df["GenSpeed"].to_numpy() * np.pi / 30.0                  # rad/s, the structure's HSS speed
    expect = df["GenTq"].to_numpy() * w_gen * eff                       # kN-m x rad/s = kW
    np.testing.assert_allclose(df["GenPwr"].to_numpy(), expect, rtol=1e-9, atol=1e-6)
    # and it is not the gearbox ratio x rotor speed: the drivetrain twists in this start-up
    w_rot = df["RotSpeed"].to_numpy() * np.pi / 30.0 * deck.data["servo"]["generator"]["gearbox_ratio"]
    assert np.max(np.abs(w_rot - w_gen)) > 1e-3 * np.max(w_gen)
