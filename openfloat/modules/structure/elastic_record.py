"""ElastoDyn-named output channels of the flexible turbine (order of elastic_channels.ALL_CHANNELS)
from the kinematics workspace, in one numba call on the packed buffers (ElasticTurbine.record).

    platform   position - reference point, Tait-Bryan angles [deg], velocities, accelerations
    tower base cut loads of all points above it (elastic_dynamics.cut_loads) plus the rotational
               inertia of nacelle, generator and hub (:func:`body_torques`), in platform axes [kN, kN-m]
    tower top  modal deflections, accelerations along the tower-top axes; nacelle IMU along x_s
    blade 1    root moments in the coned root frame, tip deflections along x_c1 / y_c1
    drivetrain rotor / generator speed [rpm], azimuth [deg, 0..360), yaw [deg], low-speed shaft
               torque (rotor points + hub inertia about the apex, along x_s) [kN-m]

Same terms in the same order as the former numpy implementation; the 3-term dot and matrix-vector
products are plain left-to-right sums where numpy's BLAS fused multiply-adds (channels equal to a
few ulp: tests/unit/structure/test_structure_elastic_record.py). Small helpers are inlined by
LLVM (``forceinline``, compiled without numba's runtime): no per-call reference counting of their
array arguments, and typed once instead of at each of their ~40 call sites as numba-IR inlining
did (issue 19); integer constants are passed as int(...) (no Literal[int] specialisations).
Cache note: the inlined elastic_dynamics helpers are compiled into this file's cache: edit this
file when they change.
"""

from __future__ import annotations

import numba
import numpy as np

from openfloat.modules.structure import elastic_dynamics as ed
from openfloat.modules.structure import elastic_kinematics as ek
from openfloat.modules.structure.elastic_pack import (FP, IH_APEX, IH_BLADE0, IH_FOFF, IH_HUB_CM, IH_IMU, IH_N,
                                                      IH_NB, IH_NBN, IH_NBODY, IH_NPT, IH_NT, IH_TOP, IH_TOWER0,
                                                      IP_OFF, S_GEAR, S_GRAVITY, S_HUB_RAD, WK, WK_OFF)
from openfloat.modules.structure.elastic_step import _v1 as _v
from openfloat.modules.structure.elastic_step import _v2, _v3, ensure_kinematics  # inlined views; NRT-free

# packed parameter / work indices (numba reads module-level ints as constants, not dicts)
_SCAL, _MASS, _REF, _TBASE, _PHIFA, _PHISS, _BINER, _SHAFT = (FP[k] for k in (
    "scalars", "masses", "reference_point", "tower_base", "phi_fa", "phi_ss", "body_inertia", "shaft_axis_n"))
_O, _R, _JW, _W, _WB, _PPOS, _PJV, _PAB, _PACC, _VD, _XC = (WK[k] for k in (
    "O", "R", "Jw", "W", "WB", "P_pos", "P_Jv", "P_ab", "P_acc", "vdot", "x_cached"))
_EXTF, _EXTM, _RW, _LTF, _LTM, _LBF, _LBM, _LHF, _LHM, _LNF, _LNM, _PR = (WK[k] for k in (
    "ext_f", "ext_m", "rec_work", "lt_f", "lt_m", "lb_f", "lb_m", "lh_f", "lh_m", "ln_f", "ln_m", "P_R"))
_DEG = 180.0 / np.pi          # np.degrees: x * (180 / pi)
N_BASE = 41                   # channels before the ElastoDyn load channels (elastic_channels.TURBINE_CHANNELS)
_NAC, _HUB, _NBODY_ROTOR = 1, 3, 4   # body indices (build_params: platform, nacelle, generator, hub)


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _dot_col(R, fr, col, a):
    """R[fr][:, col] . a (3-vectors)."""
    return R[fr, 0, col] * a[0] + R[fr, 1, col] * a[1] + R[fr, 2, col] * a[2]


@numba.njit(cache=True, _nrt=False, forceinline=True)
def body_torques(first, last, body_frame, body_inertia, shaft_axis_n, gear_ratio, gen_speed, R, Jw, W, WB, vd,
                 work, out):
    """out = sum over the rigid bodies first..last-1 (indices in body_frame: 1 nacelle, 2 generator,
    3 hub) of -(I alpha + w x I w), inertial axes; the generator (frame -1) spins about the shaft
    axis of the nacelle frame at gear_ratio x the generator azimuth speed. ``work`` (>= 21,) scratch."""
    n = vd.shape[0]
    for i in range(3):
        out[i] = 0.0
    I = work[:9].reshape((3, 3))
    om, wb, al, ax = work[9:12], work[12:15], work[15:18], work[18:21]
    for i in range(3):
        ax[i] = 0.0
    for bi in range(first, last):
        fr = body_frame[bi]
        gen = fr < 0
        f = 2 if gen else fr
        for i in range(3):
            for j in range(3):
                v = 0.0
                for a in range(3):
                    t = 0.0
                    for b in range(3):
                        t += body_inertia[bi, a, b] * R[f, j, b]
                    v += R[f, i, a] * t
                I[i, j] = v
            om[i] = W[f, i]
            wb[i] = WB[f, i]
        rate = 0.0
        if gen:
            for i in range(3):
                ax[i] = R[f, i, 0] * shaft_axis_n[0] + R[f, i, 1] * shaft_axis_n[1] + R[f, i, 2] * shaft_axis_n[2]
            rate = gear_ratio * gen_speed
            c0 = om[1] * ax[2] - om[2] * ax[1]
            c1 = om[2] * ax[0] - om[0] * ax[2]
            c2 = om[0] * ax[1] - om[1] * ax[0]
            wb[0] += c0 * rate
            wb[1] += c1 * rate
            wb[2] += c2 * rate
            for i in range(3):
                om[i] += ax[i] * rate
        for i in range(3):
            s = 0.0
            for k in range(n):
                s += Jw[f, i, k] * vd[k]
            if gen:
                s += ax[i] * gear_ratio * vd[ek.I_GEAZ]
            al[i] = s + wb[i]
        h0 = I[0, 0] * om[0] + I[0, 1] * om[1] + I[0, 2] * om[2]
        h1 = I[1, 0] * om[0] + I[1, 1] * om[1] + I[1, 2] * om[2]
        h2 = I[2, 0] * om[0] + I[2, 1] * om[1] + I[2, 2] * om[2]
        out[0] -= I[0, 0] * al[0] + I[0, 1] * al[1] + I[0, 2] * al[2] + (om[1] * h2 - om[2] * h1)
        out[1] -= I[1, 0] * al[0] + I[1, 1] * al[1] + I[1, 2] * al[2] + (om[2] * h0 - om[0] * h2)
        out[2] -= I[2, 0] * al[0] + I[2, 1] * al[1] + I[2, 2] * al[2] + (om[0] * h1 - om[1] * h0)


@numba.njit(cache=True)
def record_channels(x, pitch, fb, ib, wb, gages, gage_l, sw, out):
    """Kinematics at state x and blade pitch (unless cached) and :func:`fill_channels`."""
    ensure_kinematics(x, pitch, fb, ib, wb)
    fill_channels(x, fb, ib, wb, gages, gage_l, sw, out)


@numba.njit(cache=True)
def fill_channels(x, fb, ib, wb, gages, gage_l, sw, out):
    """Fill ``out`` (elastic_channels.channel_specs(N_b, N_gages): the N_BASE channels, then the
    ElastoDyn load channels) at state x from the current kinematics (elastic_step.ensure_kinematics
    first; ElasticTurbine.record calls the two kernels), with the work
    vdot and the packed load inputs; refreshes the work point accelerations. ``gages`` (N_g, 5):
    blade, node, cos/sin of the structural twist, element length of each blade strain gage;
    ``gage_l`` ShftGagL [m]; ``sw`` (>= 18,) scratch."""
    n, nt, nb, nbn, npt, nbody = ib[IH_N], ib[IH_NT], ib[IH_NB], ib[IH_NBN], ib[IH_NPT], ib[IH_NBODY]
    t0, b0, top, apex = ib[IH_TOWER0], ib[IH_BLADE0], ib[IH_TOP], ib[IH_APEX]
    nf, nmt, nmb = ek.F_C0 + 2 * nb, nt + 1, nb * (nbn + 1)
    fo, wo = ib[IH_FOFF:IP_OFF], ib[WK_OFF:]
    sc = _v(fb, fo[_SCAL], 5)
    gear, g = sc[S_GEAR], sc[S_GRAVITY]
    masses = _v(fb, fo[_MASS], npt)
    ref, tbase = _v(fb, fo[_REF], 3), _v(fb, fo[_TBASE], 3)
    phi_fa, phi_ss = _v2(fb, fo[_PHIFA], 2, nmt), _v2(fb, fo[_PHISS], 2, nmt)
    body_frame = _v(ib, ib[IP_OFF + 2], nbody)
    body_inertia, shaft = _v3(fb, fo[_BINER], nbody, 3, 3), _v(fb, fo[_SHAFT], 3)
    act, nact = _v2(ib, ib[IP_OFF], npt, n), _v(ib, ib[IP_OFF + 1], npt)
    O, R = _v2(wb, wo[_O], nf, 3), _v3(wb, wo[_R], nf, 3, 3)
    Jw, W, WB = _v3(wb, wo[_JW], nf, 3, n), _v2(wb, wo[_W], nf, 3), _v2(wb, wo[_WB], nf, 3)
    P_pos, P_Jv, P_ab = _v2(wb, wo[_PPOS], npt, 3), _v3(wb, wo[_PJV], npt, 3, n), \
        _v2(wb, wo[_PAB], npt, 3)
    P_acc, vd = _v2(wb, wo[_PACC], npt, 3), _v(wb, wo[_VD], n)
    eF, eM = _v2(wb, wo[_EXTF], npt, 3), _v2(wb, wo[_EXTM], npt, 3)
    work = _v(wb, wo[_RW], 40)
    cut, tot, bt, pt = work[21:27], work[27:30], work[30:33], work[33:36]
    gen_speed = _v(wb, wo[_XC], 2 * n)[n + ek.I_GEAZ]
    q, v = x[:n], x[n:]
    ed.point_accelerations(P_Jv, P_ab, act, nact, vd, P_acc)
    for i in range(3):
        out[i] = q[i] - ref[i]
        out[3 + i] = q[3 + i] * _DEG
        out[6 + i] = v[i]
        out[9 + i] = v[3 + i] * _DEG
        out[12 + i] = vd[i]
        out[15 + i] = vd[3 + i] * _DEG
    # external loads per point: node-wise tower and blade loads, hub loads at the apex, nacelle
    # loads at the tower top
    lt_f, lt_m = _v2(wb, wo[_LTF], nmt, 3), _v2(wb, wo[_LTM], nmt, 3)
    lb_f, lb_m = _v2(wb, wo[_LBF], nmb, 3), _v2(wb, wo[_LBM], nmb, 3)
    lh_f, lh_m = _v(wb, wo[_LHF], 3), _v(wb, wo[_LHM], 3)
    ln_f, ln_m = _v(wb, wo[_LNF], 3), _v(wb, wo[_LNM], 3)
    for ip in range(npt):
        for i in range(3):
            if t0 <= ip < t0 + nmt:
                eF[ip, i], eM[ip, i] = lt_f[ip - t0, i], lt_m[ip - t0, i]
            elif ip >= b0:
                eF[ip, i], eM[ip, i] = lb_f[ip - b0, i], lb_m[ip - b0, i]
            else:
                eF[ip, i], eM[ip, i] = 0.0, 0.0
    for i in range(3):
        eF[apex, i] += lh_f[i]
        eM[apex, i] += lh_m[i]
        eF[top, i] += ln_f[i]
        eM[top, i] += ln_m[i]
    # tower base, platform axes
    for i in range(3):
        pt[i] = O[ek.F_P, i] + (R[ek.F_P, i, 0] * tbase[0] + R[ek.F_P, i, 1] * tbase[1] + R[ek.F_P, i, 2] * tbase[2])
    ed.cut_loads(t0, npt, pt, masses, P_pos, P_acc, eF, eM, g, cut)
    body_torques(int(_NAC), int(_NBODY_ROTOR), body_frame, body_inertia, shaft, gear, gen_speed, R, Jw, W, WB, vd,
                 work, bt)
    for i in range(3):
        cut[3 + i] += bt[i]
        sw[12 + i] = bt[i]
    for i in range(3):
        out[18 + i] = _dot_col(R, int(ek.F_P), i, cut[:3]) / 1e3
    for i in range(3):
        out[21 + i] = _dot_col(R, int(ek.F_P), i, cut[3:]) / 1e3
    # tower top and nacelle IMU
    out[24] = q[ek.I_FA1] * phi_fa[0, nt] + q[ek.I_FA2] * phi_fa[1, nt]
    out[25] = q[ek.I_SS1] * phi_ss[0, nt] + q[ek.I_SS2] * phi_ss[1, nt]
    out[26] = _dot_col(R, int(ek.F_T), int(0), P_acc[top])
    out[27] = _dot_col(R, int(ek.F_T), int(1), P_acc[top])
    out[28] = _dot_col(R, int(ek.F_S), int(0), P_acc[ib[IH_IMU]])
    # blade 1 root (coned root frame) and tip deflection
    fc = ek.F_C0
    hub_rad = sc[S_HUB_RAD]
    for i in range(3):
        pt[i] = O[fc, i] + R[fc, i, 2] * hub_rad
    ed.cut_loads(b0, b0 + nbn + 1, pt, masses, P_pos, P_acc, eF, eM, g, cut)
    out[29] = _dot_col(R, fc, int(0), cut[3:]) / 1e3
    out[30] = _dot_col(R, fc, int(1), cut[3:]) / 1e3
    for i in range(3):
        pt[i] = P_pos[b0 + nbn, i] - O[fc, i]
    oop = _dot_col(R, fc, int(0), pt)
    out[31] = oop
    out[32] = _dot_col(R, fc, int(1), pt)
    out[33] = oop
    # drivetrain
    rot_speed = v[ek.I_GEAZ] + v[ek.I_DRTR]
    out[34] = rot_speed * 30.0 / np.pi
    out[35] = v[ek.I_GEAZ] * gear * 30.0 / np.pi
    out[36] = ((q[ek.I_GEAZ] + q[ek.I_DRTR]) * _DEG) % 360.0
    out[37] = q[ek.I_YAW] * _DEG
    # low-speed shaft torque: loads on the rotor (hub + blades) about the apex, along x_s
    ed.cut_loads(ib[IH_HUB_CM], apex + 1, P_pos[apex], masses, P_pos, P_acc, eF, eM, g, cut)
    for i in range(3):
        tot[i] = cut[3 + i]
        sw[i] = cut[i]
    ed.cut_loads(b0, npt, P_pos[apex], masses, P_pos, P_acc, eF, eM, g, cut)
    body_torques(int(_HUB), int(_NBODY_ROTOR), body_frame, body_inertia, shaft, gear, gen_speed, R, Jw, W, WB, vd,
                 work, bt)
    for i in range(3):
        tot[i] += cut[3 + i] + bt[i]
    out[38] = _dot_col(R, int(ek.F_S), int(0), tot) / 1e3
    out[39] = q[ek.I_FA1] + q[ek.I_FA2]
    out[40] = q[ek.I_SS1] + q[ek.I_SS2]
    # ---- ElastoDyn load channels (CalcOutput; elastic_channels.load_channels, same order) ----
    # low-speed shaft at the apex (FrcPRot, MomLPRot) in the rotating hub frame a = H
    for i in range(3):
        sw[i] += cut[i]
    o = N_BASE
    out[o] = _dot_col(R, int(ek.F_H), int(0), sw) / 1e3
    out[o + 1] = _dot_col(R, int(ek.F_H), int(1), sw) / 1e3
    out[o + 2] = _dot_col(R, int(ek.F_H), int(2), sw) / 1e3
    out[o + 3] = _dot_col(R, int(ek.F_H), int(1), tot) / 1e3
    out[o + 4] = _dot_col(R, int(ek.F_H), int(2), tot) / 1e3
    out[o + 5] = out[o + 3] + gage_l * out[o + 2]          # LSSGagMya = LSSTipMya + ShftGagL LSShftFza
    out[o + 6] = out[o + 4] - gage_l * out[o + 1]          # LSSGagMza = LSSTipMza - ShftGagL LSShftFya
    # yaw bearing (FrcONcRt, MomBNcRt): nacelle, generator, rotor and the nacelle loads, about the
    # tower top, in the tower-top frame p = T
    ed.cut_loads(top + 1, npt, P_pos[top], masses, P_pos, P_acc, eF, eM, g, cut)
    for i in range(3):
        sw[3 + i] = cut[i] + ln_f[i]
        sw[6 + i] = cut[3 + i] + ln_m[i] + sw[12 + i]
    for i in range(3):
        out[o + 7 + i] = _dot_col(R, int(ek.F_T), i, sw[3:6]) / 1e3
        out[o + 10 + i] = _dot_col(R, int(ek.F_T), i, sw[6:9]) / 1e3
    # nacelle angular acceleration (AngAccER) along the shaft axes xs, ys, zs [deg/s^2]
    for i in range(3):
        s = WB[ek.F_N, i]
        for k in range(n):
            s += Jw[ek.F_N, i, k] * vd[k]
        sw[9 + i] = s
    for i in range(3):
        out[o + 13 + i] = _dot_col(R, int(ek.F_S), i, sw[9:12]) * _DEG
    out[o + 16] = 0.0                                      # TTDspTwst: no tower torsion (ElastoDyn: 0)
    # blade roots (FrcS0B, MomH0B) about the root point, coned c and pitched b frames
    c0 = o + 17
    for kb in range(nb):
        fc, fj, s0 = ek.F_C0 + kb, ek.F_C0 + nb + kb, b0 + kb * (nbn + 1)
        for i in range(3):
            pt[i] = O[fc, i] + R[fc, i, 2] * hub_rad
        ed.cut_loads(s0, s0 + nbn + 1, pt, masses, P_pos, P_acc, eF, eM, g, cut)
        c = c0 + 9 * kb
        for i in range(3):
            out[c + i] = _dot_col(R, fc, i, cut[:3]) / 1e3
        out[c + 3] = _dot_col(R, fj, int(0), cut[:3]) / 1e3
        out[c + 4] = _dot_col(R, fj, int(1), cut[:3]) / 1e3
        out[c + 5] = _dot_col(R, fj, int(0), cut[3:]) / 1e3
        out[c + 6] = _dot_col(R, fj, int(1), cut[3:]) / 1e3
        out[c + 7] = _dot_col(R, fc, int(2), cut[3:]) / 1e3
        out[c + 8] = 0.0                                   # TwstDefl: no blade torsion (ElastoDyn: 0)
        if kb > 0:
            cm = c0 + 9 * nb + 2 * (kb - 1)
            out[cm] = _dot_col(R, fc, int(0), cut[3:]) / 1e3
            out[cm + 1] = _dot_col(R, fc, int(1), cut[3:]) / 1e3
    # blade strain gages: loads of the nodes beyond the gage node and of half its element (force
    # arm dr/4 along the blade axis), about the gage node, in its local structural frame n
    P_R = _v3(wb, wo[_PR], npt, 3, 3)
    c0 = c0 + 9 * nb + 2 * (nb - 1)
    for ig in range(gages.shape[0]):
        kb, jn = int(gages[ig, 0]), int(gages[ig, 1])
        cs, sn, dr = gages[ig, 2], gages[ig, 3], gages[ig, 4]
        s0 = b0 + kb * (nbn + 1)
        ip = s0 + jn
        fj = ek.F_C0 + nb + kb
        ed.cut_loads(ip + 1, s0 + nbn + 1, P_pos[ip], masses, P_pos, P_acc, eF, eM, g, cut)
        m = masses[ip]
        F0 = 0.5 * (eF[ip, 0] - m * P_acc[ip, 0])
        F1 = 0.5 * (eF[ip, 1] - m * P_acc[ip, 1])
        F2 = 0.5 * (eF[ip, 2] - m * (g + P_acc[ip, 2]))
        a = 0.25 * dr
        r0, r1, r2 = a * R[fj, 0, 2], a * R[fj, 1, 2], a * R[fj, 2, 2]
        sw[0] = cut[3] + r1 * F2 - r2 * F1 + 0.5 * eM[ip, 0]
        sw[1] = cut[4] + r2 * F0 - r0 * F2 + 0.5 * eM[ip, 1]
        sw[2] = cut[5] + r0 * F1 - r1 * F0 + 0.5 * eM[ip, 2]
        for i in range(3):
            sw[3 + i] = cs * P_R[ip, i, 0] - sn * P_R[ip, i, 1]
            sw[6 + i] = sn * P_R[ip, i, 0] + cs * P_R[ip, i, 1]
        c = c0 + 3 * ig
        out[c] = (sw[0] * sw[3] + sw[1] * sw[4] + sw[2] * sw[5]) / 1e3
        out[c + 1] = (sw[0] * sw[6] + sw[1] * sw[7] + sw[2] * sw[8]) / 1e3
        out[c + 2] = (sw[0] * P_R[ip, 0, 2] + sw[1] * P_R[ip, 1, 2] + sw[2] * P_R[ip, 2, 2]) / 1e3
    # nacelle IMU acceleration along ys, zs; blades 2..N tip deflections in their coned frames
    c = c0 + 3 * gages.shape[0]
    imu = ib[IH_IMU]
    out[c] = _dot_col(R, int(ek.F_S), int(1), P_acc[imu])
    out[c + 1] = _dot_col(R, int(ek.F_S), int(2), P_acc[imu])
    for kb in range(1, nb):
        fc, s0 = ek.F_C0 + kb, b0 + kb * (nbn + 1)
        for i in range(3):
            pt[i] = P_pos[s0 + nbn, i] - O[fc, i]
        out[c + 2 * kb] = _dot_col(R, fc, int(0), pt)
        out[c + 2 * kb + 1] = _dot_col(R, fc, int(1), pt)
