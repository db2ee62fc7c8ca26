"""Tower influence on the rotor inflow (potential-flow tower dam) and tower drag loads.

Potential flow around a cylinder of radius R = D/2 in a uniform stream U0 (AeroDyn
TwrPotent = 1), in coordinates normal to the tower axis with x along the local undisturbed
wind and y = axis x x, normalised by R (xb = x/R, yb = y/R, rb^2 = xb^2 + yb^2):

    u/U0 = 1 - (xb^2 - yb^2)/rb^4,        v/U0 = -2 xb yb / rb^4

(complex potential U0 (z + R^2/z)). TwrPotent = 2 adds Bak's drag correction, a source term
of strength Cd/(2 pi) with the doublet centre moved 0.1 R downwind:
u/U0 += Cd/(2 pi) xs/rs^2, v/U0 += Cd/(2 pi) yb/rs^2, xs = xb + 0.1, rs^2 = xs^2 + yb^2
(in the doublet term xb is replaced by xs as well). The disturbance applies between the
lowest and highest tower stations and outside the cylinder (rb >= 1).

Tower drag per unit length (AeroDyn TwrAero, normal flow only): f = rho/2 Cd D |V_n| V_n,
V_n the part of the relative velocity (wind - tower motion) normal to the tower axis.

Public API (numba kernels over preallocated arrays)
--------------------------------------------------
- ``tower_potential_factors(xb, yb, cd, model) -> (u/U0, v/U0)``
- ``tower_disturbed_wind(points, wind, base, axis, elev, diam, cd, model, out)``
- ``tower_drag_loads(vrel, axes, diam, cd, rho, out)``
- per-point helpers inlined by the fused rotor kernels (node_coupling.py):
  ``disturbed_wind_point(...)``, ``drag_per_length(...)``
"""

from __future__ import annotations

import math

import numba

TWR_NONE = 0
TWR_POTENTIAL = 1
TWR_POTENTIAL_BAK = 2

__all__ = ["TWR_NONE", "TWR_POTENTIAL", "TWR_POTENTIAL_BAK", "tower_potential_factors",
           "tower_disturbed_wind", "tower_drag_loads", "disturbed_wind_point", "drag_per_length"]


@numba.njit(cache=True)
def tower_potential_factors(xb, yb, cd, model):
    """(u/U0, v/U0) of the potential-flow tower dam at normalised position (xb, yb)."""
    if model == TWR_NONE:
        return 1.0, 0.0
    xs = xb + 0.1 if model == TWR_POTENTIAL_BAK else xb
    r2 = xs * xs + yb * yb
    if r2 < 1e-12:
        return 0.0, 0.0
    u = 1.0 - (xs * xs - yb * yb) / (r2 * r2)
    v = -2.0 * xs * yb / (r2 * r2)
    if model == TWR_POTENTIAL_BAK:
        u += cd / (2.0 * math.pi) * xs / r2
        v += cd / (2.0 * math.pi) * yb / r2
    return u, v


@numba.njit(cache=True, inline="always")
def _interp(x, xs, ys):
    n = xs.shape[0]
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    j = 0
    while xs[j + 1] < x:
        j += 1
    w = (x - xs[j]) / (xs[j + 1] - xs[j])
    return ys[j] + w * (ys[j + 1] - ys[j])


@numba.njit(cache=True, inline="always")
def disturbed_wind_point(p0, p1, p2, w0, w1, w2, b0, b1, b2, axis, elev, diam, cd, model):
    """Wind (w0, w1, w2) at the point (p0, p1, p2) disturbed by a straight tower from the base
    (b0, b1, b2) along the unit ``axis`` (see ``tower_disturbed_wind``); returns 3 components."""
    if model == TWR_NONE:
        return w0, w1, w2
    d0 = p0 - b0
    d1 = p1 - b1
    d2 = p2 - b2
    s = d0 * axis[0] + d1 * axis[1] + d2 * axis[2]
    if s < elev[0] or s > elev[elev.shape[0] - 1]:
        return w0, w1, w2
    R = 0.5 * _interp(s, elev, diam)
    c = _interp(s, elev, cd)
    d0 -= s * axis[0]
    d1 -= s * axis[1]
    d2 -= s * axis[2]
    wa = w0 * axis[0] + w1 * axis[1] + w2 * axis[2]
    n0 = w0 - wa * axis[0]
    n1 = w1 - wa * axis[1]
    n2 = w2 - wa * axis[2]
    U0 = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    if U0 < 1e-9 or R <= 0.0:
        return w0, w1, w2
    x0 = n0 / U0
    x1 = n1 / U0
    x2 = n2 / U0
    y0 = axis[1] * x2 - axis[2] * x1
    y1 = axis[2] * x0 - axis[0] * x2
    y2 = axis[0] * x1 - axis[1] * x0
    xb = (d0 * x0 + d1 * x1 + d2 * x2) / R
    yb = (d0 * y0 + d1 * y1 + d2 * y2) / R
    if xb * xb + yb * yb < 1.0:
        return w0, w1, w2
    u, v = tower_potential_factors(xb, yb, c, model)
    return (w0 + U0 * ((u - 1.0) * x0 + v * y0), w1 + U0 * ((u - 1.0) * x1 + v * y1),
            w2 + U0 * ((u - 1.0) * x2 + v * y2))


@numba.njit(cache=True, _nrt=False)
def tower_disturbed_wind(points, wind, base, axis, elev, diam, cd, model, out):
    """Wind at points (n,3) disturbed by a straight tower (base (3), unit axis (3) upwards).

    elev/diam/cd: tower table (elevation along the axis from ``base`` [m], diameter [m], Cd).
    out (n,3) receives the disturbed wind (may alias ``wind``: each point is read before written).
    """
    for k in range(points.shape[0]):
        o0, o1, o2 = disturbed_wind_point(points[k, 0], points[k, 1], points[k, 2], wind[k, 0], wind[k, 1],
                                          wind[k, 2], base[0], base[1], base[2], axis, elev, diam, cd, model)
        out[k, 0] = o0
        out[k, 1] = o1
        out[k, 2] = o2


@numba.njit(cache=True, inline="always")
def drag_per_length(v0, v1, v2, a0, a1, a2, diam, cd, rho):
    """Tower drag per unit length [N/m] of the relative velocity v at a node of unit axis a:
    rho/2 cd D |V_n| V_n (3 components)."""
    va = v0 * a0 + v1 * a1 + v2 * a2
    n0 = v0 - va * a0
    n1 = v1 - va * a1
    n2 = v2 - va * a2
    vm = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    f = 0.5 * rho * cd * diam * vm
    return f * n0, f * n1, f * n2


@numba.njit(cache=True, _nrt=False)
def tower_drag_loads(vrel, axes, diam, cd, rho, out):
    """Drag per unit length [N/m] at tower nodes: out[k] = rho/2 cd D |V_n| V_n.

    vrel (n,3) relative velocity wind - tower; axes (n,3) unit tower axis at the nodes.
    """
    for k in range(vrel.shape[0]):
        f0, f1, f2 = drag_per_length(vrel[k, 0], vrel[k, 1], vrel[k, 2], axes[k, 0], axes[k, 1], axes[k, 2],
                                     diam[k], cd[k], rho)
        out[k, 0] = f0
        out[k, 1] = f1
        out[k, 2] = f2
