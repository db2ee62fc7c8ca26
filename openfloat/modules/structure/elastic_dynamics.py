"""Equations of motion of the flexible turbine (Kane's method over the kinematic chain; numba).

With the partial velocities Jv_i of the mass points, Jw_b of the rigid bodies and the bias
accelerations a_b,i, w_b,b at du/dt = 0 (elastic_kinematics), Kane's equations

    sum_i m_i Jv_i^T (Jv_i u' + a_b,i) + sum_b Jw_b^T (I_b (Jw_b u' + w_b,b) + w_b x I_b w_b)
        = sum_i Jv_i^T (m_i g + F_i) + sum_b Jw_b^T M_b - K q - C u + Q_drive

give M(q) u' = f(q, u) with

    M = sum_i m_i Jv_i^T Jv_i + sum_b Jw_b^T I_b Jw_b
    f = sum_i Jv_i^T (m_i g + F_i - m_i a_b,i) + sum_b Jw_b^T (M_b - I_b w_b,b - w_b x I_b w_b)
        - K (q - q_0) - C u + Q_drive

exact for the large platform rotations and for the nonlinear kinematics of the chain (no
small-angle terms other than the slope-based tower-top rotation). K holds the elastic modal
stiffnesses (ElastoDyn's generalized stiffness of the tower and blade modes), the drivetrain
and yaw springs; gravity and centrifugal stiffening come from the kinematics (bending
shortening). C is the structural damping (ElastoDyn: C_il = zeta_l K_il / (pi f_l)).
Q_drive: generator torque on the generator azimuth (-N_gear T_gen), yaw moment on the yaw DOF.
"""

from __future__ import annotations

import numba
import numpy as np

# Scratch layout of the ``work`` argument of assemble / assemble_composite (no allocation inside:
# the kernels are compiled without numba's runtime, ``_nrt=False``): rigid bodies (Jb, IJ: 3 x n
# each; Fz, Iw, Rf, wv, wbv: 27), then the composite-body sums (S, SF, SDF, Th, Lam, Gam, Mll, fl:
# 138; Cm, ThB: 3 x n each).
_BODY_FIXED = 27
_GROUP_FIXED = 138
# The helpers other kernels call (_add_point_mass, _bodies_and_springs, point_accelerations,
# cut_loads) are inlined by LLVM (forceinline, no runtime): typed once, not at each call site
# as numba-IR inlining did (compile time, issue 19); same operations, identical results.


@numba.njit(cache=True, inline="always")
def dyn_work_size(n):
    """Floats of scratch the assembly kernels carve from their work argument (n DOFs)."""
    return 12 * n + _BODY_FIXED + _GROUP_FIXED


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _add_point_mass(ip, m, gravity, act, nact, P_Jv, P_ab, M_out, f_out):
    """Kane terms of one mass point: M += m Jv^T Jv (upper triangle), f += Jv^T (-m (a_bias + g e_z))."""
    if m == 0.0:
        return
    na = nact[ip]
    F0 = -m * P_ab[ip, 0]
    F1 = -m * P_ab[ip, 1]
    F2 = -m * (gravity + P_ab[ip, 2])
    for ia in range(na):
        a = act[ip, ia]
        ja0, ja1, ja2 = P_Jv[ip, 0, a], P_Jv[ip, 1, a], P_Jv[ip, 2, a]
        f_out[a] += ja0 * F0 + ja1 * F1 + ja2 * F2
        for ib in range(ia, na):
            b = act[ip, ib]
            M_out[a, b] += m * (ja0 * P_Jv[ip, 0, b] + ja1 * P_Jv[ip, 1, b] + ja2 * P_Jv[ip, 2, b])


@numba.njit(cache=True, _nrt=False)
def assemble(q, u, gravity, masses, act, nact, P_Jv, P_ab,
             body_frame, body_inertia, body_axis_scale, R, Jw, W, WB,
             gen_axis_n, gear_ratio, i_geaz,
             K, C, q0, M_out, f_out, work):
    """Fill M_out (n, n) and f_out (n,) with the inertial, gravity, elastic and damping terms.

    masses (np,) with act (np, maxa)/nact (np,) the DOF columns each point depends on;
    bodies: body_frame (nb,) frame index (-1 = generator: nacelle frame plus gear_ratio times the
    generator azimuth about gen_axis_n), body_inertia (nb, 3, 3) in the frame's axes;
    work (>= dyn_work_size(n),) scratch."""
    n = q.shape[0]
    npts = masses.shape[0]
    if work.shape[0] < dyn_work_size(n):
        raise ValueError("assemble: work array shorter than dyn_work_size(n)")
    for a in range(n):
        f_out[a] = 0.0
        for b in range(n):
            M_out[a, b] = 0.0
    for ip in range(npts):
        _add_point_mass(ip, masses[ip], gravity, act, nact, P_Jv, P_ab, M_out, f_out)
    # rigid-body rotational inertia, symmetry, elastic and damping terms (shared with assemble_composite)
    _bodies_and_springs(q, u, body_frame, body_inertia, body_axis_scale, R, Jw, W, WB, gen_axis_n, gear_ratio,
                        i_geaz, K, C, q0, M_out, f_out, work)


@numba.njit(cache=True, _nrt=False)
def add_point_loads(first, force, moment, P_Jv, P_Jw, act, nact, with_moment, f_out):
    """f += Jv^T F (+ Jw^T M) for nodes first .. first + len(force) - 1 (node-wise loads)."""
    for j in range(force.shape[0]):
        ip = first + j
        F0, F1, F2 = force[j, 0], force[j, 1], force[j, 2]
        M0, M1, M2 = moment[j, 0], moment[j, 1], moment[j, 2]
        if F0 == 0.0 and F1 == 0.0 and F2 == 0.0 and M0 == 0.0 and M1 == 0.0 and M2 == 0.0:
            continue
        for ia in range(nact[ip]):
            a = act[ip, ia]
            s = P_Jv[ip, 0, a] * F0 + P_Jv[ip, 1, a] * F1 + P_Jv[ip, 2, a] * F2
            if with_moment:
                s += P_Jw[ip, 0, a] * M0 + P_Jw[ip, 1, a] * M1 + P_Jw[ip, 2, a] * M2
            f_out[a] += s


@numba.njit(cache=True, _nrt=False)
def add_frame_load(fr, ip, force, moment, P_Jv, Jw, f_out):
    """f += Jv_point^T F + Jw_frame^T M (a 1-node load at point ip of frame fr)."""
    n = f_out.shape[0]
    for a in range(n):
        f_out[a] += (P_Jv[ip, 0, a] * force[0] + P_Jv[ip, 1, a] * force[1] + P_Jv[ip, 2, a] * force[2]
                     + Jw[fr, 0, a] * moment[0] + Jw[fr, 1, a] * moment[1] + Jw[fr, 2, a] * moment[2])


@numba.njit(cache=True, _nrt=False, forceinline=True)
def point_accelerations(P_Jv, P_ab, act, nact, vdot, out):
    """a_i = Jv_i vdot + a_b,i for every point (the three components summed side by side: three
    independent dependency chains, each in the order of the active columns)."""
    for ip in range(P_Jv.shape[0]):
        s0, s1, s2 = P_ab[ip, 0], P_ab[ip, 1], P_ab[ip, 2]
        for ia in range(nact[ip]):
            a = act[ip, ia]
            va = vdot[a]
            s0 += P_Jv[ip, 0, a] * va
            s1 += P_Jv[ip, 1, a] * va
            s2 += P_Jv[ip, 2, a] * va
        out[ip, 0], out[ip, 1], out[ip, 2] = s0, s1, s2


@numba.njit(cache=True, _nrt=False, forceinline=True)
def cut_loads(first, last, point, masses, P_pos, P_acc, ext_force, ext_moment, gravity, out):
    """Loads transmitted across a cut onto the part holding the points first..last-1:
    F = sum (F_ext + m g - m a), M = sum (r - point) x (F_ext + m g - m a) + M_ext (inertial
    axes, about ``point``); ext_* (np, 3) external loads per point. Rigid-body rotational
    inertia terms are added by the caller."""
    for i in range(6):
        out[i] = 0.0
    for ip in range(first, last):
        m = masses[ip]
        F0 = ext_force[ip, 0] - m * P_acc[ip, 0]
        F1 = ext_force[ip, 1] - m * P_acc[ip, 1]
        F2 = ext_force[ip, 2] - m * (gravity + P_acc[ip, 2])
        r0 = P_pos[ip, 0] - point[0]
        r1 = P_pos[ip, 1] - point[1]
        r2 = P_pos[ip, 2] - point[2]
        out[0] += F0
        out[1] += F1
        out[2] += F2
        out[3] += r1 * F2 - r2 * F1 + ext_moment[ip, 0]
        out[4] += r2 * F0 - r0 * F2 + ext_moment[ip, 1]
        out[5] += r0 * F1 - r1 * F0 + ext_moment[ip, 2]


@numba.njit(cache=True, _nrt=False)
def fill_meshes(P_pos, P_R, P_vel, P_w, P_Jv, P_Jw, P_ab, act, nact, vdot, P_acc,
                O, R, V, W, Jw, WB, first, count, node_pos, node_R, node_vel, node_w, node_acc, node_alpha,
                with_acc):
    """Point accelerations (all points, if ``with_acc``) and the motion-mesh arrays of points
    first..first+count-1 (angular acceleration Jw vdot; the bias part of beam-node rotations is
    neglected)."""
    if with_acc:
        point_accelerations(P_Jv, P_ab, act, nact, vdot, P_acc)
    for j in range(count):
        ip = first + j
        for i in range(3):
            node_pos[j, i] = P_pos[ip, i]
            node_vel[j, i] = P_vel[ip, i]
            node_w[j, i] = P_w[ip, i]
            node_acc[j, i] = P_acc[ip, i]
            s = 0.0
            for ia in range(nact[ip]):
                a = act[ip, ia]
                s += P_Jw[ip, i, a] * vdot[a]
            node_alpha[j, i] = s
            for k in range(3):
                node_R[j, i, k] = P_R[ip, i, k]


@numba.njit(cache=True, _nrt=False)
def fill_frame_node(fr, ip, O, R, W, Jw, WB, P_pos, P_vel, P_acc, vdot,
                    pos, Rn, vel, w, acc, alpha):
    """1-node mesh at point ip with the orientation and angular motion of frame fr."""
    n = vdot.shape[0]
    for i in range(3):
        pos[0, i] = P_pos[ip, i]
        vel[0, i] = P_vel[ip, i]
        acc[0, i] = P_acc[ip, i]
        w[0, i] = W[fr, i]
        s = WB[fr, i]
        for k in range(n):
            s += Jw[fr, i, k] * vdot[k]
        alpha[0, i] = s
        for k in range(3):
            Rn[0, i, k] = R[fr, i, k]


@numba.njit(cache=True, _nrt=False)
def assemble_composite(q, u, gravity, masses, act, nact, P_pos, P_Jv, P_ab, O, Jv, groups, singles,
                       body_frame, body_inertia, body_axis_scale, R, Jw, W, WB,
                       gen_axis_n, gear_ratio, i_geaz, K, C, q0, M_out, f_out, work):
    """Same M and f as :func:`assemble` (equal to round-off), with the points of a beam summed as a
    composite body first.

    A group of points i attached to frame F (origin o, partials A = Jv_F, B = Jw_F in the columns
    < kmax) at D_i = p_i - o, with local partials L_i (columns c0 .. c0 + nl - 1), has
    Jv_i = [A - [D_i]x B | L_i], so with m = sum m_i, S = sum m_i D_i,
    Theta = sum m_i (|D_i|^2 I - D_i D_i^T), Lambda = sum m_i L_i, Gamma = sum m_i D_i x L_i,
    F_i = m_i (g - a_b,i):

        M_FF = m A^T A - A^T [S]x B - ([S]x B)^T A + B^T Theta B,   M_FL = A^T Lambda + B^T Gamma,
        M_LL = sum m_i L_i^T L_i,   f_F = A^T sum F_i + B^T sum D_i x F_i,   f_L = sum L_i^T F_i,

    O(points x columns) instead of O(points x columns^2). groups (ng, 6): frame, kmax, first
    point, count, first local column, number of local columns; ``singles``: the other points
    (summed directly); work (>= dyn_work_size(n),) scratch."""
    n = q.shape[0]
    if work.shape[0] < dyn_work_size(n):
        raise ValueError("assemble_composite: work array shorter than dyn_work_size(n)")
    for a in range(n):
        f_out[a] = 0.0
        for b in range(n):
            M_out[a, b] = 0.0
    for s_ in range(singles.shape[0]):
        ip = singles[s_]
        _add_point_mass(ip, masses[ip], gravity, act, nact, P_Jv, P_ab, M_out, f_out)
    g0 = 6 * n + _BODY_FIXED   # after the scratch of _bodies_and_springs
    S = work[g0:g0 + 3]
    SF = work[g0 + 3:g0 + 6]
    SDF = work[g0 + 6:g0 + 9]
    Th = work[g0 + 9:g0 + 18].reshape((3, 3))
    Lam = work[g0 + 18:g0 + 42].reshape((3, 8))
    Gam = work[g0 + 42:g0 + 66].reshape((3, 8))
    Mll = work[g0 + 66:g0 + 130].reshape((8, 8))
    fl = work[g0 + 130:g0 + 138]
    Cm = work[g0 + 138:g0 + 138 + 3 * n].reshape((3, n))
    ThB = work[g0 + 138 + 3 * n:g0 + 138 + 6 * n].reshape((3, n))
    for g in range(groups.shape[0]):
        fr, kmax, p0, cnt, c0, nl = groups[g, 0], groups[g, 1], groups[g, 2], groups[g, 3], groups[g, 4], groups[g, 5]
        mt = 0.0
        for i in range(3):
            S[i] = 0.0
            SF[i] = 0.0
            SDF[i] = 0.0
            for j in range(3):
                Th[i, j] = 0.0
            for c in range(nl):
                Lam[i, c] = 0.0
                Gam[i, c] = 0.0
        for c in range(nl):
            fl[c] = 0.0
            for c2 in range(nl):
                Mll[c, c2] = 0.0
        o0, o1, o2 = O[fr, 0], O[fr, 1], O[fr, 2]
        for ip in range(p0, p0 + cnt):
            m = masses[ip]
            if m == 0.0:
                continue
            D0, D1, D2 = P_pos[ip, 0] - o0, P_pos[ip, 1] - o1, P_pos[ip, 2] - o2
            F0 = -m * P_ab[ip, 0]
            F1 = -m * P_ab[ip, 1]
            F2 = -m * (gravity + P_ab[ip, 2])
            mt += m
            S[0] += m * D0
            S[1] += m * D1
            S[2] += m * D2
            SF[0] += F0
            SF[1] += F1
            SF[2] += F2
            SDF[0] += D1 * F2 - D2 * F1
            SDF[1] += D2 * F0 - D0 * F2
            SDF[2] += D0 * F1 - D1 * F0
            dd = D0 * D0 + D1 * D1 + D2 * D2
            Th[0, 0] += m * (dd - D0 * D0)
            Th[1, 1] += m * (dd - D1 * D1)
            Th[2, 2] += m * (dd - D2 * D2)
            Th[0, 1] -= m * D0 * D1
            Th[0, 2] -= m * D0 * D2
            Th[1, 2] -= m * D1 * D2
            for c in range(nl):
                L0, L1, L2 = P_Jv[ip, 0, c0 + c], P_Jv[ip, 1, c0 + c], P_Jv[ip, 2, c0 + c]
                Lam[0, c] += m * L0
                Lam[1, c] += m * L1
                Lam[2, c] += m * L2
                Gam[0, c] += m * (D1 * L2 - D2 * L1)
                Gam[1, c] += m * (D2 * L0 - D0 * L2)
                Gam[2, c] += m * (D0 * L1 - D1 * L0)
                fl[c] += L0 * F0 + L1 * F1 + L2 * F2
                for c2 in range(c, nl):
                    Mll[c, c2] += m * (L0 * P_Jv[ip, 0, c0 + c2] + L1 * P_Jv[ip, 1, c0 + c2]
                                       + L2 * P_Jv[ip, 2, c0 + c2])
        Th[1, 0] = Th[0, 1]
        Th[2, 0] = Th[0, 2]
        Th[2, 1] = Th[1, 2]
        for k in range(kmax):
            b0_, b1_, b2_ = Jw[fr, 0, k], Jw[fr, 1, k], Jw[fr, 2, k]
            Cm[0, k] = S[1] * b2_ - S[2] * b1_
            Cm[1, k] = S[2] * b0_ - S[0] * b2_
            Cm[2, k] = S[0] * b1_ - S[1] * b0_
            for i in range(3):
                ThB[i, k] = Th[i, 0] * b0_ + Th[i, 1] * b1_ + Th[i, 2] * b2_
        for a in range(kmax):
            A0, A1, A2 = Jv[fr, 0, a], Jv[fr, 1, a], Jv[fr, 2, a]
            B0, B1, B2 = Jw[fr, 0, a], Jw[fr, 1, a], Jw[fr, 2, a]
            C0, C1, C2 = Cm[0, a], Cm[1, a], Cm[2, a]
            f_out[a] += A0 * SF[0] + A1 * SF[1] + A2 * SF[2] + B0 * SDF[0] + B1 * SDF[1] + B2 * SDF[2]
            for b in range(a, kmax):
                M_out[a, b] += (mt * (A0 * Jv[fr, 0, b] + A1 * Jv[fr, 1, b] + A2 * Jv[fr, 2, b])
                                - (A0 * Cm[0, b] + A1 * Cm[1, b] + A2 * Cm[2, b])
                                - (C0 * Jv[fr, 0, b] + C1 * Jv[fr, 1, b] + C2 * Jv[fr, 2, b])
                                + (B0 * ThB[0, b] + B1 * ThB[1, b] + B2 * ThB[2, b]))
            for c in range(nl):
                M_out[a, c0 + c] += (A0 * Lam[0, c] + A1 * Lam[1, c] + A2 * Lam[2, c]
                                     + B0 * Gam[0, c] + B1 * Gam[1, c] + B2 * Gam[2, c])
        for c in range(nl):
            f_out[c0 + c] += fl[c]
            for c2 in range(c, nl):
                M_out[c0 + c, c0 + c2] += Mll[c, c2]
    # rigid-body rotational inertia, symmetry, elastic and damping terms
    _bodies_and_springs(q, u, body_frame, body_inertia, body_axis_scale, R, Jw, W, WB, gen_axis_n, gear_ratio,
                        i_geaz, K, C, q0, M_out, f_out, work)


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _bodies_and_springs(q, u, body_frame, body_inertia, body_axis_scale, R, Jw, W, WB, gen_axis_n, gear_ratio,
                        i_geaz, K, C, q0, M_out, f_out, work):
    n = q.shape[0]
    Jb = work[:3 * n].reshape((3, n))
    IJ = work[3 * n:6 * n].reshape((3, n))
    b0 = 6 * n
    Fz = work[b0:b0 + 3]
    Iw = work[b0 + 3:b0 + 12].reshape((3, 3))
    Rf = work[b0 + 12:b0 + 21].reshape((3, 3))
    wv = work[b0 + 21:b0 + 24]
    wbv = work[b0 + 24:b0 + 27]
    for bi in range(body_frame.shape[0]):
        fr = body_frame[bi]
        scale = body_axis_scale[bi]
        if fr >= 0:
            for i in range(3):
                wv[i] = W[fr, i]
                wbv[i] = WB[fr, i]
                for j in range(3):
                    Rf[i, j] = R[fr, i, j]
                for k in range(n):
                    Jb[i, k] = Jw[fr, i, k]
        else:
            fr = 2  # nacelle frame
            a0 = R[fr, 0, 0] * gen_axis_n[0] + R[fr, 0, 1] * gen_axis_n[1] + R[fr, 0, 2] * gen_axis_n[2]
            a1 = R[fr, 1, 0] * gen_axis_n[0] + R[fr, 1, 1] * gen_axis_n[1] + R[fr, 1, 2] * gen_axis_n[2]
            a2 = R[fr, 2, 0] * gen_axis_n[0] + R[fr, 2, 1] * gen_axis_n[1] + R[fr, 2, 2] * gen_axis_n[2]
            rate = gear_ratio * u[i_geaz]
            w0, w1, w2 = W[fr, 0], W[fr, 1], W[fr, 2]
            wv[0] = w0 + a0 * rate
            wv[1] = w1 + a1 * rate
            wv[2] = w2 + a2 * rate
            wbv[0] = WB[fr, 0] + (w1 * a2 - w2 * a1) * rate
            wbv[1] = WB[fr, 1] + (w2 * a0 - w0 * a2) * rate
            wbv[2] = WB[fr, 2] + (w0 * a1 - w1 * a0) * rate
            for i in range(3):
                for j in range(3):
                    Rf[i, j] = R[fr, i, j]
                for k in range(n):
                    Jb[i, k] = Jw[fr, i, k]
            Jb[0, i_geaz] += a0 * gear_ratio
            Jb[1, i_geaz] += a1 * gear_ratio
            Jb[2, i_geaz] += a2 * gear_ratio
        for i in range(3):
            for j in range(3):
                s = 0.0
                for a in range(3):
                    t = 0.0
                    for b in range(3):
                        t += body_inertia[bi, a, b] * Rf[j, b]
                    s += Rf[i, a] * t
                Iw[i, j] = s * scale
        h0 = Iw[0, 0] * wv[0] + Iw[0, 1] * wv[1] + Iw[0, 2] * wv[2]
        h1 = Iw[1, 0] * wv[0] + Iw[1, 1] * wv[1] + Iw[1, 2] * wv[2]
        h2 = Iw[2, 0] * wv[0] + Iw[2, 1] * wv[1] + Iw[2, 2] * wv[2]
        Fz[0] = -(Iw[0, 0] * wbv[0] + Iw[0, 1] * wbv[1] + Iw[0, 2] * wbv[2] + (wv[1] * h2 - wv[2] * h1))
        Fz[1] = -(Iw[1, 0] * wbv[0] + Iw[1, 1] * wbv[1] + Iw[1, 2] * wbv[2] + (wv[2] * h0 - wv[0] * h2))
        Fz[2] = -(Iw[2, 0] * wbv[0] + Iw[2, 1] * wbv[1] + Iw[2, 2] * wbv[2] + (wv[0] * h1 - wv[1] * h0))
        for k in range(n):
            IJ[0, k] = Iw[0, 0] * Jb[0, k] + Iw[0, 1] * Jb[1, k] + Iw[0, 2] * Jb[2, k]
            IJ[1, k] = Iw[1, 0] * Jb[0, k] + Iw[1, 1] * Jb[1, k] + Iw[1, 2] * Jb[2, k]
            IJ[2, k] = Iw[2, 0] * Jb[0, k] + Iw[2, 1] * Jb[1, k] + Iw[2, 2] * Jb[2, k]
        for a in range(n):
            ja0, ja1, ja2 = Jb[0, a], Jb[1, a], Jb[2, a]
            if ja0 == 0.0 and ja1 == 0.0 and ja2 == 0.0:
                continue
            f_out[a] += ja0 * Fz[0] + ja1 * Fz[1] + ja2 * Fz[2]
            for b in range(a, n):
                M_out[a, b] += ja0 * IJ[0, b] + ja1 * IJ[1, b] + ja2 * IJ[2, b]
    for a in range(n):
        for b in range(a + 1, n):
            M_out[b, a] = M_out[a, b]
    for a in range(n):
        s = 0.0
        for b in range(n):
            s += K[a, b] * (q[b] - q0[b]) + C[a, b] * u[b]
        f_out[a] -= s
