"""The re-solve after a controller sample at a committed step evaluates only what the sample changed.

A controller sample at a step boundary changes the generator torque demand; the glue then re-solves
the committed step. Load modules are functions of (t, their inputs, their states) and do not depend on
the structural accelerations, so the aero, hydro and mooring outputs of the commit evaluation stay
valid, and only the structure (whose torque input changed) needs a new solve. This checks that the
partial re-solve gives the same run as re-evaluating every module, on the flexible land-based NREL
5-MW with the built-in controller (controller_dt defaults to dt: a sample at every committed step).
"""

import numpy as np
import pytest

pytest.importorskip("rosco")

from openfloat.glue.simulation import Simulation  # noqa: E402
from openfloat.simulation import run  # noqa: E402
from pathlib import Path  # noqa: E402

DECK = Path(__file__).resolve().parents[3] / "examples" / "nrel5mw_land.yaml"


def _full_resolve(self, t, y, changed, before):
    return self.rhs(t, y, commit=True)


def test_partial_resolve_equals_full_resolve(monkeypatch):
    over = {"outputs": {"figures": False}}
    partial = run(DECK, t_max=3.0, overrides=over)
    monkeypatch.setattr(Simulation, "_resolve_committed", _full_resolve)
    full = run(DECK, t_max=3.0, overrides=over)
    assert partial.names == full.names
    n_steps = round(3.0 / partial.summary["dt_s"])
    # the controller samples at every step: each re-solve reuses the load modules' outputs
    assert partial.summary["rhs_partial_evaluations"] == n_steps
    assert full.summary["rhs_partial_evaluations"] == 0
    scale = np.maximum(np.abs(full.data).max(axis=0), 1e-12)
    # same trajectories up to the BEM root tolerance (the full re-solve re-runs the BEM from the
    # updated warm start): 1e-9 of each channel's magnitude
    np.testing.assert_array_less(np.abs(partial.data - full.data).max(axis=0) / scale, 1e-9)
