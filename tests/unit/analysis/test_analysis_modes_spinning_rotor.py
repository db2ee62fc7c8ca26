"""``openfloat modes`` on a deck whose rotor spins (issue 18 item 3): the multi-blade coordinate
modes of the wind linearisation instead of a single-azimuth eigen-analysis; parked decks unchanged;
a clear refusal where no operating point can be formed."""

import pytest

from openfloat.core.errors import DeckError
from openfloat.core.paths import PROJECT_ROOT

EXAMPLE = PROJECT_ROOT / "examples" / "nrel5mw_land.yaml"              # 12.1 rpm, aero, 11.4 m/s
STRUCTURE = PROJECT_ROOT / "examples" / "nrel5mw_land_structure.yaml"  # parked, no aero
PARKED = PROJECT_ROOT / "validation" / "nrel5mw_land" / "deck.yaml"


@pytest.fixture(scope="module", autouse=True)
def _rosco():
    from openfloat.core.errors import DataFileError
    from openfloat.io.elastodyn import rosco_test_case_path

    try:
        rosco_test_case_path("NREL-5MW")
    except DataFileError as exc:
        pytest.skip(f"rosco NREL-5MW deck not available ({exc})")


def _count(result, label):
    return sum(m["label"] == label for m in result)


def test_spinning_rotor_with_wind_gives_mbc_modes():
    from openfloat.analysis.modes import modes

    res = modes(EXAMPLE)
    assert all("mbc" in m for m in res)
    assert res[0]["mbc"]["rotor_speed_rpm"] == pytest.approx(12.1)
    assert res[0]["mbc"]["wind"] == pytest.approx(11.4) and res[0]["mbc"]["aero"]
    # structure damped + aerodynamic damping: no negative ratio (was -0.17 and -0.15 on flap modes)
    assert min(m["damping_ratio"] for m in res) > 0.0
    assert _count(res, "tower FA1") == 1 and _count(res, "tower SS1") == 1
    # MBC in the fixed frame: the edgewise whirl pair is split by 2P (measured 0.4107 Hz vs 0.4033 Hz)
    bw = next(m for m in res if m["label"] == "edge1 cyclic BW")
    fw = next(m for m in res if m["label"] == "edge1 cyclic FW")
    two_p = 2.0 * 12.1 / 60.0
    assert fw["damped_frequency_hz"] - bw["damped_frequency_hz"] == pytest.approx(two_p, rel=0.05)


def test_spinning_structure_without_aero_has_positive_structural_damping():
    """No aero: only ElastoDyn's structural damping (positive), so every oscillatory mode is damped;
    the tower frequencies stay within 3 % of the parked rotor's (no centrifugal effect on the tower)."""
    from openfloat.analysis.modes import find_mode, modes

    spin = modes(STRUCTURE, overrides={"structure": {"dofs": {"generator": True},
                                                     "initial": {"rotor_speed": 12.1, "tower_fa": 0.0}}})
    assert all("mbc" in m and not m["mbc"]["aero"] for m in spin)
    osc = [m for m in spin if m["damped_frequency_hz"] > 1e-3]
    assert osc and min(m["damping_ratio"] for m in osc) > 0.0
    parked = modes(STRUCTURE)
    assert all("mbc" not in m for m in parked)
    for lab in ("tower FA1", "tower SS1"):
        assert find_mode(spin, lab)["frequency_hz"] == pytest.approx(find_mode(parked, lab)["frequency_hz"],
                                                                     rel=0.03), lab


def test_parked_deck_unchanged():
    """The FAST Table 9-1 deck (rotor at rest): single-azimuth analysis with the blade labels of
    openfloat.analysis.modes (its frequencies are checked by test_validation_nrel5mw_land_modes)."""
    from openfloat.analysis.modes import modes

    res = modes(PARKED)
    assert all("mbc" not in m for m in res)
    assert _count(res, "blade flap1 (asymmetric)") == 2 and _count(res, "tower SS1") == 1


def test_spinning_rotor_refusals_point_to_linearize():
    from openfloat.analysis.modes import modes

    # rotor speed held (generator DOF off) on a tower under gravity: periodic, refused
    with pytest.raises(DeckError, match="openfloat linearize DECK --wind U") as exc:
        modes(STRUCTURE, rotor_speed_rpm=12.1)
    assert "structure.dofs.generator" in str(exc.value)
    # aero without a positive steady wind: no operating point to linearise about
    with pytest.raises(DeckError, match="linearize") as exc:
        modes(EXAMPLE, overrides={"inflow": {"speed": 0.0}})
    assert "inflow.speed" in str(exc.value)
