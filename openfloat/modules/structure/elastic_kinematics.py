"""Kinematic chain of the flexible turbine on the floating platform (numba kernels).

Generalized coordinates q and speeds u (n = 13 + 3 N_b), in this order:

    0-5   platform: q = [x, y, z, phi, theta, psi] (Tait-Bryan, openfloat.core.frames),
                    u = [v_O, omega] (inertial), exactly as the rigid platform model
    6, 7  tower fore-aft modes 1, 2   (tip deflection along the platform x axis) [m]
    8, 9  tower side-side modes 1, 2  (tip deflection along the platform +y axis) [m]
    10    nacelle yaw [rad]
    11    generator azimuth (low-speed-shaft side) [rad]
    12    drivetrain torsion (rotor azimuth minus generator azimuth) [rad]
    13+3k blade k: flap 1, flap 2, edge 1 (tip deflections) [m]

For every non-platform coordinate u = dq/dt.

Chain of frames (each with origin o, rotation R (body -> inertial), angular velocity w,
partial velocities Jv (3 x n, velocity of the origin = Jv u), Jw (3 x n) and *bias*
accelerations ab, wb, i.e. the accelerations at du/dt = 0):

    P  platform (origin = reference point)
    T  tower top: origin  b + [sum phi_fa q_fa, sum phi_ss q_ss, L - 1/2 (q_fa' A_fa q_fa + q_ss' A_ss q_ss)]
       rotation R_T = R_P Ry(theta_y) Rx(theta_x), theta_y = sum phi_fa'(L) q_fa,
       theta_x = -sum phi_ss'(L) q_ss (exact angular velocity of that parametrisation)
    N  nacelle: R_N = R_T Rz(q_yaw)
    S  shaft (origin at the rotor apex, o_N + R_N (Twr2Shft e_z + OverHang c1),
       c1 = (cos tilt, 0, sin tilt)): R_S = R_N Ry(-tilt), x_S = shaft axis (downwind)
    H  hub: R_H = R_S Rx(q_GeAz + q_DrTr)
    C_k coned blade root frame: R_C = R_H Rx(2 pi k / N_b) Ry(precone_k); x_C out of plane
       (OpenFAST xc), y_C in plane (yc), z_C along the blade (zc)
    J_k pitched blade frame: R_J = R_C Rz(-pitch_k) (pitch enters as a prescribed angle)

Points: a point at d(q) (coordinates in frame F) moves as (Kane / recursive kinematics)
    p  = o + R d
    v  = v_o + w x (R d) + R d_rel'                  (d_rel' = (dd/dq) u)
    a  = (Jv u') + a_b,  a_b = ab + wb x D + w x (w x D) + 2 w x (R d_rel') + R (d/dt(dd/dq) u)
Bending shortening (ElastoDyn's axial reduction) is kept in d: the tower/blade node moves back
along its axis by 1/2 q^T AxRed(h) q, which is what produces the gravity (tower) and
centrifugal (blade) geometric stiffness when gravity and inertia forces are projected on the
partial velocities: nothing is added by hand, the equations stay exactly conservative.
"""

from __future__ import annotations

import numba
import numpy as np

from openfloat.core.frames import rotation_matrix_into as tait_bryan  # R = Rz Ry Rx, in place

# The per-frame and per-node helpers are inlined into ``kinematics`` by LLVM (``forceinline``:
# alwaysinline), not in numba IR (inline="always"): the same operations in the same order (identical
# results, same speed) without the call and the reference counting of their ~15 array arguments at
# each of the ~170 calls, but typed and lowered once instead of once per call site (IR inlining
# re-types every copy: compile of ensure_kinematics 31 s -> 16 s, issue 19). Integer arguments are
# passed as int(...): a Literal[int] argument (a constant) makes numba compile one specialisation
# per distinct constant (22 of the 6 helpers instead of 6).
# ``kinematics`` allocates nothing (scratch carved from its work argument, DOF columns as tuples)
# and is compiled without numba's runtime (``_nrt=False``): no reference counting of the views.
# ``kinematics`` itself is forceinline as well (LLVM inlines it into elastic_step.ensure_kinematics,
# its only caller in the kernels; measured 15 s compile against 16.5-18 s as a separate function).

I_PTFM = 0
I_FA1, I_FA2, I_SS1, I_SS2 = 6, 7, 8, 9
I_YAW, I_GEAZ, I_DRTR, I_BLADE = 10, 11, 12, 13

F_P, F_T, F_N, F_S, F_H, F_C0 = 0, 1, 2, 3, 4, 5
KIN_WORK = 82  # floats of scratch ``kinematics`` carves from its work argument


def n_dof_for(n_blades: int) -> int:
    return 13 + 3 * n_blades


def point_layout(n_tower: int, n_blades: int, n_blade_nodes: int) -> dict:
    """Indices of the points: platform CM, tower nodes, tower top (yaw bearing), nacelle CM,
    hub CM, rotor apex, nacelle IMU, then blade k node j (j = n_blade_nodes is the tip)."""
    d = {"ptfm_cm": 0, "tower0": 1, "tower_top": 1 + n_tower, "nacelle_cm": 2 + n_tower,
         "hub_cm": 3 + n_tower, "apex": 4 + n_tower, "imu": 5 + n_tower, "blade0": 6 + n_tower}
    d["n_points"] = d["blade0"] + n_blades * (n_blade_nodes + 1)
    return d


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _cross_into(a0, a1, a2, b0, b1, b2, out, i):
    out[i, 0] = a1 * b2 - a2 * b1
    out[i, 1] = a2 * b0 - a0 * b2
    out[i, 2] = a0 * b1 - a1 * b0


@numba.njit(cache=True, _nrt=False, forceinline=True)
def axis_rotation(axis, angle, out):
    """Rotation matrix about coordinate axis 0 (x), 1 (y) or 2 (z)."""
    c, s = np.cos(angle), np.sin(angle)
    for i in range(3):
        for j in range(3):
            out[i, j] = 0.0
    if axis == 0:
        out[0, 0] = 1.0
        out[1, 1] = c
        out[1, 2] = -s
        out[2, 1] = s
        out[2, 2] = c
    elif axis == 1:
        out[1, 1] = 1.0
        out[0, 0] = c
        out[0, 2] = s
        out[2, 0] = -s
        out[2, 2] = c
    else:
        out[2, 2] = 1.0
        out[0, 0] = c
        out[0, 1] = -s
        out[1, 0] = s
        out[1, 1] = c


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _child(p, c, Rrel, d, O, R, Jv, Jw, V, W, AB, WB, tmp3, kmax):
    """Frame c rigidly attached to frame p at offset d (p coordinates), relative rotation Rrel.
    Columns >= kmax of the parent's partials are zero (they are zeroed in the child)."""
    n = Jv.shape[2]
    D0 = R[p, 0, 0] * d[0] + R[p, 0, 1] * d[1] + R[p, 0, 2] * d[2]
    D1 = R[p, 1, 0] * d[0] + R[p, 1, 1] * d[1] + R[p, 1, 2] * d[2]
    D2 = R[p, 2, 0] * d[0] + R[p, 2, 1] * d[1] + R[p, 2, 2] * d[2]
    O[c, 0] = O[p, 0] + D0
    O[c, 1] = O[p, 1] + D1
    O[c, 2] = O[p, 2] + D2
    for i in range(3):
        for j in range(3):
            R[c, i, j] = R[p, i, 0] * Rrel[0, j] + R[p, i, 1] * Rrel[1, j] + R[p, i, 2] * Rrel[2, j]
    w0, w1, w2 = W[p, 0], W[p, 1], W[p, 2]
    for i in range(3):
        W[c, i] = W[p, i]
        WB[c, i] = WB[p, i]
    for k in range(kmax, n):
        for i in range(3):
            Jw[c, i, k] = 0.0
            Jv[c, i, k] = 0.0
    for k in range(kmax):
        a0, a1, a2 = Jw[p, 0, k], Jw[p, 1, k], Jw[p, 2, k]
        Jw[c, 0, k] = a0
        Jw[c, 1, k] = a1
        Jw[c, 2, k] = a2
        Jv[c, 0, k] = Jv[p, 0, k] - (D1 * a2 - D2 * a1)
        Jv[c, 1, k] = Jv[p, 1, k] - (D2 * a0 - D0 * a2)
        Jv[c, 2, k] = Jv[p, 2, k] - (D0 * a1 - D1 * a0)
    _cross_into(w0, w1, w2, D0, D1, D2, tmp3, int(0))          # w x D
    _cross_into(w0, w1, w2, tmp3[0, 0], tmp3[0, 1], tmp3[0, 2], tmp3, int(1))   # w x (w x D)
    _cross_into(WB[p, 0], WB[p, 1], WB[p, 2], D0, D1, D2, tmp3, int(2))
    for i in range(3):
        V[c, i] = V[p, i] + tmp3[0, i]
        AB[c, i] = AB[p, i] + tmp3[1, i] + tmp3[2, i]


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _spin(c, axis, angle, rate, k1, k2, R, Jw, W, WB, Rtmp):
    """Rotate frame c about its own coordinate axis by ``angle`` driven by DOFs k1 (+ k2) with
    total rate ``rate`` (k < 0: no DOF, prescribed constant angle)."""
    a0, a1, a2 = R[c, 0, axis], R[c, 1, axis], R[c, 2, axis]   # the axis in inertial coordinates
    if k1 >= 0:
        Jw[c, 0, k1] += a0
        Jw[c, 1, k1] += a1
        Jw[c, 2, k1] += a2
    if k2 >= 0:
        Jw[c, 0, k2] += a0
        Jw[c, 1, k2] += a1
        Jw[c, 2, k2] += a2
    w0, w1, w2 = W[c, 0], W[c, 1], W[c, 2]
    WB[c, 0] += (w1 * a2 - w2 * a1) * rate
    WB[c, 1] += (w2 * a0 - w0 * a2) * rate
    WB[c, 2] += (w0 * a1 - w1 * a0) * rate
    W[c, 0] += a0 * rate
    W[c, 1] += a1 * rate
    W[c, 2] += a2 * rate
    axis_rotation(axis, angle, Rtmp)
    for i in range(3):
        r0, r1, r2 = R[c, i, 0], R[c, i, 1], R[c, i, 2]
        for j in range(3):
            R[c, i, j] = r0 * Rtmp[0, j] + r1 * Rtmp[1, j] + r2 * Rtmp[2, j]


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _point(f, ip, d, dd, cols, ncol, vrel, brel, O, R, Jv, Jw, V, W, AB, WB,
           P_pos, P_Jv, P_vel, P_ab, kmax):
    """Point ip at d (frame f coordinates) with local partials dd[:, m] for DOFs cols[m]
    (frame partials vanish in columns >= kmax)."""
    n = Jv.shape[2]
    D0 = R[f, 0, 0] * d[0] + R[f, 0, 1] * d[1] + R[f, 0, 2] * d[2]
    D1 = R[f, 1, 0] * d[0] + R[f, 1, 1] * d[1] + R[f, 1, 2] * d[2]
    D2 = R[f, 2, 0] * d[0] + R[f, 2, 1] * d[1] + R[f, 2, 2] * d[2]
    P_pos[ip, 0] = O[f, 0] + D0
    P_pos[ip, 1] = O[f, 1] + D1
    P_pos[ip, 2] = O[f, 2] + D2
    for k in range(kmax, n):
        P_Jv[ip, 0, k] = 0.0
        P_Jv[ip, 1, k] = 0.0
        P_Jv[ip, 2, k] = 0.0
    for k in range(kmax):
        a0, a1, a2 = Jw[f, 0, k], Jw[f, 1, k], Jw[f, 2, k]
        P_Jv[ip, 0, k] = Jv[f, 0, k] - (D1 * a2 - D2 * a1)
        P_Jv[ip, 1, k] = Jv[f, 1, k] - (D2 * a0 - D0 * a2)
        P_Jv[ip, 2, k] = Jv[f, 2, k] - (D0 * a1 - D1 * a0)
    for m in range(ncol):
        k = cols[m]
        for i in range(3):
            P_Jv[ip, i, k] += R[f, i, 0] * dd[0, m] + R[f, i, 1] * dd[1, m] + R[f, i, 2] * dd[2, m]
    Vr0 = R[f, 0, 0] * vrel[0] + R[f, 0, 1] * vrel[1] + R[f, 0, 2] * vrel[2]
    Vr1 = R[f, 1, 0] * vrel[0] + R[f, 1, 1] * vrel[1] + R[f, 1, 2] * vrel[2]
    Vr2 = R[f, 2, 0] * vrel[0] + R[f, 2, 1] * vrel[1] + R[f, 2, 2] * vrel[2]
    w0, w1, w2 = W[f, 0], W[f, 1], W[f, 2]
    x0 = w1 * D2 - w2 * D1
    x1 = w2 * D0 - w0 * D2
    x2 = w0 * D1 - w1 * D0
    P_vel[ip, 0] = V[f, 0] + x0 + Vr0
    P_vel[ip, 1] = V[f, 1] + x1 + Vr1
    P_vel[ip, 2] = V[f, 2] + x2 + Vr2
    b0, b1, b2 = WB[f, 0], WB[f, 1], WB[f, 2]
    P_ab[ip, 0] = (AB[f, 0] + (b1 * D2 - b2 * D1) + (w1 * x2 - w2 * x1) + 2.0 * (w1 * Vr2 - w2 * Vr1)
                   + R[f, 0, 0] * brel[0] + R[f, 0, 1] * brel[1] + R[f, 0, 2] * brel[2])
    P_ab[ip, 1] = (AB[f, 1] + (b2 * D0 - b0 * D2) + (w2 * x0 - w0 * x2) + 2.0 * (w2 * Vr0 - w0 * Vr2)
                   + R[f, 1, 0] * brel[0] + R[f, 1, 1] * brel[1] + R[f, 1, 2] * brel[2])
    P_ab[ip, 2] = (AB[f, 2] + (b0 * D1 - b1 * D0) + (w0 * x1 - w1 * x0) + 2.0 * (w0 * Vr1 - w1 * Vr0)
                   + R[f, 2, 0] * brel[0] + R[f, 2, 1] * brel[1] + R[f, 2, 2] * brel[2])


@numba.njit(cache=True, _nrt=False, forceinline=True)
def _node_rotation(f, ip, sx, sy, cx, cy, ncol, R, Jw, W, P_R, P_Jw, P_w, Rtmp, Rtmp2, kmax, u):
    """Orientation and partial angular velocities of a beam node in frame f whose local slopes
    are dx/dz = sum sx[m] q, dy/dz = sum sy[m] q (columns cx/cy): R = R_f Ry(ty) Rx(tx),
    ty = slope_x, tx = -slope_y (small-rotation partials, used for applied moments and
    the node orientation of the motion meshes)."""
    n = Jw.shape[2]
    ty = 0.0
    tx = 0.0
    for m in range(ncol):
        ty += sx[m]
        tx -= sy[m]
    for k in range(kmax):
        for i in range(3):
            P_Jw[ip, i, k] = Jw[f, i, k]
    for k in range(kmax, n):
        for i in range(3):
            P_Jw[ip, i, k] = 0.0
    for i in range(3):
        P_w[ip, i] = W[f, i]
    for m in range(ncol):
        k = cx[m]
        if k >= 0:
            for i in range(3):
                P_Jw[ip, i, k] += R[f, i, 1] * sx[ncol + m]
                P_w[ip, i] += R[f, i, 1] * sx[ncol + m] * u[k]
        k = cy[m]
        if k >= 0:
            for i in range(3):
                P_Jw[ip, i, k] -= R[f, i, 0] * sy[ncol + m]
                P_w[ip, i] -= R[f, i, 0] * sy[ncol + m] * u[k]
    axis_rotation(int(1), ty, Rtmp)
    axis_rotation(int(0), tx, Rtmp2)
    # T = Ry(ty) Rx(tx) once (same sums as recomputing it per row: identical results)
    t00 = Rtmp[0, 0] * Rtmp2[0, 0] + Rtmp[0, 1] * Rtmp2[1, 0] + Rtmp[0, 2] * Rtmp2[2, 0]
    t01 = Rtmp[0, 0] * Rtmp2[0, 1] + Rtmp[0, 1] * Rtmp2[1, 1] + Rtmp[0, 2] * Rtmp2[2, 1]
    t02 = Rtmp[0, 0] * Rtmp2[0, 2] + Rtmp[0, 1] * Rtmp2[1, 2] + Rtmp[0, 2] * Rtmp2[2, 2]
    t10 = Rtmp[1, 0] * Rtmp2[0, 0] + Rtmp[1, 1] * Rtmp2[1, 0] + Rtmp[1, 2] * Rtmp2[2, 0]
    t11 = Rtmp[1, 0] * Rtmp2[0, 1] + Rtmp[1, 1] * Rtmp2[1, 1] + Rtmp[1, 2] * Rtmp2[2, 1]
    t12 = Rtmp[1, 0] * Rtmp2[0, 2] + Rtmp[1, 1] * Rtmp2[1, 2] + Rtmp[1, 2] * Rtmp2[2, 2]
    t20 = Rtmp[2, 0] * Rtmp2[0, 0] + Rtmp[2, 1] * Rtmp2[1, 0] + Rtmp[2, 2] * Rtmp2[2, 0]
    t21 = Rtmp[2, 0] * Rtmp2[0, 1] + Rtmp[2, 1] * Rtmp2[1, 1] + Rtmp[2, 2] * Rtmp2[2, 1]
    t22 = Rtmp[2, 0] * Rtmp2[0, 2] + Rtmp[2, 1] * Rtmp2[1, 2] + Rtmp[2, 2] * Rtmp2[2, 2]
    for i in range(3):
        r0, r1, r2 = R[f, i, 0], R[f, i, 1], R[f, i, 2]
        P_R[ip, i, 0] = r0 * t00 + r1 * t10 + r2 * t20
        P_R[ip, i, 1] = r0 * t01 + r1 * t11 + r2 * t21
        P_R[ip, i, 2] = r0 * t02 + r1 * t12 + r2 * t22


@numba.njit(cache=True, _nrt=False, forceinline=True)
def kinematics(q, u, pitch,
               ref_point, tower_base, tw_h, phi_fa, dphi_fa, ax_fa, phi_ss, dphi_ss, ax_ss,
               ptfm_cm, nac_cm, apex_n, imu_n, tilt, hub_cm, blade_az, precone, hub_rad, bl_r,
               oop, ip_, doop, dip, ax_bl,
               O, R, Jv, Jw, V, W, AB, WB,
               P_pos, P_Jv, P_vel, P_ab, P_R, P_Jw, P_w, work):
    """Fill frames and points for state (q, u) (see module docstring).

    tower arrays (modes, nodes + top): phi/dphi (2, nt+1), ax (2, 2, nt+1); blade arrays
    (blades, modes 3, nodes + tip): oop/ip_ (out-of-plane / in-plane twisted shapes),
    doop/dip (their slopes), ax_bl (blades, 3, 3, nodes+1); bl_r (nodes + tip,) span from
    the root. ``work`` (>= KIN_WORK,) scratch (zeroed and overwritten)."""
    n = q.shape[0]
    nt = tw_h.shape[0] - 1
    nbl = blade_az.shape[0]
    nbn = bl_r.shape[0] - 1
    # scratch carved from ``work`` (no allocation: compiled without numba's runtime)
    if work.shape[0] < KIN_WORK:
        raise ValueError("kinematics: work array shorter than KIN_WORK")
    for i in range(KIN_WORK):
        work[i] = 0.0
    tmp3 = work[0:9].reshape((3, 3))
    Rtmp = work[9:18].reshape((3, 3))
    Rtmp2 = work[18:27].reshape((3, 3))
    Rc = work[27:36].reshape((3, 3))
    dd = work[36:45].reshape((3, 3))
    dd4 = work[45:57].reshape((3, 4))
    d = work[57:60]
    vrel = work[60:63]
    brel = work[63:66]
    sx = work[66:74]
    sy = work[74:82]
    # ---- platform frame ------------------------------------------------------------------
    for i in range(3):
        O[F_P, i] = q[i]
        V[F_P, i] = u[i]
        W[F_P, i] = u[3 + i]
        AB[F_P, i] = 0.0
        WB[F_P, i] = 0.0
    tait_bryan(q[3], q[4], q[5], R[F_P])
    for i in range(3):
        for k in range(n):
            Jv[F_P, i, k] = 0.0
            Jw[F_P, i, k] = 0.0
        Jv[F_P, i, i] = 1.0
        Jw[F_P, i, 3 + i] = 1.0
    # platform CM (point 0)
    cols = (int(0), int(0), int(0), int(0))
    brel[0] = 0.0
    brel[1] = 0.0
    brel[2] = 0.0
    vrel[0] = 0.0
    vrel[1] = 0.0
    vrel[2] = 0.0
    _point(int(F_P), int(0), ptfm_cm, dd, cols, int(0), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(6))
    # ---- tower nodes and top -------------------------------------------------------------
    qf0, qf1, qs0, qs1 = q[I_FA1], q[I_FA2], q[I_SS1], q[I_SS2]
    uf0, uf1, us0, us1 = u[I_FA1], u[I_FA2], u[I_SS1], u[I_SS2]
    cols = (int(I_FA1), int(I_FA2), int(I_SS1), int(I_SS2))
    cx = (int(I_FA1), int(I_FA2), int(-1), int(-1))
    cy = (int(I_SS1), int(I_SS2), int(-1), int(-1))
    for j in range(nt + 1):
        h = tw_h[j]
        axf = 0.5 * (ax_fa[0, 0, j] * qf0 * qf0 + 2.0 * ax_fa[0, 1, j] * qf0 * qf1 + ax_fa[1, 1, j] * qf1 * qf1)
        axs = 0.5 * (ax_ss[0, 0, j] * qs0 * qs0 + 2.0 * ax_ss[0, 1, j] * qs0 * qs1 + ax_ss[1, 1, j] * qs1 * qs1)
        d[0] = tower_base[0] + phi_fa[0, j] * qf0 + phi_fa[1, j] * qf1
        d[1] = tower_base[1] + phi_ss[0, j] * qs0 + phi_ss[1, j] * qs1
        d[2] = tower_base[2] + h - axf - axs
        dd4[0, 0] = phi_fa[0, j]
        dd4[0, 1] = phi_fa[1, j]
        dd4[1, 2] = phi_ss[0, j]
        dd4[1, 3] = phi_ss[1, j]
        dd4[2, 0] = -(ax_fa[0, 0, j] * qf0 + ax_fa[0, 1, j] * qf1)
        dd4[2, 1] = -(ax_fa[1, 0, j] * qf0 + ax_fa[1, 1, j] * qf1)
        dd4[2, 2] = -(ax_ss[0, 0, j] * qs0 + ax_ss[0, 1, j] * qs1)
        dd4[2, 3] = -(ax_ss[1, 0, j] * qs0 + ax_ss[1, 1, j] * qs1)
        vrel[0] = dd4[0, 0] * uf0 + dd4[0, 1] * uf1
        vrel[1] = dd4[1, 2] * us0 + dd4[1, 3] * us1
        vrel[2] = dd4[2, 0] * uf0 + dd4[2, 1] * uf1 + dd4[2, 2] * us0 + dd4[2, 3] * us1
        brel[2] = -(ax_fa[0, 0, j] * uf0 * uf0 + 2.0 * ax_fa[0, 1, j] * uf0 * uf1 + ax_fa[1, 1, j] * uf1 * uf1
                    + ax_ss[0, 0, j] * us0 * us0 + 2.0 * ax_ss[0, 1, j] * us0 * us1 + ax_ss[1, 1, j] * us1 * us1)
        ip = 1 + j
        _point(int(F_P), ip, d, dd4, cols, int(4), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(6))
        sx[0] = dphi_fa[0, j] * qf0
        sx[1] = dphi_fa[1, j] * qf1
        sx[2] = dphi_fa[0, j]
        sx[3] = dphi_fa[1, j]
        sy[0] = dphi_ss[0, j] * qs0
        sy[1] = dphi_ss[1, j] * qs1
        sy[2] = dphi_ss[0, j]
        sy[3] = dphi_ss[1, j]
        _node_rotation(int(F_P), ip, sx, sy, cx, cy, int(2), R, Jw, W, P_R, P_Jw, P_w, Rtmp, Rtmp2, int(6), u)
    # tower-top frame T (origin = tower-top point)
    itop = 1 + nt
    for i in range(3):
        O[F_T, i] = P_pos[itop, i]
        V[F_T, i] = P_vel[itop, i]
        AB[F_T, i] = P_ab[itop, i]
        for k in range(n):
            Jv[F_T, i, k] = P_Jv[itop, i, k]
            Jw[F_T, i, k] = Jw[F_P, i, k]
    ty = dphi_fa[0, nt] * qf0 + dphi_fa[1, nt] * qf1
    tx = -(dphi_ss[0, nt] * qs0 + dphi_ss[1, nt] * qs1)
    tyd = dphi_fa[0, nt] * uf0 + dphi_fa[1, nt] * uf1
    txd = -(dphi_ss[0, nt] * us0 + dphi_ss[1, nt] * us1)
    cy_, sy_ = np.cos(ty), np.sin(ty)
    # relative angular velocity in P coordinates: e_y tyd + Ry(ty) e_x txd,  Ry e_x = (cy, 0, -sy)
    ex0, ex1, ex2 = cy_, 0.0, -sy_
    # inertial directions
    gy0, gy1, gy2 = R[F_P, 0, 1], R[F_P, 1, 1], R[F_P, 2, 1]
    gx0 = R[F_P, 0, 0] * ex0 + R[F_P, 0, 2] * ex2
    gx1 = R[F_P, 1, 0] * ex0 + R[F_P, 1, 2] * ex2
    gx2 = R[F_P, 2, 0] * ex0 + R[F_P, 2, 2] * ex2
    for m in range(2):
        kf = I_FA1 + m
        ks = I_SS1 + m
        Jw[F_T, 0, kf] += gy0 * dphi_fa[m, nt]
        Jw[F_T, 1, kf] += gy1 * dphi_fa[m, nt]
        Jw[F_T, 2, kf] += gy2 * dphi_fa[m, nt]
        Jw[F_T, 0, ks] -= gx0 * dphi_ss[m, nt]
        Jw[F_T, 1, ks] -= gx1 * dphi_ss[m, nt]
        Jw[F_T, 2, ks] -= gx2 * dphi_ss[m, nt]
    wr0 = gy0 * tyd + gx0 * txd
    wr1 = gy1 * tyd + gx1 * txd
    wr2 = gy2 * tyd + gx2 * txd
    w0, w1, w2 = W[F_P, 0], W[F_P, 1], W[F_P, 2]
    # d/dt (Ry(ty) e_x) txd = tyd txd (e_y x Ry e_x)  (in P coordinates), e_y x (c, 0, -s) = (-s, 0, -c)
    l0, l2 = -sy_ * tyd * txd, -cy_ * tyd * txd
    lb0 = R[F_P, 0, 0] * l0 + R[F_P, 0, 2] * l2
    lb1 = R[F_P, 1, 0] * l0 + R[F_P, 1, 2] * l2
    lb2 = R[F_P, 2, 0] * l0 + R[F_P, 2, 2] * l2
    W[F_T, 0] = w0 + wr0
    W[F_T, 1] = w1 + wr1
    W[F_T, 2] = w2 + wr2
    WB[F_T, 0] = WB[F_P, 0] + (w1 * wr2 - w2 * wr1) + lb0
    WB[F_T, 1] = WB[F_P, 1] + (w2 * wr0 - w0 * wr2) + lb1
    WB[F_T, 2] = WB[F_P, 2] + (w0 * wr1 - w1 * wr0) + lb2
    axis_rotation(int(1), ty, Rtmp)
    axis_rotation(int(0), tx, Rtmp2)
    for i in range(3):
        for j in range(3):
            tmp3[i, j] = Rtmp[i, 0] * Rtmp2[0, j] + Rtmp[i, 1] * Rtmp2[1, j] + Rtmp[i, 2] * Rtmp2[2, j]
    for i in range(3):
        for j in range(3):
            R[F_T, i, j] = R[F_P, i, 0] * tmp3[0, j] + R[F_P, i, 1] * tmp3[1, j] + R[F_P, i, 2] * tmp3[2, j]
    # ---- nacelle ---------------------------------------------------------------------------
    d[0] = 0.0
    d[1] = 0.0
    d[2] = 0.0
    axis_rotation(int(2), 0.0, Rtmp)
    _child(int(F_T), int(F_N), Rtmp, d, O, R, Jv, Jw, V, W, AB, WB, tmp3, int(10))
    _spin(int(F_N), int(2), q[I_YAW], u[I_YAW], int(I_YAW), int(-1), R, Jw, W, WB, Rtmp)
    vrel[0] = 0.0
    vrel[1] = 0.0
    vrel[2] = 0.0
    brel[2] = 0.0
    _point(int(F_N), itop + 1, nac_cm, dd, cols, int(0), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(11))
    _point(int(F_N), itop + 4, imu_n, dd, cols, int(0), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(11))
    # ---- shaft and hub ---------------------------------------------------------------------
    axis_rotation(int(1), -tilt, Rtmp)
    _child(int(F_N), int(F_S), Rtmp, apex_n, O, R, Jv, Jw, V, W, AB, WB, tmp3, int(11))
    d[0] = 0.0
    axis_rotation(int(2), 0.0, Rtmp2)
    _child(int(F_S), int(F_H), Rtmp2, d, O, R, Jv, Jw, V, W, AB, WB, tmp3, int(11))
    _spin(int(F_H), int(0), q[I_GEAZ] + q[I_DRTR], u[I_GEAZ] + u[I_DRTR], int(I_GEAZ), int(I_DRTR), R, Jw, W, WB, Rtmp)
    d[0] = hub_cm
    _point(int(F_H), itop + 2, d, dd, cols, int(0), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(13))
    d[0] = 0.0
    _point(int(F_H), itop + 3, d, dd, cols, int(0), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(13))
    # ---- blades ------------------------------------------------------------------------------
    b0 = itop + 5
    for kb in range(nbl):
        fc = F_C0 + kb
        fj = F_C0 + nbl + kb
        axis_rotation(int(0), blade_az[kb], Rtmp)
        axis_rotation(int(1), precone[kb], Rtmp2)
        for i in range(3):
            for j in range(3):
                tmp3[i, j] = Rtmp[i, 0] * Rtmp2[0, j] + Rtmp[i, 1] * Rtmp2[1, j] + Rtmp[i, 2] * Rtmp2[2, j]
        for i in range(3):
            for j in range(3):
                Rc[i, j] = tmp3[i, j]
        _child(int(F_H), fc, Rc, d, O, R, Jv, Jw, V, W, AB, WB, tmp3, int(13))
        axis_rotation(int(2), -pitch[kb], Rtmp)
        _child(fc, fj, Rtmp, d, O, R, Jv, Jw, V, W, AB, WB, tmp3, int(13))
        kq = I_BLADE + 3 * kb
        c0, c1_, c2 = q[kq], q[kq + 1], q[kq + 2]
        v0, v1, v2 = u[kq], u[kq + 1], u[kq + 2]
        cols = (int(kq), int(kq + 1), int(kq + 2), int(-1))
        cx = cols
        cy = cols
        for j in range(nbn + 1):
            A = ax_bl[kb]
            qa = (A[0, 0, j] * c0 * c0 + A[1, 1, j] * c1_ * c1_ + A[2, 2, j] * c2 * c2
                  + 2.0 * (A[0, 1, j] * c0 * c1_ + A[0, 2, j] * c0 * c2 + A[1, 2, j] * c1_ * c2))
            d[0] = oop[kb, 0, j] * c0 + oop[kb, 1, j] * c1_ + oop[kb, 2, j] * c2
            d[1] = ip_[kb, 0, j] * c0 + ip_[kb, 1, j] * c1_ + ip_[kb, 2, j] * c2
            d[2] = hub_rad + bl_r[j] - 0.5 * qa
            for m in range(3):
                dd[0, m] = oop[kb, m, j]
                dd[1, m] = ip_[kb, m, j]
                dd[2, m] = -(A[m, 0, j] * c0 + A[m, 1, j] * c1_ + A[m, 2, j] * c2)
            vrel[0] = dd[0, 0] * v0 + dd[0, 1] * v1 + dd[0, 2] * v2
            vrel[1] = dd[1, 0] * v0 + dd[1, 1] * v1 + dd[1, 2] * v2
            vrel[2] = dd[2, 0] * v0 + dd[2, 1] * v1 + dd[2, 2] * v2
            brel[2] = -(A[0, 0, j] * v0 * v0 + A[1, 1, j] * v1 * v1 + A[2, 2, j] * v2 * v2
                        + 2.0 * (A[0, 1, j] * v0 * v1 + A[0, 2, j] * v0 * v2 + A[1, 2, j] * v1 * v2))
            ipt = b0 + kb * (nbn + 1) + j
            _point(fj, ipt, d, dd, cols, int(3), vrel, brel, O, R, Jv, Jw, V, W, AB, WB, P_pos, P_Jv, P_vel, P_ab, int(13))
            for m in range(3):
                sx[m] = doop[kb, m, j] * q[kq + m]
                sx[3 + m] = doop[kb, m, j]
                sy[m] = dip[kb, m, j] * q[kq + m]
                sy[3 + m] = dip[kb, m, j]
            _node_rotation(fj, ipt, sx, sy, cx, cy, int(3), R, Jw, W, P_R, P_Jw, P_w, Rtmp, Rtmp2, int(13), u)
        brel[2] = 0.0
        d[0] = 0.0
        d[1] = 0.0
        d[2] = 0.0
