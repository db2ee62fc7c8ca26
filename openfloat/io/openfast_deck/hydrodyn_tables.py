"""Tables and matrices of a HydroDyn input file, read by their count key or section title.

HydroDyn's member input is a series of tables: a count line (``4   NJoints - ...``), a header of column
names, a units line, then that many rows. The columns are taken from the header by name, so the v3
layout (fewer columns: no MSecGeom, no Cb, no AxFDMod) and the v5 layout read alike. The 6x6 matrices
(AddCLin, AddBLin, AddBQuad) and the AddF0 vector start on the line of their key. Every error names
the file, the line, the key and what was expected; a NaN or a missing/extra column is an error, not a
traceback from numpy.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from openfloat.core.errors import DataFileError

from .context import ModuleFile
from .record import Source

_RULE = re.compile(r"^-(-|\s|[A-Za-z])")
_TRUE = {"true", "t"}
_FALSE = {"false", "f"}


@dataclass
class Row:
    """One table row: values by column name (as in the header) and the file line (1-based)."""

    values: dict
    line: int

    def __getitem__(self, col: str):
        return self.values[col]

    def get(self, col: str, default=None):
        return self.values.get(col, default)


@dataclass
class Table:
    title: str              # count key or section title
    header: list[str]
    rows: list[Row]
    line: int | None        # line of the count key / title

    def has(self, col: str) -> bool:
        return col in self.header


def _token(tok: str):
    """A table entry: float/int, True/False, or None if it is neither."""
    t = tok.strip().strip('"').strip("'")
    low = t.lower()
    if low in _TRUE:
        return True
    if low in _FALSE:
        return False
    try:
        v = float(t.replace("D", "E").replace("d", "e"))
    except ValueError:
        return None
    if re.match(r"^[+-]?\d+$", t):
        return int(t)
    return v


def _split(line: str) -> list[str]:
    return line.replace(",", " ").replace("\t", " ").split()


def _header(line: str) -> list[str]:
    cols = []
    for tok in _split(line):
        if tok.startswith("[") or tok.startswith("!") or tok.startswith("("):
            break
        cols.append(tok)
    return cols


def _row(mf: ModuleFile, idx: int, header: list[str], title: str) -> Row:
    """Parse line index ``idx`` (0-based) as a row of ``header``."""
    ln = idx + 1
    if idx >= len(mf.keys.lines):
        raise DataFileError(f"table '{title}' ends before all its rows", file=str(mf.path), line=ln,
                            key=title, expected=f"rows of {len(header)} columns ({' '.join(header)})")
    text = mf.keys.lines[idx].strip()
    toks = _split(text)
    vals = []
    for tok in toks:
        v = _token(tok)
        if v is None:
            break
        vals.append(v)
    expected = f"{len(header)} numbers ({' '.join(header)})"
    if len(vals) < len(header):
        bad = toks[len(vals)] if len(vals) < len(toks) else None
        msg = (f"entry '{bad}' of table '{title}' is not a number" if bad is not None
               else f"row of table '{title}' has {len(vals)} of {len(header)} columns")
        raise DataFileError(msg, file=str(mf.path), line=ln, key=title, value=text, expected=expected)
    if len(vals) > len(header):
        raise DataFileError(f"row of table '{title}' has {len(vals)} columns, its header names {len(header)}",
                            file=str(mf.path), line=ln, key=title, value=text, expected=expected)
    for col, v in zip(header, vals):
        if isinstance(v, float) and not math.isfinite(v):
            raise DataFileError(f"{col} is not finite in table '{title}'", file=str(mf.path), line=ln, key=col,
                                value=text, expected="a finite number")
    return Row(dict(zip(header, vals)), ln)


def counted_table(mf: ModuleFile, count_key: str) -> Table:
    """The table after ``count_key``'s line: header, units line, then ``count_key`` rows."""
    n = mf.get(count_key, int)
    ln = mf.keys.line_of(count_key)
    if n < 0:
        raise DataFileError("a table size cannot be negative", file=str(mf.path), line=ln, key=count_key, value=n,
                            expected=">= 0")
    header = _header(mf.keys.lines[ln]) if ln < len(mf.keys.lines) else []
    if n and not header:
        raise DataFileError(f"no column header after {count_key}", file=str(mf.path), line=ln + 1, key=count_key)
    rows = [_row(mf, ln + 2 + k, header, count_key) for k in range(n)]
    return Table(count_key, header, rows, ln)


def titled_row(mf: ModuleFile, *titles: str, exclude: tuple[str, ...] = ()) -> Table | None:
    """The one-row table after the first section rule containing all of ``titles`` (and none of
    ``exclude``), or None when the file has no such section."""
    lines = mf.keys.lines
    for i, line in enumerate(lines):
        s = line.strip()
        low = s.lower()
        if _RULE.match(s) and all(t.lower() in low for t in titles) and not any(e.lower() in low for e in exclude):
            header = _header(lines[i + 1]) if i + 1 < len(lines) else []
            name = " ".join(titles)
            return Table(name, header, [_row(mf, i + 3, header, name)], i + 1)
    return None


def key_matrix(mf: ModuleFile, key: str, n_rows: int, n_cols: int) -> tuple[list[list[float]], Source]:
    """A matrix whose first row is on ``key``'s line (values before the key), then ``n_rows - 1`` lines."""
    ln = mf.keys.line_of(key)
    if ln is None:
        raise DataFileError(f"key '{key}' not found", file=str(mf.path), key=key,
                            expected=f"a {n_rows} x {n_cols} matrix starting on the line of {key}")
    out = []
    for k in range(n_rows):
        idx = ln - 1 + k
        text = mf.keys.lines[idx].strip() if idx < len(mf.keys.lines) else ""
        vals = []
        for tok in _split(text):
            v = _token(tok)
            if v is None or isinstance(v, bool):
                break  # the key (first row) or a comment ends the row
            vals.append(float(v))
        expected = f"{n_rows} rows of {n_cols} numbers ({key}, row {k + 1})"
        if len(vals) != n_cols:
            raise DataFileError(f"{key} row {k + 1} has {len(vals)} of {n_cols} numbers", file=str(mf.path),
                                line=idx + 1, key=key, value=text, expected=expected)
        if not all(math.isfinite(v) for v in vals):
            raise DataFileError(f"{key} row {k + 1} has a value that is not finite", file=str(mf.path),
                                line=idx + 1, key=key, value=text, expected="finite numbers")
        out.append(vals)
    return out, Source(mf.path, ln, key)
