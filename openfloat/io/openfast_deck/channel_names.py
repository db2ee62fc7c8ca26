"""OpenFAST output-channel names -> openfloat channel names, per OpenFAST module.

OpenFAST channel names are case-insensitive, and several names often denote one quantity
(ElastoDyn's OutListParameters: RotSpeed = LSSTipVxa = LSSTipVxs = LSSTipV). openfloat writes
each quantity under one name (its ChannelSpec in openfloat/modules/*/channels.py); ``ALIASES``
maps every OpenFAST synonym of a quantity openfloat writes, in the same unit, onto that name.
A name that is an openfloat channel itself needs no entry (it maps to itself). AeroDyn v5
renamed the rotor channels RtAero* -> RtFld*; both spellings are accepted.

``OTHER_UNIT`` lists OpenFAST names of quantities openfloat writes under another name *in another
unit*: they are not aliased (the .out would carry OpenFAST's name over a value in other units);
the importer names the openfloat channel in its message instead. (Empty now: the aero module writes
AeroDyn's RtFldFxh/Mxh/Pwr in N, N-m, W next to its RotThrust/RotTorq/RotPwr in kN, kN-m, kW.)

ElastoDyn's RotThrust / RotTorq are the low-speed-shaft loads (structure channels LSShftFxa /
LSShftTq); openfloat's own RotThrust / RotTorq are the aerodynamic ones (aero channels), so the
ElastoDyn names are aliased to the structural channels: an imported deck's .out means what
OpenFAST's does, and YAML decks keep the aerodynamic meaning.

The synonym groups are those of OpenFAST's OutListParameters (as shipped with openfast_io in
FAST_vars_out.py, where synonyms share one description; tests check every entry against it).
Mooring channel aliases come from openfloat/io/openfast_deck/mooring.py
(``MOORING_CHANNEL_ALIASES``) when that module provides them.
"""

from __future__ import annotations

_ED = {
    # platform displacements (ElastoDyn): PtfmTDxi == PtfmSurge, ..., PtfmRDzi == PtfmYaw
    "PtfmTDxi": "PtfmSurge", "PtfmTDyi": "PtfmSway", "PtfmTDzi": "PtfmHeave",
    "PtfmRDxi": "PtfmRoll", "PtfmRDyi": "PtfmPitch", "PtfmRDzi": "PtfmYaw",
    # blade 1 root moments and tip deflections
    "RootMIP1": "RootMxc1", "RootMOoP1": "RootMyc1", "TipDyc1": "IPDefl1",
    # rotor, generator, nacelle
    "LSSTipVxa": "RotSpeed", "LSSTipVxs": "RotSpeed", "LSSTipV": "RotSpeed",
    "HSShftV": "GenSpeed",
    "LSSTipPxa": "Azimuth", "LSSTipPxs": "Azimuth", "LSSTipP": "Azimuth",
    "YawPzn": "NacYaw", "YawPzp": "NacYaw", "NacYawP": "NacYaw", "YawPos": "NacYaw",
    # ElastoDyn's RotTorq is the low-speed-shaft torque (openfloat's LSShftTq); openfloat's RotTorq is
    # the aerodynamic torque (AeroDyn RtFldMxh), so ElastoDyn's name maps to LSShftTq
    "RotTorq": "LSShftTq",
    "LSShftMxa": "LSShftTq", "LSShftMxs": "LSShftTq", "LSSGagMxa": "LSShftTq", "LSSGagMxs": "LSShftTq",
    # ElastoDyn's RotThrust is the low-speed-shaft thrust (openfloat's structural LSShftFxa, rotor weight
    # and inertia included); openfloat's RotThrust is the aerodynamic thrust (AeroDyn RtFldFxh)
    "RotThrust": "LSShftFxa", "LSShftFxs": "LSShftFxa", "LSSGagFxa": "LSShftFxa", "LSSGagFxs": "LSShftFxa",
    # yaw-bearing axial force / yaw moment: the same in the p and n frames; no torsion DOF (zero)
    "YawBrFzn": "YawBrFzp", "YawBrMzn": "YawBrMzp", "YawBrRDzt": "TTDspTwst",
    "LSSGagFya": "LSShftFya", "LSSGagFza": "LSShftFza",
    "LSShftPwr": "RotPwr",
    # tower-top deflection in the tower-base frame
    "YawBrTDxt": "TTDspFA", "YawBrTDyt": "TTDspSS",
}
for _k in (1, 2, 3):
    _ED.update({f"PtchPMzc{_k}": f"BldPitch{_k}", f"PtchPMzb{_k}": f"BldPitch{_k}", f"BlPitch{_k}": f"BldPitch{_k}"})
    _ED.update({f"RootFzb{_k}": f"RootFzc{_k}", f"RootMzb{_k}": f"RootMzc{_k}", f"TipRDzc{_k}": f"TwstDefl{_k}"})
    if _k > 1:
        _ED.update({f"RootMIP{_k}": f"RootMxc{_k}", f"RootMOoP{_k}": f"RootMyc{_k}",
                    f"TipDxc{_k}": f"OoPDefl{_k}", f"TipDyc{_k}": f"IPDefl{_k}"})

ALIASES: dict[str, dict[str, str]] = {
    "ElastoDyn": _ED,
    "BeamDyn": {},
    "AeroDyn": {"RtFldCp": "RtAeroCp", "RtFldCt": "RtAeroCt",   # v5 names of the older RtAero*
                **{f"RtAero{q}": f"RtFld{q}" for q in ("Fxh", "Fyh", "Fzh", "Mxh", "Myh", "Mzh", "Pwr")}},
    "InflowWind": {},
    "ServoDyn": {},
    "SeaState": {},
    "HydroDyn": {},
    "SubDyn": {},
    "MAP": {},
    "MoorDyn": {},
}

# OpenFAST name -> (openfloat channel of the same quantity, its unit, OpenFAST's unit)
OTHER_UNIT: dict[str, dict[str, tuple[str, str, str]]] = {
    "AeroDyn": {},    # RtFldFxh/Mxh/Pwr are aero channels in AeroDyn's units (aero/channels.py)
}

MOORING_LABELS = ("MAP", "MoorDyn", "FEAMooring")


def mooring_aliases() -> dict[str, dict[str, str]]:
    """Hook: ``MOORING_CHANNEL_ALIASES`` of openfloat/io/openfast_deck/mooring.py, per mooring
    module label (a flat {OpenFAST name: openfloat name} applies to every mooring module);
    empty while that module does not provide it."""
    try:
        from openfloat.io.openfast_deck.mooring import MOORING_CHANNEL_ALIASES as table
    except ImportError:
        return {}
    if table and all(isinstance(v, dict) for v in table.values()):
        return {label: dict(v) for label, v in table.items()}
    return {label: dict(table or {}) for label in MOORING_LABELS}


def _lower(table: dict) -> dict:
    return {k.lower(): v for k, v in table.items()}


def openfloat_name(module: str, name: str) -> str:
    """The openfloat channel for OpenFAST output ``name`` of ``module`` (case-insensitive);
    ``name`` itself when it has no alias (an openfloat name, or one no module provides)."""
    table = dict(ALIASES.get(module, {}))
    table.update(mooring_aliases().get(module, {}))
    return _lower(table).get(name.lower(), name)


def other_unit(module: str, name: str) -> tuple[str, str, str] | None:
    """(openfloat channel, its unit, OpenFAST's unit) when openfloat writes ``name``'s quantity
    under another name in another unit, else None."""
    return _lower(OTHER_UNIT.get(module, {})).get(name.lower())


def known_names() -> set[str]:
    """Lower-case OpenFAST names this table knows (aliases, their targets, other-unit names)."""
    out = set()
    for table in list(ALIASES.values()) + list(mooring_aliases().values()):
        out.update(k.lower() for k in table)
        out.update(v.lower() for v in table.values())
    for table in OTHER_UNIT.values():
        out.update(k.lower() for k in table)
    return out
