"""WAMIT full-QTF readers (.12d / .12s): the IEA-15 UMaineSemi files of the rosco package (symmetry, the .12d
diagonal vs the mean drift of our existing drift reader and vs the pressure-integration drift tables of the
WAMIT run's own .out log), round trips of synthetic files (one triangle and both halves), and the
errors on bad files (file, line, value)."""

import numpy as np
import pytest

from openfloat.core.errors import DataFileError
from openfloat.io.wamit import read_wamit_drift
from openfloat.io.wamit_qtf import (diagonal_vs_mean_drift, qtf_kind, qtf_symmetry_error, read_wamit_out_drift,
                                    read_wamit_qtf, write_wamit_qtf)

RHO, G = 1025.0, 9.80665
LOADED = [0, 2, 4]    # surge, heave, pitch: the modes a head sea loads on the symmetric semi


def _iea15_dir():
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir

        d = rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "HydroData"
    except Exception as exc:  # pragma: no cover - depends on the installed rosco package
        pytest.skip(f"rosco test cases not available: {exc}")
    if not (d / "IEA-15-240-RWT-UMaineSemi.12d").is_file():
        pytest.skip(f"IEA-15 UMaineSemi QTF files not found in {d}")
    return d


def test_iea15_difference_qtf_symmetry_and_diagonal_vs_mean_drift():
    d = _iea15_dir()
    q = read_wamit_qtf(d / "IEA-15-240-RWT-UMaineSemi.12d", rho=RHO, g=G)
    assert q.kind == "difference" and q.values.shape == (46, 46, 1, 1, 6)
    assert q.complete and q.mirror_mismatch == 0.0        # WAMIT wrote one triangle (PER1 <= PER2)
    assert np.all(np.diff(q.omega) > 0) and q.headings.tolist() == [0.0]
    err = qtf_symmetry_error(q)
    assert np.all(err[LOADED] < 1e-8), err                # Hermitian, real diagonal (loaded modes)
    # the existing mean-drift reader on the same file (diagonal entries only)
    w, b, D = read_wamit_drift(d / "IEA-15-240-RWT-UMaineSemi.12d", rho=RHO, g=G)
    np.testing.assert_allclose(w, q.omega, rtol=1e-12)
    np.testing.assert_array_equal(q.diagonal().real, D)
    # an independent source: the mean drift (pressure integration) tables of the second-order WAMIT run's log
    out = d / "IEA-15-240-RWT-UMaineSemi_2ndOrder.out.wamit"
    if not out.is_file():
        pytest.skip(f"{out} not found")
    wo, bo, Do = read_wamit_out_drift(out, rho=RHO, g=G)
    np.testing.assert_allclose(wo, q.omega, rtol=5e-5)     # .12d periods have 5 digits, .out 7
    assert bo.tolist() == [0.0]
    for i in LOADED:
        scale = np.abs(q.values[..., i]).max()
        # .out prints 6 digits and the phase to a degree (0 / 180)
        assert np.abs(q.diagonal()[:, 0, i].real - Do[:, 0, i]).max() < 1e-6 * scale, i
    assert np.all(diagonal_vs_mean_drift(q, wo, bo, Do)[LOADED] < 1e-5)
    assert np.all(diagonal_vs_mean_drift(q, w, b, D) == 0.0)
    # short waves push the hull downwave (reflection): positive surge drift above 1 rad/s
    assert np.all(q.diagonal()[q.omega > 1.0, 0, 0].real > 0)


def test_iea15_sum_qtf_symmetry():
    d = _iea15_dir()
    s = read_wamit_qtf(d / "IEA-15-240-RWT-UMaineSemi.12s", rho=RHO, g=G)
    assert s.kind == "sum" and s.complete and s.values.shape == (46, 46, 1, 1, 6)
    np.testing.assert_array_equal(s.values, np.transpose(s.values, (1, 0, 3, 2, 4)))   # symmetric, not conj
    assert np.all(qtf_symmetry_error(s) == 0.0)
    # the sum QTF is complex off and on the diagonal (a 2w load has a phase)
    assert np.abs(s.diagonal()[:, 0, 0].imag).max() > 0.1 * np.abs(s.diagonal()[:, 0, 0]).max()


def _random_qtf(kind, nw=5, nb=2, n=6, seed=0):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(nw, nw, nb, nb, n)) + 1j * rng.normal(size=(nw, nw, nb, nb, n))
    mv = np.transpose(v, (1, 0, 3, 2, 4))
    v = 0.5 * (v + (np.conj(mv) if kind == "difference" else mv))
    return np.linspace(0.3, 1.5, nw), np.deg2rad([0.0, 30.0][:nb]), v * 1e5


@pytest.mark.parametrize("kind,ext", [("difference", ".12d"), ("sum", ".12s")])
@pytest.mark.parametrize("triangle", [True, False])
def test_round_trip_with_ulen_and_symmetry_fill(tmp_path, kind, ext, triangle):
    w, b, v = _random_qtf(kind)
    p = tmp_path / ("f" + ext)
    write_wamit_qtf(p, w, b, v, rho=1000.0, g=9.81, ulen=2.0, triangle=triangle)
    q = read_wamit_qtf(p, rho=1000.0, g=9.81, ulen=2.0)
    assert q.kind == kind and q.complete
    np.testing.assert_allclose(q.omega, w, rtol=1e-9)
    np.testing.assert_allclose(q.headings, b, atol=1e-9)
    np.testing.assert_allclose(q.values, v, rtol=0, atol=1e-8 * np.abs(v).max())
    assert q.mirror_mismatch < 1e-8


def test_ulen_scaling_of_forces_and_moments(tmp_path):
    w, b, v = _random_qtf("difference", nb=1)
    p = tmp_path / "f.12d"
    write_wamit_qtf(p, w, b, v, rho=RHO, g=G, ulen=1.0)
    q1 = read_wamit_qtf(p, rho=RHO, g=G, ulen=1.0)
    q3 = read_wamit_qtf(p, rho=RHO, g=G, ulen=3.0)
    np.testing.assert_allclose(q3.values[..., :3], 3.0 * q1.values[..., :3])     # F = rho g L Fbar
    np.testing.assert_allclose(q3.values[..., 3:], 9.0 * q1.values[..., 3:])     # M = rho g L^2 Fbar


def test_broken_mirror_is_an_error_naming_the_line(tmp_path):
    w, b, v = _random_qtf("difference", nb=1)
    p = tmp_path / "f.12d"
    write_wamit_qtf(p, w, b, v, rho=RHO, g=G, triangle=False)
    lines = p.read_text().splitlines()
    parts = lines[7].split()       # an off-diagonal entry (w1 != w2)
    assert parts[0] != parts[1]
    parts[7] = f"{float(parts[7]) * 1.5 + 1.0:.9E}"
    lines[7] = " ".join(parts)
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(DataFileError) as ei:
        read_wamit_qtf(p, rho=RHO, g=G)
    e = ei.value
    assert e.file == str(p) and e.line is not None and "symmetry" in e.message


def test_bad_files(tmp_path):
    p = tmp_path / "bad.12d"
    p.write_text("10.0 10.0 0.0 0.0 1 1.0 0.0 1.0\n")       # 8 columns
    with pytest.raises(DataFileError) as ei:
        read_wamit_qtf(p)
    assert ei.value.line == 1 and "9" in ei.value.expected
    p.write_text("10.0 10.0 0.0 0.0 1 1.0 0.0 1.0 x\n")
    with pytest.raises(DataFileError, match="non-numeric"):
        read_wamit_qtf(p)
    p.write_text("-1.0 10.0 0.0 0.0 1 1.0 0.0 1.0 0.0\n")
    with pytest.raises(DataFileError) as ei:
        read_wamit_qtf(p)
    assert ei.value.line == 1 and "PER" in ei.value.expected
    with pytest.raises(DataFileError, match="not found"):
        read_wamit_qtf(tmp_path / "missing.12d")
    with pytest.raises(DataFileError) as ei:
        qtf_kind(tmp_path / "x.8")
    assert ".12d" in ei.value.expected


def test_sparse_file_is_reported_incomplete(tmp_path):
    w, b, v = _random_qtf("difference", nb=1)
    p = tmp_path / "f.12d"
    write_wamit_qtf(p, w, b, v)
    lines = [ln for ln in p.read_text().splitlines()]
    p.write_text("\n".join(lines[6:]) + "\n")     # drop the first pair (all 6 modes)
    q = read_wamit_qtf(p)
    assert not q.complete and q.present.sum() == q.present.size - 1
