"""ServoDyn main file -> the deck's ``servo`` section and the yaw spring of ``structure``.

What maps to what (ServoDyn v1.05 to OpenFAST v5 layouts, read by key):

===========================================  =======================================================
ServoDyn                                     openfloat
===========================================  =======================================================
PCMode 5 + VSContrl 5 (Bladed DLL)           servo.model discon: DLL_FileName -> discon.library,
                                             DLL_InFile -> infile (relative to the ServoDyn file),
                                             DLL_ProcName -> proc_name, DLL_DT (or DT) -> dt,
                                             Ptch_Cntrl -> individual_pitch
PCMode 0 + VSContrl 1 (simple VS)            servo.model simple, law variable_speed: VS_RtGnSp,
                                             VS_RtTq, VS_Rgn2K, VS_SlPc (pitch held at BlPitch;
                                             ideal actuator: ServoDyn's command is the pitch)
PCMode 0 + VSContrl 0 + GenModel 1           servo.model simple, law induction: SIG_SySp, SIG_SlPc,
                                             SIG_RtTq, SIG_PORt (pitch held at BlPitch)
GenEff (%)                                   servo.generator.efficiency
HSSBrTqF, HSSBrDT                            servo.generator.brake_torque, servo.modes.brake_ramp_time
TimGenOf (GenTiStp True, < TMax)             servo.modes.grid_loss_time, reaction none (generator
                                             off for good, pitch control continues: ServoDyn DrvTrTrq)
TPitManS, PitManRat, BlPitchF (< TMax)       servo.modes shutdown (normal kind) at TPitManS with
                                             normal_pitch_rate = PitManRat, feather_pitch = BlPitchF,
                                             generator kept on, no brake (a ServoDyn override
                                             manoeuvre: linear ramp to BlPitchF, torque control on)
BPCutoff (DLL pitch low-pass)                servo.pitch_actuator order 1, tau = 1 / (2 pi BPCutoff)
YawSpr, YawDamp, YawNeut (YCMode 0)          structure.yaw_spring, yaw_damping, yaw_neutral
ElastoDyn GBRatio, GBoxEff, NumBl, BlPitch   servo.generator.gearbox_ratio, gearbox_efficiency,
                                             servo.n_blades, servo.initial_pitch
===========================================  =======================================================

A DLL_FileName that does not exist or does not load (decks carry placeholders such as
"DISCON_LIB_PATH" or a Windows .dll) is replaced by the installed ROSCO library only when DLL_InFile
is a ROSCO input file (its banner or ROSCO keys); the substitution is announced at run start. The
actuator's rate limit is then ROSCO's own PC_MaxRat (ServoDyn has no pitch actuator: the DLL's
command, low-pass filtered by BPCutoff, is the pitch). Everything else that would change the
physics (other control modes, timed brake, yaw control or manoeuvres, structural control, a
delayed start of the generator or of pitch control) is refused with :class:`UnsupportedInput`.
"""

from __future__ import annotations

import ctypes
import math
import re
from pathlib import Path
from typing import Any

from openfloat.core.errors import DataFileError

from .context import FstContext, ModuleFile
from .record import Source

_INFO = {   # read, no effect on the results
    "Echo": "echo files are not written",
    "SumPrint": "no .sum file", "OutFile": "channels go to the one .out", "TabDelim": "the .out is tab-delimited",
    "OutFmt": "openfloat's number format", "TStart": "output start is the .fst TStart",
}
# records sent to a Bladed DLL that openfloat does not send (ROSCO reads none of them)
_DLL_RECORDS = ("Ptch_SetPnt", "Ptch_Min", "Ptch_Max", "PtchRate_Min", "PtchRate_Max", "Gain_OM",
                "GenSpd_MinOM", "GenSpd_MaxOM", "GenSpd_Dem", "GenTrq_Dem", "GenPwr_Dem")
_ROSCO_BANNER = re.compile(r"controller parameter input file for the", re.I)
_ROSCO_KEYS = ("F_LPFType", "VS_ControlMode", "PC_ControlMode")


def _percent(v: float) -> float:
    """% -> fraction, without binary noise in the written YAML (94.4 -> 0.944)."""
    return float(f"{v / 100.0:.12g}")


def _flag(mf: ModuleFile, key: str, default: bool) -> bool:
    return mf.get(key, bool) if mf.has(key) else default


def _switch(mf: ModuleFile, key: str, default: int = 0) -> int:
    return mf.get(key, int) if mf.has(key) else default


def _in_run(ctx: FstContext, t: float | None) -> bool:
    """True when an event time falls inside the simulation (9999.9 = never)."""
    return t is not None and (ctx.t_max <= 0 or t < ctx.t_max)


# ---------------------------------------------------------------------------------------- ROSCO files
def rosco_key(path: Path, key: str) -> tuple[Any, int] | None:
    """(value, line) of ``key`` in a ROSCO DISCON.IN (``value ! key - description``), or None."""
    pat = re.compile(r"^\s*(\S+)\s*!\s*" + re.escape(key) + r"\b")
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError:
        return None
    for i, line in enumerate(lines, start=1):
        m = pat.match(line)
        if m:
            tok = m.group(1).strip('"')
            try:
                return float(tok), i
            except ValueError:
                return tok, i
    return None


def is_rosco_infile(path: Path) -> bool:
    """A ROSCO controller input file: its banner or the ROSCO keys F_LPFType / VS_ControlMode."""
    try:
        head = path.read_text(errors="replace")
    except OSError:
        return False
    if _ROSCO_BANNER.search("\n".join(head.splitlines()[:5])):
        return True
    return sum(rosco_key(path, k) is not None for k in _ROSCO_KEYS) >= 2


def _rosco_versions(infile: Path) -> str:
    """' (written for ROSCO x, installed y)' from the DISCON.IN banner and the installed package."""
    import importlib.metadata

    try:
        m = re.search(r"ROSCO version\s+([0-9][0-9.]*)", "\n".join(infile.read_text(errors="replace").splitlines()[:5]))
        installed = importlib.metadata.version("rosco")
    except (OSError, importlib.metadata.PackageNotFoundError):
        return ""
    if m is None:
        return f" (installed ROSCO {installed})"
    return f" (written for ROSCO {m.group(1).rstrip('.')}, installed ROSCO {installed})"


def library_loads(path: Path | None) -> bool:
    """The shared library exists and the dynamic loader accepts it on this platform."""
    if path is None or not path.is_file():
        return False
    try:
        ctypes.CDLL(str(path))
    except OSError:
        return False
    return True


# ---------------------------------------------------------------------------------------- mapper
def map_servodyn(ctx: FstContext, sd: ModuleFile, deck: dict) -> None:
    """ServoDyn inputs -> ``servo`` (and ``structure`` yaw spring) keys of the deck dict."""
    rec = ctx.record
    for key, reason in _INFO.items():
        if sd.has(key):
            rec.drop(sd.src(key), sd.raw(key), reason, significant=False)
    _refuse_unsupported_features(ctx, sd)
    _map_from_elastodyn(ctx, sd, deck)
    for k in (1, 2, 3):             # pitch spring/damper of some ServoDyn v1.05 decks
        for key in (f"PitNeut({k})", f"PitSpr({k})", f"PitDamp({k})"):
            if sd.has(key):
                rec.drop(sd.src(key), sd.raw(key), "no pitch degree of freedom (ElastoDyn blades have none "
                         "either): the blades follow the pitch actuator", significant=False)

    pc, vs = _switch(sd, "PCMode"), _switch(sd, "VSContrl")
    if pc == 5 or vs == 5:
        if pc != 5:
            raise sd.unsupported("PCMode", pc, "5 with VSContrl = 5 (both from the Bladed DLL), or 0 with "
                                 "VSContrl = 0/1", message="a DLL torque controller without its pitch control "
                                 "is not supported")
        if vs != 5:
            raise sd.unsupported("VSContrl", vs, "5 with PCMode = 5 (both from the Bladed DLL)",
                                 message="a DLL pitch controller with another torque controller is not supported")
        _map_dll(ctx, sd, deck)
    elif pc == 0 and vs in (0, 1):
        _map_simple(ctx, sd, deck, vs)
    elif pc != 0:
        raise sd.unsupported("PCMode", pc, "0 (none) or 5 (Bladed-style DLL)")
    else:
        raise sd.unsupported("VSContrl", vs, "0 (generator model), 1 (simple variable speed) or 5 (Bladed DLL)")

    if sd.has("GenEff"):
        rec.put(deck, "servo.generator.efficiency", _percent(sd.get("GenEff")), sd.src("GenEff"))
    _map_generator_switching(ctx, sd, deck)
    _map_brake(ctx, sd, deck, dll=pc == 5)
    _map_pitch_manoeuvre(ctx, sd, deck)
    _map_yaw(ctx, sd, deck)


def _map_from_elastodyn(ctx: FstContext, sd: ModuleFile, deck: dict) -> None:
    """Gearbox, blade count and initial pitch live in ElastoDyn; the servo needs them."""
    rec = ctx.record
    ed_path = ctx.fst.path_of("EDFile") if ctx.fst.has("EDFile") else None
    if ed_path is None or not ed_path.is_file():
        return
    ed = ModuleFile.read(ed_path, "ElastoDyn", named_by=ctx.fst.src("EDFile"))
    if ed.has("GBRatio"):
        rec.put(deck, "servo.generator.gearbox_ratio", ed.get("GBRatio"), ed.src("GBRatio"))
    if ed.has("GBoxEff"):
        rec.put(deck, "servo.generator.gearbox_efficiency", _percent(ed.get("GBoxEff")), ed.src("GBoxEff"))
    nb = ed.get("NumBl", int) if ed.has("NumBl") else 3
    if ed.has("NumBl"):
        rec.put(deck, "servo.n_blades", nb, ed.src("NumBl"))
    if ed.has("BlPitch(1)"):
        p1 = ed.get("BlPitch(1)")
        for k in range(2, nb + 1):
            key = f"BlPitch({k})"
            if ed.has(key) and abs(ed.get(key) - p1) > 1e-9:
                raise ed.unsupported(key, ed.get(key), f"the same initial pitch on every blade "
                                     f"(BlPitch(1) = {p1:g} deg)", message="blade-specific initial pitch")
        rec.put(deck, "servo.initial_pitch", p1, ed.src("BlPitch(1)"))


def _refuse_unsupported_features(ctx: FstContext, sd: ModuleFile) -> None:
    for key, supported in (("AfCmode", "0 (no airfoil control)"), ("CCmode", "0 (no cable control)"),
                           ("YCMode", "0 (no yaw control: yaw spring and damper about YawNeut)")):
        if _switch(sd, key) != 0:
            raise sd.unsupported(key, sd.raw(key), supported)
    for key in ("NumBStC", "NumNStC", "NumTStC", "NumSStC"):
        if sd.has(key) and _switch(sd, key) > 0:
            raise sd.unsupported(key, sd.raw(key), "0 (no structural control: tuned mass dampers are not "
                                 "available in openfloat)")
    for key in ("CompNTMD", "CompTTMD"):   # ServoDyn <= v1.04
        if sd.has(key) and sd.raw(key) is True:
            raise sd.unsupported(key, True, "False (no tuned mass damper)")
    if _in_run(ctx, sd.number("TYawManS")):
        raise sd.unsupported("TYawManS", sd.raw("TYawManS"), f"a time after TMax = {ctx.t_max:g} s (no yaw "
                             "manoeuvre: openfloat has no yaw control)", message="yaw manoeuvres are not supported")
    if _switch(sd, "PCMode") != 0:
        t_on = sd.number("TPCOn")
        if t_on is not None and t_on > 0:
            raise sd.unsupported("TPCOn", t_on, "0 (active pitch control from the start)",
                                 message="delayed start of the pitch controller is not supported")


def _map_simple(ctx: FstContext, sd: ModuleFile, deck: dict, vs: int) -> None:
    rec = ctx.record
    rec.put(deck, "servo.model", "simple", sd.src("VSContrl"))
    if vs == 1:
        rec.put(deck, "servo.simple.law", "variable_speed", sd.src("VSContrl"))
        for key, dk in (("VS_RtGnSp", "rated_speed"), ("VS_RtTq", "rated_torque"), ("VS_Rgn2K", "rgn2_k"),
                        ("VS_SlPc", "slip_percent")):
            rec.put(deck, f"servo.simple.{dk}", sd.get(key), sd.src(key))
    else:
        gm = _switch(sd, "GenModel", 1)
        if gm != 1:
            raise sd.unsupported("GenModel", gm, "1 (simple induction generator) with VSContrl = 0")
        rec.put(deck, "servo.simple.law", "induction", sd.src("GenModel"))
        for key, dk in (("SIG_SySp", "sync_speed"), ("SIG_SlPc", "slip_percent"), ("SIG_RtTq", "rated_torque"),
                        ("SIG_PORt", "pullout_ratio")):
            rec.put(deck, f"servo.simple.{dk}", sd.get(key), sd.src(key))
    # PCMode 0: ServoDyn's pitch command (held, or a manoeuvre's ramp) is ElastoDyn's pitch: no actuator
    rec.put(deck, "servo.pitch_actuator.order", 0, sd.src("PCMode"))
    dt = sd.number("DT")
    if dt is not None:
        rec.drop(sd.src("DT"), dt, "ServoDyn evaluates the simple torque law at every glue step; openfloat "
                 "samples it at the simulation dt", significant=False)
    rec.note(f"{sd.path.name}: PCMode = 0: the blade pitch is held at ElastoDyn's BlPitch")


def _map_dll(ctx: FstContext, sd: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    rec.put(deck, "servo.model", "discon", sd.src("PCMode"))
    infile = sd.path_of("DLL_InFile")
    if infile is None or not infile.is_file():
        src = sd.src("DLL_InFile")
        raise DataFileError("the DLL input file does not exist", file=str(src.file), key="DLL_InFile",
                            line=src.line, value=sd.raw("DLL_InFile"),
                            expected=f"an existing controller input file (relative to {sd.dir})")
    rosco = is_rosco_infile(infile)
    rec.put(deck, "servo.discon.infile", str(infile), sd.src("DLL_InFile"))

    lib = sd.path_of("DLL_FileName")
    raw_lib = sd.raw("DLL_FileName")
    if library_loads(lib):
        rec.put(deck, "servo.discon.library", str(lib), sd.src("DLL_FileName"))
    elif rosco:
        from openfloat.io.rosco_data import discon_library

        sub = discon_library()
        rec.put(deck, "servo.discon.library", str(sub), sd.src("DLL_FileName"))
        why = "does not exist" if lib is None or not lib.is_file() else "does not load on this platform"
        rec.substitute(f"{sd.src('DLL_FileName')} = {raw_lib!r} {why}: the ROSCO input file "
                       f"{infile.name}{_rosco_versions(infile)} is run with the installed ROSCO library {sub}")
    else:
        raise sd.unsupported("DLL_FileName", raw_lib,
                             "a Bladed-style controller library that exists and loads on this platform "
                             "(a missing library is replaced by the installed ROSCO only when DLL_InFile is "
                             "a ROSCO input file)",
                             message="the controller library does not exist or does not load")
    if sd.has("DLL_ProcName"):
        rec.put(deck, "servo.discon.proc_name", str(sd.raw("DLL_ProcName")), sd.src("DLL_ProcName"))
    dll_dt, dt = sd.number("DLL_DT"), sd.number("DT")
    if dll_dt is not None:
        rec.put(deck, "servo.discon.dt", dll_dt, sd.src("DLL_DT"))
    elif dt is not None:
        rec.put(deck, "servo.discon.dt", dt, sd.src("DT"))
    if sd.has("DLL_Ramp") and sd.raw("DLL_Ramp") is True:
        eff = dll_dt if dll_dt is not None else dt
        if eff is not None and eff > ctx.dt * (1 + 1e-9):
            raise sd.unsupported("DLL_Ramp", True, "False (the DLL's demands are held between its calls)",
                                 message="ramped DLL demands are not supported")
    if sd.has("EXavrSWAP"):        # OpenFAST >= v3: the extended avrSWAP (records 1001-1018)
        rec.put(deck, "servo.discon.extended_interface", _flag(sd, "EXavrSWAP", True), sd.src("EXavrSWAP"))
    if sd.has("Ptch_Cntrl"):
        rec.put(deck, "servo.discon.individual_pitch", _switch(sd, "Ptch_Cntrl") == 1, sd.src("Ptch_Cntrl"))
    fc = sd.number("BPCutoff")
    if fc is not None and fc > 0:
        rec.put(deck, "servo.pitch_actuator.order", 1, sd.src("BPCutoff"))
        rec.put(deck, "servo.pitch_actuator.time_constant", 1.0 / (2.0 * math.pi * fc), sd.src("BPCutoff"))
    if rosco:
        found = rosco_key(infile, "PC_MaxRat")
        if found is not None and isinstance(found[0], float) and found[0] > 0:
            rec.put(deck, "servo.pitch_actuator.max_rate", math.degrees(found[0]),
                    Source(infile, found[1], "PC_MaxRat"))
    if sd.has("NacYaw_North") and sd.number("NacYaw_North"):
        rec.drop(sd.src("NacYaw_North"), sd.raw("NacYaw_North"),
                 "record 37 is the nacelle yaw from the inertial x axis (no north offset)")
    for key in _DLL_RECORDS + ("DLL_NumTrq",):
        v = sd.number(key) if sd.has(key) else None
        if v:
            rec.drop(sd.src(key), v, "Bladed record not sent to the DLL (ROSCO reads its DISCON.IN instead)",
                     significant=not rosco)


def _map_generator_switching(ctx: FstContext, sd: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    if _flag(sd, "GenTiStr", True):
        t_on = sd.number("TimGenOn")
        if t_on is not None and t_on > 0:
            raise sd.unsupported("TimGenOn", t_on, "0 (generator on line from the start)",
                                 message="a timed generator start is not supported")
    else:
        spd = sd.number("SpdGenOn")
        if spd is not None and spd > 0:
            raise sd.unsupported("SpdGenOn", spd, "0, or GenTiStr = True with TimGenOn = 0 (generator on "
                                 "line from the start)", message="a speed-triggered generator start is not supported")
    if _flag(sd, "GenTiStp", True):
        t_off = sd.number("TimGenOf")
        if _in_run(ctx, t_off):
            rec.put(deck, "servo.modes.grid_loss_time", t_off, sd.src("TimGenOf"))
            rec.put(deck, "servo.modes.grid_loss_reaction", "none", sd.src("TimGenOf"))
    else:
        rec.drop(sd.src("GenTiStp"), False, "openfloat keeps the generator on line when its power becomes <= 0 "
                 "(ServoDyn would switch it off for good)")


def _map_brake(ctx: FstContext, sd: ModuleFile, deck: dict, *, dll: bool) -> None:
    rec = ctx.record
    if sd.has("HSSBrTqF"):
        rec.put(deck, "servo.generator.brake_torque", sd.get("HSSBrTqF"), sd.src("HSSBrTqF"))
    if sd.has("HSSBrDT"):
        dt_b = sd.get("HSSBrDT")
        if dt_b >= 0:
            rec.put(deck, "servo.modes.brake_ramp_time", dt_b, sd.src("HSSBrDT"))
    mode = _switch(sd, "HSSBrMode")
    if mode == 0 or (mode == 5 and dll):
        return                      # none, or the DLL's brake record (honoured by the discon model)
    if mode == 1:
        t_dp = sd.number("THSSBrDp")
        if not _in_run(ctx, t_dp):
            return
        t_man = sd.number("TPitManS(1)")
        if _in_run(ctx, t_man) and t_man <= t_dp:
            rec.put(deck, "servo.modes.normal_brake_delay", t_dp - t_man, sd.src("THSSBrDp"))
            return
        raise sd.unsupported("THSSBrDp", t_dp, "a time after TMax, or not before the pitch manoeuvre "
                             "TPitManS (the brake deploys as part of a shutdown)",
                             message="a timed HSS brake outside a shutdown is not supported")
    raise sd.unsupported("HSSBrMode", mode, "0 (none), 1 (simple, within a pitch-manoeuvre shutdown) or 5 "
                         "(from the Bladed DLL)")


def _map_pitch_manoeuvre(ctx: FstContext, sd: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    blades = [k for k in (1, 2, 3) if sd.has(f"TPitManS({k})")]
    nb = deck.get("servo", {}).get("n_blades", len(blades) or 3)
    blades = [k for k in blades if k <= nb]
    active = [k for k in blades if _in_run(ctx, sd.number(f"TPitManS({k})"))]
    if not active:
        return
    vals = {k: (sd.number(f"TPitManS({k})"), abs(sd.number(f"PitManRat({k})") or 0.0), sd.number(f"BlPitchF({k})"))
            for k in blades}
    ref = vals[active[0]]
    for k in blades:
        if vals[k] != ref:
            key = ("TPitManS", "PitManRat", "BlPitchF")[next(i for i in range(3) if vals[k][i] != ref[i])]
            raise sd.unsupported(f"{key}({k})", sd.raw(f"{key}({k})"),
                                 f"the same manoeuvre on every blade ({key}(1..{nb}) equal)",
                                 message="blade-specific pitch manoeuvres are not supported")
    t0, rate, final = ref
    if not rate > 0:
        raise sd.unsupported("PitManRat(1)", sd.raw("PitManRat(1)"), "a non-zero pitch rate (deg/s)")
    k = active[0]
    rec.put(deck, "servo.modes.shutdown_time", t0, sd.src(f"TPitManS({k})"))
    rec.put(deck, "servo.modes.shutdown_kind", "normal", sd.src(f"TPitManS({k})"))
    rec.put(deck, "servo.modes.normal_pitch_rate", rate, sd.src(f"PitManRat({k})"))
    if deck.get("servo", {}).get("model") == "simple":    # the ideal actuator must not limit the ramp
        rec.put(deck, "servo.pitch_actuator.max_rate", rate, sd.src(f"PitManRat({k})"))
    rec.put(deck, "servo.modes.feather_pitch", final, sd.src(f"BlPitchF({k})"))
    # the override manoeuvre leaves the generator on line: its disconnection is pushed past the end
    rec.put(deck, "servo.modes.normal_gen_off_delay", float(ctx.t_max) if ctx.t_max > 0 else 1e9,
            sd.src(f"TPitManS({k})"))
    rec.note(f"{sd.path.name}: pitch manoeuvre from t = {t0:g} s to {final:g} deg at {rate:g} deg/s "
             "(servo.modes shutdown with the generator kept on line)")


def _map_yaw(ctx: FstContext, sd: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    for key, dk in (("YawSpr", "yaw_spring"), ("YawDamp", "yaw_damping"), ("YawNeut", "yaw_neutral")):
        if sd.has(key):
            rec.put(deck, f"structure.{dk}", sd.get(key), sd.src(key))
