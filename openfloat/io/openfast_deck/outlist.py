"""OutList sections of OpenFAST module files -> the deck's ``outputs`` (channels, names, timing).

Reading (as OpenFAST's NWTC ReadOutputList): the list starts after the ``OutList`` key line
(``SSOutList`` in SubDyn) or after the ``OUTPUT CHANNELS`` / ``OUTPUTS`` section rule (HydroDyn,
SeaState, MoorDyn) and ends at the line whose first three characters are ``END``. A line holds
one list-directed string: a quoted string may carry several names separated by commas, semicolons
or blanks (``"RootMxc1, RootMyc1"``); an unquoted line contributes its first word (the rest is a
comment; MoorDyn, which reads its own list, takes every word before a ``-``/``!`` comment).
The blade-node lists (ElastoDyn/AeroDyn/BeamDyn ``BldNd_*`` sections) are read apart by
:func:`read_nodal_outlist`.

Mapping (:func:`map_outputs`): module lists in the column order of OpenFAST's .out
(FAST_Subs FillOutputAry; the v5 .out headers of /work/shared/reference/openfast_outputs show the
same): InflowWind, ElastoDyn, BeamDyn, AeroDyn, ServoDyn, SeaState, HydroDyn, SubDyn/ExtPtfm,
MAP/MoorDyn/FEAMooring, IceFloe/IceDyn. Names go through the alias table (channel_names.py);
the written name stays what the file asked for (``outputs.names``). Imported decks use
``outputs.unavailable: warn``: names no module provides are listed once at run start.
Timing from the .fst: DT_Out -> simulation.output_every (a whole multiple of DT), TStart ->
outputs.t_start, OutFileFmt 0/2-5 -> outputs.outb (the text .out is always written).
"""

from __future__ import annotations

import re
from pathlib import Path

from openfloat.core.errors import DataFileError

from .channel_names import known_names, openfloat_name, other_unit
from .context import FstContext, ModuleFile
from .record import Source

OUTPUT_ORDER = ("InflowWind", "ElastoDyn", "BeamDyn", "AeroDyn", "ServoDyn", "SeaState", "HydroDyn",
                "SubDyn", "ExtPtfm", "Mooring", "MAP", "MoorDyn", "FEAMooring", "OrcaFlex", "IceFloe", "IceDyn")
_MOORING = ("Mooring", "MAP", "MoorDyn", "FEAMooring")

_START_KEYS = {"outlist", "ssoutlist", "outlist_nodal"}
_START_TITLES = {"OUTPUT CHANNELS"}          # HydroDyn, SeaState
_MOORDYN_TITLES = {"OUTPUTS", "OUTPUT LIST"}  # MoorDyn v1/v2
_RULE = re.compile(r"^\s*[-=]{3,}")
_WORDS = re.compile(r"[^\s,;\"']+")


def _is_start(line: str, label: str) -> bool:
    s = line.strip()
    if _RULE.match(s):
        title = s.strip("-= \t").upper()
        return title in _START_TITLES or (label == "MoorDyn" and title in _MOORDYN_TITLES)
    words = s.split()
    return bool(words) and words[0].strip("\"'").lower() in _START_KEYS


def _line_names(s: str, all_words: bool) -> list[str]:
    if s[0] in "\"'":
        end = s.find(s[0], 1)
        return _WORDS.findall(s[1:end] if end > 0 else s[1:])
    words = []
    for w in s.replace(",", " ").replace(";", " ").split():
        if w.startswith("!") or w.strip("-") == "":
            break
        words.append(w)
        if not all_words:
            break
    return words


def _blocks(mf: ModuleFile) -> list[tuple[int, list[tuple[str, Source]]]]:
    """Every output list of the file: (1-based line of its start, [(name, Source)])."""
    lines = mf.keys.lines
    out = []
    all_words = mf.label == "MoorDyn"
    i = 0
    while i < len(lines):
        if not _is_start(lines[i], mf.label):
            i += 1
            continue
        start = i + 1
        names = []
        i += 1
        while i < len(lines):
            s = lines[i].strip()
            if s[:3].upper() == "END":
                break
            if s and not s.startswith("!"):
                for name in _line_names(s, all_words):
                    names.append((name, Source(mf.path, i + 1, "OutList")))
            i += 1
        else:
            raise DataFileError("output list has no END line", file=str(mf.path), line=start, key="OutList",
                                expected='a line starting with "END" after the channel names')
        out.append((start, names))
        i += 1
    return out


def _nodal_start(mf: ModuleFile) -> int | None:
    """Line of ``BldNd_BladesOut``: output lists after it are the blade-node lists."""
    return mf.keys.line_of("BldNd_BladesOut")


class OutList(list):
    """[(name, Source)] of a main OutList; ``nodal`` holds the file's blade-node list (kept apart),
    which :func:`map_outputs` maps too unless it is passed as its own ``"<label> nodal"`` entry."""

    def __init__(self, items=(), nodal=()):
        super().__init__(items)
        self.nodal = list(nodal)


def read_outlist(mf: ModuleFile) -> OutList:
    """The names of the main OutList of an OpenFAST module file, in order (empty if none); the
    blade-node list rides along as ``.nodal`` (see :func:`read_nodal_outlist`)."""
    nodal = _nodal_start(mf)
    for start, names in _blocks(mf):
        if nodal is None or start < nodal:
            return OutList(names, read_nodal_outlist(mf))
    return OutList([], read_nodal_outlist(mf))


def read_nodal_outlist(mf: ModuleFile) -> list[tuple[str, Source]]:
    """The names of the blade-node output list (after ``BldNd_BladesOut``), empty if none."""
    nodal = _nodal_start(mf)
    if nodal is None:
        return []
    for start, names in _blocks(mf):
        if start > nodal:
            return names
    return []


# MAP++ line flags that add output channels, in the order MAP++ appends them per line (mapinit.c
# set_output_list), with the channel alias MAP++ writes (``<alias>[<line>]``)
_MAP_OUTPUT_FLAGS = (("gx_a_pos", None), ("gy_a_pos", None), ("gz_a_pos", None), ("gx_pos", None),
                     ("gy_pos", None), ("gz_pos", None), ("h_fair", "H"), ("v_fair", "V"), ("h_anch", "H_a"),
                     ("v_anch", "V_a"), ("gx_force", "Fx"), ("gy_force", "Fy"), ("gz_force", "Fz"),
                     ("tension_fair", "T"), ("tension_anch", "T_a"), ("lay_length", "Lb"),
                     ("x_excursion", "l"), ("z_excursion", "h"), ("azimuth", "psi"), ("altitude", "alpha"),
                     ("altitude_anch", "alpha_a"))
_MAP_VALUE_FLAGS = ("seg_size", "damage_time")          # flags followed by a value


def read_mooring_outlist(mf: ModuleFile | Path) -> list[tuple[str, Source]]:
    """Output channels of a MAP++ or MoorDyn file, in the order the module writes them.

    MAP++ (a ``LINE DICTIONARY`` section): per line, including the copies of ``repeat``, the
    channels its Flags ask for, ``T[i]`` (tension_fair), ``T_a[i]`` (tension_anch), ...; flags with
    no channel name known here are returned as ``<flag>[i]``. MoorDyn: the OUTPUTS list.
    """
    from openfloat.io.moordyn_input import parse_table, split_sections

    if not isinstance(mf, ModuleFile):
        mf = ModuleFile.read(Path(mf), "Mooring")
    sec = split_sections(mf.path)
    if "line_types" not in sec or not any("DICTIONARY" in line.upper() for line in mf.keys.lines):
        return [(tok, Source(mf.path, ln, "OUTPUTS")) for ln, toks in sec.get("outputs", [])
                for tok in toks if tok.upper() != "END"]
    _, _, rows = parse_table(sec.get("lines", []), file=str(mf.path), section="lines")
    n_copies = 1
    for _, toks in sec.get("options", []):
        if toks and toks[0].lower() == "repeat":
            n_copies += len(toks) - 1
    per_line = []
    for ln, toks in rows:
        flags, skip = set(), False
        for tok in toks[5:]:
            if skip:
                skip = False
                continue
            word = tok.lower()
            skip = word in _MAP_VALUE_FLAGS
            flags.add(word)
        per_line.append((ln, flags))
    out = []
    n = len(per_line)
    for copy in range(n_copies):
        for k, (ln, flags) in enumerate(per_line):
            line_no = copy * n + k + 1
            for flag, alias in _MAP_OUTPUT_FLAGS:
                if flag in flags:
                    out.append((f"{alias or flag}[{line_no}]", Source(mf.path, ln, "Flags")))
    return out


# ---- mapping -----------------------------------------------------------------------------------
def _openfloat_channel_names() -> dict[str, str]:
    """Lower-case name -> name of the channels openfloat modules declare statically (light imports)."""
    from openfloat.modules.aero.channels import ROTOR_CHANNELS
    from openfloat.modules.inflow.channels import INFLOW_CHANNELS
    from openfloat.modules.servo.channels import servo_channels
    from openfloat.modules.structure.elastic_channels import channel_specs

    gages = tuple((k, g) for k in (1, 2, 3) for g in range(1, 10))      # ElastoDyn: up to 9 blade gages
    specs = list(ROTOR_CHANNELS) + list(INFLOW_CHANNELS) + list(channel_specs(3, gages))
    specs += servo_channels(3, baseline=True, speed_channels=True) + servo_channels(3, baseline=False,
                                                                                   speed_channels=False)
    return {c.name.lower(): c.name for c in specs}


def _negated(name: str, known: set[str]) -> str | None:
    """The channel a sign-prefixed name negates ('-X', '_X'; 'MX' when X is known and MX is not)."""
    if name[:1] in "-_" and len(name) > 1:
        return name[1:]
    if name[:1] in "mM" and name.lower() not in known and name[1:].lower() in known:
        return name[1:]
    return None


def _time_options(ctx: FstContext, deck: dict) -> None:
    fst, rec = ctx.fst, ctx.record
    dt = ctx.dt
    raw = fst.raw("DT_Out")
    if raw is not None and not (isinstance(raw, str) and raw.lower() == "default"):
        src = fst.src("DT_Out")
        if isinstance(raw, bool) or not isinstance(raw, (int, float)) or raw <= 0:
            raise DataFileError("DT_Out must be 'default' or a positive time step", file=str(fst.path),
                                key="DT_Out", line=src.line, value=raw,
                                expected=f"'default' or a whole multiple of DT = {dt:g} s")
        ratio = float(raw) / dt
        n = int(round(ratio))
        if n < 1 or abs(ratio - n) > 1e-6 * max(1.0, ratio):
            raise DataFileError("DT_Out is not a whole multiple of DT", file=str(fst.path), key="DT_Out",
                                line=src.line, value=raw, expected=f"'default' or a whole multiple of DT = {dt:g} s")
        if n > 1:
            rec.put(deck, "simulation.output_every", n, src)
    if fst.has("TStart"):
        src = fst.src("TStart")
        t0 = fst.get("TStart", float)
        if t0 < 0 or t0 > ctx.t_max:
            raise DataFileError("TStart out of range", file=str(fst.path), key="TStart", line=src.line,
                                value=t0, expected=f"0 <= TStart <= TMax = {ctx.t_max:g} s")
        if t0 > 0:
            rec.put(deck, "outputs.t_start", t0, src)
    if fst.has("OutFileFmt"):
        fmt = fst.get("OutFileFmt", int)
        if fmt not in (0, 1, 2, 3, 4, 5):
            raise fst.unsupported("OutFileFmt", fmt, "0-5 (1 text .out, 2 binary .outb, 3 both, 4/5 as 2/3)")
        src = fst.src("OutFileFmt")
        if fmt != 1:                   # 0: OpenFAST's regression-test mode (text and binary)
            rec.put(deck, "outputs.outb", True, src)
        if fmt in (2, 4):
            rec.substitute(f"OutFileFmt {fmt}: the text .out is written as well as the binary .outb")
        if fmt in (4, 5):
            rec.substitute(f"OutFileFmt {fmt}: the .outb is OpenFAST's compressed format (OutFileFmt 2/3), "
                           "not the uncompressed one")
    if fst.has("TabDelim") and fst.get("TabDelim", bool) is False:
        rec.drop(fst.src("TabDelim"), False, "openfloat's .out is always tab-delimited", significant=False)
    if fst.has("OutFmt"):
        rec.drop(fst.src("OutFmt"), fst.raw("OutFmt"), "openfloat writes every value as %.7E", significant=False)


def _out_switch(path: Path, label: str) -> tuple[int, Source] | None:
    """HydroDyn/SeaState OutSwtch of the file holding a list (1 = the module's own .out only)."""
    if label not in ("HydroDyn", "SeaState"):
        return None
    mf = ModuleFile.read(path, label)
    if not mf.has("OutSwtch"):
        return None
    return mf.get("OutSwtch", int), mf.src("OutSwtch")


def _aero_blade_nodes(path: Path) -> tuple[list[int], int | None]:
    """BlOutNd (1-based blade nodes of B<b>N<k> outputs) and NumBlNds of the first blade file."""
    mf = ModuleFile.read(path, "AeroDyn")
    outnd = []
    if mf.has("BlOutNd") and mf.get("NBlOuts", int, 0) > 0:
        outnd = [int(v) for v in mf.get("BlOutNd", list)[: mf.get("NBlOuts", int)]]
    n_nodes = None
    blade = mf.path_of("ADBlFile(1)")
    if blade is not None and blade.is_file():
        bf = ModuleFile.read(blade, "AeroDyn blade")
        n_nodes = bf.get("NumBlNds", int, None)
    return outnd, n_nodes


_AD_NODE = re.compile(r"^B(\d)N(\d)([A-Za-z]\w*)$")


def _node_quantity(q: str) -> str | None:
    from openfloat.modules.aero.channels import NODE_QUANTITY_SPECS

    return {k.lower(): k for k in NODE_QUANTITY_SPECS}.get(q.lower())


def map_outputs(ctx: FstContext, outlists: list[tuple[str, list[tuple[str, Source]]]], deck: dict) -> None:
    """Fill ``deck['outputs']`` (channels, names, unavailable) and the output timing.

    ``outlists``: (module label, names) per module file; the lists of blade-node sections carry the
    label suffixed ``" nodal"`` (e.g. ``"AeroDyn nodal"``). Channels follow OpenFAST's module order
    (:data:`OUTPUT_ORDER`), then the order of each list. Names with a sign prefix, duplicates of a
    channel already requested, quantities openfloat writes in another unit and ElastoDyn/BeamDyn
    node lists are dropped with the reason; names no alias resolves are kept as written and
    reported at run start if no module provides them.
    """
    rec = ctx.record
    _time_options(ctx, deck)
    canon = _openfloat_channel_names()
    known = set(canon) | known_names()

    def rank(item):
        label = item[0].replace(" nodal", "")
        return (OUTPUT_ORDER.index(label) if label in OUTPUT_ORDER else len(OUTPUT_ORDER))

    channels: list[str] = []
    names: dict[str, str] = {}
    seen: dict[str, tuple[str, Source]] = {}
    aero = deck.get("aero") if isinstance(deck.get("aero"), dict) else None
    node_channels: list[str] = []

    def add(ours: str, written: str, src: Source) -> None:
        key = ours.lower()
        if key in seen:
            w, s = seen[key]
            rec.drop(src, written, f"the same openfloat channel '{ours}' as '{w}' ({s.file.name}:{s.line}), "
                                   f"written once")
            return
        seen[key] = (written, src)
        rec.put(deck, f"outputs.channels[{len(channels)}]", ours, src)
        channels.append(ours)
        if written != ours:
            rec.put(deck, f"outputs.names.{ours}", written, src)
            names[ours] = written

    outlists = list(outlists)
    given = {label for label, _ in outlists}
    for label, items in list(outlists):
        if not label.endswith(" nodal") and f"{label} nodal" not in given and getattr(items, "nodal", None):
            outlists.append((f"{label} nodal", items.nodal))
    for label, items in sorted(outlists, key=rank):
        if not items:
            continue
        nodal = label.endswith(" nodal")
        base = label.replace(" nodal", "")
        switch = _out_switch(items[0][1].file, base)
        if switch is not None and switch[0] == 1:
            for written, src in items:
                rec.drop(src, written, f"{base} OutSwtch = 1 ({switch[1]}): OpenFAST writes it to {base}'s own "
                                       f".out, not to the main .out")
            continue
        if nodal:
            _map_nodal(ctx, base, items, aero, node_channels, add)
            continue
        if base in _MOORING:
            _map_mooring(ctx, base, items, add)
            continue
        ad_nodes = None
        for written, src in items:
            target = _negated(written, known)
            if target is not None:
                rec.drop(src, written, f"sign-prefixed (negated) channel: openfloat writes channels with their own "
                                       f"sign; request '{target}' instead")
                continue
            alt = other_unit(base, written)
            if alt is not None:
                rec.drop(src, written, f"openfloat writes this quantity as '{alt[0]}' in {alt[1]} (OpenFAST's "
                                       f"'{written}' is in {alt[2]}): add '{alt[0]}' to outputs.channels")
                continue
            m = _AD_NODE.match(written) if base == "AeroDyn" else None
            if m and aero is not None and _node_quantity(m.group(3)):
                if ad_nodes is None:
                    ad_nodes = _aero_blade_nodes(src.file)[0]
                k = int(m.group(2))
                if 1 <= k <= len(ad_nodes):
                    ours = f"AB{m.group(1)}N{ad_nodes[k - 1]:03d}{_node_quantity(m.group(3))}"
                    node_channels.append(ours)
                    add(ours, written, src)
                    continue
            ours = openfloat_name(base, written)
            add(canon.get(ours.lower(), ours), written, src)     # openfloat's spelling, the file's in names
    if aero is not None and node_channels:
        existing = list(aero.get("node_channels") or [])
        for ch in node_channels:
            if ch not in existing:
                existing.append(ch)
        rec.put(deck, "aero.node_channels", existing, Source(ctx.fst.path, None, "OutList (AeroDyn blade nodes)"))
    deck.setdefault("outputs", {}).setdefault("channels", [])
    rec.put(deck, "outputs.unavailable", "warn", Source(ctx.fst.path, None, "OutList"))


def _map_mooring(ctx, base, items, add) -> None:
    """MAP++/MoorDyn names -> FAIRTEN<i>, ANCHTEN<i>, L<i>N<j>p<x|y|z> (mooring.py's table); the
    others have no openfloat channel and are dropped with the reason."""
    from openfloat.io.openfast_deck import mooring

    for written, src in items:
        ours = mooring.openfloat_channel(written)
        if ours is None:
            ctx.record.drop(src, written, f"{base} output with no openfloat channel (openfloat's mooring writes "
                                          "FAIRTEN<i>, ANCHTEN<i> [N] and L<i>N<j>px/py/pz [m])")
            continue
        add(ours, written, src)


def _map_nodal(ctx, base, items, aero, node_channels, add) -> None:
    """AeroDyn blade-node list -> AB<b>N<nnn><q> for BldNd_BladesOut blades, every node; ElastoDyn and
    BeamDyn node lists (no openfloat counterpart) are dropped."""
    rec = ctx.record
    if base != "AeroDyn" or aero is None:
        for written, src in items:
            rec.drop(src, written, f"{base} blade-node output: openfloat writes no {base} node channels")
        return
    mf = ModuleFile.read(items[0][1].file, base)
    n_blades = mf.get("BldNd_BladesOut", int, 0)
    which = mf.raw("BldNd_BlOutNd")
    _, n_nodes = _aero_blade_nodes(mf.path)
    if which is not None and str(which).lower() != "all":
        rec.drop(mf.src("BldNd_BlOutNd"), which, "only 'All' is defined by OpenFAST; every node is written",
                 significant=False)
    for written, src in items:
        q = _node_quantity(written)
        if q is None or n_nodes is None:
            why = (f"AeroDyn blade-node quantity '{written}' has no openfloat counterpart (per-node channels: "
                   "see aero.node_channels)" if q is None else "the AeroDyn blade file (NumBlNds) is unreadable")
            rec.drop(src, written, why)
            continue
        for b in range(1, n_blades + 1):          # OpenFAST's order: quantity, blade, node
            for j in range(1, n_nodes + 1):
                name = f"AB{b}N{j:03d}{q}"
                node_channels.append(name)
                add(name, f"AB{b}N{j:03d}{written}", src)


__all__ = ["OUTPUT_ORDER", "OutList", "map_outputs", "read_mooring_outlist", "read_nodal_outlist", "read_outlist"]
