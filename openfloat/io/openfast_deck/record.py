"""What an OpenFAST import carried over, from where, and what it left out.

Every value the importer puts into the deck dict is recorded with its :class:`Source` (file, line,
OpenFAST key), so ``openfloat convert`` can comment each YAML value with where it came from and a
schema error on an imported deck can name the OpenFAST file and line instead of a YAML that does not
exist. Inputs that have no counterpart (or that openfloat deliberately does not use) are recorded
as :class:`Dropped` with the reason; substitutions the run must announce (a DLL placeholder
resolved to ROSCO's library, Newman's approximation instead of a full QTF) as ``substitutions``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from openfloat.core.errors import DeckError

_INDEX = re.compile(r"^(.*)\[(\d+)\]$")


@dataclass(frozen=True)
class Source:
    """Where a value came from: an OpenFAST file, its line (1-based, None = whole file) and key."""

    file: Path
    line: int | None
    key: str

    def __str__(self) -> str:
        at = f":{self.line}" if self.line else ""
        return f"{self.file.name}{at} {self.key}"


@dataclass(frozen=True)
class Dropped:
    """An input read but not carried over, and why."""

    source: Source
    value: Any
    reason: str
    significant: bool = True      # False: no effect on results (echo, output format, solver settings)

    def __str__(self) -> str:
        shown = repr(self.value)
        if len(shown) > 60:
            shown = shown[:57] + "..."
        return f"{self.source} = {shown}: {self.reason}"


class UnsupportedInput(DeckError):
    """An OpenFAST input openfloat cannot run: names the file, line, key, value and what is supported."""

    def __init__(self, source: Source, value: Any, supported: str, message: str = "not supported") -> None:
        super().__init__(message, file=str(source.file), key=source.key, line=source.line, value=value,
                         expected=supported)


@dataclass
class ImportRecord:
    """Provenance of an imported deck: deck key path -> Source, plus what was dropped or substituted."""

    sources: dict[str, Source] = field(default_factory=dict)
    dropped: list[Dropped] = field(default_factory=list)
    substitutions: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def put(self, deck: dict, path: str, value: Any, source: Source | None) -> Any:
        """Set ``deck[path]`` (dotted, ``a.b[2].c`` indexes lists) to ``value`` and record its source."""
        parts = path.split(".")
        node = deck
        for part in parts[:-1]:
            node = _child(node, part)
        last = parts[-1]
        m = _INDEX.match(last)
        if m:
            seq = node.setdefault(m.group(1), [])
            i = int(m.group(2))
            while len(seq) <= i:
                seq.append(None)
            seq[i] = value
        else:
            node[last] = value
        if source is not None:
            self.sources[path] = source
        return value

    def drop(self, source: Source, value: Any, reason: str, *, significant: bool = True) -> None:
        """Record an input that is not carried over; ``significant=False`` for inputs without effect
        on the results (printed by convert only)."""
        self.dropped.append(Dropped(source, value, reason, significant))

    def substitute(self, message: str) -> None:
        self.substitutions.append(message)

    def note(self, message: str) -> None:
        self.notes.append(message)

    def source_of(self, path: str) -> Source | None:
        """Source of a deck key path or of its nearest recorded parent (for error messages)."""
        k = path
        while k:
            if k in self.sources:
                return self.sources[k]
            if k.endswith("]"):
                k = k[: k.rindex("[")]
            else:
                k = k.rsplit(".", 1)[0] if "." in k else ""
        return None


def _child(node: dict, part: str) -> dict:
    m = _INDEX.match(part)
    if m:
        seq = node.setdefault(m.group(1), [])
        i = int(m.group(2))
        while len(seq) <= i:
            seq.append({})
        if seq[i] is None:
            seq[i] = {}
        return seq[i]
    return node.setdefault(part, {})
