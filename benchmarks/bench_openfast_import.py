"""Benchmark: OpenFAST decks through the importer - import time, and run speed against the same model
as an openfloat YAML deck (written by `openfloat convert`).

For each deck: the import (read the .fst and every module file, build and validate the deck) timed in
this process after a first import (file-system caches warm); then, after a JIT warm-up run, the
simulated/wall ratio of the .fst and of its converted YAML deck, interleaved A B A B and the median
reported, with their ratio (importing should add no run-time cost: both build the same deck dict).
Threads pinned to one.

    python benchmarks/bench_openfast_import.py [--tmax 60] [--repeats 3] [DECK.fst ...]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from openfloat.core.paths import reference_root  # noqa: E402
from openfloat.io.deck import load_deck  # noqa: E402
from openfloat.io.openfast_deck.convert import convert  # noqa: E402
from openfloat.io.openfast_deck.fst import import_fst, load_openfast_deck  # noqa: E402
from openfloat.simulation import run  # noqa: E402


def default_decks() -> list[Path]:
    decks = [reference_root() / "mit_nrel_tlp" / "openfast_fst" / "mit_tlp_still.fst",
             reference_root() / "oc3_hywind" / "openfast_fst" / "oc3_hywind_u11p4.fst"]
    try:
        from openfloat.io.rosco_data import rosco_test_cases_dir
        decks.insert(0, rosco_test_cases_dir() / "NREL-5MW" / "NREL-5MW.fst")
    except Exception:  # noqa: BLE001 - rosco not installed: skip its deck
        pass
    return [d for d in decks if d.is_file()]


def bench(fst: Path, t_max: float, repeats: int) -> None:
    load_openfast_deck(fst)                                  # first import (file caches)
    t0 = time.perf_counter()
    load_openfast_deck(fst)
    t_import = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        yaml_deck = convert(import_fst(fst), tmp)
        run(load_openfast_deck(fst), t_max=min(2.0, t_max))   # JIT warm-up
        speeds = {"fst": [], "yaml": []}
        for _ in range(repeats):
            for kind in ("fst", "yaml"):
                deck = load_openfast_deck(fst) if kind == "fst" else load_deck(yaml_deck)
                r = run(deck, t_max=t_max)
                speeds[kind].append(t_max / r.summary["wall_time_s"])
    f, y = statistics.median(speeds["fst"]), statistics.median(speeds["yaml"])
    print(f"{fst.name}: import {t_import:.2f} s; {t_max:g} s simulated: .fst {f:.1f}x real time, "
          f"converted .yaml {y:.1f}x (ratio {f / y:.3f}; runs {speeds})")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("decks", nargs="*", type=Path)
    ap.add_argument("--tmax", type=float, default=60.0)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    for fst in a.decks or default_decks():
        bench(fst, a.tmax, a.repeats)


if __name__ == "__main__":
    main()
