"""OutList sections of OpenFAST module files -> outputs.channels / names / timing (issue 14).

OutLists of the acceptance decks are compared with openfast_io's reading of the same decks
(fst_vt['outlist']); the alias table with openfast_io's channel list (synonyms share one
description in FAST_vars_out.py); the module order with OpenFAST v5's own .out header; and the
.out openfloat writes is read back with openfast_io's FASTOutputFile.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np
import pytest

from openfloat.core.errors import DataFileError, DeckError
from openfloat.core.paths import reference_root
from openfloat.io.openfast_deck.channel_names import ALIASES, openfloat_name
from openfloat.io.openfast_deck.context import FstContext, ModuleFile
from openfloat.io.openfast_deck.outlist import (OUTPUT_ORDER, map_outputs, read_mooring_outlist, read_nodal_outlist,
                                                read_outlist)
from openfloat.io.rosco_data import rosco_test_cases_dir

FILE_KEYS = {"InflowFile": "InflowWind", "EDFile": "ElastoDyn", "AeroFile": "AeroDyn", "ServoFile": "ServoDyn",
             "SeaStFile": "SeaState", "HydroFile": "HydroDyn", "SubFile": "SubDyn", "MooringFile": "MoorDyn"}


def _ref(rel: str) -> Path:
    p = reference_root() / rel
    if not p.is_file():
        pytest.skip(f"reference deck not found: {p} (shared reference data absent)")
    return p


def _rosco(rel: str) -> Path:
    p = Path(rosco_test_cases_dir()) / rel
    if not p.is_file():
        pytest.skip(f"rosco test case not found: {p}")
    return p


DECKS = {
    "mit_tlp": lambda: _ref("mit_nrel_tlp/openfast_fst/mit_tlp_still.fst"),
    "oc3": lambda: _ref("oc3_hywind/openfast_fst/oc3_hywind_u11p4.fst"),
    "nrel5mw": lambda: _rosco("NREL-5MW/NREL-5MW.fst"),
    "nrel2p8": lambda: _rosco("NREL_2p8_127/NREL-2p8-127.fst"),
    "iea15_umaine": lambda: _rosco("IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst"),
    "dtu10mw_v3": lambda: _ref("dtu10mw_rwt/openfast_v3/2_1SteadyWind10ms/DTU_10MW_RWT.fst"),
}


def _module_files(fst_path: Path) -> list[ModuleFile]:
    fst = ModuleFile.read(fst_path, "fst")
    out = []
    for key, label in FILE_KEYS.items():
        p = fst.path_of(key) if fst.has(key) else None
        if p is not None and p.is_file():
            if label == "MoorDyn" and fst.get("CompMooring", int, 0) != 3:
                continue          # MAP++ file under MooringFile: its outputs are the line flags
            out.append(ModuleFile.read(p, label))
    return out


def _outlists(fst_path: Path):
    lists = []
    for mf in _module_files(fst_path):
        if mf.label == "MoorDyn":
            continue
        lists.append((mf.label, read_outlist(mf)))
        lists.append((mf.label + " nodal", read_nodal_outlist(mf)))
    fst = ModuleFile.read(fst_path, "fst")
    moor = fst.path_of("MooringFile") if fst.has("MooringFile") else None
    if moor is not None and moor.is_file():
        lists.append(("Mooring", read_mooring_outlist(moor)))
    return lists


def _ctx(fst_path: Path) -> FstContext:
    fst = ModuleFile.read(fst_path, "fst")
    return FstContext(fst=fst, dt=fst.get("DT"), t_max=fst.get("TMax"))


@pytest.fixture(scope="module")
def openfast_io_reading():
    """fst_vt of openfast_io for each deck (None where openfast_io cannot read the deck)."""
    pytest.importorskip("openfast_io")
    from openfast_io.FAST_reader import InputReader_OpenFAST
    from openfast_io.FAST_vars_out import FstOutput

    cache = {}

    def read(name):
        if name not in cache:
            path = DECKS[name]()
            rd = InputReader_OpenFAST()
            rd.FAST_InputFile = path.name
            rd.FAST_directory = str(path.parent)
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    rd.execute()
                cache[name] = rd.fst_vt["outlist"]
            except Exception:          # openfast_io reads positionally; v3 layouts defeat it
                cache[name] = None
        return cache[name]
    return read, FstOutput


# ---- reading --------------------------------------------------------------------------------
@pytest.mark.parametrize("deck", ["mit_tlp", "oc3", "nrel5mw", "nrel2p8", "iea15_umaine"])
def test_outlists_match_openfast_io(deck, openfast_io_reading):
    read, defaults = openfast_io_reading
    theirs_all = read(deck)
    if theirs_all is None:
        pytest.skip("openfast_io cannot read this deck")
    for mf in _module_files(DECKS[deck]()):
        main, nodal = [n for n, _ in read_outlist(mf)], [n for n, _ in read_nodal_outlist(mf)]
        pairs = [(main, mf.label), (nodal, mf.label + "_Nodes")]
        if mf.label == "ElastoDyn":                # openfast_io puts ElastoDyn's node list into ElastoDyn's
            pairs = [(main + nodal, "ElastoDyn")]
        for ours, module in pairs:
            theirs = theirs_all.get(module, {})
            assert all(theirs[n] is True for n in ours if n in theirs), (mf.path.name, module)
            # every name openfast_io switched on (beyond its own defaults) is in our list
            extra = {n for n, v in theirs.items() if v is True and defaults.get(module, {}).get(n) is not True}
            assert extra <= set(ours), (mf.path.name, module, sorted(extra - set(ours)))
    assert sum(len(read_outlist(mf)) for mf in _module_files(DECKS[deck]())) > 0


def test_v3_deck_outlists_read_by_keys():
    """The DTU 10-MW v3 deck (Windows separators) that openfast_io's positional reader cannot read."""
    mfs = {mf.label: mf for mf in _module_files(DECKS["dtu10mw_v3"]())}
    assert {"ElastoDyn", "InflowWind", "AeroDyn", "ServoDyn"} <= set(mfs)
    for mf in mfs.values():
        names = [n for n, _ in read_outlist(mf)]
        assert names and all(re.match(r"^[A-Za-z_][\w\[\]]*$", n) for n in names), mf.path.name
        end = next(i for i, line in enumerate(mf.keys.lines) if line.strip()[:3].upper() == "END")
        assert all(src.line <= end for _, src in read_outlist(mf))


def test_map_flags_give_map_channels_per_line_and_repeat():
    """MIT/NREL TLP MAP++ file: one line, flags tension_anch tension_fair, repeated 7 times -> 8 lines,
    each T[i] then T_a[i] (MAP++'s order, not the flags' order)."""
    mf = ModuleFile.read(DECKS["mit_tlp"]().parent / "NRELOffshrBsline5MW_MIT_NREL_TLP_MAP.dat", "MAP")
    names = [n for n, _ in read_mooring_outlist(mf)]
    assert names == [f"{a}[{i}]" for i in range(1, 9) for a in ("T", "T_a")]


def test_moordyn_outputs_match_openfast_io(openfast_io_reading):
    read, _ = openfast_io_reading
    theirs = read("iea15_umaine")
    if theirs is None:
        pytest.skip("openfast_io cannot read this deck")
    fst = DECKS["iea15_umaine"]()
    moor = ModuleFile.read(fst, "fst").path_of("MooringFile")
    ours = [n for n, _ in read_mooring_outlist(moor)]
    assert set(ours) == {n for n, v in theirs["MoorDyn"].items() if v is True}
    ctx = _ctx(fst)
    deck: dict = {}
    map_outputs(ctx, [("Mooring", read_mooring_outlist(moor))], deck)
    assert deck["outputs"]["channels"][:2] == ["FAIRTEN1", "FAIRTEN2"]
    assert deck["outputs"]["names"]["FAIRTEN1"] == "FairTen1"
    assert any(d.value == "Con1fx" and "no openfloat channel" in d.reason for d in ctx.record.dropped)


def test_nodal_lists_are_kept_apart():
    mfs = {mf.label: mf for mf in _module_files(DECKS["iea15_umaine"]())}
    ad = mfs["AeroDyn"]
    main = [n for n, _ in read_outlist(ad)]
    nodal = [n for n, _ in read_nodal_outlist(ad)]
    assert "RtFldCp" in main and "Alpha" not in main
    assert "Alpha" in nodal and "RtFldCp" not in nodal
    assert read_nodal_outlist(mfs["InflowWind"]) == []


def _write(path: Path, body: str) -> Path:
    path.write_text("------- OpenFAST test file -------\ntitle line\n" + body)
    return path


def test_outlist_line_syntax(tmp_path):
    p = _write(tmp_path / "srv.dat", """\
False         SumPrint     - summary
              OutList      - The next line(s) contains a list of output parameters.
"GenPwr, GenTq"   - two names in one quoted string, comma separated
"BlPitchC1 BlPitchC2;BlPitchC3"  ! blank and semicolon separated
RotSpeed   Rotor speed (an unquoted line contributes its first word)

! a comment line
'HSSBrTqC'
END of input file
"NotAChannel"
""")
    names = read_outlist(ModuleFile.read(p, "ServoDyn"))
    assert [n for n, _ in names] == ["GenPwr", "GenTq", "BlPitchC1", "BlPitchC2", "BlPitchC3", "RotSpeed",
                                     "HSSBrTqC"]
    assert [s.line for _, s in names] == [5, 5, 6, 6, 6, 7, 10]


def test_outlist_without_end_names_file_and_line(tmp_path):
    p = _write(tmp_path / "ifw.dat", "              OutList      - list\n\"Wind1VelX\"\n")
    with pytest.raises(DataFileError) as err:
        read_outlist(ModuleFile.read(p, "InflowWind"))
    assert "ifw.dat:3" in str(err.value) and "END" in str(err.value)


# ---- alias table ----------------------------------------------------------------------------
def _openfast_io_descriptions() -> dict:
    """module -> channel -> description, from openfast_io's FAST_vars_out.py (synonyms share one)."""
    pytest.importorskip("openfast_io")
    import importlib.util

    spec = importlib.util.find_spec("openfast_io.FAST_vars_out")
    out: dict = {}
    for line in Path(spec.origin).read_text().splitlines():
        m = re.match(r"^(\w+)\['([^']+)'\]\s*=\s*\w+\s*#\s*(.*)$", line)
        if m:
            out.setdefault(m.group(1), {})[m.group(2)] = m.group(3).strip()
    return out


def test_aliases_are_openfast_synonyms():
    desc = _openfast_io_descriptions()
    n = 0
    for module, table in ALIASES.items():
        for name, ours in table.items():
            d = desc.get(module, {})
            assert name in d and ours in d, (module, name, ours)
            assert d[name] == d[ours], (module, name, ours)
            n += 1
    assert n > 30


def test_alias_lookup_is_case_insensitive():
    assert openfloat_name("ElastoDyn", "lsstipvxa") == "RotSpeed"
    assert openfloat_name("ElastoDyn", "HSSHFTV") == "GenSpeed"
    assert openfloat_name("AeroDyn", "RtFldCp") == "RtAeroCp"
    assert openfloat_name("AeroDyn", "RtAeroCp") == "RtAeroCp"
    assert openfloat_name("HydroDyn", "Wave1Elev") == "Wave1Elev"
    assert openfloat_name("ElastoDyn", "RotTorq") == "LSShftTq"     # ElastoDyn's is the shaft torque


# ---- mapping --------------------------------------------------------------------------------
def test_channel_order_follows_openfast_out_header():
    """Our written names, in order, contain the v5 .out header of the same deck in the same order."""
    out = _ref("openfast_outputs/mit_tlp_still.out")
    header = out.read_text().splitlines()[6].split()
    fst = DECKS["mit_tlp"]()
    ctx = _ctx(fst)
    deck: dict = {}
    map_outputs(ctx, list(reversed(_outlists(fst))), deck)      # order of the argument does not matter
    o = deck["outputs"]
    written = [o.get("names", {}).get(c, c) for c in o["channels"]]
    expected = header[1:]                                             # incl. MAP++'s T[i] (line flags)
    pos = [written.index(h) for h in expected]
    assert pos == sorted(pos)
    assert OUTPUT_ORDER.index("InflowWind") < OUTPUT_ORDER.index("ElastoDyn")
    assert o["unavailable"] == "warn"


def _synthetic_deck(tmp_path: Path, *, dt_out="default", tstart=0.0, fmt=1, ed_extra="", ad_lines=""):
    fst = _write(tmp_path / "case.fst", f"""\
       600   TMax      - Total run time (s)
    0.0125   DT        - time step (s)
{dt_out}     DT_Out    - Time step for tabular output (s)
{tstart}     TStart    - Time to begin tabular output (s)
         {fmt}   OutFileFmt - Format {{1: text, 2: binary, 3: both}}
True         TabDelim  - tabs
"ES10.3E2"   OutFmt    - format
""")
    ed = _write(tmp_path / "ed.dat", f"""\
              OutList     - list
"PtfmTDzi, LSSTipVxa"
"rotspeed"
"-TwrBsMyt"
"TwrBsMyT"
{ed_extra}
END of OutList section
""")
    ifw = _write(tmp_path / "ifw.dat", "              OutList      - list\n\"Wind1VelX\"\nEND\n")
    ad = _write(tmp_path / "ad.dat",
                f"              OutList      - list\n\"RtFldCp\"\n\"RtAeroCt\"\n\"RtFldFxh\"\n{ad_lines}END\n")
    return fst, {"ElastoDyn": ed, "InflowWind": ifw, "AeroDyn": ad}


def _map(tmp_path, **kw):
    fst, files = _synthetic_deck(tmp_path, **kw)
    ctx = _ctx(fst)
    lists = [(label, read_outlist(ModuleFile.read(p, label))) for label, p in files.items()]
    deck: dict = {}
    map_outputs(ctx, lists, deck)
    return ctx, deck


def test_map_outputs_aliases_names_and_drops(tmp_path, monkeypatch):
    from openfloat.io.openfast_deck import channel_names

    # a quantity written under another name in another unit (the mechanism, whatever the table holds)
    monkeypatch.setitem(channel_names.OTHER_UNIT, "AeroDyn", {"RtFldFxh": ("RotThrust", "kN", "N")})
    ctx, deck = _map(tmp_path)
    o = deck["outputs"]
    assert o["channels"] == ["Wind1VelX", "PtfmHeave", "RotSpeed", "TwrBsMyt", "RtAeroCp", "RtAeroCt"]
    assert o["names"] == {"PtfmHeave": "PtfmTDzi", "RotSpeed": "LSSTipVxa", "TwrBsMyt": "TwrBsMyT",
                          "RtAeroCp": "RtFldCp"}
    assert o["unavailable"] == "warn"
    reasons = {d.value: d.reason for d in ctx.record.dropped}
    assert "same openfloat channel 'RotSpeed'" in reasons["rotspeed"]
    assert "negated" in reasons["-TwrBsMyt"] and "'TwrBsMyt'" in reasons["-TwrBsMyt"]
    assert "'RotThrust' in kN" in reasons["RtFldFxh"]
    assert "%.7E" in reasons["ES10.3E2"]
    src = ctx.record.sources["outputs.channels[1]"]
    assert src.file.name == "ed.dat" and src.line == 4
    assert "simulation" not in deck and "t_start" not in o


def test_dt_out_whole_multiple_and_tstart(tmp_path):
    ctx, deck = _map(tmp_path, dt_out="0.05", tstart=100.0)
    assert deck["simulation"]["output_every"] == 4
    assert deck["outputs"]["t_start"] == 100.0
    assert ctx.record.sources["simulation.output_every"].key == "DT_Out"


@pytest.mark.parametrize("dt_out", ["0.03", "0.005"])
def test_dt_out_not_a_multiple_is_a_clear_error(tmp_path, dt_out):
    with pytest.raises(DataFileError) as err:
        _map(tmp_path, dt_out=dt_out)
    msg = str(err.value)
    assert "case.fst:5" in msg and "DT_Out" in msg and dt_out in msg and "multiple of DT = 0.0125" in msg


def test_tstart_beyond_tmax_is_an_error(tmp_path):
    with pytest.raises(DataFileError, match="TStart"):
        _map(tmp_path, tstart=700.0)


def test_binary_output_format_writes_outb_and_is_announced(tmp_path):
    ctx, deck = _map(tmp_path, fmt=2)
    assert deck["outputs"]["outb"] is True
    assert any("OutFileFmt 2" in s and "text .out" in s for s in ctx.record.substitutions)
    one = tmp_path / "one"
    one.mkdir()
    ctx, deck = _map(one, fmt=1)
    assert "outb" not in deck["outputs"] and not ctx.record.substitutions
    bad = tmp_path / "bad"
    bad.mkdir()
    with pytest.raises(DeckError, match="OutFileFmt"):
        _map(bad, fmt=7)


# ---- the run: names written, unavailable channels, TStart rows, openfast_io reads the .out ----
def _osc(tmp_path, name="osc"):
    from tests.helpers_decks import oscillator_deck

    return oscillator_deck(tmp_path, dt=0.01, t_max=0.5, name=name)


def test_run_writes_openfast_names_readable_by_openfast_io(tmp_path):
    pytest.importorskip("openfast_io")
    from openfast_io.FAST_output_reader import FASTOutputFile

    from openfloat.simulation import run

    over = {"outputs": {"channels": ["PtfmHeave", "ptfmsurge", "HydroFzi", "NoSuchChannel", "PtfmRoll"],
                        "names": {"PtfmHeave": "PtfmTDzi", "PtfmRoll": "PtfmRDxi"},
                        "unavailable": "warn", "t_start": 0.2},
            "simulation": {"output_every": 2}}
    with pytest.warns(UserWarning, match="NoSuchChannel") as rec:
        res = run(_osc(tmp_path), outdir=tmp_path / "out", overrides=over)
    assert sum("NoSuchChannel" in str(w.message) for w in rec) == 1            # listed once
    assert res.names == ["Time", "PtfmTDzi", "PtfmSurge", "HydroFzi", "PtfmRDxi"]
    assert res.summary["unavailable_channels"] == ["NoSuchChannel"]
    assert set(res.summary["channels"]) == set(res.names)
    assert list(res.to_dataframe().columns) == res.names
    np.testing.assert_array_equal(res.channel("PtfmHeave"), res.channel("PtfmTDzi"))
    of = FASTOutputFile(str(tmp_path / "out" / "osc.out"))
    assert list(of.info["attribute_names"]) == res.names
    assert list(of.info["attribute_units"]) == ["s", "m", "m", "N", "deg"]
    keep = res.time >= 0.2 - 1e-9                      # OpenFAST: rows at t >= TStart
    assert of.data.shape == (int(keep.sum()), 5) and of.data[0, 0] == pytest.approx(0.2)
    np.testing.assert_allclose(of.data, res.data[keep], rtol=1e-6, atol=1e-12)
    assert np.all(np.diff(of.data[:, 0]) == pytest.approx(0.02))


def test_run_unavailable_error_is_default(tmp_path):
    from openfloat.simulation import run

    with pytest.raises(DeckError, match="NoSuchChannel"):
        run(_osc(tmp_path, "err"), overrides={"outputs": {"channels": ["PtfmHeave", "NoSuchChannel"]}})


def test_written_names_must_be_distinct(tmp_path):
    from openfloat.io.deck import load_deck

    with pytest.raises(DeckError, match="outputs.names"):
        load_deck(_osc(tmp_path, "dup"), overrides={"outputs": {"names": {"PtfmHeave": "X", "PtfmSurge": "x"}}})


def test_written_name_of_another_channel_is_an_error(tmp_path):
    from openfloat.simulation import run

    with pytest.raises(DeckError, match="outputs.names"):
        run(_osc(tmp_path, "clash"), overrides={"outputs": {"channels": ["PtfmHeave", "PtfmSurge"],
                                                            "names": {"PtfmHeave": "PtfmSurge"}}})


def test_written_name_differing_only_in_case_from_its_own_channel_is_allowed(tmp_path):
    """MoorDyn's OUTPUTS 'FairTen1' for openfloat's FAIRTEN1 (the rosco IEA-15 UMaineSemi deck) is a rename
    of the channel to its own name in another case, not a clash with another channel."""
    from openfloat.simulation import run

    r = run(_osc(tmp_path, "case"), t_max=0.1, overrides={"outputs": {"channels": ["PtfmHeave", "PtfmSurge"],
                                                                      "names": {"PtfmHeave": "PTFMHEAVE"}}})
    assert "PTFMHEAVE" in r.to_dataframe().columns


def test_imported_outlist_run_matches_openfast_header(tmp_path):
    """NREL-5MW.fst's OutLists mapped and run (0.2 s of examples/nrel5mw_land.yaml): the .out that
    openfast_io reads back has OpenFAST v5's channel names and units of the same deck, in its order."""
    pytest.importorskip("openfast_io")
    import json

    from openfast_io.FAST_output_reader import FASTOutputFile

    from openfloat.simulation import run

    ref = _ref("openfast_outputs/rosco_nrel5mw_land.out").read_text().splitlines()
    ref_names, ref_units = ref[6].split(), [u.strip("()") for u in ref[7].split()]
    fst = DECKS["nrel5mw"]()
    ctx = _ctx(fst)
    imported: dict = {}
    map_outputs(ctx, _outlists(fst), imported)
    example = Path(__file__).resolve().parents[3] / "examples" / "nrel5mw_land.yaml"
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        res = run(example, outdir=tmp_path, t_max=0.2, overrides={"outputs": imported["outputs"]})
    listed = [w for w in rec if "no module provides" in str(w.message)]
    assert len(listed) == (1 if res.summary.get("unavailable_channels") else 0)      # listed once
    of = FASTOutputFile(str(tmp_path / "nrel5mw_land.out"))
    names, units = list(of.info["attribute_names"]), list(of.info["attribute_units"])
    assert names == res.names and "RtFldCp" in names and "RtAeroCp" not in names
    missing = set(res.summary.get("unavailable_channels", []))
    o = imported["outputs"]
    asked = {o.get("names", {}).get(c, c) for c in o["channels"]}
    assert missing == asked - set(names)
    expected = [n for n in ref_names if n not in missing]
    assert len(expected) >= len(ref_names) - 2
    pos = [names.index(n) for n in expected]
    assert pos == sorted(pos)
    for n in expected:
        assert units[names.index(n)] == ref_units[ref_names.index(n)], n
    np.testing.assert_allclose(of.data, res.data, rtol=1e-6, atol=1e-9)
    np.testing.assert_array_equal(res.channel("LSShftTq"), res.channel("RotTorq"))  # ElastoDyn's RotTorq
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert "RtFldCp" in summary["channels"]
    # (none left once every ElastoDyn/AeroDyn channel of the deck is provided)
    assert summary.get("unavailable_channels") == res.summary.get("unavailable_channels")


def test_outb_written_and_read_back_by_openfast_io(tmp_path):
    """outputs.outb: OpenFAST's compressed .outb, read by openfast_io: names, units, times exact,
    values within the int16 packing step (range / 65535) of each channel."""
    pytest.importorskip("openfast_io")
    from openfast_io.FAST_output_reader import FASTOutputFile

    from openfloat.simulation import run

    over = {"outputs": {"channels": ["PtfmHeave", "PtfmTVzi", "HydroFzi", "PtfmSurge"], "outb": True,
                        "names": {"PtfmTVzi": "PtfmTVzi_long_name"}, "t_start": 0.1}}
    res = run(_osc(tmp_path, "bin"), outdir=tmp_path / "out", overrides=over)
    of = FASTOutputFile(str(tmp_path / "out" / "bin.outb"))
    assert list(of.info["attribute_names"]) == res.names
    assert list(of.info["attribute_units"]) == res.units
    keep = res.data[res.time >= 0.1 - 1e-9]
    assert of.data.shape == keep.shape
    np.testing.assert_allclose(of.data[:, 0], keep[:, 0], rtol=0, atol=1e-12)
    step = (keep.max(axis=0) - keep.min(axis=0)) / 65535.0
    err = np.abs(of.data - keep)
    assert np.all(err[:, 1:] <= 0.51 * step[1:] + 1e-6 * np.abs(keep[:, 1:]).max(axis=0) + 1e-12)
    assert np.all(of.data[:, 4] == keep[:, 4])          # a constant channel (no surge) is exact


def test_imported_tlp_deck_out_header_and_first_row_match_openfast(tmp_path):
    """mit_tlp_still.fst through the whole importer and 0.1 s of run: every channel of OpenFAST v5's
    .out of the same deck that openfloat provides is written under OpenFAST's name, in OpenFAST's
    order, with its unit; the initial-condition channels agree at t = 0."""
    from openfloat.io.openfast_deck.fst import load_openfast_deck
    from openfloat.io.out_file import read_out
    from openfloat.simulation import run

    ref_path = _ref("openfast_outputs/mit_tlp_still.out")
    ref_data, ref_names, ref_units = read_out(ref_path)
    deck = load_openfast_deck(DECKS["mit_tlp"]())
    assert deck.data["outputs"]["unavailable"] == "warn"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = run(deck, t_max=0.1, outdir=tmp_path)
    data, names, units = read_out(tmp_path / "mit_tlp_still.out")
    assert names == res.names
    common = [n for n in ref_names if n in names]
    assert len(common) >= len(ref_names) - 2
    assert [names.index(n) for n in common] == sorted(names.index(n) for n in common)
    for n in common:
        assert units[names.index(n)] == ref_units[ref_names.index(n)].strip("[]()"), n
    initial = ["Wind1VelX", "BldPitch1", "RotSpeed", "GenSpeed", "PtfmSurge", "PtfmSway", "PtfmHeave",
               "PtfmRoll", "PtfmPitch", "PtfmYaw", "Wave1Elev"] + [f"T[{i}]" for i in range(1, 9)]
    for n in initial:
        assert data[0, names.index(n)] == pytest.approx(ref_data[0, ref_names.index(n)], rel=1e-3, abs=1e-9), n


def test_aerodyn_blade_node_outputs_map_to_node_channels(tmp_path):
    """AeroDyn B<b>N<k><q> (k-th of BlOutNd) and the blade-node list (BldNd_BladesOut blades, every
    node of NumBlNds) -> aero.node_channels AB<b>N<nnn><q>, written under AeroDyn's names."""
    fst, _ = _synthetic_deck(tmp_path)
    _write(tmp_path / "blade.dat", "        4   NumBlNds   - Number of blade nodes (-)\n")
    ad = _write(tmp_path / "ad15.dat", """\
"blade.dat"   ADBlFile(1)  - blade file
          2   NBlOuts      - Number of blade node outputs [0 - 9] (-)
          1,  3  BlOutNd   - Blade nodes whose values will be output  (-)
              OutList      - list
"B1N2Alpha"
"B2N1Cl"
"B1N3Alpha"
"B1N1Vindx"
END
====== Outputs for all blade stations =====
          2   BldNd_BladesOut     - Number of blades to output all node information at
"All"         BldNd_BlOutNd       - all
              OutList             - list
AxInd
Vindx
END
""")
    ctx = _ctx(fst)
    deck: dict = {"aero": {}}
    map_outputs(ctx, [("AeroDyn", read_outlist(ModuleFile.read(ad, "AeroDyn")))], deck)
    o = deck["outputs"]
    nodal = [f"AB{b}N{j:03d}AxInd" for b in (1, 2) for j in range(1, 5)]
    assert o["channels"][:2] == ["AB1N003Alpha", "AB2N001Cl"]
    assert o["channels"][2] == "B1N3Alpha" and o["channels"][3] == "B1N1Vindx"   # k > NBlOuts / no quantity
    assert o["channels"][4:] == nodal
    assert o["names"]["AB1N003Alpha"] == "B1N2Alpha" and "AB1N001AxInd" not in o["names"]
    assert deck["aero"]["node_channels"] == ["AB1N003Alpha", "AB2N001Cl"] + nodal
    assert any(d.value == "Vindx" and "no openfloat counterpart" in d.reason for d in ctx.record.dropped)


def test_hydrodyn_outswtch_1_lists_are_not_in_the_main_out(tmp_path):
    fst, _ = _synthetic_deck(tmp_path)
    hd = _write(tmp_path / "hd.dat", """\
             1   OutSwtch       - Output requested channels to: [1=Hydrodyn.out, 2=GlueCode.out, 3=both files]
---------------------- OUTPUT CHANNELS -----------------------------------------
HydroFxi
HydroFzi
END of output channels and end of file.
""")
    ctx = _ctx(fst)
    deck: dict = {}
    map_outputs(ctx, [("HydroDyn", read_outlist(ModuleFile.read(hd, "HydroDyn")))], deck)
    assert deck["outputs"]["channels"] == []
    assert [d.value for d in ctx.record.dropped if "OutSwtch = 1" in d.reason] == ["HydroFxi", "HydroFzi"]
