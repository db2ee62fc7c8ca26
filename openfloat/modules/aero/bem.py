"""Blade-element momentum theory: one numba kernel over all blades and nodes.

Formulation (Ning 2014, "A simple solution method for the blade element momentum equations
with guaranteed convergence", Wind Energy 17:1327): a single residual in the inflow angle phi

    R(phi) = sin(phi)/(1 - a) - Vx cos(phi) / (Vy (1 + a'))     (momentum / empirical region)
    R(phi) = sin(phi)(1 - k) - Vx cos(phi) (1 - k') / Vy         (propeller-brake region)

with k = sigma' cn / (4 F sin^2 phi), k' = sigma' ct / (4 F sin phi cos phi),
sigma' = B c / (2 pi r), cn = cl cos phi + cd sin phi, ct = cl sin phi - cd cos phi (drag
terms switchable), a = k/(1+k) for k <= 2/3 and Buhl's empirical relation above
(continuous in value and slope at a = 0.4, CT = 0.96 F), a' = k'/(1 - k'). The root is
bracketed in (0, pi/2], else [-pi/4, 0), else (pi/2, pi) and found by Brent's method, so the
solve always converges when a root exists. With a starting guess (last step's phi) a
safeguarded Newton/secant iteration is tried first and the bracketing is the fallback. Prandtl tip and hub losses
F = (2/pi) acos(exp(-B (R - r)/(2 r |sin phi|))) (and the hub analogue). Where the Prandtl
factor is 0 (node exactly at the tip or hub, with that loss on) the inductions are fixed at
a = 1, a' = 0 as AeroDyn's FixedInductions (BEMTUncoupled.f90, BEMTU_InductionWithResidual):
phi = 0, W = Vy and the section keeps the load of its polar at alpha = -theta
(docs/theory/aero_above_rated_thrust.md).

Skewed wake (yaw and shaft tilt): Pitt-Peters / Glauert redistribution applied after the
solve as in AeroDyn (Skew_Mod = 1):
a_skew = a (1 + 15 pi/32 (r/R) tan(chi/2) cos(psi_s)), chi = (0.6 a + 1) chi0, chi0 the angle
between the rotor-averaged relative inflow and the shaft axis, psi_s the azimuth of the node's
in-plane radial direction measured from the direction of the in-plane inflow (the downwind
side of the skewed wake carries more induction).

Dynamic inflow (AeroDyn DBEMT, opts[OPT_DBEMT]): the quasi-steady a, a' of the solve are
replaced by the DBEMT filter's induced velocity (dbemt.py; states advanced by the caller), then
the skew correction and the loads use them, as AeroDyn's BEMT_CalcOutput_Inductions.

Velocities: V_rel = V_wind - V_struct at each node (V_struct is the full structural velocity,
rotation included, so platform and blade motion enter the loads and aerodynamic damping
emerges); Vx = V_rel . e_n (out of the rotor plane, downwind), Vy = -V_rel . e_t (e_t points
in the direction of rotation).

Loads per unit length: fn = q c (cl cos phi + cd sin phi) along e_n, ft = q c (cl sin phi -
cd cos phi) along e_t, m = q c^2 cm (nose-up positive) about +e_r, q = rho W^2/2,
W^2 = (Vx (1-a))^2 + (Vy (1+a'))^2. Node loads = per-length loads x dr (trapezoid weights).

Speed: the kernels allocate nothing and are compiled without numba's runtime (``_nrt=False``):
with it, every inlined helper taking arrays (polar lookup, residual) increfs and decrefs each
array per call, which was more than half of bem_rotor's time. An allocation added to them
fails at compile time.

Compile time: every polar lookup inlined (numba IR, ``inline="always"``) into a kernel adds about
1.5 s to its first compile; all UA models (UA_NONE included) share two lookup sites in ua_coefs (the
cl, cd, cm columns, static or of the B-L steady state, and f_st, cl_fs) and the rarely taken ones are
calls (airfoil.polar_eval_call).

Cache note: numba keys a cached kernel on its own file's time stamp, and the helpers it calls
(airfoil, unsteady, beddoes_leishman, dbemt) are compiled into it; after a change of one of
those, edit this file too or the cached bem_rotor keeps the former helper.

Public API
----------
- :func:`bem_rotor(...)` the kernel (see its docstring for the argument layout)
- :func:`prandtl_factor(B, r, rtip, rhub, phi, tip, hub)`
- :func:`buhl_induction(k, F) -> a` and :func:`induction_from_k(k, F)`
- :func:`bem_node(...)` single-node solve (phi, a, ap, F)
- option indices ``OPT_*`` and output column indices ``N_*``, ``R_*``
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .airfoil import polar_eval
from .dbemt import filtered_induction
from .unsteady import UA_NONE, ua_coefs

# option vector indices (int64 array)
(OPT_TIPLOSS, OPT_HUBLOSS, OPT_TANIND, OPT_AIDRAG, OPT_TIDRAG, OPT_SKEW, OPT_UA, OPT_INDUCTION,
 OPT_USECM, OPT_DBEMT) = range(10)
N_OPT = 10
# per-node output columns
# (N_PHI0: phi of the residual's root, before the skew correction; the warm start's guess;
#  N_AQS, N_APQS: the quasi-steady inductions of that root, before DBEMT and skew, 0 where F = 0)
(N_PHI, N_ALPHA, N_A, N_AP, N_W, N_RE, N_CL, N_CD, N_CM, N_FN, N_FT, N_M, N_F, N_VX,
 N_VY, N_PHI0, N_AQS, N_APQS) = range(18)
N_NODE_OUT = 18
# rotor output entries
R_FX, R_FY, R_FZ, R_MX, R_MY, R_MZ, R_THRUST, R_TORQUE, R_POWER = range(9)
N_ROTOR_OUT = 9
PITT_PETERS = 15.0 * math.pi / 32.0

_EPS_PHI = 1e-6
_TOL = 1e-9
_SECANT_MAX_EVAL = 8
_SECANT_MAX_STEP = 0.05  # rad


def default_options(*, tip_loss=True, hub_loss=True, tan_ind=True, ai_drag=True, ti_drag=True,
                    skew=True, ua_mode=UA_NONE, induction=True, use_cm=True, dbemt=False) -> np.ndarray:
    """Option vector for :func:`bem_rotor` (AeroDyn TipLoss, HubLoss, TanInd, AIDrag, TIDrag,
    Skew_Mod, UA_Mod, Wake_Mod>0, UseBlCm, DBEMT_Mod>0: filtered inductions from dbemt_vind)."""
    o = np.zeros(N_OPT, np.int64)
    o[OPT_TIPLOSS] = tip_loss
    o[OPT_HUBLOSS] = hub_loss
    o[OPT_TANIND] = tan_ind
    o[OPT_AIDRAG] = ai_drag
    o[OPT_TIDRAG] = ti_drag
    o[OPT_SKEW] = skew
    o[OPT_UA] = ua_mode
    o[OPT_INDUCTION] = induction
    o[OPT_USECM] = use_cm
    o[OPT_DBEMT] = dbemt
    return o


@numba.njit(cache=True, inline="always")
def prandtl_factor(B, r, rtip, rhub, phi, tip, hub):
    """Prandtl tip x hub loss factor F in [0, 1]."""
    s = abs(math.sin(phi))
    F = 1.0
    if s < 1e-12:
        return F  # phi = 0: no loss model defined; AeroDyn/CCBlade limit
    # (2/pi) acos(exp(-f)) = 1 - O(exp(-f)): skip the transcendental calls when f > 36
    if tip:
        f = 0.5 * B * (rtip - r) / (r * s)
        if f < 36.0:
            e = math.exp(-f) if f > 0.0 else 1.0
            F *= 2.0 / math.pi * math.acos(min(e, 1.0))
    if hub:
        f = 0.5 * B * (r - rhub) / (rhub * s)
        if f < 36.0:
            e = math.exp(-f) if f > 0.0 else 1.0
            F *= 2.0 / math.pi * math.acos(min(e, 1.0))
    return F


@numba.njit(cache=True, inline="always")
def buhl_induction(k, F):
    """Axial induction from Buhl's high-induction relation, written in k (Ning 2014 eq. 16)."""
    g1 = 2.0 * F * k - (10.0 / 9.0 - F)
    g2 = 2.0 * F * k - F * (4.0 / 3.0 - F)
    g3 = 2.0 * F * k - (25.0 / 9.0 - 2.0 * F)
    g2 = max(g2, 0.0)
    if abs(g3) < 1e-6:
        return 1.0 - 1.0 / (2.0 * math.sqrt(g2))
    return (g1 - math.sqrt(g2)) / g3


@numba.njit(cache=True, inline="always")
def induction_from_k(k, F):
    """a(k): momentum theory a = k/(1+k) up to k = 2/3 (a = 0.4), Buhl beyond."""
    if k <= 2.0 / 3.0:
        return k / (1.0 + k)
    return buhl_induction(k, F)


@numba.njit(cache=True, _nrt=False)
def _residual(phi, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind, aidrag,
              tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre):
    """Ning's residual and the inductions at phi. Returns (R, a, ap, F)."""
    sphi = math.sin(phi)
    cphi = math.cos(phi)
    cl, cd, _ = polar_eval(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, phi - theta,
                           re)
    cn = cl * cphi + (cd * sphi if aidrag else 0.0)
    ct = cl * sphi - (cd * cphi if tidrag else 0.0)
    F = prandtl_factor(B, r, rtip, rhub, phi, tip, hub)
    F = max(F, 1e-12)
    sigma = B * chord / (2.0 * math.pi * r)
    k = sigma * cn / (4.0 * F * sphi * sphi)
    kp = sigma * ct / (4.0 * F * sphi * cphi) if tanind else 0.0
    if phi > 0.0:
        a = induction_from_k(k, F)
        ap = kp / (1.0 - kp)
        R = sphi / (1.0 - a) - Vx * cphi / (Vy * (1.0 + ap))
    else:
        a = k / (k - 1.0) if abs(k - 1.0) > 1e-12 else 0.0
        ap = kp / (1.0 - kp)
        R = sphi * (1.0 - k) - Vx * cphi * (1.0 - kp) / Vy
    return R, a, ap, F


@numba.njit(cache=True, _nrt=False)
def _brent(lo, hi, flo, fhi, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind,
           aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre):
    """Brent's root finder on the residual in [lo, hi] (flo*fhi <= 0)."""
    a = lo
    b = hi
    fa = flo
    fb = fhi
    c = a
    fc = fa
    d = b - a
    e = d
    for _ in range(100):
        if fb * fc > 0.0:
            c = a
            fc = fa
            d = b - a
            e = d
        if abs(fc) < abs(fb):
            a = b
            b = c
            c = a
            fa = fb
            fb = fc
            fc = fa
        tol = 2.0 * 2.2e-16 * abs(b) + 0.5 * _TOL
        m = 0.5 * (c - b)
        if abs(m) <= tol or fb == 0.0:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                p = 2.0 * m * s
                q = 1.0 - s
            else:
                q = fa / fc
                rr = fb / fc
                p = s * (2.0 * m * q * (q - rr) - (b - a) * (rr - 1.0))
                q = (q - 1.0) * (rr - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            else:
                p = -p
            if 2.0 * p < min(3.0 * m * q - abs(tol * q), abs(e * q)):
                e = d
                d = p / q
            else:
                d = m
                e = m
        else:
            d = m
            e = m
        a = b
        fa = fb
        if abs(d) > tol:
            b += d
        else:
            b += tol if m > 0 else -tol
        fb = _residual(b, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind,
                       aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre)[0]
    return b


@numba.njit(cache=True, inline="always")
def _secant_from_guess(phi0, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind, aidrag,
                       tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre):
    """Warm start: a Newton step with the slope of R at frozen inductions,
    dR/dphi ~ cos(phi)/(1 - a) + Vx sin(phi)/(Vy (1 + a')), then secant steps, all inside the
    momentum region (0, pi/2). Converged when the next step is below the Brent tolerance; the
    returned phi is the last evaluated one (so a, a', F belong to it). Gives up (ok = 0: the
    caller brackets) on a step larger than _SECANT_MAX_STEP, a step leaving the region, a
    vanishing or non-finite slope, or after _SECANT_MAX_EVAL residual evaluations."""
    R0, a0, ap0, F0 = _residual(phi0, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind,
                                aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre)
    slope = math.cos(phi0) / (1.0 - a0) + Vx * math.sin(phi0) / (Vy * (1.0 + ap0))
    for _ in range(_SECANT_MAX_EVAL):
        if not (abs(slope) > 1e-12 and slope == slope and abs(slope) < 1e12):
            break
        step = -R0 / slope
        if not (abs(step) <= _SECANT_MAX_STEP):
            break
        if abs(step) <= 0.5 * _TOL:
            return phi0, a0, ap0, F0, 1
        phi1 = phi0 + step
        if not (_EPS_PHI < phi1 < 0.5 * math.pi):
            break
        R1, a1, ap1, F1 = _residual(phi1, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind,
                                    aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre)
        slope = (R1 - R0) / (phi1 - phi0)
        phi0, R0, a0, ap0, F0 = phi1, R1, a1, ap1, F1
    return phi0, a0, ap0, F0, 0


@numba.njit(cache=True, _nrt=False)
def bem_node(Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind, aidrag, tidrag,
             p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, phi_guess=np.nan):
    """Solve one blade element (:func:`_solve_node`, callable from Python)."""
    return _solve_node(Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind, aidrag, tidrag,
                       p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, phi_guess)


@numba.njit(cache=True, inline="always")
def _solve_node(Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind, aidrag, tidrag,
                p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, phi_guess):
    """Solve one blade element (inlined into :func:`bem_rotor`: no per-node array refcounting). Returns (phi, a, ap, F, ok); ok = 0 when no induction was
    solved (Vx or Vy ~ 0, reversed flow, or Prandtl factor 0) and phi = atan2(Vx, Vy).

    phi_guess (e.g. the previous time step's phi), if inside the momentum region, starts a
    safeguarded Newton/secant solve (:func:`_secant_from_guess`: typically 3-4 residual
    evaluations instead of 10-15 for the bracketed Brent solve); the full bracketed search
    follows whenever that does not converge, so a root is always found when one exists. Where
    the residual has a single root in the region the result does not depend on the guess (up
    to the tolerance); with several roots the warm start follows the one tracked in time.
    """
    if abs(Vx) < 1e-6 or Vy < 1e-6 or Vx < 0.0:
        return math.atan2(Vx, Vy), 0.0, 0.0, 1.0, 0
    if (tip and r >= rtip) or (hub and r <= rhub):
        return math.atan2(Vx, Vy), 0.0, 0.0, 0.0, 0
    if phi_guess == phi_guess and 0.03 < phi_guess < 0.5 * math.pi - 0.03:
        phi, a, ap, F, ok = _secant_from_guess(phi_guess, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip,
                                               hub, tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off,
                                               af_off, logre)
        if ok == 1:
            return phi, a, ap, F, 1
    args_lo = _EPS_PHI
    hi = 0.5 * math.pi
    f_lo = _residual(args_lo, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind,
                     aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre)[0]
    f_hi = _residual(hi, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub, tanind,
                     aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre)[0]
    lo = args_lo
    if f_lo * f_hi > 0.0:
        lo2 = -0.25 * math.pi
        hi2 = -_EPS_PHI
        g_lo = _residual(lo2, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub,
                         tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off,
                         logre)[0]
        g_hi = _residual(hi2, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub,
                         tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off,
                         logre)[0]
        if g_lo * g_hi <= 0.0:
            lo, hi, f_lo, f_hi = lo2, hi2, g_lo, g_hi
        else:
            lo2 = 0.5 * math.pi
            hi2 = math.pi - _EPS_PHI
            g_lo = _residual(lo2, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub,
                             tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off,
                             logre)[0]
            g_hi = _residual(hi2, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub,
                             tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off,
                             af_off, logre)[0]
            if g_lo * g_hi > 0.0:
                return math.atan2(Vx, Vy), 0.0, 0.0, 1.0, 0
            lo, hi, f_lo, f_hi = lo2, hi2, g_lo, g_hi
    phi = _brent(lo, hi, f_lo, f_hi, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub,
                 tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre)
    _, a, ap, F = _residual(phi, Vx, Vy, r, chord, theta, B, rtip, rhub, re, iaf, tip, hub,
                            tanind, aidrag, tidrag, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off,
                            logre)
    return phi, a, ap, F, 1


@numba.njit(cache=True, _nrt=False)
def bem_rotor(pos, frames, theta, chord, r_loc, dr, af_idx, v_wind, v_struct, hub_pos,
              shaft_axis, omega, v_disk, n_blades, rtip, rhub, rho, kin_visc, opts, skew_factor,
              p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua,
              ua_x, alpha_prev, dt_ua, phi_guess, dbemt_vind, out_node, out_force, out_rotor):
    """BEM over all blades b and nodes i; fills out_node, out_force, out_rotor.

    Inputs (nb blades, nn nodes; inertial frame, SI):
      pos (nb,nn,3) node positions; frames (nb,nn,3,3): frames[b,i,0] = e_n (normal to the
      coned rotor plane, downwind), [1] = e_t (direction of rotation), [2] = e_r (spanwise);
      theta (nb,nn) local twist + pitch [rad] (alpha = phi - theta); chord, r_loc (radius
      used in solidity and tip/hub loss), dr (integration weight) [m]; af_idx (nb,nn) int;
      v_wind, v_struct (nb,nn,3) [m/s]; hub_pos (3), shaft_axis (3) unit, downwind; omega
      rotor speed [rad/s] (power = torque * omega); v_disk (3) rotor-averaged relative inflow
      for the skew angle; n_blades (B), rtip, rhub [m]; rho [kg/m^3], kin_visc [m^2/s];
      opts (N_OPT,) int64 (see default_options); skew_factor (15 pi/32 for Pitt-Peters);
      p_* the PackedPolars arrays; ua_x (nb,nn,4) UA states (read only); alpha_prev (nb,nn)
      alpha of the previous step and dt_ua > 0 for the alpha-rate term (dt_ua <= 0: none);
      phi_guess (nb,nn) starting guesses for phi (e.g. last step's out_node[..., N_PHI0]; NaN
      for a cold start; the solution does not depend on it beyond the solver tolerance);
      dbemt_vind (nb,nn,2) DBEMT filtered induced velocity (axial -a Vx, tangential a' Vy; read
      only, used when opts[OPT_DBEMT]): replaces the quasi-steady a, a' before the skew
      correction and the loads (AeroDyn order); NaN at a node = not initialised (quasi-steady).
    Outputs:
      out_node (nb,nn,N_NODE_OUT) columns N_*; out_force (nb,nn,6) force and moment per unit
      length [N/m, N m/m] (inertial); out_rotor (N_ROTOR_OUT,) total force, moment about
      hub_pos, thrust (along shaft_axis), torque (about shaft_axis), power [N, N m, W].
    """
    nb = pos.shape[0]
    nn = pos.shape[1]
    B = float(n_blades)
    tip = opts[OPT_TIPLOSS] != 0
    hub = opts[OPT_HUBLOSS] != 0
    tanind = opts[OPT_TANIND] != 0
    aidrag = opts[OPT_AIDRAG] != 0
    tidrag = opts[OPT_TIDRAG] != 0
    skew = opts[OPT_SKEW] != 0
    ua_mode = opts[OPT_UA]
    induction = opts[OPT_INDUCTION] != 0
    use_cm = opts[OPT_USECM] != 0
    dbemt = opts[OPT_DBEMT] != 0
    # skew geometry from the rotor-averaged inflow
    vn = v_disk[0] * shaft_axis[0] + v_disk[1] * shaft_axis[1] + v_disk[2] * shaft_axis[2]
    vip0 = v_disk[0] - vn * shaft_axis[0]
    vip1 = v_disk[1] - vn * shaft_axis[1]
    vip2 = v_disk[2] - vn * shaft_axis[2]
    vip = math.sqrt(vip0 * vip0 + vip1 * vip1 + vip2 * vip2)
    chi0 = math.atan2(vip, vn)
    if vip > 1e-9:
        vip0 /= vip
        vip1 /= vip
        vip2 /= vip
    for j in range(N_ROTOR_OUT):
        out_rotor[j] = 0.0
    for b in range(nb):
        for i in range(nn):
            # scalars only (an array view per node costs its reference counting)
            en0 = frames[b, i, 0, 0]
            en1 = frames[b, i, 0, 1]
            en2 = frames[b, i, 0, 2]
            et0 = frames[b, i, 1, 0]
            et1 = frames[b, i, 1, 1]
            et2 = frames[b, i, 1, 2]
            er0 = frames[b, i, 2, 0]
            er1 = frames[b, i, 2, 1]
            er2 = frames[b, i, 2, 2]
            w0 = v_wind[b, i, 0] - v_struct[b, i, 0]
            w1 = v_wind[b, i, 1] - v_struct[b, i, 1]
            w2 = v_wind[b, i, 2] - v_struct[b, i, 2]
            Vx = w0 * en0 + w1 * en1 + w2 * en2
            Vy = -(w0 * et0 + w1 * et1 + w2 * et2)
            r = r_loc[b, i]
            c = chord[b, i]
            th = theta[b, i]
            iaf = af_idx[b, i]
            W0 = math.sqrt(Vx * Vx + Vy * Vy)
            re0 = W0 * c / kin_visc
            if induction:
                phi, a, ap, F, ok = _solve_node(Vx, Vy, r, c, th, B, rtip, rhub, re0, iaf, tip,
                                                hub, tanind, aidrag, tidrag, p_alpha, p_cl, p_cd,
                                                p_cm, tab_off, af_off, logre, phi_guess[b, i])
            else:
                phi, a, ap, F, ok = math.atan2(Vx, Vy), 0.0, 0.0, 1.0, 0
            phi_root = phi
            if F <= 0.0:
                # tip / hub node whose loss factor is 0: AeroDyn's FixedInductions
                # (BEMTU_InductionWithResidual: axInduction = 1, tanInduction = 0), so the
                # section sees the in-plane inflow only (phi = atan2(0, Vy)) and keeps its load
                a = 1.0
                ap = 0.0
                phi = math.atan2(0.0, Vy)
            out_node[b, i, N_AQS] = a
            out_node[b, i, N_APQS] = ap
            if dbemt and induction and F > 0.0 and dbemt_vind[b, i, 0] == dbemt_vind[b, i, 0]:
                a, ap = filtered_induction(dbemt_vind[b, i, 0], dbemt_vind[b, i, 1], Vx, Vy)
                phi = math.atan2(Vx * (1.0 - a), Vy * (1.0 + ap))
            if ok == 1 and skew and chi0 > 1e-6 and a > 0.0:
                # Pitt-Peters redistribution: azimuth of e_r (in-plane part) from the inflow
                ern = er0 * shaft_axis[0] + er1 * shaft_axis[1] + er2 * shaft_axis[2]
                p0 = er0 - ern * shaft_axis[0]
                p1 = er1 - ern * shaft_axis[1]
                p2 = er2 - ern * shaft_axis[2]
                pn = math.sqrt(p0 * p0 + p1 * p1 + p2 * p2)
                if pn > 1e-12 and vip > 1e-9:
                    cpsi = (p0 * vip0 + p1 * vip1 + p2 * vip2) / pn
                    chi = (0.6 * a + 1.0) * chi0
                    if chi < 0.5 * math.pi:
                        a = a * (1.0 + skew_factor * (r / rtip) * math.tan(0.5 * chi) * cpsi)
                        phi = math.atan2(Vx * (1.0 - a), Vy * (1.0 + ap))
            ux = Vx * (1.0 - a)
            uy = Vy * (1.0 + ap)
            W = math.sqrt(ux * ux + uy * uy)
            alpha = phi - th
            re = W * c / kin_visc
            adot = 0.0
            if ua_mode != UA_NONE and dt_ua > 0.0:
                adot = (alpha - alpha_prev[b, i]) / dt_ua
            # UA_NONE too (ua_coefs' static polar at alpha: one inlined polar lookup for all modes)
            cl, cd, cm = ua_coefs(ua_mode, ua_x[b, i], alpha, adot, W, c, iaf, re, p_alpha,
                                  p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua)
            q = 0.5 * rho * W * W
            sp = math.sin(phi)
            cp = math.cos(phi)
            fn = q * c * (cl * cp + cd * sp)
            ft = q * c * (cl * sp - cd * cp)
            mm = q * c * c * cm if use_cm else 0.0
            out_node[b, i, N_PHI] = phi
            out_node[b, i, N_ALPHA] = alpha
            out_node[b, i, N_A] = a
            out_node[b, i, N_AP] = ap
            out_node[b, i, N_W] = W
            out_node[b, i, N_RE] = re
            out_node[b, i, N_CL] = cl
            out_node[b, i, N_CD] = cd
            out_node[b, i, N_CM] = cm
            out_node[b, i, N_FN] = fn
            out_node[b, i, N_FT] = ft
            out_node[b, i, N_M] = mm
            out_node[b, i, N_F] = F
            out_node[b, i, N_VX] = Vx
            out_node[b, i, N_VY] = Vy
            out_node[b, i, N_PHI0] = phi_root
            fx = fn * en0 + ft * et0
            fy = fn * en1 + ft * et1
            fz = fn * en2 + ft * et2
            # nose-up positive about +e_r: (e_n, -e_t, e_r) is AeroDyn's right-handed local
            # frame (x normal, y to the trailing edge, z spanwise), moment(3) = cm q c^2
            mx = mm * er0
            my = mm * er1
            mz = mm * er2
            out_force[b, i, 0] = fx
            out_force[b, i, 1] = fy
            out_force[b, i, 2] = fz
            out_force[b, i, 3] = mx
            out_force[b, i, 4] = my
            out_force[b, i, 5] = mz
            d = dr[b, i]
            rx = pos[b, i, 0] - hub_pos[0]
            ry = pos[b, i, 1] - hub_pos[1]
            rz = pos[b, i, 2] - hub_pos[2]
            Mx = (ry * fz - rz * fy + mx) * d
            My = (rz * fx - rx * fz + my) * d
            Mz = (rx * fy - ry * fx + mz) * d
            out_rotor[R_FX] += fx * d
            out_rotor[R_FY] += fy * d
            out_rotor[R_FZ] += fz * d
            out_rotor[R_MX] += Mx
            out_rotor[R_MY] += My
            out_rotor[R_MZ] += Mz
    out_rotor[R_THRUST] = (out_rotor[R_FX] * shaft_axis[0] + out_rotor[R_FY] * shaft_axis[1]
                           + out_rotor[R_FZ] * shaft_axis[2])
    out_rotor[R_TORQUE] = (out_rotor[R_MX] * shaft_axis[0] + out_rotor[R_MY] * shaft_axis[1]
                           + out_rotor[R_MZ] * shaft_axis[2])
    out_rotor[R_POWER] = out_rotor[R_TORQUE] * omega
