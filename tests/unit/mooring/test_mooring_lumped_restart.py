"""Checkpoint/restart with dynamic lumped-mass lines: the line state (node positions/velocities, the
state at the start of the step, failure flags) lives in the module's States, so a run restarted from a
checkpoint reproduces the uninterrupted run; the same with a line released before the checkpoint."""

from pathlib import Path

import numpy as np
import pytest

from openfloat.core.paths import reference_path
from openfloat.simulation import run

DECK = Path(__file__).resolve().parents[3] / "validation" / "oc3_hywind" / "deck_rigid.yaml"


@pytest.fixture(scope="module")
def deck():
    if not reference_path("oc3_hywind").exists():
        pytest.skip("OC3-Hywind reference data not found (OPENFLOAT_REFERENCE)")
    return DECK


def _over(failures=()):
    return {"structure": {"initial": {"surge": 5.0, "pitch": 1.0}},
            "simulation": {"dt": 0.05},
            "mooring": {"model": "lumped_mass", "n_segments": 10, "dt": 2e-3, "initial_settle": 2.0,
                        "failures": list(failures)}}


@pytest.mark.parametrize("failures", [(), ({"line": 2, "time": 1.0, "end": "B"},)], ids=["intact", "line2_breaks"])
def test_restart_reproduces_uninterrupted_lumped_mass_run(tmp_path, deck, failures):
    over = _over(failures)
    T = 4.0
    full = run(deck, t_max=T, overrides=over)
    first = run(deck, t_max=T, overrides=over, outdir=tmp_path / "a", checkpoint_every=2.0)
    ck = tmp_path / "a" / f"{deck.stem}.chkp"
    assert ck.is_file()
    resumed = run(deck, t_max=T, overrides=over, outdir=tmp_path / "b", restart=ck)
    np.testing.assert_array_equal(first.data, full.data)
    assert resumed.data.shape == full.data.shape
    # the lines moved between checkpoint and end (otherwise the comparison would be empty)
    j = full.names.index("FAIRTEN1")
    k = full.data[:, 0] > 2.0
    assert np.ptp(full.data[k, j]) > 1e3
    np.testing.assert_array_equal(resumed.data, full.data)
    if failures:
        j2 = full.names.index("FAIRTEN2")
        assert np.all(resumed.data[k, j2] == 0.0)        # released line carries no fairlead tension
        assert resumed.summary["mooring"]["lines"][1]["broken"]   # restored event state
