"""Precomputed (WaveDisp = 0) wave kinematics vs the direct summation over all components.

Independent reference: ``morison_kinematics_kernel`` (the per-evaluation sum used with
kinematics_at: displaced) at the same rest pose, with the ramp applied to the amplitudes.
At the samples the series must equal it to float32 round-off; between samples the linear
interpolation error is bounded by (w_max dt)^2/8 of the amplitude; total Morison loads of a
surface-piercing hull within 1e-3 of their amplitude for wave_dt = dt; the excitation series equals
the direct excitation at the rest position.
"""

import math

import numpy as np
import pytest

from openfloat.modules.hydro import morison as mo
from openfloat.modules.hydro.excitation import excitation_force
from openfloat.modules.hydro.sea_state import build_sea_state
from openfloat.modules.hydro.wave_series import build_wave_series, series_bytes, series_interp_row, series_kinematics

DT = 0.0125
T_MAX = 40.0


def _case(stretching, depth, current=True):
    cfg = {"waves": "irregular", "spectrum": "jonswap", "hs": 6.0, "tp": 10.0, "seed": 3, "duration": 600.0,
           "omega_max": 2.5, "stretching": stretching, "ramp_time": 10.0}
    if current:
        cfg["current"] = {"uniform_speed": 0.4, "subsurface_speed": 0.3 if math.isfinite(depth) else 0.0}
    sea = build_sea_state(cfg, depth=depth, t_max=T_MAX)
    members = [
        # surface-piercing vertical column with a heave plate (stretching, wet fractions, ends)
        mo.MorisonMember((10, 5, -30.0), (10, 5, 8.0), 6.0, max_strip_length=1.0, axial_cd=1.0, axial_ca=0.5,
                         axial_cp=1.0, exposed_ends=(True, False), plate_diameter=12.0),
        # inclined surface-piercing brace (the direct slow path)
        mo.MorisonMember((0, 0, -4.0), (20, 0, 3.0), 1.5, max_strip_length=2.0),
        # submerged pontoon
        mo.MorisonMember((0, 0, -20.0), (20, 10, -20.0), 2.0, max_strip_length=3.0),
    ]
    model = mo.MorisonModel(members, stretching=stretching, kinematics_at="undisplaced")
    return sea, model


def _direct(sea, m, t, st, se):
    tab = sea.waves.table.copy()
    tab[1] *= sea.ramp(t)
    mo.morison_kinematics_kernel(m.kin_body, tab, sea.waves.depth, m.g, m.rho, t, m.stretching,
                                 sea.current.params(), m.geo_el, m.geo_end, st, se)


@pytest.mark.parametrize("stretching,depth", [("wheeler", 200.0), ("wheeler", math.inf), ("extrapolation", 200.0),
                                              ("none", 200.0)])
def test_series_equal_direct_sum_at_samples_and_bounded_between(stretching, depth):
    sea, m = _case(stretching, depth)
    ser = build_wave_series(sea, m, t_max=T_MAX, dt=DT)
    assert ser.dt == pytest.approx(DT) and ser.el.dtype == np.float32
    assert ser.nbytes == series_bytes(ser.n_samples, m.n_elements, m.n_ends, 0, 1)
    ref, re_ = np.zeros_like(m.st_el), np.zeros_like(m.st_end)
    st, se = np.zeros_like(m.st_el), np.zeros_like(m.st_end)
    w_max = sea.waves.omega.max()
    for label, times in (("samples", np.arange(0, int(T_MAX / DT) - 2, 5) * DT),
                         ("midpoints", (np.arange(0, int(T_MAX / DT) - 2, 5) + 0.5) * DT)):
        err = np.zeros(5)
        vmax = amax = pmax = 0.0
        for t in times:
            _direct(sea, m, t, ref, re_)
            series_kinematics(t, ser.dt, ser.wrap, 1, m.kin_body, m.geo_el, m.geo_end, ser.el, ser.end, st, se)
            # strips never crossing the surface in the interval: compare kinematics directly
            steady = (ref[:, 3] == 1.0) & (st[:, 3] == 1.0)
            err[0] = max(err[0], np.abs(st[steady, 4:7] - ref[steady, 4:7]).max())
            err[1] = max(err[1], np.abs(st[steady, 7:10] - ref[steady, 7:10]).max())
            # all strips: the load-carrying product (wet fraction x kinematics)
            err[2] = max(err[2], np.abs(st[:, 3:4] * st[:, 4:10] - ref[:, 3:4] * ref[:, 4:10]).max())
            err[3] = max(err[3], np.abs(se[:, 4:10] - re_[:, 4:10]).max())
            err[4] = max(err[4], np.abs(se[:, 10] - re_[:, 10]).max())
            vmax = max(vmax, np.abs(ref[:, 4:7]).max())
            amax = max(amax, np.abs(ref[:, 7:10]).max())
            pmax = max(pmax, np.abs(re_[:, 10]).max())
        if label == "samples":   # float32 storage
            assert err[0] <= 1e-6 * vmax and err[1] <= 1e-6 * amax and err[2] <= 1e-6 * amax
            assert err[3] <= 1e-6 * amax and err[4] <= 1e-6 * pmax
        else:                    # linear interpolation: (w dt)^2 / 8 of each component's amplitude
            bound = (w_max * DT) ** 2 / 8
            assert err[0] <= bound * vmax and err[1] <= bound * amax
            assert err[3] <= bound * amax and err[4] <= bound * pmax
            assert err[0] <= 1e-3 * vmax and err[1] <= 1e-3 * amax


def test_cubic_interpolation_on_a_coarser_grid():
    sea, m = _case("wheeler", 200.0)
    ser_lin = build_wave_series(sea, m, t_max=T_MAX, dt=0.1, order=1)
    ser_cub = build_wave_series(sea, m, t_max=T_MAX, dt=0.1, order=3)
    ref, re_ = np.zeros_like(m.st_el), np.zeros_like(m.st_end)
    st, se = np.zeros_like(m.st_el), np.zeros_like(m.st_end)
    e_lin = e_cub = amax = 0.0
    for t in np.arange(12.0, 38.0, 0.0371):   # after the ramp: the kinematics are smooth in time
        _direct(sea, m, t, ref, re_)
        deep = ref[:, 2] < -8.0               # strips that never reach the surface
        amax = max(amax, np.abs(ref[deep, 7:10]).max())
        for ser, order in ((ser_lin, 1), (ser_cub, 3)):
            series_kinematics(t, ser.dt, ser.wrap, order, m.kin_body, m.geo_el, m.geo_end, ser.el, ser.end, st, se)
            e = np.abs(st[deep, 7:10] - ref[deep, 7:10]).max()
            if order == 1:
                e_lin = max(e_lin, e)
            else:
                e_cub = max(e_cub, e)
    assert e_cub < 0.2 * e_lin
    assert e_cub <= 1e-3 * amax


def test_total_morison_loads_within_1e_3_of_amplitude():
    """Loads of the whole set of members at a displaced, moving pose: series (undisplaced) vs direct."""
    sea, m = _case("wheeler", 200.0)
    ser = build_wave_series(sea, m, t_max=T_MAX, dt=DT)
    R = mo.rotation_matrix(0.02, 0.03, 0.01)
    body = np.zeros((6, 3))
    body[:3] = R
    body[3] = [1.0, 0.5, -0.2]
    body[4] = [0.3, 0.1, 0.05]
    body[5] = [0.01, 0.02, 0.0]
    loads = np.zeros((2, 5, 6))
    am = np.zeros((6, 6))
    ef = np.zeros((m.n_elements, 3))
    got, want = [], []
    for t in (np.arange(0, int(T_MAX / DT) - 2, 3) + 0.5) * DT:
        for k, use_series in enumerate((False, True)):
            st, se = np.zeros_like(m.st_el), np.zeros_like(m.st_end)
            if use_series:
                series_kinematics(t, ser.dt, ser.wrap, 1, m.kin_body, m.geo_el, m.geo_end, ser.el, ser.end, st, se)
            else:
                _direct(sea, m, t, st, se)
            mo.move_points_rigidly(body, m.kin_body, st, se)
            mo.morison_loads_kernel(body, m.rho, m.g, m.geo_el, st, m.geo_end, se, m.geo_mem, loads[k], am, ef)
        want.append(loads[0, 4].copy())
        got.append(loads[1, 4].copy())
    want, got = np.array(want), np.array(got)
    amp = np.abs(want - want.mean(axis=0)).max(axis=0)
    assert np.all(np.abs(got - want).max(axis=0) <= 1e-3 * amp)


def test_excitation_series_equals_direct_at_rest_position():
    sea, _ = _case("wheeler", 200.0, current=False)
    w = sea.waves
    rng = np.random.default_rng(0)
    c = (rng.normal(size=(w.n, 6)) + 1j * rng.normal(size=(w.n, 6))) * w.amplitude[:, None] * 1e6
    kx, ky = w.k * w.cos_heading, w.k * w.sin_heading
    exc = (w.omega, kx, ky, np.ascontiguousarray(c.real), np.ascontiguousarray(c.imag))
    ser = build_wave_series(sea, None, t_max=T_MAX, dt=DT, exc=exc, rest=(3.0, -2.0))
    out, ref = np.zeros(6), np.zeros(6)
    scale = np.abs(c).sum(axis=0)
    for t in np.arange(0, int(T_MAX / DT) - 2, 7) * DT:
        series_interp_row(t, ser.dt, ser.wrap, 1, ser.exc, out)
        excitation_force(t, 3.0, -2.0, *exc, ref)
        assert np.all(np.abs(out - ref) <= 1e-11 * scale)


def test_memory_limit_names_the_key_and_the_size():
    from openfloat.core.errors import DeckError

    sea, m = _case("wheeler", 200.0)
    with pytest.raises(DeckError) as e:
        build_wave_series(sea, m, t_max=3600.0, dt=DT, max_mb=1.0)
    assert e.value.key == "hydro.morison.max_memory_mb" and "MB" in str(e.value)
