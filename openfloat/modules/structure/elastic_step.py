"""Fused numba kernels of one flexible-structure evaluation on the packed buffers (elastic_pack).

``motion``   kinematics (skipped when state and pitch equal the cached ones) + motion meshes
``dynamics`` kinematics (cached) + ``forces``: mass matrix and forces (Kane, beams as composite bodies:
             elastic_dynamics.assemble_composite, equal to assemble to round-off) +
             node-wise and point loads + generator/brake/yaw drive + rotor lock
``qdot``     dq/dt from the speeds (Tait-Bryan rates of the platform)

Kinematics, meshes and loads use the same terms in the same order as the unfused kernels
(identical results); the mass matrix sums each beam as a composite body (round-off level
differences, O(points x DOFs) instead of O(points x DOFs^2)). Removed as well: the per-call
cost of 25-43 numba arguments and the Python glue between the calls.

Cache note: numba keys a cached kernel on the hash of its own file, so a change of a callee in
elastic_kinematics / elastic_dynamics (inlined or not) needs an edit here too (touching the file
is not enough); the same holds for elastic_record, which calls ensure_kinematics.
(elastic_kinematics' helpers are inlined by LLVM, not in numba IR, since issue 19.)
ElasticTurbine calls ``ensure_kinematics`` and then ``fill_meshes`` / ``forces`` /
elastic_record.fill_channels, not the ``motion`` / ``dynamics`` / ``record_channels`` wrappers: each
kernel that calls ensure_kinematics links, optimises and compiles the kinematics again (about 3 s
of a first run each, issue 19), for one more dispatch (~0.3 us) per call.

No runtime: the kernels allocate nothing (scratch is carved from the work buffer, the view
helpers are inlined) and are compiled with ``_nrt=False``, so no reference counting of the array
views at each call of the kinematics / assembly kernels; an allocation fails at compile time.
"""

from __future__ import annotations

import numba
import numpy as np

from openfloat.modules.structure import elastic_dynamics as ed
from openfloat.modules.structure import elastic_kinematics as ek
from openfloat.modules.structure.elastic_pack import (FP, IH_APEX, IH_BLADE0, IH_FOFF, IH_GEAZ_ON, IH_N,
                                                      IH_NB, IH_NBN, IH_NBODY, IH_NGROUP, IH_NSINGLE, IH_NPT, IH_NT, IH_TOP,
                                                      IH_TOWER0, IP_OFF, S_GEAR, S_GRAVITY, S_HUB_CM,
                                                      S_HUB_RAD, S_TILT, WK, WK_OFF)

LOCK_TIME = 0.05  # s, time constant of the rotor lock

# float parameter indices
_REF, _TBASE, _TWH, _PHIFA, _DPHIFA, _AXFA = FP["reference_point"], FP["tower_base"], FP["tw_h"], FP["phi_fa"], \
    FP["dphi_fa"], FP["ax_fa"]
_PHISS, _DPHISS, _AXSS = FP["phi_ss"], FP["dphi_ss"], FP["ax_ss"]
_PCM, _NCM, _APEX, _IMU = FP["ptfm_cm"], FP["nac_cm"], FP["apex_n"], FP["imu_n"]
_BAZ, _PRECONE, _BLR, _OOP, _IP, _DOOP, _DIP, _AXBL = FP["blade_az"], FP["precone"], FP["bl_r"], FP["oop"], \
    FP["ip"], FP["doop"], FP["dip"], FP["ax_bl"]
_MASS, _BINER, _SHAFT, _K, _C, _Q0, _BSCALE, _SCAL = FP["masses"], FP["body_inertia"], FP["shaft_axis_n"], \
    FP["K"], FP["C"], FP["q_neutral"], FP["body_scale"], FP["scalars"]
# work indices
_O, _R, _JV, _JW, _V, _W, _AB, _WB = WK["O"], WK["R"], WK["Jv"], WK["Jw"], WK["V"], WK["W"], WK["AB"], WK["WB"]
_PPOS, _PJV, _PVEL, _PAB, _PR, _PJW, _PW, _PACC = WK["P_pos"], WK["P_Jv"], WK["P_vel"], WK["P_ab"], WK["P_R"], \
    WK["P_Jw"], WK["P_w"], WK["P_acc"]
_KW, _DW, _M, _F, _VD, _XC, _PC, _PIT = WK["kin_work"], WK["dyn_work"], WK["M"], WK["f"], WK["vdot"], \
    WK["x_cached"], WK["pitch_cached"], WK["pitch"]
_MT, _MB, _MP, _MH, _MN = WK["mt_p"], WK["mb_p"], WK["mp_p"], WK["mh_p"], WK["mn_p"]
_LP, _LT, _LB, _LH, _LN = WK["lp_f"], WK["lt_f"], WK["lb_f"], WK["lh_f"], WK["ln_f"]


@numba.njit(cache=True, inline="always")
def _v1(b, o, a):
    return b[o:o + a]


@numba.njit(cache=True, inline="always")
def _v2(b, o, a, c):
    return b[o:o + a * c].reshape((a, c))


@numba.njit(cache=True, inline="always")
def _v3(b, o, a, c, d):
    return b[o:o + a * c * d].reshape((a, c, d))


@numba.njit(cache=True, inline="always")
def _v4(b, o, a, c, d, e):
    return b[o:o + a * c * d * e].reshape((a, c, d, e))


@numba.njit(cache=True, inline="always")
def _fo(ib, k):
    return ib[IH_FOFF + k]


@numba.njit(cache=True, inline="always")
def _wo(ib, k):
    return ib[WK_OFF + k]


@numba.njit(cache=True, inline="always")
def _mesh(wb, ib, k0, nn):
    """(position, orientation, velocity, angular velocity, acceleration, angular acceleration)
    views of the mesh whose first work array has index k0."""
    return (_v2(wb, _wo(ib, k0), nn, 3), _v3(wb, _wo(ib, k0 + 1), nn, 3, 3), _v2(wb, _wo(ib, k0 + 2), nn, 3),
            _v2(wb, _wo(ib, k0 + 3), nn, 3), _v2(wb, _wo(ib, k0 + 4), nn, 3), _v2(wb, _wo(ib, k0 + 5), nn, 3))


@numba.njit(cache=True, _nrt=False)
def ensure_kinematics(x, pitch, fb, ib, wb):
    """Copy ``pitch`` into the work pitch and run the kinematics unless (x, pitch) equal the cached
    ones (NaN never equal: the first call always computes). Returns True if computed."""
    n, nt, nb, nbn, npt = ib[IH_N], ib[IH_NT], ib[IH_NB], ib[IH_NBN], ib[IH_NPT]
    xc = _v1(wb, _wo(ib, _XC), 2 * n)
    pc = _v1(wb, _wo(ib, _PC), nb)
    pw = _v1(wb, _wo(ib, _PIT), nb)
    for i in range(nb):
        pw[i] = pitch[i]
    same = True
    for i in range(2 * n):
        if not (x[i] == xc[i]):
            same = False
            break
    if same:
        for i in range(nb):
            if not (pw[i] == pc[i]):
                same = False
                break
    if same:
        return False
    nt1, nbn1, nf = nt + 1, nbn + 1, ek.F_C0 + 2 * nb
    sc = _v1(fb, _fo(ib, _SCAL), 5)
    ek.kinematics(x[:n], x[n:], pw,
                  _v1(fb, _fo(ib, _REF), 3), _v1(fb, _fo(ib, _TBASE), 3), _v1(fb, _fo(ib, _TWH), nt1),
                  _v2(fb, _fo(ib, _PHIFA), 2, nt1), _v2(fb, _fo(ib, _DPHIFA), 2, nt1),
                  _v3(fb, _fo(ib, _AXFA), 2, 2, nt1),
                  _v2(fb, _fo(ib, _PHISS), 2, nt1), _v2(fb, _fo(ib, _DPHISS), 2, nt1),
                  _v3(fb, _fo(ib, _AXSS), 2, 2, nt1),
                  _v1(fb, _fo(ib, _PCM), 3), _v1(fb, _fo(ib, _NCM), 3), _v1(fb, _fo(ib, _APEX), 3),
                  _v1(fb, _fo(ib, _IMU), 3), sc[S_TILT], sc[S_HUB_CM],
                  _v1(fb, _fo(ib, _BAZ), nb), _v1(fb, _fo(ib, _PRECONE), nb), sc[S_HUB_RAD],
                  _v1(fb, _fo(ib, _BLR), nbn1),
                  _v3(fb, _fo(ib, _OOP), nb, 3, nbn1), _v3(fb, _fo(ib, _IP), nb, 3, nbn1),
                  _v3(fb, _fo(ib, _DOOP), nb, 3, nbn1), _v3(fb, _fo(ib, _DIP), nb, 3, nbn1),
                  _v4(fb, _fo(ib, _AXBL), nb, 3, 3, nbn1),
                  _v2(wb, _wo(ib, _O), nf, 3), _v3(wb, _wo(ib, _R), nf, 3, 3), _v3(wb, _wo(ib, _JV), nf, 3, n),
                  _v3(wb, _wo(ib, _JW), nf, 3, n), _v2(wb, _wo(ib, _V), nf, 3), _v2(wb, _wo(ib, _W), nf, 3),
                  _v2(wb, _wo(ib, _AB), nf, 3), _v2(wb, _wo(ib, _WB), nf, 3),
                  _v2(wb, _wo(ib, _PPOS), npt, 3), _v3(wb, _wo(ib, _PJV), npt, 3, n),
                  _v2(wb, _wo(ib, _PVEL), npt, 3), _v2(wb, _wo(ib, _PAB), npt, 3),
                  _v3(wb, _wo(ib, _PR), npt, 3, 3), _v3(wb, _wo(ib, _PJW), npt, 3, n),
                  _v2(wb, _wo(ib, _PW), npt, 3), _v1(wb, _wo(ib, _KW), ek.KIN_WORK))
    for i in range(2 * n):
        xc[i] = x[i]
    for i in range(nb):
        pc[i] = pw[i]
    return True


@numba.njit(cache=True, _nrt=False)
def fill_meshes(fb, ib, wb):
    """Motion meshes (tower, blades, platform, hub, nacelle) from the current kinematics and the
    work vdot (point accelerations of all points refreshed)."""
    n, nt, nb, nbn, npt = ib[IH_N], ib[IH_NT], ib[IH_NB], ib[IH_NBN], ib[IH_NPT]
    nf = ek.F_C0 + 2 * nb
    act = _v2(ib, ib[IP_OFF], npt, n)
    nact = _v1(ib, ib[IP_OFF + 1], npt)
    P_pos, P_R, P_vel = _v2(wb, _wo(ib, _PPOS), npt, 3), _v3(wb, _wo(ib, _PR), npt, 3, 3), _v2(wb, _wo(ib, _PVEL), npt, 3)
    P_w, P_Jv, P_Jw = _v2(wb, _wo(ib, _PW), npt, 3), _v3(wb, _wo(ib, _PJV), npt, 3, n), _v3(wb, _wo(ib, _PJW), npt, 3, n)
    P_ab, P_acc = _v2(wb, _wo(ib, _PAB), npt, 3), _v2(wb, _wo(ib, _PACC), npt, 3)
    O, R, V, W = _v2(wb, _wo(ib, _O), nf, 3), _v3(wb, _wo(ib, _R), nf, 3, 3), _v2(wb, _wo(ib, _V), nf, 3), \
        _v2(wb, _wo(ib, _W), nf, 3)
    Jw, WB = _v3(wb, _wo(ib, _JW), nf, 3, n), _v2(wb, _wo(ib, _WB), nf, 3)
    vd = _v1(wb, _wo(ib, _VD), n)
    t0, nmt = ib[IH_TOWER0], nt + 1
    b0, nmb = ib[IH_BLADE0], nb * (nbn + 1)
    tp, tR, tv, tw, ta, tal = _mesh(wb, ib, _MT, nmt)
    bp, bR, bv, bw, ba, bal = _mesh(wb, ib, _MB, nmb)
    # a_i = Jv_i vdot + a_b,i for every point and alpha_i = Jw_i vdot for the beam nodes, the six
    # sums interleaved (same terms in the same order as elastic_dynamics.point_accelerations /
    # fill_meshes: identical results, six independent dependency chains instead of one)
    for ip in range(npt):
        if t0 <= ip < t0 + nmt:
            node, j = 1, ip - t0
        elif b0 <= ip < b0 + nmb:
            node, j = 2, ip - b0
        else:
            node, j = 0, 0
        s0, s1, s2 = P_ab[ip, 0], P_ab[ip, 1], P_ab[ip, 2]
        na = nact[ip]
        if node == 0:
            for ia in range(na):
                a = act[ip, ia]
                va = vd[a]
                s0 += P_Jv[ip, 0, a] * va
                s1 += P_Jv[ip, 1, a] * va
                s2 += P_Jv[ip, 2, a] * va
            P_acc[ip, 0], P_acc[ip, 1], P_acc[ip, 2] = s0, s1, s2
            continue
        r0 = 0.0
        r1 = 0.0
        r2 = 0.0
        for ia in range(na):
            a = act[ip, ia]
            va = vd[a]
            s0 += P_Jv[ip, 0, a] * va
            s1 += P_Jv[ip, 1, a] * va
            s2 += P_Jv[ip, 2, a] * va
            r0 += P_Jw[ip, 0, a] * va
            r1 += P_Jw[ip, 1, a] * va
            r2 += P_Jw[ip, 2, a] * va
        P_acc[ip, 0], P_acc[ip, 1], P_acc[ip, 2] = s0, s1, s2
        if node == 1:
            mpos, mR_, mvel, mw_, macc, malpha = tp, tR, tv, tw, ta, tal
        else:
            mpos, mR_, mvel, mw_, macc, malpha = bp, bR, bv, bw, ba, bal
        macc[j, 0], macc[j, 1], macc[j, 2] = s0, s1, s2
        malpha[j, 0], malpha[j, 1], malpha[j, 2] = r0, r1, r2
        for i in range(3):
            mpos[j, i] = P_pos[ip, i]
            mvel[j, i] = P_vel[ip, i]
            mw_[j, i] = P_w[ip, i]
            for k in range(3):
                mR_[j, i, k] = P_R[ip, i, k]
    mp, mR, mv, mw, ma, mal = _mesh(wb, ib, _MP, 1)
    ed.fill_frame_node(int(ek.F_P), int(0), O, R, W, Jw, WB, P_pos, P_vel, P_acc, vd, mp, mR, mv, mw, ma, mal)
    for i in range(3):
        mp[0, i] = O[ek.F_P, i]
        mv[0, i] = V[ek.F_P, i]
        ma[0, i] = vd[i]
    mp, mR, mv, mw, ma, mal = _mesh(wb, ib, _MH, 1)
    ed.fill_frame_node(int(ek.F_H), ib[IH_APEX], O, R, W, Jw, WB, P_pos, P_vel, P_acc, vd, mp, mR, mv, mw, ma, mal)
    mp, mR, mv, mw, ma, mal = _mesh(wb, ib, _MN, 1)
    ed.fill_frame_node(int(ek.F_N), ib[IH_TOP], O, R, W, Jw, WB, P_pos, P_vel, P_acc, vd, mp, mR, mv, mw, ma, mal)


@numba.njit(cache=True, _nrt=False)
def motion(x, pitch, fb, ib, wb):
    """Kinematics (if the state or pitch changed) and the motion meshes (ElasticTurbine calls the two
    kernels itself: module docstring)."""
    ensure_kinematics(x, pitch, fb, ib, wb)
    fill_meshes(fb, ib, wb)


@numba.njit(cache=True, _nrt=False)
def dynamics(x, pitch, fb, ib, wb, gen_torque, brake_torque, yaw_moment, rotor_locked):
    """Kinematics (unless cached) and :func:`forces`."""
    ensure_kinematics(x, pitch, fb, ib, wb)
    forces(x, fb, ib, wb, gen_torque, brake_torque, yaw_moment, rotor_locked)


@numba.njit(cache=True, _nrt=False)
def forces(x, fb, ib, wb, gen_torque, brake_torque, yaw_moment, rotor_locked):
    """Fill the work M (n, n) and f (n,) from the current kinematics (:func:`ensure_kinematics` first):
    Kane's equations (elastic_dynamics.assemble), the loads of
    the packed load inputs, generator torque and HSS brake (regularised by tanh over 0.01 rad/s of
    generator speed), yaw moment, and the rotor lock (row of the generator azimuth replaced by
    a first-order decay of its speed over LOCK_TIME)."""
    n, nt, nb, nbn, npt, nbody = ib[IH_N], ib[IH_NT], ib[IH_NB], ib[IH_NBN], ib[IH_NPT], ib[IH_NBODY]
    nf = ek.F_C0 + 2 * nb
    sc = _v1(fb, _fo(ib, _SCAL), 5)
    gear = sc[S_GEAR]
    act = _v2(ib, ib[IP_OFF], npt, n)
    nact = _v1(ib, ib[IP_OFF + 1], npt)
    body_frame = _v1(ib, ib[IP_OFF + 2], nbody)
    P_Jv, P_Jw, P_ab = _v3(wb, _wo(ib, _PJV), npt, 3, n), _v3(wb, _wo(ib, _PJW), npt, 3, n), \
        _v2(wb, _wo(ib, _PAB), npt, 3)
    R, Jw, W, WB = _v3(wb, _wo(ib, _R), nf, 3, 3), _v3(wb, _wo(ib, _JW), nf, 3, n), _v2(wb, _wo(ib, _W), nf, 3), \
        _v2(wb, _wo(ib, _WB), nf, 3)
    M, f = _v2(wb, _wo(ib, _M), n, n), _v1(wb, _wo(ib, _F), n)
    q, v = x[:n], x[n:]
    groups = _v2(ib, ib[IP_OFF + 3], ib[IH_NGROUP], 6)
    singles = _v1(ib, ib[IP_OFF + 4], ib[IH_NSINGLE])
    P_pos, O, Jv = _v2(wb, _wo(ib, _PPOS), npt, 3), _v2(wb, _wo(ib, _O), nf, 3), _v3(wb, _wo(ib, _JV), nf, 3, n)
    ed.assemble_composite(q, v, sc[S_GRAVITY], _v1(fb, _fo(ib, _MASS), npt), act, nact, P_pos, P_Jv, P_ab, O, Jv,
                groups, singles, body_frame, _v3(fb, _fo(ib, _BINER), nbody, 3, 3), _v1(fb, _fo(ib, _BSCALE), nbody), R, Jw, W, WB,
                _v1(fb, _fo(ib, _SHAFT), 3), gear, ek.I_GEAZ, _v2(fb, _fo(ib, _K), n, n),
                _v2(fb, _fo(ib, _C), n, n), _v1(fb, _fo(ib, _Q0), n), M, f, _v1(wb, _wo(ib, _DW), ed.dyn_work_size(n)))
    lpf, lpm = _v2(wb, _wo(ib, _LP), 1, 3), _v2(wb, _wo(ib, _LP + 1), 1, 3)
    for i in range(3):
        f[i] += lpf[0, i]
    for i in range(3):
        f[3 + i] += lpm[0, i]
    ed.add_point_loads(ib[IH_TOWER0], _v2(wb, _wo(ib, _LT), nt + 1, 3), _v2(wb, _wo(ib, _LT + 1), nt + 1, 3),
                       P_Jv, P_Jw, act, nact, True, f)
    nmb = nb * (nbn + 1)
    ed.add_point_loads(ib[IH_BLADE0], _v2(wb, _wo(ib, _LB), nmb, 3), _v2(wb, _wo(ib, _LB + 1), nmb, 3),
                       P_Jv, P_Jw, act, nact, True, f)
    ed.add_frame_load(int(ek.F_H), ib[IH_APEX], _v1(wb, _wo(ib, _LH), 3), _v1(wb, _wo(ib, _LH + 1), 3), P_Jv, Jw, f)
    ed.add_frame_load(int(ek.F_N), ib[IH_TOP], _v1(wb, _wo(ib, _LN), 3), _v1(wb, _wo(ib, _LN + 1), 3), P_Jv, Jw, f)
    gen_speed = v[ek.I_GEAZ]
    brake = brake_torque[0]
    f[ek.I_GEAZ] -= gear * (gen_torque[0] + brake * np.tanh(gen_speed * gear / 1e-2))
    f[ek.I_YAW] += yaw_moment[0]
    if rotor_locked[0] >= 0.5 and ib[IH_GEAZ_ON] != 0:
        k = ek.I_GEAZ
        for j in range(n):
            M[k, j] = 0.0
        M[k, k] = 1.0
        f[k] = -gen_speed / LOCK_TIME


@numba.njit(cache=True, _nrt=False)
def qdot(x, out):
    """dq/dt = u except the platform angles: Tait-Bryan rates from the inertial angular velocity."""
    n = out.shape[0]
    for i in range(n):
        out[i] = x[n + i]
    th, ps = x[4], x[5]
    ct, st = np.cos(th), np.sin(th)
    cp, sp = np.cos(ps), np.sin(ps)
    u3, u4, u5 = x[n + 3], x[n + 4], x[n + 5]
    phid = (cp * u3 + sp * u4) / ct
    out[3] = phid
    out[4] = -sp * u3 + cp * u4
    out[5] = u5 + st * phid
