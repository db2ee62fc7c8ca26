"""OpenFAST importer: AeroDyn's DBEMT_Mod / tau1_const -> aero.dynamic_inflow / aero.dbemt_tau1, with
AeroDyn_IO's legacy logic (v3 WakeMod 2 = DBEMT with DBEMT_Mod, WakeMod 1 = none; v4+ DBEMT_Mod applies
with Wake_Mod 1), and the aero module's own reading of the same file (dynamic_inflow: file) agrees."""

import pytest

from openfloat.modules.aero import dbemt


def test_importer_maps_dbemt_mod(tmp_path):
    """DBEMT_Mod 2 -> dbemt, 1/3 -> dbemt_constant with tau1_const, 0 -> none; v3 WakeMod 2 = DBEMT."""
    from openfloat.io.openfast_deck import aerodyn as imp
    from openfloat.io.openfast_deck.record import ImportRecord

    class _MF:
        def __init__(self, vals):
            self.vals = vals
            self.path = tmp_path / "ad.dat"

        def has(self, k):
            return k in self.vals

        def raw(self, k):
            return self.vals.get(k)

        def src(self, k):
            return ("ad.dat", 1, k)

        def unsupported(self, key, value, supported):
            return ValueError(f"{key}={value}: {supported}")

    cases = [({"Wake_Mod": 1, "DBEMT_Mod": 2, "tau1_const": 4}, "dbemt", None),
             ({"Wake_Mod": 1, "DBEMT_Mod": 1, "tau1_const": 4.5}, "dbemt_constant", 4.5),
             ({"Wake_Mod": 1, "DBEMT_Mod": 3, "tau1_const": 29.03}, "dbemt_constant", 29.03),
             ({"Wake_Mod": 1, "DBEMT_Mod": 0, "tau1_const": 4}, "none", None),
             ({"Wake_Mod": 0, "DBEMT_Mod": 2, "tau1_const": 4}, "none", None),
             ({"WakeMod": 1, "DBEMT_Mod": 2, "tau1_const": 4}, "none", None),
             ({"WakeMod": 2, "DBEMT_Mod": 2, "tau1_const": 4}, "dbemt", None),
             ({"WakeMod": 2, "DBEMT_Mod": 1, "tau1_const": 2.0}, "dbemt_constant", 2.0)]
    for vals, choice, tau in cases:
        deck, rec = {}, ImportRecord()
        wkey = "Wake_Mod" if "Wake_Mod" in vals else "WakeMod"
        imp._map_dbemt(rec, _MF(vals), deck, vals[wkey], wkey)
        assert deck["aero"]["dynamic_inflow"] == choice, vals
        assert deck["aero"].get("dbemt_tau1") == tau, vals
        # an unused tau1_const is listed (no effect), a used one is carried over
        unused = [d for d in rec.dropped if d.source[2] == "tau1_const"]
        assert len(unused) == (0 if tau is not None else 1) and all(not d.significant for d in unused)
        # the module resolves the same model from the file ('file')
        mode = dbemt.dbemt_mode_from_file(wkey, vals[wkey], vals["DBEMT_Mod"])
        assert mode == {"none": 0, "dbemt_constant": 1, "dbemt": 2}[choice]
    with pytest.raises(ValueError, match="tau1_const"):
        imp._map_dbemt(ImportRecord(), _MF({"Wake_Mod": 1, "DBEMT_Mod": 1, "tau1_const": 0}), {}, 1, "Wake_Mod")
