"""``openfloat examples [DIR] [--force]``: list the example decks shipped with openfloat, or copy them
(with the validation case folders their campaigns build on) to DIR/examples and DIR/validation,
so an installed package (not only a checkout) can run them: ``openfloat run DIR/examples/<deck>``."""

from __future__ import annotations

import shutil
from pathlib import Path

from openfloat.core.errors import DeckError
from openfloat.core.paths import shipped_path

FOLDERS = ("examples", "validation")


def _files(root: Path):
    return sorted(p for p in root.rglob("*") if p.is_file() and not any(
        part.startswith((".", "__")) for part in p.relative_to(root).parts))


def cmd_examples(args) -> int:
    src = shipped_path("examples")
    if not src.is_dir():
        raise DeckError("the examples are not installed with this openfloat", file=str(src),
                        expected="a checkout or a wheel built by setup.py (openfloat/_shipped/examples)")
    if args.dir is None:
        for p in _files(src):
            if p.suffix in (".yaml", ".py"):
                print(p.relative_to(src).as_posix())
        print(f"(in {src}; `openfloat examples DIR` copies them to DIR/examples)")
        return 0
    dest = Path(args.dir)
    for name in FOLDERS:
        target = dest / name
        if target.exists() and not args.force:
            raise DeckError("destination exists (use --force to overwrite)", file=str(target), key="DIR",
                            value=str(dest), expected="a new folder")
    n = 0
    for name in FOLDERS:
        root = shipped_path(name)
        for p in _files(root):
            out = dest / name / p.relative_to(root)
            out.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(p, out)
            n += 1
    print(f"copied {n} files to {dest / 'examples'} and {dest / 'validation'} "
          f"(run one with: openfloat run {dest / 'examples' / 'nrel5mw_land_structure.yaml'} -o out)")
    return 0


def register(subparsers) -> None:
    p = subparsers.add_parser("examples", help="list the shipped example decks or copy them to a folder")
    p.add_argument("dir", nargs="?", default=None, help="copy the examples (and validation cases) into this folder")
    p.add_argument("--force", action="store_true", help="overwrite DIR/examples and DIR/validation")
    p.set_defaults(func=cmd_examples)
