"""Tower-load spectra of the operating MIT/NREL TLP against OpenFAST v5.0.0's own output of the same deck
(issue 18 item 7; study in docs/theory/tower_load_spectra.md).

The complete OpenFAST deck ../shared/reference/mit_nrel_tlp/openfast_fst/mit_tlp_still.fst (steady 11.4 m/s,
still water, ROSCO, AeroDyn UA_Mod 3) runs unchanged through the importer; over OpenFAST's statistics window
(summary.json: the last 150 s) the TwrBsMyt standard deviation and its band amplitudes in 0.15-0.3 Hz (coupled
platform-pitch/tower mode) and 0.7-2 Hz (6P, 9P) are within 10 % of those of OpenFAST's record. Also the
platform pitch and rotor thrust in the 0.15-0.3 Hz band, whose deficit showed the same cause.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from openfloat.core.paths import reference_root

pytestmark = [pytest.mark.reference, pytest.mark.slow]

REF = reference_root() / "openfast_outputs"
TOL = 0.10


@pytest.fixture(scope="module")
def records(mit_tlp_openfast_run):
    ours, ref = mit_tlp_openfast_run          # tests/validation/conftest.py: one run per session
    window = tuple(json.loads((REF / "summary.json").read_text())["cases"]["mit_tlp_still"]["window_s"])
    return ours, ref, window


def _stats(df, ch, window):
    from openfloat.analysis.band_amplitude import band_amplitudes

    t, x = df["Time"].to_numpy(), df[ch].to_numpy()
    m = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    return float(np.std(x[m])), band_amplitudes(t, x, [(0.15, 0.3), (0.7, 2.0)], window=window)


def test_tower_base_moment_std_and_bands_within_10_percent(records):
    ours, ref, window = records
    s, (b_mode, b_np) = _stats(ours, "TwrBsMyt", window)
    s_ref, (r_mode, r_np) = _stats(ref, "TwrBsMyt", window)
    errors = {"std": s / s_ref - 1, "0.15-0.3 Hz": b_mode / r_mode - 1, "0.7-2 Hz": b_np / r_np - 1}
    assert all(abs(e) <= TOL for e in errors.values()), errors


@pytest.mark.parametrize("channel", ["PtfmPitch", "RotThrust", "TTDspFA"])
def test_coupled_mode_band_within_10_percent(records, channel):
    ours, ref, window = records
    _, (b_mode, _) = _stats(ours, channel, window)
    _, (r_mode, _) = _stats(ref, channel, window)
    assert abs(b_mode / r_mode - 1) <= TOL, (channel, b_mode, r_mode)
