"""Benchmark (issue 19): the IEA 15-MW on the UMaine VolturnUS-S semi, the rosco package's OpenFAST deck
imported unchanged (flexible turbine, ROSCO, WAMIT with radiation memory and the full difference QTF,
MoorDyn lines 3 x 50 segments at dtM 1 ms, JONSWAP Hs 1.1 m as the deck's SeaState) with steady wind
at 10 m/s (the issue's case; the deck ships 15 m/s), 600 s simulated, dt 0.025 s (the deck's).

Reports the wall time of the time loop, simulated / wall time (median of ``--repeat`` runs after a
JIT warm-up), rhs evaluations and Newton iterations per step; ``--profile S`` adds the per-module table
of a run of S seconds (benchmarks/profile_modules.py).  ``--logging 0`` runs ROSCO with LoggingLevel 0
(the deck's DISCON.IN asks for 2: ROSCO writes its .dbg/.dbg2 files every step).  Also reused for the
MIT/NREL TLP operating deck with ``--case tlp`` (mit_tlp_still.fst at dt 0.025 s, as the issue).

    python benchmarks/bench_iea15_semi.py [--tmax 600] [--repeat 3] [--profile 60] [--logging 0]
"""

from __future__ import annotations

import os
import sys

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))


def case(name: str, logging: int | None, mooring_dt: float | None = None) -> tuple[Path, dict]:
    """(deck, overrides) of a benchmark case."""
    over: dict = {"outputs": {"figures": False}}
    if mooring_dt is not None:
        over["mooring"] = {"dt": float(mooring_dt)}
    if name == "iea15":
        from openfloat.io.rosco_data import rosco_test_cases_dir

        deck = (rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi"
                / "IEA-15-240-RWT-UMaineSemi.fst")
        over["inflow"] = {"speed": 10.0}
    else:
        from openfloat.core.paths import reference_path

        deck = reference_path("mit_nrel_tlp", "openfast_fst", "mit_tlp_still.fst")
        over["simulation"] = {"dt": 0.025}
    if logging is not None:
        over["servo"] = {"discon": {"overrides": {"LoggingLevel": int(logging)}}}
    return deck, over


def main() -> None:
    from openfloat.simulation import run

    ap = argparse.ArgumentParser()
    ap.add_argument("--case", choices=("iea15", "tlp"), default="iea15")
    ap.add_argument("--tmax", type=float, default=600.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--profile", type=float, default=0.0, help="per-module profile of a run this long [s]")
    ap.add_argument("--logging", type=int, default=None, help="ROSCO LoggingLevel override")
    ap.add_argument("--mooring-dt", type=float, default=None,
                    help="lumped-mass internal step [s] (deck: MoorDyn dtM 1 ms; stability limit 3.96 ms)")
    a = ap.parse_args()
    deck, over = case(a.case, a.logging, a.mooring_dt)
    t0 = time.perf_counter()
    run(deck, t_max=2.0, overrides=over)                 # warm-up: JIT/cache load
    print(f"warm-up (init + 2 s): {time.perf_counter() - t0:.1f} s wall; load {os.getloadavg()[0]:.2f}")
    if a.profile > 0:
        from profile_modules import profile, table

        timers, wall, steps, summary = profile(deck, t_max=a.profile, overrides=over)
        print(table(timers, wall, steps, summary, f"{a.case} {a.profile:g} s (thread CPU clock)"))
    walls, cpus = [], []
    for _ in range(a.repeat):
        r, cpu = _timed_run(deck, a.tmax, over)
        walls.append(r.summary["wall_time_s"])
        cpus.append(cpu)
        steps = round(a.tmax / r.summary["dt_s"])
        st = r.summary.get("integrator_stats", {})
        print(f"{a.case} {a.tmax:g} s: time loop {walls[-1]:.1f} s wall = {a.tmax / walls[-1]:.2f}x real time, "
              f"{cpu:.1f} s CPU = {a.tmax / cpu:.2f}x; "
              f"rhs/step {r.summary['rhs_evaluations'] / steps:.2f} (partial "
              f"{r.summary.get('rhs_partial_evaluations', 0) / steps:.2f}), Newton/step "
              f"{st.get('newton_iterations_per_step', float('nan')):.2f}; load {os.getloadavg()[0]:.2f}; "
              f"diverged: {r.diverged}")
    if not walls:
        return
    med, medc = statistics.median(walls), statistics.median(cpus)
    print(f"median of {a.repeat}: {med:.1f} s wall = {a.tmax / med:.2f}x real time; "
          f"{medc:.1f} s CPU = {a.tmax / medc:.2f}x")


def _timed_run(deck, t_max, over):
    """One run; also the process CPU time of its time loop (from the first step to the end; the
    machine is shared, so wall time counts other processes' time too)."""
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    sim = Simulation(load_deck(deck, overrides=over), t_max=t_max)
    advance, start = sim._advance_discrete, []

    def first(*args):
        if not start:
            start.append(time.process_time())
        return advance(*args)
    sim._advance_discrete = first
    r = sim.run()
    return r, time.process_time() - start[0]


if __name__ == "__main__":
    main()
