"""ServoDyn and InflowWind files -> the deck's servo, structure yaw and inflow sections (issue 14).

The acceptance decks' mapping is checked against NREL's openfast_io reading of the same files
(imported lazily; its positional reader cannot read the OpenFAST v3.3 DTU layout, which is checked
by its own test). Synthetic files in tmp_path test the DLL substitution and its refusal, the simple
controller, manoeuvres and the clear errors.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import pytest

from openfloat.core.errors import DataFileError, DeckError
from openfloat.io.openfast_deck.context import FstContext, ModuleFile
from openfloat.io.openfast_deck.inflowwind import map_inflowwind
from openfloat.io.openfast_deck.record import UnsupportedInput
from openfloat.io.openfast_deck.servodyn import map_servodyn


def _rosco_cases():
    from openfloat.io.rosco_data import rosco_available, rosco_test_cases_dir

    return rosco_test_cases_dir() if rosco_available() else None


def _reference():
    from openfloat.core.paths import reference_root

    return reference_root()


DECKS = {
    "mit_tlp": ("ref", "mit_nrel_tlp/openfast_fst/mit_tlp_still.fst"),
    "oc3": ("ref", "oc3_hywind/openfast_fst/oc3_hywind_u11p4.fst"),
    "nrel5mw": ("rosco", "NREL-5MW/NREL-5MW.fst"),
    "nrel2p8": ("rosco", "NREL_2p8_127/NREL-2p8-127.fst"),
    "iea15_semi": ("rosco", "IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst"),
}
DTU = "dtu10mw_rwt/openfast_v3/2_1SteadyWind10ms/DTU_10MW_RWT.fst"


def _deck_path(where, rel):
    root = _reference() if where == "ref" else _rosco_cases()
    p = None if root is None else Path(root) / rel
    if p is None or not p.is_file():
        pytest.skip(f"acceptance deck not available: {rel} ({'../shared/reference' if where == 'ref' else 'rosco'})")
    return p


def _import(fst_path: Path):
    fst = ModuleFile.read(fst_path, "OpenFAST")
    ctx = FstContext(fst=fst)
    ctx.t_max, ctx.dt = fst.get("TMax"), fst.get("DT")
    sd = ModuleFile.read(fst.path_of("ServoFile"), "ServoDyn", named_by=fst.src("ServoFile"))
    iw = ModuleFile.read(fst.path_of("InflowFile"), "InflowWind", named_by=fst.src("InflowFile"))
    deck: dict = {}
    map_servodyn(ctx, sd, deck)
    map_inflowwind(ctx, iw, deck)
    return ctx, sd, iw, deck


def _openfast_io(fst_path: Path, sd: ModuleFile, iw: ModuleFile):
    from openfast_io.FAST_reader import InputReader_OpenFAST   # slow import: only here

    rd = InputReader_OpenFAST()
    rd.FAST_directory = str(fst_path.parent)
    rd.fst_vt["Fst"]["ServoFile"] = os.path.relpath(sd.path, fst_path.parent)
    rd.fst_vt["Fst"]["InflowFile"] = os.path.relpath(iw.path, fst_path.parent)
    rd.read_ServoDyn()
    rd.read_InflowWind()
    return rd.fst_vt["ServoDyn"], rd.fst_vt["InflowWind"]


def _validated(section: str, data: dict) -> dict:
    """The section through its module's schema, as a YAML deck's would be (defaults filled)."""
    from openfloat.core.schema import Field, Where, validate
    from openfloat.glue.registry import REGISTRY, module_class

    schema = {"model": Field("choice", choices=tuple(REGISTRY[section]))}
    schema.update(module_class(section, data["model"]).config_schema)
    return validate(data, schema, Where("imported"), prefix=section, resolve_path=lambda v, k: v)


def _check_sources(ctx, deck_keys):
    """Every value carries its OpenFAST file and a line that names the key."""
    for path in deck_keys:
        src = ctx.record.sources.get(path)
        assert src is not None, path
        if src.line is not None:
            line = src.file.read_text(errors="replace").splitlines()[src.line - 1]
            assert src.key.split("(")[0].lower() in line.lower(), (path, src, line)


def _leaf_paths(d, prefix=""):
    for k, v in d.items():
        p = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            yield from _leaf_paths(v, p)
        else:
            yield p


@pytest.mark.parametrize("name", list(DECKS))
def test_acceptance_deck_maps_as_openfast_io_reads_it(name):
    fst_path = _deck_path(*DECKS[name])
    ctx, sd, iw, deck = _import(fst_path)
    osd, oiw = _openfast_io(fst_path, sd, iw)
    servo, inflow = deck["servo"], deck["inflow"]

    assert (osd["PCMode"], osd["VSContrl"]) == (5, 5) and servo["model"] == "discon"
    assert servo["generator"]["efficiency"] == pytest.approx(osd["GenEff"] / 100)
    assert servo["generator"]["brake_torque"] == pytest.approx(osd["HSSBrTqF"])
    assert servo["modes"]["brake_ramp_time"] == pytest.approx(osd["HSSBrDT"])
    for key, ok in (("yaw_spring", "YawSpr"), ("yaw_damping", "YawDamp"), ("yaw_neutral", "YawNeut")):
        assert deck["structure"][key] == pytest.approx(osd[ok])
    d = servo["discon"]
    assert Path(d["infile"]) == Path(os.path.normpath(osd["DLL_InFile"]))
    assert d["proc_name"] == osd["DLL_ProcName"]
    assert d["individual_pitch"] == (osd["Ptch_Cntrl"] == 1)
    assert "dt" not in d and str(osd["DLL_DT"]).strip('"').lower() == "default"
    assert servo["pitch_actuator"]["time_constant"] == pytest.approx(1 / (2 * math.pi * osd["BPCutoff"]))
    # the deck's placeholder library is replaced by the installed ROSCO, and the run says so
    from openfloat.io.rosco_data import discon_library

    assert not Path(osd["DLL_FileName"]).is_file()
    assert d["library"] == str(discon_library())
    assert len(ctx.record.substitutions) == 1 and "DLL_FileName" in ctx.record.substitutions[0]

    assert oiw["WindType"] == 1 and inflow["model"] == "steady"
    assert inflow["speed"] == pytest.approx(oiw["HWindSpeed"])
    assert inflow["reference_height"] == pytest.approx(oiw["RefHt"])
    assert inflow["shear_exponent"] == pytest.approx(oiw["PLExp"])
    assert inflow["direction_deg"] == pytest.approx(oiw["PropagationDir"])
    assert inflow["upflow_deg"] == pytest.approx(oiw["VFlowAng"])
    assert inflow["probe"][2] == pytest.approx(float(oiw["WindVziList"][0]))

    _check_sources(ctx, [p for p in _leaf_paths(deck)])
    _validated("inflow", inflow)
    from openfloat.modules.servo.config import build_servo_config

    cfg = build_servo_config(_validated("servo", servo), dt=ctx.dt)
    assert cfg.discon.library == discon_library() and cfg.discon.infile.is_file()


def test_dtu_v3_layout_windows_servo_path_and_dll_placeholder():
    """OpenFAST v3.3 DTU deck: 'Control\\DTU_10MW_RWT_ServoDyn.dat', DLL 'libdiscon.dll' (Windows),
    DLL_InFile relative to the ServoDyn file's folder (Control/)."""
    fst_path = _deck_path("ref", DTU)
    ctx, sd, iw, deck = _import(fst_path)
    assert sd.path.parent.name == "Control"
    d = deck["servo"]["discon"]
    assert Path(d["infile"]).parent == sd.dir and Path(d["infile"]).is_file()
    sub = ctx.record.substitutions[0]
    assert "libdiscon.dll" in sub and f":{sd.keys.line_of('DLL_FileName')} " in sub
    assert "written for ROSCO" in sub          # the DISCON.IN's ROSCO version is named
    assert deck["servo"]["generator"]["gearbox_ratio"] == ModuleFile.read(
        fst_path.parent / "DTU_10MW_RWT_ElastoDyn.dat", "ElastoDyn").get("GBRatio")
    assert deck["inflow"]["model"] == "steady" and deck["inflow"]["speed"] == iw.get("HWindSpeed")


# ------------------------------------------------------------------------------ synthetic files
SD_TEMPLATE = """------- SERVODYN v1.05.* INPUT FILE --------------------------------------------
synthetic test file
---------------------- SIMULATION CONTROL --------------------------------------
False         Echo         - Echo
"default"     DT           - Communication interval
---------------------- PITCH CONTROL -------------------------------------------
{PCMode}      PCMode       - Pitch control mode
0             TPCOn        - Time to enable active pitch control (s)
{TPitManS}    TPitManS(1)  - Time to start override pitch maneuver for blade 1
{TPitManS}    TPitManS(2)  - Time to start override pitch maneuver for blade 2
{TPitManS3}   TPitManS(3)  - Time to start override pitch maneuver for blade 3
2             PitManRat(1) - Pitch rate
2             PitManRat(2) - Pitch rate
2             PitManRat(3) - Pitch rate
90            BlPitchF(1)  - Blade 1 final pitch (degrees)
90            BlPitchF(2)  - Blade 2 final pitch (degrees)
90            BlPitchF(3)  - Blade 3 final pitch (degrees)
---------------------- GENERATOR AND TORQUE CONTROL ----------------------------
{VSContrl}    VSContrl     - Variable-speed control mode
2             GenModel     - Generator model
94.4          GenEff       - Generator efficiency (%)
True          GenTiStr     - Method to start the generator
True          GenTiStp     - Method to stop the generator
9999.9        SpdGenOn     - Generator speed to turn on the generator (rpm)
0             TimGenOn     - Time to turn on the generator (s)
9999.9        TimGenOf     - Time to turn off the generator (s)
---------------------- SIMPLE VARIABLE-SPEED TORQUE CONTROL --------------------
1161.963      VS_RtGnSp    - Rated generator speed (rpm)
43093.55      VS_RtTq      - Rated generator torque (N-m)
0.0255764     VS_Rgn2K     - Generator torque constant in Region 2 (N-m/rpm^2)
10            VS_SlPc      - Rated generator slip percentage in Region 2 1/2 (%)
---------------------- HIGH-SPEED SHAFT BRAKE ----------------------------------
0             HSSBrMode    - HSS brake model
9999.9        THSSBrDp     - Time to initiate deployment of the HSS brake (s)
0.6           HSSBrDT      - Time for HSS-brake to reach full deployment once initiated (sec)
28116.2       HSSBrTqF     - Fully deployed HSS-brake torque (N-m)
---------------------- NACELLE-YAW CONTROL -------------------------------------
{YCMode}      YCMode       - Yaw control mode
9999.9        TYCOn        - Time to enable active yaw control (s)
0             YawNeut      - Neutral yaw position (degrees)
9.02832E+09   YawSpr       - Nacelle-yaw spring constant (N-m/rad)
1.916E+07     YawDamp      - Nacelle-yaw damping constant (N-m/(rad/s))
9999.9        TYawManS     - Time to start override yaw maneuver (s)
2             YawManRat    - Yaw maneuver rate (deg/s)
0             NacYawF      - Final yaw angle for override yaw maneuvers (degrees)
---------------------- BLADED INTERFACE ----------------------------------------
"{DLL}"       DLL_FileName - Name/location of the dynamic library
"{INFILE}"    DLL_InFile   - Name of input file sent to the DLL (-)
"DISCON"      DLL_ProcName - Name of procedure in DLL to be called (-)
"default"     DLL_DT       - Communication interval for dynamic library (s)
false         DLL_Ramp     - Whether a linear ramp should be used
9999.9        BPCutoff     - Cutoff frequency for low-pass filter on blade pitch from DLL (Hz)
0             Ptch_Cntrl   - Record 28: Use individual pitch control
---------------------- OUTPUT --------------------------------------------------
False         SumPrint     - Print summary data
END of input file
"""

ED_TEXT = """------- ELASTODYN INPUT FILE -------------------------------------------
synthetic
3             NumBl       - Number of blades (-)
2.5           BlPitch(1)  - Blade 1 initial pitch (degrees)
2.5           BlPitch(2)  - Blade 2 initial pitch (degrees)
2.5           BlPitch(3)  - Blade 3 initial pitch (degrees)
100           GBoxEff     - Gearbox efficiency (%)
97            GBRatio     - Gearbox ratio (-)
"""


def _synthetic(tmp_path, *, pc=5, vs=5, yc=0, dll="../libdiscon.dll", infile="ctrl/DISCON.IN", tman=9999.9,
               tman3=None, t_max=60.0):
    (tmp_path / "ed.dat").write_text(ED_TEXT)
    fst = tmp_path / "case.fst"
    fst.write_text("------- OpenFAST INPUT FILE -------\nsynthetic\n"
                   f"{t_max}   TMax   - Total run time (s)\n0.0125   DT   - step (s)\n"
                   '"ed.dat"   EDFile   - ElastoDyn file\n"sd.dat"   ServoFile   - ServoDyn file\n')
    sd = tmp_path / "sd.dat"
    sd.write_text(SD_TEMPLATE.format(PCMode=pc, VSContrl=vs, YCMode=yc, DLL=dll, INFILE=infile, TPitManS=tman,
                                     TPitManS3=tman if tman3 is None else tman3))
    f = ModuleFile.read(fst, "OpenFAST")
    ctx = FstContext(fst=f)
    ctx.t_max, ctx.dt = t_max, 0.0125
    return ctx, ModuleFile.read(sd, "ServoDyn")


def _rosco_infile(tmp_path):
    d = tmp_path / "ctrl"
    d.mkdir(exist_ok=True)
    p = d / "DISCON.IN"
    p.write_text("! Controller parameter input file for the synthetic wind turbine\n"
                 "!    - File written using ROSCO version 2.10.6 controller tuning logic\n\n"
                 "1   ! F_LPFType  - filter type\n2   ! VS_ControlMode - torque mode\n"
                 "0.17453  ! PC_MaxRat  - maximum pitch rate (rad/s)\n")
    return p


def test_missing_library_with_a_rosco_infile_is_replaced_by_the_installed_rosco(tmp_path):
    from openfloat.io.rosco_data import discon_library, rosco_available

    if not rosco_available():
        pytest.skip("the rosco package is not installed")
    _rosco_infile(tmp_path)
    ctx, sd = _synthetic(tmp_path)
    deck: dict = {}
    map_servodyn(ctx, sd, deck)
    d = deck["servo"]["discon"]
    assert d["library"] == str(discon_library())
    assert d["infile"] == str(tmp_path / "ctrl" / "DISCON.IN")          # relative to the ServoDyn file
    assert ctx.record.sources["servo.discon.library"].key == "DLL_FileName"
    (msg,) = ctx.record.substitutions
    assert "../libdiscon.dll" in msg and f"sd.dat:{sd.keys.line_of('DLL_FileName')}" in msg
    # ServoDyn has no actuator: the rate limit is ROSCO's PC_MaxRat (0.17453 rad/s = 10 deg/s)
    assert deck["servo"]["pitch_actuator"]["max_rate"] == pytest.approx(math.degrees(0.17453))
    assert deck["servo"]["initial_pitch"] == 2.5 and deck["servo"]["generator"]["gearbox_ratio"] == 97


def test_missing_library_without_a_rosco_infile_is_refused_naming_the_line(tmp_path):
    (tmp_path / "ctrl").mkdir()
    (tmp_path / "ctrl" / "DISCON.IN").write_text("some other controller's parameters\n1.0  gain\n")
    ctx, sd = _synthetic(tmp_path, dll="C:\\controllers\\mycontroller.dll")
    with pytest.raises(UnsupportedInput) as e:
        map_servodyn(ctx, sd, {})
    err = e.value
    assert err.key == "DLL_FileName" and err.line == sd.keys.line_of("DLL_FileName")
    assert err.value == "C:\\controllers\\mycontroller.dll" and "sd.dat" in str(err)
    assert "ROSCO" in str(err)


def test_missing_dll_infile_is_a_data_file_error(tmp_path):
    ctx, sd = _synthetic(tmp_path, infile="nowhere/DISCON.IN")
    with pytest.raises(DataFileError) as e:
        map_servodyn(ctx, sd, {})
    assert e.value.key == "DLL_InFile" and e.value.line == sd.keys.line_of("DLL_InFile")


def test_simple_variable_speed_maps_to_the_simple_model(tmp_path):
    from openfloat.modules.servo.config import build_servo_config

    ctx, sd = _synthetic(tmp_path, pc=0, vs=1)
    deck: dict = {}
    map_servodyn(ctx, sd, deck)
    s = deck["servo"]
    assert s["model"] == "simple" and s["simple"]["law"] == "variable_speed"
    for k, key in (("rated_speed", "VS_RtGnSp"), ("rated_torque", "VS_RtTq"), ("rgn2_k", "VS_Rgn2K"),
                   ("slip_percent", "VS_SlPc")):
        assert s["simple"][k] == sd.get(key)
        assert ctx.record.sources[f"servo.simple.{k}"].line == sd.keys.line_of(key)
    cfg = build_servo_config(_validated("servo", s), dt=0.0125)
    assert cfg.simple.rated_speed == pytest.approx(1161.963 * math.pi / 30)
    assert cfg.simple.rgn2_k == pytest.approx(0.0255764 * (30 / math.pi) ** 2)
    assert cfg.initial_pitch == pytest.approx(math.radians(2.5))           # held at ElastoDyn's BlPitch


def test_vscontrl_0_with_thevenin_generator_is_refused(tmp_path):
    ctx, sd = _synthetic(tmp_path, pc=0, vs=0)
    with pytest.raises(UnsupportedInput) as e:
        map_servodyn(ctx, sd, {})
    assert e.value.key == "GenModel" and e.value.value == 2


def test_dll_torque_with_pitch_off_and_yaw_control_are_refused(tmp_path):
    ctx, sd = _synthetic(tmp_path, pc=0, vs=5)
    with pytest.raises(UnsupportedInput) as e:
        map_servodyn(ctx, sd, {})
    assert e.value.key == "PCMode"
    ctx, sd = _synthetic(tmp_path, yc=3)
    with pytest.raises(UnsupportedInput) as e:
        map_servodyn(ctx, sd, {})
    assert e.value.key == "YCMode" and e.value.line == sd.keys.line_of("YCMode")


def test_pitch_manoeuvre_maps_to_a_shutdown_that_keeps_the_generator(tmp_path):
    _rosco_infile(tmp_path)
    ctx, sd = _synthetic(tmp_path, pc=0, vs=1, tman=30.0)
    deck: dict = {}
    map_servodyn(ctx, sd, deck)
    m = deck["servo"]["modes"]
    assert (m["shutdown_time"], m["shutdown_kind"], m["normal_pitch_rate"], m["feather_pitch"]) == \
        (30.0, "normal", 2.0, 90.0)
    assert m["normal_gen_off_delay"] >= ctx.t_max                     # generator stays on to the end
    ctx, sd = _synthetic(tmp_path, pc=0, vs=1, tman=30.0, tman3=40.0)
    with pytest.raises(UnsupportedInput) as e:
        map_servodyn(ctx, sd, {})
    assert e.value.key == "TPitManS(3)"


IW_TEMPLATE = """------- InflowWind v3.01.* INPUT FILE ------------------------------------
synthetic
---------------------------------------------------------------------------
False         Echo           - Echo input data (flag)
{WindType}    WindType       - switch for wind file type
{Prop}        PropagationDir - Direction of wind propagation (degrees)
0             VFlowAng       - Upflow angle (degrees)
False         VelInterpCubic - Use cubic interpolation
1             NWindVel       - Number of points to output the wind velocity
0             WindVxiList    - X (m)
0             WindVyiList    - Y (m)
90            WindVziList    - Z (m)
================== Parameters for Steady Wind Conditions [used only for WindType = 1] ===
11.4          HWindSpeed     - Horizontal windspeed (m/s)
90            RefHt          - Reference height for horizontal wind speed (m)
0.14          PLexp          - Power law exponent (-)
================== Parameters for Uniform wind file [used only for WindType = 2] ========
"Wind/gust.hh" Filename_Uni  - Filename of time series data for uniform wind field (-)
90            RefHt_Uni      - Reference height for horizontal wind speed (m)
125.88        RefLength      - Reference length for linear horizontal and vertical sheer (-)
================== Parameters for Binary TurbSim Full-Field files [used only for WindType = 3] ===
"Wind/missing.bts" FileName_BTS - Name of the Full field wind file to use (.bts)
====================== OUTPUT ==================================================
False         SumPrint     - Print summary data
"""


def _inflow(tmp_path, wind_type, prop=0.0):
    p = tmp_path / "ifw.dat"
    p.write_text(IW_TEMPLATE.format(WindType=wind_type, Prop=prop))
    fst = tmp_path / "case.fst"
    fst.write_text("------- OpenFAST INPUT FILE -------\nsynthetic\n60   TMax   - run time (s)\n")
    ctx = FstContext(fst=ModuleFile.read(fst, "OpenFAST"))
    return ctx, ModuleFile.read(p, "InflowWind")


def test_windtype_4_is_refused_naming_windtype_and_its_line(tmp_path):
    ctx, iw = _inflow(tmp_path, 4)
    with pytest.raises(UnsupportedInput) as e:
        map_inflowwind(ctx, iw, {})
    err = e.value
    assert err.key == "WindType" and err.value == 4 and err.line == iw.keys.line_of("WindType")
    assert "ifw.dat" in str(err) and "TurbSim" in str(err)
    assert isinstance(err, DeckError)


def test_uniform_wind_file_maps_to_uniform_file_relative_to_the_inflowwind_file(tmp_path):
    (tmp_path / "Wind").mkdir()
    (tmp_path / "Wind" / "gust.hh").write_text("! t V dir vz h a g gust\n0 10 0 0 0 0.2 0 0\n10 12 0 0 0 0.2 0 0\n")
    ctx, iw = _inflow(tmp_path, 2, prop=15.0)
    deck: dict = {}
    map_inflowwind(ctx, iw, deck)
    f = deck["inflow"]
    assert f["model"] == "uniform_file" and f["file"] == str(tmp_path / "Wind" / "gust.hh")
    assert (f["reference_height"], f["reference_length"], f["direction_deg"]) == (90.0, 125.88, 15.0)
    assert ctx.record.sources["inflow.reference_length"].line == iw.keys.line_of("RefLength")
    _validated("inflow", f)


def test_turbsim_file_missing_is_a_data_file_error(tmp_path):
    ctx, iw = _inflow(tmp_path, 3)
    with pytest.raises(DataFileError) as e:
        map_inflowwind(ctx, iw, {})
    assert e.value.key == "FileName_BTS" and e.value.line == iw.keys.line_of("FileName_BTS")


def test_imported_rosco_infile_finds_its_performance_file_from_any_working_folder(tmp_path, monkeypatch):
    """The DISCON.IN is passed unpatched (absolute accINFILE): ROSCO resolves its PerfFileName
    (Cp_Ct_Cq...) relative to the DISCON.IN's folder, not to the working folder of the run."""
    import numpy as np

    from openfloat.modules.servo.discon import DisconController, DisconInputs

    fst_path = _deck_path(*DECKS["nrel5mw"])
    _, _, _, deck = _import(fst_path)
    d = deck["servo"]["discon"]
    infile = Path(d["infile"])
    perf = next(line.split()[0].strip('"') for line in infile.read_text().splitlines() if "PerfFileName" in line)
    assert not Path(perf).is_absolute() and (infile.parent / perf).is_file()
    run_dir = tmp_path / "elsewhere"
    run_dir.mkdir()
    monkeypatch.chdir(run_dir)
    assert not (run_dir / perf).exists()
    c = DisconController(d["library"], infile, dt=0.0125, n_blades=3, outname=str(run_dir / "t.SrvD"))
    try:
        w = 1000.0 * math.pi / 30                       # HSS rad/s, region 2 of the NREL 5-MW
        for i in range(80):                             # 1 s
            y = c.step(i * 0.0125, DisconInputs(gen_speed=w, rotor_speed=w / 97.0, hub_wind=9.0,
                                                bl_pitch=np.zeros(3)))
        assert y.gen_torque > 0 and y.contactor == 1
    finally:
        c.close()


def _set(sd_path: Path, key: str, value: str) -> None:
    """Replace the value in front of ``key`` in a synthetic OpenFAST file (or append the line)."""
    import re

    text = sd_path.read_text()
    pat = re.compile(r"^\S+(\s+" + re.escape(key) + r"\s)", re.M)
    text, n = pat.subn(lambda m: value + m.group(1), text, count=1)
    if n == 0:
        text = text.replace("END of input file", f"{value}   {key}   - added\nEND of input file")
    sd_path.write_text(text)


@pytest.mark.parametrize("key,value", [("TPCOn", "5.0"), ("TimGenOn", "5.0"), ("NumNStC", "1"), ("AfCmode", "1"),
                                       ("TYawManS", "10.0"), ("HSSBrMode", "1"), ("DLL_Ramp", "True")])
def test_inputs_that_would_change_the_physics_are_refused_by_key_and_line(tmp_path, key, value):
    _rosco_infile(tmp_path)
    _, _ = _synthetic(tmp_path)
    _set(tmp_path / "sd.dat", key, value)
    if key == "HSSBrMode":
        _set(tmp_path / "sd.dat", "THSSBrDp", "10.0")       # timed brake within TMax, no manoeuvre
    if key == "DLL_Ramp":
        _set(tmp_path / "sd.dat", "DLL_DT", "0.05")         # ramp between DLL calls longer than DT
    f = ModuleFile.read(tmp_path / "case.fst", "OpenFAST")
    ctx = FstContext(fst=f)
    ctx.t_max, ctx.dt = 60.0, 0.0125
    sd = ModuleFile.read(tmp_path / "sd.dat", "ServoDyn")
    with pytest.raises(UnsupportedInput) as e:
        map_servodyn(ctx, sd, {})
    want = "THSSBrDp" if key == "HSSBrMode" else key
    assert e.value.key == want and e.value.line == sd.keys.line_of(want) and "sd.dat" in str(e.value)


def test_servodyn_dt_is_the_dll_interval_when_dll_dt_is_default(tmp_path):
    _rosco_infile(tmp_path)
    _, _ = _synthetic(tmp_path)
    _set(tmp_path / "sd.dat", "DT", "0.025")
    f = ModuleFile.read(tmp_path / "case.fst", "OpenFAST")
    ctx = FstContext(fst=f)
    ctx.t_max, ctx.dt = 60.0, 0.0125
    sd = ModuleFile.read(tmp_path / "sd.dat", "ServoDyn")
    deck: dict = {}
    map_servodyn(ctx, sd, deck)
    assert deck["servo"]["discon"]["dt"] == 0.025 and ctx.record.sources["servo.discon.dt"].key == "DT"
    _set(tmp_path / "sd.dat", "DLL_DT", "0.05")
    deck = {}
    map_servodyn(ctx, ModuleFile.read(tmp_path / "sd.dat", "ServoDyn"), deck)
    assert deck["servo"]["discon"]["dt"] == 0.05 and ctx.record.sources["servo.discon.dt"].key == "DLL_DT"
