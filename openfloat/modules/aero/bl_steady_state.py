"""Steady-state limit of AeroDyn's Beddoes-Leishman unsteady-airfoil models (UA_Mod 2 and 3).

In steady inflow the states of the B-L models of AeroDyn's UA module (Damiani & Hayman 2019,
"The Unsteady Aerodynamics Module for FAST 8", NREL/TP-5000-66347; Minnema/Pierce variant
UA_Mod = 3, Gonzalez variant UA_Mod = 2) converge to values that are *not* the static polar
whenever the file's C_nalpha lies below the polar's normal-force slope: the separation point
recovered from the static polar by the Kirchhoff inversion is clipped at f = 1 (fully
attached), so the normal force follows the C_nalpha line there instead of the polar. With
FLookup = True (eta_e = 1) and no vortex lift in steady flow (its feed C_V is constant, so
Cn_v decays to 0), the limit is, per angle of attack alpha (alpha_e = alpha - alpha0, all
circulatory lags X1, X2, Kalpha' = 0):

- normal force of the static polar, Cd0 removed (eq. 1.2 inverted):
  Cn_st = Cl cos(alpha) + (Cd - Cd0) sin(alpha)
- separation point (Kirchhoff inversion, clipped to [0, 1]):
  UA_Mod 3: f = (2 sqrt(Cn_st / (C_nalpha alpha_e)) - 1)^2,
  UA_Mod 2: f = ((3 sqrt(Cn_st / (C_nalpha alpha_e)) - 1) / 2)^2
- normal force (eqs. 1.35/1.36): Cn = C_nalpha alpha_e K(f), K = ((1 + sqrt f)/2)^2 (UA_Mod 3)
  or ((1 + 2 sqrt f)/3)^2 (UA_Mod 2)
- chord force from the chordwise separation function looked up on the static chord force
  Cc_st = Cl sin(alpha) - (Cd - Cd0) cos(alpha) with AeroDyn's 0.2 offset (eq. 1.40):
  Cc_pot = C_nalpha alpha_e tan(alpha), f_c = min(1.2^2, (Cc_st / Cc_pot + 0.2)^2),
  Cc = Cc_pot (sqrt(f_c) - 0.2)
- Cl = Cn cos(alpha) + Cc sin(alpha), Cd = Cn sin(alpha) - Cc cos(alpha) + Cd0 (eq. 1.2).

Where the inversion is inside its range (f < 1, f_c < 1.44) this returns the static polar
exactly; the difference is confined to where the polar lies above the C_nalpha line. Beyond the
airfoil's UACutout the static polar is used, with AeroDyn's cosine blend over the 5 deg below it
(measured on |alpha - alpha0|, as the rest of openfloat's UA code). Airfoils without lift
(cylinders) or with C_nalpha = 0 keep the static polar. The pitching moment keeps the static cm
(the B-L separated-flow centre-of-pressure model is not reproduced).

Public API
----------
- :func:`bl_steady_coefficients(alpha, cl, cd, *, alpha0, cn_alpha, cd0, ua_mod, ua_cutout)
  -> (cl_ss, cd_ss)` on the polar's alpha grid [rad]
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["bl_steady_coefficients", "UA_BL_GONZALEZ", "UA_BL_MINNEMA_PIERCE"]

UA_BL_GONZALEZ = 2
UA_BL_MINNEMA_PIERCE = 3
_FC_OFFSET = 0.2                      # AeroDyn's offset of the chordwise separation function
_BLEND = math.radians(5.0)            # cosine blend to the static polar below UACutout


def bl_steady_coefficients(alpha: np.ndarray, cl: np.ndarray, cd: np.ndarray, *, alpha0: float,
                           cn_alpha: float, cd0: float, ua_mod: int = UA_BL_MINNEMA_PIERCE,
                           ua_cutout: float = math.radians(45.0)) -> tuple[np.ndarray, np.ndarray]:
    """(cl, cd) of the B-L model in steady flow on the grid ``alpha`` [rad] (see module doc)."""
    if ua_mod not in (UA_BL_GONZALEZ, UA_BL_MINNEMA_PIERCE):
        raise ValueError(f"ua_mod must be 2 or 3, got {ua_mod}")
    a = np.asarray(alpha, float)
    cl = np.asarray(cl, float)
    cd = np.asarray(cd, float)
    if not cn_alpha > 0.0 or float(np.max(np.abs(cl))) < 1e-6:
        return cl.copy(), cd.copy()
    ae = a - alpha0
    lin = cn_alpha * ae
    sa, ca = np.sin(a), np.cos(a)
    cn_st = cl * ca + (cd - cd0) * sa
    cc_st = cl * sa - (cd - cd0) * ca
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.clip(np.where(np.abs(lin) > 1e-12, cn_st / lin, 1.0), 0.0, None))
        if ua_mod == UA_BL_MINNEMA_PIERCE:
            f = np.clip((2.0 * root - 1.0) ** 2, 0.0, 1.0)
            kirchhoff = ((1.0 + np.sqrt(f)) / 2.0) ** 2
        else:
            f = np.clip(((3.0 * root - 1.0) / 2.0) ** 2, 0.0, 1.0)
            kirchhoff = ((1.0 + 2.0 * np.sqrt(f)) / 3.0) ** 2
        cn = lin * kirchhoff
        cc_pot = lin * np.tan(a)
        fc = np.minimum((1.0 + _FC_OFFSET) ** 2,
                        (np.where(np.abs(cc_pot) > 1e-12, cc_st / cc_pot, 0.0) + _FC_OFFSET) ** 2)
        cc = np.where(np.abs(cc_pot) > 1e-12, cc_pot * (np.sqrt(fc) - _FC_OFFSET), cc_st)
    cl_ss = cn * ca + cc * sa
    cd_ss = cn * sa - cc * ca + cd0
    # static polar beyond UACutout, cosine blend over the 5 deg below it
    dist = np.abs(ae)
    w = np.clip((dist - (ua_cutout - _BLEND)) / _BLEND, 0.0, 1.0)
    w = 0.5 * (1.0 - np.cos(math.pi * w))
    # |alpha| near 90 deg: tan() is singular; those angles are beyond any sensible cutout
    w = np.where(np.abs(ca) < 1e-3, 1.0, w)
    cl_ss = (1.0 - w) * cl_ss + w * cl
    cd_ss = (1.0 - w) * cd_ss + w * cd
    return np.where(np.isfinite(cl_ss), cl_ss, cl), np.where(np.isfinite(cd_ss), cd_ss, cd)
