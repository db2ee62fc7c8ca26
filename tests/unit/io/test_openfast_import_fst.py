"""The OpenFAST .fst importer: switches, module files, environment, provenance, convert, and the errors
of bad decks (each names the file, line, key, value and what is supported; exit status 2, no traceback).

Bad decks are made by copying the complete MIT/NREL TLP OpenFAST deck of ../shared/reference into
tmp_path and editing one line; nothing is simulated here."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from openfloat.core.errors import DeckError
from openfloat.core.paths import reference_root

DECK_DIR = reference_root() / "mit_nrel_tlp" / "openfast_fst"
FST = DECK_DIR / "mit_tlp_still.fst"

pytestmark = pytest.mark.skipif(not FST.is_file(), reason=f"reference OpenFAST deck not found: {FST}")


def _copy_deck(tmp_path: Path) -> Path:
    dst = tmp_path / "deck"
    shutil.copytree(DECK_DIR, dst)
    for p in dst.rglob("*"):
        p.chmod(0o644 if p.is_file() else 0o755)
    return dst / FST.name


def _set(path: Path, key: str, value: str) -> int:
    """Replace the value before ``key`` on its line; returns the 1-based line number."""
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        toks = line.split()
        if len(toks) >= 2 and toks[1] == key:
            lines[i] = f"{value}   {key}   - edited by the test"
            path.write_text("\n".join(lines) + "\n")
            return i + 1
    raise AssertionError(f"{key} not in {path}")


def _cli(args: list[str], capsys) -> tuple[int, str]:
    from openfloat.cli import main

    rc = main(args)
    out = capsys.readouterr()
    return rc, out.out + out.err


def test_imported_deck_validates_and_records_sources():
    from openfloat.io.openfast_deck.fst import import_fst, load_openfast_deck

    imp = import_fst(FST)
    lines = FST.read_text().splitlines()
    # every value taken from the .fst names the line that holds it
    for path, src in imp.record.sources.items():
        if src.file == FST and src.line and src.key.isidentifier():
            assert src.key in lines[src.line - 1], (path, src)
    assert imp.raw["simulation"]["t_max"] == float(re.search(r"^\s*(\S+)\s+TMax", FST.read_text(), re.M).group(1))
    deck = load_openfast_deck(FST)
    for section in ("structure", "aero", "inflow", "servo", "hydro", "mooring"):
        assert section in deck.data, section
    assert deck.imported is not None


def test_unsupported_switch_names_file_line_key_value(tmp_path, capsys):
    fst = _copy_deck(tmp_path)
    line = _set(fst, "CompSub", "1")
    rc, text = _cli(["convert", str(fst), "-o", str(tmp_path / "out")], capsys)
    assert rc == 2
    assert f"{fst}:{line}" in text and "CompSub" in text and "got 1" in text and "SubDyn" in text
    assert "Traceback" not in text


@pytest.mark.parametrize("key,value,match", [("CompElast", "2", "BeamDyn"), ("MHK", "1", "MHK"),
                                             ("MirrorRotor", "True", "MirrorRotor"), ("MSL2SWL", "1.5", "MSL2SWL")])
def test_unsupported_settings_refused(tmp_path, key, value, match):
    from openfloat.io.openfast_deck.fst import import_fst

    fst = _copy_deck(tmp_path)
    line = _set(fst, key, value)
    with pytest.raises(DeckError, match=match) as err:
        import_fst(fst)
    assert err.value.line == line and err.value.key == key


def test_missing_module_file(tmp_path, capsys):
    fst = _copy_deck(tmp_path)
    line = _set(fst, "AeroFile", '"no_such_AeroDyn.dat"')
    rc, text = _cli(["run", str(fst), "-o", str(tmp_path / "out")], capsys)
    assert rc == 2
    assert f"{fst}:{line}" in text and "AeroFile" in text and "no_such_AeroDyn.dat" in text
    assert "not found" in text


def test_switch_that_is_not_a_number(tmp_path):
    from openfloat.io.openfast_deck.fst import import_fst

    fst = _copy_deck(tmp_path)
    line = _set(fst, "CompAero", "two")
    with pytest.raises(DeckError) as err:
        import_fst(fst)
    assert err.value.line == line and err.value.key == "CompAero" and err.value.value == "two"


def test_olaf_wake_refused_with_the_aerodyn_line(tmp_path):
    from openfloat.io.openfast_deck.fst import import_fst

    fst = _copy_deck(tmp_path)
    ad = fst.parent / "NRELOffshrBsline5MW_Onshore_AeroDyn.dat"
    line = _set(ad, "Wake_Mod", "3")
    with pytest.raises(DeckError) as err:
        import_fst(fst)
    assert err.value.file == str(ad) and err.value.line == line and "OLAF" in str(err.value)


def test_negative_tmax_is_an_error_at_its_line(tmp_path):
    from openfloat.io.openfast_deck.fst import import_fst

    fst = _copy_deck(tmp_path)
    line = _set(fst, "TMax", "-5")
    with pytest.raises(DeckError) as err:
        import_fst(fst)
    assert err.value.line == line and err.value.key == "TMax"


def test_schema_error_points_at_the_openfast_line(tmp_path):
    """A value the importer carries over but the schema refuses is reported at its OpenFAST line."""
    from openfloat.io.openfast_deck.fst import load_openfast_deck

    fst = _copy_deck(tmp_path)
    line = _set(fst, "Gravity", "-9.81")
    with pytest.raises(DeckError) as err:
        load_openfast_deck(fst)
    assert err.value.file == str(fst) and err.value.line == line and err.value.key == "Gravity"


def test_unreadable_airfoil_named_at_run(tmp_path, capsys):
    fst = _copy_deck(tmp_path)
    af = fst.parent / "5MW_Baseline" / "Airfoils" / "DU21_A17.dat"
    af.write_text("this is not an airfoil file\n")
    rc, text = _cli(["run", str(fst), "-o", str(tmp_path / "out"), "--tmax", "0.05"], capsys)
    assert rc == 2
    assert "DU21_A17.dat" in text and "Traceback" not in text


def test_windows_separators_and_case_resolved(tmp_path):
    from openfloat.io.openfast_keyfile import openfast_path

    (tmp_path / "Rotor" / "Airfoils").mkdir(parents=True)
    target = tmp_path / "Rotor" / "Airfoils" / "Cylinder_Aerodyn15.dat"
    target.write_text("x")
    here = tmp_path / "case"
    here.mkdir()
    assert openfast_path(r"..\Rotor\Airfoils\Cylinder_Aerodyn15.dat", here) == target
    with pytest.warns(UserWarning, match="without regard to case"):
        assert openfast_path('"../Rotor/Airfoils/Cylinder_AeroDyn15.dat"', here) == target


def test_convert_writes_commented_deck_that_validates_to_the_same_dict(tmp_path):
    import yaml

    from openfloat.io.deck import load_deck
    from openfloat.io.openfast_deck.convert import convert
    from openfloat.io.openfast_deck.fst import import_fst, load_openfast_deck

    imp = import_fst(FST)
    deck_file = convert(imp, tmp_path)
    text = deck_file.read_text()
    assert f"{FST.name}:" in text                       # values commented with their source
    assert (tmp_path / "not_carried_over.txt").is_file()
    assert yaml.safe_load(text) == imp.raw              # the YAML carries exactly the imported values
    a, b = load_deck(deck_file).data, load_openfast_deck(FST).data
    _assert_same(a, b, "")


def _assert_same(a, b, path):
    import numpy as np

    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (path, set(a) ^ set(b))
        for k in a:
            _assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)) and not isinstance(a, str):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        assert np.array_equal(np.asarray(a), np.asarray(b)), path
    else:
        assert a == b, (path, a, b)
