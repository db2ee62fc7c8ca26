"""MAP++ (CompMooring 1) and MoorDyn (CompMooring 3) input files -> the deck's ``mooring`` section.

The mooring file stays the data source: ``mooring.file`` (absolute) with its ``format`` is read at
run time by :func:`openfloat.io.map_input.read_map_input` / :func:`openfloat.io.moordyn_input.
read_moordyn_input`, which the mapper also runs once so that a bad file fails at import, with its
line. The mapper writes the model (MAP++ -> ``quasi_static``, MoorDyn -> ``lumped_mass``) and the
run options the file carries (MoorDyn dtM -> ``dt``, tScheme -> ``scheme``, kBot/cBot ->
``kbot``/``cbot``, TmaxIC -> ``initial_settle``, node-position outputs -> ``node_outputs``), and
accounts for every other input: a recorded drop with the reason, or :class:`UnsupportedInput` where
running without it would change the physics (MoorDyn bodies, rods, wave and current kinematics,
seabed friction, visco-elastic or non-linear line properties, a water depth other than the .fst's;
MAP++'s lumped-mass option, ``omit_contact``, ``linear_spring``). MAP++ inputs that MAP++ itself
reads but ignores (``damage_time``, ``ref_position``, ``wave_kinematics``) are drops saying so.

Channels (:data:`MOORING_CHANNEL_ALIASES`, :func:`openfloat_channel`): MAP++ writes what the line
flags ask for as ``T[i]`` (TENSION_FAIR), ``T_a[i]`` (TENSION_ANCH), ``H[i]``, ``V[i]``, ...
(MAP++ mapinit.c, set_output_list); MoorDyn writes its OUTPUTS list upper-cased: ``FAIRTEN<i>``,
``ANCHTEN<i>``, ``L<i>N<j>PX``, ``CON<n>FX``, ... (MoorDyn_IO.f90, MDIO_ProcessOutList).
openfloat's are ``FAIRTEN<i>``, ``ANCHTEN<i>`` [N] and ``L<i>N<j>px/py/pz`` [m] (node 0 = end A).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

from openfloat.core.errors import DeckError
from openfloat.io.moordyn_input import _section_of, parse_table, split_sections

from .context import FstContext
from .record import ImportRecord, Source, UnsupportedInput

# ----------------------------------------------------------------------------------------- channels
MAX_ALIAS_LINES = 100    # lines covered by the explicit alias table (openfloat_channel has no limit)


def _alias_table() -> dict[str, dict[str, str]]:
    mp, md = {}, {}
    for i in range(1, MAX_ALIAS_LINES + 1):
        mp[f"T[{i}]"] = f"FAIRTEN{i}"        # MAP++ TENSION_FAIR: |(H, V)| at the fairlead [N]
        mp[f"T_a[{i}]"] = f"ANCHTEN{i}"      # MAP++ TENSION_ANCH: |(H_a, V_a)| at the anchor [N]
        md[f"FairTen{i}"] = f"FAIRTEN{i}"    # MoorDyn: tension at node N (end B) of line i [N]
        md[f"AnchTen{i}"] = f"ANCHTEN{i}"    # MoorDyn: tension at node 0 (end A) of line i [N]
    return {"MAP": mp, "MoorDyn": md}


#: OpenFAST mooring channel name -> openfloat channel name, per OpenFAST module (names are
#: case-insensitive). MoorDyn node positions ``L<i>N<j>PX`` are openfloat's ``L<i>N<j>px`` for any
#: i, j: use :func:`openfloat_channel` for those and for line numbers above MAX_ALIAS_LINES.
MOORING_CHANNEL_ALIASES: dict[str, dict[str, str]] = _alias_table()

_MAP_CH = re.compile(r"^(t|t_a)\[(\d+)\]$", re.IGNORECASE)
_MD_TEN = re.compile(r"^(fairten|anchten)(\d+)$", re.IGNORECASE)
_MD_NODE = re.compile(r"^l(\d+)n(\d+)p([xyz])$", re.IGNORECASE)


def openfloat_channel(name: str) -> str | None:
    """openfloat channel of a MAP++ or MoorDyn output ``name`` (case-insensitive), None if openfloat
    has no such channel (MAP++ H[i], V[i], Fx[i]...; MoorDyn CON<n>FX, L<i>N<j>T, body channels...)."""
    s = name.strip()
    m = _MAP_CH.match(s)
    if m:
        return ("FAIRTEN" if m.group(1).lower() == "t" else "ANCHTEN") + str(int(m.group(2)))
    m = _MD_TEN.match(s)
    if m:
        return m.group(1).upper() + str(int(m.group(2)))
    m = _MD_NODE.match(s)
    if m:
        return f"L{int(m.group(1))}N{int(m.group(2))}p{m.group(3).lower()}"
    return None


# MAP++ line flags that request an output, in the order MAP++ writes them, with the output's name
_MAP_OUTPUT_FLAGS = {
    "gx_a_pos": "anchor x", "gy_a_pos": "anchor y", "gz_a_pos": "anchor z",
    "gx_pos": "fairlead x", "gy_pos": "fairlead y", "gz_pos": "fairlead z",
    "h_fair": "H", "v_fair": "V", "h_anch": "H_a", "v_anch": "V_a",
    "gx_force": "Fx", "gy_force": "Fy", "gz_force": "Fz",
    "tension_fair": "T", "tension_anch": "T_a", "lay_length": "Lb",
    "x_excursion": "l", "z_excursion": "h", "azimuth": "psi", "altitude": "alpha",
    "altitude_anch": "alpha_a", "altitude_a": "alpha_a", "line_tension": "line tension",
}


def requested_mooring_channels(path, kind: str) -> list[tuple[str, str, Source]]:
    """The outputs a MAP++ (kind "map") or MoorDyn ("moordyn") file requests that openfloat writes:
    [(OpenFAST name, openfloat name, Source)], in the file's order (MAP++: per line after the repeat,
    its flags; MoorDyn: the OUTPUTS list). The OutList mapping (outlist.py) reads the requests itself
    and records those openfloat has no channel for; :func:`map_mooring` does not repeat them."""
    path = Path(path)
    out = []
    if kind == "map":
        sec = split_sections(path)
        n_base, repeats = _map_repeat_count(sec)
        header, _, rows = parse_table(sec.get("lines", []), file=str(path), section="LINE PROPERTIES")
        c_f = _index(header, "Flags")
        for k in range(repeats + 1):
            for j, (lineno, t) in enumerate(rows):
                lid = j + 1 + k * n_base
                for flag, _ in _map_flags(t[c_f:] if c_f is not None else []):
                    if flag in ("tension_fair", "tension_anch"):
                        name = f"{_MAP_OUTPUT_FLAGS[flag]}[{lid}]"
                        out.append((name, openfloat_channel(name), Source(path, lineno, flag.upper())))
        return out
    for lineno, tok in _moordyn_output_tokens(split_sections(path)):
        ours = openfloat_channel(tok)
        if ours is not None:
            out.append((tok.upper(), ours, Source(path, lineno, "OUTPUTS")))
    return out


# ----------------------------------------------------------------------------------------- mapper
def map_mooring(ctx: FstContext, path: Path, kind: str, deck: dict, named_by: Source) -> None:
    """Fill ``deck["mooring"]`` from the MAP++ (``kind="map"``, CompMooring 1) or MoorDyn
    (``kind="moordyn"``, CompMooring 3) file ``path`` named by ``named_by`` (the .fst's MooringFile)."""
    path = Path(path).resolve()
    if not path.is_file():
        raise DeckError(f"mooring file not found: {path}", file=str(named_by.file), key=named_by.key,
                        line=named_by.line, value=str(path), expected="an existing MAP++ or MoorDyn input file")
    switch = ctx.fst.src("CompMooring") if ctx.fst.has("CompMooring") else named_by
    rec = ctx.record
    if kind == "map":
        rec.put(deck, "mooring.model", "quasi_static", switch)
        rec.put(deck, "mooring.file", str(path), named_by)
        rec.put(deck, "mooring.format", "map", switch)
        _map_map(ctx, path, deck)
    elif kind == "moordyn":
        rec.put(deck, "mooring.model", "lumped_mass", switch)
        rec.put(deck, "mooring.file", str(path), named_by)
        rec.put(deck, "mooring.format", "moordyn", switch)
        _map_moordyn(ctx, path, deck)
    else:
        raise ValueError(f"unknown mooring file kind {kind!r} (map or moordyn)")


def _index(header, *names):
    low = [h.lower() for h in header]
    for n in names:
        if n.lower() in low:
            return low.index(n.lower())
    return None


def _number(tok):
    try:
        return float(tok)
    except (TypeError, ValueError):
        return None


def _check_depth(ctx: FstContext, path: Path) -> float:
    depth = ctx.water_depth
    if not (isinstance(depth, (int, float)) and math.isfinite(depth) and depth > 0):
        raise DeckError("the mooring needs the water depth (WtrDpth of the .fst or HydroDyn)", file=str(path),
                        key="WtrDpth", value=depth, expected="a water depth > 0 m")
    return float(depth)


def _unknown_columns(path, header, units_known, rows, section, what):
    """UnsupportedInput for a non-zero value in a table column openfloat does not read."""
    clean = [h for h in header if not h.startswith("(")]          # "Cl (optional)": drop the note
    known = {k.lower() for k in units_known}
    for j, h in enumerate(clean):
        if h.lower() in known:
            continue
        for lineno, t in rows:
            if j < len(t) and t[j] not in ("-", "0") and _number(t[j]) != 0.0:
                raise UnsupportedInput(Source(path, lineno, f"{section} {h}"), t[j],
                                       f"the {what} columns openfloat models ({', '.join(sorted(units_known))}); "
                                       f"'{h}' must be 0 or absent", message=f"column '{h}' is not supported")


# ------------------------------------------------------------------------------------------- MAP++
# columns the readers know (by header name; moordyn_input._col aliases), per table
_TYPE_COLS = ("Name", "LineType", "TypeName", "ID", "Diam", "D", "MassDen", "MassDenInAir", "Mass/m",
              "MassDensity", "Mass", "EA", "BA/-zeta", "BA", "CIntDamp", "EI", "Cd", "Cdn", "Ca", "Can", "CdAx",
              "Cdt", "CaAx", "Cat", "CB")
_POINT_COLS = ("ID", "Node", "Point", "Connection", "Attachment", "Type", "X", "Y", "Z", "M", "Mass", "V",
               "Volume", "B", "FX", "FY", "FZ", "CdA", "CA", "Ca")
_LINE_COLS = ("ID", "Line", "LineType", "Type", "AttachA", "NodeAnch", "EndA", "AttachB", "NodeFair", "EndB",
              "UnstrLen", "Length", "NumSegs", "NSegs", "Outputs", "Flags", "LineOutputs", "Flags/Outputs")
_MAP_SOLVER = ("inner_ftol", "inner_gtol", "inner_xtol", "inner_max_its", "outer_tol", "outer_max_its",
               "outer_epsilon", "outer_bd", "outer_cd", "outer_fd", "pg_cooked", "krylov_accelerator", "powell")
_MAP_LM = ("integration_dt", "kb_default", "cb_default")


def _map_repeat_count(sec) -> tuple[int, int]:
    rows = [t for _, t in sec.get("lines", []) if t and t[0].lstrip("+-").isdigit()]
    n = 0
    for _, t in sec.get("options", []):
        if t and t[0].lower() == "repeat":
            n = len(t) - 1
    return len(rows), n


def _map_flags(tokens):
    """[(flag, argument or None)] of a MAP++ line's flags (seg_size, damage_time, diagnostic take one)."""
    out, i = [], 0
    toks = [t for t in tokens if t]
    while i < len(toks):
        f = toks[i].lower()
        arg = None
        if f in ("seg_size", "damage_time", "diagnostic") and i + 1 < len(toks):
            arg = toks[i + 1]
            i += 1
        out.append((f, arg))
        i += 1
    return out


def _map_map(ctx: FstContext, path: Path, deck: dict) -> None:
    from openfloat.io.map_input import read_map_input

    rec = ctx.record
    depth = _check_depth(ctx, path)
    sec = split_sections(path)
    file = str(path)
    # line dictionary: the hydrodynamic columns only serve MAP++'s lumped-mass option
    header, _, rows = parse_table(sec.get("line_types", []), file=file, section="LINE DICTIONARY")
    _unknown_columns(path, header, _TYPE_COLS, rows, "LINE DICTIONARY", "MAP++ line-dictionary")
    for lineno, t in rows:
        vals = {h: t[j] for j, h in enumerate(header) if h.lower() in ("cintdamp", "ca", "cdn", "cdt") and j < len(t)}
        if any(_number(v) not in (0.0, None) for v in vals.values()):
            rec.drop(Source(path, lineno, f"LINE DICTIONARY {t[0]} {' '.join(vals)}"), vals,
                     "used only by MAP++'s lumped-mass option (lm_model); the quasi-static solution (MAP++'s "
                     "default, and openfloat's quasi_static model) has no line dynamics", significant=False)
    header, _, rows = parse_table(sec.get("points", []), file=file, section="NODE PROPERTIES")
    _unknown_columns(path, header, _POINT_COLS, rows, "NODE PROPERTIES", "MAP++ node")
    # options
    opts = []
    for lineno, t in sec.get("options", []):
        word = t[0].lower()
        if word in ("option", "(-)"):
            continue
        opts.append((lineno, word, t))
    for lineno, word, t in opts:
        src = Source(path, lineno, t[0])
        if word == "repeat":
            continue                       # applied by the reader (clockwise, as MAP++)
        if word == "help":
            rec.drop(src, True, "MAP++ prints its input-file help; nothing to run", significant=False)
        elif word in _MAP_SOLVER:
            rec.drop(src, " ".join(t[1:]), "MAP++ solver setting; openfloat's quasi-static Newton solver "
                                           "uses its own tolerances (force 1e-9 of the line weights)",
                     significant=False)
        elif word in _MAP_LM:
            rec.drop(src, " ".join(t[1:]), "used only by MAP++'s lumped-mass option (lm_model)", significant=False)
        elif word == "lm_model":
            raise UnsupportedInput(src, word, "MAP++'s quasi-static solution; for dynamic lines use MoorDyn "
                                   "(CompMooring = 3)", message="MAP++'s lumped-mass option is not supported")
        elif word == "wave_kinematics":
            rec.drop(src, word, "MAP++ refuses it with a warning and runs without wave kinematics (mapinit.c "
                                "check_wave_kinematics_flag), as openfloat does", significant=False)
        elif word == "ref_position":
            rec.drop(src, " ".join(t[1:]), "MAP++ reads it but does not use it (the reference-origin offset is "
                                           "commented out in mapapi.c and lineroutines.c)", significant=False)
        else:
            rec.drop(src, " ".join(t), "not a MAP++ option openfloat knows (MAP++ warns and ignores it)")
    # line flags: outputs, failures, and the flags that change the line model
    n_base, n_rep = _map_repeat_count(sec)
    header, _, rows = parse_table(sec.get("lines", []), file=file, section="LINE PROPERTIES")
    _unknown_columns(path, header, _LINE_COLS, rows, "LINE PROPERTIES", "MAP++ line")
    c_f = _index(header, "Flags")
    for lineno, t in rows:
        for flag, arg in (_map_flags(t[c_f:]) if c_f is not None else []):
            src = Source(path, lineno, flag.upper())
            if flag in _MAP_OUTPUT_FLAGS:
                continue                   # output requests: accounted for by the OutList mapping (outlist.py)
            if flag == "damage_time":
                rec.drop(src, arg, "MAP++ reads damage_time but never acts on it (no line failure in its "
                                   "solution); for a line failure in openfloat add mooring.failures")
            elif flag in ("seg_size", "diagnostic"):
                rec.drop(src, arg, "MAP++ line-profile drawing / solver diagnostics (openfloat: "
                                   "mooring.node_output_count)" if flag == "seg_size" else
                         "MAP++ solver diagnostics", significant=False)
            elif flag == "omit_contact":
                raise UnsupportedInput(src, flag, "lines with seabed contact where they reach the seabed",
                                       message="MAP++ omit_contact is not supported")
            elif flag == "linear_spring":
                raise UnsupportedInput(src, flag, "elastic catenary lines (weight and seabed contact)",
                                       message="MAP++ linear_spring is not supported")
            else:
                rec.drop(src, flag, "not a MAP++ line flag openfloat knows (MAP++ warns and ignores it)")
    # the reader run once: a bad file fails here with its line
    spec = read_map_input(path, depth=depth, rho=ctx.water_density, g=ctx.gravity)
    if n_rep:
        rec.note(f"{path.name}: {len(spec.lines)} lines = {n_base} x (1 + {n_rep} repeats), turned clockwise "
                 "seen from above as MAP++ does")


# ----------------------------------------------------------------------------------------- MoorDyn
# line output-file letters (MoorDyn.f90, OutFlagList of a line: one file per line with these quantities)
_MD_LINE_OUT = {"v": "node velocities", "U": "water velocities", "D": "drag forces", "b": "seabed contact forces",
                "V": "VIV forces", "W": "node weights/buoyancy", "K": "curvatures", "t": "segment tensions",
                "c": "segment internal damping forces", "s": "segment strains", "d": "segment strain rates",
                "l": "segment stretched lengths"}
_MD_INFO = {"echo": "echo files are not written", "writelog": "no MoorDyn log file",
            "writeunits": "the .out always has a units line", "outswitch": "MoorDyn's own output file is not "
            "written (openfloat's mooring channels go to the main .out)",
            "disableoutput": "MoorDyn's own output file is not written",
            "disableouttime": "MoorDyn's own output file is not written",
            "dtout": "the mooring channels are written at the simulation's output steps",
            "dtic": "openfloat relaxes the lines for the whole initial_settle time (no convergence test)",
            "threshic": "openfloat relaxes the lines for the whole initial_settle time (no convergence test)",
            "inertialf": "openfloat always couples the inertia of the fairlead end nodes to the platform "
                         "through an acceleration Jacobian", "inertialf_rampt": "see inertialF"}


_MD_NO_EFFECT = ("echo", "writelog", "writeunits", "outswitch", "disableoutput", "disableouttime", "dtout")


def _moordyn_output_tokens(sec) -> list[tuple[int, str]]:
    return [(lineno, tok) for lineno, t in sec.get("outputs", []) for tok in t if tok.upper() != "END"]


def _is_row(tok: str) -> bool:
    return tok.lstrip("+-").replace(".", "", 1).isdigit()


def _check_sections(path: Path) -> None:
    """UnsupportedInput for a data row in a section openfloat does not model: MoorDyn BODIES, RODS
    (rod types alone are inert), or any section the readers do not know (EXTERNAL LOADS, CONTROL, ...),
    which MoorDyn may act on but openfloat's readers would skip."""
    readable = ("line_types", "points", "lines", "options", "failure", "outputs")
    current, first = None, True
    for lineno, raw in enumerate(path.read_text(errors="replace").splitlines(), start=1):
        s = raw.strip()
        if s.startswith("---") or s.startswith("==="):
            title = s.strip("-= \t")
            known = _section_of(s)
            if known is None and (first or "NEED THIS LINE" in title.upper()):
                current = None            # the banner, or MoorDyn's closing line
            else:
                current = known or title
            first = False
            continue
        toks = s.split()
        if current is None or current in readable or current == "rods_types" or not toks \
                or not _is_row(toks[0]):
            continue                      # known sections, headers, units rows, END
        if current in ("bodies", "rods"):
            name = current.upper()
            raise UnsupportedInput(Source(path, lineno, name), s,
                                   "lines between fixed, free and coupled (Vessel/Coupled) points; MoorDyn "
                                   f"{name} are not modelled (multi-body moorings are another issue)",
                                   message=f"MoorDyn {name} are not supported")
        raise UnsupportedInput(Source(path, lineno, current), s,
                               "MoorDyn sections LINE TYPES, POINTS, LINES, OPTIONS, FAILURE, OUTPUTS",
                               message=f"MoorDyn section '{current}' is not supported")


def _map_moordyn(ctx: FstContext, path: Path, deck: dict) -> None:
    from openfloat.io.moordyn_input import read_moordyn_input

    rec = ctx.record
    depth = _check_depth(ctx, path)
    file = str(path)
    _check_sections(path)
    sec = split_sections(path)
    # line types: visco-elastic / non-linear entries and columns openfloat does not model
    header, _, rows = parse_table(sec.get("line_types", []), file=file, section="LINE TYPES")
    clean = [h for h in header if not h.startswith("(")]
    _unknown_columns(path, header, _TYPE_COLS + ("Cl", "dF", "cF"), rows, "LINE TYPES", "MoorDyn line-type")
    for lineno, t in rows:
        for col in ("EA", "BA/-zeta", "BA", "EI"):
            j = _index(clean, col)
            if j is None or j >= len(t):
                continue
            if "|" in t[j] or _number(t[j]) is None:
                raise UnsupportedInput(Source(path, lineno, f"LINE TYPES {t[0]} {clean[j]}"), t[j],
                                       f"a constant {clean[j]} (a number)", message="visco-elastic or non-linear "
                                       "(table) line properties are not supported")
        j = _index(clean, "Cl")
        if j is not None and j < len(t) and _number(t[j]) not in (0.0, None):
            raise UnsupportedInput(Source(path, lineno, f"LINE TYPES {t[0]} Cl"), t[j], "Cl = 0 or absent",
                                   message="vortex-induced vibration (Cl) is not supported")
    # points: attachments to bodies or to other turbines
    header, _, rows = parse_table(sec.get("points", []), file=file, section="POINTS")
    _unknown_columns(path, header, _POINT_COLS, rows, "POINTS", "MoorDyn point")
    c_at = _index(header, "Attachment", "Type")
    for lineno, t in rows:
        word = t[c_at] if c_at is not None and c_at < len(t) else ""
        m = re.fullmatch(r"(body|turbine|t)(\d+)(pinned)?", word.lower())
        if m and (m.group(1) == "body" or int(m.group(2)) != 1):
            raise UnsupportedInput(Source(path, lineno, "POINTS Attachment"), word,
                                   "Fixed, Free, or Vessel/Coupled/Turbine1 (the platform of this turbine)",
                                   message=f"point {t[0]} is attached to {word}: "
                                           + ("MoorDyn bodies are not supported" if m.group(1) == "body"
                                              else "a second turbine (FAST.Farm) is not supported"))
    # lines: ends on rods, line output files
    header, _, rows = parse_table(sec.get("lines", []), file=file, section="LINES")
    _unknown_columns(path, header, _LINE_COLS, rows, "LINES", "MoorDyn line")
    c_a, c_b = _index(header, "AttachA", "NodeAnch", "EndA"), _index(header, "AttachB", "NodeFair", "EndB")
    c_o = _index(header, "Outputs", "Flags", "LineOutputs", "Flags/Outputs")
    node_lines: dict[int, Source] = {}
    for i, (lineno, t) in enumerate(rows, start=1):
        for c in (c_a, c_b):
            if c is not None and c < len(t) and not t[c].lstrip("+-").isdigit():
                raise UnsupportedInput(Source(path, lineno, "LINES " + header[c]), t[c],
                                       "a point ID (lines between points)",
                                       message=f"line {t[0]} ends on '{t[c]}' (rods and bodies are not supported)")
        flags = t[c_o] if c_o is not None and c_o < len(t) else "-"
        if flags in ("-", "0"):
            continue
        src = Source(path, lineno, "LINES Outputs")
        for ch in flags:
            if ch == "p":
                node_lines.setdefault(i, src)
                rec.note(f"{path.name}:{lineno}: line {i} node positions are written as channels "
                         f"L{i}N<j>px/py/pz of the main .out (node 0 = end A), not to a MoorDyn line file")
            elif ch != "-":
                rec.drop(src, ch, f"MoorDyn line output file with {_MD_LINE_OUT.get(ch, 'quantity ' + repr(ch))}"
                                  " is not written (openfloat's mooring channels: FAIRTEN<i>, ANCHTEN<i>, "
                                  "L<i>N<j>px/py/pz)", significant=False)
    # options
    for lineno, t in sec.get("options", []):
        if len(t) < 2:
            raise DeckError("option row needs 'value name'", file=file, line=lineno, value=" ".join(t))
        val, name = t[0], t[1]
        key = name.lower()
        src = Source(path, lineno, name)
        num = _number(val)
        if key in ("dtm", "dt"):
            _put_positive(rec, deck, "mooring.dt", num, src, val)
        elif key in ("kbot", "kb"):
            _put_nonnegative(rec, deck, "mooring.kbot", num, src, val)
        elif key in ("cbot", "cb"):
            _put_nonnegative(rec, deck, "mooring.cbot", num, src, val)
        elif key == "tscheme":
            scheme = val.lower()
            if scheme not in ("rk2", "rk4"):
                raise UnsupportedInput(src, val, "RK2 or RK4", message="MoorDyn time-integration scheme not "
                                                                      "supported")
            rec.put(deck, "mooring.scheme", scheme, src)
        elif key == "tmaxic":
            _put_nonnegative(rec, deck, "mooring.initial_settle", num, src, val)
            rec.note(f"{path.name}:{lineno}: TmaxIC {val} s -> mooring.initial_settle: openfloat starts the lines "
                     "from the quasi-static catenary and relaxes them for that whole time with the drag x4")
        elif key == "cdscaleic":
            if num != 4.0:
                rec.drop(src, val, "openfloat's initial relaxation scales the drag by 4 (it changes only how the "
                                   "initial equilibrium is reached, not the equilibrium)")
        elif key in ("wtrdpth", "depth", "waterdepth"):
            _same_as_fst(src, val, num, depth, "the .fst/HydroDyn water depth", "m", "WtrDpth")
        elif key in ("rhow", "rho"):
            _same_as_fst(src, val, num, ctx.water_density, "the .fst/HydroDyn water density", "kg/m^3", "WtrDens")
        elif key in ("g", "gravity"):
            _same_as_fst(src, val, num, ctx.gravity, "the .fst gravity", "m/s^2", "Gravity")
        elif key in ("waterkin", "wavekin", "currents", "seafloorfile"):
            if num != 0.0 and val not in ("-", '""', "''"):
                raise UnsupportedInput(src, val, f"{name} = 0 (still water in the mooring lines)",
                                       message="wave, current or seabed-file input to MoorDyn is not supported")
        elif key in ("mu_kt", "mu_ka", "frictioncoefficient", "fricdamp", "statdynfricscale", "mc", "cv"):
            if key in ("mc", "cv", "fricdamp", "statdynfricscale"):
                continue                   # only act with a friction coefficient (checked below)
            if num != 0.0:
                raise UnsupportedInput(src, val, f"{name} = 0 (no seabed friction in the lumped-mass lines)",
                                       message="seabed friction of MoorDyn lines is not supported")
        elif key in _MD_INFO:
            rec.drop(src, val, _MD_INFO[key], significant=key not in _MD_NO_EFFECT)
        else:
            rec.drop(src, val, f"not a MoorDyn option openfloat knows ('{name}'; MoorDyn warns and ignores it)")
    # the reader run once: a bad file fails here with its line
    spec = read_moordyn_input(path, depth=depth, rho=ctx.water_density, g=ctx.gravity)
    if spec.options.get("failures"):
        rec.note(f"{path.name}: FAILURE table ({len(spec.options['failures'])} events) read from the file at run "
                 "time")
    # OUTPUTS: node positions need node_outputs (the requests themselves, and those openfloat has no
    # channel for, are accounted for by the OutList mapping, outlist.py, through openfloat_channel)
    n = len(spec.lines)
    for lineno, tok in _moordyn_output_tokens(sec):
        src = Source(path, lineno, "OUTPUTS")
        m_node, m_ten = _MD_NODE.match(tok), _MD_TEN.match(tok)
        if m_node is None and m_ten is None:
            continue
        line = int((m_node or m_ten).group(2 if m_ten else 1))
        if not 1 <= line <= n:
            rec.drop(src, tok, f"line {line} does not exist ({n} lines; MoorDyn writes 'Invalid')", significant=False)
            continue
        if m_node:
            j = int(m_node.group(2))
            if j > spec.lines[line - 1].n_segments:
                rec.drop(src, tok, f"line {line} has nodes 0..{spec.lines[line - 1].n_segments} (MoorDyn "
                                   "writes 'Invalid')", significant=False)
                continue
            node_lines.setdefault(line, src)
    if node_lines:
        first = min(node_lines.values(), key=lambda s: s.line or 0)
        rec.put(deck, "mooring.node_outputs", sorted(node_lines), first)


def _put_positive(rec: ImportRecord, deck, key, num, src, raw):
    if num is None or not num > 0:
        raise UnsupportedInput(src, raw, "a number > 0", message="bad MoorDyn option value")
    rec.put(deck, key, num, src)


def _put_nonnegative(rec: ImportRecord, deck, key, num, src, raw):
    if num is None or num < 0:
        raise UnsupportedInput(src, raw, "a number >= 0", message="bad MoorDyn option value")
    rec.put(deck, key, num, src)


def _same_as_fst(src: Source, raw, num, fst_value, what, unit, fst_key):
    """MoorDyn's own WtrDpth/rhoW/g override the glue's; openfloat has one environment for every module."""
    if num is None:
        raise UnsupportedInput(src, raw, f"a number equal to {what} ({fst_value:g} {unit})",
                               message=f"MoorDyn {src.key} must be a number (bathymetry files are not supported)")
    if abs(num - fst_value) > 1e-9 * max(1.0, abs(fst_value)):
        raise UnsupportedInput(src, raw, f"{fst_value:g} {unit}, {what} ({fst_key}): openfloat uses one value for "
                               "hydrodynamics and mooring, MoorDyn would use this one for its lines",
                               message=f"MoorDyn {src.key} differs from {what}")
