"""The former numpy implementation of ElasticTurbine.record (reference for the fused channel kernel
elastic_record.record_channels; also timed against it in benchmarks/bench_structure_step.py).

``matvec`` computes the 3x3 matrix-vector and (as a 1-row matrix) the 3-vector dot products: numpy's
``@`` (as the former implementation: BLAS, fused multiply-adds) or :func:`plain_matvec`
(left-to-right sums, the kernel's arithmetic)."""

import numpy as np

from openfloat.modules.structure import elastic_dynamics as ed
from openfloat.modules.structure import elastic_kinematics as ek
from openfloat.modules.structure import elastic_record as er
from openfloat.modules.structure import elastic_step as es


def numpy_matvec(A, b):
    return A @ b


def plain_matvec(A, b):
    A = np.atleast_2d(A)
    r = np.array([A[i, 0] * b[0] + A[i, 1] * b[1] + A[i, 2] * b[2] for i in range(A.shape[0])])
    return r if r.shape[0] > 1 else r[0]


def _body_torques(p, w, vd, first, last):
    tot = np.zeros(3)
    er.body_torques(first, last, p.body_frame, p.body_inertia, p.shaft_axis_n, p.gear_ratio,
                    float(w.x_cached[vd.shape[0] + ek.I_GEAZ]), w.R, w.Jw, w.W, w.WB, vd, np.zeros(21), tot)
    return tot


def record_reference(u, p, x, w, out, matvec=numpy_matvec):
    """Channels of ElasticTurbine.record as computed before the fused kernel (numpy, ~60 operations)."""
    n = x.x.shape[0] // 2
    pitch = u.get("blade_pitch")
    es.ensure_kinematics(x.x, w.pitch if pitch is None else pitch, p.fb, p.ib, w.wb)
    q, v = x.x[:n], x.x[n:]
    vd = w.vdot
    L = p.layout
    P_acc = np.zeros_like(w.P_acc)
    ed.point_accelerations(w.P_Jv, w.P_ab, p.act, p.nact, vd, P_acc)
    out[:3] = q[:3] - p.reference_point
    out[3:6] = np.degrees(q[3:6])
    out[6:9] = v[:3]
    out[9:12] = np.degrees(v[3:6])
    out[12:15] = vd[:3]
    out[15:18] = np.degrees(vd[3:6])
    k = 18
    npt = L["n_points"]
    eF, eM = np.zeros((npt, 3)), np.zeros((npt, 3))
    t0, b0 = L["tower0"], L["blade0"]
    tl, bl = u["tower_loads"], u["blade_loads"]
    eF[t0:t0 + p.n_tower + 1] = tl.force
    eM[t0:t0 + p.n_tower + 1] = tl.moment
    eF[b0:] = bl.force
    eM[b0:] = bl.moment
    eF[L["apex"]] += u["hub_loads"].force[0]
    eM[L["apex"]] += u["hub_loads"].moment[0]
    eF[L["tower_top"]] += u["nacelle_loads"].force[0]
    eM[L["tower_top"]] += u["nacelle_loads"].moment[0]
    RP = w.R[ek.F_P]
    base = w.O[ek.F_P] + matvec(RP, p.tower_base)
    cut = np.zeros(6)
    ed.cut_loads(t0, npt, base, p.masses, w.P_pos, P_acc, eF, eM, p.gravity, cut)
    cut[3:] += _body_torques(p, w, vd, 1, 4)
    out[k:k + 3] = matvec(RP.T, cut[:3]) / 1e3
    out[k + 3:k + 6] = matvec(RP.T, cut[3:]) / 1e3
    k += 6
    RT = w.R[ek.F_T]
    out[k] = q[ek.I_FA1] * p.phi_fa[0, -1] + q[ek.I_FA2] * p.phi_fa[1, -1]
    out[k + 1] = q[ek.I_SS1] * p.phi_ss[0, -1] + q[ek.I_SS2] * p.phi_ss[1, -1]
    a_top = P_acc[L["tower_top"]]
    out[k + 2] = matvec(RT[:, 0], a_top)
    out[k + 3] = matvec(RT[:, 1], a_top)
    out[k + 4] = matvec(w.R[ek.F_S][:, 0], P_acc[L["imu"]])
    k += 5
    fc = ek.F_C0
    Rc = w.R[fc]
    root = w.O[fc] + Rc[:, 2] * p.hub_rad
    nbn = p.n_blade_nodes
    ed.cut_loads(b0, b0 + nbn + 1, root, p.masses, w.P_pos, P_acc, eF, eM, p.gravity, cut)
    out[k] = matvec(Rc[:, 0], cut[3:]) / 1e3
    out[k + 1] = matvec(Rc[:, 1], cut[3:]) / 1e3
    tip = w.P_pos[b0 + nbn] - w.O[fc]
    oop = matvec(Rc[:, 0], tip)
    ipd = matvec(Rc[:, 1], tip)
    out[k + 2] = oop
    out[k + 3] = ipd
    out[k + 4] = oop
    k += 5
    rot_speed = v[ek.I_GEAZ] + v[ek.I_DRTR]
    out[k] = rot_speed * 30.0 / np.pi
    out[k + 1] = v[ek.I_GEAZ] * p.gear_ratio * 30.0 / np.pi
    out[k + 2] = np.degrees(q[ek.I_GEAZ] + q[ek.I_DRTR]) % 360.0
    out[k + 3] = np.degrees(q[ek.I_YAW])
    apex = w.P_pos[L["apex"]]
    ed.cut_loads(L["hub_cm"], L["apex"] + 1, apex, p.masses, w.P_pos, P_acc, eF, eM, p.gravity, cut)
    tot = cut[3:].copy()
    ed.cut_loads(b0, npt, apex, p.masses, w.P_pos, P_acc, eF, eM, p.gravity, cut)
    tot += cut[3:] + _body_torques(p, w, vd, 3, 4)
    out[k + 4] = matvec(w.R[ek.F_S][:, 0], tot) / 1e3
    k += 5
    out[k] = q[ek.I_FA1] + q[ek.I_FA2]
    out[k + 1] = q[ek.I_SS1] + q[ek.I_SS2]
