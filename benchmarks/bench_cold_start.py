"""Cold start of ``openfloat run``: time to the first time step with empty numba and hydro caches.

    python benchmarks/bench_cold_start.py [--deck examples/nrel5mw_tlp.yaml] [--warm-hydro] [--keep]

Each measurement is a fresh Python process (``--child``) with ``NUMBA_CACHE_DIR`` and
``OPENFLOAT_CACHE`` pointing into a new temporary folder (the shared caches of the checkout and of
~/.cache are not touched) and the deck copied there (so its wind-box cache is cold too). The
process is run twice on the same caches: the first run is the cold first run after install, the
second must compile nothing. Phases (wall clock, perf_counter):

* import: ``import openfloat.cli, openfloat.simulation``;
* deck: load and validate the deck;
* init: ``Simulation(deck)`` (module init), of which ``hydro solve`` is the Capytaine hull solve
  (``cached_hull_coefficients`` on a cache miss);
* compile rest: the run's share of the kernel list after its init (``Helper.compile_rest``);
* sanity: the deck sanity checks at t = 0 (one input-output solve, as ``openfloat run`` does);
* first step: from ``Simulation.run`` to the end of the first time step.
Numba compile time (outermost compile events, openfloat.core.numba_compiles) is listed per module;
it overlaps all of the phases above.

``--warm-hydro`` fills the hydro cache once beforehand (own process), so that the numba part is
measured alone. Use a quiet machine (the load average is printed).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def child(deck_path: str, out: str) -> None:
    """One cold-start measurement in this process; writes the phase times as JSON to ``out``."""
    t_start = time.perf_counter()
    from openfloat.core.numba_compiles import CompileTracker

    tracker = CompileTracker().start()
    phases = {}
    t = time.perf_counter()
    import openfloat.cli  # noqa: F401
    import openfloat.simulation  # noqa: F401
    phases["import"] = time.perf_counter() - t

    import openfloat.io.hydro_cache as hc
    from openfloat.analysis.deck_sanity import deck_warnings
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    solve = {"s": 0.0, "hit": None}
    orig = hc.cached_hull_coefficients

    def timed(spec, **kw):
        t0 = time.perf_counter()
        res = orig(spec, **kw)
        solve["s"] += time.perf_counter() - t0
        solve["hit"] = res[1]
        return res

    hc.cached_hull_coefficients = timed
    t = time.perf_counter()
    deck = load_deck(deck_path)
    phases["deck"] = time.perf_counter() - t
    helper = None
    if os.environ.get("OPENFLOAT_COMPILE_HELPER") != "0":     # as `openfloat run` does
        try:
            from openfloat.glue.kernel_warmup import start_helper
        except ImportError:                                     # a tree from before the helper
            start_helper = None
        if start_helper is not None:
            t = time.perf_counter()
            helper = start_helper(deck)
            phases["helper start"] = time.perf_counter() - t
    t = time.perf_counter()
    sim = Simulation(deck, t_max=deck.data["simulation"]["dt"] * 2)
    phases["init"] = time.perf_counter() - t
    phases["hydro solve"] = solve["s"]
    if helper is not None and hasattr(helper, "compile_rest"):   # as `openfloat run` does (on_init)
        t = time.perf_counter()
        helper.compile_rest(sim)
        phases["compile rest"] = time.perf_counter() - t
    t = time.perf_counter()
    deck_warnings(sim)
    phases["sanity"] = time.perf_counter() - t
    first = {}
    check = sim._check

    def first_check(tt, y):
        first.setdefault("t", time.perf_counter())
        check(tt, y)

    sim._check = first_check
    t = time.perf_counter()
    sim.run()
    phases["first step"] = first["t"] - t
    total = first["t"] - t_start
    tracker.stop()
    if helper is not None:
        from openfloat.glue.kernel_warmup import stop_helper

        stop_helper(helper)
    Path(out).write_text(json.dumps({
        "phases": phases, "total_to_first_step": total, "hydro_cache_hit": solve["hit"],
        "cpu_s": time.process_time(), "helper": helper is not None,
        "compiles": tracker.count, "compile_s": tracker.seconds,
        "by_module": tracker.by_module(),
        "kernels": [(k.module, k.name, k.signature, k.seconds, k.nested) for k in tracker.kernels]}))


def _measure(deck: Path, caches: Path, label: str) -> dict:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(caches / "numba"), OPENFLOAT_CACHE=str(caches / "openfloat"),
               PYTHONPATH=os.pathsep.join([str(ROOT)] + [p for p in [os.environ.get("PYTHONPATH")] if p]))
    for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
        env.setdefault(v, "1")
    out = caches / f"{label}.json"
    t0 = time.perf_counter()
    subprocess.run([sys.executable, __file__, "--child", str(deck), str(out)], env=env, check=True,
                   cwd=deck.parent)
    wall = time.perf_counter() - t0
    res = json.loads(out.read_text())
    res["process_wall"] = wall
    return res


def _print(label: str, r: dict, top: int) -> None:
    ph = r["phases"]
    print(f"{label}: first step reached {r['total_to_first_step']:.1f} s after start "
          f"(process wall incl. interpreter start {r['process_wall']:.1f} s); "
          f"{r['compiles']} numba compilations, {r['compile_s']:.1f} s; hydro cache hit {r['hydro_cache_hit']}; "
          f"CPU time of the run's process {r.get('cpu_s', float('nan')):.1f} s; compile helper {r.get('helper')}")
    print("  " + ", ".join(f"{k} {v:.2f} s" for k, v in ph.items()))
    mods = sorted(r["by_module"].items(), key=lambda kv: -kv[1][1])
    for m, (n, s) in mods[:top]:
        print(f"    {s:7.2f} s  {n:3d} signatures  {m}")


def main() -> None:
    if len(sys.argv) == 4 and sys.argv[1] == "--child":
        child(sys.argv[2], sys.argv[3])
        return
    ap = argparse.ArgumentParser()
    ap.add_argument("--deck", default=str(ROOT / "examples" / "nrel5mw_tlp.yaml"))
    ap.add_argument("--warm-hydro", action="store_true", help="fill the hydro cache first (numba part alone)")
    ap.add_argument("--hydro-cache", default=None, metavar="DIR",
                    help="copy this filled hydro cache folder (e.g. ~/.cache/openfloat/hydro) in first: numba alone")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    ap.add_argument("--top", type=int, default=15, help="modules listed by compile time")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    tmp = Path(tempfile.mkdtemp(prefix="bench_cold_"))
    deck = tmp / Path(args.deck).name
    shutil.copy(args.deck, deck)
    if args.hydro_cache:
        shutil.copytree(Path(args.hydro_cache).expanduser(), tmp / "openfloat" / "hydro")
    try:
        if args.warm_hydro:
            pre = _measure(deck, tmp, "prefill")
            shutil.rmtree(tmp / "numba")
            print(f"(hydro cache filled beforehand: {pre['phases']['hydro solve']:.1f} s)")
        cold = _measure(deck, tmp, "cold")
        _print("cold (empty numba cache" + (")" if args.warm_hydro or args.hydro_cache else ", empty hydro cache)"),
               cold, args.top)
        warm = _measure(deck, tmp, "warm")
        _print("second process (same caches)", warm, 3)
        print(f"cold / warm time to first step: {cold['total_to_first_step']:.1f} / "
              f"{warm['total_to_first_step']:.1f} s; second process compiled {warm['compiles']} signatures")
        if args.keep:
            print(f"kept {tmp}")
    finally:
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
