"""Test-wide settings: one BLAS/OpenMP/numba thread (oversubscription made small solves 100x slower)."""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
# Fortran output of a DISCON library (ROSCO's banner and status lines) unbuffered: buffered, libgfortran writes it
# at process exit at its own file offset, over the end of pytest's report when stdout is a file
os.environ.setdefault("GFORTRAN_UNBUFFERED_ALL", "y")

import pathlib  # noqa: E402

import pytest  # noqa: E402

from openfloat.core.paths import reference_path  # noqa: E402

PROJECT_ROOT = pathlib.Path(__file__).resolve().parents[1]


@pytest.fixture
def reference():
    """Path factory into the reference data; skips the test when the data are absent."""

    def _get(*parts: str) -> pathlib.Path:
        path = reference_path(*parts)
        if not path.exists():
            pytest.skip(f"reference data not found: {path} (set OPENFLOAT_REFERENCE)")
        return path

    return _get
