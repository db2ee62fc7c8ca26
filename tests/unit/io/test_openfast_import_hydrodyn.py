"""HydroDyn file -> deck ``hydro`` (openfloat/io/openfast_deck/hydrodyn.py): the acceptance decks against
openfast_io's reading of the same files, schema validity, and the errors of bad input on synthetic files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from openfloat.core.errors import DataFileError, DeckError
from openfloat.core.schema import Where, validate
from openfloat.io.openfast_deck.context import FstContext, ModuleFile
from openfloat.io.openfast_keyfile import openfast_path
from openfloat.io.openfast_deck.hydrodyn import map_hydrodyn
from openfloat.io.openfast_deck.record import UnsupportedInput
from openfloat.io.openfast_deck.seastate import map_seastate
from openfloat.modules.hydro.config import SCHEMA as HYDRO_SCHEMA
from tests.unit.io.openfast_hydro_files import ZERO_ROW, context, hydrodyn_text, module_file

def _reference_root() -> Path:
    from openfloat.core.paths import reference_root

    return Path(reference_root())


def _rosco_cases() -> Path | None:
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir

        return Path(rosco_test_cases_dir())
    except Exception:  # rosco not installed
        return None


def _decks() -> list:
    out = []
    ref = _reference_root()
    out.append(pytest.param(ref / "mit_nrel_tlp/openfast_fst/mit_tlp_still.fst", id="mit_nrel_tlp"))
    out.append(pytest.param(ref / "oc3_hywind/openfast_fst/oc3_hywind_u11p4.fst", id="oc3_hywind"))
    rc = _rosco_cases()
    umaine = (rc / "IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst") if rc else Path("none")
    out.append(pytest.param(umaine, id="iea15_umaine"))
    return out


def _import(fst: Path, options=None):
    if not fst.is_file():
        pytest.skip(f"deck not available: {fst}")
    f = ModuleFile.read(fst, "OpenFAST")
    ctx = FstContext(f, dt=f.get("DT"), t_max=f.get("TMax"), water_depth=f.get("WtrDpth"),
                     water_density=f.get("WtrDens"), options=options or {})
    hd = ModuleFile.read(openfast_path(f.raw("HydroFile"), f.dir), "HydroDyn", f.src("HydroFile"))
    ss = ModuleFile.read(openfast_path(f.raw("SeaStFile"), f.dir), "SeaState", f.src("SeaStFile"))
    deck: dict = {}
    map_seastate(ctx, ss, deck)
    map_hydrodyn(ctx, hd, deck)
    return ctx, hd, deck


@pytest.mark.parametrize("fst", _decks())
def test_acceptance_decks_match_openfast_io(fst):
    """Every number of the hydro section equals what openfast_io (an independent reader) reads from the file."""
    ctx, hd, deck = _import(fst)
    from openfloat.io.openfast_cache import read_openfast_file

    ref = read_openfast_file(hd.path, "HydroDyn")
    h = deck["hydro"]
    assert Path(h["wamit"]) == Path(ref["PotFile"][0]).resolve() or Path(h["wamit"]) == Path(ref["PotFile"][0])
    assert h["wamit_ulen"] == ref["WAMITULEN"][0]
    assert h["displaced_volume"] == ref["PtfmVol0"][0]
    assert h["cob_xy"] == [ref["PtfmCOBxt"][0], ref["PtfmCOByt"][0]]
    assert h["radiation"]["method"] == ("none", "convolution", "state_space")[ref["RdtnMod"]]
    assert h["radiation"]["t_cut"] == ref["RdtnTMax"]
    assert h["excitation_at"] == ("undisplaced", "displaced")[ref["ExctnDisp"]]
    assert h["morison"]["kinematics_at"] == ("undisplaced", "displaced")[ref["WaveDisp"]]
    np.testing.assert_array_equal(h["additional"]["preload"], np.asarray(ref["AddF0"], float).ravel())
    for key, ofk in (("linear_stiffness", "AddCLin"), ("linear_damping", "AddBLin"), ("quadratic_damping", "AddBQuad")):
        np.testing.assert_array_equal(np.array(h["additional"][key]), np.asarray(ref[ofk], float))
    # members: joints, diameters, drag coefficient, PropPot
    members = h.get("members") or []
    assert len(members) == ref["NMembers"]
    joints = {j: np.array([x, y, z]) for j, x, y, z in
              zip(ref["JointID"], ref["Jointxi"], ref["Jointyi"], ref["Jointzi"])}
    diam = dict(zip(ref["CylPropSetID"], ref["CylPropD"]))
    for i, m in enumerate(members):
        np.testing.assert_array_equal(m["joint1"], joints[ref["MJointID1"][i]])
        np.testing.assert_array_equal(m["joint2"], joints[ref["MJointID2"][i]])
        assert m["diameter"] == diam[ref["MPropSetID1"][i]]
        assert m.get("diameter2", m["diameter"]) == diam[ref["MPropSetID2"][i]]
        assert ref["MCoefMod"][i] == 1
        assert m["cd"] == ref["CylSimplCd"]
        assert m["terms"] == ("drag_only" if ref["PropPot"][i] else "full")
        assert m["max_strip_length"] == ref["MDivSize"][i]
    # second order: DiffQTF -> the second_order section (full QTF) with the file next to PotFile
    if ref["DiffQTF"]:
        so = h["second_order"]
        assert so["difference"] == "full_qtf"
        assert so["difference_file"] == str(Path(h["wamit"])) + f".{ref['DiffQTF']}d"
    # every value carries its source line in the HydroDyn or SeaState file
    for key, src in ctx.record.sources.items():
        if key.startswith("hydro.") and key != "hydro.model":
            assert src.line is not None and src.file.is_file(), key


@pytest.mark.parametrize("fst", _decks())
def test_imported_sections_pass_the_deck_schema(fst):
    """The hydro and environment sections the importer builds are valid deck input (defaults filled)."""
    ctx, hd, deck = _import(fst)
    from openfloat.io.deck import ENVIRONMENT

    hyd = {k: v for k, v in deck["hydro"].items() if k != "model"}
    out = validate(hyd, HYDRO_SCHEMA, Where(str(hd.path)), prefix="hydro")
    validate(deck["environment"], ENVIRONMENT, Where(str(hd.path)), prefix="environment")
    if out["members"]:
        from openfloat.modules.hydro.morison_members import members_from_config

        built = members_from_config(out["members"], potential_flow=True)
        assert [b.drag and not b.inertia and not b.buoyancy for b in built] == [True] * len(built)


def test_umaine_newman_option_substitutes_and_says_so():
    """--second-order newman: DiffQTF 12 becomes Newman's approximation from the .12d file, announced."""
    rc = _rosco_cases()
    if rc is None:
        pytest.skip("rosco not installed")
    fst = rc / "IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst"
    ctx, hd, deck = _import(fst, options={"second_order": "newman"})
    so = deck["hydro"]["second_order"]
    assert so["difference"] == "newman" and so["difference_file"].endswith(".12d")
    assert any("DiffQTF" in s and "Newman" in s for s in ctx.record.substitutions)


# ------------------------------------------------------------------------------ synthetic files
def _map(tmp_path, text, **ctx_kw):
    ctx = context(tmp_path, **ctx_kw)
    hd = module_file(tmp_path, text)
    deck: dict = {}
    map_hydrodyn(ctx, hd, deck)
    return ctx, hd, deck


def _line_of(text: str, fragment: str) -> int:
    return next(i for i, ln in enumerate(text.splitlines(), start=1) if fragment in ln)


def test_member_row_with_a_missing_column_names_file_line_and_columns(tmp_path):
    text = hydrodyn_text(members=["1 1 2 1 1 1 0 1.0 1 FALSE"])  # 10 of 11 columns
    with pytest.raises(DataFileError) as e:
        _map(tmp_path, text)
    err = e.value
    assert err.line == _line_of(text, "1 1 2 1 1 1 0 1.0 1 FALSE")
    assert err.file.endswith("hd.dat") and err.key == "NMembers"
    assert "PropPot" in err.expected


def test_member_row_with_an_extra_column_is_an_error(tmp_path):
    text = hydrodyn_text(members=["1 1 2 1 1 1 0 1.0 1 1 FALSE 7"])
    with pytest.raises(DataFileError, match="12 columns, its header names 11"):
        _map(tmp_path, text)


def test_nan_in_addbquad_names_the_line(tmp_path):
    rows = [ZERO_ROW] * 6
    rows[3] = "0 0 0 NaN 0 0"
    text = hydrodyn_text(pot_mod=0, add_bquad=rows)
    with pytest.raises(DataFileError) as e:
        _map(tmp_path, text)
    assert e.value.key == "AddBQuad"
    assert e.value.line == _line_of(text, "0 0 0 NaN 0 0")
    assert "finite" in str(e.value)


def test_addbquad_row_with_five_numbers_is_an_error(tmp_path):
    rows = [ZERO_ROW] * 6
    rows[0] = "1 0 0 0 0"
    text = hydrodyn_text(add_bquad=rows)
    with pytest.raises(DataFileError, match="AddBQuad row 1 has 5 of 6 numbers"):
        _map(tmp_path, text)


def test_member_naming_a_missing_joint(tmp_path):
    text = hydrodyn_text(members=["1 1 7 1 1 1 0 1.0 1 1 FALSE"])
    with pytest.raises(DataFileError) as e:
        _map(tmp_path, text)
    assert e.value.key == "MJointID2" and e.value.value == 7
    assert e.value.line == _line_of(text, "1 1 7 1 1 1 0 1.0 1 1 FALSE")
    assert "[1, 2]" in e.value.expected


@pytest.mark.parametrize("pot", [2, 3])
def test_unsupported_potmod(tmp_path, pot):
    text = hydrodyn_text(pot_mod=pot)
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, text)
    assert e.value.key == "PotMod" and e.value.value == pot
    assert e.value.line == _line_of(text, "PotMod")


def test_more_than_one_body_is_refused(tmp_path):
    (tmp_path / "body.1").write_text("0\n")
    text = hydrodyn_text(pot_mod=1, pot_file="body", nbody=2)
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, text)
    assert e.value.key == "NBody" and "multi-body" in e.value.expected


def test_missing_wamit_files_name_potfile(tmp_path):
    text = hydrodyn_text(pot_mod=1, pot_file="HydroData/none_here")
    with pytest.raises(DataFileError) as e:
        _map(tmp_path, text)
    assert e.value.key == "PotFile" and e.value.value.endswith("none_here.1")


def test_rectangular_member_and_fill_groups_are_refused(tmp_path):
    text = hydrodyn_text(members=["1 1 2 1 1 2 0 1.0 1 1 FALSE"], prop_rec=["1 4 3 0.01"])
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, text)
    assert e.value.key == "MSecGeom" and e.value.value == 2
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, hydrodyn_text(n_fill=1))
    assert e.value.key == "NFillGroups"


def test_full_morison_member_with_an_exposed_bottom(tmp_path):
    """PropPot FALSE: full Morison with the simple Cd/Ca/Cp; the joint's AxCp acts on the free bottom end only
    (the top joint has all-zero axial coefficients)."""
    text = hydrodyn_text(joints=["1 0 0 -20 1 0", "2 0 0 0 2 0"],
                         axial=["1 0.0 0.5 1.0 0 0.0 1.0", "2 0.0 0.0 0.0 0 0.0 1.0"])
    _, _, deck = _map(tmp_path, text)
    (m,) = deck["hydro"]["members"]
    assert m["terms"] == "full" and (m["cd"], m["ca"], m["cp"]) == (0.6, 1.0, 1.0)
    assert m["exposed_ends"] == [True, False]
    assert (m["axial_cd"], m["axial_ca"], m["axial_cp"]) == (0.0, 0.5, 1.0)
    assert deck["hydro"]["hydrostatics"] == "none" and deck["hydro"]["radiation"]["method"] == "none"


def test_depth_based_coefficients_split_the_member_at_mdivsize(tmp_path):
    """MCoefMod 2: pieces of MDivSize with Cd interpolated linearly in depth (depth = -z) at each mid-point."""
    depth = [(0.0, 0.4), (10.0, 0.8), (20.0, 1.2)]
    rows = [f"{d} {cd} 0 1 1 1 1 0 0 0 0 1 1 1 1" for d, cd in depth]
    text = hydrodyn_text(members=["1 1 2 1 1 1 0 5.0 2 1 TRUE"], depth_rows=rows)
    ctx, _, deck = _map(tmp_path, text)
    ms = deck["hydro"]["members"]
    assert len(ms) == 4                                   # 20 m / MDivSize 5 m
    for m in ms:
        zc = 0.5 * (m["joint1"][2] + m["joint2"][2])
        assert m["cd"] == pytest.approx(np.interp(-zc, [d for d, _ in depth], [c for _, c in depth]))
        assert m["terms"] == "drag_only"
    assert ms[0]["joint1"] == [0.0, 0.0, -20.0] and ms[-1]["joint2"] == [0.0, 0.0, 0.0]
    assert any("split into 4 members" in n for n in ctx.record.notes)


def test_member_based_coefficients_constant_keep_one_member(tmp_path):
    text = hydrodyn_text(members=["1 1 2 1 1 1 0 1.0 3 1 FALSE"], member_coef_rows=["1 0.7 0.7 0.9 0.9 1 1"])
    _, _, deck = _map(tmp_path, text)
    (m,) = deck["hydro"]["members"]
    assert (m["cd"], m["ca"], m["cp"]) == (0.7, 0.9, 1.0)


def test_member_based_coefficients_missing_row_is_refused(tmp_path):
    text = hydrodyn_text(members=["1 1 2 1 1 1 0 1.0 3 1 FALSE"])
    with pytest.raises(UnsupportedInput, match="no member-based coefficients"):
        _map(tmp_path, text)


def test_tapered_member_with_taper_axial_drag_is_refused(tmp_path):
    text = hydrodyn_text(props=["1 6.0 0.01", "2 4.0 0.01"], members=["1 1 2 1 2 1 0 1.0 1 1 TRUE"],
                         simple="0.6 0.6 1.0 1.0 1.0 1.0 0.8 0.8 0.0 0.0 1.0 1.0 1.0 1.0")
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, text)
    assert e.value.key == "SimplAxCd" and "tapered" in e.value.expected


def test_diffqtf_refused_without_the_second_order_section(tmp_path, monkeypatch):
    """Where the hydro schema has no second_order section, DiffQTF is refused naming DiffQTF; with
    --second-order newman it maps to the older drift section and announces the substitution."""
    from openfloat.modules.hydro import config

    for ext in (".1", ".12d"):
        (tmp_path / f"body{ext}").write_text("0\n")
    schema = {k: v for k, v in config.SCHEMA.items() if k != "second_order"}
    monkeypatch.setattr(config, "SCHEMA", schema)
    text = hydrodyn_text(pot_mod=1, pot_file="body", diff_qtf=12)
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, text)
    assert e.value.key == "DiffQTF" and e.value.value == 12
    ctx, _, deck = _map(tmp_path, text, options={"second_order": "newman"})
    assert deck["hydro"]["drift"] == {"method": "newman_geometric", "file_ext": ".12d"}
    assert any("Newman" in s for s in ctx.record.substitutions)


def test_v3_layout_environment_and_waves_inside_hydrodyn(tmp_path):
    """A v3 HydroDyn file carries WtrDens/WtrDpth and the waves: used when the .fst has none, checked
    against the .fst when it has them."""
    env = "1025   WtrDens - x\n220   WtrDpth - x\n0   MSL2SWL - x"
    waves = ("2   WaveMod - x\n0   WaveStMod - x\n3600   WaveTMax - x\n0.25   WaveDT - x\n2.0   WaveHs - x\n"
             "9.0   WaveTp - x\nDEFAULT   WavePkShp - x\n0   WvLowCOff - x\n2.5   WvHiCOff - x\n10   WaveDir - x\n"
             "0   WaveDirMod - x\n123   WaveSeed(1) - x\nFalse   WaveNDAmp - x\n0   CurrMod - x\n1   NWaveElev - x\n"
             "5   WaveElevxi - x\n-3   WaveElevyi - x")
    text = hydrodyn_text(v3_env=env, v3_waves=waves)
    ctx, _, deck = _map(tmp_path, text, env=False)
    assert deck["environment"]["water_depth"] == 220.0 and ctx.water_depth == 220.0
    ss = deck["environment"]["sea_state"]
    assert (ss["waves"], ss["hs"], ss["tp"], ss["heading_deg"], ss["duration"]) == ("irregular", 2.0, 9.0, 10.0, 3600.0)
    assert ss["elevation_points"] == [[5.0, -3.0]]
    with pytest.raises(DeckError) as e:
        _map(tmp_path, text, env=True, depth=150.0)
    assert e.value.key == "WtrDpth" and e.value.value == 220.0


def test_v3_hydrodyn_layout_with_fewer_columns(tmp_path):
    """HydroDyn v2.03 tables (no MSecGeom/MHstLMod, no SimplAxCd/Cb, 4-column axial table) read by their
    headers; the waves of the file map to the sea state, its depth to the environment."""
    from tests.unit.io.openfast_hydro_files import hydrodyn_v3_text

    ctx, _, deck = _map(tmp_path, hydrodyn_v3_text(), env=False)
    (m,) = deck["hydro"]["members"]
    assert (m["joint1"], m["joint2"], m["diameter"], m["cd"]) == ([0.0, 0.0, -30.0], [0.0, 0.0, 5.0], 8.0, 0.8)
    assert m["terms"] == "drag_only" and m["max_strip_length"] == 0.5
    sea = deck["environment"]["sea_state"]
    assert (sea["waves"], sea["height"], sea["period"]) == ("regular", 4.0, 12.0)
    assert deck["environment"]["water_depth"] == 200.0
    (tmp_path / "body.1").write_text("0\n")
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, hydrodyn_v3_text(force_flags="False", pot_mod=1, pot_file="body"), env=False)
    assert e.value.key == "PtfmSgF"


def test_shared_joint_end_faces_cancel_or_are_refused(tmp_path):
    """Two collinear full members of one diameter: the joint between them has no net end area (its axial
    coefficients act nowhere), the free ends keep theirs; a step in diameter at the shared joint is refused."""
    joints = ["1 0 0 -20 1 0", "2 0 0 -10 1 0", "3 0 0 5 1 0"]
    axial = ["1 0.0 0.4 1.0 0 0.0 1.0"]
    members = ["1 1 2 1 1 1 0 1.0 1 1 FALSE", "2 2 3 1 1 1 0 1.0 1 1 FALSE"]
    _, _, deck = _map(tmp_path, hydrodyn_text(joints=joints, axial=axial, members=members))
    m1, m2 = deck["hydro"]["members"]
    assert m1["exposed_ends"] == [True, False] and m2["exposed_ends"] == [False, True]
    assert (m1["axial_ca"], m1["axial_cp"]) == (0.4, 1.0)
    text = hydrodyn_text(joints=joints, axial=axial, props=["1 6.0 0.01", "2 9.0 0.01"],
                         members=["1 1 2 2 2 1 0 1.0 1 1 FALSE", "2 2 3 1 1 1 0 1.0 1 1 FALSE"])
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, text)
    assert e.value.key == "JointAxID" and "net end area" in str(e.value)


def test_maccamy_fuchs_member_flag_is_refused(tmp_path):
    text = hydrodyn_text(members=["1 1 2 1 1 1 0 1.0 3 1 FALSE"], member_coef_rows=["1 0.7 0.7 0.9 0.9 1 1 TRUE"])
    text = text.replace("MemberCp1 MemberCp2", "MemberCp1 MemberCp2 MemberMCF")
    with pytest.raises(DataFileError) as e:
        _map(tmp_path, text)
    assert e.value.key == "MemberMCF" and e.value.line == _line_of(text, "1 0.7 0.7 0.9 0.9 1 1 TRUE")
