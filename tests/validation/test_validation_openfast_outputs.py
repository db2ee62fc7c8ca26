"""OpenFAST decks run unchanged through the importer, against OpenFAST v5.0.0's own output of the same
decks (../shared/reference/openfast_outputs/, its README says how they were made).

Criteria (issue 14): means of RotSpeed, BldPitch1, GenPwr, RotThrust, PtfmSurge/Heave/Pitch, TwrBsMyt and the
fairlead tensions within 2 % (or 0.2 deg / 0.05 m where the mean is near zero), standard deviations within
15 %, line numbering identical. The whole table (every channel both files have) is printed by
`openfloat validate openfast_mit_tlp openfast_nrel5mw_land` and kept in docs/user/openfast_import.md.
"""

from __future__ import annotations

import pytest

from openfloat.core.paths import PROJECT_ROOT, reference_root

REF = reference_root() / "openfast_outputs"

pytestmark = [pytest.mark.reference, pytest.mark.slow]

CRITERION_CHANNELS = ("RotSpeed", "BldPitch1", "GenPwr", "RotThrust", "PtfmSurge", "PtfmHeave", "PtfmPitch",
                      "TwrBsMyt") + tuple(f"T[{i}]" for i in range(1, 9))


@pytest.fixture(scope="module")
def mit_rows(mit_tlp_openfast_run):
    """The rows of `openfloat validate openfast_mit_tlp` (checks.yaml channels, last 150 s) from the session's
    run of the deck (tests/validation/conftest.py)."""
    import yaml

    from openfloat.analysis.openfast_comparison import compare_records

    ours, ref = mit_tlp_openfast_run
    spec = yaml.safe_load((PROJECT_ROOT / "validation" / "openfast_mit_tlp" / "checks.yaml").read_text())
    t_end = float(min(ref["Time"].iloc[-1], ours["Time"].iloc[-1]))
    rows = {}
    for c in compare_records(ref, ours, spec["channels"], (t_end - 150.0, t_end), deterministic=True):
        rows[f"{c.channel} mean"] = {"reference": c.openfast_mean, "computed": c.ours_mean, "passed": c.mean_ok}
        if c.std_error is not None:
            rows[f"{c.channel} std"] = {"reference": c.openfast_std, "computed": c.ours_std,
                                        "rel_error": c.std_error, "passed": c.std_ok}
    return rows


def test_mit_tlp_means_match_openfast(mit_rows):
    bad = {q: (r["reference"], r["computed"]) for q, r in mit_rows.items()
           if q.endswith(" mean") and q[:-5] in CRITERION_CHANNELS and not r["passed"]}
    assert not bad, bad
    assert all(f"{c} mean" in mit_rows for c in CRITERION_CHANNELS)


def test_mit_tlp_tendon_numbering_is_openfasts(mit_rows):
    """MAP++ turns its repeated lines clockwise: tendon i of openfloat is OpenFAST's T[i]. The leeward and
    windward tendons differ by ~40 % in tension here, so a swapped numbering fails by far more than 1 %."""
    for i in range(1, 9):
        r = mit_rows[f"T[{i}] mean"]
        assert abs(r["computed"] - r["reference"]) <= 0.005 * r["reference"], (i, r)


def test_mit_tlp_standard_deviations_within_15_percent(mit_rows):
    """With AeroDyn's UA_Mod 3 run as Beddoes-Leishman dynamics (as AeroDyn does; docs/theory/
    tower_load_spectra.md) the fluctuations match; with its steady-state limit they were 7-25 % low."""
    bad = {q: r["rel_error"] for q, r in mit_rows.items()
           if q.endswith(" std") and q[:-4] in CRITERION_CHANNELS and not r["passed"]}
    assert not bad, bad


def test_rosco_nrel5mw_land_means_match_openfast():
    import yaml

    from openfloat.validate import openfast_rows

    if not (REF / "rosco_nrel5mw_land.out").is_file():
        pytest.skip("OpenFAST reference output not found")
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir
        rosco_test_cases_dir()
    except Exception as exc:  # noqa: BLE001
        pytest.skip(f"rosco package not available ({exc})")
    case = PROJECT_ROOT / "validation" / "openfast_nrel5mw_land"
    spec = yaml.safe_load((case / "checks.yaml").read_text())
    rows = {r["quantity"]: r for r in openfast_rows("openfast_nrel5mw_land", case, spec)}
    bad = {q: (r["reference"], r["computed"]) for q, r in rows.items()
           if q.endswith(" mean") and q[:-5] in ("RotSpeed", "BldPitch1", "GenPwr", "TwrBsMyt") and not r["passed"]}
    assert not bad, bad
    # deterministic run (the rotor slows from 12.1 to 8.9 rpm): rotor speed and generator power follow
    # OpenFAST's 60 s history within 3 % of their range at every sample (issue 18 item 5)
    for ch in ("RotSpeed", "GenPwr"):
        assert rows[f"{ch} series"]["computed"] < 0.03, (ch, rows[f"{ch} series"])
