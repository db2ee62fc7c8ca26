"""`openfloat convert CASE.fst` writes a deck.yaml that runs to the same result as `openfloat run CASE.fst`:
bit-identical channels (the MIT/NREL TLP OpenFAST deck of ../shared/reference, every module on, 2 s)."""

from __future__ import annotations

import numpy as np
import pytest

from openfloat.core.paths import reference_root

FST = reference_root() / "mit_nrel_tlp" / "openfast_fst" / "mit_tlp_still.fst"


@pytest.mark.skipif(not FST.is_file(), reason=f"reference OpenFAST deck not found: {FST}")
def test_converted_deck_runs_bit_identical(tmp_path, capsys):
    from openfloat.cli import main
    from openfloat.io.out_file import read_out

    assert main(["convert", str(FST), "-o", str(tmp_path / "cv")]) == 0
    yaml_deck = tmp_path / "cv" / f"{FST.stem}.yaml"
    assert main(["run", str(yaml_deck), "-o", str(tmp_path / "a"), "--tmax", "2"]) == 0
    assert main(["run", str(FST), "-o", str(tmp_path / "b"), "--tmax", "2"]) == 0
    capsys.readouterr()
    a, names_a, units_a = read_out(tmp_path / "a" / f"{FST.stem}.out")
    b, names_b, units_b = read_out(tmp_path / "b" / f"{FST.stem}.out")
    assert names_a == names_b and units_a == units_b and len(names_a) > 50
    assert a.shape == b.shape and a.shape[0] > 100
    assert np.array_equal(a, b)
