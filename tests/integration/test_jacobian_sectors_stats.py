"""Jacobians per rotor-azimuth sector (simulation.jacobian_azimuth_sectors, default 12): fewer input-output
solves per step on the operating rotors, the same channel statistics (issue 19).

The flagship (NREL 5-MW on the WindStar TLP, turbulent wind and waves, 60 s) and the MIT/NREL TLP operating
deck (ROSCO, 60 s at dt 0.025 s) are run with one Jacobian for all azimuths (``jacobian_azimuth_sectors: 0``,
the integrator before the sectors) and with the default: the mean and standard deviation of every channel
that varies stay within 1e-3 of its standard deviation (measured: <= 1.2e-4 flagship, <= 3.5e-4 TLP, both on
the small sway/yaw motions) and the rhs evaluations per step fall (measured: 5.48 -> 4.68 flagship, 5.74 ->
4.91 TLP).
"""

import numpy as np
import pytest

from openfloat.core.paths import PROJECT_ROOT, reference_path
from openfloat.simulation import run

T = 60.0


def _compare(deck, over):
    one = run(deck, t_max=T, overrides={**over, "simulation": {**over.get("simulation", {}),
                                                              "jacobian_azimuth_sectors": 0}})
    sect = run(deck, t_max=T, overrides=over)
    assert one.names == sect.names
    a, b = one.data[:, 1:], sect.data[:, 1:]
    std = a.std(axis=0)
    varies = std > 1e-6 * np.abs(a).max(axis=0) + 1e-9      # skip constant / round-off-only channels
    names = np.array(one.names[1:])[varies]
    dmean = np.abs(a.mean(axis=0) - b.mean(axis=0))[varies] / std[varies]
    dstd = np.abs(a.std(axis=0) - b.std(axis=0))[varies] / std[varies]
    assert dmean.max() < 1e-3, f"mean of {names[np.argmax(dmean)]} moved by {dmean.max():.2e} std"
    assert dstd.max() < 1e-3, f"std of {names[np.argmax(dstd)]} moved by {dstd.max():.2e} std"
    steps = round(T / one.summary["dt_s"])
    rhs_one, rhs_sect = one.summary["rhs_evaluations"] / steps, sect.summary["rhs_evaluations"] / steps
    assert rhs_sect < 0.93 * rhs_one, (rhs_one, rhs_sect)
    return varies.sum()


def test_flagship_statistics_unchanged_with_fewer_solves():
    assert _compare(PROJECT_ROOT / "examples" / "nrel5mw_tlp.yaml", {"outputs": {"figures": False}}) >= 15


@pytest.mark.slow
@pytest.mark.turbines
def test_mit_tlp_operating_statistics_unchanged_with_fewer_solves():
    pytest.importorskip("rosco")
    deck = reference_path("mit_nrel_tlp", "openfast_fst", "mit_tlp_still.fst")
    if not deck.is_file():
        pytest.skip(f"reference deck not found: {deck}")
    over = {"outputs": {"figures": False}, "simulation": {"dt": 0.025},
            "servo": {"discon": {"overrides": {"LoggingLevel": 0}}}}
    assert _compare(deck, over) >= 30
