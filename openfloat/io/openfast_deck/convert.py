"""``openfloat convert CASE.fst -o DIR``: the imported deck written as YAML, every value commented with its
OpenFAST source (file:line key), plus the list of inputs not carried over and why.

Values are written with YAML's own scalar formatting (floats as ``repr``), so the written deck
validates to exactly the dict the importer built and runs to bit-identical channels.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .fst import ImportedDeck

_ORDER = ("openfloat", "name", "description", "simulation", "environment", "structure", "inflow", "aero",
          "servo", "hydro", "mooring", "outputs")


def _scalar(v: Any) -> str:
    text = yaml.safe_dump(v, default_flow_style=True, width=10_000).strip()
    if text.endswith("\n..."):
        text = text[: -len("\n...")]
    if text.endswith("..."):
        text = text[:-3].rstrip()
    return text


def _is_leaf(v: Any) -> bool:
    if isinstance(v, dict):
        return False
    if isinstance(v, list):
        return all(not isinstance(x, dict) for x in v)
    return True


def _lines(node: dict, prefix: str, indent: int, imp: ImportedDeck, out: list[str]) -> None:
    pad = " " * indent
    keys = list(node)
    if not prefix:
        keys = [k for k in _ORDER if k in node] + [k for k in node if k not in _ORDER]
    for key in keys:
        value = node[key]
        path = f"{prefix}.{key}" if prefix else key
        if _is_leaf(value):
            src = imp.record.sources.get(path)
            comment = f"  # {src}" if src is not None else ""
            out.append(f"{pad}{key}: {_scalar(value)}{comment}")
        elif isinstance(value, dict):
            src = imp.record.sources.get(path)
            out.append(f"{pad}{key}:" + (f"  # {src}" if src is not None else ""))
            _lines(value, path, indent + 2, imp, out)
        else:                                   # list of mappings
            out.append(f"{pad}{key}:")
            for i, item in enumerate(value):
                ipath = f"{path}[{i}]"
                src = imp.record.sources.get(ipath)
                out.append(f"{pad}  -" + (f"  # {src}" if src is not None else ""))
                if isinstance(item, dict):
                    _lines(item, ipath, indent + 4, imp, out)
                else:
                    out.append(f"{pad}    {_scalar(item)}")


def deck_yaml(imp: ImportedDeck) -> str:
    """The imported deck as commented YAML text."""
    out = [f"# openfloat deck imported from the OpenFAST deck {imp.fst}",
           "# by `openfloat convert`; each value names its source (file:line OpenFAST key).",
           "# Inputs that were read but not carried over are listed at the end (and in not_carried_over.txt)."]
    for m in imp.record.substitutions:
        out.append(f"# substitution: {m}")
    _lines(imp.raw, "", 0, imp, out)
    if imp.record.dropped or imp.record.notes:
        out.append("")
        out.append("# ---- not carried over ----")
        for d in imp.record.dropped:
            out.append(f"# {d}")
        for n in imp.record.notes:
            out.append(f"# note: {n}")
    return "\n".join(out) + "\n"


def not_carried_over_text(imp: ImportedDeck) -> str:
    rows = [f"Inputs of {imp.fst} and its module files that openfloat read but did not carry over:", ""]
    rows += [f"- {d}" + ("" if d.significant else "  [no effect on results]") for d in imp.record.dropped]
    if imp.record.notes:
        rows += ["", "Notes:"] + [f"- {n}" for n in imp.record.notes]
    if imp.record.substitutions:
        rows += ["", "Substitutions:"] + [f"- {m}" for m in imp.record.substitutions]
    return "\n".join(rows) + "\n"


def convert(imp: ImportedDeck, outdir: str | Path) -> Path:
    """Write DIR/<stem>.yaml and DIR/not_carried_over.txt; returns the deck path."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    deck_file = outdir / f"{imp.fst.stem}.yaml"
    deck_file.write_text(deck_yaml(imp))
    (outdir / "not_carried_over.txt").write_text(not_carried_over_text(imp))
    return deck_file
