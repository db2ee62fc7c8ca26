"""ROSCO controller files: locate ``libdiscon`` and the reference ``DISCON.IN``; read/patch DISCON.IN.

The ``rosco`` package is found with ``importlib.util.find_spec`` only (its code is never imported),
so ``import openfloat`` stays free of it. Environment overrides: ``OPENFLOAT_DISCON_LIB`` (path of
a DISCON shared library) and ``OPENFLOAT_ROSCO_EXAMPLES`` (folder holding ``Test_Cases``).

DISCON.IN format (ROSCO): one parameter per line, ``<value(s)>   ! <Key> - description``; values
are numbers (possibly several, whitespace separated) or quoted strings; lines starting with ``!``
are comments/section headers.
"""

from __future__ import annotations

import importlib.util
import os
import re
import sys
from pathlib import Path

from openfloat.core.errors import DataFileError, DeckError

__all__ = ["rosco_package_dir", "find_rosco_library", "find_rosco_test_case", "read_discon_in",
           "patch_discon_in"]

_LIB_NAMES = {"linux": "libdiscon.so", "darwin": "libdiscon.dylib", "win32": "libdiscon.dll"}


def rosco_package_dir() -> Path | None:
    """Folder of the installed ``rosco`` package, or None (the package is not imported)."""
    spec = importlib.util.find_spec("rosco")
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(list(spec.submodule_search_locations)[0])


def find_rosco_library() -> Path:
    """Path of ROSCO's compiled DISCON library (``rosco/lib/libdiscon.*``)."""
    env = os.environ.get("OPENFLOAT_DISCON_LIB")
    if env:
        p = Path(env).expanduser()
        if not p.is_file():
            raise DeckError("DISCON library given by OPENFLOAT_DISCON_LIB does not exist", file=str(p),
                            key="OPENFLOAT_DISCON_LIB")
        return p.resolve()
    pkg = rosco_package_dir()
    if pkg is None:
        raise DeckError("the rosco package is not installed; install openfloat[turbines] or give the "
                        "DISCON library path explicitly", key="controller.library")
    name = _LIB_NAMES.get(sys.platform, "libdiscon.so")
    for cand in (pkg / "lib" / name, *sorted(pkg.glob(f"**/{name}"))):
        if cand.is_file():
            return cand.resolve()
    raise DeckError(f"{name} not found inside the rosco package", file=str(pkg), key="controller.library")


def find_rosco_test_case(turbine: str = "NREL-5MW", filename: str = "DISCON.IN") -> Path:
    """A file of ROSCO's Examples/Test_Cases/<turbine> (shipped next to the rosco package)."""
    roots = []
    env = os.environ.get("OPENFLOAT_ROSCO_EXAMPLES")
    if env:
        roots.append(Path(env).expanduser())
    pkg = rosco_package_dir()
    if pkg is not None:
        roots += [pkg.parent / "Examples", pkg / "Examples", pkg.parent.parent / "Examples"]
    for root in roots:
        for base in (root / "Test_Cases", root):
            cand = base / turbine / filename
            if cand.is_file():
                return cand.resolve()
    raise DeckError(f"ROSCO test case '{turbine}/{filename}' not found", key="controller.infile",
                    value=[str(r) for r in roots], expected="rosco installed with its Examples")


def _parse_value(text: str):
    text = text.strip()
    if text.startswith('"'):
        end = text.find('"', 1)
        return text[1:end] if end > 0 else text[1:]
    vals = []
    for tok in text.split():
        try:
            vals.append(int(tok))
        except ValueError:
            try:
                vals.append(float(tok))
            except ValueError:
                vals.append(tok)
    if len(vals) == 1:
        return vals[0]
    return vals


_KEY_RE = re.compile(r"!\s*([A-Za-z_][A-Za-z0-9_]*)")


def read_discon_in(path) -> dict:
    """Parameters of a ROSCO DISCON.IN as {key: value} (numbers, lists of numbers or strings)."""
    path = Path(path)
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError as exc:
        raise DataFileError(f"cannot read DISCON input file: {exc}", file=str(path)) from None
    out: dict = {}
    for line in lines:
        s = line.strip()
        if not s or s.startswith("!") or "!" not in s:
            continue
        value, _, comment = s.partition("!")
        m = _KEY_RE.match("!" + comment)
        if not m or not value.strip():
            continue
        out[m.group(1)] = _parse_value(value)
    if not out:
        raise DataFileError("no 'value ! Key' lines found; not a DISCON.IN file", file=str(path))
    return out


def _format_value(v) -> str:
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, (list, tuple)):
        return "   ".join(_format_value(x) for x in v)
    if isinstance(v, bool):
        return str(int(v))
    return repr(v) if isinstance(v, float) else str(v)


def patch_discon_in(src, dst, overrides: dict, *, absolute_paths: bool = True, additions: dict | None = None) -> Path:
    """Write a copy of DISCON.IN ``src`` to ``dst`` with the values of ``overrides`` replaced and the keys
    of ``additions`` (absent from ``src``) appended (ROSCO finds its inputs by name, not by line).

    With ``absolute_paths`` the file names it references (PerfFileName, OL_Filename, ...) are made
    absolute relative to ``src``'s folder, so the copy works from any folder. Unknown keys raise.
    """
    src = Path(src)
    dst = Path(dst)
    params = read_discon_in(src)
    for k in overrides:
        if k not in params:
            from openfloat.core.errors import did_you_mean
            raise DeckError(f"unknown DISCON.IN key '{k}'{did_you_mean(k, params)}", file=str(src), key=k)
    out_lines = []
    for line in src.read_text(errors="replace").splitlines():
        s = line.strip()
        if s and not s.startswith("!") and "!" in s:
            value, _, comment = line.partition("!")
            m = _KEY_RE.match("!" + comment)
            if m:
                key = m.group(1)
                new = None
                if key in overrides:
                    new = _format_value(overrides[key])
                elif absolute_paths and value.strip().startswith('"'):
                    name = _parse_value(value)
                    if name and name not in ("unused", "none", "DISCON") and not Path(name).is_absolute() \
                            and (src.parent / name).exists():
                        new = _format_value(str((src.parent / name).resolve()))
                if new is not None:
                    line = f"{new:<19} ! {comment.strip()}"
        out_lines.append(line)
    if additions:
        out_lines.append("!------- added by openfloat (inputs of the installed ROSCO absent from the file) -------")
        for key, v in additions.items():
            out_lines.append(f"{_format_value(v):<19} ! {key} - added by openfloat")
    dst.write_text("\n".join(out_lines) + "\n")
    return dst
