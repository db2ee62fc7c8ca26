"""Per-evaluation cost of the flexible structure (full DOF set: platform 6 + tower 4 + yaw +
generator + drivetrain + 3 blades x 3 modes = 22 DOFs), NREL 5-MW, rotor spinning at 12.1 rpm.

A/B in the same process, interleaved (the machine is shared and noisy): the unfused kernel
sequence the module used before (kinematics, assemble, 4 load kernels, 2 mesh kernels, 3 frame
nodes: 25-43 numba arguments each) against the fused kernels on the packed buffers
(elastic_step.motion / dynamics: 5-9 arguments). Reports the median and the best of the repeats
(process CPU time).

  * kernels of one structural evaluation (kinematics + mass matrix/forces/loads + meshes + solve),
  * one module evaluation as the glue makes it per right-hand side (calc_output, mass_and_forces,
    solve),
  * one full Simulation.rhs (structure alone) and one rk4 step (4 rhs),
  * ElasticTurbine.record (once per committed step; the 41 base channels + the ElastoDyn load
    channels): the fused kernel (elastic_record) against the former numpy implementation of the 41
    base channels (tests/unit/structure/record_reference).
Target: the structure evaluation under 50 microseconds.

    python benchmarks/bench_structure_step.py
"""

from __future__ import annotations

import time

import numpy as np


def timings(fn, n=500, repeat=15):
    """Per-call times [us] of ``repeat`` batches of ``n`` calls (process CPU time: on the shared
    machine the wall clock counts the other processes' time slices)."""
    out = []
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(n):
            fn()
        out.append((time.process_time() - t0) / n * 1e6)
    return np.array(out)


def ab(fns: dict, n=500, rounds=15):
    """Interleaved batches of each function; {name: array of per-call us}."""
    res = {k: [] for k in fns}
    for _ in range(rounds):
        for k, fn in fns.items():
            res[k].append(timings(fn, n, 1)[0])
    return {k: np.array(v) for k, v in res.items()}


def main():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))     # the tests package (record reference)
    from tests.unit.structure.record_reference import record_reference

    from openfloat.glue.simulation import Simulation
    from openfloat.glue.solve import solve_enabled
    from openfloat.io.deck import validate_deck
    from openfloat.modules.structure import elastic_dynamics as ed
    from openfloat.modules.structure import elastic_kinematics as ek
    from openfloat.modules.structure import elastic_step as es
    from openfloat.modules.structure.elastic_channels import ALL_CHANNELS as ALL

    raw = {"openfloat": 1, "simulation": {"dt": 0.01, "t_max": 1.0, "integrator": "rk4"},
           "structure": {"model": "elastic",
                         "elastodyn": "{reference}/mit_nrel_tlp/openfast/NRELOffshrBsline5MW_MIT_NREL_TLP_ElastoDyn.dat",
                         "blade_files": ["rosco:NREL-5MW/NRELOffshrBsline5MW_Blade.dat"],
                         "yaw_spring": 9.02832e9, "initial": {"rotor_speed": 12.1, "tower_fa": 0.3}}}
    deck = validate_deck(raw, Path("bench.yaml").resolve())
    sim = Simulation(deck)
    st = sim.structure
    m, p, w = st.module, st.p, st.w
    n = m.n_dof
    y = st.x.x.copy()
    print(f"DOFs: {n} (enabled {int(p.enabled.sum())}), points {p.layout['n_points']}")
    ys = [y.copy(), y.copy()]
    ys[1][n + 6] += 1e-6          # alternate two states so the kinematics cache never hits
    k = [0]
    L = p.layout
    u = st.u
    work = np.zeros((n, n + 1))
    vd = np.zeros(n)
    ones = np.ones(p.body_frame.shape[0])

    def legacy():
        """The module's evaluation before the fusion (same kernels, one call each)."""
        k[0] ^= 1
        x = ys[k[0]]
        q, v = x[:n], x[n:]
        ek.kinematics(q, v, w.pitch, p.reference_point, p.tower_base, p.tw_h, p.phi_fa, p.dphi_fa, p.ax_fa,
                      p.phi_ss, p.dphi_ss, p.ax_ss, p.ptfm_cm, p.nac_cm, p.apex_n, p.imu_n, p.tilt, p.hub_cm,
                      p.blade_az, p.precone, p.hub_rad, p.bl_r, p.oop, p.ip, p.doop, p.dip, p.ax_bl,
                      w.O, w.R, w.Jv, w.Jw, w.V, w.W, w.AB, w.WB,
                      w.P_pos, w.P_Jv, w.P_vel, w.P_ab, w.P_R, w.P_Jw, w.P_w, w.kin_work)
        for name, first, cnt, wa in (("tower", L["tower0"], p.n_tower + 1, True),
                                     ("blades", L["blade0"], p.n_blades * (p.n_blade_nodes + 1), False)):
            mm = w.mesh[name]
            ed.fill_meshes(w.P_pos, w.P_R, w.P_vel, w.P_w, w.P_Jv, w.P_Jw, w.P_ab, p.act, p.nact, w.vdot,
                           w.P_acc, w.O, w.R, w.V, w.W, w.Jw, w.WB, first, cnt, mm.position, mm.orientation,
                           mm.velocity, mm.angular_velocity, mm.acceleration, mm.angular_acceleration, wa)
        for name, fr, ip in (("platform", ek.F_P, 0), ("hub", ek.F_H, L["apex"]),
                             ("nacelle", ek.F_N, L["tower_top"])):
            mm = w.mesh[name]
            ed.fill_frame_node(fr, ip, w.O, w.R, w.W, w.Jw, w.WB, w.P_pos, w.P_vel, w.P_acc, w.vdot,
                               mm.position, mm.orientation, mm.velocity, mm.angular_velocity,
                               mm.acceleration, mm.angular_acceleration)
        ed.assemble(q, v, p.gravity, p.masses, p.act, p.nact, w.P_Jv, w.P_ab, p.body_frame, p.body_inertia,
                    ones, w.R, w.Jw, w.W, w.WB, p.shaft_axis_n, p.gear_ratio, ek.I_GEAZ, p.K, p.C,
                    p.q_neutral, w.M, w.f, w.dyn_work)
        tl, bl, hl, nl = u["tower_loads"], u["blade_loads"], u["hub_loads"], u["nacelle_loads"]
        ed.add_point_loads(L["tower0"], tl.force, tl.moment, w.P_Jv, w.P_Jw, p.act, p.nact, True, w.f)
        ed.add_point_loads(L["blade0"], bl.force, bl.moment, w.P_Jv, w.P_Jw, p.act, p.nact, True, w.f)
        ed.add_frame_load(ek.F_H, L["apex"], hl.force[0], hl.moment[0], w.P_Jv, w.Jw, w.f)
        ed.add_frame_load(ek.F_N, L["tower_top"], nl.force[0], nl.moment[0], w.P_Jv, w.Jw, w.f)
        solve_enabled(w.M, w.f, p.enabled, work, vd)

    gt, bt, ym, lk = u["generator_torque"], u["hss_brake_torque"], u["yaw_moment"], u["rotor_locked"]

    def fused():
        k[0] ^= 1
        x = ys[k[0]]
        es.motion(x, w.pitch, p.fb, p.ib, w.wb)
        es.dynamics(x, w.pitch, p.fb, p.ib, w.wb, gt, bt, ym, lk)
        solve_enabled(w.M, w.f, p.enabled, work, vd)

    def kin_only():
        k[0] ^= 1
        es.ensure_kinematics(ys[k[0]], w.pitch, p.fb, p.ib, w.wb)

    def meshes_only():
        es.fill_meshes(p.fb, p.ib, w.wb)

    def dyn_only():       # kinematics cached
        es.dynamics(ys[k[0]], w.pitch, p.fb, p.ib, w.wb, gt, bt, ym, lk)

    def solve_only():
        solve_enabled(w.M, w.f, p.enabled, work, vd)

    def module_eval():
        k[0] ^= 1
        st.x.x = ys[k[0]]
        m.calc_output(0.0, u, p, st.x, w)
        M, f = m.mass_and_forces(0.0, u, p, st.x, w)
        solve_enabled(M, f, p.enabled, work, w.vdot)

    def rhs():
        k[0] ^= 1
        sim.rhs(0.0, ys[k[0]])

    for fn in (legacy, fused, kin_only, meshes_only, dyn_only, solve_only, module_eval, rhs):
        fn()
    r = ab({"legacy": legacy, "fused": fused})
    parts = ab({"kin": kin_only, "mesh": meshes_only, "dyn": dyn_only, "solve": solve_only})
    glue = ab({"module": module_eval, "rhs": rhs}, n=300)
    out_new, out_old = np.zeros(len(m.channels(p))), np.zeros(len(ALL))     # ElastoDyn load channels after ALL
    rec = ab({"rec_old": lambda: record_reference(u, p, st.x, w, out_old),
              "rec_new": lambda: m.record(0.0, u, None, p, st.x, w, out_new)}, n=300)
    med = {k2: float(np.median(v)) for d in (r, parts, glue, rec) for k2, v in d.items()}
    best = {k2: float(np.min(v)) for d in (r, parts, glue, rec) for k2, v in d.items()}
    print("                                    median      best   [us]")
    for label, key in (("kinematics (fused call)", "kin"), ("motion meshes", "mesh"),
                       ("mass matrix + forces + loads", "dyn"), ("solve (22 DOFs)", "solve"),
                       ("structure step, unfused kernels", "legacy"), ("structure step, fused kernels", "fused"),
                       ("module evaluation (glue calls)", "module"), ("Simulation.rhs (structure only)", "rhs"),
                       ("record, former numpy", "rec_old"), ("record, fused kernel", "rec_new")):
        print(f"{label:34s} {med[key]:8.1f}  {best[key]:8.1f}")
    print(f"fused / unfused (median of interleaved runs): {med['fused'] / med['legacy']:.2f}; "
          f"target 50 us: fused step ratio {med['fused'] / 50:.2f}, module evaluation {med['module'] / 50:.2f}")
    print(f"rk4 step ~ {4 * med['rhs']:.0f} us (4 rhs); record fused / numpy {med['rec_new'] / med['rec_old']:.2f} "
          f"(max channel difference {np.max(np.abs(out_new[:len(ALL)] - out_old) / np.maximum(np.abs(out_old), 1.0)):.1e}, "
          f"relative to max(|channel|, 1))")


if __name__ == "__main__":
    main()
