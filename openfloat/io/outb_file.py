"""OpenFAST binary ``.outb`` files (the compressed format OpenFAST writes with OutFileFmt 2).

Layout (NWTC Library WrBinFAST, FileFmtID_ChanLen_In = 4; read by openfast_io's
``FASTOutputFile`` / ``load_binary_output``), little-endian:
int16 file id 4, int16 name length L, int32 channels n (without time), int32 rows NT,
float64 first time, float64 time increment, float32 ColScl[n], float32 ColOff[n],
int32 description length, description bytes, (n + 1) names and (n + 1) units "(unit)" of L bytes
(time first), then NT x n int16, row by row: packed = round(ColScl x + ColOff) clipped to int16 with
ColScl = 65535 / (max - min) (1 for a constant channel), ColOff = -32768 - ColScl min, per channel.
The time column must be uniformly spaced.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

FILE_FMT_CHAN_LEN_IN = 4
INT_MIN, INT_MAX = -32768, 32767


def pack_columns(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(ColScl, ColOff, int16 data) of the (NT, n) channel values, as OpenFAST packs them."""
    values = np.asarray(values, dtype=float)
    lo = values.min(axis=0) if values.size else np.zeros(values.shape[1])
    hi = values.max(axis=0) if values.size else np.zeros(values.shape[1])
    span = hi - lo
    const = np.isclose(span, 0.0, rtol=0.0, atol=1e-12 * np.maximum(1.0, np.abs(hi)))
    scl = np.where(const, 1.0, float(INT_MAX - INT_MIN) / np.where(const, 1.0, span)).astype(np.float32)
    off = (INT_MIN - scl.astype(float) * lo).astype(np.float32)
    packed = np.clip(np.rint(scl.astype(float) * values + off.astype(float)), INT_MIN, INT_MAX).astype("<i2")
    return scl, off, packed


def write_outb(path: str | Path, names: list[str], units: list[str], data: np.ndarray,
               description: str = "") -> Path:
    """Write ``data`` (rows of [time, channels...]) as an OpenFAST compressed binary .outb."""
    path = Path(path)
    data = np.asarray(data, dtype=float).reshape(-1, len(names))
    nt, n = data.shape[0], len(names) - 1
    t = data[:, 0]
    t0 = float(t[0]) if nt else 0.0
    dt = float((t[-1] - t[0]) / (nt - 1)) if nt > 1 else 0.0
    if nt > 2 and not np.allclose(np.diff(t), dt, rtol=1e-9, atol=1e-12):
        raise ValueError("the .outb format needs uniformly spaced times")
    labels = [f"({u})" for u in units]
    width = max([10] + [len(s) for s in list(names) + labels])
    scl, off, packed = pack_columns(data[:, 1:])
    desc = description.encode("ascii", "replace")
    with open(path, "wb") as fh:
        fh.write(struct.pack("<hhii", FILE_FMT_CHAN_LEN_IN, width, n, nt))
        fh.write(struct.pack("<dd", t0, dt))
        fh.write(scl.astype("<f4").tobytes())
        fh.write(off.astype("<f4").tobytes())
        fh.write(struct.pack("<i", len(desc)))
        fh.write(desc)
        for s in list(names) + labels:
            fh.write(s.ljust(width)[:width].encode("ascii", "replace"))
        fh.write(packed.tobytes())
    return path
