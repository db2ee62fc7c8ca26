"""Free-decay analysis (openfloat.analysis.free_decay) on synthetic records with known modes.

Every record is a closed-form sum of damped sinusoids x = sum A_k e^{-zeta_k w_k t} cos(w_dk t + p_k)
(w_dk = w_k sqrt(1 - zeta_k^2)), so the expected periods and damping ratios are the generating ones.
"""

import math

import numpy as np
import pytest

from openfloat.analysis.damped_fit import fit_damped_sinusoids
from openfloat.analysis.free_decay import bandpass_decrement, decay_analysis


def record(modes, *, t_max=200.0, dt=0.025, offset=0.0, noise=0.0, seed=1, trend=0.0):
    """t, x for modes [(f_n [Hz], zeta, amplitude, phase [rad]), ...]."""
    t = np.arange(0.0, t_max + dt / 2, dt)
    x = np.full(t.size, offset) + trend * t
    for f, z, a, p in modes:
        w = 2 * math.pi * f
        x += a * np.exp(-z * w * t) * np.cos(w * math.sqrt(1 - z * z) * t + p)
    if noise:
        x += noise * np.random.default_rng(seed).standard_normal(t.size)
    return t, x


def damped_period(f, z):
    return 1.0 / (f * math.sqrt(1 - z * z))


def test_single_mode_log_decrement():
    f, z = 0.05, 0.03
    t, x = record([(f, z, 2.0, 0.0)], t_max=400.0, dt=0.05, offset=0.3)
    r = decay_analysis(t, x)
    assert r.method == "log_decrement" and r.single_mode and r.warnings == ()
    assert r.period_s == pytest.approx(damped_period(f, z), rel=1e-4)
    assert r.damping_ratio == pytest.approx(z, rel=1e-3)
    assert r.equilibrium == pytest.approx(0.3, abs=1e-6)
    assert r.fit_quality > 0.9999


def test_two_mode_beating_least_squares():
    """Two close modes of comparable amplitude beat: the peaks' log decrement is meaningless there;
    the two-mode least-squares fit recovers both damping ratios (1 % noise)."""
    modes = [(0.20, 0.02, 1.0, 0.0), (0.23, 0.01, 0.7, 0.8)]
    t, x = record(modes, t_max=200.0, dt=0.05, noise=0.01)
    r = decay_analysis(t, x)
    assert not r.single_mode and r.method == "least_squares"
    assert any("not a single damped mode" in w for w in r.warnings)
    assert len(r.components) == 2
    # the raw peaks really are misleading here (the test is not trivial)
    assert abs(r.damping_ratio_peaks - 0.02) > 0.05 * 0.02
    got = sorted(r.components, key=lambda c: c["frequency_hz"])
    for c, (f, z, _, _) in zip(got, modes):
        assert c["frequency_hz"] == pytest.approx(f, rel=2e-3)
        assert c["damping_ratio"] == pytest.approx(z, rel=0.05)
    # reported: the mode at the dominant spectral peak (0.23 Hz: less damped, more energy in the record)
    assert r.spectral_peaks[0][0] == pytest.approx(0.23, rel=5e-3)
    assert r.period_s == pytest.approx(damped_period(0.23, 0.01), rel=2e-3)
    assert r.damping_ratio == pytest.approx(0.01, rel=0.05)
    assert r.fit_quality > 0.99


def test_platform_mode_with_coupled_tower_modes_gives_positive_damping():
    """A platform pitch mode with faster, lightly damped coupled modes (the shape of the flexible
    MIT/NREL TLP pitch decay): zero-crossing peaks give a negative decrement, the fit does not."""
    modes = [(0.2224, 0.014, 0.30, 0.0), (0.631, 0.005, 0.07, 2.0), (0.763, 0.006, 0.12, 4.0)]
    t, x = record(modes, t_max=200.0, offset=-0.003)
    r = decay_analysis(t, x)
    assert r.damping_ratio_peaks < 0.0 or abs(r.damping_ratio_peaks - 0.014) > 0.2 * 0.014
    assert r.method == "least_squares"
    assert r.damping_ratio == pytest.approx(0.014, rel=0.05)
    assert r.period_s == pytest.approx(damped_period(0.2224, 0.014), rel=1e-3)
    assert r.equilibrium == pytest.approx(-0.003, abs=1e-5)
    assert not any("negative" in w for w in r.warnings)


def test_growing_record_warns():
    t, x = record([(0.1, -0.005, 1.0, 0.0)], t_max=300.0, dt=0.05)
    r = decay_analysis(t, x)
    assert r.damping_ratio < 0
    assert any("does not decay" in w for w in r.warnings)


def test_drift_is_detected_and_fitted():
    f, z = 0.2, 0.02
    t, x = record([(f, z, 1.0, 0.0)], t_max=100.0, dt=0.05, trend=0.01)
    r = decay_analysis(t, x)
    assert any("drifts" in w for w in r.warnings)
    assert r.method == "least_squares"
    assert r.period_s == pytest.approx(damped_period(f, z), rel=1e-3)
    assert r.damping_ratio == pytest.approx(z, rel=0.05)


def test_bandpass_decrement_separates_well_spaced_modes():
    t, x = record([(0.1, 0.02, 1.0, 0.0), (0.5, 0.01, 0.5, 1.0)], t_max=400.0, dt=0.05)
    period, zeta = bandpass_decrement(t, x, 0.1, 0.03)
    assert period == pytest.approx(damped_period(0.1, 0.02), rel=2e-3)
    assert zeta == pytest.approx(0.02, rel=0.05)


def test_fit_reports_negative_damping_of_growing_component():
    t, x = record([(0.3, 0.01, 1.0, 0.0), (0.45, -0.002, 0.3, 0.0)], t_max=100.0, dt=0.02)
    fit = fit_damped_sinusoids(t, x, [(0.3, 0.02), (0.45, 0.0)])
    assert fit.success and fit.r_squared > 0.999999
    assert fit.components[0].damping_ratio == pytest.approx(0.01, rel=1e-4)
    assert fit.components[1].damping_ratio == pytest.approx(-0.002, rel=1e-3)


def test_exponential_drift_and_too_short_record():
    """A slow non-oscillatory decay under the mode (an overdamped DOF) is flagged as drift and fitted;
    a record with fewer than 1.5 cycles is analysed with a warning instead of failing."""
    t = np.arange(0.0, 30.0, 0.05)
    x = np.exp(-0.05 * t) * np.cos(t) + 0.3 * np.exp(-0.02 * t)
    r = decay_analysis(t, x)
    assert any("drifts" in w for w in r.warnings) and r.method == "least_squares"
    assert r.period_s == pytest.approx(2 * math.pi, rel=1e-3)
    assert r.damping_ratio == pytest.approx(0.05 / math.hypot(1.0, 0.05), rel=0.02)
    short = decay_analysis(t[:120], x[:120])           # 6 s: less than one period
    assert any("fewer than 1.5 cycles" in w for w in short.warnings)
