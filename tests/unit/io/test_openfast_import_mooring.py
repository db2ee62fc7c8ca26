"""OpenFAST import of the mooring file (issue 14): MAP++ -> quasi_static, MoorDyn -> lumped_mass, with
the file's run options, every other input accounted for (drop with a reason, or UnsupportedInput naming
file, line, key and value), the geometry as openfast_io and MoorPy read the same files, and the MAP++ /
MoorDyn channel names mapped onto openfloat's (checked against OpenFAST's own .out header)."""

from pathlib import Path

import numpy as np
import pytest

from openfloat.core.contract import Context
from openfloat.io.openfast_deck.context import FstContext, ModuleFile
from openfloat.io.openfast_deck.mooring import (MOORING_CHANNEL_ALIASES, map_mooring, openfloat_channel,
                                                requested_mooring_channels)
from openfloat.io.openfast_deck.record import Source, UnsupportedInput

MIT_FST = ("mit_nrel_tlp", "openfast_fst", "mit_tlp_still.fst")
OC3_FST = ("oc3_hywind", "openfast_fst", "oc3_hywind_u11p4.fst")
MIT_OUT = ("openfast_outputs", "mit_tlp_still.out")
IEA_DIR = ("IEA-15-240-RWT", "IEA-15-240-RWT-UMaineSemi")


def _rosco(*parts):
    from openfloat.io.rosco_data import rosco_test_cases_dir

    p = rosco_test_cases_dir().joinpath(*parts)
    if not p.exists():
        pytest.skip(f"rosco package test case not found: {p}")
    return p


def _import_fst(fst: Path, kind: str, depth: float):
    """map_mooring on the mooring file an OpenFAST .fst names, with the .fst's water depth."""
    f = ModuleFile.read(fst, "OpenFAST")
    ctx = FstContext(fst=f, water_depth=depth)
    deck: dict = {}
    path = f.path_of("MooringFile")
    map_mooring(ctx, path, kind, deck, f.src("MooringFile"))
    return ctx, deck, path


def _synthetic(tmp_path, text: str, *, kind="moordyn", depth=200.0, name="moor.dat"):
    fst = tmp_path / "case.fst"
    code = 1 if kind == "map" else 3
    fst.write_text(f"--- OpenFAST\nsynthetic\n{code}   CompMooring   - switch\n\"{name}\"   MooringFile   - file\n")
    (tmp_path / name).write_text(text)
    return _import_fst(fst, kind, depth)


def _validated(mooring: dict, fst: Path) -> dict:
    """The imported section through the deck schema, as `openfloat run` validates it."""
    from openfloat.io.deck import validate_deck

    raw = {"openfloat": 1, "simulation": {"dt": 0.05, "t_max": 1.0},
           "structure": {"model": "rigid", "bodies": [{"name": "hull", "mass": 1.0e6, "cm": [0.0, 0.0, 0.0]}]},
           "mooring": mooring}
    return validate_deck(raw, fst, {}).data["mooring"]


def _ctx(fst: Path, depth: float) -> Context:
    return Context(deck_file=str(fst), deck_dir=str(fst.parent), dt=0.05, t_max=1.0, water_depth=depth)


def _line_at(path: Path, lineno: int) -> str:
    return path.read_text(errors="replace").splitlines()[lineno - 1]


# --------------------------------------------------------------------------------------------- MAP++
def test_mit_tlp_map_file_becomes_a_quasi_static_mooring_with_sources(reference):
    fst = reference(*MIT_FST)
    ctx, deck, path = _import_fst(fst, "map", 200.0)
    m = deck["mooring"]
    assert m == {"model": "quasi_static", "file": str(path.resolve()), "format": "map"}
    for key in m:
        src = ctx.record.sources[f"mooring.{key}"]
        assert src.file == fst and src.line is not None
    assert "MooringFile" in _line_at(fst, ctx.record.sources["mooring.file"].line)
    assert "CompMooring" in _line_at(fst, ctx.record.sources["mooring.model"].line)
    # the deck validates and the quasi-static module builds the 8 tendons of the file from it
    from openfloat.modules.mooring.system_adapter import build_spec

    spec = build_spec(_validated(m, fst), _ctx(fst, 200.0))
    assert len(spec.lines) == 8 and {p.kind for p in spec.points} == {"fixed", "body"}


def _expand_like_map(x, y, angles):
    """MAP++ mapinit.c expand_node_position_z: x' = x cos a + y sin a, y' = -x sin a + y cos a."""
    out = [(x, y)]
    for a in np.radians(angles):
        out.append((x * np.cos(a) + y * np.sin(a), -x * np.sin(a) + y * np.cos(a)))
    return out


@pytest.mark.parametrize("case, depth", [(MIT_FST, 200.0), (OC3_FST, 320.0)])
def test_map_geometry_equals_openfast_io_reading(reference, case, depth):
    """Line type, nodes, lines and repeat angles as openfast_io reads the MAP++ file; the repeated
    copies where MAP++'s formula puts openfast_io's base nodes."""
    from openfloat.io.map_input import read_map_input
    from openfloat.io.openfast_cache import read_openfast_file

    _, deck, path = _import_fst(reference(*case), "map", depth)
    ref = read_openfast_file(path, "MAP")
    spec = read_map_input(deck["mooring"]["file"], depth=depth)
    t = spec.line_types[ref["LineType"][0]]
    assert (t.diameter, t.mass_per_length, t.EA, t.CB) == (ref["Diam"][0], ref["MassDenInAir"][0], ref["EA"][0],
                                                            ref["CB"][0])
    repeat = [float(a) for row in ref["Option"] if row[0].lower() == "repeat" for a in row[1:]]
    n_nodes, n_lines = len(ref["Node"]), len(ref["Line"])
    assert len(spec.points) == n_nodes * (1 + len(repeat)) and len(spec.lines) == n_lines * (1 + len(repeat))
    kinds = {"fix": "fixed", "vessel": "body", "connect": "free"}
    for j in range(n_nodes):
        z = -depth if str(ref["Z"][j]).lower() == "depth" else float(ref["Z"][j])
        for k, (x, y) in enumerate(_expand_like_map(float(ref["X"][j]), float(ref["Y"][j]), repeat)):
            p = spec.points[k * n_nodes + j]
            assert p.kind == kinds[ref["Type"][j].lower()]
            np.testing.assert_allclose(p.position, (x, y, z), atol=1e-9)
    for k in range(1 + len(repeat)):
        for j in range(n_lines):
            ln = spec.lines[k * n_lines + j]
            assert ln.length == ref["UnstrLen"][j]
            assert (ln.point_a, ln.point_b) == (ref["NodeAnch"][j] + k * n_nodes, ref["NodeFair"][j] + k * n_nodes)


def test_oc3_map_dynamics_columns_are_recorded_as_unused(reference):
    ctx, deck, path = _import_fst(reference(*OC3_FST), "map", 320.0)
    drops = [d for d in ctx.record.dropped if d.source.file == path]
    assert len(drops) == 1 and "CIntDamp" in drops[0].source.key and "lumped-mass" in drops[0].reason
    assert drops[0].value["CIntDamp"] == "1.0E8"
    assert "LINE DICTIONARY" in _line_at(path, 1) and drops[0].source.line == 4


_MAP_ONE_LINE = """---------------------- LINE DICTIONARY ---------------------------------------
LineType     Diam     MassDenInAir     EA        CB   CIntDamp  Ca   Cdn  Cdt
(-)          (m)      (kg/m)          (N)       (-)   (Pa-s)    (-)  (-)  (-)
chain        0.09     77.7            3.8E8     0.0    0        0    0    0
---------------------- NODE PROPERTIES ---------------------------------------
ID Attachment     X     Y     Z     M     B     FX   FY   FZ
(-)  (-)     (m)   (m)   (m)   (kg)  (m^3)  (N)  (N)  (N)
1    fix      800   0    depth   0     0      #    #    #
2    Vessel   5     0    -70     0     0      #    #    #
---------------------- LINE PROPERTIES ---------------------------------------
ID  LineType  UnstrLen    NodeAnch  NodeFair  Flags
(-)      (-)       (m)         (-)       (-)       (-)
1       chain     850.0       1         2         {flags}
---------------------- SOLVER OPTIONS-----------------------------------------
Option
(-)
{options}
"""


def _map(tmp_path, flags="tension_fair", options="repeat 120 240"):
    return _synthetic(tmp_path, _MAP_ONE_LINE.format(flags=flags, options=options), kind="map", depth=320.0)


def test_map_flags_without_counterpart_are_recorded(tmp_path):
    """damage_time: MAP++ parses it but never acts on it (no failure, as in OpenFAST); output flags such
    as H_FAIR are the OutList mapping's (outlist.py) and not recorded twice."""
    ctx, deck, path = _map(tmp_path, flags="tension_fair damage_time 42.5 h_fair")
    assert "failures" not in deck["mooring"]
    by_key = {d.source.key: d for d in ctx.record.dropped}
    assert by_key["DAMAGE_TIME"].value == "42.5" and by_key["DAMAGE_TIME"].source == Source(path, 13, "DAMAGE_TIME")
    assert "never acts on it" in by_key["DAMAGE_TIME"].reason and by_key["DAMAGE_TIME"].significant
    assert "H_FAIR" not in by_key and "TENSION_FAIR" not in by_key


def test_map_solver_options_are_recorded_with_their_reason(tmp_path):
    ctx, deck, path = _map(tmp_path, options="help\nouter_tol 1e-5\ninner_max_its 100\nkb_default 3e6\n"
                                               "repeat 120 240\nfoo_bar 3")
    by_key = {d.source.key: d for d in ctx.record.dropped}
    assert set(by_key) == {"help", "outer_tol", "inner_max_its", "kb_default", "foo_bar"}
    assert "tolerances" in by_key["outer_tol"].reason and by_key["outer_tol"].value == "1e-5"
    assert "lumped-mass" in by_key["kb_default"].reason and "ignores" in by_key["foo_bar"].reason
    assert by_key["foo_bar"].source.line == 22 and by_key["foo_bar"].significant
    assert not by_key["outer_tol"].significant and not by_key["help"].significant


@pytest.mark.parametrize("flags, options, key", [
    ("tension_fair omit_contact", "repeat 120 240", "OMIT_CONTACT"),
    ("linear_spring", "repeat 120 240", "LINEAR_SPRING"),
    ("tension_fair", "lm_model", "lm_model"),
])
def test_map_inputs_that_change_the_physics_are_refused(tmp_path, flags, options, key):
    with pytest.raises(UnsupportedInput) as e:
        _map(tmp_path, flags=flags, options=options)
    assert e.value.key == key and e.value.file.endswith("moor.dat") and e.value.line in (13, 17)
    assert e.value.expected


def test_map_options_map_ignores_are_recorded_as_without_effect(tmp_path):
    ctx, deck, _ = _map(tmp_path, options="ref_position 0 0 -10\nwave_kinematics\nrepeat 120 240")
    by_key = {d.source.key: d for d in ctx.record.dropped}
    assert deck["mooring"]["model"] == "quasi_static" and set(by_key) == {"ref_position", "wave_kinematics"}
    assert not any(d.significant for d in by_key.values()) and by_key["ref_position"].value == "0 0 -10"


# -------------------------------------------------------------------------------------------- MoorDyn
def test_iea15_moordyn_v2_options_and_outputs():
    fst = _rosco(*IEA_DIR, "IEA-15-240-RWT-UMaineSemi.fst")
    ctx, deck, path = _import_fst(fst, "moordyn", 200.0)
    m = deck["mooring"]
    assert (m["model"], m["format"], m["file"]) == ("lumped_mass", "moordyn", str(path.resolve()))
    # dtM, kbot, cbot, TmaxIC: values and lines as openfast_io reads the file's option list
    from openfloat.io.openfast_cache import read_openfast_file

    ref = read_openfast_file(path, "MoorDyn")
    opt = dict(zip([n.lower() for n in ref["option_names"]], ref["option_values"]))
    assert (m["dt"], m["kbot"], m["cbot"], m["initial_settle"]) == (opt["dtm"], opt["kbot"], opt["cbot"],
                                                                    opt["tmaxic"])
    for key, word in (("dt", "dtM"), ("kbot", "kbot"), ("cbot", "cbot"), ("initial_settle", "TmaxIC")):
        src = ctx.record.sources[f"mooring.{key}"]
        assert src.file == path and src.key.lower() == word.lower()
        assert word.lower() in _line_at(path, src.line).lower()
    dropped = {d.source.key: d for d in ctx.record.dropped}
    assert {"dtIC", "threshIC"} <= set(dropped) and "CdScaleIC" not in dropped     # CdScaleIC = 4 = ours
    assert not [d for d in ctx.record.dropped if d.source.key == "OUTPUTS"]     # outlist.py's to record
    assert "node_outputs" not in m
    assert [(a, b) for a, b, _ in requested_mooring_channels(path, "moordyn")] == \
        [(f"{w}{i}", f"{w}{i}") for w in ("FAIRTEN", "ANCHTEN") for i in (1, 2, 3)]
    # the lumped-mass module builds from the imported section with the file's dtM and settling time
    from openfloat.modules.mooring.lumped_mass_adapter import LumpedMassMooringModule

    mod = LumpedMassMooringModule()
    p = mod.init(_validated(m, fst), _ctx(fst, 200.0)).params
    assert (p.dt_internal, p.settle) == (opt["dtm"], opt["tmaxic"]) and p.n_lines == 3
    assert [c.name for c in mod.channels(p)] == [f"{w}{i}" for w in ("FAIRTEN", "ANCHTEN") for i in (1, 2, 3)]


def test_iea15_moordyn_geometry_equals_moorpy_reading():
    mp = pytest.importorskip("moorpy")
    from openfloat.io.moordyn_input import read_moordyn_input

    path = _rosco(*IEA_DIR, "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat")
    spec = read_moordyn_input(path, depth=200.0)
    ms = mp.System(file=str(path), depth=200.0)
    kind = {-1: "body", 1: "fixed", 0: "free"}
    assert len(ms.pointList) == len(spec.points) and len(ms.lineList) == len(spec.lines)
    for p, q in zip(spec.points, ms.pointList):
        assert p.kind == kind[q.type] and p.mass == q.m and p.volume == q.v
        np.testing.assert_allclose(p.position, q.r, atol=1e-12)
    ends = {}
    for q in ms.pointList:
        for line, end_b in zip(q.attached, q.attachedEndB):
            ends[(line, end_b)] = q.number
    for ln, ql in zip(spec.lines, ms.lineList):
        t, qt = spec.line_types[ln.line_type], ql.type
        assert (ln.length, ln.n_segments + 1) == (ql.L, ql.nNodes)
        assert (t.diameter, t.mass_per_length, t.EA, t.BA, t.EI) == (qt["d_vol"], qt["m"], qt["EA"], qt["BA"],
                                                                     qt["EI"])
        assert (t.Cdn, t.Can, t.Cdt, t.Cat) == (qt["Cd"], qt["Ca"], qt["CdAx"], qt["CaAx"])
        assert (ln.point_a, ln.point_b) == (ends[(ql.number, 0)], ends[(ql.number, 1)])


def test_moordyn_node_position_outputs_turn_on_node_outputs():
    """MHK_RM1 (rosco package) asks for L1N<j>pZ and L3N<j>pZ: lines 1 and 3 get node outputs; its
    CdScaleIC 1 differs from openfloat's fixed 4 and is recorded."""
    fst = _rosco("MHK_RM1", "MHK_RM1_Floating.fst")
    ctx, deck, path = _import_fst(fst, "moordyn", 50.0)
    assert deck["mooring"]["node_outputs"] == [1, 3]
    assert "L1N1pZ" in _line_at(path, ctx.record.sources["mooring.node_outputs"].line)
    assert any(d.source.key == "CDSCALEIC" and "by 4" in d.reason for d in ctx.record.dropped)
    names = [b for _, b, _ in requested_mooring_channels(path, "moordyn")]
    assert "L1N40pz" in names and "L3N1pz" in names


_MD_V1 = """--------------------- MoorDyn Input File ------------------------------------
v1 layout (OpenFAST 2.x MoorDyn): counts, LINE DICTIONARY, NODE PROPERTIES, LINE PROPERTIES
FALSE    Echo      - echo the input file data (flag)
---------------------- LINE DICTIONARY ---------------------------------------
1    NTypes   - number of LineTypes
Name     Diam      MassDen   EA        BA/-zeta   Can    Cat    Cdn    Cdt
(-)      (m)       (kg/m)    (N)       (N-s/-)    (-)    (-)    (-)    (-)
chain    0.0766    113.35    7.536E8   -0.8       0.865  0.0    2.0    0.4
---------------------- NODE PROPERTIES ---------------------------------------
2    NConnects - number of connections including anchors and fairleads
Node     Type      X        Y         Z        M        V        FX       FY      FZ     CdA   CA
(-)      (-)       (m)      (m)       (m)      (kg)     (m^3)    (kN)     (kN)    (kN)   (m^2)  (-)
1        Fixed     853.87   0.0       -320.0   0        0        0        0       0      0      0
2        Vessel    5.2      0.0       -70.0    0        0        0        0       0      0      0
---------------------- LINE PROPERTIES ---------------------------------------
1    NLines    - number of line objects
Line     LineType  UnstrLen  NumSegs   NodeAnch  NodeFair  Flags/Outputs
(-)      (-)       (m)       (-)       (-)       (-)       (-)
1        chain     902.2     20        1         2         p
---------------------- SOLVER OPTIONS ----------------------------------------
0.002    dtM       - time step to use in mooring integration (s)
3.0e6    kBot      - bottom stiffness (Pa/m)
3.0e5    cBot      - bottom damping (Pa-s/m)
{depth}    WtrDpth   - water depth (m)
1.0      dtIC      - time interval for analyzing convergence during IC gen (s)
100.0    TmaxIC    - max time for ic gen (s)
4.0      CdScaleIC - factor by which to scale drag coefficients during dynamic relaxation (-)
0.01     threshIC  - threshold for IC convergence (-)
{extra}
------------------------ OUTPUTS --------------------------------------------
FairTen1
AnchTen1
L1N10pX
L1N25pX
END
------------------------- need this line --------------------------------------
"""


def test_moordyn_v1_layout(tmp_path):
    ctx, deck, path = _synthetic(tmp_path, _MD_V1.format(depth="320.0", extra=""), depth=320.0)
    m = deck["mooring"]
    assert (m["dt"], m["kbot"], m["cbot"], m["initial_settle"], m["node_outputs"]) == (0.002, 3e6, 3e5, 100.0, [1])
    assert ctx.record.sources["mooring.dt"] == Source(path, 21, "dtM")
    assert any(d.value == "L1N25pX" and "nodes 0..20" in d.reason for d in ctx.record.dropped)
    from openfloat.io.moordyn_input import read_moordyn_input

    spec = read_moordyn_input(path, depth=320.0)
    assert spec.line_types["chain"].Cdn == 2.0 and spec.line_types["chain"].Can == 0.865
    assert [ln.n_segments for ln in spec.lines] == [20] and spec.points[1].kind == "body"


def test_auto_format_tells_moordyn_v1_from_map(tmp_path, reference):
    """MoorDyn v1 files carry MAP++'s three section titles; format 'auto' must still read them as MoorDyn."""
    from openfloat.modules.mooring.system_adapter import _file_format

    _, _, path = _synthetic(tmp_path, _MD_V1.format(depth="320.0", extra=""), depth=320.0)
    assert _file_format(path, "auto") == "moordyn"
    _, _, map_path = _import_fst(reference(*OC3_FST), "map", 320.0)
    assert _file_format(map_path, "auto") == "map"


def test_moordyn_water_depth_other_than_the_fst_is_refused(tmp_path):
    with pytest.raises(UnsupportedInput) as e:
        _synthetic(tmp_path, _MD_V1.format(depth="300.0", extra=""), depth=320.0)
    assert e.value.key == "WtrDpth" and e.value.line == 24 and e.value.value == "300.0"
    assert "320" in e.value.expected and "moor.dat:24" in str(e.value)


@pytest.mark.parametrize("extra, key", [
    ("1        WaterKin  - wave kinematics", "WaterKin"),
    ("0.3      mu_kT     - friction", "mu_kT"),
    ("1000.0   rhoW      - density", "rhoW"),
])
def test_moordyn_options_that_change_the_physics_are_refused(tmp_path, extra, key):
    with pytest.raises(UnsupportedInput) as e:
        _synthetic(tmp_path, _MD_V1.format(depth="320.0", extra=extra), depth=320.0)
    assert e.value.key == key and e.value.line == 29


def test_moordyn_unknown_option_is_recorded(tmp_path):
    ctx, _, _ = _synthetic(tmp_path, _MD_V1.format(depth="320.0", extra="7  FancyOption - ?"), depth=320.0)
    d = [d for d in ctx.record.dropped if d.source.key == "FancyOption"]
    assert len(d) == 1 and d[0].source.line == 29 and "ignores" in d[0].reason


_MD_V2 = """--------------------- MoorDyn Input File ------------------------------------
v2 layout
----------------------- LINE TYPES ------------------------------------------
Name  Diam  MassDen  EA       BA/-zeta  EI    Cd    Ca    CdAx   CaAx  {type_extra_head}
(-)   (m)   (kg/m)   (N)      (N-s/-)   (-)   (-)   (-)   (-)    (-)   {type_extra_unit}
main  0.333  685.00  {ea}  -1.0      0    2.0   0.82  0.4    0.27  {type_extra}
{bodies}---------------------- POINTS --------------------------------
ID   Attachment  X         Y       Z       M    V    CdA   CA
(-)  (-)      (m)       (m)     (m)    (kg) (m^3) (m^2) (-)
1   {fair}  -58.000    0.000 -14.000     0    0    0    0
2   Fixed  -837.600    0.000 {anchor_z}    0    0    0    0
---------------------- LINES --------------------------------------
ID  LineType  AttachA   AttachB  UnstrLen  NumSegs  Outputs
(-)   (-)       (-)       (-)      (m)       (-)      (-)
1     main       2         {end_b}     850.00      50        {outs}
{after}---------------------- OPTIONS ---------------------------------------
0.001    dtM       - time step to use in mooring integration (s)
{opts}------------------------ OUTPUTS --------------------------------------------
FairTen1
END
------------------------- need this line --------------------------------------
"""
_V2 = dict(type_extra_head="", type_extra_unit="", type_extra="", ea="3.27E+09", bodies="", fair="Vessel",
           end_b="1", outs="-", after="", opts="", anchor_z="-200.000")


def _v2(tmp_path, **kw):
    return _synthetic(tmp_path, _MD_V2.format(**{**_V2, **kw}), depth=200.0)


def test_moordyn_v2_line_output_letters(tmp_path):
    ctx, deck, path = _v2(tmp_path, outs="pt")
    assert deck["mooring"]["node_outputs"] == [1]
    d = [d for d in ctx.record.dropped if d.source.key == "LINES Outputs"]
    assert len(d) == 1 and d[0].value == "t" and "segment tensions" in d[0].reason and d[0].source.line == 15


_BODY = """---------------------- BODIES ---------------------------------------
ID   Attachment  X0   Y0   Z0   r0   p0  y0   Mass  CG*   I*    Volume   CdA*   Ca*
(#)  (-)         (m)  (m)  (m)  (deg) (deg) (deg) (kg) (m)  (kg-m^2) (m^3) (m^2) (-)
1    Coupled     0    0    0    0     0    0     0    0    0        0     0      0
"""


@pytest.mark.parametrize("kw, key, line", [
    (dict(bodies=_BODY), "BODIES", 10),
    (dict(fair="Body1"), "POINTS Attachment", 10),
    (dict(fair="Turbine2"), "POINTS Attachment", 10),
    (dict(end_b="R1A"), "LINES AttachB", 15),
    (dict(ea="3.27E+09|4.0E9"), "LINE TYPES main EA", 6),
    (dict(ea="ea_curve.txt"), "LINE TYPES main EA", 6),
    (dict(type_extra_head="Cl dF cF", type_extra_unit="(-) (-) (-)", type_extra="0.8 0.1 0.1"),
     "LINE TYPES main Cl", 6),
    (dict(after="---------------------- EXTERNAL LOADS ----------------\nID Object Fx\n(-) (-) (N)\n"
                "1 Body1 1000\n"), "EXTERNAL LOADS", 19),
    (dict(after="---------------------- RODS ----------------\nID RodType AttachA AttachB\n(-) (-) (-) (-)\n"
                "1 pipe 2 1\n"), "RODS", 19),
])
def test_moordyn_inputs_openfloat_does_not_model_are_refused_naming_the_line(tmp_path, kw, key, line):
    with pytest.raises(UnsupportedInput) as e:
        _v2(tmp_path, **kw)
    err = e.value
    assert err.key == key and err.line == line and err.file.endswith("moor.dat") and err.expected
    assert f"moor.dat:{line}" in str(err)


@pytest.mark.parametrize("word, kind", [("Vessel", "body"), ("Ves", "body"), ("Vessel2", "body"), ("Cpld", "body"),
                                        ("Coupled", "body"), ("Turbine1", "body"), ("T1", "body"),
                                        ("Free", "free"), ("P", "free"), ("Point", "free")])
def test_moordyn_attachment_words_as_moordyn_reads_them(tmp_path, word, kind):
    """MoorDyn.f90 reads the letters before a number: Vessel2 is the platform, T1 turbine 1 (this one)."""
    from openfloat.io.moordyn_input import read_moordyn_input

    _, _, path = _v2(tmp_path, fair=word)
    p = read_moordyn_input(path, depth=200.0).points[0]
    assert (p.kind, p.body) == (kind, 0)


@pytest.mark.parametrize("z", ["seabed", "SEABED", "ground", "floor"])
def test_moordyn_anchor_on_the_seabed_keyword(tmp_path, z):
    from openfloat.io.moordyn_input import read_moordyn_input

    _, _, path = _v2(tmp_path, anchor_z=z)
    assert read_moordyn_input(path, depth=200.0).points[1].position[2] == -200.0


@pytest.mark.parametrize("value, scheme", [("RK4", "rk4"), ("rk2", "rk2")])
def test_moordyn_time_scheme(tmp_path, value, scheme):
    ctx, deck, path = _v2(tmp_path, opts=f"{value}   tScheme   - integrator\n")
    assert deck["mooring"]["scheme"] == scheme and ctx.record.sources["mooring.scheme"] == Source(path, 18, "tScheme")


def test_moordyn_unsupported_time_scheme(tmp_path):
    with pytest.raises(UnsupportedInput) as e:
        _v2(tmp_path, opts="AB3   tScheme   - integrator\n")
    assert e.value.key == "tScheme" and e.value.line == 18 and "RK2 or RK4" in e.value.expected


@pytest.mark.parametrize("table", [
    "FailID  Point  Line(s)  FailTime  FailTen\n(-)  (-)  (-)  (s)  (N)\n1  1  1  12.5  0\n",     # OpenFAST v5
    "Point  Line(s)  FailTime  FailTen\n(-)  (-)  (s)  (N)\n1  1  12.5  0\n",                   # MoorDyn v2.0
])
def test_moordyn_failure_table_with_and_without_fail_id(tmp_path, table):
    """OpenFAST v5's MoorDyn FAILURE rows start with FailID (MoorDyn.f90); MoorDyn v2.0's do not."""
    from openfloat.io.moordyn_input import read_moordyn_input
    from openfloat.modules.mooring.failure import FailureMonitor

    ctx, deck, path = _v2(tmp_path, after="---------------------- FAILURE ----------------\n" + table)
    spec = read_moordyn_input(path, depth=200.0)
    assert spec.options["failures"] == [{"point": 1, "lines": [1], "time": 12.5, "tension": 0.0}]
    (f,) = FailureMonitor.from_spec(spec).failures
    assert (f.line, f.end, f.time, f.tension) == (0, "B", 12.5, None)    # point 1 is end B (the fairlead)
    assert any("FAILURE table (1 events)" in n for n in ctx.record.notes)


def test_a_table_column_openfloat_does_not_read_must_be_zero(tmp_path):
    text = _MD_V2.format(**_V2).replace("CdA   CA\n", "CdA   CA   Foo\n").replace(
        "-14.000     0    0    0    0\n", "-14.000     0    0    0    0    3.5\n")
    with pytest.raises(UnsupportedInput) as e:
        _synthetic(tmp_path, text, depth=200.0)
    assert (e.value.key, e.value.line, e.value.value) == ("POINTS Foo", 10, "3.5")
    ok = _MD_V2.format(**_V2).replace("CdA   CA\n", "CdA   CA   Foo\n").replace(
        "-14.000     0    0    0    0\n", "-14.000     0    0    0    0    0\n")
    _synthetic(tmp_path, ok, depth=200.0)


def test_map_header_aliases_of_the_reader_are_not_unknown_columns(tmp_path):
    text = _MAP_ONE_LINE.format(flags="tension_fair", options="repeat 120 240").replace("MassDenInAir", "Mass/m")
    _, deck, _ = _synthetic(tmp_path, text, kind="map", depth=320.0)
    assert deck["mooring"]["model"] == "quasi_static"


def test_moordyn_vortex_columns_at_zero_are_accepted(tmp_path):
    ctx, deck, _ = _v2(tmp_path, type_extra_head="Cl dF cF", type_extra_unit="(-) (-) (-)", type_extra="0 0 0")
    assert deck["mooring"]["model"] == "lumped_mass"


# ------------------------------------------------------------------------------------------- channels
def test_map_channel_names_of_openfast_output_are_openfloat_channels(reference):
    """Every MAP++ channel in OpenFAST's .out header of the MIT TLP run has an alias, and the alias is a
    channel the imported quasi-static mooring provides."""
    from openfloat.io.out_file import read_out_dataframe
    from openfloat.modules.mooring.quasi_static_adapter import QuasiStaticMooringModule

    fst = reference(*MIT_FST)
    _, deck, path = _import_fst(fst, "map", 200.0)
    cols = [c for c in read_out_dataframe(reference(*MIT_OUT)).columns if "[" in c]   # MAP++ naming: Q[i]
    mod = QuasiStaticMooringModule()
    init = mod.init(_validated(deck["mooring"], fst), _ctx(fst, 200.0))
    ours = {c.name for c in mod.channels(init.params)}
    assert cols == [f"T[{i}]" for i in range(1, 9)]
    for c in cols:
        assert MOORING_CHANNEL_ALIASES["MAP"][c] == openfloat_channel(c) and openfloat_channel(c) in ours
    req = requested_mooring_channels(path, "map")
    assert [a for a, _, _ in req if a.startswith("T[")] == cols
    assert all(b in ours for _, b, _ in req)


def test_channel_name_mapping():
    assert openfloat_channel("T_a[12]") == "ANCHTEN12" and openfloat_channel("t[3]") == "FAIRTEN3"
    assert openfloat_channel("FAIRTEN2") == "FAIRTEN2" and openfloat_channel("AnchTen7") == "ANCHTEN7"
    assert openfloat_channel("L2N17PX") == "L2N17px" and openfloat_channel("l1n0pz") == "L1N0pz"
    for name in ("H[1]", "Con1fx", "L1N3T", "Body1Fx", "fx"):
        assert openfloat_channel(name) is None
    assert MOORING_CHANNEL_ALIASES["MoorDyn"]["FairTen100"] == "FAIRTEN100"
