"""Beddoes-Leishman dynamic stall, AeroDyn's UA_Mod = 3 (Minnema/Pierce variant, FLookup = True).

Discrete-time indicial model of Leishman & Beddoes (1989) as modified by Minnema (1998) and
Pierce (1996), in the form of Damiani & Hayman (2019), "The Unsteady Aerodynamics Module for
FAST 8", NREL/TP-5000-66347 (equation numbers below); conventions as OpenFAST's UnsteadyAero.

One step of size dt from the values at the previous step ("_m1") to the input (alpha, U, Re):

* Mach: M = U / a_s, beta^2 = 1 - M^2, C_nalpha_circ = C_nalpha / beta.      ds = 2 U dt / c  (1.5b)
* low-pass filter, cut-off f = max(1, U) filtCutOff / (pi c) [Hz], LP = exp(-2 pi dt f):
  alpha_f = LP alpha_f,m1 + (1 - LP) alpha, K_alpha = (alpha_f - alpha_f,m1)/dt, q = K_alpha c/U,
  q_f = LP q_f,m1 + (1 - LP) q, K_alpha,f = q_f U/c, K_q = (q - q_m1)/dt,
  K_q,f = LP K_q,f,m1 + (1 - LP) K_q                                                  (1.7, 1.8)
* deficiency functions Y = Y_m1 exp(-D/T) + (x - x_m1) exp(-D/(2T))  ("ExpEqn")
* impulsive (non-circulatory) terms, T_I = c/a_s,
  k_alpha = 1/((1 - M) + C_nalpha/2 M^2 beta (A1 b1 + A2 b2)), k_q likewise with C_nalpha (1.11),
  T_alpha = 0.75 k_alpha T_I, T_q = 0.75 k_q T_I                                          (1.10)
  K'_alpha = ExpEqn(dt, T_alpha; K_alpha,f), Cn_alpha^nc = 4 T_alpha (K_alpha,f - K'_alpha)/M  (1.18)
  K'_q = ExpEqn(dt, T_q; K_q,f), Cn_q^nc = -T_q (K_q,f - K'_q)/M                         (1.19)
* circulatory lag (Wagner's function, Jones' two terms A1, A2, b1, b2):
  X_k = X_k,m1 exp(-b_k beta^2 ds) + A_k (alpha_f - alpha_f,m1) exp(-b_k beta^2 ds/2)    (1.15)
  alpha_e = alpha_f - alpha0 - X1 - X2 (1.14), Cn_circ = C_nalpha_circ alpha_e (1.13),
  Cn_pot = Cn_circ + Cn_alpha^nc + Cn_q^nc                                               (1.20)
* leading-edge pressure lag: D_p = ExpEqn(ds, T_p; Cn_pot), Cn' = Cn_pot - D_p         (1.35)
  alpha_f' = Cn'/C_nalpha_circ + alpha0                                                   (1.34)
* trailing-edge separation: f' from the static polar at alpha_f' by the Kirchhoff inversion
  f = (2 sqrt(Cn_st/(C_nalpha_circ (alpha - alpha0))) - 1)^2 clipped at 1, Cn_st = Cl cos +
  (Cd - Cd0) sin (1.32, FLookup); D_f = ExpEqn(ds, T_f; f'), f'' = f' - D_f, T_f = T_f0/sigma1 (1.36,
  1.37); chordwise f'_c = min(1.44, (Cc_st/(C_nalpha_circ (alpha - alpha0) tan alpha) + 0.2)^2)
  lagged with T_f0 to f''_c
* Cn_FS = Cn_alpha^nc + Cn_q^nc + Cn_circ ((1 + sqrt f'')/2)^2                            (1.38)
  Cc_FS = Cc_pot (sqrt f''_c - 0.2), Cc_pot = Cn_circ tan(alpha_e + alpha0)           (1.21, 1.40)
* vortex lift: C_V = Cn_circ (1 - ((1 + sqrt f'')/2)^2) (1.49), T_V = T_V0/sigma3 (1.48),
  Cn_v = ExpEqn(ds, T_V; C_V) (1.47), or pure decay Cn_v,m1 exp(-ds/T_V) once the vortex is past
  the trailing edge (tau_V > T_VL) while alpha moves away from alpha0 (1.52); Cn_v >= 0
* outputs: Cn = Cn_FS + Cn_v (only while tau_V > 0; 1.53), Cc = Cc_FS + Cn_v alpha_e (1 - tau_V/T_VL)
  (1.55), Cl = Cn cos alpha + Cc sin alpha, Cd = Cn sin alpha - Cc cos alpha + Cd0 (1.2);
  Cm = Cm_st(alpha_f' - D_alphaf) + Cm_q^circ + Cm_alpha^nc + Cm_q^nc + Cm_v with
  D_alphaf = ExpEqn(ds, 0.1 T_f; alpha_f') (1.43), Cm_alpha^nc = -Cn_alpha^nc/4 (1.27),
  Cm_q^circ = -C_nalpha (q_f - K'''_q) c/(16 beta U) with K'''_q = ExpEqn(b5 beta^2 ds, 1; A5 q_f)
  (1.25, 1.26), Cm_q^nc = -Cn_q^nc/4 - k_alpha^2 T_I (K_q,f - K''_q)/(3M) with
  K''_q = ExpEqn(dt, k_mq^2 T_I; K_q,f), k_mq = 7/(15(1 - M) + 1.5 C_nalpha A5 b5 beta M^2)
  (1.29, 1.31), Cm_v = -x_cp_bar (1 - cos(pi tau_V/T_VL)) Cn_v (1.57)
* leading-edge separation LESF = Cn' > Cn1 or Cn' < Cn2; TESF = f'' < f''_m1; vortex over the
  chord VRTX = 0 < tau_V <= T_VL; tau_V += ds while LESF or tau_V > 0 (1.51), reset to 0 once
  tau_V >= T_VL + T_sh with TESF, T_sh = 2 (1 - f'')/St_sh (1.54); sigma1 and sigma3 (the T_f and
  T_V modifiers) from TESF / LESF / VRTX and the sign of K_alpha,f (alpha - alpha0) as AeroDyn.

Normal force of fully separated flow: the Kirchhoff form of eq. 1.38 (as Damiani & Hayman and
bl_steady_state.py); recent OpenFAST versions replace it by a blend with the polar's fully
separated Cn (Cn_circ f'' + Cn_fs (1 - f'')), which differs only where Cn_st < C_nalpha alpha_e / 4.

Steady limit (constant alpha, U): all deficiency functions and Cn_v decay to 0 and alpha_f' =
alpha, so Cn = C_nalpha_circ alpha_e ((1 + sqrt f)/2)^2 and Cc = Cc_pot (sqrt f_c - 0.2): the
steady state of bl_steady_state.py with C_nalpha replaced by C_nalpha / beta (Mach correction;
bl_steady_state has none). UA is off (static polar) for |alpha - alpha0| beyond UACutout, with
the cosine blend over the 5 deg below it (on the outputs; the states keep running), and below
U_MIN, where the states are reset to their steady values.

State vector per node (``x``, length UA_NX; indices K_*): values at the last committed step, the
outputs (cl, cd, cm) at that step, the time the states belong to (K_TIME, set by the caller),
a ready flag and the evaluation step K_STEP written by the caller into a copy for ``bl_coefs``.

Speed: the kernels allocate nothing and are compiled without numba's runtime (``_nrt=False``, as
bem.py): with it each call of a helper taking the polar arrays increfs and decrefs them, which was
about 60 % of a B-L update over all nodes (unsteady.ua_step_all). An allocation fails at compile time.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .airfoil import UA_INDEX, polar_eval, polar_eval_call

# ---- state layout ----------------------------------------------------------------------------
K_ALPHA = 0          # raw alpha of the last step
K_ALPHA_F = 1        # filtered alpha
K_Q = 2
K_QF = 3
K_KAF = 4            # K_alpha,f
K_KQF = 5            # K_q,f
K_X1 = 6
K_X2 = 7
K_KPA = 8            # K'_alpha
K_KPQ = 9            # K'_q
K_K3Q = 10           # K'''_q
K_KPPQ = 11          # K''_q
K_DP = 12
K_CNPOT = 13
K_CNP = 14           # Cn'
K_FPP = 15           # f''
K_DF = 16
K_FP = 17            # f'
K_FPC = 18           # f'_c
K_DFC = 19
K_FPPC = 20          # f''_c
K_DAF = 21           # D_alphaf
K_AF = 22            # alpha_f'
K_CNV = 23
K_CV = 24
K_TAUV = 25
K_SIG1 = 26
K_SIG3 = 27
K_CL = 28            # outputs at the state's time
K_CD = 29
K_CM = 30
K_TIME = 31          # time of the state (set by the caller)
K_READY = 32         # 1 once initialised
K_STEP = 33          # evaluation step for bl_coefs (written by the caller into a copy)
UA_NX = 36

U_MIN = 1.0
FC_OFFSET = 0.2
_FC_LIMIT = (1.0 + FC_OFFSET) ** 2
_BLEND = math.radians(5.0)

_IA0 = UA_INDEX["alpha0"]
_ICNA = UA_INDEX["C_nalpha"]
_IA1 = UA_INDEX["A1"]
_IA2 = UA_INDEX["A2"]
_IB1 = UA_INDEX["b1"]
_IB2 = UA_INDEX["b2"]
_IA5 = UA_INDEX["A5"]
_IB5 = UA_INDEX["b5"]
_ITF = UA_INDEX["T_f0"]
_ITP = UA_INDEX["T_p"]
_ITV = UA_INDEX["T_V0"]
_ITVL = UA_INDEX["T_VL"]
_ICN1 = UA_INDEX["Cn1"]
_ICN2 = UA_INDEX["Cn2"]
_ISTSH = UA_INDEX["St_sh"]
_IFILT = UA_INDEX["filtCutOff"]
_IAS = UA_INDEX["a_s"]
_ICD0 = UA_INDEX["Cd0"]
_IXCP = UA_INDEX["x_cp_bar"]
_ICUT = UA_INDEX["UACutout"]

__all__ = ["UA_NX", "K_TIME", "K_READY", "K_STEP", "bl_steady_point", "bl_init", "bl_chain",
           "bl_coefs", "bl_step", "bl_active"]


@numba.njit(cache=True, inline="always")
def _exp_eqn(d, T, y_m1, x, x_m1):
    """Deficiency function Y = Y_m1 exp(-d/T) + (x - x_m1) exp(-d/(2T))."""
    e = math.exp(-d / T)
    return y_m1 * e + (x - x_m1) * math.sqrt(e)


@numba.njit(cache=True, _nrt=False)
def bl_active(iaf, af_off, p_ua):
    """False for airfoils without UA (no lift or C_nalpha = 0: UACutout stored < 0)."""
    t = af_off[iaf]
    return p_ua[t, _ICUT] >= 0.0 and p_ua[t, _ICNA] > 0.0


@numba.njit(cache=True, _nrt=False)
def _static_cn_cc(alpha, cd0, iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre):
    """(cm, Cn_st, Cc_st) of the static polar with Cd0 removed (eq. 1.2 inverted)."""
    cl, cd, cm = polar_eval(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re)
    sa = math.sin(alpha)
    ca = math.cos(alpha)
    return cm, cl * ca + (cd - cd0) * sa, cl * sa - (cd - cd0) * ca


@numba.njit(cache=True, _nrt=False)
def _f_lookup(alpha, cn_st, a0, cna):
    """Separation point from Cn_st = C_nalpha (alpha - alpha0) ((1 + sqrt f)/2)^2, clipped at 1."""
    lin = cna * (alpha - a0)
    root = 1.0 if abs(lin) <= 1e-12 else max(cn_st / lin, 0.0)
    f = (2.0 * math.sqrt(root) - 1.0) ** 2
    return min(f, 1.0)


@numba.njit(cache=True, _nrt=False)
def _fc_lookup(alpha, cc_st, a0, cna):
    """Chordwise separation function with AeroDyn's 0.2 offset, limited to 1.2^2."""
    den = cna * (alpha - a0) * math.tan(alpha)
    if abs(den) <= 1e-12:
        return _FC_LIMIT
    return min(_FC_LIMIT, (cc_st / den + FC_OFFSET) ** 2)


@numba.njit(cache=True, inline="always")
def _cutout_weight(alpha, a0, cut):
    """Weight of the static polar: 0 below UACutout - 5 deg, 1 beyond UACutout (cosine blend)."""
    d = abs(alpha - a0)
    w = min(max((d - (cut - _BLEND)) / _BLEND, 0.0), 1.0)
    if w == 0.0 or w == 1.0:
        return w                  # = 0.5 (1 - cos(pi w)) exactly (cos(0) = 1, cos(pi) = -1 in IEEE)
    return 0.5 * (1.0 - math.cos(math.pi * w))


@numba.njit(cache=True, _nrt=False)
def _blend(cl, cd, cm, alpha, t, iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, p_ua):
    w = _cutout_weight(alpha, p_ua[t, _IA0], p_ua[t, _ICUT])
    if w > 0.0:
        cls, cds, cms = polar_eval_call(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re)
        cl = (1.0 - w) * cl + w * cls
        cd = (1.0 - w) * cd + w * cds
        cm = (1.0 - w) * cm + w * cms
    return cl, cd, cm


@numba.njit(cache=True, _nrt=False)
def _mach(U, a_s):
    M = U / a_s
    if M > 0.99:
        M = 0.99
    return M, math.sqrt(1.0 - M * M)


@numba.njit(cache=True, _nrt=False)
def bl_steady_point(alpha, U, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre,
                    p_ua):
    """(cl, cd, cm) of the model in steady flow at (alpha, U): the fixed point of bl_chain."""
    if not bl_active(iaf, af_off, p_ua) or U < U_MIN:
        return polar_eval_call(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re)
    t = af_off[iaf]
    a0 = p_ua[t, _IA0]
    cd0 = p_ua[t, _ICD0]
    _, beta = _mach(U, p_ua[t, _IAS])
    cna = p_ua[t, _ICNA] / beta
    cm, cn_st, cc_st = _static_cn_cc(alpha, cd0, iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off,
                                     logre)
    f = _f_lookup(alpha, cn_st, a0, cna)
    fc = _fc_lookup(alpha, cc_st, a0, cna)
    circ = cna * (alpha - a0)
    cn = circ * (0.5 * (1.0 + math.sqrt(f))) ** 2
    cc = circ * math.tan(alpha) * (math.sqrt(fc) - FC_OFFSET)
    sa = math.sin(alpha)
    ca = math.cos(alpha)
    cl = cn * ca + cc * sa
    cd = cn * sa - cc * ca + cd0
    return _blend(cl, cd, cm, alpha, t, iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, p_ua)


@numba.njit(cache=True, _nrt=False)
def bl_init(x, alpha, U, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua):
    """Steady states at (alpha, U) in x (UA_NX,): all deficiency functions 0, filters at alpha."""
    for k in range(K_TIME):
        x[k] = 0.0
    t = af_off[iaf]
    a0 = p_ua[t, _IA0]
    _, beta = _mach(max(U, U_MIN), p_ua[t, _IAS])
    cna = p_ua[t, _ICNA] / beta
    _, cn_st, cc_st = _static_cn_cc(alpha, p_ua[t, _ICD0], iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off,
                                    af_off, logre)
    f = _f_lookup(alpha, cn_st, a0, cna) if cna > 0.0 else 1.0
    fc = _fc_lookup(alpha, cc_st, a0, cna)
    circ = cna * (alpha - a0)
    x[K_ALPHA] = alpha
    x[K_ALPHA_F] = alpha
    x[K_CNPOT] = circ
    x[K_CNP] = circ
    x[K_FPP] = f
    x[K_FP] = f
    x[K_FPC] = fc
    x[K_FPPC] = fc
    x[K_AF] = alpha
    x[K_CV] = circ * (1.0 - (0.5 * (1.0 + math.sqrt(f))) ** 2)
    x[K_SIG1] = 1.0
    x[K_SIG3] = 1.0
    cl, cd, cm = bl_steady_point(alpha, U, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off,
                                 logre, p_ua)
    x[K_CL] = cl
    x[K_CD] = cd
    x[K_CM] = cm
    x[K_READY] = 1.0


@numba.njit(cache=True, _nrt=False)
def bl_chain(x, alpha, U, chord, dt, iaf, re, store, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off,
             af_off, logre, p_ua):
    """One B-L step of size dt > 0 from the states x to the input (alpha [rad], U [m/s], re).

    Returns (cl, cd, cm, Cn, Cc, Cn_pot, Cn_nc, Cn_circ, f'', Cn_v, Cn'); with ``store`` the
    new values (and sigma1, sigma3, tau_V, the outputs) are written into x. See module doc.
    """
    t = af_off[iaf]
    a0 = p_ua[t, _IA0]
    cnalpha = p_ua[t, _ICNA]
    A1 = p_ua[t, _IA1]
    A2 = p_ua[t, _IA2]
    b1 = p_ua[t, _IB1]
    b2 = p_ua[t, _IB2]
    A5 = p_ua[t, _IA5]
    b5 = p_ua[t, _IB5]
    a_s = p_ua[t, _IAS]
    cd0 = p_ua[t, _ICD0]
    T_VL = p_ua[t, _ITVL]
    M, beta = _mach(U, a_s)
    b2M = beta * beta
    cna = cnalpha / beta
    c = chord
    ds = 2.0 * U * dt / c
    # low-pass filtered alpha, pitch rate and its derivative (1.7, 1.8)
    fhz = max(1.0, U) * p_ua[t, _IFILT] / (math.pi * c)
    LP = math.exp(-2.0 * math.pi * dt * fhz)
    af_m1 = x[K_ALPHA_F]
    alf = LP * af_m1 + (1.0 - LP) * alpha
    dalpha0 = alf - a0
    Kalpha = (alf - af_m1) / dt
    q = Kalpha * c / U
    q_f = LP * x[K_QF] + (1.0 - LP) * q
    Kaf = q_f * U / c
    Kq = (q - x[K_Q]) / dt
    Kqf = LP * x[K_KQF] + (1.0 - LP) * Kq
    # impulsive terms (1.10, 1.11, 1.17-1.19)
    sAb = A1 * b1 + A2 * b2
    k_alpha = 1.0 / ((1.0 - M) + 0.5 * cnalpha * M * M * beta * sAb)
    k_q = 1.0 / ((1.0 - M) + cnalpha * M * M * beta * sAb)
    T_I = c / a_s
    T_alpha = 0.75 * k_alpha * T_I
    T_q = 0.75 * k_q * T_I
    T_f = p_ua[t, _ITF] / x[K_SIG1]
    T_fc = p_ua[t, _ITF]
    Kpa = _exp_eqn(dt, T_alpha, x[K_KPA], Kaf, x[K_KAF])
    cn_a_nc = 4.0 * T_alpha * (Kaf - Kpa) / M
    Kpq = _exp_eqn(dt, T_q, x[K_KPQ], Kqf, x[K_KQF])
    cn_q_nc = -T_q * (Kqf - Kpq) / M
    cn_nc = cn_a_nc + cn_q_nc
    # circulatory lag (1.13-1.15)
    dalf = alf - af_m1
    e1 = math.exp(-b1 * b2M * ds)
    e2 = math.exp(-b2 * b2M * ds)
    X1 = x[K_X1] * e1 + A1 * dalf * math.sqrt(e1)
    X2 = x[K_X2] * e2 + A2 * dalf * math.sqrt(e2)
    alpha_e = dalpha0 - X1 - X2
    cn_circ = cna * alpha_e
    # pitching-moment helpers (1.25, 1.26, 1.29, 1.31)
    e5 = math.exp(-b5 * b2M * ds)
    K3q = x[K_K3Q] * e5 + A5 * (q_f - x[K_QF]) * math.sqrt(e5)
    cm_q_circ = -cnalpha * (q_f - K3q) * c / (16.0 * beta * U)
    cn_pot = cn_circ + cn_nc
    k_mq = 7.0 / (15.0 * (1.0 - M) + 1.5 * cnalpha * A5 * b5 * beta * M * M)
    Kppq = _exp_eqn(dt, k_mq * k_mq * T_I, x[K_KPPQ], Kqf, x[K_KQF])
    cm_q_nc = -0.25 * cn_q_nc - k_alpha * k_alpha * T_I * (Kqf - Kppq) / (3.0 * M)
    cc_pot = cn_circ * math.tan(alpha_e + a0)
    # leading-edge pressure lag (1.34, 1.35)
    Dp = _exp_eqn(ds, p_ua[t, _ITP], x[K_DP], cn_pot, x[K_CNPOT])
    cn_prime = cn_pot - Dp
    alpha_fp = cn_prime / cna + a0
    # trailing-edge separation from the static polar at alpha_f' (1.32, 1.36, 1.40)
    _, cn_st, cc_st = _static_cn_cc(alpha_fp, cd0, iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off,
                                    af_off, logre)
    fp = _f_lookup(alpha_fp, cn_st, a0, cna)
    Df = _exp_eqn(ds, T_f, x[K_DF], fp, x[K_FP])
    fpp = fp - Df
    fpc = _fc_lookup(alpha_fp, cc_st, a0, cna)
    Dfc = _exp_eqn(ds, T_fc, x[K_DFC], fpc, x[K_FPC])
    fppc = fpc - Dfc
    sq = math.sqrt(min(max(fpp, 0.0), 1.0))
    kir = (0.5 * (1.0 + sq)) ** 2
    cn_fs = cn_nc + cn_circ * kir
    Daf = _exp_eqn(ds, 0.1 * T_f, x[K_DAF], alpha_fp, x[K_AF])
    # vortex lift (1.47-1.52)
    C_V = cn_circ * (1.0 - kir)
    T_V = p_ua[t, _ITV] / x[K_SIG3]
    tau = x[K_TAUV]
    if tau > T_VL and Kaf * dalpha0 > 0.0:
        cn_v = x[K_CNV] * math.exp(-ds / T_V)
    else:
        cn_v = _exp_eqn(ds, T_V, x[K_CNV], C_V, x[K_CV])
    if cn_v < 0.0:
        cn_v = 0.0
    # outputs (1.53, 1.55, 1.2, 1.43-1.44, 1.57)
    cn = cn_fs + cn_v if tau > 0.0 else cn_fs
    cc = cc_pot * (math.sqrt(max(fppc, 0.0)) - FC_OFFSET) + cn_v * alpha_e * (1.0 - tau / T_VL)
    sa = math.sin(alpha)
    ca = math.cos(alpha)
    cl = cn * ca + cc * sa
    cd = cn * sa - cc * ca + cd0
    cm_f = polar_eval(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha_fp - Daf, re)[2]
    cm = cm_f + cm_q_circ - 0.25 * cn_a_nc + cm_q_nc
    if tau != 0.0:
        # vortex Cm; at tau_V = 0 it is -0.0 (cos 0 = 1, Cn_v >= 0) and adding it changes nothing
        cm += -p_ua[t, _IXCP] * (1.0 - math.cos(math.pi * tau / T_VL)) * cn_v
    cl, cd, cm = _blend(cl, cd, cm, alpha, t, iaf, re, p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre,
                        p_ua)
    if store:
        # leading / trailing-edge separation flags and the time-constant modifiers (AeroDyn)
        T_sh = 2.0 * (1.0 - fpp) / p_ua[t, _ISTSH]
        lesf = cn_prime > p_ua[t, _ICN1] or cn_prime < p_ua[t, _ICN2]
        tesf = fpp < x[K_FPP]
        vrtx = tau <= T_VL and tau > 0.0
        kaf = Kaf * dalpha0
        s1 = 1.0
        if tesf:
            if kaf < 0.0:
                s1 = 2.0
            elif not lesf:
                s1 = 1.0
            elif x[K_FPP] <= 0.7:
                s1 = 2.0
            else:
                s1 = 1.75
        else:
            if not lesf:
                s1 = 0.5
            if vrtx:
                s1 = 0.25
            if kaf > 0.0:
                s1 = 0.75
        s3 = 1.0
        if tau >= T_VL and tau <= 2.0 * T_VL:
            s3 = 3.0 if tesf else 4.0
        elif vrtx:
            s3 = 2.0 if kaf < 0.0 else 1.0
        elif kaf < 0.0:
            s3 = 4.0
        if (not tesf) and Kqf * dalpha0 < 0.0:
            s3 = 1.0
        if tau > 0.0 or lesf:
            tau += ds
        if tau >= T_VL + T_sh and tesf:
            tau = 0.0
        x[K_ALPHA] = alpha
        x[K_ALPHA_F] = alf
        x[K_Q] = q
        x[K_QF] = q_f
        x[K_KAF] = Kaf
        x[K_KQF] = Kqf
        x[K_X1] = X1
        x[K_X2] = X2
        x[K_KPA] = Kpa
        x[K_KPQ] = Kpq
        x[K_K3Q] = K3q
        x[K_KPPQ] = Kppq
        x[K_DP] = Dp
        x[K_CNPOT] = cn_pot
        x[K_CNP] = cn_prime
        x[K_FPP] = fpp
        x[K_DF] = Df
        x[K_FP] = fp
        x[K_FPC] = fpc
        x[K_DFC] = Dfc
        x[K_FPPC] = fppc
        x[K_DAF] = Daf
        x[K_AF] = alpha_fp
        x[K_CNV] = cn_v
        x[K_CV] = C_V
        x[K_TAUV] = tau
        x[K_SIG1] = s1
        x[K_SIG3] = s3
        x[K_CL] = cl
        x[K_CD] = cd
        x[K_CM] = cm
    return cl, cd, cm, cn, cc, cn_pot, cn_nc, cn_circ, fpp, cn_v, cn_prime


@numba.njit(cache=True, _nrt=False)
def bl_coefs(x, alpha, U, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre,
             p_ua):
    """(cl, cd, cm) at the input (alpha, U) a step x[K_STEP] after the state's time.

    Without initialised states (x shorter than UA_NX, e.g. the steady solver's (.., 4) array, or
    K_READY = 0) the model's steady state; at step 0 the stored outputs of the state's time.
    """
    if not bl_active(iaf, af_off, p_ua) or U < U_MIN:
        return polar_eval_call(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re)
    if x.shape[0] < UA_NX or x[K_READY] == 0.0:
        return bl_steady_point(alpha, U, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off,
                               logre, p_ua)
    s = x[K_STEP]
    if s <= 0.0:
        return x[K_CL], x[K_CD], x[K_CM]
    # store as a run-time bool (s > 0 here, so False), not the literal False: numba compiles one
    # specialisation per literal argument value, and bl_step's call would compile bl_chain again
    r = bl_chain(x, alpha, U, chord, s, iaf, re, s <= 0.0, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off,
                 af_off, logre, p_ua)
    return r[0], r[1], r[2]


@numba.njit(cache=True, _nrt=False)
def bl_step(dt, x, alpha, U, chord, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off,
            logre, p_ua):
    """Advance x in place by one discrete step dt to the input (alpha, U, re); (re-)initialise
    at the steady state when not ready or U < U_MIN."""
    if not bl_active(iaf, af_off, p_ua):
        return
    if x[K_READY] == 0.0 or U < U_MIN:
        bl_init(x, alpha, U, iaf, re, p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off, logre, p_ua)
        return
    if dt <= 0.0:
        return
    # store = not (dt <= 0) (True here) as a run-time bool: the same bl_chain specialisation as bl_coefs'
    bl_chain(x, alpha, U, chord, dt, iaf, re, not (dt <= 0.0), p_alpha, p_cl, p_cd, p_cm, p_sep, tab_off, af_off,
             logre, p_ua)
