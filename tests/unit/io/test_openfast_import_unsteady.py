"""OpenFAST importer: AeroDyn's UA_Mod 3 (v3: AFAeroMod 2 with UAMod 3) runs with the Beddoes-Leishman dynamics
(aero.unsteady bl), as AeroDyn does; other values keep aero.unsteady 'file' (the aero module's own mapping), and
the importer's choice names the AeroDyn line it came from."""

from openfloat.io.openfast_deck import aerodyn as imp
from openfloat.io.openfast_deck.record import ImportRecord, Source


class _MF:
    def __init__(self, vals, path):
        self.vals = vals
        self.path = path

    def has(self, k):
        return k in self.vals

    def raw(self, k):
        return self.vals.get(k)

    def src(self, k):
        return Source(self.path, 48, k)


def test_ua_mod_3_runs_with_its_dynamics(tmp_path):
    cases = [({"UA_Mod": 3}, "bl"),
             ({"UA_Mod": 0}, None), ({"UA_Mod": 2}, None), ({"UA_Mod": 4}, None), ({"UA_Mod": 6}, None),
             ({"AFAeroMod": 2, "UAMod": 3}, "bl"),       # AeroDyn <= v3
             ({"AFAeroMod": 1, "UAMod": 3}, None),       # v3 steady airfoil model: UAMod unused
             ({}, None)]
    for vals, choice in cases:
        deck, rec = {}, ImportRecord()
        imp._map_unsteady(rec, _MF(vals, tmp_path / "ad.dat"), deck)
        assert deck.get("aero", {}).get("unsteady") == choice, vals
        if choice:
            assert rec.source_of("aero.unsteady").key in ("UA_Mod", "UAMod"), vals


def test_imported_mit_tlp_deck_runs_ua_dynamics():
    """The operating MIT/NREL TLP deck of ../shared/reference (AeroDyn UA_Mod 3) imports with unsteady: bl."""
    import pytest

    from openfloat.core.paths import reference_root
    from openfloat.io.openfast_deck.fst import import_fst

    fst = reference_root() / "mit_nrel_tlp" / "openfast_fst" / "mit_tlp_still.fst"
    if not fst.is_file():
        pytest.skip(f"reference deck not found: {fst}")
    imported = import_fst(fst)
    assert imported.raw["aero"]["unsteady"] == "bl"
    src = imported.record.source_of("aero.unsteady")
    assert src is not None and src.key == "UA_Mod" and "AeroDyn" in src.file.name and src.line == 48
