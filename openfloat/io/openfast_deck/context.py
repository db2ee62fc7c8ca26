"""Shared state of one OpenFAST import: the .fst's environment, path resolution, value sources.

Paths in OpenFAST files are relative to the file that names them (not to the .fst), may be quoted,
and in decks written on Windows use backslashes; :func:`openfloat.io.openfast_keyfile.openfast_path`
handles all three (and names whose case differs from the file's).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from openfloat.core.errors import DataFileError
from openfloat.io.openfast_keyfile import KeyFile, _canon, openfast_path

from .record import ImportRecord, Source, UnsupportedInput

UNUSED_NAMES = {"", "unused", "none", "null"}


def is_unused(name: Any) -> bool:
    """True for the file names OpenFAST treats as 'no file' ("unused", "none", "")."""
    return name is None or str(name).strip().strip('"').strip("'").lower() in UNUSED_NAMES


@dataclass
class ModuleFile:
    """An OpenFAST module input file read by keys, with helpers that record where values come from."""

    path: Path
    keys: KeyFile
    label: str                    # "ElastoDyn", "HydroDyn", ...

    @classmethod
    def read(cls, path: Path, label: str, named_by: Source | None = None) -> "ModuleFile":
        if not path.is_file():
            if named_by is not None:
                raise DataFileError(f"{label} file not found: {path}", file=str(named_by.file),
                                    key=named_by.key, line=named_by.line, value=str(path),
                                    expected=f"an existing {label} input file")
            raise DataFileError(f"{label} file not found", file=str(path))
        return cls(path, KeyFile.read(path), label)

    @property
    def dir(self) -> Path:
        return self.path.parent

    def src(self, key: str) -> Source:
        return Source(self.path, self.keys.line_of(key), key)

    def has(self, key: str) -> bool:
        return self.keys.has(key)

    def get(self, key: str, kind=float, default=...):
        return self.keys.get(key, kind, default)

    def raw(self, key: str) -> Any:
        """The first token before ``key`` as read (number, bool or string), None if absent."""
        item = self.keys.values.get(_canon(key))
        if item is None or not item[0]:
            return None
        return item[0][0]

    def number(self, key: str, default=None):
        """Numeric value of ``key`` as a float; ``default`` when the key is absent or "DEFAULT"; anything
        else that is not a number is a DataFileError naming file, key, line and value."""
        if not self.has(key):
            return default
        v = self.raw(key)
        if isinstance(v, str) and v.lower() == "default":
            return default
        return self.keys.get(key, float)

    def path_of(self, key: str) -> Path | None:
        """The file named by ``key``, resolved relative to this file; None for 'unused'/'none'."""
        name = self.raw(key)
        if is_unused(name):
            return None
        return openfast_path(str(name), self.dir)

    def unsupported(self, key: str, value: Any, supported: str, message: str = "not supported") -> UnsupportedInput:
        return UnsupportedInput(self.src(key), value, supported, message)


@dataclass
class FstContext:
    """The .fst file, its environment and the record every module mapper writes to."""

    fst: ModuleFile
    record: ImportRecord = field(default_factory=ImportRecord)
    gravity: float = 9.80665
    air_density: float = 1.225
    water_density: float = 1025.0
    water_depth: float = 200.0
    msl2swl: float = 0.0
    dt: float = 0.0
    t_max: float = 0.0
    options: dict = field(default_factory=dict)   # command-line choices (e.g. second_order)
