"""SeaState file -> ``environment.sea_state`` (openfloat/io/openfast_deck/seastate.py): the acceptance
SeaState files against openfast_io's reading, the sea built from the import against the file's Hs, and
the errors of unsupported inputs on synthetic files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from openfloat.core.errors import DeckError
from openfloat.core.schema import Where, validate
from openfloat.io.openfast_deck.record import UnsupportedInput
from openfloat.io.openfast_deck.seastate import map_seastate
from openfloat.modules.hydro.config import SEA_STATE
from openfloat.modules.hydro.sea_state import build_sea_state
from tests.unit.io.openfast_hydro_files import context, module_file, seastate_text


def _files() -> list:
    from openfloat.core.paths import reference_root

    ref = Path(reference_root())
    out = [pytest.param(ref / "mit_nrel_tlp/openfast/SeaState_JONSWAP_Hs6_Tp10.dat", id="tlp_jonswap"),
           pytest.param(ref / "oc3_hywind/openfast_fst/NRELOffshrBsline5MW_OC3Hywind_SeaState.dat", id="oc3_still")]
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir

        rc = Path(rosco_test_cases_dir())
        out.append(pytest.param(rc / "IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_SeaState.dat",
                                id="iea15_umaine"))
    except Exception:  # rosco not installed
        pass
    return out


def _map_file(tmp_path, path: Path):
    from openfloat.io.openfast_deck.context import ModuleFile

    if not path.is_file():
        pytest.skip(f"SeaState file not available: {path}")
    ctx = context(tmp_path)
    ss = ModuleFile.read(path, "SeaState")
    deck: dict = {}
    map_seastate(ctx, ss, deck)
    return ctx, ss, deck


def _valid(sea: dict) -> dict:
    return validate(sea, SEA_STATE, Where("test"), prefix="environment.sea_state")


@pytest.mark.parametrize("path", _files())
def test_seastate_files_match_openfast_io(tmp_path, path):
    ctx, ss, deck = _map_file(tmp_path, path)
    from openfloat.io.openfast_cache import read_openfast_file

    ref = read_openfast_file(path, "SeaState")
    sea = deck["environment"]["sea_state"]
    assert sea["stretching"] == ("none", "vertical", "extrapolation", "wheeler")[ref["WaveStMod"]]
    n = ref["NWaveElev"]
    if n:
        assert sea["elevation_points"] == [[float(x), float(y)] for x, y in
                                           zip(ref["WaveElevxi"][:n], ref["WaveElevyi"][:n])]
    if ref["WaveMod"] == 0:
        assert sea["waves"] == "still"
        return
    assert sea["waves"] == "irregular" and ref["WaveMod"] == 2
    assert (sea["hs"], sea["tp"], sea["heading_deg"]) == (ref["WaveHs"], ref["WaveTp"], ref["WaveDir"])
    assert sea["duration"] == ref["WaveTMax"]
    assert sea["omega_max"] == min(ref["WvHiCOff"], math.pi / ref["WaveDT"])
    assert sea.get("omega_min", 0.0) == ref["WvLowCOff"]
    assert sea["random_amplitudes"] == ref["WaveNDAmp"]
    assert sea["seed"] == ref["WaveSeed1"] % 2 ** 31
    if str(ref["WavePkShp"]).strip('"').lower() == "default":
        assert "gamma" not in sea
    else:
        assert sea["gamma"] == ref["WavePkShp"]
    assert any("cannot be reproduced" in n for n in ctx.record.notes)


@pytest.mark.parametrize("path", _files())
def test_imported_sea_has_the_files_significant_height(tmp_path, path):
    """The sea built from the import has Hs = 4 sqrt(m0) of the file's WaveHs (deterministic amplitudes),
    up to the spectrum's tail beyond the cut-offs."""
    ctx, ss, deck = _map_file(tmp_path, path)
    cfg = _valid(deck["environment"]["sea_state"])
    if cfg["waves"] == "still":
        assert build_sea_state(cfg, depth=200.0).waves.n == 0
        return
    cfg["random_amplitudes"] = False
    sea = build_sea_state(cfg, depth=200.0, t_max=600.0)
    hs = 4.0 * math.sqrt(np.sum(sea.waves.amplitude ** 2) / 2.0)
    assert hs == pytest.approx(cfg["hs"], rel=0.03)
    dw = np.diff(sea.waves.omega)
    assert np.allclose(dw, 2 * math.pi / cfg["duration"])


_BASE = {"WaveMod": "2", "WaveStMod": "0", "WaveTMax": "1000", "WaveDT": "0.25", "WaveHs": "3.0", "WaveTp": "10",
         "WavePkShp": "DEFAULT", "WvLowCOff": "0", "WvHiCOff": "2.5", "WaveDir": "20", "WaveDirMod": "0",
         "WaveDirSpread": "1", "WaveNDir": "1", "WaveDirRange": "90", "WaveSeed(1)": "-7", "WaveSeed(2)": "RANLUX",
         "WaveNDAmp": "FALSE", "CurrMod": "0", "CurrSSV0": "0", "CurrSSDir": "DEFAULT", "CurrNSRef": "20",
         "CurrNSV0": "0", "CurrNSDir": "0", "CurrDIV": "0", "CurrDIDir": "0", "NWaveElev": "2",
         "WaveElevxi": "0, 10", "WaveElevyi": "0, -5"}


def _synthetic(tmp_path, **over):
    vals = dict(_BASE, **over)
    body = "\n".join(f"{v}   {k} - x" for k, v in vals.items())
    ctx = context(tmp_path)
    ss = module_file(tmp_path, seastate_text(body), "ss.dat", "SeaState")
    deck: dict = {}
    map_seastate(ctx, ss, deck)
    return ctx, deck["environment"]["sea_state"]


def test_regular_wave_with_phase(tmp_path):
    _, sea = _synthetic(tmp_path, WaveMod="1P30")
    assert (sea["waves"], sea["height"], sea["period"], sea["phase_deg"]) == ("regular", 3.0, 10.0, 30.0)
    _valid(sea)


def test_white_noise_has_the_files_hs(tmp_path):
    """WaveMod 3: S = Hs^2 / (16 (WvHiCOff - WvLowCOff)) between the cut-offs; m0 = Hs^2/16."""
    _, sea = _synthetic(tmp_path, WaveMod="3", WvLowCOff="0.3", WvHiCOff="1.5", WaveTMax="3600")
    cfg = _valid(sea)
    waves = build_sea_state(cfg, depth=200.0).waves
    assert waves.omega.min() >= 0.3 - 1e-9 and waves.omega.max() <= 1.5 + 1e-9
    assert 4.0 * math.sqrt(np.sum(waves.amplitude ** 2) / 2.0) == pytest.approx(3.0, rel=0.01)


def test_jonswap_peak_shape_and_probes(tmp_path):
    _, sea = _synthetic(tmp_path, WavePkShp="2.0")
    assert sea["gamma"] == 2.0 and sea["elevation_points"] == [[0.0, 0.0], [10.0, -5.0]]
    assert sea["seed"] == (-7) % 2 ** 31
    _valid(sea)


def test_current_profiles_and_default_direction(tmp_path):
    _, sea = _synthetic(tmp_path, CurrMod="1", CurrSSV0="0.5", CurrNSV0="0.2", CurrNSRef="30", CurrNSDir="45",
                        CurrDIV="0.1", CurrDIDir="90")
    cur = sea["current"]
    assert cur["subsurface_speed"] == 0.5 and cur["subsurface_direction_deg"] == 20.0  # DEFAULT = WaveDir
    near = (cur["near_surface_speed"], cur["near_surface_ref_depth"], cur["near_surface_direction_deg"])
    assert near == (0.2, 30.0, 45.0)
    assert (cur["uniform_speed"], cur["uniform_direction_deg"]) == (0.1, 90.0)
    _valid(sea)


def test_cos2s_spreading_over_the_full_lobe(tmp_path):
    _, sea = _synthetic(tmp_path, WaveDirMod="1", WaveDirSpread="2", WaveNDir="5", WaveDirRange="180")
    assert (sea["spreading"], sea["spreading_parameter"], sea["n_directions"]) == ("cosn", 4.0, 5)
    _valid(sea)


@pytest.mark.parametrize("over, key", [
    ({"WaveMod": "5"}, "WaveMod"),
    ({"WaveMod": "6"}, "WaveMod"),
    ({"CurrMod": "2"}, "CurrMod"),
    ({"WaveDirMod": "1", "WaveNDir": "3", "WaveDirRange": "90"}, "WaveDirRange"),
    ({"CurrMod": "1", "CurrDIV": "1", "WvCrntMod": "1"}, "WvCrntMod"),
    ({"ConstWaveMod": "1"}, "ConstWaveMod"),
    ({"MCFD": "5"}, "MCFD"),
])
def test_unsupported_inputs_name_the_key(tmp_path, over, key):
    with pytest.raises(UnsupportedInput) as e:
        _synthetic(tmp_path, **over)
    assert e.value.key == key and e.value.line is not None and e.value.file.endswith("ss.dat")


def test_water_depth_differing_from_the_fst_is_an_error(tmp_path):
    with pytest.raises(DeckError) as e:
        _synthetic(tmp_path, WtrDpth="80")
    assert e.value.key == "WtrDpth" and e.value.value == 80.0 and "150" in e.value.expected
