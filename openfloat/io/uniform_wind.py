"""Reader of InflowWind uniform-wind files (``WindType = 2``, formerly "hub-height" files).

Layout (OpenFAST InflowWind, IfW_UniformWind): header lines at the top that contain ``!``, ``#`` or
``%`` are comments; then one row per time with 8 columns

    time (s), horizontal speed V (m/s), direction delta (deg), vertical speed VZ (m/s),
    horizontal linear shear (-), power-law exponent (-), vertical linear shear (-), gust speed (m/s)

and, in InflowWind v3.5 and later, a 9th column upflow angle (deg; 0 when absent). The data end at
the first row that is not numeric (or the end of the file). Times must not decrease; a repeated time
is a step (rosco's example files use them; InflowWind's interval search never interpolates across a
zero-width interval). As InflowWind does, directions are
unwrapped so that two consecutive rows never differ by 180 deg or more (no interpolation across the
+-180 deg seam). Returns SI (angles in rad); the field itself is
:class:`openfloat.modules.inflow.wind_field.UniformWindField`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from openfloat.core.errors import DataFileError

__all__ = ["UniformWindData", "read_uniform_wind"]

COLUMNS = ("time", "speed", "direction", "vz", "hlinshr", "vshr", "vlinshr", "gust", "upflow")


@dataclass(frozen=True)
class UniformWindData:
    """Columns of a uniform-wind file (SI: s, m/s, rad, -)."""

    time: np.ndarray
    speed: np.ndarray
    direction: np.ndarray       # rad, unwrapped
    vz: np.ndarray
    hlinshr: np.ndarray
    vshr: np.ndarray
    vlinshr: np.ndarray
    gust: np.ndarray
    upflow: np.ndarray          # rad (zeros for 8-column files)
    n_columns: int
    first_line: int             # 1-based line of the first data row


def _numbers(line: str) -> list[float] | None:
    toks = line.replace(",", " ").split()
    try:
        return [float(t.replace("D", "E").replace("d", "e")) for t in toks]
    except ValueError:
        return None


def read_uniform_wind(path: str | Path) -> UniformWindData:
    """Parse an InflowWind uniform-wind file; errors name the file, line and what was expected."""
    path = Path(path)
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError as exc:
        raise DataFileError(f"cannot read the uniform wind file: {exc.strerror}", file=str(path),
                            expected="an InflowWind uniform wind file (WindType 2)") from None
    i = 0
    while i < len(lines) and (not lines[i].strip() or any(c in lines[i] for c in "!#%")):
        i += 1
    first = i + 1
    rows: list[list[float]] = []
    ncol = None
    for k in range(i, len(lines)):
        s = lines[k].strip()
        if not s:
            if rows:
                break
            continue
        vals = _numbers(s)
        if vals is None or len(vals) < 8:
            if not rows:
                raise DataFileError("first data row of the uniform wind file is not 8 or 9 numbers",
                                    file=str(path), line=k + 1, value=s[:80],
                                    expected="time, speed, direction, vertical speed, horizontal shear, "
                                             "power-law exponent, vertical linear shear, gust speed[, upflow]")
            break  # end of data (InflowWind stops at the first row it cannot read)
        if ncol is None:
            ncol = 9 if len(vals) >= 9 else 8
        rows.append((vals + [0.0])[:9] if ncol == 8 else vals[:9])
    if not rows:
        raise DataFileError("uniform wind file has no data rows", file=str(path),
                            expected="rows of 8 or 9 numbers after the '!' header lines")
    a = np.array(rows, float)
    if not np.all(np.isfinite(a)):
        bad = int(np.argwhere(~np.isfinite(a))[0, 0])
        raise DataFileError("non-finite value in the uniform wind file", file=str(path), line=first + bad,
                            value=lines[first - 1 + bad].strip()[:80])
    t = a[:, 0]
    step = np.diff(t)
    if np.any(step < 0):
        j = int(np.argmax(step < 0)) + 1
        raise DataFileError("uniform wind times must not decrease", file=str(path), line=first + j,
                            value=float(t[j]), expected=f">= {t[j - 1]:g} s (a repeated time is a step)")
    if t.size > 1 and t[-1] <= t[0]:
        raise DataFileError("uniform wind file spans no time", file=str(path), line=first, value=float(t[0]),
                            expected="rows at two or more different times (or a single row)")
    if ncol == 8:
        a[:, 8] = 0.0
    direction = np.radians(a[:, 2])
    for j in range(1, direction.size):   # InflowWind: no jump of pi or more between rows
        for _ in range(100):
            d = direction[j] - direction[j - 1]
            if abs(d) < math.pi:
                break
            direction[j] -= math.copysign(2 * math.pi, d)
    return UniformWindData(time=t, speed=a[:, 1].copy(), direction=direction, vz=a[:, 3].copy(),
                           hlinshr=a[:, 4].copy(), vshr=a[:, 5].copy(), vlinshr=a[:, 6].copy(),
                           gust=a[:, 7].copy(), upflow=np.radians(a[:, 8]), n_columns=int(ncol), first_line=first)
