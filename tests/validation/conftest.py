"""Shared, expensive runs of the validation tests (each made once per test session)."""

from __future__ import annotations

import pytest

from openfloat.core.paths import reference_root


@pytest.fixture(scope="session")
def mit_tlp_openfast_run(tmp_path_factory):
    """openfloat's run of the complete MIT/NREL TLP OpenFAST deck (600 s, imported unchanged) and OpenFAST
    v5.0.0's own output of it: (ours, ref) DataFrames. Skips when the reference data are absent."""
    ref_out = reference_root() / "openfast_outputs" / "mit_tlp_still.out"
    fst = reference_root() / "mit_nrel_tlp" / "openfast_fst" / "mit_tlp_still.fst"
    if not ref_out.is_file() or not fst.is_file():
        pytest.skip("OpenFAST reference output or deck not found under ../shared/reference")
    from openfloat.io.out_file import read_out_dataframe
    from openfloat.simulation import run

    out = tmp_path_factory.mktemp("mit_tlp_still")
    result = run(str(fst), outdir=str(out))
    return result.to_dataframe(), read_out_dataframe(str(ref_out))
