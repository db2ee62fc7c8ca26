"""static_equilibrium on a model whose forces have a noise floor (as an iterative mooring solve has):
the Newton steps stall above the step tolerance, the best iterate below rtol x the initial residual
is returned; a model that really has no equilibrium still raises."""

from __future__ import annotations

import numpy as np
import pytest

from openfloat.core.errors import DeckError
from openfloat.glue.linearize import static_equilibrium
from tests.unit.glue.test_glue_linearize import K_DIAG, _spring_deck


def _noisy(sim, amplitude_n):
    """Add a dead-band force -a sign(q) [N] to the translations (a force floor such as a solver
    tolerance): Newton then cycles between +-a/K about the equilibrium and its step never drops
    below the step tolerance."""
    rhs = sim.rhs
    n = sim.structure.module.n_dof
    mass = 2.0e6

    def noisy(t, y):
        out = np.array(rhs(t, y), copy=True)
        out[n:n + 3] -= amplitude_n * np.sign(y[:3]) / mass
        return out

    sim.rhs = noisy
    return sim


def test_noise_floor_returns_best_iterate(tmp_path):
    sim = _noisy(_spring_deck(tmp_path, np.diag(K_DIAG), np.zeros((6, 6))), 1.0e-3)
    y0 = np.zeros(12)
    y0[0] = 1.0                                  # 1 m surge: initial residual K11 x 1 m = 1e5 N
    op = static_equilibrium(sim, y0=y0)
    assert abs(op.q[0]) < 1e-6
    assert op.residual <= 1e-6 * 1.0e5


def test_noise_above_rtol_still_raises(tmp_path):
    sim = _noisy(_spring_deck(tmp_path, np.diag(K_DIAG), np.zeros((6, 6))), 1.0e-3)
    y0 = np.zeros(12)
    y0[0] = 1.0
    with pytest.raises(DeckError, match="did not converge"):
        static_equilibrium(sim, y0=y0, rtol=1e-12)
