"""WAMIT full second-order QTF files (``.10d/.11d/.12d`` difference, ``.10s/.11s/.12s`` sum).

Line format (WAMIT manual, chap. 4, "second-order output", IPEROUT = 1: periods)::

    PER1  PER2  BETA1  BETA2  I  |Fbar|  phase  Re(Fbar)  Im(Fbar)

Dimensional QTF (L = ULEN): ``F_i = rho g L^m Fbar_i`` with m = 1 for forces, 2 for moments, per
product of unit wave amplitudes (the same scaling as the mean drift, :mod:`openfloat.io.wamit`).
WAMIT's convention (time dependence ``e^{+i w t}``, complex wave amplitudes A_j) for the
second-order load of a sea ``eta = Re sum_j A_j e^{i w_j t}`` is the double sum over *ordered*
pairs (j, k) (WAMIT manual, eq. 15.x "QTF"; implemented that way by HydroDyn's WAMIT2 module)::

    F(t) = Re sum_j sum_k [ A_j conj(A_k) F-_jk e^{i (w_j - w_k) t} + A_j A_k F+_jk e^{i (w_j + w_k) t} ]

so that ``F-`` is Hermitian, ``F-(w2, w1, b2, b1) = conj F-(w1, w2, b1, b2)``, ``F+`` symmetric,
``F+(w2, w1, b2, b1) = F+(w1, w2, b1, b2)``, and the diagonal ``F-(w, w, b, b)`` is the (real) mean
drift per unit amplitude squared of the ``.7/.8/.9`` files. WAMIT writes one triangle (the IEA-15
UMaineSemi files: PER1 <= PER2); the other half is filled by that symmetry, and when a file holds
both halves the reader checks them against each other (:func:`qtf_symmetry_error`). The mirror swaps
the two *waves* (frequency and heading together); HydroDyn's WAMIT2 reader fills
``F(w2, w1, b1, b2) = conj F(w1, w2, b1, b2)`` (headings not swapped), which is the same for
unidirectional files (b1 = b2, as the IEA-15 files) but not for a bidirectional file with b1 != b2.

:func:`read_wamit_out_drift` reads the mean drift forces of a WAMIT ``.out`` log (pressure
integration tables), an independent source for the diagonal of ``.12d``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from openfloat.core.errors import DataFileError
from openfloat.io.wamit import G_DEFAULT, RHO_DEFAULT, _heading_key, _index, _ndof, _period_to_omega, \
    _rows, _scale_vector

__all__ = ["WamitQTF", "read_wamit_qtf", "write_wamit_qtf", "qtf_symmetry_error", "qtf_kind",
           "read_wamit_out_drift", "diagonal_vs_mean_drift"]


@dataclass(frozen=True)
class WamitQTF:
    """Dimensional full QTF of one (multi-)body.

    omega    (n_w,)                 rad/s, ascending (the union of PER1 and PER2)
    headings (n_b,)                 rad, ascending (the union of BETA1 and BETA2)
    values   (n_w, n_w, n_b, n_b, n) complex [N/m^2, N m/m^2], index (w1, w2, b1, b2, mode), both
                                    triangles filled (symmetry above)
    present  (n_w, n_w, n_b, n_b)   True where the file (or its mirror) gave the entry for some mode
    kind     "difference" | "sum"
    file     path read
    mirror_mismatch                 largest |F(file) - F(mirror of the file)| / max|F| over entries the
                                    file gave in both triangles (0 if it gave one triangle only)
    """

    omega: np.ndarray
    headings: np.ndarray
    values: np.ndarray
    present: np.ndarray
    kind: str
    file: str = ""
    mirror_mismatch: float = 0.0

    @property
    def n_dof(self) -> int:
        return self.values.shape[-1]

    @property
    def complete(self) -> bool:
        """True if every (w1, w2, b1, b2) entry is known (file or symmetry)."""
        return bool(self.present.all())

    def diagonal(self) -> np.ndarray:
        """(n_w, n_b, n) complex F(w, w, b, b): for a difference QTF, the mean drift per unit a^2."""
        i = np.arange(self.omega.size)
        j = np.arange(self.headings.size)
        return self.values[i, i][:, j, j]


def qtf_kind(path) -> str:
    """'difference' for .10d/.11d/.12d (or any name ending in 'd'), 'sum' for the 's' files."""
    ext = Path(path).suffix.lower()
    if re.fullmatch(r"\.1[012]d", ext):
        return "difference"
    if re.fullmatch(r"\.1[012]s", ext):
        return "sum"
    raise DataFileError("cannot tell a difference from a sum QTF by the file name", file=str(path),
                        value=ext, expected=".10d/.11d/.12d or .10s/.11s/.12s (or pass kind=)")


def read_wamit_qtf(path, *, kind: str | None = None, rho: float = RHO_DEFAULT, g: float = G_DEFAULT,
                   ulen: float = 1.0, n_dof: int | None = None, mirror_rtol: float = 1e-3) -> WamitQTF:
    """Read a WAMIT full QTF file (see module docstring); kind from the extension unless given.

    Entries the file gives in both triangles must agree with the symmetry within ``mirror_rtol`` of
    the largest |F| of that mode, else a DataFileError names the line."""
    path = Path(path)
    kind = kind or qtf_kind(path)
    if kind not in ("difference", "sum"):
        raise DataFileError("unknown QTF kind", file=str(path), value=kind, expected="'difference' or 'sum'")
    entries = []
    max_idx = 0
    for lineno, v in _rows(path, (9,), f"WAMIT {kind} QTF"):
        p1, p2 = v[0], v[1]
        if p1 <= 0 or p2 <= 0:
            raise DataFileError("QTF periods must be > 0 (IPEROUT = 1: periods)", file=str(path), line=lineno,
                                value=(p1, p2), expected="PER1 > 0 and PER2 > 0")
        i = _index(v[4], path, lineno)
        entries.append((p1, p2, _heading_key(v[2]), _heading_key(v[3]), i, complex(v[7], v[8]), lineno))
        max_idx = max(max_idx, i)
    if not entries:
        raise DataFileError(f"WAMIT {kind} QTF file has no data lines", file=str(path))
    n = _ndof(max_idx, n_dof, path)
    pers = sorted({e[0] for e in entries} | {e[1] for e in entries}, reverse=True)  # ascending omega
    heads = sorted({e[2] for e in entries} | {e[3] for e in entries})
    cp = {p: k for k, p in enumerate(pers)}
    ch = {h: k for k, h in enumerate(heads)}
    nw, nb = len(pers), len(heads)
    vals = np.zeros((nw, nw, nb, nb, n), complex)
    given = np.zeros((nw, nw, nb, nb, n), bool)
    line_of = {}
    for p1, p2, b1, b2, i, z, lineno in entries:
        key = (cp[p1], cp[p2], ch[b1], ch[b2], i - 1)
        vals[key] = z
        given[key] = True
        line_of[key] = lineno
    # mirror: (w2, w1, b2, b1)
    mv = np.transpose(vals, (1, 0, 3, 2, 4))
    mg = np.transpose(given, (1, 0, 3, 2, 4))
    mirror = np.conj(mv) if kind == "difference" else mv
    both = given & mg
    own = np.zeros((nw, nw, nb, nb, 1), bool)   # (w, w, b, b) is its own mirror
    for a in range(nw):
        for h in range(nb):
            own[a, a, h, h] = True
    both &= ~own
    mismatch = 0.0
    if np.any(both):
        scale = np.maximum(np.abs(vals).reshape(-1, n).max(axis=0), 1e-300)
        rel = np.where(both, np.abs(vals - mirror) / scale, 0.0)
        mismatch = float(rel.max())
        if mismatch > mirror_rtol:
            key = np.unravel_index(int(np.argmax(rel)), rel.shape)
            raise DataFileError(f"the {kind} QTF breaks its symmetry F{'-' if kind == 'difference' else '+'}"
                                f"(w2, w1, b2, b1) = {'conj ' if kind == 'difference' else ''}F(w1, w2, b1, b2)",
                                file=str(path), line=line_of.get(tuple(int(k) for k in key)),
                                value=f"relative mismatch {mismatch:.3g} (mode {key[4] + 1})",
                                expected=f"<= {mirror_rtol:g} of the largest |F| of that mode")
    fill = mg & ~given
    vals = np.where(fill, mirror, vals)
    present = (given | mg).any(axis=-1)
    scale = rho * g * _scale_vector(n, 1, ulen)
    return WamitQTF(omega=_period_to_omega(np.array(pers, float)), headings=np.deg2rad(np.array(heads, float)),
                    values=vals * scale, present=present, kind=kind, file=str(path), mirror_mismatch=mismatch)


def qtf_symmetry_error(qtf: WamitQTF) -> np.ndarray:
    """Per mode (n,): largest |F - mirror(F)| / max|F| over all entries (0 once the reader filled one
    triangle from the other); for a difference QTF also the largest |Im F(w, w, b, b)| / max|F| (the mean
    drift is real). Modes that a symmetric body does not load (sway, roll, yaw in head seas) hold only
    numerical noise, so their ratio is not small."""
    v = qtf.values
    n = v.shape[-1]
    mv = np.transpose(v, (1, 0, 3, 2, 4))
    mirror = np.conj(mv) if qtf.kind == "difference" else mv
    scale = np.maximum(np.abs(v).reshape(-1, n).max(axis=0), 1e-300)
    err = (np.abs(v - mirror).reshape(-1, n) / scale).max(axis=0)
    if qtf.kind == "difference":
        err = np.maximum(err, (np.abs(qtf.diagonal().imag).reshape(-1, n) / scale).max(axis=0))
    return err


def diagonal_vs_mean_drift(qtf: WamitQTF, omega, headings, D) -> np.ndarray:
    """Per mode (n,): largest |Re F-(w, w, b, b) - D(w, b)| / max|D| over the (w, b) both tables hold
    (frequencies matched to 1e-4 relative: WAMIT prints periods to 5-7 digits). D (n_w, n_b, n) from
    :func:`openfloat.io.wamit.read_wamit_drift` (.7/.8/.9) or :func:`read_wamit_out_drift`. Momentum (.8)
    and pressure-integration (.9, .12d) drift agree only to the accuracy of the panel solution."""
    if qtf.kind != "difference":
        raise DataFileError("only a difference QTF has the mean drift on its diagonal", file=qtf.file,
                            value=qtf.kind, expected="difference")
    omega = np.asarray(omega, float)
    headings = np.asarray(headings, float)
    D = np.asarray(D, float)
    diag = qtf.diagonal().real
    n = min(diag.shape[-1], D.shape[-1])
    err = np.zeros(n)
    scale = np.maximum(np.abs(D[..., :n]).reshape(-1, n).max(axis=0), 1e-300)
    for a, w in enumerate(qtf.omega):
        ka = np.flatnonzero(np.abs(omega - w) <= 1e-4 * w)
        if ka.size == 0:
            continue
        for h, b in enumerate(qtf.headings):
            kb = np.flatnonzero(np.abs(headings - b) <= 1e-6)
            if kb.size == 0:
                continue
            err = np.maximum(err, np.abs(diag[a, h, :n] - D[ka[0], kb[0], :n]) / scale)
    return err


def write_wamit_qtf(path, omega, headings, values, *, rho: float = RHO_DEFAULT, g: float = G_DEFAULT,
                    ulen: float = 1.0, triangle: bool = True) -> None:
    """Write a QTF (n_w, n_w, n_b, n_b, n) complex dimensional as a WAMIT .12d/.12s file; headings in rad.

    ``triangle``: only PER1 <= PER2 (w1 >= w2) rows, as WAMIT writes them; else both halves."""
    omega = np.asarray(omega, float)
    v = np.asarray(values, complex)
    n = v.shape[-1]
    vb = v / (rho * g * _scale_vector(n, 1, ulen))
    bd = np.rad2deg(np.asarray(headings, float))
    lines = []
    for a in np.argsort(omega):
        for b in np.argsort(omega):
            if triangle and omega[a] < omega[b]:
                continue
            p1, p2 = 2 * np.pi / omega[a], 2 * np.pi / omega[b]
            for h1 in range(bd.size):
                for h2 in range(bd.size):
                    for i in range(n):
                        z = vb[a, b, h1, h2, i]
                        lines.append(f"{p1:16.9E} {p2:16.9E} {bd[h1]:12.5E} {bd[h2]:12.5E} {i + 1:4d} "
                                     f"{abs(z):16.9E} {np.rad2deg(np.angle(z)):14.6E} {z.real:16.9E} "
                                     f"{z.imag:16.9E}")
    Path(path).write_text("\n".join(lines) + "\n")


_PERIOD = re.compile(r"^\s*Wave period \(sec\)\s*=\s*([-+0-9.Ee]+)")
_DRIFT = re.compile(r"DRIFT FORCES \(Pressure Integration\)")
_HEAD = re.compile(r"^\s*Wave Heading \(deg\)\s*:\s*([-+0-9.Ee]+)\s+([-+0-9.Ee]+)")


def read_wamit_out_drift(path, *, rho: float = RHO_DEFAULT, g: float = G_DEFAULT, ulen: float = 1.0,
                         n_dof: int = 6):
    """Mean drift (pressure integration) tables of a WAMIT ``.out`` log, unidirectional (BETA1 = BETA2).

    Each row ``I  Mod[F]  Pha[F] ...`` gives the nondimensional mean drift ``Mod cos(Pha)`` (the phase is
    0 or +-180 deg, printed to a degree); scaled like the drift files (m = 1 / 2). Returns
    ``(omega, headings, D)`` as :func:`openfloat.io.wamit.read_wamit_drift`."""
    path = Path(path)
    if not path.is_file():
        raise DataFileError("WAMIT .out file not found", file=str(path))
    rows = {}
    per = None
    state = 0  # 1: inside a drift block, before the heading; 2: reading rows
    head = None
    with open(path, encoding="utf-8", errors="replace") as fh:
        for lineno, raw in enumerate(fh, start=1):
            m = _PERIOD.match(raw)
            if m:
                per, state = float(m.group(1)), 0
                continue
            if _DRIFT.search(raw):
                state = 1
                continue
            if state == 1:
                m = _HEAD.match(raw)
                if m:
                    b1, b2 = float(m.group(1)), float(m.group(2))
                    head = b1 if abs(b1 - b2) < 1e-6 else None
                    state = 2
                continue
            if state == 2:
                parts = raw.split()
                if not parts or parts[0] == "I":
                    continue
                m = _HEAD.match(raw)
                if m:
                    b1, b2 = float(m.group(1)), float(m.group(2))
                    head = b1 if abs(b1 - b2) < 1e-6 else None
                    continue
                if not parts[0].isdigit():
                    state = 0
                    continue
                if per is None:
                    raise DataFileError("drift table before any 'Wave period' line", file=str(path), line=lineno)
                try:
                    i, mod, pha = int(parts[0]), float(parts[1]), float(parts[2])
                except (ValueError, IndexError):
                    raise DataFileError("malformed drift-force row", file=str(path), line=lineno,
                                        value=raw.strip(), expected="I Mod[F] Pha[F]") from None
                if head is not None and 1 <= i <= n_dof:
                    rows[(per, _heading_key(head), i)] = mod * np.cos(np.deg2rad(pha))
    if not rows:
        raise DataFileError("no mean-drift (pressure integration) tables found", file=str(path),
                            expected="'DRIFT FORCES (Pressure Integration)' blocks")
    pers = sorted({k[0] for k in rows}, reverse=True)
    heads = sorted({k[1] for k in rows})
    cp = {p: k for k, p in enumerate(pers)}
    ch = {h: k for k, h in enumerate(heads)}
    db = np.zeros((len(pers), len(heads), n_dof))
    for (p, h, i), val in rows.items():
        db[cp[p], ch[h], i - 1] = val
    D = db * (rho * g * _scale_vector(n_dof, 1, ulen))
    return _period_to_omega(np.array(pers)), np.deg2rad(np.array(heads)), D
