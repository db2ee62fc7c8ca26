"""Band amplitudes (openfloat.analysis.band_amplitude) against closed forms: a sinusoid of amplitude A on a bin
frequency contributes A / sqrt(2) to its band; bands partitioning [0, Nyquist] add in quadrature to the std."""

import numpy as np
import pytest

from openfloat.analysis.band_amplitude import band_amplitudes


def test_sinusoids_fall_in_their_bands():
    t = np.arange(0.0, 200.0, 0.0125)                    # finer than the 0.05 s resampling
    a1, a2, a3 = 3.0, 0.7, 0.2
    x = 5.0 + a1 * np.sin(2 * np.pi * 0.22 * t + 0.3) + a2 * np.cos(2 * np.pi * 1.2 * t) \
        + a3 * np.sin(2 * np.pi * 3.0 * t + 1.0)
    bands = [(0.0, 0.15), (0.15, 0.3), (0.3, 0.7), (0.7, 2.0), (2.0, 10.0)]
    amp = band_amplitudes(t, x, bands, window=(50.0, 150.0))
    # 100 s window: 0.01 Hz bins, 0.22, 1.2 and 3.0 Hz are on bins (no leakage); linear interpolation of a
    # 3 Hz sine sampled at 80 Hz onto 0.05 s steps is exact at the samples
    assert amp[0] == pytest.approx(0.0, abs=1e-9)
    assert amp[1] == pytest.approx(a1 / np.sqrt(2), rel=1e-9)
    assert amp[2] == pytest.approx(0.0, abs=1e-9)
    assert amp[3] == pytest.approx(a2 / np.sqrt(2), rel=1e-9)
    assert amp[4] == pytest.approx(a3 / np.sqrt(2), rel=1e-9)


def test_partition_adds_to_the_standard_deviation():
    rng = np.random.default_rng(3)
    t = 0.05 * np.arange(2001)                            # 0 .. 100 s
    x = np.cumsum(rng.standard_normal(t.size))
    amp = band_amplitudes(t, x, [(0.0, 0.1), (0.1, 1.0), (1.0, 10.01)], window=(0.0, 100.0))
    assert np.sqrt(np.sum(np.square(amp))) == pytest.approx(np.std(x[:2000]), rel=1e-12)   # samples t0 <= t < t1


def test_window_outside_the_record_is_refused():
    t = np.linspace(0.0, 10.0, 201)
    with pytest.raises(ValueError, match="not inside the record"):
        band_amplitudes(t, np.sin(t), [(0.0, 1.0)], window=(5.0, 20.0))
