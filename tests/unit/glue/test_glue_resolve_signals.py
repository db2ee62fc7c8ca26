"""The re-solve after a controller sample re-evaluates a consumer only if a signal it reads changed.

A controller sample at a committed step changes the generator torque; the blade pitch (the actuator's
angle, advanced in update_states) is the same bits as in the commit evaluation, so the aero module,
which reads the pitch, keeps its outputs of the commit evaluation (issue 19: one aero evaluation per
step less). The former rule re-evaluated every consumer of any output of the sampled module. Checked
on the flexible land-based NREL 5-MW with the built-in controller (a sample at every step): the same
run as the former rule, the aero module evaluated once per rhs evaluation that is not a re-solve, and
a consumer whose signal did change (the pitch, forced) evaluated again.
"""

import numpy as np
import pytest

pytest.importorskip("rosco")

from openfloat.glue.simulation import Simulation  # noqa: E402
from openfloat.io.deck import load_deck  # noqa: E402
from pathlib import Path  # noqa: E402

DECK = Path(__file__).resolve().parents[3] / "examples" / "nrel5mw_land.yaml"
T = 2.0


def _former_resolve(self, t, y, changed, before):
    """The rule before issue 19: every array output of a changed module counts as changed."""
    dirty = {key for key, old in before.items()
             if key[0] in changed and np.asarray(self._slot_of[key[0]].y[key[1]]).tobytes() != old}
    keep = set()
    for slot in self.loaders:
        if slot.section in changed or any((producer.section, src) in dirty for _, producer, src in slot.array_links):
            dirty.update((slot.section, name) for name in slot.array_outputs)
        else:
            keep.add(slot.section)
    self.n_partial += bool(keep)
    return self.rhs(t, y, commit=True, keep=frozenset(keep))


def _counted_sim(patch=None):
    sim = Simulation(load_deck(DECK, overrides={"outputs": {"figures": False}}), t_max=T)
    if patch is not None:
        sim._resolve_committed = patch.__get__(sim)
    aero = sim._slot_of["aero"].module
    calls = [0]
    inner = aero.calc_output

    def counted(*a, **k):
        calls[0] += 1
        return inner(*a, **k)
    aero.calc_output = counted
    return sim, calls


def test_resolve_keeps_aero_when_the_pitch_did_not_change():
    sim, calls = _counted_sim()
    new = sim.run()
    old_sim, old_calls = _counted_sim(_former_resolve)
    old = old_sim.run()
    n_steps = round(T / new.summary["dt_s"])
    assert new.summary["rhs_partial_evaluations"] == n_steps          # a sample (and a re-solve) every step
    assert old_calls[0] == old.summary["rhs_evaluations"]            # former: aero in every re-solve too
    assert calls[0] == new.summary["rhs_evaluations"] - n_steps      # now: not in the re-solves
    assert new.names == old.names
    scale = np.maximum(np.abs(old.data).max(axis=0), 1e-12)
    np.testing.assert_array_less(np.abs(new.data - old.data).max(axis=0) / scale, 1e-9)


def test_resolve_evaluates_a_consumer_whose_signal_changed():
    sim, calls = _counted_sim()
    servo = sim._slot_of["servo"]
    inner = servo.module.on_step_committed

    def pitch_step(t, u, y, p, x, w):   # a commit that also moves the pitch output: aero must re-run
        x = inner(t, u, y, p, x, w)
        w.outputs["blade_pitch"][:] += 1e-6
        return x
    servo.module.on_step_committed = pitch_step
    r = sim.run()
    assert calls[0] == r.summary["rhs_evaluations"]
