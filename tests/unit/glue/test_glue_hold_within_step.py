"""simulation.hold_within_step: a held module is evaluated once per committed step only."""

import numpy as np
import pytest
import yaml

from openfloat.analysis.free_decay import decay_analysis
from openfloat.modules.hydro.module import HydroModule
from openfloat.simulation import run
from tests.helpers_decks import oscillator_deck


def test_held_module_evaluated_once_per_step_and_lags_by_one_step(tmp_path, monkeypatch):
    calls = {"n": 0}
    original = HydroModule.calc_output

    def counting(self, *a, **k):
        calls["n"] += 1
        return original(self, *a, **k)

    monkeypatch.setattr(HydroModule, "calc_output", counting)
    m, k, dt = 1.0e6, 4.0e6, 0.005
    path = oscillator_deck(tmp_path, mass=m, k=k, dt=dt, t_max=20.0, integrator="rk4", name="held")
    deck = yaml.safe_load(path.read_text())
    deck["simulation"]["hold_within_step"] = ["hydro"]
    path.write_text(yaml.safe_dump(deck))
    run(path, t_max=dt)                       # init, the pre-run deck checks and one step
    calls_one_step = calls["n"]
    calls["n"] = 0
    res = run(path)
    n_steps = int(round(20.0 / dt))
    assert calls["n"] - calls_one_step == n_steps - 1     # one evaluation per further committed step
    dec = decay_analysis(res.time, res.channel("PtfmHeave"))
    # a spring force held over the step is a lag of ~dt/2: the period stays within 0.1 %
    assert dec.period_s == pytest.approx(2 * np.pi * np.sqrt(m / k), rel=1e-3)
