"""ElastoDyn main file -> the deck's ``structure`` section (model ``elastic``).

The elastic structure reads the ElastoDyn main, tower and blade files itself
(:mod:`openfloat.io.elastodyn`), so the deck names the file; what the mapper adds is the check of
the switches openfloat cannot honour and the list of inputs it does not use.
"""

from __future__ import annotations

from .context import FstContext, ModuleFile

# DOF flags with no counterpart in the elastic structure: on -> UnsupportedInput
_UNSUPPORTED_DOFS = {"TeetDOF": "False (teeter needs a two-bladed teetering hub)",
                     "FlapDOF3": "False", "RFrlDOF": "False (no rotor furl)", "TFrlDOF": "False (no tail furl)"}

_IGNORED = {
    "Echo": "echo files are not written",
    "Method": "openfloat integrates the coupled states with its own scheme (simulation.integrator)",
    "DT": "ElastoDyn's own step: openfloat advances the structure with the coupling step",
    "SumPrint": "no .sum file", "OutFile": "channels go to the one .out", "TabDelim": "the .out is tab-delimited",
    "OutFmt": "openfloat's number format", "TStart": "output start is the .fst TStart",
    "DecFact": "output decimation is the .fst DT_Out",
    "BldNd_BladesOut": "no ElastoDyn blade-node outputs", "BldNd_BlOutNd": "no ElastoDyn blade-node outputs",
}


def map_elastodyn(ctx: FstContext, ed: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    rec.put(deck, "structure.model", "elastic", ed.src("EDFile") if ed.has("EDFile") else None)
    rec.put(deck, "structure.elastodyn", str(ed.path), ctx.fst.src("EDFile"))
    for key, supported in _UNSUPPORTED_DOFS.items():
        if ed.has(key) and ed.raw(key) is True:
            raise ed.unsupported(key, True, supported)
    if ed.has("Furling") and ed.raw("Furling") is True:
        raise ed.unsupported("Furling", True, "False (no furling)")
    if ed.has("NumBl") and ed.raw("NumBl") not in (1, 2, 3):
        raise ed.unsupported("NumBl", ed.raw("NumBl"), "1, 2 or 3 blades")
    if ed.has("Gravity"):          # ElastoDyn <= v3 carried gravity itself
        g = ed.raw("Gravity")
        if isinstance(g, (int, float)) and not isinstance(g, bool):
            ctx.gravity = float(g)
            rec.put(deck, "environment.gravity", float(g), ed.src("Gravity"))
    for key, reason in _IGNORED.items():
        if ed.has(key):
            rec.drop(ed.src(key), ed.raw(key), reason, significant=False)
    for gage in ("NTwGages", "NBlGages"):
        if ed.has(gage) and isinstance(ed.raw(gage), int) and ed.raw(gage) > 0:
            rec.note(f"{ed.path.name}: {gage} = {ed.raw(gage)}: strain-gage channels (TwHt*, Spn*) are written "
                     "only where openfloat provides them (see the channel list printed at the start of the run)")
