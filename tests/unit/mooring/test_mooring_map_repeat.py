"""MAP++'s ``repeat`` turns the copies CLOCKWISE seen from above (MAP++ mapinit.c,
expand_node_position_z: x' = x cos a + y sin a, y' = -x sin a + y cos a), in the MAP++ reader and in
the deck's inline ``repeat_deg``; pinned on an asymmetric layout and against OpenFAST's own MAP++
fairlead tensions of the MIT/NREL TLP (reference .out, platform motion read from the same file)."""

import numpy as np
import pytest

from openfloat.core.contract import Context
from openfloat.io.map_input import read_map_input
from openfloat.modules.mooring.quasi_static_system import QuasiStaticMooring, rotation_matrix
from openfloat.modules.mooring.system_adapter import build_spec

MIT_MAP = ("mit_nrel_tlp", "openfast_fst", "NRELOffshrBsline5MW_MIT_NREL_TLP_MAP.dat")
MIT_OUT = ("openfast_outputs", "mit_tlp_still.out")

# one line at +x whose fairlead is off the x axis (y = 5 m) and whose anchor carries a force along +x:
# nothing about it is symmetric under y -> -y
_MAP = """---------------------- LINE DICTIONARY ---------------------------------------
LineType     Diam     MassDenInAir     EA        CB   CIntDamp  Ca   Cdn  Cdt
(-)          (m)      (kg/m)          (N)       (-)   (Pa-s)    (-)  (-)  (-)
wire         0.1      50.0            1.0E9     0.0    0        0    0    0
---------------------- NODE PROPERTIES ---------------------------------------
ID Attachment     X     Y     Z     M     B     FX   FY   FZ
(-)  (-)     (m)   (m)   (m)   (kg)  (m^3)  (N)  (N)  (N)
1    fix      400   0    depth   0     0      100    0    0
2    Vessel   10    5    -20     0     0      #    #    #
---------------------- LINE PROPERTIES ---------------------------------------
ID  LineType  UnstrLen    NodeAnch  NodeFair  Flags
(-)      (-)       (m)         (-)       (-)       (-)
1       wire      420.0       1         2         tension_fair
---------------------- SOLVER OPTIONS-----------------------------------------
Option
(-)
repeat {angles}
"""


def _map_file(tmp_path, angles):
    f = tmp_path / "asym_map.dat"
    f.write_text(_MAP.format(angles=" ".join(str(a) for a in angles)))
    return f


def _pos(spec, pid):
    return np.array(next(p for p in spec.points if p.id == pid).position)


def test_a_line_at_plus_x_repeated_at_90_deg_lands_at_minus_y(tmp_path):
    spec = read_map_input(_map_file(tmp_path, [90]), depth=100.0)
    assert [p.id for p in spec.points] == [1, 2, 3, 4] and [ln.id for ln in spec.lines] == [1, 2]
    np.testing.assert_allclose(_pos(spec, 3), [0.0, -400.0, -100.0], atol=1e-9)    # anchor: +x -> -y
    np.testing.assert_allclose(_pos(spec, 4), [5.0, -10.0, -20.0], atol=1e-9)      # (10, 5) -> (5, -10)
    anchor = next(p for p in spec.points if p.id == 3)
    np.testing.assert_allclose(anchor.force, [0.0, -100.0, 0.0], atol=1e-9)        # the force turns alike
    ln2 = spec.lines[1]
    assert (ln2.point_a, ln2.point_b) == (3, 4)


def test_repeat_numbering_follows_the_angle_list(tmp_path):
    """Line 1 + k is copy k, turned by the k-th angle (MAP++ numbers copies in the order of the list)."""
    spec = read_map_input(_map_file(tmp_path, [270, 180]), depth=100.0)
    fair = {ln.id: _pos(spec, ln.point_b) for ln in spec.lines}
    np.testing.assert_allclose(fair[2], [-5.0, 10.0, -20.0], atol=1e-9)    # 270 deg clockwise = 90 ccw
    np.testing.assert_allclose(fair[3], [-10.0, -5.0, -20.0], atol=1e-9)


def test_inline_repeat_deg_turns_as_map_does(tmp_path):
    """The deck's inline repeat_deg (documented as MAP's 'repeat') gives the same points as the file."""
    from_file = read_map_input(_map_file(tmp_path, [90, 200]), depth=100.0)
    config = {"file": None, "line_types": [{"name": "wire", "diameter": 0.1, "mass_per_length": 50.0,
                                            "ea": 1.0e9, "ba": 0.0, "ei": 0.0, "cdn": 1.2, "can": 1.0,
                                            "cdt": 0.05, "cat": 0.0, "cb": 0.0}],
              "points": [{"id": 1, "kind": "fixed", "position": [400.0, 0.0, -100.0], "mass": 0.0,
                          "volume": 0.0, "ca": 0.0, "cda": 0.0},
                         {"id": 2, "kind": "body", "position": [10.0, 5.0, -20.0], "mass": 0.0,
                          "volume": 0.0, "ca": 0.0, "cda": 0.0}],
              "lines": [{"id": None, "line_type": "wire", "point_a": 1, "point_b": 2, "length": 420.0,
                         "n_segments": 20}],
              "repeat_deg": [90.0, 200.0]}
    ctx = Context(deck_file=str(tmp_path / "deck.yaml"), deck_dir=str(tmp_path), dt=0.1, t_max=1.0,
                  water_depth=100.0)
    inline = build_spec(config, ctx)
    assert [p.id for p in inline.points] == [p.id for p in from_file.points]
    for a, b in zip(inline.points, from_file.points):
        np.testing.assert_allclose(a.position, b.position, atol=1e-9)
    assert [(ln.point_a, ln.point_b) for ln in inline.lines] == [(ln.point_a, ln.point_b) for ln in from_file.lines]


def test_mit_tlp_tensions_equal_openfast_map_output_line_by_line(reference):
    """Quasi-static tensions of the MIT/NREL TLP MAP++ file at the platform poses OpenFAST wrote equal
    MAP++'s T[1]..T[8] of the same run: with a mirrored repeat, T[2] and T[4] (the tendons at +y and -y,
    loaded differently by the mean roll and yaw) would be swapped, a 1.6 % error."""
    from openfloat.io.out_file import read_out_dataframe

    df = read_out_dataframe(reference(*MIT_OUT))
    spec = read_map_input(reference(*MIT_MAP), depth=200.0)    # the deck's WtrDpth
    qs = QuasiStaticMooring(spec)
    T = df[[f"T[{i}]" for i in range(1, 9)]].to_numpy()
    rows = np.linspace(0, len(df) - 1, 13).astype(int)
    worst = 0.0
    for k in rows:
        r = df.iloc[k]
        P = np.array([[r.PtfmSurge, r.PtfmSway, r.PtfmHeave]])
        R = rotation_matrix(*np.radians([r.PtfmRoll, r.PtfmPitch, r.PtfmYaw]))[None]
        res = qs.solve(P, R)
        worst = max(worst, float(np.max(np.abs(res.fairlead_tension / T[k] - 1.0))))
    assert worst < 1e-5, f"largest relative tension difference {worst:.2e}"
    # the check discriminates: the two side tendons differ by more than 100x the tolerance
    assert abs(T[-1, 1] / T[-1, 3] - 1.0) > 1e-3


def test_iea15_map_file_numbers_its_lines_as_the_moordyn_file_of_the_same_system():
    """The rosco package describes the IEA-15 UMaineSemi mooring twice: a MAP++ file (one line at -x,
    ``repeat 120 240``) and a MoorDyn file listing the three lines explicitly. Turned clockwise, MAP++'s
    line k is MoorDyn's line k (fairleads and anchors within the 0.2 m rounding of the MoorDyn file)."""
    from openfloat.io.moordyn_input import read_moordyn_input
    from openfloat.io.rosco_data import rosco_test_cases_dir

    base = rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi"
    if not base.is_dir():
        pytest.skip("rosco package test cases not installed")
    mp = read_map_input(base / "IEA-15-240-RWT-UMaineSemi_MAP.dat", depth=200.0)
    md = read_moordyn_input(base / "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat", depth=200.0)
    assert len(mp.lines) == len(md.lines) == 3

    def ends(spec, ln):
        return _pos(spec, ln.point_a), _pos(spec, ln.point_b)

    for a, b in zip(mp.lines, md.lines):
        (pa, pb), (qa, qb) = ends(mp, a), ends(md, b)
        # MAP's anchor end is A; MoorDyn's file attaches A to the fixed point too
        np.testing.assert_allclose(pa, qa, atol=0.25)
        np.testing.assert_allclose(pb, qb, atol=0.25)


def test_mit_tlp_hand_deck_tendons_follow_the_map_numbering(reference):
    """validation/mit_nrel_tlp/deck_rigid.yaml (and the decks copied from it) list the tendons by hand (the
    tendons model turns counter-clockwise by headings_deg): tendon k must sit where MAP++ puts line k."""
    import yaml

    from openfloat.core.paths import PROJECT_ROOT

    spec = read_map_input(reference(*MIT_MAP), depth=200.0)
    fair_map = [_pos(spec, ln.point_b) for ln in spec.lines]
    anch_map = [_pos(spec, ln.point_a) for ln in spec.lines]
    for deck in ("validation/mit_nrel_tlp/deck_rigid.yaml",
                 "examples/mit_nrel_tlp_jonswap.yaml", "examples/mit_nrel_tlp_decay.yaml"):
        raw = yaml.safe_load((PROJECT_ROOT / deck).read_text())
        fair, anch = [], []
        for t in raw["mooring"]["tendons"]:
            for h in t["headings_deg"]:
                c, s = np.cos(np.radians(h)), np.sin(np.radians(h))
                Rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
                fair.append(Rz @ np.array(t["fairlead"], float))
                anch.append(Rz @ np.array(t["anchor"], float))
        np.testing.assert_allclose(fair, fair_map, atol=1e-9, err_msg=deck)
        np.testing.assert_allclose(anch, anch_map, atol=1e-9, err_msg=deck)
