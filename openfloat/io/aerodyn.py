"""Readers for AeroDyn 15 input files: main file, blade file and airfoil (polar) files.

The readers work by *keyword* (``value  Name  - description``) and read tables *by column
name*, so they accept the v15.00 .. v4 variants of the files (extra columns, extra or missing
options) as long as the names are those of AeroDyn. Angles are converted to radians on
reading; everything returned is SI.

Why not ``openfast_io``: its AeroDyn blade reader is positional (fixed 7 or 16 columns) and its
polar reader needs the main file's ``InCol_*`` settings and a fixed order of the 33 UA lines;
we use it in the tests as an independent reader of the same files instead.

Public API
----------
- :func:`read_airfoil(path, *, columns=None) -> AirfoilFile`
- :func:`read_aerodyn_blade(path) -> AeroDynBlade`
- :func:`read_aerodyn(path, *, load_components=True) -> AeroDynInput`
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from openfloat.io.openfast_keyfile import openfast_path
from openfloat.core.errors import DataFileError

__all__ = [
    "UA_ANGLE_KEYS",
    "AirfoilTable",
    "AirfoilFile",
    "AeroDynBlade",
    "AeroDynTower",
    "AeroDynInput",
    "read_airfoil",
    "read_aerodyn_blade",
    "read_aerodyn",
]

#: UA coefficients given in degrees in the airfoil files (converted to rad on reading).
UA_ANGLE_KEYS = ("alpha0", "alpha1", "alpha2", "alphaUpper", "alphaLower", "UACutout",
                 "UACutout_delta", "UACutout_blend")
#: All UA coefficient names an AirfoilInfo table may carry (AeroDyn 15 / OpenFAST 3-4).
UA_KEYS = ("alpha0", "alpha1", "alpha2", "alphaUpper", "alphaLower", "eta_e", "C_nalpha",
           "C_lalpha", "T_f0", "T_V0", "T_p", "T_VL", "b1", "b2", "b5", "A1", "A2", "A5",
           "S1", "S2", "S3", "S4", "Cn1", "Cn2", "St_sh", "Cd0", "Cm0", "k0", "k1", "k2", "k3",
           "k1_hat", "x_cp_bar", "UACutout", "UACutout_delta", "UACutout_blend", "filtCutOff")

_NUM_RE = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eEdD][-+]?\d+)?$")


# --------------------------------------------------------------------------- helpers
def _is_number(tok: str) -> bool:
    return bool(_NUM_RE.match(tok))


def _to_float(tok: str, *, file: Path, line: int, key: str) -> float:
    try:
        return float(tok.replace("D", "E").replace("d", "e"))
    except ValueError:
        raise DataFileError("value is not a number", file=str(file), key=key, line=line,
                            value=tok, expected="a real number") from None


def _to_bool(tok: str, *, file: Path, line: int, key: str) -> bool:
    t = tok.strip("\"'").lower()
    if t in ("true", "t", ".true.", "1"):
        return True
    if t in ("false", "f", ".false.", "0"):
        return False
    raise DataFileError("value is not a flag", file=str(file), key=key, line=line, value=tok,
                        expected="True or False")


def _is_default(tok: str) -> bool:
    return tok.strip("\"'").lower() == "default"


def _split(line: str) -> list[str]:
    """Tokens of a line, commas as separators, quoted strings kept whole."""
    return [t for t in re.findall(r'"[^"]*"|\'[^\']*\'|[^\s,]+', line)]


def _read_lines(path: Path) -> list[str]:
    path = Path(path)
    if not path.is_file():
        raise DataFileError("file not found", file=str(path))
    try:
        return path.read_text(errors="replace").splitlines()
    except OSError as exc:  # pragma: no cover - OS dependent
        raise DataFileError(f"cannot read file: {exc}", file=str(path)) from None


# --------------------------------------------------------------------------- airfoils
@dataclass(frozen=True)
class AirfoilTable:
    """One polar table of an airfoil file.

    alpha [rad] strictly increasing, cl, cd, cm [-] (cm zeros when the file has no column),
    ``re`` Reynolds number [-] (the file gives millions), ``user_prop`` the UserProp/Ctrl
    value, ``ua`` the unsteady-aero coefficients as given (angles converted to rad; a value of
    ``None`` means ``default`` in the file); empty when InclUAdata is false.
    """

    alpha: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    re: float
    user_prop: float = 0.0
    ua: dict[str, float | None] = field(default_factory=dict)
    has_cm: bool = True


@dataclass(frozen=True)
class AirfoilFile:
    """An AirfoilInfo (AeroDyn 15) file: one or more :class:`AirfoilTable`."""

    path: Path
    tables: tuple[AirfoilTable, ...]
    rel_thickness: float | None = None
    non_dim_area: float = 1.0
    interp_ord: int | None = None  # None = "default" (AeroDyn: 1 for linear is what we use)
    options: dict[str, str] = field(default_factory=dict)

    @property
    def name(self) -> str:
        return self.path.stem


def _check_polar(alpha_deg: np.ndarray, cl, cd, cm, *, file: Path, line: int) -> None:
    for name, arr in (("Alpha", alpha_deg), ("Cl", cl), ("Cd", cd), ("Cm", cm)):
        if not np.all(np.isfinite(arr)):
            bad = int(np.flatnonzero(~np.isfinite(arr))[0])
            raise DataFileError("polar table contains NaN/inf", file=str(file), key=name,
                                line=line + bad, value=float(arr[bad]), expected="finite values")
    d = np.diff(alpha_deg)
    if np.any(d <= 0.0):
        bad = int(np.flatnonzero(d <= 0.0)[0])
        raise DataFileError("angle of attack not strictly increasing in polar table",
                            file=str(file), key="Alpha", line=line + bad + 1,
                            value=[float(alpha_deg[bad]), float(alpha_deg[bad + 1])],
                            expected="strictly increasing Alpha")
    if not (alpha_deg[0] <= 0.0 <= alpha_deg[-1]):
        raise DataFileError("polar table does not cover 0 deg angle of attack", file=str(file),
                            key="Alpha", line=line,
                            value=[float(alpha_deg[0]), float(alpha_deg[-1])],
                            expected="Alpha range containing 0 deg (normally -180..180)")


def read_airfoil(path: str | Path, *, columns: dict[str, int] | None = None) -> AirfoilFile:
    """Read an AeroDyn 15 airfoil file (AirfoilInfo v1.0x).

    ``columns`` maps 'alpha', 'cl', 'cd', 'cm' to 1-based columns of the polar table (the main
    file's InCol_*; default 1, 2, 3, 4, cm optional). Raises :class:`DataFileError` for
    non-monotonic alpha, missing 0 deg coverage, NaN, wrong row counts.
    """
    path = Path(path)
    lines = _read_lines(path)
    col = {"alpha": 1, "cl": 2, "cd": 3, "cm": 4}
    if columns:
        col.update(columns)
    opts: dict[str, str] = {}
    opt_line: dict[str, int] = {}
    tables: list[AirfoilTable] = []
    cur: dict[str, Any] = {}
    i = 0
    n = len(lines)
    while i < n:
        raw = lines[i]
        s = raw.strip()
        i += 1
        if not s or s.startswith("!") or s.startswith("#") or s.startswith("-") and not \
                _is_number(s.split()[0]):
            continue
        toks = _split(s)
        if len(toks) < 2:
            continue
        val, key = toks[0], toks[1]
        if key == "NumAlf":
            nalf = int(_to_float(val, file=path, line=i, key=key))
            rows = []
            first = None
            while len(rows) < nalf and i < n:
                t = lines[i].strip()
                i += 1
                if not t or t.startswith("!") or t.startswith("#"):
                    continue
                parts = _split(t)
                if not _is_number(parts[0]):
                    raise DataFileError(f"expected {nalf} polar rows after NumAlf, found "
                                        f"{len(rows)}", file=str(path), line=i, value=t[:60],
                                        expected="numeric rows Alpha Cl Cd [Cm]")
                if first is None:
                    first = i
                rows.append([_to_float(p, file=path, line=i, key="polar") for p in parts])
            if len(rows) < nalf:
                raise DataFileError(f"polar table ends after {len(rows)} of {nalf} rows",
                                    file=str(path), key="NumAlf", line=i)
            ncol = min(len(r) for r in rows)
            need = max(col["alpha"], col["cl"], col["cd"])
            if ncol < need:
                raise DataFileError("polar table has too few columns", file=str(path),
                                    line=first, value=ncol, expected=f">= {need} columns")
            arr = np.array([r[:ncol] for r in rows], dtype=float)
            a_deg = arr[:, col["alpha"] - 1]
            cl = arr[:, col["cl"] - 1]
            cd = arr[:, col["cd"] - 1]
            has_cm = bool(col.get("cm", 0)) and ncol >= col["cm"]
            cm = arr[:, col["cm"] - 1] if has_cm else np.zeros_like(cl)
            _check_polar(a_deg, cl, cd, cm, file=path, line=first or i)
            re_val = cur.get("Re")
            tables.append(AirfoilTable(
                alpha=np.deg2rad(a_deg), cl=cl.copy(), cd=cd.copy(), cm=cm.copy(),
                re=(re_val if re_val is not None else 1.0) * 1.0e6,
                user_prop=float(cur.get("UserProp", cur.get("Ctrl", 0.0)) or 0.0),
                ua=dict(cur.get("ua", {})), has_cm=has_cm))
            cur = {}
            continue
        if key in ("Re", "UserProp", "Ctrl"):
            cur[key] = None if _is_default(val) else _to_float(val, file=path, line=i, key=key)
        elif key == "InclUAdata":
            cur["incl_ua"] = _to_bool(val, file=path, line=i, key=key)
            cur["ua"] = {}
        elif key in UA_KEYS and "ua" in cur:
            if _is_default(val):
                cur["ua"][key] = None
            else:
                v = _to_float(val, file=path, line=i, key=key)
                cur["ua"][key] = math.radians(v) if key in UA_ANGLE_KEYS else v
        else:
            opts[key] = val.strip("\"'")
            opt_line[key] = i
    ntabs_s = opts.get("NumTabs")
    if not tables:
        raise DataFileError("no polar table (NumAlf) found", file=str(path),
                            expected="an AeroDyn 15 airfoil file")
    if ntabs_s is not None and not _is_default(ntabs_s):
        ntabs = int(_to_float(ntabs_s, file=path, line=opt_line["NumTabs"], key="NumTabs"))
        if ntabs != len(tables):
            raise DataFileError(f"NumTabs = {ntabs} but {len(tables)} tables found",
                                file=str(path), key="NumTabs", line=opt_line["NumTabs"])
    rel_t = opts.get("RelThickness")
    ida = opts.get("InterpOrd")
    nda = opts.get("NonDimArea")
    return AirfoilFile(
        path=path, tables=tuple(tables),
        rel_thickness=None if rel_t is None or _is_default(rel_t) else float(rel_t),
        non_dim_area=1.0 if nda is None or _is_default(nda) else float(nda),
        interp_ord=None if ida is None or _is_default(ida) else int(float(ida)),
        options=opts)


# --------------------------------------------------------------------------- blade
@dataclass(frozen=True)
class AeroDynBlade:
    """AeroDyn blade definition (per node, root to tip).

    span [m] along the blade from the root (BlSpn), crv_ac / swp_ac [m] prebend / sweep of the
    aerodynamic centre, crv_ang [rad], twist [rad] (positive towards feather), chord [m],
    af_id [-] 0-based index into the main file's airfoil list, extra: any other columns.
    """

    path: Path
    span: np.ndarray
    crv_ac: np.ndarray
    swp_ac: np.ndarray
    crv_ang: np.ndarray
    twist: np.ndarray
    chord: np.ndarray
    af_id: np.ndarray
    extra: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def n_nodes(self) -> int:
        return int(self.span.size)


_BLADE_REQUIRED = ("BlSpn", "BlTwist", "BlChord", "BlAFID")
_BLADE_OPTIONAL = ("BlCrvAC", "BlSwpAC", "BlCrvAng")


def read_aerodyn_blade(path: str | Path) -> AeroDynBlade:
    """Read an AeroDyn 15 blade file; the node table is read by column name."""
    path = Path(path)
    lines = _read_lines(path)
    nn = None
    hdr_line = None
    for k, raw in enumerate(lines):
        toks = _split(raw.strip())
        if len(toks) >= 2 and toks[1] == "NumBlNds":
            nn = int(_to_float(toks[0], file=path, line=k + 1, key="NumBlNds"))
            hdr_line = k + 1
            break
    if nn is None:
        raise DataFileError("NumBlNds not found", file=str(path), key="NumBlNds",
                            expected="an AeroDyn 15 blade file")
    if nn < 2:
        raise DataFileError("too few blade nodes", file=str(path), key="NumBlNds",
                            line=hdr_line, value=nn, expected=">= 2")
    # header with names: first non-comment line after NumBlNds
    k = hdr_line
    while k < len(lines) and not lines[k].strip():
        k += 1
    names = _split(lines[k].strip())
    if "BlSpn" not in names:
        raise DataFileError("blade table header with column names not found", file=str(path),
                            line=k + 1, value=lines[k].strip()[:80],
                            expected="a header line 'BlSpn BlCrvAC ... BlAFID'")
    missing = [c for c in _BLADE_REQUIRED if c not in names]
    if missing:
        raise DataFileError(f"blade table lacks column(s) {missing}", file=str(path), line=k + 1,
                            expected=f"columns {list(_BLADE_REQUIRED)}")
    k += 2  # skip units line
    rows = []
    first = k + 1
    while len(rows) < nn and k < len(lines):
        t = lines[k].strip()
        k += 1
        if not t or t.startswith("!"):
            continue
        parts = _split(t)
        if len(parts) < len(names) or not all(_is_number(p) for p in parts[:len(names)]):
            raise DataFileError(f"bad blade table row ({len(rows)} of {nn} read)",
                                file=str(path), line=k, value=t[:80],
                                expected=f"{len(names)} numbers")
        rows.append([_to_float(p, file=path, line=k, key="blade") for p in parts[:len(names)]])
    if len(rows) < nn:
        raise DataFileError(f"blade table has {len(rows)} rows, NumBlNds = {nn}", file=str(path),
                            key="NumBlNds", line=hdr_line)
    arr = np.array(rows, dtype=float)
    colv = {nm: arr[:, j] for j, nm in enumerate(names)}
    if not np.all(np.isfinite(arr)):
        raise DataFileError("blade table contains NaN/inf", file=str(path), line=first)
    span = colv["BlSpn"]
    if np.any(np.diff(span) <= 0):
        bad = int(np.flatnonzero(np.diff(span) <= 0)[0])
        raise DataFileError("BlSpn not strictly increasing", file=str(path), key="BlSpn",
                            line=first + bad + 1, value=[span[bad], span[bad + 1]])
    chord = colv["BlChord"]
    if np.any(chord <= 0):
        raise DataFileError("non-positive chord", file=str(path), key="BlChord",
                            value=float(chord.min()), expected="> 0")
    afid = colv["BlAFID"]
    if np.any(afid < 1) or np.any(afid != np.round(afid)):
        raise DataFileError("BlAFID must be integers >= 1", file=str(path), key="BlAFID",
                            value=afid.tolist())
    z = np.zeros(nn)
    return AeroDynBlade(
        path=path, span=span.copy(),
        crv_ac=colv.get("BlCrvAC", z).copy(), swp_ac=colv.get("BlSwpAC", z).copy(),
        crv_ang=np.deg2rad(colv.get("BlCrvAng", z)), twist=np.deg2rad(colv["BlTwist"]),
        chord=chord.copy(), af_id=afid.astype(np.int64) - 1,
        extra={nm: colv[nm].copy() for nm in names
               if nm not in _BLADE_REQUIRED + _BLADE_OPTIONAL})


# --------------------------------------------------------------------------- main file
@dataclass(frozen=True)
class AeroDynTower:
    """Tower aerodynamic table: elevation [m], diameter [m], drag coefficient [-]."""

    elev: np.ndarray
    diam: np.ndarray
    cd: np.ndarray
    ti: np.ndarray | None = None


@dataclass(frozen=True)
class AeroDynInput:
    """The parts of an AeroDyn 15 main file the rotor aerodynamics needs.

    ``options`` holds every scalar keyword as text (for anything not parsed here);
    typed fields are SI. ``airfoils`` / ``blades`` are loaded when ``load_components``.
    """

    path: Path
    air_density: float
    kin_visc: float
    wake_mod: int
    tip_loss: bool
    hub_loss: bool
    tan_ind: bool
    ai_drag: bool
    ti_drag: bool
    skew_mod: int
    ua_mod: int
    twr_potent: int
    twr_shadow: int
    twr_aero: bool
    af_tab_mod: int
    in_col: dict[str, int]
    af_paths: tuple[Path, ...]
    blade_paths: tuple[Path, ...]
    tower: AeroDynTower | None
    options: dict[str, str]
    airfoils: tuple[AirfoilFile, ...] = ()
    blades: tuple[AeroDynBlade, ...] = ()


def _skew_mod(opts: dict, geti) -> int:
    """Skew switch in the v4+ meaning (0 none, 1 skewed-wake correction). AeroDyn <= v3 wrote
    ``SkewMod`` {1 = uncoupled (no correction), 2 = Pitt/Peters, 3 = coupled}: 2 and 3 -> 1."""
    if "Skew_Mod" in opts:
        return geti("Skew_Mod", default=1)
    if "SkewMod" in opts:
        return 1 if geti("SkewMod", default=2) in (2, 3) else 0
    return 1


def _ua_mod(opts: dict, geti) -> int:
    """UA_Mod in the v4+ meaning (0 = steady airfoils). AeroDyn <= v3 switched UA with
    ``AFAeroMod`` (1 = steady, 2 = Beddoes-Leishman with ``UAMod``)."""
    if "AFAeroMod" in opts and geti("AFAeroMod", default=1) == 1:
        return 0
    return geti("UA_Mod", "UAMod", default=0)


def read_aerodyn(path: str | Path, *, load_components: bool = True) -> AeroDynInput:
    """Read an AeroDyn 15 main file (v15 .. OpenFAST 4 keyword names) and, with
    ``load_components``, its blade and airfoil files (paths relative to the main file)."""
    path = Path(path)
    lines = _read_lines(path)
    opts: dict[str, str] = {}
    where: dict[str, int] = {}
    af_names: list[str] = []
    bl_files: dict[int, str] = {}
    tower = None
    k = 0
    n = len(lines)
    while k < n:
        s = lines[k].strip()
        k += 1
        if not s or s.startswith("!") or s.startswith("=") or s.startswith("---"):
            continue
        toks = _split(s)
        if len(toks) >= 2 and toks[1] == "AFNames":
            na = int(float(opts.get("NumAFfiles", "0")))
            af_names.append(toks[0].strip("\"'"))
            while len(af_names) < na and k < n:
                t = lines[k].strip()
                k += 1
                if t and not t.startswith("!"):
                    af_names.append(_split(t)[0].strip("\"'"))
            continue
        m = [t for t in toks[1:3] if t.startswith("ADBlFile")]
        if m:
            idx = re.findall(r"\d+", m[0])
            bl_files[int(idx[0]) if idx else len(bl_files) + 1] = toks[0].strip("\"'")
            continue
        if toks[0] == "TwrElev":
            ntw = int(float(opts.get("NumTwrNds", "0")))
            names = toks
            k += 1  # units
            rows = []
            while len(rows) < ntw and k < n:
                t = lines[k].strip()
                k += 1
                if not t or t.startswith("!"):
                    continue
                rows.append([_to_float(p, file=path, line=k, key="tower")
                             for p in _split(t)[:len(names)]])
            if len(rows) < ntw:
                raise DataFileError(f"tower table has {len(rows)} rows, NumTwrNds = {ntw}",
                                    file=str(path), key="NumTwrNds", line=k)
            if ntw:
                arr = np.array(rows)
                cols = {nm: arr[:, j] for j, nm in enumerate(names) if j < arr.shape[1]}
                for need in ("TwrElev", "TwrDiam", "TwrCd"):
                    if need not in cols:
                        raise DataFileError(f"tower table lacks column {need}", file=str(path))
                if np.any(np.diff(cols["TwrElev"]) <= 0):
                    raise DataFileError("TwrElev not strictly increasing", file=str(path),
                                        key="TwrElev", value=cols["TwrElev"].tolist())
                tower = AeroDynTower(elev=cols["TwrElev"], diam=cols["TwrDiam"],
                                     cd=cols["TwrCd"], ti=cols.get("TwrTI"))
            continue
        if toks[0].startswith("END"):
            break
        if len(toks) >= 2 and not _is_number(toks[1]) and re.match(r"^[A-Za-z_]\w*$", toks[1]):
            opts[toks[1]] = toks[0].strip("\"'")
            where[toks[1]] = k

    def geti(*keys: str, default: int) -> int:
        for key in keys:
            if key in opts and not _is_default(opts[key]):
                try:
                    return int(float(opts[key]))
                except ValueError:
                    raise DataFileError("value is not an integer", file=str(path), key=key,
                                        line=where[key], value=opts[key]) from None
        return default

    def getf(key: str, default: float) -> float:
        if key in opts and not _is_default(opts[key]):
            return _to_float(opts[key], file=path, line=where[key], key=key)
        return default

    def getb(key: str, default: bool) -> bool:
        if key in opts and not _is_default(opts[key]):
            return _to_bool(opts[key], file=path, line=where[key], key=key)
        return default

    if "AirDens" not in opts:
        raise DataFileError("AirDens not found", file=str(path), key="AirDens",
                            expected="an AeroDyn 15 main input file")
    base = path.parent
    in_col = {"alpha": geti("InCol_Alfa", default=1), "cl": geti("InCol_Cl", default=2),
              "cd": geti("InCol_Cd", default=3), "cm": geti("InCol_Cm", default=4)}
    af_paths = tuple(openfast_path(a, base) for a in af_names)
    nb_paths = tuple(openfast_path(bl_files[j], base) for j in sorted(bl_files))
    nafs = geti("NumAFfiles", default=len(af_names))
    if nafs != len(af_names):
        raise DataFileError(f"NumAFfiles = {nafs} but {len(af_names)} names", file=str(path),
                            key="NumAFfiles")
    airfoils: tuple[AirfoilFile, ...] = ()
    blades: tuple[AeroDynBlade, ...] = ()
    if load_components:
        airfoils = tuple(read_airfoil(p, columns=in_col) for p in af_paths)
        cache: dict[Path, AeroDynBlade] = {}
        bl = []
        for p in nb_paths:
            if p not in cache:
                cache[p] = read_aerodyn_blade(p)
            b = cache[p]
            if b.af_id.max() >= len(airfoils):
                raise DataFileError(f"BlAFID {int(b.af_id.max()) + 1} exceeds NumAFfiles = "
                                    f"{len(airfoils)}", file=str(p), key="BlAFID")
            bl.append(b)
        blades = tuple(bl)
    return AeroDynInput(
        path=path, air_density=getf("AirDens", 1.225), kin_visc=getf("KinVisc", 1.464e-5),
        wake_mod=geti("Wake_Mod", "WakeMod", default=1), tip_loss=getb("TipLoss", True),
        hub_loss=getb("HubLoss", True), tan_ind=getb("TanInd", True),
        ai_drag=getb("AIDrag", True), ti_drag=getb("TIDrag", True),
        skew_mod=_skew_mod(opts, geti), ua_mod=_ua_mod(opts, geti),
        twr_potent=geti("TwrPotent", default=0), twr_shadow=geti("TwrShadow", default=0),
        twr_aero=getb("TwrAero", False), af_tab_mod=geti("AFTabMod", default=1),
        in_col=in_col, af_paths=af_paths, blade_paths=nb_paths, tower=tower, options=opts,
        airfoils=airfoils, blades=blades)
