"""Layering rules of docs/developer/architecture_as_built.md, enforced on the source tree."""

import ast
from pathlib import Path

PKG = Path(__file__).resolve().parents[2] / "openfloat"


def _imports(path: Path, top_level_only: bool = False) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    nodes = tree.body if top_level_only else ast.walk(tree)
    for node in nodes:
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return {n for n in names if n == "openfloat" or n.startswith("openfloat.")}


def test_core_imports_nothing_else_of_openfloat():
    for f in (PKG / "core").rglob("*.py"):
        bad = [n for n in _imports(f) if not n.startswith("openfloat.core")]
        assert not bad, f"{f}: {bad}"


def test_modules_import_only_core_and_themselves():
    """Physics imports core and its own package; component files (WAMIT, ElastoDyn, MoorDyn...) are
    read through openfloat.io readers imported lazily inside init, never at import time."""
    for mod_dir in (PKG / "modules").iterdir():
        if not mod_dir.is_dir():
            continue
        own = f"openfloat.modules.{mod_dir.name}"
        for f in mod_dir.rglob("*.py"):
            allowed = ("openfloat.core", own)
            bad = [n for n in _imports(f) if not (n.startswith(allowed) or n == "openfloat"
                                                   or n.startswith("openfloat.io."))]
            assert not bad, f"{f}: imports {bad}"
            eager_io = [n for n in _imports(f, top_level_only=True) if n.startswith("openfloat.io")]
            assert not eager_io, f"{f}: imports {eager_io} at import time (import readers inside init)"


def test_glue_reaches_modules_only_through_the_registry():
    for f in (PKG / "glue").rglob("*.py"):
        bad = [n for n in _imports(f) if n.startswith("openfloat.modules")]
        assert not bad, f"{f}: {bad} (use openfloat.glue.registry)"
        eager_io = [n for n in _imports(f, top_level_only=True) if n.startswith("openfloat.io")]
        assert not eager_io, f"{f}: imports {eager_io} at import time"


def test_only_the_cli_reaches_the_command_wrappers():
    """openfloat/commands/* are thin CLI wrappers over analysis/ and modules/: nothing below the CLI
    (analysis, campaign, glue, io, modules, core, the Python API) imports them or openfloat.cli."""
    for f in PKG.rglob("*.py"):
        rel = f.relative_to(PKG).as_posix()
        if rel == "cli.py" or rel.startswith("commands/"):
            continue
        bad = [n for n in _imports(f) if n.startswith(("openfloat.commands", "openfloat.cli"))]
        assert not bad, f"{f}: imports {bad} (move the code it needs below the CLI, e.g. into openfloat/analysis)"


def test_import_openfloat_is_light():
    import subprocess
    import sys

    code = ("import sys, openfloat, openfloat.cli, openfloat.simulation;"
            "heavy = [m for m in ('rosco', 'wisdem', 'moorpy', 'moordyn', 'capytaine', 'openfast_io', 'dask')"
            " if m in sys.modules]; print(','.join(heavy))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "", f"import openfloat pulled in: {out}"
