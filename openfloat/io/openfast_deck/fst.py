"""OpenFAST .fst -> openfloat deck dict: the glue file, its switches, and one mapper per module file.

The .fst is read by keys (:mod:`openfloat.io.openfast_keyfile`), so the v3.x to v5 layouts read alike.
Each module file is handed to its mapper (``elastodyn``, ``aerodyn``, ``inflowwind``, ``servodyn``,
``seastate``, ``hydrodyn``, ``mooring``), which writes deck keys through the :class:`ImportRecord`
with the file and line of every value. The result is validated by the same schemas as a YAML deck
(:func:`openfloat.io.deck.validate_deck`); a schema error names the OpenFAST file and line the bad
value came from.

Switch support (anything else: :class:`UnsupportedInput`, exit status 2):
CompElast 1; CompInflow 0/1; CompAero 0/2; CompServo 0/1; CompSeaSt 0/1; CompHydro 0/1; CompSub 0;
CompMooring 0/1 (MAP++)/3 (MoorDyn); CompIce 0; CompSoil 0; MHK 0; NRotors 1; MirrorRotor False.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from openfloat.core.errors import DeckError

from .context import FstContext, ModuleFile
from .record import ImportRecord, Source, UnsupportedInput

# switch -> (supported values, what they are)
_SWITCHES = {
    "NRotors": ({1}, "1 (one rotor)"),
    "CompElast": ({1}, "1 (ElastoDyn); BeamDyn (2) and SED (3) are not available in openfloat"),
    "CompInflow": ({0, 1}, "0 (still air) or 1 (InflowWind)"),
    "CompAero": ({0, 2}, "0 (none) or 2 (AeroDyn)"),
    "CompServo": ({0, 1}, "0 (none) or 1 (ServoDyn)"),
    "CompSeaSt": ({0, 1}, "0 (none) or 1 (SeaState)"),
    "CompHydro": ({0, 1}, "0 (none) or 1 (HydroDyn)"),
    "CompSub": ({0}, "0 (no SubDyn / ExtPtfm: a floating or land-based turbine)"),
    "CompMooring": ({0, 1, 3}, "0 (none), 1 (MAP++) or 3 (MoorDyn)"),
    "CompIce": ({0}, "0 (no ice loads)"),
    "CompSoil": ({0}, "0 (no SoilDyn)"),
    "MHK": ({0}, "0 (not a marine hydrokinetic turbine)"),
}

# .fst inputs that openfloat reads but does not need, with the reason (listed by convert, printed by run)
_FST_IGNORED = {
    "Echo": "echo files are not written",
    "AbortLevel": "openfloat stops on any error",
    "ModCoupling": "openfloat couples the modules with its own implicit scheme (input-output solve with a "
                   "Newton iteration on the acceleration-coupled platform loop; docs/developer/architecture_as_built.md)",
    "InterpOrder": "openfloat's own coupling scheme", "NumCrctn": "openfloat's own coupling scheme",
    "RhoInf": "openfloat's generalized-alpha keeps its own rho_inf (simulation.rho_inf)",
    "ConvTol": "openfloat's Newton tolerances (simulation.newton_rtol/atol)",
    "MaxConvIter": "openfloat's own coupling scheme", "DT_UJac": "openfloat refreshes its Jacobians itself",
    "UJacSclFact": "openfloat's own coupling scheme",
    "KinVisc": "openfloat's BEM takes no Reynolds-number dependence from it (AeroDyn's KinVisc is read with the rotor)",
    "SpdSound": "no Mach-number correction of the polars in the default model",
    "Patm": "no cavitation check (MHK only)", "Pvap": "no cavitation check (MHK only)",
    "SumPrint": "no .sum file; summary.json is written instead",
    "SttsTime": "the progress bar updates continuously", "ChkptTime": "checkpoints: `openfloat run --checkpoint-every`",
    "TabDelim": "the .out is written tab-delimited", "OutFmt": "the .out is written with openfloat's number format",
    "WrVTK": "no VTK output", "VTK_type": "no VTK output", "VTK_fields": "no VTK output", "VTK_fps": "no VTK output",
    "CalcSteady": "linearisation: `openfloat linearize`", "TrimCase": "linearisation: `openfloat linearize`",
    "TrimTol": "linearisation: `openfloat linearize`", "TrimGain": "linearisation: `openfloat linearize`",
    "Twr_Kdmp": "linearisation: `openfloat linearize`", "Bld_Kdmp": "linearisation: `openfloat linearize`",
    "NLinTimes": "linearisation: `openfloat linearize`", "LinTimes": "linearisation: `openfloat linearize`",
    "LinInputs": "linearisation: `openfloat linearize`", "LinOutputs": "linearisation: `openfloat linearize`",
    "LinOutJac": "linearisation: `openfloat linearize`", "LinOutMod": "linearisation: `openfloat linearize`",
}

# module file keys of the .fst: key -> (label, switch that enables it, values of the switch that use it)
_MODULE_FILES = (
    ("EDFile", "ElastoDyn", "CompElast", (1,)),
    ("InflowFile", "InflowWind", "CompInflow", (1,)),
    ("AeroFile", "AeroDyn", "CompAero", (2,)),
    ("ServoFile", "ServoDyn", "CompServo", (1,)),
    ("SeaStFile", "SeaState", "CompSeaSt", (1,)),
    ("HydroFile", "HydroDyn", "CompHydro", (1,)),
    ("MooringFile", "Mooring", "CompMooring", (1, 3)),
)


@dataclass
class ImportedDeck:
    """A deck dict built from an OpenFAST .fst, with the provenance of its values."""

    fst: Path
    raw: dict
    record: ImportRecord
    module_files: dict          # label -> ModuleFile (or Path for mooring files)

    def summary(self) -> dict:
        """What summary.json records of the import: files read, substitutions, dropped inputs."""
        files = {k: str(getattr(v, "path", v)) for k, v in self.module_files.items()}
        return {"fst": str(self.fst), "files": files, "substitutions": list(self.record.substitutions),
                "notes": list(self.record.notes), "not_carried_over": [str(d) for d in self.record.dropped]}

    def announce(self) -> list[str]:
        """Lines a run prints before it starts: substitutions and the inputs that change results but are
        not carried over (the full list: ``openfloat convert``)."""
        lines = [f"substitution: {m}" for m in self.record.substitutions]
        lines += [f"note: {m}" for m in self.record.notes]
        lines += [f"not carried over: {d}" for d in self.record.dropped if d.significant]
        n_minor = sum(1 for d in self.record.dropped if not d.significant)
        if n_minor:
            lines.append(f"{n_minor} further inputs with no effect in openfloat (output format, echo, "
                         "linearisation, solver settings) are listed by `openfloat convert`")
        return lines


def _mapper(name: str):
    """The mapper function ``map_<name>`` of module ``openfloat.io.openfast_deck.<name>``."""
    mod = importlib.import_module(f"openfloat.io.openfast_deck.{name}")
    return getattr(mod, f"map_{name}")


def _switch(fst: ModuleFile, key: str, default: int = 0) -> int:
    if not fst.has(key):
        return default
    v = fst.raw(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or float(v) != int(v):
        raise DeckError("expected an integer switch", file=str(fst.path), key=key, line=fst.keys.line_of(key),
                        value=v, expected="an integer")
    return int(v)


def import_fst(path: str | Path, *, options: dict | None = None) -> ImportedDeck:
    """Read an OpenFAST .fst and every module file it names into an openfloat deck dict."""
    path = Path(path).resolve()
    if not path.is_file():
        raise DeckError("OpenFAST input file not found", file=str(path), expected="an existing .fst file")
    fst = ModuleFile.read(path, "OpenFAST")
    ctx = FstContext(fst=fst, options=dict(options or {}))
    rec = ctx.record
    deck: dict[str, Any] = {"openfloat": 1}
    rec.put(deck, "name", path.stem, Source(path, None, "file name"))
    title = fst.keys.lines[1].strip() if len(fst.keys.lines) > 1 else ""
    rec.put(deck, "description", title, Source(path, 2, "title line"))

    switches = {}
    for key, (ok, what) in _SWITCHES.items():
        v = _switch(fst, key, default=1 if key in ("NRotors", "CompElast") else 0)
        if v not in ok:
            raise fst.unsupported(key, v, what)
        switches[key] = v
    if fst.has("MirrorRotor") and fst.raw("MirrorRotor") is True:
        raise fst.unsupported("MirrorRotor", True, "False (the rotor turns clockwise seen from upwind)")

    _map_simulation(ctx, deck)
    _map_environment(ctx, deck)
    for key, reason in _FST_IGNORED.items():
        if fst.has(key):
            rec.drop(fst.src(key), fst.raw(key), reason, significant=False)
    if fst.has("Linearize") and fst.raw("Linearize") is True:
        rec.drop(fst.src("Linearize"), True, "ignored by `openfloat run`; linearise with `openfloat linearize`",
                 significant=True)

    files = _read_module_files(ctx, switches)
    ed = files["ElastoDyn"]
    _mapper("elastodyn")(ctx, ed, deck)
    if "AeroDyn" in files:
        _mapper("aerodyn")(ctx, files["AeroDyn"], ed, deck)
    if "InflowWind" in files:
        _mapper("inflowwind")(ctx, files["InflowWind"], deck)
    if "ServoDyn" in files:
        _mapper("servodyn")(ctx, files["ServoDyn"], deck)
    if "SeaState" in files:
        _mapper("seastate")(ctx, files["SeaState"], deck)
    if "HydroDyn" in files:
        if "SeaState" not in files and _has_waves(files["HydroDyn"]):   # v3: waves in the HydroDyn file
            _mapper("seastate")(ctx, files["HydroDyn"], deck)
        _mapper("hydrodyn")(ctx, files["HydroDyn"], deck)
    if "Mooring" in files:
        kind = "map" if switches["CompMooring"] == 1 else "moordyn"
        _mapper("mooring")(ctx, files["Mooring"], kind, deck, fst.src("MooringFile"))
    _map_outputs(ctx, files, deck)
    return ImportedDeck(path, deck, rec, files)


def _has_waves(hd: ModuleFile) -> bool:
    return hd.has("WaveMod")


def _map_simulation(ctx: FstContext, deck: dict) -> None:
    fst, rec = ctx.fst, ctx.record
    ctx.t_max = fst.get("TMax")
    ctx.dt = fst.get("DT")
    if ctx.dt <= 0 or ctx.t_max <= 0:
        bad = "DT" if ctx.dt <= 0 else "TMax"
        raise DeckError("must be positive", file=str(fst.path), key=bad, line=fst.keys.line_of(bad),
                        value=fst.raw(bad), expected="> 0 s")
    rec.put(deck, "simulation.t_max", ctx.t_max, fst.src("TMax"))
    rec.put(deck, "simulation.dt", ctx.dt, fst.src("DT"))


def _map_environment(ctx: FstContext, deck: dict) -> None:
    """v5 .fst carries the environment; v3.x files have some of it in the module files (then those win)."""
    fst, rec = ctx.fst, ctx.record

    g = fst.number("Gravity")
    if g is not None:
        ctx.gravity = g
        rec.put(deck, "environment.gravity", g, fst.src("Gravity"))
    for key, attr, dpath in (("AirDens", "air_density", "environment.air_density"),
                             ("WtrDens", "water_density", "environment.water_density"),
                             ("WtrDpth", "water_depth", "environment.water_depth")):
        v = fst.number(key)
        if v is not None and v > 0:         # v3 decks write 0 here and give the value in the module file
            setattr(ctx, attr, v)
            rec.put(deck, dpath, v, fst.src(key))
    msl = fst.number("MSL2SWL")
    if msl:
        raise fst.unsupported("MSL2SWL", msl, "0 (still-water level at mean sea level)")


def _read_module_files(ctx: FstContext, switches: dict) -> dict:
    fst = ctx.fst
    files: dict[str, Any] = {}
    for key, label, switch, on in _MODULE_FILES:
        if switches[switch] not in on:
            continue
        if not fst.has(key):
            raise DeckError(f"{switch} = {switches[switch]} needs {key}", file=str(fst.path), key=key,
                            expected=f"the {label} input file name")
        p = fst.path_of(key)
        if p is None:
            raise fst.unsupported(key, fst.raw(key), f"the name of the {label} input file ({switch} = "
                                  f"{switches[switch]})", message="no file given")
        if label == "Mooring":
            if not p.is_file():
                src = fst.src(key)
                raise DeckError(f"mooring file not found: {p}", file=str(src.file), key=key, line=src.line,
                                value=fst.raw(key), expected="an existing MAP++ or MoorDyn input file")
            files[label] = p
        else:
            files[label] = ModuleFile.read(p, label, named_by=fst.src(key))
    return files


def _map_outputs(ctx: FstContext, files: dict, deck: dict) -> None:
    from openfloat.io.openfast_deck import outlist

    lists = []
    for label in ("ElastoDyn", "AeroDyn", "InflowWind", "ServoDyn", "SeaState", "HydroDyn"):
        mf = files.get(label)
        if isinstance(mf, ModuleFile):
            lists.append((label, outlist.read_outlist(mf)))
    moor = files.get("Mooring")
    if moor is not None:
        lists.append(("Mooring", outlist.read_mooring_outlist(moor)))
    outlist.map_outputs(ctx, lists, deck)


def load_openfast_deck(path: str | Path, *, overrides: dict | None = None, options: dict | None = None):
    """Import an OpenFAST deck and validate it like a YAML deck: a :class:`openfloat.io.deck.Deck`
    whose ``imported`` attribute holds the :class:`ImportedDeck` (sources, drops, substitutions)."""
    import copy

    from openfloat.io.deck import merge, validate_deck

    imp = import_fst(path, options=options)
    raw = copy.deepcopy(imp.raw)
    if overrides:
        raw = merge(raw, overrides)
    try:
        deck = validate_deck(raw, imp.fst, {})
    except DeckError as exc:
        raise _located(exc, imp) from None
    deck.imported = imp
    return deck


def import_as_base(raw: dict, deck_file: Path, lines: dict | None = None) -> tuple[dict, ImportedDeck]:
    """A YAML deck whose ``openfast`` key names an OpenFAST .fst takes the imported deck as its base: the
    YAML's other keys are merged over it (nested mappings key by key), a section that names another
    ``model`` replaces the imported one whole, and a section set to ``null`` removes it (e.g.
    ``aero: null`` for a parked, wind-free variant of an operating deck).
    The path is relative to the YAML deck or starts with ``{reference}``."""
    import copy

    from openfloat.core.paths import reference_root
    from openfloat.io.deck import merge

    name = raw["openfast"]
    if not isinstance(name, str) or not name:
        raise DeckError("not a file name", file=str(deck_file), key="openfast",
                        line=(lines or {}).get("openfast"), value=name, expected="the path of an OpenFAST .fst")
    if name.startswith("{reference}"):
        fst = reference_root() / name[len("{reference}"):].lstrip("/\\")
    else:
        fst = Path(name) if Path(name).is_absolute() else deck_file.parent / name
    if not fst.is_file():
        raise DeckError("OpenFAST deck not found", file=str(deck_file), key="openfast",
                        line=(lines or {}).get("openfast"), value=str(fst), expected="an existing .fst file")
    imp = import_fst(fst)
    base = copy.deepcopy(imp.raw)
    over = {k: v for k, v in raw.items() if k != "openfast"}
    removed = [k for k, v in over.items() if v is None]
    for k, v in over.items():          # a section with another model replaces the imported one whole
        if isinstance(v, dict) and isinstance(base.get(k), dict) and "model" in v \
                and v["model"] != base[k].get("model"):
            base.pop(k)
    merged = merge(base, {k: v for k, v in over.items() if v is not None})
    for k in removed:
        merged.pop(k, None)
    merged["openfast"] = str(fst)
    return merged, imp


def _located(exc: DeckError, imp: ImportedDeck) -> DeckError:
    """The schema's error re-addressed to the OpenFAST file and line the value came from."""
    if not exc.key:
        return exc
    src = imp.record.source_of(exc.key)
    if src is None:
        return exc
    return DeckError(f"{exc.message} (deck key {exc.key})", file=str(src.file), key=src.key, line=src.line,
                     value=exc.value, expected=exc.expected)


__all__ = ["ImportedDeck", "import_fst", "import_as_base", "load_openfast_deck", "UnsupportedInput"]
