"""Key-based reader of OpenFAST text input files (ElastoDyn, ServoDyn, InflowWind, HydroDyn, .fst, ...).

Each ``value(s)  Key  - description`` line is stored under its key (case-insensitive, ``PreCone(1)``
== ``PreCone1``), with the line number, so a line added or removed by another OpenFAST version does
not shift the others; tables are located by their section title and their columns by the header
names. Errors name the file, key and line. It reads the v3 to v5 layouts alike, because it never
counts lines.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from openfloat.core.errors import DataFileError, did_you_mean

_NUM = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$")
_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\(\d+\))?$")
_RULE = re.compile(r"^-(-|\s|[A-Za-z])")  # a section rule, not a negative number
_LITERALS = {"true", "false", "t", "f", "default", "none", "unused"}


def openfast_path(name: str, relative_to: Path) -> Path:
    """A file name as written in an OpenFAST file located in folder ``relative_to``: quotes removed,
    Windows separators ('..\\Rotor\\x.dat') accepted, relative to that folder (as OpenFAST resolves it)."""
    import os
    from pathlib import PureWindowsPath

    raw = str(name).strip().strip('"').strip("'")
    p = Path(*PureWindowsPath(raw).parts) if "\\" in raw else Path(raw)
    if not p.is_absolute():
        p = Path(relative_to) / p
    p = Path(os.path.normpath(str(p)))
    if not p.exists():
        p = _case_insensitive(p)
    return p


def _case_insensitive(p: Path) -> Path:
    """``p`` found with a case-insensitive match of each missing component, as on Windows (where many
    OpenFAST decks are written: 'Cylinder_AeroDyn15.dat' naming 'Cylinder_Aerodyn15.dat'); a warning
    says so. Returns ``p`` unchanged when there is no unique match."""
    import warnings

    parts = p.parts
    cur = Path(parts[0])
    for i, part in enumerate(parts[1:], start=1):
        nxt = cur / part
        if not nxt.exists():
            try:
                hits = [c for c in cur.iterdir() if c.name.lower() == part.lower()]
            except OSError:
                return p
            if len(hits) != 1:
                return p
            nxt = hits[0]
        cur = nxt
    warnings.warn(f"{p} does not exist; using {cur} (names matched without regard to case, as on Windows)",
                  stacklevel=3)
    return cur


def _canon(key: str) -> str:
    """Canonical key: case-insensitive, 'PreCone(1)' == 'PreCone1'."""
    return key.replace("(", "").replace(")", "").lower()


def _convert(tok: str) -> Any:
    t = tok.strip().strip('"').strip("'")
    low = t.lower()
    if low in ("true", "t"):
        return True
    if low in ("false", "f"):
        return False
    if _NUM.match(t):
        v = float(t.replace("d", "e").replace("D", "e"))
        return int(v) if re.match(r"^[+-]?\d+$", t) else v
    return t


@dataclass
class KeyFile:
    """Key-based view of an OpenFAST text input file."""

    path: Path
    lines: list[str]
    values: dict[str, tuple[list[Any], int, str]]  # canon -> (values, line number, key as written)

    @classmethod
    def read(cls, path) -> "KeyFile":
        path = Path(path)
        try:
            text = path.read_text(errors="replace")
        except OSError as exc:
            raise DataFileError(f"cannot read OpenFAST input file: {exc.strerror}", file=str(path)) from None
        lines = text.splitlines()
        values: dict[str, tuple[list[Any], int, str]] = {}
        for ln, line in enumerate(lines, start=1):
            s = line.strip()
            if ln <= 2 or not s or s.startswith("!") or s.startswith("=") or _RULE.match(s):
                continue  # the first two lines are a banner and a free title
            try:
                toks = shlex.split(s.replace(",", " "), posix=True)
            except ValueError:
                toks = s.replace(",", " ").split()
            for i, tok in enumerate(toks):
                if i == 0:
                    continue
                if _KEY.match(tok) and tok.lower() not in _LITERALS:
                    key = tok
                    vals = [_convert(t) for t in toks[:i]]
                    values.setdefault(_canon(key), (vals, ln, key))
                    break
                if not (_NUM.match(tok) or tok.lower() in _LITERALS):
                    break  # a word that is not a key (e.g. inside a table header): stop
        return cls(path, lines, values)

    def has(self, key: str) -> bool:
        return _canon(key) in self.values

    def line_of(self, key: str) -> int | None:
        item = self.values.get(_canon(key))
        return item[1] if item else None

    def get(self, key: str, kind=float, default=...):
        item = self.values.get(_canon(key))
        if item is None:
            if default is not ...:
                return default
            known = [v[2] for v in self.values.values()]
            raise DataFileError(f"key '{key}' not found{did_you_mean(key, known)}",
                                file=str(self.path), key=key)
        vals, ln, _ = item
        if not vals:
            raise DataFileError("no value before the key", file=str(self.path), key=key, line=ln)
        v = vals[0]
        if kind is float:
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                if isinstance(v, str) and v.lower() == "default" and default is not ...:
                    return default
                raise DataFileError("expected a number", file=str(self.path), key=key, line=ln,
                                    value=v, expected="a real number")
            return float(v)
        if kind is int:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or float(v) != int(v):
                raise DataFileError("expected an integer", file=str(self.path), key=key, line=ln,
                                    value=v, expected="an integer")
            return int(v)
        if kind is bool:
            if not isinstance(v, bool):
                raise DataFileError("expected a flag", file=str(self.path), key=key, line=ln,
                                    value=v, expected="True or False")
            return v
        if kind is str:
            return str(v)
        if kind is list:
            return vals
        raise TypeError(kind)

    def table(self, title: str, n_rows: int, required: tuple[str, ...]) -> tuple[dict, int]:
        """Table after the section line containing ``title``: a header of column names, a units
        line, then ``n_rows`` numeric rows. Returns ({column: array}, first data line)."""
        start = None
        for i, line in enumerate(self.lines):
            if _RULE.match(line.strip()) and title.lower() in line.lower():
                start = i
                break
        if start is None:
            raise DataFileError(f"section '{title}' not found", file=str(self.path), key=title)
        header = self.lines[start + 1].split()
        first = start + 3  # 0-based index of first data line
        rows = []
        for k in range(n_rows):
            idx = first + k
            if idx >= len(self.lines):
                raise DataFileError(f"table '{title}' ends after {k} of {n_rows} rows",
                                    file=str(self.path), line=idx, key=title)
            toks = self.lines[idx].split()
            try:
                vals = [float(t.replace("D", "E").replace("d", "e")) for t in toks[:len(header)]]
            except ValueError:
                raise DataFileError(f"non-numeric entry in table '{title}'", file=str(self.path),
                                    line=idx + 1, value=self.lines[idx].strip(),
                                    expected=f"{len(header)} numbers ({' '.join(header)})") from None
            if len(vals) < len(header):
                raise DataFileError(f"row of table '{title}' has {len(vals)} of {len(header)} columns",
                                    file=str(self.path), line=idx + 1, value=self.lines[idx].strip())
            rows.append(vals)
        arr = np.array(rows, float).reshape(n_rows, len(header))
        cols = {h: arr[:, j] for j, h in enumerate(header)}
        canon = {h.lower(): h for h in header}
        for r in required:
            if r.lower() not in canon:
                raise DataFileError(f"table '{title}' lacks column '{r}'", file=str(self.path),
                                    line=start + 2, value=header, expected=", ".join(required))
        return {r: cols[canon[r.lower()]] for r in header}, first + 1
