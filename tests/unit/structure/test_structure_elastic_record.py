"""Output channels of the flexible turbine from the fused kernel (elastic_record.record_channels, used
by ElasticTurbine.record) against the former numpy implementation (record_reference), at random
states with large platform rotations, elastic deflections, speeds, accelerations, pitch and loads:

* bit for bit equal to the reference with left-to-right 3-term sums (the kernel's arithmetic);
* within a few ulp of the reference with numpy's ``@`` (BLAS fused multiply-adds), channel by channel;
* the rigid-body torques equal -(I alpha + w x I w) of the nacelle, generator and hub (numpy)."""

import numpy as np
import pytest

from openfloat.modules.structure import elastic_dynamics as ed
from openfloat.modules.structure.elastic_record import N_BASE
from tests.unit.structure.record_reference import numpy_matvec, plain_matvec, record_reference
from tests.unit.structure.test_structure_elastic_fused import _random_state, structure  # noqa: F401 (fixture)


def _cases(st, k, seed):
    """(state, vdot, pitch, loads) at random; the loads are written into the module's load meshes."""
    rng = np.random.default_rng(seed)
    n = st.module.n_dof
    for _ in range(k):
        x = _random_state(rng, n)
        x[11] = rng.uniform(-60.0, 60.0)            # rad, generator azimuth (several turns, both signs)
        for name in ("platform_loads", "tower_loads", "blade_loads", "hub_loads", "nacelle_loads"):
            lm = st.u[name]
            lm.force[:] = rng.normal(size=lm.force.shape) * 1e4
            lm.moment[:] = rng.normal(size=lm.moment.shape) * 1e4
        yield x, rng.normal(size=n), rng.uniform(-0.3, 0.3, st.p.n_blades)


def _record_both(st, matvec, k=30, seed=11):
    m, p, w = st.module, st.p, st.w
    nch = len(m.channels(p))
    got, ref = np.zeros((k, nch)), np.zeros((k, N_BASE))
    u = dict(st.u)
    for i, (x, vd, pitch) in enumerate(_cases(st, k, seed)):
        u["blade_pitch"] = pitch
        st.x.x = x
        w.vdot[:] = vd
        w.x_cached[:] = np.nan                     # the kernel computes the kinematics itself
        m.record(0.0, u, None, p, st.x, w, got[i])
        acc = w.P_acc.copy()
        record_reference(u, p, st.x, w, ref[i], matvec)
        # the kernel refreshes the point accelerations as the reference does
        ed.point_accelerations(w.P_Jv, w.P_ab, p.act, p.nact, vd, w.P_acc)
        np.testing.assert_array_equal(acc, w.P_acc)
    return got[:, :N_BASE], ref       # the reference covers the channels before the ElastoDyn load channels


def test_record_kernel_equals_reference_bit_for_bit(structure):
    got, ref = _record_both(structure, plain_matvec)
    np.testing.assert_array_equal(got, ref)
    assert np.ptp(ref, axis=0)[18:24].min() > 0.0          # loads vary between the cases


def test_record_kernel_within_ulps_of_numpy(structure):
    got, ref = _record_both(structure, numpy_matvec)
    scale = np.max(np.abs(ref), axis=0)
    err = np.max(np.abs(got - ref), axis=0) / scale
    assert np.all(err <= 16 * np.finfo(float).eps), err      # measured <= 5 eps (TipDxc1 / IPDefl1)
    same = err == 0.0
    assert same[:18].all() and same[24:26].all() and same[34:38].all() and same[39:].all()  # no dot products


def test_body_torques_equal_euler_equations(structure):
    from openfloat.modules.structure import elastic_kinematics as ek
    from openfloat.modules.structure import elastic_record as er

    st = structure
    m, p, w = st.module, st.p, st.w
    n = m.n_dof
    for x, vd, pitch in _cases(st, 5, 5):
        st.x.x = x
        m.calc_output(0.0, {"blade_pitch": pitch}, p, st.x, w)
        out = np.zeros(3)
        er.body_torques(1, 4, p.body_frame, p.body_inertia, p.shaft_axis_n, p.gear_ratio, x[n + ek.I_GEAZ], w.R,
                        w.Jw, w.W, w.WB, vd, np.zeros(21), out)
        expect = np.zeros(3)
        for bi in (1, 2, 3):
            fr = p.body_frame[bi]
            f = ek.F_N if fr < 0 else fr
            I = w.R[f] @ p.body_inertia[bi] @ w.R[f].T
            om, al = w.W[f].copy(), w.Jw[f] @ vd + w.WB[f]
            if fr < 0:                           # generator: spins about the shaft axis of the nacelle
                ax = w.R[f] @ p.shaft_axis_n
                rate = p.gear_ratio * x[n + ek.I_GEAZ]
                al += np.cross(om, ax) * rate + ax * p.gear_ratio * vd[ek.I_GEAZ]
                om += ax * rate
            expect -= I @ al + np.cross(om, I @ om)
        assert out == pytest.approx(expect, rel=1e-12, abs=1e-12 * np.max(np.abs(expect)))
