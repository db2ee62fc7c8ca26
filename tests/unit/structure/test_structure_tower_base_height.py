"""``structure.tower_base_height`` (a land-based ElastoDyn file on a floater) is the file's TowerBsHt:
a deck that sets it on the rosco NREL-5MW onshore file gives the same structure (tower mass and length,
the whole mass matrix and generalized forces at rest) as the same file with TowerBsHt edited; a base at
or above TowerHt is a DeckError naming the key."""

import numpy as np
import pytest
import yaml

from openfloat.core.errors import DeckError
from tests.unit.structure.elastic_decks import rosco_dir, set_key

BASE = 10.0     # m


def _deck(tmp, main, **structure):
    dofs = {k: True for k in ("surge", "sway", "heave", "roll", "pitch", "yaw")}
    d = {"openfloat": 1, "simulation": {"dt": 0.01, "t_max": 1.0},
         "structure": {"model": "elastic", "elastodyn": str(main), "dofs": dofs,
                       "platform": {"mass": 1.0e6, "cm": [0.0, 0.0, -5.0], "inertia": [1e8, 1e8, 1e8]},
                       **structure}}
    p = tmp / f"deck_{len(list(tmp.iterdir()))}.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def _structure(path):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    st = Simulation(load_deck(path)).structure
    M, f = st.module.mass_and_forces(0.0, st.u, st.p, st.x, st.w)
    return np.array(M), np.array(f), st.module.summary(st.p, st.x, st.w)["structure"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("towerbase")
    d = rosco_dir()
    text = (d / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat").read_text()
    text = set_key(text, "TwrFile", f'"{d / "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat"}"')
    for k in (1, 2, 3):
        text = set_key(text, f"BldFile({k})", f'"{d / "NRELOffshrBsline5MW_Blade.dat"}"')
    (tmp / "land.dat").write_text(text)
    (tmp / "edited.dat").write_text(set_key(text, "TowerBsHt", BASE))
    return tmp


def test_tower_base_height_is_the_files_towerbsht(files):
    M_a, f_a, s_a = _structure(_deck(files, files / "land.dat", tower_base_height=BASE))
    M_b, f_b, s_b = _structure(_deck(files, files / "edited.dat"))
    M_0, _, s_0 = _structure(_deck(files, files / "land.dat"))
    assert s_a["tower_base_height_m"] == s_b["tower_base_height_m"] == BASE
    assert s_a["tower_flex_length_m"] == pytest.approx(87.6 - BASE)
    assert s_a["tower_mass_kg"] == pytest.approx(s_b["tower_mass_kg"], rel=1e-12)
    assert s_a["tower_mass_kg"] < s_0["tower_mass_kg"]          # shorter tower, same mass per length
    np.testing.assert_allclose(M_a, M_b, rtol=1e-12, atol=1e-6 * np.abs(M_b).max())
    np.testing.assert_allclose(f_a, f_b, rtol=1e-12, atol=1e-9 * np.abs(f_b).max())
    assert not np.allclose(M_a, M_0)


def test_tower_base_above_top_is_a_deck_error(files):
    with pytest.raises(DeckError) as e:
        _structure(_deck(files, files / "land.dat", tower_base_height=90.0))
    assert "structure.tower_base_height" in str(e.value) and "TowerHt" in str(e.value)
