"""Branch-free cos/sin of many phases at once, for the wave-component sums (numba kernels).

The per-evaluation sums over the wave components (first-order excitation at the displaced position,
Newman drift) cost one cos and one sin per component; through libm (``np.cos``/``np.sin`` in numba,
which does not vectorize them without Intel SVML) that was ~90 % of the sum. :func:`cos_sin` computes
both in one vectorizable loop with the fdlibm algorithm:

* reduction r = theta - n pi/2, n = round(2 theta / pi), with pi/2 split Cody-Waite into
  PIO2_1 (33 significant bits, so n PIO2_1 is exact for |n| < 2^20) and PIO2_1T = pi/2 - PIO2_1:
  |r| <= pi/4, absolute error ~ n ulp(PIO2_1T) ~ 1e-26 n;
* the fdlibm minimax kernels ``__kernel_sin`` / ``__kernel_cos`` on [-pi/4, pi/4] (error < 2^-58
  relative to the result in exact arithmetic, ~1-2 ulp in floating point);
* the quadrant n mod 4 swaps / negates (selects, no branches).

So the result equals libm's cos/sin of the same double theta to a few 1e-16 absolute (checked in
tests/unit/hydro/test_hydro_phasors.py over 1e6 phases); the sums built on it are the same direct
sums, not an approximation. |theta| >= 2^19 pi (t of several days at 2 rad/s) goes through libm.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["cos_sin", "THETA_MAX"]

# fdlibm e_rem_pio2.c / k_sin.c / k_cos.c
_INVPIO2 = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e+00
_PIO2_1T = 6.07710050650619224932e-11
_S1 = -1.66666666666666324348e-01
_S2 = 8.33333333332248946124e-03
_S3 = -1.98412698298579493134e-04
_S4 = 2.75573137070700676789e-06
_S5 = -2.50507602534068634195e-08
_S6 = 1.58969099521155010221e-10
_C1 = 4.16666666666666019037e-02
_C2 = -1.38888888888741095749e-03
_C3 = 2.48015872894767294178e-05
_C4 = -2.75573143513906633035e-07
_C5 = 2.08757232129817482790e-09
_C6 = -1.13596475577881948265e-11
THETA_MAX = 2.0 ** 19 * math.pi


@numba.njit(cache=True, fastmath={"contract"})
def cos_sin(theta, c, s):
    """c[k], s[k] = cos(theta[k]), sin(theta[k]) (arrays of the same length, filled in place).

    fastmath only allows fused multiply-adds (n PIO2_1 is exact, so the reduction is unchanged; the
    kernels' polynomials round once less); the quadrant logic is in floats so the loop vectorizes."""
    n_out = theta.shape[0]
    big = False
    for k in range(n_out):
        th = theta[k]
        big |= abs(th) >= THETA_MAX
        fn = np.floor(th * _INVPIO2 + 0.5)
        r = (th - fn * _PIO2_1) - fn * _PIO2_1T
        z = r * r
        sr = r + r * z * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
        cr = 1.0 - 0.5 * z + z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
        # quadrant q = fn mod 4 -> (cos, sin) = (c, s), (-s, c), (-c, -s), (s, -c)
        h = 0.5 * fn
        even = h == np.floor(h)
        q4 = 0.25 * fn
        q4 -= np.floor(q4)                 # 0, 0.25, 0.5, 0.75
        a = cr if even else sr
        b = sr if even else cr
        c[k] = -a if (q4 == 0.25 or q4 == 0.5) else a
        s[k] = -b if q4 >= 0.5 else b
    if big:
        for k in range(n_out):
            if abs(theta[k]) >= THETA_MAX:
                c[k] = np.cos(theta[k])
                s[k] = np.sin(theta[k])
