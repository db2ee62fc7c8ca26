"""Read OpenFAST input files with NREL's ``openfast_io``, cached by file content.

``openfast_io`` is the reference reader of OpenFAST decks, but importing it takes several
seconds (20 s on a loaded 2-core machine). The parsed result of each file is therefore cached as
JSON under ``$OPENFLOAT_CACHE`` (default ``~/.cache/openfloat/openfast``), keyed by the SHA-256
of the file's bytes and the reader name; the import happens only on a cache miss.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from openfloat.core.errors import DataFileError

_READERS = {
    # reader name -> (InputReader_OpenFAST method, key of fst_vt it fills)
    "ElastoDyn": ("read_ElastoDyn", "ElastoDyn"),
    "ElastoDynTower": ("read_ElastoDynTower", "ElastoDynTower"),
    "ElastoDynBlade": ("read_ElastoDynBlade", "ElastoDynBlade"),
    "HydroDyn": ("read_HydroDyn", "HydroDyn"),
    "MAP": ("read_MAP", "MAP"),
    "MoorDyn": ("read_MoorDyn", "MoorDyn"),
    "SeaState": ("read_SeaState", "SeaState"),
}


def cache_dir() -> Path:
    root = os.environ.get("OPENFLOAT_CACHE")
    base = Path(root) if root else Path.home() / ".cache" / "openfloat"
    return base / "openfast"


def _to_jsonable(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {str(k): _to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return {"__ndarray__": obj.tolist()}
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.floating,)):
        return float(obj)
    return obj


def _from_jsonable(obj: Any) -> Any:
    if isinstance(obj, dict):
        if set(obj) == {"__ndarray__"}:
            return np.array(obj["__ndarray__"])
        return {k: _from_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_from_jsonable(v) for v in obj]
    return obj


def read_openfast_file(path: str | Path, reader: str) -> dict:
    """Parsed content of an OpenFAST input file as openfast_io's ``fst_vt[reader]`` dict."""
    path = Path(path)
    if reader not in _READERS:
        raise ValueError(f"unknown OpenFAST reader {reader!r}")
    if not path.is_file():
        raise DataFileError("file not found", file=str(path), expected=f"an OpenFAST {reader} file")
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:32]
    cached = cache_dir() / f"{reader}_{digest}.json"
    if cached.is_file():
        try:
            return _from_jsonable(json.loads(cached.read_text()))
        except (OSError, ValueError):
            pass  # unreadable cache entry: parse again
    method, key = _READERS[reader]
    from openfast_io.FAST_reader import InputReader_OpenFAST  # slow import, on cache miss only

    rd = InputReader_OpenFAST()
    try:
        if reader == "ElastoDynBlade":
            getattr(rd, method)(str(path), 0)
        else:
            getattr(rd, method)(str(path))
    except Exception as exc:  # openfast_io raises bare exceptions on malformed files
        raise DataFileError(f"openfast_io could not read it: {exc}", file=str(path),
                            expected=f"an OpenFAST {reader} file") from None
    data = rd.fst_vt[key]
    if reader == "ElastoDynBlade" and isinstance(data, list):
        data = data[0]
    cached.parent.mkdir(parents=True, exist_ok=True)
    tmp = cached.with_suffix(f".tmp{os.getpid()}")
    tmp.write_text(json.dumps(_to_jsonable(data)))
    os.replace(tmp, cached)
    return data
