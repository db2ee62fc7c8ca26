"""Small dense kernels of the input-output solve against numpy."""

import numpy as np

from openfloat.glue.solve import solve_enabled, subtract_congruence


def test_subtract_congruence_equals_numpy_with_zero_columns():
    rng = np.random.default_rng(3)
    n = 22
    J = np.zeros((6, n))
    J[:, :6] = rng.standard_normal((6, 6))
    J[2, 13] = 0.7                      # a sparse column outside the platform block
    A = rng.standard_normal((6, 6))
    M = rng.standard_normal((n, n))
    expected = M - J.T @ A @ J
    subtract_congruence(M, J, A)
    np.testing.assert_allclose(M, expected, rtol=0.0, atol=1e-13)


def test_solve_enabled_leaves_disabled_dofs_at_zero():
    rng = np.random.default_rng(4)
    n = 8
    B = rng.standard_normal((n, n))
    M = B @ B.T + n * np.eye(n)
    f = rng.standard_normal(n)
    enabled = np.array([True, False, True, True, False, True, True, True])
    out = np.empty(n)
    assert solve_enabled(M, f, enabled, np.zeros((n, n + 1)), out)
    idx = np.flatnonzero(enabled)
    np.testing.assert_allclose(out[idx], np.linalg.solve(M[np.ix_(idx, idx)], f[idx]), rtol=1e-12)
    assert np.all(out[~enabled] == 0.0)
