"""Benchmark: the flagship run, examples/nrel5mw_tlp.yaml (NREL 5-MW on the WindStar TLP, turbulent wind,
JONSWAP waves, all modules), 600 s simulated.

Reports the wall time of the time loop (writing the .out file, as the README run does; no figure page)
and simulated time / wall time after a JIT warm-up (a short run of
the same deck: numba kernels are cached on disk, the hull coefficients and the wind box in their caches),
and with ``--profile`` the top functions of a cProfile of a shorter run (where the step time goes).
Threads pinned to one.  Aim (issue 19): >= 25x real time on the 2-core reference machine (issue 7: 10x).

    python benchmarks/bench_flagship.py [--tmax 600] [--dt 0.02] [--profile 30]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from openfloat.simulation import run  # noqa: E402

DECK = Path(__file__).resolve().parents[1] / "examples" / "nrel5mw_tlp.yaml"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tmax", type=float, default=600.0, help="simulated time of the timed run [s]")
    ap.add_argument("--dt", type=float, default=None, help="time step override [s] (deck: 0.02)")
    ap.add_argument("--profile", type=float, default=0.0, help="also profile a run of this many seconds")
    a = ap.parse_args()
    over = {"outputs": {"figures": False}}
    if a.dt:
        over["simulation"] = {"dt": a.dt}
    t0 = time.perf_counter()
    run(DECK, t_max=2.0, overrides=over)                 # warm-up: JIT/cache load, hull and wind caches
    print(f"warm-up (init + 2 s): {time.perf_counter() - t0:.1f} s wall")
    with tempfile.TemporaryDirectory() as outdir:     # the .out is written, as the README run does
        cpu0 = time.process_time()
        r = run(DECK, outdir=outdir, t_max=a.tmax, overrides=over)
        cpu = time.process_time() - cpu0              # whole run(): init + time loop + files
    wall = r.summary["wall_time_s"]
    steps = round(a.tmax / r.summary["dt_s"])
    st = r.summary.get("integrator_stats", {})
    print(f"flagship {a.tmax:g} s simulated (dt {a.dt or 'deck'}): time loop {wall:.1f} s wall, "
          f"{a.tmax / wall:.2f}x real time (target >= 25x); process CPU of the whole run() {cpu:.1f} s; "
          f"load {os.getloadavg()[0]:.2f}; diverged: {r.diverged}")
    partial = r.summary.get("rhs_partial_evaluations", 0)
    print(f"rhs evaluations per step {r.summary['rhs_evaluations'] / steps:.2f}"
          f" (of which partial re-solves after a controller sample {partial / steps:.2f})"
          + (f" (Newton iterations {st['newton_iterations_per_step']:.2f}, Jacobians {st['jacobian_evaluations']},"
             f" unconverged steps {st['unconverged_steps']})" if st else ""))
    if a.profile > 0:
        import cProfile
        import pstats

        pr = cProfile.Profile()
        pr.enable()
        run(DECK, t_max=a.profile, overrides=over)
        pr.disable()
        pstats.Stats(pr).sort_stats("tottime").print_stats(25)


if __name__ == "__main__":
    main()
