"""Airfoil polars in a packed, numba-friendly form, and their lookup.

Internal representation: per table, alpha [rad] strictly increasing over (a subset of)
[-pi, pi], cl, cd, cm [-], plus the dynamic-stall helpers derived from the static polar
(separation point f_st and fully separated lift cl_fs, Hansen-Gaunaa-Madsen 2004 eqs. for
a Kirchhoff flat plate: cl = cl_alpha (alpha - alpha0) ((1 + sqrt f)/2)^2).

Lookup in alpha is LINEAR (as AeroDyn with InterpOrd = 1); with several tables per airfoil the
result is interpolated linearly in log(Re) between the two bracketing tables (AeroDyn
AFTabMod = 2) and held constant outside the range. :func:`blend_polars` interpolates two
airfoils linearly in relative thickness (pre-processing, as WISDEM/AirfoilPrep do).

Public API
----------
- :class:`Polar` (one table: alpha, cl, cd, cm, re, ua coefficients in SI)
- :func:`polar_from_table(table) -> Polar` (from :class:`openfloat.io.aerodyn.AirfoilTable`)
- :func:`pack_polars(airfoils) -> PackedPolars` where ``airfoils`` is a list of lists of Polar
- :func:`polar_eval(pp, iaf, alpha, re) -> (cl, cd, cm)` numba, also callable from Python
- :func:`polar_eval_ua` (f_st, cl_fs) and :func:`polar_eval_bl` (B-L steady-state cl, cd; static cm), numba
- :func:`blend_polars(p1, p2, w) -> Polar`
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

import numba
import numpy as np

from openfloat.core.errors import DataFileError

from .bl_steady_state import UA_BL_GONZALEZ, UA_BL_MINNEMA_PIERCE, bl_steady_coefficients

__all__ = ["Polar", "PackedPolars", "UA_INDEX", "polar_from_table", "pack_polars", "polar_eval",
           "polar_eval_ua", "polar_eval_call", "blend_polars", "estimate_alpha0_slope", "separation_function"]

#: Columns of PackedPolars.ua (one row per table).
UA_INDEX = {"alpha0": 0, "cl_alpha": 1, "A1": 2, "A2": 3, "b1": 4, "b2": 5, "T_f0": 6,
            "T_p": 7, "Cd0": 8, "Cm0": 9, "x_cp_bar": 10, "UACutout": 11,
            # Beddoes-Leishman (AeroDyn UA_Mod 3) coefficients; a_s = speed of sound [m/s]
            "C_nalpha": 12, "Cn1": 13, "Cn2": 14, "T_V0": 15, "T_VL": 16, "b5": 17, "A5": 18,
            "St_sh": 19, "filtCutOff": 20, "a_s": 21}
N_UA = len(UA_INDEX)
# AeroDyn defaults (AirfoilInfo): Jones' two-term approximation of Wagner's function (A1, A2,
# b1, b2), the B-L time constants, filtCutOff as a reduced frequency (OpenFAST >= 3), and
# AeroDyn's default speed of sound.
_UA_DEFAULTS = {"A1": 0.3, "A2": 0.7, "b1": 0.14, "b2": 0.53, "T_f0": 3.0, "T_p": 1.7,
                "x_cp_bar": 0.2, "UACutout": math.radians(45.0), "T_V0": 6.0, "T_VL": 11.0,
                "b5": 5.0, "A5": 1.0, "St_sh": 0.19, "filtCutOff": 0.5, "a_s": 335.0}


def _default_cn1_cn2(p: "Polar", alpha0: float, cn_alpha: float, cd0: float) -> tuple[float, float]:
    """Cn1, Cn2 when the file gives none: the static normal force at alpha1 / alpha2, the angles
    where the separation point of the Kirchhoff inversion (with C_nalpha) falls to 0.7 above / below
    alpha0 (AeroDyn's AirfoilInfo derives them the same way from the polar)."""
    a = p.alpha
    cn = p.cl * np.cos(a) + (p.cd - cd0) * np.sin(a)
    lin = cn_alpha * (a - alpha0)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.clip(np.where(np.abs(lin) > 1e-12, cn / lin, 1.0), 0.0, None))
    f = np.clip((2.0 * root - 1.0) ** 2, 0.0, 1.0)
    out = []
    for side in (1.0, -1.0):
        a1 = p.ua.get("alpha1" if side > 0 else "alpha2")
        if a1 is None:
            m = (side * (a - alpha0) > 0.0) & (side * (a - alpha0) < math.radians(40.0))
            idx = np.flatnonzero(m & (f < 0.7))
            if idx.size:
                a1 = float(a[idx[0]] if side > 0 else a[idx[-1]])
            else:
                a1 = alpha0 + side * math.radians(15.0)
        out.append(float(np.interp(a1, a, cn)))
    return out[0], out[1]


@dataclass(frozen=True)
class Polar:
    """One polar table in SI: alpha [rad] increasing, cl, cd, cm [-], re [-].

    ``ua`` holds unsteady-aero coefficients (angles in rad); missing ones are filled by
    :func:`pack_polars` from the polar itself (alpha0, cl_alpha, Cd0, Cm0) or AeroDyn defaults.
    """

    alpha: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    re: float = 1.0e6
    ua: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        a = np.asarray(self.alpha, float)
        for nm in ("cl", "cd", "cm"):
            if np.shape(getattr(self, nm)) != a.shape:
                raise DataFileError(f"polar column {nm} has a different length than alpha",
                                    key=nm, value=np.shape(getattr(self, nm)),
                                    expected=str(a.shape))
        for nm in ("alpha", "cl", "cd", "cm"):
            if not np.all(np.isfinite(getattr(self, nm))):
                raise DataFileError("polar contains NaN/inf", key=nm)
        if a.size < 2 or np.any(np.diff(a) <= 0):
            raise DataFileError("polar alpha must be strictly increasing (>= 2 points)",
                                key="alpha", value=a[:5].tolist())
        if not (a[0] <= 0.0 <= a[-1]):
            raise DataFileError("polar does not cover alpha = 0", key="alpha",
                                value=[float(a[0]), float(a[-1])], expected="range containing 0")


def polar_from_table(table) -> Polar:
    """Polar from an :class:`openfloat.io.aerodyn.AirfoilTable` (UA 'default' entries dropped)."""
    ua = {k: v for k, v in table.ua.items() if v is not None}
    if "C_nalpha" in ua and "cl_alpha" not in ua:
        ua["cl_alpha"] = ua["C_nalpha"]
    if "C_lalpha" in ua:
        ua["cl_alpha"] = ua["C_lalpha"]
    return Polar(alpha=np.asarray(table.alpha, float), cl=np.asarray(table.cl, float),
                 cd=np.asarray(table.cd, float), cm=np.asarray(table.cm, float),
                 re=float(table.re), ua=ua)


def estimate_alpha0_slope(p: Polar, *, window=math.radians(5.0)) -> tuple[float, float]:
    """Zero-lift angle [rad] and attached-flow lift slope [1/rad] from the polar.

    alpha0: the zero crossing of cl (linear interpolation) nearest to alpha = 0;
    slope: least-squares slope of cl over [alpha0 - window, alpha0 + window].
    """
    a, cl = p.alpha, p.cl
    s = np.sign(cl)
    idx = np.flatnonzero((s[:-1] <= 0) & (s[1:] > 0))
    if idx.size == 0:
        return 0.0, 2.0 * math.pi
    a0s = [a[i] - cl[i] * (a[i + 1] - a[i]) / (cl[i + 1] - cl[i]) for i in idx]
    a0 = float(min(a0s, key=abs))
    m = (a >= a0 - window) & (a <= a0 + window)
    if m.sum() < 2:
        j = int(np.searchsorted(a, a0))
        j = min(max(j, 1), a.size - 1)
        slope = (cl[j] - cl[j - 1]) / (a[j] - a[j - 1])
    else:
        slope = float(np.polyfit(a[m] - a0, cl[m], 1)[0]) if m.sum() > 2 else \
            float((cl[m][-1] - cl[m][0]) / (a[m][-1] - a[m][0]))
    return a0, float(slope)


def separation_function(p: Polar, alpha0: float, cl_alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """Static separation point f_st and fully separated lift cl_fs on the polar's alpha grid.

    Inverts cl = cl_alpha (alpha - alpha0) ((1 + sqrt f)/2)^2 for f, clipped to [0, 1]; away
    from the attached region (beyond the first points where f reaches 0 on either side of
    alpha0) f_st = 0. cl_fs = (cl - cl_alpha (alpha-alpha0) f)/(1 - f), with the limit
    cl_alpha (alpha - alpha0)/2 where f -> 1 (Hansen et al. 2004, Riso-R-1354).
    """
    a, cl = p.alpha, p.cl
    lin = cl_alpha * (a - alpha0)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(np.abs(lin) > 1e-12, cl / lin, 1.0)
    f = np.clip((2.0 * np.sqrt(np.clip(ratio, 0.0, None)) - 1.0) ** 2, 0.0, 1.0)
    f = np.where(ratio < 0.25, 0.0, f)  # sqrt(ratio) < 1/2 -> fully separated
    # beyond the first f = 0 on each side of alpha0 the flow is fully separated
    i0 = int(np.argmin(np.abs(a - alpha0)))
    up = np.flatnonzero(f[i0:] <= 0.0)
    if up.size:
        f[i0 + up[0]:] = 0.0
    dn = np.flatnonzero(f[: i0 + 1] <= 0.0)
    if dn.size:
        f[: dn[-1] + 1] = 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        clfs = np.where(f < 0.999, (cl - lin * f) / (1.0 - f), 0.5 * lin)
    # smooth join near f = 1: use the attached-flow limit lin/2
    clfs = np.where(np.isfinite(clfs), clfs, 0.5 * lin)
    return f, clfs


class PackedPolars(NamedTuple):
    """Flat arrays of all tables (numba-friendly).

    Table t occupies [tab_off[t], tab_off[t+1]) of alpha/cl/cd/cm and of the rows of
    sep (6, N) = (f_st, cl_fs) (see :func:`polar_eval_ua`), then (cl, cd) of the steady state of
    the B-L models UA_Mod 3 and UA_Mod 2 (rows 2-3, 4-5; :func:`polar_eval_bl`,
    :mod:`.bl_steady_state`); airfoil k owns tables
    [af_off[k], af_off[k+1]) sorted by Re; logre[t] = log(Re_t); ua[t, :] per UA_INDEX.
    """

    alpha: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    sep: np.ndarray
    tab_off: np.ndarray
    af_off: np.ndarray
    logre: np.ndarray
    ua: np.ndarray


def pack_polars(airfoils: Sequence[Sequence[Polar]]) -> PackedPolars:
    """Pack a list (one entry per airfoil) of lists of Polar tables."""
    al, cl, cd, cm, fs, cf = [], [], [], [], [], []
    bl3_cl, bl3_cd, bl2_cl, bl2_cd = [], [], [], []
    tab_off, af_off, logre, ua = [0], [0], [], []
    for k, tabs in enumerate(airfoils):
        if isinstance(tabs, Polar):
            tabs = [tabs]
        if len(tabs) == 0:
            raise DataFileError(f"airfoil {k} has no polar table", key=f"airfoil[{k}]")
        for p in sorted(tabs, key=lambda q: q.re):
            a0_est, slope_est = estimate_alpha0_slope(p)
            no_lift = float(np.max(np.abs(p.cl))) < 1e-6 or p.ua.get("cl_alpha", 1.0) == 0.0
            a0 = float(p.ua.get("alpha0", a0_est))
            cla = float(p.ua.get("cl_alpha", slope_est))
            if not cla > 0.0:
                cla = 2.0 * math.pi
            f, clfs = separation_function(p, a0, cla)
            cna = float(p.ua.get("C_nalpha", cla))
            cd0 = float(p.ua.get("Cd0", np.interp(a0, p.alpha, p.cd)))
            cut = float(p.ua.get("UACutout", _UA_DEFAULTS["UACutout"]))
            for mode, (cl_rows, cd_rows) in ((UA_BL_MINNEMA_PIERCE, (bl3_cl, bl3_cd)),
                                             (UA_BL_GONZALEZ, (bl2_cl, bl2_cd))):
                if no_lift:
                    cl_bl, cd_bl = p.cl, p.cd
                else:
                    cl_bl, cd_bl = bl_steady_coefficients(p.alpha, p.cl, p.cd, alpha0=a0, cn_alpha=cna,
                                                          cd0=cd0, ua_mod=mode, ua_cutout=cut)
                cl_rows.append(cl_bl)
                cd_rows.append(cd_bl)
            row = np.zeros(N_UA)
            row[UA_INDEX["alpha0"]] = a0
            row[UA_INDEX["cl_alpha"]] = cla
            for nm, v in _UA_DEFAULTS.items():
                row[UA_INDEX[nm]] = float(p.ua.get(nm, v))
            row[UA_INDEX["Cd0"]] = float(p.ua.get("Cd0", np.interp(a0, p.alpha, p.cd)))
            row[UA_INDEX["Cm0"]] = float(p.ua.get("Cm0", np.interp(a0, p.alpha, p.cm)))
            row[UA_INDEX["C_nalpha"]] = cna
            if "Cn1" in p.ua and "Cn2" in p.ua:
                row[UA_INDEX["Cn1"]], row[UA_INDEX["Cn2"]] = float(p.ua["Cn1"]), float(p.ua["Cn2"])
            else:
                c1, c2 = _default_cn1_cn2(p, a0, cna, cd0)
                row[UA_INDEX["Cn1"]] = float(p.ua.get("Cn1", c1))
                row[UA_INDEX["Cn2"]] = float(p.ua.get("Cn2", c2))
            if no_lift:
                row[UA_INDEX["UACutout"]] = -1.0  # UA off: static polar (as for cylinders)
            al.append(p.alpha); cl.append(p.cl); cd.append(p.cd); cm.append(p.cm)
            fs.append(f); cf.append(clfs)
            tab_off.append(tab_off[-1] + p.alpha.size)
            logre.append(math.log(max(p.re, 1.0)))
            ua.append(row)
        af_off.append(af_off[-1] + len(tabs))
    cat = lambda xs: np.ascontiguousarray(np.concatenate(xs), dtype=np.float64)  # noqa: E731
    sep = np.ascontiguousarray(np.vstack([cat(fs), cat(cf), cat(bl3_cl), cat(bl3_cd), cat(bl2_cl),
                                          cat(bl2_cd)]))
    return PackedPolars(cat(al), cat(cl), cat(cd), cat(cm), sep,
                        np.asarray(tab_off, np.int64), np.asarray(af_off, np.int64),
                        np.asarray(logre, np.float64), np.ascontiguousarray(np.array(ua)))


@numba.njit(cache=True, inline="always")
def _wrap(alpha):
    """alpha into [-pi, pi)."""
    return (alpha + math.pi) % (2.0 * math.pi) - math.pi


@numba.njit(cache=True, inline="always")
def _find(tab_x, i0, i1, alpha):
    """(lo, w): bracketing index and weight in table slice [i0, i1), clamped at the ends."""
    if alpha <= tab_x[i0]:
        return i0, 0.0
    if alpha >= tab_x[i1 - 1]:
        return i1 - 2, 1.0
    lo = i0
    hi = i1 - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if tab_x[mid] <= alpha:
            lo = mid
        else:
            hi = mid
    return lo, (alpha - tab_x[lo]) / (tab_x[hi] - tab_x[lo])


@numba.njit(cache=True, inline="always")
def _table_weights(af_off, logre, iaf, re):
    """(t0, t1, w1): the two tables bracketing log(re) and the weight of t1."""
    t0 = af_off[iaf]
    t1 = af_off[iaf + 1]
    if t1 - t0 == 1 or re <= 0.0:
        return t0, t0, 0.0
    lr = math.log(re)
    if lr <= logre[t0]:
        return t0, t0, 0.0
    if lr >= logre[t1 - 1]:
        return t1 - 1, t1 - 1, 0.0
    j = t0
    while logre[j + 1] < lr:
        j += 1
    w = (lr - logre[j]) / (logre[j + 1] - logre[j])
    return j, j + 1, w


@numba.njit(cache=True, inline="always")
def _lookup3(p_alpha, c1, c2, c3, tab_off, t0, t1, w, alpha):
    """Three columns at alpha, one index search per table, blended between tables t0, t1."""
    lo, u = _find(p_alpha, tab_off[t0], tab_off[t0 + 1], alpha)
    v1 = c1[lo] + u * (c1[lo + 1] - c1[lo])
    v2 = c2[lo] + u * (c2[lo + 1] - c2[lo])
    v3 = c3[lo] + u * (c3[lo + 1] - c3[lo])
    if w != 0.0:
        lo, u = _find(p_alpha, tab_off[t1], tab_off[t1 + 1], alpha)
        v1 += w * (c1[lo] + u * (c1[lo + 1] - c1[lo]) - v1)
        v2 += w * (c2[lo] + u * (c2[lo + 1] - c2[lo]) - v2)
        v3 += w * (c3[lo] + u * (c3[lo + 1] - c3[lo]) - v3)
    return v1, v2, v3


@numba.njit(cache=True, inline="always")
def polar_eval(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re):
    """Static (cl, cd, cm) of airfoil ``iaf`` at alpha [rad] and Reynolds number re.

    Linear in alpha (wrapped into [-pi, pi)); linear in log(Re) between tables.
    Call with the fields of a PackedPolars: ``polar_eval(*pp[:4], pp.tab_off, pp.af_off,
    pp.logre, iaf, alpha, re)``.
    """
    a = _wrap(alpha)
    t0, t1, w = _table_weights(af_off, logre, iaf, re)
    return _lookup3(p_alpha, p_cl, p_cd, p_cm, tab_off, t0, t1, w, a)


@numba.njit(cache=True, _nrt=False)
def polar_eval_call(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re):
    """:func:`polar_eval` as an ordinary call, for paths that are rarely taken: one compiled copy
    shared by its callers, where each inlined copy adds about 1.5 s to the first compile of a kernel
    (a call costs tens of ns, so the hot paths keep polar_eval inlined)."""
    return polar_eval(p_alpha, p_cl, p_cd, p_cm, tab_off, af_off, logre, iaf, alpha, re)


@numba.njit(cache=True, inline="always")
def polar_eval_ua(p_alpha, p_sep, tab_off, af_off, logre, iaf, alpha, re):
    """(f_st, cl_fs) of airfoil ``iaf`` at alpha, for the dynamic-stall models."""
    a = _wrap(alpha)
    t0, t1, w = _table_weights(af_off, logre, iaf, re)
    f, c, _ = _lookup3(p_alpha, p_sep[0], p_sep[1], p_sep[1], tab_off, t0, t1, w, a)
    return f, c


@numba.njit(cache=True, inline="always")
def polar_eval_bl(p_alpha, p_sep, p_cm, tab_off, af_off, logre, iaf, alpha, re, row):
    """(cl, cd, cm) of the B-L steady state: cl, cd stored in rows ``row``, ``row + 1`` of p_sep, cm
    the static polar's (one table search for the three)."""
    a = _wrap(alpha)
    t0, t1, w = _table_weights(af_off, logre, iaf, re)
    return _lookup3(p_alpha, p_sep[row], p_sep[row + 1], p_cm, tab_off, t0, t1, w, a)


def blend_polars(p1: Polar, p2: Polar, w: float) -> Polar:
    """(1 - w) p1 + w p2 on the union of both alpha grids (linear interpolation).

    Used to interpolate between airfoils by relative thickness: w = (t - t1)/(t2 - t1).
    """
    if not 0.0 <= w <= 1.0:
        raise DataFileError("blend weight outside [0, 1]", key="w", value=w)
    a = np.union1d(p1.alpha, p2.alpha)
    a = a[(a >= max(p1.alpha[0], p2.alpha[0])) & (a <= min(p1.alpha[-1], p2.alpha[-1]))]
    f = lambda p, c: np.interp(a, p.alpha, c)  # noqa: E731
    mix = lambda c1, c2: (1.0 - w) * c1 + w * c2  # noqa: E731
    ua = {}
    for k in set(p1.ua) & set(p2.ua):
        ua[k] = (1.0 - w) * p1.ua[k] + w * p2.ua[k]
    return Polar(alpha=a, cl=mix(f(p1, p1.cl), f(p2, p2.cl)), cd=mix(f(p1, p1.cd), f(p2, p2.cd)),
                 cm=mix(f(p1, p1.cm), f(p2, p2.cm)), re=(1.0 - w) * p1.re + w * p2.re, ua=ua)
