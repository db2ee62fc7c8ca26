"""`openfloat linearize` periods (A(w_n), B(w_n) at each mode's frequency) vs `openfloat decay` of the
same deck (full nonlinear glue, radiation convolution): MIT/NREL TLP with the flexible tower
(validation/mit_nrel_tlp/deck.yaml, elastic structure) and OC3-Hywind (rigid), within 1 %.

The decay offsets and record lengths are those of each case's checks.yaml. Periods compared as the
damped period 1 / f_d (what a decay record measures; differs from 1 / f_n by 0.2 % at the 6 %
surge damping of the spar). The flexible TLP pitch decay has the coupled tower modes in it (not a
single damped mode): its damping ratio must be positive, from the multi-mode least-squares fit,
and agree with the wet pitch mode's.
"""

from __future__ import annotations

import pytest
import yaml

from openfloat.commands.linear import linearize_deck
from openfloat.core.paths import PROJECT_ROOT
from openfloat.simulation import free_decay

CASES = {"mit_nrel_tlp": ("surge", "heave", "pitch", "yaw"), "oc3_hywind": ("surge", "heave", "pitch", "yaw")}
REF_FILE = {"mit_nrel_tlp": ("mit_nrel_tlp", "openfast", "HydroData", "tlpmit.1"),
            "oc3_hywind": ("oc3_hywind", "openfast", "HydroData", "spar.1")}


def _deck(case):
    from openfloat.core.paths import reference_path

    if not reference_path(*REF_FILE[case]).exists():
        pytest.skip(f"reference data {case} not found (set OPENFLOAT_REFERENCE)")
    return PROJECT_ROOT / "validation" / case / "deck.yaml"


@pytest.fixture(scope="module")
def wet():
    cache = {}

    def get(case):
        if case not in cache:
            modes, wet_modes, _, _ = linearize_deck(_deck(case))
            assert wet_modes, "the deck has radiation: frequency-dependent modes expected"
            lowest = {}
            for m in wet_modes:                    # lowest mode of each label (platform before tower-coupled)
                lowest.setdefault(m.label, m)
            cache[case] = lowest
        return cache[case]

    return get


def _check(case, dof):
    spec = yaml.safe_load((PROJECT_ROOT / "validation" / case / "checks.yaml").read_text())
    return next(c for c in spec["checks"] if c["dof"] == dof)


@pytest.mark.parametrize("case,dof", [(c, d) for c, ds in CASES.items() for d in ds])
def test_linearised_period_matches_decay(wet, case, dof):
    mode = wet(case)[dof]
    assert mode.converged and mode.iterations >= 1
    chk = _check(case, dof)
    res = free_decay(_deck(case), dof, chk["offset"], t_max=chk.get("t_max"))
    assert res["period_s"] == pytest.approx(1.0 / mode.damped_frequency_hz, rel=0.01)
    if case == "mit_nrel_tlp" and dof == "pitch":
        assert res["method"] == "least_squares" and not res["single_mode"]
        assert res["damping_ratio"] > 0
        assert res["damping_ratio"] == pytest.approx(mode.damping_ratio, rel=0.1)
        assert res["fit_quality"] > 0.99
