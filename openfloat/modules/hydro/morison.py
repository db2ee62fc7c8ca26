"""Morison strip theory for slender members of a floating body.

Each member is a (possibly tapered) circular cylinder between two joints given in the body frame
(origin = platform reference point), cut into strips of length <= ``max_strip_length``. At a body
pose (reference point position r0 [m], rotation matrix R body->global) and rigid-body velocity
(v0 [m/s] of the reference point, angular velocity w0 [rad/s], both global), loads per strip of
length dl, diameter D, area A = pi D^2/4, unit axis e, at wet point x (arm r = x - r0):

* transverse quadratic drag on the relative velocity   f_D = 1/2 rho Cd D dl |v_r,perp| v_r,perp,
  v_r = u_wave + u_current - (v0 + w0 x r), "perp" = component normal to e;
* fluid inertia (Froude-Krylov weighted by Cp, plus the fluid-acceleration part of the added mass)
  f_I = rho (Cp + Ca) A dl a_perp;
* body added mass  -rho Ca A dl (I - e e^T) a_body: *not* included in the loads, returned as the 6x6
  added-mass matrix about r0 (glue acceleration coupling), except its centripetal part
  -m_a (w0 x (w0 x r)), which is a known load and is included.

At the exposed member ends (and heave plates of diameter Dp, reference volume V = (2/3) pi (Dp/2)^3,
as HydroDyn's joint axial coefficients):
* axial drag 1/2 rho AxCd (pi Dp^2/4) |v_r,ax| v_r,ax,
* axial added mass rho AxCa V: fluid part rho AxCa V a_ax in the loads, body part in the matrix,
* dynamic pressure AxCp p_dyn (pi D^2/4) pushing on the end face into the member.

Buoyancy (hydrostatics about the mean water line z = 0): the submerged volume of each non-flooded
member, V = int A_sub(s) ds over its axis, where A_sub is the area of the circular cross-section below
z = 0 (a circular segment: A = pi R^2 - R^2 acos(d/R) + d sqrt(R^2 - d^2), d = depth of the
section centre / sin(angle of axis to vertical)); the integral is done piecewise between the points
where the section starts/ends to pierce the plane (exact for the fully wet part, Gauss-Legendre in a
cosine-mapped variable over the piercing part, which makes the integrand smooth). Force rho g V e_z at
the centre of buoyancy. Flooded members carry no buoyancy and no Froude-Krylov load (their interior
water belongs to the structural mass), but still drag and added mass.

Free surface: a strip is wet up to the instantaneous surface (stretching 'vertical', 'extrapolation',
'wheeler') or up to z = 0 ('none'); a strip crossing it carries its wet fraction, with kinematics taken
at the centre of its wet part. Wave kinematics are evaluated at the displaced strip positions, or at the
positions of a fixed reference pose (``kinematics_at="undisplaced"``, HydroDyn WaveDisp = 0).

Per-term switches on each member (``drag``, ``inertia``, ``buoyancy``) let a hull use Morison alone or
only viscous drag alongside potential flow (HydroDyn PropPot: drag=True, inertia=False, buoyancy=False).
Everything on the time-step path is one numba call, ``morison_step_kernel`` (=
``morison_kinematics_kernel`` then ``morison_loads_kernel``), over packed preallocated arrays.
The wave depth (``WaveComponents.depth``) is used for the kinematics; the current profile carries its own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from openfloat.core.errors import DeckError

from .current import CurrentProfile, current_point
from .waves import (G, RHO_WATER, WaveComponents, depth_constants, kinematics_from_phases, phase_terms,
                    stretching_code, stretched_depth)

__all__ = [
    "MorisonMember",
    "MorisonModel",
    "MorisonLoads",
    "rotation_matrix",
    "morison_kinematics_kernel",
    "morison_loads_kernel",
    "morison_step_kernel",
    "member_buoyancy",
    "TERM_NAMES",
]

TERM_NAMES = ("drag", "inertia", "buoyancy", "centripetal_added_mass")
_GL_FULL = np.polynomial.legendre.leggauss(4)
_GL_PART = np.polynomial.legendre.leggauss(12)
GL4_X = np.ascontiguousarray(_GL_FULL[0])
GL4_W = np.ascontiguousarray(_GL_FULL[1])
GL12_X = np.ascontiguousarray(_GL_PART[0])
GL12_W = np.ascontiguousarray(_GL_PART[1])
# cosine map s = (1 - cos(phi))/2 of the piercing interval, phi = pi (x + 1)/2: node values and weights
GL12_U = np.ascontiguousarray(0.5 * (1.0 - np.cos(0.5 * np.pi * (GL12_X + 1.0))))
GL12_V = np.ascontiguousarray(0.25 * np.pi * GL12_W * np.sin(0.5 * np.pi * (GL12_X + 1.0)))

_F_DRAG = 1
_F_INERTIA = 2


def rotation_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Body->global rotation R = Rz(yaw) Ry(pitch) Rx(roll) [angles rad] (large angles)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def _vec3(value, key):
    try:
        a = np.asarray(value, dtype=float).reshape(3)
    except (TypeError, ValueError):
        raise DeckError("must be three coordinates [m]", key=key, value=value, expected="[x, y, z]") from None
    if not np.all(np.isfinite(a)):
        raise DeckError("coordinates must be finite", key=key, value=value)
    return a


@dataclass(frozen=True)
class MorisonMember:
    """A slender circular member; joints in the body frame [m], diameters [m], coefficients [-].

    diameter2: diameter at joint2 (tapered member; default = diameter). axial_*: end coefficients
    applied at the exposed ends (``exposed_ends`` = (joint1, joint2)); plate_diameter: heave-plate
    diameter for the axial drag/added mass at those ends (default: the member diameter there).
    drag / inertia / buoyancy: per-term switches. flooded: free-flooding member (no buoyancy, no FK).
    """

    joint1: tuple
    joint2: tuple
    diameter: float
    cd: float = 1.0
    ca: float = 1.0
    cp: float = 1.0
    diameter2: float | None = None
    axial_cd: float = 0.0
    axial_ca: float = 0.0
    axial_cp: float = 0.0
    exposed_ends: tuple = (True, True)
    plate_diameter: float | None = None
    flooded: bool = False
    drag: bool = True
    inertia: bool = True
    buoyancy: bool = True
    max_strip_length: float = 1.0
    name: str = ""

    def __post_init__(self) -> None:
        tag = f"members[{self.name}]" if self.name else "members[]"
        j1 = _vec3(self.joint1, f"{tag}.joint1")
        j2 = _vec3(self.joint2, f"{tag}.joint2")
        if np.linalg.norm(j2 - j1) <= 1e-9:
            raise DeckError("member joints coincide", key=f"{tag}.joint2", value=tuple(j2))
        object.__setattr__(self, "joint1", tuple(j1))
        object.__setattr__(self, "joint2", tuple(j2))
        for key in ("diameter", "max_strip_length"):
            v = getattr(self, key)
            if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v > 0):
                raise DeckError("must be a positive number", key=f"{tag}.{key}", value=v, expected="> 0")
        for key in ("diameter2", "plate_diameter"):
            v = getattr(self, key)
            if v is not None and not (math.isfinite(v) and v > 0):
                raise DeckError("must be a positive number", key=f"{tag}.{key}", value=v, expected="> 0")
        for key in ("cd", "ca", "cp", "axial_cd", "axial_ca", "axial_cp"):
            v = getattr(self, key)
            if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v >= 0):
                raise DeckError("hydrodynamic coefficient must be a non-negative number", key=f"{tag}.{key}",
                                value=v, expected=">= 0")
        if len(tuple(self.exposed_ends)) != 2:
            raise DeckError("exposed_ends needs two booleans", key=f"{tag}.exposed_ends", value=self.exposed_ends)

    @property
    def length(self) -> float:
        return float(np.linalg.norm(np.subtract(self.joint2, self.joint1)))


@dataclass
class MorisonLoads:
    """Results (views into the model's buffers; copy to keep). Global frame, about the reference point.

    load (6,): force [N] and moment [N m] without the body-acceleration added-mass part;
    terms (4, 6): the load split into TERM_NAMES; added_mass (6, 6) [kg, kg m, kg m^2]:
    total load = load - added_mass @ [a0, alpha]; element_force (n_el, 3) [N] per strip.
    """

    load: np.ndarray
    terms: np.ndarray
    added_mass: np.ndarray
    element_force: np.ndarray
    element_position: np.ndarray
    element_wet: np.ndarray


@numba.njit(cache=True, inline="always")
def pose_point(body, p0, p1, p2):
    """Position of the body-frame point (p0, p1, p2) for the pose ``body`` (rows 0-2: rotation
    matrix, row 3: origin): x = origin + R p."""
    return (body[3, 0] + body[0, 0] * p0 + body[0, 1] * p1 + body[0, 2] * p2,
            body[3, 1] + body[1, 0] * p0 + body[1, 1] * p1 + body[1, 2] * p2,
            body[3, 2] + body[2, 0] * p0 + body[2, 1] * p1 + body[2, 2] * p2)


@numba.njit(cache=True, inline="always")
def pose_vector(body, a0, a1, a2):
    """Body-frame vector (a0, a1, a2) in the global frame for the pose ``body``: R a."""
    return (body[0, 0] * a0 + body[0, 1] * a1 + body[0, 2] * a2,
            body[1, 0] * a0 + body[1, 1] * a1 + body[1, 2] * a2,
            body[2, 0] * a0 + body[2, 1] * a1 + body[2, 2] * a2)


# ----------------------------------------------------------------------------- kernels
# ---- packed layouts (columns) --------------------------------------------------------------------
# geo_el  (ne, 12): pos_body 0:3, axis_body 3:6, length 6, diameter 7, cd 8, ca 9, cp 10, flags 11
# geo_end (nd, 13): pos_body 0:3, axis_body (into member) 3:6, fk area 6, plate area 7, ref volume 8,
#                   axial cd 9, ca 10, cp 11, flags 12
# geo_mem (nm, 9):  joint1 0:3, joint2 3:6, r1 6, r2 7, buoyancy 8
# st_el   (ne, 10): wet-part centre (global) 0:3, wet fraction 3, fluid velocity 4:7, acceleration 7:10
# st_end  (nd, 11): position 0:3, wet 3, fluid velocity 4:7, acceleration 7:10, dynamic pressure 10
# body    (6, 3):   R (body->global) rows 0:3, r0 row 3, v0 row 4, angular velocity row 5
# wave_tab (6, N):  omega, amplitude, phase, cos(heading), sin(heading), k
# out_loads (5, 6): rows 0..3 the TERM_NAMES, row 4 their sum (force [N], moment [N m] about r0)


@numba.njit(cache=True)
def morison_kinematics_kernel(body, wave_tab, depth, g, rho, t, stretching, cur, geo_el, geo_end,
                              st_el, st_end):
    """Wet fractions, evaluation points and fluid kinematics (waves + current) of strips and ends.

    body rows 0:3 (R) and 3 (r0) give the pose used for the kinematics; fills st_el and st_end.
    Per strip: one phase evaluation (cos, sin) per component at the strip centre, reused for the
    kinematics unless the strip is only partly wet (then once more at its wet centre), and one
    exponential per component for the depth dependence.
    """
    omega = wave_tab[0]
    amp = wave_tab[1]
    phase = wave_tab[2]
    cb = wave_tab[3]
    sb = wave_tab[4]
    k = wave_tab[5]
    nw = omega.size
    cth = np.empty(nw)
    sth = np.empty(nw)
    e3 = np.empty(nw)
    depth_constants(k, depth, e3)
    buf = np.empty(7)
    cvel = np.empty(3)
    finite = math.isfinite(depth)
    for i in range(geo_el.shape[0]):
        p0 = geo_el[i, 0]
        p1 = geo_el[i, 1]
        p2 = geo_el[i, 2]
        a0 = geo_el[i, 3]
        a1 = geo_el[i, 4]
        a2 = geo_el[i, 5]
        cx, cy, cz = pose_point(body, p0, p1, p2)
        ex, ey, ez = pose_vector(body, a0, a1, a2)
        if ez < 0.0:  # orient the axis upwards
            ex = -ex
            ey = -ey
            ez = -ez
        length = geo_el[i, 6]
        half = 0.5 * length
        zlo = cz - half * ez
        zhi = cz + half * ez
        for c in range(3, 10):
            st_el[i, c] = 0.0
        st_el[i, 0] = cx
        st_el[i, 1] = cy
        st_el[i, 2] = cz
        if finite and zhi < -depth:
            continue
        if stretching == 0 and zlo > 0.0:
            continue
        eta = phase_terms(omega, amp, phase, cb, sb, k, cx, cy, t, cth, sth)
        surf = 0.0 if stretching == 0 else eta
        if zhi - zlo <= 1e-9 * length:
            frac = 1.0 if cz <= surf else 0.0
        else:
            frac = min(1.0, max(0.0, (surf - zlo) / (zhi - zlo)))
        if frac <= 0.0:
            continue
        x = cx
        y = cy
        z = cz
        if frac < 1.0:
            s = -half + 0.5 * frac * length
            x = cx + s * ex
            y = cy + s * ey
            z = cz + s * ez
            if s * ex != 0.0 or s * ey != 0.0:
                phase_terms(omega, amp, phase, cb, sb, k, x, y, t, cth, sth)
        st_el[i, 0] = x
        st_el[i, 1] = y
        st_el[i, 2] = z
        st_el[i, 3] = frac
        ze, dz = stretched_depth(z, eta, depth, stretching)
        kinematics_from_phases(omega, amp, cb, sb, k, e3, ze, dz, g, rho, cth, sth, buf)
        current_point(cur, z, cvel)
        for c in range(3):
            st_el[i, 4 + c] = buf[c] + cvel[c]
            st_el[i, 7 + c] = buf[3 + c]
    for j in range(geo_end.shape[0]):
        p0 = geo_end[j, 0]
        p1 = geo_end[j, 1]
        p2 = geo_end[j, 2]
        x, y, z = pose_point(body, p0, p1, p2)
        st_end[j, 0] = x
        st_end[j, 1] = y
        st_end[j, 2] = z
        for c in range(3, 11):
            st_end[j, c] = 0.0
        if finite and z < -depth:
            continue
        eta = phase_terms(omega, amp, phase, cb, sb, k, x, y, t, cth, sth)
        surf = 0.0 if stretching == 0 else eta
        if z > surf:
            continue
        st_end[j, 3] = 1.0
        ze, dz = stretched_depth(z, eta, depth, stretching)
        kinematics_from_phases(omega, amp, cb, sb, k, e3, ze, dz, g, rho, cth, sth, buf)
        current_point(cur, z, cvel)
        for c in range(3):
            st_end[j, 4 + c] = buf[c] + cvel[c]
            st_end[j, 7 + c] = buf[3 + c]
        st_end[j, 10] = buf[6]


@numba.njit(cache=True)
def _add_mass_6x6(am, m3, rx, ry, rz):
    """am += [[m, -m S], [S m, -S m S]] for a symmetric 3x3 m and S = S(r) the cross-product matrix
    (S v = r x v); uses P = m S, S m = -P^T and S m S = S P. Unrolled, no allocation."""
    # P = m S, column b of S: S[:,0] = (0, rz, -ry), S[:,1] = (-rz, 0, rx), S[:,2] = (ry, -rx, 0)
    p00 = m3[0, 1] * rz - m3[0, 2] * ry
    p01 = -m3[0, 0] * rz + m3[0, 2] * rx
    p02 = m3[0, 0] * ry - m3[0, 1] * rx
    p10 = m3[1, 1] * rz - m3[1, 2] * ry
    p11 = -m3[1, 0] * rz + m3[1, 2] * rx
    p12 = m3[1, 0] * ry - m3[1, 1] * rx
    p20 = m3[2, 1] * rz - m3[2, 2] * ry
    p21 = -m3[2, 0] * rz + m3[2, 2] * rx
    p22 = m3[2, 0] * ry - m3[2, 1] * rx
    for a in range(3):
        for b in range(3):
            am[a, b] += m3[a, b]
    am[0, 3] -= p00
    am[0, 4] -= p01
    am[0, 5] -= p02
    am[1, 3] -= p10
    am[1, 4] -= p11
    am[1, 5] -= p12
    am[2, 3] -= p20
    am[2, 4] -= p21
    am[2, 5] -= p22
    am[3, 0] -= p00
    am[3, 1] -= p10
    am[3, 2] -= p20
    am[4, 0] -= p01
    am[4, 1] -= p11
    am[4, 2] -= p21
    am[5, 0] -= p02
    am[5, 1] -= p12
    am[5, 2] -= p22
    # S P: rows of S: (0, -rz, ry), (rz, 0, -rx), (-ry, rx, 0)
    am[3, 3] -= -rz * p10 + ry * p20
    am[3, 4] -= -rz * p11 + ry * p21
    am[3, 5] -= -rz * p12 + ry * p22
    am[4, 3] -= rz * p00 - rx * p20
    am[4, 4] -= rz * p01 - rx * p21
    am[4, 5] -= rz * p02 - rx * p22
    am[5, 3] -= -ry * p00 + rx * p10
    am[5, 4] -= -ry * p01 + rx * p11
    am[5, 5] -= -ry * p02 + rx * p12


@numba.njit(cache=True)
def member_buoyancy(j1, j2, r1, r2, out):
    """Submerged volume below z = 0 of the (tapered) cylinder j1-j2 (global, radii r1, r2 [m]).

    Returns V [m^3] and fills out (3,) with the first moment int x dV (centre of buoyancy = out / V).
    """
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    dx = j2[0] - j1[0]
    dy = j2[1] - j1[1]
    dz = j2[2] - j1[2]
    L = math.sqrt(dx * dx + dy * dy + dz * dz)
    ex = dx / L
    ey = dy / L
    ez = dz / L
    px = -ez * ex
    py = -ez * ey
    pz = 1.0 - ez * ez
    sg = math.sqrt(px * px + py * py + pz * pz)
    if sg > 1e-12:
        px /= sg
        py /= sg
        pz /= sg
    else:
        sg = 0.0
        px = 0.0
        py = 0.0
        pz = 0.0
    tap = (r2 - r1) / L
    # f1(s) = h - R sg (>= 0: fully wet), f2(s) = h + R sg (<= 0: dry); h(s) = -(j1z + s ez)
    a1 = -j1[2] - r1 * sg
    b1 = -ez - tap * sg
    a2 = -j1[2] + r1 * sg
    b2 = -ez + tap * sg
    # breakpoints where the section starts / stops piercing the plane, sorted, inside (0, L)
    s1 = L
    s2 = L
    if b1 != 0.0:
        r = -a1 / b1
        if 0.0 < r < L:
            s1 = r
    if b2 != 0.0:
        r = -a2 / b2
        if 0.0 < r < L:
            s2 = r
    if s2 < s1:
        r = s1
        s1 = s2
        s2 = r
    vol = 0.0
    for q in range(3):
        if q == 0:
            sa = 0.0
            sb = s1
        elif q == 1:
            sa = s1
            sb = s2
        else:
            sa = s2
            sb = L
        if sb - sa <= 0.0:
            continue
        sm = 0.5 * (sa + sb)
        if a1 + b1 * sm >= 0.0:  # fully wet: A = pi R^2, polynomial -> exact with 4 points
            for n in range(GL4_X.size):
                s = sm + 0.5 * (sb - sa) * GL4_X[n]
                w = 0.5 * (sb - sa) * GL4_W[n]
                R = r1 + tap * s
                A = math.pi * R * R * w
                vol += A
                out[0] += A * (j1[0] + s * ex)
                out[1] += A * (j1[1] + s * ey)
                out[2] += A * (j1[2] + s * ez)
        elif a2 + b2 * sm <= 0.0:
            continue
        else:  # piercing: s = sa + (sb - sa)(1 - cos phi)/2
            for n in range(GL12_U.size):
                s = sa + (sb - sa) * GL12_U[n]
                w = (sb - sa) * GL12_V[n]
                R = r1 + tap * s
                h = -(j1[2] + s * ez)
                d = h / sg
                if d > R:
                    d = R
                elif d < -R:
                    d = -R
                root = math.sqrt(max(R * R - d * d, 0.0))
                A = math.pi * R * R - (R * R * math.acos(d / R) - d * root)
                Mu = -(2.0 / 3.0) * root * root * root
                vol += A * w
                out[0] += w * (A * (j1[0] + s * ex) + Mu * px)
                out[1] += w * (A * (j1[1] + s * ey) + Mu * py)
                out[2] += w * (A * (j1[2] + s * ez) + Mu * pz)
    return vol


@numba.njit(cache=True)
def _accumulate(out_loads, tr, f0, f1, f2, rx, ry, rz):
    out_loads[tr, 0] += f0
    out_loads[tr, 1] += f1
    out_loads[tr, 2] += f2
    out_loads[tr, 3] += ry * f2 - rz * f1
    out_loads[tr, 4] += rz * f0 - rx * f2
    out_loads[tr, 5] += rx * f1 - ry * f0


@numba.njit(cache=True)
def morison_loads_kernel(body, rho, g, geo_el, st_el, geo_end, st_end, geo_mem, out_loads, out_am,
                         out_el_force):
    """Morison loads about r0 (global) into out_loads (5,6) (terms + total), out_am (6,6) and
    out_el_force (ne,3); st_el / st_end from morison_kinematics_kernel (see the packed layouts)."""
    for a in range(6):
        for b in range(5):
            out_loads[b, a] = 0.0
        for b in range(6):
            out_am[a, b] = 0.0
    m3 = np.empty((3, 3))
    r0x = body[3, 0]
    r0y = body[3, 1]
    r0z = body[3, 2]
    v0x = body[4, 0]
    v0y = body[4, 1]
    v0z = body[4, 2]
    wx = body[5, 0]
    wy = body[5, 1]
    wz = body[5, 2]
    spin = wx != 0.0 or wy != 0.0 or wz != 0.0
    # ---- strips
    for i in range(geo_el.shape[0]):
        out_el_force[i, 0] = 0.0
        out_el_force[i, 1] = 0.0
        out_el_force[i, 2] = 0.0
        wet = st_el[i, 3]
        if wet <= 0.0:
            continue
        a0 = geo_el[i, 3]
        a1 = geo_el[i, 4]
        a2 = geo_el[i, 5]
        ex, ey, ez = pose_vector(body, a0, a1, a2)
        rx = st_el[i, 0] - r0x
        ry = st_el[i, 1] - r0y
        rz = st_el[i, 2] - r0z
        L = geo_el[i, 6] * wet
        D = geo_el[i, 7]
        flags = int(geo_el[i, 11])
        fx = 0.0
        fy = 0.0
        fz = 0.0
        if flags & 1:
            vx = st_el[i, 4] - (v0x + wy * rz - wz * ry)
            vy = st_el[i, 5] - (v0y + wz * rx - wx * rz)
            vz = st_el[i, 6] - (v0z + wx * ry - wy * rx)
            dot = vx * ex + vy * ey + vz * ez
            vx -= dot * ex
            vy -= dot * ey
            vz -= dot * ez
            c = 0.5 * rho * geo_el[i, 8] * D * L * math.sqrt(vx * vx + vy * vy + vz * vz)
            _accumulate(out_loads, 0, c * vx, c * vy, c * vz, rx, ry, rz)
            fx += c * vx
            fy += c * vy
            fz += c * vz
        if flags & 2:
            A = 0.25 * math.pi * D * D
            ca = geo_el[i, 9]
            ax = st_el[i, 7]
            ay = st_el[i, 8]
            az = st_el[i, 9]
            dot = ax * ex + ay * ey + az * ez
            c = rho * (geo_el[i, 10] + ca) * A * L
            gx = c * (ax - dot * ex)
            gy = c * (ay - dot * ey)
            gz = c * (az - dot * ez)
            _accumulate(out_loads, 1, gx, gy, gz, rx, ry, rz)
            fx += gx
            fy += gy
            fz += gz
            if ca != 0.0:
                ma = rho * ca * A * L
                m3[0, 0] = ma * (1.0 - ex * ex)
                m3[0, 1] = -ma * ex * ey
                m3[0, 2] = -ma * ex * ez
                m3[1, 0] = m3[0, 1]
                m3[1, 1] = ma * (1.0 - ey * ey)
                m3[1, 2] = -ma * ey * ez
                m3[2, 0] = m3[0, 2]
                m3[2, 1] = m3[1, 2]
                m3[2, 2] = ma * (1.0 - ez * ez)
                _add_mass_6x6(out_am, m3, rx, ry, rz)
                if spin:  # centripetal acceleration w x (w x r) of the body point
                    cx = wy * rz - wz * ry
                    cy = wz * rx - wx * rz
                    cz = wx * ry - wy * rx
                    qx = wy * cz - wz * cy
                    qy = wz * cx - wx * cz
                    qz = wx * cy - wy * cx
                    gx = -(m3[0, 0] * qx + m3[0, 1] * qy + m3[0, 2] * qz)
                    gy = -(m3[1, 0] * qx + m3[1, 1] * qy + m3[1, 2] * qz)
                    gz = -(m3[2, 0] * qx + m3[2, 1] * qy + m3[2, 2] * qz)
                    _accumulate(out_loads, 3, gx, gy, gz, rx, ry, rz)
                    fx += gx
                    fy += gy
                    fz += gz
        out_el_force[i, 0] = fx
        out_el_force[i, 1] = fy
        out_el_force[i, 2] = fz
    # ---- member ends / heave plates
    for j in range(geo_end.shape[0]):
        if st_end[j, 3] <= 0.0:
            continue
        a0 = geo_end[j, 3]
        a1 = geo_end[j, 4]
        a2 = geo_end[j, 5]
        ex, ey, ez = pose_vector(body, a0, a1, a2)
        rx = st_end[j, 0] - r0x
        ry = st_end[j, 1] - r0y
        rz = st_end[j, 2] - r0z
        flags = int(geo_end[j, 12])
        if (flags & 1) and geo_end[j, 9] != 0.0:
            vx = st_end[j, 4] - (v0x + wy * rz - wz * ry)
            vy = st_end[j, 5] - (v0y + wz * rx - wx * rz)
            vz = st_end[j, 6] - (v0z + wx * ry - wy * rx)
            dot = vx * ex + vy * ey + vz * ez
            c = 0.5 * rho * geo_end[j, 9] * geo_end[j, 7] * abs(dot) * dot
            _accumulate(out_loads, 0, c * ex, c * ey, c * ez, rx, ry, rz)
        if flags & 2:
            ma = rho * geo_end[j, 10] * geo_end[j, 8]
            dot = st_end[j, 7] * ex + st_end[j, 8] * ey + st_end[j, 9] * ez
            c = ma * dot + geo_end[j, 11] * st_end[j, 10] * geo_end[j, 6]
            _accumulate(out_loads, 1, c * ex, c * ey, c * ez, rx, ry, rz)
            if ma != 0.0:
                m3[0, 0] = ma * ex * ex
                m3[0, 1] = ma * ex * ey
                m3[0, 2] = ma * ex * ez
                m3[1, 0] = m3[0, 1]
                m3[1, 1] = ma * ey * ey
                m3[1, 2] = ma * ey * ez
                m3[2, 0] = m3[0, 2]
                m3[2, 1] = m3[1, 2]
                m3[2, 2] = ma * ez * ez
                _add_mass_6x6(out_am, m3, rx, ry, rz)
                if spin:
                    cx = wy * rz - wz * ry
                    cy = wz * rx - wx * rz
                    cz = wx * ry - wy * rx
                    qx = wy * cz - wz * cy
                    qy = wz * cx - wx * cz
                    qz = wx * cy - wy * cx
                    c = -ma * (qx * ex + qy * ey + qz * ez)
                    _accumulate(out_loads, 3, c * ex, c * ey, c * ez, rx, ry, rz)
    # ---- buoyancy
    j1 = np.empty(3)
    j2 = np.empty(3)
    mom = np.empty(3)
    for m in range(geo_mem.shape[0]):
        if geo_mem[m, 8] == 0.0:
            continue
        for c in range(3):
            j1[c] = body[3, c] + body[c, 0] * geo_mem[m, 0] + body[c, 1] * geo_mem[m, 1] + body[c, 2] * geo_mem[m, 2]
            j2[c] = body[3, c] + body[c, 0] * geo_mem[m, 3] + body[c, 1] * geo_mem[m, 4] + body[c, 2] * geo_mem[m, 5]
        r1 = geo_mem[m, 6]
        r2 = geo_mem[m, 7]
        if j1[2] >= r1 and j2[2] >= r2:
            continue
        vol = member_buoyancy(j1, j2, r1, r2, mom)
        if vol <= 0.0:
            continue
        # vertical force rho g V at the centre of buoyancy x_cb = mom / V:  (x_cb - r0) x (0, 0, F)
        out_loads[2, 2] += rho * g * vol
        out_loads[2, 3] += rho * g * (mom[1] - vol * r0y)
        out_loads[2, 4] -= rho * g * (mom[0] - vol * r0x)
    for a in range(6):
        out_loads[4, a] = out_loads[0, a] + out_loads[1, a] + out_loads[2, a] + out_loads[3, a]


@numba.njit(cache=True)
def move_points_rigidly(body, kin_body, st_el, st_end):
    """Move evaluation points found at pose kin_body rigidly to pose body: x -> r0 + R Rk^T (x - rk)."""
    T = np.empty((3, 3))
    for a in range(3):
        for b in range(3):
            T[a, b] = body[a, 0] * kin_body[b, 0] + body[a, 1] * kin_body[b, 1] + body[a, 2] * kin_body[b, 2]
    for st in (st_el, st_end):                      # columns 0:3 of both layouts are the positions
        for i in range(st.shape[0]):
            d0 = st[i, 0] - kin_body[3, 0]
            d1 = st[i, 1] - kin_body[3, 1]
            d2 = st[i, 2] - kin_body[3, 2]
            for a in range(3):
                st[i, a] = body[3, a] + T[a, 0] * d0 + T[a, 1] * d1 + T[a, 2] * d2


@numba.njit(cache=True)
def morison_step_kernel(body, kin_body, wave_tab, depth, g, rho, t, stretching, cur, geo_el, geo_end, geo_mem,
                        st_el, st_end, out_loads, out_am, out_el_force):
    """One call per time step: kinematics at the pose kin_body, then loads at the pose body.

    With kin_body != body (undisplaced kinematics) the evaluation points are moved rigidly to the
    actual pose before the loads are computed.
    """
    morison_kinematics_kernel(kin_body, wave_tab, depth, g, rho, t, stretching, cur, geo_el, geo_end,
                              st_el, st_end)
    same = True
    for a in range(4):
        for b in range(3):
            if kin_body[a, b] != body[a, b]:
                same = False
    if not same:
        move_points_rigidly(body, kin_body, st_el, st_end)
    morison_loads_kernel(body, rho, g, geo_el, st_el, geo_end, st_end, geo_mem, out_loads, out_am, out_el_force)


# ----------------------------------------------------------------------------- model
class MorisonModel:
    """Strip discretisation of a set of members plus preallocated buffers for the kernels.

    Parameters: members (MorisonMember list), rho [kg/m^3], g [m/s^2], stretching ('none',
    'vertical', 'extrapolation', 'wheeler'), kinematics_at ('displaced' or 'undisplaced'; the
    latter evaluates the waves at the strips' positions for ``reference_pose`` = (r0, R), default
    the origin without rotation, as HydroDyn with WaveDisp = 0).
    ``compute`` runs one ``morison_step_kernel`` call; the buffers (``geo_*``, ``st_*``,
    ``out_loads``, ``added_mass``) can be handed to the kernels directly by the glue.
    """

    def __init__(self, members, *, rho: float = RHO_WATER, g: float = G, stretching="wheeler",
                 kinematics_at: str = "displaced", reference_pose=None) -> None:
        members = list(members)
        if not members:
            raise DeckError("a Morison model needs at least one member", key="members")
        for m in members:
            if not isinstance(m, MorisonMember):
                raise DeckError("members must be MorisonMember objects", key="members", value=type(m).__name__)
        if kinematics_at not in ("displaced", "undisplaced"):
            raise DeckError("unknown kinematics position option", key="morison.kinematics_at",
                            value=kinematics_at, expected="'displaced' or 'undisplaced'")
        self.members = members
        self.rho = float(rho)
        self.g = float(g)
        self.stretching = stretching_code(stretching)
        self.kinematics_at = kinematics_at
        if reference_pose is None:
            reference_pose = (np.zeros(3), np.eye(3))
        self.kin_body = np.zeros((6, 3))
        self.kin_body[:3] = np.asarray(reference_pose[1], dtype=float).reshape(3, 3)
        self.kin_body[3] = np.asarray(reference_pose[0], dtype=float).reshape(3)
        self.body = np.zeros((6, 3))
        self.body[:3] = np.eye(3)
        self._build()

    def _build(self) -> None:
        el, ends, mem = [], [], []
        owner = []
        for im, m in enumerate(self.members):
            j1 = np.array(m.joint1)
            j2 = np.array(m.joint2)
            L = m.length
            e = (j2 - j1) / L
            d1 = float(m.diameter)
            d2 = float(m.diameter2) if m.diameter2 is not None else d1
            n = max(1, int(math.ceil(L / m.max_strip_length - 1e-9)))
            fl = float((_F_DRAG if m.drag else 0) | (_F_INERTIA if m.inertia else 0))
            cp = 0.0 if m.flooded else m.cp
            for si in (np.arange(n) + 0.5) / n:
                el.append([*(j1 + si * (j2 - j1)), *e, L / n, d1 + si * (d2 - d1), m.cd, m.ca, cp, fl])
                owner.append(im)
            for end, (jp, dj, sign) in enumerate(((j1, d1, 1.0), (j2, d2, -1.0))):
                if not m.exposed_ends[end]:
                    continue
                if m.axial_cd == 0.0 and m.axial_ca == 0.0 and (m.axial_cp == 0.0 or m.flooded):
                    continue
                dp = float(m.plate_diameter) if m.plate_diameter is not None else dj
                ends.append([*jp, *(sign * e),  # axis from the end face into the member
                             0.0 if m.flooded else 0.25 * math.pi * dj * dj, 0.25 * math.pi * dp * dp,
                             (2.0 / 3.0) * math.pi * (0.5 * dp) ** 3,
                             m.axial_cd, m.axial_ca, 0.0 if m.flooded else m.axial_cp, fl])
            mem.append([*j1, *j2, 0.5 * d1, 0.5 * d2, 1.0 if (m.buoyancy and not m.flooded) else 0.0])
        self.geo_el = np.ascontiguousarray(np.array(el, dtype=float).reshape(-1, 12))
        self.geo_end = np.ascontiguousarray(np.array(ends, dtype=float).reshape(-1, 13))
        self.geo_mem = np.ascontiguousarray(np.array(mem, dtype=float).reshape(-1, 9))
        self.el_member = np.array(owner, dtype=np.int64)
        ne, nd = self.geo_el.shape[0], self.geo_end.shape[0]
        self.st_el = np.zeros((ne, 10))
        self.st_end = np.zeros((nd, 11))
        self.out_loads = np.zeros((5, 6))
        self.added_mass = np.zeros((6, 6))
        self.el_force = np.zeros((ne, 3))
        self._still = np.zeros((6, 0))

    @property
    def n_elements(self) -> int:
        return int(self.geo_el.shape[0])

    @property
    def n_ends(self) -> int:
        return int(self.geo_end.shape[0])

    def compute(self, t: float, r0, R, v0, omega, *, waves: WaveComponents | None = None,
                current: CurrentProfile | np.ndarray | None = None) -> MorisonLoads:
        """Loads at time t [s] for pose (r0 [m], R body->global) and velocity (v0 [m/s], omega [rad/s])."""
        body = self.body
        body[:3] = R
        body[3] = r0
        body[4] = v0
        body[5] = omega
        if current is None:
            cur = _ZERO_CURRENT
        elif isinstance(current, CurrentProfile):
            cur = current.params()
        else:
            cur = current
        if waves is None:
            tab = self._still
            depth = current.depth if isinstance(current, CurrentProfile) else math.inf
        else:
            tab = waves.table
            depth = waves.depth
        kin = body if self.kinematics_at == "displaced" else self.kin_body
        morison_step_kernel(body, kin, tab, depth, self.g, self.rho, float(t), self.stretching, cur,
                            self.geo_el, self.geo_end, self.geo_mem, self.st_el, self.st_end,
                            self.out_loads, self.added_mass, self.el_force)
        return MorisonLoads(self.out_loads[4], self.out_loads[:4], self.added_mass, self.el_force,
                            self.st_el[:, 0:3], self.st_el[:, 3])

    def compute_dofs(self, t: float, q, qdot, **kw) -> MorisonLoads:
        """Convenience: q = (surge, sway, heave, roll, pitch, yaw) [m, rad] (R from rotation_matrix);
        qdot = (translational velocity [m/s], angular velocity [rad/s] in the global frame)."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qdot, dtype=float)
        return self.compute(t, q[:3], rotation_matrix(q[3], q[4], q[5]), qd[:3], qd[3:6], **kw)


_ZERO_CURRENT = CurrentProfile().params()
