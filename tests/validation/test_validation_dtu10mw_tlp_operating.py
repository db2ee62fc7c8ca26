"""DTU 10-MW TLP tendon-inclination study, operating with the DTU 10-MW rotor (issue 15 item 3):
validation/dtu10mw_tlp/operating/deck_c<k>.yaml (built on the user's OpenFAST v3.3 deck of the DTU 10-MW RWT)
and validation/dtu10mw_tlp/run_operating_study.py.

- every deck's tendons have the published inclination and meet the tower axis at the published
  convergence elevation (published.yaml dtu10mw_tlp.tendon_configurations, read here);
- turbine (as the structure module builds it from the DTU files) + platform = the published validation
  model: total mass, COG and pitch inertia about the COG (published.yaml dtu10mw_tlp.validation_model);
- configuration C3 runs operating (hull drag members and all, as the deck) (steady 15 m/s after the ramp, the study's irregular sea) with the DTU
  rotor and ROSCO: above rated (pitching, power near 10 MW), tendons taut, the tower base where the deck
  puts it; the still-water (negative-damping) variant runs and the report builder gives every section;
- the committed report (operating/README.md) has the paper's numbers and ours for every configuration.
"""

import math
import sys

import numpy as np
import pytest

from openfloat.core.paths import PROJECT_ROOT, reference_root

CASE = PROJECT_ROOT / "validation" / "dtu10mw_tlp"
OPER = CASE / "operating"
CONFIGS = ("C1", "C2", "C3", "C4", "C5")
pytestmark = [pytest.mark.slow, pytest.mark.reference, pytest.mark.turbines]


@pytest.fixture(scope="module")
def pub():
    import yaml

    from openfloat.validate import published_file

    fst = reference_root() / "dtu10mw_rwt" / "openfast_v3" / "2_1SteadyWind10ms" / "DTU_10MW_RWT.fst"
    if not fst.is_file() or not published_file().is_file():
        pytest.skip(f"reference data not found ({fst}, {published_file()})")
    return yaml.safe_load(published_file().read_text())["dtu10mw_tlp"]


@pytest.fixture(scope="module")
def study():
    sys.path.insert(0, str(CASE))
    sys.path.insert(0, str(OPER))
    try:
        import make_operating_decks
        import run_operating_study
    finally:
        sys.path.remove(str(CASE))
        sys.path.remove(str(OPER))
    return run_operating_study, make_operating_decks


def test_tendon_geometry_is_the_papers(pub, study):
    from openfloat.io.deck import load_deck

    for cfg in pub["tendon_configurations"]:
        d = load_deck(OPER / f"deck_{cfg['id'].lower()}.yaml").data
        t = d["mooring"]["tendons"][0]
        (xf, _, zf), (xa, _, za) = t["fairlead"], t["anchor"]
        incl = math.degrees(math.atan2(zf - za, xa - xf)) if xa != xf else 90.0
        assert incl == pytest.approx(cfg["inclination_deg"], abs=1e-6)
        if cfg["convergence_m"] is not None:       # the line through anchor and fairlead meets the axis at c
            c = zf + xf * (zf - za) / (xa - xf)
            assert c == pytest.approx(cfg["convergence_m"], abs=0.1)
        assert t["headings_deg"] == [0, 120, 240]
        assert d["structure"]["tower_base_height"] == pytest.approx(20.0)


def test_turbine_plus_platform_is_the_validation_model(pub, study):
    from openfloat.io.deck import load_deck

    _, md = study
    vm = pub["validation_model"]
    M_t = md.turbine_mass_matrix()                 # DTU turbine about MSL, from the structure module
    plat = load_deck(OPER / "deck_c1.yaml").data["structure"]["platform"]
    m_p, z_p = plat["mass"], plat["cm"][2]
    m = M_t[0, 0] + m_p
    z_g = (M_t[0, 4] + m_p * z_p) / m
    i_g = M_t[4, 4] + plat["inertia"][1] + m_p * z_p**2 - m * z_g**2
    assert m == pytest.approx(float(vm["total_mass_t"]) * 1e3, rel=1e-6)
    assert z_g == pytest.approx(float(vm["vertical_cog_m"]), abs=1e-3)
    assert i_g == pytest.approx(float(vm["ixx_iyy_kgm2"]), rel=1e-5)
    assert 1.0e6 < M_t[0, 0] < 1.4e6                # the DTU 10-MW tower (95.6 m) + RNA, not a 5-MW


def test_c3_runs_operating_with_the_dtu_rotor(pub, study, tmp_path):
    import json

    from openfloat.io.out_file import read_out_dataframe

    ros, _ = study
    sea = ros.run_one("C3", "sea", 150.0, None)
    for k in ("surge_peak_m", "heave_peak_m", "pitch_peak_deg", "t1_ratio_range"):
        assert np.isfinite(sea[k])
    assert sea["t_max_s"] == pytest.approx(150.0)
    assert sea["t1_min_ratio"] > 0.0                              # taut
    assert 0.5 * 10.74 < sea["wave_hs_m"] < 1.5 * 10.74           # the paper's sea (short record)
    assert sea["surge_mean_m"] > 0.0                              # pushed downwind by the thrust
    still = ros.run_one("C3", "still", 150.0, tmp_path)
    assert still["surge_range_m"] >= 0.0 and still["window_s"] > 0
    # the rotor is the DTU 10-MW of the imported deck, pitch-regulated above rated at 15 m/s
    s = json.loads((tmp_path / "summary.json").read_text())
    assert "DTU_10MW_RWT_ElastoDyn.dat" in s["structure"]["elastodyn"]
    assert s["structure"]["tower_base_height_m"] == pytest.approx(20.0)
    df = read_out_dataframe(next(tmp_path.glob("*.out")))
    late = df[df["Time"] > 120.0]
    assert late["Wind1VelX"].mean() == pytest.approx(15.0)
    assert late["BldPitch1"].mean() > 5.0
    assert late["GenPwr"].mean() == pytest.approx(10.0e3, rel=0.05)   # DTU 10-MW rated power [kW]
    assert late["RotSpeed"].mean() == pytest.approx(9.6, rel=0.05)    # DTU rated rotor speed [rpm]
    res = {"sea": {"C3": sea}, "still": {"C3": still}, "pitch_decay": {"period_s": 5.6}}
    md = ros.report(res, pub, "test", [], [])
    for h in ("## Irregular sea, 15 m/s", "## Negative damping", "| C3 |", "T1 tension-ratio range C3"):
        assert h in md


def test_report_is_complete(pub):
    text = (OPER / "README.md").read_text()
    nd = pub["results"]["negative_damping_15mps_surge_range_m"]
    for c in CONFIGS:
        rows = [ln for ln in text.splitlines() if ln.startswith(f"| {c} ")]
        assert rows, f"no table row for {c}"
        assert any(f"| {nd[c]} |" in ln for ln in rows), f"published negative-damping range of {c} missing"
    for s in ("negative damping", "peak surge", "tension", "pitch period", "Assumptions", "wall"):
        assert s.lower() in text.lower(), s
    import re

    for fig in re.findall(r"\]\(([^)]+\.png)\)", text):
        assert (OPER / fig).is_file(), fig
