"""Fused, packed structure kernels (elastic_step) against the direct per-point kernels.

* the composite-body mass matrix and forces (elastic_dynamics.assemble_composite) equal the
  direct Kane sum over all points (elastic_dynamics.assemble + add_point_loads) to round-off, at
  random states with large platform rotations, elastic deflections, speeds and pitch;
* the module's fused evaluation (calc_output / mass_and_forces on the packed buffers) equals the
  same evaluation made with the unfused kernel sequence, including the motion meshes;
* LoadMesh inputs that are not the module's own packed arrays are used (copied);
* the turbine calls ensure_kinematics and then fill_meshes / forces / fill_channels (one kernel
  compile of the kinematics instead of four, issue 19); the one-call kernels elastic_step.motion /
  dynamics and elastic_record.record_channels (kinematics inside) stay for other callers: both
  paths give the same bits, at random states whose kinematics the wrappers compute themselves (the
  cached state is moved away before each wrapper call)."""

from pathlib import Path

import numpy as np
import pytest

from openfloat.core.mesh import LoadMesh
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
    sim = Simulation(validate_deck(raw, Path("fused.yaml").resolve()))
    return sim.structure


def _random_state(rng, n):
    q = rng.normal(size=n) * 0.2
    q[:3] = rng.normal(size=3) * 5.0
    q[3:6] = rng.uniform(-0.5, 0.5, 3)          # rad, large platform rotations
    q[6:10] = rng.normal(size=4) * 0.5         # m, tower modes
    q[13:] = rng.normal(size=n - 13) * 2.0     # m, blade modes
    v = rng.normal(size=n) * 0.5
    v[11] = 1.3                                 # rad/s generator azimuth speed
    return np.concatenate([q, v])


def _direct(p, w, x, loads):
    from openfloat.modules.structure import elastic_dynamics as ed
    from openfloat.modules.structure import elastic_kinematics as ek

    n = p.K.shape[0]
    M, f = np.zeros((n, n)), np.zeros(n)
    ed.assemble(x[:n], x[n:], p.gravity, p.masses, p.act, p.nact, w.P_Jv, w.P_ab, p.body_frame,
                p.body_inertia, np.ones(p.body_frame.shape[0]), w.R, w.Jw, w.W, w.WB, p.shaft_axis_n,
                p.gear_ratio, ek.I_GEAZ, p.K, p.C, p.q_neutral, M, f, np.zeros(ed.dyn_work_size(n)))
    L = p.layout
    tl, bl = loads["tower_loads"], loads["blade_loads"]
    ed.add_point_loads(L["tower0"], tl.force, tl.moment, w.P_Jv, w.P_Jw, p.act, p.nact, True, f)
    ed.add_point_loads(L["blade0"], bl.force, bl.moment, w.P_Jv, w.P_Jw, p.act, p.nact, True, f)
    return M, f


def _inputs_with_random_loads(st, rng):
    """The structure's inputs with random tower and blade loads (LoadMesh objects of their own)."""
    u = dict(st.u)
    for name in ("tower_loads", "blade_loads"):
        lm = u[name]
        u[name] = LoadMesh(lm.position.copy(), rng.normal(size=lm.force.shape) * 1e4,
                           rng.normal(size=lm.moment.shape) * 1e4)
    return u


def test_composite_mass_matrix_equals_direct_sum(structure):
    st = structure
    m, p, w = st.module, st.p, st.w
    n = m.n_dof
    rng = np.random.default_rng(7)
    u = _inputs_with_random_loads(st, rng)
    for _ in range(5):
        st.x.x = _random_state(rng, n)
        u["blade_pitch"] = rng.uniform(-0.3, 0.3, p.n_blades)
        M, f = m.mass_and_forces(0.0, u, p, st.x, w)
        M, f = M.copy(), f.copy()
        Md, fd = _direct(p, w, st.x.x, u)
        scale_m = np.sqrt(np.outer(np.diag(Md), np.diag(Md)))
        assert np.max(np.abs(M - Md) / scale_m) < 1e-11          # measured ~1e-15
        assert np.max(np.abs(f - fd)) < 1e-11 * np.max(np.abs(fd))
        np.testing.assert_array_equal(M, M.T)


def test_fused_meshes_equal_unfused_kernels(structure):
    from openfloat.modules.structure import elastic_dynamics as ed
    from openfloat.modules.structure import elastic_kinematics as ek

    st = structure
    m, p, w = st.module, st.p, st.w
    n = m.n_dof
    rng = np.random.default_rng(3)
    st.x.x = _random_state(rng, n)
    u = dict(st.u)
    u["blade_pitch"] = np.array([0.1, -0.05, 0.2])
    vd = rng.normal(size=n)
    mesh = m.calc_output(0.0, u, p, st.x, w, vdot=vd)
    got = {k: [a.copy() for a in (mm.position, mm.orientation, mm.velocity, mm.angular_velocity,
                                  mm.acceleration, mm.angular_acceleration)] for k, mm in mesh.items()
           if k != "generator_speed"}                 # motion meshes (generator_speed is a signal)
    # the unfused sequence on private buffers
    x = st.x.x
    nf, npt = w.O.shape[0], p.layout["n_points"]
    O, R, Jv, Jw = np.zeros((nf, 3)), np.zeros((nf, 3, 3)), np.zeros((nf, 3, n)), np.zeros((nf, 3, n))
    V, W, AB, WB = (np.zeros((nf, 3)) for _ in range(4))
    P_pos, P_Jv, P_vel, P_ab = np.zeros((npt, 3)), np.zeros((npt, 3, n)), np.zeros((npt, 3)), np.zeros((npt, 3))
    P_R, P_Jw, P_w, P_acc = np.zeros((npt, 3, 3)), np.zeros((npt, 3, n)), np.zeros((npt, 3)), np.zeros((npt, 3))
    P_R[:] = np.eye(3)
    ek.kinematics(x[:n], x[n:], u["blade_pitch"], p.reference_point, p.tower_base, p.tw_h, p.phi_fa, p.dphi_fa,
                  p.ax_fa, p.phi_ss, p.dphi_ss, p.ax_ss, p.ptfm_cm, p.nac_cm, p.apex_n, p.imu_n, p.tilt, p.hub_cm,
                  p.blade_az, p.precone, p.hub_rad, p.bl_r, p.oop, p.ip, p.doop, p.dip, p.ax_bl,
                  O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, P_R, P_Jw, P_w, np.zeros(ek.KIN_WORK))
    L = p.layout
    for name, first, cnt, with_acc in (("tower", L["tower0"], p.n_tower + 1, True),
                                       ("blades", L["blade0"], p.n_blades * (p.n_blade_nodes + 1), False)):
        ref = [np.zeros_like(a) for a in got[name]]
        ed.fill_meshes(P_pos, P_R, P_vel, P_w, P_Jv, P_Jw, P_ab, p.act, p.nact, vd, P_acc, O, R, V, W, Jw, WB,
                       first, cnt, *ref, with_acc)
        for a, b in zip(got[name], ref):
            np.testing.assert_array_equal(a, b)
    for name, fr, ip in (("hub", ek.F_H, L["apex"]), ("nacelle", ek.F_N, L["tower_top"])):
        ref = [np.zeros_like(a) for a in got[name]]
        ed.fill_frame_node(fr, ip, O, R, W, Jw, WB, P_pos, P_vel, P_acc, vd, *ref)
        for a, b in zip(got[name], ref):
            np.testing.assert_array_equal(a, b)


def test_split_kernel_calls_equal_one_call_kernels(structure):
    from openfloat.modules.structure import elastic_record as er
    from openfloat.modules.structure import elastic_step as es

    st = structure
    m, p, w = st.module, st.p, st.w
    n = m.n_dof
    rng = np.random.default_rng(11)
    u = _inputs_with_random_loads(st, rng)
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
