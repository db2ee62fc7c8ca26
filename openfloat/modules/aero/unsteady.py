"""Dynamic stall (unsteady airfoil aerodynamics) in state-space form, numba kernels.

Models (AeroDyn UA_Mod numbers):

* ``UA_HGM = 4``  Hansen-Gaunaa-Madsen 4-state Beddoes-Leishman-type model (Hansen, Gaunaa &
  Madsen 2004, Riso-R-1354; AeroDyn UA theory). With T_u = c/(2U):

  - x1' = -(b1/T_u + U'/U) x1 + b1 A1 alpha/T_u,  x2' likewise with (b2, A2)
  - alpha_E = alpha (1 - A1 - A2) + x1 + x2                       (attached-flow lag, Wagner)
  - x3' = (cl_p - x3)/(T_p T_u),  cl_p = cl_alpha (alpha_E - alpha0) + pi T_u alpha'
  - alpha_F = (x3 - pi T_u alpha')/cl_alpha + alpha0                (pressure lag)
  - x4' = (f_st(alpha_F) - x4)/(T_f0 T_u)                             (boundary-layer lag)
  - cl = x4 cl_alpha (alpha_E - alpha0) + (1 - x4) cl_fs(alpha_E) + dcl(alpha_E) + pi T_u alpha'
    = cl_st(alpha_E) + (x4 - f_st(alpha_E)) (cl_alpha (alpha_E - alpha0) - cl_fs(alpha_E)) + pi T_u alpha'
  - cd = cd(alpha_E) + (alpha - alpha_E) cl + (cd(alpha_E) - Cd0) [(sqrt f_st(alpha_E) -
    sqrt x4)/2 - (f_st(alpha_E) - x4)/4]
  - cm = cm(alpha_E) - (pi/2) T_u alpha'   (quasi-steady cm at alpha_E plus pitch-rate term;
    the x_cp-based separated-flow cm of AeroDyn is not modelled)

* ``UA_OYE = 6``  Oye's one-state separation model: x4' = (f_st(alpha) - x4)/(T_f0 T_u),
  cl = x4 cl_alpha (alpha - alpha0) + (1 - x4) cl_fs(alpha) + dcl(alpha)
  = cl_st(alpha) + (x4 - f_st(alpha)) (cl_alpha (alpha - alpha0) - cl_fs(alpha)), cd, cm static.

* ``UA_BL = 13``  AeroDyn's Beddoes-Leishman UA_Mod 3 (Minnema/Pierce, FLookup) with its
  dynamics: the discrete-time model of :mod:`.beddoes_leishman` (Kelvin chain with Mach
  correction, filtered alpha and pitch rate, Wagner lag X1/X2, impulsive terms, leading-edge
  pressure lag, separation-point lag, vortex lift with leading-edge separation, AeroDyn's Cm).
  Its states are discrete (UA_NX values per node), advanced once per committed step; outputs
  at an intermediate time are one step of the recursion of the elapsed length (x[K_STEP]).

* ``UA_BL_QS = 3`` / ``UA_BL_QS_GONZALEZ = 2``  the Beddoes-Leishman models of AeroDyn
  (Minnema/Pierce, Gonzalez) reduced to their **steady-state limit** (no states): cl, cd from
  :mod:`.bl_steady_state` (the polar with the normal force capped at the file's C_nalpha line
  where the Kirchhoff inversion saturates; no Mach correction), cm static (deck ``bl_steady``;
  the file's UA_Mod 2 runs as this, UA_Mod 3 as ``UA_BL``).

dcl = cl_st - [f_st cl_alpha (alpha - alpha0) + (1 - f_st) cl_fs] (evaluated with the
interpolated f_st, cl_fs) is the part of the static polar the Kirchhoff decomposition cannot
represent (f_st clips at 1 where the polar lies above the lift line; interpolation between
table points); adding it makes the steady state of both models the static polar exactly; it
is zero on a polar that obeys the decomposition. Airfoils without lift (cylinders) or with
C_nalpha = 0 in the file get no UA (static polar).

alpha is the angle of attack at the 3/4-chord point [rad], U the relative speed [m/s].
States are stored as x[..., UA_NX]; HGM uses x[..., 0:4], Oye only x[..., 3], B-L all. Integration over a step: classical
RK4 with alpha, U linear in time over the step (alpha', U' constant), sub-stepped to the
smallest model time constant (stable for any dt); x4 clipped to [0, 1].
Below ``U_MIN`` the states are frozen and outputs fall back to the static polar.

Public API
----------
- ``ua_init(mode, alpha, U, chord, iaf, re, *pp...) -> x (4,)`` steady states
- ``ua_coefs(mode, x, alpha, alpha_dot, U, chord, iaf, re, *pp...) -> (cl, cd, cm)``
- ``ua_deriv(mode, x, alpha, alpha_dot, U, U_dot, chord, iaf, re, *pp..., dx)``
- ``ua_step(mode, dt, x, alpha_a, alpha_b, U_a, U_b, chord, iaf, re, *pp..., wk)`` in place RK4
- ``ua_step_all(mode, dt, x(nb,nn,UA_NX), alpha_old, alpha_new, U_old, U_new, chord, af_idx, re,
  pp..., wk)`` in place over all nodes (wk: (5, 4) scratch). For UA_BL one discrete step of
  size dt to the inputs alpha_new, U_new (alpha_old, U_old unused: the states hold them).
``pp...`` is ``(alpha, cl, cd, cm, sep, tab_off, af_off, logre, ua)`` of a PackedPolars.

The per-node kernels are compiled without numba's runtime (``_nrt=False``: no reference counting of
the polar arrays at each per-node call; HGM/Oye updates 3.5x, B-L 2x faster); ``ua_init`` allocates
and keeps it (ua_init_all fills the states in place without it).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .airfoil import UA_INDEX, polar_eval, polar_eval_ua
from .beddoes_leishman import UA_NX, bl_active, bl_coefs, bl_init, bl_step
from .bl_steady_state import UA_BL_GONZALEZ, UA_BL_MINNEMA_PIERCE

UA_NONE = 0
UA_HGM = 4
UA_OYE = 6
# B-L Gonzalez / Minnema-Pierce (AeroDyn UA_Mod 2 / 3): their steady-state limit only
UA_BL_QS_GONZALEZ = UA_BL_GONZALEZ
UA_BL_QS = UA_BL_MINNEMA_PIERCE
UA_BL = 13  # B-L Minnema/Pierce (AeroDyn UA_Mod 3) with its dynamics
U_MIN = 1.0  # m/s, below this UA states are frozen

_IA0 = UA_INDEX["alpha0"]
_ICLA = UA_INDEX["cl_alpha"]
_IA1 = UA_INDEX["A1"]
_IA2 = UA_INDEX["A2"]
_IB1 = UA_INDEX["b1"]
_IB2 = UA_INDEX["b2"]
_ITF = UA_INDEX["T_f0"]
_ITP = UA_INDEX["T_p"]
_ICD0 = UA_INDEX["Cd0"]
_ICUT = UA_INDEX["UACutout"]

__all__ = ["UA_NONE", "UA_HGM", "UA_OYE", "UA_BL", "UA_BL_QS", "UA_BL_QS_GONZALEZ", "UA_NX", "is_stateful",
           "has_states", "ua_mode_from_file", "ua_init", "ua_coefs", "ua_deriv", "ua_step",
           "ua_step_all", "ua_init_all"]


def ua_mode_from_file(ua_mod: int) -> int:
    """openfloat UA mode for an AeroDyn UA_Mod: 0 none, 2 B-L Gonzalez steady-state limit,
    3 B-L Minnema/Pierce with its dynamics (UA_BL, as AeroDyn; its steady-state limit is ``unsteady:
    bl_steady``), 4 HGM, 5 HGM (its vortex-lift extension not modelled), 6 Oye; 7 (Boeing-Vertol) and
    unknown values have no model here: static polars. Every substitution is reported with a warning.

    UA_Mod 3 runs the dynamics because they reproduce AeroDyn where the steady-state limit does not
    (docs/user/aero_inflow.md, issue 18 item 5): rigid sweep thrust/torque within 0.16 % of OpenFAST's
    at 8/11/18 m/s (steady limit up to -1.2 %), the rosco NREL-5MW deck's 60 s rotor-speed history within
    0.4 % of its range, the operating MIT/NREL TLP tower-base moment std within 3 % (steady limit -22 %)."""
    import warnings

    if ua_mod in (UA_NONE, UA_HGM, UA_OYE):
        return ua_mod
    if ua_mod == UA_BL_MINNEMA_PIERCE:
        return UA_BL
    if ua_mod == UA_BL_QS_GONZALEZ:
        warnings.warn(f"aero: AeroDyn UA_Mod = {ua_mod} (Beddoes-Leishman, Gonzalez) is modelled by its "
                      "steady-state limit (bl_steady_state: the file's C_nalpha caps the attached-flow normal "
                      "force); its dynamics are not: use unsteady: bl (UA_Mod 3), hgm or oye for dynamic "
                      "stall", stacklevel=3)
        return ua_mod
    if ua_mod == 5:
        warnings.warn("aero: AeroDyn UA_Mod = 5 (HGM with vortex lift) runs as HGM (UA_Mod 4) without the "
                      "vortex-lift state", stacklevel=3)
        return UA_HGM
    warnings.warn(f"aero: AeroDyn UA_Mod = {ua_mod} has no model in openfloat; static polars are used "
                  "(set unsteady: none | oye | hgm | bl_steady in the aero section to choose)", stacklevel=3)
    return UA_NONE


@numba.njit(cache=True, _nrt=False)
def is_stateful(mode):
    """True for the models whose outputs need initialised states (HGM, Oye). The B-L modes give
    their steady state without states (UA_BL: while its states are not initialised, e.g. in the
    steady solver or before the first committed step)."""
    return mode == UA_HGM or mode == UA_OYE


@numba.njit(cache=True, _nrt=False)
def has_states(mode):
    """True for the models with states to advance (HGM, Oye, B-L dynamic)."""
    return mode == UA_HGM or mode == UA_OYE or mode == UA_BL


@numba.njit(cache=True, _nrt=False)
def _ua_row(af_off, iaf):
    """UA coefficients of the first table of airfoil iaf (AeroDyn AFTabMod=1 convention)."""
    return af_off[iaf]


@numba.njit(cache=True, _nrt=False)
def _ua_init_into(mode, x, alpha, iaf, re, p_alpha, p_sep, tab_off, af_off, logre, p_ua):
    """Steady-state HGM / Oye states for a constant alpha into x[:4] (x[:3] = 0 but for HGM)."""
    t = _ua_row(af_off, iaf)
    fst, _ = polar_eval_ua(p_alpha, p_sep, tab_off, af_off, logre, iaf, alpha, re)
    x[0] = 0.0
    x[1] = 0.0
    x[2] = 0.0
    if mode == UA_HGM:
        x[0] = p_ua[t, _IA1] * alpha
        x[1] = p_ua[t, _IA2] * alpha
        x[2] = p_ua[t, _ICLA] * (alpha - p_ua[t, _IA0])
    x[3] = fst


@numba.njit(cache=True)
def ua_init(mode, alpha, U, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off,
            af_off, logre, p_ua):
    """Steady-state UA states for a constant alpha."""
    x = np.zeros(4)
    _ua_init_into(mode, x, alpha, iaf, re, p_alpha, p_sep, tab_off, af_off, logre, p_ua)
    return x


@numba.njit(cache=True, inline="always")
def ua_coefs(mode, x, alpha, alpha_dot, U, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua):
    """Unsteady (cl, cd, cm) from the states x and the current inputs (direct feedthrough);
    UA_NONE (and every model where it is off: below U_MIN, beyond UACutout, airfoils without UA)
    the static polar at alpha.

    Inlined into bem_rotor, so each polar lookup written here is compiled into it: two sites, the
    (cl, cd, cm) columns at alpha_L (alpha, or alpha_E for HGM; the B-L steady state's cl, cd rows of
    p_sep for UA_BL_QS*: airfoil.polar_eval_bl) and f_st, cl_fs at alpha_L, instead of one per model
    (about 1.5 s of first compile each)."""
    if mode == UA_BL and U >= U_MIN and bl_active(iaf, af_off, p_ua):
        return bl_coefs(x, alpha, U, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off,
                        logre, p_ua)
    t = _ua_row(af_off, iaf)
    a0 = p_ua[t, _IA0]
    c_l = p_cl
    c_d = p_cd
    aL = alpha
    dyn = False
    if (mode == UA_BL_QS or mode == UA_BL_QS_GONZALEZ) and U >= U_MIN:
        row = 2 if mode == UA_BL_QS else 4     # the B-L steady state: airfoil.polar_eval_bl(..., row)
        c_l = p_sep[row]
        c_d = p_sep[row + 1]
    else:
        # HGM / Oye on (else B-L and the B-L steady state below U_MIN, UA_NONE: static polar at alpha)
        dyn = (mode == UA_HGM or mode == UA_OYE) and not (U < U_MIN or abs(alpha - a0) > p_ua[t, _ICUT])
        if dyn and mode == UA_HGM:
            A1 = p_ua[t, _IA1]
            A2 = p_ua[t, _IA2]
            aL = alpha * (1.0 - A1 - A2) + x[0] + x[1]      # alpha_E
    cl_s, cd_s, cm_s = polar_eval(p_alpha, c_l, c_d, p_cm, tab_off, af_off, logre, iaf, aL, re)
    if not dyn:
        return cl_s, cd_s, cm_s
    cla = p_ua[t, _ICLA]
    x4 = min(max(x[3], 0.0), 1.0)
    fst, clfs = polar_eval_ua(p_alpha, p_sep, tab_off, af_off, logre, iaf, aL, re)
    if mode == UA_OYE:
        return cl_s + (x4 - fst) * (cla * (alpha - a0) - clfs), cd_s, cm_s
    Tu = 0.5 * chord / U
    aE = aL
    fstE, clfsE = fst, clfs
    clE, cdE, cmE = cl_s, cd_s, cm_s
    nc = math.pi * Tu * alpha_dot
    # = x4 cl_a (aE - a0) + (1 - x4) cl_fs(aE) + [cl_st(aE) - decomposition of cl_st at aE]
    cl = clE + (x4 - fstE) * (cla * (aE - a0) - clfsE) + nc
    fe = min(max(fstE, 0.0), 1.0)
    cd = cdE + (alpha - aE) * cl + (cdE - p_ua[t, _ICD0]) * (
        0.5 * (math.sqrt(fe) - math.sqrt(x4)) - 0.25 * (fe - x4))
    cm = cmE - 0.5 * nc
    return cl, cd, cm


@numba.njit(cache=True, _nrt=False)
def ua_deriv(mode, x, alpha, alpha_dot, U, U_dot, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm,
             p_sep, tab_off, af_off, logre, p_ua, dx):
    """State derivatives dx = f(x, u) of the HGM / Oye model (see module docstring)."""
    dx[:] = 0.0
    if not is_stateful(mode) or U < U_MIN:
        return
    t = _ua_row(af_off, iaf)
    Tu = 0.5 * chord / U
    tf = p_ua[t, _ITF] * Tu
    aF = alpha                    # Oye: f_st at alpha; HGM: at alpha_F (one inlined lookup)
    if mode != UA_OYE:
        a0 = p_ua[t, _IA0]
        cla = p_ua[t, _ICLA]
        A1 = p_ua[t, _IA1]
        A2 = p_ua[t, _IA2]
        b1 = p_ua[t, _IB1]
        b2 = p_ua[t, _IB2]
        ud = U_dot / U
        dx[0] = -(b1 / Tu + ud) * x[0] + b1 * A1 * alpha / Tu
        dx[1] = -(b2 / Tu + ud) * x[1] + b2 * A2 * alpha / Tu
        aE = alpha * (1.0 - A1 - A2) + x[0] + x[1]
        nc = math.pi * Tu * alpha_dot
        clp = cla * (aE - a0) + nc
        tp = p_ua[t, _ITP] * Tu
        dx[2] = (clp - x[2]) / tp
        aF = (x[2] - nc) / cla + a0
    fst, _ = polar_eval_ua(p_alpha, p_sep, tab_off, af_off, logre, iaf, aF, re)
    dx[3] = (fst - x[3]) / tf


@numba.njit(cache=True, _nrt=False)
def _rk4(mode, h, x, alpha_a, alpha_b, U_a, U_b, ad, Ud, chord, iaf, re, p_alpha, p_cl, p_cd,
         p_cm, p_sep, tab_off, af_off, logre, p_ua, wk):
    k1 = wk[0]
    k2 = wk[1]
    k3 = wk[2]
    k4 = wk[3]
    xt = wk[4]
    am = 0.5 * (alpha_a + alpha_b)
    Um = 0.5 * (U_a + U_b)
    ua_deriv(mode, x, alpha_a, ad, U_a, Ud, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua, k1)
    for j in range(4):
        xt[j] = x[j] + 0.5 * h * k1[j]
    ua_deriv(mode, xt, am, ad, Um, Ud, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua, k2)
    for j in range(4):
        xt[j] = x[j] + 0.5 * h * k2[j]
    ua_deriv(mode, xt, am, ad, Um, Ud, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua, k3)
    for j in range(4):
        xt[j] = x[j] + h * k3[j]
    ua_deriv(mode, xt, alpha_b, ad, U_b, Ud, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua, k4)
    for j in range(4):
        x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
    x[3] = min(max(x[3], 0.0), 1.0)


@numba.njit(cache=True, _nrt=False)
def ua_step(mode, dt, x, alpha_a, alpha_b, U_a, U_b, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm,
            p_sep, tab_off, af_off, logre, p_ua, wk):
    """Advance x (4,) in place from t to t+dt (RK4; alpha, U linear in time over the step).

    The step is split into n sub-steps of at most the smallest time constant of the model
    (T_u min(1/b1, 1/b2, T_p, T_f0)), so the explicit scheme stays stable and accurate for
    any dt. wk: preallocated (5, 4) scratch array. UA_BL: one discrete step of size dt to the
    inputs (alpha_b, U_b) (:func:`.beddoes_leishman.bl_step`).
    """
    if mode == UA_BL:
        bl_step(dt, x, alpha_b, U_b, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off,
                logre, p_ua)
        return
    if not is_stateful(mode) or dt <= 0.0 or min(U_a, U_b) < U_MIN:
        return
    ad = (alpha_b - alpha_a) / dt
    Ud = (U_b - U_a) / dt
    t = _ua_row(af_off, iaf)
    tu_min = 0.5 * chord / max(U_a, U_b)
    tmin = p_ua[t, _ITF]
    if mode == UA_HGM:
        tmin = min(tmin, p_ua[t, _ITP], 1.0 / p_ua[t, _IB1], 1.0 / p_ua[t, _IB2])
    tmin *= tu_min
    if abs(Ud) > 0.0:
        tmin = min(tmin, min(U_a, U_b) / abs(Ud))
    nsub = int(math.ceil(dt / tmin)) if tmin > 0.0 else 1
    nsub = max(1, min(nsub, 10000))
    h = dt / nsub
    for s in range(nsub):
        f0 = s / nsub
        f1 = (s + 1.0) / nsub
        _rk4(mode, h, x, alpha_a + f0 * (alpha_b - alpha_a), alpha_a + f1 * (alpha_b - alpha_a),
             U_a + f0 * (U_b - U_a), U_a + f1 * (U_b - U_a), ad, Ud, chord, iaf, re, p_alpha,
             p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua, wk)


@numba.njit(cache=True, _nrt=False)
def ua_step_all(mode, dt, x, alpha_old, alpha_new, U_old, U_new, chord, af_idx, re, p_alpha,
                p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua, wk):
    """ua_step over all nodes: x (nb, nn, UA_NX); alpha/U/chord/re (nb, nn); af_idx (nb, nn);
    wk (5, 4) scratch."""
    nb, nn = alpha_old.shape
    for b in range(nb):
        for i in range(nn):
            ua_step(mode, dt, x[b, i], alpha_old[b, i], alpha_new[b, i], U_old[b, i],
                    U_new[b, i], chord[b, i], af_idx[b, i], re[b, i], p_alpha, p_cl, p_cd,
                    p_cm, p_sep, tab_off, af_off, logre, p_ua, wk)


@numba.njit(cache=True, _nrt=False)
def ua_init_all(mode, x, alpha, U, chord, af_idx, re, p_alpha, p_cl, p_cd, p_cm, p_sep,
                tab_off, af_off, logre, p_ua):
    """Steady UA states for all nodes (x (nb, nn, UA_NX) filled in place; HGM/Oye use [:4]).
    Allocates nothing (``_nrt=False``: no reference counting to compile)."""
    nb, nn = alpha.shape
    for b in range(nb):
        for i in range(nn):
            if mode == UA_BL:
                bl_init(x[b, i], alpha[b, i], U[b, i], af_idx[b, i], re[b, i], p_alpha, p_cl, p_cd, p_cm,
                        p_sep, tab_off, af_off, logre, p_ua)
                continue
            _ua_init_into(mode, x[b, i], alpha[b, i], af_idx[b, i], re[b, i], p_alpha, p_sep, tab_off,
                          af_off, logre, p_ua)
