"""Build hook (metadata are in pyproject.toml): ships the project's validation cases and examples as
package data, in ``openfloat/_shipped/{validation,examples}`` of the wheel (found at run time by
:func:`openfloat.core.paths.shipped_path`). Reference data (WAMIT files, OpenFAST decks) and the
published figures are not shipped: they stay behind the data path ($OPENFLOAT_REFERENCE)."""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

SHIPPED = ("validation", "examples")
SUFFIXES = {".yaml", ".yml", ".md", ".py", ".txt", ".csv"}


def shipped_files(root: Path):
    """(source, relative path) of the files of the shipped folders (no hidden folders, caches, outputs)."""
    for name in SHIPPED:
        base = root / name
        for p in sorted(base.rglob("*")):
            rel = p.relative_to(root)
            if not p.is_file() or p.suffix.lower() not in SUFFIXES:
                continue
            if any(part.startswith((".", "__")) or part in ("out", "runs") for part in rel.parts[:-1]):
                continue
            yield p, rel


class BuildPyWithCases(build_py):
    def run(self):
        super().run()
        root = Path(__file__).resolve().parent
        for src, rel in shipped_files(root):
            dst = Path(self.build_lib) / "openfloat" / "_shipped" / rel
            dst.parent.mkdir(parents=True, exist_ok=True)
            self.copy_file(str(src), str(dst))


setup(cmdclass={"build_py": BuildPyWithCases})
