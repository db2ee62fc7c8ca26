"""YAML input decks: versioned, validated against typed schemas, paths relative to the deck.

A deck is a mapping with a version key ``openfloat: 1``, a ``simulation`` and an ``environment``
section, one section per physics module (``structure``, ``hydro``, ``mooring``, ...) and an
``outputs`` section. Each module section is validated by the schema of the module its ``model``
key selects. Paths may start with ``{reference}`` (the reference-data root, see
openfloat.core.paths) and are otherwise relative to the deck's folder.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

from openfloat.core.errors import DeckError
from openfloat.core.paths import reference_root
from openfloat.core.schema import Field, Where, validate
from openfloat.glue.registry import REGISTRY, module_class
from openfloat.io.yaml_lines import load_yaml_with_lines

DECK_VERSION = 1

SIMULATION = {
    "dt": Field("float", "s", minimum=0.0, exclusive_minimum=True, description="coupling time step"),
    "t_max": Field("float", "s", minimum=0.0, exclusive_minimum=True, description="simulated duration"),
    "integrator": Field("choice", choices=("generalized_alpha", "rk4"), default="generalized_alpha",
                        description="time integrator of the coupled continuous states"),
    "rho_inf": Field("float", minimum=0.0, maximum=1.0, default=1.0,
                     description="generalized-alpha spectral radius at infinite frequency (1 = no numerical damping)"),
    "jacobian_refresh": Field("int", "steps", minimum=1, default=200,
                              description="generalized-alpha: steps between Jacobian refreshes"),
    "jacobian_azimuth_sectors": Field("int", minimum=0, default=12,
                                      description="generalized-alpha: one Jacobian per rotor-azimuth sector of "
                                                  "360/N deg, reused when the rotor comes back (0: one for all "
                                                  "azimuths; decks without a rotor azimuth state: ignored)"),
    "newton_rtol": Field("float", minimum=0.0, exclusive_minimum=True, default=1e-4,
                         description="generalized-alpha: relative tolerance of the Newton correction of the "
                                     "end-of-step state (weighted max norm atol + rtol |y|)"),
    "newton_atol": Field("float", "SI of each state", minimum=0.0, exclusive_minimum=True, default=1e-6,
                         description="generalized-alpha: absolute tolerance of the Newton correction (m, rad, "
                                     "m/s, rad/s of the states)"),
    "output_every": Field("int", "steps", minimum=1, default=1, description="record every n-th step"),
    "hold_within_step": Field("list", item_kind="choice", choices=("inflow", "aero", "hydro", "mooring"), default=[],
                              description="modules whose outputs are computed at each committed step and held "
                                          "over the next step (loose coupling as OpenFAST's input extrapolation "
                                          "of order 0): fewer evaluations, one-step lag of their dependence on "
                                          "motion (e.g. aerodynamic damping); default: all modules in every solve"),
}

from openfloat.modules.hydro.config import SEA_STATE as _SEA_STATE  # noqa: E402
from openfloat.modules.structure.free_body_config import FREE_BODY as _FREE_BODY  # noqa: E402

ENVIRONMENT = {
    "gravity": Field("float", "m/s^2", minimum=0.0, default=9.80665, description="gravitational acceleration"),
    "water_density": Field("float", "kg/m^3", minimum=0.0, exclusive_minimum=True, default=1025.0,
                           description="sea-water density"),
    "water_depth": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=200.0,
                         description="water depth"),
    "air_density": Field("float", "kg/m^3", minimum=0.0, default=1.225, description="air density"),
    "sea_state": Field("section", schema=_SEA_STATE, default={},
                       description="waves, current and wave-elevation probes (schema in openfloat/modules/hydro/config.py)"),
}

OUTPUTS = {
    "channels": Field("list", item_kind="str", default=None,
                      description="channels to write (default: all the modules provide)"),
    "figures": Field("bool", default=False,
                     description="with an output folder, also write <name>_report.png (openfloat/viz/run_report.py)"),
    "names": Field("any", default={},
                   description="channel name -> name written in the .out, summary.json and DataFrame where it differs "
                               "(e.g. RtAeroCp: RtFldCp, OpenFAST v5's name)"),
    "unavailable": Field("choice", choices=("error", "warn"), default="error",
                         description="requested channels no module provides: error, or warn (listed once at run start, "
                                     "stored in summary.json, skipped); names match case-insensitively"),
    "outb": Field("bool", default=False,
                  description="with an output folder, also write <name>.outb (OpenFAST's compressed binary format, "
                              "OutFileFmt 2; openfloat/io/outb_file.py)"),
    "t_start": Field("float", "s", minimum=0.0, default=0.0,
                     description="time of the first row written to the .out (OpenFAST TStart); "
                                 "earlier rows are not written"),
}

TOP = {
    "openfloat": Field("int", minimum=1, description="deck format version"),
    "openfast": Field("path", default=None,
                      description="OpenFAST .fst this deck is built on: imported first, then this deck's keys "
                                  "override it (nested mappings key by key; a section with another model "
                                  "replaces it, a section set to null removes it)"),
    "name": Field("str", default="", description="case name"),
    "description": Field("str", default="", description="free text"),
    "simulation": Field("section", schema=SIMULATION, description="time stepping"),
    "environment": Field("section", schema=ENVIRONMENT, default={}, description="site"),
    "outputs": Field("section", schema=OUTPUTS, default={}, description="output channels"),
    "bodies": Field("list", schema=_FREE_BODY, default=[],
                    description="rigid 6-DOF bodies besides the turbine's structure (docs/developer/multibody.md; "
                                "schema in openfloat/modules/structure/free_body_config.py)"),
}


@dataclass
class Deck:
    file: Path
    data: dict          # validated, defaults filled, paths resolved
    lines: dict         # key path -> line
    raw: dict           # the YAML as written
    imported: object = None   # openfast_deck.ImportedDeck when the deck was imported from an OpenFAST .fst
    notes: list = field(default_factory=list)   # what a derived deck changed (e.g. the linearisation's substitutions)

    @property
    def dir(self) -> Path:
        return self.file.parent

    @property
    def name(self) -> str:
        return self.data["name"] or self.file.stem

    def module_sections(self) -> list[str]:
        return [s for s in REGISTRY if s in self.data]


def _path_resolver(deck_file: Path):
    def resolve(value: str, key: str) -> str:
        if value.startswith("{reference}"):
            p = reference_root() / value[len("{reference}"):].lstrip("/\\")
        else:
            p = Path(value)
            if not p.is_absolute():
                p = deck_file.parent / p
        return str(p.resolve())
    return resolve


def load_deck(path: str | Path, overrides: dict | None = None) -> Deck:
    """Read, validate and resolve a deck; ``overrides`` is a nested dict merged over the YAML.
    An OpenFAST ``.fst`` is imported (:mod:`openfloat.io.openfast_deck`) and validated the same way; a
    YAML deck with an ``openfast: CASE.fst`` key takes that imported deck as its base and overrides it
    (:func:`openfloat.io.openfast_deck.fst.import_as_base`)."""
    path = Path(path).resolve()
    if path.suffix.lower() == ".fst":
        from openfloat.io.openfast_deck.fst import load_openfast_deck

        return load_openfast_deck(path, overrides=overrides)
    raw, lines = load_yaml_with_lines(path)
    imported = None
    if isinstance(raw, dict) and "openfast" in raw:     # a YAML deck built on an OpenFAST deck
        from openfloat.io.openfast_deck.fst import import_as_base

        raw, imported = import_as_base(raw, path, lines)
    if overrides:
        raw = merge(copy.deepcopy(raw), overrides)
    deck = validate_deck(raw, path, lines)
    deck.imported = imported
    return deck


def validate_deck(raw: dict, path: Path, lines: dict | None = None) -> Deck:
    lines = lines or {}
    where = Where(str(path), lines)
    resolve = _path_resolver(path)
    if "openfloat" not in raw:
        raise where.error("openfloat", "missing deck version key", expected=f"openfloat: {DECK_VERSION}")
    top_schema = dict(TOP)
    for section in REGISTRY:
        if section in raw:
            sec = raw[section] if isinstance(raw[section], dict) else {}
            default_model = next(iter(REGISTRY[section]))
            model = sec.get("model", default_model)
            cls = module_class(section, model, file=str(path), line=lines.get(f"{section}.model", lines.get(section)))
            schema = {"model": Field("choice", choices=tuple(REGISTRY[section]), default=default_model,
                                     description=f"{section} model")}
            schema.update(cls.config_schema)
            top_schema[section] = Field("section", schema=schema)
    data = validate(raw, top_schema, where, resolve_path=resolve)
    if data["openfloat"] != DECK_VERSION:
        raise where.error("openfloat", "unsupported deck version", data["openfloat"], f"{DECK_VERSION}")
    sim = data["simulation"]
    if sim["t_max"] < sim["dt"]:
        raise where.error("simulation.t_max", "t_max is shorter than one time step", sim["t_max"],
                          f">= dt = {sim['dt']} s")
    _check_output_names(data["outputs"], where)
    if "structure" not in data:
        raise where.error("structure", "missing the structure section", expected="a structure module section")
    return Deck(path, data, lines, raw)


def _check_output_names(outputs: dict, where: Where) -> None:
    """outputs.names must map channel names to non-empty, distinct names without blanks."""
    names = outputs["names"]
    if not isinstance(names, dict):
        raise where.error("outputs.names", "not a mapping", names, "a mapping channel: name written in the .out")
    written = {}
    for k, v in names.items():
        if not isinstance(k, str) or not isinstance(v, str) or not v or any(c.isspace() for c in v):
            raise where.error(f"outputs.names.{k}", "not a channel name", v, "a non-empty name without blanks")
        if v.lower() in written:
            raise where.error(f"outputs.names.{k}", f"'{v}' is also the name of '{written[v.lower()]}'", v,
                              "distinct written names")
        written[v.lower()] = k


def merge(base: dict, over: dict) -> dict:
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            merge(base[k], v)
        else:
            base[k] = v
    return base
