"""The turbine calls ensure_kinematics and then fill_meshes / forces / fill_channels (one kernel
compile of the kinematics instead of four, issue 19); the one-call kernels elastic_step.motion /
dynamics and elastic_record.record_channels (kinematics inside) stay for other callers. Both
paths must give the same bits, at random states whose kinematics the wrappers compute
themselves (the cached state is moved away before each wrapper call)."""

from pathlib import Path

import numpy as np
import pytest

from openfloat.core.paths import reference_path


@pytest.fixture(scope="module")
def structure():
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import validate_deck

    ed_file = reference_path("mit_nrel_tlp", "openfast", "NRELOffshrBsline5MW_MIT_NREL_TLP_ElastoDyn.dat")
    if not Path(ed_file).exists():
        pytest.skip(f"reference data missing: {ed_file}")
    raw = {"openfloat": 1, "simulation": {"dt": 0.01, "t_max": 1.0, "integrator": "rk4"},
           "structure": {"model": "elastic", "elastodyn": str(ed_file),
                         "blade_files": ["rosco:NREL-5MW/NRELOffshrBsline5MW_Blade.dat"],
                         "yaw_spring": 9.02832e9, "initial": {"rotor_speed": 12.1}}}
    sim = Simulation(validate_deck(raw, Path("split.yaml").resolve()))
    return sim.structure


def test_split_kernel_calls_equal_one_call_kernels(structure):
    from openfloat.modules.structure import elastic_record as er
    from openfloat.modules.structure import elastic_step as es

    st = structure
    m, p, w = st.module, st.p, st.w
    n = m.n_dof
    rng = np.random.default_rng(11)
    u = dict(st.u)
    for name in ("tower_loads", "blade_loads"):
        u[name].force[:] = rng.normal(size=u[name].force.shape) * 1e4
        u[name].moment[:] = rng.normal(size=u[name].moment.shape) * 1e4
    out_split = np.zeros(len(m.channels(p)))
    out_one = np.zeros_like(out_split)
    far = np.full(2 * n, 1e3)          # a state whose kinematics are cached instead of x's
    for _ in range(3):
        x = np.concatenate([rng.normal(size=n) * 0.2, rng.normal(size=n) * 0.5])
        x[3:6] = rng.uniform(-0.5, 0.5, 3)
        u["blade_pitch"] = rng.uniform(-0.3, 0.3, p.n_blades)
        w.vdot[:] = rng.normal(size=n)
        st.x.x = x
        mesh = m.calc_output(0.0, u, p, st.x, w)          # split: ensure_kinematics + fill_meshes
        split = [a.copy() for mm in mesh.values() if hasattr(mm, "position")
                 for a in (mm.position, mm.orientation, mm.velocity, mm.angular_velocity, mm.acceleration)]
        M, f = (a.copy() for a in m.mass_and_forces(0.0, u, p, st.x, w))   # ensure + forces
        m.record(0.0, u, None, p, st.x, w, out_split)                      # ensure + fill_channels
        es.ensure_kinematics(far, u["blade_pitch"], p.fb, p.ib, w.wb)
        es.motion(x, u["blade_pitch"], p.fb, p.ib, w.wb)
        one = [a.copy() for mm in mesh.values() if hasattr(mm, "position")
               for a in (mm.position, mm.orientation, mm.velocity, mm.angular_velocity, mm.acceleration)]
        es.ensure_kinematics(far, u["blade_pitch"], p.fb, p.ib, w.wb)
        es.dynamics(x, u["blade_pitch"], p.fb, p.ib, w.wb, u["generator_torque"], u["hss_brake_torque"],
                    u["yaw_moment"], u["rotor_locked"])
        es.ensure_kinematics(far, u["blade_pitch"], p.fb, p.ib, w.wb)
        er.record_channels(x, u["blade_pitch"], p.fb, p.ib, w.wb, p.gages, p.shaft_gage, w.rec_scratch, out_one)
        assert len(split) >= 20
        for a, b in zip(split, one):
            np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(M, w.M)
        np.testing.assert_array_equal(f, w.f)
        np.testing.assert_array_equal(out_split, out_one)
        assert np.all(np.isfinite(out_one)) and np.any(out_one != 0.0)
