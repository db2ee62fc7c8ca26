"""ServoDyn's built-in generator-torque laws of the generator speed alone (no pitch control).

Used by the servo model ``simple`` (OpenFAST ServoDyn ``VSContrl = 1`` or ``VSContrl = 0`` with
``GenModel = 1``, with ``PCMode = 0``: the blade pitch is held at its initial value). Source:
OpenFAST ServoDyn, SrvD_SetParameters and DrvTrTrq (w = generator speed, HSS, rad/s).

``variable_speed`` (VSContrl = 1; rated speed w_r, rated torque T_r, region-2 constant K, slip s)::

    w_sync  = w_r / (1 + s)                         synchronous speed of the region-2.5 line
    slope   = T_r / (w_r - w_sync)
    w_trans = (slope - sqrt(slope (slope - 4 K w_sync))) / (2 K)   lower root of K w^2 = slope (w - w_sync)
              (w_trans = w_sync when K = 0;  w_trans = w_r and slope = 9999.9 when s = 0)
    T = T_r                  w >= w_r               region 3
    T = K w^2                w <  w_trans           region 2
    T = slope (w - w_sync)   otherwise              region 2.5

``induction`` (VSContrl = 0, GenModel = 1; synchronous speed w_s, rated slip s, rated torque T_r,
pull-out ratio r)::

    w_rated = w_s (1 + s);   slope = T_r / (w_rated - w_s);   pull-out slip = r (w_rated - w_s)
    T = slope (w - w_s)                  |w - w_s| <= pull-out slip
    T = sign(w - w_s) r T_r              otherwise
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from openfloat.core.errors import DeckError

__all__ = ["SimpleTorqueParams", "simple_torque", "LAWS"]

LAWS = ("variable_speed", "induction")
(S_LAW, S_RATED_SPEED, S_RATED_TORQUE, S_K, S_SYNC, S_SLOPE, S_TRANS, S_POSLIP, S_POTQ) = range(9)
N_SIMPLE_PARAMS = 9
_NO_REGION2 = 9999.9        # ServoDyn's slope when the slip is zero (no region 2.5)
_F32_EPS = float(np.finfo(np.float32).eps)


@dataclass(frozen=True)
class SimpleTorqueParams:
    """Constants of one law, SI: speeds rad/s (HSS), torques N-m, K N-m/(rad/s)^2, slip as a fraction
    (ServoDyn's percent / 100), pull-out ratio -."""

    law: str = "variable_speed"
    rated_speed: float = 0.0        # variable_speed: VS_RtGnSp
    rated_torque: float = 0.0       # VS_RtTq or SIG_RtTq
    rgn2_k: float = 0.0             # VS_Rgn2K
    slip: float = 0.0               # VS_SlPc or SIG_SlPc
    sync_speed: float = 0.0         # induction: SIG_SySp
    pullout_ratio: float = 1.0      # induction: SIG_PORt

    def __post_init__(self) -> None:
        if self.law not in LAWS:
            raise DeckError(f"unknown torque law '{self.law}'", key="law", value=self.law,
                            expected=" | ".join(LAWS))
        for k in ("rated_torque", "slip", "rgn2_k"):
            v = getattr(self, k)
            if not (math.isfinite(v) and v >= 0):
                raise DeckError("must be a finite number >= 0", key=k, value=v)
        if self.law == "variable_speed":
            if not self.rated_speed > 0:
                raise DeckError("rated generator speed must be positive", key="rated_speed", value=self.rated_speed)
            if self.rgn2_k > 0 and self.slip > 0:
                sync = self.rated_speed / (1.0 + self.slip)
                slope = self.rated_torque / (self.rated_speed - sync)
                if slope * (slope - 4.0 * self.rgn2_k * sync) < 0:
                    raise DeckError("the region-2 curve K w^2 does not meet the region-2.5 line (no transition "
                                    "speed): reduce K or the slip", key="rgn2_k", value=self.rgn2_k,
                                    expected=f"K <= slope / (4 w_sync) = {slope / (4 * sync):.6g} N-m/(rad/s)^2")
        else:
            if not self.sync_speed > 0:
                raise DeckError("synchronous speed must be positive", key="sync_speed", value=self.sync_speed)
            if not self.slip > 0:
                raise DeckError("rated slip must be positive", key="slip", value=self.slip)
            if not self.pullout_ratio > 0:
                raise DeckError("pull-out ratio must be positive", key="pullout_ratio", value=self.pullout_ratio)

    def to_array(self) -> np.ndarray:
        """Parameter vector of :func:`simple_torque` (derived constants as ServoDyn computes them)."""
        p = np.zeros(N_SIMPLE_PARAMS)
        p[S_RATED_TORQUE] = self.rated_torque
        p[S_K] = self.rgn2_k
        if self.law == "variable_speed":
            p[S_LAW] = 0.0
            wr = self.rated_speed
            sync = wr / (1.0 + self.slip)
            if self.slip < math.sqrt(_F32_EPS):
                slope, trans = _NO_REGION2, wr
            else:
                slope = self.rated_torque / (wr - sync)
                if abs(self.rgn2_k) < _F32_EPS:
                    trans = sync
                else:
                    trans = (slope - math.sqrt(slope * (slope - 4.0 * self.rgn2_k * sync))) / (2.0 * self.rgn2_k)
            p[S_RATED_SPEED], p[S_SYNC], p[S_SLOPE], p[S_TRANS] = wr, sync, slope, trans
        else:
            p[S_LAW] = 1.0
            ws = self.sync_speed
            w_rated = ws * (1.0 + self.slip)
            p[S_SYNC] = ws
            p[S_SLOPE] = self.rated_torque / (w_rated - ws)
            p[S_POSLIP] = self.pullout_ratio * (w_rated - ws)
            p[S_POTQ] = self.rated_torque * self.pullout_ratio
        return p


@numba.njit(cache=True)
def simple_torque(w, p):
    """Generator torque N-m at generator speed ``w`` rad/s (HSS) from the vector of
    :meth:`SimpleTorqueParams.to_array` (see the module docstring)."""
    if p[S_LAW] == 0.0:
        if w >= p[S_RATED_SPEED]:
            return p[S_RATED_TORQUE]
        if w < p[S_TRANS]:
            return p[S_K] * w * w
        return p[S_SLOPE] * (w - p[S_SYNC])
    slip = w - p[S_SYNC]
    if abs(slip) > p[S_POSLIP]:
        return p[S_POTQ] if slip >= 0.0 else -p[S_POTQ]
    return slip * p[S_SLOPE]
