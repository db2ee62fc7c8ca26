"""InflowWind main file -> the deck's ``inflow`` section.

===============================================  ==================================================
InflowWind                                       openfloat
===============================================  ==================================================
WindType 1 (steady): HWindSpeed, RefHt, PLExp    inflow model steady: speed, reference_height,
                                                 shear_exponent (power law)
WindType 2 (uniform file): Filename_Uni,         inflow model uniform_file: file, reference_height,
RefHt_Uni, RefLength                             reference_length
WindType 3 (TurbSim .bts): FileName_BTS          inflow model bts: file
PropagationDir, VFlowAng (WindType 1, 2)         direction_deg, upflow_deg (same sign conventions:
                                                 positive PropagationDir turns the wind towards -y)
WindVxiList/WindVyiList/WindVziList (1st point)  probe (the Wind1Vel* channels)
===============================================  ==================================================

File names are relative to the InflowWind file. Other wind types, and a direction or upflow angle
with a TurbSim field, are refused with :class:`UnsupportedInput`.
"""

from __future__ import annotations

from openfloat.core.errors import DataFileError

from .context import FstContext, ModuleFile

_INFO = {"Echo": "echo files are not written", "SumPrint": "no .sum file"}
_SUPPORTED = "1 (steady), 2 (uniform wind file) or 3 (TurbSim full-field .bts)"


def _file(iw: ModuleFile, key: str, what: str) -> str:
    p = iw.path_of(key)
    if p is None or not p.is_file():
        src = iw.src(key)
        raise DataFileError(f"{what} not found" + (f": {p}" if p is not None else ""), file=str(src.file),
                            key=key, line=src.line, value=iw.raw(key),
                            expected=f"an existing {what} (relative to {iw.dir})")
    return str(p)


def map_inflowwind(ctx: FstContext, iw: ModuleFile, deck: dict) -> None:
    """InflowWind inputs -> ``inflow`` keys of the deck dict."""
    rec = ctx.record
    for key, reason in _INFO.items():
        if iw.has(key):
            rec.drop(iw.src(key), iw.raw(key), reason, significant=False)
    wt = iw.get("WindType", int)
    prop = iw.get("PropagationDir") if iw.has("PropagationDir") else 0.0
    upflow = iw.get("VFlowAng") if iw.has("VFlowAng") else 0.0
    if wt == 1:
        rec.put(deck, "inflow.model", "steady", iw.src("WindType"))
        rec.put(deck, "inflow.speed", iw.get("HWindSpeed"), iw.src("HWindSpeed"))
        rec.put(deck, "inflow.reference_height", iw.get("RefHt"), iw.src("RefHt"))
        rec.put(deck, "inflow.shear_exponent", iw.get("PLExp"), iw.src("PLExp"))
    elif wt == 2:
        rec.put(deck, "inflow.model", "uniform_file", iw.src("WindType"))
        rec.put(deck, "inflow.file", _file(iw, "Filename_Uni", "uniform wind file"), iw.src("Filename_Uni"))
        rec.put(deck, "inflow.reference_height", iw.get("RefHt_Uni"), iw.src("RefHt_Uni"))
        rec.put(deck, "inflow.reference_length", iw.get("RefLength"), iw.src("RefLength"))
    elif wt == 3:
        rec.put(deck, "inflow.model", "bts", iw.src("WindType"))
        rec.put(deck, "inflow.file", _file(iw, "FileName_BTS", "TurbSim .bts file"), iw.src("FileName_BTS"))
        for key, v in (("PropagationDir", prop), ("VFlowAng", upflow)):
            if v != 0:
                raise iw.unsupported(key, v, "0 with a TurbSim field (WindType 3)",
                                     message="a rotated TurbSim field is not supported")
    else:
        raise iw.unsupported("WindType", wt, _SUPPORTED, message="wind type not supported")
    if wt in (1, 2):
        if iw.has("PropagationDir"):
            rec.put(deck, "inflow.direction_deg", prop, iw.src("PropagationDir"))
        if iw.has("VFlowAng"):
            rec.put(deck, "inflow.upflow_deg", upflow, iw.src("VFlowAng"))
    if wt in (2, 3) and iw.has("VelInterpCubic") and iw.raw("VelInterpCubic") is True:
        rec.drop(iw.src("VelInterpCubic"), True, "openfloat interpolates the wind linearly in time")
    _map_probe(ctx, iw, deck)
    if iw.has("SensorType") and iw.get("SensorType", int) != 0:
        rec.drop(iw.src("SensorType"), iw.raw("SensorType"), "no lidar simulation (no controller input is "
                 "derived from it)")


def _map_probe(ctx: FstContext, iw: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    n = iw.get("NWindVel", int) if iw.has("NWindVel") else 0
    if n <= 0:
        return
    coords = []
    for key in ("WindVxiList", "WindVyiList", "WindVziList"):
        vals = iw.get(key, list)
        if len(vals) < n or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in vals[:n]):
            src = iw.src(key)
            raise DataFileError("expected NWindVel numbers", file=str(src.file), key=key, line=src.line,
                                value=vals, expected=f"{n} coordinates (m)")
        coords.append([float(v) for v in vals[:n]])
    rec.put(deck, "inflow.probe", [coords[0][0], coords[1][0], coords[2][0]], iw.src("WindVxiList"))
    if n > 1:
        rec.drop(iw.src("NWindVel"), n, "only the first wind probe is written (Wind1VelX/Y/Z)")
