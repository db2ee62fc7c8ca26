"""Where reference data live.

Reference data (WAMIT outputs, OpenFAST decks of the reference systems) are never copied
into the repository. They are found through a data path: the environment variable
``OPENFLOAT_REFERENCE`` if set, else ``../shared/reference`` next to the project root.

What the repository owns and an installed package ships (the validation case folders and the
examples) is found by :func:`shipped_path`: the checkout's folder when running from a checkout,
else the copy in the package (``openfloat/_shipped/``, written by setup.py at build time).
"""

from __future__ import annotations

import os
from pathlib import Path

ENV_VAR = "OPENFLOAT_REFERENCE"
PROJECT_ROOT = Path(__file__).resolve().parents[2]


def reference_root() -> Path:
    """Root folder of the reference data (may not exist)."""
    env = os.environ.get(ENV_VAR)
    if env:
        return Path(env).expanduser().resolve()
    return (PROJECT_ROOT.parent / "shared" / "reference").resolve()


def reference_path(*parts: str) -> Path:
    """Path of a file or folder below the reference root."""
    return reference_root().joinpath(*parts)


def reference_available(*parts: str) -> bool:
    return reference_path(*parts).exists()


SHIPPED_DIR = Path(__file__).resolve().parents[1] / "_shipped"


def running_from_checkout() -> bool:
    """True when openfloat is imported from a source checkout (pyproject.toml next to the package)."""
    return (PROJECT_ROOT / "pyproject.toml").is_file() and (PROJECT_ROOT / "openfloat").is_dir()


def shipped_path(name: str) -> Path:
    """Folder ``validation`` or ``examples``: the checkout's, else the installed package's copy."""
    if running_from_checkout() and (PROJECT_ROOT / name).is_dir():
        return PROJECT_ROOT / name
    return SHIPPED_DIR / name


def reference_hint(text: str) -> str | None:
    """A hint for an error message that names a missing path below the reference root (None otherwise)."""
    root = str(reference_root())
    if root not in text:
        return None
    how = f"${ENV_VAR} = {os.environ[ENV_VAR]}" if os.environ.get(ENV_VAR) else f"default {root}, ${ENV_VAR} unset"
    return (f"reference data (WAMIT files, OpenFAST decks of the validation systems) are not part of the openfloat "
            f"package; they are read from the data path ({how}): set ${ENV_VAR} to the folder that holds them")
