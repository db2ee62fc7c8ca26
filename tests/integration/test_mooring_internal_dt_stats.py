"""Lumped-mass lines at a larger explicit internal step: same statistics as at MoorDyn's 1 ms (issue 19).

The IEA 15-MW VolturnUS-S deck of the rosco package (3 lines x 50 segments, MoorDyn dtM 1 ms) spends
a fifth of its step in the lines: 25 RK2 sub-steps per 0.025 s step. The explicit step may go up to the
stability limit the model computes (stable_dt_line, 3.96 ms here); at 0.9 of it (mooring.dt, the
default when the file gives no dtM) the coupled run's channel statistics are those of the 1 ms run:
mean and standard deviation of every channel that varies within 1e-3 of its standard deviation at
1 ms (measured over 300 s: <= 3e-5 on the platform motions, tensions, power and tower-base moment).
"""

import numpy as np
import pytest

pytest.importorskip("rosco")

from openfloat.io.rosco_data import rosco_test_cases_dir  # noqa: E402
from openfloat.simulation import run  # noqa: E402

pytestmark = [pytest.mark.slow, pytest.mark.turbines]

FST = rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi.fst"
T = 40.0


def _run(dt_lines):
    over = {"outputs": {"figures": False}, "inflow": {"speed": 10.0},
            "servo": {"discon": {"overrides": {"LoggingLevel": 0}}}}
    if dt_lines is not None:
        over["mooring"] = {"dt": dt_lines}
    return run(FST, t_max=T, overrides=over)


def test_stable_internal_step_keeps_the_statistics_of_the_1ms_lines():
    if not FST.is_file():
        pytest.skip(f"rosco IEA-15 UMaineSemi deck not found: {FST}")
    ref = _run(None)                                   # the file's dtM (1 ms)
    assert ref.summary["mooring"]["internal_dt_s"] == pytest.approx(1e-3)
    limit = ref.summary["mooring"]["stability_limit_dt_s"]
    big = _run(0.9 * limit)
    assert big.summary["mooring"]["internal_dt_s"] == pytest.approx(0.9 * limit)
    assert 0.9 * limit > 3e-3                          # >= 3x fewer line evaluations
    assert ref.names == big.names
    a, b = ref.data[:, 1:], big.data[:, 1:]
    std = a.std(axis=0)
    varies = std > 1e-6 * np.abs(a).max(axis=0) + 1e-9   # skip constant / round-off-only channels
    assert varies.sum() > 50
    names = np.array(ref.names[1:])[varies]
    dmean = np.abs(a.mean(axis=0) - b.mean(axis=0))[varies] / std[varies]
    dstd = np.abs(a.std(axis=0) - b.std(axis=0))[varies] / std[varies]
    worst = names[np.argmax(dmean)], names[np.argmax(dstd)]
    assert dmean.max() < 1e-3, f"mean of {worst[0]} moved by {dmean.max():.2e} std"
    assert dstd.max() < 1e-3, f"std of {worst[1]} moved by {dstd.max():.2e} std"
    for ch in ("FAIRTEN1", "PtfmSurge", "PtfmPitch"):
        if ch in ref.names or ch in ref.aliases:
            x, y = ref.channel(ch), big.channel(ch)
            assert abs(x.mean() - y.mean()) < 1e-3 * x.std()
