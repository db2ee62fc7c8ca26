"""Second-order wave loads from full QTFs (second_order.py) and their wiring in the hydro module.

Checks: a QTF that is zero off the diagonal gives exactly the mean drift sum_j a_j^2 D_j; Newman's QTF built
from the diagonal of a full QTF gives drift.py's NewmanDrift load to round-off (arithmetic and geometric,
synthetic and IEA-15 .12d); a bichromatic wave gives difference- and sum-frequency loads with the amplitudes
and phases of the QTF entries (closed form, WAMIT convention); cut-offs; several headings and frequencies off
a grid against the direct double sum; the module adds the precomputed series (ramp^2) and maps the old
hydro.drift keys; bad decks name their key.
"""

import math

import numpy as np
import pytest

from openfloat.core.contract import Context
from openfloat.core.errors import DeckError
from openfloat.core.mesh import MotionMesh
from openfloat.core.schema import Where, validate
from openfloat.modules.hydro.drift import NewmanDrift, mean_drift
from openfloat.modules.hydro.excitation import interpolate_transfer
from openfloat.modules.hydro.second_order import (SecondOrderLoads, newman_qtf, qtf_on_components,
                                                  second_order_direct)
from openfloat.modules.hydro.waves import irregular_waves

RHO, G = 1025.0, 9.80665
ZERO = np.zeros(1)


def _sea(duration=300.0, omega_min=0.3, omega_max=1.9, seed=4):
    return irregular_waves(lambda w: 1.5 * np.exp(-(w - 0.8) ** 2 / 0.05), duration=duration,
                           omega_max=omega_max, omega_min=omega_min, seed=seed)


def _hermitian(nw, nb, n=6, seed=0, kind="difference"):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(nw, nw, nb, nb, n)) + 1j * rng.normal(size=(nw, nw, nb, nb, n))
    mv = np.transpose(v, (1, 0, 3, 2, 4))
    v = 0.5 * (v + (np.conj(mv) if kind == "difference" else mv))
    return v * 1e4


def _build(wv, **kw):
    kw.setdefault("dt", 0.1)
    kw.setdefault("t_max", 100.0)
    return SecondOrderLoads.from_components(omega=wv.omega, amplitude=wv.amplitude, phase=wv.phase,
                                            heading=wv.heading, wavenumber=wv.k, **kw)


def test_diagonal_only_qtf_gives_exactly_the_mean_drift():
    wv = _sea()
    wt = wv.omega.copy()                       # table nodes = the components: no interpolation leakage
    D = np.random.default_rng(1).normal(size=(wt.size, 1, 6)) * 1e5
    Q = np.zeros((wt.size, wt.size, 1, 1, 6), complex)
    Q[np.arange(wt.size), np.arange(wt.size), 0, 0] = D[:, 0]
    L = _build(wv, diff=(wt, ZERO, Q), rest_xy=(12.0, -5.0))
    Fm = mean_drift(wt, ZERO, D, omega=wv.omega, amplitude=wv.amplitude, heading=wv.heading)
    assert L.wrap and L.series.shape == (L.info["samples"], 6)
    np.testing.assert_allclose(L.series, np.broadcast_to(Fm, L.series.shape), rtol=0, atol=1e-13 * np.abs(Fm).max())
    np.testing.assert_allclose(L.mean, Fm, rtol=1e-13)
    np.testing.assert_allclose(L.force(37.123), Fm, rtol=1e-13)


@pytest.mark.parametrize("form", ["arithmetic", "geometric"])
def test_newman_from_the_diagonal_of_a_full_qtf_matches_newman_drift(form):
    wv = _sea()
    wt = np.linspace(0.25, 2.0, 15)
    Qfull = _hermitian(wt.size, 1)
    D = Qfull[np.arange(wt.size), np.arange(wt.size)][:, :, 0].real      # (n_w, 1, 6) mean drift table
    rest = (8.0, 3.0)
    nd = NewmanDrift.from_components(wt, ZERO, D, omega=wv.omega, amplitude=wv.amplitude, phase=wv.phase,
                                     heading=wv.heading, wavenumber=wv.k, method=form)
    Dc = interpolate_transfer(wt, ZERO, D, wv.omega, wv.heading, below="zero", what="drift")
    L = _build(wv, diff=newman_qtf(Dc, form), rest_xy=rest)
    t = np.arange(L.series.shape[0]) * L.dt
    ref = np.array([nd.force(ti, *rest) for ti in t])
    assert np.abs(L.series - ref).max() < 1e-12 * np.abs(ref).max()
    # and the full QTF differs from Newman's (the off-diagonal terms Newman drops)
    Lf = _build(wv, diff=(wt, ZERO, Qfull), rest_xy=rest)
    assert np.abs(Lf.series - ref).max() > 0.1 * np.abs(ref).max()


def test_newman_from_the_iea15_qtf_diagonal_matches_newman_drift():
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir

        p = (rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "HydroData"
             / "IEA-15-240-RWT-UMaineSemi.12d")
    except Exception as exc:  # pragma: no cover
        pytest.skip(f"rosco test cases not available: {exc}")
    if not p.is_file():
        pytest.skip(f"{p} not found")
    from openfloat.io.wamit import read_wamit_drift
    from openfloat.io.wamit_qtf import read_wamit_qtf

    q = read_wamit_qtf(p, rho=RHO, g=G)
    wd, bd, D = read_wamit_drift(p, rho=RHO, g=G)
    wv = _sea(duration=400.0, omega_min=0.26, omega_max=2.4)
    nd = NewmanDrift.from_components(wd, bd, D, omega=wv.omega, amplitude=wv.amplitude, phase=wv.phase,
                                     heading=wv.heading, wavenumber=wv.k, method="geometric")
    # the full QTF's diagonal table, interpolated along the diagonal (Newman's D(w))
    Dc = interpolate_transfer(q.omega, q.headings, q.diagonal().real, wv.omega, wv.heading, below="zero",
                              what="drift")
    L = _build(wv, diff=newman_qtf(Dc, "geometric"))
    t = np.arange(L.series.shape[0]) * L.dt
    ref = np.array([nd.force(ti) for ti in t])
    for i in (0, 2, 4):
        assert np.abs(L.series[:, i] - ref[:, i]).max() < 1e-11 * np.abs(ref[:, i]).max()


def _bichromatic(heading_deg=30.0):
    w = np.array([0.9, 0.6])            # multiples of 0.3 rad/s: a repeat period of 2 pi / 0.3
    a = np.array([1.3, 0.8])
    ph = np.array([0.4, -1.2])
    b = np.deg2rad(heading_deg) * np.ones(2)
    k = w ** 2 / G
    return w, a, ph, b, k


def test_bichromatic_wave_closed_form_amplitudes_and_phases():
    w, a, ph, b, k = _bichromatic()
    wt = np.array([0.3, 0.6, 0.75, 0.9, 1.2])
    bt = np.deg2rad([0.0, 30.0, 60.0])
    Qd = _hermitian(wt.size, bt.size, seed=2)
    Qs = _hermitian(wt.size, bt.size, seed=3, kind="sum")
    rest = (10.0, -4.0)
    L = SecondOrderLoads.from_components(omega=w, amplitude=a, phase=ph, heading=b, wavenumber=k, dt=0.05,
                                         t_max=50.0, diff=(wt, bt, Qd), sum=(wt, bt, Qs), rest_xy=rest)
    assert L.wrap and L.info["samples"] * L.dt == pytest.approx(2 * math.pi / 0.3)
    t = np.arange(L.series.shape[0]) * L.dt
    psi = ph + k * (rest[0] * np.cos(b) + rest[1] * np.sin(b))     # phase of each component at the rest point
    j1, j2, h = 3, 1, 1                                            # table indices of 0.9, 0.6 rad/s and 30 deg
    for i in range(6):
        q11, q22, q12 = Qd[j1, j1, h, h, i], Qd[j2, j2, h, h, i], Qd[j1, j2, h, h, i]
        s11, s22, s12 = Qs[j1, j1, h, h, i], Qs[j2, j2, h, h, i], Qs[j1, j2, h, h, i]
        cf = (a[0] ** 2 * q11.real + a[1] ** 2 * q22.real
              + 2 * a[0] * a[1] * abs(q12) * np.cos((w[0] - w[1]) * t + np.angle(q12) - (psi[0] - psi[1]))
              + a[0] ** 2 * abs(s11) * np.cos(2 * w[0] * t + np.angle(s11) - 2 * psi[0])
              + a[1] ** 2 * abs(s22) * np.cos(2 * w[1] * t + np.angle(s22) - 2 * psi[1])
              + 2 * a[0] * a[1] * abs(s12) * np.cos((w[0] + w[1]) * t + np.angle(s12) - (psi[0] + psi[1])))
        assert np.abs(L.series[:, i] - cf).max() < 1e-11 * np.abs(cf).max(), i
    # the same amplitudes/phases read back from the series by projection (one repeat period)
    N = t.size
    for Om, expect in ((w[0] - w[1], 2 * a[0] * a[1] * Qd[j1, j2, h, h] * np.exp(-1j * (psi[0] - psi[1]))),
                       (w[0] + w[1], 2 * a[0] * a[1] * Qs[j1, j2, h, h] * np.exp(-1j * (psi[0] + psi[1]))),
                       (2 * w[1], a[1] ** 2 * Qs[j2, j2, h, h] * np.exp(-2j * psi[1]))):
        X = 2.0 / N * (L.series * np.exp(-1j * Om * t)[:, None]).sum(axis=0)
        np.testing.assert_allclose(X, expect, rtol=1e-10)
    X0 = L.series.mean(axis=0)
    np.testing.assert_allclose(X0, a[0] ** 2 * Qd[j1, j1, h, h].real + a[1] ** 2 * Qd[j2, j2, h, h].real, rtol=1e-10)


def test_cut_offs():
    w, a, ph, b, k = _bichromatic(0.0)
    wt = np.array([0.3, 0.6, 0.9, 1.2])
    Qd = _hermitian(wt.size, 1, seed=5)
    Qs = _hermitian(wt.size, 1, seed=6, kind="sum")
    kw = dict(omega=w, amplitude=a, phase=ph, heading=b, wavenumber=k, dt=0.05, t_max=50.0)
    L = SecondOrderLoads.from_components(diff=(wt, ZERO, Qd), diff_cutoff=(0.0, 0.25), **kw)
    np.testing.assert_allclose(L.series, np.broadcast_to(L.mean, L.series.shape), rtol=1e-12)  # 0.3 rad/s dropped
    assert np.abs(L.mean).min() > 0
    L = SecondOrderLoads.from_components(diff=(wt, ZERO, Qd), diff_cutoff=(0.1, 3.0), **kw)     # HydroDyn: no mean
    t = np.arange(L.series.shape[0]) * L.dt
    c = a * np.exp(-1j * ph)
    cf = 2 * np.real(c[0] * np.conj(c[1]) * Qd[2, 1, 0, 0][None, :] * np.exp(1j * 0.3 * t)[:, None])
    assert np.all(L.mean == 0) and np.abs(L.series - cf).max() < 1e-12 * np.abs(cf).max()
    L = SecondOrderLoads.from_components(sum=(wt, ZERO, Qs), sum_cutoff=(1.4, 1.6), **kw)          # keep w1 + w2 only
    assert L.info["omega_top"] == pytest.approx(1.5)
    cf = 2 * np.real(c[0] * c[1] * Qs[2, 1, 0, 0][None, :] * np.exp(1j * 1.5 * t)[:, None])
    assert np.abs(L.series - cf).max() < 1e-12 * np.abs(cf).max()


def test_several_headings_and_off_grid_frequencies_vs_the_direct_double_sum():
    wt = np.linspace(0.3, 1.5, 9)
    bt = np.deg2rad([-30.0, 0.0, 30.0])
    Qd = _hermitian(wt.size, bt.size, seed=7)
    Qs = _hermitian(wt.size, bt.size, seed=8, kind="sum")
    rng = np.random.default_rng(9)
    # a spread sea on a grid: every frequency twice, at -20 and +10 deg (off the table's headings)
    wg = 0.05 * np.arange(8, 30)
    w = np.repeat(wg, 2)
    b = np.tile(np.deg2rad([-20.0, 10.0]), wg.size)
    a = rng.uniform(0.1, 0.5, w.size)
    ph = rng.uniform(-np.pi, np.pi, w.size)
    k = w ** 2 / G
    kw = dict(omega=w, amplitude=a, phase=ph, heading=b, wavenumber=k, rest_xy=(5.0, 2.0))
    L = SecondOrderLoads.from_components(dt=0.05, t_max=50.0, diff=(wt, bt, Qd), sum=(wt, bt, Qs), **kw)
    assert L.wrap
    t = np.arange(0, L.series.shape[0], 37) * L.dt
    Qdc = qtf_on_components(wt, bt, Qd, omega=w, heading=b)
    Qsc = qtf_on_components(wt, bt, Qs, omega=w, heading=b)
    ref = second_order_direct(t, Q_diff=Qdc, Q_sum=Qsc, **kw)
    assert np.abs(L.series[::37] - ref).max() < 1e-11 * np.abs(ref).max()
    # the interpolated QTF keeps the symmetry at the components
    np.testing.assert_allclose(Qdc, np.conj(np.transpose(Qdc, (1, 0, 2))), atol=1e-9 * np.abs(Qdc).max())
    # frequencies off any grid: summed directly on the time grid, same loads
    w2 = np.array([0.61, 0.83 * math.sqrt(2), 1.07])
    kw2 = dict(omega=w2, amplitude=[0.4, 0.3, 0.2], phase=[0.1, 0.2, 0.3], heading=[0.0, 0.3, -0.2],
               wavenumber=w2 ** 2 / G)
    L2 = SecondOrderLoads.from_components(dt=0.1, t_max=30.0, diff=(wt, bt, Qd), sum=(wt, bt, Qs), **kw2)
    assert not L2.wrap
    t2 = np.arange(L2.series.shape[0]) * L2.dt
    ref2 = second_order_direct(t2, Q_diff=qtf_on_components(wt, bt, Qd, omega=w2, heading=kw2["heading"]),
                               Q_sum=qtf_on_components(wt, bt, Qs, omega=w2, heading=kw2["heading"]), **kw2)
    assert np.abs(L2.series - ref2).max() < 1e-12 * np.abs(ref2).max()


def test_coarse_sampling_of_the_sum_frequencies_is_warned_about():
    w, a, ph, b, k = _bichromatic(0.0)
    wt = np.array([0.3, 0.6, 0.9, 1.2])
    kw = dict(omega=w, amplitude=a, phase=ph, heading=b, wavenumber=k, t_max=50.0,
              sum=(wt, ZERO, _hermitian(4, 1, kind="sum")))
    with pytest.warns(UserWarning, match="wave_dt"):
        L = SecondOrderLoads.from_components(dt=0.5, **kw)        # 1.8 rad/s sampled every 0.5 s: 10 %
    assert L.info["interpolation_error_bound"] == pytest.approx((1.8 * L.dt) ** 2 / 8)


def test_heading_outside_a_one_heading_table_is_an_error():
    w, a, ph, b, k = _bichromatic(30.0)
    wt = np.array([0.3, 0.6, 0.9, 1.2])
    with pytest.raises(DeckError, match="single heading"):
        SecondOrderLoads.from_components(omega=w, amplitude=a, phase=ph, heading=b, wavenumber=k, dt=0.1,
                                         t_max=10.0, diff=(wt, ZERO, _hermitian(4, 1)))


# ------------------------------------------------------------------------------ module wiring
def _iea15_root():
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir

        d = rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "HydroData"
    except Exception as exc:  # pragma: no cover
        pytest.skip(f"rosco test cases not available: {exc}")
    root = d / "IEA-15-240-RWT-UMaineSemi"
    if not root.with_suffix(".12d").is_file():
        pytest.skip(f"{root}.12d not found")
    return str(root)


SEA = {"waves": "irregular", "hs": 6.0, "tp": 10.0, "seed": 2, "omega_min": 0.26, "omega_max": 2.4,
       "duration": 400.0, "ramp_time": 10.0}


def _module(hydro, sea=SEA, t_max=60.0, dt=0.05):
    from openfloat.io.deck import ENVIRONMENT
    from openfloat.modules.hydro.config import SCHEMA
    from openfloat.modules.hydro.module import HydroModule

    where = Where("t.yaml")
    cfg = validate(dict({"displaced_volume": 20206.0, "radiation": {"method": "none"}}, **hydro), SCHEMA, where,
                   "hydro")
    env = validate({"water_depth": 200.0, "sea_state": sea}, ENVIRONMENT, where, "environment")
    ctx = Context(deck_file="t.yaml", deck_dir=".", dt=dt, t_max=t_max, gravity=G, water_density=RHO,
                  water_depth=200.0, shared={"environment": env, "platform_reference_point": np.zeros(3)})
    mod = HydroModule()
    ini = mod.init(cfg, ctx)
    u = {"platform": MotionMesh.zeros(1)}

    def force(t):
        y = mod.calc_output(t, u, ini.params, ini.states, ini.workspace)["platform_loads"]
        return np.concatenate([y.force[0], y.moment[0]])

    return ini, force


def test_module_adds_the_precomputed_full_qtf_loads():
    root = _iea15_root()
    from openfloat.io.wamit_qtf import read_wamit_qtf

    ini0, f0 = _module({"wamit": root})
    ini2, f2 = _module({"wamit": root, "second_order": {"difference": "full_qtf", "sum": "full_qtf",
                                                          "difference_omega_max": 1.0}})
    info = ini2.params.info["second_order"]
    assert info["difference"] == "full_qtf" and info["difference_qtf"]["file"].endswith(".12d")
    assert info["sum_qtf"]["file"].endswith(".12s")
    # the same loads built here from the files and the module's sea
    wv = ini2.params.sea.waves
    qd = read_wamit_qtf(root + ".12d", rho=RHO, g=G)
    qs = read_wamit_qtf(root + ".12s", rho=RHO, g=G)
    L = _build(wv, dt=0.05, t_max=60.0, diff=(qd.omega, qd.headings, qd.values), sum=(qs.omega, qs.headings, qs.values),
               diff_cutoff=(0.0, 1.0), sum_cutoff=(0.0, 3.5))
    sea = ini2.params.sea
    for t in (0.0, 3.3, 12.5, 41.07):
        np.testing.assert_allclose(f2(t) - f0(t), sea.ramp(t) ** 2 * L.force(t), rtol=1e-9,
                                   atol=1e-9 * np.abs(L.series).max())
    assert np.abs(L.series[:, 0]).max() > 1e4         # a real surge load, not zeros


def test_module_maps_the_old_drift_keys_and_the_newman_form():
    root = _iea15_root()
    _, fa = _module({"wamit": root, "drift": {"method": "newman"}})
    _, fb = _module({"wamit": root, "second_order": {"difference": "newman", "newman_form": "arithmetic"}})
    _, fc = _module({"wamit": root, "drift": {"method": "newman_geometric"}})
    _, fd = _module({"wamit": root, "second_order": {"difference": "newman", "difference_file": root + ".12d"}})
    for t in (0.0, 15.0, 33.3):
        np.testing.assert_array_equal(fa(t), fb(t))
        np.testing.assert_array_equal(fc(t), fd(t))
    assert np.abs(fa(33.3) - fc(33.3)).max() > 0
    # mean drift: constant, the frequency-domain sum
    ini, fm = _module({"wamit": root, "second_order": {"difference": "mean"}})
    _, f0 = _module({"wamit": root})
    from openfloat.io.wamit import read_wamit_drift

    wd, bd, D = read_wamit_drift(root + ".12d", rho=RHO, g=G)
    wv = ini.params.sea.waves
    Fm = mean_drift(wd, bd, D, omega=wv.omega, amplitude=wv.amplitude, heading=wv.heading)
    np.testing.assert_allclose(fm(20.0) - f0(20.0), Fm, rtol=1e-9, atol=1e-6)


def test_module_errors_name_the_key(tmp_path):
    root = _iea15_root()
    with pytest.raises(DeckError) as ei:
        _module({"wamit": root, "second_order": {"difference": "full_qtf",
                                                 "difference_file": str(tmp_path / "none.12d")}})
    assert ei.value.key == "hydro.second_order.difference_file" and "not found" in str(ei.value)
    with pytest.raises(DeckError) as ei:
        _module({"wamit": root, "second_order": {"sum": "full_qtf"}}, sea=dict(SEA, heading_deg=30.0))
    assert ei.value.key == "environment.sea_state.heading_deg" and "single heading" in str(ei.value)
    with pytest.raises(DeckError) as ei:
        _module({"wamit": root, "second_order": {"difference": "fullqtf"}})
    assert ei.value.key == "hydro.second_order.difference"


def test_plan_maps_old_keys_and_rejects_conflicts_and_unused_keys():
    from openfloat.modules.hydro.config import SCHEMA
    from openfloat.modules.hydro.second_order_setup import resolve_second_order

    def plan(h):
        return resolve_second_order(validate(h, SCHEMA, Where("t.yaml"), "hydro"))

    assert plan({}).difference == "none" and plan({}).sum == "none"
    p = plan({"drift": {"method": "newman_geometric", "file_ext": ".8"}})
    assert (p.difference, p.newman_form, p.drift_method, p.drift_ext) == ("newman", "geometric", "newman_geometric", ".8")
    p = plan({"drift": {"method": "newman"}, "second_order": {"difference": "newman", "newman_form": "arithmetic"}})
    assert p.drift_method == "newman"
    p = plan({"second_order": {"difference": "full_qtf", "sum": "full_qtf"}})
    assert (p.difference, p.sum, p.drift_method, p.drift_ext) == ("full_qtf", "full_qtf", "none", None)
    with pytest.raises(DeckError) as ei:
        plan({"drift": {"method": "newman"}, "second_order": {"difference": "full_qtf"}})
    assert ei.value.key == "hydro.drift.method"
    for so in ({"difference": "newman", "difference_omega_max": 1.0}, {"sum_file": "x.12s"},
               {"difference": "mean", "wave_dt": 0.1}, {"difference": "full_qtf", "sum_omega_max": 2.0}):
        with pytest.raises(DeckError, match="no effect") as ei:
            plan({"second_order": so})
        assert ei.value.key.startswith("hydro.second_order.")
    with pytest.raises(DeckError, match="no effect"):
        plan({"drift": {"method": "newman"}, "second_order": {"newman_form": "arithmetic"}})


def test_against_raft_frequency_domain_second_order_loads():
    """RAFT (openraft, an independent library) on the same .12d and JONSWAP spectrum: its QTF reader, its
    mean drift (2 sum S Q(w, w) dw) and its difference-frequency force amplitudes 4 sqrt(sum S S' |Q|^2) dw
    (Pinkster 1980) vs our reader, mean and the variance of our slow-drift series over random phases."""
    rf = pytest.importorskip("raft.raft_fowt", reason="openraft not installed (pip install openraft)")
    import types

    from openfloat.io.wamit_qtf import read_wamit_qtf
    from openfloat.modules.hydro.spectra import jonswap

    root = _iea15_root()
    fake = types.SimpleNamespace(rho_water=RHO, g=G, nDOF=6, outFolderQTF=None)
    rf.FOWT.readQTF(fake, root + ".12d", ULEN=1)
    q = read_wamit_qtf(root + ".12d", rho=RHO, g=G)
    np.testing.assert_array_equal(fake.qtf[:, :, 0, :], q.values[:, :, 0, 0, :])
    dw = 2 * np.pi / 3600.0
    w = dw * np.arange(1, int(2.4 / dw) + 1)
    w = w[w >= 0.26]                     # inside the table (RAFT: zero outside, ours: ramp below)
    S = jonswap(w, 6.0, 10.0)
    fake.w, fake.nw, fake.dw = w, w.size, dw
    f_mean, f = rf.FOWT.calcHydroForce_2ndOrd(fake, 0.0, S)
    var_raft = (np.abs(f) ** 2).sum(axis=1) / 2
    var = []
    for seed in range(8):
        ph = np.random.default_rng(seed).uniform(-np.pi, np.pi, w.size)
        L = SecondOrderLoads.from_components(omega=w, amplitude=np.sqrt(2 * S * dw), phase=ph, heading=0.0,
                                             wavenumber=w ** 2 / G, dt=0.25, t_max=3600.0,
                                             diff=(q.omega, q.headings, q.values))
        np.testing.assert_allclose(L.mean[[0, 2, 4]], f_mean[[0, 2, 4]], rtol=1e-12)
        var.append(((L.series - L.mean) ** 2).mean(axis=0))
    ratio = np.mean(var, axis=0)[[0, 2, 4]] / var_raft[[0, 2, 4]]
    assert np.all(np.abs(ratio - 1) < 0.1), ratio          # 8 seeds: measured 0.99, 1.02, 0.99


def test_module_compares_the_qtf_diagonal_with_a_mean_drift_file_next_to_it(tmp_path):
    """A .9 next to the .12d: its deviation from the QTF diagonal is reported, and warned about above 5 %."""
    from openfloat.io.wamit import read_wamit, write_wamit_1, write_wamit_3, write_wamit_drift, write_wamit_hst
    from openfloat.io.wamit_qtf import read_wamit_qtf, write_wamit_qtf

    src = _iea15_root()
    wd = read_wamit(src, rho=RHO, g=G)
    root = tmp_path / "semi"
    write_wamit_1(str(root) + ".1", wd.omega, wd.A, wd.B, A_inf=wd.A_inf, rho=RHO)
    write_wamit_3(str(root) + ".3", wd.omega_exc, wd.headings, wd.X, rho=RHO, g=G)
    write_wamit_hst(str(root) + ".hst", wd.C_hst, rho=RHO, g=G)
    q = read_wamit_qtf(src + ".12d", rho=RHO, g=G)
    write_wamit_qtf(str(root) + ".12d", q.omega, q.headings, q.values, rho=RHO, g=G)
    D = q.diagonal().real
    write_wamit_drift(str(root) + ".9", q.omega, q.headings, D, rho=RHO, g=G, qtf_format=False)
    ini, _ = _module({"wamit": str(root), "second_order": {"difference": "full_qtf"}}, t_max=20.0)
    err = ini.params.info["second_order"]["difference_qtf"]["diagonal_vs_mean_drift"][str(root) + ".9"]
    assert max(err[i] for i in (0, 2, 4)) < 1e-6
    D2 = D.copy()
    D2[:, :, 0] *= 1.1
    write_wamit_drift(str(root) + ".9", q.omega, q.headings, D2, rho=RHO, g=G, qtf_format=False)
    with pytest.warns(UserWarning, match="differs from the mean drift"):
        _module({"wamit": str(root), "second_order": {"difference": "full_qtf"}}, t_max=20.0)
