"""openfloat as an installed package, not a checkout (issue 18 item 9): the wheel is built from a copy
of the sources, installed without dependencies into a fresh virtual environment outside the
checkout (``--system-site-packages``: numpy, scipy, numba, rosco come from the test environment),
and its ``openfloat validate nrel5mw_land`` and ``openfloat run`` of a shipped example work there.
The validation cases and examples are package data; the published figures and the reference data
stay behind the data path, with a message naming what is missing and $OPENFLOAT_REFERENCE.
Slow (about 2 minutes): the numba kernels of the installed copy compile once."""

import importlib.util
import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from openfloat.core.paths import PROJECT_ROOT, reference_root

pytestmark = [pytest.mark.slow, pytest.mark.turbines]

SOURCES = ("openfloat", "validation", "examples", "pyproject.toml", "setup.py", "MANIFEST.in", "README.md")


def _env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "OPENFLOAT_REFERENCE", "OPENFLOAT_PUBLISHED")}
    env.update({k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")})
    env.update(extra)
    return env


def _sh(args, cwd, **env):
    return subprocess.run([str(a) for a in args], cwd=cwd, env=_env(**env), capture_output=True, text=True,
                          timeout=900)


def _bdist_wheel_available() -> bool:
    if importlib.util.find_spec("wheel") is not None:
        return True
    import setuptools

    return tuple(int(p) for p in setuptools.__version__.split(".")[:2]) >= (70, 1)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    pytest.importorskip("rosco")
    tmp = tmp_path_factory.mktemp("installed")
    src = tmp / "src"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".*", "out", "runs", "*.egg-info")
    for name in SOURCES:
        p = PROJECT_ROOT / name
        if p.is_dir():
            shutil.copytree(p, src / name, ignore=ignore)
        else:
            shutil.copy2(p, src / name)
    build = [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", tmp / "dist", src]
    if _bdist_wheel_available():
        build.insert(4, "--no-build-isolation")
    r = _sh(build, tmp)
    assert r.returncode == 0, r.stdout + r.stderr
    wheel = next((tmp / "dist").glob("openfloat-*.whl"))
    venv = tmp / "venv"
    r = _sh([sys.executable, "-m", "venv", "--system-site-packages", venv], tmp)
    assert r.returncode == 0, r.stderr
    bindir = venv / ("Scripts" if os.name == "nt" else "bin")
    r = _sh([bindir / "python", "-m", "pip", "install", "-q", "--no-deps", "--no-index", wheel], tmp)
    assert r.returncode == 0, r.stdout + r.stderr
    work = tmp / "work"
    work.mkdir()
    return wheel, bindir, work


def test_wheel_ships_cases_and_examples_but_no_reference_data(installed):
    wheel, _, _ = installed
    names = zipfile.ZipFile(wheel).namelist()
    shipped = [n for n in names if n.startswith("openfloat/_shipped/")]
    assert "openfloat/_shipped/validation/nrel5mw_land/checks.yaml" in shipped
    assert "openfloat/_shipped/validation/nrel5mw_land/README.md" in shipped
    assert "openfloat/_shipped/examples/nrel5mw_land_structure.yaml" in shipped
    assert not [n for n in names if n.endswith("published.yaml")]
    assert not [n for n in names if Path(n).suffix.lower() in (".1", ".3", ".hst", ".fst", ".out", ".outb")]


def test_installed_package_validates_and_runs_outside_the_checkout(installed):
    _, bindir, work = installed
    r = _sh([bindir / "python", "-c", "import openfloat; print(openfloat.__file__)"], work)
    assert r.returncode == 0 and Path(r.stdout.strip()).is_relative_to(bindir.parent), r.stdout + r.stderr
    openfloat = bindir / "openfloat"
    pub = reference_root().parent / "validation" / "published.yaml"
    if not pub.is_file():
        pytest.skip(f"published figures not found: {pub}")
    r = _sh([openfloat, "validate", "nrel5mw_land", "--json"], work, OPENFLOAT_REFERENCE=str(reference_root()))
    assert r.returncode == 0, r.stdout + r.stderr
    rows = json.loads(r.stdout)
    assert len(rows) >= 10 and all(row["passed"] for row in rows)
    r = _sh([openfloat, "examples", "ex"], work)
    assert r.returncode == 0, r.stderr
    assert (work / "ex" / "examples" / "nrel5mw_land_structure.yaml").is_file()
    assert (work / "ex" / "validation" / "nrel5mw_land" / "deck.yaml").is_file()
    r = _sh([openfloat, "run", "ex/examples/nrel5mw_land_structure.yaml", "-o", "out", "--tmax", "0.2"], work)
    assert r.returncode == 0, r.stdout + r.stderr
    summary = json.loads((work / "out" / "summary.json").read_text())
    assert summary["t_end_s"] == pytest.approx(0.2) and summary["completed"]
    assert (work / "out" / "nrel5mw_land_structure.out").is_file()


def test_installed_package_names_missing_reference_data(installed):
    _, bindir, work = installed
    missing = work / "no_reference_here"
    r = _sh([bindir / "openfloat", "validate", "nrel5mw_land"], work, OPENFLOAT_REFERENCE=str(missing))
    assert r.returncode == 2
    assert "published reference figures not found" in r.stderr and "$OPENFLOAT_REFERENCE" in r.stderr
    ex = work / "ex_ref"
    assert _sh([bindir / "openfloat", "examples", ex], work).returncode == 0
    r = _sh([bindir / "openfloat", "run", ex / "examples" / "mit_nrel_tlp_decay.yaml", "-o", "out_ref", "--tmax", "1"],
            work, OPENFLOAT_REFERENCE=str(missing))
    assert r.returncode == 2, r.stdout + r.stderr
    assert str(missing) in r.stderr and "hint:" in r.stderr and "$OPENFLOAT_REFERENCE" in r.stderr
    assert "Traceback" not in r.stderr
