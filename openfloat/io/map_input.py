"""Reader of MAP++ input files into :class:`openfloat.modules.mooring.line_types.MooringSpec`.

Sections: ``LINE DICTIONARY`` (LineType Diam MassDenInAir EA CB CIntDamp Ca Cdn Cdt),
``NODE PROPERTIES`` (ID Attachment X Y Z M B FX FY FZ; Attachment fix / vessel / connect; ``depth`` for
Z means the seabed; ``#`` marks values MAP solves for, optionally followed by an initial guess),
``LINE PROPERTIES`` (ID LineType UnstrLen NodeAnch NodeFair Flags) and ``SOLVER OPTIONS``.
The ``repeat a1 a2 ...`` option replicates every node and line turned about the z axis by each angle
[deg] CLOCKWISE seen from above, as MAP++ does (:func:`~openfloat.modules.mooring.line_types.repeat_about_z`).
The water depth is not in a MAP file (OpenFAST passes HydroDyn's), so it is an argument.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path


from openfloat.core.errors import DeckError
from openfloat.modules.mooring.line_types import MooringSpec, repeat_about_z

from .moordyn_input import _read_lines, _read_points, _read_types, split_sections


def read_map_input(path, *, depth: float, rho: float = 1025.0, g: float = 9.80665,
                   n_segments: int = 20) -> MooringSpec:
    """Read a MAP++ input file.  depth [m] is the water depth (seabed at z = -depth); n_segments is used
    if the lines are later discretised for the lumped-mass model."""
    file = str(path)
    if not depth or depth <= 0:
        raise DeckError("water depth must be positive", file=file, key="depth", value=depth)
    sec = split_sections(Path(path))
    for need in ("line_types", "points", "lines"):
        if need not in sec:
            raise DeckError(f"missing section {need.replace('_', ' ').upper()}", file=file)
    types = _read_types(sec["line_types"], file=file)
    points = _read_points(sec["points"], file=file, depth=depth)
    lines = [replace(ln, n_segments=n_segments) for ln in _read_lines(sec["lines"], file=file)]
    options: dict = {}
    repeats: list[float] = []
    rows = sec.get("options", [])
    for lineno, t in rows:
        word = t[0].lower()
        if word in ("option", "(-)"):
            continue
        if word == "repeat":
            try:
                repeats = [float(x) for x in t[1:]]
            except ValueError:
                raise DeckError("repeat angles must be numbers [deg]", file=file, line=lineno,
                                key="repeat", value=" ".join(t)) from None
        else:
            options[word] = t[1:] if len(t) > 1 else True
    if repeats:
        points, lines = repeat_about_z(points, lines, repeats)
        options["repeat"] = repeats
    spec = MooringSpec(line_types=types, points=tuple(points), lines=tuple(lines), depth=float(depth), rho=rho,
                       g=g, options=options, source=file)
    return spec.validate()
