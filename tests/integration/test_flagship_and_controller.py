"""The flagship deck (examples/nrel5mw_tlp.yaml) end to end at coarse settings, and one steady operating
point of the flexible land-based NREL 5-MW with the built-in controller and with ROSCO via DISCON.

1. Flagship, 12 s with a coarse hull mesh (so a cold hydro cache solves in seconds): the run does not
   diverge, writes the .out, summary.json and the figure page; the tendon tension at t = 0 equals the
   analytic pretension EA (L - L0) / L0 of the deck's geometry; the tendons stay taut (WindStar: minimum
   tension positive); the generator produces power. (Heave is not judged: the coarse test mesh changes
   the displaced volume, the deck's 3 m mesh keeps the heave within 1.1 cm over the first 4 s.)
2. Steady points of the issue's criterion (rotor speed and generator power within 2 %, pitch within
   0.5 deg of the published OpenFAST sweep; validation/nrel5mw_controller decks, start at the
   rigid-rotor algebraic point, short runs): region 3 at 15 m/s with both controllers, and region 2 at
   8 m/s with the baseline controller (the published sweep's; ROSCO's region-2 law is another design).
   The full sweep 5-25 m/s is validation/nrel5mw_controller/run_steady_curves.py (README there).
"""

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rosco")

from openfloat.io.deck import load_deck  # noqa: E402
from openfloat.simulation import run  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FLAGSHIP = ROOT / "examples" / "nrel5mw_tlp.yaml"


def test_flagship_coarse_run_writes_outputs(tmp_path):
    ov = {"simulation": {"dt": 0.025},
          "inflow": {"ny": 8, "nz": 8, "duration": 60.0, "cache_dir": str(tmp_path / "wind")},
          "hydro": {"hull": {"panel_size": 6.0, "n_omega": 8, "omega_max": 2.5}},
          "outputs": {"figures": True}}
    deck = load_deck(FLAGSHIP, overrides=ov)
    r = run(deck, outdir=tmp_path, t_max=12.0)
    assert r.diverged is None
    assert (tmp_path / "nrel5mw_tlp.out").is_file() and (tmp_path / "summary.json").is_file()
    assert list(tmp_path.glob("*.png")), "figure page not written"
    t = deck.data["mooring"]["tendons"][0]
    length = t["fairlead"][2] - t["anchor"][2]
    pretension = t["ea"] * (length - t["unstretched_length"]) / t["unstretched_length"]
    assert r.channel("FAIRTEN1")[0] == pytest.approx(pretension, rel=0.01)
    assert np.all(r.channel("FAIRTEN1") > 0.0) and np.all(r.channel("FAIRTEN3") > 0.0)   # tendons stay taut
    assert np.mean(r.channel("GenPwr")[r.time > 5.0]) > 1000.0      # kW, turbulent 11.4 m/s
    assert np.all(np.isfinite(r.channel("TwrBsMyt")))


def _published_row(wind):
    from openfloat.validate import published_file
    import yaml
    f = published_file()
    if not f.is_file():
        pytest.skip(f"published figures not found: {f}")
    ss = yaml.safe_load(f.read_text())["nrel5mw_land"]["steady_state"]
    return dict(zip(ss["columns"], next(r for r in ss["rows"] if r[0] == wind)))


@pytest.mark.parametrize("controller, wind", [("baseline", 15.0), ("rosco", 15.0), ("baseline", 8.0)])
def test_steady_point_vs_published(controller, wind):
    import sys
    sys.path.insert(0, str(ROOT / "validation" / "nrel5mw_controller"))
    try:
        from run_steady_curves import run_point
    finally:
        sys.path.pop(0)
    pub = _published_row(wind)
    res = run_point(controller, wind, t_max=30.0, ramp=5.0, avg=10.0)
    assert res["RotSpeed"] == pytest.approx(pub["rotor_rpm"], rel=0.02)
    assert res["GenPwr"] == pytest.approx(pub["gen_power_kw"], rel=0.02)
    assert abs(res["BldPitch1"] - pub["pitch_deg"]) < 0.5
    assert math.isfinite(res["OoPDefl1"]) and res["OoPDefl1"] > 0.0      # blades flex downwind
